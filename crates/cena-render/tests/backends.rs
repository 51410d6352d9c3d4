//! Vulkan (lavapipe) and GL (llvmpipe) must give the same picture, so
//! reference images are shared between them.

mod common;

use cena_render::{Gpu, RenderOptions};
use cena_scene::Transform;
use common::{SceneBuilder, directional, material, save};
use glam::Vec3;

#[test]
fn vulkan_and_gl_render_the_same_lit_scene() {
    // CI installs both (lavapipe and llvmpipe), so under CENA_REQUIRE_GPU
    // a missing one fails the test.
    let Some(vk) = cena_testkit::Need::Gpu.check(
        "no Vulkan adapter, to compare with GL",
        Gpu::with_backends(&[wgpu::Backends::VULKAN]),
    ) else {
        return;
    };
    let Some(gl) = cena_testkit::Need::Gpu.check(
        "no GL adapter, to compare with Vulkan",
        Gpu::with_backends(&[wgpu::Backends::GL]),
    ) else {
        return;
    };
    let mut b = SceneBuilder::new(Vec3::new(2.0, 3.0, 4.0), Vec3::ZERO, Vec3::Y, 60.0);
    let sphere = b.mesh("sphere.3d", &cena_mesh::primitives::sphere(1.0, 16, 16));
    let plane = b.mesh("plane.3d", &cena_mesh::primitives::plane(5.0, 3));
    let mut m = material(Vec3::new(0.8, 0.5, 0.2), Vec3::splat(0.1));
    m.specular = Vec3::ONE;
    m.shininess = 30.0;
    b.model(sphere, vec![Transform::Translate(Vec3::Y)], m, None);
    b.model(
        plane,
        vec![],
        material(Vec3::splat(0.6), Vec3::splat(0.1)),
        None,
    );
    b.scene
        .lights
        .push(directional(Vec3::new(1.0, 2.0, 1.0), Vec3::ONE));
    let lit = RenderOptions::default();
    let (a, c) = (b.render(&vk, 200, lit), b.render(&gl, 200, lit));
    let (d, count) = common::diff(&a, &c, 3);
    if count > 200 {
        save(&a, "backend_vulkan");
        save(&c, "backend_gl");
        let p = save(&d, "backend_diff");
        let max = d.pixels().map(|p| p.0[0].max(p.0[1]).max(p.0[2])).max();
        panic!("{count} of 40000 pixels differ by more than 3/255 (max {max:?}); diff {p:?}");
    }
    // Lines follow each API's own rasterisation rules (and GL has no line
    // polygon mode, so its wireframe is the fallback): compare positions.
    let wire = RenderOptions {
        wireframe: true,
        axes: true,
        ..RenderOptions::default()
    };
    let (a, c) = (b.render(&vk, 200, wire), b.render(&gl, 200, wire));
    let (ac, ca) = (common::near_fraction(&a, &c), common::near_fraction(&c, &a));
    if ac < 0.97 || ca < 0.97 {
        save(&a, "backend_wire_vulkan");
        let p = save(&c, "backend_wire_gl");
        panic!("wireframe lines agree {ac:.3} / {ca:.3} (want 0.97); images beside {p:?}");
    }
}

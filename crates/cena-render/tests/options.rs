//! Render options that change the picture: overlays, shading, the uniform
//! light fallback, MSAA.

mod common;

use cena_render::{Frame, RenderOptions, Shading};
use cena_scene::{Light, LightKind};
use common::{SceneBuilder, directional, gpu, lit_pixels, material, save};
use glam::Vec3;

fn sphere_scene() -> SceneBuilder {
    let mut b = SceneBuilder::new(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = b.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 12, 12));
    b.model(mesh, vec![], material(Vec3::splat(0.3), Vec3::ZERO), None);
    b
}

fn count_colour(img: &image::RgbaImage, want: [u8; 3]) -> usize {
    img.pixels().filter(|p| p.0[..3] == want).count()
}

#[test]
fn normals_and_bounds_draw_their_colours_and_only_when_asked() {
    let Some(gpu) = gpu() else { return };
    let b = sphere_scene();
    let unlit = RenderOptions {
        lighting: false,
        ..RenderOptions::default()
    };
    let plain = b.render(&gpu, 128, unlit);
    let normals = b.render(
        &gpu,
        128,
        RenderOptions {
            normals: true,
            ..unlit
        },
    );
    let bounds = b.render(
        &gpu,
        128,
        RenderOptions {
            bounds: true,
            ..unlit
        },
    );
    assert_eq!(count_colour(&plain, [255, 255, 0]), 0);
    assert!(
        count_colour(&normals, [255, 255, 0]) > 50,
        "no yellow normals"
    );
    assert!(count_colour(&bounds, [0, 255, 255]) > 100, "no cyan box");
}

#[test]
fn axes_are_red_green_blue() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(3.0, 2.0, 4.0), Vec3::ZERO, Vec3::Y, 60.0);
    b.scene.camera.near = 1.0;
    let img = b.render(
        &gpu,
        128,
        RenderOptions {
            axes: true,
            ..RenderOptions::default()
        },
    );
    for c in [[255, 0, 0], [0, 255, 0], [0, 0, 255]] {
        assert!(count_colour(&img, c) > 40, "axis {c:?} missing");
    }
}

/// On a coarse plane under a narrow spot, per-vertex lighting misses the
/// cone between vertices; per-pixel lighting shows it. The two must differ.
#[test]
fn gouraud_and_phong_differ_on_a_coarse_plane_under_a_spot() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 4.0, 0.01), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = b.mesh("p.3d", &cena_mesh::primitives::plane(2.0, 3));
    b.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    b.scene.lights.push(Light {
        kind: LightKind::Spot {
            position: Vec3::new(0.1, 1.0, 0.1),
            direction: Vec3::NEG_Y,
            cutoff_deg: 20.0,
            exponent: 0.0,
        },
        ambient: Vec3::ZERO,
        diffuse: Vec3::ONE,
        specular: Vec3::ZERO,
        attenuation: [1.0, 0.0, 0.0],
        enabled: true,
    });
    let shade = |shading| {
        b.render(
            &gpu,
            128,
            RenderOptions {
                shading,
                ..RenderOptions::default()
            },
        )
    };
    let (g, p) = (shade(Shading::Gouraud), shade(Shading::Phong));
    let (gl, pl) = (lit_pixels(&g, 60), lit_pixels(&p, 60));
    if pl < 100 || gl == pl {
        save(&g, "spot_gouraud");
        save(&p, "spot_phong");
        panic!("lit pixels: gouraud {gl}, phong {pl}");
    }
}

/// The uniform-array light path (GL downlevel) sums lights like the storage one.
#[test]
fn uniform_light_fallback_sums_like_storage() {
    let Some(mut gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 5.0, 0.0), Vec3::ZERO, Vec3::NEG_Z, 60.0);
    let mesh = b.mesh("plane.3d", &cena_mesh::primitives::plane(4.0, 1));
    b.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    for _ in 0..100 {
        let mut l = directional(Vec3::Y, Vec3::splat(1.0 / 200.0));
        l.specular = Vec3::ZERO;
        b.scene.lights.push(l);
    }
    gpu.caps.storage_in_vertex = false;
    let mut r = b.renderer(&gpu);
    assert!(
        r.max_lights() >= 100,
        "uniform array holds {}",
        r.max_lights()
    );
    let frame = Frame::from_scene_camera(&b.scene.camera, 1.0, 0.0, RenderOptions::default());
    let img = cena_render::render_to_image(&gpu, &mut r, &b.scene, (16, 16), &frame).unwrap();
    let v = img.get_pixel(8, 8).0[0];
    assert!(
        (v as f32 - 127.5).abs() <= 1.5,
        "100 lights of 1/200 gave {v}"
    );
}

#[test]
fn msaa_four_smooths_edges_and_keeps_the_silhouette() {
    let Some(gpu) = gpu() else { return };
    let b = sphere_scene();
    let unlit = RenderOptions {
        lighting: false,
        ..RenderOptions::default()
    };
    let one = b.render(&gpu, 128, unlit);
    let four = b.render(&gpu, 128, RenderOptions { msaa: 4, ..unlit });
    let grey = |img: &image::RgbaImage| img.pixels().filter(|p| p.0[0] > 5 && p.0[0] < 70).count();
    assert!(
        grey(&four) > grey(&one) + 20,
        "no partial pixels with MSAA 4"
    );
    let (a, c) = (lit_pixels(&one, 100) as f32, lit_pixels(&four, 100) as f32);
    assert!((a - c).abs() / a < 0.05, "silhouette area {a} vs {c}");
}

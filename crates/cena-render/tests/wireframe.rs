//! Wireframe: the line polygon mode and the barycentric fallback must draw
//! the same edges, and only those of front-facing triangles.

mod common;

use cena_render::{Gpu, RenderOptions};
use common::{SceneBuilder, gpu, material, save};
use glam::Vec3;

fn wire_scene() -> SceneBuilder {
    let mut b = SceneBuilder::new(Vec3::new(3.0, 2.0, 4.0), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = b.mesh("box.3d", &cena_mesh::primitives::box_xyz(2.0, 2.0, 2.0, 3));
    b.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    b
}

fn wire() -> RenderOptions {
    RenderOptions {
        wireframe: true,
        ..RenderOptions::default()
    }
}

#[test]
fn line_mode_and_barycentric_fallback_draw_the_same_edges() {
    let Some(gpu) = gpu() else { return };
    if !gpu.caps.polygon_mode_line {
        // CI's lavapipe has it, so under CENA_REQUIRE_GPU this fails.
        cena_testkit::gpu_lacks("a line polygon mode to compare the fallback with");
        return;
    }
    let b = wire_scene();
    let lines = b.render(&gpu, 256, wire());
    let mut fallback_gpu: Gpu = gpu;
    fallback_gpu.caps.polygon_mode_line = false;
    let bary = b.render(&fallback_gpu, 256, wire());
    let (ab, ba) = (
        common::near_fraction(&lines, &bary),
        common::near_fraction(&bary, &lines),
    );
    if ab < 0.97 || ba < 0.97 {
        let p1 = save(&lines, "wire_lines");
        let p2 = save(&bary, "wire_bary");
        panic!("edges agree {ab:.3} / {ba:.3} (want ≥ 0.97); images {p1:?} {p2:?}");
    }
}

#[test]
fn back_faces_do_not_show_in_wireframe() {
    let Some(gpu) = gpu() else { return };
    let b = wire_scene();
    let culled = common::lit_pixels(&b.render(&gpu, 256, wire()), 300);
    let all = common::lit_pixels(
        &b.render(
            &gpu,
            256,
            RenderOptions {
                backface: false,
                ..wire()
            },
        ),
        300,
    );
    // Three of a cube's six faces face the camera; the rest add their edges.
    assert!(
        all as f32 > culled as f32 * 1.3,
        "back-face culling changed nothing: {culled} vs {all} line pixels"
    );
}

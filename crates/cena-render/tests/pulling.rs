//! Vertex pulling draws big groups of a small mesh as one non-instanced
//! draw; the picture must be the instanced path's.

mod common;

use cena_compare::{Tolerance, check_match};
use cena_render::{RenderOptions, Shading};
use cena_scene::Transform;
use common::{SceneBuilder, gpu, material, out_dir};
use glam::Vec3;

/// A 20×20 grid of `sphere 1 8 8` (336 list indices: pulled; 400 instances:
/// two chunks of `CHUNK` = 256, so base vertices are exercised), each
/// turned and coloured differently, so a wrong instance or vertex shows.
fn grid() -> SceneBuilder {
    let mut b = SceneBuilder::new(Vec3::new(0.0, 22.0, 34.0), Vec3::ZERO, Vec3::Y, 60.0);
    b.scene.camera.far = 1000.0;
    let mesh = b.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 8, 8));
    for i in 0..400 {
        let (x, z) = ((i % 20) as f32, (i / 20) as f32);
        let mut m = material(
            Vec3::new(x / 19.0, z / 19.0, 0.5),
            Vec3::new(0.1, 0.1, (i % 5) as f32 * 0.05),
        );
        m.specular = Vec3::splat(0.6);
        m.shininess = 20.0;
        b.model(
            mesh,
            vec![
                Transform::Translate(Vec3::new(x * 2.5 - 23.75, 0.0, z * 2.5 - 23.75)),
                Transform::Rotate {
                    angle_deg: i as f32 * 17.0,
                    axis: Vec3::new(1.0, 1.0, 0.0),
                },
                Transform::Scale(Vec3::new(1.0, 0.6 + (i % 3) as f32 * 0.2, 1.0)),
            ],
            m,
            None,
        );
    }
    b.scene
        .lights
        .push(common::directional(Vec3::new(0.3, 1.0, 0.5), Vec3::ONE));
    b
}

/// The same triangles in the same windings through the same lighting code:
/// only the order of a strip triangle's vertices may differ (the list starts
/// odd triangles at another vertex), which can move a rare edge pixel by
/// one rounding step.
const SAME_PICTURE: Tolerance = Tolerance {
    max_mean_abs: 0.0005,
    max_fraction_differing: 0.001,
    channel_slack: 2,
};

fn compare(name: &str, shading: Shading) {
    let Some(gpu) = gpu() else { return };
    let b = grid();
    let r = b.renderer(&gpu);
    if gpu.caps.storage_in_vertex {
        assert!(
            r.supports_pulling(),
            "adapter reads storage in the vertex stage but pulling is off"
        );
    }
    if !r.supports_pulling() {
        // CI's lavapipe reads storage buffers in the vertex stage, so
        // under CENA_REQUIRE_GPU this fails rather than skips.
        cena_testkit::gpu_lacks("vertex pulling (storage buffers in the vertex stage)");
        return;
    }
    for lod in [false, true] {
        let on = RenderOptions {
            shading,
            lod,
            pulling: true,
            ..RenderOptions::default()
        };
        let pulled = b.render(&gpu, 384, on);
        let instanced = b.render(
            &gpu,
            384,
            RenderOptions {
                pulling: false,
                ..on
            },
        );
        assert!(
            common::lit_pixels(&pulled, 30) > 384 * 384 / 10,
            "the grid should cover the picture"
        );
        check_match(
            &format!("{name}_lod_{lod}"),
            &pulled,
            &instanced,
            &SAME_PICTURE,
            &out_dir(),
        )
        .unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn pulled_gouraud_grid_matches_the_instanced_one() {
    compare("pulling_gouraud", Shading::Gouraud);
}

#[test]
fn pulled_phong_grid_matches_the_instanced_one() {
    compare("pulling_phong", Shading::Phong);
}

//! Level of detail: small instances drawn with coarser meshes look the same
//! as at full detail, within the tolerance below; large ones are untouched.

mod common;

use cena_compare::{Tolerance, check_match};
use cena_render::{RenderOptions, Tuning};
use common::{SceneBuilder, gpu, material, out_dir};
use glam::Vec3;

/// A 16×16 grid of `sphere 1 20 20`, 3 units apart, seen from `distance`.
fn grid(distance: f32) -> SceneBuilder {
    common::sphere_grid(distance, 20, 20)
}

/// Per-level instance counts of one frame at `size`².
fn levels(b: &SceneBuilder, size: u32, options: RenderOptions) -> [u32; cena_render::LOD_LEVELS] {
    common::frame_stats(b, size, options).instances_per_level
}

/// Spheres 2–4 px across: silhouette pixels move (the coarse levels stray
/// at most `LOD_TOLERANCE_PX` = 0.5 px) and Gouraud lighting is sampled at
/// fewer vertices, so up to 5% of all pixels (about a fifth of the lit
/// ones) may differ by more than 24/255, and the mean by at most 1%.
/// Measured: 4.4% and 0.93%.
const SMALL_OBJECTS: Tolerance = Tolerance {
    max_mean_abs: 0.01,
    max_fraction_differing: 0.05,
    channel_slack: 24,
};

#[test]
fn far_grid_uses_coarse_levels_and_looks_the_same() {
    let Some(gpu) = gpu() else { return };
    let b = grid(110.0);
    // Mesh levels only: sphere impostors, the last level, have their own
    // tests (impostor.rs).
    let on = RenderOptions {
        tuning: Tuning {
            impostors: false,
            ..Tuning::default()
        },
        ..RenderOptions::default()
    };
    let off = no_lod(on);
    let per_level = levels(&b, 256, on);
    assert!(
        per_level[1..].iter().sum::<u32>() > 200,
        "most far spheres should use a coarser level: {per_level:?}"
    );
    assert_eq!(levels(&b, 256, off)[0], 256);
    let with = b.render(&gpu, 256, on);
    let without = b.render(&gpu, 256, off);
    check_match("lod_far_grid", &with, &without, &SMALL_OBJECTS, &out_dir())
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn near_spheres_keep_full_detail_and_identical_pixels() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = b.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 20, 20));
    b.model(
        mesh,
        vec![],
        material(Vec3::splat(0.7), Vec3::splat(0.2)),
        None,
    );
    b.scene
        .lights
        .push(common::directional(Vec3::ONE, Vec3::ONE));
    let on = RenderOptions::default();
    assert_eq!(levels(&b, 512, on)[0], 1);
    let with = b.render(&gpu, 512, on);
    let without = b.render(&gpu, 512, no_lod(on));
    check_match("lod_near", &with, &without, &Tolerance::EXACT, &out_dir())
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn wireframe_never_changes_level() {
    if gpu().is_none() {
        return;
    }
    let b = grid(110.0);
    let wire = RenderOptions {
        wireframe: true,
        ..RenderOptions::default()
    };
    assert_eq!(levels(&b, 256, wire)[0], 256);
}

fn no_lod(o: RenderOptions) -> RenderOptions {
    RenderOptions {
        tuning: Tuning {
            lod: false,
            ..o.tuning
        },
        ..o
    }
}

//! The solar system in the course dialect and in the 2021 dialect draws the
//! same models, in the same places, with the same textures and diffuse
//! colours, at t = 10. The skyboxes differ by design (one image against
//! six faces) and so would the dialects' default cameras, so both are
//! drawn with an explicit camera and without the skybox. Lit, they differ
//! by design too: each dialect's look has its own global ambient and normal
//! rule, and a 2021 `<color>` is ambient and diffuse at once. So both are
//! drawn unlit (each model its diffuse colour times its texture) in one
//! look, which leaves exactly what the two files must agree on. Skips
//! without a GPU.

mod scenes_support;

use cena::cli_args::LookArgs;
use cena::headless::{RenderRequest, render_scene_to_image};
use cena_compare::Tolerance;
use glam::Vec3;
use scenes_support::{evidence_dir, gpu, load_clean, scenes_dir};

/// Rasterisation of identical geometry is deterministic; what may differ is
/// the last bit of a matrix built from differently spelled numbers
/// (200/255 against 0.78431). A few edge pixels may flip.
const TOLERANCE: Tolerance = Tolerance {
    max_mean_abs: 0.002,
    max_fraction_differing: 0.002,
    channel_slack: 2,
};

#[test]
fn both_dialects_render_the_same_at_t_10() {
    let Some(gpu) = gpu() else { return };
    let look = LookArgs {
        look: Some(cena_scene::Look::Course),
        no_lighting: true,
        no_skybox: true,
        camera_position: Some(Vec3::new(10.0, 45.0, 75.0)),
        camera_look_at: Some(Vec3::new(0.0, 0.0, 5.0)),
        fov: Some(50.0),
        ..LookArgs::default()
    };
    let req = RenderRequest {
        width: 480,
        height: 270,
        time: 10.0,
        look,
        keep_going: false,
    };
    let render = |file: &str| {
        let scene = load_clean(&scenes_dir().join(file));
        render_scene_to_image(&gpu, &scene, &req).unwrap_or_else(|e| panic!("{file}: {e:#}"))
    };
    let world = render("solar-system.xml");
    let s2021 = render("solar-system-2021.xml");
    let lit = world.pixels().filter(|p| p.0[0] > 30).count();
    assert!(
        lit > 500,
        "the comparison view shows almost nothing ({lit} lit pixels)"
    );
    if let Err(e) = cena_compare::check_match(
        "solar-dialects",
        &s2021,
        &world,
        &TOLERANCE,
        &evidence_dir(),
    ) {
        panic!("{e}");
    }
}

//! The solar system in the course dialect and in the 2021 dialect draws the
//! same geometry in the same places at t = 10. The skyboxes differ by
//! design (one image against six faces) and so would the dialects' default
//! cameras, so both are drawn with an explicit camera and without the
//! skybox. Their colours differ by design too: each file is drawn in its
//! dialect's look (global ambient 1 against 0.2), and a 2021 `<color>` is
//! ambient and diffuse at once. So the same pixels are covered, and where
//! the course file's ambient equals what the 2021 look gives, the same
//! colour. Skips without a GPU.

mod scenes_support;

use cena::render_cmd::{LookArgs, RenderRequest, render_scene_to_image};
use cena_compare::Tolerance;
use glam::Vec3;
use scenes_support::{evidence_dir, gpu, load_clean, scenes_dir};

/// Identical geometry rasterises to the same coverage; a few edge pixels
/// may flip where a matrix built from differently spelled numbers differs
/// in its last bit.
const MIN_IOU: f64 = 0.995;

/// Only for the actual, expected and diff images written when the coverage
/// differs (the colours are not expected to match, see above).
const MATCHING: Tolerance = Tolerance {
    max_mean_abs: 0.002,
    max_fraction_differing: 0.002,
    channel_slack: 2,
};
#[test]
fn both_dialects_render_the_same_at_t_10() {
    let Some(gpu) = gpu() else { return };
    let look = LookArgs {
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
    let score = cena_compare::surface_score(&s2021, &world).expect("same size");
    if score.iou < MIN_IOU {
        let _ =
            cena_compare::check_match("solar-dialects", &s2021, &world, &MATCHING, &evidence_dir());
        panic!(
            "the dialects cover different pixels: IoU {:.4} (at least {MIN_IOU}); images in {}",
            score.iou,
            evidence_dir().display()
        );
    }
}

//! Every committed scene renders headless at two times: without renderer
//! warnings (a missing or unreadable texture would be drawn as the magenta
//! checkerboard and warned about), with something on screen, changing over
//! time exactly when the scene is animated. Plus the known structure of the
//! README frame. Skips when there is no GPU adapter (see `CENA_REQUIRE_GPU`).

mod scenes_support;

use std::path::Path;

use cena::cli_args::LookArgs;
use cena_render::{Frame, Gpu, LoadSettings, Offscreen, SceneRenderer};
use cena_scene::{Scene, Transform};
use glam::{Vec3, Vec4Swizzles};
use image::RgbaImage;
use scenes_support::{all_scenes, gpu, load_clean, scenes_dir};

const SIZE: (u32, u32) = (320, 180);

/// Renders `scene` at each time with one renderer; fails on renderer warnings.
fn render_times(gpu: &Gpu, scene: &Scene, look: &LookArgs, times: &[f32]) -> Vec<RgbaImage> {
    let settings = LoadSettings { keep_going: false };
    let mut r = SceneRenderer::new(gpu, scene, cena_render::OFFSCREEN_FORMAT, &settings)
        .unwrap_or_else(|e| panic!("{}: {e}", scene.source.display()));
    let target = Offscreen::new(gpu, SIZE.0, SIZE.1).expect("offscreen target");
    let camera = look.camera(scene).expect("no camera overrides");
    let aspect = SIZE.0 as f32 / SIZE.1 as f32;
    let images = times
        .iter()
        .map(|&t| {
            let frame = Frame::from_scene_camera(&camera, aspect, t, look.options(gpu, scene));
            target
                .render(gpu, &mut r, scene, &frame)
                .expect("the renderer's own scene");
            target.read(gpu).expect("read back")
        })
        .collect();
    assert!(
        r.warnings().is_empty(),
        "{} renders with warnings:\n{}",
        scene.source.display(),
        r.warnings()
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("\n")
    );
    images
}

fn lit_fraction(img: &RgbaImage, threshold: u8) -> f64 {
    let lit = img
        .pixels()
        .filter(|p| p.0[..3].iter().any(|&c| c > threshold))
        .count();
    lit as f64 / (img.width() * img.height()) as f64
}

fn differing_pixels(a: &RgbaImage, b: &RgbaImage) -> usize {
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| p.0.iter().zip(q.0).any(|(x, y)| x.abs_diff(y) > 4))
        .count()
}

fn animated(scene: &Scene) -> bool {
    scene.nodes.iter().flat_map(|n| &n.transforms).any(|t| {
        matches!(
            t,
            Transform::RotateTimed { .. } | Transform::CatmullRom { .. }
        )
    })
}

/// Fragments under `scenes/instancing/` exist to be included; they have no
/// lights or camera of their own, so they are drawn through instancing-100k.
fn is_fragment(path: &Path) -> bool {
    path.parent().is_some_and(|p| p.ends_with("instancing"))
}

#[test]
fn every_scene_renders_and_moves_exactly_when_animated() {
    let Some(gpu) = gpu() else { return };
    let mut checked = 0;
    for path in all_scenes().iter().filter(|p| !is_fragment(p)) {
        let scene = load_clean(path);
        let imgs = render_times(&gpu, &scene, &LookArgs::default(), &[2.0, 9.0]);
        let name = path.display();
        let lit = lit_fraction(&imgs[0], 24);
        assert!(
            lit > 0.01,
            "{name}: only {:.3}% of the image is lit",
            lit * 100.0
        );
        let changed = differing_pixels(&imgs[0], &imgs[1]);
        if animated(&scene) {
            assert!(
                changed > 20,
                "{name} is animated but t = 2 and t = 9 differ in {changed} pixels"
            );
        } else {
            assert_eq!(changed, 0, "{name} is static but t = 2 and t = 9 differ");
        }
        checked += 1;
    }
    assert!(checked >= 9, "only {checked} scenes rendered");
}

/// The README frame (t = 30): the Sun bright and warm where the camera
/// projects its centre; the star skybox lights pixels that are black
/// without it.
#[test]
fn the_readme_frame_shows_the_sun_and_the_stars() {
    let Some(gpu) = gpu() else { return };
    let scene = load_clean(&scenes_dir().join("solar-system.xml"));
    let with_sky = render_times(&gpu, &scene, &LookArgs::default(), &[30.0]).remove(0);
    let no_sky = LookArgs {
        no_skybox: true,
        ..LookArgs::default()
    };
    let without = render_times(&gpu, &scene, &no_sky, &[30.0]).remove(0);

    let cam = scene.camera;
    let aspect = SIZE.0 as f32 / SIZE.1 as f32;
    let clip = cena_render::perspective(cam.fov_deg, aspect, cam.near, cam.far)
        * cena_render::look_at(cam.position, cam.look_at, cam.up)
        * Vec3::ZERO.extend(1.0);
    let ndc = clip.xy() / clip.w;
    let px = ((ndc.x + 1.0) * 0.5 * SIZE.0 as f32) as u32;
    let py = ((1.0 - ndc.y) * 0.5 * SIZE.1 as f32) as u32;
    assert!(
        px < SIZE.0 && py < SIZE.1,
        "the Sun projects off screen at {ndc}"
    );
    let sun = with_sky.get_pixel(px, py).0;
    assert!(
        sun[0] > 180 && sun[0] > sun[2] + 40,
        "the Sun's centre ({px},{py}) is {sun:?}, expected bright and warm"
    );
    let stars = lit_fraction(&with_sky, 40) - lit_fraction(&without, 40);
    assert!(
        stars > 0.001,
        "the skybox adds only {:.4}% lit pixels",
        stars * 100.0
    );
}

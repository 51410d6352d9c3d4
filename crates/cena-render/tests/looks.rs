//! Each rule of each look against the fixed-function equation: the global
//! ambient, the three normal rules under uniform and non-uniform scales,
//! and the texture filters. The 2021 dialect's colour rules are checked
//! through its XML in crates/cena/tests/looks_2021.rs.

mod common;

use cena_render::{RenderOptions, Shading};
use cena_scene::{Dialect, Look, NormalRule, TextureFilter, Transform};
use common::{SceneBuilder, directional, gpu, material, save};
use glam::Vec3;

/// A plane facing straight up at a camera above it, lit head-on by a white
/// directional light from above: n·l = 1 for a unit normal.
fn lit_plane(scale: Vec3, diffuse: f32, ambient: f32) -> SceneBuilder {
    let mut b = SceneBuilder::new(Vec3::new(0.0, 5.0, 0.0), Vec3::ZERO, Vec3::NEG_Z, 60.0);
    let mesh = b.mesh("plane.3d", &cena_mesh::primitives::plane(4.0, 2));
    b.model(
        mesh,
        vec![Transform::Scale(scale)],
        material(Vec3::splat(diffuse), Vec3::splat(ambient)),
        None,
    );
    b.scene.lights.push(directional(Vec3::Y, Vec3::ONE));
    b
}

/// The centre pixel's red channel (0–255) under `options`.
fn centre_red(
    gpu: &cena_render::Gpu,
    b: &SceneBuilder,
    options: RenderOptions,
) -> (f32, image::RgbaImage) {
    let img = b.render(gpu, 64, options);
    (img.get_pixel(32, 32).0[0] as f32, img)
}

fn with_rule(rule: NormalRule) -> RenderOptions {
    RenderOptions {
        normal_rule: rule,
        global_ambient: Vec3::ZERO,
        ..RenderOptions::default()
    }
}

fn expect_red(
    gpu: &cena_render::Gpu,
    b: &SceneBuilder,
    o: RenderOptions,
    expected: f32,
    name: &str,
) {
    for shading in [Shading::Gouraud, Shading::Phong] {
        let o = RenderOptions { shading, ..o };
        let (got, img) = centre_red(gpu, b, o);
        if (got - expected).abs() > 1.5 {
            let path = save(&img, name);
            panic!(
                "{name} ({:?}, {shading:?}): centre red {got}, the equation gives {expected}; image {path:?}",
                o.normal_rule
            );
        }
    }
}

/// GL_NORMALIZE off and GL_RESCALE_NORMAL off (the 2021 look): the
/// inverse-transpose of a uniform scale s makes normals 1/s long, so the
/// diffuse term is divided by s; both other rules make them unit again.
#[test]
fn a_uniform_scale_dims_only_under_the_raw_rule() {
    let Some(gpu) = gpu() else { return };
    let d = 0.5;
    for (s, raw) in [(2.0f32, d / 2.0), (0.5, (d * 2.0f32).min(1.0)), (1.0, d)] {
        let b = lit_plane(Vec3::splat(s), d, 0.0);
        let name = format!("raw_uniform_{s}");
        expect_red(&gpu, &b, with_rule(NormalRule::Raw), raw * 255.0, &name);
        expect_red(&gpu, &b, with_rule(NormalRule::Rescale), d * 255.0, &name);
        expect_red(&gpu, &b, with_rule(NormalRule::Normalize), d * 255.0, &name);
    }
}

/// A non-uniform scale (1, 1, 3) leaves the plane's normal (0, 1, 0) as it
/// is under the inverse-transpose, but GL_RESCALE_NORMAL multiplies it by
/// 1 / |third column of the inverse-transpose| = 3: the rescale rule is
/// exact only for uniform scales, and the references were drawn with it.
/// A scale (1, 3, 1) shortens the normal to 1/3 under both raw and rescale.
#[test]
fn a_non_uniform_scale_follows_gl_rescale_normal_exactly() {
    let Some(gpu) = gpu() else { return };
    let d = 0.2;
    let b = lit_plane(Vec3::new(1.0, 1.0, 3.0), d, 0.0);
    expect_red(
        &gpu,
        &b,
        with_rule(NormalRule::Rescale),
        3.0 * d * 255.0,
        "rescale_z3",
    );
    expect_red(&gpu, &b, with_rule(NormalRule::Raw), d * 255.0, "raw_z3");
    expect_red(
        &gpu,
        &b,
        with_rule(NormalRule::Normalize),
        d * 255.0,
        "normalize_z3",
    );
    let b = lit_plane(Vec3::new(1.0, 3.0, 1.0), 0.6, 0.0);
    expect_red(
        &gpu,
        &b,
        with_rule(NormalRule::Rescale),
        0.2 * 255.0,
        "rescale_y3",
    );
    expect_red(&gpu, &b, with_rule(NormalRule::Raw), 0.2 * 255.0, "raw_y3");
    expect_red(
        &gpu,
        &b,
        with_rule(NormalRule::Normalize),
        0.6 * 255.0,
        "normalize_y3",
    );
}

/// With no light, a model shows emissive + global ambient × its ambient:
/// 0.2 × ambient in the 2021 look (OpenGL's default), 1 × in the course's,
/// and the dialect's under modern.
#[test]
fn the_global_ambient_is_the_looks() {
    let Some(gpu) = gpu() else { return };
    let mut b = lit_plane(Vec3::ONE, 0.0, 0.8);
    b.scene.lights.clear();
    for (look, dialect, expected) in [
        (Look::Y2021, Dialect::Scene2021, 0.2 * 0.8),
        (Look::Course, Dialect::World, 0.8),
        (Look::Modern, Dialect::World, 0.8),
        (Look::Modern, Dialect::Scene2021, 0.2 * 0.8),
    ] {
        let o = RenderOptions::default().with_look(look.rules(dialect));
        let (got, img) = centre_red(&gpu, &b, o);
        if (got - expected * 255.0).abs() > 1.5 {
            let path = save(&img, "global_ambient");
            panic!(
                "{look} look on a {dialect:?} scene: red {got}, expected {}; image {path:?}",
                expected * 255.0
            );
        }
    }
}

/// A 64×64 one-texel checkerboard on a plane drawn 1.4 texels to a pixel.
/// Linear filtering of the full image aliases (the pattern beats against
/// the pixels); nearest-mipmap-linear blends the nearest texel of level 0
/// (pure black or white) with level 1's flat grey, so it keeps much of the
/// pattern; trilinear blends bilinear level-0 samples, already near grey.
/// So both others spread the pixels far more than trilinear.
#[test]
fn minification_filters_are_ordered_by_how_much_pattern_survives() {
    let Some(gpu) = gpu() else { return };
    let size = 128u32;
    let texels_per_pixel = 1.4f32;
    let on_screen = 64.0 / texels_per_pixel;
    let fov = 60f32;
    let side = 2.0f32;
    // The plane's side covers `on_screen` of the image's `size` pixels.
    let d = side * size as f32 / (on_screen * 2.0 * (fov.to_radians() / 2.0).tan());
    let mut b = SceneBuilder::new(Vec3::new(0.0, d, 0.0), Vec3::ZERO, Vec3::NEG_Z, fov);
    let mesh = b.mesh("plane.3d", &cena_mesh::primitives::plane(side, 1));
    let (tex, path) = b.texture("checker.png");
    image::RgbaImage::from_fn(64, 64, |x, y| {
        if (x + y) % 2 == 0 {
            image::Rgba([255, 255, 255, 255])
        } else {
            image::Rgba([0, 0, 0, 255])
        }
    })
    .save(&path)
    .expect("texture written");
    b.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), Some(tex));
    let spread = |filter: TextureFilter| {
        let o = RenderOptions {
            lighting: false,
            filter,
            ..RenderOptions::default()
        };
        let img = b.render(&gpu, size, o);
        let c = size / 2;
        let r = (on_screen / 2.0 - 3.0) as u32;
        let values: Vec<f32> = (c - r..c + r)
            .flat_map(|y| (c - r..c + r).map(move |x| (x, y)))
            .map(|(x, y)| img.get_pixel(x, y).0[0] as f32)
            .collect();
        let mean = values.iter().sum::<f32>() / values.len() as f32;
        let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f32>() / values.len() as f32;
        (var.sqrt(), img)
    };
    let (linear, li) = spread(TextureFilter::Linear);
    let (nearest_mip, ni) = spread(TextureFilter::NearestMipmapLinear);
    let (trilinear, ti) = spread(TextureFilter::Trilinear);
    if !(linear > trilinear + 5.0 && nearest_mip > trilinear + 5.0) {
        let paths = [
            save(&li, "filter_linear"),
            save(&ni, "filter_nearest_mip"),
            save(&ti, "filter_trilinear"),
        ];
        panic!(
            "pixel spread: linear {linear:.1}, nearest-mipmap-linear {nearest_mip:.1}, \
             trilinear {trilinear:.1} (expected both others 5 above trilinear); images {paths:?}"
        );
    }
}

/// The 2021 dialect's `<color>` through its XML, in its look: glColor under
/// GL_COLOR_MATERIAL, so a plane lit head-on by a white directional light
/// shows 0.2 × c (global ambient) + c (diffuse, n·l = 1), clamped after
/// lighting; the colour stays in force for the next sibling group; and 255
/// saturates instead of being read as 0–255.
#[test]
fn the_2021_colour_is_ambient_and_diffuse_state_clamped_after_lighting() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    let plane = cena_mesh::primitives::plane(1.0, 1);
    cena_mesh::write_model(&dir.path().join("plane.3d"), &plane).expect("model written");
    let xml = r#"<scene>
  <camera><position x="0" y="5" z="0"/><lookAt x="0" y="0" z="0"/><up x="0" y="0" z="-1"/>
    <projection fov="60" near="1" far="100"/></camera>
  <lights><light type="DIRECTIONAL" x="0" y="1" z="0"/></lights>
  <group><translate x="-1.5"/><color r="0.5" g="0.25" b="0"/><models><model file="plane.3d"/></models></group>
  <group><models><model file="plane.3d"/></models></group>
  <group><translate x="1.5"/><color r="255" g="0.5" b="0"/><models><model file="plane.3d"/></models></group>
</scene>"#;
    let path = dir.path().join("s.xml");
    std::fs::write(&path, xml).expect("scene written");
    let scene = cena_scene::load(&path).expect("scene loads");
    let mut r = cena_render::SceneRenderer::new(
        &gpu,
        &scene,
        cena_render::OFFSCREEN_FORMAT,
        &cena_render::LoadSettings::default(),
    )
    .expect("renderer");
    let o = RenderOptions::default().with_look(Look::Y2021.rules(scene.dialect));
    let (w, h) = (240u32, 80u32);
    let frame = cena_render::Frame::from_scene_camera(&scene.camera, w as f32 / h as f32, 0.0, o);
    let img = cena_render::render_to_image(&gpu, &mut r, &scene, (w, h), &frame).expect("render");
    let lit = |c: Vec3| (c * 1.2).clamp(Vec3::ZERO, Vec3::ONE) * 255.0;
    // World x → pixel: the view spans ±5 tan 30° × aspect.
    let half = 5.0 * 30f32.to_radians().tan() * w as f32 / h as f32;
    let px = |x: f32| ((x / half + 1.0) * w as f32 / 2.0) as u32;
    for (x, want, what) in [
        (-1.5, lit(Vec3::new(0.5, 0.25, 0.0)), "the first colour"),
        (
            0.0,
            lit(Vec3::new(0.5, 0.25, 0.0)),
            "the next sibling, still in force",
        ),
        (
            1.5,
            lit(Vec3::new(255.0, 0.5, 0.0)),
            "255 saturates after lighting",
        ),
    ] {
        let p = img.get_pixel(px(x), h / 2).0;
        let got = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
        if (got - want).abs().max_element() > 1.5 {
            let path = save(&img, "colour_2021");
            panic!("{what}: pixel {got}, the equation gives {want}; image {path:?}");
        }
    }
}

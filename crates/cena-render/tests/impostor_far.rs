//! Impostors lit from afar (`impostor::FarLights`): where every light is
//! directional or a point light at least 64 radii away, the light's
//! direction and attenuation are taken once at the sphere's centre. The
//! picture must stay that of full per-pixel lighting, on a big sphere where
//! the approximation shows most, with specular highlights, two lights and
//! textures; and the cases it would not hold for (a near point light, a
//! spot cone, more than two lights) must keep the full path.

mod common;

use cena_compare::{Tolerance, check_match};
use cena_render::{RenderOptions, Shading, Tuning};
use cena_scene::{Light, LightKind, Material, Transform};
use common::{SceneBuilder, directional, gpu, out_dir};
use glam::Vec3;

fn point(at: Vec3, attenuation: [f32; 3]) -> Light {
    Light {
        kind: LightKind::Point { position: at },
        ambient: Vec3::splat(0.1),
        diffuse: Vec3::new(1.0, 0.9, 0.8),
        specular: Vec3::ONE,
        attenuation,
        enabled: true,
    }
}

fn shiny(diffuse: Vec3) -> Material {
    Material {
        diffuse,
        ambient: Vec3::splat(0.2),
        specular: Vec3::splat(0.8),
        emissive: Vec3::ZERO,
        shininess: 24.0,
    }
}

fn full(o: RenderOptions) -> RenderOptions {
    RenderOptions {
        tuning: Tuning {
            far_lighting: false,
            ..o.tuning
        },
        ..o
    }
}

/// One `sphere 1 64 32` about 200 px across under Phong (so no Gouraud size
/// cap), with a specular highlight from a point light 70 radii away under
/// quadratic attenuation and a directional light: the largest error the
/// approximation can make here is under 1/64 of the lit colour (4/255) plus
/// the attenuation's 3%. Measured (lavapipe): at most 5/255 on any channel,
/// mean 0.06%. Allowed: 0.5% of pixels beyond 6/255, mean 0.3%.
#[test]
fn a_big_shiny_sphere_lit_from_afar_looks_fully_lit() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 0.5, 3.5), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = b.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 64, 32));
    b.model(
        mesh,
        vec![Transform::Translate(Vec3::new(0.1, 0.0, 0.0))],
        shiny(Vec3::new(0.7, 0.4, 0.3)),
        None,
    );
    let light_at = Vec3::new(30.0, 50.0, 45.0);
    assert!(light_at.length() > 70.0);
    b.scene.lights.push(point(light_at, [0.2, 0.0, 0.0002]));
    b.scene.lights.push(directional(
        Vec3::new(-0.6, 0.2, 0.5),
        Vec3::new(0.3, 0.3, 0.5),
    ));
    let on = RenderOptions {
        shading: Shading::Phong,
        ..RenderOptions::default()
    };
    let s = common::frame_stats(&b, 256, on);
    assert_eq!(
        (s.instances_impostor, s.instances_impostor_far),
        (1, 1),
        "{s:?}"
    );
    assert_eq!(
        common::frame_stats(&b, 256, full(on)).instances_impostor_far,
        0
    );
    let far = b.render(&gpu, 256, on);
    let exact = b.render(&gpu, 256, full(on));
    let tol = Tolerance {
        max_mean_abs: 0.003,
        max_fraction_differing: 0.005,
        channel_slack: 6,
    };
    check_match("impostor_far_big", &far, &exact, &tol, &out_dir())
        .unwrap_or_else(|e| panic!("{e}"));
}

/// The 256-sphere grid, textured and shiny, under a far point light and a
/// directional one, Gouraud and Phong: lit from afar against in full.
/// Measured (lavapipe): at most 3/255, mean 0.02%. Allowed: 0.5% of pixels
/// beyond 6/255, mean 0.2%.
#[test]
fn a_textured_shiny_grid_lit_from_afar_looks_fully_lit() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 60.0, 60.0), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = b.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 16, 16));
    let (tex, path) = b.texture("checks.png");
    image::RgbaImage::from_fn(64, 32, |x, y| {
        let v = if (x / 8 + y / 8) % 2 == 0 { 250 } else { 90 };
        image::Rgba([v, 200, 255 - v, 255])
    })
    .save(&path)
    .expect("write texture");
    for i in 0..256 {
        let at = Vec3::new(
            (i % 16) as f32 * 3.0 - 22.5,
            0.0,
            (i / 16) as f32 * 3.0 - 22.5,
        );
        let texture = (i % 3 == 0).then_some(tex);
        b.model(
            mesh,
            vec![Transform::Translate(at)],
            shiny(Vec3::splat(0.8)),
            texture,
        );
    }
    b.scene
        .lights
        .push(point(Vec3::new(0.0, 90.0, 0.0), [1.0, 0.0, 0.0]));
    b.scene
        .lights
        .push(directional(Vec3::new(0.3, 1.0, 0.5), Vec3::splat(0.4)));
    for shading in [Shading::Gouraud, Shading::Phong] {
        let on = RenderOptions {
            shading,
            ..RenderOptions::default()
        };
        let s = common::frame_stats(&b, 256, on);
        assert_eq!(
            (s.instances_impostor, s.instances_impostor_far),
            (256, 256),
            "{s:?}"
        );
        let far = b.render(&gpu, 256, on);
        let exact = b.render(&gpu, 256, full(on));
        let tol = Tolerance {
            max_mean_abs: 0.002,
            max_fraction_differing: 0.005,
            channel_slack: 6,
        };
        let name = format!("impostor_far_grid_{shading:?}").to_lowercase();
        check_match(&name, &far, &exact, &tol, &out_dir()).unwrap_or_else(|e| panic!("{e}"));
    }
}

/// Lighting off: every impostor takes the far path, which then shows the
/// plain diffuse colour as the full path does.
#[test]
fn unlit_impostors_take_the_far_path_and_look_the_same() {
    let Some(gpu) = gpu() else { return };
    let b = common::sphere_grid(110.0, 8, 8);
    let on = RenderOptions {
        lighting: false,
        ..RenderOptions::default()
    };
    assert_eq!(common::frame_stats(&b, 256, on).instances_impostor_far, 256);
    let far = b.render(&gpu, 256, on);
    let exact = b.render(&gpu, 256, full(on));
    let same = Tolerance {
        max_mean_abs: 0.0005,
        max_fraction_differing: 0.0005,
        channel_slack: 2,
    };
    check_match("impostor_far_unlit", &far, &exact, &same, &out_dir())
        .unwrap_or_else(|e| panic!("{e}"));
}

/// Which impostors may be lit from afar, counted in the frame statistics.
#[test]
fn near_lights_spot_cones_and_many_lights_keep_full_lighting() {
    if gpu().is_none() {
        return;
    }
    let o = RenderOptions::default();
    let far_count = |lights: Vec<Light>| {
        let mut b = common::sphere_grid(110.0, 8, 8);
        b.scene.lights = lights;
        let s = common::frame_stats(&b, 256, o);
        assert_eq!(s.instances_impostor, 256, "{s:?}");
        s.instances_impostor_far
    };
    let sun = directional(Vec3::Y, Vec3::ONE);
    assert_eq!(far_count(vec![sun]), 256);
    // The grid spans ±22.5 in x and z at y = 0; a light 64 units above its
    // centre is 64 radii from the middle spheres and farther from the rest.
    assert_eq!(far_count(vec![point(Vec3::Y * 64.5, [1.0, 0.0, 0.0])]), 256);
    // 10 units above: every sphere within 64 radii keeps full lighting; the
    // grid's corners are sqrt(2 · 22.5² + 10²) ≈ 33 away, so none is far.
    assert_eq!(far_count(vec![point(Vec3::Y * 10.0, [1.0, 0.0, 0.0])]), 0);
    // 60 above: spheres more than sqrt(64² - 60²) ≈ 22.3 from the grid's
    // centre are 64 radii away and lit from afar, the middle ones are not.
    let some = far_count(vec![point(Vec3::Y * 60.0, [1.0, 0.0, 0.0])]);
    assert!(some > 0 && some < 256, "{some}");
    let spot = |cutoff_deg| Light {
        kind: LightKind::Spot {
            position: Vec3::Y * 500.0,
            direction: -Vec3::Y,
            cutoff_deg,
            exponent: 0.0,
        },
        ..point(Vec3::ZERO, [1.0, 0.0, 0.0])
    };
    assert_eq!(far_count(vec![spot(30.0)]), 0);
    assert_eq!(far_count(vec![spot(180.0)]), 256);
    assert_eq!(far_count(vec![sun, sun]), 256);
    assert_eq!(far_count(vec![sun, sun, sun]), 0);
    let mut off = sun;
    off.enabled = false;
    assert_eq!(far_count(vec![sun, sun, off]), 256);
}

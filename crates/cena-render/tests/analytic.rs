//! Renders checked against formulas: projection, the lighting equation,
//! spot cones, many lights, instancing.

mod common;

use cena_render::{Frame, RenderOptions, Shading, Tuning};
use cena_scene::{Light, LightKind, Transform};
use common::{SceneBuilder, directional, gpu, material, save};
use glam::Vec3;

fn unlit_white() -> RenderOptions {
    RenderOptions {
        lighting: false,
        ..RenderOptions::default()
    }
}

#[test]
fn sphere_silhouette_radius_matches_the_projection_formula() {
    let Some(gpu) = gpu() else { return };
    let (r, d, fov, size) = (1.0f32, 6.0f32, 50.0f32, 400u32);
    let mut b = SceneBuilder::new(Vec3::new(0.0, 0.0, d), Vec3::ZERO, Vec3::Y, fov);
    let mesh = b.mesh("sphere.3d", &cena_mesh::primitives::sphere(r, 96, 96));
    b.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    let img = b.render(&gpu, size, unlit_white());
    let area = common::lit_pixels(&img, 300) as f32;
    let measured = (area / std::f32::consts::PI).sqrt();
    // The silhouette cone's half-angle is asin(r/d); on screen that is
    // tan(asin(r/d)) / tan(fov/2) of half the image height.
    let half_angle = (r / d).asin();
    let expected = half_angle.tan() / (fov.to_radians() / 2.0).tan() * size as f32 / 2.0;
    let err = (measured - expected).abs() / expected;
    if err > 0.01 {
        let path = save(&img, "sphere_silhouette");
        panic!(
            "radius {measured:.2} px, formula {expected:.2} px ({:.2}% off); image {path:?}",
            err * 100.0
        );
    }
}

/// The fixed-function equation for a face whose normal points at a
/// directional light and at the viewer: n·l = n·h = 1.
#[test]
fn head_on_face_colour_matches_the_lighting_equation() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 5.0, 0.0), Vec3::ZERO, Vec3::NEG_Z, 60.0);
    let mesh = b.mesh("plane.3d", &cena_mesh::primitives::plane(4.0, 2));
    let mut m = material(Vec3::new(0.4, 0.3, 0.2), Vec3::new(0.1, 0.05, 0.0));
    m.specular = Vec3::new(0.2, 0.1, 0.3);
    m.emissive = Vec3::new(0.05, 0.0, 0.1);
    m.shininess = 20.0;
    b.model(mesh, vec![], m, None);
    let mut light = directional(Vec3::Y, Vec3::new(1.0, 0.8, 0.6));
    light.ambient = Vec3::new(0.1, 0.2, 0.3);
    light.specular = Vec3::new(1.0, 1.0, 0.5);
    b.scene.lights.push(light);
    let expected = (m.emissive
        + Vec3::ONE * m.ambient
        + light.ambient * m.ambient
        + light.diffuse * m.diffuse
        + light.specular * m.specular)
        .clamp(Vec3::ZERO, Vec3::ONE)
        * 255.0;
    centre_pixel_is(&gpu, &b, expected, 1.5, "head_on_face", "equation");
}

/// Under both Gouraud and Phong shading the centre pixel of a 64 px render
/// is `expected` (0–255) within `tolerance`; `what` says where the figure
/// came from, in the message.
fn centre_pixel_is(
    gpu: &cena_render::Gpu,
    b: &SceneBuilder,
    expected: Vec3,
    tolerance: f32,
    name: &str,
    what: &str,
) {
    for shading in [Shading::Gouraud, Shading::Phong] {
        let opts = RenderOptions {
            shading,
            ..RenderOptions::default()
        };
        let img = b.render(gpu, 64, opts);
        let p = img.get_pixel(32, 32).0;
        let got = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
        if (got - expected).abs().max_element() > tolerance {
            let path = save(&img, name);
            panic!("{shading:?}: centre pixel {got}, {what} {expected}; image {path:?}");
        }
    }
}

/// A spot straight down onto a plane lights a disc of radius h·tan(cutoff).
#[test]
fn spot_light_edge_is_at_the_cutoff_angle() {
    let Some(gpu) = gpu() else { return };
    let (h, cutoff, cam, fov, size) = (2.0f32, 30.0f32, 6.0f32, 60.0f32, 300u32);
    let mut b = SceneBuilder::new(Vec3::new(0.0, cam, 0.0), Vec3::ZERO, Vec3::NEG_Z, fov);
    let mesh = b.mesh("plane.3d", &cena_mesh::primitives::plane(8.0, 8));
    b.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    b.scene.lights.push(Light {
        kind: LightKind::Spot {
            position: Vec3::new(0.0, h, 0.0),
            direction: Vec3::NEG_Y,
            cutoff_deg: cutoff,
            exponent: 0.0,
        },
        ambient: Vec3::ZERO,
        diffuse: Vec3::ONE,
        specular: Vec3::ZERO,
        attenuation: [1.0, 0.0, 0.0],
        enabled: true,
    });
    let img = b.render(
        &gpu,
        size,
        RenderOptions {
            shading: Shading::Phong,
            ..RenderOptions::default()
        },
    );
    // Measure along the centre row: the lit run's half-width.
    let y = size / 2;
    let lit: Vec<u32> = (0..size)
        .filter(|&x| img.get_pixel(x, y).0[0] > 10)
        .collect();
    let measured = (lit.len() as f32) / 2.0;
    let world_r = h * cutoff.to_radians().tan();
    let expected = world_r / cam / (fov.to_radians() / 2.0).tan() * size as f32 / 2.0;
    if (measured - expected).abs() > 1.5 {
        let path = save(&img, "spot_edge");
        panic!("lit radius {measured} px, cutoff predicts {expected:.2} px; image {path:?}");
    }
}

/// 256 directional lights of diffuse 1/512 each add up to one half.
#[test]
fn two_hundred_fifty_six_lights_sum() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 5.0, 0.0), Vec3::ZERO, Vec3::NEG_Z, 60.0);
    let mesh = b.mesh("plane.3d", &cena_mesh::primitives::plane(4.0, 1));
    b.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    for _ in 0..256 {
        let mut l = directional(Vec3::Y, Vec3::splat(1.0 / 512.0));
        l.specular = Vec3::ZERO;
        b.scene.lights.push(l);
    }
    let mut r = b.renderer(&gpu);
    let frame = Frame::from_scene_camera(&b.scene.camera, 1.0, 0.0, RenderOptions::default());
    let img = cena_render::render_to_image(&gpu, &mut r, &b.scene, (32, 32), &frame).unwrap();
    let expected_lights = r.max_lights().min(256);
    let p = img.get_pixel(16, 16).0;
    let expected = 255.0 * expected_lights as f32 / 512.0;
    assert!(
        (p[0] as f32 - expected).abs() <= 1.5,
        "{} lights reached the shader; pixel {:?}, expected {expected}",
        expected_lights,
        p
    );
    assert_eq!(expected_lights, 256, "this adapter cannot take 256 lights");
}

#[test]
fn ten_thousand_instances_of_one_mesh_are_one_draw_call() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 0.0, 300.0), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = b.mesh("sphere.3d", &cena_mesh::primitives::sphere(0.4, 8, 8));
    for i in 0..10_000 {
        let (x, y) = ((i % 100) as f32 - 50.0, (i / 100) as f32 - 50.0);
        b.model(
            mesh,
            vec![Transform::Translate(Vec3::new(x, y, 0.0))],
            material(Vec3::ONE, Vec3::ZERO),
            None,
        );
    }
    let mut r = b.renderer(&gpu);
    let target = cena_render::Offscreen::new(&gpu, 128, 128).unwrap();
    // Level of detail would split the far spheres into one call per level.
    let options = RenderOptions {
        tuning: Tuning {
            lod: false,
            ..Tuning::default()
        },
        ..RenderOptions::default()
    };
    let frame = Frame::from_scene_camera(&b.scene.camera, 1.0, 0.0, options);
    let stats = target
        .render(&gpu, &mut r, &b.scene, &frame)
        .expect("its own scene");
    assert_eq!(stats.draw_calls, 1, "{stats:?}");
    assert_eq!(stats.instances_drawn, 10_000, "{stats:?}");
    assert_eq!(stats.instances_culled, 0, "{stats:?}");
    let tris = cena_mesh::primitives::sphere(0.4, 8, 8).triangle_count() as u64;
    assert_eq!(stats.triangles, tris * 10_000);
}

#[test]
fn frustum_culling_counts_what_it_skips() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 0.0, 10.0), Vec3::ZERO, Vec3::Y, 60.0);
    let mesh = b.mesh("sphere.3d", &cena_mesh::primitives::sphere(0.5, 8, 8));
    for x in [0.0, 100.0, -100.0] {
        let t = vec![Transform::Translate(Vec3::new(x, 0.0, 0.0))];
        b.model(mesh, t, material(Vec3::ONE, Vec3::ZERO), None);
    }
    let mut r = b.renderer(&gpu);
    let target = cena_render::Offscreen::new(&gpu, 64, 64).unwrap();
    let mut frame = Frame::from_scene_camera(&b.scene.camera, 1.0, 0.0, RenderOptions::default());
    let stats = target
        .render(&gpu, &mut r, &b.scene, &frame)
        .expect("its own scene");
    assert_eq!((stats.instances_drawn, stats.instances_culled), (1, 2));
    frame.options.tuning.culling = false;
    let stats = target
        .render(&gpu, &mut r, &b.scene, &frame)
        .expect("its own scene");
    assert_eq!((stats.instances_drawn, stats.instances_culled), (3, 0));
}

/// The shaders derive each instance's normal matrix from its model matrix:
/// under a non-uniform scale (and a mirror) a tilted plane's colour follows
/// the inverse-transpose normal, not the naively scaled one.
#[test]
fn scaled_and_mirrored_planes_are_lit_by_their_inverse_transpose_normals() {
    let Some(gpu) = gpu() else { return };
    let tilt = Transform::Rotate {
        angle_deg: 45.0,
        axis: Vec3::Z,
    };
    for scale in [
        Vec3::new(1.0, 3.0, 1.0),
        Vec3::new(-1.0, 3.0, 1.0),
        Vec3::new(1e-3, 3e-3, 1e-3),
    ] {
        let world = glam::Mat4::from_scale(scale) * cena_scene::animation::rotation(45.0, Vec3::Z);
        let normal = (cena_scene::normal_matrix(world) * Vec3::Y).normalize();
        let towards = (normal + Vec3::Z * 0.5).normalize();
        // Seen from its front: a mirror turns the winding over, so that is
        // the side its normal points away from (as in OpenGL).
        let mirrored = scale.x * scale.y * scale.z < 0.0;
        let side = if mirrored { -normal } else { normal };
        let eye = side * 5.0 * scale.abs().max_element();
        let up = if normal.y.abs() > 0.9 {
            Vec3::X
        } else {
            Vec3::Y
        };
        let mut b = SceneBuilder::new(eye, Vec3::ZERO, up, 60.0);
        b.scene.camera.near = eye.length() * 0.1;
        b.scene.camera.far = eye.length() * 10.0;
        let mesh = b.mesh("plane.3d", &cena_mesh::primitives::plane(4.0, 2));
        let m = material(Vec3::new(0.9, 0.6, 0.3), Vec3::ZERO);
        b.model(mesh, vec![Transform::Scale(scale), tilt.clone()], m, None);
        b.scene.lights.push(directional(towards, Vec3::ONE));
        let n_dot_l = normal.dot(towards).max(0.0);
        let expected = m.diffuse * n_dot_l * 255.0;
        let what = format!("scale {scale}: n·l {n_dot_l:.3} gives");
        centre_pixel_is(&gpu, &b, expected, 2.0, "scaled_plane_normal", &what);
    }
}

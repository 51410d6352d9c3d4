//! Skyboxes: six textures on the six strip blocks of a box seen from inside,
//! and an equirectangular image; both behind every model.

mod common;

use cena_render::{Frame, RenderOptions};
use cena_scene::{Culling, Skybox};
use common::{SceneBuilder, gpu, material, save};
use glam::Vec3;

const COLOURS: [[u8; 3]; 6] = [
    [255, 0, 0],
    [0, 255, 0],
    [0, 0, 255],
    [255, 255, 0],
    [0, 255, 255],
    [255, 0, 255],
];

fn solid(b: &mut SceneBuilder, name: &str, c: [u8; 3]) -> cena_scene::TextureId {
    let (id, path) = b.texture(name);
    image::RgbaImage::from_pixel(4, 4, image::Rgba([c[0], c[1], c[2], 255]))
        .save(&path)
        .unwrap();
    id
}

fn centre_colour(b: &SceneBuilder, gpu: &cena_render::Gpu, dir: Vec3) -> [u8; 3] {
    let mut r = b.renderer(gpu);
    let up = if dir.y.abs() > 0.9 { Vec3::Z } else { Vec3::Y };
    let mut camera = b.scene.camera;
    camera.look_at = camera.position + dir;
    camera.up = up;
    let frame = Frame::from_scene_camera(&camera, 1.0, 0.0, RenderOptions::default());
    let img = cena_render::render_to_image(gpu, &mut r, &b.scene, (32, 32), &frame).unwrap();
    let p = img.get_pixel(16, 16).0;
    if p[..3] == [0, 0, 0] {
        save(&img, "skybox_black");
    }
    [p[0], p[1], p[2]]
}

#[test]
fn six_face_skybox_shows_one_texture_per_block_from_inside() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(5.0, 1.0, -3.0), Vec3::ZERO, Vec3::Y, 60.0);
    // One strip per face, so the six blocks are the six faces.
    let model = b.mesh("sky.3d", &cena_mesh::primitives::box_xyz(2.0, 2.0, 2.0, 1));
    let faces = [0, 1, 2, 3, 4, 5].map(|i| solid(&mut b, &format!("f{i}.png"), COLOURS[i]));
    b.scene.skybox = Some(Skybox::SixFaces {
        model,
        culling: Culling::Inverted,
        faces,
    });
    let dirs = [Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z];
    let seen: Vec<[u8; 3]> = dirs.iter().map(|&d| centre_colour(&b, &gpu, d)).collect();
    for (d, c) in dirs.iter().zip(&seen) {
        assert!(
            COLOURS.contains(c),
            "looking {d}: {c:?} is no face colour ({seen:?})"
        );
    }
    let mut distinct = seen.clone();
    distinct.sort();
    distinct.dedup();
    assert_eq!(distinct.len(), 6, "the six directions show {seen:?}");
}

/// A six-texture skybox on a model that does not split into six blocks of
/// strips is drawn whole with the first texture, and the renderer says so;
/// the box above says nothing.
#[test]
fn a_skybox_model_without_six_blocks_is_warned_about() {
    let Some(gpu) = gpu() else { return };
    for (name, mesh, warned) in [
        (
            "box.3d",
            cena_mesh::primitives::box_xyz(2.0, 2.0, 2.0, 1),
            false,
        ),
        ("ball.3d", cena_mesh::primitives::sphere(2.0, 8, 8), true),
    ] {
        let mut b = SceneBuilder::new(Vec3::ZERO, Vec3::Z, Vec3::Y, 60.0);
        let model = b.mesh(name, &mesh);
        let faces = [0, 1, 2, 3, 4, 5].map(|i| solid(&mut b, &format!("f{i}.png"), COLOURS[i]));
        b.scene.skybox = Some(Skybox::SixFaces {
            model,
            culling: Culling::Inverted,
            faces,
        });
        let r = b.renderer(&gpu);
        let said = r.warnings().iter().map(ToString::to_string).any(|w| {
            w.contains(&format!("skybox model {name} has")) && w.contains("not six equal blocks")
        });
        assert_eq!(said, warned, "{name}: {:?}", r.warnings());
    }
}

#[test]
fn skybox_is_behind_models_and_can_be_switched_off() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y, 60.0);
    let sphere = b.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 16, 16));
    b.model(sphere, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    let (tex, path) = b.texture("pano.png");
    image::RgbaImage::from_pixel(8, 4, image::Rgba([0, 0, 200, 255]))
        .save(&path)
        .unwrap();
    b.scene.skybox = Some(Skybox::Equirect { texture: tex });
    let unlit = RenderOptions {
        lighting: false,
        ..RenderOptions::default()
    };
    let img = b.render(&gpu, 64, unlit);
    assert_eq!(
        img.get_pixel(32, 32).0[..3],
        [255, 255, 255],
        "model in front"
    );
    assert_eq!(img.get_pixel(2, 2).0[..3], [0, 0, 200], "sky behind");
    let off = b.render(
        &gpu,
        64,
        RenderOptions {
            skybox: false,
            ..unlit
        },
    );
    assert_eq!(off.get_pixel(2, 2).0[..3], [0, 0, 0], "no sky when off");
}

/// A sky with detail everywhere: hue by longitude, brightness by latitude.
fn panorama(b: &mut SceneBuilder) -> cena_scene::TextureId {
    let (tex, path) = b.texture("pano.png");
    image::RgbaImage::from_fn(256, 128, |x, y| {
        let v = (y * 2) as u8;
        image::Rgba([(x as u8).wrapping_mul(3), v, 255 - (x as u8), 255])
    })
    .save(&path)
    .unwrap();
    tex
}

/// While the camera's rotation and lens hold still (time and the models
/// move on), the sky (an equirectangular image or a six-texture box) is
/// reused from the last frame's instead of drawn again — copied into a
/// target that allows it, else drawn back texel for texel: every such
/// frame must equal one drawn afresh, and a turned camera must draw its
/// own sky.
#[test]
fn a_still_camera_reuses_its_sky_and_a_turned_one_draws_it_again() {
    let Some(gpu) = gpu() else { return };
    for boxed in [false, true] {
        for copyable in [true, false] {
            sky_reuse_matches_fresh_frames(&gpu, copyable, boxed);
        }
    }
}

fn sky_reuse_matches_fresh_frames(gpu: &cena_render::Gpu, copyable: bool, boxed: bool) {
    let mut b = SceneBuilder::new(Vec3::new(0.0, 1.0, 6.0), Vec3::ZERO, Vec3::Y, 60.0);
    let sphere = b.mesh("s.3d", &cena_mesh::primitives::sphere(1.0, 16, 16));
    let spin = cena_scene::Transform::RotateTimed {
        period: 4.0,
        axis: Vec3::Y,
    };
    b.model(
        sphere,
        vec![spin],
        material(Vec3::ONE, Vec3::splat(0.2)),
        None,
    );
    b.scene.skybox = Some(if boxed {
        let model = b.mesh("sky.3d", &cena_mesh::primitives::box_xyz(2.0, 2.0, 2.0, 1));
        let faces = [0, 1, 2, 3, 4, 5].map(|i| {
            let (tex, path) = b.texture(&format!("face{i}.png"));
            image::RgbaImage::from_fn(32, 32, |x, y| {
                image::Rgba([(x * 8) as u8, (y * 8) as u8, COLOURS[i][2], 255])
            })
            .save(&path)
            .unwrap();
            tex
        });
        Skybox::SixFaces {
            model,
            culling: Culling::Inverted,
            faces,
        }
    } else {
        Skybox::Equirect {
            texture: panorama(&mut b),
        }
    });
    let size = 96;
    let target = cena_render::Offscreen::new(gpu, size, size).unwrap();
    let mut kept = b.renderer(gpu);
    let fresh = |camera: &cena_scene::Camera, t: f32| {
        let frame = Frame::from_scene_camera(camera, 1.0, t, RenderOptions::default());
        let mut r = b.renderer(gpu);
        cena_render::render_to_image(gpu, &mut r, &b.scene, (size, size), &frame).unwrap()
    };
    let mut camera = b.scene.camera;
    let mut reused = Vec::new();
    for (i, t) in [0.0f32, 0.5, 1.0, 1.5, 2.0].into_iter().enumerate() {
        if i == 3 {
            camera.look_at = Vec3::new(2.0, 0.5, 0.0);
        }
        let frame = Frame::from_scene_camera(&camera, 1.0, t, RenderOptions::default());
        // Without its texture the target cannot be copied into.
        let into = cena_render::RenderTarget {
            texture: target.target().texture.filter(|_| copyable),
            ..target.target()
        };
        let stats = kept
            .render(gpu, &into, &b.scene, &frame)
            .expect("its own scene");
        reused.push(stats.sky_reused);
        let got = target.read(gpu).unwrap();
        let want = fresh(&camera, t);
        if got != want {
            save(&got, &format!("sky_cache_{boxed}_{copyable}_{i}_actual"));
            save(&want, &format!("sky_cache_{boxed}_{copyable}_{i}_expected"));
            panic!(
                "frame {i} (t = {t}, box: {boxed}, copied: {copyable}) differs from one drawn afresh"
            );
        }
    }
    // Drawn, then kept and reused; turned: drawn, then kept again.
    assert_eq!(
        reused,
        [false, true, true, false, true],
        "box: {boxed}, copied: {copyable}"
    );
}

/// A sky image changed on disk (hot reload) keeps its texture handle: the
/// kept sky must not outlive it.
#[test]
fn a_reloaded_sky_image_replaces_the_kept_sky() {
    let Some(gpu) = gpu() else { return };
    let mut b = SceneBuilder::new(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y, 60.0);
    let (tex, path) = b.texture("pano.png");
    let paint = |c: [u8; 3]| {
        image::RgbaImage::from_pixel(8, 4, image::Rgba([c[0], c[1], c[2], 255]))
            .save(&path)
            .unwrap()
    };
    paint([0, 0, 200]);
    b.scene.skybox = Some(Skybox::Equirect { texture: tex });
    let target = cena_render::Offscreen::new(&gpu, 16, 16).unwrap();
    let mut r = b.renderer(&gpu);
    let frame = Frame::from_scene_camera(&b.scene.camera, 1.0, 0.0, RenderOptions::default());
    let draw = |r: &mut cena_render::SceneRenderer| {
        let stats = r
            .render(&gpu, &target.target(), &b.scene, &frame)
            .expect("its own scene");
        (
            stats.sky_reused,
            target.read(&gpu).unwrap().get_pixel(8, 8).0,
        )
    };
    assert_eq!(draw(&mut r), (false, [0, 0, 200, 255]));
    assert_eq!(draw(&mut r), (true, [0, 0, 200, 255]));
    paint([200, 100, 0]);
    r.reload(
        &gpu,
        &b.scene,
        &[b.scene.textures[tex.0 as usize].path.clone()],
    )
    .expect("reload");
    let (_, after) = draw(&mut r);
    assert_eq!(after, [200, 100, 0, 255], "the new sky, not the kept one");
}

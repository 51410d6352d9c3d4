//! Missing and broken files: a checkerboard for textures, an error naming
//! the scene line for models (or a warning with keep_going), and hot reload.

mod common;

use cena_render::{LoadSettings, RenderError, RenderOptions, SceneRenderer};
use common::{SceneBuilder, gpu, material};
use glam::Vec3;

fn unlit() -> RenderOptions {
    RenderOptions {
        lighting: false,
        ..RenderOptions::default()
    }
}

fn facing_plane() -> (SceneBuilder, cena_scene::MeshId) {
    let mut b = SceneBuilder::new(Vec3::new(0.0, 3.0, 0.0), Vec3::ZERO, Vec3::NEG_Z, 60.0);
    let mesh = b.mesh("plane.3d", &cena_mesh::primitives::plane(8.0, 1));
    (b, mesh)
}

#[test]
fn a_missing_texture_warns_with_its_name_and_shows_a_checkerboard() {
    let Some(gpu) = gpu() else { return };
    let (mut b, mesh) = facing_plane();
    let (tex, _) = b.texture("nowhere.png");
    b.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), Some(tex));
    let r = b.renderer(&gpu);
    assert!(
        r.warnings()
            .iter()
            .any(|w| w.to_string().contains("nowhere.png")),
        "warnings: {:?}",
        r.warnings()
    );
    let img = b.render(&gpu, 128, unlit());
    let magenta = img
        .pixels()
        .filter(|p| p.0[0] > 200 && p.0[1] < 50 && p.0[2] > 200)
        .count();
    let black = img.pixels().filter(|p| p.0[0] < 30 && p.0[2] < 30).count();
    assert!(
        magenta > 2000 && black > 2000,
        "no checkerboard: {magenta} magenta, {black} black pixels"
    );
}

#[test]
fn a_texture_modulates_the_colour_and_is_not_upside_down() {
    let Some(gpu) = gpu() else { return };
    let (mut b, mesh) = facing_plane();
    let (tex, path) = b.texture("halves.png");
    // Top half of the image red, bottom half blue.
    image::RgbaImage::from_fn(16, 16, |_, y| {
        if y < 8 {
            image::Rgba([255, 0, 0, 255])
        } else {
            image::Rgba([0, 0, 255, 255])
        }
    })
    .save(&path)
    .unwrap();
    b.model(
        mesh,
        vec![],
        material(Vec3::splat(0.5), Vec3::ZERO),
        Some(tex),
    );
    let img = b.render(&gpu, 128, unlit());
    // The plane's t grows towards -Z, the top of the screen here, and
    // t = 1 is the image's top row (OpenGL's convention).
    let top = img.get_pixel(64, 40).0;
    let bottom = img.get_pixel(64, 88).0;
    assert!(
        top[0] > 110 && top[0] < 145 && top[2] < 10,
        "top {top:?}, want half red"
    );
    assert!(
        bottom[2] > 110 && bottom[0] < 10,
        "bottom {bottom:?}, want half blue"
    );
}

#[test]
fn a_missing_model_fails_with_its_path_and_scene_line() {
    let Some(gpu) = gpu() else { return };
    let (mut b, _) = facing_plane();
    let missing = b.dir.path().join("ghost.3d");
    let mesh = b.mesh_path("ghost.3d", missing);
    b.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    let err = SceneRenderer::new(
        &gpu,
        &b.scene,
        cena_render::OFFSCREEN_FORMAT,
        &LoadSettings::default(),
    )
    .err()
    .expect("a missing model is an error");
    assert!(matches!(err, RenderError::Model { .. }));
    let msg = err.to_string();
    assert!(
        msg.contains("ghost.3d") && msg.contains("scene.xml:11:5"),
        "{msg}"
    );
    let kept = SceneRenderer::new(
        &gpu,
        &b.scene,
        cena_render::OFFSCREEN_FORMAT,
        &LoadSettings { keep_going: true },
    )
    .expect("keep_going renders the rest");
    // Typed: the kind says the model was left out, and the text says where.
    let left_out: Vec<_> = kept
        .warnings()
        .iter()
        .filter(|w| matches!(w, cena_render::RenderWarning::ModelNotDrawn { path, .. } if path.ends_with("ghost.3d")))
        .collect();
    assert_eq!(left_out.len(), 1, "{:?}", kept.warnings());
    let text = left_out[0].to_string();
    assert!(
        text.contains("scene.xml:11:5") && text.ends_with("not drawn (--keep-going)"),
        "{text}"
    );
}

#[test]
fn reload_reuploads_a_changed_model() {
    let Some(gpu) = gpu() else { return };
    let (mut b, mesh) = facing_plane();
    b.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    let mut r = b.renderer(&gpu);
    let before = r.mesh_bounds(mesh).unwrap();
    let path = b.scene.meshes[mesh.0 as usize].path.clone();
    cena_mesh::write_model(&path, &cena_mesh::primitives::plane(2.0, 1)).unwrap();
    r.reload(&gpu, &b.scene, &[]).unwrap();
    assert_eq!(
        r.mesh_bounds(mesh).unwrap(),
        before,
        "unchanged paths are kept"
    );
    r.reload(&gpu, &b.scene, std::slice::from_ref(&path))
        .unwrap();
    let after = r.mesh_bounds(mesh).unwrap();
    assert!((after.max.x - 1.0).abs() < 1e-5, "bounds {after:?}");
    // A broken edit is an error and the old mesh stays.
    std::fs::write(&path, "not a model").unwrap();
    assert!(
        r.reload(&gpu, &b.scene, std::slice::from_ref(&path))
            .is_err()
    );
    assert_eq!(r.mesh_bounds(mesh).unwrap(), after);
}

/// A renderer holds one scene's meshes and textures by id: given another
/// scene it refuses with a typed error naming both files, draws nothing,
/// and takes the other scene once reloaded with it.
#[test]
fn a_renderer_refuses_a_scene_it_was_not_built_for() {
    let Some(gpu) = gpu() else { return };
    let (mut a, mesh) = facing_plane();
    a.model(mesh, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    let (mut b, other) = facing_plane();
    b.model(other, vec![], material(Vec3::ONE, Vec3::ZERO), None);
    let mut r = a.renderer(&gpu);
    let frame = cena_render::Frame::from_scene_camera(&b.scene.camera, 1.0, 0.0, unlit());
    let err = cena_render::render_to_image(&gpu, &mut r, &b.scene, (64, 64), &frame)
        .expect_err("another scene is refused");
    assert!(matches!(err, RenderError::OtherScene { .. }), "{err:?}");
    let msg = err.to_string();
    assert!(msg.contains(&b.scene.source.display().to_string()), "{msg}");
    assert!(msg.contains("another scene"), "{msg}");
    let instances = b.scene.world_transforms(0.0);
    assert!(matches!(
        r.prepare_frame(&gpu, &b.scene, &instances, &frame, 64),
        Err(RenderError::OtherScene { .. })
    ));
    // A clone is the same scene; a reload adopts the new one.
    let same = a.scene.clone();
    cena_render::render_to_image(&gpu, &mut r, &same, (64, 64), &frame).expect("a clone");
    r.reload(&gpu, &b.scene, &[]).expect("reload");
    cena_render::render_to_image(&gpu, &mut r, &b.scene, (64, 64), &frame).expect("reloaded");
    let err = cena_render::render_to_image(&gpu, &mut r, &a.scene, (64, 64), &frame)
        .expect_err("the old scene is now the other one");
    assert!(matches!(err, RenderError::OtherScene { .. }));
}

//! `cena render` on the course's phase-4 scenes against the reference
//! screenshots, and the finding about which material lit textured models.

use std::path::{Path, PathBuf};
use std::process::Command;

use cena::cli_args::LookArgs;
use cena::headless::{RenderRequest, render_scene_to_image};
use glam::Vec3;

/// The phase-4 folder copied to a temporary one, with our generator's models.
fn phase4(course: &Path) -> tempfile::TempDir {
    let tmp = tempfile::tempdir().expect("temp dir");
    for entry in std::fs::read_dir(course.join("test_files_phase_4")).expect("phase 4") {
        let entry = entry.expect("dir entry");
        std::fs::copy(entry.path(), tmp.path().join(entry.file_name())).expect("copy");
    }
    let teapot = course.join("teapot.patch");
    let teapot = teapot.to_str().expect("utf-8 path");
    let commands: [&[&str]; 5] = [
        &["plane", "2", "3", "plane_2_3.3d"],
        &["cone", "1", "2", "4", "3", "cone_1_2_4_3.3d"],
        &["sphere", "1", "8", "8", "sphere_1_8_8.3d"],
        &["patch", teapot, "10", "bezier_10.3d"],
        &["box", "2", "3", "box_2_3.3d"],
    ];
    for args in commands {
        let status = Command::new(env!("CARGO_BIN_EXE_generator"))
            .args(args)
            .current_dir(tmp.path())
            .status()
            .expect("run generator");
        assert!(status.success(), "generator {args:?} failed");
    }
    tmp
}

/// The 512×512 client area of a reference screenshot (window chrome cut).
fn client_area(shot: &image::RgbaImage) -> image::RgbaImage {
    image::imageops::crop_imm(shot, 1, 31, 512, 512).to_image()
}

fn non_black(p: &image::Rgba<u8>) -> bool {
    p.0[0] as u32 + p.0[1] as u32 + p.0[2] as u32 > 30
}

/// IoU of the non-black masks and mean RGB error (0–1) on their intersection.
fn compare(ours: &image::RgbaImage, reference: &image::RgbaImage) -> (f32, f32) {
    let (mut inter, mut union, mut err) = (0u32, 0u32, 0f64);
    for (a, b) in ours.pixels().zip(reference.pixels()) {
        let (ia, ib) = (non_black(a), non_black(b));
        if ia || ib {
            union += 1;
        }
        if ia && ib {
            inter += 1;
            err += (0..3)
                .map(|k| (a.0[k] as f64 - b.0[k] as f64).abs() / 255.0)
                .sum::<f64>()
                / 3.0;
        }
    }
    (
        inter as f32 / union.max(1) as f32,
        (err / inter.max(1) as f64) as f32,
    )
}

fn render(scene: &cena_scene::Scene, gpu: &cena_render::Gpu) -> image::RgbaImage {
    render_with(scene, gpu, false)
}

/// The scene in its dialect's look (the course's: `GL_LINEAR` on the
/// full-size image), or with `mips` the same look but trilinear filtering
/// (the modern look's filter, lit per vertex as the course's).
fn render_with(scene: &cena_scene::Scene, gpu: &cena_render::Gpu, mips: bool) -> image::RgbaImage {
    let req = RenderRequest {
        width: 512,
        height: 512,
        time: 0.0,
        look: LookArgs {
            axes: true,
            ..LookArgs::default()
        },
        keep_going: false,
    };
    if mips {
        let mut o = req.look.options(gpu, scene);
        o.filter = cena_scene::TextureFilter::Trilinear;
        let camera = req.look.camera(scene).expect("camera");
        let frame = cena_render::Frame::from_scene_camera(&camera, 1.0, 0.0, o);
        let mut r = cena_render::SceneRenderer::new(
            gpu,
            scene,
            cena_render::OFFSCREEN_FORMAT,
            &cena_render::LoadSettings::default(),
        )
        .expect("renderer");
        return cena_render::render_to_image(gpu, &mut r, scene, (512, 512), &frame)
            .expect("render");
    }
    render_scene_to_image(gpu, scene, &req).expect("render")
}

fn out(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/test-images");
    std::fs::create_dir_all(&dir).expect("create target/test-images");
    dir.join(name)
}

/// The textured models of test 4_6 were lit with the world's default
/// material (diffuse 200, ambient 50 of 255), not with white: our render
/// with the defaults is closer to the screenshot than one with white. And
/// the screenshot's textures look sampled without mipmaps.
#[test]
fn textured_models_use_the_default_material_and_match_4_6() {
    let Some(course) = cena_testkit::course() else {
        return;
    };
    let Some(gpu) = cena_testkit::gpu_or_skip(cena_render::Gpu::headless()) else {
        return;
    };
    let dir = phase4(&course);
    let scene = cena_scene::load(&dir.path().join("test_4_6.xml")).expect("scene loads");
    let reference = client_area(
        &image::open(dir.path().join("4_6.png"))
            .expect("reference")
            .to_rgba8(),
    );
    let defaults = render(&scene, &gpu);
    let mut white = scene.clone();
    for node in &mut white.nodes {
        for m in node.models.iter_mut().filter(|m| m.texture.is_some()) {
            let material = std::sync::Arc::make_mut(&mut m.material);
            material.diffuse = Vec3::ONE;
            material.ambient = Vec3::ONE;
        }
    }
    let white_img = render(&white, &gpu);
    let (iou, err) = compare(&defaults, &reference);
    let (_, err_white) = compare(&white_img, &reference);
    let (_, err_mips) = compare(&render_with(&scene, &gpu, true), &reference);
    eprintln!(
        "4_6: IoU {iou:.3}, mean error {err:.4} (defaults) vs {err_white:.4} (white), \
         {err_mips:.4} (defaults, with mipmaps)"
    );
    assert!(
        err < err_mips,
        "the base level alone ({err:.4}) should be closer than mipmaps ({err_mips:.4})"
    );
    if iou < 0.90 || err > 0.08 || err >= err_white {
        defaults.save(out("course_4_6_ours.png")).unwrap();
        white_img.save(out("course_4_6_white.png")).unwrap();
        panic!(
            "4_6: IoU {iou:.3} (want ≥ 0.90), mean error {err:.4} (want ≤ 0.08), \
             white material {err_white:.4}; images in target/test-images"
        );
    }
}

/// Every phase-4 scene (lit, textured, spot and directional lights) meets
/// the bars: IoU ≥ 0.90 and mean RGB error ≤ 0.08.
#[test]
fn every_phase_4_scene_meets_the_surface_bars() {
    let Some(course) = cena_testkit::course() else {
        return;
    };
    let Some(gpu) = cena_testkit::gpu_or_skip(cena_render::Gpu::headless()) else {
        return;
    };
    let dir = phase4(&course);
    let mut failures = Vec::new();
    for n in 1..=6 {
        let scene =
            cena_scene::load(&dir.path().join(format!("test_4_{n}.xml"))).expect("scene loads");
        let shot = image::open(dir.path().join(format!("4_{n}.png")))
            .expect("reference")
            .to_rgba8();
        let ours = render(&scene, &gpu);
        let (iou, err) = compare(&ours, &client_area(&shot));
        eprintln!("4_{n}: IoU {iou:.3}, mean error {err:.4}");
        if iou < 0.90 || err > 0.08 {
            let path = out(&format!("course_4_{n}_ours.png"));
            ours.save(&path).unwrap();
            failures.push(format!("4_{n}: IoU {iou:.3}, error {err:.4} ({path:?})"));
        }
    }
    assert!(failures.is_empty(), "below the bars: {failures:#?}");
}

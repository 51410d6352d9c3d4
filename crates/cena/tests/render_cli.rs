//! `cena render` as a user runs it: outputs, frame patterns, exit codes.

use std::path::Path;
use std::process::{Command, Output};

fn cena(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cena"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run cena")
}

/// Whether a GPU adapter opens; `false` prints why the test skips (or
/// fails it under `CENA_REQUIRE_GPU`).
#[track_caller]
fn has_gpu() -> bool {
    cena_testkit::gpu_or_skip(cena_render::Gpu::headless()).is_some()
}

/// A folder with a one-sphere scene (and its model from our generator).
fn scene_dir(model: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temp dir");
    let status = Command::new(env!("CARGO_BIN_EXE_generator"))
        .args(["sphere", "1", "10", "10", "sphere.3d"])
        .current_dir(dir.path())
        .status()
        .expect("run generator");
    assert!(status.success());
    let xml = format!(
        "<world>\n  <window width=\"64\" height=\"48\"/>\n  <camera>\n    <position x=\"0\" y=\"0\" z=\"5\"/>\n    <lookAt x=\"0\" y=\"0\" z=\"0\"/>\n  </camera>\n  <group>\n    <transform><rotate time=\"4\" x=\"0\" y=\"1\" z=\"0\"/></transform>\n    <models>\n      <model file=\"{model}\"/>\n    </models>\n  </group>\n</world>\n"
    );
    std::fs::write(dir.path().join("scene.xml"), xml).unwrap();
    dir
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn renders_a_png_at_the_window_size() {
    if !has_gpu() {
        return;
    }
    let dir = scene_dir("sphere.3d");
    let o = cena(&["render", "scene.xml", "-o", "out.png"], dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(dir.path().join("out.png")).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (64, 48));
    let centre = img.get_pixel(32, 24).0;
    assert!(centre[0] > 20, "the sphere is not drawn: centre {centre:?}");
    let o = cena(
        &[
            "render",
            "scene.xml",
            "-o",
            "big.png",
            "--width",
            "100",
            "--height",
            "80",
            "--axes",
            "--shading",
            "phong",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(dir.path().join("big.png")).unwrap();
    assert_eq!((img.width(), img.height()), (100, 80));
}

#[test]
fn frames_are_numbered_from_the_pattern() {
    if !has_gpu() {
        return;
    }
    let dir = scene_dir("sphere.3d");
    let o = cena(
        &[
            "render",
            "scene.xml",
            "-o",
            "f_%03d.png",
            "--frames",
            "3",
            "--fps",
            "2",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    for n in 0..3 {
        assert!(
            dir.path().join(format!("f_{n:03}.png")).is_file(),
            "frame {n} missing"
        );
    }
    assert!(!dir.path().join("f_003.png").exists());
}

#[test]
fn frames_without_a_pattern_is_a_usage_error() {
    let dir = scene_dir("sphere.3d");
    let o = cena(
        &["render", "scene.xml", "-o", "out.png", "--frames", "3"],
        dir.path(),
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("%04d"), "{}", stderr(&o));
}

#[test]
fn camera_overrides_and_outputs_are_checked_before_rendering() {
    let dir = scene_dir("sphere.3d");
    let cases: [(&[&str], &str); 10] = [
        (&["--fov", "0"], "between 0 and 180"),
        (&["--fov", "200"], "between 0 and 180"),
        (&["--fov=-30"], "between 0 and 180"),
        (&["--fov", "nan"], "between 0 and 180"),
        (
            &["--camera-position", "0,0,0"],
            "expected two different points",
        ),
        (&["--time", "1e300"], "too large"),
        (&["-o", "out.jpg"], "ending in .png"),
        (&["-o", "missing/out.png"], "does not exist"),
        (&["--background", "255,0,0"], "each from 0 to 1"),
        (
            &["-o", "f_%04d_%04d.png", "--frames", "2"],
            "one frame-number placeholder",
        ),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["render", "scene.xml"];
        if extra[0] != "-o" {
            args.extend(["-o", "out.png"]);
        }
        args.extend_from_slice(extra);
        let o = cena(&args, dir.path());
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(needle), "{extra:?}: {err:?} lacks {needle:?}");
        assert!(
            !dir.path().join("out.png").exists(),
            "{extra:?} wrote a file"
        );
        assert!(
            !dir.path().join("out.jpg").exists(),
            "{extra:?} wrote a file"
        );
    }
}

#[test]
fn a_missing_model_fails_with_its_line_and_leaves_no_file() {
    if !has_gpu() {
        return;
    }
    let dir = scene_dir("ghost.3d");
    let o = cena(&["render", "scene.xml", "-o", "out.png"], dir.path());
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("ghost.3d") && err.contains("scene.xml:10:"),
        "{err}"
    );
    assert_eq!(
        err.trim()
            .lines()
            .filter(|l| l.starts_with("error"))
            .count(),
        1,
        "{err}"
    );
    assert!(!dir.path().join("out.png").exists());
    let o = cena(
        &["render", "scene.xml", "-o", "out.png", "--keep-going"],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("ghost.3d"),
        "no warning: {}",
        stderr(&o)
    );
    assert!(dir.path().join("out.png").is_file());
}

#[test]
fn a_missing_texture_is_warned_about_once_with_its_line() {
    if !has_gpu() {
        return;
    }
    let dir = scene_dir("sphere.3d\"><texture file=\"nope.jpg\"/></model><model file=\"sphere.3d");
    let o = cena(&["render", "scene.xml", "-o", "out.png"], dir.path());
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    let mentions: Vec<_> = err
        .lines()
        .filter(|l| l.contains("nope.jpg") && l.contains("warning:"))
        .collect();
    assert_eq!(mentions.len(), 1, "one warning, not one per stage: {err}");
    assert!(
        mentions[0].starts_with("scene.xml:10:") && mentions[0].contains("warning:"),
        "{err}"
    );
    assert!(
        !err.contains('\u{1b}'),
        "no colour codes when stderr is not a terminal: {err:?}"
    );
    assert!(dir.path().join("out.png").exists());
}

#[test]
fn load_errors_start_with_the_place_and_say_the_reason_once() {
    let dir = scene_dir("ghost.3d");
    let o = cena(&["render", "nothere.xml", "-o", "out.png"], dir.path());
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.starts_with("error: nothere.xml: cannot read the scene file"),
        "{err}"
    );
    assert_eq!(
        err.matches("os error").count(),
        1,
        "the reason is said once: {err}"
    );
    let o = cena(&["render", "scene.xml", "-o", "out.png"], dir.path());
    let err = stderr(&o);
    assert!(
        err.starts_with("error: scene.xml:10:"),
        "no prefix before the place: {err}"
    );
}

/// A scene without a single model renders (the background), but says why
/// the picture is empty; a scene with models says nothing of the kind.
#[test]
fn a_scene_without_models_is_drawn_with_a_warning() {
    if !has_gpu() {
        return;
    }
    let dir = scene_dir("sphere.3d");
    let o = cena(&["render", "scene.xml", "-o", "full.png"], dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("no models"), "{}", stderr(&o));
    // <model> written outside <models>: the loader warns about the tag, and
    // the scene ends up with nothing to draw.
    std::fs::write(
        dir.path().join("empty.xml"),
        "<world>\n  <window width=\"32\" height=\"24\"/>\n  <group>\n    <model file=\"sphere.3d\"/>\n  </group>\n</world>\n",
    )
    .unwrap();
    let o = cena(&["render", "empty.xml", "-o", "empty.png"], dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("empty.xml: warning: the scene has no models"),
        "{}",
        stderr(&o)
    );
    assert!(dir.path().join("empty.png").is_file());
}

/// `file="."` in a scene given by a bare name (the usual `cena render
/// scene.xml`) names the scene's folder: said so, not "not found: " with
/// an empty name.
#[test]
fn the_scenes_own_folder_as_a_model_is_named() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(
        dir.path().join("dot.xml"),
        "<world>\n  <group>\n    <models><model file=\".\"/></models>\n  </group>\n</world>\n",
    )
    .unwrap();
    let o = cena(&["render", "dot.xml", "-o", "out.png"], dir.path());
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("dot.xml:3:20: . is a folder, not a model file"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.path().join("out.png").exists());
}

/// Without `XDG_RUNTIME_DIR` (CI, containers, ssh), a headless render says
/// nothing on stderr: Mesa's device-selection layer, which would connect to
/// Wayland and complain, is kept out of headless commands.
#[test]
fn a_headless_render_without_xdg_runtime_dir_prints_nothing() {
    if !has_gpu() {
        return;
    }
    let dir = scene_dir("sphere.3d");
    for args in [
        &["render", "scene.xml", "-o", "out.png"][..],
        &[
            "bench",
            "scene.xml",
            "--frames",
            "2",
            "--warmup",
            "0",
            "--width",
            "32",
            "--height",
            "32",
        ][..],
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_cena"))
            .args(args)
            .current_dir(dir.path())
            .env_remove("XDG_RUNTIME_DIR")
            .env_remove("WAYLAND_DISPLAY")
            .env_remove("NODEVICE_SELECT")
            .output()
            .expect("run cena");
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        assert!(
            o.stderr.is_empty(),
            "{args:?} wrote to stderr: {}",
            stderr(&o)
        );
    }
}

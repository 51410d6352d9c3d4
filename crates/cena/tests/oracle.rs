//! cena's looks against an independent oracle. `tests/oracle/ffgl.py` draws
//! each scene of `tests/oracle/scenes/` with real fixed-function OpenGL
//! (PyOpenGL on Mesa's llvmpipe, through EGL) in the GL state a look names;
//! `cena render --look L` must give the same picture within [`TOLERANCE`],
//! and must *not* match the other look's picture, so a wrong rule fails.
//!
//! Each scene's comments name the generator commands for its models; they
//! are run into a temporary folder with the scene. Skips (with a message)
//! where there is no GPU adapter for cena or no GL context for the oracle
//! (no PyOpenGL, no EGL), unless `CENA_REQUIRE_GPU` is set, as in CI.
//! `CENA_PYTHON` names the interpreter (default `python3`).

use std::path::{Path, PathBuf};
use std::process::Command;

use cena_compare::{RgbaImage, Stats, Tolerance, check_match, compare_with_slack};

/// llvmpipe (GL) and lavapipe (Vulkan) share Mesa's rasteriser and
/// texture sampler, so the same triangles cover the same pixels and the
/// same texels are fetched; what differs is arithmetic: GL's fixed-function
/// lighting is Mesa's own generated vertex program, cena's is WGSL, so a
/// vertex colour may round the other way. Measured on every scene here
/// under both looks: at most 1/255 anywhere, mean at most 0.00025
/// (textures included, with and without mipmaps, even where the checker
/// aliases). The bars leave room for rounding and a few edge
/// pixels, and no more: a rule that changes one small sphere's shading
/// (about 0.5 % of the picture) fails, and each scene's two looks differ
/// by 5 to 300 times the mean and 24 to 260 times the pixel share allowed
/// (checked below, so every scene can fail).
///
/// The scenes' spheres are sized so that cena's automatic level of detail
/// keeps the full mesh (a coarser sphere is Gouraud-shaded differently:
/// up to 7/255 inside the sphere) and no sphere is drawn as an impostor.
const TOLERANCE: Tolerance = Tolerance {
    max_mean_abs: 0.001,
    max_fraction_differing: 0.002,
    channel_slack: 2,
};

/// The size of most comparisons; the 2021 defaults' scene is also drawn at
/// its window's size.
const SIZE: (u32, u32) = (320, 240);

const LOOKS: [&str; 2] = ["2021", "course"];

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scenes() -> PathBuf {
    workspace().join("tests/oracle/scenes")
}

fn python() -> String {
    std::env::var("CENA_PYTHON").unwrap_or_else(|_| "python3".into())
}

fn evidence_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("oracle")
}

/// Whether both renderers can run here; says why not, or panics when
/// `CENA_REQUIRE_GPU` is set.
fn ready() -> bool {
    if cena_testkit::gpu_or_skip(cena_render::Gpu::headless()).is_none() {
        return false;
    }
    let probe = Command::new(python())
        .arg(workspace().join("tests/oracle/ffgl.py"))
        .arg("--probe")
        .output();
    let why = match probe {
        Ok(o) if o.status.success() => return true,
        Ok(o) => String::from_utf8_lossy(&o.stderr).trim().to_string(),
        Err(e) => format!("cannot run {}: {e}", python()),
    };
    if cena_testkit::gpu_required() {
        panic!("the GL oracle cannot run ({why}); it needs PyOpenGL and Mesa's EGL");
    }
    eprintln!(
        "skipping: the GL oracle cannot run ({why}); pip install PyOpenGL, or set CENA_REQUIRE_GPU to fail instead"
    );
    false
}

/// A temporary folder with the scene, the textures and the models its
/// comments' `generator …` lines make.
fn workdir(scene: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temp dir");
    let xml = std::fs::read_to_string(scenes().join(scene)).expect("read scene");
    std::fs::write(dir.path().join(scene), &xml).unwrap();
    for e in std::fs::read_dir(scenes()).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "png") {
            std::fs::copy(&p, dir.path().join(p.file_name().unwrap())).unwrap();
        }
    }
    let commands = xml
        .lines()
        .filter_map(|l| l.trim().strip_prefix("generator "))
        .map(|l| {
            l.trim_end_matches("-->")
                .split_whitespace()
                .collect::<Vec<_>>()
        });
    for args in commands {
        let o = Command::new(env!("CARGO_BIN_EXE_generator"))
            .args(&args)
            .current_dir(dir.path())
            .output()
            .expect("run generator");
        assert!(
            o.status.success(),
            "{scene}: generator {}: {}",
            args.join(" "),
            String::from_utf8_lossy(&o.stderr)
        );
    }
    dir
}

fn size_args(size: Option<(u32, u32)>) -> Vec<String> {
    match size {
        Some((w, h)) => vec![
            "--width".into(),
            w.to_string(),
            "--height".into(),
            h.to_string(),
        ],
        None => vec![],
    }
}

fn load(path: &Path) -> RgbaImage {
    cena_compare::load_rgba(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The oracle's picture of `scene` under `look`, after `frames` frames.
fn oracle(dir: &Path, scene: &str, look: &str, size: Option<(u32, u32)>, frames: u32) -> RgbaImage {
    let out = dir.join(format!("oracle-{look}-{frames}.png"));
    let o = Command::new(python())
        .arg(workspace().join("tests/oracle/ffgl.py"))
        .args([scene, "--look", look, "--frames", &frames.to_string(), "-o"])
        .arg(&out)
        .args(size_args(size))
        .current_dir(dir)
        .output()
        .expect("run the oracle");
    assert!(
        o.status.success(),
        "oracle {scene} --look {look}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    load(&out)
}

/// `cena render` of `scene`, with `--look` when given.
fn cena(dir: &Path, scene: &str, look: Option<&str>, size: Option<(u32, u32)>) -> RgbaImage {
    let out = dir.join(format!("cena-{}.png", look.unwrap_or("default")));
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_cena"));
    cmd.args(["render", scene, "-o"]).arg(&out);
    if let Some(look) = look {
        cmd.args(["--look", look]);
    }
    let o = cmd
        .args(size_args(size))
        .current_dir(dir)
        .output()
        .expect("run cena");
    assert!(
        o.status.success(),
        "cena render {scene} --look {look:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    load(&out)
}

fn stats_line(s: &Stats) -> String {
    format!(
        "mean abs {:.5}, {:.3}% of pixels off by more than {}/255, max {:.3}",
        s.mean_abs,
        s.fraction_differing * 100.0,
        TOLERANCE.channel_slack,
        s.max_abs
    )
}

/// Whether `a` and `b` match within the tolerance (without writing
/// evidence: used where a match is the failure).
fn matches(a: &RgbaImage, b: &RgbaImage) -> (bool, String) {
    match compare_with_slack(a, b, TOLERANCE.channel_slack) {
        Ok(s) => (
            s.mean_abs <= TOLERANCE.max_mean_abs
                && s.fraction_differing <= TOLERANCE.max_fraction_differing,
            stats_line(&s),
        ),
        Err(e) => (false, e.to_string()),
    }
}

fn dialect_look(dir: &Path, scene: &str) -> &'static str {
    let xml = std::fs::read_to_string(dir.join(scene)).unwrap();
    if xml.contains("<world") {
        "course"
    } else {
        "2021"
    }
}

/// Renders `scene` under both looks with both renderers (and with no
/// `--look`, which must give the dialect's look) and reports every
/// difference at once.
fn check_scene(scene: &str) {
    if !ready() {
        return;
    }
    let work = workdir(scene);
    let dir = work.path();
    let stem = scene.trim_end_matches(".xml");
    let expected: Vec<RgbaImage> = LOOKS
        .iter()
        .map(|l| oracle(dir, scene, l, Some(SIZE), 3))
        .collect();
    // A scene whose two looks agree could not catch a wrong look.
    let (same, how) = matches(&expected[0], &expected[1]);
    assert!(
        !same,
        "{scene}: the oracle's 2021 and course pictures agree ({how}); the scene tests nothing"
    );
    let mut failures = Vec::new();
    for (i, look) in LOOKS.iter().enumerate() {
        let actual = cena(dir, scene, Some(look), Some(SIZE));
        let name = format!("{stem}-{look}");
        match check_match(&name, &actual, &expected[i], &TOLERANCE, &evidence_dir()) {
            Ok(s) => eprintln!(
                "{scene} --look {look}: matches the oracle: {}",
                stats_line(&s)
            ),
            Err(e) => failures.push(format!("--look {look}: {e}")),
        }
        let other = LOOKS[1 - i];
        let (same, how) = matches(&actual, &expected[1 - i]);
        if same {
            failures.push(format!(
                "--look {look} also matches the oracle's {other} picture ({how}): the looks are not told apart"
            ));
        }
    }
    let default = dialect_look(dir, scene);
    let i = LOOKS.iter().position(|l| *l == default).unwrap();
    let actual = cena(dir, scene, None, Some(SIZE));
    if let Err(e) = check_match(
        &format!("{stem}-no-flag"),
        &actual,
        &expected[i],
        &TOLERANCE,
        &evidence_dir(),
    ) {
        failures.push(format!("no --look (should be {default}): {e}"));
    }
    assert!(
        failures.is_empty(),
        "{scene} against the GL oracle:\n  {}",
        failures.join("\n  ")
    );
}

#[test]
fn colour_is_state_across_siblings_and_children() {
    check_scene("color-state.xml");
}

#[test]
fn colour_above_one_saturates_after_lighting() {
    check_scene("color-saturate.xml");
}

#[test]
fn colour_replaces_the_model_ambient_and_diffuse() {
    check_scene("color-replaces-material.xml");
}

#[test]
fn the_last_colour_wraps_around_to_the_next_frame() {
    check_scene("color-wraparound.xml");
    if !ready() {
        return;
    }
    // The first frame alone (first sphere white) is the wrong picture.
    let work = workdir("color-wraparound.xml");
    let first = oracle(work.path(), "color-wraparound.xml", "2021", Some(SIZE), 1);
    let actual = cena(
        work.path(),
        "color-wraparound.xml",
        Some("2021"),
        Some(SIZE),
    );
    let (same, how) = matches(&actual, &first);
    assert!(
        !same,
        "cena's 2021 picture matches the oracle's first frame ({how}), not the steady state"
    );
}

#[test]
fn global_ambient_in_a_2021_scene() {
    check_scene("ambient-only.xml");
}

#[test]
fn global_ambient_in_a_world_scene() {
    check_scene("ambient-only-world.xml");
}

#[test]
fn scaled_models_in_a_2021_scene() {
    check_scene("scale-2021.xml");
}

#[test]
fn scaled_models_in_a_world_scene() {
    check_scene("scale-world.xml");
}

#[test]
fn texture_filters_at_a_grazing_angle_in_a_world_scene() {
    check_scene("texture-grazing.xml");
}

#[test]
fn texture_filters_at_a_grazing_angle_in_a_2021_scene() {
    check_scene("texture-grazing-2021.xml");
}

#[test]
fn specular_and_shininess_in_a_world_scene() {
    check_scene("specular.xml");
}

#[test]
fn specular_and_shininess_in_a_2021_scene() {
    check_scene("specular-2021.xml");
}

#[test]
fn spot_light_in_a_world_scene() {
    check_scene("spot.xml");
}

#[test]
fn spot_light_in_a_2021_scene() {
    check_scene("spot-2021.xml");
}

/// The 2021 defaults: no `<window>` (1366×768) and no `<camera>`, drawn at
/// the default size with no flag at all, besides the looks at 320×240.
#[test]
fn the_2021_default_camera_and_window() {
    let scene = "default-camera.xml";
    check_scene(scene);
    if !ready() {
        return;
    }
    let work = workdir(scene);
    let expected = oracle(work.path(), scene, "2021", None, 3);
    let actual = cena(work.path(), scene, None, None);
    assert_eq!(actual.dimensions(), (1366, 768), "cena's default window");
    assert_eq!(
        expected.dimensions(),
        (1366, 768),
        "the oracle's default window"
    );
    if let Err(e) = check_match(
        "default-camera-1366x768",
        &actual,
        &expected,
        &TOLERANCE,
        &evidence_dir(),
    ) {
        panic!("{e}");
    }
}

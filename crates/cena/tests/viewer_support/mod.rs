//! Shared by the viewer's window tests: a display (the caller's, or an
//! Xvfb started through `xvfb-run`), small generated scenes, and image
//! checks that explain what differed.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::Mutex;

use cena_compare::{RgbaImage, Tolerance};

/// One window at a time: the machine has two cores, and parallel software
/// rendering would only make each run slower.
static WINDOW: Mutex<()> = Mutex::new(());

/// The same renderer drawing the same frame into a window-format target
/// and an offscreen one: a few pixels may round differently.
pub const SAME_FRAME: Tolerance = Tolerance {
    max_mean_abs: 0.003,
    max_fraction_differing: 0.005,
    channel_slack: 2,
};

pub const WIDTH: u32 = 256;

/// How to reach a display: run directly when `DISPLAY` is set, else wrap
/// in `xvfb-run` (24-bit: at 16 there is no surface format). `None` (and a
/// message) when neither is possible, so the caller skips; under
/// `CENA_REQUIRE_DISPLAY` the test fails instead.
#[track_caller]
pub fn display() -> Option<Vec<String>> {
    if cena_testkit::display_set() {
        return Some(Vec::new());
    }
    if cena_testkit::on_path("xvfb-run") && cena_testkit::on_path("Xvfb") {
        Some(
            ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"]
                .map(String::from)
                .to_vec(),
        )
    } else {
        cena_testkit::Need::Display
            .missing("no DISPLAY, and no xvfb-run and Xvfb on PATH to start one");
        None
    }
}

pub fn cena() -> &'static str {
    env!("CARGO_BIN_EXE_cena")
}

/// A command for `program` on the display `wrap` (from [`display`]): the
/// program itself, or `xvfb-run ... program`.
pub fn on_display(wrap: &[String], program: &str) -> Command {
    match wrap.split_first() {
        Some((first, rest)) => {
            let mut c = Command::new(first);
            c.args(rest).arg(program);
            c
        }
        None => Command::new(program),
    }
}

/// Runs `cena view ARGS` in `dir` on the display; the output is returned
/// whatever the exit status.
pub fn view(wrap: &[String], dir: &Path, args: &[&str]) -> Output {
    let _one = WINDOW.lock().unwrap_or_else(|e| e.into_inner());
    on_display(wrap, cena())
        .current_dir(dir)
        .arg("view")
        .args(args)
        .arg("--no-vsync")
        .output()
        .expect("cannot start cena view")
}

/// Runs `cena view scene.xml` in `dir` for `frames` frames, driven by the
/// input script `script` (a file in `dir`), saving the last frame as
/// `screenshot`, and insists on success (`what` names the run when not).
pub fn view_scripted(
    wrap: &[String],
    dir: &Path,
    frames: u32,
    script: &str,
    screenshot: &str,
    what: &str,
) -> Output {
    let frames = frames.to_string();
    let out = view(
        wrap,
        dir,
        &[
            "scene.xml",
            "--frames",
            &frames,
            "--script",
            script,
            "--screenshot",
            screenshot,
        ],
    );
    assert_ok(&out, what);
    out
}

/// Runs `cena ARGS` (no window) in `dir` and insists on success.
pub fn cena_ok(dir: &Path, args: &[&str]) -> Output {
    let out = Command::new(cena())
        .current_dir(dir)
        .args(args)
        .output()
        .expect("cannot start cena");
    assert_ok(&out, &format!("cena {}", args.join(" ")));
    out
}

pub fn assert_ok(out: &Output, what: &str) {
    assert!(
        out.status.success(),
        "{what} failed with {}\nstdout:\n{}\nstderr:\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A folder with `sphere.3d` (radius 1) and `box.3d` (side 1), generated
/// by the real generator.
pub fn models() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temp dir");
    cena_ok(
        dir.path(),
        &["generate", "sphere", "1", "16", "12", "sphere.3d"],
    );
    cena_ok(dir.path(), &["generate", "box", "1", "2", "box.3d"]);
    dir
}

/// [`models`] plus `scene.xml`: the [`scene_xml`] scene seen from [`FRONT`].
pub fn front_scene() -> tempfile::TempDir {
    let dir = models();
    write(dir.path(), "scene.xml", &scene_xml(FRONT, ""));
    dir
}

/// A lit course scene: a sphere at the origin, and a box that orbits it
/// (one turn every 4 s) so the time of a frame shows in the picture.
/// `extra` is inserted as one more top-level group.
pub fn scene_xml(camera: &str, extra: &str) -> String {
    format!(
        r#"<world>
  <window width="{WIDTH}" height="{WIDTH}"/>
  <camera>
    <position {camera}/>
    <lookAt x="0" y="0" z="0"/>
    <up x="0" y="1" z="0"/>
    <projection fov="60" near="1" far="1000"/>
  </camera>
  <lights> <light type="point" posx="4" posy="6" posz="8"/> </lights>
  <group>
    <models>
      <model file="sphere.3d"> <color> <diffuse R="200" G="120" B="40"/> </color> </model>
    </models>
    <group>
      <transform> <rotate time="4" x="0" y="1" z="0"/> <translate x="2.5" y="0" z="0"/> </transform>
      <models> <model file="box.3d"> <color> <diffuse R="60" G="160" B="220"/> </color> </model> </models>
    </group>
  </group>
  {extra}
</world>
"#
    )
}

pub const FRONT: &str = r#"x="0" y="0" z="10""#;

pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write test file");
    p
}

pub fn load(path: &Path) -> RgbaImage {
    cena_compare::load_rgba(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

/// Renders headless with `cena render` and returns the image.
pub fn render(dir: &Path, scene: &str, out: &str, extra: &[&str]) -> RgbaImage {
    let mut args = vec!["render", scene, "-o", out];
    args.extend_from_slice(extra);
    cena_ok(dir, &args);
    load(&dir.join(out))
}

/// Panics with the comparison's explanation (and evidence files kept in
/// `target/viewer-test-failures`) when the images differ beyond `tol`.
pub fn assert_matches(name: &str, actual: &RgbaImage, expected: &RgbaImage, tol: &Tolerance) {
    let evidence = Path::new(env!("CARGO_TARGET_TMPDIR")).join("viewer-test-failures");
    if let Err(msg) = cena_compare::check_match(name, actual, expected, tol, &evidence) {
        panic!("{msg}");
    }
}

/// Fraction of pixels that are not the black background.
pub fn coverage(img: &RgbaImage) -> f64 {
    let lit = img
        .pixels()
        .filter(|p| p.0[..3].iter().any(|&c| c > 8))
        .count();
    lit as f64 / (img.width() * img.height()) as f64
}

/// The top `rows` rows of an image, for comparing above the error banner.
pub fn top(img: &RgbaImage, rows: u32) -> RgbaImage {
    image::imageops::crop_imm(img, 0, 0, img.width(), rows).to_image()
}

//! `cena demo` without a display renders the solar system to a PNG and says
//! so; with bad arguments it fails with a one-line message.

use std::process::Command;

fn cena() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_cena"));
    c.env_remove("DISPLAY").env_remove("WAYLAND_DISPLAY");
    c
}

#[test]
fn without_a_display_the_demo_writes_a_png_and_says_so() {
    if cena_testkit::gpu_or_skip(cena_render::Gpu::headless()).is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("demo.png");
    // Run from the workspace root, as the README does.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let run = cena()
        .current_dir(&root)
        .args(["demo", "--width", "320", "--height", "180", "-o"])
        .arg(&out)
        .output()
        .expect("cena runs");
    let stdout = String::from_utf8_lossy(&run.stdout);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "demo failed:\n{stdout}\n{stderr}");
    assert!(stdout.contains("no display"), "does not say why: {stdout}");
    assert!(
        stdout.contains(&out.display().to_string()),
        "does not say where: {stdout}"
    );
    assert!(
        stdout.contains("Rendered scenes/solar-system.xml "),
        "the scene's path is not the tidy one a user would write: {stdout}"
    );
    let img = image::open(&out).expect("a readable PNG").to_rgba8();
    assert_eq!(img.dimensions(), (320, 180));
    let lit = img.pixels().filter(|p| p.0[0] > 100).count();
    assert!(
        lit > 50,
        "the demo image is nearly black ({lit} bright pixels)"
    );
}

#[test]
fn a_missing_scene_fails_with_its_name_and_leaves_no_file() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("demo.png");
    let run = cena()
        .args(["demo", "--scene", "no/such/scene.xml", "-o"])
        .arg(&out)
        .output()
        .expect("cena runs");
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(!run.status.success());
    assert!(stderr.contains("no/such/scene.xml"), "{stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "not one line: {stderr}");
    assert!(!out.exists());
}

#[test]
fn a_negative_time_is_a_usage_error() {
    let run = cena()
        .args(["demo", "--png", "--time=-1"])
        .output()
        .expect("cena runs");
    assert_eq!(
        run.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(String::from_utf8_lossy(&run.stderr).contains("--time"));
}

//! `cena view` failures that happen before any window: they must exit
//! non-zero with one clear line, on any machine.

mod viewer_support;

use std::process::Command;
use viewer_support::*;

fn run(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    Command::new(cena())
        .current_dir(dir)
        .args(args)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .unwrap()
}

#[test]
fn a_bad_script_names_its_line_and_column() {
    let dir = models();
    write(dir.path(), "scene.xml", &scene_xml(FRONT, ""));
    write(dir.path(), "keys.txt", "0 key F\n10 drag 1,2 3;4\n");
    let out = run(dir.path(), &["view", "scene.xml", "--script", "keys.txt"]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let err = stderr(&out);
    assert!(
        err.contains("keys.txt:2:13: expected a pixel X,Y, found '3;4'"),
        "{err}"
    );
}

#[test]
fn a_bad_scene_is_reported_before_opening_a_window() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "scene.xml", "<world>\n  <group>\n</world>\n");
    let out = run(dir.path(), &["view", "scene.xml"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("scene.xml:"), "{}", stderr(&out));
}

#[test]
fn no_display_is_a_clear_error() {
    let dir = models();
    write(dir.path(), "scene.xml", &scene_xml(FRONT, ""));
    let out = run(dir.path(), &["view", "scene.xml", "--frames", "1"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("cannot open a window"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn bad_arguments_are_usage_errors() {
    let dir = models();
    write(dir.path(), "scene.xml", &scene_xml(FRONT, ""));
    let out = run(dir.path(), &["view", "scene.xml", "--frames", "0"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let out = run(dir.path(), &["view", "scene.xml", "--time", "-1"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let engine = env!("CARGO_BIN_EXE_engine");
    let out = Command::new(engine)
        .current_dir(dir.path())
        .args(["scene.xml", "--render", "x.png", "--script", "k.txt"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(!dir.path().join("x.png").exists());
    // The window's own flags, present path and levers are refused too.
    for flags in [
        &["--window-shot", "w.png"][..],
        &["--present", "surface"],
        &["--no-lod"],
    ] {
        let out = Command::new(engine)
            .current_dir(dir.path())
            .args(["scene.xml", "--render", "x.png"])
            .args(flags)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{flags:?}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("is for the window; with --render the image goes to x.png"),
            "{flags:?}: {}",
            stderr(&out)
        );
        assert!(!dir.path().join("x.png").exists());
    }
    // Frames need a numbered name; the message names engine's own flag.
    let out = Command::new(engine)
        .current_dir(dir.path())
        .args(["scene.xml", "--render", "x.png", "--frames", "2"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("--frames needs a --render pattern such as out_%04d.png"),
        "{}",
        stderr(&out)
    );
    let out = Command::new(engine)
        .current_dir(dir.path())
        .args(["scene.xml", "--render", "m_%d_%d.png", "--frames", "2"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("--render m_%d_%d.png: expected one frame-number placeholder"),
        "{}",
        stderr(&out)
    );
    assert!(!dir.path().join("x.png").exists());
}

//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::Path;

use cena_scene::{LoadOptions, Scene, SceneError};

/// Loads a string as `name` in a temporary-free way, without file checks.
pub fn parse(xml: &str) -> Result<Scene, SceneError> {
    cena_scene::load_str_with(xml, Path::new("t.xml"), &LoadOptions { check_files: false })
}

/// Loads a string that must succeed, printing the error if not.
pub fn ok(xml: &str) -> Scene {
    parse(xml).unwrap_or_else(|e| panic!("expected the scene to load, got: {e}"))
}

/// Asserts the load fails with a message at `line` containing `needle`.
pub fn fails_at(xml: &str, line: u32, needle: &str) -> SceneError {
    let e = match parse(xml) {
        Ok(_) => panic!("expected an error containing {needle:?} at line {line}, but it loaded"),
        Err(e) => e,
    };
    let msg = e.to_string();
    let prefix = format!("t.xml:{line}:");
    assert!(
        msg.starts_with(&prefix),
        "expected the error at line {line}, got: {msg}"
    );
    assert!(msg.contains(needle), "expected {needle:?} in: {msg}");
    e
}

/// Whether two floats are within `eps`.
pub fn close(a: f32, b: f32, eps: f32) -> bool {
    (a - b).abs() <= eps
}

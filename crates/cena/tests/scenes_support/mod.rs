//! Shared by the `scenes_*` tests: where the committed scenes are, loading
//! them strictly, and a GPU when there is one.
#![allow(dead_code)] // each test binary uses a different part

use std::path::{Path, PathBuf};

use cena_scene::Scene;

/// The workspace's `scenes/` folder.
pub fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes")
}

/// Every scene file under `scenes/`, sorted, except `scenes/tests/`: those
/// are the loader's own test inputs, some of them deliberately wrong.
pub fn all_scenes() -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![scenes_dir()];
    while let Some(dir) = stack.pop() {
        let entries = std::fs::read_dir(&dir)
            .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()));
        for e in entries {
            let path = e.expect("a directory entry").path();
            if path.is_dir() {
                if path.file_name().is_some_and(|n| n != "tests") {
                    stack.push(path);
                }
            } else if path.extension().is_some_and(|x| x == "xml") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// Loads a scene, failing the test with the loader's message on an error
/// and with every warning listed if there is any.
pub fn load_clean(path: &Path) -> Scene {
    let scene = cena_scene::load(path).unwrap_or_else(|e| panic!("{}", e.render()));
    let warnings: Vec<String> = scene.warnings.iter().map(|w| w.render()).collect();
    assert!(
        warnings.is_empty(),
        "{} loads with warnings:\n{}",
        path.display(),
        warnings.join("\n")
    );
    scene
}

/// The headless GPU, or `None` (after saying so) when there is no adapter,
/// unless `CENA_REQUIRE_GPU` is set.
#[track_caller]
pub fn gpu() -> Option<cena_render::Gpu> {
    cena_testkit::gpu_or_skip(cena_render::Gpu::headless())
}

/// Where failing image tests leave their evidence.
pub fn evidence_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("scenes")
}

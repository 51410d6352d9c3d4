//! Helpers shared by the edit tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use cena_scene::{LoadOptions, Scene, Span};

/// Loads without checking model files (the tests' scenes sit in temporary
/// folders without their models).
pub fn load(path: &Path) -> Scene {
    cena_scene::load_with(path, &LoadOptions { check_files: false })
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The scene with every span, warning and source list blanked: what an
/// edit must keep, whatever lines moved.
pub fn shape(mut s: Scene) -> Scene {
    let blank = Span {
        file: PathBuf::new().into(),
        line: 0,
        col: 0,
    };
    for n in &mut s.nodes {
        n.span = blank.clone();
        for m in &mut n.models {
            m.span = blank.clone();
        }
    }
    for f in s.meshes.iter_mut().chain(s.textures.iter_mut()) {
        f.span = blank.clone();
    }
    s.warnings.clear();
    s.sources.clear();
    s
}

/// Writes `text` as `name` in `dir` and returns its path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    if let Some(d) = p.parent() {
        std::fs::create_dir_all(d).unwrap();
    }
    std::fs::write(&p, text).unwrap();
    p
}

/// The lines that differ between two texts of the same line count.
pub fn changed_lines(a: &str, b: &str) -> Vec<(String, String)> {
    assert_eq!(a.lines().count(), b.lines().count(), "line count changed");
    a.lines()
        .zip(b.lines())
        .filter(|(x, y)| x != y)
        .map(|(x, y)| (x.to_string(), y.to_string()))
        .collect()
}

//! cena-view stays runnable in a browser: its sources use no files, no
//! threads, no blocking and no `std::time::Instant` (which panics on
//! wasm32-unknown-unknown), and its manifest names none of the native-only
//! crates. `cargo check -p cena-view --target wasm32-unknown-unknown`
//! proves it compiles; this catches the runtime traps that compile anyway.

use std::path::Path;

fn sources(dir: &Path, out: &mut Vec<(String, String)>) {
    for entry in std::fs::read_dir(dir).expect("src is readable") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).expect("utf-8 source");
            out.push((path.display().to_string(), text));
        }
    }
}

#[test]
fn the_sources_use_nothing_a_browser_lacks() {
    let mut files = Vec::new();
    sources(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    assert!(files.len() > 10, "found only {} sources", files.len());
    let banned = [
        "std::fs",
        "std::thread",
        "std::time::Instant",
        "SystemTime",
        "std::process",
        "std::env",
        "pollster",
        "notify::",
        "anyhow",
        "rayon",
    ];
    for (path, text) in &files {
        for word in banned {
            assert!(!text.contains(word), "{path} uses {word}");
        }
    }
}

#[test]
fn the_manifest_has_no_native_only_dependency() {
    let manifest =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml"))
            .expect("manifest");
    let deps = manifest
        .split("[dependencies]")
        .nth(1)
        .and_then(|s| s.split("\n[").next())
        .expect("a [dependencies] table");
    for name in [
        "pollster",
        "notify",
        "clap",
        "rayon",
        "anyhow",
        "cena-edit",
        "tiny_http",
    ] {
        assert!(
            !deps.lines().any(|l| l.trim_start().starts_with(name)),
            "cena-view depends on {name}"
        );
    }
}

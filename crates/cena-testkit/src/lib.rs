//! Helpers every crate's tests need in the same form, so that the rule for
//! "where are the course files" and "may this test skip without a GPU" is
//! written once: tests of several crates read the official course folder,
//! and the GPU tests must be forced to fail on machines that have one.
//!
//! Dev-dependency only; nothing here belongs in a shipped binary.

use std::fmt::Display;
use std::path::{Path, PathBuf};

/// The shared folder: `CENA_SHARED`, else `<workspace root>/../shared`.
pub fn shared_dir() -> PathBuf {
    std::env::var_os("CENA_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("../shared"))
}

/// The workspace root (this crate sits at `crates/cena-testkit`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The official course folder, or `None` after saying that the caller
/// skips, so a checkout without the course files still passes its tests.
pub fn course() -> Option<PathBuf> {
    let dir = shared_dir().join("course");
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!(
            "skipping: no course files at {} (set CENA_SHARED)",
            dir.display()
        );
        None
    }
}

/// One file of the course folder (`rel` below it), or `None` after saying
/// that the caller skips.
pub fn course_file(rel: &str) -> Option<PathBuf> {
    let path = shared_dir().join("course").join(rel);
    if path.is_file() {
        Some(path)
    } else {
        eprintln!("skipping: {} not found (set CENA_SHARED)", path.display());
        None
    }
}

/// Whether a missing GPU adapter must fail the test instead of skipping
/// it: `CENA_REQUIRE_GPU` is set (on machines known to have one, so a
/// broken adapter does not pass as "skipped").
pub fn gpu_required() -> bool {
    std::env::var_os("CENA_REQUIRE_GPU").is_some()
}

/// The opened GPU, or `None` after saying that the caller skips; panics
/// instead when [`gpu_required`].
pub fn gpu_or_skip<T, E: Display>(opened: Result<T, E>) -> Option<T> {
    match opened {
        Ok(gpu) => Some(gpu),
        Err(e) if !gpu_required() => {
            eprintln!("skipping: no GPU adapter ({e:#}); set CENA_REQUIRE_GPU to fail instead");
            None
        }
        Err(e) => panic!("no GPU adapter: {e:#}"),
    }
}

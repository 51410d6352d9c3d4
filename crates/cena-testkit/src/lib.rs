//! Helpers every crate's tests need in the same form, so that the rule for
//! "where are the course files" and "may this test skip" is written once.
//!
//! A test that needs something the machine may lack — a GPU adapter, a
//! display, the course files — asks for it here, through [`Need`]. When it
//! is missing the test prints one `skipping: …` line and returns, unless
//! the resource's `CENA_REQUIRE_*` variable is set: then the test fails,
//! naming what is missing and the variable that demanded it. CI sets all
//! four (`.ci/run`), so a broken adapter, a missing Xvfb or a wrong
//! `CENA_SHARED` cannot pass there as "skipped".
//!
//! | need | variable | what counts as present |
//! |---|---|---|
//! | [`Need::Gpu`] | `CENA_REQUIRE_GPU` | an adapter opens (lavapipe or llvmpipe is enough), with the capabilities the test asks for |
//! | [`Need::Display`] | `CENA_REQUIRE_DISPLAY` | `DISPLAY` is set, or Xvfb can be started |
//! | [`Need::Course`] | `CENA_REQUIRE_COURSE` | `$CENA_SHARED/course` (default `../shared/course`) holds the file |
//! | [`Need::Browser`] | `CENA_REQUIRE_BROWSER` | the browser build (`web/dist`, from `scripts/build-web.sh`), node with `web/tests/node_modules` (`npm ci`), and chromium |
//!
//! A variable demands its resource when it is set to anything but the
//! empty string or `0`.
//!
//! Dev-dependency only; nothing here belongs in a shipped binary.

pub mod lenient;
pub mod tally;

use std::fmt::Display;
use std::path::{Path, PathBuf};

/// Something a test needs that a machine may lack.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Need {
    /// A GPU adapter (Mesa's lavapipe or llvmpipe is enough).
    Gpu,
    /// A display for a window: `DISPLAY`, or an Xvfb the test starts.
    Display,
    /// The official course files under `CENA_SHARED`.
    Course,
    /// The browser build, node with puppeteer-core, and a chromium to
    /// drive: the browser test's tools, which `.ci/run` installs.
    Browser,
}

impl Need {
    /// The variable that turns a skip for this need into a failure.
    pub const fn var(self) -> &'static str {
        match self {
            Need::Gpu => "CENA_REQUIRE_GPU",
            Need::Display => "CENA_REQUIRE_DISPLAY",
            Need::Course => "CENA_REQUIRE_COURSE",
            Need::Browser => "CENA_REQUIRE_BROWSER",
        }
    }

    /// Whether this need's variable is set (to anything but "" or "0"), so
    /// its absence must fail the test.
    pub fn required(self) -> bool {
        std::env::var_os(self.var()).is_some_and(|v| !v.is_empty() && v != "0")
    }

    /// The test cannot run because this need is missing (`why` says how):
    /// panics (failing the test) when [`required`](Self::required), else
    /// prints one `skipping: …` line; the caller then returns.
    #[track_caller]
    pub fn missing(self, why: impl Display) {
        if self.required() {
            panic!(
                "{why}\n{} is set, so this test fails instead of skipping",
                self.var()
            );
        }
        eprintln!("skipping: {why} (set {}=1 to fail instead)", self.var());
        tally::record(self.label(), &why.to_string());
    }

    /// What is missing, in the words of the end-of-run summary.
    pub const fn label(self) -> &'static str {
        match self {
            Need::Gpu => "a GPU adapter",
            Need::Display => "a display",
            Need::Course => "the course files",
            Need::Browser => "the browser build and chromium",
        }
    }

    /// `Some(value)` when `found` is `Ok`; otherwise [`missing`](Self::missing)
    /// with `what: error`, and `None`.
    #[track_caller]
    pub fn check<T, E: Display>(self, what: &str, found: Result<T, E>) -> Option<T> {
        match found {
            Ok(v) => Some(v),
            Err(e) => {
                self.missing(format_args!("{what}: {e:#}"));
                None
            }
        }
    }
}

/// A test that cannot run for a reason no `CENA_REQUIRE_*` variable can
/// promise (a property of the machine's file system, say): prints one
/// `skipping: …` line saying why it cannot be required; the caller returns.
pub fn skip_unrequirable(why: impl Display, cannot_require_because: impl Display) {
    eprintln!("skipping: {why} (cannot be required: {cannot_require_because})");
    tally::record(tally::UNREQUIRABLE, &why.to_string());
}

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

/// The course folder when it exists, without saying anything: for tests
/// that run without it and only do more with it (the caller says so).
pub fn course_if_present() -> Option<PathBuf> {
    let dir = shared_dir().join("course");
    dir.is_dir().then_some(dir)
}

/// Every regular file under `dir`, recursively, in sorted order (none
/// when it cannot be read): the corpus a test walks.
pub fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.is_file() {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Every file of the repository's input corpus — `scenes/`, `tests/bad/`,
/// `tests/lenient/` — and of the course when it is here (without a skip:
/// the callers run on the rest), as canonical paths, sorted by folder.
pub fn input_corpus() -> Vec<PathBuf> {
    let root = workspace_root()
        .canonicalize()
        .expect("the workspace root exists");
    let mut dirs = vec![
        root.join("scenes"),
        root.join("tests/bad"),
        root.join("tests/lenient"),
    ];
    if let Some(course) = course_if_present() {
        dirs.push(course.canonicalize().expect("the course folder exists"));
    }
    dirs.iter().flat_map(|d| files_under(d)).collect()
}

/// The official course folder, or `None` after [`Need::Course`] said that
/// the caller skips (or failed the test under `CENA_REQUIRE_COURSE`).
#[track_caller]
pub fn course() -> Option<PathBuf> {
    let dir = shared_dir().join("course");
    if dir.is_dir() {
        Some(dir)
    } else {
        Need::Course.missing(format_args!(
            "no course files at {} (set CENA_SHARED to the folder holding course/)",
            dir.display()
        ));
        None
    }
}

/// One file of the course folder (`rel` below it), or `None` after
/// [`Need::Course`] said that the caller skips.
#[track_caller]
pub fn course_file(rel: &str) -> Option<PathBuf> {
    let path = shared_dir().join("course").join(rel);
    if path.is_file() {
        Some(path)
    } else {
        Need::Course.missing(format_args!(
            "no course file {} (set CENA_SHARED to the folder holding course/)",
            path.display()
        ));
        None
    }
}

/// Whether a missing GPU adapter must fail the test instead of skipping
/// it: `CENA_REQUIRE_GPU` is set. Same as `Need::Gpu.required()`.
pub fn gpu_required() -> bool {
    Need::Gpu.required()
}

/// The opened GPU, or `None` after [`Need::Gpu`] said that the caller
/// skips; fails the test instead under `CENA_REQUIRE_GPU`.
#[track_caller]
pub fn gpu_or_skip<T, E: Display>(opened: Result<T, E>) -> Option<T> {
    Need::Gpu.check("no GPU", opened)
}

/// The adapter opened but lacks `capability`, which the test compares
/// against. Adapter capabilities count as part of [`Need::Gpu`]: CI's
/// adapter (lavapipe, and llvmpipe beside it) has every one the tests ask
/// for, so under `CENA_REQUIRE_GPU` a missing one fails the test.
#[track_caller]
pub fn gpu_lacks(capability: impl Display) {
    Need::Gpu.missing(format_args!("the GPU adapter lacks {capability}"));
}

/// Whether `program` is an executable file on `PATH`.
pub fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join(program).is_file()))
}

/// Whether the test's environment names a display (`DISPLAY` non-empty).
pub fn display_set() -> bool {
    std::env::var_os("DISPLAY").is_some_and(|d| !d.is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_need_has_its_variable() {
        assert_eq!(Need::Gpu.var(), "CENA_REQUIRE_GPU");
        assert_eq!(Need::Display.var(), "CENA_REQUIRE_DISPLAY");
        assert_eq!(Need::Course.var(), "CENA_REQUIRE_COURSE");
    }

    #[test]
    fn check_passes_what_was_found_through() {
        assert_eq!(Need::Gpu.check("x", Ok::<_, String>(3)), Some(3));
    }
}

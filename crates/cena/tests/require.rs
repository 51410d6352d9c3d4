//! The `CENA_REQUIRE_*` variables turn a skip into a failure: each probe
//! below asks for one resource through the same helper the real tests use
//! (cena-testkit's `Need`, the viewer tests' `display()`), and is run again
//! by this binary in an environment that lacks the resource: with its
//! variable set it must fail, naming what is missing and the variable;
//! without it, it must pass after one `skipping: …` line.
//!
//! The broken environments need nothing installed, so these run (and
//! pass) on every machine: a GPU through `WGPU_BACKEND=dx12` (no such
//! backend off Windows), a display with `DISPLAY` unset and a `PATH` with
//! no Xvfb, the course files with `CENA_SHARED` pointing nowhere.
//! `scripts/check-require.sh` does the same with the real test binaries.

mod viewer_support;

use std::process::{Command, Output};

const REQUIRE: [&str; 3] = [
    "CENA_REQUIRE_GPU",
    "CENA_REQUIRE_DISPLAY",
    "CENA_REQUIRE_COURSE",
];

#[test]
#[ignore = "a probe: run by the tests below in an environment without a GPU"]
fn probe_gpu() {
    let _ = cena_testkit::gpu_or_skip(cena_render::Gpu::headless());
}

#[test]
#[ignore = "a probe: run by the tests below in an environment without a display"]
fn probe_display() {
    let _ = viewer_support::display();
}

#[test]
#[ignore = "a probe: run by the tests below in an environment without the course files"]
fn probe_course() {
    let _ = cena_testkit::course();
}

/// Runs the ignored test `probe` of this binary with `broken` applied and
/// `require` (one of [`REQUIRE`], or none) set to 1; every other
/// `CENA_REQUIRE_*` is removed.
fn run_probe(probe: &str, require: Option<&str>, broken: impl Fn(&mut Command)) -> Output {
    let mut c = Command::new(std::env::current_exe().expect("this test binary"));
    c.args([
        probe,
        "--exact",
        "--ignored",
        "--nocapture",
        "--test-threads=1",
    ]);
    for var in REQUIRE {
        c.env_remove(var);
    }
    if let Some(var) = require {
        c.env(var, "1");
    }
    broken(&mut c);
    c.output().expect("the test binary runs again")
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// With `var` set the probe fails and says `what` and `var`; without it,
/// it passes and says it skipped.
fn fails_only_when_required(probe: &str, var: &str, what: &str, broken: impl Fn(&mut Command)) {
    let required = run_probe(probe, Some(var), &broken);
    let out = text(&required);
    assert!(
        !required.status.success(),
        "{probe} passed with {var}=1 and {what}:\n{out}"
    );
    assert!(
        out.contains(what) && out.contains(&format!("{var} is set, so this test fails")),
        "{probe}'s failure does not name {what:?} and {var}:\n{out}"
    );

    let free = run_probe(probe, None, &broken);
    let out = text(&free);
    assert!(
        free.status.success(),
        "{probe} failed without {var}:\n{out}"
    );
    assert!(
        out.contains(&format!("skipping: {what}")),
        "{probe} does not say it skipped:\n{out}"
    );
}

#[test]
fn a_broken_adapter_fails_under_cena_require_gpu() {
    fails_only_when_required("probe_gpu", "CENA_REQUIRE_GPU", "no GPU:", |c| {
        c.env("WGPU_BACKEND", "dx12");
    });
}

#[test]
fn no_display_fails_under_cena_require_display() {
    let empty = tempfile::tempdir().expect("temp dir");
    fails_only_when_required("probe_display", "CENA_REQUIRE_DISPLAY", "no DISPLAY", |c| {
        c.env_remove("DISPLAY").env("PATH", empty.path());
    });
}

#[test]
fn no_course_files_fail_under_cena_require_course() {
    fails_only_when_required(
        "probe_course",
        "CENA_REQUIRE_COURSE",
        "no course files",
        |c| {
            c.env("CENA_SHARED", "/nonexistent/cena-shared");
        },
    );
}

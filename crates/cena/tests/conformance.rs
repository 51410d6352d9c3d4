//! The course conformance run: every official test scene rendered with our
//! generator's models and compared with its reference screenshot. Skips
//! with a message when the course folder is absent (see `CENA_SHARED`) or,
//! unless `CENA_REQUIRE_GPU` is set, when no GPU adapter (not even Mesa's
//! software one) is available.

use std::path::{Path, PathBuf};

use cena::conformance::{Backend, open_gpu, run_suite};

#[test]
fn every_course_test_meets_its_bar() {
    let Some(course) = cena_testkit::course() else {
        return;
    };
    let Some(gpu) = cena_testkit::gpu_or_skip(open_gpu(Backend::Auto)) else {
        return;
    };
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("conformance");
    let report = run_suite(&gpu, &course, &out, (512, 512), None, 1).unwrap();
    let table = report.table();
    println!("{table}");
    assert!(
        report.outcomes.len() >= 17,
        "expected the 17 course tests:\n{table}"
    );
    let failures: Vec<String> = report
        .outcomes
        .iter()
        .filter(|o| !o.passes(&report.bars))
        .map(|o| {
            let w = &o.written;
            let path =
                |p: &Option<PathBuf>| p.as_ref().map_or("-".into(), |p| p.display().to_string());
            format!(
                "{}: {}\n  actual: {}\n  reference: {}\n  diff: {}",
                o.case.name,
                o.score
                    .as_ref()
                    .map_or_else(|e| e.clone(), |s| s.describe()),
                path(&w.actual),
                path(&w.reference),
                path(&w.diff)
            )
        })
        .collect();
    assert!(
        failures.is_empty(),
        "{} test(s) missed their bar on {}:\n{table}\n{}\nsee {}",
        failures.len(),
        report.device,
        failures.join("\n"),
        report.index_html.display()
    );
    // Every passing test left its evidence behind for people to look at.
    for o in &report.outcomes {
        for p in [&o.written.actual, &o.written.reference, &o.written.diff] {
            assert!(
                p.as_ref().is_some_and(|p| p.is_file()),
                "{}: {p:?}",
                o.case.name
            );
        }
    }
    assert!(report.sheet_png.is_file() && report.index_html.is_file());
}

#[test]
fn the_command_exits_non_zero_on_a_folder_without_tests() {
    let empty = tempfile::tempdir().unwrap();
    let out = tempfile::tempdir().unwrap();
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_cena"))
        .args(["conformance"])
        .arg(empty.path())
        .arg("--out")
        .arg(out.path())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&status.stderr);
    assert_eq!(status.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("no test_*.xml"), "{stderr}");
}

/// One test's scene file runs that test alone; a file that is not a scene
/// is refused with what was expected.
#[test]
fn one_scene_file_runs_that_test_alone() {
    let Some(course) = cena_testkit::course() else {
        return;
    };
    if cena_testkit::gpu_or_skip(open_gpu(Backend::Auto)).is_none() {
        return;
    }
    let xml = course.join("test_files_phase_1").join("test_1_1.xml");
    let out = tempfile::tempdir().unwrap();
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_cena"))
        .arg("conformance")
        .arg(&xml)
        .arg("--out")
        .arg(out.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(stdout.contains("test_1_1"), "{stdout}");
    assert!(!stdout.contains("test_1_2"), "{stdout}");
    let not_a_scene = out.path().join("notes.txt");
    std::fs::write(&not_a_scene, "x").unwrap();
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_cena"))
        .arg("conformance")
        .arg(&not_a_scene)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("is neither a folder nor a scene (.xml) file"),
        "{stderr}"
    );
}

//! The `generator` binary as a user meets it: course command lines work,
//! bad ones exit with status 2, one line on stderr, and no file.

use std::path::Path;
use std::process::{Command, Output};

fn generator(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_generator"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("generator runs")
}

fn files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn course_command_lines_write_readable_models() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&[&str], usize); 10] = [
        (&["plane", "2", "3", "plane_2_3.3d"], 16),
        (&["plane", "2", "plane_2.3d"], 4),
        (&["box", "2", "3", "box_2_3.3d"], 96),
        (&["box", "1", "2", "3", "box_xyz.3d"], 24),
        (
            &["sphere", "1", "10", "10", "sphere_1_10_10.3d"],
            9 * 11 + 20,
        ),
        (&["cone", "1", "2", "4", "3", "cone_1_2_4_3.3d"], 1 + 4 * 5),
        (&["torus", "1", "0.25", "8", "6", "torus.obj"], 9 * 7),
        (&["ring", "1", "2", "16", "ring.ply"], 4 * 17),
        // RIN 0: a disc, one centre vertex per slice and layer.
        (&["ring", "0", "2", "16", "disc.3d"], 2 * (17 + 16)),
        // Whole numbers written with a decimal point.
        (
            &["sphere", "1", "10.0", "10.", "sphere_dot.3d"],
            9 * 11 + 20,
        ),
    ];
    for (args, vertices) in cases {
        let out = generator(args, dir.path());
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let mesh = cena_mesh::read_model(&dir.path().join(args[args.len() - 1])).unwrap();
        if args[args.len() - 1].ends_with(".3d") {
            assert_eq!(mesh.vertices.len(), vertices, "{args:?}");
        } else {
            assert!(!mesh.vertices.is_empty());
        }
    }
    let out = generator(
        &["cylinder", "1", "2", "8", "2", "cyl.glb", "--force"],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn bad_arguments_exit_2_with_one_line_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&[&str], &str); 21] = [
        (
            &["sphere", "1", "10", "out.3d"],
            "wrong number of parameters",
        ),
        (
            &["sphere", "one", "10", "10", "out.3d"],
            "RADIUS must be a number greater than 0, got 'one'",
        ),
        (&["sphere", "NaN", "10", "10", "out.3d"], "RADIUS"),
        (&["sphere", "-1", "10", "10", "out.3d"], "RADIUS"),
        (
            &["sphere", "1", "2", "10", "out.3d"],
            "SLICES must be a whole number of at least 3",
        ),
        (
            &["sphere", "1", "10", "1", "out.3d"],
            "STACKS must be a whole number of at least 2",
        ),
        (&["box", "0", "3", "out.3d"], "LENGTH"),
        (&["box", "2", "0", "out.3d"], "DIVISIONS"),
        (&["cone", "1", "inf", "4", "3", "out.3d"], "HEIGHT"),
        (&["cone", "1", "2", "4", "3.5", "out.3d"], "STACKS"),
        (
            &["sphere", "1e-40", "8", "4", "out.3d"],
            "RADIUS must be at least about 1.2e-38, got '1e-40', which is too small",
        ),
        (
            &["sphere", "1", "99999999999999999999", "10", "out.3d"],
            "SLICES must be a whole number of at least 3, got '99999999999999999999', which is too large",
        ),
        (&["torus", "1", "1.5", "8", "8", "out.3d"], "smaller than R"),
        (&["ring", "2", "1", "8", "out.3d"], "greater than RIN"),
        (&["cube", "1", "out.3d"], "unknown primitive 'cube'"),
        (
            &["sphere", "1", "10", "10", "out.txt"],
            ".3d, .obj, .ply or .glb",
        ),
        (&["sphere", "1", "20000", "20000", "out.3d"], "--force"),
        (&["sphere", "1e40", "10", "10", "out.3d"], "too large"),
        (&["plane", "2", "3"], "the output file is missing"),
        (&["sphere", "1", "10", "10"], "such as sphere_1_10_10.3d"),
        (
            &["sphere", "1", "8", "6", "nowhere/s.obj"],
            "the folder nowhere does not exist",
        ),
    ];
    for (args, needle) in cases {
        let out = generator(args, dir.path());
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: not one line: {err}");
        assert!(
            err.contains(needle),
            "{args:?}: '{err}' does not mention '{needle}'"
        );
        assert!(
            files(dir.path()).is_empty(),
            "{args:?} left {:?}",
            files(dir.path())
        );
    }
}

#[test]
fn a_bad_patch_file_names_file_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.patch"), "1\n0, 1, 2\n").unwrap();
    let out = generator(&["patch", "bad.patch", "4", "t.3d"], dir.path());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.starts_with("error: bad.patch:2:"), "{err}");
    assert!(err.contains("16 control-point indices of patch 1"), "{err}");
    assert_eq!(files(dir.path()), ["bad.patch"]);
}

#[test]
fn help_lists_every_primitive() {
    let out = generator(&["--help"], Path::new("."));
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for p in [
        "plane", "box", "sphere", "cone", "cylinder", "torus", "ring", "patch", "bezier",
    ] {
        assert!(
            text.lines().any(|l| l.trim_start().starts_with(p)),
            "help lacks {p}"
        );
    }
    let none = generator(&[], Path::new("."));
    assert_eq!(none.status.code(), Some(2));
}

#[test]
fn generate_from_args_accepts_course_comments() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sphere_1_8_8.3d");
    let words: Vec<String> = ["generator", "sphere", "1", "8", "8"]
        .iter()
        .map(|s| s.to_string())
        .chain([out.to_string_lossy().into_owned()])
        .collect();
    let written = cena::generate::generate_from_args(&words, false).unwrap();
    assert_eq!(written, out);
    let mesh = cena::generate::build_primitive(&words[1..5]).unwrap();
    assert_eq!(cena_mesh::read_model(&out).unwrap(), mesh);
}

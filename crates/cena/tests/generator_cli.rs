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
        // The course's layout: each row of quads has vertices of its own.
        (&["plane", "2", "3", "plane_2_3.3d"], 3 * 2 * 4),
        (&["plane", "2", "plane_2.3d"], 4),
        (&["box", "2", "3", "box_2_3.3d"], 96),
        (&["box", "1", "2", "3", "box_xyz.3d"], 24),
        (
            &["sphere", "1", "10", "10", "sphere_1_10_10.3d"],
            9 * 11 + 20,
        ),
        // Base centre and rim, three side rows with the seam twice, apexes.
        (
            &["cone", "1", "2", "4", "3", "cone_1_2_4_3.3d"],
            1 + 4 + 3 * 5 + 4,
        ),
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

/// `--uv 2021` gives the 2021 project's layout; the option may stand
/// anywhere on the line (before the primitive, among the numbers, after the
/// output, or as `--uv=2021`), for `generator` and `cena generate` alike.
#[test]
fn uv_2021_anywhere_gives_the_2021_layout() {
    let dir = tempfile::tempdir().unwrap();
    let cone = |name: &str| cena_mesh::read_model(&dir.path().join(name)).unwrap();
    let runs: [&[&str]; 5] = [
        &["--uv", "2021", "cone", "1", "2", "4", "3", "a.3d"],
        &["cone", "1", "2", "--uv", "2021", "4", "3", "b.3d"],
        &["cone", "1", "2", "4", "3", "c.3d", "--uv", "2021"],
        &["cone", "1", "2", "4", "3", "d.3d", "--uv=2021"],
        &["cone", "1", "2", "4", "3", "e.3d", "--uv", "course"],
    ];
    for args in runs {
        let out = generator(args, dir.path());
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let out = Command::new(env!("CARGO_BIN_EXE_cena"))
        .args([
            "generate", "--uv", "2021", "cone", "1", "2", "4", "3", "f.3d",
        ])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let old = cone("a.3d");
    assert_eq!(old.vertices.len(), 1 + 4 * 5, "the 2021 cone has no seam");
    for name in ["b.3d", "c.3d", "d.3d", "f.3d"] {
        assert_eq!(cone(name), old, "{name}");
    }
    // Without --uv (or with --uv course): the course's, a cylindrical wrap.
    let course = cone("e.3d");
    assert_ne!(course, old);
    let words: Vec<String> = ["cone", "1", "2", "4", "3"].map(String::from).to_vec();
    assert_eq!(cena::generate::build_primitive(&words).unwrap(), course);
    assert!(
        course
            .vertices
            .iter()
            .all(|v| v.normal[1] < 0.0 || (v.uv[1] - v.position[1] / 2.0).abs() < 1e-6)
    );
    // The plane: one division is the same in both layouts, three are not.
    let plane = |extra: &[&str], name: &str| {
        let mut args = vec!["plane", "2", "3", name];
        args.extend_from_slice(extra);
        assert!(generator(&args, dir.path()).status.success());
        cena_mesh::read_model(&dir.path().join(name)).unwrap()
    };
    assert_eq!(plane(&["--uv", "2021"], "p_old.3d").vertices.len(), 16);
    assert_eq!(plane(&[], "p_new.3d").vertices.len(), 24);
}

#[test]
fn bad_arguments_exit_2_with_one_line_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&[&str], &str)] = &[
        // Too few or too many parameters, said as such.
        (
            &["sphere", "1", "10", "out.3d"],
            "sphere: too few parameters before the output file (2 parameters, expected 3); \
             usage: generator sphere RADIUS SLICES STACKS OUT",
        ),
        (
            &["sphere", "1", "10", "10", "10", "out.3d"],
            "sphere: too many parameters before the output file (4 parameters, expected 3)",
        ),
        (
            &["box", "2", "out.3d"],
            "box: too few parameters before the output file (1 parameter, expected 2 to 4)",
        ),
        (
            &["plane", "2", "3", "4", "out.3d"],
            "plane: too many parameters before the output file (3 parameters, expected 1 or 2)",
        ),
        (
            &["patch", "teapot.patch", "out.3d"],
            "patch: too few parameters before the output file (1 parameter, expected 2)",
        ),
        // Sizes: not a number, negative, 0, too large, too small.
        (
            &["sphere", "one", "10", "10", "out.3d"],
            "sphere: RADIUS must be a number greater than 0, got 'one', which is not a number",
        ),
        (
            &["sphere", "NaN", "10", "10", "out.3d"],
            "RADIUS must be a number greater than 0, got 'NaN', which is not a number",
        ),
        (
            &["sphere", "1,5", "10", "10", "out.3d"],
            "got '1,5', which is not a number (write 1.5 with a decimal point)",
        ),
        (
            &["sphere", "-1", "10", "10", "out.3d"],
            "RADIUS must be a number greater than 0, got '-1', which is negative",
        ),
        (
            &["box", "0", "3", "out.3d"],
            "box: LENGTH must be a number greater than 0, got '0', which is 0",
        ),
        (
            &["cone", "1", "inf", "4", "3", "out.3d"],
            "cone: HEIGHT must be a number greater than 0 and at most about 3.4e38, got 'inf', which is too large",
        ),
        (
            &["sphere", "1e40", "10", "10", "out.3d"],
            "RADIUS must be a number greater than 0 and at most about 3.4e38, got '1e40', which is too large",
        ),
        (
            &["cone", "1", "-inf", "4", "3", "out.3d"],
            "HEIGHT must be a number greater than 0, got '-inf', which is negative",
        ),
        (
            &["sphere", "1e-40", "8", "4", "out.3d"],
            "RADIUS must be at least about 1.2e-38, got '1e-40', which is too small",
        ),
        (
            &["ring", "-1", "2", "8", "out.3d"],
            "ring: RIN must be a number, 0 or more, got '-1', which is negative",
        ),
        (
            &["ring", "x", "2", "8", "out.3d"],
            "ring: RIN must be a number, 0 or more, got 'x', which is not a number",
        ),
        // Counts: too small, too large, not whole, not a number.
        (
            &["sphere", "8", "8", "1", "s.3d"],
            "sphere: STACKS must be a whole number of at least 2, got '1', which is too small",
        ),
        (
            &["sphere", "1", "2", "10", "out.3d"],
            "SLICES must be a whole number of at least 3, got '2', which is too small",
        ),
        (
            &["box", "2", "0", "out.3d"],
            "box: DIVISIONS must be a whole number of at least 1, got '0', which is too small",
        ),
        (
            &["sphere", "1", "-3", "10", "out.3d"],
            "SLICES must be a whole number of at least 3, got '-3', which is too small",
        ),
        (
            &["sphere", "1", "2.0", "10", "out.3d"],
            "SLICES must be a whole number of at least 3, got '2.0', which is too small",
        ),
        (
            &["sphere", "1", "99999999999999999999", "10", "out.3d"],
            "SLICES must be a whole number of at least 3, got '99999999999999999999', which is too large",
        ),
        (
            &["sphere", "1", "1e20", "10", "out.3d"],
            "SLICES must be a whole number of at least 3, got '1e20', which is too large",
        ),
        (
            &["cone", "1", "2", "4", "3.5", "out.3d"],
            "cone: STACKS must be a whole number of at least 1, got '3.5', which is not a whole number",
        ),
        (
            &["torus", "1", "0.25", "ten", "8", "out.3d"],
            "torus: SLICES must be a whole number of at least 3, got 'ten', which is not a number",
        ),
        (
            &["patch", "teapot.patch", "0", "out.3d"],
            "patch: TESSELLATION must be a whole number of at least 1, got '0', which is too small",
        ),
        // Relations between parameters.
        (
            &["torus", "1", "1.5", "8", "8", "out.3d"],
            "torus: r (the tube radius, 1.5) must be smaller than R (1)",
        ),
        (
            &["ring", "2", "1", "8", "out.3d"],
            "ring: ROUT (1) must be greater than RIN (2)",
        ),
        // The primitive, the output and the options.
        (&["cube", "1", "out.3d"], "unknown primitive 'cube'"),
        (
            &["sphere", "1", "10", "10", "out.txt"],
            "OUT 'out.txt': the output file must end in .3d, .obj, .ply or .glb",
        ),
        (&["sphere", "1", "20000", "20000", "out.3d"], "--force"),
        (&["plane", "2", "3"], "the output file is missing"),
        (&["sphere", "1", "10", "10"], "such as sphere_1_10_10.3d"),
        (
            &["sphere", "1", "8", "6", "nowhere/s.obj"],
            "the folder nowhere does not exist",
        ),
        (
            &["cone", "1", "2", "4", "3", "out.3d", "--uv", "2022"],
            "--uv: unknown texture layout '2022': expected course or 2021",
        ),
        (
            &["cone", "1", "2", "4", "3", "out.3d", "--uv"],
            "--uv needs a texture layout: course or 2021",
        ),
        (
            &[
                "--uv",
                "2021",
                "cone",
                "1",
                "2",
                "4",
                "3",
                "out.3d",
                "--uv=course",
            ],
            "--uv is given twice, as 2021 and course; give one",
        ),
    ];
    for &(args, needle) in cases {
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

/// The generator links no window code: a library linked into a process may
/// run before `main` (softbuffer's Xlib loader opens libX11 at every
/// start), which a command run hundreds of times in a course pays for.
/// glibc's loader lists every library it opens under `LD_DEBUG=files`.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
#[test]
fn the_generator_opens_no_display_library() {
    let out = Command::new(env!("CARGO_BIN_EXE_generator"))
        .arg("--version")
        .env("LD_DEBUG", "files")
        .output()
        .expect("generator runs");
    assert!(out.status.success());
    let opened = String::from_utf8_lossy(&out.stderr);
    assert!(
        opened.contains("libc.so"),
        "LD_DEBUG lists the libraries: {opened}"
    );
    for lib in ["libX11", "libxcb", "libvulkan", "libwayland", "libEGL"] {
        assert!(
            !opened.contains(lib),
            "the generator opened {lib}:\n{opened}"
        );
    }
}

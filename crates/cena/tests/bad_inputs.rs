//! The bad-input corpus (`tests/bad/` at the workspace root): every file is
//! run through the command its `EXPECTED` row names, and must give that exit
//! code and a stderr line with the row's fragment (which names the file and,
//! where the format has lines, the line:col), never a panic, and never leave
//! an output file behind. A second test keeps the corpus from shrinking.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The corpus may grow; it must never hold fewer files than this.
const MIN_CORPUS_FILES: usize = 105;

fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/bad")
}

/// One row of `tests/bad/EXPECTED`.
#[derive(Debug)]
struct Row {
    file: String,
    command: String,
    exit: i32,
    fragment: String,
}

fn rows() -> Vec<Row> {
    let path = corpus_dir().join("EXPECTED");
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|(n, l)| {
            let cols: Vec<&str> = l.splitn(4, '|').map(str::trim).collect();
            assert_eq!(cols.len(), 4, "EXPECTED:{}: expected 4 columns: {l}", n + 1);
            Row {
                file: cols[0].to_string(),
                command: cols[1].to_string(),
                exit: cols[2]
                    .parse()
                    .unwrap_or_else(|_| panic!("EXPECTED:{}: bad exit code", n + 1)),
                fragment: cols[3].to_string(),
            }
        })
        .collect()
}

/// The corpus files themselves: everything but the table and the good
/// helper files in `ok/`.
fn corpus_files() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(corpus_dir())
        .expect("tests/bad exists")
        .map(|e| {
            e.expect("readable entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .filter(|n| n != "EXPECTED" && n != "ok")
        .collect();
    names.sort();
    names
}

/// A scene with one model (and optionally a texture), for the formats that
/// only a scene reaches.
fn wrapper_scene(dir: &Path, model: &Path, texture: Option<&Path>) -> PathBuf {
    let tex = texture.map_or(String::new(), |t| {
        format!("<texture file=\"{}\"/>", t.display())
    });
    let xml = format!(
        "<world><camera><position x=\"0\" y=\"0\" z=\"5\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>\
         </camera><group><models><model file=\"{}\">{tex}</model></models></group></world>",
        model.display()
    );
    let path = dir.join("wrap.xml");
    std::fs::write(&path, xml).expect("temp dir is writable");
    path
}

/// Builds the command a row names; outputs go into `dir`.
fn command_for(row: &Row, dir: &Path) -> Command {
    let file = corpus_dir()
        .join(&row.file)
        .canonicalize()
        .unwrap_or_else(|e| panic!("{}: {e}", row.file));
    let cena = env!("CARGO_BIN_EXE_cena");
    let render = |scene: &Path| {
        let mut c = Command::new(cena);
        c.arg("render")
            .arg(scene)
            .arg("-o")
            .arg(dir.join("out.png"));
        c.args(["--width", "64", "--height", "64", "--msaa", "1"]);
        c
    };
    match row.command.as_str() {
        "inspect" => {
            let mut c = Command::new(cena);
            c.arg("inspect").arg(&file).arg("--json");
            c
        }
        "render" => render(&file),
        "patch" => {
            let mut c = Command::new(env!("CARGO_BIN_EXE_generator"));
            c.arg("patch").arg(&file).arg("3").arg(dir.join("out.3d"));
            c
        }
        "model" => render(&wrapper_scene(dir, &file, None)),
        "texture" => {
            let tri = corpus_dir()
                .join("ok/tri.3d")
                .canonicalize()
                .expect("ok/tri.3d");
            render(&wrapper_scene(dir, &tri, Some(&file)))
        }
        other => panic!("{}: unknown command '{other}' in EXPECTED", row.file),
    }
}

/// Runs one row; returns a description of what differed, if anything.
fn check(row: &Row) -> Option<String> {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = command_for(row, dir.path())
        .env("RUST_BACKTRACE", "0")
        .output()
        .expect("the binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    let code = out.status.code();
    let mut problems = Vec::new();
    if code != Some(row.exit) {
        problems.push(format!("exit code {code:?}, expected {}", row.exit));
    }
    if stderr.contains("panicked at") {
        problems.push("it panicked".to_string());
    }
    if !row.fragment.is_empty() && !stderr.lines().any(|l| l.contains(&row.fragment)) {
        problems.push(format!("no stderr line contains '{}'", row.fragment));
    }
    let left: Vec<String> = std::fs::read_dir(dir.path())
        .expect("temp dir readable")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n != "wrap.xml" && (row.exit != 0 || !n.starts_with("out.")))
        .collect();
    if !left.is_empty() {
        problems.push(format!("left files behind: {left:?}"));
    }
    if row.exit == 0 && row.command != "inspect" {
        let png = dir.path().join("out.png");
        match image::open(&png) {
            Ok(img) if img.width() == 64 && img.height() == 64 => {}
            Ok(img) => problems.push(format!("image is {}×{}", img.width(), img.height())),
            Err(e) => problems.push(format!("no readable out.png: {e}")),
        }
    }
    (!problems.is_empty()).then(|| {
        format!(
            "{} ({}): {}\n  stderr: {stderr}",
            row.file,
            row.command,
            problems.join("; ")
        )
    })
}

#[test]
fn every_bad_file_gives_its_expected_message() {
    let rows = rows();
    let failures: Vec<String> = rows.iter().filter_map(check).collect();
    assert!(
        failures.is_empty(),
        "{} of {} corpus files differ from tests/bad/EXPECTED:\n{}",
        failures.len(),
        rows.len(),
        failures.join("\n")
    );
}

#[test]
fn corpus_and_table_agree_and_do_not_shrink() {
    let files = corpus_files();
    let rows = rows();
    let listed: Vec<&str> = rows.iter().map(|r| r.file.as_str()).collect();
    let unlisted: Vec<&String> = files
        .iter()
        .filter(|f| !listed.contains(&f.as_str()))
        .collect();
    let missing: Vec<&&str> = listed
        .iter()
        .filter(|f| !files.iter().any(|g| g == **f))
        .collect();
    assert!(
        unlisted.is_empty(),
        "files with no EXPECTED row: {unlisted:?}"
    );
    assert!(
        missing.is_empty(),
        "EXPECTED rows with no file: {missing:?}"
    );
    assert!(
        files.len() >= MIN_CORPUS_FILES,
        "tests/bad holds {} files, fewer than the {MIN_CORPUS_FILES} recorded",
        files.len()
    );
}

/// Degenerate numbers that load must come out finite: the JSON that
/// `cena inspect` prints for them holds no NaN or infinity at any time.
#[test]
fn degenerate_scenes_inspect_to_finite_numbers() {
    for name in [
        "deg_coincident_points.xml",
        "deg_scale_zero.xml",
        "deg_nesting_1001.xml",
    ] {
        for t in ["0", "1.5", "1000000"] {
            let out = Command::new(env!("CARGO_BIN_EXE_cena"))
                .arg("inspect")
                .arg(corpus_dir().join(name))
                .args(["--json", "--time", t])
                .output()
                .expect("cena runs");
            assert!(out.status.success(), "{name} at t={t}: {out:?}");
            let json = String::from_utf8_lossy(&out.stdout).to_ascii_lowercase();
            assert!(
                !json.contains("nan") && !json.contains("inf"),
                "{name} at t={t} printed a non-finite number: {json}"
            );
        }
    }
}

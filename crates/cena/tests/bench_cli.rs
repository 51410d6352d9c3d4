//! `cena bench` as a user runs it: the report's lines and counts, the
//! levers it is given, and its refusals. No timing is asserted, only that
//! the figures are there and the counts are the scene's.

use std::path::Path;
use std::process::{Command, Output};

fn cena(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cena"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run cena")
}

/// Eight spheres in a row in front of the camera, each on a loop: the
/// first six share one loop and spin (so they are worked out once per
/// frame), the last two have their own.
fn scene_dir() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temp dir");
    let status = Command::new(env!("CARGO_BIN_EXE_generator"))
        .args(["sphere", "1", "10", "10", "sphere.3d"])
        .current_dir(dir.path())
        .status()
        .expect("run generator");
    assert!(status.success());
    let mut groups = String::new();
    for i in 0..8 {
        let period = if i < 6 { 4.0 } else { 5.0 + i as f32 };
        groups.push_str(&format!(
            "<group><transform><translate x=\"{}\" y=\"0\" z=\"0\"/>\
             <translate time=\"{period}\" align=\"true\"><point x=\"0.3\" y=\"0\" z=\"0\"/>\
             <point x=\"0\" y=\"0\" z=\"0.3\"/><point x=\"-0.3\" y=\"0\" z=\"0\"/>\
             <point x=\"0\" y=\"0\" z=\"-0.3\"/></translate>\
             <rotate time=\"{period}\" x=\"0\" y=\"1\" z=\"0\"/></transform>\
             <models><model file=\"sphere.3d\"/></models></group>\n",
            i as f32 * 2.5 - 8.75
        ));
    }
    let xml = format!(
        "<world>\n<window width=\"64\" height=\"48\"/>\n<camera><position x=\"0\" y=\"0\" z=\"20\"/>\
         <lookAt x=\"0\" y=\"0\" z=\"0\"/><projection fov=\"60\" near=\"1\" far=\"100\"/></camera>\n\
         <lights><light type=\"point\" posx=\"0\" posy=\"10\" posz=\"10\"/></lights>\n{groups}</world>\n"
    );
    std::fs::write(dir.path().join("scene.xml"), xml).unwrap();
    dir
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The line of `report` that starts with `prefix`.
fn line<'a>(report: &'a str, prefix: &str) -> &'a str {
    report
        .lines()
        .find(|l| l.starts_with(prefix))
        .unwrap_or_else(|| panic!("no `{prefix}` line in:\n{report}"))
}

fn has_gpu() -> bool {
    cena_testkit::gpu_or_skip(cena_render::Gpu::headless()).is_some()
}

#[test]
fn the_report_has_every_figure_and_the_scenes_counts() {
    let Some(gpu) = cena_testkit::gpu_or_skip(cena_render::Gpu::headless()) else {
        return;
    };
    let dir = scene_dir();
    let args = [
        "bench",
        "scene.xml",
        "--frames",
        "3",
        "--warmup",
        "1",
        "--width",
        "64",
        "--height",
        "48",
    ];
    let o = cena(&args, dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let report = stdout(&o);
    // The frame rate on a line of its own, as `NNN.N fps`.
    let fps = report
        .lines()
        .find_map(|l| l.strip_suffix(" fps"))
        .unwrap_or_else(|| panic!("no `NNN.N fps` line in:\n{report}"));
    let (whole, tenth) = fps.split_once('.').expect("one decimal");
    assert!(
        !whole.is_empty() && whole.bytes().all(|b| b.is_ascii_digit()) && tenth.len() == 1,
        "{fps:?}"
    );
    let frame = line(&report, "frame (render + readback): median ");
    assert!(
        frame.contains(" ms, p95 ") && frame.ends_with(" over 3 frames"),
        "{frame}"
    );
    let cpu = line(&report, "cpu per frame: ");
    for part in ["scene ", "prepare ", "encode ", "ns per instance"] {
        assert!(cpu.contains(part), "{cpu}");
    }
    let instances = line(&report, "instances: ");
    assert!(
        instances.starts_with("instances: 8 drawn, 0 culled"),
        "{instances}"
    );
    assert!(
        instances.contains("triangles: ") && instances.contains(" culled"),
        "{instances}"
    );
    let draws = line(&report, "draw calls: ");
    assert!(draws.ends_with("lights: 1"), "{draws}");
    // Six spheres share their loop and spin (worked out once), the other
    // two each have their own loop and spin.
    let eval = line(&report, "evaluation: ");
    assert!(
        eval.contains("2 shared (worked out once per frame), 4 worked out per node"),
        "{eval}"
    );
    assert!(line(&report, "load to first frame ready: ").ends_with(" ms"));
    // The GPU's share, from timestamp queries where the adapter has them
    // (lavapipe does), every frame timed as each is waited for.
    let gpu_share = line(&report, "gpu per frame: ");
    if gpu.caps.timestamps {
        assert!(
            gpu_share.contains(" ms over 3 timed frames (timestamp queries)"),
            "{gpu_share}"
        );
    } else {
        assert!(gpu_share.contains("no timestamp queries"), "{gpu_share}");
    }
}

#[test]
fn levers_and_the_camera_change_what_it_counts() {
    if !has_gpu() {
        return;
    }
    let dir = scene_dir();
    let base = ["bench", "scene.xml", "--frames", "2", "--warmup", "0"];
    // Looking away from the row: every sphere is culled, unless culling is off.
    let away = [
        &base[..],
        &["--camera-position", "0,0,20", "--camera-look-at", "0,0,40"],
    ]
    .concat();
    let o = cena(&away, dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let report = stdout(&o);
    assert!(
        line(&report, "instances: ").starts_with("instances: 0 drawn, 8 culled"),
        "{report}"
    );
    let o = cena(&[&away[..], &["--no-frustum-culling"]].concat(), dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let report = stdout(&o);
    assert!(
        line(&report, "instances: ").starts_with("instances: 8 drawn, 0 culled"),
        "{report}"
    );
    assert!(
        line(&report, "levers: ").contains("frustum culling off"),
        "{report}"
    );
    // Without instancing every sphere is a draw call of its own.
    let o = cena(
        &[&base[..], &["--no-instancing", "--no-lod"]].concat(),
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let report = stdout(&o);
    assert!(
        line(&report, "draw calls: ").starts_with("draw calls: 8 models"),
        "{report}"
    );
    let o = cena(&[&base[..], &["--no-lod"]].concat(), dir.path());
    let report = stdout(&o);
    assert!(
        line(&report, "draw calls: ").starts_with("draw calls: 1 models"),
        "{report}"
    );
}

#[test]
fn bad_arguments_and_files_exit_non_zero_with_a_message() {
    let dir = scene_dir();
    let o = cena(&["bench", "scene.xml", "--frames", "0"], dir.path());
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--frames"), "{}", stderr(&o));
    let o = cena(&["bench", "missing.xml"], dir.path());
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("missing.xml"), "{}", stderr(&o));
    std::fs::write(dir.path().join("bad.xml"), "<world>\n  <group>\n</world>\n").unwrap();
    let o = cena(&["bench", "bad.xml"], dir.path());
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("bad.xml:"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
}

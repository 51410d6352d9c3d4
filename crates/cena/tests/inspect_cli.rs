//! `cena inspect` end to end: JSON shape, the tree, errors with a caret,
//! warnings on stderr.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn inspect(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cena"))
        .arg("inspect")
        .args(args)
        .output()
        .expect("run cena")
}

fn scene(rel: &str) -> String {
    workspace()
        .join("scenes/tests")
        .join(rel)
        .display()
        .to_string()
}

#[test]
fn json_has_the_documented_shape() {
    let out = inspect(&[&scene("2021/full.xml"), "--json", "--time", "3"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(v["dialect"], "scene");
    assert_eq!(
        v["look"],
        serde_json::json!({"name": "2021", "global_ambient": 0.2, "normals": "raw",
            "texture_filter": "nearest-mipmap-linear", "lighting": "per vertex"})
    );
    assert_eq!(v["window"]["width"], 1366);
    assert_eq!(v["camera"]["fov"], 90.0);
    assert_eq!(
        v["camera"]["position"],
        serde_json::json!([0.0, 71.91383, 131.63737])
    );
    let lights = v["lights"].as_array().unwrap();
    assert_eq!(lights[0]["type"], "point");
    assert_eq!(lights[1]["type"], "spot");
    assert_eq!(lights[1]["cutoff"], 30.0);
    assert_eq!(lights[3]["direction"], serde_json::json!([1.0, 1.0, 0.0]));
    let inst = v["instances"].as_array().unwrap();
    assert_eq!(inst.len(), 7);
    assert_eq!(inst[0]["model"], "sphere.3d");
    assert_eq!(inst[0]["texture"], "sun.png");
    // The sun group's <color> is its ambient too (GL_COLOR_MATERIAL).
    assert_eq!(
        inst[0]["material"]["ambient"],
        serde_json::json!([1.0, 0.8, 0.0])
    );
    assert_eq!(inst[0]["world"].as_array().unwrap().len(), 16);
    assert!(inst.iter().any(|i| i["texture"].is_null()));
}

#[test]
fn the_look_in_force_is_printed_and_can_be_overridden() {
    let out = inspect(&[&scene("2021/full.xml")]);
    let tree = String::from_utf8_lossy(&out.stdout);
    assert!(
        tree.contains("look 2021 (global ambient 0.2, normals not renormalised"),
        "{tree}"
    );
    let out = inspect(&[&scene("2021/full.xml"), "--look", "course", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(v["look"]["name"], "course");
    assert_eq!(v["look"]["global_ambient"], 1.0);
    assert_eq!(v["look"]["normals"], "rescale");
    let out = inspect(&[&scene("2021/full.xml"), "--look", "gl"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("2021, course or modern"), "{err}");
}

#[test]
fn world_matrix_is_column_major_at_the_given_time() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.xml");
    std::fs::write(
        &path,
        r#"<world><group><transform><translate x="1" y="2" z="3"/><rotate time="4" x="0" y="1" z="0"/></transform>
<models><model file="m.3d"/></models></group></world>"#,
    )
    .unwrap();
    let out = inspect(&[path.to_str().unwrap(), "--json", "--time", "1"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let w: Vec<f64> = v["instances"][0]["world"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    // 90° about Y: X goes to -Z. Column 0 is (0, 0, -1, 0); column 3 the translation.
    assert_eq!(&w[0..4], &[0.0, 0.0, -1.0, 0.0], "{w:?}");
    assert_eq!(&w[12..16], &[1.0, 2.0, 3.0, 1.0], "{w:?}");
    // The missing model is a warning on stderr naming line 2.
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("s.xml:2:") && err.contains("model file not found"),
        "{err}"
    );
}

#[test]
fn tree_names_groups_transforms_and_models() {
    let out = inspect(&[&scene("2021/full.xml")]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for needle in [
        "(scene dialect)",
        "group \"sun\"",
        "rotate 360° every 20 s about (0 1 0)",
        "translate along a Catmull-Rom loop of 4 points every 12 s, aligned",
        "model sphere.3d texture earth.png",
        "spot at (5 5 5)",
        "7 instance(s)",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in:\n{text}");
    }
}

#[test]
fn errors_show_the_line_and_a_caret() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.xml");
    std::fs::write(
        &path,
        "<world>\n<window width=\"512\" height=\"0\"/>\n</world>",
    )
    .unwrap();
    let out = inspect(&[path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.xml:2:21: height=\"0\": expected a whole number"),
        "{err}"
    );
    assert!(
        err.contains("2 | <window width=\"512\" height=\"0\"/>"),
        "{err}"
    );
    assert!(err.contains(&format!("  | {}^", " ".repeat(20))), "{err}");
}

#[test]
fn course_scene_if_present() {
    let Some(path) = cena_testkit::course_file("test_files_phase_4/test_4_5.xml") else {
        return;
    };
    let out = inspect(&[path.to_str().unwrap(), "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["lights"][0]["type"], "spot");
    assert_eq!(
        v["lights"][0]["spot_direction"],
        serde_json::json!([0.0, -2.0, -4.0])
    );
    assert_eq!(v["instances"].as_array().unwrap().len(), 5);
}

/// A glTF model without an XML material is drawn with the file's own
/// materials: the tree and the JSON say so; with a `<color>` they do not.
#[test]
fn gltf_models_say_when_the_files_materials_are_used() {
    let dir = tempfile::tempdir().unwrap();
    let made = Command::new(env!("CARGO_BIN_EXE_generator"))
        .args(["sphere", "1", "8", "8", "ball.glb"])
        .current_dir(dir.path())
        .status()
        .unwrap();
    assert!(made.success());
    std::fs::write(
        dir.path().join("s.xml"),
        "<world><group><models><model file=\"ball.glb\"/>\
         <model file=\"ball.glb\"><color><diffuse R=\"255\" G=\"0\" B=\"0\"/></color></model>\
         </models></group></world>",
    )
    .unwrap();
    let path = dir.path().join("s.xml").display().to_string();
    let tree = String::from_utf8_lossy(&inspect(&[&path]).stdout).into_owned();
    let lines: Vec<&str> = tree
        .lines()
        .filter(|l| l.contains("model ball.glb"))
        .collect();
    assert_eq!(lines.len(), 2, "{tree}");
    assert!(
        lines[0].contains("; the file's materials; where a part has none: diffuse"),
        "{tree}"
    );
    assert!(!lines[1].contains("the file's materials"), "{tree}");
    let v: serde_json::Value =
        serde_json::from_slice(&inspect(&[&path, "--json"]).stdout).expect("JSON");
    assert_eq!(v["instances"][0]["material_from_file"], true);
    assert_eq!(v["instances"][1]["material_from_file"], false);
}

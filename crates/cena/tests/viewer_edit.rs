//! Edit mode in `cena view`, driven by scripts under a real window: a set
//! or a gizmo drag, saved, changes one line; undo works across a save; a
//! change on disk under unsaved edits raises the prompt, and each answer
//! does what it says; the saved scene is the edited one (`cena inspect
//! --json`); save is followed by one reload, not a loop.

mod viewer_support;

use std::path::Path;
use viewer_support::*;

/// A course scene with a commented, oddly indented part, so a save that
/// re-serialised anything would show in the diff.
const SCENE: &str = r#"<world>
  <window width="256" height="256"/>
  <camera>
    <position x="0" y="0" z="10"/>
    <lookAt x="0" y="0" z="0"/>
    <up x="0" y="1" z="0"/>
    <projection fov="60" near="1" far="1000"/>
  </camera>
  <lights> <light type="point" posx='4' posy="6" posz="8"/> </lights>
  <!-- the sphere: keep -- this comment -->
  <group name="Ball">
    <models>
      <model file="sphere.3d"> <color> <diffuse R="200" G="120" B="40"/> </color> </model>
    </models>
  </group>
  <group   name="Marker">
      <transform> <translate x="0" y="2.2" z="0"/> </transform>
    <models> <model file="box.3d"/> </models>
  </group>
</world>
"#;

fn setup() -> tempfile::TempDir {
    let dir = models();
    write(dir.path(), "scene.xml", SCENE);
    dir
}

fn run(wrap: &[String], dir: &Path, frames: u32, script: &str) -> String {
    write(dir, "keys.txt", script);
    let frames = frames.to_string();
    let out = view(
        wrap,
        dir,
        &["scene.xml", "--frames", &frames, "--script", "keys.txt"],
    );
    assert_ok(&out, "cena view with an edit script");
    stdout(&out)
}

fn scene(dir: &Path) -> String {
    std::fs::read_to_string(dir.join("scene.xml")).expect("scene.xml")
}

/// The lines that differ, as (before, after), for files of equal length.
fn changed_lines(a: &str, b: &str) -> Vec<(String, String)> {
    assert_eq!(a.lines().count(), b.lines().count(), "{b}");
    a.lines()
        .zip(b.lines())
        .filter(|(x, y)| x != y)
        .map(|(x, y)| (x.to_string(), y.to_string()))
        .collect()
}

#[test]
fn a_set_translate_saved_changes_one_line() {
    let Some(wrap) = display() else { return };
    let dir = setup();
    let out = run(
        &wrap,
        dir.path(),
        6,
        "0 key G\n1 select Marker\n2 set translate 1.5 2.2 -3\n3 save\n",
    );
    assert!(
        out.contains("selected: Marker") && out.contains("saved: "),
        "{out}"
    );
    let diff = changed_lines(SCENE, &scene(dir.path()));
    assert_eq!(
        diff,
        vec![(
            r#"      <transform> <translate x="0" y="2.2" z="0"/> </transform>"#.into(),
            r#"      <transform> <translate x="1.5" y="2.2" z="-3"/> </transform>"#.into()
        )]
    );
}

#[test]
fn a_gizmo_drag_moves_along_its_axis_and_undoes_in_one_step() {
    let Some(wrap) = display() else { return };
    let dir = setup();
    // The Marker is 2.2 up at 10 away with a 60° lens: 49 px above the
    // centre; its X handle runs right from there.
    let out = run(
        &wrap,
        dir.path(),
        8,
        "0 key G\n1 click 128,79\n2 drag 140,79 180,79\n3 save\n4 undo\n5 save\n",
    );
    assert!(
        out.contains("picked: Marker") && out.contains("selected: Marker"),
        "{out}"
    );
    let saved: Vec<&str> = out.lines().filter(|l| l.starts_with("saved:")).collect();
    assert_eq!(saved.len(), 2, "{out}");
    // After the drag's save the x grew (and only x); one undo took the whole
    // drag back, and the second save restored the file byte for byte.
    assert_eq!(scene(dir.path()), SCENE, "{out}");
    let dir = setup();
    run(
        &wrap,
        dir.path(),
        5,
        "0 key G\n1 click 128,79\n2 drag 140,79 180,79\n3 save\n",
    );
    let diff = changed_lines(SCENE, &scene(dir.path()));
    assert_eq!(diff.len(), 1, "{diff:?}");
    let x: f32 = diff[0]
        .1
        .split("x=\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no x in {}", diff[0].1));
    assert!(x > 0.5 && x < 5.0, "moved right by about 40 px: x = {x}");
    assert!(diff[0].1.contains(r#"y="2.2" z="0"/>"#), "{}", diff[0].1);
}

#[test]
fn undo_across_a_save_and_redo() {
    let Some(wrap) = display() else { return };
    let dir = setup();
    let out = run(
        &wrap,
        dir.path(),
        10,
        "0 select Ball\n1 set scale 2 2 2\n2 save\n3 wait-reload\n4 undo\n5 save\n6 redo\n7 save\n",
    );
    // Each save is followed by at most one reload: none loops.
    let reloads = out.matches("reloaded").count();
    assert!(
        (1..=3).contains(&reloads),
        "{reloads} reloads for 3 saves: {out}"
    );
    let text = scene(dir.path());
    assert!(
        text.contains("  <group name=\"Ball\">\n    <transform><scale x=\"2\" y=\"2\" z=\"2\"/></transform>\n    <models>")
            || text.contains("<scale x=\"2\" y=\"2\" z=\"2\"/>"),
        "{text}"
    );
    assert_eq!(text.lines().count(), SCENE.lines().count() + 1, "{text}");
    let dir = setup();
    run(
        &wrap,
        dir.path(),
        6,
        "0 select Ball\n1 set scale 2 2 2\n2 save\n3 undo\n4 save\n",
    );
    assert_eq!(scene(dir.path()), SCENE);
}

#[test]
fn a_change_on_disk_under_unsaved_edits_asks_and_each_answer_holds() {
    let Some(wrap) = display() else { return };
    let theirs = SCENE.replace("name=\"Ball\"", "name=\"Theirs\"");
    for (answer, expect_file, expect_other) in [
        ("resolve keep", "mine", None),
        ("resolve theirs", "theirs", None),
        ("resolve save-as mine.xml", "theirs", Some("mine")),
    ] {
        let dir = setup();
        write(dir.path(), "theirs.xml", &theirs);
        let script = format!(
            "0 select Marker\n1 set translate 7 0 0\n2 edit scene.xml with theirs.xml\n3 wait-reload\n4 save\n5 {answer}\n"
        );
        let out = run(&wrap, dir.path(), 8, &script);
        assert!(out.contains("conflict: "), "{answer}: {out}");
        let text = scene(dir.path());
        let mine = |t: &str| t.contains("x=\"7\"") && t.contains("name=\"Ball\"");
        let is_theirs = |t: &str| t == theirs;
        match expect_file {
            "mine" => assert!(mine(&text), "{answer}: {text}"),
            _ => assert!(is_theirs(&text), "{answer}: {text}"),
        }
        if let Some(_m) = expect_other {
            let other = std::fs::read_to_string(dir.path().join("mine.xml")).expect("mine.xml");
            assert!(mine(&other), "{other}");
        }
    }
}

#[test]
fn the_saved_scene_is_the_edited_one() {
    let Some(wrap) = display() else { return };
    let dir = setup();
    run(
        &wrap,
        dir.path(),
        5,
        "0 select Marker\n0 set translate 1 2 3\n0 set rotate 30 0 0 1\n0 set name Box\n\
         1 set light 1 position 0 5 0\n1 set light 1 diffuse 1 0.5 0\n1 select Ball\n1 set scale 2 1 1\n2 save\n",
    );
    // The same edits by hand, in the forms the dialect uses.
    let expected = SCENE
        .replace(
            r#"<group   name="Marker">
      <transform> <translate x="0" y="2.2" z="0"/> </transform>"#,
            r#"<group   name="Box">
      <transform> <translate x="1" y="2" z="3"/><rotate angle="30" x="0" y="0" z="1"/> </transform>"#,
        )
        .replace(
            r#"<light type="point" posx='4' posy="6" posz="8"/>"#,
            r#"<light type="point" posx='0' posy="5" posz="0"><diffuse R="255" G="128" B="0"/></light>"#,
        )
        .replace(
            "  <group name=\"Ball\">\n",
            "  <group name=\"Ball\">\n    <transform><scale x=\"2\" y=\"1\" z=\"1\"/></transform>\n",
        );
    write(dir.path(), "expected.xml", &expected);
    let inspect = |f: &str| stdout(&cena_ok(dir.path(), &["inspect", "--json", f]));
    // Warnings name their file; everything else must be equal.
    let expected = inspect("expected.xml").replace("expected.xml:", "scene.xml:");
    assert_eq!(inspect("scene.xml"), expected, "{}", scene(dir.path()));
}

#[test]
fn edit_commands_in_a_script_are_checked_before_the_window_opens() {
    let dir = setup();
    write(
        dir.path(),
        "bad.txt",
        "0 select @1\n1 set translate 1 x 3\n",
    );
    let out = std::process::Command::new(cena())
        .current_dir(dir.path())
        .args(["view", "scene.xml", "--script", "bad.txt"])
        .output()
        .expect("cena view");
    assert!(!out.status.success());
    let err = stderr(&out);
    assert!(
        err.contains("bad.txt:2:19: expected a number, found 'x'"),
        "{err}"
    );
}

/// A group on a curve, in each dialect: its points lie in the plane z = 0
/// facing the camera (10 away, 60° lens, 256 px: 22.2 px a unit), so point
/// 2 at (0, 2, 0) is at pixel (128, 83.7). The loop takes 1000 s, so the
/// box (and the gizmo with it) stays near point 1.
const CURVE_WORLD: &str = r#"<world>
  <window width="256" height="256"/>
  <camera>
    <position x="0" y="0" z="10"/>
    <lookAt x="0" y="0" z="0"/>
    <up x="0" y="1" z="0"/>
    <projection fov="60" near="1" far="1000"/>
  </camera>
  <!-- the orbit: keep -- this comment -->
  <group name="Orbit">
    <transform>
      <translate time="1000" align="false">
        <point x="2" y="0" z="0"/>
        <point x='0' y="2" z="0"/>
        <point x="-2" y="0"   z="0"/>
        <point x="0" y="-2" z="0"/>
      </translate>
    </transform>
    <models> <model file="box.3d"/> </models>
  </group>
</world>
"#;

const CURVE_2021: &str = "<scene>\r
  <window width=\"256\" height=\"256\"/>\r
  <camera>\r
    <position x=\"0\" y=\"0\" z=\"10\"/>\r
    <lookAt x=\"0\" y=\"0\" z=\"0\"/>\r
    <up x=\"0\" y=\"1\" z=\"0\"/>\r
    <projection fov=\"60\" near=\"1\" far=\"1000\"/>\r
  </camera>\r
  <group name=\"Orbit\">\r
    <translate time=\"1000\" fwd=\"false\"><point x=\"2\" y=\"0\" z=\"0\"/>\r
      <point x='0' y=\"2\" z=\"0\"/>\r
      <point x=\"-2\" y=\"0\"   z=\"0\"/>\r
      <point x=\"0\" y=\"-2\"/> <!-- z left out: 0 -->\r
    </translate>\r
    <models><model file=\"box.3d\"/></models>\r
  </group>\r
</scene>\r
";

fn curve_setup(text: &str) -> tempfile::TempDir {
    let dir = models();
    write(dir.path(), "scene.xml", text);
    dir
}

#[test]
fn set_point_changes_only_that_point_in_both_dialects() {
    let Some(wrap) = display() else { return };
    for (text, before, after) in [
        (
            CURVE_WORLD,
            r#"        <point x="-2" y="0"   z="0"/>"#,
            r#"        <point x="-2.5" y="0"   z="1"/>"#,
        ),
        (
            CURVE_2021,
            "      <point x=\"-2\" y=\"0\"   z=\"0\"/>\r",
            "      <point x=\"-2.5\" y=\"0\"   z=\"1\"/>\r",
        ),
    ] {
        let dir = curve_setup(text);
        let out = run(
            &wrap,
            dir.path(),
            5,
            "0 select Orbit\n1 set point 3 -2.5 0 1\n2 save\n",
        );
        assert!(out.contains("saved: "), "{out}");
        let saved = scene(dir.path());
        let diff: Vec<(String, String)> = text
            .split('\n')
            .zip(saved.split('\n'))
            .filter(|(a, b)| a != b)
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect();
        assert_eq!(diff, vec![(before.into(), after.into())], "{saved}");
        assert_eq!(saved.len(), text.len() + 2);
        // Only the coordinates that change are written: one the file leaves
        // out stays out. Undo across the save gives the bytes back.
        let dir = curve_setup(text);
        run(
            &wrap,
            dir.path(),
            5,
            "0 select Orbit\n1 set point 4 0 -3 0\n2 save\n",
        );
        assert_eq!(scene(dir.path()), text.replace("y=\"-2\"", "y=\"-3\""));
        let dir = curve_setup(text);
        run(
            &wrap,
            dir.path(),
            7,
            "0 select Orbit\n1 set point 4 0 -3 0\n2 save\n3 undo\n4 save\n",
        );
        assert_eq!(scene(dir.path()), text, "undo restored the bytes");
    }
}

#[test]
fn a_point_drag_moves_it_in_the_view_plane_and_undoes_in_one_step() {
    let Some(wrap) = display() else { return };
    for text in [CURVE_WORLD, CURVE_2021] {
        let dir = curve_setup(text);
        let out = run(
            &wrap,
            dir.path(),
            5,
            "0 select Orbit\n1 drag 128,84 150,84\n2 save\n",
        );
        assert!(out.contains("dragging point 2"), "{out}");
        let saved = scene(dir.path());
        let diff: Vec<(&str, &str)> = text
            .lines()
            .zip(saved.lines())
            .filter(|(a, b)| a != b)
            .collect();
        assert_eq!(diff.len(), 1, "{saved}");
        let (was, now) = diff[0];
        assert!(was.contains("<point x='0' y=\"2\" z=\"0\"/>"), "{was}");
        let x: f32 = now
            .split("x='")
            .nth(1)
            .and_then(|r| r.split('\'').next())
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("no x='…' in {now}"));
        assert!((x - 1.0).abs() < 0.15, "22 px right is about 1 unit: {x}");
        assert!(now.ends_with("' y=\"2\" z=\"0\"/>"), "{now}");
        // One drag, one undo step: undo and save give the bytes back.
        let dir = curve_setup(text);
        let out = run(
            &wrap,
            dir.path(),
            7,
            "0 select Orbit\n1 drag 128,84 150,100\n2 save\n3 undo\n4 save\n",
        );
        assert_eq!(out.matches("saved:").count(), 2, "{out}");
        assert_eq!(scene(dir.path()), text, "{out}");
    }
}

#[test]
fn the_scale_gizmo_centre_scales_uniformly() {
    let Some(wrap) = display() else { return };
    let dir = setup();
    // The Ball is at the centre of the view; T twice is the scale tool.
    run(
        &wrap,
        dir.path(),
        6,
        "0 select Ball\n0 key T\n0 key T\n1 drag 128,128 150,128\n2 save\n",
    );
    let text = scene(dir.path());
    let scale = text
        .split("<scale ")
        .nth(1)
        .and_then(|r| r.split("/>").next())
        .unwrap_or_else(|| panic!("no scale in {text}"));
    let f: Vec<f32> = ["x", "y", "z"]
        .iter()
        .map(|a| {
            scale
                .split(&format!("{a}=\""))
                .nth(1)
                .and_then(|r| r.split('"').next())
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("no {a} in {scale}"))
        })
        .collect();
    assert!(f[0] > 1.2 && f[0] == f[1] && f[1] == f[2], "{scale}");
}

/// A scene whose Marker comes from an include, `part.xml` ([`PART`]).
const INCLUDING: &str = r#"<world>
  <window width="256" height="256"/>
  <camera>
    <position x="0" y="0" z="10"/>
    <lookAt x="0" y="0" z="0"/>
    <up x="0" y="1" z="0"/>
    <projection fov="60" near="1" far="1000"/>
  </camera>
  <lights> <light type="point" posx="4" posy="6" posz="8"/> </lights>
  <group name="Ball">
    <transform> <translate x="-2.5" y="0" z="0"/> </transform>
    <models> <model file="sphere.3d"/> </models>
  </group>
  <input file="part.xml"/>
</world>
"#;

const PART: &str = r#"<world>
  <group name="Marker">
    <transform> <translate x="1" y="0" z="0"/> <scale x="3" y="3" z="3"/> </transform>
    <models> <model file="box.3d"> <color> <diffuse R="60" G="160" B="220"/> </color> </model> </models>
  </group>
</world>
"#;

#[test]
fn an_edit_inside_an_include_shows_before_it_is_saved() {
    let Some(wrap) = display() else { return };
    let dir = models();
    write(dir.path(), "scene.xml", INCLUDING);
    write(dir.path(), "part.xml", PART);
    let original = render(dir.path(), "scene.xml", "original.png", &[]);
    // The Marker moves well out of the window; the screenshot is taken
    // frames after the edit and before the save.
    let out = run(
        &wrap,
        dir.path(),
        9,
        "1 screenshot before.png\n2 select Marker\n2 set translate 40 0 0\n5 screenshot edited.png\n7 save\n",
    );
    assert!(
        out.contains("selected: Marker") && out.contains("saved: "),
        "{out}"
    );
    // The edit went to the include, one line, and the scene file is as it was.
    assert_eq!(scene(dir.path()), INCLUDING);
    let part = std::fs::read_to_string(dir.path().join("part.xml")).expect("part.xml");
    assert_eq!(
        changed_lines(PART, &part),
        vec![(
            r#"    <transform> <translate x="1" y="0" z="0"/> <scale x="3" y="3" z="3"/> </transform>"#
                .into(),
            r#"    <transform> <translate x="40" y="0" z="0"/> <scale x="3" y="3" z="3"/> </transform>"#
                .into()
        )]
    );
    // Before the save the window already showed the edited include: the
    // picture `cena render` makes of the files as saved, not the original.
    let saved = render(dir.path(), "scene.xml", "saved.png", &[]);
    assert!(
        coverage(&original) > coverage(&saved) + 0.02,
        "the Marker left the picture: {} / {}",
        coverage(&original),
        coverage(&saved)
    );
    assert_matches(
        "include-before-edit",
        &load(&dir.path().join("before.png")),
        &original,
        &SAME_FRAME,
    );
    assert_matches(
        "include-edited-unsaved",
        &load(&dir.path().join("edited.png")),
        &saved,
        &SAME_FRAME,
    );
}

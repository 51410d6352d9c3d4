//! Scene files as students and teachers write them: comments full of
//! dashes, junk after the root, UTF-16 from Notepad, 0–1 colours in
//! `<world>`, Windows paths, both dialects' forms in one file. Each loads
//! with a warning at its place, or fails with an error that says why.

mod common;

use std::path::Path;

use cena_scene::{LoadOptions, Scene, Transform, Warning};
use common::{fails_at, ok};
use glam::Vec3;

/// The warnings of `s` as `line:col message`, skipping the usual one about
/// a `<world>` with no camera.
fn warnings(s: &Scene) -> Vec<String> {
    s.warnings
        .iter()
        .filter(|w| !w.message.contains("no <camera>"))
        .map(|w| format!("{}:{} {}", w.span.line, w.span.col, w.message))
        .collect()
}

fn assert_warns(s: &Scene, expected: &[(&str, &str)]) {
    let got = warnings(s);
    assert_eq!(got.len(), expected.len(), "warnings: {got:#?}");
    for (g, (at, needle)) in got.iter().zip(expected) {
        assert!(
            g.starts_with(&format!("{at} ")) && g.contains(needle),
            "expected {needle:?} at {at}, got: {got:#?}"
        );
    }
}

/// Writes `files` (name, bytes) into a new folder.
fn folder(files: &[(&str, &[u8])]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for (name, bytes) in files {
        let path = dir.path().join(name);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, bytes).unwrap();
    }
    dir
}

fn load(path: &Path) -> Scene {
    cena_scene::load(path).unwrap_or_else(|e| panic!("expected it to load: {}", e.render()))
}

const MODEL: &str = r#"<models><model file="m.3d"/></models>"#;

#[test]
fn comments_with_dashes_load_with_one_warning_each() {
    let s = ok(&format!(
        "<world>\n<!-- ---------------- planets ---------------- -->\n\
         <!-- models -- made with the generator -->\n<!--- x --->\n\
         <!-- rotate -90 about x-axis -->\n\
         <group><transform><rotate angle=\"-90\" x=\"1\"/></transform>{MODEL}</group>\n</world>"
    ));
    let w = "`--` inside a comment is not allowed in XML";
    assert_warns(&s, &[("2:1", w), ("3:1", w), ("4:1", w)]);
    assert_eq!(s.world_transforms(0.0).len(), 1);
}

#[test]
fn junk_after_the_root_is_ignored_with_a_warning() {
    let s = ok(&format!(
        "<world>\n<group>{MODEL}</group>\n</world>>\ntrailing text\n<!-- trailing comment -->\n</group>\n"
    ));
    assert_warns(
        &s,
        &[
            ("3:9", "stray text `>` after the end of <world> ignored"),
            ("4:1", "stray text `trailing text`"),
            ("6:1", "stray closing tag `</group>`"),
        ],
    );
    assert_eq!(s.world_transforms(0.0).len(), 1);
}

#[test]
fn a_second_root_element_is_an_error() {
    let e = fails_at(
        &format!("<world><group>{MODEL}</group></world>\n<world><group>{MODEL}</group></world>"),
        2,
        "a second root element <world> after <world> ended at 1:",
    );
    assert_eq!(e.span().unwrap().col, 1, "{e}");
    fails_at(
        &format!("<scene><group>{MODEL}</group></scene>\n\n<world>\n"),
        3,
        "a second root element <world>",
    );
}

#[test]
fn well_formed_files_are_not_touched_by_the_repairs() {
    let xml = format!(
        "<?xml version=\"1.0\"?>\n<!-- a -  b -->\n<world>\n<group>{MODEL}</group>\n</world>\n<!-- end -->\n"
    );
    assert_warns(&ok(&xml), &[]);
}

fn utf16(text: &str, little: bool) -> Vec<u8> {
    std::iter::once(0xFEFF)
        .chain(text.encode_utf16())
        .flat_map(|u| {
            if little {
                u.to_le_bytes()
            } else {
                u.to_be_bytes()
            }
        })
        .collect()
}

#[test]
fn utf16_files_load_with_a_warning() {
    for little in [true, false] {
        let text = format!(
            "<world>\r\n<!-- Sistema Solar: é ç -->\r\n<group>{MODEL}</group>\r\n</world>\r\n"
        );
        let dir = folder(&[("s.xml", &utf16(&text, little)), ("m.3d", b"0")]);
        let s = load(&dir.path().join("s.xml"));
        assert_warns(&s, &[("1:1", "the file is UTF-16")]);
        assert_eq!(s.world_transforms(0.0).len(), 1);
    }
}

#[test]
fn errors_in_utf16_files_show_the_line_as_text() {
    let text = "<world>\r\n<group><transform><scale x=\"abc\"/></transform></group>\r\n</world>";
    let dir = folder(&[("s.xml", &utf16(text, true))]);
    let e = cena_scene::load(&dir.path().join("s.xml")).unwrap_err();
    let shown = e.render();
    assert!(shown.contains("s.xml:2:26: x=\"abc\""), "{shown}");
    assert!(
        shown.contains("2 | <group><transform><scale x=\"abc\"/>"),
        "{shown}"
    );
}

#[test]
fn latin1_is_silent_when_declared_and_a_warning_when_guessed() {
    let body = b"<world>\n<!-- Sistema Solar \xe9 \xe7 -->\n<group><models><model file=\"m.3d\"/></models></group>\n</world>";
    let declared = [
        &b"<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"[..],
        body,
    ]
    .concat();
    let dir = folder(&[("d.xml", &declared), ("g.xml", body), ("m.3d", b"0")]);
    assert_warns(&load(&dir.path().join("d.xml")), &[]);
    assert_warns(
        &load(&dir.path().join("g.xml")),
        &[("2:20", "the file is not UTF-8; read it as Windows-1252")],
    );
}

#[test]
fn unit_colours_in_world_warn_and_are_kept() {
    // Lights are read before groups, so the light's warning comes first.
    let s = ok(r#"<world><group><models><model file="m.3d"><color>
<diffuse R="1" G="0.5" B="0"/>
<ambient R="0" G="0" B="0"/>
<specular R="255" G="255" B="255"/>
<emissive R="1" G="1" B="1"/>
</color></model></models></group>
<lights><light type="point" posx="0" posy="1" posz="0"><diffuse R="0.8" G="0.8" B="0.8"/></light></lights></world>"#);
    assert_warns(
        &s,
        &[
            ("7:56", r#"R="0.8" G="0.8" B="0.8""#),
            (
                "2:1",
                r#"colours in <world> are 0–255, so R="1" G="0.5" B="0" reads as nearly black; did you mean R="255" G="128" B="0"?"#,
            ),
            ("5:1", r#"did you mean R="255" G="255" B="255"?"#),
        ],
    );
    let m = *s.nodes[0].models[0].material;
    assert_eq!(
        m.diffuse,
        Vec3::new(1.0, 0.5, 0.0) / 255.0,
        "kept as written"
    );
}

#[test]
fn no_course_scene_warns_about_colours() {
    let Some(course) = cena_testkit::course() else {
        return;
    };
    for phase in 1..=4 {
        let dir = course.join(format!("test_files_phase_{phase}"));
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_none_or(|e| e != "xml") {
                continue;
            }
            let s = cena_scene::load_with(&path, &LoadOptions { check_files: false })
                .unwrap_or_else(|e| panic!("{}", e.render()));
            let bad: Vec<&Warning> = s
                .warnings
                .iter()
                .filter(|w| {
                    w.message.contains("0–255")
                        || w.message.contains("comment")
                        || w.message.contains("after the end")
                })
                .collect();
            assert!(bad.is_empty(), "{}: {bad:#?}", path.display());
        }
    }
}

#[test]
fn windows_paths_and_wrong_case_find_the_file_with_a_warning() {
    let xml = r#"<scene><group><models>
<model file="parts\sub\moon.3d" texture="parts\sub\MOON.jpg"/>
<model file="SPHERE.3D"/>
<model file="sphere.3d"/>
</models></group></scene>"#;
    let dir = folder(&[
        ("s.xml", xml.as_bytes()),
        ("sphere.3d", b"0"),
        ("parts/sub/moon.3d", b"0"),
        ("parts/sub/moon.jpg", b"0"),
    ]);
    if dir.path().join("SPHERE.3D").exists() {
        cena_testkit::skip_unrequirable(
            "the temporary folder's file system ignores case",
            "a property of the file system (macOS and Windows defaults), which CI's Linux does not have",
        );
        return;
    }
    let s = load(&dir.path().join("s.xml"));
    assert_warns(
        &s,
        &[
            (
                "2:8",
                "found 'parts/sub/moon.3d' for 'parts\\sub\\moon.3d'; write '/' between folders",
            ),
            (
                "2:33",
                "found 'parts/sub/moon.jpg' for 'parts\\sub\\MOON.jpg'",
            ),
            (
                "3:8",
                "found 'sphere.3d' for 'SPHERE.3D'; names are case-sensitive on this system",
            ),
        ],
    );
    let paths: Vec<_> = s.meshes.iter().map(|m| m.path.clone()).collect();
    assert_eq!(
        paths,
        [
            dir.path().join("parts/sub/moon.3d"),
            dir.path().join("sphere.3d")
        ],
        "SPHERE.3D and sphere.3d are one file"
    );
    assert_eq!(s.textures[0].path, dir.path().join("parts/sub/moon.jpg"));
    assert_eq!(
        s.meshes[0].written, "parts\\sub\\moon.3d",
        "written is kept"
    );
}

#[test]
fn a_name_that_matches_nothing_is_still_not_found() {
    let dir = folder(&[(
        "s.xml",
        br#"<scene><group><models>
<model file="parts\nothing.3d"/></models></group></scene>"#,
    )]);
    let e = cena_scene::load(&dir.path().join("s.xml")).unwrap_err();
    assert!(
        e.to_string().contains("s.xml:2:8: model file not found"),
        "{e}"
    );
}

#[test]
fn curves_too_large_to_compute_are_refused_at_the_translate() {
    for (root, align) in [("world", "align"), ("scene", "fwd")] {
        let points = r#"<point x="3e38"/><point x="-3e38"/><point x="3e38"/><point x="-3e38"/>"#;
        let group = if root == "world" {
            format!(
                "<group><transform>\n  <translate time=\"1e30\">{points}</translate></transform>{MODEL}</group>"
            )
        } else {
            format!(
                "<group>\n  <translate time=\"1e30\" {align}=\"true\">{points}</translate>{MODEL}</group>"
            )
        };
        let e = fails_at(
            &format!("<{root}>{group}</{root}>"),
            2,
            "are too large for its curve to be computed",
        );
        assert_eq!(e.span().unwrap().col, 3, "{e}");
    }
}

#[test]
fn absurd_loop_times_still_evaluate_finitely() {
    let s = ok(&format!(
        r#"<world><group><transform>
<rotate time="1e30" x="1"/><rotate time="1e-30" y="1"/><rotate time="1e-45" z="1"/>
<translate time="1e30" align="true"><point x="1"/><point z="1"/><point x="-1"/><point z="-1"/></translate>
<translate time="1e-30"><point x="1"/><point z="1"/><point x="-1"/><point z="-1" y="1"/></translate>
<translate time="1e-45" align="true"><point x="1e17"/><point z="1"/><point x="-1"/><point z="-1e17"/></translate>
</transform>{MODEL}</group></world>"#
    ));
    for t in [0.0, 0.5, 1.0, 1e6, 3.4e38, -1e20] {
        for i in s.world_transforms(t) {
            assert!(i.world.is_finite(), "t={t}: {:?}", i.world);
        }
        for c in s.curves(t) {
            assert!(
                c.points.iter().all(|p| p.is_finite()) && c.parent_world.is_finite(),
                "t={t}"
            );
        }
    }
}

#[test]
fn input_works_in_world_groups() {
    let dir = folder(&[
        (
            "main.xml",
            br#"<world>
  <group name="top"><input file="parts/moon.xml"/><input file="parts/rings.xml"/></group>
  <input file="parts/outer.xml"/>
</world>"#,
        ),
        (
            "parts/outer.xml",
            br#"<scene><input file="rings.xml"/></scene>"#,
        ),
        (
            "parts/moon.xml",
            br#"<scene><group name="moon"><translate x="3"/><models><model file="moon.3d"/></models></group></scene>"#,
        ),
        (
            "parts/rings.xml",
            br#"<world><group name="rings"><models><model file="moon.3d"/></models></group></world>"#,
        ),
        ("parts/moon.3d", b"0"),
    ]);
    let s = load(&dir.path().join("main.xml"));
    assert_warns(&s, &[]);
    let names = |ids: &[cena_scene::NodeId]| -> Vec<String> {
        ids.iter()
            .map(|id| {
                s.nodes[id.0 as usize]
                    .name
                    .as_deref()
                    .unwrap_or_default()
                    .to_string()
            })
            .collect()
    };
    assert_eq!(names(&s.roots), ["top", "rings"]);
    assert_eq!(
        names(&s.nodes[s.roots[0].0 as usize].children),
        ["moon", "rings"]
    );
    assert_eq!(s.meshes.len(), 1, "one file however it is reached");
    assert_eq!(s.meshes[0].path, dir.path().join("parts/moon.3d"));
    assert_eq!(s.sources.len(), 4, "{:?}", s.sources);
}

#[test]
fn input_in_world_reports_cycles_missing_files_and_folders() {
    let dir = folder(&[
        (
            "a.xml",
            b"<world>\n<group><input file=\"b.xml\"/></group></world>",
        ),
        (
            "b.xml",
            b"<world><group>\n\n<input file=\"a.xml\"/></group></world>",
        ),
        (
            "miss.xml",
            b"<world><group>\n<input file=\"none.xml\"/></group></world>",
        ),
        (
            "dir.xml",
            b"<world><group>\n  <input file=\"parts\"/></group></world>",
        ),
        ("parts/x.xml", b"<world/>"),
    ]);
    let err = |name: &str| {
        cena_scene::load(&dir.path().join(name))
            .unwrap_err()
            .to_string()
    };
    let cycle = err("a.xml");
    assert!(cycle.contains("b.xml:3:8: include cycle"), "{cycle}");
    assert!(cycle.contains("a.xml → b.xml → a.xml"), "{cycle}");
    let missing = err("miss.xml");
    assert!(
        missing.contains("miss.xml:2:8: included scene file not found"),
        "{missing}"
    );
    let folder = err("dir.xml");
    assert!(
        folder.contains("dir.xml:2:3: <input> names the folder"),
        "{folder}"
    );
    assert!(folder.contains("expected a scene file"), "{folder}");
}

fn transforms_of(s: &Scene, node: usize) -> Vec<Transform> {
    s.nodes[node].transforms.to_vec()
}

#[test]
fn transforms_of_the_other_dialect_apply_in_document_order() {
    let s = ok(&format!(
        r#"<world><group>
<translate x="2"/><transform><scale x="3"/></transform><rotate angle="90" axisY="1"/>
{MODEL}</group></world>"#
    ));
    assert_warns(
        &s,
        &[
            (
                "2:1",
                "<translate> directly in <group> is the 2021 <scene> dialect's form",
            ),
            ("2:56", "<rotate> directly in <group>"),
        ],
    );
    assert_eq!(
        transforms_of(&s, 0),
        [
            Transform::Translate(Vec3::new(2.0, 0.0, 0.0)),
            Transform::Scale(Vec3::new(3.0, 1.0, 1.0)),
            Transform::Rotate {
                angle_deg: 90.0,
                axis: Vec3::Y
            },
        ]
    );
    let s = ok(&format!(
        r#"<scene><group>
<translate x="2"/><transform><translate y="1"/><rotate angle="90" y="1"/></transform><scale x="2" y="2" z="2"/>
{MODEL}</group></scene>"#
    ));
    assert_warns(
        &s,
        &[("2:19", "<transform> is the course <world> dialect's form")],
    );
    assert_eq!(
        transforms_of(&s, 0),
        [
            Transform::Translate(Vec3::new(2.0, 0.0, 0.0)),
            Transform::Translate(Vec3::Y),
            Transform::Rotate {
                angle_deg: 90.0,
                axis: Vec3::Y
            },
            Transform::Scale(Vec3::splat(2.0)),
        ]
    );
    let m = s.world_transforms(0.0)[0].world;
    assert!(
        common::close(m.w_axis.x, 2.0, 1e-6) && common::close(m.w_axis.y, 1.0, 1e-6),
        "{m:?}"
    );
}

#[test]
fn a_folder_named_as_a_model_is_an_error_saying_so() {
    let dir = folder(&[("parts/keep.txt", b"")]);
    let scene = dir.path().join("s.xml");
    std::fs::write(
        &scene,
        "<world><group><models>\n<model file=\"parts\"/></models></group></world>",
    )
    .unwrap();
    let e = cena_scene::load(&scene)
        .expect_err("a folder is no model")
        .to_string();
    assert!(
        e.contains("s.xml:2:") && e.contains("is a folder, not a model file"),
        "{e}"
    );
}

#[test]
fn models_and_lights_written_the_other_dialects_way_are_applied() {
    use cena_scene::LightKind;
    // Course-style children and light attributes in a 2021 file.
    let s = ok(r#"<scene>
<group><models><model file="m.3d"><color><diffuse R="255" G="0" B="0"/></color></model></models></group>
<lights><light type="point" posx="1" posy="2" posz="3"/></lights>
</scene>"#);
    let model = &s.nodes[s.roots[0].0 as usize].models[0];
    assert_eq!(model.material.diffuse, Vec3::new(1.0, 0.0, 0.0));
    assert!(
        matches!(s.lights[0].kind, LightKind::Point { position } if position == Vec3::new(1.0, 2.0, 3.0))
    );
    assert!(
        s.warnings
            .iter()
            .any(|w| w.message.contains("<world> form")),
        "{:?}",
        warnings(&s)
    );
    // A 2021-style light in a course file.
    let s = ok(
        r#"<world><lights><light type="POINT" x="4" y="5" z="6" diffR="0.5" diffG="0.5" diffB="0.5"/></lights></world>"#,
    );
    assert!(
        matches!(s.lights[0].kind, LightKind::Point { position } if position == Vec3::new(4.0, 5.0, 6.0))
    );
    assert_eq!(s.lights[0].diffuse, Vec3::splat(0.5));
    assert!(
        s.warnings
            .iter()
            .any(|w| w.message.contains("2021 <scene> way")),
        "{:?}",
        warnings(&s)
    );
    // Each dialect's own form gives no such warning.
    let s =
        ok(r#"<world><lights><light type="point" posx="1" posy="2" posz="3"/></lights></world>"#);
    assert!(
        !s.warnings.iter().any(|w| w.message.contains("way")),
        "{:?}",
        warnings(&s)
    );
}

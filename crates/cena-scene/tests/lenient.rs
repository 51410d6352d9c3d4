//! Scene files that other engines loaded although XML forbids them
//! (issue 17): blank lines or spaces before `<?xml …?>` (tinyxml2 skipped
//! them), and attribute values without quotes. Each loads with a warning at
//! the line and column of the slip, in both dialects, and every later
//! warning or error still points at the text as the user wrote it.
//!
//! The files are in `tests/lenient/`; its `EXPECTED` table lists, for each
//! file, every warning it must give, in order (`.3d` rows are checked by
//! `cena-mesh`'s `lenient` test).

mod common;

use std::path::PathBuf;

use cena_scene::{Scene, Transform};
use cena_testkit::lenient;
use common::fails_at;

fn corpus() -> PathBuf {
    lenient::corpus()
}

fn warnings(s: &Scene) -> Vec<String> {
    s.warnings
        .iter()
        .map(|w| format!("{}:{} {}", w.span.line, w.span.col, w.message))
        .collect()
}

#[test]
fn every_lenient_scene_loads_with_exactly_its_warnings() {
    let rows = lenient::expected();
    let files = lenient::files(".xml");
    assert!(files.len() >= 8, "the corpus shrank: {files:?}");
    let mut problems = Vec::new();
    for file in &files {
        let scene = match cena_scene::load(&corpus().join(file)) {
            Ok(s) => s,
            Err(e) => {
                problems.push(format!("{file}: did not load: {}", e.render()));
                continue;
            }
        };
        problems.extend(lenient::mismatch(file, &rows, &warnings(&scene), |at| {
            format!("{at} ")
        }));
        if scene.world_transforms(0.0).len() != 1 {
            problems.push(format!("{file}: expected one model drawn"));
        }
    }
    problems.extend(lenient::missing_files(&rows));
    assert!(problems.is_empty(), "{}", problems.join("\n\n"));
}

#[test]
fn unquoted_values_are_read_as_their_quoted_form() {
    let scene = cena_scene::load(&corpus().join("world_unquoted_values.xml")).unwrap();
    let node = &scene.nodes[scene.roots[0].0 as usize];
    let [rotate, translate, scale] = node.transforms.as_slice() else {
        panic!("three transforms: {:?}", node.transforms);
    };
    assert!(
        matches!(rotate, Transform::Rotate { angle_deg, axis, .. }
            if *angle_deg == -90.0 && *axis == glam::Vec3::X),
        "{rotate:?}"
    );
    assert!(
        matches!(translate, Transform::Translate(v) if *v == glam::vec3(1.5, 2.0, -3.0)),
        "{translate:?}"
    );
    assert!(
        matches!(scale, Transform::Scale(v) if *v == glam::Vec3::splat(2.0)),
        "{scale:?}"
    );
    assert_eq!(scene.camera.position, glam::Vec3::splat(5.0));
    let s21 = cena_scene::load(&corpus().join("s21_unquoted_values.xml")).unwrap();
    let m = &s21.nodes[s21.roots[0].0 as usize].models[0];
    assert_eq!(m.material.specular, glam::Vec3::splat(0.5), "{m:?}");
    assert_eq!(m.material.shininess, 10.0);
}

/// Errors after a repair that changed the text's length (quotes added,
/// blank lines dropped) still name the user's line and column.
#[test]
fn errors_after_a_lengthening_repair_point_at_the_text_as_written() {
    // Same line as two inserted quotes.
    let e = fails_at(
        "<world><group><transform><translate x=1 y=two z=0/></transform></group></world>",
        1,
        "y=\"two\": expected a finite number",
    );
    assert!(e.to_string().starts_with("t.xml:1:41: "), "{e}");
    // A later line, after a line with several unquoted values.
    let e = fails_at(
        "<scene>\n<group><rotate angle=9 axisX=1/><scale x=1 y=oops/>\n</group></scene>",
        2,
        "y=\"oops\": expected a finite number",
    );
    assert!(e.to_string().starts_with("t.xml:2:44: "), "{e}");
    let e = fails_at(
        "<scene>\n<group><rotate angle=9 axisX=1/><scale x=1/>\n\
         <translate x=\"1\" y=\"0\" z=\"oops\"/></group></scene>",
        3,
        "z=\"oops\"",
    );
    assert!(e.to_string().starts_with("t.xml:3:24: "), "{e}");
    // Malformed XML after the repairs: roxmltree's position is mapped back.
    let e = fails_at(
        "\n\n<?xml version=\"1.0\"?>\n<world><group a=1 b=2></world>",
        4,
        "malformed XML",
    );
    assert!(e.to_string().starts_with("t.xml:4:23: "), "{e}");
    let e = fails_at(
        "  <?xml version=\"1.0\"?><world><group><transform><scale x=\"1\" y=\"nan\"/>\
         </transform></group></world>",
        1,
        "y=\"nan\"",
    );
    assert!(e.to_string().starts_with("t.xml:1:62: "), "{e}");
}

#[test]
fn a_declaration_that_is_not_first_loads_from_a_string_too() {
    for dialect in ["world", "scene"] {
        let text = format!(
            "\u{feff}\r\n\r\n<?xml version=\"1.0\"?>\r\n<{dialect}><group><models>\
             <model file=\"a.3d\"/></models></group></{dialect}>"
        );
        let s = common::ok(&text);
        let w: Vec<_> = warnings(&s)
            .into_iter()
            .filter(|w| !w.contains("no <camera>"))
            .collect();
        assert_eq!(w.len(), 1, "{w:#?}");
        assert!(w[0].starts_with("3:1 the `<?xml …?>` declaration comes after 2 blank lines, but XML forbids anything before it"), "{w:#?}");
    }
}

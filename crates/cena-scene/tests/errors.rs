//! Each kind of bad input fails with file:line:col and what was expected;
//! each plain slip loads with a warning at its place.

mod common;

use common::{fails_at, ok, parse};

#[test]
fn malformed_xml() {
    fails_at("<world>\n<group>\n</world>", 3, "malformed XML");
    // A missing `=` (an unquoted value is a slip, read with a warning: see
    // tests/lenient.rs).
    fails_at(
        "<world>\n  <window width \"512\" height=\"5\"/>\n</world>",
        2,
        "malformed XML",
    );
}

#[test]
fn number_that_does_not_parse() {
    let e = fails_at(
        "<world>\n<group><transform>\n<translate x=\"1\" y=\"abc\" z=\"0\"/>\n</transform></group></world>",
        3,
        "y=\"abc\": expected a finite number",
    );
    assert_eq!(e.span().unwrap().col, 18, "the column of y=: {e}");
    fails_at(
        "<world>\n<group><transform><scale x=\"0,5\" y=\"1\" z=\"1\"/></transform></group></world>",
        2,
        "not a comma",
    );
    fails_at(
        "<world>\n<group><transform><scale x=\"NaN\" y=\"1\" z=\"1\"/></transform></group></world>",
        2,
        "finite",
    );
    fails_at(
        "<world>\n<group><transform><scale x=\"inf\"/></transform></group></world>",
        2,
        "finite",
    );
}

#[test]
fn missing_required_attribute() {
    fails_at(
        "<world><group>\n<models>\n<model/>\n</models></group></world>",
        3,
        "needs the attribute file",
    );
    fails_at(
        "<world><lights>\n<light posx=\"1\"/></lights></world>",
        2,
        "needs the attribute type",
    );
    fails_at(
        "<world>\n<window width=\"10\"/></world>",
        2,
        "needs the attribute height",
    );
    fails_at(
        "<world><group><transform>\n<rotate x=\"1\"/></transform></group></world>",
        2,
        "needs the attribute angle",
    );
}

#[test]
fn fewer_than_four_curve_points() {
    fails_at(
        "<world><group><transform>\n<translate time=\"3\">\n<point x=\"1\"/><point x=\"2\"/><point x=\"3\"/>\n</translate></transform></group></world>",
        2,
        "expected at least 4",
    );
    fails_at(
        "<world><group><transform>\n<translate><point x=\"1\"/></translate></transform></group></world>",
        2,
        "no time",
    );
}

#[test]
fn zero_rotation_axis() {
    fails_at(
        "<world><group><transform>\n\n<rotate angle=\"90\" x=\"0\" y=\"0\" z=\"0\"/></transform></group></world>",
        3,
        "rotation axis is the zero vector",
    );
    fails_at(
        "<world><group><transform>\n<rotate time=\"2\"/></transform></group></world>",
        2,
        "zero vector",
    );
}

#[test]
fn negative_or_zero_time() {
    fails_at(
        "<world><group><transform>\n<rotate time=\"-3\" y=\"1\"/></transform></group></world>",
        2,
        "time=\"-3\": expected seconds per full turn",
    );
    fails_at(
        "<world><group><transform>\n<translate time=\"0\"><point/><point/><point/><point/></translate></transform></group></world>",
        2,
        "greater than 0",
    );
}

#[test]
fn unknown_light_type() {
    fails_at(
        "<world><lights>\n<light type=\"laser\"/></lights></world>",
        2,
        "expected a light type: point, directional or spot",
    );
    fails_at(
        "<world><lights>\n<light type=\"directional\"/></lights></world>",
        2,
        "a directional light needs its direction (expected dirX, dirY and dirZ)",
    );
    fails_at(
        "<world><lights>\n<light type=\"directional\" dirX=\"0\"/></lights></world>",
        2,
        "light direction is the zero vector",
    );
    // A point or spot light with no position is at the origin, said so.
    for ty in ["point", "spot"] {
        let s = ok(&format!(
            "<world><lights>\n<light type=\"{ty}\"/></lights></world>"
        ));
        assert!(
            s.warnings.iter().any(|w| w
                .to_string()
                .starts_with("t.xml:2:1: warning: this light has no posX, posY or posZ")),
            "{:#?}",
            s.warnings
        );
    }
    fails_at(
        "<world><lights>\n<light type=\"spot\" cutoff=\"120\"/></lights></world>",
        2,
        "cutoff",
    );
}

#[test]
fn bad_window_size() {
    fails_at(
        "<world>\n<window width=\"0\" height=\"512\"/></world>",
        2,
        "width=\"0\": expected a whole number",
    );
    fails_at(
        "<world>\n<window width=\"512\" height=\"-4\"/></world>",
        2,
        "height=\"-4\"",
    );
}

#[test]
fn bad_projection() {
    let cam = |p: &str| {
        format!("<world>\n<camera><position x=\"1\"/>\n<projection {p}/></camera></world>")
    };
    fails_at(
        &cam("fov=\"0\""),
        3,
        "fov=\"0\": expected a vertical field of view",
    );
    fails_at(&cam("fov=\"-10\""), 3, "fov");
    fails_at(&cam("fov=\"200\""), 3, "fov");
    fails_at(
        &cam("near=\"5\" far=\"5\""),
        3,
        "far=\"5\": expected a far plane beyond the near plane",
    );
    fails_at(&cam("near=\"0\""), 3, "near");
    fails_at(
        "<world>\n<camera><position x=\"0\"/></camera></world>",
        2,
        "position equals its lookAt",
    );
}

#[test]
fn model_file_that_does_not_exist() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.xml");
    std::fs::write(
        &path,
        "<world><group><models>\n  <model file=\"nope.3d\"/>\n</models></group></world>",
    )
    .unwrap();
    let e = cena_scene::load(&path).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.starts_with(&format!("{}:2:10:", path.display())),
        "{msg}"
    );
    assert!(
        msg.contains("model file not found") && msg.contains("nope.3d"),
        "{msg}"
    );
    // The rendered form shows the line and a caret under `file`.
    let shown = e.render();
    assert!(shown.contains("2 |   <model file=\"nope.3d\"/>"), "{shown}");
    assert!(shown.ends_with("|          ^"), "{shown:?}");
    // A model that exists loads.
    std::fs::write(dir.path().join("nope.3d"), "0\n0\n").unwrap();
    assert!(cena_scene::load(&path).is_ok());
}

#[test]
fn unknown_root() {
    fails_at("\n<html/>", 2, "expected <world> or <scene>");
}

#[test]
fn slips_are_warnings() {
    let s = ok(
        "<world>\r\n<window width = \"10\" height= \"10\" />>\r\n<>\r\n<group><transform></transform><models></models><Foo/></group></world>",
    );
    let w: Vec<String> = s.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(w.len(), 4, "{w:#?}");
    assert!(w[0].starts_with("t.xml:3:1: warning: stray `<>`"), "{w:#?}");
    assert!(
        w.iter()
            .any(|m| m.starts_with("t.xml:2:") && m.contains("stray text `>`")),
        "{w:#?}"
    );
    assert!(
        w.iter()
            .any(|m| m.starts_with("t.xml:4:") && m.contains("unknown element <Foo>")),
        "{w:#?}"
    );
    assert!(w.iter().any(|m| m.contains("no <camera>")), "{w:#?}");
    assert_eq!(s.window.width, 10);
}

/// The names a warning offers are each listed once, even where the two
/// dialects spell one the same way.
#[test]
fn an_unknown_attribute_lists_each_known_name_once() {
    let s = ok(r#"<world><group><transform><translate time="4" x="1">
<point x="1" y="0" z="0"/><point x="0" y="0" z="1"/><point x="-1" y="0" z="0"/><point x="0" y="0" z="-1"/>
</translate></transform></group></world>"#);
    let w: Vec<String> = s.warnings.iter().map(|w| w.to_string()).collect();
    assert!(
        w.iter().any(|w| w
            .contains("unknown attribute `x` on <translate> ignored (expected: time, align, fwd)")),
        "{w:#?}"
    );
}

/// A far / near ratio beyond what a depth buffer resolves is warned about
/// at the projection; the course's 1 and 1000 are not.
#[test]
fn an_extreme_depth_range_is_warned_about() {
    let cam = |near: &str, far: &str| {
        format!(
            "<world><camera><position x=\"0\" y=\"0\" z=\"5\"/>\n\
             <projection fov=\"60\" near=\"{near}\" far=\"{far}\"/></camera></world>"
        )
    };
    let s = ok(&cam("1e-30", "1e30"));
    assert!(
        s.warnings.iter().any(|w| w
            .to_string()
            .starts_with("t.xml:2:1: warning: far / near = 1e60: the depth test")),
        "{:#?}",
        s.warnings
    );
    let s = ok(&cam("1", "1000"));
    assert!(
        !s.warnings.iter().any(|w| w.message.contains("far / near")),
        "{:#?}",
        s.warnings
    );
}

/// Two skyboxes in one file: the second is used, with a warning at it.
#[test]
fn a_second_skybox_is_warned_about() {
    for root in ["world", "scene"] {
        let s = ok(&format!(
            "<{root}>\n<skybox file=\"a.jpg\"/>\n<skybox file=\"b.jpg\"/>\n</{root}>"
        ));
        assert!(
            s.warnings.iter().any(|w| w
                .to_string()
                .starts_with("t.xml:3:1: warning: a second <skybox>")),
            "{root}: {:#?}",
            s.warnings
        );
    }
}

#[test]
fn unknown_attributes_and_case_variants() {
    let s = ok(
        r#"<WORLD><Camera><Position X="1" y="2" z="3" w="9"/></Camera>
<lights><light type="SpotLight" posX="1" posY="2" posZ="3" dirX="0" dirY="-1" dirZ="0" cutoff="30" exponent="4"/></lights></WORLD>"#,
    );
    assert_eq!(s.camera.position, glam::Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(s.warnings.len(), 1, "{:?}", s.warnings);
    assert!(s.warnings[0].to_string().starts_with("t.xml:1:"));
    assert!(s.warnings[0].message.contains("unknown attribute `w`"));
    let cena_scene::LightKind::Spot {
        exponent,
        cutoff_deg,
        ..
    } = s.lights[0].kind
    else {
        panic!("{:?}", s.lights[0]);
    };
    assert_eq!((cutoff_deg, exponent), (30.0, 4.0));
}

#[test]
fn include_cycle_shows_the_chain() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("a.xml"),
        "<scene>\n<group><input file=\"b.xml\"/></group></scene>",
    )
    .unwrap();
    std::fs::write(
        dir.path().join("b.xml"),
        "<scene><group>\n\n<input file=\"a.xml\"/></group></scene>",
    )
    .unwrap();
    let e = cena_scene::load(&dir.path().join("a.xml")).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("b.xml:3:8: include cycle"), "{msg}");
    assert!(msg.contains("a.xml → b.xml → a.xml"), "{msg}");
    let missing = parse("<scene><group>\n<input file=\"none.xml\"/></group></scene>").unwrap_err();
    assert!(
        missing
            .to_string()
            .starts_with("t.xml:2:8: included scene file not found"),
        "{missing}"
    );
}

#[test]
fn stray_children_of_lists_warn_in_document_order() {
    for (root, light) in [
        (
            "world",
            r#"<light type="point" posx="0" posy="0" posz="0" bogus="1"/>"#,
        ),
        (
            "scene",
            r#"<light type="point" x="0" y="0" z="0" bogus="1"/>"#,
        ),
    ] {
        let s = ok(&format!(
            r#"<{root}><lights a="1">{light}<lamp/></lights><group><models><mesh/></models></group></{root}>"#
        ));
        let w: Vec<String> = s
            .warnings
            .iter()
            .map(|w| w.message.clone())
            .filter(|m| !m.contains("<camera>"))
            .collect();
        assert_eq!(w.len(), 4, "<{root}>: {w:#?}");
        assert!(w[0].contains("unknown attribute `a` on <lights>"), "{w:#?}");
        assert!(w[1].contains("unknown attribute `bogus`"), "{w:#?}");
        assert!(
            w[2].contains("unknown element <lamp> in <lights> ignored (expected light)"),
            "{w:#?}"
        );
        assert!(
            w[3].contains("unknown element <mesh> in <models> ignored (expected model)"),
            "{w:#?}"
        );
    }
}

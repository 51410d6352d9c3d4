//! The operations the viewer's edit mode builds on: reading children and
//! attributes, inserting an element, merging a drag into one undo step,
//! and saving under another name.

use cena_edit::{Document, Edit, ElemRef, StaticTransform, escape_attr};
use glam::Vec3;

const WORLD: &str = "<world>\n  <!-- keep me -->\n  <lights>\n    <light type=\"point\" posx='1' posy=\"2\" posz=\"3\"/>\n  </lights>\n  <group name=\"a\">\n    <models>\n      <model file=\"m.3d\"/>\n    </models>\n  </group>\n</world>\n";

fn doc(text: &str) -> (tempfile::TempDir, std::path::PathBuf, Document) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.xml");
    std::fs::write(&path, text).unwrap();
    let d = Document::load(&path).unwrap();
    (dir, path, d)
}

#[test]
fn children_and_attributes_are_read_from_the_source() {
    let (_dir, _path, d) = doc(WORLD);
    let root = Document::root(0);
    let lights = d.child(&root, "LIGHTS").expect("lights");
    let light = d.children(&lights, "light");
    assert_eq!(light.len(), 1);
    assert_eq!(d.attr(&light[0], "posx").as_deref(), Some("1"));
    assert_eq!(d.attr(&light[0], "missing"), None);
    assert_eq!(d.tag(&light[0]).as_deref(), Some("light"));
    assert_eq!(d.line_of(&light[0]), Some(4));
    let g = &d.groups()[0];
    let models = d.child(g, "models").unwrap();
    assert_eq!(d.children(&models, "model").len(), 1);
    assert!(
        d.children(
            &ElemRef {
                file: 0,
                steps: vec![9]
            },
            "x"
        )
        .is_empty()
    );
}

#[test]
fn an_inserted_model_follows_the_indentation_and_bad_markup_is_refused() {
    let (_dir, _path, mut d) = doc(WORLD);
    let models = d.child(&d.groups()[0], "models").unwrap();
    let markup = format!("<model file=\"{}\"/>", escape_attr("a&b.3d"));
    d.apply(Edit::InsertElement {
        parent: models.clone(),
        index: usize::MAX,
        markup,
    })
    .unwrap();
    assert!(d.files()[0].text().contains(
        "      <model file=\"m.3d\"/>\n      <model file=\"a&amp;b.3d\"/>\n    </models>"
    ));
    let err = d
        .apply(Edit::InsertElement {
            parent: models,
            index: 0,
            markup: "<a><b></a>".into(),
        })
        .unwrap_err()
        .to_string();
    assert!(err.contains("s.xml:7:5: cannot insert"), "{err}");
}

#[test]
fn amend_makes_a_drag_one_undo_step() {
    let (_dir, _path, mut d) = doc(WORLD);
    let g = d.groups()[0].clone();
    let set = |x: f32| Edit::SetTransform {
        group: g.clone(),
        transform: StaticTransform::Translate(Vec3::new(x, 0.0, 0.0)),
    };
    d.apply(Edit::SetAttr {
        at: g.clone(),
        name: "name".into(),
        value: "b".into(),
    })
    .unwrap();
    d.apply(set(1.0)).unwrap();
    d.amend(set(2.0)).unwrap();
    d.amend(set(3.0)).unwrap();
    assert!(
        d.files()[0]
            .text()
            .contains("<translate x=\"3\" y=\"0\" z=\"0\"/>")
    );
    d.undo().unwrap();
    let t = d.files()[0].text();
    assert!(!t.contains("translate") && t.contains("name=\"b\""), "{t}");
    d.redo().unwrap();
    assert!(d.files()[0].text().contains("x=\"3\""));
}

#[test]
fn save_as_writes_the_new_file_and_leaves_the_old_one() {
    let (dir, path, mut d) = doc(WORLD);
    let g = d.groups()[0].clone();
    d.apply(Edit::SetAttr {
        at: g,
        name: "name".into(),
        value: "z".into(),
    })
    .unwrap();
    let other = dir.path().join("copy.xml");
    let written = d.save_as(&other).unwrap();
    assert_eq!(written, vec![other.clone()]);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), WORLD);
    assert!(
        std::fs::read_to_string(&other)
            .unwrap()
            .contains("name=\"z\"")
    );
    assert!(!d.is_changed());
    assert_eq!(d.files()[0].path(), other);
    assert!(d.changed_on_disk().is_empty());
}

#[test]
fn apply_all_is_one_step_and_all_or_nothing() {
    let (_dir, _path, mut d) = doc(WORLD);
    let lights = d.child(&Document::root(0), "lights").unwrap();
    let light = d.children(&lights, "light").remove(0);
    let set = |n: &str, v: &str| Edit::SetAttr {
        at: light.clone(),
        name: n.into(),
        value: v.into(),
    };
    d.apply_all(vec![set("posx", "7"), set("posy", "8")])
        .unwrap();
    assert!(d.files()[0].text().contains("posx='7' posy=\"8\""));
    let bad = Edit::Delete {
        at: Document::root(0),
    };
    assert!(d.apply_all(vec![set("posz", "9"), bad]).is_err());
    assert!(!d.files()[0].text().contains("\"9\""), "rolled back");
    d.undo().unwrap();
    assert_eq!(d.files()[0].text(), WORLD);
}

#[test]
fn curve_points_are_found_in_both_dialects_and_set_alone() {
    let world = "<world>\n  <group>\n    <transform>\n      <translate x=\"1\"/>\n      <translate time=\"4\">\n        <point x=\"1\" y=\"0\" z=\"0\"/>\n        <point x=\"0\" y=\"1\" z=\"0\"/>\n      </translate>\n    </transform>\n  </group>\n</world>\n";
    let scene = "<scene>\n  <group>\n    <rotate time=\"3\" axisY=\"1\"/>\n    <translate time=\"4\"><point x=\"1\"/><!-- c --><point y='1'/></translate>\n    <transform><translate time=\"5\"><point z=\"2\"/></translate></transform>\n  </group>\n</scene>\n";
    for (text, counts) in [(world, vec![2]), (scene, vec![2, 1])] {
        let (_dir, path, mut d) = doc(text);
        let g = d.groups()[0].clone();
        let curves = d.curve_points(&g);
        assert_eq!(curves.iter().map(Vec::len).collect::<Vec<_>>(), counts);
        let p = curves[0][1].clone();
        assert_eq!(d.tag(&p).as_deref(), Some("point"));
        d.apply(Edit::SetAttr {
            at: p,
            name: "y".into(),
            value: "2.5".into(),
        })
        .unwrap();
        d.save().unwrap();
        let saved = std::fs::read_to_string(&path).unwrap();
        let expected = if text == world {
            world.replace("x=\"0\" y=\"1\"", "x=\"0\" y=\"2.5\"")
        } else {
            scene.replace("y='1'", "y='2.5'")
        };
        assert_eq!(saved, expected);
    }
}

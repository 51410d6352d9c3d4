//! One edit, one change: each edit changes only its own bytes, in both
//! dialects, in include files, in CRLF files; new elements follow the
//! file's indentation; undo works across a save.

mod common;

use cena_edit::{Document, Edit, EditError, ElemRef, StaticTransform};
use cena_scene::Transform;
use common::{changed_lines, load, shape, write};
use glam::Vec3;

/// Moves the first group with a static translate and checks the diff is
/// one line, inside that `<translate>`, and the reloaded scene differs only
/// in that translation.
fn move_one_group(source: &std::path::Path) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(source.file_name().unwrap());
    std::fs::copy(source, &path).unwrap();
    let before_text = std::fs::read_to_string(&path).unwrap();
    let before = shape(load(&path));
    let mut doc = Document::load(&path).unwrap();
    let groups = doc.groups();
    assert_eq!(groups.len(), before.nodes.len(), "one element per node");
    let (i, old) = before
        .nodes
        .iter()
        .enumerate()
        .find_map(|(i, n)| {
            n.transforms.iter().find_map(|t| match t {
                Transform::Translate(v) => Some((i, *v)),
                _ => None,
            })
        })
        .expect("a group with a translate");
    let new = old + Vec3::new(1.5, -2.25, 0.5);
    doc.apply(Edit::SetTransform {
        group: groups[i].clone(),
        transform: StaticTransform::Translate(new),
    })
    .unwrap();
    assert_eq!(doc.save().unwrap(), vec![path.clone()]);
    let after_text = std::fs::read_to_string(&path).unwrap();
    let diff = changed_lines(&before_text, &after_text);
    assert_eq!(diff.len(), 1, "{diff:?}");
    let (a, b) = &diff[0];
    let start = a.find("<translate").expect("the change is a translate");
    assert_eq!(a[..start], b[..start], "only the translate changed");
    let after = shape(load(&path));
    let mut expected = before.clone();
    let t = expected.nodes[i]
        .transforms
        .iter_mut()
        .find(|t| matches!(t, Transform::Translate(_)))
        .unwrap();
    *t = Transform::Translate(new);
    assert_eq!(after.nodes, expected.nodes);
    assert_eq!(
        after.world_transforms(0.0).len(),
        before.world_transforms(0.0).len()
    );
    doc.undo().unwrap();
    doc.save().unwrap();
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        before_text,
        "undo across a save"
    );
}

#[test]
fn moving_a_group_changes_one_line_in_the_course_dialect() {
    move_one_group(&cena_testkit::workspace_root().join("scenes/solar-system.xml"));
}

#[test]
fn moving_a_group_changes_one_line_in_the_2021_dialect() {
    move_one_group(&cena_testkit::workspace_root().join("scenes/solar-system-2021.xml"));
}

const WORLD: &str = "<?xml version=\"1.0\"?>\n<world>\n\t<!-- a comment -- with dashes -->\n\t<group name='a'>\n\t\t<models>\n\t\t\t<model file='box.3d'/>\n\t\t</models>\n\t</group>\n\t<group name=\"b\">\n\t\t<transform>\n\t\t\t<rotate angle=\"90\" x=\"0\" y=\"1\" z=\"0\"/>\n\t\t</transform>\n\t</group>\n</world>\n";

#[test]
fn missing_transforms_are_inserted_in_the_files_indentation_and_dialect() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "w.xml", WORLD);
    let mut doc = Document::load(&path).unwrap();
    let g = doc.groups();
    doc.apply(Edit::SetTransform {
        group: g[0].clone(),
        transform: StaticTransform::Translate(Vec3::new(1.0, 2.0, 3.0)),
    })
    .unwrap();
    doc.apply(Edit::SetTransform {
        group: g[1].clone(),
        transform: StaticTransform::Translate(Vec3::new(4.0, 0.0, 0.0)),
    })
    .unwrap();
    doc.apply(Edit::SetTransform {
        group: g[1].clone(),
        transform: StaticTransform::Scale(Vec3::splat(2.0)),
    })
    .unwrap();
    let text = doc.files()[0].text().to_string();
    assert!(
        text.contains("\t<group name='a'>\n\t\t<transform><translate x=\"1\" y=\"2\" z=\"3\"/></transform>\n\t\t<models>"),
        "{text}"
    );
    assert!(
        text.contains("\t\t<transform>\n\t\t\t<translate x=\"4\" y=\"0\" z=\"0\"/>\n\t\t\t<rotate angle=\"90\" x=\"0\" y=\"1\" z=\"0\"/>\n\t\t\t<scale x=\"2\" y=\"2\" z=\"2\"/>\n\t\t</transform>"),
        "{text}"
    );
    doc.save().unwrap();
    let s = load(&path);
    assert_eq!(
        s.nodes[0].transforms,
        vec![Transform::Translate(Vec3::new(1.0, 2.0, 3.0))]
    );
    assert_eq!(s.nodes[1].transforms.len(), 3);
    for _ in 0..3 {
        doc.undo().unwrap();
    }
    assert_eq!(doc.files()[0].text(), WORLD);
    doc.redo().unwrap();
    assert!(doc.can_redo() && doc.can_undo());
}

#[test]
fn attributes_keep_their_quotes_and_new_ones_follow_the_spacing() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "w.xml", WORLD);
    let mut doc = Document::load(&path).unwrap();
    let model = ElemRef {
        file: 0,
        steps: vec![0, 0, 0],
    };
    doc.apply(Edit::SetAttr {
        at: model.clone(),
        name: "file".into(),
        value: "a&b.3d".into(),
    })
    .unwrap();
    doc.apply(Edit::SetAttr {
        at: model,
        name: "texture".into(),
        value: "t.jpg".into(),
    })
    .unwrap();
    assert!(
        doc.files()[0]
            .text()
            .contains("\t\t\t<model file='a&amp;b.3d' texture='t.jpg'/>\n")
    );
}

#[test]
fn groups_are_inserted_deleted_and_duplicated_on_their_own_lines() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "w.xml", WORLD);
    let mut doc = Document::load(&path).unwrap();
    let root = Document::root(0);
    doc.apply(Edit::InsertGroup {
        parent: root.clone(),
        index: 99,
        name: Some("new".into()),
    })
    .unwrap();
    assert!(
        doc.files()[0]
            .text()
            .ends_with("\t</group>\n\t<group name=\"new\"/>\n</world>\n")
    );
    // Into the new, self-closing group: it opens, one level in.
    doc.apply(Edit::InsertGroup {
        parent: ElemRef {
            file: 0,
            steps: vec![2],
        },
        index: 0,
        name: None,
    })
    .unwrap();
    assert!(
        doc.files()[0]
            .text()
            .ends_with("\t<group name=\"new\">\n\t\t<group/>\n\t</group>\n</world>\n"),
        "{}",
        doc.files()[0].text()
    );
    doc.apply(Edit::Duplicate {
        at: ElemRef {
            file: 0,
            steps: vec![1],
        },
    })
    .unwrap();
    doc.apply(Edit::Delete {
        at: ElemRef {
            file: 0,
            steps: vec![0],
        },
    })
    .unwrap();
    let text = doc.files()[0].text().to_string();
    assert_eq!(text.matches("<group name=\"b\">").count(), 2);
    assert!(!text.contains("name='a'"));
    assert!(
        text.contains("-->\n\t<group name=\"b\">"),
        "its line went: {text}"
    );
    doc.save().unwrap();
    assert_eq!(load(&path).nodes.len(), 4);
    assert!(doc.apply(Edit::Delete { at: root }).is_err());
}

#[test]
fn include_files_are_edited_in_place() {
    let dir = tempfile::tempdir().unwrap();
    let main = write(
        dir.path(),
        "main.xml",
        "<scene>\n  <group name=\"sys\">\n    <input file=\"parts/moon.xml\"/>\n  </group>\n</scene>\n",
    );
    let part_text = "<scene>\n    <group name=\"moon\">\n        <translate x=\"1\" y=\"0\" z=\"0\"/>\n    </group>\n</scene>\n";
    let part = write(dir.path(), "parts/moon.xml", part_text);
    let mut doc = Document::load(&main).unwrap();
    assert_eq!(doc.files().len(), 2);
    let g = doc.groups();
    assert_eq!(g.len(), 2);
    assert_eq!(g[1].file, 1);
    doc.apply(Edit::SetTransform {
        group: g[1].clone(),
        transform: StaticTransform::Translate(Vec3::new(7.0, 0.0, 0.0)),
    })
    .unwrap();
    doc.apply(Edit::SetTransform {
        group: g[1].clone(),
        transform: StaticTransform::Rotate {
            angle_deg: 45.0,
            axis: Vec3::Y,
        },
    })
    .unwrap();
    let main_before = std::fs::read(&main).unwrap();
    assert_eq!(doc.save().unwrap(), vec![part.clone()]);
    assert_eq!(
        std::fs::read(&main).unwrap(),
        main_before,
        "the scene file is untouched"
    );
    assert_eq!(
        std::fs::read_to_string(&part).unwrap(),
        "<scene>\n    <group name=\"moon\">\n        <translate x=\"7\" y=\"0\" z=\"0\"/>\n        <rotate angle=\"45\" axisX=\"0\" axisY=\"1\" axisZ=\"0\"/>\n    </group>\n</scene>\n"
    );
    let s = load(&main);
    assert_eq!(
        s.nodes[1].transforms[0],
        Transform::Translate(Vec3::new(7.0, 0.0, 0.0))
    );
}

#[test]
fn crlf_files_stay_crlf() {
    let dir = tempfile::tempdir().unwrap();
    let text = WORLD.replace('\n', "\r\n");
    let path = write(dir.path(), "w.xml", &format!("\u{feff}{text}"));
    let mut doc = Document::load(&path).unwrap();
    let g = doc.groups();
    doc.apply(Edit::SetTransform {
        group: g[0].clone(),
        transform: StaticTransform::Translate(Vec3::X),
    })
    .unwrap();
    doc.apply(Edit::InsertGroup {
        parent: Document::root(0),
        index: 0,
        name: None,
    })
    .unwrap();
    doc.apply(Edit::Duplicate {
        at: ElemRef {
            file: 0,
            steps: vec![2],
        },
    })
    .unwrap();
    doc.save().unwrap();
    let bytes = std::fs::read(&path).unwrap();
    assert!(bytes.starts_with(b"\xEF\xBB\xBF"), "the BOM is kept");
    let saved = String::from_utf8(bytes).unwrap();
    assert_eq!(
        saved.matches('\n').count(),
        saved.matches("\r\n").count(),
        "{saved:?}"
    );
    assert!(
        saved.contains("\r\n\t<group/>\r\n\t<group name='a'>\r\n"),
        "{saved:?}"
    );
    assert_eq!(load(&path).nodes.len(), 4);
}

#[test]
fn files_not_in_utf8_and_moved_repairs_are_refused_with_the_reason() {
    let dir = tempfile::tempdir().unwrap();
    let latin = dir.path().join("l.xml");
    std::fs::write(&latin, b"<world>\n<!-- \xe9 -->\n<group/>\n</world>\n").unwrap();
    let mut doc = Document::load(&latin).unwrap();
    let e = doc
        .apply(Edit::Delete {
            at: ElemRef {
                file: 0,
                steps: vec![0],
            },
        })
        .unwrap_err();
    assert!(matches!(e, EditError::Encoding { .. }), "{e}");
    assert!(e.to_string().contains("Latin-1"), "{e}");
    let unquoted = write(
        dir.path(),
        "u.xml",
        "<world>\n<group>\n<transform><translate x=1 y=0 z=0/></transform>\n</group>\n</world>\n",
    );
    let mut doc = Document::load(&unquoted).unwrap();
    let e = doc
        .apply(Edit::Delete {
            at: ElemRef {
                file: 0,
                steps: vec![0],
            },
        })
        .unwrap_err()
        .to_string();
    assert!(e.contains("u.xml:3:"), "{e}");
    assert!(e.contains("unquoted"), "{e}");
    assert_eq!(doc.save().unwrap().len(), 0);
}

#[test]
fn a_repaired_slip_is_kept_and_not_cut_into() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "w.xml", WORLD);
    let mut doc = Document::load(&path).unwrap();
    doc.apply(Edit::SetAttr {
        at: ElemRef {
            file: 0,
            steps: vec![1],
        },
        name: "name".into(),
        value: "c".into(),
    })
    .unwrap();
    assert!(
        doc.files()[0]
            .text()
            .contains("<!-- a comment -- with dashes -->")
    );
    doc.save().unwrap();
    assert_eq!(load(&path).nodes[1].name.as_deref(), Some("c"));
}

#[test]
fn a_change_on_disk_is_seen_before_a_save_overwrites_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "w.xml", WORLD);
    let mut doc = Document::load(&path).unwrap();
    assert!(doc.changed_on_disk().is_empty());
    doc.apply(Edit::InsertGroup {
        parent: Document::root(0),
        index: 0,
        name: None,
    })
    .unwrap();
    std::fs::write(&path, WORLD.replace("name='a'", "name='theirs'")).unwrap();
    assert_eq!(doc.changed_on_disk(), vec![0]);
    doc.save().unwrap();
    assert!(doc.changed_on_disk().is_empty());
}

#[test]
fn an_end_tag_with_spaces_and_non_finite_values_are_handled() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(
        dir.path(),
        "s.xml",
        "<scene>\n  <group name=\"x\">\n  </group >\n</scene>\n",
    );
    let mut doc = Document::load(&path).unwrap();
    let g = doc.groups()[0].clone();
    let e = doc
        .apply(Edit::SetTransform {
            group: g.clone(),
            transform: StaticTransform::Scale(Vec3::new(f32::NAN, 1.0, 1.0)),
        })
        .unwrap_err()
        .to_string();
    assert!(e.contains("s.xml:2:3:") && e.contains("not finite"), "{e}");
    doc.apply(Edit::SetTransform {
        group: g,
        transform: StaticTransform::Scale(Vec3::splat(0.5)),
    })
    .unwrap();
    assert_eq!(
        doc.files()[0].text(),
        "<scene>\n  <group name=\"x\">\n    <scale x=\"0.5\" y=\"0.5\" z=\"0.5\"/>\n  </group >\n</scene>\n"
    );
}

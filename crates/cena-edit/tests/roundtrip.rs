//! Load then save without edits leaves every file byte-identical: every
//! scene in the repository, the course set, and the loadable files of the
//! bad-input and lenient corpora.

use std::path::{Path, PathBuf};

use cena_edit::{Document, Edit};
use cena_scene::LoadOptions;

fn xml_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            xml_files(&p, out);
        } else if p.extension().is_some_and(|e| e.eq_ignore_ascii_case("xml")) {
            out.push(p);
        }
    }
}

/// Loads each file, checks the document's bytes are the file's, that a
/// save writes nothing, and (where the file is editable) that an edit and
/// its undo give the bytes back. Returns how many were editable.
fn round_trip(files: &[PathBuf], only_loadable: bool) -> usize {
    let mut editable = 0;
    for path in files {
        let scene = cena_scene::load_with(path, &LoadOptions { check_files: false });
        if only_loadable && scene.is_err() {
            continue;
        }
        let mut doc = Document::load(path).unwrap_or_else(|e| panic!("{e}"));
        if let Ok(scene) = &scene
            && doc.files().iter().all(|f| !f.text().is_empty())
            && doc.dialect(0).is_some()
        {
            // The document's groups are the scene's nodes, one for one.
            let groups = doc.groups();
            assert_eq!(groups.len(), scene.nodes.len(), "{}", path.display());
        }
        let before: Vec<Vec<u8>> = doc
            .files()
            .iter()
            .map(|f| std::fs::read(f.path()).unwrap())
            .collect();
        for (f, b) in doc.files().iter().zip(&before) {
            assert!(
                &f.bytes() == b,
                "{}: bytes differ after load",
                f.path().display()
            );
        }
        assert!(!doc.is_changed());
        assert_eq!(
            doc.save().unwrap(),
            Vec::<PathBuf>::new(),
            "{}",
            path.display()
        );
        let root = Document::root(0);
        let edit = Edit::SetAttr {
            at: root,
            name: "cena-edit-probe".into(),
            value: "1".into(),
        };
        if doc.apply(edit).is_ok() {
            editable += 1;
            assert!(doc.is_changed());
            doc.undo().unwrap();
            assert!(
                !doc.is_changed(),
                "{}: undo did not restore",
                path.display()
            );
        }
        for (f, b) in doc.files().iter().zip(&before) {
            assert!(
                &std::fs::read(f.path()).unwrap() == b,
                "{} changed on disk",
                f.path().display()
            );
        }
    }
    editable
}

#[test]
fn every_repository_scene_round_trips() {
    let root = cena_testkit::workspace_root();
    let mut files = Vec::new();
    xml_files(&root.join("scenes"), &mut files);
    assert!(files.len() > 10, "found only {} scenes", files.len());
    let editable = round_trip(&files, false);
    assert_eq!(editable, files.len(), "every repository scene is editable");
}

#[test]
fn loadable_bad_and_lenient_files_round_trip() {
    let root = cena_testkit::workspace_root();
    let mut files = Vec::new();
    xml_files(&root.join("tests/bad"), &mut files);
    xml_files(&root.join("tests/lenient"), &mut files);
    round_trip(&files, true);
}

#[test]
fn the_course_set_round_trips() {
    let Some(course) = cena_testkit::course() else {
        return;
    };
    let mut files = Vec::new();
    xml_files(&course, &mut files);
    assert!(!files.is_empty(), "no XML files under {}", course.display());
    round_trip(&files, true);
}

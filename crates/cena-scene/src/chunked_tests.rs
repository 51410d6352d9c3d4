//! Reading in chunks gives what reading whole gives: the same scene, the
//! same warnings in the same order, the same error at the same place, for
//! every scene file of the workspace and the course.

use std::path::{Path, PathBuf};

use super::set_min_bytes;
use crate::{LoadOptions, load_with};

/// Every `.xml` under `dir`, recursively.
fn xml_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            xml_files(&p, out);
        } else if p.extension().is_some_and(|x| x.eq_ignore_ascii_case("xml")) {
            out.push(p);
        }
    }
}

/// The outcome of loading `path`, comparable: every load gets an id of
/// its own, so the id is left out.
fn outcome(path: &Path, opts: &LoadOptions) -> Result<crate::Scene, String> {
    load_with(path, opts)
        .map(|mut s| {
            s.id = SCENE_ID.with(|id| *id);
            s
        })
        .map_err(|e| e.render())
}

thread_local! {
    static SCENE_ID: crate::model::SceneId = crate::model::SceneId::new();
}

#[test]
fn every_scene_file_reads_the_same_in_chunks() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut files = Vec::new();
    for dir in ["tests", "scenes", "fuzz/corpus", "crates/cena-scene/tests"] {
        xml_files(&root.join(dir), &mut files);
    }
    let shared =
        std::env::var_os("CENA_SHARED").map_or_else(|| root.join("../shared"), PathBuf::from);
    xml_files(&shared.join("course"), &mut files);
    // The files a bomb includes build millions of groups when loaded on
    // their own; the bombs themselves (tests/bad) are kept.
    files.retain(|f| !f.to_string_lossy().contains("/ok/bomb/"));
    assert!(files.len() > 50, "{} files", files.len());
    let mut chunked = 0;
    for f in &files {
        for opts in [
            LoadOptions { check_files: true },
            LoadOptions { check_files: false },
        ] {
            set_min_bytes(usize::MAX);
            let whole = outcome(f, &opts);
            set_min_bytes(0);
            let parts = outcome(f, &opts);
            set_min_bytes(usize::MAX);
            assert!(whole == parts, "{}: {whole:?} / {parts:?}", f.display());
        }
        set_min_bytes(0);
        let text = std::fs::read_to_string(f).unwrap_or_default();
        if super::outline(&text).is_some_and(|o| o.check()) {
            chunked += 1;
        }
    }
    set_min_bytes(usize::MAX);
    // Most files are simple enough at their top level to be read in chunks.
    assert!(chunked * 2 > files.len(), "{chunked} of {}", files.len());
}

/// Loads `text` from a file both ways; they must agree, and the file must
/// be one the scan reads in chunks.
fn same(text: &str) -> Result<crate::Scene, String> {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("s.xml");
    std::fs::write(&path, text).expect("written");
    set_min_bytes(0);
    assert!(super::outline(text).is_some(), "{text}");
    let opts = LoadOptions { check_files: false };
    let parts = outcome(&path, &opts);
    set_min_bytes(usize::MAX);
    let whole = outcome(&path, &opts);
    assert!(whole == parts, "{whole:?}\n / {parts:?}");
    whole
}

#[test]
fn errors_and_warnings_are_the_same_in_chunks() {
    let group = |x: &str| {
        format!(
            "  <group><transform><translate x={x} y=\"0\" z=\"0\"/></transform><models><model file=\"a.3d\"/></models></group>\n"
        )
    };
    let ok = group("1");
    // A repair that changes the length (quotes added), then groups after it.
    let s = same(&format!(
        "<world>\n{}{ok}{}</world>\n",
        group("2"),
        group("\"x\"")
    ));
    assert!(s.unwrap_err().contains("s.xml:4:"));
    // A bad value in one child, malformed XML in a later one: the XML error.
    let e = same(&format!(
        "<world>\n{}{ok}  <group></grp>\n</world>\n",
        group("\"x\"")
    ));
    assert!(e.unwrap_err().contains("malformed XML"));
    // Warnings in order, from children read one at a time.
    let s = same(&format!(
        "<world>\n<camera/>{ok}<odd/>{ok}<!-- x --><lights/></world>"
    ));
    assert!(s.is_ok());
    let s = same(&format!("<scene>\n{ok}<odd a=\"1\"/>\n</scene>"));
    assert!(s.is_ok());
}

#[test]
fn many_batches_read_on_two_threads_are_the_same() {
    // About 800 KB: a dozen batches, in waves of four (the test's), parsed
    // on a second thread; errors late in the file stop the reading there.
    let group = |i: usize, x: &str| {
        format!(
            "  <group name=\"g{i}\"><transform><translate x={x} y=\"0\" z=\"0\"/></transform><models><model file=\"a.3d\"/></models></group>\n"
        )
    };
    let file = |bad: Option<(usize, &str)>| {
        let mut text = String::from("<world>\n<camera/>\n");
        for i in 0..7_000 {
            match bad {
                Some((at, what)) if at == i => text.push_str(what),
                _ => text.push_str(&group(i, &format!("\"{i}\""))),
            }
        }
        text.push_str("</world>\n");
        text
    };
    let s = same(&file(None)).expect("loads");
    assert_eq!(s.nodes.len(), 7_000);
    let bad_value = group(6_500, "\"x\"");
    let e = same(&file(Some((6_500, &bad_value)))).unwrap_err();
    assert!(e.contains("s.xml:6503:"), "{e}");
    let e = same(&file(Some((5_000, "  <group></grp>\n")))).unwrap_err();
    assert!(
        e.contains("malformed XML") || e.contains("s.xml:5003:"),
        "{e}"
    );
    let odd = same(&file(Some((3_000, "  <group><odd/></group>\n")))).expect("loads");
    assert_eq!(odd.warnings.len(), 1, "{:?}", odd.warnings);
}

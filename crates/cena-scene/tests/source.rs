//! Loading through the file-access seam: a scene read from files held in
//! memory ([`cena_scene::source::Memory`]) is the scene read from the disk,
//! with the same warnings and errors, word for word and with the same
//! source lines, for every scene of the workspace, the bad-input corpus
//! and the course.

use std::path::PathBuf;
use std::sync::Arc;

use cena_scene::source::{Disk, Memory, Source};
use cena_scene::{LoadOptions, Scene, SceneError, SceneId};

/// What a load gave, comparable: the scene with one id (every load gets
/// its own), each warning rendered with its source line; or the error,
/// rendered the same way. Source lines come from `source`.
fn outcome(
    loaded: Result<Scene, SceneError>,
    source: &dyn Source,
) -> Result<(Scene, Vec<String>), String> {
    thread_local! {
        static ID: SceneId = SceneId::new();
    }
    loaded
        .map(|mut s| {
            s.id = ID.with(|id| *id);
            let warnings = s.warnings.iter().map(|w| w.render_from(source)).collect();
            (s, warnings)
        })
        .map_err(|e| e.render_from(source))
}

/// The folders whose files are slurped into memory: the workspace's
/// scenes and bad inputs, and the course's files when they are here.
fn folders() -> Vec<PathBuf> {
    let root = std::fs::canonicalize(cena_testkit::workspace_root()).expect("the workspace");
    let mut dirs = vec![root.join("scenes"), root.join("tests/bad")];
    if let Some(course) = cena_testkit::course_if_present() {
        dirs.push(std::fs::canonicalize(course).expect("the course folder"));
    }
    dirs
}

#[test]
fn every_scene_loads_the_same_from_memory_as_from_disk() {
    let mut files = Vec::new();
    for dir in folders() {
        files.extend(cena_testkit::files_under(&dir));
    }
    let memory: Memory = files
        .iter()
        .map(|f| (f, std::fs::read(f).expect("readable")))
        .collect();
    let memory = Arc::new(memory);
    let scenes: Vec<&PathBuf> = files
        .iter()
        .filter(|f| f.extension().is_some_and(|x| x.eq_ignore_ascii_case("xml")))
        // The files a bomb includes build millions of groups when loaded
        // on their own; the bombs themselves are kept.
        .filter(|f| !f.to_string_lossy().contains("/ok/bomb/"))
        .collect();
    assert!(scenes.len() > 50, "{} scene files", scenes.len());
    let (mut loaded, mut failed) = (0, 0);
    for f in scenes {
        for opts in [
            LoadOptions { check_files: true },
            LoadOptions { check_files: false },
        ] {
            let disk = outcome(cena_scene::load_with(f, &opts), &Disk);
            let from_memory = outcome(
                cena_scene::load_from(memory.clone(), f, &opts),
                memory.as_ref(),
            );
            assert!(
                disk == from_memory,
                "{} ({opts:?}):\ndisk:   {disk:?}\nmemory: {from_memory:?}",
                f.display()
            );
            match disk {
                Ok(_) => loaded += 1,
                Err(_) => failed += 1,
            }
        }
    }
    // Both kinds were compared: scenes that load and files that fail.
    assert!(
        loaded > 50 && failed > 20,
        "{loaded} loaded, {failed} failed"
    );
}

/// The scene of the case test: `Scene.xml` named as `scene.xml`, and a
/// model named with `\` and the wrong case.
const CASE_SCENE: &str = r#"<world>
  <input file="scene.xml"/>
  <group><models><model file="parts\Moon.3d"/></models></group>
</world>
"#;

const INCLUDED: &str =
    "<world><group><models><model file=\"parts/moon.3d\"/></models></group></world>\n";

#[test]
fn memory_forgives_case_and_backslashes_with_the_warnings_of_a_linux_disk() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let root = std::fs::canonicalize(dir.path()).expect("canonical");
    std::fs::create_dir_all(root.join("parts")).unwrap();
    std::fs::write(root.join("main.xml"), CASE_SCENE).unwrap();
    std::fs::write(root.join("Scene.xml"), INCLUDED).unwrap();
    std::fs::write(root.join("parts/moon.3d"), "0").unwrap();

    let mut memory = Memory::new();
    memory.insert(root.join("main.xml"), CASE_SCENE.as_bytes().to_vec());
    memory.insert(root.join("Scene.xml"), INCLUDED.as_bytes().to_vec());
    memory.insert(root.join("parts/moon.3d"), b"0".to_vec());
    let memory = Arc::new(memory);
    let main = root.join("main.xml");
    let opts = LoadOptions::default();
    let from_memory = outcome(
        cena_scene::load_from(memory.clone(), &main, &opts),
        memory.as_ref(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let warnings: Vec<&String> = from_memory
        .1
        .iter()
        .filter(|w| w.contains("found '"))
        .collect();
    assert_eq!(warnings.len(), 2, "{:#?}", from_memory.1);
    assert!(
        warnings[0].contains(
            "main.xml:2:10: warning: found 'Scene.xml' for 'scene.xml'; names are case-sensitive on this system"
        ),
        "{}",
        warnings[0]
    );
    assert!(
        warnings[1].contains(
            "main.xml:3:25: warning: found 'parts/moon.3d' for 'parts\\Moon.3d'; write '/' between folders, and names are case-sensitive on this system"
        ),
        "{}",
        warnings[1]
    );
    assert!(
        warnings[0].contains("2 |   <input file=\"scene.xml\"/>"),
        "{}",
        warnings[0]
    );
    assert_eq!(from_memory.0.meshes.len(), 1, "one file, named two ways");

    if root.join("scene.xml").exists() {
        cena_testkit::skip_unrequirable(
            "this temporary folder's file system ignores case, so the disk gives no warning to compare",
            "whether a file system ignores case is not something a variable can require",
        );
        return;
    }
    let disk = outcome(cena_scene::load_with(&main, &opts), &Disk);
    assert!(
        disk == Ok(from_memory.clone()),
        "disk:   {disk:?}\nmemory: {from_memory:?}"
    );
}

#[test]
fn a_file_missing_from_memory_is_missing_even_when_it_is_on_disk() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let main = dir.path().join("main.xml");
    std::fs::write(&main, CASE_SCENE).unwrap();
    std::fs::write(dir.path().join("Scene.xml"), INCLUDED).unwrap();
    let mut memory = Memory::new();
    memory.insert(&main, CASE_SCENE.as_bytes().to_vec());
    let memory = Arc::new(memory);
    let err = cena_scene::load_from(memory.clone(), &main, &LoadOptions::default()).unwrap_err();
    let text = err.render_from(memory.as_ref());
    assert!(
        text.contains("main.xml:2:10: included scene file not found: ")
            && text.contains("2 |   <input file=\"scene.xml\"/>"),
        "{text}"
    );
}

use std::sync::Arc;

use cena_scene::LoadOptions;
use cena_source::Memory;

use super::*;

/// One flat bicubic patch: enough for the generator's patch primitive.
const FLAT_PATCH: &str = "1\n0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15\n16\n\
    0,0,0\n1,0,0\n2,0,0\n3,0,0\n0,1,0\n1,1,0\n2,1,0\n3,1,0\n\
    0,2,0\n1,2,0\n2,2,0\n3,2,0\n0,3,0\n1,3,0\n2,3,0\n3,3,0";

/// A course-style scene at `path` with one `<model>` per `(file, comment)`,
/// each on its own line from line 3.
fn scene_xml(models: &[(&str, &str)]) -> String {
    let mut xml = String::from("<world>\n<group><models>\n");
    for (file, comment) in models {
        xml.push_str(&format!("<model file=\"{file}\"/> {comment}\n"));
    }
    xml.push_str("</models></group></world>\n");
    xml
}

/// `files` with the scene added at `path`, loaded as the browser loads it.
fn missing(mut files: Memory, path: &str, xml: &str) -> Vec<Made> {
    files.insert(path, xml.as_bytes().to_vec());
    let files = Arc::new(files);
    let scene = cena_scene::load_from(
        files.clone(),
        Path::new(path),
        &LoadOptions { check_files: false },
    )
    .expect("the scene loads");
    missing_models(files.as_ref(), &scene, xml)
}

fn triangles(made: &Made) -> usize {
    made.mesh.as_ref().expect("a mesh").triangle_count()
}

#[test]
fn a_commented_model_is_made_where_the_loader_looks() {
    let xml = scene_xml(&[(
        "sphere_1_10_10.3d",
        "<!-- generator sphere 1 10 10 sphere_1_10_10.3d -->",
    )]);
    let made = missing(Memory::new(), "course/phase_1/test_1_3.xml", &xml);
    assert_eq!(made.len(), 1);
    assert_eq!(made[0].path, Path::new("course/phase_1/sphere_1_10_10.3d"));
    assert_eq!(made[0].written, "sphere_1_10_10.3d");
    assert_eq!(
        made[0].command.as_ref().map(GeneratorCommand::spelled),
        Some("generator sphere 1 10 10 sphere_1_10_10.3d".to_string())
    );
    assert!(made[0].notes.is_empty(), "{:?}", made[0].notes);
    let expected = crate::build_mesh(
        &Memory::new(),
        &["sphere", "1", "10", "10"].map(String::from),
        UvLayout::default(),
        None,
    )
    .unwrap();
    assert_eq!(made[0].mesh.as_ref().unwrap(), &expected);
}

#[test]
fn a_command_without_its_primitive_takes_it_from_the_file_name() {
    let xml = scene_xml(&[("box_2_3.3d", "<!-- generator 2 3 box_2_3.3d -->")]);
    let made = missing(Memory::new(), "test_4_3.xml", &xml);
    assert_eq!(made[0].path, Path::new("box_2_3.3d"));
    // A 2×3 box: six faces of 3×3 quads, two triangles each.
    assert_eq!(triangles(&made[0]), 6 * 9 * 2);
    assert_eq!(
        made[0].notes,
        [
            "test_4_3.xml:3:28: the command names no primitive; 'box' taken from the file name box_2_3.3d"
        ]
    );
}

#[test]
fn a_model_without_a_command_is_made_from_its_name() {
    let xml = scene_xml(&[("cone_1_2_4_3.3d", "")]);
    let made = missing(Memory::new(), "kit/test_2_1.xml", &xml);
    assert_eq!(made[0].path, Path::new("kit/cone_1_2_4_3.3d"));
    assert_eq!(
        made[0].command.as_ref().map(|c| c.words.join(" ")),
        Some("cone 1 2 4 3 cone_1_2_4_3.3d".to_string())
    );
    assert!(made[0].mesh.is_ok());
    assert!(
        made[0].notes.len() == 1
            && made[0].notes[0].starts_with("test_2_1.xml:3:")
            && made[0].notes[0].contains("`generator cone 1 2 4 3` read from its name"),
        "{:?}",
        made[0].notes
    );
}

#[test]
fn a_patch_command_reads_its_patch_from_the_files_above() {
    let mut files = Memory::new();
    files.insert("course/flat.patch", FLAT_PATCH.as_bytes().to_vec());
    let xml = scene_xml(&[(
        "bezier_4.3d",
        "<!-- generator patch flat.patch 4 bezier_4.3d -->",
    )]);
    let made = missing(files, "course/phase_3/test_3_1.xml", &xml);
    assert_eq!(triangles(&made[0]), 4 * 4 * 2);
    // Not there: the error says where it looked.
    let made = missing(Memory::new(), "course/phase_3/test_3_1.xml", &xml);
    let err = made[0].mesh.as_ref().unwrap_err().to_string();
    assert_eq!(
        err,
        "course/phase_3/test_3_1.xml:3:29: patch file flat.patch not found in course/phase_3 \
         or any folder above it"
    );
}

#[test]
fn a_model_nothing_makes_is_an_error_naming_its_place() {
    let xml = scene_xml(&[("ghost.3d", "<!-- a world can have a camera -->")]);
    let made = missing(Memory::new(), "kit/test_1_1.xml", &xml);
    assert_eq!(made.len(), 1);
    assert_eq!(made[0].path, Path::new("kit/ghost.3d"));
    assert!(made[0].command.is_none());
    let err = made[0].mesh.as_ref().unwrap_err();
    assert!(
        matches!(err, KitError::NoCommand { line: 3, .. }),
        "{err:?}"
    );
    assert_eq!(
        err.to_string(),
        "kit/test_1_1.xml:3:1: model ghost.3d has no generator command in the comments or a \
         script, no file, and a name that spells none"
    );
}

#[test]
fn models_the_files_have_are_not_made() {
    let mut files = Memory::new();
    files.insert("mine.3d", b"3\n0 0 0\n1 0 0\n0 1 0\n".to_vec());
    files.insert("sphere.3d", b"3\n0 0 0\n1 0 0\n0 1 0\n".to_vec());
    let xml = scene_xml(&[
        ("mine.3d", ""),
        ("sphere.3d", "<!-- generator sphere 1 4 4 sphere.3d -->"),
        ("box_1_1.3d", ""),
    ]);
    let made = missing(files, "test_1_1.xml", &xml);
    let paths: Vec<&Path> = made.iter().map(|m| m.path.as_path()).collect();
    assert_eq!(paths, [Path::new("box_1_1.3d")]);
}

#[test]
fn the_tests_script_wins_and_swapped_numbers_are_reordered() {
    let mut files = Memory::new();
    files.insert(
        "kit/test_1_7.sh",
        b"#!/bin/sh\n./generator sphere 4 4 1 sphere.3d\n".to_vec(),
    );
    let xml = scene_xml(&[("sphere.3d", "<!-- generator sphere 1 10 10 sphere.3d -->")]);
    let made = missing(files, "kit/test_1_7.xml", &xml);
    assert_eq!(triangles(&made[0]), 4 * 4 * 2 - 2 * 4);
    let notes = &made[0].notes;
    assert_eq!(notes.len(), 2, "{notes:?}");
    assert!(
        notes[0].starts_with("test_1_7.xml:3:")
            && notes[0].contains("test_1_7.sh:2:3")
            && notes[0].contains("the script wins"),
        "{notes:?}"
    );
    assert!(
        notes[1].contains("`generator sphere 4 4 1 sphere.3d` is refused")
            && notes[1].contains("`generator sphere 1 4 4 sphere.3d`, is used"),
        "{notes:?}"
    );
}

#[test]
fn a_refused_command_keeps_the_generators_reason() {
    let xml = scene_xml(&[("sphere.3d", "<!-- generator sphere 1 2 sphere.3d -->")]);
    let made = missing(Memory::new(), "test_4_9.xml", &xml);
    let err = made[0].mesh.as_ref().unwrap_err().to_string();
    assert!(
        err.starts_with("test_4_9.xml:3:")
            && err.contains("`generator sphere 1 2 sphere.3d`: sphere: too few parameters"),
        "{err}"
    );
}

#[test]
fn one_file_spelled_two_ways_is_made_once() {
    let xml = scene_xml(&[
        (
            "models\\ball.3d",
            "<!-- generator sphere 1 4 4 models/ball.3d -->",
        ),
        ("models/./ball.3d", ""),
    ]);
    let made = missing(Memory::new(), "test_1_1.xml", &xml);
    assert_eq!(made.len(), 1, "{made:?}");
    assert_eq!(triangles(&made[0]), 4 * 4 * 2 - 2 * 4);
    let mut all = vec![made[0].path.clone()];
    all.extend(made[0].aliases.iter().cloned());
    assert!(all.contains(&PathBuf::from("models/ball.3d")), "{all:?}");
}

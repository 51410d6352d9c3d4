use super::*;

/// One flat bicubic patch: enough for the generator's patch primitive.
const FLAT_PATCH: &str = "1\n0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15\n16\n\
    0,0,0\n1,0,0\n2,0,0\n3,0,0\n0,1,0\n1,1,0\n2,1,0\n3,1,0\n\
    0,2,0\n1,2,0\n2,2,0\n3,2,0\n0,3,0\n1,3,0\n2,3,0\n3,3,0";

fn case(xml: PathBuf) -> TestCase {
    TestCase {
        name: "test_4_9".into(),
        xml,
        phase: Some(4),
        reference: None,
    }
}

#[test]
fn models_are_generated_and_textures_copied_into_the_working_folder() {
    let root = tempfile::tempdir().unwrap();
    let phase = root.path().join("phase_4");
    std::fs::create_dir(&phase).unwrap();
    std::fs::write(root.path().join("flat.patch"), FLAT_PATCH).unwrap();
    std::fs::write(phase.join("earth.jpg"), b"not really a jpeg").unwrap();
    let xml = phase.join("test_4_9.xml");
    std::fs::write(
        &xml,
        "<world>\n<group><models>\n\
         <model file=\"box_2_3.3d\"> <!-- generator 2 3 box_2_3.3d -->\n\
           <texture file=\"earth.jpg\"/></model>\n\
         <model file=\"bezier_4.3d\"/> <!-- generator patch flat.patch 4 bezier_4.3d -->\n\
         <model file=\"box_2_3.3d\"/>\n\
         </models></group></world>",
    )
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let p = prepare(&case(xml), out.path()).unwrap();
    let dir = out.path().join("test_4_9");
    assert_eq!(p.xml, dir.join("test_4_9.xml"));
    for f in ["box_2_3.3d", "bezier_4.3d", "earth.jpg", "test_4_9.xml"] {
        assert!(dir.join(f).is_file(), "{f} missing in {}", dir.display());
    }
    let box_mesh = cena_mesh::read_model(&dir.join("box_2_3.3d")).unwrap();
    // A 2×3 box: six faces of 3×3 quads, two triangles each.
    assert_eq!(box_mesh.triangle_count(), 6 * 9 * 2);
    assert!(p.notes.iter().any(|n| n.contains("'box'")), "{:?}", p.notes);
    // The copy loads with every file present.
    cena_scene::load(&p.xml).unwrap();
}

#[test]
fn a_model_without_command_or_file_is_an_error_naming_it() {
    let root = tempfile::tempdir().unwrap();
    let xml = root.path().join("test_1_1.xml");
    std::fs::write(
        &xml,
        "<world><group><models>\n<model file=\"ghost.3d\"/></models></group></world>",
    )
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let err = format!("{:#}", prepare(&case(xml), out.path()).unwrap_err());
    assert!(err.contains("ghost.3d") && err.contains(":2:"), "{err}");
}

#[test]
fn a_model_named_the_course_way_is_generated_from_its_name() {
    let root = tempfile::tempdir().unwrap();
    let xml = root.path().join("test_2_1.xml");
    std::fs::write(
        &xml,
        "<world><group><models>\n<model file=\"box_2_3.3d\"/></models></group></world>",
    )
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let prepared = prepare(&case(xml), out.path()).expect("prepares");
    let made = out.path().join("test_4_9").join("box_2_3.3d");
    let mesh = cena_mesh::read_model(&made).expect("the box was generated");
    assert_eq!(mesh.triangle_count(), 6 * 3 * 3 * 2);
    assert!(
        prepared
            .notes
            .iter()
            .any(|n| n.starts_with("test_2_1.xml:2:") && n.contains("generator box 2 3")),
        "{:?}",
        prepared.notes
    );
}

#[test]
fn a_missing_patch_file_says_where_it_looked() {
    let root = tempfile::tempdir().unwrap();
    let xml = root.path().join("test_3_1.xml");
    std::fs::write(
        &xml,
        "<world><group><models><model file=\"bezier_10.3d\"/>\
         <!-- generator patch nowhere.patch 10 bezier_10.3d --></models></group></world>",
    )
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let err = format!("{:#}", prepare(&case(xml), out.path()).unwrap_err());
    assert!(err.contains("nowhere.patch not found"), "{err}");
}

#[test]
fn an_existing_model_file_is_copied_when_no_command_makes_it() {
    let root = tempfile::tempdir().unwrap();
    let xml = root.path().join("test_1_1.xml");
    std::fs::write(
        &xml,
        "<world><group><models><model file=\"mine.3d\"/></models></group></world>",
    )
    .unwrap();
    std::fs::write(root.path().join("mine.3d"), "3\n0 0 0\n1 0 0\n0 1 0\n").unwrap();
    let out = tempfile::tempdir().unwrap();
    prepare(&case(xml), out.path()).unwrap();
    assert!(out.path().join("test_4_9/mine.3d").is_file());
}

fn one_model_scene(root: &Path, name: &str, model: &str, comment: &str) -> PathBuf {
    let xml = root.join(name);
    std::fs::write(
        &xml,
        format!(
            "<world>\n<group><models>\n<model file=\"{model}\"/> {comment}\n</models></group></world>"
        ),
    )
    .unwrap();
    xml
}

fn triangles(out: &Path, model: &str) -> usize {
    cena_mesh::read_model(&out.join("test_4_9").join(model))
        .unwrap()
        .triangle_count()
}

#[test]
fn the_tests_script_wins_over_its_comment_with_a_note() {
    let root = tempfile::tempdir().unwrap();
    let xml = one_model_scene(
        root.path(),
        "test_1_7.xml",
        "sphere.3d",
        "<!-- generator sphere 1 10 10 sphere.3d -->",
    );
    std::fs::write(
        root.path().join("test_1_7.sh"),
        "#!/bin/sh\n./generator sphere 1 4 4 sphere.3d\n",
    )
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let p = prepare(&case(xml), out.path()).unwrap();
    assert_eq!(triangles(out.path(), "sphere.3d"), 4 * 4 * 2 - 2 * 4);
    assert!(
        p.notes.iter().any(|n| n.starts_with("test_1_7.xml:3:")
            && n.contains("test_1_7.sh:2:3")
            && n.contains("the script wins")),
        "{:?}",
        p.notes
    );
}

#[test]
fn a_comment_writing_another_name_is_paired_by_family() {
    let root = tempfile::tempdir().unwrap();
    std::fs::write(root.path().join("flat.patch"), FLAT_PATCH).unwrap();
    let xml = one_model_scene(
        root.path(),
        "test_4_9.xml",
        "teapot.3d",
        "<!-- generator patch flat.patch 2 bezier.3d -->",
    );
    let out = tempfile::tempdir().unwrap();
    let p = prepare(&case(xml), out.path()).unwrap();
    assert_eq!(triangles(out.path(), "teapot.3d"), 2 * 2 * 2);
    assert!(
        p.notes
            .iter()
            .any(|n| n.contains("writes bezier.3d, not teapot.3d")),
        "{:?}",
        p.notes
    );
}

#[test]
fn swapped_numbers_are_put_in_the_only_valid_order() {
    let root = tempfile::tempdir().unwrap();
    let xml = one_model_scene(
        root.path(),
        "test_4_9.xml",
        "sphere.3d",
        "<!-- generator sphere 4 4 1 sphere.3d -->",
    );
    let out = tempfile::tempdir().unwrap();
    let p = prepare(&case(xml), out.path()).unwrap();
    assert_eq!(triangles(out.path(), "sphere.3d"), 4 * 4 * 2 - 2 * 4);
    assert!(
        p.notes.iter().any(
            |n| n.contains("`generator sphere 4 4 1 sphere.3d` is refused")
                && n.contains("`generator sphere 1 4 4 sphere.3d`, is used")
        ),
        "{:?}",
        p.notes
    );
}

#[test]
fn an_invalid_command_names_its_place_and_the_parsers_reason() {
    let root = tempfile::tempdir().unwrap();
    let xml = one_model_scene(
        root.path(),
        "test_4_9.xml",
        "sphere.3d",
        "<!-- generator sphere 1 2 sphere.3d -->",
    );
    let out = tempfile::tempdir().unwrap();
    let err = format!("{:#}", prepare(&case(xml.clone()), out.path()).unwrap_err());
    let at = format!("{}:3:", xml.display());
    assert!(err.starts_with(&at) && err.contains("sphere"), "{err}");
}

#[test]
fn an_unloadable_scene_is_an_error_that_starts_with_its_place() {
    let root = tempfile::tempdir().unwrap();
    let xml = root.path().join("test_1_1.xml");
    std::fs::write(
        &xml,
        "<world>\n  <group>\n    <models>\n  </group>\n</world>\n",
    )
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let err = format!("{:#}", prepare(&case(xml.clone()), out.path()).unwrap_err());
    assert!(err.starts_with(&format!("{}:", xml.display())), "{err}");
    let rest = &err[xml.display().to_string().len() + 1..];
    let mut parts = rest.splitn(3, ':');
    let (line, col) = (parts.next().unwrap(), parts.next().unwrap());
    assert!(
        line.parse::<u32>().is_ok() && col.parse::<u32>().is_ok(),
        "{err}"
    );
}

#[test]
fn models_above_the_scenes_folder_stay_inside_the_working_folder() {
    let root = tempfile::tempdir().unwrap();
    let phase = root.path().join("phase_1");
    std::fs::create_dir(&phase).unwrap();
    let xml = one_model_scene(
        &phase,
        "test_4_9.xml",
        "..\\models\\ball.3d",
        "<!-- generator sphere 1 4 4 ../models/ball.3d -->",
    );
    let out = tempfile::tempdir().unwrap();
    let p = prepare(&case(xml), out.path()).unwrap();
    let dir = out.path().join("test_4_9");
    assert_eq!(p.xml, dir.join("scene").join("test_4_9.xml"));
    assert!(dir.join("models").join("ball.3d").is_file());
    cena_scene::load(&p.xml).expect("the copy finds its model");
    assert_eq!(folders_above("../../a/b.3d"), 2);
    assert_eq!(folders_above("a/../../b.3d"), 1);
    assert_eq!(folders_above("a\\b.3d"), 0);
}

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
            .any(|n| n.starts_with("2:") && n.contains("generator box 2 3")),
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

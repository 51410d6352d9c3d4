//! `cena export`: the structure of the glTF it writes, and its animation
//! evaluated back (by cena-mesh's glTF reader) against the scene's own
//! `Scene::world_transforms` at many times.

use std::path::Path;
use std::process::Command;

use cena::export::{keys, scene_to_glb};
use cena_mesh::{Mesh, formats::read_gltf_posed, primitives, write_model};
use glam::Vec3;
use serde_json::Value;

/// A scene using every exported feature, with its models written.
const SCENE: &str = r#"<world>
  <window width="320" height="240"/>
  <camera><position x="6" y="5" z="9"/><lookAt x="0" y="0" z="0"/><up x="0" y="1" z="0"/>
    <projection fov="50" near="0.5" far="100"/></camera>
  <lights>
    <light type="point" posx="3" posy="4" posz="2"/>
    <light type="directional" dirx="1" diry="1" dirz="0"/>
    <light type="spot" posx="0" posy="5" posz="0" dirx="0" diry="-1" dirz="0" cutoff="30"/>
  </lights>
  <group name="spinner">
    <transform><translate x="2" y="0" z="0"/><rotate time="7" x="0" y="1" z="0"/>
      <scale x="1" y="0.5" z="1"/></transform>
    <models><model file="sphere.3d"/>
      <model file="sphere.3d"><color><diffuse R="255" G="0" B="0"/></color></model></models>
    <group name="moon">
      <transform><rotate angle="30" x="1" y="0" z="0"/><translate x="0" y="0" z="2"/>
        <rotate time="3" x="0" y="0" z="1"/></transform>
      <models><model file="box.3d"/></models>
    </group>
  </group>
  <group name="flyer">
    <transform><translate time="11" align="true"><point x="3" y="0" z="0"/><point x="0" y="1" z="3"/>
      <point x="-3" y="0" z="0"/><point x="0" y="-1" z="-3"/></translate>
      <scale x="0.5" y="0.5" z="0.5"/></transform>
    <models><model file="box.3d"/></models>
  </group>
  <group name="walker">
    <transform><translate time="4"><point x="0" y="0" z="0"/><point x="4" y="0" z="0"/>
      <point x="4" y="3" z="1"/><point x="0" y="2" z="-2"/><point x="-1" y="1" z="0"/></translate></transform>
    <models><model file="box.3d"/></models>
  </group>
</world>"#;

fn write_scene(dir: &Path, xml: &str) -> cena_scene::Scene {
    write_model(&dir.join("sphere.3d"), &primitives::sphere(1.0, 8, 6)).unwrap();
    write_model(&dir.join("box.3d"), &primitives::box_xyz(0.4, 0.4, 0.4, 1)).unwrap();
    let path = dir.join("scene.xml");
    std::fs::write(&path, xml).unwrap();
    cena_scene::load(&path).expect("test scene loads")
}

/// The JSON chunk of a GLB.
fn gltf_json(glb: &[u8]) -> Value {
    assert_eq!(&glb[0..4], b"glTF");
    let len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    assert_eq!(&glb[16..20], b"JSON");
    serde_json::from_slice(&glb[20..20 + len]).expect("JSON chunk")
}

/// Every instance's mesh vertices placed by the scene at `t`, in the order
/// the glTF reader visits the exported nodes.
fn expected_vertices(scene: &cena_scene::Scene, t: f32) -> Vec<Vec3> {
    let mut cache = std::collections::HashMap::<u32, Mesh>::new();
    let mut out = Vec::new();
    for inst in scene.world_transforms(t) {
        let mesh = cache.entry(inst.mesh.0).or_insert_with(|| {
            cena_mesh::read_model(&scene.meshes[inst.mesh.0 as usize].path).unwrap()
        });
        out.extend(
            mesh.vertices
                .iter()
                .map(|v| inst.world.transform_point3(Vec3::from(v.position))),
        );
    }
    out
}

/// The largest distance between the exported scene posed at `t` and the
/// scene itself.
fn pose_error(scene: &cena_scene::Scene, glb: &[u8], t: f32) -> f32 {
    let posed = read_gltf_posed(Path::new("export.glb"), glb, Some(t)).expect("reads back");
    let expected = expected_vertices(scene, t);
    assert_eq!(
        posed.vertices.len(),
        expected.len(),
        "vertex count at t={t}"
    );
    posed
        .vertices
        .iter()
        .zip(&expected)
        .map(|(a, b)| (Vec3::from(a.position) - *b).length())
        .fold(0.0, f32::max)
}

#[test]
fn hierarchy_meshes_materials_lights_camera_and_animations_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SCENE);
    let out = scene_to_glb(&scene).expect("exports");
    let doc = gltf_json(&out.bytes);
    let meshes = doc["meshes"].as_array().unwrap();
    // sphere in two colours, box in one: three meshes, two vertex sets.
    assert_eq!(meshes.len(), 3, "{meshes:?}");
    let position = |m: &Value| m["primitives"][0]["attributes"]["POSITION"].clone();
    assert_eq!(
        position(&meshes[0]),
        position(&meshes[1]),
        "sphere data shared"
    );
    assert_ne!(position(&meshes[0]), position(&meshes[2]));
    let red = &doc["materials"][meshes[1]["primitives"][0]["material"].as_u64().unwrap() as usize];
    assert_eq!(
        red["pbrMetallicRoughness"]["baseColorFactor"],
        serde_json::json!([1.0, 0.0, 0.0, 1.0])
    );
    assert_eq!(red["extras"]["cena"]["shininess"], 0.0);
    let cam = &doc["cameras"][0]["perspective"];
    assert!((cam["yfov"].as_f64().unwrap() - 50f64.to_radians()).abs() < 1e-6);
    assert_eq!(cam["znear"], 0.5);
    let lights = doc["extensions"]["KHR_lights_punctual"]["lights"]
        .as_array()
        .unwrap();
    let types: Vec<&str> = lights.iter().map(|l| l["type"].as_str().unwrap()).collect();
    assert_eq!(types, ["point", "directional", "spot"]);
    let outer = lights[2]["spot"]["outerConeAngle"].as_f64().unwrap();
    assert!((outer - 30f64.to_radians()).abs() < 1e-6, "{outer}");
    // spinner, moon, flyer, walker: one animation per animated transform.
    let anims = doc["animations"].as_array().unwrap();
    assert_eq!(anims.len(), 4, "{anims:?}");
    let paths: Vec<usize> = anims
        .iter()
        .map(|a| a["channels"].as_array().unwrap().len())
        .collect();
    assert_eq!(
        paths,
        [1, 1, 2, 1],
        "flyer (aligned) has translation and rotation"
    );
    assert!(
        doc["extensionsUsed"]
            .as_array()
            .unwrap()
            .contains(&"KHR_lights_punctual".into())
    );
}

#[test]
fn exported_pose_matches_the_scene_at_rest_and_when_played() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), SCENE);
    let glb = scene_to_glb(&scene).unwrap().bytes;
    // At rest (no animation played) the file shows the t = 0 frame.
    let rest = read_gltf_posed(Path::new("export.glb"), &glb, None).unwrap();
    let at0 = expected_vertices(&scene, 0.0);
    let rest_err = rest
        .vertices
        .iter()
        .zip(&at0)
        .map(|(a, b)| (Vec3::from(a.position) - *b).length())
        .fold(0.0, f32::max);
    let first_bad = rest
        .vertices
        .iter()
        .zip(&at0)
        .position(|(a, b)| (Vec3::from(a.position) - *b).length() >= 1e-4);
    assert!(
        rest_err < 1e-4,
        "rest pose differs from t=0 by {rest_err}, first at vertex {first_bad:?} of {}",
        at0.len()
    );
    // The scene spans about 8 units; 0.1% of the flyer's 6-unit loop is 6e-3.
    for t in [0.0, 0.8, 2.5, 5.0, 6.99, 13.3, 100.25] {
        let err = pose_error(&scene, &glb, t);
        assert!(err < 6e-3, "at t={t} the exported pose is {err} away");
    }
}

#[test]
fn catmull_rom_translation_stays_within_a_thousandth_of_the_curve_size() {
    let dir = tempfile::tempdir().unwrap();
    let xml = r#"<world><group><transform><translate time="9.5">
        <point x="0" y="0" z="0"/><point x="10" y="0" z="0"/><point x="10" y="7" z="3"/>
        <point x="-4" y="2" z="-8"/><point x="-6" y="-1" z="1"/><point x="1" y="9" z="2"/>
      </translate></transform><models><model file="box.3d"/></models></group></world>"#;
    let scene = write_scene(dir.path(), xml);
    let glb = scene_to_glb(&scene).unwrap().bytes;
    let cena_scene::Transform::CatmullRom { points, .. } = &scene.nodes[0].transforms[0] else {
        panic!("the group's transform is a curve")
    };
    let size = keys::curve_size(points);
    let mut worst = 0.0f32;
    for k in 0..997 {
        let t = 9.5 * k as f32 / 997.0;
        worst = worst.max(pose_error(&scene, &glb, t));
    }
    let ratio = worst / size;
    eprintln!("largest deviation {worst} on a curve of size {size}: {ratio:.2e}");
    assert!(ratio <= 1e-3, "deviation {ratio:.2e} of the curve's size");
}

#[test]
fn the_cli_writes_a_glb_and_refuses_other_extensions_and_broken_models() {
    let dir = tempfile::tempdir().unwrap();
    write_scene(dir.path(), SCENE);
    let cena = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_cena"))
            .args(args)
            .current_dir(dir.path())
            .output()
            .unwrap()
    };
    let o = cena(&["export", "scene.xml", "-o", "out.glb"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = std::fs::read(dir.path().join("out.glb")).unwrap();
    assert_eq!(&bytes[0..4], b"glTF");
    let o = cena(&["export", "scene.xml", "-o", "out.gltf"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains(".glb"));
    std::fs::write(dir.path().join("box.3d"), "3\n1\nnot a model\n").unwrap();
    let o = cena(&["export", "scene.xml", "-o", "broken.glb"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("box.3d"), "the message names the model: {err}");
    assert!(!dir.path().join("broken.glb").exists(), "no partial file");
    let o = cena(&["export", "scene.xml", "-o", "kept.glb", "--keep-going"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("box.3d") && err.contains("left out (--keep-going)"),
        "{err}"
    );
    let json = gltf_json(&std::fs::read(dir.path().join("kept.glb")).unwrap());
    let names: Vec<_> = json["meshes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap_or("").to_string())
        .collect();
    assert!(
        !names.is_empty() && names.iter().all(|n| n.contains("sphere")),
        "{names:?}"
    );
}

#[test]
fn models_without_triangles_are_left_out_with_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    // Nothing at all, vertices without strips, and a strip too short for a triangle.
    std::fs::write(dir.path().join("zero.3d"), "0\n0\n").unwrap();
    std::fs::write(
        dir.path().join("short.3d"),
        "2\n1\n0 0 0 0 1 0 0 0\n1 0 0 0 1 0 0 0\n0 1\n",
    )
    .unwrap();
    let scene = write_scene(
        dir.path(),
        r#"<world><group><models><model file="zero.3d"/><model file="sphere.3d"/>
        <model file="short.3d"/><model file="zero.3d"/></models></group></world>"#,
    );
    let ex = scene_to_glb(&scene).expect("exports");
    let empty: Vec<_> = ex
        .warnings
        .iter()
        .filter(|w| w.contains("has no triangles"))
        .collect();
    assert_eq!(
        empty.len(),
        2,
        "one warning per empty file: {:?}",
        ex.warnings
    );
    assert!(
        empty[0].contains("zero.3d") && empty[0].contains("scene.xml:1:"),
        "{empty:?}"
    );
    let json = gltf_json(&ex.bytes);
    let meshes = json["meshes"].as_array().expect("the sphere's mesh");
    assert_eq!(meshes.len(), 1, "only the sphere is a mesh: {meshes:?}");
    for a in json["accessors"].as_array().unwrap() {
        assert!(a["count"].as_u64().unwrap() > 0, "an empty accessor: {a}");
    }
    assert!(json["buffers"].as_array().is_some_and(|b| !b.is_empty()));
}

/// The glTF sampler carries the look's minification: GL's constants, which
/// glTF uses (9729 linear, 9986 nearest-mipmap-linear, 9987 trilinear).
#[test]
fn the_sampler_carries_the_looks_texture_filter() {
    let dir = tempfile::tempdir().unwrap();
    image::RgbaImage::from_pixel(2, 2, image::Rgba([200, 100, 50, 255]))
        .save(dir.path().join("t.png"))
        .unwrap();
    let scene = write_scene(
        dir.path(),
        r#"<scene><group><models><model file="sphere.3d" texture="t.png"/></models></group></scene>"#,
    );
    for (look, min) in [
        (None, 9986),
        (Some(cena_scene::Look::Course), 9729),
        (Some(cena_scene::Look::Modern), 9987),
    ] {
        let look = look.unwrap_or(cena_scene::Look::for_dialect(scene.dialect));
        let glb = cena::export::scene_to_glb_look(&scene, false, look)
            .expect("exports")
            .bytes;
        let sampler = &gltf_json(&glb)["samplers"][0];
        assert_eq!(sampler["minFilter"], min, "{look}: {sampler}");
        assert_eq!(sampler["magFilter"], 9729, "{look}: {sampler}");
    }
}

//! Tests of the glTF reader: non-finite data, missing buffers, and files
//! that made the gltf crate panic.

use super::*;

fn triangle(bad: Option<(usize, f32)>) -> Mesh {
    let mut v = [
        Vertex::new([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0]),
        Vertex::new([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0]),
        Vertex::new([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0]),
    ];
    if let Some((i, x)) = bad {
        v[i].position[1] = x;
    }
    Mesh {
        vertices: v.to_vec(),
        primitives: Primitives::Triangles(vec![0, 1, 2]),
    }
}

#[test]
fn nan_and_infinite_positions_are_refused_naming_the_vertex() {
    let path = Path::new("m.glb");
    let glb = crate::formats::mesh_to_glb(&triangle(Some((2, f32::NAN))));
    let e = read_gltf_posed(path, &glb, None)
        .expect_err("a NaN position")
        .to_string();
    assert!(
        e.contains("m.glb") && e.contains("POSITION of vertex 2"),
        "{e}"
    );
    assert!(e.contains("expected a finite number"), "{e}");
    // Our writer puts an infinite bound into the JSON as null, which the
    // glTF parser refuses before the data is read: refused either way.
    for x in [f32::INFINITY, f32::NEG_INFINITY] {
        let glb = crate::formats::mesh_to_glb(&triangle(Some((1, x))));
        let e = read_gltf_posed(path, &glb, None).expect_err("an infinite position");
        assert!(e.to_string().contains("m.glb"), "{x}: {e}");
    }
    let good = crate::formats::mesh_to_glb(&triangle(None));
    assert!(read_gltf_posed(path, &good, None).is_ok());
}

#[test]
fn the_fuzz_finding_is_refused() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/regressions/model_glb-nonfinite-vertex");
    let bytes = std::fs::read(&path).expect("the fuzz regression input");
    let e = read_gltf_posed(&path, &bytes, None).expect_err("a non-finite vertex");
    assert!(e.to_string().contains("finite"), "{e}");
}

#[test]
fn a_missing_external_buffer_is_named() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("ship.gltf");
    std::fs::write(
        &path,
        r#"{"asset":{"version":"2.0"},"buffers":[{"uri":"ship.bin","byteLength":12}]}"#,
    )
    .unwrap();
    let e = read_gltf_posed(&path, &[], None)
        .expect_err("no ship.bin")
        .to_string();
    assert!(e.contains("buffer 0 ('ship.bin') not found"), "{e}");
    assert!(
        e.contains(&dir.path().join("ship.bin").display().to_string()),
        "{e}"
    );
}

#[test]
fn a_file_that_makes_the_gltf_crate_panic_is_an_error() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/regressions/model_glb-accessor-index-panic");
    let bytes = std::fs::read(&path).expect("the fuzz regression input");
    let e = read_gltf_posed(&path, &bytes, None).expect_err("a broken accessor index");
    assert!(e.to_string().contains("not a readable glTF file"), "{e}");
    // Panics outside the glTF reader still reach the default hook.
    assert!(std::panic::catch_unwind(|| panic!("still loud")).is_err());
}

/// A TEXCOORD_0 accessor of u32 made the gltf crate's reader hit
/// `unreachable!` (fuzz finding): refused, naming the attribute and type.
#[test]
fn an_attribute_of_the_wrong_type_is_refused_before_reading() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/regressions/model_glb-texcoord-u32-unreachable");
    let bytes = std::fs::read(&path).expect("the fuzz regression input");
    let e = read_gltf_posed(&path, &bytes, None).expect_err("a u32 TEXCOORD_0");
    let msg = e.to_string();
    assert!(msg.contains("TexCoords(0)") && msg.contains("U32"), "{msg}");
}

#[test]
fn strips_and_fans_unroll_with_one_winding() {
    use gltf::mesh::Mode;
    // A strip of a quad: (0 1 2) and (2 1 3), both counter-clockwise.
    assert_eq!(
        triangle_list(Mode::TriangleStrip, vec![0, 1, 2, 3]),
        [0, 1, 2, 2, 1, 3]
    );
    // Strip joins (a repeated index) give no triangles.
    assert_eq!(
        triangle_list(Mode::TriangleStrip, vec![0, 1, 2, 2, 3, 4]),
        [0, 1, 2, 3, 2, 4]
    );
    assert_eq!(
        triangle_list(Mode::TriangleFan, vec![0, 1, 2, 3]),
        [0, 1, 2, 0, 2, 3]
    );
    assert!(triangle_list(Mode::TriangleFan, vec![0, 1]).is_empty());
    assert_eq!(triangle_list(Mode::Triangles, vec![2, 1, 0]), [2, 1, 0]);
}

/// A glTF whose mesh holds a quad as a triangle strip, the same quad as a
/// fan, and its outline as lines (as CAD tools export edges): the strip
/// and fan read as four triangles facing +Z, the lines are left out.
#[test]
fn strip_fan_and_line_primitives_in_one_file() {
    let dir = tempfile::tempdir().expect("temp dir");
    let quad: [[f32; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [1.0, 1.0, 0.0],
    ];
    let bin: Vec<u8> = quad
        .iter()
        .flatten()
        .flat_map(|f| f.to_le_bytes())
        .collect();
    std::fs::write(dir.path().join("q.bin"), &bin).unwrap();
    // The fan's order around the quad: 0 1 3 2.
    let fan: Vec<u8> = [0u16, 1, 3, 2]
        .iter()
        .flat_map(|i| i.to_le_bytes())
        .collect();
    std::fs::write(dir.path().join("f.bin"), &fan).unwrap();
    let json = r#"{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
      "nodes":[{"mesh":0}],
      "buffers":[{"uri":"q.bin","byteLength":48},{"uri":"f.bin","byteLength":8}],
      "bufferViews":[{"buffer":0,"byteLength":48},{"buffer":1,"byteLength":8}],
      "accessors":[
        {"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
        {"bufferView":1,"componentType":5123,"count":4,"type":"SCALAR"}],
      "meshes":[{"name":"quad","primitives":[
        {"attributes":{"POSITION":0},"mode":5},
        {"attributes":{"POSITION":0},"indices":1,"mode":6},
        {"attributes":{"POSITION":0},"mode":1}]}]}"#;
    let path = dir.path().join("q.gltf");
    std::fs::write(&path, json).unwrap();
    let m = read_gltf_posed(&path, json.as_bytes(), None).expect("strips and fans read");
    let tris = m.triangles();
    assert_eq!(tris.len(), 4, "{tris:?}");
    for t in tris {
        let p = |i: u32| m.vertices[i as usize].position;
        let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
        let z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        assert!(z > 0.0, "triangle {t:?} faces away");
    }
}

/// A file that requires an extension cena does not read names it and
/// says what to do (and no stray `;` ends the message).
#[test]
fn a_required_extension_is_named_with_what_to_do() {
    let dir = tempfile::tempdir().expect("temp dir");
    for (ext, hint) in [
        ("KHR_mesh_quantization", "gltfpack with -noq"),
        ("KHR_draco_mesh_compression", "without Draco compression"),
        ("EXT_unknown_thing", "export the model without it"),
    ] {
        let json = format!(
            r#"{{"asset":{{"version":"2.0"}},"extensionsUsed":["{ext}"],"extensionsRequired":["{ext}"]}}"#
        );
        let path = dir.path().join("m.gltf");
        std::fs::write(&path, &json).unwrap();
        let e = read_gltf_posed(&path, json.as_bytes(), None)
            .expect_err("an unsupported required extension")
            .to_string();
        assert!(
            e.contains(&format!(
                "requires the glTF extension {ext}, which cena does not read"
            )),
            "{e}"
        );
        assert!(e.contains(hint) && !e.ends_with(';'), "{e}");
    }
}

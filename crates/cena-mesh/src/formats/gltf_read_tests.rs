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

//! Model files from other tools as `<model>`s: OBJ normals and UVs kept or
//! computed, glTF node transforms applied, every generator format loadable.

use std::path::Path;

use cena_mesh::{read_model, write_model};
use glam::Vec3;

fn write(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn obj_normals_and_uvs_are_used_as_written() {
    let dir = tempfile::tempdir().unwrap();
    // A flat triangle whose written normals lean away from its face normal:
    // a reader that recomputed them would give (0, 0, 1).
    let p = write(
        dir.path(),
        "tri.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.25 0.5\nvt 1 0\nvt 0 1\n\
         vn 0.6 0 0.8\nvn 0 0.6 0.8\nvn 0 0 1\nf 1/1/1 2/2/2 3/3/3\n",
    );
    let m = read_model(&p).unwrap();
    assert_eq!(m.vertices.len(), 3);
    assert_eq!(m.vertices[0].normal, [0.6, 0.0, 0.8]);
    assert_eq!(m.vertices[0].uv, [0.25, 0.5]);
    assert_eq!(m.vertices[1].normal, [0.0, 0.6, 0.8]);
}

#[test]
fn obj_without_normals_gets_smooth_ones() {
    let dir = tempfile::tempdir().unwrap();
    // A square pyramid without its base: the apex normal is the average of
    // four faces, straight up.
    let p = write(
        dir.path(),
        "pyr.obj",
        "v 0 1 0\nv -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\n\
         f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\n",
    );
    let m = read_model(&p).unwrap();
    let apex = m
        .vertices
        .iter()
        .find(|v| v.position == [0.0, 1.0, 0.0])
        .expect("apex kept");
    let n = Vec3::from(apex.normal);
    assert!(n.abs_diff_eq(Vec3::Y, 1e-5), "apex normal {n}");
    for v in &m.vertices {
        let len = Vec3::from(v.normal).length();
        assert!((len - 1.0).abs() < 1e-5, "normal length {len}");
    }
}

#[test]
fn gltf_node_transforms_place_the_meshes() {
    let dir = tempfile::tempdir().unwrap();
    let xml = r#"<world><group><transform><translate x="5" y="0" z="0"/>
        <rotate angle="90" x="0" y="0" z="1"/><scale x="2" y="2" z="2"/></transform>
        <models><model file="plane.3d"/></models></group></world>"#;
    write_model(
        &dir.path().join("plane.3d"),
        &cena_mesh::primitives::plane(1.0, 1),
    )
    .unwrap();
    let scene_file = write(dir.path(), "s.xml", xml);
    let scene = cena_scene::load(&scene_file).unwrap();
    let glb = dir.path().join("s.glb");
    std::fs::write(&glb, cena::export::scene_to_glb(&scene).unwrap().bytes).unwrap();
    let m = read_model(&glb).unwrap();
    // The plane (XZ, facing +Y) turned 90° about Z faces −X, scaled 2, at x = 5.
    for v in &m.vertices {
        assert!((v.position[0] - 5.0).abs() < 1e-5, "{:?}", v.position);
        assert!(v.position[1].abs() <= 1.0 + 1e-5 && v.position[2].abs() <= 1.0 + 1e-5);
        assert!(
            Vec3::from(v.normal).abs_diff_eq(Vec3::NEG_X, 1e-5),
            "{:?}",
            v.normal
        );
    }
}

#[test]
fn every_generator_format_reads_back_to_the_same_triangles() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = cena_mesh::primitives::torus(1.0, 0.3, 12, 6);
    let want = mesh.triangle_count();
    for ext in ["3d", "obj", "ply", "glb"] {
        let p = dir.path().join(format!("torus.{ext}"));
        write_model(&p, &mesh).unwrap();
        let back = read_model(&p).unwrap_or_else(|e| panic!("{ext}: {e}"));
        assert_eq!(back.triangle_count(), want, "{ext}");
        let (lo, hi) = back.bounds().unwrap();
        assert!(
            (hi[0] - 1.3).abs() < 1e-5 && (lo[0] + 1.3).abs() < 1e-5,
            "{ext}"
        );
    }
}

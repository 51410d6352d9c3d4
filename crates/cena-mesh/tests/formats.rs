//! Write-then-read round trips for every format, the older `.3d` layouts,
//! and hostile `.3d` input that must fail cleanly.

use std::path::Path;

use cena_mesh::formats::{ThreeDLayout, read_3d, read_3d_file};
use cena_mesh::{Mesh, Shape, read_model, write_model};

fn sample() -> Mesh {
    Shape::Sphere {
        radius: 1.5,
        slices: 7,
        stacks: 5,
    }
    .build()
    .unwrap()
}

/// Compares two meshes triangle by triangle through their vertex values.
fn same_triangles(a: &Mesh, b: &Mesh, uv: bool, tol: f32) {
    let ta = a.triangles();
    let tb = b.triangles();
    assert_eq!(ta.len(), tb.len(), "triangle count");
    for (x, y) in ta.iter().zip(&tb) {
        for k in 0..3 {
            let (va, vb) = (a.vertices[x[k] as usize], b.vertices[y[k] as usize]);
            let close = |p: &[f32], q: &[f32]| p.iter().zip(q).all(|(s, t)| (s - t).abs() <= tol);
            assert!(
                close(&va.position, &vb.position) && close(&va.normal, &vb.normal),
                "{va:?} vs {vb:?}"
            );
            if uv {
                assert!(close(&va.uv, &vb.uv), "{va:?} vs {vb:?}");
            }
        }
    }
}

#[test]
fn every_format_round_trips() {
    let dir = tempfile::tempdir().unwrap();
    let m = sample();
    for ext in ["3d", "obj", "ply", "glb"] {
        let p = dir.path().join(format!("m.{ext}"));
        write_model(&p, &m).unwrap();
        let back = read_model(&p).unwrap();
        // glTF flips v twice (1 - (1 - v)), which may round by one ulp.
        let tol = if ext == "glb" { 1e-6 } else { 0.0 };
        same_triangles(&m, &back, true, tol);
        if ext == "3d" {
            assert_eq!(back, m, ".3d must be exact, strips included");
        }
    }
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 4, "temporary files left behind: {names:?}");
}

#[test]
fn glb_has_aligned_chunks_and_accessor_bounds() {
    let bytes = cena_mesh::formats::mesh_to_glb(&sample());
    assert_eq!(&bytes[0..4], b"glTF");
    assert_eq!(
        u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize,
        bytes.len()
    );
    let json_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    assert_eq!(json_len % 4, 0);
    assert_eq!(&bytes[16..20], b"JSON");
    let doc: serde_json::Value = serde_json::from_slice(&bytes[20..20 + json_len]).unwrap();
    let pos = &doc["accessors"][0];
    assert_eq!(pos["min"][1], serde_json::json!(-1.5));
    assert_eq!(pos["max"][1], serde_json::json!(1.5));
    assert_eq!(&bytes[24 + json_len..28 + json_len], b"BIN\0");
    assert_eq!(bytes.len() % 4, 0);
}

#[test]
fn native_text_is_the_documented_layout() {
    let m = Shape::Plane {
        length: 2.0,
        divisions: 1,
    }
    .build()
    .unwrap();
    let mut out = Vec::new();
    cena_mesh::formats::write_3d(&m, &mut out).unwrap();
    let text = String::from_utf8(out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "4");
    assert_eq!(lines[1], "1");
    assert_eq!(lines[2], "-1 0 1 0 1 0 0 0");
    assert_eq!(lines.len(), 2 + 4 + 1);
}

fn read(text: &str) -> Result<(Mesh, ThreeDLayout), String> {
    read_3d(Path::new("m.3d"), text.as_bytes()).map_err(|e| e.to_string())
}

#[test]
fn older_layouts_are_recognised() {
    let (m, l) = read("4\n6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 1 2 0 2 3\n").unwrap();
    assert_eq!(l, ThreeDLayout::IndexedTriangles);
    assert_eq!(m.triangle_count(), 2);
    let (m, l) = read("0 0 0\r\n1 0 0\r\n0 1 0\r\n").unwrap();
    assert_eq!(l, ThreeDLayout::TriangleSoup);
    assert_eq!(m.vertices[0].normal, [0.0, 0.0, 1.0]);
    let (m, l) = read("3\n0 0 0\n1 0 0\n0 1 0").unwrap();
    assert_eq!(l, ThreeDLayout::CountedSoup);
    assert_eq!(m.triangle_count(), 1);
    let (_, l) = read("3\n1\n0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n0 1 2\n").unwrap();
    assert_eq!(l, ThreeDLayout::Native);
}

#[test]
fn bad_files_say_where_and_why() {
    let e = read("3\n1\n0 0 0 0 0 1 0 0\n1 0 x 0 0 1 1 0\n0 1 0 0 0 1 0 1\n0 1 2\n").unwrap_err();
    assert_eq!(e, "m.3d:4:5: expected z (a finite number), found 'x'");
    let e = read("3\n1\n0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n0 1 7\n").unwrap_err();
    assert_eq!(
        e,
        "m.3d:6:5: vertex index 7 is out of range: the file has 3 vertices"
    );
    let e = read("4000000000\n1\n0 0 0 0 0 1 0 0\n").unwrap_err();
    assert!(e.contains("says 4000000000 vertices"), "{e}");
    let e = read("99999999999999999999999\n").unwrap_err();
    assert!(e.contains("too large"), "{e}");
    let e = read("0 0 0\n1 0 0\n").unwrap_err();
    assert!(
        e.contains("2 points is not a whole number of triangles"),
        "{e}"
    );
    let e = read("1 2\n").unwrap_err();
    assert!(e.starts_with("m.3d:1:1: expected a vertex count"), "{e}");
    let e = read("3\n1\n0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n0 1 2\nextra\n")
        .unwrap_err();
    assert!(e.starts_with("m.3d:7:1: unexpected data"), "{e}");
    // A NaN normal is repaired from its triangle (issue 17; tests/lenient.rs),
    // a word there is still an error.
    let (m, _) =
        read("3\n1\n0 0 0 0 0 1 0 0\n1 0 0 nan 0 1 1 0\n0 1 0 0 0 1 0 1\n0 1 2\n").unwrap();
    assert_eq!(m.vertices[1].normal, [0.0, 0.0, 1.0]);
    let e = read("3\n1\n0 0 0 0 0 1 0 0\n1 0 0 up 0 1 1 0\n0 1 0 0 0 1 0 1\n0 1 2\n").unwrap_err();
    assert!(e.starts_with("m.3d:4:7: expected nx"), "{e}");
}

const PIECES: [&str; 24] = [
    "v 0 0 0\n",
    "vt 0 0\n",
    "vn 0 1 0\n",
    "f",
    "l",
    " ",
    "1",
    "-1",
    "0",
    "/",
    "//",
    "9",
    "\\\n",
    "\n",
    "\r\n",
    "99999999999999999999",
    "9223372036854775807",
    "-9223372036854775808",
    "1,5",
    "\u{feff}",
    "3 ",
    "nan",
    "vn 0 0 0\n",
    "usemtl\n",
];

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 256, ..Default::default() })]
    /// Arbitrary bytes never panic the reader.
    #[test]
    fn reader_never_panics(bytes in proptest::collection::vec(proptest::prelude::any::<u8>(), 0..200)) {
        let _ = read_3d(Path::new("f.3d"), &bytes);
    }

    /// OBJ and PLY text built from the pieces that trip readers up (index
    /// 0, negative and huge indices, continuations, decimal commas, a BOM)
    /// never panics, even with debug overflow checks in tobj.
    #[test]
    fn obj_and_ply_readers_never_panic(pieces in proptest::collection::vec(0usize..PIECES.len(), 0..60)) {
        let text: String = pieces.iter().map(|&i| PIECES[i]).collect();
        let _ = cena_mesh::formats::read_obj(Path::new("f.obj"), text.as_bytes());
        let ply = format!("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n\
            property float y\nproperty float z\nproperty float nx\nelement face 2\n\
            property list uchar int vertex_indices\nend_header\n{text}");
        let _ = cena_mesh::formats::read_ply(Path::new("f.ply"), ply.as_bytes());
        let _ = read_3d(Path::new("f.3d"), text.as_bytes());
    }

    /// Corrupting a valid file at any byte gives a result or an error, never a panic.
    #[test]
    fn corrupted_files_fail_cleanly(pos in 0usize..400, byte in proptest::prelude::any::<u8>()) {
        let mut out = Vec::new();
        cena_mesh::formats::write_3d(&Shape::Plane { length: 1.0, divisions: 2 }.build().unwrap(), &mut out).unwrap();
        let n = out.len();
        out[pos % n] = byte;
        let _ = read_3d(Path::new("f.3d"), &out);
    }
}

#[test]
fn read_3d_file_reports_missing_files_with_the_path() {
    let e = read_3d_file(Path::new("/nonexistent/x.3d"))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("/nonexistent/x.3d: "), "{e}");
}

/// The triangles' areas, unsigned: a fan over a concave face overlaps
/// itself (one triangle runs backwards), so its unsigned total exceeds the
/// polygon's area.
fn unsigned_area(m: &Mesh) -> f64 {
    m.triangles()
        .iter()
        .map(|t| {
            let p = |i: u32| m.vertices[i as usize].position.map(f64::from);
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            let (u, v) = ([b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]]);
            (u[0] * v[1] - u[1] * v[0]).abs() / 2.0
        })
        .sum()
}

/// An L-shaped hexagon as one face, as Blender writes n-gons: OBJ and PLY
/// give its area exactly (a fan from the first corner would fill part of
/// the notch), facing +Z as wound.
#[test]
fn concave_faces_keep_their_shape_in_obj_and_ply() {
    let dir = tempfile::tempdir().unwrap();
    let corners = "0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n";
    let obj: String = corners
        .lines()
        .map(|l| format!("v {l}\n"))
        .collect::<String>()
        + "vn 0 0 1\nf 3//1 4//1 5//1 6//1 1//1 2//1\n";
    std::fs::write(dir.path().join("l.obj"), obj).unwrap();
    let ply = format!(
        "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n\
         property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\
         {corners}6 2 3 4 5 0 1\n"
    );
    std::fs::write(dir.path().join("l.ply"), ply).unwrap();
    for name in ["l.obj", "l.ply"] {
        let m = read_model(&dir.path().join(name)).unwrap();
        assert_eq!(m.triangle_count(), 4, "{name}");
        let area = unsigned_area(&m);
        assert!(
            (area - 3.0).abs() < 1e-6,
            "{name}: triangles cover {area}, not 3"
        );
        for t in m.triangles() {
            let p = |i: u32| m.vertices[i as usize].position;
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            let z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            assert!(z > 0.0, "{name}: triangle {t:?} faces away");
        }
    }
}

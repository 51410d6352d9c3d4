//! PLY: written as binary little-endian (x y z nx ny nz s t as floats, faces
//! as uchar-counted uint lists); read from ASCII or binary files of either
//! byte order with any scalar types, so files from Blender, MeshLab or old
//! scanners load too.

use std::io::Write;
use std::path::Path;

use super::ply_data::{Ascii, Binary, Element, Encoding, Miss, Property, Scalar, Source, header};
use super::warn_repaired;
use crate::input::strip_bom;
use crate::normals::{compute_smooth_normals, repair_normals};
use crate::{Mesh, MeshError, Primitives, Vertex};

/// Writes a binary little-endian PLY with one face per triangle.
pub fn write_ply<W: Write>(mesh: &Mesh, w: &mut W) -> std::io::Result<()> {
    let tris = mesh.triangles();
    write!(
        w,
        "ply\nformat binary_little_endian 1.0\ncomment written by cena\nelement vertex {}\n\
         property float x\nproperty float y\nproperty float z\n\
         property float nx\nproperty float ny\nproperty float nz\n\
         property float s\nproperty float t\n\
         element face {}\nproperty list uchar uint vertex_indices\nend_header\n",
        mesh.vertices.len(),
        tris.len()
    )?;
    // Vertex is 8 tightly packed f32s; bytemuck gives native order, so
    // convert explicitly on big-endian hosts.
    if cfg!(target_endian = "little") {
        w.write_all(bytemuck::cast_slice(&mesh.vertices))?;
    } else {
        for v in &mesh.vertices {
            let f: [f32; 8] = bytemuck::cast(*v);
            for x in f {
                w.write_all(&x.to_le_bytes())?;
            }
        }
    }
    let mut buf = Vec::with_capacity(tris.len() * 13);
    for t in &tris {
        buf.push(3u8);
        for i in t {
            buf.extend_from_slice(&i.to_le_bytes());
        }
    }
    w.write_all(&buf)
}

/// Reads vertices (position; normal and UV where present) and faces
/// (polygons triangulated in their plane), from ASCII or binary data of either
/// byte order. Errors give the line:col of the value in ASCII files and the
/// element, item and byte in binary ones. A leading byte-order mark is
/// skipped; bad normals are repaired (see [`repair_normals`]).
pub fn read_ply(path: &Path, bytes: &[u8]) -> Result<Mesh, MeshError> {
    let file_len = bytes.len();
    let bytes = strip_bom(bytes);
    let (encoding, elements, body) = header(path, bytes)?;
    let data = &bytes[body..];
    // Every element item takes at least one byte (or one character).
    for e in &elements {
        if e.count > data.len() {
            return Err(MeshError::invalid(
                path,
                format!(
                    "the header says {} {} items but only {} bytes follow",
                    e.count,
                    e.name,
                    data.len()
                ),
            ));
        }
    }
    let src: Box<dyn Source> = if encoding == Encoding::Ascii {
        let line = 1 + bytes[..body].iter().filter(|&&b| b == b'\n').count();
        Box::new(Ascii {
            data,
            pos: 0,
            line,
            line_start: 0,
            last: (line, 1),
        })
    } else {
        Box::new(Binary {
            data,
            pos: 0,
            base: file_len - bytes.len() + body,
            big: encoding == Encoding::Big,
            last: 0,
        })
    };
    let mut r = Reader {
        path,
        src,
        vertices: Vec::new(),
        indices: Vec::new(),
        has_normals: false,
        triangulator: crate::polygon::Triangulator::default(),
        corner_uv: Vec::new(),
        corner_vertex: std::collections::HashMap::new(),
        claimed: Vec::new(),
        file_vertices: 0,
    };
    for e in &elements {
        r.element(e)?;
    }
    if r.vertices.is_empty() {
        return Err(MeshError::invalid(path, "the PLY file has no vertices"));
    }
    let mut mesh = Mesh {
        vertices: r.vertices,
        primitives: Primitives::Triangles(r.indices),
    };
    if r.has_normals {
        let repair = repair_normals(&mut mesh);
        warn_repaired(path, repair, mesh.vertices.len());
    } else {
        tracing::warn!(
            "{}: the PLY file has no normals (nx ny nz); computed smooth ones",
            path.display()
        );
        compute_smooth_normals(&mut mesh);
    }
    Ok(mesh)
}

/// The state of one read: the source and what it has given so far.
struct Reader<'a> {
    path: &'a Path,
    src: Box<dyn Source + 'a>,
    vertices: Vec<Vertex>,
    indices: Vec<u32>,
    has_normals: bool,
    /// Polygons to triangles in their plane (a concave face keeps its shape).
    triangulator: crate::polygon::Triangulator,
    /// The current face's per-corner texture coordinates (MeshLab's
    /// `property list uchar float texcoord`), u v per corner.
    corner_uv: Vec<f32>,
    /// The vertex made for a vertex seen with a corner's coordinates, so
    /// corners that agree share one.
    corner_vertex: std::collections::HashMap<(u32, [u32; 2]), u32>,
    /// Vertices of the file that have taken a corner's coordinates.
    claimed: Vec<bool>,
    /// How many vertices the file's vertex element gave.
    file_vertices: usize,
}

impl Reader<'_> {
    /// The next value, for property `p` of item `item` of `e`.
    fn value(
        &mut self,
        e: &Element,
        item: usize,
        p: &Property,
        ty: Scalar,
    ) -> Result<f64, MeshError> {
        self.src.next(ty).map_err(|miss| {
            let what = format!("'{}' of {} {item}", p.name, e.name);
            let message = match miss {
                Miss::End => format!(
                    "the data ends early: expected {what} (the header declares {} {} items)",
                    e.count, e.name
                ),
                Miss::NotANumber(word, true) => format!(
                    "expected {what} as a number such as 0.5 (with a dot, not a comma), \
                     found {word}"
                ),
                Miss::NotANumber(word, false) => {
                    format!("expected {what} (a number), found {word}")
                }
            };
            self.src.fail(self.path, message)
        })
    }

    /// The error for the value just read.
    fn fail(&self, message: String) -> MeshError {
        self.src.fail(self.path, message)
    }

    fn element(&mut self, e: &Element) -> Result<(), MeshError> {
        let slot = |n: &str| e.props.iter().position(|p| p.name == n);
        let find = |names: &[&str]| names.iter().find_map(|n| slot(n));
        let pos = [find(&["x"]), find(&["y"]), find(&["z"])];
        let nrm = [find(&["nx"]), find(&["ny"]), find(&["nz"])];
        let uv = [
            find(&["s", "u", "texture_u", "texture_s"]),
            find(&["t", "v", "texture_v", "texture_t"]),
        ];
        let is_vertex = e.name == "vertex";
        if is_vertex {
            self.has_normals = nrm.iter().all(Option::is_some);
            self.vertices.reserve(e.count);
        }
        let mut vals = vec![0.0f64; e.props.len()];
        let mut list = Vec::new();
        for item in 0..e.count {
            list.clear();
            self.corner_uv.clear();
            for (k, p) in e.props.iter().enumerate() {
                match p.list {
                    Some(ct) => self.list(e, item, p, ct, &mut list)?,
                    None => {
                        let v = self.value(e, item, p, p.ty)?;
                        if is_vertex && !(v as f32).is_finite() {
                            return Err(self.fail(format!(
                                "vertex {item}: property '{}' is {v}, expected a finite number",
                                p.name
                            )));
                        }
                        vals[k] = v;
                    }
                }
            }
            if is_vertex {
                let g = |s: Option<usize>| s.map_or(0.0, |s| vals[s] as f32);
                self.vertices
                    .push(Vertex::new(pos.map(g), nrm.map(g), uv.map(g)));
                self.file_vertices = self.vertices.len();
            } else if e.name == "face" {
                if !self.corner_uv.is_empty() && self.corner_uv.len() == 2 * list.len() {
                    self.use_corner_uvs(&mut list);
                }
                let (vertices, out) = (&self.vertices, &mut self.indices);
                self.triangulator
                    .push(&list, |i| vertices[i as usize].position, out);
            }
        }
        Ok(())
    }

    /// Points the face's corners at vertices carrying the corner's texture
    /// coordinates: the vertex itself takes the first pair it is given, and
    /// is copied once for each other pair.
    fn use_corner_uvs(&mut self, corners: &mut [u32]) {
        if self.claimed.len() < self.file_vertices {
            self.claimed.resize(self.file_vertices, false);
        }
        for (c, corner) in corners.iter_mut().enumerate() {
            let uv = [self.corner_uv[2 * c], self.corner_uv[2 * c + 1]];
            let key = (*corner, uv.map(f32::to_bits));
            let (vertices, claimed) = (&mut self.vertices, &mut self.claimed);
            *corner = *self.corner_vertex.entry(key).or_insert_with(|| {
                let i = key.0 as usize;
                if !claimed[i] {
                    claimed[i] = true;
                    vertices[i].uv = uv;
                    return key.0;
                }
                let mut v = vertices[i];
                v.uv = uv;
                vertices.push(v);
                (vertices.len() - 1) as u32
            });
        }
    }

    /// Reads one list property; a face's vertex indices are checked and
    /// appended to `out`, its per-corner texture coordinates kept, other
    /// lists skipped.
    fn list(
        &mut self,
        e: &Element,
        item: usize,
        p: &Property,
        count_type: Scalar,
        out: &mut Vec<u32>,
    ) -> Result<(), MeshError> {
        let n = self.value(e, item, p, count_type)?;
        if !(0.0..=1024.0).contains(&n) || n.fract() != 0.0 {
            return Err(self.fail(format!(
                "{} {item}: '{}' has {n} items (expected a whole number from 0 to 1024)",
                e.name, p.name
            )));
        }
        let keep = e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
        let corner_uv = e.name == "face" && p.name == "texcoord";
        for _ in 0..n as usize {
            let v = self.value(e, item, p, p.ty)?;
            if corner_uv {
                if !(v as f32).is_finite() {
                    return Err(self.fail(format!(
                        "face {item}: a texcoord is {v}, expected a finite number"
                    )));
                }
                self.corner_uv.push(v as f32);
            }
            if !keep {
                continue;
            }
            // The file's own vertices (copies made for corner coordinates
            // are not the file's to index).
            let count = self.file_vertices;
            if !(v >= 0.0 && v.fract() == 0.0 && v < count as f64) {
                return Err(self.fail(format!(
                    "face {item}: vertex index {v} is out of range: the file has {count} \
                     vertices (expected a whole number from 0 to {})",
                    count.saturating_sub(1)
                )));
            }
            out.push(v as u32);
        }
        Ok(())
    }
}

#[cfg(test)]
mod finite_tests {
    use super::*;

    fn ascii(value: &str) -> Vec<u8> {
        format!(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
             property float z\nelement face 1\nproperty list uchar int vertex_indices\n\
             end_header\n0 0 0\n1 {value} 0\n0 1 0\n3 0 1 2\n"
        )
        .into_bytes()
    }

    #[test]
    fn nan_infinity_and_overflow_are_refused_naming_the_vertex() {
        for bad in ["nan", "inf", "-inf", "1e39"] {
            let e = read_ply(Path::new("m.ply"), &ascii(bad))
                .expect_err(bad)
                .to_string();
            assert!(
                e.contains("m.ply") && e.contains("vertex 1") && e.contains("'y'"),
                "{bad}: {e}"
            );
            assert!(e.contains("expected a finite number"), "{bad}: {e}");
        }
        assert!(read_ply(Path::new("m.ply"), &ascii("2.5")).is_ok());
    }

    #[test]
    fn the_fuzz_finding_is_refused() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fuzz/regressions/model_ply-nonfinite-vertex");
        let bytes = std::fs::read(&path).expect("the fuzz regression input");
        let e = read_ply(&path, &bytes).expect_err("a non-finite vertex");
        assert!(e.to_string().contains("expected a finite number"), "{e}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str = "ply\nformat ascii 1.0\ncomment by hand\nelement vertex 4\n\
        property float x\nproperty float y\nproperty float z\nelement face FACES\n\
        property list uchar int vertex_indices\nend_header\n";
    const POINTS: &str = "-1 0 1\n1 0 1\n1 0 -1\n-1 0 -1\n";

    fn ascii(faces: usize, body: &str) -> Vec<u8> {
        format!("{}{body}", HEAD.replace("FACES", &faces.to_string())).into_bytes()
    }

    fn read(bytes: &[u8]) -> Result<Mesh, String> {
        read_ply(Path::new("m.ply"), bytes).map_err(|e| e.to_string())
    }

    /// MeshLab's per-corner texture coordinates: each corner's vertex gets
    /// them (a vertex copied where two faces give it different ones).
    #[test]
    fn per_corner_texture_coordinates_are_kept() {
        let head = HEAD.replace("FACES", "2").replace(
            "property list uchar int vertex_indices\n",
            "property list uchar int vertex_indices\nproperty list uchar float texcoord\n",
        );
        let body = "3 0 1 2 6 0 0 1 0 1 1\n3 0 2 3 6 0.5 0.5 1 1 0 1\n";
        let m = read(format!("{head}{POINTS}{body}").as_bytes()).unwrap();
        assert_eq!(m.triangle_count(), 2);
        // Vertex 0 is met with (0, 0) and with (0.5, 0.5): one copy more.
        assert_eq!(m.vertices.len(), 5);
        let uv_at = |tri: usize, corner: usize| {
            let t = m.triangles()[tri];
            m.vertices[t[corner] as usize].uv
        };
        assert_eq!(uv_at(0, 1), [1.0, 0.0]);
        assert_eq!(uv_at(1, 0), [0.5, 0.5]);
        assert_eq!(uv_at(1, 1), [1.0, 1.0]);
        assert_eq!(
            m.vertices[m.triangles()[1][0] as usize].position,
            [-1.0, 0.0, 1.0]
        );
        // A later face may not name the copy: the file has 4 vertices.
        let head3 = head.replace("element face 2", "element face 3");
        let bad = format!("{head3}{POINTS}{body}3 4 1 2 6 0 0 0 0 0 0\n");
        let e = read(bad.as_bytes()).unwrap_err();
        assert!(
            e.contains("vertex index 4 is out of range: the file has 4 vertices"),
            "{e}"
        );
    }

    #[test]
    fn a_byte_order_mark_is_skipped() {
        let plain = ascii(1, &format!("{POINTS}4 0 1 2 3\n"));
        let mut bom = b"\xEF\xBB\xBF".to_vec();
        bom.extend_from_slice(&plain);
        assert_eq!(read(&bom), read(&plain));
        assert_eq!(read(&plain).map(|m| m.triangle_count()), Ok(2));
        let e = read(b"\xE2\x80\x8Bply\nend_header\n").unwrap_err();
        assert_eq!(
            e,
            "m.ply:1:1: expected 'ply' as the first line, found '\\u{200b}ply'"
        );
    }

    #[test]
    fn ascii_errors_name_the_line_column_and_element() {
        let e = read(&ascii(1, &format!("{POINTS}4 0 1 2 9\n"))).unwrap_err();
        assert_eq!(
            e,
            "m.ply:15:9: face 0: vertex index 9 is out of range: the file has 4 vertices \
             (expected a whole number from 0 to 3)"
        );
        let e = read(&ascii(2, &format!("{POINTS}4 0 1 2 3\n"))).unwrap_err();
        assert_eq!(
            e,
            "m.ply:16:1: the data ends early: expected 'vertex_indices' of face 1 \
             (the header declares 2 face items)"
        );
        let e = read(&ascii(0, "-1 0 1\n1 0,5 1\n")).unwrap_err();
        assert_eq!(
            e,
            "m.ply:12:3: expected 'y' of vertex 1 as a number such as 0.5 (with a dot, \
             not a comma), found '0,5'"
        );
        let e = read(&ascii(0, "-1 0 1\n1 \u{feff}0 1\n")).unwrap_err();
        assert_eq!(
            e,
            "m.ply:12:3: expected 'y' of vertex 1 (a number), found '\\u{feff}0'"
        );
    }

    /// A binary file of `points` and one quad, in either byte order.
    fn binary(big: bool, points: &[[f32; 3]]) -> Vec<u8> {
        let order = if big { "big" } else { "little" };
        let mut out = HEAD
            .replace("ascii", &format!("binary_{order}_endian"))
            .replace("FACES", "1")
            .into_bytes();
        for p in points.iter().flatten() {
            out.extend(if big {
                p.to_be_bytes()
            } else {
                p.to_le_bytes()
            });
        }
        out.push(4);
        for i in 0..4i32 {
            out.extend(if big {
                i.to_be_bytes()
            } else {
                i.to_le_bytes()
            });
        }
        out
    }

    #[test]
    fn binary_files_of_both_byte_orders_read_alike() {
        let p = [
            [-1.0, 0.0, 1.0],
            [1.0, 0.0, 1.0],
            [1.0, 0.0, -1.0],
            [-1.0, 0.0, -1.0],
        ];
        let big = read(&binary(true, &p)).unwrap();
        assert_eq!(read(&binary(false, &p)), Ok(big.clone()));
        assert_eq!(read(&ascii(1, &format!("{POINTS}4 0 1 2 3\n"))), Ok(big));
    }

    #[test]
    fn binary_errors_name_the_element_and_byte() {
        let p = [[0.0; 3]; 4];
        let mut bytes = binary(false, &p);
        bytes.truncate(bytes.len() - 3);
        let e = read(&bytes).unwrap_err();
        let at = bytes.len() - 1;
        assert_eq!(
            e,
            format!(
                "m.ply: the data ends early: expected 'vertex_indices' of face 0 (the header \
                 declares 1 face items) (at byte {at} of the file)"
            )
        );
        // ASCII data under a binary format line: say so.
        let text = String::from_utf8(ascii(1, &format!("{POINTS}4 0 1 2 3\n"))).unwrap();
        let e = read(text.replace("ascii", "binary_big_endian").as_bytes()).unwrap_err();
        assert!(
            e.contains("should the header say 'format ascii 1.0'?"),
            "{e}"
        );
    }

    #[test]
    fn zero_normals_are_repaired_and_faceless_files_load() {
        let head = HEAD.replace(
            "property float z\n",
            "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n",
        );
        let body = "-1 0 1 0 0 0\n1 0 1 0 0 0\n1 0 -1 0 0 0\n-1 0 -1 0 2 0\n4 0 1 2 3\n";
        let m = read(format!("{}{body}", head.replace("FACES", "1")).as_bytes()).unwrap();
        for v in &m.vertices {
            assert_eq!(v.normal, [0.0, 1.0, 0.0], "{v:?}");
        }
        let m = read(&ascii(0, POINTS)).unwrap();
        assert_eq!((m.vertices.len(), m.has_triangles()), (4, false));
    }
}

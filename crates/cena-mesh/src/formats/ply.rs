//! PLY: written as binary little-endian (x y z nx ny nz s t as floats, faces
//! as uchar-counted uint lists); read from binary little-endian or ASCII
//! files with any scalar types, so files from Blender or MeshLab load too.

use std::io::Write;
use std::path::Path;

use crate::normals::compute_smooth_normals;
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

#[derive(Debug, Clone, Copy, PartialEq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(name: &str) -> Option<Self> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
}

#[derive(Debug)]
struct Property {
    name: String,
    /// `Some(count type)` for a list property.
    list: Option<Scalar>,
    ty: Scalar,
}

#[derive(Debug)]
struct Element {
    name: String,
    count: usize,
    props: Vec<Property>,
}

/// Values in file order, from either encoding.
trait Source {
    fn next(&mut self, ty: Scalar) -> Result<f64, String>;
}

struct Binary<'a> {
    data: &'a [u8],
    pos: usize,
}

impl Source for Binary<'_> {
    fn next(&mut self, ty: Scalar) -> Result<f64, String> {
        let n = ty.size();
        let b = self
            .data
            .get(self.pos..self.pos + n)
            .ok_or_else(|| format!("the data ends early, at byte {}", self.pos))?;
        self.pos += n;
        Ok(match ty {
            Scalar::I8 => f64::from(b[0] as i8),
            Scalar::U8 => f64::from(b[0]),
            Scalar::I16 => f64::from(i16::from_le_bytes([b[0], b[1]])),
            Scalar::U16 => f64::from(u16::from_le_bytes([b[0], b[1]])),
            Scalar::I32 => f64::from(i32::from_le_bytes([b[0], b[1], b[2], b[3]])),
            Scalar::U32 => f64::from(u32::from_le_bytes([b[0], b[1], b[2], b[3]])),
            Scalar::F32 => f64::from(f32::from_le_bytes([b[0], b[1], b[2], b[3]])),
            Scalar::F64 => f64::from_le_bytes(b.try_into().expect("8 bytes")),
        })
    }
}

struct Ascii<'a> {
    words: std::str::SplitAsciiWhitespace<'a>,
}

impl Source for Ascii<'_> {
    fn next(&mut self, _: Scalar) -> Result<f64, String> {
        let w = self.words.next().ok_or("the data ends early")?;
        w.parse()
            .map_err(|_| format!("expected a number in the data, found '{w}'"))
    }
}

fn header(path: &Path, bytes: &[u8]) -> Result<(bool, Vec<Element>, usize), MeshError> {
    let end = bytes
        .windows(11)
        .position(|w| w == b"end_header\n" || w == b"end_header\r")
        .ok_or_else(|| MeshError::invalid(path, "no 'end_header' line: not a PLY file"))?;
    let mut body = end + 11;
    if bytes.get(body - 1) == Some(&b'\r') && bytes.get(body) == Some(&b'\n') {
        body += 1;
    }
    let text = String::from_utf8_lossy(&bytes[..end]);
    let mut lines = text.lines().enumerate();
    if lines.next().map(|l| l.1.trim()) != Some("ply") {
        return Err(MeshError::syntax(
            path,
            1,
            1,
            "expected 'ply' as the first line",
        ));
    }
    let mut binary = None;
    let mut elements: Vec<Element> = Vec::new();
    for (i, line) in lines {
        let w: Vec<&str> = line.split_whitespace().collect();
        let err = |m: &str| MeshError::syntax(path, i + 1, 1, m.to_string());
        match w.as_slice() {
            ["format", "binary_little_endian", _] => binary = Some(true),
            ["format", "ascii", _] => binary = Some(false),
            ["format", other, ..] => {
                return Err(err(&format!(
                    "format '{other}' is not supported (expected binary_little_endian or ascii)"
                )));
            }
            ["element", name, count] => elements.push(Element {
                name: name.to_string(),
                count: count
                    .parse()
                    .map_err(|_| err("expected an element count"))?,
                props: Vec::new(),
            }),
            ["property", "list", c, t, name] => {
                let (Some(c), Some(t)) = (Scalar::parse(c), Scalar::parse(t)) else {
                    return Err(err("unknown list property type"));
                };
                let e = elements
                    .last_mut()
                    .ok_or_else(|| err("a property before any element"))?;
                e.props.push(Property {
                    name: name.to_string(),
                    list: Some(c),
                    ty: t,
                });
            }
            ["property", t, name] => {
                let t =
                    Scalar::parse(t).ok_or_else(|| err(&format!("unknown property type '{t}'")))?;
                let e = elements
                    .last_mut()
                    .ok_or_else(|| err("a property before any element"))?;
                e.props.push(Property {
                    name: name.to_string(),
                    list: None,
                    ty: t,
                });
            }
            ["comment", ..] | ["obj_info", ..] | [] => {}
            _ => return Err(err(&format!("unexpected header line '{line}'"))),
        }
    }
    let binary =
        binary.ok_or_else(|| MeshError::invalid(path, "the header has no 'format' line"))?;
    Ok((binary, elements, body))
}

/// Reads vertices (position; normal and UV where present) and faces
/// (polygons fanned into triangles).
pub fn read_ply(path: &Path, bytes: &[u8]) -> Result<Mesh, MeshError> {
    let (binary, elements, body) = header(path, bytes)?;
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
    let text;
    let mut src: Box<dyn Source> = if binary {
        Box::new(Binary { data, pos: 0 })
    } else {
        text = String::from_utf8_lossy(data);
        Box::new(Ascii {
            words: text.split_ascii_whitespace(),
        })
    };
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    let mut has_normals = false;
    let err = |m: String| MeshError::invalid(path, m);
    for e in &elements {
        let slot = |n: &str| e.props.iter().position(|p| p.name == n);
        let find = |names: &[&str]| names.iter().find_map(|n| slot(n));
        let pos = [find(&["x"]), find(&["y"]), find(&["z"])];
        let nrm = [find(&["nx"]), find(&["ny"]), find(&["nz"])];
        let uv = [
            find(&["s", "u", "texture_u", "texture_s"]),
            find(&["t", "v", "texture_v", "texture_t"]),
        ];
        if e.name == "vertex" {
            has_normals = nrm.iter().all(Option::is_some);
            vertices.reserve(e.count);
        }
        let mut vals = vec![0.0f64; e.props.len()];
        for item in 0..e.count {
            let mut list = Vec::new();
            for (k, p) in e.props.iter().enumerate() {
                if let Some(ct) = p.list {
                    let n = src.next(ct).map_err(err)?;
                    if !(0.0..=1024.0).contains(&n) {
                        return Err(err(format!("a {} list of {n} items", e.name)));
                    }
                    let keep = e.name == "face"
                        && (p.name == "vertex_indices" || p.name == "vertex_index");
                    for _ in 0..n as usize {
                        let v = src.next(p.ty).map_err(err)?;
                        if keep {
                            list.push(v);
                        }
                    }
                } else {
                    vals[k] = src.next(p.ty).map_err(err)?;
                }
            }
            if e.name == "vertex" {
                check_finite(e, item, &vals).map_err(err)?;
                let g = |s: Option<usize>| s.map_or(0.0, |s| vals[s] as f32);
                vertices.push(Vertex::new(pos.map(g), nrm.map(g), uv.map(g)));
            } else if e.name == "face" {
                for k in 1..list.len().saturating_sub(1) {
                    for v in [list[0], list[k], list[k + 1]] {
                        if !(v >= 0.0 && (v as usize) < vertices.len()) {
                            return Err(err(format!(
                                "face index {v} is out of range: {} vertices",
                                vertices.len()
                            )));
                        }
                        indices.push(v as u32);
                    }
                }
            }
        }
    }
    if vertices.is_empty() {
        return Err(err("the PLY file has no vertices".into()));
    }
    let mut mesh = Mesh {
        vertices,
        primitives: Primitives::Triangles(indices),
    };
    if !has_normals {
        compute_smooth_normals(&mut mesh);
    }
    Ok(mesh)
}

/// Refuses a vertex with a NaN, infinite or beyond-f32 value: such a value
/// would reach the GPU and turn the model's pixels (or the whole frame's
/// bounds) into NaN. Lists and non-vertex properties are left alone.
fn check_finite(e: &Element, item: usize, vals: &[f64]) -> Result<(), String> {
    for (p, v) in e.props.iter().zip(vals) {
        if p.list.is_none() && !(*v as f32).is_finite() {
            return Err(format!(
                "vertex {item}: property '{}' is {v}, expected a finite number",
                p.name
            ));
        }
    }
    Ok(())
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

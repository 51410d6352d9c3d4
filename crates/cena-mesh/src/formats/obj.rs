//! Wavefront OBJ: written by hand (v, vt, vn, f with shared indices) in the
//! same fast, shortest-float style as `.3d`; read through `tobj`, which
//! already copes with the many dialects in the wild.

use std::io::Write;
use std::path::Path;

use super::obj_check::ObjText;
use super::text::{Schedule, format_parallel, push_f32, push_u32};
use super::warn_repaired;
use crate::normals::{compute_smooth_normals, repair_normals};
use crate::{Mesh, MeshError, Primitives, Vertex};

fn format_lines(vs: &[Vertex], out: &mut Vec<u8>) {
    let mut b = ryu::Buffer::new();
    for (tag, pick) in [(&b"v "[..], 0usize), (&b"vn "[..], 1), (&b"vt "[..], 2)] {
        for v in vs {
            out.extend_from_slice(tag);
            let vals: &[f32] = match pick {
                0 => &v.position,
                1 => &v.normal,
                _ => &v.uv,
            };
            for (k, &x) in vals.iter().enumerate() {
                if k > 0 {
                    out.push(b' ');
                }
                push_f32(out, x, &mut b);
            }
            out.push(b'\n');
        }
    }
}

fn format_faces(tris: &[[u32; 3]], out: &mut Vec<u8>) {
    for t in tris {
        out.push(b'f');
        for &i in t {
            out.push(b' ');
            for k in 0..3 {
                if k > 0 {
                    out.push(b'/');
                }
                push_u32(out, i + 1);
            }
        }
        out.push(b'\n');
    }
}

/// Writes positions, normals, UVs and one face per triangle. Vertices are
/// written in blocks of v, then vn, then vt lines; OBJ allows any order.
pub fn write_obj<W: Write>(mesh: &Mesh, w: &mut W) -> std::io::Result<()> {
    writeln!(w, "# written by cena\no cena")?;
    let block = 32 * 1024;
    format_parallel(&mesh.vertices, block, Schedule::Next, format_lines, |b| {
        w.write_all(b)
    })?;
    format_parallel(
        &mesh.triangles(),
        block,
        Schedule::Next,
        format_faces,
        |b| w.write_all(b),
    )
}

/// Reads every object of an OBJ file into one triangle mesh. Missing
/// normals are computed (smooth), bad ones repaired (see
/// [`repair_normals`]); missing UVs are zero. Materials are ignored: the
/// scene file gives those. Every problem is reported at its line:col
/// (see [`ObjText::check`]); `\` continuation lines are joined first.
pub fn read_obj(path: &Path, bytes: &[u8]) -> Result<Mesh, MeshError> {
    let opts = tobj::LoadOptions {
        single_index: true,
        // Faces are triangulated here, in their plane (`polygon.rs`): tobj's
        // fan fills the notch of a concave face.
        triangulate: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let text = ObjText::new(bytes);
    text.check(path)?;
    let mut reader = std::io::BufReader::new(text.text.as_bytes());
    let (models, _) =
        tobj::load_obj_buf(&mut reader, &opts, |_| Err(tobj::LoadError::OpenFileFailed))
            .map_err(|e| MeshError::invalid(path, format!("not a readable OBJ file: {e}")))?;
    let (vertices, indices, any_missing_normals) = gather(path, &models)?;
    if vertices.is_empty() {
        return Err(match text.not_utf8 {
            Some((line, col, byte)) => MeshError::syntax(
                path,
                line,
                col,
                format!(
                    "expected an OBJ file (text with v and f lines), found the byte \
                     0x{byte:02X}, which is not UTF-8 text"
                ),
            ),
            None => MeshError::invalid(path, "the OBJ file holds no faces"),
        });
    }
    let mut out = Mesh {
        vertices,
        primitives: Primitives::Triangles(indices),
    };
    if any_missing_normals {
        tracing::warn!(
            "{}: the OBJ file has no normals (vn) for some faces; computed smooth ones",
            path.display()
        );
        compute_smooth_normals(&mut out);
    } else {
        let repair = repair_normals(&mut out);
        warn_repaired(path, repair, out.vertices.len());
    }
    Ok(out)
}

/// Every model's vertices and indices in one list, and whether any model
/// lacked normals.
fn gather(path: &Path, models: &[tobj::Model]) -> Result<(Vec<Vertex>, Vec<u32>, bool), MeshError> {
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    let mut any_missing_normals = false;
    let mut triangulator = crate::polygon::Triangulator::default();
    for m in models {
        let mesh = &m.mesh;
        let base = vertices.len() as u32;
        let count = mesh.positions.len() / 3;
        any_missing_normals |= mesh.normals.len() != mesh.positions.len();
        for i in 0..count {
            let p = [
                mesh.positions[3 * i],
                mesh.positions[3 * i + 1],
                mesh.positions[3 * i + 2],
            ];
            let n = mesh
                .normals
                .get(3 * i..3 * i + 3)
                .map_or([0.0; 3], |n| [n[0], n[1], n[2]]);
            let uv = mesh
                .texcoords
                .get(2 * i..2 * i + 2)
                .map_or([0.0; 2], |t| [t[0], t[1]]);
            vertices.push(Vertex::new(p, n, uv));
        }
        if let Some(&i) = mesh.indices.iter().find(|&&i| i as usize >= count) {
            return Err(MeshError::invalid(
                path,
                format!("object '{}' uses vertex {} of {count}", m.name, i + 1),
            ));
        }
        let position = |i: u32| {
            let at = base as usize + i as usize;
            vertices[at].position
        };
        let mut faces = Vec::new();
        if mesh.face_arities.is_empty() {
            faces.extend_from_slice(&mesh.indices);
        } else {
            let mut at = 0;
            for &k in &mesh.face_arities {
                let k = k as usize;
                let corners = mesh.indices.get(at..at + k).unwrap_or_default();
                triangulator.push(corners, position, &mut faces);
                at += k;
            }
        }
        indices.extend(faces[..faces.len() / 3 * 3].iter().map(|&i| base + i));
    }
    Ok((vertices, indices, any_missing_normals))
}

#[cfg(test)]
mod finite_tests {
    use super::*;

    #[test]
    fn nan_and_overflow_are_refused_with_their_place() {
        let bytes = b"v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n";
        let e = read_obj(Path::new("x.obj"), bytes).unwrap_err().to_string();
        assert_eq!(
            e,
            "x.obj:2:5: expected y of a 'v' line (a finite number), found 'nan'"
        );
        let bytes = b"v 0 0 0\nv 1 0 0\nvt 0 1e39\nf 1 2 1\n";
        let e = read_obj(Path::new("x.obj"), bytes).unwrap_err().to_string();
        assert!(e.starts_with("x.obj:3:6: "), "{e}");
    }
}

//! Normals for meshes that arrive without them (old `.3d` layouts, OBJ
//! files without `vn`), so everything the renderer gets can be lit.

use crate::{Mesh, Primitives, Vertex};

fn sub(a: [f32; 3], b: [f32; 3]) -> [f64; 3] {
    [0, 1, 2].map(|k| f64::from(a[k]) - f64::from(b[k]))
}

fn face_normal(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> [f64; 3] {
    let (u, v) = (sub(b, a), sub(c, a));
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// Normalises, falling back to +Y for a zero vector so no normal is ever
/// zero or NaN.
fn unit_or_up(n: [f64; 3]) -> [f32; 3] {
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if l > 0.0 && l.is_finite() {
        n.map(|c| (c / l) as f32)
    } else {
        [0.0, 1.0, 0.0]
    }
}

/// Replaces every vertex normal with the area-weighted average of the
/// triangles that use the vertex: smooth shading across shared vertices.
pub fn compute_smooth_normals(mesh: &mut Mesh) {
    let mut acc = vec![[0.0f64; 3]; mesh.vertices.len()];
    for t in mesh.triangles() {
        let p = t.map(|i| mesh.vertices[i as usize].position);
        let n = face_normal(p[0], p[1], p[2]);
        for i in t {
            for k in 0..3 {
                acc[i as usize][k] += n[k];
            }
        }
    }
    for (v, n) in mesh.vertices.iter_mut().zip(acc) {
        v.normal = unit_or_up(n);
    }
}

/// A triangle list with three vertices a triangle, each with its face's
/// normal: what a soup of positions (three a triangle) needs. UVs are zero.
pub fn flat_from_positions(positions: &[[f32; 3]]) -> Mesh {
    let mut vertices = Vec::with_capacity(positions.len());
    for t in positions.chunks_exact(3) {
        let n = unit_or_up(face_normal(t[0], t[1], t[2]));
        vertices.extend(t.iter().map(|&p| Vertex::new(p, n, [0.0; 2])));
    }
    let count = vertices.len() as u32;
    Mesh {
        vertices,
        primitives: Primitives::Triangles((0..count).collect()),
    }
}

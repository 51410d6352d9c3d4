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

/// The sum, for each vertex that `wanted` picks, of the area-weighted
/// normals of the triangles that use it (zero for the others).
fn triangle_sums(mesh: &Mesh, wanted: impl Fn(usize) -> bool) -> Vec<[f64; 3]> {
    let mut acc = vec![[0.0f64; 3]; mesh.vertices.len()];
    for t in mesh.triangles() {
        if !t.iter().any(|&i| wanted(i as usize)) {
            continue;
        }
        let p = t.map(|i| mesh.vertices[i as usize].position);
        let n = face_normal(p[0], p[1], p[2]);
        for i in t {
            for k in 0..3 {
                acc[i as usize][k] += n[k];
            }
        }
    }
    acc
}

/// Replaces every vertex normal with the area-weighted average of the
/// triangles that use the vertex: smooth shading across shared vertices.
/// A double-sided surface (each triangle also there wound the other way on
/// the same vertices, as exporters write leaves and cards) first gets its
/// back triangles their own vertices: averaged together the two sides'
/// normals would cancel.
pub fn compute_smooth_normals(mesh: &mut Mesh) {
    split_back_faces(mesh);
    let acc = triangle_sums(mesh, |_| true);
    for (v, n) in mesh.vertices.iter_mut().zip(acc) {
        v.normal = unit_or_up(n);
    }
}

/// Gives every triangle that repeats an earlier one's vertices with the
/// opposite winding copies of those vertices (one copy per vertex, shared
/// by all such back triangles). Only triangle lists; strips are our own
/// primitives, which have their normals.
fn split_back_faces(mesh: &mut Mesh) {
    let Primitives::Triangles(indices) = &mut mesh.primitives else {
        return;
    };
    // A triangle's vertex set (sorted) and its winding: the sort's parity.
    let key = |t: &[u32]| {
        let (mut k, mut odd) = ([t[0], t[1], t[2]], false);
        for (i, j) in [(0, 1), (1, 2), (0, 1)] {
            if k[i] > k[j] {
                k.swap(i, j);
                odd = !odd;
            }
        }
        (k, odd)
    };
    let mut first: std::collections::HashMap<[u32; 3], bool> = std::collections::HashMap::new();
    let mut back = Vec::new();
    for (n, t) in indices.chunks_exact(3).enumerate() {
        let (k, odd) = key(t);
        match first.get(&k) {
            Some(&w) if w != odd => back.push(n),
            Some(_) => {}
            None => {
                first.insert(k, odd);
            }
        }
    }
    if back.is_empty() {
        return;
    }
    let mut copy: std::collections::HashMap<u32, u32> = std::collections::HashMap::new();
    for n in back {
        for i in &mut indices[3 * n..3 * n + 3] {
            *i = *copy.entry(*i).or_insert_with(|| {
                mesh.vertices.push(mesh.vertices[*i as usize]);
                (mesh.vertices.len() - 1) as u32
            });
        }
    }
}

/// How far a normal's length may be from 1 and still count as unit. Loose
/// enough that normals written as shortest decimals are left bit for bit,
/// tight enough for glTF validators (which allow 5e-4).
const UNIT_TOLERANCE: f64 = 1e-4;

/// What [`repair_normals`] changed, so a reader can say so.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NormalRepair {
    /// Normals that were zero, NaN or infinite, replaced from the triangles.
    pub replaced: usize,
    /// Of those, the ones with a NaN or infinite component.
    pub non_finite: usize,
    /// Finite, non-zero normals of the wrong length, scaled to length 1.
    pub rescaled: usize,
}

impl NormalRepair {
    /// A one-line account for a warning; `None` when nothing changed.
    pub fn message(&self, vertices: usize) -> Option<String> {
        let what = match self.non_finite {
            0 => "zero or not finite".to_string(),
            n if n == self.replaced => "not finite".to_string(),
            n => format!("zero or not finite ({n} not finite)"),
        };
        let replaced = (self.replaced > 0).then(|| {
            format!(
                "{} of {vertices} vertex normals were {what}; \
                 replaced them with the normals of their triangles",
                self.replaced
            )
        });
        let rescaled = (self.rescaled > 0).then(|| {
            format!(
                "{} of {vertices} vertex normals were not unit length; normalised them",
                self.rescaled
            )
        });
        match (replaced, rescaled) {
            (Some(a), Some(b)) => Some(format!("{a}; {b}")),
            (a, b) => a.or(b),
        }
    }
}

/// Makes every normal of a loaded model usable: a zero or non-finite one
/// (which lights the vertex black and makes a glTF export invalid) becomes
/// the normalised area-weighted sum of its triangles' normals, or +Y where
/// those cancel or it has none; a finite one of the wrong length is scaled
/// to length 1. Unit normals are left exactly as they are.
pub fn repair_normals(mesh: &mut Mesh) -> NormalRepair {
    let mut out = NormalRepair::default();
    let mut bad = vec![false; mesh.vertices.len()];
    for (v, bad) in mesh.vertices.iter_mut().zip(&mut bad) {
        let n = v.normal.map(f64::from);
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if !(l.is_finite() && l > 0.0) {
            *bad = true;
            out.replaced += 1;
            if !v.normal.iter().all(|c| c.is_finite()) {
                out.non_finite += 1;
            }
        } else if (l - 1.0).abs() > UNIT_TOLERANCE {
            v.normal = n.map(|c| (c / l) as f32);
            out.rescaled += 1;
        }
    }
    if out.replaced > 0 {
        let acc = triangle_sums(mesh, |i| bad[i]);
        for ((v, n), bad) in mesh.vertices.iter_mut().zip(acc).zip(bad) {
            if bad {
                v.normal = unit_or_up(n);
            }
        }
    }
    out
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A quad written double-sided (each triangle again, wound the other
    /// way, on the same four vertices): each side is lit as itself.
    #[test]
    fn double_sided_faces_get_a_normal_per_side() {
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let mut m = Mesh {
            vertices: p
                .iter()
                .map(|&p| Vertex::new(p, [0.0; 3], [0.0; 2]))
                .collect(),
            primitives: Primitives::Triangles(vec![0, 1, 2, 0, 2, 3, 2, 1, 0, 3, 2, 0]),
        };
        compute_smooth_normals(&mut m);
        assert_eq!(m.vertices.len(), 8, "the back side has vertices of its own");
        for t in m.triangles() {
            let a = m.vertices[t[0] as usize].position;
            let b = m.vertices[t[1] as usize].position;
            let c = m.vertices[t[2] as usize].position;
            let z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            for &i in &t {
                let n = m.vertices[i as usize].normal;
                assert_eq!(n, [0.0, 0.0, z.signum()], "triangle {t:?}");
            }
        }
        // A single-sided quad keeps its four vertices.
        let mut one = Mesh {
            vertices: p
                .iter()
                .map(|&p| Vertex::new(p, [0.0; 3], [0.0; 2]))
                .collect(),
            primitives: Primitives::Triangles(vec![0, 1, 2, 0, 2, 3]),
        };
        compute_smooth_normals(&mut one);
        assert_eq!(one.vertices.len(), 4);
    }

    /// Two triangles sharing vertices 0 and 1: a small one in the XY plane
    /// (normal +Z, area 0.5) and a large one in the XZ plane (normal +Y
    /// as wound 0, 3, 1; area 2), plus an unused vertex 4.
    fn two_faces(normals: [[f32; 3]; 5]) -> Mesh {
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 4.0],
            [9.0, 9.0, 9.0],
        ];
        Mesh {
            vertices: (0..5)
                .map(|i| Vertex::new(p[i], normals[i], [0.0; 2]))
                .collect(),
            primitives: Primitives::Triangles(vec![0, 1, 2, 0, 3, 1]),
        }
    }

    #[test]
    fn bad_normals_become_the_area_weighted_sum_of_their_triangles() {
        let z = [0.0; 3];
        let mut m = two_faces([z, [f32::NAN, 0.0, 0.0], z, [f32::INFINITY, 0.0, 0.0], z]);
        let r = repair_normals(&mut m);
        assert_eq!(
            r,
            NormalRepair {
                replaced: 5,
                non_finite: 2,
                rescaled: 0
            }
        );
        assert_eq!(
            r.message(5).as_deref(),
            Some(
                "5 of 5 vertex normals were zero or not finite (2 not finite); \
                 replaced them with the normals of their triangles"
            )
        );
        let only = NormalRepair {
            replaced: 2,
            non_finite: 2,
            rescaled: 0,
        };
        assert_eq!(
            only.message(5).as_deref(),
            Some(
                "2 of 5 vertex normals were not finite; replaced them with the normals of their triangles"
            )
        );
        let got: Vec<[f32; 3]> = m.vertices.iter().map(|v| v.normal).collect();
        // Shared vertices: (0, 0, 1)·1 + (0, 1, 0)·4 (cross products are
        // twice the areas), normalised; the unused one falls back to +Y.
        let s = (17.0f32).sqrt();
        let shared = [0.0, 4.0 / s, 1.0 / s];
        let want = [
            shared,
            shared,
            [0.0, 0.0, 1.0],
            [0.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            let close = g.iter().zip(w).all(|(a, b)| (a - b).abs() < 1e-6);
            assert!(close, "vertex {i}: got {g:?}, want {w:?}");
        }
    }

    #[test]
    fn good_normals_are_kept_and_long_ones_rescaled() {
        let third = 1.0f32 / 3.0f32.sqrt();
        let good = [third, third, third];
        let mut m = two_faces([
            good,
            [0.0, 3.0, 0.0],
            [0.0, 0.0, 1.0],
            good,
            [0.0, 1e-30, 0.0],
        ]);
        let r = repair_normals(&mut m);
        assert_eq!(
            r,
            NormalRepair {
                replaced: 0,
                non_finite: 0,
                rescaled: 2
            }
        );
        assert_eq!(m.vertices[0].normal, good, "a unit normal changed");
        assert_eq!(m.vertices[1].normal, [0.0, 1.0, 0.0]);
        assert_eq!(m.vertices[4].normal, [0.0, 1.0, 0.0]);
        assert_eq!(
            r.message(5).as_deref(),
            Some("2 of 5 vertex normals were not unit length; normalised them")
        );
        assert_eq!(NormalRepair::default().message(5), None);
    }
}

//! The in-memory mesh: shared vertices plus either triangle strips or a
//! triangle list. Strips are the native form because the `.3d` format and the
//! GPU both draw them directly; lists exist for formats that only have those.

use bytemuck::{Pod, Zeroable};

/// One vertex as the GPU sees it: 32 bytes, tightly packed, so a mesh's
/// vertex vector can be uploaded without conversion.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default, Pod, Zeroable)]
pub struct Vertex {
    /// Position in model space, in scene units (byte offset 0).
    pub position: [f32; 3],
    /// Normal for lighting (byte offset 12); unit length in everything the
    /// generators and readers produce.
    pub normal: [f32; 3],
    /// Texture coordinates `(s, t)` with the origin at the image's bottom
    /// left, as in OpenGL (byte offset 24).
    pub uv: [f32; 2],
}

impl Vertex {
    /// A vertex from its three attributes, usable in `const` tables.
    pub const fn new(position: [f32; 3], normal: [f32; 3], uv: [f32; 2]) -> Self {
        Self {
            position,
            normal,
            uv,
        }
    }
}

/// How the indices of a mesh form triangles.
#[derive(Debug, Clone, PartialEq)]
pub enum Primitives {
    /// Each inner vector is one triangle strip. Strip order matters: the
    /// 2021 skybox splits a model's strips into six equal blocks.
    Strips(Vec<Vec<u32>>),
    /// Three indices a triangle, counter-clockwise seen from the front.
    Triangles(Vec<u32>),
}

/// A mesh: vertices shared by index. Triangles wind counter-clockwise seen
/// from outside (OpenGL's default front face).
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// The vertices the indices of `primitives` refer to.
    pub vertices: Vec<Vertex>,
    /// Triangles as strips or a list; every index must be below
    /// `vertices.len()` (the readers reject files that break this).
    pub primitives: Primitives,
}

/// The marker the GPU uses to end one strip and start the next inside a
/// single index buffer (primitive restart).
pub const STRIP_RESTART: u32 = u32::MAX;

impl Mesh {
    /// An empty strip mesh, the start for builders.
    pub fn new_strips() -> Self {
        Self {
            vertices: Vec::new(),
            primitives: Primitives::Strips(Vec::new()),
        }
    }

    /// Every non-degenerate triangle, with strip winding resolved so that
    /// every triangle has the orientation the GPU would give it.
    pub fn triangles(&self) -> Vec<[u32; 3]> {
        let mut out = Vec::with_capacity(self.triangle_count_upper_bound());
        match &self.primitives {
            Primitives::Strips(strips) => {
                for strip in strips {
                    for i in 0..strip.len().saturating_sub(2) {
                        let (a, b, c) = (strip[i], strip[i + 1], strip[i + 2]);
                        if a == b || b == c || a == c {
                            continue;
                        }
                        out.push(if i % 2 == 0 { [a, b, c] } else { [b, a, c] });
                    }
                }
            }
            Primitives::Triangles(idx) => {
                for t in idx.chunks_exact(3) {
                    if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
                        out.push([t[0], t[1], t[2]]);
                    }
                }
            }
        }
        out
    }

    fn triangle_count_upper_bound(&self) -> usize {
        match &self.primitives {
            Primitives::Strips(s) => s.iter().map(|s| s.len().saturating_sub(2)).sum(),
            Primitives::Triangles(t) => t.len() / 3,
        }
    }

    /// Number of triangles the GPU rasterises (degenerate ones excluded).
    pub fn triangle_count(&self) -> usize {
        self.triangles().len()
    }

    /// Whether the GPU would draw anything: false for a model with no
    /// strips, only strips of fewer than 3 indices, or only degenerate
    /// triangles (all of which read without error), so a caller can warn
    /// about an empty model. Cheaper than [`Mesh::triangle_count`]: it
    /// stops at the first triangle.
    pub fn has_triangles(&self) -> bool {
        let distinct = |a: u32, b: u32, c: u32| a != b && b != c && a != c;
        match &self.primitives {
            Primitives::Strips(strips) => strips
                .iter()
                .any(|s| s.windows(3).any(|w| distinct(w[0], w[1], w[2]))),
            Primitives::Triangles(idx) => idx.chunks_exact(3).any(|t| distinct(t[0], t[1], t[2])),
        }
    }

    /// Indices for one GPU draw: strips joined with [`STRIP_RESTART`], or the
    /// list as is. The flag says whether they are strips.
    pub fn gpu_indices(&self) -> (Vec<u32>, bool) {
        match &self.primitives {
            Primitives::Strips(strips) => {
                let total: usize = strips.iter().map(|s| s.len() + 1).sum();
                let mut out = Vec::with_capacity(total);
                for (i, s) in strips.iter().enumerate() {
                    if i > 0 {
                        out.push(STRIP_RESTART);
                    }
                    out.extend_from_slice(s);
                }
                (out, true)
            }
            Primitives::Triangles(t) => (t.clone(), false),
        }
    }

    /// Axis-aligned bounds `(min, max)`; `None` for a mesh with no vertices.
    pub fn bounds(&self) -> Option<([f32; 3], [f32; 3])> {
        let first = self.vertices.first()?.position;
        let mut lo = first;
        let mut hi = first;
        for v in &self.vertices {
            for k in 0..3 {
                lo[k] = lo[k].min(v.position[k]);
                hi[k] = hi[k].max(v.position[k]);
            }
        }
        Some((lo, hi))
    }

    /// Centre and radius of a sphere that holds every vertex, for culling.
    pub fn bounding_sphere(&self) -> ([f32; 3], f32) {
        let Some((lo, hi)) = self.bounds() else {
            return ([0.0; 3], 0.0);
        };
        let c = [
            (lo[0] + hi[0]) * 0.5,
            (lo[1] + hi[1]) * 0.5,
            (lo[2] + hi[2]) * 0.5,
        ];
        let r2 = self
            .vertices
            .iter()
            .map(|v| {
                let d = [
                    v.position[0] - c[0],
                    v.position[1] - c[1],
                    v.position[2] - c[2],
                ];
                d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
            })
            .fold(0.0f32, f32::max);
        (c, r2.sqrt())
    }

    /// The largest index used, so readers can check it against the vertex count.
    pub fn max_index(&self) -> Option<u32> {
        match &self.primitives {
            Primitives::Strips(s) => s.iter().flatten().copied().max(),
            Primitives::Triangles(t) => t.iter().copied().max(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad_strip() -> Mesh {
        let v = |x: f32, y: f32| Vertex::new([x, y, 0.0], [0.0, 0.0, 1.0], [x, y]);
        Mesh {
            vertices: vec![v(0.0, 1.0), v(0.0, 0.0), v(1.0, 1.0), v(1.0, 0.0)],
            primitives: Primitives::Strips(vec![vec![0, 1, 2, 3]]),
        }
    }

    #[test]
    fn strip_triangles_alternate_winding_to_stay_counter_clockwise() {
        let m = quad_strip();
        let tris = m.triangles();
        assert_eq!(tris, vec![[0, 1, 2], [2, 1, 3]]);
        for t in tris {
            let p = |i: u32| glam::Vec3::from(m.vertices[i as usize].position);
            let n = (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0]));
            assert!(n.z > 0.0, "triangle {t:?} winds clockwise");
        }
    }

    #[test]
    fn has_triangles_agrees_with_the_triangle_count() {
        let mut m = quad_strip();
        let cases = [
            (Primitives::Strips(vec![vec![0, 1, 2, 3]]), true),
            (Primitives::Strips(vec![]), false),
            (Primitives::Strips(vec![vec![0, 1], vec![], vec![2]]), false),
            (Primitives::Strips(vec![vec![0, 0, 1, 1]]), false),
            (Primitives::Triangles(vec![0, 1]), false),
            (Primitives::Triangles(vec![0, 0, 1, 1, 2, 3]), true),
        ];
        for (p, want) in cases {
            m.primitives = p;
            assert_eq!(m.has_triangles(), want, "{:?}", m.primitives);
            assert_eq!(m.triangle_count() > 0, want, "{:?}", m.primitives);
        }
    }

    #[test]
    fn gpu_indices_join_strips_with_restart() {
        let mut m = quad_strip();
        m.primitives = Primitives::Strips(vec![vec![0, 1, 2], vec![1, 2, 3]]);
        assert_eq!(
            m.gpu_indices(),
            (vec![0, 1, 2, STRIP_RESTART, 1, 2, 3], true)
        );
    }
}

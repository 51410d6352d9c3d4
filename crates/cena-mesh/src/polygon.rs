//! Polygons of model files (OBJ and PLY faces with more than three corners)
//! as triangles that keep the polygon's shape and winding. A fan from the
//! first corner, which most readers use, fills the notch of a concave
//! polygon (an L drawn as one face becomes a square with a corner cut).

use glam::DVec3;

/// Triangulates faces, reusing its buffers between them.
#[derive(Default)]
pub(crate) struct Triangulator {
    earcut: earcut::Earcut<f64>,
    flat: Vec<[f64; 2]>,
    local: Vec<u32>,
}

impl Triangulator {
    /// Appends the triangles of the face whose corners are `corners`
    /// (vertex indices, in order) to `out`; `position` gives a vertex's
    /// position. Each triangle winds as the polygon does (counter-clockwise
    /// seen from its front). Faces of fewer than three corners add nothing.
    pub fn push(
        &mut self,
        corners: &[u32],
        position: impl Fn(u32) -> [f32; 3],
        out: &mut Vec<u32>,
    ) {
        match corners.len() {
            0..=2 => {}
            3 => out.extend_from_slice(corners),
            n => {
                let p: Vec<DVec3> = corners
                    .iter()
                    .map(|&i| DVec3::from(position(i).map(f64::from)))
                    .collect();
                let normal = newell(&p);
                if n == 4 {
                    out.extend(quad(corners, &p, normal));
                } else if !self.ear_clip(corners, &p, normal, out) {
                    fan(corners, out);
                }
            }
        }
    }

    /// Ear clipping in the polygon's own plane; false when it cannot give
    /// the polygon's n − 2 triangles (a degenerate or self-crossing face).
    fn ear_clip(
        &mut self,
        corners: &[u32],
        p: &[DVec3],
        normal: DVec3,
        out: &mut Vec<u32>,
    ) -> bool {
        // Drop the axis the polygon faces most: the other two keep its shape.
        let drop = normal.abs().max_position();
        let (u, v) = ((drop + 1) % 3, (drop + 2) % 3);
        self.flat.clear();
        self.flat.extend(p.iter().map(|q| [q[u], q[v]]));
        self.earcut
            .earcut(self.flat.iter().copied(), &[] as &[u32], &mut self.local);
        if self.local.len() != 3 * (corners.len() - 2) {
            return false;
        }
        for t in self.local.chunks_exact(3) {
            let (a, b, c) = (t[0] as usize, t[1] as usize, t[2] as usize);
            // The flattening may mirror the polygon: keep its own winding.
            if (p[b] - p[a]).cross(p[c] - p[a]).dot(normal) < 0.0 {
                out.extend([corners[a], corners[c], corners[b]]);
            } else {
                out.extend([corners[a], corners[b], corners[c]]);
            }
        }
        true
    }
}

/// A quad as two triangles split along the diagonal that keeps both facing
/// the quad's way (the other one, for a concave quad, folds one over).
fn quad(c: &[u32], p: &[DVec3], normal: DVec3) -> [u32; 6] {
    let faces = |a: usize, b: usize, d: usize| (p[b] - p[a]).cross(p[d] - p[a]).dot(normal) >= 0.0;
    if faces(0, 1, 2) && faces(0, 2, 3) {
        [c[0], c[1], c[2], c[0], c[2], c[3]]
    } else {
        [c[1], c[2], c[3], c[1], c[3], c[0]]
    }
}

fn fan(corners: &[u32], out: &mut Vec<u32>) {
    for k in 1..corners.len() - 1 {
        out.extend([corners[0], corners[k], corners[k + 1]]);
    }
}

/// The polygon's normal by Newell's method (its area vector): robust for
/// concave and slightly non-planar polygons.
fn newell(p: &[DVec3]) -> DVec3 {
    let mut n = DVec3::ZERO;
    for (i, a) in p.iter().enumerate() {
        let b = p[(i + 1) % p.len()];
        n += DVec3::new(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The area of each triangle, signed by the polygon's normal +Z.
    fn signed_areas(p: &[[f32; 3]], tris: &[u32]) -> Vec<f64> {
        tris.chunks_exact(3)
            .map(|t| {
                let q = |i: u32| DVec3::from(p[i as usize].map(f64::from));
                (q(t[1]) - q(t[0])).cross(q(t[2]) - q(t[0])).z / 2.0
            })
            .collect()
    }

    fn triangulate(p: &[[f32; 3]]) -> Vec<u32> {
        let corners: Vec<u32> = (0..p.len() as u32).collect();
        let mut out = Vec::new();
        Triangulator::default().push(&corners, |i| p[i as usize], &mut out);
        out
    }

    #[test]
    fn a_concave_hexagon_keeps_its_notch() {
        // An L in the XY plane, counter-clockwise from +Z: area 3.
        let l = [
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
            [1.0, 2.0, 0.0],
            [0.0, 2.0, 0.0],
        ];
        let tris = triangulate(&l);
        assert_eq!(tris.len(), 12);
        let areas = signed_areas(&l, &tris);
        assert!(
            areas.iter().all(|&a| a > 0.0),
            "a triangle flipped: {areas:?}"
        );
        assert!((areas.iter().sum::<f64>() - 3.0).abs() < 1e-9, "{areas:?}");
        // No triangle covers the notch's centre (1.5, 1.5).
        let inside = |t: &[u32]| {
            let q = |i: u32| [f64::from(l[i as usize][0]), f64::from(l[i as usize][1])];
            let (a, b, c) = (q(t[0]), q(t[1]), q(t[2]));
            let s = |p: [f64; 2], q: [f64; 2]| {
                (q[0] - p[0]) * (1.5 - p[1]) - (q[1] - p[1]) * (1.5 - p[0])
            };
            s(a, b) > 0.0 && s(b, c) > 0.0 && s(c, a) > 0.0
        };
        assert!(!tris.chunks_exact(3).any(inside));
    }

    #[test]
    fn a_concave_quad_is_split_along_its_inner_diagonal() {
        // A dart whose corner 3 is reflex: the fan from 0 would fold its
        // second triangle over.
        let dart = [
            [0.0, 3.0, 0.0],
            [0.0, 0.0, 0.0],
            [3.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
        ];
        let mut folded = Vec::new();
        fan(&[0, 1, 2, 3], &mut folded);
        assert!(signed_areas(&dart, &folded).iter().any(|&a| a < 0.0));
        let tris = triangulate(&dart);
        let areas = signed_areas(&dart, &tris);
        assert!(areas.iter().all(|&a| a > 0.0), "{areas:?}");
        // A convex quad keeps the fan, and a face seen from −Z keeps its winding.
        let square = [
            [0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
            [1.0, 0.0, 0.0],
        ];
        let tris = triangulate(&square);
        assert_eq!(tris, [0, 1, 2, 0, 2, 3]);
        assert!(signed_areas(&square, &tris).iter().all(|&a| a < 0.0));
    }

    #[test]
    fn polygons_in_any_plane_and_degenerate_ones() {
        // The L in the YZ plane, wound to face −X.
        let l: Vec<[f32; 3]> = [
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ]
        .iter()
        .rev()
        .map(|&[a, b]| [0.0, a, b])
        .collect();
        let tris = triangulate(&l);
        assert_eq!(tris.len(), 12);
        for t in tris.chunks_exact(3) {
            let q = |i: u32| DVec3::from(l[i as usize].map(f64::from));
            assert!((q(t[1]) - q(t[0])).cross(q(t[2]) - q(t[0])).x < 0.0);
        }
        // All corners on a line: still n − 2 triangles (a fan), no panic.
        let line: Vec<[f32; 3]> = (0..5).map(|i| [i as f32, 0.0, 0.0]).collect();
        assert_eq!(triangulate(&line).len(), 9);
        assert!(triangulate(&line[..2]).is_empty());
    }
}

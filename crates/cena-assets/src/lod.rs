//! Automatic level of detail: coarser copies of a mesh, made once at load,
//! and the choice among them by how many pixels an instance covers.
//!
//! A software rasteriser pays for every triangle, and a sphere two pixels
//! wide looks the same with 8 triangles as with 400. Spheres made by our
//! generator are recognised and regenerated with fewer slices and stacks
//! (exact silhouettes, same texture mapping); any other mesh is simplified
//! by vertex clustering. Each level carries its geometric error as a
//! fraction of the bounding radius, so the renderer can pick the coarsest
//! level whose error stays under [`LOD_TOLERANCE_PX`] on screen.

use cena_mesh::{Mesh, Primitives, Vertex};

/// How far, in pixels, a coarser level's surface may stray from the mesh's.
/// Half a pixel: below what the renderer's image comparisons can tell apart
/// on a small object, far below what the eye sees on a moving one.
pub const LOD_TOLERANCE_PX: f32 = 0.5;

/// Levels per mesh, the full mesh included.
pub const MAX_LEVELS: usize = 5;

/// A simplified copy of a mesh with its error.
#[derive(Debug, Clone)]
pub struct Level {
    /// The coarser mesh.
    pub mesh: Mesh,
    /// Largest distance from the original surface, over the bounding radius.
    pub error: f32,
}

/// The coarser levels of `mesh` (the full mesh not included), finest first,
/// each with well under the previous level's triangles.
#[cfg(test)]
pub(crate) fn build_levels(mesh: &Mesh) -> Vec<Level> {
    levels_of(mesh, generator_sphere(mesh))
}

/// The coarser levels of `mesh` (the full mesh not included), finest
/// first, each with well under the previous level's triangles; at most
/// [`MAX_LEVELS`] − 1, so with the full mesh at most [`MAX_LEVELS`]; a mesh
/// of under 16 triangles gets none. `sphere` is what
/// [`generator_sphere`] said of it (the check regenerates the sphere,
/// which is worth doing once): a sphere gets coarser spheres, any other
/// mesh vertex clustering.
pub fn levels_of(mesh: &Mesh, sphere: Option<(f32, u32, u32)>) -> Vec<Level> {
    let full = mesh.triangle_count();
    if full < 16 {
        return Vec::new();
    }
    let candidates = match sphere {
        Some((r, slices, stacks)) => sphere_levels(r, slices, stacks),
        None => cluster_levels(mesh),
    };
    let mut out: Vec<Level> = Vec::new();
    let mut last = full;
    for level in candidates {
        let n = level.mesh.triangle_count();
        // A level earns its place only by saving a good share of triangles.
        if n > 0 && (n as f64) < 0.7 * last as f64 && out.len() + 1 < MAX_LEVELS {
            last = n;
            out.push(level);
        }
    }
    out
}

/// Which level to draw for a bounding sphere `radius_px` pixels in radius:
/// the coarsest whose error stays under the tolerance. `errors[0]` is the
/// full mesh's (zero).
pub fn pick(errors: &[f32], radius_px: f32) -> usize {
    let mut best = 0;
    for (i, &e) in errors.iter().enumerate().skip(1) {
        if e * radius_px <= LOD_TOLERANCE_PX {
            best = i;
        }
    }
    best
}

/// `(radius, slices, stacks)` when `mesh` is exactly what
/// `cena_mesh::primitives::sphere` makes (its strip and vertex layout and
/// positions to within the precision of a `.3d` file).
pub fn generator_sphere(mesh: &Mesh) -> Option<(f32, u32, u32)> {
    let Primitives::Strips(strips) = &mesh.primitives else {
        return None;
    };
    let slices = strips.len();
    let v = mesh.vertices.len();
    if slices < 3 || v < 2 * slices + slices + 1 {
        return None;
    }
    // (stacks - 1) * (slices + 1) + 2 * slices vertices.
    let rings = v - 2 * slices;
    if !rings.is_multiple_of(slices + 1) {
        return None;
    }
    let stacks = rings / (slices + 1) + 1;
    let radius = mesh
        .vertices
        .iter()
        .map(|p| glam::Vec3::from(p.position).length())
        .fold(0.0f32, f32::max);
    if !(radius.is_finite() && radius > 0.0) {
        return None;
    }
    let (sl, st) = (u32::try_from(slices).ok()?, u32::try_from(stacks).ok()?);
    let rebuilt = cena_mesh::primitives::sphere(radius, sl, st);
    let tol = 1e-3 * radius;
    let same_vertices = rebuilt
        .vertices
        .iter()
        .zip(&mesh.vertices)
        .all(|(a, b)| close(a.position, b.position, tol));
    (rebuilt.primitives == mesh.primitives && same_vertices).then_some((radius, sl, st))
}

fn close(a: [f32; 3], b: [f32; 3], tol: f32) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= tol)
}

/// The chord error of a circle split into `n` equal arcs, over the radius.
fn arc_error(n: u32) -> f32 {
    1.0 - (std::f32::consts::PI / n as f32).cos()
}

/// How far a generator sphere of `slices` and `stacks` strays from the true
/// sphere, over its radius: the larger of its two chord errors.
pub fn sphere_mesh_error(slices: u32, stacks: u32) -> f32 {
    arc_error(slices).max(arc_error(2 * stacks))
}

/// Spheres of two thirds the slices of the one before, stacks at half the
/// slices (which balances the two errors), down to an octahedron.
fn sphere_levels(radius: f32, slices: u32, stacks: u32) -> Vec<Level> {
    let mut out = Vec::new();
    let mut s = slices;
    loop {
        let next = ((s * 2) / 3).max(4);
        if next >= s {
            break;
        }
        s = next;
        let t = s.div_ceil(2).clamp(2, stacks);
        out.push(Level {
            mesh: cena_mesh::primitives::sphere(radius, s, t),
            error: sphere_mesh_error(s, t),
        });
    }
    out
}

/// Vertex clustering on grids of 16, 8 and 4 cells across the mesh.
fn cluster_levels(mesh: &Mesh) -> Vec<Level> {
    let Some((lo, hi)) = mesh.bounds() else {
        return Vec::new();
    };
    let (lo, hi) = (glam::Vec3::from(lo), glam::Vec3::from(hi));
    let (_, radius) = mesh.bounding_sphere();
    if !(radius.is_finite() && radius > 0.0) {
        return Vec::new();
    }
    [16u32, 8, 4]
        .into_iter()
        .map(|cells| {
            let size = (hi - lo).max_element() / cells as f32;
            Level {
                mesh: cluster(mesh, lo, size.max(f32::MIN_POSITIVE), cells),
                // A vertex moves at most half a cell diagonal.
                error: 0.5 * 3f32.sqrt() * size / radius,
            }
        })
        .collect()
}

/// Sums of position, normal and uv of one cell's vertices, and their count.
type CellSum = ([f32; 3], [f32; 3], [f32; 2], f32);

/// Every vertex snaps to the average of its cell; triangles whose corners
/// fall into fewer than three cells disappear.
fn cluster(mesh: &Mesh, lo: glam::Vec3, size: f32, cells: u32) -> Mesh {
    let n = cells as usize + 1;
    let cell_of = |p: [f32; 3]| {
        let c = ((glam::Vec3::from(p) - lo) / size).floor();
        let k = |x: f32| (x.max(0.0) as usize).min(n - 1);
        k(c.x) + n * (k(c.y) + n * k(c.z))
    };
    let mut slot = vec![u32::MAX; n * n * n];
    let mut sums: Vec<CellSum> = Vec::new();
    let remap: Vec<u32> = mesh
        .vertices
        .iter()
        .map(|v| {
            let c = cell_of(v.position);
            if slot[c] == u32::MAX {
                slot[c] = sums.len() as u32;
                sums.push(([0.0; 3], [0.0; 3], [0.0; 2], 0.0));
            }
            let s = &mut sums[slot[c] as usize];
            for k in 0..3 {
                s.0[k] += v.position[k];
                s.1[k] += v.normal[k];
            }
            s.2[0] += v.uv[0];
            s.2[1] += v.uv[1];
            s.3 += 1.0;
            slot[c]
        })
        .collect();
    let vertices = sums
        .iter()
        .map(|(p, nrm, uv, w)| {
            let normal = glam::Vec3::from(*nrm).normalize_or(glam::Vec3::Y);
            Vertex::new(p.map(|x| x / w), normal.to_array(), [uv[0] / w, uv[1] / w])
        })
        .collect();
    let mut indices = Vec::new();
    for t in mesh.triangles() {
        let [a, b, c] = t.map(|i| remap[i as usize]);
        if a != b && b != c && a != c {
            indices.extend([a, b, c]);
        }
    }
    Mesh {
        vertices,
        primitives: Primitives::Triangles(indices),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generator_spheres_are_recognised_with_their_parameters() {
        let m = cena_mesh::primitives::sphere(2.5, 20, 12);
        let (r, slices, stacks) = generator_sphere(&m).expect("a generator sphere");
        assert!((r - 2.5).abs() < 1e-5, "radius {r}");
        assert_eq!((slices, stacks), (20, 12));
        let cone = cena_mesh::primitives::cone(1.0, 2.0, 20, 12);
        assert_eq!(generator_sphere(&cone), None);
    }

    #[test]
    fn sphere_levels_shrink_and_grow_in_error() {
        let m = cena_mesh::primitives::sphere(1.0, 20, 20);
        let levels = build_levels(&m);
        assert_eq!(levels.len(), MAX_LEVELS - 1, "{levels:?}");
        let mut last = (m.triangle_count(), 0.0);
        for l in &levels {
            let n = l.mesh.triangle_count();
            assert!(
                n < last.0 && l.error > last.1,
                "{n} tris, error {}",
                l.error
            );
            assert!(generator_sphere(&l.mesh).is_some());
            last = (n, l.error);
        }
    }

    #[test]
    fn small_sphere_reaches_an_octahedron() {
        let levels = build_levels(&cena_mesh::primitives::sphere(1.0, 8, 8));
        let coarsest = levels.last().expect("levels");
        assert_eq!(coarsest.mesh.triangle_count(), 8);
    }

    #[test]
    fn clustering_keeps_the_extent_and_drops_triangles() {
        let m = cena_mesh::primitives::torus(1.0, 0.3, 40, 20);
        let levels = build_levels(&m);
        assert!(!levels.is_empty());
        let (lo, hi) = m.bounds().expect("bounds");
        for l in &levels {
            let (a, b) = l.mesh.bounds().expect("bounds");
            for k in 0..3 {
                assert!(a[k] >= lo[k] - 1e-5 && b[k] <= hi[k] + 1e-5);
            }
            assert!(l.mesh.triangle_count() < m.triangle_count());
        }
    }

    #[test]
    fn pick_keeps_full_detail_on_large_objects() {
        let errors = [0.0, 0.05, 0.1, 0.3];
        assert_eq!(pick(&errors, 500.0), 0);
        assert_eq!(pick(&errors, 8.0), 1);
        assert_eq!(pick(&errors, 4.0), 2);
        assert_eq!(pick(&errors, 1.0), 3);
    }
}

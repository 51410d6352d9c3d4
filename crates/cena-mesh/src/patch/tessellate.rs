//! Tessellation of bicubic Bezier patches with exact normals.
//!
//! The normal is ∂B/∂u × ∂B/∂v. Where a row of control points collapses to
//! one point (the teapot's lid and bottom) that product is zero; there the
//! normal is the area-weighted sum of the normals of every triangle that
//! touches that point, across all patches, so the lid's tip points straight
//! up instead of in one patch's direction.

use super::PatchSet;
use crate::primitives::{Diagonal, grid_strips, index};
use crate::{Mesh, Primitives, Vertex};

/// Bernstein basis and its derivative at `t`.
fn basis(t: f64) -> ([f64; 4], [f64; 4]) {
    let s = 1.0 - t;
    (
        [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t],
        [
            -3.0 * s * s,
            3.0 * s * (s - 2.0 * t),
            3.0 * t * (2.0 * s - t),
            3.0 * t * t,
        ],
    )
}

fn axpy(acc: &mut [f64; 3], a: f64, p: [f64; 3]) {
    for k in 0..3 {
        acc[k] += a * p[k];
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn len(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// Point, ∂B/∂u and ∂B/∂v of a patch at `(u, v)`. `u` runs along a row of
/// the 4×4 control grid (the index's column), `v` down the rows.
pub fn evaluate(cp: &[[f64; 3]; 16], u: f64, v: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let (bu, du) = basis(u);
    let (bv, dv) = basis(v);
    let (mut p, mut pu, mut pv) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    for i in 0..4 {
        for j in 0..4 {
            let c = cp[4 * i + j];
            axpy(&mut p, bv[i] * bu[j], c);
            axpy(&mut pu, bv[i] * du[j], c);
            axpy(&mut pv, dv[i] * bu[j], c);
        }
    }
    (p, pu, pv)
}

/// The diagonal of the control points' bounding box.
fn patch_size(cp: &[[f64; 3]; 16]) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in cp {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    len([hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]])
}

/// Samples one patch on a `(t+1)²` grid into `out`; `flags` says whether
/// each vertex's normal was degenerate.
fn sample_patch(
    cp: &[[f64; 3]; 16],
    t: u32,
    bases: &[([f64; 4], [f64; 4])],
    out: &mut [Vertex],
    flags: &mut [bool],
) {
    let n = t as usize + 1;
    debug_assert!(out.len() == n * n && flags.len() == n * n);
    let mut slots = out.iter_mut().zip(flags.iter_mut());
    // The degeneracy test is relative to the patch's size, not to the
    // derivatives': where a row of control points collapses to one point,
    // rounding leaves a derivative of ~1e-16 instead of 0, and its cross
    // product with the other points any way round the tip.
    let size = patch_size(cp);
    let tiny = 1e-10 * size * size;
    // Curves along u of each control row, and their u-derivatives.
    let mut q = vec![[[0.0f64; 3]; 4]; n];
    let mut qu = vec![[[0.0f64; 3]; 4]; n];
    for (iu, (b, d)) in bases.iter().enumerate() {
        for i in 0..4 {
            for j in 0..4 {
                axpy(&mut q[iu][i], b[j], cp[4 * i + j]);
                axpy(&mut qu[iu][i], d[j], cp[4 * i + j]);
            }
        }
    }
    for (iv, (bv, dv)) in bases.iter().enumerate() {
        for (iu, _) in bases.iter().enumerate() {
            let (mut p, mut pu, mut pv) = ([0.0; 3], [0.0; 3], [0.0; 3]);
            for i in 0..4 {
                axpy(&mut p, bv[i], q[iu][i]);
                axpy(&mut pu, bv[i], qu[iu][i]);
                axpy(&mut pv, dv[i], q[iu][i]);
            }
            let nrm = cross(pu, pv);
            let l = len(nrm);
            let degenerate = l.is_nan() || l <= tiny || l <= 1e-9 * len(pu) * len(pv);
            let (vertex, flag) = slots.next().expect("one slot per grid point");
            *flag = degenerate;
            let unit = if degenerate {
                [0.0; 3]
            } else {
                [nrm[0] / l, nrm[1] / l, nrm[2] / l]
            };
            *vertex = Vertex::new(
                [p[0] as f32, p[1] as f32, p[2] as f32],
                [unit[0] as f32, unit[1] as f32, unit[2] as f32],
                [
                    (iu as f64 / f64::from(t)) as f32,
                    (iv as f64 / f64::from(t)) as f32,
                ],
            );
        }
    }
}

/// Below this many vertices one thread samples every patch: starting a
/// second costs more than it saves.
const PARALLEL_VERTICES: usize = 1 << 15;

/// Samples every patch into its own stretch of `vertices` and `flags`
/// (`per` entries a patch), on the machine's threads when there is enough
/// work. Each patch is computed alone, so the result does not depend on
/// how the patches are shared out.
fn sample_all(
    set: &PatchSet,
    t: u32,
    bases: &[([f64; 4], [f64; 4])],
    vertices: &mut [Vertex],
    flags: &mut [bool],
) {
    let per = (t as usize + 1).pow(2);
    let count = set.patches.len();
    let run = |first: usize, vs: &mut [Vertex], fs: &mut [bool]| {
        for (k, (v, f)) in vs.chunks_mut(per).zip(fs.chunks_mut(per)).enumerate() {
            sample_patch(&set.control_points(first + k), t, bases, v, f);
        }
    };
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(count);
    if threads <= 1 || vertices.len() < PARALLEL_VERTICES {
        run(0, vertices, flags);
        return;
    }
    let group = count.div_ceil(threads);
    std::thread::scope(|s| {
        let mut parts = vertices
            .chunks_mut(group * per)
            .zip(flags.chunks_mut(group * per))
            .enumerate();
        // The calling thread takes the first group itself.
        let first = parts.next();
        for (g, (vs, fs)) in parts {
            s.spawn(move || run(g * group, vs, fs));
        }
        if let Some((_, (vs, fs))) = first {
            run(0, vs, fs);
        }
    });
}

/// Tessellates every patch at `t` × `t` quads: `(t+1)²` vertices and `t`
/// strips per patch, UV = the patch's (u, v), triangles wound so that they
/// are counter-clockwise seen from the side ∂B/∂u × ∂B/∂v points to.
pub fn tessellate(set: &PatchSet, t: u32) -> Mesh {
    let n = t as usize + 1;
    let bases: Vec<_> = (0..=t)
        .map(|i| basis(f64::from(i) / f64::from(t)))
        .collect();
    let total = set.patches.len() * n * n;
    // Zeroed by the allocator (fresh pages are zero already), not written
    // here: every vertex is sampled on the sampling threads, which then
    // take the first touch of each page instead of this thread alone.
    let mut vertices: Vec<Vertex> = bytemuck::zeroed_vec(total);
    let mut flags = vec![false; total];
    sample_all(set, t, &bases, &mut vertices, &mut flags);
    let mut strips = Vec::with_capacity(set.patches.len() * t as usize);
    for p in 0..set.patches.len() {
        let base = p * n * n;
        grid_strips(
            n - 1,
            n - 1,
            Diagonal::Anti,
            |iu, iv| index(base + iv * n + iu),
            &mut strips,
        );
    }
    let flagged: Vec<usize> = flags
        .iter()
        .enumerate()
        .filter(|f| *f.1)
        .map(|(i, _)| i)
        .collect();
    let mut mesh = Mesh {
        vertices,
        primitives: Primitives::Strips(strips),
    };
    if !flagged.is_empty() {
        repair_normals(&mut mesh, &flagged);
    }
    mesh
}

fn key(p: [f32; 3]) -> [u32; 3] {
    // +0.0 for -0.0 so both signs of zero meet.
    p.map(|c| (c + 0.0).to_bits())
}

/// Every triangle of `strips`, in [`Mesh::triangles`]'s order and
/// winding, without collecting them.
fn each_triangle(strips: &[Vec<u32>], mut f: impl FnMut([u32; 3])) {
    for strip in strips {
        for (i, w) in strip.windows(3).enumerate() {
            let (a, b, c) = (w[0], w[1], w[2]);
            if a == b || b == c || a == c {
                continue;
            }
            f(if i % 2 == 0 { [a, b, c] } else { [b, a, c] });
        }
    }
}

/// Gives each flagged vertex the normalised area-weighted sum of the
/// normals of all triangles touching its position.
fn repair_normals(mesh: &mut Mesh, flagged: &[usize]) {
    // The degenerate points are few (the teapot has two): a sorted list
    // of their positions and a sum for each.
    let mut keys: Vec<[u32; 3]> = flagged
        .iter()
        .map(|&i| key(mesh.vertices[i].position))
        .collect();
    keys.sort_unstable();
    keys.dedup();
    let mut sums = vec![[0.0f64; 3]; keys.len()];
    let find = |k: &[u32; 3]| keys.binary_search(k).ok();
    let near: Vec<bool> = mesh
        .vertices
        .iter()
        .map(|v| find(&key(v.position)).is_some())
        .collect();
    let vertices = &mesh.vertices;
    let pos = |i: u32| vertices[i as usize].position.map(f64::from);
    let Primitives::Strips(strips) = &mesh.primitives else {
        unreachable!("tessellated as strips")
    };
    each_triangle(strips, |tri| {
        if !tri.iter().any(|&i| near[i as usize]) {
            return;
        }
        let tri_keys = tri.map(|i| key(vertices[i as usize].position));
        let (a, b, c) = (pos(tri[0]), pos(tri[1]), pos(tri[2]));
        let n = cross(
            [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
            [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
        );
        for (j, k) in tri_keys.iter().enumerate() {
            // Each distinct position of the triangle once.
            if tri_keys[..j].contains(k) {
                continue;
            }
            if let Some(s) = find(k) {
                axpy(&mut sums[s], 1.0, n);
            }
        }
    });
    for &i in flagged {
        let s = sums[find(&key(mesh.vertices[i].position)).expect("a flagged position")];
        let l = len(s);
        mesh.vertices[i].normal = if l > 0.0 && l.is_finite() {
            [(s[0] / l) as f32, (s[1] / l) as f32, (s[2] / l) as f32]
        } else {
            // A patch collapsed to a point or a line has no side at all;
            // any unit vector is as right as another.
            [0.0, 0.0, 1.0]
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Six bumpy patches side by side, none degenerate.
    fn strip_of_patches() -> PatchSet {
        let mut points = Vec::new();
        let mut patches = Vec::new();
        for p in 0..6u32 {
            let first = points.len() as u32;
            for i in 0..4 {
                for j in 0..4 {
                    let (x, z) = (f64::from(p * 3 + j), f64::from(i));
                    points.push([x, ((x * 0.7).sin() + (z * 1.3).cos()) * 0.5, z]);
                }
            }
            patches.push(std::array::from_fn(|k| first + k as u32));
        }
        PatchSet { patches, points }
    }

    #[test]
    fn sampling_on_several_threads_gives_each_patch_as_alone() {
        let set = strip_of_patches();
        let t = 100;
        let whole = tessellate(&set, t);
        assert!(
            whole.vertices.len() >= PARALLEL_VERTICES,
            "enough for threads"
        );
        let per = (t as usize + 1).pow(2);
        for p in 0..set.patches.len() {
            let alone = PatchSet {
                patches: vec![set.patches[p]],
                points: set.points.clone(),
            };
            let one = tessellate(&alone, t);
            assert!(one.vertices.len() < PARALLEL_VERTICES, "one thread");
            assert_eq!(one.vertices, whole.vertices[p * per..(p + 1) * per]);
        }
    }
}

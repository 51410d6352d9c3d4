//! Tessellation of bicubic Bezier patches with exact normals.
//!
//! The normal is ∂B/∂u × ∂B/∂v. Where a row of control points collapses to
//! one point (the teapot's lid and bottom) that product is zero; there the
//! normal is the area-weighted sum of the normals of every triangle that
//! touches that point, across all patches, so the lid's tip points straight
//! up instead of in one patch's direction.

use super::PatchSet;
use super::sample::sample_patch;
use crate::primitives::{Diagonal, UvLayout, grid_strips, index};
use crate::{Mesh, Primitives, Vertex};

/// Bernstein basis and its derivative at `t`.
pub(super) fn basis(t: f64) -> ([f64; 4], [f64; 4]) {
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

pub(super) fn axpy(acc: &mut [f64; 3], a: f64, p: [f64; 3]) {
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

/// Whether `q` lies in the bounding box `(lo, hi)` of a patch's control
/// points ([`bounds`]) widened by a millionth of its size and of its
/// distance from the origin: far more than the rounding of a sampled point
/// to `f32`.
fn near_box((lo, hi): ([f64; 3], [f64; 3]), q: [f64; 3]) -> bool {
    let reach = (0..3)
        .map(|k| lo[k].abs().max(hi[k].abs()))
        .fold(0.0, f64::max);
    let margin = 1e-6 * (diagonal(lo, hi) + reach);
    (0..3).all(|k| q[k] >= lo[k] - margin && q[k] <= hi[k] + margin)
}

/// The control points' bounding box: its lowest and highest corner.
fn bounds(cp: &[[f64; 3]; 16]) -> ([f64; 3], [f64; 3]) {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in cp {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

fn diagonal(lo: [f64; 3], hi: [f64; 3]) -> f64 {
    len([hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]])
}

/// The diagonal of the control points' bounding box.
pub(super) fn patch_size(cp: &[[f64; 3]; 16]) -> f64 {
    let (lo, hi) = bounds(cp);
    diagonal(lo, hi)
}

/// Below this many vertices one thread samples every patch: starting a
/// second costs more than it saves.
const PARALLEL_VERTICES: usize = 1 << 15;

/// What sampling a run of consecutive patches gives besides their
/// vertices: their strips, and which of their vertices have no normal.
#[derive(Default)]
struct Sampled {
    strips: Vec<Vec<u32>>,
    flagged: Vec<usize>,
}

/// The strips of patch `p`: one per column of quads, column `c` running up
/// the grid points `(c, iv)` and `(c + 1, iv)`, so grid point `(iu, iv)`
/// lies on the patch's strips `iu - 1` and `iu` ([`triangles_touching`]).
fn patch_strips(p: usize, t: u32, out: &mut Vec<Vec<u32>>) {
    let n = t as usize + 1;
    let base = p * n * n;
    grid_strips(
        n - 1,
        n - 1,
        Diagonal::Anti,
        |iu, iv| index(base + iv * n + iu),
        out,
    );
}

/// The triangles of the mesh that have vertex `i` as a corner, as (strip,
/// window) pairs, given [`patch_strips`]' layout: on strip `iu` the vertex
/// is entry `2 iv`, on strip `iu - 1` entry `2 iv + 1`, and entry `k` is a
/// corner of the triangles (windows of three) `k - 2` to `k`.
fn triangles_touching(i: usize, t: u32) -> impl Iterator<Item = (usize, usize)> {
    let (n, t) = (t as usize + 1, t as usize);
    let (p, iu, iv) = (i / (n * n), i % n, i % (n * n) / n);
    let last_window = 2 * t - 1;
    let on = move |c: usize, k: usize| {
        (k.saturating_sub(2)..=k.min(last_window)).map(move |w| (p * t + c, w))
    };
    let right = (iu < t).then(|| on(iu, 2 * iv));
    let left = (iu > 0).then(|| on(iu - 1, 2 * iv + 1));
    left.into_iter()
        .flatten()
        .chain(right.into_iter().flatten())
}

/// Samples every patch into its own stretch of `vertices` (`(t+1)²`
/// entries a patch) and makes its strips, on the machine's threads when
/// there is enough work. Each thread takes the next patch not yet taken,
/// so one that starts late (a virtual machine may take milliseconds to
/// wake an idle core) or runs slow leaves its share to the others; each
/// patch is computed alone, so the result does not depend on who took it.
fn sample_all(
    set: &PatchSet,
    t: u32,
    bases: &[([f64; 4], [f64; 4])],
    uv: &[f32],
    vertices: &mut [Vertex],
) -> Sampled {
    let per = (t as usize + 1).pow(2);
    let count = set.patches.len();
    let one = |p: usize, v: &mut [Vertex], part: &mut Sampled| {
        sample_patch(
            &set.control_points(p),
            t,
            bases,
            uv,
            v,
            p * per,
            &mut part.flagged,
        );
        patch_strips(p, t, &mut part.strips);
    };
    let threads = crate::threads::count().min(count);
    if threads <= 1 || vertices.len() < PARALLEL_VERTICES {
        let mut all = Sampled::default();
        for (p, v) in vertices.chunks_mut(per).enumerate() {
            one(p, v, &mut all);
        }
        return all;
    }
    let next = std::sync::Mutex::new(vertices.chunks_mut(per).enumerate());
    let work = || {
        // Each patch's strips and flags apart, to be put in patch order.
        let mut done: Vec<(usize, Sampled)> = Vec::new();
        loop {
            let taken = next
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .next();
            let Some((p, v)) = taken else { break done };
            let mut part = Sampled::default();
            one(p, v, &mut part);
            done.push((p, part));
        }
    };
    crate::threads::workers_start();
    let mut parts: Vec<(usize, Sampled)> = std::thread::scope(|s| {
        let others: Vec<_> = (1..threads).map(|_| s.spawn(work)).collect();
        // The calling thread works too.
        let mut parts = work();
        for h in others {
            parts.extend(h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)));
        }
        parts
    });
    parts.sort_unstable_by_key(|(p, _)| *p);
    let mut all = Sampled::default();
    all.strips.reserve(count * t as usize);
    for (_, part) in parts {
        all.strips.extend(part.strips);
        all.flagged.extend(part.flagged);
    }
    all
}

/// Tessellates every patch at `t` × `t` quads: `(t+1)²` vertices and `t`
/// strips per patch, UV = the patch's (u, v), triangles wound so that they
/// are counter-clockwise seen from the side ∂B/∂u × ∂B/∂v points to.
pub fn tessellate(set: &PatchSet, t: u32) -> Mesh {
    tessellate_with(set, t, UvLayout::Project2021)
}

/// [`tessellate`] with the texture coordinates of `layout`: under
/// [`UvLayout::Course`], `(1 − u, 1 − v)`. Made as each vertex is sampled,
/// on the sampling threads: turned afterwards on one thread, the pass over
/// every vertex took ~2 ms of the teapot's run at 100 with the other core
/// idle.
pub fn tessellate_with(set: &PatchSet, t: u32, layout: UvLayout) -> Mesh {
    let n = t as usize + 1;
    let bases: Vec<_> = (0..=t)
        .map(|i| basis(f64::from(i) / f64::from(t)))
        .collect();
    let uv: Vec<f32> = (0..n)
        .map(|i| {
            let u = (i as f64 / f64::from(t)) as f32;
            match layout {
                UvLayout::Course => 1.0 - u,
                UvLayout::Project2021 => u,
            }
        })
        .collect();
    let total = set.patches.len() * n * n;
    // Zeroed by the allocator (fresh pages are zero already), not written
    // here: every vertex is sampled on the sampling threads, which then
    // take the first touch of each page instead of this thread alone.
    let mut vertices: Vec<Vertex> = bytemuck::zeroed_vec(total);
    let Sampled { strips, flagged } = sample_all(set, t, &bases, &uv, &mut vertices);
    let mut mesh = Mesh {
        vertices,
        primitives: Primitives::Strips(strips),
    };
    if !flagged.is_empty() {
        repair_normals(&mut mesh, set, &flagged, t);
    }
    mesh
}

fn key(p: [f32; 3]) -> [u32; 3] {
    // +0.0 for -0.0 so both signs of zero meet.
    p.map(|c| (c + 0.0).to_bits())
}

/// Triangle `w` of `strip` (its window of three starting at entry `w`),
/// wound as [`Mesh::triangles`] winds it; none where two corners are one.
fn triangle(strip: &[u32], w: usize) -> Option<[u32; 3]> {
    let (a, b, c) = (strip[w], strip[w + 1], strip[w + 2]);
    if a == b || b == c || a == c {
        return None;
    }
    Some(if w.is_multiple_of(2) {
        [a, b, c]
    } else {
        [b, a, c]
    })
}

/// The positions of the `flagged` vertices, sorted, each once.
fn tip_keys(mesh: &Mesh, flagged: &[usize]) -> Vec<[u32; 3]> {
    let mut keys: Vec<[u32; 3]> = flagged
        .iter()
        .map(|&i| key(mesh.vertices[i].position))
        .collect();
    keys.sort_unstable();
    keys.dedup();
    keys
}

/// Gives each flagged vertex the normalised area-weighted sum of the
/// normals of all triangles touching its position.
fn repair_normals(mesh: &mut Mesh, set: &PatchSet, flagged: &[usize], t: u32) {
    // The degenerate points are few (the teapot has two): a sorted list
    // of their positions and a sum for each.
    let keys = tip_keys(mesh, flagged);
    let mut sums = vec![[0.0f64; 3]; keys.len()];
    let find = |k: &[u32; 3]| keys.binary_search(k).ok();
    // Only the triangles with a corner at one of those positions (of any
    // patch, flagged or not) count; visiting just those, in the mesh's
    // order, adds the same normals in the same order as visiting all.
    let vertices = &mesh.vertices;
    let mut wanted: Vec<(usize, usize)> = Vec::new();
    let per = (t as usize + 1).pow(2);
    let points: Vec<[f64; 3]> = keys
        .iter()
        .map(|k| k.map(|c| f64::from(f32::from_bits(c))))
        .collect();
    for (p, patch) in vertices.chunks(per).enumerate() {
        // A patch lies in its control points' box (a Bézier surface is in
        // their convex hull), so one whose box, widened well past any
        // rounding, holds none of the points has no vertex at them.
        let cp_box = bounds(&set.control_points(p));
        if !points.iter().any(|q| near_box(cp_box, *q)) {
            continue;
        }
        for (k, v) in patch.iter().enumerate() {
            if find(&key(v.position)).is_some() {
                wanted.extend(triangles_touching(p * per + k, t));
            }
        }
    }
    wanted.sort_unstable();
    wanted.dedup();
    let pos = |i: u32| vertices[i as usize].position.map(f64::from);
    let Primitives::Strips(strips) = &mesh.primitives else {
        unreachable!("tessellated as strips")
    };
    for tri in wanted.iter().filter_map(|&(s, w)| triangle(&strips[s], w)) {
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
    }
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
#[path = "tessellate_tests.rs"]
mod tests;

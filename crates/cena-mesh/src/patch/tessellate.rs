//! Tessellation of bicubic Bezier patches with exact normals.
//!
//! The normal is ∂B/∂u × ∂B/∂v. Where a row of control points collapses to
//! one point (the teapot's lid and bottom) that product is zero; there the
//! normal is the area-weighted sum of the normals of every triangle that
//! touches that point, across all patches, so the lid's tip points straight
//! up instead of in one patch's direction.

use std::collections::HashMap;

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

/// Samples one patch on a `(t+1)²` grid; returns whether each vertex's
/// normal was degenerate.
fn sample_patch(
    cp: &[[f64; 3]; 16],
    t: u32,
    bases: &[([f64; 4], [f64; 4])],
    out: &mut Vec<Vertex>,
) -> Vec<bool> {
    let n = t as usize + 1;
    let mut flags = Vec::with_capacity(n * n);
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
            flags.push(degenerate);
            let unit = if degenerate {
                [0.0; 3]
            } else {
                [nrm[0] / l, nrm[1] / l, nrm[2] / l]
            };
            out.push(Vertex::new(
                [p[0] as f32, p[1] as f32, p[2] as f32],
                [unit[0] as f32, unit[1] as f32, unit[2] as f32],
                [
                    (iu as f64 / f64::from(t)) as f32,
                    (iv as f64 / f64::from(t)) as f32,
                ],
            ));
        }
    }
    flags
}

/// Tessellates every patch at `t` × `t` quads: `(t+1)²` vertices and `t`
/// strips per patch, UV = the patch's (u, v), triangles wound so that they
/// are counter-clockwise seen from the side ∂B/∂u × ∂B/∂v points to.
pub fn tessellate(set: &PatchSet, t: u32) -> Mesh {
    let n = t as usize + 1;
    let bases: Vec<_> = (0..=t)
        .map(|i| basis(f64::from(i) / f64::from(t)))
        .collect();
    let mut vertices = Vec::with_capacity(set.patches.len() * n * n);
    let mut strips = Vec::with_capacity(set.patches.len() * t as usize);
    let mut flagged = Vec::new();
    for p in 0..set.patches.len() {
        let base = vertices.len();
        let flags = sample_patch(&set.control_points(p), t, &bases, &mut vertices);
        flagged.extend(
            flags
                .iter()
                .enumerate()
                .filter(|f| *f.1)
                .map(|(i, _)| base + i),
        );
        grid_strips(
            n - 1,
            n - 1,
            Diagonal::Anti,
            |iu, iv| index(base + iv * n + iu),
            &mut strips,
        );
    }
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

/// Gives each flagged vertex the normalised area-weighted sum of the
/// normals of all triangles touching its position.
fn repair_normals(mesh: &mut Mesh, flagged: &[usize]) {
    let mut sums: HashMap<[u32; 3], [f64; 3]> = flagged
        .iter()
        .map(|&i| (key(mesh.vertices[i].position), [0.0; 3]))
        .collect();
    let pos = |i: u32| mesh.vertices[i as usize].position.map(f64::from);
    // One hash lookup per vertex, then cheap tests per triangle.
    let near: Vec<bool> = mesh
        .vertices
        .iter()
        .map(|v| sums.contains_key(&key(v.position)))
        .collect();
    for tri in mesh.triangles() {
        if !tri.iter().any(|&i| near[i as usize]) {
            continue;
        }
        let keys = tri.map(|i| key(mesh.vertices[i as usize].position));
        let (a, b, c) = (pos(tri[0]), pos(tri[1]), pos(tri[2]));
        let n = cross(
            [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
            [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
        );
        let mut seen: Vec<[u32; 3]> = Vec::with_capacity(3);
        for k in keys {
            if seen.contains(&k) {
                continue;
            }
            seen.push(k);
            if let Some(s) = sums.get_mut(&k) {
                axpy(s, 1.0, n);
            }
        }
    }
    for &i in flagged {
        let s = sums[&key(mesh.vertices[i].position)];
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

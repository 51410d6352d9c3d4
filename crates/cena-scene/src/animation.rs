//! The math of animated transforms: timed rotation, closed Catmull-Rom
//! loops and the aligned frame that follows a curve.
//!
//! # The aligned frame
//! The course defines align as: X follows the curve's derivative, and the up
//! vector is carried from frame to frame, `Z = X × Yprev`, `Y = Z × X`. Done
//! literally, the result depends on the frame rate and on how long the
//! program has run, so two renders of the same `t` differ. We make it a
//! function of `t` alone: at load we carry the up vector around the loop
//! once, in fixed steps, starting from `Y0 = (0, 1, 0)` at the loop's start
//! (`t = 0`). A non-planar loop comes back with its up vector twisted by some
//! angle about X; we spread that twist evenly over the loop so that the frame
//! at the end matches the start. The frame at any `t` then interpolates the
//! two nearest steps and is re-orthonormalised against the exact derivative.
//! It never flips (every step is a small rotation), stays orthonormal, and
//! `t` and `t + time` give the same matrix.

use std::collections::HashMap;

use glam::{Mat4, Quat, Vec3, Vec3A, Vec4};

use crate::model::{Node, NodeId, Transform};

/// Rows of the uniform Catmull-Rom basis (tension ½), applied to
/// `[u³, u², u, 1]` on the left and the four control points on the right.
const BASIS: [[f32; 4]; 4] = [
    [-0.5, 1.5, -1.5, 0.5],
    [1.0, -2.5, 2.0, -0.5],
    [-0.5, 0.0, 0.5, 0.0],
    [0.0, 1.0, 0.0, 0.0],
];

/// The fraction of a loop done at time `t` for a loop of `period` seconds,
/// in `[0, 1)`. Worked in f64 so that large `t` (hours of running) keeps its
/// precision. A non-positive or non-finite period (only possible in a scene
/// built by hand; the loader rejects them) counts as "not moving".
#[inline]
pub fn loop_fraction(t: f32, period: f32) -> f32 {
    loop_fraction_at(t, loop_rate(period))
}

/// Loops per second of a loop of `period` seconds, in f64; 0 for a period
/// that does not move. A compiled scene (`eval_program`) keeps it, so a
/// frame multiplies where it would divide.
#[inline(always)]
pub(crate) fn loop_rate(period: f32) -> f64 {
    if period.is_nan() || period <= 0.0 || !period.is_finite() {
        0.0
    } else {
        1.0 / f64::from(period)
    }
}

/// [`loop_fraction`] at `rate` loops per second ([`loop_rate`]).
#[inline(always)]
pub(crate) fn loop_fraction_at(t: f32, rate: f64) -> f32 {
    if rate == 0.0 || !t.is_finite() {
        return 0.0;
    }
    // `x - floor(x)` rounds the same exact fraction that `rem_euclid(1.0)`
    // does, without a call to `fmod` (this runs per animated transform per
    // frame).
    let x = f64::from(t) * rate;
    let f = x - floor_f64(x);
    // The subtraction can round to exactly 1.0 for tiny negative x; fold it to 0.
    let f = f as f32;
    if f >= 1.0 { 0.0 } else { f }
}

/// `x.floor()` without the libm call that baseline x86-64 (no SSE4.1)
/// makes for it: truncation is exact below 2^52, and fixes up negatives.
fn floor_f64(x: f64) -> f64 {
    if x.abs() < 4_503_599_627_370_496.0 {
        let i = x as i64 as f64;
        if i > x { i - 1.0 } else { i }
    } else {
        x.floor()
    }
}

/// The angle in degrees of a timed rotation: 360° every `period` seconds.
pub fn timed_angle_deg(t: f32, period: f32) -> f32 {
    360.0 * loop_fraction(t, period)
}

/// Position and derivative on the closed Catmull-Rom loop through `points`
/// at loop fraction `u` in `[0, 1)`. Each segment between two consecutive
/// points takes an equal share of the loop ("uniform parameter speed"); the
/// derivative is with respect to the segment's own parameter, as in the
/// course's code, so at a control point it is half the chord of its two
/// neighbours. Fewer than one point gives the origin; one point stays put.
#[inline]
pub fn catmull_rom(points: &[Vec3], u: f32) -> (Vec3, Vec3) {
    let n = points.len();
    if n == 0 {
        return (Vec3::ZERO, Vec3::ZERO);
    }
    let u = if (0.0..1.0).contains(&u) {
        u
    } else if u.is_finite() {
        u.rem_euclid(1.0)
    } else {
        0.0
    };
    let (seg, local) = segment_at(n, u);
    let (pos, der) = on_segment(&segment_cubic(segment_points(points, seg)), local);
    (pos.into(), der.into())
}

/// The segment of a closed loop of `n > 0` points that loop fraction `u`
/// (in `[0, 1)`) falls in, and the parameter within it.
#[inline(always)]
pub(crate) fn segment_at(n: usize, u: f32) -> (usize, f32) {
    let g = u * n as f32;
    // `g` is not negative, so the cast truncates to its floor.
    let seg = (g as usize).min(n - 1);
    (seg, (g - seg as f32).clamp(0.0, 1.0))
}

/// The four control points that shape segment `seg` of the closed loop
/// through `points` (not empty).
#[inline(always)]
pub(crate) fn segment_points(points: &[Vec3], seg: usize) -> [Vec3; 4] {
    let n = points.len();
    // Wrap by subtraction: an integer division per point costs more than
    // the rest of the evaluation.
    let wrap = |i: usize| if i >= n { i - n } else { i };
    if n >= 3 {
        [
            points[if seg == 0 { n - 1 } else { seg - 1 }],
            points[seg],
            points[wrap(seg + 1)],
            points[wrap(seg + 2)],
        ]
    } else {
        [
            points[(seg + n - 1) % n],
            points[seg],
            points[(seg + 1) % n],
            points[(seg + 2) % n],
        ]
    }
}

/// A segment's cubic `a·l³ + b·l² + c·l + d` as `[a, b, c, d]`: the basis
/// applied to its four control points once, so that a compiled scene
/// (`eval_program`) can keep it and evaluate with a few multiply-adds.
/// Four lanes wide (`Vec3A`): each lane rounds as the scalar sum would.
#[inline(always)]
pub(crate) fn segment_cubic(p: [Vec3; 4]) -> [Vec3A; 4] {
    let p = p.map(Vec3A::from);
    let row = |r: [f32; 4]| p[0] * r[0] + p[1] * r[1] + p[2] * r[2] + p[3] * r[3];
    [row(BASIS[0]), row(BASIS[1]), row(BASIS[2]), row(BASIS[3])]
}

/// Position and derivative of a segment's cubic at `l`, by Horner's rule.
#[inline(always)]
pub(crate) fn on_segment(c: &[Vec3A; 4], l: f32) -> (Vec3A, Vec3A) {
    let pos = ((c[0] * l + c[1]) * l + c[2]) * l + c[3];
    let der = (c[0] * (3.0 * l) + c[1] * 2.0) * l + c[2];
    (pos, der)
}

/// `count` points evenly spaced in parameter around the loop, for drawing it.
pub fn sample_loop(points: &[Vec3], count: usize) -> Vec<Vec3> {
    (0..count)
        .map(|i| catmull_rom(points, i as f32 / count as f32).0)
        .collect()
}

/// A rotation by `angle_deg` about `axis` (normalised here; a zero axis,
/// which the loader rejects, gives the identity). Multiples of 90° get exact
/// zeros and ones, so `rotate angle="-90"` leaves no 6e-9 residue in the
/// matrix that `inspect` prints.
#[inline]
pub fn rotation(angle_deg: f32, axis: Vec3) -> Mat4 {
    if !angle_deg.is_finite() {
        return Mat4::IDENTITY;
    }
    rotation_by(sin_cos_deg(angle_deg), axis)
}

/// A timed rotation's matrix at `t`: 360° every `period` seconds about
/// `axis`, as [`rotation`] of [`timed_angle_deg`] but with the sine and
/// cosine taken from the turn's fraction directly ([`sin_cos_turns`]),
/// which runs per timed rotation per frame.
#[inline]
pub fn timed_rotation(t: f32, period: f32, axis: Vec3) -> Mat4 {
    timed_rotation_at(t, loop_rate(period), axis)
}

/// [`timed_rotation`] at `rate` turns per second ([`loop_rate`]).
#[inline(always)]
pub(crate) fn timed_rotation_at(t: f32, rate: f64, axis: Vec3) -> Mat4 {
    rotation_by(sin_cos_turns(loop_fraction_at(t, rate)), axis)
}

/// The rotation with sine `s` and cosine `c` about `axis`.
#[inline(always)]
fn rotation_by((s, c): (f32, f32), axis: Vec3) -> Mat4 {
    // An axis of exactly unit length (the usual `x="0" y="1" z="0"`) is
    // its own normalisation: skip the square root and division.
    let a = if axis.length_squared() == 1.0 {
        axis
    } else {
        match axis.try_normalize() {
            Some(a) => a,
            None => return Mat4::IDENTITY,
        }
    };
    let t = 1.0 - c;
    let col = |x: f32, y: f32, z: f32| Vec4::new(x, y, z, 0.0);
    Mat4::from_cols(
        col(
            t * a.x * a.x + c,
            t * a.x * a.y + s * a.z,
            t * a.x * a.z - s * a.y,
        ),
        col(
            t * a.x * a.y - s * a.z,
            t * a.y * a.y + c,
            t * a.y * a.z + s * a.x,
        ),
        col(
            t * a.x * a.z + s * a.y,
            t * a.y * a.z - s * a.x,
            t * a.z * a.z + c,
        ),
        Vec4::W,
    )
}

/// Sine and cosine of an angle in degrees, exact at multiples of 90°.
fn sin_cos_deg(deg: f32) -> (f32, f32) {
    let d = f64::from(deg);
    let d = if (0.0..360.0).contains(&d) {
        d
    } else {
        d.rem_euclid(360.0)
    };
    match d {
        0.0 => (0.0, 1.0),
        90.0 => (1.0, 0.0),
        180.0 => (0.0, -1.0),
        270.0 => (-1.0, 0.0),
        _ => (d.to_radians() as f32).sin_cos(),
    }
}

/// Sine and cosine of `u` whole turns (2πu radians), correctly rounded
/// but for rare last-bit ties, and exact at quarter turns.
///
/// A timed rotation knows its angle as a fraction of a turn, so the
/// reduction that a library `sinf` does for angles beyond π/4 (most of a
/// turn, and most of its cost) is exact here: the nearest quarter turn is
/// split off in f64, leaving at most an eighth of a turn, where short
/// Taylor series in f64 are accurate far beyond f32.
pub fn sin_cos_turns(u: f32) -> (f32, f32) {
    if !u.is_finite() {
        return (0.0, 1.0);
    }
    let q = f64::from(u) * 4.0;
    let k = floor_f64(q + 0.5);
    // |r| ≤ 1/2, exact (q and k are close); y within ±π/4.
    let r = q - k;
    let y = r * std::f64::consts::FRAC_PI_2;
    let y2 = y * y;
    // Remainders below y^11/11! and y^12/12! (2e-9 and 1e-10 at π/4).
    let sin =
        y * (1.0 + y2 * (-1.0 / 6.0 + y2 * (1.0 / 120.0 + y2 * (-1.0 / 5040.0 + y2 / 362_880.0))));
    let cos = 1.0
        + y2 * (-0.5
            + y2 * (1.0 / 24.0 + y2 * (-1.0 / 720.0 + y2 * (1.0 / 40_320.0 - y2 / 3_628_800.0))));
    let (s, c) = (sin as f32, cos as f32);
    // Adding 0 turns a -0 into +0, so quarter turns give clean zeros.
    match (k as i64).rem_euclid(4) {
        0 => (s + 0.0, c + 0.0),
        1 => (c + 0.0, -s + 0.0),
        2 => (-s + 0.0, -c + 0.0),
        _ => (-c + 0.0, s + 0.0),
    }
}

/// The up vectors of one aligned loop, carried at fixed steps (see the
/// module documentation). Each entry is an orthonormal pair (X, Y).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct UpTable {
    /// Four lanes wide, so a lookup blends and orthonormalises in SIMD.
    frames: Vec<(Vec3A, Vec3A)>,
}

/// Steps per curve segment when carrying the up vector.
const STEPS_PER_SEGMENT: usize = 64;
/// Upper bound on a table's length, so a curve of many points stays cheap.
const MAX_STEPS: usize = 16_384;

impl UpTable {
    /// Carries the up vector once around the loop through `points`.
    pub fn build(points: &[Vec3]) -> UpTable {
        let n = points.len().max(1);
        let steps = (n * STEPS_PER_SEGMENT).clamp(STEPS_PER_SEGMENT, MAX_STEPS);
        let tangents = carried_tangents(points, steps);
        let seed = Vec3::Y;
        let x0 = tangents[0];
        let y0 = perpendicular_up(x0, seed);
        let mut frames = Vec::with_capacity(steps);
        frames.push((x0, y0));
        let mut prev = y0;
        for &x in &tangents[1..] {
            let y = carry(x, prev);
            frames.push((x, y));
            prev = y;
        }
        // One more step back to the start measures the twist of the loop.
        let end = carry(x0, prev);
        let twist = x0.dot(y0.cross(end)).atan2(y0.dot(end));
        let frames = frames
            .into_iter()
            .enumerate()
            .map(|(k, (x, y))| {
                let undo = -twist * k as f32 / steps as f32;
                let y = (Quat::from_axis_angle(x, undo) * y).normalize_or(y);
                (Vec3A::from(x), Vec3A::from(y))
            })
            .collect();
        UpTable { frames }
    }

    /// The table of an aligned curve: carried ([`UpTable::build`]) or, for
    /// the 2021 dialect, fixed ([`UpTable::fixed`]).
    pub fn for_curve(points: &[Vec3], fixed_up: bool) -> UpTable {
        if fixed_up {
            UpTable::fixed(points)
        } else {
            UpTable::build(points)
        }
    }

    /// The 2021 engine's frame, made afresh each frame from the fixed up
    /// vector: `Z = X × (0, 1, 0)`, `Y = Z × X`. Every step keeps up = +Y,
    /// so [`UpTable::frame_at`]'s orthonormalisation against the exact
    /// tangent gives that product (normalised) at any `u`; where the tangent
    /// is vertical it falls back to [`carry`]'s fixed perpendicular, where
    /// the 2021 engine produced a degenerate matrix.
    pub fn fixed(points: &[Vec3]) -> UpTable {
        let n = points.len().max(1);
        let steps = (n * STEPS_PER_SEGMENT).clamp(STEPS_PER_SEGMENT, MAX_STEPS);
        let frames = carried_tangents(points, steps)
            .into_iter()
            .map(|x| (Vec3A::from(x), Vec3A::Y))
            .collect();
        UpTable { frames }
    }

    /// The frame (X, Y) at loop fraction `u`, with X replaced by the exact
    /// unit `tangent` when there is one; four lanes wide (each lane rounds
    /// as scalar code would).
    #[inline]
    pub fn frame_at(&self, u: f32, tangent: Vec3A) -> (Vec3A, Vec3A) {
        let len = self.frames.len();
        if len == 0 {
            let x = tangent.try_normalize().unwrap_or(Vec3A::X);
            return (x, perpendicular_up(x.into(), Vec3::Y).into());
        }
        let f = u.clamp(0.0, 1.0) * len as f32;
        // Not negative (NaN casts to 0), so the cast is the floor.
        let k = (f as usize).min(len - 1);
        let w = f - k as f32;
        let (xa, ya) = self.frames[k];
        let (xb, yb) = self.frames[if k + 1 == len { 0 } else { k + 1 }];
        let x = tangent
            .try_normalize()
            .or_else(|| xa.lerp(xb, w).try_normalize())
            .unwrap_or(xa);
        let blend = ya.lerp(yb, w);
        // Fast path: `carry(x, y)` for unit x is `y` with its x component
        // removed, normalised; one square root instead of three.
        let g = blend - x * x.dot(blend);
        let len2 = g.length_squared();
        if len2 > 1e-12 && len2.is_finite() {
            return (x, g * len2.sqrt().recip());
        }
        let y = blend.try_normalize().unwrap_or(ya);
        (x, carry(x.into(), y.into()).into())
    }
}

/// Unit tangents at `steps` even loop fractions. Where the derivative
/// vanishes (coincident points, a cusp) the previous tangent carries on, so
/// the frame holds still rather than spinning.
fn carried_tangents(points: &[Vec3], steps: usize) -> Vec<Vec3> {
    let raw: Vec<Option<Vec3>> = (0..steps)
        .map(|k| {
            catmull_rom(points, k as f32 / steps as f32)
                .1
                .try_normalize()
        })
        .collect();
    let first = raw.iter().flatten().next().copied().unwrap_or(Vec3::X);
    // Fill gaps from the last known tangent, wrapping round so the start too
    // gets the tangent that precedes it.
    let mut last = raw.iter().rev().flatten().next().copied().unwrap_or(first);
    raw.iter()
        .map(|t| {
            if let Some(t) = t {
                last = *t;
            }
            last
        })
        .collect()
}

/// The course's step: `Z = X × Yprev`, `Y = Z × X`, normalised. When X and
/// Yprev are parallel the step has no answer; a fixed perpendicular keeps it
/// deterministic.
pub fn carry(x: Vec3, y_prev: Vec3) -> Vec3 {
    match x.cross(y_prev).try_normalize() {
        Some(z) => z.cross(x).normalize_or(Vec3::Y),
        None => perpendicular_up(x, if x.y.abs() < 0.9 { Vec3::Y } else { Vec3::Z }),
    }
}

/// `seed` made perpendicular to unit `x` (or another axis if it is parallel).
fn perpendicular_up(x: Vec3, seed: Vec3) -> Vec3 {
    for s in [seed, Vec3::Z, Vec3::X] {
        if let Some(z) = x.cross(s).try_normalize() {
            return z.cross(x).normalize_or(Vec3::Y);
        }
    }
    Vec3::Y
}

/// The matrix placing a model at `pos` with its X axis along `x` and Y along
/// `y` (both unit and perpendicular): the course's `glMultMatrixf(X, Y, Z, p)`.
#[inline(always)]
pub fn aligned_matrix(pos: Vec3A, x: Vec3A, y: Vec3A) -> Mat4 {
    let z = x.cross(y);
    Mat4::from_cols(x.extend(0.0), y.extend(0.0), z.extend(0.0), pos.extend(1.0))
}

/// The up tables of every aligned curve of a scene, indexed by node (a
/// plain vector, so evaluating an instance never hashes), each with the
/// index of its transform in that node. Curves with the same control points
/// (a generated grid of identical loops) share one table, which keeps a
/// 100,000-instance scene's tables small and in cache.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AnimationTables {
    /// Node `i`'s entries are `entries[starts[i]..starts[i + 1]]`: one flat
    /// array rather than a small allocation per node, so looking a table up
    /// touches two adjacent cache lines, not scattered heap blocks.
    starts: Vec<u32>,
    /// (transform index, index into `tables`).
    entries: Vec<(u32, u32)>,
    tables: Vec<UpTable>,
}

impl AnimationTables {
    /// Builds a table for every aligned Catmull-Rom transform in `nodes`.
    pub fn build(nodes: &[Node]) -> AnimationTables {
        let mut tables = Vec::new();
        let mut seen: HashMap<(Vec<[u32; 3]>, bool), u32> = HashMap::new();
        let mut starts = Vec::with_capacity(nodes.len() + 1);
        let mut entries = Vec::new();
        for node in nodes {
            starts.push(entries.len() as u32);
            for (j, tr) in node.transforms.iter().enumerate() {
                let Transform::CatmullRom {
                    points,
                    align: true,
                    fixed_up,
                    ..
                } = tr
                else {
                    continue;
                };
                // Exact bits: only identical curves share a table.
                let key: Vec<[u32; 3]> = points
                    .iter()
                    .map(|p| p.to_array().map(f32::to_bits))
                    .collect();
                let slot = *seen.entry((key, *fixed_up)).or_insert_with(|| {
                    tables.push(UpTable::for_curve(points, *fixed_up));
                    (tables.len() - 1) as u32
                });
                entries.push((j as u32, slot));
            }
        }
        starts.push(entries.len() as u32);
        if entries.is_empty() {
            // No aligned curve: nothing to look up, and no 4 bytes a node.
            starts = Vec::new();
        }
        AnimationTables {
            starts,
            entries,
            tables,
        }
    }

    /// The table of transform `index` of `node`, if one was built.
    pub fn get(&self, node: NodeId, index: u32) -> Option<&UpTable> {
        let i = node.0 as usize;
        let (&start, &end) = (self.starts.get(i)?, self.starts.get(i + 1)?);
        let &(_, slot) = self
            .entries
            .get(start as usize..end as usize)?
            .iter()
            .find(|(j, _)| *j == index)?;
        self.tables.get(slot as usize)
    }
}

#[cfg(test)]
#[path = "animation_tests.rs"]
mod tests;

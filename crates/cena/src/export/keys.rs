//! Keyframes for animated transforms, for glTF's LINEAR samplers.
//!
//! - A timed rotation is a constant angular speed, which slerp between keys
//!   reproduces exactly; keys every 45° keep each step far below the 180°
//!   beyond which a quaternion slerp would take the short way round.
//! - A Catmull-Rom path is sampled at even steps of its parameter (cena
//!   moves along it at uniform parameter speed), doubling the steps until
//!   the straight pieces between keys stay within [`PATH_TOLERANCE`] of the
//!   curve's size at any time in between.
//! - `align` adds the aligned frame's rotation at the same keys.

use cena_scene::animation::{self, UpTable};
use glam::{Mat3, Quat, Vec3};

/// Keys per full turn of a timed rotation.
pub const SPIN_KEYS: usize = 8;
/// How far the sampled path may stray from the curve, as a fraction of the
/// diagonal of the curve's bounding box. Half the 0.1% the format promises,
/// so rounding in a viewer's interpolation still leaves it inside.
pub const PATH_TOLERANCE: f32 = 0.0005;
/// Most keys per curve segment; reached only by pathological curves.
const MAX_KEYS_PER_SEGMENT: usize = 4096;

/// Times and rotations of one full turn, the last key at `period`.
pub fn spin_keys(period: f32, axis: Vec3) -> (Vec<f32>, Vec<Quat>) {
    let axis = axis.try_normalize().unwrap_or(Vec3::Y);
    (0..=SPIN_KEYS)
        .map(|k| {
            let f = k as f32 / SPIN_KEYS as f32;
            (
                period * f,
                Quat::from_axis_angle(axis, std::f32::consts::TAU * f),
            )
        })
        .unzip()
}

/// A sampled Catmull-Rom loop: key times, positions, and (with align) the
/// aligned frame's rotation at each key.
#[derive(Debug, Clone, PartialEq)]
pub struct PathKeys {
    pub times: Vec<f32>,
    pub positions: Vec<Vec3>,
    pub rotations: Option<Vec<Quat>>,
}

/// Samples the loop through `points` (once every `period` seconds) finely
/// enough for [`PATH_TOLERANCE`]. `table` is the up-vector table of an
/// aligned curve (built here when the scene has none).
pub fn path_keys(points: &[Vec3], period: f32, align: bool, table: Option<&UpTable>) -> PathKeys {
    let per_segment = keys_per_segment(points);
    let count = points.len().max(1) * per_segment;
    let built;
    let table = match (align, table) {
        (true, None) => {
            built = UpTable::build(points);
            Some(&built)
        }
        (true, Some(t)) => Some(t),
        (false, _) => None,
    };
    let mut times = Vec::with_capacity(count + 1);
    let mut positions = Vec::with_capacity(count + 1);
    let mut rotations = table.map(|_| Vec::with_capacity(count + 1));
    for k in 0..=count {
        // The last key repeats the first so the loop closes exactly.
        let u = if k == count {
            0.0
        } else {
            k as f32 / count as f32
        };
        let (pos, der) = animation::catmull_rom(points, u);
        times.push(period * k as f32 / count as f32);
        positions.push(pos);
        if let (Some(rots), Some(table)) = (rotations.as_mut(), table) {
            let (x, y) = table.frame_at(u, der.into());
            let (x, y) = (Vec3::from(x), Vec3::from(y));
            let q = Quat::from_mat3(&Mat3::from_cols(x, y, x.cross(y))).normalize();
            rots.push(continue_sign(rots.last().copied(), q));
        }
    }
    PathKeys {
        times,
        positions,
        rotations,
    }
}

/// `q` or `-q`, whichever is nearer `prev`, so LINEAR slerp between the two
/// keys takes the short way.
fn continue_sign(prev: Option<Quat>, q: Quat) -> Quat {
    match prev {
        Some(p) if p.dot(q) < 0.0 => -q,
        _ => q,
    }
}

/// The diagonal of the bounding box of the curve (sampled densely).
pub fn curve_size(points: &[Vec3]) -> f32 {
    let samples = animation::sample_loop(points, 64 * points.len().max(1));
    let lo = samples.iter().fold(Vec3::splat(f32::MAX), |a, &p| a.min(p));
    let hi = samples.iter().fold(Vec3::splat(f32::MIN), |a, &p| a.max(p));
    if samples.is_empty() {
        0.0
    } else {
        (hi - lo).length()
    }
}

/// The largest distance between the curve and the straight pieces joining
/// `per_segment` even samples of each segment, probed between every pair.
pub fn sampling_error(points: &[Vec3], per_segment: usize) -> f32 {
    let count = points.len().max(1) * per_segment;
    let at = |u: f32| animation::catmull_rom(points, u).0;
    let mut worst = 0.0f32;
    for k in 0..count {
        let (u0, u1) = (k as f32 / count as f32, (k + 1) as f32 / count as f32);
        let (a, b) = (at(u0), at(u1 % 1.0));
        for probe in [0.25f32, 0.5, 0.75] {
            let exact = at(u0 + (u1 - u0) * probe);
            worst = worst.max((a.lerp(b, probe) - exact).length());
        }
    }
    worst
}

/// The fewest keys per segment (a power of two, at least 4) meeting the
/// tolerance.
fn keys_per_segment(points: &[Vec3]) -> usize {
    let allowed = PATH_TOLERANCE * curve_size(points);
    let mut n = 4;
    while n < MAX_KEYS_PER_SEGMENT && sampling_error(points, n) > allowed {
        n *= 2;
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spin_keys_turn_at_most_45_degrees_per_step_and_close_the_loop() {
        let (t, q) = spin_keys(4.0, Vec3::new(0.0, 2.0, 0.0));
        assert_eq!(t.first(), Some(&0.0));
        assert_eq!(t.last(), Some(&4.0));
        for w in q.windows(2) {
            let step = w[0].angle_between(w[1]).to_degrees();
            assert!((step - 45.0).abs() < 1e-3, "step {step}°");
            assert!(w[0].dot(w[1]) > 0.0, "slerp would take the long way");
        }
        let back = q[SPIN_KEYS] * Vec3::X;
        assert!(back.abs_diff_eq(Vec3::X, 1e-5), "{back}");
    }

    #[test]
    fn path_keys_close_the_loop_and_meet_the_tolerance() {
        let pts = vec![
            Vec3::new(0.0, 0.0, 4.0),
            Vec3::new(4.0, 1.0, 0.0),
            Vec3::new(0.0, 0.0, -4.0),
            Vec3::new(-4.0, -1.0, 0.0),
        ];
        let keys = path_keys(&pts, 10.0, true, None);
        assert_eq!(keys.positions.first(), keys.positions.last());
        assert_eq!(keys.times.last(), Some(&10.0));
        let per = (keys.times.len() - 1) / pts.len();
        assert!(sampling_error(&pts, per) <= PATH_TOLERANCE * curve_size(&pts));
        let rots = keys.rotations.expect("aligned");
        assert_eq!(rots.len(), keys.times.len());
        assert!(rots.windows(2).all(|w| w[0].dot(w[1]) > 0.99));
    }
}

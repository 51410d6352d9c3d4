//! Load-time limits on Catmull-Rom curves, so that evaluating them stays
//! finite. Every number in a scene is finite, but a curve through points
//! near the f32 limit (`x="3e38"`) has cubic coefficients several times
//! larger, which overflow to infinity and make every later frame NaN. We
//! refuse such curves when the scene loads, where we can say which element
//! is at fault, rather than drawing nothing later.

use glam::{Vec3, Vec3A};

use crate::animation::{segment_cubic, segment_points};

/// Why the closed loop through `points` (at least one) cannot be evaluated
/// in f32, or `None` when it can. Checks what evaluation computes: each
/// segment's cubic coefficients, and bounds on the position and derivative
/// that Horner's rule reaches for a parameter in [0, 1], with a factor of
/// two to spare for rounding. An aligned loop also needs the derivative's
/// squared length, to normalise it into the model's X axis.
pub(crate) fn curve_problem(points: &[Vec3], align: bool) -> Option<String> {
    if points.is_empty() {
        return None;
    }
    for seg in 0..points.len() {
        let c = segment_cubic(segment_points(points, seg));
        let coefficients_finite = c.iter().all(|v| v.is_finite());
        let position = (c[0].abs() + c[1].abs() + c[2].abs() + c[3].abs()) * 2.0;
        let derivative = (c[0].abs() * 3.0 + c[1].abs() * 2.0 + c[2].abs()) * 2.0;
        if !(coefficients_finite && position.is_finite() && derivative.is_finite()) {
            return Some(too_large("1e36", ""));
        }
        if align && !Vec3A::length_squared(derivative).is_finite() {
            return Some(too_large(
                "1e17",
                " with align, whose frame needs the square of the curve's speed",
            ));
        }
    }
    None
}

fn too_large(limit: &str, why: &str) -> String {
    format!(
        "the points of this <translate> are too large for its curve to be computed in 32-bit \
         floats{why} (expected coordinates below about {limit})"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn alternating(x: f32) -> Vec<Vec3> {
        [x, -x, x, -x].map(|x| Vec3::new(x, 0.0, 0.0)).to_vec()
    }

    #[test]
    fn ordinary_and_large_but_safe_curves_pass() {
        assert_eq!(curve_problem(&alternating(4.0), true), None);
        assert_eq!(curve_problem(&alternating(1e36), false), None);
        assert_eq!(curve_problem(&alternating(1e17), true), None);
        assert_eq!(
            curve_problem(&[Vec3::splat(1e38); 4], false),
            None,
            "a still point"
        );
    }

    #[test]
    fn curves_that_overflow_are_refused() {
        let p = curve_problem(&alternating(3e38), false).expect("refused");
        assert!(p.contains("too large") && p.contains("1e36"), "{p}");
        assert!(curve_problem(&alternating(1e37), false).is_some());
        let p = curve_problem(&alternating(1e19), true).expect("refused with align");
        assert!(p.contains("align") && p.contains("1e17"), "{p}");
        assert_eq!(curve_problem(&alternating(1e19), false), None);
    }

    /// What the check lets through evaluates to finite positions and
    /// derivatives everywhere on the loop; just past it, it would not.
    #[test]
    fn the_limit_matches_evaluation() {
        for x in [1e36f32, 6e36, 2e37, 1e38, 3e38] {
            let points = alternating(x);
            let finite = (0..=400).all(|k| {
                let (p, d) = crate::animation::catmull_rom(&points, k as f32 / 401.0);
                p.is_finite() && d.is_finite()
            });
            if curve_problem(&points, false).is_none() {
                assert!(finite, "{x} passed the check but evaluates to non-finite");
            }
        }
        assert!(curve_problem(&alternating(3e38), false).is_some());
    }
}

//! Finding the moment an animated scene's screenshot was taken.
//!
//! A screenshot of an animation shows one unknown moment (test 3_1's was
//! taken about 27 s in), so rendering at time 0 compares two different
//! frames. For a scene with timed transforms the run therefore searches one
//! whole period of the animation for the time whose render fits the
//! screenshot best, with the test's own metric. It is the same rule for
//! every scene, and it tests the animation too: if no time fits, the
//! curves, the alignment or the timing are wrong.

use cena_scene::{Scene, Transform};

/// Periods are combined at this resolution (seconds).
const RESOLUTION: f64 = 0.01;
/// The search never spans more than this (seconds), so a scene whose
/// periods have no small common multiple still finishes.
const MAX_SPAN: f64 = 120.0;
/// The coarse pass samples at most this many times ...
const COARSE_SAMPLES: usize = 600;
/// ... and never more finely than this (seconds).
const MIN_COARSE_STEP: f64 = 0.05;
/// Candidates refined after the coarse pass.
const CANDIDATES: usize = 3;
/// Samples per refinement, spread over one coarse step either side.
const FINE_SAMPLES: usize = 20;

/// The time after which the whole scene repeats (the least common multiple
/// of its timed transforms' periods, capped), or `None` for a still scene.
pub fn animation_period(scene: &Scene) -> Option<f64> {
    let mut lcm: Option<u64> = None;
    for node in &scene.nodes {
        for t in &node.transforms {
            let period = match t {
                Transform::RotateTimed { period, .. } | Transform::CatmullRom { period, .. } => {
                    f64::from(*period)
                }
                _ => continue,
            };
            if !(period.is_finite() && period > 0.0) {
                continue;
            }
            let ticks = ((period / RESOLUTION).round() as u64).max(1);
            lcm = Some(match lcm {
                None => ticks,
                Some(l) => (l / gcd(l, ticks)).saturating_mul(ticks),
            });
        }
    }
    lcm.map(|l| (l as f64 * RESOLUTION).min(MAX_SPAN))
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// The time in `[0, period)` where `quality` (higher is better) peaks: a
/// coarse scan, then a fine scan around the best few coarse samples.
/// Errors from `quality` stop the search.
pub fn fit_time<E>(
    period: f64,
    mut quality: impl FnMut(f64) -> Result<f64, E>,
) -> Result<(f64, f64), E> {
    let steps = ((period / MIN_COARSE_STEP).ceil() as usize).clamp(1, COARSE_SAMPLES);
    let step = period / steps as f64;
    let mut coarse = Vec::with_capacity(steps);
    for i in 0..steps {
        let t = i as f64 * step;
        coarse.push((t, quality(t)?));
    }
    coarse.sort_by(|a, b| b.1.total_cmp(&a.1));
    let mut picked: Vec<f64> = Vec::new();
    for &(t, _) in &coarse {
        if picked.len() == CANDIDATES {
            break;
        }
        if picked
            .iter()
            .all(|p| circular_distance(*p, t, period) > 2.0 * step)
        {
            picked.push(t);
        }
    }
    let mut best = coarse[0];
    for centre in picked {
        for k in 0..=2 * FINE_SAMPLES {
            let offset = (k as f64 / FINE_SAMPLES as f64 - 1.0) * step;
            let t = (centre + offset).rem_euclid(period);
            let q = quality(t)?;
            if q > best.1 {
                best = (t, q);
            }
        }
    }
    Ok(best)
}

fn circular_distance(a: f64, b: f64, period: f64) -> f64 {
    let d = (a - b).rem_euclid(period);
    d.min(period - d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_narrow_peak_is_found_precisely() {
        // A sharp true peak at 26.85 and a broader decoy at 10.
        let q = |t: f64| -> Result<f64, ()> {
            let peak = (-((t - 26.85) / 0.03).powi(2)).exp();
            let decoy = 0.6 * (-((t - 10.0) / 2.0).powi(2)).exp();
            Ok(peak.max(decoy))
        };
        let (t, best) = fit_time(30.0, q).unwrap();
        assert!((t - 26.85).abs() < 0.005, "found {t}");
        assert!(best > 0.95);
    }

    #[test]
    fn errors_stop_the_search() {
        let mut calls = 0;
        let r = fit_time(1.0, |_| {
            calls += 1;
            if calls == 3 { Err("gpu lost") } else { Ok(0.0) }
        });
        assert_eq!(r, Err("gpu lost"));
        assert_eq!(calls, 3);
    }

    #[test]
    fn periods_combine_by_least_common_multiple() {
        let xml = r#"<world><group><transform><rotate time="3" x="0" y="1" z="0"/></transform>
            <group><transform><translate time="10" align="true">
              <point x="0" y="0" z="4"/><point x="4" y="0" z="0"/>
              <point x="0" y="0" z="-4"/><point x="-4" y="10" z="0"/>
            </translate></transform></group></group></world>"#;
        let opts = cena_scene::LoadOptions { check_files: false };
        let scene = cena_scene::load_str_with(xml, "t.xml".as_ref(), &opts).unwrap();
        let p = animation_period(&scene).unwrap();
        assert!((p - 30.0).abs() < 1e-9, "{p}");
        let still = cena_scene::load_str_with(
            "<world><group><transform><rotate angle=\"3\" x=\"0\" y=\"1\" z=\"0\"/>\
             </transform></group></world>",
            "s.xml".as_ref(),
            &opts,
        )
        .unwrap();
        assert_eq!(animation_period(&still), None);
    }
}

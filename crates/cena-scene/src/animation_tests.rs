//! Animation math against values worked out by hand.

use super::*;

/// The four points of test_3_1's loop.
fn loop_3_1() -> Vec<Vec3> {
    vec![
        Vec3::new(0.0, 0.0, 4.0),
        Vec3::new(4.0, 0.0, 0.0),
        Vec3::new(0.0, 0.0, -4.0),
        Vec3::new(-4.0, 10.0, 0.0),
    ]
}

fn near(a: Vec3, b: Vec3) -> bool {
    (a - b).length() < 1e-5
}

#[test]
fn catmull_rom_at_control_points() {
    let p = loop_3_1();
    // At u = k/4 the curve passes P_k; the derivative is (P_{k+1} - P_{k-1}) / 2.
    for k in 0..4 {
        let (pos, der) = catmull_rom(&p, k as f32 / 4.0);
        let want = (p[(k + 1) % 4] - p[(k + 3) % 4]) * 0.5;
        assert!(near(pos, p[k]), "P{k}: {pos} vs {}", p[k]);
        assert!(near(der, want), "P{k}' : {der} vs {want}");
    }
    // By hand: P0' = ((4,0,0) - (-4,10,0)) / 2 = (4, -5, 0).
    assert!(near(catmull_rom(&p, 0.0).1, Vec3::new(4.0, -5.0, 0.0)));
}

#[test]
fn catmull_rom_mid_segment_by_hand() {
    let p = loop_3_1();
    // u = 1/8: segment 0 at s = 1/2. Weights of P3, P0, P1, P2 from the
    // basis: -1/16, 9/16, 9/16, -1/16.
    // pos = -(−4,10,0)/16 + 9(0,0,4)/16 + 9(4,0,0)/16 − (0,0,−4)/16 = (2.5, −0.625, 2.5).
    let (pos, der) = catmull_rom(&p, 0.125);
    assert!(near(pos, Vec3::new(2.5, -0.625, 2.5)), "{pos}");
    // The derivative in closed form:
    // d = 0.5(P1 − P3) + s(2P3 − 5P0 + 4P1 − P2) + 1.5s²(−P3 + 3P0 − 3P1 + P2).
    let s = 0.5;
    let (p3, p0, p1, p2) = (p[3], p[0], p[1], p[2]);
    let closed = 0.5 * (p1 - p3)
        + s * (2.0 * p3 - 5.0 * p0 + 4.0 * p1 - p2)
        + 1.5 * s * s * (-p3 + 3.0 * p0 - 3.0 * p1 + p2);
    assert!(near(der, closed), "{der} vs {closed}");
    // By hand: (4, −5, 0) + (4, 10, −8) + (−3, −3.75, 3) = (5, 1.25, −5).
    assert!(near(der, Vec3::new(5.0, 1.25, -5.0)), "{der}");
    // u = 0.625: segment 2 (P2 → P3) at s = 1/2, neighbours P1 and P0.
    let (pos, _) = catmull_rom(&p, 0.625);
    let want = (-p[1] + 9.0 * p[2] + 9.0 * p[3] - p[0]) / 16.0;
    assert!(near(pos, want), "{pos} vs {want}");
}

#[test]
fn derivative_matches_finite_difference() {
    let p = loop_3_1();
    for i in 1..40 {
        let u = i as f32 / 41.0;
        let h = 1e-3;
        let (a, _) = catmull_rom(&p, u - h);
        let (b, _) = catmull_rom(&p, u + h);
        // d/du = 4 × d/ds for four segments.
        let fd = (b - a) / (2.0 * h) / 4.0;
        let (_, d) = catmull_rom(&p, u);
        assert!((fd - d).length() < 2e-2, "u={u}: {fd} vs {d}");
    }
}

#[test]
fn loop_fraction_and_timed_angle() {
    assert_eq!(loop_fraction(2.5, 10.0), 0.25);
    assert_eq!(loop_fraction(12.5, 10.0), 0.25);
    assert_eq!(loop_fraction(-2.5, 10.0), 0.75);
    assert_eq!(timed_angle_deg(0.75, 3.0), 90.0);
    assert_eq!(timed_angle_deg(3.0, 3.0), 0.0);
    assert_eq!(timed_angle_deg(1.5, 3.0), 180.0);
    // Degenerate periods do not move and give no NaN.
    for p in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        assert_eq!(loop_fraction(5.0, p), 0.0);
    }
    assert_eq!(loop_fraction(f32::NAN, 3.0), 0.0);
    // 999 999 s is a whole number of 3 s turns; f32 still resolves 0.75 there.
    let f = loop_fraction(999_999.75, 3.0);
    assert!((f - 0.25).abs() < 0.03, "{f}");
}

#[test]
fn rotation_matches_the_right_hand_rule() {
    let r = rotation(90.0, Vec3::new(0.0, 2.0, 0.0));
    assert!(near(
        r.transform_vector3(Vec3::X),
        Vec3::new(0.0, 0.0, -1.0)
    ));
    assert_eq!(rotation(45.0, Vec3::ZERO), Mat4::IDENTITY);
    let exact = rotation(-90.0, Vec3::X);
    assert_eq!(exact.transform_vector3(Vec3::Y), Vec3::new(0.0, 0.0, -1.0));
    let q = Mat4::from_quat(Quat::from_axis_angle(
        Vec3::new(1.0, 2.0, 3.0).normalize(),
        0.7,
    ));
    assert!(rotation(0.7f32.to_degrees(), Vec3::new(1.0, 2.0, 3.0)).abs_diff_eq(q, 1e-6));
}

/// Samples the aligned frame densely over one loop.
fn frames(points: &[Vec3]) -> Vec<(Vec3, Vec3)> {
    let table = UpTable::build(points);
    (0..=2000)
        .map(|i| {
            let u = (i as f32 / 2000.0).min(0.999_999);
            let (_, d) = catmull_rom(points, u);
            let (x, y) = table.frame_at(u, d.into());
            (x.into(), y.into())
        })
        .collect()
}

fn assert_smooth_orthonormal(points: &[Vec3]) {
    let f = frames(points);
    for (i, (x, y)) in f.iter().enumerate() {
        assert!(
            (x.length() - 1.0).abs() < 1e-4 && (y.length() - 1.0).abs() < 1e-4,
            "sample {i}"
        );
        assert!(x.dot(*y).abs() < 1e-4, "sample {i}: X·Y = {}", x.dot(*y));
    }
    for (i, w) in f.windows(2).enumerate() {
        assert!(
            w[0].1.dot(w[1].1) > 0.95,
            "up flips between samples {i} and {}",
            i + 1
        );
    }
    // Closed: the end of the loop meets its start.
    let (first, last) = (f[0].1, f[f.len() - 1].1);
    assert!(
        first.dot(last) > 0.99,
        "the loop does not close: {first} vs {last}"
    );
}

#[test]
fn aligned_frame_is_continuous_over_test_3_1() {
    assert_smooth_orthonormal(&loop_3_1());
    // At t = 0 the carried up starts from (0, 1, 0) made perpendicular to X.
    let p = loop_3_1();
    let (x, y) = UpTable::build(&p).frame_at(0.0, catmull_rom(&p, 0.0).1.into());
    let (x, y): (Vec3, Vec3) = (x.into(), y.into());
    let x_want = Vec3::new(4.0, -5.0, 0.0).normalize();
    assert!(near(x, x_want), "{x}");
    let y_want = (Vec3::Y - x_want * x_want.y).normalize();
    assert!(near(y, y_want), "{y} vs {y_want}");
}

#[test]
fn aligned_frame_survives_vertical_and_twisted_loops() {
    // A vertical circle: the tangent points straight up twice.
    let vertical: Vec<Vec3> = (0..8)
        .map(|i| {
            let a = i as f32 * std::f32::consts::TAU / 8.0;
            Vec3::new(a.cos(), a.sin(), 0.0) * 3.0
        })
        .collect();
    assert_smooth_orthonormal(&vertical);
    // A non-planar "saddle" loop, which twists the carried frame.
    let saddle: Vec<Vec3> = (0..8)
        .map(|i| {
            let a = i as f32 * std::f32::consts::TAU / 8.0;
            Vec3::new(a.cos() * 4.0, (2.0 * a).sin() * 3.0, a.sin() * 4.0)
        })
        .collect();
    assert_smooth_orthonormal(&saddle);
}

#[test]
fn coincident_points_give_a_finite_frame() {
    let same = vec![Vec3::ONE; 4];
    for (x, y) in frames(&same) {
        assert!(x.is_finite() && y.is_finite());
        assert!(x.dot(y).abs() < 1e-5);
    }
    let m = aligned_matrix(Vec3A::ONE, Vec3A::X, Vec3A::Y);
    assert_eq!(m.z_axis.truncate(), Vec3::Z);
}

#[test]
fn sine_and_cosine_of_turns_are_within_an_ulp_and_exact_at_quarters() {
    let ulp = |a: f32, b: f32| (a.to_bits() as i64 - b.to_bits() as i64).abs();
    for i in 0..=100_000 {
        let u = i as f32 / 100_000.0 - 0.25;
        let (s, c) = sin_cos_turns(u);
        let angle = f64::from(u) * std::f64::consts::TAU;
        let (ws, wc) = (angle.sin() as f32, angle.cos() as f32);
        // Near a zero an ulp of the result is tiny; compare absolutely there.
        for (got, want) in [(s, ws), (c, wc)] {
            assert!(
                ulp(got, want) <= 1 || (got - want).abs() < 1e-9,
                "u = {u}: {got} against {want}"
            );
        }
    }
    for (u, want) in [
        (0.0, (0.0, 1.0)),
        (0.25, (1.0, 0.0)),
        (0.5, (0.0, -1.0)),
        (0.75, (-1.0, 0.0)),
        (-0.25, (-1.0, 0.0)),
    ] {
        let got = sin_cos_turns(u);
        assert_eq!(got, want, "u = {u}");
        // Clean zeros: no -0 in a quarter-turn matrix.
        let minus_zero = (-0.0f32).to_bits();
        assert!(
            got.0.to_bits() != minus_zero && got.1.to_bits() != minus_zero,
            "u = {u}"
        );
    }
    assert_eq!(sin_cos_turns(f32::NAN), (0.0, 1.0));
}

#[test]
fn a_timed_rotation_is_the_rotation_by_its_angle() {
    let axis = Vec3::new(1.0, 2.0, -0.5);
    for t in [0.0, 0.4, 1.0, 2.9, 3.0, 1e5 + 0.3] {
        let got = timed_rotation(t, 3.0, axis);
        let want = rotation(timed_angle_deg(t, 3.0), axis);
        assert!(got.abs_diff_eq(want, 2e-6), "t = {t}: {got} against {want}");
    }
    assert_eq!(timed_rotation(1.0, -2.0, axis), Mat4::IDENTITY);
    assert_eq!(timed_rotation(1.0, 2.0, Vec3::ZERO), Mat4::IDENTITY);
}

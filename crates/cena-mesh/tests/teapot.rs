//! The course teapot: tessellation checked against an independent de
//! Casteljau evaluation, and the orientation checked from outside.

use cena_mesh::patch::{PatchSet, parse_patch_file, tessellate};

type P = [f64; 3];

fn lerp(a: P, b: P, t: f64) -> P {
    [0, 1, 2].map(|k| a[k] + (b[k] - a[k]) * t)
}

/// de Casteljau on 4 points: the point and the derivative.
fn casteljau(c: [P; 4], t: f64) -> (P, P) {
    let l1 = [
        lerp(c[0], c[1], t),
        lerp(c[1], c[2], t),
        lerp(c[2], c[3], t),
    ];
    let l2 = [lerp(l1[0], l1[1], t), lerp(l1[1], l1[2], t)];
    let d = [0, 1, 2].map(|k| 3.0 * (l2[1][k] - l2[0][k]));
    (lerp(l2[0], l2[1], t), d)
}

fn independent(set: &PatchSet, p: usize, u: f64, v: f64) -> (P, P, P) {
    let cp = set.control_points(p);
    let mut rows = [[0.0; 3]; 4];
    let mut drows = [[0.0; 3]; 4];
    for i in 0..4 {
        let (pt, d) = casteljau([cp[4 * i], cp[4 * i + 1], cp[4 * i + 2], cp[4 * i + 3]], u);
        rows[i] = pt;
        drows[i] = d;
    }
    let (pt, dv) = casteljau(rows, v);
    let (du, _) = casteljau(drows, v);
    (pt, du, dv)
}

fn cross(a: P, b: P) -> P {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[test]
fn teapot_at_10_matches_de_casteljau() {
    let Some(path) = cena_testkit::course_file("teapot.patch") else {
        return;
    };
    let set = parse_patch_file(&path).unwrap();
    assert_eq!((set.patches.len(), set.points.len()), (32, 290));
    let mesh = tessellate(&set, 10);
    assert_eq!(mesh.vertices.len(), 32 * 121);
    for (p, iu, iv) in [
        (0, 0, 0),
        (5, 3, 7),
        (13, 10, 10),
        (20, 5, 5),
        (27, 9, 1),
        (31, 4, 6),
    ] {
        let (u, v) = (iu as f64 / 10.0, iv as f64 / 10.0);
        let (pt, du, dv) = independent(&set, p, u, v);
        let vert = mesh.vertices[p * 121 + iv * 11 + iu];
        for k in 0..3 {
            assert!(
                (f64::from(vert.position[k]) - pt[k]).abs() < 1e-5,
                "patch {p} ({u},{v}): {:?} vs {pt:?}",
                vert.position
            );
        }
        assert_eq!(vert.uv, [u as f32, v as f32]);
        let n = cross(du, dv);
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if l > 1e-9 {
            for k in 0..3 {
                assert!(
                    (f64::from(vert.normal[k]) - n[k] / l).abs() < 1e-5,
                    "patch {p} ({u},{v}): normal {:?} vs {n:?}",
                    vert.normal
                );
            }
        }
    }
}

#[test]
fn teapot_normals_are_unit_and_point_outward() {
    let Some(path) = cena_testkit::course_file("teapot.patch") else {
        return;
    };
    let set = parse_patch_file(&path).unwrap();
    let mesh = tessellate(&set, 10);
    for (i, v) in mesh.vertices.iter().enumerate() {
        let l = v.normal.iter().map(|c| c * c).sum::<f32>().sqrt();
        assert!(
            (l - 1.0).abs() < 1e-5,
            "vertex {i} normal {:?} has length {l}",
            v.normal
        );
        // Body and rim at x≈0: the outside is away from the Z axis.
        let [x, y, z] = v.position;
        if x.abs() < 0.3 && y.abs() > 1.2 && z > 0.2 && z < 2.3 {
            assert!(
                v.normal[1] * y.signum() > 0.0,
                "vertex {i} at {:?} normal {:?} points in",
                v.position,
                v.normal
            );
        }
    }
    // The lid's tip and the bottom's centre, where rows collapse: straight
    // up and straight down, at every tessellation (rounding leaves a
    // derivative there that is tiny but not zero, which must not decide
    // the normal).
    for t in [3, 4, 5, 7, 10, 16, 20] {
        let mesh = tessellate(&set, t);
        let top_z = mesh
            .vertices
            .iter()
            .map(|v| v.position[2])
            .fold(f32::MIN, f32::max);
        let tips: Vec<_> = mesh
            .vertices
            .iter()
            .filter(|v| v.position[2] == top_z)
            .collect();
        assert!(tips.len() > 1, "t = {t}");
        for v in tips {
            assert!(
                v.normal[2] > 0.99,
                "t = {t}: lid tip at {:?} normal {:?}",
                v.position,
                v.normal
            );
        }
    }
    let bottom = mesh
        .vertices
        .iter()
        .filter(|v| {
            v.position[0].abs() < 1e-6 && v.position[1].abs() < 1e-6 && v.position[2].abs() < 1e-6
        })
        .collect::<Vec<_>>();
    assert!(!bottom.is_empty());
    for v in bottom {
        assert!(v.normal[2] < -0.999, "bottom centre normal {:?}", v.normal);
    }
    // Winding agrees with the normals: counter-clockwise from outside.
    let mut agree = 0;
    let mut total = 0;
    for t in mesh.triangles() {
        let p = t.map(|i| mesh.vertices[i as usize].position.map(f64::from));
        let f = cross(
            [0, 1, 2].map(|k| p[1][k] - p[0][k]),
            [0, 1, 2].map(|k| p[2][k] - p[0][k]),
        );
        if f.iter().map(|c| c * c).sum::<f64>() < 1e-14 {
            continue;
        }
        let n: f64 = t
            .iter()
            .map(|&i| {
                let n = mesh.vertices[i as usize].normal;
                (0..3).map(|k| f64::from(n[k]) * f[k]).sum::<f64>()
            })
            .sum();
        total += 1;
        agree += usize::from(n > 0.0);
    }
    assert_eq!(
        agree,
        total,
        "{} of {total} triangles wind against their normals",
        total - agree
    );
}

//! Property tests over random parameters for every primitive: the
//! invariants the renderer and the course screenshots rely on.

use cena_mesh::shape::UvLayout;
use cena_mesh::weld::{edge_report, weld_by_position};
use cena_mesh::{DEFAULT_VERTEX_LIMIT, Mesh, Primitives, Shape};
use proptest::prelude::*;

const LAYOUTS: [UvLayout; 2] = [UvLayout::Course, UvLayout::Project2021];

fn layout() -> impl Strategy<Value = UvLayout> {
    prop_oneof![Just(UvLayout::Course), Just(UvLayout::Project2021)]
}

fn build(s: Shape, layout: UvLayout) -> Mesh {
    s.build_with(layout, Some(DEFAULT_VERTEX_LIMIT)).unwrap()
}

type V3 = [f64; 3];

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn f(p: [f32; 3]) -> V3 {
    p.map(f64::from)
}

/// Checks that hold for every primitive; `inside` gives, for a point on the
/// surface, a point just inside it (None for open surfaces).
fn check(
    mesh: &Mesh,
    triangles: usize,
    strips: usize,
    inside: Option<&dyn Fn(V3) -> V3>,
) -> Result<(), TestCaseError> {
    let n = mesh.vertices.len() as u32;
    let Primitives::Strips(s) = &mesh.primitives else {
        return Err(TestCaseError::fail("primitives are not strips"));
    };
    prop_assert_eq!(s.len(), strips, "strip count");
    prop_assert!(
        mesh.max_index().is_some_and(|m| m < n),
        "index out of range"
    );
    prop_assert_eq!(mesh.triangle_count(), triangles, "triangle count");
    for (i, v) in mesh.vertices.iter().enumerate() {
        let l = dot(f(v.normal), f(v.normal)).sqrt();
        prop_assert!(
            (l - 1.0).abs() < 1e-5,
            "vertex {} normal {:?} length {}",
            i,
            v.normal,
            l
        );
        prop_assert!(
            v.uv.iter().all(|c| (0.0..=1.0).contains(c)),
            "vertex {} uv {:?}",
            i,
            v.uv
        );
        if let Some(inside) = inside {
            let p = f(v.position);
            prop_assert!(
                dot(f(v.normal), sub(p, inside(p))) > 0.0,
                "vertex {} at {:?}: normal {:?} points in",
                i,
                v.position,
                v.normal
            );
        }
    }
    let scale = mesh.bounding_sphere().1 as f64;
    for t in mesh.triangles() {
        let p = t.map(|i| f(mesh.vertices[i as usize].position));
        let face = cross(sub(p[1], p[0]), sub(p[2], p[0]));
        let area2 = dot(face, face).sqrt();
        prop_assert!(area2 > 1e-9 * scale * scale, "triangle {:?} has no area", t);
        // Counter-clockwise from the side the normals point to.
        let nsum = t.iter().fold([0.0; 3], |a, &i| {
            let n = f(mesh.vertices[i as usize].normal);
            [a[0] + n[0], a[1] + n[1], a[2] + n[2]]
        });
        prop_assert!(
            dot(face, nsum) > 0.0,
            "triangle {:?} winds clockwise seen from its front",
            t
        );
    }
    if inside.is_some() {
        let w = weld_by_position(mesh, 0.0);
        let r = edge_report(&w.triangles);
        prop_assert!(r.is_watertight(), "not watertight after welding: {:?}", r);
    }
    Ok(())
}

fn assert_bounds(mesh: &Mesh, lo: [f32; 3], hi: [f32; 3]) -> Result<(), TestCaseError> {
    let (l, h) = mesh.bounds().unwrap();
    for k in 0..3 {
        let tol = 1e-5 * (1.0 + hi[k].abs().max(lo[k].abs()));
        prop_assert!(
            (l[k] - lo[k]).abs() <= tol && (h[k] - hi[k]).abs() <= tol,
            "bounds {:?}..{:?}, expected {:?}..{:?}",
            l,
            h,
            lo,
            hi
        );
    }
    Ok(())
}

fn near(a: f32, b: f64, tol: f64) -> bool {
    (f64::from(a) - b).abs() <= tol
}

/// The plane's texture layouts: `s` along +X in both; in 2021 `t` along −Z
/// over the whole plane; in the course's each row of quads shows one band
/// of the image upright (t growing towards −Z), the bands in reverse order.
fn plane_uv(m: &Mesh, length: f32, d: u32, layout: UvLayout) -> Result<(), TestCaseError> {
    let (l, h) = (f64::from(length), f64::from(length) / 2.0);
    for v in &m.vertices {
        let [x, _, z] = f(v.position);
        prop_assert!(near(v.uv[0], (x + h) / l, 1e-5), "s of {:?}", v);
        if layout == UvLayout::Project2021 {
            prop_assert!(near(v.uv[1], (h - z) / l, 1e-5), "t of {:?}", v);
        }
    }
    if layout == UvLayout::Course {
        let step = l / f64::from(d);
        for t in m.triangles() {
            let zs = t.map(|i| f64::from(m.vertices[i as usize].position[2]));
            // The row of quads, counted from −Z.
            let j = ((zs.iter().copied().fold(f64::MAX, f64::min) + h) / step).round();
            for &i in &t {
                let v = &m.vertices[i as usize];
                let f = (f64::from(v.position[2]) + h) / step - j;
                let want = (j + 1.0 - f) / f64::from(d);
                prop_assert!(
                    near(v.uv[1], want, 1e-4),
                    "row {}: t of {:?}, want {}",
                    j,
                    v,
                    want
                );
            }
        }
    }
    Ok(())
}

/// The box's top face: +Z up in the image in the course's layout, −Z up in
/// 2021; `s` along +X in both.
fn box_top_uv(m: &Mesh, z: f32, layout: UvLayout) -> Result<(), TestCaseError> {
    let (l, h) = (f64::from(z), f64::from(z) / 2.0);
    for v in m.vertices.iter().filter(|v| v.normal == [0.0, 1.0, 0.0]) {
        let pz = f64::from(v.position[2]);
        let want = match layout {
            UvLayout::Course => (pz + h) / l,
            UvLayout::Project2021 => (h - pz) / l,
        };
        prop_assert!(near(v.uv[1], want, 1e-5), "top t of {:?}, want {}", v, want);
    }
    Ok(())
}

/// Where a cone vertex lies in texture space in each layout (the doc's
/// description, checked point by point), and the course layout's seam.
fn cone_uv(m: &Mesh, r: f32, h: f32, sl: u32, layout: UvLayout) -> Result<(), TestCaseError> {
    let (r, h) = (f64::from(r), f64::from(h));
    let dist = |uv: [f32; 2], c: [f64; 2]| (f64::from(uv[0]) - c[0]).hypot(f64::from(uv[1]) - c[1]);
    let mut seam = [Vec::new(), Vec::new()];
    for v in &m.vertices {
        let [x, y, z] = f(v.position);
        let rho = x.hypot(z);
        let base = v.normal == [0.0, -1.0, 0.0];
        match (layout, base) {
            (UvLayout::Course, true) => {
                prop_assert!(
                    (dist(v.uv, [0.5, 0.5]) - 0.5 * rho / r).abs() < 1e-5,
                    "base {:?}",
                    v
                );
            }
            (UvLayout::Project2021, true) => {
                prop_assert!(
                    (dist(v.uv, [0.25, 0.5]) - 0.25 * rho / r).abs() < 1e-5,
                    "base {:?}",
                    v
                );
            }
            (UvLayout::Project2021, false) => {
                let want = 0.25 * (1.0 - y / h);
                prop_assert!(
                    (dist(v.uv, [0.75, 0.5]) - want).abs() < 1e-5,
                    "side {:?}",
                    v
                );
            }
            (UvLayout::Course, false) => {
                prop_assert!(near(v.uv[1], y / h, 1e-5), "side t of {:?}", v);
                let k = f64::from(v.uv[0]) * f64::from(sl);
                if y == h {
                    // One apex vertex per slice, at the slice's middle.
                    prop_assert!(((k - 0.5) - (k - 0.5).round()).abs() < 1e-4, "apex {:?}", v);
                } else {
                    let turn = x.atan2(z).rem_euclid(std::f64::consts::TAU) / std::f64::consts::TAU;
                    let s = f64::from(v.uv[0]);
                    prop_assert!(
                        (s - turn).abs() < 1e-5 || (s == 1.0 && turn.min(1.0 - turn) < 1e-5),
                        "side s of {:?}, angle {}",
                        v,
                        turn
                    );
                    if s == 0.0 || s == 1.0 {
                        seam[usize::from(s == 1.0)].push(v.position);
                    }
                }
            }
        }
    }
    // The course's seam: every s = 0 vertex has a twin with s = 1.
    prop_assert_eq!(&seam[0], &seam[1], "seam columns differ");
    Ok(())
}

fn size() -> impl Strategy<Value = f32> {
    0.05f32..20.0
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn plane(length in size(), d in 1u32..30, layout in layout()) {
        let m = build(Shape::Plane { length, divisions: d }, layout);
        // The course's rows have vertices of their own: one strip a quad.
        let strips = if layout == UvLayout::Course && d > 1 { d * d } else { d };
        check(&m, 2 * (d * d) as usize, strips as usize, None)?;
        plane_uv(&m, length, d, layout)?;
        prop_assert!(m.vertices.iter().all(|v| v.normal == [0.0, 1.0, 0.0]));
        let h = length / 2.0;
        assert_bounds(&m, [-h, 0.0, -h], [h, 0.0, h])?;
    }

    #[test]
    fn cuboid(x in size(), y in size(), z in size(), d in 1u32..20, layout in layout()) {
        let m = build(Shape::Box { x, y, z, divisions: d }, layout);
        check(&m, 12 * (d * d) as usize, 6 * d as usize, Some(&|_| [0.0; 3]))?;
        box_top_uv(&m, z, layout)?;
        assert_bounds(&m, [-x / 2.0, -y / 2.0, -z / 2.0], [x / 2.0, y / 2.0, z / 2.0])?;
    }

    #[test]
    fn sphere(r in size(), sl in 3u32..40, st in 2u32..40) {
        let m = Shape::Sphere { radius: r, slices: sl, stacks: st }.build().unwrap();
        check(&m, 2 * (sl * (st - 1)) as usize, sl as usize, Some(&|_| [0.0; 3]))?;
        for v in &m.vertices {
            let d = dot(f(v.position), f(v.position)).sqrt();
            prop_assert!((d - f64::from(r)).abs() < 1e-5 * f64::from(r));
        }
        let (lo, hi) = m.bounds().unwrap();
        prop_assert!(lo[1] == -r && hi[1] == r);
        if sl % 4 == 0 && st % 2 == 0 {
            assert_bounds(&m, [-r; 3], [r; 3])?;
        }
    }

    #[test]
    fn cone(r in size(), h in size(), sl in 3u32..40, st in 1u32..30, layout in layout()) {
        let m = build(Shape::Cone { radius: r, height: h, slices: sl, stacks: st }, layout);
        let centroid = [0.0, f64::from(h) / 4.0, 0.0];
        check(&m, (sl + sl * (2 * st - 1)) as usize, sl as usize + 1, Some(&|_| centroid))?;
        cone_uv(&m, r, h, sl, layout)?;
        let (lo, hi) = m.bounds().unwrap();
        prop_assert!(lo[1] == 0.0 && hi[1] == h);
        if sl % 4 == 0 {
            assert_bounds(&m, [-r, 0.0, -r], [r, h, r])?;
        }
    }

    #[test]
    fn cylinder(r in size(), h in size(), sl in 3u32..40, st in 1u32..30) {
        let m = Shape::Cylinder { radius: r, height: h, slices: sl, stacks: st }.build().unwrap();
        check(&m, (2 * sl + 2 * sl * st) as usize, sl as usize + 2, Some(&|_| [0.0; 3]))?;
        if sl % 4 == 0 {
            assert_bounds(&m, [-r, -h / 2.0, -r], [r, h / 2.0, r])?;
        }
    }

    #[test]
    fn torus(big in 0.5f32..20.0, ratio in 0.05f32..0.95, sl in 3u32..40, st in 3u32..40) {
        let small = big * ratio;
        let m = Shape::Torus { major: big, minor: small, slices: sl, stacks: st }.build().unwrap();
        let tube = |p: V3| {
            let l = (p[0] * p[0] + p[2] * p[2]).sqrt();
            [p[0] / l * f64::from(big), 0.0, p[2] / l * f64::from(big)]
        };
        check(&m, (2 * sl * st) as usize, sl as usize, Some(&tube))?;
        if sl % 4 == 0 && st % 4 == 0 {
            let o = big + small;
            assert_bounds(&m, [-o, -small, -o], [o, small, o])?;
        }
    }

    #[test]
    fn ring(inner in 0.05f32..10.0, extra in 0.05f32..10.0, sl in 3u32..60) {
        let outer = inner + extra;
        let m = Shape::Ring { inner, outer, slices: sl }.build().unwrap();
        check(&m, (4 * sl) as usize, 2, None)?;
        let up = m.vertices.iter().filter(|v| v.normal == [0.0, 1.0, 0.0]).count();
        let down = m.vertices.iter().filter(|v| v.normal == [0.0, -1.0, 0.0]).count();
        prop_assert_eq!((up, down), (m.vertices.len() / 2, m.vertices.len() / 2));
        for v in &m.vertices {
            let d = (v.position[0].hypot(v.position[2]) - inner) / (outer - inner);
            prop_assert!((d - v.uv[0]).abs() < 1e-4, "u is not radial: {:?}", v);
        }
        if sl % 4 == 0 {
            assert_bounds(&m, [-outer, 0.0, -outer], [outer, 0.0, outer])?;
        }
    }
}

/// `ring 0 R N` is a disc: both faces cover the regular N-gon's area, with
/// the same counts and the radial u from 0 at the centre.
#[test]
fn a_ring_with_no_hole_is_a_disc() {
    let (outer, sl) = (2.0f32, 24u32);
    let m = Shape::Ring {
        inner: 0.0,
        outer,
        slices: sl,
    }
    .build()
    .unwrap();
    check(&m, (2 * sl) as usize, (2 * sl) as usize, None).unwrap();
    let mut area = [0.0f64; 2];
    for [a, b, c] in m.triangles() {
        let p = |i: u32| f(m.vertices[i as usize].position);
        let n = cross(sub(p(b), p(a)), sub(p(c), p(a)));
        // Facing +Y (first layer) or −Y (second): the cross product's y.
        let side = usize::from(m.vertices[a as usize].normal[1] < 0.0);
        let sign = if side == 0 { 1.0 } else { -1.0 };
        assert!(
            sign * n[1] >= -1e-9,
            "triangle {a} {b} {c} faces the wrong way"
        );
        area[side] += n[1].abs() / 2.0;
    }
    let want = f64::from(sl) / 2.0
        * f64::from(outer).powi(2)
        * (std::f64::consts::TAU / f64::from(sl)).sin();
    for a in area {
        assert!((a - want).abs() < 1e-4 * want, "area {a}, want {want}");
    }
    for v in &m.vertices {
        let r = v.position[0].hypot(v.position[2]);
        assert!((r / outer - v.uv[0]).abs() < 1e-5, "{v:?}");
    }
    let e = Shape::Ring {
        inner: -1.0,
        outer,
        slices: sl,
    }
    .build()
    .unwrap_err()
    .to_string();
    assert_eq!(e, "Rin = -1: must be a finite number, 0 or more");
}

#[test]
fn vertex_estimates_are_exact() {
    let shapes = [
        Shape::Plane {
            length: 1.0,
            divisions: 7,
        },
        Shape::Box {
            x: 1.0,
            y: 2.0,
            z: 3.0,
            divisions: 5,
        },
        Shape::Sphere {
            radius: 1.0,
            slices: 9,
            stacks: 7,
        },
        Shape::Cone {
            radius: 1.0,
            height: 2.0,
            slices: 9,
            stacks: 4,
        },
        Shape::Cylinder {
            radius: 1.0,
            height: 2.0,
            slices: 9,
            stacks: 4,
        },
        Shape::Torus {
            major: 1.0,
            minor: 0.25,
            slices: 9,
            stacks: 6,
        },
        Shape::Ring {
            inner: 1.0,
            outer: 2.0,
            slices: 9,
        },
        Shape::Ring {
            inner: 0.0,
            outer: 2.0,
            slices: 9,
        },
    ];
    for s in shapes {
        let m = s.build().unwrap();
        assert_eq!(m.vertices.len() as u64, s.vertex_estimate(), "{s:?}");
        for layout in LAYOUTS {
            let m = build(s.clone(), layout);
            assert_eq!(
                m.vertices.len() as u64,
                s.vertex_estimate_with(layout),
                "{s:?} {layout}"
            );
        }
    }
}

/// The default is the course's layout, and the layouts differ only where
/// the course's reference shows another one: the cone, the plane (with
/// more than one division), the box's top face and patches. Sphere,
/// cylinder, torus and ring are the same mesh in both.
#[test]
fn the_layouts_differ_only_where_the_course_shows_one() {
    assert_eq!(UvLayout::default(), UvLayout::Course);
    for s in [
        Shape::Sphere {
            radius: 1.0,
            slices: 9,
            stacks: 7,
        },
        Shape::Cylinder {
            radius: 1.0,
            height: 2.0,
            slices: 9,
            stacks: 4,
        },
        Shape::Torus {
            major: 1.0,
            minor: 0.25,
            slices: 9,
            stacks: 6,
        },
        Shape::Ring {
            inner: 1.0,
            outer: 2.0,
            slices: 9,
        },
        Shape::Plane {
            length: 2.0,
            divisions: 1,
        },
    ] {
        assert_eq!(
            build(s.clone(), UvLayout::Course),
            build(s.clone(), UvLayout::Project2021),
            "{s:?}"
        );
    }
    // The box: the same geometry and strips; only the top face's t turns.
    let b = Shape::Box {
        x: 2.0,
        y: 2.0,
        z: 2.0,
        divisions: 3,
    };
    let (course, old) = (
        build(b.clone(), UvLayout::Course),
        build(b, UvLayout::Project2021),
    );
    assert_eq!(course.primitives, old.primitives);
    for (c, o) in course.vertices.iter().zip(&old.vertices) {
        assert_eq!(
            (c.position, c.normal, c.uv[0]),
            (o.position, o.normal, o.uv[0])
        );
        if c.normal == [0.0, 1.0, 0.0] {
            assert_eq!(c.uv[1], 1.0 - o.uv[1], "{c:?}");
        } else {
            assert_eq!(c.uv[1], o.uv[1], "{c:?}");
        }
    }
    // The plane: the same triangles in space.
    let p = Shape::Plane {
        length: 2.0,
        divisions: 3,
    };
    let corners = |m: &Mesh| {
        let mut t: Vec<_> = m
            .triangles()
            .into_iter()
            .map(|t| t.map(|i| m.vertices[i as usize].position.map(f32::to_bits)))
            .collect();
        t.sort();
        t
    };
    assert_eq!(
        corners(&build(p.clone(), UvLayout::Course)),
        corners(&build(p, UvLayout::Project2021))
    );
}

/// A Bézier patch in the course's layout is the 2021 one turned half a
/// turn in texture space: `(1 − u, 1 − v)`, everything else the same.
#[test]
fn course_patches_turn_the_image_half_a_turn() {
    let set = cena_mesh::patch::parse_patch_str(
        std::path::Path::new("bump.patch"),
        "1\n0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15\n16\n\
         0,0,0\n1,0,0\n2,0,0\n3,0,0\n0,1,0\n1,1,1\n2,1,1\n3,1,0\n\
         0,2,0\n1,2,1\n2,2,1\n3,2,0\n0,3,0\n1,3,0\n2,3,0\n3,3,0\n",
    )
    .unwrap();
    let s = Shape::Patch {
        patches: set,
        tessellation: 4,
    };
    let (course, old) = (
        build(s.clone(), UvLayout::Course),
        build(s, UvLayout::Project2021),
    );
    assert_eq!(course.primitives, old.primitives);
    assert_eq!(course.vertices.len(), old.vertices.len());
    for (c, o) in course.vertices.iter().zip(&old.vertices) {
        assert_eq!((c.position, c.normal), (o.position, o.normal));
        assert_eq!(c.uv, [1.0 - o.uv[0], 1.0 - o.uv[1]]);
        assert!(c.uv.iter().all(|x| (0.0..=1.0).contains(x)));
    }
}

#[test]
fn layouts_are_named_as_uv_takes_them() {
    for l in LAYOUTS {
        assert_eq!(l.name().parse::<UvLayout>(), Ok(l));
    }
    assert_eq!(" COURSE ".parse::<UvLayout>(), Ok(UvLayout::Course));
    let e = "2022".parse::<UvLayout>().unwrap_err();
    assert_eq!(e, "unknown texture layout '2022': expected course or 2021");
}

#[test]
fn box_strips_form_six_equal_face_blocks() {
    // The 2021 skybox splits a box's strips into six equal blocks, in the
    // order top, bottom, left, right, front, back.
    let m = Shape::Box {
        x: 2.0,
        y: 2.0,
        z: 2.0,
        divisions: 3,
    }
    .build()
    .unwrap();
    let Primitives::Strips(s) = &m.primitives else {
        panic!("not strips")
    };
    let expect = [
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ];
    for (block, n) in s.chunks(3).zip(expect) {
        for i in block.iter().flatten() {
            assert_eq!(m.vertices[*i as usize].normal, n);
        }
    }
}

#[test]
fn sizes_beyond_the_limit_are_refused_with_the_estimate() {
    let s = Shape::Sphere {
        radius: 1.0,
        slices: 10_000,
        stacks: 10_000,
    };
    let e = s.build().unwrap_err().to_string();
    assert!(e.contains("100009999") || e.contains("about 100"), "{e}");
    assert!(e.contains("--force"), "{e}");
}

#[test]
fn bad_parameters_name_the_argument() {
    let e = Shape::Sphere {
        radius: 1.0,
        slices: 2,
        stacks: 5,
    }
    .build()
    .unwrap_err()
    .to_string();
    assert_eq!(e, "slices = 2: must be a whole number of at least 3");
    let e = Shape::Cone {
        radius: f32::NAN,
        height: 1.0,
        slices: 4,
        stacks: 1,
    }
    .build()
    .unwrap_err()
    .to_string();
    assert_eq!(e, "radius = NaN: must be a finite number greater than 0");
    let e = Shape::Torus {
        major: 1.0,
        minor: 2.0,
        slices: 4,
        stacks: 4,
    }
    .build()
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("r = 2: must be smaller than R"), "{e}");
    // Each radius fits a float, their sum does not.
    let e = Shape::Torus {
        major: 3e38,
        minor: 2e38,
        slices: 8,
        stacks: 8,
    }
    .build()
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("R + r = 3e38 + 2e38: "), "{e}");
    assert!(e.contains("at most about 3.4e38"), "{e}");
}

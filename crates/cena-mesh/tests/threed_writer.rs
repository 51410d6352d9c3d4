//! The fast `.3d` writer (numbers' text remembered per column and group,
//! blocks formatted on several threads) gives exactly the bytes of the
//! straightforward writer kept here: one `ryu` call per number, `.0`
//! dropped, one line at a time.

use cena_mesh::formats::write_3d;
use cena_mesh::patch::PatchSet;
use cena_mesh::shape::UvLayout;
use cena_mesh::{Mesh, Primitives, Shape, Vertex};

/// The reference: what the writer wrote before it was made fast.
fn reference_3d(mesh: &Mesh) -> Vec<u8> {
    fn float(out: &mut Vec<u8>, v: f32) {
        let mut b = ryu::Buffer::new();
        let s = b.format(v);
        out.extend_from_slice(s.strip_suffix(".0").unwrap_or(s).as_bytes());
    }
    let strips: Vec<Vec<u32>> = match &mesh.primitives {
        Primitives::Strips(s) => s.clone(),
        Primitives::Triangles(t) => t.chunks_exact(3).map(<[u32]>::to_vec).collect(),
    };
    let mut out = format!("{}\n{}\n", mesh.vertices.len(), strips.len()).into_bytes();
    for v in &mesh.vertices {
        let vals = [v.position.as_slice(), &v.normal, &v.uv].concat();
        for (k, &x) in vals.iter().enumerate() {
            if k > 0 {
                out.push(b' ');
            }
            float(&mut out, x);
        }
        out.push(b'\n');
    }
    for s in &strips {
        let line: Vec<String> = s.iter().map(u32::to_string).collect();
        out.extend_from_slice(line.join(" ").as_bytes());
        out.push(b'\n');
    }
    out
}

fn fast_3d(mesh: &Mesh) -> Vec<u8> {
    let mut out = Vec::new();
    write_3d(mesh, &mut out).expect("writing to memory");
    out
}

fn assert_same(what: &str, mesh: &Mesh) {
    let (fast, want) = (fast_3d(mesh), reference_3d(mesh));
    if fast != want {
        let at = fast.iter().zip(&want).position(|(a, b)| a != b);
        let at = at.unwrap_or(fast.len().min(want.len()));
        let line = want[..at].iter().filter(|&&c| c == b'\n').count() + 1;
        panic!(
            "{what}: the fast writer differs from the reference at byte {at} (line {line}); \
             lengths {} and {}",
            fast.len(),
            want.len()
        );
    }
}

/// A small deterministic generator (xorshift), so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 16) as u32
    }
}

#[test]
fn every_primitive_in_both_layouts_is_written_as_the_reference_writes_it() {
    let shapes = [
        Shape::Plane {
            length: 2.0,
            divisions: 3,
        },
        Shape::Plane {
            length: 10.0,
            divisions: 200,
        },
        Shape::Box {
            x: 2.0,
            y: 2.0,
            z: 2.0,
            divisions: 120,
        },
        Shape::Box {
            x: 1.0,
            y: 2.0,
            z: 3.0,
            divisions: 7,
        },
        Shape::Sphere {
            radius: 1.0,
            slices: 300,
            stacks: 200,
        },
        Shape::Sphere {
            radius: 2.5,
            slices: 7,
            stacks: 3,
        },
        Shape::Cone {
            radius: 1.0,
            height: 2.0,
            slices: 100,
            stacks: 50,
        },
        Shape::Cylinder {
            radius: 0.5,
            height: 3.0,
            slices: 300,
            stacks: 200,
        },
        Shape::Torus {
            major: 1.0,
            minor: 0.3,
            slices: 250,
            stacks: 160,
        },
        Shape::Ring {
            inner: 0.5,
            outer: 1.0,
            slices: 32,
        },
        Shape::Ring {
            inner: 0.0,
            outer: 1.0,
            slices: 100,
        },
        Shape::Patch {
            patches: dome(),
            tessellation: 60,
        },
    ];
    for shape in &shapes {
        for layout in [UvLayout::Course, UvLayout::Project2021] {
            let mesh = shape.build_with(layout, None).expect("valid shape");
            assert_same(&format!("{shape:?} ({layout})"), &mesh);
        }
    }
}

/// Four mirrored quarter-domes whose top row collapses to a point: mirror
/// images repeat magnitudes with the other sign, and the tip's normals are
/// repaired across patches.
fn dome() -> PatchSet {
    let mut points = Vec::new();
    let mut patches = Vec::new();
    for (sx, sz) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
        let first = points.len() as u32;
        for i in 0..4 {
            let r = 1.0 - f64::from(i) / 3.0;
            let y = f64::from(i) * 0.4;
            for j in 0..4 {
                let a = std::f64::consts::FRAC_PI_2 * f64::from(j) / 3.0;
                points.push([sx * r * a.cos(), y, sz * r * a.sin()]);
            }
        }
        patches.push(std::array::from_fn(|k| first + k as u32));
    }
    PatchSet { patches, points }
}

#[test]
fn any_numbers_at_all_are_written_as_the_reference_writes_them() {
    // Several blocks' worth (the writer formats 32 768 vertices a block),
    // so the threads, the tables' reviews and their reuse are exercised:
    // random bits (NaN, infinities, subnormals, huge and tiny numbers),
    // numbers drawn from a small pool with either sign (table hits),
    // repeats of the previous line and normals equal to positions.
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let pool: Vec<f32> = (0..300).map(|_| f32::from_bits(rng.next())).collect();
    let special = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        f32::NAN,
        -f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::MIN_POSITIVE,
        f32::MAX,
        f32::MIN,
        1e13,
        9.999999e12,
        1e-5,
        1.2345679e-6,
        -1.2345679e-6,
        1.4e-45,
    ];
    let mut vertices = Vec::with_capacity(100_000);
    let mut prev = Vertex::default();
    for i in 0..100_000u32 {
        let mode = (i / 5000) % 4;
        let mut pick = |k: usize| -> f32 {
            let r = rng.next();
            match (mode, r % 8) {
                (0, _) => f32::from_bits(r),
                (_, 0) => special[(r >> 8) as usize % special.len()],
                (1, _) | (3, 1..=4) => {
                    let v = pool[(r >> 8) as usize % pool.len()];
                    if r & 1 << 30 != 0 { -v } else { v }
                }
                (2, 1..=5) => [prev.position, prev.normal][k / 3][k % 3],
                _ => (r >> 9) as f32 / 1024.0 - 4096.0,
            }
        };
        let position = [pick(0), pick(1), pick(2)];
        let normal = if mode == 3 && i % 3 == 0 {
            position
        } else {
            [pick(3), pick(4), pick(5)]
        };
        let v = Vertex::new(position, normal, [pick(0), pick(1)]);
        vertices.push(v);
        prev = v;
    }
    let n = vertices.len() as u32;
    let strips = Primitives::Strips(
        (0..500)
            .map(|s| (0..s % 37).map(|k| (s * 131 + k * 7) % n).collect())
            .collect(),
    );
    let mesh = Mesh {
        vertices: vertices.clone(),
        primitives: strips,
    };
    assert_same("random numbers, strips", &mesh);
    let list = Mesh {
        vertices,
        primitives: Primitives::Triangles((0..3000).map(|k| (k * 7919) % n).collect()),
    };
    assert_same("random numbers, a triangle list", &list);
}

#[test]
fn empty_and_tiny_meshes_are_written_as_the_reference_writes_them() {
    let empty = Mesh::new_strips();
    assert_same("empty", &empty);
    let one = Mesh {
        vertices: vec![Vertex::new([-0.0, 1e-7, 3.0], [0.0, -1.0, 0.0], [0.5, 1.0])],
        primitives: Primitives::Strips(vec![vec![0], vec![]]),
    };
    assert_same("one vertex", &one);
}

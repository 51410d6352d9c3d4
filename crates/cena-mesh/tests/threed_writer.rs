//! The fast `.3d` writer (numbers' text remembered per column and group,
//! blocks formatted on several threads) gives exactly the bytes of the
//! straightforward writer kept here: one `ryu` call per number, `.0`
//! dropped, one line at a time.

use cena_mesh::formats::write_3d;
use cena_mesh::patch::PatchSet;
use cena_mesh::shape::UvLayout;
use cena_mesh::write_model;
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

#[test]
fn indices_are_written_as_the_reference_writes_them() {
    // The writer adds a step to the text of the index two places back;
    // these cross every digit count, carry through nines, reach u32::MAX,
    // step by 0, 1, a row (101) and the largest step added in place
    // (9999) and one more, go down, and jump at random.
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    let mut strips: Vec<Vec<u32>> = Vec::new();
    for step in [0u32, 1, 2, 9, 10, 101, 999, 9999, 10_000, 65_536] {
        for start in [
            0u32,
            7,
            89,
            995,
            99_990,
            999_999 - 3 * step,
            4_294_967_295 - 40 * step,
        ] {
            // Pairs as a grid strip has them: a row and the next.
            let s = (0..40u32)
                .flat_map(|k| [start + k / 2 * step, start.wrapping_add(k * step / 3)])
                .collect();
            strips.push(s);
        }
    }
    strips.push((0..300).rev().collect());
    strips.push(vec![9, 9, 10, 10, 99, 100, 999, 1000]);
    strips.push(vec![u32::MAX, u32::MAX, 0, 0, u32::MAX - 1, u32::MAX]);
    strips.push((0..2000).map(|_| rng.next() >> (rng.next() % 32)).collect());
    strips.push(Vec::new());
    // Long lines, and lines of one to three indices.
    for n in [1, 2, 3, 5000, 7001] {
        strips.push((0..n).map(|k| 1_000_000 - k * 3).collect());
        strips.push(Vec::new());
    }
    let mesh = Mesh {
        vertices: vec![Vertex::default(); 3],
        primitives: Primitives::Strips(strips),
    };
    assert_same("indices", &mesh);
}

#[test]
fn vertex_counts_around_the_blocks_are_written_as_the_reference_writes_them() {
    // The writer formats 32 768 vertices a block, several blocks at once,
    // counts that fill no block,
    // one exactly, one and a vertex, and several with a ragged last block.
    let mut rng = Rng(0xD1B5_4A32_D192_ED03);
    let pool: Vec<f32> = (0..64).map(|k| k as f32 / 7.0 - 3.0).collect();
    for n in [1usize, 2, 223, 32_767, 32_768, 32_769, 65_535, 98_305] {
        let vertices = (0..n)
            .map(|i| {
                let mut p = |_| pool[rng.next() as usize % pool.len()];
                let uv = [(i % 101) as f32 / 100.0, (i / 101) as f32 / 100.0];
                Vertex::new([p(0), p(1), i as f32], [p(3), p(4), p(5)], uv)
            })
            .collect::<Vec<_>>();
        let strips = (0..n as u32 / 2).map(|k| vec![2 * k, 2 * k + 1]).collect();
        let mesh = Mesh {
            vertices,
            primitives: Primitives::Strips(strips),
        };
        assert_same(&format!("{n} vertices"), &mesh);
    }
}

/// Equal grids laid one after the other, as a patch set's patches are:
/// `copies` grids of `side`² vertices, the same texture coordinates at
/// the same grid point, each copy the first one's numbers turned
/// (coordinates swapped, signs flipped), sometimes broken by numbers that
/// are new or not finite, so the writer's look one period back finds the
/// magnitude in another column, with the other sign, or not at all.
fn copied_grids(side: usize, copies: usize, seed: u64) -> Mesh {
    let mut rng = Rng(seed);
    let per = side * side;
    let base: Vec<[f32; 6]> = (0..per)
        .map(|_| std::array::from_fn(|_| (rng.next() >> 8) as f32 / 65536.0 - 64.0))
        .collect();
    let mut vertices = Vec::with_capacity(per * copies);
    for c in 0..copies {
        for (g, b) in base.iter().enumerate() {
            let uv = [
                (g % side) as f32 / (side - 1) as f32,
                (g / side) as f32 / (side - 1) as f32,
            ];
            let turn = |v: [f32; 3]| match c % 4 {
                0 => v,
                1 => [-v[1], v[0], v[2]],
                2 => [-v[0], -v[1], v[2]],
                _ => [v[1], -v[0], -v[2]],
            };
            let mut p = turn([b[0], b[1], b[2]]);
            let mut n = turn([b[3], b[4], b[5]]);
            match rng.next() % 64 {
                0 => p[1] = f32::from_bits(rng.next()),
                1 => n[2] = [f32::NAN, f32::INFINITY, -0.0][c % 3],
                2 => p = n,
                _ => {}
            }
            vertices.push(Vertex::new(p, n, uv));
        }
    }
    let n = vertices.len() as u32;
    let strips = (0..n / 2)
        .step_by(7)
        .map(|k| vec![k, k + 1, (k * 31) % n])
        .collect();
    Mesh {
        vertices,
        primitives: Primitives::Strips(strips),
    }
}

#[test]
fn equal_grids_one_after_another_are_written_as_the_reference_writes_them() {
    // Periods from a line to past the longest the writer follows, counts
    // from under a block to several threads' runs.
    for (side, copies) in [
        (1, 9),
        (2, 40),
        (5, 7),
        (11, 300),
        (101, 12),
        (129, 3),
        (130, 3),
    ] {
        let mesh = copied_grids(side, copies, 0x2545_F491_4F6C_DD1D ^ side as u64);
        assert_same(&format!("{copies} grids of {side}²"), &mesh);
    }
}

#[test]
fn a_repeating_texture_without_repeating_numbers_is_written_as_the_reference_writes_it() {
    let mut mesh = copied_grids(31, 40, 7);
    let mut rng = Rng(11);
    for v in &mut mesh.vertices {
        v.position = std::array::from_fn(|_| f32::from_bits(rng.next()));
    }
    assert_same("a period in the texture coordinates only", &mesh);
}

#[test]
fn a_patch_set_of_copies_is_written_as_the_reference_writes_it() {
    for t in [1, 3, 64, 100] {
        let mesh = cena_mesh::patch::tessellate(&dome(), t);
        assert_same(&format!("the dome at {t}"), &mesh);
    }
}

/// The writer formats magnitudes below 1e13 with zmij and the rest with
/// ryu; this checks, over every f32 below 1e13 with either sign, that
/// zmij's text is ryu's. Slow (about 3 × 10⁹ numbers): run with
/// `cargo test --release -p cena-mesh --test threed_writer -- --ignored`.
#[test]
#[ignore = "exhaustive: minutes in release"]
fn zmij_writes_ryus_text_for_every_f32_below_1e13() {
    let limit = 1e13f32.to_bits();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let per = limit.div_ceil(threads as u32);
    let bad: u64 = std::thread::scope(|s| {
        let parts: Vec<_> = (0..threads as u32)
            .map(|t| {
                s.spawn(move || {
                    let (mut r, mut z) = (ryu::Buffer::new(), zmij::Buffer::new());
                    let mut bad = 0u64;
                    for bits in t * per..((t + 1) * per).min(limit) {
                        for v in [f32::from_bits(bits), -f32::from_bits(bits)] {
                            if r.format_finite(v) != z.format_finite(v) {
                                if bad < 10 {
                                    eprintln!(
                                        "{bits:#x}: ryu {} zmij {}",
                                        r.format(v),
                                        z.format(v)
                                    );
                                }
                                bad += 1;
                            }
                        }
                    }
                    bad
                })
            })
            .collect();
        parts.into_iter().map(|p| p.join().unwrap()).sum()
    });
    assert_eq!(bad, 0, "numbers whose text differs");
    assert!(
        f32::from_bits(limit - 1) < 1e13,
        "the writer's bound is exclusive"
    );
}

#[test]
fn a_model_file_holds_exactly_the_writers_text() {
    // write_model takes the text's bound of disk first and cuts the file
    // to what was written: no byte more or less, for short numbers (well
    // under the bound), the longest ones (at it) and a mesh with none.
    let dir = tempfile::tempdir().expect("a temporary folder");
    let worst = -1.000_000_1e-6_f32;
    let longest = Mesh {
        vertices: vec![Vertex::new([worst; 3], [worst; 3], [worst; 2]); 40_000],
        primitives: Primitives::Strips(vec![vec![39_999; 9]; 3]),
    };
    let meshes = [
        ("teapot-like", cena_mesh::patch::tessellate(&dome(), 12)),
        ("longest", longest),
        ("empty", Mesh::new_strips()),
    ];
    for (what, mesh) in &meshes {
        let path = dir.path().join(format!("{what}.3d"));
        // Twice: into a new file and over the one just written.
        for _ in 0..2 {
            write_model(&path, mesh).expect("writing the model");
            let on_disk = std::fs::read(&path).expect("reading it back");
            let want = reference_3d(mesh);
            assert!(
                on_disk == want,
                "{what}: the file has {} bytes, the writer's text {}",
                on_disk.len(),
                want.len()
            );
        }
    }
}

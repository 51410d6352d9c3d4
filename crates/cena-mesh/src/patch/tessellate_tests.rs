//! Tests of the tessellation: sampling, threads, layouts, the repair.

use super::super::sample::{degenerate_below, row_curves};
use super::*;

/// Six bumpy patches side by side, none degenerate.
fn strip_of_patches() -> PatchSet {
    let mut points = Vec::new();
    let mut patches = Vec::new();
    for p in 0..6u32 {
        let first = points.len() as u32;
        for i in 0..4 {
            for j in 0..4 {
                let (x, z) = (f64::from(p * 3 + j), f64::from(i));
                points.push([x, ((x * 0.7).sin() + (z * 1.3).cos()) * 0.5, z]);
            }
        }
        patches.push(std::array::from_fn(|k| first + k as u32));
    }
    PatchSet { patches, points }
}

#[test]
fn sampling_on_several_threads_gives_each_patch_as_alone() {
    let set = strip_of_patches();
    let t = 100;
    let whole = tessellate(&set, t);
    assert!(
        whole.vertices.len() >= PARALLEL_VERTICES,
        "enough for threads"
    );
    let per = (t as usize + 1).pow(2);
    for p in 0..set.patches.len() {
        let alone = PatchSet {
            patches: vec![set.patches[p]],
            points: set.points.clone(),
        };
        let one = tessellate(&alone, t);
        assert!(one.vertices.len() < PARALLEL_VERTICES, "one thread");
        assert_eq!(one.vertices, whole.vertices[p * per..(p + 1) * per]);
    }
}

/// Four patches closing a dome over one point, each with its top row of
/// control points collapsed there (no normal from the derivatives), and
/// a flat patch beside them with a corner at that point too.
fn dome_with_a_neighbour() -> PatchSet {
    let mut points = Vec::new();
    let mut patches = Vec::new();
    for q in 0..4 {
        let a0 = f64::from(q) * std::f64::consts::FRAC_PI_2;
        let first = points.len() as u32;
        for i in 0..4 {
            let r = 1.0 - f64::from(i) / 3.0;
            for j in 0..4 {
                let a = a0 + f64::from(j) / 3.0 * std::f64::consts::FRAC_PI_2;
                points.push([r * a.cos(), r * a.sin(), 1.0 - r * r]);
            }
        }
        patches.push(std::array::from_fn(|k| first + k as u32));
    }
    let first = points.len() as u32;
    for i in 0..4 {
        for j in 0..4 {
            // Its corner (u, v) = (1, 0) is the tip.
            // Tilted, so that its triangles turn the tip's normal.
            let x = f64::from(j) / 3.0 - 1.0;
            points.push([x, -f64::from(i) / 3.0, 1.0 + 0.5 * x]);
        }
    }
    patches.push(std::array::from_fn(|k| first + k as u32));
    PatchSet { patches, points }
}

/// The repair as first written: every triangle of every strip visited.
fn repair_visiting_everything(mesh: &mut Mesh, flagged: &[usize]) {
    let keys = tip_keys(mesh, flagged);
    let mut sums = vec![[0.0f64; 3]; keys.len()];
    let find = |k: &[u32; 3]| keys.binary_search(k).ok();
    let vs = &mesh.vertices;
    let Primitives::Strips(strips) = &mesh.primitives else {
        unreachable!()
    };
    for strip in strips {
        for tri in (0..strip.len() - 2).filter_map(|w| triangle(strip, w)) {
            let tk = tri.map(|i| key(vs[i as usize].position));
            if tk.iter().all(|k| find(k).is_none()) {
                continue;
            }
            let [a, b, c] = tri.map(|i| vs[i as usize].position.map(f64::from));
            let n = cross(
                [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
                [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
            );
            for (j, k) in tk.iter().enumerate() {
                if !tk[..j].contains(k)
                    && let Some(s) = find(k)
                {
                    axpy(&mut sums[s], 1.0, n);
                }
            }
        }
    }
    for &i in flagged {
        let s = sums[find(&key(mesh.vertices[i].position)).unwrap()];
        let l = len(s);
        mesh.vertices[i].normal = [(s[0] / l) as f32, (s[1] / l) as f32, (s[2] / l) as f32];
    }
}

/// The sampler as first written, one vertex at a time: the row sums'
/// reference.
fn sample_one_vertex_at_a_time(cp: &[[f64; 3]; 16], t: u32) -> Vec<Vertex> {
    let n = t as usize + 1;
    let bases: Vec<_> = (0..=t)
        .map(|i| basis(f64::from(i) / f64::from(t)))
        .collect();
    // The control rows' curves are the sampler's own: the row sums are
    // what this checks.
    let tiny = degenerate_below(cp);
    let (q, qu) = row_curves(cp, &bases);
    let mut out = Vec::new();
    for (bv, dv) in &bases {
        for iu in 0..n {
            let (mut p, mut pu, mut pv) = ([0.0; 3], [0.0; 3], [0.0; 3]);
            for i in 0..4 {
                axpy(&mut p, bv[i], q[iu][i]);
                axpy(&mut pu, bv[i], qu[iu][i]);
                axpy(&mut pv, dv[i], q[iu][i]);
            }
            let nrm = cross(pu, pv);
            let l = len(nrm);
            let degenerate = l.is_nan() || l <= tiny || l <= 1e-9 * len(pu) * len(pv);
            let unit = if degenerate {
                [0.0; 3]
            } else {
                [nrm[0] / l, nrm[1] / l, nrm[2] / l]
            };
            out.push(Vertex::new(
                p.map(|c| c as f32),
                unit.map(|c| c as f32),
                [0.0; 2],
            ));
        }
    }
    out
}

#[test]
fn rows_sampled_together_have_the_bits_of_one_vertex_at_a_time() {
    // The dome (a collapsed row, so degenerate normals) and patches of
    // pseudo-random points of every sign and scale.
    let mut sets = vec![dome_with_a_neighbour()];
    let mut state = 0x9E37_79B9_7F4A_7C15_u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for scale in [1e-3, 1.0, 1e4] {
        let points = (0..32).map(|_| [next(), next(), next()].map(|c| c * scale));
        sets.push(PatchSet {
            points: points.collect(),
            patches: vec![
                std::array::from_fn(|k| k as u32),
                std::array::from_fn(|k| 16 + k as u32),
            ],
        });
    }
    for set in &sets {
        for t in [1, 2, 9, 100] {
            let mesh = tessellate(set, t);
            let per = (t as usize + 1).pow(2);
            for (p, got) in mesh.vertices.chunks(per).enumerate() {
                let want = sample_one_vertex_at_a_time(&set.control_points(p), t);
                for (k, (g, w)) in got.iter().zip(&want).enumerate() {
                    assert_eq!(
                        g.position.map(f32::to_bits),
                        w.position.map(f32::to_bits),
                        "t = {t}, patch {p}, vertex {k}"
                    );
                    if w.normal != [0.0; 3] {
                        assert_eq!(
                            g.normal.map(f32::to_bits),
                            w.normal.map(f32::to_bits),
                            "t = {t}, patch {p}, vertex {k}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn the_course_layout_turns_the_texture_coordinates_and_nothing_else() {
    let set = dome_with_a_neighbour();
    for t in [1, 5, 64] {
        let plain = tessellate(&set, t);
        let turned = tessellate_with(&set, t, UvLayout::Course);
        assert_eq!(plain.primitives, turned.primitives, "t = {t}");
        assert_eq!(plain.vertices.len(), turned.vertices.len());
        for (a, b) in plain.vertices.iter().zip(&turned.vertices) {
            assert_eq!((a.position, a.normal), (b.position, b.normal), "t = {t}");
            let want = [1.0 - a.uv[0], 1.0 - a.uv[1]];
            assert_eq!(b.uv.map(f32::to_bits), want.map(f32::to_bits), "t = {t}");
        }
    }
}

#[test]
fn repairing_only_the_strips_through_a_tip_matches_visiting_every_strip() {
    let set = dome_with_a_neighbour();
    for t in [1, 2, 7, 16] {
        let n = t as usize + 1;
        let bases: Vec<_> = (0..=t)
            .map(|i| basis(f64::from(i) / f64::from(t)))
            .collect();
        let uv: Vec<f32> = (0..n).map(|i| i as f32 / t as f32).collect();
        let mut vertices =
            vec![Vertex::new([0.0; 3], [0.0; 3], [0.0; 2]); set.patches.len() * n * n];
        let Sampled { strips, flagged } = sample_all(&set, t, &bases, &uv, &mut vertices);
        assert_eq!(flagged.len(), 4 * n, "t = {t}: the dome's top rows");
        let sampled = Mesh {
            vertices,
            primitives: Primitives::Strips(strips),
        };
        let (mut ours, mut all) = (sampled.clone(), sampled);
        repair_normals(&mut ours, &set, &flagged, t);
        repair_visiting_everything(&mut all, &flagged);
        assert_eq!(ours.vertices, all.vertices, "t = {t}");
        let up = ours.vertices[flagged[n - 1]].normal;
        assert!(
            up[2] > 0.5 && up[0] > 0.01,
            "t = {t}: the tip's normal points up and leans with the neighbour, not {up:?}"
        );
    }
}

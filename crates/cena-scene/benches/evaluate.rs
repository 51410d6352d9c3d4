//! Scene evaluation per instance: the issue-9 grid (each sphere on a
//! 4-point Catmull-Rom loop with align, spinning), 4,096 and 100,000
//! instances. Its loops repeat seven periods, so the compiled program works
//! each loop out once per frame; the `distinct` rows give every sphere a
//! period of its own, so every loop and spin is worked out per sphere.
//! The budget is 150 ns per animated instance per frame,
//! culling and upload included (`cargo bench -p cena-render` covers those).
//! Run with `cargo bench -p cena-scene`.

use std::fmt::Write;
use std::path::Path;

use divan::Bencher;
use divan::counter::ItemsCount;

fn main() {
    divan::main();
}

/// How a grid's spheres move.
#[derive(Clone, Copy, PartialEq)]
enum Motion {
    Still,
    /// Loops at seven periods, one spin: shared between spheres.
    Repeating,
    /// A loop and a spin of its own for every sphere.
    Distinct,
}

/// A square grid of `n` spheres, as scripts/make-grid.py writes it, loaded
/// from text with a one-triangle model beside it.
fn grid(dir: &Path, n: usize, motion: Motion) -> cena_scene::Scene {
    let model = dir.join("s.3d");
    std::fs::write(
        &model,
        "3\n1\n0 0 0 0 1 0 0 0\n1 0 0 0 1 0 1 0\n0 0 1 0 1 0 0 1\n0 1 2\n",
    )
    .expect("temp dir is writable");
    let side = (n as f64).sqrt().ceil() as usize;
    let mut xml = String::from("<world><group>");
    for i in 0..n {
        let (x, z) = ((i % side) as f32 * 3.0, (i / side) as f32 * 3.0);
        let _ = write!(
            xml,
            "<group><transform><translate x=\"{x}\" y=\"0\" z=\"{z}\"/>"
        );
        if motion != Motion::Still {
            let (period, spin) = if motion == Motion::Distinct {
                (4.0 + i as f32 * 1e-3, 3.0 + i as f32 * 1e-3)
            } else {
                (4.0 + (i % 7) as f32 * 0.3, 3.0)
            };
            let _ = write!(
                xml,
                "<translate time=\"{period}\" align=\"true\"><point x=\"0.8\" y=\"0\" z=\"0\"/>\
                 <point x=\"0\" y=\"0\" z=\"0.8\"/><point x=\"-0.8\" y=\"0\" z=\"0\"/>\
                 <point x=\"0\" y=\"0\" z=\"-0.8\"/></translate><rotate time=\"{spin}\" x=\"0\" y=\"1\" z=\"0\"/>"
            );
        }
        xml.push_str("</transform><models><model file=\"s.3d\"/></models></group>");
    }
    xml.push_str("</group></world>");
    cena_scene::load_str(&xml, &dir.join("grid.xml")).expect("the grid scene is valid")
}

/// The compiled program on the machine's threads ([`cena_scene::EvalPlan`];
/// 4,096 on shared loops is too little work for a second thread).
#[divan::bench(args = [4_096, 100_000])]
fn animated_grid_parallel(bencher: Bencher, n: usize) {
    parallel(bencher, n, Motion::Repeating);
}

/// [`animated_grid_parallel`] with a loop and a spin of its own for every
/// sphere: the arithmetic of every transform, per instance.
#[divan::bench(args = [4_096, 100_000])]
fn animated_grid_parallel_distinct(bencher: Bencher, n: usize) {
    parallel(bencher, n, Motion::Distinct);
}

fn parallel(bencher: Bencher, n: usize, motion: Motion) {
    let dir = tempfile::tempdir().expect("temp dir");
    let scene = grid(dir.path(), n, motion);
    let plan = scene.eval_plan(None);
    let mut out = Vec::new();
    let mut t = 0.0f32;
    bencher.counter(ItemsCount::new(n)).bench_local(|| {
        t += 1.0 / 60.0;
        scene.world_transforms_parallel(divan::black_box(t), &plan, &mut out);
        out.len()
    });
}

#[divan::bench(args = [4_096, 100_000])]
fn animated_grid(bencher: Bencher, n: usize) {
    let dir = tempfile::tempdir().expect("temp dir");
    let scene = grid(dir.path(), n, Motion::Repeating);
    let mut out = Vec::new();
    let mut t = 0.0f32;
    bencher.counter(ItemsCount::new(n)).bench_local(|| {
        t += 1.0 / 60.0;
        scene.world_transforms_into(divan::black_box(t), &mut out);
        out.len()
    });
}

#[divan::bench(args = [4_096, 100_000])]
fn static_grid(bencher: Bencher, n: usize) {
    let dir = tempfile::tempdir().expect("temp dir");
    let scene = grid(dir.path(), n, Motion::Still);
    let mut out = Vec::new();
    bencher.counter(ItemsCount::new(n)).bench_local(|| {
        scene.world_transforms_into(divan::black_box(0.5), &mut out);
        out.len()
    });
}

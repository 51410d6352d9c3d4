//! Frame preparation on the CPU for 4,096 and 100,000 animated instances:
//! culling, level-of-detail and impostor choice, grouping, sorting and the
//! instance upload (`SceneRenderer::prepare_frame`), alone and with the
//! scene evaluation before it (what one frame costs the CPU before any
//! drawing). The scene is the issue-9 grid: `sphere 1 8 8` on 4-point
//! Catmull-Rom loops with align, spinning, all in view: seven periods of
//! loop and one spin, each worked out once per frame, or (`_distinct`)
//! a loop and spin of its own for every sphere. The budget is
//! 150 ns per animated instance per frame, evaluation included.
//!
//! Run with `cargo bench -p cena-render --bench prepare`. It uses the
//! headless adapter (`WGPU_BACKEND` honoured; lavapipe here), or wgpu's
//! noop backend, which it says, where there is none.

use std::fmt::Write;
use std::path::Path;

use cena_render::{Frame, Gpu, LoadSettings, OFFSCREEN_FORMAT, RenderOptions, SceneRenderer};
use divan::Bencher;
use divan::counter::ItemsCount;

fn main() {
    divan::main();
}

/// The grid of `n` animated spheres, 3 units apart, the camera above it;
/// with `distinct`, every sphere has its own loop and spin period.
fn grid(dir: &Path, n: usize, distinct: bool) -> cena_scene::Scene {
    cena_mesh::write_model(&dir.join("s.3d"), &cena_mesh::primitives::sphere(1.0, 8, 8))
        .expect("temp dir is writable");
    let side = (n as f64).sqrt().ceil() as usize;
    let half = side as f32 * 1.5;
    let d = half * 1.1;
    let mut xml = format!(
        "<world><window width=\"1366\" height=\"768\"/><camera>\
         <position x=\"0\" y=\"{d}\" z=\"{d}\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>\
         <up x=\"0\" y=\"1\" z=\"0\"/><projection fov=\"90\" near=\"1\" far=\"{}\"/></camera>\
         <lights><light type=\"point\" posx=\"0\" posy=\"100\" posz=\"0\"/></lights><group>",
        d * 10.0
    );
    for i in 0..n {
        let (x, z) = (
            (i % side) as f32 * 3.0 - half,
            (i / side) as f32 * 3.0 - half,
        );
        let (period, spin) = if distinct {
            (4.0 + i as f32 * 1e-3, 3.0 + i as f32 * 1e-3)
        } else {
            (4.0 + (i % 7) as f32 * 0.3, 3.0)
        };
        let _ = write!(
            xml,
            "<group><transform><translate x=\"{x}\" y=\"0\" z=\"{z}\"/>\
             <translate time=\"{period}\" align=\"true\"><point x=\"0.8\" y=\"0\" z=\"0\"/>\
             <point x=\"0\" y=\"0\" z=\"0.8\"/><point x=\"-0.8\" y=\"0\" z=\"0\"/>\
             <point x=\"0\" y=\"0\" z=\"-0.8\"/></translate>\
             <rotate time=\"{spin}\" x=\"0\" y=\"1\" z=\"0\"/></transform>\
             <models><model file=\"s.3d\"/></models></group>"
        );
    }
    xml.push_str("</group></world>");
    cena_scene::load_str(&xml, &dir.join("grid.xml")).expect("the grid scene is valid")
}

fn device() -> Gpu {
    Gpu::headless().unwrap_or_else(|e| {
        eprintln!("no adapter ({e}); timing on wgpu's noop backend, where uploads copy nothing");
        Gpu::noop().expect("the noop backend")
    })
}

struct Setup {
    gpu: Gpu,
    scene: cena_scene::Scene,
    renderer: SceneRenderer,
    _dir: tempfile::TempDir,
}

fn setup(n: usize) -> Setup {
    setup_grid(n, false)
}

fn setup_grid(n: usize, distinct: bool) -> Setup {
    let dir = tempfile::tempdir().expect("temp dir");
    let scene = grid(dir.path(), n, distinct);
    let gpu = device();
    let renderer = SceneRenderer::new(&gpu, &scene, OFFSCREEN_FORMAT, &LoadSettings::default())
        .expect("the grid loads");
    Setup {
        gpu,
        scene,
        renderer,
        _dir: dir,
    }
}

fn frame(scene: &cena_scene::Scene, t: f32) -> Frame<'static> {
    Frame::from_scene_camera(&scene.camera, 1366.0 / 768.0, t, RenderOptions::default())
}

/// `prepare_frame` alone, on instances evaluated once.
#[divan::bench(args = [4_096, 100_000], sample_count = 30)]
fn prepare(bencher: Bencher, n: usize) {
    let mut s = setup(n);
    let mut instances = Vec::new();
    s.scene.world_transforms_into(1.0, &mut instances);
    let f = frame(&s.scene, 1.0);
    bencher.counter(ItemsCount::new(n)).bench_local(|| {
        let stats = s
            .renderer
            .prepare_frame(&s.gpu, &s.scene, divan::black_box(&instances), &f, 768)
            .expect("the renderer's own scene");
        stats.instances_drawn
    });
}

/// Scene evaluation (on the machine's threads, as `cena bench` and the
/// viewer do) then `prepare_frame`, frame after frame: the CPU's whole
/// share of a frame before encoding, as a frame loop sees it. On a
/// software adapter the GPU's copy of the last upload runs on a CPU thread
/// beside the evaluation and is counted in it; `evaluate_and_prepare_idle`
/// leaves it out.
#[divan::bench(args = [4_096, 100_000], sample_count = 60)]
fn evaluate_and_prepare(bencher: Bencher, n: usize) {
    frame_loop(bencher, setup(n));
}

/// [`evaluate_and_prepare`] with a loop and spin of its own for every
/// sphere, so none is shared.
#[divan::bench(args = [4_096, 100_000], sample_count = 60)]
fn evaluate_and_prepare_distinct(bencher: Bencher, n: usize) {
    frame_loop(bencher, setup_grid(n, true));
}

fn frame_loop(bencher: Bencher, mut s: Setup) {
    let n: usize = s.scene.nodes.iter().map(|node| node.models.len()).sum();
    let mut instances = Vec::new();
    let plan = s.scene.eval_plan(None);
    let mut t = 0.0f32;
    bencher.counter(ItemsCount::new(n)).bench_local(|| {
        t += 1.0 / 60.0;
        cpu_frame(
            &mut s.renderer,
            (&s.gpu, &s.scene),
            &plan,
            &mut instances,
            t,
        )
    });
}

/// [`evaluate_and_prepare`] with each frame started with the GPU idle,
/// untimed: the CPU's share alone (a small frame then starts with the
/// caches and cores cold, which costs it more than the copy did).
#[divan::bench(args = [4_096, 100_000], sample_count = 60, sample_size = 1)]
fn evaluate_and_prepare_idle(bencher: Bencher, n: usize) {
    let mut s = setup(n);
    let mut instances = Vec::new();
    let plan = s.scene.eval_plan(None);
    let mut frames = 0u32;
    let gpu = &s.gpu;
    bencher
        .counter(ItemsCount::new(n))
        .with_inputs(|| {
            let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
            frames += 1;
            frames as f32 / 60.0
        })
        .bench_local_values(|t| {
            cpu_frame(&mut s.renderer, (gpu, &s.scene), &plan, &mut instances, t)
        });
}

/// The CPU's share of one frame at `t`: evaluation by `plan`, then
/// `prepare_frame`.
fn cpu_frame(
    renderer: &mut SceneRenderer,
    (gpu, scene): (&Gpu, &cena_scene::Scene),
    plan: &cena_scene::EvalPlan,
    instances: &mut Vec<cena_scene::Instance>,
    t: f32,
) -> u32 {
    scene.world_transforms_parallel(t, plan, instances);
    let f = frame(scene, t);
    renderer
        .prepare_frame(gpu, scene, instances, &f, 768)
        .expect("the renderer's own scene")
        .instances_drawn
}

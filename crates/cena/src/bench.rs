//! `cena bench`: frame times of a scene without a window (render plus
//! readback, so the GPU's work is inside the measurement), with the CPU's
//! share split into scene evaluation, frame preparation and encoding.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use cena_render::{Frame, FrameStats, Gpu, LoadSettings, Offscreen, RenderOptions, SceneRenderer};

use crate::UsageError;
use crate::cli_args::LookArgs;

/// Arguments of `cena bench`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The scene file.
    pub scene: PathBuf,
    #[arg(long, default_value_t = 1280)]
    pub width: u32,
    #[arg(long, default_value_t = 720)]
    pub height: u32,
    /// Frames measured (after the warm-up).
    #[arg(long, default_value_t = 100)]
    pub frames: u32,
    /// Frames rendered first and not measured.
    #[arg(long, default_value_t = 5)]
    pub warmup: u32,
    /// Scene time of the first frame; each frame advances 1/60 s.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true, value_parser = crate::parse_seconds)]
    pub time: f32,
    /// Keep the scene still (every frame at --time).
    #[arg(long)]
    pub still: bool,
    /// Warn about missing or broken models and measure without them.
    #[arg(long)]
    pub keep_going: bool,
    #[command(flatten)]
    pub look: LookArgs,
    #[command(flatten)]
    pub levers: Levers,
}

/// The renderer's performance levers, each on by default, so a run can
/// measure what each one buys.
#[derive(clap::Args, Debug, Clone, Copy, Default)]
pub struct Levers {
    /// Draw every instance with its own draw call.
    #[arg(long)]
    pub no_instancing: bool,
    /// Draw every instance at full detail.
    #[arg(long)]
    pub no_lod: bool,
    /// Draw in document order instead of nearest first.
    #[arg(long)]
    pub no_sort: bool,
    /// Draw small generator spheres as meshes instead of sphere impostors
    /// (a camera-facing triangle that ray-casts the exact sphere).
    #[arg(long)]
    pub no_impostors: bool,
    /// Light every sphere impostor pixel in full, even far from every
    /// light (where its centre's light direction serves the whole sphere).
    #[arg(long)]
    pub no_far_lighting: bool,
}

impl Levers {
    /// Whether any lever is turned off.
    pub fn any_off(&self) -> bool {
        self.no_instancing
            || self.no_lod
            || self.no_sort
            || self.no_impostors
            || self.no_far_lighting
    }

    /// `options` with these levers applied.
    pub fn apply(&self, mut options: RenderOptions) -> RenderOptions {
        let t = &mut options.tuning;
        t.instancing &= !self.no_instancing;
        t.lod &= !self.no_lod;
        t.sort &= !self.no_sort;
        t.impostors &= !self.no_impostors;
        t.far_lighting &= !self.no_far_lighting;
        options
    }
}

/// One measured frame.
struct Sample {
    total: Duration,
    eval: Duration,
    stats: FrameStats,
    /// The GPU's time for the frame, from timestamp queries.
    gpu: Option<Duration>,
}

/// Runs `cena bench`.
pub fn run(args: Args) -> anyhow::Result<()> {
    if args.frames == 0 || args.width == 0 || args.height == 0 {
        return Err(UsageError("--frames, --width and --height must be at least 1".into()).into());
    }
    let load_start = Instant::now();
    let scene = crate::load_scene(&args.scene, args.keep_going)?;
    let gpu = Gpu::headless()?;
    let settings = LoadSettings {
        keep_going: args.keep_going,
    };
    let mut renderer = SceneRenderer::new(&gpu, &scene, cena_render::OFFSCREEN_FORMAT, &settings)?;
    let target = Offscreen::new(&gpu, args.width, args.height)?;
    let load = load_start.elapsed();
    let camera = args.look.camera(&scene)?;
    let options = args.levers.apply(args.look.options(&gpu, &scene));
    let aspect = args.width as f32 / args.height as f32;
    let mut instances = Vec::new();
    let plan = scene.eval_plan(None);
    let mut timer = crate::gpu_timer::GpuTimer::new(&gpu);
    let mut samples = Vec::with_capacity(args.frames as usize);
    for i in 0..args.warmup + args.frames {
        let t = if args.still {
            args.time
        } else {
            args.time + i as f32 / 60.0
        };
        let frame = Frame::from_scene_camera(&camera, aspect, t, options);
        let start = Instant::now();
        scene.world_transforms_parallel(t, &plan, &mut instances);
        let eval = start.elapsed();
        let timed = timer.as_mut().is_some_and(|t| t.begin(&gpu));
        let stats =
            renderer.render_instances(&gpu, &target.target(), &scene, &instances, &frame)?;
        if let Some(t) = timer.as_mut().filter(|_| timed) {
            t.end(&gpu);
        }
        target.read(&gpu)?;
        let total = start.elapsed();
        // The read waited for the GPU, so the frame's timestamps are back.
        let gpu_ms = timer.as_mut().and_then(|t| t.take_ms(&gpu));
        if i >= args.warmup {
            samples.push(Sample {
                total,
                eval,
                stats,
                gpu: gpu_ms.map(|ms| Duration::from_secs_f64(f64::from(ms) / 1e3)),
            });
        }
    }
    let evaluation = evaluation_line(&plan);
    print!(
        "{}",
        report(
            &args,
            &gpu,
            &scene,
            load,
            (instances.len(), &evaluation),
            &samples
        )
    );
    Ok(())
}

/// How the scene is evaluated: on how many threads, and how much of its
/// animation is shared between nodes (worked out once per frame).
fn evaluation_line(plan: &cena_scene::EvalPlan) -> String {
    let (shared, own) = plan.animated_transforms();
    format!(
        "evaluation: {} thread{}; animated transforms: {shared} shared (worked out once per frame), {own} worked out per node",
        plan.threads(),
        if plan.threads() == 1 { "" } else { "s" }
    )
}

/// The GPU's share: [`cena_view::report::gpu_line`] and, where there is
/// a median, its part of the median frame.
fn gpu_line(gpu: &Gpu, s: &[Sample], median: Duration) -> String {
    let times: Vec<Duration> = s.iter().filter_map(|x| x.gpu).collect();
    match cena_view::report::gpu_line(&times, gpu.caps.timestamps) {
        (line, Some(g)) => format!(
            "{line}; {:.0}% of the median frame",
            100.0 * g.as_secs_f64() / median.as_secs_f64().max(1e-12)
        ),
        (line, None) => line,
    }
}

fn on(b: bool) -> &'static str {
    if b { "on" } else { "off" }
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// The value at fraction `q` of the sorted durations (nearest rank).
fn quantile(sorted: &[Duration], q: f64) -> Duration {
    let i = ((sorted.len() as f64 * q).ceil() as usize).clamp(1, sorted.len()) - 1;
    sorted[i]
}

fn mean(samples: &[Sample], f: impl Fn(&Sample) -> Duration) -> Duration {
    samples.iter().map(f).sum::<Duration>() / samples.len() as u32
}

/// The report; `(instances, evaluation)`: the instance count and
/// [`evaluation_line`].
fn report(
    args: &Args,
    gpu: &Gpu,
    scene: &cena_scene::Scene,
    load: Duration,
    (instances, evaluation): (usize, &str),
    s: &[Sample],
) -> String {
    let mut totals: Vec<Duration> = s.iter().map(|x| x.total).collect();
    totals.sort();
    let median = quantile(&totals, 0.5);
    let p95 = quantile(&totals, 0.95);
    let last = s.last().map(|x| x.stats).unwrap_or_default();
    let eval = mean(s, |x| x.eval);
    let prepare = mean(s, |x| x.stats.cpu_prepare);
    let encode = mean(s, |x| x.stats.cpu_encode);
    let cpu = eval + prepare + encode;
    let o = args.levers.apply(args.look.options(gpu, scene));
    let levels = last
        .instances_per_level
        .iter()
        .map(|n| n.to_string())
        .collect::<Vec<_>>()
        .join("/");
    format!(
        "scene: {} ({}x{}, {}, look {}, msaa {}, {:?}{})\n\
         levers: instancing {}, frustum culling {}, back-face culling {}, sort {}, lod {}, impostors {}, far lighting {}\n\
         load to first frame ready: {:.1} ms\n\
         instances: {} drawn, {} culled; per level of detail {}, impostors {} ({} lit from afar); triangles: {} drawn, {} culled\n\
         draw calls: {} models + {} overlays; lights: {}\n\
         frame (render + readback): median {:.2} ms, p95 {:.2} ms over {} frames\n\
         {}\n\
         {}\n\
         cpu share of the median frame: {:.0}%\n\
         {}\n\
         {:.1} fps\n",
        args.scene.display(),
        args.width,
        args.height,
        gpu.describe(),
        args.look.look_for(scene),
        o.msaa,
        o.shading,
        if o.wireframe { ", wireframe" } else { "" },
        on(o.tuning.instancing),
        on(o.tuning.culling),
        on(o.backface),
        on(o.tuning.sort),
        on(o.tuning.lod && !o.wireframe),
        on(o.tuning.lod && o.tuning.impostors && !o.wireframe && o.msaa <= 1),
        on(o.tuning.far_lighting),
        ms(load),
        last.instances_drawn,
        last.instances_culled,
        levels,
        last.instances_impostor,
        last.instances_impostor_far,
        last.triangles,
        last.triangles_culled,
        last.draw_calls,
        last.overlay_draw_calls,
        last.lights,
        ms(median),
        ms(p95),
        s.len(),
        evaluation,
        cena_view::report::cpu_line(eval, prepare, encode, instances),
        100.0 * cpu.as_secs_f64() / median.as_secs_f64().max(1e-12),
        gpu_line(gpu, s, median),
        1.0 / median.as_secs_f64().max(1e-12),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_use_the_nearest_rank() {
        let v: Vec<Duration> = (1..=100).map(Duration::from_millis).collect();
        assert_eq!(quantile(&v, 0.5), Duration::from_millis(50));
        assert_eq!(quantile(&v, 0.95), Duration::from_millis(95));
        assert_eq!(quantile(&v[..1], 0.95), Duration::from_millis(1));
    }
}

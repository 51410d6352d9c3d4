//! `cena conformance DIR`: renders every course test scene in a folder laid
//! out like the course's and compares each with the screenshot beside it.
//!
//! For each `test_*.xml` under DIR it copies the scene into `OUT/<test>/`,
//! makes the models there with our generator from the commands in the
//! test's script and the XML comments, finds the client area of the
//! screenshot (any window frame, any size) and whether it shows the axes,
//! renders at that size (phases 1–3 as wireframe, the rest lit with
//! Gouraud shading, time 0, no MSAA) and scores the pair. A test that
//! cannot be scored is reported as `not evaluated: file:line:col: why`. The bars are the
//! same for every test, and nothing is tuned per test: a miss is a bug to
//! find in the geometry, the camera, the transforms or the lighting.

mod discover;
mod evaluate;
mod prepare;
mod report;
mod timefit;

use std::path::{Path, PathBuf};

use anyhow::Context;
use cena_render::Gpu;

pub use discover::{Look, TestCase, find_tests};
pub use evaluate::{Bars, LINE_TOLERANCE_PX, Outcome, Score, render_look};
pub use report::table;

use crate::UsageError;

/// Arguments of `cena conformance`.
#[derive(clap::Args, Debug, Clone)]
pub struct Args {
    /// A folder laid out like the course's: test_*.xml scenes (searched
    /// recursively) with their screenshots beside them; or one test's
    /// scene file.
    pub dir: PathBuf,
    /// Where the working copies, renders, diffs, index.html and sheet.png go.
    #[arg(long, default_value = "conformance-out")]
    pub out: PathBuf,
    /// A hint: the client-area size to expect (N for N×N, or WxH) when a
    /// scene has no <window>. The screenshot decides: a client area more
    /// than a few pixels off is rendered at its own size, with a note.
    #[arg(long, default_value = "512", value_parser = parse_size)]
    pub size: (u32, u32),
    /// The GPU backend: auto (Vulkan, else GL), vulkan or gl.
    #[arg(long, value_enum, ignore_case = true, default_value_t = Backend::Auto)]
    pub backend: Backend,
    /// Render every test at this scene time (seconds). Without it, still
    /// scenes render at 0 and animated ones at the time that fits their
    /// screenshot best (a screenshot shows an unknown moment).
    #[arg(long)]
    pub time: Option<f64>,
    /// Shrink every image on sheet.png by this factor (2 halves it).
    #[arg(long, default_value_t = 1)]
    pub sheet_shrink: u32,
}

/// Which wgpu backend renders.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Backend {
    #[default]
    Auto,
    Vulkan,
    Gl,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("expected N or WxH (pixels), found {s:?}");
    let (w, h) = match s.split_once(['x', 'X']) {
        Some((w, h)) => (w, h),
        None => (s, s),
    };
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if w == 0 || h == 0 || w > 8192 || h > 8192 {
        return Err(format!(
            "size {w}x{h} must be between 1 and 8192 pixels a side"
        ));
    }
    Ok((w, h))
}

/// What a whole run produced.
#[derive(Debug)]
pub struct Report {
    pub outcomes: Vec<Outcome>,
    pub bars: Bars,
    /// The adapter that rendered, in words.
    pub device: String,
    pub index_html: PathBuf,
    pub sheet_png: PathBuf,
}

impl Report {
    /// Whether every test met its bar: the command's exit status.
    pub fn all_passed(&self) -> bool {
        self.outcomes.iter().all(|o| o.passes(&self.bars))
    }

    /// The terminal table.
    pub fn table(&self) -> String {
        report::table(&self.outcomes, &self.bars)
    }
}

/// Opens the GPU the backend choice asks for.
pub fn open_gpu(backend: Backend) -> anyhow::Result<Gpu> {
    let backends = match backend {
        Backend::Auto => return Ok(Gpu::headless()?),
        Backend::Vulkan => wgpu::Backends::VULKAN,
        Backend::Gl => wgpu::Backends::GL,
    };
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    desc.backends = backends;
    let instance = wgpu::Instance::new(desc);
    let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::HighPerformance,
        ..Default::default()
    }))
    .with_context(|| format!("no {backend:?} adapter (is Mesa installed?)"))?;
    Ok(Gpu::from_adapter(instance, adapter)?)
}

/// Runs every test under `dir` on `gpu`, writing into `out`.
pub fn run_suite(
    gpu: &Gpu,
    dir: &Path,
    out: &Path,
    size: (u32, u32),
    time: Option<f64>,
    sheet_shrink: u32,
) -> anyhow::Result<Report> {
    let cases = find_tests(dir).with_context(|| format!("cannot read {}", dir.display()))?;
    if cases.is_empty() {
        return Err(no_tests(dir));
    }
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let bar = indicatif::ProgressBar::new(cases.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {msg}")
            .expect("the template is valid"),
    );
    let mut outcomes = Vec::with_capacity(cases.len());
    for case in &cases {
        bar.set_message(case.name.clone());
        outcomes.push(evaluate::run_test(gpu, case, out, size, time));
        bar.inc(1);
    }
    bar.finish_and_clear();
    let bars = Bars::default();
    let device = gpu.describe();
    let index_html = out.join("index.html");
    let sheet_png = out.join("sheet.png");
    report::write_html(out, &outcomes, &bars, &device)?;
    cena_compare::save_png(&report::sheet(&outcomes, &bars, sheet_shrink), &sheet_png)?;
    Ok(Report {
        outcomes,
        bars,
        device,
        index_html,
        sheet_png,
    })
}

fn no_tests(dir: &Path) -> anyhow::Error {
    UsageError(format!(
        "no test_*.xml scenes under {} (expected a folder laid out like the course's)",
        dir.display()
    ))
    .into()
}

/// Runs `cena conformance`.
pub fn run(args: Args) -> anyhow::Result<()> {
    if args.time.is_some_and(|t| !t.is_finite()) {
        return Err(UsageError("--time must be a number of seconds".into()).into());
    }
    let one_scene = args.dir.is_file()
        && args
            .dir
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("xml"));
    if !args.dir.is_dir() && !one_scene {
        return Err(UsageError(format!(
            "{} is neither a folder nor a scene (.xml) file",
            args.dir.display()
        ))
        .into());
    }
    // Checked before the GPU is opened, so a wrong folder is reported fast.
    let cases =
        find_tests(&args.dir).with_context(|| format!("cannot read {}", args.dir.display()))?;
    if cases.is_empty() {
        return Err(no_tests(&args.dir));
    }
    let gpu = open_gpu(args.backend)?;
    tracing::info!("rendering on {}", gpu.describe());
    let report = run_suite(
        &gpu,
        &args.dir,
        &args.out,
        args.size,
        args.time,
        args.sheet_shrink,
    )?;
    print!("{}", report.table());
    println!(
        "wrote {} and {}",
        report.index_html.display(),
        report.sheet_png.display()
    );
    if report.all_passed() {
        Ok(())
    } else {
        let names = |scored: bool| -> Vec<&str> {
            report
                .outcomes
                .iter()
                .filter(|o| o.score.is_ok() == scored && !o.passes(&report.bars))
                .map(|o| o.case.name.as_str())
                .collect()
        };
        let (failed, unscored) = (names(true), names(false));
        let mut parts = Vec::new();
        if !failed.is_empty() {
            parts.push(format!(
                "{} test(s) missed their bar: {}",
                failed.len(),
                failed.join(", ")
            ));
        }
        if !unscored.is_empty() {
            parts.push(format!(
                "{} could not be evaluated: {}",
                unscored.len(),
                unscored.join(", ")
            ));
        }
        anyhow::bail!("{}", parts.join("; "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_as_square_or_pair() {
        assert_eq!(parse_size("512"), Ok((512, 512)));
        assert_eq!(parse_size("800x600"), Ok((800, 600)));
        assert!(parse_size("0").is_err());
        assert!(parse_size("12y").unwrap_err().contains("WxH"));
    }
}

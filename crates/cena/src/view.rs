//! `cena view`: the interactive viewer (also the course form `engine SCENE.xml`).
//!
//! The window renders through the same `cena_render::SceneRenderer` as
//! `cena render`, so what you see is what the headless path writes. With
//! `--frames N` the run is deterministic: frame k is drawn at scene time
//! `--time + k/60` s (frames count from 0), whatever the wall clock does.
//!
//! The viewer itself (cameras, keys, mouse, picking, the panel and help)
//! is `cena-view`'s, shared with the browser; what stays here is what
//! needs the platform: the window and the blocking GPU start (`app.rs`),
//! hot reload (`hot_reload.rs`), screenshots, input scripts, the
//! `--report-fps` report, and edit mode, which reads and writes the scene
//! files (`edit*.rs`, plugged into the viewer as its `Extension`).

mod app;
mod edit;
mod edit_gizmo;
mod edit_panel;
mod edit_points;
mod edit_props;
mod edit_script;
pub mod hot_reload;
pub mod input_script;
mod present;
mod screenshot;
mod scripted;
mod shm_worker;

use cena_view::{keymap, picking};
pub use present::PresentMode;

/// The native viewer: `cena-view`'s, with edit mode.
type Viewer = cena_view::Viewer<edit::Editor>;

use anyhow::Context as _;
use std::path::PathBuf;

/// Arguments of `cena view`.
#[derive(clap::Args, Debug, Clone)]
pub struct Args {
    /// The scene file (course `<world>` or 2021 `<scene>` XML).
    pub scene: PathBuf,
    /// Draw this many frames and exit; time then advances 1/60 s a frame.
    #[arg(long, value_name = "N")]
    pub frames: Option<u64>,
    /// Save the last frame shown (with the panel, if open) as PNG on exit.
    #[arg(long, value_name = "PNG")]
    pub screenshot: Option<PathBuf>,
    /// Save what the window shows on exit as PNG, read back from the
    /// window system (X11) rather than drawn again: checks the present path.
    #[arg(long, value_name = "PNG")]
    pub window_shot: Option<PathBuf>,
    /// Play input events from a file (see docs/viewer.md for the format).
    #[arg(long, value_name = "FILE")]
    pub script: Option<PathBuf>,
    /// Draw as fast as possible instead of at the display's refresh rate.
    #[arg(long)]
    pub no_vsync: bool,
    /// How frames reach the window: `auto` draws offscreen and copies
    /// through shared memory on a software adapter under X11 (faster there:
    /// docs/performance.md), and uses the swap chain otherwise.
    #[arg(long, value_enum, default_value_t = PresentMode::Auto)]
    pub present: PresentMode,
    /// Print frame-time statistics on exit.
    #[arg(long)]
    pub report_fps: bool,
    /// Scene time in seconds at the first frame.
    #[arg(long, value_name = "SECONDS", default_value_t = 0.0, allow_negative_numbers = true, value_parser = crate::parse_seconds)]
    pub time: f32,
    /// Warn about missing or broken models and show the scene without them.
    #[arg(long)]
    pub keep_going: bool,
    /// Window width (default: the scene's <window>, else 800); with
    /// engine's --render, the image's.
    #[arg(long)]
    pub width: Option<u32>,
    /// Window height (default: the scene's <window>, else 600); with
    /// engine's --render, the image's.
    #[arg(long)]
    pub height: Option<u32>,
    /// How the first frame looks (the keys toggle these afterwards).
    #[command(flatten)]
    pub look: crate::cli_args::LookArgs,
    /// The renderer's performance levers, as `cena bench` takes them, so
    /// the window can be measured with each one off.
    #[command(flatten)]
    pub levers: crate::bench::Levers,
}

/// Opens the viewer and returns when its window closes.
pub fn run(args: Args) -> anyhow::Result<()> {
    if args.time < 0.0 {
        return Err(crate::UsageError(format!(
            "--time {}: expected a number of seconds, 0 or more",
            args.time
        ))
        .into());
    }
    if let Some(path) = &args.screenshot {
        crate::png_output::check_png_output("--screenshot", path)?;
    }
    if let Some(path) = &args.window_shot {
        crate::png_output::check_png_output("--window-shot", path)?;
    }
    if args.frames == Some(0) {
        return Err(crate::UsageError("--frames 0: expected at least 1 frame".into()).into());
    }
    let script = args
        .script
        .as_deref()
        .map(input_script::Script::load)
        .transpose()?;
    if let (Some(s), Some(n)) = (&script, args.frames) {
        for e in s.events.iter().filter(|e| e.frame >= n) {
            eprintln!(
                "warning: script line {}: frame {} is past the last frame ({}); it will not run",
                e.line,
                e.frame,
                n - 1
            );
        }
    }
    for (flag, side) in [("--width", args.width), ("--height", args.height)] {
        if let Some(n) = side.filter(|n| !(1..=16_384).contains(n)) {
            return Err(crate::UsageError(format!(
                "{flag} {n}: expected a window side from 1 to 16384 pixels"
            ))
            .into());
        }
    }
    let mut scene = cena_scene::load(&args.scene).map_err(|e| anyhow::anyhow!(e.render()))?;
    crate::logging::print_scene_warnings(&scene);
    if let Some(w) = args.width {
        scene.window.width = w;
    }
    if let Some(h) = args.height {
        scene.window.height = h;
    }
    let settings = app::Settings {
        scene_path: args.scene.clone(),
        frames: args.frames,
        screenshot: args.screenshot.clone(),
        window_shot: args.window_shot.clone(),
        script,
        vsync: !args.no_vsync,
        present: args.present,
        report_fps: args.report_fps,
        time: args.time,
        keep_going: args.keep_going,
        look: args.look.clone(),
        levers: args.levers,
    };
    // winit's own error names its source file; the user needs the remedy.
    let event_loop = winit::event_loop::EventLoop::new().map_err(|e| {
        tracing::debug!("winit: {e}");
        anyhow::anyhow!(
            "cannot open a window: no display (set DISPLAY, run under xvfb-run, or use `cena render`)"
        )
    })?;
    let mut app = app::App::new(settings, scene);
    event_loop
        .run_app(&mut app)
        .context("the window's event loop failed")?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

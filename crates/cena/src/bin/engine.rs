//! `engine SCENE.xml`: the course's engine command. It opens the
//! interactive viewer; with `--render OUT.png` it draws the scene headless
//! instead, through the same code as `cena render`.

use clap::Parser;
use std::path::PathBuf;

use cena::{render_cmd, view};

#[derive(Parser)]
#[command(
    name = "engine",
    version,
    about = "Show a scene file in the viewer, or render it to PNG with --render"
)]
struct Cli {
    /// Print more detail (backend choice, timings); repeat for more.
    #[arg(short, long, action = clap::ArgAction::Count)]
    verbose: u8,
    /// Render headless to this PNG (or %d pattern, with --frames) instead of opening a window.
    #[arg(long, value_name = "PNG")]
    render: Option<PathBuf>,
    /// Frames per second of scene time for --render --frames (in the
    /// window, --frames advances 1/60 s a frame).
    #[arg(long, default_value_t = 30.0, requires = "render")]
    fps: f32,
    #[command(flatten)]
    view: view::Args,
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    if cli.render.is_some() {
        cena::headless_process();
    }
    cena::logging::init(cli.verbose);
    let result = match cli.render {
        Some(output) => render(output, cli.fps, cli.view),
        None => view::run(cli.view),
    };
    cena::exit_code(result)
}

/// `--render`: the viewer's options that make sense headless go to `cena render`.
fn render(output: PathBuf, fps: f32, v: view::Args) -> anyhow::Result<()> {
    let window_only = [
        (v.screenshot.is_some(), "--screenshot"),
        (v.script.is_some(), "--script"),
        (v.no_vsync, "--no-vsync"),
        (v.report_fps, "--report-fps"),
        (v.window_shot.is_some(), "--window-shot"),
        (v.present != view::PresentMode::Auto, "--present"),
        (
            v.levers.any_off(),
            "a lever flag (--no-lod, --no-impostors, …)",
        ),
    ];
    if let Some((_, flag)) = window_only.iter().find(|(set, _)| *set) {
        return Err(cena::UsageError(format!(
            "{flag} is for the window; with --render the image goes to {}",
            output.display()
        ))
        .into());
    }
    let frames = v
        .frames
        .map(|n| {
            u32::try_from(n).map_err(|_| cena::UsageError(format!("--frames {n}: too many frames")))
        })
        .transpose()?;
    render_cmd::run(render_cmd::Args {
        scene: v.scene,
        output,
        time: v.time,
        width: v.width,
        height: v.height,
        look: v.look,
        frames,
        fps,
        keep_going: v.keep_going,
        output_flag: "--render",
    })
}

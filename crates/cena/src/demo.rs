//! `cena demo`: the solar system, the first thing a newcomer runs. With a
//! display it opens the interactive viewer; without one (a server, CI, an
//! SSH session) it renders a PNG instead and says where it went, so the
//! command never just fails for want of a window.

use std::path::{Path, PathBuf};

use anyhow::Context as _;

use crate::UsageError;
use crate::cli_args::LookArgs;
use crate::headless::{RenderRequest, image_size, render_scene_to_image};

/// The demo scene, relative to the workspace root.
const SCENE: &str = "scenes/solar-system.xml";

/// Where the README image is taken: the comet is near perihelion.
const DEFAULT_TIME: f32 = 30.0;

/// Arguments of `cena demo`.
#[derive(clap::Args, Debug, Clone)]
pub struct Args {
    /// The scene to show instead of the solar system.
    #[arg(long, value_name = "XML")]
    pub scene: Option<PathBuf>,
    /// Render to this PNG even when a display is available.
    #[arg(short, long, value_name = "PNG")]
    pub output: Option<PathBuf>,
    /// Render a PNG (demo.png unless --output) instead of opening the viewer.
    #[arg(long)]
    pub png: bool,
    /// Scene time in seconds: the viewer starts here, the PNG shows it.
    #[arg(long, value_name = "SECONDS", default_value_t = DEFAULT_TIME, allow_negative_numbers = true, value_parser = crate::parse_seconds)]
    pub time: f32,
    /// Window or PNG width (default: the scene's <window>).
    #[arg(long)]
    pub width: Option<u32>,
    /// Window or PNG height (default: the scene's <window>).
    #[arg(long)]
    pub height: Option<u32>,
}

/// Whether [`run`] will render a PNG rather than open the viewer.
pub fn renders_png(args: &Args) -> bool {
    args.png || args.output.is_some() || display().is_none()
}

/// Runs the demo: the viewer when there is a display and no PNG was asked
/// for, else a render.
pub fn run(args: Args) -> anyhow::Result<()> {
    if args.time < 0.0 {
        return Err(UsageError(format!(
            "--time {}: expected a number of seconds, 0 or more",
            args.time
        ))
        .into());
    }
    let scene = match &args.scene {
        Some(s) => s.clone(),
        None => find_scene()?,
    };
    let wants_png = args.png || args.output.is_some();
    match display() {
        Some(_) if !wants_png => open_viewer(&scene, &args),
        found => {
            let out = args
                .output
                .clone()
                .unwrap_or_else(|| PathBuf::from("demo.png"));
            let (w, h) = render_png(&scene, &out, &args)?;
            let why = match found {
                Some(_) => "as asked".to_string(),
                None => format!("because there is no display ({})", no_display_reason()),
            };
            println!(
                "Rendered {} at t = {} s to {} ({w}×{h}), {why}.",
                scene.display(),
                args.time,
                out.display()
            );
            if found.is_none() {
                println!(
                    "On a desktop, `cena demo` opens the interactive viewer instead \
                     (or run it under xvfb-run to try the viewer here)."
                );
            }
            Ok(())
        }
    }
}

/// The demo scene: next to the sources this binary was built from, then
/// beside the executable (an unpacked release), then in the current folder.
pub fn find_scene() -> anyhow::Result<PathBuf> {
    let mut tried = Vec::new();
    for dir in install_roots() {
        let candidate = dir.join(SCENE);
        if candidate.is_file() {
            return Ok(tidy_path(&candidate));
        }
        tried.push(candidate);
    }
    let list: Vec<String> = tried.iter().map(|p| p.display().to_string()).collect();
    Err(UsageError(format!(
        "cannot find the demo scene; looked for {} (pass --scene FILE.xml)",
        list.join(", ")
    ))
    .into())
}

/// `path` as a person would write it in a message: without `..` detours
/// through the source tree, and relative to the current folder when it is
/// inside it (`scenes/solar-system.xml`, not
/// `crates/cena/../../scenes/solar-system.xml`).
pub fn tidy_path(path: &Path) -> PathBuf {
    let Ok(full) = path.canonicalize() else {
        return path.to_path_buf();
    };
    std::env::current_dir()
        .ok()
        .and_then(|cwd| cwd.canonicalize().ok())
        .and_then(|cwd| full.strip_prefix(cwd).ok().map(Path::to_path_buf))
        .filter(|rel| !rel.as_os_str().is_empty())
        .unwrap_or(full)
}

/// Where this binary's shipped files may be: the sources it was built
/// from, beside the executable (`target/<profile>/cena` → the workspace;
/// `<prefix>/bin/cena` → `<prefix>/share/cena`), then the current folder.
/// The demo scene and `cena web`'s browser build are looked for here.
pub(crate) fn install_roots() -> Vec<PathBuf> {
    let mut roots = vec![Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")];
    if let Ok(exe) = std::env::current_exe() {
        // target/<profile>/cena → the workspace; <prefix>/bin/cena → <prefix>/share/cena.
        for up in exe.ancestors().skip(1).take(3) {
            roots.push(up.to_path_buf());
            roots.push(up.join("share/cena"));
        }
    }
    roots.push(PathBuf::from("."));
    roots
}

/// The display the viewer would open, if any. On Linux and the BSDs winit
/// needs an X server (`DISPLAY`) or Wayland; macOS and Windows always have one.
fn display() -> Option<String> {
    if cfg!(any(target_os = "macos", target_os = "windows")) {
        return Some("desktop".into());
    }
    ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .find_map(|v| std::env::var(v).ok().filter(|s| !s.is_empty()))
}

fn no_display_reason() -> &'static str {
    "DISPLAY and WAYLAND_DISPLAY are not set"
}

fn open_viewer(scene: &Path, args: &Args) -> anyhow::Result<()> {
    println!(
        "Opening {} in the viewer (F1 for help, Esc to quit).",
        scene.display()
    );
    crate::view::run(crate::view::Args {
        scene: scene.to_path_buf(),
        frames: None,
        screenshot: None,
        window_shot: None,
        script: None,
        no_vsync: false,
        present: crate::view::PresentMode::Auto,
        report_fps: false,
        time: args.time,
        keep_going: false,
        width: args.width,
        height: args.height,
        look: LookArgs::default(),
        levers: crate::bench::Levers::default(),
    })
}

/// Renders the scene at `args.time` to `out`; returns the image size.
fn render_png(scene_path: &Path, out: &Path, args: &Args) -> anyhow::Result<(u32, u32)> {
    let scene = cena_scene::load(scene_path)?;
    crate::logging::print_scene_warnings(&scene);
    let (width, height) = image_size(&scene, args.width, args.height)?;
    let gpu = cena_render::Gpu::headless().context(
        "cannot render the demo: no GPU adapter (on Linux, install mesa-vulkan-drivers)",
    )?;
    let req = RenderRequest {
        width,
        height,
        time: args.time,
        look: LookArgs::default(),
        keep_going: false,
    };
    let image = render_scene_to_image(&gpu, &scene, &req)?;
    crate::png_output::write_png_atomic(&image, out)?;
    Ok((width, height))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_demo_scene_is_found_from_the_sources() {
        let p = find_scene().expect("scenes/solar-system.xml is committed");
        assert!(p.ends_with(SCENE), "{}", p.display());
    }

    #[test]
    fn a_path_through_the_sources_is_tidied() {
        let roundabout = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../..")
            .join(SCENE);
        let tidy = tidy_path(&roundabout);
        assert!(tidy.ends_with(SCENE), "{}", tidy.display());
        assert!(
            !tidy
                .components()
                .any(|c| c == std::path::Component::ParentDir),
            "{} still has a `..`",
            tidy.display()
        );
    }
}

//! The cena application: CLI subcommands shared by the `cena`, `generator`
//! and `engine` binaries.

pub mod bench;
pub mod cli_args;
pub mod conformance;
pub mod demo;
pub mod export;
pub mod generate;
mod gpu_timer;
pub mod headless;
pub mod inspect;
pub mod logging;
pub mod png_output;
pub mod render_cmd;
pub mod view;
pub mod web_cmd;
pub mod web_serve;

pub use cena_cli::{UsageError, exit_code, missing_folder};

/// A `--time` in seconds: any number an `f32` holds (clap alone would turn
/// `1e300` into infinity and let the command fail later, far from the cause).
/// Keeps Mesa's Vulkan device-selection layer out of a headless run.
///
/// That implicit layer orders GPUs by the display server's, so it connects
/// to Wayland (and X11) even for an offscreen render; without
/// `XDG_RUNTIME_DIR` (CI, containers, ssh) libwayland then prints
/// "error: XDG_RUNTIME_DIR is invalid or not set" for a command that
/// succeeds. A headless command has no display to match, so the layer has
/// nothing to do; its manifest's own switch turns it off. The viewer keeps
/// it (it picks the GPU that drives the screen).
///
/// Call it first thing in `main`, before any thread starts: setting the
/// environment is only sound while the process has one thread.
pub fn headless_process() {
    if std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: called from `main` before any other thread exists, so no
        // other code can read or write the environment concurrently.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}

pub fn parse_seconds(s: &str) -> Result<f32, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("expected a number of seconds, found {s:?}"))?;
    let t = v as f32;
    if t.is_finite() {
        Ok(t)
    } else if v.is_nan() {
        Err(format!("expected a number of seconds, found {s}"))
    } else {
        Err(format!(
            "expected a number of seconds, found {s}, which is too large (at most about 3.4e38)"
        ))
    }
}

/// Loads a scene for `render`, `export` and `bench` and prints its
/// warnings; with `keep_going` a missing model is left to the command to
/// warn about and skip, not an error here.
pub fn load_scene(path: &std::path::Path, keep_going: bool) -> anyhow::Result<cena_scene::Scene> {
    let opts = cena_scene::LoadOptions {
        check_files: !keep_going,
    };
    let scene = load_timed(path, &opts)?;
    logging::print_scene_warnings(&scene);
    if scene.nodes.iter().all(|n| n.models.is_empty()) {
        // Not an error (a lights-and-sky scene is valid), but an empty
        // picture with no word of why is the usual result of a misplaced
        // <models> or a typo in its tag.
        eprintln!(
            "{}: warning: the scene has no models, so only the background{} is drawn \
             (models go in <models><model file=\"…\"/></models> inside a <group>)",
            path.display(),
            if scene.skybox.is_some() {
                " and the skybox"
            } else {
                ""
            }
        );
    }
    Ok(scene)
}

/// Loads a scene under the process's budget (`--max-instances`), printing
/// with `-v` where the time went: reading the file, parsing it and its
/// includes, building the scene.
pub fn load_timed(
    path: &std::path::Path,
    opts: &cena_scene::LoadOptions,
) -> Result<cena_scene::Scene, cena_scene::SceneError> {
    let mut stats = cena_scene::LoadStats::default();
    let limits = cena_scene::Limits::process_default();
    let scene = cena_scene::load_with_stats(path, opts, &limits, &mut stats)?;
    tracing::info!(
        "load: read {:.1} ms, parse {:.1} ms ({} file(s), {} bytes), build {:.1} ms ({} groups, {} instances)",
        ms(stats.read),
        ms(stats.parse),
        stats.files,
        stats.bytes,
        ms(stats.build),
        stats.groups,
        stats.instances
    );
    Ok(scene)
}

/// A duration in milliseconds, for `-v` lines.
pub fn ms(d: std::time::Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

//! `cena render` (and `engine SCENE --render OUT.png`): a scene drawn
//! headless to PNG, one frame or an animation. The single-frame render that
//! other commands share is [`crate::headless`]; the flags they share are
//! [`crate::cli_args`].

use std::path::PathBuf;

use cena_render::{Frame, Gpu, LoadSettings, Offscreen, SceneRenderer};

use crate::UsageError;
use crate::cli_args::LookArgs;
use crate::headless::image_size;
use crate::png_output::{Pattern, check_png_output, write_png_atomic};

/// Arguments of `cena render`.
#[derive(clap::Args, Debug, Clone)]
pub struct Args {
    /// The scene file (`<world>` or 2021 `<scene>` XML).
    pub scene: PathBuf,
    /// Output PNG; with --frames, a pattern such as out_%04d.png.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Scene time in seconds (the first frame's, with --frames).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true, value_parser = crate::parse_seconds)]
    pub time: f32,
    /// Image width (default: the scene's <window>, else 800).
    #[arg(long)]
    pub width: Option<u32>,
    /// Image height (default: the scene's <window>, else 600).
    #[arg(long)]
    pub height: Option<u32>,
    #[command(flatten)]
    pub look: LookArgs,
    /// Render this many frames, numbered, into the --output pattern.
    #[arg(long)]
    pub frames: Option<u32>,
    /// Frames per second of scene time, with --frames.
    #[arg(long, default_value_t = 30.0)]
    pub fps: f32,
    /// Warn about missing or broken models and render without them.
    #[arg(long)]
    pub keep_going: bool,
    /// The option that gave `output`, for messages (`engine` calls it
    /// `--render`).
    #[arg(skip = "--output")]
    pub output_flag: &'static str,
}

/// Runs `cena render`.
pub fn run(args: Args) -> anyhow::Result<()> {
    check_args(&args)?;
    // With --keep-going, missing models are the renderer's warning, not the loader's error.
    let scene = crate::load_scene(&args.scene, args.keep_going)?;
    let (width, height) = image_size(&scene, args.width, args.height)?;
    let camera = args.look.camera(&scene)?;
    let gpu = Gpu::headless()?;
    tracing::info!("rendering on {}", gpu.describe());
    let settings = LoadSettings {
        keep_going: args.keep_going,
    };
    let upload = std::time::Instant::now();
    let mut renderer = SceneRenderer::new(&gpu, &scene, cena_render::OFFSCREEN_FORMAT, &settings)?;
    tracing::info!(
        "upload: {:.1} ms (meshes, textures, pipelines)",
        crate::ms(upload.elapsed())
    );
    // Too big for this adapter is the command line's fault: exit 2.
    let target = Offscreen::new(&gpu, width, height).map_err(|e| match e {
        cena_render::RenderError::BadSize { .. } => {
            anyhow::Error::new(UsageError(format!("--width/--height: {e}")))
        }
        other => anyhow::Error::new(other),
    })?;
    let options = args.look.options(&gpu, &scene);
    let aspect = width as f32 / height as f32;
    let frame_at = |t| Frame::from_scene_camera(&camera, aspect, t, options);
    match args.frames {
        None => {
            let frame = std::time::Instant::now();
            target.render(&gpu, &mut renderer, &scene, &frame_at(args.time))?;
            let image = target.read(&gpu)?;
            tracing::info!(
                "evaluate and draw: {:.1} ms (the frame, read back)",
                crate::ms(frame.elapsed())
            );
            write_png_atomic(&image, &args.output)
        }
        Some(n) => {
            let pattern = Pattern::parse(&args.output.to_string_lossy())
                .expect("check_args refuses --frames without a numbered output");
            let bar = indicatif::ProgressBar::new(n as u64);
            bar.set_style(
                indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames {eta}")
                    .expect("the template is valid"),
            );
            for i in 0..n {
                let t = args.time + i as f32 / args.fps;
                target.render(&gpu, &mut renderer, &scene, &frame_at(t))?;
                write_png_atomic(&target.read(&gpu)?, &pattern.path(i))?;
                bar.inc(1);
            }
            bar.finish_and_clear();
            Ok(())
        }
    }
}

/// "an --output", "a --render".
fn article(flag: &str) -> &'static str {
    if flag.starts_with("--o") { "an" } else { "a" }
}

fn check_args(args: &Args) -> anyhow::Result<()> {
    if let Some(n) = args.frames {
        if n == 0 {
            return Err(UsageError("--frames must be at least 1".into()).into());
        }
        if !(args.fps.is_finite() && args.fps > 0.0) {
            return Err(UsageError(format!("--fps must be positive, got {}", args.fps)).into());
        }
    }
    let flag = args.output_flag;
    let first = match (args.frames, Pattern::parse(&args.output.to_string_lossy())) {
        (Some(_), Some(p)) => {
            p.check(flag)?;
            p.path(0)
        }
        (Some(_), None) => {
            return Err(UsageError(format!(
                "--frames needs {} {flag} pattern such as out_%04d.png, got {}",
                article(flag),
                args.output.display()
            ))
            .into());
        }
        (None, Some(_)) => {
            tracing::warn!(
                "{flag} {} has a frame-number placeholder but --frames is not given: \
                 writing one image with that very name",
                args.output.display()
            );
            args.output.clone()
        }
        (None, None) => args.output.clone(),
    };
    check_png_output(flag, &first)?;
    Ok(())
}

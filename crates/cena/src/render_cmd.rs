//! `cena render`: a scene drawn headless to PNG, one frame or an animation.
//! The same code serves `engine SCENE --render OUT.png`, the conformance
//! run and the demo, through [`render_scene_to_image`].

mod output;

use std::path::PathBuf;

use cena_render::{
    Frame, Gpu, LoadSettings, Offscreen, RenderOptions, SceneRenderer, Shading, Tuning,
};
use cena_scene::{Look, Scene};
use glam::Vec3;

pub use output::{Pattern, check_png_output, write_png_atomic};

use crate::UsageError;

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

/// The look of a render: shared by `render`, `bench` and `engine --render`.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct LookArgs {
    /// White edges of front-facing triangles, unlit (the phase 1–3 look).
    #[arg(long)]
    pub wireframe: bool,
    /// X red, Y green, Z blue lines through the origin.
    #[arg(long)]
    pub axes: bool,
    /// Draw the Catmull-Rom paths of animated translations.
    #[arg(long)]
    pub curves: bool,
    /// Draw a short line along each vertex normal.
    #[arg(long)]
    pub normals: bool,
    /// Draw each model's bounding box.
    #[arg(long)]
    pub bounds: bool,
    /// The fixed-function state to draw with: 2021 (the 2021 engine's: global
    /// ambient 0.2, normals not renormalised, nearest-mipmap-linear), course
    /// (the course references': global ambient 1, rescaled normals, linear)
    /// or modern (per-pixel, trilinear, renormalised). Default: the
    /// dialect's (<scene> 2021, <world> course).
    #[arg(long, value_parser = parse_look)]
    pub look: Option<Look>,
    /// Per-vertex (gouraud, as the course references) or per-pixel (phong)
    /// lighting, instead of the look's.
    #[arg(long, value_enum, ignore_case = true)]
    pub shading: Option<ShadingArg>,
    /// Multisampling: 1 or 4 (default 1 on software adapters, else 4).
    #[arg(long, value_parser = clap::builder::PossibleValuesParser::new(["1", "4"]))]
    pub msaa: Option<String>,
    /// Do not draw the scene's skybox.
    #[arg(long)]
    pub no_skybox: bool,
    /// Show each model's colour unlit.
    #[arg(long)]
    pub no_lighting: bool,
    /// Draw back faces too.
    #[arg(long)]
    pub no_backface_culling: bool,
    /// Draw every instance, even those outside the view.
    #[arg(long)]
    pub no_frustum_culling: bool,
    /// Sample textures at full size only (closest to the course screenshots).
    #[arg(long)]
    pub no_mipmaps: bool,
    /// Background colour as R,G,B in 0–1.
    #[arg(long, value_parser = parse_colour)]
    pub background: Option<Vec3>,
    /// Camera position X,Y,Z instead of the scene's.
    #[arg(long, value_parser = parse_vec3)]
    pub camera_position: Option<Vec3>,
    /// Camera look-at point X,Y,Z instead of the scene's.
    #[arg(long, value_parser = parse_vec3)]
    pub camera_look_at: Option<Vec3>,
    /// Vertical field of view in degrees instead of the scene's (between 0 and 180).
    #[arg(long, value_parser = parse_fov, allow_negative_numbers = true)]
    pub fov: Option<f32>,
}

#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ShadingArg {
    #[default]
    Gouraud,
    Phong,
}

fn parse_look(s: &str) -> Result<Look, String> {
    s.parse::<Look>().map_err(|e| e.to_string())
}

fn parse_vec3(s: &str) -> Result<Vec3, String> {
    let parts: Vec<f32> = s
        .split(',')
        .map(|p| p.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("expected X,Y,Z numbers, found {s:?}"))?;
    match parts[..] {
        [x, y, z] if parts.iter().all(|v| v.is_finite()) => Ok(Vec3::new(x, y, z)),
        _ => Err(format!("expected three numbers X,Y,Z, found {s:?}")),
    }
}

/// A field of view the projection can use: the scene file's own rule.
fn parse_fov(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(f) if f > 0.0 && f < 180.0 => Ok(f),
        Ok(_) => Err(format!(
            "expected a vertical field of view between 0 and 180 degrees, found {s}"
        )),
        Err(_) => Err(format!("expected a number of degrees, found {s:?}")),
    }
}

/// A background colour, R,G,B each in 0–1 (as in the 2021 dialect; not
/// 0–255, which would be clamped to white without a word).
fn parse_colour(s: &str) -> Result<Vec3, String> {
    let expected =
        format!("expected a colour as R,G,B, each from 0 to 1 (such as 0.1,0.1,0.2), found {s:?}");
    let c = parse_vec3(s).map_err(|_| expected.clone())?;
    if c.min_element() < 0.0 || c.max_element() > 1.0 {
        return Err(expected);
    }
    Ok(c)
}

impl LookArgs {
    /// The look in force for `scene`: `--look`, else its dialect's.
    pub fn look_for(&self, scene: &Scene) -> Look {
        self.look
            .unwrap_or_else(|| Look::for_dialect(scene.dialect))
    }

    /// The renderer options these flags ask for on `gpu`, for `scene`
    /// (whose dialect picks the look unless `--look` names one).
    pub fn options(&self, gpu: &Gpu, scene: &Scene) -> RenderOptions {
        let msaa = self
            .msaa
            .as_deref()
            .and_then(|m| m.parse().ok())
            .unwrap_or_else(|| gpu.default_msaa());
        let bg = self.background.unwrap_or(Vec3::ZERO);
        let mut o = RenderOptions {
            wireframe: self.wireframe,
            axes: self.axes,
            curves: self.curves,
            normals: self.normals,
            bounds: self.bounds,
            lighting: !self.no_lighting,
            msaa,
            skybox: !self.no_skybox,
            background: [bg.x, bg.y, bg.z, 1.0],
            backface: !self.no_backface_culling,
            mipmaps: !self.no_mipmaps,
            tuning: Tuning {
                culling: !self.no_frustum_culling,
                ..Tuning::default()
            },
            ..RenderOptions::default()
        }
        .with_look(self.look_for(scene).rules(scene.dialect));
        if let Some(shading) = self.shading {
            o.shading = match shading {
                ShadingArg::Gouraud => Shading::Gouraud,
                ShadingArg::Phong => Shading::Phong,
            };
        }
        o
    }

    /// The scene's camera with the overrides applied; a usage error when
    /// they leave it looking nowhere (position on its look-at point), which
    /// the scene file's own camera is refused for too.
    pub fn camera(&self, scene: &Scene) -> anyhow::Result<cena_scene::Camera> {
        let mut c = scene.camera;
        if let Some(p) = self.camera_position {
            c.position = p;
        }
        if let Some(p) = self.camera_look_at {
            c.look_at = p;
        }
        if let Some(f) = self.fov {
            c.fov_deg = f;
        }
        if (self.camera_position.is_some() || self.camera_look_at.is_some())
            && c.position == c.look_at
        {
            return Err(UsageError(format!(
                "--camera-position and --camera-look-at leave the camera at the point it looks at \
                 ({}, {}, {}); expected two different points",
                c.position.x, c.position.y, c.position.z
            ))
            .into());
        }
        Ok(c)
    }
}

/// One render of a loaded scene: size, time, look.
#[derive(Debug, Clone)]
pub struct RenderRequest {
    pub width: u32,
    pub height: u32,
    pub time: f32,
    pub look: LookArgs,
    pub keep_going: bool,
}

/// Renders `scene` once on `gpu`, for callers that render many scenes with
/// one device (conformance, demo, tests).
pub fn render_scene_to_image(
    gpu: &Gpu,
    scene: &Scene,
    req: &RenderRequest,
) -> anyhow::Result<image::RgbaImage> {
    let settings = LoadSettings {
        keep_going: req.keep_going,
    };
    let mut renderer = SceneRenderer::new(gpu, scene, cena_render::OFFSCREEN_FORMAT, &settings)?;
    let camera = req.look.camera(scene)?;
    let aspect = req.width as f32 / req.height.max(1) as f32;
    let frame = Frame::from_scene_camera(&camera, aspect, req.time, req.look.options(gpu, scene));
    Ok(cena_render::render_to_image(
        gpu,
        &mut renderer,
        scene,
        (req.width, req.height),
        &frame,
    )?)
}

/// The image size: flags, else the scene's <window> (800×600 when absent).
/// A zero side is the user's mistake (a usage error), not a render failure.
pub fn image_size(
    scene: &Scene,
    width: Option<u32>,
    height: Option<u32>,
) -> anyhow::Result<(u32, u32)> {
    let width = width.unwrap_or(scene.window.width);
    let height = height.unwrap_or(scene.window.height);
    if width == 0 || height == 0 {
        return Err(UsageError(format!("image size {width}x{height} must be at least 1x1")).into());
    }
    Ok((width, height))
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
            target.render(&gpu, &mut renderer, &scene, &frame_at(args.time));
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
                target.render(&gpu, &mut renderer, &scene, &frame_at(t));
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

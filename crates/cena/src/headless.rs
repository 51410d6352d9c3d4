//! One headless render of a loaded scene, for the commands that draw
//! pictures without a window and for the tests: `render`, `demo --png`,
//! `conformance`. `cena render` itself adds frames and output patterns.

use cena_render::{Frame, Gpu, LoadSettings, SceneRenderer};
use cena_scene::Scene;

use crate::UsageError;
use crate::cli_args::LookArgs;

/// One render of a loaded scene: size, time, look.
#[derive(Debug, Clone)]
pub struct RenderRequest {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Scene time in seconds.
    pub time: f32,
    /// The flags that set the look, as `cena render` takes them.
    pub look: LookArgs,
    /// Warn about a model that cannot be loaded and draw the rest.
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

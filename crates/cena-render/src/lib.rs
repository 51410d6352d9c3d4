//! The GPU side of cena. It draws a scene model into any texture view, so a
//! window and an offscreen test share one render path.
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! # let scene: cena_scene::Scene = todo!();
//! use cena_render::{Frame, Gpu, LoadSettings, RenderOptions, SceneRenderer};
//! let gpu = Gpu::headless()?;
//! let mut renderer = SceneRenderer::new(&gpu, &scene, cena_render::OFFSCREEN_FORMAT,
//!     &LoadSettings::default())?;
//! let frame = Frame::from_scene_camera(&scene.camera, 1.0, 0.0, RenderOptions::default());
//! let image = cena_render::render_to_image(&gpu, &mut renderer, &scene, (512, 512), &frame)?;
//! # Ok(()) }
//! ```

mod assets;
mod choose;
mod cull;
mod draw;
pub mod error;
pub mod frame;
mod gltf_load;
mod gltf_parts;
pub mod gpu;
mod gpu_types;
mod impostor;
mod impostor_far;
mod lights;
mod offscreen;
mod overlay;
mod pipelines;
mod prepare;
mod readback;
mod registry;
mod renderer;
mod shaders;
mod sky_cache;
mod skybox;
mod targets;
mod texture_load;
mod uniforms;
mod warnings;
mod work;

/// Mesh bounds come from the asset stage; re-exported for the app.
pub use cena_assets::MeshBounds;
pub use cena_assets::lod::{LOD_TOLERANCE_PX, MAX_LEVELS as LOD_LEVELS};
/// Texture decoding as the renderer runs it, now in `cena-assets`.
pub use cena_assets::texture as texture_decode;
pub use error::RenderError;
pub use frame::{Frame, FrameStats, RenderOptions, Shading, Tuning, look_at, perspective};
pub use gpu::{Capabilities, Gpu};
pub use offscreen::{OFFSCREEN_FORMAT, Offscreen, render_to_image};
pub use readback::{PipelinedReadback, Ticket};
pub use renderer::{LoadSettings, SceneRenderer};
pub use targets::RenderTarget;
pub use warnings::RenderWarning;

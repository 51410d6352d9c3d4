//! Errors of the renderer. Each one names the file (and, where the scene
//! asked for it, the scene's line:col) so a user can fix the input.

use std::path::PathBuf;

use cena_scene::Span;

/// Why the renderer could not start or could not load a scene.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No adapter on any backend; the message lists what was tried.
    #[error(
        "no GPU adapter found ({tried}); install Mesa's lavapipe (mesa-vulkan-drivers) or llvmpipe (libegl-mesa0)"
    )]
    NoAdapter { tried: String },
    /// The adapter refused a device with the limits we need.
    #[error("the {adapter} adapter refused a device: {source}")]
    Device {
        adapter: String,
        #[source]
        source: wgpu::RequestDeviceError,
    },
    /// A model file the scene names could not be read or parsed.
    #[error("{}:{}:{}: cannot load model {}: {message}", span.file.display(), span.line, span.col, path.display())]
    Model {
        path: PathBuf,
        span: Span,
        message: String,
    },
    /// The scene refers to a mesh or texture id it does not define.
    #[error("{}: the scene refers to {what} {index}, which it does not define", source_file.display())]
    BadHandle {
        source_file: PathBuf,
        what: &'static str,
        index: u32,
    },
    /// A scene other than the one the renderer was built for or last
    /// reloaded with: its mesh and texture ids would name the wrong files.
    #[error(
        "{}: this renderer holds the meshes and textures of another scene ({}); build or reload it with this one first",
        source_file.display(),
        built_for.display()
    )]
    OtherScene {
        source_file: PathBuf,
        built_for: PathBuf,
    },
    /// A requested render size the device cannot hold.
    #[error("render size {width}x{height} is outside 1..={max} on this adapter")]
    BadSize { width: u32, height: u32, max: u32 },
    /// Mapping the readback buffer failed (device lost, usually).
    #[error("reading the rendered image back failed: {0}")]
    Readback(String),
}

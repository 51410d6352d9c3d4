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
    NoAdapter {
        /// Each backend or request tried, with wgpu's reason it failed,
        /// joined by `; `.
        tried: String,
    },
    /// The adapter refused a device with the limits we need.
    #[error("the {adapter} adapter refused a device: {source}")]
    Device {
        /// The adapter's name, as wgpu reports it.
        adapter: String,
        /// wgpu's reason.
        #[source]
        source: wgpu::RequestDeviceError,
    },
    /// A model file the scene names (or an image inside a glTF one) could
    /// not be read, parsed or decoded, and [`LoadSettings::keep_going`](crate::LoadSettings::keep_going)
    /// is off (with it on, this is a warning instead).
    #[error("{}:{}:{}: cannot load model {}: {message}", span.file.display(), span.line, span.col, path.display())]
    Model {
        /// The model file, resolved against the folder of the file that names it.
        path: PathBuf,
        /// Where the scene names the file (the first place, if several do).
        span: Span,
        /// What went wrong reading, parsing or decoding it (for a glTF
        /// image, prefixed with the image's label).
        message: String,
    },
    /// A scene other than the one the renderer was built for or last
    /// reloaded with: its mesh and texture ids would name the wrong files.
    #[error(
        "{}: this renderer holds the meshes and textures of another scene ({}); build or reload it with this one first",
        source_file.display(),
        built_for.display()
    )]
    OtherScene {
        /// The source file of the scene that was passed in.
        source_file: PathBuf,
        /// The source file of the scene the renderer holds assets for.
        built_for: PathBuf,
    },
    /// A requested render size the device cannot hold: a side of 0, or
    /// one over the adapter's largest texture side.
    #[error("render size {width}x{height} is outside 1..={max} on this adapter")]
    BadSize {
        /// The requested width in pixels.
        width: u32,
        /// The requested height in pixels.
        height: u32,
        /// The adapter's largest texture side in pixels
        /// ([`Capabilities::max_texture_side`](crate::Capabilities::max_texture_side)).
        max: u32,
    },
    /// Reading the rendered image back failed: mapping the readback buffer
    /// failed (device lost, usually), or the target's format is not one
    /// [`Offscreen::can_read`](crate::Offscreen::can_read) accepts.
    #[error("reading the rendered image back failed: {0}")]
    Readback(String),
}

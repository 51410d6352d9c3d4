//! What loading recovered from, kept for the viewer's list and printed
//! once through `tracing` as it happens.

use std::path::PathBuf;

use cena_assets::AssetWarning;
use cena_scene::Span;
use tracing::warn;

/// Something the renderer recovered from while loading a scene's assets:
/// the scene is drawn, with a checkerboard or without a model. Typed, like
/// `cena_scene::Warning`, so a caller can tell the kinds apart; its text
/// names the file and the scene's line:col.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderWarning {
    /// A model or texture loaded, but not as its file meant (shrunk,
    /// damaged, a glTF feature not drawn, faces that do not split).
    #[error(transparent)]
    Asset(#[from] AssetWarning),
    /// A model that could not be loaded is left out (`--keep-going`).
    #[error(
        "{}:{}:{}: cannot load model {}: {message}; not drawn (--keep-going)",
        span.file.display(), span.line, span.col, path.display()
    )]
    ModelNotDrawn {
        /// The model file.
        path: PathBuf,
        /// Where the scene names it.
        span: Span,
        /// Why it could not be loaded.
        message: String,
    },
    /// An image inside a glTF file that could not be decoded shows a
    /// checkerboard (`--keep-going`).
    #[error(
        "{}:{}:{}: cannot load model {}: {image}: {message}; showing a checkerboard (--keep-going)",
        span.file.display(), span.line, span.col, path.display()
    )]
    GltfImageUnreadable {
        /// The glTF file.
        path: PathBuf,
        /// Where the scene names it.
        span: Span,
        /// The image's name or index in the file.
        image: String,
        /// Why it could not be decoded.
        message: String,
    },
}

/// The renderer's warnings since its last (re)load, in order.
#[derive(Default)]
pub(crate) struct Warnings {
    list: Vec<RenderWarning>,
}

impl Warnings {
    /// Prints `warning` and keeps it.
    pub fn push(&mut self, warning: impl Into<RenderWarning>) {
        let warning = warning.into();
        warn!("{warning}");
        self.list.push(warning);
    }

    /// Keeps `warning` without printing it (the scene loader already did).
    pub fn keep(&mut self, warning: impl Into<RenderWarning>) {
        self.list.push(warning.into());
    }

    /// Forgets every warning, before a (re)load.
    pub fn clear(&mut self) {
        self.list.clear();
    }

    /// Every warning kept, in order.
    pub fn all(&self) -> &[RenderWarning] {
        &self.list
    }
}

use std::path::PathBuf;

/// Everything that can go wrong while comparing images. Each variant names
/// the file or the sizes involved, so the one-line message is enough to act on.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    /// Two images that must be compared pixel by pixel have different sizes.
    #[error("image sizes differ: {a_width}x{a_height} against {b_width}x{b_height}")]
    SizeMismatch {
        a_width: u32,
        a_height: u32,
        b_width: u32,
        b_height: u32,
    },
    /// Nothing in a screenshot can be taken for a client area.
    #[error("no client area found in a {width}x{height} screenshot: {why}")]
    NoClientArea {
        width: u32,
        height: u32,
        why: String,
    },
    /// An image file could not be opened or decoded. The decoder's reason
    /// is part of the message, not a separate cause, so a report that prints
    /// the chain of causes says it once.
    #[error("{}: cannot read image: {reason}", path.display())]
    Read {
        path: PathBuf,
        reason: image::ImageError,
    },
    /// An image could not be written (folder missing, disk full, encoder error).
    #[error("{}: cannot write image: {message}", path.display())]
    Write { path: PathBuf, message: String },
}

use std::path::PathBuf;

/// Everything that can go wrong while comparing images. Each variant names
/// the file or the sizes involved, so the one-line message is enough to act on.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    /// Two images that must be compared pixel by pixel have different sizes.
    #[error("image sizes differ: {a_width}x{a_height} against {b_width}x{b_height}")]
    SizeMismatch {
        /// Width in pixels of the first image or mask given.
        a_width: u32,
        /// Height in pixels of the first image or mask given.
        a_height: u32,
        /// Width in pixels of the second.
        b_width: u32,
        /// Height in pixels of the second.
        b_height: u32,
    },
    /// Nothing in a screenshot can be taken for a client area.
    #[error("no client area found in a {width}x{height} screenshot: {why}")]
    NoClientArea {
        /// The screenshot's width in pixels.
        width: u32,
        /// The screenshot's height in pixels.
        height: u32,
        /// What the search ran into (an empty picture, nothing left inside
        /// the frame).
        why: String,
    },
    /// An image file could not be opened or decoded. The decoder's reason
    /// is part of the message, not a separate cause, so a report that prints
    /// the chain of causes says it once.
    #[error("{}: cannot read image: {reason}", path.display())]
    Read {
        /// The image file.
        path: PathBuf,
        /// Why it could not be opened or decoded.
        reason: image::ImageError,
    },
    /// An image could not be written (folder missing, disk full, encoder error).
    #[error("{}: cannot write image: {message}", path.display())]
    Write {
        /// The file that was to be written.
        path: PathBuf,
        /// The operating system's or the encoder's reason.
        message: String,
    },
}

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
    /// A screenshot has no recognisable window chrome and is not already the
    /// expected size, so there is no principled way to find its client area.
    #[error(
        "no window title bar found in a {width}x{height} screenshot; expected either a \
         {expected_width}x{expected_height} image or a window with a light title bar on top"
    )]
    NoTitleBar {
        width: u32,
        height: u32,
        expected_width: u32,
        expected_height: u32,
    },
    /// The screenshot's window holds a clearly larger client area than the
    /// size asked for (`--size` does not match the references).
    #[error(
        "the screenshot's client area is about {width}x{height}, larger than the \
         {expected_width}x{expected_height} asked for; the size must match the screenshots \
         (try --size {width}x{height}, or 512 for the course's)"
    )]
    ClientAreaLarger {
        width: u32,
        height: u32,
        expected_width: u32,
        expected_height: u32,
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

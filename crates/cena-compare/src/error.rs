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
         (try --size {}, or 512 for the course's)", size_hint(*width, *height)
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

/// The `--size` to suggest for an estimated client area: window frames make
/// the estimate a pixel or two off, so a side within 2 px of a multiple of
/// 8 is taken as that, and a square is written as one number.
fn size_hint(width: u32, height: u32) -> String {
    let snap = |v: u32| {
        let m = (v + 4) / 8 * 8;
        if m.abs_diff(v) <= 2 && m > 0 { m } else { v }
    };
    let (w, h) = (snap(width), snap(height));
    if w == h {
        w.to_string()
    } else {
        format!("{w}x{h}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn size_hints_forgive_a_pixel_or_two() {
        assert_eq!(size_hint(512, 513), "512");
        assert_eq!(size_hint(799, 601), "800x600");
        assert_eq!(size_hint(700, 500), "700x500");
        assert_eq!(size_hint(1, 1), "1");
    }
}

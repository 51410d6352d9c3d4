//! Output files of `cena render`: frame-number patterns and atomic PNG writes.

use std::path::{Path, PathBuf};

use anyhow::Context;

/// The `%d` / `%0Nd` placeholder of an output pattern, if it has one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pattern {
    prefix: String,
    width: usize,
    suffix: String,
}

impl Pattern {
    /// Finds a printf-style frame number in `path` (`out_%04d.png`).
    pub fn parse(path: &str) -> Option<Pattern> {
        let start = path.find('%')?;
        let rest = &path[start + 1..];
        let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
        let after = &rest[digits.len()..];
        let suffix = after.strip_prefix('d')?;
        Some(Pattern {
            prefix: path[..start].to_string(),
            width: digits.parse().unwrap_or(0),
            suffix: suffix.to_string(),
        })
    }

    /// The path of frame `n`.
    pub fn path(&self, n: u32) -> PathBuf {
        PathBuf::from(format!(
            "{}{:0width$}{}",
            self.prefix,
            n,
            self.suffix,
            width = self.width
        ))
    }
}

/// Writes `image` as PNG through a temporary file in the same folder, then
/// renames it into place, so a failure never leaves a partial file.
pub fn write_png_atomic(image: &image::RgbaImage, path: &Path) -> anyhow::Result<()> {
    cena_compare::save_png(image, path).with_context(|| format!("cannot write {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patterns_number_frames_with_padding() {
        let p = Pattern::parse("dir/out_%04d.png").expect("has a pattern");
        assert_eq!(p.path(7), PathBuf::from("dir/out_0007.png"));
        let p = Pattern::parse("f%d.png").expect("has a pattern");
        assert_eq!(p.path(12), PathBuf::from("f12.png"));
        assert_eq!(Pattern::parse("plain.png"), None);
        assert_eq!(Pattern::parse("100%.png"), None);
    }

    #[test]
    fn atomic_write_leaves_only_the_png() {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join("a.png");
        let img = image::RgbaImage::from_pixel(3, 2, image::Rgba([1, 2, 3, 255]));
        write_png_atomic(&img, &path).expect("write");
        let back = image::open(&path).expect("decodes").to_rgba8();
        assert_eq!(back, img);
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().flatten().collect();
        assert_eq!(names.len(), 1, "temporary files were left behind");
    }
}

//! PNG files the app writes (renders, screenshots, the demo, conformance
//! sheets): frame-number patterns, checks before work starts, and atomic
//! writes through `cena-io`.

use std::path::{Path, PathBuf};

use anyhow::Context;

/// The `%d` / `%0Nd` placeholder of an output pattern, if it has one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pattern {
    /// The pattern as the user wrote it, for messages.
    text: String,
    prefix: String,
    width: usize,
    suffix: String,
}

impl Pattern {
    /// Finds a printf-style frame number in `path` (`out_%04d.png`). Only
    /// the first `%` counts; [`Pattern::check`] refuses a second one.
    pub fn parse(path: &str) -> Option<Pattern> {
        let start = path.find('%')?;
        let rest = &path[start + 1..];
        let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
        let after = &rest[digits.len()..];
        let suffix = after.strip_prefix('d')?;
        Some(Pattern {
            text: path.to_string(),
            prefix: path[..start].to_string(),
            width: digits.parse().unwrap_or(0),
            suffix: suffix.to_string(),
        })
    }

    /// A usage error for a pattern that would leave a placeholder in every
    /// name (`f_%04d_%04d.png`); `flag` is the option that gave it.
    pub fn check(&self, flag: &str) -> Result<(), crate::UsageError> {
        if self.suffix.contains('%') || self.prefix.contains('%') {
            return Err(crate::UsageError(format!(
                "{flag} {}: expected one frame-number placeholder, found more",
                self.text
            )));
        }
        Ok(())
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

/// Checks, before any rendering, that `path` can take a PNG: it ends in
/// `.png` (the image is always PNG, so `-o shot.jpg` would mislabel it) and
/// its folder exists.
pub fn check_png_output(flag: &str, path: &Path) -> Result<(), crate::UsageError> {
    let is_png = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !is_png {
        return Err(crate::UsageError(format!(
            "{flag} {}: expected a file name ending in .png (cena writes PNG images)",
            path.display()
        )));
    }
    match crate::missing_folder(path) {
        Some(folder) => Err(crate::UsageError(format!(
            "{flag} {}: the folder {} does not exist",
            path.display(),
            folder.display()
        ))),
        None => Ok(()),
    }
}

/// Writes `image` as PNG through a temporary file in the same folder, then
/// renames it into place ([`cena_io::write_atomic`]), so a failure never
/// leaves a partial file.
pub fn write_png_atomic(image: &image::RgbaImage, path: &Path) -> anyhow::Result<()> {
    use image::ImageEncoder as _;
    cena_io::write_atomic(path, |out| {
        image::codecs::png::PngEncoder::new(out)
            .write_image(
                image.as_raw(),
                image.width(),
                image.height(),
                image::ExtendedColorType::Rgba8,
            )
            .map_err(std::io::Error::other)
    })
    .with_context(|| format!("cannot write {}", path.display()))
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
        assert!(Pattern::parse("f_%04d.png").unwrap().check("-o").is_ok());
        // The message shows the pattern as written.
        let twice = Pattern::parse("multi_%d_%d.png")
            .unwrap()
            .check("--output")
            .unwrap_err();
        assert_eq!(
            twice.0,
            "--output multi_%d_%d.png: expected one frame-number placeholder, found more"
        );
        assert_eq!(Pattern::parse("100%.png"), None);
    }

    #[test]
    fn outputs_must_be_png_files_in_existing_folders() {
        let dir = tempfile::tempdir().expect("temp dir");
        let ok = dir.path().join("a.PNG");
        assert!(check_png_output("-o", &ok).is_ok());
        assert!(check_png_output("-o", Path::new("plain.png")).is_ok());
        let jpg = check_png_output("-o", &dir.path().join("a.jpg")).unwrap_err();
        assert!(jpg.0.contains("ending in .png"), "{}", jpg.0);
        let bare = check_png_output("-o", Path::new("a")).unwrap_err();
        assert!(bare.0.contains("ending in .png"), "{}", bare.0);
        let lost = dir.path().join("nowhere/a.png");
        let e = check_png_output("-o", &lost).unwrap_err();
        assert!(
            e.0.contains("does not exist") && e.0.contains("nowhere"),
            "{}",
            e.0
        );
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

//! Writing images: to a temporary file beside the target, renamed into place
//! only once complete, so an interrupted run never leaves a broken texture
//! that a scene would then load.

use crate::canvas::Canvas;
use anyhow::{Context, Result};
use image::codecs::jpeg::JpegEncoder;
use image::codecs::png::PngEncoder;
use image::{ExtendedColorType, ImageEncoder};
use std::path::Path;

/// JPEG quality: high enough that star points and ring gaps survive,
/// low enough that the committed textures stay small.
const JPEG_QUALITY: u8 = 88;

/// Writes `canvas` to `path`; the extension (`.jpg`/`.jpeg` or `.png`)
/// picks the format. PNG keeps the alpha channel.
pub fn save(canvas: &Canvas, path: &Path) -> Result<()> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    let ext = ext.to_ascii_lowercase();
    if !matches!(ext.as_str(), "jpg" | "jpeg" | "png") {
        anyhow::bail!(
            "{}: unknown image extension {ext:?}; expected .jpg or .png",
            path.display()
        );
    }
    cena_io::write_atomic(path, |w| {
        match ext.as_str() {
            "png" => PngEncoder::new(w).write_image(
                &canvas.to_rgba8(),
                canvas.width,
                canvas.height,
                ExtendedColorType::Rgba8,
            ),
            _ => JpegEncoder::new_with_quality(w, JPEG_QUALITY).write_image(
                &canvas.to_rgb8(),
                canvas.width,
                canvas.height,
                ExtendedColorType::Rgb8,
            ),
        }
        .map_err(std::io::Error::other)
    })
    .with_context(|| format!("cannot write {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::canvas::Rgba;

    #[test]
    fn png_round_trips_exactly_and_jpeg_closely() {
        let dir = tempfile::tempdir().expect("temp dir");
        let c = Canvas::from_fn(16, 8, |x, y| {
            Rgba::new(x as f32 / 15.0, y as f32 / 7.0, 0.5, 1.0)
        });
        let png = dir.path().join("a.png");
        let jpg = dir.path().join("a.jpg");
        save(&c, &png).expect("png");
        save(&c, &jpg).expect("jpg");
        let back = image::open(&png).expect("read png").to_rgba8();
        assert_eq!(back.as_raw(), &c.to_rgba8());
        let back = image::open(&jpg).expect("read jpg").to_rgb8();
        let worst = back
            .as_raw()
            .iter()
            .zip(c.to_rgb8())
            .map(|(a, b)| a.abs_diff(b))
            .max()
            .expect("pixels");
        assert!(worst < 24, "jpeg differs by {worst}");
    }

    #[test]
    fn an_unknown_extension_fails_and_leaves_nothing() {
        let dir = tempfile::tempdir().expect("temp dir");
        let c = Canvas::from_fn(2, 2, |_, _| Rgba::ONE);
        let err = save(&c, &dir.path().join("a.bmp")).expect_err("bmp is not supported");
        assert!(err.to_string().contains("expected .jpg or .png"), "{err}");
        assert_eq!(std::fs::read_dir(dir.path()).expect("list").count(), 0);
    }
}

//! Reading and writing images. Writes go through a temporary file in the
//! destination folder that is renamed into place (`cena-io`), so an
//! interrupted or failed run never leaves a truncated PNG that a later
//! comparison would trust.

use std::path::Path;

use image::RgbaImage;
use image::codecs::png::PngEncoder;
use image::{ExtendedColorType, ImageEncoder};

use crate::CompareError;

/// Opens any PNG or JPEG as 8-bit RGBA, the one pixel type this crate uses.
pub fn load_rgba(path: &Path) -> Result<RgbaImage, CompareError> {
    let img = image::open(path).map_err(|reason| CompareError::Read {
        path: path.to_path_buf(),
        reason,
    })?;
    Ok(img.to_rgba8())
}

/// Writes `bytes` at `path` atomically (temp file + rename,
/// [`cena_io::write_atomic`]): for the HTML and text reports that
/// accompany the images.
pub fn write_bytes_atomic(path: &Path, bytes: &[u8]) -> Result<(), CompareError> {
    cena_io::write_bytes_atomic(path, bytes).map_err(|e| write_error(path, e))
}

/// Writes `img` as PNG at `path` atomically (temp file + rename,
/// [`cena_io::write_atomic`]).
pub fn save_png(img: &RgbaImage, path: &Path) -> Result<(), CompareError> {
    cena_io::write_atomic(path, |out| {
        PngEncoder::new(out)
            .write_image(
                img.as_raw(),
                img.width(),
                img.height(),
                ExtendedColorType::Rgba8,
            )
            .map_err(std::io::Error::other)
    })
    .map_err(|e| write_error(path, e))
}

fn write_error(path: &Path, e: std::io::Error) -> CompareError {
    CompareError::Write {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    #[test]
    fn png_round_trip_keeps_every_pixel() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.png");
        let img = RgbaImage::from_fn(7, 5, |x, y| Rgba([x as u8 * 30, y as u8 * 50, 9, 255]));
        save_png(&img, &path).unwrap();
        assert_eq!(load_rgba(&path).unwrap(), img);
        // Only the final file remains: the temporary one was renamed.
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(&path).unwrap().permissions().mode();
            assert_eq!(mode & 0o044, 0o044, "outputs are readable by others");
        }
    }

    #[test]
    fn a_missing_folder_is_named_not_the_temporary_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("gone/a.png");
        let e = save_png(&RgbaImage::new(1, 1), &path)
            .unwrap_err()
            .to_string();
        assert!(e.contains("does not exist") && e.contains("gone"), "{e}");
        assert!(!e.contains("gone/.tmp"), "{e}");
    }

    #[test]
    fn bytes_are_written_whole() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("index.html");
        write_bytes_atomic(&path, b"<html>").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"<html>");
    }

    #[test]
    fn writing_into_a_missing_folder_names_the_path() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("missing").join("a.png");
        let err = save_png(&RgbaImage::new(1, 1), &path).unwrap_err();
        assert!(err.to_string().contains("missing"), "{err}");
    }

    #[test]
    fn reading_garbage_names_the_path() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.png");
        std::fs::write(&path, b"not a png").unwrap();
        let err = load_rgba(&path).unwrap_err();
        assert!(err.to_string().contains("bad.png"), "{err}");
    }
}

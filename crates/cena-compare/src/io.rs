//! Reading and writing images. Writes go through a temporary file in the
//! destination folder that is renamed into place, so an interrupted or failed
//! run never leaves a truncated PNG that a later comparison would trust.

use std::io::{BufWriter, Write};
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

/// A temporary file beside `path`, readable by others once renamed like
/// any ordinary output (temporary files default to owner-only).
fn temp_beside(path: &Path) -> std::io::Result<tempfile::NamedTempFile> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut builder = tempfile::Builder::new();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o644));
    }
    builder.tempfile_in(dir)
}

/// Why no file could be made beside `path`, naming its folder rather than
/// the temporary file's invented name.
fn folder_problem(path: &Path, e: &std::io::Error) -> String {
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    match e.kind() {
        std::io::ErrorKind::NotFound => format!("the folder {} does not exist", folder.display()),
        std::io::ErrorKind::PermissionDenied => {
            format!("no permission to create files in {}", folder.display())
        }
        kind => format!(
            "cannot create a file in {}: {}",
            folder.display(),
            std::io::Error::from(kind)
        ),
    }
}

/// Writes `bytes` at `path` atomically (temp file + rename): for the HTML
/// and text reports that accompany the images.
pub fn write_bytes_atomic(path: &Path, bytes: &[u8]) -> Result<(), CompareError> {
    write_atomic(path, |mut file| {
        file.write_all(bytes).map_err(|e| e.to_string())
    })
}

/// Writes `img` as PNG at `path` atomically (temp file + rename).
pub fn save_png(img: &RgbaImage, path: &Path) -> Result<(), CompareError> {
    write_atomic(path, |file| {
        let mut out = BufWriter::new(file);
        PngEncoder::new(&mut out)
            .write_image(
                img.as_raw(),
                img.width(),
                img.height(),
                ExtendedColorType::Rgba8,
            )
            .map_err(|e| e.to_string())?;
        out.flush().map_err(|e| e.to_string())
    })
}

/// Runs `fill` on a temporary file beside `path`, then renames it over
/// `path`; on any failure the temporary file is removed and the error
/// names `path`.
fn write_atomic(
    path: &Path,
    fill: impl FnOnce(&std::fs::File) -> Result<(), String>,
) -> Result<(), CompareError> {
    let write_err = |message: String| CompareError::Write {
        path: path.to_path_buf(),
        message,
    };
    let tmp = temp_beside(path).map_err(|e| write_err(folder_problem(path, &e)))?;
    fill(tmp.as_file()).map_err(write_err)?;
    tmp.persist(path)
        .map_err(|e| write_err(e.error.to_string()))?;
    Ok(())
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

//! Screenshots: the frame is drawn a second time into a readable offscreen
//! target (`cena_render::Offscreen`, since GL surfaces cannot be read back),
//! in the window's own format so the egui overlay can be drawn into it with
//! the same egui renderer. This module names the files.

use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

/// `<scene>-YYYYMMDD-HHMMSS-mmm.png` (UTC) beside the scene file, with a
/// counter added if that name is taken.
pub fn timestamped_path(scene: &Path, now: SystemTime) -> PathBuf {
    let stem = scene
        .file_stem()
        .map_or_else(|| "scene".to_string(), |s| s.to_string_lossy().into_owned());
    let dir = scene.parent().unwrap_or(Path::new(""));
    let stamp = utc_stamp(now);
    let mut path = dir.join(format!("{stem}-{stamp}.png"));
    let mut n = 2;
    while path.exists() {
        path = dir.join(format!("{stem}-{stamp}-{n}.png"));
        n += 1;
    }
    path
}

/// `YYYYMMDD-HHMMSS-mmm` in UTC, from days since 1970 by the usual
/// civil-calendar arithmetic (no time-zone database needed).
fn utc_stamp(now: SystemTime) -> String {
    let d = now.duration_since(UNIX_EPOCH).unwrap_or_default();
    let secs = d.as_secs();
    let (days, rem) = ((secs / 86_400) as i64, secs % 86_400);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}{month:02}{day:02}-{:02}{:02}{:02}-{:03}",
        rem / 3600,
        rem / 60 % 60,
        rem % 60,
        d.subsec_millis()
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn stamps_known_dates() {
        let at = |s: u64, ms: u64| UNIX_EPOCH + Duration::from_millis(s * 1000 + ms);
        assert_eq!(utc_stamp(at(0, 0)), "19700101-000000-000");
        // 2000-02-29 12:34:56 UTC, a leap day.
        assert_eq!(utc_stamp(at(951_827_696, 7)), "20000229-123456-007");
        // 2026-12-13 11:09:31 UTC.
        assert_eq!(utc_stamp(at(1_797_160_171, 250)), "20261213-110931-250");
    }

    #[test]
    fn names_sit_beside_the_scene_and_never_overwrite() {
        let dir = tempfile::tempdir().unwrap();
        let scene = dir.path().join("solar.xml");
        let now = UNIX_EPOCH + Duration::from_secs(60);
        let first = timestamped_path(&scene, now);
        assert_eq!(first, dir.path().join("solar-19700101-000100-000.png"));
        let img = image::RgbaImage::from_pixel(2, 2, image::Rgba([1, 2, 3, 255]));
        crate::png_output::write_png_atomic(&img, &first).unwrap();
        let second = timestamped_path(&scene, now);
        assert_ne!(first, second);
        let back = image::open(&first).unwrap().to_rgba8();
        assert_eq!(back, img);
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1, "no temporary file left behind");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt as _;
            // The mode of any ordinary file (cena-io's one mode).
            let mode = |p: &std::path::Path| std::fs::metadata(p).unwrap().permissions().mode();
            let plain = dir.path().join("plain");
            std::fs::File::create(&plain).unwrap();
            assert_eq!(mode(&first) & 0o777, mode(&plain) & 0o777);
            std::fs::remove_file(&plain).unwrap();
        }
    }
}

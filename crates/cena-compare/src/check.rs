//! A helper for tests that assert "this image matches that one within
//! tolerance": on failure it leaves actual, expected and diff PNGs behind and
//! returns a message that says what differed and where to look.

use std::path::Path;

use image::RgbaImage;

use crate::diff::abs_diff;
use crate::metrics::{Stats, compare_with_slack};
use crate::save_png;

/// How far two images may differ and still "match".
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Largest allowed mean absolute channel difference (0–1).
    pub max_mean_abs: f64,
    /// Largest allowed fraction of differing pixels (0–1).
    pub max_fraction_differing: f64,
    /// A pixel differs only when a channel differs by more than this (0–255).
    pub channel_slack: u8,
}

impl Tolerance {
    /// Bit-identical images.
    pub const EXACT: Tolerance = Tolerance {
        max_mean_abs: 0.0,
        max_fraction_differing: 0.0,
        channel_slack: 0,
    };

    /// What two GPU backends rendering the same scene were measured to
    /// differ by (a few pixels off by 1/255), with room to spare.
    pub const BACKENDS: Tolerance = Tolerance {
        max_mean_abs: 0.002,
        max_fraction_differing: 0.001,
        channel_slack: 1,
    };
}

/// Compares `actual` with `expected`. On success returns the statistics;
/// on failure writes `<name>.actual.png`, `<name>.expected.png` and
/// `<name>.diff.png` (absolute difference ×8) into `out_dir` and returns a
/// one-paragraph explanation naming those files.
pub fn check_match(
    name: &str,
    actual: &RgbaImage,
    expected: &RgbaImage,
    tolerance: &Tolerance,
    out_dir: &Path,
) -> Result<Stats, String> {
    let problem = match compare_with_slack(actual, expected, tolerance.channel_slack) {
        Err(e) => e.to_string(),
        Ok(s) if within(&s, tolerance) => return Ok(s),
        Ok(s) => format!(
            "mean abs {:.5} (allowed {:.5}), {:.3}% of pixels differ by more than {}/255 \
             (allowed {:.3}%), max channel difference {:.3}",
            s.mean_abs,
            tolerance.max_mean_abs,
            s.fraction_differing * 100.0,
            tolerance.channel_slack,
            tolerance.max_fraction_differing * 100.0,
            s.max_abs
        ),
    };
    Err(format!(
        "image '{name}' does not match: {problem}; {}",
        write_evidence(name, actual, expected, out_dir)
    ))
}

fn within(s: &Stats, t: &Tolerance) -> bool {
    s.mean_abs <= t.max_mean_abs && s.fraction_differing <= t.max_fraction_differing
}

fn write_evidence(name: &str, actual: &RgbaImage, expected: &RgbaImage, dir: &Path) -> String {
    if let Err(e) = std::fs::create_dir_all(dir) {
        return format!("could not create {}: {e}", dir.display());
    }
    let mut written = Vec::new();
    let mut save = |kind: &str, img: &RgbaImage| {
        let path = dir.join(format!("{name}.{kind}.png"));
        match save_png(img, &path) {
            Ok(()) => written.push(format!("{kind}: {}", path.display())),
            Err(e) => written.push(format!("{kind}: not written ({e})")),
        }
    };
    save("actual", actual);
    save("expected", expected);
    if let Ok(d) = abs_diff(actual, expected, 8.0) {
        save("diff", &d);
    }
    written.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    #[test]
    fn a_match_writes_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let a = RgbaImage::from_pixel(4, 4, Rgba([1, 2, 3, 255]));
        let s = check_match("same", &a, &a, &Tolerance::EXACT, dir.path()).unwrap();
        assert_eq!(s.mean_abs, 0.0);
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }

    #[test]
    fn backend_rounding_is_forgiven_but_real_changes_are_not() {
        let dir = tempfile::tempdir().unwrap();
        let a = RgbaImage::from_pixel(100, 100, Rgba([100, 100, 100, 255]));
        let mut b = a.clone();
        b.put_pixel(3, 3, Rgba([101, 100, 100, 255]));
        assert!(check_match("r", &a, &b, &Tolerance::BACKENDS, dir.path()).is_ok());
        for x in 0..100 {
            b.put_pixel(x, 50, Rgba([0, 0, 0, 255]));
        }
        let msg = check_match("real", &a, &b, &Tolerance::BACKENDS, dir.path()).unwrap_err();
        assert!(msg.contains("1.000% of pixels"), "{msg}");
        for kind in ["actual", "expected", "diff"] {
            let p = dir.path().join(format!("real.{kind}.png"));
            assert!(
                p.exists() && msg.contains(&p.display().to_string()),
                "{msg}"
            );
        }
    }

    #[test]
    fn a_size_mismatch_is_reported_with_evidence() {
        let dir = tempfile::tempdir().unwrap();
        let a = RgbaImage::new(2, 2);
        let b = RgbaImage::new(3, 2);
        let msg = check_match("size", &a, &b, &Tolerance::EXACT, dir.path()).unwrap_err();
        assert!(msg.contains("2x2 against 3x2"), "{msg}");
        assert!(dir.path().join("size.actual.png").exists());
    }
}

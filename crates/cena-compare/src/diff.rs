//! Pictures of a difference, for people: the numbers say *that* two images
//! differ, these say *where* and *how*.

use image::{Rgba, RgbaImage};

use crate::metrics::{LINE_THRESHOLD, NON_BLACK_THRESHOLD};
use crate::{CompareError, Mask};

/// Reference pixels with nothing of ours nearby: what we failed to draw.
pub const MISSING: Rgba<u8> = Rgba([255, 40, 40, 255]);
/// Our pixels with nothing of the reference nearby: what we drew wrongly.
pub const EXTRA: Rgba<u8> = Rgba([40, 255, 40, 255]);
/// Pixels present in both (within tolerance, for lines).
pub const BOTH: Rgba<u8> = Rgba([110, 110, 110, 255]);
const BLACK: Rgba<u8> = Rgba([0, 0, 0, 255]);

/// A wireframe diff: red where a reference line pixel has none of ours
/// within `tolerance_px`, green where one of ours has no reference pixel
/// within it, grey where they match. The colours are exactly what the
/// F-score counts, so the picture explains the number.
pub fn line_diff(
    ours: &RgbaImage,
    reference: &RgbaImage,
    tolerance_px: f32,
) -> Result<RgbaImage, CompareError> {
    same_size(ours, reference)?;
    let mo = Mask::non_black(ours, LINE_THRESHOLD);
    let mr = Mask::non_black(reference, LINE_THRESHOLD);
    let near_o = mo.dilate(tolerance_px);
    let near_r = mr.dilate(tolerance_px);
    Ok(RgbaImage::from_fn(ours.width(), ours.height(), |x, y| {
        let (x, y) = (i64::from(x), i64::from(y));
        if mr.get(x, y) && !near_o.get(x, y) {
            MISSING
        } else if mo.get(x, y) && !near_r.get(x, y) {
            EXTRA
        } else if mr.get(x, y) || mo.get(x, y) {
            BOTH
        } else {
            BLACK
        }
    }))
}

/// A lit-scene diff: red where only the reference is non-black, green where
/// only ours is, and where both cover, grey brightening with the colour
/// error (the mean channel difference times `gain`).
pub fn surface_diff(
    ours: &RgbaImage,
    reference: &RgbaImage,
    gain: f32,
) -> Result<RgbaImage, CompareError> {
    same_size(ours, reference)?;
    let mo = Mask::non_black(ours, NON_BLACK_THRESHOLD);
    let mr = Mask::non_black(reference, NON_BLACK_THRESHOLD);
    Ok(RgbaImage::from_fn(ours.width(), ours.height(), |x, y| {
        let (o, r) = (mo.get(x.into(), y.into()), mr.get(x.into(), y.into()));
        match (o, r) {
            (true, true) => {
                let d = mean_channel_diff(ours.get_pixel(x, y), reference.get_pixel(x, y));
                let v = (60.0 + d * gain).min(255.0) as u8;
                Rgba([v, v, v, 255])
            }
            (false, true) => MISSING,
            (true, false) => EXTRA,
            (false, false) => BLACK,
        }
    }))
}

/// Per-channel absolute difference times `gain`, clamped: the general diff
/// for tests of images that should be nearly identical.
pub fn abs_diff(a: &RgbaImage, b: &RgbaImage, gain: f32) -> Result<RgbaImage, CompareError> {
    same_size(a, b)?;
    Ok(RgbaImage::from_fn(a.width(), a.height(), |x, y| {
        let (pa, pb) = (a.get_pixel(x, y).0, b.get_pixel(x, y).0);
        let c = |k: usize| (f32::from(pa[k].abs_diff(pb[k])) * gain).min(255.0) as u8;
        Rgba([c(0), c(1), c(2), 255])
    }))
}

fn mean_channel_diff(a: &Rgba<u8>, b: &Rgba<u8>) -> f32 {
    (0..3)
        .map(|k| f32::from(a.0[k].abs_diff(b.0[k])))
        .sum::<f32>()
        / 3.0
}

fn same_size(a: &RgbaImage, b: &RgbaImage) -> Result<(), CompareError> {
    if a.dimensions() == b.dimensions() {
        return Ok(());
    }
    Err(CompareError::SizeMismatch {
        a_width: a.width(),
        a_height: a.height(),
        b_width: b.width(),
        b_height: b.height(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const WHITE: Rgba<u8> = Rgba([255, 255, 255, 255]);

    fn with_pixels(pts: &[(u32, u32)]) -> RgbaImage {
        let mut img = RgbaImage::from_pixel(10, 10, BLACK);
        for &(x, y) in pts {
            img.put_pixel(x, y, WHITE);
        }
        img
    }

    #[test]
    fn line_diff_colours_what_the_score_counts() {
        let reference = with_pixels(&[(1, 1), (8, 8)]);
        let ours = with_pixels(&[(2, 1), (5, 0)]);
        let d = line_diff(&ours, &reference, 2.0).unwrap();
        assert_eq!(*d.get_pixel(1, 1), BOTH);
        assert_eq!(*d.get_pixel(2, 1), BOTH);
        assert_eq!(*d.get_pixel(8, 8), MISSING);
        assert_eq!(*d.get_pixel(5, 0), EXTRA);
        assert_eq!(*d.get_pixel(0, 9), BLACK);
    }

    #[test]
    fn surface_diff_brightens_with_error() {
        let mut a = RgbaImage::from_pixel(3, 1, Rgba([100, 100, 100, 255]));
        let mut b = a.clone();
        b.put_pixel(1, 0, Rgba([130, 130, 130, 255]));
        a.put_pixel(2, 0, BLACK);
        let d = surface_diff(&a, &b, 4.0).unwrap();
        assert_eq!(d.get_pixel(0, 0).0[0], 60);
        assert_eq!(d.get_pixel(1, 0).0[0], 180);
        assert_eq!(*d.get_pixel(2, 0), MISSING);
        assert_eq!(*surface_diff(&b, &a, 4.0).unwrap().get_pixel(2, 0), EXTRA);
    }

    #[test]
    fn abs_diff_amplifies_and_clamps() {
        let a = RgbaImage::from_pixel(1, 1, Rgba([10, 200, 0, 255]));
        let b = RgbaImage::from_pixel(1, 1, Rgba([12, 0, 0, 9]));
        let d = abs_diff(&a, &b, 8.0).unwrap();
        assert_eq!(d.get_pixel(0, 0).0, [16, 255, 0, 255]);
        assert!(abs_diff(&a, &RgbaImage::new(2, 1), 1.0).is_err());
    }
}

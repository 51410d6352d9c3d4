//! The numbers a comparison reports.
//!
//! Thresholds are constants here, not options, so every caller measures the
//! same way and the documented bars mean one thing.

use image::RgbaImage;

use crate::{CompareError, Mask};

/// A pixel is a *line pixel* of a wireframe when its brightest channel is
/// above this (0–255). The course's wireframe references hold only near-black
/// (≤ 40) and full-intensity (≥ 248) pixels, so anything in between works;
/// the middle keeps faint anti-aliasing fringes of either side out.
pub const LINE_THRESHOLD: u8 = 64;

/// A pixel is *non-black* (covered by a surface) when its brightest channel
/// is above this (0–255). It is low because lit references hold real dark
/// surfaces: in test 4_4 a box lit only by its ambient (0, 8, 18) is drawn.
pub const NON_BLACK_THRESHOLD: u8 = 8;

/// How well two wireframes agree, each line pixel allowed to sit a little off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineScore {
    /// Fraction of our line pixels that have a reference line pixel nearby.
    pub precision: f64,
    /// Fraction of reference line pixels that have one of ours nearby.
    pub recall: f64,
    /// Harmonic mean of precision and recall.
    pub f_score: f64,
    /// Line pixels in our mask.
    pub ours_pixels: u64,
    /// Line pixels in the reference mask.
    pub reference_pixels: u64,
}

/// Scores line masks: a pixel "matches" when the other mask has a set pixel
/// within `tolerance_px` (Euclidean). An empty side counts as perfectly
/// precise (nothing wrong drawn) or perfectly recalled (nothing to find).
pub fn line_score(
    ours: &Mask,
    reference: &Mask,
    tolerance_px: f32,
) -> Result<LineScore, CompareError> {
    check_masks(ours, reference)?;
    let near_ref = reference.dilate(tolerance_px);
    let near_ours = ours.dilate(tolerance_px);
    let matched =
        |m: &Mask, near: &Mask| m.iter().zip(near.iter()).filter(|&(a, b)| a && b).count() as u64;
    let ours_pixels = ours.count();
    let reference_pixels = reference.count();
    let precision = ratio_or_one(matched(ours, &near_ref), ours_pixels);
    let recall = ratio_or_one(matched(reference, &near_ours), reference_pixels);
    let f_score = if precision + recall > 0.0 {
        2.0 * precision * recall / (precision + recall)
    } else {
        0.0
    };
    Ok(LineScore {
        precision,
        recall,
        f_score,
        ours_pixels,
        reference_pixels,
    })
}

/// [`line_score`] on images, with line pixels taken at [`LINE_THRESHOLD`].
pub fn line_score_images(
    ours: &RgbaImage,
    reference: &RgbaImage,
    tolerance_px: f32,
) -> Result<LineScore, CompareError> {
    line_score(
        &Mask::non_black(ours, LINE_THRESHOLD),
        &Mask::non_black(reference, LINE_THRESHOLD),
        tolerance_px,
    )
}

/// Intersection over union; two empty masks agree perfectly (1).
pub fn mask_iou(a: &Mask, b: &Mask) -> Result<f64, CompareError> {
    check_masks(a, b)?;
    let (mut inter, mut union) = (0u64, 0u64);
    for (x, y) in a.iter().zip(b.iter()) {
        inter += u64::from(x && y);
        union += u64::from(x || y);
    }
    Ok(ratio_or_one(inter, union))
}

/// Mean absolute RGB difference (0–1, averaged over channels) on the pixels
/// set in `within`; `None` when no pixel is set, since "no error" and "no
/// evidence" must not look alike.
pub fn mean_rgb_error(
    a: &RgbaImage,
    b: &RgbaImage,
    within: &Mask,
) -> Result<Option<f64>, CompareError> {
    check_images(a, b)?;
    if within.width() != a.width() || within.height() != a.height() {
        return Err(size_mismatch(
            (within.width(), within.height()),
            a.dimensions(),
        ));
    }
    let (mut sum, mut n) = (0u64, 0u64);
    for ((pa, pb), inside) in a.pixels().zip(b.pixels()).zip(within.iter()) {
        if inside {
            sum += channel_diff_sum(pa.0, pb.0);
            n += 1;
        }
    }
    Ok((n > 0).then(|| sum as f64 / (n as f64 * 3.0 * 255.0)))
}

/// How well two lit renders agree: coverage first, then colour where both
/// cover.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceScore {
    /// IoU of the non-black masks.
    pub iou: f64,
    /// Mean RGB error (0–1) on the intersection of the masks; 0 when both
    /// images are entirely black, 1 when they cover disjoint pixels.
    pub mean_rgb_error: f64,
    /// Non-black pixels in our image.
    pub ours_pixels: u64,
    /// Non-black pixels in the reference image.
    pub reference_pixels: u64,
}

/// Scores lit images with the non-black masks at [`NON_BLACK_THRESHOLD`].
pub fn surface_score(
    ours: &RgbaImage,
    reference: &RgbaImage,
) -> Result<SurfaceScore, CompareError> {
    check_images(ours, reference)?;
    let mo = Mask::non_black(ours, NON_BLACK_THRESHOLD);
    let mr = Mask::non_black(reference, NON_BLACK_THRESHOLD);
    let iou = mask_iou(&mo, &mr)?;
    let both = Mask::from_fn(mo.width(), mo.height(), |x, y| {
        mo.get(x.into(), y.into()) && mr.get(x.into(), y.into())
    });
    let err = mean_rgb_error(ours, reference, &both)?;
    let mean_rgb_error = match err {
        Some(e) => e,
        None if mo.count() == 0 && mr.count() == 0 => 0.0,
        None => 1.0,
    };
    Ok(SurfaceScore {
        iou,
        mean_rgb_error,
        ours_pixels: mo.count(),
        reference_pixels: mr.count(),
    })
}

/// Plain pixel statistics between two same-sized images (alpha ignored).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stats {
    /// Mean absolute channel difference, 0–1.
    pub mean_abs: f64,
    /// Largest channel difference, 0–1.
    pub max_abs: f64,
    /// Fraction of pixels with some channel differing by more than the slack.
    pub fraction_differing: f64,
    /// Pixels compared (width × height); 0 for empty images, whose
    /// fractions are then 0.
    pub pixels: u64,
}

/// [`compare_with_slack`] with no slack: any difference counts.
pub fn compare(a: &RgbaImage, b: &RgbaImage) -> Result<Stats, CompareError> {
    compare_with_slack(a, b, 0)
}

/// Pixel statistics where a pixel "differs" only when some channel differs
/// by more than `slack` (0–255). Different GPU backends round a few pixels
/// by 1/255, which a test usually wants to forgive.
pub fn compare_with_slack(a: &RgbaImage, b: &RgbaImage, slack: u8) -> Result<Stats, CompareError> {
    check_images(a, b)?;
    let (mut sum, mut max, mut differing) = (0u64, 0u8, 0u64);
    for (pa, pb) in a.pixels().zip(b.pixels()) {
        sum += channel_diff_sum(pa.0, pb.0);
        let m = (0..3).map(|k| pa.0[k].abs_diff(pb.0[k])).max().unwrap_or(0);
        max = max.max(m);
        differing += u64::from(m > slack);
    }
    let pixels = u64::from(a.width()) * u64::from(a.height());
    let denom = pixels.max(1) as f64;
    Ok(Stats {
        mean_abs: sum as f64 / (denom * 3.0 * 255.0),
        max_abs: f64::from(max) / 255.0,
        fraction_differing: differing as f64 / denom,
        pixels,
    })
}

fn channel_diff_sum(a: [u8; 4], b: [u8; 4]) -> u64 {
    (0..3).map(|k| u64::from(a[k].abs_diff(b[k]))).sum()
}

fn ratio_or_one(num: u64, den: u64) -> f64 {
    if den == 0 {
        1.0
    } else {
        num as f64 / den as f64
    }
}

fn size_mismatch(a: (u32, u32), b: (u32, u32)) -> CompareError {
    CompareError::SizeMismatch {
        a_width: a.0,
        a_height: a.1,
        b_width: b.0,
        b_height: b.1,
    }
}

fn check_images(a: &RgbaImage, b: &RgbaImage) -> Result<(), CompareError> {
    if a.dimensions() == b.dimensions() {
        Ok(())
    } else {
        Err(size_mismatch(a.dimensions(), b.dimensions()))
    }
}

fn check_masks(a: &Mask, b: &Mask) -> Result<(), CompareError> {
    if a.same_size(b) {
        Ok(())
    } else {
        Err(size_mismatch(
            (a.width(), a.height()),
            (b.width(), b.height()),
        ))
    }
}

#[cfg(test)]
mod tests;

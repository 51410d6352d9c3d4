//! Whether a reference picture shows the coordinate axes: X red, Y green,
//! Z blue, drawn as long straight lines through the origin. Some years'
//! references have none, and a render must then leave them out.
//!
//! The rule: pixels of a pure axis colour (the main channel at least
//! [`MIN_MAIN`], the other two at most [`MAX_OTHER`] and at most a third of
//! it) are collected per colour, and the strongest straight line through
//! them is found (a Hough transform). That colour draws an axis when at
//! least [`MIN_LENGTH_FRACTION`] of the picture's smaller side is covered
//! along the line, and the line is thin (few pixels of the colour in a band
//! beside it: a filled red surface is not an axis). The axes are shown when
//! two of the three colours draw one (an axis seen end-on is a point), or
//! one does over at least [`LONE_AXIS_FRACTION`] of the smaller side.

use image::RgbaImage;

/// An axis pixel's main channel is at least this.
pub const MIN_MAIN: u8 = 80;
/// ... and its other channels at most this (and a third of the main one).
pub const MAX_OTHER: u8 = 70;
/// An axis covers at least this fraction of the picture's smaller side.
pub const MIN_LENGTH_FRACTION: f64 = 0.15;
/// One axis alone counts when it covers this fraction of the smaller side.
pub const LONE_AXIS_FRACTION: f64 = 0.5;
/// Pixels within this distance of the line are on it (lines up to 5 px
/// wide, for engines that widen their axes).
const ON_LINE_PX: f64 = 2.5;
/// The first refit takes the pixels this close to the transform's line.
const REFIT_PX: f64 = 5.0;
/// An axis is never shorter than this many pixels.
const MIN_LENGTH_PX: f64 = 8.0;
/// Pixels between [`ON_LINE_PX`] and this distance are beside it.
const BESIDE_PX: f64 = 8.0;
/// The transform votes with at most about this many pixels (evenly
/// spaced), so a picture full of one axis colour stays fast.
const MAX_VOTERS: usize = 100_000;
/// A thin line has at most this many pixels beside it per pixel on it.
const MAX_BESIDE_RATIO: f64 = 0.5;

/// One axis colour's line, as found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisLine {
    /// Pixels of the colour on the line.
    pub pixels: usize,
    /// Length along the line that has such pixels (1-px steps).
    pub length: u32,
    /// Pixels of the colour beside the line per pixel on it.
    pub beside_ratio: f64,
    /// Whether it counts as an axis (long and thin enough).
    pub is_axis: bool,
}

/// What [`detect_axes`] found, per colour: X (red), Y (green), Z (blue).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axes {
    /// The strongest line of each colour, X, Y, Z in that order; `None`
    /// when the picture has too few pixels of that colour for a line.
    pub lines: [Option<AxisLine>; 3],
    /// Whether the picture shows the axes.
    pub shown: bool,
}

impl Axes {
    /// `yes (X Y Z)`, `yes (X Y)` or `no`, for reports.
    pub fn describe(&self) -> String {
        if !self.shown {
            return "no".into();
        }
        let names: Vec<&str> = ["X", "Y", "Z"]
            .iter()
            .zip(&self.lines)
            .filter(|(_, l)| l.is_some_and(|l| l.is_axis))
            .map(|(n, _)| *n)
            .collect();
        format!("yes ({})", names.join(" "))
    }
}

fn is_pure(p: [u8; 4], main: usize) -> bool {
    let m = p[main];
    m >= MIN_MAIN
        && (0..3)
            .filter(|&k| k != main)
            .all(|k| p[k] <= MAX_OTHER && u32::from(p[k]) * 3 <= u32::from(m))
}

/// Looks for the three axes in a picture (a client area).
pub fn detect_axes(img: &RgbaImage) -> Axes {
    let side = f64::from(img.width().min(img.height()));
    let mut lines = [None; 3];
    for (main, line) in lines.iter_mut().enumerate() {
        let pts: Vec<(f64, f64)> = img
            .enumerate_pixels()
            .filter(|(_, _, p)| is_pure(p.0, main))
            .map(|(x, y, _)| (f64::from(x), f64::from(y)))
            .collect();
        *line = strongest_line(&pts, side);
    }
    let axes: Vec<&AxisLine> = lines.iter().flatten().filter(|l| l.is_axis).collect();
    let shown = axes.len() >= 2
        || axes
            .iter()
            .any(|l| f64::from(l.length) >= LONE_AXIS_FRACTION * side);
    Axes { lines, shown }
}

/// The Hough transform's best line through `pts`, measured.
fn strongest_line(pts: &[(f64, f64)], side: f64) -> Option<AxisLine> {
    let min_length = MIN_LENGTH_FRACTION * side;
    if (pts.len() as f64) < min_length {
        return None;
    }
    const ANGLES: usize = 180;
    let max_r = pts
        .iter()
        .map(|&(x, y)| x.hypot(y))
        .fold(0.0, f64::max)
        .ceil() as usize;
    let bins = 2 * max_r + 1;
    let trig: Vec<(f64, f64)> = (0..ANGLES)
        .map(|a| (a as f64).to_radians())
        .map(|t| (t.cos(), t.sin()))
        .collect();
    let mut acc = vec![0u32; ANGLES * bins];
    let stride = pts.len().div_ceil(MAX_VOTERS).max(1);
    for &(x, y) in pts.iter().step_by(stride) {
        for (a, &(c, s)) in trig.iter().enumerate() {
            let r = (x * c + y * s).round() as i64 + max_r as i64;
            if let Ok(r) = usize::try_from(r)
                && r < bins
            {
                acc[a * bins + r] += 1;
            }
        }
    }
    let best = (0..acc.len()).max_by_key(|&i| acc[i])?;
    let (a, r) = (best / bins, best % bins);
    let (mut c, mut s) = trig[a];
    let mut rho = r as f64 - max_r as f64;
    // The transform's 1° steps leave a long line's ends pixels off it:
    // refit to the pixels near it (least squares, twice).
    for band in [REFIT_PX, ON_LINE_PX] {
        let near: Vec<(f64, f64)> = pts
            .iter()
            .copied()
            .filter(|&(x, y)| (x * c + y * s - rho).abs() <= band)
            .collect();
        if let Some((nc, ns, nrho)) = fit_line(&near) {
            (c, s, rho) = (nc, ns, nrho);
        }
    }
    let mut along: Vec<i64> = Vec::new();
    let mut beside = 0usize;
    for &(x, y) in pts {
        let d = (x * c + y * s - rho).abs();
        if d <= ON_LINE_PX {
            along.push((-x * s + y * c).round() as i64);
        } else if d <= BESIDE_PX {
            beside += 1;
        }
    }
    let pixels = along.len();
    along.sort_unstable();
    along.dedup();
    let length = along.len() as u32;
    let beside_ratio = beside as f64 / pixels.max(1) as f64;
    Some(AxisLine {
        pixels,
        length,
        beside_ratio,
        is_axis: f64::from(length) >= min_length.max(MIN_LENGTH_PX)
            && beside_ratio <= MAX_BESIDE_RATIO,
    })
}

/// The total-least-squares line through points, as its unit normal and
/// distance from the origin, or `None` for fewer than two points.
fn fit_line(pts: &[(f64, f64)]) -> Option<(f64, f64, f64)> {
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for &(x, y) in pts {
        sxx += (x - mx) * (x - mx);
        sxy += (x - mx) * (y - my);
        syy += (y - my) * (y - my);
    }
    // The direction is the covariance's main eigenvector; the normal is
    // perpendicular to it.
    let theta = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let (c, s) = (-theta.sin(), theta.cos());
    Some((c, s, mx * c + my * s))
}

#[cfg(test)]
mod tests;

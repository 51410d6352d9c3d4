//! Finding the rendered area inside a window screenshot.
//!
//! Course kits hold screenshots of whatever window each year's engine ran
//! in: Windows 10 windows with a light, dark or accent-coloured title bar
//! and a one-pixel border, other systems' frames (a grey gradient, a dark
//! header bar), or the bare client image. Several were cropped a pixel or
//! two differently (a border missing, an extra black column, the bottom
//! rows cut off). So nothing is assumed about colours or offsets; the
//! frame is read from the picture:
//!
//! 1. **Background.** The client's clear colour is the picture's dominant
//!    colour (the scene's background covers most of any window).
//! 2. **Title bar.** Within the top [`TITLE_SEARCH_ROWS`] rows a band of at
//!    least [`MIN_TITLE_ROWS`] rows starts, each row mostly one colour
//!    (at least [`TITLE_ROW_FRACTION`] of it) that is not the background,
//!    the colour changing at most [`GRADIENT_STEP`] per row (gradients are
//!    fine). Any colour: light, dark (a dark title bar differs from a black
//!    background by 32 levels), or accent. Its columns of that colour give
//!    the client's columns; its end the client's top. With no band, the
//!    picture is a bare client image.
//! 3. **Borders.** Up to [`MAX_BORDER`] rows or columns at each edge of the
//!    remaining rectangle that are one uniform non-background colour are
//!    window border, and are peeled off (an accent-coloured border shares
//!    the title bar's colour, so the title bar's columns include it); up to
//!    [`MAX_THICK_BORDER`] when they are the title bar's colour (the thick
//!    frames of older systems).
//! 4. **Size.** What is left is the visible client area. Its full size is
//!    what it measures, unless it is within [`SIZE_SLACK`] pixels of the
//!    size the caller expects (a hint: the scene's `<window>` or `--size`),
//!    in which case the screenshot is taken as cut a pixel or two short (or
//!    wide) and the expected size is the full one.

use image::RgbaImage;

use crate::CompareError;

/// A row is part of the title bar when this fraction of it is its dominant
/// colour. The title text, icon and buttons are drawn over it; even a row
/// through the middle of a long title stays well above this.
pub const TITLE_ROW_FRACTION: f64 = 0.35;
/// The title bar must start within this many rows of the top (border rows
/// may sit above it).
pub const TITLE_SEARCH_ROWS: u32 = 3;
/// A band thinner than this is not a title bar.
pub const MIN_TITLE_ROWS: u32 = 8;
/// A title bar much taller than this is not one (a bare image whose top
/// is one colour).
pub const MAX_TITLE_ROWS: u32 = 80;
/// How much (largest channel difference) a title bar's colour may change
/// from one row to the next: gradients change slowly, the client's first
/// row abruptly.
pub const GRADIENT_STEP: u8 = 12;
/// Two colours this close (largest channel difference) are the same
/// colour: a dark title bar (32, 32, 32) is not a black background.
pub const SAME_COLOUR: u8 = 10;
/// A pixel this close to a row's dominant colour counts as that colour
/// (anti-aliased title text and gradients).
const NEAR_DOMINANT: u8 = 16;
/// At most this many border rows or columns are peeled at each edge ...
pub const MAX_BORDER: u32 = 2;
/// ... or this many, in the title bar's colour (a thick frame).
pub const MAX_THICK_BORDER: u32 = 8;
/// A thick frame's colour is within this of the title bar's.
const FRAME_COLOUR: u8 = 24;
/// A border row or column is at least this fraction one colour.
const BORDER_FRACTION: f64 = 0.9;
/// How many pixels a screenshot's client area may differ from the
/// expected size and still be taken as that size, cropped differently.
pub const SIZE_SLACK: u32 = 4;

/// The window frame read from a screenshot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Frame {
    /// No title bar: the picture is the client area, perhaps inside
    /// one-pixel borders.
    Bare,
    /// A title bar `rows` high starting at row `top`, of this colour (its
    /// middle row's dominant colour).
    TitleBar {
        /// First row of the title bar in the screenshot.
        top: u32,
        /// Height of the title bar in pixels.
        rows: u32,
        /// RGB of its middle row's dominant colour.
        colour: [u8; 3],
    },
}

impl Frame {
    /// The frame in words, for reports: `light title bar (255,255,255),
    /// 30 rows` or `no window frame`.
    pub fn describe(&self) -> String {
        match *self {
            Frame::Bare => "no window frame".into(),
            Frame::TitleBar { rows, colour, .. } => {
                let [r, g, b] = colour;
                format!("{} title bar ({r},{g},{b}), {rows} rows", shade(colour))
            }
        }
    }
}

/// Light, dark or coloured, as a person would say it.
fn shade(c: [u8; 3]) -> &'static str {
    let max = c.iter().copied().max().unwrap_or(0);
    let min = c.iter().copied().min().unwrap_or(0);
    let l = lum(c);
    if max - min > 40 {
        "coloured"
    } else if l >= 170 {
        "light"
    } else if l < 90 {
        "dark"
    } else {
        "grey"
    }
}

/// Where the client area lies in a screenshot, and which part of the full
/// client area is visible when the screenshot was cropped too tightly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ClientArea {
    /// Left column of the visible client area in the screenshot.
    pub x: u32,
    /// Top row of the visible client area in the screenshot.
    pub y: u32,
    /// Visible width: the full width unless the window was cut off.
    pub width: u32,
    /// Visible height: the full height unless the window was cut off.
    pub height: u32,
    /// Column of the full client area where the visible part starts: 0
    /// unless the screenshot cut the window's left side.
    pub client_x: u32,
    /// Row of the full client area where the visible part starts (always 0:
    /// a found title bar proves the top is present).
    pub client_y: u32,
    /// The full client area's width: what a render to compare must have.
    pub client_width: u32,
    /// The full client area's height.
    pub client_height: u32,
    /// The frame around it.
    pub frame: Frame,
}

impl ClientArea {
    /// The visible client area cut out of the screenshot it was found in.
    pub fn crop_screenshot(&self, screenshot: &RgbaImage) -> RgbaImage {
        image::imageops::crop_imm(screenshot, self.x, self.y, self.width, self.height).to_image()
    }

    /// The same region cut out of a full-size render, so a render can be
    /// compared with a screenshot that shows only part of the window.
    pub fn crop_render(&self, render: &RgbaImage) -> RgbaImage {
        image::imageops::crop_imm(
            render,
            self.client_x,
            self.client_y,
            self.width,
            self.height,
        )
        .to_image()
    }

    /// Whether the whole client area of this size is visible.
    pub fn is_complete(&self, expected_width: u32, expected_height: u32) -> bool {
        self.width == expected_width && self.height == expected_height
    }

    /// Whether the whole client area is visible in the screenshot.
    pub fn is_whole(&self) -> bool {
        self.is_complete(self.client_width, self.client_height)
    }

    /// Compact, for tables: `512x512+1+31`, with the visible part when the
    /// screenshot was cut (`512x512+1+31 (512x509 visible)`).
    pub fn describe(&self) -> String {
        let mut s = format!(
            "{}x{}+{}+{}",
            self.client_width, self.client_height, self.x, self.y
        );
        if !self.is_whole() {
            s.push_str(&format!(" ({}x{} visible)", self.width, self.height));
        }
        s
    }
}

/// Finds the client area in a screenshot; `expected_width` ×
/// `expected_height` is a hint (see the module notes): the picture
/// decides, the hint only settles a pixel or two of cropping.
pub fn find_client_area(
    screenshot: &RgbaImage,
    expected_width: u32,
    expected_height: u32,
) -> Result<ClientArea, CompareError> {
    let (w, h) = screenshot.dimensions();
    if w == 0 || h == 0 {
        return Err(CompareError::NoClientArea {
            width: w,
            height: h,
            why: "the picture is empty".into(),
        });
    }
    let background = dominant(sample(screenshot)).0;
    let title = title_band(screenshot, background);
    let (mut left, mut right, mut top) = match title {
        Some(t) => {
            let (l, r) = title_columns(screenshot, t.start, t.end);
            (l, r, t.end)
        }
        None => (0, w, 0),
    };
    let mut bottom = h;
    // Border colours seen so far: a bottom border has the sides' colour.
    let mut border_colours: Vec<[u8; 3]> = Vec::new();
    // A top border, or a line under the title bar.
    for _ in 0..MAX_BORDER {
        match border_colour(row_pixels(screenshot, top, left, right), background) {
            Some(c) if bottom - top > 1 => {
                border_colours.push(c);
                top += 1;
            }
            _ => break,
        }
    }
    // Beyond MAX_BORDER, a border is peeled only in the title bar's own
    // colour: the thick frames of older systems.
    let title_colour = title.map(|t| t.colour);
    let may_peel = |i: u32, c: [u8; 3]| {
        i < MAX_BORDER || title_colour.is_some_and(|t| near(t, c, FRAME_COLOUR))
    };
    for i in 0..MAX_THICK_BORDER {
        match border_colour(col_pixels(screenshot, left, top, bottom), background) {
            Some(c) if right - left > 1 && may_peel(i, c) => {
                border_colours.push(c);
                left += 1;
            }
            _ => break,
        }
    }
    for i in 0..MAX_THICK_BORDER {
        match border_colour(col_pixels(screenshot, right - 1, top, bottom), background) {
            Some(c) if right - left > 1 && may_peel(i, c) => {
                border_colours.push(c);
                right -= 1;
            }
            _ => break,
        }
    }
    if let Some(t) = title
        && t.start > 0
    {
        // The row above the title bar is the frame's top border.
        border_colours.push(dominant(row_pixels(screenshot, 0, 0, w)).0);
    }
    for i in 0..MAX_THICK_BORDER {
        let row = row_pixels(screenshot, bottom - 1, left, right);
        match border_colour(row, background) {
            Some(c)
                if bottom - top > 1
                    && may_peel(i, c)
                    && (border_colours.iter().any(|b| near(*b, c, SAME_COLOUR))
                        || is_grey_border(c)) =>
            {
                bottom -= 1;
            }
            _ => break,
        }
    }
    let (vw, vh) = (right - left, bottom - top);
    if vw == 0 || vh == 0 {
        return Err(CompareError::NoClientArea {
            width: w,
            height: h,
            why: "nothing is left inside the window frame".into(),
        });
    }
    let frame = match title {
        Some(t) => Frame::TitleBar {
            top: t.start,
            rows: t.end - t.start,
            colour: t.colour,
        },
        None => Frame::Bare,
    };
    let fits = |v: u32, e: u32| v.abs_diff(e) <= SIZE_SLACK;
    if !(fits(vw, expected_width) && fits(vh, expected_height)) {
        return Ok(ClientArea {
            x: left,
            y: top,
            width: vw,
            height: vh,
            client_x: 0,
            client_y: 0,
            client_width: vw,
            client_height: vh,
            frame,
        });
    }
    // The hint's size, the screenshot cut or padded by a pixel or two.
    let (x, width, client_x) = if vw >= expected_width {
        (left, expected_width, 0)
    } else if left == 0 {
        // Cut on the left: the visible columns are the client's last ones.
        (0, vw, expected_width - vw)
    } else {
        (left, vw, 0)
    };
    Ok(ClientArea {
        x,
        y: top,
        width,
        height: vh.min(expected_height),
        client_x,
        client_y: 0,
        client_width: expected_width,
        client_height: expected_height,
        frame,
    })
}

/// Finds the client area and cuts it out, the usual pair of steps.
pub fn crop_client(
    screenshot: &RgbaImage,
    expected_width: u32,
    expected_height: u32,
) -> Result<(ClientArea, RgbaImage), CompareError> {
    let area = find_client_area(screenshot, expected_width, expected_height)?;
    Ok((area, area.crop_screenshot(screenshot)))
}

fn rgb(p: &image::Rgba<u8>) -> [u8; 3] {
    [p.0[0], p.0[1], p.0[2]]
}

fn lum(c: [u8; 3]) -> u32 {
    (u32::from(c[0]) + u32::from(c[1]) + u32::from(c[2])) / 3
}

fn near(a: [u8; 3], b: [u8; 3], tol: u8) -> bool {
    (0..3).all(|k| a[k].abs_diff(b[k]) <= tol)
}

/// The dominant colour of some pixels (the mean of the fullest 16-level
/// bin) and the fraction of them within [`NEAR_DOMINANT`] of it.
fn dominant(pixels: Vec<[u8; 3]>) -> ([u8; 3], f64) {
    if pixels.is_empty() {
        return ([0, 0, 0], 0.0);
    }
    let bin = |c: [u8; 3]| {
        (usize::from(c[0] >> 4) << 8) | (usize::from(c[1] >> 4) << 4) | usize::from(c[2] >> 4)
    };
    let mut counts = vec![0u32; 4096];
    for &c in &pixels {
        counts[bin(c)] += 1;
    }
    let best = (0..counts.len()).max_by_key(|&i| counts[i]).unwrap_or(0);
    let mut sum = [0u64; 3];
    let mut n = 0u64;
    for &c in pixels.iter().filter(|&&c| bin(c) == best) {
        for k in 0..3 {
            sum[k] += u64::from(c[k]);
        }
        n += 1;
    }
    let n = n.max(1);
    let mean = [(sum[0] / n) as u8, (sum[1] / n) as u8, (sum[2] / n) as u8];
    let close = pixels
        .iter()
        .filter(|&&c| near(c, mean, NEAR_DOMINANT))
        .count();
    (mean, close as f64 / pixels.len() as f64)
}

/// Every fourth pixel of every fourth row: enough for the background.
fn sample(img: &RgbaImage) -> Vec<[u8; 3]> {
    (0..img.height())
        .step_by(4)
        .flat_map(|y| (0..img.width()).step_by(4).map(move |x| (x, y)))
        .map(|(x, y)| rgb(img.get_pixel(x, y)))
        .collect()
}

fn row_pixels(img: &RgbaImage, y: u32, x0: u32, x1: u32) -> Vec<[u8; 3]> {
    (x0..x1).map(|x| rgb(img.get_pixel(x, y))).collect()
}

fn col_pixels(img: &RgbaImage, x: u32, y0: u32, y1: u32) -> Vec<[u8; 3]> {
    (y0..y1).map(|y| rgb(img.get_pixel(x, y))).collect()
}

/// The colour of a border line: one colour almost all along, and not the
/// background's.
fn border_colour(pixels: Vec<[u8; 3]>, background: [u8; 3]) -> Option<[u8; 3]> {
    let (c, fraction) = dominant(pixels);
    (fraction >= BORDER_FRACTION && !near(c, background, SAME_COLOUR)).then_some(c)
}

/// The mid grey of a Windows border line (the course's screenshots'
/// bottom rows), also peeled when no side border was there to compare.
fn is_grey_border(c: [u8; 3]) -> bool {
    let max = c.iter().copied().max().unwrap_or(0);
    let min = c.iter().copied().min().unwrap_or(0);
    (20..=160).contains(&lum(c)) && max - min <= 16
}

#[derive(Debug, Clone, Copy)]
struct TitleBand {
    start: u32,
    end: u32,
    colour: [u8; 3],
}

/// The title bar's rows `[start, end)`, if one starts near the top.
fn title_band(img: &RgbaImage, background: [u8; 3]) -> Option<TitleBand> {
    let (w, h) = img.dimensions();
    let row = |y: u32| dominant(row_pixels(img, y, 0, w));
    let is_title =
        |(c, f): ([u8; 3], f64)| f >= TITLE_ROW_FRACTION && !near(c, background, SAME_COLOUR);
    for start in 0..TITLE_SEARCH_ROWS.min(h) {
        let first = row(start);
        if !is_title(first) {
            continue;
        }
        let mut colours = vec![first.0];
        let mut end = start + 1;
        while end < h && end - start <= MAX_TITLE_ROWS {
            let r = row(end);
            let prev = colours[colours.len() - 1];
            if !is_title(r) || !near(r.0, prev, GRADIENT_STEP) {
                break;
            }
            colours.push(r.0);
            end += 1;
        }
        let rows = end - start;
        if (MIN_TITLE_ROWS..=MAX_TITLE_ROWS).contains(&rows) && end < h {
            return Some(TitleBand {
                start,
                end,
                colour: colours[colours.len() / 2],
            });
        }
    }
    None
}

/// The columns `[left, right)` that are title-bar coloured in most title
/// rows: the window's inner width (with an accent border of the same
/// colour, the border too, peeled later).
fn title_columns(img: &RgbaImage, start: u32, end: u32) -> (u32, u32) {
    let w = img.width();
    let colours: Vec<[u8; 3]> = (start..end)
        .map(|y| dominant(row_pixels(img, y, 0, w)).0)
        .collect();
    let is_title_col = |x: u32| {
        (start..end)
            .zip(&colours)
            .filter(|&(y, &c)| near(rgb(img.get_pixel(x, y)), c, NEAR_DOMINANT))
            .count()
            * 2
            >= colours.len()
    };
    let left = (0..w).find(|&x| is_title_col(x)).unwrap_or(0);
    let right = (0..w).rev().find(|&x| is_title_col(x)).map_or(w, |x| x + 1);
    (left, right.max(left))
}

#[cfg(test)]
mod tests;

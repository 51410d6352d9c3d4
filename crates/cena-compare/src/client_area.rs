//! Finding the rendered area inside a window screenshot.
//!
//! The course's references are Windows screenshots: a one-pixel grey border,
//! a light title bar about 30 rows high, then the client area. Several were
//! cropped a pixel or two differently (a border missing, an extra black
//! column, the bottom rows cut off), so offsets are read from the image:
//! the title bar is the one feature every screenshot has, and on these
//! windows it spans exactly the client area's columns and ends where the
//! client area begins.

use image::RgbaImage;

use crate::CompareError;

/// A pixel brighter than this (mean of R, G, B) is title-bar coloured.
const LIGHT: u32 = 200;
/// A row is part of the title bar when this fraction of it is light. The
/// title text, icon and buttons are dark; even a row through the middle of
/// a long title stays well above this.
const TITLE_ROW_FRACTION: f64 = 0.35;
/// The title bar must start within this many rows of the top (a border
/// row may sit above it).
const TITLE_SEARCH_ROWS: u32 = 3;
/// A light band thinner than this is not a title bar.
const MIN_TITLE_ROWS: u32 = 8;
/// How many pixels a screenshot's client area may exceed the expected size
/// by (an extra border row or column) before the size is taken as wrong.
const SIZE_SLACK: u32 = 4;

/// Where the client area lies in a screenshot, and which part of the full
/// client area is visible when the screenshot was cropped too tightly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ClientArea {
    /// Left column of the visible client area in the screenshot.
    pub x: u32,
    /// Top row of the visible client area in the screenshot.
    pub y: u32,
    /// Visible width: the expected width unless the window was cut off.
    pub width: u32,
    /// Visible height: the expected height unless the window was cut off.
    pub height: u32,
    /// Column of the full client area where the visible part starts: 0
    /// unless the screenshot cut the window's left side.
    pub client_x: u32,
    /// Row of the full client area where the visible part starts (always 0:
    /// a found title bar proves the top is present).
    pub client_y: u32,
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

    /// Whether the whole expected client area is visible.
    pub fn is_complete(&self, expected_width: u32, expected_height: u32) -> bool {
        self.width == expected_width && self.height == expected_height
    }
}

/// Finds the `expected_width` × `expected_height` client area in a
/// screenshot. An image of exactly that size is taken as already cropped.
pub fn find_client_area(
    screenshot: &RgbaImage,
    expected_width: u32,
    expected_height: u32,
) -> Result<ClientArea, CompareError> {
    let (w, h) = screenshot.dimensions();
    if (w, h) == (expected_width, expected_height) {
        return Ok(ClientArea {
            x: 0,
            y: 0,
            width: w,
            height: h,
            client_x: 0,
            client_y: 0,
        });
    }
    let no_title = CompareError::NoTitleBar {
        width: w,
        height: h,
        expected_width,
        expected_height,
    };
    let (title_start, title_end) = title_rows(screenshot).ok_or(no_title)?;
    let (left, right) = title_columns(screenshot, title_start, title_end);
    let available = right - left;
    // A window clearly larger than asked for means the size is wrong, not
    // that the screenshot was cropped oddly (those differ by a pixel or two):
    // cropping a corner of it would compare the wrong pixels.
    let client_height = h - title_end;
    if available > expected_width + SIZE_SLACK || client_height > expected_height + SIZE_SLACK {
        return Err(CompareError::ClientAreaLarger {
            width: available,
            height: client_height,
            expected_width,
            expected_height,
        });
    }
    let (x, width, client_x) = if available >= expected_width {
        (left, expected_width, 0)
    } else if left == 0 {
        // Cut on the left: the visible columns are the client's last ones.
        (0, available, expected_width - available)
    } else {
        (left, available, 0)
    };
    let y = title_end;
    let mut below = h - y;
    if below <= expected_height && below > 0 && is_border_row(screenshot, y + below - 1, x, width) {
        below -= 1;
    }
    Ok(ClientArea {
        x,
        y,
        width,
        height: below.min(expected_height),
        client_x,
        client_y: 0,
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

fn lum(p: &image::Rgba<u8>) -> u32 {
    (u32::from(p.0[0]) + u32::from(p.0[1]) + u32::from(p.0[2])) / 3
}

fn is_title_row(img: &RgbaImage, y: u32) -> bool {
    let light = (0..img.width())
        .filter(|&x| lum(img.get_pixel(x, y)) >= LIGHT)
        .count();
    light as f64 >= TITLE_ROW_FRACTION * f64::from(img.width())
}

/// The rows `[start, end)` of the title bar, if there is one near the top.
fn title_rows(img: &RgbaImage) -> Option<(u32, u32)> {
    let search = TITLE_SEARCH_ROWS.min(img.height());
    let start = (0..search).find(|&y| is_title_row(img, y))?;
    let end = (start..img.height())
        .find(|&y| !is_title_row(img, y))
        .unwrap_or(img.height());
    (end - start >= MIN_TITLE_ROWS && end < img.height()).then_some((start, end))
}

/// The columns `[left, right)` that are light in most title rows: the
/// window's inner width, without the border columns at either side.
fn title_columns(img: &RgbaImage, start: u32, end: u32) -> (u32, u32) {
    let rows = end - start;
    let is_title_col = |x: u32| {
        (start..end)
            .filter(|&y| lum(img.get_pixel(x, y)) >= LIGHT)
            .count()
            * 2
            >= rows as usize
    };
    let left = (0..img.width()).find(|&x| is_title_col(x)).unwrap_or(0);
    let right = (0..img.width())
        .rev()
        .find(|&x| is_title_col(x))
        .map_or(img.width(), |x| x + 1);
    (left, right.max(left))
}

/// A window border row: nearly uniform mid grey across the client's columns,
/// unlike both a black background and textured scene content.
fn is_border_row(img: &RgbaImage, y: u32, x: u32, width: u32) -> bool {
    if width == 0 {
        return false;
    }
    let values: Vec<f64> = (x..x + width)
        .map(|xx| f64::from(lum(img.get_pixel(xx, y))))
        .collect();
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    (20.0..=160.0).contains(&mean) && var.sqrt() < 12.0
}

#[cfg(test)]
mod tests;

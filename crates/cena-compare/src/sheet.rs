//! Side-by-side sheets: one row per comparison (reference | ours | diff),
//! each under a label, so a whole conformance run can be judged at a glance
//! and committed as a single picture.

use image::{Rgba, RgbaImage};

use crate::font::{self, HEIGHT};

/// The gap and frame colour, lighter than black so black images stay
/// distinguishable from the space between them.
const BACKGROUND: Rgba<u8> = Rgba([40, 40, 48, 255]);
const HEADER: Rgba<u8> = Rgba([230, 230, 230, 255]);
const GAP: u32 = 6;
const TEXT_SCALE: u32 = 2;

/// One row of a sheet.
#[derive(Debug, Clone)]
pub struct SheetRow {
    /// Text above the row, for example the test name and its figures.
    pub label: String,
    /// The label's colour, so a failing row stands out.
    pub label_colour: Rgba<u8>,
    /// The images, left to right; they may differ in size.
    pub cells: Vec<RgbaImage>,
}

/// Colour for the label of a row that met its bar.
pub const PASS_COLOUR: Rgba<u8> = Rgba([120, 230, 120, 255]);
/// Colour for the label of a row that missed its bar.
pub const FAIL_COLOUR: Rgba<u8> = Rgba([255, 110, 110, 255]);

/// Lays the rows out on one image, column headers on top, every cell first
/// shrunk by `shrink` (1 keeps full size) so sheets for documentation stay
/// small.
pub fn make_sheet(headers: &[&str], rows: &[SheetRow], shrink: u32) -> RgbaImage {
    let shrink = shrink.max(1);
    let shrunk: Vec<Vec<RgbaImage>> = rows
        .iter()
        .map(|r| r.cells.iter().map(|c| shrink_image(c, shrink)).collect())
        .collect();
    let columns = shrunk
        .iter()
        .map(Vec::len)
        .max()
        .unwrap_or(0)
        .max(headers.len()) as u32;
    let cell_w = shrunk
        .iter()
        .flatten()
        .map(RgbaImage::width)
        .max()
        .unwrap_or(0);
    let cell_h = shrunk
        .iter()
        .flatten()
        .map(RgbaImage::height)
        .max()
        .unwrap_or(0);
    let text_h = HEIGHT * TEXT_SCALE + GAP;
    let label_w = rows
        .iter()
        .map(|r| font::text_width(&r.label, TEXT_SCALE))
        .max()
        .unwrap_or(0);
    let width = (GAP + columns * (cell_w + GAP)).max(label_w + 2 * GAP);
    let row_h = text_h + cell_h + GAP;
    let height = GAP + text_h + rows.len() as u32 * row_h;
    let mut sheet = RgbaImage::from_pixel(width, height, BACKGROUND);
    for (i, h) in headers.iter().enumerate() {
        let x = GAP + i as u32 * (cell_w + GAP);
        font::draw_text(&mut sheet, x, GAP, h, TEXT_SCALE, HEADER);
    }
    for (r, (row, cells)) in rows.iter().zip(&shrunk).enumerate() {
        let top = GAP + text_h + r as u32 * row_h;
        font::draw_text(
            &mut sheet,
            GAP,
            top,
            &row.label,
            TEXT_SCALE,
            row.label_colour,
        );
        for (c, cell) in cells.iter().enumerate() {
            let x = GAP + c as u32 * (cell_w + GAP);
            image::imageops::replace(&mut sheet, cell, x.into(), (top + text_h).into());
        }
    }
    sheet
}

/// Averages `factor`×`factor` blocks (partial blocks at the edges included),
/// which keeps thin lines visible as grey rather than dropping them the way
/// nearest-neighbour sampling would.
pub fn shrink_image(img: &RgbaImage, factor: u32) -> RgbaImage {
    if factor <= 1 {
        return img.clone();
    }
    let w = img.width().div_ceil(factor);
    let h = img.height().div_ceil(factor);
    RgbaImage::from_fn(w, h, |x, y| {
        let (mut sum, mut n) = ([0u32; 4], 0u32);
        for yy in y * factor..((y + 1) * factor).min(img.height()) {
            for xx in x * factor..((x + 1) * factor).min(img.width()) {
                let p = img.get_pixel(xx, yy).0;
                for k in 0..4 {
                    sum[k] += u32::from(p[k]);
                }
                n += 1;
            }
        }
        Rgba(sum.map(|s| (s / n.max(1)) as u8))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_land_in_columns_below_their_label() {
        let red = RgbaImage::from_pixel(20, 10, Rgba([255, 0, 0, 255]));
        let blue = RgbaImage::from_pixel(20, 12, Rgba([0, 0, 255, 255]));
        let rows = vec![
            SheetRow {
                label: "A".into(),
                label_colour: PASS_COLOUR,
                cells: vec![red.clone(), blue.clone()],
            },
            SheetRow {
                label: "B".into(),
                label_colour: FAIL_COLOUR,
                cells: vec![blue, red],
            },
        ];
        let s = make_sheet(&["REF", "OURS"], &rows, 1);
        let text_h = HEIGHT * TEXT_SCALE + GAP;
        let row_h = text_h + 12 + GAP;
        let top0 = GAP + text_h + text_h;
        assert_eq!(s.get_pixel(GAP, top0).0, [255, 0, 0, 255]);
        assert_eq!(s.get_pixel(GAP + 26, top0).0, [0, 0, 255, 255]);
        assert_eq!(s.get_pixel(GAP, top0 + row_h).0, [0, 0, 255, 255]);
        assert_eq!(s.get_pixel(GAP + 26, top0 + row_h).0, [255, 0, 0, 255]);
        // Red is only 10 rows high: below it is background.
        assert_eq!(*s.get_pixel(GAP, top0 + 11), BACKGROUND);
        assert_eq!(s.height(), GAP + text_h + 2 * row_h);
    }

    #[test]
    fn shrinking_averages_blocks() {
        let img = RgbaImage::from_fn(3, 2, |x, _| {
            if x == 0 {
                Rgba([200, 0, 0, 255])
            } else {
                Rgba([0, 0, 0, 255])
            }
        });
        let s = shrink_image(&img, 2);
        assert_eq!(s.dimensions(), (2, 1));
        assert_eq!(s.get_pixel(0, 0).0, [100, 0, 0, 255]);
        assert_eq!(s.get_pixel(1, 0).0, [0, 0, 0, 255]);
    }
}

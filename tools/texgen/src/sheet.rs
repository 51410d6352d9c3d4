//! A contact sheet: every texture scaled into one PNG, so the whole set can
//! be reviewed (or shown in the gallery) at a glance.

use crate::canvas::{Canvas, Rgba};

const CELL_W: u32 = 256;
const CELL_H: u32 = 128;
const COLUMNS: u32 = 4;
const GAP: u32 = 4;

/// Lays the canvases out left to right, top to bottom, each scaled to a
/// 256 × 128 cell by box filtering (alpha shown over mid grey).
pub fn contact_sheet(canvases: &[Canvas]) -> Canvas {
    let rows = (canvases.len() as u32).div_ceil(COLUMNS);
    let width = COLUMNS * (CELL_W + GAP) + GAP;
    let height = rows * (CELL_H + GAP) + GAP;
    Canvas::from_fn(width, height, |x, y| {
        let (cx, cy) = (
            x.saturating_sub(GAP) / (CELL_W + GAP),
            y.saturating_sub(GAP) / (CELL_H + GAP),
        );
        let (lx, ly) = (
            x as i64 - (GAP + cx * (CELL_W + GAP)) as i64,
            y as i64 - (GAP + cy * (CELL_H + GAP)) as i64,
        );
        let index = (cy * COLUMNS + cx) as usize;
        match canvases.get(index) {
            Some(c) if lx >= 0 && ly >= 0 && lx < CELL_W as i64 && ly < CELL_H as i64 => {
                sample_box(c, lx as u32, ly as u32)
            }
            _ => Rgba::new(0.15, 0.15, 0.15, 1.0),
        }
    })
}

/// The average of the source pixels under one cell pixel.
fn sample_box(c: &Canvas, x: u32, y: u32) -> Rgba {
    let (x0, x1) = (
        x * c.width / CELL_W,
        ((x + 1) * c.width / CELL_W).max(x * c.width / CELL_W + 1),
    );
    let (y0, y1) = (
        y * c.height / CELL_H,
        ((y + 1) * c.height / CELL_H).max(y * c.height / CELL_H + 1),
    );
    let mut sum = Rgba::ZERO;
    for sy in y0..y1.min(c.height) {
        for sx in x0..x1.min(c.width) {
            let p = c.pixels[(sy * c.width + sx) as usize];
            let grey = Rgba::new(0.5, 0.5, 0.5, 1.0);
            sum += grey + (p - grey) * p.w;
        }
    }
    let n = ((y1.min(c.height) - y0) * (x1.min(c.width) - x0)).max(1) as f32;
    let mut out = sum / n;
    out.w = 1.0;
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_hold_their_canvases_in_order() {
        let red = Canvas::from_fn(512, 256, |_, _| Rgba::new(1.0, 0.0, 0.0, 1.0));
        let blue = Canvas::from_fn(100, 100, |_, _| Rgba::new(0.0, 0.0, 1.0, 1.0));
        let s = contact_sheet(&[red, blue]);
        assert_eq!(s.width, COLUMNS * (CELL_W + GAP) + GAP);
        let at = |x: u32, y: u32| s.pixels[(y * s.width + x) as usize];
        assert_eq!(at(GAP + 10, GAP + 10), Rgba::new(1.0, 0.0, 0.0, 1.0));
        assert_eq!(
            at(2 * GAP + CELL_W + 10, GAP + 10),
            Rgba::new(0.0, 0.0, 1.0, 1.0)
        );
    }
}

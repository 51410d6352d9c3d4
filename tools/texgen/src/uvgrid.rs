//! A UV test grid: 8 × 8 cells, each a distinct colour (hue across, lightness
//! down) and labelled like a chessboard, A1 at the top left of the image.
//! On a model it shows at a glance how the primitive lays its texture out:
//! which way u and v run, where the seam is, and how much cells stretch.

use crate::canvas::{Canvas, Rgba, mix};

const CELLS: u32 = 8;

/// 5 × 7 glyphs for the labels, one string of bits per row.
fn glyph(ch: char) -> [&'static str; 7] {
    match ch {
        'A' => [
            "01110", "10001", "10001", "11111", "10001", "10001", "10001",
        ],
        'B' => [
            "11110", "10001", "10001", "11110", "10001", "10001", "11110",
        ],
        'C' => [
            "01110", "10001", "10000", "10000", "10000", "10001", "01110",
        ],
        'D' => [
            "11110", "10001", "10001", "10001", "10001", "10001", "11110",
        ],
        'E' => [
            "11111", "10000", "10000", "11110", "10000", "10000", "11111",
        ],
        'F' => [
            "11111", "10000", "10000", "11110", "10000", "10000", "10000",
        ],
        'G' => [
            "01110", "10001", "10000", "10111", "10001", "10001", "01111",
        ],
        'H' => [
            "10001", "10001", "10001", "11111", "10001", "10001", "10001",
        ],
        '1' => [
            "00100", "01100", "00100", "00100", "00100", "00100", "01110",
        ],
        '2' => [
            "01110", "10001", "00001", "00010", "00100", "01000", "11111",
        ],
        '3' => [
            "11111", "00010", "00100", "00010", "00001", "10001", "01110",
        ],
        '4' => [
            "00010", "00110", "01010", "10010", "11111", "00010", "00010",
        ],
        '5' => [
            "11111", "10000", "11110", "00001", "00001", "10001", "01110",
        ],
        '6' => [
            "00110", "01000", "10000", "11110", "10001", "10001", "01110",
        ],
        '7' => [
            "11111", "00001", "00010", "00100", "01000", "01000", "01000",
        ],
        '8' => [
            "01110", "10001", "10001", "01110", "10001", "10001", "01110",
        ],
        _ => ["00000"; 7],
    }
}

/// Whether pixel (x, y) of a label drawn at `scale` pixels per font dot is inked.
fn label_ink(text: &str, x: i64, y: i64, scale: i64) -> bool {
    if x < 0 || y < 0 {
        return false;
    }
    let (gx, gy) = (x / scale, y / scale);
    let (index, col) = ((gx / 6) as usize, (gx % 6) as usize);
    if gy >= 7 || col >= 5 {
        return false;
    }
    text.chars()
        .nth(index)
        .is_some_and(|c| glyph(c)[gy as usize].as_bytes()[col] == b'1')
}

/// A colour from hue (turns), saturation and value.
fn hsv(h: f32, s: f32, v: f32) -> Rgba {
    let h6 = h.rem_euclid(1.0) * 6.0;
    let f = h6.fract();
    let (p, q, t) = (v * (1.0 - s), v * (1.0 - s * f), v * (1.0 - s * (1.0 - f)));
    let (r, g, b) = match h6 as u32 {
        0 => (v, t, p),
        1 => (q, v, p),
        2 => (p, v, t),
        3 => (p, q, v),
        4 => (t, p, v),
        _ => (v, p, q),
    };
    Rgba::new(r, g, b, 1.0)
}

/// The grid image, `size` × `size` pixels.
pub fn uv_grid(size: u32) -> Canvas {
    let cell = size / CELLS;
    let scale = (cell / 24).max(1) as i64;
    Canvas::from_fn(size, size, |x, y| {
        let (cx, cy) = ((x / cell).min(CELLS - 1), (y / cell).min(CELLS - 1));
        let (lx, ly) = (x % cell, y % cell);
        let mut c = hsv(cx as f32 / CELLS as f32, 0.65, 0.95 - 0.06 * cy as f32);
        // Fine lines every eighth of a cell, bold lines between cells.
        let fine = cell / 8;
        if fine > 0 && (lx % fine == 0 || ly % fine == 0) {
            c = mix(c, Rgba::new(1.0, 1.0, 1.0, 1.0), 0.25);
        }
        if lx < 2 || ly < 2 || lx + 2 >= cell || ly + 2 >= cell {
            c = Rgba::new(0.1, 0.1, 0.1, 1.0);
        }
        let text: String = [(b'A' + cx as u8) as char, (b'1' + cy as u8) as char]
            .iter()
            .collect();
        let origin = (cell as i64 / 4, cell as i64 / 3);
        if label_ink(&text, lx as i64 - origin.0, ly as i64 - origin.1, scale * 2) {
            c = Rgba::new(0.05, 0.05, 0.05, 1.0);
        }
        c
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_cell_has_its_own_colour() {
        let g = uv_grid(256);
        let mut seen = Vec::new();
        for cy in 0..CELLS {
            for cx in 0..CELLS {
                // A point inside the cell clear of lines and the label.
                let p = g.get(cx * 32 + 28, cy * 32 + 28);
                assert!(
                    seen.iter()
                        .all(|q: &Rgba| (*q - p).abs().max_element() > 0.02),
                    "cell {cx},{cy} repeats colour {p}"
                );
                seen.push(p);
            }
        }
    }

    #[test]
    fn labels_are_inked_where_the_font_says() {
        // 'A' row 0 is 01110; '1' row 6 is 01110, drawn after a one-dot gap.
        assert!(!label_ink("A1", 0, 0, 1));
        assert!(label_ink("A1", 1, 0, 1));
        assert!(!label_ink("A1", 5, 3, 1), "the gap between glyphs is blank");
        assert!(label_ink("A1", 7, 6, 1));
        assert!(label_ink("A1", 14, 12, 2), "scale 2 doubles every dot");
        assert!(!label_ink("A1", 0, 7, 1), "nothing below the glyphs");
    }
}

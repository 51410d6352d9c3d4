//! The `.3d` vertex lines of a [`SeparableGrid`]: each distinct number is
//! formatted once, and every line is put together from those texts.
//!
//! An axis-aligned face of `(d + 1)²` vertices has only `3 (d + 1) + 4`
//! distinct numbers (two coordinates, two texture coordinates, and the
//! fixed ones), so `box 2 500`'s 12 M numbers are 3,000 texts. Even found
//! in [`super::column_cache::ColumnCache`], each number cost a comparison
//! of its bits and a copy of its length; here a line is eight fixed-size
//! copies, whatever the numbers.

use std::io::Write;

use super::text::{Schedule, format_parallel, push_f32};
use super::threed_write::BLOCK;
use crate::{GridNumber, SeparableGrid};

/// Room for a number's text and the separator after it, copied whole: an
/// `f32` written shortest is at most 17 bytes with its sign (`ryu` and
/// `zmij` both), so 32 leaves room for the separator and a fixed-size copy
/// that the compiler turns into two vector moves.
const SLOT: usize = 32;

/// A number's text and the space or newline that follows it.
#[derive(Clone, Copy)]
struct Text {
    bytes: [u8; SLOT],
    len: usize,
}

/// The texts of one of a line's numbers, and how a vertex picks its own.
struct Number {
    texts: Vec<Text>,
    kind: Kind,
}

#[derive(Clone, Copy)]
enum Kind {
    Fixed,
    ByRow,
    ByColumn,
}

/// Every number's texts, made once for the whole grid.
struct Texts {
    numbers: [Number; 8],
    columns: usize,
    /// The longest line, for the buffer's reservation.
    longest: usize,
}

impl Texts {
    fn new(grid: &SeparableGrid) -> Self {
        let mut ryu = ryu::Buffer::new();
        let mut longest = 0;
        let numbers = std::array::from_fn(|k| {
            let separator = if k == 7 { b'\n' } else { b' ' };
            let (values, kind) = match &grid.numbers[k] {
                GridNumber::Fixed(v) => (std::slice::from_ref(v), Kind::Fixed),
                GridNumber::ByRow(v) => (v.as_slice(), Kind::ByRow),
                GridNumber::ByColumn(v) => (v.as_slice(), Kind::ByColumn),
            };
            let texts: Vec<Text> = values
                .iter()
                .map(|&v| text(v, separator, &mut ryu))
                .collect();
            longest += texts.iter().map(|t| t.len).max().unwrap_or(0);
            Number { texts, kind }
        });
        Texts {
            numbers,
            columns: grid.columns,
            longest,
        }
    }

    /// Appends the lines of `rows`.
    fn format_rows(&self, rows: &[usize], out: &mut Vec<u8>) {
        out.reserve(rows.len() * self.columns * self.longest);
        // Eight slots: a line is at most 8 × 18 bytes, and the last copy
        // starts before the 7th slot's end. Each text goes in as its whole
        // slot (a copy of a fixed size is two vector moves) and the next
        // one overwrites its tail; the line then goes out in one copy.
        let mut line = [0u8; 8 * SLOT];
        for &r in rows {
            // For this row, each number's texts and its step from one
            // column to the next: by-column numbers step, the rest stay.
            let picks: [(&[Text], usize); 8] = std::array::from_fn(|k| {
                let n = &self.numbers[k];
                match n.kind {
                    Kind::Fixed => (&n.texts[..1], 0),
                    Kind::ByRow => (&n.texts[r..=r], 0),
                    Kind::ByColumn => (&n.texts[..], 1),
                }
            });
            for c in 0..self.columns {
                let mut end = 0;
                for (texts, step) in picks {
                    let t = &texts[c * step];
                    line[end..end + SLOT].copy_from_slice(&t.bytes);
                    end += t.len;
                }
                out.extend_from_slice(&line[..end]);
            }
        }
    }
}

/// `v` as the `.3d` writer writes it (`push_f32`, the text every other
/// path gives), then `separator`.
fn text(v: f32, separator: u8, ryu: &mut ryu::Buffer) -> Text {
    let mut s = Vec::with_capacity(SLOT);
    push_f32(&mut s, v, ryu);
    s.push(separator);
    let mut bytes = [0; SLOT];
    // An f32's shortest text is at most 17 bytes: a true invariant.
    bytes[..s.len()].copy_from_slice(&s);
    Text {
        bytes,
        len: s.len(),
    }
}

/// Writes `grid`'s vertex lines, the same bytes as the `.3d` writer gives
/// its vertices, formatted on all threads a block of rows at a time.
/// `grid` must be [`SeparableGrid::is_consistent`].
pub(super) fn write_grid_vertices<W: Write>(
    grid: &SeparableGrid,
    w: &mut W,
) -> std::io::Result<()> {
    let texts = Texts::new(grid);
    let rows: Vec<usize> = (0..grid.rows).collect();
    let per_block = (BLOCK / grid.columns.max(1)).max(1);
    format_parallel(
        &rows,
        per_block,
        Schedule::Next,
        |rows, out| texts.format_rows(rows, out),
        |b| w.write_all(b),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_longest_texts_fit_their_slot() {
        let mut ryu = ryu::Buffer::new();
        for v in [
            -f32::MIN_POSITIVE,
            -1.1754942e-38,
            -1.0e-45,
            -0.0000012345678,
            -9_999_999_000_000.0,
            -1.0e13,
            -f32::MAX,
            f32::NEG_INFINITY,
            f32::NAN,
        ] {
            let t = text(v, b' ', &mut ryu);
            assert!(t.len <= 18, "{v}: {} bytes", t.len);
        }
    }
}

//! Lines of numbers whose magnitudes repeat, formatted once each: the
//! `.3d` writer's vertex lines, where a grid's coordinates, the texture
//! coordinates, constant normals and the mirror images of a symmetric
//! model recur.
//!
//! A number's text is the text of its magnitude with a `-` before it when
//! the sign bit is set, which is how ryu and zmij write every finite
//! number; the magnitude's text is found, in this order:
//! - in the column's last number (a row of a grid, a constant normal);
//! - in the number three columns to the left on the same line (a unit
//!   sphere's normal is its position);
//! - in the **ring**: the same group of columns on the line one *period*
//!   earlier, for meshes made of equal grids laid one after the other (a
//!   patch set's patches, often rotated or mirrored copies of each other,
//!   so the same magnitudes come back at the same grid point, in any column
//!   of the group); the lines are read in order, so this costs no cache miss;
//! - in the group's two-way **table** of recent magnitudes;
//! - else it is formatted ([`Slot::new`]) and kept in the table.
//!
//! A slot only ever holds a magnitude's bits with the text written for
//! those bits, so a lookup that finds the bits has the right text, however
//! stale the slot. A group whose table seldom hits stops asking it until
//! the next [`ColumnCache::start_block`], so numbers that never repeat cost
//! no memory traffic; the ring, read in order, is always asked.

use super::text::{ZMIJ_BELOW, push_f32};

/// The longest text a magnitude gets: `0.`, five zeros and nine digits
/// (`0.0000012345678`, 16 bytes).
const FLOAT_TEXT: usize = 16;

/// The most numbers [`ColumnCache::push_line`] writes on one line.
pub(crate) const COLUMNS: usize = 8;

/// The longest line [`ColumnCache::push_line`] writes.
pub(crate) const LINE: usize = COLUMNS * (FLOAT_TEXT + 2);

/// The most groups of columns a cache tells apart.
const GROUPS: usize = 4;

/// The longest period the ring follows: its memory is the period times
/// the ringed columns' slots (2.4 MB at this length and six columns).
pub(crate) const MAX_PERIOD: usize = 1 << 14;

/// How many lines go by between looks at each memory's hit rate.
const REVIEW: u32 = 1024;

const SIGN: u32 = 0x8000_0000;

/// A magnitude's bits and its text.
#[derive(Clone, Copy)]
struct Slot {
    text: [u8; FLOAT_TEXT],
    bits: u32,
    len: u32,
}

impl Slot {
    /// No magnitude has these bits (they are a NaN's), so an empty slot
    /// never matches.
    const EMPTY: Slot = Slot {
        text: [0; FLOAT_TEXT],
        bits: u32::MAX,
        len: 0,
    };

    /// `magnitude`'s text, as [`push_f32`] writes it: finite, no sign bit.
    fn new(magnitude: f32) -> Self {
        let mut z = zmij::Buffer::new();
        let mut r = ryu::Buffer::new();
        let s = if magnitude < ZMIJ_BELOW {
            z.format_finite(magnitude).as_bytes()
        } else {
            r.format_finite(magnitude).as_bytes()
        };
        let s = s.strip_suffix(b".0").unwrap_or(s);
        let mut text = [0; FLOAT_TEXT];
        text[..s.len()].copy_from_slice(s);
        Slot {
            text,
            bits: magnitude.to_bits(),
            len: s.len() as u32,
        }
    }
}

/// How often a memory was asked and answered since the last review, and
/// whether it is still asked.
#[derive(Clone, Copy)]
struct Rate {
    on: bool,
    asked: u32,
    hits: u32,
}

impl Rate {
    const ON: Rate = Rate {
        on: true,
        asked: 0,
        hits: 0,
    };

    /// Turns the memory off when it hit less than a quarter of the time.
    fn review(&mut self) {
        if self.asked >= REVIEW / 4 && self.hits * 4 < self.asked {
            self.on = false;
        }
        self.asked = 0;
        self.hits = 0;
    }
}

/// The lines of the last period: `columns` slots a line, line `i` at
/// `(i % period) * columns`.
struct Ring {
    period: usize,
    columns: usize,
    slots: Box<[Slot]>,
    /// Where the current line's row starts in `slots`.
    row: usize,
    /// How many numbers it answered (for the tests).
    hits: u64,
}

/// See the module's documentation.
pub(crate) struct ColumnCache {
    /// Each column's last number: its bits, sign included, and its
    /// magnitude's text (kept apart, so that copying a text never waits on
    /// a store that only half overlaps it).
    last_bits: [u32; COLUMNS],
    last_text: [[u8; FLOAT_TEXT]; COLUMNS],
    last_len: [u32; COLUMNS],
    group: [usize; COLUMNS],
    /// The columns of each column's group, `start..end` (groups are runs
    /// of neighbouring columns).
    span: [(usize, usize); COLUMNS],
    /// Each group's table: `2 << bits` slots, two to a set.
    tables: Vec<Box<[Slot]>>,
    shift: [u32; GROUPS],
    table_rate: [Rate; GROUPS],
    ring: Option<Ring>,
    lines: u32,
    line: [u8; LINE],
}

impl ColumnCache {
    /// A cache for lines whose column `k` belongs to group `group[k]`
    /// (0, 1, …), each group's table with `2 << bits[g]` slots. With a
    /// `ring` of `(period, columns)`, the first `columns` columns are also
    /// looked up on the line `period` lines earlier (a period of 1 to
    /// [`MAX_PERIOD`]).
    pub(crate) fn new(group: [usize; COLUMNS], bits: &[u32], ring: Option<(usize, usize)>) -> Self {
        let groups = bits.len();
        assert!(
            groups <= GROUPS
                && group.iter().all(|&g| g < groups)
                && bits.iter().all(|b| (1..32).contains(b))
        );
        let span = std::array::from_fn(|k| {
            let start = (0..=k)
                .rev()
                .take_while(|&c| group[c] == group[k])
                .last()
                .unwrap_or(k);
            let end = (k..COLUMNS)
                .take_while(|&c| group[c] == group[k])
                .last()
                .unwrap_or(k)
                + 1;
            (start, end)
        });
        assert!(
            (0..COLUMNS).all(
                |k| group[span[k].0..span[k].1].iter().all(|&g| g == group[k])
                    && !group[..span[k].0].contains(&group[k])
                    && !group[span[k].1..].contains(&group[k])
            ),
            "each group is one run of columns"
        );
        let mut shift = [0; GROUPS];
        for (s, b) in shift.iter_mut().zip(bits) {
            *s = 32 - b;
        }
        let ring = ring.map(|(period, columns)| {
            assert!((1..=MAX_PERIOD).contains(&period) && columns <= COLUMNS);
            Ring {
                period,
                columns,
                slots: vec![Slot::EMPTY; period * columns].into_boxed_slice(),
                row: 0,
                hits: 0,
            }
        });
        let zero = Slot::new(0.0);
        ColumnCache {
            last_bits: [zero.bits; COLUMNS],
            last_text: [zero.text; COLUMNS],
            last_len: [zero.len; COLUMNS],
            group,
            span,
            tables: bits
                .iter()
                .map(|&b| vec![Slot::EMPTY; 2 << b].into_boxed_slice())
                .collect(),
            shift,
            table_rate: [Rate::ON; GROUPS],
            ring,
            lines: 0,
            line: [0; LINE],
        }
    }

    /// The period this cache's ring follows, if it has one.
    pub(crate) fn period(&self) -> Option<usize> {
        self.ring.as_ref().map(|r| r.period)
    }

    /// Gives every group its table back (a new stretch of lines may repeat
    /// where the last did not).
    pub(crate) fn start_block(&mut self) {
        self.table_rate = [Rate::ON; GROUPS];
        self.lines = 0;
    }

    fn review(&mut self) {
        self.table_rate.iter_mut().for_each(Rate::review);
    }

    /// The slot for magnitude `m` in `column` of the current line (in the
    /// ring, else the table, else formatted).
    #[inline]
    fn find(&mut self, column: usize, m: u32) -> Slot {
        let g = self.group[column];
        if let Some(ring) = &mut self.ring
            && column < ring.columns
        {
            // Always asked: the row is read in order (no cache miss), and a
            // model's parts that are not copies of each other, which make
            // it miss for a while, sit between parts that are.
            let (start, end) = self.span[column];
            let same = &ring.slots[ring.row + start..ring.row + end.min(ring.columns)];
            if let Some(&s) = same.iter().find(|s| s.bits == m) {
                ring.hits += 1;
                return s;
            }
        }
        if !self.table_rate[g].on {
            return Slot::new(f32::from_bits(m));
        }
        let rate = &mut self.table_rate[g];
        rate.asked += 1;
        // The top bits of a multiplicative hash pick the set.
        let set = (m.wrapping_mul(0x9E37_79B1) >> self.shift[g]) as usize;
        let pair = &mut self.tables[g][2 * set..2 * set + 2];
        if pair[0].bits == m {
            rate.hits += 1;
            pair[0]
        } else if pair[1].bits == m {
            rate.hits += 1;
            pair.swap(0, 1);
            pair[0]
        } else {
            let s = Slot::new(f32::from_bits(m));
            pair[1] = pair[0];
            pair[0] = s;
            s
        }
    }

    /// Puts finite `v`'s magnitude's text in `column`'s last slot (with
    /// `v`'s bits).
    #[inline]
    fn remember(&mut self, column: usize, v: f32) {
        let bits = v.to_bits();
        if self.last_bits[column] == bits {
            return;
        }
        self.last_bits[column] = bits;
        if column >= 3 && self.last_bits[column - 3] == bits {
            self.last_text[column] = self.last_text[column - 3];
            self.last_len[column] = self.last_len[column - 3];
            return;
        }
        let found = self.find(column, bits & !SIGN);
        self.last_text[column] = found.text;
        self.last_len[column] = found.len;
    }

    /// Appends `values` separated by spaces and ended by a newline, value
    /// `k` going through column `k`'s memory (at most [`COLUMNS`] values);
    /// `at` is the line's index among all the lines, for the ring.
    #[inline]
    pub(crate) fn push_line<const N: usize>(
        &mut self,
        out: &mut Vec<u8>,
        values: [f32; N],
        at: usize,
    ) {
        const { assert!(N > 0 && N <= COLUMNS) };
        if !values.iter().all(|v| v.is_finite()) {
            // Rare (only a hand-made mesh has them): the plain way.
            let mut b = ryu::Buffer::new();
            for (k, &v) in values.iter().enumerate() {
                if k > 0 {
                    out.push(b' ');
                }
                push_f32(out, v, &mut b);
            }
            out.push(b'\n');
            return;
        }
        if let Some(ring) = &mut self.ring {
            ring.row = (at % ring.period) * ring.columns;
        }
        let mut end = 0;
        for (k, v) in values.into_iter().enumerate() {
            self.remember(k, v);
            self.line[end] = b'-';
            end += (self.last_bits[k] >> 31) as usize;
            self.line[end..end + FLOAT_TEXT].copy_from_slice(&self.last_text[k]);
            end += self.last_len[k] as usize;
            self.line[end] = b' ';
            end += 1;
        }
        self.line[end - 1] = b'\n';
        out.extend_from_slice(&self.line[..end]);
        if let Some(ring) = &mut self.ring {
            let columns = ring.columns.min(N);
            let row = &mut ring.slots[ring.row..ring.row + columns];
            for (k, slot) in row.iter_mut().enumerate() {
                *slot = Slot {
                    text: self.last_text[k],
                    bits: self.last_bits[k] & !SIGN,
                    len: self.last_len[k],
                };
            }
        }
        self.lines += 1;
        if self.lines.is_multiple_of(REVIEW) {
            self.review();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(cache: &mut ColumnCache, v: [f32; 8], at: usize) -> String {
        let mut out = Vec::new();
        cache.push_line(&mut out, v, at);
        String::from_utf8(out).unwrap()
    }

    #[test]
    fn the_ring_answers_from_one_period_back_in_any_column_of_the_group() {
        const G: [usize; COLUMNS] = [0, 0, 0, 1, 1, 1, 2, 2];
        let mut cache = ColumnCache::new(G, &[1, 1, 1], Some((3, 6)));
        // Three lines, then the same magnitudes turned about one period on.
        let first = [
            [0.125, 2.5, 3.75, 0.6, 0.8, 0.0, 0.0, 0.0],
            [1.5, 2.25, 7.0, 0.28, 0.96, 0.0, 0.5, 0.0],
            [9.5, 0.375, 4.0, 1.0, 0.0, 0.0, 1.0, 0.0],
        ];
        for (i, v) in first.iter().enumerate() {
            line(&mut cache, *v, i);
        }
        let before = cache.ring.as_ref().unwrap().hits;
        let turned = |v: [f32; 8]| [-v[1], v[0], v[2], -v[4], v[3], v[5], v[6], v[7]];
        let got: Vec<String> = first
            .iter()
            .enumerate()
            .map(|(i, v)| line(&mut cache, turned(*v), 3 + i))
            .collect();
        assert_eq!(got[0], "-2.5 0.125 3.75 -0.8 0.6 0 0 0\n");
        assert_eq!(got[2], "-0.375 9.5 4 -0 1 0 1 0\n");
        let hits = cache.ring.as_ref().unwrap().hits - before;
        // Each turned line: its three coordinates and the two normal
        // components that change; the third (0) is the column's last.
        assert_eq!(hits, 15, "numbers the ring answered");
    }
}

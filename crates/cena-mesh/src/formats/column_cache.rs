//! Lines of numbers whose magnitudes repeat, formatted once each: the
//! `.3d` writer's vertex lines, where a grid's coordinates, the texture
//! coordinates, constant normals and the mirror images of a symmetric
//! model recur.
//!
//! A number's text is the text of its magnitude with a `-` before it when
//! the sign bit is set, which is how ryu and zmij write every number but a
//! NaN (`NaN` whatever its sign bit: its slot says so); the magnitude's
//! text is found, in this order:
//! - in the column's last number (a row of a grid, a constant normal);
//! - in the number three columns to the left on the same line (a unit
//!   sphere's normal is its position);
//! - in the **ring**: the same group of columns on the line one *period*
//!   earlier, for meshes made of equal grids laid one after the other (a
//!   patch set's patches, often rotated or mirrored copies of each other,
//!   so the same magnitudes come back at the same grid point, in any column
//!   of the group); the lines are read in order, so this costs no cache miss;
//! - in the ring's **mirror**: the same group on the line at the other end
//!   of the ring's grid row (the row's `u` reversed). A grid whose row is
//!   symmetric about its middle (a quarter of a surface of revolution,
//!   where `x` and `y` trade places) finds its second half there, and a
//!   grid that mirrors the one before with `u` reversed (the teapot's
//!   handle and spout halves) its first half. That line is in the same
//!   row, a few kilobytes of the ring away, read backwards; where another
//!   thread formats it (a dealt part that starts mid-row) the slot is never
//!   filled here and only misses;
//! - in the group's two-way **table** of recent magnitudes;
//! - else it is formatted ([`Slot::new`]) and kept in the table.
//!
//! A slot only ever holds a magnitude's bits with the text written for
//! those bits, so a lookup that finds the bits has the right text, however
//! stale the slot. A group whose table seldom hits stops asking it until
//! the next [`ColumnCache::start_block`], so numbers that never repeat cost
//! no memory traffic; the ring, read in order, is always asked.

use super::text::ZMIJ_BELOW;

/// The longest text a magnitude gets: `0.`, five zeros and nine digits
/// (`0.0000012345678`, 16 bytes).
const FLOAT_TEXT: usize = 16;

/// The numbers on a `.3d` vertex line.
pub(crate) const COLUMNS: usize = 8;

/// The longest line [`ColumnCache::push_line`] writes.
pub(crate) const LINE: usize = COLUMNS * (FLOAT_TEXT + 2);

/// The longest period the ring follows: its memory is the period times
/// six slots (2.4 MB at this length).
pub(crate) const MAX_PERIOD: usize = 1 << 14;

/// How many lines go by between looks at each table's hit rate.
const REVIEW: u32 = 1024;

const SIGN: u32 = 0x8000_0000;

/// Set in a slot's `len` when its text takes no `-` (a NaN's).
const NO_SIGN: u32 = 0x8000_0000;

/// The groups of a vertex line's columns, which share a table and whose
/// numbers the ring looks for in each other's places: position, normal,
/// texture coordinates.
const GROUP: [usize; COLUMNS] = [0, 0, 0, 1, 1, 1, 2, 2];

/// How many groups [`GROUP`] has.
const GROUPS: usize = 3;

/// The columns the ring covers: position and normal (texture coordinates
/// repeat on the line before anyway).
const RING_COLUMNS: usize = 6;

/// A magnitude's bits and its text (in [`ColumnCache`]'s `last`, a whole
/// number's bits, sign included, with its magnitude's text).
#[derive(Clone, Copy)]
#[repr(C, align(8))]
struct Slot {
    text: [u8; FLOAT_TEXT],
    bits: u32,
    /// The text's length, with [`NO_SIGN`] for a NaN.
    len: u32,
}

impl Slot {
    /// No magnitude has these bits (they are a NaN's with its sign bit
    /// set), so an empty slot never matches.
    const EMPTY: Slot = Slot {
        text: [0; FLOAT_TEXT],
        bits: u32::MAX,
        len: 0,
    };

    /// `magnitude`'s text, as `push_f32` writes it (no sign bit). Inlined:
    /// where this is a call, its 24-byte result comes back through memory
    /// and the vertex text takes a third longer.
    #[inline]
    fn new(magnitude: f32) -> Self {
        let mut z = zmij::Buffer::new();
        let mut r = ryu::Buffer::new();
        let s = if magnitude < ZMIJ_BELOW {
            z.format_finite(magnitude).as_bytes()
        } else {
            // From 1e13 up, infinity and NaN: ryu's text.
            r.format(magnitude).as_bytes()
        };
        let s = s.strip_suffix(b".0").unwrap_or(s);
        let mut text = [0; FLOAT_TEXT];
        text[..s.len()].copy_from_slice(s);
        let no_sign = if magnitude.is_nan() { NO_SIGN } else { 0 };
        Slot {
            text,
            bits: magnitude.to_bits(),
            len: s.len() as u32 | no_sign,
        }
    }
}

/// The shape of the grids a ring follows: lines in a grid (the period) and
/// lines in a grid row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Grid {
    pub(crate) period: usize,
    pub(crate) row: usize,
}

/// See the module's documentation; a cache for `.3d` vertex lines.
pub(crate) struct ColumnCache {
    last: [Slot; COLUMNS],
    /// Each group's table: `2 << bits` slots, two to a set.
    tables: [Box<[Slot]>; GROUPS],
    shift: [u32; GROUPS],
    /// The lines of the last period, line `i` at `i % period`; empty for
    /// no ring.
    ring: Vec<[Slot; RING_COLUMNS]>,
    /// The ring's grid row (a divisor of the period; 0 for no ring).
    row: usize,
    /// How many numbers the ring answered, and of those its mirror (for
    /// the tests).
    ring_hits: u64,
    mirror_hits: u64,
    /// Whether each table is asked, and how often it was asked and hit
    /// since the last review.
    on: [bool; GROUPS],
    asked: [u32; GROUPS],
    hits: [u32; GROUPS],
    lines: u32,
    /// The line expected next, and its place in the ring and in its row
    /// ([`ColumnCache::place`]).
    next: (usize, usize, usize),
}

impl ColumnCache {
    /// A cache whose group `g` has a table of `2 << bits[g]` slots, and,
    /// with a `grid` (a period of 1 to [`MAX_PERIOD`] lines, rows that
    /// divide it), a ring that looks for each position and normal number
    /// on the line a period earlier and on its mirror in its row.
    pub(crate) fn new(bits: [u32; GROUPS], grid: Option<Grid>) -> Self {
        assert!(bits.iter().all(|b| (1..32).contains(b)));
        assert!(grid.is_none_or(|g| (1..=MAX_PERIOD).contains(&g.period)
            && g.row > 0
            && g.period.is_multiple_of(g.row)));
        let period = grid.map(|g| g.period);
        // Zero's slot fills the tables: a true pair, so it may match.
        let zero = Slot::new(0.0);
        ColumnCache {
            last: [zero; COLUMNS],
            tables: bits.map(|b| vec![zero; 2 << b].into_boxed_slice()),
            shift: bits.map(|b| 32 - b),
            ring: vec![[Slot::EMPTY; RING_COLUMNS]; period.unwrap_or(0)],
            row: grid.map_or(0, |g| g.row),
            ring_hits: 0,
            mirror_hits: 0,
            on: [true; GROUPS],
            asked: [0; GROUPS],
            hits: [0; GROUPS],
            lines: 0,
            next: (usize::MAX, 0, 0),
        }
    }

    /// The grids this cache's ring follows, if it has one.
    pub(crate) fn grid(&self) -> Option<Grid> {
        (!self.ring.is_empty()).then_some(Grid {
            period: self.ring.len(),
            row: self.row,
        })
    }

    /// Gives every group its table back (a new stretch of lines may repeat
    /// where the last did not).
    pub(crate) fn start_block(&mut self) {
        self.on = [true; GROUPS];
        self.asked = [0; GROUPS];
        self.hits = [0; GROUPS];
        self.lines = 0;
    }

    /// Turns off the tables that hit less than a quarter of the time.
    #[cold]
    fn review(&mut self) {
        for g in 0..GROUPS {
            if self.asked[g] >= REVIEW / 4 && self.hits[g] * 4 < self.asked[g] {
                self.on[g] = false;
            }
            self.asked[g] = 0;
            self.hits[g] = 0;
        }
    }

    /// Asks the memory for the table sets that the position and normal
    /// numbers of a line to come ([`push_line`](Self::push_line)) would be
    /// looked up in, so that a lookup finds its set in the core's cache:
    /// the tables are larger than the first levels of it, and a set not
    /// there stalled the teapot's formatting (a fifth of its samples sat
    /// on the load). Only a hint: what is looked up and found is the same.
    #[inline(always)]
    pub(crate) fn prefetch(&self, values: &[f32; RING_COLUMNS]) {
        #[cfg(target_arch = "x86_64")]
        for (k, v) in values.iter().enumerate() {
            let g = GROUP[k];
            if !self.on[g] {
                continue;
            }
            let m = v.to_bits() & !SIGN;
            let set = self.set_of(g, m);
            if let Some(slot) = self.tables[g].get(2 * set) {
                use std::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
                // SAFETY: SSE is part of every x86-64; a prefetch reads
                // nothing into the program and never faults, and the
                // address is a live slot's.
                unsafe { _mm_prefetch::<_MM_HINT_T0>(std::ptr::from_ref(slot).cast()) };
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = values;
    }

    /// The set of group `g`'s table where magnitude `m` would be.
    #[inline(always)]
    fn set_of(&self, g: usize, m: u32) -> usize {
        // The top bits of a multiplicative hash pick the set.
        (m.wrapping_mul(0x9E37_79B1) >> self.shift[g]) as usize
    }

    /// The slot for magnitude `m` in group `g`'s table, else formatted.
    #[inline(always)]
    fn lookup(&mut self, g: usize, m: u32) -> Slot {
        if !self.on[g] {
            return Slot::new(f32::from_bits(m));
        }
        self.asked[g] += 1;
        let set = self.set_of(g, m);
        let pair = &mut self.tables[g][2 * set..2 * set + 2];
        if pair[0].bits == m {
            self.hits[g] += 1;
            return pair[0];
        }
        if pair[1].bits == m {
            self.hits[g] += 1;
            pair.swap(0, 1);
            return pair[0];
        }
        let s = Slot::new(f32::from_bits(m));
        pair[1] = pair[0];
        pair[0] = s;
        s
    }

    /// Line `at`'s place in the ring and in its grid row: `at % period`
    /// and that `% row`. Lines come in order within a block, so the place
    /// after the last line asked is counted on, and only a jump (a new
    /// block) divides: two divisions a line were a sixth of the line's
    /// latency.
    #[inline(always)]
    fn place(&mut self, at: usize) -> (usize, usize) {
        let (r, iu) = if at == self.next.0 {
            (self.next.1, self.next.2)
        } else {
            let r = at % self.ring.len();
            (r, r % self.row)
        };
        // The row divides the period, so both wrap together at its end.
        let (mut r1, mut iu1) = (r + 1, iu + 1);
        if r1 == self.ring.len() {
            r1 = 0;
        }
        if iu1 == self.row {
            iu1 = 0;
        }
        self.next = (at + 1, r1, iu1);
        (r, iu)
    }

    /// Writes `values` into `line`, separated by spaces and ended by a
    /// newline, and returns the length; `at` is the line's index among all
    /// the lines, for the ring.
    #[inline(always)]
    pub(crate) fn push_line(
        &mut self,
        line: &mut [u8; LINE],
        values: [f32; COLUMNS],
        at: usize,
    ) -> usize {
        let ringed = !self.ring.is_empty();
        let (r, mirror) = if ringed {
            let (r, iu) = self.place(at);
            (r, r - iu + (self.row - 1 - iu))
        } else {
            (0, 0)
        };
        let mut end = 0;
        for (k, v) in values.into_iter().enumerate() {
            let bits = v.to_bits();
            if bits != self.last[k].bits && k >= 3 && self.last[k - 3].bits == bits {
                self.last[k] = self.last[k - 3];
            } else if bits != self.last[k].bits {
                let m = bits & !SIGN;
                let mut found = None;
                if ringed && k < RING_COLUMNS {
                    let g0 = k / 3 * 3;
                    let find = |row: &[Slot; RING_COLUMNS]| {
                        row[g0..g0 + 3].iter().find(|s| s.bits == m).copied()
                    };
                    // The line one period back: its slot is rewritten
                    // only once this line is done.
                    found = find(&self.ring[r]);
                    if found.is_none() && mirror != r {
                        found = find(&self.ring[mirror]);
                        self.mirror_hits += u64::from(found.is_some());
                    }
                }
                let mut s = match found {
                    Some(s) => {
                        self.ring_hits += 1;
                        s
                    }
                    None => self.lookup(GROUP[k], m),
                };
                s.bits = bits;
                self.last[k] = s;
            }
            let s = &self.last[k];
            line[end] = b'-';
            end += ((bits & !s.len) >> 31) as usize;
            line[end..end + FLOAT_TEXT].copy_from_slice(&s.text);
            end += (s.len & !NO_SIGN) as usize;
            line[end] = b' ';
            end += 1;
        }
        line[end - 1] = b'\n';
        if ringed {
            for (slot, last) in self.ring[r].iter_mut().zip(&self.last) {
                *slot = *last;
                slot.bits &= !SIGN;
            }
        }
        self.lines += 1;
        if self.lines.is_multiple_of(REVIEW) {
            self.review();
        }
        end
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(cache: &mut ColumnCache, v: [f32; 8], at: usize) -> String {
        let mut line = [0; LINE];
        let n = cache.push_line(&mut line, v, at);
        String::from_utf8(line[..n].to_vec()).unwrap()
    }

    #[test]
    fn the_ring_answers_from_one_period_back_in_any_column_of_the_group() {
        let mut cache = ColumnCache::new([1, 1, 1], Some(Grid { period: 3, row: 3 }));
        // Three lines, then the same magnitudes turned about one period on.
        let first = [
            [0.125, 2.5, 3.75, 0.6, 0.8, 0.0, 0.0, 0.0],
            [1.5, 2.25, 7.0, 0.28, 0.96, 0.0, 0.5, 0.0],
            [9.5, 0.375, 4.0, 1.0, 0.0, 0.0, 1.0, 0.0],
        ];
        for (i, v) in first.iter().enumerate() {
            line(&mut cache, *v, i);
        }
        let before = cache.ring_hits;
        let turned = |v: [f32; 8]| [-v[1], v[0], v[2], -v[4], v[3], v[5], v[6], v[7]];
        let got: Vec<String> = first
            .iter()
            .enumerate()
            .map(|(i, v)| line(&mut cache, turned(*v), 3 + i))
            .collect();
        assert_eq!(got[0], "-2.5 0.125 3.75 -0.8 0.6 0 0 0\n");
        assert_eq!(got[2], "-0.375 9.5 4 -0 1 0 1 0\n");
        let hits = cache.ring_hits - before;
        // Each turned line: its three coordinates and the two normal
        // components that change; the third (0) is the column's last.
        assert_eq!(hits, 15, "numbers the ring answered");
    }

    #[test]
    fn the_mirror_answers_the_second_half_of_a_row_symmetric_about_its_middle() {
        let mut cache = ColumnCache::new([1, 1, 1], Some(Grid { period: 4, row: 4 }));
        // A quarter of a surface of revolution: x and y trade places
        // across the row's middle.
        let a = [1.25, 3.5, 0.75, 0.6, 0.8, 0.0, 0.0, 0.0];
        let b = [2.125, 5.5, 1.75, 0.28, 0.96, 0.1, 0.5, 0.0];
        let swap = |v: [f32; 8]| [v[1], v[0], v[2], v[4], v[3], v[5], v[6], v[7]];
        let got: Vec<String> = [a, b, swap(b), swap(a)]
            .into_iter()
            .enumerate()
            .map(|(i, v)| line(&mut cache, v, i))
            .collect();
        assert_eq!(got[3], "3.5 1.25 0.75 0.8 0.6 0 0 0\n");
        // The third line: x, y and both normal components that move (z and
        // the normal's z are the column's last); the fourth: all six.
        assert_eq!(cache.mirror_hits, 4 + 6, "numbers the mirror answered");
    }

    #[test]
    fn the_mirror_answers_the_first_half_of_a_grid_that_reverses_the_one_before() {
        let mut cache = ColumnCache::new([1, 1, 1], Some(Grid { period: 4, row: 4 }));
        let grid = [
            [1.25, 3.5, 0.75, 0.6, 0.8, 0.0, 0.0, 0.0],
            [2.125, 5.5, 1.75, 0.28, 0.96, 0.1, 0.25, 0.0],
            [4.5, 6.25, 2.75, 0.36, 0.48, 0.2, 0.5, 0.0],
            [7.5, 8.25, 9.75, 0.125, 0.375, 0.3, 0.75, 0.0],
        ];
        // The same grid mirrored in y, its rows run the other way.
        let mirrored = |v: [f32; 8]| [v[0], -v[1], v[2], v[3], -v[4], v[5], v[6], v[7]];
        for (i, v) in grid.iter().enumerate() {
            line(&mut cache, *v, i);
        }
        assert_eq!(
            cache.mirror_hits, 0,
            "no line of the first grid mirrors another"
        );
        let got: Vec<String> = (0..4)
            .map(|i| line(&mut cache, mirrored(grid[3 - i]), 4 + i))
            .collect();
        assert_eq!(got[1], "4.5 -6.25 2.75 0.36 -0.48 0.2 0.5 0\n");
        assert_eq!(got[3], "1.25 -3.5 0.75 0.6 -0.8 0 0 0\n");
        // The first line: y and the normal's y (the rest are the column's
        // last); the second: all six. By the third the mirror's place holds
        // this grid's own second line.
        assert_eq!(cache.mirror_hits, 2 + 6, "numbers the mirror answered");
    }
}

//! Number formatting for the text formats: shortest round-trip floats
//! (zmij, and ryu from 1e13 up) without a redundant `.0`, and integers
//! through `itoa`, both appended to a byte buffer so no `fmt` machinery
//! runs per number.

/// Appends the shortest text that reads back as exactly `v`.
#[inline]
pub(crate) fn push_f32(out: &mut Vec<u8>, v: f32, buf: &mut ryu::Buffer) {
    let mut z = zmij::Buffer::new();
    let s = if v.abs() < ZMIJ_BELOW {
        z.format_finite(v).as_bytes()
    } else {
        buf.format(v).as_bytes()
    };
    // ryu writes integral values as "1.0"; "1" reads back the same.
    let s = s.strip_suffix(b".0").unwrap_or(s);
    out.extend_from_slice(s);
}

#[inline]
pub(crate) fn push_u32(out: &mut Vec<u8>, v: u32, buf: &mut itoa::Buffer) {
    out.extend_from_slice(buf.format(v).as_bytes());
}

/// The longest text [`push_f32`] writes for a number without its sign:
/// `0.`, five zeros and nine digits (`0.0000012345678`, 16 bytes).
const FLOAT_TEXT: usize = 16;

/// A finite number's text without its sign, as [`push_f32`] writes it
/// for the number's magnitude, keyed by the magnitude's bits.
#[derive(Clone, Copy)]
struct Slot {
    bits: u32,
    len: u32,
    text: [u8; FLOAT_TEXT],
}

const SIGN: u32 = 0x8000_0000;

/// Below this magnitude zmij writes exactly ryu's text for every f32, and
/// faster; from 1e13 up it writes a positive exponent as `e+13` where ryu
/// writes `e13`, so those go to ryu (`tests/threed_writer.rs` has the
/// exhaustive comparison, `--ignored`).
pub(crate) const ZMIJ_BELOW: f32 = 1e13;

impl Slot {
    /// `magnitude`'s text: finite and without a sign bit.
    #[inline]
    fn new(magnitude: f32, b: &mut ryu::Buffer) -> Self {
        let mut z = zmij::Buffer::new();
        let s = if magnitude < ZMIJ_BELOW {
            z.format_finite(magnitude).as_bytes()
        } else {
            b.format_finite(magnitude).as_bytes()
        };
        let s = s.strip_suffix(b".0").unwrap_or(s);
        let mut text = [0; FLOAT_TEXT];
        text[..s.len()].copy_from_slice(s);
        Slot {
            bits: magnitude.to_bits(),
            len: s.len() as u32,
            text,
        }
    }
}

/// How many lines go by between looks at each table's hit rate.
const REVIEW: u32 = 1024;

/// [`push_f32`] for lines of numbers that repeat, in magnitude (a grid's
/// coordinates, texture coordinates, constant normals, the mirror images
/// of a symmetric model): each column remembers its last number, and each
/// group of columns (a vertex's position, its normal, its texture
/// coordinates) shares a two-way table of recent magnitudes, so a repeated
/// number is copied, with its sign, instead of formatted again; a number
/// equal to the one three columns to its left (a unit sphere's normal and
/// position) is copied from it. A group whose table seldom hits stops using
/// it until the next [`ColumnCache::start_block`], so numbers that never
/// repeat cost no memory traffic.
///
/// The text is exactly [`push_f32`]'s: ryu writes a negative number as `-`
/// and its magnitude's text, a slot only ever holds what ryu wrote for its
/// bits, and numbers that are not finite (whose text has no sign) go
/// straight to [`push_f32`].
pub(crate) struct ColumnCache {
    ryu: ryu::Buffer,
    /// Each column's last number, whole (sign included) in `bits`.
    last: [Slot; COLUMNS],
    group: [usize; COLUMNS],
    tables: Vec<Vec<Slot>>,
    shift: Vec<u32>,
    use_table: Vec<bool>,
    lookups: Vec<u32>,
    hits: Vec<u32>,
    lines: u32,
    line: [u8; LINE],
}

/// The longest line [`ColumnCache::push_line`] writes.
pub(crate) const LINE: usize = COLUMNS * (FLOAT_TEXT + 2);

/// The most numbers [`ColumnCache::push_line`] writes on one line.
pub(crate) const COLUMNS: usize = 8;

impl ColumnCache {
    /// A cache for lines whose column `k` belongs to group `group[k]`
    /// (0, 1, …), each group's table with `2 << bits[g]` slots.
    pub(crate) fn new(group: [usize; COLUMNS], bits: &[u32]) -> Self {
        let mut ryu = ryu::Buffer::new();
        let zero = Slot::new(0.0, &mut ryu);
        let groups = bits.len();
        assert!(group.iter().all(|&g| g < groups) && bits.iter().all(|b| (1..32).contains(b)));
        ColumnCache {
            ryu,
            last: [zero; COLUMNS],
            group,
            tables: bits.iter().map(|&b| vec![zero; 2 << b]).collect(),
            shift: bits.iter().map(|&b| 32 - b).collect(),
            use_table: vec![true; groups],
            lookups: vec![0; groups],
            hits: vec![0; groups],
            lines: 0,
            line: [0; LINE],
        }
    }

    /// Gives every group its table back (a new stretch of lines may
    /// repeat where the last did not).
    pub(crate) fn start_block(&mut self) {
        self.use_table.fill(true);
        self.lookups.fill(0);
        self.hits.fill(0);
        self.lines = 0;
    }

    /// Turns off the tables that hit less than a quarter of the time.
    fn review(&mut self) {
        for g in 0..self.tables.len() {
            if self.lookups[g] >= REVIEW / 4 && self.hits[g] * 4 < self.lookups[g] {
                self.use_table[g] = false;
            }
        }
        self.lookups.fill(0);
        self.hits.fill(0);
    }

    /// Puts finite `v`'s magnitude's text in `column`'s last slot (with
    /// `v`'s bits), formatting it only when no memory holds it.
    #[inline]
    fn remember(&mut self, column: usize, v: f32) {
        let bits = v.to_bits();
        if self.last[column].bits == bits {
            return;
        }
        if column >= 3 && self.last[column - 3].bits == bits {
            self.last[column] = self.last[column - 3];
            return;
        }
        let magnitude = bits & !SIGN;
        let g = self.group[column];
        let mut found = if !self.use_table[g] {
            Slot::new(f32::from_bits(magnitude), &mut self.ryu)
        } else {
            self.lookups[g] += 1;
            let table = &mut self.tables[g];
            // The top bits of a multiplicative hash pick the set.
            let set = magnitude.wrapping_mul(0x9E37_79B1) >> self.shift[g];
            let i = 2 * set as usize;
            if table[i].bits == magnitude {
                self.hits[g] += 1;
                table[i]
            } else if table[i + 1].bits == magnitude {
                self.hits[g] += 1;
                table.swap(i, i + 1);
                table[i]
            } else {
                let s = Slot::new(f32::from_bits(magnitude), &mut self.ryu);
                table[i + 1] = table[i];
                table[i] = s;
                s
            }
        };
        found.bits = bits;
        self.last[column] = found;
    }

    /// Appends `values` separated by spaces and ended by a newline, value
    /// `k` going through column `k`'s memory (at most [`COLUMNS`] values).
    #[inline]
    pub(crate) fn push_line<const N: usize>(&mut self, out: &mut Vec<u8>, values: [f32; N]) {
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
        let mut at = 0;
        for (k, v) in values.into_iter().enumerate() {
            self.remember(k, v);
            let s = &self.last[k];
            self.line[at] = b'-';
            at += (s.bits >> 31) as usize;
            self.line[at..at + FLOAT_TEXT].copy_from_slice(&s.text);
            at += s.len as usize;
            self.line[at] = b' ';
            at += 1;
        }
        self.line[at - 1] = b'\n';
        out.extend_from_slice(&self.line[..at]);
        self.lines += 1;
        if self.lines.is_multiple_of(REVIEW) {
            self.review();
        }
    }
}

/// Formats `items` in blocks on worker threads and hands each block's bytes
/// to `sink` in order, so output is identical to a serial run. Writing
/// overlaps formatting; workers stall once the hand-over channel holds two
/// blocks per thread, so memory stays at a handful of blocks unless one
/// block is much slower than its successors.
pub(crate) fn format_parallel<T: Sync>(
    items: &[T],
    block: usize,
    format: impl Fn(&[T], &mut Vec<u8>) + Sync,
    mut sink: impl FnMut(&[u8]) -> std::io::Result<()>,
) -> std::io::Result<()> {
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    use std::sync::mpsc;

    let block = block.max(1);
    let blocks = items.len().div_ceil(block);
    let threads = crate::threads().min(8).min(blocks);
    if threads <= 1 {
        let mut buf = Vec::new();
        for chunk in items.chunks(block) {
            buf.clear();
            format(chunk, &mut buf);
            sink(&buf)?;
        }
        return Ok(());
    }
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let (done_tx, done_rx) = mpsc::sync_channel::<(usize, Vec<u8>)>(2 * threads);
    let (free_tx, free_rx) = mpsc::channel::<Vec<u8>>();
    let free_rx = std::sync::Mutex::new(free_rx);
    std::thread::scope(|s| {
        for _ in 0..threads {
            let done_tx = done_tx.clone();
            let (next, stop, free_rx, format) = (&next, &stop, &free_rx, &format);
            s.spawn(move || {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= blocks || stop.load(Ordering::Relaxed) {
                        return;
                    }
                    let mut buf = free_rx
                        .lock()
                        .ok()
                        .and_then(|rx| rx.try_recv().ok())
                        .unwrap_or_default();
                    buf.clear();
                    let end = ((i + 1) * block).min(items.len());
                    format(&items[i * block..end], &mut buf);
                    if done_tx.send((i, buf)).is_err() {
                        return;
                    }
                }
            });
        }
        drop(done_tx);
        // Blocks arrive out of order; hold early ones until their turn.
        let mut pending = std::collections::BTreeMap::new();
        let mut want = 0;
        let mut result = Ok(());
        for (i, buf) in done_rx.iter() {
            pending.insert(i, buf);
            while let Some(buf) = pending.remove(&want) {
                if result.is_ok() {
                    result = sink(&buf);
                    if result.is_err() {
                        stop.store(true, Ordering::Relaxed);
                    }
                }
                let _ = free_tx.send(buf);
                want += 1;
            }
        }
        result
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_are_shortest_and_exact() {
        let mut out = Vec::new();
        let mut b = ryu::Buffer::new();
        for v in [1.0f32, -0.5, 0.1, 1e-7, 3.4028235e38, -0.0] {
            out.clear();
            push_f32(&mut out, v, &mut b);
            let s = std::str::from_utf8(&out).unwrap();
            assert_eq!(s.parse::<f32>().unwrap().to_bits(), v.to_bits(), "{s}");
        }
        out.clear();
        push_f32(&mut out, 2.0, &mut b);
        assert_eq!(out, b"2");
    }

    #[test]
    fn parallel_formatting_keeps_order() {
        let items: Vec<u32> = (0..10_000).collect();
        let mut got = Vec::new();
        format_parallel(
            &items,
            97,
            |c, out| {
                c.iter()
                    .for_each(|v| out.extend_from_slice(format!("{v},").as_bytes()))
            },
            |b| {
                got.extend_from_slice(b);
                Ok(())
            },
        )
        .unwrap();
        let want: String = items.iter().map(|v| format!("{v},")).collect();
        assert_eq!(String::from_utf8(got).unwrap(), want);
    }
}

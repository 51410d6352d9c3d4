//! Number formatting for the text formats: shortest round-trip floats (ryu)
//! without a redundant `.0`, and integers through `itoa`, both appended to a
//! byte buffer so no `fmt` machinery runs per number.

/// Appends the shortest text that reads back as exactly `v`.
#[inline]
pub(crate) fn push_f32(out: &mut Vec<u8>, v: f32, buf: &mut ryu::Buffer) {
    let s = buf.format(v).as_bytes();
    // ryu writes integral values as "1.0"; "1" reads back the same.
    let s = s.strip_suffix(b".0").unwrap_or(s);
    out.extend_from_slice(s);
}

#[inline]
pub(crate) fn push_u32(out: &mut Vec<u8>, v: u32, buf: &mut itoa::Buffer) {
    out.extend_from_slice(buf.format(v).as_bytes());
}

/// The longest text [`push_f32`] writes: a sign, `0.`, five zeros and nine
/// digits (`-0.0000012345678`).
const FLOAT_TEXT: usize = 24;

/// One number's text, as [`push_f32`] writes it, keyed by its bits.
#[derive(Clone, Copy)]
struct Slot {
    bits: u32,
    len: u32,
    text: [u8; FLOAT_TEXT],
}

impl Slot {
    fn new(v: f32, b: &mut ryu::Buffer) -> Self {
        let s = b.format(v).as_bytes();
        let s = s.strip_suffix(b".0").unwrap_or(s);
        let mut text = [0; FLOAT_TEXT];
        text[..s.len()].copy_from_slice(s);
        Slot {
            bits: v.to_bits(),
            len: s.len() as u32,
            text,
        }
    }
}

/// Pairs of slots per column of numbers: 2 × 512 × 32 bytes = 32 KiB.
const SETS: usize = 512;

/// How many lines go by between looks at each column's hit rate.
const REVIEW: u32 = 1024;

/// [`push_f32`] for columns of numbers that repeat (a grid's coordinates,
/// texture coordinates, constant normals): each column remembers its last
/// number and a two-way table of recent ones, so a repeated number is
/// copied instead of formatted again; a number equal to the one three
/// columns to its left (a unit sphere's normal and position) is copied from
/// it. A column whose table seldom hits (every number new) stops using it
/// until the next [`ColumnCache::start_block`], so it costs no memory
/// traffic. The text is exactly [`push_f32`]'s: a slot only ever holds
/// what [`push_f32`] wrote for its bits.
pub(crate) struct ColumnCache {
    ryu: ryu::Buffer,
    last: [Slot; COLUMNS],
    table: Vec<Slot>,
    use_table: [bool; COLUMNS],
    lookups: [u32; COLUMNS],
    hits: [u32; COLUMNS],
    lines: u32,
    line: [u8; COLUMNS * (FLOAT_TEXT + 1)],
}

/// The most numbers [`ColumnCache::push_line`] writes on one line.
pub(crate) const COLUMNS: usize = 8;

impl ColumnCache {
    pub(crate) fn new() -> Self {
        let mut ryu = ryu::Buffer::new();
        let zero = Slot::new(0.0, &mut ryu);
        ColumnCache {
            ryu,
            last: [zero; COLUMNS],
            table: vec![zero; COLUMNS * 2 * SETS],
            use_table: [true; COLUMNS],
            lookups: [0; COLUMNS],
            hits: [0; COLUMNS],
            lines: 0,
            line: [0; COLUMNS * (FLOAT_TEXT + 1)],
        }
    }

    /// Gives every column its table back (a new stretch of lines may
    /// repeat where the last did not).
    pub(crate) fn start_block(&mut self) {
        self.use_table = [true; COLUMNS];
        self.lookups = [0; COLUMNS];
        self.hits = [0; COLUMNS];
        self.lines = 0;
    }

    /// Turns off the tables of the columns that hit less than a quarter
    /// of the time.
    fn review(&mut self) {
        for c in 0..COLUMNS {
            if self.use_table[c]
                && self.lookups[c] >= REVIEW / 4
                && self.hits[c] * 4 < self.lookups[c]
            {
                self.use_table[c] = false;
            }
        }
        self.lookups = [0; COLUMNS];
        self.hits = [0; COLUMNS];
    }

    /// Puts `v`'s text in `column`'s last slot, formatting it only when no
    /// memory holds it.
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
        if !self.use_table[column] {
            self.last[column] = Slot::new(v, &mut self.ryu);
            return;
        }
        self.lookups[column] += 1;
        let set = (bits.wrapping_mul(0x9E37_79B1) >> 23) as usize & (SETS - 1);
        let i = (column * SETS + set) * 2;
        let found = if self.table[i].bits == bits {
            self.hits[column] += 1;
            self.table[i]
        } else if self.table[i + 1].bits == bits {
            self.hits[column] += 1;
            self.table.swap(i, i + 1);
            self.table[i]
        } else {
            let s = Slot::new(v, &mut self.ryu);
            self.table[i + 1] = self.table[i];
            self.table[i] = s;
            s
        };
        self.last[column] = found;
    }

    /// Appends `values` separated by spaces and ended by a newline, value
    /// `k` going through column `k`'s memory (at most [`COLUMNS`] values).
    #[inline]
    pub(crate) fn push_line<const N: usize>(&mut self, out: &mut Vec<u8>, values: [f32; N]) {
        const { assert!(N > 0 && N <= COLUMNS) };
        let mut at = 0;
        for (k, v) in values.into_iter().enumerate() {
            self.remember(k, v);
            let s = &self.last[k];
            self.line[at..at + FLOAT_TEXT].copy_from_slice(&s.text);
            at += s.len as usize;
            self.line[at] = b' ';
            at += 1;
        }
        self.line[at - 1] = b'\n';
        out.extend_from_slice(&self.line[..at]);
        self.lines += 1;
        if self.lines % REVIEW == 0 {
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
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(8)
        .min(blocks);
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

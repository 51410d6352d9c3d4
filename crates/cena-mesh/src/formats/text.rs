//! Number formatting for the text formats: shortest round-trip floats
//! (zmij, and ryu from 1e13 up) without a redundant `.0`, and integers
//! through `itoap`, both appended to a byte buffer so no `fmt` machinery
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

/// Appends `v` in decimal, written in place: through a buffer of its own
/// (`itoa`) every index was also a `memcpy` call of its length, and the
/// teapot's strip text took 6.5 ms on one core against 4.1 this way.
#[inline]
pub(crate) fn push_u32(out: &mut Vec<u8>, v: u32) {
    itoap::write_to_vec(out, v);
}

/// Below this magnitude zmij writes exactly ryu's text for every f32, and
/// faster; from 1e13 up it writes a positive exponent as `e+13` where ryu
/// writes `e13`, so those go to ryu (`tests/threed_writer.rs` has the
/// exhaustive comparison, `--ignored`).
pub(crate) const ZMIJ_BELOW: f32 = 1e13;

/// How [`format_parallel`] shares the blocks out among its threads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Schedule {
    /// The next block to whichever thread is free, so the writer gets
    /// each block as early as possible.
    Next,
    /// Each thread a run of consecutive blocks out of the first `over`
    /// (the earlier runs a little shorter; the blocks after `over`, cheap
    /// ones, end the last run), and then blocks from the end of the longest
    /// run left. A thread then formats lines in order, so what it remembers
    /// of the lines before (a [`super::column_cache::ColumnCache`]'s ring)
    /// keeps paying; the first run's thread, which also writes, writes
    /// the later runs' waiting blocks once its own run is done, then helps
    /// the last.
    Runs {
        /// How many of the blocks, from the first, the runs share out.
        over: usize,
    },
    /// Block `i` of the first `over` to thread `i % threads`, in order,
    /// then the rest in order to whichever thread is free. Where every
    /// `threads` consecutive blocks are one period of equal grids, each
    /// thread formats the same part of every grid, so its ring has that
    /// part's last lines, as under `Runs`; yet the text is written as it
    /// comes, in a few recycled buffers, instead of waiting in fresh
    /// memory (the cost that varies most on a virtual machine whose free
    /// memory goes back to its host). A thread more than [`AHEAD`] blocks
    /// ahead of the one furthest behind takes that one's next block
    /// instead of its own, so a stalled core holds the others up little.
    Dealt {
        /// How many of the blocks, from the first, are dealt.
        over: usize,
    },
}

/// How far, in blocks, a thread under [`Schedule::Dealt`] may be ahead of
/// the next block not yet taken before it helps with that one.
const AHEAD: usize = 4;

/// Blocks `[front, back)` not yet taken.
type Span = (usize, usize);

/// The blocks not yet taken, by schedule.
enum Taken {
    /// Of each run (one run for `Next`), and of the blocks after the runs
    /// (the cheap ones), taken last, in order.
    Runs(Vec<Span>, Span),
    /// Each thread's next dealt block (`over` when none is left), the
    /// number dealt, and the blocks after them.
    Dealt(Vec<usize>, usize, Span),
}

/// The blocks not yet taken, shared by the threads.
struct Queue {
    taken: std::sync::Mutex<Taken>,
    shared: bool,
}

impl Queue {
    fn new(blocks: usize, threads: usize, schedule: Schedule) -> Self {
        let taken = match schedule {
            Schedule::Next => Taken::Runs(vec![(0, blocks)], (blocks, blocks)),
            Schedule::Runs { over } => {
                // Weights 1 to 1.35 from the first run to the last.
                let over = over.min(blocks);
                let weight = |k: usize| 1.0 + 0.35 * k as f64 / (threads - 1).max(1) as f64;
                let total: f64 = (0..threads).map(weight).sum();
                let mut at = 0.0;
                let runs = (0..threads)
                    .map(|k| {
                        let front = (over as f64 * at / total).round() as usize;
                        at += weight(k);
                        (front, (over as f64 * at / total).round() as usize)
                    })
                    .collect();
                Taken::Runs(runs, (over, blocks))
            }
            Schedule::Dealt { over } => {
                let over = over.min(blocks);
                let next = (0..threads).map(|t| t.min(over)).collect();
                Taken::Dealt(next, over, (over, blocks))
            }
        };
        Queue {
            taken: std::sync::Mutex::new(taken),
            shared: schedule == Schedule::Next,
        }
    }

    /// The next block for `thread`: see [`Schedule`]; `None` when every
    /// block is taken.
    fn take(&self, thread: usize) -> Option<usize> {
        let mut taken = self
            .taken
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        match &mut *taken {
            Taken::Runs(runs, rest) => {
                let own = if self.shared { 0 } else { thread };
                take_from_runs(runs, own).or_else(|| take_front(rest))
            }
            Taken::Dealt(next, over, rest) => {
                let threads = next.len();
                let behind = (0..threads).min_by_key(|&t| next[t])?;
                if next[behind] >= *over {
                    return take_front(rest);
                }
                let own = thread % threads;
                let t = if next[own] < *over && next[own] <= next[behind] + AHEAD {
                    own
                } else {
                    behind
                };
                let i = next[t];
                next[t] = (i + threads).min(*over);
                Some(i)
            }
        }
    }
}

/// The front of `own`'s run, else the back of the longest run left.
fn take_from_runs(runs: &mut [Span], own: usize) -> Option<usize> {
    if let Some(run) = runs.get_mut(own)
        && run.0 < run.1
    {
        run.0 += 1;
        return Some(run.0 - 1);
    }
    let run = runs.iter_mut().max_by_key(|r| r.1 - r.0)?;
    (run.0 < run.1).then(|| {
        run.1 -= 1;
        run.1
    })
}

/// The front of `span`, taken.
fn take_front(span: &mut Span) -> Option<usize> {
    (span.0 < span.1).then(|| {
        span.0 += 1;
        span.0 - 1
    })
}

/// Formats `items` in blocks on the machine's threads and hands each
/// block's bytes to `sink` in order, so output is identical to a serial
/// run. The calling thread formats too and is the only one to call `sink`:
/// after each of its blocks it writes every block that is next in order, so
/// writing overlaps formatting without a third thread taking turns with two
/// on two cores, and a block is written from the core that made it where it
/// can be. A block that comes early waits for its turn in memory (under
/// [`Schedule::Runs`], up to all but the first run's).
pub(crate) fn format_parallel<T: Sync>(
    items: &[T],
    block: usize,
    schedule: Schedule,
    format: impl Fn(&[T], &mut Vec<u8>) + Sync,
    sink: impl FnMut(&[u8]) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let block = block.max(1);
    let blocks = items.len().div_ceil(block);
    let threads = crate::threads::count()
        .min(crate::threads::MOST)
        .min(blocks);
    let mut order = InOrder::new(sink);
    if threads <= 1 {
        for (i, chunk) in items.chunks(block).enumerate() {
            let mut buf = order.spare();
            format(chunk, &mut buf);
            order.put(i, buf);
            if order.result.is_err() {
                break;
            }
        }
        return order.result;
    }
    let format_block = |i: usize, buf: &mut Vec<u8>| {
        buf.clear();
        let end = ((i + 1) * block).min(items.len());
        format(&items[i * block..end], buf);
    };
    on_threads(blocks, threads, schedule, format_block, order)
}

/// [`format_parallel`] of `blocks` blocks on `threads` threads, the
/// calling one included.
fn on_threads<F: FnMut(&[u8]) -> std::io::Result<()>>(
    blocks: usize,
    threads: usize,
    schedule: Schedule,
    format_block: impl Fn(usize, &mut Vec<u8>) + Sync,
    mut order: InOrder<F>,
) -> std::io::Result<()> {
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::mpsc;

    crate::threads::workers_start();
    let queue = Queue::new(blocks, threads, schedule);
    let stop = AtomicBool::new(false);
    // Under `Next` the other threads stall once the hand-over holds two
    // blocks per thread, so memory stays at a handful of blocks however
    // slow the sink; under `Runs` the later runs' blocks must wait for the
    // first's, so they are held whatever their number.
    let bound = match schedule {
        Schedule::Next | Schedule::Dealt { .. } => 2 * threads,
        Schedule::Runs { .. } => blocks,
    };
    let (done_tx, done_rx) = mpsc::sync_channel::<(usize, Vec<u8>)>(bound);
    let (free_tx, free_rx) = mpsc::channel::<Vec<u8>>();
    let free_rx = std::sync::Mutex::new(free_rx);
    let take_free = || {
        free_rx
            .lock()
            .ok()
            .and_then(|rx| rx.try_recv().ok())
            .unwrap_or_default()
    };
    std::thread::scope(|s| {
        // Owned here, so that a panic on this thread drops it and the
        // others, stalled on a full hand-over, see it gone and stop:
        // otherwise the scope would wait for them for ever.
        let done_rx = done_rx;
        for thread in 1..threads {
            let done_tx = done_tx.clone();
            let (queue, stop, take_free, format_block) = (&queue, &stop, &take_free, &format_block);
            s.spawn(move || {
                while let Some(i) = queue.take(thread) {
                    if stop.load(Ordering::Relaxed) {
                        return;
                    }
                    let mut buf = take_free();
                    format_block(i, &mut buf);
                    if done_tx.send((i, buf)).is_err() {
                        return;
                    }
                }
            });
        }
        drop(done_tx);
        order.recycle = Some(free_tx);
        // This thread's own share, writing what is in order after each.
        while let Some(i) = queue.take(0) {
            let mut buf = take_free();
            format_block(i, &mut buf);
            order.put(i, buf);
            done_rx.try_iter().for_each(|(j, buf)| order.put(j, buf));
            if order.result.is_err() {
                stop.store(true, Ordering::Relaxed);
                break;
            }
        }
        for (j, buf) in done_rx.iter() {
            order.put(j, buf);
            if order.result.is_err() {
                stop.store(true, Ordering::Relaxed);
            }
        }
        order.result
    })
}

/// The blocks formatted so far and the sink they go to, in order: a block
/// that comes early waits until those before it have been written.
struct InOrder<F> {
    sink: F,
    pending: std::collections::BTreeMap<usize, Vec<u8>>,
    want: usize,
    /// The first error from the sink; nothing more is written after it.
    result: std::io::Result<()>,
    /// Where written buffers go back for reuse (none: kept here).
    recycle: Option<std::sync::mpsc::Sender<Vec<u8>>>,
    spare: Vec<u8>,
}

impl<F: FnMut(&[u8]) -> std::io::Result<()>> InOrder<F> {
    fn new(sink: F) -> Self {
        InOrder {
            sink,
            pending: std::collections::BTreeMap::new(),
            want: 0,
            result: Ok(()),
            recycle: None,
            spare: Vec::new(),
        }
    }

    /// An empty buffer, the last one written where there is one.
    fn spare(&mut self) -> Vec<u8> {
        let mut buf = std::mem::take(&mut self.spare);
        buf.clear();
        buf
    }

    /// Takes block `i` and writes every block now next in order.
    fn put(&mut self, i: usize, buf: Vec<u8>) {
        self.pending.insert(i, buf);
        while let Some(buf) = self.pending.remove(&self.want) {
            if self.result.is_ok() {
                self.result = (self.sink)(&buf);
            }
            match &self.recycle {
                Some(tx) => {
                    let _ = tx.send(buf);
                }
                None => self.spare = buf,
            }
            self.want += 1;
        }
    }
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
        for schedule in [
            Schedule::Next,
            Schedule::Runs { over: 60 },
            Schedule::Dealt { over: 60 },
        ] {
            let mut got = Vec::new();
            format_parallel(
                &items,
                97,
                schedule,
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
            assert_eq!(String::from_utf8(got).unwrap(), want, "{schedule:?}");
        }
    }

    #[test]
    fn a_failing_sink_ends_the_writing_with_its_error() {
        let items: Vec<u32> = (0..5_000).collect();
        for schedule in [
            Schedule::Next,
            Schedule::Runs { over: 40 },
            Schedule::Dealt { over: 40 },
        ] {
            let mut calls = 0;
            let result = format_parallel(
                &items,
                97,
                schedule,
                |c, out| out.extend(c.iter().map(|&v| v as u8)),
                |_| {
                    calls += 1;
                    if calls == 3 {
                        Err(std::io::Error::other("disk full"))
                    } else {
                        Ok(())
                    }
                },
            );
            let err = result.expect_err("the sink's error comes back");
            assert_eq!(err.to_string(), "disk full", "{schedule:?}");
            assert_eq!(calls, 3, "nothing written after the error ({schedule:?})");
        }
    }

    #[test]
    fn a_panic_on_the_calling_thread_ends_the_call_instead_of_hanging() {
        thread_local! {
            static CALLER: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
        }
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            CALLER.set(true);
            let items: Vec<u32> = (0..100_000).collect();
            let calls = std::sync::atomic::AtomicUsize::new(0);
            let result = std::panic::catch_unwind(|| {
                format_parallel(
                    &items,
                    97,
                    Schedule::Next,
                    |c, out| {
                        // The others fill the hand-over meanwhile.
                        let n = calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        if CALLER.get() && n > 20 {
                            panic!("formatting failed");
                        }
                        out.extend(c.iter().map(|&v| v as u8));
                    },
                    |_| Ok(()),
                )
            });
            let _ = tx.send(result.is_err());
        });
        let panicked = rx
            .recv_timeout(std::time::Duration::from_secs(60))
            .expect("the call ended within a minute");
        assert!(panicked, "the panic came back to the caller");
    }

    #[test]
    fn runs_go_in_order_then_the_longest_is_taken_from_its_end() {
        // 20 blocks run over, 5 more after: the first thread's run is the
        // shorter (1 : 1.35), the cheap blocks come last.
        let q = Queue::new(25, 2, Schedule::Runs { over: 20 });
        let first: Vec<usize> = std::iter::from_fn(|| q.take(0)).take(9).collect();
        assert_eq!(first, (0..9).collect::<Vec<_>>(), "20 / 2.35 blocks");
        assert_eq!(q.take(1), Some(9), "the second run starts after the first");
        // The first run is done: thread 0 now takes from the second's end.
        assert_eq!(q.take(0), Some(19));
        assert_eq!(q.take(0), Some(18));
        let rest: Vec<usize> = std::iter::from_fn(|| q.take(1)).take(8).collect();
        assert_eq!(rest, (10..18).collect::<Vec<_>>());
        // Every run is done: the blocks after them, in order, to anyone.
        assert_eq!(
            [q.take(0), q.take(1), q.take(1)],
            [Some(20), Some(21), Some(22)]
        );
        assert_eq!(
            [q.take(0), q.take(0), q.take(1)],
            [Some(23), Some(24), None]
        );
        let next = Queue::new(3, 2, Schedule::Next);
        assert_eq!(
            [next.take(1), next.take(0), next.take(1), next.take(0)],
            [Some(0), Some(1), Some(2), None]
        );
    }

    #[test]
    fn dealt_blocks_go_round_and_a_thread_far_ahead_helps_the_one_behind() {
        // 12 blocks dealt to 2 threads, 3 more after them.
        let q = Queue::new(15, 2, Schedule::Dealt { over: 12 });
        assert_eq!(
            [q.take(0), q.take(1), q.take(0)],
            [Some(0), Some(1), Some(2)]
        );
        // Thread 1 stalls on block 1: thread 0 goes on with its own while
        // it is at most AHEAD blocks past the next one not taken (3)...
        assert_eq!([q.take(0), q.take(0)], [Some(4), Some(6)]);
        // ...then takes thread 1's next instead.
        assert_eq!(q.take(0), Some(3), "8 is more than AHEAD past 3");
        assert_eq!(q.take(0), Some(8));
        // Thread 1 comes back to its own next one.
        assert_eq!([q.take(1), q.take(1)], [Some(5), Some(7)]);
        let rest: Vec<usize> = std::iter::from_fn(|| q.take(1)).collect();
        // Its own first (9, 11), then the one thread 0 left (10), then
        // the blocks after the dealt ones, in order.
        assert_eq!(rest, [9, 11, 10, 12, 13, 14]);
        assert_eq!(q.take(0), None);
    }
}

//! Sharing one frame's work between threads: the work is cut into a few
//! pieces per thread, which the calling thread and rayon's persistent
//! workers take in turn, so a worker that wakes late does less instead of
//! holding the frame up. (A worker woken from rayon's pool costs about half
//! what starting a scoped thread each frame did: 18 against 40 µs here.)

use std::sync::Mutex;

/// Pieces per thread.
pub(crate) const PIECES_PER_THREAD: usize = 4;

/// Threads for a frame's work of `items` items: 1 below `min`, else the
/// machine's (at least 1).
pub(crate) fn threads_for(items: usize, min: usize) -> usize {
    if items < min {
        return 1;
    }
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Runs `work` on every piece, on `threads` threads (the calling one
/// among them), each taking the next piece when done with its last.
pub(crate) fn share<T: Send>(pieces: Vec<T>, threads: usize, work: impl Fn(T) + Sync) {
    if threads < 2 || pieces.len() < 2 {
        pieces.into_iter().for_each(work);
        return;
    }
    let queue = Mutex::new(pieces.into_iter());
    let take = || {
        // A poisoned lock means another thread panicked; stop taking work.
        while let Some(piece) = queue.lock().ok().and_then(|mut q| q.next()) {
            work(piece);
        }
    };
    rayon::in_place_scope(|s| {
        for _ in 1..threads {
            s.spawn(|_| take());
        }
        take();
    });
}

/// `0..total` cut into `count` ranges of nearly equal length, in order.
pub(crate) fn cut(total: usize, count: usize) -> Vec<std::ops::Range<usize>> {
    let count = count.max(1);
    (0..count)
        .map(|k| total * k / count..total * (k + 1) / count)
        .filter(|r| !r.is_empty())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn every_piece_is_done_once() {
        let done: Vec<AtomicUsize> = (0..37).map(|_| AtomicUsize::new(0)).collect();
        for threads in [1, 2, 5] {
            share((0..37).collect(), threads, |i: usize| {
                done[i].fetch_add(1, Ordering::Relaxed);
            });
        }
        assert!(done.iter().all(|d| d.load(Ordering::Relaxed) == 3));
    }

    #[test]
    fn cuts_cover_the_range_in_order() {
        for (total, count) in [(10, 3), (3, 8), (0, 4), (100_000, 8)] {
            let ranges = cut(total, count);
            let joined: Vec<usize> = ranges.iter().flat_map(|r| r.clone()).collect();
            assert_eq!(joined, (0..total).collect::<Vec<_>>(), "{total} in {count}");
            assert!(ranges.len() <= count.max(1));
        }
    }
}

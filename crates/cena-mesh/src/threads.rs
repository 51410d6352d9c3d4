//! The machine's threads: how many there are, and their cores woken before
//! the work that needs them.
//!
//! On a virtual machine whose guest halts an idle core at once (this
//! one's `haltpoll` does), waking it is the host's business: here a thread
//! started on an idle core began its work 1.7–4.2 ms after the call in 6
//! of 8 runs, a quarter of the teapot's whole tessellation, while the
//! other thread did it alone. A core that is busy when the thread
//! arrives takes it at once. [`wake_cores`] keeps the other cores busy
//! (spinning) from the start of a command until its first worker threads
//! start, or for a bounded time, whichever comes first.

use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::{Builder, JoinHandle};
use std::time::{Duration, Instant};

/// How many threads the machine runs at once, asked of the system once:
/// under cgroups every ask reads several files, and the generator asks for
/// each of its phases.
pub(crate) fn count() -> usize {
    static THREADS: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *THREADS.get_or_init(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// Set when the first worker threads are about to start: the spinners stop.
static WORKERS_START: AtomicBool = AtomicBool::new(false);

/// The most threads a text writer uses (`formats/text.rs`), and so the
/// most cores woken for one.
pub(crate) const MOST: usize = 8;

/// Spins on every core but the caller's (up to [`MOST`] in all), each until
/// this crate's first worker threads start or `for_at_most` has passed.
/// For a command-line program about to tessellate or write a large mesh
/// (the `generator`), called once as it starts: the parsing it does
/// meanwhile hides the cores' wake-up. Once workers have started in the
/// process it spins no more. A process that may do no parallel work must
/// bound the spin, since the spinners burn their cores until then. Where
/// threads cannot be started (wasm32) it does nothing. The spinners'
/// handles come back for a caller that waits for them; dropping them
/// leaves the spinners to stop on their own.
pub fn wake_cores(for_at_most: Duration) -> Vec<JoinHandle<()>> {
    if cfg!(target_arch = "wasm32") {
        // No threads, and no clock for `Instant` either.
        return Vec::new();
    }
    // No deadline where it would overflow: then until workers start.
    let until = Instant::now().checked_add(for_at_most);
    let spin = move || {
        while !WORKERS_START.load(Ordering::Relaxed) && until.is_none_or(|u| Instant::now() < u) {
            std::hint::spin_loop();
        }
    };
    (1..count().min(MOST))
        .map_while(|_| Builder::new().name("wake core".into()).spawn(spin).ok())
        .collect()
}

/// Stops the spinners of [`wake_cores`]: called just before worker threads
/// are started, so each finds a core that is awake and free.
pub(crate) fn workers_start() {
    WORKERS_START.store(true, Ordering::Relaxed);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Whether every one of `spinners` ends within `within`.
    fn all_end(spinners: Vec<JoinHandle<()>>, within: Duration) -> bool {
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            spinners
                .into_iter()
                .for_each(|h| h.join().expect("a spinner"));
            let _ = tx.send(());
        });
        rx.recv_timeout(within).is_ok()
    }

    #[test]
    fn spinners_stop_at_their_deadline_and_when_workers_start() {
        // (Other tests may start workers meanwhile: only upper bounds.)
        let short = wake_cores(Duration::from_millis(30));
        assert!(all_end(short, Duration::from_secs(20)), "past the deadline");
        let long = wake_cores(Duration::from_secs(3600));
        workers_start();
        assert!(
            all_end(long, Duration::from_secs(20)),
            "after workers start"
        );
        let after = wake_cores(Duration::from_secs(3600));
        assert!(
            all_end(after, Duration::from_secs(20)),
            "once workers started"
        );
    }
}

//! The shared-memory window's worker thread: it waits for each frame's
//! readback, copies the rows into softbuffer's MIT-SHM segment and
//! presents it, while the main thread goes on to the next frame. On a
//! software adapter the main thread feeds the rasteriser, so the copy
//! (about a millisecond a frame at 1366×768, memory-bound) is better done
//! beside it than in its way.

use cena_render::Ticket;
use std::num::NonZeroU32;
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use winit::window::Window;

/// softbuffer's surface over the viewer's window.
pub(super) type SoftSurface = softbuffer::Surface<Arc<Window>, Arc<Window>>;

enum Job {
    /// Show this frame, `width` pixels a row.
    Show(Ticket, usize),
    Resize(NonZeroU32, NonZeroU32, mpsc::Sender<Result<(), String>>),
    /// What the display holds for the window now.
    Fetch(mpsc::Sender<Result<Vec<u32>, String>>),
    /// Answers once every job before it is done.
    Sync(mpsc::Sender<()>),
}

/// The thread and the way to it.
pub(super) struct Worker {
    jobs: Option<mpsc::SyncSender<Job>>,
    thread: Option<std::thread::JoinHandle<()>>,
    /// The first error the thread met; every later call returns it.
    error: Arc<Mutex<Option<String>>>,
}

impl Worker {
    /// Starts the thread with softbuffer's `context` and `surface` (already
    /// sized), reading frames through `device`; with `pace`, presents at
    /// most once a period (vsync without a swap chain).
    pub fn start(
        context: softbuffer::Context<Arc<Window>>,
        surface: SoftSurface,
        window: Arc<Window>,
        device: wgpu::Device,
        pace: Option<Duration>,
    ) -> anyhow::Result<Self> {
        // One frame queued while one is shown: the readback's two buffers
        // hold the pipeline to that depth anyway.
        let (tx, rx) = mpsc::sync_channel::<Job>(1);
        let error = Arc::new(Mutex::new(None));
        let failed = error.clone();
        let thread = std::thread::Builder::new()
            .name("cena present".into())
            .spawn(move || {
                let _context = context;
                let mut state = State {
                    surface,
                    window,
                    device,
                    pace,
                    last_present: None,
                };
                for job in rx {
                    state.run(job, &failed);
                }
            })?;
        Ok(Self {
            jobs: Some(tx),
            thread: Some(thread),
            error,
        })
    }

    fn check(&self) -> anyhow::Result<()> {
        match self.error.lock().ok().and_then(|e| e.clone()) {
            Some(e) => Err(anyhow::anyhow!("{e}")),
            None => Ok(()),
        }
    }

    fn send(&self, job: Job) -> anyhow::Result<()> {
        self.check()?;
        let sent = self.jobs.as_ref().is_some_and(|j| j.send(job).is_ok());
        if !sent {
            self.check()?;
            anyhow::bail!("the window's present thread has stopped");
        }
        Ok(())
    }

    /// Hands the frame behind `ticket` to the thread (waiting while one is
    /// already queued); an error the thread met earlier is returned here.
    pub fn show(&self, ticket: Ticket, width: usize) -> anyhow::Result<()> {
        self.send(Job::Show(ticket, width))
    }

    /// Waits until every frame handed over is on the window.
    pub fn sync(&self) -> anyhow::Result<()> {
        let (tx, rx) = mpsc::channel();
        self.send(Job::Sync(tx))?;
        rx.recv()
            .map_err(|_| anyhow::anyhow!("the window's present thread has stopped"))?;
        self.check()
    }

    /// Resizes the shared-memory buffer (after [`Worker::sync`]).
    pub fn resize(&self, width: NonZeroU32, height: NonZeroU32) -> anyhow::Result<()> {
        let (tx, rx) = mpsc::channel();
        self.send(Job::Resize(width, height, tx))?;
        rx.recv()
            .map_err(|_| anyhow::anyhow!("the window's present thread has stopped"))?
            .map_err(|e| anyhow::anyhow!("cannot resize the shared-memory window buffer: {e}"))
    }

    /// What the display holds for the window, as softbuffer's words.
    pub fn fetch(&self) -> anyhow::Result<Vec<u32>> {
        let (tx, rx) = mpsc::channel();
        self.send(Job::Fetch(tx))?;
        rx.recv()
            .map_err(|_| anyhow::anyhow!("the window's present thread has stopped"))?
            .map_err(|e| anyhow::anyhow!("cannot read the window back: {e}"))
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        drop(self.jobs.take());
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// What the thread holds.
struct State {
    surface: SoftSurface,
    window: Arc<Window>,
    device: wgpu::Device,
    pace: Option<Duration>,
    /// When the last paced present was due.
    last_present: Option<Instant>,
}

impl State {
    fn run(&mut self, job: Job, failed: &Mutex<Option<String>>) {
        match job {
            Job::Show(ticket, width) => {
                let already = failed.lock().map_or(true, |e| e.is_some());
                if already {
                    return; // the ticket is dropped, which frees its buffer
                }
                if let Err(e) = self.show(ticket, width)
                    && let Ok(mut slot) = failed.lock()
                {
                    slot.get_or_insert(e);
                }
            }
            Job::Resize(w, h, reply) => {
                let _ = reply.send(self.surface.resize(w, h).map_err(|e| e.to_string()));
            }
            Job::Fetch(reply) => {
                let _ = reply.send(self.surface.fetch().map_err(|e| e.to_string()));
            }
            Job::Sync(reply) => {
                let _ = reply.send(());
            }
        }
    }

    fn show(&mut self, ticket: Ticket, width: usize) -> Result<(), String> {
        let mut buffer = self
            .surface
            .buffer_mut()
            .map_err(|e| format!("cannot get the shared-memory window buffer: {e}"))?;
        ticket
            .read(&self.device, |rows, padded_row| {
                super::present::copy_bgra_rows(rows, padded_row, width, &mut buffer)
            })
            .map_err(|e| format!("cannot read the frame back for the window: {e}"))?;
        if let Some(pace) = self.pace {
            let now = Instant::now();
            // A steady cadence: each present one period after the last
            // one's slot, unless a slow frame left that slot behind.
            let slot = self
                .last_present
                .map(|last| last + pace)
                .filter(|&slot| slot + pace > now)
                .unwrap_or(now);
            if slot > now {
                std::thread::sleep(slot - now);
            }
            self.last_present = Some(slot);
        }
        self.window.pre_present_notify();
        buffer
            .present()
            .map_err(|e| format!("cannot present through shared memory: {e}"))
    }
}

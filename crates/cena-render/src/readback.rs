//! Reading frames back one behind, so the copy out of one frame overlaps
//! the drawing of the next.
//!
//! [`Offscreen::read`](crate::Offscreen::read) waits for the frame it just
//! submitted: right for a screenshot, but a window that shows every frame
//! this way (the viewer's shared-memory present) leaves the CPU idle while
//! the GPU draws, then the GPU idle while the CPU copies. [`PipelinedReadback`]
//! keeps two buffers: each [`PipelinedReadback::push`] queues this frame's
//! copy and returns a [`Ticket`] for the frame before it, which any thread
//! can [`read`](Ticket::read) while the next frame is being drawn. On a
//! software adapter, where "the GPU" is other threads on the same cores,
//! that overlap is most of the gain.

use crate::{Gpu, RenderError};
use std::sync::{Arc, Condvar, Mutex};

type MapResult = Arc<Mutex<Option<Result<(), wgpu::BufferAsyncError>>>>;

/// The bytes a row of `width` 4-byte pixels takes in a readback buffer:
/// wgpu's copy alignment.
pub(crate) fn padded_row(width: u32) -> u32 {
    let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    (width * 4).div_ceil(align) * align
}

/// A buffer to map and read `height` rows of `padded_row` bytes from.
pub(crate) fn readback_buffer(
    gpu: &Gpu,
    padded_row: u32,
    height: u32,
    label: &str,
) -> wgpu::Buffer {
    gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: u64::from(padded_row) * u64::from(height),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Submits a copy of the whole `width` × `height` `texture` into `buffer`,
/// rows `padded_row` bytes apart.
pub(crate) fn submit_copy(
    gpu: &Gpu,
    texture: &wgpu::Texture,
    buffer: &wgpu::Buffer,
    padded_row: u32,
    (width, height): (u32, u32),
    label: &str,
) -> wgpu::SubmissionIndex {
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some(label) });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded_row),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
    gpu.queue.submit([encoder.finish()])
}

/// Whether a buffer's ticket has been read (or dropped), so the buffer can
/// take another frame.
#[derive(Default)]
struct Done {
    done: Mutex<bool>,
    cv: Condvar,
}

impl Done {
    fn set(&self) {
        if let Ok(mut d) = self.done.lock() {
            *d = true;
        }
        self.cv.notify_all();
    }

    fn wait(&self) {
        let Ok(mut d) = self.done.lock() else { return };
        while !*d {
            match self.cv.wait(d) {
                Ok(next) => d = next,
                Err(_) => return,
            }
        }
    }
}

/// Two readback buffers for frames of one size (4 bytes a pixel).
pub struct PipelinedReadback {
    width: u32,
    height: u32,
    padded_row: u32,
    buffers: [wgpu::Buffer; 2],
    /// Each buffer's last ticket's state: the buffer is free once it is set.
    done: [Arc<Done>; 2],
    /// Which buffer the next push copies into.
    next: usize,
    /// The frame copied last, whose ticket has not been handed out.
    pending: Option<Ticket>,
}

/// One frame's pixels on their way back: [`Ticket::read`] waits for them.
/// A ticket is `Send`, so the reading can happen on another thread; its
/// buffer takes no new frame until the ticket is read or dropped.
pub struct Ticket {
    buffer: wgpu::Buffer,
    submission: wgpu::SubmissionIndex,
    mapped: MapResult,
    padded_row: usize,
    done: Arc<Done>,
    /// Whether the buffer is mapped or its map is on its way (a failed map
    /// leaves it unmapped, and unmapping that would be a wgpu error).
    needs_unmap: bool,
}

impl PipelinedReadback {
    /// Buffers for `width` × `height` frames of a 4-byte format.
    pub fn new(gpu: &Gpu, width: u32, height: u32) -> Self {
        let padded_row = padded_row(width.max(1));
        let buffer = || readback_buffer(gpu, padded_row, height.max(1), "cena pipelined readback");
        let free = || {
            let d = Arc::new(Done::default());
            d.set();
            d
        };
        Self {
            width,
            height,
            padded_row,
            buffers: [buffer(), buffer()],
            done: [free(), free()],
            next: 0,
            pending: None,
        }
    }

    /// Whether a frame is waiting for its ticket (the next
    /// [`push`](Self::push) or [`flush`](Self::flush) returns it).
    pub fn has_pending(&self) -> bool {
        self.pending.is_some()
    }

    /// Queues a copy of `texture` (this frame, already submitted, at the
    /// size these buffers were made for) and returns the ticket of the frame
    /// pushed before it; `None` for the first frame. Waits first, if need
    /// be, for the ticket that last used this buffer to be read.
    pub fn push(&mut self, gpu: &Gpu, texture: &wgpu::Texture) -> Option<Ticket> {
        let slot = self.next;
        self.next = 1 - slot;
        self.done[slot].wait();
        let done = Arc::new(Done::default());
        self.done[slot] = done.clone();
        let submission = submit_copy(
            gpu,
            texture,
            &self.buffers[slot],
            self.padded_row,
            (self.width, self.height),
            "cena pipelined readback",
        );
        let mapped: MapResult = Arc::default();
        let sink = mapped.clone();
        self.buffers[slot]
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |r| {
                if let Ok(mut m) = sink.lock() {
                    *m = Some(r);
                }
            });
        self.pending.replace(Ticket {
            buffer: self.buffers[slot].clone(),
            submission,
            mapped,
            padded_row: self.padded_row as usize,
            done,
            needs_unmap: true,
        })
    }

    /// The ticket of the last frame pushed, if it has not been handed out:
    /// for the end of a run, or before the frames change size.
    pub fn flush(&mut self) -> Option<Ticket> {
        self.pending.take()
    }
}

impl Ticket {
    /// Waits for the frame and hands `f` its mapped rows (`padded_row`
    /// bytes apart, the first `width * 4` of each the pixels, in the
    /// texture's byte order), as
    /// [`Offscreen::read_rows`](crate::Offscreen::read_rows) does.
    pub fn read<R>(
        mut self,
        device: &wgpu::Device,
        f: impl FnOnce(&[u8], usize) -> R,
    ) -> Result<R, RenderError> {
        let failed = |e: String| RenderError::Readback(e);
        device
            .poll(wgpu::PollType::Wait {
                submission_index: Some(self.submission.clone()),
                timeout: None,
            })
            .map_err(|e| failed(e.to_string()))?;
        let result = self
            .mapped
            .lock()
            .map_err(|_| failed("the readback's map callback panicked".into()))?
            .take();
        match result {
            Some(Ok(())) => {}
            Some(Err(e)) => {
                self.needs_unmap = false;
                return Err(failed(e.to_string()));
            }
            None => return Err(failed("the frame's readback never completed".into())),
        }
        let out = {
            let data = self
                .buffer
                .slice(..)
                .get_mapped_range()
                .map_err(|e| failed(e.to_string()))?;
            f(&data, self.padded_row)
        };
        Ok(out)
        // Dropping the ticket unmaps the buffer and frees it for a frame.
    }
}

impl Drop for Ticket {
    fn drop(&mut self) {
        // Read or not, the buffer goes back: unmapping also cancels a map
        // still on its way.
        if self.needs_unmap {
            self.buffer.unmap();
        }
        self.done.set();
    }
}

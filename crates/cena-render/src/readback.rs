//! Reading frames back one behind, so the copy out of one frame overlaps
//! the drawing of the next.
//!
//! [`Offscreen::read`](crate::Offscreen::read) waits for the frame it just
//! submitted: right for a screenshot, but a window that shows every frame
//! this way (the viewer's shared-memory present) leaves the CPU idle while
//! the GPU draws, then the GPU idle while the CPU copies. [`PipelinedReadback`]
//! keeps two buffers: each [`PipelinedReadback::push`] queues this frame's copy and
//! hands back the frame before it, which finished while this one was being
//! prepared. On a software adapter, where "the GPU" is other threads on the
//! same cores, that overlap is most of the gain.

use crate::{Gpu, RenderError};
use std::sync::{Arc, Mutex};

type MapResult = Arc<Mutex<Option<Result<(), wgpu::BufferAsyncError>>>>;

/// Two readback buffers for frames of one size (4 bytes a pixel).
pub struct PipelinedReadback {
    width: u32,
    height: u32,
    padded_row: u32,
    buffers: [wgpu::Buffer; 2],
    /// Which buffer the next push copies into.
    next: usize,
    /// The frame copied last and not yet handed back.
    pending: Option<Pending>,
}

struct Pending {
    slot: usize,
    submission: wgpu::SubmissionIndex,
    mapped: MapResult,
}

impl PipelinedReadback {
    /// Buffers for `width` × `height` frames of a 4-byte format.
    pub fn new(gpu: &Gpu, width: u32, height: u32) -> Self {
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded_row = (width.max(1) * 4).div_ceil(align) * align;
        let buffer = || {
            gpu.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("cena pipelined readback"),
                size: u64::from(padded_row) * u64::from(height.max(1)),
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        Self {
            width,
            height,
            padded_row,
            buffers: [buffer(), buffer()],
            next: 0,
            pending: None,
        }
    }

    /// Whether a frame is waiting to be handed back (the next
    /// [`push`](Self::push) or [`flush`](Self::flush) will call its `f`).
    pub fn has_pending(&self) -> bool {
        self.pending.is_some()
    }

    /// Queues a copy of `texture` (this frame, already submitted, at the
    /// size these buffers were made for) and hands `f` the frame pushed
    /// before it, as [`Offscreen::read_rows`](crate::Offscreen::read_rows)
    /// does: rows `padded_row` bytes apart. `None` for the first frame.
    pub fn push<R>(
        &mut self,
        gpu: &Gpu,
        texture: &wgpu::Texture,
        f: impl FnOnce(&[u8], usize) -> R,
    ) -> Result<Option<R>, RenderError> {
        let slot = self.next;
        self.next = 1 - slot;
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("cena pipelined readback"),
            });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.buffers[slot],
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
        let submission = gpu.queue.submit([encoder.finish()]);
        let mapped: MapResult = Arc::default();
        let sink = mapped.clone();
        self.buffers[slot]
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |r| {
                if let Ok(mut m) = sink.lock() {
                    *m = Some(r);
                }
            });
        let before = self.pending.replace(Pending {
            slot,
            submission,
            mapped,
        });
        before.map(|p| self.hand_back(gpu, p, f)).transpose()
    }

    /// Hands `f` the last frame pushed, waiting for it; `None` when every
    /// frame has been handed back. For the end of a run, or before the
    /// frames change size.
    pub fn flush<R>(
        &mut self,
        gpu: &Gpu,
        f: impl FnOnce(&[u8], usize) -> R,
    ) -> Result<Option<R>, RenderError> {
        self.pending
            .take()
            .map(|p| self.hand_back(gpu, p, f))
            .transpose()
    }

    fn hand_back<R>(
        &self,
        gpu: &Gpu,
        p: Pending,
        f: impl FnOnce(&[u8], usize) -> R,
    ) -> Result<R, RenderError> {
        let failed = |e: String| RenderError::Readback(e);
        gpu.device
            .poll(wgpu::PollType::Wait {
                submission_index: Some(p.submission),
                timeout: None,
            })
            .map_err(|e| failed(e.to_string()))?;
        let result = p
            .mapped
            .lock()
            .map_err(|_| failed("the readback's map callback panicked".into()))?
            .take();
        match result {
            Some(Ok(())) => {}
            Some(Err(e)) => return Err(failed(e.to_string())),
            None => return Err(failed("the frame's readback never completed".into())),
        }
        let buffer = &self.buffers[p.slot];
        let out = {
            let data = buffer
                .slice(..)
                .get_mapped_range()
                .map_err(|e| failed(e.to_string()))?;
            f(&data, self.padded_row as usize)
        };
        buffer.unmap();
        Ok(out)
    }
}

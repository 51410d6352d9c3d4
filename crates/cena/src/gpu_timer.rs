//! GPU frame time from timestamp queries, where the adapter has them.
//!
//! The renderer submits its own command buffers, so the timer brackets them
//! with two empty compute passes whose timestamps are written at the start
//! and the end: the queue runs in order, so their difference is the GPU
//! time of everything in between. The result is read back asynchronously
//! and shows up a frame or two late, which is what a stats panel needs;
//! `cena bench`, which waits for every frame, reads it after each.

use cena_render::Gpu;
use std::sync::Arc;
use std::sync::atomic::{AtomicU8, Ordering};

pub struct GpuTimer {
    queries: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
    /// Set by the map callback: 0 waiting, 1 mapped, 2 the map failed.
    ready: Arc<AtomicU8>,
    /// A readback is in flight; no new measurement until it is read.
    mapping: bool,
    /// Nanoseconds per timestamp tick.
    period: f32,
    /// The last measured GPU time in milliseconds.
    pub last_ms: Option<f32>,
}

impl GpuTimer {
    /// `None` where the adapter cannot write timestamps.
    pub fn new(gpu: &Gpu) -> Option<Self> {
        if !gpu.caps.timestamps {
            return None;
        }
        let device = &gpu.device;
        let queries = device.create_query_set(&wgpu::QuerySetDescriptor {
            label: Some("cena frame timer"),
            ty: wgpu::QueryType::Timestamp,
            count: 2,
        });
        let buffer = |label, usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: 16,
                usage,
                mapped_at_creation: false,
            })
        };
        Some(Self {
            queries,
            resolve: buffer(
                "cena timer resolve",
                wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            ),
            readback: buffer(
                "cena timer readback",
                wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            ),
            ready: Arc::new(AtomicU8::new(0)),
            mapping: false,
            period: gpu.queue.get_timestamp_period(),
            last_ms: None,
        })
    }

    fn stamp(&self, gpu: &Gpu, index: u32, resolve: bool) {
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        let writes = wgpu::ComputePassTimestampWrites {
            query_set: &self.queries,
            beginning_of_pass_write_index: (index == 0).then_some(0),
            end_of_pass_write_index: (index == 1).then_some(1),
        };
        drop(encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("cena timer"),
            timestamp_writes: Some(writes),
        }));
        if resolve {
            encoder.resolve_query_set(&self.queries, 0..2, &self.resolve, 0);
            encoder.copy_buffer_to_buffer(&self.resolve, 0, &self.readback, 0, 16);
        }
        gpu.queue.submit([encoder.finish()]);
    }

    /// Call before the frame's GPU work; false if this frame is not timed
    /// (the previous reading is still on its way).
    pub fn begin(&mut self, gpu: &Gpu) -> bool {
        self.collect(gpu);
        if self.mapping {
            return false;
        }
        self.stamp(gpu, 0, false);
        true
    }

    /// Call after the frame's GPU work, when `begin` returned true.
    pub fn end(&mut self, gpu: &Gpu) {
        self.stamp(gpu, 1, true);
        let ready = self.ready.clone();
        self.readback
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |r| {
                ready.store(if r.is_ok() { 1 } else { 2 }, Ordering::Release)
            });
        self.mapping = true;
    }

    /// The measurement of the last timed frame once the GPU has finished
    /// it (`None` while it is on its way), taken so it is not read twice.
    pub fn take_ms(&mut self, gpu: &Gpu) -> Option<f32> {
        self.collect(gpu);
        self.last_ms.take()
    }

    /// Reads a finished measurement, if any, without waiting.
    fn collect(&mut self, gpu: &Gpu) {
        if !self.mapping {
            return;
        }
        let _ = gpu.device.poll(wgpu::PollType::Poll);
        match self.ready.swap(0, Ordering::Acquire) {
            0 => return,
            1 => {}
            _ => {
                self.mapping = false;
                return;
            }
        }
        if let Ok(data) = self.readback.slice(..).get_mapped_range() {
            let tick = |k: usize| {
                let mut b = [0u8; 8];
                b.copy_from_slice(&data[k * 8..k * 8 + 8]);
                u64::from_le_bytes(b)
            };
            let (start, end) = (tick(0), tick(1));
            if end >= start {
                self.last_ms = Some((end - start) as f32 * self.period / 1e6);
            }
        }
        self.readback.unmap();
        self.mapping = false;
    }
}

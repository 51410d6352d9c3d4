//! Reading frames back one behind (`PipelinedReadback`, the viewer's
//! shared-memory window): each push hands back the frame before it, whole
//! and in order, and a flush the last one.

mod common;

use cena_render::{Gpu, Offscreen, PipelinedReadback, Ticket};
use common::gpu;

/// Clears `target` to one grey level, as a frame drawn in that colour.
fn draw_grey(gpu: &Gpu, target: &Offscreen, level: u8) {
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    let v = f64::from(level) / 255.0;
    drop(encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("grey"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: target.view(),
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color {
                    r: v,
                    g: v,
                    b: v,
                    a: 1.0,
                }),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    }));
    gpu.queue.submit([encoder.finish()]);
}

/// The grey levels found in a handed-back frame's pixels (padding left out).
fn levels(width: u32, rows: &[u8], padded_row: usize) -> Vec<u8> {
    let mut seen: Vec<u8> = rows
        .chunks(padded_row)
        .flat_map(|row| row[..width as usize * 4].chunks_exact(4).map(|px| px[0]))
        .collect();
    seen.sort_unstable();
    seen.dedup();
    seen
}

#[test]
fn each_push_hands_back_the_frame_before_it_and_flush_the_last() {
    let Some(gpu) = gpu() else { return };
    // 70 pixels: a row of 280 bytes, padded to 512, so padding is skipped.
    let (width, height) = (70, 9);
    let target = Offscreen::with_format(&gpu, width, height, wgpu::TextureFormat::Bgra8Unorm)
        .expect("offscreen target");
    let mut ring = PipelinedReadback::new(&gpu, width, height);
    assert!(!ring.has_pending());
    let read = |ticket: Ticket| {
        ticket
            .read(&gpu.device, |rows, padded| {
                assert_eq!(rows.len(), padded * height as usize);
                levels(width, rows, padded)
            })
            .expect("read")
    };
    let mut shown = Vec::new();
    for level in [10, 60, 110, 160, 210] {
        draw_grey(&gpu, &target, level);
        let back = ring.push(&gpu, target.texture());
        assert!(ring.has_pending());
        shown.extend(back.map(read));
    }
    shown.extend(ring.flush().map(read));
    assert!(!ring.has_pending());
    assert!(ring.flush().is_none(), "nothing left to hand back");
    assert_eq!(
        shown,
        vec![vec![10], vec![60], vec![110], vec![160], vec![210]],
        "every frame once, whole (one level each), in the order drawn"
    );
}

/// Tickets read on another thread, as the viewer's present thread reads
/// them, and a ticket dropped unread: the buffers come back either way,
/// and every frame read is the one drawn.
#[test]
fn tickets_read_elsewhere_or_dropped_free_their_buffers() {
    let Some(gpu) = gpu() else { return };
    let (width, height) = (64, 4);
    let target = Offscreen::with_format(&gpu, width, height, wgpu::TextureFormat::Bgra8Unorm)
        .expect("offscreen target");
    let mut ring = PipelinedReadback::new(&gpu, width, height);
    let (tx, rx) = std::sync::mpsc::channel::<Ticket>();
    let device = gpu.device.clone();
    let reader = std::thread::spawn(move || {
        rx.iter()
            .map(|t| t.read(&device, |rows, padded| levels(width, rows, padded)))
            .collect::<Result<Vec<_>, _>>()
    });
    let mut sent = Vec::new();
    for (k, level) in [20u8, 40, 80, 120, 160, 200, 240].into_iter().enumerate() {
        draw_grey(&gpu, &target, level);
        // Frame k's ticket comes back on frame k + 1; the third is dropped.
        if let Some(ticket) = ring.push(&gpu, target.texture()) {
            if k == 3 {
                drop(ticket);
            } else {
                sent.push(vec![[20u8, 40, 80, 120, 160, 200, 240][k - 1]]);
                tx.send(ticket).expect("reader alive");
            }
        }
    }
    if let Some(last) = ring.flush() {
        sent.push(vec![240]);
        tx.send(last).expect("reader alive");
    }
    drop(tx);
    let got = reader.join().expect("reader thread").expect("every read");
    assert_eq!(
        got, sent,
        "the frames read are those drawn, in order, less the dropped one"
    );
}

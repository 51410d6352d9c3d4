//! Reading frames back one behind (`PipelinedReadback`, the viewer's
//! shared-memory window): each push hands back the frame before it, whole
//! and in order, and a flush the last one.

mod common;

use cena_render::{Gpu, Offscreen, PipelinedReadback};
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
    let mut shown = Vec::new();
    for level in [10, 60, 110, 160, 210] {
        draw_grey(&gpu, &target, level);
        let back = ring
            .push(&gpu, target.texture(), |rows, padded| {
                assert_eq!(rows.len(), padded * height as usize);
                levels(width, rows, padded)
            })
            .expect("push");
        assert!(ring.has_pending());
        if let Some(back) = back {
            shown.push(back);
        }
    }
    let last = ring
        .flush(&gpu, |rows, padded| levels(width, rows, padded))
        .expect("flush");
    shown.extend(last);
    assert!(!ring.has_pending());
    assert_eq!(
        ring.flush(&gpu, |_, _| ()).expect("empty flush"),
        None,
        "nothing left to hand back"
    );
    assert_eq!(
        shown,
        vec![vec![10], vec![60], vec![110], vec![160], vec![210]],
        "every frame once, whole (one level each), in the order drawn"
    );
}

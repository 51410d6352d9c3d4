//! Where a frame goes ([`RenderTarget`], the caller's) and the depth and
//! MSAA colour buffers the draw pass keeps for it, remade when the frame
//! size, sample count or format changes.

use crate::pipelines::DEPTH_FORMAT;

/// Where a frame goes: any texture view (a surface's or an offscreen one)
/// with its size and format. The renderer owns depth and MSAA targets.
#[derive(Debug, Clone, Copy)]
pub struct RenderTarget<'a> {
    /// The colour view the frame is drawn into (resolved into, with MSAA).
    pub view: &'a wgpu::TextureView,
    /// The view's width in pixels; it must match the view's texture.
    pub width: u32,
    /// The view's height in pixels; it must match the view's texture. It
    /// also sets how many pixels a mesh covers, which picks its level of
    /// detail.
    pub height: u32,
    /// The view's format; pipelines for a new format are built on first use.
    pub format: wgpu::TextureFormat,
    /// The texture behind `view`, where the caller has it: with
    /// `COPY_DST` usage, an unchanged sky is copied in instead of drawn
    /// again (`skybox.rs`).
    pub texture: Option<&'a wgpu::Texture>,
}

pub(crate) struct Targets {
    pub width: u32,
    pub height: u32,
    pub samples: u32,
    pub format: wgpu::TextureFormat,
    pub depth: wgpu::TextureView,
    /// Present when `samples > 1`; resolved into the frame's view.
    pub msaa: Option<wgpu::TextureView>,
}

impl Targets {
    pub fn matches(&self, w: u32, h: u32, samples: u32, format: wgpu::TextureFormat) -> bool {
        self.width == w && self.height == h && self.samples == samples && self.format == format
    }

    pub fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        samples: u32,
        format: wgpu::TextureFormat,
    ) -> Self {
        let make = |label, format| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: wgpu::Extent3d {
                        width,
                        height,
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&Default::default())
        };
        Self {
            width,
            height,
            samples,
            format,
            depth: make("cena depth", DEPTH_FORMAT),
            msaa: (samples > 1).then(|| make("cena msaa colour", format)),
        }
    }
}

/// The depth attachment of a frame's passes: cleared, never kept.
pub(crate) fn cleared_depth(
    view: &wgpu::TextureView,
) -> wgpu::RenderPassDepthStencilAttachment<'_> {
    wgpu::RenderPassDepthStencilAttachment {
        view,
        depth_ops: Some(wgpu::Operations {
            load: wgpu::LoadOp::Clear(1.0),
            store: wgpu::StoreOp::Discard,
        }),
        stencil_ops: None,
    }
}

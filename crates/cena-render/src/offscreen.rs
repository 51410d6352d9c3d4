//! Rendering without a window: an Rgba8Unorm texture and its readback
//! (rows padded to 256 bytes, as wgpu requires).

use cena_scene::Scene;

use crate::error::RenderError;
use crate::frame::{Frame, FrameStats};
use crate::gpu::Gpu;
use crate::renderer::SceneRenderer;
use crate::targets::RenderTarget;

/// The offscreen colour format: non-sRGB, so values match the OpenGL
/// references, which had no colour conversion.
pub const OFFSCREEN_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// A reusable offscreen target with its readback buffer, for `cena render
/// --frames`, the bench and tests (no reallocation per frame).
pub struct Offscreen {
    /// Width in pixels, 1..=[`Capabilities::max_texture_side`](crate::Capabilities::max_texture_side).
    pub width: u32,
    /// Height in pixels, in the same range as `width`.
    pub height: u32,
    /// The texture's format, one that [`Offscreen::can_read`] accepts.
    pub format: wgpu::TextureFormat,
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    readback: wgpu::Buffer,
    padded_row: u32,
}

impl Offscreen {
    /// A `width`×`height` target in [`OFFSCREEN_FORMAT`], or
    /// [`RenderError::BadSize`] where the adapter cannot hold that size.
    pub fn new(gpu: &Gpu, width: u32, height: u32) -> Result<Self, RenderError> {
        Self::with_format(gpu, width, height, OFFSCREEN_FORMAT)
    }

    /// Whether [`Offscreen::read`] can turn pixels of this format into RGBA8.
    pub fn can_read(format: wgpu::TextureFormat) -> bool {
        use wgpu::TextureFormat as F;
        matches!(
            format,
            F::Rgba8Unorm | F::Rgba8UnormSrgb | F::Bgra8Unorm | F::Bgra8UnormSrgb
        )
    }

    /// A target in another readable format: the viewer's screenshots use the
    /// window's format, so its egui overlay can be drawn into them too.
    pub fn with_format(
        gpu: &Gpu,
        width: u32,
        height: u32,
        format: wgpu::TextureFormat,
    ) -> Result<Self, RenderError> {
        if !Self::can_read(format) {
            return Err(RenderError::Readback(format!(
                "cannot read back pixels of format {format:?}"
            )));
        }
        let max = gpu.caps.max_texture_side;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::BadSize { width, height, max });
        }
        let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("cena offscreen"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let padded_row = crate::readback::padded_row(width);
        let readback = crate::readback::readback_buffer(gpu, padded_row, height, "cena readback");
        Ok(Self {
            width,
            height,
            format,
            texture,
            view,
            readback,
            padded_row,
        })
    }

    /// The target to pass to [`SceneRenderer::render`].
    pub fn target(&self) -> RenderTarget<'_> {
        RenderTarget {
            view: &self.view,
            width: self.width,
            height: self.height,
            format: self.format,
            texture: Some(&self.texture),
        }
    }

    /// The texture itself, for copies of the caller's own
    /// ([`PipelinedReadback`](crate::PipelinedReadback)).
    pub fn texture(&self) -> &wgpu::Texture {
        &self.texture
    }

    /// The texture's view, for drawing more (an overlay) before [`Offscreen::read`].
    pub fn view(&self) -> &wgpu::TextureView {
        &self.view
    }

    /// Renders one frame into the texture (no readback); fails as
    /// [`SceneRenderer::render`] does.
    pub fn render(
        &self,
        gpu: &Gpu,
        renderer: &mut SceneRenderer,
        scene: &Scene,
        frame: &Frame<'_>,
    ) -> Result<FrameStats, RenderError> {
        renderer.render(gpu, &self.target(), scene, frame)
    }

    /// Copies the texture back, waits for it, and hands `f` the mapped
    /// rows (`padded_row` bytes apart, the first `width * 4` of each the
    /// pixels, in the texture's own byte order): for a caller that copies
    /// them somewhere of its own, such as the viewer's shared-memory
    /// window, with no image in between.
    pub fn read_rows<R>(
        &self,
        gpu: &Gpu,
        f: impl FnOnce(&[u8], usize) -> R,
    ) -> Result<R, RenderError> {
        crate::readback::submit_copy(
            gpu,
            &self.texture,
            &self.readback,
            self.padded_row,
            (self.width, self.height),
            "cena readback",
        );
        let slice = self.readback.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        rx.recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let out = {
            let data = slice
                .get_mapped_range()
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            f(&data, self.padded_row as usize)
        };
        self.readback.unmap();
        Ok(out)
    }

    /// Copies the texture back and waits for it: the image as drawn.
    pub fn read(&self, gpu: &Gpu) -> Result<image::RgbaImage, RenderError> {
        let row = (self.width * 4) as usize;
        let mut pixels = self.read_rows(gpu, |data, padded_row| {
            let mut pixels = Vec::with_capacity(row * self.height as usize);
            for line in data.chunks(padded_row) {
                pixels.extend_from_slice(&line[..row]);
            }
            pixels
        })?;
        if matches!(
            self.format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        ) {
            for px in pixels.chunks_exact_mut(4) {
                px.swap(0, 2);
            }
        }
        image::RgbaImage::from_raw(self.width, self.height, pixels)
            .ok_or_else(|| RenderError::Readback("pixel buffer has the wrong size".into()))
    }
}

/// Renders one frame of `scene` at `width`×`height` and reads it back.
pub fn render_to_image(
    gpu: &Gpu,
    renderer: &mut SceneRenderer,
    scene: &Scene,
    (width, height): (u32, u32),
    frame: &Frame<'_>,
) -> Result<image::RgbaImage, RenderError> {
    let target = Offscreen::new(gpu, width, height)?;
    target.render(gpu, renderer, scene, frame)?;
    target.read(gpu)
}

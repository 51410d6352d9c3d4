//! Getting each drawn frame onto the window, one of two ways.
//!
//! - **The wgpu surface** (a swap chain): the usual path, and the only one
//!   that makes sense for a real GPU.
//! - **Shared memory** (`softbuffer`): the frame is drawn into a texture,
//!   read back, and handed to the X server through a MIT-SHM segment. On a
//!   software adapter (lavapipe, llvmpipe) the frame is in system memory
//!   anyway, and the swap chain is the slow way out: under an X server
//!   without DRI3 (Xvfb, many remote and container displays) Mesa's
//!   software WSI cannot use shared memory and writes every frame down the
//!   X socket (`xcb_put_image`, about 4 ms of kernel copying a frame at
//!   1366×768 here, and as long again in the server reading it). Shared
//!   memory costs a copy of the readback instead. docs/performance.md,
//!   "The window's present path", has the measurements.
//!
//! [`PresentMode::Auto`] takes shared memory for a CPU adapter on X11 and
//! the surface otherwise; `--present` overrides it.

use super::shm_worker::{SoftSurface, Worker};
use anyhow::Context as _;
use cena_render::{Gpu, Offscreen, PipelinedReadback, RenderTarget};
use cena_view::surface;
use image::RgbaImage;
use std::num::NonZeroU32;
use std::sync::Arc;
use std::time::Duration;
use winit::raw_window_handle::{HasDisplayHandle as _, RawDisplayHandle};
use winit::window::Window;

/// How the viewer presents its frames (`cena view --present`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum PresentMode {
    /// Shared memory for a software adapter on X11, the surface otherwise.
    #[default]
    Auto,
    /// Always the wgpu surface (swap chain).
    Surface,
    /// Always shared memory: draw offscreen, copy the pixels to the window.
    SharedMemory,
}

impl PresentMode {
    /// Whether to present through shared memory, given the adapter and the
    /// window system.
    pub fn shared_memory(
        self,
        adapter: wgpu::DeviceType,
        display: Option<RawDisplayHandle>,
    ) -> bool {
        match self {
            PresentMode::Surface => false,
            PresentMode::SharedMemory => true,
            PresentMode::Auto => {
                adapter == wgpu::DeviceType::Cpu
                    && matches!(
                        display,
                        Some(RawDisplayHandle::Xlib(_) | RawDisplayHandle::Xcb(_))
                    )
            }
        }
    }
}

/// The window's way out for frames (see the module's comment).
pub(super) enum Presenter {
    Surface {
        surface: wgpu::Surface<'static>,
        config: wgpu::SurfaceConfiguration,
    },
    Shared(Box<Shared>),
}

/// The shared-memory path: an offscreen target, its readback, and the
/// thread that copies frames into softbuffer's segment.
pub(super) struct Shared {
    target: Offscreen,
    /// Frames read back one behind: the window shows frame N−1 while the
    /// adapter draws frame N (one frame of latency, ~10 ms here).
    readback: PipelinedReadback,
    /// Copies each frame into the window and presents it, off the main
    /// thread (`shm_worker.rs`); it owns softbuffer's surface.
    worker: Worker,
    /// Whether presents are paced (vsync without a swap chain).
    paced: bool,
}

/// One frame being drawn: where to draw it, then [`Presenter::finish`].
pub(super) enum Frame {
    Surface(wgpu::SurfaceTexture, wgpu::TextureView),
    Shared,
}

/// What [`Presenter::begin`] found.
pub(super) enum Begin {
    Draw(Frame),
    /// Nothing to draw into this time.
    Skip,
    /// The surface must be configured again at the window's size first.
    Reconfigure,
}

/// The format both paths draw in where they choose: what X11's 24-bit
/// visuals hold in a little-endian u32 (`0x00RRGGBB` once alpha is
/// dropped), so a shared-memory frame is copied without a swizzle.
const SHARED_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Bgra8Unorm;

impl Presenter {
    /// The shared-memory presenter for `window` at its size, pacing to its
    /// monitor's refresh rate when `vsync` is asked for.
    pub fn shared(gpu: &Gpu, window: &Arc<Window>, vsync: bool) -> anyhow::Result<Self> {
        let size = window.inner_size();
        let target =
            Offscreen::with_format(gpu, size.width.max(1), size.height.max(1), SHARED_FORMAT)
                .context("cannot make the window's offscreen target")?;
        let (context, surface) = softbuffer_surface(window, (target.width, target.height))
            .map_err(|e| anyhow::anyhow!("cannot present through shared memory: {e}"))?;
        let refresh_mhz = window
            .current_monitor()
            .and_then(|m| m.refresh_rate_millihertz())
            .unwrap_or(60_000);
        let pace = vsync.then(|| Duration::from_secs_f64(1000.0 / f64::from(refresh_mhz.max(1))));
        let readback = PipelinedReadback::new(gpu, target.width, target.height);
        let worker = Worker::start(context, surface, window.clone(), gpu.device.clone(), pace)?;
        Ok(Presenter::Shared(Box::new(Shared {
            target,
            readback,
            worker,
            paced: pace.is_some(),
        })))
    }

    /// The surface presenter, already configured.
    pub fn surface(
        gpu: &Gpu,
        surface: wgpu::Surface<'static>,
        config: wgpu::SurfaceConfiguration,
    ) -> Self {
        surface.configure(&gpu.device, &config);
        Presenter::Surface { surface, config }
    }

    /// The format frames are drawn in (the renderer and egui need it).
    pub fn format(&self) -> wgpu::TextureFormat {
        match self {
            Presenter::Surface { config, .. } => config.format,
            Presenter::Shared(s) => s.target.format,
        }
    }

    /// The drawing's size in pixels.
    pub fn size(&self) -> (u32, u32) {
        match self {
            Presenter::Surface { config, .. } => (config.width, config.height),
            Presenter::Shared(s) => (s.target.width, s.target.height),
        }
    }

    /// A line for the log: which path, in which format.
    pub fn describe(&self) -> String {
        match self {
            Presenter::Surface { config, .. } => format!(
                "window surface {:?}, {:?}",
                config.format, config.present_mode
            ),
            Presenter::Shared(s) => format!(
                "window through shared memory (offscreen {:?}{})",
                s.target.format,
                if s.paced { ", paced" } else { "" }
            ),
        }
    }

    /// The window is now `width` × `height` (zero sides are ignored).
    pub fn resize(&mut self, gpu: &Gpu, width: u32, height: u32) -> anyhow::Result<()> {
        if width == 0 || height == 0 {
            return Ok(());
        }
        match self {
            Presenter::Surface { surface, config } => {
                config.width = width;
                config.height = height;
                surface.configure(&gpu.device, config);
            }
            Presenter::Shared(s) => {
                if (s.target.width, s.target.height) != (width, height) {
                    // The frame in flight is of the old size: shown first.
                    s.flush()?;
                    s.target = Offscreen::with_format(gpu, width, height, SHARED_FORMAT)
                        .context("cannot resize the window's offscreen target")?;
                    s.readback = PipelinedReadback::new(gpu, width, height);
                    if let (Some(w), Some(h)) = (NonZeroU32::new(width), NonZeroU32::new(height)) {
                        s.worker.resize(w, h)?;
                    }
                }
            }
        }
        Ok(())
    }

    /// Where the next frame goes.
    pub fn begin(&self) -> anyhow::Result<Begin> {
        let Presenter::Surface { surface, .. } = self else {
            return Ok(Begin::Draw(Frame::Shared));
        };
        Ok(match surface::next_texture(surface) {
            surface::Next::Draw(t) => {
                let view = t.texture.create_view(&Default::default());
                Begin::Draw(Frame::Surface(t, view))
            }
            surface::Next::Skip => Begin::Skip,
            surface::Next::Reconfigure => Begin::Reconfigure,
            surface::Next::Invalid => {
                anyhow::bail!("the window surface reported a validation error")
            }
        })
    }

    /// The target over `frame`, for the renderer and egui.
    pub fn target<'a>(&'a self, frame: &'a Frame) -> RenderTarget<'a> {
        match (self, frame) {
            (Presenter::Surface { config, .. }, Frame::Surface(t, view)) => RenderTarget {
                view,
                width: config.width,
                height: config.height,
                format: config.format,
                texture: Some(&t.texture),
            },
            (Presenter::Shared(s), _) => s.target.target(),
            (Presenter::Surface { .. }, Frame::Shared) => {
                unreachable!("a surface presenter only begins surface frames")
            }
        }
    }

    /// Shows the drawn `frame` in `window`.
    pub fn finish(&mut self, gpu: &Gpu, window: &Window, frame: Frame) -> anyhow::Result<()> {
        match (self, frame) {
            (Presenter::Surface { .. }, Frame::Surface(texture, view)) => {
                drop(view);
                window.pre_present_notify();
                gpu.queue.present(texture);
                Ok(())
            }
            (Presenter::Shared(s), _) => s.push(gpu),
            (Presenter::Surface { .. }, Frame::Shared) => Ok(()),
        }
    }

    /// Shows the last frame drawn, if it is still on its way (the
    /// shared-memory path runs a frame behind): at the end of a run, so the
    /// window ends on the last frame.
    pub fn flush(&mut self) -> anyhow::Result<()> {
        match self {
            Presenter::Shared(s) => s.flush(),
            Presenter::Surface { .. } => Ok(()),
        }
    }
}

impl Shared {
    /// Queues the frame just drawn for reading back and hands the one
    /// before it to the worker.
    fn push(&mut self, gpu: &Gpu) -> anyhow::Result<()> {
        match self.readback.push(gpu, self.target.texture()) {
            Some(ticket) => self.worker.show(ticket, self.target.width as usize),
            None => Ok(()),
        }
    }

    /// Shows the frame still queued and waits until the window has it.
    fn flush(&mut self) -> anyhow::Result<()> {
        if let Some(ticket) = self.readback.flush() {
            self.worker.show(ticket, self.target.width as usize)?;
        }
        self.worker.sync()
    }
}

/// What the display shows in `window` now, read back from the window
/// system (X11's GetImage, through softbuffer): the frame as presented,
/// not drawn again, so either present path can be checked
/// (`cena view --window-shot`).
pub(super) fn shown(presenter: &mut Presenter, window: &Arc<Window>) -> anyhow::Result<RgbaImage> {
    let (width, height) = presenter.size();
    let words = match presenter {
        Presenter::Shared(s) => {
            s.flush()?;
            s.worker.fetch()?
        }
        Presenter::Surface { .. } => softbuffer_surface(window, (width, height))
            .and_then(|(_context, mut surface)| surface.fetch())
            .map_err(|e| anyhow::anyhow!("cannot read the window back: {e}"))?,
    };
    xrgb_image(&words, width, height)
}

/// softbuffer's connection and surface for `window`, sized `width` ×
/// `height` (a zero side taken as 1).
fn softbuffer_surface(
    window: &Arc<Window>,
    (width, height): (u32, u32),
) -> Result<(softbuffer::Context<Arc<Window>>, SoftSurface), softbuffer::SoftBufferError> {
    let context = softbuffer::Context::new(window.clone())?;
    let mut surface = softbuffer::Surface::new(&context, window.clone())?;
    let side = |n: u32| NonZeroU32::new(n).unwrap_or(NonZeroU32::MIN);
    surface.resize(side(width), side(height))?;
    Ok((context, surface))
}

/// softbuffer's `0x00RRGGBB` words as an opaque RGBA image.
fn xrgb_image(words: &[u32], width: u32, height: u32) -> anyhow::Result<RgbaImage> {
    let pixels = words
        .iter()
        .flat_map(|w| {
            let [b, g, r, _] = w.to_le_bytes();
            [r, g, b, 255]
        })
        .collect();
    RgbaImage::from_raw(width, height, pixels).ok_or_else(|| {
        anyhow::anyhow!(
            "the window system returned {} pixels for a {width}×{height} window",
            words.len()
        )
    })
}

/// Copies `width`-pixel rows of BGRA8 bytes, `padded_row` bytes apart in
/// `rows`, into `dst` as softbuffer's `0x00RRGGBB` words (alpha cleared, as
/// softbuffer asks); `dst` holds whole rows, as many as fit.
pub(super) fn copy_bgra_rows(rows: &[u8], padded_row: usize, width: usize, dst: &mut [u32]) {
    if width == 0 {
        return;
    }
    for (line, out) in rows.chunks(padded_row).zip(dst.chunks_exact_mut(width)) {
        let line = &line[..width * 4];
        // Mapped buffers are word-aligned, so a row is normally one cast
        // and a masked copy the compiler vectorises; bytes otherwise.
        match bytemuck::try_cast_slice::<u8, u32>(line) {
            Ok(words) => {
                for (o, w) in out.iter_mut().zip(words) {
                    *o = u32::from_le(*w) & 0x00FF_FFFF;
                }
            }
            Err(_) => {
                for (px, o) in line.chunks_exact(4).zip(out.iter_mut()) {
                    *o = u32::from_le_bytes([px[0], px[1], px[2], px[3]]) & 0x00FF_FFFF;
                }
            }
        }
    }
}

/// The window's display handle, for [`PresentMode::shared_memory`].
pub(super) fn display_of(window: &Window) -> Option<RawDisplayHandle> {
    window.display_handle().ok().map(|h| h.as_raw())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bgra_rows_become_xrgb_words_without_padding() {
        // Two rows of two pixels, each row padded to 12 bytes.
        let rows = [
            1, 2, 3, 255, 4, 5, 6, 255, 9, 9, 9, 9, //
            7, 8, 9, 128, 10, 11, 12, 0, 9, 9, 9, 9,
        ];
        let want = [0x0003_0201, 0x0006_0504, 0x0009_0807, 0x000C_0B0A];
        let mut dst = [0xFFFF_FFFF_u32; 4];
        copy_bgra_rows(&rows, 12, 2, &mut dst);
        assert_eq!(dst, want);
        // The same bytes one place off word alignment take the byte path.
        let mut shifted = vec![0u8; rows.len() + 1];
        shifted[1..].copy_from_slice(&rows);
        let mut dst = [0xFFFF_FFFF_u32; 4];
        copy_bgra_rows(&shifted[1..], 12, 2, &mut dst);
        assert_eq!(dst, want);
    }

    #[test]
    fn fetched_words_become_opaque_rgba_and_a_short_reply_is_an_error() {
        let img = xrgb_image(&[0x0003_0201, 0xFF06_0504], 2, 1).unwrap();
        assert_eq!(img.as_raw(), &[3, 2, 1, 255, 6, 5, 4, 255]);
        let e = xrgb_image(&[0; 3], 2, 2).unwrap_err().to_string();
        assert!(e.contains("3 pixels for a 2×2 window"), "{e}");
    }

    #[test]
    fn auto_takes_shared_memory_only_for_a_cpu_on_x11() {
        use winit::raw_window_handle::{WaylandDisplayHandle, XlibDisplayHandle};
        let x11 = Some(RawDisplayHandle::Xlib(XlibDisplayHandle::new(None, 0)));
        let wayland = Some(RawDisplayHandle::Wayland(WaylandDisplayHandle::new(
            std::ptr::NonNull::dangling(),
        )));
        let cpu = wgpu::DeviceType::Cpu;
        let gpu = wgpu::DeviceType::DiscreteGpu;
        assert!(PresentMode::Auto.shared_memory(cpu, x11));
        assert!(!PresentMode::Auto.shared_memory(gpu, x11));
        assert!(!PresentMode::Auto.shared_memory(cpu, wayland));
        assert!(!PresentMode::Auto.shared_memory(cpu, None));
        assert!(!PresentMode::Surface.shared_memory(cpu, x11));
        assert!(PresentMode::SharedMemory.shared_memory(gpu, None));
    }
}

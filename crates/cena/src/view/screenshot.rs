//! Screenshots: the frame is drawn a second time into a texture we can read
//! (GL surfaces cannot be read back), in the window's own format so the
//! egui overlay can be drawn into it with the same egui renderer.

use anyhow::Context as _;
use cena_render::{Gpu, RenderTarget};
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

/// An offscreen colour target plus its readback buffer.
pub struct Capture {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    buffer: wgpu::Buffer,
    pub width: u32,
    pub height: u32,
    pub format: wgpu::TextureFormat,
    padded_row: u32,
}

/// Whether [`Capture`] can turn this format into RGBA8 pixels.
pub fn readable(format: wgpu::TextureFormat) -> bool {
    use wgpu::TextureFormat as F;
    matches!(
        format,
        F::Rgba8Unorm | F::Rgba8UnormSrgb | F::Bgra8Unorm | F::Bgra8UnormSrgb
    )
}

impl Capture {
    pub fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        format: wgpu::TextureFormat,
    ) -> Self {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("cena screenshot"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded_row = (width * 4).div_ceil(align) * align;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("cena screenshot readback"),
            size: padded_row as u64 * height as u64,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self {
            texture,
            view,
            buffer,
            width,
            height,
            format,
            padded_row,
        }
    }

    pub fn target(&self) -> RenderTarget<'_> {
        RenderTarget {
            view: &self.view,
            width: self.width,
            height: self.height,
            format: self.format,
        }
    }

    pub fn view(&self) -> &wgpu::TextureView {
        &self.view
    }

    /// Waits for the GPU and returns the pixels as RGBA.
    pub fn read(&self, gpu: &Gpu) -> anyhow::Result<image::RgbaImage> {
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        encoder.copy_texture_to_buffer(
            self.texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(self.height),
                },
            },
            self.texture.size(),
        );
        gpu.queue.submit([encoder.finish()]);
        let slice = self.buffer.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| anyhow::anyhow!("screenshot readback: {e}"))?;
        rx.recv()
            .context("screenshot readback was dropped")?
            .map_err(|e| anyhow::anyhow!("screenshot readback: {e}"))?;
        let row = (self.width * 4) as usize;
        let mut pixels = Vec::with_capacity(row * self.height as usize);
        {
            let data = slice
                .get_mapped_range()
                .map_err(|e| anyhow::anyhow!("screenshot readback: {e:?}"))?;
            for y in 0..self.height as usize {
                let start = y * self.padded_row as usize;
                pixels.extend_from_slice(&data[start..start + row]);
            }
        }
        self.buffer.unmap();
        if matches!(
            self.format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        ) {
            for px in pixels.chunks_exact_mut(4) {
                px.swap(0, 2);
            }
        }
        image::RgbaImage::from_raw(self.width, self.height, pixels)
            .context("screenshot pixel buffer has the wrong size")
    }
}

/// `<scene>-YYYYMMDD-HHMMSS-mmm.png` (UTC) beside the scene file, with a
/// counter added if that name is taken.
pub fn timestamped_path(scene: &Path, now: SystemTime) -> PathBuf {
    let stem = scene
        .file_stem()
        .map_or_else(|| "scene".to_string(), |s| s.to_string_lossy().into_owned());
    let dir = scene.parent().unwrap_or(Path::new(""));
    let stamp = utc_stamp(now);
    let mut path = dir.join(format!("{stem}-{stamp}.png"));
    let mut n = 2;
    while path.exists() {
        path = dir.join(format!("{stem}-{stamp}-{n}.png"));
        n += 1;
    }
    path
}

/// `YYYYMMDD-HHMMSS-mmm` in UTC, from days since 1970 by the usual
/// civil-calendar arithmetic (no time-zone database needed).
fn utc_stamp(now: SystemTime) -> String {
    let d = now.duration_since(UNIX_EPOCH).unwrap_or_default();
    let secs = d.as_secs();
    let (days, rem) = ((secs / 86_400) as i64, secs % 86_400);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}{month:02}{day:02}-{:02}{:02}{:02}-{:03}",
        rem / 3600,
        rem / 60 % 60,
        rem % 60,
        d.subsec_millis()
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn stamps_known_dates() {
        let at = |s: u64, ms: u64| UNIX_EPOCH + Duration::from_millis(s * 1000 + ms);
        assert_eq!(utc_stamp(at(0, 0)), "19700101-000000-000");
        // 2000-02-29 12:34:56 UTC, a leap day.
        assert_eq!(utc_stamp(at(951_827_696, 7)), "20000229-123456-007");
        // 2026-12-13 11:09:31 UTC.
        assert_eq!(utc_stamp(at(1_797_160_171, 250)), "20261213-110931-250");
    }

    #[test]
    fn names_sit_beside_the_scene_and_never_overwrite() {
        let dir = tempfile::tempdir().unwrap();
        let scene = dir.path().join("solar.xml");
        let now = UNIX_EPOCH + Duration::from_secs(60);
        let first = timestamped_path(&scene, now);
        assert_eq!(first, dir.path().join("solar-19700101-000100-000.png"));
        let img = image::RgbaImage::from_pixel(2, 2, image::Rgba([1, 2, 3, 255]));
        crate::render_cmd::write_png_atomic(&img, &first).unwrap();
        let second = timestamped_path(&scene, now);
        assert_ne!(first, second);
        let back = image::open(&first).unwrap().to_rgba8();
        assert_eq!(back, img);
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1, "no temporary file left behind");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt as _;
            let mode = std::fs::metadata(&first).unwrap().permissions().mode();
            assert_eq!(mode & 0o777, 0o644, "screenshots are readable by others");
        }
    }
}

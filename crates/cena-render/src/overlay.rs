//! Line geometry for the axes and the animation paths.

use cena_scene::{Curve, Scene, TextureId};
use glam::{Mat4, Vec3};

use crate::frame::Frame;
use crate::gpu::Gpu;
use crate::gpu_types::{InstanceRaw, LineVertex};

/// The frame's overlay on the GPU: its two instances (slot 0 identity for
/// the axes and curves, slot 1 the skybox's matrix) and the axes and curve
/// lines, with the buffer that holds them (it only ever grows).
pub(crate) struct Overlay {
    instances: wgpu::Buffer,
    line_buf: wgpu::Buffer,
    line_capacity: usize,
    lines: Vec<LineVertex>,
}

impl Overlay {
    pub fn new(device: &wgpu::Device) -> Self {
        let instances = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("cena instances"),
            size: 2 * std::mem::size_of::<InstanceRaw>() as u64,
            usage: wgpu::BufferUsages::VERTEX
                | wgpu::BufferUsages::STORAGE
                | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self {
            instances,
            line_buf: line_buffer(device, 64),
            line_capacity: 64,
            lines: Vec::new(),
        }
    }

    /// The two overlay instances (identity, `sky`), as a vertex buffer.
    pub fn instances(&self) -> &wgpu::Buffer {
        &self.instances
    }

    /// Writes the two overlay instances and this frame's axes and curve lines.
    pub fn write(&mut self, gpu: &Gpu, scene: &Scene, frame: &Frame<'_>, sky: Mat4) {
        let raws = [InstanceRaw::plain(Mat4::IDENTITY), InstanceRaw::plain(sky)];
        gpu.queue
            .write_buffer(&self.instances, 0, bytemuck::cast_slice(&raws));
        self.lines.clear();
        if frame.options.axes {
            axes(&mut self.lines);
        }
        if frame.options.curves {
            curves(&scene.curves(frame.time), &mut self.lines);
        }
        let n = self.lines.len();
        if n > self.line_capacity {
            self.line_capacity = n.next_power_of_two();
            self.line_buf = line_buffer(&gpu.device, self.line_capacity);
        }
        if !self.lines.is_empty() {
            gpu.queue
                .write_buffer(&self.line_buf, 0, bytemuck::cast_slice(&self.lines));
        }
    }

    /// Draws the lines written last (with the lines pipeline and texture
    /// already set); returns the draw calls.
    pub fn draw_lines(&self, pass: &mut wgpu::RenderPass<'static>) -> u32 {
        if self.lines.is_empty() {
            return 0;
        }
        pass.set_vertex_buffer(0, self.line_buf.slice(..));
        pass.set_vertex_buffer(1, self.instances.slice(..));
        pass.draw(0..self.lines.len() as u32, 0..1);
        1
    }
}

fn line_buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("cena overlay lines"),
        size: (std::mem::size_of::<LineVertex>() * capacity.max(1)) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Half-length of each axis line: long enough to cross any course scene,
/// and clipped by the far plane anyway.
pub(crate) const AXIS_LENGTH: f32 = 1000.0;

/// `LineVertex::offset.w` of the axes: lines.wgsl multiplies their colour
/// by the bound texture sampled at texture coordinate (0, 0).
const TINTED: f32 = -1.0;

/// X red, Y green, Z blue, through the origin in both directions, as the
/// course references draw them: tinted by the texture of the scene's last
/// model ([`axes_texture`]), as the course engine left it bound.
pub(crate) fn axes(out: &mut Vec<LineVertex>) {
    let axes = [
        (Vec3::X, [1.0, 0.0, 0.0, 1.0]),
        (Vec3::Y, [0.0, 1.0, 0.0, 1.0]),
        (Vec3::Z, [0.0, 0.0, 1.0, 1.0]),
    ];
    for (dir, color) in axes {
        for end in [-dir, dir] {
            let mut v = LineVertex::at(end * AXIS_LENGTH, color);
            v.offset[3] = TINTED;
            out.push(v);
        }
    }
}

/// The texture the axes are drawn with: that of the last model in document
/// order (the last one the course engine drew), or none. The course engine
/// drew its lines with the last model's texture still bound and texturing
/// on, at the current texture coordinate (0, 0): test 4_6's axes are the
/// pure colours times the mean of `box.jpg`'s four corner texels (see
/// docs/rendering.md).
pub(crate) fn axes_texture(scene: &Scene) -> Option<TextureId> {
    let mut last = None;
    let mut stack: Vec<_> = scene.roots.iter().rev().copied().collect();
    while let Some(id) = stack.pop() {
        let Some(node) = scene.nodes.get(id.0 as usize) else {
            continue;
        };
        if let Some(m) = node.models.last() {
            last = Some(m.texture);
        }
        stack.extend(node.children.iter().rev());
    }
    last.flatten()
}

/// Each curve as a closed loop of segments, in world space.
pub(crate) fn curves(curves: &[Curve], out: &mut Vec<LineVertex>) {
    let color = [1.0, 1.0, 1.0, 1.0];
    for c in curves {
        let n = c.points.len();
        if n < 2 {
            continue;
        }
        for i in 0..n {
            let a = c.parent_world.transform_point3(c.points[i]);
            let b = c.parent_world.transform_point3(c.points[(i + 1) % n]);
            out.push(LineVertex::at(a, color));
            out.push(LineVertex::at(b, color));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scene whose last model is a plane far behind the camera, textured
    /// with `corners` (the four corner texels; the rest of the image white)
    /// or untextured.
    fn scene_with_last_texture(dir: &std::path::Path, corners: Option<[u8; 3]>) -> Scene {
        cena_mesh::write_model(&dir.join("p.3d"), &cena_mesh::primitives::plane(1.0, 1))
            .expect("model written");
        let texture = match corners {
            Some(c) => {
                let img = image::RgbImage::from_fn(8, 8, |x, y| {
                    let corner = (x == 0 || x == 7) && (y == 0 || y == 7);
                    image::Rgb(if corner { c } else { [255; 3] })
                });
                img.save(dir.join("t.png")).expect("texture written");
                r#"<texture file="t.png"/>"#
            }
            None => "",
        };
        let xml = format!(
            r#"<world><camera><position x="3" y="2" z="4"/><lookAt x="0" y="0" z="0"/></camera>
            <group><transform><translate x="-300" y="-200" z="-400"/></transform>
            <models><model file="p.3d">{texture}</model></models></group></world>"#
        );
        let path = dir.join("s.xml");
        std::fs::write(&path, xml).expect("scene written");
        cena_scene::load(&path).expect("scene loads")
    }

    fn count(img: &image::RgbaImage, c: [u8; 3]) -> usize {
        img.pixels().filter(|p| p.0[..3] == c).count()
    }

    /// The axes take the last model's texture as the course engine left it
    /// bound: their colour times the mean of its corner texels; without a
    /// texture they are the pure colours.
    #[test]
    fn axes_are_tinted_by_the_last_models_texture() {
        let Ok(gpu) = crate::Gpu::headless() else {
            eprintln!("skipping: no GPU adapter");
            return;
        };
        let dir = tempfile::tempdir().expect("temp dir");
        for (corners, want) in [
            (Some([200, 100, 40]), [[200, 0, 0], [0, 100, 0], [0, 0, 40]]),
            (None, [[255, 0, 0], [0, 255, 0], [0, 0, 255]]),
        ] {
            let scene = scene_with_last_texture(dir.path(), corners);
            assert_eq!(axes_texture(&scene).is_some(), corners.is_some());
            let options = crate::RenderOptions {
                axes: true,
                msaa: 1,
                ..crate::RenderOptions::default()
            };
            let mut r = crate::SceneRenderer::new(
                &gpu,
                &scene,
                crate::OFFSCREEN_FORMAT,
                &crate::LoadSettings::default(),
            )
            .expect("renderer");
            let frame = crate::Frame::from_scene_camera(&scene.camera, 1.0, 0.0, options);
            let img =
                crate::render_to_image(&gpu, &mut r, &scene, (128, 128), &frame).expect("render");
            for c in want {
                assert!(count(&img, c) > 40, "{corners:?}: axis {c:?} missing");
            }
        }
    }
}

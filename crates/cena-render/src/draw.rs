//! One frame: evaluate, cull and group instances, upload, encode, submit.

use std::time::Instant;

use cena_scene::{Instance, Scene};
use glam::{Mat4, Vec3, Vec4};

use crate::frame::{Frame, FrameStats, Shading};
use crate::gpu::Gpu;
use crate::gpu_types::{Globals, InstanceRaw};
use crate::pipelines::{PipelineKey, PipelineKind};
use crate::renderer::{Group, RenderTarget, SceneRenderer, world_sphere};
use crate::targets::Targets;

impl SceneRenderer {
    /// Draws `scene` at `frame.time` into `target`: evaluates the scene
    /// graph, culls, and draws one call per mesh+texture group.
    pub fn render(
        &mut self,
        gpu: &Gpu,
        target: &RenderTarget<'_>,
        scene: &Scene,
        frame: &Frame<'_>,
    ) -> FrameStats {
        let mut instances = std::mem::take(&mut self.instances);
        scene.world_transforms_into(frame.time, &mut instances);
        let stats = self.render_instances(gpu, target, scene, &instances, frame);
        self.instances = instances;
        stats
    }

    /// Like [`SceneRenderer::render`] with instances the caller evaluated
    /// (the viewer's follow camera, benchmarks of the GPU side alone).
    pub fn render_instances(
        &mut self,
        gpu: &Gpu,
        target: &RenderTarget<'_>,
        scene: &Scene,
        instances: &[Instance],
        frame: &Frame<'_>,
    ) -> FrameStats {
        let start = Instant::now();
        let mut stats = self.prepare(gpu, scene, instances, frame);
        let prepared = Instant::now();
        stats.cpu_prepare = prepared - start;
        self.encode(gpu, target, scene, frame, &mut stats);
        stats.cpu_encode = prepared.elapsed();
        stats
    }

    /// Culls and groups instances, writes the instance, light, globals and
    /// overlay buffers.
    fn prepare(
        &mut self,
        gpu: &Gpu,
        scene: &Scene,
        instances: &[Instance],
        frame: &Frame<'_>,
    ) -> FrameStats {
        let mut stats = FrameStats::default();
        let view_proj = frame.view_proj();
        let planes = frustum_planes(&view_proj);
        for g in &mut self.groups {
            g.raws.clear();
        }
        let mut last: Option<((cena_scene::MeshId, Option<cena_scene::TextureId>), usize)> = None;
        for inst in instances {
            let Some(bounds) = self.mesh_bounds(inst.mesh) else {
                continue;
            };
            if frame.options.culling {
                let (c, r) = world_sphere(&inst.world, bounds.center, bounds.radius);
                if !sphere_visible(&planes, c, r) {
                    stats.instances_culled += 1;
                    stats.triangles_culled += bounds.triangles as u64;
                    continue;
                }
            }
            let key = (inst.mesh, inst.texture);
            let gi = match last {
                Some((k, i)) if k == key => i,
                _ => {
                    let groups = &mut self.groups;
                    let i = *self.group_index.entry(key).or_insert_with(|| {
                        groups.push(Group {
                            mesh: key.0,
                            texture: key.1,
                            raws: Vec::new(),
                            range: 0..0,
                        });
                        groups.len() - 1
                    });
                    last = Some((key, i));
                    i
                }
            };
            self.groups[gi]
                .raws
                .push(InstanceRaw::new(inst.world, inst.normal, &inst.material));
            stats.instances_drawn += 1;
            stats.triangles += bounds.triangles as u64;
        }
        self.staging.clear();
        for g in &mut self.groups {
            let start = self.staging.len() as u32;
            self.staging.extend_from_slice(&g.raws);
            g.range = start..self.staging.len() as u32;
        }
        self.ensure_instance_capacity(&gpu.device, self.staging.len());
        if !self.staging.is_empty() {
            gpu.queue
                .write_buffer(&self.instance_buf, 0, bytemuck::cast_slice(&self.staging));
        }
        stats.lights = self.write_lights(gpu, scene, frame);
        self.write_globals(gpu, frame, stats.lights);
        self.write_overlay(gpu, scene, frame);
        stats
    }

    fn write_lights(&mut self, gpu: &Gpu, scene: &Scene, frame: &Frame<'_>) -> u32 {
        let lights = frame.lights.unwrap_or(&scene.lights);
        let mut scratch = std::mem::take(&mut self.light_scratch);
        let dropped = crate::lights::pack(lights, frame.view, self.max_lights, &mut scratch);
        if dropped > 0 && !self.warned_light_cap {
            self.warned_light_cap = true;
            tracing::warn!(
                "{}: {} lights, but this adapter takes at most {}; the {dropped} dimmest are left out",
                scene.source.display(),
                lights.len(),
                self.max_lights
            );
        }
        self.ensure_light_capacity(&gpu.device, scratch.len());
        if !scratch.is_empty() {
            gpu.queue
                .write_buffer(&self.lights_buf, 0, bytemuck::cast_slice(&scratch));
        }
        let n = scratch.len() as u32;
        self.light_scratch = scratch;
        n
    }

    fn write_globals(&self, gpu: &Gpu, frame: &Frame<'_>, light_count: u32) {
        let mut rot = frame.view;
        rot.w_axis = Vec4::W;
        let o = &frame.options;
        let globals = Globals {
            view: frame.view.to_cols_array_2d(),
            view_proj: frame.view_proj().to_cols_array_2d(),
            sky_inv: (frame.proj * rot).inverse().to_cols_array_2d(),
            global_ambient: o.global_ambient.extend(1.0).to_array(),
            flags: [light_count, o.lighting as u32, 0, 0],
        };
        gpu.queue
            .write_buffer(&self.globals_buf, 0, bytemuck::bytes_of(&globals));
    }

    /// The two overlay instances (identity, skybox) and the axes and curve lines.
    fn write_overlay(&mut self, gpu: &Gpu, scene: &Scene, frame: &Frame<'_>) {
        let sky = self.skybox_matrix(scene, frame);
        let raws = [InstanceRaw::plain(Mat4::IDENTITY), InstanceRaw::plain(sky)];
        gpu.queue
            .write_buffer(&self.overlay_instances, 0, bytemuck::cast_slice(&raws));
        let mut lines = std::mem::take(&mut self.line_scratch);
        lines.clear();
        if frame.options.axes {
            crate::overlay::axes(&mut lines);
        }
        if frame.options.curves {
            crate::overlay::curves(&scene.curves(frame.time), &mut lines);
        }
        self.ensure_line_capacity(&gpu.device, lines.len());
        if !lines.is_empty() {
            gpu.queue
                .write_buffer(&self.line_buf, 0, bytemuck::cast_slice(&lines));
        }
        self.line_scratch = lines;
    }

    fn encode(
        &mut self,
        gpu: &Gpu,
        target: &RenderTarget<'_>,
        scene: &Scene,
        frame: &Frame<'_>,
        stats: &mut FrameStats,
    ) {
        let o = frame.options;
        let samples = if o.msaa > 1 && gpu.supports_msaa(target.format, o.msaa) {
            o.msaa
        } else {
            1
        };
        let (w, h) = (target.width.max(1), target.height.max(1));
        if !self
            .targets
            .as_ref()
            .is_some_and(|t| t.matches(w, h, samples, target.format))
        {
            self.targets = Some(Targets::new(&gpu.device, w, h, samples, target.format));
        }
        let key = |kind| PipelineKey {
            kind,
            format: target.format,
            samples,
            backface: o.backface,
        };
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("cena frame"),
            });
        {
            let targets = self.targets.as_ref().expect("made above");
            let (view, resolve) = match &targets.msaa {
                Some(m) => (m, Some(target.view)),
                None => (target.view, None),
            };
            let [r, g, b, a] = o.background.map(f64::from);
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("cena scene"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view,
                        depth_slice: None,
                        resolve_target: resolve,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                        view: &targets.depth,
                        depth_ops: Some(wgpu::Operations {
                            load: wgpu::LoadOp::Clear(1.0),
                            store: wgpu::StoreOp::Discard,
                        }),
                        stencil_ops: None,
                    }),
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                })
                .forget_lifetime();
            pass.set_bind_group(0, &self.globals_bg, &[]);
            if o.skybox {
                stats.overlay_draw_calls += self.draw_skybox(gpu, &mut pass, scene, &key);
            }
            stats.draw_calls += self.draw_models(gpu, &mut pass, frame, &key);
            stats.overlay_draw_calls += self.draw_overlays(gpu, &mut pass, frame, &key);
        }
        gpu.queue.submit([encoder.finish()]);
    }

    fn draw_models(
        &mut self,
        gpu: &Gpu,
        pass: &mut wgpu::RenderPass<'static>,
        frame: &Frame<'_>,
        key: &dyn Fn(PipelineKind) -> PipelineKey,
    ) -> u32 {
        let wire = frame.options.wireframe;
        let bary = wire && !gpu.caps.polygon_mode_line;
        let mut calls = 0;
        for gi in 0..self.groups.len() {
            let (mesh_id, texture, range) = {
                let g = &self.groups[gi];
                (g.mesh, g.texture, g.range.clone())
            };
            if range.is_empty() {
                continue;
            }
            let bind = self
                .texture_bind_group(texture, frame.options.mipmaps)
                .clone();
            let instances = self.instance_buf.clone();
            let Some(mesh) = self.mesh_mut(mesh_id) else {
                continue;
            };
            let strip = mesh.strip;
            if mesh.index_count == 0 {
                continue;
            }
            if bary {
                let (buf, n) = mesh.wire_buffer(&gpu.device);
                let buf = buf.clone();
                let p = self.pipelines.get(&gpu.device, key(PipelineKind::WireBary));
                pass.set_pipeline(&p);
                pass.set_bind_group(1, &bind, &[]);
                pass.set_vertex_buffer(0, buf.slice(..));
                pass.set_vertex_buffer(1, instances.slice(..));
                pass.draw(0..n, range);
            } else {
                let (vb, ib, count) = (
                    mesh.vertices.clone(),
                    mesh.indices.clone(),
                    mesh.index_count,
                );
                let kind = match (wire, frame.options.shading) {
                    (true, _) => PipelineKind::WireLine { strip },
                    (false, Shading::Gouraud) => PipelineKind::Gouraud { strip },
                    (false, Shading::Phong) => PipelineKind::Phong { strip },
                };
                let p = self.pipelines.get(&gpu.device, key(kind));
                pass.set_pipeline(&p);
                pass.set_bind_group(1, &bind, &[]);
                pass.set_vertex_buffer(0, vb.slice(..));
                pass.set_vertex_buffer(1, instances.slice(..));
                pass.set_index_buffer(ib.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..count, 0, range);
            }
            calls += 1;
        }
        calls
    }

    fn draw_overlays(
        &mut self,
        gpu: &Gpu,
        pass: &mut wgpu::RenderPass<'static>,
        frame: &Frame<'_>,
        key: &dyn Fn(PipelineKind) -> PipelineKey,
    ) -> u32 {
        let o = frame.options;
        if !(o.axes || o.curves || o.normals || o.bounds) {
            return 0;
        }
        let mut calls = 0;
        let p = self.pipelines.get(&gpu.device, key(PipelineKind::Lines));
        pass.set_pipeline(&p);
        pass.set_bind_group(1, &self.white.with_mips, &[]);
        if !self.line_scratch.is_empty() {
            pass.set_vertex_buffer(0, self.line_buf.slice(..));
            pass.set_vertex_buffer(1, self.overlay_instances.slice(..));
            pass.draw(0..self.line_scratch.len() as u32, 0..1);
            calls += 1;
        }
        if o.normals || o.bounds {
            let instances = self.instance_buf.clone();
            pass.set_vertex_buffer(1, instances.slice(..));
            for gi in 0..self.groups.len() {
                let (mesh_id, range) = (self.groups[gi].mesh, self.groups[gi].range.clone());
                if range.is_empty() {
                    continue;
                }
                let Some(mesh) = self.mesh_mut(mesh_id) else {
                    continue;
                };
                if o.normals {
                    let (buf, n) = mesh.normals_buffer(&gpu.device);
                    pass.set_vertex_buffer(0, buf.slice(..));
                    pass.draw(0..n, range.clone());
                    calls += 1;
                }
                if o.bounds {
                    let buf = mesh.box_buffer(&gpu.device);
                    pass.set_vertex_buffer(0, buf.slice(..));
                    pass.draw(0..crate::assets::BOX_LINE_VERTICES, range);
                    calls += 1;
                }
            }
        }
        calls
    }
}

/// The six planes (xyz normal pointing in, w offset) of a depth-0..1
/// projection, from the rows of the matrix.
pub(crate) fn frustum_planes(m: &Mat4) -> [Vec4; 6] {
    let r = [m.row(0), m.row(1), m.row(2), m.row(3)];
    let norm = |p: Vec4| p / p.truncate().length().max(1e-20);
    [
        norm(r[3] + r[0]),
        norm(r[3] - r[0]),
        norm(r[3] + r[1]),
        norm(r[3] - r[1]),
        norm(r[2]),
        norm(r[3] - r[2]),
    ]
}

/// False only when the sphere is wholly outside one plane.
pub(crate) fn sphere_visible(planes: &[Vec4; 6], c: Vec3, r: f32) -> bool {
    planes.iter().all(|p| p.truncate().dot(c) + p.w >= -r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frustum_keeps_what_is_in_front_and_drops_what_is_behind() {
        let view = crate::frame::look_at(Vec3::new(0.0, 0.0, 10.0), Vec3::ZERO, Vec3::Y);
        let proj = crate::frame::perspective(60.0, 1.0, 1.0, 100.0);
        let planes = frustum_planes(&(proj * view));
        assert!(sphere_visible(&planes, Vec3::ZERO, 1.0));
        assert!(!sphere_visible(&planes, Vec3::new(0.0, 0.0, 20.0), 1.0));
        assert!(!sphere_visible(&planes, Vec3::new(100.0, 0.0, 0.0), 1.0));
        assert!(sphere_visible(&planes, Vec3::new(0.0, 0.0, 9.5), 1.0));
        assert!(!sphere_visible(&planes, Vec3::new(0.0, 0.0, 11.5), 1.0));
        assert!(!sphere_visible(&planes, Vec3::new(0.0, 0.0, -200.0), 1.0));
    }
}

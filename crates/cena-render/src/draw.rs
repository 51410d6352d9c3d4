//! One frame's drawing: the prepared groups encoded into one render pass
//! (sky, models, overlays) and submitted.

use cena_scene::{Scene, TextureFilter};

use crate::frame::{Frame, FrameStats, Shading};
use crate::gpu::Gpu;
use crate::impostor::Impostors;
use crate::overlay::Overlay;
use crate::pipelines::{PipelineKind, Pipelines, TargetKey};
use crate::prepare::FramePrep;
use crate::registry::GpuAssets;
use crate::sky_cache::CachedSky;
use crate::skybox::{SkyDraw, SkyRenderer, sky_filter};
use crate::targets::{RenderTarget, Targets};
use crate::uniforms::Uniforms;

/// The draw pass: encodes a prepared frame (the sky, the models' groups,
/// the overlays) into one render pass and submits it. It owns the depth
/// and MSAA targets; everything it draws from is lent in a [`FrameDraw`].
#[derive(Default)]
pub(crate) struct DrawPass {
    targets: Option<Targets>,
}

/// The renderer's parts a frame's drawing reads (and builds pipelines and
/// wire buffers in), lent for one [`DrawPass::encode`].
pub(crate) struct FrameDraw<'a> {
    pub gpu: &'a Gpu,
    pub pipelines: &'a mut Pipelines,
    pub assets: &'a mut GpuAssets,
    pub prep: &'a FramePrep,
    pub uniforms: &'a Uniforms,
    pub overlay: &'a Overlay,
    pub impostors: &'a Impostors,
    pub sky: &'a mut SkyRenderer,
}

impl DrawPass {
    /// Encodes and submits the frame `prep` made into `target`, adding its
    /// draw calls to `stats`.
    pub fn encode(
        &mut self,
        cx: FrameDraw<'_>,
        target: &RenderTarget<'_>,
        scene: &Scene,
        frame: &Frame<'_>,
        stats: &mut FrameStats,
    ) {
        let FrameDraw {
            gpu,
            pipelines,
            assets,
            prep,
            uniforms,
            overlay,
            impostors,
            sky,
        } = cx;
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
        let lights = crate::pipelines::light_count_key(stats.lights);
        let key = TargetKey {
            format: target.format,
            samples,
            backface: o.backface,
            lights,
        };
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("cena frame"),
            });
        let targets = self.targets.as_ref().expect("made above");
        let mut sky_cx = SkyDraw {
            gpu,
            pipelines,
            assets,
            overlay: overlay.instances(),
            globals: uniforms.bind_group(),
            key,
        };
        let cached = sky.cached(
            &mut sky_cx,
            &mut encoder,
            (target, &targets.depth),
            scene,
            frame,
        );
        let sky_copied = matches!(cached, CachedSky::Copied);
        stats.sky_reused = !matches!(cached, CachedSky::No);
        {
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
                            load: if sky_copied {
                                wgpu::LoadOp::Load
                            } else {
                                wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a })
                            },
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: Some(crate::targets::cleared_depth(&targets.depth)),
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                })
                .forget_lifetime();
            pass.set_bind_group(0, uniforms.bind_group(), &[]);
            stats.overlay_draw_calls += match &cached {
                CachedSky::Copied => 0,
                CachedSky::DrawBack(bind) => sky.draw_back(&mut sky_cx, &mut pass, bind),
                CachedSky::No if o.skybox => {
                    sky.draw(&mut sky_cx, &mut pass, scene, sky_filter(o.filter))
                }
                CachedSky::No => 0,
            };
            let mut models = Models {
                gpu,
                pipelines,
                assets,
                prep,
                key,
            };
            stats.draw_calls += models.draw(&mut pass, impostors, frame);
            stats.overlay_draw_calls += models.overlays(&mut pass, overlay, scene, frame);
        }
        gpu.queue.submit([encoder.finish()]);
    }
}

/// The models' groups and overlays of one pass, with what they draw from.
struct Models<'a> {
    gpu: &'a Gpu,
    pipelines: &'a mut Pipelines,
    assets: &'a mut GpuAssets,
    prep: &'a FramePrep,
    key: TargetKey,
}

impl Models<'_> {
    /// One draw (or one per instance without instancing) per group, in
    /// the prepared order.
    fn draw(
        &mut self,
        pass: &mut wgpu::RenderPass<'static>,
        impostors: &Impostors,
        frame: &Frame<'_>,
    ) -> u32 {
        let (gpu, key) = (self.gpu, self.key);
        let wire = frame.options.wireframe;
        let bary = wire && !gpu.caps.polygon_mode_line;
        let mut calls = 0;
        let per_instance = !frame.options.tuning.instancing;
        for oi in 0..self.prep.draw_order().len() {
            let gi = self.prep.draw_order()[oi];
            let (mesh_id, level, texture, range, specular) = {
                let g = &self.prep.groups()[gi];
                (g.mesh, g.level, g.texture, g.range.clone(), g.specular)
            };
            if range.is_empty() {
                continue;
            }
            let bind = self
                .assets
                .texture_bind_group(texture, frame.options.mipmaps, frame.options.filter)
                .clone();
            if let Some(far) = crate::impostor::impostor_level(level) {
                let variant = crate::impostor::Variant {
                    textured: texture.is_some(),
                    far,
                    specular,
                    lights: if far && frame.options.lighting {
                        key.lights
                    } else {
                        0
                    },
                };
                calls += self.impostors(pass, impostors, &bind, range, per_instance, variant);
                continue;
            }
            let instances = self.prep.instance_buffer().clone();
            let Some(mesh) = self.assets.mesh_mut(mesh_id) else {
                continue;
            };
            let (strip, vb, ib, count) = match level.checked_sub(1).and_then(|l| mesh.levels.get(l))
            {
                Some(l) => (
                    l.strip,
                    l.vertices.clone(),
                    l.indices.clone(),
                    l.index_count,
                ),
                None => (
                    mesh.strip,
                    mesh.vertices.clone(),
                    mesh.indices.clone(),
                    mesh.index_count,
                ),
            };
            if count == 0 {
                continue;
            }
            if bary {
                let Some(mesh) = self.assets.mesh_mut(mesh_id) else {
                    continue;
                };
                let (buf, n) = mesh.wire_buffer(&gpu.device);
                let buf = buf.clone();
                let p = self.pipelines.get(&gpu.device, PipelineKind::WireBary, key);
                pass.set_pipeline(&p);
                pass.set_bind_group(1, &bind, &[]);
                pass.set_vertex_buffer(0, buf.slice(..));
                pass.set_vertex_buffer(1, instances.slice(..));
                calls += draw_ranges(range, per_instance, |r| pass.draw(0..n, r));
            } else {
                let kind = match (wire, frame.options.shading) {
                    (true, _) => PipelineKind::WireLine { strip },
                    (false, Shading::Gouraud) => PipelineKind::Gouraud { strip },
                    (false, Shading::Phong) => PipelineKind::Phong { strip },
                };
                let p = self.pipelines.get(&gpu.device, kind, key);
                pass.set_pipeline(&p);
                pass.set_bind_group(1, &bind, &[]);
                pass.set_vertex_buffer(0, vb.slice(..));
                pass.set_vertex_buffer(1, instances.slice(..));
                pass.set_index_buffer(ib.slice(..), wgpu::IndexFormat::Uint32);
                calls += draw_ranges(range, per_instance, |r| pass.draw_indexed(0..count, 0, r));
            }
        }
        calls
    }

    /// Sphere impostors for instances `range`: non-instanced draws of
    /// [`crate::impostor::PER_DRAW`] triangles whose vertex shader reads
    /// each one's instance from storage where the adapter can, else one
    /// instanced draw of a triangle.
    fn impostors(
        &mut self,
        pass: &mut wgpu::RenderPass<'static>,
        impostors: &Impostors,
        bind: &wgpu::BindGroup,
        range: std::ops::Range<u32>,
        per_instance: bool,
        variant: crate::impostor::Variant,
    ) -> u32 {
        use crate::impostor::{CORNERS, PER_DRAW};
        let gpu = self.gpu;
        let pulled = !per_instance && impostors.pulls(self.prep.instance_buffer());
        let p = impostors.get(
            &gpu.device,
            &mut self.pipelines.cache,
            self.key,
            pulled,
            variant,
        );
        pass.set_pipeline(&p);
        pass.set_bind_group(1, bind, &[]);
        if pulled
            && let Some(group) = impostors.bind_group(&gpu.device, self.prep.instance_buffer())
        {
            pass.set_bind_group(2, &group, &[]);
            let mut calls = 0;
            for start in range.clone().step_by(PER_DRAW as usize) {
                let end = range.end.min(start.saturating_add(PER_DRAW));
                pass.draw(start * CORNERS..end * CORNERS, 0..1);
                calls += 1;
            }
            return calls;
        }
        pass.set_vertex_buffer(0, self.prep.instance_buffer().slice(..));
        draw_ranges(range, per_instance, |r| pass.draw(0..CORNERS, r))
    }

    /// The overlay's lines, then each group's normals and bounds boxes.
    fn overlays(
        &mut self,
        pass: &mut wgpu::RenderPass<'static>,
        overlay: &Overlay,
        scene: &Scene,
        frame: &Frame<'_>,
    ) -> u32 {
        let (gpu, key) = (self.gpu, self.key);
        let o = frame.options;
        if !(o.axes || o.curves || o.normals || o.bounds) {
            return 0;
        }
        let mut calls = 0;
        let p = self.pipelines.get(&gpu.device, PipelineKind::Lines, key);
        pass.set_pipeline(&p);
        // The axes are tinted by the last model's texture (overlay.rs).
        let tint = o
            .axes
            .then(|| crate::overlay::axes_texture(scene))
            .flatten();
        pass.set_bind_group(
            1,
            self.assets
                .texture_bind_group(tint, false, TextureFilter::Linear),
            &[],
        );
        calls += overlay.draw_lines(pass);
        if o.normals || o.bounds {
            let instances = self.prep.instance_buffer().clone();
            pass.set_vertex_buffer(1, instances.slice(..));
            for gi in 0..self.prep.groups().len() {
                let (mesh_id, range) = (
                    self.prep.groups()[gi].mesh,
                    self.prep.groups()[gi].range.clone(),
                );
                if range.is_empty() {
                    continue;
                }
                let Some(mesh) = self.assets.mesh_mut(mesh_id) else {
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

/// Issues `range` as one instanced draw, or one draw per instance when
/// `per_instance`; returns the number of calls.
fn draw_ranges(
    range: std::ops::Range<u32>,
    per_instance: bool,
    mut draw: impl FnMut(std::ops::Range<u32>),
) -> u32 {
    if per_instance {
        let n = range.len() as u32;
        for i in range {
            draw(i..i + 1);
        }
        n
    } else {
        draw(range);
        1
    }
}

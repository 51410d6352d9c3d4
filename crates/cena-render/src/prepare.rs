//! Frame preparation on the CPU: culling, level-of-detail choice, grouping
//! into draw calls, sorting, and the uploads of instances, lights, globals
//! and overlays. Nothing here allocates once the scratch vectors have grown.

use cena_scene::{Instance, Scene};
use glam::{Mat4, Vec4};

use crate::assets::LodInfo;
use crate::choose::Group;
use crate::choose::{Chooser, PARALLEL_CHOICE_MIN, Partial, add_stats};
use crate::frame::{Frame, FrameStats};
use crate::gpu::Gpu;
use crate::gpu_types::{Globals, InstanceRaw};
use crate::impostor::{self, LEVEL_SLOTS};
use crate::renderer::SceneRenderer;
use crate::work;

/// The upload belt's chunk size; a frame with more instances than fit gets
/// a chunk of its own size, which later frames then reuse.
const UPLOAD_CHUNK: u64 = 1 << 20;

impl SceneRenderer {
    /// Culls, picks levels, groups and uploads `instances` for a frame
    /// `height` pixels tall, without encoding or submitting anything: what
    /// [`SceneRenderer::render_instances`] does before drawing, public so a
    /// benchmark can time the CPU side alone.
    pub fn prepare_frame(
        &mut self,
        gpu: &Gpu,
        scene: &Scene,
        instances: &[Instance],
        frame: &Frame<'_>,
        height: u32,
    ) -> FrameStats {
        let start = std::time::Instant::now();
        let mut parts_scratch = std::mem::take(&mut self.parts.scratch);
        let instances = self.parts.expand(scene, instances, &mut parts_scratch);
        let lights = frame.lights.unwrap_or(&scene.lights);
        let far = crate::impostor_far::FarLights::of(lights, frame.options.lighting)
            .filter(|_| frame.options.tuning.far_lighting);
        let mut stats = self.group_instances(instances, frame, height, far);
        self.upload_instances(gpu, instances, frame.options.tuning.sort);
        self.parts.scratch = parts_scratch;
        stats.lights = self.write_lights(gpu, scene, frame);
        self.write_globals(gpu, frame, stats.lights);
        self.write_overlay(gpu, scene, frame);
        stats.cpu_prepare = start.elapsed();
        stats
    }

    /// Culls each instance and files it under its (mesh, level, texture):
    /// for a big frame in pieces shared between threads (`work`), each
    /// piece filling groups of its own, appended in piece order (the same
    /// groups and members as one thread gives).
    fn group_instances(
        &mut self,
        instances: &[Instance],
        frame: &Frame<'_>,
        height: u32,
        far: Option<crate::impostor_far::FarLights>,
    ) -> FrameStats {
        let chooser = Chooser::new(frame, height, far, &self.mesh_info, &self.mesh_lods);
        let mut partials = std::mem::take(&mut self.partials);
        let threads = work::threads_for(instances.len(), PARALLEL_CHOICE_MIN);
        let count = if threads > 1 {
            threads * work::PIECES_PER_THREAD
        } else {
            1
        };
        let pieces = work::cut(instances.len(), count);
        partials.resize_with(pieces.len(), Partial::default);
        let jobs: Vec<_> = partials.iter_mut().zip(pieces).collect();
        work::share(jobs, threads, |(partial, range)| {
            partial.fill(&chooser, &instances[range.clone()], range.start);
        });
        self.group_table.clear_members();
        let mut stats = FrameStats::default();
        for partial in &partials {
            add_stats(&mut stats, &partial.stats);
            for pg in partial
                .table
                .groups
                .iter()
                .filter(|g| !g.members.is_empty())
            {
                let slot = pg.mesh.0 as usize * LEVEL_SLOTS + pg.level;
                let gi = self.group_table.group_for(slot, pg.mesh, pg.texture);
                let g = &mut self.group_table.groups[gi];
                g.specular |= pg.specular;
                g.members.extend_from_slice(&pg.members);
                g.depths.extend_from_slice(&pg.depths);
            }
        }
        self.partials = partials;
        stats
    }

    /// Writes every group's instances straight into a mapped staging chunk
    /// of the upload belt, which is reused frame after frame (no staging
    /// allocation, no page faults, one copy of each instance), then has the
    /// GPU copy it into the instance buffer.
    fn upload_instances(&mut self, gpu: &Gpu, instances: &[Instance], sort: bool) {
        self.arrange(sort);
        let total: usize = self
            .group_table
            .groups
            .iter()
            .map(|g| g.members.len())
            .sum();
        self.ensure_instance_capacity(&gpu.device, total);
        let bytes = total as u64 * std::mem::size_of::<InstanceRaw>() as u64;
        let Some(size) = wgpu::BufferSize::new(bytes) else {
            return;
        };
        // Runs the map callbacks of chunks the GPU has finished copying, so
        // they return to the belt instead of new ones being made (a
        // benchmark that never draws would otherwise never poll).
        let _ = gpu.device.poll(wgpu::PollType::Poll);
        let mut belt = self
            .upload_belt
            .take()
            .unwrap_or_else(|| wgpu::util::StagingBelt::new(gpu.device.clone(), UPLOAD_CHUNK));
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("cena instance upload"),
            });
        {
            let mut view = belt.write_buffer(&mut encoder, &self.instance_buf, 0, size);
            let slots = view.slice(..).into_chunks::<RAW_SIZE>().0;
            let writer = RawWriter {
                groups: &self.group_table.groups,
                lods: &self.mesh_lods,
                instances,
            };
            writer.write_all(slots, total);
        }
        belt.finish();
        gpu.queue.submit([encoder.finish()]);
        belt.recall();
        self.upload_belt = Some(belt);
    }

    /// Orders each group's members (with `sort`, nearest first), gives the
    /// groups consecutive ranges of the instance buffer, and sets the draw
    /// order (with `sort`, the groups by their nearest instance, so the
    /// depth test rejects hidden fragments before they are shaded).
    fn arrange(&mut self, sort: bool) {
        self.draw_order.clear();
        let mut order = std::mem::take(&mut self.sort_scratch);
        let mut nearest = std::mem::take(&mut self.nearest_scratch);
        let mut sorted = std::mem::take(&mut self.member_scratch);
        nearest.clear();
        let mut at = 0u32;
        for (gi, g) in self.group_table.groups.iter_mut().enumerate() {
            if sort && g.depths.len() == g.members.len() && !g.members.is_empty() {
                order.clear();
                order.extend(
                    g.depths
                        .iter()
                        .enumerate()
                        .map(|(i, &d)| (depth_key(d), i as u32)),
                );
                order.sort_unstable();
                sorted.clear();
                sorted.extend(order.iter().map(|&(_, i)| g.members[i as usize]));
                std::mem::swap(&mut g.members, &mut sorted);
                nearest.push((order[0].0, gi));
            } else {
                nearest.push((0, gi));
            }
            let n = g.members.len() as u32;
            g.range = at..at + n;
            at += n;
        }
        if sort {
            nearest.sort_unstable();
        }
        self.draw_order.extend(nearest.iter().map(|&(_, gi)| gi));
        self.sort_scratch = order;
        self.nearest_scratch = nearest;
        self.member_scratch = sorted;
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
            flags: [light_count, o.lighting as u32, o.normal_rule_flag(), 0],
            proj: frame.proj.to_cols_array_2d(),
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
}

/// Bytes of one instance in the upload.
const RAW_SIZE: usize = std::mem::size_of::<InstanceRaw>();

/// Below this many instances one thread writes the upload: a thread costs
/// tens of microseconds to start.
const PARALLEL_UPLOAD_MIN: usize = 16_384;

/// A piece of the upload, for the thread that writes it.
struct SendSlots<'a>(wgpu::WriteOnly<'a, [[u8; RAW_SIZE]]>);

// SAFETY: a `WriteOnly` slice is a unique pointer to memory that is only
// written through it, as `&mut [T]` is, which is `Send` for `T: Send`.
// wgpu's own `Send` impl has a `T: Send` bound whose implied `Sized`
// leaves slices out; `[u8; N]` is `Send`.
unsafe impl Send for SendSlots<'_> {}

/// What writing the arranged instances reads: shared, so two threads can
/// each write half.
struct RawWriter<'a> {
    groups: &'a [Group],
    lods: &'a [LodInfo],
    instances: &'a [Instance],
}

impl RawWriter<'_> {
    /// Writes all `total` instances into `slots`: shared between threads
    /// where there are enough, as the upload is bound by memory and its
    /// pieces share nothing.
    fn write_all(&self, slots: wgpu::WriteOnly<'_, [[u8; RAW_SIZE]]>, total: usize) {
        let threads = work::threads_for(total, PARALLEL_UPLOAD_MIN);
        if threads < 2 {
            self.write(0..total, slots);
            return;
        }
        let mut rest = slots;
        let mut pieces = Vec::new();
        for range in work::cut(total, threads * work::PIECES_PER_THREAD) {
            let (piece, tail) = rest.split_at(range.len());
            pieces.push((range, SendSlots(piece)));
            rest = tail;
        }
        work::share(pieces, threads, |(range, piece)| {
            self.write(range, piece.0);
        });
    }

    /// Writes the instances at upload positions `range` into `slots`, the
    /// part of the upload that `range` covers.
    fn write(&self, range: std::ops::Range<usize>, slots: wgpu::WriteOnly<'_, [[u8; RAW_SIZE]]>) {
        let mut slots = slots.into_iter();
        for g in self.groups {
            let (start, end) = (g.range.start as usize, g.range.end as usize);
            if end <= range.start || start >= range.end {
                continue;
            }
            // Impostors carry their sphere's radius in the instance.
            let shape = impostor::impostor_level(g.level)
                .and_then(|_| self.lods.get(g.mesh.0 as usize))
                .and_then(|l| l.sphere);
            let from = range.start.max(start) - start;
            let to = range.end.min(end) - start;
            for &index in &g.members[from..to] {
                let inst = &self.instances[index as usize];
                let raw = InstanceRaw::new(inst.world, &inst.material);
                let raw = shape.map_or(raw, |s| impostor::tag(raw, s));
                if let Some(slot) = slots.next() {
                    slot.write(bytemuck::cast(raw));
                }
            }
        }
    }
}

/// An f32 as a u32 that sorts in the same order (negatives included).
fn depth_key(d: f32) -> u32 {
    let b = d.to_bits();
    if b >> 31 == 1 { !b } else { b | (1 << 31) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cena_scene::{Material, MeshId, NodeId};
    use glam::Vec3;

    /// The upload written in pieces by several threads holds exactly what
    /// one thread writes: every group's members, in order, at its range.
    #[test]
    fn the_upload_in_pieces_is_the_upload_in_one() {
        let total = PARALLEL_UPLOAD_MIN * 2 + 123;
        let instances: Vec<Instance> = (0..total as u32)
            .map(|i| Instance {
                node: NodeId(i),
                model: 0,
                mesh: MeshId(i % 2),
                texture: None,
                material: Material {
                    diffuse: Vec3::splat(i as f32),
                    ambient: Vec3::ZERO,
                    specular: Vec3::ZERO,
                    emissive: Vec3::ZERO,
                    shininess: 0.0,
                },
                world: Mat4::from_translation(Vec3::new(i as f32, 0.0, 0.0)),
                rigid: true,
            })
            .collect();
        // Two groups, the second's members reversed (as sorting would).
        let group = |mesh: u32, members: Vec<u32>, start: u32| Group {
            mesh: MeshId(mesh),
            level: 0,
            texture: None,
            specular: false,
            range: start..start + members.len() as u32,
            members,
            depths: Vec::new(),
        };
        let evens: Vec<u32> = (0..total as u32).step_by(2).collect();
        let odds: Vec<u32> = (1..total as u32).step_by(2).rev().collect();
        let groups = [
            group(0, evens.clone(), 0),
            group(1, odds.clone(), evens.len() as u32),
        ];
        let lods = [LodInfo::default(); 2];
        let writer = RawWriter {
            groups: &groups,
            lods: &lods,
            instances: &instances,
        };
        let mut serial = vec![[0u8; RAW_SIZE]; total];
        writer.write(0..total, wgpu::WriteOnly::from(&mut serial[..]));
        let mut shared = vec![[0u8; RAW_SIZE]; total];
        writer.write_all(wgpu::WriteOnly::from(&mut shared[..]), total);
        let order: Vec<u32> = evens.into_iter().chain(odds).collect();
        for (k, (a, b)) in serial.iter().zip(&shared).enumerate() {
            let want = InstanceRaw::new(
                instances[order[k] as usize].world,
                &instances[order[k] as usize].material,
            );
            assert_eq!(a, b, "slot {k}");
            assert_eq!(
                a,
                &bytemuck::cast::<InstanceRaw, [u8; RAW_SIZE]>(want),
                "slot {k}"
            );
        }
    }

    #[test]
    fn depth_keys_sort_like_the_floats() {
        let mut v = [3.5f32, -2.0, 0.0, -0.5, 100.0, 1e-3];
        let mut keys: Vec<(u32, f32)> = v.iter().map(|&d| (depth_key(d), d)).collect();
        keys.sort_unstable_by_key(|k| k.0);
        v.sort_by(f32::total_cmp);
        assert_eq!(keys.iter().map(|k| k.1).collect::<Vec<_>>(), v);
    }
}

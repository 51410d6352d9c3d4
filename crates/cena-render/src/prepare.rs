//! Frame preparation on the CPU: culling, level-of-detail choice, grouping
//! into draw calls, sorting, and the uploads of instances, lights, globals
//! and overlays. Nothing here allocates once the scratch vectors have grown.

use cena_scene::Instance;

use crate::assets::LodInfo;
use crate::choose::{Chooser, Group, GroupTable, PARALLEL_CHOICE_MIN, Partial, add_stats};
use crate::frame::FrameStats;
use crate::gpu::Gpu;
use crate::gpu_types::InstanceRaw;
use crate::impostor::{self, LEVEL_SLOTS};
use crate::work;

/// The upload belt's chunk size; a frame with more instances than fit gets
/// a chunk of its own size, which later frames then reuse.
const UPLOAD_CHUNK: u64 = 1 << 20;

/// A frame's preparation on the CPU, kept across frames for its capacity:
/// the draw groups (mesh × level × texture), their drawing order, each
/// choosing thread's groups, the sort scratch and the instance upload's
/// staging belt and the instance buffer it fills.
pub(crate) struct FramePrep {
    /// Every drawn instance, grouped; it only ever grows.
    instance_buf: wgpu::Buffer,
    instance_capacity: usize,
    /// This frame's groups, kept across frames.
    group_table: GroupTable,
    /// Group indices in drawing order (nearest first when sorting).
    draw_order: Vec<usize>,
    sort_scratch: Vec<(u32, u32)>,
    nearest_scratch: Vec<(u32, usize)>,
    /// A group's members in sorted order, swapped in for them.
    member_scratch: Vec<u32>,
    /// Each choosing thread's groups (`choose::Partial`), kept for their capacity.
    partials: Vec<Partial>,
    /// Mapped staging chunks for the instance upload, reused every frame.
    upload_belt: Option<wgpu::util::StagingBelt>,
}

impl FramePrep {
    pub fn new(device: &wgpu::Device) -> Self {
        let instance_capacity = 64;
        Self {
            instance_buf: instance_buffer(device, instance_capacity),
            instance_capacity,
            group_table: GroupTable::default(),
            draw_order: Vec::new(),
            sort_scratch: Vec::new(),
            nearest_scratch: Vec::new(),
            member_scratch: Vec::new(),
            partials: Vec::new(),
            upload_belt: None,
        }
    }

    /// The frame's instances in group order, as [`FramePrep::upload`]
    /// wrote them.
    pub fn instance_buffer(&self) -> &wgpu::Buffer {
        &self.instance_buf
    }

    /// This frame's groups; their `range`s are set by [`FramePrep::arrange`].
    pub fn groups(&self) -> &[Group] {
        &self.group_table.groups
    }

    /// Indices into [`FramePrep::groups`] in drawing order.
    pub fn draw_order(&self) -> &[usize] {
        &self.draw_order
    }

    /// Forgets the groups (the scene's meshes changed).
    pub fn clear(&mut self) {
        self.group_table.clear();
    }

    /// Culls each instance and files it under its (mesh, level, texture):
    /// for a big frame in pieces shared between threads (`work`), each
    /// piece filling groups of its own, appended in piece order (the same
    /// groups and members as one thread gives).
    pub fn group(&mut self, chooser: &Chooser<'_>, instances: &[Instance]) -> FrameStats {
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
            partial.fill(chooser, &instances[range.clone()], range.start);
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

    /// Orders each group's members (with `sort`, nearest first), gives the
    /// groups consecutive ranges of the instance buffer, and sets the draw
    /// order (with `sort`, the groups by their nearest instance, so the
    /// depth test rejects hidden fragments before they are shaded).
    /// Returns how many instances the groups hold.
    pub fn arrange(&mut self, sort: bool) -> usize {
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
        at as usize
    }

    /// Writes every group's instances straight into a mapped staging chunk
    /// of the upload belt, which is reused frame after frame (no staging
    /// allocation, no page faults, one copy of each instance), then has the
    /// GPU copy it into the instance buffer.
    /// `total` is what [`FramePrep::arrange`] returned.
    pub fn upload(&mut self, gpu: &Gpu, lods: &[LodInfo], instances: &[Instance], total: usize) {
        if total > self.instance_capacity {
            self.instance_capacity = total.next_power_of_two();
            self.instance_buf = instance_buffer(&gpu.device, self.instance_capacity);
        }
        let bytes = total as u64 * std::mem::size_of::<InstanceRaw>() as u64;
        let Some(size) = wgpu::BufferSize::new(bytes) else {
            return;
        };
        let writer = RawWriter {
            groups: &self.group_table.groups,
            lods,
            instances,
        };
        if gpu.info.backend == wgpu::Backend::BrowserWebGpu {
            // The browser's WebGPU maps a recalled chunk only once the page
            // yields to its event loop, and `getMappedRange` on a chunk the
            // belt took back before then fails: the queue's own staging
            // copy has no such wait.
            if let Some(mut view) = gpu.queue.write_buffer_with(&self.instance_buf, 0, size) {
                writer.write_all(view.slice(..).into_chunks::<RAW_SIZE>().0, total);
            }
            return;
        }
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
            writer.write_all(slots, total);
        }
        belt.finish();
        gpu.queue.submit([encoder.finish()]);
        belt.recall();
        self.upload_belt = Some(belt);
    }
}

fn instance_buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("cena instances"),
        size: (RAW_SIZE * capacity.max(1)) as u64,
        // STORAGE too: pulled impostors read the instances as an array.
        usage: wgpu::BufferUsages::VERTEX
            | wgpu::BufferUsages::STORAGE
            | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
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
    use glam::{Mat4, Vec3};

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
                material_source: cena_scene::MaterialSource::Default,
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

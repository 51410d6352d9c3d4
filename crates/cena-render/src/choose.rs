//! The per-instance choice of a frame: culled or drawn, at which level of
//! detail or as which impostor, and so in which group; and, for a big
//! frame, the same in pieces shared between threads, each piece filing its
//! stretch of the instances into groups of its own that are then appended
//! in order, so the groups hold the same members in the same order as on
//! one thread.

use std::ops::Range;

use cena_assets::MeshBounds;
use cena_scene::{Instance, MeshId, TextureId};
use glam::{Vec3, Vec4};

use crate::assets::LodInfo;
use crate::cull::{frustum_planes, sphere_visible, world_sphere};
use crate::frame::{Frame, FrameStats};
use crate::impostor::{self, LEVEL_SLOTS};
use crate::impostor_far::FarLights;

/// The instances that share a mesh, a level of detail and a texture: one
/// draw call.
#[derive(Debug)]
pub(crate) struct Group {
    pub mesh: MeshId,
    /// 0 is the full mesh, then the coarser levels (`lod.rs`);
    /// `impostor::LEVEL` and `FAR_LEVEL` draw sphere impostors.
    pub level: usize,
    pub texture: Option<TextureId>,
    /// Some instance this frame has a specular colour (for the far-lit
    /// impostor shader, which leaves the power out otherwise).
    pub specular: bool,
    /// This frame's instances in the group, as indices into the frame's
    /// instance slice (the upload builds each `InstanceRaw` once, straight
    /// into mapped memory).
    pub members: Vec<u32>,
    /// View depth of each entry of `members`, for front-to-back sorting.
    pub depths: Vec<f32>,
    pub range: Range<u32>,
}

/// Below this many instances one thread chooses: a thread costs tens of
/// microseconds to start.
pub(crate) const PARALLEL_CHOICE_MIN: usize = 16_384;

/// What the choice of every instance of a frame depends on.
pub(crate) struct Chooser<'a> {
    planes: [Vec4; 6],
    /// Pixels per world unit at view depth 1 (the projection's y scale).
    px_per_unit: f32,
    lod: bool,
    impostors: bool,
    gouraud: bool,
    culling: bool,
    sort: bool,
    depth_row: Vec4,
    near: f32,
    far: Option<FarLights>,
    mesh_info: &'a [Option<MeshBounds>],
    mesh_lods: &'a [LodInfo],
}

/// Where one drawn instance goes.
pub(crate) struct Choice {
    /// Mesh × level, `mesh * LEVEL_SLOTS + level`.
    pub slot: usize,
    /// The view depth of its nearest point, where its group is sorted.
    pub depth: Option<f32>,
}

impl<'a> Chooser<'a> {
    pub fn new(
        frame: &Frame<'_>,
        height: u32,
        far: Option<FarLights>,
        mesh_info: &'a [Option<MeshBounds>],
        mesh_lods: &'a [LodInfo],
    ) -> Self {
        let o = frame.options;
        // The wireframe shows a mesh's own edges, so it keeps every level 0.
        let lod = o.tuning.lod && !o.wireframe;
        Chooser {
            planes: frustum_planes(&frame.view_proj()),
            px_per_unit: frame.proj.y_axis.y.abs() * height.max(1) as f32 * 0.5,
            lod,
            impostors: lod && o.tuning.impostors && o.msaa <= 1,
            gouraud: o.lighting && o.shading == crate::frame::Shading::Gouraud,
            culling: o.tuning.culling,
            sort: o.tuning.sort,
            depth_row: frame.view.row(2),
            near: frame.near,
            far,
            mesh_info,
            mesh_lods,
        }
    }

    /// Culls `inst` and picks its level, counting it in `stats`; `None`
    /// when it is not drawn.
    #[inline]
    pub fn choose(&self, inst: &Instance, stats: &mut FrameStats) -> Option<Choice> {
        let mi = inst.mesh.0 as usize;
        let Some(Some(bounds)) = self.mesh_info.get(mi) else {
            return None;
        };
        // A rigid instance's axes have unit length: its sphere keeps its
        // radius, and it is a similarity (below) without the checks.
        let (c, r) = if inst.rigid {
            (inst.world.transform_point3(bounds.center), bounds.radius)
        } else {
            world_sphere(&inst.world, bounds.center, bounds.radius)
        };
        let lods = &self.mesh_lods[mi];
        let depth = -(self.depth_row.truncate().dot(c) + self.depth_row.w);
        let mut level = 0;
        let mut sphere = None;
        if self.lod {
            let r_px = r * self.px_per_unit / depth;
            if let Some(shape) = lods.sphere.filter(|&s| {
                self.impostors
                    && impostor::chosen(s, r_px, depth, (r, self.near), self.gouraud)
                    && (inst.rigid || impostor::is_similarity(&inst.world))
            }) {
                level = match self.far {
                    Some(f) if f.far_from(c, r) => impostor::FAR_LEVEL,
                    _ => impostor::LEVEL,
                };
                sphere = Some(shape);
            } else if lods.count > 1 && depth > r {
                level = cena_assets::lod::pick(&lods.errors[..lods.count], r_px);
            }
        }
        let triangles = match sphere {
            Some(_) => impostor::TRIANGLES,
            None => lods.triangles[level],
        } as u64;
        if self.culling && !sphere_visible(&self.planes, c, r) {
            stats.instances_culled += 1;
            stats.triangles_culled += triangles;
            return None;
        }
        stats.instances_drawn += 1;
        stats.triangles += triangles;
        stats.instances_impostor_far += u32::from(level == impostor::FAR_LEVEL);
        match sphere {
            Some(_) => stats.instances_impostor += 1,
            None => stats.instances_per_level[level] += 1,
        }
        Some(Choice {
            slot: mi * LEVEL_SLOTS + level,
            // Impostors write their depth per fragment, so the depth test
            // cannot reject their fragments early: sorting them buys nothing.
            depth: (self.sort && sphere.is_none()).then_some(depth - r),
        })
    }
}

/// Groups by mesh × level and texture, in the order first met, with an
/// index by slot (a short list of textures each, searched linearly, so
/// that grouping never hashes). The renderer keeps the frame's table, each
/// choosing piece one of its own; both persist so their vectors keep their
/// capacity.
#[derive(Debug, Default)]
pub(crate) struct GroupTable {
    pub groups: Vec<Group>,
    by_slot: Vec<Vec<(Option<TextureId>, usize)>>,
}

impl GroupTable {
    /// The group of `texture` in `slot` (`mesh * LEVEL_SLOTS + level`),
    /// made on first use.
    pub fn group_for(&mut self, slot: usize, mesh: MeshId, texture: Option<TextureId>) -> usize {
        if slot >= self.by_slot.len() {
            self.by_slot.resize(slot + 1, Vec::new());
        }
        if let Some(&(_, i)) = self.by_slot[slot].iter().find(|(t, _)| *t == texture) {
            return i;
        }
        self.by_slot[slot].push((texture, self.groups.len()));
        self.groups.push(Group {
            mesh,
            level: slot % LEVEL_SLOTS,
            texture,
            specular: false,
            members: Vec::new(),
            depths: Vec::new(),
            range: 0..0,
        });
        self.groups.len() - 1
    }

    /// Empties every group for a new frame, keeping the groups.
    pub fn clear_members(&mut self) {
        for g in &mut self.groups {
            g.members.clear();
            g.depths.clear();
            g.specular = false;
        }
    }

    /// Forgets every group (the scene's meshes changed).
    pub fn clear(&mut self) {
        self.groups.clear();
        self.by_slot.clear();
    }
}

/// One piece's groups for its stretch of a frame's instances.
#[derive(Debug, Default)]
pub(crate) struct Partial {
    pub table: GroupTable,
    pub stats: FrameStats,
}

impl Partial {
    /// Chooses `instances` (whose first has index `first` in the frame)
    /// into this partial's groups.
    pub fn fill(&mut self, chooser: &Chooser<'_>, instances: &[Instance], first: usize) {
        self.stats = FrameStats::default();
        self.table.clear_members();
        let mut last: Option<(usize, Option<TextureId>, usize)> = None;
        for (k, inst) in instances.iter().enumerate() {
            let Some(choice) = chooser.choose(inst, &mut self.stats) else {
                continue;
            };
            let gi = match last {
                Some((s, t, i)) if s == choice.slot && t == inst.texture => i,
                _ => {
                    let i = self.table.group_for(choice.slot, inst.mesh, inst.texture);
                    last = Some((choice.slot, inst.texture, i));
                    i
                }
            };
            let g = &mut self.table.groups[gi];
            g.specular |= inst.material.specular != Vec3::ZERO;
            g.members.push((first + k) as u32);
            if let Some(d) = choice.depth {
                g.depths.push(d);
            }
        }
    }
}

/// Adds the counts of `b` to `a`.
pub(crate) fn add_stats(a: &mut FrameStats, b: &FrameStats) {
    a.instances_drawn += b.instances_drawn;
    a.instances_culled += b.instances_culled;
    a.triangles += b.triangles;
    a.triangles_culled += b.triangles_culled;
    a.instances_impostor += b.instances_impostor;
    a.instances_impostor_far += b.instances_impostor_far;
    for (x, y) in a.instances_per_level.iter_mut().zip(&b.instances_per_level) {
        *x += y;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::RenderOptions;
    use cena_scene::{Camera, Material, NodeId};
    use glam::Mat4;

    fn instance(i: u32) -> Instance {
        // A spread of positions (some behind the camera or off to the side),
        // three meshes, two textures, rigid and scaled instances, some shiny.
        let f = i as f32;
        let pos = Vec3::new(
            (f * 7.3) % 200.0 - 100.0,
            (f * 1.7) % 9.0,
            (f * 3.1) % 300.0 - 150.0,
        );
        let scale = if i.is_multiple_of(5) { 1.5 } else { 1.0 };
        let mut material = Material {
            diffuse: Vec3::ONE,
            ambient: Vec3::ZERO,
            specular: Vec3::ZERO,
            emissive: Vec3::ZERO,
            shininess: 0.0,
        };
        if i.is_multiple_of(11) {
            material.specular = Vec3::ONE;
        }
        Instance {
            node: NodeId(i),
            model: 0,
            mesh: MeshId(i % 3),
            texture: i.is_multiple_of(4).then_some(TextureId(0)),
            material,
            material_source: cena_scene::MaterialSource::Default,
            world: Mat4::from_translation(pos) * Mat4::from_scale(Vec3::splat(scale)),
            rigid: scale == 1.0,
        }
    }

    type Key = (usize, Option<TextureId>);

    fn groups_of(parts: &[&Partial]) -> Vec<(Key, bool, Vec<u32>, Vec<u32>)> {
        let mut out: Vec<(Key, bool, Vec<u32>, Vec<u32>)> = Vec::new();
        for p in parts {
            for g in p.table.groups.iter().filter(|g| !g.members.is_empty()) {
                let key = (g.mesh.0 as usize * LEVEL_SLOTS + g.level, g.texture);
                let depths = g.depths.iter().map(|d| d.to_bits());
                match out.iter_mut().find(|e| e.0 == key) {
                    Some(e) => {
                        e.1 |= g.specular;
                        e.2.extend(&g.members);
                        e.3.extend(depths);
                    }
                    None => out.push((key, g.specular, g.members.clone(), depths.collect())),
                }
            }
        }
        out
    }

    #[test]
    fn two_halves_appended_are_the_whole_chosen_at_once() {
        let camera = Camera {
            position: Vec3::new(0.0, 40.0, 120.0),
            look_at: Vec3::ZERO,
            up: Vec3::Y,
            fov_deg: 60.0,
            near: 1.0,
            far: 400.0,
        };
        let frame = Frame::from_scene_camera(&camera, 1.5, 0.0, RenderOptions::default());
        let bounds = MeshBounds {
            min: Vec3::splat(-1.0),
            max: Vec3::splat(1.0),
            center: Vec3::ZERO,
            radius: 3f32.sqrt(),
            triangles: 12,
        };
        let info = vec![Some(bounds); 3];
        let mut lods = vec![LodInfo::default(); 3];
        for l in &mut lods {
            l.count = 1;
            l.triangles[0] = 12;
        }
        let chooser = Chooser::new(&frame, 600, None, &info, &lods);
        let instances: Vec<Instance> = (0..5_000).map(instance).collect();
        let mut whole = Partial::default();
        whole.fill(&chooser, &instances, 0);
        let (mut a, mut b) = (Partial::default(), Partial::default());
        // Filled twice: groups kept from a previous frame must not leak.
        for _ in 0..2 {
            a.fill(&chooser, &instances[..2_345], 0);
            b.fill(&chooser, &instances[2_345..], 2_345);
        }
        let mut stats = a.stats;
        add_stats(&mut stats, &b.stats);
        assert_eq!(stats, whole.stats);
        assert!(
            whole.stats.instances_culled > 100 && whole.stats.instances_drawn > 100,
            "{:?}",
            whole.stats
        );
        let (got, want) = (groups_of(&[&a, &b]), groups_of(&[&whole]));
        assert_eq!(got.len(), 6, "3 meshes × 2 textures");
        assert_eq!(got, want);
    }
}

//! A scene's tree compiled for evaluation frame after frame.
//!
//! The walk in `eval.rs` reads the scene as the loader built it: a node
//! here, its transforms in their own allocation, a curve's points in
//! another, its up table found by a search. That is the right shape for
//! editing and a poor one for evaluating 100,000 animated instances 60
//! times a second. A [`Program`] lays the same tree out flat, in the order
//! the walk visits it: one record per visit, the transforms as compact
//! operations in one array (a still rotation or scale as its matrix, made
//! once; a curve as its segments' cubics, made once), and the models with
//! their materials in another. Evaluating is then one pass over three
//! arrays, with the parent's matrix kept on a stack by depth.
//!
//! An animated transform that many nodes repeat exactly (the same loop at
//! the same period, the same spin) has the same value for all of them in a
//! frame, so the program keeps one copy of it ([`Program::motions`] works
//! each out once per frame) and each node only multiplies it in: a grid of
//! spheres on one shared loop costs a matrix product per sphere, not a
//! curve, a frame and a rotation.
//!
//! Every step repeats the walk's arithmetic (`eval::translated`,
//! `eval::mul_affine`, `animation::on_segment`, `UpTable::frame_at`, …),
//! so the two give the same bits, which the tests check.

use std::collections::HashMap;

use glam::{Mat4, Vec3, Vec3A};

use crate::animation::{self, UpTable};
use crate::eval::{is_rigid, mul_affine, translated};
use crate::eval_look::{Look, LookKey, PLACEHOLDER};
use crate::model::{Instance, NodeId, Scene, Transform};

/// A compiled copy of a scene's tree, made by [`Program::compile`].
#[derive(Debug, Clone, Default)]
pub(crate) struct Program {
    /// One per node visit, in the walk's order (depth first, document order).
    pub items: Vec<Item>,
    ops: Vec<Op>,
    /// The animated transforms of [`Op::Animated`].
    animated: Vec<Animated>,
    /// Still rotations and scales, multiplied out at compile time.
    matrices: Vec<Mat4>,
    /// Segment cubics of every distinct curve (`animation::segment_cubic`).
    cubics: Vec<[Vec3A; 4]>,
    /// Up tables of the aligned curves, one per distinct curve.
    tables: Vec<UpTable>,
    models: Vec<ModelRef>,
    /// What the models look like, each distinct look once (a grid of a
    /// million copies of one model has one).
    looks: Vec<Look>,
    /// Animated transforms that [`SHARE_MIN`] or more operations repeat
    /// exactly, worked out once per frame by [`Program::motions`].
    shared: Vec<Animated>,
    /// The deepest item's depth (roots are at depth 1).
    pub max_depth: u32,
    /// Instances the whole tree yields.
    pub instances: usize,
}

/// One visit of a node: where its operations and models are.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Item {
    pub node: NodeId,
    /// 1 for a root; the parent's world matrix is on the stack at `depth - 1`.
    pub depth: u32,
    ops: (u32, u32),
    pub models: (u32, u32),
    /// Every transform of the node keeps lengths and angles (`eval::is_rigid`).
    rigid: bool,
}

/// One transform, ready to evaluate.
#[derive(Debug, Clone, Copy)]
enum Op {
    Translate(Vec3),
    /// A still rotation or scale: `matrices[i]`.
    Matrix(u32),
    /// `animated[i]`, worked out for this node (kept apart so an
    /// operation is 16 bytes, not 40).
    Animated(u32),
    /// `shared[i]`, whose value this frame is `motions[i]`.
    Shared(u32),
}

/// A transform that moves with time.
#[derive(Debug, Clone, Copy)]
enum Animated {
    /// `rate`: turns per second (`animation::loop_rate`).
    RotateTimed { rate: f64, axis: Vec3 },
    /// A closed Catmull-Rom loop of `segments` segments whose cubics start at
    /// `cubics`; aligned when `table` is not [`NOT_ALIGNED`].
    Curve {
        cubics: u32,
        segments: u32,
        rate: f64,
        table: u32,
    },
}

/// What an animated transform does to its parent's matrix at one time.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Motion {
    /// A curve without align: a move by this vector (`eval::translated`).
    Move(Vec3),
    /// A rotation or an aligned frame (`eval::mul_affine`).
    Matrix(Mat4),
}

impl Motion {
    #[inline(always)]
    fn apply(self, m: Mat4) -> Mat4 {
        match self {
            Motion::Move(v) => translated(m, v),
            Motion::Matrix(a) => mul_affine(m, a),
        }
    }
}

/// An animated transform repeated by at least this many operations is
/// worked out once per frame. The shared ones are worked out on one thread
/// before the tree is shared out, so a transform must save more than it
/// holds up: at four uses, at most a quarter of the animated work moves
/// there.
const SHARE_MIN: usize = 4;

const NOT_ALIGNED: u32 = u32::MAX;

/// One model of a node: its index there and its look.
#[derive(Debug, Clone, Copy)]
struct ModelRef {
    index: u32,
    look: u32,
}

/// A parent's world matrix and whether it is rigid (see `eval::walk`).
pub(crate) type World = (Mat4, bool);

impl Program {
    /// Compiles `scene`'s tree, visiting exactly what `Scene::walk` visits:
    /// a node reachable twice is laid out twice, and at most as many visits
    /// as there are nodes are made.
    pub fn compile(scene: &Scene) -> Program {
        let mut b = Builder {
            scene,
            program: Program::default(),
            cubic_starts: HashMap::new(),
            table_slots: HashMap::new(),
            look_slots: HashMap::new(),
        };
        scene.visit_tree(&scene.roots, 1, |id, _, depth| {
            b.item(id, depth);
            depth + 1
        });
        let mut program = b.program;
        program.share_repeats();
        // Grown by doubling: up to half of each is slack.
        program.items.shrink_to_fit();
        program.ops.shrink_to_fit();
        program.models.shrink_to_fit();
        program
    }

    /// Replaces every animated operation that at least [`SHARE_MIN`]
    /// operations repeat exactly with a reference to one shared copy.
    fn share_repeats(&mut self) {
        let mut uses: HashMap<AnimatedKey, (usize, Option<u32>)> = HashMap::new();
        for op in &self.ops {
            if let Op::Animated(i) = op {
                let a = &self.animated[*i as usize];
                uses.entry(AnimatedKey::of(a)).or_default().0 += 1;
            }
        }
        for op in &mut self.ops {
            let Op::Animated(i) = *op else { continue };
            let a = self.animated[i as usize];
            let (count, slot) = uses.entry(AnimatedKey::of(&a)).or_default();
            if *count < SHARE_MIN {
                continue;
            }
            let shared = &mut self.shared;
            let i = *slot.get_or_insert_with(|| {
                shared.push(a);
                shared.len() as u32 - 1
            });
            *op = Op::Shared(i);
        }
    }

    /// A stack of parents' world matrices deep enough for this program,
    /// with the identity at the bottom for the roots.
    pub fn stack(&self) -> Vec<World> {
        vec![(Mat4::IDENTITY, true); self.max_depth as usize + 1]
    }

    /// The shared animated transforms' values at `t`, for [`Program::run`].
    pub fn motions(&self, t: f32) -> Vec<Motion> {
        self.shared.iter().map(|&a| self.motion(a, t)).collect()
    }

    /// Evaluates `items` (a run of `self.items`) at `t` into `out`, which
    /// must hold exactly their instances; `motions` are
    /// [`Program::motions`] at `t`. `stack[d]` must hold the world of the
    /// nearest item at depth `d` before the run that the run's first items
    /// hang from.
    #[inline]
    pub fn run(
        &self,
        (t, motions): (f32, &[Motion]),
        items: &[Item],
        stack: &mut [World],
        out: &mut [Instance],
    ) {
        let mut at = 0;
        for item in items {
            let d = item.depth as usize;
            let world = self.world(item, stack[d - 1], (t, motions));
            stack[d] = world;
            let models = &self.models[item.models.0 as usize..item.models.1 as usize];
            if models.is_empty() {
                continue;
            }
            let (world, rigid) = world;
            for (slot, m) in out[at..at + models.len()].iter_mut().zip(models) {
                let look = &self.looks[m.look as usize];
                *slot = Instance {
                    node: item.node,
                    model: m.index,
                    mesh: look.mesh,
                    texture: look.texture,
                    material: look.material,
                    material_source: look.material_source,
                    world,
                    rigid,
                };
            }
            at += models.len();
        }
    }

    /// One item's world matrix from its parent's: `Scene::node_world`.
    #[inline(always)]
    pub fn world(
        &self,
        item: &Item,
        (parent, parent_rigid): World,
        (t, motions): (f32, &[Motion]),
    ) -> World {
        let mut m = parent;
        for op in &self.ops[item.ops.0 as usize..item.ops.1 as usize] {
            m = match *op {
                Op::Translate(v) => translated(m, v),
                Op::Matrix(i) => mul_affine(m, self.matrices[i as usize]),
                Op::Animated(i) => self.motion(self.animated[i as usize], t).apply(m),
                Op::Shared(i) => motions[i as usize].apply(m),
            };
        }
        if m.is_finite() {
            (m, parent_rigid && item.rigid)
        } else {
            (parent, parent_rigid)
        }
    }

    /// What an animated transform does at `t`: `Scene::compose`.
    #[inline(always)]
    fn motion(&self, a: Animated, t: f32) -> Motion {
        match a {
            Animated::RotateTimed { rate, axis } => {
                Motion::Matrix(animation::timed_rotation_at(t, rate, axis))
            }
            Animated::Curve {
                cubics,
                segments,
                rate,
                table,
            } => {
                let u = animation::loop_fraction_at(t, rate);
                let (pos, der) = if segments == 0 {
                    (Vec3A::ZERO, Vec3A::ZERO)
                } else {
                    let (seg, local) = animation::segment_at(segments as usize, u);
                    animation::on_segment(&self.cubics[cubics as usize + seg], local)
                };
                if table == NOT_ALIGNED {
                    return Motion::Move(pos.into());
                }
                let (x, y) = self.tables[table as usize].frame_at(u, der);
                Motion::Matrix(animation::aligned_matrix(pos, x, y))
            }
        }
    }

    /// Resizes `out` to this program's instances (their values are
    /// overwritten by [`Program::run`]).
    pub fn size(&self, out: &mut Vec<Instance>) {
        if out.len() != self.instances {
            out.clear();
            out.resize(self.instances, PLACEHOLDER);
        }
    }

    /// Every instance at `t`, in the walk's order, into `out`: the one
    /// evaluation the scene's instances get (the threads of
    /// `eval_parallel` run the same steps on parts of the tree).
    pub fn evaluate_into(&self, t: f32, out: &mut Vec<Instance>) {
        self.size(out);
        let motions = self.motions(t);
        self.run((t, &motions), &self.items, &mut self.stack(), out);
    }

    /// Calls `visit` with each item's node and its parent's world matrix at
    /// `t`, in the walk's order.
    pub fn parent_worlds(&self, t: f32, mut visit: impl FnMut(NodeId, Mat4)) {
        let motions = self.motions(t);
        let mut stack = self.stack();
        for item in &self.items {
            let d = item.depth as usize;
            let parent = stack[d - 1];
            visit(item.node, parent.0);
            stack[d] = self.world(item, parent, (t, &motions));
        }
    }

    /// About how much evaluating the tree once costs, in matrix products:
    /// one per instance, three per animated transform worked out per node
    /// (a shared one is worked out once a frame, then multiplied in like a
    /// still one). Decides whether a second thread pays.
    pub fn work(&self) -> usize {
        self.instances + 3 * (self.inline_animated() + self.shared.len())
    }

    /// Animated transforms worked out once per frame and shared.
    pub fn shared_count(&self) -> usize {
        self.shared.len()
    }

    /// Animated operations worked out for their own node.
    pub fn inline_animated(&self) -> usize {
        self.ops
            .iter()
            .filter(|op| matches!(op, Op::Animated(_)))
            .count()
    }
}

/// Compile-time state: the program so far and what it has already made.
struct Builder<'a> {
    scene: &'a Scene,
    program: Program,
    /// Where each distinct curve's cubics start, by the points' exact bits.
    cubic_starts: HashMap<Vec<[u32; 3]>, u32>,
    /// Program table by the scene's table (its address) or, for a scene
    /// without one, by the curve's exact bits.
    table_slots: HashMap<TableKey, u32>,
    /// Where each distinct look is in the program's looks.
    look_slots: HashMap<LookKey, u32>,
}

/// An animated transform by the exact bits of what it is made of: curves
/// with identical points share their cubics and tables, so those indices
/// stand for the points.
#[derive(Debug, PartialEq, Eq, Hash)]
enum AnimatedKey {
    Rotate(u64, [u32; 3]),
    Curve(u32, u32, u64, u32),
}

impl AnimatedKey {
    fn of(a: &Animated) -> Self {
        match *a {
            Animated::RotateTimed { rate, axis } => {
                AnimatedKey::Rotate(rate.to_bits(), axis.to_array().map(f32::to_bits))
            }
            Animated::Curve {
                cubics,
                segments,
                rate,
                table,
            } => AnimatedKey::Curve(cubics, segments, rate.to_bits(), table),
        }
    }
}

#[derive(Debug, PartialEq, Eq, Hash)]
enum TableKey {
    Scene(usize),
    Points(Vec<[u32; 3]>, bool),
}

impl Builder<'_> {
    fn item(&mut self, id: NodeId, depth: u32) {
        let node = &self.scene.nodes[id.0 as usize];
        let ops_start = self.program.ops.len() as u32;
        for (j, tr) in node.transforms.iter().enumerate() {
            let op = self.op(id, j, tr);
            self.program.ops.push(op);
        }
        let models_start = self.program.models.len() as u32;
        for (i, m) in node.models.iter().enumerate() {
            let look = self.look(Look {
                mesh: m.mesh,
                texture: m.texture,
                material: *m.material,
                material_source: m.material_source,
            });
            self.program.models.push(ModelRef {
                index: i as u32,
                look,
            });
        }
        self.program.instances += node.models.len();
        self.program.max_depth = self.program.max_depth.max(depth);
        self.program.items.push(Item {
            node: id,
            depth,
            ops: (ops_start, self.program.ops.len() as u32),
            models: (models_start, self.program.models.len() as u32),
            rigid: node.transforms.iter().all(is_rigid),
        });
    }

    fn op(&mut self, id: NodeId, j: usize, tr: &Transform) -> Op {
        match tr {
            Transform::Translate(v) => Op::Translate(*v),
            Transform::Scale(v) => self.matrix(Mat4::from_scale(*v)),
            Transform::Rotate { angle_deg, axis } => {
                self.matrix(animation::rotation(*angle_deg, *axis))
            }
            Transform::RotateTimed { period, axis } => self.animated(Animated::RotateTimed {
                rate: animation::loop_rate(*period),
                axis: *axis,
            }),
            Transform::CatmullRom {
                points,
                period,
                align,
                fixed_up,
            } => {
                let curve = Animated::Curve {
                    cubics: self.cubics(points),
                    segments: points.len() as u32,
                    rate: animation::loop_rate(*period),
                    table: if *align {
                        self.table(id, j, points, *fixed_up)
                    } else {
                        NOT_ALIGNED
                    },
                };
                self.animated(curve)
            }
        }
    }

    /// The index of `look` in the program's looks, added if it is new;
    /// the last one is tried first, as neighbours mostly look alike.
    fn look(&mut self, look: Look) -> u32 {
        let looks = &mut self.program.looks;
        if let Some(last) = looks.last()
            && last.key() == look.key()
        {
            return looks.len() as u32 - 1;
        }
        *self.look_slots.entry(look.key()).or_insert_with(|| {
            looks.push(look);
            looks.len() as u32 - 1
        })
    }

    fn animated(&mut self, a: Animated) -> Op {
        self.program.animated.push(a);
        Op::Animated(self.program.animated.len() as u32 - 1)
    }

    fn matrix(&mut self, m: Mat4) -> Op {
        self.program.matrices.push(m);
        Op::Matrix(self.program.matrices.len() as u32 - 1)
    }

    fn cubics(&mut self, points: &[Vec3]) -> u32 {
        let cubics = &mut self.program.cubics;
        *self.cubic_starts.entry(bits(points)).or_insert_with(|| {
            let start = cubics.len() as u32;
            cubics.extend(
                (0..points.len())
                    .map(|seg| animation::segment_cubic(animation::segment_points(points, seg))),
            );
            start
        })
    }

    /// The up table `Scene::transform_matrix` would use: the loader's, or
    /// (a scene built by hand) one built from the points.
    fn table(&mut self, id: NodeId, j: usize, points: &[Vec3], fixed_up: bool) -> u32 {
        let found = self.scene.animation.get(id, j as u32);
        let key = match found {
            Some(table) => TableKey::Scene(std::ptr::from_ref(table) as usize),
            None => TableKey::Points(bits(points), fixed_up),
        };
        let tables = &mut self.program.tables;
        *self.table_slots.entry(key).or_insert_with(|| {
            tables.push(
                found
                    .cloned()
                    .unwrap_or_else(|| UpTable::for_curve(points, fixed_up)),
            );
            tables.len() as u32 - 1
        })
    }
}

/// A curve's points as exact bits, so only identical curves share.
fn bits(points: &[Vec3]) -> Vec<[u32; 3]> {
    points
        .iter()
        .map(|p| p.to_array().map(f32::to_bits))
        .collect()
}

#[cfg(test)]
#[path = "eval_program_tests.rs"]
mod tests;

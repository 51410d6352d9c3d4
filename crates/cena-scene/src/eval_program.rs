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
//! Every step repeats the walk's arithmetic (`eval::translated`,
//! `eval::mul_affine`, `animation::on_segment`, `UpTable::frame_at`, …),
//! so the two give the same bits, which the tests check.

use std::collections::HashMap;

use glam::{Mat4, Vec3, Vec3A};

use crate::animation::{self, UpTable};
use crate::eval::{is_rigid, mul_affine, translated};
use crate::model::{Instance, Material, MeshId, NodeId, Scene, TextureId, Transform};

/// A compiled copy of a scene's tree, made by [`Program::compile`].
#[derive(Debug, Clone, Default)]
pub(crate) struct Program {
    /// One per node visit, in the walk's order (depth first, document order).
    pub items: Vec<Item>,
    ops: Vec<Op>,
    /// Still rotations and scales, multiplied out at compile time.
    matrices: Vec<Mat4>,
    /// Segment cubics of every distinct curve (`animation::segment_cubic`).
    cubics: Vec<[Vec3A; 4]>,
    /// Up tables of the aligned curves, one per distinct curve.
    tables: Vec<UpTable>,
    models: Vec<ModelRef>,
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
    /// `rate`: turns per second (`animation::loop_rate`).
    RotateTimed {
        rate: f64,
        axis: Vec3,
    },
    /// A closed Catmull-Rom loop of `segments` segments whose cubics start at
    /// `cubics`; aligned when `table` is not [`NOT_ALIGNED`].
    Curve {
        cubics: u32,
        segments: u32,
        rate: f64,
        table: u32,
    },
}

const NOT_ALIGNED: u32 = u32::MAX;

/// What an instance of a model copies.
#[derive(Debug, Clone, Copy)]
struct ModelRef {
    index: u32,
    mesh: MeshId,
    texture: Option<TextureId>,
    material: Material,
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
        };
        scene.visit_tree(&scene.roots, 1, |id, _, depth| {
            b.item(id, depth);
            depth + 1
        });
        b.program
    }

    /// A stack of parents' world matrices deep enough for this program,
    /// with the identity at the bottom for the roots.
    pub fn stack(&self) -> Vec<World> {
        vec![(Mat4::IDENTITY, true); self.max_depth as usize + 1]
    }

    /// Evaluates `items` (a run of `self.items`) at `t` into `out`, which
    /// must hold exactly their instances. `stack[d]` must hold the world
    /// of the nearest item at depth `d` before the run that the run's
    /// first items hang from.
    #[inline]
    pub fn run(&self, t: f32, items: &[Item], stack: &mut [World], out: &mut [Instance]) {
        let mut at = 0;
        for item in items {
            let d = item.depth as usize;
            let world = self.world(item, stack[d - 1], t);
            stack[d] = world;
            let models = &self.models[item.models.0 as usize..item.models.1 as usize];
            if models.is_empty() {
                continue;
            }
            let (world, rigid) = world;
            for (slot, m) in out[at..at + models.len()].iter_mut().zip(models) {
                *slot = Instance {
                    node: item.node,
                    model: m.index,
                    mesh: m.mesh,
                    texture: m.texture,
                    material: m.material,
                    world,
                    rigid,
                };
            }
            at += models.len();
        }
    }

    /// One item's world matrix from its parent's: `Scene::node_world`.
    #[inline(always)]
    pub fn world(&self, item: &Item, (parent, parent_rigid): World, t: f32) -> World {
        let mut m = parent;
        for op in &self.ops[item.ops.0 as usize..item.ops.1 as usize] {
            m = match *op {
                Op::Translate(v) => translated(m, v),
                Op::Matrix(i) => mul_affine(m, self.matrices[i as usize]),
                Op::RotateTimed { rate, axis } => {
                    mul_affine(m, animation::timed_rotation_at(t, rate, axis))
                }
                Op::Curve {
                    cubics,
                    segments,
                    rate,
                    table,
                } => self.curve(m, t, (cubics, segments, rate, table)),
            };
        }
        if m.is_finite() {
            (m, parent_rigid && item.rigid)
        } else {
            (parent, parent_rigid)
        }
    }

    /// `m` times a curve's matrix at `t`: `Scene::compose` for a Catmull-Rom.
    #[inline(always)]
    fn curve(
        &self,
        m: Mat4,
        t: f32,
        (cubics, segments, rate, table): (u32, u32, f64, u32),
    ) -> Mat4 {
        let u = animation::loop_fraction_at(t, rate);
        let (pos, der) = if segments == 0 {
            (Vec3A::ZERO, Vec3A::ZERO)
        } else {
            let (seg, local) = animation::segment_at(segments as usize, u);
            animation::on_segment(&self.cubics[cubics as usize + seg], local)
        };
        if table == NOT_ALIGNED {
            return translated(m, pos.into());
        }
        let (x, y) = self.tables[table as usize].frame_at_a(u, der);
        mul_affine(m, animation::aligned_matrix_a(pos, x, y))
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
}

#[derive(Debug, PartialEq, Eq, Hash)]
enum TableKey {
    Scene(usize),
    Points(Vec<[u32; 3]>),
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
        self.program
            .models
            .extend(node.models.iter().enumerate().map(|(i, m)| ModelRef {
                index: i as u32,
                mesh: m.mesh,
                texture: m.texture,
                material: m.material,
            }));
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
            Transform::RotateTimed { period, axis } => Op::RotateTimed {
                rate: animation::loop_rate(*period),
                axis: *axis,
            },
            Transform::CatmullRom {
                points,
                period,
                align,
            } => Op::Curve {
                cubics: self.cubics(points),
                segments: points.len() as u32,
                rate: animation::loop_rate(*period),
                table: if *align {
                    self.table(id, j, points)
                } else {
                    NOT_ALIGNED
                },
            },
        }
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
    fn table(&mut self, id: NodeId, j: usize, points: &[Vec3]) -> u32 {
        let found = self.scene.animation.get(id, j as u32);
        let key = match found {
            Some(table) => TableKey::Scene(std::ptr::from_ref(table) as usize),
            None => TableKey::Points(bits(points)),
        };
        let tables = &mut self.program.tables;
        *self.table_slots.entry(key).or_insert_with(|| {
            tables.push(found.cloned().unwrap_or_else(|| UpTable::build(points)));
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

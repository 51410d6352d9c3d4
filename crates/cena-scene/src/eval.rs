//! Evaluating the scene graph at a time: world matrices of every model
//! instance, and the curves for drawing animation paths.
//!
//! Traversal uses an explicit stack, so a scene nested thousands of groups
//! deep does not overflow the thread's stack.

use glam::{DMat3, Mat3, Mat4, Vec3, Vec4};

use crate::animation::{self, UpTable};
use crate::eval_program::Program;
use crate::model::{Instance, Node, NodeId, Scene, Transform};

/// Samples per closed curve in [`Curve::points`].
pub const CURVE_SAMPLES: usize = 100;

/// A Catmull-Rom path ready to draw: its samples and control points are in
/// the coordinates of `parent_world` (the matrix in effect just before the
/// curve's translate).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// The group whose transforms hold the curve's timed translate.
    pub node: NodeId,
    /// Those coordinates to world ones at the curve's time: the enclosing
    /// groups' transforms and the node's own before the curve's, outermost
    /// first. Apply it to `points` and `control` to draw them in the scene.
    pub parent_world: Mat4,
    /// A closed loop of [`CURVE_SAMPLES`] points (the last joins the first).
    pub points: Vec<Vec3>,
    /// The control points as written (the [`Transform::CatmullRom`]'s
    /// `points`, in order), which the loop passes through.
    pub control: Vec<Vec3>,
}

impl Scene {
    /// Every model instance's world matrix (and whether it is rigid, which
    /// gives its normal matrix: [`Instance::normal_matrix`]) at time `t`
    /// seconds,
    /// in document order.
    pub fn world_transforms(&self, t: f32) -> Vec<Instance> {
        let mut out = Vec::new();
        self.world_transforms_into(t, &mut out);
        out
    }

    /// Like [`Scene::world_transforms`], reusing `out`'s allocation. The
    /// tree is compiled for each call (`eval_program`); to evaluate a scene
    /// frame after frame, keep an [`crate::EvalPlan`] and use
    /// [`Scene::world_transforms_parallel`].
    pub fn world_transforms_into(&self, t: f32, out: &mut Vec<Instance>) {
        Program::compile(self).evaluate_into(t, out);
    }

    /// The animation paths at time `t`, one per Catmull-Rom translate.
    pub fn curves(&self, t: f32) -> Vec<Curve> {
        let mut curves = Vec::new();
        Program::compile(self).parent_worlds(t, |id, parent| {
            let Some(node) = self.nodes.get(id.0 as usize) else {
                return;
            };
            let mut m = parent;
            for (j, tr) in node.transforms.iter().enumerate() {
                if let Transform::CatmullRom { points, .. } = tr {
                    curves.push(Curve {
                        node: id,
                        parent_world: m,
                        points: animation::sample_loop(points, CURVE_SAMPLES),
                        control: points.clone(),
                    });
                }
                m = finite_or(m * self.transform_matrix(id, j, tr, t), m);
            }
        });
        curves
    }

    /// The local matrix of one node at `t`: its transforms multiplied left
    /// to right in document order (OpenGL's post-multiplication).
    pub fn local_matrix(&self, id: NodeId, t: f32) -> Mat4 {
        let Some(node) = self.nodes.get(id.0 as usize) else {
            return Mat4::IDENTITY;
        };
        let mut transforms = node.transforms.iter().enumerate();
        // Identity × the first matrix is the first matrix: skip that product.
        let first = match transforms.next() {
            Some((j, tr)) => self.transform_matrix(id, j, tr, t),
            None => return Mat4::IDENTITY,
        };
        transforms.fold(first, |m, (j, tr)| self.compose(m, id, j, tr, t))
    }

    /// `m` times one transform's matrix at `t`. A translation (written, or
    /// along a curve without align) only changes the last column.
    /// `eval_program` repeats these exact steps, so both give the same bits.
    #[inline(always)]
    fn compose(&self, m: Mat4, id: NodeId, index: usize, tr: &Transform, t: f32) -> Mat4 {
        match tr {
            Transform::Translate(v) => translated(m, *v),
            Transform::CatmullRom {
                points,
                period,
                align: false,
                ..
            } => translated(
                m,
                animation::catmull_rom(points, animation::loop_fraction(t, *period)).0,
            ),
            _ => mul_affine(m, self.transform_matrix(id, index, tr, t)),
        }
    }

    /// One transform's matrix at `t`.
    #[inline(always)]
    fn transform_matrix(&self, id: NodeId, index: usize, tr: &Transform, t: f32) -> Mat4 {
        match tr {
            Transform::Translate(v) => Mat4::from_translation(*v),
            Transform::Scale(v) => Mat4::from_scale(*v),
            Transform::Rotate { angle_deg, axis } => animation::rotation(*angle_deg, *axis),
            Transform::RotateTimed { period, axis } => animation::timed_rotation(t, *period, *axis),
            Transform::CatmullRom {
                points,
                period,
                align,
                fixed_up,
            } => {
                let u = animation::loop_fraction(t, *period);
                let (pos, der) = animation::catmull_rom(points, u);
                if !*align {
                    return Mat4::from_translation(pos);
                }
                let (x, y) = match self.animation.get(id, index as u32) {
                    Some(table) => table.frame_at(u, der.into()),
                    None => UpTable::for_curve(points, *fixed_up).frame_at(u, der.into()),
                };
                animation::aligned_matrix(pos.into(), x, y)
            }
        }
    }

    /// The test oracle of evaluation: every instance at `t` by walking the
    /// tree as the loader built it, which the compiled program
    /// (`eval_program`, the one production path) must match bit for bit.
    #[cfg(test)]
    pub(crate) fn walk_instances(&self, t: f32) -> Vec<Instance> {
        let mut out = Vec::new();
        self.walk_from(
            t,
            &self.roots,
            (Mat4::IDENTITY, true),
            |id, node, _, world, rigid| {
                out.extend(Self::node_instances(id, node, world, rigid));
            },
        );
        out
    }

    /// Visits every reachable node once, depth first in document order,
    /// with its parent's world matrix and its own (the walk of the test
    /// oracle). `rigid` says the world matrix is made only of
    /// translations, rotations, aligned frames and unit scales (up to
    /// sign), so its upper 3×3 is orthonormal.
    #[cfg(test)]
    pub(crate) fn walk_from(
        &self,
        t: f32,
        roots: &[NodeId],
        parent: (Mat4, bool),
        mut visit: impl FnMut(NodeId, &Node, Mat4, Mat4, bool),
    ) {
        // Each node carries the slot of its parent's world matrix in
        // `worlds` (4 bytes, not 80): a group of thousands of children
        // stores its matrix once instead of once per child.
        let mut worlds: Vec<(Mat4, bool)> = vec![parent];
        self.visit_tree(roots, 0, |id, node, slot| {
            let parent = worlds[slot as usize];
            let (world, rigid) = self.node_world(id, node, parent, t);
            visit(id, node, parent.0, world, rigid);
            if node.children.is_empty() {
                return slot;
            }
            worlds.push((world, rigid));
            worlds.len() as u32 - 1
        });
    }

    /// Visits the nodes under `roots` depth first in document order, the
    /// one order every evaluation uses (the compiled program lays its items
    /// out by it): ids out of range are skipped, and a scene built by hand
    /// that shares or loops nodes stays finite, as at most as many visits
    /// as there are nodes are made. Each node gets the tag its parent's
    /// `visit` returned (`root_tag` for the roots).
    pub(crate) fn visit_tree(
        &self,
        roots: &[NodeId],
        root_tag: u32,
        mut visit: impl FnMut(NodeId, &Node, u32) -> u32,
    ) {
        let mut stack: Vec<(NodeId, u32)> = roots.iter().rev().map(|&r| (r, root_tag)).collect();
        let mut budget = self.nodes.len();
        while let Some((id, tag)) = stack.pop() {
            let Some(node) = self.nodes.get(id.0 as usize) else {
                continue;
            };
            if budget == 0 {
                break;
            }
            budget -= 1;
            let child_tag = visit(id, node, tag);
            stack.extend(node.children.iter().rev().map(|&c| (c, child_tag)));
        }
    }

    /// One node's world matrix and rigidity from its parent's. Each
    /// transform multiplies onto the parent's matrix directly (one product
    /// fewer per node than building the local matrix first; the same up to
    /// rounding order). A matrix that is not finite falls back to the
    /// parent's.
    #[cfg(test)]
    pub(crate) fn node_world(
        &self,
        id: NodeId,
        node: &Node,
        (parent, parent_rigid): (Mat4, bool),
        t: f32,
    ) -> (Mat4, bool) {
        let world = node
            .transforms
            .iter()
            .enumerate()
            .fold(parent, |m, (j, tr)| self.compose(m, id, j, tr, t));
        if world.is_finite() {
            (world, parent_rigid && node.transforms.iter().all(is_rigid))
        } else {
            (parent, parent_rigid)
        }
    }

    /// The instances of `node`'s models given its world matrix, in order.
    #[cfg(test)]
    pub(crate) fn node_instances(
        id: NodeId,
        node: &Node,
        world: Mat4,
        rigid: bool,
    ) -> impl Iterator<Item = Instance> + '_ {
        node.models.iter().enumerate().map(move |(i, m)| Instance {
            node: id,
            model: i as u32,
            mesh: m.mesh,
            texture: m.texture,
            material: *m.material,
            material_source: m.material_source,
            world,
            rigid,
        })
    }
}

/// `m` times a translation by `v`: only the last column changes, to
/// `m · (v, 1)`, exactly the column the full product would give, for a
/// quarter of the work.
#[inline(always)]
pub(crate) fn translated(m: Mat4, v: Vec3) -> Mat4 {
    Mat4::from_cols(m.x_axis, m.y_axis, m.z_axis, m * v.extend(1.0))
}

/// `m · a` for an `a` whose last row is (0, 0, 0, 1), as every transform's
/// matrix is: its first three columns have w = 0, so their products skip
/// `m`'s last column (equal to the full product up to the sign of a zero).
#[inline(always)]
pub(crate) fn mul_affine(m: Mat4, a: Mat4) -> Mat4 {
    let linear = |c: Vec4| m.x_axis * c.x + m.y_axis * c.y + m.z_axis * c.z;
    Mat4::from_cols(
        linear(a.x_axis),
        linear(a.y_axis),
        linear(a.z_axis),
        m * a.w_axis,
    )
}

/// Whether a transform keeps lengths and angles (its matrix's upper 3×3 is
/// orthonormal). A scale counts only when every factor is exactly ±1.
pub(crate) fn is_rigid(tr: &Transform) -> bool {
    match tr {
        Transform::Scale(v) => v.abs() == Vec3::ONE,
        _ => true,
    }
}

/// `m` if every entry is finite, else `fallback`: extreme but finite scales
/// can overflow f32 when nested, and a NaN matrix would blank the frame.
fn finite_or(m: Mat4, fallback: Mat4) -> Mat4 {
    if m.is_finite() { m } else { fallback }
}

/// The inverse-transpose of `world`'s upper 3×3, for transforming normals.
///
/// Computed as the cofactor matrix over the determinant, in f64. A singular
/// matrix (a scale of 0 flattens the model) has no inverse, but its cofactor
/// matrix still maps normals sensibly (a model flattened onto a plane gets
/// that plane's normal), so we scale the cofactors to unit size instead.
/// Only a matrix of rank below 2 falls back to the identity.
pub fn normal_matrix(world: Mat4) -> Mat3 {
    // Fast path for the common well-conditioned matrix (rotations, sane
    // scales): f32 is exact enough there, and this runs once per instance
    // per frame.
    let m = Mat3::from_mat4(world);
    let cof = Mat3::from_cols(
        m.y_axis.cross(m.z_axis),
        m.z_axis.cross(m.x_axis),
        m.x_axis.cross(m.y_axis),
    );
    let det = m.x_axis.dot(cof.x_axis);
    let largest = cof
        .x_axis
        .abs()
        .max(cof.y_axis.abs())
        .max(cof.z_axis.abs())
        .max_element();
    if det.is_finite()
        && largest > 1e-12
        && largest < 1e12
        // |det| > 1e-3 · largest^1.5, squared to spare a square root.
        && det * det > 1e-6 * largest * largest * largest
    {
        let out = cof * (1.0 / det);
        if out.is_finite() {
            return out;
        }
    }
    normal_matrix_f64(world)
}

/// The careful path of [`normal_matrix`], for singular and extreme matrices.
fn normal_matrix_f64(world: Mat4) -> Mat3 {
    let m = Mat3::from_mat4(world).as_dmat3();
    let cof = DMat3::from_cols(
        m.y_axis.cross(m.z_axis),
        m.z_axis.cross(m.x_axis),
        m.x_axis.cross(m.y_axis),
    );
    let det = m.x_axis.dot(cof.x_axis);
    let largest = cof
        .to_cols_array()
        .iter()
        .fold(0.0f64, |a, v| a.max(v.abs()));
    let scaled = if det.abs() > 1e-12 * largest.max(1e-300) && det.is_finite() {
        cof * (1.0 / det)
    } else if largest > 0.0 && largest.is_finite() {
        cof * (1.0 / largest)
    } else {
        return Mat3::IDENTITY;
    };
    let out = scaled.as_mat3();
    if out.is_finite() {
        out
    } else {
        (cof * (1.0 / largest)).as_mat3()
    }
}

#[cfg(test)]
#[path = "eval_tests.rs"]
mod tests;

//! Evaluating a big scene on several threads, with the same result, in the
//! same order, as [`Scene::world_transforms_into`].
//!
//! An [`EvalPlan`] is made once per scene: it counts the instances under
//! every node, then cuts the tree into a small top part, evaluated first on
//! the calling thread, and subtrees below it, each of which fills its own
//! stretch of the output (document order fixes where every instance goes,
//! so no merging is needed). The stretches are shared out in contiguous,
//! equal-sized runs between scoped threads. A scene that is not a tree (a
//! hand-built one sharing a node) or is too small to pay for a thread is
//! evaluated serially.

use std::num::NonZeroUsize;

use glam::{Mat3, Mat4};

use crate::model::{Instance, MeshId, NodeId, Scene};

/// Below this many instances a frame is evaluated on one thread: a thread
/// costs tens of microseconds to start, a few thousand instances' worth.
pub const PARALLEL_MIN_INSTANCES: usize = 16_384;

/// Subtrees per thread: enough that uneven subtrees still share out evenly.
const TASKS_PER_THREAD: usize = 8;

/// How [`Scene::world_transforms_parallel`] splits one scene.
#[derive(Debug, Clone, Default)]
pub struct EvalPlan {
    /// The scene's node count when planned (a changed scene is evaluated
    /// serially rather than trusted).
    nodes: usize,
    /// Instances in the whole scene.
    total: usize,
    /// Nodes evaluated first, in document order, with the index in this
    /// list of their parent (`None` for a root) and where their own models'
    /// instances go.
    top: Vec<TopNode>,
    /// Subtrees below `top`, in document order.
    tasks: Vec<Task>,
    /// Runs of consecutive tasks, one per thread.
    runs: Vec<std::ops::Range<usize>>,
}

#[derive(Debug, Clone, Copy)]
struct TopNode {
    id: NodeId,
    parent: Option<u32>,
    offset: usize,
}

#[derive(Debug, Clone, Copy)]
struct Task {
    root: NodeId,
    parent: Option<u32>,
    offset: usize,
    count: usize,
}

impl EvalPlan {
    /// Threads this plan uses (1: serial).
    pub fn threads(&self) -> usize {
        self.runs.len().max(1)
    }
}

impl Scene {
    /// A plan for evaluating this scene on up to `threads` threads
    /// (`None`: as many as the machine has).
    pub fn eval_plan(&self, threads: Option<NonZeroUsize>) -> EvalPlan {
        let threads = threads
            .or_else(|| std::thread::available_parallelism().ok())
            .map_or(1, NonZeroUsize::get);
        self.plan_with(threads, PARALLEL_MIN_INSTANCES)
    }

    /// [`Scene::eval_plan`] for `threads` threads, serial below
    /// `min_instances`.
    fn plan_with(&self, threads: usize, min_instances: usize) -> EvalPlan {
        let mut plan = EvalPlan {
            nodes: self.nodes.len(),
            ..EvalPlan::default()
        };
        let Some(counts) = self.subtree_counts() else {
            return plan;
        };
        plan.total = self.roots.iter().map(|r| counts[r.0 as usize]).sum();
        if threads < 2 || plan.total < min_instances {
            return plan;
        }
        // Split every subtree bigger than a task's share, top down.
        let share = plan.total.div_ceil(threads * TASKS_PER_THREAD).max(1);
        let mut offset = 0;
        let mut stack: Vec<(NodeId, Option<u32>)> =
            self.roots.iter().rev().map(|&r| (r, None)).collect();
        while let Some((id, parent)) = stack.pop() {
            let node = &self.nodes[id.0 as usize];
            let count = counts[id.0 as usize];
            if count == 0 {
                continue;
            }
            if count <= share || node.children.is_empty() {
                plan.tasks.push(Task {
                    root: id,
                    parent,
                    offset,
                    count,
                });
                offset += count;
                continue;
            }
            let own = plan.top.len() as u32;
            plan.top.push(TopNode { id, parent, offset });
            offset += node.models.len();
            stack.extend(node.children.iter().rev().map(|&c| (c, Some(own))));
        }
        plan.runs = share_out(&plan.tasks, threads);
        plan
    }

    /// Instances under each node, models of the node included; `None` when
    /// a node is reachable twice (not a tree) or an id is out of range.
    fn subtree_counts(&self) -> Option<Vec<usize>> {
        let n = self.nodes.len();
        let mut counts = vec![0usize; n];
        let mut seen = vec![false; n];
        let mut order = Vec::with_capacity(n);
        let mut stack: Vec<NodeId> = self.roots.clone();
        while let Some(id) = stack.pop() {
            let i = id.0 as usize;
            if i >= n || std::mem::replace(&mut seen[i], true) {
                return None;
            }
            order.push(i);
            stack.extend(self.nodes[i].children.iter().copied());
        }
        // Children come after their parent in `order`: sum back to front.
        for &i in order.iter().rev() {
            let node = &self.nodes[i];
            counts[i] = node.models.len()
                + node
                    .children
                    .iter()
                    .map(|c| counts[c.0 as usize])
                    .sum::<usize>();
        }
        Some(counts)
    }

    /// [`Scene::world_transforms_into`] on the threads of `plan` (made by
    /// [`Scene::eval_plan`] for this scene): the same instances in the same
    /// order. Falls back to one thread when the plan is serial or the scene
    /// has changed since it was made.
    pub fn world_transforms_parallel(&self, t: f32, plan: &EvalPlan, out: &mut Vec<Instance>) {
        if plan.runs.len() < 2
            || plan.nodes != self.nodes.len()
            || !self.fill_parallel(t, plan, out)
        {
            self.world_transforms_into(t, out);
        }
    }

    /// Fills `out` by `plan`; false where a subtree no longer holds the
    /// planned number of instances (the scene was edited).
    fn fill_parallel(&self, t: f32, plan: &EvalPlan, out: &mut Vec<Instance>) -> bool {
        out.resize(plan.total, PLACEHOLDER);
        let mut worlds: Vec<(Mat4, bool)> = Vec::with_capacity(plan.top.len());
        for top in &plan.top {
            let parent = top
                .parent
                .map_or((Mat4::IDENTITY, true), |p| worlds[p as usize]);
            let node = &self.nodes[top.id.0 as usize];
            let (world, rigid) = self.node_world(top.id, node, parent, t);
            worlds.push((world, rigid));
            let slots = out.get_mut(top.offset..top.offset + node.models.len());
            let Some(slots) = slots else { return false };
            for (slot, inst) in slots
                .iter_mut()
                .zip(Self::node_instances(top.id, node, world, rigid))
            {
                *slot = inst;
            }
        }
        // One slice per task, in order; the top nodes' slots lie between.
        let mut slices: Vec<&mut [Instance]> = Vec::with_capacity(plan.tasks.len());
        let mut rest: &mut [Instance] = out;
        let mut at = 0;
        for task in &plan.tasks {
            let Some(tail) = rest.get_mut(task.offset - at..) else {
                return false;
            };
            if tail.len() < task.count {
                return false;
            }
            let (mine, tail) = tail.split_at_mut(task.count);
            slices.push(mine);
            rest = tail;
            at = task.offset + task.count;
        }
        let worlds = &worlds;
        let run = |tasks: &[Task], slices: Vec<&mut [Instance]>| -> bool {
            tasks.iter().zip(slices).all(|(task, slice)| {
                let parent = task
                    .parent
                    .map_or((Mat4::IDENTITY, true), |p| worlds[p as usize]);
                self.fill_subtree(t, task.root, parent, slice)
            })
        };
        let mut slices = slices.into_iter();
        let mut work: Vec<(&[Task], Vec<&mut [Instance]>)> = plan
            .runs
            .iter()
            .map(|r| {
                (
                    &plan.tasks[r.clone()],
                    slices.by_ref().take(r.len()).collect(),
                )
            })
            .collect();
        let (first_tasks, first_slices) = work.remove(0);
        std::thread::scope(|s| {
            let handles: Vec<_> = work
                .into_iter()
                .map(|(tasks, slices)| s.spawn(move || run(tasks, slices)))
                .collect();
            let mine = run(first_tasks, first_slices);
            handles
                .into_iter()
                .fold(mine, |ok, h| h.join().unwrap_or(false) && ok)
        })
    }

    /// Evaluates the subtree of `root` into `slots`, which it must fill
    /// exactly.
    fn fill_subtree(
        &self,
        t: f32,
        root: NodeId,
        parent: (Mat4, bool),
        slots: &mut [Instance],
    ) -> bool {
        let mut at = 0;
        let mut overflow = false;
        self.walk_from(t, &[root], parent, |id, node, _parent, world, rigid| {
            for inst in Self::node_instances(id, node, world, rigid) {
                match slots.get_mut(at) {
                    Some(slot) => *slot = inst,
                    None => overflow = true,
                }
                at += 1;
            }
        });
        !overflow && at == slots.len()
    }
}

/// Filler for the output's slots before the threads overwrite them all.
const PLACEHOLDER: Instance = Instance {
    node: NodeId(0),
    model: 0,
    mesh: MeshId(0),
    texture: None,
    material: crate::model::Material {
        diffuse: glam::Vec3::ZERO,
        ambient: glam::Vec3::ZERO,
        specular: glam::Vec3::ZERO,
        emissive: glam::Vec3::ZERO,
        shininess: 0.0,
    },
    world: Mat4::IDENTITY,
    normal: Mat3::IDENTITY,
};

/// Contiguous runs of `tasks`, one per thread, of about equal instance
/// counts (empty runs dropped).
fn share_out(tasks: &[Task], threads: usize) -> Vec<std::ops::Range<usize>> {
    let total: usize = tasks.iter().map(|t| t.count).sum();
    let mut runs = Vec::with_capacity(threads);
    let mut start = 0;
    let mut done = 0;
    for k in 1..=threads {
        let goal = total * k / threads;
        let mut end = start;
        while end < tasks.len() && (done < goal || k == threads) {
            done += tasks[end].count;
            end += 1;
        }
        if end > start {
            runs.push(start..end);
        }
        start = end;
    }
    runs
}

#[cfg(test)]
#[path = "eval_parallel_tests.rs"]
mod tests;

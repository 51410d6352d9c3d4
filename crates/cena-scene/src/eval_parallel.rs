//! Evaluating a big scene on several threads, with the same result, in the
//! same order, as [`Scene::world_transforms_into`].
//!
//! An [`EvalPlan`] is made once per scene: it compiles the tree
//! (`eval_program`), counts the instances under every item, then cuts the
//! tree into a small top part, evaluated first on the calling thread, and
//! subtrees below it, each of which fills its own stretch of the output
//! (document order fixes where every instance goes, so no merging is
//! needed). The subtrees are cut into contiguous, equal-sized runs, a few
//! per thread, which the calling thread and rayon's persistent workers take
//! in turn; each run starts from a copy of the stack of parents' matrices
//! as the top part left it. A scene too small to pay for a second thread is
//! evaluated by the compiled program on one thread.

use std::num::NonZeroUsize;

use crate::eval_program::{Program, World};
use crate::model::{Instance, Scene};

/// Below this much work (`Program::work`: an instance's matrix product
/// and output is one unit, a curve or spin worked out for one node three)
/// a frame is evaluated on one thread: handing work to another thread and
/// waking it costs tens of microseconds, and on a busy 2-core machine the
/// wake-ups make the frame times uneven. The 4,096-sphere grid with its own
/// loop for every sphere (4,096 instances, 8,192 animated transforms: 28,672)
/// took 0.29 ms on two threads against 0.42 on one; on a shared loop (4,096:
/// its loops are worked out once per frame) one thread gave the steadier
/// and faster frame (median 0.60–0.66 ms against 0.72–0.88, evaluation and
/// preparation together).
pub const PARALLEL_MIN_WORK: usize = 16_384;

/// Subtrees per thread: enough that uneven subtrees still share out evenly.
const TASKS_PER_THREAD: usize = 8;

/// How [`Scene::world_transforms_parallel`] evaluates one scene: the
/// scene's tree compiled (`eval_program`), and how it splits between
/// threads.
///
/// A plan is a snapshot: it holds the scene's transforms and materials as
/// they were when planned. Plan again after editing the scene; a plan for a
/// scene whose node count has changed is not used at all.
#[derive(Clone, Default)]
pub struct EvalPlan {
    /// The scene's node count when planned.
    nodes: usize,
    program: Option<Program>,
    /// What the calling thread evaluates first, in order: the items above
    /// the threads' subtrees (each with where its instances go), and where
    /// the stack of parents' matrices is copied for the threads (`Snapshot`).
    top: Vec<Step>,
    /// Threads that share the runs.
    threads: usize,
    /// Pieces of work, a few per thread, each spans of consecutive
    /// subtrees; the threads take them in turn, so one that starts late
    /// (a worker woken late) takes fewer instead of holding the
    /// frame up.
    runs: Vec<Vec<Span>>,
}

/// Runs per thread.
const RUNS_PER_THREAD: usize = 4;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Step {
    Top { item: u32, offset: usize },
    Snapshot,
}

/// Consecutive subtrees that hang from items evaluated in the top part,
/// all below the same snapshot of the stack (nothing of the top part is
/// evaluated between them).
#[derive(Debug, Clone, PartialEq)]
struct Span {
    snapshot: u32,
    items: std::ops::Range<u32>,
    offset: usize,
    count: usize,
}

/// A subtree of the plan: its items, and its instances' place in the output.
#[derive(Debug, Clone, Copy)]
struct Task {
    snapshot: u32,
    items: (u32, u32),
    offset: usize,
    count: usize,
}

impl std::fmt::Debug for EvalPlan {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EvalPlan")
            .field("nodes", &self.nodes)
            .field("items", &self.program.as_ref().map(|p| p.items.len()))
            .field("top", &self.top)
            .field("runs", &self.runs)
            .finish()
    }
}

impl EvalPlan {
    /// Threads this plan uses (1: serial).
    pub fn threads(&self) -> usize {
        if self.runs.len() < 2 { 1 } else { self.threads }
    }

    /// Animated transforms worked out once per frame for every node that
    /// repeats them, and those worked out per node: how much of a frame's
    /// animation the plan shares (`cena bench` reports it).
    pub fn animated_transforms(&self) -> (usize, usize) {
        self.program
            .as_ref()
            .map_or((0, 0), |p| (p.shared_count(), p.inline_animated()))
    }

    /// Items of the tree evaluated on the calling thread before the others start.
    #[cfg(test)]
    fn top_items(&self) -> usize {
        self.top
            .iter()
            .filter(|s| matches!(s, Step::Top { .. }))
            .count()
    }
}

impl Scene {
    /// A plan for evaluating this scene on up to `threads` threads
    /// (`None`: as many as the machine has).
    pub fn eval_plan(&self, threads: Option<NonZeroUsize>) -> EvalPlan {
        let threads = threads
            .or_else(|| std::thread::available_parallelism().ok())
            .map_or(1, NonZeroUsize::get);
        self.plan_with(threads, PARALLEL_MIN_WORK)
    }

    /// [`Scene::eval_plan`] for `threads` threads, serial below
    /// `min_work` ([`PARALLEL_MIN_WORK`]).
    pub(crate) fn plan_with(&self, threads: usize, min_work: usize) -> EvalPlan {
        let program = Program::compile(self);
        let total = program.instances;
        let mut plan = EvalPlan {
            nodes: self.nodes.len(),
            ..EvalPlan::default()
        };
        if threads >= 2 && program.work() >= min_work {
            let tasks = split(
                &program,
                &mut plan.top,
                total.div_ceil(threads * TASKS_PER_THREAD),
            );
            plan.runs = share_out(&tasks, threads * RUNS_PER_THREAD);
            plan.threads = threads.min(plan.runs.len());
            if plan.runs.len() < 2 {
                plan.top.clear();
                plan.runs.clear();
            }
        }
        plan.program = Some(program);
        plan
    }

    /// [`Scene::world_transforms_into`] by `plan` (made by
    /// [`Scene::eval_plan`] for this scene, unchanged since): the same
    /// instances in the same order, bit for bit, on the plan's threads. A
    /// scene with more or fewer nodes than when planned is evaluated
    /// afresh ([`Scene::world_transforms_into`]).
    pub fn world_transforms_parallel(&self, t: f32, plan: &EvalPlan, out: &mut Vec<Instance>) {
        let Some(program) = plan
            .program
            .as_ref()
            .filter(|_| plan.nodes == self.nodes.len())
        else {
            self.world_transforms_into(t, out);
            return;
        };
        if plan.runs.len() < 2 {
            program.evaluate_into(t, out);
        } else {
            program.size(out);
            fill_parallel(program, t, plan, out);
        }
    }
}

/// Cuts the tree into a top part (pushed on `top`, with a snapshot before
/// each stretch of subtrees) and subtrees of at most `share` instances.
fn split(program: &Program, top: &mut Vec<Step>, share: usize) -> Vec<Task> {
    let items = &program.items;
    // Instances before each item, and where each item's subtree ends.
    let mut before = Vec::with_capacity(items.len() + 1);
    let mut sum = 0usize;
    for item in items {
        before.push(sum);
        sum += (item.models.1 - item.models.0) as usize;
    }
    before.push(sum);
    let mut ends = vec![items.len(); items.len()];
    let mut open: Vec<usize> = Vec::new();
    for (j, item) in items.iter().enumerate() {
        while let Some(&i) = open.last().filter(|&&i| items[i].depth >= item.depth) {
            ends[i] = j;
            open.pop();
        }
        open.push(j);
    }
    let share = share.max(1);
    let mut tasks = Vec::new();
    let mut snapshots = 0u32;
    let mut fresh = true;
    let mut i = 0;
    while i < items.len() {
        let end = ends[i];
        let count = before[end] - before[i];
        if count == 0 {
            i = end;
        } else if count <= share || end == i + 1 {
            if fresh {
                top.push(Step::Snapshot);
                snapshots += 1;
                fresh = false;
            }
            tasks.push(Task {
                snapshot: snapshots - 1,
                items: (i as u32, end as u32),
                offset: before[i],
                count,
            });
            i = end;
        } else {
            top.push(Step::Top {
                item: i as u32,
                offset: before[i],
            });
            fresh = true;
            i += 1;
        }
    }
    tasks
}

/// Evaluates the top part, then the runs on the calling thread and rayon's workers.
fn fill_parallel(program: &Program, t: f32, plan: &EvalPlan, out: &mut [Instance]) {
    let motions = program.motions(t);
    let at_t = (t, &motions[..]);
    let mut stack = program.stack();
    let mut snapshots: Vec<Vec<World>> = Vec::new();
    for step in &plan.top {
        match *step {
            Step::Top { item, offset } => {
                let item = std::slice::from_ref(&program.items[item as usize]);
                let n = (item[0].models.1 - item[0].models.0) as usize;
                program.run(at_t, item, &mut stack, &mut out[offset..offset + n]);
            }
            Step::Snapshot => snapshots.push(stack.clone()),
        }
    }
    // One output slice per span, in order; the top items' instances lie between.
    let mut work: Vec<Vec<(&Span, &mut [Instance])>> = Vec::with_capacity(plan.runs.len());
    let mut rest: &mut [Instance] = out;
    let mut at = 0;
    for run in &plan.runs {
        let mut mine = Vec::with_capacity(run.len());
        for span in run {
            let tail = std::mem::take(&mut rest).split_at_mut(span.offset - at).1;
            let (slice, tail) = tail.split_at_mut(span.count);
            mine.push((span, slice));
            rest = tail;
            at = span.offset + span.count;
        }
        work.push(mine);
    }
    let snapshots = &snapshots;
    let work = std::sync::Mutex::new(work.into_iter());
    let work = &work;
    let go = || {
        let mut stack = program.stack();
        // A poisoned lock means another thread panicked; stop taking work.
        while let Some(spans) = work.lock().ok().and_then(|mut w| w.next()) {
            for (span, slice) in spans {
                stack.copy_from_slice(&snapshots[span.snapshot as usize]);
                let items = &program.items[span.items.start as usize..span.items.end as usize];
                program.run(at_t, items, &mut stack, slice);
            }
        }
    };
    rayon::in_place_scope(|s| {
        for _ in 1..plan.threads {
            s.spawn(|_| go());
        }
        go();
    });
}

/// `count` contiguous runs of `tasks`, of about equal instance
/// counts (empty runs dropped), each as spans: consecutive tasks under the
/// same snapshot merged, as their items and instances are contiguous.
fn share_out(tasks: &[Task], count: usize) -> Vec<Vec<Span>> {
    let total: usize = tasks.iter().map(|t| t.count).sum();
    let mut runs = Vec::with_capacity(count);
    let mut start = 0;
    let mut done = 0;
    for k in 1..=count {
        let goal = total * k / count;
        let mut end = start;
        while end < tasks.len() && (done < goal || k == count) {
            done += tasks[end].count;
            end += 1;
        }
        if end > start {
            runs.push(spans(&tasks[start..end]));
        }
        start = end;
    }
    runs
}

fn spans(tasks: &[Task]) -> Vec<Span> {
    let mut spans: Vec<Span> = Vec::new();
    for task in tasks {
        match spans.last_mut() {
            Some(s) if s.snapshot == task.snapshot && s.items.end == task.items.0 => {
                s.items.end = task.items.1;
                s.count += task.count;
            }
            _ => spans.push(Span {
                snapshot: task.snapshot,
                items: task.items.0..task.items.1,
                offset: task.offset,
                count: task.count,
            }),
        }
    }
    spans
}

#[cfg(test)]
#[path = "eval_parallel_tests.rs"]
mod tests;

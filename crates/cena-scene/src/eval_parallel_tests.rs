//! Parallel evaluation gives exactly the serial result, on flat, deep,
//! uneven and random trees, and falls back where the plan cannot hold.

use std::fmt::Write;

use proptest::prelude::*;

use super::*;
use crate::model::NodeId;
use crate::{LoadOptions, load_str_with};

fn scene(xml: &str) -> Scene {
    load_str_with(xml, "t.xml".as_ref(), &LoadOptions { check_files: false })
        .unwrap_or_else(|e| panic!("{e}"))
}

/// One group per entry of `shape`: its number of models and of child
/// groups (nested breadth-first, so the tree is as uneven as `shape`).
fn tree_xml(shape: &[(usize, usize)]) -> String {
    fn group(xml: &mut String, shape: &[(usize, usize)], next: &mut usize, i: usize) {
        let (models, children) = shape.get(i).copied().unwrap_or((1, 0));
        let period = 2.0 + (i % 5) as f32 * 0.7;
        let _ = write!(
            xml,
            "<group><transform><translate x=\"{i}\" y=\"0\" z=\"1\"/>\
             <translate time=\"{period}\" align=\"true\"><point x=\"1\" y=\"0\" z=\"0\"/>\
             <point x=\"0\" y=\"0\" z=\"1\"/><point x=\"-1\" y=\"0\" z=\"0\"/><point x=\"0\" y=\"0.5\" z=\"-1\"/></translate>\
             <rotate time=\"{period}\" x=\"0\" y=\"1\" z=\"0\"/><scale x=\"1\" y=\"{}\" z=\"1\"/></transform><models>",
            1.0 + (i % 3) as f32 * 0.5
        );
        for m in 0..models {
            let _ = write!(xml, "<model file=\"m{}.3d\"/>", m % 3);
        }
        xml.push_str("</models>");
        for _ in 0..children {
            *next += 1;
            if *next < shape.len() {
                group(xml, shape, next, *next);
            }
        }
        xml.push_str("</group>");
    }
    let mut xml = String::from("<world>");
    let mut next = 0;
    while next < shape.len() {
        let i = next;
        group(&mut xml, shape, &mut next, i);
        next += 1;
    }
    xml.push_str("</world>");
    xml
}

fn same_as_serial(s: &Scene, threads: usize, t: f32) -> EvalPlan {
    let plan = s.plan_with(threads, 1);
    let mut parallel = Vec::new();
    s.world_transforms_parallel(t, &plan, &mut parallel);
    let serial = s.walk_instances(t);
    assert_eq!(parallel.len(), serial.len());
    for (i, (p, q)) in parallel.iter().zip(&serial).enumerate() {
        assert_eq!(p, q, "instance {i} of {} ({threads} threads)", serial.len());
    }
    plan
}

#[test]
fn a_flat_grid_splits_between_threads_and_matches() {
    let shape: Vec<(usize, usize)> = std::iter::once((0, 500))
        .chain((0..500).map(|_| (1, 0)))
        .collect();
    let s = scene(&tree_xml(&shape));
    for threads in [2, 3, 7] {
        let plan = same_as_serial(&s, threads, 1.7);
        assert_eq!(plan.threads(), threads);
    }
}

#[test]
fn models_of_inner_groups_between_subtrees_match() {
    // A chain of four groups with two models each, the last with 60 leaf
    // children, then an inner group (three models, 60 leaves): the inner
    // groups' own instances lie between the subtrees the threads fill.
    let mut shape = vec![(2, 1), (2, 1), (2, 1), (2, 2), (0, 61)];
    shape.extend(std::iter::repeat_n((1, 0), 60));
    shape.push((3, 60));
    shape.extend(std::iter::repeat_n((1, 0), 60));
    let s = scene(&tree_xml(&shape));
    for threads in [2, 4] {
        let plan = same_as_serial(&s, threads, 2.5);
        assert_eq!(plan.threads(), threads, "{plan:?}");
        assert!(plan.top_items() >= 5, "{plan:?}");
    }
}

/// A flat grid of `n` groups on a loop and a spin, with `periods`
/// different periods among them.
fn grid_xml(n: usize, periods: usize) -> String {
    let mut xml = String::from("<world>");
    for i in 0..n {
        let period = 2.0 + (i % periods) as f32 * 0.001;
        let _ = write!(
            xml,
            "<group><transform><translate x=\"{i}\" y=\"0\" z=\"0\"/>\
             <translate time=\"{period}\" align=\"true\"><point x=\"1\" y=\"0\" z=\"0\"/>\
             <point x=\"0\" y=\"0\" z=\"1\"/><point x=\"-1\" y=\"0\" z=\"0\"/><point x=\"0\" y=\"0\" z=\"-1\"/></translate>\
             <rotate time=\"{period}\" x=\"0\" y=\"1\" z=\"0\"/></transform><models><model file=\"m.3d\"/></models></group>"
        );
    }
    xml.push_str("</world>");
    xml
}

/// A second thread is planned by the work a frame takes, not by its
/// instances alone: 4,096 spheres on seven shared loops are cheap enough
/// for one thread, 4,096 on loops of their own are not.
#[test]
fn the_work_not_the_instance_count_decides_the_threads() {
    let two = NonZeroUsize::new(2);
    let shared = scene(&grid_xml(4_096, 7));
    assert_eq!(shared.eval_plan(two).threads(), 1);
    let distinct = scene(&grid_xml(4_096, 4_096));
    assert_eq!(distinct.eval_plan(two).threads(), 2);
    let many_shared = scene(&grid_xml(20_000, 7));
    assert_eq!(many_shared.eval_plan(two).threads(), 2);
}

#[test]
fn small_scenes_and_one_thread_stay_serial() {
    let s = scene(&tree_xml(&[(0, 10), (1, 0), (1, 0)]));
    assert_eq!(s.eval_plan(None).threads(), 1);
    assert_eq!(s.plan_with(1, 1).threads(), 1);
}

#[test]
fn a_shared_node_is_evaluated_as_often_as_the_walk_visits_it() {
    let mut s = scene(&tree_xml(&[(0, 3), (1, 0), (2, 0), (1, 0)]));
    let shared = s.nodes[0].children[0];
    s.nodes[0].children.push(shared);
    same_as_serial(&s, 2, 0.5);
    // With a node to spare the walk reaches the second visit too.
    s.nodes.push(s.nodes[3].clone());
    let plan = same_as_serial(&s, 2, 0.5);
    assert_eq!(plan.threads(), 2, "{plan:?}");
}

#[test]
fn a_plan_is_a_snapshot_and_a_changed_node_count_walks_afresh() {
    let mut s = scene(&tree_xml(&[(0, 3), (1, 0), (2, 0), (1, 0)]));
    let plan = s.plan_with(2, 1);
    let before = s.world_transforms(0.5);
    // An edit that keeps the node count: the plan still gives the scene as planned.
    std::sync::Arc::make_mut(&mut s.nodes[1].models[0].material).diffuse = glam::Vec3::X;
    let mut out = Vec::new();
    s.world_transforms_parallel(0.5, &plan, &mut out);
    assert_eq!(out, before);
    // Planned again, it sees the edit.
    s.world_transforms_parallel(0.5, &s.plan_with(2, 1), &mut out);
    assert_eq!(out, s.world_transforms(0.5));
    // Nodes added: the old plan is not used.
    let mut node = s.nodes[1].clone();
    node.children.clear();
    s.nodes.push(node);
    let id = NodeId(s.nodes.len() as u32 - 1);
    s.nodes[0].children.push(id);
    s.world_transforms_parallel(0.5, &plan, &mut out);
    assert_eq!(out, s.world_transforms(0.5));
}

#[test]
fn an_empty_scene_and_the_default_plan_give_nothing_or_the_walk() {
    let s = scene("<world/>");
    let mut out = Vec::new();
    s.world_transforms_parallel(1.0, &s.eval_plan(None), &mut out);
    assert!(out.is_empty());
    let s = scene(&tree_xml(&[(2, 0)]));
    s.world_transforms_parallel(1.0, &EvalPlan::default(), &mut out);
    assert_eq!(out, s.world_transforms(1.0));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn random_trees_match_serially(
        shape in prop::collection::vec((0usize..4, 0usize..5), 1..80),
        threads in 2usize..6,
        t in 0.0f32..20.0,
    ) {
        let s = scene(&tree_xml(&shape));
        same_as_serial(&s, threads, t);
    }
}

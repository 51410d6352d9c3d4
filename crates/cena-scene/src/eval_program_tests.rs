//! The compiled program gives the walk's instances bit for bit.

use glam::{Mat4, Vec3};

use super::*;
use crate::{LoadOptions, load_str_with};

fn scene(xml: &str) -> Scene {
    load_str_with(xml, "t.xml".as_ref(), &LoadOptions { check_files: false })
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Every float of every instance, as bits, so -0 and +0 differ too.
fn bits_of(instances: &[Instance]) -> Vec<(NodeId, u32, Vec<u32>)> {
    instances
        .iter()
        .map(|i| {
            let mut f: Vec<f32> = i.world.to_cols_array().to_vec();
            f.extend(i.normal_matrix().to_cols_array());
            f.push(f32::from(u8::from(i.rigid)));
            (i.node, i.model, f.into_iter().map(f32::to_bits).collect())
        })
        .collect()
}

fn compiled(s: &Scene, t: f32) -> Vec<Instance> {
    let program = Program::compile(s);
    let mut out = vec![s.world_transforms(0.0)[0]; program.instances];
    let motions = program.motions(t);
    program.run(
        (t, &motions),
        &program.items,
        &mut program.stack(),
        &mut out,
    );
    out
}

fn same_as_walk(s: &Scene) {
    for t in [0.0, 0.37, 2.5, 7.75, 1234.5, -3.0] {
        let walked = s.walk_instances(t);
        let program = compiled(s, t);
        assert_eq!(walked.len(), program.len(), "t = {t}");
        assert_eq!(bits_of(&walked), bits_of(&program), "t = {t}");
        assert_eq!(walked, program, "t = {t}");
    }
}

const EVERY_KIND: &str = r#"<world><group><transform><translate x="1" y="2" z="3"/>
  <rotate angle="30" x="1" y="1" z="0"/><scale x="2" y="0.5" z="3"/></transform>
  <models><model file="a.3d"><color><diffuse R="10" G="20" B="30"/></color></model><model file="b.3d"/></models>
  <group><transform><rotate time="3" x="0" y="0" z="2"/><translate time="5" align="true">
    <point x="1" y="0" z="0"/><point x="0" y="1" z="1"/><point x="-1" y="0" z="0"/><point x="0" y="-1" z="3"/><point x="2" y="2" z="2"/>
  </translate></transform><models><model file="a.3d"/></models>
    <group><transform><translate time="2"><point x="0" y="0" z="0"/><point x="1" y="0" z="0"/><point x="1" y="1" z="0"/><point x="1" y="1" z="1"/></translate>
      <scale x="0" y="1" z="1"/></transform><models><model file="b.3d"/></models></group>
    <group><transform><translate time="4" align="true"><point x="3" y="0" z="0"/><point x="0" y="0" z="3"/><point x="-3" y="0" z="0"/><point x="0" y="0" z="-3"/></translate>
      <scale x="-1" y="1" z="1"/></transform><models><model file="a.3d"/></models></group>
  </group>
  <group><models><model file="c.3d"/></models></group>
  <group><transform><scale x="1e30" y="1e30" z="1e30"/></transform>
    <group><transform><scale x="1e30" y="1e30" z="1e30"/></transform><models><model file="a.3d"/></models></group></group>
</group>
<group><transform><translate time="1" align="true"><point x="0" y="0" z="0"/><point x="0" y="0" z="0"/><point x="0" y="0" z="0"/><point x="0" y="0" z="0"/></translate></transform>
  <models><model file="a.3d"/></models></group></world>"#;

#[test]
fn every_kind_of_transform_matches_the_walk() {
    let s = scene(EVERY_KIND);
    assert_eq!(s.world_transforms(0.0).len(), 8);
    same_as_walk(&s);
}

#[test]
fn curves_hang_from_the_walks_parent_matrices() {
    let s = scene(EVERY_KIND);
    for t in [0.0, 0.37, 2.5] {
        let mut parents = Vec::new();
        s.walk_from(
            t,
            &s.roots,
            (Mat4::IDENTITY, true),
            |id, node, parent, _, _| {
                if matches!(node.transforms.first(), Some(Transform::CatmullRom { .. })) {
                    parents.push((id, parent));
                }
            },
        );
        let got: Vec<_> = s
            .curves(t)
            .into_iter()
            .filter(|c| parents.iter().any(|(id, _)| *id == c.node))
            .map(|c| (c.node, c.parent_world))
            .collect();
        assert!(!got.is_empty());
        assert_eq!(got, parents, "t = {t}");
    }
}

#[test]
fn a_hand_built_scene_without_up_tables_and_a_shared_node_match() {
    let mut s = scene(EVERY_KIND);
    s.animation = Default::default();
    let shared = s.nodes[0].children[0];
    s.nodes[0].children.push(shared);
    same_as_walk(&s);
    // Loops the loader refuses (fewer than four points), and a period it
    // refuses, built by hand.
    for (n, align) in [(0, true), (1, true), (2, false), (3, true), (2, true)] {
        let points = (0..n)
            .map(|k| Vec3::new(k as f32, 1.0, -(k as f32)))
            .collect();
        s.nodes[2].transforms.push(Transform::CatmullRom {
            points,
            period: 3.0,
            align,
            fixed_up: n == 3,
        });
        same_as_walk(&s);
    }
    s.nodes[3].transforms.push(Transform::RotateTimed {
        period: -1.0,
        axis: Vec3::new(0.0, 3.0, 4.0),
    });
    same_as_walk(&s);
}

#[test]
fn identical_curves_share_their_cubics_and_tables() {
    let mut xml = String::from("<world>");
    for i in 0..50 {
        xml.push_str(&format!(
            "<group><transform><translate x=\"{i}\" y=\"0\" z=\"0\"/><translate time=\"{}\" align=\"true\">\
             <point x=\"1\" y=\"0\" z=\"0\"/><point x=\"0\" y=\"0\" z=\"1\"/><point x=\"-1\" y=\"0\" z=\"0\"/>\
             <point x=\"0\" y=\"0\" z=\"-1\"/></translate></transform><models><model file=\"a.3d\"/></models></group>",
            3.0 + i as f32
        ));
    }
    xml.push_str("</world>");
    let s = scene(&xml);
    let program = Program::compile(&s);
    assert_eq!(program.cubics.len(), 4);
    assert_eq!(program.tables.len(), 1);
    assert_eq!(program.items.len(), 50);
    assert_eq!(program.shared_count(), 0, "every period differs");
    same_as_walk(&s);
}

/// Nodes repeating one loop and one spin (a grid) share one copy of each,
/// worked out once per frame, with the walk's bits; a transform repeated
/// fewer than `SHARE_MIN` times, or differing in one bit, is not shared.
#[test]
fn repeated_animations_are_worked_out_once_with_the_walks_bits() {
    let mut xml = String::from("<world>");
    let curve = |period: f32, align: bool, x: f32| {
        format!(
            "<translate time=\"{period}\" align=\"{align}\"><point x=\"{x}\" y=\"0\" z=\"0\"/>\
             <point x=\"0\" y=\"0.5\" z=\"1\"/><point x=\"-1\" y=\"0\" z=\"0\"/>\
             <point x=\"0\" y=\"-0.5\" z=\"-1\"/></translate>"
        )
    };
    for i in 0..40 {
        // Shared: the aligned loop at period 4 or 5 (20 uses each), the
        // spin (40), the unaligned loop (10). Not shared: the loop at
        // period 6 (3 uses), the spin about an axis one bit off (1 use).
        let period = if i % 2 == 0 { 4.0 } else { 5.0 };
        let mut ops = format!(
            "<translate x=\"{i}\" y=\"0\" z=\"0\"/>{}",
            curve(period, true, 1.0)
        );
        ops.push_str("<rotate time=\"3\" x=\"0\" y=\"1\" z=\"0\"/>");
        if i % 4 == 0 {
            ops.push_str(&curve(2.5, false, 2.0));
        }
        if i < 3 {
            ops.push_str(&curve(6.0, true, 1.0));
        }
        if i == 7 {
            ops.push_str(&format!(
                "<rotate time=\"3\" x=\"0\" y=\"{}\" z=\"0\"/>",
                f32::from_bits(1f32.to_bits() + 1)
            ));
        }
        xml.push_str(&format!(
            "<group><transform>{ops}</transform><models><model file=\"a.3d\"/></models>\
             <group><transform><rotate time=\"3\" x=\"0\" y=\"1\" z=\"0\"/></transform>\
             <models><model file=\"b.3d\"/></models></group></group>"
        ));
    }
    xml.push_str("</world>");
    let s = scene(&xml);
    let program = Program::compile(&s);
    assert_eq!(
        program.shared_count(),
        4,
        "two aligned loops, the spin, the unaligned loop"
    );
    let inline = program
        .ops
        .iter()
        .filter(|op| matches!(op, Op::Animated(_)))
        .count();
    assert_eq!(inline, 4, "the period-6 loop's 3 uses and the odd spin");
    same_as_walk(&s);
    // And through the plan, on two threads.
    let plan = s.plan_with(2, 1);
    assert!(plan.threads() == 2);
    for t in [0.0, 1.3, 99.9] {
        let mut out = Vec::new();
        s.world_transforms_parallel(t, &plan, &mut out);
        assert_eq!(bits_of(&out), bits_of(&s.walk_instances(t)), "t = {t}");
    }
}

#[test]
fn depths_follow_the_tree() {
    let s = scene(EVERY_KIND);
    let program = Program::compile(&s);
    let depths: Vec<u32> = program.items.iter().map(|i| i.depth).collect();
    assert_eq!(depths, [1, 2, 3, 3, 2, 2, 3, 1]);
    assert_eq!(program.max_depth, 3);
    assert_eq!(program.stack().len(), 4);
    assert_eq!(program.stack()[0], (Mat4::IDENTITY, true));
    let _ = Vec3::ZERO;
}

//! World transforms of small hand-built graphs.

use glam::{Mat3, Mat4, Vec3};

use crate::model::*;
use crate::{LoadOptions, load_str_with};

fn scene(xml: &str) -> Scene {
    load_str_with(xml, "t.xml".as_ref(), &LoadOptions { check_files: false })
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn transforms_multiply_in_document_order() {
    let s = scene(
        r#"<world><group><transform><translate x="1" y="0" z="0"/><scale x="2" y="2" z="2"/></transform>
        <models><model file="a.3d"/></models>
        <group><transform><rotate angle="90" x="0" y="0" z="1"/></transform><models><model file="a.3d"/></models></group>
        </group></world>"#,
    );
    let inst = s.world_transforms(0.0);
    let parent = Mat4::from_translation(Vec3::X) * Mat4::from_scale(Vec3::splat(2.0));
    assert_eq!(inst[0].world, parent);
    let p = inst[1].world.transform_point3(Vec3::X);
    // Rotated X becomes Y, scaled by 2, then moved by 1 on X.
    assert!((p - Vec3::new(1.0, 2.0, 0.0)).length() < 1e-6, "{p}");
    assert_eq!(inst[0].mesh, inst[1].mesh);
}

#[test]
fn timed_rotation_angle_at_t_and_periodicity() {
    let s = scene(
        r#"<world><group><transform><rotate time="4" x="0" y="1" z="0"/></transform>
        <models><model file="a.3d"/></models></group></world>"#,
    );
    let at = |t: f32| s.world_transforms(t)[0].world.transform_vector3(Vec3::X);
    assert!(
        (at(1.0) - Vec3::new(0.0, 0.0, -1.0)).length() < 1e-6,
        "90° at t = 1"
    );
    assert!(
        (at(2.0) - Vec3::new(-1.0, 0.0, 0.0)).length() < 1e-6,
        "180° at t = 2"
    );
    for t in [0.3, 1.7, 3.9] {
        assert!((at(t) - at(t + 4.0)).length() < 1e-5, "t = {t}");
    }
}

#[test]
fn curve_translation_and_align_are_periodic() {
    let s = scene(
        r#"<world><group><transform><translate time="10" align="True">
        <point x="0" y="0" z="4"/><point x="4" y="0" z="0"/><point x="0" y="0" z="-4"/><point x="-4" y="10" z="0"/>
        </translate></transform><models><model file="a.3d"/></models></group></world>"#,
    );
    let at = |t: f32| s.world_transforms(t)[0].world;
    assert!((at(0.0).w_axis.truncate() - Vec3::new(0.0, 0.0, 4.0)).length() < 1e-6);
    assert!((at(2.5).w_axis.truncate() - Vec3::new(4.0, 0.0, 0.0)).length() < 1e-5);
    for t in [0.0, 1.3, 4.4, 9.99] {
        let (a, b) = (at(t), at(t + 10.0));
        assert!(a.abs_diff_eq(b, 1e-4), "t = {t}: {a} vs {b}");
    }
    // Aligned: the model's X follows the derivative (4, -5, 0) at t = 0.
    let x = at(0.0).x_axis.truncate();
    assert!(
        (x - Vec3::new(4.0, -5.0, 0.0).normalize()).length() < 1e-5,
        "{x}"
    );
    // The same result without the precomputed tables.
    let mut bare = s.clone();
    bare.animation = Default::default();
    assert!(
        bare.world_transforms(3.3)[0]
            .world
            .abs_diff_eq(at(3.3), 1e-5)
    );
}

#[test]
fn normal_matrix_is_inverse_transpose_and_safe_when_singular() {
    let m = Mat4::from_scale(Vec3::new(2.0, 1.0, 0.5));
    let n = crate::normal_matrix(m);
    assert!(
        n.abs_diff_eq(Mat3::from_diagonal(Vec3::new(0.5, 1.0, 2.0)), 1e-6),
        "{n}"
    );
    // A model flattened onto z = 0 keeps normals along Z.
    let flat = crate::normal_matrix(Mat4::from_scale(Vec3::new(1.0, 1.0, 0.0)));
    assert!(flat.is_finite());
    assert!(
        (flat * Vec3::Z).normalize().abs_diff_eq(Vec3::Z, 1e-6),
        "{flat}"
    );
    // All zero: the identity rather than NaN.
    assert_eq!(
        crate::normal_matrix(Mat4::from_scale(Vec3::ZERO)),
        Mat3::IDENTITY
    );
    let huge = crate::normal_matrix(Mat4::from_scale(Vec3::splat(1e30)));
    assert!(huge.is_finite());
}

#[test]
fn deep_nesting_does_not_overflow() {
    let depth = 5000;
    let mut xml = String::from("<world>");
    for _ in 0..depth {
        xml.push_str(r#"<group><transform><translate x="1" y="0" z="0"/></transform>"#);
    }
    xml.push_str(r#"<models><model file="a.3d"/></models>"#);
    for _ in 0..depth {
        xml.push_str("</group>");
    }
    xml.push_str("</world>");
    let s = scene(&xml);
    let mut out = Vec::new();
    s.world_transforms_into(0.0, &mut out);
    assert_eq!(out.len(), 1);
    assert_eq!(out[0].world.w_axis.x, depth as f32);
}

#[test]
fn overflowing_scales_stay_finite() {
    let mut xml = String::from("<world>");
    for _ in 0..4 {
        xml.push_str(r#"<group><transform><scale x="1e30" y="1e30" z="1e30"/></transform>"#);
    }
    xml.push_str(r#"<models><model file="a.3d"/></models>"#);
    xml.push_str(&"</group>".repeat(4));
    xml.push_str("</world>");
    let s = scene(&xml);
    let i = s.world_transforms(0.0)[0];
    assert!(i.world.is_finite() && i.normal_matrix().is_finite());
}

#[test]
fn curves_carry_the_parent_matrix() {
    let s = scene(
        r#"<world><group><transform><translate x="0" y="5" z="0"/></transform><group><transform>
        <scale x="2" y="2" z="2"/>
        <translate time="4"><point x="1" y="0" z="0"/><point x="0" y="0" z="1"/><point x="-1" y="0" z="0"/><point x="0" y="0" z="-1"/></translate>
        </transform></group></group></world>"#,
    );
    let c = &s.curves(0.0)[0];
    let want =
        Mat4::from_translation(Vec3::new(0.0, 5.0, 0.0)) * Mat4::from_scale(Vec3::splat(2.0));
    assert!(c.parent_world.abs_diff_eq(want, 1e-6));
    assert_eq!(c.control.len(), 4);
    assert!((c.points[0] - Vec3::X).length() < 1e-6);
    assert!((c.points[25] - Vec3::Z).length() < 1e-6);
}

#[test]
fn hand_built_cycles_terminate() {
    let mut s = scene(r#"<world><group><models><model file="a.3d"/></models></group></world>"#);
    s.nodes[0].children.push(NodeId(0));
    s.nodes[0].children.push(NodeId(7));
    assert_eq!(s.world_transforms(0.0).len(), 1);
}

#[test]
fn rigid_and_scaled_chains_get_the_inverse_transpose() {
    // Rigid chains (translate, aligned curve, timed rotate, scale -1) take
    // the orthonormal shortcut; a non-unit scale below them must not.
    let s = scene(
        r#"<world><group><transform><translate x="3" y="0" z="1"/>
        <translate time="4" align="true"><point x="0.8" y="0.3" z="0"/><point x="0" y="0" z="0.8"/>
        <point x="-0.8" y="-0.2" z="0"/><point x="0" y="0.1" z="-0.8"/></translate>
        <rotate time="3" x="0.2" y="1" z="0"/><scale x="-1" y="1" z="1"/></transform>
        <models><model file="a.3d"/></models>
        <group><transform><scale x="2" y="0.5" z="3"/></transform><models><model file="a.3d"/></models></group>
        </group></world>"#,
    );
    for t in [0.0, 0.7, 1.9, 3.3, 123.4] {
        let inst = s.world_transforms(t);
        assert_eq!(inst.len(), 2);
        for i in &inst {
            let want = Mat3::from_mat4(i.world).inverse().transpose();
            assert!(
                i.normal_matrix().abs_diff_eq(want, 1e-5),
                "t = {t}, node {:?}: normal {} vs inverse-transpose {want}",
                i.node,
                i.normal_matrix()
            );
        }
    }
}

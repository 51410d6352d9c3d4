//! The fuzz target's invariants on stable Rust: random and mutated input
//! never panics, and whatever loads evaluates to finite matrices, the same
//! walked or compiled (`EvalPlan`).

mod common;

use proptest::prelude::*;

/// Loads `xml`; on success, evaluation at 0 and 1e6 must be finite.
fn check(xml: &str) -> Result<(), TestCaseError> {
    match common::parse(xml) {
        Err(e) => {
            let _ = e.render_with(Some(("t.xml".as_ref(), xml)));
        }
        Ok(scene) => {
            let plan = scene.eval_plan(None);
            let mut compiled = Vec::new();
            for t in [0.0, 1.0e6] {
                // The compiled plan gives the walk's instances exactly.
                scene.world_transforms_parallel(t, &plan, &mut compiled);
                prop_assert_eq!(
                    &compiled,
                    &scene.world_transforms(t),
                    "t={} for {:?}",
                    t,
                    xml
                );
                for i in scene.world_transforms(t) {
                    prop_assert!(i.world.is_finite(), "world at t={} for {:?}", t, xml);
                    prop_assert!(
                        i.normal_matrix().is_finite(),
                        "normal at t={} for {:?}",
                        t,
                        xml
                    );
                }
                for c in scene.curves(t) {
                    prop_assert!(
                        c.parent_world.is_finite(),
                        "curve parent at t={} for {:?}",
                        t,
                        xml
                    );
                }
            }
        }
    }
    Ok(())
}

const SEED: &str = r#"<world><window width="512" height="512"/><camera><position x="1" y="2" z="3"/></camera>
<lights><light type="spot" posx="0" posy="2" posz="4" dirx="0" diry="-2" dirz="-4" cutoff="10"/></lights>
<group name="a"><transform><rotate time="3" x="0" y="1" z="0"/><translate time="10" align="true">
<point x="0" y="0" z="4"/><point x="4" y="0" z="0"/><point x="0" y="0" z="-4"/><point x="-4" y="10" z="0"/></translate>
<scale x="0.5" y="0.5" z="0.5"/></transform><models><model file="a.3d"><texture file="t.jpg"/>
<color><diffuse R="200" G="200" B="0"/></color></model></models></group></world>"#;

const SEED_2021: &str = r#"<scene><lights><light type="POINT" x="0" y="1" z="0" spotCutOff="30" attenuation="LINEAR"/></lights>
<group><rotate time="2" axisX="0" axisY="1" axisZ="0"/><color r="1" g="0" b="0"/><translate time="3" fwd="true">
<point x="1"/><point z="1"/><point x="-1"/><point z="-1"/></translate>
<models><model file="s.3d" ambR="0.5" specular="ambient"/></models></group></scene>"#;

/// Numbers that stress the evaluator.
fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("0".to_string()),
        Just("-0".to_string()),
        Just("1e38".to_string()),
        Just("-3.4e38".to_string()),
        Just("1e-45".to_string()),
        Just("NaN".to_string()),
        Just("1e999".to_string()),
        (-1e6f32..1e6).prop_map(|v| v.to_string()),
    ]
}

/// A random transform element of either dialect.
fn transform() -> impl Strategy<Value = String> {
    (0..5usize, proptest::collection::vec(number(), 16)).prop_map(|(k, n)| match k {
        0 => format!(r#"<translate x="{}" y="{}" z="{}"/>"#, n[0], n[1], n[2]),
        1 => format!(r#"<rotate angle="{}" x="{}" y="{}" z="{}"/>"#, n[0], n[1], n[2], n[3]),
        2 => format!(r#"<rotate time="{}" x="{}" y="{}" z="{}"/>"#, n[0], n[1], n[2], n[3]),
        3 => format!(r#"<scale x="{}" y="{}" z="{}"/>"#, n[0], n[1], n[2]),
        _ => format!(
            r#"<translate time="{}" align="true"><point x="{}" y="{}" z="{}"/><point x="{}" y="{}" z="{}"/><point x="{}" y="{}" z="{}"/><point x="{}" y="{}" z="{}"/></translate>"#,
            n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7], n[8], n[9], n[10], n[11], n[12]
        ),
    })
}

/// Nested groups of random transforms, in the `<world>` dialect.
fn world_scene() -> impl Strategy<Value = String> {
    proptest::collection::vec(proptest::collection::vec(transform(), 0..4), 1..6).prop_map(
        |levels| {
            let mut xml = String::from("<world><camera><position z=\"5\"/></camera>");
            for ts in &levels {
                xml.push_str("<group><transform>");
                ts.iter().for_each(|t| xml.push_str(t));
                xml.push_str("</transform><models><model file=\"m.3d\"/></models>");
            }
            xml.push_str(&"</group>".repeat(levels.len()));
            xml.push_str("</world>");
            xml
        },
    )
}

/// An edit of a seed: replace a byte range with random markup-ish text.
fn mutated(seed: &'static str) -> impl Strategy<Value = String> {
    let len = seed.len();
    (0..len, 0..8usize, "[<>/=\" a-z0-9.eE+-]{0,8}").prop_map(move |(at, del, ins)| {
        let mut s = seed.as_bytes().to_vec();
        let end = (at + del).min(len);
        s.splice(at..end, ins.bytes());
        String::from_utf8_lossy(&s).into_owned()
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn generated_scenes_evaluate_finitely(xml in world_scene()) {
        check(&xml)?;
    }

    #[test]
    fn mutated_world_seed(xml in mutated(SEED)) {
        check(&xml)?;
    }

    #[test]
    fn mutated_2021_seed(xml in mutated(SEED_2021)) {
        check(&xml)?;
    }

    #[test]
    fn arbitrary_text(xml in "\\PC{0,200}") {
        check(&xml)?;
    }
}

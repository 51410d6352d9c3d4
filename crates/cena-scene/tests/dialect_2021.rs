//! The 2021 dialect read as the 2021 engine drew it (NOTES §5): `<color>`
//! as OpenGL state in document order, values used as given, the orbit
//! camera and window, and `fwd` paths framed from the fixed up vector.

use cena_scene::{LoadOptions, Scene, Transform};
use glam::Vec3;

fn load(xml: &str) -> Scene {
    let opts = LoadOptions { check_files: false };
    cena_scene::load_str_with(xml, "s.xml".as_ref(), &opts).expect("loads")
}

/// Each model's (ambient, diffuse), in document order of the models.
fn colours(s: &Scene) -> Vec<(Vec3, Vec3)> {
    let mut out: Vec<(usize, Vec3, Vec3)> = s
        .nodes
        .iter()
        .flat_map(|n| n.models.iter())
        .map(|m| {
            (
                m.span.line as usize * 1000 + m.span.col as usize,
                m.material.ambient,
                m.material.diffuse,
            )
        })
        .collect();
    out.sort_by_key(|c| c.0);
    out.into_iter().map(|(_, a, d)| (a, d)).collect()
}

const SKY: &str = r#"<skybox model="box.3d" top="t.png" bottom="t.png" left="t.png" right="t.png" front="t.png" back="t.png"/>"#;

#[test]
fn a_colour_stays_in_force_for_later_siblings_and_after_child_groups() {
    let xml = format!(
        r#"<scene>{SKY}
<group><models><model file="a.3d"/></models></group>
<group><color r="0.5" g="0" b="0"/><models><model file="b.3d"/></models>
  <group><color r="0" g="0.5" b="0"/><models><model file="c.3d"/></models></group>
</group>
<group><models><model file="d.3d"/></models></group>
</scene>"#
    );
    let s = load(&xml);
    let red = Vec3::new(0.5, 0.0, 0.0);
    let green = Vec3::new(0.0, 0.5, 0.0);
    assert_eq!(
        colours(&s),
        vec![
            (Vec3::ONE, Vec3::ONE),
            (red, red),
            (green, green),
            // Not scope: the child's colour is still in force.
            (green, green),
        ]
    );
}

#[test]
fn models_written_after_a_child_group_take_its_colour() {
    // Document order, not the loader's: the parent's <models> comes after
    // the child group that set blue.
    let xml = format!(
        r#"<scene>{SKY}
<group><color r="1" g="0" b="0"/>
  <group><color r="0" g="0" b="1"/><models><model file="a.3d"/></models></group>
  <models><model file="b.3d"/></models>
</group></scene>"#
    );
    let s = load(&xml);
    let blue = Vec3::Z;
    assert_eq!(colours(&s), vec![(blue, blue), (blue, blue)]);
}

#[test]
fn without_a_skybox_the_frame_starts_with_the_last_colour() {
    let xml = r#"<scene>
<group><models><model file="a.3d"/></models></group>
<group><color r="0" g="1" b="0"/><models><model file="b.3d"/></models></group>
<group><color r="0.25" g="0.25" b="0.25"/></group>
</scene>"#;
    let s = load(xml);
    let grey = Vec3::splat(0.25);
    assert_eq!(
        colours(&s),
        vec![(grey, grey), (Vec3::Y, Vec3::Y)],
        "the first model is drawn with the colour the previous frame ended on"
    );
}

#[test]
fn an_include_passes_the_colour_state_through_in_place() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(
        dir.path().join("part.xml"),
        r#"<scene><group><models><model file="in.3d"/></models></group>
<group><color r="0" g="0" b="1"/></group></scene>"#,
    )
    .expect("include written");
    let main = dir.path().join("main.xml");
    std::fs::write(
        &main,
        format!(
            r#"<scene>{SKY}
<group><color r="1" g="0" b="0"/><input file="part.xml"/></group>
<group><models><model file="after.3d"/></models></group>
</scene>"#
        ),
    )
    .expect("scene written");
    let s = cena_scene::load_with(&main, &LoadOptions { check_files: false }).expect("loads");
    let by_file: Vec<(String, Vec3)> = s
        .nodes
        .iter()
        .flat_map(|n| n.models.iter())
        .map(|m| {
            (
                s.meshes[m.mesh.0 as usize].written.clone(),
                m.material.diffuse,
            )
        })
        .collect();
    assert!(by_file.contains(&("in.3d".into(), Vec3::X)), "{by_file:?}");
    assert!(
        by_file.contains(&("after.3d".into(), Vec3::Z)),
        "{by_file:?}"
    );
}

#[test]
fn colours_above_one_are_used_as_given_with_a_warning() {
    let xml = format!(
        r#"<scene>{SKY}<group><color r="255" g="2" b="0.5"/><models><model file="a.3d"/></models></group></scene>"#
    );
    let s = load(&xml);
    assert_eq!(colours(&s)[0].1, Vec3::new(255.0, 2.0, 0.5));
    assert!(
        s.warnings.iter().any(|w| w.message.contains("saturates")),
        "{:#?}",
        s.warnings
    );
}

#[test]
fn the_colour_replaces_ambient_and_diffuse_attributes_but_not_the_rest() {
    let xml = format!(
        r#"<scene>{SKY}<group><color r="0.3" g="0.3" b="0.3"/><models>
<model file="a.3d" ambR="0.9" ambG="0.9" ambB="0.9" diffR="0.1" diffG="0.1" diffB="0.1"
       specR="0.5" specG="0.6" specB="0.7" emissR="0.1" emissG="0.2" emissB="0.3" shine="12"/>
</models></group></scene>"#
    );
    let s = load(&xml);
    let m = *s.nodes[0].models[0].material;
    assert_eq!((m.ambient, m.diffuse), (Vec3::splat(0.3), Vec3::splat(0.3)));
    assert_eq!(m.specular, Vec3::new(0.5, 0.6, 0.7));
    assert_eq!(m.emissive, Vec3::new(0.1, 0.2, 0.3));
    assert_eq!(m.shininess, 12.0);
    let w: Vec<_> = s
        .warnings
        .iter()
        .filter(|w| w.message.contains("GL_COLOR_MATERIAL"))
        .collect();
    assert_eq!(w.len(), 1, "said once: {:#?}", s.warnings);
    assert_eq!((w[0].span.line, w[0].span.col), (2, 20), "at ambR");
}

#[test]
fn a_scene_without_camera_or_window_gets_the_2021_engines() {
    let s = load(r#"<scene><group><models><model file="a.3d"/></models></group></scene>"#);
    assert_eq!((s.window.width, s.window.height), (1366, 768));
    let c = s.camera;
    let want = Vec3::new(0.0, 150.0 * 0.5f32.sin(), 150.0 * 0.5f32.cos());
    assert!((c.position - want).length() < 1e-4, "{}", c.position);
    assert_eq!((c.look_at, c.up), (Vec3::ZERO, Vec3::Y));
    assert_eq!((c.fov_deg, c.near, c.far), (90.0, 1.0, 1000.0));
    assert_eq!(
        cena_scene::Look::for_dialect(s.dialect),
        cena_scene::Look::Y2021
    );
}

/// A non-planar loop: carrying the up vector (the course's rule) and
/// rebuilding it from +Y each frame (the 2021 engine's) give different
/// frames; the 2021 file gets the latter exactly.
#[test]
fn fwd_paths_build_their_frame_from_the_fixed_up_vector() {
    let points = r#"<point x="4" y="0" z="0"/><point x="0" y="3" z="-4"/>
        <point x="-4" y="0" z="0"/><point x="0" y="-3" z="4"/>"#;
    let s = load(&format!(
        r#"<scene><group><translate time="8" fwd="true">{points}</translate>
        <models><model file="a.3d"/></models></group></scene>"#
    ));
    assert!(matches!(
        s.nodes[0].transforms[0],
        Transform::CatmullRom {
            align: true,
            fixed_up: true,
            ..
        }
    ));
    let w = load(&format!(
        r#"<world><group><transform><translate time="8" align="true">{points}</translate></transform>
        <models><model file="a.3d"/></models></group></world>"#
    ));
    let mut differ = 0;
    for k in 0..32 {
        let t = k as f32 * 0.25;
        let m = s.world_transforms(t)[0].world;
        let x = m.x_axis.truncate();
        let y = m.y_axis.truncate();
        let z = x.cross(Vec3::Y).normalize();
        let want_y = z.cross(x).normalize();
        assert!((x.length() - 1.0).abs() < 1e-5, "t {t}: X {x}");
        assert!(
            (y - want_y).length() < 1e-4,
            "t {t}: Y {y}, Z = X × (0,1,0), Y = Z × X gives {want_y}"
        );
        let carried = w.world_transforms(t)[0].world.y_axis.truncate();
        if (carried - y).length() > 1e-2 {
            differ += 1;
        }
    }
    assert!(
        differ > 4,
        "the carried frame should differ on a non-planar loop ({differ} of 32)"
    );
}

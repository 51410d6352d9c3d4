//! Whether a model's material was written in the XML: a glTF model keeps
//! its own materials unless it was (see docs/interop.md).

use cena_scene::{LoadOptions, MaterialSource, Scene};

fn load(xml: &str) -> Scene {
    let opts = LoadOptions { check_files: false };
    cena_scene::load_str_with(xml, "s.xml".as_ref(), &opts).expect("loads")
}

fn sources(scene: &Scene) -> Vec<MaterialSource> {
    scene
        .nodes
        .iter()
        .flat_map(|n| n.models.iter().map(|m| m.material_source))
        .collect()
}

#[test]
fn course_dialect_color_is_written_and_its_absence_is_the_default() {
    let s = load(
        r#"<world><group><models>
      <model file="a.glb"/>
      <model file="a.glb"><texture file="t.png"/></model>
      <model file="a.glb"><color><diffuse R="10" G="20" B="30"/></color></model>
      <model file="a.glb"><color></color></model>
    </models></group></world>"#,
    );
    use MaterialSource::{Default, Xml};
    assert_eq!(sources(&s), [Default, Default, Xml, Xml]);
}

/// Models with and without material attributes, then a colour in a child
/// group; `{sky}` is where a skybox goes.
const GROUPS_2021: &str = r#"<scene>{sky}<group><models>
      <model file="a.glb"/>
      <model file="a.glb" texture="t.png" description="x"/>
      <model file="a.glb" diffR="0.5"/>
      <model file="a.glb" shine="10"/>
      <model file="a.glb" specular="ambient"/>
    </models>
    <group><color r="1" g="0" b="0"/><models><model file="b.glb"/></models>
      <group><models><model file="c.glb"/></models></group></group>
    </group></scene>"#;

#[test]
fn dialect_2021_material_attributes_and_colours_are_written() {
    // With a skybox every frame starts white, so the models before the
    // first <color> keep the default unless their attributes say more.
    let sky = r#"<skybox model="box.3d" top="t.png" bottom="t.png" left="t.png"
        right="t.png" front="t.png" back="t.png"/>"#;
    let s = load(&GROUPS_2021.replace("{sky}", sky));
    use MaterialSource::{Default, Xml};
    assert_eq!(sources(&s), [Default, Default, Xml, Xml, Xml, Xml, Xml]);
}

#[test]
fn dialect_2021_colour_wraps_round_without_a_skybox() {
    // Without a skybox the last <color> of one frame is still in force
    // when the next frame draws the first models.
    let s = load(&GROUPS_2021.replace("{sky}", ""));
    use MaterialSource::Xml;
    assert_eq!(sources(&s), [Xml; 7]);
    let first = &s.nodes[0].models[0].material;
    assert_eq!(
        (first.ambient, first.diffuse),
        (glam::Vec3::X, glam::Vec3::X)
    );
}

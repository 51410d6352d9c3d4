//! Round trips through other formats, judged by rendering:
//! - generator → .obj → scene → render equals generator → .3d → the same;
//! - scene → `cena export` → the .glb as the one model of an otherwise
//!   empty scene → render equals the original scene's render, at t = 0 (the
//!   file's rest pose) and at t = 5 (its animations played to 5 s by
//!   cena-mesh's glTF reader and the posed mesh rendered);
//! - the same with a different material and a texture on each model: the
//!   re-imported file's own materials (kept by `extras.cena`) and embedded
//!   texture give the original's look with no `<color>` in the XML.
//!
//! On a mismatch the images are left in target/test-images/.

use std::path::{Path, PathBuf};
use std::process::Command;

use cena::cli_args::LookArgs;
use cena::headless::{RenderRequest, render_scene_to_image};
use cena_compare::{Tolerance, check_match};
use cena_render::Gpu;

#[track_caller]
fn gpu() -> Option<Gpu> {
    cena_testkit::gpu_or_skip(Gpu::headless())
}

fn evidence_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/test-images")
}

/// Renders with renormalised normals (the modern look's rule, lit per
/// vertex): an exported mesh carries unit normals baked in world space,
/// which is what GL_NORMALIZE gives; the course look's GL_RESCALE_NORMAL is
/// exact only for uniform scales, and these scenes have others.
fn render(gpu: &Gpu, scene_file: &Path, time: f32) -> image::RgbaImage {
    let scene = cena_scene::load(scene_file).expect("scene loads");
    let req = RenderRequest {
        width: 200,
        height: 150,
        time,
        look: LookArgs {
            look: Some(cena_scene::Look::Modern),
            shading: Some(cena::cli_args::ShadingArg::Gouraud),
            ..LookArgs::default()
        },
        keep_going: false,
    };
    let img = render_scene_to_image(gpu, &scene, &req).expect("render");
    if std::env::var_os("CENA_KEEP_IMAGES").is_some() {
        let stem = scene_file.file_stem().unwrap().to_string_lossy();
        let _ = std::fs::create_dir_all(evidence_dir());
        img.save(evidence_dir().join(format!("interop_{stem}_t{time}.png")))
            .expect("save");
    }
    img
}

/// Pixels that are not the black background.
fn lit(img: &image::RgbaImage) -> usize {
    img.pixels().filter(|p| p.0[..3] != [0, 0, 0]).count()
}

fn generator(dir: &Path, args: &[&str]) {
    let o = Command::new(env!("CARGO_BIN_EXE_generator"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run generator");
    assert!(
        o.status.success(),
        "generator {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// A camera, two lights and the given groups.
fn world(groups: &str) -> String {
    format!(
        r#"<world><window width="200" height="150"/>
  <camera><position x="3" y="3.5" z="6"/><lookAt x="0" y="0" z="0"/><up x="0" y="1" z="0"/>
    <projection fov="55" near="1" far="100"/></camera>
  <lights><light type="point" posx="4" posy="6" posz="5"/>
    <light type="directional" dirx="-1" diry="0.5" dirz="0.3"/></lights>
  {groups}
</world>"#
    )
}

/// A texture whose every region differs, so a flipped or shifted UV shows.
fn write_texture(path: &Path) {
    let img = image::RgbImage::from_fn(64, 32, |x, y| {
        image::Rgb([
            (x * 4) as u8,
            (y * 8) as u8,
            if (x / 8 + y / 8) % 2 == 0 { 255 } else { 40 },
        ])
    });
    img.save(path).unwrap();
}

#[test]
fn obj_models_render_like_3d_models() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    write_texture(&d.join("tex.png"));
    for ext in ["3d", "obj"] {
        generator(d, &["sphere", "1.2", "16", "12", &format!("sphere.{ext}")]);
        generator(d, &["box", "1.5", "2", &format!("box.{ext}")]);
        generator(
            d,
            &["torus", "1", "0.3", "20", "10", &format!("torus.{ext}")],
        );
        let groups = format!(
            r#"<group><transform><translate x="-2" y="0" z="0"/></transform>
    <models><model file="sphere.{ext}"><texture file="tex.png"/></model></models></group>
  <group><transform><rotate angle="30" x="0" y="1" z="0"/></transform>
    <models><model file="box.{ext}"><color><diffuse R="40" G="200" B="90"/>
      <specular R="255" G="255" B="255"/><shininess value="40"/></color></model></models></group>
  <group><transform><translate x="2" y="0.5" z="0"/><rotate angle="60" x="1" y="0" z="0"/></transform>
    <models><model file="torus.{ext}"><texture file="tex.png"/></model></models></group>"#
        );
        std::fs::write(d.join(format!("{ext}.xml")), world(&groups)).unwrap();
    }
    let from_3d = render(&gpu, &d.join("3d.xml"), 0.0);
    let from_obj = render(&gpu, &d.join("obj.xml"), 0.0);
    let lit = lit(&from_3d);
    assert!(lit > 4000, "the models are drawn ({lit} lit pixels)");
    let stats = check_match(
        "interop_obj_vs_3d",
        &from_obj,
        &from_3d,
        &Tolerance::BACKENDS,
        &evidence_dir(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    eprintln!("obj vs 3d: {stats:?}");
}

/// The scene exported and re-imported: default material everywhere. At
/// t = 0 the file is drawn with its own materials (the exporter's
/// `extras.cena`, here the default); at t = 5 the posed mesh is written
/// without materials and takes the XML default, which is the same look.
const ANIMATED: &str = r#"<group><transform><rotate time="7" x="0" y="1" z="0"/>
    <translate x="2" y="0" z="0"/><scale x="1" y="0.6" z="1"/></transform>
    <models><model file="sphere.3d"/></models>
    <group><transform><rotate time="3" x="0" y="0" z="1"/><translate x="0" y="1.6" z="0"/></transform>
      <models><model file="box.3d"/></models></group></group>
  <group><transform><translate time="8" align="true"><point x="2" y="0" z="2"/>
      <point x="-2" y="1" z="2"/><point x="-2" y="0" z="-2"/><point x="2" y="-1" z="-2"/></translate>
      <rotate angle="20" x="0" y="0" z="1"/></transform>
    <models><model file="cone.3d"/></models></group>
  <group><transform><translate x="-2.5" y="-1" z="0"/><rotate angle="-30" x="1" y="0" z="0"/>
      <scale x="2" y="1" z="1"/></transform>
    <models><model file="box.3d"/></models></group>"#;

/// Lavapipe renders the two within 1/255 (the re-imported mesh is one
/// triangle list already in world coordinates, so vertex maths rounds a
/// little differently); the slack leaves room for other drivers' edges.
const REIMPORT: Tolerance = Tolerance {
    max_mean_abs: 0.003,
    max_fraction_differing: 0.005,
    channel_slack: 4,
};

#[test]
fn an_exported_scene_reimported_as_one_model_renders_the_same_at_t0_and_t5() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    generator(d, &["sphere", "1", "16", "12", "sphere.3d"]);
    generator(d, &["box", "0.8", "2", "box.3d"]);
    generator(d, &["cone", "0.6", "1.2", "12", "3", "cone.3d"]);
    std::fs::write(d.join("scene.xml"), world(ANIMATED)).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_cena"))
        .args(["export", "scene.xml", "-o", "scene.glb"])
        .current_dir(d)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // t = 5: the file's animations played by the glTF reader, posed mesh saved.
    let glb = std::fs::read(d.join("scene.glb")).unwrap();
    let posed = cena_mesh::formats::read_gltf_posed(Path::new("scene.glb"), &glb, Some(5.0))
        .expect("plays the animations");
    cena_mesh::write_model(&d.join("posed5.glb"), &posed).unwrap();
    for (time, model) in [(0.0, "scene.glb"), (5.0, "posed5.glb")] {
        let xml = world(&format!(
            r#"<group><models><model file="{model}"/></models></group>"#
        ));
        let file = d.join(format!("reimport-{time}.xml"));
        std::fs::write(&file, xml).unwrap();
        let original = render(&gpu, &d.join("scene.xml"), time);
        let reimported = render(&gpu, &file, time);
        let n = lit(&original);
        assert!(n > 1800, "the scene is drawn at t={time} ({n} lit pixels)");
        let stats = check_match(
            &format!("interop_reimport_t{time}"),
            &reimported,
            &original,
            &REIMPORT,
            &evidence_dir(),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        eprintln!("reimport at t={time}: {stats:?}");
    }
}

/// Every model a different look: a texture, a specular highlight, an
/// emissive glow with its own ambient.
const LOOKS: &str = r#"<group><transform><translate x="-2" y="0" z="0"/></transform>
    <models><model file="sphere.3d"><texture file="tex.png"/>
      <color><diffuse R="230" G="230" B="200"/></color></model></models></group>
  <group><transform><rotate angle="30" x="0" y="1" z="0"/></transform>
    <models><model file="box.3d"><color><diffuse R="40" G="200" B="90"/>
      <ambient R="10" G="60" B="20"/><specular R="255" G="255" B="255"/>
      <shininess value="40"/></color></model></models></group>
  <group><transform><translate x="2" y="0.5" z="0"/></transform>
    <models><model file="cone.3d"><color><diffuse R="120" G="40" B="160"/>
      <emissive R="60" G="0" B="20"/><ambient R="0" G="0" B="0"/></color></model></models></group>"#;

#[test]
fn an_exported_scene_reimported_keeps_its_materials_and_textures() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    generator(d, &["sphere", "1", "16", "12", "sphere.3d"]);
    generator(d, &["box", "1.2", "2", "box.3d"]);
    generator(d, &["cone", "0.8", "1.5", "16", "3", "cone.3d"]);
    write_texture(&d.join("tex.png"));
    std::fs::write(d.join("looks.xml"), world(LOOKS)).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_cena"))
        .args(["export", "looks.xml", "-o", "looks.glb"])
        .current_dir(d)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let xml = world(r#"<group><models><model file="looks.glb"/></models></group>"#);
    std::fs::write(d.join("looks-reimport.xml"), xml).unwrap();
    let original = render(&gpu, &d.join("looks.xml"), 0.0);
    let reimported = render(&gpu, &d.join("looks-reimport.xml"), 0.0);
    let n = lit(&original);
    assert!(n > 2000, "the models are drawn ({n} lit pixels)");
    let stats = check_match(
        "interop_reimport_looks",
        &reimported,
        &original,
        &REIMPORT,
        &evidence_dir(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    eprintln!("reimport with materials: {stats:?}");
    // The same file under an XML colour is one colour: the override holds.
    let xml = world(
        r#"<group><models><model file="looks.glb"><color><diffuse R="255" G="0" B="0"/>
        <ambient R="0" G="0" B="0"/></color></model></models></group>"#,
    );
    std::fs::write(d.join("looks-red.xml"), xml).unwrap();
    let red = render(&gpu, &d.join("looks-red.xml"), 0.0);
    let not_red = red.pixels().filter(|p| p.0[1] > 8 || p.0[2] > 8).count();
    assert!(
        not_red < 50,
        "{not_red} pixels with green or blue under an all-red XML colour (the texture stays: \
         it is multiplied by red)"
    );
}

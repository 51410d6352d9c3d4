//! glTF models drawn with their own materials and base-colour textures, and
//! the XML's precedence over them, judged by rendered pixels.
//!
//! Every scene looks straight at quads facing +Z under one white
//! directional light from +Z, so a pixel's colour is, per channel,
//! `clamp(emissive + ambient + diffuse, 0, 1) × texel` (global ambient 1,
//! N·L = 1, no specular: the materials are fully rough). Expected colours
//! are computed from that and compared within 3/255 per channel over a 5×5
//! patch (interpolation and rounding on software rasterisers stay within 1).

use std::path::{Path, PathBuf};

use cena_mesh::formats::{GlbBuilder, GlbGeometry};
use cena_mesh::{Mesh, Primitives, Vertex};
use cena_render::{Frame, Gpu, LoadSettings, RenderOptions, SceneRenderer};
use cena_scene::{LoadOptions, Scene};
use serde_json::{Value, json};

const SIZE: u32 = 128;
const TOLERANCE: i32 = 3;

fn gpu() -> Option<Gpu> {
    cena_testkit::gpu_or_skip(Gpu::headless())
}

/// A quad facing +Z over x0..x1, y0..y1, with UVs 0–1 in cena's convention (t up).
fn quad(x0: f32, x1: f32, y0: f32, y1: f32) -> Mesh {
    let n = [0.0, 0.0, 1.0];
    Mesh {
        vertices: vec![
            Vertex::new([x0, y0, 0.0], n, [0.0, 0.0]),
            Vertex::new([x1, y0, 0.0], n, [1.0, 0.0]),
            Vertex::new([x1, y1, 0.0], n, [1.0, 1.0]),
            Vertex::new([x0, y1, 0.0], n, [0.0, 1.0]),
        ],
        primitives: Primitives::Triangles(vec![0, 1, 2, 0, 2, 3]),
    }
}

fn prim(g: GlbGeometry, material: usize) -> Value {
    json!({"attributes": {"POSITION": g.position, "NORMAL": g.normal, "TEXCOORD_0": g.uv},
        "indices": g.indices, "material": material})
}

fn rough(base: [f32; 3]) -> Value {
    json!({"pbrMetallicRoughness": {"baseColorFactor": [base[0], base[1], base[2], 1.0],
        "metallicFactor": 0.0, "roughnessFactor": 1.0}})
}

const LEFT: [f32; 3] = [0.6, 0.2, 0.1];
const RIGHT: [f32; 3] = [0.1, 0.3, 0.6];

/// One mesh, two primitives: a LEFT quad and a RIGHT quad.
fn two_materials() -> Vec<u8> {
    let mut b = GlbBuilder::new();
    let l = b.add_geometry(&quad(-1.2, -0.2, -0.5, 0.5));
    let r = b.add_geometry(&quad(0.2, 1.2, -0.5, 0.5));
    let ml = b.add_material(rough(LEFT));
    let mr = b.add_material(rough(RIGHT));
    b.add_object("meshes", json!({"primitives": [prim(l, ml), prim(r, mr)]}));
    let node = b.add_node(json!({"mesh": 0}));
    b.finish(&[node])
}

fn png(img: &image::RgbaImage) -> Vec<u8> {
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png).unwrap();
    out.into_inner()
}

/// 4×4, one colour per 2×2 quadrant: red top left, green top right, blue
/// bottom left, white bottom right (row 0 is the image's top).
fn quadrants() -> image::RgbaImage {
    image::RgbaImage::from_fn(4, 4, |x, y| match (x < 2, y < 2) {
        (true, true) => image::Rgba([255, 0, 0, 255]),
        (false, true) => image::Rgba([0, 255, 0, 255]),
        (true, false) => image::Rgba([0, 0, 255, 255]),
        (false, false) => image::Rgba([255, 255, 255, 255]),
    })
}

/// A quad over -1..1² with `image` as its base-colour texture (factor
/// 0.6), `transform` as its KHR_texture_transform and `sampler` as its sampler.
fn textured(image: &[u8], sampler: Value, transform: Option<Value>) -> Vec<u8> {
    let mut b = GlbBuilder::new();
    let g = b.add_geometry(&quad(-1.0, 1.0, -1.0, 1.0));
    let view = b.add_view(image, None, None);
    b.add_object(
        "images",
        json!({"bufferView": view, "mimeType": "image/png", "name": "tiles"}),
    );
    b.add_object("samplers", sampler);
    b.add_object("textures", json!({"source": 0, "sampler": 0}));
    let mut m = rough([0.6; 3]);
    let mut info = json!({"index": 0});
    if let Some(t) = transform {
        info["extensions"] = json!({"KHR_texture_transform": t});
    }
    m["pbrMetallicRoughness"]["baseColorTexture"] = info;
    let mi = b.add_material(m);
    b.add_object("meshes", json!({"primitives": [prim(g, mi)]}));
    let node = b.add_node(json!({"mesh": 0}));
    b.finish(&[node])
}

/// The course-dialect scene around `model` (its inner XML given).
fn world(model: &str) -> String {
    format!(
        r#"<world><window width="{SIZE}" height="{SIZE}"/>
  <camera><position x="0" y="0" z="5"/><lookAt x="0" y="0" z="0"/><up x="0" y="1" z="0"/>
    <projection fov="40" near="1" far="20"/></camera>
  <lights><light type="directional" dirx="0" diry="0" dirz="1"/></lights>
  <group><models>{model}</models></group></world>"#
    )
}

struct Fixture {
    dir: tempfile::TempDir,
}

impl Fixture {
    fn new() -> Self {
        Self {
            dir: tempfile::tempdir().unwrap(),
        }
    }

    fn write(&self, name: &str, bytes: &[u8]) -> PathBuf {
        let p = self.dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    }

    fn scene(&self, xml: &str) -> Scene {
        let path = self.dir.path().join("scene.xml");
        cena_scene::load_str_with(xml, &path, &LoadOptions::default()).expect("scene loads")
    }
}

fn render_with(
    gpu: &Gpu,
    scene: &Scene,
    settings: &LoadSettings,
) -> (image::RgbaImage, Vec<String>) {
    let mut r = SceneRenderer::new(gpu, scene, cena_render::OFFSCREEN_FORMAT, settings)
        .expect("renderer loads the scene");
    let frame = Frame::from_scene_camera(&scene.camera, 1.0, 0.0, RenderOptions::default());
    let img = cena_render::render_to_image(gpu, &mut r, scene, (SIZE, SIZE), &frame).unwrap();
    (img, r.warnings().iter().map(ToString::to_string).collect())
}

fn render(gpu: &Gpu, scene: &Scene) -> image::RgbaImage {
    render_with(gpu, scene, &LoadSettings::default()).0
}

/// The pixel of world point (x, y, 0) seen by [`world`]'s camera.
fn pixel_of(x: f32, y: f32) -> (u32, u32) {
    let half = 5.0 * 20f32.to_radians().tan();
    let px = |v: f32| (SIZE as f32 * 0.5 * (1.0 + v / half)).round() as u32;
    (px(x), SIZE - px(y))
}

/// Asserts that the 5×5 patch around world (x, y) is `want` (0–1 RGB).
fn expect_colour(img: &image::RgbaImage, what: &str, x: f32, y: f32, want: [f32; 3]) {
    let (cx, cy) = pixel_of(x, y);
    let want = want.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as i32);
    for py in cy - 2..=cy + 2 {
        for px in cx - 2..=cx + 2 {
            let got = img.get_pixel(px, py).0;
            let off = (0..3)
                .map(|k| (got[k] as i32 - want[k]).abs())
                .max()
                .unwrap();
            if off > TOLERANCE {
                let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/test-images");
                let _ = std::fs::create_dir_all(&dir);
                let path = dir.join(format!("gltf-{}.png", what.replace(' ', "-")));
                let _ = img.save(&path);
                panic!(
                    "{what}: pixel ({px}, {py}) is {:?}, expected {want:?} within {TOLERANCE} (image: {})",
                    &got[..3],
                    path.display()
                );
            }
        }
    }
}

/// Lit colour of a fully rough material with base `c` under the scene's light.
fn lit(c: [f32; 3]) -> [f32; 3] {
    c.map(|x| x * (1.0 + cena_mesh::formats::AMBIENT_FRACTION))
}

#[test]
fn each_part_is_drawn_in_its_own_material() {
    let Some(gpu) = gpu() else { return };
    let f = Fixture::new();
    f.write("two.glb", &two_materials());
    let img = render(&gpu, &f.scene(&world(r#"<model file="two.glb"/>"#)));
    expect_colour(&img, "left part", -0.7, 0.0, lit(LEFT));
    expect_colour(&img, "right part", 0.7, 0.0, lit(RIGHT));
    expect_colour(&img, "the gap", 0.0, 0.0, [0.0; 3]);
}

#[test]
fn an_embedded_texture_shows_the_right_way_up() {
    let Some(gpu) = gpu() else { return };
    let f = Fixture::new();
    let glb = textured(&png(&quadrants()), json!({}), None);
    f.write("tex.glb", &glb);
    let img = render(&gpu, &f.scene(&world(r#"<model file="tex.glb"/>"#)));
    let k = lit([0.6; 3])[0];
    expect_colour(&img, "top left", -0.5, 0.5, [k, 0.0, 0.0]);
    expect_colour(&img, "top right", 0.5, 0.5, [0.0, k, 0.0]);
    expect_colour(&img, "bottom left", -0.5, -0.5, [0.0, 0.0, k]);
    expect_colour(&img, "bottom right", 0.5, -0.5, [k, k, k]);
}

#[test]
fn a_gltf_with_an_external_image_shows_it() {
    let Some(gpu) = gpu() else { return };
    let f = Fixture::new();
    f.write("tiles.png", &png(&quadrants()));
    // The textured GLB as a .gltf: JSON with the buffer as a .bin file
    // and the image as a file instead of a buffer view.
    let glb = textured(&png(&quadrants()), json!({}), None);
    let json_len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    let mut doc: Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    f.write("tex.bin", &glb[20 + json_len + 8..]);
    doc["buffers"][0]["uri"] = json!("tex.bin");
    doc["images"][0] = json!({"uri": "tiles.png"});
    f.write("tex.gltf", &serde_json::to_vec(&doc).unwrap());
    let img = render(&gpu, &f.scene(&world(r#"<model file="tex.gltf"/>"#)));
    let k = lit([0.6; 3])[0];
    expect_colour(&img, "external top left", -0.5, 0.5, [k, 0.0, 0.0]);
    expect_colour(&img, "external bottom right", 0.5, -0.5, [k, k, k]);
}

#[test]
fn xml_colours_replace_the_files_materials_in_both_dialects() {
    let Some(gpu) = gpu() else { return };
    let f = Fixture::new();
    f.write("two.glb", &two_materials());
    let xml = world(
        r#"<model file="two.glb"><color><diffuse R="0" G="255" B="0"/>
           <ambient R="0" G="0" B="0"/></color></model>"#,
    );
    let img = render(&gpu, &f.scene(&xml));
    expect_colour(&img, "world colour, left", -0.7, 0.0, [0.0, 1.0, 0.0]);
    expect_colour(&img, "world colour, right", 0.7, 0.0, [0.0, 1.0, 0.0]);
    // The 2021 dialect: a <color> (glColor, with GL_COLOR_MATERIAL) sets
    // ambient and diffuse; material attributes alone are overridden by the
    // current colour, white; neither keeps the file's.
    let scene2021 = |color: &str, attrs: &str| {
        let xml = format!(
            r#"<scene><lights><light type="DIRECTIONAL" x="0" y="0" z="1"/></lights>
               <group>{color}<models><model file="two.glb" {attrs}/></models></group></scene>"#
        );
        let mut s = f.scene(&xml);
        s.camera = f.scene(&world("")).camera;
        s
    };
    let img = render(&gpu, &scene2021(r#"<color r="0" g="1" b="0"/>"#, ""));
    expect_colour(&img, "2021 colour", -0.7, 0.0, [0.0, 1.0, 0.0]);
    let img = render(&gpu, &scene2021("", r#"diffR="0" diffG="0.2" diffB="0""#));
    expect_colour(
        &img,
        "2021 attributes under the white colour",
        -0.7,
        0.0,
        [1.0; 3],
    );
    let img = render(&gpu, &scene2021("", ""));
    expect_colour(&img, "2021 file material, left", -0.7, 0.0, lit(LEFT));
    expect_colour(&img, "2021 file material, right", 0.7, 0.0, lit(RIGHT));
}

#[test]
fn an_xml_texture_replaces_the_files_texture_and_keeps_its_material() {
    let Some(gpu) = gpu() else { return };
    let f = Fixture::new();
    f.write("tex.glb", &textured(&png(&quadrants()), json!({}), None));
    let teal = image::RgbaImage::from_pixel(2, 2, image::Rgba([0, 200, 100, 255]));
    f.write("teal.png", &png(&teal));
    let xml = world(r#"<model file="tex.glb"><texture file="teal.png"/></model>"#);
    let img = render(&gpu, &f.scene(&xml));
    let k = lit([0.6; 3])[0];
    for (x, y) in [(-0.5, 0.5), (0.5, -0.5)] {
        expect_colour(
            &img,
            "xml texture",
            x,
            y,
            [0.0, k * 200.0 / 255.0, k * 100.0 / 255.0],
        );
    }
}

#[test]
fn sampler_wrap_modes_and_texture_transforms_are_honoured() {
    let Some(gpu) = gpu() else { return };
    let f = Fixture::new();
    // Left half red, right half green; the transform spans u over 0..2.
    let halves = image::RgbaImage::from_fn(4, 4, |x, _| {
        image::Rgba(if x < 2 {
            [255, 0, 0, 255]
        } else {
            [0, 255, 0, 255]
        })
    });
    let twice = Some(json!({"scale": [2.0, 1.0]}));
    let k = lit([0.6; 3])[0];
    for (name, wrap, want) in [
        ("repeat", 10497, [k, 0.0, 0.0]),
        ("clamp", 33071, [0.0, k, 0.0]),
    ] {
        let glb = textured(
            &png(&halves),
            json!({"wrapS": wrap, "wrapT": 10497}),
            twice.clone(),
        );
        f.write(&format!("{name}.glb"), &glb);
        let img = render(
            &gpu,
            &f.scene(&world(&format!(r#"<model file="{name}.glb"/>"#))),
        );
        // x = 0.25 is u = 1.25: the red half again when repeating, the
        // last (green) column when clamped.
        expect_colour(&img, name, 0.25, 0.0, want);
        expect_colour(
            &img,
            &format!("{name} first half"),
            -0.75,
            0.0,
            [k, 0.0, 0.0],
        );
    }
}

#[test]
fn a_broken_embedded_image_is_an_error_naming_it_or_a_checkerboard_with_keep_going() {
    let Some(gpu) = gpu() else { return };
    let f = Fixture::new();
    f.write(
        "broken.glb",
        &textured(b"\x89PNG\r\n\x1a\nnot really", json!({}), None),
    );
    let scene = f.scene(&world(r#"<model file="broken.glb"/>"#));
    let err = SceneRenderer::new(
        &gpu,
        &scene,
        cena_render::OFFSCREEN_FORMAT,
        &LoadSettings::default(),
    )
    .err()
    .expect("a broken image fails the load")
    .to_string();
    assert!(
        err.contains("broken.glb") && err.contains("image 0 ('tiles')"),
        "{err}"
    );
    assert!(err.contains("scene.xml:5:"), "names the <model>: {err}");
    let keep = LoadSettings { keep_going: true };
    let (img, warnings) = render_with(&gpu, &scene, &keep);
    assert!(
        warnings
            .iter()
            .any(|w| w.contains("image 0 ('tiles')") && w.contains("checkerboard")),
        "{warnings:?}"
    );
    // The checkerboard is magenta and black: magenta shows somewhere.
    let magenta = img
        .pixels()
        .filter(|p| p.0[0] > 100 && p.0[1] < 20 && p.0[2] > 100)
        .count();
    assert!(magenta > 100, "{magenta} magenta pixels");
}

/// A renderer of `scene` and the frame its camera sees, default options.
fn renderer_and_frame(
    gpu: &cena_render::Gpu,
    scene: &cena_scene::Scene,
) -> (SceneRenderer, Frame<'static>) {
    let r = SceneRenderer::new(
        gpu,
        scene,
        cena_render::OFFSCREEN_FORMAT,
        &LoadSettings::default(),
    )
    .unwrap();
    let frame = Frame::from_scene_camera(&scene.camera, 1.0, 0.0, RenderOptions::default());
    (r, frame)
}

#[test]
fn a_reload_of_a_changed_gltf_reads_its_new_materials() {
    let Some(gpu) = gpu() else { return };
    let f = Fixture::new();
    let path = f.write("two.glb", &two_materials());
    let scene = f.scene(&world(r#"<model file="two.glb"/>"#));
    let (mut r, frame) = renderer_and_frame(&gpu, &scene);
    // Swap the two materials in the file and reload it.
    let mut b = GlbBuilder::new();
    let l = b.add_geometry(&quad(-1.2, -0.2, -0.5, 0.5));
    let m = b.add_material(rough(RIGHT));
    b.add_object("meshes", json!({"primitives": [prim(l, m)]}));
    let node = b.add_node(json!({"mesh": 0}));
    std::fs::write(&path, b.finish(&[node])).unwrap();
    r.reload(&gpu, &scene, std::slice::from_ref(&path)).unwrap();
    let img = cena_render::render_to_image(&gpu, &mut r, &scene, (SIZE, SIZE), &frame).unwrap();
    expect_colour(&img, "reloaded left", -0.7, 0.0, lit(RIGHT));
    expect_colour(&img, "reloaded right is gone", 0.7, 0.0, [0.0; 3]);
    // A reload that fails keeps what was drawn.
    std::fs::write(&path, b"not a glTF file").unwrap();
    assert!(r.reload(&gpu, &scene, std::slice::from_ref(&path)).is_err());
    let img = cena_render::render_to_image(&gpu, &mut r, &scene, (SIZE, SIZE), &frame).unwrap();
    expect_colour(&img, "after a failed reload", -0.7, 0.0, lit(RIGHT));
}

#[test]
fn instances_and_culling_count_parts() {
    let Some(gpu) = gpu() else { return };
    let f = Fixture::new();
    f.write("two.glb", &two_materials());
    let models = r#"<model file="two.glb"/></models></group>
      <group><transform><translate x="0" y="1.2" z="0"/></transform><models><model file="two.glb"/>"#;
    let scene = f.scene(&world(models));
    let (mut r, frame) = renderer_and_frame(&gpu, &scene);
    let target = cena_render::Offscreen::new(&gpu, SIZE, SIZE).unwrap();
    let stats = r
        .render(&gpu, &target.target(), &scene, &frame)
        .expect("its own scene");
    assert_eq!(
        stats.instances_drawn, 4,
        "two instances × two parts: {stats:?}"
    );
    assert_eq!(
        stats.draw_calls, 2,
        "one instanced draw per part: {stats:?}"
    );
    // Picking still sees the scene's two instances, with the whole model's bounds.
    assert_eq!(r.instances().len(), 2);
    let (_, radius) = r
        .world_sphere(&r.instances()[0])
        .expect("bounds of the model");
    assert!(radius > 1.2, "both parts inside: {radius}");
}

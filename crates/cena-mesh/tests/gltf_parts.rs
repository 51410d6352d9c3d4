//! The glTF reader's parts: one mesh per material with the material's
//! factors, its base-colour texture's image bytes (GLB buffer view, data:
//! URI, external file) and wrap modes, and the mapping onto cena's
//! fixed-function material.

mod common;

use common::quad;

use std::path::Path;

use cena_mesh::formats::{
    GlbBuilder, GlbGeometry, TextureWrap, read_gltf, read_gltf_parts, shininess_for_roughness,
    uv_matrix,
};
use glam::{Vec2, Vec3};
use serde_json::{Value, json};

fn primitive(g: GlbGeometry, material: Option<usize>) -> Value {
    let mut p = json!({"attributes": {"POSITION": g.position, "NORMAL": g.normal,
        "TEXCOORD_0": g.uv}, "indices": g.indices});
    if let Some(m) = material {
        p["material"] = json!(m);
    }
    p
}

/// A GLB with one mesh of one primitive per entry of `materials` (a quad
/// each, side by side), on one node translated by (0, 0, 2).
fn glb(b: &mut GlbBuilder, materials: &[Option<Value>]) -> Vec<u8> {
    let mut prims = Vec::new();
    for (k, m) in materials.iter().enumerate() {
        let x = k as f32 * 1.5;
        let g = b.add_geometry(&quad(x, x + 1.0));
        let index = m.clone().map(|m| b.add_material(m));
        prims.push(primitive(g, index));
    }
    b.add_object("meshes", json!({"primitives": prims}));
    let node = b.add_node(json!({"mesh": 0, "translation": [0.0, 0.0, 2.0]}));
    std::mem::take(b).finish(&[node])
}

fn png_2x2() -> Vec<u8> {
    let img = image::RgbaImage::from_fn(2, 2, |x, y| match (x, y) {
        (0, 0) => image::Rgba([255, 0, 0, 255]),
        (1, 0) => image::Rgba([0, 255, 0, 255]),
        (0, 1) => image::Rgba([0, 0, 255, 255]),
        _ => image::Rgba([255, 255, 255, 255]),
    });
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png).unwrap();
    out.into_inner()
}

fn pbr(base: [f32; 4], metallic: f32, roughness: f32) -> Value {
    json!({"pbrMetallicRoughness": {"baseColorFactor": base,
        "metallicFactor": metallic, "roughnessFactor": roughness}})
}

fn close(a: Vec3, b: Vec3) -> bool {
    (a - b).abs().max_element() < 1e-5
}

#[test]
fn primitives_split_by_material_with_their_factors_and_node_transform() {
    let mut b = GlbBuilder::new();
    let mut red = pbr([0.8, 0.1, 0.1, 1.0], 0.0, 1.0);
    red["emissiveFactor"] = json!([0.5, 0.25, 0.0]);
    red["extensions"] = json!({"KHR_materials_emissive_strength": {"emissiveStrength": 2.0}});
    red["name"] = json!("red");
    let blue = pbr([0.1, 0.2, 0.9, 1.0], 1.0, 0.5);
    let bytes = glb(&mut b, &[Some(red), Some(blue), None, None]);
    let model = read_gltf_parts(Path::new("two.glb"), &bytes, None).unwrap();
    // Two materials plus the material-less primitives merged into one part.
    assert_eq!(
        model.parts.len(),
        3,
        "{:?}",
        model.parts.iter().map(|p| &p.material).collect::<Vec<_>>()
    );
    let r = model.parts[0]
        .material
        .as_ref()
        .expect("red has a material");
    assert_eq!(r.name.as_deref(), Some("red"));
    assert_eq!(r.base_color, [0.8, 0.1, 0.1, 1.0]);
    assert_eq!(r.emissive, [1.0, 0.5, 0.0], "factor × strength");
    let gl = r.to_gl();
    assert!(close(gl.diffuse, Vec3::new(0.8, 0.1, 0.1)), "{gl:?}");
    assert!(close(gl.ambient, Vec3::new(0.2, 0.025, 0.025)), "{gl:?}");
    assert!(close(gl.specular, Vec3::ZERO), "rough dielectric: {gl:?}");
    assert!(close(gl.emissive, Vec3::new(1.0, 0.5, 0.0)), "{gl:?}");
    assert_eq!(gl.shininess, 0.0);
    let blue = model.parts[1].material.as_ref().unwrap().to_gl();
    assert!(
        close(blue.specular, Vec3::new(0.05, 0.1, 0.45)),
        "metal F0 = base × (1 − r): {blue:?}"
    );
    assert!(
        (blue.shininess - 30.0).abs() < 1e-3,
        "2/0.5⁴ − 2 = 30: {blue:?}"
    );
    assert!(model.parts[2].material.is_none());
    assert_eq!(model.parts[2].mesh.triangle_count(), 4, "two quads merged");
    // The node's translation is applied; the parts together are the merged read.
    assert!(
        model.parts[0]
            .mesh
            .vertices
            .iter()
            .all(|v| v.position[2] == 2.0)
    );
    let merged = read_gltf(Path::new("two.glb"), &bytes).unwrap();
    assert_eq!(merged.triangle_count(), model.merged().triangle_count());
    assert_eq!(merged.vertices.len(), 16);
    assert!(
        model.images.is_empty() && model.warnings.is_empty(),
        "{:?}",
        model.warnings
    );
}

#[test]
fn an_embedded_texture_comes_with_its_bytes_wrap_modes_and_uvs_right_way_up() {
    let mut b = GlbBuilder::new();
    let png = png_2x2();
    let view = b.add_view(&png, None, None);
    b.add_object(
        "images",
        json!({"bufferView": view, "mimeType": "image/png", "name": "quads"}),
    );
    b.add_object("samplers", json!({"wrapS": 33071, "wrapT": 33648}));
    b.add_object("textures", json!({"source": 0, "sampler": 0}));
    let mut m = pbr([1.0; 4], 0.0, 1.0);
    m["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 0});
    let bytes = glb(&mut b, &[Some(m)]);
    let model = read_gltf_parts(Path::new("tex.glb"), &bytes, None).unwrap();
    let tex = model.parts[0]
        .material
        .as_ref()
        .unwrap()
        .base_color_texture
        .clone()
        .unwrap();
    assert_eq!(
        (tex.wrap_s, tex.wrap_t),
        (TextureWrap::ClampToEdge, TextureWrap::MirroredRepeat)
    );
    assert_eq!(model.images.len(), 1);
    assert_eq!(model.images[tex.image].label, "image 0 ('quads')");
    assert_eq!(model.images[0].bytes.as_deref(), Ok(&png[..]));
    // cena keeps t up: the quad's top-left corner reads t = 1 (glTF v = 0).
    let top_left = model.parts[0]
        .mesh
        .vertices
        .iter()
        .find(|v| v.position[0] == 0.0 && v.position[1] == 0.5)
        .unwrap();
    assert_eq!(top_left.uv, [0.0, 1.0]);
}

#[test]
fn a_gltf_with_an_external_image_and_one_with_a_data_uri() {
    let dir = tempfile::tempdir().unwrap();
    let png = png_2x2();
    std::fs::write(dir.path().join("my image.png"), &png).unwrap();
    // A .gltf whose buffer is a data: URI and whose image is a file next to it.
    let mut b = GlbBuilder::new();
    let mut m = pbr([1.0; 4], 0.0, 1.0);
    m["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 0});
    b.add_object("images", json!({"uri": "my%20image.png"}));
    b.add_object("textures", json!({"source": 0}));
    let glb_bytes = glb(&mut b, &[Some(m)]);
    let (mut doc, bin) = split_glb(&glb_bytes);
    doc["buffers"][0]["uri"] = json!(format!(
        "data:application/octet-stream;base64,{}",
        base64(&bin)
    ));
    let external = dir.path().join("external.gltf");
    std::fs::write(&external, serde_json::to_vec(&doc).unwrap()).unwrap();
    let model = read_gltf_parts(&external, &[], None).unwrap();
    // URIs are read like buffers, zero-padded to 4 bytes; decoders ignore the tail.
    let bytes = model.images[0].bytes.as_ref().expect("the file is read");
    assert_eq!(&bytes[..png.len()], &png[..]);
    assert!(bytes[png.len()..].iter().all(|&b| b == 0) && bytes.len() < png.len() + 4);
    assert_eq!(model.images[0].label, "image 0 ('my%20image.png')");
    // The same image as a data: URI.
    doc["images"][0]["uri"] = json!(format!("data:image/png;base64,{}", base64(&png)));
    let inline = dir.path().join("inline.gltf");
    std::fs::write(&inline, serde_json::to_vec(&doc).unwrap()).unwrap();
    let model = read_gltf_parts(&inline, &[], None).unwrap();
    let bytes = model.images[0].bytes.as_ref().unwrap();
    assert_eq!(&bytes[..png.len()], &png[..]);
    assert_eq!(model.images[0].label, "image 0");
    // A missing file is reported with the image, not as a failed read.
    doc["images"][0]["uri"] = json!("gone.png");
    let missing = dir.path().join("missing.gltf");
    std::fs::write(&missing, serde_json::to_vec(&doc).unwrap()).unwrap();
    let model = read_gltf_parts(&missing, &[], None).unwrap();
    let why = model.images[0].bytes.as_ref().unwrap_err();
    assert!(why.contains("gone.png"), "{why}");
}

#[test]
fn what_export_kept_in_extras_comes_back_verbatim_unless_stale() {
    let cena = json!({"diffuse": [0.3, 0.4, 0.5], "ambient": [0.1, 0.0, 0.2],
        "specular": [1.0, 1.0, 1.0], "emissive": [0.0, 0.0, 0.0], "shininess": 40.0});
    let mut fresh = pbr([0.3, 0.4, 0.5, 1.0], 0.0, 0.47);
    fresh["extras"] = json!({"cena": cena});
    let mut stale = fresh.clone();
    stale["pbrMetallicRoughness"]["baseColorFactor"] = json!([0.9, 0.4, 0.5, 1.0]);
    let bytes = glb(&mut GlbBuilder::new(), &[Some(fresh), Some(stale)]);
    let model = read_gltf_parts(Path::new("x.glb"), &bytes, None).unwrap();
    let fresh = model.parts[0].material.as_ref().unwrap().to_gl();
    assert!(close(fresh.ambient, Vec3::new(0.1, 0.0, 0.2)), "{fresh:?}");
    assert!(
        close(fresh.specular, Vec3::ONE) && fresh.shininess == 40.0,
        "{fresh:?}"
    );
    let stale = model.parts[1].material.as_ref().unwrap().to_gl();
    assert!(
        close(stale.diffuse, Vec3::new(0.9, 0.4, 0.5)),
        "factors win: {stale:?}"
    );
    assert!(
        close(stale.ambient, Vec3::new(0.9, 0.4, 0.5) * 0.25),
        "{stale:?}"
    );
}

#[test]
fn unlit_uv_sets_transforms_and_lost_features() {
    let mut b = GlbBuilder::new();
    let png = png_2x2();
    let view = b.add_view(&png, None, None);
    b.add_object(
        "images",
        json!({"bufferView": view, "mimeType": "image/png"}),
    );
    b.add_object("textures", json!({"source": 0}));
    let mut unlit = pbr([0.2, 0.6, 0.4, 0.5], 0.0, 1.0);
    unlit["extensions"] = json!({"KHR_materials_unlit": {}});
    unlit["alphaMode"] = json!("BLEND");
    let mut second_set = pbr([1.0; 4], 0.0, 1.0);
    second_set["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 0, "texCoord": 1});
    let mut moved = pbr([1.0; 4], 0.0, 1.0);
    moved["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 0,
        "extensions": {"KHR_texture_transform": {"offset": [0.5, 0.0], "scale": [0.5, 0.5]}}});
    moved["normalTexture"] = json!({"index": 0});
    let bytes = glb(&mut b, &[Some(unlit), Some(second_set), Some(moved)]);
    let model = read_gltf_parts(Path::new("lost.glb"), &bytes, None).unwrap();
    let unlit = model.parts[0].material.as_ref().unwrap().to_gl();
    assert!(close(unlit.emissive, Vec3::new(0.2, 0.6, 0.4)) && unlit.diffuse == Vec3::ZERO);
    assert!(
        model.parts[1]
            .material
            .as_ref()
            .unwrap()
            .base_color_texture
            .is_none()
    );
    // The transform is baked into the part's UVs: glTF (u, v) → (0.5 + u/2, v/2).
    let moved = &model.parts[2].mesh.vertices;
    let top_right = moved
        .iter()
        .find(|v| v.position[1] == 0.5 && v.uv[0] > 0.9)
        .unwrap();
    assert!(
        (Vec2::from(top_right.uv) - Vec2::new(1.0, 1.0)).length() < 1e-6,
        "{top_right:?}"
    );
    let bottom_left = moved
        .iter()
        .find(|v| v.position[1] == -0.5 && v.uv[0] < 0.6)
        .unwrap();
    assert!(
        (Vec2::from(bottom_left.uv) - Vec2::new(0.5, 0.5)).length() < 1e-6,
        "{bottom_left:?}"
    );
    let w = model.warnings.join("\n");
    assert!(w.contains("material 0: not drawn: transparency"), "{w}");
    assert!(w.contains("TEXCOORD_1"), "{w}");
    assert!(w.contains("material 2: not drawn: normal map"), "{w}");
}

#[test]
fn texture_transform_rotation_follows_the_extension_example() {
    // KHR_texture_transform's README: offset (0, 1), rotation π/2, scale ½
    // uses the lower-left quadrant of the image (v down: u 0–½, v ½–1).
    let m = uv_matrix([0.0, 1.0], std::f32::consts::FRAC_PI_2, [0.5, 0.5]);
    for (u, v) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0), (0.3, 0.7)] {
        let t = m.transform_point2(Vec2::new(u, v));
        assert!(
            (-1e-6..=0.5 + 1e-6).contains(&t.x) && (0.5 - 1e-6..=1.0 + 1e-6).contains(&t.y),
            "({u}, {v}) → {t}"
        );
    }
}

#[test]
fn shininess_inverts_the_exporters_roughness() {
    for n in [1.0f32, 10.0, 40.0, 128.0] {
        let r = (2.0 / (n + 2.0)).powf(0.25);
        assert!((shininess_for_roughness(r) - n).abs() < 1e-2 * n, "{n}");
    }
    assert_eq!(shininess_for_roughness(1.0), 0.0);
    assert_eq!(shininess_for_roughness(0.0), 128.0);
    assert_eq!(shininess_for_roughness(f32::NAN), 128.0);
}

#[test]
fn a_file_without_materials_is_one_part_without_a_material() {
    let bytes = cena_mesh::formats::mesh_to_glb(&quad(0.0, 1.0));
    let model = read_gltf_parts(Path::new("plain.glb"), &bytes, None).unwrap();
    assert_eq!(model.parts.len(), 1);
    assert!(model.parts[0].material.is_none());
}

/// The JSON and BIN chunks of a GLB.
fn split_glb(glb: &[u8]) -> (Value, Vec<u8>) {
    let u32_at = |i: usize| u32::from_le_bytes(glb[i..i + 4].try_into().unwrap()) as usize;
    let json_len = u32_at(12);
    let doc: Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    let bin_len = u32_at(bin_at);
    (doc, glb[bin_at + 8..bin_at + 8 + bin_len].to_vec())
}

fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::new();
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                out.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

#[test]
fn a_glb_may_not_read_other_files() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("next.png"), png_2x2()).unwrap();
    let mut b = GlbBuilder::new();
    let mut m = pbr([1.0; 4], 0.0, 1.0);
    m["pbrMetallicRoughness"]["baseColorTexture"] = json!({"index": 0});
    b.add_object("images", json!({"uri": "next.png"}));
    b.add_object("textures", json!({"source": 0}));
    let bytes = glb(&mut b, &[Some(m)]);
    let model = read_gltf_parts(&dir.path().join("x.glb"), &bytes, None).unwrap();
    let why = model.images[0].bytes.as_ref().unwrap_err();
    assert!(why.contains("must embed its images"), "{why}");
}

#[test]
fn zero_normals_in_a_gltf_are_repaired_and_reported() {
    let mut m = quad(0.0, 1.0);
    m.vertices[1].normal = [0.0; 3];
    m.vertices[2].normal = [0.0; 3];
    let glb = cena_mesh::formats::mesh_to_glb(&m);
    let back = read_gltf(Path::new("z.glb"), &glb).unwrap();
    for (i, v) in back.vertices.iter().enumerate() {
        assert_eq!(v.normal, [0.0, 0.0, 1.0], "vertex {i}");
    }
    let parts = read_gltf_parts(Path::new("z.glb"), &glb, None).unwrap();
    assert_eq!(
        parts.warnings,
        vec![
            "2 of 4 vertex normals were zero or not finite; replaced them with the normals \
             of their triangles"
                .to_string()
        ]
    );
}

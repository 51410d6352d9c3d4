//! Reading through the file-access seam: a model read from files held in
//! memory ([`cena_source::Memory`]) is the model read from the disk, with
//! the same errors word for word: every model and patch file of the
//! workspace (scenes, bad inputs, lenient inputs) and the course, and
//! `.gltf` files whose buffers and images are files beside them.

mod common;

use common::quad;

use std::path::{Path, PathBuf};

use cena_mesh::formats::{
    GlbBuilder, ModelFormat, read_gltf_parts, read_gltf_parts_from, read_gltf_posed,
    read_gltf_posed_from,
};
use cena_mesh::patch::{parse_patch_file, parse_patch_file_from};
use cena_mesh::{read_model, read_model_from};
use cena_source::{Memory, Source};
use serde_json::{Value, json};

/// The files of the workspace's scenes, bad and lenient inputs, and of the
/// course when it is here, with a memory holding them all.
fn workspace_files() -> (Vec<PathBuf>, Memory) {
    let files = cena_testkit::input_corpus();
    let memory = files
        .iter()
        .map(|f| (f, std::fs::read(f).expect("readable")))
        .collect();
    (files, memory)
}

#[test]
fn every_model_and_patch_reads_the_same_from_memory_as_from_disk() {
    let (files, memory) = workspace_files();
    let (mut models, mut failed) = (0, 0);
    for f in &files {
        if ModelFormat::from_path(f).is_some() {
            let disk = read_model(f).map_err(|e| e.to_string());
            let from_memory = read_model_from(&memory, f).map_err(|e| e.to_string());
            assert!(
                disk == from_memory,
                "{}:\ndisk:   {disk:?}\nmemory: {from_memory:?}",
                f.display()
            );
            models += 1;
            failed += usize::from(disk.is_err());
            if ModelFormat::from_path(f) == Some(ModelFormat::Glb) {
                let bytes = std::fs::read(f).unwrap();
                let disk = read_gltf_parts(f, &bytes, None).map(|m| format!("{m:?}"));
                let from_memory =
                    read_gltf_parts_from(&memory, f, &bytes, None).map(|m| format!("{m:?}"));
                assert_eq!(
                    disk.map_err(|e| e.to_string()),
                    from_memory.map_err(|e| e.to_string()),
                    "{}",
                    f.display()
                );
            }
        } else if f.extension().is_some_and(|x| x == "patch") {
            let disk = parse_patch_file(f).map(|p| format!("{p:?}"));
            let from_memory = parse_patch_file_from(&memory, f).map(|p| format!("{p:?}"));
            assert_eq!(
                disk.map_err(|e| e.to_string()),
                from_memory.map_err(|e| e.to_string()),
                "{}",
                f.display()
            );
        }
    }
    // Both kinds were compared: models that read and files that fail.
    assert!(
        models > 40 && failed > 30,
        "{models} models, {failed} failed"
    );
}

fn png(rgba: [u8; 4]) -> Vec<u8> {
    let img = image::RgbaImage::from_pixel(2, 2, image::Rgba(rgba));
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .unwrap();
    out
}

/// The JSON of a `.gltf` of two textured quads whose buffer and images are
/// named by `bin` and `images` (URIs), and the buffer's bytes.
fn gltf_json(bin: &str, images: [&str; 2]) -> (Value, Vec<u8>) {
    let mut b = GlbBuilder::new();
    let mut prims = Vec::new();
    for (k, uri) in images.iter().enumerate() {
        let x = k as f32 * 1.5;
        let g = b.add_geometry(&quad(x, x + 1.0));
        b.add_object("images", json!({ "uri": uri }));
        b.add_object("textures", json!({ "source": k }));
        let m = b.add_material(json!({"pbrMetallicRoughness": {
            "baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.0,
            "baseColorTexture": {"index": k}}}));
        prims.push(
            json!({"attributes": {"POSITION": g.position, "NORMAL": g.normal,
            "TEXCOORD_0": g.uv}, "indices": g.indices, "material": m}),
        );
    }
    b.add_object("meshes", json!({ "primitives": prims }));
    let node = b.add_node(json!({"mesh": 0, "translation": [0.0, 0.0, 2.0]}));
    let glb = b.finish(&[node]);
    let u32_at = |i: usize| u32::from_le_bytes(glb[i..i + 4].try_into().unwrap()) as usize;
    let json_len = u32_at(12);
    let mut doc: Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    let bin_bytes = glb[bin_at + 8..bin_at + 8 + u32_at(bin_at)].to_vec();
    doc["buffers"][0]["uri"] = json!(bin);
    (doc, bin_bytes)
}

/// Writes `files` (relative to `root`) to the disk and into a memory.
fn both(root: &Path, files: &[(&str, Vec<u8>)]) -> Memory {
    let mut memory = Memory::new();
    for (rel, bytes) in files {
        let path = root.join(rel);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, bytes).unwrap();
        memory.insert(path, bytes.clone());
    }
    memory
}

/// What reading `path` as parts and merged gave, comparable.
fn read_both_ways(source: Option<&dyn Source>, path: &Path) -> (String, String) {
    let parts = match source {
        None => read_gltf_parts(path, &[], None),
        Some(s) => read_gltf_parts_from(s, path, &[], None),
    };
    let merged = match source {
        None => read_gltf_posed(path, &[], Some(1.0)),
        Some(s) => read_gltf_posed_from(s, path, &[], Some(1.0)),
    };
    let parts = match parts {
        Ok(m) => format!("{:?} {:?} {:?}", m.parts, m.images, m.warnings),
        Err(e) => e.to_string(),
    };
    let merged = match merged {
        Ok(m) => format!("{m:?}"),
        Err(e) => e.to_string(),
    };
    (parts, merged)
}

#[test]
fn a_gltf_with_external_buffers_and_images_reads_the_same_from_memory() {
    let dir = tempfile::tempdir().unwrap();
    let root = std::fs::canonicalize(dir.path()).unwrap();
    let (red, green) = (png([255, 0, 0, 255]), png([0, 255, 0, 255]));
    // The buffer and one image relative and percent-encoded, in folders
    // beside the .gltf; the other image a file: URI with an absolute path.
    let absolute = root.join("elsewhere/green.png");
    let file_uri = format!("file://{}", absolute.display());
    let (doc, bin) = gltf_json("data/my%20mesh.bin", ["tex/my%20red.png", &file_uri]);
    let memory = both(
        &root,
        &[
            ("models/two.gltf", serde_json::to_vec(&doc).unwrap()),
            ("models/data/my mesh.bin", bin.clone()),
            ("models/tex/my red.png", red.clone()),
            ("elsewhere/green.png", green.clone()),
        ],
    );
    let path = root.join("models/two.gltf");
    let disk = read_both_ways(None, &path);
    assert!(
        disk.0.contains("image 0 ('tex/my%20red.png')"),
        "{}",
        disk.0
    );
    let on_disk = read_model(&path).unwrap();
    // With the files gone from the disk, only the memory can answer.
    drop(dir);
    let model = read_gltf_parts_from(&memory, &path, &[], None).unwrap();
    let bytes = model.images[0].bytes.as_ref().expect("read from memory");
    assert_eq!(&bytes[..red.len()], &red[..]);
    let bytes = model.images[1].bytes.as_ref().expect("read from memory");
    assert_eq!(&bytes[..green.len()], &green[..]);
    assert_eq!(read_both_ways(Some(&memory), &path), disk);
    assert_eq!(read_model_from(&memory, &path).unwrap(), on_disk);
}

#[test]
fn a_missing_buffer_is_the_same_error_in_memory_as_on_disk() {
    let dir = tempfile::tempdir().unwrap();
    let root = std::fs::canonicalize(dir.path()).unwrap();
    let (doc, _) = gltf_json("data/lost%20mesh.bin", ["a.png", "b.png"]);
    let memory = both(
        &root,
        &[("models/lost.gltf", serde_json::to_vec(&doc).unwrap())],
    );
    let path = root.join("models/lost.gltf");
    let disk = read_model(&path).unwrap_err().to_string();
    assert!(
        disk.contains("buffer 0 ('data/lost%20mesh.bin') not found: expected the file"),
        "{disk}"
    );
    let from_memory = read_model_from(&memory, &path).unwrap_err().to_string();
    assert_eq!(from_memory, disk);
    let parts = read_gltf_parts_from(&memory, &path, &[], None)
        .unwrap_err()
        .to_string();
    assert_eq!(parts, disk);
}

#[test]
fn a_short_buffer_and_bad_uris_are_the_same_errors_in_memory_as_on_disk() {
    let dir = tempfile::tempdir().unwrap();
    let root = std::fs::canonicalize(dir.path()).unwrap();
    let (doc, bin) = gltf_json("short.bin", ["a.png", "b.png"]);
    let (mut ftp, _) = gltf_json("ftp://host/x.bin", ["a.png", "b.png"]);
    ftp["buffers"][0]["byteLength"] = json!(bin.len());
    let (mut bad_data, _) = gltf_json("data:application/octet-stream;base64,@@@@", ["a", "b"]);
    bad_data["buffers"][0]["byteLength"] = json!(bin.len());
    let memory = both(
        &root,
        &[
            ("short.gltf", serde_json::to_vec(&doc).unwrap()),
            ("short.bin", bin[..bin.len() / 2].to_vec()),
            ("ftp.gltf", serde_json::to_vec(&ftp).unwrap()),
            ("data.gltf", serde_json::to_vec(&bad_data).unwrap()),
        ],
    );
    for name in ["short.gltf", "ftp.gltf", "data.gltf"] {
        let path = root.join(name);
        let disk = read_model(&path).unwrap_err().to_string();
        assert!(disk.contains("not a readable glTF file"), "{disk}");
        assert_eq!(
            read_model_from(&memory, &path).unwrap_err().to_string(),
            disk
        );
    }
}

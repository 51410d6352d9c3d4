//! Fuzzes the glTF readers (merged, and as parts) on binary `.glb` bytes
//! (which may not refer to external files): an error or meshes with
//! in-range indices and finite numbers.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;

mod mesh_check;

fuzz_target!(|data: &[u8]| {
    let path = Path::new("/nonexistent-cena-fuzz/fuzz.glb");
    if let Ok(mesh) = cena_mesh::formats::read_gltf(path, data) {
        mesh_check::check_mesh(&mesh);
    }
    // The renderer's reader: one mesh per material, images as bytes.
    if let Ok(model) = cena_mesh::formats::read_gltf_parts(path, data, None) {
        for part in &model.parts {
            mesh_check::check_mesh(&part.mesh);
        }
    }
});

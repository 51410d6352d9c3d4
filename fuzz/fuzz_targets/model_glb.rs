//! Fuzzes the glTF reader on binary `.glb` bytes (external buffers resolve
//! against a folder that does not exist): an error or a mesh with in-range
//! indices and finite numbers.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;

mod mesh_check;

fuzz_target!(|data: &[u8]| {
    let path = Path::new("/nonexistent-cena-fuzz/fuzz.glb");
    if let Ok(mesh) = cena_mesh::formats::read_gltf(path, data) {
        mesh_check::check_mesh(&mesh);
    }
});

//! Fuzzes the Wavefront OBJ reader: an error or a mesh with in-range
//! indices and finite numbers.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;

mod mesh_check;

fuzz_target!(|data: &[u8]| {
    if let Ok(mesh) = cena_mesh::formats::read_obj(Path::new("fuzz.obj"), data) {
        mesh_check::check_mesh(&mesh);
    }
});

//! Fuzzes the PLY reader (ASCII and binary): an error or a mesh with
//! in-range indices and finite numbers.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;

mod mesh_check;

fuzz_target!(|data: &[u8]| {
    if let Ok(mesh) = cena_mesh::formats::read_ply(Path::new("fuzz.ply"), data) {
        mesh_check::check_mesh(&mesh);
    }
});

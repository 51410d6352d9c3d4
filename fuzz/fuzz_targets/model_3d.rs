//! Fuzzes the `.3d` reader across all its layouts (the first lines choose
//! one): any bytes either fail with an error that names the file, or give a
//! mesh whose indices are in range and whose numbers are finite.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;

mod mesh_check;

fuzz_target!(|data: &[u8]| {
    let path = Path::new("fuzz.3d");
    match cena_mesh::formats::read_3d(path, data) {
        Ok((mesh, _layout)) => mesh_check::check_mesh(&mesh),
        Err(e) => assert!(e.to_string().contains("fuzz.3d"), "unnamed error: {e}"),
    }
});

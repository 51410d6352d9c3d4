//! Fuzzes the `.patch` parser and the tessellator: text either fails with
//! an error, or gives patches whose indices name existing control points and
//! which tessellate into a mesh with in-range indices and finite numbers.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;

mod mesh_check;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(set) = cena_mesh::patch::parse_patch_str(Path::new("fuzz.patch"), text) else {
        return;
    };
    for p in &set.patches {
        for &i in p {
            assert!((i as usize) < set.points.len(), "control point {i} missing");
        }
    }
    // Finite control points must give a finite mesh; keep the work small.
    let finite = set.points.iter().flatten().all(|x| x.is_finite() && x.abs() < 1e15);
    if finite && set.patches.len() <= 64 {
        let mesh = cena_mesh::patch::tessellate(&set, 3);
        mesh_check::check_mesh(&mesh);
    }
});

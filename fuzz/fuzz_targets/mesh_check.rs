//! The invariant every model reader must keep, shared by the mesh targets:
//! a mesh that parses has every index in range and only finite numbers.

use cena_mesh::{Mesh, Primitives};

/// Panics (a fuzz finding) if `mesh` breaks the invariant.
pub fn check_mesh(mesh: &Mesh) {
    let n = mesh.vertices.len() as u64;
    let indices: Box<dyn Iterator<Item = &u32>> = match &mesh.primitives {
        Primitives::Triangles(t) => Box::new(t.iter()),
        Primitives::Strips(s) => Box::new(s.iter().flatten()),
    };
    for &i in indices {
        assert!(u64::from(i) < n, "index {i} out of range ({n} vertices)");
    }
    for v in &mesh.vertices {
        let all = v.position.iter().chain(&v.normal).chain(&v.uv);
        assert!(all.clone().all(|x| x.is_finite()), "non-finite vertex {v:?}");
    }
    // What the renderer does next must not panic either.
    let _ = mesh.triangles();
    let _ = mesh.bounds();
    let _ = mesh.bounding_sphere();
}

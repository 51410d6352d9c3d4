//! Shapes the integration tests build glTF files from.

use cena_mesh::{Mesh, Primitives, Vertex};

/// A quad facing +Z from `x0` to `x1`, with cena UVs (t up): (0, 0) at its
/// bottom left.
pub fn quad(x0: f32, x1: f32) -> Mesh {
    let n = [0.0, 0.0, 1.0];
    Mesh {
        vertices: vec![
            Vertex::new([x0, -0.5, 0.0], n, [0.0, 0.0]),
            Vertex::new([x1, -0.5, 0.0], n, [1.0, 0.0]),
            Vertex::new([x1, 0.5, 0.0], n, [1.0, 1.0]),
            Vertex::new([x0, 0.5, 0.0], n, [0.0, 1.0]),
        ],
        primitives: Primitives::Triangles(vec![0, 1, 2, 0, 2, 3]),
    }
}

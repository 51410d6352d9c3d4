//! Pure geometry for cena: the mesh model shared by the generator, the scene
//! loader and the renderer. Nothing in this crate touches a GPU, so every
//! property of every primitive can be tested on any machine.

pub mod mesh;

pub use mesh::{Mesh, Primitives, Vertex};

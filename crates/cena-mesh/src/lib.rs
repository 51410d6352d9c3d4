//! Pure geometry for cena: the mesh model shared by the generator, the scene
//! loader and the renderer. Nothing in this crate touches a GPU, so every
//! property of every primitive can be tested on any machine.
//!
//! The entry points are [`Shape`] (what the course `generator` command line
//! asks for, validated and built), [`patch`] (Bezier patches), and
//! [`read_model`] / [`write_model`] (every file format, chosen by extension).

pub mod error;
pub mod formats;
mod input;
pub mod mesh;
pub mod normals;
pub mod patch;
pub mod pieces;
mod polygon;
pub mod primitives;
pub mod shape;
pub mod threads;
pub mod weld;

pub use error::MeshError;
pub use formats::{ModelFormat, read_model, read_model_from, write_model, write_pieces};
pub use mesh::{Mesh, Primitives, Vertex};
pub use pieces::{GridNumber, Pieces, SeparableGrid};
pub use shape::{DEFAULT_VERTEX_LIMIT, Shape};

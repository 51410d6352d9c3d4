//! Scene files for cena. Both XML dialects (the course's `<world>` and the
//! 2021 `<scene>`) load into one [`Scene`], so the renderer and the viewer
//! never know which dialect a file was written in.

pub mod model;

pub use model::*;

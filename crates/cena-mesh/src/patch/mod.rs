//! Bicubic Bezier patches: the course's `.patch` files (the teapot) and
//! their tessellation into strips with exact normals.

mod parse;
mod sample;
mod tessellate;

pub use parse::{parse_patch_file, parse_patch_file_from, parse_patch_str};
pub use tessellate::{evaluate, tessellate, tessellate_with};

/// Patches as the file gives them: each a 4×4 grid of indices, row-major,
/// into one shared list of control points.
#[derive(Debug, Clone, PartialEq)]
pub struct PatchSet {
    /// Each patch's 16 control-point indices into `points`, row-major; the
    /// parser rejects an index past the end.
    pub patches: Vec<[u32; 16]>,
    /// The control points, in the file's order and units.
    pub points: Vec<[f64; 3]>,
}

impl PatchSet {
    /// The 16 control points of patch `p`, row-major.
    pub fn control_points(&self, p: usize) -> [[f64; 3]; 16] {
        let idx = &self.patches[p];
        std::array::from_fn(|k| self.points[idx[k] as usize])
    }
}

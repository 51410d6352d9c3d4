//! The course primitives and cena's additions, each an exact analytic surface
//! sampled on a grid.
//!
//! All of them share one strip layout, chosen to match the course reference
//! screenshots: strips run along one grid direction (a slice of a sphere or
//! cone, a column of a box face), so that every quad is split by the diagonal
//! the reference images show (see `docs/uv-mapping.md`).

mod conic;
mod flat;
mod round;

pub use conic::{cone, cone_with, cylinder, ring};
pub use flat::{BoxFaces, box_xyz, box_xyz_with, plane, plane_with};
pub use round::{sphere, torus};

/// Which texture layout the primitives get (see `docs/uv-mapping.md`).
///
/// The course's is the default: it is what the course's textured reference
/// screenshot (test 4_6) shows, so the course's own textures (`cone.jpg`'s
/// stripes) land where they were drawn to. The 2021 project's layout is
/// kept for its models and images (`generator --uv 2021`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum UvLayout {
    /// The course's, as test 4_6 shows it: the cone's side wraps the image
    /// as a cylinder does (`s` around, `t` up the height); the plane's rows
    /// of quads show the image's bands in reverse order; the box's top face
    /// has +Z up; a Bézier patch has `(s, t) = (1 − u, 1 − v)`. Sphere,
    /// cylinder, torus, ring and the box's other faces are as in 2021.
    #[default]
    Course,
    /// The 2021 project's: the cone's base and side are two discs of
    /// texture space, the plane shows the image once, the box's top face
    /// has −Z up, a patch has `(s, t) = (u, v)`.
    Project2021,
}

impl UvLayout {
    /// The names `--uv` takes, for messages.
    pub const NAMES: &'static str = "course or 2021";

    /// The name `--uv` takes for this layout.
    pub fn name(self) -> &'static str {
        match self {
            UvLayout::Course => "course",
            UvLayout::Project2021 => "2021",
        }
    }
}

impl std::str::FromStr for UvLayout {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "course" => Ok(UvLayout::Course),
            "2021" => Ok(UvLayout::Project2021),
            _ => Err(format!(
                "unknown texture layout '{s}': expected {}",
                UvLayout::NAMES
            )),
        }
    }
}

impl std::fmt::Display for UvLayout {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Which diagonal splits each quad of a `(u, v)` grid, with `u` to the right
/// and `v` up as seen from the front of the surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Diagonal {
    /// From (u low, v low) to (u high, v high): "/".
    Main,
    /// From (u high, v low) to (u low, v high): "\".
    Anti,
}

/// One strip of quads from `rows + 1` index pairs `(left, right)`, walked
/// upwards. Equal pairs collapse a row to a point (a pole or an apex); the
/// triangles they create are degenerate by index, so the GPU and
/// [`crate::Mesh::triangles`] skip them.
pub(crate) fn column_strip(rows: usize, mut pair: impl FnMut(usize) -> (u32, u32)) -> Vec<u32> {
    let mut s = Vec::with_capacity(2 * rows + 2);
    for r in 0..=rows {
        let (a, b) = pair(r);
        s.push(a);
        s.push(b);
    }
    if s.len() >= 2 && s[s.len() - 1] == s[s.len() - 2] {
        s.pop();
    }
    s
}

/// Strips for an `nu` × `nv` grid of quads whose corner `(iu, iv)` has
/// vertex index `idx(iu, iv)`; `u` runs right and `v` up seen from the front,
/// so every triangle winds counter-clockwise from the front.
pub(crate) fn grid_strips(
    nu: usize,
    nv: usize,
    diagonal: Diagonal,
    idx: impl Fn(usize, usize) -> u32,
    out: &mut Vec<Vec<u32>>,
) {
    match diagonal {
        // Walk up v, one strip per column of u.
        Diagonal::Anti => {
            for c in 0..nu {
                out.push(column_strip(nv, |r| (idx(c, r), idx(c + 1, r))));
            }
        }
        // Walk along u, one strip per row of v, taken from the top down.
        Diagonal::Main => {
            for c in 0..nv {
                out.push(column_strip(nu, |r| (idx(r, nv - c), idx(r, nv - c - 1))));
            }
        }
    }
}

/// `(sin, cos)` of `n + 1` angles evenly spread over a full turn, the last
/// an exact copy of the first so that seam vertices weld bit for bit.
pub(crate) fn turn_table(n: u32) -> Vec<(f64, f64)> {
    let mut t: Vec<(f64, f64)> = (0..n)
        .map(|k| (std::f64::consts::TAU * f64::from(k) / f64::from(n)).sin_cos())
        .collect();
    t.push(t[0]);
    t
}

/// `i / n` as f32, exact at both ends.
pub(crate) fn frac(i: u32, n: u32) -> f32 {
    (f64::from(i) / f64::from(n)) as f32
}

pub(crate) fn f32x3(v: [f64; 3]) -> [f32; 3] {
    [v[0] as f32, v[1] as f32, v[2] as f32]
}

/// Normalises in f64 and rounds, so normals are unit length to f32 precision.
pub(crate) fn unit(v: [f64; 3]) -> [f32; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    f32x3([v[0] / l, v[1] / l, v[2] / l])
}

/// Converts a vertex count to a `u32` index, which every generator keeps in
/// range because [`crate::Shape::build`] checks the estimate first.
pub(crate) fn index(i: usize) -> u32 {
    u32::try_from(i).expect("vertex count checked against u32 by Shape::build")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn column_strip_collapses_poles_by_index() {
        let s = column_strip(2, |r| match r {
            0 => (9, 9),
            1 => (1, 2),
            _ => (8, 8),
        });
        assert_eq!(s, vec![9, 9, 1, 2, 8]);
    }

    #[test]
    fn turn_table_repeats_first_angle_exactly() {
        let t = turn_table(7);
        assert_eq!(t.len(), 8);
        assert_eq!(t[0], t[7]);
    }
}

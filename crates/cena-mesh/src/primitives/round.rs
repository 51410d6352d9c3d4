//! Sphere and torus: surfaces of revolution about Y whose every vertex
//! comes from one table of angles, so seams weld bit for bit.

use super::{Diagonal, column_strip, f32x3, frac, grid_strips, index, turn_table};
use crate::{Mesh, Primitives, Vertex};

/// A sphere of `radius` centred at the origin. Slices turn about Y starting
/// at +Z towards +X; stacks run from pole to pole. UV is equirectangular:
/// u = slice / slices, v = 0 at the south pole and 1 at the north pole, with
/// a duplicated seam column and one pole vertex per slice (u at the slice's
/// middle) so a texture neither smears nor pinches.
pub fn sphere(radius: f32, slices: u32, stacks: u32) -> Mesh {
    let (sl, st) = (slices as usize, stacks as usize);
    let around = turn_table(slices);
    let r = f64::from(radius);
    let mut vertices = Vec::with_capacity((st - 1) * (sl + 1) + 2 * sl);
    for row in 1..stacks {
        // Polar angle from the north pole.
        let theta = std::f64::consts::PI * f64::from(stacks - row) / f64::from(stacks);
        let (s, c) = theta.sin_cos();
        let v = frac(row, stacks);
        for (k, &(sa, ca)) in around.iter().enumerate() {
            let n = [s * sa, c, s * ca];
            vertices.push(Vertex::new(
                f32x3([r * n[0], r * n[1], r * n[2]]),
                f32x3(n),
                [frac(k as u32, slices), v],
            ));
        }
    }
    let south = vertices.len();
    for (y, v) in [(-1.0f32, 0.0f32), (1.0, 1.0)] {
        for k in 0..slices {
            let u = ((f64::from(k) + 0.5) / f64::from(slices)) as f32;
            vertices.push(Vertex::new([0.0, y * radius, 0.0], [0.0, y, 0.0], [u, v]));
        }
    }
    let north = south + sl;
    let strips = (0..sl)
        .map(|k| {
            column_strip(st, |row| {
                if row == 0 {
                    (index(south + k), index(south + k))
                } else if row == st {
                    (index(north + k), index(north + k))
                } else {
                    let i = (row - 1) * (sl + 1) + k;
                    (index(i), index(i + 1))
                }
            })
        })
        .collect();
    Mesh {
        vertices,
        primitives: Primitives::Strips(strips),
    }
}

/// A torus about Y: `major` from the centre to the middle of the tube,
/// `minor` the tube's radius. Slices turn about Y (from +Z towards +X),
/// stacks turn about the tube starting at its outer equator. UV: u =
/// slice / slices, v = stack / stacks, both seams duplicated.
pub fn torus(major: f32, minor: f32, slices: u32, stacks: u32) -> Mesh {
    let (sl, st) = (slices as usize, stacks as usize);
    let around = turn_table(slices);
    let tube = turn_table(stacks);
    let (big, small) = (f64::from(major), f64::from(minor));
    let mut vertices = Vec::with_capacity((sl + 1) * (st + 1));
    for (row, &(sb, cb)) in tube.iter().enumerate() {
        let v = frac(row as u32, stacks);
        let ring = big + small * cb;
        for (k, &(sa, ca)) in around.iter().enumerate() {
            vertices.push(Vertex::new(
                f32x3([ring * sa, small * sb, ring * ca]),
                f32x3([cb * sa, sb, cb * ca]),
                [frac(k as u32, slices), v],
            ));
        }
    }
    let mut strips = Vec::with_capacity(sl);
    grid_strips(
        sl,
        st,
        Diagonal::Anti,
        |k, row| index(row * (sl + 1) + k),
        &mut strips,
    );
    Mesh {
        vertices,
        primitives: Primitives::Strips(strips),
    }
}

//! Cone, cylinder and ring: surfaces with flat discs. Their discs (caps,
//! the cone's base, the ring) are laid out as discs of texture space too, so
//! a disc-shaped part of an image lands on a disc-shaped part of the model;
//! sides wrap the image around (the cone's in the course's layout) or, in
//! the 2021 layout, the cone's side is a disc as well.

use super::{Diagonal, UvLayout, column_strip, f32x3, frac, grid_strips, index, turn_table, unit};
use crate::{Mesh, Primitives, Vertex};

/// Where the cone's base disc sits in texture space: centre and radius.
pub const CONE_BASE_DISC: ([f32; 2], f32) = ([0.25, 0.5], 0.25);
/// Where the cone's side sits in texture space: apex at the centre, base rim
/// on the circle.
pub const CONE_SIDE_DISC: ([f32; 2], f32) = ([0.75, 0.5], 0.25);
/// The disc the cylinder's caps use: the whole image's inscribed circle.
pub const CYLINDER_CAP_DISC: ([f32; 2], f32) = ([0.5, 0.5], 0.5);

/// A point on a texture-space disc at `reach` (0 centre, 1 rim) along the
/// model angle whose `(sin, cos)` is given; +Z maps to the disc's top.
fn disc_uv(disc: ([f32; 2], f32), reach: f64, (s, c): (f64, f64)) -> [f32; 2] {
    let (centre, r) = disc;
    let r = f64::from(r) * reach;
    [
        (f64::from(centre[0]) + r * s) as f32,
        (f64::from(centre[1]) + r * c) as f32,
    ]
}

/// A fan around one shared centre as one strip: `r0 c r1 c r2 … rn`. Every
/// other triangle repeats the centre and is skipped; the rest are
/// `(r_j, c, r_{j+1})`.
fn fan_strip(centre: u32, rim: impl Iterator<Item = u32>) -> Vec<u32> {
    let mut s = Vec::new();
    for (j, r) in rim.enumerate() {
        if j > 0 {
            s.push(centre);
        }
        s.push(r);
    }
    s
}

/// Appends a flat disc at height `y` facing `+Y` (`up`) or `−Y`, textured
/// with `disc`; its strip is pushed to `strips`.
fn add_cap(
    vertices: &mut Vec<Vertex>,
    strips: &mut Vec<Vec<u32>>,
    around: &[(f64, f64)],
    (radius, y, up): (f64, f32, bool),
    disc: ([f32; 2], f32),
) {
    let n = [0.0, if up { 1.0 } else { -1.0 }, 0.0];
    let centre = index(vertices.len());
    vertices.push(Vertex::new([0.0, y, 0.0], n, disc.0));
    let first = vertices.len();
    let slices = around.len() - 1;
    for &(s, c) in &around[..slices] {
        let p = f32x3([radius * s, 0.0, radius * c]);
        vertices.push(Vertex::new([p[0], y, p[2]], n, disc_uv(disc, 1.0, (s, c))));
    }
    let rim = move |k: usize| index(first + k % slices);
    strips.push(if up {
        fan_strip(centre, (0..=slices).rev().map(rim))
    } else {
        fan_strip(centre, (0..=slices).map(rim))
    });
}

/// [`ring`] without a hole: each slice is one triangle from a centre
/// vertex of its own (u 0, v the slice's middle, as the cone's apex does),
/// so no triangle is degenerate and the radial texture does not pinch.
fn disc(outer: f32, slices: u32) -> Mesh {
    let sl = slices as usize;
    let around = turn_table(slices);
    let r = f64::from(outer);
    let mut vertices = Vec::with_capacity(2 * (2 * sl + 1));
    let mut strips = Vec::with_capacity(2 * sl);
    for up in [true, false] {
        let n = [0.0, if up { 1.0 } else { -1.0 }, 0.0];
        let rim = vertices.len();
        for (k, &(s, c)) in around.iter().enumerate() {
            let p = f32x3([r * s, 0.0, r * c]);
            vertices.push(Vertex::new(p, n, [1.0, frac(k as u32, slices)]));
        }
        let centres = vertices.len();
        for k in 0..slices {
            let v = ((f64::from(k) + 0.5) / f64::from(slices)) as f32;
            vertices.push(Vertex::new([0.0; 3], n, [0.0, v]));
        }
        for k in 0..sl {
            let (c, a, b) = (index(centres + k), index(rim + k), index(rim + k + 1));
            // Counter-clockwise seen from the side the layer faces.
            strips.push(if up { vec![c, a, b] } else { vec![c, b, a] });
        }
    }
    Mesh {
        vertices,
        primitives: Primitives::Strips(strips),
    }
}

/// A cone with its base disc on the XZ plane facing −Y and its apex at
/// `y = height`, in the course's texture layout ([`cone_with`]).
pub fn cone(radius: f32, height: f32, slices: u32, stacks: u32) -> Mesh {
    cone_with(radius, height, slices, stacks, UvLayout::Course)
}

/// A cone with its base disc on the XZ plane facing −Y and its apex at
/// `y = height`. Side normals are the exact slant normals; the apex has one
/// vertex per slice with the normal of that slice's middle angle. UV:
///
/// * [`UvLayout::Course`]: the side wraps the whole image as the cylinder's
///   does: `s` around from +Z towards +X (a duplicated seam), `t` = the
///   fraction of the height (0 at the base, 1 at the apex, each apex vertex
///   at its slice's middle `s`), so the course's striped `cone.jpg` runs
///   round it in bands; the base shows the image's inscribed disc
///   ([`CYLINDER_CAP_DISC`]).
/// * [`UvLayout::Project2021`]: base and side are two discs of texture space
///   ([`CONE_BASE_DISC`], [`CONE_SIDE_DISC`]).
pub fn cone_with(radius: f32, height: f32, slices: u32, stacks: u32, layout: UvLayout) -> Mesh {
    let course = layout == UvLayout::Course;
    let (sl, st) = (slices as usize, stacks as usize);
    // Course: every side row has its seam twice, with s 0 and 1.
    let row_len = if course { sl + 1 } else { sl };
    let around = turn_table(slices);
    let (r, h) = (f64::from(radius), f64::from(height));
    let mut vertices = Vec::with_capacity(1 + 2 * sl + st * row_len);
    let mut strips = Vec::with_capacity(sl + 1);
    let base_disc = if course {
        CYLINDER_CAP_DISC
    } else {
        CONE_BASE_DISC
    };
    add_cap(
        &mut vertices,
        &mut strips,
        &around,
        (r, 0.0, false),
        base_disc,
    );
    let side = vertices.len();
    for level in 0..stacks {
        let t = f64::from(level) / f64::from(stacks);
        let (ring, y) = (r * (1.0 - t), (h * t) as f32);
        for (k, &(s, c)) in around[..row_len].iter().enumerate() {
            let p = f32x3([ring * s, 0.0, ring * c]);
            let uv = if course {
                [frac(k as u32, slices), frac(level, stacks)]
            } else {
                disc_uv(CONE_SIDE_DISC, 1.0 - t, (s, c))
            };
            vertices.push(Vertex::new([p[0], y, p[2]], unit([h * s, r, h * c]), uv));
        }
    }
    let apex = vertices.len();
    for k in 0..slices {
        let mid = (f64::from(k) + 0.5) / f64::from(slices);
        let (s, c) = (std::f64::consts::TAU * mid).sin_cos();
        let uv = if course {
            [mid as f32, 1.0]
        } else {
            CONE_SIDE_DISC.0
        };
        vertices.push(Vertex::new([0.0, height, 0.0], unit([h * s, r, h * c]), uv));
    }
    for k in 0..sl {
        strips.push(column_strip(st, |level| {
            if level == st {
                (index(apex + k), index(apex + k))
            } else {
                let row = side + level * row_len;
                (index(row + k), index(row + (k + 1) % row_len))
            }
        }));
    }
    Mesh {
        vertices,
        primitives: Primitives::Strips(strips),
    }
}

/// A cylinder centred at the origin (from `y = −height/2` to `+height/2`)
/// with flat caps. UV: the side wraps the whole image (u around from +Z
/// towards +X, v up) with a duplicated seam; each cap shows the image's
/// inscribed disc ([`CYLINDER_CAP_DISC`]).
pub fn cylinder(radius: f32, height: f32, slices: u32, stacks: u32) -> Mesh {
    let (sl, st) = (slices as usize, stacks as usize);
    let around = turn_table(slices);
    let r = f64::from(radius);
    let mut vertices = Vec::with_capacity(2 * (sl + 1) + (sl + 1) * (st + 1));
    let mut strips = Vec::with_capacity(sl + 2);
    let half = height * 0.5;
    add_cap(
        &mut vertices,
        &mut strips,
        &around,
        (r, -half, false),
        CYLINDER_CAP_DISC,
    );
    let side = vertices.len();
    for level in 0..=stacks {
        let v = frac(level, stacks);
        let y = (v - 0.5) * height;
        for (k, &(s, c)) in around.iter().enumerate() {
            let p = f32x3([r * s, 0.0, r * c]);
            vertices.push(Vertex::new(
                [p[0], y, p[2]],
                f32x3([s, 0.0, c]),
                [frac(k as u32, slices), v],
            ));
        }
    }
    grid_strips(
        sl,
        st,
        Diagonal::Anti,
        |k, level| index(side + level * (sl + 1) + k),
        &mut strips,
    );
    add_cap(
        &mut vertices,
        &mut strips,
        &around,
        (r, half, true),
        CYLINDER_CAP_DISC,
    );
    Mesh {
        vertices,
        primitives: Primitives::Strips(strips),
    }
}

/// A flat annulus in the XZ plane between `inner` and `outer`, two-sided: a
/// layer facing +Y and one facing −Y, one strip each. UV: u radial (0 at
/// `inner`, 1 at `outer`), v around (from +Z towards +X), so a
/// planet-ring strip texture maps directly. `inner` 0 gives a disc
/// ([`disc`]).
pub fn ring(inner: f32, outer: f32, slices: u32) -> Mesh {
    if inner == 0.0 {
        return disc(outer, slices);
    }
    let sl = slices as usize;
    let around = turn_table(slices);
    let radii = [f64::from(inner), f64::from(outer)];
    let mut vertices = Vec::with_capacity(4 * (sl + 1));
    let mut strips = Vec::with_capacity(2);
    for up in [true, false] {
        let base = vertices.len();
        let n = [0.0, if up { 1.0 } else { -1.0 }, 0.0];
        for (k, &(s, c)) in around.iter().enumerate() {
            for (i, &rad) in radii.iter().enumerate() {
                let p = f32x3([rad * s, 0.0, rad * c]);
                vertices.push(Vertex::new(p, n, [i as f32, frac(k as u32, slices)]));
            }
        }
        // u runs outwards; seen from below the angle must run backwards to
        // keep the winding counter-clockwise from the front.
        let idx = |i: usize, k: usize| {
            let k = if up { k } else { sl - k };
            index(base + 2 * k + i)
        };
        grid_strips(1, sl, Diagonal::Anti, idx, &mut strips);
    }
    Mesh {
        vertices,
        primitives: Primitives::Strips(strips),
    }
}

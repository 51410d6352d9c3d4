//! Plane and box: axis-aligned grids. Every face of the box is built from one
//! table of coordinates per axis, so edges shared by two faces have
//! bit-identical positions and weld exactly.

use super::{Diagonal, UvLayout, frac, grid_strips, index};
use crate::{GridNumber, Mesh, Pieces, Primitives, SeparableGrid, Vertex};

/// One face: outward axis and sign, and the axes (with signs) that point
/// right and up when the face is seen from outside.
struct Face {
    normal: (usize, f32),
    right: (usize, bool),
    up: (usize, bool),
}

/// Faces in the order the 2021 skybox expects: top, bottom, left, right,
/// front, back (six equal blocks of strips).
const FACES: [Face; 6] = [
    Face {
        normal: (1, 1.0),
        right: (0, true),
        up: (2, false),
    },
    Face {
        normal: (1, -1.0),
        right: (0, true),
        up: (2, true),
    },
    Face {
        normal: (0, -1.0),
        right: (2, true),
        up: (1, true),
    },
    Face {
        normal: (0, 1.0),
        right: (2, false),
        up: (1, true),
    },
    Face {
        normal: (2, 1.0),
        right: (0, true),
        up: (1, true),
    },
    Face {
        normal: (2, -1.0),
        right: (0, false),
        up: (1, true),
    },
];

/// Coordinates `-size/2 ..= size/2` in `d` equal steps, exact at the ends.
fn axis_table(size: f32, d: u32) -> Vec<f32> {
    (0..=d).map(|i| (frac(i, d) - 0.5) * size).collect()
}

fn add_face(mesh: &mut Mesh, face: &Face, size: [f32; 3], tables: &[Vec<f32>; 3], d: u32) {
    let base = mesh.vertices.len();
    face_grid(face, size, tables, d).vertices(&mut mesh.vertices);
    let Primitives::Strips(strips) = &mut mesh.primitives else {
        unreachable!("built as strips")
    };
    face_strips(face, d, base, strips);
}

/// A face's `(d + 1)²` vertices as a grid: rows go `up`, columns go
/// `right`; the coordinate along the normal, the normal and nothing else
/// are fixed.
fn face_grid(face: &Face, size: [f32; 3], tables: &[Vec<f32>; 3], d: u32) -> SeparableGrid {
    let along = |axis: (usize, bool)| -> Vec<f32> {
        let t = &tables[axis.0];
        if axis.1 {
            t.clone()
        } else {
            t.iter().rev().copied().collect()
        }
    };
    let uvs: Vec<f32> = (0..=d).map(|i| frac(i, d)).collect();
    let mut numbers = [const { GridNumber::Fixed(0.0) }; 8];
    numbers[face.normal.0] = GridNumber::Fixed(face.normal.1 * size[face.normal.0] * 0.5);
    numbers[face.up.0] = GridNumber::ByRow(along(face.up));
    numbers[face.right.0] = GridNumber::ByColumn(along(face.right));
    numbers[3 + face.normal.0] = GridNumber::Fixed(face.normal.1);
    numbers[6] = GridNumber::ByColumn(uvs.clone());
    numbers[7] = GridNumber::ByRow(uvs);
    let n = d as usize + 1;
    SeparableGrid {
        rows: n,
        columns: n,
        numbers,
    }
}

/// Appends a face's strips over its vertices, the first of them at `base`.
fn face_strips(face: &Face, d: u32, base: usize, out: &mut Vec<Vec<u32>>) {
    let n = d as usize;
    // The course screenshots split every quad from the corner with both
    // world coordinates low to the one with both high.
    let diagonal = if face.right.1 == face.up.1 {
        Diagonal::Main
    } else {
        Diagonal::Anti
    };
    grid_strips(
        n,
        n,
        diagonal,
        |iu, iv| index(base + iv * (n + 1) + iu),
        out,
    );
}

/// A square of side `length` in the XZ plane, centred, facing +Y, with
/// `divisions` × `divisions` quads, in the course's texture layout
/// ([`plane_with`]).
pub fn plane(length: f32, divisions: u32) -> Mesh {
    plane_with(length, divisions, UvLayout::Course)
}

/// A square of side `length` in the XZ plane, centred, facing +Y, with
/// `divisions` × `divisions` quads. UV: `s` along +X; `t` along −Z, so the
/// image is upright seen from above with −Z up, and:
///
/// * [`UvLayout::Project2021`]: the image once over the whole plane;
/// * [`UvLayout::Course`]: each row of quads (along X) shows a band of the
///   image, upright, but the bands come in reverse order: the row nearest
///   +Z shows the top band. This is what the course's reference (test 4_6,
///   `plane 2 3`) shows. The rows therefore have vertices of their own (a
///   texture seam between rows) and one strip per quad; with one division
///   both layouts are the same.
pub fn plane_with(length: f32, divisions: u32, layout: UvLayout) -> Mesh {
    let mut mesh = Mesh::new_strips();
    let t = axis_table(length, divisions);
    let tables = [t.clone(), vec![0.0; divisions as usize + 1], t];
    if layout == UvLayout::Project2021 || divisions == 1 {
        add_face(
            &mut mesh,
            &FACES[0],
            [length, 0.0, length],
            &tables,
            divisions,
        );
        return mesh;
    }
    // FACES[0]: right is +X, up is −Z; row r of quads lies between the
    // up-coordinates r and r + 1 and shows the band D − 1 − r.
    let (n, d) = (divisions as usize, divisions);
    let xs = &tables[0];
    let zs: Vec<f32> = tables[2].iter().rev().copied().collect();
    let normal = [0.0, 1.0, 0.0];
    mesh.vertices.reserve(2 * n * (n + 1));
    let Primitives::Strips(strips) = &mut mesh.primitives else {
        unreachable!("built as strips")
    };
    for r in 0..n {
        let base = mesh.vertices.len();
        let band = d - 1 - r as u32;
        for (k, t) in [(r, frac(band, d)), (r + 1, frac(band + 1, d))] {
            for (i, &x) in xs.iter().enumerate() {
                mesh.vertices
                    .push(Vertex::new([x, 0.0, zs[k]], normal, [frac(i as u32, d), t]));
            }
        }
        // The same diagonal as every other face ("\" in (u, v)).
        grid_strips(
            n,
            1,
            Diagonal::Anti,
            |iu, iv| index(base + iv * (n + 1) + iu),
            strips,
        );
    }
    mesh
}

/// A box centred at the origin with sides `x`, `y`, `z` in the course's
/// texture layout ([`box_xyz_with`]).
pub fn box_xyz(x: f32, y: f32, z: f32, divisions: u32) -> Mesh {
    box_xyz_with(x, y, z, divisions, UvLayout::Course)
}

/// A box centred at the origin with sides `x`, `y`, `z`; each face is a
/// `divisions` × `divisions` grid with the whole texture on it, upright seen
/// from outside with +Y up on the side faces. The bottom face has +Z up; the
/// top face has +Z up in [`UvLayout::Course`] and −Z up in
/// [`UvLayout::Project2021`]. The faces come in the order top, bottom,
/// left, right, front, back (six equal blocks of strips, as the 2021
/// skybox expects).
pub fn box_xyz_with(x: f32, y: f32, z: f32, divisions: u32, layout: UvLayout) -> Mesh {
    let faces = BoxFaces::new(x, y, z, divisions, layout);
    let mut mesh = Mesh::new_strips();
    mesh.vertices.reserve(faces.vertex_count());
    let Primitives::Strips(strips) = &mut mesh.primitives else {
        unreachable!("built as strips")
    };
    for i in 0..FACES.len() {
        faces.vertices(i, &mut mesh.vertices);
        faces.strips(i, strips);
    }
    mesh
}

/// [`box_xyz_with`]'s box as six pieces, one a face, each built on its own:
/// written face by face (`formats::write_pieces`), a box of 1.5 M
/// vertices holds one face in memory instead of 60 MB, and fresh memory is
/// most of what such a box costs on a virtual machine (the host backs each
/// new page as it is first touched).
pub struct BoxFaces {
    size: [f32; 3],
    tables: [Vec<f32>; 3],
    divisions: u32,
    layout: UvLayout,
}

impl BoxFaces {
    /// The faces of a box with sides `x`, `y`, `z`, `divisions` quads along
    /// each edge, in `layout`.
    pub fn new(x: f32, y: f32, z: f32, divisions: u32, layout: UvLayout) -> Self {
        Self {
            size: [x, y, z],
            tables: [
                axis_table(x, divisions),
                axis_table(y, divisions),
                axis_table(z, divisions),
            ],
            divisions,
            layout,
        }
    }

    /// Face `i`'s vertices, as a grid.
    fn face(&self, i: usize) -> SeparableGrid {
        let mut grid = face_grid(&FACES[i], self.size, &self.tables, self.divisions);
        if i == 0 && self.layout == UvLayout::Course {
            // The course's top face has +Z up in the image, as the course's
            // reference (test 4_6's box) shows: its t is turned over, the
            // geometry and strips kept.
            if let GridNumber::ByRow(t) = &mut grid.numbers[7] {
                t.iter_mut().for_each(|t| *t = 1.0 - *t);
            }
        }
        grid
    }

    fn face_vertex_count(&self) -> usize {
        let n = self.divisions as usize + 1;
        n * n
    }
}

impl crate::Pieces for BoxFaces {
    fn len(&self) -> usize {
        FACES.len()
    }

    fn vertex_count(&self) -> usize {
        FACES.len() * self.face_vertex_count()
    }

    fn strip_count(&self) -> usize {
        FACES.len() * self.divisions as usize
    }

    fn index_count(&self) -> usize {
        self.strip_count() * 2 * (self.divisions as usize + 1)
    }

    fn vertices(&self, i: usize, out: &mut Vec<Vertex>) {
        self.face(i).vertices(out);
    }

    fn grid(&self, i: usize) -> Option<SeparableGrid> {
        Some(self.face(i))
    }

    fn strips(&self, i: usize, out: &mut Vec<Vec<u32>>) {
        face_strips(&FACES[i], self.divisions, i * self.face_vertex_count(), out);
    }
}

//! A box written a face at a time ([`cena_mesh::Pieces`]) is the whole box,
//! byte for byte, and the pieces' writer stops cleanly on a failing sink.
//! (The whole box is built from the same faces; its geometry, normals and
//! texture coordinates are checked in `tests/properties.rs`.)

use cena_mesh::formats::{write_3d, write_3d_pieces};
use cena_mesh::primitives::{BoxFaces, box_xyz_with};
use cena_mesh::shape::UvLayout;
use cena_mesh::{GridNumber, MeshError, Pieces, Primitives, SeparableGrid, Shape};

fn whole(x: f32, y: f32, z: f32, d: u32, layout: UvLayout) -> Vec<u8> {
    let mut out = Vec::new();
    write_3d(&box_xyz_with(x, y, z, d, layout), &mut out).expect("writing to memory");
    out
}

fn in_pieces(x: f32, y: f32, z: f32, d: u32, layout: UvLayout) -> Vec<u8> {
    let mut out = Vec::new();
    write_3d_pieces(&BoxFaces::new(x, y, z, d, layout), &mut out).expect("writing to memory");
    out
}

/// The first line where two texts part, for a failure that says where.
fn first_difference(a: &[u8], b: &[u8]) -> String {
    let (a, b) = (String::from_utf8_lossy(a), String::from_utf8_lossy(b));
    match a
        .lines()
        .zip(b.lines())
        .enumerate()
        .find(|(_, (x, y))| x != y)
    {
        Some((i, (x, y))) => format!("line {}: whole {x:?}, pieces {y:?}", i + 1),
        None => format!(
            "one is a prefix: {} against {} lines",
            a.lines().count(),
            b.lines().count()
        ),
    }
}

#[test]
fn a_box_written_a_face_at_a_time_is_the_whole_box_byte_for_byte() {
    // One quad a face; the course's sizes; a face across the writer's
    // 16,384-vertex blocks (129² = 16,641); uneven sides; both layouts.
    // The pieces' text is put together from each face's distinct numbers
    // (`Pieces::grid`), the whole box's formatted vertex by vertex.
    let cases = [
        (2.0, 2.0, 2.0, 1),
        (1.0, 2.0, 3.0, 7),
        (2.0, 2.0, 2.0, 3),
        (5.0, 5.0, 5.0, 128),
        (0.5, 3.0, 1.25, 130),
        // Numbers of every kind of text: negative zero's neighbours,
        // exponents both ways (ryu's from 1e13 up), digits that do not end.
        (-1.0e-7, 2.0, 3.0, 9),
        (1.0e20, 3.0e-30, 7.5, 5),
        (0.1, 0.2, 0.3, 33),
    ];
    for layout in [UvLayout::Course, UvLayout::Project2021] {
        for (x, y, z, d) in cases {
            let (a, b) = (whole(x, y, z, d, layout), in_pieces(x, y, z, d, layout));
            assert!(
                a == b,
                "box {x} {y} {z} {d} ({layout}): {}",
                first_difference(&a, &b)
            );
        }
    }
}

#[test]
fn the_pieces_count_what_the_whole_box_holds() {
    for d in [1, 2, 9, 40] {
        let mesh = box_xyz_with(1.0, 2.0, 3.0, d, UvLayout::Course);
        let faces = BoxFaces::new(1.0, 2.0, 3.0, d, UvLayout::Course);
        let Primitives::Strips(strips) = &mesh.primitives else {
            panic!("a box is strips")
        };
        assert_eq!(faces.len(), 6);
        assert_eq!(faces.vertex_count(), mesh.vertices.len(), "d {d}");
        assert_eq!(faces.strip_count(), strips.len(), "d {d}");
        let indices: usize = strips.iter().map(Vec::len).sum();
        assert_eq!(faces.index_count(), indices, "d {d}");
    }
}

/// A box's faces that say nothing of their grids, or a wrong one: the
/// writer builds every face's vertices instead.
struct Built {
    faces: BoxFaces,
    wrong_grid: bool,
}

impl Pieces for Built {
    fn len(&self) -> usize {
        self.faces.len()
    }
    fn vertex_count(&self) -> usize {
        self.faces.vertex_count()
    }
    fn strip_count(&self) -> usize {
        self.faces.strip_count()
    }
    fn index_count(&self) -> usize {
        self.faces.index_count()
    }
    fn vertices(&self, i: usize, out: &mut Vec<cena_mesh::Vertex>) {
        self.faces.vertices(i, out);
    }
    fn strips(&self, i: usize, out: &mut Vec<Vec<u32>>) {
        self.faces.strips(i, out);
    }
    fn grid(&self, i: usize) -> Option<SeparableGrid> {
        let mut grid = self.faces.grid(i)?;
        // One row short, every by-row list with it: a grid that holds
        // together but no longer adds up to the header's count.
        grid.rows -= 1;
        for n in &mut grid.numbers {
            if let GridNumber::ByRow(v) = n {
                v.pop();
            }
        }
        assert!(grid.is_consistent());
        self.wrong_grid.then_some(grid)
    }
}

#[test]
fn faces_built_vertex_by_vertex_write_the_same_box() {
    for layout in [UvLayout::Course, UvLayout::Project2021] {
        for (x, y, z, d) in [
            (2.0, 2.0, 2.0, 1),
            (1.0, 2.0, 3.0, 7),
            (0.5, 3.0, 1.25, 130),
        ] {
            let expected = whole(x, y, z, d, layout);
            for wrong_grid in [false, true] {
                let faces = BoxFaces::new(x, y, z, d, layout);
                let built = Built { faces, wrong_grid };
                let mut out = Vec::new();
                write_3d_pieces(&built, &mut out).expect("writing to memory");
                assert!(
                    out == expected,
                    "box {x} {y} {z} {d} ({layout}, wrong grid {wrong_grid}): {}",
                    first_difference(&expected, &out)
                );
            }
        }
    }
}

/// A sink that takes `room` bytes, then fails.
struct Full {
    room: usize,
}

impl std::io::Write for Full {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if buf.len() > self.room {
            return Err(std::io::Error::other("no room left"));
        }
        self.room -= buf.len();
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

#[test]
fn a_sink_that_fails_partway_ends_the_pieces_with_its_error() {
    // Failing in the vertex lines, in the strips, and at the header: each
    // returns the sink's error (and does not wait for ever on the thread
    // that builds the next piece).
    let faces = BoxFaces::new(2.0, 2.0, 2.0, 150, UvLayout::Course);
    let total = in_pieces(2.0, 2.0, 2.0, 150, UvLayout::Course).len();
    for room in [0, 100_000, total - 1000] {
        let err = write_3d_pieces(&faces, &mut Full { room }).expect_err("the sink fills");
        assert_eq!(err.to_string(), "no room left", "room {room}");
    }
    assert!(write_3d_pieces(&faces, &mut Full { room: total }).is_ok());
}

#[test]
fn only_a_box_comes_in_pieces_and_it_is_checked_as_a_whole_mesh_is() {
    let layout = UvLayout::Course;
    let b = Shape::Box {
        x: 2.0,
        y: 2.0,
        z: 2.0,
        divisions: 3,
    };
    assert!(b.pieces_with(layout, None).expect("a valid box").is_some());
    let sphere = Shape::Sphere {
        radius: 1.0,
        slices: 8,
        stacks: 8,
    };
    assert!(
        sphere
            .pieces_with(layout, None)
            .expect("a valid sphere")
            .is_none()
    );
    // The same refusals as building it whole.
    let bad = Shape::Box {
        x: -1.0,
        y: 2.0,
        z: 2.0,
        divisions: 3,
    };
    let (whole, pieces) = (bad.build_with(layout, None), bad.pieces_with(layout, None));
    assert!(matches!(whole, Err(MeshError::InvalidParameter { .. })));
    assert_eq!(
        pieces.err().map(|e| e.to_string()),
        whole.err().map(|e| e.to_string())
    );
    let big = Shape::Box {
        x: 2.0,
        y: 2.0,
        z: 2.0,
        divisions: 10_000,
    };
    assert!(matches!(
        big.pieces_with(layout, Some(1_000_000)),
        Err(MeshError::TooLarge { .. })
    ));
}

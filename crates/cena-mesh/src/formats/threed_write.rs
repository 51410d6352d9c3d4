//! Writer for the native `.3d` layout (NOTES §3): vertex count, strip
//! count, one `x y z nx ny nz s t` line per vertex, one line of indices per
//! strip. A triangle list is written as one three-index strip a triangle.

use std::io::Write;

use std::cell::RefCell;

use super::text::{ColumnCache, LINE, format_parallel, push_u32};
use crate::{Mesh, Primitives, Vertex};

const BLOCK: usize = 32 * 1024;

/// The columns of a vertex line that share a table of numbers: position,
/// normal, texture coordinates.
const GROUPS: [usize; 8] = [0, 0, 0, 1, 1, 1, 2, 2];
/// Each group's table has `2 << bits` slots of 24 bytes (192, 192 and
/// 48 KiB: together they stay in a core's cache).
const TABLE_BITS: [u32; 3] = [12, 12, 10];

fn format_vertices(vs: &[Vertex], out: &mut Vec<u8>) {
    thread_local! {
        // Kept for the thread's next block: a grid's numbers recur.
        static CACHE: RefCell<Option<Box<ColumnCache>>> = const { RefCell::new(None) };
    }
    // The longest line, not an average one: a block that outgrows its
    // buffer copies it whole, and untouched capacity costs no page.
    out.reserve(vs.len() * LINE);
    CACHE.with_borrow_mut(|cache| {
        let cache = cache.get_or_insert_with(|| Box::new(ColumnCache::new(GROUPS, &TABLE_BITS)));
        cache.start_block();
        for v in vs {
            let [x, y, z] = v.position;
            let [nx, ny, nz] = v.normal;
            let [s, t] = v.uv;
            cache.push_line(out, [x, y, z, nx, ny, nz, s, t]);
        }
    });
}

fn format_strips(strips: &[Vec<u32>], out: &mut Vec<u8>) {
    let mut b = itoa::Buffer::new();
    for s in strips {
        for (k, &i) in s.iter().enumerate() {
            if k > 0 {
                out.push(b' ');
            }
            push_u32(out, i, &mut b);
        }
        out.push(b'\n');
    }
}

/// Writes `mesh` as native `.3d` text.
pub fn write_3d<W: Write>(mesh: &Mesh, w: &mut W) -> std::io::Result<()> {
    let triangles: Vec<Vec<u32>>;
    let strips = match &mesh.primitives {
        Primitives::Strips(s) => s,
        Primitives::Triangles(t) => {
            triangles = t.chunks_exact(3).map(<[u32]>::to_vec).collect();
            &triangles
        }
    };
    writeln!(w, "{}\n{}", mesh.vertices.len(), strips.len())?;
    let indices: usize = strips.iter().map(Vec::len).sum();
    let per_block = (BLOCK * strips.len() / indices.max(1)).max(1);
    // One run over both sections, so a thread done with the last vertex
    // block starts on the strips instead of waiting for the other's.
    let parts: Vec<Part<'_>> = mesh
        .vertices
        .chunks(BLOCK)
        .map(Part::Vertices)
        .chain(strips.chunks(per_block).map(Part::Strips))
        .collect();
    format_parallel(
        &parts,
        1,
        |parts, out| {
            for part in parts {
                match part {
                    Part::Vertices(vs) => format_vertices(vs, out),
                    Part::Strips(ss) => format_strips(ss, out),
                }
            }
        },
        |b| w.write_all(b),
    )
}

/// A block of the file's text: vertex lines or strip lines.
enum Part<'a> {
    Vertices(&'a [Vertex]),
    Strips(&'a [Vec<u32>]),
}

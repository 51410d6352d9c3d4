//! The `.3d` writer for a mesh in pieces ([`crate::Pieces`]): the same
//! bytes as [`super::write_3d`] of the whole mesh, with one piece in memory
//! at a time.

use std::io::Write;

use super::grid_text::write_grid_vertices;
use super::text::Schedule;
use super::threed_write::{BLOCK, Part, counts_text_bound, format_parts, grid_of, vertex_blocks};
use crate::{Pieces, SeparableGrid, Vertex};

/// The most bytes [`write_3d_pieces`] can write for `pieces`, as
/// `text_bound` for the whole mesh.
pub(crate) fn pieces_text_bound(pieces: &dyn Pieces) -> u64 {
    counts_text_bound(
        pieces.vertex_count(),
        pieces.strip_count(),
        pieces.index_count(),
    )
}

/// Writes a mesh built in `pieces` as native `.3d` text, the same bytes as
/// [`super::write_3d`] of the whole mesh, with one piece's vertices or strips in
/// memory at a time: each piece's vertex lines in turn, then each piece's
/// strip lines, every section formatted on all threads as `write_3d`
/// does, into buffers that the next piece reuses.
pub fn write_3d_pieces<W: Write>(pieces: &dyn Pieces, w: &mut W) -> std::io::Result<()> {
    writeln!(w, "{}\n{}", pieces.vertex_count(), pieces.strip_count())?;
    // Every piece a grid, and the grids as many vertices as the header
    // says: its numbers' texts are put together, no vertex is built.
    // Otherwise every piece is built and formatted.
    let grids: Option<Vec<SeparableGrid>> = (0..pieces.len())
        .map(|i| pieces.grid(i).filter(SeparableGrid::is_consistent))
        .collect::<Option<_>>()
        .filter(|grids: &Vec<SeparableGrid>| {
            grids.iter().map(|g| g.rows * g.columns).sum::<usize>() == pieces.vertex_count()
        });
    if let Some(grids) = grids {
        for grid in &grids {
            write_grid_vertices(grid, w)?;
        }
    } else {
        write_built_vertices(pieces, w)?;
    }
    ahead(
        pieces.len(),
        |i, ss| pieces.strips(i, ss),
        |strips: &[Vec<u32>]| {
            let indices: usize = strips.iter().map(Vec::len).sum();
            let per_block = (BLOCK * strips.len() / indices.max(1)).max(1);
            let parts: Vec<Part<'_>> = strips.chunks(per_block).map(Part::Strips).collect();
            format_parts(&parts, Schedule::Next, None, w)
        },
    )
}

/// The vertex lines of pieces built one after the other, each formatted
/// as [`super::write_3d`] formats a mesh's.
fn write_built_vertices<W: Write>(pieces: &dyn Pieces, w: &mut W) -> std::io::Result<()> {
    let mut first = 0;
    ahead(
        pieces.len(),
        |i, vs| pieces.vertices(i, vs),
        |vs: &[Vertex]| {
            let grid = grid_of(vs);
            let (blocks, schedule) = vertex_blocks(vs, grid.map(|g| g.period));
            let parts: Vec<Part<'_>> = blocks
                .into_iter()
                .map(|p| match p {
                    Part::Vertices(at, v) => Part::Vertices(first + at, v),
                    other => other,
                })
                .collect();
            first += vs.len();
            format_parts(&parts, schedule, grid, w)
        },
    )
}

/// Has `make` build each of `n` pieces into a buffer on a thread of its
/// own while `take` uses the piece before: building a piece is a tenth of
/// what writing it costs, and alone it would leave the other core idle.
/// The hand-over holds nothing (a finished piece waits with its maker), so
/// two buffers go back and forth and their pages stay warm.
fn ahead<E: Send>(
    n: usize,
    make: impl Fn(usize, &mut Vec<E>) + Sync,
    mut take: impl FnMut(&[E]) -> std::io::Result<()>,
) -> std::io::Result<()> {
    use std::sync::mpsc;
    let (full_tx, full_rx) = mpsc::sync_channel::<Vec<E>>(0);
    let (empty_tx, empty_rx) = mpsc::channel::<Vec<E>>();
    std::thread::scope(|s| {
        // Owned here, so that an error below drops it and the maker,
        // stalled on the hand-over, sees it gone and stops: otherwise the
        // scope would wait for it for ever.
        let full_rx = full_rx;
        let make = &make;
        s.spawn(move || {
            for i in 0..n {
                let mut buf = empty_rx.try_recv().unwrap_or_default();
                buf.clear();
                make(i, &mut buf);
                if full_tx.send(buf).is_err() {
                    return;
                }
            }
        });
        for buf in full_rx.iter().take(n) {
            take(&buf)?;
            // The maker may be done: a buffer it no longer wants is dropped.
            let _ = empty_tx.send(buf);
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::primitives::BoxFaces;
    use crate::shape::UvLayout;

    #[test]
    fn the_bound_holds_a_box_in_pieces_and_is_close_to_it() {
        for d in [1, 9, 99, 100] {
            let faces = BoxFaces::new(-1.0e-7, 2.0, 3.0, d, UvLayout::Course);
            let mut out = Vec::new();
            write_3d_pieces(&faces, &mut out).expect("writing to memory");
            let (bound, actual) = (pieces_text_bound(&faces), out.len() as u64);
            assert!(bound >= actual, "d {d}: bound {bound} < text {actual}");
            assert!(bound <= 8 * actual, "d {d}: bound {bound}, text {actual}");
        }
    }
}

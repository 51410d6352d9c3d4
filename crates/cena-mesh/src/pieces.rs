//! A mesh that can be built a piece at a time, for writers that never need
//! all of it at once.
//!
//! The `.3d` text is the vertex lines in order, then the strip lines in
//! order, so a mesh whose pieces each know their own vertices and strips
//! (with the indices they have in the whole mesh) can be written with one
//! piece in memory at a time (`formats::write_pieces`). On a virtual
//! machine fresh memory is dear: the host backs each new page when it is
//! first touched, and that was over half of what `generator box 2 500`
//! (60 MB of mesh) cost. Reusing one piece's buffers for the next keeps
//! those pages warm.

use crate::Vertex;

/// A mesh in pieces: together, piece after piece, exactly the mesh the
/// same shape builds whole.
pub trait Pieces: Sync {
    /// How many pieces there are.
    fn len(&self) -> usize;

    /// Whether there are none.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Vertices in the whole mesh.
    fn vertex_count(&self) -> usize;

    /// Strips in the whole mesh.
    fn strip_count(&self) -> usize;

    /// Indices over all the strips.
    fn index_count(&self) -> usize;

    /// Appends piece `i`'s vertices: the whole mesh's, from where the
    /// pieces before it end.
    fn vertices(&self, i: usize, out: &mut Vec<Vertex>);

    /// Appends piece `i`'s strips, indexing the whole mesh's vertices.
    fn strips(&self, i: usize, out: &mut Vec<Vec<u32>>);

    /// Piece `i`'s vertices as a [`SeparableGrid`], where they are one:
    /// then a writer formats each distinct number once and puts every line
    /// together from those texts, instead of formatting each vertex (a
    /// `box 2 500` is 12 M numbers but 3,000 distinct ones). `None`, the
    /// default, where the vertices must be built.
    fn grid(&self, _i: usize) -> Option<SeparableGrid> {
        None
    }
}

/// One of a vertex's eight numbers (position, normal, texture
/// coordinates) across a [`SeparableGrid`].
#[derive(Debug, Clone, PartialEq)]
pub enum GridNumber {
    /// The same at every vertex (a face's normal, its distance out).
    Fixed(f32),
    /// Set by the vertex's row alone, one value a row.
    ByRow(Vec<f32>),
    /// Set by the vertex's column alone, one value a column.
    ByColumn(Vec<f32>),
}

/// Vertices laid out row after row, each number of each vertex a constant
/// or a function of its row or of its column alone, as on an axis-aligned
/// face. The vertices are [`SeparableGrid::vertices`]: the description is
/// the piece, not a summary of it, so a writer that uses it cannot differ
/// from one that builds the vertices.
#[derive(Debug, Clone, PartialEq)]
pub struct SeparableGrid {
    /// Rows, each of `columns` vertices.
    pub rows: usize,
    /// Vertices in a row.
    pub columns: usize,
    /// `x y z`, `nx ny nz`, `s t`, in the `.3d` line's order.
    pub numbers: [GridNumber; 8],
}

impl SeparableGrid {
    /// Number `k` of the vertex in `row` and `column`.
    #[inline]
    pub fn number(&self, k: usize, row: usize, column: usize) -> f32 {
        match &self.numbers[k] {
            GridNumber::Fixed(v) => *v,
            GridNumber::ByRow(v) => v[row],
            GridNumber::ByColumn(v) => v[column],
        }
    }

    /// Appends the vertices, a row at a time.
    pub fn vertices(&self, out: &mut Vec<Vertex>) {
        out.reserve(self.rows * self.columns);
        for r in 0..self.rows {
            for c in 0..self.columns {
                let n = |k| self.number(k, r, c);
                out.push(Vertex::new(
                    [n(0), n(1), n(2)],
                    [n(3), n(4), n(5)],
                    [n(6), n(7)],
                ));
            }
        }
    }

    /// Whether every by-row and by-column list has one value a row or a
    /// column: what a writer may take for granted.
    pub fn is_consistent(&self) -> bool {
        self.numbers.iter().all(|n| match n {
            GridNumber::Fixed(_) => true,
            GridNumber::ByRow(v) => v.len() == self.rows,
            GridNumber::ByColumn(v) => v.len() == self.columns,
        })
    }
}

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
}

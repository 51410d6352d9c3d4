//! Reading a model file into a [`Mesh`]. The one place that knows where
//! meshes come from: `cena_mesh::read_model`, which accepts every `.3d`
//! layout users wrote plus `.obj`, `.ply` and glTF.

use std::path::Path;

use cena_mesh::Mesh;

/// Reads a model file; the error text says what was wrong and where.
pub(crate) fn load_mesh(path: &Path) -> Result<Mesh, String> {
    cena_mesh::read_model(path).map_err(|e| e.to_string())
}

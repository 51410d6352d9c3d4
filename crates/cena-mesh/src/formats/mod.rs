//! Model files: the native `.3d` and the interchange formats, chosen by
//! extension. Reads go through a [`cena_source::Source`] (the `…_from`
//! functions; the others read the disk), so the same readers serve files
//! held in memory, a `.gltf`'s buffers and images included. Writes go to a temporary file in the destination folder that
//! is renamed into place, so a failed run never leaves a partial model.

mod column_cache;
mod glb;
mod gltf_material;
mod gltf_parts;
mod gltf_read;
mod grid_text;
mod obj;
mod obj_check;
mod ply;
mod ply_data;
mod scan;
mod text;
mod threed_pieces;
mod threed_read;
mod threed_write;

use std::io::BufWriter;
use std::path::Path;

use cena_source::{Disk, Source};

pub use glb::{GlbBuilder, GlbGeometry, mesh_to_glb, read_gltf, read_gltf_from};
pub use gltf_material::{
    AMBIENT_FRACTION, DIELECTRIC_F0, GlMaterial, GltfMaterial, GltfTexture, TextureWrap,
    shininess_for_roughness, uv_matrix,
};
pub use gltf_parts::{
    GltfImage, GltfModel, GltfPart, read_gltf_parts, read_gltf_parts_from, wrap_name,
};
pub use gltf_read::{read_gltf_posed, read_gltf_posed_from};
pub use obj::{read_obj, write_obj};
pub use ply::{read_ply, write_ply};
pub use threed_pieces::write_3d_pieces;
pub use threed_read::{ThreeDLayout, read_3d};
pub use threed_write::write_3d;

use crate::{Mesh, MeshError};

/// The file formats, as the extension names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelFormat {
    /// `.3d`: the course's text format, in any of its [`ThreeDLayout`]s.
    ThreeD,
    /// `.obj`: Wavefront OBJ, read through `tobj`.
    Obj,
    /// `.ply`: Stanford PLY, read from ASCII or binary, written binary.
    Ply,
    /// `.glb`: binary glTF 2.0, one self-contained file.
    Glb,
    /// `.gltf`: JSON glTF 2.0, whose buffers and images may be files
    /// beside it.
    Gltf,
}

impl ModelFormat {
    /// The format an extension names (case-insensitive), if any.
    pub fn from_path(path: &Path) -> Option<Self> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        Some(match ext.as_str() {
            "3d" => ModelFormat::ThreeD,
            "obj" => ModelFormat::Obj,
            "ply" => ModelFormat::Ply,
            "glb" => ModelFormat::Glb,
            "gltf" => ModelFormat::Gltf,
            _ => return None,
        })
    }
}

/// Logs what [`crate::normals::repair_normals`] changed in a model read
/// from `path` (the readers have no warning list; the engine shows
/// `tracing` warnings to the user).
pub(crate) fn warn_repaired(path: &Path, repair: crate::normals::NormalRepair, vertices: usize) {
    if let Some(m) = repair.message(vertices) {
        tracing::warn!("{}: {m}", path.display());
    }
}

fn read_bytes(source: &dyn Source, path: &Path) -> Result<Vec<u8>, MeshError> {
    source.read(path).map_err(|e| MeshError::io(path, e))
}

/// Reads a model from the disk, choosing the format by extension
/// ([`read_model_from`] with [`Disk`]).
pub fn read_model(path: &Path) -> Result<Mesh, MeshError> {
    read_model_from(&Disk, path)
}

/// Reads a model from `source` (files in memory, the disk, ...), choosing
/// the format by extension; a `.gltf`'s buffers are read there too, next
/// to it. Meshes, messages and errors are those of [`read_model`] for the
/// same files on disk.
pub fn read_model_from(source: &dyn Source, path: &Path) -> Result<Mesh, MeshError> {
    let format = ModelFormat::from_path(path)
        .ok_or_else(|| MeshError::UnknownFormat { path: path.into() })?;
    if format == ModelFormat::Gltf {
        return read_gltf_from(source, path, &[]);
    }
    let bytes = read_bytes(source, path)?;
    match format {
        ModelFormat::ThreeD => read_3d(path, &bytes).map(|(m, layout)| {
            // Which of the layouts users wrote this file turned out to be
            // (`-v` shows it), so a surprise reading can be told apart.
            tracing::info!("{}: read as {layout}", path.display());
            m
        }),
        ModelFormat::Obj => read_obj(path, &bytes),
        ModelFormat::Ply => read_ply(path, &bytes),
        ModelFormat::Glb | ModelFormat::Gltf => read_gltf_from(source, path, &bytes),
    }
}

/// Reads a `.3d` file and says which layout it had.
pub fn read_3d_file(path: &Path) -> Result<(Mesh, ThreeDLayout), MeshError> {
    read_3d_file_from(&Disk, path)
}

/// [`read_3d_file`] from `source` instead of the disk.
pub fn read_3d_file_from(
    source: &dyn Source,
    path: &Path,
) -> Result<(Mesh, ThreeDLayout), MeshError> {
    read_3d(path, &read_bytes(source, path)?)
}

/// Writes a model atomically, choosing the format by extension (`.gltf` is
/// not written: use `.glb`, the self-contained form).
pub fn write_model(path: &Path, mesh: &Mesh) -> Result<(), MeshError> {
    let format = match ModelFormat::from_path(path) {
        Some(ModelFormat::Gltf) | None => {
            return Err(MeshError::UnknownFormat { path: path.into() });
        }
        Some(f) => f,
    };
    // The `.3d` text's bound is cheap and close (about 1.5× a patch set's
    // text), and taking its disk in one go saves the generator ~2 ms of 50
    // on the teapot; the other formats are written as they come.
    let room = match format {
        ModelFormat::ThreeD => threed_write::text_bound(mesh),
        _ => 0,
    };
    cena_io::write_atomic_with_room(path, room, |w| encode_model(format, mesh, w))
        .map_err(|e| MeshError::io(path, e))
}

/// Writes a mesh built in `pieces` as `.3d` text to `path`, one piece in
/// memory at a time ([`crate::Pieces`]): the same bytes as
/// [`write_model`] of the whole mesh. Only `.3d` is written this way.
pub fn write_pieces(path: &Path, pieces: &dyn crate::Pieces) -> Result<(), MeshError> {
    if ModelFormat::from_path(path) != Some(ModelFormat::ThreeD) {
        return Err(MeshError::UnknownFormat { path: path.into() });
    }
    let room = threed_pieces::pieces_text_bound(pieces);
    cena_io::write_atomic_with_room(path, room, |w| write_3d_pieces(pieces, w))
        .map_err(|e| MeshError::io(path, e))
}

/// Writes a model in `format` to any writer: a file ([`write_model`]) or
/// memory, where the browser keeps the models it generates. `.gltf` is
/// written as `.glb`, the self-contained form.
pub fn encode_model(
    format: ModelFormat,
    mesh: &Mesh,
    w: &mut impl std::io::Write,
) -> std::io::Result<()> {
    match format {
        ModelFormat::ThreeD => write_3d(mesh, w),
        ModelFormat::Obj => write_obj(mesh, w),
        ModelFormat::Ply => write_ply(mesh, w),
        ModelFormat::Glb | ModelFormat::Gltf => w.write_all(&mesh_to_glb(mesh)),
    }
}

/// Runs `fill` on a buffered temporary file next to `path`, then renames it
/// over `path` ([`cena_io::write_atomic`], the one way cena writes an
/// output); on any error the temporary file is removed and the error names
/// `path`.
pub fn write_atomic(
    path: &Path,
    fill: impl FnOnce(&mut BufWriter<&mut std::fs::File>) -> std::io::Result<()>,
) -> Result<(), MeshError> {
    cena_io::write_atomic(path, fill).map_err(|e| MeshError::io(path, e))
}

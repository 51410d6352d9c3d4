//! Model files to meshes ready to upload. The one place that knows where
//! meshes come from: `cena_mesh::read_model`, which accepts every `.3d`
//! layout users wrote plus `.obj`, `.ply` and glTF, and the glTF reader
//! that keeps a file's parts (one mesh per material). A mesh read here
//! leaves with its bounds and its coarser levels of detail (`lod.rs`), so
//! the renderer has nothing left to compute before it uploads. Files are
//! read through a [`Source`] (the `…_from` functions; the others read the
//! disk).

use std::path::Path;

use cena_mesh::Mesh;
use cena_mesh::formats::{GltfModel, ModelFormat};
use cena_scene::{Scene, Skybox};
use cena_source::{Disk, Source};
use glam::Vec3;

use crate::lod::{self, Level};

/// Reads a model file; the error text says what was wrong and where.
pub fn load_mesh(path: &Path) -> Result<Mesh, String> {
    load_mesh_from(&Disk, path)
}

/// [`load_mesh`] from `source` instead of the disk.
pub fn load_mesh_from(source: &dyn Source, path: &Path) -> Result<Mesh, String> {
    cena_mesh::read_model_from(source, path).map_err(|e| e.to_string())
}

/// What reading a model file gave.
pub enum LoadedModel {
    /// One mesh, drawn with the XML's material.
    Mesh(Mesh),
    /// A glTF file with materials of its own, drawn one mesh per material.
    Parts(GltfModel),
}

/// Reads a model file. glTF files with at least one material come back as
/// parts, unless `merged` (a skybox model, which is split by strips).
/// The error does not repeat the path: the caller's message names it.
pub fn load_model(path: &Path, merged: bool) -> Result<LoadedModel, String> {
    load_model_from(&Disk, path, merged)
}

/// [`load_model`] from `source` instead of the disk: the model file and,
/// for a `.gltf`, its buffers and images, all read there.
pub fn load_model_from(
    source: &dyn Source,
    path: &Path,
    merged: bool,
) -> Result<LoadedModel, String> {
    let gltf = matches!(
        ModelFormat::from_path(path),
        Some(ModelFormat::Glb | ModelFormat::Gltf)
    );
    if !gltf || merged {
        return load_mesh_from(source, path).map(LoadedModel::Mesh);
    }
    let bytes = if ModelFormat::from_path(path) == Some(ModelFormat::Glb) {
        source.read(path).map_err(|e| e.to_string())?
    } else {
        Vec::new()
    };
    let model =
        cena_mesh::formats::read_gltf_parts_from(source, path, &bytes, None).map_err(|e| {
            // The error already starts with the path, which the caller adds.
            let text = e.to_string();
            let prefix = format!("{}: ", path.display());
            text.strip_prefix(&prefix)
                .map(str::to_string)
                .unwrap_or(text)
        })?;
    if model.parts.iter().all(|p| p.material.is_none()) {
        return Ok(LoadedModel::Mesh(model.merged()));
    }
    Ok(LoadedModel::Parts(model))
}

/// Whether mesh `index` of `scene` is its six-face skybox's model, which
/// is read merged (never as glTF parts) and split by strips, one block a face.
pub fn is_skybox_model(scene: &Scene, index: usize) -> bool {
    matches!(scene.skybox, Some(Skybox::SixFaces { model, .. }) if model.0 as usize == index)
}

/// A mesh's extent in its own coordinates, for culling, picking and the
/// camera's follow mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshBounds {
    /// The box's lowest corner.
    pub min: Vec3,
    /// The box's highest corner.
    pub max: Vec3,
    /// Centre of a sphere holding every vertex.
    pub center: Vec3,
    /// Radius of that sphere.
    pub radius: f32,
    /// Triangles drawn per instance.
    pub triangles: u32,
}

impl MeshBounds {
    /// The bounds of `mesh`; an empty mesh gets a box and sphere at the origin.
    pub fn of(mesh: &Mesh) -> Self {
        let (lo, hi) = mesh.bounds().unwrap_or(([0.0; 3], [0.0; 3]));
        let (c, r) = mesh.bounding_sphere();
        MeshBounds {
            min: lo.into(),
            max: hi.into(),
            center: c.into(),
            radius: r,
            triangles: mesh.triangle_count() as u32,
        }
    }
}

/// A mesh with everything the renderer needs to upload it: its bounds and
/// its coarser levels of detail, all made on the CPU.
pub struct PreparedMesh {
    /// The full mesh.
    pub mesh: Mesh,
    /// Its extent.
    pub bounds: MeshBounds,
    /// `(radius, slices, stacks)` when it is exactly a generator sphere
    /// (`lod::generator_sphere`), which the renderer may draw as an impostor.
    pub sphere: Option<(f32, u32, u32)>,
    /// Coarser levels, finest first (the full mesh not included).
    pub levels: Vec<Level>,
}

impl PreparedMesh {
    /// Builds the bounds and levels of detail of `mesh` (the sphere check
    /// regenerates the sphere, so it is done once, here).
    pub fn new(mesh: Mesh) -> Self {
        let sphere = lod::generator_sphere(&mesh);
        let levels = lod::levels_of(&mesh, sphere);
        PreparedMesh {
            bounds: MeshBounds::of(&mesh),
            mesh,
            sphere,
            levels,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_generator_sphere_is_prepared_with_its_levels_and_bounds() {
        let p = PreparedMesh::new(cena_mesh::primitives::sphere(2.0, 20, 10));
        assert_eq!(p.sphere.map(|(_, s, t)| (s, t)), Some((20, 10)));
        assert!(!p.levels.is_empty());
        assert!((p.bounds.radius - 2.0).abs() < 1e-3, "{:?}", p.bounds);
        assert_eq!(p.bounds.triangles, p.mesh.triangle_count() as u32);
    }

    #[test]
    fn a_missing_file_is_an_error_naming_it() {
        let Err(e) = load_model(Path::new("/nonexistent-cena/none.3d"), false) else {
            panic!("a missing file loads")
        };
        assert!(e.contains("none.3d"), "{e}");
    }
}

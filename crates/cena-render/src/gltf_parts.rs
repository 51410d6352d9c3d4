//! The table of models with parts (glTF files drawn as one mesh per
//! material, see `gltf_load.rs` for their loading): which `MeshId`s and
//! `TextureId`s a model's parts take after the scene's own, and how an
//! instance of such a model becomes one instance per part each frame
//! ([`GltfParts::expand`]). No GPU calls and no renderer state: the
//! renderer holds a table and asks it.

use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

use cena_assets::{LoadId, MeshBounds, MeshKey, TextureKey};
use cena_scene::{Instance, Material, MaterialSource, MeshId, Scene, TextureId};

/// One part as loaded: the cache keys of its mesh and texture.
pub(crate) struct LoadedPart {
    pub mesh_key: MeshKey,
    pub material: Option<Material>,
    pub texture: Option<usize>,
}

/// Models taken out for a hot reload, kept until it succeeds.
pub(crate) struct StaleParts(Vec<(PathBuf, LoadedParts)>);

/// A model file's parts on the GPU.
pub(crate) struct LoadedParts {
    pub bounds: MeshBounds,
    pub parts: Vec<LoadedPart>,
    /// Cache keys of the model's textures (one per image and wrap mode).
    pub textures: Vec<TextureKey>,
}

/// What one scene instance of a model with parts becomes: one of these per part.
#[derive(Debug, Clone, Copy)]
struct PartEntry {
    mesh: MeshId,
    material: Option<Material>,
    texture: Option<TextureId>,
}

/// Every model with parts the renderer holds, and how this scene's
/// instances of them expand.
#[derive(Default)]
pub(crate) struct GltfParts {
    models: HashMap<PathBuf, LoadedParts>,
    /// Each load gets new cache keys ([`LoadId`]), so a reload that fails
    /// leaves the old parts' meshes in the cache for the old tables.
    loads: u64,
    /// Per scene `MeshId`: the entries that replace it.
    by_mesh: Vec<Option<Range<usize>>>,
    entries: Vec<PartEntry>,
}

impl GltfParts {
    /// A fresh load for the cache keys of a model being loaded.
    pub fn next_load(&mut self) -> LoadId {
        self.loads += 1;
        LoadId(self.loads)
    }

    /// Keeps a loaded model's parts under its file's path.
    pub fn insert(&mut self, path: PathBuf, parts: LoadedParts) {
        self.models.insert(path, parts);
    }

    /// Whether `path` is loaded as parts.
    pub fn has(&self, path: &Path) -> bool {
        self.models.contains_key(path)
    }

    /// Forgets the models among `changed` (a hot reload reads them again)
    /// and returns them, for [`GltfParts::restore`] if the reload fails.
    pub fn forget(&mut self, changed: &[PathBuf]) -> StaleParts {
        StaleParts(
            changed
                .iter()
                .filter_map(|p| Some((p.clone(), self.models.remove(p)?)))
                .collect(),
        )
    }

    /// Puts back what [`GltfParts::forget`] took, where nothing replaced it.
    pub fn restore(&mut self, stale: StaleParts) {
        for (path, parts) in stale.0 {
            self.models.entry(path).or_insert(parts);
        }
    }

    /// `input` with every instance of a model with parts replaced by one
    /// instance per part; `input` itself when the scene has none.
    pub fn expand<'a>(&self, input: &'a [Instance], out: &'a mut Vec<Instance>) -> &'a [Instance] {
        if self.entries.is_empty() {
            return input;
        }
        out.clear();
        for inst in input {
            let Some(Some(range)) = self.by_mesh.get(inst.mesh.0 as usize) else {
                out.push(*inst);
                continue;
            };
            let xml_material = inst.material_source == MaterialSource::Xml;
            for e in &self.entries[range.clone()] {
                out.push(Instance {
                    mesh: e.mesh,
                    texture: inst.texture.or(e.texture),
                    material: match e.material {
                        Some(m) if !xml_material => m,
                        _ => inst.material,
                    },
                    ..*inst
                });
            }
        }
        out
    }

    /// Gives every part of this scene's models with parts a `MeshId` after
    /// the scene's meshes (and each of their textures a `TextureId` after
    /// the scene's textures), and drops the models the scene no longer names.
    pub fn layout(
        &mut self,
        scene: &Scene,
        mesh_paths: &mut Vec<Option<MeshKey>>,
        texture_paths: &mut Vec<TextureKey>,
    ) {
        let table = self;
        table
            .models
            .retain(|p, _| scene.meshes.iter().any(|f| &f.path == p));
        table.entries.clear();
        table.by_mesh.clear();
        table.by_mesh.resize(mesh_paths.len(), None);
        for i in 0..mesh_paths.len() {
            let loaded = mesh_paths[i].as_ref().and_then(MeshKey::whole_file);
            let Some(loaded) = loaded.and_then(|p| table.models.get(p)) else {
                continue;
            };
            let first_texture = texture_paths.len();
            texture_paths.extend(loaded.textures.iter().cloned());
            let start = table.entries.len();
            for part in &loaded.parts {
                mesh_paths.push(Some(part.mesh_key.clone()));
                table.entries.push(PartEntry {
                    mesh: MeshId(mesh_paths.len() as u32 - 1),
                    material: part.material,
                    texture: part.texture.map(|t| TextureId((first_texture + t) as u32)),
                });
            }
            table.by_mesh[i] = Some(start..table.entries.len());
        }
    }

    /// The bounds of each model with parts (all its parts together), for
    /// picking and the follow camera, which see the scene's instances.
    pub fn fill_bounds(
        &self,
        mesh_paths: &[Option<MeshKey>],
        mesh_info: &mut [Option<MeshBounds>],
    ) {
        for (i, range) in self.by_mesh.iter().enumerate() {
            if range.is_none() {
                continue;
            }
            let bounds = mesh_paths[i]
                .as_ref()
                .and_then(MeshKey::whole_file)
                .and_then(|p| self.models.get(p))
                .map(|m| m.bounds);
            if let Some(slot) = mesh_info.get_mut(i) {
                *slot = bounds;
            }
        }
    }
}

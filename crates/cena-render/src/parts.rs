//! Models with parts: a glTF file whose primitives carry their own
//! materials and base-colour textures is drawn as one mesh per material,
//! each with its colours, instead of one merged mesh in the XML's colour.
//!
//! Each part is an ordinary mesh of the renderer with a `MeshId` after the
//! scene's own (and each of its textures a `TextureId` after the scene's),
//! so it is culled, given levels of detail, grouped and instanced like any
//! other. Before a frame is grouped, an instance of such a model becomes one
//! instance per part ([`PartTable::expand`]), its material and texture
//! chosen by the precedence in `docs/interop.md`: an XML `<texture>`
//! replaces the file's textures, an XML colour replaces the file's
//! materials, and otherwise the file's own are used.

use std::collections::HashMap;
use std::ffi::OsString;
use std::ops::Range;
use std::path::{Path, PathBuf};

use cena_assets::{AssetWarning, AssetWarningKind, MeshBounds, PreparedMesh};
use cena_mesh::formats::{GltfModel, TextureWrap};
use cena_scene::{FileRef, Instance, Material, MaterialSource, MeshId, Scene, Skybox, TextureId};

use crate::assets::{self, GpuMesh, Samplers};
use crate::error::RenderError;
use crate::gpu::Gpu;
use crate::renderer::SceneRenderer;

/// One part as loaded: the cache keys of its mesh and texture.
struct LoadedPart {
    mesh_key: PathBuf,
    material: Option<Material>,
    texture: Option<usize>,
}

/// Models taken out for a hot reload, kept until it succeeds.
pub(crate) struct StaleParts(Vec<(PathBuf, LoadedParts)>);

/// A model file's parts on the GPU.
pub(crate) struct LoadedParts {
    bounds: MeshBounds,
    parts: Vec<LoadedPart>,
    /// Cache keys of the model's textures (one per image and wrap mode).
    textures: Vec<PathBuf>,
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
pub(crate) struct PartTable {
    models: HashMap<PathBuf, LoadedParts>,
    /// Each load gets new cache keys, so a reload that fails leaves the
    /// old parts' meshes in the cache for the old tables.
    generation: u64,
    /// Per scene `MeshId`: the entries that replace it.
    by_mesh: Vec<Option<Range<usize>>>,
    entries: Vec<PartEntry>,
    /// Samplers for the wrap modes other than repeat-repeat, made on first use.
    samplers: HashMap<(TextureWrap, TextureWrap), Samplers>,
    /// The expanded instances of the last frame.
    pub scratch: Vec<Instance>,
}

/// A cache key no real file can have (it holds a NUL).
fn part_key(path: &Path, generation: u64, what: &str, index: usize) -> PathBuf {
    let mut s: OsString = path.as_os_str().to_owned();
    s.push(format!("\0{generation}\0{what}{index}"));
    PathBuf::from(s)
}

impl PartTable {
    /// Whether `path` is loaded as parts.
    pub fn has(&self, path: &Path) -> bool {
        self.models.contains_key(path)
    }

    /// Forgets the models among `changed` (a hot reload reads them again)
    /// and returns them, for [`PartTable::restore`] if the reload fails.
    pub fn forget(&mut self, changed: &[PathBuf]) -> StaleParts {
        StaleParts(
            changed
                .iter()
                .filter_map(|p| Some((p.clone(), self.models.remove(p)?)))
                .collect(),
        )
    }

    /// Puts back what [`PartTable::forget`] took, where nothing replaced it.
    pub fn restore(&mut self, stale: StaleParts) {
        for (path, parts) in stale.0 {
            self.models.entry(path).or_insert(parts);
        }
    }

    /// `input` with every instance of a model with parts replaced by one
    /// instance per part; `input` itself when the scene has none.
    pub fn expand<'a>(
        &self,
        scene: &Scene,
        input: &'a [Instance],
        out: &'a mut Vec<Instance>,
    ) -> &'a [Instance] {
        if self.entries.is_empty() {
            return input;
        }
        out.clear();
        for inst in input {
            let Some(Some(range)) = self.by_mesh.get(inst.mesh.0 as usize) else {
                out.push(*inst);
                continue;
            };
            let xml_material = scene
                .nodes
                .get(inst.node.0 as usize)
                .and_then(|n| n.models.get(inst.model as usize))
                .is_some_and(|m| m.material_source == MaterialSource::Xml);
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
}

/// The fixed-function material of a glTF one (see `cena_mesh`'s mapping).
fn scene_material(m: &cena_mesh::formats::GltfMaterial) -> Material {
    let gl = m.to_gl();
    Material {
        diffuse: gl.diffuse,
        ambient: gl.ambient,
        specular: gl.specular,
        emissive: gl.emissive,
        shininess: gl.shininess,
    }
}

fn address(w: TextureWrap) -> wgpu::AddressMode {
    match w {
        TextureWrap::Repeat => wgpu::AddressMode::Repeat,
        TextureWrap::ClampToEdge => wgpu::AddressMode::ClampToEdge,
        TextureWrap::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
    }
}

/// Whether mesh `index` of `scene` is its six-face skybox's model.
pub(crate) fn is_skybox_model(scene: &Scene, index: usize) -> bool {
    matches!(scene.skybox, Some(Skybox::SixFaces { model, .. }) if model.0 as usize == index)
}

impl SceneRenderer {
    /// Uploads a model's parts and their textures. A texture that fails to
    /// decode is an error naming the file and the image, or with
    /// `keep_going` a warning and a checkerboard.
    pub(crate) fn add_parts(
        &mut self,
        gpu: &Gpu,
        file: &FileRef,
        model: GltfModel,
    ) -> Result<(), RenderError> {
        for message in &model.warnings {
            let kind = AssetWarningKind::Gltf {
                path: file.path.clone(),
                message: message.clone(),
            };
            self.warn(AssetWarning::at(file, kind).to_string());
        }
        self.parts.generation += 1;
        let generation = self.parts.generation;
        let textures = self.part_textures(gpu, file, &model, generation)?;
        let bounds = MeshBounds::of(&model.merged());
        let restart = gpu.caps.primitive_restart;
        let mut parts = Vec::with_capacity(model.parts.len());
        for (k, part) in model.parts.into_iter().enumerate() {
            let key = part_key(&file.path, generation, "part", k);
            let label = format!("{} part {k}", file.written);
            let texture = part.material.as_ref().and_then(|m| {
                let t = m.base_color_texture.as_ref()?;
                textures
                    .iter()
                    .position(|(id, _)| *id == (t.image, t.wrap_s, t.wrap_t))
            });
            let material = part.material.as_ref().map(scene_material);
            let gpu_mesh =
                GpuMesh::upload(&gpu.device, PreparedMesh::new(part.mesh), &label, restart);
            self.cache.meshes.insert(key.clone(), gpu_mesh);
            parts.push(LoadedPart {
                mesh_key: key,
                material,
                texture,
            });
        }
        let loaded = LoadedParts {
            bounds,
            parts,
            textures: textures.into_iter().map(|(_, key)| key).collect(),
        };
        self.parts.models.insert(file.path.clone(), loaded);
        Ok(())
    }

    /// Decodes and uploads each (image, wrap mode) the parts use; returns
    /// them with their cache keys.
    #[allow(clippy::type_complexity)]
    fn part_textures(
        &mut self,
        gpu: &Gpu,
        file: &FileRef,
        model: &GltfModel,
        generation: u64,
    ) -> Result<Vec<((usize, TextureWrap, TextureWrap), PathBuf)>, RenderError> {
        let mut out = Vec::new();
        for t in model
            .parts
            .iter()
            .filter_map(|p| p.material.as_ref()?.base_color_texture.as_ref())
        {
            let id = (t.image, t.wrap_s, t.wrap_t);
            if out.iter().any(|(i, _)| *i == id) {
                continue;
            }
            let image = &model.images[t.image];
            let decoded = image
                .bytes
                .clone()
                .and_then(|b| cena_assets::decode_texture(&b, gpu.caps.max_texture_side));
            let pixels = match decoded {
                Ok(d) => {
                    if !d.warnings.is_empty() {
                        let kind = AssetWarningKind::GltfImage {
                            path: file.path.clone(),
                            image: image.label.clone(),
                            warnings: d.warnings,
                        };
                        self.warn(AssetWarning::at(file, kind).to_string());
                    }
                    Some(d.image)
                }
                Err(why) => {
                    let err = RenderError::Model {
                        path: file.path.clone(),
                        span: file.span.clone(),
                        message: format!("{}: {why}", image.label),
                    };
                    if !self.settings.keep_going {
                        return Err(err);
                    }
                    self.warn(format!("{err}; showing a checkerboard (--keep-going)"));
                    None
                }
            };
            let key = part_key(&file.path, generation, "texture", out.len());
            let tex = match pixels {
                Some(img) => {
                    let label = format!("{} {}", file.written, image.label);
                    self.upload_part_texture(gpu, img, &label, t.wrap_s, t.wrap_t)
                }
                None => self.checker.clone(),
            };
            self.cache.textures.insert(key.clone(), tex);
            out.push((id, key));
        }
        Ok(out)
    }

    fn upload_part_texture(
        &mut self,
        gpu: &Gpu,
        img: image::RgbaImage,
        label: &str,
        s: TextureWrap,
        t: TextureWrap,
    ) -> assets::GpuTexture {
        let layout = &self.pipelines.texture_layout;
        if (s, t) == (TextureWrap::Repeat, TextureWrap::Repeat) {
            return assets::upload_texture(
                &gpu.device,
                &gpu.queue,
                layout,
                &self.samplers,
                img,
                label,
            );
        }
        let samplers = self.parts.samplers.entry((s, t)).or_insert_with(|| {
            let desc = wgpu::SamplerDescriptor {
                label: Some("cena glTF sampler"),
                address_mode_u: address(s),
                address_mode_v: address(t),
                ..crate::renderer::sampler_desc()
            };
            Samplers {
                mip: gpu.device.create_sampler(&desc),
                base: gpu.device.create_sampler(&wgpu::SamplerDescriptor {
                    lod_max_clamp: 0.0,
                    ..desc.clone()
                }),
                nearest_mip: gpu.device.create_sampler(&wgpu::SamplerDescriptor {
                    min_filter: wgpu::FilterMode::Nearest,
                    ..desc.clone()
                }),
            }
        });
        assets::upload_texture(&gpu.device, &gpu.queue, layout, samplers, img, label)
    }

    /// Gives every part of this scene's models with parts a `MeshId` after
    /// the scene's meshes (and each of their textures a `TextureId` after
    /// the scene's textures), and drops the models the scene no longer names.
    pub(crate) fn layout_parts(
        &mut self,
        scene: &Scene,
        mesh_paths: &mut Vec<Option<PathBuf>>,
        texture_paths: &mut Vec<PathBuf>,
    ) {
        let table = &mut self.parts;
        table
            .models
            .retain(|p, _| scene.meshes.iter().any(|f| &f.path == p));
        table.entries.clear();
        table.by_mesh.clear();
        table.by_mesh.resize(mesh_paths.len(), None);
        for i in 0..mesh_paths.len() {
            let Some(loaded) = mesh_paths[i].as_ref().and_then(|p| table.models.get(p)) else {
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
    pub(crate) fn fill_part_bounds(&mut self) {
        for (i, range) in self.parts.by_mesh.iter().enumerate() {
            if range.is_none() {
                continue;
            }
            let bounds = self.mesh_paths[i]
                .as_ref()
                .and_then(|p| self.parts.models.get(p))
                .map(|m| m.bounds);
            if let Some(slot) = self.mesh_info.get_mut(i) {
                *slot = bounds;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn part_keys_are_distinct_and_never_a_real_path() {
        let p = Path::new("/models/ship.glb");
        let a = part_key(p, 1, "part", 0);
        let b = part_key(p, 2, "part", 0);
        let c = part_key(p, 1, "texture", 0);
        assert!(a != b && a != c && b != c);
        assert!(a.as_os_str().to_string_lossy().contains('\0'));
        assert!(
            a.as_os_str()
                .to_string_lossy()
                .starts_with("/models/ship.glb")
        );
    }
}

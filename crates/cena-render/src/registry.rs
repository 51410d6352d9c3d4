//! The GPU registry: every mesh and texture the renderer holds, uploaded
//! once under its asset key, and the tables by `MeshId` and `TextureId`
//! that the per-frame code reads (bounds, levels of detail, bind groups)
//! without hashing a key. A glTF model's parts (`gltf_parts.rs`) get ids
//! after the scene's own. Loading goes through the asset stage
//! (`cena-assets`); this part only uploads what comes back and keeps it,
//! so a hot reload re-uploads only the files that changed.

use std::collections::{HashMap, HashSet};
use std::path::PathBuf;

use cena_assets::{MeshBounds, MeshKey, TextureKey};
use cena_mesh::formats::TextureWrap;
use cena_scene::{Instance, MeshId, Scene, TextureFilter, TextureId};
use cena_source::Source;

use crate::assets::{self, AssetCache, GpuMesh, GpuTexture, LodInfo, Samplers};
use crate::error::RenderError;
use crate::gltf_load::GltfLoad;
use crate::gltf_parts::{GltfParts, StaleParts};
use crate::gpu::Gpu;
use crate::texture_load::TextureLoad;
use crate::warnings::{RenderWarning, Warnings};

/// The meshes and textures on the GPU, and the scene's ids for them.
pub(crate) struct GpuAssets {
    cache: AssetCache,
    /// Per `MeshId`: the cache key, or `None` where the model failed to load.
    mesh_keys: Vec<Option<MeshKey>>,
    /// Per `MeshId`: its bounds, so the per-instance loop never hashes a key.
    mesh_info: Vec<Option<MeshBounds>>,
    /// Per `MeshId`: its levels of detail (a single level for failed ones).
    mesh_lods: Vec<LodInfo>,
    /// Per `TextureId`: the cache key (a failed one maps to a checkerboard).
    texture_keys: Vec<TextureKey>,
    white: GpuTexture,
    checker: GpuTexture,
    samplers: Samplers,
    /// Samplers for glTF wrap modes other than repeat-repeat, made on first use.
    wrap_samplers: HashMap<(TextureWrap, TextureWrap), Samplers>,
    /// The layout every texture's bind group has.
    layout: wgpu::BindGroupLayout,
    /// glTF models drawn as one mesh per material.
    gltf: GltfParts,
}

/// What a hot reload took out, put back if it fails.
pub(crate) struct Stale {
    meshes: Vec<(MeshKey, GpuMesh)>,
    parts: StaleParts,
}

impl GpuAssets {
    /// An empty registry with the white and checkerboard textures, whose
    /// bind groups have `layout`.
    pub fn new(gpu: &Gpu, layout: &wgpu::BindGroupLayout) -> Self {
        let device = &gpu.device;
        let samplers = Samplers {
            mip: device.create_sampler(&assets::sampler_desc()),
            base: device.create_sampler(&wgpu::SamplerDescriptor {
                label: Some("cena repeat sampler, base level only"),
                lod_max_clamp: 0.0,
                ..assets::sampler_desc()
            }),
            nearest_mip: device.create_sampler(&assets::nearest_mip_desc()),
        };
        let white_img = image::RgbaImage::from_pixel(1, 1, image::Rgba([255; 4]));
        let white =
            assets::upload_texture(device, &gpu.queue, layout, &samplers, white_img, "white");
        let checker = assets::upload_texture(
            device,
            &gpu.queue,
            layout,
            &samplers,
            cena_assets::checkerboard(),
            "missing texture",
        );
        Self {
            cache: AssetCache::default(),
            mesh_keys: Vec::new(),
            mesh_info: Vec::new(),
            mesh_lods: Vec::new(),
            texture_keys: Vec::new(),
            white,
            checker,
            samplers,
            wrap_samplers: HashMap::new(),
            layout: layout.clone(),
            gltf: GltfParts::default(),
        }
    }

    /// Takes the files in `changed` out, so the next [`GpuAssets::sync`]
    /// reads them again; [`GpuAssets::restore`] puts them back.
    pub fn forget(&mut self, changed: &[PathBuf]) -> Stale {
        let parts = self.gltf.forget(changed);
        let mut meshes = Vec::new();
        for path in changed {
            let key = MeshKey::File(path.clone());
            if let Some(m) = self.cache.meshes.remove(&key) {
                meshes.push((key, m));
            }
            self.cache.textures.remove(&TextureKey::File(path.clone()));
        }
        Stale { meshes, parts }
    }

    /// Puts back what [`GpuAssets::forget`] took, where nothing replaced it.
    pub fn restore(&mut self, stale: Stale) {
        for (key, m) in stale.meshes {
            self.cache.meshes.entry(key).or_insert(m);
        }
        self.gltf.restore(stale.parts);
    }

    /// Loads what `scene` names and the registry lacks, drops what it no
    /// longer names, and lays out the ids. A model that cannot be read is
    /// an error, or with `keep_going` a warning and not drawn.
    pub fn sync(
        &mut self,
        gpu: &Gpu,
        source: &dyn Source,
        scene: &Scene,
        keep_going: bool,
        warnings: &mut Warnings,
    ) -> Result<(), RenderError> {
        let mut mesh_keys = Vec::with_capacity(scene.meshes.len());
        for (i, file) in scene.meshes.iter().enumerate() {
            let key = MeshKey::File(file.path.clone());
            if !self.cache.meshes.contains_key(&key) && !self.gltf.has(&file.path) {
                let merged = cena_assets::model::is_skybox_model(scene, i);
                match cena_assets::load_model_from(source, &file.path, merged) {
                    Ok(cena_assets::LoadedModel::Mesh(mesh)) => {
                        // A six-texture skybox splits its model's strips into
                        // six blocks, one per face; the asset stage says
                        // when they do not split so.
                        for w in cena_assets::mesh_warnings(file, &mesh, merged) {
                            warnings.push(w);
                        }
                        let restart = gpu.caps.primitive_restart;
                        let gpu_mesh = GpuMesh::upload(
                            &gpu.device,
                            cena_assets::PreparedMesh::new(mesh),
                            &file.written,
                            restart,
                        );
                        self.cache.meshes.insert(key.clone(), gpu_mesh);
                    }
                    Ok(cena_assets::LoadedModel::Parts(model)) => {
                        let load = self.gltf.next_load();
                        let loaded = GltfLoad {
                            layout: &self.layout,
                            samplers: &self.samplers,
                            checker: &self.checker,
                            keep_going,
                            wrap_samplers: &mut self.wrap_samplers,
                            warnings,
                        }
                        .load(gpu, file, model, load, &mut self.cache)?;
                        self.gltf.insert(file.path.clone(), loaded);
                    }
                    Err(message) => {
                        if !keep_going {
                            return Err(RenderError::Model {
                                path: file.path.clone(),
                                span: file.span.clone(),
                                message,
                            });
                        }
                        warnings.push(RenderWarning::ModelNotDrawn {
                            path: file.path.clone(),
                            span: file.span.clone(),
                            message,
                        });
                        mesh_keys.push(None);
                        continue;
                    }
                }
            }
            mesh_keys.push(Some(key));
        }
        self.load_textures(gpu, source, scene, warnings);
        let mut texture_keys: Vec<TextureKey> = scene
            .textures
            .iter()
            .map(|f| TextureKey::File(f.path.clone()))
            .collect();
        self.gltf.layout(scene, &mut mesh_keys, &mut texture_keys);
        // Sets, so a scene of many distinct files keeps its cache in linear
        // time (a list search here made 20,000 files take 20 s).
        let keep_meshes: HashSet<&MeshKey> = mesh_keys.iter().flatten().collect();
        self.cache.meshes.retain(|k, _| keep_meshes.contains(k));
        let keep_textures: HashSet<&TextureKey> = texture_keys.iter().collect();
        self.cache.textures.retain(|k, _| keep_textures.contains(k));
        self.mesh_info = mesh_keys
            .iter()
            .map(|k| Some(self.cache.meshes.get(k.as_ref()?)?.bounds))
            .collect();
        self.mesh_lods = mesh_keys
            .iter()
            .map(|k| {
                k.as_ref()
                    .and_then(|k| self.cache.meshes.get(k))
                    .map_or(LodInfo::default(), |m| m.lod)
            })
            .collect();
        self.mesh_keys = mesh_keys;
        self.texture_keys = texture_keys;
        self.gltf.fill_bounds(&self.mesh_keys, &mut self.mesh_info);
        Ok(())
    }

    /// Decodes and uploads the scene's textures not yet in the cache
    /// (`texture_load.rs`).
    fn load_textures(
        &mut self,
        gpu: &Gpu,
        source: &dyn Source,
        scene: &Scene,
        warnings: &mut Warnings,
    ) {
        let load = TextureLoad {
            source,
            layout: &self.layout,
            samplers: &self.samplers,
            checker: &self.checker,
        };
        for w in load.load(gpu, scene, &mut self.cache.textures) {
            if w.print {
                warnings.push(w.message);
            } else {
                warnings.keep(w.message);
            }
        }
    }

    /// `input` with every instance of a glTF model with parts replaced by
    /// one instance per part (`out` holds them); `input` itself when the
    /// scene has none.
    pub fn expand<'a>(&self, input: &'a [Instance], out: &'a mut Vec<Instance>) -> &'a [Instance] {
        self.gltf.expand(input, out)
    }

    /// Per `MeshId`: its bounds (`None` where it failed to load).
    pub fn mesh_info(&self) -> &[Option<MeshBounds>] {
        &self.mesh_info
    }

    /// Per `MeshId`: its levels of detail.
    pub fn mesh_lods(&self) -> &[LodInfo] {
        &self.mesh_lods
    }

    /// The bounds of a mesh in its own coordinates; `None` if it failed to load.
    pub fn mesh_bounds(&self, mesh: MeshId) -> Option<MeshBounds> {
        self.mesh_info.get(mesh.0 as usize).copied().flatten()
    }

    /// A mesh on the GPU, to draw it (and build its wire or normal
    /// buffers on first use).
    pub fn mesh_mut(&mut self, mesh: MeshId) -> Option<&mut GpuMesh> {
        let key = self.mesh_keys.get(mesh.0 as usize)?.as_ref()?;
        self.cache.meshes.get_mut(key)
    }

    /// The bind group of a texture (white for none), sampled with the
    /// look's filter, or the full-size level alone when `mipmaps` is off.
    pub fn texture_bind_group(
        &self,
        texture: Option<TextureId>,
        mipmaps: bool,
        filter: TextureFilter,
    ) -> &wgpu::BindGroup {
        let t = texture
            .and_then(|t| self.texture_keys.get(t.0 as usize))
            .and_then(|k| self.cache.textures.get(k))
            .unwrap_or(&self.white);
        match (mipmaps, filter) {
            (false, _) | (true, TextureFilter::Linear) => &t.base_only,
            (true, TextureFilter::NearestMipmapLinear) => &t.nearest_mips,
            (true, TextureFilter::Trilinear) => &t.with_mips,
        }
    }
}

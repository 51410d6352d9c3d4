//! The scene renderer: loads a scene's meshes and textures once, then draws
//! frames of it into any texture view.

use std::path::PathBuf;

use cena_scene::{Instance, MeshId, Scene, TextureFilter, TextureId};
use glam::Vec3;
use tracing::warn;

use cena_assets::{MeshBounds, MeshKey, TextureKey};

use crate::assets::{self, AssetCache, GpuMesh, GpuTexture, LodInfo};
use crate::choose::Chooser;
use crate::error::RenderError;
use crate::frame::{Frame, FrameStats};
use crate::gpu::Gpu;
use crate::impostor::Impostors;
use crate::overlay::Overlay;
use crate::pipelines::Pipelines;
use crate::prepare::FramePrep;
use crate::targets::Targets;
use crate::uniforms::Uniforms;

/// How to treat missing files while loading.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LoadSettings {
    /// A missing or broken model becomes a warning (and is not drawn)
    /// instead of an error.
    pub keep_going: bool,
}

/// Where a frame goes: any texture view (a surface's or an offscreen one)
/// with its size and format. The renderer owns depth and MSAA targets.
#[derive(Debug, Clone, Copy)]
pub struct RenderTarget<'a> {
    pub view: &'a wgpu::TextureView,
    pub width: u32,
    pub height: u32,
    pub format: wgpu::TextureFormat,
    /// The texture behind `view`, where the caller has it: with
    /// `COPY_DST` usage, an unchanged sky is copied in instead of drawn
    /// again (`skybox.rs`).
    pub texture: Option<&'a wgpu::Texture>,
}

/// Draws one scene. Create it once per scene (or keep it across hot reloads
/// with [`SceneRenderer::reload`]); call [`SceneRenderer::render`] per frame.
pub struct SceneRenderer {
    pub(crate) pipelines: Pipelines,
    pub(crate) cache: AssetCache,
    /// Per `MeshId`: the cache key, or `None` where the model failed to load.
    pub(crate) mesh_paths: Vec<Option<MeshKey>>,
    /// Per `MeshId`: its bounds, so the per-instance loop never hashes a path.
    pub(crate) mesh_info: Vec<Option<MeshBounds>>,
    /// Per `MeshId`: its levels of detail (a single level for failed ones).
    pub(crate) mesh_lods: Vec<LodInfo>,
    /// Per `TextureId`: the cache key (a failed one maps to a checkerboard).
    pub(crate) texture_paths: Vec<TextureKey>,
    pub(crate) white: GpuTexture,
    pub(crate) checker: GpuTexture,
    pub(crate) samplers: assets::Samplers,
    /// Globals and lights, group 0 (`uniforms.rs`).
    pub(crate) uniforms: Uniforms,
    /// The overlay's instances and lines (`overlay.rs`).
    pub(crate) overlay: Overlay,
    pub(crate) targets: Option<Targets>,
    /// The last still camera's equirectangular sky (`skybox.rs`).
    pub(crate) sky_cache: crate::sky_cache::SkyCache,
    pub(crate) settings: LoadSettings,
    pub(crate) warnings: Vec<String>,
    // Per-frame scratch, kept to avoid allocating every frame.
    pub(crate) instances: Vec<Instance>,
    /// Culling, level choice, grouping, sorting and the instance upload
    /// (`prepare.rs`).
    pub(crate) prep: FramePrep,
    /// Sphere impostors (`impostor.rs`), the last level of generator spheres.
    pub(crate) impostors: Impostors,
    /// glTF models drawn as one mesh per material (`gltf_load.rs`).
    pub(crate) gltf: crate::gltf_parts::GltfParts,
}

impl SceneRenderer {
    /// Uploads every mesh and texture `scene` uses. `target_format` is the
    /// format frames will usually be drawn in (pipelines for it are ready
    /// first); other formats work too and are built on first use.
    pub fn new(
        gpu: &Gpu,
        scene: &Scene,
        target_format: wgpu::TextureFormat,
        settings: &LoadSettings,
    ) -> Result<Self, RenderError> {
        let device = &gpu.device;
        let (binding, max_lights) = Uniforms::binding_for(gpu);
        let pipelines = Pipelines::new(device, binding);
        let impostors = Impostors::new(gpu, &pipelines);
        let sampler = device.create_sampler(&assets::sampler_desc());
        let base_sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("cena repeat sampler, base level only"),
            lod_max_clamp: 0.0,
            ..assets::sampler_desc()
        });
        let layout = &pipelines.texture_layout;
        let white_img = image::RgbaImage::from_pixel(1, 1, image::Rgba([255; 4]));
        let samplers = assets::Samplers {
            mip: sampler,
            base: base_sampler,
            nearest_mip: device.create_sampler(&assets::nearest_mip_desc()),
        };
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
        let uniforms = Uniforms::new(device, &pipelines, max_lights);
        let mut renderer = Self {
            overlay: Overlay::new(device),
            pipelines,
            cache: AssetCache::default(),
            mesh_paths: Vec::new(),
            mesh_info: Vec::new(),
            mesh_lods: Vec::new(),
            texture_paths: Vec::new(),
            white,
            checker,
            samplers,
            uniforms,
            targets: None,
            sky_cache: Default::default(),
            settings: *settings,
            warnings: Vec::new(),
            instances: Vec::new(),
            prep: FramePrep::new(device),
            impostors,
            gltf: Default::default(),
        };
        renderer.sync(gpu, scene)?;
        renderer.warm_up(gpu, target_format, scene.lights.len());
        Ok(renderer)
    }

    /// Takes a new version of the scene (hot reload): files in `changed` are
    /// read again, files the scene newly names are loaded, and everything
    /// else is reused. On error the renderer still holds the old assets.
    pub fn reload(
        &mut self,
        gpu: &Gpu,
        scene: &Scene,
        changed: &[PathBuf],
    ) -> Result<(), RenderError> {
        // A changed sky image keeps its `TextureId`: the kept sky is stale.
        self.sky_cache = Default::default();
        let mut removed_meshes = Vec::new();
        let stale_parts = self.gltf.forget(changed);
        for path in changed {
            let key = MeshKey::File(path.clone());
            if let Some(m) = self.cache.meshes.remove(&key) {
                removed_meshes.push((key, m));
            }
            self.cache.textures.remove(&TextureKey::File(path.clone()));
        }
        match self.sync(gpu, scene) {
            Ok(()) => Ok(()),
            Err(e) => {
                for (key, m) in removed_meshes {
                    self.cache.meshes.entry(key).or_insert(m);
                }
                self.gltf.restore(stale_parts);
                Err(e)
            }
        }
    }

    /// Loads what `scene` names and the cache lacks, drops what it no longer names.
    fn sync(&mut self, gpu: &Gpu, scene: &Scene) -> Result<(), RenderError> {
        self.warnings.clear();
        let mut mesh_paths = Vec::with_capacity(scene.meshes.len());
        for (i, file) in scene.meshes.iter().enumerate() {
            let key = MeshKey::File(file.path.clone());
            if !self.cache.meshes.contains_key(&key) && !self.gltf.has(&file.path) {
                let merged = cena_assets::model::is_skybox_model(scene, i);
                match cena_assets::load_model(&file.path, merged) {
                    Ok(cena_assets::LoadedModel::Mesh(mesh)) => {
                        // A six-texture skybox splits its model's strips into
                        // six blocks, one per face; the asset stage says
                        // when they do not split so.
                        for w in cena_assets::mesh_warnings(file, &mesh, merged) {
                            self.warn(w.to_string());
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
                        self.add_parts(gpu, file, model)?;
                    }
                    Err(message) => {
                        let err = RenderError::Model {
                            path: file.path.clone(),
                            span: file.span.clone(),
                            message,
                        };
                        if !self.settings.keep_going {
                            return Err(err);
                        }
                        self.warn(format!("{err}; not drawn (--keep-going)"));
                        mesh_paths.push(None);
                        continue;
                    }
                }
            }
            mesh_paths.push(Some(key));
        }
        self.load_textures(gpu, scene);
        let mut texture_paths: Vec<TextureKey> = scene
            .textures
            .iter()
            .map(|f| TextureKey::File(f.path.clone()))
            .collect();
        self.gltf.layout(scene, &mut mesh_paths, &mut texture_paths);
        // Sets, so a scene of many distinct files keeps its cache in linear
        // time (a list search here made 20,000 files take 20 s).
        let keep_meshes: std::collections::HashSet<&MeshKey> =
            mesh_paths.iter().flatten().collect();
        self.cache.meshes.retain(|p, _| keep_meshes.contains(p));
        let keep_textures: std::collections::HashSet<&TextureKey> = texture_paths.iter().collect();
        self.cache.textures.retain(|p, _| keep_textures.contains(p));
        self.mesh_info = mesh_paths
            .iter()
            .map(|p| Some(self.cache.meshes.get(p.as_ref()?)?.bounds))
            .collect();
        self.mesh_lods = mesh_paths
            .iter()
            .map(|p| {
                p.as_ref()
                    .and_then(|p| self.cache.meshes.get(p))
                    .map_or(LodInfo::default(), |m| m.lod)
            })
            .collect();
        self.mesh_paths = mesh_paths;
        self.texture_paths = texture_paths;
        self.gltf.fill_bounds(&self.mesh_paths, &mut self.mesh_info);
        self.prep.clear();
        Ok(())
    }

    /// Culls, picks levels, groups and uploads `instances` for a frame
    /// `height` pixels tall, without encoding or submitting anything: what
    /// [`SceneRenderer::render_instances`] does before drawing, public so a
    /// benchmark can time the CPU side alone.
    pub fn prepare_frame(
        &mut self,
        gpu: &Gpu,
        scene: &Scene,
        instances: &[Instance],
        frame: &Frame<'_>,
        height: u32,
    ) -> FrameStats {
        let start = std::time::Instant::now();
        let mut parts_scratch = std::mem::take(&mut self.gltf.scratch);
        let instances = self.gltf.expand(scene, instances, &mut parts_scratch);
        let lights = frame.lights.unwrap_or(&scene.lights);
        let far = crate::impostor_far::FarLights::of(lights, frame.options.lighting)
            .filter(|_| frame.options.tuning.far_lighting);
        let chooser = Chooser::new(frame, height, far, &self.mesh_info, &self.mesh_lods);
        let mut stats = self.prep.group(&chooser, instances);
        let total = self.prep.arrange(frame.options.tuning.sort);
        self.prep.upload(gpu, &self.mesh_lods, instances, total);
        self.gltf.scratch = parts_scratch;
        stats.lights = self
            .uniforms
            .write_lights(gpu, &self.pipelines, scene, frame);
        self.uniforms.write_globals(gpu, frame, stats.lights);
        let sky = self.skybox_matrix(scene, frame);
        self.overlay.write(gpu, scene, frame, sky);
        stats.cpu_prepare = start.elapsed();
        stats
    }

    /// Decodes and uploads the scene's textures not yet in the cache
    /// (`texture_load.rs`).
    fn load_textures(&mut self, gpu: &Gpu, scene: &Scene) {
        let load = crate::texture_load::TextureLoad {
            layout: &self.pipelines.texture_layout,
            samplers: &self.samplers,
            checker: &self.checker,
        };
        for w in load.load(gpu, scene, &mut self.cache.textures) {
            if w.print {
                warn!("{}", w.message);
            }
            self.warnings.push(w.message);
        }
    }

    pub(crate) fn warn(&mut self, message: String) {
        warn!("{message}");
        self.warnings.push(message);
    }

    /// Builds the pipelines the first frame will need, so it is not slow.
    fn warm_up(&mut self, gpu: &Gpu, format: wgpu::TextureFormat, lights: usize) {
        use crate::pipelines::{PipelineKind, TargetKey};
        let lights =
            crate::pipelines::light_count_key(lights.min(self.uniforms.max_lights()) as u32);
        let target = TargetKey {
            format,
            samples: 1,
            backface: true,
            lights,
        };
        for strip in [true, false] {
            self.pipelines
                .get(&gpu.device, PipelineKind::Gouraud { strip }, target);
        }
    }

    /// What loading recovered from (missing textures, skipped models), for
    /// the viewer to show; each message names the file.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The bounds of a mesh in its own coordinates; `None` if it failed to load.
    pub fn mesh_bounds(&self, mesh: MeshId) -> Option<MeshBounds> {
        self.mesh_info.get(mesh.0 as usize).copied().flatten()
    }

    /// An instance's bounding sphere in world space (centre, radius), for
    /// culling, picking and the follow camera.
    pub fn world_sphere(&self, instance: &Instance) -> Option<(Vec3, f32)> {
        let b = self.mesh_bounds(instance.mesh)?;
        Some(crate::cull::world_sphere(
            &instance.world,
            b.center,
            b.radius,
        ))
    }

    /// The instances of the last frame [`SceneRenderer::render`] drew, culled
    /// or not, in the scene's document order.
    pub fn instances(&self) -> &[Instance] {
        &self.instances
    }

    /// How many lights reach the shader at most on this adapter.
    pub fn max_lights(&self) -> usize {
        self.uniforms.max_lights()
    }

    pub(crate) fn mesh_mut(&mut self, mesh: MeshId) -> Option<&mut GpuMesh> {
        let path = self.mesh_paths.get(mesh.0 as usize)?.as_ref()?;
        self.cache.meshes.get_mut(path)
    }

    /// The bind group of a texture (white for none), sampled with the
    /// look's filter, or the full-size level alone when `mipmaps` is off.
    pub(crate) fn texture_bind_group(
        &self,
        texture: Option<TextureId>,
        mipmaps: bool,
        filter: TextureFilter,
    ) -> &wgpu::BindGroup {
        let t = texture
            .and_then(|t| self.texture_paths.get(t.0 as usize))
            .and_then(|p| self.cache.textures.get(p))
            .unwrap_or(&self.white);
        match (mipmaps, filter) {
            (false, _) | (true, TextureFilter::Linear) => &t.base_only,
            (true, TextureFilter::NearestMipmapLinear) => &t.nearest_mips,
            (true, TextureFilter::Trilinear) => &t.with_mips,
        }
    }
}

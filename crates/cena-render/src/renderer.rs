//! The scene renderer: loads a scene's meshes and textures once, then draws
//! frames of it into any texture view.
//!
//! `SceneRenderer` is made of components, each a struct with private
//! fields in its own file, which the methods here call: the GPU registry
//! of meshes and textures (`registry.rs`), the pipelines (`pipelines.rs`),
//! the globals and lights (`uniforms.rs`), the frame's groups and instance
//! upload (`prepare.rs`), the impostor pipelines (`impostor.rs`), the
//! overlay (`overlay.rs`), the sky and its cache (`skybox.rs`) and the
//! draw pass with its depth and MSAA targets (`draw.rs`). No other file
//! adds methods to `SceneRenderer`.

use std::path::PathBuf;
use std::sync::Arc;

use cena_scene::model::SceneId;
use cena_scene::{Instance, MeshId, Scene};
use cena_source::{Disk, Source};
use glam::Vec3;

use cena_assets::MeshBounds;

use crate::choose::Chooser;
use crate::draw::{DrawPass, FrameDraw};
use crate::error::RenderError;
use crate::frame::{Frame, FrameStats};
use crate::gpu::Gpu;
use crate::impostor::Impostors;
use crate::overlay::Overlay;
use crate::pipelines::Pipelines;
use crate::prepare::FramePrep;
use crate::registry::GpuAssets;
use crate::skybox::SkyRenderer;
use crate::targets::RenderTarget;
use crate::uniforms::Uniforms;
use crate::warnings::Warnings;

/// How to treat missing files while loading.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LoadSettings {
    /// A missing or broken model becomes a warning (and is not drawn)
    /// instead of an error.
    pub keep_going: bool,
}

/// Draws one scene. Create it once per scene (or keep it across hot reloads
/// with [`SceneRenderer::reload`]); call [`SceneRenderer::render`] per frame.
pub struct SceneRenderer {
    pipelines: Pipelines,
    /// Meshes and textures on the GPU, by `MeshId` and `TextureId`.
    assets: GpuAssets,
    /// Globals and lights, group 0.
    uniforms: Uniforms,
    /// The overlay's instances and lines.
    overlay: Overlay,
    /// The sky and the last still camera's sky.
    sky: SkyRenderer,
    /// The render pass and its depth and MSAA targets.
    pass: DrawPass,
    settings: LoadSettings,
    /// Where model and texture files are read: the disk, unless built
    /// with [`SceneRenderer::new_from`].
    source: Arc<dyn Source>,
    /// The scene the registry's ids are for, and its file.
    scene: (SceneId, PathBuf),
    warnings: Warnings,
    /// The last frame's instances, kept to avoid allocating every frame.
    instances: Vec<Instance>,
    /// The last frame's instances with glTF parts expanded.
    expanded: Vec<Instance>,
    /// Culling, level choice, grouping, sorting and the instance upload.
    prep: FramePrep,
    /// Sphere impostors, the last level of generator spheres.
    impostors: Impostors,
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
        Self::new_from(gpu, scene, target_format, settings, Arc::new(Disk))
    }

    /// [`SceneRenderer::new`] with the scene's model and texture files (a
    /// `.gltf`'s buffers and images included) read from `source` (files
    /// held in memory, edits over the disk, ...) instead of the disk; hot
    /// reloads read there too, until [`SceneRenderer::reload_from`] names
    /// another.
    pub fn new_from(
        gpu: &Gpu,
        scene: &Scene,
        target_format: wgpu::TextureFormat,
        settings: &LoadSettings,
        source: Arc<dyn Source>,
    ) -> Result<Self, RenderError> {
        let device = &gpu.device;
        let (binding, max_lights) = Uniforms::binding_for(gpu);
        let pipelines = Pipelines::new(device, binding);
        let impostors = Impostors::new(gpu, &pipelines);
        let assets = GpuAssets::new(gpu, &pipelines.texture_layout);
        let uniforms = Uniforms::new(device, &pipelines, max_lights);
        let mut renderer = Self {
            overlay: Overlay::new(device),
            pipelines,
            assets,
            uniforms,
            sky: SkyRenderer::default(),
            pass: DrawPass::default(),
            settings: *settings,
            source,
            scene: (scene.id, scene.source.clone()),
            warnings: Warnings::default(),
            instances: Vec::new(),
            expanded: Vec::new(),
            prep: FramePrep::new(device),
            impostors,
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
        self.reload_from(gpu, scene, changed, self.source.clone())
    }

    /// [`SceneRenderer::reload`] with files read from `source` from now on
    /// (say, the viewer's unsaved edits over the disk); the files in
    /// `changed` are those whose bytes differ there. On error the renderer
    /// keeps its old assets and its old source.
    pub fn reload_from(
        &mut self,
        gpu: &Gpu,
        scene: &Scene,
        changed: &[PathBuf],
        source: Arc<dyn Source>,
    ) -> Result<(), RenderError> {
        let previous = std::mem::replace(&mut self.source, source);
        // A changed sky image keeps its `TextureId`: the kept sky is stale.
        self.sky.clear();
        let stale = self.assets.forget(changed);
        match self.sync(gpu, scene) {
            Ok(()) => {
                self.scene = (scene.id, scene.source.clone());
                Ok(())
            }
            Err(e) => {
                self.assets.restore(stale);
                self.source = previous;
                Err(e)
            }
        }
    }

    /// Loads what `scene` names and the registry lacks, drops what it no longer names.
    fn sync(&mut self, gpu: &Gpu, scene: &Scene) -> Result<(), RenderError> {
        self.warnings.clear();
        let keep_going = self.settings.keep_going;
        self.assets.sync(
            gpu,
            self.source.as_ref(),
            scene,
            keep_going,
            &mut self.warnings,
        )?;
        self.prep.clear();
        Ok(())
    }

    /// `scene` is the one this renderer's meshes and textures are for, or
    /// [`RenderError::OtherScene`].
    fn check_scene(&self, scene: &Scene) -> Result<(), RenderError> {
        if scene.id == self.scene.0 {
            return Ok(());
        }
        Err(RenderError::OtherScene {
            source_file: scene.source.clone(),
            built_for: self.scene.1.clone(),
        })
    }

    /// Draws `scene` at `frame.time` into `target`: evaluates the scene
    /// graph, culls, and draws one call per mesh+texture group. `scene`
    /// must be the one the renderer was built for or last reloaded with
    /// ([`RenderError::OtherScene`]).
    pub fn render(
        &mut self,
        gpu: &Gpu,
        target: &RenderTarget<'_>,
        scene: &Scene,
        frame: &Frame<'_>,
    ) -> Result<FrameStats, RenderError> {
        self.check_scene(scene)?;
        let mut instances = std::mem::take(&mut self.instances);
        scene.world_transforms_into(frame.time, &mut instances);
        let stats = self.render_instances(gpu, target, scene, &instances, frame);
        self.instances = instances;
        stats
    }

    /// Like [`SceneRenderer::render`] with instances the caller evaluated
    /// (the viewer's follow camera, benchmarks of the GPU side alone).
    pub fn render_instances(
        &mut self,
        gpu: &Gpu,
        target: &RenderTarget<'_>,
        scene: &Scene,
        instances: &[Instance],
        frame: &Frame<'_>,
    ) -> Result<FrameStats, RenderError> {
        let mut stats = self.prepare_frame(gpu, scene, instances, frame, target.height)?;
        let prepared = web_time::Instant::now();
        let cx = FrameDraw {
            gpu,
            pipelines: &mut self.pipelines,
            assets: &mut self.assets,
            prep: &self.prep,
            uniforms: &self.uniforms,
            overlay: &self.overlay,
            impostors: &self.impostors,
            sky: &mut self.sky,
        };
        self.pass.encode(cx, target, scene, frame, &mut stats);
        stats.cpu_encode = prepared.elapsed();
        Ok(stats)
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
    ) -> Result<FrameStats, RenderError> {
        self.check_scene(scene)?;
        let start = web_time::Instant::now();
        let instances = self.assets.expand(instances, &mut self.expanded);
        let lights = frame.lights.unwrap_or(&scene.lights);
        let far = crate::impostor_far::FarLights::of(lights, frame.options.lighting)
            .filter(|_| frame.options.tuning.far_lighting);
        let (info, lods) = (self.assets.mesh_info(), self.assets.mesh_lods());
        let chooser = Chooser::new(frame, height, far, info, lods);
        let mut stats = self.prep.group(&chooser, instances);
        let total = self.prep.arrange(frame.options.tuning.sort);
        self.prep.upload(gpu, lods, instances, total);
        stats.lights = self
            .uniforms
            .write_lights(gpu, &self.pipelines, scene, frame);
        self.uniforms.write_globals(gpu, frame, stats.lights);
        let sky = crate::skybox::skybox_matrix(&self.assets, scene, frame);
        self.overlay.write(gpu, scene, frame, sky);
        stats.cpu_prepare = start.elapsed();
        Ok(stats)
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
    pub fn warnings(&self) -> &[crate::RenderWarning] {
        self.warnings.all()
    }

    /// The bounds of a mesh in its own coordinates; `None` if it failed to load.
    pub fn mesh_bounds(&self, mesh: MeshId) -> Option<MeshBounds> {
        self.assets.mesh_bounds(mesh)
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
}

//! Sphere impostors: the coarsest level of detail of a generator sphere.
//!
//! A sphere a few pixels across still costs every one of its triangles on a
//! software rasteriser, and lavapipe's single vertex thread is where the
//! 4,096-sphere grid spent its frame. A generator sphere is known exactly
//! (`lod::generator_sphere`), so once it is small it is drawn as one
//! triangle facing the camera whose fragments intersect their eye ray with
//! the true sphere (`shaders/impostor.wgsl`): exact silhouette, depth,
//! normal and equirectangular texture coordinates, lit per pixel.
//!
//! The impostor is the true sphere, so its distance from the mesh is the
//! mesh's own chord error: it is chosen only where that error is under
//! [`cena_assets::lod::LOD_TOLERANCE_PX`] on screen, for a uniformly scaled,
//! unsheared instance seen from well outside it, without MSAA (a discarded
//! fragment has no partial coverage) and never in wireframe.

use glam::Mat4;

use crate::gpu::Gpu;
use crate::gpu_types::InstanceRaw;
use crate::pipelines::{
    CacheKey, Family, PipelineCache, Pipelines, TargetKey, color_target, depth_state, multisample,
};
use crate::shaders::{self, LightBinding};

/// The level number of impostors in draw groups, after the mesh levels.
pub(crate) const LEVEL: usize = cena_assets::lod::MAX_LEVELS;

/// The level number of impostors lit from afar (`FarLights`).
pub(crate) const FAR_LEVEL: usize = LEVEL + 1;

/// Level slots per mesh in the grouping tables: the mesh levels and the
/// two kinds of impostor.
pub(crate) const LEVEL_SLOTS: usize = FAR_LEVEL + 1;

/// Whether draw-group level `level` is an impostor, and lit from afar.
pub(crate) fn impostor_level(level: usize) -> Option<bool> {
    match level {
        LEVEL => Some(false),
        FAR_LEVEL => Some(true),
        _ => None,
    }
}

/// Impostors per draw call. Mesa's draw module (lavapipe, llvmpipe) runs a
/// non-indexed draw through its primitive pipeline in runs of up to 4,096
/// vertices and, each time its small vertex buffer fills (every few
/// triangles), resets the id of every vertex of the run: a cost quadratic
/// in the run's length that was a third of the 4,096-sphere grid's frame
/// as one draw. Draws of 1,536 vertices measured fastest there: 256
/// impostors as quads, 512 as triangles (128 and 1,024 were slower or no
/// faster); a draw call costs little more.
pub(crate) const PER_DRAW: u32 = 512;

/// Vertices per impostor: one triangle round the sphere's outline.
pub(crate) const CORNERS: u32 = 3;

/// Triangles an impostor counts for in the frame statistics.
pub(crate) const TRIANGLES: u32 = 1;

/// How an impostor-capable mesh is drawn as one: the generator sphere's
/// radius and the mesh's own chord error over that radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SphereShape {
    pub radius: f32,
    pub error: f32,
}

impl SphereShape {
    /// From `lod::generator_sphere`'s `(radius, slices, stacks)`.
    pub fn of((radius, slices, stacks): (f32, u32, u32)) -> Self {
        Self {
            radius,
            error: cena_assets::lod::sphere_mesh_error(slices, stacks),
        }
    }
}

/// The shape of `mesh` when it is a generator sphere.
#[cfg(test)]
fn sphere_shape(mesh: &cena_mesh::Mesh) -> Option<SphereShape> {
    cena_assets::lod::generator_sphere(mesh).map(SphereShape::of)
}

/// Whether `world` scales all three axes alike and keeps them at right
/// angles (a rotation, a uniform scale and a translation), so a sphere stays
/// a sphere. Mirrored frames qualify: a sphere has no handedness.
pub(crate) fn is_similarity(world: &Mat4) -> bool {
    let (x, y, z) = (
        world.x_axis.truncate(),
        world.y_axis.truncate(),
        world.z_axis.truncate(),
    );
    let (xx, yy, zz) = (x.length_squared(), y.length_squared(), z.length_squared());
    let tol = 1e-4 * xx;
    xx > 0.0
        && xx.is_finite()
        && (xx - yy).abs() <= tol
        && (xx - zz).abs() <= tol
        && x.dot(y).abs() <= tol
        && x.dot(z).abs() <= tol
        && y.dot(z).abs() <= tol
        && world.row(3) == glam::Vec4::W
}

/// The largest on-screen radius, in pixels, drawn as an impostor under
/// Gouraud lighting. An impostor is lit per pixel; a Gouraud mesh (the
/// course's look) interpolates its vertices' colours, which shows on a large
/// sphere as a softer, faceted highlight. Up to this size the two agree
/// within the level-of-detail tolerance (tests/impostor.rs); above it the
/// mesh is kept. Phong and unlit frames have no such difference.
pub(crate) const MAX_RADIUS_PX: f32 = 8.0;

/// Whether an instance whose bounding sphere has `radius_px` on screen and
/// sits `depth` in front of the eye (world radius `radius`, near plane
/// `near`) is drawn as an impostor of `shape`; `gouraud` when the frame is
/// lit per vertex.
pub(crate) fn chosen(
    shape: SphereShape,
    radius_px: f32,
    depth: f32,
    (radius, near): (f32, f32),
    gouraud: bool,
) -> bool {
    (radius_px <= MAX_RADIUS_PX || !gouraud)
        && shape.error * radius_px <= cena_assets::lod::LOD_TOLERANCE_PX
        && depth - radius > near.max(0.0) * 1.001
        && depth > 2.0 * radius
}

/// `raw` with the impostor's object-space radius where the shader reads it.
pub(crate) fn tag(mut raw: InstanceRaw, shape: SphereShape) -> InstanceRaw {
    raw.diffuse[3] = shape.radius;
    raw
}

/// The impostor pipelines: instanced (any adapter) and pulled (the instance
/// read from a storage buffer by vertex index, where the vertex stage can).
pub(crate) struct Impostors {
    instanced_module: wgpu::ShaderModule,
    instanced_layout: wgpu::PipelineLayout,
    pulled: Option<Pulled>,
}

/// Which impostor shader a group needs (kept with the cache's key type).
pub(crate) use crate::pipelines::ImpostorVariant as Variant;

/// The (pulled vertex, instanced vertex, fragment) entry points of the
/// impostor shader variant `name`.
pub(crate) fn entry_points(name: &str) -> (String, String, String) {
    (
        format!("vs_{name}_pulled"),
        format!("vs_{name}"),
        format!("fs_{name}"),
    )
}

struct Pulled {
    module: wgpu::ShaderModule,
    layout: wgpu::PipelineLayout,
    group_layout: wgpu::BindGroupLayout,
    max_binding: u64,
}

impl Impostors {
    pub fn new(gpu: &Gpu, pipelines: &Pipelines) -> Self {
        let device = &gpu.device;
        let lights = pipelines.light_binding;
        let instanced_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("cena impostor shader"),
            source: wgpu::ShaderSource::Wgsl(shaders::impostor_source(lights, false).into()),
        });
        let instanced_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("cena impostor layout"),
            bind_group_layouts: &[
                Some(&pipelines.globals_layout),
                Some(&pipelines.texture_layout),
            ],
            immediate_size: 0,
        });
        let pulled = Self::can_pull(gpu, lights).then(|| Pulled::new(device, pipelines));
        Self {
            instanced_module,
            instanced_layout,
            pulled,
        }
    }

    /// Storage buffers readable in the vertex stage: the lights (when they
    /// are a storage array) plus the instances.
    fn can_pull(gpu: &Gpu, lights: LightBinding) -> bool {
        let needed = if lights == LightBinding::Storage {
            2
        } else {
            1
        };
        gpu.caps.storage_in_vertex
            && gpu.device.limits().max_storage_buffers_per_shader_stage >= needed
    }

    /// Whether a draw over `instances` can read it as storage.
    pub fn pulls(&self, instances: &wgpu::Buffer) -> bool {
        self.pulled
            .as_ref()
            .is_some_and(|p| instances.size() <= p.max_binding)
    }

    /// The pipeline for the frame's `target`, pulled or instanced, of
    /// shader `variant`, from the renderer's one `cache`. Impostors cull
    /// nothing (the triangle faces the camera), so the target's culling is
    /// left out of the key.
    pub fn get(
        &self,
        device: &wgpu::Device,
        cache: &mut PipelineCache,
        target: TargetKey,
        pulled: bool,
        variant: Variant,
    ) -> wgpu::RenderPipeline {
        let key = TargetKey {
            backface: false,
            ..target
        };
        let pulled = pulled && self.pulled.is_some();
        let cache_key = CacheKey {
            family: Family::Impostor { pulled, variant },
            target: key,
        };
        cache.get_or_build(cache_key, |_| self.build(device, (key, pulled, variant)))
    }

    fn build(
        &self,
        device: &wgpu::Device,
        (key, pulled, variant): (TargetKey, bool, Variant),
    ) -> wgpu::RenderPipeline {
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        let constants = [
            ("IMPOSTOR_SPECULAR", flag(variant.specular)),
            crate::pipelines::light_constant(&key),
        ];
        let name = match (variant.far, variant.textured) {
            (true, textured) => crate::impostor_far::variant_name(textured, variant.lights),
            (false, true) => "impostor",
            (false, false) => "impostor_plain",
        };
        let (vs_pulled, vs_instanced, fs) = entry_points(name);
        let options = wgpu::PipelineCompilationOptions {
            constants: &constants,
            ..Default::default()
        };
        let instance_layout = [Some(InstanceRaw::layout())];
        let (module, layout, vs, buffers): (_, _, _, &[Option<wgpu::VertexBufferLayout>]) =
            match (&self.pulled, pulled) {
                (Some(p), true) => (&p.module, &p.layout, vs_pulled.as_str(), &[]),
                _ => (
                    &self.instanced_module,
                    &self.instanced_layout,
                    vs_instanced.as_str(),
                    &instance_layout,
                ),
            };
        let targets = [Some(color_target(key.format))];
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("cena impostor"),
            layout: Some(layout),
            vertex: wgpu::VertexState {
                module,
                entry_point: Some(vs),
                compilation_options: options.clone(),
                buffers,
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                cull_mode: None,
                ..Default::default()
            },
            depth_stencil: Some(depth_state(true)),
            multisample: multisample(key.samples),
            fragment: Some(wgpu::FragmentState {
                module,
                entry_point: Some(fs.as_str()),
                compilation_options: options,
                targets: &targets,
            }),
            multiview_mask: None,
            cache: None,
        })
    }

    /// Group 2 of a pulled draw: the frame's instance buffer.
    pub fn bind_group(
        &self,
        device: &wgpu::Device,
        instances: &wgpu::Buffer,
    ) -> Option<wgpu::BindGroup> {
        let p = self.pulled.as_ref()?;
        Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("cena impostor instances"),
            layout: &p.group_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: instances.as_entire_binding(),
            }],
        }))
    }
}

impl Pulled {
    fn new(device: &wgpu::Device, pipelines: &Pipelines) -> Self {
        let group_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("cena impostor instances"),
            entries: &[crate::pipelines::vertex_storage_entry(0)],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("cena pulled impostor layout"),
            bind_group_layouts: &[
                Some(&pipelines.globals_layout),
                Some(&pipelines.texture_layout),
                Some(&group_layout),
            ],
            immediate_size: 0,
        });
        let src = shaders::impostor_source(pipelines.light_binding, true);
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("cena pulled impostor shader"),
            source: wgpu::ShaderSource::Wgsl(src.into()),
        });
        Self {
            module,
            layout,
            group_layout,
            max_binding: device.limits().max_storage_buffer_binding_size,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Quat, Vec3};

    /// Impostor pipelines go into the renderer's one cache: built once per
    /// key and found there again (this held for the removed vertex-pulling
    /// pipelines too).
    #[test]
    fn impostor_pipelines_are_built_once_into_the_one_cache() {
        let gpu = Gpu::noop().expect("noop backend (wgpu feature `noop`)");
        let pipelines = Pipelines::new(&gpu.device, LightBinding::Storage);
        let impostors = Impostors::new(&gpu, &pipelines);
        let mut cache = PipelineCache::default();
        let key = TargetKey {
            format: wgpu::TextureFormat::Rgba8Unorm,
            samples: 1,
            backface: true,
            lights: 1,
        };
        let variant = Variant {
            textured: false,
            far: false,
            specular: false,
            lights: 0,
        };
        impostors.get(&gpu.device, &mut cache, key, false, variant);
        assert_eq!(cache.len(), 1);
        impostors.get(&gpu.device, &mut cache, key, false, variant);
        assert_eq!(cache.len(), 1);
    }

    #[test]
    fn rotations_uniform_scales_and_mirrors_are_similarities() {
        let m = Mat4::from_scale_rotation_translation(
            Vec3::splat(2.5),
            Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0).normalize(), 0.7),
            Vec3::new(4.0, -1.0, 9.0),
        );
        assert!(is_similarity(&m));
        assert!(is_similarity(&Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0))));
        assert!(!is_similarity(&Mat4::from_scale(Vec3::new(1.0, 2.0, 1.0))));
        assert!(!is_similarity(&Mat4::from_scale(Vec3::ZERO)));
        let shear = Mat4::from_cols_array(&[
            1.0, 0.0, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ]);
        assert!(!is_similarity(&shear));
        assert!(!is_similarity(&Mat4::from_scale(Vec3::splat(f32::NAN))));
    }

    #[test]
    fn impostors_are_chosen_only_when_small_and_seen_from_outside() {
        let s = SphereShape {
            radius: 1.0,
            error: 0.076,
        };
        assert!(chosen(s, 3.0, 100.0, (1.0, 1.0), true));
        // 0.076 × 7 px = 0.53 px: the mesh's facets would show.
        assert!(!chosen(s, 7.0, 100.0, (1.0, 1.0), false));
        // A fine mesh keeps its Gouraud look once the sphere is large.
        let fine = SphereShape {
            radius: 1.0,
            error: 0.001,
        };
        assert!(chosen(fine, MAX_RADIUS_PX, 100.0, (1.0, 1.0), true));
        assert!(!chosen(fine, MAX_RADIUS_PX + 1.0, 100.0, (1.0, 1.0), true));
        assert!(chosen(fine, 100.0, 1000.0, (1.0, 1.0), false));
        // Too near: the eye inside or at the sphere, or it crosses the near plane.
        assert!(!chosen(s, 3.0, 1.5, (1.0, 0.1), false));
        assert!(!chosen(s, 3.0, 2.5, (1.0, 2.0), false));
    }

    #[test]
    fn only_generator_spheres_have_an_impostor() {
        let sphere = cena_mesh::primitives::sphere(2.0, 8, 8);
        let shape = sphere_shape(&sphere).expect("a generator sphere");
        assert!((shape.radius - 2.0).abs() < 1e-5);
        assert!((shape.error - (1.0 - (std::f32::consts::PI / 8.0).cos())).abs() < 1e-6);
        assert!(sphere_shape(&cena_mesh::primitives::torus(1.0, 0.3, 20, 10)).is_none());
    }
}

//! Vertex pulling: a group of many instances of a small mesh drawn without
//! instancing, as indexed draws over a merged index buffer (one copy of the
//! mesh's indices per instance, offset by the instance's vertices).
//!
//! Why: lavapipe (Mesa's CPU Vulkan) runs its whole vertex pipeline once
//! per instance of an instanced draw, so thousands of small instances pay a
//! set-up cost each. The vertex shader (`shaders/pull.wgsl`) finds its
//! instance and vertex from the vertex index and reads both from storage
//! buffers, then lights them with the instanced path's own functions, so the
//! picture is the same. Measured on the 4,096-sphere grid it is only at par
//! with instancing (docs/performance.md), so it is off by default.

use std::collections::HashMap;

use cena_mesh::Mesh;
use wgpu::util::DeviceExt;

use crate::gpu::Gpu;
use crate::pipelines::{
    CacheKey, Family, PipelineCache, PipelineKey, Pipelines, color_target, depth_state, multisample,
};
use crate::shaders::{self, LightBinding};

/// Meshes (levels) of at most this many triangle-list indices are pulled;
/// bigger ones gain little, as their cost is already in their triangles.
pub const MAX_CORNERS: usize = 384;

/// Instances per pulled draw: the merged index buffer holds this many
/// copies of a level's indices (at most 256 × 384 × 4 bytes = 384 KiB), and
/// longer groups take one draw per chunk.
pub const CHUNK: u32 = 256;

/// Groups of fewer instances keep the instanced draw, whose per-instance
/// cost is then small next to the rest of the frame.
pub const MIN_INSTANCES: u32 = 64;

/// `mesh` as vertex pulling reads it, or `None` when it is empty or its
/// triangle list is over [`MAX_CORNERS`] indices.
pub(crate) fn pulled_mesh(device: &wgpu::Device, mesh: &Mesh) -> Option<PulledMesh> {
    if mesh.triangle_count() * 3 > MAX_CORNERS || mesh.vertices.is_empty() {
        return None;
    }
    let indices: Vec<u32> = mesh.triangles().iter().flatten().copied().collect();
    if indices.is_empty() {
        return None;
    }
    Some(PulledMesh {
        vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("cena pulled vertices"),
            contents: bytemuck::cast_slice(&mesh.vertices),
            usage: wgpu::BufferUsages::STORAGE,
        }),
        indices: std::sync::Arc::new(indices),
    })
}

/// A small mesh level as vertex pulling reads it: its vertices in a
/// storage buffer, and its triangle-list indices (winding as the instanced
/// path draws them) to build the merged index buffer from.
#[derive(Clone)]
pub(crate) struct PulledMesh {
    pub vertices: wgpu::Buffer,
    pub indices: std::sync::Arc<Vec<u32>>,
}

impl PulledMesh {
    pub fn vertex_count(&self) -> u32 {
        (self.vertices.size() / std::mem::size_of::<cena_mesh::Vertex>() as u64) as u32
    }
}

/// The pulling pipelines and their bind group layout (group 2: instances,
/// vertices). Made only where the vertex stage can read enough storage
/// buffers; see [`Pulling::supported`].
pub(crate) struct Pulling {
    pub layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    module: wgpu::ShaderModule,
    /// Largest instance buffer that can be bound whole as storage.
    pub max_binding: u64,
    /// Per pulled mesh (by its vertex buffer): the merged index buffer.
    /// Entries of meshes dropped by a reload stay until the renderer goes;
    /// each is at most 384 KiB.
    merged: HashMap<wgpu::Buffer, wgpu::Buffer>,
}

impl Pulling {
    /// Whether `gpu` can pull: storage buffers in the vertex stage (the
    /// lights plus the two of group 2) and the lights bound as storage.
    pub fn supported(gpu: &Gpu, lights: LightBinding) -> bool {
        gpu.caps.storage_in_vertex
            && lights == LightBinding::Storage
            && gpu.device.limits().max_storage_buffers_per_shader_stage >= 3
    }

    pub fn new(device: &wgpu::Device, pipelines: &Pipelines) -> Self {
        let entry = crate::pipelines::vertex_storage_entry;
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("cena pulling"),
            entries: &[entry(0), entry(1)],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("cena pulling layout"),
            bind_group_layouts: &[
                Some(&pipelines.globals_layout),
                Some(&pipelines.texture_layout),
                Some(&layout),
            ],
            immediate_size: 0,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("cena pulling shader"),
            source: wgpu::ShaderSource::Wgsl(shaders::pull_source().into()),
        });
        Self {
            layout,
            pipeline_layout,
            module,
            max_binding: device.limits().max_storage_buffer_binding_size,
            merged: HashMap::new(),
        }
    }

    /// The pipeline for `key`'s target, samples and culling, Phong or
    /// Gouraud per `phong` (`key.kind` is replaced: pulled meshes are
    /// always a triangle list), from the renderer's one `cache`.
    pub fn get(
        &self,
        device: &wgpu::Device,
        cache: &mut PipelineCache,
        key: PipelineKey,
        phong: bool,
    ) -> wgpu::RenderPipeline {
        let key = PipelineKey {
            kind: if phong {
                crate::pipelines::PipelineKind::Phong { strip: false }
            } else {
                crate::pipelines::PipelineKind::Gouraud { strip: false }
            },
            ..key
        };
        let cache_key = CacheKey {
            family: Family::Pulled { phong },
            target: key,
        };
        cache.get_or_build(cache_key, |_| self.build(device, key, phong))
    }

    fn build(&self, device: &wgpu::Device, key: PipelineKey, phong: bool) -> wgpu::RenderPipeline {
        let (vs, fs) = if phong {
            ("vs_pull_phong", "fs_phong")
        } else {
            ("vs_pull_gouraud", "fs_gouraud")
        };
        let targets = [Some(color_target(key.format))];
        let constants = [crate::pipelines::light_constant(&key)];
        let options = wgpu::PipelineCompilationOptions {
            constants: &constants,
            ..Default::default()
        };
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("cena pulled"),
            layout: Some(&self.pipeline_layout),
            vertex: wgpu::VertexState {
                module: &self.module,
                entry_point: Some(vs),
                compilation_options: options.clone(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                front_face: wgpu::FrontFace::Ccw,
                cull_mode: key.backface.then_some(wgpu::Face::Back),
                ..Default::default()
            },
            depth_stencil: Some(depth_state(true)),
            multisample: multisample(key.samples),
            fragment: Some(wgpu::FragmentState {
                module: &self.module,
                entry_point: Some(fs),
                compilation_options: options,
                targets: &targets,
            }),
            multiview_mask: None,
            cache: None,
        })
    }

    /// The merged index buffer of `m`: [`CHUNK`] copies of its indices,
    /// copy `j` offset by `j` instances' vertices, built on first use.
    pub fn merged(&mut self, device: &wgpu::Device, m: &PulledMesh) -> wgpu::Buffer {
        if let Some(b) = self.merged.get(&m.vertices) {
            return b.clone();
        }
        let v = m.vertex_count();
        let cap = CHUNK;
        let mut all = Vec::with_capacity(cap as usize * m.indices.len());
        for j in 0..cap {
            all.extend(m.indices.iter().map(|i| j * v + i));
        }
        let b = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("cena pulled indices"),
            contents: bytemuck::cast_slice(&all),
            usage: wgpu::BufferUsages::INDEX,
        });
        self.merged.insert(m.vertices.clone(), b.clone());
        b
    }

    /// Group 2 for one draw: the frame's instances and one level's vertices.
    pub fn bind_group(
        &self,
        device: &wgpu::Device,
        instances: &wgpu::Buffer,
        vertices: &wgpu::Buffer,
    ) -> wgpu::BindGroup {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("cena pulling"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: instances.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: vertices.as_entire_binding(),
                },
            ],
        })
    }
}

/// The pulled draws of instances `range` of a mesh with `indices` list
/// indices and `vertices` vertices: per chunk of at most [`CHUNK`]
/// instances, its index range in the merged buffer and its base vertex
/// (the first instance's first vertex, which the shader divides back into
/// an instance). `None` where the group keeps the instanced draw: too few
/// instances, or a base vertex beyond `i32`.
pub(crate) fn chunk_draws(
    range: std::ops::Range<u32>,
    indices: u32,
    vertices: u32,
) -> Option<impl Iterator<Item = (std::ops::Range<u32>, i32)>> {
    if range.len() < MIN_INSTANCES as usize || indices == 0 {
        return None;
    }
    i32::try_from(u64::from(range.end) * u64::from(vertices)).ok()?;
    Some(
        (range.start..range.end)
            .step_by(CHUNK as usize)
            .map(move |s| {
                let count = (range.end - s).min(CHUNK);
                (0..count * indices, (s * vertices) as i32)
            }),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_groups_and_overflowing_ranges_stay_instanced() {
        assert!(chunk_draws(0..63, 96, 30).is_none());
        assert!(chunk_draws(0..u32::MAX, 384, 100).is_none());
        let draws: Vec<_> = chunk_draws(10..10 + CHUNK + 64, 96, 30)
            .expect("pulled")
            .collect();
        assert_eq!(
            draws,
            vec![
                (0..CHUNK * 96, 300),
                (0..64 * 96, ((10 + CHUNK) * 30) as i32)
            ]
        );
    }

    /// wgpu-core checks the pipelines against the shader and group 2's
    /// layout even on the noop backend.
    #[test]
    fn both_pulling_pipelines_build_on_the_noop_backend() {
        let gpu = Gpu::noop().expect("noop backend (wgpu feature `noop`)");
        let pipelines = Pipelines::new(&gpu.device, LightBinding::Storage);
        let pulling = Pulling::new(&gpu.device, &pipelines);
        let mut cache = PipelineCache::default();
        let key_of = |samples, backface| PipelineKey {
            kind: crate::pipelines::PipelineKind::Lines,
            format: wgpu::TextureFormat::Rgba8Unorm,
            samples,
            backface,
            lights: if backface {
                1
            } else {
                crate::pipelines::LIGHTS_DYNAMIC
            },
        };
        for phong in [false, true] {
            for (samples, backface) in [(1, true), (4, false)] {
                let key = key_of(samples, backface);
                let scope = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
                pulling.get(&gpu.device, &mut cache, key, phong);
                let err = pollster::block_on(scope.pop());
                assert!(err.is_none(), "phong {phong}, {key:?}: {err:?}");
            }
        }
        // Built once each, into the one cache, and found there again.
        assert_eq!(cache.len(), 4);
        pulling.get(&gpu.device, &mut cache, key_of(1, true), false);
        assert_eq!(cache.len(), 4);
    }
}

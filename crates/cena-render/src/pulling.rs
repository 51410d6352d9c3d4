//! Vertex pulling: a group of many instances of a small mesh drawn as ONE
//! non-instanced draw of `instances × corners` vertices.
//!
//! Why: lavapipe (Mesa's CPU Vulkan) runs its whole vertex pipeline once
//! per instance of an instanced draw, about 15 µs each, so 4,096 instances of
//! a 100-triangle sphere cost ~60 ms however few triangles they have. One
//! long non-instanced draw amortises that setup; the vertex shader
//! (`shaders/pull.wgsl`) finds its instance and corner from the vertex index
//! and reads both from storage buffers, then lights them with the instanced
//! path's own functions, so the picture is the same.

use std::collections::HashMap;

use cena_mesh::Mesh;
use wgpu::util::DeviceExt;

use crate::gpu::Gpu;
use crate::pipelines::{DEPTH_FORMAT, PipelineKey, Pipelines};
use crate::shaders::{self, LightBinding};

/// Meshes (levels) of at most this many triangle-list corners are pulled;
/// bigger ones gain little, as their cost is already in their triangles.
pub const MAX_CORNERS: usize = 384;

/// Groups of fewer instances keep the instanced draw, whose per-instance
/// cost is then small next to the rest of the frame.
pub const MIN_INSTANCES: u32 = 64;

/// The triangle-list corners of `mesh` (each triangle's three vertices, in
/// the winding the instanced path draws) in a storage buffer, or `None`
/// when the mesh is empty or over [`MAX_CORNERS`].
pub(crate) fn corner_buffer(device: &wgpu::Device, mesh: &Mesh) -> Option<wgpu::Buffer> {
    if mesh.triangle_count() * 3 > MAX_CORNERS {
        return None;
    }
    let corners: Vec<cena_mesh::Vertex> = mesh
        .triangles()
        .iter()
        .flat_map(|t| t.map(|i| mesh.vertices[i as usize]))
        .collect();
    if corners.is_empty() {
        return None;
    }
    Some(
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("cena pulled corners"),
            contents: bytemuck::cast_slice(&corners),
            usage: wgpu::BufferUsages::STORAGE,
        }),
    )
}

/// The pulling pipelines and their bind group layout (group 2: instances,
/// corners). Made only where the vertex stage can read enough storage
/// buffers; see [`Pulling::supported`].
pub(crate) struct Pulling {
    pub layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    module: wgpu::ShaderModule,
    cache: HashMap<PipelineKey, wgpu::RenderPipeline>,
    /// Largest instance buffer that can be bound whole as storage.
    pub max_binding: u64,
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
        let entry = |binding| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::VERTEX,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only: true },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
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
            cache: HashMap::new(),
            max_binding: device.limits().max_storage_buffer_binding_size,
        }
    }

    /// The pipeline for `key`'s target, samples and culling, Phong or
    /// Gouraud per `phong` (`key.kind` is replaced: pulled corners are
    /// always a triangle list), built on first use.
    pub fn get(
        &mut self,
        device: &wgpu::Device,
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
        if let Some(p) = self.cache.get(&key) {
            return p.clone();
        }
        let p = self.build(device, key, phong);
        self.cache.insert(key, p.clone());
        p
    }

    fn build(&self, device: &wgpu::Device, key: PipelineKey, phong: bool) -> wgpu::RenderPipeline {
        let (vs, fs) = if phong {
            ("vs_pull_phong", "fs_phong")
        } else {
            ("vs_pull_gouraud", "fs_gouraud")
        };
        let targets = [Some(wgpu::ColorTargetState {
            format: key.format,
            blend: None,
            write_mask: wgpu::ColorWrites::ALL,
        })];
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("cena pulled"),
            layout: Some(&self.pipeline_layout),
            vertex: wgpu::VertexState {
                module: &self.module,
                entry_point: Some(vs),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                front_face: wgpu::FrontFace::Ccw,
                cull_mode: key.backface.then_some(wgpu::Face::Back),
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: wgpu::MultisampleState {
                count: key.samples,
                mask: !0,
                alpha_to_coverage_enabled: false,
            },
            fragment: Some(wgpu::FragmentState {
                module: &self.module,
                entry_point: Some(fs),
                compilation_options: Default::default(),
                targets: &targets,
            }),
            multiview_mask: None,
            cache: None,
        })
    }

    /// Group 2 for one draw: the frame's instances and one level's corners.
    pub fn bind_group(
        &self,
        device: &wgpu::Device,
        instances: &wgpu::Buffer,
        corners: &wgpu::Buffer,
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
                    resource: corners.as_entire_binding(),
                },
            ],
        })
    }
}

/// The vertex range of a pulled draw of instances `range` with `corners`
/// corners each, or `None` where the group should keep the instanced draw
/// (too few instances, or more vertices than a u32 counts).
pub(crate) fn pulled_vertices(
    range: &std::ops::Range<u32>,
    corners: u32,
) -> Option<std::ops::Range<u32>> {
    if range.len() < MIN_INSTANCES as usize || corners == 0 {
        return None;
    }
    Some(range.start.checked_mul(corners)?..range.end.checked_mul(corners)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_groups_and_overflowing_ranges_stay_instanced() {
        assert_eq!(pulled_vertices(&(0..63), 96), None);
        assert_eq!(pulled_vertices(&(10..74), 96), Some(960..7104));
        assert_eq!(pulled_vertices(&(0..u32::MAX), 384), None);
    }

    /// wgpu-core checks the pipelines against the shader and group 2's
    /// layout even on the noop backend.
    #[test]
    fn both_pulling_pipelines_build_on_the_noop_backend() {
        let gpu = Gpu::noop().expect("noop backend (wgpu feature `noop`)");
        let pipelines = Pipelines::new(&gpu.device, LightBinding::Storage);
        let mut pulling = Pulling::new(&gpu.device, &pipelines);
        for phong in [false, true] {
            for (samples, backface) in [(1, true), (4, false)] {
                let key = PipelineKey {
                    kind: crate::pipelines::PipelineKind::Lines,
                    format: wgpu::TextureFormat::Rgba8Unorm,
                    samples,
                    backface,
                };
                let scope = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
                pulling.get(&gpu.device, key, phong);
                let err = pollster::block_on(scope.pop());
                assert!(err.is_none(), "phong {phong}, {key:?}: {err:?}");
            }
        }
    }
}

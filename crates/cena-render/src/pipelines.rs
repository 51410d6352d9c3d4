//! Render pipelines, created on first use and kept per (kind, target format,
//! sample count, back-face culling, light count), so the viewer's surface
//! format and the offscreen Rgba8Unorm share one renderer. A frame works
//! out its [`TargetKey`] once and passes that value to whatever builds a
//! pipeline; each asks for its own [`PipelineKind`] with it.

use std::collections::HashMap;

use crate::gpu_types::{BaryVertex, InstanceRaw, LineVertex, mesh_vertex_layout};
use crate::shaders::{self, LightBinding, ShaderKind};

/// The depth buffer format of every pass.
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The one opaque colour target every pipeline draws into.
pub(crate) fn color_target(format: wgpu::TextureFormat) -> wgpu::ColorTargetState {
    wgpu::ColorTargetState {
        format,
        blend: None,
        write_mask: wgpu::ColorWrites::ALL,
    }
}

/// Depth testing shared by every pipeline: nearer wins where depth is
/// written; the skybox, which writes none, is drawn first and always passes.
pub(crate) fn depth_state(write: bool) -> wgpu::DepthStencilState {
    wgpu::DepthStencilState {
        format: DEPTH_FORMAT,
        depth_write_enabled: Some(write),
        depth_compare: Some(if write {
            wgpu::CompareFunction::Less
        } else {
            wgpu::CompareFunction::Always
        }),
        stencil: Default::default(),
        bias: Default::default(),
    }
}

/// A read-only storage buffer the vertex stage reads by index (instances
/// for pulled impostors).
pub(crate) fn vertex_storage_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only: true },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// Plain multisampling at the frame's sample count.
pub(crate) fn multisample(samples: u32) -> wgpu::MultisampleState {
    wgpu::MultisampleState {
        count: samples,
        mask: !0,
        alpha_to_coverage_enabled: false,
    }
}

/// What a pipeline draws. `strip` picks TriangleStrip with u32 primitive
/// restart over TriangleList, because the topology is baked into a pipeline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum PipelineKind {
    Gouraud {
        strip: bool,
    },
    Phong {
        strip: bool,
    },
    /// PolygonMode::Line; only where the adapter has it.
    WireLine {
        strip: bool,
    },
    /// Barycentric-edge wireframe on an expanded triangle list.
    WireBary,
    /// The overlay's line lists (axes, curves, normals, bounds).
    Lines,
    /// `clockwise_front`: the box is seen from inside (`culling="inverted"`).
    SkyBox {
        strip: bool,
        clockwise_front: bool,
    },
    Equirect,
    /// The sky cache drawn back pixel for pixel, where it cannot be copied.
    SkyCopy,
}

impl PipelineKind {
    /// Every kind, for tests that build them all.
    #[cfg(test)]
    pub fn all(polygon_mode_line: bool) -> Vec<PipelineKind> {
        let mut v = Vec::new();
        for strip in [false, true] {
            v.push(Self::Gouraud { strip });
            v.push(Self::Phong { strip });
            if polygon_mode_line {
                v.push(Self::WireLine { strip });
            }
            for clockwise_front in [false, true] {
                v.push(Self::SkyBox {
                    strip,
                    clockwise_front,
                });
            }
        }
        v.extend([Self::WireBary, Self::Lines, Self::Equirect, Self::SkyCopy]);
        v
    }
}

/// What every pipeline of a frame shares beyond its kind: the target it
/// draws into and the frame's specialisation. Worked out once per frame
/// and passed by value to the scene, sky and impostor draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) struct TargetKey {
    pub format: wgpu::TextureFormat,
    pub samples: u32,
    pub backface: bool,
    /// The light count lit shaders are specialised for, or
    /// [`LIGHTS_DYNAMIC`]; see [`light_count_key`].
    pub lights: u32,
}

/// Lit pipelines made for "as many lights as the frame says".
pub(crate) const LIGHTS_DYNAMIC: u32 = u32::MAX;

/// Frames with at most this many lights get pipelines specialised for their
/// count; more lights share the dynamic loop.
pub(crate) const MAX_SPECIALISED_LIGHTS: u32 = 8;

/// The `lights` of a [`TargetKey`] for a frame with `count` lights.
pub(crate) fn light_count_key(count: u32) -> u32 {
    if count <= MAX_SPECIALISED_LIGHTS {
        count
    } else {
        LIGHTS_DYNAMIC
    }
}

/// The pipeline-overridable constant every lit shader module declares.
pub(crate) fn light_constant(target: &TargetKey) -> (&'static str, f64) {
    ("LIGHT_COUNT", f64::from(target.lights))
}

/// Which shaders a cached pipeline comes from, with what picks its entry
/// points beyond the target: with the target, the key of the one cache.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Family {
    /// The mesh, wire, line and sky pipelines of [`Pipelines`].
    Scene(PipelineKind),
    /// Sphere impostors (`impostor.rs`), read from storage or instanced.
    Impostor {
        pulled: bool,
        variant: ImpostorVariant,
    },
}

/// Which impostor shader a group needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) struct ImpostorVariant {
    /// With the texture lookup.
    pub textured: bool,
    /// Lit from afar (`FarLights`), else per pixel.
    pub far: bool,
    /// Some instance has a specular colour (the far shader skips the power
    /// otherwise).
    pub specular: bool,
    /// Lights the far shader takes (0 with lighting off); 0 when not far.
    pub lights: u32,
}

/// The key of a pipeline in the [`PipelineCache`]: its shader family and
/// its target (format, samples, culling, light count).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) struct CacheKey {
    pub family: Family,
    pub target: TargetKey,
}

/// The renderer's one pipeline cache: every pipeline the scene and
/// impostor paths build, by typed key, built on first use and kept
/// for the renderer's life (building one is milliseconds on a software
/// rasteriser; a frame asks for a handful).
#[derive(Default)]
pub(crate) struct PipelineCache {
    built: HashMap<CacheKey, wgpu::RenderPipeline>,
}

impl PipelineCache {
    /// The pipeline for `key`, from `build` the first time it is asked for.
    pub fn get_or_build(
        &mut self,
        key: CacheKey,
        build: impl FnOnce(&CacheKey) -> wgpu::RenderPipeline,
    ) -> wgpu::RenderPipeline {
        self.built.entry(key).or_insert_with(|| build(&key)).clone()
    }

    /// How many pipelines are built, for tests.
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.built.len()
    }
}

/// Layouts, shader modules and the renderer's one pipeline cache.
pub(crate) struct Pipelines {
    pub globals_layout: wgpu::BindGroupLayout,
    pub texture_layout: wgpu::BindGroupLayout,
    layout: wgpu::PipelineLayout,
    modules: HashMap<ShaderKind, wgpu::ShaderModule>,
    /// Every pipeline built, the pulled and impostor ones included.
    pub cache: PipelineCache,
    pub light_binding: LightBinding,
}

impl Pipelines {
    pub fn new(device: &wgpu::Device, light_binding: LightBinding) -> Self {
        let lights_ty = match light_binding {
            LightBinding::Storage => wgpu::BufferBindingType::Storage { read_only: true },
            LightBinding::Uniform => wgpu::BufferBindingType::Uniform,
        };
        let buffer_entry = |binding, ty| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let globals_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("cena globals"),
            entries: &[
                buffer_entry(0, wgpu::BufferBindingType::Uniform),
                buffer_entry(1, lights_ty),
            ],
        });
        let texture_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("cena texture"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("cena pipeline layout"),
            bind_group_layouts: &[Some(&globals_layout), Some(&texture_layout)],
            immediate_size: 0,
        });
        let modules = ShaderKind::ALL
            .into_iter()
            .map(|kind| {
                let src = shaders::source(kind, light_binding);
                let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(&format!("cena {kind:?} shader")),
                    source: wgpu::ShaderSource::Wgsl(src.into()),
                });
                (kind, module)
            })
            .collect();
        Self {
            globals_layout,
            texture_layout,
            layout,
            modules,
            cache: PipelineCache::default(),
            light_binding,
        }
    }

    /// The pipeline of `kind` for `target`, built on first use.
    pub fn get(
        &mut self,
        device: &wgpu::Device,
        kind: PipelineKind,
        target: TargetKey,
    ) -> wgpu::RenderPipeline {
        let (modules, layout) = (&self.modules, &self.layout);
        let cache_key = CacheKey {
            family: Family::Scene(kind),
            target,
        };
        self.cache
            .get_or_build(cache_key, |_| build(device, modules, layout, kind, target))
    }
}

/// Builds the scene pipeline of `kind` for `key` from the shader modules
/// and layout.
fn build(
    device: &wgpu::Device,
    modules: &HashMap<ShaderKind, wgpu::ShaderModule>,
    pipeline_layout: &wgpu::PipelineLayout,
    kind: PipelineKind,
    key: TargetKey,
) -> wgpu::RenderPipeline {
    let spec = Spec::of(kind, key);
    let module = &modules[&spec.shader];
    let mut buffers: Vec<Option<wgpu::VertexBufferLayout>> = Vec::new();
    match spec.vertices {
        Vertices::Mesh => buffers.push(Some(mesh_vertex_layout())),
        Vertices::Bary => buffers.push(Some(BaryVertex::layout())),
        Vertices::Line => buffers.push(Some(LineVertex::layout())),
        Vertices::None => {}
    }
    if spec.vertices != Vertices::None {
        buffers.push(Some(InstanceRaw::layout()));
    }
    let targets = [Some(color_target(key.format))];
    let lit = [light_constant(&key)];
    let options = wgpu::PipelineCompilationOptions {
        constants: if spec.shader == ShaderKind::Lit {
            &lit
        } else {
            &[]
        },
        ..Default::default()
    };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(&format!("cena {kind:?}")),
        layout: Some(pipeline_layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some(spec.vs),
            compilation_options: options.clone(),
            buffers: &buffers,
        },
        primitive: spec.primitive,
        depth_stencil: Some(depth_state(spec.depth_write)),
        multisample: multisample(key.samples),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some(spec.fs),
            compilation_options: options,
            targets: &targets,
        }),
        multiview_mask: None,
        cache: None,
    })
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Vertices {
    Mesh,
    Bary,
    Line,
    None,
}

/// Everything a pipeline kind decides, in one place.
struct Spec {
    shader: ShaderKind,
    vs: &'static str,
    fs: &'static str,
    vertices: Vertices,
    primitive: wgpu::PrimitiveState,
    depth_write: bool,
}

impl Spec {
    fn of(kind: PipelineKind, key: TargetKey) -> Self {
        let cull = key.backface.then_some(wgpu::Face::Back);
        let tri = |strip: bool, cull, front_face, polygon_mode| wgpu::PrimitiveState {
            topology: if strip {
                wgpu::PrimitiveTopology::TriangleStrip
            } else {
                wgpu::PrimitiveTopology::TriangleList
            },
            strip_index_format: strip.then_some(wgpu::IndexFormat::Uint32),
            front_face,
            cull_mode: cull,
            polygon_mode,
            ..Default::default()
        };
        let ccw = wgpu::FrontFace::Ccw;
        let fill = wgpu::PolygonMode::Fill;
        let spec = |shader, vs, fs, vertices, primitive, depth_write| Spec {
            shader,
            vs,
            fs,
            vertices,
            primitive,
            depth_write,
        };
        use PipelineKind as K;
        use ShaderKind as S;
        match kind {
            K::Gouraud { strip } => spec(
                S::Lit,
                "vs_gouraud",
                "fs_gouraud",
                Vertices::Mesh,
                tri(strip, cull, ccw, fill),
                true,
            ),
            K::Phong { strip } => spec(
                S::Lit,
                "vs_phong",
                "fs_phong",
                Vertices::Mesh,
                tri(strip, cull, ccw, fill),
                true,
            ),
            K::WireLine { strip } => spec(
                S::Wire,
                "vs_wire",
                "fs_white",
                Vertices::Mesh,
                tri(strip, cull, ccw, wgpu::PolygonMode::Line),
                true,
            ),
            K::WireBary => spec(
                S::Wire,
                "vs_bary",
                "fs_bary",
                Vertices::Bary,
                tri(false, cull, ccw, fill),
                true,
            ),
            K::Lines => spec(
                S::Lines,
                "vs_line",
                "fs_line",
                Vertices::Line,
                wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::LineList,
                    ..Default::default()
                },
                true,
            ),
            K::SkyBox {
                strip,
                clockwise_front,
            } => spec(
                S::Sky,
                "vs_box",
                "fs_box",
                Vertices::Mesh,
                tri(
                    strip,
                    Some(wgpu::Face::Back),
                    if clockwise_front {
                        wgpu::FrontFace::Cw
                    } else {
                        ccw
                    },
                    fill,
                ),
                false,
            ),
            K::Equirect => spec(
                S::Sky,
                "vs_full",
                "fs_equirect",
                Vertices::None,
                wgpu::PrimitiveState::default(),
                false,
            ),
            K::SkyCopy => spec(
                S::Sky,
                "vs_full",
                "fs_sky_copy",
                Vertices::None,
                wgpu::PrimitiveState::default(),
                false,
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gpu::Gpu;

    /// wgpu-core validates every pipeline against its shader even on the
    /// noop backend, so this catches layout and interface mismatches
    /// without any driver.
    #[test]
    fn every_pipeline_builds_on_the_noop_backend() {
        let gpu = Gpu::noop().expect("noop backend (wgpu feature `noop`)");
        for binding in [LightBinding::Storage, LightBinding::Uniform] {
            let mut pipelines = Pipelines::new(&gpu.device, binding);
            for kind in PipelineKind::all(true) {
                for format in [
                    wgpu::TextureFormat::Rgba8Unorm,
                    wgpu::TextureFormat::Bgra8Unorm,
                ] {
                    for (samples, backface, lights) in
                        [(1, true, 0), (4, false, 3), (1, true, LIGHTS_DYNAMIC)]
                    {
                        let key = TargetKey {
                            format,
                            samples,
                            backface,
                            lights,
                        };
                        let scope = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
                        pipelines.get(&gpu.device, kind, key);
                        let err = pollster::block_on(scope.pop());
                        assert!(err.is_none(), "{kind:?} {key:?} with {binding:?}: {err:?}");
                    }
                }
            }
        }
    }
}

//! Meshes and textures on the GPU, each uploaded once and kept by its
//! asset key (`cena_assets::MeshKey`, `TextureKey`), so a hot reload
//! re-uploads only the files that changed.

use cena_assets::{MeshBounds, MeshKey, PreparedMesh, TextureKey};
use cena_mesh::Mesh;
use glam::Vec3;
use std::collections::HashMap;
use std::ops::Range;
use wgpu::util::DeviceExt;

use crate::gpu_types::{BaryVertex, LineVertex};

/// A coarser copy of a mesh on the GPU (see `lod.rs`).
pub(crate) struct GpuLevel {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
    pub strip: bool,
}

/// Per mesh: the geometric error and triangle count of each level, full
/// mesh first, kept by `MeshId` so the per-instance loop never hashes.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct LodInfo {
    pub count: usize,
    pub errors: [f32; cena_assets::lod::MAX_LEVELS],
    pub triangles: [u32; cena_assets::lod::MAX_LEVELS],
    /// Where the mesh is a generator sphere: what its impostor needs.
    pub sphere: Option<crate::impostor::SphereShape>,
}

/// One mesh on the GPU.
pub(crate) struct GpuMesh {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
    pub strip: bool,
    pub bounds: MeshBounds,
    /// Index range of each strip inside `indices` (the skybox splits these
    /// into six blocks).
    pub strip_ranges: Vec<Range<u32>>,
    /// Coarser levels, finest first (level `i + 1` of [`LodInfo`]).
    pub levels: Vec<GpuLevel>,
    pub lod: LodInfo,
    /// Kept to build the wireframe and normal buffers when first needed.
    cpu: Mesh,
    wire: Option<(wgpu::Buffer, u32)>,
    normals: Option<(wgpu::Buffer, u32)>,
    box_lines: Option<wgpu::Buffer>,
}

/// Vertices of the bounds box, as a line list.
pub(crate) const BOX_LINE_VERTICES: u32 = 24;

impl GpuMesh {
    /// Uploads a mesh the asset stage prepared (bounds and levels of
    /// detail made). Without `restart`, strips become a triangle list with
    /// the same triangles and windings.
    pub fn upload(
        device: &wgpu::Device,
        prepared: PreparedMesh,
        name: &str,
        restart: bool,
    ) -> Self {
        let PreparedMesh {
            mesh,
            bounds,
            sphere,
            levels,
        } = prepared;
        let mut lod = LodInfo {
            count: 1,
            triangles: [bounds.triangles; cena_assets::lod::MAX_LEVELS],
            ..LodInfo::default()
        };
        lod.sphere = sphere.map(crate::impostor::SphereShape::of);
        let levels = levels
            .into_iter()
            .map(|level| {
                lod.errors[lod.count] = level.error;
                lod.triangles[lod.count] = level.mesh.triangle_count() as u32;
                lod.count += 1;
                let (idx, strip, _) = gpu_indices(&level.mesh, restart);
                let (vertices, indices) = mesh_buffers(device, &level.mesh, &idx, name);
                GpuLevel {
                    vertices,
                    indices,
                    index_count: idx.len() as u32,
                    strip,
                }
            })
            .collect();
        let (idx, strip, strip_ranges) = gpu_indices(&mesh, restart);
        let (vertices, indices) = mesh_buffers(device, &mesh, &idx, name);
        Self {
            vertices,
            indices,
            index_count: idx.len() as u32,
            strip,
            bounds,
            strip_ranges,
            levels,
            lod,
            cpu: mesh,
            wire: None,
            normals: None,
            box_lines: None,
        }
    }

    /// The expanded triangle list with barycentric coordinates, built once.
    pub fn wire_buffer(&mut self, device: &wgpu::Device) -> (&wgpu::Buffer, u32) {
        if self.wire.is_none() {
            let corners = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
            let mut v = Vec::new();
            for t in self.cpu.triangles() {
                for (k, &i) in t.iter().enumerate() {
                    v.push(BaryVertex {
                        position: self.cpu.vertices[i as usize].position,
                        bary: corners[k],
                    });
                }
            }
            let count = v.len() as u32;
            self.wire = Some((line_buffer(device, "wire", bytemuck::cast_slice(&v)), count));
        }
        let (b, n) = self.wire.as_ref().expect("built above");
        (b, *n)
    }

    /// One line per vertex along its normal, `length` long in world space.
    pub fn normals_buffer(&mut self, device: &wgpu::Device) -> (&wgpu::Buffer, u32) {
        if self.normals.is_none() {
            let length = (self.bounds.radius * 0.08).max(1e-3);
            let color = [1.0, 1.0, 0.0, 1.0];
            let mut v = Vec::with_capacity(self.cpu.vertices.len() * 2);
            for p in &self.cpu.vertices {
                let mut tip = LineVertex::at(p.position.into(), color);
                tip.offset = [p.normal[0], p.normal[1], p.normal[2], length];
                v.push(LineVertex::at(p.position.into(), color));
                v.push(tip);
            }
            let count = v.len() as u32;
            self.normals = Some((
                line_buffer(device, "normals", bytemuck::cast_slice(&v)),
                count,
            ));
        }
        let (b, n) = self.normals.as_ref().expect("built above");
        (b, *n)
    }

    /// The twelve edges of the bounds box.
    pub fn box_buffer(&mut self, device: &wgpu::Device) -> &wgpu::Buffer {
        let (lo, hi) = (self.bounds.min, self.bounds.max);
        self.box_lines.get_or_insert_with(|| {
            let c = |i: u32| {
                Vec3::new(
                    if i & 1 == 0 { lo.x } else { hi.x },
                    if i & 2 == 0 { lo.y } else { hi.y },
                    if i & 4 == 0 { lo.z } else { hi.z },
                )
            };
            let color = [0.0, 1.0, 1.0, 1.0];
            let mut v = Vec::with_capacity(BOX_LINE_VERTICES as usize);
            for a in 0..8u32 {
                for bit in [1u32, 2, 4] {
                    if a & bit == 0 {
                        v.push(LineVertex::at(c(a), color));
                        v.push(LineVertex::at(c(a | bit), color));
                    }
                }
            }
            line_buffer(device, "bounds", bytemuck::cast_slice(&v))
        })
    }
}

/// The vertex and index buffers of `mesh` with indices `idx`.
fn mesh_buffers(
    device: &wgpu::Device,
    mesh: &Mesh,
    idx: &[u32],
    name: &str,
) -> (wgpu::Buffer, wgpu::Buffer) {
    // Zero-sized buffers are invalid; an empty mesh gets one dummy element.
    let vbytes: &[u8] = if mesh.vertices.is_empty() {
        &[0u8; 32]
    } else {
        bytemuck::cast_slice(&mesh.vertices)
    };
    let ibytes: &[u8] = if idx.is_empty() {
        &[0u8; 4]
    } else {
        bytemuck::cast_slice(idx)
    };
    let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(&format!("{name} vertices")),
        contents: vbytes,
        usage: wgpu::BufferUsages::VERTEX,
    });
    let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(&format!("{name} indices")),
        contents: ibytes,
        usage: wgpu::BufferUsages::INDEX,
    });
    (vertices, indices)
}

/// The index buffer contents, whether they are strips, and the index range
/// of each strip (of its triangles, when converted to a list).
fn gpu_indices(mesh: &Mesh, restart: bool) -> (Vec<u32>, bool, Vec<Range<u32>>) {
    match &mesh.primitives {
        cena_mesh::Primitives::Strips(strips) if restart => {
            let (idx, _) = mesh.gpu_indices();
            let mut start = 0u32;
            let ranges = strips
                .iter()
                .map(|s| {
                    let r = start..start + s.len() as u32;
                    start = r.end + 1;
                    r
                })
                .collect();
            (idx, true, ranges)
        }
        cena_mesh::Primitives::Strips(strips) => {
            let mut idx = Vec::new();
            let mut ranges = Vec::with_capacity(strips.len());
            for s in strips {
                let start = idx.len() as u32;
                for i in 0..s.len().saturating_sub(2) {
                    let (a, b, c) = (s[i], s[i + 1], s[i + 2]);
                    if a == b || b == c || a == c {
                        continue;
                    }
                    // Odd triangles of a strip swap their first two corners
                    // to keep the winding, as the GPU does.
                    idx.extend(if i % 2 == 0 { [a, b, c] } else { [b, a, c] });
                }
                ranges.push(start..idx.len() as u32);
            }
            (idx, false, ranges)
        }
        cena_mesh::Primitives::Triangles(t) => {
            let whole = 0..t.len() as u32;
            (t.clone(), false, std::iter::once(whole).collect())
        }
    }
}

fn line_buffer(device: &wgpu::Device, label: &str, bytes: &[u8]) -> wgpu::Buffer {
    let bytes = if bytes.is_empty() {
        &[0u8; 64][..]
    } else {
        bytes
    };
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: bytes,
        usage: wgpu::BufferUsages::VERTEX,
    })
}

/// A texture ready to bind, with a trilinear sampler or one that reads
/// only the full-size level (closer to the references, see docs/rendering.md).
#[derive(Clone)]
pub(crate) struct GpuTexture {
    pub with_mips: wgpu::BindGroup,
    pub base_only: wgpu::BindGroup,
    /// `GL_NEAREST_MIPMAP_LINEAR` minification, the 2021 look's.
    pub nearest_mips: wgpu::BindGroup,
}

/// The three samplers every texture is bound with.
pub(crate) struct Samplers {
    pub mip: wgpu::Sampler,
    pub base: wgpu::Sampler,
    pub nearest_mip: wgpu::Sampler,
}

/// Repeat wrapping; the nearest texel of the two nearest levels, blended
/// (`GL_NEAREST_MIPMAP_LINEAR`, OpenGL's default minification), and linear
/// magnification.
pub(crate) fn nearest_mip_desc() -> wgpu::SamplerDescriptor<'static> {
    wgpu::SamplerDescriptor {
        label: Some("cena repeat sampler, nearest-mipmap-linear"),
        min_filter: wgpu::FilterMode::Nearest,
        ..sampler_desc()
    }
}

/// Repeat wrapping, trilinear filtering.
pub(crate) fn sampler_desc() -> wgpu::SamplerDescriptor<'static> {
    wgpu::SamplerDescriptor {
        label: Some("cena repeat sampler"),
        address_mode_u: wgpu::AddressMode::Repeat,
        address_mode_v: wgpu::AddressMode::Repeat,
        address_mode_w: wgpu::AddressMode::Repeat,
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        mipmap_filter: wgpu::MipmapFilterMode::Linear,
        ..Default::default()
    }
}

/// Uploads `image` with mipmaps as non-sRGB Rgba8Unorm (the references
/// were made with no colour conversion).
pub(crate) fn upload_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    layout: &wgpu::BindGroupLayout,
    samplers: &Samplers,
    image: image::RgbaImage,
    name: &str,
) -> GpuTexture {
    upload_levels(
        device,
        queue,
        layout,
        samplers,
        &cena_assets::mip_chain(image),
        name,
    )
}

/// [`upload_texture`] of a mip chain already made (`cena_assets::decode_textures`).
pub(crate) fn upload_levels(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    layout: &wgpu::BindGroupLayout,
    samplers: &Samplers,
    levels: &[image::RgbaImage],
    name: &str,
) -> GpuTexture {
    let (w, h) = levels[0].dimensions();
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some(name),
        size: wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
        mip_level_count: levels.len() as u32,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    for (level, img) in levels.iter().enumerate() {
        let (lw, lh) = img.dimensions();
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture,
                mip_level: level as u32,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            img.as_raw(),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * lw),
                rows_per_image: Some(lh),
            },
            wgpu::Extent3d {
                width: lw,
                height: lh,
                depth_or_array_layers: 1,
            },
        );
    }
    let view = texture.create_view(&Default::default());
    let bind = |sampler: &wgpu::Sampler| {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(name),
            layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(sampler),
                },
            ],
        })
    };
    GpuTexture {
        with_mips: bind(&samplers.mip),
        base_only: bind(&samplers.base),
        nearest_mips: bind(&samplers.nearest_mip),
    }
}

/// Everything uploaded, by asset key.
#[derive(Default)]
pub(crate) struct AssetCache {
    pub meshes: HashMap<MeshKey, GpuMesh>,
    pub textures: HashMap<TextureKey, GpuTexture>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_without_restart_become_the_same_triangles() {
        let mesh = cena_mesh::primitives::sphere(1.0, 6, 4);
        let (idx, strip, ranges) = gpu_indices(&mesh, false);
        assert!(!strip);
        let tris: Vec<[u32; 3]> = idx.chunks(3).map(|t| [t[0], t[1], t[2]]).collect();
        assert_eq!(tris, mesh.triangles());
        let cena_mesh::Primitives::Strips(strips) = &mesh.primitives else {
            panic!("sphere is made of strips")
        };
        assert_eq!(ranges.len(), strips.len());
        assert_eq!(ranges.last().map(|r| r.end), Some(idx.len() as u32));
    }
}

//! Meshes and textures on the GPU, each uploaded once and kept by path, so a
//! hot reload re-uploads only the files that changed.

use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

use cena_mesh::Mesh;
use glam::Vec3;
use wgpu::util::DeviceExt;

use crate::gpu_types::{BaryVertex, LineVertex};

/// A mesh's extent in its own coordinates, for culling, picking and the
/// camera's follow mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshBounds {
    pub min: Vec3,
    pub max: Vec3,
    /// Centre and radius of a sphere holding every vertex.
    pub center: Vec3,
    pub radius: f32,
    /// Triangles drawn per instance.
    pub triangles: u32,
}

/// A coarser copy of a mesh on the GPU (see `lod.rs`).
pub(crate) struct GpuLevel {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
    pub strip: bool,
    /// The level for vertex pulling (`pulling.rs`); `None` above its size
    /// threshold.
    pub pulled: Option<crate::pulling::PulledMesh>,
}

/// Per mesh: the geometric error and triangle count of each level, full
/// mesh first, kept by `MeshId` so the per-instance loop never hashes.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct LodInfo {
    pub count: usize,
    pub errors: [f32; crate::lod::MAX_LEVELS],
    pub triangles: [u32; crate::lod::MAX_LEVELS],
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
    /// The full mesh for vertex pulling, as [`GpuLevel::pulled`].
    pub pulled: Option<crate::pulling::PulledMesh>,
    /// Kept to build the wireframe and normal buffers when first needed.
    cpu: Mesh,
    wire: Option<(wgpu::Buffer, u32)>,
    normals: Option<(wgpu::Buffer, u32)>,
    box_lines: Option<wgpu::Buffer>,
}

/// Vertices of the bounds box, as a line list.
pub(crate) const BOX_LINE_VERTICES: u32 = 24;

impl GpuMesh {
    /// Uploads `mesh`. Without `restart`, strips become a triangle list
    /// with the same triangles and windings.
    pub fn upload(device: &wgpu::Device, mesh: Mesh, name: &str, restart: bool) -> Self {
        let mut lod = LodInfo {
            count: 1,
            triangles: [mesh.triangle_count() as u32; crate::lod::MAX_LEVELS],
            ..LodInfo::default()
        };
        let sphere = crate::lod::generator_sphere(&mesh);
        lod.sphere = sphere.map(crate::impostor::SphereShape::of);
        let levels = crate::lod::levels_of(&mesh, sphere)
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
                    pulled: crate::pulling::pulled_mesh(device, &level.mesh),
                }
            })
            .collect();
        let (idx, strip, strip_ranges) = gpu_indices(&mesh, restart);
        let (lo, hi) = mesh.bounds().unwrap_or(([0.0; 3], [0.0; 3]));
        let (c, r) = mesh.bounding_sphere();
        let bounds = MeshBounds {
            min: lo.into(),
            max: hi.into(),
            center: c.into(),
            radius: r,
            triangles: mesh.triangle_count() as u32,
        };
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
            pulled: crate::pulling::pulled_mesh(device, &mesh),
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

/// An RGBA8 image with its mip chain, made on the CPU with a 2×2 box filter.
pub(crate) fn mip_chain(base: image::RgbaImage) -> Vec<image::RgbaImage> {
    let mut levels = vec![base];
    loop {
        let prev = levels.last().expect("starts non-empty");
        let (w, h) = prev.dimensions();
        if w == 1 && h == 1 {
            break;
        }
        levels.push(half_size(prev));
    }
    levels
}

/// The next mip level: each texel the rounded mean of a 2×2 block (an odd
/// last row or column repeats itself). Works on whole rows of bytes: a
/// texture's whole chain is made at load, and per-pixel accessors made it
/// a twentieth of the solar system's load time.
fn half_size(prev: &image::RgbaImage) -> image::RgbaImage {
    let (w, h) = prev.dimensions();
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let row_bytes = 4 * w as usize;
    let src = prev.as_raw();
    let mut out = vec![0u8; 4 * (nw * nh) as usize];
    for (y, dst) in out.chunks_exact_mut(4 * nw as usize).enumerate() {
        let y0 = (2 * y).min(h as usize - 1);
        let y1 = (2 * y + 1).min(h as usize - 1);
        let (r0, r1) = (
            &src[y0 * row_bytes..(y0 + 1) * row_bytes],
            &src[y1 * row_bytes..(y1 + 1) * row_bytes],
        );
        for (x, texel) in dst.chunks_exact_mut(4).enumerate() {
            let x0 = 4 * (2 * x).min(w as usize - 1);
            let x1 = 4 * (2 * x + 1).min(w as usize - 1);
            for k in 0..4 {
                let sum = u32::from(r0[x0 + k])
                    + u32::from(r0[x1 + k])
                    + u32::from(r1[x0 + k])
                    + u32::from(r1[x1 + k]);
                texel[k] = ((sum + 2) / 4) as u8;
            }
        }
    }
    image::RgbaImage::from_raw(nw, nh, out).expect("the buffer is nw × nh texels")
}

/// A magenta and black checkerboard: impossible to mistake for a real texture.
pub(crate) fn checkerboard() -> image::RgbaImage {
    image::RgbaImage::from_fn(64, 64, |x, y| {
        if ((x / 8) + (y / 8)) % 2 == 0 {
            image::Rgba([255, 0, 255, 255])
        } else {
            image::Rgba([0, 0, 0, 255])
        }
    })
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
    upload_levels(device, queue, layout, samplers, &mip_chain(image), name)
}

/// [`upload_texture`] of a mip chain already made ([`decode_textures`]).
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

/// A texture file decoded, with its mip chain made.
pub(crate) struct DecodedLevels {
    pub levels: Vec<image::RgbaImage>,
    /// Set when the image was shrunk to fit the GPU.
    pub warning: Option<String>,
}

/// Decodes `paths` and makes their mip chains on the machine's threads, in
/// the order given: textures are independent, and decoding them is most
/// of a textured scene's load time. The caller passes a few at a time so
/// that only those are held in memory at once.
pub(crate) fn decode_textures(
    paths: &[&Path],
    gpu_max_side: u32,
) -> Vec<Result<DecodedLevels, String>> {
    let mut out: Vec<Option<Result<DecodedLevels, String>>> = paths.iter().map(|_| None).collect();
    let jobs: Vec<_> = paths.iter().zip(out.iter_mut()).collect();
    let threads = crate::work::threads_for(paths.len(), 2);
    crate::work::share(jobs, threads, |(path, slot)| {
        *slot = Some(decode_image(path, gpu_max_side).map(|d| DecodedLevels {
            levels: mip_chain(d.image),
            warning: d.warning,
        }));
    });
    out.into_iter()
        .map(|r| r.unwrap_or_else(|| Err("not decoded (a decoding thread failed)".into())))
        .collect()
}

/// Decodes an image file, saying why it could not be; an image above the
/// GPU's maximum texture side comes back downscaled, with a warning.
pub(crate) fn decode_image(
    path: &Path,
    gpu_max_side: u32,
) -> Result<crate::texture_decode::DecodedTexture, String> {
    let bytes = std::fs::read(path).map_err(|e| e.to_string())?;
    crate::texture_decode::decode_texture(&bytes, gpu_max_side)
}

/// Everything uploaded, by resolved path.
#[derive(Default)]
pub(crate) struct AssetCache {
    pub meshes: HashMap<PathBuf, GpuMesh>,
    pub textures: HashMap<PathBuf, GpuTexture>,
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

    #[test]
    fn mip_chain_halves_down_to_one_pixel_and_averages() {
        let img = image::RgbaImage::from_fn(4, 2, |x, _| {
            image::Rgba([if x < 2 { 0 } else { 200 }, 0, 0, 255])
        });
        let levels = mip_chain(img);
        let dims: Vec<_> = levels.iter().map(|l| l.dimensions()).collect();
        assert_eq!(dims, vec![(4, 2), (2, 1), (1, 1)]);
        assert_eq!(levels[2].get_pixel(0, 0).0, [100, 0, 0, 255]);
    }

    #[test]
    fn odd_sizes_average_their_blocks_and_repeat_the_last_row_and_column() {
        let img = image::RgbaImage::from_fn(7, 3, |x, y| {
            let v = (x * 37 + y * 91) as u8;
            image::Rgba([v, v.wrapping_mul(3), 255 - v, (x * y) as u8])
        });
        let next = half_size(&img);
        assert_eq!(next.dimensions(), (3, 1));
        for (x, y, p) in next.enumerate_pixels() {
            for k in 0..4 {
                let at = |sx: u32, sy: u32| u32::from(img.get_pixel(sx.min(6), sy.min(2)).0[k]);
                let sum = at(2 * x, 2 * y)
                    + at(2 * x + 1, 2 * y)
                    + at(2 * x, 2 * y + 1)
                    + at(2 * x + 1, 2 * y + 1);
                assert_eq!(
                    u32::from(p.0[k]),
                    (sum + 2) / 4,
                    "texel ({x}, {y}) channel {k}"
                );
            }
        }
        let tall = half_size(&image::RgbaImage::new(1, 5));
        assert_eq!(tall.dimensions(), (1, 2));
    }
}

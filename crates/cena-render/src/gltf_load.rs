//! Loading models with parts: a glTF file whose primitives carry their own
//! materials and base-colour textures is drawn as one mesh per material,
//! each with its colours, instead of one merged mesh in the XML's colour.
//!
//! Each part is an ordinary mesh of the renderer with a `MeshId` after the
//! scene's own (and each of its textures a `TextureId` after the scene's),
//! so it is culled, given levels of detail, grouped and instanced like any
//! other. Before a frame is grouped, an instance of such a model becomes one
//! instance per part (`GltfParts::expand`, in `gltf_parts.rs`), its material and texture
//! chosen by the precedence in `docs/interop.md`: an XML `<texture>`
//! replaces the file's textures, an XML colour replaces the file's
//! materials, and otherwise the file's own are used.

use cena_assets::{
    AssetWarning, AssetWarningKind, LoadId, MeshBounds, MeshKey, PreparedMesh, TextureKey,
};
use cena_mesh::formats::{GltfModel, TextureWrap};
use cena_scene::{FileRef, Material};

use std::collections::HashMap;

use crate::warnings::RenderWarning;

use crate::assets::{self, AssetCache, GpuMesh, GpuTexture, Samplers};
use crate::error::RenderError;
use crate::gltf_parts::{LoadedPart, LoadedParts};
use crate::gpu::Gpu;
use crate::warnings::Warnings;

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

/// What loading a glTF model's parts reads and writes besides the model:
/// the registry lends its layout, samplers and checkerboard, the samplers
/// of other wrap modes it keeps, and the warnings it collects.
pub(crate) struct GltfLoad<'a> {
    pub layout: &'a wgpu::BindGroupLayout,
    pub samplers: &'a Samplers,
    /// Shown for an image that cannot be decoded (with `keep_going`).
    pub checker: &'a GpuTexture,
    pub keep_going: bool,
    /// Samplers for the wrap modes other than repeat-repeat, made on first
    /// use and kept by the registry.
    pub wrap_samplers: &'a mut HashMap<(TextureWrap, TextureWrap), Samplers>,
    pub warnings: &'a mut Warnings,
}

impl GltfLoad<'_> {
    /// Uploads a model's parts and their textures into `cache` under keys
    /// of `load`, and returns their table entry. A texture that fails to
    /// decode is an error naming the file and the image, or with
    /// `keep_going` a warning and a checkerboard.
    pub fn load(
        &mut self,
        gpu: &Gpu,
        file: &FileRef,
        model: GltfModel,
        load: LoadId,
        cache: &mut AssetCache,
    ) -> Result<LoadedParts, RenderError> {
        for message in &model.warnings {
            let kind = AssetWarningKind::Gltf {
                path: file.path.clone(),
                message: message.clone(),
            };
            self.warnings.push(AssetWarning::at(file, kind));
        }
        let textures = self.part_textures(gpu, file, &model, load, cache)?;
        let bounds = MeshBounds::of(&model.merged());
        let restart = gpu.caps.primitive_restart;
        let mut parts = Vec::with_capacity(model.parts.len());
        for (k, part) in model.parts.into_iter().enumerate() {
            let key = MeshKey::Part {
                file: file.path.clone(),
                load,
                index: k,
            };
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
            cache.meshes.insert(key.clone(), gpu_mesh);
            parts.push(LoadedPart {
                mesh_key: key,
                material,
                texture,
            });
        }
        Ok(LoadedParts {
            bounds,
            parts,
            textures: textures.into_iter().map(|(_, key)| key).collect(),
        })
    }

    /// Decodes and uploads each (image, wrap mode) the parts use; returns
    /// them with their cache keys.
    #[allow(clippy::type_complexity)]
    fn part_textures(
        &mut self,
        gpu: &Gpu,
        file: &FileRef,
        model: &GltfModel,
        load: LoadId,
        cache: &mut AssetCache,
    ) -> Result<Vec<((usize, TextureWrap, TextureWrap), TextureKey)>, RenderError> {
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
                        self.warnings.push(AssetWarning::at(file, kind));
                    }
                    Some(d.image)
                }
                Err(why) => {
                    if !self.keep_going {
                        return Err(RenderError::Model {
                            path: file.path.clone(),
                            span: file.span.clone(),
                            message: format!("{}: {why}", image.label),
                        });
                    }
                    self.warnings.push(RenderWarning::GltfImageUnreadable {
                        path: file.path.clone(),
                        span: file.span.clone(),
                        image: image.label.clone(),
                        message: why.to_string(),
                    });
                    None
                }
            };
            let key = TextureKey::Embedded {
                file: file.path.clone(),
                load,
                index: out.len(),
            };
            let tex = match pixels {
                Some(img) => {
                    let label = format!("{} {}", file.written, image.label);
                    self.upload_part_texture(gpu, img, &label, t.wrap_s, t.wrap_t)
                }
                None => self.checker.clone(),
            };
            cache.textures.insert(key.clone(), tex);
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
    ) -> GpuTexture {
        let layout = self.layout;
        if (s, t) == (TextureWrap::Repeat, TextureWrap::Repeat) {
            return assets::upload_texture(
                &gpu.device,
                &gpu.queue,
                layout,
                self.samplers,
                img,
                label,
            );
        }
        let samplers = self.wrap_samplers.entry((s, t)).or_insert_with(|| {
            let desc = wgpu::SamplerDescriptor {
                label: Some("cena glTF sampler"),
                address_mode_u: address(s),
                address_mode_v: address(t),
                ..assets::sampler_desc()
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
}

//! A glTF model as parts: one mesh per material, so the renderer can draw
//! each with the file's own colours and base-colour texture instead of one
//! merged mesh in one XML colour.
//!
//! Primitives that share a material merge into one part (one draw call per
//! material, however many nodes the file has); node transforms are applied
//! as in the merged reader. Images are read as bytes (from a GLB buffer
//! view, a `data:` URI or a file next to the `.gltf`, through the same
//! [`Source`] as the file itself) but not decoded: the
//! renderer decodes them under its texture limits and says which image
//! failed.

use std::path::Path;

use glam::{Mat3, Vec2};

use super::gltf_material::{GltfMaterial, GltfTexture, TextureWrap, material_of};
use cena_source::{Disk, Source};

use super::gltf_read::{Imported, MeshSink, each_primitive, import, no_triangles, read_uri};
use crate::{Mesh, MeshError};

/// A glTF file's triangles, one part per material, and the images those
/// materials use.
#[derive(Debug, Clone)]
pub struct GltfModel {
    /// One part per material that has triangles, in the order primitives
    /// first use them (primitives with no material share one part); never
    /// empty.
    pub parts: Vec<GltfPart>,
    /// Indexed by [`GltfTexture::image`].
    pub images: Vec<GltfImage>,
    /// What the file has that cena does not draw (one line each, without
    /// the file name), for the caller to report.
    pub warnings: Vec<String>,
}

/// The primitives of one material, placed in the file's root coordinates.
#[derive(Debug, Clone)]
pub struct GltfPart {
    /// Every triangle of this material, with node transforms applied and v
    /// flipped to cena's bottom-left origin.
    pub mesh: Mesh,
    /// `None` for primitives with no material: those take the scene's.
    pub material: Option<GltfMaterial>,
}

/// An image a base-colour texture uses, as bytes still to be decoded.
#[derive(Debug, Clone)]
pub struct GltfImage {
    /// `image N` with its name or URI, for messages.
    pub label: String,
    /// The encoded bytes, or why they could not be read (a missing file,
    /// a bad `data:` URI, a buffer view outside its buffer). Bytes from a
    /// URI are zero-padded to a multiple of 4, as glTF buffers are; image
    /// decoders ignore the tail.
    pub bytes: Result<Vec<u8>, String>,
}

impl GltfModel {
    /// Every part's mesh in one, as [`super::read_gltf`] reads it.
    pub fn merged(&self) -> Mesh {
        let mut vertices = Vec::new();
        let mut indices = Vec::new();
        for part in &self.parts {
            let base = vertices.len() as u32;
            vertices.extend_from_slice(&part.mesh.vertices);
            indices.extend(
                part.mesh
                    .triangles()
                    .into_iter()
                    .flatten()
                    .map(|i| i + base),
            );
        }
        Mesh {
            vertices,
            primitives: crate::Primitives::Triangles(indices),
        }
    }
}

/// Reads a `.glb` (from `bytes`) or `.gltf` (from `path`, with its
/// external buffers and images) as parts, at the rest pose or with its
/// animations played to `time` seconds (as [`super::read_gltf_posed`]).
pub fn read_gltf_parts(
    path: &Path,
    bytes: &[u8],
    time: Option<f32>,
) -> Result<GltfModel, MeshError> {
    read_gltf_parts_from(&Disk, path, bytes, time)
}

/// [`read_gltf_parts`] with a `.gltf` (given with empty `bytes`), its
/// external buffers and its images read from `source` instead of the disk.
pub fn read_gltf_parts_from(
    source: &dyn Source,
    path: &Path,
    bytes: &[u8],
    time: Option<f32>,
) -> Result<GltfModel, MeshError> {
    let file = import(source, path, bytes)?;
    let mut warnings = Vec::new();
    let materials: Vec<GltfMaterial> = file
        .doc
        .materials()
        .map(|m| material_of(&m, &mut warnings))
        .collect();
    let mut sinks: Vec<(Option<usize>, MeshSink)> = Vec::new();
    let mut missing_normals = false;
    each_primitive(path, &file, time, |mesh, prim, world| {
        let key = prim.material().index().filter(|&i| i < materials.len());
        let slot = match sinks.iter().position(|(k, _)| *k == key) {
            Some(i) => i,
            None => {
                sinks.push((key, MeshSink::default()));
                sinks.len() - 1
            }
        };
        let sink = &mut sinks[slot].1;
        let first = sink.vertices.len();
        sink.append(path, &file, mesh, prim, world)?;
        let transform = key.and_then(|k| materials[k].base_color_texture.as_ref());
        if let Some(m) = transform.and_then(|t| t.uv_transform) {
            transform_uvs(&mut sink.vertices[first..], m);
        }
        Ok(())
    })?;
    let mut parts = Vec::with_capacity(sinks.len());
    for (key, mut sink) in sinks {
        for note in std::mem::take(&mut sink.skipped) {
            if !warnings.contains(&note) {
                warnings.push(note);
            }
        }
        if let Some((mesh, computed, repair)) = sink.finish() {
            missing_normals |= computed;
            warnings.extend(repair.message(mesh.vertices.len()));
            parts.push(GltfPart {
                mesh,
                material: key.map(|k| materials[k].clone()),
            });
        }
    }
    if parts.is_empty() {
        return Err(no_triangles(path));
    }
    if missing_normals {
        warnings.push("some meshes have no normals; computed smooth ones".into());
    }
    let images = read_images(source, &file, &mut parts);
    Ok(GltfModel {
        parts,
        images,
        warnings,
    })
}

/// Applies a `KHR_texture_transform` matrix (in glTF's UV space, v down)
/// to vertices whose v is already flipped to cena's (v up).
fn transform_uvs(vertices: &mut [crate::Vertex], m: Mat3) {
    for v in vertices {
        let gltf_uv = Vec2::new(v.uv[0], 1.0 - v.uv[1]);
        let t = m.transform_point2(gltf_uv);
        v.uv = [t.x, 1.0 - t.y];
    }
}

/// Reads the images the parts' textures name, renumbering them densely in
/// the order first used (a file's unused images are never read).
fn read_images(source: &dyn Source, file: &Imported, parts: &mut [GltfPart]) -> Vec<GltfImage> {
    let mut order: Vec<usize> = Vec::new();
    for part in parts.iter_mut() {
        let Some(tex) = part
            .material
            .as_mut()
            .and_then(|m| m.base_color_texture.as_mut())
        else {
            continue;
        };
        tex.image = match order.iter().position(|&i| i == tex.image) {
            Some(k) => k,
            None => {
                order.push(tex.image);
                order.len() - 1
            }
        };
    }
    order
        .into_iter()
        .map(|i| match file.doc.images().nth(i) {
            Some(image) => read_image(source, file, &image),
            None => GltfImage {
                label: format!("image {i}"),
                bytes: Err("no such image in the file".into()),
            },
        })
        .collect()
}

fn read_image(source: &dyn Source, file: &Imported, image: &gltf::Image) -> GltfImage {
    let label = match (image.name(), image.source()) {
        (Some(name), _) => format!("image {} ('{name}')", image.index()),
        (None, gltf::image::Source::Uri { uri, .. }) if !uri.starts_with("data:") => {
            format!("image {} ('{uri}')", image.index())
        }
        _ => format!("image {}", image.index()),
    };
    let bytes = match image.source() {
        gltf::image::Source::View { view, .. } => {
            let buffer = file.buffers.get(view.buffer().index()).map(|d| &d.0[..]);
            let end = view.offset().checked_add(view.length());
            match (buffer, end) {
                (Some(b), Some(end)) if end <= b.len() => Ok(b[view.offset()..end].to_vec()),
                _ => Err(format!(
                    "buffer view {} lies outside its buffer",
                    view.index()
                )),
            }
        }
        gltf::image::Source::Uri { uri, .. } => match read_uri(source, file.base.as_deref(), uri) {
            Some(read) => read.map_err(|e| describe_uri_error(uri, file.base.as_deref(), e)),
            None => Err(format!(
                "cannot read '{uri}': its %-escapes do not decode to UTF-8 text"
            )),
        },
    };
    GltfImage { label, bytes }
}

fn describe_uri_error(uri: &str, base: Option<&Path>, e: gltf::Error) -> String {
    if uri.starts_with("data:") {
        return format!("its data: URI does not decode ({e})");
    }
    match (e, base) {
        (gltf::Error::Io(io), Some(base)) => {
            format!("cannot read {}: {io}", base.join(uri).display())
        }
        (_, None) => format!(
            "it names the file '{uri}', but a .glb must embed its images (a buffer view or \
             a data: URI)"
        ),
        (e, _) => format!("cannot read '{uri}': {e}"),
    }
}

/// The wrap mode as a name, for messages and `inspect`.
pub fn wrap_name(w: TextureWrap) -> &'static str {
    match w {
        TextureWrap::Repeat => "repeat",
        TextureWrap::ClampToEdge => "clamp",
        TextureWrap::MirroredRepeat => "mirror",
    }
}

impl GltfTexture {
    /// Both wrap modes, `s t`, as [`wrap_name`] spells them.
    pub fn wrap_names(&self) -> String {
        format!("{} {}", wrap_name(self.wrap_s), wrap_name(self.wrap_t))
    }
}

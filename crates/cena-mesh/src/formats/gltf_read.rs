//! Reading a glTF scene as one cena model: every triangle primitive of every
//! node of the default scene, placed by the node hierarchy's transforms and
//! merged into one mesh (for the generator, export and inspect, which want
//! one mesh), or kept as one part per material ([`super::gltf_parts`], for
//! the renderer).
//!
//! The pose is the file's rest pose (each node's own TRS or matrix), or the
//! pose of its animations at a time: the exporter writes each animated
//! transform as its own looping animation, so every animation here loops
//! with its own duration. That lets a test re-import an exported scene at
//! t = 5 and compare it with the original.

use std::path::Path;

use glam::{Mat3, Mat4, Quat, Vec3};
use gltf::animation::Interpolation;

use cena_source::{Disk, Source};

use crate::normals::NormalRepair;
use crate::{Mesh, MeshError, Primitives, Vertex};

/// A parsed glTF file with its buffers (images are not decoded here: the
/// renderer decodes the ones it uses, under its own size limits).
pub(super) struct Imported {
    pub doc: gltf::Document,
    pub buffers: Vec<gltf::buffer::Data>,
    /// The folder a `.gltf`'s external buffers and images are resolved
    /// against; `None` for a `.glb`, which must hold (or `data:`-encode)
    /// everything it uses, so bytes from anywhere cannot make cena read
    /// other files.
    pub base: Option<std::path::PathBuf>,
}

pub(super) fn import(
    source: &dyn Source,
    path: &Path,
    bytes: &[u8],
) -> Result<Imported, MeshError> {
    let is_text = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("gltf"));
    let owned;
    let bytes = if is_text && bytes.is_empty() {
        owned = source.read(path).map_err(|e| MeshError::io(path, e))?;
        &owned[..]
    } else {
        bytes
    };
    let base = is_text.then(|| match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    });
    // `None` (a panic in the gltf crate, or a URI whose %-escapes are not
    // UTF-8, where the gltf crate's own importer panicked) is one message.
    let imported = without_panicking(|| {
        let gltf::Gltf { document, blob } = match gltf::Gltf::from_slice(bytes) {
            Ok(g) => g,
            Err(e) => return Some(Err(e)),
        };
        let buffers = import_buffers(source, &document, base.as_deref(), blob)?;
        Some(buffers.map(|b| (document, b)))
    })
    .flatten()
    .ok_or_else(|| {
        MeshError::invalid(
            path,
            "not a readable glTF file: its JSON refers to objects that do not exist",
        )
    })?;
    let (doc, buffers) =
        imported.map_err(
            |e| match (&e, missing_buffer(source, bytes, base.as_deref())) {
                (gltf::Error::Io(_), Some(missing)) => MeshError::invalid(path, missing),
                _ => MeshError::invalid(
                    path,
                    unsupported_extension(&e.to_string()).unwrap_or_else(|| {
                        format!(
                            "not a readable glTF file: {}",
                            e.to_string().trim_end_matches(';')
                        )
                    }),
                ),
            },
        )?;
    Ok(Imported { doc, buffers, base })
}

/// The document's buffers, as `gltf::import_buffers` reads them (the GLB's
/// binary chunk, `data:` URIs, files relative to `base`, each zero-padded
/// to a multiple of 4 and no shorter than its declared length) but with
/// files read from `source`. `None` for a URI whose %-escapes do not
/// decode to UTF-8.
fn import_buffers(
    source: &dyn Source,
    document: &gltf::Document,
    base: Option<&Path>,
    mut blob: Option<Vec<u8>>,
) -> Option<gltf::Result<Vec<gltf::buffer::Data>>> {
    let mut buffers = Vec::new();
    for buffer in document.buffers() {
        let data = match buffer.source() {
            gltf::buffer::Source::Bin => {
                gltf::buffer::Data::from_source_and_blob(gltf::buffer::Source::Bin, None, &mut blob)
            }
            gltf::buffer::Source::Uri(uri) => read_uri(source, base, uri)?.map(gltf::buffer::Data),
        };
        let data = match data {
            Ok(d) => d,
            Err(e) => return Some(Err(e)),
        };
        if data.len() < buffer.length() {
            return Some(Err(gltf::Error::BufferLength {
                buffer: buffer.index(),
                expected: buffer.length(),
                actual: data.len(),
            }));
        }
        buffers.push(data);
    }
    Some(Ok(buffers))
}

/// The bytes a buffer's or image's URI names, zero-padded to a multiple of
/// 4, resolved as the gltf crate resolves them but with files read from
/// `source`: `data:` URIs decoded (by the gltf crate, which reads no file
/// for them), `file:` URIs as absolute paths, and anything without a
/// scheme percent-decoded and taken relative to `base`, the `.gltf`'s
/// folder. With no `base` (a `.glb`) only `data:` URIs are read. `None`
/// when the %-escapes do not decode to UTF-8.
pub(super) fn read_uri(
    source: &dyn Source,
    base: Option<&Path>,
    uri: &str,
) -> Option<gltf::Result<Vec<u8>>> {
    let file = if uri.contains(':') {
        if uri.starts_with("data:") {
            let data = gltf::buffer::Data::from_source(gltf::buffer::Source::Uri(uri), None);
            return Some(data.map(|d| d.0));
        }
        match uri
            .strip_prefix("file://")
            .or_else(|| uri.strip_prefix("file:"))
        {
            Some(rest) => std::path::PathBuf::from(rest),
            None => return Some(Err(gltf::Error::UnsupportedScheme)),
        }
    } else {
        let decoded = urlencoding::decode(uri).ok()?;
        match base {
            Some(base) => base.join(&*decoded),
            None => return Some(Err(gltf::Error::ExternalReferenceInSliceImport)),
        }
    };
    if base.is_none() {
        return Some(Err(gltf::Error::ExternalReferenceInSliceImport));
    }
    Some(source.read(&file).map_err(gltf::Error::Io).map(|mut data| {
        while data.len() % 4 != 0 {
            data.push(0);
        }
        data
    }))
}

/// The message for a file that requires an extension cena does not read
/// (the gltf crate says `extensionsRequired[0] = "X": Unsupported
/// extension`), naming it, what makes such files, and what to do instead.
fn unsupported_extension(error: &str) -> Option<String> {
    let at = error.find(": Unsupported extension")?;
    let name = error[..at].rsplit('"').nth(1)?;
    let hint = match name {
        "KHR_draco_mesh_compression" => {
            "Draco-compressed geometry; export the model without Draco compression"
        }
        "KHR_mesh_quantization" => {
            "quantized vertex attributes, as gltfpack writes by default; run gltfpack with -noq, \
             or export from the modelling tool directly"
        }
        "EXT_meshopt_compression" => "meshopt-compressed buffers; run gltfpack without -c/-cc",
        "KHR_texture_basisu" => "KTX2/Basis textures; export with PNG or JPEG textures",
        _ => "export the model without it",
    };
    Some(format!(
        "the file requires the glTF extension {name}, which cena does not read: {hint}"
    ))
}

/// Which external buffer of a `.gltf` is missing, named as its JSON writes
/// it and as cena looked for it (the gltf crate's error names neither).
fn missing_buffer(source: &dyn Source, bytes: &[u8], base: Option<&Path>) -> Option<String> {
    let base = base?;
    let gltf = gltf::Gltf::from_slice(bytes).ok()?;
    gltf.buffers().find_map(|b| match b.source() {
        gltf::buffer::Source::Uri(uri) if !uri.starts_with("data:") => {
            let file = base.join(uri);
            (!source.is_file(&file)).then(|| {
                format!(
                    "buffer {} ('{uri}') not found: expected the file {}",
                    b.index(),
                    file.display()
                )
            })
        }
        _ => None,
    })
}

thread_local! {
    static QUIET_PANICS: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f`, turning a panic into `None` without printing it. The gltf crate
/// (1.4) indexes some arrays during validation before checking the index, so
/// a hostile file can make it panic (found by fuzzing); bad input must give
/// an error, not a crash or a panic message.
fn without_panicking<T>(f: impl FnOnce() -> T) -> Option<T> {
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !QUIET_PANICS.with(std::cell::Cell::get) {
                previous(info);
            }
        }));
    });
    QUIET_PANICS.with(|q| q.set(true));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).ok();
    QUIET_PANICS.with(|q| q.set(false));
    result
}

/// Reads a `.glb` (from `bytes`) or `.gltf` (from `path`, with its external
/// buffers) into one mesh in the coordinates of the scene root. `time`
/// `None` gives the rest pose; `Some(t)` plays every animation to `t`
/// seconds (each looping over its own length).
pub fn read_gltf_posed(path: &Path, bytes: &[u8], time: Option<f32>) -> Result<Mesh, MeshError> {
    read_gltf_posed_from(&Disk, path, bytes, time)
}

/// [`read_gltf_posed`] with a `.gltf` (given with empty `bytes`) and its
/// external buffers read from `source` instead of the disk.
pub fn read_gltf_posed_from(
    source: &dyn Source,
    path: &Path,
    bytes: &[u8],
    time: Option<f32>,
) -> Result<Mesh, MeshError> {
    let file = import(source, path, bytes)?;
    let mut out = MeshSink::default();
    each_primitive(path, &file, time, |mesh, prim, world| {
        out.append(path, &file, mesh, prim, world)
    })?;
    for note in std::mem::take(&mut out.skipped) {
        tracing::warn!("{}: {note}", path.display());
    }
    match out.finish() {
        Some((mesh, computed, repair)) => {
            if computed {
                tracing::warn!(
                    "{}: some meshes have no normals; computed smooth ones",
                    path.display()
                );
            }
            super::warn_repaired(path, repair, mesh.vertices.len());
            Ok(mesh)
        }
        None => Err(no_triangles(path)),
    }
}

/// The error for a file with nothing to draw.
pub(super) fn no_triangles(path: &Path) -> MeshError {
    MeshError::invalid(path, "the glTF file holds no triangle meshes in its scene")
}

/// Calls `visit` with every primitive of every placed node (see
/// [`placed_nodes`]) and the node's world matrix at `time`.
pub(super) fn each_primitive(
    path: &Path,
    file: &Imported,
    time: Option<f32>,
    mut visit: impl FnMut(&gltf::Mesh, &gltf::Primitive, Mat4) -> Result<(), MeshError>,
) -> Result<(), MeshError> {
    let locals = local_matrices(file, time);
    for (node, world) in placed_nodes(&file.doc, &locals) {
        if let Some(mesh) = node.mesh() {
            for prim in mesh.primitives() {
                check_accessors(path, &mesh, &prim)?;
                // The accessor checks above cover what the gltf crate's
                // readers assume; this is the net for anything they miss.
                without_panicking(|| visit(&mesh, &prim, world)).ok_or_else(|| {
                    MeshError::invalid(path, "not a readable glTF file: a mesh's data is malformed")
                })??;
            }
        }
    }
    Ok(())
}

/// The accessor types a primitive's readers assume, checked before reading:
/// the gltf crate (1.4) hits `unreachable!` on, say, a TEXCOORD_0 of u32
/// (found by fuzzing).
fn check_accessors(
    path: &Path,
    mesh: &gltf::Mesh,
    prim: &gltf::Primitive,
) -> Result<(), MeshError> {
    use gltf::accessor::{DataType as D, Dimensions as N};
    let name = mesh.name().unwrap_or("");
    for (semantic, accessor) in prim.attributes() {
        let (dt, dim) = (accessor.data_type(), accessor.dimensions());
        let norm = accessor.normalized();
        let (ok, expected) = match semantic {
            gltf::Semantic::Positions | gltf::Semantic::Normals => {
                (dt == D::F32 && dim == N::Vec3, "VEC3 of floats")
            }
            gltf::Semantic::TexCoords(_) => (
                dim == N::Vec2 && (dt == D::F32 || (norm && matches!(dt, D::U8 | D::U16))),
                "VEC2 of floats or of normalized unsigned bytes or shorts",
            ),
            _ => continue,
        };
        if !ok {
            return Err(MeshError::invalid(
                path,
                format!(
                    "mesh '{name}': attribute {semantic:?} is {dim:?} of {dt:?} (expected {expected})"
                ),
            ));
        }
    }
    if let Some(ix) = prim.indices() {
        let dt = ix.data_type();
        if ix.dimensions() != N::Scalar || !matches!(dt, D::U8 | D::U16 | D::U32) {
            return Err(MeshError::invalid(
                path,
                format!(
                    "mesh '{name}': indices are {:?} of {dt:?} (expected scalar unsigned bytes, shorts or ints)",
                    ix.dimensions()
                ),
            ));
        }
    }
    Ok(())
}

/// Each node's local matrix: its own transform, with animated channels
/// replacing the parts they drive.
fn local_matrices(file: &Imported, time: Option<f32>) -> Vec<Mat4> {
    let mut trs: Vec<(Vec3, Quat, Vec3)> = file
        .doc
        .nodes()
        .map(|n| {
            let (t, r, s) = n.transform().decomposed();
            (Vec3::from(t), Quat::from_array(r), Vec3::from(s))
        })
        .collect();
    if let Some(t) = time {
        for anim in file.doc.animations() {
            apply_animation(file, &anim, t, &mut trs);
        }
    }
    trs.into_iter()
        .map(|(t, r, s)| Mat4::from_scale_rotation_translation(s, r.normalize(), t))
        .collect()
}

/// Sets the channels of one animation, looped over its own length, at `t`.
fn apply_animation(
    file: &Imported,
    anim: &gltf::Animation,
    t: f32,
    trs: &mut [(Vec3, Quat, Vec3)],
) {
    let buffers = |b: gltf::Buffer| file.buffers.get(b.index()).map(|d| &d.0[..]);
    let duration = anim
        .channels()
        .filter_map(|c| c.reader(buffers).read_inputs()?.last())
        .fold(0.0f32, f32::max);
    let local = if duration > 0.0 {
        (f64::from(t).rem_euclid(f64::from(duration))) as f32
    } else {
        0.0
    };
    for channel in anim.channels() {
        let Some(slot) = trs.get_mut(channel.target().node().index()) else {
            continue;
        };
        let reader = channel.reader(buffers);
        let Some(inputs) = reader.read_inputs() else {
            continue;
        };
        let inputs: Vec<f32> = inputs.collect();
        let mode = channel.sampler().interpolation();
        match reader.read_outputs() {
            Some(gltf::animation::util::ReadOutputs::Translations(v)) => {
                let v: Vec<Vec3> = v.map(Vec3::from).collect();
                if let Some(p) = sample(&inputs, &v, mode, local, Vec3::lerp) {
                    slot.0 = p;
                }
            }
            Some(gltf::animation::util::ReadOutputs::Scales(v)) => {
                let v: Vec<Vec3> = v.map(Vec3::from).collect();
                if let Some(s) = sample(&inputs, &v, mode, local, Vec3::lerp) {
                    slot.2 = s;
                }
            }
            Some(gltf::animation::util::ReadOutputs::Rotations(v)) => {
                let v: Vec<Quat> = v.into_f32().map(Quat::from_array).collect();
                if let Some(q) = sample(&inputs, &v, mode, local, Quat::slerp) {
                    slot.1 = q;
                }
            }
            _ => {}
        }
    }
}

/// The value of a sampler at `t`: clamped outside the keys, STEP holds,
/// LINEAR interpolates, CUBICSPLINE uses each key's value (its tangents are
/// dropped, which is exact at the keys).
fn sample<T: Copy>(
    inputs: &[f32],
    outputs: &[T],
    mode: Interpolation,
    t: f32,
    mix: impl Fn(T, T, f32) -> T,
) -> Option<T> {
    let values: Vec<T> = if mode == Interpolation::CubicSpline {
        outputs.iter().skip(1).step_by(3).copied().collect()
    } else {
        outputs.to_vec()
    };
    let n = inputs.len().min(values.len());
    if n == 0 {
        return None;
    }
    let k = inputs[..n].partition_point(|&x| x <= t);
    if k == 0 {
        return Some(values[0]);
    }
    if k >= n {
        return Some(values[n - 1]);
    }
    let (t0, t1) = (inputs[k - 1], inputs[k]);
    if mode == Interpolation::Step || t1 <= t0 {
        return Some(values[k - 1]);
    }
    Some(mix(values[k - 1], values[k], (t - t0) / (t1 - t0)))
}

/// Every node reachable from the default scene (or, with no scene, every
/// node that has no parent) with its world matrix. Iterative, and each node
/// is visited at most once, so a malformed file with a cycle still ends.
fn placed_nodes<'a>(doc: &'a gltf::Document, locals: &[Mat4]) -> Vec<(gltf::Node<'a>, Mat4)> {
    let roots: Vec<gltf::Node> = match doc.default_scene().or_else(|| doc.scenes().next()) {
        Some(scene) => scene.nodes().collect(),
        None => {
            let mut is_child = vec![false; doc.nodes().len()];
            for n in doc.nodes() {
                for c in n.children() {
                    is_child[c.index()] = true;
                }
            }
            doc.nodes().filter(|n| !is_child[n.index()]).collect()
        }
    };
    let mut seen = vec![false; doc.nodes().len()];
    let mut stack: Vec<(gltf::Node, Mat4)> = roots
        .into_iter()
        .rev()
        .map(|n| (n, Mat4::IDENTITY))
        .collect();
    let mut out = Vec::new();
    while let Some((node, parent)) = stack.pop() {
        if std::mem::replace(&mut seen[node.index()], true) {
            continue;
        }
        let world = parent * locals[node.index()];
        let children: Vec<gltf::Node> = node.children().collect();
        stack.extend(children.into_iter().rev().map(|c| (c, world)));
        out.push((node, world));
    }
    out
}

/// A primitive's indices as a triangle list: strips and fans unrolled,
/// every other strip triangle turned so all keep the first one's winding,
/// and triangles that repeat a vertex (strip joins) left out.
fn triangle_list(mode: gltf::mesh::Mode, list: Vec<u32>) -> Vec<u32> {
    use gltf::mesh::Mode;
    let n = list.len();
    let tris: Vec<[u32; 3]> = match mode {
        Mode::TriangleStrip => (0..n.saturating_sub(2))
            .map(|i| {
                let (a, b, c) = (list[i], list[i + 1], list[i + 2]);
                if i % 2 == 0 { [a, b, c] } else { [b, a, c] }
            })
            .collect(),
        Mode::TriangleFan => (1..n.saturating_sub(1))
            .map(|i| [list[0], list[i], list[i + 1]])
            .collect(),
        _ => return list,
    };
    tris.into_iter()
        .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
        .flatten()
        .collect()
}

/// Collects transformed primitives into one triangle list.
#[derive(Default)]
pub(super) struct MeshSink {
    pub vertices: Vec<Vertex>,
    indices: Vec<u32>,
    missing_normals: bool,
    /// Why primitives were left out (points and lines), each once.
    pub skipped: Vec<String>,
}

impl MeshSink {
    pub fn append(
        &mut self,
        path: &Path,
        file: &Imported,
        mesh: &gltf::Mesh,
        prim: &gltf::Primitive,
        world: Mat4,
    ) -> Result<(), MeshError> {
        use gltf::mesh::Mode;
        if !matches!(
            prim.mode(),
            Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
        ) {
            // Points and lines (CAD exports carry edge lines beside the
            // surfaces) have no faces to shade.
            let note = format!(
                "mesh '{}' has a {:?} primitive, which is not drawn (only triangles are)",
                mesh.name().unwrap_or(""),
                prim.mode()
            );
            if !self.skipped.contains(&note) {
                self.skipped.push(note);
            }
            return Ok(());
        }
        let r = prim.reader(|b| file.buffers.get(b.index()).map(|d| &d.0[..]));
        let Some(pos) = r.read_positions() else {
            return Ok(());
        };
        let pos: Vec<[f32; 3]> = pos.collect();
        let nrm: Option<Vec<[f32; 3]>> = r.read_normals().map(Iterator::collect);
        self.missing_normals |= nrm.is_none();
        let uv: Option<Vec<[f32; 2]>> = r.read_tex_coords(0).map(|t| t.into_f32().collect());
        let name = mesh.name().unwrap_or("");
        let flat = |v: &[[f32; 3]]| v.iter().flatten().copied().collect::<Vec<f32>>();
        finite(path, name, "POSITION", &flat(&pos))?;
        if let Some(n) = &nrm {
            finite(path, name, "NORMAL", &flat(n))?;
        }
        if let Some(t) = &uv {
            let t: Vec<f32> = t.iter().flatten().copied().collect();
            finite(path, name, "TEXCOORD_0", &t)?;
        }
        let normal_m = Mat3::from_mat4(world).inverse().transpose();
        let normal_m = if normal_m.is_finite() {
            normal_m
        } else {
            Mat3::IDENTITY
        };
        let base = self.vertices.len() as u32;
        for (i, &p) in pos.iter().enumerate() {
            let n = nrm.as_ref().and_then(|n| n.get(i).copied());
            let n = n.map_or(Vec3::ZERO, |n| {
                (normal_m * Vec3::from(n)).normalize_or_zero()
            });
            let t = uv
                .as_ref()
                .and_then(|t| t.get(i).copied())
                .map_or([0.0; 2], |t| [t[0], 1.0 - t[1]]);
            let p = world.transform_point3(Vec3::from(p));
            if !p.is_finite() {
                return Err(MeshError::invalid(
                    path,
                    format!(
                        "mesh '{name}': vertex {i} is not finite once placed by its node's \
                         transform (expected finite node matrices)"
                    ),
                ));
            }
            self.vertices.push(Vertex::new(p.into(), n.into(), t));
        }
        let count = pos.len() as u32;
        let list: Vec<u32> = match r.read_indices() {
            Some(ix) => ix.into_u32().collect(),
            None => (0..count).collect(),
        };
        let list = triangle_list(prim.mode(), list);
        if let Some(&bad) = list.iter().find(|&&i| i >= count) {
            return Err(MeshError::invalid(
                path,
                format!(
                    "mesh '{}': index {bad} out of range ({count} vertices)",
                    mesh.name().unwrap_or("")
                ),
            ));
        }
        // A mirroring transform turns the winding round; swap two corners so
        // the front faces still face out.
        let mirrored = Mat3::from_mat4(world).determinant() < 0.0;
        for tri in list.chunks_exact(3) {
            let (a, b, c) = (tri[0] + base, tri[1] + base, tri[2] + base);
            self.indices
                .extend(if mirrored { [b, a, c] } else { [a, b, c] });
        }
        Ok(())
    }

    /// The mesh, and whether its normals were computed (some primitive had
    /// none) or else which were repaired; `None` when nothing was appended.
    pub fn finish(self) -> Option<(Mesh, bool, NormalRepair)> {
        if self.vertices.is_empty() {
            return None;
        }
        let mut out = Mesh {
            vertices: self.vertices,
            primitives: Primitives::Triangles(self.indices),
        };
        let mut repair = NormalRepair::default();
        if self.missing_normals {
            crate::normals::compute_smooth_normals(&mut out);
        } else {
            repair = crate::normals::repair_normals(&mut out);
        }
        Some((out, self.missing_normals, repair))
    }
}

/// Refuses NaN and infinite attribute values, naming the attribute and the
/// vertex: they would reach the GPU and make the model's pixels NaN.
fn finite(path: &Path, mesh: &str, attribute: &str, values: &[f32]) -> Result<(), MeshError> {
    let width = match attribute {
        "TEXCOORD_0" => 2,
        _ => 3,
    };
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(MeshError::invalid(
            path,
            format!(
                "mesh '{mesh}': {attribute} of vertex {} is {}, expected a finite number",
                k / width,
                values[k]
            ),
        )),
    }
}

#[cfg(test)]
#[path = "gltf_read_tests.rs"]
mod finite_tests;

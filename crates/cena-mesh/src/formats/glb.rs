//! glTF 2.0: a binary (`.glb`) writer built to be reused by a whole-scene
//! exporter ([`GlbBuilder`] collects meshes, materials and nodes, then
//! `finish` lays out the container), and a reader for `.glb`/`.gltf` that
//! merges every triangle primitive into one mesh.
//!
//! glTF puts the UV origin at the image's top left while cena (like OpenGL
//! and the course) puts it at the bottom left, so v is flipped both ways.

use std::path::Path;

use serde_json::{Value, json};

use crate::{Mesh, MeshError, Vertex};

const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;

/// Accumulates glTF objects and one binary buffer.
#[derive(Debug, Default)]
pub struct GlbBuilder {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
    meshes: Vec<Value>,
    materials: Vec<Value>,
    nodes: Vec<Value>,
    extensions_used: Vec<String>,
    /// Other top-level arrays (images, textures, samplers, cameras,
    /// animations), by their glTF key.
    others: serde_json::Map<String, Value>,
    /// Top-level `extensions` (e.g. KHR_lights_punctual's light list).
    root_extensions: serde_json::Map<String, Value>,
}

/// The accessors of one mesh's geometry, so several glTF meshes (one per
/// material) can share the same vertex and index data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GlbGeometry {
    /// Accessor of the `VEC3` positions (with min/max), glTF's `POSITION`.
    pub position: usize,
    /// Accessor of the `VEC3` normals, glTF's `NORMAL`.
    pub normal: usize,
    /// Accessor of the `VEC2` texture coordinates (v already flipped to
    /// glTF's top-left origin), glTF's `TEXCOORD_0`.
    pub uv: usize,
    /// Accessor of the `u32` triangle-list indices.
    pub indices: usize,
}

impl GlbBuilder {
    /// An empty document with an empty binary buffer; add objects, then
    /// [`GlbBuilder::finish`].
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends bytes as a buffer view (4-byte aligned) and returns its index.
    pub fn add_view(&mut self, bytes: &[u8], stride: Option<usize>, target: Option<u32>) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        let mut v = json!({ "buffer": 0, "byteOffset": self.bin.len(), "byteLength": bytes.len() });
        if let Some(s) = stride {
            v["byteStride"] = json!(s);
        }
        if let Some(t) = target {
            v["target"] = json!(t);
        }
        self.bin.extend_from_slice(bytes);
        self.views.push(v);
        self.views.len() - 1
    }

    /// Adds an accessor object (the caller fills in view, type, count, …).
    pub fn add_accessor(&mut self, accessor: Value) -> usize {
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }

    /// Adds a material object and returns its index.
    pub fn add_material(&mut self, material: Value) -> usize {
        self.materials.push(material);
        self.materials.len() - 1
    }

    /// Adds a node object (mesh, children, matrix, …) and returns its index.
    pub fn add_node(&mut self, node: Value) -> usize {
        self.nodes.push(node);
        self.nodes.len() - 1
    }

    /// Records an extension name for `extensionsUsed`.
    pub fn use_extension(&mut self, name: &str) {
        if !self.extensions_used.iter().any(|e| e == name) {
            self.extensions_used.push(name.to_string());
        }
    }

    /// Adds an object to the top-level array `key` (`"images"`,
    /// `"textures"`, `"samplers"`, `"cameras"`, `"animations"`, …) and
    /// returns its index there.
    pub fn add_object(&mut self, key: &str, value: Value) -> usize {
        let entry = self
            .others
            .entry(key.to_string())
            .or_insert_with(|| Value::Array(Vec::new()));
        let arr = entry
            .as_array_mut()
            .expect("only add_object inserts here, always arrays");
        arr.push(value);
        arr.len() - 1
    }

    /// Sets a top-level extension object and records its name as used.
    pub fn set_extension(&mut self, name: &str, value: Value) {
        self.use_extension(name);
        self.root_extensions.insert(name.to_string(), value);
    }

    /// A node added earlier, to attach children or a mesh afterwards.
    pub fn node_mut(&mut self, index: usize) -> Option<&mut Value> {
        self.nodes.get_mut(index)
    }

    /// Adds `mesh` as one indexed-triangle primitive with POSITION (with
    /// min/max), NORMAL and TEXCOORD_0; returns the glTF mesh index.
    pub fn add_mesh(&mut self, mesh: &Mesh, name: &str, material: Option<usize>) -> usize {
        let geometry = self.add_geometry(mesh);
        self.add_mesh_from(geometry, name, material)
    }

    /// A glTF mesh drawing `geometry` with `material`; many meshes may share
    /// one geometry (the same model file with different colours).
    pub fn add_mesh_from(
        &mut self,
        geometry: GlbGeometry,
        name: &str,
        material: Option<usize>,
    ) -> usize {
        let mut prim = json!({"attributes": {"POSITION": geometry.position,
            "NORMAL": geometry.normal, "TEXCOORD_0": geometry.uv},
            "indices": geometry.indices, "mode": 4});
        if let Some(m) = material {
            prim["material"] = json!(m);
        }
        self.meshes
            .push(json!({"name": name, "primitives": [prim]}));
        self.meshes.len() - 1
    }

    /// Writes `mesh`'s vertices (interleaved, v flipped) and triangle
    /// indices once and returns their accessors.
    pub fn add_geometry(&mut self, mesh: &Mesh) -> GlbGeometry {
        let mut interleaved: Vec<Vertex> = mesh.vertices.clone();
        for v in &mut interleaved {
            v.uv[1] = 1.0 - v.uv[1];
        }
        let (mut lo, mut hi) = mesh.bounds().unwrap_or(([0.0; 3], [0.0; 3]));
        // min/max must be exact f32 values; -0.0 prints as -0.0 in JSON,
        // which validators accept, but normalise for tidiness.
        lo = lo.map(|c| c + 0.0);
        hi = hi.map(|c| c + 0.0);
        let vview = self.add_view(
            &le_bytes::<f32>(bytemuck::cast_slice(&interleaved)),
            Some(32),
            Some(ARRAY_BUFFER),
        );
        let count = interleaved.len();
        let pos = self.add_accessor(
            json!({"bufferView": vview, "byteOffset": 0, "componentType": FLOAT,
            "count": count, "type": "VEC3", "min": lo, "max": hi}),
        );
        let nrm = self.add_accessor(
            json!({"bufferView": vview, "byteOffset": 12, "componentType": FLOAT,
            "count": count, "type": "VEC3"}),
        );
        let uv = self.add_accessor(
            json!({"bufferView": vview, "byteOffset": 24, "componentType": FLOAT,
            "count": count, "type": "VEC2"}),
        );
        let tris: Vec<u32> = mesh.triangles().into_iter().flatten().collect();
        let iview = self.add_view(&le_bytes(&tris), None, Some(ELEMENT_ARRAY_BUFFER));
        let idx = self.add_accessor(
            json!({"bufferView": iview, "byteOffset": 0, "componentType": UNSIGNED_INT,
            "count": tris.len(), "type": "SCALAR"}),
        );
        GlbGeometry {
            position: pos,
            normal: nrm,
            uv,
            indices: idx,
        }
    }

    /// Lays out the GLB container: header, JSON chunk padded with spaces,
    /// BIN chunk padded with zeros, both 4-byte aligned. `roots` are the
    /// nodes of the single scene.
    pub fn finish(mut self, roots: &[usize]) -> Vec<u8> {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        let mut doc = json!({
            "asset": {"version": "2.0", "generator": "cena"},
            "scene": 0,
            "scenes": [{"nodes": roots}],
        });
        // glTF forbids empty top-level arrays, so only present ones appear.
        for (key, list) in [
            ("nodes", self.nodes),
            ("meshes", self.meshes),
            ("accessors", self.accessors),
            ("bufferViews", self.views),
        ] {
            if !list.is_empty() {
                doc[key] = Value::Array(list);
            }
        }
        if roots.is_empty() {
            doc["scenes"] = json!([{}]);
        }
        if !self.bin.is_empty() {
            doc["buffers"] = json!([{"byteLength": self.bin.len()}]);
        }
        if !self.materials.is_empty() {
            doc["materials"] = json!(self.materials);
        }
        if !self.extensions_used.is_empty() {
            doc["extensionsUsed"] = json!(self.extensions_used);
        }
        if !self.root_extensions.is_empty() {
            doc["extensions"] = Value::Object(self.root_extensions);
        }
        for (key, value) in self.others {
            doc[key] = value;
        }
        let mut text = serde_json::to_vec(&doc).expect("JSON values always serialise");
        while !text.len().is_multiple_of(4) {
            text.push(b' ');
        }
        let bin_chunk = if self.bin.is_empty() {
            0
        } else {
            8 + self.bin.len()
        };
        let total = 12 + 8 + text.len() + bin_chunk;
        let mut out = Vec::with_capacity(total);
        out.extend_from_slice(b"glTF");
        out.extend_from_slice(&2u32.to_le_bytes());
        out.extend_from_slice(&(total as u32).to_le_bytes());
        out.extend_from_slice(&(text.len() as u32).to_le_bytes());
        out.extend_from_slice(b"JSON");
        out.extend_from_slice(&text);
        if !self.bin.is_empty() {
            out.extend_from_slice(&(self.bin.len() as u32).to_le_bytes());
            out.extend_from_slice(b"BIN\0");
            out.extend_from_slice(&self.bin);
        }
        out
    }
}

/// 32-bit values as little-endian bytes whatever the host.
fn le_bytes<T: bytemuck::Pod>(values: &[T]) -> Vec<u8> {
    let bytes: &[u8] = bytemuck::cast_slice(values);
    if cfg!(target_endian = "little") {
        bytes.to_vec()
    } else {
        bytes
            .chunks_exact(4)
            .flat_map(|c| [c[3], c[2], c[1], c[0]])
            .collect()
    }
}

/// One mesh as a complete GLB file.
pub fn mesh_to_glb(mesh: &Mesh) -> Vec<u8> {
    let mut b = GlbBuilder::new();
    let m = b.add_mesh(mesh, "cena", None);
    let node = b.add_node(json!({"mesh": m}));
    b.finish(&[node])
}

/// Reads the default scene's triangle meshes, placed by their node
/// transforms at rest, as one mesh (see [`super::gltf_read`]).
pub fn read_gltf(path: &Path, bytes: &[u8]) -> Result<Mesh, MeshError> {
    super::gltf_read::read_gltf_posed(path, bytes, None)
}

/// [`read_gltf`] with a `.gltf` (given with empty `bytes`) and its
/// external buffers read from `source` instead of the disk.
pub fn read_gltf_from(
    source: &dyn cena_source::Source,
    path: &Path,
    bytes: &[u8],
) -> Result<Mesh, MeshError> {
    super::gltf_read::read_gltf_posed_from(source, path, bytes, None)
}

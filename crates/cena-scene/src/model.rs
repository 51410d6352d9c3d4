//! The scene model: an arena of nodes addressed by handles, plus the window,
//! camera, lights and the tables of shared meshes and textures.
//!
//! Handles (`NodeId`, `MeshId`, `TextureId`) are plain indices into the
//! vectors of [`Scene`]; they stay valid for the life of the scene, so the
//! viewer can keep them across frames and a reload builds a new scene.

use glam::{Mat3, Mat4, Vec3};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Which XML dialect a scene came from: it picks the scene's look
/// ([`crate::Look::for_dialect`]), and `inspect` reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dialect {
    /// The course's `<world>` root.
    World,
    /// The 2021 project's `<scene>` root.
    Scene2021,
}

/// A place in a source file, for messages that point at what was written.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Span {
    pub file: SourcePath,
    pub line: u32,
    pub col: u32,
}

/// The file a [`Span`] is in: one shared allocation per file, however many
/// spans point into it (a scene of a million groups has two million
/// spans), used as a [`Path`].
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct SourcePath(Arc<PathBuf>);

impl std::ops::Deref for SourcePath {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<Path> for SourcePath {
    fn as_ref(&self) -> &Path {
        &self.0
    }
}

impl std::fmt::Debug for SourcePath {
    /// As the path itself.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

impl From<PathBuf> for SourcePath {
    fn from(p: PathBuf) -> Self {
        SourcePath(Arc::new(p))
    }
}

impl From<&Path> for SourcePath {
    fn from(p: &Path) -> Self {
        SourcePath(Arc::new(p.to_path_buf()))
    }
}

impl From<&PathBuf> for SourcePath {
    fn from(p: &PathBuf) -> Self {
        SourcePath(Arc::new(p.clone()))
    }
}

impl From<&str> for SourcePath {
    fn from(p: &str) -> Self {
        SourcePath(Arc::new(PathBuf::from(p)))
    }
}

impl From<SourcePath> for PathBuf {
    fn from(p: SourcePath) -> Self {
        Arc::unwrap_or_clone(p.0)
    }
}

impl PartialEq<Path> for SourcePath {
    fn eq(&self, other: &Path) -> bool {
        self.0.as_path() == other
    }
}

impl PartialEq<PathBuf> for SourcePath {
    fn eq(&self, other: &PathBuf) -> bool {
        *self.0 == *other
    }
}

impl PartialEq<SourcePath> for PathBuf {
    fn eq(&self, other: &SourcePath) -> bool {
        *self == *other.0
    }
}

impl PartialEq<SourcePath> for Path {
    fn eq(&self, other: &SourcePath) -> bool {
        self == other.0.as_path()
    }
}

impl std::fmt::Display for Span {
    /// `file:line:col`, the form editors and terminals turn into links.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}:{}", self.file.display(), self.line, self.col)
    }
}

/// Handle of a node in [`Scene::nodes`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u32);
/// Handle of a mesh file in [`Scene::meshes`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct MeshId(pub u32);
/// Handle of a texture file in [`Scene::textures`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TextureId(pub u32);

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    pub width: u32,
    pub height: u32,
}

/// A look-at camera with a vertical field of view in degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub position: Vec3,
    pub look_at: Vec3,
    pub up: Vec3,
    pub fov_deg: f32,
    pub near: f32,
    pub far: f32,
}

/// Fixed-function material, every colour 0–1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    pub diffuse: Vec3,
    pub ambient: Vec3,
    pub specular: Vec3,
    pub emissive: Vec3,
    pub shininess: f32,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightKind {
    Point {
        position: Vec3,
    },
    /// `direction` points *towards* the light (OpenGL w = 0).
    Directional {
        direction: Vec3,
    },
    Spot {
        position: Vec3,
        direction: Vec3,
        cutoff_deg: f32,
        exponent: f32,
    },
}

/// An OpenGL-style light, every colour 0–1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    pub kind: LightKind,
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
    /// Constant, linear and quadratic attenuation factors.
    pub attenuation: [f32; 3],
    pub enabled: bool,
}

/// One transform as written, evaluated at a time by [`crate::Scene`]'s
/// animation code.
#[derive(Debug, Clone, PartialEq)]
pub enum Transform {
    Translate(Vec3),
    Rotate {
        angle_deg: f32,
        axis: Vec3,
    },
    /// 360° every `period` seconds.
    RotateTimed {
        period: f32,
        axis: Vec3,
    },
    Scale(Vec3),
    /// A closed Catmull-Rom loop through `points`, once every `period` seconds.
    CatmullRom {
        points: Vec<Vec3>,
        period: f32,
        align: bool,
        /// With `align`: build the frame from the fixed up vector (0, 1, 0)
        /// every frame, `Z = X × Y0`, `Y = Z × X`, as the 2021 engine did,
        /// instead of carrying the up vector round the loop (the course's rule).
        fixed_up: bool,
    },
}

/// Where a model's material came from. A model file that carries its own
/// materials (glTF) keeps them unless the XML gave one, so the renderer has
/// to know whether `material` was written or is the dialect's default.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MaterialSource {
    /// Nothing in the XML: the dialect's default (course: diffuse 200,
    /// ambient 50; 2021: OpenGL's).
    #[default]
    Default,
    /// A `<color>` (course dialect), or material attributes or an inherited
    /// group `<color>` (2021 dialect).
    Xml,
}

/// A model placed in a group.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    pub mesh: MeshId,
    pub texture: Option<TextureId>,
    pub material: Material,
    /// Whether `material` was written in the XML; see [`MaterialSource`].
    pub material_source: MaterialSource,
    /// Where the `<model>` element is, for errors about its file.
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// The `name` attribute, if any.
    pub name: Option<Box<str>>,
    pub parent: Option<NodeId>,
    /// In document order; the world matrix is their product left to right.
    pub transforms: Vec<Transform>,
    pub models: Vec<Model>,
    pub children: Vec<NodeId>,
    pub span: Span,
}

/// A file the scene refers to, loaded once however often it is used.
#[derive(Debug, Clone, PartialEq)]
pub struct FileRef {
    /// The path as written in the XML.
    pub written: String,
    /// Resolved against the folder of the file that named it.
    pub path: PathBuf,
    /// The first place that named it.
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Culling {
    /// Seen from inside: front faces are the clockwise ones.
    Inverted,
    Normal,
}

/// A skybox: a model whose strips split into six blocks (top, bottom, left,
/// right, front, back), or one image (equirectangular or a cross cube map).
#[derive(Debug, Clone, PartialEq)]
pub enum Skybox {
    SixFaces {
        model: MeshId,
        culling: Culling,
        faces: [TextureId; 6],
    },
    Equirect {
        texture: TextureId,
    },
}

/// A warning: something the loader recovered from, with where it was.
#[derive(Debug, Clone, PartialEq)]
pub struct Warning {
    pub span: Span,
    pub message: String,
}

/// Which scene a [`Scene`] is: a number given anew to each scene built (a
/// load, or [`SceneId::new`]) and kept by its clones, so a renderer built
/// for one scene can refuse another instead of drawing it with the wrong
/// meshes and textures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct SceneId(u64);

impl SceneId {
    /// An id no scene built before has.
    pub fn new() -> Self {
        static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
        Self(NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed))
    }
}

impl Default for SceneId {
    fn default() -> Self {
        Self::new()
    }
}

/// The whole scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// This scene's identity (new for each load; a clone keeps it).
    pub id: SceneId,
    pub dialect: Dialect,
    pub source: PathBuf,
    pub window: Window,
    pub camera: Camera,
    pub lights: Vec<Light>,
    pub nodes: Vec<Node>,
    pub roots: Vec<NodeId>,
    pub meshes: Vec<FileRef>,
    pub textures: Vec<FileRef>,
    pub skybox: Option<Skybox>,
    pub warnings: Vec<Warning>,
    /// Up-vector tables of the aligned curves, built once by the loader so
    /// evaluating an aligned instance costs O(1). A scene built by hand may
    /// leave it empty: evaluation then builds a table on the fly.
    pub animation: crate::animation::AnimationTables,
    /// Every file read to build this scene (the scene and its includes), for hot reload.
    pub sources: Vec<PathBuf>,
}

/// One model instance at a time t, ready to draw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Instance {
    pub node: NodeId,
    /// Index into the node's `models`.
    pub model: u32,
    pub mesh: MeshId,
    pub texture: Option<TextureId>,
    pub material: Material,
    /// Whether `material` was written in the XML or is the dialect's
    /// default: a model with its own materials (glTF) keeps them only in
    /// the second case. Carried here so the renderer never looks the model
    /// up in the scene tree per instance.
    pub material_source: MaterialSource,
    pub world: Mat4,
    /// The world matrix is made only of translations, rotations, aligned
    /// frames and unit scales (up to sign): its upper 3×3 is orthonormal,
    /// its own inverse-transpose. Kept instead of the normal matrix, which
    /// [`Instance::normal_matrix`] makes where it is needed (the instance
    /// is 36 bytes smaller, and evaluation writes it every frame).
    pub rigid: bool,
}

impl Instance {
    /// Inverse-transpose of the world matrix's upper 3×3, so scale does not
    /// skew normals (`eval::normal_matrix`; the 3×3 itself when rigid).
    #[inline]
    pub fn normal_matrix(&self) -> Mat3 {
        if self.rigid {
            Mat3::from_mat4(self.world)
        } else {
            crate::eval::normal_matrix(self.world)
        }
    }
}

//! The scene model: an arena of nodes addressed by handles, plus the window,
//! camera, lights and the tables of shared meshes and textures.
//!
//! Handles (`NodeId`, `MeshId`, `TextureId`) are plain indices into the
//! vectors of [`Scene`]; they stay valid for the life of the scene, so the
//! viewer can keep them across frames and a reload builds a new scene.

use glam::{Mat3, Mat4, Vec3};
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub use crate::few::Few;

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
    /// The file the place is in: the scene file or the included file that
    /// holds it, as the loader named it (not canonicalised).
    pub file: SourcePath,
    /// 1-based line in the file as written; 0 in a span that points at no
    /// place (`Span::default()`, or one made up for a file named only by
    /// path).
    pub line: u32,
    /// 1-based column on that line, counted in characters (Unicode scalar
    /// values, a tab as one) of the text the user wrote, not of the
    /// repaired text the loader parsed; 0 where `line` is 0.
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

/// The window size the scene asks for: `<window>`, or the dialect's default
/// (800 × 600 for `<world>`, the 2021 engine's 1366 × 768 for `<scene>`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// Width of the drawing area in pixels; from a file, a whole number
    /// from 1 to 16384.
    pub width: u32,
    /// Height of the drawing area in pixels, 1 to 16384 likewise.
    pub height: u32,
}

/// A look-at camera with a vertical field of view in degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// The eye, in world coordinates.
    pub position: Vec3,
    /// The point the eye looks at, in world coordinates; the loader refuses
    /// one equal to `position`.
    pub look_at: Vec3,
    /// Which way is up on screen, in world coordinates: not normalised,
    /// never zero from the loader, and only warned about when parallel to
    /// the view direction (the roll is then arbitrary).
    pub up: Vec3,
    /// The vertical field of view in degrees, between 0 and 180 exclusive
    /// from the loader; the horizontal one follows from the window's aspect.
    pub fov_deg: f32,
    /// Distance from the eye to the near clipping plane in world units,
    /// greater than 0.
    pub near: f32,
    /// Distance to the far clipping plane in world units, greater than
    /// `near` (a `far / near` above 1e7 loads with a warning about depth
    /// precision).
    pub far: f32,
}

/// Fixed-function material, every colour 0–1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// `GL_DIFFUSE` as RGB 0–1 (a `<world>` file writes 0–255; the loader
    /// divides and clamps).
    pub diffuse: Vec3,
    /// `GL_AMBIENT` as RGB 0–1, lit by the lights' ambient and the look's
    /// global ambient.
    pub ambient: Vec3,
    /// `GL_SPECULAR` as RGB 0–1.
    pub specular: Vec3,
    /// `GL_EMISSION` as RGB 0–1: added whatever the lighting.
    pub emissive: Vec3,
    /// `GL_SHININESS`, the specular exponent, 0–128 (the loader clamps
    /// other values with a warning).
    pub shininess: f32,
}

/// What kind of light a [`Light`] is, with where it is. Lights are not in
/// groups: every position and direction is in world coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightKind {
    /// Shines every way from a point (OpenGL w = 1, no cone).
    Point {
        /// Where the light is, in world coordinates.
        position: Vec3,
    },
    /// `direction` points *towards* the light (OpenGL w = 0).
    Directional {
        /// Towards the light, in world coordinates: never zero from the
        /// loader, not normalised (the renderer normalises it).
        direction: Vec3,
    },
    /// A point light limited to a cone (`GL_SPOT_*`). A 2021 `POINT` light
    /// given a cutoff below 180 is read as one.
    Spot {
        /// Where the light is, in world coordinates.
        position: Vec3,
        /// Where the cone points, from the light towards what it lights
        /// (unlike [`LightKind::Directional`]): never zero from the
        /// loader, not normalised.
        direction: Vec3,
        /// `GL_SPOT_CUTOFF`: the cone's half-angle in degrees, 0 to 90, or
        /// exactly 180 for no cone (lit all round, as a point light).
        cutoff_deg: f32,
        /// `GL_SPOT_EXPONENT`, 0 to 128: how sharply the light falls off
        /// from the cone's axis towards its edge (0: evenly).
        exponent: f32,
    },
}

/// An OpenGL-style light, every colour 0–1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// Point, directional or spot, with its position and direction.
    pub kind: LightKind,
    /// `GL_AMBIENT` as RGB 0–1 (black unless written).
    pub ambient: Vec3,
    /// `GL_DIFFUSE` as RGB 0–1 (white unless written).
    pub diffuse: Vec3,
    /// `GL_SPECULAR` as RGB 0–1 (white unless written).
    pub specular: Vec3,
    /// Constant, linear and quadratic attenuation factors.
    pub attenuation: [f32; 3],
    /// Whether the renderer uses the light. The loader sets every light
    /// on; a caller can switch one off without removing it, so the other
    /// lights keep their indices.
    pub enabled: bool,
}

/// One transform as written, evaluated at a time by [`crate::Scene`]'s
/// animation code.
#[derive(Debug, Clone, PartialEq)]
pub enum Transform {
    /// A `<translate x y z>`: this offset, in the coordinates the group's
    /// earlier transforms leave (world units at the top level).
    Translate(Vec3),
    /// A fixed `<rotate angle x y z>`, right-handed as `glRotate`.
    Rotate {
        /// The angle in degrees, as written (not radians).
        angle_deg: f32,
        /// The axis as written: never zero from the loader, normalised
        /// when the rotation is evaluated (a zero axis gives no rotation).
        axis: Vec3,
    },
    /// 360° every `period` seconds.
    RotateTimed {
        /// Seconds per full turn, greater than 0 from the loader (a period
        /// that is not positive and finite does not turn).
        period: f32,
        /// The axis as written, as in [`Transform::Rotate`].
        axis: Vec3,
    },
    /// A `<scale x y z>`: these factors along x, y and z; one that is not a
    /// unit scale (up to sign) makes the instance not [`Instance::rigid`].
    Scale(Vec3),
    /// A closed Catmull-Rom loop through `points`, once every `period` seconds.
    CatmullRom {
        /// The control points in document order, at least 4 from the
        /// loader, in the same coordinates as a [`Transform::Translate`];
        /// the loop passes through each and closes from the last to the
        /// first.
        points: Vec<Vec3>,
        /// Seconds per loop, greater than 0 from the loader; the loop
        /// starts at the first point at t = 0.
        period: f32,
        /// Whether the model also turns to follow the path: its X axis
        /// along the curve's direction of travel, instead of only moving.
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
    /// The model file, shared by every model that names the same file.
    pub mesh: MeshId,
    /// The image on the model's texture coordinates; `None` when it has no
    /// texture and is drawn in its material alone.
    pub texture: Option<TextureId>,
    /// How it is lit: the XML's, or the dialect's default
    /// ([`Material::WORLD_DEFAULT`], [`Material::GL_DEFAULT`]). Shared:
    /// the loader gives every model with the same material one
    /// allocation (a million models of one colour hold one material, not
    /// a million 52-byte copies); read it through `Deref`, change one
    /// model's with `Arc::make_mut`.
    pub material: Arc<Material>,
    /// Whether `material` was written in the XML; see [`MaterialSource`].
    pub material_source: MaterialSource,
    /// Where the `<model>` element is, for errors about its file.
    pub span: Span,
}

/// One `<group>`: its transforms, its models and its child groups. A group
/// in a file included several times is a node per inclusion.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// The `name` attribute, if any.
    pub name: Option<Box<str>>,
    /// The enclosing group; `None` for a top-level group (one of
    /// [`Scene::roots`]).
    pub parent: Option<NodeId>,
    /// In document order; the world matrix is their product left to right.
    /// A [`Few`]: a group's one transform needs no heap block of its own.
    pub transforms: Few<Transform>,
    /// The group's own models in document order; [`Instance::model`]
    /// indexes them. A [`Few`], like `transforms`.
    pub models: Few<Model>,
    /// The child groups in document order (includes spliced in where their
    /// `<input>` is); each one's `parent` is this node.
    pub children: Vec<NodeId>,
    /// Where the `<group>` element is, in the file that holds it (an
    /// included file for an included group).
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

/// Which faces of a six-face skybox's model are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Culling {
    /// Seen from inside: front faces are the clockwise ones. What a
    /// `<skybox>` without `culling` gets.
    Inverted,
    /// `culling="normal"`: front faces are the counter-clockwise ones, as
    /// for any model.
    Normal,
}

/// A skybox: a model whose strips split into six blocks (top, bottom, left,
/// right, front, back), or one image (equirectangular or a cross cube map).
#[derive(Debug, Clone, PartialEq)]
pub enum Skybox {
    /// The 2021 form, `<skybox model culling top bottom left right front
    /// back>`: a box model with an image per face.
    SixFaces {
        /// The box model, whose strips split into the six blocks.
        model: MeshId,
        /// Which of the box's faces are drawn.
        culling: Culling,
        /// The faces' images in the order top, bottom, left, right, front,
        /// back (the model's blocks' order).
        faces: [TextureId; 6],
    },
    /// `<skybox file>`: one image around the whole scene.
    Equirect {
        /// The image, which the renderer wraps round the scene as an
        /// equirectangular panorama.
        texture: TextureId,
    },
}

/// A warning: something the loader recovered from, with where it was.
#[derive(Debug, Clone, PartialEq)]
pub struct Warning {
    /// What was recovered from: the element or attribute, or the text the
    /// repair changed.
    pub span: Span,
    /// What was found and what was done about it, for a person to read,
    /// without the span or a `warning:` prefix (`Display` and
    /// [`Warning::render`] add them).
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
    /// Which root the scene file has; it picks the default look.
    pub dialect: Dialect,
    /// The scene file's path as given to the loader (for a scene loaded
    /// from a string, the path it was given), not canonicalised.
    pub source: PathBuf,
    /// The window size the scene asks for (the dialect's default when the
    /// file has no `<window>`).
    pub window: Window,
    /// Where the scene is seen from (the dialect's default when the file
    /// has no `<camera>`).
    pub camera: Camera,
    /// The lights in document order, at most
    /// [`crate::Limits::max_lights`] (beyond what it supports, the renderer
    /// keeps the brightest).
    pub lights: Vec<Light>,
    /// The node arena: [`NodeId`]`(i)` is `nodes[i]`. The loader builds it
    /// in document order with includes spliced in, so a parent comes
    /// before its children.
    pub nodes: Vec<Node>,
    /// The top-level groups in document order (the nodes without a parent).
    pub roots: Vec<NodeId>,
    /// The model files, indexed by [`MeshId`]: each distinct file once,
    /// in the order first named.
    pub meshes: Vec<FileRef>,
    /// The image files (model textures and skybox images), indexed by
    /// [`TextureId`], each distinct file once.
    pub textures: Vec<FileRef>,
    /// The `<skybox>`, if any (a second one in the file replaces the first).
    pub skybox: Option<Skybox>,
    /// What the loader recovered from, in the order it was found.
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
    /// The group the model is in.
    pub node: NodeId,
    /// Index into the node's `models`.
    pub model: u32,
    /// The model's [`Model::mesh`].
    pub mesh: MeshId,
    /// The model's [`Model::texture`].
    pub texture: Option<TextureId>,
    /// The model's [`Model::material`].
    pub material: Material,
    /// Whether `material` was written in the XML or is the dialect's
    /// default: a model with its own materials (glTF) keeps them only in
    /// the second case. Carried here so the renderer never looks the model
    /// up in the scene tree per instance.
    pub material_source: MaterialSource,
    /// Model to world coordinates at the instance's time: the product of
    /// every enclosing group's transforms and its own, outermost first.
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

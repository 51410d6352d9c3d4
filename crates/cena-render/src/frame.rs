//! What one frame asks for (camera, time, toggles) and what it cost.

use std::time::Duration;

use cena_scene::{Camera, Light, LookRules, NormalRule, TextureFilter};
use glam::{Mat4, Vec3};

/// Where lighting is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Shading {
    /// Per vertex, interpolated: what fixed-function OpenGL did, so it is
    /// what the course's reference images show. The default.
    #[default]
    Gouraud,
    /// Per pixel: smoother highlights and spot edges on coarse meshes, but
    /// visibly different from the references.
    Phong,
}

/// The toggles of one frame. The viewer flips these from keys; `cena render`
/// from flags. Defaults give the plain lit picture the references show.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderOptions {
    /// White lines on the edges of front-facing triangles, no lighting.
    pub wireframe: bool,
    /// X red, Y green, Z blue lines through the origin.
    pub axes: bool,
    /// The Catmull-Rom paths of animated translations.
    pub curves: bool,
    /// A short line along each vertex normal.
    pub normals: bool,
    /// Each instance's mesh bounds as a box.
    pub bounds: bool,
    /// Off: each model shows its diffuse colour (times its texture), unlit.
    pub lighting: bool,
    /// Whether lighting is per vertex (the references' look) or per pixel.
    pub shading: Shading,
    /// 1 or 4 samples. The renderer falls back to 1 where the adapter cannot.
    pub msaa: u32,
    /// Draw the scene's skybox, if it has one.
    pub skybox: bool,
    /// Clear colour, RGBA 0–1.
    pub background: [f32; 4],
    /// Cull back faces (on in the references; off shows inside faces too).
    pub backface: bool,
    /// `GL_LIGHT_MODEL_AMBIENT`; the course references used 1,1,1.
    pub global_ambient: Vec3,
    /// How normals reach eye space (`GL_NORMALIZE`, `GL_RESCALE_NORMAL` or
    /// neither): a look's rule, see [`RenderOptions::with_look`].
    pub normal_rule: NormalRule,
    /// How model textures are minified when `mipmaps` is on (off reads
    /// the full-size image whatever this says).
    pub filter: TextureFilter,
    /// Sample model textures through their mipmaps (smooth at a distance).
    /// Off reads only the full-size image, which is closer to the course
    /// screenshots (see docs/rendering.md).
    pub mipmaps: bool,
    /// The performance levers: how the picture is drawn, not what it
    /// shows (all on by default; `cena bench` turns each off).
    pub tuning: Tuning,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            wireframe: false,
            axes: false,
            curves: false,
            normals: false,
            bounds: false,
            lighting: true,
            shading: Shading::Gouraud,
            msaa: 1,
            skybox: true,
            background: [0.0, 0.0, 0.0, 1.0],
            backface: true,
            global_ambient: Vec3::ONE,
            normal_rule: NormalRule::Normalize,
            filter: TextureFilter::Trilinear,
            mipmaps: true,
            tuning: Tuning::default(),
        }
    }
}

/// The performance levers of a frame: each changes how fast the picture
/// is drawn, never what it shows (beyond the tolerances the tests allow).
/// All on by default; `cena bench --no-…` and the viewer's panel turn them
/// off to measure what each saves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Tuning {
    /// Skip instances whose bounding sphere is outside the view frustum.
    pub culling: bool,
    /// Draw small instances with coarser copies of their mesh (never in
    /// wireframe, which shows the mesh's own edges).
    pub lod: bool,
    /// Draw opaque instances nearest first, so hidden fragments fail the
    /// depth test before shading.
    pub sort: bool,
    /// One draw call per mesh, level and texture; off draws each instance
    /// on its own (for measuring what instancing saves).
    pub instancing: bool,
    /// Draw generator spheres too small to show their facets as one
    /// camera-facing triangle that ray-casts the exact sphere
    /// (`impostor.rs`): one triangle instead of dozens. Part of the level
    /// of detail, so `lod` off turns it off too; never with MSAA or in
    /// wireframe.
    pub impostors: bool,
    /// Light an impostor far from every light (`impostor::FarLights`) with
    /// each light's direction and attenuation taken once at its centre,
    /// leaving a dot product per light to each pixel; off lights every
    /// impostor pixel in full.
    pub far_lighting: bool,
}

impl Default for Tuning {
    fn default() -> Self {
        Self {
            culling: true,
            lod: true,
            sort: true,
            instancing: true,
            impostors: true,
            far_lighting: true,
        }
    }
}

impl RenderOptions {
    /// These options with a look's fixed-function rules: its global
    /// ambient, normal rule, texture filter and where it lights.
    pub fn with_look(self, rules: LookRules) -> Self {
        Self {
            global_ambient: Vec3::splat(rules.global_ambient),
            normal_rule: rules.normals,
            filter: rules.filter,
            shading: if rules.per_pixel {
                Shading::Phong
            } else {
                Shading::Gouraud
            },
            ..self
        }
    }

    /// The value of `Globals::flags.z` for the normal rule (common.wgsl's
    /// `NORMALS_*` constants).
    pub(crate) fn normal_rule_flag(&self) -> u32 {
        match self.normal_rule {
            NormalRule::Normalize => 0,
            NormalRule::Rescale => 1,
            NormalRule::Raw => 2,
        }
    }
}

/// One frame's camera, time and options. The borrowed light slice lets the
/// viewer pass live-edited lights without copying the scene.
#[derive(Debug, Clone, Copy)]
pub struct Frame<'a> {
    /// World to eye (right-handed, looking down -Z).
    pub view: Mat4,
    /// Eye to clip, depth 0..1 (wgpu's convention).
    pub proj: Mat4,
    /// The camera position in world space (centres the skybox).
    pub eye: Vec3,
    /// Near plane distance in world units, as given to `proj`; with
    /// `far` it sizes the skybox so it is never clipped.
    pub near: f32,
    /// Far plane distance in world units, as given to `proj`.
    pub far: f32,
    /// Scene time in seconds.
    pub time: f32,
    /// What the frame shows and how it is drawn.
    pub options: RenderOptions,
    /// Lights to use instead of the scene's (the viewer's live edits).
    pub lights: Option<&'a [Light]>,
}

impl<'a> Frame<'a> {
    /// The frame a scene's own camera sees, for a target of `aspect` = w/h.
    pub fn from_scene_camera(
        camera: &Camera,
        aspect: f32,
        time: f32,
        options: RenderOptions,
    ) -> Self {
        Self {
            view: look_at(camera.position, camera.look_at, camera.up),
            proj: perspective(camera.fov_deg, aspect, camera.near, camera.far),
            eye: camera.position,
            near: camera.near,
            far: camera.far,
            time,
            options,
            lights: None,
        }
    }

    /// `proj * view`.
    pub fn view_proj(&self) -> Mat4 {
        self.proj * self.view
    }
}

/// `gluLookAt`, tolerant of an up vector parallel to the view direction
/// (it picks another up rather than producing NaNs).
pub fn look_at(eye: Vec3, target: Vec3, up: Vec3) -> Mat4 {
    let fwd = (target - eye).normalize_or_zero();
    let fwd = if fwd == Vec3::ZERO { Vec3::NEG_Z } else { fwd };
    let mut up = up.normalize_or_zero();
    if up == Vec3::ZERO || fwd.cross(up).length_squared() < 1e-12 {
        up = if fwd.y.abs() < 0.99 { Vec3::Y } else { Vec3::Z };
    }
    glam::camera::rh::view::look_at_mat4(eye, eye + fwd, up)
}

/// `gluPerspective` with wgpu's depth range 0..1; fov in degrees. Clamps
/// degenerate input (fov outside 1–179°, near ≤ 0, far ≤ near) to usable values.
pub fn perspective(fov_deg: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let fov = fov_deg.clamp(1.0, 179.0).to_radians();
    let aspect = if aspect.is_finite() && aspect > 0.0 {
        aspect
    } else {
        1.0
    };
    let near = if near > 0.0 { near } else { 0.01 };
    let far = if far > near { far } else { near * 1000.0 };
    glam::camera::rh::proj::directx::perspective(fov, aspect, near, far)
}

/// What a frame cost and drew: for the viewer's panel and `cena bench`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FrameStats {
    /// Draw calls of the scene's models (one per mesh+texture group).
    pub draw_calls: u32,
    /// Draw calls of everything else (skybox, axes, curves, normals, bounds).
    pub overlay_draw_calls: u32,
    /// Triangles submitted (per instance, degenerate ones excluded).
    pub triangles: u64,
    /// Triangles of instances that culling skipped.
    pub triangles_culled: u64,
    /// Instances that passed frustum culling and were drawn, impostors
    /// included; a glTF model counts once per part.
    pub instances_drawn: u32,
    /// Instances whose bounding sphere lay outside the view frustum.
    pub instances_culled: u32,
    /// Drawn instances at each level of detail (0 = the full mesh).
    pub instances_per_level: [u32; cena_assets::lod::MAX_LEVELS],
    /// Drawn instances that were sphere impostors (not in `instances_per_level`).
    pub instances_impostor: u32,
    /// Of those, the ones lit from afar (`impostor::FarLights`).
    pub instances_impostor_far: u32,
    /// The sky was copied from the last still frame's (`skybox.rs`), not drawn.
    pub sky_reused: bool,
    /// Lights sent to the GPU (after the cap, if the scene had too many).
    pub lights: u32,
    /// CPU time spent grouping, culling and uploading instances.
    pub cpu_prepare: Duration,
    /// CPU time spent encoding and submitting the passes.
    pub cpu_encode: Duration,
}

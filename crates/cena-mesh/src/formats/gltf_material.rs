//! glTF's metallic-roughness materials read, and mapped onto the
//! fixed-function material cena draws with (diffuse, ambient, specular,
//! emissive, shininess). The rule is in [`GltfMaterial::to_gl`] and the
//! table in `docs/interop.md`; it is the inverse of what `cena export`
//! writes, so a scene exported and read back keeps its looks.

use glam::{Mat3, Vec2, Vec3};

/// The fraction of the base colour that becomes the ambient colour: both
/// XML dialects' defaults have ambient = ¼ diffuse (course 50/200, OpenGL
/// 0.2/0.8), so a glTF surface sits in the scene like a default one.
pub const AMBIENT_FRACTION: f32 = 0.25;

/// The reflectance at normal incidence of a dielectric (glTF's fixed F0).
pub const DIELECTRIC_F0: f32 = 0.04;

/// A fixed-function material, every colour 0–1 (as `cena_scene::Material`,
/// which this crate does not depend on).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GlMaterial {
    /// Colour reflected from the lights, by the angle to each.
    pub diffuse: Vec3,
    /// Colour reflected from the scene's ambient light.
    pub ambient: Vec3,
    /// Colour of the highlight.
    pub specular: Vec3,
    /// Colour the surface gives off on its own, lit or not.
    pub emissive: Vec3,
    /// Blinn-Phong exponent of the highlight, OpenGL's 0–128 (higher is
    /// sharper).
    pub shininess: f32,
}

/// How a texture repeats outside 0–1; wgpu has all three of glTF's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum TextureWrap {
    /// The image tiles (glTF's default, `REPEAT`).
    #[default]
    Repeat,
    /// Coordinates outside 0–1 take the edge texel (`CLAMP_TO_EDGE`).
    ClampToEdge,
    /// The image tiles, every other copy mirrored (`MIRRORED_REPEAT`).
    MirroredRepeat,
}

/// A material's base-colour texture.
#[derive(Debug, Clone, PartialEq)]
pub struct GltfTexture {
    /// Index into [`super::GltfModel::images`].
    pub image: usize,
    /// How the texture repeats along `s` (u, across the image).
    pub wrap_s: TextureWrap,
    /// How the texture repeats along `t` (v, up and down the image).
    pub wrap_t: TextureWrap,
    /// `KHR_texture_transform` as a matrix on glTF UVs; the reader has
    /// already applied it to the part's texture coordinates.
    pub uv_transform: Option<Mat3>,
}

/// What cena reads of a glTF material.
#[derive(Debug, Clone, PartialEq)]
pub struct GltfMaterial {
    /// The material's index in the file.
    pub index: usize,
    /// The material's `name` in the file, for messages; glTF does not
    /// require one.
    pub name: Option<String>,
    /// RGBA, linear, 0–1; alpha is read but not drawn.
    pub base_color: [f32; 4],
    /// `emissiveFactor` times `KHR_materials_emissive_strength`.
    pub emissive: [f32; 3],
    /// `metallicFactor`, 0 (dielectric) to 1 (metal), as read (not clamped).
    pub metallic: f32,
    /// `roughnessFactor`, 0 (mirror) to 1 (fully rough), as read (not
    /// clamped).
    pub roughness: f32,
    /// `KHR_materials_unlit`.
    pub unlit: bool,
    /// The base-colour texture; `None` when there is none or it reads a UV
    /// set other than the first (the reader then warns).
    pub base_color_texture: Option<GltfTexture>,
    /// The fixed-function material `cena export` kept in `extras.cena`,
    /// when it still agrees with the factors (a tool that changed the
    /// colours but kept the extras does not get the stale values).
    pub cena: Option<GlMaterial>,
}

impl GltfMaterial {
    /// The fixed-function material for this glTF one:
    /// - what `cena export` stored in `extras.cena`, when present and current;
    /// - unlit: the base colour as emissive, nothing else (lights add nothing);
    /// - otherwise diffuse = base colour (metals too: fixed-function lighting
    ///   has no environment to reflect, so a metal drawn without diffuse
    ///   would be black but for its highlight), ambient = ¼ of it,
    ///   specular = F0 × (1 − roughness) with F0 = mix(0.04, base, metallic),
    ///   shininess = 2 / roughness⁴ − 2 (the inverse of the exporter's
    ///   `roughness = (2 / (n + 2))^¼`), clamped to OpenGL's 0–128,
    ///   emissive = the emissive factor (times its strength), clamped to 0–1.
    pub fn to_gl(&self) -> GlMaterial {
        if let Some(m) = self.cena {
            return m;
        }
        let base = Vec3::from_slice(&self.base_color[..3]).clamp(Vec3::ZERO, Vec3::ONE);
        let emissive = Vec3::from(self.emissive).clamp(Vec3::ZERO, Vec3::ONE);
        if self.unlit {
            return GlMaterial {
                diffuse: Vec3::ZERO,
                ambient: Vec3::ZERO,
                specular: Vec3::ZERO,
                emissive: base,
                shininess: 0.0,
            };
        }
        let metallic = unit(self.metallic);
        let roughness = unit(self.roughness);
        let f0 = Vec3::splat(DIELECTRIC_F0).lerp(base, metallic);
        GlMaterial {
            diffuse: base,
            ambient: base * AMBIENT_FRACTION,
            specular: f0 * (1.0 - roughness),
            emissive,
            shininess: shininess_for_roughness(roughness),
        }
    }
}

/// A value clamped to 0–1, NaN as 0.
fn unit(x: f32) -> f32 {
    if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) }
}

/// The Blinn-Phong exponent whose lobe matches GGX `roughness`:
/// `2 / r⁴ − 2`, clamped to 0–128 (so roughness 0 is the sharpest
/// highlight OpenGL allows and roughness 1 is no lobe at all).
pub fn shininess_for_roughness(roughness: f32) -> f32 {
    let r = unit(roughness);
    if r <= 0.0 {
        return 128.0;
    }
    (2.0 / r.powi(4) - 2.0).clamp(0.0, 128.0)
}

/// Reads one material; what cena cannot draw goes to `warnings`.
pub(super) fn material_of(m: &gltf::Material, warnings: &mut Vec<String>) -> GltfMaterial {
    let pbr = m.pbr_metallic_roughness();
    let strength = m.emissive_strength().unwrap_or(1.0);
    let label = match m.name() {
        Some(n) => format!("material {} ('{n}')", m.index().unwrap_or(0)),
        None => format!("material {}", m.index().unwrap_or(0)),
    };
    let base_color_texture = pbr
        .base_color_texture()
        .and_then(|info| texture_of(&info, &label, warnings));
    let mut out = GltfMaterial {
        index: m.index().unwrap_or(0),
        name: m.name().map(str::to_string),
        base_color: pbr.base_color_factor(),
        emissive: m.emissive_factor().map(|e| e * strength),
        metallic: pbr.metallic_factor(),
        roughness: pbr.roughness_factor(),
        unlit: m.unlit(),
        base_color_texture,
        cena: None,
    };
    out.cena = exported_material(m, &out);
    note_lost(m, &label, warnings);
    out
}

/// The base-colour texture, or `None` with a warning when it reads a UV
/// set other than the first (the only one cena keeps).
fn texture_of(
    info: &gltf::texture::Info,
    label: &str,
    warnings: &mut Vec<String>,
) -> Option<GltfTexture> {
    let transform = info.texture_transform();
    let set = transform
        .as_ref()
        .and_then(|t| t.tex_coord())
        .unwrap_or(info.tex_coord());
    if set != 0 {
        warnings.push(format!(
            "{label}: its base-colour texture uses TEXCOORD_{set}; only TEXCOORD_0 is read, \
             so the texture is not drawn"
        ));
        return None;
    }
    let sampler = info.texture().sampler();
    Some(GltfTexture {
        image: info.texture().source().index(),
        wrap_s: wrap_of(sampler.wrap_s()),
        wrap_t: wrap_of(sampler.wrap_t()),
        uv_transform: transform.map(|t| uv_matrix(t.offset(), t.rotation(), t.scale())),
    })
}

fn wrap_of(w: gltf::texture::WrappingMode) -> TextureWrap {
    match w {
        gltf::texture::WrappingMode::Repeat => TextureWrap::Repeat,
        gltf::texture::WrappingMode::ClampToEdge => TextureWrap::ClampToEdge,
        gltf::texture::WrappingMode::MirroredRepeat => TextureWrap::MirroredRepeat,
    }
}

/// `KHR_texture_transform`'s T · R · S. The rotation is
/// `u' = cos·u + sin·v, v' = −sin·u + cos·v`: the sign that makes the
/// extension's own example (offset (0, 1), rotation π/2, scale ½: the
/// lower-left quadrant, turned) land inside the image, and the one three.js
/// uses.
pub fn uv_matrix(offset: [f32; 2], rotation: f32, scale: [f32; 2]) -> Mat3 {
    let (s, c) = rotation.sin_cos();
    let t = Mat3::from_translation(Vec2::from(offset));
    let r = Mat3::from_cols(
        Vec3::new(c, -s, 0.0),
        Vec3::new(s, c, 0.0),
        Vec3::new(0.0, 0.0, 1.0),
    );
    t * r * Mat3::from_scale(Vec2::from(scale))
}

/// `extras.cena` as `cena export` writes it, if its diffuse and emissive
/// still match the glTF factors (which the exporter writes clamped).
fn exported_material(m: &gltf::Material, read: &GltfMaterial) -> Option<GlMaterial> {
    let raw = m.extras().as_ref()?;
    let value: serde_json::Value = serde_json::from_str(raw.get()).ok()?;
    let c = value.get("cena")?;
    let v3 = |k: &str| -> Option<Vec3> {
        let a = c.get(k)?.as_array()?;
        let f = |i: usize| a.get(i)?.as_f64().map(|x| x as f32);
        (a.len() == 3).then_some(Vec3::new(f(0)?, f(1)?, f(2)?))
    };
    let gl = GlMaterial {
        diffuse: v3("diffuse")?,
        ambient: v3("ambient")?,
        specular: v3("specular")?,
        emissive: v3("emissive")?,
        shininess: c.get("shininess")?.as_f64()? as f32,
    };
    let close = |a: Vec3, b: Vec3| (a.clamp(Vec3::ZERO, Vec3::ONE) - b).abs().max_element() < 1e-4;
    let base = Vec3::from_slice(&read.base_color[..3]);
    let values = [gl.diffuse, gl.ambient, gl.specular, gl.emissive];
    let finite = values.iter().all(|v| v.is_finite()) && gl.shininess.is_finite();
    (finite && close(gl.diffuse, base) && close(gl.emissive, Vec3::from(read.emissive)))
        .then_some(gl)
}

/// Warns once per material about what it has that is not drawn.
fn note_lost(m: &gltf::Material, label: &str, warnings: &mut Vec<String>) {
    let mut lost = Vec::new();
    if m.normal_texture().is_some() {
        lost.push("normal map");
    }
    if m.occlusion_texture().is_some() {
        lost.push("occlusion map");
    }
    if m.emissive_texture().is_some() {
        lost.push("emissive map");
    }
    if m.pbr_metallic_roughness()
        .metallic_roughness_texture()
        .is_some()
    {
        lost.push("metallic-roughness map");
    }
    if m.alpha_mode() != gltf::material::AlphaMode::Opaque {
        lost.push("transparency (drawn opaque)");
    }
    if !lost.is_empty() {
        warnings.push(format!("{label}: not drawn: {}", lost.join(", ")));
    }
}

//! Materials and textures: cena's fixed-function material mapped onto
//! glTF's metallic-roughness one, with the original values kept in
//! `extras.cena` so nothing is lost for a tool that wants them back.
//!
//! - diffuse → `baseColorFactor` (alpha 1); the texture, if any, is the
//!   `baseColorTexture`, which glTF multiplies by the factor as cena does;
//! - emissive → `emissiveFactor`;
//! - metallic 0 (a fixed-function surface is a dielectric);
//! - specular and shininess → `roughnessFactor`: no specular colour means a
//!   fully rough surface (1); otherwise the Blinn-Phong exponent `n` maps to
//!   roughness `(2 / (n + 2))^¼`, the usual match of a Phong lobe to a GGX
//!   one (`α = √(2 / (n + 2))`, `roughness = √α`);
//! - ambient has no glTF counterpart (it lives only in the extras).

use std::collections::HashMap;
use std::path::Path;

use cena_mesh::formats::GlbBuilder;
use cena_scene::{Material, Scene, TextureFilter, TextureId};
use serde_json::json;

/// Materials and textures added so far, so each distinct one is written once.
pub struct Looks {
    materials: HashMap<([u32; 13], Option<TextureId>), usize>,
    textures: HashMap<TextureId, Option<usize>>,
    sampler: Option<usize>,
    /// The look's minification, which the one sampler carries.
    pub filter: TextureFilter,
    /// One line per texture that could not be embedded.
    pub warnings: Vec<String>,
}

impl Looks {
    /// Nothing written yet; textures sampled as `filter` says.
    pub fn new(filter: TextureFilter) -> Looks {
        Looks {
            materials: HashMap::new(),
            textures: HashMap::new(),
            sampler: None,
            filter,
            warnings: Vec::new(),
        }
    }
}

/// `(2 / (n + 2))^¼`, or 1 for a surface with no specular colour.
pub fn roughness(material: &Material) -> f32 {
    if material.specular.max_element() <= 0.0 {
        return 1.0;
    }
    (2.0 / (material.shininess.max(0.0) + 2.0)).powf(0.25)
}

fn key(m: &Material) -> [u32; 13] {
    let v = [
        m.diffuse.x,
        m.diffuse.y,
        m.diffuse.z,
        m.ambient.x,
        m.ambient.y,
        m.ambient.z,
        m.specular.x,
        m.specular.y,
        m.specular.z,
        m.emissive.x,
        m.emissive.y,
        m.emissive.z,
        m.shininess,
    ];
    v.map(f32::to_bits)
}

fn unit3(v: glam::Vec3) -> [f32; 3] {
    v.clamp(glam::Vec3::ZERO, glam::Vec3::ONE).to_array()
}

impl Looks {
    /// The glTF material for `material` with `texture`, added on first use.
    pub fn material(
        &mut self,
        b: &mut GlbBuilder,
        scene: &Scene,
        material: &Material,
        texture: Option<TextureId>,
    ) -> usize {
        let k = (key(material), texture);
        if let Some(&i) = self.materials.get(&k) {
            return i;
        }
        let d = unit3(material.diffuse);
        let mut pbr = json!({
            "baseColorFactor": [d[0], d[1], d[2], 1.0],
            "metallicFactor": 0.0,
            "roughnessFactor": roughness(material),
        });
        if let Some(tex) = texture.and_then(|t| self.texture(b, scene, t)) {
            pbr["baseColorTexture"] = json!({"index": tex});
        }
        let m = json!({
            "name": format!("material {}", self.materials.len()),
            "pbrMetallicRoughness": pbr,
            "emissiveFactor": unit3(material.emissive),
            "extras": {"cena": {
                "diffuse": material.diffuse.to_array(),
                "ambient": material.ambient.to_array(),
                "specular": material.specular.to_array(),
                "emissive": material.emissive.to_array(),
                "shininess": material.shininess,
            }},
        });
        let i = b.add_material(m);
        self.materials.insert(k, i);
        i
    }

    /// The glTF texture of a scene texture, its image embedded; `None` (and
    /// a warning) when the file cannot be read or is not PNG or JPEG.
    fn texture(&mut self, b: &mut GlbBuilder, scene: &Scene, id: TextureId) -> Option<usize> {
        if let Some(&t) = self.textures.get(&id) {
            return t;
        }
        let file = scene.textures.get(id.0 as usize)?;
        let made = match image_bytes(&file.path) {
            Ok((bytes, mime)) => {
                let view = b.add_view(&bytes, None, None);
                let name = file.written.clone();
                let image = b.add_object(
                    "images",
                    json!({"bufferView": view, "mimeType": mime, "name": name}),
                );
                let sampler = self.sampler(b);
                Some(b.add_object("textures", json!({"sampler": sampler, "source": image})))
            }
            Err(why) => {
                self.warnings.push(format!(
                    "{}: texture {} not embedded: {why}",
                    file.span, file.written
                ));
                None
            }
        };
        self.textures.insert(id, made);
        made
    }

    /// The one sampler: repeating, magnified linearly and minified as the
    /// look says (GL's constants, which glTF uses).
    fn sampler(&mut self, b: &mut GlbBuilder) -> usize {
        let min = match self.filter {
            TextureFilter::Linear => 9729,
            TextureFilter::NearestMipmapLinear => 9986,
            TextureFilter::Trilinear => 9987,
        };
        *self.sampler.get_or_insert_with(|| {
            b.add_object(
                "samplers",
                json!({"magFilter": 9729, "minFilter": min, "wrapS": 10497, "wrapT": 10497}),
            )
        })
    }
}

/// The file's bytes and MIME type, when it is a PNG or a JPEG (the two
/// image types every glTF reader must accept).
fn image_bytes(path: &Path) -> Result<(Vec<u8>, &'static str), String> {
    let bytes = std::fs::read(path).map_err(|e| e.to_string())?;
    let mime = if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        "image/png"
    } else if bytes.starts_with(&[0xFF, 0xD8, 0xFF]) {
        "image/jpeg"
    } else {
        return Err("glTF embeds only PNG and JPEG images".into());
    };
    Ok((bytes, mime))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    fn mat(spec: f32, shine: f32) -> Material {
        Material {
            diffuse: Vec3::splat(0.5),
            ambient: Vec3::splat(0.2),
            specular: Vec3::splat(spec),
            emissive: Vec3::ZERO,
            shininess: shine,
        }
    }

    #[test]
    fn roughness_falls_as_shininess_rises_and_is_one_without_specular() {
        assert_eq!(roughness(&mat(0.0, 128.0)), 1.0);
        assert_eq!(roughness(&mat(1.0, 0.0)), 1.0);
        let r = [1.0, 10.0, 50.0, 128.0].map(|n| roughness(&mat(1.0, n)));
        assert!(r.windows(2).all(|w| w[1] < w[0]), "{r:?}");
        assert!((roughness(&mat(1.0, 128.0)) - (2.0f32 / 130.0).powf(0.25)).abs() < 1e-6);
    }
}

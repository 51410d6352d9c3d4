//! Sphere impostors lit from afar (`shaders/impostor_far.wgsl`): when a
//! frame's lights allow it, and which shader variant a group takes.
//!
//! Every varying costs a software rasteriser per triangle (set-up) and per
//! block of pixels (interpolation), whether the fragment shader reads it or
//! not: on the 4,096-sphere grid, dropping the unused ones (a second
//! light's, the texture axes of an untextured group) took the frame from
//! about 50 to 66 fps. So each (textured, light count) pair has its own
//! varyings and entry points, written out in the static
//! `shaders/impostor_far_variants.wgsl` (override constants cannot change
//! a struct); the pipeline picks one by entry point and specialises the
//! rest with override constants, as every other pipeline does.

use glam::Vec3;

/// How far from a point light, in radii of the sphere, an impostor is lit
/// from afar: the light's direction then turns by at most asin(1/64) =
/// 0.9° over the sphere (n·l off by under 1/64, 4/255 of the lit colour),
/// and its distance by 1/64 either way (attenuation within about 3%).
pub(crate) const FAR_RATIO: f32 = 64.0;

/// The most lights the far-lit impostor shader takes (`FAR_LIGHTS` in
/// shaders/impostor_far.wgsl).
pub(crate) const FAR_LIGHTS: usize = 2;

/// What the far-lit path needs of a frame's lights: the world positions of
/// its point lights (directional lights are far from everything). `None`
/// where the frame has more than [`FAR_LIGHTS`] lights or a spot light with
/// a cone, whose edge can cross a sphere: those impostors are lit per pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FarLights {
    points: [Vec3; FAR_LIGHTS],
    count: usize,
}

impl FarLights {
    /// For the enabled `lights` of a frame (`lighting` false: none count).
    pub fn of(lights: &[cena_scene::Light], lighting: bool) -> Option<Self> {
        use cena_scene::LightKind;
        let mut far = Self {
            points: [Vec3::ZERO; FAR_LIGHTS],
            count: 0,
        };
        if !lighting {
            return Some(far);
        }
        let mut enabled = 0;
        for l in lights.iter().filter(|l| l.enabled) {
            enabled += 1;
            if enabled > FAR_LIGHTS {
                return None;
            }
            let at = match l.kind {
                LightKind::Directional { .. } => continue,
                LightKind::Point { position } => position,
                LightKind::Spot {
                    position,
                    cutoff_deg,
                    ..
                } if cutoff_deg >= 180.0 => position,
                LightKind::Spot { .. } => return None,
            };
            far.points[far.count] = at;
            far.count += 1;
        }
        Some(far)
    }

    /// Whether a sphere at world `centre` with world `radius` is far from
    /// every point light.
    pub fn far_from(&self, centre: Vec3, radius: f32) -> bool {
        let min2 = (FAR_RATIO * radius) * (FAR_RATIO * radius);
        self.points[..self.count]
            .iter()
            .all(|p| p.distance_squared(centre) >= min2)
    }
}

/// The far-lit variants, by light count: their names in
/// shaders/impostor_far_variants.wgsl (entry points:
/// `impostor::entry_points`).
const PLAIN: [&str; FAR_LIGHTS + 1] = ["far_plain0", "far_plain1", "far_plain2"];
const TEXTURED: [&str; FAR_LIGHTS + 1] = ["far_textured0", "far_textured1", "far_textured2"];

/// The name of the variant for `textured` models under `lights` lights (at
/// most [`FAR_LIGHTS`]; more use the last, which [`FarLights::of`] never
/// lets happen).
pub(crate) fn variant_name(textured: bool, lights: u32) -> &'static str {
    let names = if textured { &TEXTURED } else { &PLAIN };
    names[(lights as usize).min(FAR_LIGHTS)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn far_lighting_needs_every_point_light_64_radii_away_and_no_spot_cone() {
        use cena_scene::{Light, LightKind};
        let light = Light::gl_default;
        let point = light(LightKind::Point {
            position: Vec3::new(0.0, 100.0, 0.0),
        });
        let sun = light(LightKind::Directional { direction: Vec3::Y });
        let far = FarLights::of(&[point, sun], true).expect("two lights");
        assert!(far.far_from(Vec3::ZERO, 1.0));
        assert!(far.far_from(Vec3::new(0.0, 36.0, 0.0), 1.0));
        assert!(!far.far_from(Vec3::new(0.0, 36.1, 0.0), 1.0));
        assert!(!far.far_from(Vec3::ZERO, 2.0));
        assert!(FarLights::of(&[point, sun, sun], true).is_none());
        assert!(
            FarLights::of(&[point, sun, sun], false)
                .is_some_and(|f| f.far_from(Vec3::Y * 99.0, 1.0))
        );
        let spot = |cutoff_deg| {
            light(LightKind::Spot {
                position: Vec3::Y * 1e3,
                direction: -Vec3::Y,
                cutoff_deg,
                exponent: 1.0,
            })
        };
        assert!(FarLights::of(&[spot(45.0)], true).is_none());
        assert!(FarLights::of(&[spot(180.0)], true).is_some_and(|f| f.far_from(Vec3::ZERO, 1.0)));
    }

    /// The static variants match `FAR_LIGHTS`: every (textured, light
    /// count) has its entry points, and the instanced module has no pulled
    /// stage (an adapter without storage in the vertex stage compiles it).
    #[test]
    fn every_variant_has_its_entry_points() {
        use crate::shaders::{LightBinding, impostor_source};
        let src = impostor_source(LightBinding::Storage, true);
        let instanced = impostor_source(LightBinding::Storage, false);
        for textured in [false, true] {
            for lights in 0..=FAR_LIGHTS as u32 {
                let (pulled, vs, fs) =
                    crate::impostor::entry_points(variant_name(textured, lights));
                for e in [&pulled, &vs, &fs] {
                    assert!(src.contains(&format!("fn {e}(")), "{e}");
                }
                for e in [&vs, &fs] {
                    assert!(instanced.contains(&format!("fn {e}(")), "{e}");
                }
            }
        }
        assert!(!instanced.contains("_pulled("));
    }
}

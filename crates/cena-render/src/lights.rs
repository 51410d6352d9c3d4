//! Lights to eye space, as `glLightfv` stores them when called after the
//! camera's `gluLookAt`, and the cap on how many reach the shader.

use cena_scene::{Light, LightKind};
use glam::{Mat4, Vec3};

use crate::gpu_types::LightRaw;

/// Marks "no spot cone" (cutoff 180°) in `LightRaw::spot.w`.
const NO_SPOT: f32 = -2.0;

/// The enabled lights in eye space. Beyond `max`, keeps the brightest and
/// says how many were dropped.
pub(crate) fn pack(lights: &[Light], view: Mat4, max: usize, out: &mut Vec<LightRaw>) -> usize {
    out.clear();
    let enabled = lights.iter().filter(|l| l.enabled);
    let dropped;
    if enabled.clone().count() > max {
        let mut sorted: Vec<&Light> = enabled.collect();
        sorted.sort_by(|a, b| brightness(b).total_cmp(&brightness(a)));
        dropped = sorted.len() - max;
        out.extend(sorted[..max].iter().map(|l| to_eye(l, view)));
    } else {
        dropped = 0;
        out.extend(enabled.map(|l| to_eye(l, view)));
    }
    dropped
}

/// How much a light adds at best, for choosing which to keep.
fn brightness(l: &Light) -> f32 {
    (l.ambient + l.diffuse + l.specular).element_sum() / l.attenuation[0].max(1e-6)
}

fn to_eye(l: &Light, view: Mat4) -> LightRaw {
    let v4 = |v: Vec3, w: f32| [v.x, v.y, v.z, w];
    let (position, spot, exponent) = match l.kind {
        LightKind::Point { position } => (view.transform_point3(position).extend(1.0), None, 0.0),
        LightKind::Directional { direction } => (
            view.transform_vector3(direction)
                .normalize_or_zero()
                .extend(0.0),
            None,
            0.0,
        ),
        LightKind::Spot {
            position,
            direction,
            cutoff_deg,
            exponent,
        } => {
            let cone = (cutoff_deg < 180.0).then(|| {
                let d = view.transform_vector3(direction).normalize_or_zero();
                (d, cutoff_deg.clamp(0.0, 90.0).to_radians().cos())
            });
            (view.transform_point3(position).extend(1.0), cone, exponent)
        }
    };
    let spot = match spot {
        Some((d, cos)) => v4(d, cos),
        None => [0.0, 0.0, -1.0, NO_SPOT],
    };
    let a = l.attenuation;
    LightRaw {
        position: position.to_array(),
        ambient: v4(l.ambient, 1.0),
        diffuse: v4(l.diffuse, 1.0),
        specular: v4(l.specular, 1.0),
        spot,
        attenuation: [a[0], a[1], a[2], exponent],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(at: Vec3, diffuse: f32) -> Light {
        Light {
            kind: LightKind::Point { position: at },
            ambient: Vec3::ZERO,
            diffuse: Vec3::splat(diffuse),
            specular: Vec3::ZERO,
            attenuation: [1.0, 0.0, 0.0],
            enabled: true,
        }
    }

    #[test]
    fn positions_move_to_eye_space_and_directions_stay_unit() {
        let view = crate::frame::look_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y);
        let mut out = Vec::new();
        let mut dir = point(Vec3::ZERO, 1.0);
        dir.kind = LightKind::Directional {
            direction: Vec3::new(0.0, 0.0, 3.0),
        };
        pack(&[point(Vec3::ZERO, 1.0), dir], view, 8, &mut out);
        assert_eq!(out[0].position, [0.0, 0.0, -5.0, 1.0]);
        assert_eq!(out[1].position, [0.0, 0.0, 1.0, 0.0]);
    }

    #[test]
    fn over_the_cap_keeps_the_brightest_and_skips_disabled() {
        let mut lights: Vec<Light> = (0..10).map(|i| point(Vec3::ZERO, i as f32)).collect();
        lights[9].enabled = false;
        let mut out = Vec::new();
        let dropped = pack(&lights, Mat4::IDENTITY, 3, &mut out);
        assert_eq!(dropped, 6);
        let kept: Vec<f32> = out.iter().map(|l| l.diffuse[0]).collect();
        assert_eq!(kept, vec![8.0, 7.0, 6.0]);
    }

    #[test]
    fn a_180_degree_cutoff_means_no_cone() {
        let mut l = point(Vec3::ZERO, 1.0);
        l.kind = LightKind::Spot {
            position: Vec3::ZERO,
            direction: Vec3::NEG_Z,
            cutoff_deg: 180.0,
            exponent: 0.0,
        };
        let mut out = Vec::new();
        pack(&[l], Mat4::IDENTITY, 1, &mut out);
        assert!(out[0].spot[3] < -1.0);
    }
}

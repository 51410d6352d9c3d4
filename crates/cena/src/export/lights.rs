//! The camera and the lights as glTF nodes.
//!
//! glTF cameras look down their node's −Z with +Y up, and punctual lights
//! shine down −Z, so each becomes a root node whose rotation turns −Z onto
//! the wanted direction. cena's lights live in world space (the course sets
//! them after the camera), hence root nodes.
//!
//! Kept: type, position, direction, diffuse colour (as `color`, intensity
//! 1), a spot's cutoff (as `outerConeAngle`; `innerConeAngle` 0). Lost:
//! ambient and specular colours, attenuation (glTF lights fall off with the
//! inverse square of distance by definition) and the spot exponent. A spot
//! whose cutoff is 90° or more lights every direction in OpenGL's model, so
//! it is written as a point light. Disabled lights are left out.

use cena_mesh::formats::GlbBuilder;
use cena_scene::{Camera, LightKind, Scene};
use glam::{Mat3, Quat, Vec3};
use serde_json::{Value, json};

const EXT: &str = "KHR_lights_punctual";

/// Adds the scene's camera as a node; returns the node.
pub fn camera(b: &mut GlbBuilder, scene: &Scene) -> usize {
    let cam = &scene.camera;
    let aspect = scene.window.width.max(1) as f32 / scene.window.height.max(1) as f32;
    let index = b.add_object(
        "cameras",
        json!({"type": "perspective", "name": "camera", "perspective": {
            "yfov": cam.fov_deg.clamp(1e-3, 179.9).to_radians(),
            "znear": cam.near.max(1e-6),
            "zfar": cam.far.max(cam.near.max(1e-6) * 2.0),
            "aspectRatio": aspect,
        }}),
    );
    b.add_node(json!({
        "name": "camera",
        "camera": index,
        "translation": cam.position.to_array(),
        "rotation": camera_rotation(cam).to_array(),
    }))
}

/// The rotation taking glTF's camera frame (−Z forward, +Y up) onto a
/// look-at camera's.
pub fn camera_rotation(cam: &Camera) -> Quat {
    let Some(forward) = (cam.look_at - cam.position).try_normalize() else {
        return Quat::IDENTITY;
    };
    let right = forward
        .cross(cam.up)
        .try_normalize()
        .or_else(|| forward.cross(Vec3::Z).try_normalize())
        .unwrap_or(Vec3::X);
    let up = right.cross(forward);
    Quat::from_mat3(&Mat3::from_cols(right, up, -forward)).normalize()
}

/// Adds every enabled light as a root node; returns the nodes.
pub fn lights(b: &mut GlbBuilder, scene: &Scene) -> Vec<usize> {
    let mut defs = Vec::new();
    let mut nodes = Vec::new();
    for (i, light) in scene.lights.iter().enumerate().filter(|(_, l)| l.enabled) {
        let color = light.diffuse.clamp(Vec3::ZERO, Vec3::ONE).to_array();
        let name = format!("light {i}");
        let (def, place): (Value, Value) = match light.kind {
            LightKind::Point { position } => (
                json!({"type": "point"}),
                json!({"translation": position.to_array()}),
            ),
            LightKind::Directional { direction } => (
                json!({"type": "directional"}),
                json!({"rotation": shine_along(-direction).to_array()}),
            ),
            LightKind::Spot {
                position,
                cutoff_deg,
                ..
            } if cutoff_deg >= 90.0 => (
                json!({"type": "point"}),
                json!({"translation": position.to_array()}),
            ),
            LightKind::Spot {
                position,
                direction,
                cutoff_deg,
                ..
            } => (
                json!({"type": "spot", "spot": {
                    "innerConeAngle": 0.0,
                    "outerConeAngle": cutoff_deg.max(1e-3).to_radians(),
                }}),
                json!({"translation": position.to_array(),
                       "rotation": shine_along(direction).to_array()}),
            ),
        };
        let mut def = def;
        def["color"] = json!(color);
        def["intensity"] = json!(1.0);
        def["name"] = json!(name);
        let mut node = place;
        node["name"] = json!(name);
        node["extensions"] = json!({EXT: {"light": defs.len()}});
        defs.push(def);
        nodes.push(b.add_node(node));
    }
    if !defs.is_empty() {
        b.set_extension(EXT, json!({"lights": defs}));
    }
    nodes
}

/// The rotation turning −Z onto `direction` (the way the light travels).
fn shine_along(direction: Vec3) -> Quat {
    match direction.try_normalize() {
        Some(d) => Quat::from_rotation_arc(Vec3::NEG_Z, d).normalize(),
        None => Quat::IDENTITY,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_rotation_points_minus_z_at_the_target_and_y_up() {
        let cam = Camera {
            position: Vec3::new(5.0, 5.0, 5.0),
            look_at: Vec3::ZERO,
            up: Vec3::Y,
            fov_deg: 60.0,
            near: 1.0,
            far: 100.0,
        };
        let q = camera_rotation(&cam);
        let forward = q * Vec3::NEG_Z;
        assert!(
            forward.abs_diff_eq(-cam.position.normalize(), 1e-5),
            "{forward}"
        );
        let up = q * Vec3::Y;
        assert!(up.y > 0.0 && up.dot(forward).abs() < 1e-5, "{up}");
    }

    #[test]
    fn lights_shine_down_their_minus_z() {
        let d = Vec3::new(1.0, -2.0, 0.5);
        let q = shine_along(d);
        assert!((q * Vec3::NEG_Z).abs_diff_eq(d.normalize(), 1e-5));
        let q = shine_along(Vec3::Z);
        assert!((q * Vec3::NEG_Z).abs_diff_eq(Vec3::Z, 1e-5));
    }
}

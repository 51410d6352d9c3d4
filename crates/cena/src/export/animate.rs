//! A stage as a glTF node (its t = 0 pose) and, when it moves, its
//! animation: one animation per animated transform, so each loops with its
//! own period in a player that loops clips (three.js, Blender's NLA).

use cena_mesh::formats::GlbBuilder;
use cena_scene::{NodeId, Scene};
use glam::{Quat, Vec3};
use serde_json::{Value, json};

use super::keys;
use super::stages::{Motion, Stage};

const FLOAT: u32 = 5126;

/// The node of `stage` at rest: its static slots, and its animated slots
/// at t = 0, so a viewer without animation shows the first frame.
pub fn rest_node(scene: &Scene, id: NodeId, stage: &Stage, name: &str) -> Value {
    let mut translation = stage.translation;
    let mut rotation = stage.rotation;
    if let Some(Motion::Path {
        points,
        period,
        align,
        index,
    }) = &stage.motion
    {
        let k = path_keys(scene, id, points, *period, *align, *index);
        translation = k.positions[0];
        if let Some(r) = k.rotations {
            rotation = r[0];
        }
    }
    let mut node = json!({"name": name});
    if translation != Vec3::ZERO {
        node["translation"] = json!(translation.to_array());
    }
    if rotation != Quat::IDENTITY {
        node["rotation"] = json!(rotation.normalize().to_array());
    }
    if stage.scale != Vec3::ONE {
        node["scale"] = json!(stage.scale.to_array());
    }
    node
}

fn path_keys(
    scene: &Scene,
    id: NodeId,
    points: &[Vec3],
    period: f32,
    align: bool,
    index: usize,
) -> keys::PathKeys {
    let table = scene.animation.get(id, index as u32);
    keys::path_keys(points, period, align, table)
}

/// Adds the animation of `stage` (if it moves) driving glTF node `node`.
pub fn add_motion(
    b: &mut GlbBuilder,
    scene: &Scene,
    id: NodeId,
    stage: &Stage,
    node: usize,
    name: &str,
) {
    let Some(motion) = &stage.motion else {
        return;
    };
    let mut channels = Vec::new();
    let mut samplers = Vec::new();
    let mut channel = |input: usize, output: usize, path: &str| {
        samplers.push(json!({"input": input, "output": output, "interpolation": "LINEAR"}));
        channels.push(json!({"sampler": samplers.len() - 1,
            "target": {"node": node, "path": path}}));
    };
    match motion {
        Motion::Spin { period, axis } => {
            let (times, rots) = keys::spin_keys(*period, *axis);
            let input = time_accessor(b, &times);
            let output = vec_accessor(b, &quat_floats(&rots), "VEC4", rots.len());
            channel(input, output, "rotation");
        }
        Motion::Path {
            points,
            period,
            align,
            index,
        } => {
            let k = path_keys(scene, id, points, *period, *align, *index);
            let input = time_accessor(b, &k.times);
            let pos: Vec<f32> = k.positions.iter().flat_map(|p| p.to_array()).collect();
            let output = vec_accessor(b, &pos, "VEC3", k.positions.len());
            channel(input, output, "translation");
            if let Some(rots) = &k.rotations {
                let output = vec_accessor(b, &quat_floats(rots), "VEC4", rots.len());
                channel(input, output, "rotation");
            }
        }
    }
    b.add_object(
        "animations",
        json!({"name": name, "samplers": samplers, "channels": channels}),
    );
}

fn quat_floats(q: &[Quat]) -> Vec<f32> {
    q.iter().flat_map(|q| q.normalize().to_array()).collect()
}

/// Key times, with the min/max glTF requires of sampler inputs.
fn time_accessor(b: &mut GlbBuilder, times: &[f32]) -> usize {
    let view = b.add_view(&le(times), None, None);
    let lo = times.first().copied().unwrap_or(0.0);
    let hi = times.last().copied().unwrap_or(0.0);
    b.add_accessor(json!({"bufferView": view, "componentType": FLOAT,
        "count": times.len(), "type": "SCALAR", "min": [lo], "max": [hi]}))
}

fn vec_accessor(b: &mut GlbBuilder, values: &[f32], kind: &str, count: usize) -> usize {
    let view = b.add_view(&le(values), None, None);
    b.add_accessor(json!({"bufferView": view, "componentType": FLOAT,
        "count": count, "type": kind}))
}

/// f32s as little-endian bytes.
fn le(values: &[f32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

//! Line geometry for the axes and the animation paths.

use cena_scene::Curve;
use glam::Vec3;

use crate::gpu_types::LineVertex;

/// Half-length of each axis line: long enough to cross any course scene,
/// and clipped by the far plane anyway.
pub(crate) const AXIS_LENGTH: f32 = 1000.0;

/// X red, Y green, Z blue, through the origin in both directions, as the
/// course references draw them.
pub(crate) fn axes(out: &mut Vec<LineVertex>) {
    let axes = [
        (Vec3::X, [1.0, 0.0, 0.0, 1.0]),
        (Vec3::Y, [0.0, 1.0, 0.0, 1.0]),
        (Vec3::Z, [0.0, 0.0, 1.0, 1.0]),
    ];
    for (dir, color) in axes {
        out.push(LineVertex::at(-dir * AXIS_LENGTH, color));
        out.push(LineVertex::at(dir * AXIS_LENGTH, color));
    }
}

/// Each curve as a closed loop of segments, in world space.
pub(crate) fn curves(curves: &[Curve], out: &mut Vec<LineVertex>) {
    let color = [1.0, 1.0, 1.0, 1.0];
    for c in curves {
        let n = c.points.len();
        if n < 2 {
            continue;
        }
        for i in 0..n {
            let a = c.parent_world.transform_point3(c.points[i]);
            let b = c.parent_world.transform_point3(c.points[(i + 1) % n]);
            out.push(LineVertex::at(a, color));
            out.push(LineVertex::at(b, color));
        }
    }
}

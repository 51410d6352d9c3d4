//! Line geometry for the axes and the animation paths.

use cena_scene::{Curve, Scene, TextureId};
use glam::Vec3;

use crate::gpu_types::LineVertex;

/// Half-length of each axis line: long enough to cross any course scene,
/// and clipped by the far plane anyway.
pub(crate) const AXIS_LENGTH: f32 = 1000.0;

/// `LineVertex::offset.w` of the axes: lines.wgsl multiplies their colour
/// by the bound texture sampled at texture coordinate (0, 0).
const TINTED: f32 = -1.0;

/// X red, Y green, Z blue, through the origin in both directions, as the
/// course references draw them: tinted by the texture of the scene's last
/// model ([`axes_texture`]), as the course engine left it bound.
pub(crate) fn axes(out: &mut Vec<LineVertex>) {
    let axes = [
        (Vec3::X, [1.0, 0.0, 0.0, 1.0]),
        (Vec3::Y, [0.0, 1.0, 0.0, 1.0]),
        (Vec3::Z, [0.0, 0.0, 1.0, 1.0]),
    ];
    for (dir, color) in axes {
        for end in [-dir, dir] {
            let mut v = LineVertex::at(end * AXIS_LENGTH, color);
            v.offset[3] = TINTED;
            out.push(v);
        }
    }
}

/// The texture the axes are drawn with: that of the last model in document
/// order (the last one the course engine drew), or none. The course engine
/// drew its lines with the last model's texture still bound and texturing
/// on, at the current texture coordinate (0, 0): test 4_6's axes are the
/// pure colours times the mean of `box.jpg`'s four corner texels (see
/// docs/rendering.md).
pub(crate) fn axes_texture(scene: &Scene) -> Option<TextureId> {
    let mut last = None;
    let mut stack: Vec<_> = scene.roots.iter().rev().copied().collect();
    while let Some(id) = stack.pop() {
        let Some(node) = scene.nodes.get(id.0 as usize) else {
            continue;
        };
        if let Some(m) = node.models.last() {
            last = Some(m.texture);
        }
        stack.extend(node.children.iter().rev());
    }
    last.flatten()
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

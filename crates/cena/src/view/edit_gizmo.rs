//! The on-screen gizmo of edit mode: three axis handles at the selected
//! group's origin, drawn with egui's painter and dragged along their
//! screen-projected axes (move, scale) or round them (rotate).
//!
//! Written here rather than taken from `transform-gizmo-egui`: its latest
//! release (0.11) is built on egui 0.36 and needs Rust 1.96, and the viewer
//! uses egui 0.38 on Rust 1.95 (docs/viewer.md, "Edit mode"). The gizmo
//! lives in the viewer, not in egui, so a scripted `drag` grabs a handle
//! exactly as the mouse does.

use super::Viewer;
use super::edit::EditMode as _;
use super::edit::Tool;
use super::edit_points::PointOps as _;
use cena_edit::StaticTransform;
use cena_scene::{NodeId, Scene, Transform};
use cena_view::Button;
use glam::{Mat4, Quat, Vec2, Vec3};

/// How near (pixels) the pointer must be to grab a handle.
const GRAB: f32 = 7.0;
/// The handles' length, as a share of the distance to the eye: about the
/// same size on screen wherever the group is.
const SIZE: f32 = 0.15;
const RING_STEPS: usize = 48;

/// One axis handle on screen.
struct Handle {
    /// Its line (move, scale: two points) or ring (rotate), in pixels.
    points: Vec<Vec2>,
    /// Unit screen direction of the axis, and pixels per unit of the
    /// transform's own value along it.
    dir: Vec2,
    px_per_unit: f32,
    /// Pixels from the centre to the handle's end.
    length: f32,
    /// The axis points out of the screen (rotations then look reversed).
    toward_eye: bool,
}

/// The gizmo of the selected group for the current tool.
pub(super) struct Gizmo {
    centre: Vec2,
    handles: Vec<Option<Handle>>,
}

/// The scale tool's centre handle: all three factors together.
const UNIFORM: usize = 3;

/// A handle being dragged: everything measured at the press, so the edit
/// each move makes depends only on how far the pointer went.
#[derive(Debug, Clone)]
pub struct Drag {
    tool: Tool,
    /// 0–2: an axis; [`UNIFORM`]: the scale tool's centre.
    axis: usize,
    start: Vec2,
    centre: Vec2,
    dir: Vec2,
    px_per_unit: f32,
    length: f32,
    toward_eye: bool,
    /// Rotation so far (radians, screen), and the pointer's last angle.
    turned: f32,
    last_angle: f32,
    from: (Vec3, (f32, Vec3), Vec3),
    gesture: String,
}

pub(super) fn world_of(scene: &Scene, id: NodeId, t: f32) -> Mat4 {
    let mut m = Mat4::IDENTITY;
    let mut cur = Some(id);
    while let Some(n) = cur {
        m = scene.local_matrix(n, t) * m;
        cur = scene.nodes.get(n.0 as usize).and_then(|n| n.parent);
    }
    m
}

/// One transform's matrix at `t` (a curve counts as its start: the frame
/// is only used to orient handles).
pub(super) fn matrix(tr: &Transform, t: f32) -> Mat4 {
    let rot = |deg: f32, axis: Vec3| {
        let a = axis.try_normalize().unwrap_or(Vec3::Y);
        Mat4::from_axis_angle(a, deg.to_radians())
    };
    match tr {
        Transform::Translate(v) => Mat4::from_translation(*v),
        Transform::Rotate { angle_deg, axis } => rot(*angle_deg, *axis),
        Transform::RotateTimed { period, axis } if *period != 0.0 => {
            rot(360.0 * (t / period).fract(), *axis)
        }
        Transform::Scale(v) => Mat4::from_scale(*v),
        _ => Mat4::IDENTITY,
    }
}

/// The frame the tool's transform is applied in: the parent's world
/// matrix times the node's transforms before it (where `SetTransform`
/// finds or inserts it).
fn frame_before(scene: &Scene, id: NodeId, tool: Tool, t: f32) -> Mat4 {
    let parent = scene
        .nodes
        .get(id.0 as usize)
        .and_then(|n| n.parent)
        .map_or(Mat4::IDENTITY, |p| world_of(scene, p, t));
    let Some(node) = scene.nodes.get(id.0 as usize) else {
        return parent;
    };
    let trs = &node.transforms;
    let first = |f: fn(&Transform) -> bool| trs.iter().position(f);
    let after_last = |f: fn(&Transform) -> bool| trs.iter().rposition(f).map_or(0, |i| i + 1);
    let at = match tool {
        Tool::Move => first(|t| matches!(t, Transform::Translate(_))).unwrap_or(0),
        Tool::Rotate => first(|t| matches!(t, Transform::Rotate { .. }))
            .unwrap_or_else(|| after_last(|t| matches!(t, Transform::Translate(_)))),
        Tool::Scale => first(|t| matches!(t, Transform::Scale(_))).unwrap_or(trs.len()),
    };
    trs[..at].iter().fold(parent, |m, tr| m * matrix(tr, t))
}

fn dist_to_segment(p: Vec2, a: Vec2, b: Vec2) -> f32 {
    let ab = b - a;
    let k = ((p - a).dot(ab) / ab.length_squared().max(1e-9)).clamp(0.0, 1.0);
    (a + ab * k - p).length()
}

/// `v` to the nearest `1/per` (dividing, so 1.804 stays 1.804 when
/// printed, not 1.8040001).
pub(super) fn round_to(v: f32, per: f32) -> f32 {
    (v * per).round() / per
}

/// The gizmo on the viewer: projecting, its handles and their drags.
pub(super) trait GizmoOps {
    fn project(&self, p: Vec3) -> Option<Vec2>;
    fn gizmo(&self) -> Option<Gizmo>;
    /// A press on a handle starts a gizmo drag (true: the camera must not
    /// take it); its release ends the drag.
    /// A press on a handle (or on a curve's control point) starts a drag
    /// (true: the camera must not take it); its release ends the drag.
    fn gizmo_button(&mut self, button: Button, pressed: bool) -> bool;
    /// The pointer moved during a gizmo drag: one edit, amending the drag's.
    fn gizmo_moved(&mut self, pos: Vec2) -> bool;
}

impl GizmoOps for Viewer {
    fn project(&self, p: Vec3) -> Option<Vec2> {
        let f = self.frame();
        let clip = f.proj * f.view * p.extend(1.0);
        if clip.w <= 1e-6 {
            return None;
        }
        let ndc = clip.truncate() / clip.w;
        Some(Vec2::new(
            (ndc.x + 1.0) * 0.5 * self.viewport.x,
            (1.0 - ndc.y) * 0.5 * self.viewport.y,
        ))
    }

    fn gizmo(&self) -> Option<Gizmo> {
        if !self.edit.on {
            return None;
        }
        let node = self.edit_node()?;
        let t = self.clock.time;
        let tool = self.edit.tool;
        let origin = world_of(&self.scene, node, t).transform_point3(Vec3::ZERO);
        let centre = self.project(origin)?;
        let before = frame_before(&self.scene, node, tool, t);
        let size = (self.camera.view().eye - origin).length().max(1e-3) * SIZE;
        let handles = (0..3)
            .map(|i| {
                let w = before.transform_vector3(Vec3::AXES[i]);
                let k = w.length();
                let d = w.try_normalize()?;
                let end = self.project(origin + d * size)?;
                let s = end - centre;
                let toward_eye = d.dot(self.camera.view().eye - origin) > 0.0;
                let points = match tool {
                    Tool::Move | Tool::Scale => vec![centre, end],
                    Tool::Rotate => {
                        let (u, v) = d.any_orthonormal_pair();
                        (0..=RING_STEPS)
                            .filter_map(|j| {
                                let a = j as f32 / RING_STEPS as f32 * std::f32::consts::TAU;
                                self.project(origin + (u * a.cos() + v * a.sin()) * size)
                            })
                            .collect()
                    }
                };
                Some(Handle {
                    points,
                    dir: s.try_normalize().unwrap_or(Vec2::ZERO),
                    px_per_unit: s.length() / size * k,
                    length: s.length(),
                    toward_eye,
                })
            })
            .collect();
        Some(Gizmo { centre, handles })
    }

    /// A press on a handle starts a gizmo drag (true: the camera must not
    /// take it); its release ends the drag.
    /// A press on a handle (or on a curve's control point) starts a drag
    /// (true: the camera must not take it); its release ends the drag.
    fn gizmo_button(&mut self, button: Button, pressed: bool) -> bool {
        if !pressed {
            let point = self.edit.point_drag.take().is_some();
            return self.edit.drag.take().is_some() || point;
        }
        if button != Button::Left {
            return false;
        }
        let (Some(g), Some(node)) = (self.gizmo(), self.edit_node()) else {
            return false;
        };
        let tool = self.edit.tool;
        let Some(axis) = handle_at(&g, tool, self.pointer) else {
            return self.point_press();
        };
        // The centre: right or up grows, over the longest handle's length.
        let (dir, px_per_unit, length, toward_eye) = match g.handles.get(axis) {
            Some(Some(h)) => (h.dir, h.px_per_unit, h.length, h.toward_eye),
            Some(None) => return self.point_press(),
            None => {
                let longest = g.handles.iter().flatten().map(|h| h.length);
                let length = longest.fold(0.0, f32::max);
                (Vec2::new(1.0, -1.0).normalize(), 1.0, length, false)
            }
        };
        let angle = (self.pointer - g.centre).to_angle();
        self.edit.serial += 1;
        self.edit.drag = Some(Drag {
            tool,
            axis,
            start: self.pointer,
            centre: g.centre,
            dir,
            px_per_unit: px_per_unit.max(1e-6),
            length: length.max(1.0),
            toward_eye,
            turned: 0.0,
            last_angle: angle,
            from: self.static_transforms(node),
            gesture: format!("gizmo {}", self.edit.serial),
        });
        true
    }

    /// The pointer moved during a gizmo drag: one edit, amending the drag's.
    fn gizmo_moved(&mut self, pos: Vec2) -> bool {
        if self.point_moved(pos) {
            return true;
        }
        let Some(d) = self.edit.drag.as_mut() else {
            return false;
        };
        let along = (pos - d.start).dot(d.dir);
        let (t0, (a0, axis0), s0) = d.from;
        let transform = match d.tool {
            Tool::Move => {
                let mut t = t0;
                t[d.axis] = round_to(t0[d.axis] + along / d.px_per_unit, 1000.0);
                StaticTransform::Translate(t)
            }
            Tool::Scale => {
                let f = (1.0 + along / d.length).max(0.01);
                let mut s = s0;
                for i in 0..3 {
                    if d.axis == i || d.axis == UNIFORM {
                        s[i] = round_to(s0[i] * f, 1000.0);
                    }
                }
                StaticTransform::Scale(s)
            }
            Tool::Rotate => {
                let angle = (pos - d.centre).to_angle();
                let mut step = angle - d.last_angle;
                if step > std::f32::consts::PI {
                    step -= std::f32::consts::TAU;
                } else if step < -std::f32::consts::PI {
                    step += std::f32::consts::TAU;
                }
                d.turned += step;
                d.last_angle = angle;
                // Screen y points down: a turn that looks anticlockwise
                // about an axis pointing at the eye lowers the angle.
                let sign = if d.toward_eye { -1.0 } else { 1.0 };
                let deg = round_to(sign * d.turned.to_degrees(), 10.0);
                rotate_about(a0, axis0, Vec3::AXES[d.axis], deg)
            }
        };
        let gesture = Some(d.gesture.clone());
        self.edit_transform(transform, gesture);
        true
    }
}

/// The handle under `pos`, if any (the nearest within [`GRAB`]).
fn handle_at(g: &Gizmo, tool: Tool, pos: Vec2) -> Option<usize> {
    if tool == Tool::Scale && (pos - g.centre).length() < GRAB + 2.0 {
        return Some(UNIFORM);
    }
    let mut best: Option<(f32, usize)> = None;
    for (i, h) in g.handles.iter().enumerate() {
        let Some(h) = h else { continue };
        // An axis seen end-on cannot be dragged along.
        if tool != Tool::Rotate && h.length < 6.0 {
            continue;
        }
        // All three lines meet at the centre: a press there means none.
        if tool != Tool::Rotate && (pos - g.centre).length() < GRAB + 2.0 {
            continue;
        }
        let d = h
            .points
            .windows(2)
            .map(|w| dist_to_segment(pos, w[0], w[1]))
            .fold(f32::INFINITY, f32::min);
        if d <= GRAB && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, i));
        }
    }
    best.map(|(_, i)| i)
}

/// A rotation of `deg` about local axis `e` after the written one: the
/// angle changes alone when the axes agree, else the two compose.
fn rotate_about(angle0: f32, axis0: Vec3, e: Vec3, deg: f32) -> StaticTransform {
    let a0 = axis0.try_normalize().unwrap_or(Vec3::Y);
    let along = a0.dot(e);
    if along.abs() > 0.9999 || angle0 == 0.0 {
        let (angle, axis) = if angle0 == 0.0 {
            (deg, e)
        } else {
            (angle0 + deg * along.signum(), axis0)
        };
        return StaticTransform::Rotate {
            angle_deg: round_to(angle, 10.0),
            axis,
        };
    }
    let q =
        Quat::from_axis_angle(e, deg.to_radians()) * Quat::from_axis_angle(a0, angle0.to_radians());
    let (axis, angle) = q.to_axis_angle();
    StaticTransform::Rotate {
        angle_deg: round_to(angle.to_degrees(), 10.0),
        axis: (axis * 1e4).round() / 1e4,
    }
}

/// Draws the gizmo over the 3D view (below the panels).
pub fn paint(ctx: &egui::Context, v: &Viewer) {
    let Some(g) = v.gizmo() else { return };
    let ppp = ctx.pixels_per_point();
    let pt = |p: Vec2| egui::pos2(p.x / ppp, p.y / ppp);
    let painter = ctx.layer_painter(egui::LayerId::new(
        egui::Order::Background,
        egui::Id::unique("cena-gizmo"),
    ));
    let active = v.edit.drag.as_ref().map(|d| d.axis);
    let hover = handle_at(&g, v.edit.tool, v.pointer);
    let colours = [
        egui::Color32::from_rgb(230, 60, 60),
        egui::Color32::from_rgb(70, 200, 70),
        egui::Color32::from_rgb(70, 120, 240),
    ];
    for (i, h) in g.handles.iter().enumerate() {
        let Some(h) = h else { continue };
        let hot = active.or(hover) == Some(i);
        let colour = if hot {
            egui::Color32::YELLOW
        } else {
            colours[i]
        };
        let stroke = egui::Stroke::new(if hot { 4.0 } else { 2.5 }, colour);
        let points: Vec<egui::Pos2> = h.points.iter().map(|p| pt(*p)).collect();
        painter.add(egui::Shape::line(points.clone(), stroke));
        if let (Tool::Move | Tool::Scale, Some(end)) = (v.edit.tool, points.last()) {
            if v.edit.tool == Tool::Move {
                painter.circle_filled(*end, 5.0, colour);
            } else {
                let r = egui::Rect::from_center_size(*end, egui::vec2(9.0, 9.0));
                painter.rect_filled(r, 0.0, colour);
            }
        }
    }
    if v.edit.tool == Tool::Scale {
        // The uniform-scale handle.
        let hot = active.or(hover) == Some(UNIFORM);
        let colour = if hot {
            egui::Color32::YELLOW
        } else {
            egui::Color32::WHITE
        };
        let r = egui::Rect::from_center_size(pt(g.centre), egui::vec2(11.0, 11.0));
        painter.rect_stroke(
            r,
            0.0,
            egui::Stroke::new(if hot { 3.0 } else { 2.0 }, colour),
            egui::StrokeKind::Middle,
        );
    }
    painter.circle_filled(pt(g.centre), 3.5, egui::Color32::WHITE);
}

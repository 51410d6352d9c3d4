//! Edit mode's curve control points: each `<point>` of the selected
//! group's animated translates (`<translate time="…">`) is a handle. A drag
//! moves the point in the plane facing the camera through it (the pointer
//! carries it across the screen at its depth); the panel has its numbers,
//! and scripts `set point N X Y Z`. Each is written to that `<point>`'s
//! `x`/`y`/`z` attributes through the document — only the ones that
//! change — so the curve's `time` (and its other points) stay as written.

use super::Viewer;
use super::edit::EditMode as _;
use super::edit_gizmo::GizmoOps as _;
use super::edit_gizmo::{matrix, round_to, world_of};
use super::edit_props::num;
use cena_edit::{Edit, ElemRef};
use cena_scene::Transform;
use glam::{Mat4, Vec2, Vec3};

/// How near (pixels) the pointer must be to grab a point.
const GRAB: f32 = 7.0;

/// One control point of the selected group's curves.
#[derive(Debug, Clone)]
pub struct CurvePoint {
    /// Its `<point>` element.
    pub elem: ElemRef,
    /// As written, in the curve's frame.
    pub local: Vec3,
    /// The frame the curve applies in (the parent's world matrix times the
    /// group's transforms before the curve).
    pub frame: Mat4,
}

impl CurvePoint {
    pub fn world(&self) -> Vec3 {
        self.frame.transform_point3(self.local)
    }
}

/// A point being dragged, measured at the press: each move's edit depends
/// only on how far the pointer went.
#[derive(Debug, Clone)]
pub struct PointDrag {
    /// Its place in [`Viewer::curve_points`] (0-based).
    pub index: usize,
    elem: ElemRef,
    from: Vec3,
    world: Vec3,
    start: Vec2,
    /// The point's depth in normalised device coordinates, and the inverse
    /// of the view-projection, at the press.
    depth: f32,
    unproject: Mat4,
    to_local: Mat4,
    gesture: String,
}

/// The edits that move a `<point>` from `from` to `to`: only the changed
/// coordinates are written (a missing one is added).
fn point_edits(doc: &cena_edit::Document, at: &ElemRef, from: Vec3, to: Vec3) -> Vec<Edit> {
    ["x", "y", "z"]
        .iter()
        .enumerate()
        .filter(|(i, _)| to[*i] != from[*i])
        .map(|(i, name)| Edit::SetAttr {
            at: at.clone(),
            name: doc
                .attr_spelling(at, name)
                .unwrap_or_else(|| name.to_string()),
            value: num(to[i]),
        })
        .collect()
}

/// Curve control points on the viewer: their handles, drags and fields.
pub(super) trait PointOps {
    /// The control points of the selected group's curves, in document
    /// order (`set point N` counts from 1 in this order). Empty when the
    /// document and the scene on screen disagree (an edit the loader
    /// refused is showing the last good scene).
    fn curve_points(&self) -> Vec<CurvePoint>;
    /// The point handles on screen: (index, pixel position).
    fn point_handles(&self) -> Vec<(usize, Vec2)>;
    fn point_at(&self, pos: Vec2) -> Option<usize>;
    /// A press on a point handle starts a point drag (true: the camera
    /// must not take it).
    fn point_press(&mut self) -> bool;
    /// The pointer moved during a point drag: one edit, amending the drag's.
    fn point_moved(&mut self, pos: Vec2) -> bool;
    /// Sets control point `index` (0-based, as [`Viewer::curve_points`]
    /// orders them) to `to`, writing the coordinates that change.
    fn edit_point(&mut self, index: usize, to: Vec3, gesture: Option<String>) -> bool;
}

impl PointOps for Viewer {
    /// The control points of the selected group's curves, in document
    /// order (`set point N` counts from 1 in this order). Empty when the
    /// document and the scene on screen disagree (an edit the loader
    /// refused is showing the last good scene).
    fn curve_points(&self) -> Vec<CurvePoint> {
        let (Some(doc), Some(group), Some(node)) =
            (&self.edit.doc, &self.edit.selected, self.edit_node())
        else {
            return Vec::new();
        };
        let Some(n) = self.scene.nodes.get(node.0 as usize) else {
            return Vec::new();
        };
        let t = self.clock.time;
        let mut frame = n
            .parent
            .map_or(Mat4::IDENTITY, |p| world_of(&self.scene, p, t));
        let mut curves = Vec::new();
        for tr in &n.transforms {
            if let Transform::CatmullRom { points, .. } = tr {
                curves.push((frame, points));
            }
            frame *= matrix(tr, t);
        }
        if curves.is_empty() {
            return Vec::new();
        }
        if curves.len() > 1 {
            // A curve after another moves with it: take the scene's frames.
            let exact: Vec<Mat4> = self
                .scene
                .curves(t)
                .into_iter()
                .filter(|c| c.node == node)
                .map(|c| c.parent_world)
                .collect();
            for (c, m) in curves.iter_mut().zip(exact) {
                c.0 = m;
            }
        }
        let elems = doc.curve_points(group);
        if elems.len() != curves.len()
            || elems.iter().zip(&curves).any(|(e, c)| e.len() != c.1.len())
        {
            return Vec::new();
        }
        elems
            .into_iter()
            .zip(curves)
            .flat_map(|(els, (frame, pts))| {
                els.into_iter()
                    .zip(pts.iter())
                    .map(move |(elem, &local)| CurvePoint { elem, local, frame })
            })
            .collect()
    }

    /// The point handles on screen: (index, pixel position).
    fn point_handles(&self) -> Vec<(usize, Vec2)> {
        if !self.edit.on {
            return Vec::new();
        }
        self.curve_points()
            .iter()
            .enumerate()
            .filter_map(|(i, p)| Some((i, self.project(p.world())?)))
            .collect()
    }

    fn point_at(&self, pos: Vec2) -> Option<usize> {
        self.point_handles()
            .into_iter()
            .map(|(i, p)| ((p - pos).length(), i))
            .filter(|(d, _)| *d <= GRAB)
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, i)| i)
    }

    /// A press on a point handle starts a point drag (true: the camera
    /// must not take it).
    fn point_press(&mut self) -> bool {
        let Some(index) = self.point_at(self.pointer) else {
            return false;
        };
        let Some(p) = self.curve_points().into_iter().nth(index) else {
            return false;
        };
        let f = self.frame();
        let view_proj = f.proj * f.view;
        let world = p.world();
        let clip = view_proj * world.extend(1.0);
        self.edit.serial += 1;
        self.edit.point_drag = Some(PointDrag {
            index,
            elem: p.elem,
            from: p.local,
            world,
            start: self.pointer,
            depth: clip.z / clip.w,
            unproject: view_proj.inverse(),
            to_local: p.frame.inverse(),
            gesture: format!("point drag {}", self.edit.serial),
        });
        println!("dragging point {}", index + 1);
        true
    }

    /// The pointer moved during a point drag: one edit, amending the drag's.
    fn point_moved(&mut self, pos: Vec2) -> bool {
        let Some(d) = self.edit.point_drag.clone() else {
            return false;
        };
        let at = |px: Vec2| {
            let ndc = Vec2::new(
                px.x / self.viewport.x * 2.0 - 1.0,
                1.0 - px.y / self.viewport.y * 2.0,
            );
            d.unproject.project_point3(ndc.extend(d.depth))
        };
        let world = d.world + at(pos) - at(d.start);
        let local = d.to_local.transform_point3(world);
        let to = Vec3::from_array(local.to_array().map(|c| round_to(c, 1000.0)));
        if !to.is_finite() {
            return true;
        }
        let Some(doc) = &self.edit.doc else {
            return true;
        };
        let edits = point_edits(doc, &d.elem, d.from, to);
        self.edit_apply(edits, Some(d.gesture));
        true
    }

    /// Sets control point `index` (0-based, as [`Viewer::curve_points`]
    /// orders them) to `to`, writing the coordinates that change.
    fn edit_point(&mut self, index: usize, to: Vec3, gesture: Option<String>) -> bool {
        let points = self.curve_points();
        let Some(p) = points.get(index) else {
            let msg = if self.edit.selected.is_none() {
                "nothing selected (select a group with an animated translate)".to_string()
            } else {
                format!(
                    "no point {} (the selected group's curves have {} control points)",
                    index + 1,
                    points.len()
                )
            };
            self.edit.message = Some(msg);
            return false;
        };
        let Some(doc) = &self.edit.doc else {
            return false;
        };
        let edits = point_edits(doc, &p.elem, p.local, to);
        self.edit_apply(edits, gesture)
    }
}

/// The selected group's control points as numbers in the panel (one undo
/// step per dragged number).
pub fn fields(ui: &mut egui::Ui, v: &mut Viewer) {
    let points = v.curve_points();
    if points.is_empty() {
        return;
    }
    egui::CollapsingHeader::new(format!("curve points ({})", points.len()))
        .default_open(points.len() <= 12)
        .show(ui, |ui| {
            let mut edit = None;
            for (i, p) in points.iter().enumerate() {
                ui.horizontal(|ui| {
                    ui.label(format!("{:>2}", i + 1));
                    let mut q = p.local;
                    for c in 0..3 {
                        if ui
                            .add(egui::DragValue::new(&mut q[c]).speed(0.05))
                            .changed()
                        {
                            edit = Some((i, q, c));
                        }
                    }
                });
            }
            if let Some((i, q, c)) = edit {
                v.edit_point(i, q, Some(format!("point field {i} {c}")));
            }
        });
}

/// Draws the point handles (orange, numbered; yellow under the pointer or
/// while dragged) below the gizmo.
pub fn paint(ctx: &egui::Context, v: &Viewer) {
    let handles = v.point_handles();
    if handles.is_empty() {
        return;
    }
    let ppp = ctx.pixels_per_point();
    let painter = ctx.layer_painter(egui::LayerId::new(
        egui::Order::Background,
        egui::Id::unique("cena-curve-points"),
    ));
    let active = v.edit.point_drag.as_ref().map(|d| d.index);
    let hover = v.point_at(v.pointer);
    for (i, p) in handles {
        let at = egui::pos2(p.x / ppp, p.y / ppp);
        let hot = active.or(hover) == Some(i);
        let colour = if hot {
            egui::Color32::YELLOW
        } else {
            egui::Color32::from_rgb(255, 150, 40)
        };
        painter.circle_filled(at, if hot { 5.5 } else { 4.0 }, colour);
        painter.circle_stroke(at, 4.5, egui::Stroke::new(1.0, egui::Color32::BLACK));
        painter.text(
            at + egui::vec2(6.0, -6.0),
            egui::Align2::LEFT_BOTTOM,
            format!("{}", i + 1),
            egui::FontId::proportional(11.0),
            colour,
        );
    }
}

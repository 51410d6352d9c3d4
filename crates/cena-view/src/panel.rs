//! What egui draws: the inspector panel (Tab), the help overlay (F1) and
//! the reload-error banner. The UI edits the viewer directly where that is
//! plain data (toggles, lights, time) and returns [`UiAction`]s for what
//! needs the renderer (focusing, following).

use crate::keymap::{BINDINGS, CONTROLS};
use crate::{Extension, InstanceRef, Viewer};
use cena_scene::{LightKind, NodeId, Transform};
use egui::{Color32, RichText};
use glam::Vec3;

/// Requests from the panel that the app carries out after the UI pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum UiAction {
    /// Point the orbit camera at a group's models (the tree, "Focus").
    Focus(NodeId),
    /// Follow a model ("Follow").
    Follow(InstanceRef),
    /// Pick a model (its line in the tree).
    Select(InstanceRef),
    /// A group in the tree (edit mode selects it for editing).
    SelectGroup(NodeId),
    /// Back to the scene's camera ("Reset").
    ResetCamera,
    /// The next camera mode ("Next mode").
    CycleCamera,
}

/// Carries out what the panel asked for this frame, with the renderer
/// that knows the models' bounds.
pub fn apply<X: Extension>(
    v: &mut Viewer<X>,
    actions: impl IntoIterator<Item = UiAction>,
    renderer: &cena_render::SceneRenderer,
) {
    for a in actions {
        match a {
            UiAction::Focus(node) => v.focus_node(node, renderer),
            UiAction::Follow(r) => v.follow_instance(r, renderer),
            UiAction::Select(r) => {
                v.selected = Some(r);
                X::selected(v, r.node);
            }
            UiAction::SelectGroup(node) => X::selected(v, node),
            UiAction::ResetCamera => v.camera.reset(),
            UiAction::CycleCamera => v.act(crate::keymap::Action::CycleCamera, renderer),
        }
    }
}

/// Builds this frame's UI: the reload-error banner, the inspector (Tab),
/// what the extension paints and the help overlay (F1). `gpu` names the
/// adapter for the panel's Frame section.
pub fn build<X: Extension>(
    ui: &mut egui::Ui,
    v: &mut Viewer<X>,
    gpu: &str,
    actions: &mut Vec<UiAction>,
) {
    if let Some(err) = &v.error {
        egui::Panel::bottom("cena-error")
            .frame(
                egui::Frame::new()
                    .fill(Color32::from_rgb(90, 0, 0))
                    .inner_margin(8.0),
            )
            .show(ui, |ui| {
                ui.label(
                    RichText::new("Reload failed; showing the last good scene until it is fixed:")
                        .color(Color32::WHITE)
                        .strong(),
                );
                ui.label(RichText::new(err).color(Color32::WHITE).monospace());
            });
    }
    if v.show_panel {
        let width = ui.ctx().content_rect().width();
        // At most 60 % of a small window: the panel scrolls sideways rather
        // than widening over the scene (at 320 px it took 80 %).
        egui::Panel::left("cena-inspector")
            .resizable(true)
            .default_size(270.0_f32.min(width * 0.45).round())
            .max_size((width * 0.6).max(120.0).round())
            .show(ui, |ui| {
                egui::ScrollArea::both().show(ui, |ui| inspector(ui, v, gpu, actions));
            });
    }
    X::paint(ui.ctx(), v);
    if v.show_help {
        // No fade: a screenshot taken just after F1 caught the window half
        // transparent, unreadable over a bright sky.
        egui::Window::new("Keys and mouse (F1 closes)")
            .anchor(egui::Align2::CENTER_CENTER, [0.0, 0.0])
            .fade_in(false)
            .fade_out(false)
            .vscroll(true)
            .collapsible(false)
            .resizable(false)
            .show(ui.ctx(), help);
    }
}

/// The help overlay's key rows: every binding, two to a row (the first
/// half of the list down the left column, the rest down the right), so
/// the whole list fits a 512×512 course window.
pub fn help_rows() -> Vec<Vec<(&'static str, &'static str)>> {
    let half = BINDINGS.len().div_ceil(2);
    (0..half)
        .map(|row| {
            BINDINGS
                .iter()
                .skip(row)
                .step_by(half)
                .take(2)
                .map(|(_, _, key, what)| (*key, *what))
                .collect()
        })
        .collect()
}

/// Keys in two columns ([`help_rows`]), then the mouse and movement
/// controls.
fn help(ui: &mut egui::Ui) {
    egui::Grid::new("cena-help-keys")
        .striped(true)
        .spacing([10.0, 2.0])
        .show(ui, |ui| {
            for row in help_rows() {
                for (key, what) in row {
                    ui.label(RichText::new(key).monospace().strong());
                    ui.label(RichText::new(what).small());
                }
                ui.end_row();
            }
        });
    ui.separator();
    egui::Grid::new("cena-help-mouse")
        .spacing([10.0, 2.0])
        .show(ui, |ui| {
            for (input, what) in CONTROLS {
                ui.label(RichText::new(*input).monospace().strong());
                ui.label(RichText::new(*what).small());
                ui.end_row();
            }
        });
}

fn v3(v: Vec3) -> String {
    format!("{:.2} {:.2} {:.2}", v.x, v.y, v.z)
}

fn inspector<X: Extension>(
    ui: &mut egui::Ui,
    v: &mut Viewer<X>,
    gpu: &str,
    actions: &mut Vec<UiAction>,
) {
    let name = v
        .scene_path
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    ui.heading(name);
    X::panel(ui, v);
    egui::CollapsingHeader::new("Frame")
        .default_open(true)
        .show(ui, |ui| stats(ui, v, gpu));
    egui::CollapsingHeader::new("Camera")
        .default_open(true)
        .show(ui, |ui| {
            let view = v.camera.view();
            ui.label(format!("mode: {} (C cycles)", v.camera.mode().label()));
            ui.monospace(format!("eye    {}", v3(view.eye)));
            ui.monospace(format!("target {}", v3(view.target)));
            ui.horizontal(|ui| {
                if ui.button("Reset (H)").clicked() {
                    actions.push(UiAction::ResetCamera);
                }
                if ui.button("Next mode (C)").clicked() {
                    actions.push(UiAction::CycleCamera);
                }
            });
        });
    egui::CollapsingHeader::new("Time")
        .default_open(true)
        .show(ui, |ui| time(ui, v));
    egui::CollapsingHeader::new("Display")
        .default_open(false)
        .show(ui, |ui| {
            let o = &mut v.options;
            ui.checkbox(&mut o.wireframe, "wireframe (F)");
            ui.checkbox(&mut o.axes, "axes (X)");
            ui.checkbox(&mut o.curves, "paths (P)");
            ui.checkbox(&mut o.normals, "normals (N)");
            ui.checkbox(&mut o.bounds, "bounds (B)");
            ui.checkbox(&mut o.lighting, "lighting (L)");
            ui.checkbox(&mut o.tuning.culling, "frustum culling");
            ui.horizontal(|ui| {
                ui.label("look");
                let before = v.look;
                for look in cena_scene::Look::ALL {
                    ui.radio_value(&mut v.look, look, look.name());
                }
                if v.look != before {
                    v.options = v.options.with_look(v.look.rules(v.scene.dialect));
                }
            });
        });
    egui::CollapsingHeader::new("Picked")
        .default_open(true)
        .show(ui, |ui| match v.selected {
            Some(r) => {
                ui.label(v.describe(r));
                ui.horizontal(|ui| {
                    if ui.button("Focus").clicked() {
                        actions.push(UiAction::Focus(r.node));
                    }
                    if ui.button("Follow").clicked() {
                        actions.push(UiAction::Follow(r));
                    }
                });
            }
            None => {
                ui.label("click a model in the view");
            }
        });
    egui::CollapsingHeader::new(format!("Lights ({})", v.lights.len()))
        .default_open(true)
        .show(ui, |ui| lights(ui, v));
    egui::CollapsingHeader::new("Scene tree")
        .default_open(true)
        .show(ui, |ui| {
            let roots = v.scene.roots.clone();
            for (i, root) in roots.iter().enumerate() {
                tree(ui, v, *root, i + 1, actions);
            }
        });
    if !v.warnings.is_empty() {
        egui::CollapsingHeader::new(format!("Warnings ({})", v.warnings.len()))
            .default_open(false)
            .show(ui, |ui| {
                for w in &v.warnings {
                    ui.label(RichText::new(w).small());
                }
            });
    }
}

fn stats<X: Extension>(ui: &mut egui::Ui, v: &Viewer<X>, gpu: &str) {
    let s = &v.stats;
    let ms = |d: std::time::Duration| d.as_secs_f64() * 1000.0;
    let fps = if v.frame_time > 0.0 {
        1.0 / v.frame_time
    } else {
        0.0
    };
    egui::Grid::new("cena-stats").show(ui, |ui| {
        let mut row = |k: &str, val: String| {
            ui.label(k);
            ui.monospace(val);
            ui.end_row();
        };
        row("FPS", format!("{fps:.1}"));
        row("frame", format!("{:.2} ms", v.frame_time * 1000.0));
        row(
            "GPU",
            v.gpu_ms
                .map_or_else(|| "not measured".to_string(), |ms| format!("{ms:.2} ms")),
        );
        row(
            "CPU",
            format!(
                "{:.2} ms prepare, {:.2} ms encode",
                ms(s.cpu_prepare),
                ms(s.cpu_encode)
            ),
        );
        row(
            "draw calls",
            format!("{} (+{} overlay)", s.draw_calls, s.overlay_draw_calls),
        );
        row("triangles", format!("{}", s.triangles));
        row(
            "instances",
            format!("{} drawn, {} culled", s.instances_drawn, s.instances_culled),
        );
    });
    ui.add(egui::Label::new(RichText::new(format!("GPU: {gpu}")).small()).wrap());
}

fn time<X: Extension>(ui: &mut egui::Ui, v: &mut Viewer<X>) {
    let c = &mut v.clock;
    let longest = v
        .scene
        .nodes
        .iter()
        .flat_map(|n| &n.transforms)
        .filter_map(|t| match t {
            Transform::RotateTimed { period, .. } | Transform::CatmullRom { period, .. } => {
                Some(period.abs())
            }
            _ => None,
        })
        .fold(10.0f32, f32::max);
    let max = longest.max(c.time).min(1e6);
    ui.add(egui::Slider::new(&mut c.time, 0.0..=max).text("s"));
    ui.horizontal(|ui| {
        ui.checkbox(&mut c.paused, "paused (Space)");
        if ui.small_button("[").clicked() {
            c.step(-1);
        }
        if ui.small_button("]").clicked() {
            c.step(1);
        }
    });
    ui.add(
        egui::Slider::new(&mut c.speed, 1.0 / 64.0..=64.0)
            .logarithmic(true)
            .text("speed (+/-)"),
    );
}

fn lights<X: Extension>(ui: &mut egui::Ui, v: &mut Viewer<X>) {
    for (i, light) in v.lights.iter_mut().enumerate() {
        ui.push_id(i, |ui| {
            ui.horizontal(|ui| {
                let kind = match light.kind {
                    LightKind::Point { .. } => "point",
                    LightKind::Directional { .. } => "directional",
                    LightKind::Spot { .. } => "spot",
                };
                ui.checkbox(&mut light.enabled, format!("{} {kind}", i + 1));
                let mut rgb = light.diffuse.to_array();
                if ui.color_edit_button_rgb(&mut rgb).changed() {
                    light.diffuse = Vec3::from(rgb);
                    light.specular = Vec3::from(rgb);
                }
            });
            let drag3 = |ui: &mut egui::Ui, label: &str, p: &mut Vec3| {
                ui.horizontal(|ui| {
                    ui.label(label);
                    for c in [&mut p.x, &mut p.y, &mut p.z] {
                        ui.add(egui::DragValue::new(c).speed(0.1));
                    }
                });
            };
            match &mut light.kind {
                LightKind::Point { position } => drag3(ui, "pos", position),
                LightKind::Directional { direction } => drag3(ui, "dir", direction),
                LightKind::Spot {
                    position,
                    direction,
                    cutoff_deg,
                    ..
                } => {
                    drag3(ui, "pos", position);
                    drag3(ui, "dir", direction);
                    ui.add(egui::Slider::new(cutoff_deg, 0.0..=90.0).text("cutoff°"));
                }
            }
        });
    }
}

fn tree<X: Extension>(
    ui: &mut egui::Ui,
    v: &Viewer<X>,
    id: NodeId,
    index: usize,
    actions: &mut Vec<UiAction>,
) {
    let Some(node) = v.scene.nodes.get(id.0 as usize) else {
        return;
    };
    let label = match &node.name {
        Some(n) if !n.is_empty() => n.to_string(),
        _ => format!("group {index}"),
    };
    let selected = v.selected.is_some_and(|s| s.node == id) || X::highlighted(v) == Some(id);
    let text = if selected {
        RichText::new(label).strong().color(Color32::YELLOW)
    } else {
        RichText::new(label)
    };
    let header = egui::CollapsingHeader::new(text)
        .id_salt(("node", id.0))
        .default_open(node.children.len() <= 4 && node.models.len() <= 4)
        .show(ui, |ui| {
            for t in &node.transforms {
                ui.label(
                    RichText::new(crate::text::transform_text(t, false))
                        .small()
                        .monospace(),
                );
            }
            for (k, m) in node.models.iter().enumerate() {
                let file = v
                    .scene
                    .meshes
                    .get(m.mesh.0 as usize)
                    .map_or("?", |f| f.written.as_str());
                let r = InstanceRef {
                    node: id,
                    model: k as u32,
                };
                let resp = ui.selectable_label(v.selected == Some(r), format!("model {file}"));
                if resp.clicked() {
                    actions.push(UiAction::Select(r));
                    actions.push(UiAction::Focus(id));
                }
                let mat = &m.material;
                ui.label(
                    RichText::new(format!(
                        "diffuse {} ambient {} specular {} emissive {} shininess {:.0}",
                        v3(mat.diffuse),
                        v3(mat.ambient),
                        v3(mat.specular),
                        v3(mat.emissive),
                        mat.shininess
                    ))
                    .small(),
                );
            }
            for (i, child) in node.children.iter().enumerate() {
                tree(ui, v, *child, i + 1, actions);
            }
        });
    if header.header_response.clicked() {
        actions.push(UiAction::SelectGroup(id));
        actions.push(UiAction::Focus(id));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_help_lists_every_key_once_and_the_mouse() {
        let shown: Vec<(&str, &str)> = help_rows().into_iter().flatten().collect();
        let bound: Vec<(&str, &str)> = BINDINGS.iter().map(|(_, _, k, w)| (*k, *w)).collect();
        assert_eq!(shown.len(), bound.len());
        for b in &bound {
            assert!(shown.contains(b), "{b:?} is not in the help");
        }
        assert!(help_rows().iter().all(|row| row.len() <= 2));
        assert!(CONTROLS.iter().any(|(input, _)| input.contains("drag")));
    }
}

//! Edit mode's section of the inspector panel: save and history, the
//! conflict prompt, the selected group's transforms as numbers, its
//! models' materials and textures, adding, duplicating and deleting
//! groups and models, lights, and the camera. Every field makes an edit
//! through the viewer's document (`edit.rs`); nothing changes the scene
//! directly.

use super::Viewer;
use super::edit::EditMode as _;
use super::edit::{Resolve, Tool};
use super::edit_props::{self as props, LightField, MaterialField};
use cena_edit::{Document, Edit, StaticTransform, escape_attr};
use cena_scene::LightKind;
use egui::{Color32, RichText};
use glam::Vec3;

/// The panel's text fields, kept between frames.
#[derive(Debug, Default)]
pub struct Forms {
    pub texture: String,
    pub model_file: String,
    pub primitive: String,
    pub params: String,
    pub group_name: String,
}

const PRIMITIVES: [&str; 6] = ["sphere", "box", "cone", "plane", "cylinder", "torus"];

fn drag3(ui: &mut egui::Ui, label: &str, v: &mut Vec3, speed: f64) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label(label);
        for c in [&mut v.x, &mut v.y, &mut v.z] {
            changed |= ui.add(egui::DragValue::new(c).speed(speed)).changed();
        }
    });
    changed
}

/// Builds the edit section (only while edit mode is on).
pub fn section(ui: &mut egui::Ui, v: &mut Viewer) {
    egui::CollapsingHeader::new(RichText::new("Edit").strong())
        .default_open(true)
        .show(ui, |ui| {
            file_row(ui, v);
            if v.edit.conflict.is_some() {
                conflict(ui, v);
            }
            if let Some(m) = &v.edit.message {
                ui.label(RichText::new(m).color(Color32::LIGHT_RED).small());
            }
            ui.horizontal(|ui| {
                ui.label("gizmo (T)");
                for t in [Tool::Move, Tool::Rotate, Tool::Scale] {
                    ui.radio_value(&mut v.edit.tool, t, t.label());
                }
            });
            if ui.button("Set the scene's camera from this view").clicked() {
                let view = v.camera.view();
                if let Some(doc) = &v.edit.doc {
                    let edits = props::camera_edits(doc, view.eye, view.target, view.up);
                    v.edit_apply(edits, None);
                }
            }
            selected(ui, v);
            egui::CollapsingHeader::new("Lights (saved)")
                .default_open(false)
                .show(ui, |ui| lights(ui, v));
        });
}

fn file_row(ui: &mut egui::Ui, v: &mut Viewer) {
    let star = if v.unsaved() { " * unsaved" } else { "" };
    ui.label(format!("{}{star}", v.scene_path.display()));
    ui.horizontal(|ui| {
        if ui.button("Save (Ctrl+S)").clicked() {
            v.edit_save();
        }
        let can = |f: fn(&Document) -> bool| v.edit.doc.as_ref().is_some_and(f);
        let (undo, redo) = (can(Document::can_undo), can(Document::can_redo));
        if ui.add_enabled(undo, egui::Button::new("Undo")).clicked() {
            v.edit_undo();
        }
        if ui.add_enabled(redo, egui::Button::new("Redo")).clicked() {
            v.edit_redo();
        }
    });
    ui.horizontal(|ui| {
        ui.add(egui::TextEdit::singleline(&mut v.edit.save_as).hint_text("save as: path.xml"));
        if ui.button("Save as").clicked() && !v.edit.save_as.trim().is_empty() {
            let path = v.scene_path.parent().unwrap_or(std::path::Path::new("."));
            let path = path.join(v.edit.save_as.trim());
            v.edit_save_as(&path);
        }
    });
}

fn conflict(ui: &mut egui::Ui, v: &mut Viewer) {
    egui::Frame::new()
        .fill(Color32::from_rgb(90, 60, 0))
        .inner_margin(6.0)
        .show(ui, |ui| {
            ui.label(
                RichText::new("The file changed on disk while you have unsaved edits.")
                    .color(Color32::WHITE),
            );
            ui.horizontal(|ui| {
                if ui.button("Keep mine").clicked() {
                    v.resolve_conflict(Resolve::KeepMine);
                }
                if ui.button("Take theirs").clicked() {
                    v.resolve_conflict(Resolve::TakeTheirs);
                }
                if ui.button("Save as…").clicked() && !v.edit.save_as.trim().is_empty() {
                    let dir = v.scene_path.parent().unwrap_or(std::path::Path::new("."));
                    let path = dir.join(v.edit.save_as.trim());
                    v.resolve_conflict(Resolve::SaveAs(path));
                }
            });
        });
}

fn selected(ui: &mut egui::Ui, v: &mut Viewer) {
    let Some(node) = v.edit_node() else {
        ui.label("click a model, or a group in the tree, to select its group");
        groups_row(ui, v);
        return;
    };
    ui.label(
        RichText::new(super::picking::node_path(&v.scene, node))
            .color(Color32::YELLOW)
            .strong(),
    );
    let key = |f: &str| Some(format!("field {} {f}", node.0));
    let (mut t, (mut angle, mut axis), mut s) = v.static_transforms(node);
    if drag3(ui, "translate", &mut t, 0.05) {
        v.edit_transform(StaticTransform::Translate(t), key("t"));
    }
    let mut rot = false;
    ui.horizontal(|ui| {
        ui.label("rotate °");
        rot |= ui
            .add(egui::DragValue::new(&mut angle).speed(0.5))
            .changed();
        ui.label("axis");
        for c in [&mut axis.x, &mut axis.y, &mut axis.z] {
            rot |= ui.add(egui::DragValue::new(c).speed(0.01)).changed();
        }
    });
    if rot {
        let transform = StaticTransform::Rotate {
            angle_deg: angle,
            axis,
        };
        v.edit_transform(transform, key("r"));
    }
    if drag3(ui, "scale", &mut s, 0.01) {
        v.edit_transform(StaticTransform::Scale(s), key("s"));
    }
    super::edit_points::fields(ui, v);
    if let Some(parent) = v.scene.nodes[node.0 as usize].parent
        && ui.small_button("select the parent group").clicked()
    {
        v.select_group(parent);
    }
    groups_row(ui, v);
    models(ui, v, node);
}

fn groups_row(ui: &mut egui::Ui, v: &mut Viewer) {
    let sel = v.edit.selected.clone();
    ui.horizontal(|ui| {
        ui.add(
            egui::TextEdit::singleline(&mut v.edit.forms.group_name)
                .desired_width(80.0)
                .hint_text("name"),
        );
        if ui.button("Add group").clicked() {
            let name = v.edit.forms.group_name.trim();
            let edit = Edit::InsertGroup {
                parent: sel.clone().unwrap_or(Document::root(0)),
                index: usize::MAX,
                name: (!name.is_empty()).then(|| name.to_string()),
            };
            v.edit_apply(vec![edit], None);
        }
        if let Some(at) = &sel {
            if ui.button("Duplicate").clicked() {
                v.edit_apply(vec![Edit::Duplicate { at: at.clone() }], None);
            }
            if ui.button("Delete").clicked()
                && v.edit_apply(vec![Edit::Delete { at: at.clone() }], None)
            {
                v.edit.selected = None;
            }
        }
    });
}

fn models(ui: &mut egui::Ui, v: &mut Viewer, node: cena_scene::NodeId) {
    let (Some(doc), Some(group)) = (&v.edit.doc, v.edit.selected.clone()) else {
        return;
    };
    let elems = props::models(doc, &group);
    let mats: Vec<_> = v.scene.nodes[node.0 as usize]
        .models
        .iter()
        .map(|m| *m.material)
        .collect();
    for (k, (at, m)) in elems.iter().zip(mats).enumerate() {
        ui.push_id(("model", k), |ui| {
            ui.label(format!("model {}", k + 1));
            let mut field = None;
            ui.horizontal(|ui| {
                for (name, c, f) in [
                    (
                        "diffuse",
                        m.diffuse,
                        MaterialField::Diffuse as fn(Vec3) -> MaterialField,
                    ),
                    ("ambient", m.ambient, MaterialField::Ambient),
                    ("specular", m.specular, MaterialField::Specular),
                    ("emissive", m.emissive, MaterialField::Emissive),
                ] {
                    let mut rgb = c.to_array();
                    if ui
                        .color_edit_button_rgb(&mut rgb)
                        .on_hover_text(name)
                        .changed()
                    {
                        field = Some((f(Vec3::from(rgb)), name));
                    }
                }
                let mut shine = m.shininess;
                if ui
                    .add(egui::DragValue::new(&mut shine).range(0.0..=128.0))
                    .changed()
                {
                    field = Some((MaterialField::Shininess(shine), "shine"));
                }
            });
            if let Some((f, name)) = field
                && let Some(doc) = &v.edit.doc
            {
                let edits = props::material_edits(doc, at, f);
                v.edit_apply(edits, Some(format!("material {k} {name} {}", node.0)));
            }
            ui.horizontal(|ui| {
                ui.add(
                    egui::TextEdit::singleline(&mut v.edit.forms.texture)
                        .desired_width(120.0)
                        .hint_text("texture file"),
                );
                if ui.button("Set texture").clicked()
                    && let Some(doc) = &v.edit.doc
                {
                    let edits = props::texture_edits(doc, at, v.edit.forms.texture.trim());
                    v.edit_apply(edits, None);
                }
            });
        });
    }
    add_model(ui, v);
}

fn add_model(ui: &mut egui::Ui, v: &mut Viewer) {
    ui.horizontal(|ui| {
        ui.add(
            egui::TextEdit::singleline(&mut v.edit.forms.model_file)
                .desired_width(120.0)
                .hint_text("model file"),
        );
        if ui.button("Add model").clicked() {
            let file = v.edit.forms.model_file.trim().to_string();
            add_model_file(v, &file);
        }
    });
    ui.horizontal(|ui| {
        let f = &mut v.edit.forms;
        if f.primitive.is_empty() {
            f.primitive = PRIMITIVES[0].into();
        }
        egui::ComboBox::from_id_salt("cena-primitive")
            .selected_text(f.primitive.clone())
            .show_ui(ui, |ui| {
                for p in PRIMITIVES {
                    ui.selectable_value(&mut f.primitive, p.to_string(), p);
                }
            });
        ui.add(
            egui::TextEdit::singleline(&mut f.params)
                .desired_width(90.0)
                .hint_text("1 16 16"),
        );
        if ui.button("Generate").clicked() {
            let (prim, params) = (f.primitive.clone(), f.params.clone());
            generate_model(v, &prim, &params);
        }
    });
}

/// Adds `<model file="…"/>` to the selected group (its `<models>` made
/// when missing).
pub fn add_model_file(v: &mut Viewer, file: &str) -> bool {
    let (Some(doc), Some(group)) = (&v.edit.doc, v.edit.selected.clone()) else {
        return false;
    };
    if file.is_empty() {
        return false;
    }
    let model = format!("<model file=\"{}\"/>", escape_attr(file));
    let edit = match doc.child(&group, "models") {
        Some(models) => Edit::InsertElement {
            parent: models,
            index: usize::MAX,
            markup: model,
        },
        None => Edit::InsertElement {
            parent: group,
            index: usize::MAX,
            markup: format!("<models>{model}</models>"),
        },
    };
    v.edit_apply(vec![edit], None)
}

/// Writes the primitive next to the scene with the generator
/// (`sphere_1_16_16.3d`), then adds it to the selected group.
pub fn generate_model(v: &mut Viewer, primitive: &str, params: &str) -> bool {
    let mut words: Vec<String> = vec![primitive.to_string()];
    words.extend(params.split_whitespace().map(str::to_string));
    let name = format!("{}.3d", words.join("_"));
    let dir = v.scene_path.parent().unwrap_or(std::path::Path::new("."));
    let mut args = words.clone();
    args.push(dir.join(&name).display().to_string());
    match crate::generate::generate_from_args(&args, false) {
        Ok(path) => {
            println!("generated: {}", path.display());
            add_model_file(v, &name)
        }
        Err(e) => {
            v.edit.message = Some(format!("generator {}: {e:#}", words.join(" ")));
            false
        }
    }
}

fn lights(ui: &mut egui::Ui, v: &mut Viewer) {
    let Some(doc) = &v.edit.doc else { return };
    let elems = props::lights(doc);
    if elems.len() != v.scene.lights.len() {
        ui.label("these lights cannot be edited here (some are not in the scene file)");
        return;
    }
    let lights = v.scene.lights.clone();
    for (i, (at, l)) in elems.iter().zip(lights).enumerate() {
        let mut field = None;
        ui.push_id(("light", i), |ui| {
            ui.label(format!("light {}", i + 1));
            let (pos, dir, cutoff) = match l.kind {
                LightKind::Point { position } => (Some(position), None, None),
                LightKind::Directional { direction } => (None, Some(direction), None),
                LightKind::Spot {
                    position,
                    direction,
                    cutoff_deg,
                    ..
                } => (Some(position), Some(direction), Some(cutoff_deg)),
            };
            if let Some(mut p) = pos
                && drag3(ui, "pos", &mut p, 0.1)
            {
                field = Some(LightField::Position(p));
            }
            if let Some(mut d) = dir
                && drag3(ui, "dir", &mut d, 0.02)
            {
                field = Some(LightField::Direction(d));
            }
            if let Some(mut c) = cutoff
                && ui
                    .add(egui::Slider::new(&mut c, 0.0..=90.0).text("cutoff°"))
                    .changed()
            {
                field = Some(LightField::Cutoff(c));
            }
            ui.horizontal(|ui| {
                for (name, c, f) in [
                    (
                        "diffuse",
                        l.diffuse,
                        LightField::Diffuse as fn(Vec3) -> LightField,
                    ),
                    ("ambient", l.ambient, LightField::Ambient),
                    ("specular", l.specular, LightField::Specular),
                ] {
                    let mut rgb = c.to_array();
                    if ui
                        .color_edit_button_rgb(&mut rgb)
                        .on_hover_text(name)
                        .changed()
                    {
                        field = Some(f(Vec3::from(rgb)));
                    }
                }
            });
            let mut a = Vec3::from(l.attenuation);
            if drag3(ui, "atten.", &mut a, 0.005) {
                field = Some(LightField::Attenuation(a.max(Vec3::ZERO).to_array()));
            }
        });
        if let Some(f) = field {
            let edits = props::light_edits(doc, at, &l.kind, f);
            let kind = std::mem::discriminant(&f);
            v.edit_apply(edits, Some(format!("light {i} {kind:?}")));
            return;
        }
    }
}

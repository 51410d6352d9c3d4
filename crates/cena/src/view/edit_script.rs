//! Carrying out an input script's edit commands (`input_script::edit_cmds`)
//! through the same viewer methods as the panel and the keys.

use super::app::Running;
use super::edit::EditMode as _;
use super::edit::Resolve;
use super::edit_points::PointOps as _;
use super::edit_props::{self as props, LightField};
use super::input_script::{EditCommand as C, GroupName, LightValue};
use anyhow::bail;
use cena_edit::{Document, Edit, StaticTransform};
use cena_scene::NodeId;

pub(super) fn run(r: &mut Running, c: &C) -> anyhow::Result<()> {
    // Scripted edits see the result of the ones before them.
    r.sync_edits();
    let v = &mut r.core.viewer;
    if v.edit.doc.is_none() && !matches!(c, C::Select(_)) {
        // Like the panel, any edit reads the document first.
        v.edit_apply(Vec::new(), None);
    }
    let ok = match c {
        C::Select(name) => {
            if !v.edit.on {
                v.toggle_edit_mode();
            }
            let node = match name {
                GroupName::Number(n) => (*n <= v.scene.nodes.len()).then(|| NodeId(*n as u32 - 1)),
                GroupName::Path(p) => (0..v.scene.nodes.len())
                    .map(|i| NodeId(i as u32))
                    .find(|&id| super::picking::node_path(&v.scene, id) == *p),
            };
            let Some(node) = node else {
                bail!(
                    "select: no group {name:?} (paths are as the panel shows them, `Sun / group 1`)"
                );
            };
            v.select_group(node);
            v.edit.selected.is_some()
        }
        C::Translate(t) => v.edit_transform(StaticTransform::Translate(*t), None),
        C::Rotate(a, axis) => v.edit_transform(
            StaticTransform::Rotate {
                angle_deg: *a,
                axis: *axis,
            },
            None,
        ),
        C::Scale(s) => v.edit_transform(StaticTransform::Scale(*s), None),
        C::Name(n) => match v.edit.selected.clone() {
            Some(at) => v.edit_apply(
                vec![Edit::SetAttr {
                    at,
                    name: "name".into(),
                    value: n.clone(),
                }],
                None,
            ),
            None => bail!("set name: nothing selected"),
        },
        C::Point(n, p) => v.edit_point(n.wrapping_sub(1), *p, None),
        C::Light(n, value) => {
            let Some(doc) = &v.edit.doc else {
                bail!("set light: the document did not load");
            };
            let elems = props::lights(doc);
            let (Some(at), Some(light)) = (
                elems.get(n.wrapping_sub(1)),
                v.scene.lights.get(n.wrapping_sub(1)),
            ) else {
                bail!("set light {n}: the scene file has {} lights", elems.len());
            };
            let f = match *value {
                LightValue::Position(p) => LightField::Position(p),
                LightValue::Direction(d) => LightField::Direction(d),
                LightValue::Diffuse(c) => LightField::Diffuse(c),
                LightValue::Ambient(c) => LightField::Ambient(c),
                LightValue::Specular(c) => LightField::Specular(c),
                LightValue::Attenuation(a) => LightField::Attenuation(a.to_array()),
                LightValue::Cutoff(c) => LightField::Cutoff(c),
            };
            let edits = props::light_edits(doc, at, &light.kind, f);
            v.edit_apply(edits, None)
        }
        C::Camera => {
            let view = v.camera.view();
            let Some(doc) = &v.edit.doc else {
                bail!("set camera: the document did not load");
            };
            let edits = props::camera_edits(doc, view.eye, view.target, view.up);
            v.edit_apply(edits, None)
        }
        C::Undo => v.edit_undo(),
        C::Redo => v.edit_redo(),
        C::Save(None) => v.edit_save() || v.edit.conflict.is_some(),
        C::Save(Some(path)) => v.edit_save_as(path),
        C::KeepMine => v.resolve_conflict(Resolve::KeepMine),
        C::TakeTheirs => v.resolve_conflict(Resolve::TakeTheirs),
        C::SaveAsTheirs(path) => v.resolve_conflict(Resolve::SaveAs(path.clone())),
        C::AddGroup(name) => {
            let parent = v.edit.selected.clone().unwrap_or(Document::root(0));
            let edit = Edit::InsertGroup {
                parent,
                index: usize::MAX,
                name: name.clone(),
            };
            v.edit_apply(vec![edit], None)
        }
        C::Duplicate | C::Delete => {
            let Some(at) = v.edit.selected.clone() else {
                bail!("duplicate/delete: nothing selected");
            };
            let delete = matches!(c, C::Delete);
            let edit = if delete {
                Edit::Delete { at }
            } else {
                Edit::Duplicate { at }
            };
            let ok = v.edit_apply(vec![edit], None);
            if ok && delete {
                v.edit.selected = None;
            }
            ok
        }
        C::AddModel(file) => super::edit_panel::add_model_file(v, file),
        C::Generate(prim, params) => super::edit_panel::generate_model(v, prim, params),
    };
    if !ok {
        let why = v
            .edit
            .message
            .clone()
            .unwrap_or_else(|| "it did not apply".into());
        bail!("{c:?}: {why}");
    }
    r.sync_edits();
    Ok(())
}

impl Running {
    /// Shows the edited document, follows a "save as" with the watcher,
    /// and keeps the title's unsaved mark current.
    pub(super) fn sync_edits(&mut self) {
        self.core.viewer.sync_edits(&self.gpu, &mut self.renderer);
        if std::mem::take(&mut self.core.viewer.rewatch)
            && let Some(w) = self.watcher.as_mut()
        {
            w.set_files(super::hot_reload::watch_list(
                &self.core.viewer.scene,
                &self.core.viewer.scene_path,
            ));
        }
        let title = self.core.viewer.title();
        if title != self.title {
            self.window.set_title(&title);
            self.title = title;
        }
    }
}

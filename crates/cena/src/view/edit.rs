//! The viewer's edit mode (`G`, or the panel's checkbox): the state of an
//! editing session and the operations every edit path shares — the gizmo
//! ([`super::edit_gizmo`]), the panel's fields ([`super::edit_panel`]) and
//! scripted edits. Edits never touch the `Scene` directly: they go through
//! a [`cena_edit::Document`] (so a save changes only the edited bytes), and
//! the scene on screen is then read again from the document's text, once a
//! frame, so what is shown is exactly what a save would write.

use super::Viewer;
use super::edit_gizmo::GizmoOps as _;
use super::keymap::{Action, Key};
use cena_edit::{Document, Edit, ElemRef, StaticTransform};
use cena_render::{Gpu, SceneRenderer};
use cena_scene::source::{Disk, Memory, Overlay};
use cena_scene::{LoadOptions, NodeId, Transform};
use glam::Vec3;
use std::path::{Path, PathBuf};

/// What the gizmo's handles do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Tool {
    #[default]
    Move,
    Rotate,
    Scale,
}

impl Tool {
    pub fn next(self) -> Tool {
        match self {
            Tool::Move => Tool::Rotate,
            Tool::Rotate => Tool::Scale,
            Tool::Scale => Tool::Move,
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Tool::Move => "move",
            Tool::Rotate => "rotate",
            Tool::Scale => "scale",
        }
    }
}

/// The answer to "the file changed on disk while you have unsaved edits".
#[derive(Debug, Clone, PartialEq)]
pub enum Resolve {
    /// Save over the file on disk.
    KeepMine,
    /// Read the file from disk, dropping the edits and their history.
    TakeTheirs,
    /// Write the edits to another file; the one on disk stays theirs.
    SaveAs(PathBuf),
}

/// One editing session. The document is read when edit mode is first
/// switched on and kept when it is switched off (unsaved edits stay).
#[derive(Debug, Default)]
pub struct Editor {
    pub on: bool,
    pub doc: Option<Document>,
    /// The selected `<group>`: kept as an element, not a node, so it
    /// survives reloads (a node id is only a position in one `Scene`).
    pub selected: Option<ElemRef>,
    pub tool: Tool,
    /// The document changed since the scene on screen was read from it.
    pub stale: bool,
    /// The last error or note, for the panel.
    pub message: Option<String>,
    /// Files changed on disk under unsaved edits: the prompt is showing.
    pub conflict: Option<Vec<PathBuf>>,
    /// The panel's "save as" path.
    pub save_as: String,
    /// The gesture the last edit belonged to (a drag, a dragged field):
    /// the next edit of the same gesture replaces it in the history.
    gesture: Option<String>,
    pub drag: Option<super::edit_gizmo::Drag>,
    /// A curve control point being dragged.
    pub point_drag: Option<super::edit_points::PointDrag>,
    /// Numbers each gizmo drag, so each is its own gesture.
    pub serial: u64,
    pub forms: super::edit_panel::Forms,
}

/// Edit mode on the viewer: the document, the selection, history and saving.
pub(super) trait EditMode {
    /// `G`: edit mode on or off. Switching it on reads the document.
    fn toggle_edit_mode(&mut self);
    fn load_document(&mut self);
    fn edit_error(&mut self, e: String);
    /// The node of the selected group in the scene on screen.
    fn edit_node(&self) -> Option<NodeId>;
    /// Selects a node's `<group>` for editing (a click, the tree, a script).
    fn select_group(&mut self, node: NodeId);
    /// Applies edits as one undo step; with a `gesture` equal to the last
    /// edit's, they replace that step instead (one drag, one undo).
    fn edit_apply(&mut self, edits: Vec<Edit>, gesture: Option<String>) -> bool;
    /// Sets one static transform of the selected group.
    fn edit_transform(&mut self, t: StaticTransform, gesture: Option<String>) -> bool;
    fn edit_undo(&mut self) -> bool;
    fn edit_redo(&mut self) -> bool;
    fn history(&mut self, undo: bool) -> bool;
    /// Ctrl+S: writes the changed files, unless one changed on disk since
    /// it was read (then the prompt asks first).
    fn edit_save(&mut self) -> bool;
    /// "Save as": the document (and the viewer, and its hot reload) moves
    /// to the new file.
    fn edit_save_as(&mut self, path: &Path) -> bool;
    fn raise_conflict(&mut self, paths: Vec<PathBuf>);
    /// The prompt's answer.
    fn resolve_conflict(&mut self, answer: Resolve) -> bool;
    /// Before a hot reload: whether it should go ahead. A reload after our
    /// own save finds the disk equal to the document and goes ahead (it
    /// changes nothing, so it cannot loop; the selection is an element and
    /// stays). Someone else's change with no unsaved edits is taken (the
    /// document is read again); under unsaved edits it raises the prompt
    /// and the scene stays as edited.
    fn edit_before_reload(&mut self) -> bool;
    /// Ctrl+Z, Ctrl+Shift+Z (or Ctrl+Y), Ctrl+S; true when the key was one.
    fn edit_shortcut(&mut self, key: Key, ctrl: bool, shift: bool) -> bool;
    /// Whether there are unsaved edits (the title's `*`).
    fn unsaved(&self) -> bool;
    /// The window title: the file, `*` for unsaved edits, the mode.
    fn title(&self) -> String;
    /// Once a frame: reads the scene again from the edited document, so
    /// the window shows the edits. An edit the loader rejects keeps the
    /// last scene and says why.
    fn sync_edits(&mut self, gpu: &Gpu, renderer: &mut SceneRenderer);
    /// The first static translate, rotate and scale of a node (identity
    /// where it has none): what the fields and the gizmo start from.
    fn static_transforms(&self, node: NodeId) -> (Vec3, (f32, Vec3), Vec3);
}

impl EditMode for Viewer {
    /// `G`: edit mode on or off. Switching it on reads the document.
    fn toggle_edit_mode(&mut self) {
        self.edit.on = !self.edit.on;
        if self.edit.on && self.edit.doc.is_none() {
            self.load_document();
        }
        if self.edit.on
            && self.edit.selected.is_none()
            && let Some(r) = self.selected
        {
            self.select_group(r.node);
        }
        println!("edit mode: {}", if self.edit.on { "on" } else { "off" });
    }

    fn load_document(&mut self) {
        match Document::load(&self.scene_path) {
            Ok(doc) => {
                self.edit.doc = Some(doc);
                self.edit.message = None;
            }
            Err(e) => self.edit_error(e.to_string()),
        }
    }

    fn edit_error(&mut self, e: String) {
        eprintln!("edit: {e}");
        self.edit.message = Some(e);
    }

    /// The node of the selected group in the scene on screen.
    fn edit_node(&self) -> Option<NodeId> {
        let doc = self.edit.doc.as_ref()?;
        let sel = self.edit.selected.as_ref()?;
        let i = doc.groups().iter().position(|g| g == sel)?;
        (i < self.scene.nodes.len()).then_some(NodeId(i as u32))
    }

    /// Selects a node's `<group>` for editing (a click, the tree, a script).
    fn select_group(&mut self, node: NodeId) {
        let Some(doc) = &self.edit.doc else { return };
        self.edit.selected = doc.groups().get(node.0 as usize).cloned();
        self.edit.gesture = None;
        if self.edit.selected.is_some() {
            println!("selected: {}", super::picking::node_path(&self.scene, node));
        }
    }

    /// Applies edits as one undo step; with a `gesture` equal to the last
    /// edit's, they replace that step instead (one drag, one undo).
    fn edit_apply(&mut self, edits: Vec<Edit>, gesture: Option<String>) -> bool {
        if self.edit.doc.is_none() {
            self.load_document();
        }
        let Some(doc) = self.edit.doc.as_mut() else {
            return false;
        };
        let amend = gesture.is_some() && gesture == self.edit.gesture;
        // A gesture back where it began has no edits: its step is gone (an
        // empty amend drops it), so its next edit must start a new one.
        let gesture = if edits.is_empty() { None } else { gesture };
        let result = if amend {
            doc.amend_all(edits)
        } else {
            doc.apply_all(edits)
        };
        match result {
            Ok(()) => {
                self.edit.gesture = gesture;
                self.edit.stale = true;
                self.edit.message = None;
                true
            }
            Err(e) => {
                self.edit_error(e.to_string());
                false
            }
        }
    }

    /// Sets one static transform of the selected group.
    fn edit_transform(&mut self, t: StaticTransform, gesture: Option<String>) -> bool {
        let Some(group) = self.edit.selected.clone() else {
            self.edit_error("nothing selected (click a model or a group in the tree)".into());
            return false;
        };
        self.edit_apply(
            vec![Edit::SetTransform {
                group,
                transform: t,
            }],
            gesture,
        )
    }

    fn edit_undo(&mut self) -> bool {
        self.history(true)
    }

    fn edit_redo(&mut self) -> bool {
        self.history(false)
    }

    fn history(&mut self, undo: bool) -> bool {
        let Some(doc) = self.edit.doc.as_mut() else {
            return false;
        };
        self.edit.gesture = None;
        let r = if undo { doc.undo() } else { doc.redo() };
        match r {
            Ok(()) => {
                self.edit.stale = true;
                println!("{}", if undo { "undone" } else { "redone" });
                true
            }
            Err(e) => {
                self.edit_error(e.to_string());
                false
            }
        }
    }

    /// Ctrl+S: writes the changed files, unless one changed on disk since
    /// it was read (then the prompt asks first).
    fn edit_save(&mut self) -> bool {
        let Some(doc) = self.edit.doc.as_mut() else {
            return false;
        };
        let theirs = doc.changed_on_disk();
        if !theirs.is_empty() && doc.is_changed() {
            let paths = theirs
                .iter()
                .map(|&i| doc.files()[i].path().to_path_buf())
                .collect();
            self.raise_conflict(paths);
            return false;
        }
        self.edit.gesture = None;
        match doc.save() {
            Ok(written) => {
                for p in &written {
                    println!("saved: {}", p.display());
                }
                if written.is_empty() {
                    println!("saved: nothing changed");
                }
                true
            }
            Err(e) => {
                self.edit_error(e.to_string());
                false
            }
        }
    }

    /// "Save as": the document (and the viewer, and its hot reload) moves
    /// to the new file.
    fn edit_save_as(&mut self, path: &Path) -> bool {
        let Some(doc) = self.edit.doc.as_mut() else {
            return false;
        };
        self.edit.gesture = None;
        match doc.save_as(path) {
            Ok(written) => {
                for p in &written {
                    println!("saved: {}", p.display());
                }
                self.scene_path = path.to_path_buf();
                self.edit.conflict = None;
                // Read again from the new place, so includes resolve there.
                self.edit.stale = true;
                self.rewatch = true;
                true
            }
            Err(e) => {
                self.edit_error(e.to_string());
                false
            }
        }
    }

    fn raise_conflict(&mut self, paths: Vec<PathBuf>) {
        let names: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
        println!(
            "conflict: {} changed on disk while edits are unsaved (keep mine, take theirs, or save as)",
            names.join(", ")
        );
        self.edit.conflict = Some(paths);
    }

    /// The prompt's answer.
    fn resolve_conflict(&mut self, answer: Resolve) -> bool {
        self.edit.conflict = None;
        match answer {
            Resolve::KeepMine => {
                let Some(doc) = self.edit.doc.as_mut() else {
                    return false;
                };
                match doc.save() {
                    Ok(written) => {
                        for p in &written {
                            println!("saved: {} (kept mine)", p.display());
                        }
                        true
                    }
                    Err(e) => {
                        self.edit_error(e.to_string());
                        false
                    }
                }
            }
            Resolve::TakeTheirs => {
                self.load_document();
                self.edit.gesture = None;
                self.edit.stale = true;
                println!("took theirs: edits dropped");
                true
            }
            Resolve::SaveAs(path) => self.edit_save_as(&path),
        }
    }

    /// Before a hot reload: whether it should go ahead. A reload after our
    /// own save finds the disk equal to the document and goes ahead (it
    /// changes nothing, so it cannot loop; the selection is an element and
    /// stays). Someone else's change with no unsaved edits is taken (the
    /// document is read again); under unsaved edits it raises the prompt
    /// and the scene stays as edited.
    fn edit_before_reload(&mut self) -> bool {
        let Some(doc) = &self.edit.doc else {
            return true;
        };
        let theirs = doc.changed_on_disk();
        if theirs.is_empty() {
            return true;
        }
        if !doc.is_changed() {
            self.load_document();
            self.edit.gesture = None;
            return true;
        }
        let paths = theirs
            .iter()
            .map(|&i| doc.files()[i].path().to_path_buf())
            .collect();
        self.raise_conflict(paths);
        self.reloads += 1;
        false
    }

    /// Ctrl+Z, Ctrl+Shift+Z (or Ctrl+Y), Ctrl+S; true when the key was one.
    fn edit_shortcut(&mut self, key: Key, ctrl: bool, shift: bool) -> bool {
        if !ctrl {
            return false;
        }
        match key {
            Key::Letter('Z') if shift => self.edit_redo(),
            Key::Letter('Z') => self.edit_undo(),
            Key::Letter('Y') => self.edit_redo(),
            Key::Letter('S') => self.edit_save(),
            _ => return false,
        };
        true
    }

    /// Whether there are unsaved edits (the title's `*`).
    fn unsaved(&self) -> bool {
        self.edit.doc.as_ref().is_some_and(Document::is_changed)
    }

    /// The window title: the file, `*` for unsaved edits, the mode.
    fn title(&self) -> String {
        let file = self
            .scene_path
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let star = if self.unsaved() { " *" } else { "" };
        let mode = if self.edit.on {
            " · editing (G: view)"
        } else {
            " (F1: help, Tab: inspector)"
        };
        format!("cena · {file}{star}{mode}")
    }

    /// Once a frame: reads the scene again from the edited document, so
    /// the window shows the edits. An edit the loader rejects keeps the
    /// last scene and says why.
    fn sync_edits(&mut self, gpu: &Gpu, renderer: &mut SceneRenderer) {
        if !std::mem::take(&mut self.edit.stale) {
            return;
        }
        let Some(doc) = &self.edit.doc else { return };
        // The edited text of the scene and of each include it read, over
        // the disk: an edit inside an included file shows at once, before
        // it is saved, and each file reads as its save would write it.
        let edited: Memory = doc.files().iter().map(|f| (f.path(), f.bytes())).collect();
        let source = std::sync::Arc::new(Overlay::new(edited, Disk));
        let result = cena_scene::load_from(source, &self.scene_path, &LoadOptions::default())
            .map_err(|e| e.to_string())
            .and_then(|s| {
                renderer
                    .reload(gpu, &s, &[])
                    .map(|()| s)
                    .map_err(|e| e.to_string())
            });
        match result {
            Ok(scene) => self.adopt_scene(scene, renderer),
            Err(e) => self.edit_error(format!("{e} (the edit is kept; undo it with Ctrl+Z)")),
        }
    }

    /// The first static translate, rotate and scale of a node (identity
    /// where it has none): what the fields and the gizmo start from.
    fn static_transforms(&self, node: NodeId) -> (Vec3, (f32, Vec3), Vec3) {
        let mut t = (None, None, None);
        if let Some(n) = self.scene.nodes.get(node.0 as usize) {
            for tr in &n.transforms {
                match tr {
                    Transform::Translate(v) if t.0.is_none() => t.0 = Some(*v),
                    Transform::Rotate { angle_deg, axis } if t.1.is_none() => {
                        t.1 = Some((*angle_deg, *axis))
                    }
                    Transform::Scale(v) if t.2.is_none() => t.2 = Some(*v),
                    _ => {}
                }
            }
        }
        (
            t.0.unwrap_or(Vec3::ZERO),
            t.1.unwrap_or((0.0, Vec3::Y)),
            t.2.unwrap_or(Vec3::ONE),
        )
    }
}

/// Edit mode plugged into the shared viewer: G and T, the Ctrl shortcuts,
/// the gizmo's and the control points' drags, the picked group, and the
/// panel's section and handles.
impl cena_view::Extension for Editor {
    fn action(v: &mut Viewer, action: Action) -> bool {
        match action {
            Action::ToggleEditMode => v.toggle_edit_mode(),
            Action::CycleTool => {
                v.edit.tool = v.edit.tool.next();
                println!("gizmo: {}", v.edit.tool.label());
            }
            _ => return false,
        }
        true
    }

    fn shortcut(v: &mut Viewer, key: Key, ctrl: bool, shift: bool) -> bool {
        v.edit_shortcut(key, ctrl, shift)
    }

    fn pointer_moved(v: &mut Viewer, pos: glam::Vec2) -> bool {
        v.gizmo_moved(pos)
    }

    fn button(v: &mut Viewer, button: cena_view::Button, pressed: bool) -> bool {
        v.gizmo_button(button, pressed)
    }

    fn selected(v: &mut Viewer, node: NodeId) {
        if v.edit.on {
            v.select_group(node);
        }
    }

    fn highlighted(v: &Viewer) -> Option<NodeId> {
        v.edit_node()
    }

    fn panel(ui: &mut egui::Ui, v: &mut Viewer) {
        let mut on = v.edit.on;
        if ui.checkbox(&mut on, "edit mode (G)").changed() {
            v.toggle_edit_mode();
        }
        if v.edit.on {
            super::edit_panel::section(ui, v);
        }
    }

    fn paint(ctx: &egui::Context, v: &Viewer) {
        if v.edit.on {
            super::edit_points::paint(ctx, v);
            super::edit_gizmo::paint(ctx, v);
        }
    }
}

//! What a platform adds to the viewer without this crate knowing it.
//!
//! The native app's edit mode reads and writes scene files through
//! `cena-edit`, which the browser does not have; it plugs in here as the
//! viewer's `X` ([`crate::Viewer::edit`]). Each hook gets the whole viewer
//! (its own state is `v.edit`), is called where the viewer's own handling
//! would start, and returns whether it used the input. `()` is the empty
//! extension: every hook does nothing and the viewer behaves as without.

use crate::keymap::{Action, Key};
use crate::{Button, Viewer};
use cena_scene::NodeId;
use glam::Vec2;

/// Hooks into input, picking and the panel, with its state kept in the
/// viewer. All of them have defaults that do nothing.
pub trait Extension: Default + Sized {
    /// A key's action, before the viewer's own (the edit keys G and T);
    /// true: done, the viewer does nothing more.
    fn action(_v: &mut Viewer<Self>, _action: Action) -> bool {
        false
    }

    /// A key pressed with Ctrl (undo, redo, save); true: used.
    fn shortcut(_v: &mut Viewer<Self>, _key: Key, _ctrl: bool, _shift: bool) -> bool {
        false
    }

    /// The pointer moved, before the camera sees it (a gizmo drag); true:
    /// used, the camera does not move.
    fn pointer_moved(_v: &mut Viewer<Self>, _pos: Vec2) -> bool {
        false
    }

    /// A button went down or up, before the camera and picking see it (a
    /// gizmo handle); true: used.
    fn button(_v: &mut Viewer<Self>, _button: Button, _pressed: bool) -> bool {
        false
    }

    /// A model's group was picked, or a group chosen in the panel's tree.
    fn selected(_v: &mut Viewer<Self>, _node: NodeId) {}

    /// The group the extension has selected, highlighted in the tree.
    fn highlighted(_v: &Viewer<Self>) -> Option<NodeId> {
        None
    }

    /// The inspector's top section, under the scene's name (edit mode's
    /// switch and fields).
    fn panel(_ui: &mut egui::Ui, _v: &mut Viewer<Self>) {}

    /// Drawn over the scene each frame, before the help overlay (gizmo
    /// handles).
    fn paint(_ctx: &egui::Context, _v: &Viewer<Self>) {}
}

/// No extension: the browser's viewer.
impl Extension for () {}

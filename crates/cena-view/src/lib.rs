//! The viewer of `cena view` without its platform: what the keys, the
//! mouse and the egui panel do to the scene on screen, in one crate that
//! both the native window (`crates/cena`, `view/app.rs`) and the browser
//! (`web/cena-web`, wasm32) run, so the two cannot drift apart.
//!
//! * [`Viewer`]: the state — the camera rig, the clock, held keys, the
//!   selection, the render options — and what input does to it.
//! * [`ViewerCore`]: the driver a winit window runs. It owns the viewer
//!   and the [`Gui`] (egui, its winit input and its wgpu painter); the
//!   window forwards its [`winit::event::WindowEvent`]s to
//!   [`ViewerCore::window_event`] and, on each redraw, calls
//!   [`ViewerCore::redraw`] with the surface texture's view.
//! * [`Extension`]: what a platform adds without this crate knowing it
//!   (the native edit mode, which reads and writes scene files).
//! * The parts: [`camera`], [`clock`], [`keymap`], [`picking`], [`panel`]
//!   (the inspector and the help overlay), [`surface`], [`fps`] and
//!   [`report`] (frame-time lines), [`text`] (a transform in words).
//!
//! Nothing here reads files, starts threads, blocks or parses a command
//! line: the window, the GPU start, hot reload, screenshots and input
//! scripts belong to the app. Times are [`web_time::Instant`], which is
//! the standard library's instant natively and `performance.now()` in a
//! browser.

pub mod camera;
pub mod clock;
mod core;
mod extension;
pub mod fps;
mod gui;
pub mod keymap;
pub mod panel;
pub mod picking;
pub mod report;
pub mod surface;
pub mod text;
mod viewer;

pub use crate::core::ViewerCore;
pub use extension::Extension;
pub use gui::Gui;
pub use viewer::{Button, InstanceRef, Screenshot, Viewer};

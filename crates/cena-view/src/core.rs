//! The driver a winit window runs: window events in, frames out.
//!
//! A window (native or a browser canvas) owns its surface and the GPU and
//! hands each [`WindowEvent`] to [`ViewerCore::window_event`]; on a redraw
//! it takes the surface's texture and calls [`ViewerCore::redraw`] with a
//! [`RenderTarget`] over its view, then presents. Everything between —
//! egui first, then the keys, the mouse, the clock, the cameras, picking,
//! the panel and the help — happens here, the same on every platform.
//!
//! The native app, which runs input scripts and hot reload in the middle
//! of a frame, calls the parts of `redraw` itself: [`ViewerCore::wall_dt`],
//! [`ViewerCore::update`], [`ViewerCore::draw`], [`ViewerCore::end_frame`].

use crate::keymap::{self, Key};
use crate::panel;
use crate::{Button, Extension, Gui, Viewer};
use cena_render::{Gpu, RenderError, RenderTarget, SceneRenderer};
use glam::Vec2;
use web_time::Instant;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::window::Window;

/// The viewer and its egui, driven by one window's events. `X` is the
/// platform's [`Extension`] (`()` in the browser).
pub struct ViewerCore<X: Extension = ()> {
    /// The viewer's state (camera, clock, selection, options, …).
    pub viewer: Viewer<X>,
    /// egui: the panel's input, layout and painting.
    pub gui: Gui,
    /// The adapter as the panel's Frame section names it.
    pub gpu_label: String,
    /// When the last frame began, for the wall-clock step.
    last: Option<Instant>,
    /// A press that began over the panel belongs to egui, not the camera.
    gui_press: bool,
    /// Ctrl and Shift, for the extension's shortcuts.
    modifiers: winit::keyboard::ModifiersState,
}

impl<X: Extension> ViewerCore<X> {
    /// The driver for `viewer` in `window`, whose surface is drawn in
    /// `format` at `size` physical pixels (the viewer's viewport). The
    /// renderer drawing the scene must have been made for `format` too.
    pub fn new(
        window: &Window,
        gpu: &Gpu,
        format: wgpu::TextureFormat,
        size: winit::dpi::PhysicalSize<u32>,
        mut viewer: Viewer<X>,
    ) -> Self {
        viewer.viewport = Vec2::new(size.width.max(1) as f32, size.height.max(1) as f32);
        let gpu_label = if gpu.caps.timestamps {
            gpu.describe()
        } else {
            format!("{}, no timestamp queries", gpu.describe())
        };
        Self {
            viewer,
            gui: Gui::new(window, &gpu.device, format),
            gpu_label,
            last: Some(Instant::now()),
            gui_press: false,
            modifiers: Default::default(),
        }
    }

    /// A window event: egui sees everything first, the viewer gets what
    /// egui does not want (keys, drags, clicks, the wheel); a resize sets
    /// the viewport (the caller reconfigures its surface) and a close
    /// request sets [`Viewer::quit`]. Returns whether egui used it.
    /// `RedrawRequested` is the caller's: it calls [`ViewerCore::redraw`].
    pub fn window_event(
        &mut self,
        window: &Window,
        renderer: &SceneRenderer,
        event: &WindowEvent,
    ) -> bool {
        let used = self.gui.on_window_event(window, event);
        let v = &mut self.viewer;
        match event {
            WindowEvent::CloseRequested => v.quit = true,
            WindowEvent::Resized(size) => self.resize(size.width, size.height),
            WindowEvent::Focused(false) => v.release_all(),
            WindowEvent::ModifiersChanged(m) => self.modifiers = m.state(),
            WindowEvent::KeyboardInput { event, .. } => {
                if self.gui.wants_keyboard() {
                    return used;
                }
                let Some(key) = Key::from_winit(&event.physical_key, &event.logical_key) else {
                    return used;
                };
                let pressed = event.state == ElementState::Pressed;
                let (ctrl, shift) = (self.modifiers.control_key(), self.modifiers.shift_key());
                if ctrl && pressed && !event.repeat && X::shortcut(v, key, ctrl, shift) {
                    return used;
                }
                if !(event.repeat && pressed && !keymap::is_motion_key(key)) {
                    v.key(key, pressed, renderer);
                }
            }
            WindowEvent::CursorMoved { position, .. } => {
                v.pointer_moved(Vec2::new(position.x as f32, position.y as f32));
            }
            WindowEvent::MouseInput { state, button, .. } => {
                let Some(b) = map_button(*button) else {
                    return used;
                };
                let pressed = *state == ElementState::Pressed;
                if pressed {
                    self.gui_press = used || self.gui.wants_pointer();
                    if self.gui_press {
                        return used;
                    }
                }
                v.button(b, pressed, renderer);
            }
            WindowEvent::MouseWheel { delta, .. } => {
                if used || self.gui.wants_pointer() {
                    return used;
                }
                let lines = match delta {
                    MouseScrollDelta::LineDelta(_, y) => *y,
                    MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
                };
                v.scroll(lines);
            }
            _ => {}
        }
        used
    }

    /// The drawing is now `width` × `height` pixels (zero sides, a
    /// minimised window, are ignored).
    pub fn resize(&mut self, width: u32, height: u32) {
        if width > 0 && height > 0 {
            self.viewer.viewport = Vec2::new(width as f32, height as f32);
        }
    }

    /// Real seconds since the last call (the first time, since the core
    /// was made): the step
    /// [`ViewerCore::update`] takes.
    pub fn wall_dt(&mut self, now: Instant) -> f32 {
        let dt = self.last.map_or(0.0, |last| (now - last).as_secs_f32());
        self.last = Some(now);
        dt
    }

    /// One frame's work before drawing: scene time and the cameras move
    /// on by `wall_dt` real seconds ([`Viewer::update`]), then the panel
    /// and help are laid out and what they asked for is done.
    pub fn update(&mut self, window: &Window, gpu: &Gpu, renderer: &SceneRenderer, wall_dt: f32) {
        self.viewer.update(wall_dt, renderer);
        let mut actions = Vec::new();
        let (viewer, label) = (&mut self.viewer, &self.gpu_label);
        self.gui.run(window, &gpu.device, &gpu.queue, |ui| {
            panel::build(ui, viewer, label, &mut actions)
        });
        panel::apply(&mut self.viewer, actions, renderer);
    }

    /// Draws the scene as the viewer sees it into `target` (keeping the
    /// frame's counts for the panel), then the panel and help over it.
    pub fn draw(
        &mut self,
        gpu: &Gpu,
        renderer: &mut SceneRenderer,
        target: &RenderTarget<'_>,
    ) -> Result<(), RenderError> {
        self.draw_scene(gpu, renderer, target)?;
        self.paint_gui(gpu, target);
        Ok(())
    }

    /// The scene alone into `target`; the frame's counts go to the panel.
    pub fn draw_scene(
        &mut self,
        gpu: &Gpu,
        renderer: &mut SceneRenderer,
        target: &RenderTarget<'_>,
    ) -> Result<(), RenderError> {
        let v = &mut self.viewer;
        let frame = v.frame();
        let stats = renderer.render_instances(gpu, target, &v.scene, &v.instances, &frame)?;
        v.stats = stats;
        Ok(())
    }

    /// The last [`ViewerCore::update`]'s panel and help over `target`,
    /// which must be in the format the core was made for.
    pub fn paint_gui(&mut self, gpu: &Gpu, target: &RenderTarget<'_>) {
        self.gui.paint(
            &gpu.device,
            &gpu.queue,
            target.view,
            (target.width, target.height),
        );
    }

    /// Counts the frame drawn (scene time moves from the second frame on).
    pub fn end_frame(&mut self) {
        self.viewer.frames += 1;
    }

    /// A whole frame at `now`, for a window with nothing to do between the
    /// steps (the browser): [`wall_dt`](Self::wall_dt),
    /// [`update`](Self::update), [`draw`](Self::draw) into `target` (a
    /// view of the surface texture) and [`end_frame`](Self::end_frame). The
    /// caller presents the texture afterwards.
    pub fn redraw(
        &mut self,
        window: &Window,
        gpu: &Gpu,
        renderer: &mut SceneRenderer,
        target: &RenderTarget<'_>,
        now: Instant,
    ) -> Result<(), RenderError> {
        let dt = self.wall_dt(now);
        self.update(window, gpu, renderer, dt);
        self.draw(gpu, renderer, target)?;
        self.end_frame();
        Ok(())
    }
}

/// winit's button as the viewer's; the others (back, forward) do nothing.
fn map_button(b: MouseButton) -> Option<Button> {
    match b {
        MouseButton::Left => Some(Button::Left),
        MouseButton::Right => Some(Button::Right),
        MouseButton::Middle => Some(Button::Middle),
        _ => None,
    }
}

//! egui glue: input from winit, tessellation, and painting over a frame.
//!
//! The same tessellated output can be painted into the window and into a
//! screenshot target (both in the window's format), so screenshots show
//! the panel exactly as the window does.

use egui_wgpu::{Renderer, RendererOptions, ScreenDescriptor};
use std::sync::Arc;
use winit::window::Window;

/// egui's context and its winit and wgpu halves.
pub struct Gui {
    /// The egui context (the panel builds into it each frame).
    pub ctx: egui::Context,
    state: egui_winit::State,
    renderer: Renderer,
    jobs: Vec<egui::ClippedPrimitive>,
    pixels_per_point: f32,
    to_free: Vec<egui::TextureId>,
}

/// egui's usual fonts. egui's own `default_fonts` feature cannot be built
/// here (see the workspace Cargo.toml), so they are installed by hand.
fn fonts() -> egui::FontDefinitions {
    use egui::{FontData, FontFamily, FontTweak};
    let mut defs = egui::FontDefinitions::empty();
    let mut add = |name: &str, data: FontData| {
        defs.font_data.insert(name.to_owned(), Arc::new(data));
    };
    add(
        "Hack",
        FontData::from_static(epaint_default_fonts::HACK_REGULAR),
    );
    add(
        "Ubuntu-Light",
        FontData::from_static(epaint_default_fonts::UBUNTU_LIGHT),
    );
    add(
        "egui-icons",
        FontData::from_static(epaint_default_fonts::EGUI_ICONS).tweak(FontTweak {
            scale: 0.9,
            ..Default::default()
        }),
    );
    let family = |names: &[&str]| names.iter().map(|n| n.to_string()).collect::<Vec<_>>();
    defs.families.insert(
        FontFamily::Monospace,
        family(&["Hack", "Ubuntu-Light", "egui-icons"]),
    );
    defs.families.insert(
        FontFamily::Proportional,
        family(&["Ubuntu-Light", "egui-icons"]),
    );
    defs
}

impl Gui {
    /// egui for a window drawn in `format`, with the fonts compiled in
    /// and textures up to the device's largest side.
    pub fn new(window: &Window, device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let ctx = egui::Context::default();
        ctx.set_fonts(fonts());
        let max_side = device.limits().max_texture_dimension_2d as usize;
        let state = egui_winit::State::new(
            ctx.clone(),
            egui::ViewportId::ROOT,
            window,
            Some(window.scale_factor() as f32),
            None,
            Some(max_side),
        );
        let options = RendererOptions {
            // Dithering assumes sRGB output; the window is not sRGB.
            dithering: false,
            ..RendererOptions::default()
        };
        let renderer = Renderer::new(device, format, options);
        Self {
            ctx,
            state,
            renderer,
            jobs: Vec::new(),
            pixels_per_point: 1.0,
            to_free: Vec::new(),
        }
    }

    /// Passes a window event to egui; true if egui used it.
    /// Gives egui a window event; true if egui used it (a click on the
    /// panel, typing in a field).
    pub fn on_window_event(&mut self, window: &Window, event: &winit::event::WindowEvent) -> bool {
        // Tab is the viewer's (the panel), not egui's focus key: given to
        // egui, the Tab that opens the panel focused its first widget, and
        // every key after it (Tab again, F1, the camera's) went to that
        // widget until the scene was clicked.
        if is_tab(event) {
            return false;
        }
        self.state.on_window_event(window, event).consumed
    }

    /// Whether the pointer is over (or dragging) a panel, so the camera must
    /// not take the mouse.
    /// The pointer is over egui (or dragging in it): the camera keeps still.
    pub fn wants_pointer(&self) -> bool {
        self.ctx.egui_wants_pointer_input()
    }

    /// Whether a text field or slider has keyboard focus.
    /// A text field has the focus: keys are not the viewer's.
    pub fn wants_keyboard(&self) -> bool {
        self.ctx.egui_wants_keyboard_input()
    }

    /// Runs one egui pass and uploads its textures.
    /// Runs one UI pass (`build` adds the widgets), uploads changed
    /// textures and keeps the triangles for [`Gui::paint`].
    pub fn run(
        &mut self,
        window: &Window,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        build: impl FnMut(&mut egui::Ui),
    ) {
        for id in self.to_free.drain(..) {
            self.renderer.free_texture(&id);
        }
        let input = self.state.take_egui_input(window);
        let mut output = self.ctx.run_ui(input, build);
        self.state
            .handle_platform_output(window, output.platform_output);
        self.pixels_per_point = output.pixels_per_point;
        self.jobs = self.ctx.tessellate(output.shapes, output.pixels_per_point);
        // Taken out of the delta (which insists on being emptied) as applied.
        for (id, deltas) in output.textures_delta.set.drain() {
            for delta in deltas {
                self.renderer.update_texture(device, queue, id, &delta);
            }
        }
        self.to_free.extend(output.textures_delta.free.drain());
    }

    /// Paints the last pass over `view` (keeping what is there).
    /// Draws the last pass's triangles over `view` (which holds the scene:
    /// loaded, not cleared), `size` its pixels.
    pub fn paint(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        view: &wgpu::TextureView,
        size: (u32, u32),
    ) {
        if self.jobs.is_empty() {
            return;
        }
        let screen = ScreenDescriptor {
            size_in_pixels: [size.0, size.1],
            pixels_per_point: self.pixels_per_point,
        };
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("cena egui"),
        });
        let extra = self
            .renderer
            .update_buffers(device, queue, &mut encoder, &self.jobs, &screen);
        {
            let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("cena egui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Load,
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            let mut pass = pass.forget_lifetime();
            self.renderer.render(&mut pass, &self.jobs, &screen);
        }
        queue.submit(extra.into_iter().chain([encoder.finish()]));
    }
}

/// Whether the event is the Tab key, pressed or released.
fn is_tab(event: &winit::event::WindowEvent) -> bool {
    use winit::keyboard::{KeyCode, PhysicalKey};
    matches!(
        event,
        winit::event::WindowEvent::KeyboardInput { event, .. }
            if event.physical_key == PhysicalKey::Code(KeyCode::Tab)
    )
}

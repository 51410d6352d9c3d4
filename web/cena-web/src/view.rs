//! The canvas and what is drawn on it, a frame per animation frame.

use std::cell::RefCell;
use std::rc::Rc;

use cena_render::{Frame, Gpu, LoadSettings, RenderOptions, RenderTarget, SceneRenderer};
use cena_scene::{Look, Scene};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use crate::gpu;
use crate::load::Loaded;
use crate::page::{now_ms, set_data, set_text, show_error, show_message, window};
use crate::query::Query;

/// The scene drawn and what draws it.
struct Drawn {
    scene: Scene,
    renderer: SceneRenderer,
    options: RenderOptions,
    /// `performance.now()` when it was loaded, for the running clock.
    started: f64,
    frames: u64,
}

/// The GPU, the canvas and the scene drawn (none until one loads).
pub struct App {
    gpu: Gpu,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    canvas: web_sys::HtmlCanvasElement,
    query: Query,
    drawn: Option<Drawn>,
    frames: u64,
    loads: u64,
}

impl App {
    /// Configures the canvas surface and says on the page which backend
    /// and adapter were chosen.
    pub fn new(
        gpu: Gpu,
        surface: wgpu::Surface<'static>,
        canvas: web_sys::HtmlCanvasElement,
        query: Query,
    ) -> Result<Self, String> {
        let backend = gpu::backend_word(&gpu.info)?;
        let adapter = gpu::adapter_name(&gpu.info);
        set_data("backend", backend);
        set_data("adapter", &adapter);
        let name = if backend == "webgpu" {
            "WebGPU"
        } else {
            "WebGL2"
        };
        set_text("backend", &format!("{name} · {adapter}"));
        let caps = surface.get_capabilities(&gpu.adapter);
        let format =
            gpu::choose_format(&caps.formats).ok_or("the canvas offers no colour format")?;
        let (width, height) = (canvas.width().max(1), canvas.height().max(1));
        let mut config = surface
            .get_default_config(&gpu.adapter, width, height)
            .ok_or("the canvas surface is not supported by the adapter")?;
        config.format = format;
        config.present_mode = wgpu::PresentMode::AutoVsync;
        // As natively: copying in lets an unchanged sky be reused.
        config.usage =
            wgpu::TextureUsages::RENDER_ATTACHMENT | (caps.usages & wgpu::TextureUsages::COPY_DST);
        surface.configure(&gpu.device, &config);
        Ok(App {
            gpu,
            surface,
            config,
            canvas,
            query,
            drawn: None,
            frames: 0,
            loads: 0,
        })
    }

    /// Makes `loaded` the scene drawn, at the size its `<window>` asks
    /// for, with `cena render`'s defaults: the dialect's look and the
    /// adapter's default MSAA. The renderer's warnings go to the page.
    pub fn set_scene(&mut self, loaded: Loaded) -> Result<(), String> {
        let Loaded { scene, files } = loaded;
        for w in &scene.warnings {
            show_message(&w.render_from(&*files));
        }
        let settings = LoadSettings { keep_going: true };
        let renderer =
            SceneRenderer::new_from(&self.gpu, &scene, self.config.format, &settings, files)
                .map_err(|e| e.to_string())?;
        for w in renderer.warnings() {
            show_message(&w.to_string());
        }
        let (width, height) = (scene.window.width.max(1), scene.window.height.max(1));
        if (width, height) != (self.config.width, self.config.height) {
            self.canvas.set_width(width);
            self.canvas.set_height(height);
            self.config.width = width;
            self.config.height = height;
            self.surface.configure(&self.gpu.device, &self.config);
        }
        let msaa = self.gpu.default_msaa();
        let options = RenderOptions {
            msaa: if self.gpu.supports_msaa(self.config.format, msaa) {
                msaa
            } else {
                1
            },
            ..RenderOptions::default()
        }
        .with_look(Look::for_dialect(scene.dialect).rules(scene.dialect));
        set_data("scene", &scene.source.display().to_string());
        set_data("sceneFrames", "0");
        self.loads += 1;
        set_data("loads", &self.loads.to_string());
        self.drawn = Some(Drawn {
            scene,
            renderer,
            options,
            started: now_ms(),
            frames: 0,
        });
        Ok(())
    }

    fn draw(&mut self) -> Result<(), String> {
        let Some(drawn) = self.drawn.as_mut() else {
            return Ok(());
        };
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(());
            }
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.surface.configure(&self.gpu.device, &self.config);
                return Ok(());
            }
            wgpu::CurrentSurfaceTexture::Validation => {
                return Err("the canvas surface reported a validation error".into());
            }
        };
        let view = texture.texture.create_view(&Default::default());
        let target = RenderTarget {
            view: &view,
            width: self.config.width,
            height: self.config.height,
            format: self.config.format,
            texture: Some(&texture.texture),
        };
        let time = if self.query.paused {
            self.query.time
        } else {
            self.query.time + ((now_ms() - drawn.started) / 1000.0) as f32
        };
        let camera = drawn.scene.camera;
        let aspect = self.config.width as f32 / self.config.height.max(1) as f32;
        let frame = Frame::from_scene_camera(&camera, aspect, time, drawn.options);
        drawn
            .renderer
            .render(&self.gpu, &target, &drawn.scene, &frame)
            .map_err(|e| e.to_string())?;
        self.gpu.queue.present(texture);
        self.frames += 1;
        drawn.frames += 1;
        if self.frames == 1 {
            set_data("firstFrameMs", &format!("{:.0}", now_ms()));
        }
        set_data("frames", &self.frames.to_string());
        set_data("sceneFrames", &drawn.frames.to_string());
        Ok(())
    }
}

/// Draws a frame on every `requestAnimationFrame`; a frame that fails
/// stops the scene (its error shown), not the page: a new drop starts
/// again.
pub fn animate() {
    type Callback = Closure<dyn FnMut()>;
    let slot: Rc<RefCell<Option<Callback>>> = Rc::new(RefCell::new(None));
    let again = slot.clone();
    *slot.borrow_mut() = Some(Closure::new(move || {
        crate::APP.with(|a| {
            if let Some(app) = a.borrow_mut().as_mut()
                && let Err(e) = app.draw()
            {
                show_error(&e);
                app.drawn = None;
            }
        });
        if let Some(cb) = again.borrow().as_ref() {
            request_frame(cb);
        }
    }));
    if let Some(cb) = slot.borrow().as_ref() {
        request_frame(cb);
    }
}

fn request_frame(cb: &Closure<dyn FnMut()>) {
    let _ = window().request_animation_frame(cb.as_ref().unchecked_ref());
}

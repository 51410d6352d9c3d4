//! The page's viewer: the canvas as a winit window, driven by cena-view's
//! [`ViewerCore`] exactly as `cena view` drives its window — egui's panel
//! and help, the keys, the mouse, the cameras and picking — with the
//! frames drawn by the same `cena-render` code.
//!
//! The GPU starts and scenes load asynchronously (the browser answers by
//! promises), so both arrive as [`UserEvent`]s through the event loop's
//! proxy; a scene loaded before the GPU waits for it.

use std::cell::RefCell;
use std::sync::Arc;

use cena_render::{Gpu, LoadSettings, RenderTarget, SceneRenderer};
use cena_view::clock::Clock;
use cena_view::surface;
use cena_view::{Viewer, ViewerCore};
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, EventLoop, EventLoopProxy};
use winit::platform::web::{EventLoopExtWebSys, WindowAttributesExtWebSys};
use winit::window::{Window, WindowId};

use crate::gpu;
use crate::load::Loaded;
use crate::page::{now_ms, set_data, set_text, show_error, show_message};
use crate::query::Query;

/// What the browser hands back later.
pub enum UserEvent {
    /// The GPU and the canvas surface, or why there are none.
    Started(Result<Box<(Gpu, wgpu::Surface<'static>)>, String>),
    /// A scene, loaded (its errors were shown already).
    Loaded(Box<Loaded>),
}

thread_local! {
    /// How the page's exports ([`crate::open_files`]) reach the event loop.
    static PROXY: RefCell<Option<EventLoopProxy<UserEvent>>> = const { RefCell::new(None) };
}

/// Hands a loaded scene to the viewer.
pub fn send(event: UserEvent) {
    PROXY.with(|p| {
        if let Some(proxy) = p.borrow().as_ref() {
            let _ = proxy.send_event(event);
        }
    });
}

/// Starts the event loop on the page's canvas; returns at once (the
/// browser runs the loop).
pub fn run(query: Query, canvas: web_sys::HtmlCanvasElement) -> Result<(), String> {
    let event_loop = EventLoop::<UserEvent>::with_user_event()
        .build()
        .map_err(|e| format!("cannot start the page's event loop: {e}"))?;
    PROXY.with(|p| *p.borrow_mut() = Some(event_loop.create_proxy()));
    event_loop.spawn_app(WebApp {
        query,
        canvas: Some(canvas),
        window: None,
        gpu: None,
        pending: None,
        view: None,
        frames: 0,
        loads: 0,
    });
    Ok(())
}

/// The GPU and the canvas surface.
struct Started {
    gpu: Gpu,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
}

/// The scene drawn, and what draws it.
struct Shown {
    core: ViewerCore,
    renderer: SceneRenderer,
    frames: u64,
}

struct WebApp {
    query: Query,
    /// Until the window is made from it.
    canvas: Option<web_sys::HtmlCanvasElement>,
    window: Option<Arc<Window>>,
    gpu: Option<Started>,
    /// A scene that loaded before the GPU started.
    pending: Option<Box<Loaded>>,
    view: Option<Shown>,
    frames: u64,
    loads: u64,
}

impl ApplicationHandler<UserEvent> for WebApp {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        let Some(canvas) = self.canvas.take() else {
            return;
        };
        // Keys and the wheel over the canvas move the camera, not the page.
        let attrs = Window::default_attributes()
            .with_canvas(Some(canvas.clone()))
            .with_prevent_default(true)
            .with_focusable(true);
        let window = match event_loop.create_window(attrs) {
            Ok(w) => Arc::new(w),
            Err(e) => return show_error(&format!("cannot use the canvas as a window: {e}")),
        };
        let _ = canvas.focus();
        self.window = Some(window);
        let backends = self.query.backends;
        wasm_bindgen_futures::spawn_local(async move {
            send(UserEvent::Started(
                gpu::start(backends, canvas).await.map(Box::new),
            ));
        });
    }

    fn user_event(&mut self, _: &ActiveEventLoop, event: UserEvent) {
        match event {
            UserEvent::Started(Ok(started)) => {
                let (gpu, surface) = *started;
                match configure(gpu, surface) {
                    Ok(started) => self.gpu = Some(started),
                    Err(e) => return show_error(&e),
                }
                if let Some(loaded) = self.pending.take() {
                    self.show(loaded);
                }
            }
            UserEvent::Started(Err(e)) => show_error(&e),
            UserEvent::Loaded(loaded) => {
                set_data("received", &loaded.scene.source.display().to_string());
                if self.gpu.is_none() {
                    self.pending = Some(loaded);
                } else {
                    self.show(loaded);
                }
            }
        }
    }

    fn window_event(&mut self, _: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let Some(window) = self.window.clone() else {
            return;
        };
        if let WindowEvent::Resized(size) = &event
            && let Some(g) = self.gpu.as_mut()
            && size.width > 0
            && size.height > 0
        {
            g.config.width = size.width;
            g.config.height = size.height;
            g.surface.configure(&g.gpu.device, &g.config);
        }
        if let WindowEvent::RedrawRequested = event {
            if let Err(e) = self.draw(&window) {
                show_error(&e);
                self.view = None;
            }
            window.request_redraw();
            return;
        }
        if let Some(v) = self.view.as_mut() {
            v.core.window_event(&window, &v.renderer, &event);
        }
    }
}

/// The canvas surface in the native viewer's colour format.
fn configure(gpu: Gpu, surface: wgpu::Surface<'static>) -> Result<Started, String> {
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
    // The canvas's size until a scene's <window> sets it.
    let config = surface::configuration(
        &surface,
        &gpu.adapter,
        (1280, 720),
        wgpu::PresentMode::AutoVsync,
    )
    .map_err(|e| match e {
        surface::NoConfiguration::NoFormat => "the canvas offers no colour format",
        surface::NoConfiguration::Unsupported => {
            "the canvas surface is not supported by the adapter"
        }
    })?;
    surface.configure(&gpu.device, &config);
    Ok(Started {
        gpu,
        surface,
        config,
    })
}

impl WebApp {
    /// Makes `loaded` the scene drawn, at the size its `<window>` asks
    /// for, with `cena render`'s defaults: the dialect's look and the
    /// adapter's default MSAA. Warnings go to the page.
    fn show(&mut self, loaded: Box<Loaded>) {
        let (Some(window), Some(g)) = (self.window.clone(), self.gpu.as_mut()) else {
            return;
        };
        let Loaded { scene, files } = *loaded;
        for w in &scene.warnings {
            show_message(&w.render_from(&*files));
        }
        let settings = LoadSettings { keep_going: true };
        let renderer =
            match SceneRenderer::new_from(&g.gpu, &scene, g.config.format, &settings, files) {
                Ok(r) => r,
                Err(e) => return show_error(&e.to_string()),
            };
        for w in renderer.warnings() {
            show_message(&w.to_string());
        }
        let (width, height) = (scene.window.width.max(1), scene.window.height.max(1));
        if (width, height) != (g.config.width, g.config.height) {
            let _ = window.request_inner_size(winit::dpi::PhysicalSize::new(width, height));
            g.config.width = width;
            g.config.height = height;
            g.surface.configure(&g.gpu.device, &g.config);
        }
        let msaa = match g.gpu.default_msaa() {
            m if g.gpu.supports_msaa(g.config.format, m) => m,
            _ => 1,
        };
        let mut clock = Clock::new(self.query.time, false);
        clock.paused = self.query.paused;
        let path = scene.source.clone();
        set_data("scene", &path.display().to_string());
        set_data("sceneFrames", "0");
        match self.view.as_mut() {
            Some(v) => {
                // Keeps the panel, the help and the display toggles.
                v.core.viewer.set_scene(path, scene, &renderer, clock);
                v.renderer = renderer;
                v.frames = 0;
            }
            None => {
                let viewer = Viewer::new(path, scene, &renderer, clock);
                let size = winit::dpi::PhysicalSize::new(width, height);
                let core = ViewerCore::new(&window, &g.gpu, g.config.format, size, viewer);
                self.view = Some(Shown {
                    core,
                    renderer,
                    frames: 0,
                });
            }
        }
        if let Some(v) = self.view.as_mut() {
            // The viewer took the dialect's look; `cena render` also takes
            // the adapter's MSAA.
            v.core.viewer.options.msaa = msaa;
            v.core.resize(width, height);
        }
        self.loads += 1;
        set_data("loads", &self.loads.to_string());
        window.request_redraw();
    }

    fn draw(&mut self, window: &Window) -> Result<(), String> {
        let (Some(g), Some(v)) = (self.gpu.as_mut(), self.view.as_mut()) else {
            return Ok(());
        };
        let texture = match surface::next_texture(&g.surface) {
            surface::Next::Draw(t) => t,
            surface::Next::Skip => return Ok(()),
            surface::Next::Reconfigure => {
                g.surface.configure(&g.gpu.device, &g.config);
                return Ok(());
            }
            surface::Next::Invalid => {
                return Err("the canvas surface reported a validation error".into());
            }
        };
        let view = texture.texture.create_view(&Default::default());
        let target = RenderTarget {
            view: &view,
            width: g.config.width,
            height: g.config.height,
            format: g.config.format,
            texture: Some(&texture.texture),
        };
        v.core
            .redraw(
                window,
                &g.gpu,
                &mut v.renderer,
                &target,
                web_time::Instant::now(),
            )
            .map_err(|e| e.to_string())?;
        window.pre_present_notify();
        g.gpu.queue.present(texture);
        self.frames += 1;
        v.frames += 1;
        if self.frames == 1 {
            set_data("firstFrameMs", &format!("{:.0}", now_ms()));
        }
        set_data("frames", &self.frames.to_string());
        set_data("sceneFrames", &v.frames.to_string());
        Ok(())
    }
}

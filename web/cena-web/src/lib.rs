//! cena in the browser, first slice (issue 19): the page's canvas drawn by
//! the same `cena-render` code as `cena render` and `cena view`, on WebGPU
//! where the browser has it and WebGL2 otherwise.
//!
//! What it does, in order:
//! 1. reads the query (`?scene=URL`, `?time=SECONDS`, `?paused`,
//!    `?backend=webgpu|webgl2`; the solar-system demo by default);
//! 2. fetches the scene file, loads it once without file checks to learn
//!    the models and textures it names, fetches those (all requests in
//!    flight at once) into a [`cena_source::Memory`], and loads the scene
//!    again from it with the checks, as natively (`cena_scene::load_from`);
//!    the renderer reads the models and textures from the same memory
//!    (`SceneRenderer::new_from`);
//! 3. starts wgpu with WebGPU detection (`new_instance_with_webgpu_detection`,
//!    which drops WebGPU when the browser has `navigator.gpu` but no adapter),
//!    creates the surface on the canvas, then the adapter for that surface;
//! 4. builds a `SceneRenderer` and draws `Frame::from_scene_camera` every
//!    animation frame.
//!
//! The page learns what happened through `document.body.dataset`: `backend`
//! (`webgpu` or `webgl2`), `adapter`, `frames` (frames drawn so far),
//! `firstFrameMs` (`performance.now()` when the first frame was presented),
//! and `error`; `#backend` and `#messages` show the same to a reader.

#![cfg(target_arch = "wasm32")]

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::Arc;

use cena_render::{Frame, Gpu, LoadSettings, RenderOptions, RenderTarget, SceneRenderer};
use cena_scene::{LoadOptions, Look, Scene};
use cena_source::Memory;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::JsFuture;

/// The scene drawn when the query names none: the demo, copied into
/// `web/dist/scenes/` by `scripts/build-web.sh`.
const DEMO: &str = "scenes/solar-system.xml";

/// The module's entry point: installs the panic hook and starts the page.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        let text = format!("panic: {info}");
        web_sys::console::error_1(&text.as_str().into());
        show_error(&text);
    }));
    wasm_bindgen_futures::spawn_local(async {
        if let Err(e) = run().await {
            web_sys::console::error_1(&e.as_str().into());
            show_error(&e);
        }
    });
}

/// What the query asks for.
struct Query {
    scene: String,
    time: f32,
    paused: bool,
    backends: wgpu::Backends,
}

impl Query {
    fn read() -> Result<Self, String> {
        let search = window().location().search().map_err(js)?;
        let params = web_sys::UrlSearchParams::new_with_str(&search).map_err(js)?;
        let time = match params.get("time") {
            Some(t) => t
                .parse()
                .map_err(|_| format!("?time={t}: expected a number of seconds"))?,
            None => 0.0,
        };
        let backends = match params.get("backend").as_deref() {
            None | Some("") | Some("auto") => {
                wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL
            }
            Some("webgpu") => wgpu::Backends::BROWSER_WEBGPU,
            Some("webgl2") | Some("webgl") => wgpu::Backends::GL,
            Some(other) => {
                return Err(format!(
                    "?backend={other}: expected webgpu, webgl2 or auto"
                ));
            }
        };
        Ok(Query {
            scene: params.get("scene").unwrap_or_else(|| DEMO.to_string()),
            time,
            paused: params.has("paused"),
            backends,
        })
    }
}

async fn run() -> Result<(), String> {
    let query = Query::read()?;
    let (scene, files) = fetch_scene(&query.scene).await?;
    for w in &scene.warnings {
        show_message(&w.to_string());
    }
    let canvas: web_sys::HtmlCanvasElement = document()
        .get_element_by_id("cena")
        .ok_or("the page has no <canvas id=\"cena\">")?
        .dyn_into()
        .map_err(|_| "#cena is not a canvas")?;
    let (width, height) = (scene.window.width.max(1), scene.window.height.max(1));
    canvas.set_width(width);
    canvas.set_height(height);

    let (gpu, surface) = start_gpu(query.backends, canvas).await?;
    let backend = match gpu.info.backend {
        wgpu::Backend::BrowserWebGpu => "webgpu",
        wgpu::Backend::Gl => "webgl2",
        other => return Err(format!("unexpected wgpu backend {other:?}")),
    };
    let adapter = adapter_name(&gpu.info);
    set_data("backend", backend);
    set_data("adapter", &adapter);
    if let Some(label) = document().get_element_by_id("backend") {
        let name = if backend == "webgpu" { "WebGPU" } else { "WebGL2" };
        label.set_text_content(Some(&format!("{name} · {adapter}")));
    }

    let caps = surface.get_capabilities(&gpu.adapter);
    let format = choose_format(&caps.formats).ok_or("the canvas offers no colour format")?;
    let mut config = surface
        .get_default_config(&gpu.adapter, width, height)
        .ok_or("the canvas surface is not supported by the adapter")?;
    config.format = format;
    config.present_mode = wgpu::PresentMode::AutoVsync;
    // As natively: copying in lets an unchanged sky be reused.
    config.usage =
        wgpu::TextureUsages::RENDER_ATTACHMENT | (caps.usages & wgpu::TextureUsages::COPY_DST);
    surface.configure(&gpu.device, &config);

    let settings = LoadSettings { keep_going: true };
    let renderer = SceneRenderer::new_from(&gpu, &scene, format, &settings, files)
        .map_err(|e| e.to_string())?;
    for w in renderer.warnings() {
        show_message(&w.to_string());
    }
    // `cena render`'s defaults with no flags: the dialect's look, the
    // adapter's default MSAA.
    let msaa = gpu.default_msaa();
    let options = RenderOptions {
        msaa: if gpu.supports_msaa(format, msaa) { msaa } else { 1 },
        ..RenderOptions::default()
    }
    .with_look(Look::for_dialect(scene.dialect).rules(scene.dialect));

    let app = App {
        gpu,
        surface,
        config,
        renderer,
        scene,
        options,
        query,
        started: now_ms(),
        frames: 0,
    };
    animate(app);
    Ok(())
}

/// Fetches the scene file and every model and texture it names into one
/// [`Memory`], then loads the scene from it; the renderer reads the models
/// and textures from the same memory. Paths in the memory are the URLs
/// relative to the page, so a file's URL is its path.
async fn fetch_scene(url: &str) -> Result<(Scene, Arc<dyn cena_source::Source>), String> {
    let path = PathBuf::from(url);
    let mut files = Memory::new();
    files.insert(&path, fetch(url).await?);
    // First pass: what the scene names (includes are not fetched yet).
    let names = {
        let probe = cena_scene::load_from(
            Arc::new(files.clone()),
            &path,
            &LoadOptions { check_files: false },
        )
        .map_err(|e| e.to_string())?;
        let mut names: Vec<PathBuf> = probe
            .meshes
            .iter()
            .chain(&probe.textures)
            .map(|f| f.path.clone())
            .collect();
        names.sort();
        names.dedup();
        names
    };
    // Every request in flight at once; a missing file stays missing, and
    // the second load reports it as it would on disk.
    let pending: Vec<(PathBuf, Option<js_sys::Promise>)> = names
        .into_iter()
        .map(|p| {
            let promise = url_of(&p).map(|u| window().fetch_with_str(&u));
            (p, promise)
        })
        .collect();
    for (p, promise) in pending {
        let Some(promise) = promise else { continue };
        match response_bytes(promise).await {
            Ok(Some(bytes)) => files.insert(&p, bytes),
            Ok(None) => {}
            Err(e) => show_message(&format!("{}: {e}", p.display())),
        }
    }
    let files: Arc<dyn cena_source::Source> = Arc::new(files);
    let scene = cena_scene::load_from(files.clone(), &path, &LoadOptions::default())
        .map_err(|e| e.to_string())?;
    Ok((scene, files))
}

/// The URL of a path the loader built (relative to the page), `/`-separated.
fn url_of(path: &Path) -> Option<String> {
    let s = path.to_str()?;
    Some(s.to_string())
}

async fn fetch(url: &str) -> Result<Vec<u8>, String> {
    response_bytes(window().fetch_with_str(url))
        .await?
        .ok_or_else(|| format!("{url}: not found"))
}

/// The body of a fetch, `None` on an HTTP error status (a missing file).
async fn response_bytes(promise: js_sys::Promise) -> Result<Option<Vec<u8>>, String> {
    let response: web_sys::Response = JsFuture::from(promise)
        .await
        .map_err(js)?
        .dyn_into()
        .map_err(js)?;
    if !response.ok() {
        return Ok(None);
    }
    let buffer = JsFuture::from(response.array_buffer().map_err(js)?)
        .await
        .map_err(js)?;
    Ok(Some(js_sys::Uint8Array::new(&buffer).to_vec()))
}

/// Instance (with WebGPU detection), canvas surface, adapter for that
/// surface, device. On WebGL2 the surface must exist before the adapter:
/// wgpu finds the GL adapter through the canvas's WebGL2 context.
async fn start_gpu(
    backends: wgpu::Backends,
    canvas: web_sys::HtmlCanvasElement,
) -> Result<(Gpu, wgpu::Surface<'static>), String> {
    let desc = wgpu::InstanceDescriptor {
        backends,
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    };
    let instance = wgpu::util::new_instance_with_webgpu_detection(desc).await;
    let surface = instance
        .create_surface(wgpu::SurfaceTarget::Canvas(canvas))
        .map_err(|e| format!("cannot draw into the canvas: {e}"))?;
    let adapter = instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: Some(&surface),
            ..Default::default()
        })
        .await
        .map_err(|e| format!("no {backends:?} adapter for the canvas: {e}"))?;
    // Awaited, not blocked on: on WebGPU the device comes by a promise.
    let gpu = Gpu::from_adapter_async(instance, adapter)
        .await
        .map_err(|e| e.to_string())?;
    Ok((gpu, surface))
}

/// The adapter's name for the page; Chrome's WebGPU often leaves the name
/// empty and says more in vendor, architecture and description.
fn adapter_name(info: &wgpu::AdapterInfo) -> String {
    let parts: Vec<&str> = [info.name.as_str(), info.driver.as_str(), info.driver_info.as_str()]
        .into_iter()
        .filter(|s| !s.is_empty())
        .collect();
    if parts.is_empty() {
        format!("{:?}", info.device_type)
    } else {
        parts.join(" · ")
    }
}

/// The native viewer's choice (`crates/cena/src/view/surface.rs`): a
/// non-sRGB 8-bit format, so shader values go out unconverted as in
/// `cena render`.
fn choose_format(offered: &[wgpu::TextureFormat]) -> Option<wgpu::TextureFormat> {
    use wgpu::TextureFormat as F;
    [F::Bgra8Unorm, F::Rgba8Unorm]
        .into_iter()
        .find(|f| offered.contains(f))
        .or_else(|| offered.iter().copied().find(|f| !f.is_srgb()))
        .or_else(|| offered.first().copied())
}

/// Everything a frame needs.
struct App {
    gpu: Gpu,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    renderer: SceneRenderer,
    scene: Scene,
    options: RenderOptions,
    query: Query,
    /// `performance.now()` when drawing started, for the running clock.
    started: f64,
    frames: u64,
}

impl App {
    fn time(&self) -> f32 {
        if self.query.paused {
            self.query.time
        } else {
            self.query.time + ((now_ms() - self.started) / 1000.0) as f32
        }
    }

    fn draw(&mut self) -> Result<(), String> {
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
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
        let camera = self.scene.camera;
        let aspect = self.config.width as f32 / self.config.height.max(1) as f32;
        let frame = Frame::from_scene_camera(&camera, aspect, self.time(), self.options);
        self.renderer
            .render(&self.gpu, &target, &self.scene, &frame)
            .map_err(|e| e.to_string())?;
        self.gpu.queue.present(texture);
        self.frames += 1;
        if self.frames == 1 {
            set_data("firstFrameMs", &format!("{:.0}", now_ms()));
        }
        set_data("frames", &self.frames.to_string());
        Ok(())
    }
}

/// Draws a frame on every `requestAnimationFrame` until one fails.
fn animate(app: App) {
    type Callback = Closure<dyn FnMut()>;
    let slot: Rc<RefCell<Option<Callback>>> = Rc::new(RefCell::new(None));
    let again = slot.clone();
    let mut app = app;
    *slot.borrow_mut() = Some(Closure::new(move || {
        if let Err(e) = app.draw() {
            show_error(&e);
            return;
        }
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

fn window() -> web_sys::Window {
    web_sys::window().expect("a browser window")
}

fn document() -> web_sys::Document {
    window().document().expect("a document")
}

fn now_ms() -> f64 {
    window().performance().map_or(0.0, |p| p.now())
}

fn js(e: JsValue) -> String {
    e.as_string()
        .or_else(|| js_sys::JSON::stringify(&e).ok().and_then(|s| s.as_string()))
        .unwrap_or_else(|| format!("{e:?}"))
}

fn set_data(key: &str, value: &str) {
    if let Some(body) = document().body() {
        let _ = body.dataset().set(key, value);
    }
}

/// A warning or note in `#messages` (and the console).
fn show_message(text: &str) {
    web_sys::console::warn_1(&text.into());
    if let Some(list) = document().get_element_by_id("messages") {
        let line = document().create_element("div").expect("a div");
        line.set_text_content(Some(text));
        let _ = list.append_child(&line);
    }
}

/// An error that stopped the page: in `#messages` and `dataset.error`.
fn show_error(text: &str) {
    set_data("error", text);
    if let Some(list) = document().get_element_by_id("messages") {
        let line = document().create_element("div").expect("a div");
        line.set_class_name("error");
        line.set_text_content(Some(text));
        let _ = list.append_child(&line);
    }
}

//! The window: winit's event loop, the wgpu surface, and one frame of
//! work per redraw (script events, hot reload, update, draw, screenshots).

use super::Viewer;
use super::edit::EditMode as _;
use super::edit::Editor;
use super::hot_reload::{self, FileWatcher};
use super::input_script::Script;
use super::present::{self, Begin, PresentMode, Presenter};
use anyhow::Context as _;
use cena_render::Offscreen;
use cena_render::{Gpu, LoadSettings, SceneRenderer};
use cena_scene::Scene;
use cena_view::{Screenshot, ViewerCore, clock::Clock, fps, surface};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow};
use winit::window::{Window, WindowId};

/// How the viewer was started.
#[derive(Debug, Clone)]
pub struct Settings {
    pub scene_path: PathBuf,
    pub frames: Option<u64>,
    pub screenshot: Option<PathBuf>,
    pub window_shot: Option<PathBuf>,
    pub script: Option<Script>,
    pub vsync: bool,
    pub present: PresentMode,
    pub report_fps: bool,
    pub time: f32,
    pub keep_going: bool,
    pub look: crate::cli_args::LookArgs,
    pub levers: crate::bench::Levers,
}

/// The winit application: settings until the window exists, then the
/// running viewer; any fatal error ends the loop and is returned by `run`.
pub struct App {
    settings: Settings,
    scene: Option<Scene>,
    running: Option<Running>,
    pub error: Option<anyhow::Error>,
}

pub(super) struct Running {
    pub window: Arc<Window>,
    /// The swap chain, or shared memory for a software adapter.
    presenter: Presenter,
    pub gpu: Gpu,
    pub renderer: SceneRenderer,
    /// The viewer and its egui, as in the browser.
    pub core: ViewerCore<Editor>,
    pub watcher: Option<FileWatcher>,
    capture: Option<Offscreen>,
    timer: Option<crate::gpu_timer::GpuTimer>,
    frame_times: Vec<f32>,
    /// Per timed frame, for `--report-fps`: the CPU's share (evaluation,
    /// preparation, encoding) and each GPU time that came back.
    cpu_times: Vec<fps::CpuTime>,
    gpu_times: Vec<std::time::Duration>,
    final_shot_taken: bool,
    pub(super) title: String,
}

impl App {
    pub fn new(settings: Settings, scene: Scene) -> Self {
        Self {
            settings,
            scene: Some(scene),
            running: None,
            error: None,
        }
    }

    fn fail(&mut self, event_loop: &ActiveEventLoop, e: anyhow::Error) {
        if self.error.is_none() {
            self.error = Some(e);
        }
        event_loop.exit();
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        let Some(scene) = self.scene.take() else {
            return;
        };
        match Running::start(event_loop, &self.settings, scene) {
            Ok(r) => self.running = Some(r),
            Err(e) => self.fail(event_loop, e),
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let Some(r) = self.running.as_mut() else {
            return;
        };
        let outcome = match event {
            WindowEvent::RedrawRequested => r.frame(&self.settings),
            other => r.input(&other),
        };
        if let Err(e) = outcome {
            self.fail(event_loop, e);
            return;
        }
        let Some(r) = self.running.as_mut() else {
            return;
        };
        if r.core.viewer.quit {
            if let Err(e) = r.finish(&self.settings) {
                self.fail(event_loop, e);
            }
            event_loop.exit();
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        event_loop.set_control_flow(ControlFlow::Poll);
        if let Some(r) = &self.running {
            r.window.request_redraw();
        }
    }
}

impl Running {
    fn start(event_loop: &ActiveEventLoop, s: &Settings, mut scene: Scene) -> anyhow::Result<Self> {
        scene.camera = s.look.camera(&scene)?;
        let file = s
            .scene_path
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let attrs = Window::default_attributes()
            .with_title(format!("cena · {file} (F1: help, Tab: inspector)"))
            .with_inner_size(winit::dpi::PhysicalSize::new(
                scene.window.width.max(1),
                scene.window.height.max(1),
            ));
        let window = Arc::new(
            event_loop
                .create_window(attrs)
                .context("cannot open the viewer window")?,
        );
        // GL needs the display when the instance is made, or its surfaces fail.
        let desc = wgpu::InstanceDescriptor::new_with_display_handle_from_env(Box::new(
            event_loop.owned_display_handle(),
        ));
        let instance = wgpu::Instance::new(desc);
        let surface = instance
            .create_surface(window.clone())
            .context("cannot draw into the window (no wgpu surface)")?;
        let gpu = Gpu::for_surface(instance, &surface)?;
        let presenter = choose_presenter(s, &gpu, &window, surface)?;
        let format = presenter.format();
        tracing::info!("{}", presenter.describe());
        let renderer = SceneRenderer::new(
            &gpu,
            &scene,
            format,
            &LoadSettings {
                keep_going: s.keep_going,
            },
        )?;
        let watcher = match FileWatcher::new(hot_reload::watch_list(&scene, &s.scene_path)) {
            Ok(w) => Some(w),
            Err(e) => {
                eprintln!("warning: {e:#}; edits will not reload");
                None
            }
        };
        let clock = Clock::new(s.time, s.frames.is_some() || s.script.is_some());
        let mut viewer = Viewer::new(s.scene_path.clone(), scene, &renderer, clock);
        viewer.options = s.levers.apply(s.look.options(&gpu, &viewer.scene));
        viewer.look = s.look.look_for(&viewer.scene);
        let (width, height) = presenter.size();
        let size = winit::dpi::PhysicalSize::new(width, height);
        let mut core = ViewerCore::new(&window, &gpu, format, size, viewer);
        // The panel's Frame section says how frames reach the window too.
        core.gpu_label = format!("{}; {}", core.gpu_label, presenter.describe());
        let timer = crate::gpu_timer::GpuTimer::new(&gpu);
        Ok(Self {
            window,
            presenter,
            gpu,
            renderer,
            core,
            watcher,
            capture: None,
            timer,
            frame_times: Vec::new(),
            cpu_times: Vec::new(),
            gpu_times: Vec::new(),
            final_shot_taken: false,
            title: String::new(),
        })
    }

    fn resize(&mut self, width: u32, height: u32) -> anyhow::Result<()> {
        if width == 0 || height == 0 {
            return Ok(());
        }
        self.presenter.resize(&self.gpu, width, height)?;
        self.core.resize(width, height);
        Ok(())
    }

    /// Window input, through the shared core (egui first, then the
    /// viewer); a resize also reconfigures the surface.
    fn input(&mut self, event: &WindowEvent) -> anyhow::Result<()> {
        self.core.window_event(&self.window, &self.renderer, event);
        if let WindowEvent::Resized(size) = event {
            self.resize(size.width, size.height)?;
        }
        Ok(())
    }

    /// One frame: script, reload, update, UI, draw, screenshots.
    fn frame(&mut self, s: &Settings) -> anyhow::Result<()> {
        let wall_dt = self.core.wall_dt(Instant::now());
        if let Some(script) = &s.script {
            super::scripted::apply(self, script)?;
        }
        self.poll_reload(Instant::now());
        self.sync_edits();
        self.core
            .update(&self.window, &self.gpu, &self.renderer, wall_dt);
        self.sync_edits();
        self.draw()?;
        for shot in std::mem::take(&mut self.core.viewer.screenshots) {
            let path = match shot {
                Screenshot::To(path) => path,
                Screenshot::Key => super::screenshot::timestamped_path(
                    &self.core.viewer.scene_path,
                    std::time::SystemTime::now(),
                ),
            };
            self.save_screenshot(&path)?;
        }
        let v = &self.core.viewer;
        if v.frames > 0 {
            self.frame_times.push(wall_dt);
            self.cpu_times.push(fps::CpuTime {
                eval: v.eval_time,
                prepare: v.stats.cpu_prepare,
                encode: v.stats.cpu_encode,
            });
        }
        self.core.end_frame();
        if s.frames.is_some_and(|n| self.core.viewer.frames >= n) {
            self.core.viewer.quit = true;
        }
        Ok(())
    }

    /// Reloads once a burst of file changes has settled; true if it did.
    pub(super) fn poll_reload(&mut self, now: Instant) -> bool {
        let Some(w) = self.watcher.as_mut() else {
            return false;
        };
        let Some(changed) = w.poll(now) else {
            return false;
        };
        if !self.core.viewer.edit_before_reload() {
            return true;
        }
        let files = hot_reload::reload(
            &mut self.core.viewer,
            &self.gpu,
            &mut self.renderer,
            &changed,
        );
        if let Some(w) = self.watcher.as_mut() {
            w.set_files(files);
        }
        true
    }

    fn draw(&mut self) -> anyhow::Result<()> {
        let frame = match self.presenter.begin()? {
            Begin::Draw(frame) => frame,
            Begin::Skip => return Ok(()),
            Begin::Reconfigure => {
                let size = self.window.inner_size();
                return self.resize(size.width, size.height);
            }
        };
        let target = self.presenter.target(&frame);
        let timed = self.timer.as_mut().is_some_and(|t| t.begin(&self.gpu));
        self.core.draw(&self.gpu, &mut self.renderer, &target)?;
        if let Some(t) = self.timer.as_mut() {
            if timed {
                t.end(&self.gpu);
            }
            // Each reading once: it comes back a frame or two late.
            if let Some(ms) = t.take_ms(&self.gpu) {
                self.core.viewer.gpu_ms = Some(ms);
                if self.core.viewer.frames > 0 {
                    self.gpu_times
                        .push(std::time::Duration::from_secs_f64(f64::from(ms) / 1e3));
                }
            }
        }
        self.presenter.finish(&self.gpu, &self.window, frame)
    }

    /// Draws the current frame again into a readable texture (with the
    /// overlay) and saves it as PNG, printing the path.
    pub(super) fn save_screenshot(&mut self, path: &std::path::Path) -> anyhow::Result<()> {
        let (w, h) = self.presenter.size();
        let window_format = self.presenter.format();
        let format = if Offscreen::can_read(window_format) {
            window_format
        } else {
            cena_render::OFFSCREEN_FORMAT
        };
        let reuse = self
            .capture
            .as_ref()
            .is_some_and(|c| c.width == w && c.height == h && c.format == format);
        if !reuse {
            self.capture = Some(Offscreen::with_format(&self.gpu, w, h, format)?);
        }
        let Some(capture) = self.capture.as_ref() else {
            return Ok(());
        };
        let target = capture.target();
        // Drawn again with this frame's view and options; the window's
        // frame counts stay as they were.
        let v = &self.core.viewer;
        self.renderer
            .render_instances(&self.gpu, &target, &v.scene, &v.instances, &v.frame())?;
        if format == window_format {
            self.core.paint_gui(&self.gpu, &target);
        }
        let img = capture.read(&self.gpu)?;
        crate::png_output::write_png_atomic(&img, path)?;
        println!("screenshot: {}", path.display());
        Ok(())
    }

    /// On the way out: the `--screenshot` of the last frame and the FPS report.
    fn finish(&mut self, s: &Settings) -> anyhow::Result<()> {
        self.presenter.flush()?;
        if let Some(path) = &s.window_shot {
            let img = present::shown(&mut self.presenter, &self.window)?;
            crate::png_output::write_png_atomic(&img, path)?;
            println!("window shot: {}", path.display());
        }
        if let Some(path) = &s.screenshot
            && !self.final_shot_taken
        {
            self.final_shot_taken = true;
            self.save_screenshot(path)?;
        }
        if s.report_fps {
            println!("{}", fps::fps_report(&self.frame_times));
            let v = &self.core.viewer;
            println!(
                "{}",
                fps::cpu_report(&self.cpu_times, v.instances.len(), &v.stats)
            );
            println!(
                "{}",
                cena_view::report::gpu_line(&self.gpu_times, self.timer.is_some()).0
            );
            println!("present: {}", self.presenter.describe());
            // The same last line as `cena bench`, for scripts that read either.
            if let Some(fps) = fps::median_fps(&self.frame_times) {
                println!("{fps:.1} fps");
            }
        }
        Ok(())
    }
}

/// The window's presenter: shared memory where `--present` (or, for
/// `auto`, a CPU adapter under X11) asks for it, else the swap chain. An
/// `auto` choice that fails to set up falls back to the swap chain with a
/// warning; an explicit `--present shared-memory` fails.
fn choose_presenter(
    s: &Settings,
    gpu: &Gpu,
    window: &Arc<Window>,
    surface: wgpu::Surface<'static>,
) -> anyhow::Result<Presenter> {
    let kind = gpu.adapter.get_info().device_type;
    if s.present.shared_memory(kind, present::display_of(window)) {
        match Presenter::shared(gpu, window, s.vsync) {
            Ok(p) => return Ok(p),
            Err(e) if s.present == PresentMode::Auto => {
                eprintln!("warning: {e:#}; presenting through the swap chain instead");
            }
            Err(e) => return Err(e),
        }
    }
    let size = window.inner_size();
    let config = surface::configuration(
        &surface,
        &gpu.adapter,
        (size.width, size.height),
        surface::present_mode(s.vsync),
    )
    .map_err(|e| match e {
        surface::NoConfiguration::NoFormat => anyhow::anyhow!(
            "the window surface offers no colour format (under Xvfb the screen must be \
             24-bit: xvfb-run -s \"-screen 0 1280x1024x24\")"
        ),
        surface::NoConfiguration::Unsupported => {
            anyhow::anyhow!("the window surface is not supported by the adapter")
        }
    })?;
    Ok(Presenter::surface(gpu, surface, config))
}

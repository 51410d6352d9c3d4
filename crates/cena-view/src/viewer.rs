//! The viewer's state and what input does to it, apart from the window:
//! the same methods serve the keyboard and mouse and an input script.

use crate::Extension;
use crate::camera::{CameraRig, Lens, Subject, View};
use crate::clock::Clock;
use crate::keymap::{self, Action, Key};
use crate::picking;
use cena_render::{Frame, FrameStats, RenderOptions, SceneRenderer};
use cena_scene::{Instance, Light, NodeId, Scene, Transform};
use glam::{Vec2, Vec3};
use std::collections::HashSet;
use std::path::PathBuf;

/// A mouse button as the viewer uses it (winit's, an input script's and
/// the browser's buttons all map to these).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Button {
    /// Turns the camera; a click picks.
    Left,
    /// Pans the orbit camera.
    Right,
    /// Pans the orbit camera, like the right button.
    Middle,
}

/// A screenshot asked for this frame; the app decides where it goes (the
/// browser has no files to write).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Screenshot {
    /// The F12 key: natively a timestamped file beside the scene.
    Key,
    /// A path an input script named.
    To(PathBuf),
}

/// A press shorter than this (pixels) is a click, not a drag.
const CLICK_SLOP: f32 = 4.0;

/// A model instance picked or followed: its node and index in the node's models.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InstanceRef {
    /// The group the model belongs to.
    pub node: NodeId,
    /// Its index among the group's `<model>`s.
    pub model: u32,
}

impl InstanceRef {
    /// The model an evaluated instance draws.
    pub fn of(i: &Instance) -> Self {
        Self {
            node: i.node,
            model: i.model,
        }
    }
}

#[derive(Debug, Clone, Copy)]
struct Press {
    button: Button,
    start: Vec2,
    last: Vec2,
    moved: bool,
}

/// Everything the window shows and the panel edits. `X` is what the
/// platform adds ([`Extension`]; `()` for none, as in the browser).
pub struct Viewer<X = ()> {
    /// The scene's file (its name heads the panel); in a browser, the name
    /// the page gave it.
    pub scene_path: PathBuf,
    /// The scene on screen.
    pub scene: Scene,
    /// The scene's lights as edited live in the panel.
    pub lights: Vec<Light>,
    /// The orbit, free-fly and follow cameras.
    pub camera: CameraRig,
    /// Scene time.
    pub clock: Clock,
    /// What the keys toggle (wireframe, axes, lighting, …) and the look.
    pub options: RenderOptions,
    /// The look `options` carries (the dialect's, `--look`, or the panel's).
    pub look: cena_scene::Look,
    /// The inspector panel is open (Tab).
    pub show_panel: bool,
    /// The help overlay is open (F1).
    pub show_help: bool,
    /// The drawing's size in physical pixels, for the lens and the mouse.
    pub viewport: Vec2,
    /// The model last picked (a click, the panel's tree).
    pub selected: Option<InstanceRef>,
    /// The model the follow camera follows.
    pub follow: Option<InstanceRef>,
    /// The last reload's error (`file:line:col: ...`), shown until fixed.
    pub error: Option<String>,
    /// Warnings of the current scene and renderer, for the panel.
    pub warnings: Vec<String>,
    /// The last frame's counts and CPU times, from the renderer.
    pub stats: FrameStats,
    /// GPU time of a recent frame (timestamp queries), where measurable.
    pub gpu_ms: Option<f32>,
    /// CPU time of the last frame's scene evaluation.
    pub eval_time: std::time::Duration,
    /// Smoothed wall-clock frame time in seconds.
    pub frame_time: f32,
    /// Frames drawn so far (the first is frame 0).
    pub frames: u64,
    /// Esc or the window's close: the app ends the loop.
    pub quit: bool,
    /// Screenshots asked for this frame (F12 or a script), for the app.
    pub screenshots: Vec<Screenshot>,
    /// Completed reload attempts, good or bad (scripts wait on it).
    pub reloads: u64,
    /// This frame's instances, evaluated at `clock.time`.
    pub instances: Vec<Instance>,
    /// What the platform adds (natively, edit mode's session).
    pub edit: X,
    /// The scene moved to another file (save as): the app's file watcher
    /// must be remade.
    pub rewatch: bool,
    /// How the scene's evaluation is shared between threads (remade on reload).
    eval_plan: cena_scene::EvalPlan,
    held: HashSet<Key>,
    press: Option<Press>,
    /// Where the pointer is, in physical pixels from the top left.
    pub pointer: Vec2,
}

/// The scene camera as a view and lens.
fn home(scene: &Scene) -> (View, Lens) {
    let c = &scene.camera;
    (
        View {
            eye: c.position,
            target: c.look_at,
            up: c.up,
        },
        Lens {
            fov_y_deg: c.fov_deg,
            near: c.near,
            far: c.far,
        },
    )
}

/// How far the scene reaches from the look-at point, for free-fly speed.
fn scene_radius(scene: &Scene, renderer: &SceneRenderer, target: Vec3) -> f32 {
    let r = scene
        .world_transforms(0.0)
        .iter()
        .filter_map(|i| renderer.world_sphere(i))
        .map(|(c, r)| (c - target).length() + r)
        .fold(0.0f32, f32::max);
    if r > 0.0 {
        r
    } else {
        (scene.camera.position - target).length().max(1.0)
    }
}

impl<X: Extension> Viewer<X> {
    /// The viewer of a scene, with the camera at the scene's and the
    /// renderer's warnings listed; `renderer` must be the scene's (the
    /// camera's reach comes from its bounding spheres).
    pub fn new(scene_path: PathBuf, scene: Scene, renderer: &SceneRenderer, clock: Clock) -> Self {
        let (view, lens) = home(&scene);
        let radius = scene_radius(&scene, renderer, view.target);
        let viewport = Vec2::new(scene.window.width as f32, scene.window.height as f32);
        let mut warnings: Vec<String> = scene.warnings.iter().map(|w| w.to_string()).collect();
        warnings.extend(renderer.warnings().iter().map(|w| w.to_string()));
        Self {
            scene_path,
            lights: scene.lights.clone(),
            camera: CameraRig::new(view, lens, radius),
            clock,
            look: cena_scene::Look::for_dialect(scene.dialect),
            options: RenderOptions::default()
                .with_look(cena_scene::Look::for_dialect(scene.dialect).rules(scene.dialect)),
            show_panel: false,
            show_help: false,
            viewport,
            selected: None,
            follow: None,
            error: None,
            warnings,
            stats: FrameStats::default(),
            gpu_ms: None,
            eval_time: std::time::Duration::ZERO,
            frame_time: 0.0,
            frames: 0,
            quit: false,
            screenshots: Vec::new(),
            reloads: 0,
            instances: Vec::new(),
            edit: X::default(),
            rewatch: false,
            eval_plan: scene.eval_plan(None),
            scene,
            held: HashSet::new(),
            press: None,
            pointer: Vec2::ZERO,
        }
    }

    /// A key went down (`pressed`) or up. Repeats of a held key are ignored
    /// so toggles do not flicker.
    pub fn key(&mut self, key: Key, pressed: bool, renderer: &SceneRenderer) {
        if keymap::is_motion_key(key) {
            if pressed {
                self.held.insert(key);
            } else {
                self.held.remove(&key);
            }
            return;
        }
        if !pressed {
            return;
        }
        if let Some(action) = keymap::action_for(key) {
            self.act(action, renderer);
        }
    }

    /// Forgets held keys (the window lost focus: their releases won't come).
    pub fn release_all(&mut self) {
        self.held.clear();
        self.press = None;
    }

    /// Carries out a key's action (also the panel's buttons and scripts).
    pub fn act(&mut self, action: Action, renderer: &SceneRenderer) {
        if X::action(self, action) {
            return;
        }
        let o = &mut self.options;
        match action {
            Action::ToggleWireframe => o.wireframe = !o.wireframe,
            Action::ToggleAxes => o.axes = !o.axes,
            Action::TogglePaths => o.curves = !o.curves,
            Action::ToggleNormals => o.normals = !o.normals,
            Action::ToggleBounds => o.bounds = !o.bounds,
            Action::ToggleLighting => o.lighting = !o.lighting,
            Action::TogglePause => self.clock.toggle_pause(),
            Action::FasterTime => self.clock.faster(),
            Action::SlowerTime => self.clock.slower(),
            Action::StepBack => self.clock.step(-1),
            Action::StepForward => self.clock.step(1),
            Action::Screenshot => self.screenshots.push(Screenshot::Key),
            Action::ToggleHelp => self.show_help = !self.show_help,
            Action::TogglePanel => self.show_panel = !self.show_panel,
            Action::CycleCamera => {
                let target = self.follow_candidate();
                let subject = target.and_then(|t| self.subject(t, renderer));
                let before = self.camera.mode();
                self.camera.cycle(subject);
                if self.camera.mode() == crate::camera::Mode::Follow {
                    self.follow = target;
                }
                if before != self.camera.mode() {
                    println!("camera: {}", self.camera.mode().label());
                }
            }
            Action::ResetCamera => self.camera.reset(),
            // Edit mode is the app's (an Extension); without one they do nothing.
            Action::ToggleEditMode | Action::CycleTool => {}
            Action::Quit => self.quit = true,
        }
    }

    /// What `C` follows: the picked model, else the first animated one,
    /// else the first model.
    fn follow_candidate(&self) -> Option<InstanceRef> {
        if self.selected.is_some() {
            return self.selected;
        }
        let animated = |i: &&Instance| {
            let mut node = Some(i.node);
            while let Some(id) = node {
                let Some(n) = self.scene.nodes.get(id.0 as usize) else {
                    return false;
                };
                if n.transforms.iter().any(|t| {
                    matches!(
                        t,
                        Transform::RotateTimed { .. } | Transform::CatmullRom { .. }
                    )
                }) {
                    return true;
                }
                node = n.parent;
            }
            false
        };
        self.instances
            .iter()
            .find(animated)
            .or(self.instances.first())
            .map(InstanceRef::of)
    }

    fn subject(&self, r: InstanceRef, renderer: &SceneRenderer) -> Option<Subject> {
        let i = self.instances.iter().find(|i| InstanceRef::of(i) == r)?;
        let (centre, radius) = renderer.world_sphere(i)?;
        Some(Subject { centre, radius })
    }

    /// Starts following a model (the panel's "follow" button).
    pub fn follow_instance(&mut self, r: InstanceRef, renderer: &SceneRenderer) {
        if let Some(s) = self.subject(r, renderer) {
            self.follow = Some(r);
            self.camera.follow(s);
        }
    }

    /// Points the orbit camera at a node's models (the panel's tree).
    pub fn focus_node(&mut self, node: NodeId, renderer: &SceneRenderer) {
        let spheres: Vec<(Vec3, f32)> = self
            .instances
            .iter()
            .filter(|i| self.is_under(i.node, node))
            .filter_map(|i| renderer.world_sphere(i))
            .collect();
        let Some(&(first, _)) = spheres.first() else {
            return;
        };
        let centre = spheres.iter().map(|s| s.0).sum::<Vec3>() / spheres.len() as f32;
        let radius = spheres
            .iter()
            .map(|(c, r)| (*c - centre).length() + r)
            .fold(0.0f32, f32::max)
            .max((first - centre).length());
        self.camera.focus(centre, radius);
    }

    fn is_under(&self, mut node: NodeId, ancestor: NodeId) -> bool {
        loop {
            if node == ancestor {
                return true;
            }
            match self.scene.nodes.get(node.0 as usize).and_then(|n| n.parent) {
                Some(p) => node = p,
                None => return false,
            }
        }
    }

    /// The pointer moved to `pos`: a held button drags the camera.
    pub fn pointer_moved(&mut self, pos: Vec2) {
        let delta = pos - self.pointer;
        self.pointer = pos;
        if X::pointer_moved(self, pos) {
            return;
        }
        let Some(p) = &mut self.press else { return };
        p.last = pos;
        if (pos - p.start).length() > CLICK_SLOP {
            p.moved = true;
        }
        match p.button {
            Button::Left => self.camera.drag_rotate(delta, self.viewport),
            Button::Right | Button::Middle => self.camera.drag_pan(delta, self.viewport),
        }
    }

    /// A mouse button went down or up; a left press and release that did
    /// not move is a click, which picks.
    pub fn button(&mut self, button: Button, pressed: bool, renderer: &SceneRenderer) {
        if X::button(self, button, pressed) {
            return;
        }
        if pressed {
            self.press = Some(Press {
                button,
                start: self.pointer,
                last: self.pointer,
                moved: false,
            });
            return;
        }
        let Some(p) = self.press.take() else { return };
        if p.button == button && button == Button::Left && !p.moved {
            self.click(p.last, renderer);
        }
    }

    /// The wheel turned by `lines` (positive: away from the user).
    pub fn scroll(&mut self, lines: f32) {
        self.camera.scroll(lines);
    }

    /// Picks the model under a pixel and says which on stdout.
    pub fn click(&mut self, pos: Vec2, renderer: &SceneRenderer) {
        let (origin, dir) = self.camera.ray(pos, self.viewport);
        let spheres = self
            .instances
            .iter()
            .enumerate()
            .filter_map(|(k, i)| renderer.world_sphere(i).map(|(c, r)| (k, c, r)));
        let hit = picking::pick(origin, dir, spheres).map(|k| InstanceRef::of(&self.instances[k]));
        self.selected = hit;
        if let Some(r) = hit {
            X::selected(self, r.node);
        }
        match hit {
            Some(r) => println!("picked: {}", self.describe(r)),
            None => println!("picked: nothing"),
        }
    }

    /// `group path, model N (file)` for the panel and the pick message.
    pub fn describe(&self, r: InstanceRef) -> String {
        let path = picking::node_path(&self.scene, r.node);
        let file = self
            .scene
            .nodes
            .get(r.node.0 as usize)
            .and_then(|n| n.models.get(r.model as usize))
            .and_then(|m| self.scene.meshes.get(m.mesh.0 as usize))
            .map_or("?", |f| f.written.as_str());
        format!("{path} · model {} ({file})", r.model + 1)
    }

    /// Advances time and the camera by one frame.
    pub fn update(&mut self, wall_dt: f32, renderer: &SceneRenderer) {
        let dt = self.clock.frame_dt(wall_dt);
        if self.frames > 0 {
            self.clock.advance(dt);
        }
        self.frame_time = if self.frame_time == 0.0 {
            wall_dt
        } else {
            self.frame_time * 0.9 + wall_dt * 0.1
        };
        let start = web_time::Instant::now();
        self.scene
            .world_transforms_parallel(self.clock.time, &self.eval_plan, &mut self.instances);
        self.eval_time = start.elapsed();
        let subject = self.follow.and_then(|r| self.subject(r, renderer));
        if subject.is_none() {
            self.follow = None;
        }
        self.camera.update(&keymap::motion(&self.held), dt, subject);
    }

    /// This frame's camera, time, options and lights for the renderer.
    pub fn frame(&self) -> Frame<'_> {
        let view = self.camera.view();
        let lens = self.camera.lens;
        Frame {
            view: view.matrix(),
            proj: lens.matrix(self.viewport.x / self.viewport.y.max(1.0)),
            eye: view.eye,
            near: lens.near,
            far: lens.far,
            time: self.clock.time,
            options: self.options,
            lights: Some(&self.lights),
        }
    }

    /// Shows a newly read scene (a reload, or the edited document), keeping
    /// the camera and the picks that still exist.
    pub fn adopt_scene(&mut self, scene: Scene, renderer: &SceneRenderer) {
        let (view, lens) = home(&scene);
        let radius = scene_radius(&scene, renderer, view.target);
        self.camera.set_home(view, lens, radius);
        self.lights = scene.lights.clone();
        self.warnings = scene.warnings.iter().map(|w| w.to_string()).collect();
        self.warnings
            .extend(renderer.warnings().iter().map(|w| w.to_string()));
        self.eval_plan = scene.eval_plan(None);
        self.scene = scene;
        // Handles of the old scene may not exist in the new one.
        self.scene
            .world_transforms_parallel(self.clock.time, &self.eval_plan, &mut self.instances);
        let exists = |r: &Option<InstanceRef>, v: &[Instance]| {
            r.is_some_and(|r| v.iter().any(|i| InstanceRef::of(i) == r))
        };
        if !exists(&self.selected, &self.instances) {
            self.selected = None;
        }
        if !exists(&self.follow, &self.instances) {
            self.follow = None;
        }
    }

    /// Shows a different scene (a file dropped on the page, another demo):
    /// the camera goes to the new scene's, the picks and the extension's
    /// state start afresh and time starts at `clock`. The panel, the help
    /// overlay, the viewport and the key toggles stay as they were.
    /// `renderer` must be the new scene's.
    pub fn set_scene(
        &mut self,
        scene_path: PathBuf,
        scene: Scene,
        renderer: &SceneRenderer,
        clock: Clock,
    ) {
        let mut next = Self::new(scene_path, scene, renderer, clock);
        let (old, new) = (&self.options, &mut next.options);
        new.wireframe = old.wireframe;
        new.axes = old.axes;
        new.curves = old.curves;
        new.normals = old.normals;
        new.bounds = old.bounds;
        new.lighting = old.lighting;
        next.show_panel = self.show_panel;
        next.show_help = self.show_help;
        next.viewport = self.viewport;
        next.frames = self.frames;
        *self = next;
    }
}

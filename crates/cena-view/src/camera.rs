//! The viewer's cameras: orbit (default), free-fly and follow, with smooth
//! switching between them.
//!
//! Every mode starts from the view on screen at the moment of the switch,
//! and anything that would still move the view (following a model
//! elsewhere, going back to the scene camera with `H`) is blended over a
//! short transition, so the picture never jumps.

mod basis;
mod follow;
mod free_fly;
mod orbit;

pub use basis::UpFrame;
pub use follow::Follow;
pub use free_fly::FreeFly;
pub use orbit::Orbit;

use glam::{Mat4, Vec2, Vec3, Vec4};

/// Seconds a mode switch, reset or focus takes to blend.
const TRANSITION: f32 = 0.4;

/// Where the camera is and what it looks at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Where the camera is.
    pub eye: Vec3,
    /// The point it looks at.
    pub target: Vec3,
    /// Which way is up on screen.
    pub up: Vec3,
}

impl View {
    /// The view matrix; degenerate inputs (eye on target, up along the view
    /// line) are nudged so it never holds NaN.
    pub fn matrix(&self) -> Mat4 {
        let dir = (self.target - self.eye).try_normalize().unwrap_or(-Vec3::Z);
        let mut up = self.up.try_normalize().unwrap_or(Vec3::Y);
        if dir.cross(up).length_squared() < 1e-8 {
            up = if dir.y.abs() < 0.9 { Vec3::Y } else { Vec3::Z };
        }
        glam::camera::rh::view::look_to_mat4(self.eye, dir, up)
    }

    /// Camera right and up unit vectors as seen on screen.
    pub fn right_up(&self) -> (Vec3, Vec3) {
        let m = self.matrix();
        (m.row(0).truncate(), m.row(1).truncate())
    }

    fn lerp(&self, other: &View, t: f32) -> View {
        View {
            eye: self.eye.lerp(other.eye, t),
            target: self.target.lerp(other.target, t),
            up: self.up.lerp(other.up, t),
        }
    }
}

/// The lens: vertical field of view and clip planes, from the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lens {
    /// Vertical field of view in degrees.
    pub fov_y_deg: f32,
    /// Near clipping distance.
    pub near: f32,
    /// Far clipping distance.
    pub far: f32,
}

impl Lens {
    /// The vertical field of view in radians.
    pub fn fov_y(&self) -> f32 {
        self.fov_y_deg.clamp(1.0, 179.0).to_radians()
    }

    /// Depth in [0, 1] as wgpu expects; bad clip planes are repaired
    /// rather than panicking inside glam.
    pub fn matrix(&self, aspect: f32) -> Mat4 {
        let near = if self.near > 0.0 { self.near } else { 0.1 };
        let far = if self.far > near {
            self.far
        } else {
            near * 1000.0
        };
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        glam::camera::rh::proj::directx::perspective(self.fov_y(), aspect, near, far)
    }
}

/// Movement keys held this frame, each −1, 0 or 1 (or in between for scripts).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// W/↑ positive, S/↓ negative.
    pub forward: f32,
    /// D/→ positive, A/← negative.
    pub right: f32,
    /// E positive, Q negative.
    pub up: f32,
    /// Shift.
    pub fast: bool,
}

/// Which controller drives the view.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Turns about a look-at point (the default).
    Orbit,
    /// Flies through the scene with the movement keys.
    FreeFly,
    /// Stays behind a moving model.
    Follow,
}

impl Mode {
    /// The mode as the panel and stdout name it.
    pub fn label(self) -> &'static str {
        match self {
            Mode::Orbit => "orbit",
            Mode::FreeFly => "free-fly",
            Mode::Follow => "follow",
        }
    }
}

/// A model to follow: its world-space bounding-sphere centre and radius now.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Subject {
    /// Its bounding sphere's centre.
    pub centre: Vec3,
    /// Its bounding sphere's radius.
    pub radius: f32,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Active {
    Orbit(Orbit),
    FreeFly(FreeFly),
    Follow(Follow),
}

/// The viewer's camera: the active controller plus the blend from the last
/// switch.
#[derive(Debug, Clone, PartialEq)]
pub struct CameraRig {
    active: Active,
    home: View,
    /// The lens every mode shares.
    pub lens: Lens,
    /// Scene size, for the free-fly speed.
    scene_radius: f32,
    blend: Option<(View, f32)>,
}

impl CameraRig {
    /// Starts in orbit mode at the scene's camera.
    pub fn new(home: View, lens: Lens, scene_radius: f32) -> Self {
        Self {
            active: Active::Orbit(Orbit::from_view(&home)),
            home,
            lens,
            scene_radius: scene_radius.max(1e-3),
            blend: None,
        }
    }

    /// Which camera is active.
    pub fn mode(&self) -> Mode {
        match self.active {
            Active::Orbit(_) => Mode::Orbit,
            Active::FreeFly(_) => Mode::FreeFly,
            Active::Follow(_) => Mode::Follow,
        }
    }

    /// The view on screen, including any blend in progress.
    pub fn view(&self) -> View {
        let now = self.controller_view();
        match self.blend {
            Some((from, t)) => {
                let s = (t / TRANSITION).clamp(0.0, 1.0);
                from.lerp(&now, s * s * (3.0 - 2.0 * s))
            }
            None => now,
        }
    }

    fn controller_view(&self) -> View {
        match &self.active {
            Active::Orbit(o) => o.view(),
            Active::FreeFly(f) => f.view(),
            Active::Follow(f) => f.view(),
        }
    }

    /// Projection times view for a drawing `aspect` (width / height) wide.
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        self.lens.matrix(aspect) * self.view().matrix()
    }

    fn switch(&mut self, next: Active) {
        let from = self.view();
        self.active = next;
        self.blend = Some((from, 0.0));
    }

    /// `C`: orbit → free-fly → follow (when there is a subject) → orbit.
    pub fn cycle(&mut self, subject: Option<Subject>) {
        let now = self.view();
        match (self.mode(), subject) {
            (Mode::Orbit, _) => self.switch(Active::FreeFly(FreeFly::from_view(
                &now,
                self.scene_radius * 0.5,
            ))),
            (Mode::FreeFly, Some(s)) => self.follow(s),
            (Mode::FreeFly, None) | (Mode::Follow, _) => {
                self.switch(Active::Orbit(Orbit::from_view(&now)))
            }
        }
    }

    /// Starts following a model from wherever the camera is.
    pub fn follow(&mut self, subject: Subject) {
        let now = self.view();
        self.switch(Active::Follow(Follow::from_view(
            &now,
            subject.centre,
            subject.radius,
        )));
    }

    /// `H`: back to the scene's camera, in orbit mode.
    pub fn reset(&mut self) {
        self.switch(Active::Orbit(Orbit::from_view(&self.home)));
    }

    /// Replaces the scene camera (after a reload) without moving the view.
    pub fn set_home(&mut self, home: View, lens: Lens, scene_radius: f32) {
        self.home = home;
        self.lens = lens;
        self.scene_radius = scene_radius.max(1e-3);
    }

    /// Orbits around a point at a distance that shows a sphere of `radius`.
    pub fn focus(&mut self, centre: Vec3, radius: f32) {
        let now = self.view();
        let dir = (now.eye - now.target).try_normalize().unwrap_or(Vec3::Z);
        let distance = radius.max(1e-3) / (self.lens.fov_y() * 0.5).sin() * 1.2;
        let view = View {
            eye: centre + dir * distance,
            target: centre,
            up: now.up,
        };
        self.switch(Active::Orbit(Orbit::from_view(&view)));
    }

    /// Left drag.
    pub fn drag_rotate(&mut self, delta: Vec2, viewport: Vec2) {
        match &mut self.active {
            Active::Orbit(o) => o.rotate_drag(delta, viewport),
            Active::FreeFly(f) => f.look_drag(delta, viewport),
            Active::Follow(f) => f.rotate_drag(delta, viewport),
        }
    }

    /// Right or middle drag; free-fly and follow have nothing to pan, so it
    /// turns them like a left drag.
    pub fn drag_pan(&mut self, delta: Vec2, viewport: Vec2) {
        let fov = self.lens.fov_y();
        match &mut self.active {
            Active::Orbit(o) => o.pan_drag(delta, viewport, fov),
            _ => self.drag_rotate(delta, viewport),
        }
    }

    /// Wheel lines, positive away from the user.
    pub fn scroll(&mut self, lines: f32) {
        match &mut self.active {
            Active::Orbit(o) => o.zoom(lines),
            Active::FreeFly(f) => f.scroll(lines),
            Active::Follow(f) => f.zoom(lines),
        }
    }

    /// Advances held-key motion, the follow chase and the blend by `dt`
    /// seconds. A follow camera whose subject vanished (after a reload)
    /// falls back to orbit.
    pub fn update(&mut self, motion: &Motion, dt: f32, subject: Option<Subject>) {
        match (&mut self.active, subject) {
            (Active::Orbit(o), _) => o.update(motion, dt),
            (Active::FreeFly(f), _) => f.update(motion, dt),
            (Active::Follow(f), Some(s)) => f.update(s.centre, motion, dt),
            (Active::Follow(_), None) => {
                let now = self.view();
                self.switch(Active::Orbit(Orbit::from_view(&now)));
            }
        }
        if let Some((_, t)) = &mut self.blend {
            *t += dt;
            if *t >= TRANSITION {
                self.blend = None;
            }
        }
    }

    /// A world-space ray through a window pixel, for picking.
    pub fn ray(&self, pixel: Vec2, viewport: Vec2) -> (Vec3, Vec3) {
        let ndc = Vec2::new(
            pixel.x / viewport.x.max(1.0) * 2.0 - 1.0,
            1.0 - pixel.y / viewport.y.max(1.0) * 2.0,
        );
        let inv = self.view_proj(viewport.x / viewport.y.max(1.0)).inverse();
        let p = |z: f32| {
            let h = inv * Vec4::new(ndc.x, ndc.y, z, 1.0);
            h.truncate() / h.w
        };
        let (near, far) = (p(0.0), p(1.0));
        (near, (far - near).normalize_or_zero())
    }
}

#[cfg(test)]
mod tests;

//! The orbit camera of the course engines: the eye sits on a sphere around
//! a look-at point. Dragging turns the world under the mouse, the wheel
//! zooms, and a right or middle drag slides the look-at point.

use super::basis::{MAX_PITCH, UpFrame};
use super::{Motion, View};
use glam::{Vec2, Vec3};

/// Radians turned per pixel of drag, scaled by viewport height so the same
/// gesture turns the same amount in any window size (half a turn per height).
const DRAG_TURN_PER_HEIGHT: f32 = std::f32::consts::PI;
/// Radians per second while a turn key is held.
const KEY_TURN_RATE: f32 = std::f32::consts::FRAC_PI_2;
/// Distance factor per wheel line.
const ZOOM_PER_LINE: f32 = 0.9;

/// Orbit state: look-at point, angles and distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orbit {
    /// The scene's up and the angles' zero.
    pub frame: UpFrame,
    /// The look-at point it turns about.
    pub target: Vec3,
    /// Turn about up, radians.
    pub yaw: f32,
    /// Elevation, radians, within the pole limit.
    pub pitch: f32,
    /// Distance from the target.
    pub radius: f32,
}

impl Orbit {
    /// Starts from an existing view, so the first frame shows exactly it.
    pub fn from_view(view: &View) -> Self {
        let frame = UpFrame::new(view.up);
        let offset = view.eye - view.target;
        let (yaw, pitch) = frame.angles(offset);
        let radius = offset.length().max(1e-3);
        Self {
            frame,
            target: view.target,
            yaw,
            pitch: pitch.clamp(-MAX_PITCH, MAX_PITCH),
            radius,
        }
    }

    /// Where the camera is.
    pub fn eye(&self) -> Vec3 {
        self.target + self.frame.direction(self.yaw, self.pitch) * self.radius
    }

    /// The camera as eye, target and up.
    pub fn view(&self) -> View {
        View {
            eye: self.eye(),
            target: self.target,
            up: self.frame.up,
        }
    }

    /// Left drag: turns the world with the mouse (drag right and the near
    /// side of the scene moves right; drag down and it moves down).
    pub fn rotate_drag(&mut self, delta: Vec2, viewport: Vec2) {
        let k = DRAG_TURN_PER_HEIGHT / viewport.y.max(1.0);
        self.yaw -= delta.x * k;
        self.pitch = (self.pitch + delta.y * k).clamp(-MAX_PITCH, MAX_PITCH);
    }

    /// Right/middle drag: the point under the mouse at the look-at depth
    /// follows the mouse.
    pub fn pan_drag(&mut self, delta: Vec2, viewport: Vec2, fov_y: f32) {
        let per_pixel = 2.0 * self.radius * (fov_y * 0.5).tan() / viewport.y.max(1.0);
        let view = self.view();
        let (right, up) = view.right_up();
        self.target += (-right * delta.x + up * delta.y) * per_pixel;
    }

    /// Positive lines (wheel away from the user) move closer.
    pub fn zoom(&mut self, lines: f32) {
        self.radius = (self.radius * ZOOM_PER_LINE.powf(lines)).clamp(1e-3, 1e7);
    }

    /// Held keys: A/D and ←/→ turn around the up axis, W/S and ↑/↓ tilt,
    /// Q/E zoom out and in.
    pub fn update(&mut self, motion: &Motion, dt: f32) {
        let turn = KEY_TURN_RATE * dt * if motion.fast { 3.0 } else { 1.0 };
        self.yaw += motion.right * turn;
        self.pitch = (self.pitch + motion.forward * turn).clamp(-MAX_PITCH, MAX_PITCH);
        if motion.up != 0.0 {
            self.zoom(motion.up * dt * 10.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn start() -> Orbit {
        Orbit::from_view(&View {
            eye: Vec3::new(0.0, 0.0, 10.0),
            target: Vec3::ZERO,
            up: Vec3::Y,
        })
    }

    #[test]
    fn from_view_reproduces_the_view() {
        let v = View {
            eye: Vec3::new(5.0, 3.0, -2.0),
            target: Vec3::new(1.0, 1.0, 1.0),
            up: Vec3::Y,
        };
        let o = Orbit::from_view(&v);
        assert!(
            (o.eye() - v.eye).length() < 1e-4,
            "eye {} != {}",
            o.eye(),
            v.eye
        );
        assert_eq!(o.target, v.target);
    }

    #[test]
    fn drag_keeps_distance_and_turns_the_world_with_the_mouse() {
        let mut o = start();
        // A half-height drag to the right is a quarter turn.
        o.rotate_drag(Vec2::new(256.0, 0.0), Vec2::new(512.0, 512.0));
        let eye = o.eye();
        assert!((eye.length() - 10.0).abs() < 1e-4);
        // The camera went to -X, so a point near it on +Z appears to the right.
        assert!(
            (eye - Vec3::new(-10.0, 0.0, 0.0)).length() < 1e-3,
            "eye {eye}"
        );
        // Dragging down lifts the eye.
        o.rotate_drag(Vec2::new(0.0, 50.0), Vec2::new(512.0, 512.0));
        assert!(o.eye().y > 0.0);
    }

    #[test]
    fn pitch_stops_short_of_the_pole() {
        let mut o = start();
        o.rotate_drag(Vec2::new(0.0, 1e5), Vec2::new(512.0, 512.0));
        assert!(o.pitch <= MAX_PITCH);
        assert!(o.eye().is_finite());
    }

    #[test]
    fn zoom_moves_along_the_view_line() {
        let mut o = start();
        o.zoom(1.0);
        assert!((o.eye() - Vec3::new(0.0, 0.0, 9.0)).length() < 1e-4);
        o.zoom(-2.0);
        assert!(o.radius > 10.0);
    }

    #[test]
    fn pan_moves_eye_and_target_together() {
        let mut o = start();
        let before = o.eye() - o.target;
        o.pan_drag(Vec2::new(100.0, 0.0), Vec2::new(512.0, 512.0), 1.0);
        // Dragging right slides the camera left (-X seen from +Z).
        assert!(o.target.x < 0.0, "target {}", o.target);
        assert!(((o.eye() - o.target) - before).length() < 1e-4);
    }

    #[test]
    fn keys_turn_at_a_fixed_rate() {
        let mut o = start();
        let m = Motion {
            right: 1.0,
            ..Motion::default()
        };
        o.update(&m, 1.0);
        assert!((o.yaw - std::f32::consts::FRAC_PI_2).abs() < 1e-5);
    }
}

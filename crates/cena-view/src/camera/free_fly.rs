//! First-person flight: WASD moves in the look direction, Q/E down and up,
//! Shift flies faster, and a left drag turns the head.

use super::basis::{MAX_PITCH, UpFrame};
use super::{Motion, View};
use glam::{Vec2, Vec3};

/// A drag of one viewport height turns the head by this many radians.
const LOOK_PER_HEIGHT: f32 = std::f32::consts::PI * 0.75;
/// Shift multiplies the speed by this.
const FAST: f32 = 4.0;

/// The free-fly camera: WASD/QE move, a drag looks around.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeFly {
    /// The scene's up and the angles' zero.
    pub frame: UpFrame,
    /// Where the camera is.
    pub eye: Vec3,
    /// Heading about up, radians.
    pub yaw: f32,
    /// Elevation, radians, within the pole limit.
    pub pitch: f32,
    /// World units per second, from the scene's size.
    pub speed: f32,
    /// How far ahead the reported look-at point lies, so switching back to
    /// orbit turns around what was in front at the same distance.
    pub focus: f32,
}

impl FreeFly {
    /// A free-fly camera where `view` is, looking where it looks, moving `speed` world units a second.
    pub fn from_view(view: &View, speed: f32) -> Self {
        let frame = UpFrame::new(view.up);
        let (yaw, pitch) = frame.angles(view.target - view.eye);
        Self {
            frame,
            eye: view.eye,
            yaw,
            pitch: pitch.clamp(-MAX_PITCH, MAX_PITCH),
            speed: speed.max(1e-3),
            focus: (view.target - view.eye).length().max(1e-3),
        }
    }

    /// The unit vector it looks along.
    pub fn forward(&self) -> Vec3 {
        self.frame.direction(self.yaw, self.pitch)
    }

    /// The camera as eye, target and up.
    pub fn view(&self) -> View {
        View {
            eye: self.eye,
            target: self.eye + self.forward() * self.focus,
            up: self.frame.up,
        }
    }

    /// Drag right looks right, drag down looks down.
    pub fn look_drag(&mut self, delta: Vec2, viewport: Vec2) {
        let k = LOOK_PER_HEIGHT / viewport.y.max(1.0);
        self.yaw -= delta.x * k;
        self.pitch = (self.pitch - delta.y * k).clamp(-MAX_PITCH, MAX_PITCH);
    }

    /// The wheel changes the flying speed, since there is nothing to zoom to.
    pub fn scroll(&mut self, lines: f32) {
        self.speed = (self.speed * 1.25f32.powf(lines)).clamp(1e-3, 1e7);
    }

    /// Moves by `motion` over `dt` seconds.
    pub fn update(&mut self, motion: &Motion, dt: f32) {
        let forward = self.forward();
        let right = forward.cross(self.frame.up).normalize();
        let step = self.speed * dt * if motion.fast { FAST } else { 1.0 };
        self.eye +=
            (forward * motion.forward + right * motion.right + self.frame.up * motion.up) * step;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn start() -> FreeFly {
        FreeFly::from_view(
            &View {
                eye: Vec3::new(0.0, 0.0, 10.0),
                target: Vec3::ZERO,
                up: Vec3::Y,
            },
            2.0,
        )
    }

    #[test]
    fn from_view_keeps_eye_and_target() {
        let f = start();
        let v = f.view();
        assert!((v.eye - Vec3::new(0.0, 0.0, 10.0)).length() < 1e-5);
        assert!(v.target.length() < 1e-4, "target {}", v.target);
    }

    #[test]
    fn wasd_qe_move_relative_to_the_look_direction() {
        let mut f = start();
        let fwd = Motion {
            forward: 1.0,
            ..Motion::default()
        };
        f.update(&fwd, 1.0);
        assert!(
            (f.eye - Vec3::new(0.0, 0.0, 8.0)).length() < 1e-4,
            "eye {}",
            f.eye
        );
        let strafe = Motion {
            right: 1.0,
            fast: true,
            ..Motion::default()
        };
        f.update(&strafe, 0.5);
        // Looking along -Z, right is +X; Shift is four times faster.
        assert!(
            (f.eye - Vec3::new(4.0, 0.0, 8.0)).length() < 1e-4,
            "eye {}",
            f.eye
        );
        let up = Motion {
            up: -1.0,
            ..Motion::default()
        };
        f.update(&up, 1.0);
        assert!((f.eye.y + 2.0).abs() < 1e-4);
    }

    #[test]
    fn mouse_look_turns_without_moving() {
        let mut f = start();
        f.look_drag(Vec2::new(0.0, -100.0), Vec2::new(400.0, 400.0));
        assert!(f.forward().y > 0.0, "dragging up looks up");
        f.look_drag(Vec2::new(1e4, 0.0), Vec2::new(400.0, 400.0));
        assert!((f.eye - Vec3::new(0.0, 0.0, 10.0)).length() < 1e-6);
        assert!((f.forward().length() - 1.0).abs() < 1e-5);
    }

    #[test]
    fn look_right_turns_towards_the_right_vector() {
        let mut f = start();
        f.look_drag(Vec2::new(10.0, 0.0), Vec2::new(400.0, 400.0));
        assert!(f.forward().x > 0.0, "forward {}", f.forward());
    }
}

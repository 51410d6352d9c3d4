//! Third-person follow: the camera trails a (possibly animated) model.
//!
//! The look-at point is the model's centre every frame, so the model stays
//! at the centre of the screen; only the eye lags behind, chasing a point
//! at a fixed offset from the model, which reads as "trailing" when the
//! model moves. Dragging and the wheel change that offset like an orbit.

use super::basis::{MAX_PITCH, UpFrame};
use super::{Motion, View};
use glam::{Vec2, Vec3};

/// Seconds for the eye to close ~63% of the gap to where it should be.
const LAG: f32 = 0.25;

/// The follow camera: an orbit about a moving model that keeps its angles as the model moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Follow {
    /// The scene's up and the angles' zero.
    pub frame: UpFrame,
    /// The followed model's centre at the last update.
    pub target: Vec3,
    /// Where the camera is.
    pub eye: Vec3,
    /// Turn about up, radians.
    pub yaw: f32,
    /// Elevation, radians, within the pole limit.
    pub pitch: f32,
    /// Distance to the model's centre.
    pub distance: f32,
}

impl Follow {
    /// Starts where the camera is, looking at the model; the distance is
    /// kept within a few model radii so a far-away start glides in close.
    pub fn from_view(view: &View, target: Vec3, model_radius: f32) -> Self {
        let frame = UpFrame::new(view.up);
        let offset = view.eye - target;
        let (yaw, pitch) = if offset.length() > 1e-6 {
            frame.angles(offset)
        } else {
            (0.0, 0.3)
        };
        let r = model_radius.max(1e-3);
        Self {
            frame,
            target,
            eye: view.eye,
            yaw,
            pitch: pitch.clamp(-MAX_PITCH, MAX_PITCH),
            distance: offset.length().clamp(2.5 * r, 8.0 * r),
        }
    }

    /// Where the eye is heading: the offset from the model's centre.
    pub fn desired_eye(&self) -> Vec3 {
        self.target + self.frame.direction(self.yaw, self.pitch) * self.distance
    }

    /// The camera as eye, target and up.
    pub fn view(&self) -> View {
        View {
            eye: self.eye,
            target: self.target,
            up: self.frame.up,
        }
    }

    /// A drag turns the camera about the model.
    pub fn rotate_drag(&mut self, delta: Vec2, viewport: Vec2) {
        let k = std::f32::consts::PI / viewport.y.max(1.0);
        self.yaw -= delta.x * k;
        self.pitch = (self.pitch + delta.y * k).clamp(-MAX_PITCH, MAX_PITCH);
    }

    /// The wheel zooms in (positive) or out.
    pub fn zoom(&mut self, lines: f32) {
        self.distance = (self.distance * 0.9f32.powf(lines)).clamp(1e-3, 1e7);
    }

    /// Moves the look-at to the model's new centre and lets the eye chase
    /// its offset point; the frame-rate independent factor keeps fixed-step
    /// and wall-clock runs alike.
    pub fn update(&mut self, target: Vec3, motion: &Motion, dt: f32) {
        self.yaw += motion.right * std::f32::consts::FRAC_PI_2 * dt;
        self.pitch = (self.pitch + motion.forward * std::f32::consts::FRAC_PI_2 * dt)
            .clamp(-MAX_PITCH, MAX_PITCH);
        self.target = target;
        let k = 1.0 - (-dt.max(0.0) / LAG).exp();
        self.eye += (self.desired_eye() - self.eye) * k;
        // Never let the lagging eye sit on the target (look-at would be undefined).
        if (self.eye - self.target).length() < 1e-4 {
            self.eye = self.desired_eye();
        }
    }
}

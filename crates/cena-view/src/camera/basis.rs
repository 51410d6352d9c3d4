//! Spherical angles around an arbitrary "up" axis.
//!
//! Scenes may declare any up vector, so orbit and free-fly angles are
//! measured in a frame built from it instead of assuming +Y. For the usual
//! up = +Y the frame is (Z, X, Y), which makes yaw 0 look along −Z from +Z,
//! the same convention as the course engines' `alpha`/`beta` angles.

use glam::Vec3;

/// An orthonormal frame whose third axis is the scene's up vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpFrame {
    /// Yaw 0 direction.
    pub a: Vec3,
    /// Yaw 90° direction.
    pub b: Vec3,
    /// The up axis.
    pub up: Vec3,
}

impl UpFrame {
    /// Builds the frame; a zero or non-finite up falls back to +Y so a bad
    /// scene value never produces NaN matrices.
    pub fn new(up: Vec3) -> Self {
        let up = up.try_normalize().unwrap_or(Vec3::Y);
        let seed = if up.z.abs() < 0.9 { Vec3::Z } else { Vec3::X };
        let a = (seed - up * up.dot(seed)).normalize();
        let b = up.cross(a);
        Self { a, b, up }
    }

    /// Unit direction for yaw and pitch in radians.
    pub fn direction(&self, yaw: f32, pitch: f32) -> Vec3 {
        let (sy, cy) = yaw.sin_cos();
        let (sp, cp) = pitch.sin_cos();
        (self.a * cy + self.b * sy) * cp + self.up * sp
    }

    /// Yaw and pitch of a direction (the inverse of [`Self::direction`]);
    /// a zero vector gives (0, 0).
    pub fn angles(&self, dir: Vec3) -> (f32, f32) {
        let Some(d) = dir.try_normalize() else {
            return (0.0, 0.0);
        };
        let pitch = d.dot(self.up).clamp(-1.0, 1.0).asin();
        let yaw = d.dot(self.b).atan2(d.dot(self.a));
        (yaw, pitch)
    }
}

/// Highest pitch the controllers allow, so the view never looks straight
/// along the up vector (where look-at has no defined roll).
pub const MAX_PITCH: f32 = 89.0 * std::f32::consts::PI / 180.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn y_up_frame_matches_course_angles() {
        let f = UpFrame::new(Vec3::Y);
        assert!((f.direction(0.0, 0.0) - Vec3::Z).length() < 1e-6);
        assert!((f.direction(std::f32::consts::FRAC_PI_2, 0.0) - Vec3::X).length() < 1e-6);
        assert!((f.direction(0.0, std::f32::consts::FRAC_PI_2) - Vec3::Y).length() < 1e-6);
    }

    #[test]
    fn angles_invert_direction_for_any_up() {
        for up in [Vec3::Y, Vec3::Z, Vec3::new(1.0, 2.0, -0.5), Vec3::ZERO] {
            let f = UpFrame::new(up);
            for (yaw, pitch) in [(0.3, 0.2), (-2.0, -1.0), (3.0, 1.2)] {
                let (y2, p2) = f.angles(f.direction(yaw, pitch));
                assert!(
                    (y2 - yaw).abs() < 1e-4 && (p2 - pitch).abs() < 1e-4,
                    "up {up}: ({yaw}, {pitch}) came back as ({y2}, {p2})"
                );
            }
        }
    }
}

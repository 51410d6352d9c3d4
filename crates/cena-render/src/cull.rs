//! Bounding spheres and the view frustum: the maths that decides whether
//! an instance can be seen, shared by the per-frame choice (`choose.rs`)
//! and the renderer's picking and follow camera. No GPU and no renderer
//! state, so every other module may use it.

use glam::{Mat4, Vec3, Vec4};

/// A sphere through a matrix: the centre moves, the radius grows by the
/// largest axis scale (so non-uniform scales stay conservative).
pub(crate) fn world_sphere(world: &Mat4, center: Vec3, radius: f32) -> (Vec3, f32) {
    let c = world.transform_point3(center);
    // The square root of the largest square: the largest length, exactly
    // (the root is monotonic and correctly rounded), for one root, not three.
    let s = world
        .x_axis
        .truncate()
        .length_squared()
        .max(world.y_axis.truncate().length_squared())
        .max(world.z_axis.truncate().length_squared())
        .sqrt();
    (c, radius * s)
}

/// The six planes (xyz normal pointing in, w offset) of a depth-0..1
/// projection, from the rows of the matrix.
pub(crate) fn frustum_planes(m: &Mat4) -> [Vec4; 6] {
    let r = [m.row(0), m.row(1), m.row(2), m.row(3)];
    let norm = |p: Vec4| p / p.truncate().length().max(1e-20);
    [
        norm(r[3] + r[0]),
        norm(r[3] - r[0]),
        norm(r[3] + r[1]),
        norm(r[3] - r[1]),
        norm(r[2]),
        norm(r[3] - r[2]),
    ]
}

/// False only when the sphere is wholly outside one plane.
pub(crate) fn sphere_visible(planes: &[Vec4; 6], c: Vec3, r: f32) -> bool {
    planes.iter().all(|p| p.truncate().dot(c) + p.w >= -r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frustum_keeps_what_is_in_front_and_drops_what_is_behind() {
        let view = crate::frame::look_at(Vec3::new(0.0, 0.0, 10.0), Vec3::ZERO, Vec3::Y);
        let proj = crate::frame::perspective(60.0, 1.0, 1.0, 100.0);
        let planes = frustum_planes(&(proj * view));
        assert!(sphere_visible(&planes, Vec3::ZERO, 1.0));
        assert!(!sphere_visible(&planes, Vec3::new(0.0, 0.0, 20.0), 1.0));
        assert!(!sphere_visible(&planes, Vec3::new(100.0, 0.0, 0.0), 1.0));
        assert!(sphere_visible(&planes, Vec3::new(0.0, 0.0, 9.5), 1.0));
        assert!(!sphere_visible(&planes, Vec3::new(0.0, 0.0, 11.5), 1.0));
        assert!(!sphere_visible(&planes, Vec3::new(0.0, 0.0, -200.0), 1.0));
    }

    #[test]
    fn a_scaled_sphere_grows_by_its_largest_axis() {
        let m = Mat4::from_scale_rotation_translation(
            Vec3::new(1.0, 3.0, 2.0),
            glam::Quat::IDENTITY,
            Vec3::new(5.0, 0.0, 0.0),
        );
        let (c, r) = world_sphere(&m, Vec3::ZERO, 2.0);
        assert_eq!(c, Vec3::new(5.0, 0.0, 0.0));
        assert!((r - 6.0).abs() < 1e-6, "{r}");
    }
}

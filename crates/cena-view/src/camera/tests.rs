use super::*;

fn rig() -> CameraRig {
    CameraRig::new(
        View {
            eye: Vec3::new(0.0, 2.0, 10.0),
            target: Vec3::ZERO,
            up: Vec3::Y,
        },
        Lens {
            fov_y_deg: 60.0,
            near: 1.0,
            far: 1000.0,
        },
        10.0,
    )
}

fn to_ndc(m: Mat4, p: Vec3) -> Vec3 {
    let h = m * p.extend(1.0);
    h.truncate() / h.w
}

fn close(a: View, b: View) -> bool {
    (a.eye - b.eye).length() < 1e-3 && (a.target - b.target).length() < 1e-3
}

#[test]
fn starts_at_the_scene_camera_with_the_target_in_the_centre() {
    let r = rig();
    let ndc = to_ndc(r.view_proj(1.0), Vec3::ZERO);
    assert!(ndc.truncate().length() < 1e-5, "target at {ndc}");
    assert!((0.0..=1.0).contains(&ndc.z), "depth {}", ndc.z);
}

#[test]
fn switching_modes_never_jumps() {
    let mut r = rig();
    let no_keys = Motion::default();
    r.drag_rotate(Vec2::new(40.0, 10.0), Vec2::new(512.0, 512.0));
    for _ in 0..3 {
        let before = r.view();
        r.cycle(None);
        assert!(
            close(before, r.view()),
            "{:?}: {before:?} became {:?}",
            r.mode(),
            r.view()
        );
        r.update(&no_keys, 1.0, None);
        assert!(close(before, r.view()), "{:?} drifted", r.mode());
    }
}

#[test]
fn cycle_visits_follow_only_with_a_subject() {
    let mut r = rig();
    r.cycle(None);
    assert_eq!(r.mode(), Mode::FreeFly);
    r.cycle(None);
    assert_eq!(r.mode(), Mode::Orbit);
    let s = Subject {
        centre: Vec3::new(3.0, 0.0, 0.0),
        radius: 1.0,
    };
    r.cycle(Some(s));
    r.cycle(Some(s));
    assert_eq!(r.mode(), Mode::Follow);
    r.cycle(Some(s));
    assert_eq!(r.mode(), Mode::Orbit);
}

#[test]
fn follow_keeps_a_moving_subject_at_the_screen_centre() {
    let mut r = rig();
    let dt = 1.0 / 60.0;
    let at = |t: f32| Vec3::new(20.0 * t.cos(), 1.0, 20.0 * t.sin());
    r.follow(Subject {
        centre: at(0.0),
        radius: 1.0,
    });
    for frame in 1..600 {
        let t = frame as f32 * dt;
        let s = Subject {
            centre: at(t),
            radius: 1.0,
        };
        r.update(&Motion::default(), dt, Some(s));
        if frame as f32 * dt > TRANSITION {
            let ndc = to_ndc(r.view_proj(1.5), s.centre);
            assert!(
                ndc.truncate().length() < 1e-3,
                "frame {frame}: subject at ndc {ndc}"
            );
            // The eye trails by about speed × lag (20 units/s × 0.25 s)
            // beyond the follow distance (at most 8 radii): it keeps up.
            let d = (r.view().eye - s.centre).length();
            assert!((2.0..=14.0).contains(&d), "frame {frame}: distance {d}");
        }
    }
}

#[test]
fn follow_falls_back_to_orbit_when_the_subject_vanishes() {
    let mut r = rig();
    r.follow(Subject {
        centre: Vec3::X,
        radius: 1.0,
    });
    r.update(&Motion::default(), 0.1, None);
    assert_eq!(r.mode(), Mode::Orbit);
}

#[test]
fn reset_blends_back_home() {
    let mut r = rig();
    let home = r.view();
    r.drag_rotate(Vec2::new(200.0, 0.0), Vec2::new(512.0, 512.0));
    r.scroll(3.0);
    let moved = r.view();
    r.reset();
    assert!(
        close(moved, r.view()),
        "reset must start from the current view"
    );
    r.update(&Motion::default(), TRANSITION / 2.0, None);
    assert!(!close(moved, r.view()) && !close(home, r.view()));
    r.update(&Motion::default(), TRANSITION, None);
    assert!(close(home, r.view()), "ended at {:?}", r.view());
}

#[test]
fn focus_frames_the_sphere() {
    let mut r = rig();
    r.focus(Vec3::new(5.0, 5.0, 5.0), 2.0);
    r.update(&Motion::default(), 1.0, None);
    let v = r.view();
    assert!((v.target - Vec3::new(5.0, 5.0, 5.0)).length() < 1e-4);
    let m = r.view_proj(1.0);
    let edge = to_ndc(m, v.target + r.view().right_up().1 * 2.0);
    assert!(
        edge.y > 0.5 && edge.y < 1.0,
        "sphere top at ndc y {}",
        edge.y
    );
}

#[test]
fn ray_through_the_centre_hits_the_target() {
    let r = rig();
    let (o, d) = r.ray(Vec2::new(256.0, 256.0), Vec2::new(512.0, 512.0));
    let to_target = (Vec3::ZERO - o).normalize();
    assert!(d.dot(to_target) > 0.9999, "dir {d}, expected {to_target}");
    let (_, d2) = r.ray(Vec2::new(500.0, 256.0), Vec2::new(512.0, 512.0));
    assert!(d2.x > 0.3, "a ray to the right edge points right: {d2}");
}

#[test]
fn degenerate_inputs_give_finite_matrices() {
    let v = View {
        eye: Vec3::ONE,
        target: Vec3::ONE,
        up: Vec3::ZERO,
    };
    assert!(v.matrix().is_finite());
    let l = Lens {
        fov_y_deg: 0.0,
        near: -1.0,
        far: -5.0,
    };
    assert!(l.matrix(0.0).is_finite());
}

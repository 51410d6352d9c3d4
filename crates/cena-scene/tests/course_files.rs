//! Every official course scene loads, and what it says is what we parsed.

use cena_scene::{Dialect, LightKind, LoadOptions, Scene, Transform};
use glam::Vec3;

fn load(name: &str) -> Option<Scene> {
    let course = cena_testkit::course()?;
    let phase = &name[5..6];
    let path = course.join(format!("test_files_phase_{phase}")).join(name);
    let opts = LoadOptions { check_files: false };
    Some(cena_scene::load_with(&path, &opts).unwrap_or_else(|e| panic!("{}", e.render())))
}

#[test]
fn every_course_file_loads() {
    let Some(course) = cena_testkit::course() else {
        return;
    };
    let mut count = 0;
    for phase in 1..=4 {
        let dir = course.join(format!("test_files_phase_{phase}"));
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "xml") {
                let s = cena_scene::load_with(&path, &LoadOptions { check_files: false })
                    .unwrap_or_else(|e| panic!("{}", e.render()));
                assert_eq!(s.dialect, Dialect::World);
                assert_eq!(
                    (s.window.width, s.window.height),
                    (512, 512),
                    "{}",
                    path.display()
                );
                assert!(
                    !s.world_transforms(0.0).is_empty(),
                    "{} has no instances",
                    path.display()
                );
                count += 1;
            }
        }
    }
    assert_eq!(count, 17, "expected 17 course scenes");
}

#[test]
fn test_1_1_camera() {
    let Some(s) = load("test_1_1.xml") else {
        return;
    };
    assert_eq!(s.camera.position, Vec3::new(5.0, -2.0, 3.0));
    assert_eq!(s.camera.look_at, Vec3::ZERO);
    assert_eq!(s.camera.up, Vec3::Y);
    assert_eq!(
        (s.camera.fov_deg, s.camera.near, s.camera.far),
        (60.0, 1.0, 1000.0)
    );
    assert_eq!(s.meshes.len(), 1);
    assert_eq!(s.meshes[0].written, "cone_1_2_4_3.3d");
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    assert_eq!(s.sources.len(), 1);
}

#[test]
fn test_1_4_far_plane_and_test_1_5_two_models_share_nothing() {
    let Some(s) = load("test_1_4.xml") else {
        return;
    };
    assert_eq!(s.camera.far, 3.5);
    let Some(s) = load("test_1_5.xml") else {
        return;
    };
    let inst = s.world_transforms(0.0);
    assert_eq!(inst.len(), 2);
    assert_ne!(inst[0].mesh, inst[1].mesh);
}

#[test]
fn test_2_3_stray_character_is_a_warning_and_order_is_kept() {
    let Some(s) = load("test_2_3.xml") else {
        return;
    };
    assert_eq!(s.warnings.len(), 1, "{:?}", s.warnings);
    let w = &s.warnings[0];
    assert_eq!(w.span.line, 37, "{w}");
    assert!(w.message.contains("stray text `>`"), "{w}");
    // The cone's group rotates then scales, in that order.
    let cone = s.nodes.iter().find(|n| n.transforms.len() == 2).unwrap();
    assert!(matches!(
        cone.transforms[0],
        Transform::Rotate {
            angle_deg: 90.0,
            ..
        }
    ));
    assert_eq!(
        cone.transforms[1],
        Transform::Scale(Vec3::new(0.1, 0.3, 0.1))
    );
    // One sphere file used twice gets one id.
    assert_eq!(s.meshes.len(), 2);
}

#[test]
fn test_2_4_spaces_around_equals_and_rotation_order() {
    let Some(s) = load("test_2_4.xml") else {
        return;
    };
    let inst = s.world_transforms(0.0);
    assert_eq!(inst.len(), 7);
    // rotate 45 about Y then translate 3.5 on X, under translate 1 on Y.
    let p = inst[0].world.transform_point3(Vec3::ZERO);
    let d = 3.5 / 2f32.sqrt();
    assert!((p - Vec3::new(d, 1.0, -d)).length() < 1e-5, "{p}");
    for (i, inst) in inst.iter().enumerate() {
        let angle = (45.0 * (i + 1) as f32).to_radians();
        let want = Vec3::new(3.5 * angle.cos(), 1.0, -3.5 * angle.sin());
        let got = inst.world.transform_point3(Vec3::ZERO);
        assert!((got - want).length() < 1e-4, "box {i}: {got} vs {want}");
    }
}

#[test]
fn test_3_1_curve_points_and_timed_rotation() {
    let Some(s) = load("test_3_1.xml") else {
        return;
    };
    let outer = &s.nodes[s.roots[0].0 as usize];
    assert_eq!(
        outer.transforms,
        vec![Transform::RotateTimed {
            period: 3.0,
            axis: Vec3::Y
        }]
    );
    let inner = &s.nodes[outer.children[0].0 as usize];
    let Transform::CatmullRom {
        points,
        period,
        align,
        fixed_up: false,
    } = &inner.transforms[0]
    else {
        panic!("expected a curve first, got {:?}", inner.transforms[0]);
    };
    assert_eq!(*period, 10.0);
    assert!(*align);
    assert_eq!(
        points,
        &vec![
            Vec3::new(0.0, 0.0, 4.0),
            Vec3::new(4.0, 0.0, 0.0),
            Vec3::new(0.0, 0.0, -4.0),
            Vec3::new(-4.0, 10.0, 0.0)
        ]
    );
    assert!(matches!(
        inner.transforms[1],
        Transform::Rotate {
            angle_deg: -90.0,
            ..
        }
    ));
    assert_eq!(inner.transforms[2], Transform::Scale(Vec3::splat(0.5)));
    let curves = s.curves(0.75);
    assert_eq!(curves.len(), 1);
    assert_eq!(curves[0].control, *points);
    assert_eq!(curves[0].points.len(), cena_scene::CURVE_SAMPLES);
}

#[test]
fn phase_4_lights_and_materials() {
    let Some(s) = load("test_4_1.xml") else {
        return;
    };
    assert_eq!(s.lights.len(), 1);
    assert_eq!(
        s.lights[0].kind,
        LightKind::Directional {
            direction: Vec3::new(1.0, 0.7, 0.5)
        }
    );
    assert_eq!(s.lights[0].diffuse, Vec3::ONE);
    let m = s.world_transforms(0.0)[0].material;
    assert_eq!(m.diffuse, Vec3::new(200.0, 200.0, 0.0) / 255.0);
    assert_eq!(m.ambient, Vec3::new(50.0, 50.0, 0.0) / 255.0);

    let Some(s) = load("test_4_2.xml") else {
        return;
    };
    assert_eq!(s.world_transforms(0.0)[0].material.emissive, Vec3::X);

    let Some(s) = load("test_4_3.xml") else {
        return;
    };
    let kinds: Vec<_> = s.lights.iter().map(|l| l.kind).collect();
    assert_eq!(
        kinds,
        vec![
            LightKind::Point {
                position: Vec3::new(2.0, 2.0, -2.0)
            },
            LightKind::Point {
                position: Vec3::new(-2.0, 2.0, 2.0)
            }
        ]
    );
    let inst = s.world_transforms(0.0);
    let cone = inst[1].material;
    assert_eq!(cone.shininess, 128.0);
    assert_eq!(cone.specular, Vec3::ONE);
    assert!((cone.diffuse - Vec3::new(0.0, 87.0, 184.0) / 255.0).length() < 1e-6);
    for i in &inst {
        for c in [
            i.material.diffuse,
            i.material.ambient,
            i.material.specular,
            i.material.emissive,
        ] {
            assert!(c.min_element() >= 0.0 && c.max_element() <= 1.0, "{c}");
        }
    }

    let Some(s) = load("test_4_5.xml") else {
        return;
    };
    assert_eq!(
        s.lights[0].kind,
        LightKind::Spot {
            position: Vec3::new(0.0, 2.0, 4.0),
            direction: Vec3::new(0.0, -2.0, -4.0),
            cutoff_deg: 10.0,
            exponent: 0.0
        }
    );
}

#[test]
fn test_4_6_textures_and_the_empty_transform() {
    let Some(s) = load("test_4_6.xml") else {
        return;
    };
    let names: Vec<&str> = s.textures.iter().map(|t| t.written.as_str()).collect();
    assert_eq!(
        names,
        [
            "relva.jpg",
            "cone.jpg",
            "earth.jpg",
            "teapot.jpg",
            "box.jpg"
        ]
    );
    let root = &s.nodes[s.roots[0].0 as usize];
    let plane = &s.nodes[root.children[0].0 as usize];
    assert!(
        plane.transforms.is_empty(),
        "the empty <transform> gives no transforms"
    );
    let inst = s.world_transforms(0.0);
    assert_eq!(inst[0].world, glam::Mat4::IDENTITY);
    assert_eq!(inst[0].texture, Some(cena_scene::TextureId(0)));
    // The box is scaled then translated: its origin lands at 0.2 × (2.5, 1, -2.5).
    let p = inst[4].world.transform_point3(Vec3::ZERO);
    assert!((p - Vec3::new(0.5, 0.2, -0.5)).length() < 1e-6, "{p}");
    // With file checks on, the textures exist (they ship with the course).
    assert!(
        s.textures.iter().all(|t| t.path.is_file()),
        "{:?}",
        s.textures
    );
}

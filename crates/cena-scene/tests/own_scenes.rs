//! Our own scenes in `scenes/tests/`: every element and attribute of the
//! 2021 dialect, and the `<world>` extensions.

use cena_scene::{Culling, Dialect, LightKind, Material, Scene, Skybox, Transform};
use glam::Vec3;

fn load(rel: &str) -> Scene {
    let path = cena_testkit::workspace_root()
        .join("scenes/tests")
        .join(rel);
    cena_scene::load(&path).unwrap_or_else(|e| panic!("{}", e.render()))
}

fn node<'a>(s: &'a Scene, name: &str) -> &'a cena_scene::Node {
    s.nodes
        .iter()
        .find(|n| n.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no node named {name}"))
}

#[test]
fn full_2021_scene_structure() {
    let s = load("2021/full.xml");
    assert_eq!(s.dialect, Dialect::Scene2021);
    // The one slip in the file: a <translate> written after <models>; and
    // the note that the <color> state replaces ambR/diffR (said once).
    assert_eq!(s.warnings.len(), 2, "{:#?}", s.warnings);
    assert_eq!(s.warnings[0].span.line, 41);
    assert!(
        s.warnings[0].message.contains("after <models>"),
        "{}",
        s.warnings[0]
    );
    assert_eq!((s.warnings[1].span.line, s.warnings[1].span.col), (34, 16));
    assert!(
        s.warnings[1].message.contains("GL_COLOR_MATERIAL"),
        "{}",
        s.warnings[1]
    );
    // The 2021 engine's orbit camera (α = 0, β = 0.5 rad, radius 150) and window.
    assert_eq!(s.camera, cena_scene::Camera::ORBIT_2021);
    let p = s.camera.position;
    assert!((p.length() - 150.0).abs() < 1e-4, "{p}");
    assert!((p.y - 150.0 * 0.5f32.sin()).abs() < 1e-4, "{p}");
    assert!(
        (p.z - 150.0 * 0.5f32.cos()).abs() < 1e-4 && p.x == 0.0,
        "{p}"
    );
    assert_eq!((s.window.width, s.window.height), (1366, 768));
    // Two top-level groups.
    assert_eq!(s.roots.len(), 2);
    assert_eq!(
        s.nodes[s.roots[1].0 as usize].name.as_deref(),
        Some("second root")
    );
    // Sources: the scene and its include.
    assert_eq!(s.sources.len(), 2);
    assert!(s.sources[1].ends_with("parts/moon.xml"));
}

#[test]
fn full_2021_transforms_in_order_with_defaults() {
    let s = load("2021/full.xml");
    let sun = node(&s, "sun");
    assert_eq!(
        sun.transforms,
        vec![
            Transform::RotateTimed {
                period: 20.0,
                axis: Vec3::Y
            },
            Transform::Scale(Vec3::splat(2.0)),
            // Written after <models>: still the group's, missing y is 0.
            Transform::Translate(Vec3::new(1.0, 0.0, 2.0)),
        ]
    );
    let earth = node(&s, "earth");
    let Transform::CatmullRom {
        points,
        period,
        align,
        fixed_up: true,
    } = &earth.transforms[0]
    else {
        panic!("{:?}", earth.transforms);
    };
    assert_eq!((*period, *align, points.len()), (12.0, true, 4));
    assert_eq!(points[1], Vec3::new(0.0, 0.0, -10.0));
    assert_eq!(
        earth.transforms[1],
        Transform::Rotate {
            angle_deg: 23.5,
            axis: Vec3::Z
        }
    );
    assert_eq!(
        node(&s, "second root").transforms,
        vec![Transform::Translate(Vec3::new(50.0, 0.0, 0.0))]
    );
}

#[test]
fn full_2021_include_splices_groups_in_place() {
    let s = load("2021/full.xml");
    let earth = node(&s, "earth");
    let names: Vec<_> = earth
        .children
        .iter()
        .map(|c| s.nodes[c.0 as usize].name.as_deref().unwrap_or_default())
        .collect();
    assert_eq!(names, ["moon", "moon 2"]);
    // ../sphere.3d from parts/ is the same file as sphere.3d: one mesh id.
    let moon = node(&s, "moon");
    assert_eq!(moon.models[0].mesh, node(&s, "sun").models[0].mesh);
    assert_eq!(s.meshes.len(), 2, "{:?}", s.meshes);
    let moon2 = node(&s, "moon 2");
    let tex = moon2.models[0].texture.unwrap();
    assert_eq!(s.textures[tex.0 as usize].written, "../moon.png");
    assert!(s.textures[tex.0 as usize].path.is_file());
}

#[test]
fn full_2021_materials() {
    let s = load("2021/full.xml");
    let gold = Vec3::new(1.0, 0.8, 0.0);
    let sun = *node(&s, "sun").models[0].material;
    // <color> is glColor under GL_COLOR_MATERIAL: ambient and diffuse.
    assert_eq!(sun.diffuse, gold);
    assert_eq!(sun.ambient, gold);
    assert_eq!(sun.emissive, Vec3::new(1.0, 0.9, 0.5));
    assert_eq!(sun.specular, Vec3::ZERO);
    let e = &node(&s, "earth").models;
    // The colour is still in force in the child group, and replaces the
    // model's own ambR/diffR; specular and shine apply.
    assert_eq!(
        *e[0].material,
        Material {
            ambient: gold,
            diffuse: gold,
            specular: Vec3::splat(0.3),
            emissive: Vec3::ZERO,
            shininess: 40.0
        }
    );
    assert_eq!(e[1].material.diffuse, gold);
    assert_eq!(
        e[1].material.specular,
        Vec3::new(0.5, 0.4, 0.3),
        "specular=\"ambient\" copies the written ambR"
    );
    assert_eq!(
        e[2].material.ambient, gold,
        "ambient=\"specular\" is replaced by the colour too"
    );
    // A later root group drawn after the sun's colour, in document order.
    assert_eq!(node(&s, "second root").models[0].material.diffuse, gold);
    let tex = e[0].texture.unwrap();
    assert_eq!(s.textures[tex.0 as usize].written, "earth.png");
}

#[test]
fn full_2021_lights() {
    let s = load("2021/full.xml");
    assert_eq!(s.lights.len(), 5);
    let l = &s.lights[0];
    assert_eq!(
        l.kind,
        LightKind::Point {
            position: Vec3::new(0.0, 10.0, 0.0)
        }
    );
    assert_eq!(l.ambient, Vec3::new(0.1, 0.2, 0.3));
    assert_eq!(l.diffuse, Vec3::new(0.9, 0.8, 0.7));
    assert_eq!(l.specular, Vec3::new(0.5, 0.6, 0.4));
    assert_eq!(l.attenuation, [1.0, 0.5, 0.25]);
    assert_eq!(
        s.lights[1].kind,
        LightKind::Spot {
            position: Vec3::splat(5.0),
            direction: Vec3::splat(-1.0),
            cutoff_deg: 30.0,
            exponent: 8.0
        }
    );
    // specDZ is the spelling one file uses for spotDZ.
    let LightKind::Spot {
        direction,
        cutoff_deg,
        exponent,
        ..
    } = s.lights[2].kind
    else {
        panic!("{:?}", s.lights[2]);
    };
    assert_eq!(
        (direction, cutoff_deg, exponent),
        (Vec3::new(1.0, -1.0, -2.0), 45.0, 0.0)
    );
    assert_eq!(
        s.lights[3].kind,
        LightKind::Directional {
            direction: Vec3::new(1.0, 1.0, 0.0)
        }
    );
    // OpenGL defaults.
    assert_eq!(
        (
            s.lights[3].diffuse,
            s.lights[3].specular,
            s.lights[3].ambient
        ),
        (Vec3::ONE, Vec3::ONE, Vec3::ZERO)
    );
    assert_eq!(s.lights[3].attenuation, [1.0, 0.0, 0.0]);
    assert_eq!(
        s.lights[4].attenuation,
        [0.0, 0.0, 1.0],
        "attenuation=\"QUADRATIC\" alone"
    );
}

#[test]
fn full_2021_skybox() {
    let s = load("2021/full.xml");
    let Some(Skybox::SixFaces {
        model,
        culling,
        faces,
    }) = &s.skybox
    else {
        panic!("{:?}", s.skybox);
    };
    assert_eq!(*culling, Culling::Inverted);
    assert_eq!(s.meshes[model.0 as usize].written, "box.3d");
    let names: Vec<_> = faces
        .iter()
        .map(|f| s.textures[f.0 as usize].written.as_str())
        .collect();
    assert_eq!(
        names,
        [
            "sky_top.png",
            "sky_bottom.png",
            "sky_left.png",
            "sky_right.png",
            "sky_front.png",
            "sky_back.png"
        ]
    );
}

#[test]
fn full_2021_evaluates() {
    let s = load("2021/full.xml");
    let inst = s.world_transforms(3.0);
    assert_eq!(inst.len(), 7);
    for i in &inst {
        assert!(i.world.is_finite() && i.normal_matrix().is_finite());
    }
    // The earth at t = 3 (a quarter of its 12 s loop) sits on the second
    // point, inside the sun's group rotated by 54° (3/20 of a turn) and scaled by 2.
    let earth = inst
        .iter()
        .find(|i| s.nodes[i.node.0 as usize].name.as_deref() == Some("earth"))
        .unwrap();
    let sun_world = glam::Mat4::from_rotation_y(54f32.to_radians())
        * glam::Mat4::from_scale(Vec3::splat(2.0))
        * glam::Mat4::from_translation(Vec3::new(1.0, 0.0, 2.0));
    let want = sun_world.transform_point3(Vec3::new(0.0, 0.0, -10.0));
    let got = earth.world.transform_point3(Vec3::ZERO);
    assert!((got - want).length() < 1e-3, "{got} vs {want}");
}

#[test]
fn camera_and_window_extension_in_2021() {
    let s = load("2021/camera.xml");
    assert_eq!((s.window.width, s.window.height), (640, 480));
    assert_eq!(s.camera.position, Vec3::new(0.0, 30.0, 60.0));
    assert_eq!(s.camera.up, Vec3::Y);
    assert_eq!(
        (s.camera.fov_deg, s.camera.near, s.camera.far),
        (45.0, 0.5, 500.0)
    );
}

#[test]
fn world_extensions() {
    let s = load("world/extensions.xml");
    assert!(s.warnings.is_empty(), "{:#?}", s.warnings);
    let Some(Skybox::Equirect { texture }) = s.skybox else {
        panic!("{:?}", s.skybox)
    };
    assert_eq!(s.textures[texture.0 as usize].written, "stars.png");
    let l = &s.lights[0];
    assert_eq!(l.diffuse, Vec3::new(1.0, 128.0 / 255.0, 0.0));
    assert_eq!(l.ambient, Vec3::splat(10.0 / 255.0));
    assert_eq!(l.specular, Vec3::ONE);
    assert_eq!(l.attenuation, [1.0, 0.1, 0.01]);
    let LightKind::Spot {
        exponent,
        cutoff_deg,
        ..
    } = s.lights[1].kind
    else {
        panic!()
    };
    assert_eq!((exponent, cutoff_deg), (16.0, 20.0));
    let planet = node(&s, "planet");
    let m = *planet.models[0].material;
    assert_eq!(m.diffuse, Vec3::Z);
    assert_eq!(
        m.ambient,
        Vec3::splat(50.0 / 255.0),
        "the course default for what <color> omits"
    );
    assert_eq!(m.shininess, 64.0);
    // Defaults: up and projection.
    assert_eq!(s.camera.up, Vec3::Y);
    assert_eq!(
        (s.camera.fov_deg, s.camera.near, s.camera.far),
        (60.0, 1.0, 1000.0)
    );
}

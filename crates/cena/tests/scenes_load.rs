//! Every committed demo scene loads cleanly and holds what it promises:
//! no warnings, every model and texture present, and the counts and
//! structures each scene exists to show. CPU only, no GPU needed.

mod scenes_support;

use cena_scene::{Instance, LightKind, Scene, Transform};
use scenes_support::{all_scenes, load_clean, scenes_dir};

#[test]
fn every_scene_loads_without_warnings_and_its_files_exist() {
    let scenes = all_scenes();
    assert!(
        scenes.len() >= 11,
        "expected the demo, showcase, instancing and bench scenes, found {scenes:?}"
    );
    for path in &scenes {
        let scene = load_clean(path);
        for f in scene.meshes.iter().chain(&scene.textures) {
            assert!(
                f.path.is_file(),
                "{}: {} is missing",
                path.display(),
                f.written
            );
        }
    }
}

fn named<'a>(scene: &'a Scene, name: &str) -> Vec<&'a cena_scene::Node> {
    scene
        .nodes
        .iter()
        .filter(|n| n.name.as_deref() == Some(name))
        .collect()
}

fn has_timed(scene: &Scene) -> bool {
    scene.nodes.iter().any(|n| {
        n.transforms.iter().any(|t| {
            matches!(
                t,
                Transform::RotateTimed { .. } | Transform::CatmullRom { .. }
            )
        })
    })
}

#[test]
fn the_solar_system_has_every_body_the_issue_asks_for() {
    let scene = load_clean(&scenes_dir().join("solar-system.xml"));
    for body in [
        "Sun",
        "Mercury",
        "Venus",
        "Earth",
        "Mars",
        "Jupiter",
        "Saturn",
        "Uranus",
        "Neptune",
        "Moon",
        "Phobos",
        "Deimos",
        "Io",
        "Europa",
        "Ganymede",
        "Callisto",
        "Titan",
        "Saturn rings",
        "Comet",
    ] {
        assert_eq!(
            named(&scene, body).len(),
            1,
            "expected one group named {body}"
        );
    }
    let belt = named(&scene, "Asteroid belt")[0];
    assert!(
        belt.children.len() >= 2000,
        "the belt has {} asteroids",
        belt.children.len()
    );
    assert!(
        matches!(scene.skybox, Some(cena_scene::Skybox::Equirect { .. })),
        "the course dialect uses the one-image star skybox"
    );
    match scene.lights[..] {
        [l] => assert!(
            matches!(l.kind, LightKind::Point { position } if position == glam::Vec3::ZERO),
            "the Sun's light is a point at the origin: {l:?}"
        ),
        _ => panic!("expected one light, found {:?}", scene.lights),
    }
    let comet = named(&scene, "Comet")[0];
    let aligned = comet.transforms.iter().any(
        |t| matches!(t, Transform::CatmullRom { align: true, points, .. } if points.len() >= 8),
    );
    assert!(aligned, "the comet rides an aligned Catmull-Rom loop");
}

#[test]
fn the_comet_orbit_is_eccentric() {
    let scene = load_clean(&scenes_dir().join("solar-system.xml"));
    let comet = named(&scene, "Comet")[0];
    let points = comet
        .transforms
        .iter()
        .find_map(|t| match t {
            Transform::CatmullRom { points, .. } => Some(points),
            _ => None,
        })
        .expect("a curve");
    let r: Vec<f32> = points.iter().map(|p| p.length()).collect();
    let (lo, hi) = r
        .iter()
        .fold((f32::MAX, 0.0f32), |(lo, hi), &x| (lo.min(x), hi.max(x)));
    assert!(hi > 3.0 * lo, "perihelion {lo}, aphelion {hi}");
}

/// The same tree written in both dialects evaluates to the same instances:
/// same meshes and textures, same materials, same world matrices.
#[test]
fn both_dialects_of_the_solar_system_evaluate_the_same() {
    evaluate_the_same("solar-system.xml", "solar-system-2021.xml");
}

/// The benchmark scene of the 2021 kind, in both dialects (issue 20): the
/// same tree and the same six-faced sky, so the two measure the same work.
#[test]
fn both_dialects_of_the_2021_kind_of_bench_scene_evaluate_the_same() {
    let (world, s2021) = evaluate_the_same(
        "bench/solar-2021-kind-world.xml",
        "bench/solar-2021-kind.xml",
    );
    assert_eq!(world.skybox, s2021.skybox, "the skies differ");
    for (scene, dialect) in [(&world, "<world>"), (&s2021, "<scene>")] {
        assert_eq!(
            (scene.window.width, scene.window.height),
            (1366, 768),
            "the {dialect} file's window"
        );
    }
}

fn evaluate_the_same(world: &str, s2021: &str) -> (Scene, Scene) {
    let world = load_clean(&scenes_dir().join(world));
    let s2021 = load_clean(&scenes_dir().join(s2021));
    assert!(matches!(
        s2021.skybox,
        Some(cena_scene::Skybox::SixFaces { .. })
    ));
    assert_eq!(world.camera, s2021.camera, "the cameras differ");
    assert_eq!(world.lights.len(), s2021.lights.len());
    for (a, b) in world.lights.iter().zip(&s2021.lights) {
        let close = |x: glam::Vec3, y: glam::Vec3| (x - y).abs().max_element() < 1e-6;
        assert!(
            a.kind == b.kind
                && close(a.diffuse, b.diffuse)
                && close(a.ambient, b.ambient)
                && close(a.specular, b.specular)
                && a.attenuation == b.attenuation,
            "the lights differ: {a:?} vs {b:?}"
        );
    }
    for t in [0.0, 10.0, 33.3] {
        let a = world.world_transforms(t);
        let b = s2021.world_transforms(t);
        assert_eq!(a.len(), b.len(), "instance counts differ at t = {t}");
        for (i, (x, y)) in a.iter().zip(&b).enumerate() {
            same_instance(&world, x, &s2021, y)
                .unwrap_or_else(|e| panic!("instance {i} at t = {t}: {e}"));
        }
    }
    (world, s2021)
}

fn same_instance(sa: &Scene, a: &Instance, sb: &Scene, b: &Instance) -> Result<(), String> {
    let mesh = |s: &Scene, i: &Instance| s.meshes[i.mesh.0 as usize].path.clone();
    let tex = |s: &Scene, i: &Instance| i.texture.map(|t| s.textures[t.0 as usize].path.clone());
    if mesh(sa, a) != mesh(sb, b) || tex(sa, a) != tex(sb, b) {
        return Err(format!(
            "files differ: {:?}/{:?} vs {:?}/{:?}",
            mesh(sa, a),
            tex(sa, a),
            mesh(sb, b),
            tex(sb, b)
        ));
    }
    // The 2021 file's one <color> is both its ambient and its diffuse
    // (GL_COLOR_MATERIAL): the course file's diffuse.
    let m = &a.material;
    let n = &b.material;
    let close3 = |x: glam::Vec3, y: glam::Vec3| (x - y).abs().max_element() < 1e-4;
    if !(close3(m.diffuse, n.diffuse)
        && close3(m.diffuse, n.ambient)
        && close3(m.specular, n.specular)
        && close3(m.emissive, n.emissive)
        && (m.shininess - n.shininess).abs() < 1e-4)
    {
        return Err(format!("materials differ: {m:?} vs {n:?}"));
    }
    let d = (a.world - b.world).to_cols_array();
    let worst = d.iter().fold(0.0f32, |w, v| w.max(v.abs()));
    let scale = a.world.w_axis.truncate().length().max(1.0);
    if worst > 1e-4 * scale {
        return Err(format!(
            "world matrices differ by {worst}: {:?} vs {:?}",
            a.world, b.world
        ));
    }
    Ok(())
}

#[test]
fn the_instancing_scene_holds_one_hundred_thousand_objects() {
    let scene = load_clean(&scenes_dir().join("instancing-100k.xml"));
    assert_eq!(scene.world_transforms(0.0).len(), 100_000);
    assert!(has_timed(&scene));
}

#[test]
fn the_light_showcase_has_every_kind_and_64_coloured_lights() {
    let scene = load_clean(&scenes_dir().join("lights.xml"));
    let count = |f: fn(&LightKind) -> bool| scene.lights.iter().filter(|l| f(&l.kind)).count();
    assert!(count(|k| matches!(k, LightKind::Directional { .. })) >= 1);
    assert!(count(|k| matches!(k, LightKind::Spot { .. })) >= 1);
    assert!(count(|k| matches!(k, LightKind::Point { .. })) >= 65);
    let coloured = scene
        .lights
        .iter()
        .filter(|l| l.diffuse.max_element() - l.diffuse.min_element() > 0.5)
        .count();
    assert!(coloured >= 64, "only {coloured} strongly coloured lights");
}

#[test]
fn the_primitives_scene_shows_every_primitive_with_the_uv_grid() {
    let scene = load_clean(&scenes_dir().join("primitives.xml"));
    let files: Vec<&str> = scene.meshes.iter().map(|m| m.written.as_str()).collect();
    for p in [
        "plane", "box", "sphere", "cone", "cylinder", "torus", "ring", "teapot",
    ] {
        assert!(
            files.contains(&format!("models/{p}.3d").as_str()),
            "no {p} in {files:?}"
        );
    }
    for i in scene.world_transforms(0.0) {
        let t = i
            .texture
            .map(|t| scene.textures[t.0 as usize].written.clone());
        assert_eq!(t.as_deref(), Some("textures/uv-grid.jpg"));
    }
}

#[test]
fn the_bench_grids_have_the_issue_9_sizes() {
    for (file, n, animated) in [
        ("grid-32-animated.xml", 1024, true),
        ("grid-32-static.xml", 1024, false),
        ("grid-64-animated.xml", 4096, true),
        ("grid-64-static.xml", 4096, false),
    ] {
        let scene = load_clean(&scenes_dir().join("bench").join(file));
        assert_eq!(scene.world_transforms(0.0).len(), n, "{file}");
        assert_eq!(has_timed(&scene), animated, "{file}");
        assert_eq!(scene.camera.fov_deg, 90.0, "{file}");
        let d = (scene.camera.position - scene.camera.look_at).length();
        assert!((d - 150.0).abs() < 0.01, "{file}: camera at distance {d}");
        if animated {
            let loop_ok = scene
                .nodes
                .iter()
                .filter(|n| !n.models.is_empty())
                .all(|n| {
                    n.transforms.iter().any(|t| {
                        matches!(t, Transform::CatmullRom { points, align: true, .. }
                    if points.len() == 4 && points.iter().all(|p| (p.length() - 0.8).abs() < 1e-4))
                    })
                });
            assert!(
                loop_ok,
                "{file}: every sphere rides a 4-point loop of radius 0.8 with align"
            );
        }
    }
}

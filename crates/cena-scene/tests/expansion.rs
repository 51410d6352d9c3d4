//! Bounded expansion (issue 22): what a scene expands to through its
//! includes is counted as it is read and refused past the budget, before
//! the scene is built; each included file is read once however often it is
//! named. Nothing here measures time: the bombs are refused from counts
//! that a few kilobytes of files give, so they cannot be slow.

use std::path::{Path, PathBuf};

use cena_scene::{Limits, LoadOptions, Scene, SceneError};

const NO_CHECK: LoadOptions = LoadOptions { check_files: false };

fn corpus(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/bad")
        .join(name)
}

fn load(path: &Path, limits: &Limits) -> Result<Scene, SceneError> {
    cena_scene::load_with_limits(path, &NO_CHECK, limits)
}

fn too_large(e: SceneError) -> (&'static str, u64, u64, usize) {
    match e {
        SceneError::TooLarge {
            what,
            limit,
            reached,
            chain,
            ..
        } => (what, limit, reached, chain.len()),
        other => panic!("expected a TooLarge error, got: {other}"),
    }
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("temp dir is writable");
    path
}

#[test]
fn the_include_bomb_is_refused_naming_its_chain() {
    // 9 files, each including the next ten times: 10^8 models.
    let e = load(&corpus("bomb_include.xml"), &Limits::DEFAULT).unwrap_err();
    let text = e.to_string();
    let (what, limit, reached, chain) = too_large(e);
    assert_eq!((what, limit), ("model instances", 10_000_000));
    // Refused at the second <input> of the top file: the first brought in
    // 10^7, the second would double it.
    assert_eq!(reached, 20_000_000, "{text}");
    // The chain runs from the top file's <input> down through every level.
    assert_eq!(chain, 8, "{text}");
    assert!(text.contains("bomb_include.xml:6:12: "), "{text}");
    assert!(text.contains("bomb_include_8.xml:"), "{text}");
    assert!(text.contains("--max-instances"), "{text}");
}

#[test]
fn the_wide_bomb_and_the_curve_bomb_are_refused() {
    let e = load(&corpus("bomb_wide.xml"), &Limits::DEFAULT).unwrap_err();
    assert_eq!(too_large(e).0, "model instances");
    let e = load(&corpus("bomb_curve_points.xml"), &Limits::DEFAULT).unwrap_err();
    let (what, limit, reached, _) = too_large(e);
    assert_eq!(what, "curve points");
    assert_eq!(limit, Limits::DEFAULT.max_curve_points);
    assert!(reached > limit);
}

#[test]
fn a_bomb_level_within_the_budget_loads_every_copy() {
    // Level 7 of the bomb: 10 × 10 copies of the leaf's one model.
    let path = corpus("ok/bomb/bomb_include_7.xml");
    let scene = load(&path, &Limits::DEFAULT).expect("within the budget");
    let models: usize = scene.nodes.iter().map(|n| n.models.len()).sum();
    assert_eq!(models, 100);
    // Each file read once, and listed once for hot reload.
    assert_eq!(scene.sources.len(), 3, "{:?}", scene.sources);
    assert_eq!(scene.world_transforms(0.0).len(), 100);
    // A lower budget refuses the same file.
    let e = load(&path, &Limits::with_max_instances(99)).unwrap_err();
    let (_, limit, reached, _) = too_large(e);
    assert_eq!((limit, reached), (99, 100));
}

#[test]
fn an_include_named_many_times_is_read_once_and_copied_in_place() {
    let dir = tempfile::tempdir().expect("temp dir");
    // The part has a nested group, an unknown element (one warning) and a
    // timed rotation; each copy must keep its own place in the tree.
    write(
        dir.path(),
        "part.xml",
        "<world><group><transform><rotate time=\"4\" x=\"0\" y=\"1\" z=\"0\"/></transform>\
         <bogus/><group><transform><translate x=\"1\" y=\"0\" z=\"0\"/></transform>\
         <models><model file=\"a.3d\"/></models></group></group></world>",
    );
    let inputs: String = (0..3)
        .map(|i| {
            format!(
                "<group><transform><translate x=\"0\" y=\"{i}\" z=\"0\"/></transform>\
                 <input file=\"part.xml\"/></group>"
            )
        })
        .collect();
    let main = write(
        dir.path(),
        "main.xml",
        &format!("<world><camera/>{inputs}<input file=\"part.xml\"/></world>"),
    );
    let scene = load(&main, &Limits::DEFAULT).expect("loads");
    // 3 wrapper groups + 4 copies of two groups.
    assert_eq!(scene.nodes.len(), 3 + 4 * 2);
    assert_eq!(scene.roots.len(), 4);
    let bogus = scene
        .warnings
        .iter()
        .filter(|w| w.message.contains("bogus"))
        .count();
    assert_eq!(bogus, 1, "the part's warning once: {:?}", scene.warnings);
    assert_eq!(scene.sources.len(), 2);
    // Parents and children agree, in document order.
    for (i, n) in scene.nodes.iter().enumerate() {
        for c in &n.children {
            assert_eq!(
                scene.nodes[c.0 as usize].parent.map(|p| p.0),
                Some(i as u32)
            );
            assert!(c.0 as usize > i, "children come after their parent");
        }
    }
    let ys: Vec<f32> = scene
        .world_transforms(0.0)
        .iter()
        .map(|i| i.world.w_axis.y)
        .collect();
    assert_eq!(ys, vec![0.0, 1.0, 2.0, 0.0]);
}

#[test]
fn the_2021_colour_state_follows_each_copy_of_an_include() {
    // A <color> before the second <input> colours the second copy only.
    let dir = tempfile::tempdir().expect("temp dir");
    write(
        dir.path(),
        "part.xml",
        "<scene><group><models><model file=\"a.3d\"/></models></group></scene>",
    );
    let main = write(
        dir.path(),
        "main.xml",
        "<scene><skybox file=\"s.3d\" texture=\"s.png\"/><group><input file=\"part.xml\"/>\
         <color r=\"1\" g=\"0\" b=\"0\"/><input file=\"part.xml\"/></group></scene>",
    );
    let scene = load(&main, &Limits::DEFAULT).expect("loads");
    let diffuse: Vec<f32> = scene
        .world_transforms(0.0)
        .iter()
        .map(|i| i.material.diffuse.y)
        .collect();
    assert_eq!(diffuse, vec![1.0, 0.0]);
}

#[test]
fn one_curve_of_millions_of_points_is_refused_before_its_points_are_read() {
    let dir = tempfile::tempdir().expect("temp dir");
    let points = "<point/>".repeat(2_000_000);
    let path = write(
        dir.path(),
        "curve.xml",
        &format!(
            "<world><camera/><group><transform><translate time=\"5\">{points}</translate>\
             </transform></group></world>"
        ),
    );
    let e = load(&path, &Limits::DEFAULT).unwrap_err().to_string();
    assert!(
        e.contains(
            "this <translate> has 2,000,000 points, more than the 1,000,000 one curve may have"
        ),
        "{e}"
    );
}

#[test]
fn a_huge_file_is_refused_from_its_size_before_it_is_read() {
    let dir = tempfile::tempdir().expect("temp dir");
    let huge = dir.path().join("huge.xml");
    // A sparse file: no disk space and nothing to read, only its length.
    let f = std::fs::File::create(&huge).expect("create");
    f.set_len(Limits::DEFAULT.max_bytes + 1).expect("set_len");
    drop(f);
    match load(&huge, &Limits::DEFAULT).unwrap_err() {
        SceneError::FileTooLarge { size, .. } => assert_eq!(size, Limits::DEFAULT.max_bytes + 1),
        other => panic!("expected FileTooLarge, got {other}"),
    }
    // Included, it is an error at the <input>.
    let main = write(
        dir.path(),
        "main.xml",
        "<world><camera/>\n<input file=\"huge.xml\"/></world>",
    );
    let e = load(&main, &Limits::DEFAULT).unwrap_err();
    let text = e.to_string();
    assert!(
        text.starts_with(&format!("{}:2:8: ", main.display())),
        "{text}"
    );
    assert_eq!(too_large(e).0, "bytes of scene files");
}

#[test]
fn lights_and_groups_have_budgets_too() {
    let limits = Limits {
        max_lights: 2,
        max_groups: 3,
        ..Limits::DEFAULT
    };
    let dir = tempfile::tempdir().expect("temp dir");
    let light = "<light type=\"point\" posX=\"1\"/>";
    let lights = write(
        dir.path(),
        "lights.xml",
        &format!("<world><camera/><lights>{light}{light}{light}</lights></world>"),
    );
    let (what, limit, reached, _) = too_large(load(&lights, &limits).unwrap_err());
    assert_eq!((what, limit, reached), ("lights", 2, 3));
    let groups = write(
        dir.path(),
        "groups.xml",
        "<world><camera/><group><group><group><group/></group></group></group></world>",
    );
    let (what, _, reached, _) = too_large(load(&groups, &limits).unwrap_err());
    assert_eq!((what, reached), ("groups", 4));
}

#[test]
fn the_process_default_is_what_plain_loads_use() {
    // Only this test changes the process default (tests share the process).
    let path = corpus("ok/bomb/bomb_include_7.xml");
    Limits::set_process_default(Limits::with_max_instances(50));
    let lowered = cena_scene::load_with(&path, &NO_CHECK);
    Limits::set_process_default(Limits::DEFAULT);
    assert!(matches!(lowered, Err(SceneError::TooLarge { .. })));
    assert!(cena_scene::load_with(&path, &NO_CHECK).is_ok());
}

//! The renderer through the file-access seam: a scene whose files exist
//! only in memory ([`cena_source::Memory`], under a folder the disk does
//! not have) renders the pixels, warnings and errors of the same scene
//! read from the disk.

mod common;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use cena_render::{Frame, LoadSettings, OFFSCREEN_FORMAT, RenderOptions, SceneRenderer};
use cena_scene::LoadOptions;
use cena_source::{Memory, Source};

/// Where the memory keeps its copies: a folder no disk has.
const ELSEWHERE: &str = "/cena-only-in-memory";

/// The scene at `path` loaded from `source`, drawn at t = 1.5 and 96×72,
/// with the renderer's warnings (or its error), `strip` taken out of the
/// paths they name.
fn render(
    gpu: &cena_render::Gpu,
    source: Arc<dyn Source>,
    path: &Path,
    strip: &str,
) -> Result<(image::RgbaImage, Vec<String>), String> {
    // A file that is missing is named by the source in its own words (the
    // OS's on disk); the rest of the message is the renderer's.
    let relative = |s: String| {
        s.replace(strip, "")
            .replace("No such file or directory (os error 2)", "no such file")
    };
    // The course's scenes name models its generator makes, which are not
    // there: they are not drawn, with a warning, and the rest is.
    let opts = LoadOptions { check_files: false };
    let scene =
        cena_scene::load_from(source.clone(), path, &opts).map_err(|e| relative(e.to_string()))?;
    let settings = LoadSettings { keep_going: true };
    let mut r = SceneRenderer::new_from(gpu, &scene, OFFSCREEN_FORMAT, &settings, source)
        .map_err(|e| relative(e.to_string()))?;
    let frame = Frame::from_scene_camera(&scene.camera, 96.0 / 72.0, 1.5, RenderOptions::default());
    let image = cena_render::render_to_image(gpu, &mut r, &scene, (96, 72), &frame)
        .map_err(|e| relative(e.to_string()))?;
    let warnings = r
        .warnings()
        .iter()
        .map(|w| relative(w.to_string()))
        .collect();
    Ok((image, warnings))
}

#[test]
fn scenes_whose_files_are_only_in_memory_render_as_from_disk() {
    let Some(gpu) = common::gpu() else { return };
    let root = std::fs::canonicalize(cena_testkit::workspace_root()).expect("the workspace");
    let mut scenes: Vec<PathBuf> = ["solar-system.xml", "solar-system-2021.xml", "lights.xml"]
        .iter()
        .map(|s| root.join("scenes").join(s))
        .collect();
    let mut files = Vec::new();
    for dir in ["scenes/models", "scenes/textures", "scenes/tests"] {
        files.extend(cena_testkit::files_under(&root.join(dir)));
    }
    files.extend(scenes.iter().cloned());
    if let Some(course) = cena_testkit::course_if_present() {
        let course = std::fs::canonicalize(course).expect("the course folder");
        let mut course_files = Vec::new();
        course_files.extend(cena_testkit::files_under(&course));
        files.extend(course_files);
    }
    let is_xml = |f: &&PathBuf| f.extension().is_some_and(|x| x.eq_ignore_ascii_case("xml"));
    let tests = root.join("scenes/tests");
    scenes.extend(
        files
            .iter()
            .filter(is_xml)
            .filter(|f| !f.starts_with(&root) || f.starts_with(&tests))
            .cloned(),
    );
    scenes.sort();
    scenes.dedup();
    // The disk's files, moved to a folder only the memory has.
    let moved = |f: &Path| Path::new(ELSEWHERE).join(f.strip_prefix("/").unwrap_or(f));
    let memory: Memory = files
        .iter()
        .map(|f| (moved(f), std::fs::read(f).expect("readable")))
        .collect();
    let memory: Arc<dyn Source> = Arc::new(memory);
    let disk: Arc<dyn Source> = Arc::new(cena_source::Disk);
    let (mut drawn, mut warned) = (0, 0);
    for scene in &scenes {
        let on_disk = render(&gpu, disk.clone(), scene, "\0");
        let in_memory = render(&gpu, memory.clone(), &moved(scene), ELSEWHERE);
        match (&on_disk, &in_memory) {
            (Ok((a, wa)), Ok((b, wb))) => {
                assert_eq!(wa, wb, "{}", scene.display());
                let (_, differing) = common::diff(a, b, 0);
                assert_eq!(differing, 0, "{}: the pixels differ", scene.display());
                drawn += 1;
                warned += usize::from(!wa.is_empty());
            }
            _ => {
                assert_eq!(
                    on_disk.as_ref().err(),
                    in_memory.as_ref().err(),
                    "{}",
                    scene.display()
                );
            }
        }
    }
    assert!(
        drawn > 20 && warned > 15,
        "{drawn} scenes drawn, {warned} with warnings"
    );
}

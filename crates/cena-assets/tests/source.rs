//! The asset stage through the file-access seam: every model and texture
//! the workspace's scenes (and the course's, when it is here) name, read
//! from files held in memory ([`cena_source::Memory`]), gives the mesh or
//! parts, the image, the warnings and the errors the disk gives.

use std::path::{Path, PathBuf};

use cena_assets::{
    LoadedModel, decode_image, decode_image_from, decode_textures, decode_textures_from,
    load_model, load_model_from, mesh_warnings,
};
use cena_scene::{FileRef, LoadOptions, Scene};
use cena_source::{Disk, Memory, Source};

/// The scenes of the workspace and the course, loaded from the disk, and
/// a memory holding every file of their folders.
fn scenes_and_memory() -> (Vec<Scene>, Vec<PathBuf>, Memory) {
    let files = cena_testkit::input_corpus();
    let scenes = files
        .iter()
        .filter(|f| f.extension().is_some_and(|x| x.eq_ignore_ascii_case("xml")))
        // Bombs build millions of groups and name no files worth reading.
        .filter(|f| !f.to_string_lossy().contains("bomb"))
        .filter_map(|f| cena_scene::load_with(f, &LoadOptions { check_files: false }).ok())
        .collect();
    let memory = files
        .iter()
        .map(|f| (f, std::fs::read(f).expect("readable")))
        .collect();
    (scenes, files, memory)
}

/// What one scene names: its models (each with whether it is read merged)
/// and its textures.
type Named = (Vec<(FileRef, bool)>, Vec<FileRef>);

/// What loading a model gave, comparable: the mesh and its asset warnings,
/// or the parts, images and glTF warnings, or the error.
fn model_outcome(loaded: Result<LoadedModel, String>, file: &FileRef, merged: bool) -> String {
    match loaded {
        Ok(LoadedModel::Mesh(mesh)) => {
            let warnings: Vec<String> = mesh_warnings(file, &mesh, merged)
                .iter()
                .map(ToString::to_string)
                .collect();
            format!("mesh {mesh:?} {warnings:?}")
        }
        Ok(LoadedModel::Parts(m)) => {
            format!("parts {:?} {:?} {:?}", m.parts, m.images, m.warnings)
        }
        Err(e) => format!("error {e}"),
    }
}

#[test]
fn every_model_and_texture_a_scene_names_loads_the_same_from_memory() {
    let (scenes, files, memory) = scenes_and_memory();
    assert!(scenes.len() > 40, "{} scenes", scenes.len());
    // The model and image files no scene names (the bad-input corpus's),
    // as if one scene named them all.
    let named = |f: &PathBuf| FileRef {
        written: f.display().to_string(),
        path: f.clone(),
        span: Default::default(),
    };
    let ext = |f: &PathBuf| {
        f.extension()
            .and_then(|x| x.to_str())
            .map(str::to_ascii_lowercase)
    };
    // What each scene names: its models (and whether each is read merged,
    // as a six-face skybox's is) and its textures.
    let mut groups: Vec<Named> = scenes
        .iter()
        .map(|scene| {
            let meshes = (scene.meshes.iter().enumerate())
                .map(|(i, f)| (f.clone(), cena_assets::model::is_skybox_model(scene, i)))
                .collect();
            (meshes, scene.textures.clone())
        })
        .collect();
    groups.push((
        files
            .iter()
            .filter(|f| cena_mesh::ModelFormat::from_path(f).is_some())
            .flat_map(|f| [(named(f), false), (named(f), true)])
            .collect(),
        files
            .iter()
            .filter(|f| matches!(ext(f).as_deref(), Some("png" | "jpg" | "jpeg")))
            .map(named)
            .collect(),
    ));
    let (mut models, mut textures, mut failed) = (0, 0, 0);
    let mut seen = std::collections::HashSet::new();
    for (meshes, scene_textures) in &groups {
        for (file, merged) in meshes {
            let merged = *merged;
            if !seen.insert((file.path.clone(), merged)) {
                continue;
            }
            let disk = model_outcome(load_model(&file.path, merged), file, merged);
            let from_memory =
                model_outcome(load_model_from(&memory, &file.path, merged), file, merged);
            if Disk.is_file(&file.path) {
                assert!(
                    disk == from_memory,
                    "{}:\ndisk:   {disk}\nmemory: {from_memory}",
                    file.path.display()
                );
                models += 1;
                failed += usize::from(disk.starts_with("error"));
            } else {
                // A missing file fails in both; the reason is the source's
                // own (the OS's words on disk).
                assert!(disk.starts_with("error") && from_memory.starts_with("error"));
            }
        }
        let paths: Vec<&Path> = scene_textures
            .iter()
            .map(|t| t.path.as_path())
            .filter(|p| Disk.is_file(p) && seen.insert((p.to_path_buf(), false)))
            .collect();
        let image = |d: Result<cena_assets::DecodedTexture, String>| {
            d.map(|d| (d.image.dimensions(), d.image.into_raw(), d.warnings))
        };
        for p in &paths {
            let disk = image(decode_image(p, 2048));
            let from_memory = image(decode_image_from(&memory, p, 2048));
            assert!(disk == from_memory, "{}", p.display());
            textures += 1;
            failed += usize::from(disk.is_err());
        }
        let levels = |d: Vec<Result<cena_assets::DecodedLevels, String>>| -> Vec<_> {
            d.into_iter()
                .map(|d| d.map(|d| (d.levels, d.warnings)))
                .collect()
        };
        assert!(
            levels(decode_textures(&paths, 512))
                == levels(decode_textures_from(&memory, &paths, 512)),
            "{paths:?}"
        );
    }
    assert!(
        models > 15 && textures > 30 && failed > 20,
        "{models} models, {textures} textures, {failed} failed"
    );
}

#[test]
fn a_file_only_in_memory_is_read_from_memory() {
    let mut memory = Memory::new();
    let png = {
        let img = image::RgbaImage::from_pixel(3, 2, image::Rgba([1, 2, 3, 255]));
        let mut out = Vec::new();
        img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
            .unwrap();
        out
    };
    memory.insert("/nowhere-cena/t.png", png);
    memory.insert("/nowhere-cena/m.3d", b"1\n0 0 0\n".to_vec());
    let t = decode_image_from(&memory, Path::new("/nowhere-cena/t.png"), 64).unwrap();
    assert_eq!(t.image.dimensions(), (3, 2));
    assert!(decode_image(Path::new("/nowhere-cena/t.png"), 64).is_err());
    let on_disk = load_model(Path::new("/nowhere-cena/m.3d"), false);
    assert!(on_disk.is_err());
    let from_memory = load_model_from(&memory, Path::new("/nowhere-cena/m.3d"), false);
    assert!(
        !matches!(&from_memory, Err(e) if e.contains("no such file")),
        "the memory's file was not read"
    );
}

//! Setting up a test's working folder. The course folder may be read-only,
//! so each test gets `OUT/<test>/`: a copy of its XML and the files it
//! names, and the models made there by our own generator from the commands
//! in the test's script and the XML's comments.

use std::path::{Component, Path, PathBuf};

use anyhow::{Context, anyhow};
use cena_kit::{GeneratorCommand, How};
use cena_mesh::{Mesh, ModelFormat};
use cena_scene::{FileRef, LoadOptions};
use cena_source::Disk;

use super::discover::TestCase;

/// A test ready to render.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// The copied scene file, inside the test's working folder.
    pub xml: PathBuf,
    /// What was done or repaired on the way, for the report.
    pub notes: Vec<String>,
}

/// Copies `case`'s scene and files into `out_dir/<name>/` and generates its
/// models there, with the commands of its scripts and comments: which
/// command makes which model, and making it, are [`cena_kit`]'s, the steps
/// the browser takes for a model its files lack.
pub fn prepare(case: &TestCase, out_dir: &Path) -> anyhow::Result<Prepared> {
    let dir = out_dir.join(&case.name);
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let bytes =
        std::fs::read(&case.xml).with_context(|| format!("cannot read {}", case.xml.display()))?;
    let text = String::from_utf8_lossy(&bytes);
    let file_name = case
        .xml
        .file_name()
        .context("scene path has no file name")?;
    // The scene's own message names file:line:col; nothing is put before it.
    let scene = cena_scene::load_with(&case.xml, &LoadOptions { check_files: false })
        .map_err(anyhow::Error::new)?;
    // Files named above the scene's folder (`../models/x.3d`) stay inside
    // the working folder: the copy of the scene goes that many folders down.
    let above = scene
        .meshes
        .iter()
        .chain(&scene.textures)
        .map(|f| folders_above(&f.written))
        .max()
        .unwrap_or(0);
    let scene_dir = (0..above).fold(dir.clone(), |d, _| d.join("scene"));
    let xml = scene_dir.join(file_name);
    copy(&case.xml, &xml)?;
    // Every model's place in the working folder, checked before any is made.
    for mesh in &scene.meshes {
        dest_in(&scene_dir, &dir, mesh)?;
    }
    let plan = cena_kit::plan(&Disk, &scene, &text);
    let mut notes = plan.notes;
    for model in plan.models {
        let dest = dest_in(&scene_dir, &dir, &model.file)?;
        notes.extend(model.notes);
        match model.how {
            How::Command(cmd) => {
                let mesh = cena_kit::make(&Disk, &cmd, &plan.dir, &mut notes)
                    .map_err(anyhow::Error::new)?;
                write(&cmd, &mesh, &dest)?;
            }
            How::InSource => copy(&model.file.path, &dest)?,
            How::Unmade(e) => return Err(anyhow::Error::new(e)),
        }
    }
    for file in scene.textures.iter().chain(&extra_sources(&scene)) {
        if file.path.is_file() {
            copy(&file.path, &dest_in(&scene_dir, &dir, file)?)?;
        } else {
            notes.push(format!("{} is missing", file.written));
        }
    }
    Ok(Prepared { xml, notes })
}

/// Included scene files other than the test itself, as file references.
fn extra_sources(scene: &cena_scene::Scene) -> Vec<FileRef> {
    let base = scene.source.parent().unwrap_or(Path::new("."));
    scene
        .sources
        .iter()
        .filter(|p| **p != scene.source)
        .filter_map(|p| {
            let rel = p.strip_prefix(base).ok()?;
            Some(FileRef {
                written: rel.to_string_lossy().into_owned(),
                path: p.clone(),
                span: cena_scene::Span {
                    file: scene.source.clone().into(),
                    line: 0,
                    col: 0,
                },
            })
        })
        .collect()
}

/// How many folders above the scene's a path it names reaches:
/// `../models/x.3d` 1, `models/x.3d` 0 (`\\` read as `/`).
fn folders_above(written: &str) -> usize {
    let mut depth: i64 = 0;
    let mut lowest: i64 = 0;
    for part in written.replace('\\', "/").split('/') {
        match part {
            "" | "." => {}
            ".." => depth -= 1,
            _ => depth += 1,
        }
        lowest = lowest.min(depth);
    }
    usize::try_from(-lowest).unwrap_or(0)
}

/// Where a referenced file goes in the working folder `dir`: the same
/// path relative to the scene's copy in `scene_dir` (`\\` read as `/`), so
/// the copied XML finds it. Absolute paths, and paths that leave `dir`,
/// cannot be mirrored there.
fn dest_in(scene_dir: &Path, dir: &Path, file: &FileRef) -> anyhow::Result<PathBuf> {
    let written = file.written.replace('\\', "/");
    let rel = Path::new(&written);
    let mut dest = scene_dir.to_path_buf();
    let mut inside = !rel.has_root() && !written.contains(':');
    for c in rel.components() {
        match c {
            Component::Normal(n) => dest.push(n),
            Component::CurDir => {}
            Component::ParentDir => inside &= dest.pop(),
            _ => inside = false,
        }
    }
    if inside && dest.starts_with(dir) && dest != dir {
        Ok(dest)
    } else {
        Err(anyhow!(
            "{}:{}:{}: {} points outside the scene's folder, so it cannot be copied into {}",
            file.span.file.display(),
            file.span.line,
            file.span.col,
            file.written,
            dir.display()
        ))
    }
}

/// Writes the mesh `cmd` made to `dest`, in the format its extension
/// names, as the `generator` binary would with `dest` as its output; an
/// error starts with the command's place and words.
fn write(cmd: &GeneratorCommand, mesh: &Mesh, dest: &Path) -> anyhow::Result<()> {
    let context = || format!("{}: {}", cmd.place(), cmd.spelled());
    if let Some(parent) = dest.parent() {
        std::fs::create_dir_all(parent)?;
    }
    if matches!(ModelFormat::from_path(dest), Some(ModelFormat::Gltf) | None) {
        return Err(anyhow!(
            "OUT '{}': the output file must end in .3d, .obj, .ply or .glb",
            dest.display()
        ))
        .with_context(context);
    }
    cena_mesh::write_model(dest, mesh)
        .map_err(anyhow::Error::new)
        .with_context(context)
}

fn copy(from: &Path, to: &Path) -> anyhow::Result<()> {
    if let Some(parent) = to.parent() {
        std::fs::create_dir_all(parent)?;
    }
    std::fs::copy(from, to)
        .with_context(|| format!("cannot copy {} to {}", from.display(), to.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests;

//! Setting up a test's working folder. The course folder may be read-only,
//! so each test gets `OUT/<test>/`: a copy of its XML and the files it
//! names, and the models made there by our own generator from the commands
//! in the test's script and the XML's comments.

use std::collections::HashSet;
use std::path::{Component, Path, PathBuf};

use anyhow::{Context, anyhow};
use cena_scene::{FileRef, LoadOptions};

use super::commands::{self, GeneratorCommand};
use super::discover::TestCase;
use super::pairing::{self, ModelRef};
use super::reorder::{self, Checked};
use super::scripts;

/// A test ready to render.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// The copied scene file, inside the test's working folder.
    pub xml: PathBuf,
    /// What was done or repaired on the way, for the report.
    pub notes: Vec<String>,
}

/// Copies `case`'s scene and files into `out_dir/<name>/` and generates its
/// models there, with the commands of its scripts and comments (see
/// [`super::pairing`] for which command makes which model).
pub fn prepare(case: &TestCase, out_dir: &Path) -> anyhow::Result<Prepared> {
    let dir = out_dir.join(&case.name);
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let src_dir = case.xml.parent().unwrap_or(Path::new("."));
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
    let mut notes = Vec::new();
    let mut comments = commands::extract(&text);
    for c in &mut comments {
        c.origin = case.xml.clone();
    }
    let mut models: Vec<(PathBuf, &FileRef, ModelRef)> = Vec::new();
    let mut made = HashSet::new();
    for mesh in &scene.meshes {
        let dest = dest_in(&scene_dir, &dir, mesh)?;
        if made.insert(dest.clone()) {
            let model = ModelRef {
                written: mesh.written.clone(),
                line: mesh.span.line as usize,
                col: mesh.span.col as usize,
            };
            models.push((dest, mesh, model));
        }
    }
    let script = script_commands(&case.xml, &models, &mut notes);
    let refs: Vec<ModelRef> = models.iter().map(|(_, _, m)| m.clone()).collect();
    let pairings = pairing::pair(&refs, &script, &comments);
    for ((dest, mesh, _), pairing) in models.iter().zip(pairings) {
        notes.extend(pairing.notes);
        match pairing.command {
            Some(cmd) => {
                if let Some(n) = &cmd.note {
                    notes.push(format!("{}: {n}", cmd.at()));
                }
                generate(&cmd, dest, src_dir, &mut notes)?;
            }
            None if mesh.path.is_file() => copy(&mesh.path, dest)?,
            None => {
                let by_name = commands::from_file_name(
                    &mesh.written,
                    mesh.span.line as usize,
                    mesh.span.col as usize,
                );
                if let Some(mut cmd) = by_name {
                    cmd.origin = mesh.span.file.to_path_buf();
                    if let Some(n) = &cmd.note {
                        notes.push(format!("{}: {n}", cmd.at()));
                    }
                    generate(&cmd, dest, src_dir, &mut notes)?;
                    continue;
                }
                return Err(anyhow!(
                    "{}:{}:{}: model {} has no generator command in the comments or a script, \
                     no file, and a name that spells none",
                    mesh.span.file.display(),
                    mesh.span.line,
                    mesh.span.col,
                    mesh.written
                ));
            }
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

/// The generator commands of the test's scripts. The test's own script
/// (`test_N_M.sh`, `.bat`, `.cmd`) counts whole; a Makefile serves the
/// whole folder, so only its commands that write one of this scene's
/// models by name count.
fn script_commands(
    xml: &Path,
    models: &[(PathBuf, &FileRef, ModelRef)],
    notes: &mut Vec<String>,
) -> Vec<GeneratorCommand> {
    let mut out = Vec::new();
    for path in scripts::scripts_for(xml) {
        let cmds = match scripts::read_script(&path) {
            Ok(c) => c,
            Err(e) => {
                notes.push(format!("{}: cannot read it: {e}", path.display()));
                continue;
            }
        };
        let is_makefile = path.file_name().is_some_and(|n| {
            n.to_string_lossy()
                .to_ascii_lowercase()
                .ends_with("makefile")
        });
        let name = |s: &str| {
            let s = s.replace('\\', "/").to_ascii_lowercase();
            s.rsplit('/').next().unwrap_or(&s).to_string()
        };
        out.extend(cmds.into_iter().filter(|c| {
            !is_makefile
                || models
                    .iter()
                    .any(|(_, _, m)| name(&m.written) == name(&c.output))
        }));
    }
    out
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

/// Runs one generator command with the output redirected to `dest` and any
/// `.patch` file resolved from the test's folder upwards, its numbers put
/// in order first if they are in the wrong one (see [`super::reorder`]).
fn generate(
    cmd: &GeneratorCommand,
    dest: &Path,
    src_dir: &Path,
    notes: &mut Vec<String>,
) -> anyhow::Result<()> {
    let at = || format!("{}:{}:{}", cmd.origin.display(), cmd.line, cmd.col);
    let last = cmd.words.len() - 1;
    let mut params = cmd.words[..last].to_vec();
    for w in &mut params {
        if w.to_ascii_lowercase().ends_with(".patch") {
            let found = commands::find_patch(w, src_dir).ok_or_else(|| {
                anyhow!(
                    "{}: patch file {w} not found in {} or any folder above it",
                    at(),
                    src_dir.display()
                )
            })?;
            *w = found.to_string_lossy().into_owned();
        }
    }
    match reorder::check(&params) {
        Checked::Valid => {}
        Checked::Reordered { params: fixed, why } => {
            // As written, the patch file as the command names it.
            let mut shown: Vec<String> = fixed.clone();
            for (i, w) in shown.iter_mut().enumerate() {
                if w.to_ascii_lowercase().ends_with(".patch") {
                    *w = cmd.words[i].clone();
                }
            }
            notes.push(format!(
                "{}: `{}` is refused ({why}); the only valid order of its numbers, \
                 `generator {} {}`, is used",
                cmd.at(),
                cmd.spelled(),
                shown.join(" "),
                cmd.output
            ));
            params = fixed;
        }
        Checked::Invalid { why, valid_orders } => {
            let orders = if valid_orders > 1 {
                format!(" ({valid_orders} orders of its numbers would be valid, so none is chosen)")
            } else {
                String::new()
            };
            return Err(anyhow!("{}: `{}`: {why}{orders}", at(), cmd.spelled()));
        }
    }
    if let Some(parent) = dest.parent() {
        std::fs::create_dir_all(parent)?;
    }
    let mut words = params;
    words.push(dest.to_string_lossy().into_owned());
    crate::generate::generate_from_args(&words, false)
        .with_context(|| format!("{}: {}", at(), cmd.spelled()))?;
    Ok(())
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

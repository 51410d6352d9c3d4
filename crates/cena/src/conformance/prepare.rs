//! Setting up a test's working folder. The course folder may be read-only,
//! so each test gets `OUT/<test>/`: a copy of its XML and the files it
//! names, and the models made there by our own generator from the commands
//! in the XML's comments.

use std::collections::HashSet;
use std::path::{Component, Path, PathBuf};

use anyhow::{Context, anyhow};
use cena_scene::{FileRef, LoadOptions};

use super::commands::{self, GeneratorCommand};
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
/// models there.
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
    let xml = dir.join(file_name);
    copy(&case.xml, &xml)?;

    let scene = cena_scene::load_with(&case.xml, &LoadOptions { check_files: false })
        .with_context(|| format!("cannot load scene {}", case.xml.display()))?;
    let cmds = commands::extract(&text);
    let mut notes = Vec::new();
    let mut made = HashSet::new();
    for mesh in &scene.meshes {
        let dest = dest_in(&dir, mesh)?;
        if !made.insert(dest.clone()) {
            continue;
        }
        match cmds.iter().find(|c| same_file(&c.output, &mesh.written)) {
            Some(cmd) => {
                if let Some(n) = &cmd.note {
                    notes.push(format!("{}:{}: {n}", cmd.line, cmd.col));
                }
                generate(cmd, &dest, src_dir, &case.xml)?;
            }
            None if mesh.path.is_file() => copy(&mesh.path, &dest)?,
            None => {
                let by_name = commands::from_file_name(
                    &mesh.written,
                    mesh.span.line as usize,
                    mesh.span.col as usize,
                );
                if let Some(cmd) = by_name {
                    if let Some(n) = &cmd.note {
                        notes.push(format!("{}:{}: {n}", cmd.line, cmd.col));
                    }
                    generate(&cmd, &dest, src_dir, &case.xml)?;
                    continue;
                }
                return Err(anyhow!(
                    "{}:{}:{}: model {} has no generator command in the comments and no file",
                    case.xml.display(),
                    mesh.span.line,
                    mesh.span.col,
                    mesh.written
                ));
            }
        }
    }
    for file in scene.textures.iter().chain(&extra_sources(&scene)) {
        if file.path.is_file() {
            copy(&file.path, &dest_in(&dir, file)?)?;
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
                    file: scene.source.clone(),
                    line: 0,
                    col: 0,
                },
            })
        })
        .collect()
}

/// Where a referenced file goes in the working folder: the same relative
/// path, so the copied XML finds it. Paths that leave the folder cannot be
/// mirrored there.
fn dest_in(dir: &Path, file: &FileRef) -> anyhow::Result<PathBuf> {
    let rel = Path::new(&file.written);
    if rel
        .components()
        .all(|c| matches!(c, Component::Normal(_) | Component::CurDir))
    {
        Ok(dir.join(rel))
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

fn same_file(a: &str, b: &str) -> bool {
    let norm = |s: &str| s.replace('\\', "/").trim_start_matches("./").to_string();
    norm(a) == norm(b)
}

/// Runs one generator command with the output redirected to `dest` and any
/// `.patch` file resolved from the test's folder upwards.
fn generate(cmd: &GeneratorCommand, dest: &Path, src_dir: &Path, xml: &Path) -> anyhow::Result<()> {
    let at = || format!("{}:{}:{}", xml.display(), cmd.line, cmd.col);
    let mut words = cmd.words.clone();
    let last = words.len() - 1;
    words[last] = dest.to_string_lossy().into_owned();
    for w in &mut words[..last] {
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
    if let Some(parent) = dest.parent() {
        std::fs::create_dir_all(parent)?;
    }
    crate::generate::generate_from_args(&words, false)
        .with_context(|| format!("{}: generator {}", at(), cmd.words.join(" ")))?;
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

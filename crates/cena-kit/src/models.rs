//! Which of a scene's models cena's generator makes, from which command,
//! and making them: the steps `cena conformance` takes to set up a test,
//! without the file system, so a web page that was given a scene without
//! its models makes the same models with the same notes.
//!
//! The steps, for each model file the scene names (once, however often
//! and however spelled):
//!
//! 1. the commands of the test's scripts ([`crate::scripts`]) and of the
//!    scene's comments ([`crate::commands::extract`]) are paired with the
//!    models ([`crate::pairing`]);
//! 2. a model no command makes is taken from the files when they have it,
//!    else made from the command its name spells
//!    ([`crate::commands::from_file_name`]), else it is an error naming its
//!    `file:line:col`;
//! 3. a command's `.patch` file is looked for in the scene's folder and the
//!    folders above it, its numbers are put in the only valid order when
//!    they are in a wrong one ([`crate::reorder`]), and the generator
//!    builds it, with the vertex limit the `generator` binary has.

use std::path::{Path, PathBuf};

use cena_mesh::shape::UvLayout;
use cena_mesh::{DEFAULT_VERTEX_LIMIT, Mesh};
use cena_scene::{FileRef, Scene};
use cena_source::Source;

use crate::commands::{self, GeneratorCommand};
use crate::pairing::{self, ModelRef};
use crate::reorder::{self, Checked};
use crate::scripts;

/// Why a model could not be made. Each message is one line that starts
/// with the `file:line:col` of the `<model>` or of the command, as the
/// conformance report prints it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KitError {
    /// No command makes the model, the files lack it, and its name spells
    /// no command.
    #[error(
        "{}:{line}:{col}: model {written} has no generator command in the comments or a script, \
         no file, and a name that spells none",
        file.display()
    )]
    NoCommand {
        /// The scene file (or included file) with the `<model>`.
        file: PathBuf,
        /// Line of the `<model>`.
        line: u32,
        /// Column of the `<model>`.
        col: u32,
        /// The model file as written.
        written: String,
    },
    /// The command names a `.patch` file that is not in the scene's folder
    /// or any folder above it.
    #[error("{at}: patch file {written} not found in {} or any folder above it", dir.display())]
    PatchNotFound {
        /// `file:line:col` of the command.
        at: String,
        /// The patch file as the command names it.
        written: String,
        /// The scene's folder, where the search began.
        dir: PathBuf,
    },
    /// The generator refuses the command, and no single other order of
    /// its numbers would do.
    #[error("{at}: `{command}`: {why}{}", orders_note(*valid_orders))]
    Refused {
        /// `file:line:col` of the command.
        at: String,
        /// The command as written (`generator …`).
        command: String,
        /// The generator's message.
        why: String,
        /// How many other orders of its numbers would be valid (0, or 2 and
        /// more).
        valid_orders: usize,
    },
    /// The generator accepted the words but could not build the mesh (too
    /// many vertices, a patch file it cannot parse).
    #[error("{at}: {command}: {message}")]
    Build {
        /// `file:line:col` of the command.
        at: String,
        /// The command as written (`generator …`).
        command: String,
        /// The generator's message.
        message: String,
    },
}

fn orders_note(valid_orders: usize) -> String {
    if valid_orders > 1 {
        format!(" ({valid_orders} orders of its numbers would be valid, so none is chosen)")
    } else {
        String::new()
    }
}

/// How a model is to be had.
#[derive(Debug, Clone, PartialEq)]
pub enum How {
    /// Made by the generator from this command (from a script, a comment,
    /// or spelled by the model's name), see [`make`].
    Command(GeneratorCommand),
    /// No command makes it and the files have it: it is used as it is.
    InSource,
    /// No command makes it and the files lack it.
    Unmade(KitError),
}

/// One model file of a scene and how it is to be had.
#[derive(Debug, Clone, PartialEq)]
pub struct Planned {
    /// The first `<model>` naming the file.
    pub file: FileRef,
    /// The other files of the scene that are this one spelled another way
    /// (`\` for `/`, `./`, or named from an include in another folder):
    /// one model serves them all, as in the conformance working folder.
    pub aliases: Vec<FileRef>,
    /// How the model is had.
    pub how: How,
    /// What was chosen or repaired on the way (the pairing's notes, a
    /// command's repaired primitive or one read from the name), one line
    /// each, for the report.
    pub notes: Vec<String>,
}

/// Which command makes which of a scene's models: [`plan`]'s answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Notes about the scripts (one that could not be read), which come
    /// before the models' notes.
    pub notes: Vec<String>,
    /// Each model file once, in the scene's order.
    pub models: Vec<Planned>,
    /// The scene's folder, where `.patch` files are looked for first.
    pub dir: PathBuf,
}

/// A model the files lack, made by the generator: [`missing_models`]'s
/// answer.
#[derive(Debug)]
pub struct Made {
    /// The path the scene loader looks for ([`FileRef::path`]): where the
    /// mesh goes among the files.
    pub path: PathBuf,
    /// Other paths of the scene naming the same model another way, that
    /// the files lack too; the same mesh serves them.
    pub aliases: Vec<PathBuf>,
    /// The model file as the scene writes it.
    pub written: String,
    /// The command used, as found (before any reordering), `None` when
    /// there was none.
    pub command: Option<GeneratorCommand>,
    /// The mesh, or why there is none.
    pub mesh: Result<Mesh, KitError>,
    /// What was chosen or repaired on the way, one line each: the same
    /// lines `cena conformance` reports.
    pub notes: Vec<String>,
}

/// Pairs the models of `scene` (loaded from `source`, files unchecked)
/// with the commands of its scripts in `source` and of `xml`, the scene
/// file's text, and says how each is to be had. Nothing is built here.
pub fn plan(source: &dyn Source, scene: &Scene, xml: &str) -> Plan {
    let dir = scene
        .source
        .parent()
        .unwrap_or(Path::new("."))
        .to_path_buf();
    let mut comments = commands::extract(xml);
    for c in &mut comments {
        c.origin = scene.source.clone();
    }
    // One model per file in the scene's folder: `a\b.3d` and `a/b.3d` are
    // one file there, and so are two includes' `b.3d`.
    let mut groups: Vec<(String, FileRef, Vec<FileRef>)> = Vec::new();
    for mesh in &scene.meshes {
        let key = same_file_key(&mesh.written);
        match groups.iter_mut().find(|(k, _, _)| *k == key) {
            Some((_, _, aliases)) => aliases.push(mesh.clone()),
            None => groups.push((key, mesh.clone(), Vec::new())),
        }
    }
    let refs: Vec<ModelRef> = groups
        .iter()
        .map(|(_, mesh, _)| ModelRef {
            written: mesh.written.clone(),
            line: mesh.span.line as usize,
            col: mesh.span.col as usize,
        })
        .collect();
    let mut notes = Vec::new();
    let script = script_commands(source, &scene.source, &refs, &mut notes);
    let pairings = pairing::pair(&refs, &script, &comments);
    let models = groups
        .into_iter()
        .zip(pairings)
        .map(|((_, file, aliases), pairing)| {
            let mut notes = pairing.notes;
            let how = match pairing.command {
                Some(cmd) => {
                    if let Some(n) = &cmd.note {
                        notes.push(format!("{}: {n}", cmd.at()));
                    }
                    How::Command(cmd)
                }
                None if source.is_file(&file.path) => How::InSource,
                None => match commands::from_file_name(
                    &file.written,
                    file.span.line as usize,
                    file.span.col as usize,
                ) {
                    Some(mut cmd) => {
                        cmd.origin = file.span.file.to_path_buf();
                        if let Some(n) = &cmd.note {
                            notes.push(format!("{}: {n}", cmd.at()));
                        }
                        How::Command(cmd)
                    }
                    None => How::Unmade(KitError::NoCommand {
                        file: file.span.file.to_path_buf(),
                        line: file.span.line,
                        col: file.span.col,
                        written: file.written.clone(),
                    }),
                },
            };
            Planned {
                file,
                aliases,
                how,
                notes,
            }
        })
        .collect();
    Plan { notes, models, dir }
}

/// The models `scene` names that `source` lacks, each made by cena's
/// generator exactly as `cena conformance` makes it ([`plan`], then
/// [`make`]), with its notes; a model no command makes is an entry whose
/// mesh is the error saying so. `scene` is the scene loaded from `source`
/// with [`cena_scene::LoadOptions`]`{ check_files: false }` and `xml` the
/// scene file's text (its comments hold the commands). The notes about
/// the scripts come first in the first entry's notes. A model the files
/// have is not made, even when a command would make it.
pub fn missing_models(source: &dyn Source, scene: &Scene, xml: &str) -> Vec<Made> {
    let plan = plan(source, scene, xml);
    let mut lead = plan.notes;
    let mut out = Vec::new();
    for m in plan.models {
        let mut lacking = std::iter::once(&m.file)
            .chain(&m.aliases)
            .map(|f| f.path.clone())
            .filter(|p| !source.is_file(p));
        let Some(path) = lacking.next() else {
            continue;
        };
        let aliases: Vec<PathBuf> = lacking.collect();
        let mut notes = std::mem::take(&mut lead);
        notes.extend(m.notes);
        let (command, mesh) = match m.how {
            How::Command(cmd) => {
                let mesh = make(source, &cmd, &plan.dir, &mut notes);
                (Some(cmd), mesh)
            }
            How::Unmade(e) => (None, Err(e)),
            // The file named first is there, an alias is not: the file is
            // the model (as the working folder's copy would be).
            How::InSource => (
                None,
                cena_mesh::read_model_from(source, &m.file.path).map_err(|e| KitError::Build {
                    at: at_of(&m.file),
                    command: format!("the file {}", m.file.written),
                    message: crate::full_message(&e),
                }),
            ),
        };
        out.push(Made {
            path,
            aliases,
            written: m.file.written,
            command,
            mesh,
            notes,
        });
    }
    out
}

/// Makes the model `cmd` asks for: its `.patch` file looked for in `source`
/// from `dir` (the scene's folder) upwards, its numbers put in the only
/// valid order when they are in a wrong one (with a note pushed onto
/// `notes`), then built by the generator under its vertex limit and in
/// the course's texture layout.
pub fn make(
    source: &dyn Source,
    cmd: &GeneratorCommand,
    dir: &Path,
    notes: &mut Vec<String>,
) -> Result<Mesh, KitError> {
    let at = cmd.place();
    let last = cmd.words.len() - 1;
    let mut params = cmd.words[..last].to_vec();
    for w in &mut params {
        if w.to_ascii_lowercase().ends_with(".patch") {
            let found =
                commands::find_patch(source, w, dir).ok_or_else(|| KitError::PatchNotFound {
                    at: at.clone(),
                    written: w.clone(),
                    dir: dir.to_path_buf(),
                })?;
            *w = found.to_string_lossy().into_owned();
        }
    }
    match reorder::check(source, &params) {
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
            return Err(KitError::Refused {
                at,
                command: cmd.spelled(),
                why,
                valid_orders,
            });
        }
    }
    crate::words::build_mesh(
        source,
        &params,
        UvLayout::default(),
        Some(DEFAULT_VERTEX_LIMIT),
    )
    .map_err(|e| KitError::Build {
        at,
        command: cmd.spelled(),
        message: crate::full_message(&e),
    })
}

/// `file:line:col` of a `<model>`, the file's whole path.
fn at_of(file: &FileRef) -> String {
    format!(
        "{}:{}:{}",
        file.span.file.display(),
        file.span.line,
        file.span.col
    )
}

/// What two spellings of a model file share when they name one file in
/// the scene's folder: `\` read as `/`, `.` removed and `..` folded.
fn same_file_key(written: &str) -> String {
    cena_source::normalize(Path::new(&written.replace('\\', "/")))
        .to_string_lossy()
        .into_owned()
}

/// The generator commands of the test's scripts. The test's own script
/// (`test_N_M.sh`, `.bat`, `.cmd`) counts whole; a Makefile serves the
/// whole folder, so only its commands that write one of this scene's
/// models by name count.
fn script_commands(
    source: &dyn Source,
    xml: &Path,
    models: &[ModelRef],
    notes: &mut Vec<String>,
) -> Vec<GeneratorCommand> {
    let mut out = Vec::new();
    for path in scripts::scripts_for(source, xml) {
        let cmds = match scripts::read_script(source, &path) {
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
            !is_makefile || models.iter().any(|m| name(&m.written) == name(&c.output))
        }));
    }
    out
}

#[cfg(test)]
mod tests;

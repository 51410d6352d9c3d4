//! The course `generator`'s command: parse its positional command lines
//! into a [`cena_mesh::Shape`], build it, and write it in the format the
//! output's extension names. `cena generate` and the `generator` binary
//! both run it.

mod help;

use std::path::{Path, PathBuf};

use cena_kit::WordsError;
use cena_mesh::shape::UvLayout;
use cena_mesh::{DEFAULT_VERTEX_LIMIT, Mesh, write_model};

pub use help::HELP;

use crate::UsageError;

/// The options among the course words, which may stand anywhere in them:
/// `--force` and `--uv LAYOUT` (or `--uv=LAYOUT`).
struct Options {
    words: Vec<String>,
    force: bool,
    layout: UvLayout,
}

/// The longest the cores spin for a patch command: several times what a
/// large patch file takes to read and parse.
const PATCH_WAKE: std::time::Duration = std::time::Duration::from_millis(10);

fn take_options(args: &[String]) -> Result<Options, UsageError> {
    let mut o = Options {
        words: Vec::with_capacity(args.len()),
        force: false,
        layout: UvLayout::default(),
    };
    let mut layout_seen = false;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let value = if a == "--force" {
            o.force = true;
            continue;
        } else if a == "--uv" {
            match it.next() {
                Some(v) => v.as_str(),
                None => {
                    return Err(UsageError(format!(
                        "--uv needs a texture layout: {}",
                        UvLayout::NAMES
                    )));
                }
            }
        } else if let Some(v) = a.strip_prefix("--uv=") {
            v
        } else {
            o.words.push(a.clone());
            continue;
        };
        let layout: UvLayout = value
            .parse()
            .map_err(|e| UsageError(format!("--uv: {e}")))?;
        if layout_seen && layout != o.layout {
            return Err(UsageError(format!(
                "--uv is given twice, as {} and {layout}; give one",
                o.layout
            )));
        }
        (o.layout, layout_seen) = (layout, true);
    }
    Ok(o)
}

/// One line saying what was written, for the binaries.
pub fn summary(out: &Path, mesh: &Mesh) -> String {
    format!(
        "wrote {}: {} vertices, {} triangles",
        out.display(),
        mesh.vertices.len(),
        mesh.triangle_count()
    )
}

/// Builds the mesh the words ask for (without the output file), e.g.
/// `["sphere", "1", "10", "10"]`: for tests, LOD and anything that wants a
/// primitive in memory. Bad words give a [`UsageError`].
pub fn build_primitive(args: &[String]) -> anyhow::Result<Mesh> {
    build_limited(args, UvLayout::default(), Some(DEFAULT_VERTEX_LIMIT))
}

/// The generator's words into a mesh ([`cena_kit::build_mesh`], a patch
/// file read from the disk); bad words are a [`UsageError`], so the
/// binaries' messages and exit codes are the grammar's.
fn build_limited(args: &[String], layout: UvLayout, limit: Option<u64>) -> anyhow::Result<Mesh> {
    cena_kit::build_mesh(&cena_source::Disk, args, layout, limit).map_err(words_error)
}

/// Bad words as a [`UsageError`], a failure to build as itself.
fn words_error(e: WordsError) -> anyhow::Error {
    match e {
        WordsError::Usage(message) => UsageError(message).into(),
        WordsError::Mesh(e) => anyhow::Error::new(e),
    }
}

/// Splits off the output path (the last word) and checks its extension
/// before any work is done.
fn split_output(args: &[String]) -> Result<(&[String], PathBuf), UsageError> {
    let Some((out, rest)) = args.split_last() else {
        return Err(UsageError(
            "expected a primitive, its parameters and an output file (see generator --help)".into(),
        ));
    };
    if rest.is_empty() {
        return Err(UsageError(format!(
            "'{out}': expected a primitive, its parameters and an output file (see generator --help)"
        )));
    }
    if out.trim().parse::<f64>().is_ok() {
        return Err(UsageError(format!(
            "the output file is missing: the last word, '{out}', is a number; \
             end the command with the file to write, such as {}.3d",
            args.join("_")
        )));
    }
    let path = PathBuf::from(out);
    match cena_mesh::ModelFormat::from_path(&path) {
        Some(cena_mesh::ModelFormat::Gltf) | None => Err(UsageError(format!(
            "OUT '{out}': the output file must end in .3d, .obj, .ply or .glb"
        ))),
        Some(_) => match crate::missing_folder(&path) {
            Some(dir) => Err(UsageError(format!(
                "OUT '{out}': the folder {} does not exist",
                dir.display()
            ))),
            None => Ok((rest, path)),
        },
    }
}

/// For a process that runs one generator command and exits (the
/// `generator` binary, `cena generate`): before a patch command, keeps the
/// other cores spinning until its tessellation's threads start, so they
/// find their cores awake (reading and parsing the file before them takes
/// 1–2 ms, waking a halted virtual core 2–4; see `cena_mesh::threads`).
/// Only for patches: a box or a sphere is built on one thread first, for
/// longer than the spin lasts, and a spinning core beside it cost the box
/// 4 ms. Not for a process that makes many models or does other work (the
/// viewer, `cena conformance`): there the spin would only take cores.
pub fn wake_cores_for(args: &[String]) {
    let Ok(o) = take_options(args) else { return };
    if o.words
        .first()
        .is_some_and(|w| cena_kit::is_patch_primitive(w))
    {
        // Detached: the spinners stop on their own.
        drop(cena_mesh::threads::wake_cores(PATCH_WAKE));
    }
}

/// Generates the model the words ask for and writes it; returns the mesh
/// and the path written (`force` lifts the vertex limit, as `--force` does).
pub fn generate(args: &[String], force: bool) -> anyhow::Result<(Mesh, PathBuf)> {
    let o = take_options(args)?;
    let force = force || o.force;
    let (params, out) = split_output(&o.words)?;
    let mesh = build_limited(params, o.layout, (!force).then_some(DEFAULT_VERTEX_LIMIT))?;
    write_model(&out, &mesh)?;
    Ok((mesh, out))
}

/// Generates and writes the model a course command line asks for, e.g.
/// `["sphere", "1", "10", "10", "sphere_1_10_10.3d"]` (a leading
/// `generator` is skipped), and returns the path written. `--force` and
/// `--uv LAYOUT` may stand anywhere among the words; without `--uv` the
/// course's texture layout is used. Used by the conformance command with
/// the commands found in the course XML comments.
pub fn generate_from_args(args: &[String], force: bool) -> anyhow::Result<PathBuf> {
    let args = match args.first() {
        Some(first) if first == "generator" => &args[1..],
        _ => args,
    };
    let o = take_options(args)?;
    let (params, out) = split_output(&o.words)?;
    let limit = (!(force || o.force)).then_some(DEFAULT_VERTEX_LIMIT);
    if cena_mesh::ModelFormat::from_path(&out) == Some(cena_mesh::ModelFormat::ThreeD)
        && let Some(pieces) = cena_kit::build_pieces(&cena_source::Disk, params, o.layout, limit)
            .map_err(words_error)?
    {
        // Nothing needs the whole mesh: written a piece at a time.
        cena_mesh::write_pieces(&out, &*pieces)?;
        return Ok(out);
    }
    write_model(&out, &build_limited(params, o.layout, limit)?)?;
    Ok(out)
}

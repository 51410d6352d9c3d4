//! Scene files for cena. Both XML dialects (the course's `<world>` and the
//! 2021 `<scene>`) load into one [`Scene`], so the renderer never knows
//! which dialect a file was written in; the dialect only picks the [`Look`]
//! the app draws it in.
//!
//! Loading reads only XML: mesh and texture files are recorded (each
//! distinct file once, as a [`MeshId`] or [`TextureId`]) and checked for
//! existence, but never parsed here; the renderer loads them.
//!
//! ```
//! let xml = r#"<world><group><transform><translate x="1" y="0" z="0"/></transform>
//!   <models><model file="box.3d"/></models></group></world>"#;
//! let opts = cena_scene::LoadOptions { check_files: false };
//! let scene = cena_scene::load_str_with(xml, "demo.xml".as_ref(), &opts).unwrap();
//! let instances = scene.world_transforms(0.0);
//! assert_eq!(instances[0].world.w_axis.x, 1.0);
//! ```

mod after_root;
pub mod animation;
mod chunked;
mod color_state;
mod common;
mod curve_limits;
mod encoding;
pub mod error;
pub mod eval;
mod eval_look;
mod eval_parallel;
mod eval_program;
mod expand;
mod few;
mod limits;
mod loader;
pub mod look;
pub mod model;
mod parts;
mod paths;
mod repair;
mod scene2021;
mod world;
mod xml;

use std::path::Path;
use std::sync::Arc;

/// Where a scene's files are read from ([`load_from`]): the `cena-source`
/// crate, re-exported so callers need no dependency of their own.
pub use cena_source as source;
use cena_source::{Disk, EntryKind, Source};
pub use common::{DEFAULT_WINDOW, WINDOW_2021};
pub use encoding::looks_utf16;
pub use error::SceneError;
pub use eval::{CURVE_SAMPLES, Curve, normal_matrix};
pub use eval_parallel::{EvalPlan, PARALLEL_MIN_WORK};
pub use limits::{DEFAULT_MAX_INSTANCES, Limits, LoadStats};
pub use loader::LoadOptions;
pub use look::{Look, LookRules, NormalRule, TextureFilter};
pub use model::*;
pub use paths::{Located, locate_file, locate_file_in};

/// Loads the scene file at `path`, checking that its model files exist.
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    load_with(path, &LoadOptions::default())
}

/// Loads the scene file at `path` with the given strictness, under the
/// process's budget ([`Limits::process_default`]).
pub fn load_with(path: &Path, opts: &LoadOptions) -> Result<Scene, SceneError> {
    load_with_limits(path, opts, &Limits::process_default())
}

/// Loads the scene file at `path` under the budget `limits`: what it
/// expands to through its includes is counted as it is read, and a scene
/// that passes the budget is a [`SceneError::TooLarge`].
pub fn load_with_limits(
    path: &Path,
    opts: &LoadOptions,
    limits: &Limits,
) -> Result<Scene, SceneError> {
    load_with_stats(path, opts, limits, &mut LoadStats::default())
}

/// [`load_with_limits`], recording in `stats` where the time went.
pub fn load_with_stats(
    path: &Path,
    opts: &LoadOptions,
    limits: &Limits,
    stats: &mut LoadStats,
) -> Result<Scene, SceneError> {
    load_from_with_stats(Arc::new(Disk), path, opts, limits, stats)
}

/// Loads the scene file at `path` from `source` (files held in memory,
/// the viewer's unsaved edits over the disk, ...) rather than the disk:
/// the scene, its includes and the files it names are all read, listed
/// and checked there, under the process's budget. Paths, messages and
/// warnings are those [`load_with`] gives for the same files on a Linux
/// disk.
pub fn load_from(
    source: Arc<dyn Source>,
    path: &Path,
    opts: &LoadOptions,
) -> Result<Scene, SceneError> {
    let limits = Limits::process_default();
    load_from_with_stats(source, path, opts, &limits, &mut LoadStats::default())
}

/// [`load_from`] under the budget `limits`, recording in `stats` where the
/// time went.
pub fn load_from_with_stats(
    source: Arc<dyn Source>,
    path: &Path,
    opts: &LoadOptions,
    limits: &Limits,
    stats: &mut LoadStats,
) -> Result<Scene, SceneError> {
    let start = web_time::Instant::now();
    if let Some(EntryKind::File { len }) = source.kind(path)
        && len > limits.max_bytes
    {
        return Err(SceneError::FileTooLarge {
            path: path.to_path_buf(),
            size: len,
            limit: limits.max_bytes,
        });
    }
    let bytes = source.read(path).map_err(|reason| SceneError::Io {
        path: path.to_path_buf(),
        reason,
    })?;
    let mut warnings = Vec::new();
    let src = xml::SourceText::decode(path, bytes, &mut warnings);
    stats.read = start.elapsed();
    parts::load_source(source, src, opts, limits, warnings, stats)
}

/// Loads a scene from its text; `path` is where it claims to live, used in
/// messages and to resolve its relative paths. Model files are checked.
pub fn load_str(xml: &str, path: &Path) -> Result<Scene, SceneError> {
    load_str_with(xml, path, &LoadOptions::default())
}

/// [`load_str`] with the given strictness, under the process's budget.
pub fn load_str_with(xml: &str, path: &Path, opts: &LoadOptions) -> Result<Scene, SceneError> {
    load_str_with_limits(xml, path, opts, &Limits::process_default())
}

/// [`load_str_with`] under the budget `limits`.
pub fn load_str_with_limits(
    xml: &str,
    path: &Path,
    opts: &LoadOptions,
    limits: &Limits,
) -> Result<Scene, SceneError> {
    load_str_from(Arc::new(Disk), xml, path, opts, limits)
}

/// [`load_str_with_limits`] with the scene's includes read, and the files
/// it names checked, in `source` instead of on the disk.
pub fn load_str_from(
    source: Arc<dyn Source>,
    xml: &str,
    path: &Path,
    opts: &LoadOptions,
    limits: &Limits,
) -> Result<Scene, SceneError> {
    let text = xml.strip_prefix('\u{feff}').unwrap_or(xml).to_string();
    let mut stats = LoadStats::default();
    parts::load_source(
        source,
        xml::SourceText::new(path, text),
        opts,
        limits,
        Vec::new(),
        &mut stats,
    )
}

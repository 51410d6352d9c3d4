//! State shared while loading one scene and its includes, and the helpers
//! both dialects use to read attributes: case-insensitive names, numbers
//! that must be finite, warnings for whatever is not understood.
//!
//! This file holds what lives for the whole load: the options, the
//! [`Loader`] and the entries and templates it gathers. The per-file
//! context and its helpers are in the submodules, re-exported here so the
//! dialects name everything as `crate::loader::…`:
//! - `cx`: the [`Cx`] of one file, its positions, warnings and elements;
//! - `attributes`: reading and checking attribute values;
//! - `files`: the model and texture files a scene names;
//! - `materials`: the table that shares materials among models.

mod attributes;
mod cx;
mod files;
mod materials;

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use cena_source::{Disk, Source};

use crate::color_state::ColorState;
use crate::error::SceneError;
use crate::limits::{Counts, Limits};
use crate::model::{FileRef, MeshId, Node, NodeId, Span, TextureId, Warning};

pub(crate) use attributes::parse_number;
pub(crate) use cx::{Cx, push_one, tag};
pub(crate) use files::normalize;
pub(crate) use materials::Materials;

/// An element of the parsed XML tree.
pub(crate) type XNode<'a, 'i> = roxmltree::Node<'a, 'i>;

/// How strict loading is about the files a scene names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LoadOptions {
    /// Check that every model file exists (an error naming the `<model>` if
    /// not) and every texture (a warning: the renderer draws a checkerboard).
    /// Turn it off to read a scene whose models are not generated yet.
    pub check_files: bool,
}

impl Default for LoadOptions {
    fn default() -> Self {
        LoadOptions { check_files: true }
    }
}

/// How deep `<input>` includes may nest before we call it a mistake.
const MAX_INCLUDE_DEPTH: usize = 64;

/// One item of a file's groups, in document order: a group read from the
/// file, or an `<input>` that splices in another file's groups there.
/// Parents are ids of earlier entries of the same file (`None`: wherever
/// the file itself is spliced in).
pub(crate) enum Entry {
    Node(Node),
    Include {
        /// Index into [`Loader::templates`].
        template: u32,
        parent: Option<NodeId>,
        /// The byte offset of the `<input>`, for the 2021 colour order.
        offset: u32,
        /// Where its `file` attribute is, for budget errors.
        span: Span,
    },
}

/// A file read once, however often it is included: its entries, the
/// 2021 colour state it records (keys relative to the file), and what it
/// expands to with its own includes.
pub(crate) struct Template {
    pub entries: Vec<Entry>,
    pub colors: ColorState,
    pub counts: Counts,
}

/// Everything gathered across the scene file and its includes.
#[derive(Default)]
pub(crate) struct Loader {
    pub opts: LoadOptions,
    /// Where files are read from (`None`: the disk).
    source: Option<Arc<dyn Source>>,
    pub limits: Limits,
    /// The groups of the file being read.
    pub entries: Vec<Entry>,
    /// Every file read so far, each once; the scene file's comes last.
    pub templates: Vec<Template>,
    /// The template of each file read, by [`include_key`](crate::parts).
    pub template_of: HashMap<PathBuf, u32>,
    /// What the scene expands to so far: every file open on the include
    /// chain counted as far as it is read, each earlier include in full.
    pub total: Counts,
    /// Bytes of scene files read, each file once.
    pub bytes_read: u64,
    pub meshes: Vec<FileRef>,
    mesh_ids: HashMap<PathBuf, MeshId>,
    pub textures: Vec<FileRef>,
    texture_ids: HashMap<PathBuf, TextureId>,
    pub warnings: Vec<Warning>,
    pub sources: Vec<PathBuf>,
    /// The files being included, outermost first, for cycle errors.
    pub include_chain: Vec<PathBuf>,
    /// The `<input>` elements that led to the file being read, outermost
    /// first, for budget errors.
    pub input_spans: Vec<Span>,
    /// The 2021 dialect's `<color>` state of the file being read, resolved
    /// once everything is read.
    pub colors: ColorState,
    /// The distinct materials so far, so models share them.
    pub materials: Materials,
}

impl Loader {
    pub fn new(opts: LoadOptions, limits: Limits, source: Arc<dyn Source>) -> Loader {
        Loader {
            opts,
            limits,
            source: Some(source),
            ..Default::default()
        }
    }

    /// Where the scene's files are read from.
    pub fn source(&self) -> &dyn Source {
        self.source.as_deref().unwrap_or(&Disk)
    }

    /// Adds a node of the file being read under `parent` (or at the file's
    /// top level when `None`), counting it and its models against the
    /// budget first.
    pub fn add_node(
        &mut self,
        mut node: Node,
        parent: Option<NodeId>,
    ) -> Result<NodeId, SceneError> {
        self.total.groups += 1;
        self.total.instances += node.models.len() as u64;
        self.check_budget(&node.span, &[])?;
        let id = NodeId(self.entries.len() as u32);
        node.parent = parent;
        // A group's one transform and one model are inline; longer lists
        // are moved into blocks of exactly their size.
        node.transforms.fit();
        node.models.fit();
        self.entries.push(Entry::Node(node));
        Ok(id)
    }

    /// An error at `span` when the counts so far pass the budget; `more`
    /// is added to the chain of `<input>`s (the one at `span`, when it is
    /// the include that passed it).
    pub fn check_budget(&self, span: &Span, more: &[Span]) -> Result<(), SceneError> {
        let Some((what, limit, reached)) = self.total.over(&self.limits) else {
            return Ok(());
        };
        let mut chain = self.input_spans.clone();
        chain.extend_from_slice(more);
        Err(SceneError::TooLarge {
            span: span.clone(),
            what,
            limit,
            reached,
            chain,
        })
    }

    /// The `<input>`s inside template `t` that make most of what it
    /// expands to, outermost first: at each level the include that expands
    /// to the most, down to a file that includes nothing.
    pub fn heaviest_includes(&self, mut t: u32) -> Vec<Span> {
        let mut path = Vec::new();
        while let Some(tpl) = self.templates.get(t as usize) {
            // The first of the heaviest, so the chain names the earliest line.
            let mut heaviest: Option<(u32, &Span, (u64, u64, u64))> = None;
            for e in &tpl.entries {
                if let Entry::Include { template, span, .. } = e {
                    let c = self.templates[*template as usize].counts;
                    let weight = (c.instances, c.groups, c.curve_points);
                    if heaviest.is_none_or(|(_, _, w)| weight > w) {
                        heaviest = Some((*template, span, weight));
                    }
                }
            }
            let Some((next, span, _)) = heaviest else {
                break;
            };
            path.push(span.clone());
            t = next;
        }
        path
    }

    /// Counts `n` more bytes of scene files read, for the file at `span`'s
    /// `<input>`.
    pub fn count_bytes(&mut self, n: u64, span: &Span) -> Result<(), SceneError> {
        self.bytes_read = self.bytes_read.saturating_add(n);
        if self.bytes_read <= self.limits.max_bytes {
            return Ok(());
        }
        let mut chain = self.input_spans.clone();
        chain.push(span.clone());
        Err(SceneError::TooLarge {
            span: span.clone(),
            what: "bytes of scene files",
            limit: self.limits.max_bytes,
            reached: self.bytes_read,
            chain,
        })
    }

    /// Records a file read, once.
    pub fn note_source(&mut self, path: &Path) {
        if !self.sources.iter().any(|p| p == path) {
            self.sources.push(path.to_path_buf());
        }
    }

    /// Enters an included file, failing on a cycle or runaway depth.
    pub fn enter_include(&mut self, key: PathBuf, span: &Span) -> Result<(), SceneError> {
        if self.include_chain.contains(&key) {
            let mut chain = self.include_chain.clone();
            chain.push(key);
            return Err(SceneError::IncludeCycle {
                span: span.clone(),
                chain,
            });
        }
        if self.include_chain.len() >= MAX_INCLUDE_DEPTH {
            return Err(SceneError::Invalid {
                span: span.clone(),
                message: format!(
                    "includes nest more than {MAX_INCLUDE_DEPTH} deep (expected a shallower chain of <input> files)"
                ),
            });
        }
        self.include_chain.push(key);
        Ok(())
    }
}

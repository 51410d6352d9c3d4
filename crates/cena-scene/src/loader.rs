//! State shared while loading one scene and its includes, and the helpers
//! both dialects use to read attributes: case-insensitive names, numbers
//! that must be finite, warnings for whatever is not understood.

use std::borrow::Cow;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use cena_source::{Disk, EntryKind, Source};

use glam::Vec3;
use roxmltree::Attribute;

use crate::color_state::{ColorState, DocKey};
use crate::error::SceneError;
use crate::limits::{Counts, Limits};
use crate::model::{Few, FileRef, Material, MeshId, Node, NodeId, Span, TextureId, Warning};
use crate::xml::SourceText;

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

/// The distinct materials of one load, each in one shared allocation that
/// every model with that material points to ([`crate::Model::material`]):
/// a million models of one colour hold one material.
#[derive(Default)]
pub(crate) struct Materials {
    /// The material handed out last: models mostly repeat their
    /// neighbour's, which then costs one comparison.
    last: Option<Arc<Material>>,
    /// Every distinct one, by its bits, up to [`MAX_SHARED_MATERIALS`].
    seen: HashMap<[u32; 13], Arc<Material>>,
}

/// Past this many distinct materials (a scene of a colour per model)
/// new ones are no longer remembered, so the table stays small; they are
/// then shared only with their neighbours.
const MAX_SHARED_MATERIALS: usize = 4096;

impl Materials {
    /// The shared allocation of `m`: one that holds exactly its bits (so
    /// `-0.0` and `0.0` stay apart, as they were in each model's copy).
    pub fn intern(&mut self, m: Material) -> Arc<Material> {
        let key = material_bits(&m);
        if let Some(last) = &self.last
            && material_bits(last) == key
        {
            return last.clone();
        }
        let shared = match self.seen.get(&key) {
            Some(a) => a.clone(),
            None => {
                let a = Arc::new(m);
                if self.seen.len() < MAX_SHARED_MATERIALS {
                    self.seen.insert(key, a.clone());
                }
                a
            }
        };
        self.last = Some(shared.clone());
        shared
    }
}

/// A material's numbers as bits, its key in [`Materials`].
fn material_bits(m: &Material) -> [u32; 13] {
    let mut k = [0; 13];
    let vs = [m.diffuse, m.ambient, m.specular, m.emissive];
    for (i, v) in vs.iter().enumerate() {
        k[3 * i] = v.x.to_bits();
        k[3 * i + 1] = v.y.to_bits();
        k[3 * i + 2] = v.z.to_bits();
    }
    k[12] = m.shininess.to_bits();
    k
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

/// The context of one file being read: the shared loader, the file's text,
/// and the folder its relative paths resolve against.
pub(crate) struct Cx<'s> {
    pub l: &'s mut Loader,
    pub src: &'s SourceText,
    pub dir: PathBuf,
    /// Where in the file the parsed piece that nodes come from starts: 0
    /// for a file parsed whole, a child's offset when it is read on its
    /// own ([`crate::chunked`]). Added to every offset roxmltree gives.
    pub base: usize,
    /// The last model file name as written and its id: files of many
    /// models mostly repeat one name, which then needs no path work.
    last_mesh: Option<(String, MeshId)>,
}

/// Lower-case tag name, since real files vary the case (borrowed when it
/// is lower case already, as nearly every name is).
pub(crate) fn tag<'i>(n: XNode<'_, 'i>) -> Cow<'i, str> {
    let name = n.tag_name().name();
    if name.bytes().any(|b| b.is_ascii_uppercase()) {
        Cow::Owned(name.to_ascii_lowercase())
    } else {
        Cow::Borrowed(name)
    }
}

impl Cx<'_> {
    pub fn new<'s>(l: &'s mut Loader, src: &'s SourceText) -> Cx<'s> {
        let dir = src.path.parent().map(Path::to_path_buf).unwrap_or_default();
        Cx {
            l,
            src,
            dir,
            base: 0,
            last_mesh: None,
        }
    }

    /// Where `n` is in its file; the offsets of the `<input>`s that
    /// splice the file in are put before it when the scene is built.
    pub fn doc_key(&self, n: XNode) -> DocKey {
        vec![self.offset(n) as u32]
    }

    /// The byte offset of `n` in the parsed text of its file.
    pub fn offset(&self, n: XNode) -> usize {
        self.base + n.range().start
    }

    /// An error at the `<light>` `c` when the scene already has `so_far`
    /// lights, the budget's worth.
    pub fn count_light(&self, c: XNode, so_far: usize) -> Result<(), SceneError> {
        let limit = self.l.limits.max_lights;
        if (so_far as u64) < limit {
            return Ok(());
        }
        Err(SceneError::TooLarge {
            span: self.span(c),
            what: "lights",
            limit,
            reached: so_far as u64 + 1,
            chain: Vec::new(),
        })
    }

    /// Counts the `n` points of the timed `<translate>` `c` against the
    /// budget, before they are read.
    pub fn count_curve_points(&mut self, c: XNode, n: usize) -> Result<(), SceneError> {
        let n = n as u64;
        let per_curve = self.l.limits.max_points_per_curve;
        if n > per_curve {
            return Err(SceneError::Invalid {
                span: self.span(c),
                message: format!(
                    "this <translate> has {} points, more than the {} one curve may have (expected a shorter path)",
                    crate::limits::thousands(n),
                    crate::limits::thousands(per_curve)
                ),
            });
        }
        self.l.total.curve_points += n;
        self.l.check_budget(&self.span(c), &[])
    }

    pub fn span(&self, n: XNode) -> Span {
        self.src.span_at(self.offset(n))
    }

    pub fn attr_span(&self, a: &Attribute) -> Span {
        self.src.span_at(self.base + a.range().start)
    }

    pub fn warn(&mut self, span: Span, message: impl Into<String>) {
        self.l.warnings.push(Warning {
            span,
            message: message.into(),
        });
    }

    /// The attribute called `name`, in any case.
    pub fn attr<'a, 'i>(&self, n: XNode<'a, 'i>, name: &str) -> Option<Attribute<'a, 'i>> {
        n.attributes().find(|a| a.name().eq_ignore_ascii_case(name))
    }

    /// Warns about each attribute of `n` not in `known` (lower case).
    pub fn known_attrs(&mut self, n: XNode, known: &[&str]) {
        for a in n.attributes() {
            // Compared without lowercasing a copy: every attribute of every
            // element passes here.
            if !known.iter().any(|k| a.name().eq_ignore_ascii_case(k)) {
                let expected = if known.is_empty() {
                    "none".to_string()
                } else {
                    // Each name once (a dialect's spelling may equal the other's).
                    let mut names: Vec<&str> = Vec::with_capacity(known.len());
                    for k in known {
                        if !names.contains(k) {
                            names.push(k);
                        }
                    }
                    names.join(", ")
                };
                let span = self.attr_span(&a);
                self.warn(
                    span,
                    format!(
                        "unknown attribute `{}` on <{}> ignored (expected: {expected})",
                        a.name(),
                        n.tag_name().name()
                    ),
                );
            }
        }
    }

    /// The element children of `n`, warning about stray text between them
    /// (such as the extra `>` of `/>>`), which is ignored. Every warning is
    /// made before the first element is handed out, as when they were
    /// gathered into a vector, but no vector is allocated.
    pub fn children<'a, 'i>(
        &mut self,
        n: XNode<'a, 'i>,
    ) -> impl Iterator<Item = XNode<'a, 'i>> + use<'a, 'i> {
        for c in n.children() {
            if c.is_text() {
                let text = c.text().unwrap_or("");
                if let Some(off) = text.find(|ch: char| !ch.is_whitespace()) {
                    let shown: String = text.trim().chars().take(20).collect();
                    let span = self.src.span_at(self.offset(c) + off);
                    self.warn(
                        span,
                        format!("stray text `{shown}` in <{}> ignored", n.tag_name().name()),
                    );
                }
            }
        }
        n.children().filter(|c| c.is_element())
    }

    /// Runs `each` on every `<item>` child of a list element such as
    /// `<lights>` or `<models>` (which takes no attributes), warning about
    /// anything else in document order, as it is reached.
    pub fn each_item<'a, 'i>(
        &mut self,
        list: XNode<'a, 'i>,
        item: &str,
        mut each: impl FnMut(&mut Self, XNode<'a, 'i>) -> Result<(), SceneError>,
    ) -> Result<(), SceneError> {
        self.known_attrs(list, &[]);
        let parent = tag(list);
        for c in self.children(list) {
            if tag(c) == item {
                each(self, c)?;
            } else {
                self.unknown_element(c, &parent, item);
            }
        }
        Ok(())
    }

    /// The empty node for a `<group>` (both dialects: an optional `name`,
    /// nothing else as attributes); the caller fills in its contents.
    pub fn group_node(&mut self, g: XNode) -> Node {
        self.known_attrs(g, &["name"]);
        Node {
            name: self.attr(g, "name").map(|a| a.value().into()),
            parent: None,
            transforms: Few::new(),
            models: Few::new(),
            children: Vec::new(),
            span: self.span(g),
        }
    }

    /// Warns that `n` is not understood where it is.
    pub fn unknown_element(&mut self, n: XNode, parent: &str, expected: &str) {
        let span = self.span(n);
        self.warn(
            span,
            format!(
                "unknown element <{}> in <{parent}> ignored (expected {expected})",
                n.tag_name().name()
            ),
        );
    }

    /// A finite number, or `None` when the attribute is absent.
    pub fn num(&mut self, n: XNode, name: &str) -> Result<Option<f32>, SceneError> {
        let Some(a) = self.attr(n, name) else {
            return Ok(None);
        };
        parse_number(a.value()).map(Some).ok_or_else(|| {
            let hint = if a.value().contains(',') {
                "a number such as 0.5 (with a dot, not a comma)"
            } else {
                "a finite number such as 1, -2.5 or 1e-3"
            };
            self.bad_value(&a, hint)
        })
    }

    /// A finite number, or `default` when absent.
    pub fn num_or(&mut self, n: XNode, name: &str, default: f32) -> Result<f32, SceneError> {
        Ok(self.num(n, name)?.unwrap_or(default))
    }

    /// Three numbered attributes into a vector, each defaulting on its own.
    pub fn vec3(&mut self, n: XNode, names: [&str; 3], default: Vec3) -> Result<Vec3, SceneError> {
        Ok(Vec3::new(
            self.num_or(n, names[0], default.x)?,
            self.num_or(n, names[1], default.y)?,
            self.num_or(n, names[2], default.z)?,
        ))
    }

    /// An error for attribute `a` whose value is not what it must be.
    pub fn bad_value(&self, a: &Attribute, expected: &str) -> SceneError {
        SceneError::BadValue {
            span: self.attr_span(a),
            attribute: a.name().to_string(),
            value: a.value().to_string(),
            expected: expected.to_string(),
        }
    }

    /// A required attribute, or an error saying what it is for.
    pub fn required<'a, 'i>(
        &self,
        n: XNode<'a, 'i>,
        name: &str,
        expected: &str,
    ) -> Result<Attribute<'a, 'i>, SceneError> {
        self.attr(n, name)
            .ok_or_else(|| SceneError::MissingAttribute {
                span: self.span(n),
                element: n.tag_name().name().to_string(),
                attribute: name.to_string(),
                expected: expected.to_string(),
            })
    }

    /// A boolean written as true/false, 1/0 or yes/no in any case.
    pub fn flag(&mut self, n: XNode, name: &str) -> Result<Option<bool>, SceneError> {
        let Some(a) = self.attr(n, name) else {
            return Ok(None);
        };
        match a.value().trim().to_ascii_lowercase().as_str() {
            "true" | "1" | "yes" | "on" => Ok(Some(true)),
            "false" | "0" | "no" | "off" => Ok(Some(false)),
            _ => Err(self.bad_value(&a, "true or false")),
        }
    }

    /// A path as written, resolved against this file's folder (the key
    /// under which each file gets its id).
    pub fn resolve(&self, written: &str) -> PathBuf {
        normalize(&self.dir.join(written.trim()))
    }

    /// The file the path in attribute `a` names ([`crate::locate_file`]),
    /// warning at the attribute when it had to forgive a `\` or the case.
    pub fn locate(&mut self, a: &Attribute) -> PathBuf {
        let found = crate::paths::locate_file_in(self.l.source(), &self.dir, a.value());
        if let Some(note) = found.note {
            let span = self.attr_span(a);
            self.warn(span, note);
        }
        found.path
    }

    /// The shared id of the model file named by `a`, checking it exists.
    pub fn mesh(&mut self, a: &Attribute, span: Span) -> Result<MeshId, SceneError> {
        if let Some((written, id)) = &self.last_mesh
            && written == a.value()
        {
            return Ok(*id);
        }
        let id = self.mesh_uncached(a, span)?;
        self.last_mesh = Some((a.value().to_string(), id));
        Ok(id)
    }

    /// [`Cx::mesh`] without the last-name shortcut.
    fn mesh_uncached(&mut self, a: &Attribute, span: Span) -> Result<MeshId, SceneError> {
        let key = self.resolve(a.value());
        if let Some(&id) = self.l.mesh_ids.get(&key) {
            return Ok(id);
        }
        if a.value().trim().is_empty() {
            return Err(self.bad_value(a, "a model file name such as sphere.3d"));
        }
        let path = self.locate(a);
        let id = match self.l.mesh_ids.get(&path) {
            Some(&id) => id,
            None => {
                let kind = match self.l.opts.check_files {
                    true => self.l.source().kind(&path),
                    false => Some(EntryKind::File { len: 0 }),
                };
                if let Some(k @ (EntryKind::Dir | EntryKind::Other)) = kind {
                    let what = if k == EntryKind::Dir {
                        "a folder"
                    } else {
                        "not a regular file"
                    };
                    return Err(SceneError::Invalid {
                        span: self.attr_span(a),
                        message: format!(
                            "{} is {what}, not a model file (expected a file such as sphere.3d)",
                            path.display()
                        ),
                    });
                }
                if kind.is_none() {
                    return Err(SceneError::MissingFile {
                        span: self.attr_span(a),
                        what: "model",
                        path,
                    });
                }
                let id = MeshId(self.l.meshes.len() as u32);
                self.l.meshes.push(FileRef {
                    written: a.value().trim().to_string(),
                    path: path.clone(),
                    span,
                });
                id
            }
        };
        self.l.mesh_ids.insert(key, id);
        self.l.mesh_ids.insert(path, id);
        Ok(id)
    }

    /// The shared id of the texture named by `a`; a missing file is a
    /// warning, since the renderer can still draw a placeholder.
    pub fn texture(&mut self, a: &Attribute) -> Result<TextureId, SceneError> {
        let key = self.resolve(a.value());
        if let Some(&id) = self.l.texture_ids.get(&key) {
            return Ok(id);
        }
        if a.value().trim().is_empty() {
            return Err(self.bad_value(a, "an image file name such as earth.jpg"));
        }
        let path = self.locate(a);
        let id = match self.l.texture_ids.get(&path) {
            Some(&id) => id,
            None => self.new_texture(a, path.clone()),
        };
        self.l.texture_ids.insert(key, id);
        self.l.texture_ids.insert(path, id);
        Ok(id)
    }

    /// Records a texture not seen before, warning when it does not exist.
    fn new_texture(&mut self, a: &Attribute, path: PathBuf) -> TextureId {
        let span = self.attr_span(a);
        if self.l.opts.check_files && !self.l.source().is_file(&path) {
            self.warn(
                span.clone(),
                format!(
                    "texture file not found: {} (a checkerboard is drawn instead)",
                    path.display()
                ),
            );
        }
        let id = TextureId(self.l.textures.len() as u32);
        self.l.textures.push(FileRef {
            written: a.value().trim().to_string(),
            path,
            span,
        });
        id
    }
}

/// Pushes `x` onto a group's transforms or models: the first is kept
/// inline ([`Few`]), so most groups allocate nothing for either.
pub(crate) fn push_one<T>(v: &mut Few<T>, x: T) {
    v.push(x);
}

/// Parses a finite f32, allowing surrounding spaces; NaN and infinities are
/// refused because no transform or colour can use them.
pub(crate) fn parse_number(s: &str) -> Option<f32> {
    let s = s.trim();
    // A whole number of up to seven digits (as most coordinates of
    // generated scenes are) is exact in an f32: the same value the full
    // parse gives, without it.
    let digits = s.strip_prefix('-').unwrap_or(s);
    if (1..=7).contains(&digits.len()) && digits.bytes().all(|b| b.is_ascii_digit()) {
        let n = digits
            .bytes()
            .fold(0u32, |n, b| n * 10 + u32::from(b - b'0')) as f32;
        return Some(if digits.len() < s.len() { -n } else { n });
    }
    s.parse::<f32>().ok().filter(|v| v.is_finite())
}

/// Removes `.` and folds `..` without touching the file system, so the same
/// file named two ways gets one id.
pub(crate) fn normalize(p: &Path) -> PathBuf {
    cena_source::normalize(p)
}

#[cfg(test)]
mod number_tests {
    use super::parse_number;

    #[test]
    fn whole_numbers_parse_as_the_full_parse_does() {
        let std = |s: &str| s.trim().parse::<f32>().ok().filter(|v| v.is_finite());
        let mut cases: Vec<String> = (0..10_000_000u32)
            .step_by(997)
            .chain([0, 1, 9, 10, 9_999_999, 8_388_609, 1_234_567])
            .flat_map(|n| [format!("{n}"), format!("-{n}"), format!(" {n:07} ")])
            .collect();
        cases.extend(
            [
                "-0",
                "00",
                "-",
                "",
                " ",
                "12345678",
                "+5",
                "1.5",
                "-2.25",
                "1e3",
                "0x1",
                "1 2",
                "٣",
                "-00000001",
                "inf",
                "NaN",
            ]
            .map(String::from),
        );
        for s in &cases {
            assert_eq!(
                parse_number(s).map(f32::to_bits),
                std(s).map(f32::to_bits),
                "{s:?}"
            );
        }
    }
}

//! The context of one file being read ([`Cx`]): where its nodes are in the
//! text, its warnings, the budget counts made while reading it, and walking
//! its elements. Apart from the shared [`Loader`] state because a `Cx`
//! lives for one file (or one parsed piece of it) while the loader lives
//! for the whole load; the attribute and file helpers on `Cx` are in the
//! sibling modules `attributes` and `files`.

use std::borrow::Cow;
use std::path::{Path, PathBuf};

use roxmltree::Attribute;

use super::{Loader, XNode};
use crate::color_state::DocKey;
use crate::error::SceneError;
use crate::model::{Few, MeshId, Node, Span, Warning};
use crate::xml::SourceText;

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
    pub(super) last_mesh: Option<(String, MeshId)>,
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
}

/// Pushes `x` onto a group's transforms or models: the first is kept
/// inline ([`Few`]), so most groups allocate nothing for either.
pub(crate) fn push_one<T>(v: &mut Few<T>, x: T) {
    v.push(x);
}

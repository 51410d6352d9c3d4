//! Reading a document's elements (their children, attributes and tags) and
//! the history and saving operations the viewer builds on: merging a drag
//! into one undo step, and saving the scene under another name.

use std::path::{Path, PathBuf};

use crate::locate::{elements, find, named, parse};
use crate::{Document, Edit, EditError, ElemRef, SourceFile};

/// Escapes `value` for an attribute written in double quotes (for the
/// markup of [`Edit::InsertElement`]).
pub fn escape_attr(value: &str) -> String {
    crate::locate::escape(value, '"')
}

impl Document {
    /// `f` of the element `at` names, with its file's text; `None` when
    /// `at` names nothing or its file does not parse. Every query here
    /// reads the current text this way.
    fn with_element<R>(
        &self,
        at: &ElemRef,
        f: impl FnOnce(roxmltree::Node<'_, '_>, &SourceFile) -> R,
    ) -> Option<R> {
        let file = self.files.get(at.file)?;
        let mut holder = String::new();
        let p = parse(file, &mut holder).ok()?;
        let n = find(&p, at).ok()?;
        Some(f(n, file))
    }

    /// The element children of `at` whose tag is `name` (case-insensitive,
    /// as the loader reads tags), in document order. Empty when `at` names
    /// nothing or its file does not parse.
    pub fn children(&self, at: &ElemRef, name: &str) -> Vec<ElemRef> {
        self.with_element(at, |n, _| {
            elements(n)
                .enumerate()
                .filter(|(_, c)| named(*c, name))
                .map(|(i, _)| {
                    let mut steps = at.steps.clone();
                    steps.push(i);
                    ElemRef {
                        file: at.file,
                        steps,
                    }
                })
                .collect()
        })
        .unwrap_or_default()
    }

    /// The control points of `group`'s curves — each `<translate>` with a
    /// `time` attribute, written directly in the group (2021 `<scene>`) or
    /// inside a `<transform>` (course `<world>`, or the 2021 dialect's
    /// block) — in document order, which is the loader's order of the
    /// group's Catmull-Rom transforms: one list of `<point>` elements per
    /// curve (other children of the translate are skipped, as the loader
    /// skips them). A point is edited with [`Edit::SetAttr`] on its `x`,
    /// `y`, `z`; the curve's `time` is another element's attribute and
    /// stays as written.
    pub fn curve_points(&self, group: &ElemRef) -> Vec<Vec<ElemRef>> {
        self.with_element(group, |g, _| curves_of(g, group))
            .unwrap_or_default()
    }
}

/// The point lists of `g`'s timed translates ([`Document::curve_points`]);
/// `group` names `g`.
fn curves_of(g: roxmltree::Node<'_, '_>, group: &ElemRef) -> Vec<Vec<ElemRef>> {
    let at = |steps: &[usize]| ElemRef {
        file: group.file,
        steps: group.steps.iter().chain(steps).copied().collect(),
    };
    let timed = |n: roxmltree::Node| {
        named(n, "translate")
            && n.attributes()
                .any(|a| a.name().eq_ignore_ascii_case("time"))
    };
    let points = |n: roxmltree::Node, steps: &[usize]| -> Vec<ElemRef> {
        elements(n)
            .enumerate()
            .filter(|(_, c)| named(*c, "point"))
            .map(|(k, _)| {
                let mut s = steps.to_vec();
                s.push(k);
                at(&s)
            })
            .collect()
    };
    let mut curves = Vec::new();
    for (i, c) in elements(g).enumerate() {
        if timed(c) {
            curves.push(points(c, &[i]));
        } else if named(c, "transform") {
            for (j, t) in elements(c).enumerate() {
                if timed(t) {
                    curves.push(points(t, &[i, j]));
                }
            }
        }
    }
    curves
}

impl Document {
    /// The first child of `at` named `name`, if any.
    pub fn child(&self, at: &ElemRef, name: &str) -> Option<ElemRef> {
        self.children(at, name).into_iter().next()
    }

    /// The root element of file `file` (the scene is file 0).
    pub fn root(file: crate::FileId) -> ElemRef {
        ElemRef {
            file,
            steps: Vec::new(),
        }
    }

    /// The value of attribute `name` of `at` (unescaped; the name matched
    /// case-insensitively, as the loader does), if present.
    pub fn attr(&self, at: &ElemRef, name: &str) -> Option<String> {
        self.with_element(at, |n, _| {
            n.attributes()
                .find(|a| a.name().eq_ignore_ascii_case(name))
                .map(|a| a.value().to_string())
        })?
    }

    /// How attribute `name` of `at` is spelled in the file (the loader
    /// matches names case-insensitively; a `SetAttr` must use the written
    /// spelling or it adds a second attribute), if present.
    pub fn attr_spelling(&self, at: &ElemRef, name: &str) -> Option<String> {
        self.with_element(at, |n, _| {
            n.attributes()
                .find(|a| a.name().eq_ignore_ascii_case(name))
                .map(|a| a.name().to_string())
        })?
    }

    /// The element's tag name, if `at` names an element.
    pub fn tag(&self, at: &ElemRef) -> Option<String> {
        self.with_element(at, |n, _| n.tag_name().name().to_string())
    }

    /// The 1-based line of the element's start (for messages and the panel).
    pub fn line_of(&self, at: &ElemRef) -> Option<u32> {
        self.with_element(at, |n, file| {
            file.text[..n.range().start].matches('\n').count() as u32 + 1
        })
    }

    /// Applies several edits as one undo step (a light's position is three
    /// attributes, one gesture). Each is planned on the text the previous
    /// ones left. On error the document is as it was.
    pub fn apply_all(&mut self, edits: Vec<Edit>) -> Result<(), EditError> {
        let mut step = Vec::with_capacity(edits.len());
        for edit in edits {
            match crate::locate::plan(self, &edit) {
                Ok(splice) => {
                    self.splice(&splice);
                    step.push(splice);
                }
                Err(e) => {
                    self.unsplice(&step);
                    return Err(e);
                }
            }
        }
        if !step.is_empty() {
            self.undo.push(step);
            self.redo.clear();
        }
        Ok(())
    }

    /// Applies `edits` in place of the last undo step: a gizmo drag or a
    /// dragged number makes many edits, and one undo should take back the
    /// whole gesture. The last step is undone and the edits planned on the
    /// text before it, so the caller must amend only with edits that set
    /// absolute values on the same elements as that step (the last ones
    /// win). With nothing to amend it is [`Document::apply_all`]. On error
    /// the document is as it was.
    pub fn amend_all(&mut self, edits: Vec<Edit>) -> Result<(), EditError> {
        if !self.can_undo() {
            return self.apply_all(edits);
        }
        let redo = std::mem::take(&mut self.redo);
        self.undo()?;
        let undone = self.redo.pop();
        match self.apply_all(edits) {
            Ok(()) => Ok(()),
            Err(e) => {
                if let Some(step) = undone {
                    for s in &step {
                        self.splice(s);
                    }
                    self.undo.push(step);
                }
                self.redo = redo;
                Err(e)
            }
        }
    }

    /// [`Document::amend_all`] with one edit.
    pub fn amend(&mut self, edit: Edit) -> Result<(), EditError> {
        self.amend_all(vec![edit])
    }

    fn unsplice(&mut self, step: &[crate::Splice]) {
        for s in step.iter().rev() {
            self.splice(&crate::Splice {
                file: s.file,
                at: s.at,
                old: s.new.clone(),
                new: s.old.clone(),
            });
        }
    }

    /// Writes the scene to `path` instead of its own file (changed includes
    /// are written in place, as [`Document::save`] does), and from then on
    /// the document is that file: later saves go there. Includes are found
    /// relative to the scene's folder, so saving into another folder may
    /// leave them behind; the paths written are returned.
    pub fn save_as(&mut self, path: &Path) -> Result<Vec<PathBuf>, EditError> {
        let bytes = self.files[0].bytes();
        cena_io::write_bytes_atomic(path, &bytes).map_err(|reason| EditError::Io {
            path: path.to_path_buf(),
            reason,
        })?;
        let scene = &mut self.files[0];
        scene.path = path.to_path_buf();
        scene.key = crate::key(path);
        scene.disk = bytes;
        let mut written = vec![path.to_path_buf()];
        written.extend(self.save()?);
        Ok(written)
    }
}

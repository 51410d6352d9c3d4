//! The files a scene names: paths resolved against the file being read,
//! and each distinct model or texture file recorded once under its
//! [`MeshId`] or [`TextureId`], checked for existence but never parsed.
//! Apart from the attribute helpers because this is the only part of
//! reading that looks at the [`Source`](cena_source::Source) the files
//! live in.

use std::path::{Path, PathBuf};

use cena_source::EntryKind;
use roxmltree::Attribute;

use super::Cx;
use crate::error::SceneError;
use crate::model::{FileRef, MeshId, Span, TextureId};

impl Cx<'_> {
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

/// Removes `.` and folds `..` without touching the file system, so the same
/// file named two ways gets one id.
pub(crate) fn normalize(p: &Path) -> PathBuf {
    cena_source::normalize(p)
}

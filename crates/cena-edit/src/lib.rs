//! Editing cena scene files in place, GPU-free: every edit path (the
//! viewer's gizmo and panel, scripted edits) goes through a [`Document`].
//!
//! A document holds each file's text as written (the scene and its
//! `<input>` includes) and never re-serialises a tree: an [`Edit`] is
//! located through roxmltree's source ranges and applied as a text splice,
//! so comments, indentation, attribute order, quote style, unknown
//! elements, line ends and the byte-order mark stay byte for byte. Each
//! applied edit records its inverse splices, for [`Document::undo`] and
//! [`Document::redo`]; [`Document::save`] writes only the changed files,
//! atomically (through `cena-io`).
//!
//! Files the scene loader repairs: the slips whose repair keeps byte
//! offsets (a `--` inside a comment, a stray `<>`) are repaired here the
//! same way, only to locate elements; the file's bytes keep the slip, and
//! an edit that would cut into a repaired slip is refused. Files needing a
//! repair that moves text (unquoted values, a misplaced `<?xml …?>`), and
//! files not stored as UTF-8, load (for viewing and round trips) but refuse
//! every edit with an error that says why.
//!
//! ```
//! let dir = tempfile::tempdir().unwrap();
//! let path = dir.path().join("a.xml");
//! std::fs::write(&path, "<world>\n  <group>\n    <transform><translate x=\"1\" y=\"0\" z=\"0\"/></transform>\n  </group>\n</world>\n").unwrap();
//! let mut doc = cena_edit::Document::load(&path).unwrap();
//! let group = doc.groups()[0].clone();
//! doc.apply(cena_edit::Edit::SetTransform {
//!     group,
//!     transform: cena_edit::StaticTransform::Translate(glam::Vec3::new(2.0, 0.0, 0.0)),
//! }).unwrap();
//! doc.save().unwrap();
//! assert!(std::fs::read_to_string(&path).unwrap().contains("<translate x=\"2\" y=\"0\" z=\"0\"/>"));
//! ```

mod locate;
mod query;

use std::ops::Range;
use std::path::{Path, PathBuf};

use glam::Vec3;

pub use locate::Dialect;
pub use query::escape_attr;

/// Why an edit, a load or a save did not happen. Errors about a place name
/// it as `file:line:col`.
#[derive(Debug, thiserror::Error)]
pub enum EditError {
    /// A file could not be read or written.
    #[error("{}: {reason}", path.display())]
    Io {
        /// The file as the document names it: the scene, an include, or
        /// the target of [`Document::save_as`].
        path: PathBuf,
        /// The operating system's error, unchanged.
        reason: std::io::Error,
    },
    /// Something at a place in a file is not what the edit expected.
    #[error("{}:{line}:{col}: {message}", path.display())]
    At {
        /// The file the place is in.
        path: PathBuf,
        /// 1-based line of the place in the file's text.
        line: u32,
        /// 1-based column on that line, counted in characters (Unicode
        /// scalar values), not bytes; a byte-order mark is not counted.
        col: u32,
        /// What was found and what was expected, for a person to read.
        message: String,
    },
    /// The file is not stored as UTF-8, and re-encoding it exactly is not
    /// supported: edits (and so saves) are refused rather than changing
    /// its encoding.
    #[error(
        "{}: the file is stored as {encoding}; editing it would change its encoding \
         (expected UTF-8, with or without a byte-order mark; save it as UTF-8 to edit it)",
        path.display()
    )]
    Encoding {
        /// The file that refuses edits.
        path: PathBuf,
        /// How the file is stored, for the message: `"UTF-16"` or
        /// `"Latin-1 (Windows-1252)"` (any bytes that are not UTF-8).
        encoding: &'static str,
    },
    /// An [`ElemRef`] that names no element of the document.
    #[error("{}: no element at {steps:?} (expected a path of element indices from the root)", path.display())]
    NoElement {
        /// The file the reference names; `file #N` when the document has
        /// no file `N`.
        path: PathBuf,
        /// The reference's [`ElemRef::steps`] as given (empty when the
        /// file itself is missing).
        steps: Vec<usize>,
    },
    /// Undo or redo with nothing to undo or redo.
    #[error("nothing to {0}")]
    Nothing(&'static str),
}

/// Which file of a [`Document`]: the scene is 0, includes follow in the
/// order they were found.
pub type FileId = usize;

/// An element, named by its file and the indices of element children from
/// that file's root element (`[]` is the root itself). Like a DOM path it
/// names a position: inserting or deleting a sibling before it moves it.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct ElemRef {
    /// The file holding the element (an index into [`Document::files`]).
    pub file: FileId,
    /// From the file's root element down: at each level, the 0-based
    /// index among the parent's element children (text, comments and
    /// processing instructions are not counted; every element is, whatever
    /// its tag).
    pub steps: Vec<usize>,
}

/// A group's static transform, written in its file's dialect: course
/// (`<world>`) files take `x y z` (rotate: `angle x y z`) inside
/// `<transform>`; 2021 (`<scene>`) files take `x y z` (rotate: `angle
/// axisX axisY axisZ`) directly in `<group>`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StaticTransform {
    /// A `<translate>` by this offset, in the scene's units.
    Translate(Vec3),
    /// A `<rotate>` (right-handed, as glRotate).
    Rotate {
        /// The angle in degrees (as written in the file, not radians).
        angle_deg: f32,
        /// The axis, written as given: not normalised here (the scene
        /// normalises it when it evaluates the rotation).
        axis: Vec3,
    },
    /// A `<scale>` by these factors along x, y and z.
    Scale(Vec3),
}

/// One edit to a document. Each is applied as one text splice in the file
/// that holds the element, recorded for undo.
#[derive(Debug, Clone, PartialEq)]
pub enum Edit {
    /// Sets attribute `name` of `at` to `value` (escaped here), keeping its
    /// quote style; a new attribute goes after the last one, with the
    /// element's own spacing between attributes.
    SetAttr {
        /// The element whose start tag is changed.
        at: ElemRef,
        /// The attribute's name, matched exactly (case and all) against
        /// the written names: use [`Document::attr_spelling`] to set an
        /// attribute the file spells differently, or a second one is added.
        name: String,
        /// The new value, unescaped (`&`, `<` and the quote are escaped
        /// when written).
        value: String,
    },
    /// Sets the first static transform of that kind in `group` (one without
    /// `time`), or inserts one when there is none: a translate before the
    /// other transforms, a rotate after the translates, a scale after both
    /// (in a course file inside `<transform>`, made when missing).
    SetTransform {
        /// The `<group>` element; any other element is refused.
        group: ElemRef,
        /// The transform to write; its kind picks which one is set, and
        /// its numbers must be finite (as the loader requires) or the edit
        /// is refused.
        transform: StaticTransform,
    },
    /// Inserts an empty `<group>` (named when `name` is given) as element
    /// child number `index` of `parent` (at the end when past the last),
    /// in the file's indentation.
    InsertGroup {
        /// The element that gets the new group as a child (not checked to
        /// be a group: the root takes top-level groups).
        parent: ElemRef,
        /// The new group's 0-based position among `parent`'s element
        /// children, counting every element, not only groups: the new
        /// group's [`ElemRef`] is `parent`'s steps followed by `index`
        /// (when not past the end).
        index: usize,
        /// The group's `name` attribute, unescaped; none writes a bare
        /// `<group/>`.
        name: Option<String>,
    },
    /// Inserts `markup` (one element, checked to be well-formed; build
    /// attribute values with [`escape_attr`]) as element child number
    /// `index` of `parent`, in the file's indentation, like `InsertGroup`.
    InsertElement {
        /// The element that gets the new child.
        parent: ElemRef,
        /// The new element's 0-based position among `parent`'s element
        /// children, as in [`Edit::InsertGroup`].
        index: usize,
        /// The element as text, written as given (its own spacing and
        /// quotes kept); anything but one well-formed element is refused.
        markup: String,
    },
    /// Deletes the element, with its line when it stands alone on it.
    Delete {
        /// The element to delete, with its children; the root element is
        /// refused. Later siblings' [`ElemRef`]s shift down by one.
        at: ElemRef,
    },
    /// Inserts a copy of the element right after it (on its own lines when
    /// the element stands on its own lines).
    Duplicate {
        /// The element to copy (its text byte for byte, children and
        /// comments inside it included); the root element is refused. The
        /// copy is child `at.steps.last() + 1` of the same parent.
        at: ElemRef,
    },
}

/// One replacement in one file's text, as applied (for undo: the inverse
/// is `new`'s range replaced by `old`).
#[derive(Debug, Clone, PartialEq, Eq)]
struct Splice {
    file: FileId,
    at: usize,
    old: String,
    new: String,
}

/// How a file's bytes are stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Stored {
    Utf8 {
        bom: bool,
    },
    /// Read for viewing only: edits are refused ([`EditError::Encoding`]).
    Other(&'static str),
}

/// One file of a document: its bytes as on disk and its current text.
#[derive(Debug, Clone)]
pub struct SourceFile {
    path: PathBuf,
    /// The canonical path, so one file named two ways is read once.
    key: PathBuf,
    disk: Vec<u8>,
    stored: Stored,
    text: String,
}

impl SourceFile {
    /// Where the file lives (as found: the scene's path, or an include
    /// resolved against the folder of the file that names it).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The file's current text (after edits; without a byte-order mark).
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The bytes a save would write: the text, with its byte-order mark
    /// when the file had one; for a non-UTF-8 file, the bytes as read.
    pub fn bytes(&self) -> Vec<u8> {
        match self.stored {
            Stored::Utf8 { bom } => {
                let mut out = Vec::with_capacity(self.text.len() + 3);
                if bom {
                    out.extend_from_slice(b"\xEF\xBB\xBF");
                }
                out.extend_from_slice(self.text.as_bytes());
                out
            }
            Stored::Other(_) => self.disk.clone(),
        }
    }

    /// Whether the text differs from what is on disk.
    pub fn is_changed(&self) -> bool {
        self.bytes() != self.disk
    }
}

/// A scene and its includes as text, with an undo history. See the crate
/// documentation.
#[derive(Debug, Clone)]
pub struct Document {
    files: Vec<SourceFile>,
    undo: Vec<Vec<Splice>>,
    redo: Vec<Vec<Splice>>,
}

impl Document {
    /// Reads the scene file at `path` and, recursively, the files its
    /// `<input file="…"/>` elements name (each once; missing ones are left
    /// out, as the loader reports them).
    pub fn load(path: &Path) -> Result<Document, EditError> {
        let mut doc = Document {
            files: Vec::new(),
            undo: Vec::new(),
            redo: Vec::new(),
        };
        doc.read_file(path)?;
        let mut next = 0;
        while next < doc.files.len() {
            let includes = locate::includes(&doc.files[next]);
            for inc in includes {
                if doc.file_id(&inc).is_none() && inc.is_file() {
                    doc.read_file(&inc)?;
                }
            }
            next += 1;
        }
        Ok(doc)
    }

    fn read_file(&mut self, path: &Path) -> Result<(), EditError> {
        let disk = std::fs::read(path).map_err(|reason| EditError::Io {
            path: path.to_path_buf(),
            reason,
        })?;
        let (stored, text) = decode(&disk);
        self.files.push(SourceFile {
            path: path.to_path_buf(),
            key: key(path),
            disk,
            stored,
            text,
        });
        Ok(())
    }

    /// The files, the scene first.
    pub fn files(&self) -> &[SourceFile] {
        &self.files
    }

    /// The file at `path` (however it is spelled), if the document read it.
    pub fn file_id(&self, path: &Path) -> Option<FileId> {
        let k = key(path);
        self.files.iter().position(|f| f.key == k)
    }

    /// The files whose bytes on disk are no longer those last read or
    /// saved: someone else changed them, and the viewer must ask before a
    /// save overwrites them (a file that cannot be read counts as changed).
    pub fn changed_on_disk(&self) -> Vec<FileId> {
        (0..self.files.len())
            .filter(|&i| {
                std::fs::read(&self.files[i].path).map_or(true, |b| b != self.files[i].disk)
            })
            .collect()
    }

    /// Whether any file differs from what is on disk (the viewer's title).
    pub fn is_changed(&self) -> bool {
        self.files.iter().any(SourceFile::is_changed)
    }

    /// The dialect of file `file` (from its root element), if it parses.
    pub fn dialect(&self, file: FileId) -> Option<Dialect> {
        locate::dialect(self.files.get(file)?)
    }

    /// Every `<group>` in the order the scene loader makes its nodes: the
    /// scene's groups depth first, an `<input>`'s top-level groups (and
    /// theirs) at its place. `groups()[i]` is `Scene::nodes[i]`'s element.
    pub fn groups(&self) -> Vec<ElemRef> {
        locate::groups(self, 0, &mut Vec::new(), &mut Default::default())
    }

    /// Applies `edit`; on success it can be undone, and the redo history is
    /// dropped. On error nothing changed.
    pub fn apply(&mut self, edit: Edit) -> Result<(), EditError> {
        let splice = locate::plan(self, &edit)?;
        self.splice(&splice);
        self.undo.push(vec![splice]);
        self.redo.clear();
        Ok(())
    }

    /// Whether there is an edit to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Whether there is an undone edit to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    /// Undoes the last applied (or redone) edit.
    pub fn undo(&mut self) -> Result<(), EditError> {
        let step = self.undo.pop().ok_or(EditError::Nothing("undo"))?;
        for s in step.iter().rev() {
            self.splice(&Splice {
                file: s.file,
                at: s.at,
                old: s.new.clone(),
                new: s.old.clone(),
            });
        }
        self.redo.push(step);
        Ok(())
    }

    /// Redoes the last undone edit.
    pub fn redo(&mut self) -> Result<(), EditError> {
        let step = self.redo.pop().ok_or(EditError::Nothing("redo"))?;
        for s in &step {
            self.splice(s);
        }
        self.undo.push(step);
        Ok(())
    }

    fn splice(&mut self, s: &Splice) {
        let text = &mut self.files[s.file].text;
        text.replace_range(s.at..s.at + s.old.len(), &s.new);
    }

    /// Writes every changed file atomically and returns their paths;
    /// unchanged files are not touched. The undo history is kept (undo
    /// across a save makes the files changed again).
    pub fn save(&mut self) -> Result<Vec<PathBuf>, EditError> {
        let mut written = Vec::new();
        for f in &mut self.files {
            if !f.is_changed() {
                continue;
            }
            let bytes = f.bytes();
            cena_io::write_bytes_atomic(&f.path, &bytes).map_err(|reason| EditError::Io {
                path: f.path.clone(),
                reason,
            })?;
            f.disk = bytes;
            written.push(f.path.clone());
        }
        Ok(written)
    }
}

/// The canonical form of `path` (itself when it cannot be resolved).
fn key(path: &Path) -> PathBuf {
    std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
}

/// How the bytes are stored, and their text. UTF-8 (with or without a
/// BOM) is editable; UTF-16 and other bytes are kept as read.
fn decode(disk: &[u8]) -> (Stored, String) {
    if disk.starts_with(b"\xFF\xFE")
        || disk.starts_with(b"\xFE\xFF")
        || cena_scene::looks_utf16(disk)
    {
        return (Stored::Other("UTF-16"), String::new());
    }
    let (bom, body) = match disk.strip_prefix(b"\xEF\xBB\xBF") {
        Some(rest) => (true, rest),
        None => (false, disk),
    };
    match std::str::from_utf8(body) {
        Ok(s) => (Stored::Utf8 { bom }, s.to_owned()),
        Err(_) => (Stored::Other("Latin-1 (Windows-1252)"), String::new()),
    }
}

/// Whether two byte ranges share a byte, or an empty range lies inside the
/// other.
fn overlaps(a: &Range<usize>, b: &Range<usize>) -> bool {
    a.start < b.end && b.start < a.end
}

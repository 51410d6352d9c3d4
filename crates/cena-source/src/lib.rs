//! Where cena reads its input files from. The scene loader (and, in time,
//! the model and texture readers) never call `std::fs`: they ask a
//! [`Source`] for a file's bytes, whether a path is a file or a folder, a
//! folder's names, and the canonical name of a file.
//!
//! - [`Disk`] is the file system, the only code here that touches it.
//! - [`Memory`] is a map of paths to bytes (files dropped on a web page,
//!   fetched over HTTP, or a test's fixture). It follows Linux's rules:
//!   names are case-sensitive and `\` is part of a name, not a separator,
//!   so a scene gets the same warnings from it as from a Linux disk.
//! - [`Overlay`] puts a [`Memory`] over another source: the viewer's
//!   unsaved edits over the files on disk.
//!
//! ```
//! use cena_source::{EntryKind, Memory, Source};
//! use std::path::Path;
//!
//! let mut files = Memory::new();
//! files.insert("scenes/solar.xml", b"<world/>".to_vec());
//! assert_eq!(files.read(Path::new("scenes/./solar.xml")).unwrap(), b"<world/>");
//! assert_eq!(files.kind(Path::new("scenes")), Some(EntryKind::Dir));
//! assert_eq!(files.list(Path::new("scenes")).unwrap(), ["solar.xml"]);
//! assert!(files.kind(Path::new("scenes/Solar.xml")).is_none());
//! ```

use std::collections::BTreeMap;
use std::io;
use std::path::{Component, Path, PathBuf};
use std::sync::Arc;

/// What a path names, when it names something.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EntryKind {
    /// A regular file of `len` bytes.
    File {
        /// The file's size in bytes.
        len: u64,
    },
    /// A folder.
    Dir,
    /// Something else that exists (a device, a socket, a pipe).
    Other,
}

/// Where input files are read from. Paths are given as the loader built
/// them (relative to the working folder or absolute); a source decides
/// what they mean.
pub trait Source: Send + Sync {
    /// The bytes of the file at `path`. A path that names nothing fails
    /// with [`io::ErrorKind::NotFound`], so callers can tell a missing
    /// file from an unreadable one.
    fn read(&self, path: &Path) -> io::Result<Vec<u8>>;

    /// What `path` names, or `None` when it names nothing (or cannot be
    /// looked at).
    fn kind(&self, path: &Path) -> Option<EntryKind>;

    /// The names (not paths) of the entries of folder `dir`, in no
    /// particular order.
    fn list(&self, dir: &Path) -> io::Result<Vec<String>>;

    /// One name for the file at `path` however it is spelled (`./a.xml`
    /// and `a.xml`), used to recognise a file met twice. By default the
    /// path with `.` removed and `..` folded ([`normalize`]).
    fn canonical(&self, path: &Path) -> PathBuf {
        normalize(path)
    }

    /// Whether `path` names anything.
    fn exists(&self, path: &Path) -> bool {
        self.kind(path).is_some()
    }

    /// Whether `path` names a regular file.
    fn is_file(&self, path: &Path) -> bool {
        matches!(self.kind(path), Some(EntryKind::File { .. }))
    }

    /// Whether `path` names a folder.
    fn is_dir(&self, path: &Path) -> bool {
        matches!(self.kind(path), Some(EntryKind::Dir))
    }
}

/// Removes `.` and folds `..` without touching any file system, so the
/// same file named two ways gets one name. An empty result is `.`.
pub fn normalize(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                if matches!(out.components().next_back(), Some(Component::Normal(_))) {
                    out.pop();
                } else {
                    out.push("..");
                }
            }
            other => out.push(other.as_os_str()),
        }
    }
    // `.` next to a scene given by a bare name: the folder, not nothing
    // (an empty path exists nowhere and prints as nothing).
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

/// The file system, through `std::fs`.
#[derive(Debug, Clone, Copy, Default)]
pub struct Disk;

impl Source for Disk {
    fn read(&self, path: &Path) -> io::Result<Vec<u8>> {
        std::fs::read(path)
    }

    fn kind(&self, path: &Path) -> Option<EntryKind> {
        let meta = std::fs::metadata(path).ok()?;
        Some(if meta.is_file() {
            EntryKind::File { len: meta.len() }
        } else if meta.is_dir() {
            EntryKind::Dir
        } else {
            EntryKind::Other
        })
    }

    fn list(&self, dir: &Path) -> io::Result<Vec<String>> {
        Ok(std::fs::read_dir(dir)?
            .filter_map(|e| e.ok()?.file_name().into_string().ok())
            .collect())
    }

    /// `std::fs::canonicalize` (symbolic links resolved) where the file
    /// exists, else [`normalize`].
    fn canonical(&self, path: &Path) -> PathBuf {
        std::fs::canonicalize(path).unwrap_or_else(|_| normalize(path))
    }
}

/// Files held in memory: a map of paths (each [`normalize`]d) to bytes.
/// Folders are implied by the files' paths; names are compared exactly
/// (case-sensitive), and `\` is an ordinary character of a name.
#[derive(Debug, Clone, Default)]
pub struct Memory {
    files: BTreeMap<PathBuf, Arc<[u8]>>,
}

impl Memory {
    /// No files.
    pub fn new() -> Memory {
        Memory::default()
    }

    /// Adds (or replaces) the file at `path`.
    pub fn insert(&mut self, path: impl AsRef<Path>, bytes: impl Into<Arc<[u8]>>) {
        self.files.insert(normalize(path.as_ref()), bytes.into());
    }

    /// The bytes of the file at `path`, without copying them.
    pub fn get(&self, path: &Path) -> Option<&Arc<[u8]>> {
        self.files.get(&normalize(path))
    }

    /// How many files there are.
    pub fn len(&self) -> usize {
        self.files.len()
    }

    /// Whether there are no files.
    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
    }

    /// The paths of the files, in order.
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.files.keys().map(PathBuf::as_path)
    }

    /// The paths below folder `dir` (normalized), relative to it.
    fn under<'a>(&'a self, dir: &'a Path) -> impl Iterator<Item = &'a Path> + 'a {
        let here = dir == Path::new(".");
        let start = if here {
            PathBuf::new()
        } else {
            dir.to_path_buf()
        };
        self.files
            .range(start..)
            .map(|(k, _)| k.as_path())
            .take_while(move |k| here || k.starts_with(dir))
            .filter_map(move |k| {
                if here {
                    k.is_relative().then_some(k)
                } else {
                    k.strip_prefix(dir).ok()
                }
            })
            .filter(|rel| !rel.as_os_str().is_empty())
    }
}

impl<P: AsRef<Path>, B: Into<Arc<[u8]>>> FromIterator<(P, B)> for Memory {
    fn from_iter<I: IntoIterator<Item = (P, B)>>(iter: I) -> Memory {
        let mut m = Memory::new();
        for (p, b) in iter {
            m.insert(p, b);
        }
        m
    }
}

impl Source for Memory {
    fn read(&self, path: &Path) -> io::Result<Vec<u8>> {
        match self.get(path) {
            Some(bytes) => Ok(bytes.to_vec()),
            None if self.is_dir(path) => {
                Err(io::Error::new(io::ErrorKind::IsADirectory, "is a folder"))
            }
            None => Err(io::Error::new(io::ErrorKind::NotFound, "no such file")),
        }
    }

    fn kind(&self, path: &Path) -> Option<EntryKind> {
        let path = normalize(path);
        if let Some(bytes) = self.files.get(&path) {
            return Some(EntryKind::File {
                len: bytes.len() as u64,
            });
        }
        self.under(&path).next().map(|_| EntryKind::Dir)
    }

    fn list(&self, dir: &Path) -> io::Result<Vec<String>> {
        let dir = normalize(dir);
        let mut names: Vec<String> = self
            .under(&dir)
            .filter_map(|rel| rel.components().next()?.as_os_str().to_str())
            .map(str::to_string)
            .collect();
        names.dedup();
        if names.is_empty() {
            let kind = if self.files.contains_key(&dir) {
                io::ErrorKind::NotADirectory
            } else {
                io::ErrorKind::NotFound
            };
            return Err(io::Error::new(kind, "no such folder"));
        }
        Ok(names)
    }
}

/// The files of a [`Memory`] over those of another source: a path the
/// memory holds (or a folder it implies) is answered from it, anything
/// else from the source below. The viewer loads its unsaved edits this
/// way, over the disk.
pub struct Overlay {
    top: Memory,
    below: Box<dyn Source>,
}

impl Overlay {
    /// `top` over `below`.
    pub fn new(top: Memory, below: impl Source + 'static) -> Overlay {
        Overlay {
            top,
            below: Box::new(below),
        }
    }

    /// The files laid over the source below.
    pub fn top(&self) -> &Memory {
        &self.top
    }
}

impl std::fmt::Debug for Overlay {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Overlay")
            .field("top", &self.top)
            .finish_non_exhaustive()
    }
}

impl Source for Overlay {
    fn read(&self, path: &Path) -> io::Result<Vec<u8>> {
        match self.top.get(path) {
            Some(bytes) => Ok(bytes.to_vec()),
            None => self.below.read(path),
        }
    }

    fn kind(&self, path: &Path) -> Option<EntryKind> {
        self.top.kind(path).or_else(|| self.below.kind(path))
    }

    fn list(&self, dir: &Path) -> io::Result<Vec<String>> {
        match (self.top.list(dir), self.below.list(dir)) {
            (Ok(mut a), Ok(b)) => {
                for name in b {
                    if !a.contains(&name) {
                        a.push(name);
                    }
                }
                Ok(a)
            }
            (Ok(a), Err(_)) => Ok(a),
            (Err(_), b) => b,
        }
    }

    fn canonical(&self, path: &Path) -> PathBuf {
        self.below.canonical(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn files() -> Memory {
        [
            ("a/Scene.xml", &b"<world/>"[..]),
            ("a/sub/moon.3d", b"0"),
            ("a/x\\y.3d", b"1"),
            ("top.xml", b"2"),
            ("/abs/b.xml", b"3"),
        ]
        .into_iter()
        .map(|(p, b)| (p, b.to_vec()))
        .collect()
    }

    #[test]
    fn paths_are_normalized_and_case_sensitive() {
        let m = files();
        assert_eq!(
            m.read(Path::new("./a/sub/../Scene.xml")).unwrap(),
            b"<world/>"
        );
        let e = m.read(Path::new("a/scene.xml")).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::NotFound);
        assert_eq!(
            m.kind(Path::new("a/sub/moon.3d")),
            Some(EntryKind::File { len: 1 })
        );
        assert_eq!(m.kind(Path::new("a/sub")), Some(EntryKind::Dir));
        assert_eq!(m.kind(Path::new("a/su")), None);
        assert_eq!(m.kind(Path::new("/abs")), Some(EntryKind::Dir));
        assert_eq!(
            m.read(Path::new("a")).unwrap_err().kind(),
            io::ErrorKind::IsADirectory
        );
    }

    #[test]
    fn backslash_is_part_of_a_name() {
        let m = files();
        assert!(m.is_file(Path::new("a/x\\y.3d")));
        assert!(!m.exists(Path::new("a/x/y.3d")));
    }

    #[test]
    fn folders_list_their_names_once() {
        let m = files();
        let mut a = m.list(Path::new("a")).unwrap();
        a.sort();
        assert_eq!(a, ["Scene.xml", "sub", "x\\y.3d"]);
        assert_eq!(m.list(Path::new(".")).unwrap(), ["a", "top.xml"]);
        assert_eq!(m.list(Path::new("")).unwrap(), ["a", "top.xml"]);
        assert_eq!(m.list(Path::new("/abs")).unwrap(), ["b.xml"]);
        let e = m.list(Path::new("top.xml")).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::NotADirectory);
        let e = m.list(Path::new("none")).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::NotFound);
    }

    #[test]
    fn an_overlay_answers_from_the_top_first() {
        let dir = std::env::temp_dir().join(format!("cena-source-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("disk.xml"), "disk").unwrap();
        std::fs::write(dir.join("both.xml"), "disk").unwrap();
        let mut top = Memory::new();
        top.insert(dir.join("both.xml"), b"memory".to_vec());
        top.insert(dir.join("new.xml"), b"new".to_vec());
        let o = Overlay::new(top, Disk);
        assert_eq!(o.read(&dir.join("both.xml")).unwrap(), b"memory");
        assert_eq!(o.read(&dir.join("disk.xml")).unwrap(), b"disk");
        assert_eq!(
            o.kind(&dir.join("new.xml")),
            Some(EntryKind::File { len: 3 })
        );
        assert_eq!(o.kind(&dir), Some(EntryKind::Dir));
        let mut names = o.list(&dir).unwrap();
        names.sort();
        assert_eq!(names, ["both.xml", "disk.xml", "new.xml"]);
        let e = o.read(&dir.join("none.xml")).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::NotFound);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn disk_tells_files_folders_and_the_rest_apart() {
        let here = Path::new(env!("CARGO_MANIFEST_DIR"));
        assert!(
            matches!(Disk.kind(&here.join("Cargo.toml")), Some(EntryKind::File { len }) if len > 0)
        );
        assert_eq!(Disk.kind(here), Some(EntryKind::Dir));
        assert_eq!(Disk.kind(&here.join("none")), None);
        if Path::new("/dev/null").exists() {
            assert_eq!(Disk.kind(Path::new("/dev/null")), Some(EntryKind::Other));
        }
        let e = Disk.read(&here.join("none")).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::NotFound);
        assert!(Disk.list(here).unwrap().contains(&"src".to_string()));
    }
}

//! Watching the scene's files so an edit shows up in the window.
//!
//! Folders are watched rather than files: editors often save by writing a
//! new file and renaming it over the old one, which would end a watch on
//! the file itself. Bursts of events (one save can make several) are
//! debounced: a reload happens once the files have been quiet for
//! [`QUIET`], or at the latest [`MAX_WAIT`] after the first event, which
//! keeps the edit-to-picture delay under half a second.

use notify::{RecommendedWatcher, RecursiveMode, Watcher};
use std::collections::{BTreeSet, HashSet};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};

use cena_scene::Scene;

pub const QUIET: Duration = Duration::from_millis(80);
pub const MAX_WAIT: Duration = Duration::from_millis(300);

/// Collects change events and says when a burst is over.
#[derive(Debug, Default)]
pub struct Debounce {
    first: Option<Instant>,
    last: Option<Instant>,
    changed: BTreeSet<PathBuf>,
}

impl Debounce {
    pub fn record(&mut self, path: PathBuf, now: Instant) {
        self.first.get_or_insert(now);
        self.last = Some(now);
        self.changed.insert(path);
    }

    /// The changed files, once the burst has settled; empties the set.
    pub fn ready(&mut self, now: Instant) -> Option<Vec<PathBuf>> {
        let (first, last) = (self.first?, self.last?);
        if now.duration_since(last) < QUIET && now.duration_since(first) < MAX_WAIT {
            return None;
        }
        self.first = None;
        self.last = None;
        Some(std::mem::take(&mut self.changed).into_iter().collect())
    }

    pub fn pending(&self) -> bool {
        self.first.is_some()
    }
}

/// Watches a set of files through their folders.
pub struct FileWatcher {
    watcher: RecommendedWatcher,
    rx: Receiver<notify::Result<notify::Event>>,
    files: HashSet<PathBuf>,
    dirs: HashSet<PathBuf>,
    debounce: Debounce,
}

/// The absolute form of a path that may not exist yet: its folder is
/// resolved (following links), its name kept, so it compares equal to the
/// paths the OS reports in events.
pub fn normalise(path: &Path) -> PathBuf {
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    match (abs.parent(), abs.file_name()) {
        (Some(dir), Some(name)) => dir
            .canonicalize()
            .unwrap_or_else(|_| dir.to_path_buf())
            .join(name),
        _ => abs,
    }
}

impl FileWatcher {
    pub fn new(files: impl IntoIterator<Item = PathBuf>) -> anyhow::Result<Self> {
        let (tx, rx) = channel();
        let watcher = notify::recommended_watcher(tx)
            .map_err(|e| anyhow::anyhow!("cannot watch files for hot reload: {e}"))?;
        let mut w = Self {
            watcher,
            rx,
            files: HashSet::new(),
            dirs: HashSet::new(),
            debounce: Debounce::default(),
        };
        w.set_files(files);
        Ok(w)
    }

    /// Replaces the watched set (a reload may add or drop includes, models
    /// and textures). A folder that cannot be watched is logged and skipped:
    /// the viewer still works, that file just won't reload.
    pub fn set_files(&mut self, files: impl IntoIterator<Item = PathBuf>) {
        self.files = files.into_iter().map(|p| normalise(&p)).collect();
        let dirs: HashSet<PathBuf> = self
            .files
            .iter()
            .filter_map(|f| f.parent().map(Path::to_path_buf))
            .collect();
        for gone in self.dirs.difference(&dirs) {
            let _ = self.watcher.unwatch(gone);
        }
        let mut watched = HashSet::new();
        for dir in dirs {
            if self.dirs.contains(&dir) {
                watched.insert(dir);
                continue;
            }
            match self.watcher.watch(&dir, RecursiveMode::NonRecursive) {
                Ok(()) => {
                    watched.insert(dir);
                }
                Err(e) => tracing::warn!("hot reload: cannot watch {}: {e}", dir.display()),
            }
        }
        self.dirs = watched;
    }

    pub fn watches(&self, path: &Path) -> bool {
        self.files.contains(&normalise(path))
    }

    /// Drains events; returns the changed files once a burst has settled.
    pub fn poll(&mut self, now: Instant) -> Option<Vec<PathBuf>> {
        while let Ok(event) = self.rx.try_recv() {
            let Ok(event) = event else { continue };
            if matches!(event.kind, notify::EventKind::Access(_)) {
                continue;
            }
            for path in event.paths {
                let path = normalise(&path);
                if self.files.contains(&path) {
                    self.debounce.record(path, now);
                }
            }
        }
        self.debounce.ready(now)
    }

    /// Whether a change has been seen and is waiting out the debounce.
    pub fn pending(&self) -> bool {
        self.debounce.pending()
    }
}

// What the viewer watches, and how its paths compare with the watcher's.

/// Every file whose change should reload: the scene and its includes,
/// models and textures.
pub fn watch_list(scene: &Scene, scene_path: &Path) -> Vec<PathBuf> {
    let mut files = vec![scene_path.to_path_buf()];
    files.extend(scene.sources.iter().cloned());
    files.extend(scene.meshes.iter().map(|f| f.path.clone()));
    files.extend(scene.textures.iter().map(|f| f.path.clone()));
    files
}

/// The files the scene on disk names, whether or not they exist (empty when
/// its XML does not parse): what a failed reload waits for.
pub(super) fn attempted_files(scene_path: &Path) -> Vec<PathBuf> {
    let opts = cena_scene::LoadOptions { check_files: false };
    cena_scene::load_with(scene_path, &opts)
        .map(|scene| watch_list(&scene, scene_path))
        .unwrap_or_default()
}

/// The watcher reports absolute, resolved paths; the renderer knows files
/// by the paths the scene resolved. Both spellings are passed on.
pub(super) fn as_written(scene: &Scene, changed: &[PathBuf]) -> Vec<PathBuf> {
    let mut out = changed.to_vec();
    let files = scene.meshes.iter().chain(&scene.textures);
    for f in files {
        if changed.contains(&normalise(&f.path)) && !out.contains(&f.path) {
            out.push(f.path.clone());
        }
    }
    out
}

pub(super) fn short(p: &Path) -> String {
    p.file_name().map_or_else(
        || p.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// Loads the scene again after a change on disk. On any error the last
/// good scene stays on screen and the error is kept for the window; it
/// returns the files to watch from now on.
pub(super) fn reload(
    v: &mut super::Viewer,
    gpu: &cena_render::Gpu,
    renderer: &mut cena_render::SceneRenderer,
    changed: &[PathBuf],
) -> Vec<PathBuf> {
    v.reloads += 1;
    let names: Vec<String> = changed.iter().map(|p| short(p)).collect();
    let result = cena_scene::load(&v.scene_path)
        .map_err(|e| e.to_string())
        .and_then(|scene| {
            let changed = as_written(&scene, changed);
            renderer
                .reload(gpu, &scene, &changed)
                .map(|()| scene)
                .map_err(|e| e.to_string())
        });
    match result {
        Ok(scene) => {
            v.adopt_scene(scene, renderer);
            if v.error.take().is_some() {
                println!("reloaded {} (fixed)", names.join(", "));
            } else {
                println!("reloaded {}", names.join(", "));
            }
        }
        Err(e) => {
            eprintln!("error: {e} (keeping the last good scene)");
            v.error = Some(e);
            // The failed version's files are watched too, so that making
            // the model it is missing (the usual order: scene first, then
            // the generator) reloads without touching the scene again.
            let mut files = watch_list(&v.scene, &v.scene_path);
            files.extend(attempted_files(&v.scene_path));
            return files;
        }
    }
    watch_list(&v.scene, &v.scene_path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_burst_is_reported_once_after_it_settles() {
        let t0 = Instant::now();
        let ms = |n| t0 + Duration::from_millis(n);
        let mut d = Debounce::default();
        assert_eq!(d.ready(t0), None);
        d.record("a".into(), ms(0));
        d.record("b".into(), ms(30));
        d.record("a".into(), ms(60));
        assert_eq!(d.ready(ms(100)), None, "still within the quiet time");
        assert_eq!(
            d.ready(ms(60) + QUIET),
            Some(vec![PathBuf::from("a"), PathBuf::from("b")])
        );
        assert_eq!(d.ready(ms(1000)), None, "reported only once");
    }

    #[test]
    fn a_steady_stream_still_reloads_within_max_wait() {
        let t0 = Instant::now();
        let mut d = Debounce::default();
        let mut reported = None;
        for i in 0..100u64 {
            let now = t0 + Duration::from_millis(i * 10);
            d.record("a".into(), now);
            if d.ready(now).is_some() {
                reported = Some(now - t0);
                break;
            }
        }
        let after = reported.expect("reported despite constant events");
        assert!(after <= MAX_WAIT, "after {after:?}");
    }

    #[test]
    fn watcher_sees_a_save_by_rename_and_ignores_other_files() {
        let dir = tempfile::tempdir().unwrap();
        let scene = dir.path().join("scene.xml");
        std::fs::write(&scene, "<world/>").unwrap();
        let mut w = FileWatcher::new([scene.clone()]).unwrap();
        assert!(w.watches(&scene));
        std::fs::write(dir.path().join("other.txt"), "x").unwrap();
        let tmp = dir.path().join("scene.xml.tmp");
        std::fs::write(&tmp, "<world></world>").unwrap();
        std::fs::rename(&tmp, &scene).unwrap();
        let start = Instant::now();
        let changed = loop {
            if let Some(c) = w.poll(Instant::now()) {
                break c;
            }
            assert!(start.elapsed() < Duration::from_secs(5), "no event seen");
            std::thread::sleep(Duration::from_millis(10));
        };
        assert_eq!(changed, vec![normalise(&scene)]);
    }
}

//! Finding the file a scene names when the name was written on Windows:
//! `parts\sub\moon.3d` (a `\` is part of a file name on Linux and macOS) or
//! `SPHERE.3D` for `sphere.3d` (Windows ignores case, most other systems do
//! not). Scenes from students and teachers on Windows should load anywhere.

use std::path::{Component, Path, PathBuf};

use cena_source::{Disk, Source};

use crate::loader::normalize;

/// Where a path written in a scene file leads.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Located {
    /// The file to use: the one found, or the path as written (resolved
    /// against the folder) when nothing was found, so a "not found" message
    /// names what the user wrote.
    pub path: PathBuf,
    /// What had to be forgiven to find it, for a warning at the attribute:
    /// `found 'sphere.3d' for 'SPHERE.3D'; names are case-sensitive on this
    /// system`. `None` when the path was right as written or nothing fits.
    pub note: Option<String>,
}

/// Resolves `written` (a model, texture or include path from a scene file)
/// against `dir`, the folder of the file that names it. When the path as
/// written does not exist, tries it with each `\` read as `/`, then each
/// part of it matched without regard to case in its folder; a part that
/// matches several names (`a.3d` and `A.3D`) is not guessed at.
///
/// Every loader path goes through here, and so can any tool that resolves
/// scene paths itself (the renderer's glTF side files, the conformance
/// tool), so that all agree on which file a name means.
pub fn locate_file(dir: &Path, written: &str) -> Located {
    locate_file_in(&Disk, dir, written)
}

/// [`locate_file`] among the files of `source` (the disk, files held in
/// memory, ...): the same rules, so the same warnings, wherever the files
/// are.
pub fn locate_file_in(source: &dyn Source, dir: &Path, written: &str) -> Located {
    let written = written.trim();
    let as_written = normalize(&dir.join(written));
    let not_found = || Located {
        path: as_written.clone(),
        note: None,
    };
    if written.is_empty() || source.exists(&as_written) {
        return not_found();
    }
    let slashed = written.replace('\\', "/");
    let Some((path, fixed)) = match_parts(source, dir, &slashed) else {
        return not_found();
    };
    let backslash = slashed != written;
    let case = fixed != slashed;
    let why = match (backslash, case) {
        (false, false) => return Located { path, note: None },
        (true, false) => "write '/' between folders ('\\' is part of a file name on this system)",
        (false, true) => "names are case-sensitive on this system",
        (true, true) => "write '/' between folders, and names are case-sensitive on this system",
    };
    Located {
        path,
        note: Some(format!("found '{fixed}' for '{written}'; {why}")),
    }
}

/// `rel` under `dir`, each part as it is or else the one name in its folder
/// that equals it ignoring case. Returns the path and `rel` as it should
/// have been written.
fn match_parts(source: &dyn Source, dir: &Path, rel: &str) -> Option<(PathBuf, String)> {
    let mut path = dir.to_path_buf();
    let mut fixed: Vec<String> = Vec::new();
    for part in Path::new(rel).components() {
        match part {
            Component::Normal(name) => {
                let name = name.to_str()?;
                let found = if source.exists(&path.join(name)) {
                    name.to_string()
                } else {
                    only_match(source, &path, name)?
                };
                path.push(&found);
                fixed.push(found);
            }
            Component::CurDir => {}
            Component::ParentDir => {
                path.push("..");
                fixed.push("..".into());
            }
            Component::RootDir | Component::Prefix(_) => {
                path = PathBuf::from(part.as_os_str());
                fixed.clear();
                fixed.push(String::new());
            }
        }
    }
    let path = normalize(&path);
    source.exists(&path).then(|| (path, fixed.join("/")))
}

/// The single entry of folder `dir` whose name equals `name` ignoring case.
fn only_match(source: &dyn Source, dir: &Path, name: &str) -> Option<String> {
    let folder = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let wanted = name.to_lowercase();
    let mut matches = source
        .list(folder)
        .ok()?
        .into_iter()
        .filter(|n| n.to_lowercase() == wanted);
    let first = matches.next()?;
    matches.next().is_none().then_some(first)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A folder with `sphere.3d`, `parts/sub/moon.3d` and two names that
    /// differ only in case.
    fn folder() -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        let sub = dir.path().join("parts").join("sub");
        std::fs::create_dir_all(&sub).unwrap();
        for f in [
            dir.path().join("sphere.3d"),
            sub.join("moon.3d"),
            dir.path().join("twin.3d"),
            dir.path().join("TWIN.3d"),
        ] {
            std::fs::write(f, "0").unwrap();
        }
        dir
    }

    fn ignores_case(dir: &Path) -> bool {
        let yes = dir.join("Sphere.3d").exists();
        if yes {
            eprintln!("skipping: this file system ignores case");
        }
        yes
    }

    #[test]
    fn a_path_that_exists_is_used_as_written_and_silently() {
        let dir = folder();
        let got = locate_file(dir.path(), " parts/./sub/../sub/moon.3d ");
        assert_eq!(got.path, dir.path().join("parts/sub/moon.3d"));
        assert_eq!(got.note, None);
    }

    #[test]
    fn backslashes_and_case_are_forgiven_with_a_note() {
        let dir = folder();
        if ignores_case(dir.path()) {
            return;
        }
        let cases = [
            (
                "parts\\sub\\moon.3d",
                "parts/sub/moon.3d",
                "found 'parts/sub/moon.3d' for 'parts\\sub\\moon.3d'; write '/' between folders",
            ),
            (
                "SPHERE.3D",
                "sphere.3d",
                "found 'sphere.3d' for 'SPHERE.3D'; names are case-sensitive on this system",
            ),
            (
                "Parts\\SUB\\Moon.3D",
                "parts/sub/moon.3d",
                "found 'parts/sub/moon.3d' for 'Parts\\SUB\\Moon.3D'; write '/' between folders, and names are case-sensitive",
            ),
            (
                "parts/sub/../../Sphere.3d",
                "sphere.3d",
                "found 'parts/sub/../../sphere.3d'",
            ),
        ];
        for (written, expected, note) in cases {
            let got = locate_file(dir.path(), written);
            assert_eq!(got.path, dir.path().join(expected), "{written}");
            let got_note = got.note.unwrap_or_default();
            assert!(got_note.starts_with(note), "{written}: {got_note}");
        }
    }

    #[test]
    fn no_match_or_two_matches_leave_the_path_as_written() {
        let dir = folder();
        if ignores_case(dir.path()) {
            return;
        }
        for written in ["twin.3D", "nothing.3d", "parts\\none\\moon.3d", ""] {
            let got = locate_file(dir.path(), written);
            assert_eq!(got.path, normalize(&dir.path().join(written)), "{written}");
            assert_eq!(got.note, None, "{written}");
        }
    }
}

//! Which scenes a folder holds, which phase each belongs to, and where its
//! reference screenshot is.

use std::path::{Path, PathBuf};

/// How a test is drawn and judged, from its phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Look {
    /// Phases 1–3: white wireframe and axes, judged by the line F-score.
    Wireframe,
    /// Phase 4 and anything unnumbered: lit (Gouraud) with axes, judged by
    /// mask IoU and colour error.
    Lit,
}

/// One course test scene.
#[derive(Debug, Clone, PartialEq)]
pub struct TestCase {
    /// The scene's file stem, e.g. `test_2_3`; also its output folder name.
    pub name: String,
    pub xml: PathBuf,
    /// The number after `test_`, if the name has one.
    pub phase: Option<u32>,
    /// The screenshot beside it, if there is one.
    pub reference: Option<PathBuf>,
}

impl TestCase {
    /// The rule: a scene whose name says phase 1, 2 or 3 (`test_1_*` to
    /// `test_3_*`) is a wireframe test; every other scene is lit.
    pub fn look(&self) -> Look {
        match self.phase {
            Some(1..=3) => Look::Wireframe,
            _ => Look::Lit,
        }
    }
}

/// Every `test_*.xml` under `dir`, recursively, sorted by path so runs
/// list tests in a stable order. Output names are made unique.
pub fn find_tests(dir: &Path) -> std::io::Result<Vec<TestCase>> {
    let mut files = Vec::new();
    if dir.is_file() {
        // One test's scene: just that one, its screenshot beside it.
        files.push(dir.to_path_buf());
    } else {
        walk(dir, &mut files)?;
    }
    files.sort();
    let mut used = std::collections::HashSet::new();
    let mut out = Vec::new();
    for xml in files {
        let stem = xml
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let mut name = stem.clone();
        let mut n = 2;
        while !used.insert(name.clone()) {
            name = format!("{stem}-{n}");
            n += 1;
        }
        out.push(TestCase {
            phase: phase_of(&stem),
            reference: reference_for(&xml),
            name,
            xml,
        });
    }
    Ok(out)
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(dir)? {
        let path = entry?.path();
        if path.is_dir() {
            walk(&path, out)?;
        } else if is_test_xml(&path) {
            out.push(path);
        }
    }
    Ok(())
}

fn is_test_xml(path: &Path) -> bool {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    name.starts_with("test_") && name.ends_with(".xml")
}

/// The phase in a name like `test_4_2`: the digits right after `test_`.
pub fn phase_of(stem: &str) -> Option<u32> {
    let lower = stem.to_ascii_lowercase();
    let digits: String = lower
        .strip_prefix("test_")?
        .chars()
        .take_while(char::is_ascii_digit)
        .collect();
    digits.parse().ok()
}

/// `test_N_M.png` beside the scene, else `N_M.png` (phase 4's naming);
/// `.jpg` and `.jpeg` too.
pub fn reference_for(xml: &Path) -> Option<PathBuf> {
    let dir = xml.parent()?;
    let stem = xml.file_stem()?.to_string_lossy().into_owned();
    let short = stem
        .get(5..)
        .filter(|_| stem.to_ascii_lowercase().starts_with("test_"));
    let mut stems = vec![stem.clone()];
    stems.extend(short.map(str::to_string));
    stems
        .iter()
        .flat_map(|s| ["png", "PNG", "jpg", "JPG", "jpeg", "JPEG"].map(|e| format!("{s}.{e}")))
        .map(|f| dir.join(f))
        .find(|p| p.is_file())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_phase_is_the_number_after_test() {
        assert_eq!(phase_of("test_1_5"), Some(1));
        assert_eq!(phase_of("TEST_12_1"), Some(12));
        assert_eq!(phase_of("test_solar"), None);
        assert_eq!(phase_of("scene_1_1"), None);
    }

    #[test]
    fn phases_one_to_three_are_wireframe() {
        let case = |phase| TestCase {
            name: String::new(),
            xml: PathBuf::new(),
            phase,
            reference: None,
        };
        assert_eq!(case(Some(1)).look(), Look::Wireframe);
        assert_eq!(case(Some(3)).look(), Look::Wireframe);
        assert_eq!(case(Some(4)).look(), Look::Lit);
        assert_eq!(case(None).look(), Look::Lit);
    }

    #[test]
    fn tests_and_references_are_found_in_both_namings() {
        let root = tempfile::tempdir().unwrap();
        let p1 = root.path().join("phase_1");
        let p4 = root.path().join("phase_4");
        std::fs::create_dir(&p1).unwrap();
        std::fs::create_dir(&p4).unwrap();
        for f in [
            p1.join("test_1_1.xml"),
            p1.join("test_1_1.png"),
            p4.join("test_4_1.xml"),
            p4.join("4_1.png"),
            p4.join("test_4_2.xml"),
            p4.join("notes.xml"),
        ] {
            std::fs::write(f, "").unwrap();
        }
        let tests = find_tests(root.path()).unwrap();
        let names: Vec<&str> = tests.iter().map(|t| t.name.as_str()).collect();
        assert_eq!(names, ["test_1_1", "test_4_1", "test_4_2"]);
        assert_eq!(tests[0].reference, Some(p1.join("test_1_1.png")));
        assert_eq!(tests[1].reference, Some(p4.join("4_1.png")));
        assert_eq!(tests[2].reference, None);
    }

    #[test]
    fn duplicate_names_get_distinct_output_folders() {
        let root = tempfile::tempdir().unwrap();
        for d in ["a", "b"] {
            let dir = root.path().join(d);
            std::fs::create_dir(&dir).unwrap();
            std::fs::write(dir.join("test_1_1.xml"), "").unwrap();
        }
        let names: Vec<String> = find_tests(root.path())
            .unwrap()
            .into_iter()
            .map(|t| t.name)
            .collect();
        assert_eq!(names, ["test_1_1", "test_1_1-2"]);
    }
}

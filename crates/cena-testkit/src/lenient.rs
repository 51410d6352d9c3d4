//! The corpus of `tests/lenient/` and its `EXPECTED` table, which the
//! scene reader's tests (`.xml` rows) and the model reader's (`.3d` rows)
//! both check: one reading of the table, one rule for a match.

use std::path::PathBuf;

use crate::workspace_root;

/// One row of `tests/lenient/EXPECTED`: a warning `file` must give, where
/// (`line:col`) and a fragment of its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExpectedWarning {
    /// The file's name inside [`corpus`] (`….xml` or `….3d`).
    pub file: String,
    /// Where the warning points, `line:col` as the table writes it;
    /// [`mismatch`]'s `place` turns it into the prefix the warning must
    /// start with.
    pub at: String,
    /// Text the warning must contain somewhere (not the whole message).
    pub fragment: String,
}

/// The folder of the corpus.
pub fn corpus() -> PathBuf {
    workspace_root().join("tests/lenient")
}

/// Every row of the table, in order (blank lines and `#` comments skipped).
/// A row that is not `file | line:col | fragment` fails the test.
pub fn expected() -> Vec<ExpectedWarning> {
    let table = std::fs::read_to_string(corpus().join("EXPECTED"))
        .expect("tests/lenient/EXPECTED is readable");
    table
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let cols: Vec<&str> = l.splitn(3, " | ").collect();
            assert_eq!(cols.len(), 3, "EXPECTED: bad row {l:?}");
            ExpectedWarning {
                file: cols[0].into(),
                at: cols[1].into(),
                fragment: cols[2].into(),
            }
        })
        .collect()
}

/// The corpus files whose names end in `suffix`, sorted.
pub fn files(suffix: &str) -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(corpus())
        .expect("tests/lenient is readable")
        .map(|e| {
            e.expect("directory entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .filter(|n| n.ends_with(suffix))
        .collect();
    files.sort();
    files
}

/// `None` when `got` are exactly `file`'s rows of `rows`, in order, each
/// starting with `place(at)` and containing its fragment; else what
/// differed, for the test's report.
pub fn mismatch(
    file: &str,
    rows: &[ExpectedWarning],
    got: &[String],
    place: impl Fn(&str) -> String,
) -> Option<String> {
    let want: Vec<&ExpectedWarning> = rows.iter().filter(|r| r.file == file).collect();
    let fits = got.len() == want.len()
        && got
            .iter()
            .zip(&want)
            .all(|(g, w)| g.starts_with(&place(&w.at)) && g.contains(w.fragment.as_str()));
    (!fits).then(|| {
        let want: Vec<String> = want
            .iter()
            .map(|r| format!("{} {}", r.at, r.fragment))
            .collect();
        format!("{file}: expected {want:#?}\ngot {got:#?}")
    })
}

/// One line for each row of `rows` naming a file the folder does not have.
pub fn missing_files<'a>(rows: impl IntoIterator<Item = &'a ExpectedWarning>) -> Vec<String> {
    rows.into_iter()
        .filter(|r| !corpus().join(&r.file).exists())
        .map(|r| format!("EXPECTED names {}, which is not in the folder", r.file))
        .collect()
}

//! The count of skipped tests over one `cargo test` run, so that the run
//! ends by saying what did not run and why, and CI can insist on none.
//!
//! Every skip appends one line (what was missing, the test, why) to a file
//! named for the `cargo` process that started the test binaries: all the
//! binaries of one `cargo test --workspace` share that parent, and a later
//! run starts a new file. The `skip_summary` test of this crate, the last
//! test binary of the workspace to run (cargo runs packages in name order;
//! `cena-texgen`'s tests after it never skip), prints the totals and
//! removes the file.

use std::io::Write;
use std::path::{Path, PathBuf};

/// The label of a skip no `CENA_REQUIRE_*` variable can demand.
pub const UNREQUIRABLE: &str = "something no variable can require";

/// One skipped test, as recorded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Skip {
    /// What was missing ([`crate::Need::label`] or [`UNREQUIRABLE`]).
    pub missing: String,
    /// The test binary and the test's name.
    pub test: String,
    /// The reason the test printed.
    pub why: String,
}

/// Appends a skip to this run's file. A tally that cannot be written is
/// not worth failing a test over: the `skipping:` line was printed anyway.
pub(crate) fn record(missing: &str, why: &str) {
    let Some(path) = run_file(parent_id()) else {
        return;
    };
    if let Some(dir) = path.parent() {
        let _ = std::fs::create_dir_all(dir);
    }
    let test = format!(
        "{} {}",
        binary_name(),
        std::thread::current().name().unwrap_or("?")
    );
    let line = format!(
        "{}\t{}\t{}\n",
        one_line(missing),
        one_line(&test),
        one_line(why)
    );
    // One write of a short line to a file opened for appending: lines of
    // tests running at once do not interleave.
    if let Ok(mut f) = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&path)
    {
        let _ = f.write_all(line.as_bytes());
    }
}

/// The skips recorded by the test binaries that the process `cargo` (this
/// process's parent, for a test binary) started, and the file holding them.
pub fn this_run() -> (Vec<Skip>, Option<PathBuf>) {
    let Some(path) = run_file(parent_id()) else {
        return (Vec::new(), None);
    };
    let text = std::fs::read_to_string(&path).unwrap_or_default();
    (parse(&text), Some(path))
}

/// The recorded lines, read back.
pub fn parse(text: &str) -> Vec<Skip> {
    text.lines()
        .filter_map(|l| {
            let mut f = l.splitn(3, '\t');
            Some(Skip {
                missing: f.next()?.to_string(),
                test: f.next()?.to_string(),
                why: f.next()?.to_string(),
            })
        })
        .collect()
}

/// How many skips each missing thing caused, in order of first appearance.
pub fn totals(skips: &[Skip]) -> Vec<(String, usize)> {
    let mut out: Vec<(String, usize)> = Vec::new();
    for s in skips {
        match out.iter_mut().find(|(m, _)| *m == s.missing) {
            Some((_, n)) => *n += 1,
            None => out.push((s.missing.clone(), 1)),
        }
    }
    out
}

/// Removes tallies left by runs that ended before their summary (a run of
/// one package, a failed run) once they are a day old.
pub fn remove_stale(keep: Option<&Path>) {
    let Some(dir) = tally_dir() else { return };
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return;
    };
    let day = std::time::Duration::from_secs(24 * 3600);
    for e in entries.flatten() {
        let path = e.path();
        let old = e
            .metadata()
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| t.elapsed().ok())
            .is_some_and(|age| age > day);
        if old && Some(path.as_path()) != keep {
            let _ = std::fs::remove_file(path);
        }
    }
}

/// `target/<profile>/cena-skips`: beside the test binaries
/// (`target/<profile>/deps/…`), so each build folder keeps its own.
fn tally_dir() -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    Some(exe.parent()?.parent()?.join("cena-skips"))
}

fn run_file(parent: u32) -> Option<PathBuf> {
    Some(tally_dir()?.join(format!("{parent}.tsv")))
}

#[cfg(unix)]
fn parent_id() -> u32 {
    std::os::unix::process::parent_id()
}

/// Elsewhere every run shares one file, which its summary removes.
#[cfg(not(unix))]
fn parent_id() -> u32 {
    0
}

fn binary_name() -> String {
    std::env::current_exe()
        .ok()
        .and_then(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .map(|s| match s.rsplit_once('-') {
            Some((name, hash)) if hash.chars().all(|c| c.is_ascii_hexdigit()) => name.to_string(),
            _ => s,
        })
        .unwrap_or_else(|| "?".into())
}

fn one_line(s: &str) -> String {
    s.replace(['\t', '\n', '\r'], " ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_read_back_and_add_up() {
        let text = "a GPU adapter\tx t1\tno adapter\n\
                    a display\tx t2\tno Xvfb\n\
                    a GPU adapter\ty t3\tno adapter\n";
        let skips = parse(text);
        assert_eq!(skips.len(), 3);
        assert_eq!(skips[1].why, "no Xvfb");
        assert_eq!(
            totals(&skips),
            vec![
                ("a GPU adapter".to_string(), 2),
                ("a display".to_string(), 1)
            ]
        );
    }

    #[test]
    fn a_reason_with_tabs_and_newlines_stays_on_its_line() {
        let line = format!("m\tt\t{}\n", one_line("two\nlines\tand a tab"));
        assert_eq!(parse(&line)[0].why, "two lines and a tab");
    }
}

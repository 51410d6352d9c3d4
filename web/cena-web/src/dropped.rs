//! Files dropped on the page or picked with its file inputs: into a
//! [`Memory`] under their paths relative to what was dropped, and the
//! scenes among them.
//!
//! The page's script walks a dropped folder (or reads an input's
//! `webkitRelativePath`) and hands over each file's path and bytes; a
//! single folder dropped whole is taken as the root, so `test_4_3/x.xml`
//! is `x.xml` and the files it names resolve beside it.

use std::path::{Path, PathBuf};

use cena_source::Memory;

/// The dropped files, the common top folder taken off.
pub fn memory(paths: &[String], data: Vec<Vec<u8>>) -> Memory {
    let top = common_top(paths);
    let mut files = Memory::new();
    for (p, bytes) in paths.iter().zip(data) {
        let rel = p.trim_start_matches('/');
        let rel = rel.strip_prefix(top.as_str()).unwrap_or(rel);
        files.insert(PathBuf::from(rel), bytes);
    }
    files
}

/// `"dir/"` when every path starts with the same folder, else `""`.
fn common_top(paths: &[String]) -> String {
    let mut tops = paths
        .iter()
        .map(|p| p.trim_start_matches('/').split_once('/').map(|(t, _)| t));
    match tops.next().flatten() {
        Some(first) if tops.all(|t| t == Some(first)) => format!("{first}/"),
        _ => String::new(),
    }
}

/// The scene files among the drop, in the order the page lists them: XML
/// files whose root element is `<world>` or `<scene>`, without those that
/// another one includes, sorted by path (so `test_2_1.xml` comes first).
pub fn scenes(files: &Memory) -> Vec<PathBuf> {
    let xml: Vec<(&Path, String)> = files
        .paths()
        .filter(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("xml")))
        .filter_map(|p| {
            let bytes = files.get(p)?;
            Some((p, String::from_utf8_lossy(bytes).into_owned()))
        })
        .filter(|(_, text)| root_is_scene(text))
        .collect();
    // Lower-cased once: each is searched for every other file's name.
    let lower: Vec<(&Path, String)> = xml
        .iter()
        .map(|(p, text)| (*p, text.to_ascii_lowercase()))
        .collect();
    let mut out: Vec<PathBuf> = xml
        .iter()
        .filter(|(p, _)| !included_by_another(p, &lower))
        .map(|(p, _)| p.to_path_buf())
        .collect();
    if out.is_empty() {
        // Every scene includes another (a loop): offer them all, the
        // loader then names the cycle.
        out = xml.iter().map(|(p, _)| p.to_path_buf()).collect();
    }
    out.sort();
    out
}

/// Whether the first element of the text is `<world` or `<scene`, past
/// the declaration, comments and a BOM.
fn root_is_scene(text: &str) -> bool {
    let mut rest = text.trim_start_matches('\u{feff}');
    loop {
        rest = rest.trim_start();
        if let Some(r) = rest.strip_prefix("<?") {
            rest = r.split_once("?>").map_or("", |(_, r)| r);
        } else if let Some(r) = rest.strip_prefix("<!--") {
            rest = r.split_once("-->").map_or("", |(_, r)| r);
        } else if let Some(r) = rest.strip_prefix("<!") {
            rest = r.split_once('>').map_or("", |(_, r)| r);
        } else {
            let name: String = rest
                .strip_prefix('<')
                .unwrap_or("")
                .chars()
                .take_while(|c| c.is_alphanumeric())
                .collect();
            return name.eq_ignore_ascii_case("world") || name.eq_ignore_ascii_case("scene");
        }
    }
}

/// Whether another scene file names this one in a `file="…"` attribute
/// (an `<input>` include), compared by file name, ignoring case; `lower`
/// holds each scene file's text lower-cased.
fn included_by_another(path: &Path, lower: &[(&Path, String)]) -> bool {
    let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
        return false;
    };
    let name = name.to_ascii_lowercase();
    lower.iter().filter(|(p, _)| *p != path).any(|(_, text)| {
        text.split("file=").skip(1).any(|rest| {
            let value = rest.trim_start_matches(['"', '\'']);
            let value = value.split(['"', '\'']).next().unwrap_or("");
            value.rsplit(['/', '\\']).next() == Some(name.as_str())
        })
    })
}

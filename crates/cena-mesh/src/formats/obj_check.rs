//! What tobj leaves out, done in one light pass before it runs. tobj says
//! only "face vertex index out of bounds" or "face parse error", with no
//! place, accepts NaN, and in debug builds overflows on some texture and
//! normal indices; so every number of a `v`, `vt` or `vn` line and every
//! face index is checked here, with its line:col. The pass also drops a
//! byte-order mark and joins `\` continuation lines, which tobj does not
//! know, keeping a map back to the file's own lines and columns.

use std::borrow::Cow;
use std::path::Path;

use crate::MeshError;
use crate::input::{line_col, quote_str, strip_bom};

/// Where a stretch of a joined line came from.
struct Piece {
    /// Byte offset in the joined line where the stretch starts.
    at: usize,
    /// The file's line (1-based).
    line: usize,
}

/// OBJ text ready for tobj, with the way back to the file's positions.
pub(super) struct ObjText<'a> {
    pub text: Cow<'a, str>,
    /// One entry per joined line; `None` when no line was continued.
    map: Option<Vec<Vec<Piece>>>,
    /// Where the bytes stop being UTF-8, if they do (they were decoded
    /// with replacement characters, so a Latin-1 comment does no harm).
    pub not_utf8: Option<(usize, usize, u8)>,
}

impl<'a> ObjText<'a> {
    pub(super) fn new(bytes: &'a [u8]) -> Self {
        let bytes = strip_bom(bytes);
        let not_utf8 = std::str::from_utf8(bytes).err().map(|e| {
            let (line, col) = line_col(bytes, e.valid_up_to());
            (line, col, bytes[e.valid_up_to()])
        });
        let mut text = String::from_utf8_lossy(bytes);
        if let Some(blanked) = blank_trailing_comments(&text) {
            text = Cow::Owned(blanked);
        }
        if !text.contains("\\\n") && !text.contains("\\\r\n") && !text.ends_with('\\') {
            return Self {
                text,
                map: None,
                not_utf8,
            };
        }
        let (joined, map) = join_continued(&text);
        Self {
            text: Cow::Owned(joined),
            map: Some(map),
            not_utf8,
        }
    }

    /// The file's line and column of byte `at` of joined line `index`.
    fn place(&self, index: usize, at: usize) -> (usize, usize) {
        let Some(map) = &self.map else {
            return (index + 1, at + 1);
        };
        match map
            .get(index)
            .and_then(|p| p.iter().rev().find(|p| p.at <= at))
        {
            Some(p) => (p.line, at - p.at + 1),
            None => (index + 1, at + 1),
        }
    }

    /// Checks every line tobj would act on; the first problem, if any, as
    /// an error at its line:col.
    pub(super) fn check(&self, path: &Path) -> Result<(), MeshError> {
        let mut seen = [0usize; 3];
        let mut later = Vec::new();
        for (i, line) in self.text.lines().enumerate() {
            let mut words = words(line);
            let Some((_, key)) = words.next() else {
                continue;
            };
            let kind = match key {
                "v" => Some(0),
                "vt" => Some(1),
                "vn" => Some(2),
                _ => None,
            };
            let result = match (kind, key) {
                (Some(k), _) => numbers(k, line.len(), words).map(|()| seen[k] += 1),
                (None, "f" | "l") => {
                    words.try_for_each(|(at, w)| face_vertex(at, w, &seen, i, &mut later))
                }
                (None, "usemtl") if line.trim_end().len() == key.len() => {
                    Err((line.len(), "expected a material name after 'usemtl'".into()))
                }
                _ => Ok(()),
            };
            result.map_err(|(at, m)| self.error(path, i, at, m))?;
        }
        // Forward references and texture or normal indices are judged
        // against the whole file, as tobj judges them.
        for l in later {
            if let Some(m) = l.problem(&seen) {
                return Err(self.error(path, l.line, l.at, m));
            }
        }
        Ok(())
    }

    fn error(&self, path: &Path, index: usize, at: usize, message: String) -> MeshError {
        let (line, col) = self.place(index, at);
        MeshError::syntax(path, line, col, message)
    }
}

/// The text with each line that ends in `\` joined to the next (a space
/// in place of the backslash), and for each joined line its pieces.
fn join_continued(text: &str) -> (String, Vec<Vec<Piece>>) {
    let mut out = String::with_capacity(text.len());
    let mut map = Vec::new();
    let mut pieces = Vec::new();
    let mut start = 0;
    let mut raw_lines = text.split('\n').peekable();
    let mut n = 0;
    while let Some(raw) = raw_lines.next() {
        n += 1;
        if raw.is_empty() && raw_lines.peek().is_none() {
            break;
        }
        let line = raw.strip_suffix('\r').unwrap_or(raw);
        pieces.push(Piece {
            at: out.len() - start,
            line: n,
        });
        match line.strip_suffix('\\') {
            Some(body) => {
                out.push_str(body);
                out.push(' ');
            }
            None => {
                out.push_str(line);
                out.push('\n');
                start = out.len();
                map.push(std::mem::take(&mut pieces));
            }
        }
    }
    if !pieces.is_empty() {
        map.push(pieces);
    }
    (out, map)
}

/// The words of a line with their byte offsets.
fn words(line: &str) -> impl Iterator<Item = (usize, &str)> {
    line.split_ascii_whitespace()
        .map(move |w| (w.as_ptr() as usize - line.as_ptr() as usize, w))
}

type Problem = (usize, String);

const KINDS: [&str; 3] = ["a 'v' line", "a 'vt' line", "a 'vn' line"];

/// The numbers after `v`, `vt` or `vn` (kind 0, 1, 2): as many as tobj
/// needs, each finite, and for `v` then nothing, a weight or a colour.
fn numbers<'a>(
    kind: usize,
    end: usize,
    mut words: impl Iterator<Item = (usize, &'a str)>,
) -> Result<(), Problem> {
    let names: &[&str] = [&["x", "y", "z"][..], &["u", "v"], &["x", "y", "z"]][kind];
    for name in names {
        let Some((at, w)) = words.next() else {
            return Err((
                end,
                format!(
                    "expected {name} of {} (a number), found the end of the line",
                    KINDS[kind]
                ),
            ));
        };
        number(at, w, &format!("{name} of {}", KINDS[kind]))?;
    }
    if kind != 0 {
        return Ok(());
    }
    let extra: Vec<(usize, &str)> = words.collect();
    match extra.len() {
        0 => Ok(()),
        1 if number(extra[0].0, extra[0].1, "the vertex weight w")? == 0.0 => Err((
            extra[0].0,
            "expected the vertex weight w (a number other than 0), found '0'".into(),
        )),
        1 => Ok(()),
        3 => extra
            .iter()
            .try_for_each(|&(at, w)| number(at, w, "a colour value").map(drop)),
        n => Err((
            extra[0].0,
            format!(
                "expected x y z, then nothing, a weight w or a colour r g b; found {n} more values"
            ),
        )),
    }
}

/// One finite number, or why `w` is not one.
fn number(at: usize, w: &str, what: &str) -> Result<f32, Problem> {
    match w.parse::<f32>() {
        Ok(x) if x.is_finite() => Ok(x),
        Ok(_) => Err((
            at,
            format!("expected {what} (a finite number), found {}", quote_str(w)),
        )),
        Err(_) if w.replace(',', ".").parse::<f32>().is_ok() => Err((
            at,
            format!(
                "expected {what} as a number such as 0.5 (with a dot, not a comma), found {}",
                quote_str(w)
            ),
        )),
        Err(_) => Err((
            at,
            format!("expected {what} (a number), found {}", quote_str(w)),
        )),
    }
}

/// A face index to judge once the whole file has been counted.
struct Later {
    line: usize,
    at: usize,
    kind: usize,
    index: i64,
    /// How many of its kind came before its line.
    before: usize,
}

const INDEX_NAMES: [&str; 3] = ["face index", "texture-coordinate index", "normal index"];
const COUNT_NAMES: [[&str; 2]; 3] = [
    ["vertex", "vertices"],
    ["texture coordinate (vt)", "texture coordinates (vt)"],
    ["normal (vn)", "normals (vn)"],
];

/// "1 vertex", "3 vertices": `n` things of `kind`.
fn count_of(n: usize, kind: usize) -> String {
    format!("{n} {}", COUNT_NAMES[kind][usize::from(n != 1)])
}

impl Later {
    fn problem(&self, total: &[usize; 3]) -> Option<String> {
        // tobj ignores texture and normal indices in a file without any.
        if self.kind > 0 && total[self.kind] == 0 {
            return None;
        }
        let name = INDEX_NAMES[self.kind];
        let i = self.index;
        if i == 0 {
            Some(format!(
                "{name} 0 is invalid: OBJ counts from 1 (or back from -1 for the last one)"
            ))
        } else if i < 0 && i.unsigned_abs() > self.before as u64 {
            Some(format!(
                "{name} {i} is out of range: the file has {} before this line",
                count_of(self.before, self.kind)
            ))
        } else if i > 0 && i as u64 > total[self.kind] as u64 {
            Some(format!(
                "{name} {i} is out of range: the file has {}",
                count_of(total[self.kind], self.kind)
            ))
        } else {
            None
        }
    }
}

/// One `v`, `v/vt`, `v//vn` or `v/vt/vn` word of a face line at byte `at`
/// of joined line `line`. Vertex indices that cannot be right are refused
/// at once; the rest wait in `later` for the file's totals.
fn face_vertex(
    at: usize,
    w: &str,
    seen: &[usize; 3],
    line: usize,
    later: &mut Vec<Later>,
) -> Result<(), Problem> {
    let malformed = || {
        (
            at,
            format!(
                "expected a face vertex such as 3, 3/1, 3//2 or 3/1/2, found {}",
                quote_str(w)
            ),
        )
    };
    let mut offset = 0;
    for (kind, part) in w.split('/').enumerate() {
        let here = at + offset;
        offset += part.len() + 1;
        if kind > 2 || (kind == 0 && part.is_empty()) {
            return Err(malformed());
        }
        if part.is_empty() {
            continue;
        }
        let index: i64 = part.parse().map_err(|_| malformed())?;
        let before = seen[kind];
        let pending = Later {
            line,
            at: here,
            kind,
            index,
            before,
        };
        let fits_now = index != 0 && index.unsigned_abs() <= before as u64;
        if fits_now {
            continue;
        }
        // A vertex index of 0, or counting back past the start, is wrong
        // whatever follows; a forward one may still be met later.
        if kind == 0 && index <= 0 {
            return Err((here, pending.problem(seen).unwrap_or_default()));
        }
        later.push(pending);
    }
    Ok(())
}

/// `v 1 2 3 # a note`: a comment after the data of a line, which many
/// exporters and hand edits write, blanked out (spaces, so every column
/// stays where it was); `None` when no line has one. Whole-line comments
/// are left to tobj.
fn blank_trailing_comments(text: &str) -> Option<String> {
    let trailing = |line: &str| {
        let body = line.trim_start();
        if body.starts_with('#') {
            return None;
        }
        let b = line.as_bytes();
        (1..b.len()).find(|&i| b[i] == b'#' && b[i - 1].is_ascii_whitespace())
    };
    if !text.lines().any(|l| trailing(l).is_some()) {
        return None;
    }
    let mut out = String::with_capacity(text.len());
    for line in text.split_inclusive('\n') {
        match trailing(line) {
            Some(at) => {
                let end = line.trim_end_matches(['\n', '\r']).len();
                out.push_str(&line[..at]);
                out.extend(std::iter::repeat_n(' ', end - at));
                out.push_str(&line[end..]);
            }
            None => out.push_str(line),
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use crate::Mesh;
    use crate::formats::read_obj;
    use std::path::Path;

    fn read(text: &str) -> Result<Mesh, String> {
        read_obj(Path::new("x.obj"), text.as_bytes()).map_err(|e| e.to_string())
    }

    const TRI: &str = "v -1 0 1\nv 1 0 1\nv 1 0 -1\n";

    /// A comment after a line's data is ignored, and the columns of later
    /// problems on such lines stay right.
    #[test]
    fn comments_after_the_data_of_a_line_are_ignored() {
        let m = read(
            "v -1 0 1   # first corner\nv 1 0 1 1.0 # with w\nv 1 0 -1\r\nf 1 2 3 # one face\n",
        )
        .unwrap();
        assert_eq!(m.triangle_count(), 1);
        assert_eq!(m.vertices[1].position, [1.0, 0.0, 1.0]);
        let e = read("v -1 0 1 # ok\nv 1 x 1 # bad y\nv 1 0 -1\nf 1 2 3\n").unwrap_err();
        assert!(e.starts_with("x.obj:2:5: "), "{e}");
        // A `#` inside a token is not a comment.
        let e = read("v -1 0 1#x\nv 1 0 1\nv 1 0 -1\nf 1 2 3\n").unwrap_err();
        assert!(e.starts_with("x.obj:1:"), "{e}");
    }

    #[test]
    fn face_indices_out_of_range_are_placed() {
        let cases = [
            (
                "f 1 2 9",
                "x.obj:4:7: face index 9 is out of range: the file has 3 vertices",
            ),
            (
                "f 0 1 2",
                "x.obj:4:3: face index 0 is invalid: OBJ counts from 1 (or back from -1 for \
                 the last one)",
            ),
            (
                "f -1 -2 -4",
                "x.obj:4:9: face index -4 is out of range: the file has 3 vertices before \
                 this line",
            ),
            (
                "f 1 2 3/x",
                "x.obj:4:7: expected a face vertex such as 3, 3/1, 3//2 or 3/1/2, found '3/x'",
            ),
            (
                "f 1 2 //3",
                "x.obj:4:7: expected a face vertex such as 3, 3/1, 3//2 or 3/1/2, found '//3'",
            ),
        ];
        for (face, want) in cases {
            assert_eq!(read(&format!("{TRI}{face}\n")).unwrap_err(), want, "{face}");
        }
        // A negative index within range and a forward reference both read.
        assert_eq!(
            read(&format!("{TRI}f -3 -2 -1\n")).map(|m| m.triangle_count()),
            Ok(1)
        );
        assert_eq!(
            read("v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n").map(|m| m.triangle_count()),
            Ok(1)
        );
    }

    #[test]
    fn texture_and_normal_indices_are_checked_without_panicking() {
        let text = format!("{TRI}vt 0 0\nvn 0 1 0\nf 1/1 2/0 3/1\n");
        let e = read(&text).unwrap_err();
        assert!(
            e.starts_with("x.obj:6:9: texture-coordinate index 0 is invalid"),
            "{e}"
        );
        let e = read(&format!("{TRI}vt 0 0\nvn 0 1 0\nf 1//1 2//1 3//2\n")).unwrap_err();
        assert_eq!(
            e,
            "x.obj:6:16: normal index 2 is out of range: the file has 1 normal (vn)"
        );
        // With no vt lines at all, tobj ignores texture indices; so do we.
        assert!(read(&format!("{TRI}f 1/7 2/7 3/7\n")).is_ok());
    }

    #[test]
    fn vertex_lines_are_checked_with_a_comma_hint() {
        let e = read("v -1 0 1\nv 1,5 0 1\n").unwrap_err();
        assert_eq!(
            e,
            "x.obj:2:3: expected x of a 'v' line as a number such as 0.5 (with a dot, not \
             a comma), found '1,5'"
        );
        let e = read("v 1 0\n").unwrap_err();
        assert_eq!(
            e,
            "x.obj:1:6: expected z of a 'v' line (a number), found the end of the line"
        );
        let e = read("v 1 0 0 0\n").unwrap_err();
        assert!(
            e.starts_with("x.obj:1:9: expected the vertex weight w"),
            "{e}"
        );
    }

    #[test]
    fn continued_lines_are_joined_and_errors_keep_the_files_place() {
        let m = read("v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nf 1 2 \\\n 3 4\n").unwrap();
        assert_eq!(m.triangle_count(), 2);
        let e = read("v -1 0 1\nv 1 0 1\r\nv 1 0 -1\nf 1 2 \\\r\n  3 \\\n 9\n").unwrap_err();
        assert_eq!(
            e,
            "x.obj:6:2: face index 9 is out of range: the file has 3 vertices"
        );
    }

    #[test]
    fn a_byte_order_mark_and_latin1_comments_do_no_harm() {
        let plain = format!("{TRI}f 1 2 3\n");
        let with_bom = format!("\u{feff}{plain}");
        assert_eq!(read(&with_bom), read(&plain));
        let mut latin1 = b"# caf\xE9\n".to_vec();
        latin1.extend_from_slice(plain.as_bytes());
        assert!(read_obj(Path::new("x.obj"), &latin1).is_ok());
        let e = read_obj(Path::new("x.obj"), b"\x00\xC7\xFF\x10").unwrap_err();
        assert!(
            e.to_string().starts_with("x.obj:1:2: expected an OBJ file"),
            "{e}"
        );
    }

    #[test]
    fn zero_normals_are_repaired() {
        let m = read(&format!("{TRI}vn 0 0 0\nf 1//1 2//1 3//1\n")).unwrap();
        for v in &m.vertices {
            assert_eq!(v.normal, [0.0, 1.0, 0.0], "{v:?}");
        }
    }
}

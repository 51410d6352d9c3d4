//! The `.patch` grammar (NOTES §2), read line by line so an error can name
//! the line and column and say what belonged there.

use std::path::Path;

use super::PatchSet;
use crate::MeshError;
use crate::input::{line_col, lone_cr_as_lf_str, quote_str, strip_bom_str};

/// One number-like token and where it starts (1-based).
struct Token<'a> {
    text: &'a str,
    col: usize,
}

/// Splits a line on commas and white space, keeping columns.
fn tokens(line: &str) -> Vec<Token<'_>> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, ch) in line
        .char_indices()
        .chain(std::iter::once((line.len(), ',')))
    {
        let sep = ch == ',' || ch.is_whitespace();
        match (sep, start) {
            (true, Some(s)) => {
                out.push(Token {
                    text: &line[s..i],
                    col: s + 1,
                });
                start = None;
            }
            (false, None) => start = Some(i),
            _ => {}
        }
    }
    out
}

struct Reader<'a> {
    path: &'a Path,
    lines: Vec<(usize, &'a str)>,
    next: usize,
}

impl<'a> Reader<'a> {
    fn new(path: &'a Path, text: &'a str) -> Self {
        let lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l))
            .filter(|(_, l)| !l.trim().is_empty())
            .collect();
        Self {
            path,
            lines,
            next: 0,
        }
    }

    fn remaining(&self) -> usize {
        self.lines.len() - self.next
    }

    fn end_line(&self) -> usize {
        self.lines.last().map_or(1, |l| l.0)
    }

    /// The error for a declared count that the lines left cannot hold,
    /// placed where the count was written.
    fn too_few(&self, n: usize, what: &str, at: (usize, usize)) -> MeshError {
        MeshError::syntax(
            self.path,
            at.0,
            at.1,
            format!(
                "the file says {n} {what} but has only {} more lines (it ends at line {})",
                self.remaining(),
                self.end_line()
            ),
        )
    }

    /// The next non-empty line with exactly `n` tokens.
    fn line(&mut self, n: usize, what: &str) -> Result<(usize, Vec<Token<'a>>), MeshError> {
        let Some(&(no, text)) = self.lines.get(self.next) else {
            return Err(MeshError::syntax(
                self.path,
                self.end_line(),
                1,
                format!("the file ends where {what} was expected"),
            ));
        };
        self.next += 1;
        let t = tokens(text);
        if t.len() != n {
            if let Some(e) = decimal_commas(self.path, (no, text), n) {
                return Err(e);
            }
            let col = t.get(n).map_or(text.len() + 1, |t| t.col);
            return Err(MeshError::syntax(
                self.path,
                no,
                col,
                format!(
                    "expected {what} ({n} value{}), found {}",
                    plural(n),
                    t.len()
                ),
            ));
        }
        Ok((no, t))
    }

    /// A count line: the value, with the line and column it was written at
    /// (for a message when the data that follows falls short).
    fn count(&mut self, what: &str) -> Result<(usize, usize, usize), MeshError> {
        let (no, t) = self.line(1, what)?;
        let col = t[0].col;
        t[0].text
            .parse::<usize>()
            .map(|n| (n, no, col))
            .map_err(|_| {
                MeshError::syntax(
                    self.path,
                    no,
                    t[0].col,
                    format!(
                        "expected {what} (a whole number), found {}",
                        quote_str(t[0].text)
                    ),
                )
            })
    }
}

/// The error for a line written with decimal commas (`1,5 0,0 2,25`): only
/// when reading each comma between two digits as a decimal point gives
/// exactly `n` values, placed at the first such number.
fn decimal_commas(path: &Path, (no, text): (usize, &str), n: usize) -> Option<MeshError> {
    let words: Vec<(usize, &str)> = text
        .split_whitespace()
        .map(|w| (w.as_ptr() as usize - text.as_ptr() as usize + 1, w))
        .collect();
    let decimal = |w: &str| {
        let b = w.as_bytes();
        w.matches(',').count() == 1
            && (1..b.len().saturating_sub(1))
                .any(|i| b[i] == b',' && b[i - 1].is_ascii_digit() && b[i + 1].is_ascii_digit())
    };
    let (col, word) = *words.iter().find(|(_, w)| decimal(w))?;
    let values_if_decimal = words.len() == n
        && words
            .iter()
            .all(|(_, w)| w.replace(',', ".").parse::<f64>().is_ok());
    values_if_decimal.then(|| {
        MeshError::syntax(
            path,
            no,
            col,
            format!(
                "expected a number such as 0.5 (with a dot, not a comma), found {}",
                quote_str(word)
            ),
        )
    })
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// Reads a `.patch` file; errors carry the path, line and column.
pub fn parse_patch_file(path: &Path) -> Result<PatchSet, MeshError> {
    parse_patch_file_from(&cena_source::Disk, path)
}

/// [`parse_patch_file`] with the file read from `source` instead of the disk.
pub fn parse_patch_file_from(
    source: &dyn cena_source::Source,
    path: &Path,
) -> Result<PatchSet, MeshError> {
    let bytes = source.read(path).map_err(|e| MeshError::io(path, e))?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        let (line, col) = line_col(&bytes, e.valid_up_to());
        let bad = bytes[e.valid_up_to()];
        MeshError::syntax(
            path,
            line,
            col,
            format!("expected UTF-8 text, found the byte 0x{bad:02X}"),
        )
    })?;
    parse_patch_str(path, text)
}

/// Parses `.patch` text; `path` is only used in messages. A leading
/// byte-order mark is skipped and columns count from after it.
pub fn parse_patch_str(path: &Path, text: &str) -> Result<PatchSet, MeshError> {
    let text = strip_bom_str(text);
    let text = lone_cr_as_lf_str(text);
    let mut r = Reader::new(path, &text);
    let (n, no, col) = r.count("the number of patches")?;
    if n == 0 {
        return Err(MeshError::syntax(
            path,
            no,
            col,
            "the file says 0 patches; expected at least 1",
        ));
    }
    if n > r.remaining() {
        return Err(r.too_few(n, "patches", (no, col)));
    }
    let mut raw = Vec::with_capacity(n);
    for p in 0..n {
        let (no, t) = r.line(
            16,
            &format!("the 16 control-point indices of patch {}", p + 1),
        )?;
        let mut idx = [0u32; 16];
        for (k, tok) in t.iter().enumerate() {
            idx[k] = tok.text.parse().map_err(|_| {
                MeshError::syntax(
                    path,
                    no,
                    tok.col,
                    format!(
                        "expected a control-point index (a whole number ≥ 0), found {}",
                        quote_str(tok.text)
                    ),
                )
            })?;
        }
        raw.push((no, t.iter().map(|t| t.col).collect::<Vec<_>>(), idx));
    }
    let (m, no, col) = r.count("the number of control points")?;
    if m > r.remaining() {
        return Err(r.too_few(m, "control points", (no, col)));
    }
    let mut points = Vec::with_capacity(m);
    for k in 0..m {
        let (no, t) = r.line(3, &format!("control point {k} as x, y, z"))?;
        let mut p = [0.0; 3];
        for (c, tok) in t.iter().enumerate() {
            p[c] = tok
                .text
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    MeshError::syntax(
                        path,
                        no,
                        tok.col,
                        format!(
                            "expected a finite number for {}, found {}",
                            ["x", "y", "z"][c],
                            quote_str(tok.text)
                        ),
                    )
                })?;
        }
        points.push(p);
    }
    if let Some(&(no, _)) = r.lines.get(r.next) {
        return Err(MeshError::syntax(
            path,
            no,
            1,
            format!("unexpected data after the {m} control points"),
        ));
    }
    let mut patches = Vec::with_capacity(n);
    for (no, cols, idx) in raw {
        if let Some(k) = idx.iter().position(|&i| i as usize >= m) {
            return Err(MeshError::syntax(
                path,
                no,
                cols[k],
                format!(
                    "control-point index {} is out of range: the file has {m} points (0..{})",
                    idx[k],
                    m.saturating_sub(1)
                ),
            ));
        }
        patches.push(idx);
    }
    Ok(PatchSet { patches, points })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<PatchSet, MeshError> {
        parse_patch_str(Path::new("t.patch"), text)
    }

    const ONE: &str = "1\n0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15\n16\n";

    fn with_points(head: &str) -> String {
        let mut s = head.to_string();
        for k in 0..16 {
            s.push_str(&format!("{}, {},0\n", k % 4, k / 4));
        }
        s
    }

    #[test]
    fn decimal_commas_zero_patches_and_lone_cr_line_ends() {
        let head = "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15\n16\n";
        let mut text = head.to_string();
        text.push_str("1,5 0,25 3\n");
        for _ in 1..16 {
            text.push_str("0 0 0\n");
        }
        let e = parse(&text).unwrap_err().to_string();
        assert_eq!(
            e,
            "t.patch:4:1: expected a number such as 0.5 (with a dot, not a comma), found '1,5'"
        );
        // Commas that separate values stay separators.
        let text = with_points(head).replace("\n", "\r");
        let set = parse(&text).unwrap();
        assert_eq!((set.patches.len(), set.points.len()), (1, 16));
        let e = parse("0\n0\n").unwrap_err().to_string();
        assert_eq!(
            e,
            "t.patch:1:1: the file says 0 patches; expected at least 1"
        );
    }

    #[test]
    fn reads_one_patch_without_final_newline() {
        let text = with_points(ONE);
        let p = parse(text.trim_end()).unwrap();
        assert_eq!(p.patches.len(), 1);
        assert_eq!(p.points.len(), 16);
        assert_eq!(p.points[5], [1.0, 1.0, 0.0]);
    }

    #[test]
    fn errors_name_line_and_column() {
        let text = with_points(ONE).replace("0,1,2,3,4", "0,1,x,3,4");
        let e = parse(&text).unwrap_err().to_string();
        assert_eq!(
            e,
            "t.patch:2:5: expected a control-point index (a whole number ≥ 0), found 'x'"
        );
        let text = with_points(ONE).replace(",15\n", ",99\n");
        let e = parse(&text).unwrap_err().to_string();
        assert!(e.starts_with("t.patch:2:"), "{e}");
        assert!(e.contains("out of range"), "{e}");
        let e = parse("7\n1,2\n").unwrap_err().to_string();
        assert!(e.contains("says 7 patches"), "{e}");
        let e = parse(&with_points(ONE).replace("3, 3,0", "3, 3"))
            .unwrap_err()
            .to_string();
        assert!(e.contains(":19:") && e.contains("control point 15"), "{e}");
    }

    #[test]
    fn a_byte_order_mark_is_skipped_and_invisible_characters_shown() {
        let text = with_points(ONE);
        assert_eq!(
            parse(&format!("\u{feff}{text}")).unwrap(),
            parse(&text).unwrap()
        );
        let e = parse(&format!(
            "\u{feff}{}",
            text.replacen("0,1,2", "0,\u{1}1,2", 1)
        ))
        .unwrap_err()
        .to_string();
        assert_eq!(
            e,
            "t.patch:2:3: expected a control-point index (a whole number ≥ 0), found '\\u{1}1'"
        );
        let e = parse(&text.replacen("0, 0,0", "\u{200b}0, 0,0", 1))
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "t.patch:4:1: expected a finite number for x, found '\\u{200b}0'"
        );
    }

    #[test]
    fn text_that_is_not_utf8_is_placed() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("l.patch");
        std::fs::write(&path, b"1\n0,1,\xE92\n").unwrap();
        let e = parse_patch_file(&path).unwrap_err().to_string();
        assert_eq!(
            e,
            format!(
                "{}:2:5: expected UTF-8 text, found the byte 0xE9",
                path.display()
            )
        );
    }

    #[test]
    fn short_data_is_placed_at_the_declared_count() {
        let e = parse("7\n1,2\n").unwrap_err().to_string();
        assert_eq!(
            e,
            "t.patch:1:1: the file says 7 patches but has only 1 more lines (it ends at line 2)"
        );
        // 16 points given, 20 declared: with a blank line added before it,
        // the count sits on line 4, column 2, and the message points there.
        let text = with_points(ONE).replacen("\n16\n", "\n\n 20\n", 1);
        let e = parse(&text).unwrap_err().to_string();
        assert_eq!(
            e,
            "t.patch:4:2: the file says 20 control points but has only 16 more lines \
             (it ends at line 20)"
        );
    }
}

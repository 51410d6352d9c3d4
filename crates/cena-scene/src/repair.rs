//! Repairs made to a scene's text before it is parsed: the slips real files
//! contain that XML forbids but the course's parser (tinyxml2) or other
//! engines accept.
//!
//! Most repairs keep the text's length in bytes and its line breaks (a
//! stray `<>` becomes two spaces, a forbidden `-` in a comment a space), so
//! offsets roxmltree reports are offsets into what the user wrote. Two
//! cannot: quotes added around an unquoted value (`angle=-90`) and blank
//! lines dropped before `<?xml …?>`. They are recorded in an
//! [`OffsetMap`] that the source keeps ([`SourceText::set_offsets`]), so
//! `line:col` stay those of the file as written. The file itself is never
//! changed: tools that read the comments (the conformance tool's generator
//! commands) see them as written.

use std::ops::Range;

use crate::model::Warning;
use crate::xml::{OffsetMap, SourceText};

/// Blanks out `<>` outside comments, CDATA and processing instructions
/// (such an empty tag has no meaning, and roxmltree would reject the whole
/// file), turns the dashes XML forbids inside a comment into spaces, puts
/// quotes around unquoted attribute values and lets a `<?xml …?>`
/// declaration that does not open the file through. Returns the repaired
/// text and a warning per repair, and gives `src` the map from the
/// repaired text's offsets to its own.
pub(crate) fn repair(src: &SourceText) -> (String, Vec<Warning>) {
    src.set_offsets(OffsetMap::default());
    let text = &src.text;
    let mut out = String::with_capacity(text.len());
    let mut map = OffsetMap::default();
    let mut warnings = Vec::new();
    let mut i = 0;
    let mut blank_declaration = None;
    match misplaced_declaration(text) {
        Some(Misplaced::AfterBlanks { decl }) => {
            warnings.push(Warning {
                span: src.span_at(decl),
                message: format!(
                    "the `<?xml …?>` declaration comes after {}, but XML forbids anything \
                     before it; read as if it came first",
                    blank_words(&text[..decl])
                ),
            });
            map.replace(&mut out, 0..decl, "");
            i = decl;
        }
        Some(Misplaced::AfterMarkup { decl, what }) => {
            warnings.push(Warning {
                span: src.span_at(decl.start),
                message: format!(
                    "the `<?xml …?>` declaration comes after {what}, but XML forbids anything \
                     before it; the declaration is ignored"
                ),
            });
            blank_declaration = Some(decl);
        }
        None => {}
    }
    while i < text.len() {
        let rest = &text[i..];
        if rest.starts_with("<!--") {
            i += comment(src, i, &mut out, &mut warnings);
            continue;
        }
        if let Some(decl) = blank_declaration.as_ref().filter(|d| d.start == i) {
            map.replace(&mut out, decl.clone(), &blanked(&text[decl.clone()]));
            i = decl.end;
            continue;
        }
        let skip_to = if rest.starts_with("<![CDATA[") {
            rest.find("]]>").map(|e| e + 3)
        } else if rest.starts_with("<?") {
            rest.find("?>").map(|e| e + 2)
        } else {
            None
        };
        if let Some(n) = skip_to {
            out.push_str(&rest[..n]);
            i += n;
        } else if rest.len() > 1 && rest.as_bytes()[1].is_ascii_alphabetic() {
            i += start_tag(src, i, &mut out, &mut map, &mut warnings);
        } else if rest.starts_with("<>") {
            warnings.push(Warning {
                span: src.span_at(i),
                message: "stray `<>` ignored".into(),
            });
            out.push_str("  ");
            i += 2;
        } else {
            // Copy up to the next `<`, where the next repair may start.
            let first = rest.chars().next().map_or(1, char::len_utf8);
            let n = rest[first..].find('<').map_or(rest.len(), |k| k + first);
            out.push_str(&rest[..n]);
            i += n;
        }
    }
    src.set_offsets(map);
    (out, warnings)
}

/// Whether [`repair`] might change `text`: `false` only when it surely
/// would not (and so would warn about nothing), which a few fast searches
/// tell far more cheaply than repairing. They look for what each repair
/// needs, wherever it is (inside quoted values, CDATA or text too, where
/// the repair would leave it: a `true` there only costs the repair): a
/// misplaced declaration, `<>`, `--` (any comment, whose end is one, so
/// the comments' checks are the repair's own), an `=` not followed by a
/// quote, and a `/` followed by a blank or another `/` (an empty-element
/// end written `/ >` or `//>` starts so).
pub(crate) fn may_repair(text: &str) -> bool {
    if misplaced_declaration(text).is_some() || text.contains("<>") || text.contains("--") {
        return true;
    }
    let b = text.as_bytes();
    // An `=` or `/` at `p` that a repair may start at.
    let suspect = |p: usize| match b[p] {
        b'=' => !matches!(b.get(p + 1), Some(b'"' | b'\'')),
        b'/' => b
            .get(p + 1)
            .is_some_and(|&n| n == b'/' || n.is_ascii_whitespace()),
        _ => false,
    };
    // Eight bytes at a time: a word's bytes equal to `=` or `/` are found
    // by the zero-byte trick (which may also flag a byte next to one, so
    // `suspect` looks at the byte itself), and only those are looked at.
    const ONES: u64 = u64::from_le_bytes([1; 8]);
    const HIGH: u64 = ONES << 7;
    let zeros = |v: u64| v.wrapping_sub(ONES) & !v & HIGH;
    let words = b.chunks_exact(8);
    let tail = b.len() - words.remainder().len();
    for (k, w) in words.enumerate() {
        let w = u64::from_le_bytes(w.try_into().expect("eight bytes"));
        let mut hits = zeros(w ^ (ONES * u64::from(b'='))) | zeros(w ^ (ONES * u64::from(b'/')));
        while hits != 0 {
            if suspect(k * 8 + hits.trailing_zeros() as usize / 8) {
                return true;
            }
            hits &= hits - 1;
        }
    }
    (tail..b.len()).any(suspect)
}

/// A `<?xml …?>` declaration that does not open the file, as tinyxml2
/// (which the 2021 engine used) reads it but XML forbids.
#[derive(Debug, PartialEq, Eq)]
enum Misplaced {
    /// Only whitespace (and byte-order marks) before it, up to `decl`: they
    /// are dropped, so the declaration is read and checked as the first
    /// thing in the file.
    AfterBlanks { decl: usize },
    /// Comments or processing instructions before it: those stay, and the
    /// declaration (the range, to its `?>`) is blanked out.
    AfterMarkup {
        decl: Range<usize>,
        what: &'static str,
    },
}

/// Whether `text` starts with an XML declaration (`<?xml` and a space or
/// the `?>`), not a processing instruction such as `<?xml-stylesheet`.
fn is_declaration(text: &str) -> bool {
    text.strip_prefix("<?xml")
        .and_then(|r| r.chars().next())
        .is_some_and(|c| c.is_ascii_whitespace() || c == '?')
}

/// Finds a declaration that comes after whitespace, comments or processing
/// instructions, and nothing else.
fn misplaced_declaration(text: &str) -> Option<Misplaced> {
    let blank = |c: char| c.is_whitespace() || c == '\u{feff}';
    let mut i = 0;
    let mut what = None;
    loop {
        i += text[i..].len() - text[i..].trim_start_matches(blank).len();
        let rest = &text[i..];
        if rest.starts_with("<!--") {
            i += rest.find("-->")? + 3;
            what = what.or(Some("a comment"));
        } else if rest.starts_with("<?") && !is_declaration(rest) {
            i += rest.find("?>")? + 2;
            what = what.or(Some("a processing instruction"));
        } else {
            break;
        }
    }
    if i == 0 || !is_declaration(&text[i..]) {
        return None;
    }
    Some(match what {
        None => Misplaced::AfterBlanks { decl: i },
        Some(what) => Misplaced::AfterMarkup {
            decl: i..i + text[i..].find("?>")? + 2,
            what,
        },
    })
}

/// How to name the whitespace before a declaration: its blank lines, or
/// what else it is.
fn blank_words(blank: &str) -> String {
    let lines = blank.matches('\n').count();
    let bom = blank.contains('\u{feff}');
    let what = match lines {
        0 => "whitespace".to_string(),
        1 => "1 blank line".to_string(),
        n => format!("{n} blank lines"),
    };
    if bom {
        format!("{what} and a byte-order mark")
    } else {
        what
    }
}

/// `text` with every character but line breaks turned into a space, so
/// its lines and columns are kept.
fn blanked(text: &str) -> String {
    text.chars()
        .map(|c| if c == '\n' || c == '\r' { c } else { ' ' })
        .collect()
}

/// Copies the comment starting at offset `at` (with `<!--`) into `out`,
/// repairing its body, and returns its length. An unclosed comment is
/// copied as it is, for roxmltree to report.
fn comment(src: &SourceText, at: usize, out: &mut String, warnings: &mut Vec<Warning>) -> usize {
    let rest = &src.text[at..];
    let Some(body_len) = rest[4..].find("-->") else {
        out.push_str(rest);
        return rest.len();
    };
    let body = &rest[4..4 + body_len];
    let fixed = comment_body(body);
    if fixed != body {
        warnings.push(Warning {
            span: src.span_at(at),
            message:
                "`--` inside a comment is not allowed in XML (the course's parser accepts it); \
                      the extra dashes are read as spaces"
                    .into(),
        });
    }
    out.push_str("<!--");
    out.push_str(&fixed);
    out.push_str("-->");
    4 + body_len + 3
}

/// Copies the start tag at offset `at` into `out` and returns its length
/// in the original text. Two slips are mended, each with a warning:
/// - an unquoted attribute value (`angle=-90`, `file=sphere.3d`) is put in
///   quotes ([`tag_scan`] says where values end), which changes the
///   length, so the change goes into `map`;
/// - an empty-element end written `/ >` or `//>` is read as `/>` (the
///   intent is plain) by moving the slash next to the `>`.
///
/// Quoted values are skipped, so a `/` inside one is never touched; an
/// unclosed tag is copied up to the next `<`, for roxmltree to report.
fn start_tag(
    src: &SourceText,
    at: usize,
    out: &mut String,
    map: &mut OffsetMap,
    warnings: &mut Vec<Warning>,
) -> usize {
    let scan = tag_scan(&src.text, at);
    let tag = &src.text[at..scan.end];
    if !scan.closed {
        out.push_str(tag);
        return tag.len();
    }
    let body = tag.trim_end_matches(|c: char| c.is_ascii_whitespace());
    let spaced = body.len() < tag.len() && body.ends_with('/');
    let doubled = body.ends_with("//");
    let slash = if doubled {
        body.len() - 2
    } else {
        body.len() - 1
    };
    let mend_slash = spaced || doubled;
    let copy_to = if mend_slash { slash } else { tag.len() };
    let mut from = 0;
    for value in &scan.unquoted {
        let (start, end) = (value.start - at, value.end - at);
        let written = &tag[start..end];
        let quote = if written.contains('"') { '\'' } else { '"' };
        let name = &src.text[value.name.clone()];
        warnings.push(Warning {
            span: src.span_at(value.start),
            message: format!(
                "unquoted value of `{name}` read as {name}={quote}{written}{quote} \
                 (XML needs quotes around attribute values)"
            ),
        });
        out.push_str(&tag[from..start]);
        let q = quote.to_string();
        map.replace(out, value.start..value.start, &q);
        out.push_str(written);
        map.replace(out, value.end..value.end, &q);
        from = end;
    }
    out.push_str(&tag[from..copy_to]);
    if mend_slash {
        warnings.push(Warning {
            span: src.span_at(at + slash),
            message: format!(
                "`{}>` read as `/>` (an empty element ends with `/>`)",
                &tag[slash..]
            ),
        });
        out.push_str(&" ".repeat(tag.len() - slash - 1));
        out.push('/');
    }
    out.push('>');
    tag.len() + 1
}

/// What [`tag_scan`] found in a start tag.
struct TagScan {
    /// Offset of the `>` that ends the tag, or of the `<` or end of text
    /// where it stops unclosed.
    end: usize,
    closed: bool,
    /// The unquoted attribute values that can be quoted.
    unquoted: Vec<Unquoted>,
}

/// An unquoted value: its range in the text, and its name's.
struct Unquoted {
    start: usize,
    end: usize,
    name: Range<usize>,
}

/// Scans the start tag at `at` (its `<`): the tag name, then attributes.
/// A value in quotes runs to the matching quote (even across `>`); an
/// unquoted one ends at whitespace, `>`, `<`, or a `/` from which only
/// slashes and spaces lead to the `>` (so `x=1/>`, `x=1//>` and `x=1 />`
/// all give `1`, and `file=a/b.3d` keeps its slash). An unquoted value
/// holding both kinds of quote is left for roxmltree to report.
fn tag_scan(text: &str, at: usize) -> TagScan {
    let bytes = text.as_bytes();
    let ws = |b: u8| b.is_ascii_whitespace();
    let ends_empty_element = |mut k: usize| {
        while k < bytes.len() && (bytes[k] == b'/' || ws(bytes[k])) {
            k += 1;
        }
        bytes.get(k) == Some(&b'>')
    };
    let skip_quoted = |j: usize| {
        let q = bytes[j];
        bytes[j + 1..]
            .iter()
            .position(|&b| b == q)
            .map_or(bytes.len(), |k| j + 1 + k + 1)
    };
    let mut unquoted = Vec::new();
    let mut j = at + 1;
    let mut name: Option<Range<usize>> = None;
    while j < bytes.len() {
        match bytes[j] {
            b'>' => {
                return TagScan {
                    end: j,
                    closed: true,
                    unquoted,
                };
            }
            b'<' => break,
            b'"' | b'\'' => {
                j = skip_quoted(j);
                name = None;
            }
            b'=' => {
                j += 1;
                while j < bytes.len() && ws(bytes[j]) {
                    j += 1;
                }
                let start = j;
                match bytes.get(j) {
                    Some(b'"' | b'\'') => j = skip_quoted(j),
                    Some(_) => {
                        while j < bytes.len()
                            && !ws(bytes[j])
                            && bytes[j] != b'>'
                            && bytes[j] != b'<'
                            && !(bytes[j] == b'/' && ends_empty_element(j))
                        {
                            j += 1;
                        }
                        let value = &text[start..j];
                        let both = value.contains('"') && value.contains('\'');
                        if let Some(name) = name.take().filter(|_| j > start && !both) {
                            unquoted.push(Unquoted {
                                start,
                                end: j,
                                name,
                            });
                        }
                    }
                    None => {}
                }
                name = None;
            }
            b if ws(b) || b == b'/' => j += 1,
            _ => {
                // A name: the tag's own (no `=` follows) or an attribute's.
                let start = j;
                while j < bytes.len() && !ws(bytes[j]) && !b"=/<>\"'".contains(&bytes[j]) {
                    j += 1;
                }
                let mut k = j;
                while k < bytes.len() && ws(bytes[k]) {
                    k += 1;
                }
                if start > at + 1 && bytes.get(k) == Some(&b'=') {
                    name = Some(start..j);
                    j = k;
                } else {
                    name = None;
                }
            }
        }
    }
    TagScan {
        end: j.min(bytes.len()),
        closed: false,
        unquoted,
    }
}

/// A comment's body with every dash XML forbids there turned into a space:
/// those in a run of two or more, and a last one (which would make `--->`).
/// A single dash elsewhere (`-90`, `a-b`) is kept.
fn comment_body(body: &str) -> String {
    let mut out = String::with_capacity(body.len());
    let mut rest = body;
    while let Some(i) = rest.find('-') {
        out.push_str(&rest[..i]);
        let run = rest[i..].bytes().take_while(|&c| c == b'-').count();
        let at_end = i + run == rest.len();
        let dash = if run >= 2 || at_end { " " } else { "-" };
        out.push_str(&dash.repeat(run));
        rest = &rest[i + run..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
#[path = "repair_tests.rs"]
mod tests;

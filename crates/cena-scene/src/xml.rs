//! Reading a scene file's text into an XML tree, forgiving the slips real
//! files contain, and mapping byte offsets to `line:col`.
//!
//! Most repairs ([`crate::repair`], [`crate::after_root`]) keep the text's
//! length, so an offset roxmltree reports is an offset into what the user
//! wrote. The few that cannot (quotes added around an unquoted value, blank
//! lines dropped before `<?xml`) are recorded in the source's
//! [`OffsetMap`], through which every offset into the parsed text is turned
//! back into the user's line and column.

use std::cell::{Cell, RefCell};
use std::ops::Range;
use std::path::{Path, PathBuf};

use crate::error::SceneError;
use crate::model::{SourcePath, Span, Warning};

/// The most XML nodes one file may hold; a guard against pathological input
/// rather than a limit any real scene meets (a million-instance benchmark
/// scene holds about ten million nodes).
pub(crate) const NODES_LIMIT: u32 = 50_000_000;

/// A scene file's text with a line index for turning offsets into spans.
pub(crate) struct SourceText {
    pub path: PathBuf,
    /// `path`, shared by every span into this text.
    file: SourcePath,
    pub text: String,
    line_starts: Vec<usize>,
    /// Every character is one byte, so a column is a count of bytes.
    ascii: bool,
    /// The last column computed, as (byte offset, 1-based column). Spans are
    /// asked for in document order, so counting on from the last one keeps a
    /// scene written on one long line linear rather than quadratic.
    last_col: Cell<(usize, usize)>,
    /// The 1-based line of the last span, where the next one most often is
    /// (or on the line after), so most spans need no search of the lines.
    last_line: Cell<usize>,
    /// How the text that is parsed (the repaired text) differs in length
    /// from `text`; empty until a repair changes a length.
    offsets: RefCell<OffsetMap>,
}

/// One place where the repaired text differs in length from the original:
/// `repaired` (possibly empty: a deletion) stands for `original` (possibly
/// empty: an insertion).
#[derive(Debug, Clone, PartialEq, Eq)]
struct Edit {
    repaired: Range<usize>,
    original: Range<usize>,
}

/// The edits that changed the text's length, in order, for turning an
/// offset into the repaired text back into an offset into what the user
/// wrote. Length-keeping repairs need no entry.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub(crate) struct OffsetMap {
    edits: Vec<Edit>,
}

impl OffsetMap {
    /// Appends `with` to `out` in place of the original text `original`
    /// (which the caller skips), recording the change of length. Edits
    /// must come in the order of the text.
    pub fn replace(&mut self, out: &mut String, original: Range<usize>, with: &str) {
        let start = out.len();
        out.push_str(with);
        if with.len() != original.len() {
            self.edits.push(Edit {
                repaired: start..out.len(),
                original,
            });
        }
    }

    pub fn is_empty(&self) -> bool {
        self.edits.is_empty()
    }

    /// The original offset of repaired offset `pos`. Inserted text maps to
    /// where it was inserted (a quote added before a value, to the value);
    /// past an edit, offsets move by what the edit changed.
    pub fn to_original(&self, pos: usize) -> usize {
        let n = self.edits.partition_point(|e| e.repaired.start <= pos);
        let Some(e) = n.checked_sub(1).map(|i| &self.edits[i]) else {
            return pos;
        };
        if pos < e.repaired.end {
            e.original.start
        } else {
            pos - e.repaired.end + e.original.end
        }
    }
}

impl SourceText {
    /// Decodes `bytes` ([`crate::encoding::decode`]), with a warning when
    /// the encoding was guessed or is unusual for a scene file. A UTF-8
    /// file's bytes become its text in place, so a big file is not held
    /// twice while it is decoded.
    pub fn decode(path: &Path, bytes: Vec<u8>, warnings: &mut Vec<Warning>) -> SourceText {
        let bytes = match crate::encoding::decode_utf8(bytes) {
            Ok(text) => return SourceText::new(path, text),
            Err(bytes) => bytes,
        };
        let decoded = crate::encoding::decode(&bytes);
        if let Some(note) = decoded.note {
            // Where an editor showing the file as UTF-8 puts the offending byte.
            let shown = SourceText::new(path, String::from_utf8_lossy(&bytes).into_owned());
            warnings.push(Warning {
                span: shown.span_at(note.at),
                message: note.message,
            });
        }
        SourceText::new(path, decoded.text)
    }

    /// Wraps text that is already a string (for [`crate::load_str`]).
    pub fn new(path: &Path, text: String) -> SourceText {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        SourceText {
            path: path.to_path_buf(),
            file: path.into(),
            ascii: text.is_ascii(),
            text,
            line_starts,
            last_col: Cell::new((0, 1)),
            last_line: Cell::new(1),
            offsets: RefCell::new(OffsetMap::default()),
        }
    }

    /// Records how the repaired text's offsets map to this text's: from now
    /// on [`SourceText::span_at`] takes offsets into the repaired text.
    pub fn set_offsets(&self, map: OffsetMap) {
        *self.offsets.borrow_mut() = map;
    }

    /// The span of byte offset `pos` into the text as parsed (the repaired
    /// text, see [`SourceText::set_offsets`]; before a repair, this text):
    /// 1-based line, and 1-based column in characters of what the user
    /// wrote (a tab counts as one, as editors report it).
    pub fn span_at(&self, pos: usize) -> Span {
        let pos = self.offsets.borrow().to_original(pos);
        let pos = pos.min(self.text.len());
        // The line `l` holds `pos` when it starts at or before it and the
        // next does not: what the search finds, checked directly.
        let holds = |l: usize| {
            self.line_starts[l - 1] <= pos && self.line_starts.get(l).is_none_or(|&s| s > pos)
        };
        let last = self.last_line.get();
        let line = if holds(last) {
            last
        } else if last < self.line_starts.len() && holds(last + 1) {
            last + 1
        } else {
            self.line_starts.partition_point(|&s| s <= pos).max(1)
        };
        self.last_line.set(line);
        let start = self.line_starts[line - 1];
        let (last_pos, last_col) = self.last_col.get();
        let (from, base) = if last_pos >= start && last_pos <= pos {
            (last_pos, last_col)
        } else {
            (start, 1)
        };
        let col = if self.ascii {
            pos - from
        } else {
            self.text
                .get(from..pos)
                .map_or(pos - from, |s| s.chars().count())
        } + base;
        self.last_col.set((pos, col));
        Span {
            file: self.file.clone(),
            line: line as u32,
            col: col as u32,
        }
    }

    /// The span of a roxmltree position in `parsed` (line and column there,
    /// which are the user's unless a repair changed a length).
    fn span_of_pos(&self, parsed: &str, pos: roxmltree::TextPos) -> Span {
        if self.offsets.borrow().is_empty() {
            return Span {
                file: self.file.clone(),
                line: pos.row,
                col: pos.col,
            };
        }
        self.span_at(offset_of_pos(parsed, pos))
    }
}

/// The byte offset of a 1-based line and column (in characters) in `text`.
pub(crate) fn offset_of_pos(text: &str, pos: roxmltree::TextPos) -> usize {
    let mut start = 0;
    for _ in 1..pos.row {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    let line = &text[start..];
    let col = (pos.col as usize).saturating_sub(1);
    start + line.char_indices().nth(col).map_or(line.len(), |(i, _)| i)
}

/// Parses repaired text; an error names the line and column roxmltree found.
pub(crate) fn parse<'i>(
    src: &SourceText,
    repaired: &'i str,
) -> Result<roxmltree::Document<'i>, SceneError> {
    roxmltree::Document::parse_with_options(repaired, options()).map_err(|e| SceneError::Xml {
        span: src.span_of_pos(repaired, e.pos()),
        message: xml_message(&e),
    })
}

/// How every scene text is parsed.
pub(crate) fn options<'i>() -> roxmltree::ParsingOptions<'i> {
    roxmltree::ParsingOptions {
        allow_dtd: true,
        nodes_limit: NODES_LIMIT,
        ..Default::default()
    }
}

/// The error of parsing `part`, a piece of the parsed text starting at
/// byte `base`, named at its place in the whole text.
pub(crate) fn part_error(
    src: &SourceText,
    part: &str,
    base: usize,
    e: &roxmltree::Error,
) -> SceneError {
    SceneError::Xml {
        span: src.span_at(base + offset_of_pos(part, e.pos())),
        message: xml_message(e),
    }
}

/// Parses repaired text, forgiving what follows the root element
/// ([`crate::after_root`]): when the text does not parse and the blanked
/// text would, the blanked text is kept in `spare` and parsed instead, with
/// its warnings added to `warnings`.
pub(crate) fn parse_forgiving<'i>(
    src: &SourceText,
    repaired: &'i str,
    spare: &'i mut String,
    warnings: &mut Vec<Warning>,
) -> Result<roxmltree::Document<'i>, SceneError> {
    let first = match parse(src, repaired) {
        Ok(doc) => return Ok(doc),
        Err(e) => e,
    };
    let Some((blanked, mut w)) = crate::after_root::blank_after_root(src, repaired)? else {
        return Err(first);
    };
    *spare = blanked;
    let spare: &'i String = spare;
    let doc = parse(src, spare)?;
    warnings.append(&mut w);
    Ok(doc)
}

/// roxmltree's message without its trailing "at line:col", which our span
/// already gives, plus what the user probably has to do.
fn xml_message(e: &roxmltree::Error) -> String {
    let text = e.to_string().replace(&format!(" at {}", e.pos()), "");
    match e {
        roxmltree::Error::UnexpectedCloseTag(..) => {
            format!("{text} (expected the closing tag of the element opened before it)")
        }
        roxmltree::Error::UnexpectedEndOfStream => {
            format!("{text} (expected every element to be closed before the file ends)")
        }
        roxmltree::Error::InvalidChar(..) | roxmltree::Error::InvalidAttributeValue(..) => {
            format!("{text} (expected name=\"value\" with the value in quotes)")
        }
        _ => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn span_counts_lines_and_characters() {
        let s = SourceText::new(Path::new("a.xml"), "ab\r\n\tcé d".into());
        let sp = s.span_at(s.text.find('d').unwrap());
        assert_eq!((sp.line, sp.col), (2, 5), "{sp}");
        assert_eq!((s.span_at(0).line, s.span_at(0).col), (1, 1));
    }

    #[test]
    fn columns_do_not_depend_on_the_order_spans_are_asked_for() {
        let text = "<a>é<b/>\t<c/>é<d/></a>\n<e/>é<f/>".to_string();
        let offsets: Vec<usize> = text.match_indices('<').map(|(i, _)| i).collect();
        let fresh = |pos| {
            let s = SourceText::new(Path::new("a.xml"), text.clone());
            let sp = s.span_at(pos);
            (sp.line, sp.col)
        };
        let shared = SourceText::new(Path::new("a.xml"), text.clone());
        let mut order = offsets.clone();
        order.extend(offsets.iter().rev());
        order.extend([offsets[3], offsets[1], offsets[6], offsets[2]]);
        for pos in order {
            let sp = shared.span_at(pos);
            assert_eq!((sp.line, sp.col), fresh(pos), "offset {pos}");
        }
    }

    #[test]
    fn latin1_is_decoded_with_a_warning() {
        let mut w = Vec::new();
        let s = SourceText::decode(
            Path::new("a.xml"),
            b"<a>\n<!-- \xe9 -->\n</a>".to_vec(),
            &mut w,
        );
        assert!(s.text.contains('é'));
        assert_eq!(w.len(), 1);
        assert_eq!(w[0].span.line, 2);
    }

    #[test]
    fn malformed_xml_names_the_line() {
        let s = SourceText::new(Path::new("a.xml"), "<a>\n<b>\n</a>".into());
        let e = parse(&s, &s.text).unwrap_err();
        assert!(e.to_string().starts_with("a.xml:3:"), "{e}");
    }
}

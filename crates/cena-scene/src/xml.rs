//! Reading a scene file's text into an XML tree, forgiving the slips real
//! files contain, and mapping byte offsets to `line:col`.
//!
//! Repairs ([`crate::repair`], [`crate::after_root`]) keep the text's length,
//! so every offset roxmltree reports is an offset into what the user wrote.

use std::cell::Cell;
use std::path::{Path, PathBuf};

use crate::error::SceneError;
use crate::model::{Span, Warning};

/// The most XML nodes one file may hold; a guard against pathological input
/// rather than a limit any real scene meets (a million-instance benchmark
/// scene holds about ten million nodes).
const NODES_LIMIT: u32 = 50_000_000;

/// A scene file's text with a line index for turning offsets into spans.
pub(crate) struct SourceText {
    pub path: PathBuf,
    pub text: String,
    line_starts: Vec<usize>,
    /// The last column computed, as (byte offset, 1-based column). Spans are
    /// asked for in document order, so counting on from the last one keeps a
    /// scene written on one long line linear rather than quadratic.
    last_col: Cell<(usize, usize)>,
}

impl SourceText {
    /// Decodes `bytes` ([`crate::encoding::decode`]), with a warning when
    /// the encoding was guessed or is unusual for a scene file.
    pub fn decode(path: &Path, bytes: &[u8], warnings: &mut Vec<Warning>) -> SourceText {
        let decoded = crate::encoding::decode(bytes);
        if let Some(note) = decoded.note {
            // Where an editor showing the file as UTF-8 puts the offending byte.
            let shown = SourceText::new(path, String::from_utf8_lossy(bytes).into_owned());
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
            text,
            line_starts,
            last_col: Cell::new((0, 1)),
        }
    }

    /// The span of byte offset `pos`: 1-based line, and 1-based column in
    /// characters (a tab counts as one, as editors report it).
    pub fn span_at(&self, pos: usize) -> Span {
        let pos = pos.min(self.text.len());
        let line = self.line_starts.partition_point(|&s| s <= pos).max(1);
        let start = self.line_starts[line - 1];
        let (last_pos, last_col) = self.last_col.get();
        let (from, base) = if last_pos >= start && last_pos <= pos {
            (last_pos, last_col)
        } else {
            (start, 1)
        };
        let col = self
            .text
            .get(from..pos)
            .map_or(pos - from, |s| s.chars().count())
            + base;
        self.last_col.set((pos, col));
        Span {
            file: self.path.clone(),
            line: line as u32,
            col: col as u32,
        }
    }

    /// The span of a roxmltree position (already line/column based).
    fn span_of_pos(&self, pos: roxmltree::TextPos) -> Span {
        Span {
            file: self.path.clone(),
            line: pos.row,
            col: pos.col,
        }
    }
}

/// Parses repaired text; an error names the line and column roxmltree found.
pub(crate) fn parse<'i>(
    src: &SourceText,
    repaired: &'i str,
) -> Result<roxmltree::Document<'i>, SceneError> {
    let opts = roxmltree::ParsingOptions {
        allow_dtd: true,
        nodes_limit: NODES_LIMIT,
        ..Default::default()
    };
    roxmltree::Document::parse_with_options(repaired, opts).map_err(|e| SceneError::Xml {
        span: src.span_of_pos(e.pos()),
        message: xml_message(&e),
    })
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
        let s = SourceText::decode(Path::new("a.xml"), b"<a>\n<!-- \xe9 -->\n</a>", &mut w);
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

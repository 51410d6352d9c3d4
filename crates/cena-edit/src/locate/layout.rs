//! Following a file's layout: its line end and indentation, the whole
//! lines an element stands on, and inserting a child on its own line or
//! inline as its siblings are. Separate because inserts, deletes and
//! duplicates all splice whole lines the same way.

use std::ops::Range;

use roxmltree::Node;

use super::attrs::{qname_len, start_tag};
use super::find::elements;
use super::parse::Parsed;

/// The file's line end: CRLF when it has one.
fn newline(text: &str) -> &'static str {
    if text.contains("\r\n") { "\r\n" } else { "\n" }
}

/// The whitespace before `pos` on its line, if only whitespace precedes it.
fn indent_of(text: &str, pos: usize) -> Option<&str> {
    let start = text[..pos].rfind('\n').map_or(0, |i| i + 1);
    let ws = &text[start..pos];
    ws.chars().all(|c| c == ' ' || c == '\t').then_some(ws)
}

/// One level of the file's indentation: the root's first child's, else two
/// spaces.
fn indent_unit(p: &Parsed) -> String {
    let text = &p.file.text;
    for c in p.xml.descendants().filter(Node::is_element) {
        let Some(parent) = c.parent_element() else {
            continue;
        };
        let (Some(ci), Some(pi)) = (
            indent_of(text, c.range().start),
            indent_of(text, parent.range().start),
        ) else {
            continue;
        };
        if ci.len() > pi.len() && ci.starts_with(pi) {
            return ci[pi.len()..].to_string();
        }
    }
    "  ".to_string()
}

/// `range` widened to its whole lines when the element stands alone on
/// them (only whitespace before it and after it on its lines).
pub(super) fn own_lines(p: &Parsed, range: Range<usize>) -> Range<usize> {
    let text = &p.file.text;
    let Some(ws) = indent_of(text, range.start) else {
        return range;
    };
    let after = &text[range.end..];
    let line_end = after.find('\n').map_or(text.len(), |i| range.end + i + 1);
    if !text[range.end..line_end].trim().is_empty() {
        return range;
    }
    range.start - ws.len()..line_end
}

/// Inserts `markup` as element child `index` of `parent` (at the end when
/// past the last), following the file's indentation: on its own line when
/// the parent's children are, inline when they are inline.
pub(super) fn insert_child(
    p: &Parsed,
    parent: Node,
    index: usize,
    markup: &str,
) -> (Range<usize>, String) {
    let text = &p.file.text;
    let nl = newline(text);
    let kids: Vec<Node> = elements(parent).collect();
    let parent_indent = indent_of(text, parent.range().start).unwrap_or("");
    let unit = indent_unit(p);
    if let Some(&before) = kids.get(index) {
        let at = before.range().start;
        return match indent_of(text, at) {
            Some(ws) => (at - ws.len()..at - ws.len(), format!("{ws}{markup}{nl}")),
            None => (at..at, markup.to_string()),
        };
    }
    if let Some(&last) = kids.last() {
        let at = last.range().end;
        return match indent_of(text, last.range().start) {
            Some(ws) => (at..at, format!("{nl}{ws}{markup}")),
            None => (at..at, markup.to_string()),
        };
    }
    // No element children: inside the parent, one level in.
    let tag = start_tag(p, parent);
    let self_closing = text[..tag.end].ends_with("/>");
    let inline = indent_of(text, parent.range().start).is_none();
    if self_closing {
        let slash = text[..tag.end - 2].trim_end().len();
        let name = &text[parent.range().start + 1..parent.range().start + 1 + qname_len(p, parent)];
        let body = if inline {
            format!(">{markup}</{name}>")
        } else {
            format!(">{nl}{parent_indent}{unit}{markup}{nl}{parent_indent}</{name}>")
        };
        return (slash..tag.end, body);
    }
    // The end tag may carry spaces (`</group >`): find its `</`.
    let end_tag = text[tag.end..parent.range().end]
        .rfind("</")
        .map_or(parent.range().end, |i| tag.end + i);
    let inner = tag.end..end_tag;
    let inner_text = &text[inner.clone()];
    if inline {
        return (inner.end..inner.end, markup.to_string());
    }
    if inner_text.trim().is_empty() && !inner_text.contains('\n') {
        return (
            inner.clone(),
            format!("{nl}{parent_indent}{unit}{markup}{nl}{parent_indent}"),
        );
    }
    // Text or comments only, over lines: after the start tag's line.
    let at = tag.end;
    (at..at, format!("{nl}{parent_indent}{unit}{markup}"))
}

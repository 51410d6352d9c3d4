//! Splicing attributes: escaping a value, finding an element's start tag,
//! and rewriting only the values that change (quote style and spacing
//! kept). Separate because both attribute edits and transform edits
//! build on it.

use std::ops::Range;

use roxmltree::Node;

use super::parse::Parsed;

/// Escapes a value for an attribute quoted with `quote`.
pub(crate) fn escape(value: &str, quote: char) -> String {
    let mut out = String::with_capacity(value.len());
    for c in value.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '"' if quote == '"' => out.push_str("&quot;"),
            '\'' if quote == '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// The start tag of `n`: from its `<` to the `>` that closes it.
pub(super) fn start_tag(p: &Parsed, n: Node) -> Range<usize> {
    let start = n.range().start;
    let end = match n.attributes().next_back() {
        Some(a) => a.range().end,
        None => start + 1 + qname_len(p, n),
    };
    let rest = &p.file.text[end..n.range().end];
    start..end + rest.find('>').map_or(rest.len(), |i| i + 1)
}

pub(super) fn qname_len(p: &Parsed, n: Node) -> usize {
    let rest = &p.file.text[n.range().start + 1..];
    rest.find(|c: char| c.is_whitespace() || c == '/' || c == '>')
        .unwrap_or(rest.len())
}

/// Sets the attributes `values` of `n`: one splice over its start tag
/// changing only those values (new ones after the last attribute).
pub(super) fn set_attrs(p: &Parsed, n: Node, values: &[(&str, String)]) -> (Range<usize>, String) {
    let text = &p.file.text;
    let tag = start_tag(p, n);
    let attrs: Vec<_> = n.attributes().collect();
    let quote = attrs
        .last()
        .and_then(|a| text[..a.range_value().start].chars().last())
        .filter(|c| *c == '\'' || *c == '"')
        .unwrap_or('"');
    let spacing = match attrs.as_slice() {
        [.., a, b] => text[a.range().end..b.range().start].to_string(),
        [a] => text[tag.start + 1 + qname_len(p, n)..a.range().start].to_string(),
        [] => " ".to_string(),
    };
    let spacing = if spacing.chars().all(char::is_whitespace) && !spacing.is_empty() {
        spacing
    } else {
        " ".to_string()
    };
    // Replacements inside the tag, in order of position.
    let mut changes: Vec<(Range<usize>, String)> = Vec::new();
    let mut appended = String::new();
    for (name, value) in values {
        match attrs
            .iter()
            .find(|a| a.name() == *name && a.namespace().is_none())
        {
            Some(a) => {
                let q = text[..a.range_value().start]
                    .chars()
                    .last()
                    .filter(|c| *c == '\'' || *c == '"')
                    .unwrap_or('"');
                changes.push((a.range_value(), escape(value, q)));
            }
            None => {
                appended.push_str(&spacing);
                appended.push_str(&format!("{name}={quote}{}{quote}", escape(value, quote)));
            }
        }
    }
    let append_at = attrs
        .last()
        .map_or(tag.start + 1 + qname_len(p, n), |a| a.range().end);
    changes.push((append_at..append_at, appended));
    changes.sort_by_key(|c| c.0.start);
    let mut out = String::new();
    let mut from = tag.start;
    for (r, with) in changes {
        out.push_str(&text[from..r.start]);
        out.push_str(&with);
        from = r.end;
    }
    out.push_str(&text[from..tag.end]);
    (tag, out)
}

//! What comes after the root element's end. XML allows only comments,
//! processing instructions and whitespace there, but real files have a
//! stray `>` (`</world>>`), a leftover closing tag or a line of notes; the
//! course's parser ignores them, so we do too, with a warning.
//!
//! A second *start* tag is different: it is a second root element, whose
//! contents the user presumably wants drawn, so it stays an error rather
//! than being dropped. Only a file roxmltree rejects is looked at, so a
//! well-formed file is never changed.

use std::ops::Range;

use crate::error::SceneError;
use crate::model::Warning;
use crate::xml::SourceText;

/// The root element as the scan found it.
struct Root<'t> {
    name: &'t str,
    /// Offset of its closing tag (or of the root itself when it is `<x/>`).
    close: usize,
    /// Offset just past its end.
    end: usize,
}

/// For a `text` that failed to parse: the text with whatever follows the
/// root element blanked out (length and line breaks kept) and a warning
/// per piece, or `None` when nothing after the root could be the cause.
/// A second root element is an error at its start tag.
pub(crate) fn blank_after_root(
    src: &SourceText,
    text: &str,
) -> Result<Option<(String, Vec<Warning>)>, SceneError> {
    let Some(root) = root_end(text) else {
        return Ok(None);
    };
    let pieces = junk_after(src, text, &root)?;
    if pieces.is_empty() {
        return Ok(None);
    }
    let mut bytes = text.as_bytes().to_vec();
    let mut warnings = Vec::new();
    for range in pieces {
        warnings.push(Warning {
            span: src.span_at(range.start),
            message: junk_message(&text[range.clone()], &root),
        });
        for b in &mut bytes[range] {
            if *b != b'\n' && *b != b'\r' {
                *b = b' ';
            }
        }
    }
    // Whole characters were blanked, so this is still UTF-8 (and the lossy
    // conversion never replaces anything).
    Ok(Some((
        String::from_utf8_lossy(&bytes).into_owned(),
        warnings,
    )))
}

/// What to say about one ignored piece.
fn junk_message(piece: &str, root: &Root) -> String {
    let shown: String = piece.trim().chars().take(30).collect();
    let kind = if shown.starts_with("</") {
        "stray closing tag"
    } else {
        "stray text"
    };
    format!(
        "{kind} `{shown}` after the end of <{}> ignored (expected nothing but comments after the root element)",
        root.name
    )
}

/// The ranges after the root that XML does not allow there: text and
/// closing tags. Comments and processing instructions are fine.
fn junk_after(src: &SourceText, text: &str, root: &Root) -> Result<Vec<Range<usize>>, SceneError> {
    let mut pieces = Vec::new();
    let mut i = root.end;
    while i < text.len() {
        let rest = &text[i..];
        let spaces = rest.len() - rest.trim_start().len();
        if spaces > 0 {
            i += spaces;
            continue;
        }
        let allowed = if let Some(body) = rest.strip_prefix("<!--") {
            body.find("-->").map(|e| e + 7)
        } else if rest.starts_with("<?") {
            rest.find("?>").map(|e| e + 2)
        } else {
            None
        };
        if let Some(n) = allowed {
            i += n;
            continue;
        }
        let len = if rest.starts_with("</") {
            rest.find('>').map_or(rest.len(), |e| e + 1)
        } else if rest.starts_with('<') && !tag_name(&rest[1..]).is_empty() {
            return Err(second_root(src, i, tag_name(&rest[1..]), root));
        } else {
            // Text, one line at a time, so each warning shows one line.
            let first = rest.chars().next().map_or(1, char::len_utf8);
            rest[first..]
                .find(['<', '\n'])
                .map_or(rest.len(), |e| e + first)
        };
        pieces.push(i..i + len);
        i += len;
    }
    Ok(pieces)
}

fn second_root(src: &SourceText, at: usize, name: &str, root: &Root) -> SceneError {
    let ended = src.span_at(root.close);
    SceneError::Xml {
        span: src.span_at(at),
        message: format!(
            "a second root element <{name}> after <{}> ended at {}:{} (expected one root element \
             per file: move its contents into the first, or into a file of its own read with <input>)",
            root.name, ended.line, ended.col
        ),
    }
}

/// The element name at the start of `s` (up to a space, `/` or `>`).
fn tag_name(s: &str) -> &str {
    let end = s
        .find(|c: char| c.is_whitespace() || c == '/' || c == '>' || c == '<')
        .unwrap_or(s.len());
    &s[..end]
}

/// Finds the root element's end by following start and end tags. `None`
/// when the text is not well-formed up to there (a mismatched or unclosed
/// tag), which roxmltree reports better.
fn root_end(text: &str) -> Option<Root<'_>> {
    let mut open: Vec<&str> = Vec::new();
    let mut i = 0;
    loop {
        i += text[i..].find('<')?;
        let rest = &text[i..];
        if let Some(skip) = special_len(rest) {
            i += skip?;
            continue;
        }
        if let Some(after) = rest.strip_prefix("</") {
            let name = tag_name(after);
            let end = i + 2 + name.len() + after[name.len()..].find('>')? + 1;
            if open.pop()? != name {
                return None;
            }
            if open.is_empty() {
                return Some(Root {
                    name,
                    close: i,
                    end,
                });
            }
            i = end;
            continue;
        }
        let name = tag_name(&rest[1..]);
        if name.is_empty() {
            i += 1;
            continue;
        }
        let len = start_tag_len(rest)?;
        if !rest[..len].ends_with("/>") {
            open.push(name);
        } else if open.is_empty() {
            return Some(Root {
                name,
                close: i,
                end: i + len,
            });
        }
        i += len;
    }
}

/// The length of a comment, CDATA section, processing instruction or
/// DOCTYPE at the start of `s` (`Some(None)` when it never ends), or `None`
/// when `s` starts with none of them.
fn special_len(s: &str) -> Option<Option<usize>> {
    let len = if let Some(body) = s.strip_prefix("<!--") {
        body.find("-->").map(|e| e + 7)
    } else if s.starts_with("<![CDATA[") {
        s.find("]]>").map(|e| e + 3)
    } else if s.starts_with("<?") {
        s.find("?>").map(|e| e + 2)
    } else if s.starts_with("<!") {
        declaration_len(s)
    } else {
        return None;
    };
    Some(len)
}

/// The length of `<!DOCTYPE ... [ ... ]>`, whose internal subset holds
/// `>`s of its own.
fn declaration_len(s: &str) -> Option<usize> {
    let mut depth = 0usize;
    let mut quote = None;
    for (k, c) in s.char_indices().skip(2) {
        match (quote, c) {
            (Some(q), _) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => quote = Some(c),
            (None, '[') => depth += 1,
            (None, ']') => depth = depth.saturating_sub(1),
            (None, '>') if depth == 0 => return Some(k + 1),
            _ => {}
        }
    }
    None
}

/// The length of the start tag at the start of `s`, up to and including
/// its `>` (a `>` inside a quoted attribute value does not end it).
fn start_tag_len(s: &str) -> Option<usize> {
    let mut quote = None;
    for (k, c) in s.char_indices() {
        match (quote, c) {
            (Some(q), _) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => quote = Some(c),
            (None, '>') => return Some(k + 1),
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn blank(text: &str) -> Result<Option<(String, Vec<Warning>)>, SceneError> {
        blank_after_root(&SourceText::new(Path::new("a.xml"), text.into()), text)
    }

    #[test]
    fn root_end_follows_nesting_quotes_and_comments() {
        let text = "<?xml version=\"1.0\"?><!DOCTYPE w [<!ENTITY e \"<b>\">]><!-- <x> -->\
                    <w a=\"1>2\"><b/><c><![CDATA[</w>]]></c></w> tail";
        let root = root_end(text).expect("the root ends");
        assert_eq!(root.name, "w");
        assert_eq!(&text[root.close..root.end], "</w>");
        assert_eq!(&text[root.end..], " tail");
        assert_eq!(root_end("<w/>x").map(|r| r.end), Some(4));
        assert!(root_end("<w><b></w>").is_none(), "mismatched tags");
        assert!(root_end("<w><b>").is_none(), "never closed");
    }

    #[test]
    fn junk_after_the_root_is_blanked_with_a_warning_each() {
        let text = "<world>\n</world>>\ntrailing text é\n<!-- kept -->\n</group>\n";
        let (fixed, w) = blank(text).unwrap().expect("a repair");
        let expected = format!(
            "<world>\n</world> \n{}\n<!-- kept -->\n{}\n",
            " ".repeat("trailing text é".len()),
            " ".repeat("</group>".len())
        );
        assert_eq!(fixed, expected);
        let at: Vec<(u32, u32)> = w.iter().map(|w| (w.span.line, w.span.col)).collect();
        assert_eq!(at, [(2, 9), (3, 1), (5, 1)], "{w:#?}");
        assert!(
            w[0].message
                .contains("stray text `>` after the end of <world>"),
            "{}",
            w[0].message
        );
        assert!(
            w[1].message.contains("`trailing text é`"),
            "{}",
            w[1].message
        );
        assert!(
            w[2].message.contains("stray closing tag `</group>`"),
            "{}",
            w[2].message
        );
    }

    #[test]
    fn a_second_root_element_is_an_error_at_its_start() {
        let e = blank("<world><group/></world>\n<world><group/></world>").unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.starts_with("a.xml:2:1: malformed XML: a second root element <world> after <world> ended at 1:16"),
            "{msg}"
        );
    }

    #[test]
    fn nothing_to_do_when_the_trouble_is_inside_the_root() {
        assert!(blank("<world><group></world>").unwrap().is_none());
        assert!(blank("<world></world>\n<!-- fine -->").unwrap().is_none());
    }
}

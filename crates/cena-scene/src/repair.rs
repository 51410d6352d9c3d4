//! Repairs made to a scene's text before it is parsed: the slips real files
//! contain that XML forbids but the course's parser (tinyxml2) accepts.
//!
//! Every repair keeps the text's length in bytes and its line breaks (a
//! stray `<>` becomes two spaces, a forbidden `-` in a comment a space), so
//! every offset roxmltree reports is an offset into what the user wrote and
//! `line:col` stay right. The file itself is never changed: tools that read
//! the comments (the conformance tool's generator commands) see them as
//! written.

use crate::model::Warning;
use crate::xml::SourceText;

/// Blanks out `<>` outside comments, CDATA and processing instructions
/// (such an empty tag has no meaning, and roxmltree would reject the whole
/// file), and turns the dashes XML forbids inside a comment into spaces.
/// Returns the repaired text and a warning per repair.
pub(crate) fn repair(src: &SourceText) -> (String, Vec<Warning>) {
    let text = &src.text;
    let mut out = String::with_capacity(text.len());
    let mut warnings = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let rest = &text[i..];
        if rest.starts_with("<!--") {
            i += comment(src, i, &mut out, &mut warnings);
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
            i += start_tag(src, i, &mut out, &mut warnings);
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
    (out, warnings)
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

/// Copies the start tag at offset `at` into `out` and returns its length,
/// mending an empty-element end written `/ >` or `//>` (read as `/>`, as
/// the intent is plain) by moving the slash next to the `>`. Quoted values
/// are skipped, so a `/` inside one is never touched; an unclosed tag is
/// copied up to the next `<`, for roxmltree to report.
fn start_tag(src: &SourceText, at: usize, out: &mut String, warnings: &mut Vec<Warning>) -> usize {
    let bytes = src.text.as_bytes();
    let mut j = at + 1;
    let mut quote = None;
    while j < bytes.len() {
        match (quote, bytes[j]) {
            (Some(q), b) if b == q => quote = None,
            (None, b'"' | b'\'') => quote = Some(bytes[j]),
            (None, b'>' | b'<') => break,
            _ => {}
        }
        j += 1;
    }
    let tag = &src.text[at..j];
    if j == bytes.len() || bytes[j] != b'>' {
        out.push_str(tag);
        return tag.len();
    }
    let body = tag.trim_end_matches(|c: char| c.is_ascii_whitespace());
    let spaced = body.len() < tag.len() && body.ends_with('/');
    let doubled = body.ends_with("//");
    if spaced || doubled {
        let slash = if doubled {
            body.len() - 2
        } else {
            body.len() - 1
        };
        warnings.push(Warning {
            span: src.span_at(at + slash),
            message: format!(
                "`{}>` read as `/>` (an empty element ends with `/>`)",
                &tag[slash..]
            ),
        });
        out.push_str(&tag[..slash]);
        out.push_str(&" ".repeat(tag.len() - slash - 1));
        out.push('/');
    } else {
        out.push_str(tag);
    }
    out.push('>');
    tag.len() + 1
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
mod tests {
    use super::*;
    use crate::xml::parse;
    use std::path::Path;

    fn repaired(text: &str) -> (String, Vec<Warning>) {
        repair(&SourceText::new(Path::new("a.xml"), text.into()))
    }

    #[test]
    fn spaced_and_doubled_slashes_end_an_empty_element() {
        let text = "<world>\n<model file=\"a/b.3d\" / >\n<point x=\"1\"//>\n<c k='/ >'/></world>";
        let (fixed, warnings) = repaired(text);
        assert_eq!(fixed.len(), text.len(), "offsets are kept");
        assert!(fixed.contains("<model file=\"a/b.3d\"  />"), "{fixed}");
        assert!(fixed.contains("<point x=\"1\" />"), "{fixed}");
        assert!(
            fixed.contains("<c k='/ >'/>"),
            "a quoted value is untouched: {fixed}"
        );
        let places: Vec<_> = warnings.iter().map(|w| (w.span.line, w.span.col)).collect();
        assert_eq!(places, [(2, 22), (3, 13)], "{warnings:?}");
        let src = SourceText::new(Path::new("a.xml"), text.into());
        assert!(parse(&src, &fixed).is_ok(), "the mended text parses");
    }

    #[test]
    fn empty_tag_is_blanked_but_comments_are_kept() {
        let s = SourceText::new(Path::new("a.xml"), "<a><!-- <> --><>\n</a>".into());
        let (fixed, w) = repair(&s);
        assert_eq!(fixed, "<a><!-- <> -->  \n</a>");
        assert_eq!(w.len(), 1);
        assert_eq!((w[0].span.line, w[0].span.col), (1, 15));
        assert!(parse(&s, &fixed).is_ok());
    }

    #[test]
    fn dashes_xml_forbids_in_comments_become_spaces() {
        let cases = [
            (
                "<!-- ---------------- planets ---------------- -->",
                "<!--                  planets                  -->",
            ),
            (
                "<!-- models -- made with the generator -->",
                "<!-- models    made with the generator -->",
            ),
            ("<!--- x --->", "<!--- x  -->"),
            (
                "<!-- generator sphere 1 10 10 sphere.3d --->",
                "<!-- generator sphere 1 10 10 sphere.3d  -->",
            ),
        ];
        for (written, expected) in cases {
            let text = format!("<a>\n  {written}\n</a>");
            let (fixed, w) = repaired(&text);
            assert_eq!(fixed, format!("<a>\n  {expected}\n</a>"), "for {written}");
            assert_eq!(fixed.len(), text.len());
            assert_eq!(w.len(), 1, "one warning for {written}: {w:?}");
            assert_eq!((w[0].span.line, w[0].span.col), (2, 3), "{written}");
            let s = SourceText::new(Path::new("a.xml"), text.clone());
            assert!(parse(&s, &fixed).is_ok(), "{fixed}");
        }
    }

    #[test]
    fn single_dashes_and_valid_comments_are_untouched() {
        for text in [
            "<a><!-- rotate -90 about x-axis --><!---x--><!----></a>",
            "<a><!-- é — ü - x --></a>",
            "<a><![CDATA[ -- ]]><?pi -- ?></a>",
            "<a><!-- unclosed -- ",
        ] {
            let (fixed, w) = repaired(text);
            assert_eq!(fixed, text);
            assert!(w.is_empty(), "{text}: {w:?}");
        }
    }
}

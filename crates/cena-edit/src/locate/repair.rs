//! The loader's length-keeping repairs, made on a copy of a file's text so
//! that files the scene loader accepts also parse here. Separate from
//! parsing because it is a scanner over raw text, not over a tree: every
//! repair keeps byte offsets, so the tree's ranges stay valid in the
//! file's own text.

use std::ops::Range;

/// A file's text with the loader's length-keeping repairs made, and where
/// they were (byte ranges, the same in both texts).
pub(super) struct Repaired {
    pub(super) text: String,
    pub(super) slips: Vec<Range<usize>>,
}

/// Makes the repairs the scene loader makes that keep byte offsets: dashes
/// XML forbids inside a comment become spaces, a stray `<>` two spaces.
pub(super) fn repair(text: &str) -> Repaired {
    let mut out = String::with_capacity(text.len());
    let mut slips = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let rest = &text[i..];
        if let Some(after) = rest.strip_prefix("<!--") {
            let Some(end) = after.find("-->") else {
                out.push_str(rest);
                break;
            };
            let body = &after[..end];
            let mut fixed = String::with_capacity(body.len());
            let b = body.as_bytes();
            let mut k = 0;
            while k < b.len() {
                if b[k] == b'-' {
                    let run = b[k..].iter().take_while(|&&c| c == b'-').count();
                    if run >= 2 || k + run == b.len() {
                        fixed.push_str(&" ".repeat(run));
                    } else {
                        fixed.push('-');
                    }
                    k += run;
                } else {
                    let n = body[k..].find('-').unwrap_or(body.len() - k);
                    fixed.push_str(&body[k..k + n]);
                    k += n;
                }
            }
            if fixed != body {
                slips.push(i..i + 4 + end + 3);
            }
            out.push_str("<!--");
            out.push_str(&fixed);
            out.push_str("-->");
            i += 4 + end + 3;
        } else if rest.starts_with("<![CDATA[") || rest.starts_with("<?") {
            let close = if rest.starts_with("<?") { "?>" } else { "]]>" };
            let n = rest.find(close).map_or(rest.len(), |e| e + close.len());
            out.push_str(&rest[..n]);
            i += n;
        } else if rest.starts_with("<>") {
            slips.push(i..i + 2);
            out.push_str("  ");
            i += 2;
        } else if rest.starts_with('<')
            && rest.len() > 1
            && rest.as_bytes()[1].is_ascii_alphabetic()
        {
            // A start tag: copied to its `>` with quoted values skipped, so
            // a `<` or `<!--` inside a value is not taken for markup.
            let b = rest.as_bytes();
            let mut k = 1;
            while k < b.len() && b[k] != b'>' {
                if b[k] == b'"' || b[k] == b'\'' {
                    let q = b[k];
                    k += 1 + b[k + 1..]
                        .iter()
                        .position(|&c| c == q)
                        .unwrap_or(b.len() - k - 1);
                }
                k += 1;
            }
            let n = (k + 1).min(rest.len());
            out.push_str(&rest[..n]);
            i += n;
        } else {
            let first = rest.chars().next().map_or(1, char::len_utf8);
            let n = rest[first..].find('<').map_or(rest.len(), |k| k + first);
            out.push_str(&rest[..n]);
            i += n;
        }
    }
    Repaired { text: out, slips }
}

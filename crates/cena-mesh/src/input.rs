//! What every text reader needs before and after parsing: dropping the
//! byte-order mark that Windows editors put at the start of a file, and
//! quoting what was found so that an error never shows an invisible
//! character (a BOM, a tab, a control byte) as if nothing were there.

/// The UTF-8 byte-order mark, as Windows Notepad writes it.
const BOM: &[u8] = b"\xEF\xBB\xBF";

/// `bytes` without a leading UTF-8 byte-order mark. Columns then count from
/// the first character after it, as the scene XML reader counts them.
pub(crate) fn strip_bom(bytes: &[u8]) -> &[u8] {
    bytes.strip_prefix(BOM).unwrap_or(bytes)
}

/// [`strip_bom`] for text that is already a string.
pub(crate) fn strip_bom_str(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Characters that print as nothing (or as a blank) and so would make a
/// quoted token look different from what the file holds.
fn invisible(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{a0}' | '\u{ad}' | '\u{180e}' | '\u{200b}'..='\u{200f}'
                | '\u{2028}'..='\u{202e}' | '\u{2060}'..='\u{2064}' | '\u{feff}'
        )
}

/// Text whose lines end in lone CRs (classic Mac OS editors) with LFs
/// instead, byte for byte (columns do not move); other text as it is.
pub(crate) fn lone_cr_as_lf(bytes: &[u8]) -> std::borrow::Cow<'_, [u8]> {
    if bytes.contains(&b'\r') && !bytes.contains(&b'\n') {
        bytes
            .iter()
            .map(|&b| if b == b'\r' { b'\n' } else { b })
            .collect()
    } else {
        std::borrow::Cow::Borrowed(bytes)
    }
}

/// [`lone_cr_as_lf`] for text already known to be UTF-8.
pub(crate) fn lone_cr_as_lf_str(text: &str) -> std::borrow::Cow<'_, str> {
    if text.contains('\r') && !text.contains('\n') {
        text.replace('\r', "\n").into()
    } else {
        text.into()
    }
}

/// `'token'` for a message, with invisible characters written as escapes
/// (`\t`, `\u{feff}`) and bytes that are not UTF-8 as `\xNN`, so the user
/// sees exactly what stands in the file.
pub(crate) fn quote(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len() + 2);
    out.push('\'');
    for chunk in bytes.utf8_chunks() {
        for c in chunk.valid().chars() {
            match c {
                '\t' => out.push_str("\\t"),
                '\r' => out.push_str("\\r"),
                '\n' => out.push_str("\\n"),
                c if invisible(c) => out.push_str(&format!("\\u{{{:x}}}", c as u32)),
                c => out.push(c),
            }
        }
        for b in chunk.invalid() {
            out.push_str(&format!("\\x{b:02X}"));
        }
    }
    out.push('\'');
    out
}

/// [`quote`] for a string.
pub(crate) fn quote_str(text: &str) -> String {
    quote(text.as_bytes())
}

/// The 1-based line and column (in characters) of byte `offset`.
pub(crate) fn line_col(bytes: &[u8], offset: usize) -> (usize, usize) {
    let before = &bytes[..offset.min(bytes.len())];
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
    let col = 1 + String::from_utf8_lossy(&before[line_start..])
        .chars()
        .count();
    (line, col)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bom_is_dropped_once_and_only_at_the_start() {
        assert_eq!(strip_bom(b"\xEF\xBB\xBF16\n"), b"16\n");
        assert_eq!(strip_bom(b"16\xEF\xBB\xBF"), b"16\xEF\xBB\xBF");
        assert_eq!(strip_bom_str("\u{feff}1\n"), "1\n");
        assert_eq!(strip_bom_str("1"), "1");
    }

    #[test]
    fn quoting_shows_invisible_characters() {
        assert_eq!(quote("\u{feff}16".as_bytes()), "'\\u{feff}16'");
        assert_eq!(quote(b"a\tb\x01"), "'a\\tb\\u{1}'");
        assert_eq!(quote(b"\xC7x"), "'\\xC7x'");
        assert_eq!(quote_str("1,5 é"), "'1,5 é'");
        assert_eq!(quote_str("a\u{a0}b"), "'a\\u{a0}b'");
    }

    #[test]
    fn line_col_counts_characters_from_one() {
        let text = "ab\ncé x\n".as_bytes();
        assert_eq!(line_col(text, 0), (1, 1));
        assert_eq!(line_col(text, 3), (2, 1));
        assert_eq!(line_col(text, text.len() - 2), (2, 4));
        assert_eq!(line_col(text, 999), (3, 1));
    }
}

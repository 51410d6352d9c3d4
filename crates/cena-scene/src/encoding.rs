//! Turning a scene file's bytes into text. Scene files come from many
//! editors: UTF-8 (with or without a BOM), UTF-16 from Windows Notepad's
//! "Unicode", and Windows-1252 or ISO-8859-1, declared or not. Each is read
//! as what it is; only guesses and unusual encodings get a warning, so a
//! file that says what it is loads silently.

/// A file's text and, when decoding involved a guess or an unusual
/// encoding, what to tell the user and where.
pub(crate) struct Decoded {
    pub text: String,
    pub note: Option<Note>,
}

/// A remark about how a file was decoded.
pub(crate) struct Note {
    /// Byte offset into the file's bytes read as (lossy) UTF-8, which is
    /// how an editor showing the file counts lines and columns.
    pub at: usize,
    pub message: String,
}

/// Windows-1252's characters for bytes 0x80–0x9F, where ISO-8859-1 has
/// control characters no text file means; the five bytes Windows leaves
/// undefined keep their ISO-8859-1 meaning.
const CP1252_HIGH: [char; 32] = [
    '€', '\u{81}', '‚', 'ƒ', '„', '…', '†', '‡', 'ˆ', '‰', 'Š', '‹', 'Œ', '\u{8d}', 'Ž', '\u{8f}',
    '\u{90}', '‘', '’', '“', '”', '•', '–', '—', '˜', '™', 'š', '›', 'œ', '\u{9d}', 'ž', 'Ÿ',
];

/// Decodes a scene file's bytes; never fails, since every byte sequence is
/// some Windows-1252 text.
pub(crate) fn decode(bytes: &[u8]) -> Decoded {
    if let Some(d) = decode_utf16(bytes) {
        return d;
    }
    let (bom, bytes) = match bytes.strip_prefix(b"\xEF\xBB\xBF") {
        Some(rest) => (3, rest),
        None => (0, bytes),
    };
    let error = match std::str::from_utf8(bytes) {
        Ok(s) => {
            return Decoded {
                text: s.to_owned(),
                note: None,
            };
        }
        Err(e) => e,
    };
    let text = windows_1252(bytes);
    let note = match declared_encoding(bytes) {
        Some(name) if is_single_byte_latin(&name) => None,
        declared => Some(Note {
            at: bom + error.valid_up_to(),
            message: match declared {
                Some(name) => format!(
                    "the file declares encoding=\"{name}\" but is not valid UTF-8; read it as Windows-1252 (Latin-1)"
                ),
                None => "the file is not UTF-8; read it as Windows-1252 (Latin-1), the usual encoding of files saved on Windows".into(),
            },
        }),
    };
    Decoded { text, note }
}

/// [`decode`] without a copy for the common case, a UTF-8 file (with or
/// without a byte-order mark), which decodes to its own text and no note:
/// the bytes are validated and become the string in place. Any other file
/// gives its bytes back, unchanged, for [`decode`].
pub(crate) fn decode_utf8(mut bytes: Vec<u8>) -> Result<String, Vec<u8>> {
    const BOM: &[u8] = b"\xEF\xBB\xBF";
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) || looks_utf16(&bytes) {
        return Err(bytes);
    }
    let bom = bytes.starts_with(BOM);
    if bom {
        bytes.drain(..BOM.len());
    }
    String::from_utf8(bytes).map_err(|e| {
        let mut bytes = e.into_bytes();
        if bom {
            bytes.splice(0..0, BOM.iter().copied());
        }
        bytes
    })
}

/// UTF-16 with a byte order mark (as Windows Notepad's "Unicode" saves),
/// or without one when the file starts with `<` as UTF-16 would write it
/// (after blank lines or spaces, which some files have before `<?xml`).
fn decode_utf16(bytes: &[u8]) -> Option<Decoded> {
    let (little, body, how) = match bytes {
        [0xFF, 0xFE, rest @ ..] => (true, rest, "UTF-16 (little-endian)"),
        [0xFE, 0xFF, rest @ ..] => (false, rest, "UTF-16 (big-endian)"),
        _ if utf16_opens_with_tag(bytes, true) => {
            (true, bytes, "UTF-16 (little-endian, no byte order mark)")
        }
        _ if utf16_opens_with_tag(bytes, false) => {
            (false, bytes, "UTF-16 (big-endian, no byte order mark)")
        }
        _ => return None,
    };
    let units: Vec<u16> = body
        .chunks_exact(2)
        .map(|p| {
            let pair = [p[0], p[1]];
            if little {
                u16::from_le_bytes(pair)
            } else {
                u16::from_be_bytes(pair)
            }
        })
        .collect();
    let (text, clean) = match String::from_utf16(&units) {
        Ok(t) => (t, body.len() % 2 == 0),
        Err(_) => (String::from_utf16_lossy(&units), false),
    };
    let damage = if clean {
        ""
    } else {
        " (some of it is damaged and shown as \u{fffd})"
    };
    let text = text
        .strip_prefix('\u{feff}')
        .map(str::to_owned)
        .unwrap_or(text);
    Some(Decoded {
        text,
        note: Some(Note {
            at: 0,
            message: format!(
                "the file is {how}{damage}; read it as such (save it as UTF-8 to silence this)"
            ),
        }),
    })
}

/// Whether `bytes` are UTF-16 without a byte-order mark, as the loader
/// recognises it (ASCII whitespace and then `<`, in either byte order):
/// shared with the editor, which must know the file's encoding as the
/// loader read it.
pub fn looks_utf16(bytes: &[u8]) -> bool {
    utf16_opens_with_tag(bytes, true) || utf16_opens_with_tag(bytes, false)
}

/// Whether `bytes`, read as UTF-16 in the given order, hold ASCII
/// whitespace and then `<`.
fn utf16_opens_with_tag(bytes: &[u8], little: bool) -> bool {
    for pair in bytes.chunks_exact(2) {
        let (c, zero) = if little {
            (pair[0], pair[1])
        } else {
            (pair[1], pair[0])
        };
        match (c, zero) {
            (b'<', 0) => return true,
            (b' ' | b'\t' | b'\r' | b'\n', 0) => {}
            _ => return false,
        }
    }
    false
}

/// The `encoding` of an `<?xml ...?>` declaration at the start of the file
/// (after whitespace or a byte-order mark too, which the repair forgives).
fn declared_encoding(bytes: &[u8]) -> Option<String> {
    let head = &bytes[..bytes.len().min(256)];
    let head = String::from_utf8_lossy(head);
    let decl = head
        .trim_start_matches(|c: char| c.is_whitespace() || c == '\u{feff}')
        .strip_prefix("<?xml")?;
    let decl = &decl[..decl.find("?>")?];
    let at = decl.find("encoding")?;
    let rest = decl[at + "encoding".len()..]
        .trim_start()
        .strip_prefix('=')?;
    let rest = rest.trim_start();
    let quote = rest.chars().next().filter(|c| *c == '"' || *c == '\'')?;
    let value = &rest[1..];
    Some(value[..value.find(quote)?].trim().to_string())
}

/// Whether an encoding name is one that Windows-1252 decoding reads right
/// (ISO-8859-1 is Windows-1252 but for control characters).
fn is_single_byte_latin(name: &str) -> bool {
    let n: String = name
        .chars()
        .filter(|c| c.is_ascii_alphanumeric())
        .collect::<String>()
        .to_ascii_lowercase();
    matches!(
        n.as_str(),
        "iso88591" | "latin1" | "l1" | "windows1252" | "cp1252" | "ibm819" | "cp819"
    )
}

/// Bytes as Windows-1252 text.
fn windows_1252(bytes: &[u8]) -> String {
    bytes
        .iter()
        .map(|&b| match b {
            0x80..=0x9F => CP1252_HIGH[(b - 0x80) as usize],
            _ => b as char,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn utf16(s: &str, little: bool, bom: bool) -> Vec<u8> {
        let mut out = Vec::new();
        let units = bom.then_some(0xFEFF).into_iter().chain(s.encode_utf16());
        for u in units {
            out.extend(if little {
                u.to_le_bytes()
            } else {
                u.to_be_bytes()
            });
        }
        out
    }

    #[test]
    fn utf16_either_order_with_a_bom_or_without() {
        let text = "<world>\r\n<!-- é ✓ -->\r\n</world>";
        for (little, bom) in [(true, true), (false, true), (true, false), (false, false)] {
            let d = decode(&utf16(text, little, bom));
            assert_eq!(d.text, text, "little={little} bom={bom}");
            let note = d.note.expect("UTF-16 is noted");
            assert!(note.message.contains("UTF-16"), "{}", note.message);
            assert!(!note.message.contains("damaged"), "{}", note.message);
            assert_eq!(note.at, 0);
        }
    }

    #[test]
    fn damaged_utf16_is_read_and_said_to_be_damaged() {
        let mut bytes = utf16("<world/>", true, true);
        bytes.extend([0x00, 0xD8, b'x']);
        let d = decode(&bytes);
        assert!(d.text.starts_with("<world/>"), "{:?}", d.text);
        assert!(d.note.unwrap().message.contains("damaged"));
    }

    #[test]
    fn declared_latin1_is_silent_and_undeclared_is_a_warning() {
        let declared = b"<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<world><!-- \xe9 \x93q\x94 --></world>";
        let d = decode(declared);
        assert!(d.text.contains("é “q”"), "{:?}", d.text);
        assert!(d.note.is_none(), "{:?}", d.note.map(|n| n.message));
        for name in ["latin1", "Windows-1252", "iso_8859-1", "CP1252"] {
            let mut bytes = format!("<?xml version='1.0' encoding='{name}'?><a>").into_bytes();
            bytes.extend(b"\xe9</a>");
            assert!(decode(&bytes).note.is_none(), "{name}");
        }
        let undeclared = decode(b"<world>\n<!-- \xe9 --></world>");
        let note = undeclared.note.expect("a guess is a warning");
        assert_eq!(note.at, 13);
        assert!(note.message.contains("not UTF-8"), "{}", note.message);
        let wrong = decode(b"<?xml version=\"1.0\" encoding=\"UTF-8\"?><a>\xe9</a>");
        assert!(
            wrong
                .note
                .unwrap()
                .message
                .contains("declares encoding=\"UTF-8\"")
        );
    }

    #[test]
    fn utf8_with_or_without_bom_is_silent() {
        for bytes in [&b"\xEF\xBB\xBF<a>\xc3\xa9</a>"[..], b"<a>\xc3\xa9</a>"] {
            let d = decode(bytes);
            assert_eq!(d.text, "<a>é</a>");
            assert!(d.note.is_none());
        }
    }

    #[test]
    fn utf16_without_a_bom_is_found_after_blank_lines() {
        let text = "\r\n  \n<?xml version=\"1.0\"?>\r\n<world/>";
        for little in [true, false] {
            let d = decode(&utf16(text, little, false));
            assert_eq!(d.text, text, "little={little}");
            assert!(
                d.note
                    .expect("noted")
                    .message
                    .contains("no byte order mark")
            );
        }
        // A UTF-8 file that starts with blank lines is not UTF-16.
        assert!(decode(b"\n\n<world/>").note.is_none());
    }

    #[test]
    fn a_declared_encoding_is_found_after_whitespace_and_a_bom() {
        let bytes = b"\xEF\xBB\xBF\n  <?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><a>\xe9</a>";
        let d = decode(bytes);
        assert_eq!(
            d.text,
            "\n  <?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><a>é</a>"
        );
        assert!(d.note.is_none(), "{:?}", d.note.map(|n| n.message));
    }

    #[test]
    fn utf8_is_decoded_in_place_as_decode_reads_it() {
        let mut latin = b"<a>\xe9</a>".to_vec();
        for bytes in [
            b"<world/>".to_vec(),
            b"\xEF\xBB\xBF<world>\xc3\xa9</world>".to_vec(),
            b"\xEF\xBB\xBF<a>\xe9</a>".to_vec(),
            std::mem::take(&mut latin),
            utf16("<world/>", true, true),
            utf16("\n<world/>", false, false),
            b"".to_vec(),
            b"\xEF\xBB\xBF".to_vec(),
        ] {
            let d = decode(&bytes);
            match decode_utf8(bytes.clone()) {
                Ok(text) => {
                    assert_eq!(text, d.text, "{bytes:?}");
                    assert!(d.note.is_none(), "{bytes:?}");
                }
                Err(back) => {
                    assert_eq!(back, bytes, "given back unchanged");
                    assert!(d.note.is_some(), "{bytes:?}");
                }
            }
        }
    }
}

//! The PLY header and the two ways its data can be stored. Each source
//! knows where it is, so an error points at the ASCII line:col or the
//! binary byte of the value that is wrong.

use std::path::Path;

use crate::MeshError;
use crate::input::quote;

#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(name: &str) -> Option<Self> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
}

#[derive(Debug)]
pub(super) struct Property {
    pub name: String,
    /// `Some(count type)` for a list property.
    pub list: Option<Scalar>,
    pub ty: Scalar,
}

#[derive(Debug)]
pub(super) struct Element {
    pub name: String,
    pub count: usize,
    pub props: Vec<Property>,
}

/// How the data after the header is stored.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Encoding {
    Ascii,
    Little,
    Big,
}

/// Why a value could not be read; the reader adds which value it was.
pub(super) enum Miss {
    /// The data ended.
    End,
    /// An ASCII word that is not a number, quoted, and whether it is one
    /// once a decimal comma is read as a dot.
    NotANumber(String, bool),
}

/// Values in file order, from either encoding.
pub(super) trait Source {
    fn next(&mut self, ty: Scalar) -> Result<f64, Miss>;
    /// An error placed at the value last read (or where one was missing).
    fn fail(&self, path: &Path, message: String) -> MeshError;
}

pub(super) struct Binary<'a> {
    pub data: &'a [u8],
    pub pos: usize,
    /// Where `data` starts in the file, for byte offsets in messages.
    pub base: usize,
    pub big: bool,
    /// The start of the value last read.
    pub last: usize,
}

impl Source for Binary<'_> {
    fn next(&mut self, ty: Scalar) -> Result<f64, Miss> {
        let n = ty.size();
        self.last = self.pos;
        let b = self.data.get(self.pos..self.pos + n).ok_or(Miss::End)?;
        self.pos += n;
        let mut a = [0u8; 8];
        a[..n].copy_from_slice(b);
        if self.big {
            a[..n].reverse();
        }
        let four = [a[0], a[1], a[2], a[3]];
        Ok(match ty {
            Scalar::I8 => f64::from(a[0] as i8),
            Scalar::U8 => f64::from(a[0]),
            Scalar::I16 => f64::from(i16::from_le_bytes([a[0], a[1]])),
            Scalar::U16 => f64::from(u16::from_le_bytes([a[0], a[1]])),
            Scalar::I32 => f64::from(i32::from_le_bytes(four)),
            Scalar::U32 => f64::from(u32::from_le_bytes(four)),
            Scalar::F32 => f64::from(f32::from_le_bytes(four)),
            Scalar::F64 => f64::from_le_bytes(a),
        })
    }

    fn fail(&self, path: &Path, message: String) -> MeshError {
        // Hand-written files often keep a binary format line over ASCII data.
        let text = self
            .data
            .iter()
            .all(|b| b.is_ascii_graphic() || b.is_ascii_whitespace());
        let hint = if text {
            "; the data looks like ASCII text: should the header say 'format ascii 1.0'?"
        } else {
            ""
        };
        MeshError::invalid(
            path,
            format!(
                "{message} (at byte {} of the file){hint}",
                self.base + self.last
            ),
        )
    }
}

/// ASCII data: words separated by white space, tracked by line and column.
pub(super) struct Ascii<'a> {
    pub data: &'a [u8],
    pub pos: usize,
    pub line: usize,
    pub line_start: usize,
    /// Line and column of the word last read.
    pub last: (usize, usize),
}

impl Source for Ascii<'_> {
    fn next(&mut self, _: Scalar) -> Result<f64, Miss> {
        while let Some(&b) = self.data.get(self.pos) {
            if !b.is_ascii_whitespace() {
                break;
            }
            self.pos += 1;
            if b == b'\n' {
                self.line += 1;
                self.line_start = self.pos;
            }
        }
        self.last = (self.line, self.pos - self.line_start + 1);
        let rest = &self.data[self.pos..];
        let len = rest
            .iter()
            .position(u8::is_ascii_whitespace)
            .unwrap_or(rest.len());
        if len == 0 {
            return Err(Miss::End);
        }
        let word = &rest[..len];
        self.pos += len;
        let parse = |w: &[u8]| std::str::from_utf8(w).ok()?.parse::<f64>().ok();
        parse(word).ok_or_else(|| {
            let dotted: Vec<u8> = word
                .iter()
                .map(|&b| if b == b',' { b'.' } else { b })
                .collect();
            Miss::NotANumber(quote(word), parse(&dotted).is_some())
        })
    }

    fn fail(&self, path: &Path, message: String) -> MeshError {
        MeshError::syntax(path, self.last.0, self.last.1, message)
    }
}

/// The parsed header: encoding, elements, and where the data starts.
pub(super) fn header(
    path: &Path,
    bytes: &[u8],
) -> Result<(Encoding, Vec<Element>, usize), MeshError> {
    let end = bytes
        .windows(11)
        .position(|w| w == b"end_header\n" || w == b"end_header\r")
        .ok_or_else(|| MeshError::invalid(path, "no 'end_header' line: not a PLY file"))?;
    let mut body = end + 11;
    if bytes.get(body - 1) == Some(&b'\r') && bytes.get(body) == Some(&b'\n') {
        body += 1;
    }
    let text = String::from_utf8_lossy(&bytes[..end]);
    let mut lines = text.lines().enumerate();
    if let Some((_, first)) = lines.next().filter(|l| l.1.trim() != "ply") {
        return Err(MeshError::syntax(
            path,
            1,
            1,
            format!(
                "expected 'ply' as the first line, found {}",
                quote(first.as_bytes())
            ),
        ));
    }
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    for (i, line) in lines {
        header_line(line, &mut elements, &mut encoding)
            .map_err(|m| MeshError::syntax(path, i + 1, 1, m))?;
    }
    let encoding =
        encoding.ok_or_else(|| MeshError::invalid(path, "the header has no 'format' line"))?;
    Ok((encoding, elements, body))
}

/// Reads one header line into `elements` / `encoding`; `Err` is the
/// message for that line.
fn header_line(
    line: &str,
    elements: &mut Vec<Element>,
    encoding: &mut Option<Encoding>,
) -> Result<(), String> {
    let w: Vec<&str> = line.split_whitespace().collect();
    let mut add = |p: Property| match elements.last_mut() {
        Some(e) => {
            e.props.push(p);
            Ok(())
        }
        None => Err("a property before any element".to_string()),
    };
    match w.as_slice() {
        ["format", "ascii", _] => *encoding = Some(Encoding::Ascii),
        ["format", "binary_little_endian", _] => *encoding = Some(Encoding::Little),
        ["format", "binary_big_endian", _] => *encoding = Some(Encoding::Big),
        ["format", other, ..] => {
            return Err(format!(
                "format {} is not supported (expected ascii, binary_little_endian \
                 or binary_big_endian)",
                quote(other.as_bytes())
            ));
        }
        ["element", name, count] => elements.push(Element {
            name: name.to_string(),
            count: count.parse().map_err(|_| {
                format!(
                    "expected an element count (a whole number ≥ 0), found {}",
                    quote(count.as_bytes())
                )
            })?,
            props: Vec::new(),
        }),
        ["property", "list", c, t, name] => {
            let (Some(c), Some(t)) = (Scalar::parse(c), Scalar::parse(t)) else {
                return Err(format!(
                    "unknown list property types {} {} (expected char, uchar, short, \
                     ushort, int, uint, float or double)",
                    quote(c.as_bytes()),
                    quote(t.as_bytes())
                ));
            };
            return add(Property {
                name: name.to_string(),
                list: Some(c),
                ty: t,
            });
        }
        ["property", t, name] => {
            let t = Scalar::parse(t)
                .ok_or_else(|| format!("unknown property type {}", quote(t.as_bytes())))?;
            return add(Property {
                name: name.to_string(),
                list: None,
                ty: t,
            });
        }
        ["comment", ..] | ["obj_info", ..] | [] => {}
        _ => return Err(format!("unexpected header line {}", quote(line.as_bytes()))),
    }
    Ok(())
}

//! A byte cursor for the text formats that knows its line and column, so
//! every parse error can point at the exact spot, and that parses numbers
//! in place (fast-float2 for floats, digit loops for integers).

use std::path::Path;

use crate::MeshError;
use crate::input::quote;

#[derive(Clone)]
pub(crate) struct Scanner<'a> {
    pub(crate) path: &'a Path,
    pub(crate) bytes: &'a [u8],
    pub(crate) pos: usize,
    line: usize,
    line_start: usize,
}

fn is_space(b: u8) -> bool {
    b == b' ' || b == b'\t' || b == b'\r' || b == b','
}

impl<'a> Scanner<'a> {
    pub(crate) fn new(path: &'a Path, bytes: &'a [u8]) -> Self {
        Self {
            path,
            bytes,
            pos: 0,
            line: 1,
            line_start: 0,
        }
    }

    pub(crate) fn line(&self) -> usize {
        self.line
    }

    pub(crate) fn error(&self, message: impl Into<String>) -> MeshError {
        MeshError::syntax(
            self.path,
            self.line,
            self.pos - self.line_start + 1,
            message,
        )
    }

    /// What stands at the cursor, for "found …" in messages.
    pub(crate) fn found(&self) -> String {
        let rest = &self.bytes[self.pos..];
        match rest.first() {
            None => "the end of the file".into(),
            Some(b'\n') => "the end of the line".into(),
            Some(_) => {
                let mut end = rest
                    .iter()
                    .position(|&b| b.is_ascii_whitespace())
                    .unwrap_or(rest.len())
                    .min(24);
                // Cut at a character boundary, not inside a UTF-8 sequence.
                while end < rest.len() && end > 1 && rest[end] & 0xC0 == 0x80 {
                    end -= 1;
                }
                quote(&rest[..end])
            }
        }
    }

    /// Skips spaces (and commas) on the current line.
    pub(crate) fn skip_spaces(&mut self) {
        while self.pos < self.bytes.len() && is_space(self.bytes[self.pos]) {
            self.pos += 1;
        }
    }

    fn newline(&mut self) {
        self.pos += 1;
        self.line += 1;
        self.line_start = self.pos;
    }

    /// Skips white space including line breaks.
    pub(crate) fn skip_blank(&mut self) {
        loop {
            self.skip_spaces();
            if self.pos < self.bytes.len() && self.bytes[self.pos] == b'\n' {
                self.newline();
            } else {
                return;
            }
        }
    }

    pub(crate) fn at_end(&self) -> bool {
        self.pos >= self.bytes.len()
    }

    /// True when only spaces remain on this line.
    pub(crate) fn at_line_end(&mut self) -> bool {
        self.skip_spaces();
        self.pos >= self.bytes.len() || self.bytes[self.pos] == b'\n'
    }

    /// Requires the end of the line (or file) and steps past it.
    pub(crate) fn end_line(&mut self, what: &str) -> Result<(), MeshError> {
        if !self.at_line_end() {
            return Err(self.error(format!(
                "expected the end of the line after {what}, found {}",
                self.found()
            )));
        }
        if self.pos < self.bytes.len() {
            self.newline();
        }
        Ok(())
    }

    /// A float on the current line.
    #[inline]
    pub(crate) fn f32(&mut self, what: &str) -> Result<f32, MeshError> {
        self.skip_spaces();
        let rest = &self.bytes[self.pos..];
        match fast_float2::parse_partial::<f32, _>(rest) {
            Ok((v, n))
                if v.is_finite()
                    && rest
                        .get(n)
                        .is_none_or(|&b| b.is_ascii_whitespace() || b == b',') =>
            {
                self.pos += n;
                Ok(v)
            }
            _ => Err(self.error(format!(
                "expected {what} (a finite number), found {}",
                self.found()
            ))),
        }
    }

    /// A number where a non-finite value can be repaired (a normal, a
    /// texture coordinate): what [`Scanner::f32`] reads, and also infinity
    /// and NaN in any spelling a C library, MSVC, Java or .NET prints
    /// ([`non_finite_spelling`]), and finite decimals beyond `f32`. Those
    /// come back non-finite (NaN for every spelling but those `fast-float`
    /// reads itself) for the caller to repair.
    #[inline]
    pub(crate) fn f32_or_non_finite(&mut self, what: &str) -> Result<f32, MeshError> {
        self.skip_spaces();
        let rest = &self.bytes[self.pos..];
        let ends = |b: Option<&u8>| b.is_none_or(|&b| b.is_ascii_whitespace() || b == b',');
        if let Ok((v, n)) = fast_float2::parse_partial::<f32, _>(rest)
            && ends(rest.get(n))
        {
            self.pos += n;
            return Ok(v);
        }
        let end = (0..=rest.len())
            .find(|&i| ends(rest.get(i)))
            .unwrap_or(rest.len());
        if non_finite_spelling(&rest[..end]) {
            self.pos += end;
            return Ok(f32::NAN);
        }
        Err(self.error(format!(
            "expected {what} (a number), found {}",
            self.found()
        )))
    }

    /// The 1-based column of the cursor.
    pub(crate) fn col(&self) -> usize {
        self.pos - self.line_start + 1
    }

    /// A non-negative integer on the current line.
    #[inline]
    pub(crate) fn uint(&mut self, what: &str) -> Result<u64, MeshError> {
        self.skip_spaces();
        let start = self.pos;
        let mut v: u64 = 0;
        while let Some(&b) = self.bytes.get(self.pos) {
            if !b.is_ascii_digit() {
                break;
            }
            v = match v
                .checked_mul(10)
                .and_then(|v| v.checked_add(u64::from(b - b'0')))
            {
                Some(v) => v,
                None => {
                    self.pos = start;
                    return Err(self.error(format!("{what} is too large")));
                }
            };
            self.pos += 1;
        }
        let ends_well = self
            .bytes
            .get(self.pos)
            .is_none_or(|&b| b.is_ascii_whitespace() || b == b',');
        if self.pos == start || !ends_well {
            self.pos = start;
            return Err(self.error(format!(
                "expected {what} (a whole number ≥ 0), found {}",
                self.found()
            )));
        }
        Ok(v)
    }

    /// How many values the line at the cursor holds, without moving.
    pub(crate) fn count_tokens(&self) -> usize {
        let mut n = 0;
        let mut in_tok = false;
        for &b in &self.bytes[self.pos..] {
            if b == b'\n' {
                break;
            }
            let sep = is_space(b);
            if !sep && !in_tok {
                n += 1;
            }
            in_tok = !sep;
        }
        n
    }

    /// The number of values on the next non-blank line after this one.
    pub(crate) fn count_tokens_next_line(&self) -> usize {
        let mut probe = self.clone();
        while probe.pos < probe.bytes.len() && probe.bytes[probe.pos] != b'\n' {
            probe.pos += 1;
        }
        probe.skip_blank();
        probe.count_tokens()
    }

    /// The error for a line written with decimal commas (`-1,5 0 2,25`):
    /// `None` unless its values fit `expected` only when a comma between
    /// two digits is read as a decimal point. Commas that separate values
    /// (`-1,0,1`) stay valid, so this only explains a line that failed.
    pub(crate) fn decimal_comma(&self, expected: usize) -> Option<MeshError> {
        let end = self.bytes[self.line_start..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(self.bytes.len(), |i| self.line_start + i);
        let line = &self.bytes[self.line_start..end];
        let decimal = |i: usize| {
            line[i] == b','
                && i > 0
                && line[i - 1].is_ascii_digit()
                && line.get(i + 1).is_some_and(u8::is_ascii_digit)
        };
        let tokens = |commas_split: bool| {
            let mut starts = Vec::new();
            let mut in_tok = false;
            for (i, &b) in line.iter().enumerate() {
                let sep = is_space(b) && (commas_split || !decimal(i));
                if !sep && !in_tok {
                    starts.push(i);
                }
                in_tok = !sep;
            }
            starts
        };
        let first = (0..line.len()).find(|&i| decimal(i))?;
        let whole = tokens(false);
        if tokens(true).len() == expected || whole.len() != expected {
            return None;
        }
        let start = *whole.iter().rev().find(|&&s| s <= first)?;
        let stop = (start..line.len())
            .find(|&i| is_space(line[i]) && !decimal(i))
            .unwrap_or(line.len());
        Some(MeshError::syntax(
            self.path,
            self.line,
            start + 1,
            format!(
                "expected a number such as 0.5 (with a dot, not a comma), found {}",
                quote(&line[start..stop])
            ),
        ))
    }
}

/// Whether `token` is infinity or NaN as some library prints it, in any
/// case, with an optional sign:
/// - C99 and glibc: `inf`, `infinity`, `nan`, `nan(…)` (`-nan(ind)`, as
///   the Universal CRT prints it, and `nan(0x7ff8…)`);
/// - MSVC before 2015: `1.#INF`, `1.#IND`, `1.#QNAN`, `1.#SNAN`, with the
///   zeros `%f` pads them with (`1.#INF00`, `-1.#IND000`), the rounding a
///   shorter precision gives them (`1.#J`, `1.$`) and an exponent
///   (`1.#INFe+000`);
/// - other systems: `nanq`, `nans`, `qnan`, `snan` (AIX, Fortran runtimes);
/// - Java, JavaScript and .NET: `Infinity`, `NaN`, and .NET Core's `∞`.
pub(crate) fn non_finite_spelling(token: &[u8]) -> bool {
    let t = match token.first() {
        Some(b'+' | b'-') => &token[1..],
        _ => token,
    };
    let lower = t.to_ascii_lowercase();
    let t = lower.as_slice();
    if matches!(
        t,
        b"inf" | b"infinity" | b"nan" | b"nanq" | b"nans" | b"qnan" | b"snan" | b"\xE2\x88\x9E"
    ) {
        return true;
    }
    if let Some(inner) = t.strip_prefix(b"nan(").and_then(|r| r.strip_suffix(b")")) {
        return inner
            .iter()
            .all(|&b| b.is_ascii_alphanumeric() || b == b'_');
    }
    // MSVC: `1.` then `#` (or `$`, a `#` rounded up), then letters and
    // digits, then maybe an exponent.
    let Some(tail) = t.strip_prefix(b"1.#").or_else(|| t.strip_prefix(b"1.$")) else {
        return false;
    };
    let split = tail
        .windows(2)
        .position(|w| w[0] == b'e' && (w[1] == b'+' || w[1] == b'-'))
        .unwrap_or(tail.len());
    let (word, exponent) = tail.split_at(split);
    // The words, padded with zeros, or what rounding leaves of them at a
    // precision of 1 to 3 (`1.$`, `1.#J`, `1.#IO`).
    let word_ok = ["inf", "ind", "qnan", "snan"].iter().any(|k| {
        word.strip_prefix(k.as_bytes())
            .is_some_and(|z| z.iter().all(|&b| b == b'0'))
    }) || (word.len() <= 2 && word.iter().all(u8::is_ascii_alphabetic))
        && (word.is_empty() == t.starts_with(b"1.$"));
    let exponent_ok = exponent.is_empty()
        || exponent
            .strip_prefix(b"e")
            .and_then(|e| e.strip_prefix(b"+").or_else(|| e.strip_prefix(b"-")))
            .is_some_and(|d| !d.is_empty() && d.iter().all(u8::is_ascii_digit));
    word_ok && exponent_ok
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hint(line: &str, expected: usize) -> Option<String> {
        let s = Scanner::new(Path::new("m.3d"), line.as_bytes());
        s.decimal_comma(expected).map(|e| e.to_string())
    }

    #[test]
    fn decimal_commas_are_told_from_separating_commas() {
        assert_eq!(
            hint("1 2,5 3", 3).as_deref(),
            Some("m.3d:1:3: expected a number such as 0.5 (with a dot, not a comma), found '2,5'")
        );
        // Separators that already give the right count, ambiguous lines,
        // and lines with no comma between digits get no hint.
        for (line, n) in [
            ("1,0,1", 3),
            ("1,5,2,5,3,5", 3),
            ("1 2 3 4", 3),
            ("1, 2 3 4", 3),
        ] {
            assert_eq!(hint(line, n), None, "{line}");
        }
    }

    #[test]
    fn every_printed_spelling_of_infinity_and_nan_is_known() {
        for t in [
            "inf",
            "-inf",
            "+inf",
            "INF",
            "Inf",
            "infinity",
            "-Infinity",
            "INFINITY",
            "nan",
            "-nan",
            "+nan",
            "NaN",
            "NAN",
            "nan(ind)",
            "-nan(ind)",
            "NAN(IND)",
            "nan(snan)",
            "nan(0x7ff8000000000000)",
            "1.#INF",
            "-1.#INF",
            "1.#IND",
            "-1.#IND",
            "1.#QNAN",
            "-1.#QNAN",
            "1.#SNAN",
            "1.#INF00",
            "-1.#IND000",
            "1.#QNAN0",
            "1.#INFe+000",
            "-1.#INDe+000",
            "1.#J",
            "-1.#J",
            "1.#R",
            "1.#IO",
            "1.$",
            "-1.$",
            "nanq",
            "NaNQ",
            "nans",
            "qnan",
            "snan",
            "∞",
            "-∞",
            "+∞",
        ] {
            assert!(non_finite_spelling(t.as_bytes()), "{t}");
        }
        for t in [
            "",
            "-",
            "in",
            "nana",
            "nan(",
            "nan(a b)",
            "1.#",
            "2.#INF",
            "1.#INFINITE",
            "1.#INF0x",
            "1.#INFe",
            "0",
            "1.5",
            "x",
            "#INF",
            "1,#INF",
            "infinite",
            "∞∞",
        ] {
            assert!(!non_finite_spelling(t.as_bytes()), "{t:?}");
        }
    }

    #[test]
    fn a_lenient_number_reads_every_spelling_and_refuses_words() {
        let text = "0.5 -1.#IND nan(ind) 1e39 Infinity ∞,2 abc";
        let mut s = Scanner::new(Path::new("m.3d"), text.as_bytes());
        let got: Vec<_> = (0..8)
            .map(|_| {
                s.f32_or_non_finite("nx")
                    .map(f32::is_finite)
                    .map_err(|e| e.to_string())
            })
            .collect();
        let mut want = vec![Ok(true)];
        want.extend(std::iter::repeat_n(Ok(false), 5));
        want.push(Ok(true));
        // Columns count bytes, as the readers' other messages do.
        want.push(Err(
            "m.3d:1:42: expected nx (a number), found 'abc'".to_string()
        ));
        assert_eq!(got, want);
    }
}

//! A byte cursor for the text formats that knows its line and column, so
//! every parse error can point at the exact spot, and that parses numbers
//! in place (fast-float2 for floats, digit loops for integers).

use std::path::Path;

use crate::MeshError;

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
                let end = rest
                    .iter()
                    .position(|&b| b.is_ascii_whitespace())
                    .unwrap_or(rest.len())
                    .min(24);
                format!("'{}'", String::from_utf8_lossy(&rest[..end]))
            }
        }
    }

    fn skip_spaces(&mut self) {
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
        let mut probe = Scanner {
            path: self.path,
            bytes: self.bytes,
            pos: self.pos,
            line: self.line,
            line_start: self.line_start,
        };
        while probe.pos < probe.bytes.len() && probe.bytes[probe.pos] != b'\n' {
            probe.pos += 1;
        }
        probe.skip_blank();
        probe.count_tokens()
    }
}

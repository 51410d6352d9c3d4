//! Why a scene could not be loaded, always with where (`file:line:col`) and
//! what was expected, plus a renderer that shows the offending source line.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use cena_source::{Disk, Source};

use crate::limits::thousands;
use crate::model::{Span, Warning};

/// A scene file that cannot be used. Every variant that comes from the
/// file's contents carries the [`Span`] of what was written, so `Display`
/// starts with `file:line:col:`.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// The scene (or an included file) could not be read.
    // The reason is part of the message, not a separate cause, so an error
    // chain printed in full says it once.
    #[error("{}: cannot read the scene file: {reason}", path.display())]
    Io {
        /// The file that could not be read, as its path was given.
        path: PathBuf,
        /// The operating system's error, unchanged (its kind tells a
        /// missing file from a refused one).
        reason: std::io::Error,
    },
    /// Not well-formed XML.
    #[error("{span}: malformed XML: {message}")]
    Xml {
        /// Where the parser stopped, in the text as the user wrote it
        /// (the loader's repairs mapped back).
        span: Span,
        /// What is wrong, for a person to read: the parser's message
        /// without its own position, which `span` gives.
        message: String,
    },
    /// An attribute whose value does not parse as what it must be.
    #[error("{span}: {attribute}=\"{value}\": expected {expected}")]
    BadValue {
        /// Where the attribute is (its name's first character).
        span: Span,
        /// The attribute's name as written, in its own case (the loader
        /// matches names in any case).
        attribute: String,
        /// The value as the parser read it: entities decoded, not trimmed.
        value: String,
        /// What the value must be, for a person to read (`"a finite number
        /// such as 1, -2.5 or 1e-3"`).
        expected: String,
    },
    /// A required attribute is absent.
    #[error("{span}: <{element}> needs the attribute {attribute} ({expected})")]
    MissingAttribute {
        /// Where the element that lacks it starts.
        span: Span,
        /// The element's name as written, without a namespace prefix.
        element: String,
        /// The attribute it needs, in lower case (any case is accepted).
        attribute: String,
        /// What the attribute is for, for a person to read (`"the model
        /// file, such as sphere.3d"`).
        expected: String,
    },
    /// Well-formed, but what it says cannot be drawn (too few curve points,
    /// a zero axis, a far plane before the near one, ...).
    #[error("{span}: {message}")]
    Invalid {
        /// The element (or attribute) whose meaning is refused.
        span: Span,
        /// What is wrong and what was expected, for a person to read.
        message: String,
    },
    /// A file the scene names does not exist.
    #[error("{span}: {what} file not found: {} (expected a file relative to the scene's folder)", path.display())]
    MissingFile {
        /// The attribute that names the file (a `<model>`'s or an
        /// `<input>`'s `file`).
        span: Span,
        /// What kind of file, for the message: `"model"` or
        /// `"included scene"`.
        what: &'static str,
        /// Where the loader looked: the name resolved against the folder
        /// of the file that wrote it.
        path: PathBuf,
    },
    /// `<input>` files include each other in a loop.
    #[error("{span}: include cycle: {}", chain_text(chain))]
    IncludeCycle {
        /// The `<input>` attribute that would enter a file already being
        /// read.
        span: Span,
        /// The files being read when it was met, from the scene file down,
        /// then the file named again, which is also earlier in the list:
        /// the loop runs from there (canonical paths where the files
        /// exist).
        chain: Vec<PathBuf>,
    },
    /// The scene expands (through its includes) to more than its
    /// [`crate::Limits`] allow: refused as soon as the count passes the
    /// budget, before the scene is built.
    #[error(
        "{span}: the scene expands to more than {} {what}: {} counted by here{}{}",
        thousands(*limit),
        thousands(*reached),
        via_text(chain),
        raise_hint(what)
    )]
    TooLarge {
        /// Where the count passed the budget (an `<input>`, a group, a curve).
        span: Span,
        /// What was counted: "model instances", "groups", "curve points", ...
        what: &'static str,
        /// The budget for `what`: the matching field of [`crate::Limits`].
        limit: u64,
        /// The count when it was refused, more than `limit` (an `<input>`
        /// of a file read before adds all it expands to at once, so it can
        /// be far more).
        reached: u64,
        /// The `<input>` elements that led there, outermost first.
        chain: Vec<Span>,
    },
    /// A scene file larger than the budget of bytes to read, refused from
    /// its size before it is read.
    #[error(
        "{}: the scene file is {} bytes, more than the {} bytes a scene may read (expected a scene file under {} MiB)",
        path.display(),
        thousands(*size),
        thousands(*limit),
        limit >> 20
    )]
    FileTooLarge {
        /// The scene file, as its path was given.
        path: PathBuf,
        /// Its size in bytes, as the file system reports it.
        size: u64,
        /// The budget in bytes, [`crate::Limits::max_bytes`].
        limit: u64,
    },
}

/// ` (through a.xml:3:5 → b.xml:2:3)` for the chain of `<input>` spans, or
/// nothing when the count passed in the scene file itself.
fn via_text(chain: &[Span]) -> String {
    if chain.is_empty() {
        return String::new();
    }
    let shown: Vec<String> = chain.iter().map(Span::to_string).collect();
    format!(", through the includes {}", shown.join(" → "))
}

/// What to do about a budget: the flag that raises it, where there is one.
fn raise_hint(what: &str) -> &'static str {
    match what {
        "model instances" | "groups" => {
            " (expected fewer; if the scene is meant to be this large, raise the budget with --max-instances N)"
        }
        _ => " (expected fewer; the budget is fixed, see docs/robustness.md)",
    }
}

/// The chain with paths shown relative to the first file's folder, so it
/// reads `a.xml → b.xml → a.xml`.
fn chain_text(chain: &[PathBuf]) -> String {
    let base = chain.first().and_then(|p| p.parent());
    chain
        .iter()
        .map(|p| {
            base.and_then(|b| p.strip_prefix(b).ok())
                .unwrap_or(p)
                .display()
                .to_string()
        })
        .collect::<Vec<_>>()
        .join(" → ")
}

impl SceneError {
    /// Where in which file the problem is, if it is in a file's contents.
    pub fn span(&self) -> Option<&Span> {
        match self {
            SceneError::Io { .. } | SceneError::FileTooLarge { .. } => None,
            SceneError::Xml { span, .. }
            | SceneError::BadValue { span, .. }
            | SceneError::MissingAttribute { span, .. }
            | SceneError::Invalid { span, .. }
            | SceneError::MissingFile { span, .. }
            | SceneError::IncludeCycle { span, .. }
            | SceneError::TooLarge { span, .. } => Some(span),
        }
    }

    /// The message (without an `error:` prefix, which binaries add) followed
    /// by the source line it points at and a caret
    /// under the column, reading the file named in the span. Binaries print
    /// this; it falls back to the one-line message when the file is gone.
    pub fn render(&self) -> String {
        self.render_with(None)
    }

    /// Like [`SceneError::render`], but with the text of `path` given (for
    /// scenes loaded from a string).
    pub fn render_with(&self, text: Option<(&Path, &str)>) -> String {
        let mut out = self.to_string();
        if let Some(span) = self.span() {
            out.push_str(&snippet(span, text, &Disk));
        }
        out
    }

    /// Like [`SceneError::render`], reading the source line from `source`
    /// (the one the scene was loaded from) instead of the disk.
    pub fn render_from(&self, source: &dyn Source) -> String {
        let mut out = self.to_string();
        if let Some(span) = self.span() {
            out.push_str(&snippet(span, None, source));
        }
        out
    }
}

impl Warning {
    /// `file:line:col: warning: message` with the source line and caret.
    pub fn render(&self) -> String {
        self.render_from(&Disk)
    }

    /// Like [`Warning::render`], reading the source line from `source`
    /// (the one the scene was loaded from) instead of the disk.
    pub fn render_from(&self, source: &dyn Source) -> String {
        format!(
            "{}: warning: {}{}",
            self.span,
            self.message,
            snippet(&self.span, None, source)
        )
    }
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: warning: {}", self.span, self.message)
    }
}

/// `\n  line | source\n       |     ^` for the span, or "" when the line
/// cannot be found.
fn snippet(span: &Span, text: Option<(&Path, &str)>, from: &dyn Source) -> String {
    let owned;
    let source = match text {
        Some((p, t)) if *p == span.file => t,
        _ => match from.read(&span.file) {
            Ok(bytes) => {
                // Decoded as the loader did, so a UTF-16 or Latin-1 line
                // shows as text rather than as raw bytes.
                owned = crate::encoding::decode(&bytes).text;
                &owned
            }
            Err(_) => return String::new(),
        },
    };
    let Some(line) = source.lines().nth((span.line as usize).saturating_sub(1)) else {
        return String::new();
    };
    let line = line.trim_end_matches('\r');
    let number = span.line.to_string();
    let pad = " ".repeat(number.len());
    // Keep tabs as tabs under the caret so it lines up in a terminal.
    let lead: String = line
        .chars()
        .take((span.col as usize).saturating_sub(1))
        .map(|c| if c == '\t' { '\t' } else { ' ' })
        .collect();
    let mut out = String::new();
    let _ = write!(out, "\n{pad} |\n{number} | {line}\n{pad} | {lead}^");
    out
}

//! Parsing a file for editing: its dialect, its repaired text's tree, and
//! the errors that name a place in it. Separate from finding and splicing
//! because every other part starts from a [`Parsed`] file.

use std::ops::Range;

use roxmltree::Document as Xml;

use super::repair::repair;
use crate::{EditError, SourceFile, Stored};

/// A file's dialect, from its root element.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dialect {
    /// The course's `<world>`: transforms inside `<transform>`.
    World,
    /// The 2021 `<scene>`: transforms directly in `<group>`.
    Scene2021,
}

/// A parsed file: the repaired text's tree and the slips repaired.
pub(crate) struct Parsed<'a> {
    pub xml: Xml<'a>,
    pub file: &'a SourceFile,
    pub(super) slips: Vec<Range<usize>>,
}

pub(super) fn at_error(file: &SourceFile, pos: usize, message: impl Into<String>) -> EditError {
    let text = &file.text;
    let pos = pos.min(text.len());
    let line_start = text[..pos].rfind('\n').map_or(0, |i| i + 1);
    EditError::At {
        path: file.path.clone(),
        line: text[..pos].matches('\n').count() as u32 + 1,
        col: text[line_start..pos].chars().count() as u32 + 1,
        message: message.into(),
    }
}

/// Parses `file` for editing, keeping the repaired text in `holder`.
pub(crate) fn parse<'a>(
    file: &'a SourceFile,
    holder: &'a mut String,
) -> Result<Parsed<'a>, EditError> {
    if let Stored::Other(encoding) = file.stored {
        return Err(EditError::Encoding {
            path: file.path.clone(),
            encoding,
        });
    }
    let r = repair(&file.text);
    *holder = r.text;
    let opts = roxmltree::ParsingOptions {
        allow_dtd: true,
        nodes_limit: u32::MAX,
        ..Default::default()
    };
    let xml = Xml::parse_with_options(holder, opts).map_err(|e| {
        let p = e.pos();
        EditError::At {
            path: file.path.clone(),
            line: p.row,
            col: p.col,
            message: format!(
                "cannot edit this file: {e}; the loader may read it through a repair that \
                 moves or drops text (an unquoted value, a misplaced `<?xml …?>`, something \
                 after the root element), which editing does not follow (expected \
                 well-formed XML, quotes around every value)"
            ),
        }
    })?;
    Ok(Parsed {
        xml,
        file,
        slips: r.slips,
    })
}

/// The dialect of a file that parses.
pub(crate) fn dialect(file: &SourceFile) -> Option<Dialect> {
    let mut holder = String::new();
    let p = parse(file, &mut holder).ok()?;
    match p.xml.root_element().tag_name().name() {
        "world" => Some(Dialect::World),
        "scene" => Some(Dialect::Scene2021),
        _ => None,
    }
}

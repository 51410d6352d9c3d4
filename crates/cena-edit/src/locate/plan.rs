//! Turning an [`Edit`] into one text splice: finds the edit's element,
//! builds the replacement text with the splice builders beside it, and
//! refuses an edit that would cut into a repaired slip. Separate from the
//! builders because this is the one place that knows every kind of edit.

use std::path::PathBuf;

use roxmltree::Document as Xml;

use super::attrs::{escape, set_attrs};
use super::find::find;
use super::layout::{insert_child, own_lines};
use super::parse::{at_error, parse};
use super::transform::set_transform;
use crate::{Edit, EditError, SourceFile, Splice};

/// Turns an edit into one splice of the file holding its element.
pub(crate) fn plan(doc: &crate::Document, edit: &Edit) -> Result<Splice, EditError> {
    let file_id = match edit {
        Edit::SetAttr { at, .. } | Edit::Delete { at } | Edit::Duplicate { at } => at.file,
        Edit::SetTransform { group, .. } => group.file,
        Edit::InsertGroup { parent, .. } | Edit::InsertElement { parent, .. } => parent.file,
    };
    let file = doc.files.get(file_id).ok_or_else(|| EditError::NoElement {
        path: PathBuf::from(format!("file #{file_id}")),
        steps: Vec::new(),
    })?;
    let mut holder = String::new();
    let p = parse(file, &mut holder)?;
    let (range, new) = match edit {
        Edit::SetAttr { at, name, value } => {
            let n = find(&p, at)?;
            set_attrs(&p, n, &[(name.as_str(), value.clone())])
        }
        Edit::SetTransform { group, transform } => {
            let n = find(&p, group)?;
            set_transform(&p, n, *transform)?
        }
        Edit::InsertGroup {
            parent,
            index,
            name,
        } => {
            let n = find(&p, parent)?;
            let markup = match name {
                Some(name) => format!("<group name=\"{}\"/>", escape(name, '"')),
                None => "<group/>".to_string(),
            };
            insert_child(&p, n, *index, &markup)
        }
        Edit::InsertElement {
            parent,
            index,
            markup,
        } => {
            let n = find(&p, parent)?;
            check_markup(file, n.range().start, markup)?;
            insert_child(&p, n, *index, markup)
        }
        Edit::Delete { at } => {
            let n = find(&p, at)?;
            if n.parent_element().is_none() {
                return Err(at_error(
                    file,
                    n.range().start,
                    "cannot delete the root element",
                ));
            }
            (own_lines(&p, n.range()), String::new())
        }
        Edit::Duplicate { at } => {
            let n = find(&p, at)?;
            if n.parent_element().is_none() {
                return Err(at_error(
                    file,
                    n.range().start,
                    "cannot duplicate the root element (a file has one)",
                ));
            }
            let lines = own_lines(&p, n.range());
            if lines == n.range() {
                let end = n.range().end;
                (end..end, file.text[n.range()].to_string())
            } else {
                (lines.end..lines.end, file.text[lines].to_string())
            }
        }
    };
    for slip in &p.slips {
        let inside = range.start <= slip.start && slip.end <= range.end;
        if crate::overlaps(&range, slip) && !inside {
            return Err(at_error(
                file,
                slip.start,
                "the edit would cut into text the loader repairs here (a `--` in a comment, a \
                 stray `<>`); fix that slip first",
            ));
        }
    }
    Ok(Splice {
        file: file_id,
        at: range.start,
        old: file.text[range].to_string(),
        new,
    })
}

/// Refuses markup that is not one well-formed element, so an insert can
/// never leave the file unparseable.
fn check_markup(file: &SourceFile, pos: usize, markup: &str) -> Result<(), EditError> {
    match Xml::parse(markup) {
        Ok(x) if x.root().children().count() == 1 => Ok(()),
        _ => Err(at_error(
            file,
            pos,
            format!("cannot insert `{markup}` (expected one well-formed element)"),
        )),
    }
}

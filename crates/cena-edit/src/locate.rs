//! Finding elements in a file's text through roxmltree's source ranges,
//! and turning an [`Edit`] into one text splice.

use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

use roxmltree::{Document as Xml, Node};

use crate::{Edit, EditError, ElemRef, FileId, SourceFile, Splice, StaticTransform, Stored};

/// A file's dialect, from its root element.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dialect {
    /// The course's `<world>`: transforms inside `<transform>`.
    World,
    /// The 2021 `<scene>`: transforms directly in `<group>`.
    Scene2021,
}

/// A file's text with the loader's length-keeping repairs made, and where
/// they were (byte ranges, the same in both texts).
struct Repaired {
    text: String,
    slips: Vec<Range<usize>>,
}

/// Makes the repairs the scene loader makes that keep byte offsets: dashes
/// XML forbids inside a comment become spaces, a stray `<>` two spaces.
fn repair(text: &str) -> Repaired {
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

/// A parsed file: the repaired text's tree and the slips repaired.
pub(crate) struct Parsed<'a> {
    pub xml: Xml<'a>,
    pub file: &'a SourceFile,
    slips: Vec<Range<usize>>,
}

fn at_error(file: &SourceFile, pos: usize, message: impl Into<String>) -> EditError {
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

pub(crate) fn elements<'a, 'i>(n: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    n.children().filter(Node::is_element)
}

pub(crate) fn named(n: Node, name: &str) -> bool {
    n.is_element() && n.tag_name().name().eq_ignore_ascii_case(name)
}

/// The files `file`'s `<input>` elements name, resolved against its folder.
pub(crate) fn includes(file: &SourceFile) -> Vec<PathBuf> {
    let mut holder = String::new();
    let Ok(p) = parse(file, &mut holder) else {
        return Vec::new();
    };
    p.xml
        .descendants()
        .filter(|n| named(*n, "input"))
        .filter_map(|n| n.attribute("file"))
        .map(|f| resolve(&file.path, f))
        .collect()
}

/// An include's file, found as the loader finds it (case and slashes
/// forgiven, [`cena_scene::locate_file`]).
fn resolve(from: &Path, written: &str) -> PathBuf {
    cena_scene::locate_file(from.parent().unwrap_or(Path::new("")), written).path
}

/// The groups of file `id` in the loader's order, its includes' expanded
/// at their places. Each file is parsed once (`memo`): an include used
/// many times is copied, not read again.
pub(crate) fn groups(
    doc: &crate::Document,
    id: FileId,
    chain: &mut Vec<FileId>,
    memo: &mut HashMap<FileId, Vec<ElemRef>>,
) -> Vec<ElemRef> {
    if let Some(done) = memo.get(&id) {
        return done.clone();
    }
    if chain.contains(&id) {
        return Vec::new();
    }
    chain.push(id);
    let file = &doc.files[id];
    let mut holder = String::new();
    let mut out = Vec::new();
    if let Ok(p) = parse(file, &mut holder) {
        let mut w = Walk {
            doc,
            p: &p,
            id,
            chain,
            memo,
        };
        w.walk(p.xml.root_element(), &mut Vec::new(), &mut out);
    }
    chain.pop();
    memo.insert(id, out.clone());
    out
}

/// What [`groups`] carries down one file's tree.
struct Walk<'a, 'p> {
    doc: &'a crate::Document,
    p: &'a Parsed<'p>,
    id: FileId,
    chain: &'a mut Vec<FileId>,
    memo: &'a mut HashMap<FileId, Vec<ElemRef>>,
}

impl Walk<'_, '_> {
    fn walk(&mut self, node: Node, steps: &mut Vec<usize>, out: &mut Vec<ElemRef>) {
        for (i, child) in elements(node).enumerate() {
            steps.push(i);
            if named(child, "group") {
                out.push(ElemRef {
                    file: self.id,
                    steps: steps.clone(),
                });
                self.walk(child, steps, out);
            } else if named(child, "input")
                && let Some(f) = child.attribute("file")
                && let Some(inc) = self.doc.file_id(&resolve(&self.p.file.path, f))
            {
                out.extend(groups(self.doc, inc, self.chain, self.memo));
            }
            steps.pop();
        }
    }
}

/// The element `r` names in a parsed file.
pub(crate) fn find<'a, 'i>(p: &'a Parsed<'i>, r: &ElemRef) -> Result<Node<'a, 'i>, EditError> {
    let mut n = p.xml.root_element();
    for &s in &r.steps {
        n = elements(n).nth(s).ok_or_else(|| EditError::NoElement {
            path: p.file.path.clone(),
            steps: r.steps.clone(),
        })?;
    }
    Ok(n)
}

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

/// Escapes a value for an attribute quoted with `quote`.
pub(crate) fn escape(value: &str, quote: char) -> String {
    let mut out = String::with_capacity(value.len());
    for c in value.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '"' if quote == '"' => out.push_str("&quot;"),
            '\'' if quote == '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// The start tag of `n`: from its `<` to the `>` that closes it.
fn start_tag(p: &Parsed, n: Node) -> Range<usize> {
    let start = n.range().start;
    let end = match n.attributes().next_back() {
        Some(a) => a.range().end,
        None => start + 1 + qname_len(p, n),
    };
    let rest = &p.file.text[end..n.range().end];
    start..end + rest.find('>').map_or(rest.len(), |i| i + 1)
}

fn qname_len(p: &Parsed, n: Node) -> usize {
    let rest = &p.file.text[n.range().start + 1..];
    rest.find(|c: char| c.is_whitespace() || c == '/' || c == '>')
        .unwrap_or(rest.len())
}

/// Sets the attributes `values` of `n`: one splice over its start tag
/// changing only those values (new ones after the last attribute).
fn set_attrs(p: &Parsed, n: Node, values: &[(&str, String)]) -> (Range<usize>, String) {
    let text = &p.file.text;
    let tag = start_tag(p, n);
    let attrs: Vec<_> = n.attributes().collect();
    let quote = attrs
        .last()
        .and_then(|a| text[..a.range_value().start].chars().last())
        .filter(|c| *c == '\'' || *c == '"')
        .unwrap_or('"');
    let spacing = match attrs.as_slice() {
        [.., a, b] => text[a.range().end..b.range().start].to_string(),
        [a] => text[tag.start + 1 + qname_len(p, n)..a.range().start].to_string(),
        [] => " ".to_string(),
    };
    let spacing = if spacing.chars().all(char::is_whitespace) && !spacing.is_empty() {
        spacing
    } else {
        " ".to_string()
    };
    // Replacements inside the tag, in order of position.
    let mut changes: Vec<(Range<usize>, String)> = Vec::new();
    let mut appended = String::new();
    for (name, value) in values {
        match attrs
            .iter()
            .find(|a| a.name() == *name && a.namespace().is_none())
        {
            Some(a) => {
                let q = text[..a.range_value().start]
                    .chars()
                    .last()
                    .filter(|c| *c == '\'' || *c == '"')
                    .unwrap_or('"');
                changes.push((a.range_value(), escape(value, q)));
            }
            None => {
                appended.push_str(&spacing);
                appended.push_str(&format!("{name}={quote}{}{quote}", escape(value, quote)));
            }
        }
    }
    let append_at = attrs
        .last()
        .map_or(tag.start + 1 + qname_len(p, n), |a| a.range().end);
    changes.push((append_at..append_at, appended));
    changes.sort_by_key(|c| c.0.start);
    let mut out = String::new();
    let mut from = tag.start;
    for (r, with) in changes {
        out.push_str(&text[from..r.start]);
        out.push_str(&with);
        from = r.end;
    }
    out.push_str(&text[from..tag.end]);
    (tag, out)
}

/// Whether `n` is a static transform of the kind `kind` names.
fn is_static(n: Node, kind: &str) -> bool {
    named(n, kind) && n.attribute("time").is_none() && elements(n).next().is_none()
}

fn fmt(v: f32) -> String {
    if v == 0.0 { "0".into() } else { format!("{v}") }
}

fn set_transform(
    p: &Parsed,
    group: Node,
    t: StaticTransform,
) -> Result<(Range<usize>, String), EditError> {
    let root = p.xml.root_element().tag_name().name().to_ascii_lowercase();
    let world = root == "world";
    if !named(group, "group") {
        return Err(at_error(
            p.file,
            group.range().start,
            format!("expected a <group>, found <{}>", group.tag_name().name()),
        ));
    }
    let finite = match t {
        StaticTransform::Translate(v) | StaticTransform::Scale(v) => v.is_finite(),
        StaticTransform::Rotate { angle_deg, axis } => angle_deg.is_finite() && axis.is_finite(),
    };
    if !finite {
        return Err(at_error(
            p.file,
            group.range().start,
            format!("{t:?} is not finite (expected finite numbers, as the loader requires)"),
        ));
    }
    let (kind, values): (&str, Vec<(&str, String)>) = match t {
        StaticTransform::Translate(v) => (
            "translate",
            vec![("x", fmt(v.x)), ("y", fmt(v.y)), ("z", fmt(v.z))],
        ),
        StaticTransform::Scale(v) => (
            "scale",
            vec![("x", fmt(v.x)), ("y", fmt(v.y)), ("z", fmt(v.z))],
        ),
        StaticTransform::Rotate { angle_deg, axis } => {
            let names = if world {
                ["x", "y", "z"]
            } else {
                ["axisX", "axisY", "axisZ"]
            };
            (
                "rotate",
                vec![
                    ("angle", fmt(angle_deg)),
                    (names[0], fmt(axis.x)),
                    (names[1], fmt(axis.y)),
                    (names[2], fmt(axis.z)),
                ],
            )
        }
    };
    let holder = if world {
        elements(group).find(|c| named(*c, "transform"))
    } else {
        Some(group)
    };
    if let Some(h) = holder
        && let Some(existing) = elements(h).find(|c| is_static(*c, kind))
    {
        return Ok(set_attrs(p, existing, &values));
    }
    let attrs: String = values
        .iter()
        .map(|(n, v)| format!(" {n}=\"{v}\""))
        .collect();
    let markup = format!("<{kind}{attrs}/>");
    let is_transform = |c: Node| ["translate", "rotate", "scale"].iter().any(|k| named(c, k));
    let index_in = |h: Node| -> usize {
        let kids: Vec<Node> = elements(h).collect();
        let leading = kids.iter().take_while(|c| is_transform(**c)).count();
        match kind {
            "translate" => 0,
            "rotate" => kids[..leading]
                .iter()
                .rposition(|c| named(*c, "translate"))
                .map_or(0, |i| i + 1),
            _ => leading,
        }
    };
    Ok(match holder {
        Some(h) => insert_child(p, h, index_in(h), &markup),
        None => insert_child(p, group, 0, &format!("<transform>{markup}</transform>")),
    })
}

/// The file's line end: CRLF when it has one.
fn newline(text: &str) -> &'static str {
    if text.contains("\r\n") { "\r\n" } else { "\n" }
}

/// The whitespace before `pos` on its line, if only whitespace precedes it.
fn indent_of(text: &str, pos: usize) -> Option<&str> {
    let start = text[..pos].rfind('\n').map_or(0, |i| i + 1);
    let ws = &text[start..pos];
    ws.chars().all(|c| c == ' ' || c == '\t').then_some(ws)
}

/// One level of the file's indentation: the root's first child's, else two
/// spaces.
fn indent_unit(p: &Parsed) -> String {
    let text = &p.file.text;
    for c in p.xml.descendants().filter(Node::is_element) {
        let Some(parent) = c.parent_element() else {
            continue;
        };
        let (Some(ci), Some(pi)) = (
            indent_of(text, c.range().start),
            indent_of(text, parent.range().start),
        ) else {
            continue;
        };
        if ci.len() > pi.len() && ci.starts_with(pi) {
            return ci[pi.len()..].to_string();
        }
    }
    "  ".to_string()
}

/// `range` widened to its whole lines when the element stands alone on
/// them (only whitespace before it and after it on its lines).
fn own_lines(p: &Parsed, range: Range<usize>) -> Range<usize> {
    let text = &p.file.text;
    let Some(ws) = indent_of(text, range.start) else {
        return range;
    };
    let after = &text[range.end..];
    let line_end = after.find('\n').map_or(text.len(), |i| range.end + i + 1);
    if !text[range.end..line_end].trim().is_empty() {
        return range;
    }
    range.start - ws.len()..line_end
}

/// Inserts `markup` as element child `index` of `parent` (at the end when
/// past the last), following the file's indentation: on its own line when
/// the parent's children are, inline when they are inline.
fn insert_child(p: &Parsed, parent: Node, index: usize, markup: &str) -> (Range<usize>, String) {
    let text = &p.file.text;
    let nl = newline(text);
    let kids: Vec<Node> = elements(parent).collect();
    let parent_indent = indent_of(text, parent.range().start).unwrap_or("");
    let unit = indent_unit(p);
    if let Some(&before) = kids.get(index) {
        let at = before.range().start;
        return match indent_of(text, at) {
            Some(ws) => (at - ws.len()..at - ws.len(), format!("{ws}{markup}{nl}")),
            None => (at..at, markup.to_string()),
        };
    }
    if let Some(&last) = kids.last() {
        let at = last.range().end;
        return match indent_of(text, last.range().start) {
            Some(ws) => (at..at, format!("{nl}{ws}{markup}")),
            None => (at..at, markup.to_string()),
        };
    }
    // No element children: inside the parent, one level in.
    let tag = start_tag(p, parent);
    let self_closing = text[..tag.end].ends_with("/>");
    let inline = indent_of(text, parent.range().start).is_none();
    if self_closing {
        let slash = text[..tag.end - 2].trim_end().len();
        let name = &text[parent.range().start + 1..parent.range().start + 1 + qname_len(p, parent)];
        let body = if inline {
            format!(">{markup}</{name}>")
        } else {
            format!(">{nl}{parent_indent}{unit}{markup}{nl}{parent_indent}</{name}>")
        };
        return (slash..tag.end, body);
    }
    // The end tag may carry spaces (`</group >`): find its `</`.
    let end_tag = text[tag.end..parent.range().end]
        .rfind("</")
        .map_or(parent.range().end, |i| tag.end + i);
    let inner = tag.end..end_tag;
    let inner_text = &text[inner.clone()];
    if inline {
        return (inner.end..inner.end, markup.to_string());
    }
    if inner_text.trim().is_empty() && !inner_text.contains('\n') {
        return (
            inner.clone(),
            format!("{nl}{parent_indent}{unit}{markup}{nl}{parent_indent}"),
        );
    }
    // Text or comments only, over lines: after the start tag's line.
    let at = tag.end;
    (at..at, format!("{nl}{parent_indent}{unit}{markup}"))
}

//! Finding elements in a parsed file: the element an [`ElemRef`] names,
//! the files a file's `<input>`s include, and every `<group>` in the
//! scene loader's order. Separate from planning edits because viewing
//! (the group list, queries) needs these without changing anything.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use roxmltree::Node;

use super::parse::{Parsed, parse};
use crate::{EditError, ElemRef, FileId, SourceFile};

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

//! Building the scene's node arena from the files read: each file was read
//! once into a [`Template`] (its groups, and a slot for each `<input>`),
//! and is copied in here as often as it is included. By now the loader has
//! counted what this expands to and checked it against the budget, so the
//! arena is allocated once at its final size.

use crate::color_state::ColorState;
use crate::loader::{Entry, Template};
use crate::model::{Node, NodeId, Span};

/// The scene's nodes (in document order, includes spliced in), its root
/// nodes and the 2021 colour state with document-wide keys. `templates`
/// ends with the scene file's; `groups` is how many nodes that makes.
pub(crate) fn expand(
    mut templates: Vec<Template>,
    groups: u64,
) -> (Vec<Node>, Vec<NodeId>, ColorState) {
    if let [only] = &mut templates[..]
        && only.entries.iter().all(|e| matches!(e, Entry::Node(_)))
    {
        return in_place(only);
    }
    // How often each file is spliced in: a file's template comes after
    // those of the files it includes (it is finished after them), so one
    // pass from the scene file down adds up every path.
    let mut uses = vec![0u64; templates.len()];
    if let Some(last) = uses.last_mut() {
        *last = 1;
    }
    for t in (0..templates.len()).rev() {
        for e in &templates[t].entries {
            if let Entry::Include { template, .. } = e {
                uses[*template as usize] = uses[*template as usize].saturating_add(uses[t]);
            }
        }
    }
    let mut out = Arena {
        nodes: Vec::with_capacity(usize::try_from(groups).unwrap_or(0)),
        roots: Vec::new(),
        colors: ColorState::default(),
        uses,
    };
    if let Some(root) = templates.len().checked_sub(1) {
        out.splice(&mut templates, root, None, &mut Vec::new());
    }
    (out.nodes, out.roots, out.colors)
}

/// A scene file that includes nothing: its entries are its nodes, in
/// place (a flat scene of a million groups is never held twice), with
/// their ids already the arena's.
fn in_place(only: &mut Template) -> (Vec<Node>, Vec<NodeId>, ColorState) {
    let mut nodes: Vec<Node> = std::mem::take(&mut only.entries)
        .into_iter()
        .filter_map(|e| match e {
            Entry::Node(n) => Some(n),
            Entry::Include { .. } => None,
        })
        .collect();
    let mut roots = Vec::new();
    for i in 0..nodes.len() {
        let id = NodeId(i as u32);
        match nodes[i].parent {
            Some(p) if (p.0 as usize) < i => nodes[p.0 as usize].children.push(id),
            _ => roots.push(id),
        }
    }
    let mut colors = ColorState::default();
    colors.splice(&only.colors, &[], |local| local);
    (nodes, roots, colors)
}

struct Arena {
    nodes: Vec<Node>,
    roots: Vec<NodeId>,
    colors: ColorState,
    /// Splices of each template still to come; at the last one its nodes
    /// are moved instead of copied (the scene file's always, so a flat
    /// scene is never held twice).
    uses: Vec<u64>,
}

impl Arena {
    /// Copies template `t` in under `parent`; `prefix` holds the offsets of
    /// the `<input>`s that lead here.
    fn splice(
        &mut self,
        templates: &mut [Template],
        t: usize,
        parent: Option<NodeId>,
        prefix: &mut Vec<u32>,
    ) {
        self.uses[t] = self.uses[t].saturating_sub(1);
        let last = self.uses[t] == 0;
        let mut owned = if last {
            std::mem::take(&mut templates[t].entries)
        } else {
            Vec::new()
        };
        let len = if last {
            owned.len()
        } else {
            templates[t].entries.len()
        };
        // Entry ids of this file to ids in the arena.
        let mut ids = vec![NodeId(0); len];
        for i in 0..len {
            let entry = if last {
                // A placeholder that allocates nothing; never read again.
                std::mem::replace(
                    &mut owned[i],
                    Entry::Include {
                        template: u32::MAX,
                        parent: None,
                        offset: 0,
                        span: Span::default(),
                    },
                )
            } else {
                match &templates[t].entries[i] {
                    Entry::Node(n) => Entry::Node(n.clone()),
                    Entry::Include {
                        template,
                        parent,
                        offset,
                        ..
                    } => Entry::Include {
                        template: *template,
                        parent: *parent,
                        offset: *offset,
                        span: Span::default(),
                    },
                }
            };
            match entry {
                Entry::Node(mut node) => {
                    let p = node.parent.map(|local| ids[local.0 as usize]).or(parent);
                    let id = NodeId(self.nodes.len() as u32);
                    node.parent = p;
                    self.nodes.push(node);
                    match p {
                        Some(p) => self.nodes[p.0 as usize].children.push(id),
                        None => self.roots.push(id),
                    }
                    ids[i] = id;
                }
                Entry::Include {
                    template,
                    parent: local,
                    offset,
                    ..
                } => {
                    let p = local.map(|l| ids[l.0 as usize]).or(parent);
                    prefix.push(offset);
                    self.splice(templates, template as usize, p, prefix);
                    prefix.pop();
                }
            }
        }
        self.colors
            .splice(&templates[t].colors, prefix, |local| ids[local.0 as usize]);
    }
}

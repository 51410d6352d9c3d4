//! Random edit sequences in both dialects: after each sequence the saved
//! file reloads (through cena_scene) to the edited model, and undoing
//! every edit gives back the original bytes.

mod common;

use cena_edit::{Document, Edit, StaticTransform};
use cena_scene::{NodeId, Transform};
use common::{load, write};
use glam::Vec3;
use proptest::prelude::*;

/// The test's own model of the groups: what the file should load to.
#[derive(Debug, Clone, PartialEq)]
struct G {
    name: Option<String>,
    translate: Option<Vec3>,
    kids: Vec<G>,
}

/// The paths (child indices) of every group, in preorder.
fn paths(gs: &[G], prefix: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
    for (i, g) in gs.iter().enumerate() {
        prefix.push(i);
        out.push(prefix.clone());
        paths(&g.kids, prefix, out);
        prefix.pop();
    }
}

fn at<'a>(gs: &'a mut [G], path: &[usize]) -> &'a mut G {
    let g = &mut gs[path[0]];
    if path.len() == 1 {
        g
    } else {
        at(&mut g.kids, &path[1..])
    }
}

/// (name, parent, transforms) per node, in the loader's order.
fn flat(
    gs: &[G],
    parent: Option<u32>,
    out: &mut Vec<(Option<String>, Option<NodeId>, Vec<Transform>)>,
) {
    for g in gs {
        let me = out.len() as u32;
        out.push((
            g.name.clone(),
            parent.map(NodeId),
            g.translate.map(Transform::Translate).into_iter().collect(),
        ));
        flat(&g.kids, Some(me), out);
    }
}

#[derive(Debug, Clone)]
enum Op {
    Translate(usize, [i16; 3]),
    Name(usize, usize),
    Insert(usize),
    Delete(usize),
}

const NAMES: [&str; 5] = ["a", "b & c", "<q>", "it's", "say \"hi\""];

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        (0..16usize, any::<[i16; 3]>()).prop_map(|(g, v)| Op::Translate(g, v)),
        (0..16usize, 0..NAMES.len()).prop_map(|(g, n)| Op::Name(g, n)),
        (0..16usize).prop_map(Op::Insert),
        (0..16usize).prop_map(Op::Delete),
    ]
}

const WORLD: &str = "<?xml version=\"1.0\"?>\n<!-- kept -->\n<world>\n  <group name=\"a\">\n    <transform><translate x=\"1\" y=\"0\" z=\"0\"/></transform>\n    <group/>\n  </group>\n  <group>\n  </group>\n</world>\n";
const SCENE: &str = "<scene>\r\n\t<group name='a'>\r\n\t\t<translate x='1' y='0' z='0'/>\r\n\t\t<group>\r\n\t\t</group>\r\n\t</group>\r\n\t<group></group>\r\n</scene>\r\n";

fn start() -> Vec<G> {
    let leaf = |name: Option<&str>, t: Option<Vec3>, kids| G {
        name: name.map(str::to_string),
        translate: t,
        kids,
    };
    vec![
        leaf(Some("a"), Some(Vec3::X), vec![leaf(None, None, vec![])]),
        leaf(None, None, vec![]),
    ]
}

fn run(text: &str, ops: &[Op]) {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "s.xml", text);
    let mut doc = Document::load(&path).unwrap();
    let mut model = start();
    let mut applied = 0;
    for op in ops {
        let mut all = Vec::new();
        paths(&model, &mut Vec::new(), &mut all);
        let groups = doc.groups();
        assert_eq!(groups.len(), all.len());
        let pick = |i: usize| (!all.is_empty()).then(|| i % all.len());
        let edit = match *op {
            Op::Translate(i, v) => {
                let Some(i) = pick(i) else { continue };
                let v = Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32) / 4.0;
                at(&mut model, &all[i]).translate = Some(v);
                Edit::SetTransform {
                    group: groups[i].clone(),
                    transform: StaticTransform::Translate(v),
                }
            }
            Op::Name(i, n) => {
                let Some(i) = pick(i) else { continue };
                at(&mut model, &all[i]).name = Some(NAMES[n].to_string());
                Edit::SetAttr {
                    at: groups[i].clone(),
                    name: "name".into(),
                    value: NAMES[n].into(),
                }
            }
            Op::Insert(i) => {
                let new = G {
                    name: None,
                    translate: None,
                    kids: vec![],
                };
                let i = i % (all.len() + 1);
                let parent = if i == all.len() {
                    model.push(new);
                    Document::root(0)
                } else {
                    at(&mut model, &all[i]).kids.push(new);
                    groups[i].clone()
                };
                Edit::InsertGroup {
                    parent,
                    index: usize::MAX,
                    name: None,
                }
            }
            Op::Delete(i) => {
                let Some(i) = pick(i) else { continue };
                let p = &all[i];
                match p.split_last() {
                    Some((last, [])) => {
                        model.remove(*last);
                    }
                    Some((last, up)) => {
                        at(&mut model, up).kids.remove(*last);
                    }
                    None => unreachable!("paths are never empty"),
                }
                Edit::Delete {
                    at: groups[i].clone(),
                }
            }
        };
        doc.apply(edit)
            .unwrap_or_else(|e| panic!("{e}\n{}", doc.files()[0].text()));
        applied += 1;
    }
    doc.save().unwrap();
    let scene = load(&path);
    let got: Vec<_> = scene
        .nodes
        .iter()
        .map(|n| {
            (
                n.name.as_deref().map(str::to_string),
                n.parent,
                n.transforms.to_vec(),
            )
        })
        .collect();
    let mut want = Vec::new();
    flat(&model, None, &mut want);
    assert_eq!(got, want, "{}", doc.files()[0].text());
    if text.contains("\r\n") {
        let t = doc.files()[0].text();
        assert_eq!(
            t.matches('\n').count(),
            t.matches("\r\n").count(),
            "CRLF kept"
        );
    }
    for _ in 0..applied {
        doc.undo().unwrap();
    }
    assert!(!doc.can_undo());
    assert_eq!(doc.files()[0].text(), text);
    doc.save().unwrap();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn random_edits_reload_to_the_model_in_the_course_dialect(ops in prop::collection::vec(op(), 0..24)) {
        run(WORLD, &ops);
    }

    #[test]
    fn random_edits_reload_to_the_model_in_the_2021_dialect(ops in prop::collection::vec(op(), 0..24)) {
        run(SCENE, &ops);
    }
}

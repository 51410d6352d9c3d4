//! The modules of cena-render import each other without a circle, and
//! `SceneRenderer` is made of components (issue 18): `renderer.rs` uses
//! its components, none of them reaches back, and no file but
//! `renderer.rs` adds methods to `SceneRenderer`. Read from the source
//! text: every `crate::module` named outside `#[cfg(test)]` code is an
//! edge.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Module name → the modules its non-test code names as `crate::x`.
fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut modules = BTreeMap::new();
    for entry in std::fs::read_dir(&src).expect("src is readable") {
        let path = entry.expect("directory entry").path();
        if path.extension().is_none_or(|e| e != "rs") {
            continue;
        }
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        if name == "lib" {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("source is readable");
        // Test modules may use anything; they sit at the end of a file.
        let code = text.split("#[cfg(test)]").next().unwrap_or("");
        modules.insert(name, uses(code));
    }
    let names: BTreeSet<String> = modules.keys().cloned().collect();
    for used in modules.values_mut() {
        used.retain(|m| names.contains(m));
    }
    for (name, used) in &mut modules {
        used.remove(name);
    }
    modules
}

/// The `x` of every `crate::x` in `code`, and of `use crate::{x, y::z}`.
fn uses(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    for (i, _) in code.match_indices("crate::") {
        let rest = &code[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // Top-level names of the group, up to its matching `}`: after
            // the `{` or a `,` at depth 1.
            let mut depth = 1;
            let mut start = true;
            for (j, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' => {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    ',' if depth == 1 => start = true,
                    c if start && depth == 1 && !c.is_whitespace() => {
                        out.insert(ident(&group[j..]));
                        start = false;
                    }
                    _ => {}
                }
            }
        } else {
            out.insert(ident(rest));
        }
    }
    out.retain(|m| !m.is_empty());
    out
}

/// A circle in `g`, as the list of modules round it, if there is one.
fn find_cycle(g: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    let mut mark: BTreeMap<&str, Mark> = g.keys().map(|k| (k.as_str(), Mark::New)).collect();
    fn visit<'a>(
        n: &'a str,
        g: &'a BTreeMap<String, BTreeSet<String>>,
        mark: &mut BTreeMap<&'a str, Mark>,
        path: &mut Vec<&'a str>,
    ) -> Option<Vec<String>> {
        mark.insert(n, Mark::Open);
        path.push(n);
        for m in g.get(n).into_iter().flatten() {
            match mark.get(m.as_str()).copied() {
                Some(Mark::Open) => {
                    let from = path.iter().position(|p| *p == m.as_str()).unwrap_or(0);
                    let mut cycle: Vec<String> =
                        path[from..].iter().map(|s| s.to_string()).collect();
                    cycle.push(m.clone());
                    return Some(cycle);
                }
                Some(Mark::New) => {
                    if let Some(c) = visit(m, g, mark, path) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        path.pop();
        mark.insert(n, Mark::Done);
        None
    }
    let keys: Vec<&str> = g.keys().map(String::as_str).collect();
    for k in keys {
        if mark[k] == Mark::New {
            let mut path = Vec::new();
            if let Some(c) = visit(k, g, &mut mark, &mut path) {
                return Some(c);
            }
        }
    }
    None
}

#[test]
fn the_modules_import_each_other_without_a_circle() {
    let g = graph();
    assert!(
        g.len() > 15,
        "read only {} modules: {:?}",
        g.len(),
        g.keys()
    );
    // The reading finds the edges it must (the renderer uses its
    // components and the culling maths).
    assert!(g["renderer"].contains("draw"), "{:?}", g["renderer"]);
    assert!(g["renderer"].contains("cull"), "{:?}", g["renderer"]);
    let users: Vec<&String> = g
        .iter()
        .filter(|(_, used)| used.contains("renderer"))
        .map(|(name, _)| name)
        .collect();
    // Only the public wrappers round it may name the renderer.
    assert_eq!(users, ["offscreen"], "modules that use renderer");
    if let Some(cycle) = find_cycle(&g) {
        let edges: Vec<String> = g
            .iter()
            .map(|(k, v)| {
                format!(
                    "{k} -> {}",
                    v.iter().cloned().collect::<Vec<_>>().join(", ")
                )
            })
            .collect();
        panic!(
            "cena-render's modules import in a circle: {}\n\nthe graph:\n{}",
            cycle.join(" -> "),
            edges.join("\n")
        );
    }
}

#[test]
fn the_cycle_finder_finds_a_planted_circle() {
    let mut g = BTreeMap::new();
    g.insert("a".to_string(), BTreeSet::from(["b".to_string()]));
    g.insert("b".to_string(), BTreeSet::from(["c".to_string()]));
    g.insert("c".to_string(), BTreeSet::from(["a".to_string()]));
    g.insert("d".to_string(), BTreeSet::new());
    let cycle = find_cycle(&g).expect("a circle");
    assert_eq!(cycle, ["a", "b", "c", "a"]);
    g.get_mut("c").unwrap().clear();
    assert_eq!(find_cycle(&g), None);
    assert_eq!(
        uses("use crate::{frame::{Frame, X}, gpu::Gpu};\nlet x = crate::cull::f();"),
        BTreeSet::from(["frame".into(), "gpu".into(), "cull".into()])
    );
}

/// Each source file's text, by module name.
fn sources() -> Vec<(String, String)> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out = Vec::new();
    for entry in std::fs::read_dir(&src).expect("src is readable") {
        let path = entry.expect("directory entry").path();
        if path.extension().is_some_and(|e| e == "rs") {
            let name = path.file_stem().unwrap().to_string_lossy().into_owned();
            out.push((name, std::fs::read_to_string(&path).expect("readable")));
        }
    }
    out
}

#[test]
fn only_renderer_rs_adds_methods_to_scene_renderer() {
    let with_impl: Vec<String> = sources()
        .into_iter()
        .filter(|(_, text)| text.contains("impl SceneRenderer"))
        .map(|(name, _)| name)
        .collect();
    assert_eq!(with_impl, ["renderer"]);
    let (_, text) = sources()
        .into_iter()
        .find(|(name, _)| name == "renderer")
        .expect("renderer.rs");
    assert_eq!(
        text.matches("impl SceneRenderer").count(),
        1,
        "one impl block"
    );
    // Its fields are private: the struct's body has no `pub` field.
    let body = text
        .split("pub struct SceneRenderer {")
        .nth(1)
        .and_then(|rest| rest.split("\n}").next())
        .expect("the struct");
    assert!(
        !body.contains("pub"),
        "SceneRenderer has a public field:{body}"
    );
}

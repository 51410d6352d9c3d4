//! Reading a file (the scene or an include) and assembling the pieces both
//! dialects produce into one [`Scene`].

use std::path::{Path, PathBuf};

use crate::animation::AnimationTables;
use crate::common::{DEFAULT_WINDOW, WINDOW_2021};
use crate::error::SceneError;
use crate::loader::{Cx, LoadOptions, Loader, XNode, tag};
use crate::model::{Camera, Dialect, Light, NodeId, Scene, Skybox, Span, Window};
use crate::xml::{self, SourceText};
use crate::{repair, scene2021, world};

/// What the root element's children said, before defaults are filled in.
#[derive(Default)]
pub(crate) struct Parts {
    pub window: Option<Window>,
    pub camera: Option<Camera>,
    pub lights: Vec<Light>,
    pub skybox: Option<Skybox>,
    pub roots: Vec<NodeId>,
}

/// Loads the scene whose text is `src`.
pub(crate) fn load_source(
    src: SourceText,
    opts: &LoadOptions,
    mut warnings: Vec<crate::Warning>,
) -> Result<Scene, SceneError> {
    let mut l = Loader::new(*opts);
    l.warnings.append(&mut warnings);
    l.note_source(&src.path);
    l.include_chain.push(include_key(&src.path));
    let (repaired, mut w) = repair::repair(&src);
    l.warnings.append(&mut w);
    let mut spare = String::new();
    let doc = xml::parse_forgiving(&src, &repaired, &mut spare, &mut l.warnings)?;
    let mut parts = Parts::default();
    let root = doc.root_element();
    let dialect = {
        let mut cx = Cx::new(&mut l, &src);
        match tag(root).as_str() {
            "world" => {
                world::world(&mut cx, root, &mut parts)?;
                Dialect::World
            }
            "scene" => {
                scene2021::scene(&mut cx, root, &mut parts)?;
                Dialect::Scene2021
            }
            other => return Err(bad_root(&cx, root, other)),
        }
    };
    let camera = parts.camera.unwrap_or(match dialect {
        Dialect::World => Camera::WORLD_DEFAULT,
        Dialect::Scene2021 => Camera::ORBIT_2021,
    });
    let window = parts.window.unwrap_or(match dialect {
        Dialect::World => DEFAULT_WINDOW,
        Dialect::Scene2021 => WINDOW_2021,
    });
    std::mem::take(&mut l.colors).apply(&mut l.nodes, parts.skybox.is_some());
    let animation = AnimationTables::build(&l.nodes);
    Ok(Scene {
        dialect,
        source: src.path.clone(),
        window,
        camera,
        lights: parts.lights,
        nodes: l.nodes,
        roots: parts.roots,
        meshes: l.meshes,
        textures: l.textures,
        skybox: parts.skybox,
        warnings: l.warnings,
        animation,
        sources: l.sources,
    })
}

fn bad_root(cx: &Cx, root: XNode, found: &str) -> SceneError {
    SceneError::Invalid {
        span: cx.span(root),
        message: format!("the root element is <{found}> (expected <world> or <scene>)"),
    }
}

/// The key that identifies a file in the include chain: its canonical path
/// where it exists, so `./a.xml` and `a.xml` are the same file.
fn include_key(path: &Path) -> PathBuf {
    std::fs::canonicalize(path).unwrap_or_else(|_| crate::loader::normalize(path))
}

/// `<input file="other.xml"/>`: reads the other scene and splices its
/// top-level groups under `parent`. Returns the new top-level nodes.
pub(crate) fn include(
    cx: &mut Cx,
    n: XNode,
    parent: Option<NodeId>,
) -> Result<Vec<NodeId>, SceneError> {
    cx.known_attrs(n, &["file"]);
    let file = cx.required(n, "file", "the scene file to include, such as planet.xml")?;
    if file.value().trim().is_empty() {
        return Err(cx.bad_value(&file, "the scene file to include, such as planet.xml"));
    }
    let path = cx.locate(&file);
    let span = cx.attr_span(&file);
    let bytes = read_include(cx, n, &path, span.clone())?;
    cx.l.enter_include(include_key(&path), &span)?;
    cx.l.note_source(&path);
    let mut warnings = Vec::new();
    let src = SourceText::decode(&path, &bytes, &mut warnings);
    cx.l.warnings.append(&mut warnings);
    cx.l.input_offsets.push(n.range().start as u32);
    let result = include_source(cx.l, &src, parent);
    cx.l.input_offsets.pop();
    cx.l.include_chain.pop();
    result
}

/// The bytes of an included file; a missing file, a folder or an
/// unreadable file is an error at the `<input>` that names it.
fn read_include(cx: &Cx, n: XNode, path: &Path, span: Span) -> Result<Vec<u8>, SceneError> {
    if path.is_dir() {
        return Err(SceneError::Invalid {
            span: cx.span(n),
            message: format!(
                "<input> names the folder {} (expected a scene file, such as {}/planet.xml)",
                path.display(),
                path.display()
            ),
        });
    }
    std::fs::read(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => SceneError::MissingFile {
            span,
            what: "included scene",
            path: path.to_path_buf(),
        },
        _ => SceneError::Invalid {
            span: cx.span(n),
            message: format!(
                "cannot read the included scene file {}: {e} (expected a readable scene file)",
                path.display()
            ),
        },
    })
}

fn include_source(
    l: &mut Loader,
    src: &SourceText,
    parent: Option<NodeId>,
) -> Result<Vec<NodeId>, SceneError> {
    let (repaired, mut w) = repair::repair(src);
    l.warnings.append(&mut w);
    let mut spare = String::new();
    let doc = xml::parse_forgiving(src, &repaired, &mut spare, &mut l.warnings)?;
    let root = doc.root_element();
    let mut cx = Cx::new(l, src);
    let name = tag(root);
    if name != "scene" && name != "world" {
        return Err(bad_root(&cx, root, &name));
    }
    cx.known_attrs(root, &[]);
    let mut groups = Vec::new();
    for c in cx.children(root) {
        if matches!(tag(c).as_str(), "group" | "input") {
            groups.push(c);
        } else {
            let span = cx.span(c);
            let what = c.tag_name().name().to_string();
            cx.warn(
                span,
                format!(
                    "<{what}> in an included file ignored (only its groups and includes are used)"
                ),
            );
        }
    }
    if name == "world" {
        world::groups_of(&mut cx, groups, parent)
    } else {
        scene2021::groups_of(&mut cx, groups, parent)
    }
}

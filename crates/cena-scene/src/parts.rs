//! Reading a file (the scene or an include) and assembling the pieces both
//! dialects produce into one [`Scene`].

use std::path::{Path, PathBuf};
use std::sync::Arc;

use cena_source::Source;

use crate::animation::AnimationTables;
use crate::common::{DEFAULT_WINDOW, WINDOW_2021};
use crate::error::SceneError;
use web_time::Instant;

use crate::limits::{Limits, LoadStats};
use crate::loader::{Cx, Entry, LoadOptions, Loader, Template, XNode, tag};
use crate::model::{Camera, Dialect, Light, NodeId, Scene, Skybox, Span, Window};
use crate::xml::{self, SourceText};
use crate::{chunked, repair, scene2021, world};

/// What the root element's children said, before defaults are filled in.
#[derive(Default)]
pub(crate) struct Parts {
    pub window: Option<Window>,
    pub camera: Option<Camera>,
    pub lights: Vec<Light>,
    pub skybox: Option<Skybox>,
}

/// Loads the scene whose text is `src`, reading its includes and checking
/// the files it names in `source`.
pub(crate) fn load_source(
    source: Arc<dyn Source>,
    src: SourceText,
    opts: &LoadOptions,
    limits: &Limits,
    mut warnings: Vec<crate::Warning>,
    stats: &mut LoadStats,
) -> Result<Scene, SceneError> {
    let parse_start = Instant::now();
    let mut l = Loader::new(*opts, *limits, source);
    l.warnings.append(&mut warnings);
    l.bytes_read = src.text.len() as u64;
    l.note_source(&src.path);
    l.include_chain.push(include_key(l.source(), &src.path));
    // A big file's check for repairs runs beside the scan for its
    // children, which then is of the file as read: nearly always what is
    // parsed, since the repairs are seldom needed; when they change the
    // text, the repaired text is scanned instead. (One thread where there
    // is one, as in a browser.)
    let (repaired, scanned) = if chunked::worth_chunking(&src.text) && chunked::two_threads() {
        let (may, scanned) = std::thread::scope(|s| {
            let may = s.spawn(|| repair::may_repair(&src.text));
            let scanned = chunked::outline(&src.text);
            (may.join().unwrap_or(true), scanned)
        });
        let repaired = may
            .then(|| repaired_anyway(&src, &mut l.warnings))
            .flatten();
        (repaired, Some(scanned))
    } else {
        (repaired_text(&src, &mut l.warnings), None)
    };
    let text = repaired.as_deref().unwrap_or(&src.text);
    let outlined = match (&repaired, scanned) {
        (None, Some(scanned)) => scanned,
        _ => chunked::outline(text),
    };
    let skeleton = outlined.as_ref().and_then(chunked::Outline::parse_skeleton);
    let outline = outlined.as_ref().filter(|_| skeleton.is_some());
    let mut spare = String::new();
    let doc = match skeleton {
        Some(d) => d,
        None => xml::parse_forgiving(&src, text, &mut spare, &mut l.warnings)?,
    };
    let mut parts = Parts::default();
    let root = doc.root_element();
    let read = {
        let mut cx = Cx::new(&mut l, &src);
        match &*tag(root) {
            "world" => world::world(&mut cx, root, outline, &mut parts).map(|()| Dialect::World),
            "scene" => {
                scene2021::scene(&mut cx, root, outline, &mut parts).map(|()| Dialect::Scene2021)
            }
            other => Err(bad_root(&cx, root, other)),
        }
    };
    let dialect = match outline {
        Some(o) => o.finish(&src, text, read)?,
        None => read?,
    };
    let camera = parts.camera.unwrap_or(match dialect {
        Dialect::World => Camera::WORLD_DEFAULT,
        Dialect::Scene2021 => Camera::ORBIT_2021,
    });
    let window = parts.window.unwrap_or(match dialect {
        Dialect::World => DEFAULT_WINDOW,
        Dialect::Scene2021 => WINDOW_2021,
    });
    // The DOM and the text go before the scene is built: only the files'
    // templates are left to copy.
    drop(doc);
    drop(outlined);
    drop(spare);
    drop(repaired);
    let source = src.path.clone();
    drop(src);
    let build_start = Instant::now();
    stats.parse = build_start - parse_start;
    l.templates.push(Template {
        entries: std::mem::take(&mut l.entries),
        colors: std::mem::take(&mut l.colors),
        counts: l.total,
    });
    let (mut nodes, mut roots, colors) = crate::expand::expand(l.templates, l.total.groups);
    // Grown by doubling while the file was read: up to half of each is slack.
    nodes.shrink_to_fit();
    roots.shrink_to_fit();
    colors.apply(&mut nodes, parts.skybox.is_some(), &mut l.materials);
    let animation = AnimationTables::build(&nodes);
    stats.build = build_start.elapsed();
    stats.files = l.sources.len();
    stats.bytes = l.bytes_read;
    stats.groups = l.total.groups;
    stats.instances = l.total.instances;
    Ok(Scene {
        id: crate::model::SceneId::new(),
        dialect,
        source,
        window,
        camera,
        lights: parts.lights,
        nodes,
        roots,
        meshes: l.meshes,
        textures: l.textures,
        skybox: parts.skybox,
        warnings: l.warnings,
        animation,
        sources: l.sources,
    })
}

/// The text to parse: `None` when the repairs changed nothing, so the
/// file's own text is parsed and a big file is not held twice.
fn repaired_text(src: &SourceText, warnings: &mut Vec<crate::Warning>) -> Option<String> {
    if !repair::may_repair(&src.text) {
        return None;
    }
    repaired_anyway(src, warnings)
}

/// [`repaired_text`] once `may_repair` has said the repair may change it.
fn repaired_anyway(src: &SourceText, warnings: &mut Vec<crate::Warning>) -> Option<String> {
    let (repaired, mut w) = repair::repair(src);
    warnings.append(&mut w);
    (repaired != src.text).then_some(repaired)
}

fn bad_root(cx: &Cx, root: XNode, found: &str) -> SceneError {
    SceneError::Invalid {
        span: cx.span(root),
        message: format!("the root element is <{found}> (expected <world> or <scene>)"),
    }
}

/// The key that identifies a file in the include chain: its canonical path
/// where it exists, so `./a.xml` and `a.xml` are the same file.
fn include_key(source: &dyn Source, path: &Path) -> PathBuf {
    source.canonical(path)
}

/// `<input file="other.xml"/>`: splices the other scene's top-level
/// groups in under `parent`. Each file is read and parsed once, however
/// often it is included: a second `<input>` naming it adds what it expands
/// to (counted the first time) to the budget and a slot that copies it
/// when the scene is built.
pub(crate) fn include(cx: &mut Cx, n: XNode, parent: Option<NodeId>) -> Result<(), SceneError> {
    cx.known_attrs(n, &["file"]);
    let file = cx.required(n, "file", "the scene file to include, such as planet.xml")?;
    if file.value().trim().is_empty() {
        return Err(cx.bad_value(&file, "the scene file to include, such as planet.xml"));
    }
    let path = cx.locate(&file);
    let span = cx.attr_span(&file);
    let key = include_key(cx.l.source(), &path);
    let template = match cx.l.template_of.get(&key) {
        Some(&t) => {
            let counts = cx.l.templates[t as usize].counts;
            cx.l.total.add(counts);
            if cx.l.total.over(&cx.l.limits).is_some() {
                let mut more = vec![span.clone()];
                more.extend(cx.l.heaviest_includes(t));
                cx.l.check_budget(&span, &more)?;
            }
            t
        }
        None => {
            let bytes = read_include(cx, n, &path, span.clone())?;
            cx.l.enter_include(key.clone(), &span)?;
            cx.l.note_source(&path);
            let mut warnings = Vec::new();
            let src = SourceText::decode(&path, bytes, &mut warnings);
            cx.l.warnings.append(&mut warnings);
            cx.l.input_spans.push(span.clone());
            let t = read_template(cx.l, &src)?;
            cx.l.input_spans.pop();
            cx.l.include_chain.pop();
            cx.l.template_of.insert(key, t);
            t
        }
    };
    cx.l.entries.push(Entry::Include {
        template,
        parent,
        offset: cx.offset(n) as u32,
        span,
    });
    Ok(())
}

/// Reads an included file into a new template, setting aside the entries
/// and colours of the file that includes it meanwhile.
fn read_template(l: &mut Loader, src: &SourceText) -> Result<u32, SceneError> {
    let outer_entries = std::mem::take(&mut l.entries);
    let outer_colors = std::mem::take(&mut l.colors);
    l.colors.warned_replaced = outer_colors.warned_replaced;
    let start = l.total;
    let result = include_source(l, src);
    let entries = std::mem::replace(&mut l.entries, outer_entries);
    let mut colors = std::mem::replace(&mut l.colors, outer_colors);
    l.colors.warned_replaced |= std::mem::take(&mut colors.warned_replaced);
    result?;
    let id = l.templates.len() as u32;
    l.templates.push(Template {
        entries,
        colors,
        counts: l.total.minus(start),
    });
    Ok(id)
}

/// The bytes of an included file; a missing file, a folder or an
/// unreadable file is an error at the `<input>` that names it, and so is
/// one that would pass the budget of bytes read (checked from its size
/// before it is read).
fn read_include(cx: &mut Cx, n: XNode, path: &Path, span: Span) -> Result<Vec<u8>, SceneError> {
    let kind = cx.l.source().kind(path);
    if kind == Some(cena_source::EntryKind::Dir) {
        return Err(SceneError::Invalid {
            span: cx.span(n),
            message: format!(
                "<input> names the folder {} (expected a scene file, such as {}/planet.xml)",
                path.display(),
                path.display()
            ),
        });
    }
    if let Some(cena_source::EntryKind::File { len }) = kind {
        // Refused from its size; counted for good from what is read.
        let before = cx.l.bytes_read;
        cx.l.count_bytes(len, &span)?;
        cx.l.bytes_read = before;
    }
    let bytes = cx.l.source().read(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => SceneError::MissingFile {
            span: span.clone(),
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
    })?;
    cx.l.count_bytes(bytes.len() as u64, &span)?;
    Ok(bytes)
}

/// Reads the groups of an included file into the loader's entries, at the
/// file's own top level.
fn include_source(l: &mut Loader, src: &SourceText) -> Result<(), SceneError> {
    let repaired = repaired_text(src, &mut l.warnings);
    let text = repaired.as_deref().unwrap_or(&src.text);
    let outlined = chunked::outline(text);
    let skeleton = outlined.as_ref().and_then(chunked::Outline::parse_skeleton);
    let outline = outlined.as_ref().filter(|_| skeleton.is_some());
    let mut spare = String::new();
    let doc = match skeleton {
        Some(d) => d,
        None => xml::parse_forgiving(src, text, &mut spare, &mut l.warnings)?,
    };
    let root = doc.root_element();
    let read = include_groups(&mut Cx::new(l, src), root, outline);
    match outline {
        Some(o) => o.finish(src, text, read),
        None => read,
    }
}

/// The groups and includes of an included file's root, in order; the rest
/// is ignored with a warning.
fn include_groups(
    cx: &mut Cx,
    root: XNode,
    outline: Option<&chunked::Outline>,
) -> Result<(), SceneError> {
    let name = tag(root);
    if name != "scene" && name != "world" {
        return Err(bad_root(cx, root, &name));
    }
    cx.known_attrs(root, &[]);
    let kids = chunked::children(cx, root, outline);
    let mut groups = Vec::new();
    for i in 0..kids.len() {
        if matches!(&*kids.tag(i), "group" | "input") {
            groups.push(i);
            continue;
        }
        kids.with(cx, i, |cx, c| {
            let span = cx.span(c);
            let what = c.tag_name().name().to_string();
            cx.warn(
                span,
                format!(
                    "<{what}> in an included file ignored (only its groups and includes are used)"
                ),
            );
            Ok(())
        })?;
    }
    kids.each(cx, &groups, |cx, g| {
        if name == "world" {
            world::groups_of(cx, [g], None)
        } else {
            scene2021::groups_of(cx, [g], None)
        }
    })
}

//! `cena export SCENE.xml -o scene.glb`: the whole scene as one glTF 2.0
//! binary, for Blender, three.js and any other glTF tool.
//!
//! The file is built with the same [`GlbBuilder`] as `generator … out.glb`.
//! Each group becomes a short chain of nodes (see [`stages`]), each distinct
//! model file one set of vertex data shared by every use, each animated
//! transform one looping animation (see [`keys`]), and the camera and lights
//! root nodes (see [`lights`]). What is kept and lost is in docs/interop.md.

mod animate;
pub mod keys;
mod lights;
mod looks;
pub mod stages;

use std::collections::HashMap;
use std::io::Write;
use std::path::PathBuf;

use cena_mesh::formats::{GlbBuilder, GlbGeometry};
use cena_scene::{MeshId, Node, NodeId, Scene};
use serde_json::json;

pub use looks::roughness;

use crate::UsageError;

/// Arguments of `cena export`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The scene file (`<world>` or 2021 `<scene>` XML).
    pub scene: PathBuf,
    /// The glTF binary to write (must end in .glb).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Warn about missing or broken models and export without them.
    #[arg(long)]
    pub keep_going: bool,
    /// The look whose texture filtering the glTF sampler carries (2021,
    /// course or modern; default: the dialect's).
    #[arg(long, value_parser = |s: &str| s.parse::<cena_scene::Look>().map_err(|e| e.to_string()))]
    pub look: Option<cena_scene::Look>,
}

/// Runs the subcommand: loads, converts, writes atomically.
pub fn run(args: Args) -> anyhow::Result<()> {
    let is_glb = args
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("glb"));
    if !is_glb {
        return Err(UsageError(format!(
            "--output {}: the output must end in .glb (a self-contained glTF 2.0 binary)",
            args.output.display()
        ))
        .into());
    }
    let scene = crate::load_scene(&args.scene, args.keep_going)?;
    let look = args
        .look
        .unwrap_or_else(|| cena_scene::Look::for_dialect(scene.dialect));
    let export = scene_to_glb_look(&scene, args.keep_going, look)?;
    for w in &export.warnings {
        tracing::warn!("{w}");
    }
    cena_mesh::formats::write_atomic(&args.output, |f| f.write_all(&export.bytes))?;
    Ok(())
}

/// An exported scene: the GLB bytes and what could not be carried over.
#[derive(Debug, Clone)]
pub struct Exported {
    pub bytes: Vec<u8>,
    pub warnings: Vec<String>,
}

/// Converts a loaded scene to a GLB file in memory. Model files are read
/// here; one that cannot be read fails the export, naming the `<model>`.
pub fn scene_to_glb(scene: &Scene) -> anyhow::Result<Exported> {
    scene_to_glb_with(scene, false)
}

/// [`scene_to_glb`]; with `keep_going`, a model file that cannot be read
/// is left out with a warning instead of failing the export.
pub fn scene_to_glb_with(scene: &Scene, keep_going: bool) -> anyhow::Result<Exported> {
    scene_to_glb_look(
        scene,
        keep_going,
        cena_scene::Look::for_dialect(scene.dialect),
    )
}

/// [`scene_to_glb_with`] for `look`, whose texture filter the sampler takes.
pub fn scene_to_glb_look(
    scene: &Scene,
    keep_going: bool,
    look: cena_scene::Look,
) -> anyhow::Result<Exported> {
    let mut ex = Exporter {
        scene,
        keep_going,
        b: GlbBuilder::new(),
        geometry: HashMap::new(),
        meshes: HashMap::new(),
        empty: std::collections::HashSet::new(),
        looks: looks::Looks::new(look.rules(scene.dialect).filter),
        warnings: Vec::new(),
    };
    let mut roots = Vec::new();
    for &root in &scene.roots {
        roots.push(ex.group(root)?);
    }
    roots.push(lights::camera(&mut ex.b, scene));
    roots.extend(lights::lights(&mut ex.b, scene));
    if scene.skybox.is_some() {
        ex.warnings
            .push("the skybox is not exported (glTF has no background)".into());
    }
    let mut warnings = ex.warnings;
    warnings.append(&mut ex.looks.warnings);
    Ok(Exported {
        bytes: ex.b.finish(&roots),
        warnings,
    })
}

struct Exporter<'a> {
    scene: &'a Scene,
    keep_going: bool,
    b: GlbBuilder,
    geometry: HashMap<MeshId, GlbGeometry>,
    meshes: HashMap<(MeshId, usize), usize>,
    /// Model files left out (no triangles, or unreadable with
    /// `keep_going`), warned about once each.
    empty: std::collections::HashSet<MeshId>,
    looks: looks::Looks,
    warnings: Vec<String>,
}

impl Exporter<'_> {
    /// Writes the group `root` and everything under it; returns the glTF
    /// node of its first stage. Iterative, so deep scenes cannot overflow.
    fn group(&mut self, root: NodeId) -> anyhow::Result<usize> {
        let first = self.node_chain(root)?;
        let mut stack = vec![(root, first.1)];
        let mut visited = 0usize;
        while let Some((id, attach)) = stack.pop() {
            visited += 1;
            if visited > self.scene.nodes.len() {
                break;
            }
            let Some(node) = self.scene.nodes.get(id.0 as usize) else {
                continue;
            };
            let mut tails = Vec::with_capacity(node.children.len());
            for &child in &node.children {
                let (head, tail) = self.node_chain(child)?;
                link(&mut self.b, attach, head);
                tails.push((child, tail));
            }
            stack.extend(tails.into_iter().rev());
        }
        Ok(first.0)
    }

    /// The nodes of one group: its stages chained, its models on the last.
    /// Returns (first, last).
    fn node_chain(&mut self, id: NodeId) -> anyhow::Result<(usize, usize)> {
        let node = &self.scene.nodes[id.0 as usize];
        let base = node
            .name
            .as_deref()
            .map_or_else(|| format!("group {}", id.0), str::to_string);
        let st = stages::stages(&node.transforms);
        let mut first = None;
        let mut last: Option<usize> = None;
        for (k, stage) in st.iter().enumerate() {
            let name = if k == 0 {
                base.clone()
            } else {
                format!("{base} / {k}")
            };
            let n = self
                .b
                .add_node(animate::rest_node(self.scene, id, stage, &name));
            animate::add_motion(&mut self.b, self.scene, id, stage, n, &name);
            if let Some(prev) = last {
                link(&mut self.b, prev, n);
            }
            first.get_or_insert(n);
            last = Some(n);
        }
        let last = last.expect("stages() returns at least one stage");
        self.attach_models(node, last)?;
        Ok((first.unwrap_or(last), last))
    }

    /// Puts the group's models on `at` (one model) or on children of it.
    fn attach_models(&mut self, node: &Node, at: usize) -> anyhow::Result<()> {
        let single = node.models.len() == 1;
        for model in &node.models {
            let material =
                self.looks
                    .material(&mut self.b, self.scene, &model.material, model.texture);
            let Some(mesh) = self.mesh(model.mesh, material, &model.span)? else {
                continue;
            };
            if single {
                if let Some(n) = self.b.node_mut(at) {
                    n["mesh"] = json!(mesh);
                }
            } else {
                let child = self.b.add_node(json!({"mesh": mesh}));
                link(&mut self.b, at, child);
            }
        }
        Ok(())
    }

    /// The glTF mesh drawing model file `id` with `material`; the vertex
    /// data is written once per file. `None` for a model with no
    /// triangles: glTF has no valid empty primitive, so it is left out,
    /// with a warning naming the `<model>`.
    fn mesh(
        &mut self,
        id: MeshId,
        material: usize,
        span: &cena_scene::Span,
    ) -> anyhow::Result<Option<usize>> {
        if let Some(&m) = self.meshes.get(&(id, material)) {
            return Ok(Some(m));
        }
        if self.empty.contains(&id) {
            return Ok(None);
        }
        let file = &self.scene.meshes[id.0 as usize];
        let geometry = match self.geometry.get(&id) {
            Some(g) => *g,
            None => {
                let mesh = match cena_mesh::read_model(&file.path) {
                    Ok(mesh) => mesh,
                    Err(e) if self.keep_going => {
                        if self.empty.insert(id) {
                            self.warnings.push(format!(
                                "{span}: model {}: {e}; left out (--keep-going)",
                                file.written
                            ));
                        }
                        return Ok(None);
                    }
                    Err(e) => {
                        return Err(anyhow::Error::new(e)
                            .context(format!("{span}: model {}", file.written)));
                    }
                };
                if mesh.triangle_count() == 0 {
                    if self.empty.insert(id) {
                        self.warnings.push(format!(
                            "{span}: model {} has no triangles; it is left out of the export",
                            file.written
                        ));
                    }
                    return Ok(None);
                }
                let g = self.b.add_geometry(&mesh);
                self.geometry.insert(id, g);
                g
            }
        };
        let m = self
            .b
            .add_mesh_from(geometry, &file.written, Some(material));
        self.meshes.insert((id, material), m);
        Ok(Some(m))
    }
}

/// Makes `child` a child of `parent`.
fn link(b: &mut GlbBuilder, parent: usize, child: usize) {
    if let Some(p) = b.node_mut(parent) {
        match p["children"].as_array_mut() {
            Some(list) => list.push(json!(child)),
            None => p["children"] = json!([child]),
        }
    }
}

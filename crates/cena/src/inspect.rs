//! `cena inspect SCENE.xml [--time T] [--json]`: prints what a scene file
//! was understood to contain, so users can debug their scenes and tools can
//! read the result.
//!
//! Missing model files are reported as warnings rather than errors here:
//! inspecting a scene before generating its models is a normal step.

use std::fmt::Write as _;
use std::io::Write as IoWrite;
use std::path::PathBuf;

use cena_scene::{
    Culling, Light, LightKind, LoadOptions, Look, Material, Node, NormalRule, Scene, Skybox,
    TextureFilter, Transform, Warning,
};
use cena_view::text::{fmt_v, transform_text};
use glam::Vec3;
use serde_json::{Value, json};

/// Arguments of this subcommand.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The scene file (`<world>` or `<scene>` XML).
    pub scene: PathBuf,
    /// Time in seconds at which animated transforms are evaluated.
    #[arg(long, short, default_value_t = 0.0, allow_negative_numbers = true, value_parser = crate::parse_seconds)]
    pub time: f32,
    /// Print one JSON object instead of the tree.
    #[arg(long)]
    pub json: bool,
    /// Report this look instead of the dialect's (2021, course or modern).
    #[arg(long, value_parser = |s: &str| s.parse::<Look>().map_err(|e| e.to_string()))]
    pub look: Option<Look>,
}

/// Runs the subcommand.
pub fn run(args: Args) -> anyhow::Result<()> {
    let mut scene = crate::load_timed(&args.scene, &LoadOptions { check_files: false })
        .map_err(|e| anyhow::Error::msg(e.render()))?;
    add_missing_file_warnings(&mut scene);
    crate::logging::print_scene_warnings(&scene);
    let look = args
        .look
        .unwrap_or_else(|| Look::for_dialect(scene.dialect));
    // Written as it is made, so memory does not grow with the output (a
    // million instances are a gigabyte of JSON values, but one at a time
    // only a few hundred bytes).
    let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    let start = std::time::Instant::now();
    if args.json {
        write_json(&mut out, &scene, args.time, look)?;
    } else {
        write_tree(&mut out, &scene, args.time, look)?;
    }
    writeln!(out)?;
    out.flush()?;
    tracing::info!("evaluate and write: {:.1} ms", crate::ms(start.elapsed()));
    Ok(())
}

/// Warns about model and texture files that do not exist, where the load
/// itself (with checks off) said nothing.
fn add_missing_file_warnings(scene: &mut Scene) {
    let missing = |what: &str, f: &cena_scene::FileRef| Warning {
        span: f.span.clone(),
        message: format!("{what} file not found: {}", f.path.display()),
    };
    let mut extra: Vec<Warning> = scene
        .meshes
        .iter()
        .filter(|f| !f.path.is_file())
        .map(|f| missing("model", f))
        .collect();
    extra.extend(
        scene
            .textures
            .iter()
            .filter(|f| !f.path.is_file())
            .map(|f| missing("texture", f)),
    );
    scene.warnings.extend(extra);
}

/// An f32 as the shortest decimal that reads back to it (0.2, not
/// 0.20000000298023224), so the JSON says what the file said.
fn num(x: f32) -> Value {
    format!("{x}")
        .parse::<f64>()
        .ok()
        .and_then(serde_json::Number::from_f64)
        .map_or(Value::Null, Value::Number)
}

fn v3(v: Vec3) -> Value {
    json!([num(v.x), num(v.y), num(v.z)])
}

fn dialect_name(scene: &Scene) -> &'static str {
    match scene.dialect {
        cena_scene::Dialect::World => "world",
        cena_scene::Dialect::Scene2021 => "scene",
    }
}

/// The rules of `look` for `scene`, as JSON.
fn look_json(scene: &Scene, look: Look) -> Value {
    let r = look.rules(scene.dialect);
    json!({
        "name": look.name(),
        "global_ambient": num(r.global_ambient),
        "normals": normal_rule_name(r.normals),
        "texture_filter": filter_name(r.filter),
        "lighting": if r.per_pixel { "per pixel" } else { "per vertex" },
    })
}

fn normal_rule_name(n: NormalRule) -> &'static str {
    match n {
        NormalRule::Normalize => "normalize",
        NormalRule::Rescale => "rescale",
        NormalRule::Raw => "raw",
    }
}

fn filter_name(f: TextureFilter) -> &'static str {
    match f {
        TextureFilter::Linear => "linear",
        TextureFilter::NearestMipmapLinear => "nearest-mipmap-linear",
        TextureFilter::Trilinear => "trilinear",
    }
}

/// One line saying what `look` does, for the tree.
fn look_line(scene: &Scene, look: Look) -> String {
    let r = look.rules(scene.dialect);
    let normals = match r.normals {
        NormalRule::Normalize => "normals renormalised (GL_NORMALIZE)",
        NormalRule::Rescale => "normals rescaled (GL_RESCALE_NORMAL)",
        NormalRule::Raw => "normals not renormalised, so a scale changes brightness",
    };
    format!(
        "look {} (global ambient {}, {normals}, textures {}, lit {})",
        look.name(),
        r.global_ambient,
        filter_name(r.filter),
        if r.per_pixel {
            "per pixel"
        } else {
            "per vertex"
        },
    )
}

/// The JSON object documented in the README and the issue, for `look`,
/// as one value ([`write_json`] writes the same text without holding it).
pub fn to_json(scene: &Scene, t: f32, look: Look) -> Value {
    let instances: Vec<Value> = scene
        .world_transforms(t)
        .iter()
        .map(|i| instance_json(scene, i))
        .collect();
    let animations: Vec<Value> = animations(scene).collect();
    let mut v = small_parts_json(scene, look);
    if let Value::Object(o) = &mut v {
        o.insert("animations".into(), Value::Array(animations));
        o.insert("instances".into(), Value::Array(instances));
    }
    v
}

/// Everything but the two lists that grow with the scene.
fn small_parts_json(scene: &Scene, look: Look) -> Value {
    let c = &scene.camera;
    json!({
        "dialect": dialect_name(scene),
        "look": look_json(scene, look),
        "window": {"width": scene.window.width, "height": scene.window.height},
        "camera": {
            "position": v3(c.position), "look_at": v3(c.look_at), "up": v3(c.up),
            "fov": num(c.fov_deg), "near": num(c.near), "far": num(c.far),
        },
        "lights": scene.lights.iter().map(light_json).collect::<Vec<_>>(),
        "skybox": skybox_json(scene),
        "warnings": scene.warnings.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
    })
}

fn instance_json(scene: &Scene, i: &cena_scene::Instance) -> Value {
    let texture = i
        .texture
        .map(|id| scene.textures[id.0 as usize].written.clone());
    let model = &scene.nodes[i.node.0 as usize].models[i.model as usize];
    json!({
        "model": scene.meshes[i.mesh.0 as usize].written,
        "texture": texture,
        "group": scene.nodes[i.node.0 as usize].name,
        "world": i.world.to_cols_array().map(num).to_vec(),
        "material": material_json(&i.material),
        "material_from_file": file_materials(scene, model),
    })
}

/// Writes the text of [`to_json`] to `w` as it goes: the same bytes (keys
/// in serde_json's order, alphabetical), with one instance and one
/// animation in memory at a time.
pub fn write_json(w: &mut impl IoWrite, scene: &Scene, t: f32, look: Look) -> std::io::Result<()> {
    let Value::Object(small) = small_parts_json(scene, look) else {
        return Ok(());
    };
    let instances = scene.world_transforms(t);
    let mut first_key = true;
    let mut key = |w: &mut dyn IoWrite, k: &str| -> std::io::Result<()> {
        w.write_all(if first_key { b"{" } else { b"," })?;
        first_key = false;
        serde_json::to_writer(&mut *w, k)?;
        w.write_all(b":")
    };
    let list = |w: &mut dyn IoWrite, items: &mut dyn Iterator<Item = Value>| {
        w.write_all(b"[")?;
        for (n, v) in items.enumerate() {
            if n > 0 {
                w.write_all(b",")?;
            }
            serde_json::to_writer(&mut *w, &v)?;
        }
        w.write_all(b"]")
    };
    // The keys in order: the two big lists slot in among the small parts.
    let mut names: Vec<&str> = small.keys().map(String::as_str).collect();
    names.extend(["animations", "instances"]);
    names.sort_unstable();
    for name in names {
        key(w, name)?;
        match name {
            "animations" => list(w, &mut animations(scene))?,
            "instances" => list(w, &mut instances.iter().map(|i| instance_json(scene, i)))?,
            _ => serde_json::to_writer(&mut *w, &small[name])?,
        }
    }
    w.write_all(b"}")
}

fn material_json(m: &Material) -> Value {
    json!({
        "diffuse": v3(m.diffuse), "ambient": v3(m.ambient), "specular": v3(m.specular),
        "emissive": v3(m.emissive), "shininess": num(m.shininess),
    })
}

fn light_json(l: &Light) -> Value {
    let mut v = match l.kind {
        LightKind::Point { position } => json!({"type": "point", "position": v3(position)}),
        LightKind::Directional { direction } => {
            json!({"type": "directional", "direction": v3(direction)})
        }
        LightKind::Spot {
            position,
            direction,
            cutoff_deg,
            exponent,
        } => json!({
            "type": "spot", "position": v3(position), "spot_direction": v3(direction),
            "cutoff": num(cutoff_deg), "exponent": num(exponent),
        }),
    };
    let extra = json!({
        "ambient": v3(l.ambient), "diffuse": v3(l.diffuse), "specular": v3(l.specular),
        "attenuation": l.attenuation.map(num).to_vec(), "enabled": l.enabled,
    });
    if let (Some(obj), Value::Object(more)) = (v.as_object_mut(), extra) {
        obj.extend(more);
    }
    v
}

/// Every timed transform (what `cena export` turns into an animation), in
/// node order, so a tool can check an exported file's animations.
fn animations(scene: &Scene) -> impl Iterator<Item = Value> + '_ {
    scene.nodes.iter().flat_map(|node| {
        node.transforms.iter().filter_map(move |tr| {
            let (kind, period, align) = match tr {
                Transform::RotateTimed { period, .. } => ("rotate", *period, false),
                Transform::CatmullRom { period, align, .. } => ("translate", *period, *align),
                _ => return None,
            };
            Some(json!({"group": node.name, "transform": kind,
                "period": num(period), "align": align}))
        })
    })
}

fn skybox_json(scene: &Scene) -> Value {
    let tex = |id: cena_scene::TextureId| scene.textures[id.0 as usize].written.clone();
    match &scene.skybox {
        None => Value::Null,
        Some(Skybox::Equirect { texture }) => json!({"image": tex(*texture)}),
        Some(Skybox::SixFaces {
            model,
            culling,
            faces,
        }) => json!({
            "model": scene.meshes[model.0 as usize].written,
            "culling": if *culling == Culling::Inverted { "inverted" } else { "normal" },
            "faces": faces.iter().map(|f| tex(*f)).collect::<Vec<_>>(),
        }),
    }
}

/// Whether the renderer draws `model` with its file's own materials: a
/// glTF model for which the XML gives none (the XML default is then used
/// only for the file's parts that have no material).
fn file_materials(scene: &Scene, model: &cena_scene::Model) -> bool {
    let path = &scene.meshes[model.mesh.0 as usize].path;
    let gltf = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("gltf") || e.eq_ignore_ascii_case("glb"));
    gltf && model.material_source == cena_scene::MaterialSource::Default
}

/// The human-readable tree, for `look`.
pub fn tree(scene: &Scene, t: f32, look: Look) -> String {
    let mut out = Vec::new();
    // Writing to memory cannot fail.
    let _ = write_tree(&mut out, scene, t, look);
    String::from_utf8_lossy(&out).into_owned()
}

/// Writes [`tree`] to `w` a group at a time.
pub fn write_tree(w: &mut impl IoWrite, scene: &Scene, t: f32, look: Look) -> std::io::Result<()> {
    let mut s = String::new();
    let c = &scene.camera;
    let _ = writeln!(
        s,
        "{} ({} dialect)",
        scene.source.display(),
        dialect_name(scene)
    );
    let _ = writeln!(s, "{}", look_line(scene, look));
    let _ = writeln!(s, "window {}×{}", scene.window.width, scene.window.height);
    let _ = writeln!(
        s,
        "camera position {} look_at {} up {} fov {} near {} far {}",
        fmt_v(c.position),
        fmt_v(c.look_at),
        fmt_v(c.up),
        c.fov_deg,
        c.near,
        c.far
    );
    if let Some(sky) = skybox_json(scene).as_object() {
        let _ = writeln!(s, "skybox {}", Value::Object(sky.clone()));
    }
    let _ = writeln!(s, "lights ({})", scene.lights.len());
    for l in &scene.lights {
        let _ = writeln!(s, "  {}", light_line(l));
    }
    let _ = writeln!(s, "groups");
    w.write_all(s.as_bytes())?;
    // Iterative, like the evaluator, so deep scenes print too.
    let mut stack: Vec<(cena_scene::NodeId, usize)> =
        scene.roots.iter().rev().map(|&r| (r, 1)).collect();
    while let Some((id, depth)) = stack.pop() {
        let Some(node) = scene.nodes.get(id.0 as usize) else {
            continue;
        };
        s.clear();
        node_lines(&mut s, scene, node, depth);
        w.write_all(s.as_bytes())?;
        stack.extend(node.children.iter().rev().map(|&c| (c, depth + 1)));
    }
    let count = scene.world_transforms(t).len();
    s.clear();
    let _ = writeln!(s, "{count} instance(s) at t = {t}");
    let _ = write!(s, "{} warning(s)", scene.warnings.len());
    w.write_all(s.as_bytes())
}

fn light_line(l: &Light) -> String {
    let kind = match l.kind {
        LightKind::Point { position } => format!("point at {}", fmt_v(position)),
        LightKind::Directional { direction } => format!("directional towards {}", fmt_v(direction)),
        LightKind::Spot {
            position,
            direction,
            cutoff_deg,
            exponent,
        } => format!(
            "spot at {} along {} cutoff {cutoff_deg}° exponent {exponent}",
            fmt_v(position),
            fmt_v(direction)
        ),
    };
    let [k0, k1, k2] = l.attenuation;
    format!(
        "{kind}; diffuse {} ambient {} specular {} attenuation {k0} {k1} {k2}",
        fmt_v(l.diffuse),
        fmt_v(l.ambient),
        fmt_v(l.specular)
    )
}

fn node_lines(s: &mut String, scene: &Scene, node: &Node, depth: usize) {
    let pad = "  ".repeat(depth);
    let name = node
        .name
        .as_deref()
        .map(|n| format!(" \"{n}\""))
        .unwrap_or_default();
    // A group from an included file says which file.
    let place = if node.span.file == scene.source {
        format!("line {}", node.span.line)
    } else {
        format!("{}:{}", node.span.file.display(), node.span.line)
    };
    let _ = writeln!(s, "{pad}group{name} ({place})");
    for tr in &node.transforms {
        let _ = writeln!(s, "{pad}  {}", transform_text(tr, true));
    }
    for m in &node.models {
        let file = &scene.meshes[m.mesh.0 as usize].written;
        let tex = m
            .texture
            .map(|t| format!(" texture {}", scene.textures[t.0 as usize].written))
            .unwrap_or_default();
        let mat = &m.material;
        let from_file = if file_materials(scene, m) {
            "the file's materials; where a part has none: "
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "{pad}  model {file}{tex}; {from_file}diffuse {} ambient {} specular {} emissive {} shininess {}",
            fmt_v(mat.diffuse),
            fmt_v(mat.ambient),
            fmt_v(mat.specular),
            fmt_v(mat.emissive),
            mat.shininess
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_streamed_json_is_the_json_value_byte_for_byte() {
        let xml = r#"<world><camera/><lights><light type="point" posX="1"/></lights>
            <group name="a"><transform><rotate time="4" x="0" y="1" z="0"/></transform>
            <models><model file="a.3d"/><model file="b.3d"><texture file="t.png"/></model></models>
            <group><models><model file="a.3d"/></models></group></group></world>"#;
        let opts = LoadOptions { check_files: false };
        let scene = cena_scene::load_str_with(xml, "s.xml".as_ref(), &opts).expect("loads");
        let look = Look::for_dialect(scene.dialect);
        let mut streamed = Vec::new();
        write_json(&mut streamed, &scene, 1.5, look).expect("writes");
        let whole = serde_json::to_string(&to_json(&scene, 1.5, look)).expect("serialises");
        assert_eq!(String::from_utf8(streamed).expect("utf-8"), whole);
    }
}

//! The 2021 project's dialect, root `<scene>` (NOTES §5): transforms
//! directly in groups, materials as attributes of `<model>`, lights in
//! attribute form, `<skybox>`, `<input>` includes; plus our `<camera>` and
//! `<window>` (same syntax as `<world>`).

use glam::Vec3;

use crate::chunked::{self, Outline};
use crate::color_state::DocKey;
use crate::common::{self, invalid, nonzero};
use crate::error::SceneError;
use crate::loader::{Cx, XNode, push_one, tag};
use crate::model::{
    Camera, Few, Light, LightKind, Material, MaterialSource, Model, Node, NodeId, Transform,
};
use crate::parts::{self, Parts};
use crate::world;

/// Reads the children of `<scene>` into `parts`; with an `outline`, the
/// file is read one child at a time ([`crate::chunked`]).
pub(crate) fn scene(
    cx: &mut Cx,
    root: XNode,
    outline: Option<&Outline>,
    parts: &mut Parts,
) -> Result<(), SceneError> {
    cx.known_attrs(root, &[]);
    let kids = chunked::children(cx, root, outline);
    let groups = kids.others(cx, |cx, name, c| {
        match name {
            "lights" => lights(cx, c, &mut parts.lights)?,
            "skybox" => common::set_skybox(cx, c, &mut parts.skybox)?,
            "camera" => parts.camera = Some(common::camera(cx, c, Camera::ORBIT_2021)?),
            "window" => parts.window = Some(common::window(cx, c)?),
            _ => cx.unknown_element(c, "scene", "group, lights, skybox, camera, window or input"),
        }
        Ok(())
    })?;
    kids.each(cx, &groups, |cx, g| groups_of(cx, [g], None))?;
    Ok(())
}

/// A group waiting to be read: its element (or an `<input>`) and the node
/// it goes under.
type Work<'a, 'i> = (XNode<'a, 'i>, Option<NodeId>);

/// Reads `<group>` (and `<input>`) elements with their descendants into
/// nodes under `parent`, iteratively, counting each against the budget as
/// it is added.
pub(crate) fn groups_of<'a, 'i: 'a>(
    cx: &mut Cx,
    groups: impl IntoIterator<Item = XNode<'a, 'i>>,
    parent: Option<NodeId>,
) -> Result<(), SceneError> {
    // As [`world::groups_of`]: each group's descendants before the next.
    let mut groups = groups.into_iter();
    let mut stack: Vec<Work> = Vec::new();
    while let Some((g, p)) = stack.pop().or_else(|| groups.next().map(|g| (g, parent))) {
        if tag(g) == "input" {
            parts::include(cx, g, p)?;
            continue;
        }
        let (node, children, keys) = group(cx, g)?;
        let id = cx.l.add_node(node, p)?;
        for (index, key) in keys {
            cx.l.colors.model(key, id, index);
        }
        stack.extend(children.into_iter().rev().map(|c| (c, Some(id))));
    }
    Ok(())
}

/// What [`group`] gives back: the node, the child groups and includes to
/// visit, and the document-order key of each model the `<color>` state
/// reaches (by index in the node's models).
type GroupRead<'a, 'i> = (Node, Vec<XNode<'a, 'i>>, Vec<(u32, DocKey)>);

/// One 2021 `<group>`: transforms, `<color>`, models; returns the child
/// groups and includes to visit.
fn group<'a, 'i>(cx: &mut Cx, g: XNode<'a, 'i>) -> Result<GroupRead<'a, 'i>, SceneError> {
    let mut node = cx.group_node(g);
    let mut children = Vec::new();
    let mut model_els = Vec::new();
    for c in cx.children(g) {
        let name = tag(c);
        if matches!(&*name, "translate" | "rotate" | "scale" | "transform") && !model_els.is_empty()
        {
            let span = cx.span(c);
            cx.warn(
                span,
                format!("<{name}> after <models> still applies to the whole group"),
            );
        }
        match &*name {
            "translate" => push_one(
                &mut node.transforms,
                fixed_up(world::translate(cx, c, "fwd")?),
            ),
            "rotate" => push_one(&mut node.transforms, rotate(cx, c)?),
            "scale" => push_one(&mut node.transforms, scale(cx, c)?),
            "transform" => world_form(cx, c, &mut node.transforms)?,
            "color" => {
                let value = group_color(cx, c)?;
                let key = cx.doc_key(c);
                cx.l.colors.set(key, value);
            }
            "models" => model_els.push(c),
            "group" | "input" => children.push(c),
            _ => cx.unknown_element(
                c,
                "group",
                "translate, rotate, scale, color, models, group or input",
            ),
        }
    }
    let mut keys = Vec::new();
    for m in model_els {
        models(cx, m, &mut node.models, &mut keys)?;
    }
    Ok((node, children, keys))
}

/// An aligned path of the 2021 dialect builds its frame from the fixed up
/// vector every frame, as that engine did (NOTES §5).
fn fixed_up(t: Transform) -> Transform {
    match t {
        Transform::CatmullRom {
            points,
            period,
            align,
            ..
        } => Transform::CatmullRom {
            points,
            period,
            align,
            fixed_up: align,
        },
        other => other,
    }
}

/// A `<transform>` block, as the course's `<world>` dialect writes
/// transforms. The intent is plain, so its children apply in document order
/// (with `<scene>`'s defaults, as if written directly in the group), with a
/// warning naming the form.
fn world_form(cx: &mut Cx, t: XNode, out: &mut Few<Transform>) -> Result<(), SceneError> {
    let span = cx.span(t);
    cx.warn(
        span,
        "<transform> is the course <world> dialect's form (in <scene> transforms sit directly \
         in <group>); its transforms are applied in document order",
    );
    cx.known_attrs(t, &[]);
    for c in cx.children(t) {
        match &*tag(c) {
            "translate" => push_one(out, fixed_up(world::translate(cx, c, "fwd")?)),
            "rotate" => push_one(out, rotate(cx, c)?),
            "scale" => push_one(out, scale(cx, c)?),
            _ => cx.unknown_element(c, "transform", "translate, rotate or scale"),
        }
    }
    Ok(())
}

/// `<rotate angle x y z/>` or `<rotate time axisX axisY axisZ/>`; either
/// spelling of the axis works with either form.
pub(crate) fn rotate(cx: &mut Cx, c: XNode) -> Result<Transform, SceneError> {
    let long = ["axisx", "axisy", "axisz"];
    let uses_long = long.iter().any(|n| cx.attr(c, n).is_some());
    if uses_long {
        world::rotate(cx, c, long)
    } else {
        world::rotate(cx, c, ["x", "y", "z"])
    }
}

/// `<scale x y z/>`. As in the 2021 engine a missing coordinate is 0, which
/// flattens the model, so we say so.
fn scale(cx: &mut Cx, c: XNode) -> Result<Transform, SceneError> {
    let xyz = ["x", "y", "z"];
    cx.known_attrs(c, &xyz);
    let missing: Vec<&str> = xyz
        .into_iter()
        .filter(|n| cx.attr(c, n).is_none())
        .collect();
    if !missing.is_empty() {
        let span = cx.span(c);
        cx.warn(
            span,
            format!(
                "<scale> without {}: 0 as in the 2021 engine, which flattens the model",
                missing.join(", ")
            ),
        );
    }
    Ok(Transform::Scale(cx.vec3(c, xyz, Vec3::ZERO)?))
}

/// `<color r g b/>`: `glColor3f` in the 2021 engine, which had
/// `GL_COLOR_MATERIAL` on, so it sets the ambient and diffuse colour of
/// everything drawn after it (see [`crate::color_state`]). Values are used as given:
/// above 1 they saturate only after lighting, as GL clamps the lit colour.
fn group_color(cx: &mut Cx, c: XNode) -> Result<Vec3, SceneError> {
    cx.known_attrs(c, &["r", "g", "b"]);
    let v = cx.vec3(c, ["r", "g", "b"], Vec3::ZERO)?;
    if v.min_element() < 0.0 {
        return Err(invalid(
            cx,
            c,
            "colour components must be ≥ 0 (expected r g b from 0 to 1)",
        ));
    }
    if v.max_element() > 1.0 {
        let span = cx.span(c);
        cx.warn(
            span,
            "colour above 1: used as given, as the 2021 engine did, so it saturates once lit \
             (write 0–1 for a darker colour)",
        );
    }
    Ok(v)
}

/// The attributes a 2021 `<model>` may carry.
const MODEL_ATTRS: [&str; 20] = [
    "file",
    "texture",
    "description",
    "ambr",
    "ambg",
    "ambb",
    "diffr",
    "diffg",
    "diffb",
    "specr",
    "specg",
    "specb",
    "emissr",
    "emissg",
    "emissb",
    "shine",
    "specular",
    "ambient",
    "name",
    "id",
];

/// `<models>` with `<model file texture .../>` children; `keys` gets the
/// document-order key of each model the `<color>` state reaches.
fn models(
    cx: &mut Cx,
    m: XNode,
    out: &mut Few<Model>,
    keys: &mut Vec<(u32, DocKey)>,
) -> Result<(), SceneError> {
    cx.each_item(m, "model", |cx, c| {
        let (model, tracks_color) = model(cx, c)?;
        if tracks_color {
            keys.push((out.len() as u32, cx.doc_key(c)));
        }
        push_one(out, model);
        Ok(())
    })
}

/// One `<model file texture .../>`, and whether its ambient and diffuse
/// follow the `<color>` state (all but those given a `<world>`-form
/// `<color>` child, which says what it wants).
fn model(cx: &mut Cx, c: XNode) -> Result<(Model, bool), SceneError> {
    cx.known_attrs(c, &MODEL_ATTRS);
    let file = cx.required(c, "file", "the model file, such as sphere.3d")?;
    let span = cx.span(c);
    let mesh = cx.mesh(&file, span.clone())?;
    let texture = match cx.attr(c, "texture") {
        Some(a) => Some(cx.texture(&a)?),
        None => None,
    };
    let material = material(cx, c, Material::GL_DEFAULT)?;
    let material_source = if writes_material(cx, c) {
        MaterialSource::Xml
    } else {
        MaterialSource::Default
    };
    warn_replaced_colours(cx, c);
    let mut model = Model {
        mesh,
        texture,
        material: cx.l.materials.intern(material),
        material_source,
        span,
    };
    let mut tracks_color = true;
    // The course dialect's children (`<texture file>`, `<color>`) mean what
    // they say there: applied, with a warning naming the form.
    for k in cx.children(c) {
        match &*tag(k) {
            "texture" | "color" => {
                let span = cx.span(k);
                cx.warn(
                    span,
                    format!(
                        "<{}> inside a 2021 <model> is the <world> form (colours 0–255); applied as written",
                        tag(k)
                    ),
                );
                tracks_color &= tag(k) != "color";
                world::model_child(cx, k, &mut model)?;
            }
            _ => cx.unknown_element(
                k,
                "model",
                "no child elements (the 2021 dialect uses attributes)",
            ),
        }
    }
    Ok((model, tracks_color))
}

/// The first model of a scene that writes an ambient or diffuse colour is
/// told that the `<color>` state replaces it, as it did in the 2021 engine.
fn warn_replaced_colours(cx: &mut Cx, c: XNode) {
    const REPLACED: [&str; 6] = ["ambr", "ambg", "ambb", "diffr", "diffg", "diffb"];
    if cx.l.colors.warned_replaced {
        return;
    }
    let Some(a) = c.attributes().find(|a| {
        let name = a.name().to_ascii_lowercase();
        REPLACED.contains(&name.as_str())
            || (name == "ambient" && a.value().trim().eq_ignore_ascii_case("specular"))
    }) else {
        return;
    };
    cx.l.colors.warned_replaced = true;
    let span = cx.attr_span(&a);
    cx.warn(
        span,
        format!(
            "`{}` is replaced by the current <color> (white where none has been set), as \
             GL_COLOR_MATERIAL did in the 2021 engine; the same holds for every model of this \
             scene (specular, emissive and shine apply)",
            a.name()
        ),
    );
}

/// Whether a 2021 `<model>` sets any part of its material (every attribute
/// after `file`, `texture` and `description`, up to the name ones).
fn writes_material(cx: &Cx, c: XNode) -> bool {
    MODEL_ATTRS[3..MODEL_ATTRS.len() - 2]
        .iter()
        .any(|a| cx.attr(c, a).is_some())
}

/// The material attributes of a 2021 `<model>`, 0–1 floats.
fn material(cx: &mut Cx, c: XNode, base: Material) -> Result<Material, SceneError> {
    // The names spelled out: a scene of a million models reads four colours
    // each, and building the names per model was a quarter of its loading.
    let rgb = |cx: &mut Cx, p: &str, names: [&str; 3], d: Vec3| -> Result<Vec3, SceneError> {
        let v = cx.vec3(c, names, d)?;
        unit_color(cx, c, p, v)
    };
    let mut m = Material {
        ambient: rgb(cx, "amb", ["ambr", "ambg", "ambb"], base.ambient)?,
        diffuse: rgb(cx, "diff", ["diffr", "diffg", "diffb"], base.diffuse)?,
        specular: rgb(cx, "spec", ["specr", "specg", "specb"], base.specular)?,
        emissive: rgb(cx, "emiss", ["emissr", "emissg", "emissb"], base.emissive)?,
        shininess: world::shininess(cx, c, "shine", base.shininess)?,
    };
    let spec = copy_from(cx, c, "specular", "ambient")?;
    let amb = copy_from(cx, c, "ambient", "specular")?;
    if spec && amb {
        let span = cx.span(c);
        cx.warn(
            span,
            "specular=\"ambient\" and ambient=\"specular\" together: the specular is copied",
        );
    }
    if spec {
        m.specular = m.ambient;
    } else if amb {
        m.ambient = m.specular;
    }
    Ok(m)
}

/// Whether attribute `name` says `value` (the copy idiom of the dialect).
fn copy_from(cx: &mut Cx, c: XNode, name: &str, value: &str) -> Result<bool, SceneError> {
    match cx.attr(c, name) {
        None => Ok(false),
        Some(a) if a.value().trim().eq_ignore_ascii_case(value) => Ok(true),
        Some(a) => Err(cx.bad_value(&a, &format!("\"{value}\" (copy the {value} colour)"))),
    }
}

/// A 0–1 colour; components outside are clamped with a warning.
fn unit_color(cx: &mut Cx, c: XNode, what: &str, v: Vec3) -> Result<Vec3, SceneError> {
    let clamped = v.clamp(Vec3::ZERO, Vec3::ONE);
    if clamped != v {
        let span = cx.span(c);
        cx.warn(span, format!("{what} colour components are 0–1; clamped"));
    }
    Ok(clamped)
}

/// `<lights>` with attribute-form `<light>` children.
fn lights(cx: &mut Cx, ls: XNode, out: &mut Vec<Light>) -> Result<(), SceneError> {
    cx.each_item(ls, "light", |cx, c| {
        cx.count_light(c, out.len())?;
        out.push(light(cx, c)?);
        Ok(())
    })
}

/// The attributes a 2021 `<light>` may carry.
const LIGHT_ATTRS: [&str; 21] = [
    "type",
    "x",
    "y",
    "z",
    "ambr",
    "ambg",
    "ambb",
    "diffr",
    "diffg",
    "diffb",
    "specr",
    "specg",
    "specb",
    "spotdx",
    "spotdy",
    "spotdz",
    "specdz",
    "spotexp",
    "spotcutoff",
    "attenuation",
    "attfx",
];

/// One 2021 light. POINT takes x y z as a position (and becomes a spot when
/// given a cutoff below 180); SPOT likewise; any other type takes x y z as a
/// direction, as that engine did.
pub(crate) fn light(cx: &mut Cx, c: XNode) -> Result<Light, SceneError> {
    if world::is_world_light(cx, c) {
        let span = cx.span(c);
        cx.warn(
            span,
            "this <light> is written the <world> way (posx/dirx attributes or child colours); read as such",
        );
        return world::light(cx, c);
    }
    let mut known = LIGHT_ATTRS.to_vec();
    known.extend(["attfy", "attfz"]);
    cx.known_attrs(c, &known);
    let ty = cx.required(c, "type", "POINT, DIRECTIONAL or SPOT")?;
    let xyz = cx.vec3(c, ["x", "y", "z"], Vec3::ZERO)?;
    let dz = if cx.attr(c, "spotdz").is_some() {
        "spotdz"
    } else {
        "specdz"
    };
    let spot_dir = cx.vec3(c, ["spotdx", "spotdy", dz], Vec3::new(0.0, 0.0, -1.0))?;
    let cutoff = cx.num_or(c, "spotcutoff", 180.0)?;
    let cutoff = common::check_cutoff(cx, c, "spotcutoff", cutoff)?;
    let exponent = cx.num_or(c, "spotexp", 0.0)?;
    let exponent = common::check_exponent(cx, c, "spotexp", exponent)?;
    let spot = |cx: &Cx| -> Result<LightKind, SceneError> {
        Ok(LightKind::Spot {
            position: xyz,
            direction: nonzero(cx, c, spot_dir, "the spot direction")?,
            cutoff_deg: cutoff,
            exponent,
        })
    };
    let kind = match ty.value().trim().to_ascii_lowercase().as_str() {
        "point" if cutoff < 180.0 => spot(cx)?,
        "point" => LightKind::Point { position: xyz },
        "spot" | "spotlight" => spot(cx)?,
        other => {
            if !matches!(other, "directional" | "direction" | "dir") {
                let span = cx.attr_span(&ty);
                cx.warn(
                    span,
                    format!(
                        "light type `{}` read as DIRECTIONAL, as the 2021 engine did",
                        ty.value()
                    ),
                );
            }
            LightKind::Directional {
                direction: nonzero(cx, c, xyz, "the light direction")?,
            }
        }
    };
    let mut light = Light::gl_default(kind);
    light.ambient = light_rgb(cx, c, "amb", light.ambient)?;
    light.diffuse = light_rgb(cx, c, "diff", light.diffuse)?;
    light.specular = light_rgb(cx, c, "spec", light.specular)?;
    light.attenuation = attenuation(cx, c)?;
    Ok(light)
}

fn light_rgb(cx: &mut Cx, c: XNode, p: &str, d: Vec3) -> Result<Vec3, SceneError> {
    let names = match p {
        "amb" => ["ambr", "ambg", "ambb"],
        "diff" => ["diffr", "diffg", "diffb"],
        _ => ["specr", "specg", "specb"],
    };
    let v = cx.vec3(c, names, d)?;
    unit_color(cx, c, p, v)
}

/// `attFX attFY attFZ` are the constant, linear and quadratic factors.
/// `attenuation="CONSTANT|LINEAR|QUADRATIC"` alone switches that one factor
/// on (1, the others 0); with factors given it only names the main one.
fn attenuation(cx: &mut Cx, c: XNode) -> Result<[f32; 3], SceneError> {
    let names = ["attfx", "attfy", "attfz"];
    let given = names.iter().any(|n| cx.attr(c, n).is_some());
    let mut base = Vec3::new(1.0, 0.0, 0.0);
    if let Some(a) = cx.attr(c, "attenuation") {
        let index = match a.value().trim().to_ascii_lowercase().as_str() {
            "constant" => 0,
            "linear" => 1,
            "quadratic" => 2,
            _ => return Err(cx.bad_value(&a, "CONSTANT, LINEAR or QUADRATIC")),
        };
        if !given {
            base = Vec3::ZERO;
            base[index] = 1.0;
        }
    }
    let v = cx.vec3(c, names, base)?;
    world::check_attenuation(cx, c, v)
}

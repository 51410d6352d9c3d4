//! The course's dialect, root `<world>` (NOTES §4), with our extensions:
//! `<skybox>`, light colours and attenuation, spot exponent, group names.

use glam::Vec3;

use crate::chunked::{self, Outline};
use crate::common::{self, attr_invalid, invalid, nonzero};
use crate::error::SceneError;
use crate::loader::{Cx, XNode, parse_number, push_one, tag};
use crate::model::{
    Few, Light, LightKind, Material, MaterialSource, Model, Node, NodeId, Transform,
};
use crate::parts::Parts;

const XYZ: [&str; 3] = ["x", "y", "z"];

/// Reads the children of `<world>` into `parts`; with an `outline`, the
/// file is read one child at a time ([`crate::chunked`]).
pub(crate) fn world(
    cx: &mut Cx,
    root: XNode,
    outline: Option<&Outline>,
    parts: &mut Parts,
) -> Result<(), SceneError> {
    cx.known_attrs(root, &[]);
    let kids = chunked::children(cx, root, outline);
    let groups = kids.others(cx, |cx, name, c| {
        match name {
            "window" => parts.window = Some(common::window(cx, c)?),
            "camera" => {
                parts.camera = Some(common::camera(cx, c, crate::model::Camera::WORLD_DEFAULT)?)
            }
            "lights" => lights(cx, c, &mut parts.lights)?,
            "skybox" => common::set_skybox(cx, c, &mut parts.skybox)?,
            _ => cx.unknown_element(c, "world", "window, camera, lights, skybox, group or input"),
        }
        Ok(())
    })?;
    if parts.camera.is_none() {
        let span = cx.span(root);
        cx.warn(
            span,
            "no <camera>; using one on +Z at distance 10 looking at the origin",
        );
    }
    // One top-level group at a time: the same order as all at once, as
    // each is read depth first.
    kids.each(cx, &groups, |cx, g| groups_of(cx, [g], None))?;
    Ok(())
}

/// Reads `<group>` (and `<input>`) elements and all their descendants into
/// nodes under `parent`, iteratively so deep nesting cannot overflow the
/// stack. Each group and its models count against the budget as it is
/// added ([`crate::loader::Loader::add_node`]), each include as it is
/// spliced in.
pub(crate) fn groups_of<'a, 'i: 'a>(
    cx: &mut Cx,
    groups: impl IntoIterator<Item = XNode<'a, 'i>>,
    parent: Option<NodeId>,
) -> Result<(), SceneError> {
    // Each group's descendants are read before the next group: the stack
    // holds only the groups still to visit below the one being read, so a
    // group without children allocates nothing here.
    let mut groups = groups.into_iter();
    let mut stack: Vec<(XNode, Option<NodeId>)> = Vec::new();
    while let Some((g, p)) = stack.pop().or_else(|| groups.next().map(|g| (g, parent))) {
        if tag(g) == "input" {
            crate::parts::include(cx, g, p)?;
            continue;
        }
        let (node, children) = group(cx, g)?;
        let id = cx.l.add_node(node, p)?;
        stack.extend(children.into_iter().rev().map(|c| (c, Some(id))));
    }
    Ok(())
}

/// One `<group>`: its transforms and models, and its child groups and
/// includes to visit. Transforms written the 2021 way, directly in the
/// group, apply in document order too, with a warning.
fn group<'a, 'i>(cx: &mut Cx, g: XNode<'a, 'i>) -> Result<(Node, Vec<XNode<'a, 'i>>), SceneError> {
    let mut node = cx.group_node(g);
    let mut children = Vec::new();
    let mut seen_transform = false;
    for c in cx.children(g) {
        match &*tag(c) {
            "transform" => {
                if seen_transform {
                    let span = cx.span(c);
                    cx.warn(span, "a second <transform> in one group; its transforms are applied after the first's");
                }
                seen_transform = true;
                transforms(cx, c, &mut node.transforms)?;
            }
            "translate" | "rotate" | "scale" => push_one(&mut node.transforms, scene_form(cx, c)?),
            "models" => models(cx, c, &mut node.models)?,
            "group" | "input" => children.push(c),
            _ => cx.unknown_element(c, "group", "transform, models, group or input"),
        }
    }
    Ok((node, children))
}

/// A transform written directly in a `<group>`, as the 2021 dialect does.
/// The intent is plain, so it applies (with `<world>`'s defaults: a missing
/// scale factor is 1) with a warning naming the form.
fn scene_form(cx: &mut Cx, c: XNode) -> Result<Transform, SceneError> {
    let name = c.tag_name().name();
    let span = cx.span(c);
    cx.warn(
        span,
        format!(
            "<{name}> directly in <group> is the 2021 <scene> dialect's form (in <world> it goes \
             inside <transform>); applied in document order"
        ),
    );
    match &*tag(c) {
        "translate" => translate(cx, c, "align"),
        "rotate" => crate::scene2021::rotate(cx, c),
        _ => {
            cx.known_attrs(c, &XYZ);
            Ok(Transform::Scale(cx.vec3(c, XYZ, Vec3::ONE)?))
        }
    }
}

/// The children of `<transform>`, in document order.
fn transforms(cx: &mut Cx, t: XNode, out: &mut Few<Transform>) -> Result<(), SceneError> {
    cx.known_attrs(t, &[]);
    for c in cx.children(t) {
        match &*tag(c) {
            "translate" => push_one(out, translate(cx, c, "align")?),
            "rotate" => push_one(out, rotate(cx, c, XYZ)?),
            "scale" => {
                cx.known_attrs(c, &XYZ);
                push_one(out, Transform::Scale(cx.vec3(c, XYZ, Vec3::ONE)?));
            }
            _ => cx.unknown_element(c, "transform", "translate, rotate or scale"),
        }
    }
    Ok(())
}

/// `<translate x y z/>` or the timed form with `<point>` children; both
/// dialects share it (`align_name` is `align` or the 2021 `fwd`).
pub(crate) fn translate(cx: &mut Cx, c: XNode, align_name: &str) -> Result<Transform, SceneError> {
    let time = cx.num(c, "time")?;
    if time.is_some() {
        // Counted before the points are gathered, so a curve of millions
        // of points is refused before anything its size is allocated.
        let n = c.children().filter(|k| k.is_element()).count();
        cx.count_curve_points(c, n)?;
    }
    let points_el: Vec<XNode> = cx.children(c).collect();
    let Some(time) = time else {
        cx.known_attrs(c, &XYZ);
        if !points_el.is_empty() {
            return Err(invalid(
                cx,
                c,
                "<translate> has <point>s but no time (expected time=\"seconds per loop\")",
            ));
        }
        return Ok(Transform::Translate(cx.vec3(c, XYZ, Vec3::ZERO)?));
    };
    cx.known_attrs(c, &["time", align_name, "align", "fwd"]);
    if time <= 0.0 {
        return Err(attr_invalid(
            cx,
            c,
            "time",
            "a loop time in seconds greater than 0",
        ));
    }
    let align = match cx.flag(c, align_name)? {
        Some(v) => v,
        None => cx
            .flag(
                c,
                if align_name == "align" {
                    "fwd"
                } else {
                    "align"
                },
            )?
            .unwrap_or(false),
    };
    let mut points = Vec::with_capacity(points_el.len());
    for p in points_el {
        if tag(p) != "point" {
            cx.unknown_element(p, "translate", "point");
            continue;
        }
        cx.known_attrs(p, &XYZ);
        points.push(cx.vec3(p, XYZ, Vec3::ZERO)?);
    }
    if points.len() < 4 {
        return Err(invalid(
            cx,
            c,
            &format!(
                "a timed <translate> has {} point(s) (expected at least 4 for a Catmull-Rom loop)",
                points.len()
            ),
        ));
    }
    if let Some(problem) = crate::curve_limits::curve_problem(&points, align) {
        return Err(invalid(cx, c, &problem));
    }
    Ok(Transform::CatmullRom {
        points,
        period: time,
        align,
        fixed_up: false,
    })
}

/// `<rotate angle x y z/>` or `<rotate time x y z/>`; `axis` names the axis
/// attributes (the 2021 dialect also accepts `axisX`...).
pub(crate) fn rotate(cx: &mut Cx, c: XNode, axis: [&str; 3]) -> Result<Transform, SceneError> {
    let mut known = vec!["angle", "time"];
    known.extend(axis);
    cx.known_attrs(c, &known);
    let v = cx.vec3(c, axis, Vec3::ZERO)?;
    let v = nonzero(cx, c, v, "the rotation axis")?;
    if let Some(time) = cx.num(c, "time")? {
        if time <= 0.0 {
            return Err(attr_invalid(
                cx,
                c,
                "time",
                "seconds per full turn, greater than 0",
            ));
        }
        if cx.attr(c, "angle").is_some() {
            let span = cx.span(c);
            cx.warn(
                span,
                "<rotate> has both time and angle; the angle is ignored",
            );
        }
        return Ok(Transform::RotateTimed {
            period: time,
            axis: v,
        });
    }
    let angle = cx.required(c, "angle", "degrees, or time= for a timed rotation")?;
    let angle_deg = crate::loader::parse_number(angle.value())
        .ok_or_else(|| cx.bad_value(&angle, "an angle in degrees"))?;
    Ok(Transform::Rotate { angle_deg, axis: v })
}

/// `<models>` with `<model file>` children, each with an optional
/// `<texture file>` and `<color>`.
fn models(cx: &mut Cx, m: XNode, out: &mut Few<Model>) -> Result<(), SceneError> {
    cx.each_item(m, "model", |cx, c| {
        push_one(out, model(cx, c)?);
        Ok(())
    })
}

/// One `<model file>` with its optional `<texture>` and `<color>`.
fn model(cx: &mut Cx, c: XNode) -> Result<Model, SceneError> {
    cx.known_attrs(c, &["file"]);
    let file = cx.required(c, "file", "the model file, such as sphere.3d")?;
    let span = cx.span(c);
    let mesh = cx.mesh(&file, span.clone())?;
    let mut model = Model {
        mesh,
        texture: None,
        material: cx.l.materials.intern(Material::WORLD_DEFAULT),
        material_source: MaterialSource::Default,
        span,
    };
    for k in cx.children(c) {
        model_child(cx, k, &mut model)?;
    }
    Ok(model)
}

/// A `<model>`'s `<texture>` or `<color>` child, applied to `model`; the
/// 2021 reader uses it too for files that mix the forms.
pub(crate) fn model_child(cx: &mut Cx, k: XNode, model: &mut Model) -> Result<(), SceneError> {
    match &*tag(k) {
        "texture" => {
            cx.known_attrs(k, &["file"]);
            let f = cx.required(k, "file", "the image file, such as earth.jpg")?;
            model.texture = Some(cx.texture(&f)?);
        }
        "color" => {
            let material = color(cx, k)?;
            model.material = cx.l.materials.intern(material);
            model.material_source = MaterialSource::Xml;
        }
        _ => cx.unknown_element(k, "model", "texture or color"),
    }
    Ok(())
}

/// Whether a `<light>` uses this dialect's form: position or direction
/// attributes named `posx`/`dirx`…, or colours as child elements.
pub(crate) fn is_world_light(cx: &Cx, c: XNode) -> bool {
    const WORLD_ONLY: [&str; 8] = [
        "posx", "posy", "posz", "dirx", "diry", "dirz", "cutoff", "exponent",
    ];
    WORLD_ONLY.iter().any(|a| cx.attr(c, a).is_some()) || c.children().any(|k| k.is_element())
}

/// Whether a `<light>` is written the 2021 way (`x y z`, `diffR`…): what a
/// `<world>` light never has.
fn is_2021_light(cx: &Cx, c: XNode) -> bool {
    const SCENE_ONLY: [&str; 8] = [
        "x",
        "y",
        "z",
        "diffr",
        "ambr",
        "specr",
        "spotdx",
        "spotcutoff",
    ];
    !is_world_light(cx, c) && SCENE_ONLY.iter().any(|a| cx.attr(c, a).is_some())
}

/// `<color>` with diffuse, ambient, specular, emissive (R G B of 0–255)
/// and shininess; what it leaves out keeps the course's default.
fn color(cx: &mut Cx, k: XNode) -> Result<Material, SceneError> {
    cx.known_attrs(k, &[]);
    let mut mat = Material::WORLD_DEFAULT;
    for c in cx.children(k) {
        match &*tag(c) {
            "diffuse" => mat.diffuse = rgb255(cx, c, mat.diffuse)?,
            "ambient" => mat.ambient = rgb255(cx, c, mat.ambient)?,
            "specular" => mat.specular = rgb255(cx, c, mat.specular)?,
            "emissive" => mat.emissive = rgb255(cx, c, mat.emissive)?,
            "shininess" => {
                cx.known_attrs(c, &["value"]);
                mat.shininess = shininess(cx, c, "value", mat.shininess)?;
            }
            _ => cx.unknown_element(
                c,
                "color",
                "diffuse, ambient, specular, emissive or shininess",
            ),
        }
    }
    Ok(mat)
}

/// A shininess exponent; OpenGL takes 0–128, so more is clamped with a warning.
pub(crate) fn shininess(
    cx: &mut Cx,
    c: XNode,
    name: &str,
    default: f32,
) -> Result<f32, SceneError> {
    let v = cx.num_or(c, name, default)?;
    if (0.0..=128.0).contains(&v) {
        return Ok(v);
    }
    let span = cx.span(c);
    cx.warn(span, format!("shininess {v} is outside 0–128; clamped"));
    Ok(v.clamp(0.0, 128.0))
}

/// `R G B` attributes of 0–255, normalised to 0–1. A component left out
/// keeps `default`'s; out-of-range values are clamped with a warning.
fn rgb255(cx: &mut Cx, c: XNode, default: Vec3) -> Result<Vec3, SceneError> {
    cx.known_attrs(c, &["r", "g", "b"]);
    let v = cx.vec3(c, ["r", "g", "b"], default * 255.0)?;
    warn_if_unit_colour(cx, c);
    let clamped = v.clamp(Vec3::ZERO, Vec3::splat(255.0));
    if clamped != v {
        let span = cx.span(c);
        cx.warn(span, "colour components are 0–255; clamped");
    }
    Ok(clamped / 255.0)
}

/// Warns when every component written on a colour element is 0–1 and one
/// is above 0, as the 2021 dialect and most tools write colours: in
/// `<world>` that is nearly black. The value is kept as written.
fn warn_if_unit_colour(cx: &mut Cx, c: XNode) {
    let written: Vec<(String, &str, f32)> = ["r", "g", "b"]
        .iter()
        .filter_map(|n| cx.attr(c, n))
        .filter_map(|a| Some((a.name().to_string(), a.value(), parse_number(a.value())?)))
        .collect();
    let unit = written.iter().all(|(_, _, v)| (0.0..=1.0).contains(v));
    if written.is_empty() || !unit || written.iter().all(|(_, _, v)| *v == 0.0) {
        return;
    }
    let as_written: Vec<String> = written
        .iter()
        .map(|(n, raw, _)| format!("{n}=\"{}\"", raw.trim()))
        .collect();
    let meant: Vec<String> = written
        .iter()
        .map(|(n, _, v)| format!("{n}=\"{}\"", (v * 255.0).round()))
        .collect();
    let span = cx.span(c);
    cx.warn(
        span,
        format!(
            "colours in <world> are 0–255, so {} reads as nearly black; did you mean {}? (kept as written)",
            as_written.join(" "),
            meant.join(" ")
        ),
    );
}

/// `<lights>` with `<light type=...>` children.
fn lights(cx: &mut Cx, ls: XNode, out: &mut Vec<Light>) -> Result<(), SceneError> {
    cx.each_item(ls, "light", |cx, c| {
        cx.count_light(c, out.len())?;
        out.push(light(cx, c)?);
        Ok(())
    })
}

/// One world light: `type` point, directional or spot(light), positions and
/// directions as attributes, colours and attenuation as child elements.
pub(crate) fn light(cx: &mut Cx, c: XNode) -> Result<Light, SceneError> {
    if is_2021_light(cx, c) {
        let span = cx.span(c);
        cx.warn(
            span,
            "this <light> is written the 2021 <scene> way (x y z, diffR…); read as such",
        );
        return crate::scene2021::light(cx, c);
    }
    let ty = cx.required(c, "type", "point, directional or spot")?;
    let pos = ["posx", "posy", "posz"];
    let dir = ["dirx", "diry", "dirz"];
    let has = |names: [&str; 3]| {
        c.attributes()
            .any(|a| names.contains(&a.name().to_ascii_lowercase().as_str()))
    };
    let (has_pos, has_dir) = (has(pos), has(dir));
    let kind = match ty.value().trim().to_ascii_lowercase().as_str() {
        "point" => {
            cx.known_attrs(c, &["type", "posx", "posy", "posz"]);
            at_origin_warning(cx, c, has_pos);
            LightKind::Point {
                position: cx.vec3(c, pos, Vec3::ZERO)?,
            }
        }
        "directional" => {
            cx.known_attrs(c, &["type", "dirx", "diry", "dirz"]);
            if !has_dir {
                return Err(invalid(
                    cx,
                    c,
                    "a directional light needs its direction (expected dirX, dirY and dirZ)",
                ));
            }
            let d = cx.vec3(c, dir, Vec3::ZERO)?;
            LightKind::Directional {
                direction: nonzero(cx, c, d, "the light direction")?,
            }
        }
        "spot" | "spotlight" => {
            let known = [
                "type", "posx", "posy", "posz", "dirx", "diry", "dirz", "cutoff", "exponent",
            ];
            cx.known_attrs(c, &known);
            at_origin_warning(cx, c, has_pos);
            let cutoff = cx.num_or(c, "cutoff", 180.0)?;
            let exponent = cx.num_or(c, "exponent", 0.0)?;
            let d = cx.vec3(c, dir, Vec3::new(0.0, 0.0, -1.0))?;
            LightKind::Spot {
                position: cx.vec3(c, pos, Vec3::ZERO)?,
                direction: nonzero(cx, c, d, "the spot direction")?,
                cutoff_deg: common::check_cutoff(cx, c, "cutoff", cutoff)?,
                exponent: common::check_exponent(cx, c, "exponent", exponent)?,
            }
        }
        _ => return Err(cx.bad_value(&ty, "a light type: point, directional or spot")),
    };
    let mut light = Light::gl_default(kind);
    for k in cx.children(c) {
        match &*tag(k) {
            "diffuse" => light.diffuse = rgb255(cx, k, light.diffuse)?,
            "ambient" => light.ambient = rgb255(cx, k, light.ambient)?,
            "specular" => light.specular = rgb255(cx, k, light.specular)?,
            "attenuation" => light.attenuation = attenuation(cx, k, light.attenuation)?,
            _ => cx.unknown_element(k, "light", "diffuse, ambient, specular or attenuation"),
        }
    }
    Ok(light)
}

/// A point or spot light without any of posX, posY, posZ sits at the
/// origin, often inside the model it was meant to light: said so.
fn at_origin_warning(cx: &mut Cx, c: XNode, has_pos: bool) {
    if !has_pos {
        let span = cx.span(c);
        cx.warn(
            span,
            "this light has no posX, posY or posZ; it is at the origin",
        );
    }
}

/// `<attenuation constant linear quadratic/>`, each ≥ 0, not all 0.
fn attenuation(cx: &mut Cx, k: XNode, default: [f32; 3]) -> Result<[f32; 3], SceneError> {
    cx.known_attrs(k, &["constant", "linear", "quadratic"]);
    let v = cx.vec3(k, ["constant", "linear", "quadratic"], Vec3::from(default))?;
    check_attenuation(cx, k, v)
}

/// Attenuation factors must be non-negative and not all zero.
pub(crate) fn check_attenuation(cx: &Cx, k: XNode, v: Vec3) -> Result<[f32; 3], SceneError> {
    if v.min_element() < 0.0 || v == Vec3::ZERO {
        return Err(invalid(
            cx,
            k,
            "attenuation factors must be ≥ 0 and not all 0 (expected e.g. constant=\"1\" linear=\"0\" quadratic=\"0\")",
        ));
    }
    Ok(v.to_array())
}

//! Splicing a group's static transform in its file's dialect: setting the
//! first one of its kind, or inserting one in the loader's order (inside
//! `<transform>` in a course file). Separate because it is the one edit
//! that depends on the dialect.

use std::ops::Range;

use roxmltree::Node;

use super::attrs::set_attrs;
use super::find::{elements, named};
use super::layout::insert_child;
use super::parse::{Parsed, at_error};
use crate::{EditError, StaticTransform};

/// Whether `n` is a static transform of the kind `kind` names.
fn is_static(n: Node, kind: &str) -> bool {
    named(n, kind) && n.attribute("time").is_none() && elements(n).next().is_none()
}

fn fmt(v: f32) -> String {
    if v == 0.0 { "0".into() } else { format!("{v}") }
}

pub(super) fn set_transform(
    p: &Parsed,
    group: Node,
    t: StaticTransform,
) -> Result<(Range<usize>, String), EditError> {
    let root = p.xml.root_element().tag_name().name().to_ascii_lowercase();
    let world = root == "world";
    if !named(group, "group") {
        return Err(at_error(
            p.file,
            group.range().start,
            format!("expected a <group>, found <{}>", group.tag_name().name()),
        ));
    }
    let finite = match t {
        StaticTransform::Translate(v) | StaticTransform::Scale(v) => v.is_finite(),
        StaticTransform::Rotate { angle_deg, axis } => angle_deg.is_finite() && axis.is_finite(),
    };
    if !finite {
        return Err(at_error(
            p.file,
            group.range().start,
            format!("{t:?} is not finite (expected finite numbers, as the loader requires)"),
        ));
    }
    let (kind, values): (&str, Vec<(&str, String)>) = match t {
        StaticTransform::Translate(v) => (
            "translate",
            vec![("x", fmt(v.x)), ("y", fmt(v.y)), ("z", fmt(v.z))],
        ),
        StaticTransform::Scale(v) => (
            "scale",
            vec![("x", fmt(v.x)), ("y", fmt(v.y)), ("z", fmt(v.z))],
        ),
        StaticTransform::Rotate { angle_deg, axis } => {
            let names = if world {
                ["x", "y", "z"]
            } else {
                ["axisX", "axisY", "axisZ"]
            };
            (
                "rotate",
                vec![
                    ("angle", fmt(angle_deg)),
                    (names[0], fmt(axis.x)),
                    (names[1], fmt(axis.y)),
                    (names[2], fmt(axis.z)),
                ],
            )
        }
    };
    let holder = if world {
        elements(group).find(|c| named(*c, "transform"))
    } else {
        Some(group)
    };
    if let Some(h) = holder
        && let Some(existing) = elements(h).find(|c| is_static(*c, kind))
    {
        return Ok(set_attrs(p, existing, &values));
    }
    let attrs: String = values
        .iter()
        .map(|(n, v)| format!(" {n}=\"{v}\""))
        .collect();
    let markup = format!("<{kind}{attrs}/>");
    let is_transform = |c: Node| ["translate", "rotate", "scale"].iter().any(|k| named(c, k));
    let index_in = |h: Node| -> usize {
        let kids: Vec<Node> = elements(h).collect();
        let leading = kids.iter().take_while(|c| is_transform(**c)).count();
        match kind {
            "translate" => 0,
            "rotate" => kids[..leading]
                .iter()
                .rposition(|c| named(*c, "translate"))
                .map_or(0, |i| i + 1),
            _ => leading,
        }
    };
    Ok(match holder {
        Some(h) => insert_child(p, h, index_in(h), &markup),
        None => insert_child(p, group, 0, &format!("<transform>{markup}</transform>")),
    })
}

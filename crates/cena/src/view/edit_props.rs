//! Lights, materials, textures and the camera as edits of their XML, in
//! each dialect's own forms: the course's `<world>` writes colours as
//! `<diffuse R G B/>` children (0–255) and positions as `posx`…; the 2021
//! `<scene>` writes them as attributes (`diffR`…, 0–1; `x y z`). Missing
//! children are inserted; attributes keep the spelling the file uses.

use cena_edit::{Dialect, Document, Edit, ElemRef, escape_attr};
use cena_scene::LightKind;
use glam::Vec3;

/// A value of a light, as the panel edits it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightField {
    Position(Vec3),
    Direction(Vec3),
    Diffuse(Vec3),
    Ambient(Vec3),
    Specular(Vec3),
    Attenuation([f32; 3]),
    Cutoff(f32),
}

/// A model's material colour or shininess.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MaterialField {
    Diffuse(Vec3),
    Ambient(Vec3),
    Specular(Vec3),
    Emissive(Vec3),
    Shininess(f32),
}

/// A number as written back: short, no `-0`.
pub fn num(v: f32) -> String {
    let v = if v == 0.0 { 0.0 } else { v };
    let s = format!("{:.4}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

fn byte(v: f32) -> String {
    format!("{}", (v.clamp(0.0, 1.0) * 255.0).round() as u32)
}

fn set(doc: &Document, at: &ElemRef, attrs: &[(&str, String)]) -> Vec<Edit> {
    attrs
        .iter()
        .map(|(name, value)| Edit::SetAttr {
            at: at.clone(),
            name: doc
                .attr_spelling(at, name)
                .unwrap_or_else(|| name.to_string()),
            value: value.clone(),
        })
        .collect()
}

/// Sets attributes of the element reached from `at` by the child `path`
/// (`["color", "diffuse"]`), inserting the missing part of the path.
fn set_nested(doc: &Document, at: &ElemRef, path: &[&str], attrs: &[(&str, String)]) -> Vec<Edit> {
    let Some((first, rest)) = path.split_first() else {
        return set(doc, at, attrs);
    };
    if let Some(child) = doc.child(at, first) {
        return set_nested(doc, &child, rest, attrs);
    }
    let a: String = attrs
        .iter()
        .map(|(n, v)| format!(" {n}=\"{}\"", escape_attr(v)))
        .collect();
    let mut markup = match rest.last() {
        Some(last) => format!("<{last}{a}/>"),
        None => format!("<{first}{a}/>"),
    };
    if !rest.is_empty() {
        for tag in rest[..rest.len() - 1].iter().rev() {
            markup = format!("<{tag}>{markup}</{tag}>");
        }
        markup = format!("<{first}>{markup}</{first}>");
    }
    vec![Edit::InsertElement {
        parent: at.clone(),
        index: usize::MAX,
        markup,
    }]
}

fn rgb255(c: Vec3) -> [(&'static str, String); 3] {
    [("R", byte(c.x)), ("G", byte(c.y)), ("B", byte(c.z))]
}

fn xyz(p: [&'static str; 3], v: Vec3) -> [(&'static str, String); 3] {
    [(p[0], num(v.x)), (p[1], num(v.y)), (p[2], num(v.z))]
}

/// The `<light>` elements of the scene file, in the loader's order.
pub fn lights(doc: &Document) -> Vec<ElemRef> {
    let root = Document::root(0);
    doc.children(&root, "lights")
        .iter()
        .flat_map(|l| doc.children(l, "light"))
        .collect()
}

/// The edits that set one field of light `at` (of kind `kind`).
pub fn light_edits(doc: &Document, at: &ElemRef, kind: &LightKind, f: LightField) -> Vec<Edit> {
    // A 2021 file may hold a light written the course way: follow it.
    let world = doc.dialect(at.file) == Some(Dialect::World)
        || doc.attr(at, "posx").is_some()
        || doc.attr(at, "dirx").is_some()
        || doc.child(at, "diffuse").is_some();
    if world {
        return match f {
            LightField::Position(v) => set(doc, at, &xyz(["posx", "posy", "posz"], v)),
            LightField::Direction(v) => set(doc, at, &xyz(["dirx", "diry", "dirz"], v)),
            LightField::Cutoff(c) => set(doc, at, &[("cutoff", num(c))]),
            LightField::Diffuse(c) => set_nested(doc, at, &["diffuse"], &rgb255(c)),
            LightField::Ambient(c) => set_nested(doc, at, &["ambient"], &rgb255(c)),
            LightField::Specular(c) => set_nested(doc, at, &["specular"], &rgb255(c)),
            LightField::Attenuation(a) => set_nested(
                doc,
                at,
                &["attenuation"],
                &[
                    ("constant", num(a[0])),
                    ("linear", num(a[1])),
                    ("quadratic", num(a[2])),
                ],
            ),
        };
    }
    let spot = matches!(kind, LightKind::Spot { .. });
    match f {
        LightField::Position(v) => set(doc, at, &xyz(["x", "y", "z"], v)),
        LightField::Direction(v) if spot => {
            let dz = if doc.attr(at, "specdz").is_some() {
                "specdz"
            } else {
                "spotdz"
            };
            set(doc, at, &xyz(["spotdx", "spotdy", dz], v))
        }
        LightField::Direction(v) => set(doc, at, &xyz(["x", "y", "z"], v)),
        LightField::Cutoff(c) => set(doc, at, &[("spotcutoff", num(c))]),
        LightField::Diffuse(c) => set(doc, at, &xyz(["diffR", "diffG", "diffB"], c)),
        LightField::Ambient(c) => set(doc, at, &xyz(["ambR", "ambG", "ambB"], c)),
        LightField::Specular(c) => set(doc, at, &xyz(["specR", "specG", "specB"], c)),
        LightField::Attenuation(a) => {
            set(doc, at, &xyz(["attFX", "attFY", "attFZ"], Vec3::from(a)))
        }
    }
}

/// The `<model>` elements of a group, in the loader's order.
pub fn models(doc: &Document, group: &ElemRef) -> Vec<ElemRef> {
    doc.children(group, "models")
        .iter()
        .flat_map(|m| doc.children(m, "model"))
        .collect()
}

/// The edits that set one material field of model `at`.
pub fn material_edits(doc: &Document, at: &ElemRef, f: MaterialField) -> Vec<Edit> {
    if doc.dialect(at.file) == Some(Dialect::World) {
        let (tag, c) = match f {
            MaterialField::Diffuse(c) => ("diffuse", c),
            MaterialField::Ambient(c) => ("ambient", c),
            MaterialField::Specular(c) => ("specular", c),
            MaterialField::Emissive(c) => ("emissive", c),
            MaterialField::Shininess(s) => {
                return set_nested(doc, at, &["color", "shininess"], &[("value", num(s))]);
            }
        };
        return set_nested(doc, at, &["color", tag], &rgb255(c));
    }
    match f {
        MaterialField::Diffuse(c) => set(doc, at, &xyz(["diffR", "diffG", "diffB"], c)),
        MaterialField::Ambient(c) => set(doc, at, &xyz(["ambR", "ambG", "ambB"], c)),
        MaterialField::Specular(c) => set(doc, at, &xyz(["specR", "specG", "specB"], c)),
        MaterialField::Emissive(c) => set(doc, at, &xyz(["emissR", "emissG", "emissB"], c)),
        MaterialField::Shininess(s) => set(doc, at, &[("shine", num(s))]),
    }
}

/// The edits that set model `at`'s texture file.
pub fn texture_edits(doc: &Document, at: &ElemRef, file: &str) -> Vec<Edit> {
    if doc.dialect(at.file) == Some(Dialect::World) {
        set_nested(doc, at, &["texture"], &[("file", file.to_string())])
    } else {
        set(doc, at, &[("texture", file.to_string())])
    }
}

/// The edits that make the scene's `<camera>` this view.
pub fn camera_edits(doc: &Document, eye: Vec3, target: Vec3, up: Vec3) -> Vec<Edit> {
    let root = Document::root(0);
    let Some(cam) = doc.child(&root, "camera") else {
        let markup = format!(
            "<camera><position x=\"{}\" y=\"{}\" z=\"{}\"/><lookAt x=\"{}\" y=\"{}\" z=\"{}\"/><up x=\"{}\" y=\"{}\" z=\"{}\"/></camera>",
            num(eye.x),
            num(eye.y),
            num(eye.z),
            num(target.x),
            num(target.y),
            num(target.z),
            num(up.x),
            num(up.y),
            num(up.z)
        );
        return vec![Edit::InsertElement {
            parent: root,
            index: 0,
            markup,
        }];
    };
    let mut edits = set_nested(doc, &cam, &["position"], &xyz(["x", "y", "z"], eye));
    edits.extend(set_nested(
        doc,
        &cam,
        &["lookAt"],
        &xyz(["x", "y", "z"], target),
    ));
    edits.extend(set_nested(doc, &cam, &["up"], &xyz(["x", "y", "z"], up)));
    edits
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(2.50001), "2.5");
        assert_eq!(num(-0.00001), "0");
        assert_eq!(byte(0.5), "128");
    }
}

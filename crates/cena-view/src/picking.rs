//! Clicking a model: a ray against each instance's bounding sphere (coarse,
//! but cheap and independent of the GPU), and the names the panel shows.

use cena_scene::{NodeId, Scene};
use glam::Vec3;

/// The nearest sphere the ray enters (or starts inside), as its index.
/// `dir` must be unit length.
pub fn pick(
    origin: Vec3,
    dir: Vec3,
    spheres: impl IntoIterator<Item = (usize, Vec3, f32)>,
) -> Option<usize> {
    let mut best: Option<(f32, usize)> = None;
    for (i, c, r) in spheres {
        let Some(t) = ray_sphere(origin, dir, c, r) else {
            continue;
        };
        if best.is_none_or(|(bt, _)| t < bt) {
            best = Some((t, i));
        }
    }
    best.map(|(_, i)| i)
}

/// Distance along the ray to the sphere's surface, 0 when inside.
fn ray_sphere(origin: Vec3, dir: Vec3, centre: Vec3, radius: f32) -> Option<f32> {
    let oc = origin - centre;
    let b = oc.dot(dir);
    let c = oc.length_squared() - radius * radius;
    if c <= 0.0 {
        return Some(0.0);
    }
    let disc = b * b - c;
    if disc < 0.0 || b > 0.0 {
        return None;
    }
    Some(-b - disc.sqrt())
}

/// A node as the panel names it: the `name`s from the root down, with
/// unnamed groups shown as `group N` (1-based among their siblings).
pub fn node_path(scene: &Scene, node: NodeId) -> String {
    let mut parts = Vec::new();
    let mut cur = Some(node);
    while let Some(id) = cur {
        let Some(n) = scene.nodes.get(id.0 as usize) else {
            break;
        };
        let siblings = match n.parent {
            Some(p) => scene.nodes.get(p.0 as usize).map(|p| p.children.as_slice()),
            None => Some(scene.roots.as_slice()),
        };
        let index = siblings
            .and_then(|s| s.iter().position(|c| *c == id))
            .map_or(0, |i| i + 1);
        parts.push(match &n.name {
            Some(name) if !name.is_empty() => name.to_string(),
            _ => format!("group {index}"),
        });
        cur = n.parent;
    }
    parts.reverse();
    parts.join(" / ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_the_nearest_sphere_on_the_ray() {
        let spheres = [
            (0, Vec3::new(0.0, 0.0, -10.0), 1.0),
            (1, Vec3::new(0.0, 0.0, -5.0), 1.0),
            (2, Vec3::new(3.0, 0.0, -2.0), 1.0),
        ];
        assert_eq!(pick(Vec3::ZERO, -Vec3::Z, spheres), Some(1));
        assert_eq!(pick(Vec3::ZERO, Vec3::Z, spheres), None, "behind the eye");
        assert_eq!(pick(Vec3::ZERO, Vec3::X, spheres), None);
        let inside = [(7, Vec3::ZERO, 2.0), (8, Vec3::new(0.0, 0.0, -1.0), 0.1)];
        assert_eq!(pick(Vec3::ZERO, -Vec3::Z, inside), Some(7));
    }

    #[test]
    fn paths_use_names_and_sibling_numbers() {
        let xml = r#"<world>
          <group name="Sun"><models><model file="a.3d"/></models>
            <group><models><model file="a.3d"/></models></group>
            <group name="Earth"><group><models><model file="a.3d"/></models></group></group>
          </group>
        </world>"#;
        let opts = cena_scene::LoadOptions { check_files: false };
        let scene = cena_scene::load_str_with(xml, "s.xml".as_ref(), &opts).unwrap();
        let paths: Vec<String> = scene
            .world_transforms(0.0)
            .iter()
            .map(|i| node_path(&scene, i.node))
            .collect();
        assert_eq!(paths, ["Sun", "Sun / group 1", "Sun / Earth / group 1"]);
    }

    #[test]
    fn grazing_ray_hits_and_a_near_miss_does_not() {
        let s = [(0, Vec3::new(0.0, 0.999, -5.0), 1.0)];
        assert_eq!(pick(Vec3::ZERO, -Vec3::Z, s), Some(0));
        let s = [(0, Vec3::new(0.0, 1.001, -5.0), 1.0)];
        assert_eq!(pick(Vec3::ZERO, -Vec3::Z, s), None);
    }
}

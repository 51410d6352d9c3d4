//! The 2021 dialect's `<color>`: OpenGL state, not scope.
//!
//! The 2021 engine called `glColor3f` where it met a `<color>` while drawing
//! the tree in document order, with `GL_COLOR_MATERIAL` on in its default
//! mode. So a colour sets the ambient and diffuse of everything drawn after
//! it (later siblings and their children too, and the models of a group
//! that come after a child group that set one) until the next `<color>`,
//! and it carries over into the next frame: the skybox, drawn first, resets
//! it to white, but without a skybox the models before the first `<color>`
//! take the last colour of the frame before. We draw that steady state, as
//! a screenshot after a few frames shows it.
//!
//! The loader reads groups in its own order, so each `<color>` and each
//! model records where it is in the flattened document (a [`DocKey`]); once
//! the whole scene is read, [`ColorState::apply`] gives each model the last
//! colour before it.

use glam::Vec3;

use crate::loader::Materials;
use crate::model::{MaterialSource, Node, NodeId};

/// A position in the document with its includes spliced in: the byte
/// offsets of the enclosing `<input>` elements, outermost first, then the
/// element's own. Keys compare in document order.
pub(crate) type DocKey = Vec<u32>;

/// The colours and the models they reach, gathered while loading.
#[derive(Debug, Default)]
pub(crate) struct ColorState {
    /// Every `<color>`: where it is and its value.
    colors: Vec<(DocKey, Vec3)>,
    /// Every model that follows the state: where it is, its node and index.
    models: Vec<(DocKey, NodeId, u32)>,
    /// Whether the scene was told that `ambR`/`diffR` are replaced.
    pub warned_replaced: bool,
}

/// The current colour before any `<color>`: OpenGL's initial white.
const INITIAL: Vec3 = Vec3::ONE;

impl ColorState {
    /// A `<color>` at `key`.
    pub fn set(&mut self, key: DocKey, value: Vec3) {
        self.colors.push((key, value));
    }

    /// A model at `key` whose ambient and diffuse follow the state.
    pub fn model(&mut self, key: DocKey, node: NodeId, index: u32) {
        self.models.push((key, node, index));
    }

    /// Adds what `file` recorded (keys relative to its own text, nodes by
    /// its entry ids) for one place it is spliced in: each key after
    /// `prefix` (the offsets of the `<input>`s that lead there), each node
    /// through `node`.
    pub fn splice(&mut self, file: &ColorState, prefix: &[u32], node: impl Fn(NodeId) -> NodeId) {
        let key = |k: &DocKey| -> DocKey { prefix.iter().chain(k).copied().collect() };
        self.colors
            .extend(file.colors.iter().map(|(k, v)| (key(k), *v)));
        self.models
            .extend(file.models.iter().map(|(k, n, i)| (key(k), node(*n), *i)));
    }

    /// Gives every recorded model the colour in force where it is drawn,
    /// in the steady state: a frame starts white when a skybox (drawn
    /// first) resets the colour, else with the document's last colour.
    /// The models' new materials are shared through `materials`.
    pub fn apply(mut self, nodes: &mut [Node], has_skybox: bool, materials: &mut Materials) {
        self.colors.sort_by(|a, b| a.0.cmp(&b.0));
        let start = match self.colors.last() {
            Some((_, last)) if !has_skybox => Some(*last),
            _ => None,
        };
        for (key, node, index) in self.models {
            let before = self.colors.partition_point(|(k, _)| *k < key);
            let color = before.checked_sub(1).map(|i| self.colors[i].1).or(start);
            let Some(model) = nodes
                .get_mut(node.0 as usize)
                .and_then(|n| n.models.get_mut(index as usize))
            else {
                continue;
            };
            let mut material = *model.material;
            material.ambient = color.unwrap_or(INITIAL);
            material.diffuse = color.unwrap_or(INITIAL);
            model.material = materials.intern(material);
            if color.is_some() {
                model.material_source = MaterialSource::Xml;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Material, MeshId, Model, Span};

    fn node(models: usize) -> Node {
        let model = Model {
            mesh: MeshId(0),
            texture: None,
            material: Material::GL_DEFAULT.into(),
            material_source: MaterialSource::Default,
            span: Span::default(),
        };
        Node {
            name: None,
            parent: None,
            transforms: Default::default(),
            models: vec![model; models].into(),
            children: Vec::new(),
            span: Span::default(),
        }
    }

    fn diffuse(nodes: &[Node]) -> Vec<f32> {
        nodes[0]
            .models
            .iter()
            .map(|m| m.material.diffuse.x)
            .collect()
    }

    #[test]
    fn a_colour_reaches_what_follows_it_in_document_order() {
        let mut nodes = vec![node(3)];
        let mut s = ColorState::default();
        s.model(vec![10], NodeId(0), 0);
        s.set(vec![20], Vec3::splat(0.5));
        s.model(vec![30], NodeId(0), 1);
        s.set(vec![40], Vec3::splat(0.25));
        s.model(vec![50], NodeId(0), 2);
        s.apply(&mut nodes, true, &mut Materials::default());
        assert_eq!(diffuse(&nodes), vec![1.0, 0.5, 0.25]);
        assert_eq!(nodes[0].models[0].material_source, MaterialSource::Default);
        assert_eq!(nodes[0].models[1].material_source, MaterialSource::Xml);
        assert_eq!(nodes[0].models[1].material.ambient, Vec3::splat(0.5));
    }

    #[test]
    fn without_a_skybox_the_last_colour_wraps_round_to_the_start() {
        let mut nodes = vec![node(2)];
        let mut s = ColorState::default();
        s.model(vec![10], NodeId(0), 0);
        s.set(vec![20], Vec3::splat(0.5));
        s.set(vec![25], Vec3::splat(0.75));
        s.model(vec![30], NodeId(0), 1);
        s.apply(&mut nodes, false, &mut Materials::default());
        assert_eq!(diffuse(&nodes), vec![0.75, 0.75]);
    }

    #[test]
    fn an_include_sorts_by_the_position_of_its_input() {
        // A colour inside an include at byte 5 of the outer file comes
        // before a model at byte 9 of the outer file, and after one at 3.
        let mut nodes = vec![node(2)];
        let mut s = ColorState::default();
        s.model(vec![3], NodeId(0), 0);
        s.set(vec![5, 400], Vec3::splat(0.5));
        s.model(vec![9], NodeId(0), 1);
        s.apply(&mut nodes, true, &mut Materials::default());
        assert_eq!(diffuse(&nodes), vec![1.0, 0.5]);
    }

    #[test]
    fn no_colour_at_all_leaves_white() {
        let mut nodes = vec![node(1)];
        let mut s = ColorState::default();
        s.model(vec![3], NodeId(0), 0);
        s.apply(&mut nodes, false, &mut Materials::default());
        assert_eq!(nodes[0].models[0].material.diffuse, Vec3::ONE);
        assert_eq!(nodes[0].models[0].material.ambient, Vec3::ONE);
    }
}

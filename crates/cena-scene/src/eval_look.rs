//! What the compiled program (`eval_program`) copies into each instance:
//! a model's look (mesh, texture, material), each distinct one kept once.

use glam::{Mat4, Vec3};

use crate::model::{Instance, Material, MaterialSource, MeshId, NodeId, TextureId};

/// A look by its exact bits: mesh, texture, the material's 13 numbers and
/// whether the XML wrote it.
pub(crate) type LookKey = (u32, Option<u32>, [u32; 13], bool);

/// What an instance of a model copies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Look {
    pub mesh: MeshId,
    pub texture: Option<TextureId>,
    pub material: Material,
    pub material_source: MaterialSource,
}

impl Look {
    /// Exact bits, so only identical looks are shared.
    pub fn key(&self) -> LookKey {
        let m = &self.material;
        let mut bits = [0; 13];
        for (k, v) in [m.diffuse, m.ambient, m.specular, m.emissive]
            .iter()
            .enumerate()
        {
            bits[3 * k..3 * k + 3].copy_from_slice(&v.to_array().map(f32::to_bits));
        }
        bits[12] = m.shininess.to_bits();
        (
            self.mesh.0,
            self.texture.map(|t| t.0),
            bits,
            self.material_source == MaterialSource::Xml,
        )
    }
}

/// Filler for the output's slots before they are all overwritten.
pub(crate) const PLACEHOLDER: Instance = Instance {
    node: NodeId(0),
    model: 0,
    mesh: MeshId(0),
    texture: None,
    material: Material {
        diffuse: Vec3::ZERO,
        ambient: Vec3::ZERO,
        specular: Vec3::ZERO,
        emissive: Vec3::ZERO,
        shininess: 0.0,
    },
    material_source: MaterialSource::Default,
    world: Mat4::IDENTITY,
    rigid: true,
};

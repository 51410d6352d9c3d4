//! Plain-old-data layouts shared with the WGSL shaders. Every field is a
//! 16-byte vector so the Rust and WGSL layouts agree without padding rules.

use bytemuck::{Pod, Zeroable};
use cena_scene::Material;
use glam::{Mat4, Vec3};

/// Per-instance vertex data: world matrix and material. The shaders derive
/// the normal matrix from the world matrix (`normal_matrix` in
/// common.wgsl), so an instance is 128 bytes, not 176, of what the CPU
/// writes every frame.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub(crate) struct InstanceRaw {
    pub model: [[f32; 4]; 4],
    /// xyz diffuse; w 1, or the object-space radius of an impostor's sphere.
    pub diffuse: [f32; 4],
    pub ambient: [f32; 4],
    /// xyz specular, w shininess.
    pub specular: [f32; 4],
    pub emissive: [f32; 4],
}

impl InstanceRaw {
    pub fn new(world: Mat4, m: &Material) -> Self {
        let v4 = |v: Vec3, w: f32| [v.x, v.y, v.z, w];
        Self {
            model: world.to_cols_array_2d(),
            diffuse: v4(m.diffuse, 1.0),
            ambient: v4(m.ambient, 1.0),
            specular: v4(m.specular, m.shininess),
            emissive: v4(m.emissive, 1.0),
        }
    }

    /// An instance that draws in world space with a white material, for
    /// overlays (axes, curves) and the skybox.
    pub fn plain(world: Mat4) -> Self {
        let white = Material {
            diffuse: Vec3::ONE,
            ambient: Vec3::ZERO,
            specular: Vec3::ZERO,
            emissive: Vec3::ZERO,
            shininess: 0.0,
        };
        Self::new(world, &white)
    }

    /// Vertex attributes at shader locations 3..=10.
    pub const ATTRIBUTES: [wgpu::VertexAttribute; 8] = wgpu::vertex_attr_array![
        3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4,
        7 => Float32x4, 8 => Float32x4, 9 => Float32x4, 10 => Float32x4
    ];

    pub fn layout() -> wgpu::VertexBufferLayout<'static> {
        wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Self>() as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &Self::ATTRIBUTES,
        }
    }
}

/// Per-frame uniforms.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub(crate) struct Globals {
    pub view: [[f32; 4]; 4],
    pub view_proj: [[f32; 4]; 4],
    /// Inverse of `proj * rotation-only view`, for the equirect sky.
    pub sky_inv: [[f32; 4]; 4],
    /// xyz global ambient.
    pub global_ambient: [f32; 4],
    /// x light count, y lighting on (1/0), z the normal rule
    /// (`RenderOptions::normal_rule_flag`), w unused.
    pub flags: [u32; 4],
    /// Eye to clip.
    pub proj: [[f32; 4]; 4],
}

/// A light in eye space, as the shader reads it.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub(crate) struct LightRaw {
    /// Eye-space position (w = 1) or direction towards the light (w = 0).
    pub position: [f32; 4],
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    /// xyz eye-space spot direction (unit), w cos(cutoff); w < -1 means no spot.
    pub spot: [f32; 4],
    /// Constant, linear, quadratic attenuation and the spot exponent.
    pub attenuation: [f32; 4],
}

/// One vertex of an overlay line (axes, curves, normals, bounds).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub(crate) struct LineVertex {
    pub position: [f32; 3],
    /// xyz a model-space normal, w a world-space length to move along it
    /// (0 for ordinary points). Lets normals be drawn instanced.
    pub offset: [f32; 4],
    pub color: [f32; 4],
}

impl LineVertex {
    pub fn at(p: Vec3, color: [f32; 4]) -> Self {
        Self {
            position: p.to_array(),
            offset: [0.0; 4],
            color,
        }
    }

    pub const ATTRIBUTES: [wgpu::VertexAttribute; 3] =
        wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4, 2 => Float32x4];

    pub fn layout() -> wgpu::VertexBufferLayout<'static> {
        wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Self>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &Self::ATTRIBUTES,
        }
    }
}

/// A vertex of the expanded wireframe buffer: position plus barycentric
/// coordinates, for adapters without line polygon mode.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub(crate) struct BaryVertex {
    pub position: [f32; 3],
    pub bary: [f32; 3],
}

impl BaryVertex {
    pub const ATTRIBUTES: [wgpu::VertexAttribute; 2] =
        wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];

    pub fn layout() -> wgpu::VertexBufferLayout<'static> {
        wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Self>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &Self::ATTRIBUTES,
        }
    }
}

/// The mesh vertex layout: `cena_mesh::Vertex` as uploaded.
pub(crate) fn mesh_vertex_layout() -> wgpu::VertexBufferLayout<'static> {
    const ATTRS: [wgpu::VertexAttribute; 3] =
        wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x2];
    wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<cena_mesh::Vertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &ATTRS,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_match_the_wgsl_structs() {
        assert_eq!(std::mem::size_of::<InstanceRaw>(), 8 * 16);
        assert_eq!(std::mem::size_of::<LightRaw>(), 6 * 16);
        assert_eq!(std::mem::size_of::<Globals>(), 4 * 64 + 2 * 16);
        assert_eq!(std::mem::size_of::<cena_mesh::Vertex>(), 32);
    }
}

//! The frame's uniforms on the GPU: the globals (camera, ambient, flags)
//! and the light list, with the bind group (group 0) that holds both.

use cena_scene::Scene;
use glam::Vec4;

use crate::frame::Frame;
use crate::gpu::Gpu;
use crate::gpu_types::{Globals, LightRaw};
use crate::pipelines::Pipelines;
use crate::shaders::{LightBinding, UNIFORM_LIGHTS};

const LIGHT_SIZE: u64 = std::mem::size_of::<LightRaw>() as u64;

/// Globals and lights: their buffers, group 0's bind group over them, and
/// the packing scratch, kept across frames.
pub(crate) struct Uniforms {
    globals_buf: wgpu::Buffer,
    lights_buf: wgpu::Buffer,
    lights_capacity: usize,
    bind_group: wgpu::BindGroup,
    max_lights: usize,
    scratch: Vec<LightRaw>,
    warned_light_cap: bool,
}

impl Uniforms {
    /// How the shaders see the light list on `gpu` (a storage array where
    /// the vertex stage reads storage, else a uniform array), and how many
    /// lights reach them at most.
    pub fn binding_for(gpu: &Gpu) -> (LightBinding, usize) {
        let limits = gpu.device.limits();
        if gpu.caps.storage_in_vertex {
            let max = (limits.max_storage_buffer_binding_size / LIGHT_SIZE).min(1 << 16);
            (LightBinding::Storage, max as usize)
        } else {
            // Fixed, so the WGSL is too (shaders::UNIFORM_LIGHTS).
            (LightBinding::Uniform, UNIFORM_LIGHTS as usize)
        }
    }

    pub fn new(device: &wgpu::Device, pipelines: &Pipelines, max_lights: usize) -> Self {
        let globals_buf = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("cena globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let binding = pipelines.light_binding;
        let lights_capacity = match binding {
            LightBinding::Storage => 8,
            LightBinding::Uniform => UNIFORM_LIGHTS as usize,
        };
        let lights_buf = lights_buffer(device, binding, lights_capacity);
        let bind_group = bind_group(device, pipelines, &globals_buf, &lights_buf);
        Self {
            globals_buf,
            lights_buf,
            lights_capacity,
            bind_group,
            max_lights,
            scratch: Vec::new(),
            warned_light_cap: false,
        }
    }

    /// Group 0 of every scene pipeline.
    pub fn bind_group(&self) -> &wgpu::BindGroup {
        &self.bind_group
    }

    /// How many lights reach the shader at most on this adapter.
    pub fn max_lights(&self) -> usize {
        self.max_lights
    }

    /// Packs and writes the frame's lights (warning once when the adapter
    /// takes fewer); returns how many reach the shader.
    pub fn write_lights(
        &mut self,
        gpu: &Gpu,
        pipelines: &Pipelines,
        scene: &Scene,
        frame: &Frame<'_>,
    ) -> u32 {
        let lights = frame.lights.unwrap_or(&scene.lights);
        let mut scratch = std::mem::take(&mut self.scratch);
        let dropped = crate::lights::pack(lights, frame.view, self.max_lights, &mut scratch);
        if dropped > 0 && !self.warned_light_cap {
            self.warned_light_cap = true;
            tracing::warn!(
                "{}: {} lights, but this adapter takes at most {}; the {dropped} dimmest are left out",
                scene.source.display(),
                lights.len(),
                self.max_lights
            );
        }
        self.ensure_light_capacity(&gpu.device, pipelines, scratch.len());
        if !scratch.is_empty() {
            gpu.queue
                .write_buffer(&self.lights_buf, 0, bytemuck::cast_slice(&scratch));
        }
        let n = scratch.len() as u32;
        self.scratch = scratch;
        n
    }

    pub fn write_globals(&self, gpu: &Gpu, frame: &Frame<'_>, light_count: u32) {
        let mut rot = frame.view;
        rot.w_axis = Vec4::W;
        let o = &frame.options;
        let globals = Globals {
            view: frame.view.to_cols_array_2d(),
            view_proj: frame.view_proj().to_cols_array_2d(),
            sky_inv: (frame.proj * rot).inverse().to_cols_array_2d(),
            global_ambient: o.global_ambient.extend(1.0).to_array(),
            flags: [light_count, o.lighting as u32, o.normal_rule_flag(), 0],
            proj: frame.proj.to_cols_array_2d(),
        };
        gpu.queue
            .write_buffer(&self.globals_buf, 0, bytemuck::bytes_of(&globals));
    }

    /// Makes room for `n` lights, growing the storage buffer (and its bind group).
    fn ensure_light_capacity(&mut self, device: &wgpu::Device, pipelines: &Pipelines, n: usize) {
        if n <= self.lights_capacity || pipelines.light_binding != LightBinding::Storage {
            return;
        }
        self.lights_capacity = n.next_power_of_two();
        self.lights_buf = lights_buffer(device, LightBinding::Storage, self.lights_capacity);
        self.bind_group = bind_group(device, pipelines, &self.globals_buf, &self.lights_buf);
    }
}

fn lights_buffer(device: &wgpu::Device, binding: LightBinding, capacity: usize) -> wgpu::Buffer {
    let usage = match binding {
        LightBinding::Storage => wgpu::BufferUsages::STORAGE,
        LightBinding::Uniform => wgpu::BufferUsages::UNIFORM,
    };
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("cena lights"),
        size: LIGHT_SIZE * capacity.max(1) as u64,
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

fn bind_group(
    device: &wgpu::Device,
    pipelines: &Pipelines,
    globals: &wgpu::Buffer,
    lights: &wgpu::Buffer,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("cena globals"),
        layout: &pipelines.globals_layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: lights.as_entire_binding(),
            },
        ],
    })
}

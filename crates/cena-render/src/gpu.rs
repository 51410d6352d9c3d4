//! The device: instance, adapter, device and queue, plus what the adapter can
//! do. One `Gpu` serves every renderer, offscreen or windowed.

use tracing::info;

use crate::error::RenderError;

/// What this adapter can do that changes how we draw. Read once at start so
/// the draw code asks a field rather than the driver.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Capabilities {
    /// `PolygonMode::Line` exists (Vulkan); otherwise wireframe uses the
    /// barycentric-edge fallback (GL).
    pub polygon_mode_line: bool,
    /// Storage buffers are readable in the vertex stage, so the light list has
    /// no fixed size; otherwise lights live in a uniform array.
    pub storage_in_vertex: bool,
    /// Software rasteriser (lavapipe, llvmpipe): MSAA stays off by default.
    pub software: bool,
    /// GPU timestamps can be queried (for the viewer's and bench's GPU times).
    pub timestamps: bool,
    /// The largest texture side, which bounds the render size.
    pub max_texture_side: u32,
    /// Strips may be joined with the u32::MAX restart index. wgpu's GL
    /// backend never enables primitive restart, so there strips are
    /// converted to triangle lists on upload.
    pub primitive_restart: bool,
}

/// A device ready to draw. Fields are public so the viewer can configure its
/// surface and egui with the same device.
pub struct Gpu {
    /// The instance the adapter came from; a window's surface must be made
    /// from this one.
    pub instance: wgpu::Instance,
    /// The adapter the device was made on.
    pub adapter: wgpu::Adapter,
    /// The device every renderer, texture and buffer of this `Gpu` lives on.
    pub device: wgpu::Device,
    /// The device's queue; all submissions go here.
    pub queue: wgpu::Queue,
    /// The adapter's name, backend and driver, for logs and reports.
    pub info: wgpu::AdapterInfo,
    /// What the adapter can do, read once when the device was made.
    pub caps: Capabilities,
}

impl std::fmt::Debug for Gpu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Gpu")
            .field("adapter", &self.info.name)
            .field("backend", &self.info.backend)
            .field("caps", &self.caps)
            .finish()
    }
}

impl Gpu {
    /// A device with no window. Honours `WGPU_BACKEND`; otherwise tries
    /// Vulkan first (faster on lavapipe, supports line polygon mode) and
    /// falls back to GL, so it works wherever Mesa is installed.
    pub fn headless() -> Result<Self, RenderError> {
        match wgpu::Backends::from_env() {
            Some(b) => Self::with_backends(&[b]),
            None => Self::with_backends(&[wgpu::Backends::VULKAN, wgpu::Backends::GL]),
        }
    }

    /// A device with no window from the first of `order` that has an
    /// adapter; tests use it to compare backends in one process.
    pub fn with_backends(order: &[wgpu::Backends]) -> Result<Self, RenderError> {
        let mut tried = Vec::new();
        for &backends in order {
            let instance = wgpu::Instance::new(instance_descriptor(backends));
            let options = wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: false,
                compatible_surface: None,
                ..Default::default()
            };
            match pollster::block_on(instance.request_adapter(&options)) {
                Ok(adapter) => return Self::from_adapter(instance, adapter),
                Err(e) => tried.push(format!("{backends:?}: {e}")),
            }
        }
        Err(RenderError::NoAdapter {
            tried: tried.join("; "),
        })
    }

    /// A device that can present to `surface`. The instance must be the one
    /// the surface was made with (created with the display handle for GL).
    pub fn for_surface(
        instance: wgpu::Instance,
        surface: &wgpu::Surface<'_>,
    ) -> Result<Self, RenderError> {
        let options = wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: Some(surface),
            ..Default::default()
        };
        let adapter = pollster::block_on(instance.request_adapter(&options)).map_err(|e| {
            RenderError::NoAdapter {
                tried: format!("adapter compatible with the window surface: {e}"),
            }
        })?;
        Self::from_adapter(instance, adapter)
    }

    /// wgpu's noop backend: every call validates but nothing executes. For
    /// tests that check pipelines and buffers without any driver. Needs the
    /// `noop` feature of wgpu (enabled in this crate's dev-dependencies).
    pub fn noop() -> Result<Self, RenderError> {
        let mut desc = instance_descriptor(wgpu::Backends::NOOP);
        desc.backend_options.noop.enable = true;
        let instance = wgpu::Instance::new(desc);
        let adapter =
            pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
                .map_err(|e| RenderError::NoAdapter {
                tried: format!("noop backend (is wgpu's `noop` feature on?): {e}"),
            })?;
        Self::from_adapter(instance, adapter)
    }

    /// Opens the device with the adapter's own limits and the optional
    /// features we can use, and records the capabilities. Blocks until the
    /// device is ready; in a browser, use [`Gpu::from_adapter_async`].
    pub fn from_adapter(
        instance: wgpu::Instance,
        adapter: wgpu::Adapter,
    ) -> Result<Self, RenderError> {
        pollster::block_on(Self::from_adapter_async(instance, adapter))
    }

    /// [`Gpu::from_adapter`] without blocking: on WebGPU the device comes by
    /// a promise that only the browser's event loop can settle, so the web
    /// build awaits this instead of blocking on it.
    pub async fn from_adapter_async(
        instance: wgpu::Instance,
        adapter: wgpu::Adapter,
    ) -> Result<Self, RenderError> {
        let info = adapter.get_info();
        let wanted = wgpu::Features::POLYGON_MODE_LINE | wgpu::Features::TIMESTAMP_QUERY;
        let features = adapter.features() & wanted;
        let limits = adapter.limits();
        let downlevel = adapter.get_downlevel_capabilities();
        let desc = wgpu::DeviceDescriptor {
            label: Some("cena device"),
            required_features: features,
            required_limits: limits.clone(),
            ..Default::default()
        };
        let (device, queue) =
            adapter
                .request_device(&desc)
                .await
                .map_err(|source| RenderError::Device {
                    adapter: info.name.clone(),
                    source,
                })?;
        let caps = Capabilities {
            polygon_mode_line: features.contains(wgpu::Features::POLYGON_MODE_LINE),
            storage_in_vertex: downlevel
                .flags
                .contains(wgpu::DownlevelFlags::VERTEX_STORAGE)
                && limits.max_storage_buffers_per_shader_stage >= 1,
            software: info.device_type == wgpu::DeviceType::Cpu || is_software_name(&info.name),
            timestamps: features.contains(wgpu::Features::TIMESTAMP_QUERY),
            max_texture_side: limits.max_texture_dimension_2d,
            primitive_restart: info.backend != wgpu::Backend::Gl,
        };
        info!(
            "GPU: {} ({:?} backend, {:?}, driver {} {})",
            info.name, info.backend, info.device_type, info.driver, info.driver_info
        );
        Ok(Self {
            instance,
            adapter,
            device,
            queue,
            info,
            caps,
        })
    }

    /// The MSAA sample count to use when the user did not choose one: 1 on
    /// software rasterisers (4× costs about 3× the frame time there), else 4.
    pub fn default_msaa(&self) -> u32 {
        if self.caps.software { 1 } else { 4 }
    }

    /// Whether `samples` can be used for `format` on this adapter.
    pub fn supports_msaa(&self, format: wgpu::TextureFormat, samples: u32) -> bool {
        samples == 1
            || self
                .adapter
                .get_texture_format_features(format)
                .flags
                .sample_count_supported(samples)
    }

    /// A one-line description for `-v` output and reports.
    pub fn describe(&self) -> String {
        format!("{} ({:?})", self.info.name, self.info.backend)
    }
}

fn instance_descriptor(backends: wgpu::Backends) -> wgpu::InstanceDescriptor {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    desc.backends = backends;
    desc
}

fn is_software_name(name: &str) -> bool {
    let n = name.to_ascii_lowercase();
    n.contains("llvmpipe") || n.contains("lavapipe") || n.contains("swiftshader")
}

//! Starting wgpu on the page's canvas, and what the page says about it.

use cena_render::Gpu;

/// Instance (with WebGPU detection), canvas surface, adapter for that
/// surface, device. On WebGL2 the surface must exist before the adapter:
/// wgpu finds the GL adapter through the canvas's WebGL2 context.
pub async fn start(
    backends: wgpu::Backends,
    canvas: web_sys::HtmlCanvasElement,
) -> Result<(Gpu, wgpu::Surface<'static>), String> {
    let desc = wgpu::InstanceDescriptor {
        backends,
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    };
    // Drops WebGPU when the browser has `navigator.gpu` but no adapter
    // (Chrome on Linux without flags), so WebGL2 is chosen instead.
    let instance = wgpu::util::new_instance_with_webgpu_detection(desc).await;
    let surface = instance
        .create_surface(wgpu::SurfaceTarget::Canvas(canvas))
        .map_err(|e| format!("cannot draw into the canvas: {e}"))?;
    let adapter = instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: Some(&surface),
            ..Default::default()
        })
        .await
        .map_err(|e| format!("no {backends:?} adapter for the canvas: {e}"))?;
    // Awaited, not blocked on: on WebGPU the device comes by a promise.
    let gpu = Gpu::from_adapter_async(instance, adapter)
        .await
        .map_err(|e| e.to_string())?;
    Ok((gpu, surface))
}

/// `webgpu` or `webgl2`, the words the query and the tests use.
pub fn backend_word(info: &wgpu::AdapterInfo) -> Result<&'static str, String> {
    match info.backend {
        wgpu::Backend::BrowserWebGpu => Ok("webgpu"),
        wgpu::Backend::Gl => Ok("webgl2"),
        other => Err(format!("unexpected wgpu backend {other:?}")),
    }
}

/// The adapter's name for the page; Chrome's WebGPU often leaves the name
/// empty and says more in vendor, architecture and description.
pub fn adapter_name(info: &wgpu::AdapterInfo) -> String {
    let parts: Vec<&str> = [
        info.name.as_str(),
        info.driver.as_str(),
        info.driver_info.as_str(),
    ]
    .into_iter()
    .filter(|s| !s.is_empty())
    .collect();
    if parts.is_empty() {
        format!("{:?}", info.device_type)
    } else {
        parts.join(" · ")
    }
}

//! The window's swap chain: which format and present mode to ask for.

/// A non-sRGB 8-bit format where offered: the course references come from
/// OpenGL without colour conversion, so writing shader values straight out
/// keeps the window identical to `cena render`. Vulkan surfaces offer only
/// BGRA, so BGRA is as good as RGBA here.
pub fn choose_format(offered: &[wgpu::TextureFormat]) -> Option<wgpu::TextureFormat> {
    use wgpu::TextureFormat as F;
    [F::Bgra8Unorm, F::Rgba8Unorm]
        .into_iter()
        .find(|f| offered.contains(f))
        .or_else(|| offered.iter().copied().find(|f| !f.is_srgb()))
        .or_else(|| offered.first().copied())
}

/// The Auto modes fall back to what the surface has: GL offers only Fifo,
/// so asking for Immediate there would fail.
pub fn present_mode(vsync: bool) -> wgpu::PresentMode {
    if vsync {
        wgpu::PresentMode::AutoVsync
    } else {
        wgpu::PresentMode::AutoNoVsync
    }
}

/// Why [`configuration`] found none.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoConfiguration {
    /// The surface offers no colour format at all (an Xvfb screen of fewer
    /// than 24 bits, say).
    NoFormat,
    /// The adapter cannot present to this surface.
    Unsupported,
}

/// The surface configuration both windows (native and the browser's
/// canvas) use: [`choose_format`]'s format, `present_mode`, and copying in
/// where the surface allows it, so the renderer can reuse an unchanged sky
/// (`SceneRenderer`'s sky cache) instead of drawing it again.
pub fn configuration(
    surface: &wgpu::Surface<'_>,
    adapter: &wgpu::Adapter,
    (width, height): (u32, u32),
    present_mode: wgpu::PresentMode,
) -> Result<wgpu::SurfaceConfiguration, NoConfiguration> {
    let caps = surface.get_capabilities(adapter);
    let format = choose_format(&caps.formats).ok_or(NoConfiguration::NoFormat)?;
    let mut config = surface
        .get_default_config(adapter, width.max(1), height.max(1))
        .ok_or(NoConfiguration::Unsupported)?;
    config.format = format;
    config.present_mode = present_mode;
    config.usage =
        wgpu::TextureUsages::RENDER_ATTACHMENT | (caps.usages & wgpu::TextureUsages::COPY_DST);
    Ok(config)
}

/// What a frame does with the surface's next texture ([`next_texture`]).
pub enum Next {
    /// Draw into it and present it.
    Draw(wgpu::SurfaceTexture),
    /// Nothing to draw into this time (timed out, or the window is hidden).
    Skip,
    /// The surface went out of date or was lost: configure it again (at the
    /// window's size) and draw on the next frame.
    Reconfigure,
    /// The surface reported a validation error; drawing cannot go on.
    Invalid,
}

/// The surface's next texture, reduced to what a window does next: the
/// same decisions in the native window and on the canvas.
pub fn next_texture(surface: &wgpu::Surface<'_>) -> Next {
    use wgpu::CurrentSurfaceTexture as C;
    match surface.get_current_texture() {
        C::Success(t) | C::Suboptimal(t) => Next::Draw(t),
        C::Timeout | C::Occluded => Next::Skip,
        C::Outdated | C::Lost => Next::Reconfigure,
        C::Validation => Next::Invalid,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wgpu::TextureFormat as F;

    #[test]
    fn prefers_non_srgb_eight_bit() {
        assert_eq!(
            choose_format(&[F::Bgra8UnormSrgb, F::Bgra8Unorm]),
            Some(F::Bgra8Unorm)
        );
        assert_eq!(
            choose_format(&[F::Rgba8UnormSrgb, F::Rgba8Unorm]),
            Some(F::Rgba8Unorm)
        );
        assert_eq!(
            choose_format(&[F::Bgra8UnormSrgb, F::Rgb10a2Unorm]),
            Some(F::Rgb10a2Unorm)
        );
        assert_eq!(choose_format(&[F::Bgra8UnormSrgb]), Some(F::Bgra8UnormSrgb));
        assert_eq!(choose_format(&[]), None);
    }
}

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

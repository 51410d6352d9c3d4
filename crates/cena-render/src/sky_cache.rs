//! What the sky cache keeps between frames (`skybox.rs` fills and uses
//! it): the last still view's sky texture and the key it was drawn for.
//! Plain state with no renderer in it, so the renderer can hold one.

use cena_scene::{Culling, Skybox, TextureFilter};

/// An equirectangular sky depends only on the camera's rotation and lens,
/// not on time: while they stay, the sky of the last frame is reused
/// instead of being drawn again (on a software rasteriser its per-pixel
/// direction, inverse trigonometry and texture sample were half the
/// solar system's frame). It is copied into targets that allow it, else
/// drawn back one texel per pixel (a GL window's surface only takes
/// drawing). A camera that turns every frame draws the sky directly: the
/// cache is filled only once the same view has come twice in a row.
#[derive(Default)]
pub(crate) struct SkyCache {
    pub kept: Option<KeptSky>,
    /// The view of the last frame that missed.
    pub last_miss: Option<SkyKey>,
}

/// The sky drawn for one view, with what it was drawn for.
pub(crate) struct KeptSky {
    pub key: SkyKey,
    pub texture: wgpu::Texture,
    /// The texture as group 1 of the `SkyCopy` pipeline.
    pub bind: wgpu::BindGroup,
}

/// Everything the sky's pixels depend on. A box sky is centred on the eye
/// and sized between the planes, so from its centre only the view's
/// rotation and the lens change what it shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SkyKey {
    pub rotation: [f32; 9],
    pub proj: [f32; 16],
    pub size: (u32, u32),
    pub format: wgpu::TextureFormat,
    pub source: SkySource,
    pub filter: TextureFilter,
}

/// What the kept sky was drawn from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum SkySource {
    Equirect(cena_scene::TextureId),
    Box {
        model: cena_scene::MeshId,
        culling: Culling,
        faces: [cena_scene::TextureId; 6],
    },
}

impl SkySource {
    /// What `sky` draws from.
    pub fn of(sky: &Skybox) -> SkySource {
        match sky {
            Skybox::Equirect { texture } => SkySource::Equirect(*texture),
            Skybox::SixFaces {
                model,
                culling,
                faces,
            } => SkySource::Box {
                model: *model,
                culling: *culling,
                faces: *faces,
            },
        }
    }
}

/// How this frame's sky gets into the target.
pub(crate) enum CachedSky {
    /// Not from the cache: the main pass draws it.
    No,
    /// Copied in before the main pass, which must load it.
    Copied,
    /// The main pass draws this cached sky back first.
    DrawBack(wgpu::BindGroup),
}

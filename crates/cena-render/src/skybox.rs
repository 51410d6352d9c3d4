//! Skyboxes: the 2021 six-texture box around the camera, or one
//! equirectangular image behind everything. [`SkyRenderer`] is the part of
//! the renderer that draws them and owns the sky cache (`sky_cache.rs`);
//! the meshes, textures and pipelines it draws with are lent to each call
//! in a [`SkyDraw`].

use cena_scene::{Culling, Scene, Skybox, TextureFilter};
use glam::{Mat4, Vec3};

use crate::frame::Frame;
use crate::gpu::Gpu;
use crate::pipelines::{PipelineKind, Pipelines, TargetKey};
use crate::registry::GpuAssets;
use crate::sky_cache::{CachedSky, KeptSky, SkyCache, SkyKey, SkySource};
use crate::targets::RenderTarget;

/// Draws the sky and keeps the last still view's sky between frames.
#[derive(Default)]
pub(crate) struct SkyRenderer {
    cache: SkyCache,
}

/// What a sky draw reads and builds with, lent by the renderer for one call.
pub(crate) struct SkyDraw<'a> {
    pub gpu: &'a Gpu,
    pub pipelines: &'a mut Pipelines,
    pub assets: &'a mut GpuAssets,
    /// The overlay's instance buffer: a box sky is drawn as its instance 1.
    pub overlay: &'a wgpu::Buffer,
    /// Group 0 (globals and lights), for the cache's own pass.
    pub globals: &'a wgpu::BindGroup,
    /// The frame's target key.
    pub key: TargetKey,
}

/// Centres the box on the eye and sizes it to lie between the near and
/// far planes, so no face is ever clipped. From its centre a cube looks
/// the same at any size, so the size changes nothing else.
pub(crate) fn skybox_matrix(assets: &GpuAssets, scene: &Scene, frame: &Frame<'_>) -> Mat4 {
    let Some(Skybox::SixFaces { model, .. }) = &scene.skybox else {
        return Mat4::IDENTITY;
    };
    let Some(b) = assets.mesh_bounds(*model) else {
        return Mat4::IDENTITY;
    };
    let half = b.min.abs().max(b.max.abs()).max_element().max(1e-6);
    let near = frame.near.max(1e-4);
    let far = frame.far.max(near * 4.0);
    let wanted = (near * far / 3f32.sqrt()).sqrt();
    Mat4::from_translation(frame.eye) * Mat4::from_scale(Vec3::splat(wanted / half))
}

/// How a look's filter applies to the sky. The 2021 look's minification
/// (`GL_NEAREST_MIPMAP_LINEAR`) is what its engine drew its box skies
/// with; the course references have no sky, so there the sky keeps our
/// trilinear filtering rather than aliasing.
pub(crate) fn sky_filter(model_filter: TextureFilter) -> TextureFilter {
    match model_filter {
        TextureFilter::NearestMipmapLinear => TextureFilter::NearestMipmapLinear,
        TextureFilter::Linear | TextureFilter::Trilinear => TextureFilter::Trilinear,
    }
}

impl SkyRenderer {
    /// Forgets the kept sky (a changed sky image keeps its `TextureId`).
    pub fn clear(&mut self) {
        self.cache = SkyCache::default();
    }

    /// Draws the skybox first, without depth writes, its textures minified
    /// with `filter` (see [`sky_filter`]). Returns the draw calls.
    pub fn draw(
        &self,
        cx: &mut SkyDraw<'_>,
        pass: &mut wgpu::RenderPass<'static>,
        scene: &Scene,
        filter: TextureFilter,
    ) -> u32 {
        match &scene.skybox {
            None => 0,
            Some(Skybox::Equirect { texture }) => draw_equirect(cx, pass, *texture, filter),
            Some(Skybox::SixFaces {
                model,
                culling,
                faces,
            }) => {
                let binds = face_binds(cx.assets, faces, filter);
                draw_six_faces(cx, pass, *model, *culling, &binds)
            }
        }
    }

    /// Puts the sky into `target` through `encoder` from the cache (drawing
    /// it there first when the view has held still), or says to draw the
    /// cache back; [`CachedSky::No`] without a sky, with MSAA or for a
    /// turning camera. A full-screen textured pass is a large part of a
    /// software rasteriser's frame (about half of the 2021 solar system's
    /// on lavapipe), for pixels that only change when the view turns.
    pub fn cached(
        &mut self,
        cx: &mut SkyDraw<'_>,
        encoder: &mut wgpu::CommandEncoder,
        (target, depth): (&RenderTarget<'_>, &wgpu::TextureView),
        scene: &Scene,
        frame: &Frame<'_>,
    ) -> CachedSky {
        let Some(sky) = &scene.skybox else {
            return CachedSky::No;
        };
        if !frame.options.skybox || cx.key.samples > 1 {
            return CachedSky::No;
        }
        let want = SkyKey {
            rotation: glam::Mat3::from_mat4(frame.view).to_cols_array(),
            proj: frame.proj.to_cols_array(),
            size: (target.width, target.height),
            format: target.format,
            source: SkySource::of(sky),
            filter: sky_filter(frame.options.filter),
        };
        if !self.cache.kept.as_ref().is_some_and(|k| k.key == want) {
            if self.cache.last_miss != Some(want) {
                self.cache.last_miss = Some(want);
                return CachedSky::No;
            }
            let reuse = self
                .cache
                .kept
                .take()
                .filter(|k| (k.key.size, k.key.format) == (want.size, want.format));
            let kept = draw_into_cache(cx, encoder, want, (target, depth), reuse);
            self.cache.kept = Some(kept);
        }
        let Some(kept) = &self.cache.kept else {
            return CachedSky::No;
        };
        let Some(dst) = target
            .texture
            .filter(|t| t.usage().contains(wgpu::TextureUsages::COPY_DST))
        else {
            return CachedSky::DrawBack(kept.bind.clone());
        };
        encoder.copy_texture_to_texture(
            kept.texture.as_image_copy(),
            dst.as_image_copy(),
            wgpu::Extent3d {
                width: target.width,
                height: target.height,
                depth_or_array_layers: 1,
            },
        );
        CachedSky::Copied
    }

    /// Draws the cached sky back as the main pass's first draw.
    pub fn draw_back(
        &self,
        cx: &mut SkyDraw<'_>,
        pass: &mut wgpu::RenderPass<'static>,
        bind: &wgpu::BindGroup,
    ) -> u32 {
        let p = cx
            .pipelines
            .get(&cx.gpu.device, PipelineKind::SkyCopy, cx.key);
        pass.set_pipeline(&p);
        pass.set_bind_group(1, bind, &[]);
        pass.draw(0..3, 0..1);
        1
    }
}

/// Draws the sky for `want` into the cache's texture (`reuse`, where it
/// still fits the target).
fn draw_into_cache(
    cx: &mut SkyDraw<'_>,
    encoder: &mut wgpu::CommandEncoder,
    want: SkyKey,
    (target, depth): (&RenderTarget<'_>, &wgpu::TextureView),
    reuse: Option<KeptSky>,
) -> KeptSky {
    let (texture, bind) = match reuse {
        Some(k) => (k.texture, k.bind),
        None => cache_texture(cx, target),
    };
    let view = texture.create_view(&Default::default());
    let mut pass = encoder
        .begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("cena sky"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            // The sky's pipeline is made for the main pass, which has depth.
            depth_stencil_attachment: Some(crate::targets::cleared_depth(depth)),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        })
        .forget_lifetime();
    pass.set_bind_group(0, cx.globals, &[]);
    match want.source {
        SkySource::Equirect(texture) => {
            draw_equirect(cx, &mut pass, texture, want.filter);
        }
        SkySource::Box {
            model,
            culling,
            faces,
        } => {
            let binds = face_binds(cx.assets, &faces, want.filter);
            draw_six_faces(cx, &mut pass, model, culling, &binds);
        }
    }
    drop(pass);
    KeptSky {
        key: want,
        texture,
        bind,
    }
}

/// A texture the size and format of `target` for the sky cache, and its
/// bind group for drawing it back.
fn cache_texture(cx: &SkyDraw<'_>, target: &RenderTarget<'_>) -> (wgpu::Texture, wgpu::BindGroup) {
    let device = &cx.gpu.device;
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("cena sky cache"),
        size: wgpu::Extent3d {
            width: target.width,
            height: target.height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: target.format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT
            | wgpu::TextureUsages::COPY_SRC
            | wgpu::TextureUsages::TEXTURE_BINDING,
        view_formats: &[],
    });
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor::default());
    let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("cena sky cache"),
        layout: &cx.pipelines.texture_layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(
                    &texture.create_view(&Default::default()),
                ),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::Sampler(&sampler),
            },
        ],
    });
    (texture, bind)
}

/// The six faces' textures, bound for the sky's draws.
fn face_binds(
    assets: &GpuAssets,
    faces: &[cena_scene::TextureId; 6],
    filter: TextureFilter,
) -> Vec<wgpu::BindGroup> {
    faces
        .iter()
        .map(|f| assets.texture_bind_group(Some(*f), true, filter).clone())
        .collect()
}

/// The equirectangular sky: one triangle over the screen.
fn draw_equirect(
    cx: &mut SkyDraw<'_>,
    pass: &mut wgpu::RenderPass<'_>,
    texture: cena_scene::TextureId,
    filter: TextureFilter,
) -> u32 {
    let p = cx
        .pipelines
        .get(&cx.gpu.device, PipelineKind::Equirect, cx.key);
    pass.set_pipeline(&p);
    pass.set_bind_group(
        1,
        cx.assets.texture_bind_group(Some(texture), true, filter),
        &[],
    );
    pass.draw(0..3, 0..1);
    1
}

/// The box sky: six blocks of its model's strips, a face texture each.
fn draw_six_faces(
    cx: &mut SkyDraw<'_>,
    pass: &mut wgpu::RenderPass<'static>,
    model: cena_scene::MeshId,
    culling: Culling,
    binds: &[wgpu::BindGroup],
) -> u32 {
    let overlay = cx.overlay.clone();
    let Some(mesh) = cx.assets.mesh_mut(model) else {
        return 0;
    };
    let strip = mesh.strip;
    let blocks = six_blocks(&mesh.strip_ranges);
    let (vb, ib) = (mesh.vertices.clone(), mesh.indices.clone());
    let kind = PipelineKind::SkyBox {
        strip,
        clockwise_front: culling == Culling::Inverted,
    };
    let p = cx.pipelines.get(&cx.gpu.device, kind, cx.key);
    pass.set_pipeline(&p);
    pass.set_vertex_buffer(0, vb.slice(..));
    pass.set_vertex_buffer(1, overlay.slice(..));
    pass.set_index_buffer(ib.slice(..), wgpu::IndexFormat::Uint32);
    let mut calls = 0;
    for (range, bind) in blocks.into_iter().zip(binds.iter().cycle()) {
        if range.is_empty() {
            continue;
        }
        pass.set_bind_group(1, bind, &[]);
        pass.draw_indexed(range, 0, 1..2);
        calls += 1;
    }
    calls
}

/// Index ranges of the six equal blocks of strips (top, bottom, left,
/// right, front, back). A model whose strips do not split in six draws
/// whole with the first texture.
pub(crate) fn six_blocks(strips: &[std::ops::Range<u32>]) -> Vec<std::ops::Range<u32>> {
    let n = strips.len();
    if n == 0 {
        return Vec::new();
    }
    if !n.is_multiple_of(6) {
        return std::iter::once(strips[0].start..strips[n - 1].end).collect();
    }
    let per = n / 6;
    (0..6)
        .map(|b| strips[b * per].start..strips[(b + 1) * per - 1].end)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twelve_strips_split_into_six_blocks_of_two() {
        // Strips of 4 indices joined by a restart index each.
        let strips: Vec<_> = (0..12u32).map(|i| i * 5..i * 5 + 4).collect();
        let blocks = six_blocks(&strips);
        assert_eq!(blocks.len(), 6);
        assert_eq!(blocks[0], 0..9);
        assert_eq!(blocks[5], 50..59);
    }

    #[test]
    fn strips_that_do_not_divide_by_six_draw_whole() {
        let strips: Vec<_> = (0..7u32).map(|i| i * 5..i * 5 + 4).collect();
        let whole: Vec<_> = std::iter::once(0..34).collect();
        assert_eq!(six_blocks(&strips), whole);
    }
}

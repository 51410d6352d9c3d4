//! Loading a scene's textures: decoded and their mip chains made on the
//! machine's threads, a few at a time, then uploaded in order.

use cena_assets::{AssetWarning, AssetWarningKind, TextureKey};
use cena_scene::Scene;
use cena_source::Source;

use std::collections::HashMap;

use crate::assets::{self, GpuTexture};
use crate::gpu::Gpu;

/// A warning from loading textures, and whether to print it (a missing
/// file the scene loader already warned about is only listed).
pub(crate) struct TextureWarning {
    pub message: AssetWarning,
    pub print: bool,
}

/// What loading textures reads besides the scene.
pub(crate) struct TextureLoad<'a> {
    /// Where the texture files are read.
    pub source: &'a dyn Source,
    pub layout: &'a wgpu::BindGroupLayout,
    pub samplers: &'a assets::Samplers,
    /// Shown for a texture that cannot be read.
    pub checker: &'a GpuTexture,
}

impl TextureLoad<'_> {
    /// Decodes and uploads the scene's textures not yet in `textures`, a
    /// few at a time on the machine's threads
    /// (`cena_assets::decode_textures_from`); one that cannot be read warns and
    /// shows the checkerboard. Returns the warnings, in order.
    pub fn load(
        &self,
        gpu: &Gpu,
        scene: &Scene,
        textures: &mut HashMap<TextureKey, GpuTexture>,
    ) -> Vec<TextureWarning> {
        let mut out = Vec::new();
        let mut missing: Vec<&cena_scene::FileRef> = Vec::new();
        for file in &scene.textures {
            if !textures.contains_key(&TextureKey::File(file.path.clone()))
                && !missing.iter().any(|m| m.path == file.path)
            {
                missing.push(file);
            }
        }
        let batch = 2 * std::thread::available_parallelism().map_or(1, |n| n.get());
        for files in missing.chunks(batch) {
            let paths: Vec<&std::path::Path> = files.iter().map(|f| f.path.as_path()).collect();
            let decoded =
                cena_assets::decode_textures_from(self.source, &paths, gpu.caps.max_texture_side);
            for (file, result) in files.iter().zip(decoded) {
                let tex = match result {
                    Ok(d) => {
                        if !d.warnings.is_empty() {
                            let kind = AssetWarningKind::Texture {
                                path: file.path.clone(),
                                warnings: d.warnings,
                            };
                            out.push(TextureWarning {
                                message: AssetWarning::at(file, kind),
                                print: true,
                            });
                        }
                        assets::upload_levels(
                            &gpu.device,
                            &gpu.queue,
                            self.layout,
                            self.samplers,
                            &d.levels,
                            &file.written,
                        )
                    }
                    Err(reason) => {
                        let kind = AssetWarningKind::TextureUnreadable {
                            path: file.path.clone(),
                            reason,
                        };
                        let message = AssetWarning::at(file, kind);
                        // A missing file the loader already warned about is
                        // kept for the viewer's list but not printed twice;
                        // any other failure (say, of a file found under
                        // another case, warned about for that) is printed.
                        let warned = scene.warnings.iter().any(|w| w.span == file.span);
                        out.push(TextureWarning {
                            message,
                            print: !warned || self.source.is_file(&file.path),
                        });
                        self.checker.clone()
                    }
                };
                textures.insert(TextureKey::File(file.path.clone()), tex);
            }
        }
        out
    }
}

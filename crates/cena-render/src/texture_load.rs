//! Loading a scene's textures: decoded and their mip chains made on the
//! machine's threads, a few at a time, then uploaded in order.

use cena_assets::{AssetWarning, AssetWarningKind};
use cena_scene::Scene;

use crate::assets;
use crate::gpu::Gpu;
use crate::renderer::SceneRenderer;

impl SceneRenderer {
    /// Decodes and uploads the scene's textures not yet in the cache, a few
    /// at a time on the machine's threads (`cena_assets::decode_textures`); one
    /// that cannot be read warns and shows the checkerboard.
    pub(crate) fn load_textures(&mut self, gpu: &Gpu, scene: &Scene) {
        let mut missing: Vec<&cena_scene::FileRef> = Vec::new();
        for file in &scene.textures {
            if !self.cache.textures.contains_key(&file.path)
                && !missing.iter().any(|m| m.path == file.path)
            {
                missing.push(file);
            }
        }
        let batch = 2 * std::thread::available_parallelism().map_or(1, |n| n.get());
        for files in missing.chunks(batch) {
            let paths: Vec<&std::path::Path> = files.iter().map(|f| f.path.as_path()).collect();
            let decoded = cena_assets::decode_textures(&paths, gpu.caps.max_texture_side);
            for (file, result) in files.iter().zip(decoded) {
                let tex = match result {
                    Ok(d) => {
                        if !d.warnings.is_empty() {
                            let kind = AssetWarningKind::Texture {
                                path: file.path.clone(),
                                warnings: d.warnings,
                            };
                            self.warn(AssetWarning::at(file, kind).to_string());
                        }
                        assets::upload_levels(
                            &gpu.device,
                            &gpu.queue,
                            &self.pipelines.texture_layout,
                            &self.samplers,
                            &d.levels,
                            &file.written,
                        )
                    }
                    Err(reason) => {
                        let kind = AssetWarningKind::TextureUnreadable {
                            path: file.path.clone(),
                            reason,
                        };
                        let message = AssetWarning::at(file, kind).to_string();
                        // A missing file the loader already warned about is
                        // kept for the viewer's list but not printed twice;
                        // any other failure (say, of a file found under
                        // another case, warned about for that) is printed.
                        let warned = scene.warnings.iter().any(|w| w.span == file.span);
                        if warned && !file.path.is_file() {
                            self.warnings.push(message);
                        } else {
                            self.warn(message);
                        }
                        self.checker.clone()
                    }
                };
                self.cache.textures.insert(file.path.clone(), tex);
            }
        }
    }
}

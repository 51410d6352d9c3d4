//! The asset stage's warnings: a file the scene names that loaded, but not
//! quite as written. Typed like `cena_scene::Warning` (a [`Span`] and what
//! went wrong), so a caller can tell one kind from another; the text is
//! exactly what cena prints, `file:line:col: …` at the place that named
//! the file.

use std::path::PathBuf;

use cena_mesh::{Mesh, Primitives};
use cena_scene::{FileRef, Span};

use crate::texture::{TextureWarning, join_warnings};

/// One recoverable problem with an asset file, at the scene's place that
/// named it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{span}: {kind}")]
pub struct AssetWarning {
    /// Where the scene named the file.
    pub span: Span,
    /// What is wrong with it.
    pub kind: AssetWarningKind,
}

/// What an [`AssetWarning`] is about.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AssetWarningKind {
    /// A texture file decoded, but shrunk or damaged.
    #[error("texture {}: {}", .path.display(), join_warnings(.warnings))]
    Texture {
        /// The resolved file.
        path: PathBuf,
        /// What is not as the file meant it.
        warnings: Vec<TextureWarning>,
    },
    /// A texture file that could not be read or decoded: a checkerboard
    /// is shown instead.
    #[error("cannot load texture {}: {reason}; showing a checkerboard", .path.display())]
    TextureUnreadable {
        /// The resolved file.
        path: PathBuf,
        /// Why, from the reader or decoder.
        reason: String,
    },
    /// A model with no triangles, so nothing of it is drawn.
    #[error("model {written} has no triangles; nothing of it is drawn")]
    NoTriangles {
        /// The path as the scene wrote it.
        written: String,
    },
    /// A six-texture skybox's model whose strips do not split into six
    /// faces: it is drawn whole with the first texture.
    #[error(
        "skybox model {written} has {strips} strip{}, not six equal blocks (one per face, \
         as `generator box` writes); it is drawn whole with the first face's texture",
        plural(*.strips)
    )]
    SkyboxNotSixBlocks {
        /// The path as the scene wrote it.
        written: String,
        /// How many strips it has.
        strips: usize,
    },
    /// Something in a glTF file that cena does not draw.
    #[error("{}: {message}", .path.display())]
    Gltf {
        /// The resolved file.
        path: PathBuf,
        /// The reader's words.
        message: String,
    },
    /// An image inside a glTF file decoded, but shrunk or damaged.
    #[error("{}: {image}: {}", .path.display(), join_warnings(.warnings))]
    GltfImage {
        /// The resolved file.
        path: PathBuf,
        /// Which image of the file.
        image: String,
        /// What is not as the file meant it.
        warnings: Vec<TextureWarning>,
    },
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

impl AssetWarning {
    /// A warning about `file`, at the place the scene named it.
    pub fn at(file: &FileRef, kind: AssetWarningKind) -> Self {
        AssetWarning {
            span: file.span.clone(),
            kind,
        }
    }
}

/// What is worth saying about a mesh just read for `file`: no triangles,
/// or, for a six-texture skybox's model (`skybox`), strips that do not
/// split into six faces.
pub fn mesh_warnings(file: &FileRef, mesh: &Mesh, skybox: bool) -> Vec<AssetWarning> {
    let mut out = Vec::new();
    if mesh.triangle_count() == 0 {
        out.push(AssetWarning::at(
            file,
            AssetWarningKind::NoTriangles {
                written: file.written.clone(),
            },
        ));
    }
    if skybox {
        let strips = match &mesh.primitives {
            Primitives::Strips(s) => s.len(),
            Primitives::Triangles(_) => 1,
        };
        if !strips.is_multiple_of(6) {
            out.push(AssetWarning::at(
                file,
                AssetWarningKind::SkyboxNotSixBlocks {
                    written: file.written.clone(),
                    strips,
                },
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file() -> FileRef {
        FileRef {
            written: "box.3d".into(),
            path: PathBuf::from("/s/box.3d"),
            span: Span {
                file: PathBuf::from("scene.xml").into(),
                line: 3,
                col: 5,
            },
        }
    }

    #[test]
    fn warnings_read_as_cena_prints_them() {
        let tex = AssetWarning::at(
            &file(),
            AssetWarningKind::Texture {
                path: PathBuf::from("/s/sky.jpg"),
                warnings: vec![
                    TextureWarning::Downscaled {
                        width: 64,
                        height: 16,
                        max_side: 32,
                        new_width: 32,
                        new_height: 8,
                    },
                    TextureWarning::CutShort,
                ],
            },
        );
        assert_eq!(
            tex.to_string(),
            "scene.xml:3:5: texture /s/sky.jpg: the image is 64×16 pixels, above this GPU's \
             maximum texture size 32; downscaled to 32×8; the JPEG data ends early \
             (no end-of-image marker): the missing rows are grey"
        );
    }

    #[test]
    fn an_empty_skybox_model_says_both() {
        let empty = Mesh {
            vertices: Vec::new(),
            primitives: Primitives::Triangles(Vec::new()),
        };
        let texts: Vec<String> = mesh_warnings(&file(), &empty, true)
            .iter()
            .map(ToString::to_string)
            .collect();
        assert_eq!(
            texts,
            [
                "scene.xml:3:5: model box.3d has no triangles; nothing of it is drawn",
                "scene.xml:3:5: skybox model box.3d has 1 strip, not six equal blocks (one per \
                 face, as `generator box` writes); it is drawn whole with the first face's texture",
            ]
        );
        assert!(
            mesh_warnings(&file(), &cena_mesh::primitives::sphere(1.0, 8, 6), false).is_empty()
        );
    }
}

//! The CPU asset stage of cena: everything between a model or image file and the
//! bytes the GPU takes, with no GPU in sight.
//!
//! The renderer (`cena-render`) asks this crate to read a scene's model
//! and texture files, decode images within cena's limits, build their mip
//! chains, and make each mesh's coarser levels of detail; it then only
//! uploads what comes back, each piece under a typed key ([`MeshKey`],
//! [`TextureKey`]) rather than a path. What loads, but not as written, comes back as
//! an [`AssetWarning`] at the scene's `file:line:col`. Keeping this work
//! here means a hostile or broken file is tested and fuzzed on any machine
//! (`fuzz/`'s texture target links this crate), and `cargo tree -p
//! cena-assets` has no wgpu. Files are read through a
//! [`cena_source::Source`] (`load_model_from`, `decode_textures_from`, ...;
//! the functions without `_from` read the disk), so the same code reads
//! files held in memory.

pub mod key;
pub mod lod;
pub mod model;
pub mod texture;
pub mod warning;

pub use key::{LoadId, MeshKey, TextureKey};
pub use lod::{LOD_TOLERANCE_PX, Level, MAX_LEVELS};
pub use model::{
    LoadedModel, MeshBounds, PreparedMesh, load_mesh, load_mesh_from, load_model, load_model_from,
};
pub use texture::{
    DecodedLevels, DecodedTexture, MAX_DECODED_BYTES, MAX_TEXTURE_SIDE, TextureWarning,
    checkerboard, decode_image, decode_image_from, decode_texture, decode_textures,
    decode_textures_from, join_warnings, mip_chain,
};
pub use warning::{AssetWarning, AssetWarningKind, mesh_warnings};

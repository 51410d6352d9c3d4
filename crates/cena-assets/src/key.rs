//! Typed keys for what the asset stage hands on: a model or texture file,
//! or a piece of a glTF file (one of its parts, or one of its images with
//! a wrap mode). The renderer keeps each upload under its key, so a hot
//! reload re-uploads only what changed; a piece of a file can never be
//! mistaken for a file, as a path with a made-up suffix could.

use std::path::{Path, PathBuf};

/// One load of a glTF file: each load numbers its pieces anew, so a hot
/// reload that fails halfway leaves the pieces of the load before it in
/// place, under keys the new one cannot overwrite.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LoadId(pub u64);

/// Which mesh: a model file read whole, or one part of a glTF model.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum MeshKey {
    /// A model file read as one mesh.
    File(PathBuf),
    /// Part `index` (one mesh per material) of the glTF `file`, as `load` read it.
    Part {
        /// The glTF file's path, resolved as the scene's `FileRef::path` is.
        file: PathBuf,
        /// The load that read the parts; a reload gets a new one.
        load: LoadId,
        /// The part's position in the model's part list, from 0.
        index: usize,
    },
}

/// Which texture: an image file, or an image inside a glTF model.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum TextureKey {
    /// An image file the scene names.
    File(PathBuf),
    /// The `index`th distinct (image, wrap mode) the parts of the glTF
    /// `file` use, as `load` read it.
    Embedded {
        /// The glTF file's path, resolved as the scene's `FileRef::path` is.
        file: PathBuf,
        /// The load that read the image; a reload gets a new one.
        load: LoadId,
        /// Which distinct (image, wrap mode) pair of this load, from 0, in
        /// the order the parts first use them (not the glTF image index).
        index: usize,
    },
}

impl MeshKey {
    /// The file the mesh comes from.
    pub fn file(&self) -> &Path {
        match self {
            MeshKey::File(file) | MeshKey::Part { file, .. } => file,
        }
    }

    /// The file, where the mesh is the whole file.
    pub fn whole_file(&self) -> Option<&Path> {
        match self {
            MeshKey::File(file) => Some(file),
            MeshKey::Part { .. } => None,
        }
    }
}

impl TextureKey {
    /// The file the texture comes from.
    pub fn file(&self) -> &Path {
        match self {
            TextureKey::File(file) | TextureKey::Embedded { file, .. } => file,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_of_a_file_are_distinct_from_it_and_from_each_other() {
        let p = PathBuf::from("/models/ship.glb");
        let whole = MeshKey::File(p.clone());
        let part = |load, index| MeshKey::Part {
            file: p.clone(),
            load: LoadId(load),
            index,
        };
        assert_ne!(whole, part(1, 0));
        assert_ne!(part(1, 0), part(2, 0));
        assert_ne!(part(1, 0), part(1, 1));
        assert_eq!(part(1, 0).file(), p);
        assert_eq!(whole.whole_file(), Some(p.as_path()));
        assert_eq!(part(1, 0).whole_file(), None);
        let image = TextureKey::Embedded {
            file: p.clone(),
            load: LoadId(1),
            index: 0,
        };
        assert_ne!(image, TextureKey::File(p.clone()));
        assert_eq!(image.file(), p);
    }
}

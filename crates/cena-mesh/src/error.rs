//! The one error type of the crate. Every variant that comes from a file
//! carries the path (and where it applies the line and column), so a user
//! can go straight to the problem.

use std::path::PathBuf;

/// Anything that can go wrong while building, reading or writing a mesh.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// A generation parameter outside its allowed range. `name` is the
    /// parameter as the course command line calls it.
    #[error("{name} = {value}: {allowed}")]
    InvalidParameter {
        /// The parameter's name (`radius`, `slices`, `R + r`, …).
        name: &'static str,
        /// The value given, as text.
        value: String,
        /// What the parameter accepts, as a phrase for the message.
        allowed: String,
    },
    /// Text that does not fit the expected grammar.
    #[error("{}:{line}:{col}: {message}", path.display())]
    Syntax {
        /// The file being read.
        path: PathBuf,
        /// 1-based line of the problem.
        line: usize,
        /// 1-based column of the problem, in bytes from the line's start.
        col: usize,
        /// What was expected and what was found.
        message: String,
    },
    /// A file that is structurally wrong in a way without one position
    /// (binary formats, counts that disagree with the data).
    #[error("{}: {message}", path.display())]
    Invalid {
        /// The file being read.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
    /// The operating system refused a read or a write.
    #[error("{}: {error}", path.display())]
    Io {
        /// The file that could not be read or written.
        path: PathBuf,
        /// The operating system's error.
        error: std::io::Error,
    },
    /// A request bigger than the vertex limit; pass `--force` (or a larger
    /// limit) to build it anyway.
    #[error(
        "this would create about {estimate} vertices, more than the limit of {limit}; use --force to build it anyway"
    )]
    TooLarge {
        /// How many vertices the request would create.
        estimate: u64,
        /// The limit it exceeds: the caller's, or the 32-bit index limit.
        limit: u64,
    },
    /// The extension does not name a format this crate knows.
    #[error("{}: unknown model format (expected .3d, .obj, .ply, .glb or .gltf)", path.display())]
    UnknownFormat {
        /// The file whose extension was not recognised.
        path: PathBuf,
    },
}

impl MeshError {
    pub(crate) fn io(path: &std::path::Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.to_path_buf(),
            error: source,
        }
    }

    pub(crate) fn invalid(path: &std::path::Path, message: impl Into<String>) -> Self {
        Self::Invalid {
            path: path.to_path_buf(),
            message: message.into(),
        }
    }

    pub(crate) fn syntax(
        path: &std::path::Path,
        line: usize,
        col: usize,
        message: impl Into<String>,
    ) -> Self {
        Self::Syntax {
            path: path.to_path_buf(),
            line,
            col,
            message: message.into(),
        }
    }
}

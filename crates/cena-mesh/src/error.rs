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
        name: &'static str,
        value: String,
        allowed: String,
    },
    /// Text that does not fit the expected grammar.
    #[error("{}:{line}:{col}: {message}", path.display())]
    Syntax {
        path: PathBuf,
        line: usize,
        col: usize,
        message: String,
    },
    /// A file that is structurally wrong in a way without one position
    /// (binary formats, counts that disagree with the data).
    #[error("{}: {message}", path.display())]
    Invalid { path: PathBuf, message: String },
    /// The operating system refused a read or a write.
    #[error("{}: {error}", path.display())]
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    /// A request bigger than the vertex limit; pass `--force` (or a larger
    /// limit) to build it anyway.
    #[error(
        "this would create about {estimate} vertices, more than the limit of {limit}; use --force to build it anyway"
    )]
    TooLarge { estimate: u64, limit: u64 },
    /// The extension does not name a format this crate knows.
    #[error("{}: unknown model format (expected .3d, .obj, .ply, .glb or .gltf)", path.display())]
    UnknownFormat { path: PathBuf },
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

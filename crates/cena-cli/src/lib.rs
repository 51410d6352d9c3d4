//! What every cena binary shares below the window: the usage error and the
//! exit codes, the course generator's command, and the generator's
//! allocator.
//!
//! The `generator` binary uses this crate and not `cena`'s library, so it
//! links no window, GPU or X11 code: a library linked into a process can
//! run code before `main` (softbuffer's Xlib loader opens libX11 at every
//! start, 1.4 ms), and the generator is often run hundreds of times.

pub mod generate;
mod huge_pages;

pub use huge_pages::HugePageAllocator;

use std::process::ExitCode;

/// An error the user caused with their arguments: exit code 2, like clap's
/// own usage errors, as opposed to 1 for a failure while doing the work.
#[derive(Debug)]
pub struct UsageError(pub String);

impl std::fmt::Display for UsageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UsageError {}

/// The folder `path` would go in, when it names one that does not exist:
/// checked before any work, so a long render or generation does not fail
/// only at the end.
pub fn missing_folder(path: &std::path::Path) -> Option<&std::path::Path> {
    path.parent()
        .filter(|dir| !dir.as_os_str().is_empty() && !dir.is_dir())
}

/// Prints an error on one line (with its causes) and maps it to an exit code.
pub fn exit_code(result: anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            if e.downcast_ref::<UsageError>().is_some() {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}

//! Putting a finished temporary file in the destination's place.
//!
//! A plain `rename(2)` over an existing file is atomic, but on ext4 (with
//! its default `auto_da_alloc`) it also makes the rename start writing the
//! new file's data out before it returns, and it drops the replaced file's
//! cached pages, both inside the call: 13 ms here for the teapot's 30 MB,
//! a fifth of the generator's whole run. Swapping the two names with
//! `RENAME_EXCHANGE` is just as atomic for anyone opening the destination
//! (it always names a whole file, the old one or the new one) and returns
//! at once; the old file, now under the temporary name, is then removed.
//! The kernel writes the new data out at its usual pace instead. Neither
//! way promises the data is on disk after a power cut: cena never syncs,
//! since every output can be made again.

use std::io;
use std::path::Path;

use tempfile::TempPath;

/// Moves the file at `tmp` to `dest`, replacing what is there.
pub(crate) fn replace(tmp: TempPath, dest: &Path) -> io::Result<()> {
    #[cfg(target_os = "linux")]
    let tmp = match swap_with_existing(tmp, dest) {
        Ok(old) => return old.close(),
        Err(back) => back,
    };
    tmp.persist(dest).map_err(|e| e.error)
}

/// Swaps `tmp` with an existing regular file at `dest` and returns the old
/// file's new path, for the caller to remove. Gives `tmp` back, untouched,
/// where there is no such file or the file system cannot swap names, so the
/// caller renames as usual (and gets the usual error where `dest` is a
/// folder).
#[cfg(target_os = "linux")]
fn swap_with_existing(tmp: TempPath, dest: &Path) -> Result<TempPath, TempPath> {
    use rustix::fs::{CWD, RenameFlags, renameat_with};

    let is_file = |p: &Path| std::fs::symlink_metadata(p).is_ok_and(|m| m.file_type().is_file());
    if !is_file(dest) || renameat_with(CWD, &*tmp, CWD, dest, RenameFlags::EXCHANGE).is_err() {
        return Err(tmp);
    }
    if !is_file(&tmp) {
        // Something else took `dest`'s place between the look and the swap
        // (a folder, say): put it back and let the rename report it.
        if renameat_with(CWD, &*tmp, CWD, dest, RenameFlags::EXCHANGE).is_ok() {
            return Err(tmp);
        }
    }
    // `tmp` now names the old file.
    Ok(tmp)
}

//! The one way cena writes an output file — a model, an image, a texture,
//! a glTF export, a report: [`write_atomic`] fills a temporary file in the
//! destination folder and renames it over the destination only once it is
//! complete, so an interrupted or failed run never leaves a truncated file
//! that a later step would trust. Over an existing file on Linux the two
//! names are swapped instead (`RENAME_EXCHANGE`) and the old file removed,
//! which is as atomic and much quicker on ext4 (see `replace.rs`).
//!
//! **File mode.** The file gets the mode `File::create` would give it
//! (`0o666` less the umask: `0o644` under the usual `022`), not the
//! owner-only `0o600` temporary files are made with: an output is an
//! ordinary file.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::Path;

mod replace;

/// The buffer between `fill` and the file: large enough that models and
/// images written in many small pieces reach the file in few calls, and
/// smaller than the blocks of text the model writers hand over whole (a
/// patch's part of the teapot's vertex lines is ~470 KB): `BufWriter`
/// passes a piece at least its size straight to the file, and copies a
/// smaller one into itself first. At 1 MB those blocks were all copied
/// twice, 26 MB more for the teapot.
const BUFFER: usize = 256 << 10;

/// Runs `fill` on a buffered temporary file in `path`'s folder, then
/// puts it in `path`'s place in one step. On any error the temporary file is removed and
/// `path` is left as it was.
///
/// When no file can be made in the folder, the error says so and names the
/// folder (`cannot create a file in out: the folder does not exist`), never
/// the temporary file's invented name. Other errors are `fill`'s, the
/// flush's or the rename's, unchanged; callers add the path.
pub fn write_atomic(
    path: &Path,
    fill: impl FnOnce(&mut BufWriter<&mut File>) -> io::Result<()>,
) -> io::Result<()> {
    write_atomic_with_room(path, 0, fill)
}

/// [`write_atomic`] for a writer that knows, before it starts, about how
/// much it will write at most: the file gets `room` bytes of disk first
/// (`fallocate`), in one extent, rather than page by page as the text
/// arrives, and is cut to what was written at the end. Only a hint: where
/// the room cannot be had (a full disk, a file system without
/// `fallocate`), whatever part was taken is given back at once and the
/// file grows as usual, so a file that fits is never refused for the room.
/// `fill` must only append (the file is cut where its position ends).
pub fn write_atomic_with_room(
    path: &Path,
    room: u64,
    fill: impl FnOnce(&mut BufWriter<&mut File>) -> io::Result<()>,
) -> io::Result<()> {
    let mut tmp = create_temporary(path)?;
    let reserved = room > 0 && reserve(tmp.as_file(), room);
    {
        let mut w = BufWriter::with_capacity(BUFFER, tmp.as_file_mut());
        fill(&mut w)?;
        w.flush()?;
    }
    if reserved {
        use std::io::Seek;
        let file = tmp.as_file_mut();
        let written = file.stream_position()?;
        file.set_len(written)?;
    }
    replace::replace(tmp.into_temp_path(), path)
}

/// Gives `file` (new and empty) `room` bytes of disk; says whether it did.
///
/// Only on ext4 (whose magic number ext2 and ext3 share: they refuse
/// `fallocate`, which is handled), where it was measured (writing the
/// teapot's 30 MB: 8.1 → 5.6 ms, room 1.6× the text included), and only
/// with twice the room free. On tmpfs it is a loss: there `fallocate`
/// zeroes memory pages that the text then overwrites (18 → 29 ms); other
/// file systems are left as they are until measured. On failure the file
/// is emptied again, so no partly taken room is held.
fn reserve(file: &File, room: u64) -> bool {
    #[cfg(target_os = "linux")]
    {
        use rustix::fs::{FallocateFlags, fallocate, fstatfs};
        let Ok(fs) = fstatfs(file) else {
            return false;
        };
        let kind = u64::try_from(fs.f_type).unwrap_or(0);
        let free = fs
            .f_bavail
            .saturating_mul(u64::try_from(fs.f_bsize).unwrap_or(0));
        if !worth_reserving(kind, free, room) {
            return false;
        }
        if fallocate(file, FallocateFlags::empty(), 0, room).is_ok() {
            return true;
        }
        // Best effort: a file that cannot even be emptied fails later,
        // where its writes do.
        let _ = file.set_len(0);
    }
    let _ = (file, room);
    false
}

/// ext4's (and ext2's and ext3's) `f_type`.
#[cfg(any(target_os = "linux", test))]
const EXT4_MAGIC: u64 = 0xEF53;

/// Whether to take `room` on a file system of `kind` (its `statfs` magic
/// number) with `free` bytes left: see [`reserve`].
#[cfg(any(target_os = "linux", test))]
fn worth_reserving(kind: u64, free: u64, room: u64) -> bool {
    kind == EXT4_MAGIC && free / 2 >= room
}

/// The temporary file beside `path`, with an ordinary file's mode.
fn create_temporary(path: &Path) -> io::Result<tempfile::NamedTempFile> {
    let dir = folder(path);
    let mut builder = tempfile::Builder::new();
    builder.prefix(".cena-").suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // Passed to open(2), so the umask applies, as for File::create.
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    builder.tempfile_in(dir).map_err(|e| {
        let reason = match e.kind() {
            io::ErrorKind::NotFound => "the folder does not exist".to_string(),
            io::ErrorKind::PermissionDenied => "permission denied".to_string(),
            _ => e.to_string(),
        };
        io::Error::new(
            e.kind(),
            format!("cannot create a file in {}: {reason}", dir.display()),
        )
    })
}

/// Writes `bytes` at `path` with [`write_atomic`].
pub fn write_bytes_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_atomic(path, |w| w.write_all(bytes))
}

/// The folder `path` goes in (`.` for a bare file name).
fn folder(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_file_is_whole_and_alone() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.bin");
        write_atomic(&path, |w| w.write_all(b"hello")).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"hello");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn a_failed_fill_leaves_the_old_file_and_no_temporary_one() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        std::fs::write(&path, "old").unwrap();
        let e = write_atomic(&path, |w| {
            w.write_all(b"half")?;
            Err(io::Error::other("encoder gave up"))
        })
        .unwrap_err();
        assert_eq!(e.to_string(), "encoder gave up");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn an_existing_file_is_replaced_and_nothing_is_left_beside_it() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.3d");
        std::fs::write(&path, "old").unwrap();
        let keep = dir.path().join("link.3d");
        std::fs::hard_link(&path, &keep).unwrap();
        write_atomic(&path, |w| w.write_all(b"new")).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
        // Another name of the old file keeps the old content, as with rename.
        assert_eq!(std::fs::read_to_string(&keep).unwrap(), "old");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
    }

    #[test]
    fn a_folder_in_the_way_is_an_error_and_stays() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.3d");
        std::fs::create_dir(&path).unwrap();
        std::fs::write(path.join("inside"), "x").unwrap();
        assert!(write_bytes_atomic(&path, b"new").is_err());
        assert_eq!(std::fs::read_to_string(path.join("inside")).unwrap(), "x");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[cfg(unix)]
    #[test]
    fn a_link_at_the_destination_is_replaced_not_followed() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("target.3d");
        std::fs::write(&target, "old").unwrap();
        let path = dir.path().join("a.3d");
        std::os::unix::fs::symlink(&target, &path).unwrap();
        write_bytes_atomic(&path, b"new").unwrap();
        assert!(std::fs::symlink_metadata(&path).unwrap().is_file());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "old");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
    }

    #[test]
    fn a_missing_folder_is_named_not_the_temporary_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("gone/a.png");
        let e = write_bytes_atomic(&path, b"x").unwrap_err().to_string();
        assert!(
            e.starts_with("cannot create a file in")
                && e.ends_with("gone: the folder does not exist"),
            "{e}"
        );
        assert!(!e.contains(".cena-"), "{e}");
    }

    #[test]
    fn room_is_taken_whole_or_not_at_all() {
        let dir = tempfile::tempdir().unwrap();
        let file = File::create(dir.path().join("a")).unwrap();
        let len = |f: &File| f.metadata().unwrap().len();
        let room = 3 << 20;
        if reserve(&file, room) {
            assert_eq!(len(&file), room);
        } else {
            assert_eq!(len(&file), 0);
        }
        // More than the disk has: refused, and nothing is held.
        let huge = File::create(dir.path().join("b")).unwrap();
        assert!(!reserve(&huge, u64::MAX / 4));
        assert_eq!(len(&huge), 0);
    }

    #[test]
    fn room_is_taken_on_ext4_with_twice_the_room_free_only() {
        const TMPFS_MAGIC: u64 = 0x0102_1994;
        const XFS_MAGIC: u64 = 0x5846_5342;
        assert!(worth_reserving(EXT4_MAGIC, 100 << 20, 50 << 20));
        assert!(!worth_reserving(EXT4_MAGIC, 100 << 20, (50 << 20) + 1));
        assert!(!worth_reserving(EXT4_MAGIC, 0, 1));
        // In memory the pages would be zeroed only to be overwritten.
        assert!(!worth_reserving(TMPFS_MAGIC, 100 << 30, 1 << 20));
        assert!(!worth_reserving(XFS_MAGIC, 100 << 30, 1 << 20));
    }

    #[test]
    fn a_bare_name_goes_in_the_current_folder() {
        assert_eq!(folder(Path::new("a.png")), Path::new("."));
        assert_eq!(folder(Path::new("d/a.png")), Path::new("d"));
    }

    #[cfg(unix)]
    #[test]
    fn the_mode_is_what_file_create_gives() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let ours = dir.path().join("ours");
        let plain = dir.path().join("plain");
        write_bytes_atomic(&ours, b"x").unwrap();
        File::create(&plain).unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&ours), mode(&plain));
    }
}

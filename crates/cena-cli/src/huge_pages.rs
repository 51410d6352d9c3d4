//! The generator's allocator: the system's for small blocks, and for large
//! ones memory mapped on huge-page boundaries with transparent huge pages
//! asked for. (Each large block is a mapping of its own, made and unmapped
//! with it: right for a command that allocates a few large buffers once,
//! wrong for a loop that allocates one every frame, so only the
//! `generator` binary installs it.)
//!
//! The generator's big buffers (a teapot's 10 MB of vertices, its 30 MB of
//! text) are fresh memory, and on first touch the kernel maps it one 4 KiB
//! page at a time: 7 000 page faults for the teapot, a tenth of its run.
//! Where the system leaves huge pages to the program's choice (Linux's
//! `transparent_hugepage=madvise`, the common default), a block that starts
//! on a 2 MiB boundary and asks for them gets 2 MiB pages: 512 times fewer
//! faults. The system allocator's own large blocks start a few bytes into
//! a mapping at any address, so they would span huge pages only partly and
//! get none; hence the mappings here. Elsewhere the request is a no-op.

use std::alloc::{GlobalAlloc, Layout, System};

/// Blocks at least this large get their own mapping: the huge page size
/// of x86-64 and of 4 KiB-page arm64.
const HUGE: usize = 2 << 20;

/// [`System`], with large blocks mapped as the module's documentation says.
pub struct HugePageAllocator;

/// Whether a block of `layout` is mapped here rather than by [`System`]:
/// a pure function of the layout, so `dealloc` knows where a block is from.
fn mapped(layout: Layout) -> bool {
    cfg!(target_os = "linux") && layout.size() >= HUGE && layout.align() <= HUGE
}

/// The length of the mapping for a block of `size` bytes.
fn mapping_len(size: usize) -> usize {
    size.next_multiple_of(HUGE)
}

#[cfg(target_os = "linux")]
mod map {
    use super::{HUGE, mapping_len};
    use rustix::mm::{
        Advice, MapFlags, MremapFlags, ProtFlags, madvise, mmap_anonymous, mremap, munmap,
    };
    use std::ffi::c_void;

    /// A zeroed, writable mapping of `mapping_len(size)` bytes starting on
    /// a huge-page boundary, or null.
    pub(super) fn map(size: usize) -> *mut u8 {
        let len = mapping_len(size);
        // One huge page more than needed, to cut an aligned stretch from.
        let Some(over) = len.checked_add(HUGE) else {
            return std::ptr::null_mut();
        };
        // SAFETY: a new private anonymous mapping at an address the kernel
        // chooses; it aliases nothing.
        let Ok(base) = (unsafe {
            mmap_anonymous(
                std::ptr::null_mut(),
                over,
                ProtFlags::READ | ProtFlags::WRITE,
                MapFlags::PRIVATE,
            )
        }) else {
            return std::ptr::null_mut();
        };
        let base = base as usize;
        let start = base.next_multiple_of(HUGE);
        // SAFETY: the head and tail cut off lie inside the mapping just
        // made, outside the stretch handed out, and nothing refers to them.
        // MADV_HUGEPAGE only changes how the stretch is backed.
        unsafe {
            if start > base {
                let _ = munmap(base as *mut c_void, start - base);
            }
            let tail = base + over - (start + len);
            if tail > 0 {
                let _ = munmap((start + len) as *mut c_void, tail);
            }
            let _ = madvise(start as *mut c_void, len, Advice::LinuxHugepage);
        }
        start as *mut u8
    }

    /// Resizes a block [`map`] gave for `size` bytes to `new_size` bytes
    /// (both mapped sizes), moving it without a copy where it cannot grow
    /// in place; null where the kernel refuses, the block then unchanged.
    ///
    /// # Safety
    /// `ptr` came from `map(size)`; on success it is not used again.
    pub(super) unsafe fn remap(ptr: *mut u8, size: usize, new_size: usize) -> *mut u8 {
        let (old, new) = (mapping_len(size), mapping_len(new_size));
        // SAFETY: the caller's contract: the whole old mapping is this
        // block's, and the kernel moves its pages (contents kept).
        match unsafe { mremap(ptr.cast(), old, new, MremapFlags::MAYMOVE) } {
            Ok(p) => {
                // SAFETY: as in `map`.
                let _ = unsafe { madvise(p, new, Advice::LinuxHugepage) };
                p.cast()
            }
            Err(_) => std::ptr::null_mut(),
        }
    }

    /// Unmaps a block [`map`] gave for `size` bytes.
    ///
    /// # Safety
    /// `ptr` came from `map(size)` and is not used again.
    pub(super) unsafe fn unmap(ptr: *mut u8, size: usize) {
        // SAFETY: the caller's contract: the whole mapping is this block's.
        let _ = unsafe { munmap(ptr.cast(), mapping_len(size)) };
    }
}

#[cfg(not(target_os = "linux"))]
mod map {
    pub(super) fn map(_size: usize) -> *mut u8 {
        unreachable!("`mapped` is false off Linux")
    }
    pub(super) unsafe fn remap(_ptr: *mut u8, _size: usize, _new_size: usize) -> *mut u8 {
        unreachable!("`mapped` is false off Linux")
    }
    pub(super) unsafe fn unmap(_ptr: *mut u8, _size: usize) {
        unreachable!("`mapped` is false off Linux")
    }
}

// SAFETY: a block of a `mapped` layout is a mapping of its own (fresh ones
// zeroed and aligned to `HUGE`, moved ones to a page, either way to the
// layout's alignment; at least as long as the block), resized with
// `mremap` and given back with `munmap`; any other block is `System`'s,
// given back to it with the same layout.
unsafe impl GlobalAlloc for HugePageAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if mapped(layout) {
            map::map(layout.size())
        } else {
            // SAFETY: the caller's contract for `alloc`.
            unsafe { System.alloc(layout) }
        }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if mapped(layout) {
            // A new mapping is zeroed, and no page is touched yet.
            map::map(layout.size())
        } else {
            // SAFETY: the caller's contract for `alloc_zeroed`.
            unsafe { System.alloc_zeroed(layout) }
        }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if mapped(layout) {
            // SAFETY: `ptr` came from `map` for this layout's size.
            unsafe { map::unmap(ptr, layout.size()) }
        } else {
            // SAFETY: `ptr` came from `System` with this layout.
            unsafe { System.dealloc(ptr, layout) }
        }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller's contract for `realloc`: `new_size` is valid
        // for the alignment.
        let new = unsafe { Layout::from_size_align_unchecked(new_size, layout.align()) };
        match (mapped(layout), mapped(new)) {
            // SAFETY: `ptr` came from `System` with `layout`.
            (false, false) => unsafe { System.realloc(ptr, layout, new_size) },
            (true, true) if mapping_len(new_size) == mapping_len(layout.size()) => ptr,
            // A moved mapping starts on a 4 KiB page, enough for any but a
            // larger alignment.
            // SAFETY: `ptr` came from `map` for `layout.size()`.
            (true, true) if layout.align() <= 4096 => unsafe {
                map::remap(ptr, layout.size(), new_size)
            },
            _ => {
                // SAFETY: `new` has a non-zero size; the two blocks are
                // live and distinct while the shorter length is copied.
                unsafe {
                    let p = self.alloc(new);
                    if !p.is_null() {
                        std::ptr::copy_nonoverlapping(ptr, p, layout.size().min(new_size));
                        self.dealloc(ptr, layout);
                    }
                    p
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_of_every_size_are_zeroed_aligned_and_keep_what_is_written() {
        let a = HugePageAllocator;
        for (size, align) in [
            (1, 1),
            (4095, 8),
            (HUGE - 1, 16),
            (HUGE, 64),
            (3 * HUGE + 17, 4096),
        ] {
            // SAFETY: non-zero sizes; each block is written and read within
            // its bounds and freed with the layout it has at that moment.
            unsafe {
                let mut layout = Layout::from_size_align(size, align).unwrap();
                let mut p = a.alloc_zeroed(layout);
                assert!(!p.is_null() && (p as usize).is_multiple_of(align), "{size}");
                if size >= HUGE {
                    assert!(
                        (p as usize).is_multiple_of(HUGE),
                        "{size}: on a huge-page boundary"
                    );
                }
                let block = std::slice::from_raw_parts_mut(p, size);
                assert!(block.iter().all(|&b| b == 0), "{size}: zeroed");
                block.fill(0xA5);
                // Grow across the threshold (or past another huge page),
                // then shrink back: what was written stays.
                for new_size in [size * 2 + HUGE, size] {
                    p = a.realloc(p, layout, new_size);
                    assert!(!p.is_null());
                    let kept = std::slice::from_raw_parts_mut(p, new_size);
                    let old = layout.size().min(new_size);
                    assert!(
                        kept[..old].iter().all(|&b| b == 0xA5),
                        "{size} -> {new_size}"
                    );
                    kept[old..].fill(0xA5);
                    layout = Layout::from_size_align(new_size, align).unwrap();
                }
                a.dealloc(p, layout);
            }
        }
    }
}

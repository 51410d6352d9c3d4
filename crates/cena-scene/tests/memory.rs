//! How many bytes the scene model takes per static instance: a flat scene
//! of groups, each a translate and a model, loaded with an allocator that
//! counts what is live. The evaluated instances (`Instance`, what a frame
//! draws) are counted apart. The bound is issue 22's goal, 200 bytes with
//! malloc's overhead: a group's one transform and one model are held in
//! the node ([`cena_scene::Few`]) and the models share one material, so
//! such an instance is its node and no heap block (140 bytes when this
//! was written; docs/performance.md, "Huge scenes", has the figures).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicIsize, Ordering};

use cena_scene::{Instance, LoadOptions, Model, Node, Span, Transform};

/// The system allocator, counting the bytes and blocks that are live.
struct Counting;

static BYTES: AtomicIsize = AtomicIsize::new(0);
static BLOCKS: AtomicIsize = AtomicIsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        BYTES.fetch_add(layout.size() as isize, Ordering::Relaxed);
        BLOCKS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: the caller's layout is passed on unchanged.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        BYTES.fetch_sub(layout.size() as isize, Ordering::Relaxed);
        BLOCKS.fetch_sub(1, Ordering::Relaxed);
        // SAFETY: as above; `ptr` came from `alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// `n` sibling groups as `scripts/make-big.py DIR N flat` writes them.
fn flat(n: usize) -> String {
    let mut xml = String::from("<world>\n");
    for i in 0..n {
        xml.push_str(&format!(
            "  <group><transform><translate x=\"{}\" y=\"0\" z=\"{}\"/></transform>\
             <models><model file=\"tri.3d\"/></models></group>\n",
            i % 1000,
            i / 1000
        ));
    }
    xml.push_str("</world>\n");
    xml
}

#[test]
fn a_static_instance_takes_at_most_the_goal() {
    const N: usize = 20_000;
    let xml = flat(N);
    let opts = LoadOptions { check_files: false };
    let (bytes0, blocks0) = (BYTES.load(Ordering::SeqCst), BLOCKS.load(Ordering::SeqCst));
    let scene = cena_scene::load_str_with(&xml, "big.xml".as_ref(), &opts).expect("loads");
    let bytes = (BYTES.load(Ordering::SeqCst) - bytes0) as f64 / N as f64;
    let blocks = (BLOCKS.load(Ordering::SeqCst) - blocks0) as f64 / N as f64;
    // glibc's malloc adds 8 bytes to a block and rounds it up to 16.
    let with_overhead = bytes + blocks * 16.0;
    eprintln!(
        "per instance: {bytes:.1} bytes in {blocks:.2} blocks (about {with_overhead:.0} with \
         the allocator's overhead); Node {} Model {} Transform {} Span {}; an evaluated \
         Instance {} more",
        size_of::<Node>(),
        size_of::<Model>(),
        size_of::<Transform>(),
        size_of::<Span>(),
        size_of::<Instance>()
    );
    assert_eq!(scene.nodes.len(), N);
    assert!(
        with_overhead <= 200.0,
        "{with_overhead:.0} bytes per instance, more than issue 22's 200"
    );
}

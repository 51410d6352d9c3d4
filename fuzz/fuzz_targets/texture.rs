//! Fuzzes texture decoding exactly as the renderer runs it (this includes
//! cena-render's own `texture_decode.rs`, which needs no GPU): bytes either
//! fail with a message, or decode to an image within the limits, downscaled
//! to the GPU maximum given.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../crates/cena-render/src/texture_decode.rs"]
#[allow(dead_code)]
mod texture_decode;

fuzz_target!(|data: &[u8]| {
    const GPU_MAX: u32 = 256;
    if let Ok(t) = texture_decode::decode_texture(data, GPU_MAX) {
        let (w, h) = t.image.dimensions();
        assert!(w >= 1 && h >= 1 && w <= GPU_MAX && h <= GPU_MAX, "{w}×{h}");
        assert_eq!(t.image.as_raw().len(), 4 * w as usize * h as usize);
    }
});

//! Fuzzes texture decoding exactly as the renderer runs it (cena-assets'
//! `decode_texture`, which needs no GPU): bytes either fail with a message,
//! or decode to an image within the limits, downscaled to the GPU maximum
//! given, and make a mip chain down to 1×1.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    const GPU_MAX: u32 = 256;
    if let Ok(t) = cena_assets::decode_texture(data, GPU_MAX) {
        let (w, h) = t.image.dimensions();
        assert!(w >= 1 && h >= 1 && w <= GPU_MAX && h <= GPU_MAX, "{w}×{h}");
        assert_eq!(t.image.as_raw().len(), 4 * w as usize * h as usize);
        let levels = cena_assets::mip_chain(t.image);
        assert_eq!(levels.last().map(|l| l.dimensions()), Some((1, 1)));
    }
});

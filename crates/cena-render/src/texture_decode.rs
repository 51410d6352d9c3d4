//! Texture files to pixels, with no GPU: the step a hostile or broken image
//! reaches first, kept apart (it needs only `image` and `std`) so the fuzz
//! target can include this very file and test what the renderer runs.

use std::io::Cursor;

/// No texture side above this is accepted, whatever the GPU allows: larger
/// images are almost always a mistake, and decoding one would take gigabytes.
pub const MAX_TEXTURE_SIDE: u32 = 32 * 1024;

/// The most RGBA bytes a texture may decode to (2^28, 256 MiB: 8192×8192
/// pixels, or any shape with as many). The side limit alone lets a 2.5 KB
/// JPEG claim 15578×20467 pixels (1.3 GB and many seconds to decode); this
/// budget is checked from the header, before any pixel is allocated.
pub const MAX_DECODED_BYTES: u64 = 1 << 28;

/// What decoding gave: the pixels, and a warning when they were shrunk to
/// fit the GPU.
pub struct DecodedTexture {
    pub image: image::RgbaImage,
    pub warning: Option<String>,
}

/// Decodes image bytes whatever their extension says (the format is guessed
/// from the content). Images wider or taller than [`MAX_TEXTURE_SIDE`] are
/// refused before their pixels are allocated; images above `gpu_max_side`
/// (the adapter's maximum texture size) are downscaled, keeping the aspect
/// ratio, with a warning.
pub fn decode_texture(bytes: &[u8], gpu_max_side: u32) -> Result<DecodedTexture, String> {
    let (w, h) = reader(bytes, header_limits())?
        .into_dimensions()
        .map_err(describe)?;
    check_side(w, h)?;
    let image = reader(bytes, limits_for(w, h))?
        .decode()
        .map_err(describe)?
        .to_rgba8();
    let mut decoded = fit_to_gpu(image, gpu_max_side.clamp(1, MAX_TEXTURE_SIDE));
    if is_cut_jpeg(bytes) {
        // The decoder fills what is missing with grey and says nothing.
        let cut = "the JPEG data ends early (no end-of-image marker): the missing rows are grey";
        decoded.warning = Some(match decoded.warning {
            Some(w) => format!("{w}; {cut}"),
            None => cut.to_string(),
        });
    }
    Ok(decoded)
}

/// Whether `bytes` are a JPEG without its end-of-image marker (FF D9),
/// allowing for padding after it: a file cut short by a failed copy.
fn is_cut_jpeg(bytes: &[u8]) -> bool {
    if !bytes.starts_with(&[0xFF, 0xD8]) {
        return false;
    }
    let end = bytes
        .iter()
        .rposition(|&b| b != 0 && !b.is_ascii_whitespace())
        .map_or(0, |i| i + 1);
    !bytes[..end].ends_with(&[0xFF, 0xD9])
}

/// A reader for `bytes` with the format guessed from their content.
fn reader(
    bytes: &[u8],
    limits: image::Limits,
) -> Result<image::ImageReader<Cursor<&[u8]>>, String> {
    let mut reader = image::ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| e.to_string())?;
    if reader.format().is_none() {
        return Err("not a PNG or JPEG image (unknown format)".into());
    }
    reader.limits(limits);
    Ok(reader)
}

fn header_limits() -> image::Limits {
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_TEXTURE_SIDE);
    limits.max_image_height = Some(MAX_TEXTURE_SIDE);
    limits.max_alloc = Some(1 << 26);
    limits
}

fn describe(e: image::ImageError) -> String {
    match e {
        image::ImageError::Limits(_) => format!(
            "the image is larger than {MAX_TEXTURE_SIDE}×{MAX_TEXTURE_SIDE} pixels \
             (or needs more memory than its size allows), the most cena accepts"
        ),
        e => e.to_string(),
    }
}

fn check_side(w: u32, h: u32) -> Result<(), String> {
    if w == 0 || h == 0 {
        return Err(format!(
            "the image is {w}×{h} pixels; expected at least 1×1"
        ));
    }
    if w > MAX_TEXTURE_SIDE || h > MAX_TEXTURE_SIDE {
        return Err(format!(
            "the image is {w}×{h} pixels, larger than {MAX_TEXTURE_SIDE}×{MAX_TEXTURE_SIDE}, \
             the most cena accepts"
        ));
    }
    let bytes = u64::from(w) * u64::from(h) * 4;
    if bytes > MAX_DECODED_BYTES {
        return Err(format!(
            "the image is {w}×{h} pixels ({} MiB decoded), more than the {} MiB \
             (8192×8192 pixels) cena decodes for a texture; shrink it",
            bytes >> 20,
            MAX_DECODED_BYTES >> 20
        ));
    }
    Ok(())
}

/// Allocation limits for an image already known to be `w`×`h`: its RGBA
/// pixels twice over (decode buffer and conversion), so a file cannot make
/// the decoder allocate beyond what its header declared.
fn limits_for(w: u32, h: u32) -> image::Limits {
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_TEXTURE_SIDE);
    limits.max_image_height = Some(MAX_TEXTURE_SIDE);
    let pixels = u64::from(w) * u64::from(h);
    let cap = MAX_DECODED_BYTES * 4;
    limits.max_alloc = Some(pixels.saturating_mul(16).clamp(1 << 20, cap));
    limits
}

/// Shrinks `image` so neither side exceeds `max_side`.
fn fit_to_gpu(image: image::RgbaImage, max_side: u32) -> DecodedTexture {
    let (w, h) = image.dimensions();
    if w <= max_side && h <= max_side {
        return DecodedTexture {
            image,
            warning: None,
        };
    }
    let scale = f64::from(max_side) / f64::from(w.max(h));
    let nw = ((f64::from(w) * scale).round() as u32).clamp(1, max_side);
    let nh = ((f64::from(h) * scale).round() as u32).clamp(1, max_side);
    let small = image::imageops::resize(&image, nw, nh, image::imageops::FilterType::Triangle);
    DecodedTexture {
        image: small,
        warning: Some(format!(
            "the image is {w}×{h} pixels, above this GPU's maximum texture size \
             {max_side}; downscaled to {nw}×{nh}"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn png(w: u32, h: u32) -> Vec<u8> {
        let img = image::RgbaImage::from_pixel(w, h, image::Rgba([10, 20, 30, 255]));
        let mut out = Vec::new();
        img.write_to(&mut Cursor::new(&mut out), image::ImageFormat::Png)
            .expect("encoding a small PNG in memory cannot fail");
        out
    }

    #[test]
    fn small_image_decodes_unchanged() {
        let t = decode_texture(&png(4, 3), 8192).unwrap();
        assert_eq!(t.image.dimensions(), (4, 3));
        assert!(t.warning.is_none());
    }

    #[test]
    fn a_jpeg_cut_short_decodes_with_a_warning() {
        let img =
            image::RgbImage::from_fn(64, 64, |x, y| image::Rgb([x as u8 * 4, y as u8 * 4, 9]));
        let mut jpeg = Vec::new();
        img.write_to(&mut Cursor::new(&mut jpeg), image::ImageFormat::Jpeg)
            .expect("encoding a small JPEG in memory cannot fail");
        let whole = decode_texture(&jpeg, 8192).expect("decodes");
        assert!(whole.warning.is_none(), "{:?}", whole.warning);
        let mut padded = jpeg.clone();
        padded.extend([0, 0, b'\n']);
        assert!(decode_texture(&padded, 8192).unwrap().warning.is_none());
        // The decoder accepts the cut file (grey where data is missing).
        let cut = decode_texture(&jpeg[..jpeg.len() * 2 / 3], 8192).expect("decodes, in part");
        let w = cut.warning.expect("a cut JPEG warns");
        assert!(w.contains("ends early"), "{w}");
    }

    #[test]
    fn image_above_gpu_max_is_downscaled_with_a_warning() {
        let t = decode_texture(&png(64, 16), 32).unwrap();
        assert_eq!(t.image.dimensions(), (32, 8));
        let w = t.warning.expect("a warning");
        assert!(w.contains("downscaled to 32×8"), "{w}");
    }

    #[test]
    fn header_above_32k_is_refused_before_decoding() {
        // A valid PNG header and IHDR claiming 40000×10 pixels, no data.
        let mut bytes = png(1, 1);
        bytes[16..20].copy_from_slice(&40_000u32.to_be_bytes());
        let crc = crc32(&bytes[12..29]);
        bytes[29..33].copy_from_slice(&crc.to_be_bytes());
        let e = decode_texture(&bytes, 8192).err().expect("refused");
        assert!(e.contains("32768"), "{e}");
    }

    #[test]
    fn a_small_file_claiming_a_huge_image_is_refused_from_its_header() {
        // A fuzz finding: a 2.5 KB JPEG that declares 15578×20467 pixels
        // (within the side limit) and took over 10 s to decode.
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fuzz/regressions/texture-slow-large-image");
        let bytes = std::fs::read(&path).expect("the fuzz regression input");
        let e = decode_texture(&bytes, 8192).err().expect("refused");
        assert!(e.contains("15578×20467") && e.contains("256 MiB"), "{e}");
    }

    #[test]
    fn the_budget_is_the_decoded_size_not_the_side() {
        // Sides both within 32k but 8193×8192 pixels: just over the budget.
        assert!(check_side(8192, 8192).is_ok());
        let e = check_side(8193, 8192).expect_err("over the budget");
        assert!(e.contains("8193×8192"), "{e}");
        assert!(
            check_side(32_768, 2048).is_ok(),
            "a long strip within budget"
        );
    }

    /// The PNG chunk checksum, so an edited header is still well formed.
    fn crc32(data: &[u8]) -> u32 {
        let mut crc = !0u32;
        for &b in data {
            crc ^= u32::from(b);
            for _ in 0..8 {
                crc = if crc & 1 == 1 {
                    (crc >> 1) ^ 0xEDB8_8320
                } else {
                    crc >> 1
                };
            }
        }
        !crc
    }

    #[test]
    fn garbage_is_an_error() {
        let e = decode_texture(b"this is not an image", 8192).err().unwrap();
        assert!(e.contains("unknown format"), "{e}");
    }
}

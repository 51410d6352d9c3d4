//! Texture files to pixels, with no GPU: the step a hostile or broken image
//! reaches first, so the fuzz target (`fuzz/fuzz_targets/texture.rs`) tests
//! exactly what the renderer runs. Also the mip chain each texture is
//! uploaded with, made here on the CPU.

use std::io::Cursor;
use std::path::Path;

use cena_source::{Disk, Source};
use rayon::prelude::*;

/// No texture side above this is accepted, whatever the GPU allows: larger
/// images are almost always a mistake, and decoding one would take gigabytes.
pub const MAX_TEXTURE_SIDE: u32 = 32 * 1024;

/// The most RGBA bytes a texture may decode to (2^28, 256 MiB: 8192×8192
/// pixels, or any shape with as many). The side limit alone lets a 2.5 KB
/// JPEG claim 15578×20467 pixels (1.3 GB and many seconds to decode); this
/// budget is checked from the header, before any pixel is allocated.
pub const MAX_DECODED_BYTES: u64 = 1 << 28;

/// What decoding gave: the pixels, and warnings when they were shrunk to
/// fit the GPU or cut short.
pub struct DecodedTexture {
    /// The pixels, at most the GPU's maximum side.
    pub image: image::RgbaImage,
    /// What is not as the file meant it, in the order found.
    pub warnings: Vec<TextureWarning>,
}

/// Why a texture that decoded is not quite what its file holds. Typed, so
/// a caller can tell a downscale from a damaged file; the text is the
/// message users read (several join with `; `, see [`join_warnings`]).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TextureWarning {
    /// The image was larger than the GPU allows and was shrunk.
    #[error(
        "the image is {width}×{height} pixels, above this GPU's maximum texture size \
         {max_side}; downscaled to {new_width}×{new_height}"
    )]
    Downscaled {
        /// The file's width.
        width: u32,
        /// The file's height.
        height: u32,
        /// The GPU's maximum texture side.
        max_side: u32,
        /// The width uploaded.
        new_width: u32,
        /// The height uploaded.
        new_height: u32,
    },
    /// A JPEG without its end marker: the decoder greys the missing rows.
    #[error("the JPEG data ends early (no end-of-image marker): the missing rows are grey")]
    CutShort,
}

/// Several texture warnings as one message, `; ` between them.
pub fn join_warnings(warnings: &[TextureWarning]) -> String {
    let texts: Vec<String> = warnings.iter().map(ToString::to_string).collect();
    texts.join("; ")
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
        decoded.warnings.push(TextureWarning::CutShort);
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
            warnings: Vec::new(),
        };
    }
    let scale = f64::from(max_side) / f64::from(w.max(h));
    let nw = ((f64::from(w) * scale).round() as u32).clamp(1, max_side);
    let nh = ((f64::from(h) * scale).round() as u32).clamp(1, max_side);
    let small = image::imageops::resize(&image, nw, nh, image::imageops::FilterType::Triangle);
    DecodedTexture {
        image: small,
        warnings: vec![TextureWarning::Downscaled {
            width: w,
            height: h,
            max_side,
            new_width: nw,
            new_height: nh,
        }],
    }
}

/// An RGBA8 image with its mip chain, made on the CPU with a 2×2 box filter
/// (the GPU has no mip generation of its own in wgpu).
pub fn mip_chain(base: image::RgbaImage) -> Vec<image::RgbaImage> {
    let mut levels = vec![base];
    loop {
        let prev = levels.last().expect("starts non-empty");
        let (w, h) = prev.dimensions();
        if w == 1 && h == 1 {
            break;
        }
        levels.push(half_size(prev));
    }
    levels
}

/// The next mip level: each texel the rounded mean of a 2×2 block (an odd
/// last row or column repeats itself). Works on whole rows of bytes: a
/// texture's whole chain is made at load, and per-pixel accessors made it
/// a twentieth of the solar system's load time.
fn half_size(prev: &image::RgbaImage) -> image::RgbaImage {
    let (w, h) = prev.dimensions();
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let row_bytes = 4 * w as usize;
    let src = prev.as_raw();
    let mut out = vec![0u8; 4 * (nw * nh) as usize];
    for (y, dst) in out.chunks_exact_mut(4 * nw as usize).enumerate() {
        let y0 = (2 * y).min(h as usize - 1);
        let y1 = (2 * y + 1).min(h as usize - 1);
        let (r0, r1) = (
            &src[y0 * row_bytes..(y0 + 1) * row_bytes],
            &src[y1 * row_bytes..(y1 + 1) * row_bytes],
        );
        for (x, texel) in dst.chunks_exact_mut(4).enumerate() {
            let x0 = 4 * (2 * x).min(w as usize - 1);
            let x1 = 4 * (2 * x + 1).min(w as usize - 1);
            for k in 0..4 {
                let sum = u32::from(r0[x0 + k])
                    + u32::from(r0[x1 + k])
                    + u32::from(r1[x0 + k])
                    + u32::from(r1[x1 + k]);
                texel[k] = ((sum + 2) / 4) as u8;
            }
        }
    }
    image::RgbaImage::from_raw(nw, nh, out).expect("the buffer is nw × nh texels")
}

/// A magenta and black checkerboard, shown where a texture failed to load:
/// impossible to mistake for a real texture.
pub fn checkerboard() -> image::RgbaImage {
    image::RgbaImage::from_fn(64, 64, |x, y| {
        if ((x / 8) + (y / 8)) % 2 == 0 {
            image::Rgba([255, 0, 255, 255])
        } else {
            image::Rgba([0, 0, 0, 255])
        }
    })
}

/// A texture file decoded, with its mip chain made: what the renderer uploads.
pub struct DecodedLevels {
    /// The full-size image first, down to 1×1.
    pub levels: Vec<image::RgbaImage>,
    /// Set when the image was shrunk to fit the GPU or cut short.
    pub warnings: Vec<TextureWarning>,
}

/// Decodes `paths` and makes their mip chains on the machine's threads, in
/// the order given: textures are independent, and decoding them is most
/// of a textured scene's load time. The caller passes a few at a time so
/// that only those are held in memory at once.
pub fn decode_textures(paths: &[&Path], gpu_max_side: u32) -> Vec<Result<DecodedLevels, String>> {
    decode_textures_from(&Disk, paths, gpu_max_side)
}

/// [`decode_textures`] with the files read from `source` instead of the
/// disk.
pub fn decode_textures_from(
    source: &dyn Source,
    paths: &[&Path],
    gpu_max_side: u32,
) -> Vec<Result<DecodedLevels, String>> {
    let one = |path: &&Path| {
        decode_image_from(source, path, gpu_max_side).map(|d| DecodedLevels {
            levels: mip_chain(d.image),
            warnings: d.warnings,
        })
    };
    if paths.len() < 2 {
        return paths.iter().map(one).collect();
    }
    paths.par_iter().with_max_len(1).map(one).collect()
}

/// Decodes an image file, saying why it could not be; an image above the
/// GPU's maximum texture side comes back downscaled, with a warning.
pub fn decode_image(path: &Path, gpu_max_side: u32) -> Result<DecodedTexture, String> {
    decode_image_from(&Disk, path, gpu_max_side)
}

/// [`decode_image`] with the file read from `source` instead of the disk.
pub fn decode_image_from(
    source: &dyn Source,
    path: &Path,
    gpu_max_side: u32,
) -> Result<DecodedTexture, String> {
    let bytes = source.read(path).map_err(|e| e.to_string())?;
    decode_texture(&bytes, gpu_max_side)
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
        assert!(t.warnings.is_empty());
    }

    #[test]
    fn a_jpeg_cut_short_decodes_with_a_warning() {
        let img =
            image::RgbImage::from_fn(64, 64, |x, y| image::Rgb([x as u8 * 4, y as u8 * 4, 9]));
        let mut jpeg = Vec::new();
        img.write_to(&mut Cursor::new(&mut jpeg), image::ImageFormat::Jpeg)
            .expect("encoding a small JPEG in memory cannot fail");
        let whole = decode_texture(&jpeg, 8192).expect("decodes");
        assert!(whole.warnings.is_empty(), "{:?}", whole.warnings);
        let mut padded = jpeg.clone();
        padded.extend([0, 0, b'\n']);
        assert!(decode_texture(&padded, 8192).unwrap().warnings.is_empty());
        // The decoder accepts the cut file (grey where data is missing).
        let cut = decode_texture(&jpeg[..jpeg.len() * 2 / 3], 8192).expect("decodes, in part");
        assert_eq!(cut.warnings, [TextureWarning::CutShort]);
        let w = join_warnings(&cut.warnings);
        assert!(w.contains("ends early"), "{w}");
    }

    #[test]
    fn image_above_gpu_max_is_downscaled_with_a_warning() {
        let t = decode_texture(&png(64, 16), 32).unwrap();
        assert_eq!(t.image.dimensions(), (32, 8));
        let w = join_warnings(&t.warnings);
        assert_eq!(
            w,
            "the image is 64×16 pixels, above this GPU's maximum texture size 32; \
             downscaled to 32×8"
        );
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

    #[test]
    fn mip_chain_halves_down_to_one_pixel_and_averages() {
        let img = image::RgbaImage::from_fn(4, 2, |x, _| {
            image::Rgba([if x < 2 { 0 } else { 200 }, 0, 0, 255])
        });
        let levels = mip_chain(img);
        let dims: Vec<_> = levels.iter().map(|l| l.dimensions()).collect();
        assert_eq!(dims, vec![(4, 2), (2, 1), (1, 1)]);
        assert_eq!(levels[2].get_pixel(0, 0).0, [100, 0, 0, 255]);
    }

    #[test]
    fn odd_sizes_average_their_blocks_and_repeat_the_last_row_and_column() {
        let img = image::RgbaImage::from_fn(7, 3, |x, y| {
            let v = (x * 37 + y * 91) as u8;
            image::Rgba([v, v.wrapping_mul(3), 255 - v, (x * y) as u8])
        });
        let next = half_size(&img);
        assert_eq!(next.dimensions(), (3, 1));
        for (x, y, p) in next.enumerate_pixels() {
            for k in 0..4 {
                let at = |sx: u32, sy: u32| u32::from(img.get_pixel(sx.min(6), sy.min(2)).0[k]);
                let sum = at(2 * x, 2 * y)
                    + at(2 * x + 1, 2 * y)
                    + at(2 * x, 2 * y + 1)
                    + at(2 * x + 1, 2 * y + 1);
                assert_eq!(
                    u32::from(p.0[k]),
                    (sum + 2) / 4,
                    "texel ({x}, {y}) channel {k}"
                );
            }
        }
        let tall = half_size(&image::RgbaImage::new(1, 5));
        assert_eq!(tall.dimensions(), (1, 2));
    }

    #[test]
    fn files_decode_in_order_with_their_chains_and_errors() {
        let dir = tempfile::tempdir().expect("a temporary folder");
        let a = dir.path().join("a.png");
        let b = dir.path().join("missing.png");
        let c = dir.path().join("c.png");
        std::fs::write(&a, png(4, 2)).expect("write a");
        std::fs::write(&c, png(1, 1)).expect("write c");
        let out = decode_textures(&[a.as_path(), b.as_path(), c.as_path()], 8192);
        assert_eq!(out.len(), 3);
        assert_eq!(out[0].as_ref().map(|d| d.levels.len()).ok(), Some(3));
        assert!(out[1].is_err());
        assert_eq!(out[2].as_ref().map(|d| d.levels.len()).ok(), Some(1));
    }
}

//! Boolean pixel masks: which pixels of an image count as "drawn".
//!
//! Both metrics work on masks rather than colours first, because the
//! references were drawn by a different rasteriser: the question "is there
//! something here?" is far more stable across rasterisers than exact colours.

use image::RgbaImage;

/// A width × height grid of flags, row-major.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Mask {
    width: u32,
    height: u32,
    bits: Vec<bool>,
}

impl Mask {
    /// A mask with every flag set by `f(x, y)`.
    pub fn from_fn(width: u32, height: u32, mut f: impl FnMut(u32, u32) -> bool) -> Self {
        let mut bits = Vec::with_capacity(width as usize * height as usize);
        for y in 0..height {
            for x in 0..width {
                bits.push(f(x, y));
            }
        }
        Self {
            width,
            height,
            bits,
        }
    }

    /// Pixels whose brightest channel is above `threshold` (0–255). Alpha is
    /// ignored: screenshots and renders are opaque, and a stray alpha value
    /// must not hide a drawn pixel.
    pub fn non_black(img: &RgbaImage, threshold: u8) -> Self {
        Self::from_fn(img.width(), img.height(), |x, y| {
            let p = img.get_pixel(x, y).0;
            p[0].max(p[1]).max(p[2]) > threshold
        })
    }

    /// Columns in the mask, the width of the image it was made from.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Rows in the mask, the height of the image it was made from.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The flag at (x, y); false outside the mask, so neighbourhood code
    /// needs no bounds checks of its own.
    pub fn get(&self, x: i64, y: i64) -> bool {
        if x < 0 || y < 0 || x >= i64::from(self.width) || y >= i64::from(self.height) {
            return false;
        }
        self.bits[y as usize * self.width as usize + x as usize]
    }

    /// Number of set flags.
    pub fn count(&self) -> u64 {
        self.bits.iter().filter(|&&b| b).count() as u64
    }

    /// Every flag in row-major order, for metrics that walk two masks together.
    pub fn iter(&self) -> impl Iterator<Item = bool> + '_ {
        self.bits.iter().copied()
    }

    /// The set of pixels within Euclidean distance `radius` of a set pixel.
    /// "Does the other image have a line pixel within 2 px?" is then a
    /// single lookup in the dilated mask.
    pub fn dilate(&self, radius: f32) -> Self {
        let offsets = disc_offsets(radius);
        let mut out = vec![false; self.bits.len()];
        let (w, h) = (i64::from(self.width), i64::from(self.height));
        for y in 0..h {
            for x in 0..w {
                if !self.get(x, y) {
                    continue;
                }
                for &(dx, dy) in &offsets {
                    let (nx, ny) = (x + dx, y + dy);
                    if nx >= 0 && ny >= 0 && nx < w && ny < h {
                        out[(ny * w + nx) as usize] = true;
                    }
                }
            }
        }
        Self {
            width: self.width,
            height: self.height,
            bits: out,
        }
    }

    /// Whether both masks have the same size, the precondition of every
    /// two-mask operation.
    pub fn same_size(&self, other: &Mask) -> bool {
        self.width == other.width && self.height == other.height
    }
}

/// Integer offsets (dx, dy) with dx² + dy² ≤ radius², the origin included.
fn disc_offsets(radius: f32) -> Vec<(i64, i64)> {
    let r = radius.max(0.0);
    let reach = r.floor() as i64;
    let r2 = r * r;
    let mut out = Vec::new();
    for dy in -reach..=reach {
        for dx in -reach..=reach {
            if (dx * dx + dy * dy) as f32 <= r2 {
                out.push((dx, dy));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    #[test]
    fn threshold_is_on_the_brightest_channel() {
        let img = RgbaImage::from_fn(4, 1, |x, _| match x {
            0 => Rgba([0, 0, 0, 255]),
            1 => Rgba([0, 9, 0, 255]),
            2 => Rgba([8, 8, 8, 255]),
            _ => Rgba([0, 0, 200, 0]),
        });
        let m = Mask::non_black(&img, 8);
        assert_eq!(m.iter().collect::<Vec<_>>(), [false, true, false, true]);
    }

    #[test]
    fn dilating_one_pixel_by_two_gives_the_13_pixel_disc() {
        let m = Mask::from_fn(9, 9, |x, y| x == 4 && y == 4);
        let d = m.dilate(2.0);
        assert_eq!(d.count(), 13);
        assert!(d.get(6, 4) && d.get(4, 2) && d.get(5, 5));
        assert!(!d.get(6, 5), "(2,1) is sqrt(5) > 2 away");
    }

    #[test]
    fn dilation_stops_at_the_border() {
        let m = Mask::from_fn(3, 3, |x, y| x == 0 && y == 0);
        assert_eq!(m.dilate(1.0).count(), 3);
        assert_eq!(m.dilate(0.0), m);
    }

    #[test]
    fn outside_reads_as_unset() {
        let m = Mask::from_fn(2, 2, |_, _| true);
        assert!(!m.get(-1, 0) && !m.get(0, 2) && m.get(1, 1));
    }
}

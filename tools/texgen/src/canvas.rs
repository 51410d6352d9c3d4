//! A floating-point RGBA image filled in parallel by a per-pixel function,
//! plus the mapping from an equirectangular pixel to a direction on the
//! sphere that every planet map uses.

use glam::{Vec3, Vec4};
use std::f32::consts::{PI, TAU};

/// Linear RGBA, each channel nominally 0–1 (clamped on output).
pub type Rgba = Vec4;

/// A width × height grid of [`Rgba`], row 0 at the top like image files.
#[derive(Debug, Clone)]
pub struct Canvas {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Rgba>,
}

impl Canvas {
    /// Evaluates `f(x, y)` for every pixel, rows split across the CPU cores.
    /// Each pixel depends only on its coordinates, so the result does not
    /// depend on how many threads ran.
    pub fn from_fn<F>(width: u32, height: u32, f: F) -> Self
    where
        F: Fn(u32, u32) -> Rgba + Sync,
    {
        let mut pixels = vec![Rgba::ZERO; (width * height) as usize];
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        let rows_per = (height as usize).div_ceil(threads).max(1);
        std::thread::scope(|s| {
            for (chunk_index, chunk) in pixels.chunks_mut(rows_per * width as usize).enumerate() {
                let f = &f;
                s.spawn(move || {
                    let y0 = (chunk_index * rows_per) as u32;
                    for (i, px) in chunk.iter_mut().enumerate() {
                        let i = i as u32;
                        *px = f(i % width, y0 + i / width);
                    }
                });
            }
        });
        Self {
            width,
            height,
            pixels,
        }
    }

    /// An equirectangular map: `f` receives the unit direction of each pixel's
    /// centre (see [`equirect_direction`]).
    pub fn equirect<F>(width: u32, height: u32, f: F) -> Self
    where
        F: Fn(Vec3) -> Rgba + Sync,
    {
        Self::from_fn(width, height, |x, y| {
            f(equirect_direction(
                (x as f32 + 0.5) / width as f32,
                (y as f32 + 0.5) / height as f32,
            ))
        })
    }

    #[cfg(test)]
    pub fn get(&self, x: u32, y: u32) -> Rgba {
        self.pixels[(y * self.width + x) as usize]
    }

    /// Adds `c` to one pixel; coordinates outside the canvas are ignored so
    /// splats near the edge need no clipping at the call site.
    pub fn add(&mut self, x: i64, y: i64, c: Rgba) {
        if x >= 0 && y >= 0 && (x as u32) < self.width && (y as u32) < self.height {
            let i = (y as u32 * self.width + x as u32) as usize;
            self.pixels[i] += c;
        }
    }

    /// 8-bit RGB bytes, clamped, for JPEG output.
    pub fn to_rgb8(&self) -> Vec<u8> {
        self.pixels
            .iter()
            .flat_map(|p| [to_u8(p.x), to_u8(p.y), to_u8(p.z)])
            .collect()
    }

    /// 8-bit RGBA bytes, clamped, for PNG output with transparency.
    pub fn to_rgba8(&self) -> Vec<u8> {
        self.pixels
            .iter()
            .flat_map(|p| [to_u8(p.x), to_u8(p.y), to_u8(p.z), to_u8(p.w)])
            .collect()
    }
}

fn to_u8(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

/// The direction for texture coordinate (u, v) of an equirectangular map,
/// the same convention as cena's renderer uses for an equirectangular
/// skybox: v runs from the north pole (+Y, v = 0) to the south pole (v = 1);
/// u = 0.5 looks down −Z and u increases towards +X.
pub fn equirect_direction(u: f32, v: f32) -> Vec3 {
    let lon = (u - 0.5) * TAU;
    let lat = PI * (0.5 - v);
    Vec3::new(lat.cos() * lon.sin(), lat.sin(), -lat.cos() * lon.cos())
}

/// Longitude in radians (−π, π] of a direction, 0 towards −Z, in the
/// convention of [`equirect_direction`].
pub fn longitude(d: Vec3) -> f32 {
    d.x.atan2(-d.z)
}

/// The inverse of [`equirect_direction`] for a unit vector.
pub fn direction_to_equirect(d: Vec3) -> (f32, f32) {
    let lat = d.y.clamp(-1.0, 1.0).asin();
    ((longitude(d) / TAU + 0.5).rem_euclid(1.0), 0.5 - lat / PI)
}

/// A colour from 0–255 components, as palettes are easiest to write.
pub fn rgb(r: u8, g: u8, b: u8) -> Rgba {
    Rgba::new(r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0, 1.0)
}

/// Linear blend of two colours.
pub fn mix(a: Rgba, b: Rgba, t: f32) -> Rgba {
    a + (b - a) * t.clamp(0.0, 1.0)
}

/// Hermite step from 0 at `e0` to 1 at `e1`.
pub fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Samples a palette of evenly spaced stops at t ∈ [0, 1], blending
/// neighbours linearly; t outside the range repeats (bands wrap).
pub fn palette(stops: &[Rgba], t: f32) -> Rgba {
    let n = stops.len();
    let x = t.rem_euclid(1.0) * n as f32;
    let i = x.floor() as usize % n;
    mix(stops[i], stops[(i + 1) % n], x.fract())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equirect_round_trips_and_puts_north_at_the_top() {
        assert!(equirect_direction(0.3, 0.0).y > 0.999);
        assert!(equirect_direction(0.3, 1.0).y < -0.999);
        for (u, v) in [(0.1, 0.2), (0.75, 0.5), (0.5, 0.9)] {
            let (u2, v2) = direction_to_equirect(equirect_direction(u, v));
            assert!(
                (u - u2).abs() < 1e-4 && (v - v2).abs() < 1e-4,
                "{u},{v} -> {u2},{v2}"
            );
        }
    }

    #[test]
    fn parallel_fill_visits_every_pixel_with_its_coordinates() {
        let c = Canvas::from_fn(7, 5, |x, y| Rgba::new(x as f32, y as f32, 0.0, 1.0));
        for y in 0..5 {
            for x in 0..7 {
                assert_eq!(c.get(x, y).truncate(), Vec3::new(x as f32, y as f32, 0.0));
            }
        }
    }

    #[test]
    fn palette_wraps_and_hits_its_stops() {
        let p = [rgb(0, 0, 0), rgb(255, 255, 255)];
        assert_eq!(palette(&p, 0.0), p[0]);
        assert!((palette(&p, 0.25).x - 0.5).abs() < 1e-6);
        assert!((palette(&p, 0.75).x - 0.5).abs() < 1e-6);
    }
}

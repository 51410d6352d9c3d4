//! Cratered rocky bodies: a height field of splatted craters over rough
//! noise, shaded by a fixed low sun so relief reads on a smooth sphere, and
//! coloured by albedo noise, dark maria and polar caps.

use crate::canvas::{Canvas, Rgba, equirect_direction, longitude, mix, rgb, smoothstep};
use crate::noise::Noise;
use crate::rng::Rng;
use glam::Vec3;
use std::f32::consts::PI;

/// Everything that tells one rocky body from another.
#[derive(Debug, Clone)]
pub struct Rocky {
    pub seed: u32,
    /// Albedo from dark to bright; noise picks between them.
    pub dark: Rgba,
    pub bright: Rgba,
    pub craters: u32,
    /// Angular radii in degrees of the smallest and largest crater.
    pub crater_deg: (f32, f32),
    /// Fraction of the surface covered by dark smooth plains (lunar maria).
    pub maria: f32,
    /// Latitude in degrees above which polar ice covers the ground (Mars).
    pub polar_cap_deg: Option<f32>,
    /// Strength of the baked relief shading.
    pub relief: f32,
    /// Strength of the small-scale roughness.
    pub roughness: f32,
}

/// One crater on the unit sphere.
#[derive(Debug, Clone, Copy)]
struct Crater {
    centre: Vec3,
    /// Angular radius in radians.
    radius: f32,
    depth: f32,
}

/// How far out from its rim a crater's ejecta reach, in radii.
const EJECTA: f32 = 2.2;

impl Rocky {
    /// Renders the equirectangular map.
    pub fn render(&self, width: u32, height: u32) -> Canvas {
        let n = Noise::new(self.seed);
        let heights = self.height_field(n, width, height);
        let h_at = |x: i64, y: i64| {
            let y = y.clamp(0, height as i64 - 1) as u32;
            let x = x.rem_euclid(width as i64) as u32;
            heights[(y * width + x) as usize]
        };
        Canvas::from_fn(width, height, |x, y| {
            let d = equirect_direction(
                (x as f32 + 0.5) / width as f32,
                (y as f32 + 0.5) / height as f32,
            );
            let (xi, yi) = (x as i64, y as i64);
            // Slopes per radian; east-west spacing shrinks with cos(latitude).
            let step = PI / height as f32;
            let coslat = (1.0 - d.y * d.y).sqrt().max(0.05);
            let dx = (h_at(xi + 1, yi) - h_at(xi - 1, yi)) / (2.0 * step * coslat);
            let dy = (h_at(xi, yi + 1) - h_at(xi, yi - 1)) / (2.0 * step);
            // Light from the upper left (north-west) of the map.
            let shade = (1.0 + self.relief * (-0.7 * dx - 0.7 * dy)).clamp(0.3, 1.6);
            let mut c = self.albedo(n, d, h_at(xi, yi)) * shade;
            c.w = 1.0;
            c
        })
    }

    fn albedo(&self, n: Noise, d: Vec3, h: f32) -> Rgba {
        let a = 0.5 + 0.5 * n.derive(1).fbm3(d * 3.0, 6);
        let mut c = mix(self.dark, self.bright, a);
        if self.maria > 0.0 {
            let m = n.derive(2).fbm3(d * 1.4, 4);
            // fBm is roughly normal with σ ≈ 0.25, so this threshold leaves
            // about `maria` of the surface above it.
            let threshold = 0.5 * (0.5 - self.maria);
            let mare = smoothstep(threshold, threshold + 0.05, m);
            c = mix(c, self.dark * 0.7, mare);
        }
        // Crater floors slightly darker, rims and ejecta slightly brighter.
        c *= 1.0 + (h * 0.6).clamp(-0.2, 0.2);
        if let Some(cap) = self.polar_cap_deg {
            let lat = d.y.asin().to_degrees().abs();
            let edge = cap + 4.0 * n.derive(3).fbm3(d * 8.0, 3);
            c = mix(
                c,
                rgb(240, 236, 232),
                smoothstep(edge - 1.5, edge + 1.5, lat),
            );
        }
        c
    }

    fn craters(&self) -> Vec<Crater> {
        let mut rng = Rng::new(self.seed as u64 * 7919 + 13);
        let (rmin, rmax) = (
            self.crater_deg.0.to_radians(),
            self.crater_deg.1.to_radians(),
        );
        (0..self.craters)
            .map(|_| {
                // Cumulative count ∝ r⁻²: many small craters, few large ones.
                let r = (rmin / (1.0 - rng.unit()).max(1e-6).sqrt()).min(rmax);
                Crater {
                    centre: rng.on_sphere(),
                    radius: r,
                    depth: 0.35 * r * rng.range(0.6, 1.2),
                }
            })
            .collect()
    }

    fn height_field(&self, n: Noise, width: u32, height: u32) -> Vec<f32> {
        let mut h: Vec<f32> = Canvas::equirect(width, height, |d| {
            let v = n.derive(4).fbm3(d * 6.0, 6) * 0.01 * self.roughness;
            Rgba::splat(v)
        })
        .pixels
        .iter()
        .map(|p| p.x)
        .collect();
        for c in self.craters() {
            splat_crater(&mut h, width, height, c);
        }
        h
    }
}

/// The crater's height profile at `x` radii from its centre: a bowl, a
/// raised rim at x = 1, and ejecta that fade out by [`EJECTA`].
fn profile(x: f32) -> f32 {
    if x < 1.0 {
        (x * x - 1.0) + 0.25 * x.powi(6)
    } else {
        0.25 * ((EJECTA - x) / (EJECTA - 1.0)).max(0.0).powi(2)
    }
}

/// Adds one crater to the pixels inside its bounding box in latitude and
/// longitude (the whole row span near a pole).
fn splat_crater(h: &mut [f32], width: u32, height: u32, c: Crater) {
    let reach = c.radius * EJECTA;
    let lat0 = c.centre.y.clamp(-1.0, 1.0).asin();
    let lon0 = longitude(c.centre);
    let row = |lat: f32| ((0.5 - lat / PI) * height as f32).floor() as i64;
    let y_lo = row((lat0 + reach).min(PI / 2.0)).max(0);
    let y_hi = row((lat0 - reach).max(-PI / 2.0)).min(height as i64 - 1);
    for y in y_lo..=y_hi {
        let v = (y as f32 + 0.5) / height as f32;
        let lat = PI * (0.5 - v);
        let coslat = lat.cos();
        let half = if reach.sin() >= coslat {
            PI
        } else {
            (reach.sin() / coslat).asin()
        };
        let col = |lon: f32| ((lon / std::f32::consts::TAU + 0.5) * width as f32).floor() as i64;
        let (x_lo, x_hi) = if half >= PI {
            (0, width as i64 - 1)
        } else {
            (col(lon0 - half), col(lon0 + half))
        };
        for xi in x_lo..=x_hi {
            let x = xi.rem_euclid(width as i64) as u32;
            let d = equirect_direction((x as f32 + 0.5) / width as f32, v);
            let angle = d.dot(c.centre).clamp(-1.0, 1.0).acos();
            if angle < reach {
                h[(y as u32 * width + x) as usize] += c.depth * profile(angle / c.radius);
            }
        }
    }
}

/// Mercury: grey-brown, densely cratered.
pub fn mercury() -> Rocky {
    Rocky {
        seed: 101,
        dark: rgb(96, 88, 82),
        bright: rgb(176, 168, 158),
        craters: 1600,
        crater_deg: (0.8, 14.0),
        maria: 0.08,
        polar_cap_deg: None,
        relief: 1.4,
        roughness: 1.0,
    }
}

/// The Moon: bright highlands, dark maria, many craters.
pub fn moon() -> Rocky {
    Rocky {
        seed: 301,
        dark: rgb(90, 90, 92),
        bright: rgb(196, 194, 190),
        craters: 1400,
        crater_deg: (0.7, 12.0),
        maria: 0.22,
        polar_cap_deg: None,
        relief: 1.2,
        roughness: 1.0,
    }
}

/// Mars: rust with darker plains, fewer craters, white polar caps.
pub fn mars() -> Rocky {
    Rocky {
        seed: 401,
        dark: rgb(150, 74, 42),
        bright: rgb(226, 138, 84),
        craters: 500,
        crater_deg: (0.6, 9.0),
        maria: 0.18,
        polar_cap_deg: Some(74.0),
        relief: 1.0,
        roughness: 1.5,
    }
}

/// A dark, battered small moon or asteroid; `seed` keeps each one distinct.
pub fn small_body(seed: u32, dark: Rgba, bright: Rgba) -> Rocky {
    Rocky {
        seed,
        dark,
        bright,
        craters: 300,
        crater_deg: (2.0, 22.0),
        maria: 0.0,
        polar_cap_deg: None,
        relief: 1.6,
        roughness: 3.0,
    }
}

/// Callisto: dark ice, saturated with craters whose ejecta are bright.
pub fn callisto() -> Rocky {
    Rocky {
        seed: 904,
        dark: rgb(60, 54, 48),
        bright: rgb(150, 140, 124),
        craters: 1800,
        crater_deg: (0.8, 8.0),
        maria: 0.0,
        polar_cap_deg: None,
        relief: 1.2,
        roughness: 1.0,
    }
}

/// Ganymede: grey-brown with lighter grooved terrain and craters.
pub fn ganymede() -> Rocky {
    Rocky {
        seed: 903,
        dark: rgb(92, 84, 74),
        bright: rgb(186, 178, 166),
        craters: 700,
        crater_deg: (0.8, 7.0),
        maria: 0.3,
        polar_cap_deg: None,
        relief: 0.9,
        roughness: 1.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crater_profile_is_a_bowl_with_a_rim_that_fades_out() {
        assert!(profile(0.0) < -0.9);
        assert!(profile(1.0) > 0.2);
        assert!(profile(1.0) > profile(0.5));
        assert_eq!(profile(EJECTA), 0.0);
        assert_eq!(profile(EJECTA + 1.0), 0.0);
    }

    #[test]
    fn a_splatted_crater_is_lowest_at_its_centre() {
        let (w, h) = (128u32, 64u32);
        let mut field = vec![0.0; (w * h) as usize];
        let centre = equirect_direction(0.25 + 0.5 / w as f32, 0.5 + 0.5 / h as f32);
        splat_crater(
            &mut field,
            w,
            h,
            Crater {
                centre,
                radius: 0.2,
                depth: 1.0,
            },
        );
        let (imin, _) = field
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .expect("field is not empty");
        assert_eq!((imin as u32 % w, imin as u32 / w), (32, 32));
        let far = field[(32 * w + 96) as usize];
        assert_eq!(far, 0.0, "the far side is untouched");
    }

    #[test]
    fn a_crater_over_the_pole_wraps_every_longitude() {
        let (w, h) = (64u32, 32u32);
        let mut field = vec![0.0; (w * h) as usize];
        splat_crater(
            &mut field,
            w,
            h,
            Crater {
                centre: Vec3::Y,
                radius: 0.3,
                depth: 1.0,
            },
        );
        assert!(
            (0..w).all(|x| field[x as usize] < -0.5),
            "top row is not all in the bowl"
        );
    }

    #[test]
    fn mars_has_white_polar_caps() {
        let c = mars().render(128, 64);
        let top = c.get(40, 0);
        let middle = c.get(40, 32);
        assert!(
            top.z > 0.8 && top.z > middle.z + 0.3,
            "top {top} middle {middle}"
        );
    }
}

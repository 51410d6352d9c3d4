//! Banded gas giants: colour is a function of latitude, bent by swirling
//! noise and streaked along the bands, with optional oval storms.

use crate::canvas::{Canvas, Rgba, longitude, mix, palette, rgb, smoothstep};
use crate::noise::Noise;
use glam::Vec3;

/// An oval storm (Jupiter's Great Red Spot, Neptune's Great Dark Spot).
#[derive(Debug, Clone, Copy)]
pub struct Storm {
    pub lat_deg: f32,
    pub lon_deg: f32,
    /// Half-widths of the oval in degrees, east–west then north–south.
    pub size_deg: (f32, f32),
    pub colour: Rgba,
}

/// Everything that tells one giant from another.
#[derive(Debug, Clone)]
pub struct GasGiant {
    pub seed: u32,
    /// Band colours from pole to pole, repeated `bands` times.
    pub palette: Vec<Rgba>,
    /// How many times the palette repeats from pole to pole.
    pub bands: f32,
    /// How far the swirls push a band north or south (in band units).
    pub turbulence: f32,
    /// How strong the fine east–west streaks are.
    pub streaks: f32,
    /// Darkening towards the poles (0 = none).
    pub polar_haze: f32,
    pub storms: Vec<Storm>,
}

impl GasGiant {
    /// Renders the equirectangular map.
    pub fn render(&self, width: u32, height: u32) -> Canvas {
        let n = Noise::new(self.seed);
        Canvas::equirect(width, height, |d| self.colour_at(n, d))
    }

    fn colour_at(&self, n: Noise, d: Vec3) -> Rgba {
        let lat = d.y.asin();
        // Stretch the noise along the equator so features shear into bands.
        let swirl = n.warped3(d * Vec3::new(2.0, 6.0, 2.0), 1.2, 5);
        let t = (0.5 - lat / std::f32::consts::PI) * self.bands + swirl * self.turbulence;
        let mut c = palette(&self.palette, t);
        let streak = n.derive(7).fbm3(d * Vec3::new(3.0, 40.0, 3.0), 4);
        c *= 1.0 + streak * self.streaks;
        let haze = smoothstep(0.55, 1.0, d.y.abs()) * self.polar_haze;
        c = mix(c, c * 0.6, haze);
        for s in &self.storms {
            c = s.paint(n, d, c);
        }
        c.w = 1.0;
        c
    }
}

impl Storm {
    fn paint(&self, n: Noise, d: Vec3, under: Rgba) -> Rgba {
        let lat = d.y.asin().to_degrees();
        let lon = longitude(d).to_degrees();
        let mut dlon = lon - self.lon_deg;
        dlon = (dlon + 540.0).rem_euclid(360.0) - 180.0;
        let dlon = dlon * lat.to_radians().cos();
        let r = ((dlon / self.size_deg.0).powi(2)
            + ((lat - self.lat_deg) / self.size_deg.1).powi(2))
        .sqrt();
        if r > 1.6 {
            return under;
        }
        // A spiral texture inside the oval, and a pale collar round it.
        let inner = n.derive(31).fbm3(d * 18.0, 3) * 0.25;
        let core = 1.0 - smoothstep(0.6, 1.0, r + inner * 0.3);
        let collar = smoothstep(0.9, 1.1, r) * (1.0 - smoothstep(1.1, 1.6, r));
        let c = mix(under, self.colour * (1.0 + inner), core);
        mix(c, rgb(235, 225, 205), collar * 0.35)
    }
}

/// Jupiter: cream zones, brown belts, the Great Red Spot.
pub fn jupiter() -> GasGiant {
    GasGiant {
        seed: 501,
        palette: vec![
            rgb(206, 188, 160),
            rgb(236, 226, 204),
            rgb(176, 127, 90),
            rgb(224, 206, 172),
            rgb(150, 100, 70),
            rgb(240, 232, 214),
            rgb(196, 150, 110),
        ],
        bands: 2.3,
        turbulence: 0.12,
        streaks: 0.08,
        polar_haze: 0.5,
        storms: vec![Storm {
            lat_deg: -22.0,
            lon_deg: 60.0,
            size_deg: (13.0, 6.5),
            colour: rgb(196, 96, 62),
        }],
    }
}

/// Saturn: muted butterscotch bands of low contrast.
pub fn saturn() -> GasGiant {
    GasGiant {
        seed: 601,
        palette: vec![
            rgb(222, 196, 146),
            rgb(236, 216, 172),
            rgb(202, 170, 118),
            rgb(230, 206, 160),
            rgb(214, 184, 130),
        ],
        bands: 2.6,
        turbulence: 0.05,
        streaks: 0.05,
        polar_haze: 0.35,
        storms: Vec::new(),
    }
}

/// Uranus: a nearly featureless pale cyan, faint bands only.
pub fn uranus() -> GasGiant {
    GasGiant {
        seed: 701,
        palette: vec![rgb(172, 222, 228), rgb(184, 230, 234), rgb(164, 214, 222)],
        bands: 2.0,
        turbulence: 0.04,
        streaks: 0.02,
        polar_haze: -0.2,
        storms: Vec::new(),
    }
}

/// Neptune: deep blue with darker belts, white cirrus and the Great Dark Spot.
pub fn neptune() -> GasGiant {
    GasGiant {
        seed: 801,
        palette: vec![
            rgb(70, 110, 210),
            rgb(58, 92, 190),
            rgb(88, 130, 222),
            rgb(50, 80, 170),
        ],
        bands: 2.0,
        turbulence: 0.1,
        streaks: 0.12,
        polar_haze: 0.3,
        storms: vec![
            Storm {
                lat_deg: -20.0,
                lon_deg: -40.0,
                size_deg: (10.0, 5.0),
                colour: rgb(30, 44, 120),
            },
            Storm {
                lat_deg: -32.0,
                lon_deg: -30.0,
                size_deg: (5.0, 1.5),
                colour: rgb(225, 235, 250),
            },
        ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_vary_more_north_to_south_than_east_to_west() {
        let c = jupiter().render(128, 64);
        let lum = |x: u32, y: u32| c.get(x, y).truncate().dot(Vec3::ONE);
        let (mut along, mut across) = (0.0, 0.0);
        for y in 8..56 {
            for x in 0..127 {
                along += (lum(x + 1, y) - lum(x, y)).abs();
                across += (lum(x, y + 1) - lum(x, y)).abs();
            }
        }
        assert!(across > 1.5 * along, "across {across} along {along}");
    }

    #[test]
    fn the_great_red_spot_is_redder_than_its_latitude() {
        let c = jupiter().render(256, 128);
        // lat -22 -> v = 0.5 + 22/180; lon 60 -> u = 0.5 + 60/360.
        let (x, y) = (
            (256.0 * (0.5 + 60.0 / 360.0)) as u32,
            (128.0 * (0.5 + 22.0 / 180.0)) as u32,
        );
        let redness = |p: Rgba| p.x - p.z;
        let spot = c.get(x, y);
        let row = (0..256).map(|i| redness(c.get(i, y))).sum::<f32>() / 256.0;
        assert!(
            redness(spot) > row + 0.15,
            "spot {spot}, row mean redness {row}"
        );
    }
}

//! Bodies whose look comes from their surface chemistry or atmosphere rather
//! than craters: the Earth, Venus, Titan, Io and Europa.

use crate::canvas::{Canvas, Rgba, mix, palette, rgb, smoothstep};
use crate::noise::Noise;
use glam::Vec3;

/// The Earth: oceans shading with depth, continents coloured by latitude and
/// moisture, ice caps, and a cloud deck baked on top.
pub fn earth(width: u32, height: u32) -> Canvas {
    let n = Noise::new(303);
    Canvas::equirect(width, height, |d| {
        let lat_signed = d.y.asin().to_degrees();
        let lat = lat_signed.abs();
        // The offset sets sea level: about 30 % of the surface is land.
        let elevation = n.warped3(d * 1.3, 0.7, 7) - 0.09;
        let mut c = if elevation < 0.0 {
            let shelf = smoothstep(-0.05, 0.0, elevation);
            let deep = mix(
                rgb(12, 34, 88),
                rgb(30, 80, 140),
                smoothstep(-0.4, -0.05, elevation),
            );
            mix(deep, rgb(60, 130, 170), shelf * 0.6)
        } else {
            land(n, d, lat, elevation)
        };
        // Sea ice in the north, the ice sheet further out in the south.
        let cap = if lat_signed > 0.0 { 76.0 } else { 70.0 };
        let ice_edge = cap + 4.0 * n.derive(5).fbm3(d * 5.0, 3);
        c = mix(
            c,
            rgb(238, 242, 246),
            smoothstep(ice_edge - 1.5, ice_edge + 1.5, lat),
        );
        let cloud = clouds(n.derive(40), d, lat);
        c = mix(c, rgb(250, 250, 252), cloud);
        c.w = 1.0;
        c
    })
}

fn land(n: Noise, d: Vec3, lat: f32, elevation: f32) -> Rgba {
    // Dry belts near the tropics (±25°), wet near the equator and mid-latitudes.
    let moisture = 0.6 - 0.4 * (-((lat - 24.0) / 9.0).powi(2)).exp()
        + 0.45 * n.derive(6).fbm3(d * 3.0, 5)
        - 0.6 * smoothstep(0.0, 0.5, elevation) * 0.3;
    let green = mix(
        rgb(70, 110, 46),
        rgb(30, 70, 32),
        smoothstep(0.45, 0.85, moisture),
    );
    let dry = mix(
        rgb(206, 180, 126),
        rgb(160, 130, 86),
        n.derive(7).fbm3(d * 9.0, 3) + 0.5,
    );
    let mut c = mix(dry, green, smoothstep(0.2, 0.55, moisture));
    c = mix(c, rgb(112, 114, 96), smoothstep(52.0, 66.0, lat));
    let mountains = n.derive(8).ridged3(d * 5.0, 5) * smoothstep(0.02, 0.3, elevation);
    c = mix(c, rgb(118, 102, 84), smoothstep(0.45, 0.8, mountains));
    mix(
        c,
        rgb(236, 236, 240),
        smoothstep(0.86, 0.95, mountains + lat / 400.0),
    )
}

/// Cloud cover in [0, 1]: swirling fractal noise, denser in the equatorial
/// convergence zone and the mid-latitude storm tracks, thin over the dry belts.
fn clouds(n: Noise, d: Vec3, lat: f32) -> f32 {
    let zonal = 0.2 * (-(lat / 7.0).powi(2)).exp() + 0.2 * (-((lat - 55.0) / 12.0).powi(2)).exp()
        - 0.25 * (-((lat - 24.0) / 9.0).powi(2)).exp();
    let swirl = n.warped3(d * Vec3::new(3.0, 4.5, 3.0), 1.0, 7);
    smoothstep(0.12, 0.5, swirl + zonal) * 0.9
}

/// Venus: an unbroken deck of pale yellow sulphuric cloud with faint
/// chevron-like streaks.
pub fn venus(width: u32, height: u32) -> Canvas {
    let n = Noise::new(201);
    let stops = [
        rgb(226, 200, 150),
        rgb(240, 222, 180),
        rgb(210, 178, 124),
        rgb(232, 210, 166),
    ];
    Canvas::equirect(width, height, |d| {
        let swirl = n.warped3(d * Vec3::new(2.0, 5.0, 2.0), 1.8, 6);
        let chevron = d.y.abs() * 1.5 + swirl * 0.5;
        let mut c = palette(&stops, chevron);
        c.w = 1.0;
        c
    })
}

/// Titan: a featureless orange haze, slightly darker at one pole.
pub fn titan(width: u32, height: u32) -> Canvas {
    let n = Noise::new(905);
    Canvas::equirect(width, height, |d| {
        let c = mix(
            rgb(214, 150, 70),
            rgb(190, 124, 52),
            0.5 + 0.4 * n.fbm3(d * 2.0, 4),
        );
        let mut c = mix(c, rgb(150, 100, 50), smoothstep(0.7, 1.0, d.y));
        c.w = 1.0;
        c
    })
}

/// Io: sulphur yellows and oranges with dark volcanic spots.
pub fn io(width: u32, height: u32) -> Canvas {
    let n = Noise::new(901);
    let stops = [
        rgb(230, 214, 120),
        rgb(214, 170, 80),
        rgb(240, 232, 170),
        rgb(200, 140, 70),
    ];
    Canvas::equirect(width, height, |d| {
        let mut c = palette(&stops, 0.5 + 0.6 * n.warped3(d * 3.0, 1.0, 5));
        let (f1, _) = n.derive(9).cellular3(d * 7.0);
        c = mix(c, rgb(50, 30, 20), 1.0 - smoothstep(0.08, 0.16, f1));
        c = mix(c, rgb(170, 90, 50), (1.0 - smoothstep(0.16, 0.3, f1)) * 0.5);
        c.w = 1.0;
        c
    })
}

/// Europa: bright water ice crossed by reddish-brown lineae.
pub fn europa(width: u32, height: u32) -> Canvas {
    let n = Noise::new(902);
    Canvas::equirect(width, height, |d| {
        let base = mix(
            rgb(222, 214, 196),
            rgb(196, 176, 150),
            0.5 + 0.5 * n.fbm3(d * 3.0, 4),
        );
        let lines = n.derive(2).ridged3(d * 4.0, 4);
        let mut c = mix(base, rgb(150, 92, 60), smoothstep(0.82, 0.95, lines));
        c.w = 1.0;
        c
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn earth_has_blue_oceans_land_and_white_clouds() {
        let c = earth(128, 64);
        let (mut ocean, mut cloud, mut land) = (0, 0, 0);
        for p in &c.pixels {
            if p.z > p.x + 0.15 && p.z > p.y {
                ocean += 1;
            } else if p.x > 0.85 && p.y > 0.85 && p.z > 0.85 {
                cloud += 1;
            } else if p.y >= p.z {
                land += 1;
            }
        }
        let total = c.pixels.len();
        assert!(ocean * 5 > total, "ocean {ocean} of {total}");
        assert!(cloud * 20 > total, "cloud {cloud} of {total}");
        assert!(land * 20 > total, "land {land} of {total}");
    }
}

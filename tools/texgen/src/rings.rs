//! Saturn's rings as a radial profile, and the comet's tileable icy crust.

use crate::canvas::{Canvas, Rgba, mix, rgb, smoothstep};
use crate::noise::Noise;
use glam::Vec2;

/// One ring region between two radii (0 = inner edge of the texture,
/// 1 = outer edge), with its optical density and tint.
struct Band {
    from: f32,
    to: f32,
    density: f32,
    colour: Rgba,
}

/// The main rings from the inner C ring out to the F ring. Radii follow
/// Saturn's (C ring 74,500 km to F ring 140,200 km) mapped onto 0–1.
fn bands() -> [Band; 7] {
    let r = |km: f32| (km - 74_500.0) / (140_500.0 - 74_500.0);
    [
        Band {
            from: r(74_500.0),
            to: r(92_000.0),
            density: 0.25,
            colour: rgb(150, 136, 120),
        },
        Band {
            from: r(92_000.0),
            to: r(117_580.0),
            density: 0.95,
            colour: rgb(226, 206, 170),
        },
        // The Cassini division: nearly empty.
        Band {
            from: r(117_580.0),
            to: r(122_170.0),
            density: 0.08,
            colour: rgb(120, 110, 100),
        },
        Band {
            from: r(122_170.0),
            to: r(133_400.0),
            density: 0.7,
            colour: rgb(200, 186, 160),
        },
        // The Encke gap.
        Band {
            from: r(133_400.0),
            to: r(133_700.0),
            density: 0.0,
            colour: rgb(0, 0, 0),
        },
        Band {
            from: r(133_700.0),
            to: r(136_770.0),
            density: 0.6,
            colour: rgb(196, 182, 156),
        },
        Band {
            from: r(140_000.0),
            to: r(140_400.0),
            density: 0.5,
            colour: rgb(210, 200, 180),
        },
    ]
}

/// Density and colour at radius t ∈ [0, 1], with fine ringlets from noise.
fn ring_at(n: Noise, t: f32) -> (f32, Rgba) {
    let Some(b) = bands().into_iter().find(|b| t >= b.from && t < b.to) else {
        return (0.0, Rgba::ZERO);
    };
    let ringlets = 0.75 + 0.25 * n.periodic_fbm2(Vec2::new(t * 64.0, 0.5), 64, 4) * 2.0;
    let density = (b.density * ringlets).clamp(0.0, 1.0);
    (density, b.colour * (0.85 + 0.3 * ringlets.min(1.2) - 0.15))
}

/// The ring texture: radius runs along `u` (x, inner edge at the left),
/// nothing changes along `v`. With `alpha`, transparency carries density;
/// without, the colour is premultiplied onto black for renderers that draw
/// the rings opaque.
pub fn saturn_rings(width: u32, height: u32, alpha: bool) -> Canvas {
    let n = Noise::new(602);
    Canvas::from_fn(width, height, |x, _| {
        let t = (x as f32 + 0.5) / width as f32;
        let (density, colour) = ring_at(n, t);
        if alpha {
            Rgba::new(colour.x, colour.y, colour.z, density)
        } else {
            let mut c = colour * density;
            c.w = 1.0;
            c
        }
    })
}

/// The comet's nucleus: dark dusty crust with bright icy patches. It tiles
/// in both directions because the teapot's patches each map the whole image.
pub fn comet(size: u32) -> Canvas {
    let n = Noise::new(1001);
    Canvas::from_fn(size, size, |x, y| {
        let p = Vec2::new(x as f32, y as f32) / size as f32 * 4.0;
        let crust = 0.5 + 0.5 * n.periodic_fbm2(p, 4, 6);
        let ice = smoothstep(
            0.55,
            0.7,
            0.5 + 0.5 * n.derive(2).periodic_fbm2(p * 0.5, 2, 5),
        );
        let c = mix(rgb(60, 58, 56), rgb(120, 114, 106), crust);
        let mut c = mix(c, rgb(200, 220, 240), ice);
        c.w = 1.0;
        c
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cassini_division_is_darker_than_the_b_ring() {
        let c = saturn_rings(1024, 4, true);
        let at = |km: f32| {
            let t = (km - 74_500.0) / (140_500.0 - 74_500.0);
            c.get((t * 1024.0) as u32, 0).w
        };
        assert!(
            at(119_000.0) + 0.4 < at(105_000.0),
            "{} vs {}",
            at(119_000.0),
            at(105_000.0)
        );
    }

    #[test]
    fn rings_do_not_change_along_v() {
        let c = saturn_rings(256, 8, false);
        for x in 0..256 {
            assert_eq!(c.get(x, 0), c.get(x, 7));
        }
    }

    #[test]
    fn the_comet_texture_tiles() {
        let c = comet(64);
        let edge: f32 = (0..64)
            .map(|i| (c.get(63, i) - c.get(0, i)).truncate().abs().max_element())
            .fold(0.0, f32::max);
        let inner: f32 = (0..64)
            .map(|i| (c.get(31, i) - c.get(32, i)).truncate().abs().max_element())
            .fold(0.0, f32::max);
        assert!(edge < inner + 0.1, "seam {edge} vs inner step {inner}");
    }
}

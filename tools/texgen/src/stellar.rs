//! The Sun's surface and the star field behind everything: one catalogue of
//! seeded stars and a Milky Way glow, drawn both as an equirectangular map
//! (the course dialect's `<skybox file>`) and as six cube faces (the 2021
//! dialect's six-image `<skybox>`), so the two dialects show the same sky.

use crate::canvas::{Canvas, Rgba, direction_to_equirect, mix, palette, rgb, smoothstep};
use crate::noise::Noise;
use crate::rng::Rng;
use glam::Vec3;

/// The Sun: bright granulation over slow large-scale mottling, a few spots.
pub fn sun(width: u32, height: u32) -> Canvas {
    let n = Noise::new(1);
    let stops = [rgb(240, 110, 10), rgb(255, 180, 50), rgb(255, 236, 150)];
    Canvas::equirect(width, height, |d| {
        let (f1, f2) = n.cellular3(d * 28.0);
        let granule = smoothstep(0.0, 0.3, f2 - f1);
        let large = 0.5 + 0.8 * n.derive(1).warped3(d * 2.5, 1.2, 6);
        let mut c = palette(&stops[..2], 0.0);
        c = mix(c, stops[1], smoothstep(0.1, 0.6, large));
        c = mix(
            c,
            stops[2],
            smoothstep(0.55, 1.0, large) * 0.8 + granule * 0.15,
        );
        // Sunspots keep to the belts either side of the equator.
        let spots = n.derive(2).fbm3(d * 5.0, 4);
        let belt = (-((d.y.abs() - 0.3) / 0.15).powi(2)).exp();
        let umbra = smoothstep(0.36, 0.42, spots * belt);
        c = mix(c, rgb(200, 90, 20), smoothstep(0.3, 0.36, spots * belt));
        c = mix(c, rgb(90, 30, 5), umbra);
        c.w = 1.0;
        c
    })
}

/// One star of the catalogue.
#[derive(Debug, Clone, Copy)]
pub struct Star {
    pub dir: Vec3,
    pub brightness: f32,
    pub colour: Rgba,
}

/// The galactic plane's normal: the Milky Way is the great circle around it.
const GALACTIC_POLE: Vec3 = Vec3::new(0.35, 0.87, 0.35);

/// The seeded star catalogue: a uniform background plus stars crowded
/// towards the galactic plane.
pub fn catalogue() -> Vec<Star> {
    let mut rng = Rng::new(2024);
    let pole = GALACTIC_POLE.normalize();
    let temps = [
        rgb(170, 190, 255),
        rgb(220, 228, 255),
        rgb(255, 255, 255),
        rgb(255, 240, 210),
        rgb(255, 210, 160),
        rgb(255, 180, 130),
    ];
    let mut stars = Vec::with_capacity(9000);
    for i in 0..9000 {
        let mut dir = rng.on_sphere();
        if i % 3 == 0 {
            // Squash towards the plane: remove most of the polar component.
            dir = (dir - pole * dir.dot(pole) * 0.85).normalize();
        }
        let brightness = (0.05 * (1.0 - rng.unit()).max(1e-4).powf(-0.8)).min(1.6);
        let colour = palette(&temps, rng.unit() * 0.999);
        stars.push(Star {
            dir,
            brightness,
            colour,
        });
    }
    stars
}

/// The diffuse Milky Way: a band along the galactic plane, mottled and
/// crossed by darker dust lanes.
fn glow(n: Noise, d: Vec3) -> Rgba {
    let h = d.dot(GALACTIC_POLE.normalize());
    let band = (-(h / 0.16).powi(2)).exp();
    let mottle = 0.5 + 0.5 * n.fbm3(d * 5.0, 6);
    let dust = smoothstep(0.1, 0.5, n.derive(3).ridged3(d * 4.0, 4)) * (-(h / 0.05).powi(2)).exp();
    let v = band * mottle * (1.0 - 0.7 * dust) * 0.1;
    let c = mix(rgb(150, 160, 200), rgb(230, 210, 190), mottle);
    let mut c = c * v + Rgba::new(0.004, 0.004, 0.008, 0.0);
    c.w = 1.0;
    c
}

/// Adds a star as a small Gaussian at pixel (px, py); `xscale` widens it
/// east–west where an equirectangular map stretches the sky.
fn splat(c: &mut Canvas, px: f32, py: f32, xscale: f32, s: &Star) {
    let sigma = 0.4 + 0.25 * s.brightness.sqrt();
    let ry = (3.0 * sigma).ceil() as i64;
    let rx = ((3.0 * sigma * xscale).ceil() as i64).min(c.width as i64 / 2);
    let (cx, cy) = (px.floor() as i64, py.floor() as i64);
    for y in cy - ry..=cy + ry {
        for x in cx - rx..=cx + rx {
            let dx = (x as f32 + 0.5 - px) / xscale;
            let dy = y as f32 + 0.5 - py;
            let w = (-(dx * dx + dy * dy) / (2.0 * sigma * sigma)).exp();
            let xw = x.rem_euclid(c.width as i64);
            let mut add = s.colour * (w * s.brightness);
            add.w = 0.0;
            c.add(xw, y, add);
        }
    }
}

/// The sky as one equirectangular image.
pub fn star_field_equirect(width: u32, height: u32) -> Canvas {
    let n = Noise::new(77);
    let mut c = Canvas::equirect(width, height, |d| glow(n, d));
    for s in catalogue() {
        let (u, v) = direction_to_equirect(s.dir);
        let coslat = (1.0 - s.dir.y * s.dir.y).sqrt().max(0.02);
        splat(
            &mut c,
            u * width as f32,
            v * height as f32,
            1.0 / coslat,
            &s,
        );
    }
    c
}

/// The six faces of the 2021 skybox, named as that dialect names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Face {
    Top,
    Bottom,
    Left,
    Right,
    Front,
    Back,
}

impl Face {
    #[cfg(test)]
    pub const ALL: [Face; 6] = [
        Face::Top,
        Face::Bottom,
        Face::Left,
        Face::Right,
        Face::Front,
        Face::Back,
    ];

    /// (outward normal, right, up) of the face as cena's `box` primitive
    /// builds it, seen from outside with the image's top towards `up`. The
    /// skybox shows each image on that face, so painting each texel with the
    /// sky in the direction of its point on the box makes the faces meet
    /// without seams, and makes the six-face sky match the equirectangular one.
    pub fn basis(self) -> (Vec3, Vec3, Vec3) {
        match self {
            Face::Top => (Vec3::Y, Vec3::X, Vec3::NEG_Z),
            Face::Bottom => (Vec3::NEG_Y, Vec3::X, Vec3::Z),
            Face::Left => (Vec3::NEG_X, Vec3::Z, Vec3::Y),
            Face::Right => (Vec3::X, Vec3::NEG_Z, Vec3::Y),
            Face::Front => (Vec3::Z, Vec3::X, Vec3::Y),
            Face::Back => (Vec3::NEG_Z, Vec3::NEG_X, Vec3::Y),
        }
    }

    /// The direction through image point (u, v), v downwards.
    pub fn direction(self, u: f32, v: f32) -> Vec3 {
        let (f, r, up) = self.basis();
        (f + r * (2.0 * u - 1.0) + up * (1.0 - 2.0 * v)).normalize()
    }
}

/// One face of the sky as a cube-map image.
pub fn star_field_face(face: Face, size: u32) -> Canvas {
    star_field_face_sized(face, size, size)
}

/// One face of the sky as a `width`×`height` image stretched over the
/// square face, as the 2021 project's skyboxes were (4096×256 each): the
/// benchmark's large textures. Stars keep their size in texels across.
pub fn star_field_face_sized(face: Face, width: u32, height: u32) -> Canvas {
    let n = Noise::new(77);
    let mut c = Canvas::from_fn(width, height, |x, y| {
        glow(
            n,
            face.direction(
                (x as f32 + 0.5) / width as f32,
                (y as f32 + 0.5) / height as f32,
            ),
        )
    });
    let size = width;
    let yscale = height as f32 / width as f32;
    let (f, r, up) = face.basis();
    // Cube faces hold 90° in `size` pixels, an equirect map 360° in 4×size:
    // the same stars then look the same size in both.
    for s in catalogue() {
        let depth = s.dir.dot(f);
        if depth <= 0.0 {
            continue;
        }
        let (a, b) = (s.dir.dot(r) / depth, s.dir.dot(up) / depth);
        if a.abs() > 1.1 || b.abs() > 1.1 {
            continue;
        }
        let px = (a + 1.0) * 0.5 * size as f32;
        let py = (1.0 - b) * 0.5 * size as f32 * yscale;
        splat(&mut c, px, py, 1.0, &s);
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_meet_edge_to_edge() {
        // Seen from outside: the front's right edge is the right face's left
        // edge, the front's top edge is the top face's bottom edge, and so on.
        let pairs = [
            (
                Face::Front.direction(1.0, 0.5),
                Face::Right.direction(0.0, 0.5),
            ),
            (
                Face::Front.direction(0.5, 0.0),
                Face::Top.direction(0.5, 1.0),
            ),
            (
                Face::Front.direction(0.5, 1.0),
                Face::Bottom.direction(0.5, 0.0),
            ),
            (
                Face::Right.direction(1.0, 0.5),
                Face::Back.direction(0.0, 0.5),
            ),
            (
                Face::Back.direction(1.0, 0.5),
                Face::Left.direction(0.0, 0.5),
            ),
            (
                Face::Left.direction(1.0, 0.5),
                Face::Front.direction(0.0, 0.5),
            ),
        ];
        for (a, b) in pairs {
            assert!(a.distance(b) < 1e-5, "{a} {b}");
        }
    }

    #[test]
    fn every_star_lands_on_exactly_one_face() {
        for s in catalogue().iter().take(200) {
            let hits = Face::ALL
                .iter()
                .filter(|f| {
                    let (fw, r, up) = f.basis();
                    let depth = s.dir.dot(fw);
                    depth > 0.0
                        && (s.dir.dot(r) / depth).abs() < 1.0
                        && (s.dir.dot(up) / depth).abs() < 1.0
                })
                .count();
            assert_eq!(hits, 1, "star {:?}", s.dir);
        }
    }

    #[test]
    fn the_sky_is_mostly_dark_with_bright_stars() {
        let c = star_field_face(Face::Front, 512);
        let lum: Vec<f32> = c
            .pixels
            .iter()
            .map(|p| p.truncate().max_element())
            .collect();
        let dark = lum.iter().filter(|&&l| l < 0.15).count();
        let bright = lum.iter().filter(|&&l| l > 0.5).count();
        assert!(
            dark * 10 > lum.len() * 8,
            "only {dark} of {} dark",
            lum.len()
        );
        assert!(bright > 5, "only {bright} bright pixels");
    }
}

//! Seeded gradient noise (Perlin's improved scheme, our own hashing), fractal
//! sums of it, and cellular noise. Planet maps sample noise in 3D on the unit
//! sphere, so equirectangular textures have no seam at the date line and no
//! pinching at the poles.

use glam::{Vec2, Vec3};

/// A noise field fixed by its seed: the same seed gives the same field.
#[derive(Debug, Clone, Copy)]
pub struct Noise {
    seed: u32,
}

/// The twelve cube-edge directions: gradients with no axis bias.
const GRAD3: [Vec3; 12] = [
    Vec3::new(1.0, 1.0, 0.0),
    Vec3::new(-1.0, 1.0, 0.0),
    Vec3::new(1.0, -1.0, 0.0),
    Vec3::new(-1.0, -1.0, 0.0),
    Vec3::new(1.0, 0.0, 1.0),
    Vec3::new(-1.0, 0.0, 1.0),
    Vec3::new(1.0, 0.0, -1.0),
    Vec3::new(-1.0, 0.0, -1.0),
    Vec3::new(0.0, 1.0, 1.0),
    Vec3::new(0.0, -1.0, 1.0),
    Vec3::new(0.0, 1.0, -1.0),
    Vec3::new(0.0, -1.0, -1.0),
];

fn fade(t: f32) -> f32 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

impl Noise {
    pub const fn new(seed: u32) -> Self {
        Self { seed }
    }

    /// A field independent of this one, for a second layer (clouds over land).
    pub const fn derive(self, salt: u32) -> Self {
        Self {
            seed: self
                .seed
                .wrapping_mul(0x2C1B_3C6D)
                .wrapping_add(salt ^ 0x297A_2D39),
        }
    }

    /// A well-mixed 32-bit hash of a lattice point.
    fn hash(self, x: i32, y: i32, z: i32) -> u32 {
        let mut h = self.seed ^ 0x811C_9DC5;
        for v in [x, y, z] {
            h ^= v as u32;
            h = h.wrapping_mul(0x0100_0193);
            h ^= h >> 15;
            h = h.wrapping_mul(0x2C1B_3C6D);
            h ^= h >> 12;
        }
        h ^= h >> 16;
        h
    }

    fn grad(self, i: [i32; 3], d: Vec3) -> f32 {
        GRAD3[(self.hash(i[0], i[1], i[2]) % 12) as usize].dot(d)
    }

    /// Gradient noise in about [-1, 1], zero at every lattice point.
    pub fn gradient3(self, p: Vec3) -> f32 {
        let f = p.floor();
        let (x, y, z) = (f.x as i32, f.y as i32, f.z as i32);
        let d = p - f;
        let (u, v, w) = (fade(d.x), fade(d.y), fade(d.z));
        let c = |dx: i32, dy: i32, dz: i32| {
            self.grad(
                [x + dx, y + dy, z + dz],
                d - Vec3::new(dx as f32, dy as f32, dz as f32),
            )
        };
        let x00 = lerp(c(0, 0, 0), c(1, 0, 0), u);
        let x10 = lerp(c(0, 1, 0), c(1, 1, 0), u);
        let x01 = lerp(c(0, 0, 1), c(1, 0, 1), u);
        let x11 = lerp(c(0, 1, 1), c(1, 1, 1), u);
        lerp(lerp(x00, x10, v), lerp(x01, x11, v), w)
    }

    /// Fractal sum of `octaves` layers, each twice the frequency and half the
    /// weight of the last, normalised back to about [-1, 1].
    pub fn fbm3(self, p: Vec3, octaves: u32) -> f32 {
        let (mut sum, mut amp, mut norm, mut q) = (0.0, 1.0, 0.0, p);
        for o in 0..octaves {
            sum += amp * self.derive(o).gradient3(q);
            norm += amp;
            amp *= 0.5;
            q *= 2.0;
        }
        sum / norm
    }

    /// Ridged fractal noise in [0, 1]: sharp crests, for mountain chains and
    /// the filaments of cloud belts.
    pub fn ridged3(self, p: Vec3, octaves: u32) -> f32 {
        let (mut sum, mut amp, mut norm, mut q) = (0.0, 1.0, 0.0, p);
        for o in 0..octaves {
            let r = 1.0 - self.derive(o + 100).gradient3(q).abs();
            sum += amp * r * r;
            norm += amp;
            amp *= 0.5;
            q *= 2.0;
        }
        sum / norm
    }

    /// Noise whose input is first pushed around by another noise: swirls,
    /// as in storm bands and cloud decks.
    pub fn warped3(self, p: Vec3, strength: f32, octaves: u32) -> f32 {
        let w = Vec3::new(
            self.derive(11).fbm3(p, 3),
            self.derive(12).fbm3(p + Vec3::splat(5.2), 3),
            self.derive(13).fbm3(p + Vec3::splat(9.7), 3),
        );
        self.fbm3(p + w * strength, octaves)
    }

    /// Distances to the nearest and second nearest of one random point per
    /// lattice cell (Worley noise). `f2 - f1` outlines cells: solar granules.
    pub fn cellular3(self, p: Vec3) -> (f32, f32) {
        let f = p.floor();
        let (mut f1, mut f2) = (f32::MAX, f32::MAX);
        for dz in -1..=1 {
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let c = [f.x as i32 + dx, f.y as i32 + dy, f.z as i32 + dz];
                    let h = self.hash(c[0], c[1], c[2]);
                    let jitter = Vec3::new(
                        (h & 0x3FF) as f32 / 1024.0,
                        ((h >> 10) & 0x3FF) as f32 / 1024.0,
                        ((h >> 20) & 0x3FF) as f32 / 1024.0,
                    );
                    let point = Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32) + jitter;
                    let d = point.distance(p);
                    if d < f1 {
                        f2 = f1;
                        f1 = d;
                    } else if d < f2 {
                        f2 = d;
                    }
                }
            }
        }
        (f1, f2)
    }

    /// 2D gradient noise that repeats every `period` lattice cells in both
    /// axes, for textures that must tile (the comet's patches, ring bands).
    pub fn periodic2(self, p: Vec2, period: i32) -> f32 {
        let f = p.floor();
        let (x, y) = (f.x as i32, f.y as i32);
        let d = p - f;
        let (u, v) = (fade(d.x), fade(d.y));
        let c = |dx: i32, dy: i32| {
            let i = [(x + dx).rem_euclid(period), (y + dy).rem_euclid(period), 0];
            self.grad(i, Vec3::new(d.x - dx as f32, d.y - dy as f32, 0.0))
        };
        lerp(lerp(c(0, 0), c(1, 0), u), lerp(c(0, 1), c(1, 1), u), v)
    }

    /// Fractal sum of [`Noise::periodic2`]; still tiles with `period` cells
    /// at the base octave because each octave doubles both frequency and period.
    pub fn periodic_fbm2(self, p: Vec2, period: i32, octaves: u32) -> f32 {
        let (mut sum, mut amp, mut norm) = (0.0, 1.0, 0.0);
        for o in 0..octaves {
            let k = 1 << o;
            sum += amp * self.derive(o).periodic2(p * k as f32, period * k);
            norm += amp;
            amp *= 0.5;
        }
        sum / norm
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gradient_noise_is_zero_on_the_lattice_and_bounded_elsewhere() {
        let n = Noise::new(42);
        assert_eq!(n.gradient3(Vec3::new(3.0, -2.0, 7.0)), 0.0);
        let mut lo = f32::MAX;
        let mut hi = f32::MIN;
        for i in 0..20_000 {
            let t = i as f32 * 0.0137;
            let v = n.gradient3(Vec3::new(t, t * 0.7 + 1.3, -t * 0.31));
            lo = lo.min(v);
            hi = hi.max(v);
        }
        assert!(lo >= -1.5 && hi <= 1.5, "range {lo}..{hi}");
        assert!(hi - lo > 0.8, "noise is nearly flat: {lo}..{hi}");
    }

    #[test]
    fn noise_is_continuous() {
        let n = Noise::new(9);
        let p = Vec3::new(0.31, 1.77, -2.4);
        let e = Vec3::splat(1e-4);
        assert!((n.fbm3(p, 5) - n.fbm3(p + e, 5)).abs() < 1e-2);
    }

    #[test]
    fn seeds_give_different_fields() {
        let p = Vec3::new(0.5, 0.25, 0.75);
        assert_ne!(Noise::new(1).gradient3(p), Noise::new(2).gradient3(p));
    }

    #[test]
    fn periodic_noise_repeats_with_its_period() {
        let n = Noise::new(5);
        for i in 0..50 {
            let p = Vec2::new(i as f32 * 0.173, i as f32 * 0.29);
            let a = n.periodic_fbm2(p, 4, 4);
            let b = n.periodic_fbm2(p + Vec2::new(4.0, -8.0), 4, 4);
            assert!((a - b).abs() < 1e-4, "{a} vs {b} at {p}");
        }
    }

    #[test]
    fn cellular_distances_are_ordered() {
        let n = Noise::new(3);
        for i in 0..100 {
            let (f1, f2) = n.cellular3(Vec3::new(i as f32 * 0.37, 0.5, i as f32 * 0.11));
            assert!(f1 <= f2 && (0.0..1.8).contains(&f1), "{f1} {f2}");
        }
    }
}

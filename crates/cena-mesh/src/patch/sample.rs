//! Sampling one patch's grid: its rows' sums side by side, so the
//! compiler's vector code does several vertices at once, with the bits the
//! sums give one vertex at a time.

use super::tessellate::{axpy, patch_size};
use crate::Vertex;

/// Samples one patch on a `(t+1)²` grid into `out`, whose first vertex is
/// the mesh's vertex `base`, and adds the mesh indices of the vertices
/// whose normal is degenerate to `flagged`.
pub(super) fn sample_patch(
    cp: &[[f64; 3]; 16],
    t: u32,
    bases: &[([f64; 4], [f64; 4])],
    uv: &[f32],
    out: &mut [Vertex],
    base: usize,
    flagged: &mut Vec<usize>,
) {
    let n = t as usize + 1;
    debug_assert!(out.len() == n * n);
    let tiny = degenerate_below(cp);
    let (q, qu) = row_curves(cp, bases);
    let mut rows = Rows::new(&q, &qu);
    for (iv, ((bv, dv), row)) in bases.iter().zip(out.chunks_exact_mut(n)).enumerate() {
        rows.sample(bv, dv);
        for (iu, vertex) in row.iter_mut().enumerate() {
            let (p, nrm, l) = rows.at(iu);
            let degenerate = l.is_nan() || l <= tiny || l <= rows.scale[iu];
            let unit = if degenerate {
                flagged.push(base + iv * n + iu);
                [0.0; 3]
            } else {
                nrm
            };
            *vertex = Vertex::new(
                [p[0] as f32, p[1] as f32, p[2] as f32],
                [unit[0] as f32, unit[1] as f32, unit[2] as f32],
                [uv[iu], uv[iv]],
            );
        }
    }
}

/// The normal length at or below which a vertex of the patch `cp` counts
/// as degenerate. Relative to the patch's size, not to the derivatives':
/// where a row of control points collapses to one point, rounding leaves
/// a derivative of ~1e-16 instead of 0, and its cross product with the
/// other points any way round the tip.
pub(super) fn degenerate_below(cp: &[[f64; 3]; 16]) -> f64 {
    let size = patch_size(cp);
    1e-10 * size * size
}

/// For each `u` sampled, a point on each of the four control rows'
/// curves along `u` (or their derivatives).
pub(super) type Curves = Vec<[[f64; 3]; 4]>;

/// The control rows' curves of `cp` at every `u` of `bases`, and their
/// `u`-derivatives: what each grid row's sums start from.
pub(super) fn row_curves(cp: &[[f64; 3]; 16], bases: &[([f64; 4], [f64; 4])]) -> (Curves, Curves) {
    let mut q = vec![[[0.0f64; 3]; 4]; bases.len()];
    let mut qu = vec![[[0.0f64; 3]; 4]; bases.len()];
    for (iu, (b, d)) in bases.iter().enumerate() {
        for i in 0..4 {
            for j in 0..4 {
                axpy(&mut q[iu][i], b[j], cp[4 * i + j]);
                axpy(&mut qu[iu][i], d[j], cp[4 * i + j]);
            }
        }
    }
    (q, qu)
}

/// One grid row's sums, a coordinate's values for every `u` side by side
/// (structure of arrays), so that each sum is a loop the compiler runs on
/// vector registers: the same operations in the same order as one vertex
/// at a time, and so the same bits; the tessellation takes about a tenth
/// less time.
struct Rows {
    n: usize,
    /// `q[(i * 3 + k) * n + iu]`: coordinate `k` of control row `i`'s
    /// curve at `u` number `iu`, and its `u`-derivative in `qu`.
    q: Vec<f64>,
    qu: Vec<f64>,
    /// The position, ∂/∂u and ∂/∂v of the row, coordinate `k` at `k * n`.
    p: Vec<f64>,
    pu: Vec<f64>,
    pv: Vec<f64>,
    /// The normal (not yet divided), its length and `1e-9 |∂u| |∂v|`.
    nrm: Vec<f64>,
    len: Vec<f64>,
    scale: Vec<f64>,
}

impl Rows {
    fn new(q: &[[[f64; 3]; 4]], qu: &[[[f64; 3]; 4]]) -> Self {
        let n = q.len();
        let soa = |src: &[[[f64; 3]; 4]]| {
            let mut out = vec![0.0; 12 * n];
            for (iu, rows) in src.iter().enumerate() {
                for (i, c) in rows.iter().enumerate() {
                    for (k, &x) in c.iter().enumerate() {
                        out[(i * 3 + k) * n + iu] = x;
                    }
                }
            }
            out
        };
        Rows {
            n,
            q: soa(q),
            qu: soa(qu),
            p: vec![0.0; 3 * n],
            pu: vec![0.0; 3 * n],
            pv: vec![0.0; 3 * n],
            nrm: vec![0.0; 3 * n],
            len: vec![0.0; n],
            scale: vec![0.0; n],
        }
    }

    /// Fills the row at the `v` whose basis is `bv` and derivative `dv`.
    fn sample(&mut self, bv: &[f64; 4], dv: &[f64; 4]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2, just asked.
            unsafe { self.sample_avx2(bv, dv) };
            return;
        }
        self.sample_portable(bv, dv);
    }

    /// [`Rows::sample`] compiled for 256-bit vectors: the tessellation on
    /// one thread 10.1 → 8.0 ms (AVX-512 was no faster). The same
    /// operations in the same order, each as exactly rounded in a vector
    /// lane as alone, and no fused multiply-add (`fma` is not enabled, and
    /// Rust never fuses on its own), so the same bits.
    ///
    /// # Safety
    /// The processor must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn sample_avx2(&mut self, bv: &[f64; 4], dv: &[f64; 4]) {
        self.sample_portable(bv, dv);
    }

    /// The sums for any processor; inlined into [`Rows::sample_avx2`] so
    /// that it is compiled there with AVX2 too.
    #[inline(always)]
    fn sample_portable(&mut self, bv: &[f64; 4], dv: &[f64; 4]) {
        let n = self.n;
        for k in 0..3 {
            sum4(&mut self.p[k * n..][..n], bv, coordinate(&self.q, k, n));
            sum4(&mut self.pu[k * n..][..n], bv, coordinate(&self.qu, k, n));
            sum4(&mut self.pv[k * n..][..n], dv, coordinate(&self.q, k, n));
        }
        let (u, v) = (&self.pu, &self.pv);
        let (ux, uy, uz) = (&u[..n], &u[n..2 * n], &u[2 * n..]);
        let (vx, vy, vz) = (&v[..n], &v[n..2 * n], &v[2 * n..]);
        let (nx, rest) = self.nrm.split_at_mut(n);
        let (ny, nz) = rest.split_at_mut(n);
        for iu in 0..n {
            nx[iu] = uy[iu] * vz[iu] - uz[iu] * vy[iu];
            ny[iu] = uz[iu] * vx[iu] - ux[iu] * vz[iu];
            nz[iu] = ux[iu] * vy[iu] - uy[iu] * vx[iu];
        }
        for iu in 0..n {
            let l = (nx[iu] * nx[iu] + ny[iu] * ny[iu] + nz[iu] * nz[iu]).sqrt();
            let lu = (ux[iu] * ux[iu] + uy[iu] * uy[iu] + uz[iu] * uz[iu]).sqrt();
            let lv = (vx[iu] * vx[iu] + vy[iu] * vy[iu] + vz[iu] * vz[iu]).sqrt();
            self.len[iu] = l;
            self.scale[iu] = 1e-9 * lu * lv;
            nx[iu] /= l;
            ny[iu] /= l;
            nz[iu] /= l;
        }
    }

    /// The position, unit normal and normal's length at `u` number `iu`.
    fn at(&self, iu: usize) -> ([f64; 3], [f64; 3], f64) {
        let n = self.n;
        let three = |a: &[f64]| [a[iu], a[n + iu], a[2 * n + iu]];
        (three(&self.p), three(&self.nrm), self.len[iu])
    }
}

/// Coordinate `k` of the four control rows' curves in `src` (see
/// [`Rows::q`]).
#[inline(always)]
fn coordinate(src: &[f64], k: usize, n: usize) -> [&[f64]; 4] {
    [0, 1, 2, 3].map(|i| &src[(i * 3 + k) * n..][..n])
}

/// `out[iu] = 0 + b0 q0[iu] + b1 q1[iu] + b2 q2[iu] + b3 q3[iu]`, added in
/// that order (from `0.0`, as the one-vertex sums did: `0.0 + -0.0` is
/// `0.0`).
#[inline(always)]
fn sum4(out: &mut [f64], b: &[f64; 4], q: [&[f64]; 4]) {
    let n = out.len();
    let [q0, q1, q2, q3] = q.map(|s| &s[..n]);
    for iu in 0..n {
        let mut a = 0.0;
        a += b[0] * q0[iu];
        a += b[1] * q1[iu];
        a += b[2] * q2[iu];
        a += b[3] * q3[iu];
        out[iu] = a;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_vector_build_of_the_sums_has_the_portable_builds_bits() {
        // Where the processor has AVX2, `sample` runs the build made for
        // it; it must give every sum the bits the portable build gives.
        // (Where it has none, both are the portable build.)
        let mut state = 0x2545_F491_4F6C_DD1D_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for (scale, t) in [(1e-3, 7_u32), (1.0, 100), (1e4, 33)] {
            let cp: [[f64; 3]; 16] =
                std::array::from_fn(|_| [next(), next(), next()].map(|c| c * scale));
            let bases: Vec<_> = (0..=t)
                .map(|i| super::super::tessellate::basis(f64::from(i) / f64::from(t)))
                .collect();
            let (q, qu) = row_curves(&cp, &bases);
            let (mut fast, mut portable) = (Rows::new(&q, &qu), Rows::new(&q, &qu));
            for (bv, dv) in &bases {
                fast.sample(bv, dv);
                portable.sample_portable(bv, dv);
                for (name, a, b) in [
                    ("position", &fast.p, &portable.p),
                    ("normal", &fast.nrm, &portable.nrm),
                    ("length", &fast.len, &portable.len),
                    ("scale", &fast.scale, &portable.scale),
                ] {
                    let bits = |v: &Vec<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(a), bits(b), "{name}, t = {t}, scale {scale}");
                }
            }
        }
    }
}

//! Sines and cosines of many wave phases at once (k·x₂ sin µ over the contour nodes, the
//! transverse pressure integral's q·x₂, the Haskind headings): one loop over the arguments
//! with no calls and no branches on the argument, which the compiler vectorises. libm's
//! `sin`/`cos` reduce and evaluate one argument per call; over the wave stage these phases
//! are millions of calls.
//!
//! - Reduction (Cody & Waite): `n = round(x·2/π)`, `r = ((x − n·C1) − n·C2) − n·C3` with
//!   π/2 = C1 + C2 + C3 and C1, C2 of 33 significant bits, so that `n·C1` and `n·C2` are
//!   exact for |n| < 2²⁰; |r| ≤ π/4 (plus rounding).
//! - Kernels on |r| ≤ π/4: `sin r = r + r³ S(r²)`, `cos r = 1 − r²/2 + r⁴ C(r²)`, S and C of
//!   degree 5, fitted here to `(sin √t − √t)/t^{3/2}` and `(cos √t − 1 + t/2)/t²` on
//!   t ∈ [0, (π/4)²] (mpmath 1.3 `chebyfit`, 40 digits): truncation 1.3e−17 (sin) and 7e−19
//!   (cos) relative.
//! - Quadrant `n mod 4`: (sin, cos) = (s, c), (c, −s), (−s, −c), (−c, s).
//!
//! Plain products and sums (no fused multiply-add), so the firmware and the host agree bit
//! for bit. Slices with an |x| above [`REDUCTION_LIMIT`] or a non-finite x are done by
//! `libm::sincos` instead. Against libm the results agree to 2 ulp (test `agrees_with_libm`).

/// Largest |x| reduced here (|n| < 2²⁰ with margin); beyond it, libm.
pub const REDUCTION_LIMIT: f64 = 1.0e5;

/// π/2 = C1 + C2 + C3, C1 and C2 with 33 significant bits (digits of π/2).
const C1: f64 = 1.570_796_326_734_125_6;
const C2: f64 = 6.077_100_506_303_966e-11;
const C3: f64 = 2.022_266_248_795_950_6e-21;
/// 1.5·2⁵²: adding and subtracting it rounds a double below 2⁵¹ in magnitude to the nearest
/// integer (ties to even), and leaves that integer in the low bits of the sum.
const ROUND: f64 = 6_755_399_441_055_744.0;

/// S(t), highest power first.
const SIN: [f64; 6] = [
    1.591_812_929_486_660_8e-10,
    -2.505_113_184_500_362_4e-8,
    2.755_731_610_255_244e-6,
    -1.984_126_983_675_857_4e-4,
    8.333_333_333_330_948e-3,
    -0.166_666_666_666_666_66,
];
/// C(t), highest power first.
const COS: [f64; 6] = [
    -1.138_263_242_552_171_7e-11,
    2.087_614_626_840_32e-9,
    -2.755_731_727_172_979_3e-7,
    2.480_158_729_876_569e-5,
    -1.388_888_888_888_739_8e-3,
    0.041_666_666_666_666_664,
];

#[inline(always)]
fn horner(t: f64, c: &[f64; 6]) -> f64 {
    let mut acc = c[0];
    for ci in &c[1..] {
        acc = acc * t + ci;
    }
    acc
}

/// (sin x, cos x) for |x| ≤ [`REDUCTION_LIMIT`] (no check).
#[inline(always)]
fn reduced(x: f64) -> (f64, f64) {
    let t = x * core::f64::consts::FRAC_2_PI + ROUND;
    let quadrant = t.to_bits() & 3;
    let n = t - ROUND;
    let r = ((x - n * C1) - n * C2) - n * C3;
    let r2 = r * r;
    let s = r + r * r2 * horner(r2, &SIN);
    let c = 1.0 - (0.5 * r2 - r2 * r2 * horner(r2, &COS));
    // Odd quadrants swap sine and cosine (a bit mask, not a branch, so that the loops
    // vectorise); the sign bits follow q & 2 and (q + 1) & 2.
    let odd = 0u64.wrapping_sub(quadrant & 1);
    let (sb, cb) = (s.to_bits(), c.to_bits());
    let a = (sb & !odd) | (cb & odd);
    let b = (cb & !odd) | (sb & odd);
    (
        f64::from_bits(a ^ ((quadrant & 2) << 62)),
        f64::from_bits(b ^ (((quadrant + 1) & 2) << 62)),
    )
}

/// `sin[i], cos[i]` of every `x[i]` (over the shortest of the three slices).
pub fn sincos_into(x: &[f64], sin: &mut [f64], cos: &mut [f64]) {
    let n = x.len().min(sin.len()).min(cos.len());
    let (x, sin, cos) = (&x[..n], &mut sin[..n], &mut cos[..n]);
    let reducible = x.iter().all(|v| v.abs() <= REDUCTION_LIMIT);
    for ((v, s), c) in x.iter().zip(sin.iter_mut()).zip(cos.iter_mut()) {
        (*s, *c) = if reducible {
            reduced(*v)
        } else {
            libm::sincos(*v)
        };
    }
}

/// `cos[i]` of every `x[i]` (over the shorter slice).
pub fn cos_into(x: &[f64], cos: &mut [f64]) {
    let n = x.len().min(cos.len());
    let (x, cos) = (&x[..n], &mut cos[..n]);
    let reducible = x.iter().all(|v| v.abs() <= REDUCTION_LIMIT);
    for (v, c) in x.iter().zip(cos.iter_mut()) {
        *c = if reducible {
            reduced(*v).1
        } else {
            libm::cos(*v)
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Error in units of 2⁻⁵² × max(|want|, 1/2) (near the zeros of sin and cos an ulp of the
    /// value itself says nothing about the phase).
    fn ulps(got: f64, want: f64) -> f64 {
        (got - want).abs() / (f64::max(want.abs(), 0.5) * f64::EPSILON)
    }

    #[test]
    fn agrees_with_libm() {
        // libm (fdlibm's algorithms) is within an ulp of the true values; ours must agree with
        // it to 2, densely near 0 and out to the reduction limit; beyond, and for NaN and ∞,
        // it is libm.
        let mut worst = 0.0f64;
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut x = [0.0; 256];
        for round in 0..2000 {
            for (i, v) in x.iter_mut().enumerate() {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                let unit = (state >> 11) as f64 / (1u64 << 53) as f64;
                let scale = [1e-8, 1e-3, 0.8, 4.0, 50.0, 1e3, 1e5][(i + round) % 7];
                *v = (2.0 * unit - 1.0) * scale;
            }
            let (mut s, mut c, mut c2) = ([0.0; 256], [0.0; 256], [0.0; 256]);
            sincos_into(&x, &mut s, &mut c);
            cos_into(&x, &mut c2);
            for i in 0..256 {
                worst = worst
                    .max(ulps(s[i], libm::sin(x[i])))
                    .max(ulps(c[i], libm::cos(x[i])));
                assert_eq!(c[i].to_bits(), c2[i].to_bits());
            }
        }
        assert!(worst <= 2.0, "worst {worst} ulp");
        let big = [2e5, -1e7, 1e300, f64::NAN, f64::INFINITY, 0.5];
        let (mut s, mut c) = ([0.0; 6], [0.0; 6]);
        sincos_into(&big, &mut s, &mut c);
        for i in 0..6 {
            let (ws, wc) = libm::sincos(big[i]);
            assert!(s[i].to_bits() == ws.to_bits() && c[i].to_bits() == wc.to_bits());
        }
    }

    #[test]
    fn quadrants() {
        // sin 0 = 0, cos 0 = 1, and each quadrant's signs at multiples of π/2.
        let x: [f64; 6] = core::array::from_fn(|i| i as f64 * core::f64::consts::FRAC_PI_2);
        let (mut s, mut c) = ([0.0; 6], [0.0; 6]);
        sincos_into(&x, &mut s, &mut c);
        let want = [
            (0.0, 1.0),
            (1.0, 0.0),
            (0.0, -1.0),
            (-1.0, 0.0),
            (0.0, 1.0),
            (1.0, 0.0),
        ];
        for (i, (ws, wc)) in want.into_iter().enumerate() {
            assert!(
                (s[i] - ws).abs() < 1e-15 && (c[i] - wc).abs() < 1e-15,
                "{i}"
            );
        }
        assert_eq!((s[0], c[0]), (0.0, 1.0));
    }
}

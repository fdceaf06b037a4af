//! The complex exponential integral E1(u), principal branch (cut along the negative real
//! axis), for the free-surface source of the multipole method (hydrodynamics.md §2.2).
//!
//! Two algorithms, switched on `|u| + Re u` (hydrodynamics.md §2.2), so that the series is used near
//! the negative real axis (where the continued fraction converges slowly or fails) and the
//! continued fraction everywhere else:
//! - series (A&S 5.1.11): `E1(u) = −γ − ln u − Σ_{n≥1} (−u)ⁿ / (n·n!)`;
//! - continued fraction (A&S 5.1.22, even form, modified Lentz):
//!   `E1(u) = e^{−u} / (u + 1 − 1²/(u + 3 − 2²/(u + 5 − …)))`.
//!
//! The solver needs `e^u E1(u)`, which the continued fraction gives without the exponential.

use crate::linalg::{cmath, C64};

/// Euler–Mascheroni constant γ.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Use the series when `|u| + Re u` is below this, or when `|u|` is below [`SERIES_RADIUS`].
const SERIES_CUT_DISTANCE: f64 = 6.0;
/// Use the series for all `|u|` below this.
const SERIES_RADIUS: f64 = 2.0;
const MAX_TERMS: usize = 1000;

/// 1/n for the series (a division per term is the series' largest cost).
const RECIP_LEN: usize = 256;
const RECIP: [f64; RECIP_LEN] = {
    let mut t = [0.0; RECIP_LEN];
    let mut n = 1;
    while n < RECIP_LEN {
        t[n] = 1.0 / n as f64;
        n += 1;
    }
    t
};

/// Which algorithm [`exp_e1`] takes at `u` (for tests and cost accounting).
pub fn uses_series(u: C64) -> bool {
    // |u| < R, or |u| + Re u < D ⇔ |u|² < (D − Re u)² with D − Re u > 0 (no square root).
    let r2 = u.norm_sqr();
    let d = SERIES_CUT_DISTANCE - u.re;
    r2 < SERIES_RADIUS * SERIES_RADIUS || (d > 0.0 && r2 < d * d)
}

/// `E1(u)` by the power series (accurate near the branch cut and for small |u|).
///
/// The terms `t_n = (−u)ⁿ/n!` are generated in two interleaved chains (odd and even n,
/// `t_{n+2} = t_n u²/((n+1)(n+2))`), so that consecutive complex multiplications do not wait
/// on each other; the sum is `Σ t_n / n`.
pub fn e1_series(u: C64) -> C64 {
    e1_series_with_log(u, cmath::ln(u))
}

/// [`e1_series`] with `ln u` supplied.
pub fn e1_series_with_log(u: C64, ln_u: C64) -> C64 {
    let u2 = u * u;
    let mut odd = -u; // t_1
    let mut even = u2 * 0.5; // t_2
    let mut sum = odd + even * 0.5;
    let tol = f64::EPSILON * f64::EPSILON * 0.0625;
    let mut n = 1;
    while n + 3 < MAX_TERMS {
        // Advance both chains by two: t_{n+2}, t_{n+3}.
        let (ro, re) = (pair_recip(n), pair_recip(n + 1));
        odd *= u2 * ro;
        even *= u2 * re;
        let (ao, ae) = (odd * recip(n + 2), even * recip(n + 3));
        sum += ao + ae;
        n += 2;
        if ao.norm_sqr() + ae.norm_sqr() <= tol * sum.norm_sqr() {
            break;
        }
    }
    C64::new(-EULER_GAMMA, 0.0) - ln_u - sum
}

/// 1/n.
#[inline]
fn recip(n: usize) -> f64 {
    match RECIP.get(n) {
        Some(r) => *r,
        None => 1.0 / n as f64,
    }
}

/// 1/((n+1)(n+2)).
#[inline]
fn pair_recip(n: usize) -> f64 {
    recip(n + 1) * recip(n + 2)
}

/// `e^u E1(u)` by the continued fraction (accurate away from the negative real axis).
pub fn exp_e1_continued_fraction(u: C64) -> C64 {
    let tiny = 1e-300;
    let mut b = u + 1.0;
    let mut c = C64::new(1.0 / tiny, 0.0);
    let mut d = C64::new(1.0, 0.0) / b;
    let mut h = d;
    for i in 1..MAX_TERMS {
        let an = -((i * i) as f64);
        b += 2.0;
        d = C64::new(1.0, 0.0) / (d * an + b);
        c = b + C64::new(an, 0.0) / c;
        let del = c * d;
        h *= del;
        if (del - 1.0).norm_sqr() <= f64::EPSILON * f64::EPSILON {
            break;
        }
    }
    h
}

/// `e^u E1(u)`, principal branch; `u ≠ 0`.
pub fn exp_e1(u: C64) -> C64 {
    exp_e1_given(u, cmath::exp(u), || cmath::ln(u))
}

/// `e^u E1(u)` when the caller already has `eu = e^u` and a cheap way to `ln u` (the
/// multipole wave terms have both: u = iKz with ln(iz) kept per node).
pub fn exp_e1_given(u: C64, eu: C64, ln_u: impl FnOnce() -> C64) -> C64 {
    if uses_series(u) {
        eu * e1_series_with_log(u, ln_u())
    } else {
        exp_e1_continued_fraction(u)
    }
}

/// `E1(u)`, principal branch; `u ≠ 0`.
pub fn e1(u: C64) -> C64 {
    if uses_series(u) {
        e1_series(u)
    } else {
        exp_e1_continued_fraction(u) * cmath::exp(-u)
    }
}

/// Arguments evaluated together by [`exp_e1_lanes`].
pub const LANES: usize = 4;

/// `LANES` complex numbers as separate real and imaginary parts (lane l is `(re[l], im[l])`),
/// so that the lane loops below are plain element-wise arithmetic the compiler vectorises.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Lanes {
    /// Real parts.
    pub re: [f64; LANES],
    /// Imaginary parts.
    pub im: [f64; LANES],
}

/// [`exp_e1_given`] for [`LANES`] arguments at once: `u`, `e^u` and `ln u` per lane. When
/// every lane takes the same algorithm, the lanes advance together, with the scalar loop's
/// arithmetic, until every lane meets the scalar stopping rule; a lane that met it earlier
/// takes the few further terms too (each below 2⁻⁵⁴ of its sum, so within an ulp or two of
/// the scalar value, test `lanes_agree_with_the_scalar_function`). The loop has no per-lane
/// branch and vectorises. A chunk whose lanes take different algorithms is evaluated lane by
/// lane.
pub fn exp_e1_lanes(u: &Lanes, eu: &Lanes, ln_u: &Lanes) -> Lanes {
    let series =
        core::array::from_fn::<bool, LANES, _>(|l| uses_series(C64::new(u.re[l], u.im[l])));
    if series.iter().all(|&s| s) {
        let e1 = e1_series_lanes(u, ln_u);
        // e^u · E1(u), complex product per lane.
        let mut out = Lanes::default();
        for l in 0..LANES {
            out.re[l] = eu.re[l] * e1.re[l] - eu.im[l] * e1.im[l];
            out.im[l] = eu.re[l] * e1.im[l] + eu.im[l] * e1.re[l];
        }
        out
    } else if series.iter().all(|&s| !s) {
        exp_e1_continued_fraction_lanes(u)
    } else {
        let mut out = Lanes::default();
        for l in 0..LANES {
            let v = exp_e1_given(
                C64::new(u.re[l], u.im[l]),
                C64::new(eu.re[l], eu.im[l]),
                || C64::new(ln_u.re[l], ln_u.im[l]),
            );
            (out.re[l], out.im[l]) = (v.re, v.im);
        }
        out
    }
}

/// [`e1_series_with_log`] per lane, with the scalar function's arithmetic in the same order
/// (num-complex's product `(ac − bd, ad + bc)`).
fn e1_series_lanes(u: &Lanes, ln_u: &Lanes) -> Lanes {
    let (ur, ui) = (&u.re, &u.im);
    let mut u2r = [0.0; LANES];
    let mut u2i = [0.0; LANES];
    let (mut or, mut oi) = ([0.0; LANES], [0.0; LANES]);
    let (mut er, mut ei) = ([0.0; LANES], [0.0; LANES]);
    let (mut sr, mut si) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        u2r[l] = ur[l] * ur[l] - ui[l] * ui[l];
        u2i[l] = ur[l] * ui[l] + ui[l] * ur[l];
        (or[l], oi[l]) = (-ur[l], -ui[l]); // t_1 = −u
        (er[l], ei[l]) = (u2r[l] * 0.5, u2i[l] * 0.5); // t_2 = u²/2
        sr[l] = or[l] + er[l] * 0.5;
        si[l] = oi[l] + ei[l] * 0.5;
    }
    let tol = f64::EPSILON * f64::EPSILON * 0.0625;
    let mut n = 1;
    while n + 3 < MAX_TERMS {
        let (ro, re) = (pair_recip(n), pair_recip(n + 1));
        let (r2, r3) = (recip(n + 2), recip(n + 3));
        let mut small = [false; LANES];
        for l in 0..LANES {
            // odd *= u² ro; even *= u² re
            let (tr, ti) = (u2r[l] * ro, u2i[l] * ro);
            (or[l], oi[l]) = (or[l] * tr - oi[l] * ti, oi[l] * tr + or[l] * ti);
            let (tr, ti) = (u2r[l] * re, u2i[l] * re);
            (er[l], ei[l]) = (er[l] * tr - ei[l] * ti, ei[l] * tr + er[l] * ti);
            let (aor, aoi) = (or[l] * r2, oi[l] * r2);
            let (aer, aei) = (er[l] * r3, ei[l] * r3);
            (sr[l], si[l]) = (sr[l] + (aor + aer), si[l] + (aoi + aei));
            small[l] = (aor * aor + aoi * aoi) + (aer * aer + aei * aei)
                <= tol * (sr[l] * sr[l] + si[l] * si[l]);
        }
        n += 2;
        if small.iter().all(|&d| d) {
            break;
        }
    }
    let mut out = Lanes::default();
    for l in 0..LANES {
        out.re[l] = (-EULER_GAMMA - ln_u.re[l]) - sr[l];
        out.im[l] = (0.0 - ln_u.im[l]) - si[l];
    }
    out
}

/// [`exp_e1_continued_fraction`] per lane, the scalar arithmetic in the same order
/// (num-complex's quotient `((ac + bd)/|w|², (bc − ad)/|w|²)`).
fn exp_e1_continued_fraction_lanes(u: &Lanes) -> Lanes {
    let tiny = 1e-300;
    let (mut br, mut bi) = ([0.0; LANES], [0.0; LANES]);
    let (mut cr, mut ci) = ([1.0 / tiny; LANES], [0.0; LANES]);
    let (mut dr, mut di) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        (br[l], bi[l]) = (u.re[l] + 1.0, u.im[l]);
        (dr[l], di[l]) = div(1.0, 0.0, br[l], bi[l]);
    }
    let (mut hr, mut hi) = (dr, di);
    for i in 1..MAX_TERMS {
        let an = -((i * i) as f64);
        let mut done = [false; LANES];
        for l in 0..LANES {
            br[l] += 2.0;
            (dr[l], di[l]) = div(1.0, 0.0, dr[l] * an + br[l], di[l] * an + bi[l]);
            let (qr, qi) = div(an, 0.0, cr[l], ci[l]);
            (cr[l], ci[l]) = (br[l] + qr, bi[l] + qi);
            let (delr, deli) = (cr[l] * dr[l] - ci[l] * di[l], cr[l] * di[l] + ci[l] * dr[l]);
            (hr[l], hi[l]) = (hr[l] * delr - hi[l] * deli, hi[l] * delr + hr[l] * deli);
            let (xr, xi) = (delr - 1.0, deli);
            done[l] = xr * xr + xi * xi <= f64::EPSILON * f64::EPSILON;
        }
        if done.iter().all(|&d| d) {
            break;
        }
    }
    Lanes { re: hr, im: hi }
}

/// (a + ib)/(c + id) as num-complex divides: `((ac + bd)/n, (bc − ad)/n)`, n = c² + d².
#[inline(always)]
fn div(a: f64, b: f64, c: f64, d: f64) -> (f64, f64) {
    let n = c * c + d * d;
    ((a * c + b * d) / n, (b * c - a * d) / n)
}

#[cfg(test)]
mod tests;

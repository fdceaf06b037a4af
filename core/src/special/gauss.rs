//! Gauss–Legendre quadrature nodes and weights (Golub–Welsch accuracy by Newton iteration on
//! the three-term recurrence; Abramowitz & Stegun 25.4.29), computed without allocation.

use core::f64::consts::PI;

/// Largest number of nodes [`nodes_into`] computes.
pub const MAX_NODES: usize = 256;

/// Fill `x[..n]`, `w[..n]` with the n-point Gauss–Legendre rule on [−1, 1], nodes ascending.
/// Returns `n` (clipped to the buffer lengths and [`MAX_NODES`]).
pub fn nodes_into(n: usize, x: &mut [f64], w: &mut [f64]) -> usize {
    let n = n.min(x.len()).min(w.len()).min(MAX_NODES);
    let half = n.div_ceil(2);
    for i in 0..half {
        // Tricomi's initial guess, then Newton on P_n.
        let mut t = libm::cos(PI * (i as f64 + 0.75) / (n as f64 + 0.5));
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre(n, t);
            dp = d;
            let dt = p / d;
            t -= dt;
            if dt.abs() <= 1e-16 {
                break;
            }
        }
        let (_, d) = legendre(n, t);
        if d != 0.0 {
            dp = d;
        }
        let wi = 2.0 / ((1.0 - t * t) * dp * dp);
        // Descending t for ascending i; store ascending nodes.
        if let (Some(xl), Some(wl)) = (x.get_mut(i), w.get_mut(i)) {
            *xl = -t;
            *wl = wi;
        }
        if let (Some(xr), Some(wr)) = (x.get_mut(n - 1 - i), w.get_mut(n - 1 - i)) {
            *xr = t;
            *wr = wi;
        }
    }
    if n % 2 == 1 {
        if let Some(xm) = x.get_mut(n / 2) {
            *xm = 0.0;
        }
    }
    n
}

/// P_n(t) and P_n'(t) by the recurrence.
fn legendre(n: usize, t: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, t);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * t * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    let d = n as f64 * (t * p1 - p0) / (t * t - 1.0);
    (p1, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_exactly() {
        let mut x = [0.0; MAX_NODES];
        let mut w = [0.0; MAX_NODES];
        for n in [1usize, 2, 5, 16, 96, 240] {
            let n = nodes_into(n, &mut x, &mut w);
            // ∫_{-1}^{1} t^k dt = 2/(k+1) for even k, 0 for odd, exact for k ≤ 2n − 1.
            for k in 0..(2 * n).min(40) {
                let s: f64 = (0..n).map(|i| w[i] * libm::pow(x[i], k as f64)).sum();
                let want = if k % 2 == 0 {
                    2.0 / (k as f64 + 1.0)
                } else {
                    0.0
                };
                assert!((s - want).abs() <= 1e-13, "n = {n}, k = {k}: {s}");
            }
            assert!((0..n.saturating_sub(1)).all(|i| x[i] < x[i + 1]));
        }
    }

    #[test]
    fn integrates_a_smooth_function() {
        // ∫_0^{π/2} cos θ dθ = 1 on the mapped rule.
        let mut x = [0.0; 64];
        let mut w = [0.0; 64];
        let n = nodes_into(20, &mut x, &mut w);
        let s: f64 = (0..n)
            .map(|i| w[i] * PI / 4.0 * libm::cos(PI / 4.0 * (x[i] + 1.0)))
            .sum();
        assert!((s - 1.0).abs() < 1e-15);
    }
}

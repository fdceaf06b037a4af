//! Waves in water of constant depth h (docs/finite-depth.md §1): the dispersion relation of
//! the propagating mode, ω² = g k tanh kh, the evanescent modes, ω² = −g κ tan κh, and the
//! vertical functions of both, in forms that neither overflow nor lose the deep-water limit
//! for large kh.

use crate::error::{positive, Error, Field, Result};

/// Newton steps allowed for a root (each converges quadratically from the start values below;
/// the cap only guards against a non-finite input slipping through).
const MAX_NEWTON: usize = 60;

/// The propagating wave number k (rad/m) for the deep-water wave number `big_k` = ω²/g and
/// depth `h`: the root of k tanh(kh) = K. Written as x = kh, x tanh x = Kh = y, solved by
/// Newton from x₀ = max(y, √y) ("deep" and "shallow" starts), which lies above the root, so
/// the iteration decreases monotonically to it (the function x tanh x − y is convex).
pub fn wave_number(big_k: f64, h: f64) -> Result<f64> {
    positive(Field::Frequency, big_k)?;
    positive(Field::WaterDepth, h)?;
    let y = big_k * h;
    if y > 40.0 {
        // tanh(x) = 1 to round-off once x > 19: deep water exactly.
        return Ok(big_k);
    }
    let mut x = y.max(libm::sqrt(y));
    for _ in 0..MAX_NEWTON {
        let t = libm::tanh(x);
        let f = x * t - y;
        let df = t + x * (1.0 - t * t);
        let step = f / df;
        x -= step;
        if step.abs() <= 4.0 * f64::EPSILON * x {
            return Ok(x / h);
        }
    }
    Err(Error::NoConvergence { index: 0 })
}

/// The n-th evanescent wave number κ_n (n ≥ 1): the root of κ tan(κh) = −K with κh in
/// ((n − ½)π, nπ). With x = κh, u = nπ − x ∈ (0, π/2): x tan u = y (y = Kh), solved by Newton
/// on g(u) = (nπ − u) sin u − y cos u, which is increasing on the bracket; bisection guards
/// each step.
pub fn evanescent_number(big_k: f64, h: f64, n: usize) -> Result<f64> {
    positive(Field::Frequency, big_k)?;
    positive(Field::WaterDepth, h)?;
    if n == 0 {
        return Err(Error::invalid(Field::Count, 0.0));
    }
    let y = big_k * h;
    let npi = n as f64 * core::f64::consts::PI;
    let g = |u: f64| (npi - u) * libm::sin(u) - y * libm::cos(u);
    let dg = |u: f64| -libm::sin(u) + (npi - u) * libm::cos(u) + y * libm::sin(u);
    let (mut lo, mut hi) = (0.0, core::f64::consts::FRAC_PI_2);
    // Start: for large n, u ≈ y / (nπ); for small n, the middle of the bracket.
    let mut u = (y / npi).min(0.5 * hi);
    for _ in 0..MAX_NEWTON {
        let gu = g(u);
        if gu > 0.0 {
            hi = u;
        } else {
            lo = u;
        }
        let d = dg(u);
        let mut next = u - gu / d;
        if !(next > lo && next < hi && next.is_finite()) {
            next = 0.5 * (lo + hi);
        }
        if (next - u).abs() <= 4.0 * f64::EPSILON * npi {
            return Ok((npi - next) / h);
        }
        u = next;
    }
    Err(Error::NoConvergence { index: n as u32 })
}

/// The propagating mode's vertical function and its integrals at depth h with wave number
/// k, all divided by cosh kh and written with e^{−2k(z+h)} so that large kh neither
/// overflows nor differs from deep water (e^{kz}).
#[derive(Debug, Clone, Copy)]
pub struct Propagating {
    /// Wave number, rad/m.
    pub k: f64,
    /// Depth, m.
    pub h: f64,
}

impl Propagating {
    /// e^{−2kh} and 1/(1 + e^{−2kh}).
    fn scale(&self) -> (f64, f64) {
        let e = libm::exp(-2.0 * self.k * self.h);
        (e, 1.0 / (1.0 + e))
    }

    /// Z₀(z) = cosh k(z + h) / cosh kh (z ≤ 0 up from the calm surface).
    pub fn z0(&self, z: f64) -> f64 {
        let (_, s) = self.scale();
        libm::exp(self.k * z) * (1.0 + libm::exp(-2.0 * self.k * (z + self.h))) * s
    }

    /// Z₀'(z) = k sinh k(z + h) / cosh kh.
    pub fn dz0(&self, z: f64) -> f64 {
        let (_, s) = self.scale();
        self.k * libm::exp(self.k * z) * (1.0 - libm::exp(-2.0 * self.k * (z + self.h))) * s
    }

    /// ∫ Z₀ dz from z1 to z2.
    pub fn integral(&self, z1: f64, z2: f64) -> f64 {
        (self.dz0(z2) - self.dz0(z1)) / (self.k * self.k)
    }

    /// ∫₋ₕ⁰ Z₀² dz = [h / cosh² kh + tanh(kh) / k] / 2.
    pub fn norm(&self) -> f64 {
        let (e, s) = self.scale();
        let tanh = (1.0 - e) * s;
        // 1/cosh² kh = 4 e^{−2kh} / (1 + e^{−2kh})².
        0.5 * (self.h * 4.0 * e * s * s + tanh / self.k)
    }

    /// The group velocity c_g = (ω/2k)(1 + 2kh / sinh 2kh), m/s.
    pub fn group_velocity(&self, omega: f64) -> f64 {
        let x = 2.0 * self.k * self.h;
        let ratio = if x > 700.0 { 0.0 } else { x / libm::sinh(x) };
        0.5 * omega / self.k * (1.0 + ratio)
    }
}

/// An evanescent mode's vertical function Z_n(z) = cos κ(z + h) and its integrals.
#[derive(Debug, Clone, Copy)]
pub struct Evanescent {
    /// κ_n, rad/m.
    pub kappa: f64,
    /// Depth, m.
    pub h: f64,
}

impl Evanescent {
    /// Z_n(z).
    pub fn zn(&self, z: f64) -> f64 {
        libm::cos(self.kappa * (z + self.h))
    }

    /// ∫ Z_n dz from z1 to z2.
    pub fn integral(&self, z1: f64, z2: f64) -> f64 {
        (libm::sin(self.kappa * (z2 + self.h)) - libm::sin(self.kappa * (z1 + self.h))) / self.kappa
    }

    /// ∫₋ₕ⁰ Z_n² dz = h/2 + sin(2κh)/(4κ).
    pub fn norm(&self) -> f64 {
        0.5 * self.h + libm::sin(2.0 * self.kappa * self.h) / (4.0 * self.kappa)
    }
}

/// The incident wave's vertical function at one frequency: the depth's propagating mode,
/// or e^{Kz} in deep water (K = ω²/g).
#[derive(Debug, Clone, Copy)]
pub enum Vertical {
    /// Water of finite depth.
    Finite(Propagating),
    /// Deep water, with K.
    Deep(f64),
}

impl Vertical {
    /// The vertical function for `big_k` = ω²/g in depth `h` (m; 0 = deep water).
    pub fn new(big_k: f64, h: f64) -> Result<Vertical> {
        positive(Field::Frequency, big_k)?;
        if h == 0.0 {
            Ok(Vertical::Deep(big_k))
        } else {
            Ok(Vertical::Finite(Propagating {
                k: wave_number(big_k, h)?,
                h,
            }))
        }
    }

    /// The vertical function of a wave of `omega_rad_s` in `env`'s water (its depth; 0 is
    /// deep water).
    pub fn in_water(env: &crate::environment::Environment, omega_rad_s: f64) -> Result<Vertical> {
        Vertical::new(
            omega_rad_s * omega_rad_s / env.gravity_m_s2,
            env.water_depth_m,
        )
    }

    /// The wave number k, rad/m.
    pub fn k(&self) -> f64 {
        match self {
            Vertical::Finite(p) => p.k,
            Vertical::Deep(k) => *k,
        }
    }

    /// Z₀(z): cosh k(z + h)/cosh kh, or e^{Kz}.
    pub fn z0(&self, z: f64) -> f64 {
        match self {
            Vertical::Finite(p) => p.z0(z),
            Vertical::Deep(k) => libm::exp(k * z),
        }
    }

    /// Z₀'(z).
    pub fn dz0(&self, z: f64) -> f64 {
        match self {
            Vertical::Finite(p) => p.dz0(z),
            Vertical::Deep(k) => k * libm::exp(k * z),
        }
    }

    /// ∫ Z₀ dz from `−depth` to 0 (`depth` ≥ 0 below the calm surface): (1 − e^{−K·depth})/K
    /// in deep water (→ `depth` as K → 0, by expm1).
    pub fn integral_to_surface(&self, depth: f64) -> f64 {
        match self {
            Vertical::Finite(p) => p.integral(-depth, 0.0),
            Vertical::Deep(k) if *k > 0.0 => -libm::expm1(-k * depth) / k,
            Vertical::Deep(_) => depth,
        }
    }

    /// The group velocity, m/s.
    pub fn group_velocity(&self, omega: f64) -> f64 {
        match self {
            Vertical::Finite(p) => p.group_velocity(omega),
            Vertical::Deep(k) => 0.5 * omega / k,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wave_number_solves_the_dispersion_relation_at_every_depth() {
        for &y in &[1e-8, 1e-4, 0.01, 0.3, 1.0, 3.0, 10.0, 30.0, 39.9, 40.1, 1e3] {
            let h = 7.0;
            let big_k = y / h;
            let k = wave_number(big_k, h).unwrap();
            let r = k * libm::tanh(k * h) - big_k;
            assert!(r.abs() <= 1e-14 * big_k, "y {y}: residual {r}");
        }
        // Shallow limit k → ω/√(gh), deep limit k → K.
        let h = 2.0;
        let big_k = 1e-6;
        let k = wave_number(big_k, h).unwrap();
        assert!((k / libm::sqrt(big_k / h) - 1.0).abs() < 1e-6);
        assert_eq!(wave_number(50.0, 1.0).unwrap(), 50.0);
    }

    #[test]
    fn evanescent_numbers_solve_their_relation_in_their_brackets() {
        for &y in &[1e-6, 0.1, 1.0, 5.0, 50.0] {
            let h = 3.0;
            let big_k = y / h;
            for n in 1..60 {
                let kap = evanescent_number(big_k, h, n).unwrap();
                let x = kap * h;
                let pi = core::f64::consts::PI;
                assert!(
                    x > (n as f64 - 0.5) * pi && x < n as f64 * pi,
                    "y {y} n {n}: {x}"
                );
                let r = kap * libm::tan(x) + big_k;
                assert!(r.abs() <= 1e-9 * (big_k + kap), "y {y} n {n}: residual {r}");
            }
        }
    }

    #[test]
    fn vertical_functions_are_orthogonal_and_their_norms_are_their_integrals() {
        let (h, big_k) = (4.0, 0.8);
        let p = Propagating {
            k: wave_number(big_k, h).unwrap(),
            h,
        };
        let e: [Evanescent; 3] = core::array::from_fn(|i| Evanescent {
            kappa: evanescent_number(big_k, h, i + 1).unwrap(),
            h,
        });
        // Midpoint quadrature of the products on a fine grid.
        let n = 20_000;
        let dz = h / n as f64;
        let (mut n0, mut n1, mut c01, mut c12) = (0.0, 0.0, 0.0, 0.0);
        for i in 0..n {
            let z = -h + (i as f64 + 0.5) * dz;
            n0 += p.z0(z) * p.z0(z) * dz;
            n1 += e[0].zn(z) * e[0].zn(z) * dz;
            c01 += p.z0(z) * e[0].zn(z) * dz;
            c12 += e[1].zn(z) * e[2].zn(z) * dz;
        }
        assert!((n0 / p.norm() - 1.0).abs() < 1e-6);
        assert!((n1 / e[0].norm() - 1.0).abs() < 1e-6);
        assert!(c01.abs() < 1e-6 && c12.abs() < 1e-6, "{c01} {c12}");
        // The integral of Z0 over the depth, against its closed form.
        let closed = p.integral(-h, 0.0);
        let quad: f64 = (0..n).map(|i| p.z0(-h + (i as f64 + 0.5) * dz) * dz).sum();
        assert!((closed / quad - 1.0).abs() < 1e-7);
    }

    #[test]
    fn deep_limit_is_the_exponential_to_round_off() {
        let big_k = 2.0;
        let p = Propagating {
            k: wave_number(big_k, 100.0).unwrap(),
            h: 100.0,
        };
        for &z in &[0.0, -0.5, -3.0] {
            assert!((p.z0(z) - libm::exp(big_k * z)).abs() <= 1e-15);
        }
        assert!((p.norm() - 0.5 / big_k).abs() <= 1e-15);
    }
}

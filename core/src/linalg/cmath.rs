//! Complex elementary functions on the `libm` crate, called explicitly.
//!
//! `num-complex` computes `norm`, `arg`, `exp`, `ln`, `finv` and `from_polar` through
//! `num-traits::Float`, which calls the platform's maths library when any crate in the build
//! turns on `num-traits/std`, and the `libm` crate otherwise. The core must give the same bits
//! whatever it is linked with (the firmware, the C library and the command-line program are
//! compared bit for bit), so it calls these instead: the same formulas as `num-complex` 0.4,
//! always on `libm`.

use super::C64;

/// |z| = hypot(re, im).
#[inline]
pub fn abs(z: C64) -> f64 {
    libm::hypot(z.re, z.im)
}

/// Principal argument atan2(im, re), rad.
#[inline]
pub fn arg(z: C64) -> f64 {
    libm::atan2(z.im, z.re)
}

/// r e^{iθ}, with one argument reduction for both sine and cosine (`libm::sincos` uses the
/// kernels of `sin` and `cos`, so the bits are theirs).
#[inline]
pub fn polar(r: f64, theta: f64) -> C64 {
    let (s, c) = libm::sincos(theta);
    C64::new(r * c, r * s)
}

/// e^z (finite z; a non-finite z gives a non-finite result, which the callers refuse).
#[inline]
pub fn exp(z: C64) -> C64 {
    polar(libm::exp(z.re), z.im)
}

/// Principal logarithm ln|z| + i arg z.
#[inline]
pub fn ln(z: C64) -> C64 {
    C64::new(libm::log(abs(z)), arg(z))
}

/// 1/z as conj(z)/|z|/|z| (no overflow of |z|²).
#[inline]
pub fn inv(z: C64) -> C64 {
    let n = abs(z);
    z.conj() / n / n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identities() {
        let z = C64::new(-0.75, 2.5);
        assert!((abs(z) - (0.75f64 * 0.75 + 6.25).sqrt()).abs() < 1e-15);
        assert!((exp(ln(z)) - z).norm() < 1e-14);
        assert!((inv(z) * z - C64::new(1.0, 0.0)).norm() < 1e-15);
        let p = polar(2.0, arg(z));
        assert!((p / 2.0 - z / abs(z)).norm() < 1e-15);
        // exp(iπ) = −1.
        assert!((exp(C64::new(0.0, core::f64::consts::PI)) + 1.0).norm() < 1e-15);
        // sincos gives the bits of sin and cos, from tiny angles to large ones.
        let mut t = 1e-12;
        while t < 1e6 {
            for a in [t, -t] {
                let p = polar(1.0, a);
                assert_eq!(
                    (p.re.to_bits(), p.im.to_bits()),
                    (libm::cos(a).to_bits(), libm::sin(a).to_bits()),
                    "{a}"
                );
            }
            t *= 1.37;
        }
    }
}

//! Rigid-body kinematics: moving a 6×6 impedance, a force or a motion between points
//! (soil.md §6; hydrodynamics.md §4, "Soil").
//!
//! With `r` the position of point P relative to the reference point R (ship axes), a rigid
//! motion `(u_R, θ)` moves P by `u_P = u_R + θ × r = u_R − S(r) θ`, where `S(r) v = r × v`.
//! So `x_P = T x_R` with `T = [[I, −S(r)], [0, I]]`, and an impedance `K_P` acting at P is
//! `K_R = Tᵀ K_P T` about R (virtual work is the same in both frames).

use crate::conventions::Vec3;
use crate::linalg::{Mat3, Mat6, Vec6, C64, MAT6_ZERO, VEC6_ZERO};

/// `S(r)`, the skew matrix with `S(r) v = r × v`.
pub fn skew(r: Vec3) -> Mat3 {
    [[0.0, -r.z, r.y], [r.z, 0.0, -r.x], [-r.y, r.x, 0.0]]
}

/// The real 6×6 `T(r) = [[I, −S(r)], [0, I]]` taking a motion at R to the motion at P = R + r.
pub fn motion_transfer(r: Vec3) -> [[f64; 6]; 6] {
    let s = skew(r);
    let mut t = [[0.0; 6]; 6];
    for (i, row) in t.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for i in 0..3 {
        for j in 0..3 {
            t[i][3 + j] = -s[i][j];
        }
    }
    t
}

/// The motion of the point at `r` (relative to R) for a rigid motion `x_r` about R.
pub fn point_motion(x_r: &Vec6, r: Vec3) -> Vec6 {
    let t = motion_transfer(r);
    let mut out = VEC6_ZERO;
    for (o, row) in out.iter_mut().zip(t.iter()) {
        *o = row.iter().zip(x_r.iter()).map(|(tij, xj)| xj * *tij).sum();
    }
    out
}

/// `Tᵀ K T`: an impedance `k_p` acting at P (position `r` relative to R) expressed about R.
pub fn impedance_about(k_p: &Mat6, r: Vec3) -> Mat6 {
    let t = motion_transfer(r);
    // K T
    let mut kt = MAT6_ZERO;
    for i in 0..6 {
        for j in 0..6 {
            kt[i][j] = (0..6).map(|m| k_p[i][m] * t[m][j]).sum::<C64>();
        }
    }
    // Tᵀ (K T)
    let mut out = MAT6_ZERO;
    for i in 0..6 {
        for j in 0..6 {
            out[i][j] = (0..6).map(|m| kt[m][j] * t[m][i]).sum::<C64>();
        }
    }
    out
}

/// A force and moment acting at P (position `r` relative to R) as force and moment about R:
/// `F_R = Tᵀ F_P` (moment gains `r × F`).
pub fn load_about(f_p: &Vec6, r: Vec3) -> Vec6 {
    let t = motion_transfer(r);
    let mut out = VEC6_ZERO;
    for (i, o) in out.iter_mut().enumerate() {
        *o = (0..6).map(|m| f_p[m] * t[m][i]).sum();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::mat6_max_abs;
    use crate::testutil::Rng;

    #[test]
    fn skew_is_the_cross_product() {
        let r = Vec3::new(1.0, 2.0, 3.0);
        let v = [4.0, -5.0, 6.0];
        let s = skew(r);
        let sv: [f64; 3] = core::array::from_fn(|i| (0..3).map(|j| s[i][j] * v[j]).sum());
        let cross = [
            r.y * v[2] - r.z * v[1],
            r.z * v[0] - r.x * v[2],
            r.x * v[1] - r.y * v[0],
        ];
        assert_eq!(sv, cross);
    }

    #[test]
    fn there_and_back_is_the_identity() {
        let mut rng = Rng::new(11);
        let mut k = MAT6_ZERO;
        for row in k.iter_mut() {
            for v in row.iter_mut() {
                *v = rng.complex();
            }
        }
        let r = Vec3::new(
            rng.range(-50.0, 50.0),
            rng.range(-5.0, 5.0),
            rng.range(-5.0, 5.0),
        );
        let neg = Vec3::new(-r.x, -r.y, -r.z);
        let back = impedance_about(&impedance_about(&k, r), neg);
        let mut diff = back;
        for i in 0..6 {
            for j in 0..6 {
                diff[i][j] -= k[i][j];
            }
        }
        assert!(mat6_max_abs(&diff) <= 1e-12 * mat6_max_abs(&back));
    }

    #[test]
    fn work_is_the_same_in_both_frames() {
        // xᵀ K_R x = (T x)ᵀ K_P (T x) for any rigid motion x about R.
        let mut rng = Rng::new(12);
        let mut k = MAT6_ZERO;
        for row in k.iter_mut() {
            for v in row.iter_mut() {
                *v = rng.complex();
            }
        }
        let r = Vec3::new(25.0, -1.0, -3.0);
        let kr = impedance_about(&k, r);
        let x: Vec6 = core::array::from_fn(|_| rng.complex());
        let xp = point_motion(&x, r);
        let w = |m: &Mat6, v: &Vec6| -> C64 {
            (0..6)
                .map(|i| (0..6).map(|j| v[i] * m[i][j] * v[j]).sum::<C64>())
                .sum()
        };
        let (a, b) = (w(&kr, &x), w(&k, &xp));
        assert!((a - b).norm() <= 1e-12 * a.norm().max(1.0));
        // And the force at R is the transferred force at P: Tᵀ (K_P x_P) = K_R x.
        let fp: Vec6 = core::array::from_fn(|i| (0..6).map(|j| k[i][j] * xp[j]).sum());
        let fr = load_about(&fp, r);
        for i in 0..6 {
            let direct: C64 = (0..6).map(|j| kr[i][j] * x[j]).sum();
            assert!((direct - fr[i]).norm() <= 1e-10 * direct.norm().max(1.0));
        }
    }

    #[test]
    fn pitch_moves_a_forward_point_down() {
        // Positive pitch is bow down (right-hand rule about +y with z up).
        let mut x = VEC6_ZERO;
        x[4] = C64::new(0.01, 0.0);
        let p = point_motion(&x, Vec3::new(10.0, 0.0, 0.0));
        assert!((p[2].re + 0.1).abs() < 1e-15);
    }
}

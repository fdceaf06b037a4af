//! The ship's contact patch: mapping ship DOFs onto the foundation axes (soil.md §5) and the
//! full rigid-body transfer to the reference point (soil.md §6).

use super::foundation::{self, FoundationImpedance};
use super::Soil;
use crate::conventions::Vec3;
use crate::error::{non_negative, positive, Error, Field, Result};
use crate::kinematics::impedance_about;
use crate::linalg::{Mat6, MAT6_ZERO};

/// A rectangular contact patch of the hull with the ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPatch {
    /// Contact length along the ship (x), m ("length of embedment").
    pub length_m: f64,
    /// Contact breadth across the ship (y), m ("breadth of embedded section").
    pub breadth_m: f64,
    /// Depth of embedment E, m.
    pub embedment_m: f64,
    /// Centre of the contact base relative to the reference point, ship axes, m.
    pub position: Vec3,
}

impl ContactPatch {
    /// Check every field.
    pub fn validate(&self) -> Result<()> {
        positive(Field::PatchLength, self.length_m)?;
        positive(Field::PatchBreadth, self.breadth_m)?;
        non_negative(Field::PatchEmbedment, self.embedment_m)?;
        let p = self.position;
        for v in [p.x, p.y, p.z] {
            if !v.is_finite() {
                return Err(Error::invalid(Field::PatchPosition, v));
            }
        }
        Ok(())
    }

    /// True when the patch is wider than it is long, so the foundation X axis is the ship's
    /// transverse axis (soil.md §5, case B; both of the paper's cases).
    pub fn is_swapped(&self) -> bool {
        self.breadth_m > self.length_m
    }

    /// Rotation taking ship-axis vectors to foundation-axis vectors, `u_F = Q u_ship`.
    /// Case A: identity. Case B: X_F = y_ship, Y_F = −x_ship, Z_F = z (right-handed).
    fn ship_to_foundation(&self) -> [[f64; 3]; 3] {
        if self.is_swapped() {
            [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
        } else {
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        }
    }
}

/// The soil impedance of one patch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoilImpedance {
    /// 6×6 about the reference point, ship axes (`m[j][k]`: force j per unit displacement k).
    pub about_reference: Mat6,
    /// 6×6 about the centre of the contact base, ship axes.
    pub at_base: Mat6,
    /// The foundation-frame impedance it was built from.
    pub foundation: FoundationImpedance,
    /// Validity flags (`soil::foundation::FLAG_*`).
    pub flags: u32,
}

/// The 6×6 impedance at the base centre in ship axes (soil.md §3.3–3.4, §5).
pub fn impedance_at_base(
    soil: &Soil,
    patch: &ContactPatch,
    omega_rad_s: f64,
) -> Result<(Mat6, FoundationImpedance)> {
    soil.validate()?;
    patch.validate()?;
    let l = 0.5 * f64::max(patch.length_m, patch.breadth_m);
    let b = 0.5 * f64::min(patch.length_m, patch.breadth_m);
    let f = foundation::impedance(soil, l, b, patch.embedment_m, omega_rad_s)?;

    let mut kf = MAT6_ZERO;
    for (m, v) in f.diagonal.iter().enumerate() {
        kf[m][m] = *v;
    }
    kf[foundation::X][foundation::RY] = f.coupling_x_ry;
    kf[foundation::RY][foundation::X] = f.coupling_x_ry;
    kf[foundation::Y][foundation::RX] = f.coupling_y_rx;
    kf[foundation::RX][foundation::Y] = f.coupling_y_rx;

    // K_ship = Qbᵀ K_F Qb with Qb = diag(Q, Q) (translations and rotations turn alike).
    let q3 = patch.ship_to_foundation();
    let q = |i: usize, j: usize| -> f64 {
        if (i < 3) == (j < 3) {
            q3[i % 3][j % 3]
        } else {
            0.0
        }
    };
    let mut ks = MAT6_ZERO;
    for (i, row) in ks.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            for a in 0..6 {
                let qai = q(a, i);
                if qai == 0.0 {
                    continue;
                }
                for b in 0..6 {
                    let qbj = q(b, j);
                    if qbj != 0.0 {
                        *v += kf[a][b] * (qai * qbj);
                    }
                }
            }
        }
    }
    Ok((ks, f))
}

/// The impedance of `patch` on `soil` at `omega_rad_s`, about the reference point (full
/// `Tᵀ K T`, soil.md §6; the paper's Eq. 24 keeps only four first-order terms).
pub fn impedance(soil: &Soil, patch: &ContactPatch, omega_rad_s: f64) -> Result<SoilImpedance> {
    let (at_base, f) = impedance_at_base(soil, patch, omega_rad_s)?;
    let about_reference = impedance_about(&at_base, patch.position);
    let entries = |m: &Mat6| -> [f64; 72] {
        let mut v = [0.0; 72];
        for (pair, c) in v.chunks_exact_mut(2).zip(m.iter().flat_map(|r| r.iter())) {
            pair[0] = c.re;
            pair[1] = c.im;
        }
        v
    };
    crate::error::all_finite(
        entries(&at_base),
        Field::SoilShearModulus,
        soil.shear_modulus_pa,
    )?;
    crate::error::all_finite(
        entries(&about_reference),
        Field::PatchPosition,
        patch.position.x,
    )?;
    Ok(SoilImpedance {
        about_reference,
        at_base,
        foundation: f,
        flags: f.flags,
    })
}

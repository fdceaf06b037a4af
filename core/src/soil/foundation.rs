//! Pais & Kausel (1988) impedances in the foundation frame (soil.md §2–3).
//!
//! Frame F: X along the long side, Y along the short side, Z up, origin at the centre of the
//! contact base. `L` half-length, `B` half-width, `L ≥ B`; `E` embedment depth.
//! Mode order in the arrays here: X, Y, Z, RX, RY, T.

use crate::error::{Error, Field, Result};
use crate::linalg::C64;
use libm::{pow, sqrt};

/// Cap on ψ = Vp/Vs used by the dashpots (soil.md §0 item 3; NIST/ASCE cap at 2.5).
pub const PSI_CAP: f64 = 2.5;
/// Largest E/B of the embedment fits (soil.md §3.2, §9).
pub const MAX_FITTED_EMBEDMENT_RATIO: f64 = 2.0;
/// Largest L/B of the data behind the fits (soil.md §9: "L/B up to a few"); beyond it,
/// results are extrapolations and flagged.
pub const MAX_FITTED_ASPECT_RATIO: f64 = 4.0;
/// Largest a0 of the tabulated dynamic modifiers (soil.md §11, reference a0 ≤ 2).
pub const MAX_FITTED_A0: f64 = 2.0;

/// Validity flag: E/B above [`MAX_FITTED_EMBEDMENT_RATIO`].
pub const FLAG_EMBEDMENT_EXTRAPOLATED: u32 = 1 << 0;
/// Validity flag: L/B above [`MAX_FITTED_ASPECT_RATIO`].
pub const FLAG_ASPECT_EXTRAPOLATED: u32 = 1 << 1;
/// Validity flag: a0 above [`MAX_FITTED_A0`].
pub const FLAG_FREQUENCY_EXTRAPOLATED: u32 = 1 << 2;
/// Information: ψ = Vp/Vs was capped at [`PSI_CAP`] (clay, sand).
pub const FLAG_PSI_CAPPED: u32 = 1 << 3;

/// Mode indices of the foundation arrays.
pub const X: usize = 0;
/// Y translation.
pub const Y: usize = 1;
/// Z translation.
pub const Z: usize = 2;
/// Rocking about X (the long axis: the short dimension rocks).
pub const RX: usize = 3;
/// Rocking about Y (the long dimension rocks).
pub const RY: usize = 4;
/// Torsion about Z.
pub const T: usize = 5;

/// Dimensionless geometry: λ = L/B ≥ 1, δ = E/B ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    /// λ = L/B.
    pub lam: f64,
    /// δ = E/B.
    pub dlt: f64,
}

/// ψ = min(Vp/Vs, 2.5) (soil.md §2).
pub fn psi(poisson_ratio: f64) -> f64 {
    let nu = poisson_ratio;
    f64::min(sqrt(2.0 * (1.0 - nu) / (1.0 - 2.0 * nu)), PSI_CAP)
}

/// Surface static stiffness, normalised K/(GB) and K/(GB³) (soil.md §3.1, paper Eqs. 2–7).
pub fn surface_static(lam: f64, nu: f64) -> [f64; 6] {
    [
        (6.8 * pow(lam, 0.65) + 2.4) / (2.0 - nu),
        (6.8 * pow(lam, 0.65) + 0.8 * lam + 1.6) / (2.0 - nu),
        (3.1 * pow(lam, 0.75) + 1.6) / (1.0 - nu),
        (3.2 * lam + 0.8) / (1.0 - nu),
        (3.73 * pow(lam, 2.4) + 0.27) / (1.0 - nu),
        4.25 * pow(lam, 2.45) + 4.06,
    ]
}

/// Embedment factors η = K_s/K_o (soil.md §3.2, paper Eqs. 8–13).
pub fn embedment_factors(s: Shape) -> [f64; 6] {
    let Shape { lam, dlt } = s;
    let horizontal = 1.0 + (0.33 + 1.34 / (1.0 + lam)) * pow(dlt, 0.8);
    [
        horizontal,
        horizontal,
        1.0 + (0.25 + 0.25 / lam) * pow(dlt, 0.8),
        1.0 + dlt + 1.6 / (0.35 + lam) * dlt * dlt,
        1.0 + dlt + 1.6 / (0.35 + pow(lam, 4.0)) * dlt * dlt,
        1.0 + (1.3 + 1.32 / lam) * pow(dlt, 0.9),
    ]
}

/// Dynamic modifiers k(a0) and dashpot coefficients c(a0) of every mode (soil.md §3.4,
/// paper Eqs. 16–21 with the missing d_RX, d_T, the physical RY bracket and the T ψδ term).
/// `kb` are the normalised **embedded** static stiffnesses.
pub fn dynamic_coefficients(s: Shape, psi: f64, a0: f64, kb: &[f64; 6]) -> ([f64; 6], [f64; 6]) {
    let Shape { lam, dlt } = s;
    let a2 = a0 * a0;
    let lam3 = lam * lam * lam;
    let d3 = dlt * dlt * dlt;
    let sq = sqrt(lam - 1.0);
    // Rocking and torsion: c = (N/Kb) a0²/(f + a0²) + (D/Kb) f/(f + a0²).
    let split = |n: f64, d: f64, f: f64, kb: f64| (n * a2 / (f + a2) + d * f / (f + a2)) / kb;

    let k_z = 1.0 - (0.4 + 0.2 / lam) * a2 / (10.0 / (1.0 + 3.0 * (lam - 1.0)) + a2);
    let k_rx = 1.0 - (0.55 + 0.01 * sq) * a2 / (2.4 - 0.4 / lam3 + a2);
    let k_ry = 1.0 - 0.55 * a2 / (0.6 + 1.4 / lam3 + a2);
    let k_t = 1.0 - (0.33 - 0.03 * sq) * a2 / (0.8 / (1.0 + 0.33 * (lam - 1.0)) + a2);

    let c_x = 4.0 * (lam + dlt * (psi + lam)) / kb[X];
    let c_y = 4.0 * (lam + dlt * (1.0 + psi * lam)) / kb[Y];
    let c_z = 4.0 * (psi * lam + dlt * (1.0 + lam)) / kb[Z];

    let f_rx = 2.2 - 0.4 / lam3;
    let n_rx = (4.0 / 3.0) * (psi * lam + psi * lam * d3 + 3.0 * lam * dlt + d3 + dlt);
    let d_rx = (4.0 / 3.0) * (psi * lam + 1.0) * d3;
    let c_rx = split(n_rx, d_rx, f_rx, kb[RX]);

    let f_ry = 1.8 / (1.0 + 1.75 * (lam - 1.0));
    let n_ry =
        (4.0 / 3.0) * (psi * lam3 + 3.0 * lam * lam * dlt + lam3 * dlt + lam * d3 + psi * d3);
    let d_ry = (4.0 / 3.0) * (lam + psi) * d3;
    let c_ry = split(n_ry, d_ry, f_ry, kb[RY]);

    let f_t = 1.4 / (1.0 + 3.0 * pow(lam - 1.0, 0.7));
    let n_t = (4.0 / 3.0)
        * (lam3 + lam + psi * lam3 * dlt + psi * dlt + 3.0 * lam * dlt + 3.0 * lam * lam * dlt);
    let c_t = split(n_t, 0.0, f_t, kb[T]);

    (
        [1.0, 1.0, k_z, k_rx, k_ry, k_t],
        [c_x, c_y, c_z, c_rx, c_ry, c_t],
    )
}

/// The side walls' share of the horizontal dashpot brackets, `4δ(ψ + λ)` for X and
/// `4δ(1 + ψλ)` for Y (the δ terms of [`dynamic_coefficients`]' `c_x`, `c_y` times the
/// normalised stiffness): radiation from walls of depth E, uniform over that depth.
pub fn wall_dashpot_brackets(s: Shape, psi: f64) -> [f64; 2] {
    let Shape { lam, dlt } = s;
    [4.0 * dlt * (psi + lam), 4.0 * dlt * (1.0 + psi * lam)]
}

/// The horizontal–rocking coupling about the base centre (soil.md §3.3): the stiffness
/// part of the horizontal impedance (static times k(a0), with its
/// hysteretic damping) at a height E/3, as NIST prints it, and the side walls' radiation
/// `wall` (its imaginary part ω C_walls, uniform over the depth 0 … E) at its own centroid
/// E/2. The rocking dashpots' embedment term `(4/3)(…)δ³` is the second moment `∫ z²` of
/// the same wall radiation, so the damping block [[C_h, C_hr], [C_hr, C_r]] contains the
/// Gram matrix of (1, z) over the walls and is positive semidefinite for every soil,
/// embedment and frequency; `(E/3)` of the whole complex K_h is not (soft and hard rock at
/// low a0, where the rocking dashpot is mostly that embedment term).
pub fn wall_coupling(e: f64, stiffness: C64, wall: f64) -> C64 {
    stiffness * (e / 3.0) + C64::new(0.0, 0.5 * e * wall)
}

/// The impedance of one rectangular foundation, foundation frame, about the base centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FoundationImpedance {
    /// Complex impedance of each mode X, Y, Z, RX, RY, T (N/m or N·m/rad).
    pub diagonal: [C64; 6],
    /// Embedded static stiffness K_s of each mode.
    pub static_stiffness: [f64; 6],
    /// Dashpot C = K_s c B/Vs of each mode at this frequency (N·s/m or N·m·s/rad).
    pub dashpot: [f64; 6],
    /// K[X, RY] = K[RY, X]: +(E/3) times the stiffness (and hysteretic) part of K_X, plus
    /// the first moment of the side walls' radiation, `iω (E/2) C_X,walls`
    /// ([`wall_coupling`], soil.md §3.3).
    pub coupling_x_ry: C64,
    /// K[Y, RX] = K[RX, Y]: the same for Y, with the sign of the right-hand rule (−).
    pub coupling_y_rx: C64,
    /// a0 = ωB/Vs.
    pub a0: f64,
    /// Validity and information flags (`FLAG_*`).
    pub flags: u32,
}

/// Pais & Kausel impedance for half-length `l` ≥ half-width `b` and embedment `e` (m).
///
/// The soil must be valid ([`super::Soil::validate`]). Errors: `l < b` or non-positive
/// sizes (the caller maps the patch so that `l ≥ b`, soil.md §5), `e < 0`, `ω < 0`.
pub fn impedance(
    soil: &super::Soil,
    l: f64,
    b: f64,
    e: f64,
    omega_rad_s: f64,
) -> Result<FoundationImpedance> {
    if !(b.is_finite() && b > 0.0) {
        return Err(Error::invalid(Field::PatchBreadth, b));
    }
    if !(l.is_finite() && l >= b) {
        return Err(Error::invalid(Field::PatchLength, l));
    }
    if !(e.is_finite() && e >= 0.0) {
        return Err(Error::invalid(Field::PatchEmbedment, e));
    }
    if !(omega_rad_s.is_finite() && omega_rad_s >= 0.0) {
        return Err(Error::invalid(Field::Frequency, omega_rad_s));
    }
    let g = soil.shear_modulus_pa;
    let nu = soil.poisson_ratio;
    let vs = soil.shear_wave_velocity_m_s();
    let shape = Shape {
        lam: l / b,
        dlt: e / b,
    };
    let psi_raw = soil.wave_speed_ratio();
    let psi = psi(nu);
    let a0 = omega_rad_s * b / vs;

    let k0 = surface_static(shape.lam, nu);
    let eta = embedment_factors(shape);
    let kb: [f64; 6] = core::array::from_fn(|m| k0[m] * eta[m]);
    let (k, c) = dynamic_coefficients(shape, psi, a0, &kb);

    let scale = |m: usize| if m < 3 { g * b } else { g * b * b * b };
    let static_stiffness: [f64; 6] = core::array::from_fn(|m| kb[m] * scale(m));
    let beta = soil.hysteretic_damping;
    // K = K_s (k + i (a0 c + 2 β_s k)) (soil.md §3.4–3.5).
    let diagonal: [C64; 6] = core::array::from_fn(|m| {
        C64::new(
            static_stiffness[m] * k[m],
            static_stiffness[m] * (a0 * c[m] + 2.0 * beta * k[m]),
        )
    });
    let dashpot: [f64; 6] = core::array::from_fn(|m| static_stiffness[m] * c[m] * b / vs);

    let mut flags = 0;
    if shape.dlt > MAX_FITTED_EMBEDMENT_RATIO {
        flags |= FLAG_EMBEDMENT_EXTRAPOLATED;
    }
    if shape.lam > MAX_FITTED_ASPECT_RATIO {
        flags |= FLAG_ASPECT_EXTRAPOLATED;
    }
    if a0 > MAX_FITTED_A0 {
        flags |= FLAG_FREQUENCY_EXTRAPOLATED;
    }
    if psi_raw > PSI_CAP {
        flags |= FLAG_PSI_CAPPED;
    }
    let stiffness_part =
        |m: usize| C64::new(diagonal[m].re, static_stiffness[m] * 2.0 * beta * k[m]);
    let walls = wall_dashpot_brackets(shape, psi);
    let wall_radiation = |m: usize| g * b * a0 * walls[m];
    Ok(FoundationImpedance {
        diagonal,
        static_stiffness,
        dashpot,
        coupling_x_ry: wall_coupling(e, stiffness_part(X), wall_radiation(X)),
        coupling_y_rx: -wall_coupling(e, stiffness_part(Y), wall_radiation(Y)),
        a0,
        flags,
    })
}

//! Rule and reference hull-girder loads (statics.md §3–4): IACS UR S11 / ABS wave and
//! design still-water bending moments, the rule wave shear force, their distribution along
//! the length, and Paik & Pedersen's static grounding moment.

use crate::environment::Environment;
use crate::error::{positive, Field, Result};
use crate::hull::{Hull, MAX_STATIONS};
use crate::statics::distribution::Distribution;
use crate::statics::loads::{integrate, StillWaterLoads};

/// Flag: L outside 90–500 m, the range of the IACS/ABS C1 formula (the formula was
/// extrapolated, as the paper did for its 54 m barge).
pub const FLAG_LENGTH_OUT_OF_RANGE: u32 = 1;

/// IACS UR S11 / ABS 3-2-1/3.5 bending moments amidships, N·m (hogging positive).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RuleBending {
    /// Wave coefficient C1.
    pub c1: f64,
    /// Block coefficient used (not below 0.6).
    pub cb: f64,
    /// Wave hogging moment +190 C1 L² B Cb · 1e-3 kN·m.
    pub wave_hog: f64,
    /// Wave sagging moment −110 C1 L² B (Cb + 0.7) · 1e-3 kN·m.
    pub wave_sag: f64,
    /// Design still-water hogging moment C1 L² B (0.1225 − 0.015 Cb) kN·m.
    pub still_water_hog: f64,
    /// Design still-water sagging moment −0.065 C1 L² B (Cb + 0.7) kN·m.
    pub still_water_sag: f64,
    /// `FLAG_LENGTH_OUT_OF_RANGE`.
    pub flags: u32,
}

impl RuleBending {
    /// Design total sagging moment (still water + wave), N·m.
    pub fn total_sag(&self) -> f64 {
        self.wave_sag + self.still_water_sag
    }
    /// Design total hogging moment, N·m.
    pub fn total_hog(&self) -> f64 {
        self.wave_hog + self.still_water_hog
    }
}

/// The IACS wave coefficient C1 for L in metres (statics.md §4); outside 90–500 m the nearest
/// branch is extrapolated and flagged.
pub fn wave_coefficient(l: f64) -> (f64, u32) {
    let flag = if (90.0..=500.0).contains(&l) {
        0
    } else {
        FLAG_LENGTH_OUT_OF_RANGE
    };
    let c1 = if l <= 300.0 {
        10.75 - libm::pow(f64::max(300.0 - l, 0.0) / 100.0, 1.5)
    } else if l <= 350.0 {
        10.75
    } else {
        10.75 - libm::pow((l - 350.0) / 150.0, 1.5)
    };
    (c1, flag)
}

/// IACS UR S11 / ABS rule bending moments for length `l` (m), breadth `b` (m) and block
/// coefficient `cb`. SI inside; US units (LT·ft) are a conversion at the edge (the ABS k1 =
/// 1.026, k2 = 1.772 are exactly 110 and 190 converted, statics.md §4).
pub fn rule_bending(l: f64, b: f64, cb: f64) -> Result<RuleBending> {
    positive(Field::Length, l)?;
    positive(Field::SectionBeam, b)?;
    positive(Field::SectionArea, cb)?;
    let (c1, flags) = wave_coefficient(l);
    let cb = f64::max(cb, 0.6);
    let base = c1 * l * l * b; // kN·m per unit factor
    let r = RuleBending {
        c1,
        cb,
        wave_hog: 190.0 * base * cb * 1e-3 * 1e3,
        wave_sag: -110.0 * base * (cb + 0.7) * 1e-3 * 1e3,
        still_water_hog: base * (0.1225 - 0.015 * cb) * 1e3,
        still_water_sag: -0.065 * base * (cb + 0.7) * 1e3,
        flags,
    };
    crate::error::all_finite(
        [r.wave_hog, r.wave_sag, r.still_water_hog, r.still_water_sag],
        Field::Length,
        l,
    )?;
    Ok(r)
}

/// The rule's wave shear force scale, N: `30 C1 L B (C_b + 0.7) × 10⁻² kN` with L, B in m
/// and C_b not below 0.6 (IACS UR S11 §2.3.2; statics.md §4.1). The shear at a station is
/// this times [`wave_shear_distribution`].
pub fn wave_shear(l: f64, b: f64, cb: f64) -> Result<f64> {
    positive(Field::Length, l)?;
    positive(Field::SectionBeam, b)?;
    positive(Field::SectionArea, cb)?;
    let (c1, _) = wave_coefficient(l);
    let q = 30.0 * c1 * l * b * (f64::max(cb, 0.6) + 0.7) * 1e-2 * 1e3;
    crate::error::finite(Field::Length, q)
}

/// The rule's distribution of the wave bending moment along the length (IACS UR S11 §2.2.1;
/// statics.md §4.1): 0 at the AP and at the FP, 1 from 0.4 L to 0.65 L, linear between;
/// `xi` = (x − x_AP)/L, 0 outside [0, 1].
pub fn wave_moment_distribution(xi: f64) -> f64 {
    piecewise_linear(xi, &[(0.0, 0.0), (0.4, 1.0), (0.65, 1.0), (1.0, 0.0)])
}

/// The rule's distribution factors of the positive and negative wave shear force along the
/// length, (F1, F2) (IACS UR S11 §2.3.2; statics.md §4.1): 0 at both ends, 0.92 (F2) and
/// 0.92 κ (F1) from 0.2 L to 0.3 L, 0.7 from 0.4 L to 0.6 L, 1 (F1) and κ (F2) from 0.7 L to
/// 0.85 L, linear between, with κ = 190 C_b / (110 (C_b + 0.7)) and C_b not below 0.6.
pub fn wave_shear_distribution(xi: f64, cb: f64) -> (f64, f64) {
    let cb = f64::max(cb, 0.6);
    let kappa = 190.0 * cb / (110.0 * (cb + 0.7));
    let curve = |aft: f64, fwd: f64| {
        piecewise_linear(
            xi,
            &[
                (0.0, 0.0),
                (0.2, aft),
                (0.3, aft),
                (0.4, 0.7),
                (0.6, 0.7),
                (0.7, fwd),
                (0.85, fwd),
                (1.0, 0.0),
            ],
        )
    };
    (curve(0.92 * kappa, 1.0), curve(0.92, kappa))
}

/// The polyline through `points` (increasing x) at `x`; 0 outside them.
fn piecewise_linear(x: f64, points: &[(f64, f64)]) -> f64 {
    for w in points.windows(2) {
        if let [(x0, y0), (x1, y1)] = *w {
            if x >= x0 && x <= x1 && x1 > x0 {
                return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
            }
        }
    }
    0.0
}

/// Paik & Pedersen's static grounding moment (statics.md §3, as rebuilt there): a point
/// reaction at `x_g` for a vertical displacement `z` (m) of the grounding point, with the
/// lost buoyancy `ρ g b(x)(w0 + θ (x − x_F))` of the real waterplane at drafts (t_a, t_f)
/// (the free-floating state). Returns (stiffness k N/m, reaction R N, moments at stations).
pub fn paik_pedersen(
    hull: &Hull,
    env: &Environment,
    t_a: f64,
    t_f: f64,
    x_g: f64,
    z: f64,
) -> Result<(f64, f64, StillWaterLoads)> {
    let h = hull.hydrostatics(env, t_a, t_f)?;
    crate::error::finite(Field::ContactPosition, x_g)?;
    crate::error::finite(Field::Draft, z)?;
    let rho_g = env.water_density_kg_m3 * env.gravity_m_s2;
    let d = x_g - h.lcf;
    // k = ρg / (1/A_w + d²/I_L) (statics.md §3 item 1).
    let k = rho_g / (1.0 / h.waterplane_area + d * d / h.i_l);
    let r = k * z;
    let w0 = r / (rho_g * h.waterplane_area);
    let theta = r * d / (rho_g * h.i_l);
    let mut lin = [0.0; MAX_STATIONS];
    for (i, (l, x)) in lin.iter_mut().zip(hull.stations()).enumerate() {
        let b = hull.section_at(i, t_a, t_f).beam;
        *l = -rho_g * b * (w0 + theta * (x - h.lcf));
    }
    let con = [0.0; MAX_STATIONS];
    let loads = integrate(hull, &lin, &con, &Distribution::point(x_g, r), r);
    crate::error::all_finite(loads.moment.iter().copied().chain([k, r]), Field::Draft, z)?;
    Ok((k, r, loads))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::{ft_to_m, nm_to_long_ton_ft, nm_to_mnm};

    #[test]
    fn tanker_rule_values_of_the_paper() {
        // statics.md §4 / §7 items 6–7: −1716.40 MN·m (0.05 %), 1612.45 MN·m (0.3 %).
        let r = rule_bending(190.5, 29.26, 0.83).unwrap();
        assert!(
            (nm_to_mnm(r.wave_sag) / -1716.40 - 1.0).abs() < 5e-4,
            "{}",
            nm_to_mnm(r.wave_sag)
        );
        assert!(
            (nm_to_mnm(r.wave_hog) / 1612.45 - 1.0).abs() < 3e-3,
            "{}",
            nm_to_mnm(r.wave_hog)
        );
        assert!((r.c1 - 9.6042).abs() < 5e-5);
        // Still water: −1016.85 and 1125.24 MN·m (0.26 % offset, statics.md §4 table).
        assert!((nm_to_mnm(r.still_water_sag) / -1016.85 - 1.0).abs() < 3e-3);
        assert!((nm_to_mnm(r.still_water_hog) / 1125.24 - 1.0).abs() < 3e-3);
        assert_eq!(r.flags, 0);
    }

    #[test]
    fn barge_rule_value_needs_the_out_of_range_c1() {
        // −22216 LT·ft (paper) reproduced with C1 = 6.8915 extrapolated to L = 54 m: flagged.
        let r = rule_bending(ft_to_m(177.15), ft_to_m(59.06), 1.0).unwrap();
        assert!((r.c1 - 6.8915).abs() < 5e-4);
        assert!(
            (nm_to_long_ton_ft(r.wave_sag) / -22216.0 - 1.0).abs() < 5e-3,
            "{}",
            nm_to_long_ton_ft(r.wave_sag)
        );
        assert_eq!(r.flags, FLAG_LENGTH_OUT_OF_RANGE);
    }

    #[test]
    fn rule_distributions_have_their_plateaus_and_vanish_at_the_ends() {
        // statics.md §4.1: the moment's plateau 0.4–0.65 L, the shear's 0.7 amidships, and a
        // block coefficient of 0.6 making κ = 190·0.6/(110·1.3) = 0.797.
        assert_eq!(wave_moment_distribution(0.0), 0.0);
        assert_eq!(wave_moment_distribution(1.0), 0.0);
        assert_eq!(wave_moment_distribution(0.5), 1.0);
        assert!((wave_moment_distribution(0.2) - 0.5).abs() < 1e-15);
        assert!((wave_moment_distribution(0.825) - 0.5).abs() < 1e-15);
        assert_eq!(wave_moment_distribution(-0.1), 0.0);
        let kappa = 190.0 * 0.6 / (110.0 * 1.3);
        let (f1, f2) = wave_shear_distribution(0.25, 0.5);
        assert!((f1 - 0.92 * kappa).abs() < 1e-15 && (f2 - 0.92).abs() < 1e-15);
        let (f1, f2) = wave_shear_distribution(0.8, 0.6);
        assert!((f1 - 1.0).abs() < 1e-15 && (f2 - kappa).abs() < 1e-15);
        assert_eq!(wave_shear_distribution(0.5, 0.8), (0.7, 0.7));
        assert_eq!(wave_shear_distribution(1.0, 0.8), (0.0, 0.0));
        // The tanker (L 190.5 m, B 29.26 m, C_b 0.83): 30 C1 L B (C_b + 0.7) 10⁻² kN with
        // C1 = 9.6042 (the same C1 as its bending moments) is 24 572 kN.
        let q = wave_shear(190.5, 29.26, 0.83).unwrap();
        let hand = 30.0 * 9.6042 * 190.5 * 29.26 * 1.53 * 10.0;
        assert!((q / hand - 1.0).abs() < 1e-5, "{q} vs {hand}");
        assert!(wave_shear(-1.0, 29.26, 0.83).is_err());
    }

    #[test]
    fn paik_pedersen_box_oracles() {
        // Box: point load at the FP → max BM −(4/27) R L at 2/3 L; at midships +R L/8.
        let env = Environment::default();
        let hull = Hull::box_barge(60.0, 12.0, 6.0, 61).unwrap();
        let (k, r, m) = paik_pedersen(&hull, &env, 3.0, 3.0, 30.0, 0.5).unwrap();
        let rho_g = env.water_density_kg_m3 * env.gravity_m_s2;
        assert!((k / (rho_g * 12.0 * 60.0 / 4.0) - 1.0).abs() < 1e-12);
        let i = 40; // 2/3 of 60 stations from the AP
        assert!(
            (m.moment[i] / (-4.0 / 27.0 * r * 60.0) - 1.0).abs() < 1e-9,
            "{}",
            m.moment[i] / (r * 60.0)
        );
        assert_eq!(m.max_index, i);
        assert!(m.closure_shear.abs() < 1e-12 && m.closure_moment.abs() < 1e-12);
        let (_, r, m) = paik_pedersen(&hull, &env, 3.0, 3.0, 0.0, 0.5).unwrap();
        assert!((m.moment[30] / (r * 60.0 / 8.0) - 1.0).abs() < 1e-9);
        // Barge (statics.md §3 item 3): R at the FP, k = 74.7 LT/ft; z = 2.5 ft → 187 LT and
        // M_max = −4903 LT·ft.
        let barge = Hull::box_barge(ft_to_m(177.15), ft_to_m(59.06), ft_to_m(13.153), 61).unwrap();
        let t = ft_to_m(8.98);
        let (k, r, m) = paik_pedersen(&barge, &env, t, t, ft_to_m(88.575), ft_to_m(2.5)).unwrap();
        let k_lt_ft = crate::units::n_to_long_tons(k) * 0.3048;
        assert!((k_lt_ft / 74.7 - 1.0).abs() < 2e-3, "{k_lt_ft}");
        assert!((crate::units::n_to_long_tons(r) / 187.0 - 1.0).abs() < 3e-3);
        assert!((nm_to_long_ton_ft(m.max_moment()) / -4903.0 - 1.0).abs() < 3e-3);
    }
}

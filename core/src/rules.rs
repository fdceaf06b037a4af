//! Rule and reference bending moments (spec statics.md §3–4): IACS UR S11 / ABS wave and
//! design still-water bending moments, and Paik & Pedersen's static grounding moment.

use crate::environment::Environment;
use crate::error::{positive, Field, Result};
use crate::hull::{Hull, MAX_STATIONS};
use crate::statics::distribution::Distribution;
use crate::statics::loads::{integrate, SectionLoads};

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
) -> Result<(f64, f64, SectionLoads)> {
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

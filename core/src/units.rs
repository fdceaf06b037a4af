//! Unit conversions at the edges (conventions.md §2). Everything inside ssmlp is SI:
//! m, kg, s, N, rad, Pa. Each constant is the exact (or defining) value of one unit in SI.

/// International foot, m (exact, 1959 agreement).
pub const FOOT_M: f64 = 0.3048;
/// International inch, m (exact).
pub const INCH_M: f64 = 0.0254;
/// Avoirdupois pound mass, kg (exact).
pub const POUND_MASS_KG: f64 = 0.453_592_37;
/// Standard gravity, m/s² (exact, CGPM 1901); also the default `g` of [`crate::environment`].
pub const STANDARD_GRAVITY_M_S2: f64 = 9.806_65;
/// Pound force, N (exact: lb × g_n).
pub const POUND_FORCE_N: f64 = POUND_MASS_KG * STANDARD_GRAVITY_M_S2;
/// Kip (1000 lbf), N.
pub const KIP_N: f64 = 1000.0 * POUND_FORCE_N;
/// Long ton mass (2240 lb), kg.
pub const LONG_TON_MASS_KG: f64 = 2240.0 * POUND_MASS_KG;
/// Long ton force (2240 lbf), N.
pub const LONG_TON_FORCE_N: f64 = 2240.0 * POUND_FORCE_N;
/// Short ton force (2000 lbf), N.
pub const SHORT_TON_FORCE_N: f64 = 2000.0 * POUND_FORCE_N;
/// Metric tonne, kg.
pub const TONNE_KG: f64 = 1000.0;
/// One tonne-force (the metric salvor's pull), N: 1000 kg under standard gravity.
pub const TONNE_FORCE_N: f64 = TONNE_KG * STANDARD_GRAVITY_M_S2;
/// Long-ton-force foot (bending moment unit of the paper), N·m.
pub const LONG_TON_FOOT_NM: f64 = LONG_TON_FORCE_N * FOOT_M;
/// Kilonewton, N.
pub const KILONEWTON_N: f64 = 1.0e3;
/// Meganewton metre, N·m.
pub const MEGANEWTON_METRE_NM: f64 = 1.0e6;
/// Kip per square foot (ksf; the paper's Table 1 shear modulus unit), Pa.
pub const KIP_PER_SQUARE_FOOT_PA: f64 = KIP_N / (FOOT_M * FOOT_M);
/// Slug (lbf·s²/ft), kg.
pub const SLUG_KG: f64 = POUND_FORCE_N / FOOT_M;
/// kip·s²/ft⁴ (= 1000 slug/ft³; the paper's Table 1 density unit), kg/m³.
pub const KIP_S2_PER_FT4_KG_M3: f64 = KIP_N / (FOOT_M * FOOT_M * FOOT_M * FOOT_M);

/// Feet to metres.
pub fn ft_to_m(ft: f64) -> f64 {
    ft * FOOT_M
}
/// Metres to feet.
pub fn m_to_ft(m: f64) -> f64 {
    m / FOOT_M
}
/// Long tons (force) to newtons.
pub fn long_tons_to_n(lt: f64) -> f64 {
    lt * LONG_TON_FORCE_N
}
/// Newtons to long tons (force).
pub fn n_to_long_tons(n: f64) -> f64 {
    n / LONG_TON_FORCE_N
}
/// Newtons to short tons (force).
pub fn n_to_short_tons(n: f64) -> f64 {
    n / SHORT_TON_FORCE_N
}
/// Long tons (mass) to kilograms.
pub fn long_tons_to_kg(lt: f64) -> f64 {
    lt * LONG_TON_MASS_KG
}
/// Kilograms to long tons (mass).
pub fn kg_to_long_tons(kg: f64) -> f64 {
    kg / LONG_TON_MASS_KG
}
/// Tonnes to kilograms.
pub fn tonnes_to_kg(t: f64) -> f64 {
    t * TONNE_KG
}
/// Kilograms to tonnes.
pub fn kg_to_tonnes(kg: f64) -> f64 {
    kg / TONNE_KG
}
/// N·m to long-ton-feet.
pub fn nm_to_long_ton_ft(nm: f64) -> f64 {
    nm / LONG_TON_FOOT_NM
}
/// Long-ton-feet to N·m.
pub fn long_ton_ft_to_nm(ltft: f64) -> f64 {
    ltft * LONG_TON_FOOT_NM
}
/// Newtons to kilonewtons.
pub fn n_to_kn(n: f64) -> f64 {
    n / KILONEWTON_N
}
/// Kilonewtons to newtons.
pub fn kn_to_n(kn: f64) -> f64 {
    kn * KILONEWTON_N
}
/// N·m to MN·m.
pub fn nm_to_mnm(nm: f64) -> f64 {
    nm / MEGANEWTON_METRE_NM
}
/// MN·m to N·m.
pub fn mnm_to_nm(mnm: f64) -> f64 {
    mnm * MEGANEWTON_METRE_NM
}
/// Newtons to kips.
pub fn n_to_kip(n: f64) -> f64 {
    n / KIP_N
}
/// Kips to newtons.
pub fn kip_to_n(kip: f64) -> f64 {
    kip * KIP_N
}
/// Kip per square foot to pascals.
pub fn ksf_to_pa(ksf: f64) -> f64 {
    ksf * KIP_PER_SQUARE_FOOT_PA
}
/// kip·s²/ft⁴ to kg/m³.
pub fn kip_s2_ft4_to_kg_m3(d: f64) -> f64 {
    d * KIP_S2_PER_FT4_KG_M3
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    // The printed conversion values (conventions.md §2), at their printed precision.
    #[test]
    fn printed_values_of_the_spec() {
        assert_relative_eq!(LONG_TON_MASS_KG, 1_016.046_908_8, max_relative = 1e-12);
        assert_relative_eq!(LONG_TON_FORCE_N, 9_964.016_42, max_relative = 1e-9);
        assert_relative_eq!(SHORT_TON_FORCE_N, 8896.44, max_relative = 1e-6);
        assert_relative_eq!(LONG_TON_FOOT_NM, 3037.032, max_relative = 1e-6);
    }

    // Table 1 of the paper in SI (reference/soil.md §0): clay rho = 2082.1 kg/m³, G = 7.5651e7 Pa.
    #[test]
    fn paper_soil_units() {
        assert_relative_eq!(kip_s2_ft4_to_kg_m3(4.04e-3), 2082.1, max_relative = 5e-5);
        assert_relative_eq!(ksf_to_pa(1580.0), 7.5651e7, max_relative = 5e-5);
    }

    #[test]
    fn round_trips() {
        for v in [0.0, 1.0, -3.5, 1.0e6] {
            assert_relative_eq!(m_to_ft(ft_to_m(v)), v, max_relative = 1e-15);
            assert_relative_eq!(n_to_long_tons(long_tons_to_n(v)), v, max_relative = 1e-15);
            assert_relative_eq!(
                nm_to_long_ton_ft(long_ton_ft_to_nm(v)),
                v,
                max_relative = 1e-15
            );
            assert_relative_eq!(n_to_kn(kn_to_n(v)), v, max_relative = 1e-15);
            assert_relative_eq!(nm_to_mnm(mnm_to_nm(v)), v, max_relative = 1e-15);
            assert_relative_eq!(kg_to_long_tons(long_tons_to_kg(v)), v, max_relative = 1e-15);
            assert_relative_eq!(kg_to_tonnes(tonnes_to_kg(v)), v, max_relative = 1e-15);
            assert_relative_eq!(n_to_kip(kip_to_n(v)), v, max_relative = 1e-15);
        }
        assert_relative_eq!(
            n_to_short_tons(SHORT_TON_FORCE_N),
            1.0,
            max_relative = 1e-15
        );
    }
}

//! Unit conversions for C callers (conventions.md §2): the same values as
//! `ssmlp_core::units`, checked equal at compile time, so the header has one source.

use ssmlp_core::units;

/// International foot, m.
pub const SSMLP_FOOT_M: f64 = 0.3048;
/// Kip (1000 lbf), N.
pub const SSMLP_KIP_N: f64 = 4448.2216152605;
/// Long ton force (2240 lbf), N.
pub const SSMLP_LONG_TON_FORCE_N: f64 = 9964.01641818352;
/// Long ton mass (2240 lb), kg.
pub const SSMLP_LONG_TON_MASS_KG: f64 = 1016.0469088;
/// Short ton force (2000 lbf), N.
pub const SSMLP_SHORT_TON_FORCE_N: f64 = 8896.443230521;
/// Long-ton-force foot, N·m.
pub const SSMLP_LONG_TON_FOOT_NM: f64 = 3037.0322042623375;
/// Standard gravity, m/s².
pub const SSMLP_STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// Equal to within one unit in the last place (the header literals are the core's values
/// printed to 17 significant figures or fewer where exact).
const fn same(a: f64, b: f64) -> bool {
    let d = a - b;
    let d = if d < 0.0 { -d } else { d };
    d <= 2.0 * f64::EPSILON * b
}

const _: () = assert!(same(SSMLP_FOOT_M, units::FOOT_M));
const _: () = assert!(same(SSMLP_KIP_N, units::KIP_N));
const _: () = assert!(same(SSMLP_LONG_TON_FORCE_N, units::LONG_TON_FORCE_N));
const _: () = assert!(same(SSMLP_LONG_TON_MASS_KG, units::LONG_TON_MASS_KG));
const _: () = assert!(same(SSMLP_SHORT_TON_FORCE_N, units::SHORT_TON_FORCE_N));
const _: () = assert!(same(SSMLP_LONG_TON_FOOT_NM, units::LONG_TON_FOOT_NM));
const _: () = assert!(same(
    SSMLP_STANDARD_GRAVITY_M_S2,
    units::STANDARD_GRAVITY_M_S2
));

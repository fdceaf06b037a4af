//! The statics C ABI against the core and the paper's numbers: tide table, refloat level,
//! lightering, stability, freeing force, rule and Paik–Pedersen moments, errors.

// Every unsafe block below passes pointers to live locals of the right size, or NULL on purpose.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use ssmlp_ffi::*;
use std::ptr::{null, null_mut};

const FT: f64 = 0.3048;

fn barge() -> (Box<SsmlpHull>, Box<SsmlpLoading>, SsmlpEnvironment) {
    let (hull, loading) = common::abi_barge(41);
    (hull, loading, common::abi_env())
}

fn pinnacle(depth_ft: f64) -> SsmlpGrounding {
    SsmlpGrounding {
        scenario: SSMLP_GROUNDING_PINNACLE,
        observation: SSMLP_OBSERVED_DEPTHS,
        x1_m: 83.5 * FT,
        contact_length_m: 10.0 * FT,
        depth1_m: depth_ft * FT,
        ..Default::default()
    }
}

#[test]
fn tide_table_refloat_and_lightering() {
    let (hull, loading, env) = barge();
    let g = pinnacle(8.98 - 2.0);
    let rises = [0.0, 0.5 * FT, 1.0 * FT, 2.5 * FT];
    let mut r = [f64::NAN; 4];
    let mut refloat = 0.0;
    let mut d = SsmlpDiagnostics::default();
    let st = unsafe {
        ssmlp_tide_reaction(
            &*hull,
            &*loading,
            &env,
            &g,
            rises.as_ptr(),
            4,
            r.as_mut_ptr(),
            &mut refloat,
            &mut d,
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    // 2 ft below the free waterline at the contact: ~162 LT, refloat at a 2 ft rise, R
    // falling about linearly (statics.md §2.3: 81 LT per ft), 0 past refloat.
    let lt = SSMLP_LONG_TON_FORCE_N;
    assert!((r[0] / lt / 162.0 - 1.0).abs() < 0.03);
    assert!((refloat / FT - 2.0).abs() < 1e-6);
    assert!(r[1] < r[0] && r[2] < r[1] && r[3] == 0.0);
    assert!(((r[0] - r[1]) / lt / 0.5 - 81.5).abs() < 1.0);
    let mut delta = 0.0;
    let mut xn = 0.0;
    let ten = 10.0 * SSMLP_LONG_TON_MASS_KG;
    let st = unsafe {
        ssmlp_lightering_change(
            &*hull,
            &*loading,
            &env,
            &g,
            ten,
            0.0,
            &mut delta,
            &mut xn,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    assert!((delta / lt + 2.7).abs() < 0.15, "{}", delta / lt);
    assert!((xn / FT + 31.3).abs() < 0.2, "{}", xn / FT);
}

#[test]
fn equilibrium_loads_stability_and_freeing() {
    let (hull, loading, env) = barge();
    let g = SsmlpGrounding {
        scenario: SSMLP_GROUNDING_SHELF,
        observation: SSMLP_OBSERVED_DRAFTS,
        x1_m: 78.575 * FT,
        x2_m: 88.575 * FT,
        draft_aft_m: 10.60 * FT,
        draft_fwd_m: 5.70 * FT,
        ..Default::default()
    };
    let mut eq = SsmlpEquilibrium::default();
    let mut d = SsmlpDiagnostics::default();
    assert_eq!(
        unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &env, &g, &mut eq, &mut d) },
        SsmlpStatus::Ok
    );
    assert!((eq.reaction_n / SSMLP_LONG_TON_FORCE_N / 247.0 - 1.0).abs() < 0.03);
    assert!(
        (eq.patch_breadth_m / FT - 59.06).abs() < 1e-9
            && (eq.patch_length_m / FT - 10.0).abs() < 1e-9
    );
    // Buffers: too small gives the needed length and writes nothing.
    let mut shear = [0.0; 64];
    let mut moment = [7.0; 64];
    let mut n = 0usize;
    let st = unsafe {
        ssmlp_still_water_loads(
            &*hull,
            &*loading,
            &env,
            &eq,
            shear.as_mut_ptr(),
            moment.as_mut_ptr(),
            10,
            &mut n,
            null_mut(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!((st, n), (SsmlpStatus::BufferTooSmall, 41));
    assert!(moment.iter().all(|m| *m == 7.0));
    let mut closure = [1.0; 2];
    let st = unsafe {
        ssmlp_still_water_loads(
            &*hull,
            &*loading,
            &env,
            &eq,
            shear.as_mut_ptr(),
            moment.as_mut_ptr(),
            64,
            &mut n,
            closure.as_mut_ptr(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    assert!(closure[0].abs() < 1e-9 && closure[1].abs() < 1e-9 && moment[0] == 0.0);
    let mut s = SsmlpStabilityAground::default();
    assert_eq!(
        unsafe { ssmlp_stability_aground(&eq, 6.58 * FT, &mut s, std::ptr::null_mut()) },
        SsmlpStatus::Ok
    );
    assert!(s.kg_virtual_m > 6.58 * FT && s.gm_virtual_m < eq.hydro.km_t_m - 6.58 * FT);
    let mut f = SsmlpFreeingForce::default();
    let st = unsafe {
        ssmlp_freeing_force(
            247.0 * SSMLP_LONG_TON_FORCE_N,
            SSMLP_BOTTOM_SAND,
            0.3,
            0.0,
            0.0,
            0.0,
            &mut f,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    assert!((f.total_lt - 74.1).abs() < 0.05 && (f.total_short_tons - 83.0).abs() < 0.05);
    assert_eq!(
        unsafe { ssmlp_freeing_force(1.0, 9, 0.3, 0.0, 0.0, 0.0, &mut f, std::ptr::null_mut()) },
        SsmlpStatus::InvalidBottomKind
    );
    let mut rb = SsmlpRuleBending::default();
    assert_eq!(
        unsafe { ssmlp_rule_bending(190.5, 29.26, 0.83, &mut rb, std::ptr::null_mut()) },
        SsmlpStatus::Ok
    );
    assert!((rb.wave_sag_nm / 1e6 / -1716.40 - 1.0).abs() < 5e-4 && rb.flags == 0);
    let mut pp = [0.0; 64];
    let mut r = 0.0;
    let st = unsafe {
        ssmlp_paik_pedersen(
            &*hull,
            &env,
            8.98 * FT,
            8.98 * FT,
            88.575 * FT,
            2.5 * FT,
            pp.as_mut_ptr(),
            64,
            &mut n,
            &mut r,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let max = pp
        .iter()
        .fold(0.0f64, |m, v| if v.abs() > m.abs() { *v } else { m });
    assert!((max / SSMLP_LONG_TON_FOOT_NM / -4903.0 - 1.0).abs() < 5e-3);
}

#[test]
fn statics_errors_are_named() {
    let (hull, loading, env) = barge();
    let mut eq = SsmlpEquilibrium::default();
    let mut d = SsmlpDiagnostics::default();
    let bad = SsmlpGrounding {
        scenario: 7,
        ..pinnacle(7.0)
    };
    assert_eq!(
        unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &env, &bad, &mut eq, &mut d) },
        SsmlpStatus::InvalidScenario
    );
    let off = SsmlpGrounding {
        x1_m: 500.0,
        ..pinnacle(7.0)
    };
    assert_eq!(
        unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &env, &off, &mut eq, &mut d) },
        SsmlpStatus::InvalidContactPosition
    );
    let deep = pinnacle(12.0); // below the free waterline: afloat
    assert_eq!(
        unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &env, &deep, &mut eq, &mut d) },
        SsmlpStatus::NotAground
    );
    let wrong = SsmlpGrounding {
        scenario: SSMLP_GROUNDING_SHELF,
        observation: SSMLP_OBSERVED_DRAFTS,
        x1_m: 78.575 * FT,
        x2_m: 88.575 * FT,
        draft_aft_m: 7.0 * FT,
        draft_fwd_m: 8.0 * FT,
        ..Default::default()
    };
    let st = unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &env, &wrong, &mut eq, &mut d) };
    assert_eq!(st, SsmlpStatus::ReactionOutsideContact);
    assert!(
        d.value < 78.575 * FT,
        "diagnostics carry the centre: {}",
        d.value
    );
    assert_eq!(
        unsafe { ssmlp_ground_equilibrium(null(), &*loading, &env, &wrong, &mut eq, &mut d) },
        SsmlpStatus::NullArgument
    );
    assert_eq!(d.arg_index, 1);
    // Hull from arrays: out-of-order stations are named with their index.
    let x = [0.0, 10.0, 5.0];
    let np = [2usize, 2, 2];
    let z = [0.0, 5.0, 0.0, 5.0, 0.0, 5.0];
    let y = [3.0; 6];
    let mut h: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
    let st = unsafe {
        ssmlp_hull_from_arrays(
            x.as_ptr(),
            np.as_ptr(),
            3,
            z.as_ptr(),
            y.as_ptr(),
            0.0,
            5.0,
            5.0,
            &mut *h,
            &mut d,
        )
    };
    assert_eq!(
        (st, d.arg_index, d.index),
        (SsmlpStatus::InvalidStationPosition, 1, 2)
    );
    let st = unsafe { ssmlp_hull_box(10.0, 2.0, 1.0, 1000, &mut *h, std::ptr::null_mut()) };
    assert_eq!(st, SsmlpStatus::InvalidCount);
}

#[test]
fn sections_and_the_free_waterline_through_the_abi() {
    let (hull, loading, env) = barge();
    let mut s = SsmlpSectionShape {
        beam_m: 0.0,
        draft_m: 0.0,
        area_m2: 0.0,
    };
    assert_eq!(
        unsafe { ssmlp_hull_section(&*hull, 20, 8.98 * FT, &mut s, std::ptr::null_mut()) },
        SsmlpStatus::Ok
    );
    assert!((s.beam_m / FT - 59.06).abs() < 1e-9 && (s.draft_m / FT - 8.98).abs() < 1e-9);
    assert!((s.area_m2 - 59.06 * 8.98 * FT * FT).abs() < 1e-9);
    assert_eq!(
        unsafe { ssmlp_hull_section(&*hull, 20, -1.0, &mut s, std::ptr::null_mut()) },
        SsmlpStatus::Ok
    );
    assert_eq!((s.beam_m, s.draft_m, s.area_m2), (0.0, 0.0, 0.0));
    assert_eq!(
        unsafe { ssmlp_hull_section(&*hull, 41, 1.0, &mut s, std::ptr::null_mut()) },
        SsmlpStatus::InvalidCount
    );
    let (mut ta, mut tf) = (0.0, 0.0);
    assert_eq!(
        unsafe {
            ssmlp_free_floating(
                &*hull,
                &*loading,
                &env,
                &mut ta,
                &mut tf,
                std::ptr::null_mut(),
            )
        },
        SsmlpStatus::Ok
    );
    // The loading is the displacement at 8.98 ft level: it floats there.
    assert!(
        (ta / FT - 8.98).abs() < 1e-9 && (tf / FT - 8.98).abs() < 1e-9,
        "{} {}",
        ta / FT,
        tf / FT
    );
}

//! The right code and the right argument: each bad field gets its own negative status, and
//! `SsmlpDiagnostics.arg_index` names the parameter it came from (its 1-based position in
//! the prototype): a bad hull is the hull's (not the loading's), each of the freeing
//! force's fields has its own code (and μ = NaN is refused, not read as "typical"), each
//! argument of Hs-at-design is named, a bad tide rise is argument 5 at its index, a bad
//! motion is the responses' argument (not the frequencies'), and unknown spectrum,
//! statistic and bottom codes have their own codes.

// Every unsafe block below passes pointers to live locals of the right size, or NULL on purpose.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::abi_env as env;
use ssmlp_ffi::*;
use std::ptr::{null, null_mut};

const FT: f64 = 0.3048;

/// The status and the argument position a call reported.
fn named(what: &str, got: (SsmlpStatus, &SsmlpDiagnostics), status: SsmlpStatus, arg: u32) {
    assert_eq!(got.0, status, "{what}: status");
    assert_eq!(got.1.arg_index, arg, "{what}: argument");
}

#[test]
fn freeing_force_names_each_field() {
    let mut out = SsmlpFreeingForce::default();
    let call = |r: f64, b: i32, mu: f64, s: f64, su: f64, a: f64, out: &mut SsmlpFreeingForce| unsafe {
        ssmlp_freeing_force(r, b, mu, s, su, a, out, std::ptr::null_mut())
    };
    for (what, st, want) in [
        (
            "reaction",
            call(f64::NAN, 1, 0.0, 0.0, 0.0, 1.0, &mut out),
            SsmlpStatus::InvalidGroundReaction,
        ),
        (
            "bottom",
            call(1e6, 99, 0.0, 0.0, 0.0, 1.0, &mut out),
            SsmlpStatus::InvalidBottomKind,
        ),
        (
            "mu NaN",
            call(1e6, 1, f64::NAN, 0.0, 0.0, 1.0, &mut out),
            SsmlpStatus::InvalidFriction,
        ),
        (
            "slope",
            call(1e6, 1, 0.0, f64::NAN, 0.0, 1.0, &mut out),
            SsmlpStatus::InvalidBottomSlope,
        ),
        (
            "strength",
            call(1e6, 1, 0.0, 0.0, -1.0, 1.0, &mut out),
            SsmlpStatus::InvalidShearStrength,
        ),
        (
            "area",
            call(1e6, 1, 0.0, 0.0, 0.0, f64::NAN, &mut out),
            SsmlpStatus::InvalidContactArea,
        ),
    ] {
        assert_eq!(st, want, "{what}");
    }
    // μ = 0 asks for the bottom's typical value, documented.
    assert_eq!(call(1e6, 1, 0.0, 0.0, 0.0, 1.0, &mut out), SsmlpStatus::Ok);
    assert!(out.mu > 0.0);
}

#[test]
fn hs_at_design_names_each_argument() {
    let om = [0.3, 0.6, 0.9, 1.2];
    let rao = [1e6, 2e6, 1e6, 5e5];
    let sea = SsmlpSpectrum {
        kind: SSMLP_SPECTRUM_BRETSCHNEIDER,
        reserved: 0,
        hs_m: 2.0,
        period_s: 8.0,
        gamma: 3.3,
        wind_speed_m_s: 10.0,
    };
    let call =
        |sea: &SsmlpSpectrum, g: f64, dur: f64, stat: i32, still: f64, design: f64, hs_max: f64| {
            let (mut hs, mut found) = (0.0, 0u32);
            let mut d = SsmlpDiagnostics::default();
            let s = unsafe {
                ssmlp_hs_at_design(
                    om.as_ptr(),
                    rao.as_ptr(),
                    4,
                    sea,
                    g,
                    dur,
                    stat,
                    still,
                    design,
                    hs_max,
                    &mut hs,
                    &mut found,
                    &mut d,
                )
            };
            (s, d)
        };
    let ok = |s: SsmlpStatus| s == SsmlpStatus::Ok;
    let (s, _) = call(&sea, 9.81, 3600.0, 1, 1e6, 5e7, 20.0);
    assert!(ok(s), "{s:?}");
    let bad_sea = SsmlpSpectrum {
        hs_m: f64::NAN,
        ..sea
    };
    let unknown = SsmlpSpectrum { kind: 99, ..sea };
    for (what, (s, d), st, arg) in [
        (
            "spectrum hs",
            call(&bad_sea, 9.81, 3600.0, 1, 1e6, 5e7, 20.0),
            SsmlpStatus::InvalidWaveHeight,
            4,
        ),
        (
            "spectrum kind",
            call(&unknown, 9.81, 3600.0, 1, 1e6, 5e7, 20.0),
            SsmlpStatus::InvalidSpectrumKind,
            4,
        ),
        (
            "gravity",
            call(&sea, f64::NAN, 3600.0, 1, 1e6, 5e7, 20.0),
            SsmlpStatus::InvalidGravity,
            5,
        ),
        (
            "duration",
            call(&sea, 9.81, -1.0, 1, 1e6, 5e7, 20.0),
            SsmlpStatus::InvalidDuration,
            6,
        ),
        (
            "statistic",
            call(&sea, 9.81, 3600.0, 99, 1e6, 5e7, 20.0),
            SsmlpStatus::InvalidStatisticKind,
            7,
        ),
        (
            "still water",
            call(&sea, 9.81, 3600.0, 1, f64::NAN, 5e7, 20.0),
            SsmlpStatus::InvalidStillWaterValue,
            8,
        ),
        (
            "design",
            call(&sea, 9.81, 3600.0, 1, 1e6, 0.0, 20.0),
            SsmlpStatus::InvalidDesignValue,
            9,
        ),
        (
            "hs_max",
            call(&sea, 9.81, 3600.0, 1, 1e6, 5e7, -1.0),
            SsmlpStatus::InvalidWaveHeight,
            10,
        ),
    ] {
        named(what, (s, &d), st, arg);
    }
}

#[test]
fn conditions_blame_the_argument_that_is_wrong() {
    let (hull, loading) = common::abi_barge(21);
    let e = env();
    let t = 8.98 * FT;
    let mut bad_hull = *hull;
    bad_hull.x_m[4] = f64::NAN;
    let mut c: SsmlpCondition = unsafe { std::mem::zeroed() };
    let mut d = SsmlpDiagnostics::default();
    let s = unsafe { ssmlp_condition_floating(&bad_hull, &*loading, &e, t, t, &mut c, &mut d) };
    named(
        "floating, bad hull",
        (s, &d),
        SsmlpStatus::InvalidStationPosition,
        1,
    );
    let s = unsafe { ssmlp_condition_floating(&*hull, &*loading, &e, t, f64::NAN, &mut c, &mut d) };
    named(
        "floating, fwd draft",
        (s, &d),
        SsmlpStatus::InvalidHullDraft,
        5,
    );
    let mut bad_env = e;
    bad_env.gravity_m_s2 = -1.0;
    let s = unsafe { ssmlp_condition_floating(&*hull, &*loading, &bad_env, t, t, &mut c, &mut d) };
    named("floating, env", (s, &d), SsmlpStatus::InvalidGravity, 3);
    // Grounded: the equilibrium of the bow shelf, then a bad hull and a bad soil.
    let g = SsmlpGrounding {
        scenario: SSMLP_GROUNDING_SHELF,
        observation: SSMLP_OBSERVED_DRAFTS,
        x1_m: 78.575 * FT,
        x2_m: 88.575 * FT,
        draft_aft_m: 10.60 * FT,
        draft_fwd_m: 5.70 * FT,
        ..Default::default()
    };
    let mut q: SsmlpEquilibrium = unsafe { std::mem::zeroed() };
    assert_eq!(
        unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &e, &g, &mut q, null_mut()) },
        SsmlpStatus::Ok
    );
    let mut soil: SsmlpSoil = unsafe { std::mem::zeroed() };
    unsafe { ssmlp_soil_preset(SSMLP_SOIL_CLAY, &mut soil, std::ptr::null_mut()) };
    let s =
        unsafe { ssmlp_condition_grounded(&bad_hull, &*loading, &e, &q, &soil, &mut c, &mut d) };
    named(
        "grounded, bad hull",
        (s, &d),
        SsmlpStatus::InvalidStationPosition,
        1,
    );
    let mut bad_q = q;
    bad_q.reaction_x_m = f64::NAN;
    let s =
        unsafe { ssmlp_condition_grounded(&*hull, &*loading, &e, &bad_q, &soil, &mut c, &mut d) };
    assert_eq!(d.arg_index, 4, "grounded, bad equilibrium: {s:?}");
    let bad_soil = SsmlpSoil {
        poisson_ratio: 0.7,
        ..soil
    };
    let s =
        unsafe { ssmlp_condition_grounded(&*hull, &*loading, &e, &q, &bad_soil, &mut c, &mut d) };
    named(
        "grounded, soil",
        (s, &d),
        SsmlpStatus::InvalidPoissonRatio,
        5,
    );
    // The tide table: a NaN among the rises is argument 5, at its index.
    let rises = [0.0, 0.1, f64::NAN];
    let mut r = [0.0; 3];
    let s = unsafe {
        ssmlp_tide_reaction(
            &*hull,
            &*loading,
            &e,
            &g,
            rises.as_ptr(),
            3,
            r.as_mut_ptr(),
            null_mut(),
            &mut d,
        )
    };
    named("tide, rise", (s, &d), SsmlpStatus::InvalidHullDraft, 5);
    assert_eq!(d.index, 2);
    let s = unsafe {
        ssmlp_tide_reaction(
            &bad_hull,
            &*loading,
            &e,
            &g,
            rises.as_ptr(),
            2,
            r.as_mut_ptr(),
            null_mut(),
            &mut d,
        )
    };
    named(
        "tide, hull",
        (s, &d),
        SsmlpStatus::InvalidStationPosition,
        1,
    );
}

#[test]
fn wave_motion_and_loads_blame_the_response_they_were_given() {
    let (hull, loading) = common::abi_barge(21);
    let e = env();
    let t = 8.98 * FT;
    let mut c: SsmlpCondition = unsafe { std::mem::zeroed() };
    assert_eq!(
        unsafe { ssmlp_condition_floating(&*hull, &*loading, &e, t, t, &mut c, null_mut()) },
        SsmlpStatus::Ok
    );
    let mut ws: Box<SsmlpWaveWorkspace> = unsafe {
        let layout = std::alloc::Layout::new::<SsmlpWaveWorkspace>();
        Box::from_raw(std::alloc::alloc_zeroed(layout).cast())
    };
    assert_eq!(
        unsafe {
            ssmlp_wave_workspace_init(
                SSMLP_ABI_VERSION_MAJOR,
                std::mem::size_of::<SsmlpWaveWorkspace>(),
                &mut *ws,
                std::ptr::null_mut(),
            )
        },
        SsmlpStatus::Ok
    );
    let (om, mu) = ([0.7], [2.5]);
    let grid = SsmlpWaveGrid {
        omegas_rad_s: om.as_ptr(),
        n_omegas: 1,
        headings_rad: mu.as_ptr(),
        n_headings: 1,
    };
    let mut hy: Vec<SsmlpHydrodynamics> = vec![unsafe { std::mem::zeroed() }; 1];
    let mut len = 0usize;
    let mut d = SsmlpDiagnostics::default();
    let s = unsafe {
        ssmlp_wave_hydrodynamics(
            &*hull,
            &c,
            &grid,
            &mut *ws,
            hy.as_mut_ptr(),
            1,
            &mut len,
            null(),
            &mut d,
        )
    };
    assert_eq!(s, SsmlpStatus::Ok);
    let mut rs: Vec<SsmlpResponse> = vec![unsafe { std::mem::zeroed() }; 1];
    let s = unsafe {
        ssmlp_wave_responses(
            &*hull,
            &c,
            &grid,
            hy.as_ptr(),
            rs.as_mut_ptr(),
            1,
            &mut len,
            &mut d,
        )
    };
    assert_eq!(s, SsmlpStatus::Ok);
    // The condition's extra terms (hydrodynamics.md §4.1) reach the motions, and a bad entry
    // is named: the condition (argument 2) and the entry row*6+col.
    for (v, expected) in [
        (f64::NAN, SsmlpStatus::InvalidExtraStiffness),
        (5e6, SsmlpStatus::Ok),
    ] {
        let mut c2 = c;
        c2.extra_stiffness[2][3] = v;
        let mut r2: Vec<SsmlpResponse> = vec![unsafe { std::mem::zeroed() }; 1];
        let s = unsafe {
            ssmlp_wave_responses(
                &*hull,
                &c2,
                &grid,
                hy.as_ptr(),
                r2.as_mut_ptr(),
                1,
                &mut len,
                &mut d,
            )
        };
        assert_eq!(s, expected);
        if s == SsmlpStatus::Ok {
            let (a, b) = (r2[0].motion[2], rs[0].motion[2]);
            assert!(((a.re - b.re).hypot(a.im - b.im)) > 1e-3 * b.re.hypot(b.im));
        } else {
            assert_eq!((d.arg_index, d.index), (2, 15));
        }
    }
    let mut c2 = c;
    c2.extra_damping[0][0] = f64::INFINITY;
    let s = unsafe {
        ssmlp_wave_hydrodynamics(
            &*hull,
            &c2,
            &grid,
            &mut *ws,
            hy.as_mut_ptr(),
            1,
            &mut len,
            null(),
            &mut d,
        )
    };
    assert_eq!(
        (s, d.arg_index, d.index),
        (SsmlpStatus::InvalidExtraDamping, 2, 0)
    );
    let mut bad = rs[0];
    bad.motion[2].re = f64::NAN;
    let mut m = [SsmlpComplex::default(); 6];
    let s = unsafe {
        ssmlp_wave_motion_at(
            &*hull,
            &c,
            &bad,
            0.0,
            0.0,
            2.0,
            m.as_mut_ptr(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(s, SsmlpStatus::InvalidMotion);
    let s = unsafe {
        ssmlp_wave_motion_at(
            &*hull,
            &c,
            &rs[0],
            f64::NAN,
            0.0,
            2.0,
            m.as_mut_ptr(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(s, SsmlpStatus::InvalidMotionPoint);
    let mut bad_hull = *hull;
    bad_hull.x_m[4] = f64::NAN;
    let s = unsafe {
        ssmlp_wave_motion_at(
            &bad_hull,
            &c,
            &rs[0],
            0.0,
            0.0,
            2.0,
            m.as_mut_ptr(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(s, SsmlpStatus::InvalidStationPosition);
    // The loads: a bad motion is the sweep's (argument 4), case 0.
    let mut loads: Vec<SsmlpSectionalLoads> = vec![unsafe { std::mem::zeroed() }; 1];
    let bad_rs = [bad];
    let no_record = SsmlpWaveRecord {
        strips: null_mut(),
        n_strips: 0,
        forces: null_mut(),
        n_forces: 0,
    };
    let bad_sweep = SsmlpWaveSweep {
        grid,
        hydro: hy.as_ptr(),
        responses: bad_rs.as_ptr(),
        record: no_record,
    };
    let sweep = SsmlpWaveSweep {
        responses: rs.as_ptr(),
        ..bad_sweep
    };
    let s = unsafe {
        ssmlp_wave_loads(
            &*hull,
            &*loading,
            &c,
            &bad_sweep,
            t,
            &mut *ws,
            loads.as_mut_ptr(),
            1,
            &mut len,
            &mut d,
        )
    };
    named("loads, motion", (s, &d), SsmlpStatus::InvalidMotion, 4);
    assert_eq!(d.index, 0, "loads, motion: the case");
    let s = unsafe {
        ssmlp_wave_loads(
            &bad_hull,
            &*loading,
            &c,
            &sweep,
            t,
            &mut *ws,
            loads.as_mut_ptr(),
            1,
            &mut len,
            &mut d,
        )
    };
    named(
        "loads, hull",
        (s, &d),
        SsmlpStatus::InvalidStationPosition,
        1,
    );
}

#[test]
fn an_unknown_spectrum_kind_has_its_own_code() {
    let sea = SsmlpSpectrum {
        kind: 42,
        reserved: 0,
        hs_m: 2.0,
        period_s: 8.0,
        gamma: 3.3,
        wind_speed_m_s: 10.0,
    };
    let mut v = 0.0;
    let s = unsafe {
        ssmlp_spectrum_density(
            &sea,
            std::ptr::null(),
            std::ptr::null(),
            0,
            0.8,
            9.81,
            &mut v,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(s, SsmlpStatus::InvalidSpectrumKind);
}

//! Never a NaN or an infinity behind `SSMLP_STATUS_OK`, and never a contact off the hull:
//! inputs that overflow or corrupt a result (NaN KG, zero weight, an overflowing weight, a
//! corrupt equilibrium, denormal gravity, contacts wider than the hull…) are refused with a
//! negative status naming the field, or give finite outputs, and a failure leaves the
//! outputs as they were.

// Every unsafe block below passes pointers to live locals of the right size, or NULL on purpose.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::abi_env as env;
use ssmlp_ffi::*;
use std::ptr::null_mut;

const FT: f64 = 0.3048;

fn shelf() -> SsmlpGrounding {
    SsmlpGrounding {
        scenario: SSMLP_GROUNDING_SHELF,
        observation: SSMLP_OBSERVED_DRAFTS,
        x1_m: 78.575 * FT,
        x2_m: 88.575 * FT,
        draft_aft_m: 10.60 * FT,
        draft_fwd_m: 5.70 * FT,
        ..Default::default()
    }
}

/// OK with finite values, or a negative (caller-error) status.
fn finite_or_refused(what: &str, status: SsmlpStatus, values: &[f64]) {
    if status == SsmlpStatus::Ok {
        assert!(
            values.iter().all(|v| v.is_finite()),
            "{what}: OK with {values:?}"
        );
    } else {
        assert!(
            (status as i32) < 0,
            "{what}: {status:?} is not a caller error"
        );
    }
}

#[test]
fn loading_add_item_refuses_what_it_cannot_add() {
    let (hull, loading) = common::abi_barge(41);
    let mut bad = *loading;
    bad.kg_m = f64::NAN;
    let mut out = *loading;
    let s = unsafe {
        ssmlp_loading_add_item(
            &*hull,
            &bad,
            1e5,
            -10.0,
            10.0,
            &mut out,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(s, SsmlpStatus::InvalidCentreOfGravity);
    assert_eq!(out, *loading, "outputs untouched on failure");
    for (a, b) in [(f64::NAN, 10.0), (-10.0, f64::NAN), (-1e3, 10.0)] {
        let s = unsafe {
            ssmlp_loading_add_item(&*hull, &*loading, 1e5, a, b, &mut out, std::ptr::null_mut())
        };
        assert!((s as i32) < 0, "x {a}..{b}: {s:?}");
    }
    let mut h = *hull;
    h.x_m[3] = f64::NAN;
    let s = unsafe {
        ssmlp_loading_add_item(
            &h,
            &*loading,
            1e5,
            -10.0,
            10.0,
            &mut out,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(s, SsmlpStatus::InvalidStationPosition);
    let s = unsafe {
        ssmlp_loading_add_item(
            &*hull,
            &*loading,
            1e308,
            -10.0,
            10.0,
            &mut out,
            std::ptr::null_mut(),
        )
    };
    finite_or_refused("add_item 1e308 kg", s, &out.mass_per_length_kg_m);
}

#[test]
fn section_transfer_roll_stays_finite() {
    let c = SsmlpSectionCoefficients {
        a22: 1e5,
        b22: 2e4,
        a24: 1e4,
        b24: 1e3,
        a44: 1e6,
        b44: 1e5,
        a33: 3e5,
        b33: 4e4,
        ..Default::default()
    };
    let mut nan_in = c;
    nan_in.a24 = f64::NAN;
    let mut inf_in = c;
    inf_in.b44 = f64::INFINITY;
    let mut nan_diag = c;
    nan_diag.energy_residual = f64::NAN;
    let cases = [
        (c, 1e200),
        (c, f64::MAX),
        (c, f64::NAN),
        (nan_in, 1.0),
        (inf_in, 1.0),
        (nan_diag, 1.0),
    ];
    for (c, z) in cases {
        let mut out = SsmlpSectionCoefficients::default();
        let s = unsafe { ssmlp_section_transfer_roll(&c, z, &mut out, std::ptr::null_mut()) };
        finite_or_refused(
            "transfer_roll",
            s,
            &[
                out.a22,
                out.a24,
                out.a44,
                out.b22,
                out.b24,
                out.b44,
                out.a33,
                out.b33,
                out.sigma_used,
                out.energy_residual,
            ],
        );
    }
}

#[test]
fn stability_aground_of_an_impossible_equilibrium_is_refused() {
    let (hull, loading) = common::abi_barge(41);
    let e = env();
    let mut q: SsmlpEquilibrium = unsafe { std::mem::zeroed() };
    let g = shelf();
    let s = unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &e, &g, &mut q, null_mut()) };
    assert_eq!(s, SsmlpStatus::Ok);
    for (w, r) in [
        (0.0, 0.0),
        (f64::NAN, 1e6),
        (1e6, 1e6),
        (1e6, 2e6),
        (1e6, f64::INFINITY),
    ] {
        let mut bad = q;
        bad.weight_n = w;
        bad.reaction_n = r;
        let mut out = SsmlpStabilityAground::default();
        let s = unsafe { ssmlp_stability_aground(&bad, 2.0, &mut out, std::ptr::null_mut()) };
        finite_or_refused(
            "stability_aground",
            s,
            &[
                out.kg_virtual_m,
                out.gm_virtual_m,
                out.gm_virtual_km_m,
                out.righting_per_rad_nm,
            ],
        );
    }
}

#[test]
fn lost_buoyancy_never_returns_a_non_finite_reaction() {
    let (hull, loading) = common::abi_barge(41);
    let e = env();
    let mut heavy = *loading;
    for m in heavy.mass_per_length_kg_m.iter_mut() {
        *m = 1.7e306;
    }
    let (mut r, mut x) = (0.0, 0.0);
    let s = unsafe {
        ssmlp_lost_buoyancy(
            &*hull,
            &heavy,
            &e,
            2.0,
            2.0,
            &mut r,
            &mut x,
            std::ptr::null_mut(),
        )
    };
    finite_or_refused("lost_buoyancy overflow", s, &[r, x]);
    // R exactly 0 (afloat at the loading's own drafts, by construction of the loading).
    let t = 8.98 * FT;
    let s = unsafe {
        ssmlp_lost_buoyancy(
            &*hull,
            &*loading,
            &e,
            t,
            t,
            &mut r,
            &mut x,
            std::ptr::null_mut(),
        )
    };
    finite_or_refused("lost_buoyancy at R = 0", s, &[r, x]);
}

#[test]
fn still_water_loads_refuse_a_corrupt_equilibrium() {
    let (hull, loading) = common::abi_barge(41);
    let e = env();
    let mut q: SsmlpEquilibrium = unsafe { std::mem::zeroed() };
    let g = shelf();
    assert_eq!(
        unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &e, &g, &mut q, null_mut()) },
        SsmlpStatus::Ok
    );
    for k in 0..6 {
        let mut bad = q;
        match k {
            0 => bad.line_q0_n_m = f64::NAN,
            1 => bad.point_n[0] = f64::INFINITY,
            2 => bad.hydro.draft_aft_m = f64::NAN,
            3 => bad.weight_n = f64::NAN,
            4 => bad.line_x1_m = f64::INFINITY,
            _ => bad.point_x_m[1] = f64::NAN,
        }
        let (mut v, mut m) = ([0.0; 64], [0.0; 64]);
        let (mut n, mut c) = (0usize, [0.0; 2]);
        let s = unsafe {
            ssmlp_still_water_loads(
                &*hull,
                &*loading,
                &e,
                &bad,
                v.as_mut_ptr(),
                m.as_mut_ptr(),
                64,
                &mut n,
                c.as_mut_ptr(),
                std::ptr::null_mut(),
            )
        };
        let mut all: Vec<f64> = v[..n.min(64)].to_vec();
        all.extend_from_slice(&m[..n.min(64)]);
        all.extend_from_slice(&c);
        finite_or_refused(&format!("still_water_loads corruption {k}"), s, &all);
    }
}

#[test]
fn ground_equilibrium_refuses_impossible_contacts() {
    let (hull, loading) = common::abi_barge(41);
    let e = env();
    let b = 59.06 * FT;
    for (what, g) in [
        (
            "NaN breadth",
            SsmlpGrounding {
                contact_breadth_m: f64::NAN,
                ..shelf()
            },
        ),
        (
            "infinite breadth",
            SsmlpGrounding {
                contact_breadth_m: f64::INFINITY,
                ..shelf()
            },
        ),
        (
            "negative breadth",
            SsmlpGrounding {
                contact_breadth_m: -1.0,
                ..shelf()
            },
        ),
        (
            "500 m on an 18 m barge",
            SsmlpGrounding {
                contact_breadth_m: 500.0,
                ..shelf()
            },
        ),
        (
            "wider than the hull",
            SsmlpGrounding {
                contact_breadth_m: 1.5 * b,
                ..shelf()
            },
        ),
        (
            "embedment of a penetrable shelf deeper than the hull",
            SsmlpGrounding {
                scenario: SSMLP_GROUNDING_PENETRABLE,
                embedment_m: 100.0,
                ..shelf()
            },
        ),
        (
            "a shelf 1 km forward",
            SsmlpGrounding {
                x1_m: 1000.0,
                x2_m: 1010.0,
                ..shelf()
            },
        ),
    ] {
        let mut out: SsmlpEquilibrium = unsafe { std::mem::zeroed() };
        out.weight_n = 42.0;
        let mut d = SsmlpDiagnostics::default();
        let s = unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &e, &g, &mut out, &mut d) };
        assert!((s as i32) < 0, "{what}: {s:?}");
        assert_eq!(d.arg_index, 4, "{what}: the grounding is argument 4");
        assert_eq!(out.weight_n, 42.0, "{what}: output touched");
    }
}

#[test]
fn section_coefficients_with_denormal_gravity_are_refused() {
    let mut e = env();
    e.gravity_m_s2 = 5e-324;
    let shape = SsmlpSectionShape {
        beam_m: 18.0,
        draft_m: 2.7,
        area_m2: 46.0,
    };
    let mut out = SsmlpSectionCoefficients::default();
    let mut checks = SsmlpSectionChecks::default();
    let s = unsafe {
        ssmlp_section_coefficients(&e, &shape, 0.8, 0, &mut out, &mut checks, null_mut())
    };
    finite_or_refused(
        "section_coefficients_ex",
        s,
        &[
            out.a22,
            out.b22,
            out.a33,
            out.b33,
            out.a44,
            out.b44,
            out.a24,
            out.b24,
            out.energy_residual,
        ],
    );
}

#[test]
fn failures_leave_the_hull_alone_and_outputs_have_no_undefined_bytes() {
    // A failing hull constructor writes nothing.
    let mut h: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
    h.x_ap_m = 42.0;
    let s = unsafe {
        ssmlp_hull_ship_form(
            100.0,
            20.0,
            10.0,
            6.0,
            1.5,
            0.8,
            0.98,
            21,
            &mut *h,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(s, SsmlpStatus::InvalidArea);
    assert_eq!(h.x_ap_m, 42.0, "ship_form wrote before failing");
    let s = unsafe { ssmlp_hull_box(100.0, -20.0, 10.0, 21, &mut *h, std::ptr::null_mut()) };
    assert!((s as i32) < 0);
    assert_eq!(h.x_ap_m, 42.0, "hull_box wrote before failing");
    // Every byte of an output is written: the explicit padding fields come back 0 from a
    // buffer filled with 0xAA (callers that checksum or memcmp results see no garbage).
    let (hull, loading) = common::abi_barge(41);
    let e = env();
    let mut q: SsmlpEquilibrium = unsafe { std::mem::zeroed() };
    unsafe { std::ptr::write_bytes(&mut q, 0xAA, 1) };
    let mut d: SsmlpDiagnostics = unsafe { std::mem::zeroed() };
    unsafe { std::ptr::write_bytes(&mut d, 0xAA, 1) };
    let g = shelf();
    let s = unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &e, &g, &mut q, &mut d) };
    assert_eq!(s, SsmlpStatus::Ok);
    assert_eq!((q.reserved, d.reserved), (0, 0));
    let mut h2: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
    unsafe { std::ptr::write_bytes(&mut *h2, 0xAA, 1) };
    assert_eq!(
        unsafe { ssmlp_hull_box(50.0, 10.0, 4.0, 11, &mut *h2, std::ptr::null_mut()) },
        SsmlpStatus::Ok
    );
    assert_eq!(h2.reserved, 0);
}

//! Counts that cannot describe the caller's arrays are refused before any slice is made:
//! `SIZE_MAX` (and any count whose byte size passes `isize::MAX`) gives
//! `SSMLP_STATUS_INVALID_COUNT` naming the count's 1-based position and value, for every
//! entry point that takes a count; the surge functions also refuse fewer than 2 and more
//! than `SSMLP_MAX_STATIONS` stations. The arrays passed are real and short, so a function
//! that trusted the count would read past them.

// Every unsafe block passes pointers to live locals (short on purpose) or NULL.
#![allow(clippy::undocumented_unsafe_blocks)]

use ssmlp_ffi::*;
use std::ptr::{null, null_mut};

fn refused(what: &str, status: SsmlpStatus, diag: &SsmlpDiagnostics, position: u32, n: usize) {
    assert_eq!(status, SsmlpStatus::InvalidCount, "{what}: status");
    assert_eq!(diag.arg_index, position, "{what}: argument position");
    assert_eq!(diag.value, n as f64, "{what}: value");
}

fn diag() -> SsmlpDiagnostics {
    SsmlpDiagnostics {
        reserved: 0,
        status: 0,
        arg_index: 0,
        index: 0,
        value: 0.0,
    }
}

fn env() -> SsmlpEnvironment {
    let mut e = std::mem::MaybeUninit::<SsmlpEnvironment>::uninit();
    assert_eq!(
        unsafe { ssmlp_environment_default(e.as_mut_ptr(), std::ptr::null_mut()) },
        SsmlpStatus::Ok
    );
    unsafe { e.assume_init() }
}

#[test]
fn absurd_counts_are_refused_before_a_slice_is_made() {
    let four = [0.5f64, 1.0, 1.5, 2.0];
    let sea = SsmlpSpectrum {
        kind: SSMLP_SPECTRUM_TABULATED,
        reserved: 0,
        hs_m: 2.0,
        period_s: 8.0,
        gamma: 3.3,
        wind_speed_m_s: 10.0,
    };
    let mut stats = std::mem::MaybeUninit::<SsmlpStatistics>::uninit();
    for n in [usize::MAX, usize::MAX / 8 + 1, isize::MAX as usize] {
        let mut d = diag();
        let mut out = 0.0;
        let s = unsafe {
            ssmlp_spectrum_density(
                &sea,
                four.as_ptr(),
                four.as_ptr(),
                n,
                1.0,
                9.81,
                &mut out,
                std::ptr::null_mut(),
            )
        };
        assert_eq!(s, SsmlpStatus::InvalidCount, "spectrum_density {n}");
        let s = unsafe {
            ssmlp_response_statistics(
                four.as_ptr(),
                four.as_ptr(),
                n,
                &sea,
                four.as_ptr(),
                four.as_ptr(),
                4,
                9.81,
                3600.0,
                stats.as_mut_ptr(),
                &mut d,
            )
        };
        refused("response_statistics n", s, &d, 3, n);
        let s = unsafe {
            ssmlp_response_statistics(
                four.as_ptr(),
                four.as_ptr(),
                4,
                &sea,
                four.as_ptr(),
                four.as_ptr(),
                n,
                9.81,
                3600.0,
                stats.as_mut_ptr(),
                &mut d,
            )
        };
        refused("response_statistics table_len", s, &d, 7, n);
        let (mut hs, mut found) = (0.0, 0u32);
        let s = unsafe {
            ssmlp_hs_at_design(
                four.as_ptr(),
                four.as_ptr(),
                n,
                &sea,
                9.81,
                3600.0,
                0,
                0.0,
                1e9,
                20.0,
                &mut hs,
                &mut found,
                &mut d,
            )
        };
        refused("hs_at_design", s, &d, 3, n);
        let e = env();
        let shapes = [SsmlpSectionShape {
            beam_m: 10.0,
            draft_m: 3.0,
            area_m2: 28.0,
        }; 4];
        let mut c = SsmlpComplex::default();
        let s = unsafe {
            ssmlp_surge_excitation(
                &e,
                four.as_ptr(),
                shapes.as_ptr(),
                n,
                0.8,
                3.0,
                &mut c,
                &mut d,
            )
        };
        refused("surge_excitation", s, &d, 4, n);
        let mut b = 0.0;
        let s = unsafe {
            ssmlp_surge_damping(&e, four.as_ptr(), shapes.as_ptr(), n, 0.8, &mut b, &mut d)
        };
        refused("surge_damping", s, &d, 4, n);
        let mut x = [SsmlpComplex::default(); 6];
        let mut rc = 0.0;
        let s = unsafe { ssmlp_lu6_solve(null(), null(), n, x.as_mut_ptr(), &mut rc, &mut d) };
        refused("lu6_solve_many", s, &d, 3, n);
        let s = unsafe {
            ssmlp_tide_reaction(
                null(),
                null(),
                null(),
                null(),
                four.as_ptr(),
                n,
                null_mut(),
                null_mut(),
                &mut d,
            )
        };
        refused("tide_reaction", s, &d, 6, n);
        // A grid's counts are refused naming the argument that holds it and, as the index,
        // the count's place in the struct.
        let grid = SsmlpWaveGrid {
            omegas_rad_s: four.as_ptr(),
            n_omegas: n,
            headings_rad: four.as_ptr(),
            n_headings: 1,
        };
        let s = unsafe {
            ssmlp_wave_hydrodynamics(
                null(),
                null(),
                &grid,
                null_mut(),
                null_mut(),
                0,
                null_mut(),
                null(),
                &mut d,
            )
        };
        refused("wave_hydrodynamics n_omegas", s, &d, 3, n);
        assert_eq!(d.index, 1, "the member n_omegas");
        let grid = SsmlpWaveGrid {
            n_omegas: 4,
            ..grid
        };
        let s = unsafe {
            ssmlp_wave_responses(
                null(),
                null(),
                &grid,
                null(),
                null_mut(),
                n,
                null_mut(),
                &mut d,
            )
        };
        refused("wave_responses capacity", s, &d, 6, n);
    }
    // The surge integrals need 2 ..= SSMLP_MAX_STATIONS stations.
    let e = env();
    let x: Vec<f64> = (0..SSMLP_MAX_STATIONS + 1).map(|i| i as f64).collect();
    let shapes = vec![
        SsmlpSectionShape {
            beam_m: 10.0,
            draft_m: 3.0,
            area_m2: 28.0,
        };
        SSMLP_MAX_STATIONS + 1
    ];
    for n in [0, 1, SSMLP_MAX_STATIONS + 1] {
        let mut d = diag();
        let mut c = SsmlpComplex::default();
        let s = unsafe {
            ssmlp_surge_excitation(&e, x.as_ptr(), shapes.as_ptr(), n, 0.8, 3.0, &mut c, &mut d)
        };
        refused("surge_excitation stations", s, &d, 4, n);
        let mut b = 0.0;
        let s =
            unsafe { ssmlp_surge_damping(&e, x.as_ptr(), shapes.as_ptr(), n, 0.8, &mut b, &mut d) };
        refused("surge_damping stations", s, &d, 4, n);
    }
    // 2 and the capacity are fine.
    for n in [2, SSMLP_MAX_STATIONS] {
        let mut d = diag();
        let mut b = 0.0;
        let s =
            unsafe { ssmlp_surge_damping(&e, x.as_ptr(), shapes.as_ptr(), n, 0.8, &mut b, &mut d) };
        assert_eq!(s, SsmlpStatus::Ok, "{n} stations");
    }
}

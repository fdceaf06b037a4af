//! No heap: a counting global allocator around the whole pipeline (soil, LU, section
//! coefficients, surge, hull, grounding, still-water loads, tide, rules, and the wave stage:
//! conditions, hydrodynamics, responses, motions, sectional loads, spectra and statistics)
//! called through the C ABI (c-abi.md §2 item 7).

// Every unsafe block below passes pointers to live locals of the right size.
#![allow(clippy::undocumented_unsafe_blocks)]

use ssmlp_ffi::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    /// Allocations made by this thread: the tests run in parallel threads, and one test's
    /// set-up must not count against another's measurement.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// This thread's allocation count.
fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // `try_with`: no panic during thread teardown; the const initialiser allocates nothing.
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

const FT: f64 = 0.3048;

/// Everything the C ABI offers so far, once; returns a checksum so nothing is optimised away.
fn workload(hull: &mut SsmlpHull, loading: &mut SsmlpLoading) -> f64 {
    let mut sum = 0.0;
    unsafe {
        let mut env = std::mem::zeroed::<SsmlpEnvironment>();
        ssmlp_environment_default(&mut env, std::ptr::null_mut());
        let mut soil = std::mem::zeroed::<SsmlpSoil>();
        assert_eq!(
            ssmlp_soil_preset(SSMLP_SOIL_CLAY, &mut soil, std::ptr::null_mut()),
            SsmlpStatus::Ok
        );
        let patch = SsmlpContactPatch {
            length_m: 3.048,
            breadth_m: 18.0,
            embedment_m: 0.3,
            x_m: 25.0,
            y_m: 0.0,
            z_m: -2.0,
        };
        let mut k = std::mem::zeroed::<SsmlpMat6>();
        assert_eq!(
            ssmlp_soil_impedance(
                &soil,
                &patch,
                1.0,
                &mut k,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::Ok
        );
        sum += k.m[2][2].re;
        let b = [SsmlpComplex { re: 1.0, im: 0.0 }; 6];
        let mut x = [SsmlpComplex::default(); 6];
        let mut a = k;
        for i in 0..6 {
            a.m[i][i].re += 1e9;
        }
        assert_eq!(
            ssmlp_lu6_solve(
                &a,
                b.as_ptr(),
                1,
                x.as_mut_ptr(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::Ok
        );
        sum += x[0].re;
        let shape = SsmlpSectionShape {
            beam_m: 18.0,
            draft_m: 2.737,
            area_m2: 49.3,
        };
        let mut c = SsmlpSectionCoefficients::default();
        assert_eq!(
            ssmlp_section_coefficients(
                &env,
                &shape,
                1.0,
                60,
                &mut c,
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::Ok
        );
        sum += c.a33;
        assert_eq!(
            ssmlp_hull_box(54.0, 18.0, 4.0, 41, hull, std::ptr::null_mut()),
            SsmlpStatus::Ok
        );
        let gyr = [6.3, 13.5, 13.5];
        assert_eq!(
            ssmlp_loading_displacement(
                hull,
                &env,
                2.737,
                2.737,
                1,
                2.0,
                gyr.as_ptr(),
                loading,
                std::ptr::null_mut()
            ),
            SsmlpStatus::Ok
        );
        let g = SsmlpGrounding {
            scenario: SSMLP_GROUNDING_SHELF,
            observation: SSMLP_OBSERVED_DRAFTS,
            x1_m: 24.0,
            x2_m: 27.0,
            draft_aft_m: 10.60 * FT,
            draft_fwd_m: 5.70 * FT,
            ..Default::default()
        };
        let mut eq = SsmlpEquilibrium::default();
        assert_eq!(
            ssmlp_ground_equilibrium(hull, loading, &env, &g, &mut eq, std::ptr::null_mut()),
            SsmlpStatus::Ok
        );
        let mut shear = [0.0; 64];
        let mut moment = [0.0; 64];
        let mut n = 0;
        assert_eq!(
            ssmlp_still_water_loads(
                hull,
                loading,
                &env,
                &eq,
                shear.as_mut_ptr(),
                moment.as_mut_ptr(),
                64,
                &mut n,
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::Ok
        );
        sum += moment[20];
        let rises = [0.0, 0.1];
        let mut r = [0.0; 2];
        let mut refloat = 0.0;
        assert_eq!(
            ssmlp_tide_reaction(
                hull,
                loading,
                &env,
                &g,
                rises.as_ptr(),
                2,
                r.as_mut_ptr(),
                &mut refloat,
                std::ptr::null_mut()
            ),
            SsmlpStatus::Ok
        );
        sum += r[1];
        let xs: [f64; 5] = [-27.0, -13.5, 0.0, 13.5, 27.0];
        let shapes = [shape; 5];
        let mut b11 = 0.0;
        assert_eq!(
            ssmlp_surge_damping(
                &env,
                xs.as_ptr(),
                shapes.as_ptr(),
                5,
                0.8,
                &mut b11,
                std::ptr::null_mut()
            ),
            SsmlpStatus::Ok
        );
        sum += b11;
        let mut rb = SsmlpRuleBending::default();
        assert_eq!(
            ssmlp_rule_bending(190.5, 29.26, 0.83, &mut rb, std::ptr::null_mut()),
            SsmlpStatus::Ok
        );
        sum += rb.wave_sag_nm;
    }
    sum
}

#[test]
fn the_pipeline_allocates_nothing() {
    // The hull and loading are caller-owned (boxed here, before counting starts).
    let mut hull: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
    let mut loading: Box<SsmlpLoading> = Box::new(unsafe { std::mem::zeroed() });
    let _warm = workload(&mut hull, &mut loading);
    let before = allocations();
    let sum = workload(&mut hull, &mut loading);
    let after = allocations();
    assert!(sum.is_finite());
    assert_eq!(
        after - before,
        0,
        "the core allocated {} times",
        after - before
    );
}

/// Caller-owned memory of the wave stage, allocated before counting starts.
struct WaveBuffers {
    ws: Box<SsmlpWaveWorkspace>,
    hydro: Vec<SsmlpHydrodynamics>,
    resp: Vec<SsmlpResponse>,
    loads: Vec<SsmlpSectionalLoads>,
    strips: Vec<SsmlpStripRecord>,
    forces: Vec<SsmlpStationForce>,
}

/// The wave stage through the C ABI once: condition from an equilibrium, hydrodynamics,
/// responses, a point's motion, sectional loads, spectra and statistics.
fn wave_workload(hull: &SsmlpHull, loading: &SsmlpLoading, b: &mut WaveBuffers) -> f64 {
    let mut sum = 0.0;
    unsafe {
        let mut env = std::mem::zeroed::<SsmlpEnvironment>();
        ssmlp_environment_default(&mut env, std::ptr::null_mut());
        let g = SsmlpGrounding {
            scenario: SSMLP_GROUNDING_SHELF,
            observation: SSMLP_OBSERVED_DRAFTS,
            x1_m: 24.0,
            x2_m: 27.0,
            draft_aft_m: 3.23,
            draft_fwd_m: 1.74,
            ..Default::default()
        };
        let mut eq = SsmlpEquilibrium::default();
        let null = std::ptr::null_mut();
        assert_eq!(
            ssmlp_ground_equilibrium(hull, loading, &env, &g, &mut eq, null),
            SsmlpStatus::Ok
        );
        let mut soil = std::mem::zeroed::<SsmlpSoil>();
        ssmlp_soil_preset(SSMLP_SOIL_SAND, &mut soil, std::ptr::null_mut());
        let mut cond = std::mem::zeroed::<SsmlpCondition>();
        assert_eq!(
            ssmlp_condition_grounded(hull, loading, &env, &eq, &soil, &mut cond, null),
            SsmlpStatus::Ok
        );
        let (om, mu) = ([0.5, 1.1], [0.0, 1.2]);
        let grid = SsmlpWaveGrid {
            omegas_rad_s: om.as_ptr(),
            n_omegas: 2,
            headings_rad: mu.as_ptr(),
            n_headings: 2,
        };
        let no_record = SsmlpWaveRecord {
            strips: std::ptr::null_mut(),
            n_strips: 0,
            forces: std::ptr::null_mut(),
            n_forces: 0,
        };
        let mut n = 0;
        assert_eq!(
            ssmlp_wave_hydrodynamics(
                hull,
                &cond,
                &grid,
                &mut *b.ws,
                b.hydro.as_mut_ptr(),
                4,
                &mut n,
                std::ptr::null(),
                null
            ),
            SsmlpStatus::Ok
        );
        assert_eq!(
            ssmlp_wave_responses(
                hull,
                &cond,
                &grid,
                b.hydro.as_ptr(),
                b.resp.as_mut_ptr(),
                4,
                &mut n,
                null
            ),
            SsmlpStatus::Ok
        );
        let mut at = [SsmlpComplex::default(); 6];
        assert_eq!(
            ssmlp_wave_motion_at(
                hull,
                &cond,
                &b.resp[0],
                0.0,
                0.0,
                2.0,
                at.as_mut_ptr(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::Ok
        );
        sum += at[2].re;
        assert_eq!(
            ssmlp_wave_loads(
                hull,
                loading,
                &cond,
                &SsmlpWaveSweep {
                    grid,
                    hydro: b.hydro.as_ptr(),
                    responses: b.resp.as_ptr(),
                    record: no_record,
                },
                2.7,
                &mut *b.ws,
                b.loads.as_mut_ptr(),
                4,
                &mut n,
                null
            ),
            SsmlpStatus::Ok
        );
        sum += b.loads[1].vertical_moment[20].re;
        // The recorded path: the sweep with its record, then the loads from it.
        let (mut ls, mut lf) = (0, 0);
        assert_eq!(
            ssmlp_wave_record_lengths(
                hull.n_stations as usize,
                2,
                2,
                &mut ls,
                &mut lf,
                std::ptr::null_mut()
            ),
            SsmlpStatus::Ok
        );
        assert_eq!(
            ssmlp_wave_hydrodynamics(
                hull,
                &cond,
                &grid,
                &mut *b.ws,
                b.hydro.as_mut_ptr(),
                4,
                &mut n,
                &SsmlpWaveRecord {
                    strips: b.strips.as_mut_ptr(),
                    n_strips: b.strips.len(),
                    forces: b.forces.as_mut_ptr(),
                    n_forces: b.forces.len(),
                },
                null
            ),
            SsmlpStatus::Ok
        );
        assert_eq!(
            ssmlp_wave_loads(
                hull,
                loading,
                &cond,
                &SsmlpWaveSweep {
                    grid,
                    hydro: b.hydro.as_ptr(),
                    responses: b.resp.as_ptr(),
                    record: SsmlpWaveRecord {
                        strips: b.strips.as_mut_ptr(),
                        n_strips: ls,
                        forces: b.forces.as_mut_ptr(),
                        n_forces: lf,
                    },
                },
                2.7,
                std::ptr::null_mut(),
                b.loads.as_mut_ptr(),
                4,
                &mut n,
                null
            ),
            SsmlpStatus::Ok
        );
        sum += b.loads[1].vertical_moment[20].re;
        let rao = [0.3, 1.0];
        let sea = SsmlpSpectrum {
            kind: SSMLP_SPECTRUM_JONSWAP,
            reserved: 0,
            hs_m: 2.0,
            period_s: 8.0,
            gamma: 3.3,
            wind_speed_m_s: 0.0,
        };
        let mut st = SsmlpStatistics::default();
        let p = std::ptr::null();
        assert_eq!(
            ssmlp_response_statistics(
                om.as_ptr(),
                rao.as_ptr(),
                2,
                &sea,
                p,
                p,
                0,
                9.81,
                10800.0,
                &mut st,
                null
            ),
            SsmlpStatus::Ok
        );
        sum += st.rms;
        let (mut hs, mut found) = (0.0, 0);
        assert_eq!(
            ssmlp_hs_at_design(
                om.as_ptr(),
                rao.as_ptr(),
                2,
                &sea,
                9.81,
                10800.0,
                SSMLP_STATISTIC_SIGNIFICANT,
                0.0,
                -1.0,
                30.0,
                &mut hs,
                &mut found,
                null
            ),
            SsmlpStatus::Ok
        );
        sum += hs;
        let mut d = 0.0;
        assert_eq!(
            ssmlp_spectrum_density(&sea, p, p, 0, 0.8, 9.81, &mut d, std::ptr::null_mut()),
            SsmlpStatus::Ok
        );
        sum += d;
    }
    sum
}

#[test]
fn the_wave_stage_allocates_nothing() {
    let mut hull: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
    let mut loading: Box<SsmlpLoading> = Box::new(unsafe { std::mem::zeroed() });
    let _ = workload(&mut hull, &mut loading); // fills the hull and loading
    let mut b = WaveBuffers {
        // Zeroed on the heap: the workspace (3.5 MB) is larger than a test thread's stack.
        ws: unsafe {
            let layout = std::alloc::Layout::new::<SsmlpWaveWorkspace>();
            let p = std::alloc::alloc_zeroed(layout).cast::<SsmlpWaveWorkspace>();
            assert!(!p.is_null());
            Box::from_raw(p)
        },
        hydro: vec![unsafe { std::mem::zeroed() }; 4],
        resp: vec![unsafe { std::mem::zeroed() }; 4],
        loads: vec![unsafe { std::mem::zeroed() }; 4],
        // Room for a record of up to 64 stations × 2 frequencies × 2 headings.
        strips: vec![SsmlpStripRecord::default(); 256],
        forces: vec![SsmlpStationForce::default(); 256],
    };
    let size = std::mem::size_of::<SsmlpWaveWorkspace>();
    assert_eq!(
        unsafe {
            ssmlp_wave_workspace_init(
                SSMLP_ABI_VERSION_MAJOR,
                size,
                &mut *b.ws,
                std::ptr::null_mut(),
            )
        },
        SsmlpStatus::Ok
    );
    let _warm = wave_workload(&hull, &loading, &mut b);
    let before = allocations();
    let sum = wave_workload(&hull, &loading, &mut b);
    let after = allocations();
    assert!(sum.is_finite());
    assert_eq!(
        after - before,
        0,
        "the wave stage allocated {} times",
        after - before
    );
}

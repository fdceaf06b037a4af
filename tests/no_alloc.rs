//! No heap: a counting global allocator around the whole pipeline that exists so far (soil,
//! LU, section coefficients, surge, hull, grounding, still-water loads, tide, rules) called
//! through the C ABI (abi.md §2 item 7, issue "Proof that it runs where it must" item 3).

// Every unsafe block below passes pointers to live locals of the right size.
#![allow(clippy::undocumented_unsafe_blocks)]

use ssmlp_ffi::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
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
        ssmlp_environment_default(&mut env);
        let mut soil = std::mem::zeroed::<SsmlpSoil>();
        assert_eq!(
            ssmlp_soil_preset(SSMLP_SOIL_CLAY, &mut soil),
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
            ssmlp_soil_impedance(&soil, &patch, 1.0, &mut k),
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
            ssmlp_lu6_solve(&a, b.as_ptr(), x.as_mut_ptr()),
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
            ssmlp_section_coefficients(&env, &shape, 1.0, 60, &mut c),
            SsmlpStatus::Ok
        );
        sum += c.a33;
        assert_eq!(ssmlp_hull_box(54.0, 18.0, 4.0, 41, hull), SsmlpStatus::Ok);
        let gyr = [6.3, 13.5, 13.5];
        assert_eq!(
            ssmlp_loading_displacement(hull, &env, 2.737, 2.737, 1, 2.0, gyr.as_ptr(), loading),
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
            ssmlp_rule_bending(190.5, 29.26, 0.83, &mut rb),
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
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let sum = workload(&mut hull, &mut loading);
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert!(sum.is_finite());
    assert_eq!(
        after - before,
        0,
        "the core allocated {} times",
        after - before
    );
}

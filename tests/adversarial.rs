//! A bounded, seeded fuzz of the C entry points (the part of the fuzzing CI runs): random and adversarial doubles (NaN, ±inf, subnormals, huge, tiny,
//! zero, negative) in every field, random hulls and patches, short buffers. The rules: no
//! crash or hang; a success never carries a NaN or infinity in its outputs; a failure leaves
//! the outputs untouched.

// Every unsafe block below passes pointers to live locals of the right size.
#![allow(clippy::undocumented_unsafe_blocks)]

use ssmlp::adversarial::Input;
use ssmlp_ffi::*;
use std::ptr::{null, null_mut};

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn mat_values(m: &SsmlpMat6) -> Vec<f64> {
    m.m.iter()
        .flat_map(|r| r.iter().flat_map(|c| [c.re, c.im]))
        .collect()
}

#[test]
fn soil_lu_and_sections_survive_adversarial_input() {
    let mut rng = Input::seeded(0x5eed);
    for _ in 0..3000 {
        let soil = SsmlpSoil {
            shear_modulus_pa: rng.value(1e6, 1e10),
            poisson_ratio: rng.value(-0.9, 0.499),
            density_kg_m3: rng.value(1000.0, 3000.0),
            hysteretic_damping: rng.value(0.0, 0.2),
        };
        let patch = SsmlpContactPatch {
            length_m: rng.value(0.1, 60.0),
            breadth_m: rng.value(0.1, 60.0),
            embedment_m: rng.value(0.0, 10.0),
            x_m: rng.value(-100.0, 100.0),
            y_m: rng.value(-10.0, 10.0),
            z_m: rng.value(-10.0, 10.0),
        };
        let omega = rng.value(0.0, 50.0);
        let sentinel = SsmlpMat6::default();
        let (mut out, mut base, mut flags) = (sentinel, sentinel, 0u32);
        let st = unsafe {
            ssmlp_soil_impedance(
                &soil,
                &patch,
                omega,
                &mut out,
                &mut base,
                &mut flags,
                null_mut(),
            )
        };
        if st == SsmlpStatus::Ok {
            assert!(
                finite(&mat_values(&out)) && finite(&mat_values(&base)),
                "{soil:?} {patch:?} {omega}"
            );
            let b = [SsmlpComplex {
                re: rng.value(-1.0, 1.0),
                im: 0.0,
            }; 6];
            let mut x = [SsmlpComplex { re: 7.0, im: 7.0 }; 6];
            let st = unsafe {
                ssmlp_lu6_solve(
                    &out,
                    b.as_ptr(),
                    1,
                    x.as_mut_ptr(),
                    std::ptr::null_mut(),
                    std::ptr::null_mut(),
                )
            };
            let xs: Vec<f64> = x.iter().flat_map(|c| [c.re, c.im]).collect();
            if st == SsmlpStatus::Ok {
                assert!(finite(&xs), "LU gave non-finite output for a finite system");
            } else {
                assert!(xs.iter().all(|v| *v == 7.0));
            }
        } else {
            assert_eq!(out, sentinel);
        }
    }
    let mut env = SsmlpEnvironment {
        water_density_kg_m3: 0.0,
        gravity_m_s2: 0.0,
        water_depth_m: 0.0,
    };
    unsafe { ssmlp_environment_default(&mut env, std::ptr::null_mut()) };
    for i in 0..600 {
        let e = if i % 10 == 0 {
            SsmlpEnvironment {
                water_density_kg_m3: rng.value(900.0, 1100.0),
                gravity_m_s2: rng.value(9.0, 10.0),
                water_depth_m: 0.0,
            }
        } else {
            env
        };
        let shape = SsmlpSectionShape {
            beam_m: rng.value(0.0, 40.0),
            draft_m: rng.value(0.0, 20.0),
            area_m2: rng.value(0.0, 800.0),
        };
        let omega = rng.value(0.01, 6.0);
        let n = (rng.u64() % 64) as usize;
        let sentinel = SsmlpSectionCoefficients {
            a33: 123.0,
            ..Default::default()
        };
        let mut c = sentinel;
        let st = unsafe {
            ssmlp_section_coefficients(&e, &shape, omega, n, &mut c, null_mut(), null_mut())
        };
        if st == SsmlpStatus::Ok {
            let v = [
                c.a22,
                c.b22,
                c.a24,
                c.b24,
                c.a44,
                c.b44,
                c.a33,
                c.b33,
                c.sigma_used,
                c.energy_residual,
            ];
            assert!(finite(&v), "{shape:?} ω {omega} N {n}: {c:?}");
        } else {
            assert_eq!(c, sentinel, "{st:?}");
        }
    }
}

#[test]
fn statics_survive_adversarial_input() {
    let mut rng = Input::seeded(0xfeed);
    let mut env = SsmlpEnvironment {
        water_density_kg_m3: 0.0,
        gravity_m_s2: 0.0,
        water_depth_m: 0.0,
    };
    unsafe { ssmlp_environment_default(&mut env, std::ptr::null_mut()) };
    let mut hull: Box<SsmlpHull> = Box::new(unsafe { std::mem::zeroed() });
    let mut loading: Box<SsmlpLoading> = Box::new(unsafe { std::mem::zeroed() });
    for _ in 0..400 {
        // A random hull from arrays (sometimes broken).
        let n = 2 + (rng.u64() % 20) as usize;
        let l = rng.value(10.0, 300.0);
        let x: Vec<f64> = (0..n)
            .map(|i| {
                -0.5 * l
                    + l * i as f64 / (n - 1) as f64
                    + if rng.u64() % 50 == 0 { f64::NAN } else { 0.0 }
            })
            .collect();
        let np: Vec<usize> = (0..n)
            .map(|_| if rng.u64() % 60 == 0 { 1 } else { 3 })
            .collect();
        let total: usize = np.iter().sum();
        let depth = rng.value(2.0, 30.0);
        let z: Vec<f64> = (0..total).map(|k| depth * (k % 3) as f64 / 2.0).collect();
        let y: Vec<f64> = (0..total).map(|_| rng.value(0.5, 25.0)).collect();
        let mut d = SsmlpDiagnostics::default();
        let st = unsafe {
            ssmlp_hull_from_arrays(
                x.as_ptr(),
                np.as_ptr(),
                n,
                z.as_ptr(),
                y.as_ptr(),
                x[0],
                x[n - 1],
                depth,
                &mut *hull,
                &mut d,
            )
        };
        if st != SsmlpStatus::Ok {
            continue;
        }
        let t = rng.value(0.1, depth);
        let gyr = [
            rng.value(1.0, 20.0),
            rng.value(1.0, 80.0),
            rng.value(1.0, 80.0),
        ];
        let st = unsafe {
            ssmlp_loading_displacement(
                &*hull,
                &env,
                t,
                t,
                (rng.u64() % 2) as i32,
                rng.value(0.5, depth),
                gyr.as_ptr(),
                &mut *loading,
                std::ptr::null_mut(),
            )
        };
        if st != SsmlpStatus::Ok {
            continue;
        }
        let mut h = SsmlpHydrostatics::default();
        if unsafe {
            ssmlp_hydrostatics(
                &*hull,
                &env,
                rng.value(0.0, depth),
                rng.value(0.0, depth),
                &mut h,
                std::ptr::null_mut(),
            )
        } == SsmlpStatus::Ok
        {
            assert!(finite(&[
                h.volume_m3,
                h.waterplane_area_m2,
                h.tpi_lt_per_in
            ]));
        }
        for _ in 0..4 {
            let scenario = (rng.u64() % 5) as i32;
            let observation = (rng.u64() % 3) as i32;
            let g = SsmlpGrounding {
                scenario,
                observation,
                x1_m: rng.value(-0.5 * l, 0.5 * l),
                x2_m: rng.value(-0.5 * l, 0.5 * l),
                contact_length_m: rng.value(0.1, 10.0),
                contact_breadth_m: rng.value(0.0, 30.0),
                embedment_m: rng.value(0.0, 3.0),
                draft_aft_m: rng.value(0.0, depth),
                draft_fwd_m: rng.value(0.0, depth),
                depth1_m: rng.value(0.0, depth),
                depth2_m: rng.value(0.0, depth),
            };
            let sentinel = SsmlpEquilibrium {
                reaction_n: -42.0,
                ..Default::default()
            };
            let mut eq = sentinel;
            let st =
                unsafe { ssmlp_ground_equilibrium(&*hull, &*loading, &env, &g, &mut eq, &mut d) };
            if st != SsmlpStatus::Ok {
                assert_eq!(eq, sentinel);
                continue;
            }
            assert!(
                eq.reaction_n > 0.0
                    && finite(&[
                        eq.reaction_x_m,
                        eq.hydro.volume_m3,
                        eq.line_q0_n_m,
                        eq.line_q1_n_m
                    ])
            );
            let mut shear = [0.0; 64];
            let mut moment = [0.0; 64];
            let mut len = 0;
            let cap = (rng.u64() % 70) as usize;
            let st = unsafe {
                ssmlp_still_water_loads(
                    &*hull,
                    &*loading,
                    &env,
                    &eq,
                    shear.as_mut_ptr(),
                    moment.as_mut_ptr(),
                    cap.min(64),
                    &mut len,
                    null_mut(),
                    std::ptr::null_mut(),
                )
            };
            if st == SsmlpStatus::Ok {
                assert!(finite(&moment[..len]) && finite(&shear[..len]));
            }
            let rises = [rng.value(-1.0, 1.0), rng.value(0.0, 5.0)];
            let mut r = [9.0; 2];
            if unsafe {
                ssmlp_tide_reaction(
                    &*hull,
                    &*loading,
                    &env,
                    &g,
                    rises.as_ptr(),
                    2,
                    r.as_mut_ptr(),
                    null_mut(),
                    null_mut(),
                )
            } == SsmlpStatus::Ok
            {
                assert!(finite(&r) && r.iter().all(|v| *v >= 0.0));
            } else {
                assert_eq!(r, [9.0; 2]);
            }
            let mut dr = 0.0;
            if unsafe {
                ssmlp_lightering_change(
                    &*hull,
                    &*loading,
                    &env,
                    &g,
                    rng.value(-1e6, 1e6),
                    rng.value(-l, l),
                    &mut dr,
                    null_mut(),
                    std::ptr::null_mut(),
                )
            } == SsmlpStatus::Ok
            {
                assert!(dr.is_finite());
            }
            let mut s = SsmlpStabilityAground::default();
            if unsafe {
                ssmlp_stability_aground(&eq, rng.value(0.1, depth), &mut s, std::ptr::null_mut())
            } == SsmlpStatus::Ok
            {
                assert!(finite(&[s.kg_virtual_m, s.gm_virtual_m]));
            }
        }
        let mut pp = [0.0; 64];
        let mut len = 0;
        let mut r = 0.0;
        if unsafe {
            ssmlp_paik_pedersen(
                &*hull,
                &env,
                t,
                t,
                rng.value(-l, l),
                rng.value(-5.0, 5.0),
                pp.as_mut_ptr(),
                64,
                &mut len,
                &mut r,
                std::ptr::null_mut(),
            )
        } == SsmlpStatus::Ok
        {
            assert!(finite(&pp[..len]) && r.is_finite());
        }
    }
    let mut f = SsmlpFreeingForce::default();
    let mut rb = SsmlpRuleBending::default();
    for _ in 0..2000 {
        let st = unsafe {
            ssmlp_freeing_force(
                rng.value(0.0, 1e8),
                (rng.u64() % 7) as i32 - 1,
                rng.value(0.0, 2.0),
                rng.value(-1.0, 1.0),
                rng.value(0.0, 1e5),
                rng.value(0.0, 1e3),
                &mut f,
                std::ptr::null_mut(),
            )
        };
        if st == SsmlpStatus::Ok {
            assert!(finite(&[f.total_n, f.total_lt, f.total_kn]));
        }
        if unsafe {
            ssmlp_rule_bending(
                rng.value(1.0, 600.0),
                rng.value(1.0, 80.0),
                rng.value(0.0, 1.2),
                &mut rb,
                std::ptr::null_mut(),
            )
        } == SsmlpStatus::Ok
        {
            assert!(finite(&[
                rb.wave_hog_nm,
                rb.wave_sag_nm,
                rb.still_water_hog_nm
            ]));
        }
    }
    // NULLs everywhere are refused, not dereferenced.
    assert_eq!(
        unsafe { ssmlp_ground_equilibrium(null(), null(), null(), null(), null_mut(), null_mut()) },
        SsmlpStatus::NullArgument
    );
}

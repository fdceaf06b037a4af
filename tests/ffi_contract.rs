//! The C ABI's contract, exercised from Rust: NULL checks, distinct statuses naming the field,
//! outputs written only on success, diagnostics, status strings (c-abi.md §1).

// Every unsafe block below passes pointers to live locals of the right size, or NULL on purpose.
#![allow(clippy::undocumented_unsafe_blocks)]

use ssmlp_core::conventions::Vec3;
use ssmlp_core::soil::{self, ContactPatch, Soil, SoilKind};
use ssmlp_ffi::*;
use std::ffi::CStr;
use std::ptr::{null, null_mut};

fn clay() -> SsmlpSoil {
    let mut s = SsmlpSoil {
        shear_modulus_pa: 0.0,
        poisson_ratio: 0.0,
        density_kg_m3: 0.0,
        hysteretic_damping: 0.0,
    };
    assert_eq!(
        unsafe { ssmlp_soil_preset(SSMLP_SOIL_CLAY, &mut s, std::ptr::null_mut()) },
        SsmlpStatus::Ok
    );
    s
}

fn patch() -> SsmlpContactPatch {
    SsmlpContactPatch {
        length_m: 3.048,
        breadth_m: 18.0,
        embedment_m: 0.3,
        x_m: 25.0,
        y_m: 0.0,
        z_m: -2.0,
    }
}

/// A matrix filled with a sentinel, to see that failures leave outputs alone.
fn sentinel() -> SsmlpMat6 {
    let mut m = SsmlpMat6::default();
    m.m[0][0].re = 12345.0;
    m
}

#[test]
fn presets_match_the_core_and_bad_codes_are_refused() {
    for (code, kind) in [
        (SSMLP_SOIL_CLAY, SoilKind::Clay),
        (SSMLP_SOIL_SAND, SoilKind::Sand),
        (SSMLP_SOIL_SOFT_ROCK, SoilKind::SoftRock),
        (SSMLP_SOIL_HARD_ROCK, SoilKind::HardRock),
    ] {
        let mut s = clay();
        assert_eq!(
            unsafe { ssmlp_soil_preset(code, &mut s, std::ptr::null_mut()) },
            SsmlpStatus::Ok
        );
        assert_eq!(Soil::from(s), Soil::preset(kind));
    }
    let mut s = clay();
    let before = s;
    for bad in [-1, 4, i32::MAX, i32::MIN] {
        assert_eq!(
            unsafe { ssmlp_soil_preset(bad, &mut s, std::ptr::null_mut()) },
            SsmlpStatus::InvalidSoilKind
        );
        assert_eq!(s, before);
    }
    assert_eq!(
        unsafe { ssmlp_soil_preset(0, null_mut(), std::ptr::null_mut()) },
        SsmlpStatus::NullArgument
    );
}

#[test]
fn impedance_through_the_abi_equals_the_core() {
    let (s, p) = (clay(), patch());
    let mut out = sentinel();
    let mut base = sentinel();
    let mut flags = 0u32;
    let mut d = SsmlpDiagnostics::default();
    let st = unsafe { ssmlp_soil_impedance(&s, &p, 0.9, &mut out, &mut base, &mut flags, &mut d) };
    assert_eq!(st, SsmlpStatus::Ok);
    assert_eq!(d.status, 0);
    let core = soil::impedance(
        &Soil::preset(SoilKind::Clay),
        &ContactPatch {
            length_m: 3.048,
            breadth_m: 18.0,
            embedment_m: 0.3,
            position: Vec3::new(25.0, 0.0, -2.0),
        },
        0.9,
    )
    .unwrap();
    assert_eq!(out, SsmlpMat6::from(&core.about_reference));
    assert_eq!(base, SsmlpMat6::from(&core.at_base));
    assert_eq!(flags, core.flags);
    let mut plain = sentinel();
    assert_eq!(
        unsafe {
            ssmlp_soil_impedance(
                &s,
                &p,
                0.9,
                &mut plain,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            )
        },
        SsmlpStatus::Ok
    );
    assert_eq!(plain, out);
}

#[test]
fn every_bad_soil_or_patch_field_has_its_own_status() {
    type Case = (
        fn(&mut SsmlpSoil, &mut SsmlpContactPatch),
        f64,
        SsmlpStatus,
        u32,
    );
    let cases: [Case; 11] = [
        (
            |s, _| s.shear_modulus_pa = -1.0,
            1.0,
            SsmlpStatus::InvalidShearModulus,
            1,
        ),
        (
            |s, _| s.poisson_ratio = 0.5,
            1.0,
            SsmlpStatus::InvalidPoissonRatio,
            1,
        ),
        (
            |s, _| s.poisson_ratio = -1.0,
            1.0,
            SsmlpStatus::InvalidPoissonRatio,
            1,
        ),
        (
            |s, _| s.density_kg_m3 = f64::NAN,
            1.0,
            SsmlpStatus::InvalidSoilDensity,
            1,
        ),
        (
            |s, _| s.hysteretic_damping = 2.0,
            1.0,
            SsmlpStatus::InvalidHystereticDamping,
            1,
        ),
        (
            |_, p| p.length_m = 0.0,
            1.0,
            SsmlpStatus::InvalidPatchLength,
            2,
        ),
        (
            |_, p| p.breadth_m = f64::INFINITY,
            1.0,
            SsmlpStatus::InvalidPatchBreadth,
            2,
        ),
        (
            |_, p| p.embedment_m = -0.5,
            1.0,
            SsmlpStatus::InvalidEmbedment,
            2,
        ),
        (
            |_, p| p.z_m = f64::NAN,
            1.0,
            SsmlpStatus::InvalidPatchPosition,
            2,
        ),
        (|_, _| {}, -1.0, SsmlpStatus::InvalidFrequency, 3),
        (|_, _| {}, f64::NAN, SsmlpStatus::InvalidFrequency, 3),
    ];
    for (spoil, omega, want, arg) in cases {
        let (mut s, mut p) = (clay(), patch());
        spoil(&mut s, &mut p);
        let mut out = sentinel();
        let mut flags = 777u32;
        let mut d = SsmlpDiagnostics::default();
        let st = unsafe {
            ssmlp_soil_impedance(&s, &p, omega, &mut out, null_mut(), &mut flags, &mut d)
        };
        assert_eq!(st, want);
        assert_eq!(d.status, want as i32);
        assert_eq!(d.arg_index, arg, "{want:?}");
        assert_eq!(out, sentinel(), "output written on failure");
        assert_eq!(flags, 777);
        let msg = unsafe { CStr::from_ptr(ssmlp_status_str(st as i32)) }
            .to_str()
            .unwrap();
        assert!(!msg.is_empty());
    }
}

#[test]
fn null_pointers_are_refused_with_the_argument_named() {
    let (s, p) = (clay(), patch());
    let mut out = sentinel();
    let mut d = SsmlpDiagnostics::default();
    unsafe {
        assert_eq!(
            ssmlp_soil_impedance(
                null(),
                &p,
                1.0,
                &mut out,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::NullArgument
        );
        assert_eq!(
            ssmlp_soil_impedance(
                &s,
                null(),
                1.0,
                &mut out,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::NullArgument
        );
        assert_eq!(
            ssmlp_soil_impedance(
                &s,
                &p,
                1.0,
                null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::NullArgument
        );
        let st = ssmlp_soil_impedance(null(), &p, 1.0, &mut out, null_mut(), null_mut(), &mut d);
        assert_eq!((st, d.arg_index), (SsmlpStatus::NullArgument, 1));
        let st = ssmlp_soil_impedance(&s, null(), 1.0, &mut out, null_mut(), null_mut(), &mut d);
        assert_eq!((st, d.arg_index), (SsmlpStatus::NullArgument, 2));
        let st = ssmlp_soil_impedance(&s, &p, 1.0, null_mut(), null_mut(), null_mut(), &mut d);
        assert_eq!(st, SsmlpStatus::NullArgument);
        assert_eq!(d.arg_index, 4);
    }
    assert_eq!(out, sentinel());
    let a = SsmlpMat6::default();
    let b = [SsmlpComplex::default(); 6];
    let mut x = [SsmlpComplex::default(); 6];
    unsafe {
        assert_eq!(
            ssmlp_lu6_solve(
                null(),
                b.as_ptr(),
                1,
                x.as_mut_ptr(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::NullArgument
        );
        assert_eq!(
            ssmlp_lu6_solve(
                &a,
                null(),
                1,
                x.as_mut_ptr(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::NullArgument
        );
        assert_eq!(
            ssmlp_lu6_solve(
                &a,
                b.as_ptr(),
                1,
                null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            SsmlpStatus::NullArgument
        );
        // (NULL, 0) is an empty set of right-hand sides.
        let mut eye = SsmlpMat6::default();
        for i in 0..6 {
            eye.m[i][i].re = 1.0;
        }
        assert_eq!(
            ssmlp_lu6_solve(&eye, null(), 0, null_mut(), null_mut(), null_mut()),
            SsmlpStatus::Ok
        );
    }
}

#[test]
fn lu_through_the_abi_solves_many_and_reports_bad_entries() {
    let mut a = SsmlpMat6::default();
    for i in 0..6 {
        for j in 0..6 {
            a.m[i][j] = SsmlpComplex {
                re: if i == j {
                    4.0
                } else {
                    0.3 / (1.0 + (i + 2 * j) as f64)
                },
                im: 0.1 * (i as f64 - j as f64),
            };
        }
    }
    let mut b = [SsmlpComplex::default(); 18];
    for (k, v) in b.iter_mut().enumerate() {
        *v = SsmlpComplex {
            re: k as f64,
            im: 1.0 - k as f64,
        };
    }
    let mut x = b;
    let mut rcond = 0.0;
    let mut d = SsmlpDiagnostics::default();
    let st = unsafe { ssmlp_lu6_solve(&a, b.as_ptr(), 3, x.as_mut_ptr(), &mut rcond, &mut d) };
    assert_eq!(st, SsmlpStatus::Ok);
    assert!(rcond > 0.1 && rcond <= 1.0, "rcond {rcond}");
    for k in 0..3 {
        for i in 0..6 {
            let mut r = num_complex::Complex::new(0.0, 0.0);
            for j in 0..6 {
                let aij = num_complex::Complex::new(a.m[i][j].re, a.m[i][j].im);
                r += aij * num_complex::Complex::new(x[6 * k + j].re, x[6 * k + j].im);
            }
            let bi = b[6 * k + i];
            assert!((r.re - bi.re).abs() < 1e-12 && (r.im - bi.im).abs() < 1e-12);
        }
    }
    // In place (x aliases b) gives the same answer.
    let mut inplace = b;
    let p = inplace.as_mut_ptr();
    assert_eq!(
        unsafe { ssmlp_lu6_solve(&a, p, 3, p, null_mut(), null_mut()) },
        SsmlpStatus::Ok
    );
    assert_eq!(inplace, x);
    // A NaN in the second right-hand side: nothing is written, the index is named.
    b[6 + 2].im = f64::NAN;
    let mut y = [SsmlpComplex { re: 9.0, im: 9.0 }; 18];
    let st = unsafe { ssmlp_lu6_solve(&a, b.as_ptr(), 3, y.as_mut_ptr(), null_mut(), &mut d) };
    assert_eq!(st, SsmlpStatus::InvalidRightHandSide);
    assert_eq!((d.arg_index, d.index), (2, 8));
    assert!(y.iter().all(|v| v.re == 9.0));
    // A non-finite matrix entry.
    a.m[3][1].re = f64::INFINITY;
    let st = unsafe { ssmlp_lu6_solve(&a, x.as_ptr(), 1, y.as_mut_ptr(), null_mut(), &mut d) };
    assert_eq!(st, SsmlpStatus::InvalidMatrix);
    assert_eq!((d.arg_index, d.index), (1, 3 * 6 + 1));
}

#[test]
fn status_strings_are_static_distinct_and_never_null() {
    let mut seen = std::collections::BTreeSet::new();
    for s in SsmlpStatus::all() {
        let p = ssmlp_status_str(*s as i32);
        assert!(!p.is_null());
        let msg = unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_owned();
        assert!(seen.insert(msg.clone()), "duplicate message {msg}");
        assert_eq!(SsmlpStatus::from_code(*s as i32), Some(*s));
    }
    for code in [-1000, 99, 1000, i32::MIN, i32::MAX] {
        let msg = unsafe { CStr::from_ptr(ssmlp_status_str(code)) };
        assert_eq!(msg.to_str().unwrap(), "unknown status");
    }
    // Sign convention: caller errors negative, numerical outcomes positive.
    assert!((SsmlpStatus::InvalidPoissonRatio as i32) < 0);
    assert!((SsmlpStatus::Singular as i32) > 0);
}

#[test]
fn surge_through_the_abi_equals_the_core() {
    use ssmlp_core::environment::Environment;
    use ssmlp_core::section::SectionShape;
    use ssmlp_core::surge::{haskind_surge_damping, surge_exciting_force, Station};
    let mut env = SsmlpEnvironment {
        water_density_kg_m3: 0.0,
        gravity_m_s2: 0.0,
        water_depth_m: 0.0,
    };
    assert_eq!(
        unsafe { ssmlp_environment_default(&mut env, std::ptr::null_mut()) },
        SsmlpStatus::Ok
    );
    let n = 21;
    let x: Vec<f64> = (0..n)
        .map(|i| -27.0 + 54.0 * i as f64 / (n - 1) as f64)
        .collect();
    let shapes: Vec<SsmlpSectionShape> = (0..n)
        .map(|_| SsmlpSectionShape {
            beam_m: 18.0,
            draft_m: 2.737,
            area_m2: 18.0 * 2.737,
        })
        .collect();
    let core_st: Vec<Station> = x
        .iter()
        .map(|&x_m| Station {
            x_m,
            shape: SectionShape {
                beam_m: 18.0,
                draft_m: 2.737,
                area_m2: 18.0 * 2.737,
            },
        })
        .collect();
    let mut f = SsmlpComplex::default();
    let mut d = SsmlpDiagnostics::default();
    let st = unsafe {
        ssmlp_surge_excitation(
            &env,
            x.as_ptr(),
            shapes.as_ptr(),
            n,
            0.8,
            3.0,
            &mut f,
            &mut d,
        )
    };
    assert_eq!(st, SsmlpStatus::Ok);
    let want = surge_exciting_force(&Environment::default(), core_st.as_slice(), 0.8, 3.0).unwrap();
    assert_eq!((f.re, f.im), (want.re, want.im));
    let mut b = 0.0;
    assert_eq!(
        unsafe { ssmlp_surge_damping(&env, x.as_ptr(), shapes.as_ptr(), n, 0.8, &mut b, &mut d) },
        SsmlpStatus::Ok
    );
    assert_eq!(
        b,
        haskind_surge_damping(&Environment::default(), core_st.as_slice(), 0.8).unwrap()
    );
    // Out-of-order stations: named, index reported, output untouched.
    let mut bad = x.clone();
    bad[7] = bad[3];
    let mut b2 = -1.0;
    let st = unsafe {
        ssmlp_surge_damping(&env, bad.as_ptr(), shapes.as_ptr(), n, 0.8, &mut b2, &mut d)
    };
    assert_eq!(st, SsmlpStatus::InvalidStationPosition);
    assert_eq!((d.arg_index, d.index, b2), (2, 7, -1.0));
    // A bad section names its station.
    let mut bad_shapes = shapes.clone();
    bad_shapes[4].draft_m = f64::NAN;
    let st = unsafe {
        ssmlp_surge_damping(
            &env,
            x.as_ptr(),
            bad_shapes.as_ptr(),
            n,
            0.8,
            &mut b2,
            &mut d,
        )
    };
    assert_eq!(
        (st, d.arg_index, d.index),
        (SsmlpStatus::InvalidSectionDraft, 3, 4)
    );
    assert_eq!(
        unsafe {
            ssmlp_surge_damping(
                &env,
                std::ptr::null(),
                shapes.as_ptr(),
                n,
                0.8,
                &mut b2,
                &mut d,
            )
        },
        SsmlpStatus::NullArgument
    );
    let mut a = 0.0;
    assert_eq!(
        unsafe { ssmlp_surge_added_mass(1025.0, 2663.0, 54.0, &mut a, std::ptr::null_mut()) },
        SsmlpStatus::Ok
    );
    assert!((a - 2.7 * 1025.0 * 2663f64.powf(5.0 / 3.0) / (54.0 * 54.0)).abs() < 1e-6 * a);
    assert_eq!(
        unsafe { ssmlp_surge_added_mass(1025.0, -1.0, 54.0, &mut a, std::ptr::null_mut()) },
        SsmlpStatus::InvalidVolume
    );
}

#[test]
fn section_coefficients_through_the_abi() {
    use ssmlp_core::environment::Environment;
    use ssmlp_core::section::{section_coefficients, SectionShape};
    let mut env = SsmlpEnvironment {
        water_density_kg_m3: 0.0,
        gravity_m_s2: 0.0,
        water_depth_m: 0.0,
    };
    unsafe { ssmlp_environment_default(&mut env, std::ptr::null_mut()) };
    let shape = SsmlpSectionShape {
        beam_m: 2.0,
        draft_m: 1.0,
        area_m2: 1.8,
    };
    let mut out = SsmlpSectionCoefficients::default();
    let mut checks = SsmlpSectionChecks::default();
    let mut d = SsmlpDiagnostics::default();
    let st =
        unsafe { ssmlp_section_coefficients(&env, &shape, 1.5, 20, &mut out, &mut checks, &mut d) };
    assert_eq!(st, SsmlpStatus::Ok);
    let c = section_coefficients(
        &Environment::default(),
        &SectionShape {
            beam_m: 2.0,
            draft_m: 1.0,
            area_m2: 1.8,
        },
        1.5,
        20,
    )
    .unwrap();
    assert_eq!(
        (out.a33, out.b33, out.a44, out.flags),
        (c.a33, c.b33, c.a44, c.flags)
    );
    assert_eq!((checks.multipoles, checks.xi), (20, c.xi));
    let sentinel = SsmlpSectionCoefficients {
        a33: 42.0,
        ..Default::default()
    };
    for (omega, n, env_mod, want, arg) in [
        (0.0, 0usize, 0, SsmlpStatus::InvalidFrequency, 3u32),
        (1.0, 61, 0, SsmlpStatus::InvalidMultipoleCount, 4),
        (1.0, 0, 1, SsmlpStatus::Unsupported, 1),
        (1.0, 0, 2, SsmlpStatus::InvalidGravity, 1),
    ] {
        let mut e = env;
        if env_mod == 1 {
            e.water_depth_m = 15.0;
        } else if env_mod == 2 {
            e.gravity_m_s2 = 0.0;
        }
        let mut o = sentinel;
        let st = unsafe {
            ssmlp_section_coefficients(&e, &shape, omega, n, &mut o, std::ptr::null_mut(), &mut d)
        };
        assert_eq!((st, d.arg_index), (want, arg));
        assert_eq!(o, sentinel);
    }
    assert_eq!(
        unsafe {
            ssmlp_section_coefficients(
                &env,
                std::ptr::null(),
                1.0,
                0,
                &mut out,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            )
        },
        SsmlpStatus::NullArgument
    );
}

#[test]
fn a_section_the_multipoles_cannot_resolve_is_refused_not_returned() {
    // B 0.396 m, T 6.25 m, A 1.65 m² at 0.5 rad/s: the Lewis multipoles come out with a
    // negative sway added mass and an energy residual of 1.3. Refused with its own status,
    // the residual in the diagnostics, the output untouched.
    let mut env = SsmlpEnvironment {
        water_density_kg_m3: 0.0,
        gravity_m_s2: 0.0,
        water_depth_m: 0.0,
    };
    assert_eq!(
        unsafe { ssmlp_environment_default(&mut env, null_mut()) },
        SsmlpStatus::Ok
    );
    let shape = SsmlpSectionShape {
        beam_m: 0.396,
        draft_m: 6.25,
        area_m2: 1.65,
    };
    let sentinel = SsmlpSectionCoefficients {
        a22: 42.0,
        ..Default::default()
    };
    let mut out = sentinel;
    let mut d = SsmlpDiagnostics::default();
    let st =
        unsafe { ssmlp_section_coefficients(&env, &shape, 0.5, 0, &mut out, null_mut(), &mut d) };
    assert_eq!(st, SsmlpStatus::SectionUnresolved);
    assert!(d.value > 0.1, "residual {}", d.value);
    assert_eq!(out, sentinel);
}

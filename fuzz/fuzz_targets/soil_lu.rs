//! Soil impedance and the 6×6 LU: every bit pattern in every field.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ssmlp_ffi::*;
use ssmlp_fuzz::{finite, Input};
use std::ptr::null_mut;

fn mat(m: &SsmlpMat6) -> Vec<f64> {
    m.m.iter().flatten().flat_map(|c| [c.re, c.im]).collect()
}

fuzz_target!(|data: &[u8]| {
    let mut i = Input::bytes(data);
    let mut soil = SsmlpSoil {
        shear_modulus_pa: 0.0,
        poisson_ratio: 0.0,
        density_kg_m3: 0.0,
        hysteretic_damping: 0.0,
    };
    if unsafe { ssmlp_soil_preset(i.code(3), &mut soil, std::ptr::null_mut()) } != SsmlpStatus::Ok {
        soil = SsmlpSoil {
            shear_modulus_pa: i.value(1e5, 1e10),
            poisson_ratio: i.value(-0.9, 0.49),
            density_kg_m3: i.value(500.0, 4000.0),
            hysteretic_damping: i.value(0.0, 0.5),
        };
    }
    let patch = SsmlpContactPatch {
        length_m: i.value(0.1, 100.0),
        breadth_m: i.value(0.1, 100.0),
        embedment_m: i.value(0.0, 20.0),
        x_m: i.value(-200.0, 200.0),
        y_m: i.value(-50.0, 50.0),
        z_m: i.value(-30.0, 30.0),
    };
    let omega = i.value(0.0, 10.0);
    let mut k = SsmlpMat6::default();
    let mut kb = SsmlpMat6::default();
    let mut flags = 0u32;
    let mut d = SsmlpDiagnostics::default();
    if unsafe { ssmlp_soil_impedance(&soil, &patch, omega, &mut k, &mut kb, &mut flags, &mut d) }
        == SsmlpStatus::Ok
    {
        assert!(finite(&mat(&k)) && finite(&mat(&kb)));
    }
    let before = mat(&k);
    let st = unsafe {
        ssmlp_soil_impedance(
            &soil,
            &patch,
            omega,
            &mut k,
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
        )
    };
    ssmlp_fuzz::ok_finite_or_untouched("soil_impedance", st, &before, &mat(&k));
    // A random matrix and right-hand sides.
    let mut a = SsmlpMat6::default();
    for r in a.m.iter_mut() {
        for c in r.iter_mut() {
            *c = SsmlpComplex {
                re: i.value(-1e3, 1e3),
                im: i.value(-1e3, 1e3),
            };
        }
    }
    let n_rhs = i.count(4);
    let b: Vec<SsmlpComplex> = (0..6 * n_rhs)
        .map(|_| SsmlpComplex {
            re: i.value(-10.0, 10.0),
            im: i.value(-10.0, 10.0),
        })
        .collect();
    let mut x = vec![SsmlpComplex::default(); 6 * n_rhs.max(1)];
    let mut rcond = -1.0;
    if unsafe { ssmlp_lu6_solve(&a, b.as_ptr(), n_rhs, x.as_mut_ptr(), &mut rcond, &mut d) }
        == SsmlpStatus::Ok
    {
        assert!(rcond.is_finite() && x.iter().all(|z| z.re.is_finite() && z.im.is_finite()));
    }
    if n_rhs > 0 {
        let flat = |x: &[SsmlpComplex]| x.iter().flat_map(|z| [z.re, z.im]).collect::<Vec<_>>();
        let before = flat(&x[..6]);
        let st = unsafe {
            ssmlp_lu6_solve(
                &a,
                b.as_ptr(),
                1,
                x.as_mut_ptr(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            )
        };
        ssmlp_fuzz::ok_finite_or_untouched("lu6_solve", st, &before, &flat(&x[..6]));
    }
    // No output to write to: refused when there are right-hand sides (with none, the call
    // only factors and reports).
    let st = unsafe { ssmlp_lu6_solve(&a, b.as_ptr(), n_rhs, null_mut(), null_mut(), null_mut()) };
    if n_rhs > 0 {
        assert_eq!(st, SsmlpStatus::NullArgument);
    }
});

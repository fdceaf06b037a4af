//! Section coefficients, roll transfer and surge: every bit pattern in every field.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ssmlp_ffi::*;
use ssmlp_fuzz::{finite, Input};
use std::ptr::null_mut;

fuzz_target!(|data: &[u8]| {
    let mut i = Input::bytes(data);
    let mut env = SsmlpEnvironment {
        water_density_kg_m3: 0.0,
        gravity_m_s2: 0.0,
        water_depth_m: 0.0,
    };
    unsafe { ssmlp_environment_default(&mut env, std::ptr::null_mut()) };
    if i.u8() > 230 {
        env = SsmlpEnvironment {
            water_density_kg_m3: i.f64(),
            gravity_m_s2: i.f64(),
            water_depth_m: i.f64(),
        };
    }
    let (b, t) = (i.value(0.0, 60.0), i.value(0.0, 25.0));
    let shape = SsmlpSectionShape {
        beam_m: b,
        draft_m: t,
        area_m2: i.value(0.0, 1.2) * b * t,
    };
    let omega = i.value(0.0, 8.0);
    let n = i.count(70);
    let mut c: SsmlpSectionCoefficients = unsafe { std::mem::zeroed() };
    let mut checks: SsmlpSectionChecks = unsafe { std::mem::zeroed() };
    let mut d = SsmlpDiagnostics::default();
    if unsafe { ssmlp_section_coefficients(&env, &shape, omega, n, &mut c, &mut checks, &mut d) }
        == SsmlpStatus::Ok
    {
        assert!(finite(&[
            c.a22,
            c.b22,
            c.a24,
            c.b24,
            c.a44,
            c.b44,
            c.a33,
            c.b33,
            c.energy_residual
        ]));
        let mut moved = c;
        if unsafe {
            ssmlp_section_transfer_roll(&c, i.value(-30.0, 30.0), &mut moved, std::ptr::null_mut())
        } == SsmlpStatus::Ok
        {
            assert!(finite(&[moved.a24, moved.a44, moved.b24, moved.b44]));
        }
    }
    let mut a11 = -1.0;
    if unsafe {
        ssmlp_surge_added_mass(
            i.value(900.0, 1100.0),
            i.value(0.0, 1e6),
            i.value(0.0, 400.0),
            &mut a11,
            std::ptr::null_mut(),
        )
    } == SsmlpStatus::Ok
    {
        assert!(a11.is_finite());
    }
    let ns = i.count(12);
    let mut x0 = i.value(-200.0, 0.0);
    let xs: Vec<f64> = (0..ns)
        .map(|_| {
            x0 += i.value(-1.0, 30.0);
            x0
        })
        .collect();
    let shapes: Vec<SsmlpSectionShape> = (0..ns)
        .map(|_| {
            let (b, t) = (i.value(0.0, 40.0), i.value(0.0, 15.0));
            SsmlpSectionShape {
                beam_m: b,
                draft_m: t,
                area_m2: i.value(0.0, 1.1) * b * t,
            }
        })
        .collect();
    let mut f = SsmlpComplex::default();
    if unsafe {
        ssmlp_surge_excitation(
            &env,
            xs.as_ptr(),
            shapes.as_ptr(),
            ns,
            omega,
            i.value(-7.0, 7.0),
            &mut f,
            &mut d,
        )
    } == SsmlpStatus::Ok
    {
        assert!(f.re.is_finite() && f.im.is_finite());
    }
    let mut b11 = -1.0;
    if unsafe {
        ssmlp_surge_damping(
            &env,
            xs.as_ptr(),
            shapes.as_ptr(),
            ns,
            omega,
            &mut b11,
            null_mut(),
        )
    } == SsmlpStatus::Ok
    {
        assert!(b11.is_finite());
    }
});

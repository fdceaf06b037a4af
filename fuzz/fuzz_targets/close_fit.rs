//! The close-fit section solver through the C ABI: any offsets (sorted or not, wide, thin,
//! tiny gaps, NaN and huge values), any depth and frequency. An OK answer is finite with
//! dampings that are not negative beyond the panels' error; a refusal leaves the output as
//! it was, and is a caller error or a numerical outcome the status names.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ssmlp_ffi::*;
use ssmlp_fuzz::{ok_finite_or_untouched, Input};
use std::cell::RefCell;

thread_local! {
    static WS: RefCell<Box<SsmlpSectionWorkspace>> = RefCell::new({
        // SAFETY: the workspace is plain integers; init below gives it its valid contents.
        let mut w: Box<SsmlpSectionWorkspace> = unsafe { Box::new_zeroed().assume_init() };
        let size = std::mem::size_of::<SsmlpSectionWorkspace>();
        let st = unsafe {
            ssmlp_section_workspace_init(SSMLP_ABI_VERSION_MAJOR, size, &mut *w, std::ptr::null_mut())
        };
        assert_eq!(st, SsmlpStatus::Ok);
        w
    });
}

fuzz_target!(|data: &[u8]| {
    let mut i = Input::bytes(data);
    let mut env = SsmlpEnvironment {
        water_density_kg_m3: 1025.0,
        gravity_m_s2: 9.80665,
        water_depth_m: 0.0,
    };
    let n = 2 + i.count(30);
    let mut half = SsmlpSectionOffsets {
        draft_m: 0.0,
        n_points: if i.u8() > 250 { i.count(1000) } else { n },
        y_m: [0.0; SSMLP_MAX_OFFSETS],
        z_m: [0.0; SSMLP_MAX_OFFSETS],
    };
    let raw = i.u8() > 240;
    let mut z = 0.0;
    for k in 0..n.min(SSMLP_MAX_OFFSETS) {
        half.y_m[k] = if raw { i.f64() } else { i.value(0.0, 20.0) };
        half.z_m[k] = if raw { i.f64() } else { z };
        z += i.value(0.0, 3.0);
    }
    half.draft_m = if raw {
        i.f64()
    } else {
        i.value(0.0, z.max(0.1))
    };
    env.water_depth_m = match i.u8() {
        0..=100 => 0.0,
        101..=240 => half.draft_m * (1.0 + i.value(0.0, 3.0)),
        _ => i.f64(),
    };
    let omega = if raw { i.f64() } else { i.value(0.0, 5.0) };
    let before = SsmlpSectionCoefficients::default();
    let mut c = before;
    let mut d = SsmlpDiagnostics::default();
    let st = WS.with(|w| unsafe {
        ssmlp_section_close_fit(&env, &half, omega, &mut **w.borrow_mut(), &mut c, &mut d)
    });
    let values = |c: &SsmlpSectionCoefficients| {
        [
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
        ]
    };
    ok_finite_or_untouched("section_close_fit", st, &values(&before), &values(&c));
    if st == SsmlpStatus::Ok {
        // A damping is never negative beyond the panels' error, which is relative to the
        // mode's added mass too (near a zero of the damping both scatter about 0).
        for (a, b) in [(c.a22, c.b22), (c.a33, c.b33), (c.a44, c.b44)] {
            let scale = a.abs().max(b.abs());
            assert!(
                b >= -1e-3 * scale,
                "negative damping {b}: {c:?} from {half:?} {env:?} ω {omega}"
            );
        }
    } else {
        let code = st as i32;
        assert!(
            code < 0
                || st == SsmlpStatus::NoConvergence
                || st == SsmlpStatus::Singular
                || st == SsmlpStatus::SectionUnresolved,
            "{st:?}"
        );
    }
});

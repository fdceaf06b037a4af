//! Spectra, response statistics, design crossings and the status strings.
#![no_main]
use libfuzzer_sys::fuzz_target;
use ssmlp_ffi::*;
use ssmlp_fuzz::{finite, Input};

fuzz_target!(|data: &[u8]| {
    let mut i = Input::bytes(data);
    let sp = SsmlpSpectrum {
        kind: i.code(6),
        reserved: 0,
        hs_m: i.value(0.0, 20.0),
        period_s: i.value(0.0, 25.0),
        gamma: i.value(0.5, 10.0),
        wind_speed_m_s: i.value(0.0, 50.0),
    };
    let n = i.count(40);
    let mut w = 0.0;
    let omegas: Vec<f64> = (0..n)
        .map(|_| {
            w += i.value(-0.01, 0.3);
            w
        })
        .collect();
    let rao: Vec<f64> = (0..n).map(|_| i.value(-0.1, 1e3)).collect();
    let tn = i.count(10);
    let mut tw0 = 0.0;
    let tw: Vec<f64> = (0..tn)
        .map(|_| {
            tw0 += i.value(-0.01, 0.5);
            tw0
        })
        .collect();
    let td: Vec<f64> = (0..tn).map(|_| i.value(-0.1, 10.0)).collect();
    let g = i.value(9.0, 10.0);
    let mut s = SsmlpStatistics::default();
    let mut d = SsmlpDiagnostics::default();
    if unsafe {
        ssmlp_response_statistics(
            omegas.as_ptr(),
            rao.as_ptr(),
            n,
            &sp,
            tw.as_ptr(),
            td.as_ptr(),
            tn,
            g,
            i.value(1.0, 1e6),
            &mut s,
            &mut d,
        )
    } == SsmlpStatus::Ok
    {
        assert!(finite(&[
            s.m0,
            s.m2,
            s.m4,
            s.rms,
            s.significant_amplitude,
            s.zero_crossing_period_s,
            s.cycles,
            s.most_probable_maximum,
            s.expected_maximum,
            s.bandwidth
        ]));
    }
    let mut dens = 0.0;
    if unsafe {
        ssmlp_spectrum_density(
            &sp,
            tw.as_ptr(),
            td.as_ptr(),
            tn,
            i.value(0.0, 6.0),
            g,
            &mut dens,
            std::ptr::null_mut(),
        )
    } == SsmlpStatus::Ok
    {
        assert!(dens.is_finite() && dens >= 0.0);
    }
    let (mut hs, mut found) = (0.0, 0u32);
    if unsafe {
        ssmlp_hs_at_design(
            omegas.as_ptr(),
            rao.as_ptr(),
            n,
            &sp,
            g,
            i.value(1.0, 1e6),
            i.code(2),
            i.value(-1e3, 1e3),
            i.value(-1e4, 1e4),
            i.value(0.0, 40.0),
            &mut hs,
            &mut found,
            &mut d,
        )
    } == SsmlpStatus::Ok
        && found == 1
    {
        assert!(hs.is_finite() && hs >= 0.0);
    }
    let code = i.f64().to_bits() as i32;
    assert!(!ssmlp_status_str(code).is_null() && !ssmlp_status_name(code).is_null());
    assert_eq!(ssmlp_abi_version() >> 16, SSMLP_ABI_VERSION_MAJOR);
});

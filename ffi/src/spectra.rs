//! Wave spectra and short-term statistics through the C ABI (hydrodynamics.md §9): spectral
//! densities, the statistics of a response in a sea state, and the Hs at which a response
//! reaches a design value.

use crate::diag::finish;
use crate::ptr;
use crate::status::{first_invalid, SsmlpStatus};
use crate::types::SsmlpDiagnostics;
use ssmlp_core::spectra::{self, Spectrum, Statistic};
use ssmlp_core::{Error, Field};

/// Spectrum kind: Bretschneider with Hs and the peak period Tp (`period_s`).
pub const SSMLP_SPECTRUM_BRETSCHNEIDER: i32 = 0;
/// Spectrum kind: Bretschneider with Hs and the zero-crossing period Tz.
pub const SSMLP_SPECTRUM_BRETSCHNEIDER_TZ: i32 = 1;
/// Spectrum kind: ITTC with Hs and the mean period T1.
pub const SSMLP_SPECTRUM_ITTC: i32 = 2;
/// Spectrum kind: ITTC one-parameter (Hs only; period tied to Hs).
pub const SSMLP_SPECTRUM_ONE_PARAMETER: i32 = 3;
/// Spectrum kind: Pierson–Moskowitz from the wind speed at 19.5 m.
pub const SSMLP_SPECTRUM_PIERSON_MOSKOWITZ: i32 = 4;
/// Spectrum kind: JONSWAP with Hs, Tp and γ.
pub const SSMLP_SPECTRUM_JONSWAP: i32 = 5;
/// Spectrum kind: the caller's table (passed alongside).
pub const SSMLP_SPECTRUM_TABULATED: i32 = 6;

/// A wave spectrum: kind and the parameters that kind uses (the rest ignored).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpSpectrum {
    /// `SSMLP_SPECTRUM_*`.
    pub kind: i32,
    /// Padding, 0.
    pub reserved: i32,
    /// Significant wave height, m.
    pub hs_m: f64,
    /// Tp, Tz or T1 as the kind says, s.
    pub period_s: f64,
    /// JONSWAP γ.
    pub gamma: f64,
    /// Wind speed at 19.5 m, m/s (Pierson–Moskowitz).
    pub wind_speed_m_s: f64,
}

/// Statistic: significant amplitude 2√m0.
pub const SSMLP_STATISTIC_SIGNIFICANT: i32 = 0;
/// Statistic: most probable maximum in the duration.
pub const SSMLP_STATISTIC_MOST_PROBABLE_MAX: i32 = 1;
/// Statistic: expected maximum in the duration.
pub const SSMLP_STATISTIC_EXPECTED_MAX: i32 = 2;

/// Short-term statistics of a response (hydrodynamics.md §9).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpStatistics {
    /// m0.
    pub m0: f64,
    /// m2.
    pub m2: f64,
    /// m4.
    pub m4: f64,
    /// √m0.
    pub rms: f64,
    /// 2√m0.
    pub significant_amplitude: f64,
    /// 4√m0 (H1/3).
    pub significant_double_amplitude: f64,
    /// 2π√(m0/m2), s.
    pub zero_crossing_period_s: f64,
    /// Cycles in the duration.
    pub cycles: f64,
    /// √(2 m0 ln N).
    pub most_probable_maximum: f64,
    /// √(2 m0 ln N)(1 + 0.2886/ln N).
    pub expected_maximum: f64,
    /// Ochi's ε.
    pub bandwidth: f64,
}

impl From<spectra::Statistics> for SsmlpStatistics {
    fn from(s: spectra::Statistics) -> Self {
        SsmlpStatistics {
            m0: s.moments.m0,
            m2: s.moments.m2,
            m4: s.moments.m4,
            rms: s.rms,
            significant_amplitude: s.significant_amplitude,
            significant_double_amplitude: s.significant_double_amplitude,
            zero_crossing_period_s: s.zero_crossing_period_s,
            cycles: s.cycles,
            most_probable_maximum: s.most_probable_maximum,
            expected_maximum: s.expected_maximum,
            bandwidth: s.bandwidth,
        }
    }
}

/// The core spectrum of a C one (`table_*`: the table of `SSMLP_SPECTRUM_TABULATED`).
pub(crate) fn spectrum<'a>(
    s: &SsmlpSpectrum,
    table_omega: &'a [f64],
    table_density: &'a [f64],
) -> ssmlp_core::Result<Spectrum<'a>> {
    let sp = match s.kind {
        SSMLP_SPECTRUM_BRETSCHNEIDER => Spectrum::Bretschneider {
            hs_m: s.hs_m,
            tp_s: s.period_s,
        },
        SSMLP_SPECTRUM_BRETSCHNEIDER_TZ => Spectrum::BretschneiderTz {
            hs_m: s.hs_m,
            tz_s: s.period_s,
        },
        SSMLP_SPECTRUM_ITTC => Spectrum::Ittc {
            hs_m: s.hs_m,
            t1_s: s.period_s,
        },
        SSMLP_SPECTRUM_ONE_PARAMETER => Spectrum::OneParameter { hs_m: s.hs_m },
        SSMLP_SPECTRUM_PIERSON_MOSKOWITZ => Spectrum::PiersonMoskowitz {
            wind_speed_m_s: s.wind_speed_m_s,
        },
        SSMLP_SPECTRUM_JONSWAP => Spectrum::Jonswap {
            hs_m: s.hs_m,
            tp_s: s.period_s,
            gamma: s.gamma,
        },
        SSMLP_SPECTRUM_TABULATED => Spectrum::Tabulated {
            omega: table_omega,
            density: table_density,
        },
        k => return Err(Error::invalid(Field::SpectrumKind, k as f64)),
    };
    sp.validate()?;
    Ok(sp)
}

fn statistic(code: i32) -> ssmlp_core::Result<Statistic> {
    match code {
        SSMLP_STATISTIC_SIGNIFICANT => Ok(Statistic::Significant),
        SSMLP_STATISTIC_MOST_PROBABLE_MAX => Ok(Statistic::MostProbableMaximum),
        SSMLP_STATISTIC_EXPECTED_MAX => Ok(Statistic::ExpectedMaximum),
        k => Err(Error::invalid(Field::StatisticKind, k as f64)),
    }
}

/// Spectral density of `spectrum` at `omega_rad_s` (m²·s/rad). `table_omega`,
/// `table_density` (`table_len` each) are used by `SSMLP_SPECTRUM_TABULATED` only ((NULL, 0)
/// otherwise).
///
/// Pointers: `spectrum` NULL or readable; tables NULL or valid for `table_len` reads; `out`, `diag`
/// NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn ssmlp_spectrum_density(
    spectrum_in: *const SsmlpSpectrum,
    table_omega: *const f64,
    table_density: *const f64,
    table_len: usize,
    omega_rad_s: f64,
    gravity_m_s2: f64,
    out: *mut f64,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        spectrum_in,
        table_omega,
        table_density,
        table_len,
        omega_rad_s,
        gravity_m_s2,
        out,
        diag
    );
    let args = [
        arg!(spectrum_in),
        arg!(table_omega),
        arg!(table_density),
        arg!(out),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(diag, &[count!(f64, table_len, 0..=usize::MAX)]) {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe {
        (
            spectrum_in.as_ref(),
            ptr::slice(table_omega, table_len),
            ptr::slice(table_density, table_len),
        )
    };
    let (Some(s), Some(tw), Some(td)) = parts else {
        return diag.null(null!(spectrum_in, table_omega, table_density).unwrap_or(0));
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let sp = spectrum(s, tw, td);
    if let Some((k, e)) = first_invalid([
        (at::spectrum_in, sp.as_ref().map(drop).map_err(|e| *e)),
        (
            at::omega_rad_s,
            ssmlp_core::error::finite(Field::Frequency, omega_rad_s).map(drop),
        ),
        (
            at::gravity_m_s2,
            ssmlp_core::error::positive(Field::Gravity, gravity_m_s2).map(drop),
        ),
    ]) {
        let k = match e {
            Error::Invalid {
                field: Field::SpectrumTable,
                ..
            } => at::table_omega,
            _ => k,
        };
        return diag.fail_at(e, k);
    }
    let r = sp.and_then(|sp| sp.checked_density(omega_rad_s, gravity_m_s2));
    let arg = |f: Field| match f {
        Field::Frequency => at::omega_rad_s,
        Field::Gravity => at::gravity_m_s2,
        Field::SpectrumTable => at::table_omega,
        _ => at::spectrum_in,
    };
    // SAFETY: `out` non-NULL.
    unsafe { finish(r, out, diag, arg) }
}

/// Short-term statistics of a response with amplitude operator `rao_amplitude[i]` at
/// `omegas_rad_s[i]` (`n` each, ω strictly increasing) in the sea `spectrum` over a storm of
/// `duration_s` (hydrodynamics.md §9: trapezoidal moments of |RAO|² S on the RAO's grid).
///
/// Pointers: arrays NULL or valid for their counts; `spectrum` NULL or readable; `out`, `diag` NULL or
/// writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn ssmlp_response_statistics(
    omegas_rad_s: *const f64,
    rao_amplitude: *const f64,
    n: usize,
    spectrum_in: *const SsmlpSpectrum,
    table_omega: *const f64,
    table_density: *const f64,
    table_len: usize,
    gravity_m_s2: f64,
    duration_s: f64,
    out: *mut SsmlpStatistics,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        omegas_rad_s,
        rao_amplitude,
        n,
        spectrum_in,
        table_omega,
        table_density,
        table_len,
        gravity_m_s2,
        duration_s,
        out,
        diag
    );
    let args = [
        arg!(omegas_rad_s),
        arg!(rao_amplitude),
        arg!(spectrum_in),
        arg!(table_omega),
        arg!(table_density),
        arg!(out),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    let counts = [
        count!(f64, n, 0..=usize::MAX),
        count!(f64, table_len, 0..=usize::MAX),
    ];
    if let Err(s) = ptr::counts(diag, &counts) {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe {
        (
            ptr::slice(omegas_rad_s, n),
            ptr::slice(rao_amplitude, n),
            spectrum_in.as_ref(),
            ptr::slice(table_omega, table_len),
            ptr::slice(table_density, table_len),
        )
    };
    let (Some(om), Some(ra), Some(s), Some(tw), Some(td)) = parts else {
        let k = null!(
            omegas_rad_s,
            rao_amplitude,
            spectrum_in,
            table_omega,
            table_density
        );
        return diag.null(k.unwrap_or(0));
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let r = spectrum(s, tw, td).and_then(|sp| {
        spectra::response_statistics(om, ra, &sp, gravity_m_s2, duration_s).map(Into::into)
    });
    let arg = |f: Field| match f {
        Field::Frequency | Field::Count => at::omegas_rad_s,
        Field::ResponseAmplitude => at::rao_amplitude,
        Field::Gravity => at::gravity_m_s2,
        Field::Duration => at::duration_s,
        Field::SpectrumTable => at::table_omega,
        _ => at::spectrum_in,
    };
    // SAFETY: `out` non-NULL.
    unsafe { finish(r, out, diag, arg) }
}

/// The significant wave height (m) at which the total `still_water ± statistic` of a
/// response first reaches `design` (its sign says sagging or hogging), for the sea family of
/// `spectrum` scaled in Hs (the one-parameter spectrum moves its period with Hs; the others
/// keep theirs), searched up to `hs_max_m`. `*found` = 1 and `*hs_m` set when reached
/// (0 when the still-water value alone exceeds it); `*found` = 0 when not reached.
///
/// Pointers: arrays NULL or valid for `n` reads; `spectrum` NULL or readable; `hs_m`, `found`, `diag`
/// NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn ssmlp_hs_at_design(
    omegas_rad_s: *const f64,
    rao_amplitude: *const f64,
    n: usize,
    spectrum_in: *const SsmlpSpectrum,
    gravity_m_s2: f64,
    duration_s: f64,
    statistic_kind: i32,
    still_water: f64,
    design: f64,
    hs_max_m: f64,
    hs_m: *mut f64,
    found: *mut u32,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        omegas_rad_s,
        rao_amplitude,
        n,
        spectrum_in,
        gravity_m_s2,
        duration_s,
        statistic_kind,
        still_water,
        design,
        hs_max_m,
        hs_m,
        found,
        diag
    );
    let args = [
        arg!(omegas_rad_s),
        arg!(rao_amplitude),
        arg!(spectrum_in),
        arg!(hs_m),
        arg!(found),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(diag, &[count!(f64, n, 0..=usize::MAX)]) {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe {
        (
            ptr::slice(omegas_rad_s, n),
            ptr::slice(rao_amplitude, n),
            spectrum_in.as_ref(),
        )
    };
    let (Some(om), Some(ra), Some(s)) = parts else {
        return diag.null(null!(omegas_rad_s, rao_amplitude, spectrum_in).unwrap_or(0));
    };
    if let Some(k) = null!(hs_m, found) {
        return diag.null(k);
    }
    // The spectrum's own fields (its Hs among them) are its argument's.
    let sp = match spectrum(s, &[], &[]) {
        Ok(sp) => sp,
        Err(e) => return diag.fail_at(e, at::spectrum_in),
    };
    let r = statistic(statistic_kind).and_then(|which| {
        spectra::hs_at_design(
            om,
            ra,
            &sp,
            gravity_m_s2,
            duration_s,
            which,
            still_water,
            design,
            hs_max_m,
        )
    });
    let arg = |f: Field| match f {
        Field::Frequency => at::omegas_rad_s,
        Field::ResponseAmplitude => at::rao_amplitude,
        Field::Count => at::n,
        Field::Gravity => at::gravity_m_s2,
        Field::Duration => at::duration_s,
        Field::StatisticKind => at::statistic_kind,
        Field::StillWaterValue => at::still_water,
        Field::DesignValue => at::design,
        Field::WaveHeight => at::hs_max_m,
        _ => at::spectrum_in,
    };
    match r {
        Ok(v) => {
            // SAFETY: non-NULL, writable.
            unsafe {
                found.write(u32::from(v.is_some()));
                if let Some(h) = v {
                    hs_m.write(h);
                }
            }
            diag.succeed()
        }
        Err(e) => diag.fail(e, arg),
    }
}

//! Irregular waves (hydrodynamics.md §9): wave spectra, response moments and the short-term
//! statistics of a linear response, the still-water + wave totals, and the significant wave
//! height at which a total reaches a design value.
//!
//! Spectra are one-sided in ω (m²·s/rad), Hs = 4 √m0. Responses are narrow-band Rayleigh:
//! RMS √m0, significant amplitude 2√m0, significant double amplitude (H1/3) 4√m0, most
//! probable largest amplitude in N cycles √(2 m0 ln N) with N = duration / Tz, expected
//! largest √(2 m0 ln N)(1 + 0.2886 / ln N), Tz = 2π √(m0/m2), Ochi's bandwidth
//! ε = √(1 − m2²/(m0 m4)).

use crate::error::{finite, positive, Error, Field, Result};

/// Fraction of the Pierson–Moskowitz constant α = 8.1 × 10⁻³ (Phillips' constant).
pub const PHILLIPS_ALPHA: f64 = 8.1e-3;
/// Pierson–Moskowitz β = 0.74 (wind speed at 19.5 m).
pub const PM_BETA: f64 = 0.74;
/// ITTC one-parameter spectrum: `S = α g² ω⁻⁵ exp(−B/(Hs² ω⁴))`, B = 3.11 m²/s⁴
/// (ITTC 1978; the fully developed sea, ω_p ≈ 0.40 √(g/Hs)).
pub const ITTC_ONE_PARAMETER_B: f64 = 3.11;
/// A three-hour storm, s (the usual short-term duration).
pub const THREE_HOURS_S: f64 = 3.0 * 3600.0;

/// A wave spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spectrum<'a> {
    /// Bretschneider / ITTC two-parameter with the peak period:
    /// `S = (5/16) Hs² ω_p⁴ ω⁻⁵ exp[−(5/4)(ω_p/ω)⁴]`, ω_p = 2π/Tp (hydrodynamics.md §9).
    Bretschneider {
        /// Significant wave height, m.
        hs_m: f64,
        /// Peak period, s.
        tp_s: f64,
    },
    /// The same shape with the zero-crossing period:
    /// `S = (4π³ Hs²/Tz⁴) ω⁻⁵ exp(−16π³/(Tz⁴ ω⁴))` (Tp = 1.408 Tz).
    BretschneiderTz {
        /// Significant wave height, m.
        hs_m: f64,
        /// Mean zero-crossing period, s.
        tz_s: f64,
    },
    /// ITTC (1978) with the mean period T1: `S = 173 Hs² T1⁻⁴ ω⁻⁵ exp(−691 T1⁻⁴ ω⁻⁴)`.
    Ittc {
        /// Significant wave height, m.
        hs_m: f64,
        /// Mean period T1, s.
        t1_s: f64,
    },
    /// ITTC one-parameter (fully developed) spectrum, period tied to Hs:
    /// `S = α g² ω⁻⁵ exp(−3.11/(Hs² ω⁴))`.
    OneParameter {
        /// Significant wave height, m.
        hs_m: f64,
    },
    /// Pierson–Moskowitz in terms of the wind speed at 19.5 m:
    /// `S = α g² ω⁻⁵ exp[−β (g/(U ω))⁴]` (Hs = 0.21 U²/g).
    PiersonMoskowitz {
        /// Wind speed at 19.5 m above the sea, m/s.
        wind_speed_m_s: f64,
    },
    /// JONSWAP (Hasselmann et al. 1973, DNV-RP-C205 normalisation):
    /// `S = A_γ S_PM(ω) γ^exp[−(ω−ω_p)²/(2σ²ω_p²)]`, A_γ = 1 − 0.287 ln γ, σ = 0.07 below
    /// the peak and 0.09 above.
    Jonswap {
        /// Significant wave height, m.
        hs_m: f64,
        /// Peak period, s.
        tp_s: f64,
        /// Peak enhancement γ (3.3 typical), 1 ≤ γ ≤ 20.
        gamma: f64,
    },
    /// A user table: density (m²·s/rad) at strictly increasing ω (rad/s), linear between
    /// points, zero outside.
    Tabulated {
        /// Frequencies, rad/s.
        omega: &'a [f64],
        /// Densities, m²·s/rad.
        density: &'a [f64],
    },
}

impl Spectrum<'_> {
    /// Check every parameter, naming the field.
    pub fn validate(&self) -> Result<()> {
        match *self {
            Spectrum::Bretschneider { hs_m, tp_s } | Spectrum::Jonswap { hs_m, tp_s, .. } => {
                positive(Field::WaveHeight, hs_m)?;
                positive(Field::WavePeriod, tp_s)?;
                if let Spectrum::Jonswap { gamma, .. } = *self {
                    if !(gamma.is_finite() && (1.0..=20.0).contains(&gamma)) {
                        return Err(Error::invalid(Field::PeakEnhancement, gamma));
                    }
                }
            }
            Spectrum::BretschneiderTz { hs_m, tz_s: t } | Spectrum::Ittc { hs_m, t1_s: t } => {
                positive(Field::WaveHeight, hs_m)?;
                positive(Field::WavePeriod, t)?;
            }
            Spectrum::OneParameter { hs_m } => {
                positive(Field::WaveHeight, hs_m)?;
            }
            Spectrum::PiersonMoskowitz { wind_speed_m_s } => {
                positive(Field::WindSpeed, wind_speed_m_s)?;
            }
            Spectrum::Tabulated { omega, density } => {
                if omega.len() != density.len() || omega.len() < 2 {
                    return Err(Error::invalid(Field::SpectrumTable, omega.len() as f64));
                }
                let mut prev = -1.0;
                for (i, (&w, &s)) in omega.iter().zip(density).enumerate() {
                    if !(w.is_finite() && w >= 0.0 && w > prev) {
                        return Err(Error::invalid(Field::SpectrumTable, w).at_index(i));
                    }
                    if !(s.is_finite() && s >= 0.0) {
                        return Err(Error::invalid(Field::SpectrumTable, s).at_index(i));
                    }
                    prev = w;
                }
            }
        }
        Ok(())
    }

    /// Spectral density at `omega_rad_s` (m²·s/rad); `gravity_m_s2` for the forms that
    /// need g. Zero at ω ≤ 0.
    pub fn density(&self, omega_rad_s: f64, gravity_m_s2: f64) -> f64 {
        let w = omega_rad_s;
        if w.is_nan() || w <= 0.0 {
            return 0.0;
        }
        let w4 = w * w * w * w;
        let w5 = w4 * w;
        let g2 = gravity_m_s2 * gravity_m_s2;
        match *self {
            Spectrum::Bretschneider { hs_m, tp_s } => bretschneider(hs_m, tp_s, w),
            Spectrum::BretschneiderTz { hs_m, tz_s } => {
                let pi = core::f64::consts::PI;
                let pi3 = pi * pi * pi;
                let tz4 = tz_s * tz_s * tz_s * tz_s;
                4.0 * pi3 * hs_m * hs_m / (tz4 * w5) * libm::exp(-16.0 * pi3 / (tz4 * w4))
            }
            Spectrum::Ittc { hs_m, t1_s } => {
                let t4 = t1_s * t1_s * t1_s * t1_s;
                173.0 * hs_m * hs_m / (t4 * w5) * libm::exp(-691.0 / (t4 * w4))
            }
            Spectrum::OneParameter { hs_m } => {
                PHILLIPS_ALPHA * g2 / w5 * libm::exp(-ITTC_ONE_PARAMETER_B / (hs_m * hs_m * w4))
            }
            Spectrum::PiersonMoskowitz { wind_speed_m_s } => {
                let r = gravity_m_s2 / (wind_speed_m_s * w);
                PHILLIPS_ALPHA * g2 / w5 * libm::exp(-PM_BETA * r * r * r * r)
            }
            Spectrum::Jonswap { hs_m, tp_s, gamma } => {
                let wp = 2.0 * core::f64::consts::PI / tp_s;
                let sigma = if w <= wp { 0.07 } else { 0.09 };
                let e = libm::exp(-(w - wp) * (w - wp) / (2.0 * sigma * sigma * wp * wp));
                (1.0 - 0.287 * libm::log(gamma))
                    * bretschneider(hs_m, tp_s, w)
                    * libm::pow(gamma, e)
            }
            Spectrum::Tabulated { omega, density } => interpolate(omega, density, w),
        }
    }

    /// [`Spectrum::density`], refusing a result that is not finite (a height or wind speed so
    /// large that the density overflows) with the field that caused it.
    pub fn checked_density(&self, omega_rad_s: f64, gravity_m_s2: f64) -> Result<f64> {
        self.validate()?;
        let d = self.density(omega_rad_s, gravity_m_s2);
        if d.is_finite() {
            return Ok(d);
        }
        Err(match *self {
            Spectrum::PiersonMoskowitz { wind_speed_m_s } => {
                Error::invalid(Field::WindSpeed, wind_speed_m_s)
            }
            Spectrum::Tabulated { .. } => Error::invalid(Field::SpectrumTable, d),
            _ => Error::invalid(Field::WaveHeight, self.significant_height(gravity_m_s2)),
        })
    }

    /// The same family at significant height `hs_m`: the periods and γ kept (the one-
    /// parameter spectrum and Pierson–Moskowitz change period with Hs, as they must). A
    /// borrowed table cannot be rescaled here: scale its densities by (Hs/Hs_table)².
    pub fn with_hs(&self, hs_m: f64) -> Result<Spectrum<'_>> {
        positive(Field::WaveHeight, hs_m)?;
        self.validate()?;
        Ok(match *self {
            Spectrum::Bretschneider { tp_s, .. } => Spectrum::Bretschneider { hs_m, tp_s },
            Spectrum::BretschneiderTz { tz_s, .. } => Spectrum::BretschneiderTz { hs_m, tz_s },
            Spectrum::Ittc { t1_s, .. } => Spectrum::Ittc { hs_m, t1_s },
            Spectrum::OneParameter { .. } | Spectrum::PiersonMoskowitz { .. } => {
                Spectrum::OneParameter { hs_m }
            }
            Spectrum::Jonswap { tp_s, gamma, .. } => Spectrum::Jonswap { hs_m, tp_s, gamma },
            Spectrum::Tabulated { .. } => return Err(Error::invalid(Field::SpectrumTable, hs_m)),
        })
    }

    /// Significant wave height the spectrum stands for, m (for a table: 4√m0 of the table).
    pub fn significant_height(&self, gravity_m_s2: f64) -> f64 {
        match *self {
            Spectrum::Bretschneider { hs_m, .. }
            | Spectrum::BretschneiderTz { hs_m, .. }
            | Spectrum::Ittc { hs_m, .. }
            | Spectrum::OneParameter { hs_m }
            | Spectrum::Jonswap { hs_m, .. } => hs_m,
            Spectrum::PiersonMoskowitz { wind_speed_m_s } => {
                // Hs = 2 √(α/β) U²/g (= 0.21 U²/g): m0 = α U⁴/(4 β g²).
                2.0 * libm::sqrt(PHILLIPS_ALPHA / PM_BETA) * wind_speed_m_s * wind_speed_m_s
                    / gravity_m_s2
            }
            Spectrum::Tabulated { omega, density } => {
                4.0 * libm::sqrt(trapezoid(omega, |i| density.get(i).copied().unwrap_or(0.0)))
            }
        }
    }
}

fn bretschneider(hs: f64, tp: f64, w: f64) -> f64 {
    let wp = 2.0 * core::f64::consts::PI / tp;
    let r = wp / w;
    let r4 = r * r * r * r;
    5.0 / 16.0 * hs * hs * r4 / w * libm::exp(-1.25 * r4)
}

fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    for (i, win) in xs.windows(2).enumerate() {
        if let [x0, x1] = *win {
            if x >= x0 && x <= x1 {
                let (y0, y1) = (ys.get(i).copied(), ys.get(i + 1).copied());
                let (Some(y0), Some(y1)) = (y0, y1) else {
                    return 0.0;
                };
                return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
            }
        }
    }
    0.0
}

fn trapezoid(xs: &[f64], f: impl Fn(usize) -> f64) -> f64 {
    let mut sum = 0.0;
    for (i, w) in xs.windows(2).enumerate() {
        if let [a, b] = *w {
            sum += 0.5 * (b - a) * (f(i) + f(i + 1));
        }
    }
    sum
}

/// Spectral moments m0, m2, m4 of a response.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Moments {
    /// ∫ S_R dω.
    pub m0: f64,
    /// ∫ ω² S_R dω.
    pub m2: f64,
    /// ∫ ω⁴ S_R dω.
    pub m4: f64,
}

/// Moments of the response `S_R = |RAO|² S(ω)` on the RAO's own frequency grid (trapezoidal
/// rule; `rao_amplitude[i]` at `omegas[i]`, strictly increasing), hydrodynamics.md §9.
pub fn response_moments(
    omegas: &[f64],
    rao_amplitude: &[f64],
    spectrum: &Spectrum,
    gravity_m_s2: f64,
) -> Result<Moments> {
    spectrum.validate()?;
    positive(Field::Gravity, gravity_m_s2)?;
    if omegas.len() != rao_amplitude.len() || omegas.len() < 2 {
        return Err(Error::invalid(Field::Count, omegas.len() as f64));
    }
    let mut prev = 0.0;
    for (i, (&w, &r)) in omegas.iter().zip(rao_amplitude).enumerate() {
        if !(w.is_finite() && w > prev) {
            return Err(Error::invalid(Field::Frequency, w).at_index(i));
        }
        if !(r.is_finite() && r >= 0.0) {
            return Err(Error::invalid(Field::ResponseAmplitude, r).at_index(i));
        }
        prev = w;
    }
    let density = omegas.iter().map(|&w| spectrum.density(w, gravity_m_s2));
    Ok(moments_of(omegas, rao_amplitude, density))
}

/// [`response_moments`] with the wave spectrum already evaluated on the grid (`density[i]`
/// at `omegas[i]`, m²·s): many responses in one sea share one evaluation.
pub fn response_moments_tabulated(
    omegas: &[f64],
    rao_amplitude: &[f64],
    density: &[f64],
) -> Result<Moments> {
    if omegas.len() != rao_amplitude.len() || omegas.len() != density.len() || omegas.len() < 2 {
        return Err(Error::invalid(Field::Count, omegas.len() as f64));
    }
    let mut prev = 0.0;
    for (i, ((&w, &r), &d)) in omegas.iter().zip(rao_amplitude).zip(density).enumerate() {
        if !(w.is_finite() && w > prev) {
            return Err(Error::invalid(Field::Frequency, w).at_index(i));
        }
        if !(r.is_finite() && r >= 0.0) {
            return Err(Error::invalid(Field::ResponseAmplitude, r).at_index(i));
        }
        if !(d.is_finite() && d >= 0.0) {
            return Err(Error::invalid(Field::SpectrumTable, d).at_index(i));
        }
        prev = w;
    }
    Ok(moments_of(omegas, rao_amplitude, density.iter().copied()))
}

/// m0, m2, m4 by the trapezoidal rule (hydrodynamics.md §9) in one pass, with the wave spectrum's
/// `density` at each of `omegas` in order (each evaluated once: it costs an exp and a
/// power): each moment is Σ ½(ω_{i+1} − ω_i)(f_i + f_{i+1}) with f = ωⁿ |RAO|² S.
fn moments_of(omegas: &[f64], rao: &[f64], density: impl Iterator<Item = f64>) -> Moments {
    let mut m = [0.0; 3];
    let mut prev: Option<(f64, [f64; 3])> = None;
    for ((&w, &r), d) in omegas.iter().zip(rao).zip(density) {
        let s = r * r * d;
        let w2 = w * w;
        let f = [s, w2 * s, w2 * w2 * s];
        if let Some((a, fa)) = prev {
            for ((mj, fj), gj) in m.iter_mut().zip(fa).zip(f) {
                *mj += 0.5 * (w - a) * (fj + gj);
            }
        }
        prev = Some((w, f));
    }
    Moments {
        m0: m[0],
        m2: m[1],
        m4: m[2],
    }
}

/// The wave spectrum's own m0 on a grid, over (Hs/4)²: the share of the sea's energy the
/// grid captures (a diagnostic: a grid that misses the peak under-reports every response).
pub fn captured_energy(omegas: &[f64], spectrum: &Spectrum, gravity_m_s2: f64) -> Result<f64> {
    spectrum.validate()?;
    let m0 = trapezoid(omegas, |i| {
        omegas
            .get(i)
            .map_or(0.0, |&w| spectrum.density(w, gravity_m_s2))
    });
    let hs = spectrum.significant_height(gravity_m_s2);
    Ok(m0 / (hs * hs / 16.0))
}

/// Short-term statistics of a narrow-band linear response (hydrodynamics.md §9).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Statistics {
    /// The moments they come from.
    pub moments: Moments,
    /// RMS √m0.
    pub rms: f64,
    /// Significant amplitude 2√m0.
    pub significant_amplitude: f64,
    /// Significant double amplitude (H1/3) 4√m0.
    pub significant_double_amplitude: f64,
    /// Mean zero-upcrossing period 2π√(m0/m2), s.
    pub zero_crossing_period_s: f64,
    /// Number of cycles in the duration, duration / Tz.
    pub cycles: f64,
    /// Most probable largest amplitude in the duration, √(2 m0 ln N).
    pub most_probable_maximum: f64,
    /// Expected largest amplitude, √(2 m0 ln N)(1 + 0.2886/ln N).
    pub expected_maximum: f64,
    /// Ochi's bandwidth parameter ε = √(1 − m2²/(m0 m4)).
    pub bandwidth: f64,
}

/// [`Statistics`] of moments `m` over a storm of `duration_s`.
pub fn statistics(m: Moments, duration_s: f64) -> Result<Statistics> {
    positive(Field::Duration, duration_s)?;
    for v in [m.m0, m.m2, m.m4] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(Error::invalid(Field::ResponseAmplitude, v));
        }
    }
    let rms = libm::sqrt(m.m0);
    let mut s = Statistics {
        moments: m,
        rms,
        significant_amplitude: 2.0 * rms,
        significant_double_amplitude: 4.0 * rms,
        ..Statistics::default()
    };
    if m.m0 > 0.0 && m.m2 > 0.0 {
        s.zero_crossing_period_s = 2.0 * core::f64::consts::PI * libm::sqrt(m.m0 / m.m2);
        s.cycles = duration_s / s.zero_crossing_period_s;
        // Fewer than e cycles: the largest is the significant amplitude's order; take ln N ≥ 1.
        let ln_n = libm::log(s.cycles).max(1.0);
        s.most_probable_maximum = libm::sqrt(2.0 * m.m0 * ln_n);
        s.expected_maximum = s.most_probable_maximum * (1.0 + 0.2886 / ln_n);
    }
    if m.m0 > 0.0 && m.m4 > 0.0 {
        s.bandwidth = libm::sqrt((1.0 - m.m2 * m.m2 / (m.m0 * m.m4)).max(0.0));
    }
    // Moments at the ends of the double range (a period or bandwidth that overflows) are
    // refused, not passed on.
    crate::error::all_finite(
        [
            s.zero_crossing_period_s,
            s.cycles,
            s.most_probable_maximum,
            s.expected_maximum,
            s.bandwidth,
        ],
        Field::ResponseAmplitude,
        m.m0,
    )?;
    Ok(s)
}

/// Response statistics in one step: moments of `|RAO|² S` and [`statistics`].
pub fn response_statistics(
    omegas: &[f64],
    rao_amplitude: &[f64],
    spectrum: &Spectrum,
    gravity_m_s2: f64,
    duration_s: f64,
) -> Result<Statistics> {
    statistics(
        response_moments(omegas, rao_amplitude, spectrum, gravity_m_s2)?,
        duration_s,
    )
}

/// Which statistic a total adds to the still-water value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Statistic {
    /// Significant amplitude 2√m0.
    Significant,
    /// Most probable maximum in the duration.
    MostProbableMaximum,
    /// Expected maximum in the duration.
    ExpectedMaximum,
}

impl Statistics {
    /// The amplitude of the chosen statistic.
    pub fn amplitude(&self, which: Statistic) -> f64 {
        match which {
            Statistic::Significant => self.significant_amplitude,
            Statistic::MostProbableMaximum => self.most_probable_maximum,
            Statistic::ExpectedMaximum => self.expected_maximum,
        }
    }
}

/// Total = still water + wave (hydrodynamics.md §8): the hogging and sagging extremes
/// `(still + amplitude, still − amplitude)` of a response oscillating about its still-water
/// value with the wave `amplitude` (≥ 0).
pub fn totals(still_water: f64, amplitude: f64) -> (f64, f64) {
    (still_water + amplitude, still_water - amplitude)
}

/// The significant wave height at which the total `still_water ± statistic` first reaches
/// `design` in magnitude (the rule's sagging or hogging moment: its sign says which side),
/// for the sea family of `spectrum` scaled by [`Spectrum::with_hs`], searched on
/// (0, `hs_max_m`]. `None` when it is not reached by `hs_max_m`; `Some(0)` when the
/// still-water value alone exceeds it. Bisection to 1e-6 relative.
#[allow(clippy::too_many_arguments)]
pub fn hs_at_design(
    omegas: &[f64],
    rao_amplitude: &[f64],
    spectrum: &Spectrum,
    gravity_m_s2: f64,
    duration_s: f64,
    which: Statistic,
    still_water: f64,
    design: f64,
    hs_max_m: f64,
) -> Result<Option<f64>> {
    finite(Field::StillWaterValue, still_water)?;
    finite(Field::DesignValue, design)?;
    positive(Field::WaveHeight, hs_max_m)?;
    if design == 0.0 {
        return Err(Error::invalid(Field::DesignValue, design));
    }
    // Excess of the total on the design's side over the design, at height hs.
    let excess = |hs: f64| -> Result<f64> {
        let s = spectrum.with_hs(hs)?;
        let st = response_statistics(omegas, rao_amplitude, &s, gravity_m_s2, duration_s)?;
        let (hog, sag) = totals(still_water, st.amplitude(which));
        Ok(if design > 0.0 {
            hog - design
        } else {
            design - sag
        })
    };
    let sw_excess = if design > 0.0 {
        still_water - design
    } else {
        design - still_water
    };
    if sw_excess >= 0.0 {
        return Ok(Some(0.0));
    }
    if excess(hs_max_m)? < 0.0 {
        return Ok(None);
    }
    let (mut lo, mut hi) = (0.0, hs_max_m);
    while hi - lo > 1e-6 * hi {
        let mid = 0.5 * (lo + hi);
        if excess(mid)? >= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(Some(hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = 9.80665;

    fn grid(n: usize, lo: f64, hi: f64) -> impl Iterator<Item = f64> {
        (0..n).map(move |i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
    }

    fn m0_of(s: &Spectrum) -> f64 {
        // Fine grid, far tail: the ω⁻⁵ tail beyond 40 rad/s holds < 1e-9 of m0 for these.
        let ws: [f64; 20001] = core::array::from_fn(|i| 0.01 + 40.0 * i as f64 / 20000.0);
        trapezoid(&ws, |i| s.density(ws[i], G))
    }

    #[test]
    fn every_family_integrates_to_its_significant_height() {
        // Hs = 4√m0 (hydrodynamics.md §9). Exact for the Bretschneider forms (1e-4: grid and tail);
        // JONSWAP's A_γ normalisation is good to ~1 % (DNV-RP-C205), so 2 %.
        let hs = 3.0;
        for (s, tol) in [
            (
                Spectrum::Bretschneider {
                    hs_m: hs,
                    tp_s: 9.0,
                },
                1e-4,
            ),
            (
                Spectrum::BretschneiderTz {
                    hs_m: hs,
                    tz_s: 6.4,
                },
                1e-4,
            ),
            (
                Spectrum::Ittc {
                    hs_m: hs,
                    t1_s: 7.0,
                },
                2e-3,
            ),
            (Spectrum::OneParameter { hs_m: hs }, 2e-3),
            (
                Spectrum::PiersonMoskowitz {
                    wind_speed_m_s: 12.0,
                },
                1e-4,
            ),
            (
                Spectrum::Jonswap {
                    hs_m: hs,
                    tp_s: 9.0,
                    gamma: 3.3,
                },
                2e-2,
            ),
            (
                Spectrum::Jonswap {
                    hs_m: hs,
                    tp_s: 9.0,
                    gamma: 1.0,
                },
                1e-4,
            ),
        ] {
            let got = 4.0 * libm::sqrt(m0_of(&s));
            let want = s.significant_height(G);
            assert!((got / want - 1.0).abs() < tol, "{s:?}: {got} vs {want}");
        }
        // The ITTC constants 173 and 691 are rounded: 173/691 × 4 ... m0 = 173/(4·691) Hs² =
        // 0.06259 Hs² against 1/16 = 0.0625 (0.14 %), inside the 2e-3 above.
    }

    #[test]
    fn period_relations_of_the_bretschneider_shape() {
        // hydrodynamics.md §9: Tp = 1.408 Tz and T1 = 1.086 Tz — the three forms are one spectrum.
        let (hs, tz) = (2.0, 6.0);
        let a = Spectrum::BretschneiderTz { hs_m: hs, tz_s: tz };
        let b = Spectrum::Bretschneider {
            hs_m: hs,
            tp_s: 1.408 * tz,
        };
        let c = Spectrum::Ittc {
            hs_m: hs,
            t1_s: 1.086 * tz,
        };
        for w in grid(50, 0.3, 3.0) {
            let (sa, sb, sc) = (a.density(w, G), b.density(w, G), c.density(w, G));
            let peak = b.density(2.0 * core::f64::consts::PI / (1.408 * tz), G);
            assert!((sa - sb).abs() < 2e-3 * peak && (sa - sc).abs() < 5e-3 * peak);
        }
        // The one-parameter peak: ω_p = (0.8 · 3.11)^¼ / √Hs ≈ 0.40 √(g/Hs).
        let hs = 4.0;
        let one = Spectrum::OneParameter { hs_m: hs };
        let wp = libm::pow(0.8 * ITTC_ONE_PARAMETER_B, 0.25) / libm::sqrt(hs);
        assert!((wp / (0.40 * libm::sqrt(G / hs)) - 1.0).abs() < 0.01);
        assert!(one.density(wp, G) > one.density(0.97 * wp, G));
        assert!(one.density(wp, G) > one.density(1.03 * wp, G));
    }

    #[test]
    fn a_unit_rao_returns_the_sea_itself() {
        // RAO ≡ 1: the response is the wave; significant double amplitude = Hs, and the
        // Bretschneider Tz = 2π√(m0/m2) = Tp/1.408 (the ω⁻⁵ tail makes m4 diverge slowly, so
        // only m0 and m2 are checked; 1e-3: grid).
        let ws: [f64; 4001] = core::array::from_fn(|i| 0.05 + 20.0 * i as f64 / 4000.0);
        let ones = [1.0; 4001];
        let (hs, tp) = (2.5, 8.0);
        let s = Spectrum::Bretschneider { hs_m: hs, tp_s: tp };
        let st = response_statistics(&ws, &ones, &s, G, THREE_HOURS_S).unwrap();
        assert!((st.significant_double_amplitude / hs - 1.0).abs() < 1e-3);
        assert!((st.zero_crossing_period_s / (tp / 1.408) - 1.0).abs() < 3e-3);
        // Rayleigh: √(2 ln N) with N = 3 h / Tz ≈ 1900 cycles → ≈ 3.9 σ.
        let n = THREE_HOURS_S / st.zero_crossing_period_s;
        assert!(
            (st.most_probable_maximum / (st.rms * libm::sqrt(2.0 * libm::log(n))) - 1.0).abs()
                < 1e-12
        );
        assert!(st.expected_maximum > st.most_probable_maximum);
    }

    #[test]
    fn a_fixed_period_response_scales_with_hs_and_the_crossing_is_exact() {
        // At a fixed Tp the response is ∝ Hs, so the Hs where still + MPM = design is
        // (design − still)/(MPM at 1 m): the bisection must find it to 1e-6.
        let ws: [f64; 200] = core::array::from_fn(|i| 0.1 + 0.02 * i as f64);
        let rao: [f64; 200] = core::array::from_fn(|i| 1.0 / (1.0 + (ws[i] - 1.0) * (ws[i] - 1.0)));
        let s = Spectrum::Bretschneider {
            hs_m: 1.0,
            tp_s: 7.0,
        };
        let at1 = response_statistics(&ws, &rao, &s, G, THREE_HOURS_S)
            .unwrap()
            .most_probable_maximum;
        let (still, design) = (-0.3, -2.0);
        let want = (2.0 - 0.3) / at1;
        let hs = hs_at_design(
            &ws,
            &rao,
            &s,
            G,
            THREE_HOURS_S,
            Statistic::MostProbableMaximum,
            still,
            design,
            50.0,
        )
        .unwrap()
        .unwrap();
        assert!((hs / want - 1.0).abs() < 2e-6, "{hs} vs {want}");
        // Not reached / already exceeded.
        assert_eq!(
            hs_at_design(
                &ws,
                &rao,
                &s,
                G,
                THREE_HOURS_S,
                Statistic::MostProbableMaximum,
                still,
                design,
                0.1 * want
            )
            .unwrap(),
            None
        );
        assert_eq!(
            hs_at_design(
                &ws,
                &rao,
                &s,
                G,
                THREE_HOURS_S,
                Statistic::Significant,
                -2.5,
                design,
                10.0
            )
            .unwrap(),
            Some(0.0)
        );
    }

    #[test]
    fn bad_input_names_the_field() {
        let ws = [0.5, 1.0];
        let r = [1.0, 1.0];
        let bad = Spectrum::Jonswap {
            hs_m: 2.0,
            tp_s: 8.0,
            gamma: 0.5,
        };
        assert!(matches!(
            response_moments(&ws, &r, &bad, G),
            Err(Error::Invalid {
                field: Field::PeakEnhancement,
                ..
            })
        ));
        let bad = Spectrum::Bretschneider {
            hs_m: f64::NAN,
            tp_s: 8.0,
        };
        assert!(matches!(
            bad.validate(),
            Err(Error::Invalid {
                field: Field::WaveHeight,
                ..
            })
        ));
        let table = Spectrum::Tabulated {
            omega: &[0.5, 0.4],
            density: &[1.0, 1.0],
        };
        assert!(matches!(
            table.validate(),
            Err(Error::Invalid {
                field: Field::SpectrumTable,
                index: 1,
                ..
            })
        ));
        let ok = Spectrum::OneParameter { hs_m: 1.0 };
        assert!(matches!(
            response_moments(&ws, &[1.0, -1.0], &ok, G),
            Err(Error::Invalid {
                field: Field::ResponseAmplitude,
                index: 1,
                ..
            })
        ));
        assert!(matches!(
            statistics(Moments::default(), 0.0),
            Err(Error::Invalid {
                field: Field::Duration,
                ..
            })
        ));
    }

    #[test]
    fn a_table_reproduces_the_spectrum_it_samples() {
        let s = Spectrum::Jonswap {
            hs_m: 2.0,
            tp_s: 10.0,
            gamma: 3.3,
        };
        let om: [f64; 400] = core::array::from_fn(|i| 0.2 + 0.005 * i as f64);
        let d: [f64; 400] = core::array::from_fn(|i| s.density(om[i], G));
        let t = Spectrum::Tabulated {
            omega: &om,
            density: &d,
        };
        t.validate().unwrap();
        let w = 0.2 + 0.005 * 100.5;
        assert!((t.density(w, G) / s.density(w, G) - 1.0).abs() < 1e-3);
        assert_eq!(t.density(5.0, G), 0.0);
        let hs = t.significant_height(G);
        assert!((hs / 2.0 - 1.0).abs() < 0.02, "{hs}");
    }

    #[test]
    fn tabulated_density_gives_the_same_moments() {
        // The sea evaluated once on the grid must give response_moments' sums bit for bit,
        // and each moment must be the trapezoid of its integrand (independent sum here).
        let ws: [f64; 60] = core::array::from_fn(|i| 0.2 + 0.05 * i as f64);
        let rao: [f64; 60] = core::array::from_fn(|i| 1.0 / (1.0 + (ws[i] - 1.1).powi(2)));
        let sea = Spectrum::Jonswap {
            hs_m: 3.0,
            tp_s: 8.0,
            gamma: 3.3,
        };
        let density: [f64; 60] = core::array::from_fn(|i| sea.density(ws[i], G));
        let a = response_moments(&ws, &rao, &sea, G).unwrap();
        let b = response_moments_tabulated(&ws, &rao, &density).unwrap();
        assert_eq!(a, b);
        let m2 = trapezoid(&ws, |i| ws[i] * ws[i] * rao[i] * rao[i] * density[i]);
        assert!((b.m2 - m2).abs() <= 1e-14 * m2, "{} {m2}", b.m2);
        // A density that is negative or not finite names the table and the frequency.
        let mut bad = density;
        bad[7] = -1.0;
        assert!(matches!(
            response_moments_tabulated(&ws, &rao, &bad),
            Err(Error::Invalid {
                field: Field::SpectrumTable,
                index: 7,
                ..
            })
        ));
        assert!(response_moments_tabulated(&ws, &rao, &density[..59]).is_err());
    }
}

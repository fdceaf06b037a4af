//! A long-crested irregular sea as a seeded sum of regular components (docs/time-domain.md
//! §4): ζ(t) = Σ a_n cos(ω_n t + ε_n) at the reference point, a_n = √(2 S(ω_n) Δω), the band
//! cut into equal bins with one component at a seeded random place in each and a seeded
//! random phase. The jittered frequencies have no common period, so a record does not
//! repeat; the same seed gives the same record on every platform (integer generator,
//! libm's correctly specified functions, no FMA contraction).

use crate::error::{positive, Error, Field, Result};
use crate::spectra::Spectrum;
use core::f64::consts::PI;

/// Capacity: components of a sea.
pub const MAX_COMPONENTS: usize = 256;
/// The share of the spectrum's energy left out below and above the band, each.
pub const BAND_TAIL: f64 = 2.5e-3;

/// SplitMix64 (Steele, Lea & Flood 2014; the seeding generator of Java's
/// `SplittableRandom`): a 64-bit state advanced by the golden-ratio increment and mixed by
/// two multiply–xorshift rounds. Integer arithmetic only: the same numbers everywhere.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The generator seeded with `seed`.
    pub const fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform number in [0, 1): the top 53 bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// The components of one sea.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sea {
    /// Frequencies, rad/s.
    pub omega: [f64; MAX_COMPONENTS],
    /// Amplitudes, m.
    pub amplitude: [f64; MAX_COMPONENTS],
    /// Phases, rad.
    pub phase: [f64; MAX_COMPONENTS],
    /// Components used.
    pub n: usize,
    /// The band, rad/s.
    pub band: (f64, f64),
}

impl Sea {
    /// `n` components of `spectrum` over its band ([`Sea::band`]) from `seed`.
    pub fn new(spectrum: &Spectrum, gravity_m_s2: f64, n: usize, seed: u64) -> Result<Sea> {
        spectrum.validate()?;
        positive(Field::Gravity, gravity_m_s2)?;
        if !(1..=MAX_COMPONENTS).contains(&n) {
            return Err(Error::invalid(Field::Count, n as f64));
        }
        let (lo, hi) = Sea::band(spectrum, gravity_m_s2)?;
        let dw = (hi - lo) / n as f64;
        let mut rng = SplitMix64::new(seed);
        let mut sea = Sea {
            omega: [0.0; MAX_COMPONENTS],
            amplitude: [0.0; MAX_COMPONENTS],
            phase: [0.0; MAX_COMPONENTS],
            n,
            band: (lo, hi),
        };
        for (i, ((w, a), e)) in sea
            .omega
            .iter_mut()
            .zip(sea.amplitude.iter_mut())
            .zip(sea.phase.iter_mut())
            .enumerate()
            .take(n)
        {
            *w = lo + (i as f64 + rng.next_f64()) * dw;
            *a = libm::sqrt(2.0 * spectrum.density(*w, gravity_m_s2) * dw);
            *e = 2.0 * PI * rng.next_f64();
        }
        Ok(sea)
    }

    /// One regular wave of amplitude `amplitude_m` and frequency `omega_rad_s`, crest at the
    /// reference point at t = 0.
    pub fn regular(amplitude_m: f64, omega_rad_s: f64) -> Result<Sea> {
        positive(Field::WaveHeight, amplitude_m)?;
        positive(Field::Frequency, omega_rad_s)?;
        let mut sea = Sea {
            omega: [0.0; MAX_COMPONENTS],
            amplitude: [0.0; MAX_COMPONENTS],
            phase: [0.0; MAX_COMPONENTS],
            n: 1,
            band: (omega_rad_s, omega_rad_s),
        };
        sea.omega[0] = omega_rad_s;
        sea.amplitude[0] = amplitude_m;
        Ok(sea)
    }

    /// The band holding all but [`BAND_TAIL`] of the energy at each end, from the
    /// cumulative m0 on a fine grid up to 8 rad/s.
    pub fn band(spectrum: &Spectrum, gravity_m_s2: f64) -> Result<(f64, f64)> {
        const N: usize = 4000;
        const TOP: f64 = 8.0;
        let dw = TOP / N as f64;
        let s = |i: usize| spectrum.density(i as f64 * dw, gravity_m_s2);
        let total: f64 = (1..=N).map(|i| 0.5 * (s(i - 1) + s(i)) * dw).sum();
        if !(total > 0.0 && total.is_finite()) {
            return Err(Error::invalid(Field::WaveHeight, total));
        }
        let (mut cum, mut lo, mut hi) = (0.0, None, TOP);
        for i in 1..=N {
            cum += 0.5 * (s(i - 1) + s(i)) * dw;
            if lo.is_none() && cum >= BAND_TAIL * total {
                lo = Some((i - 1) as f64 * dw);
            }
            if cum >= (1.0 - BAND_TAIL) * total {
                hi = i as f64 * dw;
                break;
            }
        }
        let lo = lo.unwrap_or(dw).max(dw);
        Ok((lo, hi.max(lo + dw)))
    }

    /// The highest component frequency, rad/s (0 with no components).
    pub fn top_frequency(&self) -> f64 {
        self.omega
            .iter()
            .take(self.n)
            .fold(0.0f64, |m, w| m.max(*w))
    }

    /// The variance of the elevation, Σ a_n²/2 (m²).
    pub fn variance(&self) -> f64 {
        self.amplitude
            .iter()
            .take(self.n)
            .map(|a| 0.5 * a * a)
            .sum()
    }
}

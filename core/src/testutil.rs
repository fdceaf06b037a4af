//! Test helpers: a small deterministic generator (SplitMix64), so tests need no crates.

use crate::linalg::C64;

/// SplitMix64 (the time domain's generator, `time_domain::sea::SplitMix64`) with its seed
/// scrambled: deterministic, seedable, good enough for tests.
pub struct Rng(crate::time_domain::sea::SplitMix64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Rng(crate::time_domain::sea::SplitMix64::new(
            seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xD1B5_4A32_D192_ED03,
        ))
    }
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0.next_f64()
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    /// A complex number with parts uniform in [−1, 1).
    pub fn complex(&mut self) -> C64 {
        C64::new(2.0 * self.uniform() - 1.0, 2.0 * self.uniform() - 1.0)
    }
}

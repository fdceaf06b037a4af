//! Adversarial input, one driver for the fuzz targets (`fuzz/`, the fuzzer's bytes) and the
//! seeded tests that CI runs (`tests/adversarial*.rs`, a seeded generator): the same
//! decoding into doubles, counts and codes, and the same rule for what a call must give back.
//!
//! A value is mostly plausible (uniform in the range the caller names) and sometimes nasty: a
//! special value (±0, ±inf, NaN, subnormals, the extremes) or raw bits, which from the
//! fuzzer's bytes are every bit pattern.

use ssmlp_core::time_domain::sea::SplitMix64;

/// The values that break numerical code most often.
const NASTY: [f64; 14] = [
    0.0,
    -0.0,
    -1.0,
    1e-300,
    5e-324,
    1e300,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e-12,
    -1e12,
];

/// Where the bytes come from.
enum Source<'a> {
    /// The fuzzer's bytes; zeros once they run out.
    Bytes(&'a [u8]),
    /// A seeded generator: the same stream for the same seed.
    Seeded(SplitMix64),
}

/// A cursor over adversarial input.
pub struct Input<'a>(Source<'a>);

impl<'a> Input<'a> {
    /// The fuzzer's bytes.
    pub fn bytes(data: &'a [u8]) -> Input<'a> {
        Input(Source::Bytes(data))
    }
}

impl Input<'static> {
    /// A seeded stream (the seeded tests: reproducible, no fuzzer needed).
    pub fn seeded(seed: u64) -> Input<'static> {
        Input(Source::Seeded(SplitMix64::new(seed)))
    }
}

impl Input<'_> {
    /// The next 64 bits.
    pub fn u64(&mut self) -> u64 {
        match &mut self.0 {
            Source::Seeded(g) => g.next_u64(),
            Source::Bytes(b) => {
                let mut v = [0u8; 8];
                for (d, s) in v.iter_mut().zip(b.iter()) {
                    *d = *s;
                }
                *b = b.get(8..).unwrap_or(&[]);
                u64::from_le_bytes(v)
            }
        }
    }

    /// The next byte.
    pub fn u8(&mut self) -> u8 {
        match &mut self.0 {
            Source::Seeded(g) => (g.next_u64() >> 56) as u8,
            Source::Bytes(b) => {
                let v = b.first().copied().unwrap_or(0);
                *b = b.get(1..).unwrap_or(&[]);
                v
            }
        }
    }

    /// The next 64 bits as a double, bit for bit (any pattern: NaN, ±inf, subnormals).
    pub fn f64(&mut self) -> f64 {
        f64::from_bits(self.u64())
    }

    /// Uniform in [0, 1): the top 53 of the next 64 bits.
    pub fn uniform(&mut self) -> f64 {
        (self.u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Mostly uniform in [lo, hi]; one time in `odds` (by the next byte) something nasty, half
    /// the time a special value, half the time raw bits.
    pub fn value_or_nasty(&mut self, lo: f64, hi: f64, odds: u8) -> f64 {
        if self.u8() % odds.max(1) != 0 {
            return lo + (hi - lo) * self.uniform();
        }
        let pick = self.u8();
        if pick < 128 {
            NASTY[pick as usize % NASTY.len()]
        } else {
            self.f64()
        }
    }

    /// [`Input::value_or_nasty`] with one nasty value in eight.
    pub fn value(&mut self, lo: f64, hi: f64) -> f64 {
        self.value_or_nasty(lo, hi, 8)
    }

    /// A count in 0..=max.
    pub fn count(&mut self, max: usize) -> usize {
        self.u8() as usize % (max + 1)
    }

    /// A code in -1..=max (so one invalid value on each side).
    pub fn code(&mut self, max: i32) -> i32 {
        (self.u8() as i32 % (max + 3)) - 1
    }
}

/// True when every value is finite.
pub fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// What every call must give back: on `SSMLP_STATUS_OK` every output number finite; on
/// failure the outputs exactly as they were before (`before`, read from the same places).
/// `what` names the call in the panic.
pub fn ok_finite_or_untouched(
    what: &str,
    status: ssmlp_ffi::SsmlpStatus,
    before: &[f64],
    after: &[f64],
) {
    if status == ssmlp_ffi::SsmlpStatus::Ok {
        assert!(finite(after), "{what}: OK with {after:?}");
    } else {
        assert_eq!(
            before.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            after.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            "{what}: {status:?} but the outputs changed"
        );
    }
}

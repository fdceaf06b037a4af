//! Input decoding shared by the fuzz targets: raw bytes as doubles (every bit pattern,
//! so NaN, ±inf, subnormals and huge values all occur), small counts and codes.

/// A cursor over the fuzzer's bytes; zeros once they run out.
pub struct Input<'a>(pub &'a [u8]);

impl Input<'_> {
    /// The next 8 bytes as a double, bit for bit.
    pub fn f64(&mut self) -> f64 {
        let mut b = [0u8; 8];
        for (d, s) in b.iter_mut().zip(self.0.iter()) {
            *d = *s;
        }
        self.0 = self.0.get(8..).unwrap_or(&[]);
        f64::from_le_bytes(b)
    }

    /// A double that is mostly in [lo, hi] (one byte decides), else raw bits.
    pub fn value(&mut self, lo: f64, hi: f64) -> f64 {
        let tag = self.u8();
        let raw = self.f64();
        if tag < 200 {
            let u = (raw.to_bits() >> 11) as f64 / (1u64 << 53) as f64;
            lo + (hi - lo) * u
        } else {
            raw
        }
    }

    /// The next byte.
    pub fn u8(&mut self) -> u8 {
        let v = self.0.first().copied().unwrap_or(0);
        self.0 = self.0.get(1..).unwrap_or(&[]);
        v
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
/// failure a status that names a problem and the outputs exactly as they were before
/// (`before`, read from the same places). The `what` names the call in the panic.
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

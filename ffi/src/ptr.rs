//! Pointer helpers: NULL checks in one place (rustls-ffi `try_ref_from_ptr!`, zlib-rs
//! `slice_from_raw_parts`).

/// Copy `*p` out, or `None` when `p` is NULL.
///
/// # Safety
/// `p` must be NULL or valid for reads of one properly aligned `T`.
pub(crate) unsafe fn read<T: Copy>(p: *const T) -> Option<T> {
    // SAFETY: per this function's contract, a non-NULL `p` is valid for reads.
    unsafe { p.as_ref().copied() }
}

/// Write `v` to `p` when `p` is not NULL (optional outputs).
///
/// # Safety
/// `p` must be NULL or valid for writes of one properly aligned `T`.
pub(crate) unsafe fn write_opt<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: non-NULL and valid for writes per the contract.
        unsafe { p.write(v) }
    }
}

/// A slice of `n` items at `p`; `(NULL, 0)` is the empty slice; `(NULL, n > 0)` is `None`.
///
/// # Safety
/// A non-NULL `p` must be valid for reads of `n` properly aligned `T`s for `'a`.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL, valid for `n` reads per the contract.
        Some(unsafe { core::slice::from_raw_parts(p, n) })
    }
}

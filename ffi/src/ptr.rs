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

/// True when `n` items of `T` fit in one Rust slice (at most `isize::MAX` bytes): a larger
/// count cannot describe a real array, and a slice of it would be undefined behaviour.
pub(crate) fn fits<T>(n: usize) -> bool {
    n.checked_mul(core::mem::size_of::<T>())
        .is_some_and(|bytes| bytes <= isize::MAX as usize)
}

/// A slice of `n` items at `p`; `(NULL, 0)` is the empty slice; `(NULL, n > 0)` and a count
/// that does not [`fits`] are `None` (entry points refuse such counts by [`counts`] first,
/// with their own status).
///
/// # Safety
/// A non-NULL `p` must be valid for reads of `n` properly aligned `T`s for `'a`.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() || !fits::<T>(n) {
        None
    } else {
        // SAFETY: non-NULL, valid for `n` reads per the contract.
        Some(unsafe { core::slice::from_raw_parts(p, n) })
    }
}

/// A pointer argument as the alignment check sees it: its address, the alignment its type
/// needs, and its 1-based position in the function's parameter list.
pub(crate) struct PtrArg {
    address: usize,
    align: usize,
    position: u32,
}

/// The alignment check's view of pointer argument `p` at 1-based `position`.
pub(crate) fn arg<T>(p: *const T, position: u32) -> PtrArg {
    PtrArg {
        address: p as usize,
        align: core::mem::align_of::<T>(),
        position,
    }
}

/// Refuse the first argument of `args` that is not NULL and not aligned for its type,
/// with `MISALIGNED_ARGUMENT`, its position and its address in `diag` (written only when
/// `diag` is itself NULL or aligned). Every status-returning entry point calls it first,
/// so nothing after it forms a reference or a slice from a misaligned pointer.
///
/// # Safety
/// `diag` must be NULL, misaligned (then it is not written), or valid for one write.
pub(crate) unsafe fn aligned(
    diag: *mut crate::types::SsmlpDiagnostics,
    args: &[PtrArg],
) -> Result<(), crate::status::SsmlpStatus> {
    // Alignments are powers of two.
    let misaligned = |address: usize, align: usize| address & align.wrapping_sub(1) != 0;
    let Some(bad) = args.iter().find(|a| misaligned(a.address, a.align)) else {
        return Ok(());
    };
    let status = crate::status::SsmlpStatus::MisalignedArgument;
    let d = if misaligned(
        diag as usize,
        core::mem::align_of::<crate::types::SsmlpDiagnostics>(),
    ) {
        core::ptr::null_mut()
    } else {
        diag
    };
    // SAFETY: `d` is NULL or `diag`, aligned and valid for one write per the contract.
    unsafe { crate::status::refuse(status, bad.position, bad.address as f64, d) };
    Err(status)
}

/// A count argument as [`counts`] sees it: its value, whether it is allowed (it fits the
/// arrays it sizes, and any range the function sets), and its 1-based position.
pub(crate) struct CountArg {
    n: usize,
    ok: bool,
    position: u32,
}

/// Count `n` at 1-based `position`, sizing arrays of `T`, allowed in `range`.
pub(crate) fn count<T>(
    n: usize,
    range: core::ops::RangeInclusive<usize>,
    position: u32,
) -> CountArg {
    CountArg {
        n,
        ok: fits::<T>(n) && range.contains(&n),
        position,
    }
}

/// Refuse the first count of `args` that is not allowed, with `INVALID_COUNT`, its
/// position and its value in `diag`, before any slice is made from it.
///
/// # Safety
/// `diag` must be NULL or valid for one write.
pub(crate) unsafe fn counts(
    diag: *mut crate::types::SsmlpDiagnostics,
    args: &[CountArg],
) -> Result<(), crate::status::SsmlpStatus> {
    let Some(bad) = args.iter().find(|a| !a.ok) else {
        return Ok(());
    };
    let status = crate::status::SsmlpStatus::InvalidCount;
    // SAFETY: forwarded contract.
    unsafe { crate::status::refuse(status, bad.position, bad.n as f64, diag) };
    Err(status)
}

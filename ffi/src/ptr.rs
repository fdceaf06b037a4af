//! Pointer helpers: NULL checks in one place (rustls-ffi `try_ref_from_ptr!`, zlib-rs
//! `slice_from_raw_parts`), and the argument positions every entry point reports.
//!
//! An entry point names its parameters once, in signature order, with `positions!`; the
//! diagnostics then name a parameter as `at::<name>` (never a number typed by hand), and
//! `arg!` / `count!` build the alignment and count checks from the same names.
//! `tests/ffi_positions.rs` checks that every list is its signature.

use crate::diag::Diag;

/// `positions!(a, b, c)` defines, inside the calling function, a module `at` with the
/// 1-based position of each parameter: `at::a == 1`, `at::b == 2`, `at::c == 3`.
macro_rules! positions {
    ($($p:ident),+ $(,)?) => {
        #[allow(non_upper_case_globals, dead_code)]
        mod at {
            positions!(@from 1u32; $($p),+);
        }
    };
    (@from $n:expr; $p:ident $(, $rest:ident)*) => {
        pub const $p: u32 = $n;
        positions!(@from $n + 1; $($rest),*);
    };
    (@from $n:expr;) => {};
}

/// `arg!(p)`: pointer parameter `p` as the alignment check sees it, at `at::p`.
macro_rules! arg {
    ($p:ident) => {
        $crate::ptr::arg($p, at::$p)
    };
}

/// `null!(a, b, …)`: the position of the first of the listed pointer parameters that is NULL.
macro_rules! null {
    ($($p:ident),+ $(,)?) => {
        $crate::ptr::first_null(&[$(($p.is_null(), at::$p)),+])
    };
}

/// `count!(T, n, range)`: count parameter `n` sizing arrays of `T`, allowed in `range`, at
/// `at::n`.
macro_rules! count {
    ($t:ty, $n:ident, $range:expr) => {
        $crate::ptr::count::<$t>($n, $range, at::$n)
    };
}

/// Copy `*p` out, or `None` when `p` is NULL.
///
/// Pointers: `p` must be NULL or valid for reads of one properly aligned `T`.
pub(crate) unsafe fn read<T: Copy>(p: *const T) -> Option<T> {
    // SAFETY: per this function's contract, a non-NULL `p` is valid for reads.
    unsafe { p.as_ref().copied() }
}

/// Write `v` to `p` when `p` is not NULL (optional outputs).
///
/// Pointers: `p` must be NULL or valid for writes of one properly aligned `T`.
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
/// that does not `fits` are `None` (entry points refuse such counts by `counts` first,
/// with their own status).
///
/// Pointers: A non-NULL `p` must be valid for reads of `n` properly aligned `T`s for `'a`.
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

/// True when address `address` is not a multiple of `align` (a power of two).
pub(crate) fn misaligned(address: usize, align: usize) -> bool {
    address & align.wrapping_sub(1) != 0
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

/// The start of every entry point: refuse the first argument of `args` that is not NULL and
/// not aligned for its type, with `MISALIGNED_ARGUMENT`, its position and its address (in
/// `diag` when `diag` is itself NULL or aligned; `args` lists `diag` too), then wrap `diag`
/// for the rest of the call. Nothing after it forms a reference or a slice from a misaligned pointer.
///
/// Pointers: `diag` must be NULL, misaligned (then it is never written), or valid for writes of one
/// `SsmlpDiagnostics` for the rest of the call.
pub(crate) unsafe fn enter(
    diag: *mut crate::types::SsmlpDiagnostics,
    args: &[PtrArg],
) -> Result<Diag, crate::status::SsmlpStatus> {
    let diag_ok = !misaligned(
        diag as usize,
        core::mem::align_of::<crate::types::SsmlpDiagnostics>(),
    );
    // SAFETY: an aligned `diag` is NULL or writable for the call per the contract; a
    // misaligned one is replaced by NULL.
    let d = unsafe { Diag::new(if diag_ok { diag } else { core::ptr::null_mut() }) };
    match args.iter().find(|a| misaligned(a.address, a.align)) {
        None => Ok(d),
        Some(bad) => Err(d.refuse(
            crate::status::SsmlpStatus::MisalignedArgument,
            bad.position,
            bad.address as f64,
        )),
    }
}

/// A count argument as `counts` sees it: its value, whether it is allowed (it fits the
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
/// position and its value, before any slice is made from it.
pub(crate) fn counts(diag: Diag, args: &[CountArg]) -> Result<(), crate::status::SsmlpStatus> {
    match args.iter().find(|a| !a.ok) {
        None => Ok(()),
        Some(bad) => Err(diag.refuse(
            crate::status::SsmlpStatus::InvalidCount,
            bad.position,
            bad.n as f64,
        )),
    }
}

/// The position of the first NULL of `(is_null, position)` pairs.
pub(crate) fn first_null(ptrs: &[(bool, u32)]) -> Option<u32> {
    ptrs.iter().find(|(null, _)| *null).map(|(_, at)| *at)
}

//! Caller-owned workspaces (c-abi.md §1 "Ownership"): a struct of a tag word and an opaque
//! body that the library views as one of the core's scratch types. One init and one lookup
//! serve every kind (the section, wave and time-domain-building workspaces); what differs
//! between them, the reason all-zero bytes are a valid empty scratch, is stated where each
//! implements [`Tagged`].

use crate::diag::Diag;
use crate::status::SsmlpStatus;
use crate::types::SsmlpDiagnostics;

/// A caller-owned workspace struct of the C ABI.
///
/// # Safety
///
/// For any `ws` valid for writes of one `Self`, [`Tagged::body`] points into it at
/// `size_of::<Inner>()` bytes aligned for `Inner`, disjoint from the tag word; all-zero
/// bytes there are a valid `Inner` (an empty scratch); `TAG` is not 0, so zeroed or foreign
/// memory is never taken for an initialised workspace.
pub(crate) unsafe trait Tagged: Sized {
    /// The core's scratch the body holds.
    type Inner;
    /// What the init writes to the tag word.
    const TAG: u64;
    /// The tag word of `ws`.
    ///
    /// Pointers: `ws` points at a `Self` (it is not read).
    unsafe fn tag(ws: *mut Self) -> *mut u64;
    /// The body of `ws`.
    ///
    /// Pointers: `ws` points at a `Self` (it is not read).
    unsafe fn body(ws: *mut Self) -> *mut Self::Inner;
}

/// The positions of an init's four arguments (`abi_major`, `size`, `ws`, `diag`).
pub(crate) struct InitAt {
    pub(crate) abi_major: u32,
    pub(crate) size: u32,
    pub(crate) ws: u32,
    pub(crate) diag: u32,
}

/// The `InitAt` of the calling init, from its `at` module.
macro_rules! init_at {
    () => {
        $crate::workspace::InitAt {
            abi_major: at::abi_major,
            size: at::size,
            ws: at::ws,
            diag: at::diag,
        }
    };
}

/// Initialise the workspace `ws`: refuse a misaligned or NULL `ws`, an `abi_major` that is
/// not this library's and a `size` that is not `size_of::<W>()` (naming the argument), then
/// zero the body in place (a large scratch never passes through the stack) and write the
/// tag.
///
/// Pointers: `ws` NULL or valid for writes of `size` bytes; `diag` NULL or writable.
pub(crate) unsafe fn init<W: Tagged>(
    abi_major: u32,
    size: usize,
    ws: *mut W,
    diag: *mut SsmlpDiagnostics,
    at: InitAt,
) -> SsmlpStatus {
    let args = [crate::ptr::arg(ws, at.ws), crate::ptr::arg(diag, at.diag)];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag: Diag = match unsafe { crate::ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if ws.is_null() {
        return diag.null(at.ws);
    }
    if let Err(s) = crate::version::check_layout::<W>(diag, abi_major, at.abi_major, size, at.size)
    {
        return s;
    }
    // SAFETY: `ws` is aligned (checked) and valid for writes of `size` = `size_of::<W>()`
    // bytes (checked against the contract), so its body and tag are writable; all-zero bytes
    // are a valid `Inner` by `Tagged`'s contract.
    unsafe {
        W::body(ws)
            .cast::<u8>()
            .write_bytes(0, core::mem::size_of::<W::Inner>());
        W::tag(ws).write(W::TAG);
    }
    diag.succeed()
}

/// The initialised scratch behind `ws`: `NULL_ARGUMENT` for NULL, `INVALID_ARGUMENT` when its
/// init has not tagged it.
///
/// Pointers: `ws` NULL or valid for reads and writes of one `W`, aligned, not aliased for
/// `'a`.
pub(crate) unsafe fn get<'a, W: Tagged>(ws: *mut W) -> Result<&'a mut W::Inner, SsmlpStatus> {
    if ws.is_null() {
        return Err(SsmlpStatus::NullArgument);
    }
    // SAFETY: readable per the contract.
    if unsafe { W::tag(ws).read() } != W::TAG {
        return Err(SsmlpStatus::InvalidArgument);
    }
    // SAFETY: tagged, so `init` zeroed a valid `Inner` there (or a later call left one);
    // size, alignment and disjointness by `Tagged`'s contract; exclusive for `'a` per ours.
    Ok(unsafe { &mut *W::body(ws) })
}

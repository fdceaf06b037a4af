//! ABI version (c-abi.md §1 "Versioning"): the header's macros and the loaded library's value.

/// Major ABI version: changes when a signature or struct layout changes incompatibly (while
/// it is 0, as semver has it, the minor version changes instead).
pub const SSMLP_ABI_VERSION_MAJOR: u32 = 2;
/// Minor ABI version: additions only (at major 0: any change, breaking ones included).
pub const SSMLP_ABI_VERSION_MINOR: u32 = 0;

/// The loaded library's ABI version, `(major << 16) | minor`: compare with
/// `SSMLP_ABI_VERSION_MAJOR` from the header you compiled against.
#[no_mangle]
pub extern "C" fn ssmlp_abi_version() -> u32 {
    (SSMLP_ABI_VERSION_MAJOR << 16) | SSMLP_ABI_VERSION_MINOR
}

/// The check of a caller-owned workspace's init: `abi_major` (at position `at_major`) must be
/// `SSMLP_ABI_VERSION_MAJOR` and `size` (at `at_size`) the struct's `size_of::<T>()` as
/// this library was built; otherwise `SSMLP_STATUS_VERSION_MISMATCH` naming the argument.
pub(crate) fn check_layout<T>(
    diag: crate::diag::Diag,
    abi_major: u32,
    at_major: u32,
    size: usize,
    at_size: u32,
) -> Result<(), crate::status::SsmlpStatus> {
    let mismatch = crate::status::SsmlpStatus::VersionMismatch;
    if abi_major != SSMLP_ABI_VERSION_MAJOR {
        return Err(diag.refuse(mismatch, at_major, f64::from(abi_major)));
    }
    if size != core::mem::size_of::<T>() {
        return Err(diag.refuse(mismatch, at_size, size as f64));
    }
    Ok(())
}

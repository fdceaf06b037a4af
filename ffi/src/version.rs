//! ABI version (abi.md §1 "Versioning"): the header's macros and the loaded library's value.

/// Major ABI version: changes when a signature or struct layout changes incompatibly (while
/// it is 0, as semver has it, the minor version changes instead).
pub const SSMLP_ABI_VERSION_MAJOR: u32 = 1;
/// Minor ABI version: additions only (at major 0: any change, breaking ones included).
pub const SSMLP_ABI_VERSION_MINOR: u32 = 0;

/// The loaded library's ABI version, `(major << 16) | minor`: compare with
/// `SSMLP_ABI_VERSION_MAJOR` from the header you compiled against.
#[no_mangle]
pub extern "C" fn ssmlp_abi_version() -> u32 {
    (SSMLP_ABI_VERSION_MAJOR << 16) | SSMLP_ABI_VERSION_MINOR
}

//! # ssmlp-ffi — the C ABI of ssmlp
//!
//! Conventions (c-abi.md §1): functions `ssmlp_<concept>_<verb>`, types `Ssmlp<Name>`,
//! constants `SSMLP_<NAME>`; every fallible function returns an `SsmlpStatus` (`int32_t`:
//! 0 success, negative caller errors, positive numerical outcomes); every pointer is checked;
//! outputs are written only on success; an optional caller-owned `SsmlpDiagnostics` names
//! the offending argument, index and value. There are no globals and no heap: every call is
//! reentrant. The header `include/ssmlp.h` is generated from this crate by cbindgen.
//!
//! The C static library is this crate built with `--features panic-handler` under the
//! `release-lto` profile (panic = "abort"): see docs/c-abi.md §3.
#![no_std]
#![deny(missing_docs)]
// The doc comments of the exported items become the C header's comments, written for C: each
// unsafe entry point states its pointer contract in a "Pointers:" paragraph, not a rustdoc
// "# Safety" heading.
#![allow(clippy::missing_safety_doc)]

#[macro_use]
mod ptr;
#[macro_use]
mod workspace;
mod diag;
// In the order of the pipeline, which is the header's order: what every call shares first,
// then the ship at rest, the ground, the sections, the ship in waves, the sea's statistics and
// the time domain; the 6×6 solve last.
pub mod version;
// Statuses and their messages.
pub mod status;
// Shared C types.
pub mod types;
// Unit conversions.
pub mod units;
// Hull, loading, grounding, rules, salvage.
pub mod statics;
// The soil under the contacts.
pub mod soil;
// One section's hydrodynamics.
pub mod section;
// Condition, strips, motions, loads.
pub mod waves;
// Spectra and statistics.
pub mod spectra;
// The time domain.
pub mod simulation;
// The 6×6 complex solve.
pub mod solve;

pub use section::*;
pub use simulation::*;
pub use soil::*;
pub use solve::*;
pub use spectra::*;
pub use statics::*;
pub use status::*;
pub use types::*;
pub use units::*;
pub use version::*;
pub use waves::*;

#[cfg(all(feature = "panic-handler", not(panic = "abort")))]
compile_error!(
    "the panic-handler feature needs panic = \"abort\": unwinding into C is undefined behaviour"
);

/// The panic handler of the static library. CI proves it unreachable (c-abi.md §2 item 4): with
/// `panic-never`, it calls a symbol that does not exist, so any surviving panic path fails the
/// link check.
#[cfg(feature = "panic-handler")]
#[panic_handler]
fn panic(_info: &core::panic::PanicInfo) -> ! {
    #[cfg(feature = "panic-never")]
    {
        extern "C" {
            fn ssmlp_ffi_panic_path_reachable() -> !;
        }
        // SAFETY: never defined; its presence in the link is the failure this feature detects.
        unsafe { ssmlp_ffi_panic_path_reachable() }
    }
    #[cfg(not(feature = "panic-never"))]
    {
        extern "C" {
            fn abort() -> !;
        }
        // SAFETY: C's abort() takes no arguments and does not return.
        unsafe { abort() }
    }
}

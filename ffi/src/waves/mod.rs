//! The ship in waves through the C ABI (hydrodynamics.md §4–5, §8–9): condition →
//! hydrodynamics → responses → sectional loads → statistics.
//!
//! The strip-theory stage needs a large scratch area, `SsmlpWaveWorkspace`, which the caller
//! owns (static storage or the heap; it is too large for most thread stacks) and initialises
//! once with `ssmlp_wave_workspace_init`. Hydrodynamics are computed once per condition and
//! frequency × heading grid and reused by the responses (across soils and reactions) and the
//! loads.

use crate::diag::{finish, Diag};
use crate::ptr;
use crate::section::SsmlpEnvironment;
use crate::soil::SsmlpSoil;
use crate::statics::{core_hull, equilibrium_from, SsmlpEquilibrium, SsmlpHull, SsmlpLoading};
use crate::status::{first_invalid, SsmlpStatus};
use crate::types::{SsmlpComplex, SsmlpDiagnostics};
use ssmlp_core::conventions::Vec3;
use ssmlp_core::dynamics::{
    self, Condition, Contact, ExtraTerms, Hydrodynamics, Response, RigidBody, Seabed,
    SectionMethod, StripRecord, SweepRecord, Workspace, MAX_CONTACTS,
};
use ssmlp_core::hull::{Hull, MAX_STATIONS};
use ssmlp_core::linalg::{Vec6, C64};
use ssmlp_core::loading::Loading;
use ssmlp_core::section::close_fit::CloseFitWorkspace;
use ssmlp_core::soil::{ContactPatch, Soil};
use ssmlp_core::strips::LewisWorkspace;
use ssmlp_core::wave_loads::{self, SectionalLoads};
use ssmlp_core::{Error, Field};

/// Most contacts of a condition (two pinnacles).
pub const SSMLP_MAX_CONTACTS: usize = 2;
const _: () = assert!(SSMLP_MAX_CONTACTS == MAX_CONTACTS);

/// Size of the wave workspace in 64-bit words (`sizeof(SsmlpWaveWorkspace)` is 8 more
/// bytes: the initialisation tag). Exactly the workspace of a 64-bit target; 32-bit targets
/// (smaller `usize` fields) use a little less of it, so the C struct is the same everywhere.
pub const SSMLP_WAVE_WORKSPACE_WORDS: usize = 443652;
const _: () = assert!(SSMLP_WAVE_WORKSPACE_WORDS * 8 >= core::mem::size_of::<WaveScratch>());
#[cfg(target_pointer_width = "64")]
const _: () = assert!(SSMLP_WAVE_WORKSPACE_WORDS * 8 == core::mem::size_of::<WaveScratch>());
const _: () = assert!(core::mem::align_of::<WaveScratch>() <= 8);

/// What an `SsmlpWaveWorkspace` holds: the scratch of both section methods.
pub(crate) struct WaveScratch {
    lewis: LewisWorkspace,
    close_fit: CloseFitWorkspace,
}

impl WaveScratch {
    /// The core's view of it.
    pub(crate) fn view(&mut self) -> Workspace<'_> {
        Workspace::new(&mut self.lewis, &mut self.close_fit)
    }
}

/// Tag of an initialised workspace ("SSMLPWS1").
const WORKSPACE_TAG: u64 = 0x5353_4d4c_5057_5331;

// SAFETY: `body` is `opaque`, 8-aligned, at least the size of a `WaveScratch` whose alignment
// is ≤ 8 (asserted above), after the tag. Both its parts are plain numbers (f64, usize, u32
// in arrays and structs), `bool`s and fieldless enums whose first variant is 0, so all-zero
// bytes are a valid value: `LewisWorkspace::EMPTY` and an empty close-fit workspace.
unsafe impl crate::workspace::Tagged for SsmlpWaveWorkspace {
    type Inner = WaveScratch;
    const TAG: u64 = WORKSPACE_TAG;
    unsafe fn tag(ws: *mut Self) -> *mut u64 {
        // SAFETY: a place of `*ws`, not read.
        unsafe { core::ptr::addr_of_mut!((*ws).tag) }
    }
    unsafe fn body(ws: *mut Self) -> *mut WaveScratch {
        // SAFETY: a place of `*ws`, not read.
        unsafe { core::ptr::addr_of_mut!((*ws).opaque).cast() }
    }
}

/// Caller-owned scratch of the wave stage (`SSMLP_WAVE_WORKSPACE_WORDS` words). Initialise once with
/// `ssmlp_wave_workspace_init`; one per thread; never shared between concurrent calls.
#[repr(C)]
pub struct SsmlpWaveWorkspace {
    /// Set by `ssmlp_wave_workspace_init`.
    pub tag: u64,
    /// Opaque.
    pub opaque: [u64; SSMLP_WAVE_WORKSPACE_WORDS],
}

/// Initialise a caller-owned wave workspace. `abi_major` = `SSMLP_ABI_VERSION_MAJOR` and
/// `size` = `sizeof(SsmlpWaveWorkspace)` as compiled; a mismatch is
/// `SSMLP_STATUS_VERSION_MISMATCH`.
///
/// Pointers: `ws` NULL or valid for writes of `size` bytes, 8-byte aligned.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_workspace_init(
    abi_major: u32,
    size: usize,
    ws: *mut SsmlpWaveWorkspace,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(abi_major, size, ws, diag);
    // SAFETY: the contract of this function is `init`'s.
    unsafe { crate::workspace::init(abi_major, size, ws, diag, init_at!()) }
}

/// The initialised workspace behind `ws`: `NULL_ARGUMENT` for NULL, `INVALID_ARGUMENT` when
/// `ssmlp_wave_workspace_init` has not tagged it.
///
/// Pointers: `ws` NULL or valid for reads and writes of one `SsmlpWaveWorkspace`, not aliased.
pub(crate) unsafe fn workspace<'a>(
    ws: *mut SsmlpWaveWorkspace,
) -> Result<&'a mut WaveScratch, SsmlpStatus> {
    // SAFETY: the contract of this function is `get`'s.
    unsafe { crate::workspace::get(ws) }
}

// The bulk outputs are the core's own `repr(C)` types, passed in place (no copies, no
// scratch): the C twins must match them field by field.
const _: () = {
    use core::mem::{align_of, offset_of, size_of};
    assert!(size_of::<SsmlpHydrodynamics>() == size_of::<Hydrodynamics>());
    assert!(align_of::<SsmlpHydrodynamics>() == align_of::<Hydrodynamics>());
    assert!(offset_of!(SsmlpHydrodynamics, damping) == offset_of!(Hydrodynamics, damping));
    assert!(offset_of!(SsmlpHydrodynamics, exciting) == offset_of!(Hydrodynamics, exciting));
    assert!(size_of::<SsmlpResponse>() == size_of::<Response>());
    assert!(align_of::<SsmlpResponse>() == align_of::<Response>());
    assert!(offset_of!(SsmlpResponse, contact_force) == offset_of!(Response, contact_force));
    assert!(offset_of!(SsmlpResponse, n_contacts) == offset_of!(Response, n_contacts));
    assert!(offset_of!(SsmlpResponse, rcond) == offset_of!(Response, rcond));
    assert!(size_of::<SsmlpSectionalLoads>() == size_of::<SectionalLoads>());
    assert!(align_of::<SsmlpSectionalLoads>() == align_of::<SectionalLoads>());
    assert!(
        offset_of!(SsmlpSectionalLoads, vertical_shear)
            == offset_of!(SectionalLoads, vertical_shear)
    );
    assert!(
        offset_of!(SsmlpSectionalLoads, vertical_moment)
            == offset_of!(SectionalLoads, vertical_moment)
    );
    assert!(
        offset_of!(SsmlpSectionalLoads, horizontal_shear)
            == offset_of!(SectionalLoads, horizontal_shear)
    );
    assert!(
        offset_of!(SsmlpSectionalLoads, horizontal_moment)
            == offset_of!(SectionalLoads, horizontal_moment)
    );
    assert!(offset_of!(SsmlpSectionalLoads, torsion) == offset_of!(SectionalLoads, torsion));
    assert!(offset_of!(SsmlpSectionalLoads, closure) == offset_of!(SectionalLoads, closure));
    assert!(size_of::<SsmlpStripRecord>() == size_of::<StripRecord>());
    assert!(align_of::<SsmlpStripRecord>() == align_of::<StripRecord>());
    assert!(offset_of!(SsmlpStripRecord, a33) == offset_of!(StripRecord, a33));
    assert!(offset_of!(SsmlpStripRecord, flags) == offset_of!(StripRecord, flags));
    assert!(size_of::<SsmlpStationForce>() == size_of::<[C64; 4]>());
    assert!(align_of::<SsmlpStationForce>() == align_of::<[C64; 4]>());
    assert!(offset_of!(SsmlpStationForce, roll) == 3 * size_of::<C64>());
};

/// The caller's bulk output buffer as a slice of the core's own type `T` (layouts asserted
/// above): NULL `out` or `out_len` refused, `*out_len = needed`, and a `capacity` below
/// `needed` refused as `SSMLP_STATUS_BUFFER_TOO_SMALL`; `at` = the positions of `out`,
/// `capacity` and `out_len`.
///
/// Pointers: `out` NULL or valid for `capacity` writes of `T` and overlapping no input; `out_len` NULL
/// or writable.
unsafe fn bulk_output<'a, T>(
    out: *mut T,
    capacity: usize,
    out_len: *mut usize,
    needed: usize,
    at: [u32; 3],
    diag: Diag,
) -> Result<&'a mut [T], SsmlpStatus> {
    let [at_out, at_capacity, at_out_len] = at;
    if out.is_null() || out_len.is_null() {
        return Err(diag.null(if out.is_null() { at_out } else { at_out_len }));
    }
    // SAFETY: `out_len` non-NULL and writable.
    unsafe { out_len.write(needed) };
    if capacity < needed {
        return Err(diag.refuse(SsmlpStatus::BufferTooSmall, at_capacity, needed as f64));
    }
    // SAFETY: valid for `needed` ≤ `capacity` writes, no overlap (the contract).
    Ok(unsafe { core::slice::from_raw_parts_mut(out, needed) })
}

// Along the pipeline (and so in the header): condition, grid, strips, motions, loads.
pub mod condition;
// The frequency × heading grid and the checks of the arrays structs hand in.
pub mod grid;
// The strip integrals of a condition.
pub mod hydrodynamics;
// The motions from them.
pub mod motions;
// The loads from the motions.
pub mod loads;

pub use condition::*;
pub use grid::*;
pub use hydrodynamics::*;
pub use loads::*;
pub use motions::*;

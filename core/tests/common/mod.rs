//! Heap storage for the core's caller-owned workspaces, for the core's own tests. The core
//! allocates nothing: its callers own the large scratch areas, and these tests give it
//! boxes, each built in place (a stack copy of the larger ones would overflow a test thread).

// Each test binary uses its own part of this module.
#![allow(dead_code)]

use ssmlp_core::dynamics::{LewisWorkspace, Workspace};
use ssmlp_core::section::close_fit::CloseFitWorkspace;
use ssmlp_core::time_domain::model::{BuildWorkspace, Model};

/// Types whose all-zero bytes are a valid, empty value: plain numbers, counts, `bool`s and
/// fieldless enums whose first variant is 0, in structs and arrays (the same property the C
/// ABI's workspace initialisers rely on).
///
/// # Safety
/// Implement only for such types.
unsafe trait ZeroIsEmpty {}

// SAFETY: nothing prepared and nothing solved is all zeros (ffi/src/section.rs relies on it).
unsafe impl ZeroIsEmpty for CloseFitWorkspace {}
// SAFETY: an empty model is all zeros: numbers, counts and arrays of them, no references.
unsafe impl ZeroIsEmpty for Model {}
// SAFETY: the building scratch is numbers and counts in arrays.
unsafe impl ZeroIsEmpty for BuildWorkspace {}

/// An empty `T` on the heap, zeroed in place.
fn boxed_empty<T: ZeroIsEmpty>() -> Box<T> {
    let mut b = Box::<T>::new_uninit();
    // SAFETY: `T: ZeroIsEmpty`, so the zeroed bytes are a valid `T`.
    unsafe {
        b.as_mut_ptr().write_bytes(0, 1);
        b.assume_init()
    }
}

/// The wave stage's scratch, for both section methods.
pub struct WaveScratch {
    lewis: Box<LewisWorkspace>,
    close_fit: Box<CloseFitWorkspace>,
}

impl WaveScratch {
    /// Empty workspaces.
    pub fn new() -> WaveScratch {
        WaveScratch {
            lewis: Box::new(LewisWorkspace::EMPTY),
            close_fit: boxed_empty(),
        }
    }

    /// The core's view of them.
    pub fn view(&mut self) -> Workspace<'_> {
        Workspace::new(&mut self.lewis, &mut self.close_fit)
    }
}

/// An empty time-domain model.
pub fn time_domain_model() -> Box<Model> {
    boxed_empty()
}

/// An empty time-domain building scratch.
pub fn time_domain_scratch() -> Box<BuildWorkspace> {
    boxed_empty()
}

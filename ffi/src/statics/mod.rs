//! The grounded ship at rest through the C ABI (docs/statics.md): hull, hydrostatics,
//! loading, the four grounding scenarios, still-water loads,
//! rule and Paik–Pedersen moments, tide, lightering, stability aground, freeing force.

use crate::diag::Diag;
use crate::ptr;
use crate::section::SsmlpEnvironment;
use crate::status::{first_invalid, SsmlpStatus};
use crate::types::SsmlpDiagnostics;
use ssmlp_core::environment::Environment;
use ssmlp_core::error::{finite, positive};
use ssmlp_core::hull::{Hull, Hydrostatics, MAX_OFFSETS, MAX_STATIONS};
use ssmlp_core::loading::Loading;
use ssmlp_core::statics::grounding::{
    self as core_grounding, Equilibrium, Grounding, Observation, Scenario,
};
use ssmlp_core::statics::{loads, salvage as core_salvage, Distribution};
use ssmlp_core::units::nm_to_long_ton_ft;
use ssmlp_core::{rules as core_rules, Error, Field};

/// Where a field of the (hull, loading, env, grounding) arguments is, given their
/// positions: each struct's own fields are its own; anything else the grounding's.
#[derive(Clone, Copy)]
pub(crate) struct StaticsAt {
    hull: u32,
    loading: u32,
    env: u32,
    rest: u32,
}

impl StaticsAt {
    fn of(self, f: Field) -> u32 {
        match f {
            Field::StationPosition
            | Field::OffsetHeight
            | Field::HalfBreadth
            | Field::Perpendiculars
            | Field::Length
            | Field::Count => self.hull,
            Field::Mass | Field::CentreOfGravity => self.loading,
            Field::WaterDensity | Field::Gravity | Field::WaterDepth => self.env,
            _ => self.rest,
        }
    }
}

/// The `StaticsAt` of an entry point taking (hull, loading, env, grounding), from its `at`
/// module.
macro_rules! statics_at {
    () => {
        StaticsAt {
            hull: at::hull,
            loading: at::loading,
            env: at::env,
            rest: at::grounding,
        }
    };
}

/// A scalar argument's own check, for `first_invalid`.
fn own<T>(at: u32, r: ssmlp_core::Result<T>) -> (u32, ssmlp_core::Result<()>) {
    (at, r.map(drop))
}

/// Write `conv(v)` to `out` and succeed, or report the error.
///
/// Pointers: `out` must be non-NULL and writable.
unsafe fn finish<T, U>(
    r: ssmlp_core::Result<T>,
    conv: impl FnOnce(&T) -> U,
    out: *mut U,
    diag: Diag,
    arg_of: impl Fn(Field) -> u32,
) -> SsmlpStatus {
    match r {
        Ok(v) => {
            // SAFETY: forwarded contract.
            unsafe { out.write(conv(&v)) };
            diag.succeed()
        }
        Err(e) => diag.fail(e, arg_of),
    }
}

// In the order the statics are worked out (and so in the header).
pub mod hull;
// What she carries.
pub mod loading;
// Where she sits.
pub mod grounding;
// What the rules allow.
pub mod rules;
// What the salvor does.
pub mod salvage;

pub use grounding::*;
pub use hull::*;
pub use loading::*;
pub use rules::*;
pub use salvage::*;

//! Two-dimensional section hydrodynamics (hydrodynamics.md §1–2, §6): the Lewis form of a
//! grounded section from its beam, draft and area, and the Ursell–Tasai multipole solution
//! for its added mass, damping and radiation potentials in deep water.
//!
//! - [`lewis`]: the conformal Lewis map, its admissible range and the shape flags.
//! - [`multipole`]: the radiation problems (heave; sway and roll) by multipoles.
//! - [`coefficients`]: the per-unit-length coefficients in ship axes, their transfer.

pub mod close_fit;
pub mod coefficients;
pub mod excitation;
pub mod lewis;
pub mod multipole;

pub use coefficients::{
    default_multipoles, section_coefficients, transfer_roll, SectionCoefficients,
    DEFAULT_MULTIPOLES, XI_MAX,
};
pub use excitation::{exciting_force, exciting_force_at_sine, SectionalForce};
pub use lewis::{LewisForm, SectionShape};
pub use multipole::{Potentials, SectionSolver, MAX_MULTIPOLES, MAX_NODES};

/// Flag: σ was outside the Lewis range and clipped to just inside it (area error reported).
pub const FLAG_SIGMA_CLIPPED: u32 = 1 << 0;
/// Flag: the Lewis contour's bottom is concave (deepest point off the centre line).
pub const FLAG_CONCAVE_BOTTOM: u32 = 1 << 1;
/// Flag: tumblehome (widest point below the waterline).
pub const FLAG_TUMBLEHOME: u32 = 1 << 2;
/// Flag: ξ above the solver's range; the infinite-frequency limit was used (b = 0).
pub const FLAG_ASYMPTOTE: u32 = 1 << 3;
/// Flag: the section has no draft or no beam (out of the water): all coefficients zero.
pub const FLAG_NO_DRAFT: u32 = 1 << 4;
/// Flag: an energy-balance residual exceeds 1e-3 (more multipoles needed).
pub const FLAG_POOR_CONVERGENCE: u32 = 1 << 5;
/// Flag: the water under the keel was less than the smallest keel gap; the section was
/// solved with that gap (close-fit, finite depth).
pub const FLAG_MIN_GAP: u32 = 1 << 6;

//! The ship in regular waves: zero-speed strip-theory assembly about a reference point R,
//! wave excitation at any heading, and the 6×6 complex motion solve (hydrodynamics.md §4–5).
//!
//! Axes (hydrodynamics.md §0): x forward, y to port, z up, origin at R on the still waterline above
//! `reference_x_m`. Every integral along the hull uses the one rule the statics use, the
//! trapezoidal rule over the hull's stations, so the restoring matrix and the static
//! equilibrium it linearises are consistent.
//!
//! Equation of motion (hydrodynamics.md §4): `[−ω²(M + A) + iω B + C + Kd] x = F`, with Kd the soil
//! impedance of every contact patch moved to R by `Tᵀ K T` (kinematics.rs).
//!
//! Reuse: [`hydrodynamics_sweep`] prepares each section once for a whole
//! frequency × heading grid (and [`hydrodynamics_sweep_recorded`] keeps the per-station strips
//! for the sectional loads), and [`solve_with`] reuses one frequency's hydrodynamics across
//! soils, embedments and static reactions. Viscous roll damping is a fraction of critical
//! ([`Condition::roll_damping_fraction`]). The sectional loads are in [`crate::wave_loads`],
//! the irregular-sea statistics in [`crate::spectra`].

use crate::conventions::Vec3;
use crate::environment::Environment;
use crate::error::{all_finite, finite, positive, Error, Field, Result};
use crate::hull::Hull;
use crate::kinematics::{impedance_about, point_motion};
use crate::linalg::{check_solution, mat6_mul_vec, Lu6, Mat6, Vec6, C64, MAT6_ZERO, VEC6_ZERO};
use crate::section::transfer_roll;
use crate::soil::{impedance, ContactPatch, Soil};
use crate::strips::Strip;
pub use crate::strips::{LewisWorkspace, Seabed, SectionMethod, Workspace};
use crate::surge::{soding_added_mass, FittedStations, PressureRule, Station, Stations};

/// Most contact patches of one grounding (two pinnacles).
pub const MAX_CONTACTS: usize = 2;

// Along the pipeline: the condition, its strip integrals, the motions from them.
mod condition;
// The strip integrals of a condition.
mod hydrodynamics;
// The motions from them.
mod motions;

pub use condition::*;
pub use hydrodynamics::*;
pub use motions::*;

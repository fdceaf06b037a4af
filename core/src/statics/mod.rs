//! The grounded ship at rest (docs/statics.md §2, the paper's "STATIC EQUILIBRIUM
//! CONDITION"): the four grounding scenarios from observed drafts or water depths, the
//! ground reaction, its centre and distribution, and the salvage figures that follow.
//!
//! - [`grounding`]: scenarios, observations, the equilibrium (lost buoyancy; Newton on trim
//!   when a single contact depth is known) and the contact patch for the soil model.
//! - [`distribution`]: how the reaction is spread (points, the shelf's middle-third rule).
//! - [`loads`]: still-water shear and bending at every station, closing at both ends.
//! - [`salvage`]: tide, lightering, stability aground, freeing force.

pub mod distribution;
pub mod grounding;
pub mod loads;
pub mod salvage;

pub use distribution::Distribution;
pub use grounding::{equilibrium, free_floating, Equilibrium, Grounding, Observation, Scenario};
pub use loads::{still_water_loads, StillWaterLoads};

#[cfg(test)]
mod tests;

//! The grounded ship in the time domain (docs/time-domain.md): Cummins' equation with the
//! radiation memory fitted to our own strip damping, a seeded irregular sea, a contact of
//! unilateral springs and dashpots that can lift off and pound, and the vertical shear and
//! bending moment at named stations from the frequency domain's own cut sum.
//!
//! - [`memory`]: retardation functions, the state-space fit, Ogilvie's check.
//! - [`sea`]: the seeded components of a long-crested sea.
//! - [`contact`]: the rows of springs of a contact patch.
//! - [`model`]: the model built from the frequency domain, and its linear prediction.
//! - [`simulation`]: the Newmark stepping, the record's samples and statistics.

pub mod contact;
pub mod memory;
pub mod model;
pub mod sea;
pub mod simulation;

#[cfg(test)]
mod tests;

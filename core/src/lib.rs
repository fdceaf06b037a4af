//! # ssmlp-core
//!
//! The numerical core of ssmlp, the Stranded Ship Motion and Loads Program: the steady-state
//! motions and loads of a ship aground in waves, after Simbulan, Brown, McQuillan &
//! Gutierrez, *Modeling Motion and Loads on Stranded Ships in Waves*, with the corrections of
//! the ssmlp specification.
//!
//! `#![no_std]`, no `alloc`, no `unsafe`: every function works on fixed-size data and
//! caller-owned buffers, returns a [`error::Result`], and never panics on bad input. SI units
//! throughout; conversions live in [`units`].
//!
//! Modules, by physical concept:
//! - [`units`], [`conventions`], [`environment`]: units, axes and DOF order, the water.
//! - [`linalg`]: the hand-written 6×6 complex LU.
//! - [`kinematics`]: rigid-body transfer of impedances, loads and motions between points.
//! - [`soil`]: Pais & Kausel soil impedance of the contact patch.
//! - [`section`], [`surge`]: 2-D added mass, damping and exciting forces of a section.
//! - [`hull`], [`loading`], [`statics`], [`rules`]: hydrostatics, grounding, still-water
//!   loads, salvage sums and the rule moments.
//! - [`dynamics`]: the strip-theory assembly and the motion solve in waves.
//! - [`spectra`]: wave spectra, response moments and short-term statistics, design crossings.
//! - [`wave_loads`]: sectional shear, bending and torsion in waves, with their closure.
//! - [`time_domain`]: Cummins' equation with a contact that can lift off, in irregular waves.
//!
//! ```
//! use ssmlp_core::soil::{impedance, ContactPatch, Soil, SoilKind};
//! use ssmlp_core::conventions::Vec3;
//! use ssmlp_core::units::ft_to_m;
//!
//! // The paper's barge in clay, 10 ft × 59.06 ft, 1 ft embedment (soil.md §11).
//! let patch = ContactPatch {
//!     length_m: ft_to_m(10.0),
//!     breadth_m: ft_to_m(59.06),
//!     embedment_m: ft_to_m(1.0),
//!     position: Vec3::default(),
//! };
//! let k = impedance(&Soil::preset(SoilKind::Clay), &patch, 1.0).unwrap();
//! let k33_kip_ft = k.at_base[2][2].re / ssmlp_core::units::KIP_N * ssmlp_core::units::FOOT_M;
//! assert!((k33_kip_ft / 2.2739e5 - 1.0).abs() < 1e-4);
//! ```
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
// Tests compare floats exactly where the result must be bit-identical (same inputs, same path).
#![cfg_attr(test, allow(clippy::float_cmp))]

pub mod conventions;
pub mod depth;
pub mod dynamics;
pub mod environment;
pub mod error;
pub mod hull;
pub mod kinematics;
pub mod linalg;
pub mod loading;
pub mod rules;
pub mod section;
pub mod soil;
pub mod special;
pub mod spectra;
pub mod statics;
pub mod strips;
pub mod surge;
pub mod time_domain;
pub mod units;
pub mod wave_loads;

#[cfg(test)]
mod testutil;

pub use error::{Error, Field, Result};

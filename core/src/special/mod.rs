//! Special functions the hydrodynamics need.

pub mod e1;
pub mod gauss;
pub mod trig;

//! The fuzz targets' input: the driver the seeded tests share (`ssmlp::adversarial`).

pub use ssmlp::adversarial::{finite, ok_finite_or_untouched, Input};

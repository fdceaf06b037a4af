//! # ssmlp (host side)
//!
//! What the command-line program, the tests and the benchmarks share on a machine with `std`:
//! the paper's two cases ([`paper`]) and the whole wave pipeline on a frequency × heading
//! grid with its statistics ([`pipeline`]). The physics lives in `ssmlp-core` (no_std, no
//! heap); this crate only owns the buffers and strings the pipeline around it.

pub mod paper;
pub mod pipeline;

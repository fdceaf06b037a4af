//! # ssmlp (host side)
//!
//! What the command-line program, the tests and the benchmarks share on a machine with `std`:
//! the paper's two cases ([`paper`]), the whole wave pipeline on a frequency × heading grid
//! with its statistics ([`pipeline`]), and the command-line program's parts: case files
//! ([`case`]), the analysis of one case ([`analysis`]), its report, tables and plots
//! ([`report`], [`tables`], [`plots`]), WAMIT exports ([`wamit`]), the files of a run ([`output`])
//! sweeps ([`sweep`]) and the time-domain simulation ([`simulate`]); and the adversarial input
//! the fuzz targets and the seeded tests share ([`adversarial`]). The physics lives in `ssmlp-core` (no_std, no heap); this crate
//! only owns the buffers, files and strings around it.

pub mod adversarial;
pub mod analysis;
pub mod case;
pub mod input;
pub mod output;
pub mod paper;
pub mod pipeline;
pub mod plots;
pub mod record;
pub mod report;
pub mod simulate;
pub mod strength;
pub mod summary;
pub mod sweep;
pub mod tables;
pub mod unit_system;
pub mod wamit;

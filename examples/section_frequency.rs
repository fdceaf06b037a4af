//! One section-frequency of the paper barge's midsection (B = 59.06 ft, T = 8.98 ft, σ = 1,
//! ω = 1 rad/s, default multipoles), for counting instructions:
//!
//! ```sh
//! cargo build --release --example section_frequency
//! valgrind --tool=callgrind --toggle-collect='*SectionSolver*solve*' \
//!     target/release/examples/section_frequency
//! ```
//!
//! Only the per-frequency solve is collected (with fat LTO the `coefficients` wrapper is
//! inlined); the per-section preparation runs outside it.

use ssmlp_core::environment::Environment;
use ssmlp_core::section::{SectionShape, SectionSolver};
use std::hint::black_box;

fn main() {
    let env = Environment::default();
    let (b, t) = (59.06 * 0.3048, 8.98 * 0.3048);
    let shape = SectionShape {
        beam_m: b,
        draft_m: t,
        area_m2: b * t,
    };
    let mut solver = Box::new(SectionSolver::EMPTY);
    if let Err(e) = solver.prepare_shape(&shape, 0, 3.0) {
        eprintln!("prepare: {e:?}");
        std::process::exit(1);
    }
    match solver.coefficients(&env, black_box(1.0), None) {
        Ok(c) => println!("a33 = {:.6e} kg/m, b33 = {:.6e} kg/(m s)", c.a33, c.b33),
        Err(e) => {
            eprintln!("coefficients: {e:?}");
            std::process::exit(1);
        }
    }
}

//! `cargo bench`: speed of the core's building blocks, printed (not asserted). Each figure is
//! the median over 15 batches of the time per call, single-threaded.

use ssmlp_core::conventions::Vec3;
use ssmlp_core::linalg::{Lu6, Mat6, Vec6, C64};
use ssmlp_core::soil::{self, ContactPatch, Soil, SoilKind};
use std::hint::black_box;
use std::time::Instant;

/// Median ns per call of `f` over 15 batches of `n` calls.
fn time_ns(n: u32, mut f: impl FnMut()) -> f64 {
    let mut batches: Vec<f64> = (0..15)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..n {
                f();
            }
            t.elapsed().as_nanos() as f64 / f64::from(n)
        })
        .collect();
    batches.sort_by(f64::total_cmp);
    batches[7]
}

fn dynamic_system(omega: f64) -> Mat6 {
    // A complex symmetric system shaped like the equations of motion.
    core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            let s = 1.0 / (1.0 + (i + j) as f64);
            let d = if i == j { 10.0 + i as f64 } else { 0.0 };
            C64::new(d - omega * omega * s, omega * 0.3 * s)
        })
    })
}

fn main() {
    let a = dynamic_system(0.7);
    let b: Vec6 = core::array::from_fn(|i| C64::new(1.0 + i as f64, -0.5));
    let solve = time_ns(200_000, || {
        let lu = Lu6::factor(black_box(&a)).unwrap();
        black_box(lu.solve(black_box(&b)));
    });
    let factor = time_ns(200_000, || {
        black_box(Lu6::factor(black_box(&a)).unwrap());
    });
    let lu = Lu6::factor(&a).unwrap();
    let back = time_ns(500_000, || {
        black_box(lu.solve(black_box(&b)));
    });
    let rcond = time_ns(100_000, || {
        black_box(lu.rcond());
    });
    let clay = Soil::preset(SoilKind::Clay);
    let patch = ContactPatch {
        length_m: 3.048,
        breadth_m: 18.0,
        embedment_m: 0.3048,
        position: Vec3::new(25.45, 0.0, -2.0),
    };
    let imp = time_ns(200_000, || {
        black_box(soil::impedance(black_box(&clay), black_box(&patch), black_box(1.0)).unwrap());
    });
    println!("ssmlp core benchmarks (median of 15 batches, single thread)");
    println!("lu6 factor + solve (1 rhs)        {solve:>9.1} ns");
    println!("lu6 factor                        {factor:>9.1} ns");
    println!("lu6 solve (factored, 1 rhs)       {back:>9.1} ns");
    println!("lu6 rcond (exact 1-norm)          {rcond:>9.1} ns");
    println!("soil impedance (6x6 + transfer)   {imp:>9.1} ns");
}

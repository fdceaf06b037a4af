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
    sections();
    close_fit_sections();
    close_fit_barge_set();
    motions();
    pipeline_stages();
    command_line();
    time_domain();
}

/// The time domain on the built-in barge (the bow on its shelf, clay, Hs 5 ft one-parameter
/// sea from the beam, 200 components): building the model (both sweeps, the fit, the
/// operators) and a 3-hour record at the default step, with the contact free to lift off and
/// linear, sampling the statistics every fourth step as `ssmlp simulate` does.
fn time_domain() {
    use ssmlp::case::Case;
    use ssmlp::simulate::{model, Request};
    use ssmlp_core::time_domain::simulation::{ContactLaw, Simulation};
    let case = Case::built_in().unwrap();
    let req = Request {
        sea: 0,
        heading_rad: 90f64.to_radians(),
        duration_s: 3.0 * 3600.0,
        seed: 1,
        lift_off: true,
    };
    let t0 = Instant::now();
    let (m, _) = model(&case, &req).unwrap();
    let t_model = t0.elapsed().as_secs_f64();
    let h = m.default_step_s();
    let n = ((3.0 * 3600.0 + case.simulation.ramp_s) / h) as usize;
    println!();
    println!("ssmlp simulate, built-in barge, beam seas, Hs 5 ft, 200 components, single thread:");
    println!("  model (sweeps, memory fit, operators)  {t_model:.2} s");
    for lift_off in [true, false] {
        let mut sim =
            Simulation::new(&m, h, case.simulation.ramp_s, ContactLaw { lift_off }).unwrap();
        let t = Instant::now();
        for _ in 0..n {
            black_box(sim.step(&m).unwrap());
        }
        let secs = t.elapsed().as_secs_f64();
        println!(
            "  3-hour record, {}  {secs:.2} s ({n} steps of {h:.4} s, {:.2} µs a step; {} lift-offs)",
            if lift_off { "lift-off allowed" } else { "linear contact  " },
            1e6 * secs / n as f64,
            sim.stats.events[0].lift_offs
        );
    }
}

/// The whole wave stage of one grounded condition, per stage: the paper's barge (Table 2 row
/// 3, 41 stations), clay, 1 ft, 196 frequencies × 7 headings; hydrodynamics recorded once,
/// motions, sectional loads from the record, and the bending-moment statistics of 7 sea
/// states at every station and heading.
fn pipeline_stages() {
    use ssmlp::paper;
    use ssmlp::pipeline::{self, Grid};
    use ssmlp_core::spectra::{Spectrum, Statistic, THREE_HOURS_S};
    let barge = paper::barge().unwrap();
    let eq = paper::barge_equilibrium(&barge, 3).unwrap();
    let g = barge.grounded(eq, Soil::preset(SoilKind::Clay), 0.3048);
    let cond = barge.condition(&g).unwrap();
    let grid = Grid::new(
        0.10,
        0.02,
        196,
        &[0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0],
    );
    let t0 = Instant::now();
    let hydro = pipeline::hydrodynamics(&cond, &grid).unwrap();
    let t_h = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let resp = pipeline::responses(&cond, &grid, &hydro).unwrap();
    let t_r = t1.elapsed().as_secs_f64();
    let t2 = Instant::now();
    let loads = pipeline::loads(&cond, &barge.loading, &grid, &hydro, &resp, 2.737).unwrap();
    let t_l = t2.elapsed().as_secs_f64();
    let still = vec![0.0; loads[0].n as usize];
    let t3 = Instant::now();
    let mut checksum = 0.0;
    for ih in 0..grid.headings.len() {
        for hs in 1..=7 {
            let s = Spectrum::OneParameter {
                hs_m: 0.3048 * hs as f64,
            };
            let m = pipeline::moment_in_sea(
                &grid,
                &loads,
                ih,
                &still,
                &s,
                9.80665,
                THREE_HOURS_S,
                Statistic::MostProbableMaximum,
            )
            .unwrap();
            checksum += m.max_total.abs();
        }
    }
    let t_s = t3.elapsed().as_secs_f64();
    println!();
    println!("one grounded condition end to end (paper barge, 41 stations, 196 x 7):");
    println!("  hydrodynamics (recorded sweep)     {t_h:.3} s");
    println!("  motions and contact forces         {t_r:.3} s");
    println!("  sectional loads (from the record)  {t_l:.3} s");
    println!("  BM statistics, 7 seas x 7 headings {t_s:.3} s");
    println!(
        "  total                              {:.3} s (checksum {checksum:.4e})",
        t_h + t_r + t_l + t_s
    );
}

/// The motion solve on the barge (41 stations): one frequency-heading with no reuse, then one
/// grounded condition on the grid (196 frequencies 0.10–4.00 rad/s × 7 headings
/// 0–180°) with the sections prepared once, then the paper's 364-condition study (4 soils ×
/// 13 embedments 0–6 ft × the 7 headings) reusing the hydrodynamics across soils.
fn motions() {
    use ssmlp_core::dynamics::{
        hydrodynamics_sweep, solve_headings, solve_motions, solve_with, Contact, Hydrodynamics,
    };
    use ssmlp_core::environment::Environment;
    use ssmlp_core::hull::Hull;
    let (l, b, t) = (177.15 * 0.3048, 59.06 * 0.3048, 8.98 * 0.3048);
    let hull = Hull::box_barge(l, b, 13.153 * 0.3048, 41).unwrap();
    let env = Environment::default();
    let floating = floating_barge(&hull, env, t);
    let mut scratch = ssmlp::pipeline::WaveScratch::new();
    let mut ws = scratch.view();
    let mut omega = 0.1;
    let per_call = time_ns(20, || {
        omega = if omega > 4.0 { 0.1 } else { omega + 0.05 };
        black_box(solve_motions(&floating, black_box(omega), 0.5, &mut ws).unwrap());
    });
    println!();
    println!(
        "motions, barge 41 stations, one frequency-heading, no reuse: {:.2} ms",
        per_call / 1e6
    );

    // A grounded condition: contact 10 ft long at 0.8 L, 2 MN static reaction, R above it.
    let x_c = hull.x_ap + 0.8 * l;
    let reaction = 2.0e6;
    let buoyancy = env.water_density_kg_m3 * l * b * t * env.gravity_m_s2;
    let weight = buoyancy + reaction;
    let contact = |kind: SoilKind, e: f64| Contact {
        soil: Soil::preset(kind),
        patch: ContactPatch {
            length_m: 3.048,
            breadth_m: b,
            embedment_m: e,
            position: Vec3::new(x_c, 0.0, 0.0),
        },
        static_reaction_n: reaction,
        static_reaction_x_m: x_c,
    };
    let omegas: Vec<f64> = (0..196).map(|i| 0.10 + 0.02 * i as f64).collect();
    let headings: Vec<f64> = (0..7).map(|i| f64::to_radians(30.0 * i as f64)).collect();
    let mut grounded = floating;
    grounded.body.mass_kg = weight / env.gravity_m_s2;
    grounded.body.cog_x_m = (buoyancy * (hull.x_ap + 0.5 * l) + reaction * x_c) / weight;
    grounded.reference_x_m = x_c;
    let clay = [contact(SoilKind::Clay, 0.3048)];
    grounded.contacts = &clay;
    let mut hydro = vec![Hydrodynamics::ZERO; omegas.len() * headings.len()];
    let t0 = Instant::now();
    hydrodynamics_sweep(&grounded, &omegas, &headings, &mut ws, &mut hydro).unwrap();
    let t_hydro = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let mut checksum = 0.0;
    let nh = headings.len();
    let mut resp = vec![solve_with(&grounded, omegas[0], &hydro[0]).unwrap(); nh];
    for (iw, &w) in omegas.iter().enumerate() {
        // One factored system per frequency for its headings (solve_headings).
        solve_headings(&grounded, w, &hydro[iw * nh..(iw + 1) * nh], &mut resp).unwrap();
        checksum += resp.iter().map(|r| r.motion[2].norm()).sum::<f64>();
    }
    let t_solve = t1.elapsed().as_secs_f64();
    println!(
        "one grounded condition, 196 x 7: hydrodynamics {t_hydro:.3} s + soil, restoring and \
         6x6 solves {t_solve:.3} s = {:.3} s (checksum {checksum:.4e})",
        t_hydro + t_solve
    );
    let t2 = Instant::now();
    let mut n = 0;
    for kind in [
        SoilKind::Clay,
        SoilKind::Sand,
        SoilKind::SoftRock,
        SoilKind::HardRock,
    ] {
        for ie in 0..13 {
            let c = [contact(kind, 0.3048 * 0.5 * ie as f64)];
            let mut cond = grounded;
            cond.contacts = &c;
            for (iw, &w) in omegas.iter().enumerate() {
                solve_headings(&cond, w, &hydro[iw * nh..(iw + 1) * nh], &mut resp).unwrap();
                checksum += resp.iter().map(|r| r.motion[2].norm()).sum::<f64>();
            }
            n += headings.len();
        }
    }
    let t_study = t2.elapsed().as_secs_f64();
    println!(
        "paper's study, {n} conditions x 196 frequencies: hydrodynamics {t_hydro:.3} s once + \
         {t_study:.3} s = {:.3} s (checksum {checksum:.4e})",
        t_hydro + t_study
    );
}

/// Section hydrodynamics: one section-frequency with N multipoles, and the free-floating box
/// barge set of the issue: 40 stations × 196 frequencies (0.10–4.00 rad/s), B = 59.06 ft,
/// T = 8.98 ft (σ = 1).
fn sections() {
    use ssmlp_core::environment::Environment;
    use ssmlp_core::section::{section_coefficients, SectionShape, SectionSolver};
    let env = Environment::default();
    let (b, t) = (59.06 * 0.3048, 8.98 * 0.3048);
    let shape = SectionShape {
        beam_m: b,
        draft_m: t,
        area_m2: b * t,
    };
    println!();
    println!("section hydrodynamics, barge midsection B = 18.0 m, T = 2.74 m, omega = 1 rad/s");
    for n in [20u32, 30, 40, 60] {
        let one_shot = time_ns(200, || {
            black_box(section_coefficients(&env, black_box(&shape), 1.0, n).unwrap());
        });
        let mut solver = Box::new(SectionSolver::EMPTY);
        solver.prepare_shape(&shape, n, 25.0).unwrap();
        let fast = time_ns(400, || {
            black_box(solver.coefficients(&env, black_box(1.0), None).unwrap());
        });
        let prep = time_ns(50, || {
            solver.prepare_shape(black_box(&shape), n, 25.0).unwrap();
        });
        println!("N = {n:>2}: one-shot {:>8.1} us, prepared {:>8.1} us per frequency, prepare {:>8.1} us per section",
            one_shot / 1e3, fast / 1e3, prep / 1e3);
    }
    // The whole free-floating barge set, default N (chosen from the largest ξ of the grid).
    let omegas: Vec<f64> = (0..196).map(|i| 0.10 + 0.02 * i as f64).collect();
    let mut solver = Box::new(SectionSolver::EMPTY);
    let t0 = Instant::now();
    let mut checksum = 0.0;
    let mut poor = 0;
    for _station in 0..40 {
        let xi_max = 4.0f64 * 4.0 * b / (2.0 * env.gravity_m_s2);
        solver.prepare_shape(&shape, 0, xi_max).unwrap();
        for &w in &omegas {
            let c = solver.coefficients(&env, w, None).unwrap();
            checksum += c.a33;
            if c.flags & ssmlp_core::section::FLAG_POOR_CONVERGENCE != 0 {
                poor += 1;
            }
        }
    }
    let total = t0.elapsed().as_secs_f64();
    println!("barge set 40 stations x 196 frequencies, default N = {}: {:.3} s ({:.1} us per section-frequency; {} flagged; checksum {:.3e})",
        solver.multipoles(), total, total / 7840.0 * 1e6, poor, checksum);
}

/// The close-fit solver on the barge midsection as its own offsets, deep water and
/// h/T = 1.2: the frequency-independent preparation per section and the solve per frequency
/// at several resolutions, and the free-floating barge set (40 stations x 196 frequencies)
/// projected from them, section by section and with the box's identical stations solved
/// once per frequency. PDSTRIP's CPU time for the set (about 13 s, deep water) is the
/// issue's yardstick.
fn close_fit_sections() {
    use ssmlp_core::environment::Environment;
    use ssmlp_core::section::close_fit::{CloseFitWorkspace, Offsets, Resolution};
    let env = Environment::default();
    let (b, t) = (59.06 * 0.3048, 8.98 * 0.3048);
    let y = [0.0, 0.5 * b, 0.5 * b];
    let z = [0.0, 0.0, t];
    let o = Offsets { y: &y, z: &z };
    // A copy one part in 10^12 wider: alternating the two defeats the workspace's reuse.
    let y2 = [0.0, 0.5 * b * (1.0 + 1e-12), 0.5 * b * (1.0 + 1e-12)];
    let o2 = Offsets { y: &y2, z: &z };
    let mut ws = std::thread::Builder::new()
        .stack_size(32 << 20)
        .spawn(|| Box::new(CloseFitWorkspace::EMPTY))
        .unwrap()
        .join()
        .unwrap();
    println!();
    println!("close-fit sections, barge midsection B = 18.0 m, T = 2.74 m, omega = 1 rad/s");
    for (label, h) in [("deep", 0.0), ("h/T = 1.2", 1.2 * t)] {
        for body in [24usize, 32, 48, 64] {
            let res = Resolution { body };
            let prep = time_ns(5, || {
                ws.prepare(black_box(&o2), h, res).unwrap();
                ws.prepare(black_box(&o), h, res).unwrap();
            }) / 2.0;
            ws.prepare(&o, h, res).unwrap();
            let solve = time_ns(20, || {
                black_box(ws.solve(&env, black_box(1.0)).unwrap());
            });
            let set = 40.0 * 196.0 * solve * 1e-9 + 40.0 * prep * 1e-9;
            let reused = 196.0 * solve * 1e-9 + prep * 1e-9;
            println!(
                "  {label:>9}, {body:>2} body panels ({:>3} in all): prepare {:>7.2} ms, solve {:>6.2} ms per frequency; barge set {:>6.1} s (PDSTRIP/ssmlp {:>5.2}), identical stations once {:>5.2} s",
                ws.panel_count(),
                prep * 1e-6,
                solve * 1e-6,
                set,
                13.0 / set,
                reused
            );
        }
    }
}

/// The paper's box barge `hull` free floating at draft `t` in `env`: the displaced mass, G on
/// the waterline at midships, radii of gyration 0.35 B and 0.25 L, R at G, Lewis sections.
fn floating_barge(
    hull: &ssmlp_core::hull::Hull,
    env: ssmlp_core::environment::Environment,
    t: f64,
) -> ssmlp_core::dynamics::Condition<'_> {
    use ssmlp_core::dynamics::{Condition, RigidBody, Seabed, SectionMethod};
    let (l, b) = (hull.lpp(), hull.max_breadth());
    Condition {
        env,
        hull,
        draft_aft_m: t,
        draft_fwd_m: t,
        body: RigidBody {
            mass_kg: env.water_density_kg_m3 * l * b * t,
            cog_x_m: hull.x_ap + 0.5 * l,
            cog_z_m: t,
            gyradius_roll_m: 0.35 * b,
            gyradius_pitch_m: 0.25 * l,
            gyradius_yaw_m: 0.25 * l,
        },
        contacts: &[],
        reference_x_m: hull.x_ap + 0.5 * l,
        reference_height_m: 0.0,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: SectionMethod::Lewis,
        seabed: Seabed::NONE,
    }
}

/// The wave stage's sweep on the free-floating barge set with close-fit sections (41 stations
/// x 196 frequencies x 7 headings, deep water and h/T = 1.2): the box's identical stations
/// are solved once per frequency, as the sweep does for any run of equal sections; and the
/// same barge trimmed 1 m by the head, every station a different section. Against Lewis
/// sections on the same set, and PDSTRIP's CPU time for it (about 13 s, deep water).
fn close_fit_barge_set() {
    use ssmlp_core::dynamics::{hydrodynamics_sweep, Condition, Hydrodynamics, SectionMethod};
    use ssmlp_core::environment::Environment;
    use ssmlp_core::hull::Hull;
    use std::time::Instant;
    let (l, b, t) = (177.15 * 0.3048, 59.06 * 0.3048, 8.98 * 0.3048);
    let hull = Hull::box_barge(l, b, 13.153 * 0.3048, 41).unwrap();
    let omegas: Vec<f64> = (0..196).map(|i| 0.1 + 0.02 * i as f64).collect();
    let headings: Vec<f64> = (0..7).map(|i| (30.0 * i as f64).to_radians()).collect();
    let mut out = vec![Hydrodynamics::ZERO; omegas.len() * headings.len()];
    println!();
    println!("barge set, 41 stations x 196 frequencies x 7 headings, single thread (PDSTRIP about 13 s deep):");
    for (label, depth, trim, sections) in [
        ("Lewis, deep, even keel", 0.0, 0.0, SectionMethod::Lewis),
        (
            "close-fit, deep, even keel",
            0.0,
            0.0,
            SectionMethod::CloseFit,
        ),
        (
            "close-fit, h/T = 1.2, even keel",
            1.2 * t,
            0.0,
            SectionMethod::CloseFit,
        ),
        (
            "close-fit, deep, 1 m trim",
            0.0,
            1.0,
            SectionMethod::CloseFit,
        ),
        (
            "close-fit, h/T = 1.2, 1 m trim",
            1.2 * (t + 0.5),
            1.0,
            SectionMethod::CloseFit,
        ),
    ] {
        let env = Environment {
            water_depth_m: depth,
            ..Environment::default()
        };
        let cond = Condition {
            draft_aft_m: t - 0.5 * trim,
            draft_fwd_m: t + 0.5 * trim,
            sections,
            ..floating_barge(&hull, env, t)
        };
        // A fresh workspace each time, so that no section is reused from the run before.
        let mut scratch = ssmlp::pipeline::WaveScratch::new();
        let t0 = Instant::now();
        hydrodynamics_sweep(&cond, &omegas, &headings, &mut scratch.view(), &mut out).unwrap();
        let s = t0.elapsed().as_secs_f64();
        println!(
            "  {label:<32} {s:>7.3} s (PDSTRIP/ssmlp {:>6.1}; checksum {:.6e})",
            13.0 / s,
            out.iter()
                .map(|h| h.added_mass[2][2] + h.exciting[2].norm())
                .sum::<f64>()
        );
    }
}

/// The command-line program's work on the built-in case (`ssmlp run` without the file
/// writes): read and check the case, run it from statics to statistics, render the report,
/// the CSV tables, the SVG plots and the WAMIT files in memory.
fn command_line() {
    use ssmlp::{analysis, case::Case, output};
    use std::time::Instant;
    let t0 = Instant::now();
    let case = Case::built_in().unwrap();
    let t_case = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let r = analysis::run(&case).unwrap();
    let t_run = t1.elapsed().as_secs_f64();
    let t2 = Instant::now();
    let files = output::run_files(&case, &r).unwrap();
    let t_files = t2.elapsed().as_secs_f64();
    let bytes: usize = files.iter().map(|f| f.1.len()).sum();
    println!();
    println!("ssmlp run, built-in barge (196 frequencies x 4 headings, 2 seas), single thread:");
    println!("  read and check the case          {t_case:.4} s");
    println!("  analysis, statics to statistics  {t_run:.3} s");
    println!(
        "  report, tables, plots, WAMIT     {t_files:.3} s ({} files, {:.1} MB)",
        files.len(),
        bytes as f64 / 1e6
    );
    let dir = std::env::temp_dir().join(format!("ssmlp-bench-{}", std::process::id()));
    let t3 = Instant::now();
    output::write_all(&dir, &files, &output::RunId::new("run", None), true).unwrap();
    let t_write = t3.elapsed().as_secs_f64();
    let _ = std::fs::remove_dir_all(&dir);
    println!("  writing the folder (synced)      {t_write:.3} s");
    println!(
        "  the run costs {:.2}x the analysis",
        (t_case + t_run + t_files + t_write) / t_run
    );
}

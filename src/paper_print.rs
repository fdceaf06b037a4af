//! `ssmlp paper`: the built-in printout of the paper's cases: the
//! box barge grounded at the bow on a 10 ft × 59.06 ft shelf, then both of the paper's cases in
//! waves. It prints, in the paper's units, the grounded state for the Table 2 drafts (ground
//! reaction, centre, still-water bending, rule moment, freeing force, tide), the soil
//! impedance of the contact patch for each Table 1 soil and embedment 0–6 ft, and in waves
//! the heave resonance per soil, the bending moment versus Hs and the Hs at which it reaches
//! the rule design value, for the barge and the Series 60 tanker.

use ssmlp::paper::{self, Ship};
use ssmlp::pipeline::{self, Grid};
use ssmlp_core::conventions::Vec3;
use ssmlp_core::environment::Environment;
use ssmlp_core::hull::Hull;
use ssmlp_core::loading::Loading;
use ssmlp_core::rules::rule_bending;
use ssmlp_core::soil::{self, foundation, ContactPatch, Soil, SoilKind};
use ssmlp_core::spectra::{Spectrum, Statistic, THREE_HOURS_S};
use ssmlp_core::statics::grounding::lost_buoyancy;
use ssmlp_core::statics::salvage::{freeing_force, refloat_rise, Bottom};
use ssmlp_core::statics::{equilibrium, still_water_loads, Grounding, Observation, Scenario};
use ssmlp_core::units::{ft_to_m, FOOT_M, KIP_N};
use ssmlp_core::units::{m_to_ft, n_to_long_tons, nm_to_long_ton_ft};

const KIP_PER_FT: f64 = KIP_N / FOOT_M;
const KIP_FT: f64 = KIP_N * FOOT_M;

/// The grounded barge of the paper's Table 2: reaction, centre, still-water moments.
fn statics() -> Result<(), ssmlp_core::Error> {
    let env = Environment::default();
    let hull = Hull::box_barge(ft_to_m(177.15), ft_to_m(59.06), ft_to_m(13.153), 41)?;
    let t = ft_to_m(8.98);
    let gyr = [
        0.35 * ft_to_m(59.06),
        0.25 * ft_to_m(177.15),
        0.25 * ft_to_m(177.15),
    ];
    let loading = Loading::displacement_at(&hull, &env, t, t, true, ft_to_m(6.58), gyr)?;
    println!(
        "weight {:.0} LT (free-floating displacement at 8.98 ft, uniform); shelf 78.6–88.6 ft fwd",
        n_to_long_tons(loading.total_mass(&hull) * env.gravity_m_s2)
    );
    println!();
    println!(
        "{:<4} {:>8} {:>8} {:>11} {:>10} {:>14} {:>14} {:>17}",
        "row", "T_f ft", "T_a ft", "R LT", "x_R ft", "BM mid LT·ft", "BM max LT·ft", "status"
    );
    let shelf = Scenario::Shelf {
        x_start: ft_to_m(78.575),
        x_end: ft_to_m(88.575),
    };
    for (row, (tf, ta)) in [(8.45, 9.29), (6.80, 10.06), (5.70, 10.60)]
        .into_iter()
        .enumerate()
    {
        let (r, x, _) = lost_buoyancy(&hull, &loading, &env, ft_to_m(ta), ft_to_m(tf))?;
        let g = Grounding {
            scenario: shelf,
            observation: Observation::Drafts {
                aft: ft_to_m(ta),
                fwd: ft_to_m(tf),
            },
            contact_breadth: 0.0,
        };
        let (mid, max, status) = match equilibrium(&hull, &loading, &env, &g) {
            Ok(eq) => {
                let sl = still_water_loads(&hull, &loading, &env, &eq)?;
                let lt_ft = |v: f64| format!("{:.0}", nm_to_long_ton_ft(v));
                (lt_ft(sl.moment[20]), lt_ft(sl.max_moment()), "ok")
            }
            Err(ssmlp_core::Error::ReactionOutsideContact { .. }) => {
                ("-".into(), "-".into(), "centre off shelf")
            }
            Err(e) => return Err(e),
        };
        println!(
            "{:<4} {:>8.2} {:>8.2} {:>11.1} {:>10.2} {:>14} {:>14} {:>17}",
            row + 1,
            tf,
            ta,
            n_to_long_tons(r),
            m_to_ft(x),
            mid,
            max,
            status
        );
    }
    let g = Grounding {
        scenario: shelf,
        observation: Observation::Drafts {
            aft: ft_to_m(10.60),
            fwd: ft_to_m(5.70),
        },
        contact_breadth: 0.0,
    };
    let eq = equilibrium(&hull, &loading, &env, &g)?;
    let rule = rule_bending(ft_to_m(177.15), ft_to_m(59.06), 1.0)?;
    println!();
    println!(
        "IACS/ABS wave sagging moment {:.0} LT·ft (L = 54 m is below the rule's 90 m: C1 extrapolated, flagged)",
        nm_to_long_ton_ft(rule.wave_sag)
    );
    for (bottom, name) in [(Bottom::Sand, "sand"), (Bottom::Rock, "rock")] {
        let f = freeing_force(eq.reaction, bottom, 0.0, 0.0, 0.0, 0.0)?;
        println!(
            "freeing force on {name} (typical μ = {:.1}; override it), row 3: {:.0} LT = {:.0} short tons = {:.0} kN",
            f.mu, f.total_lt, f.total_short_tons, f.total_kn
        );
    }
    println!(
        "refloat: the water must rise {:.2} ft from the row 3 state",
        m_to_ft(refloat_rise(&hull, &loading, &env, &g)?)
    );
    println!();
    Ok(())
}

/// Print the paper's cases.
pub fn paper_printout() {
    println!(
        "ssmlp {} — paper box barge, bow on a shelf",
        env!("CARGO_PKG_VERSION")
    );
    if let Err(e) = statics() {
        eprintln!("error: {e:?}");
        std::process::exit(2);
    }
    println!("contact patch 10.0 ft along x 59.06 ft across; static stiffness and dashpots");
    println!("at the centre of the contact base (ship axes), and pitch K55 at the centre of");
    println!("gravity (83.5 ft aft of the patch, KG = 6.58 ft assumed: the paper gives none).");
    println!();
    println!(
        "{:<10} {:>4} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9} {:>9} {:>11}",
        "soil",
        "E ft",
        "K11 kip/ft",
        "K22 kip/ft",
        "K33 kip/ft",
        "K44 k·ft",
        "K55 k·ft",
        "K66 k·ft",
        "C33 k·s/ft",
        "a0 @2r/s",
        "K55 cog"
    );
    for kind in SoilKind::ALL {
        for e_ft in [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0] {
            let patch = ContactPatch {
                length_m: ft_to_m(10.0),
                breadth_m: ft_to_m(59.06),
                embedment_m: ft_to_m(e_ft),
                position: Vec3::new(ft_to_m(83.5), 0.0, -ft_to_m(6.58)),
            };
            let soil = Soil::preset(kind);
            let (k, kw) = match (
                soil::impedance(&soil, &patch, 0.0),
                soil::impedance(&soil, &patch, 2.0),
            ) {
                (Ok(k), Ok(kw)) => (k, kw),
                (Err(e), _) | (_, Err(e)) => {
                    eprintln!("error: {e:?}");
                    std::process::exit(2);
                }
            };
            let b = k.at_base;
            println!(
                "{:<10} {:>4.0} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>9.1} {:>9.4} {:>11.4e}",
                format!("{kind:?}"),
                e_ft,
                b[0][0].re / KIP_PER_FT,
                b[1][1].re / KIP_PER_FT,
                b[2][2].re / KIP_PER_FT,
                b[3][3].re / KIP_FT,
                b[4][4].re / KIP_FT,
                b[5][5].re / KIP_FT,
                k.foundation.dashpot[foundation::Z] / KIP_PER_FT,
                kw.foundation.a0,
                k.about_reference[4][4].re / KIP_FT,
            );
        }
    }
    println!();
    println!("flags: L/B = 5.9 is beyond the fitted aspect ratios (extrapolated); ψ capped at 2.5 for clay and sand.");
    println!();
    if let Err(e) = paper_cases() {
        eprintln!("error: {e:?}");
        std::process::exit(2);
    }
}

const SOILS: [(SoilKind, &str); 4] = [
    (SoilKind::Clay, "clay"),
    (SoilKind::Sand, "sand"),
    (SoilKind::SoftRock, "soft rock"),
    (SoilKind::HardRock, "hard rock"),
];

/// Beam-seas heave at the centre of gravity per soil: its peak and where.
fn heave_peaks(
    ship: &Ship,
    row_eq: ssmlp_core::statics::Equilibrium,
    grid: &Grid,
    ih: usize,
    e: f64,
) {
    let g0 = ship.grounded(row_eq, Soil::preset(SoilKind::Clay), e);
    let cond = ship.condition(&g0).unwrap();
    let hydro = pipeline::hydrodynamics(&cond, grid).unwrap();
    for (kind, name) in SOILS {
        let g = ship.grounded(row_eq, Soil::preset(kind), e);
        let c = ship.condition(&g).unwrap();
        let r = pipeline::responses(&c, grid, &hydro).unwrap();
        let heave = pipeline::heave_at_cog(&c, grid, &r, ih);
        let k = pipeline::resonance(grid, &heave);
        let top = grid.omegas.last().copied().unwrap_or(0.0);
        if k == pipeline::resonance_start(grid) {
            println!(
                "  {name:<10} no resonance up to {top:.1} rad/s (heave at G below {:.3})",
                heave[k]
            );
        } else {
            println!(
                "  {name:<10} heave resonance {:.3} m/m at {:.2} rad/s (at G)",
                heave[k], grid.omegas[k]
            );
        }
    }
}

/// The paper's two cases in waves: heave resonance per soil, bending moment versus Hs and
/// where it crosses the rule design value (the trends are asserted by
/// `tests/paper_cases.rs`).
fn paper_cases() -> Result<(), ssmlp_core::Error> {
    let grid = Grid::new(0.1, 0.02, 196, &[0.0, 30.0, 60.0, 90.0]);
    let wide = Grid::new(0.1, 0.05, 119, &[90.0]);
    let barge = paper::barge()?;
    let eq = paper::barge_equilibrium(&barge, 3)?;
    println!(
        "barge, Table 2 row 3: R = {:.1} LT at {:.2} ft",
        eq.reaction / ssmlp_core::units::LONG_TON_FORCE_N,
        m_to_ft(eq.reaction_x)
    );
    println!("beam seas (90°), embedment 1 ft:");
    heave_peaks(&barge, eq, &wide, 0, ft_to_m(1.0));
    let g = barge.grounded(eq, Soil::preset(SoilKind::Clay), ft_to_m(1.0));
    let cond = barge.condition(&g)?;
    let hydro = pipeline::hydrodynamics(&cond, &grid)?;
    let resp = pipeline::responses(&cond, &grid, &hydro)?;
    let (_, _, _, t) = paper::barge_dimensions();
    let loads = pipeline::loads(&cond, &barge.loading, &grid, &hydro, &resp, t)?;
    let sw = still_water_loads(&barge.hull, &barge.loading, &barge.env, &eq)?;
    let still: Vec<f64> = sw.moment[..sw.n].to_vec();
    let rule = rule_bending(ft_to_m(177.15), ft_to_m(59.06), 1.0)?;
    let design = rule.wave_sag; // free-floating still water is zero for the uniform barge
    println!(
        "stern seas (0°), clay, 1 ft: BM (LT·ft), one-parameter Bretschneider, 3 h MPM; design {:.0}",
        nm_to_long_ton_ft(design)
    );
    let g_acc = barge.env.gravity_m_s2;
    for hs_ft in 1..=7 {
        let s = Spectrum::OneParameter {
            hs_m: ft_to_m(hs_ft as f64),
        };
        let m = pipeline::moment_in_sea(
            &grid,
            &loads,
            0,
            &still,
            &s,
            g_acc,
            THREE_HOURS_S,
            Statistic::MostProbableMaximum,
        )?;
        let kw = pipeline::argmax(&m.wave);
        println!(
            "  Hs {hs_ft} ft: total {:>9.0} at x = {:>6.1} ft (wave MPM there {:.0}, largest wave {:.0} at {:.1} ft); paper {}",
            nm_to_long_ton_ft(m.max_total),
            m_to_ft(barge.hull.x[m.max_station]),
            nm_to_long_ton_ft(m.wave[m.max_station]),
            nm_to_long_ton_ft(m.wave[kw]),
            m_to_ft(barge.hull.x[kw]),
            [-2514, -4514, -8384, -16722, -28520, -41141, -54031][hs_ft - 1]
        );
    }
    for (name, s) in [
        ("one-parameter", Spectrum::OneParameter { hs_m: 1.0 }),
        (
            "Bretschneider Tp 6 s",
            Spectrum::Bretschneider {
                hs_m: 1.0,
                tp_s: 6.0,
            },
        ),
    ] {
        let c = pipeline::design_crossing(
            &grid,
            &loads,
            0,
            &still,
            &s,
            g_acc,
            THREE_HOURS_S,
            Statistic::MostProbableMaximum,
            design,
            20.0,
        )?;
        match c {
            Some((k, hs)) => println!(
                "  {name}: design reached at Hs = {:.2} ft (x = {:.1} ft); paper 4–5 ft",
                m_to_ft(hs),
                m_to_ft(barge.hull.x[k])
            ),
            None => println!("  {name}: design not reached by Hs 20 m"),
        }
    }

    let tanker = paper::tanker()?;
    let grid_t = Grid::new(0.1, 0.02, 146, &[0.0, 90.0]);
    for rise in [1.0, 2.0] {
        let eq = paper::tanker_equilibrium(&tanker, rise)?;
        println!(
            "tanker, {rise} m rise at the contact: R = {:.0} kN at {:.2} m (paper {})",
            eq.reaction / 1e3,
            eq.reaction_x,
            if rise == 1.0 { "11449 kN" } else { "22867 kN" }
        );
    }
    let eq = paper::tanker_equilibrium(&tanker, 1.0)?;
    println!("tanker beam seas (90°), embedment 1 m:");
    heave_peaks(&tanker, eq, &wide, 0, 1.0);
    let g = tanker.grounded(eq, Soil::preset(SoilKind::Clay), 1.0);
    let cond = tanker.condition(&g)?;
    let hydro = pipeline::hydrodynamics(&cond, &grid_t)?;
    let resp = pipeline::responses(&cond, &grid_t, &hydro)?;
    let loads = pipeline::loads(&cond, &tanker.loading, &grid_t, &hydro, &resp, TANKER_AXIS)?;
    let sw = still_water_loads(&tanker.hull, &tanker.loading, &tanker.env, &eq)?;
    let still: Vec<f64> = sw.moment[..sw.n].to_vec();
    let (l, b, _, _) = paper::TANKER_DIMENSIONS;
    let rule = rule_bending(l, b, 0.83)?;
    let design = rule.wave_sag + rule.still_water_sag;
    println!(
        "tanker following seas (paper 180°R = 0° here), clay, 1 m: BM (MN·m), one-parameter, 3 h MPM; design {:.0}",
        design / 1e6
    );
    for hs in 1..=5 {
        let s = Spectrum::OneParameter { hs_m: hs as f64 };
        let m = pipeline::moment_in_sea(
            &grid_t,
            &loads,
            0,
            &still,
            &s,
            g_acc,
            THREE_HOURS_S,
            Statistic::MostProbableMaximum,
        )?;
        println!(
            "  Hs {hs} m: total {:>8.1} at x = {:>6.1} m (wave {:.1}); paper {}",
            m.max_total / 1e6,
            tanker.hull.x[m.max_station],
            m.wave[m.max_station] / 1e6,
            ["-54.1", "-418.6", "-1373", "-3167", "-"][hs - 1]
        );
    }
    let c = pipeline::design_crossing(
        &grid_t,
        &loads,
        0,
        &still,
        &Spectrum::OneParameter { hs_m: 1.0 },
        g_acc,
        THREE_HOURS_S,
        Statistic::MostProbableMaximum,
        design,
        30.0,
    )?;
    match c {
        Some((k, hs)) => println!(
            "  design reached at Hs = {hs:.2} m (x = {:.1} m); paper 3–4 m",
            tanker.hull.x[k]
        ),
        None => println!("  design not reached by Hs 30 m"),
    }
    Ok(())
}

/// Tanker moments about the waterline axis at the design draft.
const TANKER_AXIS: f64 = 10.36;

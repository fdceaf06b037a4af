//! The paper's two cases end to end (issue 5): prints, in the paper's units, what the tests
//! assert as trends and what they record against the paper's figures: heave resonance per
//! soil, bending moment versus Hs and where it crosses the rule design value.
//!
//! `cargo run --release --example paper_cases`

use ssmlp::paper::{self, Ship};
use ssmlp::pipeline::{self, Grid};
use ssmlp_core::rules::rule_bending;
use ssmlp_core::soil::{Soil, SoilKind};
use ssmlp_core::spectra::{Spectrum, Statistic, THREE_HOURS_S};
use ssmlp_core::statics::still_water_loads;
use ssmlp_core::units::{ft_to_m, m_to_ft, nm_to_long_ton_ft};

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
        let peak = pipeline::peak_frequency(grid, &heave);
        let max = heave.iter().copied().fold(0.0, f64::max);
        println!("  {name:<10} heave peak {max:.3} at {peak:.2} rad/s");
    }
}

fn main() -> Result<(), ssmlp_core::Error> {
    let grid = Grid::new(0.1, 0.02, 196, &[0.0, 30.0, 60.0, 90.0]);
    let wide = Grid::new(0.1, 0.05, 160, &[90.0]);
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

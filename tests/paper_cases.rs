//! The paper's two cases end to end: the trends the paper reports and where the bending
//! moment crosses the rule design value, asserted within stated bands (the values are
//! printed with `--nocapture`; `cargo run --release -- paper` prints the full tables), and
//! the paper barge's roll restoring aground against the salvage handbook's.
//!
//! Trends (paper pp. 8–10): heave falls with embedment; the resonance moves up from clay to
//! sand to rock and rock leaves very little heave; the maximum bending moment lies close to
//! the centre of ground reaction; the grounded moment in irregular seas grows faster than Hs
//! (one-parameter seas, statics.md §5.3).

use ssmlp::paper::{self, Ship};
use ssmlp::pipeline::{self, Grid};
use ssmlp_core::rules::rule_bending;
use ssmlp_core::soil::{Soil, SoilKind};
use ssmlp_core::spectra::{Spectrum, Statistic, THREE_HOURS_S};
use ssmlp_core::statics::{still_water_loads, Equilibrium};
use ssmlp_core::units::{ft_to_m, m_to_ft, nm_to_long_ton_ft};

/// Heave RAO at the centre of gravity on `grid` (one heading) for each (soil, embedment):
/// its peak, the peak's frequency and its mean over the grid (the heave in a white sea: the
/// whole curve, not one point of it). Hydrodynamics computed once and reused.
fn heave_peaks(
    ship: &Ship,
    eq: Equilibrium,
    grid: &Grid,
    soils: &[(SoilKind, f64)],
) -> Vec<(f64, f64, f64)> {
    let g0 = ship.grounded(eq, Soil::preset(SoilKind::Clay), 0.0);
    let hydro = pipeline::hydrodynamics(&ship.condition(&g0).unwrap(), grid).unwrap();
    soils
        .iter()
        .map(|&(kind, e)| {
            let g = ship.grounded(eq, Soil::preset(kind), e);
            let c = ship.condition(&g).unwrap();
            let r = pipeline::responses(&c, grid, &hydro).unwrap();
            let heave = pipeline::heave_at_cog(&c, grid, &r, 0);
            // The resonance: the largest heave above the quasi-static range (ω ≥ 0.5 rad/s),
            // where the ship follows the long wave about its contact.
            let k = pipeline::resonance(grid, &heave);
            let mean = heave.iter().sum::<f64>() / heave.len() as f64;
            (heave[k], grid.omegas[k], mean)
        })
        .collect()
}

#[test]
fn barge_heave_falls_with_embedment_and_its_resonance_rises_with_soil_stiffness() {
    // Figures 6 and 7 (beam seas), Table 2 row 3 (247 LT). Grid to 6 rad/s so soft rock's
    // resonance (≈ 4.5 rad/s) is inside it; hard rock's lies beyond.
    let barge = paper::barge().unwrap();
    let eq = paper::barge_equilibrium(&barge, 3).unwrap();
    let grid = Grid::new(0.1, 0.05, 119, &[90.0]);
    let clay: Vec<_> = [0.0, 1.0, 2.0, 4.0, 6.0]
        .iter()
        .map(|&e| (SoilKind::Clay, ft_to_m(e)))
        .collect();
    let by_embedment = heave_peaks(&barge, eq, &grid, &clay);
    eprintln!("barge beam-seas heave (peak, at, mean) by embedment 0–6 ft: {by_embedment:?}");
    for w in by_embedment.windows(2) {
        // The curve comes down and its resonance moves up as the embedded patch stiffens.
        assert!(
            w[1].2 < w[0].2,
            "heave must fall with embedment: {by_embedment:?}"
        );
        assert!(
            w[1].1 >= w[0].1,
            "resonance must not fall: {by_embedment:?}"
        );
    }
    let kinds = [
        SoilKind::Clay,
        SoilKind::Sand,
        SoilKind::SoftRock,
        SoilKind::HardRock,
    ];
    let soils: Vec<_> = kinds.iter().map(|&k| (k, ft_to_m(1.0))).collect();
    let p = heave_peaks(&barge, eq, &grid, &soils);
    eprintln!("barge beam-seas heave peaks (clay, sand, soft rock, hard rock): {p:?}");
    assert!(
        p[0].1 < p[1].1 && p[1].1 < p[2].1,
        "resonance must rise: {p:?}"
    );
    // Hard rock's resonance lies beyond 6 rad/s: no peak above soft rock's inside the grid.
    assert!(p[3].1 < 1.0 || p[3].1 > p[2].1, "{p:?}");
    // "Very little heave motion for soft and hard rock".
    assert!(p[2].0 < 0.2 * p[0].0 && p[3].0 < 0.2 * p[0].0, "{p:?}");
}

#[test]
fn barge_bending_in_stern_seas_grows_near_the_ground_reaction() {
    // Figures 9–11: clay, 1 ft embedment, stern seas (0°: waves travelling forward), the
    // one-parameter Bretschneider sea the figure's growth points to (statics.md §5.3) and the
    // most probable maximum in 3 h.
    let barge = paper::barge().unwrap();
    let eq = paper::barge_equilibrium(&barge, 3).unwrap();
    let g = barge.grounded(eq, Soil::preset(SoilKind::Clay), ft_to_m(1.0));
    let cond = barge.condition(&g).unwrap();
    let grid = Grid::new(0.1, 0.05, 79, &[0.0]);
    let hydro = pipeline::hydrodynamics(&cond, &grid).unwrap();
    let resp = pipeline::responses(&cond, &grid, &hydro).unwrap();
    let (l, _, _, t) = paper::barge_dimensions();
    let loads = pipeline::loads(&cond, &barge.loading, &grid, &hydro, &resp, t).unwrap();
    // The loads close (hydrodynamics.md §8): the loading is the rigid body.
    for x in &loads {
        assert!(x.worst_closure() < 1e-9, "{:?}", x.closure);
    }
    let sw = still_water_loads(&barge.hull, &barge.loading, &barge.env, &eq).unwrap();
    let still = &sw.moment[..sw.n];
    let gr = barge.env.gravity_m_s2;
    let mut previous = (0.0, 0.0);
    for hs_ft in 1..=7 {
        let s = Spectrum::OneParameter {
            hs_m: ft_to_m(hs_ft as f64),
        };
        let m = pipeline::moment_in_sea(
            &grid,
            &loads,
            0,
            still,
            &s,
            gr,
            THREE_HOURS_S,
            Statistic::MostProbableMaximum,
        )
        .unwrap();
        let kw = pipeline::argmax(&m.wave);
        let wave = m.wave[kw];
        eprintln!(
            "barge Hs {hs_ft} ft: total {:.0} LT·ft, largest wave MPM {:.0} LT·ft at {:.1} ft",
            nm_to_long_ton_ft(m.max_total),
            nm_to_long_ton_ft(wave),
            m_to_ft(barge.hull.x[kw])
        );
        // Sagging (bow aground), growing with Hs, the wave part faster than Hs.
        assert!(m.max_total < previous.0, "Hs {hs_ft}");
        if hs_ft > 1 {
            assert!(
                wave / previous.1 > hs_ft as f64 / (hs_ft - 1) as f64,
                "Hs {hs_ft}"
            );
        }
        // The largest wave moment lies near the centre of ground reaction (within 0.15 L,
        // forward of the midships still-water maximum).
        if hs_ft >= 4 {
            assert!(
                (barge.hull.x[kw] - eq.reaction_x).abs() < 0.15 * l,
                "Hs {hs_ft}"
            );
        }
        previous = (m.max_total, wave);
    }
    let rule = rule_bending(l, ft_to_m(59.06), 1.0).unwrap();
    let crossing = pipeline::design_crossing(
        &grid,
        &loads,
        0,
        still,
        &Spectrum::OneParameter { hs_m: 1.0 },
        gr,
        THREE_HOURS_S,
        Statistic::MostProbableMaximum,
        rule.wave_sag,
        20.0,
    )
    .unwrap();
    // The paper finds the design value crossed at Hs 4–5 ft. Its range is read off a figure
    // and its statistic and period law are not stated (we infer a one-parameter sea and the
    // most probable maximum in 3 h, docs/verification.md §1), so the band is the paper's
    // range widened by 20 % at each end (PAPER_BAND).
    let (k, hs) = crossing.expect("crossed below 20 m");
    eprintln!(
        "RECORD barge design {:.0} LT·ft crossed at Hs = {:.2} ft (x = {:.1} ft); paper: 4–5 ft",
        nm_to_long_ton_ft(rule.wave_sag),
        m_to_ft(hs),
        m_to_ft(barge.hull.x[k])
    );
    assert!(
        within_paper_band(m_to_ft(hs), 4.0, 5.0),
        "barge: Hs {} ft",
        m_to_ft(hs)
    );
}

/// How far outside the paper's stated range a design crossing may fall, as a fraction of the
/// range's ends.
const PAPER_BAND: f64 = 0.2;

/// True when `hs` lies in the paper's range [lo, hi] widened by [`PAPER_BAND`].
fn within_paper_band(hs: f64, lo: f64, hi: f64) -> bool {
    ((1.0 - PAPER_BAND) * lo..=(1.0 + PAPER_BAND) * hi).contains(&hs)
}

#[test]
fn tanker_heave_falls_with_embedment_and_bending_crosses_the_design_value() {
    // Figure 12 and Table 3: clay, 0–3 m embedment, the paper's 180°R (waves from astern:
    // 0° here, the direction they travel) and 090°R.
    let tanker = paper::tanker().unwrap();
    let eq = paper::tanker_equilibrium(&tanker, 1.0).unwrap();
    // The reaction of a 1 m rise: the paper's 11449 kN within 3 % (our waterplane is 3.5 %
    // larger, paper.rs; the pinned trim keeps the reaction linear in the rise).
    assert!(
        (eq.reaction / 11449e3 - 1.0).abs() < 0.03,
        "{}",
        eq.reaction
    );
    let grid = Grid::new(0.1, 0.05, 60, &[90.0]);
    let clay: Vec<_> = [0.0, 1.0, 2.0, 3.0]
        .iter()
        .map(|&e| (SoilKind::Clay, e))
        .collect();
    let p = heave_peaks(&tanker, eq, &grid, &clay);
    eprintln!("tanker beam-seas heave (peak, at, mean) by embedment 0–3 m: {p:?}");
    for w in p.windows(2) {
        assert!(w[1].2 < w[0].2, "{p:?}");
    }
    let g = tanker.grounded(eq, Soil::preset(SoilKind::Clay), 1.0);
    let cond = tanker.condition(&g).unwrap();
    let grid = Grid::new(0.1, 0.05, 60, &[0.0, 90.0]);
    let hydro = pipeline::hydrodynamics(&cond, &grid).unwrap();
    let resp = pipeline::responses(&cond, &grid, &hydro).unwrap();
    let loads = pipeline::loads(&cond, &tanker.loading, &grid, &hydro, &resp, 10.36).unwrap();
    for x in &loads {
        assert!(x.worst_closure() < 1e-9, "{:?}", x.closure);
    }
    let sw = still_water_loads(&tanker.hull, &tanker.loading, &tanker.env, &eq).unwrap();
    let still = &sw.moment[..sw.n];
    let (l, b, _, _) = paper::TANKER_DIMENSIONS;
    let rule = rule_bending(l, b, 0.83).unwrap();
    let design = rule.wave_sag + rule.still_water_sag;
    let gr = tanker.env.gravity_m_s2;
    let s = Spectrum::OneParameter { hs_m: 4.0 };
    let m = pipeline::moment_in_sea(
        &grid,
        &loads,
        0,
        still,
        &s,
        gr,
        THREE_HOURS_S,
        Statistic::MostProbableMaximum,
    )
    .unwrap();
    let kw = pipeline::argmax(&m.wave);
    assert!((tanker.hull.x[kw] - eq.reaction_x).abs() < 0.15 * l);
    let crossing = pipeline::design_crossing(
        &grid,
        &loads,
        0,
        still,
        &s,
        gr,
        THREE_HOURS_S,
        Statistic::MostProbableMaximum,
        design,
        30.0,
    )
    .unwrap();
    let (k, hs) = crossing.expect("crossed below 30 m");
    eprintln!(
        "RECORD tanker design {:.0} MN·m crossed at Hs = {hs:.2} m (x = {:.1} m); paper: 3–4 m",
        design / 1e6,
        tanker.hull.x[k]
    );
    // The paper: 3–4 m, in the band of the barge's crossing; our tanker is also a parametric
    // form of the paper's Table 3 (paper.rs), not the ship's own lines.
    assert!(within_paper_band(hs, 3.0, 4.0), "tanker: Hs {hs} m");
}

#[test]
fn barge_study_matrix_heave_falls_with_embedment_at_every_heading() {
    // The paper's barge matrix (Figure 4): 4 soils × embedments 0–6 ft × headings 0, 30, 60,
    // 90°, hydrodynamics computed once (Table 2 row 3) and reused across soils and
    // embedments. In clay (the paper's Figures 5 and 6) the mean heave RAO at G (the whole
    // curve) must fall as the patch goes deeper, at every heading; rock leaves it tiny
    // everywhere. (In sand the resonance, near 2.5 rad/s, moves through the wave band as the
    // patch stiffens, so its curve need not fall monotonically: not asserted.)
    let barge = paper::barge().unwrap();
    let eq = paper::barge_equilibrium(&barge, 3).unwrap();
    let grid = Grid::new(0.1, 0.1, 40, &[0.0, 30.0, 60.0, 90.0]);
    let g0 = barge.grounded(eq, Soil::preset(SoilKind::Clay), 0.0);
    let hydro = pipeline::hydrodynamics(&barge.condition(&g0).unwrap(), &grid).unwrap();
    for kind in [
        SoilKind::Clay,
        SoilKind::Sand,
        SoilKind::SoftRock,
        SoilKind::HardRock,
    ] {
        let mut previous = [f64::INFINITY; 4];
        for e_ft in 0..=6 {
            let g = barge.grounded(eq, Soil::preset(kind), ft_to_m(e_ft as f64));
            let c = barge.condition(&g).unwrap();
            let r = pipeline::responses(&c, &grid, &hydro).unwrap();
            for (ih, p) in previous.iter_mut().enumerate() {
                let heave = pipeline::heave_at_cog(&c, &grid, &r, ih);
                let mean = heave.iter().sum::<f64>() / heave.len() as f64;
                assert!(mean.is_finite());
                match kind {
                    SoilKind::Clay => {
                        assert!(mean < *p, "{kind:?} {e_ft} ft heading {ih}: {mean} vs {p}")
                    }
                    SoilKind::Sand => {}
                    _ => assert!(mean < 0.02, "{kind:?} {e_ft} ft heading {ih}: {mean}"),
                }
                *p = mean;
            }
        }
    }
}

/// The roll restoring of the equation of motion about R, with its ground-reaction term
/// (hydrodynamics.md §4: `C44 = ρg[∫b³/12 dx + ∇z_B] − W z_G + R z_g`), is the salvage
/// handbook's righting moment aground, `(W − R)·GM_v` with the virtual `KG_v = W·KG/(W − R)`
/// (statics.md §2.5): two derivations in two modules that must meet for a level ship on the
/// ground, whatever the reaction. Afloat (R = 0) both are `W·GM`.
#[test]
fn roll_restoring_aground_is_the_salvage_righting_moment() {
    use ssmlp_core::dynamics::restoring;
    use ssmlp_core::statics::grounding::equilibrium;
    use ssmlp_core::statics::salvage::stability_aground;
    use ssmlp_core::statics::{Grounding, Observation, Scenario};
    let ship = paper::barge().unwrap();
    let kg = ship.loading.kg;
    let (l, b, _, t) = paper::barge_dimensions();
    let mut checked = 0;
    for draft_ft in [8.9, 8.5, 7.0, 5.0] {
        // Level on a shelf under the whole bottom: the reaction's centre is amidships.
        let g = Grounding {
            scenario: Scenario::Shelf {
                x_start: ship.hull.x_ap,
                x_end: ship.hull.x_ap + l,
            },
            observation: Observation::Drafts {
                aft: ft_to_m(draft_ft),
                fwd: ft_to_m(draft_ft),
            },
            contact_breadth: b,
        };
        let eq = equilibrium(&ship.hull, &ship.loading, &ship.env, &g).unwrap();
        assert!(eq.reaction > 0.0 && ft_to_m(draft_ft) < t);
        let grounded = ship.grounded(eq, Soil::preset(SoilKind::Clay), 0.0);
        let cond = ship.condition(&grounded).unwrap();
        let c44 = restoring(&cond).unwrap()[3][3];
        let aground = stability_aground(&eq, kg).unwrap();
        // Both integrate the same box on the same stations: round-off apart.
        let rel = (c44 / aground.righting_per_rad - 1.0).abs();
        assert!(
            rel < 1e-9,
            "draft {draft_ft} ft, R {} N: C44 {c44} vs (W − R)GM_v {}",
            eq.reaction,
            aground.righting_per_rad
        );
        checked += 1;
    }
    assert_eq!(checked, 4);
}

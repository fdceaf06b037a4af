//! The wave stage through the C ABI: the wave-stage C examples, built with cc, run plain,
//! sanitized and under valgrind, and their numbers checked against the core and the physics.

mod common;
use common::*;

use ssmlp_core::dynamics::{hydrodynamics_sweep, solve_with, Condition, Hydrodynamics, RigidBody};
use ssmlp_core::environment::Environment;
use ssmlp_core::hull::Hull;
use ssmlp_core::loading::Loading;
use ssmlp_core::units::ft_to_m;

/// `c-examples/barge_free_floating.c`: 79 frequencies × 5 headings at the centre of gravity.
/// Checked against the core on the same case (the same code path: 1e-6 relative at the
/// printed 7 digits), the long-wave limits (beam seas: heave → 1 and roll → k; head seas:
/// pitch → k, within 1 % at ω = 0.1 rad/s), symmetry (no lateral motion in head and
/// following seas) and the short-wave decay.
#[test]
fn barge_free_floating_example_matches_the_core_and_the_limits() {
    let out = run_c_example_checked("barge_free_floating.c");
    check_free_floating_barge(&out, 0.0);
}

/// The same in water 1.2 times the draft deep (3.2845 m): the same checks hold in finite
/// depth (the long-wave limits are those of any depth: the ship follows the surface), and
/// the shallow water moves the beam-sea heave peak to a lower frequency than in deep water.
#[test]
fn barge_free_floating_example_in_shallow_water() {
    let depth = 1.2 * ft_to_m(8.98);
    let shallow = run_c_example_checked_with("barge_free_floating.c", &[&format!("{depth}")]);
    check_free_floating_barge(&shallow, depth);
    let deep = run_c_example_checked("barge_free_floating.c");
    let peak = |out: &str| {
        out.lines()
            .map(fields)
            .filter(|m| num(m, "heading_deg") == 90.0 && num(m, "omega") >= 0.5)
            .max_by(|a, b| num(a, "heave").total_cmp(&num(b, "heave")))
            .map(|m| num(&m, "omega"))
            .unwrap()
    };
    let (p_deep, p_shallow) = (peak(&deep), peak(&shallow));
    eprintln!("beam-sea heave peak: deep {p_deep} rad/s, h/T 1.2 {p_shallow} rad/s");
    assert!(p_shallow < p_deep, "deep {p_deep} shallow {p_shallow}");
}

fn check_free_floating_barge(out: &str, depth: f64) {
    let lines: Vec<_> = out.lines().map(fields).collect();
    assert_eq!(lines.len(), 79 * 5);
    let env = Environment {
        water_depth_m: depth,
        ..Environment::default()
    };
    let (l, b, t) = (ft_to_m(177.15), ft_to_m(59.06), ft_to_m(8.98));
    let hull = Hull::box_barge(l, b, ft_to_m(13.153), 41).unwrap();
    let loading =
        Loading::displacement_at(&hull, &env, t, t, true, t, [0.35 * b, 0.25 * l, 0.25 * l])
            .unwrap();
    let body = RigidBody::from_loading(&hull, &loading).unwrap();
    let cond = Condition {
        env,
        hull: &hull,
        draft_aft_m: t,
        draft_fwd_m: t,
        body,
        contacts: &[],
        reference_x_m: body.cog_x_m,
        reference_height_m: 0.0,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: ssmlp_core::dynamics::SectionMethod::CloseFit,
        seabed: ssmlp_core::dynamics::Seabed::NONE,
    };
    let omegas: Vec<f64> = (0..79).map(|i| 0.1 + 0.05 * i as f64).collect();
    let heads = [0.0, 30.0, 60.0, 90.0, 180.0];
    let mu: Vec<f64> = heads.iter().map(|d: &f64| d.to_radians()).collect();
    let mut scratch = ssmlp::pipeline::WaveScratch::new();
    let mut ws = scratch.view();
    let mut h = vec![Hydrodynamics::ZERO; omegas.len() * mu.len()];
    hydrodynamics_sweep(&cond, &omegas, &mu, &mut ws, &mut h).unwrap();
    let names = ["surge", "sway", "heave", "roll", "pitch", "yaw"];
    for (i, line) in lines.iter().enumerate() {
        let (io, ih) = (i / 5, i % 5);
        assert_eq!(num(line, "omega"), (omegas[io] * 100.0).round() / 100.0);
        assert_eq!(num(line, "heading_deg"), heads[ih]);
        let r = solve_with(&cond, omegas[io], &h[i]).unwrap();
        let g = r.motion_at(&cond, body.cog_x_m, 0.0, body.cog_z_m);
        for (k, name) in names.iter().enumerate() {
            let (got, want) = (num(line, name), g[k].norm());
            assert!(
                (got - want).abs() <= 1e-6 * want + 1e-12,
                "line {i} {name}: {got} vs {want}"
            );
        }
    }
    let at = |omega: f64, heading: f64, name: &str| {
        let line = lines
            .iter()
            .find(|m| num(m, "omega") == omega && num(m, "heading_deg") == heading)
            .unwrap();
        num(line, name)
    };
    let k = ssmlp_core::depth::Vertical::new(0.1f64 * 0.1 / env.gravity_m_s2, depth)
        .unwrap()
        .k();
    // In shallow water the added mass is several times the deep-water one and the heave and
    // pitch resonances fall to about a third of their deep-water frequencies (0.35 rad/s here),
    // so at 0.1 rad/s the response is still (ω/ω_n)² ≈ 8 % from the static limit: 6 % there,
    // and closer at 0.1 than at 0.15 rad/s (the approach to the limit).
    let tol = if depth > 0.0 { 0.06 } else { 0.01 };
    let k15 = ssmlp_core::depth::Vertical::new(0.15f64 * 0.15 / env.gravity_m_s2, depth)
        .unwrap()
        .k();
    for (heading, name, scale, scale15) in [
        (90.0, "heave", 1.0, 1.0),
        (90.0, "roll", k, k15),
        (180.0, "pitch", k, k15),
        (180.0, "heave", 1.0, 1.0),
    ] {
        let e10 = (at(0.1, heading, name) / scale - 1.0).abs();
        let e15 = (at(0.15, heading, name) / scale15 - 1.0).abs();
        assert!(e10 < tol, "{name} at {heading}: {e10}");
        assert!(
            e10 < e15 || e10 < 1e-3,
            "{name} at {heading}: {e10} vs {e15} at 0.15"
        );
    }
    for heading in [0.0, 180.0] {
        for o in [0.5, 1.0, 2.0] {
            for name in ["sway", "roll", "yaw"] {
                assert!(at(o, heading, name) < 1e-9, "{name} at {o} {heading}");
            }
        }
    }
    // Short waves (λ = 3.9 m at 4 rad/s against an 18 m beam): heave well under 5 %.
    assert!(at(4.0, 90.0, "heave") < 0.05 && at(4.0, 180.0, "heave") < 0.05);
}

/// `c-examples/barge_aground.c`, its wave part: the grounded barge (Table 2 row 3, clay,
/// 1 ft) in stern seas. Its heave RAO and bending moment versus Hs equal the host
/// pipeline's on the same case (the same code behind the C ABI: 1e-6 at the printed
/// digits), the loads close, and R (above the contact) moves far less than G.
#[test]
fn barge_aground_example_waves_match_the_pipeline() {
    use ssmlp::paper;
    use ssmlp::pipeline::{self, Grid};
    use ssmlp_core::soil::{Soil, SoilKind};
    use ssmlp_core::spectra::{Spectrum, Statistic, THREE_HOURS_S};
    use ssmlp_core::statics::still_water_loads;
    use ssmlp_core::units::{m_to_ft, nm_to_long_ton_ft};

    let out = run_c_example_checked("barge_aground.c");
    let lines: Vec<_> = out.lines().map(fields).collect();
    let barge = paper::barge().unwrap();
    let eq = paper::barge_equilibrium(&barge, 3).unwrap();
    let g = barge.grounded(eq, Soil::preset(SoilKind::Clay), ft_to_m(1.0));
    let cond = barge.condition(&g).unwrap();
    let grid = Grid::new(0.1, 0.05, 79, &[0.0]);
    let hydro = pipeline::hydrodynamics(&cond, &grid).unwrap();
    let resp = pipeline::responses(&cond, &grid, &hydro).unwrap();
    let heave = pipeline::heave_at_cog(&cond, &grid, &resp, 0);
    let heave_lines: Vec<_> = lines.iter().filter(|m| m.contains_key("heave")).collect();
    assert_eq!(heave_lines.len(), 79);
    for (i, m) in heave_lines.iter().enumerate() {
        let got = num(m, "rao_cog");
        assert!(
            (got - heave[i]).abs() <= 1e-6 * heave[i],
            "{i}: {got} vs {}",
            heave[i]
        );
        assert!(num(m, "rao_r") < num(m, "rao_cog"), "{m:?}");
    }
    let closure = lines
        .iter()
        .find(|m| m.contains_key("closure_worst"))
        .unwrap();
    assert!(num(closure, "closure_worst") < 1e-9);
    // The recorded path through the C ABI: lengths 41 × 79, and the loads from the record
    // equal the ones that solve every section again (the same arithmetic: 1e-12 of the peak).
    let rec = lines.iter().find(|m| m.contains_key("recorded")).unwrap();
    assert_eq!(num(rec, "strips") as usize, 41 * 79);
    assert_eq!(num(rec, "forces") as usize, 41 * 79);
    assert!(
        num(rec, "max_moment_difference_relative") < 1e-12,
        "{rec:?}"
    );
    let loads = pipeline::loads(
        &cond,
        &barge.loading,
        &grid,
        &hydro,
        &resp,
        paper::barge_dimensions().3,
    )
    .unwrap();
    let sw = still_water_loads(&barge.hull, &barge.loading, &barge.env, &eq).unwrap();
    let still = &sw.moment[..sw.n];
    for m in lines.iter().filter(|m| m.contains_key("bm_hs")) {
        let hs_ft = num(m, "hs_ft");
        let s = Spectrum::OneParameter {
            hs_m: ft_to_m(hs_ft),
        };
        let want = pipeline::moment_in_sea(
            &grid,
            &loads,
            0,
            still,
            &s,
            barge.env.gravity_m_s2,
            THREE_HOURS_S,
            Statistic::MostProbableMaximum,
        )
        .unwrap();
        let got = num(m, "max_bm_lt_ft");
        let w = nm_to_long_ton_ft(want.max_total);
        assert!(
            (got - w).abs() <= 1e-6 * w.abs() + 0.06,
            "Hs {hs_ft}: {got} vs {w}"
        );
        assert!((num(m, "at_ft") - m_to_ft(barge.hull.x[want.max_station])).abs() < 0.01);
    }
    let d = lines.iter().find(|m| m.contains_key("design")).unwrap();
    let (_, hs) = pipeline::design_crossing(
        &grid,
        &loads,
        0,
        still,
        &Spectrum::OneParameter { hs_m: 1.0 },
        barge.env.gravity_m_s2,
        THREE_HOURS_S,
        Statistic::MostProbableMaximum,
        ssmlp_core::rules::rule_bending(ft_to_m(177.15), ft_to_m(59.06), 1.0)
            .unwrap()
            .wave_sag,
        20.0,
    )
    .unwrap()
    .unwrap();
    assert!((num(d, "crossing_hs_ft") - m_to_ft(hs)).abs() < 0.006);
}

/// `c-examples/tanker_aground.c`: the tanker of Figure 12 through the C ABI equals the host
/// pipeline on the same case (paper.rs: the same parametric hull and loading), the 1 m
/// reaction is the paper's within 3 %, 2 m gives twice 1 m (pinned trim is linear), and the
/// beam-seas heave falls with embedment.
#[test]
fn tanker_aground_example_matches_the_pipeline() {
    use ssmlp::paper;
    use ssmlp::pipeline::{self, Grid};
    use ssmlp_core::soil::{Soil, SoilKind};
    use ssmlp_core::spectra::{Spectrum, Statistic, THREE_HOURS_S};
    use ssmlp_core::statics::still_water_loads;

    let out = run_c_example_checked("tanker_aground.c");
    let lines: Vec<_> = out.lines().map(fields).collect();
    let tanker = paper::tanker().unwrap();
    let r = |rise: &str| {
        let m = lines
            .iter()
            .find(|m| m.contains_key("reaction") && m["rise_m"] == rise)
            .unwrap();
        num(m, "reaction_kn")
    };
    let eq = paper::tanker_equilibrium(&tanker, 1.0).unwrap();
    assert!((r("1") - eq.reaction / 1e3).abs() < 0.06);
    assert!((r("1") / 11449.0 - 1.0).abs() < 0.03);
    assert!((r("2") / (2.0 * r("1")) - 1.0).abs() < 1e-3);
    let heave: Vec<_> = lines.iter().filter(|m| m.contains_key("heave")).collect();
    assert_eq!(heave.len(), 4);
    // Printed from 3 m down to 0 m: the mean rises as the embedment falls.
    for w in heave.windows(2) {
        assert!(num(w[1], "mean") > num(w[0], "mean"), "{w:?}");
    }
    let g = tanker.grounded(eq, Soil::preset(SoilKind::Clay), 1.0);
    let cond = tanker.condition(&g).unwrap();
    let grid = Grid::new(0.1, 0.05, 60, &[0.0, 90.0]);
    let hydro = pipeline::hydrodynamics(&cond, &grid).unwrap();
    let resp = pipeline::responses(&cond, &grid, &hydro).unwrap();
    let loads = pipeline::loads(&cond, &tanker.loading, &grid, &hydro, &resp, 10.36).unwrap();
    let sw = still_water_loads(&tanker.hull, &tanker.loading, &tanker.env, &eq).unwrap();
    let still = &sw.moment[..sw.n];
    for m in lines.iter().filter(|m| m.contains_key("bm_hs")) {
        let hs = num(m, "hs_m");
        let want = pipeline::moment_in_sea(
            &grid,
            &loads,
            0,
            still,
            &Spectrum::OneParameter { hs_m: hs },
            tanker.env.gravity_m_s2,
            THREE_HOURS_S,
            Statistic::MostProbableMaximum,
        )
        .unwrap();
        let got = num(m, "max_bm_mnm");
        assert!(
            (got - want.max_total / 1e6).abs() < 6e-3,
            "Hs {hs}: {got} vs {}",
            want.max_total / 1e6
        );
    }
    let d = lines.iter().find(|m| m.contains_key("design")).unwrap();
    assert!((num(d, "design_mnm") / -2733.25 - 1.0).abs() < 2e-3);
    let crossing = num(d, "crossing_hs_m");
    assert!(crossing > 0.0 && crossing < 30.0);
}

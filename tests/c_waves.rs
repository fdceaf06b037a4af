//! The wave stage through the C ABI: the C examples of issue 5, built with cc, run plain,
//! sanitized and under valgrind, and their numbers checked against the core and the physics.

mod common;
use common::*;

use ssmlp_core::dynamics::{
    hydrodynamics_sweep, solve_with, Condition, Hydrodynamics, RigidBody, Workspace,
};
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
    let lines: Vec<_> = out.lines().map(fields).collect();
    assert_eq!(lines.len(), 79 * 5);
    let env = Environment::default();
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
    };
    let omegas: Vec<f64> = (0..79).map(|i| 0.1 + 0.05 * i as f64).collect();
    let heads = [0.0, 30.0, 60.0, 90.0, 180.0];
    let mu: Vec<f64> = heads.iter().map(|d: &f64| d.to_radians()).collect();
    let mut ws = Box::new(Workspace::EMPTY);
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
    let k = 0.1f64 * 0.1 / env.gravity_m_s2;
    assert!((at(0.1, 90.0, "heave") - 1.0).abs() < 0.01);
    assert!((at(0.1, 90.0, "roll") / k - 1.0).abs() < 0.01);
    assert!((at(0.1, 180.0, "pitch") / k - 1.0).abs() < 0.01);
    assert!((at(0.1, 180.0, "heave") - 1.0).abs() < 0.01);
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

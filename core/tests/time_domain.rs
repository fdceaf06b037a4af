//! The time domain (docs/time-domain.md) on the paper's box barge aground on a pinnacle
//! amidships: Ogilvie's relations on the fitted memory, a regular wave against the
//! frequency domain, the RMS of a 3-hour irregular record against the linear prediction,
//! free decay, and the lift-off threshold.

// A test is a std program: it unwraps (a failure is the test's), uses std, and compares
// floats exactly where the identity is exact.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::std_instead_of_core,
    clippy::float_cmp,
    missing_docs
)]

mod common;

use common::WaveScratch;
use ssmlp_core::dynamics::{Condition, Contact, RigidBody, Seabed, SectionMethod};
use ssmlp_core::environment::Environment;
use ssmlp_core::hull::Hull;
use ssmlp_core::loading::Loading;
use ssmlp_core::soil::{Soil, SoilKind};
use ssmlp_core::statics::grounding::{equilibrium, Grounding, Observation, Scenario};
use ssmlp_core::time_domain::memory::KernelGrid;
use ssmlp_core::time_domain::model::{Model, Setup};
use ssmlp_core::time_domain::sea::Sea;
use ssmlp_core::time_domain::simulation::{ContactLaw, Simulation};
use ssmlp_core::units::ft_to_m;

struct Barge {
    hull: Hull,
    loading: Loading,
    env: Environment,
    contacts: Vec<Contact>,
    drafts: (f64, f64),
}

fn barge() -> Barge {
    let env = Environment::default();
    let (l, b) = (ft_to_m(177.15), ft_to_m(59.06));
    let hull = Hull::box_barge(l, b, ft_to_m(13.153), 21).unwrap();
    let t = ft_to_m(8.98);
    let mut loading =
        Loading::displacement_at(&hull, &env, t, t, true, ft_to_m(6.58), [0.35 * b, 1.0, 1.0])
            .unwrap();
    let k = loading.longitudinal_gyradius(&hull);
    loading.gyradius = [0.35 * b, k, k];
    let x = loading.lcg(&hull);
    let g = Grounding {
        scenario: Scenario::Pinnacle {
            x,
            length: ft_to_m(10.0),
        },
        observation: Observation::Drafts {
            aft: ft_to_m(8.5),
            fwd: ft_to_m(8.5),
        },
        contact_breadth: ft_to_m(10.0),
    };
    let eq = equilibrium(&hull, &loading, &env, &g).unwrap();
    let (c, n) = Contact::from_equilibrium(&eq, Soil::preset(SoilKind::Clay));
    Barge {
        hull,
        loading,
        env,
        contacts: c[..n].to_vec(),
        drafts: (eq.hydro.draft_aft, eq.hydro.draft_fwd),
    }
}

fn condition(b: &Barge) -> Condition<'_> {
    Condition {
        env: b.env,
        hull: &b.hull,
        draft_aft_m: b.drafts.0,
        draft_fwd_m: b.drafts.1,
        body: RigidBody::from_loading(&b.hull, &b.loading).unwrap(),
        contacts: &b.contacts,
        reference_x_m: b.hull.x_ap + 0.5 * b.hull.lpp(),
        reference_height_m: 0.0,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: SectionMethod::CloseFit,
        seabed: Seabed::NONE,
    }
}

fn model(b: &Barge, sea: &Sea, heading_deg: f64) -> Box<Model> {
    model_with(b, sea, heading_deg, 0.0)
}

fn model_with(b: &Barge, sea: &Sea, heading_deg: f64, friction: f64) -> Box<Model> {
    model_of(&condition(b), b, sea, heading_deg, friction)
}

fn model_of(cond: &Condition, b: &Barge, sea: &Sea, heading_deg: f64, friction: f64) -> Box<Model> {
    model_cut_at(cond, b, sea, heading_deg, friction, 10)
}

/// The model with its one cut at `station`.
fn model_cut_at(
    cond: &Condition,
    b: &Barge,
    sea: &Sea,
    heading_deg: f64,
    friction: f64,
    station: usize,
) -> Box<Model> {
    let cuts = [station];
    let setup = Setup {
        cond,
        loading: &b.loading,
        heading_rad: heading_deg.to_radians(),
        sea,
        cuts: &cuts,
        axis_z_m: 0.0,
        grid: KernelGrid::new(4.0, 160).unwrap(),
        poles: ssmlp_core::time_domain::memory::DEFAULT_POLES,
        friction,
        omega_design: 0.0,
    };
    let mut m = common::time_domain_model();
    let mut scratch = common::time_domain_scratch();
    let mut ws = WaveScratch::new();
    let t = std::time::Instant::now();
    m.build(&setup, &mut ws.view(), &mut scratch).unwrap();
    eprintln!(
        "built in {:.2} s, shortest period {:.3} s",
        t.elapsed().as_secs_f64(),
        m.shortest_period_s
    );
    m
}

/// The steady amplitude of each mode over the last `periods` periods of a regular wave of
/// frequency `omega` (least squares on cos and sin), and the midship moment's.
fn steady_amplitudes(
    m: &Model,
    omega: f64,
    law: ContactLaw,
) -> (
    [num_complex::Complex64; 6],
    num_complex::Complex64,
    Simulation,
) {
    let period = 2.0 * std::f64::consts::PI / omega;
    let h = m.default_step_s();
    let mut sim = Simulation::new(m, h, 5.0 * period, law).unwrap();
    let n_total = (40.0 * period / h) as usize;
    let n_fit = (10.0 * period / h) as usize;
    let mut acc = [[0.0f64; 2]; 7];
    let mut count = 0.0;
    for s in 0..n_total {
        sim.step(m).unwrap();
        if s >= n_total - n_fit {
            let t = sim.time_s();
            let x = sim.motion();
            let bm = sim.sample(m).cut_loads[0][1];
            let (c, sn) = ((omega * t).cos(), (omega * t).sin());
            for j in 0..7 {
                let v = if j < 6 { x[j] } else { bm };
                acc[j][0] += v * c;
                acc[j][1] += v * sn;
            }
            count += 1.0;
        }
    }
    // x = Re(X e^{iωt}) = X.re cos − X.im sin.
    let amp =
        |j: usize| num_complex::Complex64::new(2.0 * acc[j][0] / count, -2.0 * acc[j][1] / count);
    (core::array::from_fn(amp), amp(6), sim)
}

fn close(td: num_complex::Complex64, fd: num_complex::Complex64) -> (f64, f64) {
    ((td.norm() / fd.norm() - 1.0).abs(), (td / fd).arg().abs())
}

#[test]
fn the_memory_rebuilds_the_added_mass_and_damping() {
    // Ogilvie: A(ω) = A∞ + Im K̂(ω)/ω and B(ω) = Re K̂(ω) of the fitted memory against the
    // strip theory's own A and B over the sea's band, modes 2–6, relative to the modes'
    // largest values (2 %: the tolerance); A∞ is the close-fit infinite-frequency
    // solve, not fitted, so the added mass is a real test of the transform pair.
    let b = barge();
    let spectrum = ssmlp_core::spectra::Spectrum::OneParameter { hs_m: ft_to_m(5.0) };
    for heading in [90.0, 180.0] {
        let sea = Sea::new(&spectrum, b.env.gravity_m_s2, 64, 1).unwrap();
        let m = model(&b, &sea, heading);
        let f = m.fit;
        eprintln!(
            "heading {heading}: A error {:.4} at {:?}, B error {:.4} at {:?}, passivity dashpots {:?}",
            f.added_mass_error, f.worst_added_mass, f.damping_error, f.worst_damping, f.passivity_dashpot
        );
        assert!(f.added_mass_error < 0.02, "{f:?}");
        assert!(f.damping_error < 0.02, "{f:?}");
        // The passivity dashpots are round-off against the modes' damping.
        for i in 1..6 {
            assert!(f.passivity_dashpot[i] >= 0.0);
        }
    }
}

#[test]
fn a_regular_wave_reaches_the_frequency_domain_amplitude_and_phase() {
    // With a contact that cannot open the time domain is linear: after the transient, a
    // regular wave's motions are the frequency domain's (the same rows of springs, the
    // computed A(ω), B(ω)) within 1 % in amplitude and 0.01 rad in phase. Beam seas (sway,
    // heave, roll) and head seas (heave, pitch and the midship bending moment).
    let b = barge();
    let omega = 0.8;
    let sea = Sea::regular(0.5, omega).unwrap();
    for (heading, modes) in [(90.0, vec![1, 2, 3]), (180.0, vec![2, 4])] {
        let m = model(&b, &sea, heading);
        let (td, bm, _) = steady_amplitudes(&m, omega, ContactLaw { lift_off: false });
        for &j in &modes {
            let (da, dp) = close(td[j], m.linear_motion[0][j]);
            eprintln!(
                "heading {heading} mode {}: amplitude {da:.2e} phase {dp:.2e}",
                j + 1
            );
            assert!(
                da < 0.01 && dp < 0.01,
                "mode {}: {} vs {}",
                j + 1,
                td[j],
                m.linear_motion[0][j]
            );
        }
        if heading == 180.0 {
            let (da, dp) = close(bm, m.cuts[0].linear[1][0]);
            eprintln!("heading {heading} midship moment: amplitude {da:.2e} phase {dp:.2e}");
            assert!(da < 0.01 && dp < 0.01, "{bm} vs {}", m.cuts[0].linear[1][0]);
        }
    }
}

#[test]
fn terms_at_r_are_the_same_in_the_time_domain() {
    // hydrodynamics.md §4.1: a spring and a dashpot at R (heave, pitch and their coupling)
    // are constant terms of the time domain's equation, and the cuts forward of R carry their
    // load. The contact cannot open, so the problem is linear: after the transient a regular
    // head wave gives the frequency domain's heave, pitch and bending moment at a cut forward
    // of R within 1 % and 0.01 rad (the tolerance of the test without them), and the terms
    // change the frequency-domain answer by far more than that.
    let b = barge();
    let omega = 0.8;
    let sea = Sea::regular(0.5, omega).unwrap();
    let plain = condition(&b);
    let c33 = ssmlp_core::dynamics::restoring(&plain).unwrap()[2][2];
    let mut cond = condition(&b);
    cond.extra.stiffness[2][2] = 0.5 * c33;
    cond.extra.stiffness[4][4] = 0.5 * c33 * (0.2 * b.hull.lpp()).powi(2);
    cond.extra.stiffness[2][4] = -0.1 * c33 * b.hull.lpp();
    cond.extra.stiffness[4][2] = -0.1 * c33 * b.hull.lpp();
    cond.extra.damping[2][2] = 0.3 * c33 / omega;
    cond.extra.damping[4][4] = 0.3 * c33 * (0.2 * b.hull.lpp()).powi(2) / omega;
    let fwd = 15; // forward of R (midships) on the 21-station hull
    assert!(b.hull.stations()[fwd] > cond.reference_x_m);
    let m = model_cut_at(&cond, &b, &sea, 180.0, 0.0, fwd);
    let without = model_cut_at(&plain, &b, &sea, 180.0, 0.0, fwd);
    let (td, bm, _) = steady_amplitudes(&m, omega, ContactLaw { lift_off: false });
    for j in [2, 4] {
        let (da, dp) = close(td[j], m.linear_motion[0][j]);
        let change = (m.linear_motion[0][j] / without.linear_motion[0][j] - 1.0).norm();
        eprintln!(
            "mode {}: amplitude {da:.2e} phase {dp:.2e}; the terms change it by {change:.2}",
            j + 1
        );
        assert!(
            da < 0.01 && dp < 0.01,
            "mode {}: {} vs {}",
            j + 1,
            td[j],
            m.linear_motion[0][j]
        );
        assert!(change > 0.05, "mode {}: the terms changed nothing", j + 1);
    }
    let fd = m.cuts[0].linear[1][0];
    let (da, dp) = close(bm, fd);
    let change = (fd / without.cuts[0].linear[1][0] - 1.0).norm();
    eprintln!("moment at station {fwd}: amplitude {da:.2e} phase {dp:.2e}; change {change:.2}");
    assert!(da < 0.01 && dp < 0.01, "{bm} vs {fd}");
    assert!(change > 0.05);
    // The cut's damping operator is the dashpot's load at R: the shear per unit heave
    // velocity is −B_e33 (R is aft of the cut, the heave dashpot pushes down on a rising ship).
    let d = m.cuts[0].damping;
    assert!(
        (d[0][2] + cond.extra.damping[2][2]).abs() < 1e-9 * cond.extra.damping[2][2],
        "{d:?}"
    );
}

fn linear_rms(values: impl Iterator<Item = num_complex::Complex64>) -> f64 {
    values.map(|c| 0.5 * c.norm_sqr()).sum::<f64>().sqrt()
}

#[test]
fn three_hours_without_lift_off_have_the_linear_rms() {
    // The paper's sea (one-parameter, Hs 5 ft) in beam seas, 200 seeded components, three
    // hours: the RMS of sway, heave, roll, the contact force and the midship moment within
    // 3 % of the linear prediction Σ|H_n a_n|²/2 of the same components (the issue's
    // tolerance; the sampling of a finite record accounts for most of what is left).
    let b = barge();
    let spectrum = ssmlp_core::spectra::Spectrum::OneParameter { hs_m: ft_to_m(5.0) };
    let sea = Sea::new(&spectrum, b.env.gravity_m_s2, 200, 7).unwrap();
    for heading in [90.0, 150.0] {
        let m = model(&b, &sea, heading);
        let h = m.default_step_s();
        let mut sim = Simulation::new(&m, h, 120.0, ContactLaw { lift_off: false }).unwrap();
        let n = ((3.0 * 3600.0 + 120.0) / h) as usize;
        for _ in 0..n {
            sim.step(&m).unwrap();
        }
        let st = &sim.stats;
        let ns = sea.n;
        let mut checks = vec![];
        for j in [1, 2, 3, 4] {
            let fd = linear_rms((0..ns).map(|i| m.linear_motion[i][j]));
            checks.push((format!("mode {}", j + 1), st.motion[j].std_dev(), fd));
        }
        let fd = linear_rms((0..ns).map(|i| m.linear_contact[i][0][2]));
        checks.push(("contact force".into(), st.contact_force[0].std_dev(), fd));
        let fd = linear_rms((0..ns).map(|i| m.cuts[0].linear[1][i]));
        checks.push(("midship moment".into(), st.cut_loads[0][1].std_dev(), fd));
        checks.push((
            "elevation".into(),
            st.elevation.std_dev(),
            sea.variance().sqrt(),
        ));
        for (what, td, fd) in checks {
            eprintln!(
                "heading {heading} {what}: time domain {td:.4e}, linear {fd:.4e}, ratio {:.4}",
                td / fd
            );
            // Modes the heading hardly excites are round-off: skip them.
            if fd > 1e-9 * sea.variance().sqrt() {
                assert!(
                    (td / fd - 1.0).abs() < 0.03,
                    "heading {heading} {what}: {td} vs {fd}"
                );
            }
        }
        assert_eq!(st.unconverged_steps, 0);
    }
}

#[test]
fn free_decay_loses_energy_only_through_damping() {
    // No waves, a heave and roll displacement: the mechanical energy falls by exactly the
    // work of the damping forces (the average-acceleration scheme's energy balance is exact
    // for a linear system: to round-off), that work is never negative, and the motion dies.
    let b = barge();
    let sea = Sea::regular(1e-12, 0.8).unwrap();
    let m = model(&b, &sea, 90.0);
    let h = m.default_step_s();
    let mut sim = Simulation::new(&m, h, 0.0, ContactLaw { lift_off: false }).unwrap();
    sim.track_energy = true;
    sim.set_state(&m, [0.0, 0.0, 0.05, 0.02, 0.0, 0.0], [0.0; 6])
        .unwrap();
    let e0 = sim.energy(&m);
    let mut least_work = 0.0f64;
    for _ in 0..(120.0 / h) as usize {
        sim.step(&m).unwrap();
        least_work = least_work.min(sim.dissipated());
    }
    let e1 = sim.energy(&m);
    let balance = (e0 - e1 - sim.dissipated()) / e0;
    eprintln!("free decay: E0 {e0:.4e} J, E(120 s) {e1:.4e} J, dissipated {:.4e} J, balance {balance:.2e}", sim.dissipated());
    assert!(balance.abs() < 1e-6, "{balance}");
    assert!(least_work >= -1e-9 * e0, "{least_work}");
    assert!(e1 < 0.01 * e0, "{e1} of {e0}");
}

#[test]
fn the_lift_off_threshold_is_the_linear_prediction() {
    // A regular wave whose linear prediction brings the most loaded spring's dynamic force
    // to 97 % of its preload never opens a spring; at 103 % springs open every cycle.
    let b = barge();
    let omega = 0.8;
    let probe = Sea::regular(1.0, omega).unwrap();
    let m = model(&b, &probe, 90.0);
    let p = m.lift_off_prediction(0, 1.0);
    // A regular wave's amplitude is √2 × its RMS.
    let threshold = 1.0 / (p.rms_over_preload * std::f64::consts::SQRT_2);
    eprintln!(
        "lift-off starts at a wave amplitude of {threshold:.4} m (spring {})",
        p.spring
    );
    for (factor, opens) in [(0.97, false), (1.03, true)] {
        let sea = Sea::regular(factor * threshold, omega).unwrap();
        let m = model(&b, &sea, 90.0);
        let (_, _, sim) = steady_amplitudes(&m, omega, ContactLaw { lift_off: true });
        let ev = sim.stats.events[0];
        eprintln!("{factor} × threshold: {ev:?}");
        assert_eq!(ev.lift_offs > 0, opens, "{factor}: {ev:?}");
    }
}

#[test]
fn the_same_seed_gives_the_same_record() {
    // Hs 3 ft beam seas with lift-off allowed: two runs with one seed are identical to the
    // bit; another seed is another record.
    let b = barge();
    let spectrum = ssmlp_core::spectra::Spectrum::OneParameter { hs_m: ft_to_m(3.0) };
    let run = |seed: u64| {
        let sea = Sea::new(&spectrum, b.env.gravity_m_s2, 128, seed).unwrap();
        let m = model(&b, &sea, 90.0);
        let h = m.default_step_s();
        let mut sim = Simulation::new(&m, h, 60.0, ContactLaw { lift_off: true }).unwrap();
        let mut trace = vec![];
        for i in 0..(360.0 / h) as usize {
            sim.step(&m).unwrap();
            if i % 4 == 0 {
                trace.push(sim.sample(&m));
            }
        }
        (trace, sim.stats)
    };
    let (a, sa) = run(3);
    let (b2, _) = run(3);
    let (c, _) = run(4);
    assert!(sa.events[0].lift_offs > 0, "this sea lifts the barge off");
    assert!(a == b2, "the same seed gave another record");
    assert!(a != c, "another seed gave the same record");
}

#[test]
fn halving_the_step_changes_a_pounding_barge_little() {
    // A regular beam sea at 1.5 times the lift-off threshold: the barge lifts off and
    // lands every cycle. Half the default step moves the steady heave and roll (RMS over
    // the last 20 periods) and the largest spring force of an impact by less than 3 %: a
    // spring closes at the end of the step it closes in (no event location), so the
    // landing's timing, and what follows, carry an error of the order of the step
    // (docs/time-domain.md §7).
    let b = barge();
    let omega = 0.8;
    let probe = Sea::regular(1.0, omega).unwrap();
    let m = model(&b, &probe, 90.0);
    let p = m.lift_off_prediction(0, 1.0);
    let amplitude = 1.5 / (p.rms_over_preload * std::f64::consts::SQRT_2);
    let sea = Sea::regular(amplitude, omega).unwrap();
    let m = model(&b, &sea, 90.0);
    let period = 2.0 * std::f64::consts::PI / omega;
    let run = |h: f64| {
        let mut sim = Simulation::new(&m, h, 5.0 * period, ContactLaw { lift_off: true }).unwrap();
        let mut sq = [0.0f64; 6];
        let mut count = 0.0;
        let n = (40.0 * period / h) as usize;
        for i in 0..n {
            sim.step(&m).unwrap();
            if i > n / 2 {
                for (a, x) in sq.iter_mut().zip(sim.motion()) {
                    *a += x * x;
                }
                count += 1.0;
            }
        }
        (sq.map(|v| (v / count).sqrt()), sim.stats.events[0])
    };
    let h = m.default_step_s();
    let (a1, e1) = run(h);
    let (a2, e2) = run(0.5 * h);
    eprintln!(
        "step {h:.4} s: heave {:.5e} roll {:.5e} peak impact {:.5e} N, {} lift-offs",
        a1[2], a1[3], e1.peak_impact_force_n, e1.lift_offs
    );
    eprintln!(
        "step {:.4} s: heave {:.5e} roll {:.5e} peak impact {:.5e} N, {} lift-offs",
        0.5 * h,
        a2[2],
        a2[3],
        e2.peak_impact_force_n,
        e2.lift_offs
    );
    assert!(e1.lift_offs > 10, "{e1:?}");
    for (what, x, y) in [("heave", a1[2], a2[2]), ("roll", a1[3], a2[3])] {
        assert!((x / y - 1.0).abs() < 0.03, "{what}: {x} vs {y}");
    }
    let (x, y) = (e1.peak_impact_force_n, e2.peak_impact_force_n);
    assert!((x / y - 1.0).abs() < 0.03, "peak impact {x} vs {y}");
}

#[test]
fn friction_limits_the_horizontal_force() {
    // With a friction coefficient the horizontal contact force never exceeds μ times the
    // vertical force (to the Newton tolerance); without friction it is the linear spring's.
    let b = barge();
    let spectrum = ssmlp_core::spectra::Spectrum::OneParameter { hs_m: ft_to_m(5.0) };
    let sea = Sea::new(&spectrum, b.env.gravity_m_s2, 128, 5).unwrap();
    let mu = 0.05;
    let m = model_with(&b, &sea, 90.0, mu);
    let h = m.default_step_s();
    let mut sim = Simulation::new(&m, h, 30.0, ContactLaw { lift_off: true }).unwrap();
    let mut worst = 0.0f64;
    let mut slid = false;
    for _ in 0..(330.0 / h) as usize {
        sim.step(&m).unwrap();
        let s = sim.sample(&m);
        let limit = mu * s.contact_force_n[0].max(0.0);
        worst = worst.max(s.contact_horizontal_n[0] - limit);
        slid |= s.contact_horizontal_n[0] >= 0.999 * limit && limit > 0.0;
    }
    eprintln!("horizontal force beyond μN: {worst:.3e} N; sliding seen: {slid}");
    assert!(worst <= 1e-6 * m.contacts[0].static_reaction_n, "{worst}");
    assert!(slid, "μ = {mu} never reached");
}

#[test]
fn the_contact_rows_carry_the_patch_s_stiffness_and_reaction() {
    // The rows reproduce the Pais & Kausel static stiffness in heave, roll and pitch (to
    // round-off), their preloads sum to the static reaction with its moment, and the
    // dashpots give the impedance's heave damping at the design frequency.
    let b = barge();
    let cond = condition(&b);
    let c = &b.contacts[0];
    let w = 0.8;
    let band = (0.3, 2.0);
    let row = ssmlp_core::time_domain::contact::ContactRow::new(&cond, c, w, band, 0.0).unwrap();
    let (k0, _) = ssmlp_core::soil::patch::impedance_at_base(&c.soil, &c.patch, 0.0).unwrap();
    let (kd, _) = ssmlp_core::soil::patch::impedance_at_base(&c.soil, &c.patch, w).unwrap();
    let lin = row.linear_impedance_at_base(0.0);
    for m in [2, 3, 4] {
        let (got, want) = (lin[m][m].re, k0[m][m].re);
        assert!(
            (got / want - 1.0).abs() < 1e-12,
            "mode {m}: {got} vs {want}"
        );
    }
    let lin = row.linear_impedance_at_base(w);
    assert!((lin[2][2].im / kd[2][2].im - 1.0).abs() < 1e-12);
    let r: f64 = row.springs.iter().map(|s| s.preload).sum();
    let moment: f64 = row
        .springs
        .iter()
        .map(|s| s.preload * (s.x_m - row.base.x))
        .sum();
    let lever = c.static_reaction_x_m - c.patch.position.x;
    assert!((r / c.static_reaction_n - 1.0).abs() < 1e-12);
    assert!((moment - r * lever).abs() < 1e-9 * r * c.patch.length_m.max(1.0));
    eprintln!(
        "row against Pais & Kausel over {band:?} rad/s: {:.3?}",
        row.mismatch
    );
}

#[test]
fn the_cut_s_linear_load_is_the_frequency_domain_cut_sum() {
    // The linear prediction of the midship shear and moment against the frequency domain's
    // own sectional loads (`wave_loads::sectional_loads_recorded`) for the same motions and
    // contact forces: the operators taken apart from unit cases must add up to the sum, to
    // round-off. With the regular-wave test (time domain = this prediction) it makes the time
    // domain's cut load the frequency domain's.
    use ssmlp_core::dynamics::{hydrodynamics_sweep_recorded, Response, StripRecord, SweepRecord};
    use ssmlp_core::wave_loads::{sectional_loads_recorded, SectionalLoads};
    let b = barge();
    let cond = condition(&b);
    let omega = 0.9;
    for heading in [90.0f64, 150.0] {
        let sea = Sea::regular(1.0, omega).unwrap();
        let m = model(&b, &sea, heading);
        let mu = heading.to_radians();
        let n = b.hull.stations().len();
        let mut strips = vec![StripRecord::default(); n];
        let mut forces = vec![[num_complex::Complex64::new(0.0, 0.0); 4]; n];
        let mut hydro = [ssmlp_core::dynamics::Hydrodynamics::ZERO];
        let mut ws = WaveScratch::new();
        hydrodynamics_sweep_recorded(
            &cond,
            &[omega],
            &[mu],
            &mut ws.view(),
            &mut hydro,
            &mut SweepRecord {
                strips: &mut strips,
                forces: &mut forces,
            },
        )
        .unwrap();
        let resp = Response {
            motion: m.linear_motion[0],
            contact_force: m.linear_contact[0],
            n_contacts: 1,
            reserved: 0,
            rcond: 1.0,
        };
        let mut out = vec![SectionalLoads::ZERO];
        sectional_loads_recorded(
            &cond,
            &b.loading,
            &[omega],
            &[mu],
            &hydro,
            &[resp],
            &strips,
            &forces,
            0.0,
            &mut out,
        )
        .unwrap();
        let st = m.cuts[0].station;
        for (q, fd) in [
            (0, out[0].vertical_shear[st]),
            (1, out[0].vertical_moment[st]),
        ] {
            let ours = m.cuts[0].linear[q][0];
            let scale = fd.norm().max(1e-6 * out[0].vertical_moment[st].norm());
            eprintln!("heading {heading} q{q}: operators {ours:.6e}, cut sum {fd:.6e}");
            assert!((ours - fd).norm() < 1e-9 * scale.max(1.0), "{ours} vs {fd}");
        }
    }
}

#[test]
fn lewis_sections_give_a_model_that_passes_ogilvie() {
    // The paper's Lewis sections (deep water): A∞ from each station's Lewis form traced by
    // offsets, and the same Ogilvie check as the close-fit sections. Two solvers meet here
    // (the multipoles at every frequency, the close-fit solve at infinity on the traced
    // form), so their own difference adds to the fit's: within 3 % (the worst is roll, where
    // the barge's Lewis form has its tightest bilge), the close-fit sections' 2 % otherwise.
    let b = barge();
    let mut cond = condition(&b);
    cond.sections = SectionMethod::Lewis;
    let spectrum = ssmlp_core::spectra::Spectrum::OneParameter { hs_m: ft_to_m(5.0) };
    let sea = Sea::new(&spectrum, b.env.gravity_m_s2, 64, 1).unwrap();
    let m = model_of(&cond, &b, &sea, 90.0, 0.0);
    let f = m.fit;
    eprintln!(
        "Lewis: A error {:.4}, B error {:.4}",
        f.added_mass_error, f.damping_error
    );
    assert!(f.added_mass_error < 0.03 && f.damping_error < 0.02, "{f:?}");
}

#[test]
fn spoiled_inputs_are_refused_naming_the_field() {
    // Each spoiled input of the time domain is an error that names its field, never a panic
    // or a model that runs on a NaN.
    use ssmlp_core::Field;
    let b = barge();
    let sea = Sea::regular(0.5, 0.8).unwrap();
    let far = [100usize];
    let too_many = [0usize; 9];
    let mut nan_sea = sea;
    nan_sea.amplitude[0] = f64::NAN;
    let cond = condition(&b);
    let cuts = [10usize];
    let base = Setup {
        cond: &cond,
        loading: &b.loading,
        heading_rad: 1.0,
        sea: &sea,
        cuts: &cuts,
        axis_z_m: 0.0,
        grid: KernelGrid::new(4.0, 160).unwrap(),
        poles: ssmlp_core::time_domain::memory::DEFAULT_POLES,
        friction: 0.0,
        omega_design: 0.0,
    };
    let build = |setup: Setup| {
        let mut m = common::time_domain_model();
        let mut scratch = common::time_domain_scratch();
        let mut ws = WaveScratch::new();
        m.build(&setup, &mut ws.view(), &mut scratch).map(|_| ())
    };
    let field = |r: ssmlp_core::Result<()>| match r {
        Err(ssmlp_core::Error::Invalid { field, .. }) => Some(field),
        _ => None,
    };
    for (what, got, want) in [
        (
            "heading",
            field(build(Setup {
                heading_rad: f64::NAN,
                ..base
            })),
            Field::Heading,
        ),
        (
            "friction",
            field(build(Setup {
                friction: -0.1,
                ..base
            })),
            Field::Friction,
        ),
        (
            "axis",
            field(build(Setup {
                axis_z_m: f64::INFINITY,
                ..base
            })),
            Field::LoadAxis,
        ),
        (
            "design frequency",
            field(build(Setup {
                omega_design: f64::NAN,
                ..base
            })),
            Field::Frequency,
        ),
        (
            "cut",
            field(build(Setup { cuts: &far, ..base })),
            Field::StationPosition,
        ),
        (
            "cuts",
            field(build(Setup {
                cuts: &too_many,
                ..base
            })),
            Field::Count,
        ),
        (
            "poles",
            field(build(Setup { poles: 99, ..base })),
            Field::Count,
        ),
        (
            "sea",
            field(build(Setup {
                sea: &nan_sea,
                ..base
            })),
            Field::WaveHeight,
        ),
    ] {
        assert_eq!(got, Some(want), "{what}");
    }
    assert!(KernelGrid::new(f64::NAN, 100).is_err());
    assert!(KernelGrid::new(4.0, 100_000).is_err());
    assert!(Sea::regular(f64::NAN, 0.8).is_err());
    assert!(Sea::regular(1.0, -1.0).is_err());
    let spectrum = ssmlp_core::spectra::Spectrum::OneParameter { hs_m: 1.0 };
    assert!(Sea::new(&spectrum, 9.81, 0, 1).is_err());
    assert!(Sea::new(&spectrum, 9.81, 100_000, 1).is_err());
    let m = model(&b, &sea, 90.0);
    for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(
            Simulation::new(&m, h, 10.0, ContactLaw { lift_off: true }).is_err(),
            "step {h}"
        );
    }
    assert!(Simulation::new(&m, 0.01, f64::NAN, ContactLaw { lift_off: true }).is_err());
}

#[test]
fn seeded_seas_and_contacts_give_finite_records() {
    // Twenty seeded draws of sea (Hs up to 8 m, any spectrum peak), heading, friction and
    // contact law: every step succeeds or fails with an error, and a success is finite.
    let b = barge();
    let mut g = ssmlp_core::time_domain::sea::SplitMix64::new(2026);
    for _ in 0..20 {
        let hs = 8.0 * g.next_f64() + 0.01;
        let tp = 3.0 + 15.0 * g.next_f64();
        let spectrum = ssmlp_core::spectra::Spectrum::Bretschneider { hs_m: hs, tp_s: tp };
        let sea = Sea::new(&spectrum, b.env.gravity_m_s2, 16, g.next_u64()).unwrap();
        let heading = 360.0 * g.next_f64();
        let friction = if g.next_f64() < 0.5 {
            0.0
        } else {
            g.next_f64()
        };
        let m = model_with(&b, &sea, heading, friction);
        let law = ContactLaw {
            lift_off: g.next_f64() < 0.7,
        };
        let mut sim = Simulation::new(&m, m.default_step_s(), 5.0, law).unwrap();
        for _ in 0..(30.0 / m.default_step_s()) as usize {
            match sim.step(&m) {
                Ok(_) => {
                    let s = sim.sample(&m);
                    assert!(
                        s.motion.iter().all(|v| v.is_finite()),
                        "Hs {hs} Tp {tp}: {s:?}"
                    );
                    assert!(s
                        .contact_force_n
                        .iter()
                        .all(|v| v.is_finite() && *v >= 0.0 || !law.lift_off));
                    assert!(s.cut_loads.iter().flatten().all(|v| v.is_finite()));
                }
                Err(e) => {
                    eprintln!("Hs {hs} Tp {tp}: stopped with {e:?}");
                    break;
                }
            }
        }
    }
}

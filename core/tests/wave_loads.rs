//! Sectional loads in waves (hydrodynamics.md §8) on the paper's box barge: closure at the forward
//! end, independence of the reference point, the long-wave limit, and the diagnostic when
//! the rigid body and the loading disagree.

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

use ssmlp_core::dynamics::{
    hydrodynamics_sweep, hydrodynamics_sweep_recorded, solve_with, Condition, Contact,
    Hydrodynamics, Response, RigidBody, StripRecord, SweepRecord,
};
use ssmlp_core::environment::Environment;
use ssmlp_core::hull::Hull;
use ssmlp_core::linalg::C64;
use ssmlp_core::loading::Loading;
use ssmlp_core::soil::{Soil, SoilKind};
use ssmlp_core::statics::grounding::{equilibrium, Equilibrium, Grounding, Observation, Scenario};
use ssmlp_core::units::ft_to_m;
use ssmlp_core::wave_loads::{sectional_loads_recorded, sectional_loads_sweep, SectionalLoads};

struct Barge {
    hull: Hull,
    loading: Loading,
    env: Environment,
}

/// The paper's barge with a uniform loading whose pitch and yaw radii are the distribution's
/// own (so the rigid body and the loads agree), unless `gyradius_pitch` is given.
fn barge(gyradius_pitch: Option<f64>) -> Barge {
    let env = Environment::default();
    let (l, b) = (ft_to_m(177.15), ft_to_m(59.06));
    let hull = Hull::box_barge(l, b, ft_to_m(13.153), 41).unwrap();
    let t = ft_to_m(8.98);
    let mut loading =
        Loading::displacement_at(&hull, &env, t, t, true, ft_to_m(6.58), [0.35 * b, 1.0, 1.0])
            .unwrap();
    let k = loading.longitudinal_gyradius(&hull);
    loading.gyradius = [0.35 * b, gyradius_pitch.unwrap_or(k), k];
    Barge { hull, loading, env }
}

fn floating(b: &Barge, reference_x: f64, reference_height: f64) -> Condition<'_> {
    let t = ft_to_m(8.98);
    Condition {
        env: b.env,
        hull: &b.hull,
        draft_aft_m: t,
        draft_fwd_m: t,
        body: RigidBody::from_loading(&b.hull, &b.loading).unwrap(),
        contacts: &[],
        reference_x_m: reference_x,
        reference_height_m: reference_height,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: ssmlp_core::dynamics::SectionMethod::Lewis,
        seabed: ssmlp_core::dynamics::Seabed::NONE,
    }
}

/// Table 2 row 3 of the paper: bow on a 10 ft shelf, drafts 5.70 ft fwd / 10.60 ft aft.
fn row3(b: &Barge) -> Equilibrium {
    let g = Grounding {
        scenario: Scenario::Shelf {
            x_start: ft_to_m(88.575 - 10.0),
            x_end: ft_to_m(88.575),
        },
        observation: Observation::Drafts {
            aft: ft_to_m(10.60),
            fwd: ft_to_m(5.70),
        },
        contact_breadth: 0.0,
    };
    equilibrium(&b.hull, &b.loading, &b.env, &g).unwrap()
}

fn grounded<'a>(b: &'a Barge, eq: &Equilibrium, contacts: &'a [Contact], rx: f64) -> Condition<'a> {
    Condition {
        env: b.env,
        hull: &b.hull,
        draft_aft_m: eq.hydro.draft_aft,
        draft_fwd_m: eq.hydro.draft_fwd,
        body: RigidBody::from_loading(&b.hull, &b.loading).unwrap(),
        contacts,
        reference_x_m: rx,
        reference_height_m: 0.0,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: ssmlp_core::dynamics::SectionMethod::Lewis,
        seabed: ssmlp_core::dynamics::Seabed::NONE,
    }
}

/// Hydrodynamics, responses and loads on a grid, loads about the axis at `axis_z` above the
/// baseline.
fn run(
    cond: &Condition,
    loading: &Loading,
    omegas: &[f64],
    headings_deg: &[f64],
    axis_z: f64,
) -> (Vec<Response>, Vec<SectionalLoads>) {
    let mut scratch = common::WaveScratch::new();
    let mut ws = scratch.view();
    let mu: Vec<f64> = headings_deg.iter().map(|d| d.to_radians()).collect();
    let n = omegas.len() * mu.len();
    let mut h = vec![Hydrodynamics::ZERO; n];
    hydrodynamics_sweep(cond, omegas, &mu, &mut ws, &mut h).unwrap();
    let resp: Vec<Response> = h
        .iter()
        .enumerate()
        .map(|(i, h)| solve_with(cond, omegas[i / mu.len()], h).unwrap())
        .collect();
    let mut loads = vec![SectionalLoads::ZERO; n];
    sectional_loads_sweep(
        cond, loading, omegas, &mu, &h, &resp, axis_z, &mut ws, &mut loads,
    )
    .unwrap();
    (resp, loads)
}

const OMEGAS: [f64; 3] = [0.35, 0.7, 1.2];
const HEADINGS: [f64; 4] = [180.0, 135.0, 90.0, 30.0];

#[test]
fn free_floating_loads_close_at_the_bow() {
    // hydrodynamics.md §8 closure: with the rigid body of the loading itself, the loads at the
    // forward end are the residual of the equations of motion, round-off only (1e-10 of
    // ρ g A_wp and ρ g A_wp L; the 6×6 solve's rcond is ~1e-6, its residual ~1e-15).
    let b = barge(None);
    let cond = floating(&b, 0.0, 0.0);
    let (_, loads) = run(&cond, &b.loading, &OMEGAS, &HEADINGS, ft_to_m(8.98));
    for (i, l) in loads.iter().enumerate() {
        assert!(l.worst_closure() < 1e-10, "case {i}: {:?}", l.closure);
        // The aft end carries nothing (the cut at the first station has no load aft of it).
        assert!(l.vertical_shear[0].norm() == 0.0 && l.vertical_moment[0].norm() == 0.0);
        // Something to close: the loads are not trivially zero (except in beam seas, where a
        // uniform prism moves as a whole and carries no internal load at all).
        if HEADINGS[i % HEADINGS.len()] == 90.0 {
            continue;
        }
        let peak = l
            .vertical_moment
            .iter()
            .chain(l.horizontal_moment.iter())
            .map(|z| z.norm())
            .fold(0.0, f64::max);
        assert!(peak > 1e3, "case {i}: peak {peak}");
    }
}

#[test]
fn terms_at_r_are_inside_the_closure() {
    // hydrodynamics.md §4.1 and §8: the extra stiffness and damping and the viscous roll
    // damping act at R, the loads take them there, and the loads still close to round-off
    // (the tolerance of the case without them), with R off the centre and off a station.
    // The terms are not inert: the midship moment changes.
    let b = barge(None);
    let x_r = 7.3;
    let plain = floating(&b, x_r, 0.0);
    let c33 = ssmlp_core::dynamics::restoring(&plain).unwrap()[2][2];
    let l = b.hull.lpp();
    let mut cond = floating(&b, x_r, 0.0);
    cond.roll_damping_fraction = 0.05;
    cond.extra.stiffness[2][2] = 0.4 * c33;
    cond.extra.stiffness[4][4] = 0.4 * c33 * (0.2 * l).powi(2);
    cond.extra.stiffness[1][5] = 0.1 * c33 * l;
    cond.extra.stiffness[5][1] = 0.1 * c33 * l;
    cond.extra.stiffness[0][0] = 0.2 * c33;
    cond.extra.damping[2][2] = 0.2 * c33;
    cond.extra.damping[4][2] = 0.05 * c33 * l;
    cond.extra.damping[3][3] = 0.01 * c33 * l * l;
    let (_, loads) = run(&cond, &b.loading, &OMEGAS, &HEADINGS, ft_to_m(8.98));
    let (_, before) = run(&plain, &b.loading, &OMEGAS, &HEADINGS, ft_to_m(8.98));
    let mid = b.hull.stations().len() / 2;
    for (i, (l, p)) in loads.iter().zip(&before).enumerate() {
        assert!(l.worst_closure() < 1e-10, "case {i}: {:?}", l.closure);
        if HEADINGS[i % HEADINGS.len()] == 180.0 {
            let change = (l.vertical_moment[mid] / p.vertical_moment[mid] - 1.0).norm();
            assert!(
                change > 0.05,
                "case {i}: the terms changed the moment by {change}"
            );
        }
    }
}

#[test]
fn grounded_loads_close_at_the_bow() {
    // The same with the bow on the shelf in clay: soil impedance, static reaction and its
    // lever changes, all inside the closure. Static balance first (the closure needs
    // ρg∇ + R = W exactly, as the equilibrium gives it).
    let b = barge(None);
    let eq = row3(&b);
    let (contacts, n) = Contact::from_equilibrium(&eq, Soil::preset(SoilKind::Clay));
    assert_eq!(n, 1);
    let buoyancy = eq.hydro.displacement * b.env.gravity_m_s2;
    assert!((buoyancy + eq.reaction - eq.weight).abs() < 1e-9 * eq.weight);
    let cond = grounded(&b, &eq, &contacts[..n], eq.reaction_x);
    let (resp, loads) = run(&cond, &b.loading, &OMEGAS, &HEADINGS, ft_to_m(8.0));
    for (i, l) in loads.iter().enumerate() {
        assert!(l.worst_closure() < 1e-10, "case {i}: {:?}", l.closure);
        assert!(resp[i].contact_force[0][2].norm() > 1e3);
    }
}

#[test]
fn a_body_that_disagrees_with_the_loading_shows_in_the_closure() {
    // The paper's 0.25 L pitch radius against the uniform loading's 0.289 L: the pitch
    // inertia differs by 25 %, and the closure residual reports it instead of hiding it.
    let l = ft_to_m(177.15);
    let b = barge(Some(0.25 * l));
    let cond = floating(&b, 0.0, 0.0);
    let (_, loads) = run(&cond, &b.loading, &[0.7], &[180.0], ft_to_m(8.98));
    assert!(loads[0].closure[1] > 1e-4, "{:?}", loads[0].closure);
}

#[test]
fn loads_do_not_depend_on_the_reference_point() {
    // Moving R along the ship and up to G changes every matrix but not the loads about a
    // fixed axis. The wave phase is referred to R: compare amplitudes. 1e-7 of the largest
    // value: round-off of the 6×6 solve (rcond ~1e-6).
    let b = barge(None);
    let eq = row3(&b);
    let (contacts, n) = Contact::from_equilibrium(&eq, Soil::preset(SoilKind::Sand));
    let axis = ft_to_m(6.0);
    let base = grounded(&b, &eq, &contacts[..n], eq.reaction_x);
    let mut moved = grounded(&b, &eq, &contacts[..n], -20.0);
    moved.reference_height_m = 1.5;
    let (_, l0) = run(&base, &b.loading, &[0.5, 1.1], &[180.0, 60.0], axis);
    let (_, l1) = run(&moved, &b.loading, &[0.5, 1.1], &[180.0, 60.0], axis);
    for (a, c) in l0.iter().zip(l1.iter()) {
        for (x, y) in [
            (&a.vertical_shear, &c.vertical_shear),
            (&a.vertical_moment, &c.vertical_moment),
            (&a.horizontal_shear, &c.horizontal_shear),
            (&a.horizontal_moment, &c.horizontal_moment),
            (&a.torsion, &c.torsion),
        ] {
            let peak = x.iter().map(|z| z.norm()).fold(0.0, f64::max);
            for (p, q) in x.iter().zip(y.iter()) {
                assert!((p.norm() - q.norm()).abs() <= 1e-7 * peak, "{p} vs {q}");
            }
        }
    }
}

#[test]
fn long_waves_carry_the_ship_without_bending_it() {
    // ω → 0: the free ship follows the wave surface, buoyancy and weight stay in balance
    // section by section, and the bending moment vanishes like (kL)². At ω = 0.1 rad/s
    // (λ = 6.2 km, kL = 0.05) it must be under 1 % of its value at ω = 0.7 rad/s.
    let b = barge(None);
    let cond = floating(&b, 0.0, 0.0);
    let (_, l) = run(&cond, &b.loading, &[0.1, 0.7], &[180.0], ft_to_m(8.98));
    let mid = 20;
    let (low, high) = (
        l[0].vertical_moment[mid].norm(),
        l[1].vertical_moment[mid].norm(),
    );
    assert!(low < 1e-2 * high, "{low} vs {high}");
    // Head seas on a symmetric barge: no horizontal loads at all.
    assert!(l[1]
        .horizontal_moment
        .iter()
        .all(|z| z.norm() < 1e-6 * high));
}

#[test]
fn recorded_sweep_gives_the_same_loads_without_solving_again() {
    // The host pipeline (and any caller with memory for it) records the strips of the
    // hydrodynamics sweep; the loads from the record must equal the loads that prepare and
    // solve every section again (same arithmetic, 1e-12 of the largest value).
    let b = barge(None);
    let eq = row3(&b);
    let (contacts, n) = Contact::from_equilibrium(&eq, Soil::preset(SoilKind::Clay));
    let cond = grounded(&b, &eq, &contacts[..n], eq.reaction_x);
    let (omegas, mu) = (
        [0.4, 0.9, 1.6],
        [0.0f64, 60f64.to_radians(), 180f64.to_radians()],
    );
    let mut scratch = common::WaveScratch::new();
    let mut ws = scratch.view();
    let cases = omegas.len() * mu.len();
    let mut h = vec![Hydrodynamics::ZERO; cases];
    let (ls, lf) = SweepRecord::lengths(b.hull.stations().len(), omegas.len(), mu.len());
    let mut strips = vec![StripRecord::default(); ls];
    let mut forces = vec![[C64::new(0.0, 0.0); 4]; lf];
    let mut record = SweepRecord {
        strips: &mut strips,
        forces: &mut forces,
    };
    hydrodynamics_sweep_recorded(&cond, &omegas, &mu, &mut ws, &mut h, &mut record).unwrap();
    let mut plain = vec![Hydrodynamics::ZERO; cases];
    hydrodynamics_sweep(&cond, &omegas, &mu, &mut ws, &mut plain).unwrap();
    assert_eq!(h, plain, "recording must not change the hydrodynamics");
    let resp: Vec<Response> = h
        .iter()
        .enumerate()
        .map(|(i, h)| solve_with(&cond, omegas[i / mu.len()], h).unwrap())
        .collect();
    let axis = ft_to_m(7.0);
    let mut again = vec![SectionalLoads::ZERO; cases];
    sectional_loads_sweep(
        &cond, &b.loading, &omegas, &mu, &h, &resp, axis, &mut ws, &mut again,
    )
    .unwrap();
    let mut fast = vec![SectionalLoads::ZERO; cases];
    sectional_loads_recorded(
        &cond, &b.loading, &omegas, &mu, &h, &resp, &strips, &forces, axis, &mut fast,
    )
    .unwrap();
    for (a, c) in again.iter().zip(fast.iter()) {
        for (x, y) in [
            (&a.vertical_shear, &c.vertical_shear),
            (&a.vertical_moment, &c.vertical_moment),
            (&a.horizontal_moment, &c.horizontal_moment),
            (&a.torsion, &c.torsion),
        ] {
            let peak = x.iter().map(|z| z.norm()).fold(0.0, f64::max);
            for (p, q) in x.iter().zip(y.iter()) {
                assert!((p - q).norm() <= 1e-12 * peak, "{p} vs {q}");
            }
        }
    }
}

#[test]
fn an_off_centre_contact_still_closes() {
    // A patch 3 m to port of the centre plane: its static reaction's lever under yaw is the
    // restoring term C56 = −R y; the loads' lever changes include it, so closure at the bow
    // holds only if the assembly has it too (an independent check of that term).
    let b = barge(None);
    let eq = row3(&b);
    let (mut contacts, n) = Contact::from_equilibrium(&eq, Soil::preset(SoilKind::Sand));
    contacts[0].patch.position.y = 3.0;
    contacts[0].patch.breadth_m = 8.0;
    let cond = grounded(&b, &eq, &contacts[..n], eq.reaction_x);
    let (_, loads) = run(
        &cond,
        &b.loading,
        &[0.5, 1.1],
        &[45.0, 90.0, 150.0],
        ft_to_m(8.0),
    );
    for (i, l) in loads.iter().enumerate() {
        assert!(l.worst_closure() < 1e-10, "case {i}: {:?}", l.closure);
    }
}

/// A free-floating box (L 54 m, B 18 m, T 2.74 m) hogging in still water: 79 % of its mass
/// in 10 m blocks at the ends, the rest uniform (about 90 MN·m at midships).
fn hogging_box() -> Barge {
    let env = Environment::default();
    let (l, b, t) = (54.0, 18.0, 2.74);
    let hull = Hull::box_barge(l, b, 5.0, 41).unwrap();
    let mass = env.water_density_kg_m3 * l * b * t;
    let ends = 0.79 * mass;
    let mut loading = Loading::uniform(&hull, mass - ends, 4.0, [0.35 * b, 1.0, 1.0]).unwrap();
    loading.add_item(&hull, 0.5 * ends, -27.0, -17.0).unwrap();
    loading.add_item(&hull, 0.5 * ends, 17.0, 27.0).unwrap();
    let k = loading.longitudinal_gyradius(&hull);
    loading.gyradius = [0.35 * b, k, k];
    Barge { hull, loading, env }
}

/// Still-water shear and moment of a free-floating condition (no reaction).
fn still_water(b: &Barge, t: f64) -> ssmlp_core::statics::loads::StillWaterLoads {
    use ssmlp_core::hull::MAX_STATIONS;
    use ssmlp_core::statics::distribution::Distribution;
    let rho_g = b.env.water_density_kg_m3 * b.env.gravity_m_s2;
    let mut lin = [0.0; MAX_STATIONS];
    let mut con = [0.0; MAX_STATIONS];
    for (i, l) in lin.iter_mut().enumerate().take(b.hull.stations().len()) {
        *l = rho_g * b.hull.section_at(i, t, t).area;
    }
    for (c, w) in con.iter_mut().zip(b.loading.mass_per_length.iter()) {
        *c = -b.env.gravity_m_s2 * w;
    }
    let w = b.loading.total_mass(&b.hull) * b.env.gravity_m_s2;
    ssmlp_core::statics::loads::integrate(&b.hull, &lin, &con, &Distribution::point(0.0, 0.0), w)
}

fn box_floating(b: &Barge, t: f64) -> Condition<'_> {
    Condition {
        env: b.env,
        hull: &b.hull,
        draft_aft_m: t,
        draft_fwd_m: t,
        body: RigidBody::from_loading(&b.hull, &b.loading).unwrap(),
        contacts: &[],
        reference_x_m: 0.0,
        reference_height_m: 0.0,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: ssmlp_core::dynamics::SectionMethod::Lewis,
        seabed: ssmlp_core::dynamics::Seabed::NONE,
    }
}

#[test]
fn loads_are_in_ship_axes() {
    // Class rules and strip codes give sectional loads in ship axes. In earth axes the
    // still-water moment M_s turned by roll θx shows as a horizontal moment θx·M_s, by yaw as
    // a torsion θz·M_s, and the still-water shear V_s as a horizontal shear θx·V_s.
    //
    // The long-wave limit decides it without a reference code: a free ship riding a long
    // wave sees, in its own axes, an effective gravity g(1 + kζ) normal to its waterplane
    // (the fluid's acceleration −gkζ added to g). Weight, buoyancy and inertia all scale
    // with it, so per unit amplitude the vertical loads tend to k × the still-water loads
    // and the horizontal loads and torsion to o(k). ω = 0.05 rad/s: kL = 0.014 on this 54 m
    // box, so the leading-order statements hold to a few per cent of k × the largest
    // still-water load of each kind (5 %: the phase of the wave changes by kL cos µ along
    // the hull; the earth-axis horizontal moment is of order 100 % of that scale).
    let b = hogging_box();
    let t = 2.74;
    let sw = still_water(&b, t);
    let m_s = sw.moment[..sw.n].iter().fold(0.0f64, |a, m| a.max(m.abs()));
    let v_s = sw.shear[..sw.n].iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!((m_s - 90e6).abs() < 5e6, "still-water moment {m_s}");
    let cond = box_floating(&b, t);
    let omega = 0.05;
    let (resp, l) = run(&cond, &b.loading, &[0.3, omega], &[60.0], t);
    let mid = 20;
    eprintln!(
        "omega 0.3, mu 60, x 0: horizontal BM {:.4} MN m/m, torsion {:.4} MN m/m, horizontal shear {:.4} MN/m (roll {:.3e}, yaw {:.3e} rad/m)",
        l[0].horizontal_moment[mid].norm() / 1e6,
        l[0].torsion[mid].norm() / 1e6,
        l[0].horizontal_shear[mid].norm() / 1e6,
        resp[0].motion[3].norm(),
        resp[0].motion[5].norm(),
    );
    let k = omega * omega / b.env.gravity_m_s2;
    let long = &l[1];
    let mut worst = [0.0f64; 5];
    for i in 0..sw.n {
        for (j, (name, value, expected, scale)) in [
            (
                "vertical shear",
                long.vertical_shear[i],
                k * sw.shear[i].abs(),
                v_s,
            ),
            (
                "vertical moment",
                long.vertical_moment[i],
                k * sw.moment[i].abs(),
                m_s,
            ),
            ("horizontal shear", long.horizontal_shear[i], 0.0, v_s),
            ("horizontal moment", long.horizontal_moment[i], 0.0, m_s),
            ("torsion", long.torsion[i], 0.0, m_s),
        ]
        .into_iter()
        .enumerate()
        {
            let err = (value.norm() - expected).abs() / (k * scale);
            worst[j] = worst[j].max(err);
            assert!(
                err < 0.05,
                "station {i}: {name} {} against {expected} (k·static {})",
                value.norm(),
                k * scale
            );
        }
    }
    eprintln!("long-wave limit, worst error / (k·static): {worst:?}");
}

#[test]
fn a_denormal_water_density_gives_finite_loads_or_an_error() {
    // ρ = 5e-324 kg/m³ is positive and finite but scales the closure by 1/ρ. Hydrodynamics
    // and motions of the normal condition, loads asked for a condition with that density
    // (what a C caller can hand over): the loads must come back finite, closure included,
    // or be refused naming the water density.
    let mut b = barge(None);
    let mu = [150f64.to_radians()];
    let cond0 = floating(&b, 0.0, 0.0);
    let mut scratch = common::WaveScratch::new();
    let mut ws = scratch.view();
    let mut h = vec![Hydrodynamics::ZERO; 1];
    hydrodynamics_sweep(&cond0, &[0.7], &mu, &mut ws, &mut h).unwrap();
    let resp = vec![solve_with(&cond0, 0.7, &h[0]).unwrap()];
    b.env.water_density_kg_m3 = 5e-324;
    let cond = floating(&b, 0.0, 0.0);
    let mut loads = vec![SectionalLoads::ZERO; 1];
    match sectional_loads_sweep(
        &cond,
        &b.loading,
        &[0.7],
        &mu,
        &h,
        &resp,
        2.0,
        &mut ws,
        &mut loads,
    ) {
        Err(ssmlp_core::Error::OutOfRange { field, .. }) => {
            assert_eq!(field, ssmlp_core::Field::WaterDensity)
        }
        Err(e) => panic!("{e:?}"),
        Ok(()) => {
            let l = &loads[0];
            assert!(l.closure.iter().all(|c| c.is_finite()), "{:?}", l.closure);
        }
    }
}

//! The ship in regular waves (hydrodynamics.md §4–5): identities and limits of the strip-theory
//! assembly and the motion solve, on the paper's box barge (177.15 × 59.06 × 13.153 ft,
//! draft 8.98 ft).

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

use ssmlp_core::conventions::Vec3;
use ssmlp_core::dynamics::{
    extra_load, hydrodynamics, mass_matrix, restoring, solve_motions, solve_with, Condition,
    Contact, RigidBody, Workspace,
};
use ssmlp_core::environment::Environment;
use ssmlp_core::hull::Hull;
use ssmlp_core::linalg::{Vec6, C64};
use ssmlp_core::soil::{ContactPatch, Soil, SoilKind};
use ssmlp_core::units::ft_to_m;
use ssmlp_core::{Error, Field};

struct Barge {
    hull: Hull,
    draft: f64,
    length: f64,
    breadth: f64,
    env: Environment,
}

fn barge() -> Barge {
    let (l, b) = (ft_to_m(177.15), ft_to_m(59.06));
    Barge {
        hull: Hull::box_barge(l, b, ft_to_m(13.153), 41).unwrap(),
        draft: ft_to_m(8.98),
        length: l,
        breadth: b,
        env: Environment::default(),
    }
}

/// Displaced mass at the barge's draft (a box: exact, and the trapezoidal rule is too).
fn displaced_mass(b: &Barge) -> f64 {
    b.env.water_density_kg_m3 * b.length * b.breadth * b.draft
}

fn floating<'a>(b: &'a Barge, reference_x: f64) -> Condition<'a> {
    Condition {
        env: b.env,
        hull: &b.hull,
        draft_aft_m: b.draft,
        draft_fwd_m: b.draft,
        body: RigidBody {
            mass_kg: displaced_mass(b),
            cog_x_m: b.hull.x_ap + 0.5 * b.length,
            cog_z_m: b.draft,
            gyradius_roll_m: 0.35 * b.breadth,
            gyradius_pitch_m: 0.25 * b.length,
            gyradius_yaw_m: 0.25 * b.length,
        },
        contacts: &[],
        reference_x_m: reference_x,
        reference_height_m: 0.0,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: ssmlp_core::dynamics::SectionMethod::Lewis,
        seabed: ssmlp_core::dynamics::Seabed::NONE,
    }
}

fn workspace() -> common::WaveScratch {
    common::WaveScratch::new()
}

fn abs6(x: &Vec6) -> [f64; 6] {
    x.map(|z| z.norm())
}

#[test]
fn long_waves_free_floating_follow_the_surface() {
    // ω → 0 (hydrodynamics.md §4 limits): heave RAO → 1 and the rotation → the wave slope k.
    // At ω = 0.1 rad/s the wave is 6.2 km long against a 54 m barge: the residual is the
    // O(kL, kB) dynamic correction, well under 1 %.
    let b = barge();
    let mid = b.hull.x_ap + 0.5 * b.length;
    let cond = floating(&b, mid);
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let w = 0.1;
    let k = w * w / b.env.gravity_m_s2;
    let beam = solve_motions(&cond, w, 90f64.to_radians(), &mut ws).unwrap();
    let a = abs6(&beam.motion);
    assert!((a[2] - 1.0).abs() < 1e-2, "beam-sea heave {}", a[2]);
    assert!((a[3] / k - 1.0).abs() < 1e-2, "roll/k {}", a[3] / k);
    // Phases (hydrodynamics.md §0 axes): the wave from starboard ζ = e^{−iky} has slope −ik, which
    // lifts the port side: roll = −ik; the sway is the orbital displacement −i.
    let m = beam.motion;
    let near = |z: C64, re: f64, im: f64, tol: f64| (z - C64::new(re, im)).norm() <= tol;
    assert!(near(m[2], 1.0, 0.0, 1e-2), "heave {}", m[2]);
    assert!(near(m[3] / k, 0.0, -1.0, 1e-2), "roll/k {}", m[3] / k);
    assert!(near(m[1], 0.0, -1.0, 1e-2), "sway {}", m[1]);
    let head = solve_motions(&cond, w, 180f64.to_radians(), &mut ws).unwrap();
    let a = abs6(&head.motion);
    assert!((a[2] - 1.0).abs() < 1e-2, "head-sea heave {}", a[2]);
    assert!((a[4] / k - 1.0).abs() < 1e-2, "pitch/k {}", a[4] / k);
    // Head seas ζ = e^{+ikx}: slope +ik raises the bow, a negative pitch: pitch = −ik; the
    // surge is the orbital displacement +i (FK plus the A11·u̇* diffraction term).
    let m = head.motion;
    assert!(near(m[4] / k, 0.0, -1.0, 1e-2), "pitch/k {}", m[4] / k);
    assert!(near(m[0], 0.0, 1.0, 1e-2), "surge {}", m[0]);
    // Symmetry: no lateral motion in head seas, no pitch in beam seas of a symmetric barge.
    assert!(a[1] < 1e-9 && a[3] < 1e-9 && a[5] < 1e-9);
}

fn grounded_contacts(b: &Barge, soil: Soil, reaction: f64) -> [Contact; 1] {
    [Contact {
        soil,
        patch: ContactPatch {
            length_m: ft_to_m(10.0),
            breadth_m: b.breadth,
            embedment_m: ft_to_m(1.0),
            position: Vec3 {
                x: b.hull.x_ap + 0.8 * b.length,
                y: 0.0,
                z: 0.0,
            },
        },
        static_reaction_n: reaction,
        static_reaction_x_m: b.hull.x_ap + 0.8 * b.length,
    }]
}

/// A grounded condition in static equilibrium: weight = buoyancy + reaction, and moments
/// balance (G placed so), at the floating draft.
fn grounded<'a>(b: &'a Barge, contacts: &'a [Contact], reference_x: f64) -> Condition<'a> {
    let mut c = floating(b, reference_x);
    let reaction: f64 = contacts.iter().map(|c| c.static_reaction_n).sum();
    let buoyancy = displaced_mass(b) * b.env.gravity_m_s2;
    let x_b = b.hull.x_ap + 0.5 * b.length;
    let moment: f64 = buoyancy * x_b
        + contacts
            .iter()
            .map(|c| c.static_reaction_n * c.patch.position.x)
            .sum::<f64>();
    let weight = buoyancy + reaction;
    c.body.mass_kg = weight / b.env.gravity_m_s2;
    c.body.cog_x_m = moment / weight;
    c.contacts = contacts;
    c
}

#[test]
fn motions_of_a_fixed_point_do_not_depend_on_the_reference_point() {
    // Moving R along the ship changes every matrix (lever arms) but not the physics. The
    // incident wave's phase is referred to R, so compare amplitudes and the phase-corrected
    // motion. Tolerance 1e-7 relative: round-off of the 6×6 solve (rcond ~1e-6).
    let b = barge();
    let contacts = grounded_contacts(&b, Soil::preset(SoilKind::Clay), 2.0e6);
    let mut scratch = workspace();
    let mut ws = scratch.view();
    for (w, mu_deg) in [(0.6, 0.0), (0.9, 30.0), (1.2, 90.0), (0.45, 150.0)] {
        let mu = f64::to_radians(mu_deg);
        let x1 = b.hull.x_ap + 0.5 * b.length;
        let x2 = b.hull.x_ap + 0.8 * b.length;
        let c1 = grounded(&b, &contacts, x1);
        let c2 = grounded(&b, &contacts, x2);
        let r1 = solve_motions(&c1, w, mu, &mut ws).unwrap();
        let r2 = solve_motions(&c2, w, mu, &mut ws).unwrap();
        // A hull point off the centre line, in the bottom, near the stern.
        let (px, py, pz) = (b.hull.x_ap + 0.1 * b.length, 5.0, 0.0);
        let m1 = r1.motion_at(&c1, px, py, pz);
        let m2 = r2.motion_at(&c2, px, py, pz);
        // ζ at R2 is ζ at R1 times e^{−ik(x2 − x1)cos µ}: motions per ζ(R2) are those per
        // ζ(R1) times the inverse.
        let k = w * w / b.env.gravity_m_s2;
        let shift = C64::from_polar(1.0, k * (x2 - x1) * mu.cos());
        let scale = m1.iter().map(|z| z.norm()).fold(0.0, f64::max);
        for j in 0..6 {
            let d = (m1[j] * shift - m2[j]).norm();
            assert!(
                d <= 1e-7 * scale,
                "ω {w} µ {mu_deg} mode {j}: {} vs {}",
                m1[j],
                m2[j]
            );
        }
        // R raised 2.5 m above the waterline (towards G of a deep-loaded ship): same physics,
        // and the same incident-wave phase (same x).
        let mut c3 = grounded(&b, &contacts, x1);
        c3.reference_height_m = 2.5;
        let r3 = solve_motions(&c3, w, mu, &mut ws).unwrap();
        let m3 = r3.motion_at(&c3, px, py, pz);
        for j in 0..6 {
            let d = (m1[j] - m3[j]).norm();
            assert!(
                d <= 1e-7 * scale,
                "height: ω {w} µ {mu_deg} mode {j}: {} vs {}",
                m1[j],
                m3[j]
            );
        }
        // The contact force is a physical quantity too.
        let f1 = r1.contact_force[0];
        let f2 = r2.contact_force[0];
        let fs = f1.iter().map(|z| z.norm()).fold(0.0, f64::max);
        for j in 0..6 {
            assert!((f1[j] * shift - f2[j]).norm() <= 1e-7 * fs);
        }
    }
}

#[test]
fn very_stiff_soil_pins_the_contact() {
    // Rigid-soil limit: scaling the soil's shear modulus by 1e6 drives the motion of the
    // contact base to ~1e-6 of the free-floating heave (the spring takes the wave load).
    let b = barge();
    let mut rock = Soil::preset(SoilKind::HardRock);
    rock.shear_modulus_pa *= 1e6;
    let contacts = grounded_contacts(&b, rock, 2.0e6);
    let cond = grounded(&b, &contacts, b.hull.x_ap + 0.8 * b.length);
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let free = solve_motions(&floating(&b, cond.reference_x_m), 0.8, 0.0, &mut ws).unwrap();
    let r = solve_motions(&cond, 0.8, 0.0, &mut ws).unwrap();
    let p = contacts[0].patch.position;
    let at = r.motion_at(&cond, p.x, p.y, p.z);
    let free_heave = free.motion[2].norm();
    assert!(free_heave > 0.1);
    for j in 0..3 {
        assert!(at[j].norm() < 1e-4 * free_heave, "mode {j}: {}", at[j]);
    }
}

#[test]
fn vanishing_soil_is_free_floating() {
    // No-soil limit: a contact with no static load on a soil 1e-12 as stiff and as dense
    // (same wave speed, impedance ∝ G) is the floating barge (same code path, spring → 0).
    // 1e-6 relative: surge has no restoring, so it feels the residual spring most (at 1e-9
    // of clay the surge differs by 3e-6, which this test would catch).
    let b = barge();
    let mut mud = Soil::preset(SoilKind::Clay);
    mud.shear_modulus_pa *= 1e-12;
    mud.density_kg_m3 *= 1e-12;
    let contacts = grounded_contacts(&b, mud, 0.0);
    let x = b.hull.x_ap + 0.5 * b.length;
    let mut scratch = workspace();
    let mut ws = scratch.view();
    for (w, mu_deg) in [(0.5, 180.0), (1.0, 60.0)] {
        let mu = f64::to_radians(mu_deg);
        let free = solve_motions(&floating(&b, x), w, mu, &mut ws).unwrap();
        let soft = solve_motions(&grounded(&b, &contacts, x), w, mu, &mut ws).unwrap();
        let scale = free.motion.iter().map(|z| z.norm()).fold(0.0, f64::max);
        for j in 0..6 {
            assert!((free.motion[j] - soft.motion[j]).norm() <= 1e-6 * scale);
        }
    }
}

#[test]
fn radiation_damping_is_positive_semidefinite() {
    // Radiated power ½ω² vᵀBv ≥ 0 for every velocity vector v (energy balance). Checked on
    // 200 deterministic pseudo-random v; tolerance 1e-9 of the trace scale for round-off.
    let b = barge();
    let cond = floating(&b, b.hull.x_ap + 0.3 * b.length);
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for w in [0.3, 0.8, 1.5, 2.5] {
        let h = hydrodynamics(&cond, w, 0.0, &mut ws).unwrap();
        let d = &h.damping;
        let scale: f64 = (0..6).map(|i| d[i][i].abs()).sum();
        for _ in 0..200 {
            let v: [f64; 6] = core::array::from_fn(|_| next());
            let q: f64 = (0..6)
                .flat_map(|i| (0..6).map(move |j| (i, j)))
                .map(|(i, j)| v[i] * d[i][j] * v[j])
                .sum();
            assert!(q >= -1e-9 * scale, "ω {w}: vᵀBv = {q}");
        }
        // Reciprocity: the strip integrals are symmetric by construction; check A too.
        for i in 0..6 {
            for j in 0..6 {
                assert_eq!(h.added_mass[i][j], h.added_mass[j][i]);
            }
        }
    }
}

#[test]
fn bad_input_names_the_field() {
    let b = barge();
    let mut cond = floating(&b, 0.0);
    let mut scratch = workspace();
    let mut ws = scratch.view();
    cond.body.mass_kg = -1.0;
    match solve_motions(&cond, 1.0, 0.0, &mut ws) {
        Err(Error::Invalid { field, value, .. }) => {
            assert_eq!(field, Field::Mass);
            assert_eq!(value, -1.0);
        }
        other => panic!("{other:?}"),
    }
    let cond = floating(&b, 0.0);
    match solve_motions(&cond, 1.0, f64::NAN, &mut ws) {
        Err(Error::Invalid { field, .. }) => assert_eq!(field, Field::Heading),
        other => panic!("{other:?}"),
    }
    match solve_motions(&cond, 0.0, 0.0, &mut ws) {
        Err(Error::Invalid { field, .. }) => assert_eq!(field, Field::Frequency),
        other => panic!("{other:?}"),
    }
}

#[test]
fn grounded_heave_falls_with_embedment_and_soil_stiffness() {
    // The paper's trends (Figures 9–11): the heave RAO at R above the contact falls as the
    // embedment grows and as the soil stiffens (clay → sand → soft rock → hard rock).
    // Stern seas, the barge grounded forward (contact at 0.8 L, 2 MN static reaction), at
    // two frequencies in the wave range. Strict monotonicity, no tuned tolerance.
    let b = barge();
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let heave = |kind: SoilKind, e_ft: f64, w: f64, ws: &mut Workspace| {
        let mut contacts = grounded_contacts(&b, Soil::preset(kind), 2.0e6);
        contacts[0].patch.embedment_m = ft_to_m(e_ft);
        let cond = grounded(&b, &contacts, contacts[0].patch.position.x);
        solve_motions(&cond, w, 0.0, ws).unwrap().motion[2].norm()
    };
    for w in [0.5, 1.0] {
        let by_embedment: Vec<f64> = [0.0, 1.0, 3.0, 6.0]
            .iter()
            .map(|&e| heave(SoilKind::Clay, e, w, &mut ws))
            .collect();
        assert!(
            by_embedment.windows(2).all(|p| p[1] < p[0]),
            "ω {w}: {by_embedment:?}"
        );
        let by_soil: Vec<f64> = [
            SoilKind::Clay,
            SoilKind::Sand,
            SoilKind::SoftRock,
            SoilKind::HardRock,
        ]
        .iter()
        .map(|&k| heave(k, 1.0, w, &mut ws))
        .collect();
        assert!(
            by_soil.windows(2).all(|p| p[1] < p[0]),
            "ω {w}: {by_soil:?}"
        );
        // And far below the free-floating heave: the contact carries the wave load.
        assert!(by_soil[0] < 0.1);
    }
}

#[test]
fn sweep_equals_one_call_per_frequency_and_heading() {
    // Reuse must not change the numbers: with a fixed multipole count the
    // sweep prepares each section exactly as a single call does, so the results agree to
    // round-off of the summation order (1e-12 relative).
    let b = barge();
    let mut cond = floating(&b, b.hull.x_ap + 0.4 * b.length);
    cond.multipoles = 30;
    let omegas = [0.3, 0.75, 1.4, 2.6];
    let headings = [0.0, 0.7, 1.9, 3.1];
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let mut out = vec![ssmlp_core::dynamics::Hydrodynamics::ZERO; 16];
    ssmlp_core::dynamics::hydrodynamics_sweep(&cond, &omegas, &headings, &mut ws, &mut out)
        .unwrap();
    for (iw, &w) in omegas.iter().enumerate() {
        for (ih, &mu) in headings.iter().enumerate() {
            let one = hydrodynamics(&cond, w, mu, &mut ws).unwrap();
            let s = &out[iw * headings.len() + ih];
            for i in 0..6 {
                for j in 0..6 {
                    let (a, b) = (one.added_mass[i][j], s.added_mass[i][j]);
                    assert!((a - b).abs() <= 1e-12 * one.added_mass[i][i].abs().max(a.abs()));
                    let (a, b) = (one.damping[i][j], s.damping[i][j]);
                    assert!((a - b).abs() <= 1e-12 * one.damping[i][i].abs().max(a.abs()));
                }
                let (a, b) = (one.exciting[i], s.exciting[i]);
                assert!((a - b).norm() <= 1e-12 * a.norm().max(1.0));
            }
        }
    }
    // A wrong-sized output is refused, naming the count.
    let mut short = vec![ssmlp_core::dynamics::Hydrodynamics::ZERO; 15];
    let e =
        ssmlp_core::dynamics::hydrodynamics_sweep(&cond, &omegas, &headings, &mut ws, &mut short);
    assert!(matches!(
        e,
        Err(Error::Invalid {
            field: Field::Count,
            ..
        })
    ));
}

#[test]
fn hydrodynamics_are_reused_across_soils() {
    // The same hydrodynamics serve every soil and embedment: solve_with on them equals the
    // full solve for each (identical arithmetic).
    let b = barge();
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let base = grounded_contacts(&b, Soil::preset(SoilKind::Clay), 2.0e6);
    let x = base[0].patch.position.x;
    let (w, mu) = (0.9, 0.5);
    let h = hydrodynamics(&grounded(&b, &base, x), w, mu, &mut ws).unwrap();
    for kind in [SoilKind::Clay, SoilKind::Sand, SoilKind::HardRock] {
        for e_ft in [0.0, 3.0] {
            let mut c = grounded_contacts(&b, Soil::preset(kind), 2.0e6);
            c[0].patch.embedment_m = ft_to_m(e_ft);
            let cond = grounded(&b, &c, x);
            let full = solve_motions(&cond, w, mu, &mut ws).unwrap();
            let reused = ssmlp_core::dynamics::solve_with(&cond, w, &h).unwrap();
            assert_eq!(full.motion, reused.motion);
        }
    }
}

#[test]
fn viscous_roll_damping_lowers_the_roll_peak_and_nothing_else() {
    // hydrodynamics.md §4.1: a fraction of critical on roll. The undamped barge's roll peak (only
    // wave radiation damps it) must come down, heave (uncoupled from roll on a symmetric
    // hull) must not move at all, and ζ = 0 is the default path exactly.
    let b = barge();
    let mid = b.hull.x_ap + 0.5 * b.length;
    let mut cond = floating(&b, mid);
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let beam = 90f64.to_radians();
    let omegas: Vec<f64> = (0..40).map(|i| 0.3 + 0.03 * i as f64).collect();
    let peak = |cond: &Condition, ws: &mut Workspace| {
        omegas
            .iter()
            .map(|&w| {
                let r = solve_motions(cond, w, beam, ws).unwrap();
                (r.motion[3].norm(), r.motion[2])
            })
            .fold(
                (0.0, C64::new(0.0, 0.0)),
                |a, b| if b.0 > a.0 { b } else { a },
            )
    };
    let (undamped, _) = peak(&cond, &mut ws);
    cond.roll_damping_fraction = 0.1;
    let (damped, _) = peak(&cond, &mut ws);
    assert!(damped < 0.9 * undamped, "{damped} vs {undamped}");
    let w = 0.9;
    let a = solve_motions(&cond, w, beam, &mut ws).unwrap();
    cond.roll_damping_fraction = 0.0;
    let c = solve_motions(&cond, w, beam, &mut ws).unwrap();
    assert!((a.motion[2] - c.motion[2]).norm() < 1e-12 * c.motion[2].norm());
    cond.roll_damping_fraction = 1.5;
    assert!(matches!(
        solve_motions(&cond, w, beam, &mut ws),
        Err(Error::Invalid {
            field: Field::RollDamping,
            ..
        })
    ));
}

#[test]
fn one_factored_system_serves_every_heading() {
    // solve_headings factors the frequency's system once for all its headings: the results
    // must be solve_with's per heading, bit for bit; hydrodynamics whose matrices differ
    // from the first's are solved on their own; a wrong-sized output is refused.
    let b = barge();
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let c = grounded_contacts(&b, Soil::preset(SoilKind::Sand), 2.0e6);
    let cond = grounded(&b, &c, c[0].patch.position.x);
    let (omegas, headings) = ([0.4, 1.1], [0.0, 0.6, 1.5, 3.0]);
    let mut hy = vec![ssmlp_core::dynamics::Hydrodynamics::ZERO; 8];
    ssmlp_core::dynamics::hydrodynamics_sweep(&cond, &omegas, &headings, &mut ws, &mut hy).unwrap();
    // The last heading of the second frequency gets other matrices (as if from another grid).
    hy[7].added_mass[2][2] *= 1.5;
    let mut out = vec![ssmlp_core::dynamics::solve_with(&cond, 0.4, &hy[0]).unwrap(); 8];
    for (iw, &w) in omegas.iter().enumerate() {
        let (hs, os) = (&hy[iw * 4..iw * 4 + 4], &mut out[iw * 4..iw * 4 + 4]);
        ssmlp_core::dynamics::solve_headings(&cond, w, hs, os).unwrap();
        for (h, o) in hs.iter().zip(os.iter()) {
            let one = ssmlp_core::dynamics::solve_with(&cond, w, h).unwrap();
            assert_eq!(one.motion, o.motion);
            assert_eq!(one.contact_force, o.contact_force);
            assert_eq!(one.rcond.to_bits(), o.rcond.to_bits());
        }
    }
    assert_ne!(out[7].motion, out[6].motion);
    let e = ssmlp_core::dynamics::solve_headings(&cond, 0.4, &hy[..4], &mut out[..3]);
    assert!(matches!(
        e,
        Err(Error::Invalid {
            field: Field::Count,
            ..
        })
    ));
}

#[test]
fn a_contact_off_the_hull_is_refused() {
    // 1 km forward, to port of the hull, below the keel, wider than the hull, embedded
    // deeper than the hull is deep: each names the patch field it breaks.
    let b = barge();
    let base = grounded_contacts(&b, Soil::preset(SoilKind::Clay), 2.0e6);
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let depth = b.hull.depth;
    type Spoil = fn(&mut Contact, f64, f64);
    let cases: [(&str, Spoil, Field); 5] = [
        (
            "1 km forward",
            |c, _, _| c.patch.position.x = 1000.0,
            Field::PatchPosition,
        ),
        (
            "to port",
            |c, b, _| c.patch.position.y = b,
            Field::PatchPosition,
        ),
        (
            "below the keel",
            |c, _, _| c.patch.position.z = -1.0,
            Field::PatchPosition,
        ),
        (
            "500 m wide",
            |c, _, _| c.patch.breadth_m = 500.0,
            Field::PatchBreadth,
        ),
        (
            "100 m embedment",
            |c, _, d| c.patch.embedment_m = 25.0 * d,
            Field::PatchEmbedment,
        ),
    ];
    for (what, spoil, field) in cases {
        let mut contacts = base;
        spoil(&mut contacts[0], b.breadth, depth);
        contacts[0].static_reaction_x_m = contacts[0].patch.position.x;
        let c = grounded(&b, &contacts, 0.0);
        match solve_motions(&c, 0.8, 0.0, &mut ws) {
            Err(Error::Invalid { field: f, .. }) => assert_eq!(f, field, "{what}"),
            other => panic!("{what}: {other:?}"),
        }
    }
}

/// Close-fit sections in the wave stage (docs/finite-depth.md §5): water 20 half-beams deep
/// is deep water for the whole ship's added mass, damping and exciting force to 1 % once the
/// depth is more than half a wavelength (the sway–roll coupling relative to √(A22 A44)); and
/// the paper's Lewis forms are refused in finite depth, naming the method.
#[test]
fn close_fit_strips_in_deep_finite_depth_are_deep_water() {
    use ssmlp_core::dynamics::SectionMethod;
    let b = barge();
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let deep = Condition {
        sections: SectionMethod::CloseFit,
        ..floating(&b, b.hull.x_ap + 0.5 * b.length)
    };
    let far = Condition {
        env: Environment {
            water_depth_m: 20.0 * 0.5 * b.breadth,
            ..b.env
        },
        ..deep
    };
    for (w, mu) in [(1.2, 90f64.to_radians()), (1.6, 135f64.to_radians())] {
        let hd = hydrodynamics(&deep, w, mu, &mut ws).unwrap();
        let hf = hydrodynamics(&far, w, mu, &mut ws).unwrap();
        for (j, k) in [(1, 1), (2, 2), (3, 3), (4, 4), (1, 3)] {
            for (a, d) in [
                (hf.added_mass[j][k], hd.added_mass[j][k]),
                (hf.damping[j][k], hd.damping[j][k]),
            ] {
                let diag = |i: usize| hd.added_mass[i][i].abs().max(hd.damping[i][i].abs());
                let scale = (diag(j) * diag(k)).sqrt();
                let err = (a - d).abs() / scale;
                eprintln!("ω {w} ({j},{k}): {err:.4}");
                assert!(err <= 0.01, "ω {w} ({j},{k}): {a} vs {d}");
            }
        }
        for j in [1, 2, 3] {
            let (f, d) = (hf.exciting[j], hd.exciting[j]);
            assert!(
                (f - d).norm() <= 0.01 * d.norm().max(1.0),
                "ω {w} F{j}: {f} vs {d}"
            );
        }
    }
    let lewis_shallow = Condition {
        sections: SectionMethod::Lewis,
        ..far
    };
    match hydrodynamics(&lewis_shallow, 1.0, 0.0, &mut ws) {
        Err(Error::Invalid {
            field: Field::SectionMethod,
            ..
        }) => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn extra_damping_at_one_frequency_is_the_fraction_of_critical() {
    // hydrodynamics.md §4.1: ζ of critical is B_v44 = 2ζ √((M44 + A44(ω)) C44) on the roll
    // diagonal; the same number handed in as extra damping is the same equation, so the
    // motions agree to round-off (1e-12 of the largest), and so do the loads at R.
    let b = barge();
    let mid = b.hull.x_ap + 0.5 * b.length;
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let mut by_zeta = floating(&b, mid);
    by_zeta.roll_damping_fraction = 0.1;
    // At the undamped roll peak, where the damping matters.
    let mu = 60f64.to_radians();
    let roll = |w: f64, ws: &mut Workspace| {
        let h = hydrodynamics(&floating(&b, mid), w, mu, ws).unwrap();
        solve_with(&floating(&b, mid), w, &h).unwrap().motion[3].norm()
    };
    let w = (0..40)
        .map(|i| 0.3 + 0.03 * i as f64)
        .max_by(|&a, &c| roll(a, &mut ws).total_cmp(&roll(c, &mut ws)))
        .unwrap();
    let h = hydrodynamics(&by_zeta, w, mu, &mut ws).unwrap();
    let (m, c) = (mass_matrix(&by_zeta), restoring(&by_zeta).unwrap());
    let b44 = 2.0 * 0.1 * ((m[3][3] + h.added_mass[3][3]) * c[3][3]).sqrt();
    let mut by_matrix = floating(&b, mid);
    by_matrix.extra.damping[3][3] = b44;
    let x1 = solve_with(&by_zeta, w, &h).unwrap().motion;
    let x2 = solve_with(&by_matrix, w, &h).unwrap().motion;
    let undamped = solve_with(&floating(&b, mid), w, &h).unwrap().motion;
    let peak = x1.iter().map(|z| z.norm()).fold(0.0, f64::max);
    for k in 0..6 {
        assert!(
            (x1[k] - x2[k]).norm() <= 1e-12 * peak,
            "mode {}: {} vs {}",
            k + 1,
            x1[k],
            x2[k]
        );
    }
    assert!(
        x1[3].norm() < 0.9 * undamped[3].norm(),
        "the damping is not inert"
    );
    let (f1, f2) = (
        extra_load(&by_zeta, w, &h, &x1).unwrap(),
        extra_load(&by_matrix, w, &h, &x2).unwrap(),
    );
    assert!((f1[3] - f2[3]).norm() <= 1e-12 * f1[3].norm() && f1[3].norm() > 0.0);
}

#[test]
fn a_heave_spring_at_r_shares_the_long_wave_heave_with_the_water() {
    // ω → 0 (hydrodynamics.md §4.1): the equation becomes [C + C_e] x = F with F3 → C33 per
    // unit amplitude; with R amidships on the box C35 = 0, so a spring k at R leaves the heave
    // C33/(C33 + k). At ω = 0.02 rad/s the inertia is (ω/ω_n)² ≈ 1e-3 of the stiffness: 1 %.
    let b = barge();
    let mid = b.hull.x_ap + 0.5 * b.length;
    let mut scratch = workspace();
    let mut ws = scratch.view();
    let mut cond = floating(&b, mid);
    let c33 = restoring(&cond).unwrap()[2][2];
    for ratio in [0.5, 1.0, 3.0] {
        cond.extra.stiffness[2][2] = ratio * c33;
        let heave = solve_motions(&cond, 0.02, std::f64::consts::PI, &mut ws)
            .unwrap()
            .motion[2];
        let expected = 1.0 / (1.0 + ratio);
        assert!(
            (heave.norm() / expected - 1.0).abs() < 0.01,
            "k = {ratio} C33: heave {} vs {expected}",
            heave.norm()
        );
    }
    // A non-finite entry is refused, naming the matrix and the entry.
    cond.extra.stiffness[4][1] = f64::NAN;
    assert!(matches!(
        solve_motions(&cond, 0.5, 0.0, &mut ws),
        Err(Error::Invalid {
            field: Field::ExtraStiffness,
            index: 25,
            ..
        })
    ));
}

#[test]
fn surge_added_mass_grows_in_shallow_water_from_soding_s() {
    // hydrodynamics.md §3.1 on the barge: deep water is Söding's A11 exactly; finite depth
    // adds the bottom's images, more as the water shoals; the assembled A11 is that value.
    use ssmlp_core::dynamics::{hydrodynamics, surge_added_mass, SectionMethod};
    use ssmlp_core::surge::soding_added_mass;
    let b = barge();
    let mid = b.hull.x_ap + 0.5 * b.length;
    let volume = b.length * b.breadth * b.draft;
    let mut cond = floating(&b, mid);
    let soding = soding_added_mass(b.env.water_density_kg_m3, volume, b.length).unwrap();
    let deep = surge_added_mass(&cond, volume).unwrap();
    assert_eq!(deep, soding);
    cond.sections = SectionMethod::CloseFit;
    let mut last = deep;
    for ratio in [10.0, 3.0, 1.5, 1.2] {
        cond.env.water_depth_m = ratio * b.draft;
        let a11 = surge_added_mass(&cond, volume).unwrap();
        eprintln!(
            "h/T {ratio}: A11 {a11:.4e} kg, {:.3} of Söding's",
            a11 / soding
        );
        assert!(a11 > last, "h/T {ratio}: {a11} after {last}");
        last = a11;
    }
    let mut scratch = workspace();
    let h = hydrodynamics(&cond, 0.6, 0.0, &mut scratch.view()).unwrap();
    assert_eq!(h.added_mass[0][0], last);
}

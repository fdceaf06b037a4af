//! The analysis the firmware runs, shared word for word with the host run it is compared
//! with (`examples/fw_workload.rs`): the paper barge's clay soil impedance, its midsection's
//! added mass and damping, its grounded equilibrium and still-water moments, and the grounded
//! barge in waves at a few RAO frequencies (motions, ground reaction, midships bending
//! moment); then the same grounded barge in the time domain for a short irregular record.
//! Every number is printed with `{:e}` (the shortest representation that reads back to the
//! same f64), so equal text means equal bits.

use core::fmt::Write;
use ssmlp_core::conventions::Vec3;
use ssmlp_core::dynamics::{hydrodynamics_sweep, solve_with, Condition, Contact, Hydrodynamics};
use ssmlp_core::dynamics::{LewisWorkspace, RigidBody, Seabed, SectionMethod, Workspace};
use ssmlp_core::environment::Environment;
use ssmlp_core::hull::Hull;
use ssmlp_core::linalg::cmath::abs;
use ssmlp_core::loading::Loading;
use ssmlp_core::section::close_fit::CloseFitWorkspace;
use ssmlp_core::section::{section_coefficients, SectionShape};
use ssmlp_core::soil::{impedance, ContactPatch, Soil, SoilKind};
use ssmlp_core::spectra::Spectrum;
use ssmlp_core::statics::{equilibrium, still_water_loads, Grounding, Observation, Scenario};
use ssmlp_core::time_domain::memory::{KernelGrid, DEFAULT_KERNEL_TOP, DEFAULT_POLES};
use ssmlp_core::time_domain::model::{BuildWorkspace, Model, Setup};
use ssmlp_core::time_domain::sea::Sea;
use ssmlp_core::time_domain::simulation::{ContactLaw, Simulation};
use ssmlp_core::units::ft_to_m;

/// Run everything, writing one line per result; Err on any failure. `lewis`: the wave
/// stage's scratch for Lewis sections (about 450 kB: static on the target, boxed on the
/// host; the close-fit solver's 2.2 MB do not fit the board, so its sections are Lewis).
pub fn run(out: &mut impl Write, lewis: &mut LewisWorkspace) -> Result<(), ssmlp_core::Error> {
    let ws = &mut Workspace::lewis(lewis);
    let env = Environment::default();
    let patch = ContactPatch {
        length_m: ft_to_m(10.0),
        breadth_m: ft_to_m(59.06),
        embedment_m: ft_to_m(1.0),
        position: Vec3::new(ft_to_m(83.5), 0.0, -ft_to_m(6.58)),
    };
    let k = impedance(&Soil::preset(SoilKind::Clay), &patch, 1.0)?.about_reference;
    let _ = writeln!(
        out,
        "soil k33 {:e} {:e} k55 {:e} k35 {:e}",
        k[2][2].re, k[2][2].im, k[4][4].re, k[2][4].re
    );
    let (b, t) = (ft_to_m(59.06), ft_to_m(8.98));
    let mid = SectionShape {
        beam_m: b,
        draft_m: t,
        area_m2: b * t,
    };
    for omega in [0.5, 1.0, 1.5] {
        let c = section_coefficients(&env, &mid, omega, 0)?;
        let _ = writeln!(
            out,
            "section {omega:e} a33 {:e} b33 {:e} a22 {:e} b22 {:e} a44 {:e}",
            c.a33, c.b33, c.a22, c.b22, c.a44
        );
    }
    let hull = Hull::box_barge(ft_to_m(177.15), ft_to_m(59.06), ft_to_m(13.153), 41)?;
    let loading =
        Loading::displacement_at(&hull, &env, t, t, true, ft_to_m(6.58), [6.3, 13.5, 13.5])?;
    let g = Grounding {
        scenario: Scenario::Shelf {
            x_start: ft_to_m(78.575),
            x_end: ft_to_m(88.575),
        },
        observation: Observation::Drafts {
            aft: ft_to_m(10.60),
            fwd: ft_to_m(5.70),
        },
        contact_breadth: 0.0,
    };
    let eq = equilibrium(&hull, &loading, &env, &g)?;
    let _ = writeln!(
        out,
        "equilibrium reaction {:e} centre {:e}",
        eq.reaction, eq.reaction_x
    );
    let sl = still_water_loads(&hull, &loading, &env, &eq)?;
    let _ = writeln!(
        out,
        "loads midships {:e} max {:e} closure {:e}",
        sl.moment[20],
        sl.max_moment(),
        sl.closure_moment
    );
    // The grounded barge in waves: clay, 1 ft embedment, R above the centre of reaction;
    // following (0) and beam (π/2) seas at three frequencies.
    let mut eq1 = eq;
    eq1.patch_embedment = ft_to_m(1.0);
    let (contacts, n) = Contact::from_equilibrium(&eq1, Soil::preset(SoilKind::Clay));
    let cond = Condition {
        env,
        hull: &hull,
        draft_aft_m: eq.hydro.draft_aft,
        draft_fwd_m: eq.hydro.draft_fwd,
        body: RigidBody::from_loading(&hull, &loading)?,
        contacts: contacts.get(..n).unwrap_or(&[]),
        reference_x_m: eq.reaction_x,
        reference_height_m: 0.0,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: SectionMethod::Lewis,
        seabed: Seabed::NONE,
    };
    let omegas = [0.5, 1.0, 1.5];
    let headings = [0.0, core::f64::consts::FRAC_PI_2];
    let mut hydro = [Hydrodynamics::ZERO; 6];
    hydrodynamics_sweep(&cond, &omegas, &headings, ws, &mut hydro)?;
    for (i, h) in hydro.iter().enumerate() {
        let omega = omegas[i / 2];
        let r = solve_with(&cond, omega, h)?;
        let m = r.motion;
        let _ = writeln!(
            out,
            "rao {omega:e} {:e} heave {:e} {:e} pitch {:e} roll {:e} ground {:e}",
            headings[i % 2],
            m[2].re,
            m[2].im,
            abs(m[4]),
            abs(m[3]),
            abs(r.contact_force[0][2])
        );
        let l = ssmlp_core::wave_loads::sectional_loads(
            &cond,
            &loading,
            omega,
            headings[i % 2],
            h,
            &r,
            t,
            ws,
        )?;
        let _ = writeln!(
            out,
            "wave loads {omega:e} midships {:e} closure {:e}",
            abs(l.vertical_moment[20]),
            l.worst_closure()
        );
    }
    Ok(())
}

/// The caller's memory of the time domain: the close-fit solver's scratch (the infinite
/// frequency of each station's traced Lewis form), the model's building scratch and the
/// model. All zero before the first use (each type's all-zero bytes are a valid empty value).
pub struct TimeDomainParts<'a> {
    /// The Lewis sections' scratch (shared with [`run`]).
    pub lewis: &'a mut LewisWorkspace,
    /// The close-fit solver's scratch.
    pub close_fit: &'a mut CloseFitWorkspace,
    /// The building scratch.
    pub scratch: &'a mut BuildWorkspace,
    /// The model.
    pub model: &'a mut Model,
}

/// A short simulation of the grounded barge (as in [`run`]) in the paper's Hs 5 ft sea from
/// the beam, with the contact free to lift off and without: the model's fit and step, then
/// every 250th step's state and each run's statistics. Sized for an emulated soft-float
/// core, where preparing one Lewis section takes about half a second: 7 stations, 8
/// components (seed 1) and the memory fitted on 64 frequencies (its fit is then as good as
/// on the default 160).
pub fn simulate(out: &mut impl Write, parts: TimeDomainParts) -> Result<(), ssmlp_core::Error> {
    let env = Environment::default();
    let hull = Hull::box_barge(ft_to_m(177.15), ft_to_m(59.06), ft_to_m(13.153), 7)?;
    let t = ft_to_m(8.98);
    let loading =
        Loading::displacement_at(&hull, &env, t, t, true, ft_to_m(6.58), [6.3, 13.5, 13.5])?;
    let g = Grounding {
        scenario: Scenario::Shelf {
            x_start: ft_to_m(78.575),
            x_end: ft_to_m(88.575),
        },
        observation: Observation::Drafts {
            aft: ft_to_m(10.60),
            fwd: ft_to_m(5.70),
        },
        contact_breadth: 0.0,
    };
    let mut eq = equilibrium(&hull, &loading, &env, &g)?;
    eq.patch_embedment = ft_to_m(1.0);
    let (contacts, n) = Contact::from_equilibrium(&eq, Soil::preset(SoilKind::Clay));
    let cond = Condition {
        env,
        hull: &hull,
        draft_aft_m: eq.hydro.draft_aft,
        draft_fwd_m: eq.hydro.draft_fwd,
        body: RigidBody::from_loading(&hull, &loading)?,
        contacts: contacts.get(..n).unwrap_or(&[]),
        reference_x_m: eq.reaction_x,
        reference_height_m: 0.0,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: SectionMethod::Lewis,
        seabed: Seabed::NONE,
    };
    let spectrum = Spectrum::OneParameter { hs_m: ft_to_m(5.0) };
    let sea = Sea::new(&spectrum, env.gravity_m_s2, 8, 1)?;
    let setup = Setup {
        cond: &cond,
        loading: &loading,
        heading_rad: core::f64::consts::FRAC_PI_2,
        sea: &sea,
        cuts: &[3],
        axis_z_m: t,
        grid: KernelGrid::new(DEFAULT_KERNEL_TOP.max(1.5 * sea.band.1), 64)?,
        poles: DEFAULT_POLES,
        friction: 0.0,
        omega_design: 0.0,
    };
    let m = parts.model;
    m.build(
        &setup,
        &mut Workspace::new(parts.lewis, parts.close_fit),
        parts.scratch,
    )?;
    let h = m.default_step_s();
    let _ = writeln!(
        out,
        "time domain fit {:e} {:e} step {:e} period {:e}",
        m.fit.added_mass_error, m.fit.damping_error, h, m.shortest_period_s
    );
    for lift_off in [true, false] {
        let mut sim = Simulation::new(m, h, 5.0, ContactLaw { lift_off })?;
        for _ in 0..8 {
            for _ in 0..250 {
                sim.step(m)?;
            }
            let s = sim.sample(m);
            let _ = writeln!(
                out,
                "sim {lift_off} t {:e} heave {:e} roll {:e} ground {:e} open {} moment {:e}",
                s.time_s,
                s.motion[2],
                s.motion[3],
                s.contact_force_n[0],
                s.open_springs[0],
                s.cut_loads[0][1]
            );
        }
        let st = &sim.stats;
        let ev = &st.events[0];
        let _ = writeln!(
            out,
            "stats {lift_off} heave {:e} ground {:e} lift-offs {} impacts {} peak {:e}",
            st.motion[2].std_dev(),
            st.contact_force[0].std_dev(),
            ev.lift_offs,
            ev.impacts,
            ev.peak_force_n
        );
    }
    Ok(())
}

//! The time domain through the C ABI (docs/time-domain.md): the paper barge aground on its
//! bow shelf (clay, 1 ft embedment, Lewis sections) built and simulated by the C entry
//! points gives bit for bit what the core gives for the same condition; simulations of one
//! model are independent of each other; every spoiled argument is refused naming it.

mod common;

use common::{abi_barge, abi_env, heap_zeroed};
use ssmlp::adversarial::Input;
use ssmlp_core::dynamics::{Condition, Contact, RigidBody, Seabed, SectionMethod};
use ssmlp_core::environment::Environment;
use ssmlp_core::hull::Hull;
use ssmlp_core::loading::Loading;
use ssmlp_core::soil::{Soil, SoilKind};
use ssmlp_core::statics::{equilibrium, Grounding, Observation, Scenario};
use ssmlp_core::time_domain::memory::{KernelGrid, DEFAULT_POLES};
use ssmlp_core::time_domain::model::{Model, Setup};
use ssmlp_core::time_domain::sea::Sea;
use ssmlp_core::time_domain::simulation::{ContactLaw, Simulation};
use ssmlp_ffi::*;
use std::mem::size_of;
use std::ptr::{null, null_mut};

const FT: f64 = 0.3048;
const ABI: u32 = SSMLP_ABI_VERSION_MAJOR;
/// The cuts followed: midships and the quarter points of the 41 stations.
const CUTS: [u32; 3] = [10, 20, 30];
/// The simulated sea: the paper's one-parameter spectrum at Hs 5 ft, 64 components.
const HS_FT: f64 = 5.0;
const COMPONENTS: u32 = 64;
const SEED: u64 = 7;
const HEADING_DEG: f64 = 90.0;

/// What the C side holds: hull, loading, condition and the scratch of both stages.
struct Abi {
    hull: Box<SsmlpHull>,
    loading: Box<SsmlpLoading>,
    cond: SsmlpCondition,
    wave: Box<SsmlpWaveWorkspace>,
    build: Box<SsmlpSimBuildWorkspace>,
}

fn shelf() -> (f64, f64) {
    (78.575 * FT, 88.575 * FT)
}

fn abi() -> Abi {
    let (hull, loading) = abi_barge(41);
    let e = abi_env();
    let (x1, x2) = shelf();
    let g = SsmlpGrounding {
        scenario: SSMLP_GROUNDING_SHELF,
        observation: SSMLP_OBSERVED_DRAFTS,
        x1_m: x1,
        x2_m: x2,
        draft_aft_m: 10.60 * FT,
        draft_fwd_m: 5.70 * FT,
        ..Default::default()
    };
    // SAFETY: every pointer is a live local or box of its type; all-zero bytes are valid for
    // these plain structs.
    unsafe {
        let mut q: SsmlpEquilibrium = std::mem::zeroed();
        let st = ssmlp_ground_equilibrium(&*hull, &*loading, &e, &g, &mut q, null_mut());
        assert_eq!(st, SsmlpStatus::Ok);
        q.patch_embedment_m = FT;
        let mut soil: SsmlpSoil = std::mem::zeroed();
        ssmlp_soil_preset(SSMLP_SOIL_CLAY, &mut soil, null_mut());
        let mut cond: SsmlpCondition = std::mem::zeroed();
        let st = ssmlp_condition_grounded(&*hull, &*loading, &e, &q, &soil, &mut cond, null_mut());
        assert_eq!(st, SsmlpStatus::Ok);
        cond.sections = SSMLP_SECTIONS_LEWIS;
        let mut wave: Box<SsmlpWaveWorkspace> = heap_zeroed();
        let size = size_of::<SsmlpWaveWorkspace>();
        assert_eq!(
            ssmlp_wave_workspace_init(ABI, size, &mut *wave, null_mut()),
            SsmlpStatus::Ok
        );
        let mut build: Box<SsmlpSimBuildWorkspace> = heap_zeroed();
        let size = size_of::<SsmlpSimBuildWorkspace>();
        assert_eq!(
            ssmlp_sim_build_workspace_init(ABI, size, &mut *build, null_mut()),
            SsmlpStatus::Ok
        );
        Abi {
            hull,
            loading,
            cond,
            wave,
            build,
        }
    }
}

fn sea() -> SsmlpSimSea {
    SsmlpSimSea {
        kind: SSMLP_SIM_SEA_IRREGULAR,
        n_components: COMPONENTS,
        seed: SEED,
        spectrum: SsmlpSpectrum {
            kind: SSMLP_SPECTRUM_ONE_PARAMETER,
            reserved: 0,
            hs_m: HS_FT * FT,
            period_s: 0.0,
            gamma: 0.0,
            wind_speed_m_s: 0.0,
        },
        amplitude_m: 0.0,
        omega_rad_s: 0.0,
    }
}

fn setup() -> SsmlpSimSetup {
    let mut cuts = [0; SSMLP_MAX_CUTS];
    cuts[..CUTS.len()].copy_from_slice(&CUTS);
    SsmlpSimSetup {
        heading_rad: HEADING_DEG.to_radians(),
        axis_z_m: 0.0,
        friction: 0.0,
        omega_design_rad_s: 0.0,
        kernel_top_rad_s: 0.0,
        n_kernel: 0,
        n_poles: 0,
        n_cuts: CUTS.len() as u32,
        reserved: 0,
        cuts,
    }
}

/// Build through the C ABI; the status and diagnostics.
fn build(
    a: &mut Abi,
    sea: &SsmlpSimSea,
    setup: &SsmlpSimSetup,
    model: &mut SsmlpSimModel,
) -> (SsmlpStatus, SsmlpDiagnostics) {
    let mut d = SsmlpDiagnostics::default();
    // SAFETY: live boxes and locals of their types, none overlapping.
    let st = unsafe {
        ssmlp_sim_model_build(
            ABI,
            size_of::<SsmlpSimModel>(),
            &*a.hull,
            &*a.loading,
            &a.cond,
            sea,
            setup,
            &mut *a.wave,
            &mut *a.build,
            model,
            &mut d,
        )
    };
    (st, d)
}

fn built(a: &mut Abi) -> Box<SsmlpSimModel> {
    // SAFETY: all-zero bytes are a valid (unbuilt) model.
    let mut m: Box<SsmlpSimModel> = unsafe { heap_zeroed() };
    let (st, d) = build(a, &sea(), &setup(), &mut m);
    assert_eq!(st, SsmlpStatus::Ok, "{d:?}");
    m
}

fn init(m: &SsmlpSimModel, lift_off: u32) -> Box<SsmlpSimulation> {
    // SAFETY: all-zero bytes are a valid (uninitialised) simulation; live boxes.
    unsafe {
        let mut s: Box<SsmlpSimulation> = heap_zeroed();
        let st = ssmlp_simulation_init(
            ABI,
            size_of::<SsmlpSimulation>(),
            m,
            0.0,
            30.0,
            lift_off,
            &mut *s,
            null_mut(),
        );
        assert_eq!(st, SsmlpStatus::Ok);
        s
    }
}

fn step(m: &SsmlpSimModel, s: &mut SsmlpSimulation, n: usize) -> SsmlpSimSample {
    let mut out = SsmlpSimSample::default();
    // SAFETY: live boxes and locals.
    let st = unsafe { ssmlp_simulation_step(m, s, n, &mut out, null_mut()) };
    assert_eq!(st, SsmlpStatus::Ok);
    out
}

fn results(m: &SsmlpSimModel, s: &mut SsmlpSimulation) -> SsmlpSimResults {
    let mut out = SsmlpSimResults::default();
    // SAFETY: live boxes and locals.
    let st = unsafe { ssmlp_simulation_results(m, s, &mut out, null_mut()) };
    assert_eq!(st, SsmlpStatus::Ok);
    out
}

/// The same condition, sea and setup straight from the core.
fn core_model() -> Box<Model> {
    let env = Environment::default();
    let hull = Hull::box_barge(177.15 * FT, 59.06 * FT, 13.153 * FT, 41).unwrap();
    let t = 8.98 * FT;
    let loading =
        Loading::displacement_at(&hull, &env, t, t, true, 6.58 * FT, [6.3, 13.5, 13.5]).unwrap();
    let (x_start, x_end) = shelf();
    let g = Grounding {
        scenario: Scenario::Shelf { x_start, x_end },
        observation: Observation::Drafts {
            aft: 10.60 * FT,
            fwd: 5.70 * FT,
        },
        contact_breadth: 0.0,
    };
    let mut eq = equilibrium(&hull, &loading, &env, &g).unwrap();
    eq.patch_embedment = FT;
    let (contacts, n) = Contact::from_equilibrium(&eq, Soil::preset(SoilKind::Clay));
    let cond = Condition {
        env,
        hull: &hull,
        draft_aft_m: eq.hydro.draft_aft,
        draft_fwd_m: eq.hydro.draft_fwd,
        body: RigidBody::from_loading(&hull, &loading).unwrap(),
        contacts: &contacts[..n],
        reference_x_m: eq.reaction_x,
        reference_height_m: 0.0,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: SectionMethod::Lewis,
        seabed: Seabed::NONE,
    };
    let spectrum = ssmlp_core::spectra::Spectrum::OneParameter { hs_m: HS_FT * FT };
    let sea = Sea::new(&spectrum, env.gravity_m_s2, COMPONENTS as usize, SEED).unwrap();
    let cuts: Vec<usize> = CUTS.iter().map(|&c| c as usize).collect();
    let setup = Setup {
        cond: &cond,
        loading: &loading,
        heading_rad: HEADING_DEG.to_radians(),
        sea: &sea,
        cuts: &cuts,
        axis_z_m: 0.0,
        grid: KernelGrid::for_sea(&sea).unwrap(),
        poles: DEFAULT_POLES,
        friction: 0.0,
        omega_design: 0.0,
    };
    let mut m = ssmlp::pipeline::time_domain_model();
    let mut scratch = ssmlp::pipeline::time_domain_scratch();
    let mut ws = ssmlp::pipeline::WaveScratch::new();
    m.build(&setup, &mut ws.view(), &mut scratch).unwrap();
    m
}

fn bits(s: &SsmlpSimSample) -> Vec<u64> {
    let mut v = vec![s.time_s.to_bits(), s.elevation_m.to_bits()];
    v.extend(s.motion.iter().map(|x| x.to_bits()));
    v.extend(s.contact_force_n.iter().map(|x| x.to_bits()));
    v.extend(s.contact_horizontal_n.iter().map(|x| x.to_bits()));
    v.extend(s.open_springs.iter().map(|&x| u64::from(x)));
    v.extend(s.cut_loads.iter().flatten().map(|x| x.to_bits()));
    v
}

#[test]
fn the_c_abi_simulates_what_the_core_simulates() {
    let mut a = abi();
    let m = built(&mut a);
    let core = core_model();
    let mut info = SsmlpSimModelInfo::default();
    // SAFETY: live box and local.
    let st = unsafe { ssmlp_sim_model_info(&*m, 3600.0, &mut info, null_mut()) };
    assert_eq!(st, SsmlpStatus::Ok);
    assert_eq!(info.fit.added_mass_error, core.fit.added_mass_error);
    assert_eq!(info.fit.damping_error, core.fit.damping_error);
    assert_eq!(info.default_step_s, core.default_step_s());
    assert_eq!(info.n_contacts as usize, core.n_contacts);
    assert_eq!(info.n_cuts as usize, CUTS.len());
    assert_eq!(
        info.static_reaction_n[0],
        core.contacts[0].static_reaction_n
    );
    assert_eq!(
        info.lift_off[0].patch_expected,
        core.lift_off_prediction(0, 3600.0).patch_expected
    );
    // The core's own linear standard deviation, summed here independently.
    let heave: f64 = (0..core.sea.n)
        .map(|n| core.linear_motion[n][2].norm_sqr() / 2.0)
        .sum::<f64>()
        .sqrt();
    assert!((info.linear_motion_rms[2] / heave - 1.0).abs() < 1e-12);
    // Step both with lift-off allowed over 60 s after a 30 s ramp: the same bits at every
    // 500th step.
    let mut s = init(&m, 1);
    let h = core.default_step_s();
    let mut c = Simulation::new(&core, h, 30.0, ContactLaw { lift_off: true }).unwrap();
    let n = (90.0 / h) as usize;
    for k in 0..n / 500 {
        let got = step(&m, &mut s, 500);
        for _ in 0..500 {
            c.step(&core).unwrap();
        }
        let want: SsmlpSimSample = (&c.sample(&core)).into();
        assert_eq!(bits(&got), bits(&want), "block {k}");
    }
    let r = results(&m, &mut s);
    assert_eq!(r.steps, c.steps());
    assert_eq!(r.motion[2].std_dev, c.stats.motion[2].std_dev());
    assert_eq!(r.events[0].lift_offs, c.stats.events[0].lift_offs);
    assert!(
        r.events[0].lift_offs > 0,
        "beam seas of Hs 5 ft lift her: {r:?}"
    );
    eprintln!(
        "ABI = core over {} steps; lift-offs {}, impacts {}, peak {:.4e} N",
        r.steps, r.events[0].lift_offs, r.events[0].impacts, r.events[0].peak_force_n
    );
}

#[test]
fn simulations_of_one_model_are_independent() {
    // Two simulations of one model stepped in turn give what each gives alone: nothing of a
    // run lives outside its own state.
    let mut a = abi();
    let m = built(&mut a);
    let (mut s1, mut s2) = (init(&m, 1), init(&m, 0));
    let mut alone = init(&m, 1);
    for _ in 0..20 {
        step(&m, &mut s1, 250);
        step(&m, &mut s2, 250);
    }
    let b = step(&m, &mut alone, 5000);
    let x = step(&m, &mut s1, 0);
    assert_eq!(bits(&x), bits(&b));
    let (r1, r2) = (results(&m, &mut s1), results(&m, &mut alone));
    assert_eq!(r1, r2);
    // The linear contact never opens.
    assert_eq!(results(&m, &mut s2).events[0].lift_offs, 0);
}

/// The status and the argument position of a refusal.
fn refused(st: SsmlpStatus, d: &SsmlpDiagnostics) -> (SsmlpStatus, u32) {
    (st, d.arg_index)
}

#[test]
fn spoiled_arguments_are_refused_naming_them() {
    use SsmlpStatus as S;
    let mut a = abi();
    // SAFETY: all-zero bytes are a valid unbuilt model.
    let mut m: Box<SsmlpSimModel> = unsafe { heap_zeroed() };
    let mut check = |sea: SsmlpSimSea, setup: SsmlpSimSetup, want: (S, u32), what: &str| {
        let (st, d) = build(&mut a, &sea, &setup, &mut m);
        assert_eq!(refused(st, &d), want, "{what}: {d:?}");
        assert_eq!(m.tag, 0, "{what}: a failed build leaves the model unbuilt");
    };
    let mut s = sea();
    s.kind = 9;
    check(s, setup(), (S::InvalidSpectrumKind, 6), "sea kind");
    let mut s = sea();
    s.spectrum.kind = SSMLP_SPECTRUM_TABULATED;
    check(s, setup(), (S::Unsupported, 6), "tabulated spectrum");
    let mut s = sea();
    s.n_components = 0;
    check(s, setup(), (S::InvalidCount, 6), "no components");
    s.n_components = SSMLP_MAX_SEA_COMPONENTS as u32 + 1;
    check(s, setup(), (S::InvalidCount, 6), "too many components");
    let mut s = sea();
    s.spectrum.hs_m = f64::NAN;
    check(s, setup(), (S::InvalidWaveHeight, 6), "Hs NaN");
    let mut s = sea();
    s.kind = SSMLP_SIM_SEA_REGULAR;
    s.omega_rad_s = -1.0;
    s.amplitude_m = 1.0;
    check(s, setup(), (S::InvalidFrequency, 6), "regular omega");
    let mut u = setup();
    u.cuts[1] = 41;
    check(
        sea(),
        u,
        (S::InvalidStationPosition, 7),
        "cut beyond the hull",
    );
    let mut u = setup();
    u.n_cuts = SSMLP_MAX_CUTS as u32 + 1;
    check(sea(), u, (S::InvalidCount, 7), "too many cuts");
    let mut u = setup();
    u.n_poles = 1;
    check(sea(), u, (S::InvalidCount, 7), "one pole");
    let mut u = setup();
    u.n_kernel = 500;
    check(sea(), u, (S::InvalidCount, 7), "kernel grid");
    let mut u = setup();
    u.heading_rad = f64::INFINITY;
    check(sea(), u, (S::InvalidHeading, 7), "heading");
    let mut u = setup();
    u.friction = -0.1;
    check(sea(), u, (S::InvalidFriction, 7), "friction");
    let mut u = setup();
    u.kernel_top_rad_s = f64::NAN;
    check(sea(), u, (S::InvalidFrequency, 7), "kernel top");
    let good = a.cond;
    a.cond.n_contacts = 3;
    let (st, d) = build(&mut a, &sea(), &setup(), &mut m);
    assert_eq!(refused(st, &d), (S::InvalidCount, 5), "{d:?}");
    a.cond = good;
    a.cond.contacts[0].static_reaction_n = f64::NAN;
    let (st, d) = build(&mut a, &sea(), &setup(), &mut m);
    assert_eq!(refused(st, &d), (S::InvalidGroundReaction, 5), "{d:?}");
    a.cond = good;
    // An uninitialised building scratch and a NULL one.
    let tag = a.build.tag;
    a.build.tag = 0;
    let (st, d) = build(&mut a, &sea(), &setup(), &mut m);
    assert_eq!(refused(st, &d), (S::InvalidArgument, 9), "{d:?}");
    a.build.tag = tag;
    let mut d = SsmlpDiagnostics::default();
    // SAFETY: NULLs and live boxes.
    let st = unsafe {
        ssmlp_sim_model_build(
            ABI,
            size_of::<SsmlpSimModel>(),
            &*a.hull,
            &*a.loading,
            &a.cond,
            &sea(),
            null(),
            &mut *a.wave,
            &mut *a.build,
            &mut *m,
            &mut d,
        )
    };
    assert_eq!(refused(st, &d), (S::NullArgument, 7));
    // A wrong size is a version mismatch naming the size.
    // SAFETY: as above.
    let st = unsafe {
        ssmlp_sim_model_build(
            ABI,
            size_of::<SsmlpSimModel>() - 8,
            &*a.hull,
            &*a.loading,
            &a.cond,
            &sea(),
            &setup(),
            &mut *a.wave,
            &mut *a.build,
            &mut *m,
            &mut d,
        )
    };
    assert_eq!(refused(st, &d), (S::VersionMismatch, 2));
    // A misaligned model.
    // SAFETY: the misaligned pointer is refused before any use.
    let st = unsafe {
        ssmlp_sim_model_build(
            ABI,
            size_of::<SsmlpSimModel>(),
            &*a.hull,
            &*a.loading,
            &a.cond,
            &sea(),
            &setup(),
            &mut *a.wave,
            &mut *a.build,
            (&mut *m as *mut SsmlpSimModel).cast::<u8>().add(4).cast(),
            &mut d,
        )
    };
    assert_eq!(refused(st, &d), (S::MisalignedArgument, 10));
    // An unbuilt model cannot be simulated or described.
    // SAFETY: all-zero bytes are a valid simulation state; live boxes.
    let mut s: Box<SsmlpSimulation> = unsafe { heap_zeroed() };
    let size = size_of::<SsmlpSimulation>();
    // SAFETY: live boxes.
    let st = unsafe { ssmlp_simulation_init(ABI, size, &*m, 0.0, 0.0, 1, &mut *s, &mut d) };
    assert_eq!(refused(st, &d), (S::InvalidArgument, 3));
    let mut info = SsmlpSimModelInfo::default();
    // SAFETY: live boxes.
    let st = unsafe { ssmlp_sim_model_info(&*m, 1.0, &mut info, &mut d) };
    assert_eq!(refused(st, &d), (S::InvalidArgument, 1));
    // A built one: bad step, ramp, law; a simulation of another model; an uninitialised
    // simulation.
    let (st, d) = build(&mut a, &sea(), &setup(), &mut m);
    assert_eq!(st, S::Ok, "{d:?}");
    let mut d = SsmlpDiagnostics::default();
    for (step_s, ramp_s, law, want) in [
        (f64::NAN, 0.0, 1, (S::InvalidDuration, 4)),
        (-0.01, 0.0, 1, (S::InvalidDuration, 4)),
        (0.0, -1.0, 1, (S::InvalidDuration, 5)),
        (0.0, f64::INFINITY, 1, (S::InvalidDuration, 5)),
        (0.0, 0.0, 2, (S::InvalidArgument, 6)),
    ] {
        // SAFETY: live boxes.
        let st =
            unsafe { ssmlp_simulation_init(ABI, size, &*m, step_s, ramp_s, law, &mut *s, &mut d) };
        assert_eq!(refused(st, &d), want, "{step_s} {ramp_s} {law}");
    }
    // SAFETY: live boxes.
    let st = unsafe { ssmlp_sim_model_info(&*m, 0.0, &mut info, &mut d) };
    assert_eq!(refused(st, &d), (S::InvalidDuration, 2));
    let mut sample = SsmlpSimSample::default();
    // SAFETY: live boxes; `s` is not initialised.
    let st = unsafe { ssmlp_simulation_step(&*m, &mut *s, 1, &mut sample, &mut d) };
    assert_eq!(refused(st, &d), (S::InvalidArgument, 2));
    let mut s = init(&m, 1);
    let mut other_setup = setup();
    other_setup.heading_rad = 0.0;
    // SAFETY: all-zero bytes are a valid unbuilt model.
    let mut other: Box<SsmlpSimModel> = unsafe { heap_zeroed() };
    let (st, _) = build(&mut a, &sea(), &other_setup, &mut other);
    assert_eq!(st, S::Ok);
    // SAFETY: live boxes.
    let st = unsafe { ssmlp_simulation_step(&*other, &mut *s, 1, &mut sample, &mut d) };
    assert_eq!(
        refused(st, &d),
        (S::InvalidArgument, 2),
        "a simulation runs only on its own model"
    );
    let mut r = SsmlpSimResults::default();
    // SAFETY: live boxes.
    let st = unsafe { ssmlp_simulation_results(&*other, &mut *s, &mut r, &mut d) };
    assert_eq!(refused(st, &d), (S::InvalidArgument, 2));
    // Results before the ramp ends: every figure finite (no samples yet: zeros).
    let r = results(&m, &mut s);
    assert_eq!(r.motion[2].n, 0);
    assert_eq!(r.motion[2].max, 0.0);
    assert_eq!(r.events[0].least_force_n, 0.0);
}

fn sample_finite(s: &SsmlpSimSample) -> bool {
    let mut v = vec![s.time_s, s.elevation_m];
    v.extend(s.motion);
    v.extend(s.contact_force_n);
    v.extend(s.contact_horizontal_n);
    v.extend(s.cut_loads.iter().flatten());
    v.iter().all(|x| x.is_finite())
}

fn results_finite(r: &SsmlpSimResults) -> bool {
    let ch = |c: &SsmlpChannelStatistics| [c.mean, c.std_dev, c.max, c.min];
    let mut v = vec![r.time_s, r.step_s];
    v.extend(ch(&r.elevation));
    r.motion.iter().for_each(|c| v.extend(ch(c)));
    r.contact_force.iter().for_each(|c| v.extend(ch(c)));
    r.cut_loads.iter().flatten().for_each(|c| v.extend(ch(c)));
    for e in &r.events {
        v.extend([
            e.open_time_s,
            e.longest_open_s,
            e.clear_time_s,
            e.peak_impact_force_n,
            e.peak_impact_impulse_n_s,
            e.peak_force_n,
            e.least_force_n,
        ]);
    }
    v.iter().all(|x| x.is_finite())
}

#[test]
fn random_and_nasty_simulations_never_succeed_with_nonsense() {
    // Seeded random seas, setups, steps and ramps with nasty values among them, on the
    // barge with Lewis sections: every call either refuses (a negative status) or succeeds
    // with finite figures; a refused build leaves the model unbuilt, and an unbuilt model is
    // refused by every later call.
    let mut a = abi();
    let mut rng = Input::seeded(0x51u64 << 40 | 7);
    // SAFETY: all-zero bytes are a valid unbuilt model and simulation.
    let (mut m, mut s): (Box<SsmlpSimModel>, Box<SsmlpSimulation>) =
        unsafe { (heap_zeroed(), heap_zeroed()) };
    let (mut built_models, mut runs) = (0, 0);
    for round in 0..24 {
        let mut sea = sea();
        if rng.u64() % 3 == 0 {
            sea.kind = SSMLP_SIM_SEA_REGULAR;
            sea.amplitude_m = rng.value_or_nasty(0.01, 2.0, 4);
            sea.omega_rad_s = rng.value_or_nasty(0.2, 3.0, 4);
        } else {
            sea.n_components = 1 + (rng.u64() % 24) as u32;
            sea.seed = rng.u64();
            sea.spectrum.hs_m = rng.value_or_nasty(0.1, 4.0, 4);
        }
        let mut u = setup();
        u.heading_rad = rng.value_or_nasty(0.0, 6.3, 4);
        u.friction = rng.value_or_nasty(0.0, 0.8, 4);
        u.omega_design_rad_s = rng.value_or_nasty(0.0, 2.0, 4);
        u.n_kernel = [8, 12, 16, 24][(rng.u64() % 4) as usize];
        u.n_poles = (rng.u64() % 17) as u32;
        u.axis_z_m = rng.value_or_nasty(0.0, 5.0, 4);
        let (st, d) = build(&mut a, &sea, &u, &mut m);
        let code = st as i32;
        assert!(code <= 0, "round {round}: build {st:?} {d:?}");
        if code < 0 {
            assert_eq!(m.tag, 0, "round {round}: refused but built");
            let mut info = SsmlpSimModelInfo::default();
            // SAFETY: live boxes.
            let st = unsafe { ssmlp_sim_model_info(&*m, 600.0, &mut info, null_mut()) };
            assert_eq!(st, SsmlpStatus::InvalidArgument);
            continue;
        }
        built_models += 1;
        let mut info = SsmlpSimModelInfo::default();
        // SAFETY: live boxes.
        let st = unsafe { ssmlp_sim_model_info(&*m, 600.0, &mut info, null_mut()) };
        if st == SsmlpStatus::Ok {
            assert!(info.default_step_s > 0.0 && info.default_step_s.is_finite());
            assert!(info.linear_motion_rms.iter().all(|v| v.is_finite()));
        } else {
            assert!((st as i32) < 0, "round {round}: info {st:?}");
        }
        let step_s = if rng.u64() % 2 == 0 {
            0.0
        } else {
            rng.value_or_nasty(0.001, 0.05, 4)
        };
        let ramp_s = rng.value_or_nasty(0.0, 5.0, 4);
        let law = (rng.u64() % 2) as u32;
        // SAFETY: live boxes.
        let st = unsafe {
            ssmlp_simulation_init(
                ABI,
                size_of::<SsmlpSimulation>(),
                &*m,
                step_s,
                ramp_s,
                law,
                &mut *s,
                null_mut(),
            )
        };
        if st != SsmlpStatus::Ok {
            assert!((st as i32) < 0, "round {round}: init {st:?}");
            continue;
        }
        for _ in 0..4 {
            let mut sample = SsmlpSimSample::default();
            let n = (rng.u64() % 400) as usize;
            // SAFETY: live boxes.
            let st = unsafe { ssmlp_simulation_step(&*m, &mut *s, n, &mut sample, null_mut()) };
            if st != SsmlpStatus::Ok {
                assert!((st as i32) < 0, "round {round}: step {st:?}");
                assert_eq!(s.tag, 0, "a spoilt state is no longer initialised");
                break;
            }
            assert!(sample_finite(&sample), "round {round}: {sample:?}");
            let mut r = SsmlpSimResults::default();
            // SAFETY: live boxes.
            let st = unsafe { ssmlp_simulation_results(&*m, &mut *s, &mut r, null_mut()) };
            assert_eq!(st, SsmlpStatus::Ok);
            assert!(results_finite(&r), "round {round}: {r:?}");
            runs += 1;
        }
    }
    eprintln!("{built_models} of 24 models built, {runs} runs");
    assert!(built_models >= 4 && runs >= 8, "{built_models} {runs}");
}

//! The grounded ship in the time domain through the C ABI (docs/time-domain.md): one
//! condition in one sea becomes a model (`ssmlp_sim_model_build`), a model becomes any
//! number of simulations (`ssmlp_simulation_init`), each advanced step by step
//! (`ssmlp_simulation_step`, which can hand back the state as a sample) and summed up at any
//! time (`ssmlp_simulation_results`).
//!
//! Everything is caller-owned: the building scratch `SsmlpSimBuildWorkspace`
//! (`SSMLP_SIM_BUILD_WORDS` words, needed only while a model is built), the model
//! `SsmlpSimModel` (`SSMLP_SIM_MODEL_WORDS`) and the simulation state `SsmlpSimulation`
//! (`SSMLP_SIMULATION_WORDS`). C structs here are field-by-field twins
//! of the core's, converted with `From` (the opaque ones hold the core's types in place).

use crate::ptr;
use crate::spectra::{spectrum, SsmlpSpectrum, SSMLP_SPECTRUM_TABULATED};
use crate::statics::{core_hull, SsmlpHull, SsmlpLoading};
use crate::status::SsmlpStatus;
use crate::types::SsmlpDiagnostics;
use crate::waves::{
    condition, condition_field, workspace, SsmlpCondition, SsmlpWaveWorkspace, PLACEHOLDER,
    SSMLP_MAX_CONTACTS,
};
use ssmlp_core::dynamics::{self, MAX_CONTACTS};
use ssmlp_core::loading::Loading;
use ssmlp_core::time_domain::memory::{KernelGrid, DEFAULT_KERNEL_TOP, DEFAULT_POLES};
use ssmlp_core::time_domain::memory::{DEFAULT_KERNEL_FREQUENCIES, MAX_POLES};
use ssmlp_core::time_domain::model::{BuildWorkspace, FitReport, LiftOffPrediction, Model};
use ssmlp_core::time_domain::model::{Setup, MAX_CUTS};
use ssmlp_core::time_domain::sea::{Sea, MAX_COMPONENTS};
use ssmlp_core::time_domain::simulation::{
    ContactEvents, ContactLaw, RecordStatistics, Running, Sample, Simulation,
};
use ssmlp_core::{Error, Field};

/// Most stations whose vertical shear and bending moment a simulation follows.
pub const SSMLP_MAX_CUTS: usize = 8;
const _: () = assert!(SSMLP_MAX_CUTS == MAX_CUTS);
/// Most components of a simulated sea.
pub const SSMLP_MAX_SEA_COMPONENTS: usize = 256;
const _: () = assert!(SSMLP_MAX_SEA_COMPONENTS == MAX_COMPONENTS);
/// Most poles of the memory model.
pub const SSMLP_MAX_POLES: usize = 16;
const _: () = assert!(SSMLP_MAX_POLES == MAX_POLES);

/// A sea of `n_components` random components of a spectrum (docs/time-domain.md §4).
pub const SSMLP_SIM_SEA_IRREGULAR: u32 = 0;
/// One regular wave, crest at R at t = 0.
pub const SSMLP_SIM_SEA_REGULAR: u32 = 1;

/// Size of the model in 64-bit words (`sizeof(SsmlpSimModel)` adds its 16-byte header).
/// Exactly the model of a 64-bit target; 32-bit targets use a little less of it.
pub const SSMLP_SIM_MODEL_WORDS: usize = 35080;
/// Size of the building scratch in 64-bit words (`sizeof(SsmlpSimBuildWorkspace)` adds its
/// 8-byte tag).
pub const SSMLP_SIM_BUILD_WORDS: usize = 385861;
/// Size of the simulation state in 64-bit words (`sizeof(SsmlpSimulation)` adds its
/// 16-byte header).
pub const SSMLP_SIMULATION_WORDS: usize = 2949;

const _: () = {
    use core::mem::{align_of, size_of};
    assert!(SSMLP_SIM_MODEL_WORDS * 8 >= size_of::<Model>());
    assert!(SSMLP_SIM_BUILD_WORDS * 8 >= size_of::<BuildScratch>());
    assert!(SSMLP_SIMULATION_WORDS * 8 >= size_of::<Simulation>());
    assert!(align_of::<Model>() <= 8);
    assert!(align_of::<BuildScratch>() <= 8);
    assert!(align_of::<Simulation>() <= 8);
};
#[cfg(target_pointer_width = "64")]
const _: () = {
    use core::mem::size_of;
    assert!(SSMLP_SIM_MODEL_WORDS * 8 == size_of::<Model>());
    assert!(SSMLP_SIM_BUILD_WORDS * 8 == size_of::<BuildScratch>());
    assert!(SSMLP_SIMULATION_WORDS * 8 == size_of::<Simulation>());
};

/// What an `SsmlpSimBuildWorkspace` holds: the core's building scratch and the sea being
/// built (kept off the stack).
pub(crate) struct BuildScratch {
    core: BuildWorkspace,
    sea: Sea,
}

/// Tag of an initialised building scratch ("SSMLPSB1").
const BUILD_TAG: u64 = 0x5353_4d4c_5053_4231;
/// Tag of a built model ("SSMLPSM1").
const MODEL_TAG: u64 = 0x5353_4d4c_5053_4d31;
/// Tag of an initialised simulation ("SSMLPSS1").
const SIMULATION_TAG: u64 = 0x5353_4d4c_5053_5331;

// SAFETY: `body` is `opaque`, 8-aligned, at least the size of a `BuildScratch` whose
// alignment is ≤ 8 (asserted above), after the tag. Its parts are plain numbers, `bool`s and
// fieldless enums whose first variant is 0, in arrays and structs: all-zero bytes are a valid
// value.
unsafe impl crate::workspace::Tagged for SsmlpSimBuildWorkspace {
    type Inner = BuildScratch;
    const TAG: u64 = BUILD_TAG;
    unsafe fn tag(ws: *mut Self) -> *mut u64 {
        // SAFETY: a place of `*ws`, not read.
        unsafe { core::ptr::addr_of_mut!((*ws).tag) }
    }
    unsafe fn body(ws: *mut Self) -> *mut BuildScratch {
        // SAFETY: a place of `*ws`, not read.
        unsafe { core::ptr::addr_of_mut!((*ws).opaque).cast() }
    }
}

/// Caller-owned scratch of `ssmlp_sim_model_build` (`SSMLP_SIM_BUILD_WORDS` words). Initialise once with
/// `ssmlp_sim_build_workspace_init`; one per thread; never shared between concurrent calls.
#[repr(C)]
pub struct SsmlpSimBuildWorkspace {
    /// Set by `ssmlp_sim_build_workspace_init`.
    pub tag: u64,
    /// Opaque.
    pub opaque: [u64; SSMLP_SIM_BUILD_WORDS],
}

/// A time-domain model of one condition in one sea (`SSMLP_SIM_MODEL_WORDS` words), written by
/// `ssmlp_sim_model_build`; read-only afterwards, so any number of simulations (on any
/// number of threads) may share it.
#[repr(C)]
pub struct SsmlpSimModel {
    /// Set by a successful `ssmlp_sim_model_build`.
    pub tag: u64,
    /// The model's fingerprint: a simulation remembers it and refuses another model.
    pub stamp: u64,
    /// Opaque.
    pub opaque: [u64; SSMLP_SIM_MODEL_WORDS],
}

/// The state of one simulation (`SSMLP_SIMULATION_WORDS` words), written by `ssmlp_simulation_init`.
#[repr(C)]
pub struct SsmlpSimulation {
    /// Set by `ssmlp_simulation_init`.
    pub tag: u64,
    /// The fingerprint of the model it runs.
    pub model_stamp: u64,
    /// Opaque.
    pub opaque: [u64; SSMLP_SIMULATION_WORDS],
}

/// The sea of a simulation.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpSimSea {
    /// `SSMLP_SIM_SEA_IRREGULAR` or `SSMLP_SIM_SEA_REGULAR`.
    pub kind: u32,
    /// Irregular: components (1 … `SSMLP_MAX_SEA_COMPONENTS`), one per equal bin of the
    /// spectrum's band at a random frequency within it.
    pub n_components: u32,
    /// Irregular: the seed of the components' frequencies and phases (same seed, same
    /// record, on every platform).
    pub seed: u64,
    /// Irregular: the spectrum (not `SSMLP_SPECTRUM_TABULATED`).
    pub spectrum: SsmlpSpectrum,
    /// Regular: the wave amplitude, m.
    pub amplitude_m: f64,
    /// Regular: the wave frequency, rad/s.
    pub omega_rad_s: f64,
}

/// How the model of a condition is built (0 selects the default where stated).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpSimSetup {
    /// Wave heading, rad (π: head seas).
    pub heading_rad: f64,
    /// Height above the baseline of the axis the cuts' moments are taken about, m.
    pub axis_z_m: f64,
    /// Coulomb friction coefficient of the contact bases (0: no sliding).
    pub friction: f64,
    /// The frequency the contact dashpots are taken at, rad/s (0: the sea's mean).
    pub omega_design_rad_s: f64,
    /// Top of the kernel grid the damping is computed on, rad/s (0: the default, 4 rad/s or
    /// 1.5 times the sea's top frequency, whichever is higher).
    pub kernel_top_rad_s: f64,
    /// Frequencies of the kernel grid (0: the default, the capacity 160; else 8 … 160).
    pub n_kernel: u32,
    /// Poles of the memory model (0: the default, `SSMLP_MAX_POLES`; else 2 …).
    pub n_poles: u32,
    /// Cuts used.
    pub n_cuts: u32,
    /// Padding, 0.
    pub reserved: u32,
    /// The stations (indices into the hull) whose vertical shear and bending moment are
    /// followed.
    pub cuts: [u32; SSMLP_MAX_CUTS],
}

/// How well the memory reproduces the frequency domain (docs/time-domain.md §3).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpSimFit {
    /// Worst RMS error of the fitted damping on the grid over its peak (modes 2–6).
    pub kernel_error: f64,
    /// Ogilvie's rebuild of A(ω) from K(t) against the computed A(ω) over the band: worst
    /// |ΔA_ij| over √(max|A_ii| max|A_jj|), modes 2–6.
    pub added_mass_error: f64,
    /// The same for B(ω).
    pub damping_error: f64,
    /// Mode pair (0-based) of the worst added-mass error.
    pub worst_added_mass: [u32; 2],
    /// Mode pair (0-based) of the worst damping error.
    pub worst_damping: [u32; 2],
    /// B(ω_N)/max B on each diagonal: the damping left at the grid's top.
    pub tail: [f64; 6],
    /// K_ii(0) of the fitted model.
    pub kernel_at_zero: [f64; 6],
    /// Dashpot added on each diagonal to keep the model passive, N·s/m or N·m·s.
    pub passivity_dashpot: [f64; 6],
    /// Surge: B11 at the design frequency as a dashpot, N·s/m.
    pub surge_dashpot: f64,
}

impl From<&FitReport> for SsmlpSimFit {
    fn from(f: &FitReport) -> Self {
        let pair = |(i, j): (usize, usize)| [i as u32, j as u32];
        SsmlpSimFit {
            kernel_error: f.kernel_error,
            added_mass_error: f.added_mass_error,
            damping_error: f.damping_error,
            worst_added_mass: pair(f.worst_added_mass),
            worst_damping: pair(f.worst_damping),
            tail: f.tail,
            kernel_at_zero: f.kernel_at_zero,
            passivity_dashpot: f.passivity_dashpot,
            surge_dashpot: f.surge_dashpot,
        }
    }
}

/// The linear prediction of lift-off of one contact over a duration.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpLiftOffPrediction {
    /// The spring (0-based) whose dynamic force is largest against its preload.
    pub spring: u32,
    /// Padding, 0.
    pub reserved: u32,
    /// Its RMS dynamic force over its preload.
    pub rms_over_preload: f64,
    /// Rice's expected number of openings of that spring over the duration.
    pub expected_lift_offs: f64,
    /// The patch's dynamic vertical force, RMS over the static reaction.
    pub patch_rms_over_reaction: f64,
    /// Rice's expected number of times the patch's dynamic force falls below −R.
    pub patch_expected: f64,
}

impl From<LiftOffPrediction> for SsmlpLiftOffPrediction {
    fn from(p: LiftOffPrediction) -> Self {
        SsmlpLiftOffPrediction {
            spring: p.spring as u32,
            reserved: 0,
            rms_over_preload: p.rms_over_preload,
            expected_lift_offs: p.expected_lift_offs,
            patch_rms_over_reaction: p.patch_rms_over_reaction,
            patch_expected: p.patch_expected,
        }
    }
}

/// What a model is: its fit, its step, its contacts and cuts, and the linear prediction of
/// its sea (what the simulation must reproduce where the contact stays closed).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpSimModelInfo {
    /// The memory's fit.
    pub fit: SsmlpSimFit,
    /// The shortest natural period of the restrained modes, s.
    pub shortest_period_s: f64,
    /// The default step, s: 1/20 of that period and at most 1/40 of the shortest wave
    /// period.
    pub default_step_s: f64,
    /// The sea's band, rad/s.
    pub band_rad_s: [f64; 2],
    /// Contacts.
    pub n_contacts: u32,
    /// Cuts.
    pub n_cuts: u32,
    /// Sea components.
    pub n_components: u32,
    /// Poles of the memory.
    pub n_poles: u32,
    /// Each contact's static reaction, N.
    pub static_reaction_n: [f64; SSMLP_MAX_CONTACTS],
    /// Each contact's linear lift-off prediction over the duration asked for.
    pub lift_off: [SsmlpLiftOffPrediction; SSMLP_MAX_CONTACTS],
    /// The linear prediction's standard deviation of the wave elevation at R, m.
    pub linear_elevation_rms_m: f64,
    /// ... of the motions at R (m, rad).
    pub linear_motion_rms: [f64; 6],
    /// ... of each contact's vertical force, N.
    pub linear_contact_rms_n: [f64; SSMLP_MAX_CONTACTS],
    /// ... of each cut's vertical shear (N) and bending moment (N·m).
    pub linear_cut_rms: [[f64; 2]; SSMLP_MAX_CUTS],
    /// Each cut's x (hull datum), m.
    pub cut_x_m: [f64; SSMLP_MAX_CUTS],
}

/// The state of a simulation at one instant.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpSimSample {
    /// Time, s.
    pub time_s: f64,
    /// Wave elevation at R, m.
    pub elevation_m: f64,
    /// Motions at R (m, rad): surge, sway, heave, roll, pitch, yaw.
    pub motion: [f64; 6],
    /// Each contact's total vertical force on the ship (static plus dynamic), N.
    pub contact_force_n: [f64; SSMLP_MAX_CONTACTS],
    /// Each contact's horizontal force on the ship, magnitude, N.
    pub contact_horizontal_n: [f64; SSMLP_MAX_CONTACTS],
    /// Each contact's open springs.
    pub open_springs: [u32; SSMLP_MAX_CONTACTS],
    /// Each cut's dynamic vertical shear (N) and bending moment (N·m).
    pub cut_loads: [[f64; 2]; SSMLP_MAX_CUTS],
}

impl From<&Sample> for SsmlpSimSample {
    fn from(s: &Sample) -> Self {
        SsmlpSimSample {
            time_s: s.time_s,
            elevation_m: s.elevation_m,
            motion: s.motion,
            contact_force_n: s.contact_force_n,
            contact_horizontal_n: s.contact_horizontal_n,
            open_springs: s.open_springs,
            cut_loads: s.cut_loads,
        }
    }
}

/// Statistics of one channel over the record after the ramp (all 0 before any sample).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpChannelStatistics {
    /// Samples (every step after the ramp).
    pub n: u64,
    /// Mean.
    pub mean: f64,
    /// Standard deviation about the mean.
    pub std_dev: f64,
    /// Largest value.
    pub max: f64,
    /// Smallest value.
    pub min: f64,
}

impl From<&Running> for SsmlpChannelStatistics {
    fn from(r: &Running) -> Self {
        if r.n == 0 {
            return SsmlpChannelStatistics::default();
        }
        SsmlpChannelStatistics {
            n: r.n,
            mean: r.mean(),
            std_dev: r.std_dev(),
            max: r.max,
            min: r.min,
        }
    }
}

/// What one contact did over the record after the ramp.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpContactEvents {
    /// Lift-offs: times a closed patch had a spring open.
    pub lift_offs: u32,
    /// Impacts: a spring closing again.
    pub impacts: u32,
    /// Total time with a spring open, s.
    pub open_time_s: f64,
    /// The longest such interval, s.
    pub longest_open_s: f64,
    /// Time with every spring open (the patch clear of the ground), s.
    pub clear_time_s: f64,
    /// The largest force of one spring during an impact, N.
    pub peak_impact_force_n: f64,
    /// The largest impulse above the preload of one spring over an impact, N·s.
    pub peak_impact_impulse_n_s: f64,
    /// The largest total vertical force of the patch, N.
    pub peak_force_n: f64,
    /// The smallest total vertical force of the patch, N (0 before any sample).
    pub least_force_n: f64,
}

impl From<&ContactEvents> for SsmlpContactEvents {
    fn from(e: &ContactEvents) -> Self {
        SsmlpContactEvents {
            lift_offs: e.lift_offs,
            impacts: e.impacts,
            open_time_s: e.open_time_s,
            longest_open_s: e.longest_open_s,
            clear_time_s: e.clear_time_s,
            peak_impact_force_n: e.peak_impact_force_n,
            peak_impact_impulse_n_s: e.peak_impact_impulse_n_s,
            peak_force_n: e.peak_force_n,
            least_force_n: if e.least_force_n.is_finite() {
                e.least_force_n
            } else {
                0.0
            },
        }
    }
}

/// The statistics of a simulation so far (the record after the ramp).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpSimResults {
    /// Time reached, s.
    pub time_s: f64,
    /// The step, s.
    pub step_s: f64,
    /// Steps taken.
    pub steps: u64,
    /// Steps whose Newton iteration did not converge.
    pub unconverged_steps: u64,
    /// The most Newton iterations one step took.
    pub most_iterations: u32,
    /// Contacts.
    pub n_contacts: u32,
    /// Cuts.
    pub n_cuts: u32,
    /// Padding, 0.
    pub reserved: u32,
    /// Wave elevation at R, m.
    pub elevation: SsmlpChannelStatistics,
    /// Motions at R (m, rad).
    pub motion: [SsmlpChannelStatistics; 6],
    /// Each contact's total vertical force, N.
    pub contact_force: [SsmlpChannelStatistics; SSMLP_MAX_CONTACTS],
    /// Each cut's dynamic vertical shear (N) and bending moment (N·m).
    pub cut_loads: [[SsmlpChannelStatistics; 2]; SSMLP_MAX_CUTS],
    /// Each contact's lift-offs and impacts.
    pub events: [SsmlpContactEvents; SSMLP_MAX_CONTACTS],
}

impl From<&RecordStatistics> for SsmlpSimResults {
    fn from(s: &RecordStatistics) -> Self {
        SsmlpSimResults {
            unconverged_steps: s.unconverged_steps,
            most_iterations: s.most_iterations,
            elevation: (&s.elevation).into(),
            motion: s.motion.each_ref().map(Into::into),
            contact_force: s.contact_force.each_ref().map(Into::into),
            cut_loads: s.cut_loads.each_ref().map(|c| c.each_ref().map(Into::into)),
            events: s.events.each_ref().map(Into::into),
            ..SsmlpSimResults::default()
        }
    }
}

/// A short fingerprint of a model (FNV-1a over its matrices, sea, exciting forces, cuts,
/// contacts and counts): enough to tell
/// one built model from another, not a checksum of every byte.
fn stamp(m: &Model) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |w: u64| {
        h ^= w;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    };
    for row in m.mass.iter().chain(&m.stiffness).chain(&m.damping) {
        row.iter().for_each(|v| eat(v.to_bits()));
    }
    m.sea
        .omega
        .iter()
        .chain(&m.sea.phase)
        .for_each(|v| eat(v.to_bits()));
    // The heading shows only in the exciting forces.
    for f in m.excitation.iter().take(m.sea.n) {
        f.iter().for_each(|z| {
            eat(z.re.to_bits());
            eat(z.im.to_bits());
        });
    }
    m.cuts.iter().for_each(|c| eat(c.station as u64));
    m.contacts
        .iter()
        .for_each(|c| eat(c.static_reaction_n.to_bits()));
    eat(m.n_contacts as u64);
    eat(m.n_cuts as u64);
    eat(m.poles.n as u64);
    eat(m.shortest_period_s.to_bits());
    // 0 and the tags are never a stamp (so a zeroed struct never matches).
    h | 1
}

/// Initialise a caller-owned building scratch. `abi_major` = `SSMLP_ABI_VERSION_MAJOR` and
/// `size` = `sizeof(SsmlpSimBuildWorkspace)` as compiled; a mismatch is
/// `SSMLP_STATUS_VERSION_MISMATCH`.
///
/// Pointers: `ws` NULL or valid for writes of `size` bytes, 8-byte aligned.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_sim_build_workspace_init(
    abi_major: u32,
    size: usize,
    ws: *mut SsmlpSimBuildWorkspace,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(abi_major, size, ws, diag);
    // SAFETY: the contract of this function is `init`'s.
    unsafe { crate::workspace::init(abi_major, size, ws, diag, init_at!()) }
}

/// The initialised building scratch behind `ws`.
///
/// Pointers: `ws` NULL or valid for reads and writes of one `SsmlpSimBuildWorkspace`, not
/// aliased.
unsafe fn build_workspace<'a>(
    ws: *mut SsmlpSimBuildWorkspace,
) -> Result<&'a mut BuildScratch, SsmlpStatus> {
    // SAFETY: the contract of this function is `get`'s.
    unsafe { crate::workspace::get(ws) }
}

/// The built model behind `model`.
///
/// Pointers: `model` NULL or valid for reads of one `SsmlpSimModel`, not written
/// concurrently.
unsafe fn built<'a>(model: *const SsmlpSimModel) -> Result<(&'a Model, u64), SsmlpStatus> {
    if model.is_null() {
        return Err(SsmlpStatus::NullArgument);
    }
    // SAFETY: readable per the contract.
    let (tag, st) = unsafe {
        (
            core::ptr::addr_of!((*model).tag).read(),
            core::ptr::addr_of!((*model).stamp).read(),
        )
    };
    if tag != MODEL_TAG {
        return Err(SsmlpStatus::InvalidArgument);
    }
    // SAFETY: tagged only by a successful build, which left a valid `Model` there; size and
    // alignment asserted.
    Ok((
        unsafe { &*core::ptr::addr_of!((*model).opaque).cast::<Model>() },
        st,
    ))
}

/// The core sea of a C one into `out` (its own frame holds the sea while it is made).
#[inline(never)]
fn sea_into(s: &SsmlpSimSea, gravity_m_s2: f64, out: &mut Sea) -> ssmlp_core::Result<()> {
    *out = match s.kind {
        SSMLP_SIM_SEA_IRREGULAR => {
            if s.spectrum.kind == SSMLP_SPECTRUM_TABULATED {
                return Err(Error::Unsupported {
                    field: Field::SpectrumKind,
                    value: f64::from(s.spectrum.kind),
                });
            }
            let sp = spectrum(&s.spectrum, &[], &[])?;
            Sea::new(&sp, gravity_m_s2, s.n_components as usize, s.seed)?
        }
        SSMLP_SIM_SEA_REGULAR => Sea::regular(s.amplitude_m, s.omega_rad_s)?,
        k => return Err(Error::invalid(Field::SpectrumKind, f64::from(k))),
    };
    Ok(())
}

/// The kernel grid and the poles of a setup for `sea`.
fn grid_of(s: &SsmlpSimSetup, sea: &Sea) -> ssmlp_core::Result<(KernelGrid, usize)> {
    let n = match s.n_kernel {
        0 => DEFAULT_KERNEL_FREQUENCIES,
        n => n as usize,
    };
    let grid = if s.kernel_top_rad_s == 0.0 {
        KernelGrid::new(DEFAULT_KERNEL_TOP.max(1.5 * sea.band.1), n)?
    } else {
        KernelGrid::new(s.kernel_top_rad_s, n)?
    };
    let poles = match s.n_poles {
        0 => DEFAULT_POLES,
        p => p as usize,
    };
    if !(2..=MAX_POLES).contains(&poles) {
        return Err(Error::invalid(Field::Count, poles as f64));
    }
    if s.n_cuts as usize > MAX_CUTS {
        return Err(Error::invalid(Field::Count, f64::from(s.n_cuts)));
    }
    Ok((grid, poles))
}

/// Build the time-domain model of condition `cond` of `hull` and `loading` in `sea` as
/// `setup` says (docs/time-domain.md): the infinite-frequency added mass, the memory fitted
/// to the damping on the kernel grid, the contact rows, the sea's exciting forces, the cuts'
/// load operators and the linear prediction. `abi_major` = `SSMLP_ABI_VERSION_MAJOR` and
/// `size` = `sizeof(SsmlpSimModel)`. `wave_ws` is the wave stage's workspace, `build_ws` the
/// building scratch (both initialised). On failure the model is left unbuilt (every later
/// use of it is refused).
///
/// Pointers: `hull`, `loading`, `cond`, `sea`, `setup` NULL or readable; `wave_ws`,
/// `build_ws` NULL or initialised and not used concurrently; `model` NULL or valid for
/// writes of `size` bytes, 8-byte aligned, overlapping no other argument; `diag` NULL or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_sim_model_build(
    abi_major: u32,
    size: usize,
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    cond: *const SsmlpCondition,
    sea: *const SsmlpSimSea,
    setup: *const SsmlpSimSetup,
    wave_ws: *mut SsmlpWaveWorkspace,
    build_ws: *mut SsmlpSimBuildWorkspace,
    model: *mut SsmlpSimModel,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(abi_major, size, hull, loading, cond, sea, setup, wave_ws, build_ws, model, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe {
        ptr::enter(
            diag,
            &[
                arg!(hull),
                arg!(loading),
                arg!(cond),
                arg!(sea),
                arg!(setup),
                arg!(wave_ws),
                arg!(build_ws),
                arg!(model),
                arg!(diag),
            ],
        )
    } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let parts = unsafe {
        (
            hull.as_ref(),
            loading.as_ref(),
            cond.as_ref(),
            ptr::read(sea),
            ptr::read(setup),
        )
    };
    let (Some(h), Some(l), Some(c), Some(s), Some(u)) = parts else {
        return diag.null(null!(hull, loading, cond, sea, setup).unwrap_or(0));
    };
    if let Some(k) = null!(wave_ws, build_ws, model) {
        return diag.null(k);
    }
    let layout = crate::version::check_layout::<SsmlpSimModel>;
    if let Err(st) = layout(diag, abi_major, at::abi_major, size, at::size) {
        return st;
    }
    // SAFETY: `model` is valid for writes of the whole struct (the contract): unbuilt until
    // the end, whatever happens.
    unsafe { core::ptr::addr_of_mut!((*model).tag).write(0) };
    // SAFETY: forwarded contract.
    let ws = match unsafe { workspace(wave_ws) } {
        Ok(w) => w,
        Err(st) => return diag.refuse(st, at::wave_ws, f64::NAN),
    };
    // SAFETY: forwarded contract.
    let scratch = match unsafe { build_workspace(build_ws) } {
        Ok(w) => w,
        Err(st) => return diag.refuse(st, at::build_ws, f64::NAN),
    };
    let hull = core_hull(h);
    if let Err(e) = hull.validate() {
        return diag.fail_at(e, at::hull);
    }
    let loading: Loading = l.into();
    let mut buf = [PLACEHOLDER; MAX_CONTACTS];
    let core_cond = match condition(hull, c, &mut buf).and_then(|k| {
        dynamics::validate(&k)?;
        Ok(k)
    }) {
        Ok(k) => k,
        Err(e) => return diag.fail(e, |f| condition_field(f, at::hull, at::cond)),
    };
    if let Err(e) = loading.validate(hull) {
        return diag.fail_at(e, at::loading);
    }
    let BuildScratch {
        core: scratch,
        sea: core_sea,
    } = scratch;
    if let Err(e) = sea_into(&s, core_cond.env.gravity_m_s2, core_sea) {
        return diag.fail_at(e, at::sea);
    }
    let (grid, poles) = match grid_of(&u, core_sea) {
        Ok(g) => g,
        Err(e) => return diag.fail_at(e, at::setup),
    };
    let mut cuts = [0usize; MAX_CUTS];
    for (k, &st) in cuts.iter_mut().zip(&u.cuts) {
        *k = st as usize;
    }
    let n_cuts = (u.n_cuts as usize).min(MAX_CUTS);
    let setup_core = Setup {
        cond: &core_cond,
        loading: &loading,
        heading_rad: u.heading_rad,
        sea: core_sea,
        cuts: cuts.get(..n_cuts).unwrap_or(&[]),
        axis_z_m: u.axis_z_m,
        grid,
        poles,
        friction: u.friction,
        omega_design: u.omega_design_rad_s,
    };
    // SAFETY: `opaque` is valid for writes, 8-aligned and large enough for a `Model`
    // (asserted above); all-zero bytes are a valid `Model` (plain numbers, `bool`s, tuples
    // and arrays of them), so zeroing in place makes one without a 280 kB stack copy.
    let m = unsafe {
        let p = core::ptr::addr_of_mut!((*model).opaque);
        p.write_bytes(0, 1);
        &mut *p.cast::<Model>()
    };
    let setup_field = |f: Field| match f {
        Field::Heading | Field::LoadAxis | Field::Friction | Field::StationPosition => at::setup,
        Field::Frequency => at::setup,
        f => condition_field(f, at::hull, at::cond),
    };
    match m.build(&setup_core, &mut ws.view(), scratch) {
        Ok(()) => {
            let st = stamp(m);
            // SAFETY: valid for writes (the contract); the tag last, once the model is whole.
            unsafe {
                core::ptr::addr_of_mut!((*model).stamp).write(st);
                core::ptr::addr_of_mut!((*model).tag).write(MODEL_TAG);
            }
            diag.succeed()
        }
        Err(e) => diag.fail(e, setup_field),
    }
}

/// What the built `model` is (its fit, its default step, its contacts, cuts and sea) and
/// the linear prediction of its sea, lift-off included, over `duration_s` after the ramp.
///
/// Pointers: `model` NULL or a model not being built concurrently; `out`, `diag` NULL or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_sim_model_info(
    model: *const SsmlpSimModel,
    duration_s: f64,
    out: *mut SsmlpSimModelInfo,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(model, duration_s, out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(model), arg!(out), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let m = match unsafe { built(model) } {
        Ok((m, _)) => m,
        Err(st) => return diag.refuse(st, at::model, f64::NAN),
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    if let Err(e) = ssmlp_core::error::positive(Field::Duration, duration_s) {
        return diag.fail_at(e, at::duration_s);
    }
    let mut info = SsmlpSimModelInfo {
        fit: (&m.fit).into(),
        shortest_period_s: m.shortest_period_s,
        default_step_s: m.default_step_s(),
        band_rad_s: [m.sea.band.0, m.sea.band.1],
        n_contacts: m.n_contacts as u32,
        n_cuts: m.n_cuts as u32,
        n_components: m.sea.n as u32,
        n_poles: m.poles.n as u32,
        linear_elevation_rms_m: m.linear_std_dev(|n| m.elevation[n]),
        ..SsmlpSimModelInfo::default()
    };
    for (j, r) in info.linear_motion_rms.iter_mut().enumerate() {
        *r = m.linear_std_dev(|n| m.linear_motion[n][j]);
    }
    for c in 0..m.n_contacts.min(MAX_CONTACTS) {
        if let (Some(r), Some(lo), Some(rms), Some(row)) = (
            info.static_reaction_n.get_mut(c),
            info.lift_off.get_mut(c),
            info.linear_contact_rms_n.get_mut(c),
            m.contacts.get(c),
        ) {
            *r = row.static_reaction_n;
            *lo = m.lift_off_prediction(c, duration_s).into();
            *rms = m.linear_std_dev(|n| m.linear_contact[n][c][2]);
        }
    }
    let cuts = m.cuts.iter().take(m.n_cuts);
    for ((cut, rms), x) in cuts.zip(&mut info.linear_cut_rms).zip(&mut info.cut_x_m) {
        *x = cut.x_m;
        for (q, r) in rms.iter_mut().enumerate() {
            *r = m.linear_std_dev(|n| cut.linear[q % 2][n]);
        }
    }
    // The prediction of a sane model is finite; an extreme one is refused, never returned.
    let figures = [
        info.shortest_period_s,
        info.default_step_s,
        info.linear_elevation_rms_m,
    ];
    let values = figures
        .into_iter()
        .chain(info.linear_motion_rms)
        .chain(info.linear_contact_rms_n)
        .chain(info.linear_cut_rms.into_iter().flatten())
        .chain(info.lift_off.iter().flat_map(|p| {
            [
                p.rms_over_preload,
                p.expected_lift_offs,
                p.patch_rms_over_reaction,
                p.patch_expected,
            ]
        }));
    if let Err(e) = ssmlp_core::error::all_finite(values, Field::Duration, duration_s) {
        return diag.fail_at(e, at::duration_s);
    }
    // SAFETY: non-NULL and writable (the contract).
    unsafe { out.write(info) };
    diag.succeed()
}

/// Start a simulation of the built `model` from rest at the static equilibrium with the step
/// `step_s` (0: the model's default, `SsmlpSimModelInfo.default_step_s`), the waves ramped
/// up over `ramp_s` (statistics start after it), and springs that may open (`lift_off` 1) or
/// pull as they push (0: the frequency domain's linear contact). `abi_major` =
/// `SSMLP_ABI_VERSION_MAJOR` and `size` = `sizeof(SsmlpSimulation)`.
///
/// Pointers: `model` NULL or a built model not being built concurrently; `sim` NULL or valid
/// for writes of `size` bytes, 8-byte aligned; `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_simulation_init(
    abi_major: u32,
    size: usize,
    model: *const SsmlpSimModel,
    step_s: f64,
    ramp_s: f64,
    lift_off: u32,
    sim: *mut SsmlpSimulation,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(abi_major, size, model, step_s, ramp_s, lift_off, sim, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(model), arg!(sim), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let (m, st) = match unsafe { built(model) } {
        Ok(x) => x,
        Err(s) => return diag.refuse(s, at::model, f64::NAN),
    };
    if sim.is_null() {
        return diag.null(at::sim);
    }
    let layout = crate::version::check_layout::<SsmlpSimulation>;
    if let Err(s) = layout(diag, abi_major, at::abi_major, size, at::size) {
        return s;
    }
    if lift_off > 1 {
        return diag.refuse(
            SsmlpStatus::InvalidArgument,
            at::lift_off,
            f64::from(lift_off),
        );
    }
    let h = if step_s == 0.0 {
        m.default_step_s()
    } else {
        step_s
    };
    if let Err(e) = ssmlp_core::error::positive(Field::Duration, h) {
        return diag.fail_at(e, at::step_s);
    }
    let law = ContactLaw {
        lift_off: lift_off == 1,
    };
    // SAFETY: `sim` is valid for writes of the whole struct (the contract); `opaque` is
    // 8-aligned and large enough for a `Simulation` (asserted above), and all-zero bytes are
    // `Simulation::EMPTY` (numbers, `bool`s and arrays of them; no enum or `Option`), so
    // zeroing in place makes one without a simulation-sized copy on the stack.
    let state = unsafe {
        core::ptr::addr_of_mut!((*sim).tag).write(0);
        let p = core::ptr::addr_of_mut!((*sim).opaque);
        p.write_bytes(0, 1);
        &mut *p.cast::<Simulation>()
    };
    if let Err(e) = state.reset(m, h, ramp_s, law) {
        let k = if ramp_s.is_finite() && ramp_s >= 0.0 {
            at::step_s
        } else {
            at::ramp_s
        };
        return diag.fail_at(e, k);
    }
    // SAFETY: valid for writes (the contract); the tag last, once the state is whole.
    unsafe {
        core::ptr::addr_of_mut!((*sim).model_stamp).write(st);
        core::ptr::addr_of_mut!((*sim).tag).write(SIMULATION_TAG);
    }
    diag.succeed()
}

/// The simulation behind `sim`, checked against the model stamp `model_stamp`.
///
/// Pointers: `sim` NULL or valid for reads and writes of one `SsmlpSimulation`, not aliased.
unsafe fn running<'a>(
    sim: *mut SsmlpSimulation,
    model_stamp: u64,
) -> Result<&'a mut Simulation, SsmlpStatus> {
    if sim.is_null() {
        return Err(SsmlpStatus::NullArgument);
    }
    // SAFETY: readable per the contract.
    let (tag, st) = unsafe {
        (
            core::ptr::addr_of!((*sim).tag).read(),
            core::ptr::addr_of!((*sim).model_stamp).read(),
        )
    };
    if tag != SIMULATION_TAG || st != model_stamp {
        return Err(SsmlpStatus::InvalidArgument);
    }
    // SAFETY: tagged, so `ssmlp_simulation_init` wrote a valid `Simulation` there; size and
    // alignment asserted; exclusive per the contract.
    Ok(unsafe { &mut *core::ptr::addr_of_mut!((*sim).opaque).cast::<Simulation>() })
}

/// The built model and the simulation initialised from it, of a call that takes both: each
/// refused through `diag` naming its own argument (`at_model`, `at_sim`).
///
/// Pointers: as [`built`] and [`running`].
unsafe fn model_and_simulation<'a>(
    diag: crate::diag::Diag,
    model: *const SsmlpSimModel,
    at_model: u32,
    sim: *mut SsmlpSimulation,
    at_sim: u32,
) -> Result<(&'a Model, &'a mut Simulation), SsmlpStatus> {
    // SAFETY: forwarded contract.
    let (m, st) = unsafe { built(model) }.map_err(|s| diag.refuse(s, at_model, f64::NAN))?;
    // SAFETY: forwarded contract.
    let s = unsafe { running(sim, st) }.map_err(|e| diag.refuse(e, at_sim, f64::NAN))?;
    Ok((m, s))
}

/// Advance `sim` (initialised from `model`) by `n_steps` steps, then write its state to
/// `sample` when `sample` is not NULL (`n_steps` 0: the state now). A step whose Newton
/// iteration does not converge is counted in the results, not refused; a state that is no
/// longer finite is `SSMLP_STATUS_INVALID_MOTION` naming `sim` with the time reached as the
/// value, and leaves the simulation uninitialised (init it again to go on).
///
/// Pointers: `model` NULL or the built model `sim` was initialised from; `sim` NULL or an
/// initialised simulation not used concurrently; `sample`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_simulation_step(
    model: *const SsmlpSimModel,
    sim: *mut SsmlpSimulation,
    n_steps: usize,
    sample: *mut SsmlpSimSample,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(model, sim, n_steps, sample, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag =
        match unsafe { ptr::enter(diag, &[arg!(model), arg!(sim), arg!(sample), arg!(diag)]) } {
            Ok(d) => d,
            Err(s) => return s,
        };
    // SAFETY: forwarded contract.
    let (m, s) = match unsafe { model_and_simulation(diag, model, at::model, sim, at::sim) } {
        Ok(x) => x,
        Err(s) => return s,
    };
    for _ in 0..n_steps {
        if let Err(e) = s.step(m) {
            // SAFETY: valid for writes (the contract): the state is spoilt, so the
            // simulation is no longer initialised.
            unsafe { core::ptr::addr_of_mut!((*sim).tag).write(0) };
            return diag.fail_at(e, at::sim);
        }
    }
    if !sample.is_null() {
        let out: SsmlpSimSample = (&s.sample(m)).into();
        // SAFETY: non-NULL and writable (the contract).
        unsafe { sample.write(out) };
    }
    diag.succeed()
}

/// The statistics of `sim` so far: time, steps, each channel's mean, standard deviation and
/// extremes after the ramp, and each contact's lift-offs and impacts. Counts and sizes from
/// `model` (the model `sim` was initialised from).
///
/// Pointers: `model` NULL or the built model `sim` was initialised from; `sim` NULL or an
/// initialised simulation not used concurrently; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_simulation_results(
    model: *const SsmlpSimModel,
    sim: *mut SsmlpSimulation,
    out: *mut SsmlpSimResults,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(model, sim, out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(model), arg!(sim), arg!(out), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let (m, s) = match unsafe { model_and_simulation(diag, model, at::model, sim, at::sim) } {
        Ok(x) => x,
        Err(s) => return s,
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let mut r: SsmlpSimResults = (&s.stats).into();
    r.time_s = s.time_s();
    r.step_s = s.step_s();
    r.steps = s.steps();
    r.n_contacts = m.n_contacts as u32;
    r.n_cuts = m.n_cuts as u32;
    // SAFETY: non-NULL and writable (the contract).
    unsafe { out.write(r) };
    diag.succeed()
}

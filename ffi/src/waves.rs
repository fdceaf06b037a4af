//! The ship in waves through the C ABI (spec hydro.md §4–5, §8–9; issue 5): condition →
//! hydrodynamics → responses → sectional loads → statistics.
//!
//! The strip-theory stage needs a large scratch area, [`SsmlpWaveWorkspace`], which the caller
//! owns (static storage or the heap; it is too large for most thread stacks) and initialises
//! once with [`ssmlp_wave_workspace_init`]. Hydrodynamics are computed once per condition and
//! frequency × heading grid and reused by the responses (across soils and reactions) and the
//! loads (issue 5 item 8).

use crate::ptr;
use crate::section::SsmlpEnvironment;
use crate::soil::SsmlpSoil;
use crate::statics::{core_hull, equilibrium_from, SsmlpEquilibrium, SsmlpHull, SsmlpLoading};
use crate::status::{fail, first_invalid, null_arg, refuse, status_of, succeed, SsmlpStatus};
use crate::types::{SsmlpComplex, SsmlpDiagnostics};
use crate::version::SSMLP_ABI_VERSION_MAJOR;
use ssmlp_core::conventions::Vec3;
use ssmlp_core::dynamics::{
    self, Condition, Contact, Hydrodynamics, Response, RigidBody, StripRecord, SweepRecord,
    Workspace, MAX_CONTACTS,
};
use ssmlp_core::hull::{Hull, MAX_STATIONS};
use ssmlp_core::linalg::{Vec6, C64};
use ssmlp_core::loading::Loading;
use ssmlp_core::soil::{ContactPatch, Soil};
use ssmlp_core::spectra::{self, Spectrum, Statistic};
use ssmlp_core::wave_loads::{self, SectionalLoads};
use ssmlp_core::{Error, Field};

/// Most contacts of a condition (two pinnacles).
pub const SSMLP_MAX_CONTACTS: usize = 2;
const _: () = assert!(SSMLP_MAX_CONTACTS == MAX_CONTACTS);

/// Size of the wave workspace in 64-bit words (`sizeof(SsmlpWaveWorkspace)` is 8 more
/// bytes: the initialisation tag). Exactly the workspace of a 64-bit target; 32-bit targets
/// (smaller `usize` fields) use a little less of it, so the C struct is the same everywhere.
pub const SSMLP_WAVE_WORKSPACE_WORDS: usize = 56628;
const _: () = assert!(SSMLP_WAVE_WORKSPACE_WORDS * 8 >= core::mem::size_of::<Workspace>());
#[cfg(target_pointer_width = "64")]
const _: () = assert!(SSMLP_WAVE_WORKSPACE_WORDS * 8 == core::mem::size_of::<Workspace>());
const _: () = assert!(core::mem::align_of::<Workspace>() <= 8);

/// Tag of an initialised workspace ("SSMLPWS1").
const WORKSPACE_TAG: u64 = 0x5353_4d4c_5057_5331;

/// Caller-owned scratch of the wave stage (about 400 kB). Initialise once with
/// [`ssmlp_wave_workspace_init`]; one per thread; never shared between concurrent calls.
#[repr(C)]
pub struct SsmlpWaveWorkspace {
    /// Set by [`ssmlp_wave_workspace_init`].
    pub tag: u64,
    /// Opaque.
    pub opaque: [u64; SSMLP_WAVE_WORKSPACE_WORDS],
}

/// The ship's rigid body: mass, centre of gravity (x in the hull's datum, KG above the
/// baseline) and radii of gyration about G.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpRigidBody {
    /// Mass, kg.
    pub mass_kg: f64,
    /// LCG, m.
    pub cog_x_m: f64,
    /// KG, m.
    pub cog_z_m: f64,
    /// Roll radius of gyration, m.
    pub gyradius_roll_m: f64,
    /// Pitch radius of gyration, m.
    pub gyradius_pitch_m: f64,
    /// Yaw radius of gyration, m.
    pub gyradius_yaw_m: f64,
}

/// One contact with the ground: soil, patch (centre of its base in hull coordinates: x in
/// the hull's datum, y to port, z above the baseline) and the static reaction it carries.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpContact {
    /// The soil.
    pub soil: SsmlpSoil,
    /// Contact length along the ship, m.
    pub length_m: f64,
    /// Contact breadth, m.
    pub breadth_m: f64,
    /// Embedment, m.
    pub embedment_m: f64,
    /// Base centre x (hull datum), m.
    pub x_m: f64,
    /// Base centre y (to port), m.
    pub y_m: f64,
    /// Base centre height above the baseline, m.
    pub z_m: f64,
    /// Static ground reaction on this contact, N (≥ 0).
    pub static_reaction_n: f64,
    /// Centre of the static reaction along the ship (hull datum), m: within the contact's
    /// length (`x_m` ± `length_m`/2); the reaction is spread over the contact by the shelf
    /// rule about this centre.
    pub static_reaction_x_m: f64,
}

/// One loading condition in waves (with the hull passed alongside).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpCondition {
    /// The water.
    pub env: SsmlpEnvironment,
    /// Draft at the aft perpendicular, m.
    pub draft_aft_m: f64,
    /// Draft at the forward perpendicular, m.
    pub draft_fwd_m: f64,
    /// Mass and inertia.
    pub body: SsmlpRigidBody,
    /// Contacts used (0: free floating).
    pub n_contacts: u32,
    /// Multipoles per section (0: the default).
    pub n_multipoles: u32,
    /// The contacts.
    pub contacts: [SsmlpContact; SSMLP_MAX_CONTACTS],
    /// x of the reference point R (hull datum), m; R is on the waterline there...
    pub reference_x_m: f64,
    /// ... raised by this much, m (0: the paper's choice).
    pub reference_height_m: f64,
    /// Viscous roll damping, fraction of critical (0: off).
    pub roll_damping_fraction: f64,
}

/// Added mass, damping (about R, SI, row-major `[j][k]`) and the wave exciting force and
/// moment per unit wave amplitude at one frequency and heading.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpHydrodynamics {
    /// Added mass.
    pub added_mass: [[f64; 6]; 6],
    /// Radiation damping.
    pub damping: [[f64; 6]; 6],
    /// Exciting force and moment, N/m and N·m/m.
    pub exciting: [SsmlpComplex; 6],
}

/// Motions at R and contact forces at one frequency and heading, per unit wave amplitude.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpResponse {
    /// Complex motion amplitudes at R (m/m, rad/m): surge, sway, heave, roll, pitch, yaw.
    pub motion: [SsmlpComplex; 6],
    /// Dynamic force and moment of each contact on the ship about its base centre, N/m and
    /// N·m/m.
    pub contact_force: [[SsmlpComplex; 6]; SSMLP_MAX_CONTACTS],
    /// Contacts filled.
    pub n_contacts: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// Reciprocal condition number of the 6×6 system.
    pub rcond: f64,
}

/// Sectional loads at every station, per unit wave amplitude (hydro.md §8): vertical shear
/// (up on the aft part), vertical moment (hogging positive, as the still-water loads),
/// horizontal shear (to port), horizontal moment and torsion about the cut.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpSectionalLoads {
    /// Stations filled.
    pub n_stations: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// Vertical shear, N/m.
    pub vertical_shear: [SsmlpComplex; SSMLP_MAX_STATIONS_LOADS],
    /// Vertical bending moment, N·m/m.
    pub vertical_moment: [SsmlpComplex; SSMLP_MAX_STATIONS_LOADS],
    /// Horizontal shear, N/m.
    pub horizontal_shear: [SsmlpComplex; SSMLP_MAX_STATIONS_LOADS],
    /// Horizontal bending moment, N·m/m.
    pub horizontal_moment: [SsmlpComplex; SSMLP_MAX_STATIONS_LOADS],
    /// Torsion, N·m/m.
    pub torsion: [SsmlpComplex; SSMLP_MAX_STATIONS_LOADS],
    /// Closure residuals at the bow (relative; see the Rust docs of `wave_loads`).
    pub closure: [f64; 5],
}

/// One station's strip coefficients at one frequency (roll about the level of R), as a
/// recorded sweep keeps them for the sectional loads ([`ssmlp_wave_hydro_recorded`]).
/// Layout of the core's `StripRecord`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpStripRecord {
    /// Sway added mass a22, kg/m.
    pub a22: f64,
    /// Sway damping b22, kg/(m·s).
    pub b22: f64,
    /// Sway–roll added mass a24, kg.
    pub a24: f64,
    /// Sway–roll damping b24, kg/s.
    pub b24: f64,
    /// Roll added inertia a44, kg·m.
    pub a44: f64,
    /// Roll damping b44, kg·m/s.
    pub b44: f64,
    /// Heave added mass a33, kg/m.
    pub a33: f64,
    /// Heave damping b33, kg/(m·s).
    pub b33: f64,
    /// The section's validity flags at this frequency (`SSMLP_SECTION_FLAG_*`).
    pub flags: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
}

/// One station's wave force per unit length and unit wave amplitude at one frequency and
/// heading, phased to R: surge, sway, heave (N/m/m) and roll about the level of R (N·m/m/m).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpStationForce {
    /// Surge.
    pub surge: SsmlpComplex,
    /// Sway.
    pub sway: SsmlpComplex,
    /// Heave.
    pub heave: SsmlpComplex,
    /// Roll.
    pub roll: SsmlpComplex,
}

/// Stations of [`SsmlpSectionalLoads`] (= `SSMLP_MAX_STATIONS`).
pub const SSMLP_MAX_STATIONS_LOADS: usize = 64;
const _: () = assert!(SSMLP_MAX_STATIONS_LOADS == MAX_STATIONS);

/// Spectrum kind: Bretschneider with Hs and the peak period Tp (`period_s`).
pub const SSMLP_SPECTRUM_BRETSCHNEIDER: i32 = 0;
/// Spectrum kind: Bretschneider with Hs and the zero-crossing period Tz.
pub const SSMLP_SPECTRUM_BRETSCHNEIDER_TZ: i32 = 1;
/// Spectrum kind: ITTC with Hs and the mean period T1.
pub const SSMLP_SPECTRUM_ITTC: i32 = 2;
/// Spectrum kind: ITTC one-parameter (Hs only; period tied to Hs).
pub const SSMLP_SPECTRUM_ONE_PARAMETER: i32 = 3;
/// Spectrum kind: Pierson–Moskowitz from the wind speed at 19.5 m.
pub const SSMLP_SPECTRUM_PIERSON_MOSKOWITZ: i32 = 4;
/// Spectrum kind: JONSWAP with Hs, Tp and γ.
pub const SSMLP_SPECTRUM_JONSWAP: i32 = 5;
/// Spectrum kind: the caller's table (passed alongside).
pub const SSMLP_SPECTRUM_TABULATED: i32 = 6;

/// A wave spectrum: kind and the parameters that kind uses (the rest ignored).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpSpectrum {
    /// `SSMLP_SPECTRUM_*`.
    pub kind: i32,
    /// Padding, 0.
    pub reserved: i32,
    /// Significant wave height, m.
    pub hs_m: f64,
    /// Tp, Tz or T1 as the kind says, s.
    pub period_s: f64,
    /// JONSWAP γ.
    pub gamma: f64,
    /// Wind speed at 19.5 m, m/s (Pierson–Moskowitz).
    pub wind_speed_m_s: f64,
}

/// Statistic: significant amplitude 2√m0.
pub const SSMLP_STATISTIC_SIGNIFICANT: i32 = 0;
/// Statistic: most probable maximum in the duration.
pub const SSMLP_STATISTIC_MOST_PROBABLE_MAX: i32 = 1;
/// Statistic: expected maximum in the duration.
pub const SSMLP_STATISTIC_EXPECTED_MAX: i32 = 2;

/// Short-term statistics of a response (hydro.md §9).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpStatistics {
    /// m0.
    pub m0: f64,
    /// m2.
    pub m2: f64,
    /// m4.
    pub m4: f64,
    /// √m0.
    pub rms: f64,
    /// 2√m0.
    pub significant_amplitude: f64,
    /// 4√m0 (H1/3).
    pub significant_double_amplitude: f64,
    /// 2π√(m0/m2), s.
    pub zero_crossing_period_s: f64,
    /// Cycles in the duration.
    pub cycles: f64,
    /// √(2 m0 ln N).
    pub most_probable_maximum: f64,
    /// √(2 m0 ln N)(1 + 0.2886/ln N).
    pub expected_maximum: f64,
    /// Ochi's ε.
    pub bandwidth: f64,
}

impl From<&SsmlpContact> for Contact {
    fn from(c: &SsmlpContact) -> Contact {
        Contact {
            soil: Soil::from(c.soil),
            patch: ContactPatch {
                length_m: c.length_m,
                breadth_m: c.breadth_m,
                embedment_m: c.embedment_m,
                position: Vec3 {
                    x: c.x_m,
                    y: c.y_m,
                    z: c.z_m,
                },
            },
            static_reaction_n: c.static_reaction_n,
            static_reaction_x_m: c.static_reaction_x_m,
        }
    }
}

impl From<&Contact> for SsmlpContact {
    fn from(c: &Contact) -> SsmlpContact {
        let p = c.patch;
        SsmlpContact {
            soil: c.soil.into(),
            length_m: p.length_m,
            breadth_m: p.breadth_m,
            embedment_m: p.embedment_m,
            x_m: p.position.x,
            y_m: p.position.y,
            z_m: p.position.z,
            static_reaction_n: c.static_reaction_n,
            static_reaction_x_m: c.static_reaction_x_m,
        }
    }
}

impl From<RigidBody> for SsmlpRigidBody {
    fn from(b: RigidBody) -> Self {
        SsmlpRigidBody {
            mass_kg: b.mass_kg,
            cog_x_m: b.cog_x_m,
            cog_z_m: b.cog_z_m,
            gyradius_roll_m: b.gyradius_roll_m,
            gyradius_pitch_m: b.gyradius_pitch_m,
            gyradius_yaw_m: b.gyradius_yaw_m,
        }
    }
}

impl From<&SsmlpRigidBody> for RigidBody {
    fn from(b: &SsmlpRigidBody) -> Self {
        RigidBody {
            mass_kg: b.mass_kg,
            cog_x_m: b.cog_x_m,
            cog_z_m: b.cog_z_m,
            gyradius_roll_m: b.gyradius_roll_m,
            gyradius_pitch_m: b.gyradius_pitch_m,
            gyradius_yaw_m: b.gyradius_yaw_m,
        }
    }
}

fn v6(v: &[SsmlpComplex; 6]) -> Vec6 {
    v.map(C64::from)
}

impl From<&SsmlpResponse> for Response {
    fn from(r: &SsmlpResponse) -> Self {
        Response {
            reserved: 0,
            motion: v6(&r.motion),
            contact_force: r.contact_force.map(|f| v6(&f)),
            n_contacts: r.n_contacts.min(MAX_CONTACTS as u32),
            rcond: r.rcond,
        }
    }
}

impl From<spectra::Statistics> for SsmlpStatistics {
    fn from(s: spectra::Statistics) -> Self {
        SsmlpStatistics {
            m0: s.moments.m0,
            m2: s.moments.m2,
            m4: s.moments.m4,
            rms: s.rms,
            significant_amplitude: s.significant_amplitude,
            significant_double_amplitude: s.significant_double_amplitude,
            zero_crossing_period_s: s.zero_crossing_period_s,
            cycles: s.cycles,
            most_probable_maximum: s.most_probable_maximum,
            expected_maximum: s.expected_maximum,
            bandwidth: s.bandwidth,
        }
    }
}

/// Filler of the contact buffers before the condition's contacts are copied in.
const PLACEHOLDER: Contact = Contact {
    soil: Soil {
        shear_modulus_pa: 0.0,
        poisson_ratio: 0.0,
        density_kg_m3: 0.0,
        hysteretic_damping: 0.0,
    },
    patch: ContactPatch {
        length_m: 0.0,
        breadth_m: 0.0,
        embedment_m: 0.0,
        position: Vec3 {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        },
    },
    static_reaction_n: 0.0,
    static_reaction_x_m: 0.0,
};

/// The core condition of a C condition; its contacts go to `buf`.
fn condition<'a>(
    hull: &'a Hull,
    c: &SsmlpCondition,
    buf: &'a mut [Contact; MAX_CONTACTS],
) -> ssmlp_core::Result<Condition<'a>> {
    let n = c.n_contacts as usize;
    if n > MAX_CONTACTS {
        return Err(Error::invalid(Field::Count, c.n_contacts as f64));
    }
    for (b, s) in buf.iter_mut().zip(c.contacts.iter()) {
        *b = s.into();
    }
    let contacts: &'a [Contact] = buf.get(..n).unwrap_or(&[]);
    Ok(Condition {
        env: c.env.into(),
        hull,
        draft_aft_m: c.draft_aft_m,
        draft_fwd_m: c.draft_fwd_m,
        body: (&c.body).into(),
        contacts,
        reference_x_m: c.reference_x_m,
        reference_height_m: c.reference_height_m,
        multipoles: c.n_multipoles,
        roll_damping_fraction: c.roll_damping_fraction,
    })
}

fn empty_condition(env: SsmlpEnvironment) -> SsmlpCondition {
    let soil = SsmlpSoil {
        shear_modulus_pa: 0.0,
        poisson_ratio: 0.0,
        density_kg_m3: 0.0,
        hysteretic_damping: 0.0,
    };
    let contact = SsmlpContact {
        soil,
        length_m: 0.0,
        breadth_m: 0.0,
        embedment_m: 0.0,
        x_m: 0.0,
        y_m: 0.0,
        z_m: 0.0,
        static_reaction_n: 0.0,
        static_reaction_x_m: 0.0,
    };
    SsmlpCondition {
        env,
        draft_aft_m: 0.0,
        draft_fwd_m: 0.0,
        body: SsmlpRigidBody::default(),
        n_contacts: 0,
        n_multipoles: 0,
        contacts: [contact; SSMLP_MAX_CONTACTS],
        reference_x_m: 0.0,
        reference_height_m: 0.0,
        roll_damping_fraction: 0.0,
    }
}

/// The argument position of a field in the condition-taking calls: 1 hull, 2 condition.
fn condition_arg(f: Field) -> u32 {
    match f {
        Field::StationPosition
        | Field::OffsetHeight
        | Field::HalfBreadth
        | Field::Perpendiculars
        | Field::Length => 1,
        _ => 2,
    }
}

/// Initialise a caller-owned wave workspace. `abi_major` = `SSMLP_ABI_VERSION_MAJOR` and
/// `size` = `sizeof(SsmlpWaveWorkspace)` as compiled; a mismatch is
/// `SSMLP_STATUS_VERSION_MISMATCH`.
///
/// # Safety
/// `ws` NULL or valid for writes of `size` bytes, 8-byte aligned.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_workspace_init(
    abi_major: u32,
    size: usize,
    ws: *mut SsmlpWaveWorkspace,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe { ptr::aligned(core::ptr::null_mut(), &[ptr::arg(ws, 3)]) } {
        return s;
    }
    if ws.is_null() {
        return SsmlpStatus::NullArgument;
    }
    if abi_major != SSMLP_ABI_VERSION_MAJOR || size != core::mem::size_of::<SsmlpWaveWorkspace>() {
        return SsmlpStatus::VersionMismatch;
    }
    // SAFETY: `ws` is valid for writes of the whole struct; `opaque` is 8-aligned and at least
    // the size of a `Workspace` (asserted above), whose alignment is ≤ 8. A `Workspace` is
    // plain numbers (f64, usize, u32 in arrays and structs), so all-zero bytes are a valid
    // value, and they are `Workspace::EMPTY` (the test `workspace_init_is_empty` checks it).
    // Zeroing in place, not writing the 400 kB constant, keeps it off the stack.
    unsafe {
        core::ptr::addr_of_mut!((*ws).opaque).write_bytes(0, 1);
        core::ptr::addr_of_mut!((*ws).tag).write(WORKSPACE_TAG);
    }
    SsmlpStatus::Ok
}

/// The initialised workspace behind `ws`: `NULL_ARGUMENT` for NULL, `INVALID_ARGUMENT` when
/// [`ssmlp_wave_workspace_init`] has not tagged it.
///
/// # Safety
/// `ws` NULL or valid for reads and writes of one `SsmlpWaveWorkspace`, not aliased.
unsafe fn workspace<'a>(ws: *mut SsmlpWaveWorkspace) -> Result<&'a mut Workspace, SsmlpStatus> {
    if ws.is_null() {
        return Err(SsmlpStatus::NullArgument);
    }
    // SAFETY: readable per the contract.
    let tag = unsafe { core::ptr::addr_of!((*ws).tag).read() };
    if tag != WORKSPACE_TAG {
        return Err(SsmlpStatus::InvalidArgument);
    }
    // SAFETY: tagged, so `ssmlp_wave_workspace_init` wrote a valid `Workspace` there; size
    // and alignment asserted; exclusive per the contract.
    Ok(unsafe { &mut *core::ptr::addr_of_mut!((*ws).opaque).cast::<Workspace>() })
}

/// A free-floating condition of the loading at drafts `draft_aft_m`, `draft_fwd_m` (e.g. the
/// free-floating equilibrium): its rigid body, no contacts, R on the waterline at the LCG.
///
/// # Safety
/// Inputs NULL or readable; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_condition_floating(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    draft_aft_m: f64,
    draft_fwd_m: f64,
    out: *mut SsmlpCondition,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(hull, 1),
                ptr::arg(loading, 2),
                ptr::arg(env, 3),
                ptr::arg(out, 6),
                ptr::arg(diag, 7),
            ],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe { (hull.as_ref(), loading.as_ref(), ptr::read(env)) };
    let (Some(h), Some(l), Some(e)) = parts else {
        let arg = if hull.is_null() {
            1
        } else if loading.is_null() {
            2
        } else {
            3
        };
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(arg, diag) };
    };
    if out.is_null() {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(6, diag) };
    }
    let hull = core_hull(h);
    let loading: Loading = l.into();
    let env: ssmlp_core::environment::Environment = e.into();
    if let Some((k, err)) = first_invalid([
        (1, hull.validate()),
        (2, loading.validate(hull)),
        (3, env.validate()),
        (
            4,
            ssmlp_core::error::finite(Field::Draft, draft_aft_m).map(drop),
        ),
        (
            5,
            ssmlp_core::error::finite(Field::Draft, draft_fwd_m).map(drop),
        ),
    ]) {
        // SAFETY: `diag` NULL or writable.
        return unsafe { fail(err, |_| k, diag) };
    }
    let r = RigidBody::from_loading(hull, &loading).and_then(|body| {
        let mut c = empty_condition(e);
        c.draft_aft_m = draft_aft_m;
        c.draft_fwd_m = draft_fwd_m;
        c.body = body.into();
        c.reference_x_m = body.cog_x_m;
        let mut buf = [PLACEHOLDER; MAX_CONTACTS];
        dynamics::validate(&condition(hull, &c, &mut buf)?)?;
        Ok(c)
    });
    let arg = |f: Field| match f {
        Field::Mass | Field::CentreOfGravity => 2,
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => 3,
        Field::Draft => 4,
        _ => 1,
    };
    finish(r, out, diag, arg)
}

/// The grounded condition of an equilibrium (from `ssmlp_ground_equilibrium`) on `soil`:
/// the loading's rigid body, the equilibrium's waterline, one contact over the contact
/// patch carrying the reaction (two pinnacles: one square patch at each with its lever-rule
/// share), R on the waterline above the centre of ground reaction (the paper's choice).
///
/// # Safety
/// Inputs NULL or readable; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_condition_grounded(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    equilibrium: *const SsmlpEquilibrium,
    soil: *const SsmlpSoil,
    out: *mut SsmlpCondition,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(hull, 1),
                ptr::arg(loading, 2),
                ptr::arg(env, 3),
                ptr::arg(equilibrium, 4),
                ptr::arg(soil, 5),
                ptr::arg(out, 6),
                ptr::arg(diag, 7),
            ],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe {
        (
            hull.as_ref(),
            loading.as_ref(),
            ptr::read(env),
            equilibrium.as_ref(),
            ptr::read(soil),
        )
    };
    let (Some(h), Some(l), Some(e), Some(q), Some(s)) = parts else {
        let arg = [
            hull.is_null(),
            loading.is_null(),
            env.is_null(),
            equilibrium.is_null(),
        ]
        .iter()
        .position(|n| *n)
        .map_or(5, |i| i as u32 + 1);
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(arg, diag) };
    };
    if out.is_null() {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(6, diag) };
    }
    let hull = core_hull(h);
    let loading: Loading = l.into();
    let eq = equilibrium_from(q, hull);
    let soil = Soil::from(s);
    let env: ssmlp_core::environment::Environment = e.into();
    if let Some((k, err)) = first_invalid([
        (1, hull.validate()),
        (2, loading.validate(hull)),
        (3, env.validate()),
        (4, eq.validate()),
        (5, soil.validate()),
    ]) {
        // SAFETY: `diag` NULL or writable.
        return unsafe { fail(err, |_| k, diag) };
    }
    let r = RigidBody::from_loading(hull, &loading).and_then(|body| {
        let (contacts, n) = Contact::from_equilibrium(&eq, soil);
        let mut c = empty_condition(e);
        c.draft_aft_m = eq.hydro.draft_aft;
        c.draft_fwd_m = eq.hydro.draft_fwd;
        c.body = body.into();
        c.n_contacts = n as u32;
        for (o, k) in c.contacts.iter_mut().zip(contacts.iter()) {
            *o = k.into();
        }
        c.reference_x_m = eq.reaction_x;
        let mut buf = contacts;
        dynamics::validate(&condition(hull, &c, &mut buf)?)?;
        Ok(c)
    });
    let arg = |f: Field| match f {
        Field::Mass | Field::CentreOfGravity => 2,
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => 3,
        Field::SoilShearModulus
        | Field::SoilPoissonRatio
        | Field::SoilDensity
        | Field::SoilHystereticDamping => 5,
        Field::StationPosition
        | Field::OffsetHeight
        | Field::HalfBreadth
        | Field::Perpendiculars
        | Field::Length => 1,
        _ => 4,
    };
    finish(r, out, diag, arg)
}

/// Write `v` on success, else report.
fn finish<T>(
    r: ssmlp_core::Result<T>,
    out: *mut T,
    diag: *mut SsmlpDiagnostics,
    arg: impl Fn(Field) -> u32,
) -> SsmlpStatus {
    match r {
        // SAFETY: callers pass a non-NULL, writable `out` and a NULL-or-writable `diag`.
        Ok(v) => unsafe {
            out.write(v);
            succeed(diag)
        },
        // SAFETY: `diag` NULL or writable.
        Err(e) => unsafe { fail(e, arg, diag) },
    }
}

// The bulk outputs are the core's own `repr(C)` types, passed in place (no copies, no
// scratch): the C twins must match them field by field.
const _: () = {
    use core::mem::{align_of, offset_of, size_of};
    assert!(size_of::<SsmlpHydrodynamics>() == size_of::<Hydrodynamics>());
    assert!(align_of::<SsmlpHydrodynamics>() == align_of::<Hydrodynamics>());
    assert!(offset_of!(SsmlpHydrodynamics, damping) == offset_of!(Hydrodynamics, damping));
    assert!(offset_of!(SsmlpHydrodynamics, exciting) == offset_of!(Hydrodynamics, exciting));
    assert!(size_of::<SsmlpResponse>() == size_of::<Response>());
    assert!(align_of::<SsmlpResponse>() == align_of::<Response>());
    assert!(offset_of!(SsmlpResponse, contact_force) == offset_of!(Response, contact_force));
    assert!(offset_of!(SsmlpResponse, n_contacts) == offset_of!(Response, n_contacts));
    assert!(offset_of!(SsmlpResponse, rcond) == offset_of!(Response, rcond));
    assert!(size_of::<SsmlpSectionalLoads>() == size_of::<SectionalLoads>());
    assert!(align_of::<SsmlpSectionalLoads>() == align_of::<SectionalLoads>());
    assert!(
        offset_of!(SsmlpSectionalLoads, vertical_shear)
            == offset_of!(SectionalLoads, vertical_shear)
    );
    assert!(
        offset_of!(SsmlpSectionalLoads, vertical_moment)
            == offset_of!(SectionalLoads, vertical_moment)
    );
    assert!(
        offset_of!(SsmlpSectionalLoads, horizontal_shear)
            == offset_of!(SectionalLoads, horizontal_shear)
    );
    assert!(
        offset_of!(SsmlpSectionalLoads, horizontal_moment)
            == offset_of!(SectionalLoads, horizontal_moment)
    );
    assert!(offset_of!(SsmlpSectionalLoads, torsion) == offset_of!(SectionalLoads, torsion));
    assert!(offset_of!(SsmlpSectionalLoads, closure) == offset_of!(SectionalLoads, closure));
    assert!(size_of::<SsmlpStripRecord>() == size_of::<StripRecord>());
    assert!(align_of::<SsmlpStripRecord>() == align_of::<StripRecord>());
    assert!(offset_of!(SsmlpStripRecord, a33) == offset_of!(StripRecord, a33));
    assert!(offset_of!(SsmlpStripRecord, flags) == offset_of!(StripRecord, flags));
    assert!(size_of::<SsmlpStationForce>() == size_of::<[C64; 4]>());
    assert!(align_of::<SsmlpStationForce>() == align_of::<[C64; 4]>());
    assert!(offset_of!(SsmlpStationForce, roll) == 3 * size_of::<C64>());
};

/// The first NULL among `ptrs` as a 1-based argument position (`fallback` if none).
fn first_null(ptrs: &[(bool, u32)], fallback: u32) -> u32 {
    ptrs.iter()
        .find(|(null, _)| *null)
        .map_or(fallback, |(_, a)| *a)
}

/// The caller's bulk output buffer as a slice of the core's own type `T` (layouts asserted
/// above): NULL `out` or `out_len` refused (argument `arg_out`, and `out_len` at
/// `arg_out + 2`), `*out_len = needed`, and a `capacity` (argument `arg_out + 1`) below
/// `needed` refused as `SSMLP_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
/// `out` NULL or valid for `capacity` writes of `T` and overlapping no input; `out_len`,
/// `diag` NULL or writable.
unsafe fn bulk_output<'a, T>(
    out: *mut T,
    capacity: usize,
    out_len: *mut usize,
    needed: usize,
    arg_out: u32,
    diag: *mut SsmlpDiagnostics,
) -> Result<&'a mut [T], SsmlpStatus> {
    if out.is_null() || out_len.is_null() {
        let arg = if out.is_null() { arg_out } else { arg_out + 2 };
        // SAFETY: `diag` NULL or writable.
        return Err(unsafe { null_arg(arg, diag) });
    }
    // SAFETY: `out_len` non-NULL and writable.
    unsafe { out_len.write(needed) };
    if capacity < needed {
        // SAFETY: `diag` NULL or writable.
        return Err(unsafe {
            refuse(
                SsmlpStatus::BufferTooSmall,
                arg_out + 1,
                needed as f64,
                diag,
            )
        });
    }
    // SAFETY: valid for `needed` ≤ `capacity` writes, no overlap (the contract).
    Ok(unsafe { core::slice::from_raw_parts_mut(out, needed) })
}

/// A caller's record buffer (no length output): NULL refused (argument `arg`), a `capacity`
/// (argument `arg + 1`) below `needed` refused as `SSMLP_STATUS_BUFFER_TOO_SMALL`.
///
/// # Safety
/// `buf` NULL or valid for `capacity` writes of `T` and overlapping no input; `diag` NULL or
/// writable.
unsafe fn record_output<'a, T>(
    buf: *mut T,
    capacity: usize,
    needed: usize,
    arg: u32,
    diag: *mut SsmlpDiagnostics,
) -> Result<&'a mut [T], SsmlpStatus> {
    if buf.is_null() {
        // SAFETY: `diag` NULL or writable.
        return Err(unsafe { null_arg(arg, diag) });
    }
    if capacity < needed {
        // SAFETY: `diag` NULL or writable.
        return Err(unsafe { refuse(SsmlpStatus::BufferTooSmall, arg + 1, needed as f64, diag) });
    }
    // SAFETY: valid for `needed` ≤ `capacity` writes, no overlap (the contract).
    Ok(unsafe { core::slice::from_raw_parts_mut(buf, needed) })
}

/// The lengths of the record buffers of [`ssmlp_wave_hydro_recorded`] for a hull of
/// `n_stations` stations on a grid of `n_omegas` × `n_headings`: `*strips_len` strip
/// records (`n_stations · n_omegas`) and `*forces_len` station forces (`· n_headings`).
///
/// # Safety
/// `strips_len`, `forces_len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_record_lengths(
    n_stations: usize,
    n_omegas: usize,
    n_headings: usize,
    strips_len: *mut usize,
    forces_len: *mut usize,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[ptr::arg(strips_len, 4), ptr::arg(forces_len, 5)],
        )
    } {
        return s;
    }
    if strips_len.is_null() || forces_len.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let (ls, lf) = SweepRecord::lengths(n_stations, n_omegas, n_headings);
    if n_stations > MAX_STATIONS || lf == usize::MAX {
        return SsmlpStatus::InvalidArgument;
    }
    // SAFETY: both non-NULL and writable (the contract).
    unsafe {
        strips_len.write(ls);
        forces_len.write(lf);
    }
    SsmlpStatus::Ok
}

/// Hydrodynamics of the condition for every frequency and heading:
/// `out[i_omega * n_headings + i_heading]`, `capacity` entries; `*out_len` = the number
/// needed (also on `SSMLP_STATUS_BUFFER_TOO_SMALL`). Headings in radians (180° head seas).
/// Each section is prepared once for the whole grid: pass every frequency in one call. The
/// bulk output is filled in place; on failure it holds zeros.
///
/// # Safety
/// `hull`, `cond` NULL or readable; `omegas_rad_s`, `headings_rad` NULL or valid for their
/// counts; `ws` NULL or an initialised workspace not used concurrently; `out` NULL or valid
/// for `capacity` writes and overlapping no input; `out_len`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_hydrodynamics(
    hull: *const SsmlpHull,
    cond: *const SsmlpCondition,
    omegas_rad_s: *const f64,
    n_omegas: usize,
    headings_rad: *const f64,
    n_headings: usize,
    ws: *mut SsmlpWaveWorkspace,
    out: *mut SsmlpHydrodynamics,
    capacity: usize,
    out_len: *mut usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(hull, 1),
                ptr::arg(cond, 2),
                ptr::arg(omegas_rad_s, 3),
                ptr::arg(headings_rad, 5),
                ptr::arg(ws, 7),
                ptr::arg(out, 8),
                ptr::arg(out_len, 10),
                ptr::arg(diag, 11),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            diag,
            &[
                ptr::count::<f64>(n_omegas, 0..=usize::MAX, 4),
                ptr::count::<f64>(n_headings, 0..=usize::MAX, 6),
                ptr::count::<SsmlpHydrodynamics>(capacity, 0..=usize::MAX, 9),
            ],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    unsafe {
        hydrodynamics_into(
            hull,
            cond,
            omegas_rad_s,
            n_omegas,
            headings_rad,
            n_headings,
            ws,
            out,
            capacity,
            out_len,
            None,
            diag,
        )
    }
}

/// The record buffers of [`ssmlp_wave_hydro_recorded`] as passed.
struct RecordArgs {
    strips: *mut SsmlpStripRecord,
    strips_capacity: usize,
    forces: *mut SsmlpStationForce,
    forces_capacity: usize,
}

/// [`ssmlp_wave_hydrodynamics`], and with `record` also the per-station record.
///
/// # Safety
/// As [`ssmlp_wave_hydro_recorded`].
#[allow(clippy::too_many_arguments)]
unsafe fn hydrodynamics_into(
    hull: *const SsmlpHull,
    cond: *const SsmlpCondition,
    omegas_rad_s: *const f64,
    n_omegas: usize,
    headings_rad: *const f64,
    n_headings: usize,
    ws: *mut SsmlpWaveWorkspace,
    out: *mut SsmlpHydrodynamics,
    capacity: usize,
    out_len: *mut usize,
    record: Option<RecordArgs>,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: forwarded contract.
    let (h, c, om, mu) = unsafe {
        (
            hull.as_ref(),
            cond.as_ref(),
            ptr::slice(omegas_rad_s, n_omegas),
            ptr::slice(headings_rad, n_headings),
        )
    };
    let (Some(h), Some(c), Some(om), Some(mu)) = (h, c, om, mu) else {
        let arg = first_null(
            &[
                (hull.is_null(), 1),
                (cond.is_null(), 2),
                (omegas_rad_s.is_null(), 3),
            ],
            5,
        );
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(arg, diag) };
    };
    // SAFETY: forwarded contract.
    let ws = match unsafe { workspace(ws) } {
        Ok(w) => w,
        // SAFETY: `diag` NULL or writable.
        Err(st) => return unsafe { refuse(st, 7, f64::NAN, diag) },
    };
    let Some(needed) = n_omegas.checked_mul(n_headings) else {
        // SAFETY: `diag` NULL or writable.
        return unsafe { fail(Error::invalid(Field::Count, n_omegas as f64), |_| 4, diag) };
    };
    // SAFETY: forwarded contract; `SsmlpHydrodynamics` has the layout of `Hydrodynamics`.
    let out = match unsafe {
        bulk_output(
            out.cast::<Hydrodynamics>(),
            capacity,
            out_len,
            needed,
            8,
            diag,
        )
    } {
        Ok(o) => o,
        Err(st) => return st,
    };
    let hull = core_hull(h);
    // The record: strips[i_station · n_omegas + i_omega], forces[… · n_headings + i_heading].
    let (ls, lf) = SweepRecord::lengths(hull.stations().len(), n_omegas, n_headings);
    let rec = match record {
        None => None,
        Some(a) => {
            // SAFETY: forwarded contract; the layouts are the core's (asserted above).
            let parts = unsafe {
                record_output(
                    a.strips.cast::<StripRecord>(),
                    a.strips_capacity,
                    ls,
                    11,
                    diag,
                )
                .and_then(|st| {
                    record_output(a.forces.cast::<[C64; 4]>(), a.forces_capacity, lf, 13, diag)
                        .map(|f| (st, f))
                })
            };
            match parts {
                Ok(p) => Some(p),
                Err(st) => {
                    out.fill(Hydrodynamics::ZERO);
                    return st;
                }
            }
        }
    };
    let mut buf = [PLACEHOLDER; MAX_CONTACTS];
    let arg = |f: Field| match f {
        Field::Frequency => 3,
        Field::Heading => 5,
        f => condition_arg(f),
    };
    let r = condition(hull, c, &mut buf).and_then(|cond| match rec {
        None => dynamics::hydrodynamics_sweep(&cond, om, mu, ws, out),
        Some((strips, forces)) => {
            let mut record = SweepRecord { strips, forces };
            let r = dynamics::hydrodynamics_sweep_recorded(&cond, om, mu, ws, out, &mut record);
            if r.is_err() {
                record.strips.fill(StripRecord::default());
                record.forces.fill([C64::new(0.0, 0.0); 4]);
            }
            r
        }
    });
    match r {
        // SAFETY: `diag` NULL or writable.
        Ok(()) => unsafe { succeed(diag) },
        Err(e) => {
            out.fill(Hydrodynamics::ZERO);
            // SAFETY: as above.
            unsafe { fail(e, arg, diag) }
        }
    }
}

/// [`ssmlp_wave_hydrodynamics`] that also keeps, per station, what the sectional loads need
/// (`strips`, `forces`, lengths from [`ssmlp_wave_record_lengths`]), so that
/// [`ssmlp_wave_loads_recorded`] computes the loads without solving any section again (the
/// loads then cost about 2 % of the sweep instead of a second sweep). Filled in place; on
/// failure every output holds zeros.
///
/// # Safety
/// As [`ssmlp_wave_hydrodynamics`]; `strips`, `forces` NULL or valid for their capacities of
/// writes and overlapping no input or output.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_hydro_recorded(
    hull: *const SsmlpHull,
    cond: *const SsmlpCondition,
    omegas_rad_s: *const f64,
    n_omegas: usize,
    headings_rad: *const f64,
    n_headings: usize,
    ws: *mut SsmlpWaveWorkspace,
    out: *mut SsmlpHydrodynamics,
    capacity: usize,
    out_len: *mut usize,
    strips: *mut SsmlpStripRecord,
    strips_capacity: usize,
    forces: *mut SsmlpStationForce,
    forces_capacity: usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(hull, 1),
                ptr::arg(cond, 2),
                ptr::arg(omegas_rad_s, 3),
                ptr::arg(headings_rad, 5),
                ptr::arg(ws, 7),
                ptr::arg(out, 8),
                ptr::arg(out_len, 10),
                ptr::arg(strips, 11),
                ptr::arg(forces, 13),
                ptr::arg(diag, 15),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            diag,
            &[
                ptr::count::<f64>(n_omegas, 0..=usize::MAX, 4),
                ptr::count::<f64>(n_headings, 0..=usize::MAX, 6),
                ptr::count::<SsmlpHydrodynamics>(capacity, 0..=usize::MAX, 9),
                ptr::count::<SsmlpStripRecord>(strips_capacity, 0..=usize::MAX, 12),
                ptr::count::<SsmlpStationForce>(forces_capacity, 0..=usize::MAX, 14),
            ],
        )
    } {
        return s;
    }
    let record = RecordArgs {
        strips,
        strips_capacity,
        forces,
        forces_capacity,
    };
    // SAFETY: forwarded contract.
    unsafe {
        hydrodynamics_into(
            hull,
            cond,
            omegas_rad_s,
            n_omegas,
            headings_rad,
            n_headings,
            ws,
            out,
            capacity,
            out_len,
            Some(record),
            diag,
        )
    }
}

/// Responses (motions at R, contact forces) for every entry of `hydro` (from
/// [`ssmlp_wave_hydrodynamics`] on the same hull, drafts and R): `out[i]` at frequency
/// `omegas_rad_s[i / n_headings]`. The condition's soils, embedments and reactions may differ
/// from those the hydrodynamics were computed with (reuse across soils). Filled in place; on
/// failure the output holds zeros.
///
/// # Safety
/// `hull`, `cond` NULL or readable; `omegas_rad_s` NULL or valid for `n_omegas` reads;
/// `hydro` NULL or valid for `n_omegas·n_headings` reads; `out` NULL or valid for `capacity`
/// writes and overlapping no input; `out_len`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_responses(
    hull: *const SsmlpHull,
    cond: *const SsmlpCondition,
    omegas_rad_s: *const f64,
    n_omegas: usize,
    n_headings: usize,
    hydro: *const SsmlpHydrodynamics,
    out: *mut SsmlpResponse,
    capacity: usize,
    out_len: *mut usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(hull, 1),
                ptr::arg(cond, 2),
                ptr::arg(omegas_rad_s, 3),
                ptr::arg(hydro, 6),
                ptr::arg(out, 7),
                ptr::arg(out_len, 9),
                ptr::arg(diag, 10),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            diag,
            &[
                ptr::count::<f64>(n_omegas, 0..=usize::MAX, 4),
                ptr::count::<SsmlpHydrodynamics>(n_headings, 0..=usize::MAX, 5),
                ptr::count::<SsmlpResponse>(capacity, 0..=usize::MAX, 8),
            ],
        )
    } {
        return s;
    }
    let Some(needed) = n_omegas.checked_mul(n_headings) else {
        // SAFETY: `diag` NULL or writable.
        return unsafe { fail(Error::invalid(Field::Count, n_omegas as f64), |_| 5, diag) };
    };
    // SAFETY: forwarded contract; `SsmlpHydrodynamics` has the layout of `Hydrodynamics`.
    let (h, c, om, hy) = unsafe {
        (
            hull.as_ref(),
            cond.as_ref(),
            ptr::slice(omegas_rad_s, n_omegas),
            ptr::slice(hydro.cast::<Hydrodynamics>(), needed),
        )
    };
    let (Some(h), Some(c), Some(om), Some(hy)) = (h, c, om, hy) else {
        let arg = first_null(
            &[
                (hull.is_null(), 1),
                (cond.is_null(), 2),
                (omegas_rad_s.is_null(), 3),
            ],
            6,
        );
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(arg, diag) };
    };
    // SAFETY: forwarded contract; `SsmlpResponse` has the layout of `Response`.
    let out =
        match unsafe { bulk_output(out.cast::<Response>(), capacity, out_len, needed, 7, diag) } {
            Ok(o) => o,
            Err(st) => return st,
        };
    let hull = core_hull(h);
    let mut buf = [PLACEHOLDER; MAX_CONTACTS];
    let arg = |f: Field| match f {
        Field::Frequency => 3,
        Field::MatrixEntry | Field::RightHandSide => 6,
        f => condition_arg(f),
    };
    let r = condition(hull, c, &mut buf).and_then(|cond| {
        // One factored system per frequency for its headings; on an error, the frequency's
        // cases one by one, to name the case that failed.
        let nh = n_headings.max(1);
        for (io, (hs, os)) in hy.chunks(nh).zip(out.chunks_mut(nh)).enumerate() {
            let w = om.get(io).copied().unwrap_or(f64::NAN);
            if dynamics::solve_headings(&cond, w, hs, os).is_err() {
                for (j, (hd, o)) in hs.iter().zip(os.iter_mut()).enumerate() {
                    *o = dynamics::solve_with(&cond, w, hd).map_err(|e| e.at_index(io * nh + j))?;
                }
            }
        }
        Ok(())
    });
    match r {
        // SAFETY: `diag` NULL or writable.
        Ok(()) => unsafe { succeed(diag) },
        Err(e) => {
            out.fill(ZERO_RESPONSE);
            // SAFETY: as above.
            unsafe { fail(e, arg, diag) }
        }
    }
}

const ZERO_RESPONSE: Response = Response {
    reserved: 0,
    motion: [C64::new(0.0, 0.0); 6],
    contact_force: [[C64::new(0.0, 0.0); 6]; MAX_CONTACTS],
    n_contacts: 0,
    rcond: 0.0,
};

/// A response handed in: every motion, contact force and the rcond finite.
fn response_check(r: &Response) -> ssmlp_core::Result<()> {
    let values = r
        .motion
        .iter()
        .chain(r.contact_force.iter().flatten())
        .flat_map(|z| [z.re, z.im])
        .chain([r.rcond]);
    for (i, v) in values.enumerate() {
        if !v.is_finite() {
            return Err(Error::Invalid {
                field: Field::Motion,
                index: i as u32,
                value: v,
            });
        }
    }
    Ok(())
}

/// The motion of the point (x in the hull's datum, y to port, z above the baseline) for the
/// response `resp` of `cond` (e.g. the centre of gravity): 6 complex amplitudes to `out`.
///
/// # Safety
/// Inputs NULL or readable; `out` NULL or valid for 6 writes.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_motion_at(
    hull: *const SsmlpHull,
    cond: *const SsmlpCondition,
    resp: *const SsmlpResponse,
    x_m: f64,
    y_m: f64,
    z_m: f64,
    out: *mut SsmlpComplex,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[
                ptr::arg(hull, 1),
                ptr::arg(cond, 2),
                ptr::arg(resp, 3),
                ptr::arg(out, 7),
            ],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let (Some(h), Some(c), Some(r)) = (unsafe { (hull.as_ref(), cond.as_ref(), resp.as_ref()) })
    else {
        return SsmlpStatus::NullArgument;
    };
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    let mut buf = [PLACEHOLDER; MAX_CONTACTS];
    let cond = condition(hull, c, &mut buf);
    let response = Response::from(r);
    let point = |v: f64| ssmlp_core::error::finite(Field::MotionPoint, v).map(drop);
    if let Some((_, err)) = first_invalid([
        (1, hull.validate()),
        (2, cond.and_then(|c| dynamics::validate(&c))),
        (3, response_check(&response)),
        (4, point(x_m)),
        (5, point(y_m)),
        (6, point(z_m)),
    ]) {
        return status_of(err);
    }
    match cond {
        Ok(cond) => {
            let m = response.motion_at(&cond, x_m, y_m, z_m);
            if !m.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
                // A point so far away that its lever arm overflows the motion.
                return SsmlpStatus::InvalidMotionPoint;
            }
            for (i, v) in m.iter().enumerate() {
                // SAFETY: valid for 6 writes.
                unsafe { out.add(i).write((*v).into()) };
            }
            SsmlpStatus::Ok
        }
        // SAFETY: no diagnostics.
        Err(e) => unsafe { fail(e, condition_arg, core::ptr::null_mut()) },
    }
}

/// Sectional loads for every entry of a sweep (hydrodynamics and responses of the same grid),
/// moments about the axis `axis_z_m` above the baseline: `out[i_omega * n_headings +
/// i_heading]`. Each section is prepared once for the grid. Filled in place; on failure the
/// output holds zeros.
///
/// # Safety
/// `hull`, `loading`, `cond` NULL or readable; arrays NULL or valid for their counts
/// (`hydro`, `responses`: `n_omegas·n_headings`); `ws` an initialised workspace not used
/// concurrently; `out` NULL or valid for `capacity` writes and overlapping no input;
/// `out_len`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_loads(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    cond: *const SsmlpCondition,
    omegas_rad_s: *const f64,
    n_omegas: usize,
    headings_rad: *const f64,
    n_headings: usize,
    hydro: *const SsmlpHydrodynamics,
    responses: *const SsmlpResponse,
    axis_z_m: f64,
    ws: *mut SsmlpWaveWorkspace,
    out: *mut SsmlpSectionalLoads,
    capacity: usize,
    out_len: *mut usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(hull, 1),
                ptr::arg(loading, 2),
                ptr::arg(cond, 3),
                ptr::arg(omegas_rad_s, 4),
                ptr::arg(headings_rad, 6),
                ptr::arg(hydro, 8),
                ptr::arg(responses, 9),
                ptr::arg(ws, 11),
                ptr::arg(out, 12),
                ptr::arg(out_len, 14),
                ptr::arg(diag, 15),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            diag,
            &[
                ptr::count::<f64>(n_omegas, 0..=usize::MAX, 5),
                ptr::count::<f64>(n_headings, 0..=usize::MAX, 7),
                ptr::count::<SsmlpSectionalLoads>(capacity, 0..=usize::MAX, 13),
            ],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    unsafe {
        loads_into(
            hull,
            loading,
            cond,
            omegas_rad_s,
            n_omegas,
            headings_rad,
            n_headings,
            hydro,
            responses,
            axis_z_m,
            LoadSource::Solve(ws),
            out,
            capacity,
            out_len,
            diag,
        )
    }
}

/// [`ssmlp_wave_loads`] from the record of [`ssmlp_wave_hydro_recorded`] on the same
/// hull, drafts, R and grid: no section is prepared or solved (no workspace needed).
/// `strips` and `forces` hold exactly the lengths of [`ssmlp_wave_record_lengths`]. Filled in
/// place; on failure the output holds zeros.
///
/// # Safety
/// `hull`, `loading`, `cond` NULL or readable; arrays NULL or valid for their counts
/// (`hydro`, `responses`: `n_omegas·n_headings`; `strips`: `n_strips`; `forces`:
/// `n_forces`); `out` NULL or valid for `capacity` writes and overlapping no input;
/// `out_len`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_loads_recorded(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    cond: *const SsmlpCondition,
    omegas_rad_s: *const f64,
    n_omegas: usize,
    headings_rad: *const f64,
    n_headings: usize,
    hydro: *const SsmlpHydrodynamics,
    responses: *const SsmlpResponse,
    strips: *const SsmlpStripRecord,
    n_strips: usize,
    forces: *const SsmlpStationForce,
    n_forces: usize,
    axis_z_m: f64,
    out: *mut SsmlpSectionalLoads,
    capacity: usize,
    out_len: *mut usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(hull, 1),
                ptr::arg(loading, 2),
                ptr::arg(cond, 3),
                ptr::arg(omegas_rad_s, 4),
                ptr::arg(headings_rad, 6),
                ptr::arg(hydro, 8),
                ptr::arg(responses, 9),
                ptr::arg(strips, 10),
                ptr::arg(forces, 12),
                ptr::arg(out, 15),
                ptr::arg(out_len, 17),
                ptr::arg(diag, 18),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            diag,
            &[
                ptr::count::<f64>(n_omegas, 0..=usize::MAX, 5),
                ptr::count::<f64>(n_headings, 0..=usize::MAX, 7),
                ptr::count::<SsmlpStripRecord>(n_strips, 0..=usize::MAX, 11),
                ptr::count::<SsmlpStationForce>(n_forces, 0..=usize::MAX, 13),
                ptr::count::<SsmlpSectionalLoads>(capacity, 0..=usize::MAX, 16),
            ],
        )
    } {
        return s;
    }
    let source = LoadSource::Record {
        strips,
        n_strips,
        forces,
        n_forces,
    };
    // SAFETY: forwarded contract.
    unsafe {
        loads_into(
            hull,
            loading,
            cond,
            omegas_rad_s,
            n_omegas,
            headings_rad,
            n_headings,
            hydro,
            responses,
            axis_z_m,
            source,
            out,
            capacity,
            out_len,
            diag,
        )
    }
}

/// Where the sectional loads' strips come from: solved again in the workspace, or a record.
enum LoadSource {
    /// Prepare and solve every section again (argument 11 the workspace).
    Solve(*mut SsmlpWaveWorkspace),
    /// A recorded sweep's strips and forces (arguments 10–13).
    Record {
        strips: *const SsmlpStripRecord,
        n_strips: usize,
        forces: *const SsmlpStationForce,
        n_forces: usize,
    },
}

/// The checked form of a [`LoadSource`].
enum Engine<'a> {
    Solve(&'a mut Workspace),
    Record(&'a [StripRecord], &'a [[C64; 4]]),
}

/// The engine of [`ssmlp_wave_loads`] and [`ssmlp_wave_loads_recorded`], which share their
/// first nine arguments and `axis_z_m`; the argument positions reported for the outputs and
/// for `source` are each entry point's own.
///
/// # Safety
/// As [`ssmlp_wave_loads`] for the shared arguments; `source` as its entry point says.
#[allow(clippy::too_many_arguments)]
unsafe fn loads_into(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    cond: *const SsmlpCondition,
    omegas_rad_s: *const f64,
    n_omegas: usize,
    headings_rad: *const f64,
    n_headings: usize,
    hydro: *const SsmlpHydrodynamics,
    responses: *const SsmlpResponse,
    axis_z_m: f64,
    source: LoadSource,
    out: *mut SsmlpSectionalLoads,
    capacity: usize,
    out_len: *mut usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    let recorded = matches!(source, LoadSource::Record { .. });
    let Some(needed) = n_omegas.checked_mul(n_headings) else {
        // SAFETY: `diag` NULL or writable.
        return unsafe { fail(Error::invalid(Field::Count, n_omegas as f64), |_| 5, diag) };
    };
    // SAFETY: forwarded contract; layouts asserted above.
    let parts = unsafe {
        (
            hull.as_ref(),
            loading.as_ref(),
            cond.as_ref(),
            ptr::slice(omegas_rad_s, n_omegas),
            ptr::slice(headings_rad, n_headings),
            ptr::slice(hydro.cast::<Hydrodynamics>(), needed),
            ptr::slice(responses.cast::<Response>(), needed),
        )
    };
    // The record's slices (always present for the solving path).
    let (record, strips_null) = match source {
        LoadSource::Solve(_) => (Some(None), false),
        LoadSource::Record {
            strips,
            n_strips,
            forces,
            n_forces,
        } => {
            // SAFETY: forwarded contract; layouts asserted above.
            let r = unsafe {
                ptr::slice(strips.cast::<StripRecord>(), n_strips)
                    .zip(ptr::slice(forces.cast::<[C64; 4]>(), n_forces))
            };
            (r.map(Some), strips.is_null())
        }
    };
    let (Some(h), Some(l), Some(c), Some(om), Some(mu), Some(hy), Some(rs), Some(record)) = (
        parts.0, parts.1, parts.2, parts.3, parts.4, parts.5, parts.6, record,
    ) else {
        let arg = first_null(
            &[
                (hull.is_null(), 1),
                (loading.is_null(), 2),
                (cond.is_null(), 3),
                (omegas_rad_s.is_null(), 4),
                (headings_rad.is_null(), 6),
                (hydro.is_null(), 8),
                (responses.is_null(), 9),
                (strips_null, 10),
            ],
            if recorded { 12 } else { 9 },
        );
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(arg, diag) };
    };
    let engine = match (source, record) {
        // SAFETY: forwarded contract.
        (LoadSource::Solve(ws), _) => match unsafe { workspace(ws) } {
            Ok(w) => Engine::Solve(w),
            // SAFETY: `diag` NULL or writable.
            Err(st) => return unsafe { refuse(st, 11, f64::NAN, diag) },
        },
        (LoadSource::Record { .. }, Some((st, fo))) => Engine::Record(st, fo),
        // SAFETY: `diag` NULL or writable (a record's slices are always present, see above).
        (LoadSource::Record { .. }, None) => return unsafe { null_arg(12, diag) },
    };
    // SAFETY: forwarded contract; `SsmlpSectionalLoads` has the layout of `SectionalLoads`.
    let out = match unsafe {
        bulk_output(
            out.cast::<SectionalLoads>(),
            capacity,
            out_len,
            needed,
            if recorded { 15 } else { 12 },
            diag,
        )
    } {
        Ok(o) => o,
        Err(status) => return status,
    };
    let hull = core_hull(h);
    let loading: Loading = l.into();
    let mut buf = [PLACEHOLDER; MAX_CONTACTS];
    let checked_cond = condition(hull, c, &mut buf).and_then(|c| dynamics::validate(&c));
    let hydro_ok = hy.iter().enumerate().try_for_each(|(i, h)| {
        let values = h
            .added_mass
            .iter()
            .chain(h.damping.iter())
            .flatten()
            .copied();
        let forces = h.exciting.iter().flat_map(|z| [z.re, z.im]);
        ssmlp_core::error::all_finite(values.chain(forces), Field::MatrixEntry, i as f64)
            .map_err(|_| Error::invalid(Field::MatrixEntry, i as f64).at_index(i))
    });
    let responses_ok = rs
        .iter()
        .enumerate()
        .try_for_each(|(i, r)| response_check(r).map_err(|e| e.at_index(i)));
    if let Some((k, err)) = first_invalid([
        (1, hull.validate()),
        (2, loading.validate(hull)),
        (3, checked_cond),
        (8, hydro_ok),
        (9, responses_ok),
    ]) {
        out.fill(SectionalLoads::ZERO);
        // SAFETY: `diag` NULL or writable.
        return unsafe { fail(err, |_| k, diag) };
    }
    let r = match engine {
        Engine::Solve(ws) => condition(hull, c, &mut buf)
            .and_then(|cond| {
                wave_loads::sectional_loads_sweep(
                    &cond, &loading, om, mu, hy, rs, axis_z_m, ws, out,
                )
            })
            .map_err(|e| (e, 0)),
        Engine::Record(st, fo) => {
            // The record's lengths are checked first: a record of another grid is argument 11
            // or 13.
            let (ls, lf) = SweepRecord::lengths(hull.stations().len(), n_omegas, n_headings);
            if st.len() != ls {
                Err((Error::invalid(Field::Count, st.len() as f64), 11))
            } else if fo.len() != lf {
                Err((Error::invalid(Field::Count, fo.len() as f64), 13))
            } else {
                condition(hull, c, &mut buf)
                    .and_then(|cond| {
                        wave_loads::sectional_loads_recorded(
                            &cond, &loading, om, mu, hy, rs, st, fo, axis_z_m, out,
                        )
                    })
                    .map_err(|e| (e, 0))
            }
        }
    };
    let arg = |f: Field| match f {
        Field::Mass | Field::CentreOfGravity => 2,
        Field::Frequency => 4,
        Field::Heading => 6,
        Field::Count => 8,
        Field::ReferencePoint => 3,
        // axis_z_m: the 10th argument of ssmlp_wave_loads, the 14th of the recorded variant.
        Field::LoadAxis if recorded => 14,
        Field::LoadAxis => 10,
        f => condition_arg(f) + 1,
    };
    match r {
        // SAFETY: `diag` NULL or writable.
        Ok(()) => unsafe { succeed(diag) },
        Err((e, at)) => {
            out.fill(SectionalLoads::ZERO);
            // SAFETY: as above.
            unsafe { fail(e, |f| if at > 0 { at } else { arg(f) }, diag) }
        }
    }
}

/// The core spectrum of a C one (`table_*`: the table of `SSMLP_SPECTRUM_TABULATED`).
fn spectrum<'a>(
    s: &SsmlpSpectrum,
    table_omega: &'a [f64],
    table_density: &'a [f64],
) -> ssmlp_core::Result<Spectrum<'a>> {
    let sp = match s.kind {
        SSMLP_SPECTRUM_BRETSCHNEIDER => Spectrum::Bretschneider {
            hs_m: s.hs_m,
            tp_s: s.period_s,
        },
        SSMLP_SPECTRUM_BRETSCHNEIDER_TZ => Spectrum::BretschneiderTz {
            hs_m: s.hs_m,
            tz_s: s.period_s,
        },
        SSMLP_SPECTRUM_ITTC => Spectrum::Ittc {
            hs_m: s.hs_m,
            t1_s: s.period_s,
        },
        SSMLP_SPECTRUM_ONE_PARAMETER => Spectrum::OneParameter { hs_m: s.hs_m },
        SSMLP_SPECTRUM_PIERSON_MOSKOWITZ => Spectrum::PiersonMoskowitz {
            wind_speed_m_s: s.wind_speed_m_s,
        },
        SSMLP_SPECTRUM_JONSWAP => Spectrum::Jonswap {
            hs_m: s.hs_m,
            tp_s: s.period_s,
            gamma: s.gamma,
        },
        SSMLP_SPECTRUM_TABULATED => Spectrum::Tabulated {
            omega: table_omega,
            density: table_density,
        },
        k => return Err(Error::invalid(Field::SpectrumKind, k as f64)),
    };
    sp.validate()?;
    Ok(sp)
}

fn statistic(code: i32) -> ssmlp_core::Result<Statistic> {
    match code {
        SSMLP_STATISTIC_SIGNIFICANT => Ok(Statistic::Significant),
        SSMLP_STATISTIC_MOST_PROBABLE_MAX => Ok(Statistic::MostProbableMaximum),
        SSMLP_STATISTIC_EXPECTED_MAX => Ok(Statistic::ExpectedMaximum),
        k => Err(Error::invalid(Field::StatisticKind, k as f64)),
    }
}

/// Spectral density of `spectrum` at `omega_rad_s` (m²·s/rad). `table_omega`,
/// `table_density` (`table_len` each) are used by `SSMLP_SPECTRUM_TABULATED` only ((NULL, 0)
/// otherwise).
///
/// # Safety
/// `spectrum` NULL or readable; tables NULL or valid for `table_len` reads; `out` NULL or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_spectrum_density(
    spectrum_in: *const SsmlpSpectrum,
    table_omega: *const f64,
    table_density: *const f64,
    table_len: usize,
    omega_rad_s: f64,
    gravity_m_s2: f64,
    out: *mut f64,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[
                ptr::arg(spectrum_in, 1),
                ptr::arg(table_omega, 2),
                ptr::arg(table_density, 3),
                ptr::arg(out, 7),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            core::ptr::null_mut(),
            &[ptr::count::<f64>(table_len, 0..=usize::MAX, 4)],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe {
        (
            spectrum_in.as_ref(),
            ptr::slice(table_omega, table_len),
            ptr::slice(table_density, table_len),
        )
    };
    let (Some(s), Some(tw), Some(td)) = parts else {
        return SsmlpStatus::NullArgument;
    };
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let r = spectrum(s, tw, td).and_then(|sp| {
        ssmlp_core::error::finite(Field::Frequency, omega_rad_s)?;
        ssmlp_core::error::positive(Field::Gravity, gravity_m_s2)?;
        sp.checked_density(omega_rad_s, gravity_m_s2)
    });
    finish(r, out, core::ptr::null_mut(), |_| 1)
}

/// Short-term statistics of a response with amplitude operator `rao_amplitude[i]` at
/// `omegas_rad_s[i]` (`n` each, ω strictly increasing) in the sea `spectrum` over a storm of
/// `duration_s` (hydro.md §9: trapezoidal moments of |RAO|² S on the RAO's grid).
///
/// # Safety
/// Arrays NULL or valid for their counts; `spectrum` NULL or readable; `out`, `diag` NULL or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_response_statistics(
    omegas_rad_s: *const f64,
    rao_amplitude: *const f64,
    n: usize,
    spectrum_in: *const SsmlpSpectrum,
    table_omega: *const f64,
    table_density: *const f64,
    table_len: usize,
    gravity_m_s2: f64,
    duration_s: f64,
    out: *mut SsmlpStatistics,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(omegas_rad_s, 1),
                ptr::arg(rao_amplitude, 2),
                ptr::arg(spectrum_in, 4),
                ptr::arg(table_omega, 5),
                ptr::arg(table_density, 6),
                ptr::arg(out, 10),
                ptr::arg(diag, 11),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            diag,
            &[
                ptr::count::<f64>(n, 0..=usize::MAX, 3),
                ptr::count::<f64>(table_len, 0..=usize::MAX, 7),
            ],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe {
        (
            ptr::slice(omegas_rad_s, n),
            ptr::slice(rao_amplitude, n),
            spectrum_in.as_ref(),
            ptr::slice(table_omega, table_len),
            ptr::slice(table_density, table_len),
        )
    };
    let (Some(om), Some(ra), Some(s), Some(tw), Some(td)) = parts else {
        let arg = first_null(
            &[
                (omegas_rad_s.is_null(), 1),
                (rao_amplitude.is_null(), 2),
                (spectrum_in.is_null(), 4),
                (table_omega.is_null(), 5),
            ],
            6,
        );
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(arg, diag) };
    };
    if out.is_null() {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(10, diag) };
    }
    let r = spectrum(s, tw, td).and_then(|sp| {
        spectra::response_statistics(om, ra, &sp, gravity_m_s2, duration_s).map(Into::into)
    });
    let arg = |f: Field| match f {
        Field::Frequency | Field::Count => 1,
        Field::ResponseAmplitude => 2,
        Field::Gravity => 8,
        Field::Duration => 9,
        Field::SpectrumTable => 5,
        _ => 4,
    };
    finish(r, out, diag, arg)
}

/// The significant wave height (m) at which the total `still_water ± statistic` of a
/// response first reaches `design` (its sign says sagging or hogging), for the sea family of
/// `spectrum` scaled in Hs (the one-parameter spectrum moves its period with Hs; the others
/// keep theirs), searched up to `hs_max_m`. `*found` = 1 and `*hs_m` set when reached
/// (0 when the still-water value alone exceeds it); `*found` = 0 when not reached.
///
/// # Safety
/// Arrays NULL or valid for `n` reads; `spectrum` NULL or readable; `hs_m`, `found`, `diag`
/// NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_hs_at_design(
    omegas_rad_s: *const f64,
    rao_amplitude: *const f64,
    n: usize,
    spectrum_in: *const SsmlpSpectrum,
    gravity_m_s2: f64,
    duration_s: f64,
    statistic_kind: i32,
    still_water: f64,
    design: f64,
    hs_max_m: f64,
    hs_m: *mut f64,
    found: *mut u32,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(omegas_rad_s, 1),
                ptr::arg(rao_amplitude, 2),
                ptr::arg(spectrum_in, 4),
                ptr::arg(hs_m, 11),
                ptr::arg(found, 12),
                ptr::arg(diag, 13),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe { ptr::counts(diag, &[ptr::count::<f64>(n, 0..=usize::MAX, 3)]) } {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe {
        (
            ptr::slice(omegas_rad_s, n),
            ptr::slice(rao_amplitude, n),
            spectrum_in.as_ref(),
        )
    };
    let (Some(om), Some(ra), Some(s)) = parts else {
        let arg = first_null(
            &[(omegas_rad_s.is_null(), 1), (rao_amplitude.is_null(), 2)],
            4,
        );
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(arg, diag) };
    };
    if hs_m.is_null() || found.is_null() {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(if hs_m.is_null() { 11 } else { 12 }, diag) };
    }
    // The spectrum's own fields (its Hs among them) are argument 4.
    let sp = match spectrum(s, &[], &[]) {
        Ok(sp) => sp,
        // SAFETY: `diag` NULL or writable.
        Err(e) => return unsafe { fail(e, |_| 4, diag) },
    };
    let r = statistic(statistic_kind).and_then(|which| {
        spectra::hs_at_design(
            om,
            ra,
            &sp,
            gravity_m_s2,
            duration_s,
            which,
            still_water,
            design,
            hs_max_m,
        )
    });
    match r {
        Ok(v) => {
            // SAFETY: non-NULL, writable.
            unsafe {
                found.write(u32::from(v.is_some()));
                if let Some(h) = v {
                    hs_m.write(h);
                }
                succeed(diag)
            }
        }
        // SAFETY: `diag` NULL or writable.
        Err(e) => unsafe {
            fail(
                e,
                |f| match f {
                    Field::Frequency => 1,
                    Field::ResponseAmplitude => 2,
                    Field::Count => 3,
                    Field::Gravity => 5,
                    Field::Duration => 6,
                    Field::StatisticKind => 7,
                    Field::StillWaterValue => 8,
                    Field::DesignValue => 9,
                    Field::WaveHeight => 10,
                    _ => 4,
                },
                diag,
            )
        },
    }
}

//! The ship in waves through the C ABI (hydrodynamics.md §4–5, §8–9): condition →
//! hydrodynamics → responses → sectional loads → statistics.
//!
//! The strip-theory stage needs a large scratch area, `SsmlpWaveWorkspace`, which the caller
//! owns (static storage or the heap; it is too large for most thread stacks) and initialises
//! once with `ssmlp_wave_workspace_init`. Hydrodynamics are computed once per condition and
//! frequency × heading grid and reused by the responses (across soils and reactions) and the
//! loads.

use crate::diag::{finish, Diag};
use crate::ptr;
use crate::section::SsmlpEnvironment;
use crate::soil::SsmlpSoil;
use crate::statics::{core_hull, equilibrium_from, SsmlpEquilibrium, SsmlpHull, SsmlpLoading};
use crate::status::{first_invalid, SsmlpStatus};
use crate::types::{SsmlpComplex, SsmlpDiagnostics};
use ssmlp_core::conventions::Vec3;
use ssmlp_core::dynamics::{
    self, Condition, Contact, Hydrodynamics, Response, RigidBody, Seabed, SectionMethod,
    StripRecord, SweepRecord, Workspace, MAX_CONTACTS,
};
use ssmlp_core::hull::{Hull, MAX_STATIONS};
use ssmlp_core::linalg::{Vec6, C64};
use ssmlp_core::loading::Loading;
use ssmlp_core::section::close_fit::CloseFitWorkspace;
use ssmlp_core::soil::{ContactPatch, Soil};
use ssmlp_core::strips::LewisWorkspace;
use ssmlp_core::wave_loads::{self, SectionalLoads};
use ssmlp_core::{Error, Field};

/// Most contacts of a condition (two pinnacles).
pub const SSMLP_MAX_CONTACTS: usize = 2;
const _: () = assert!(SSMLP_MAX_CONTACTS == MAX_CONTACTS);

/// Size of the wave workspace in 64-bit words (`sizeof(SsmlpWaveWorkspace)` is 8 more
/// bytes: the initialisation tag). Exactly the workspace of a 64-bit target; 32-bit targets
/// (smaller `usize` fields) use a little less of it, so the C struct is the same everywhere.
pub const SSMLP_WAVE_WORKSPACE_WORDS: usize = 443652;
const _: () = assert!(SSMLP_WAVE_WORKSPACE_WORDS * 8 >= core::mem::size_of::<WaveScratch>());
#[cfg(target_pointer_width = "64")]
const _: () = assert!(SSMLP_WAVE_WORKSPACE_WORDS * 8 == core::mem::size_of::<WaveScratch>());
const _: () = assert!(core::mem::align_of::<WaveScratch>() <= 8);

/// What an `SsmlpWaveWorkspace` holds: the scratch of both section methods.
pub(crate) struct WaveScratch {
    lewis: LewisWorkspace,
    close_fit: CloseFitWorkspace,
}

impl WaveScratch {
    /// The core's view of it.
    pub(crate) fn view(&mut self) -> Workspace<'_> {
        Workspace::new(&mut self.lewis, &mut self.close_fit)
    }
}

/// Tag of an initialised workspace ("SSMLPWS1").
const WORKSPACE_TAG: u64 = 0x5353_4d4c_5057_5331;

/// Caller-owned scratch of the wave stage (about 400 kB). Initialise once with
/// `ssmlp_wave_workspace_init`; one per thread; never shared between concurrent calls.
#[repr(C)]
pub struct SsmlpWaveWorkspace {
    /// Set by `ssmlp_wave_workspace_init`.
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
    /// Multipoles per section (0: the default; Lewis sections).
    pub n_multipoles: u32,
    /// How the sections are solved: `SSMLP_SECTIONS_CLOSE_FIT` (the builders' choice) or
    /// `SSMLP_SECTIONS_LEWIS` (deep water only).
    pub sections: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// The contacts.
    pub contacts: [SsmlpContact; SSMLP_MAX_CONTACTS],
    /// x of the reference point R (hull datum), m; R is on the waterline there...
    pub reference_x_m: f64,
    /// ... raised by this much, m (0: the paper's choice).
    pub reference_height_m: f64,
    /// Viscous roll damping, fraction of critical (0: off).
    pub roll_damping_fraction: f64,
    /// The smallest keel gap a close-fit section is solved with, m (0: 5 % of the station's
    /// draft); a station with less water under its keel uses it and is flagged
    /// (`SSMLP_SECTION_FLAG_MIN_GAP`).
    pub min_gap_m: f64,
    /// Aft end of a shelf the keel rests on (hull datum), m: over the shelf the depth is the
    /// keel's (so the smallest gap applies). Set both ends for a shelf or penetrable shelf
    /// grounding (the scenario's contact ends); equal ends (the builders' 0, 0): no shelf.
    pub shelf_aft_x_m: f64,
    /// Forward end of the shelf, m.
    pub shelf_fwd_x_m: f64,
}

/// Sections by the close-fit hybrid method on the stations' own offsets, in each station's
/// depth (docs/finite-depth.md).
pub const SSMLP_SECTIONS_CLOSE_FIT: u32 = 0;
/// Sections by the paper's Lewis forms and multipoles: deep water only.
pub const SSMLP_SECTIONS_LEWIS: u32 = 1;
const _: () = assert!(SSMLP_SECTIONS_CLOSE_FIT == SectionMethod::CloseFit as u32);
const _: () = assert!(SSMLP_SECTIONS_LEWIS == SectionMethod::Lewis as u32);

/// The section method of a C code.
fn section_method(code: u32) -> ssmlp_core::Result<SectionMethod> {
    match code {
        SSMLP_SECTIONS_CLOSE_FIT => Ok(SectionMethod::CloseFit),
        SSMLP_SECTIONS_LEWIS => Ok(SectionMethod::Lewis),
        _ => Err(Error::invalid(Field::SectionMethod, code as f64)),
    }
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

/// Sectional loads at every station, per unit wave amplitude (hydrodynamics.md §8): vertical shear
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
/// recorded sweep keeps them for the sectional loads (`ssmlp_wave_hydro_recorded`).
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

/// Stations of `SsmlpSectionalLoads` (= `SSMLP_MAX_STATIONS`).
pub const SSMLP_MAX_STATIONS_LOADS: usize = 64;
const _: () = assert!(SSMLP_MAX_STATIONS_LOADS == MAX_STATIONS);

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

/// Filler of the contact buffers before the condition's contacts are copied in.
pub(crate) const PLACEHOLDER: Contact = Contact {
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
pub(crate) fn condition<'a>(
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
        sections: section_method(c.sections)?,
        seabed: Seabed {
            shelf_aft_x_m: c.shelf_aft_x_m,
            shelf_fwd_x_m: c.shelf_fwd_x_m,
            min_gap_m: c.min_gap_m,
        },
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
        sections: SSMLP_SECTIONS_CLOSE_FIT,
        reserved: 0,
        contacts: [contact; SSMLP_MAX_CONTACTS],
        reference_x_m: 0.0,
        reference_height_m: 0.0,
        roll_damping_fraction: 0.0,
        min_gap_m: 0.0,
        shelf_aft_x_m: 0.0,
        shelf_fwd_x_m: 0.0,
    }
}

/// Which of the (hull, condition) arguments at `hull`, `cond` holds a field: the hull's
/// geometry is the hull's, everything else the condition's.
pub(crate) fn condition_field(f: Field, hull: u32, cond: u32) -> u32 {
    match f {
        Field::StationPosition
        | Field::OffsetHeight
        | Field::HalfBreadth
        | Field::Perpendiculars
        | Field::Length => hull,
        _ => cond,
    }
}

/// The positions of the arguments the two hydrodynamics entry points share (the same
/// names in both).
struct SweepAt {
    hull: u32,
    cond: u32,
    omegas_rad_s: u32,
    headings_rad: u32,
    n_headings: u32,
    ws: u32,
    out: [u32; 3],
}

/// The `SweepAt` of the calling entry point, from its `at` module.
macro_rules! sweep_at {
    () => {
        SweepAt {
            hull: at::hull,
            cond: at::cond,
            omegas_rad_s: at::omegas_rad_s,
            headings_rad: at::headings_rad,
            n_headings: at::n_headings,
            ws: at::ws,
            out: [at::out, at::capacity, at::out_len],
        }
    };
}

/// The positions of the arguments the two loads entry points share (the same names in
/// both).
struct LoadsAt {
    hull: u32,
    loading: u32,
    cond: u32,
    omegas_rad_s: u32,
    n_omegas: u32,
    headings_rad: u32,
    n_headings: u32,
    hydro: u32,
    responses: u32,
    axis_z_m: u32,
    out: [u32; 3],
}

/// The `LoadsAt` of the calling entry point, from its `at` module.
macro_rules! loads_at {
    () => {
        LoadsAt {
            hull: at::hull,
            loading: at::loading,
            cond: at::cond,
            omegas_rad_s: at::omegas_rad_s,
            n_omegas: at::n_omegas,
            headings_rad: at::headings_rad,
            n_headings: at::n_headings,
            hydro: at::hydro,
            responses: at::responses,
            axis_z_m: at::axis_z_m,
            out: [at::out, at::capacity, at::out_len],
        }
    };
}

/// Initialise a caller-owned wave workspace. `abi_major` = `SSMLP_ABI_VERSION_MAJOR` and
/// `size` = `sizeof(SsmlpWaveWorkspace)` as compiled; a mismatch is
/// `SSMLP_STATUS_VERSION_MISMATCH`.
///
/// Pointers: `ws` NULL or valid for writes of `size` bytes, 8-byte aligned.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_workspace_init(
    abi_major: u32,
    size: usize,
    ws: *mut SsmlpWaveWorkspace,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(abi_major, size, ws, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(ws), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if ws.is_null() {
        return diag.null(at::ws);
    }
    let layout = crate::version::check_layout::<SsmlpWaveWorkspace>;
    if let Err(s) = layout(diag, abi_major, at::abi_major, size, at::size) {
        return s;
    }
    // SAFETY: `ws` is valid for writes of the whole struct; `opaque` is 8-aligned and at least
    // the size of a `WaveScratch` (asserted above), whose alignment is ≤ 8. Both its parts are
    // plain numbers (f64, usize, u32 in arrays and structs), `bool`s and fieldless enums whose
    // first variant is 0, so all-zero bytes are a valid value: `LewisWorkspace::EMPTY` and an
    // empty close-fit workspace. Zeroing in place, not writing the 2.7 MB constant, keeps it
    // off the stack.
    unsafe {
        core::ptr::addr_of_mut!((*ws).opaque).write_bytes(0, 1);
        core::ptr::addr_of_mut!((*ws).tag).write(WORKSPACE_TAG);
    }
    diag.succeed()
}

/// The initialised workspace behind `ws`: `NULL_ARGUMENT` for NULL, `INVALID_ARGUMENT` when
/// `ssmlp_wave_workspace_init` has not tagged it.
///
/// Pointers: `ws` NULL or valid for reads and writes of one `SsmlpWaveWorkspace`, not aliased.
pub(crate) unsafe fn workspace<'a>(
    ws: *mut SsmlpWaveWorkspace,
) -> Result<&'a mut WaveScratch, SsmlpStatus> {
    if ws.is_null() {
        return Err(SsmlpStatus::NullArgument);
    }
    // SAFETY: readable per the contract.
    let tag = unsafe { core::ptr::addr_of!((*ws).tag).read() };
    if tag != WORKSPACE_TAG {
        return Err(SsmlpStatus::InvalidArgument);
    }
    // SAFETY: tagged, so `ssmlp_wave_workspace_init` wrote a valid `WaveScratch` there; size
    // and alignment asserted; exclusive per the contract.
    Ok(unsafe { &mut *core::ptr::addr_of_mut!((*ws).opaque).cast::<WaveScratch>() })
}

/// A free-floating condition of the loading at drafts `draft_aft_m`, `draft_fwd_m` (e.g. the
/// free-floating equilibrium): its rigid body, no contacts, R on the waterline at the LCG.
///
/// Pointers: inputs NULL or readable; `out`, `diag` NULL or writable.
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
    positions!(hull, loading, env, draft_aft_m, draft_fwd_m, out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe {
        ptr::enter(
            diag,
            &[arg!(hull), arg!(loading), arg!(env), arg!(out), arg!(diag)],
        )
    } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let parts = unsafe { (hull.as_ref(), loading.as_ref(), ptr::read(env)) };
    let (Some(h), Some(l), Some(e)) = parts else {
        return diag.null(null!(hull, loading, env).unwrap_or(0));
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let hull = core_hull(h);
    let loading: Loading = l.into();
    let env: ssmlp_core::environment::Environment = e.into();
    if let Some((k, err)) = first_invalid([
        (at::hull, hull.validate()),
        (at::loading, loading.validate(hull)),
        (at::env, env.validate()),
        (
            at::draft_aft_m,
            ssmlp_core::error::finite(Field::Draft, draft_aft_m).map(drop),
        ),
        (
            at::draft_fwd_m,
            ssmlp_core::error::finite(Field::Draft, draft_fwd_m).map(drop),
        ),
    ]) {
        return diag.fail(err, |_| k);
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
        Field::Mass | Field::CentreOfGravity => at::loading,
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => at::env,
        Field::Draft => at::draft_aft_m,
        _ => at::hull,
    };
    // SAFETY: `out` is non-NULL and writable.
    unsafe { finish(r, out, diag, arg) }
}

/// The grounded condition of an equilibrium (from `ssmlp_ground_equilibrium`) on `soil`:
/// the loading's rigid body, the equilibrium's waterline, one contact over the contact
/// patch carrying the reaction (two pinnacles: one square patch at each with its lever-rule
/// share), R on the waterline above the centre of ground reaction (the paper's choice).
///
/// Pointers: inputs NULL or readable; `out`, `diag` NULL or writable.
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
    positions!(hull, loading, env, equilibrium, soil, out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe {
        ptr::enter(
            diag,
            &[
                arg!(hull),
                arg!(loading),
                arg!(env),
                arg!(equilibrium),
                arg!(soil),
                arg!(out),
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
            ptr::read(env),
            equilibrium.as_ref(),
            ptr::read(soil),
        )
    };
    let (Some(h), Some(l), Some(e), Some(q), Some(s)) = parts else {
        return diag.null(null!(hull, loading, env, equilibrium, soil).unwrap_or(0));
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let hull = core_hull(h);
    let loading: Loading = l.into();
    let eq = equilibrium_from(q, hull);
    let soil = Soil::from(s);
    let env: ssmlp_core::environment::Environment = e.into();
    if let Some((k, err)) = first_invalid([
        (at::hull, hull.validate()),
        (at::loading, loading.validate(hull)),
        (at::env, env.validate()),
        (at::equilibrium, eq.validate()),
        (at::soil, soil.validate()),
    ]) {
        return diag.fail(err, |_| k);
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
        Field::Mass | Field::CentreOfGravity => at::loading,
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => at::env,
        Field::SoilShearModulus
        | Field::SoilPoissonRatio
        | Field::SoilDensity
        | Field::SoilHystereticDamping => at::soil,
        Field::StationPosition
        | Field::OffsetHeight
        | Field::HalfBreadth
        | Field::Perpendiculars
        | Field::Length => at::hull,
        _ => at::equilibrium,
    };
    // SAFETY: `out` is non-NULL and writable.
    unsafe { finish(r, out, diag, arg) }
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

/// The caller's bulk output buffer as a slice of the core's own type `T` (layouts asserted
/// above): NULL `out` or `out_len` refused, `*out_len = needed`, and a `capacity` below
/// `needed` refused as `SSMLP_STATUS_BUFFER_TOO_SMALL`; `at` = the positions of `out`,
/// `capacity` and `out_len`.
///
/// Pointers: `out` NULL or valid for `capacity` writes of `T` and overlapping no input; `out_len` NULL
/// or writable.
unsafe fn bulk_output<'a, T>(
    out: *mut T,
    capacity: usize,
    out_len: *mut usize,
    needed: usize,
    at: [u32; 3],
    diag: Diag,
) -> Result<&'a mut [T], SsmlpStatus> {
    let [at_out, at_capacity, at_out_len] = at;
    if out.is_null() || out_len.is_null() {
        return Err(diag.null(if out.is_null() { at_out } else { at_out_len }));
    }
    // SAFETY: `out_len` non-NULL and writable.
    unsafe { out_len.write(needed) };
    if capacity < needed {
        return Err(diag.refuse(SsmlpStatus::BufferTooSmall, at_capacity, needed as f64));
    }
    // SAFETY: valid for `needed` ≤ `capacity` writes, no overlap (the contract).
    Ok(unsafe { core::slice::from_raw_parts_mut(out, needed) })
}

/// A caller's record buffer (no length output): NULL refused, a `capacity` below `needed`
/// refused as `SSMLP_STATUS_BUFFER_TOO_SMALL`; `at` = the positions of the buffer and its
/// capacity.
///
/// Pointers: `buf` NULL or valid for `capacity` writes of `T` and overlapping no input.
unsafe fn record_output<'a, T>(
    buf: *mut T,
    capacity: usize,
    needed: usize,
    at: [u32; 2],
    diag: Diag,
) -> Result<&'a mut [T], SsmlpStatus> {
    let [at_buf, at_capacity] = at;
    if buf.is_null() {
        return Err(diag.null(at_buf));
    }
    if capacity < needed {
        return Err(diag.refuse(SsmlpStatus::BufferTooSmall, at_capacity, needed as f64));
    }
    // SAFETY: valid for `needed` ≤ `capacity` writes, no overlap (the contract).
    Ok(unsafe { core::slice::from_raw_parts_mut(buf, needed) })
}

/// The lengths of the record buffers of `ssmlp_wave_hydro_recorded` for a hull of
/// `n_stations` stations on a grid of `n_omegas` × `n_headings`: `*strips_len` strip
/// records (`n_stations · n_omegas`) and `*forces_len` station forces (`· n_headings`).
///
/// Pointers: `strips_len`, `forces_len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_record_lengths(
    n_stations: usize,
    n_omegas: usize,
    n_headings: usize,
    strips_len: *mut usize,
    forces_len: *mut usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(n_stations, n_omegas, n_headings, strips_len, forces_len, diag);
    let args = [arg!(strips_len), arg!(forces_len), arg!(diag)];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Some(k) = null!(strips_len, forces_len) {
        return diag.null(k);
    }
    let (ls, lf) = SweepRecord::lengths(n_stations, n_omegas, n_headings);
    if n_stations > MAX_STATIONS {
        return diag.refuse(SsmlpStatus::InvalidCount, at::n_stations, n_stations as f64);
    }
    if lf == usize::MAX {
        // The grid's product overflows: the last count is the one that does it.
        let k = if n_headings > 1 {
            at::n_headings
        } else {
            at::n_omegas
        };
        return diag.refuse(SsmlpStatus::InvalidCount, k, lf as f64);
    }
    // SAFETY: both non-NULL and writable (the contract).
    unsafe {
        strips_len.write(ls);
        forces_len.write(lf);
    }
    diag.succeed()
}

/// Hydrodynamics of the condition for every frequency and heading:
/// `out[i_omega * n_headings + i_heading]`, `capacity` entries; `*out_len` = the number
/// needed (also on `SSMLP_STATUS_BUFFER_TOO_SMALL`). Headings in radians (180° head seas).
/// Each section is prepared once for the whole grid: pass every frequency in one call. The
/// bulk output is filled in place; on failure it holds zeros.
///
/// Pointers: `hull`, `cond` NULL or readable; `omegas_rad_s`, `headings_rad` NULL or valid for their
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
    positions!(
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
        diag
    );
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe {
        ptr::enter(
            diag,
            &[
                arg!(hull),
                arg!(cond),
                arg!(omegas_rad_s),
                arg!(headings_rad),
                arg!(ws),
                arg!(out),
                arg!(out_len),
                arg!(diag),
            ],
        )
    } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(
        diag,
        &[
            count!(f64, n_omegas, 0..=usize::MAX),
            count!(f64, n_headings, 0..=usize::MAX),
            count!(SsmlpHydrodynamics, capacity, 0..=usize::MAX),
        ],
    ) {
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
            sweep_at!(),
            diag,
        )
    }
}

/// The record buffers of `ssmlp_wave_hydro_recorded` as passed, with their positions.
struct RecordArgs {
    strips: *mut SsmlpStripRecord,
    strips_capacity: usize,
    forces: *mut SsmlpStationForce,
    forces_capacity: usize,
    at: [u32; 4],
}

/// `ssmlp_wave_hydrodynamics`, and with `record` also the per-station record.
///
/// Pointers: as `ssmlp_wave_hydro_recorded`.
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
    at: SweepAt,
    diag: Diag,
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
        let k = ptr::first_null(&[
            (hull.is_null(), at.hull),
            (cond.is_null(), at.cond),
            (omegas_rad_s.is_null(), at.omegas_rad_s),
        ]);
        return diag.null(k.unwrap_or(at.headings_rad));
    };
    // SAFETY: forwarded contract.
    let ws = match unsafe { workspace(ws) } {
        Ok(w) => w,
        Err(st) => return diag.refuse(st, at.ws, f64::NAN),
    };
    let Some(needed) = n_omegas.checked_mul(n_headings) else {
        return diag.refuse(SsmlpStatus::InvalidCount, at.n_headings, n_headings as f64);
    };
    // SAFETY: forwarded contract; `SsmlpHydrodynamics` has the layout of `Hydrodynamics`.
    let out = match unsafe {
        bulk_output(
            out.cast::<Hydrodynamics>(),
            capacity,
            out_len,
            needed,
            at.out,
            diag,
        )
    } {
        Ok(o) => o,
        Err(st) => return st,
    };
    let hull = core_hull(h);
    if let Err(e) = hull.validate() {
        out.fill(Hydrodynamics::ZERO);
        return diag.fail_at(e, at.hull);
    }
    // The record: strips[i_station · n_omegas + i_omega], forces[… · n_headings + i_heading].
    let (ls, lf) = SweepRecord::lengths(hull.stations().len(), n_omegas, n_headings);
    let rec = match record {
        None => None,
        Some(a) => {
            let [at_strips, at_strips_capacity, at_forces, at_forces_capacity] = a.at;
            // SAFETY: forwarded contract; the layouts are the core's (asserted above).
            let parts = unsafe {
                record_output(
                    a.strips.cast::<StripRecord>(),
                    a.strips_capacity,
                    ls,
                    [at_strips, at_strips_capacity],
                    diag,
                )
                .and_then(|st| {
                    record_output(
                        a.forces.cast::<[C64; 4]>(),
                        a.forces_capacity,
                        lf,
                        [at_forces, at_forces_capacity],
                        diag,
                    )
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
        Field::Frequency => at.omegas_rad_s,
        Field::Heading => at.headings_rad,
        f => condition_field(f, at.hull, at.cond),
    };
    let r = condition(hull, c, &mut buf).and_then(|cond| match rec {
        None => dynamics::hydrodynamics_sweep(&cond, om, mu, &mut ws.view(), out),
        Some((strips, forces)) => {
            let mut record = SweepRecord { strips, forces };
            let r = dynamics::hydrodynamics_sweep_recorded(
                &cond,
                om,
                mu,
                &mut ws.view(),
                out,
                &mut record,
            );
            if r.is_err() {
                record.strips.fill(StripRecord::default());
                record.forces.fill([C64::new(0.0, 0.0); 4]);
            }
            r
        }
    });
    match r {
        Ok(()) => diag.succeed(),
        Err(e) => {
            out.fill(Hydrodynamics::ZERO);
            diag.fail(e, arg)
        }
    }
}

/// `ssmlp_wave_hydrodynamics` that also keeps, per station, what the sectional loads need
/// (`strips`, `forces`, lengths from `ssmlp_wave_record_lengths`), so that
/// `ssmlp_wave_loads_recorded` computes the loads without solving any section again (the
/// loads then cost about 2 % of the sweep instead of a second sweep). Filled in place; on
/// failure every output holds zeros.
///
/// Pointers: as `ssmlp_wave_hydrodynamics`; `strips`, `forces` NULL or valid for their capacities of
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
    positions!(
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
        strips,
        strips_capacity,
        forces,
        forces_capacity,
        diag
    );
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe {
        ptr::enter(
            diag,
            &[
                arg!(hull),
                arg!(cond),
                arg!(omegas_rad_s),
                arg!(headings_rad),
                arg!(ws),
                arg!(out),
                arg!(out_len),
                arg!(strips),
                arg!(forces),
                arg!(diag),
            ],
        )
    } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(
        diag,
        &[
            count!(f64, n_omegas, 0..=usize::MAX),
            count!(f64, n_headings, 0..=usize::MAX),
            count!(SsmlpHydrodynamics, capacity, 0..=usize::MAX),
            count!(SsmlpStripRecord, strips_capacity, 0..=usize::MAX),
            count!(SsmlpStationForce, forces_capacity, 0..=usize::MAX),
        ],
    ) {
        return s;
    }
    let record = RecordArgs {
        strips,
        strips_capacity,
        forces,
        forces_capacity,
        at: [
            at::strips,
            at::strips_capacity,
            at::forces,
            at::forces_capacity,
        ],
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
            sweep_at!(),
            diag,
        )
    }
}

/// Responses (motions at R, contact forces) for every entry of `hydro` (from
/// `ssmlp_wave_hydrodynamics` on the same hull, drafts and R): `out[i]` at frequency
/// `omegas_rad_s[i / n_headings]`. The condition's soils, embedments and reactions may differ
/// from those the hydrodynamics were computed with (reuse across soils). Filled in place; on
/// failure the output holds zeros.
///
/// Pointers: `hull`, `cond` NULL or readable; `omegas_rad_s` NULL or valid for `n_omegas` reads;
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
    positions!(
        hull,
        cond,
        omegas_rad_s,
        n_omegas,
        n_headings,
        hydro,
        out,
        capacity,
        out_len,
        diag
    );
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe {
        ptr::enter(
            diag,
            &[
                arg!(hull),
                arg!(cond),
                arg!(omegas_rad_s),
                arg!(hydro),
                arg!(out),
                arg!(out_len),
                arg!(diag),
            ],
        )
    } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(
        diag,
        &[
            count!(f64, n_omegas, 0..=usize::MAX),
            count!(SsmlpHydrodynamics, n_headings, 0..=usize::MAX),
            count!(SsmlpResponse, capacity, 0..=usize::MAX),
        ],
    ) {
        return s;
    }
    let needed = n_omegas.checked_mul(n_headings);
    let Some(needed) = needed.filter(|&n| ptr::fits::<SsmlpHydrodynamics>(n)) else {
        return diag.refuse(SsmlpStatus::InvalidCount, at::n_headings, n_headings as f64);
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
        return diag.null(null!(hull, cond, omegas_rad_s, hydro).unwrap_or(0));
    };
    let at_out = [at::out, at::capacity, at::out_len];
    // SAFETY: forwarded contract; `SsmlpResponse` has the layout of `Response`.
    let out = match unsafe {
        bulk_output(
            out.cast::<Response>(),
            capacity,
            out_len,
            needed,
            at_out,
            diag,
        )
    } {
        Ok(o) => o,
        Err(st) => return st,
    };
    let hull = core_hull(h);
    if let Err(e) = hull.validate() {
        out.fill(ZERO_RESPONSE);
        return diag.fail_at(e, at::hull);
    }
    let mut buf = [PLACEHOLDER; MAX_CONTACTS];
    let arg = |f: Field| match f {
        Field::Frequency => at::omegas_rad_s,
        Field::MatrixEntry | Field::RightHandSide => at::hydro,
        f => condition_field(f, at::hull, at::cond),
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
        Ok(()) => diag.succeed(),
        Err(e) => {
            out.fill(ZERO_RESPONSE);
            diag.fail(e, arg)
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
/// Pointers: inputs NULL or readable; `out` NULL or valid for 6 writes; `diag` NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn ssmlp_wave_motion_at(
    hull: *const SsmlpHull,
    cond: *const SsmlpCondition,
    resp: *const SsmlpResponse,
    x_m: f64,
    y_m: f64,
    z_m: f64,
    out: *mut SsmlpComplex,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, cond, resp, x_m, y_m, z_m, out, diag);
    let args = [arg!(hull), arg!(cond), arg!(resp), arg!(out), arg!(diag)];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let (Some(h), Some(c), Some(r)) = (unsafe { (hull.as_ref(), cond.as_ref(), resp.as_ref()) })
    else {
        return diag.null(null!(hull, cond, resp).unwrap_or(0));
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let hull = core_hull(h);
    let mut buf = [PLACEHOLDER; MAX_CONTACTS];
    let cond = condition(hull, c, &mut buf);
    let response = Response::from(r);
    let point = |v: f64| ssmlp_core::error::finite(Field::MotionPoint, v).map(drop);
    if let Some((k, err)) = first_invalid([
        (at::hull, hull.validate()),
        (at::cond, cond.and_then(|c| dynamics::validate(&c))),
        (at::resp, response_check(&response)),
        (at::x_m, point(x_m)),
        (at::y_m, point(y_m)),
        (at::z_m, point(z_m)),
    ]) {
        return diag.fail_at(err, k);
    }
    match cond {
        Ok(cond) => {
            let m = response.motion_at(&cond, x_m, y_m, z_m);
            if !m.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
                // A point so far away that its lever arm overflows the motion.
                let far = [(x_m, at::x_m), (y_m, at::y_m), (z_m, at::z_m)]
                    .into_iter()
                    .fold((0.0f64, at::x_m), |a, (v, k)| {
                        if v.abs() > a.0 {
                            (v.abs(), k)
                        } else {
                            a
                        }
                    });
                return diag.refuse(SsmlpStatus::InvalidMotionPoint, far.1, far.0);
            }
            for (i, v) in m.iter().enumerate() {
                // SAFETY: valid for 6 writes.
                unsafe { out.add(i).write((*v).into()) };
            }
            diag.succeed()
        }
        Err(e) => diag.fail(e, |f| condition_field(f, at::hull, at::cond)),
    }
}

/// Sectional loads for every entry of a sweep (hydrodynamics and responses of the same grid),
/// moments about the axis `axis_z_m` above the baseline: `out[i_omega * n_headings +
/// i_heading]`. Each section is prepared once for the grid. Filled in place; on failure the
/// output holds zeros.
///
/// Pointers: `hull`, `loading`, `cond` NULL or readable; arrays NULL or valid for their counts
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
    positions!(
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
        ws,
        out,
        capacity,
        out_len,
        diag
    );
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe {
        ptr::enter(
            diag,
            &[
                arg!(hull),
                arg!(loading),
                arg!(cond),
                arg!(omegas_rad_s),
                arg!(headings_rad),
                arg!(hydro),
                arg!(responses),
                arg!(ws),
                arg!(out),
                arg!(out_len),
                arg!(diag),
            ],
        )
    } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(
        diag,
        &[
            count!(f64, n_omegas, 0..=usize::MAX),
            count!(f64, n_headings, 0..=usize::MAX),
            count!(SsmlpSectionalLoads, capacity, 0..=usize::MAX),
        ],
    ) {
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
            LoadSource::Solve(ws, at::ws),
            out,
            capacity,
            out_len,
            loads_at!(),
            diag,
        )
    }
}

/// `ssmlp_wave_loads` from the record of `ssmlp_wave_hydro_recorded` on the same
/// hull, drafts, R and grid: no section is prepared or solved (no workspace needed).
/// `strips` and `forces` hold exactly the lengths of `ssmlp_wave_record_lengths`. Filled in
/// place; on failure the output holds zeros.
///
/// Pointers: `hull`, `loading`, `cond` NULL or readable; arrays NULL or valid for their counts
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
    positions!(
        hull,
        loading,
        cond,
        omegas_rad_s,
        n_omegas,
        headings_rad,
        n_headings,
        hydro,
        responses,
        strips,
        n_strips,
        forces,
        n_forces,
        axis_z_m,
        out,
        capacity,
        out_len,
        diag
    );
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe {
        ptr::enter(
            diag,
            &[
                arg!(hull),
                arg!(loading),
                arg!(cond),
                arg!(omegas_rad_s),
                arg!(headings_rad),
                arg!(hydro),
                arg!(responses),
                arg!(strips),
                arg!(forces),
                arg!(out),
                arg!(out_len),
                arg!(diag),
            ],
        )
    } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(
        diag,
        &[
            count!(f64, n_omegas, 0..=usize::MAX),
            count!(f64, n_headings, 0..=usize::MAX),
            count!(SsmlpStripRecord, n_strips, 0..=usize::MAX),
            count!(SsmlpStationForce, n_forces, 0..=usize::MAX),
            count!(SsmlpSectionalLoads, capacity, 0..=usize::MAX),
        ],
    ) {
        return s;
    }
    let source = LoadSource::Record {
        strips,
        n_strips,
        forces,
        n_forces,
        at: [at::strips, at::n_strips, at::forces, at::n_forces],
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
            loads_at!(),
            diag,
        )
    }
}

/// Where the sectional loads' strips come from, with the positions of the arguments that
/// hold it: solved again in the workspace, or a record.
enum LoadSource {
    /// Prepare and solve every section again in the workspace.
    Solve(*mut SsmlpWaveWorkspace, u32),
    /// A recorded sweep's strips and forces.
    Record {
        strips: *const SsmlpStripRecord,
        n_strips: usize,
        forces: *const SsmlpStationForce,
        n_forces: usize,
        at: [u32; 4],
    },
}

/// The checked form of a `LoadSource`.
enum Engine<'a> {
    Solve(&'a mut WaveScratch),
    /// The record's strips and forces, and the positions of their lengths.
    Record(&'a [StripRecord], &'a [[C64; 4]], [u32; 2]),
}

/// The engine of `ssmlp_wave_loads` and `ssmlp_wave_loads_recorded`, which share their
/// first nine arguments and `axis_z_m`; the argument positions reported for the outputs and
/// for `source` are each entry point's own.
///
/// Pointers: as `ssmlp_wave_loads` for the shared arguments; `source` as its entry point says.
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
    at: LoadsAt,
    diag: Diag,
) -> SsmlpStatus {
    let needed = n_omegas.checked_mul(n_headings);
    let Some(needed) = needed.filter(|&n| ptr::fits::<SsmlpHydrodynamics>(n)) else {
        return diag.refuse(SsmlpStatus::InvalidCount, at.n_headings, n_headings as f64);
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
    let (Some(h), Some(l), Some(c), Some(om), Some(mu), Some(hy), Some(rs)) = parts else {
        let k = ptr::first_null(&[
            (hull.is_null(), at.hull),
            (loading.is_null(), at.loading),
            (cond.is_null(), at.cond),
            (omegas_rad_s.is_null(), at.omegas_rad_s),
            (headings_rad.is_null(), at.headings_rad),
            (hydro.is_null(), at.hydro),
        ]);
        return diag.null(k.unwrap_or(at.responses));
    };
    // Where the strips come from, checked (a record's slices are present or NULL).
    let engine = match source {
        // SAFETY: forwarded contract.
        LoadSource::Solve(ws, at_ws) => match unsafe { workspace(ws) } {
            Ok(w) => Engine::Solve(w),
            Err(st) => return diag.refuse(st, at_ws, f64::NAN),
        },
        LoadSource::Record {
            strips,
            n_strips,
            forces,
            n_forces,
            at: [at_strips, at_n_strips, at_forces, at_n_forces],
        } => {
            // SAFETY: forwarded contract; layouts asserted above.
            let r = unsafe {
                (
                    ptr::slice(strips.cast::<StripRecord>(), n_strips),
                    ptr::slice(forces.cast::<[C64; 4]>(), n_forces),
                )
            };
            let forces_ok = |fo: &[[C64; 4]]| {
                let values = fo.iter().flatten().flat_map(|z| [z.re, z.im]);
                ssmlp_core::error::all_finite(values, Field::SectionCoefficient, f64::NAN)
            };
            match r {
                (Some(st), Some(fo)) => {
                    let strips_ok = st
                        .iter()
                        .enumerate()
                        .try_for_each(|(i, s)| s.validate().map_err(|e| e.at_index(i)));
                    if let Some((k, e)) =
                        first_invalid([(at_strips, strips_ok), (at_forces, forces_ok(fo))])
                    {
                        return diag.fail_at(e, k);
                    }
                    Engine::Record(st, fo, [at_n_strips, at_n_forces])
                }
                (None, _) => return diag.null(at_strips),
                (_, None) => return diag.null(at_forces),
            }
        }
    };
    // SAFETY: forwarded contract; `SsmlpSectionalLoads` has the layout of `SectionalLoads`.
    let out = match unsafe {
        bulk_output(
            out.cast::<SectionalLoads>(),
            capacity,
            out_len,
            needed,
            at.out,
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
        (at.hull, hull.validate()),
        (at.loading, loading.validate(hull)),
        (at.cond, checked_cond),
        (at.hydro, hydro_ok),
        (at.responses, responses_ok),
        (
            at.axis_z_m,
            ssmlp_core::error::finite(Field::LoadAxis, axis_z_m).map(drop),
        ),
    ]) {
        out.fill(SectionalLoads::ZERO);
        return diag.fail_at(err, k);
    }
    let r = match engine {
        Engine::Solve(ws) => condition(hull, c, &mut buf)
            .and_then(|cond| {
                wave_loads::sectional_loads_sweep(
                    &cond,
                    &loading,
                    om,
                    mu,
                    hy,
                    rs,
                    axis_z_m,
                    &mut ws.view(),
                    out,
                )
            })
            .map_err(|e| (e, None)),
        Engine::Record(st, fo, [at_n_strips, at_n_forces]) => {
            // The record's lengths are checked first: a record of another grid is the
            // record's error.
            let (ls, lf) = SweepRecord::lengths(hull.stations().len(), n_omegas, n_headings);
            if st.len() != ls {
                Err((
                    Error::invalid(Field::Count, st.len() as f64),
                    Some(at_n_strips),
                ))
            } else if fo.len() != lf {
                Err((
                    Error::invalid(Field::Count, fo.len() as f64),
                    Some(at_n_forces),
                ))
            } else {
                condition(hull, c, &mut buf)
                    .and_then(|cond| {
                        wave_loads::sectional_loads_recorded(
                            &cond, &loading, om, mu, hy, rs, st, fo, axis_z_m, out,
                        )
                    })
                    .map_err(|e| (e, None))
            }
        }
    };
    let arg = |f: Field| match f {
        Field::Mass | Field::CentreOfGravity => at.loading,
        Field::Frequency => at.omegas_rad_s,
        Field::Heading => at.headings_rad,
        Field::Count => at.n_omegas,
        Field::ReferencePoint => at.cond,
        Field::LoadAxis => at.axis_z_m,
        f => condition_field(f, at.hull, at.cond),
    };
    match r {
        Ok(()) => diag.succeed(),
        Err((e, k)) => {
            out.fill(SectionalLoads::ZERO);
            match k {
                Some(k) => diag.fail_at(e, k),
                None => diag.fail(e, arg),
            }
        }
    }
}

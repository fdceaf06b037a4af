//! Section hydrodynamics through the C ABI (hydrodynamics.md §1–3, §6).

use crate::diag::Diag;
use crate::ptr;
use crate::status::SsmlpStatus;
use crate::types::SsmlpDiagnostics;
use ssmlp_core::environment::Environment;
use ssmlp_core::section::close_fit::{self, CloseFitWorkspace};
use ssmlp_core::section::{self, SectionCoefficients, SectionShape};
use ssmlp_core::Field;

/// The water: density, gravity, depth (0 = deep water, the only depth the hydrodynamics
/// support).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpEnvironment {
    /// Water density, kg/m³ (sea water 1025).
    pub water_density_kg_m3: f64,
    /// Gravitational acceleration, m/s² (9.80665).
    pub gravity_m_s2: f64,
    /// Water depth, m; 0 means deep water.
    pub water_depth_m: f64,
}

/// A grounded section as the strip theory sees it.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpSectionShape {
    /// Waterline beam, m.
    pub beam_m: f64,
    /// Draft, m.
    pub draft_m: f64,
    /// Immersed area, m².
    pub area_m2: f64,
}

/// 2-D added mass and damping per unit length, SI, ship axes (y to port, z up), roll about
/// the waterline point on the centre line.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpSectionCoefficients {
    /// Sway added mass, kg/m.
    pub a22: f64,
    /// Sway damping, kg/(m·s).
    pub b22: f64,
    /// Sway–roll added mass, kg.
    pub a24: f64,
    /// Sway–roll damping, kg/s.
    pub b24: f64,
    /// Roll added inertia, kg·m.
    pub a44: f64,
    /// Roll damping, kg·m/s.
    pub b44: f64,
    /// Heave added mass, kg/m.
    pub a33: f64,
    /// Heave damping, kg/(m·s).
    pub b33: f64,
    /// Area coefficient actually fitted (σ clipped into the Lewis range if needed).
    pub sigma_used: f64,
    /// `SSMLP_SECTION_FLAG_*`.
    pub flags: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// Largest energy-balance residual (see the Rust docs of `energy_residual`).
    pub energy_residual: f64,
}

/// The built-in checks of one solve (hydrodynamics.md §2.5), for callers who want them.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpSectionChecks {
    /// Heave energy residual b/(ρω|c0|²) − 1.
    pub residual_heave: f64,
    /// Sway energy residual.
    pub residual_sway: f64,
    /// Roll energy residual.
    pub residual_roll: f64,
    /// Reciprocity residual (a24 − a42)/max(|a24|, |a42|), 2-D frame.
    pub reciprocity_residual: f64,
    /// Radiated wave amplitude per unit heave amplitude.
    pub wave_ratio_heave: f64,
    /// Radiated wave amplitude per unit sway amplitude.
    pub wave_ratio_sway: f64,
    /// Radiated wave amplitude per unit roll amplitude (per radian).
    pub wave_ratio_roll: f64,
    /// ξ = ω²B/(2g).
    pub xi: f64,
    /// Multipoles used per problem (0 when dry or asymptotic).
    pub multipoles: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
}

/// Capacity: the largest number of multipoles per problem.
pub const SSMLP_MAX_MULTIPOLES: u32 = 60;
/// Default number of multipoles (used for `n_multipoles = 0`).
pub const SSMLP_DEFAULT_MULTIPOLES: u32 = 30;
const _: () = assert!(SSMLP_MAX_MULTIPOLES as usize == section::MAX_MULTIPOLES);
const _: () =
    assert!(SSMLP_DEFAULT_MULTIPOLES as usize == section::coefficients::DEFAULT_MULTIPOLES);

/// Flag: σ outside the Lewis range, clipped to just inside it.
pub const SSMLP_SECTION_FLAG_SIGMA_CLIPPED: u32 = 1;
/// Flag: concave bottom (deepest point off the centre line).
pub const SSMLP_SECTION_FLAG_CONCAVE_BOTTOM: u32 = 2;
/// Flag: tumblehome (widest point below the waterline).
pub const SSMLP_SECTION_FLAG_TUMBLEHOME: u32 = 4;
/// Flag: above the solver's range; infinite-frequency limit used (damping 0).
pub const SSMLP_SECTION_FLAG_ASYMPTOTE: u32 = 8;
/// Flag: no draft or no beam: all coefficients zero.
pub const SSMLP_SECTION_FLAG_NO_DRAFT: u32 = 16;
/// Flag: energy residual above 1e-3 (more multipoles would help).
pub const SSMLP_SECTION_FLAG_POOR_CONVERGENCE: u32 = 32;
/// Flag: less water under the keel than the smallest keel gap; solved with that gap.
pub const SSMLP_SECTION_FLAG_MIN_GAP: u32 = 64;
const _: () = assert!(SSMLP_SECTION_FLAG_SIGMA_CLIPPED == section::FLAG_SIGMA_CLIPPED);
const _: () = assert!(SSMLP_SECTION_FLAG_CONCAVE_BOTTOM == section::FLAG_CONCAVE_BOTTOM);
const _: () = assert!(SSMLP_SECTION_FLAG_TUMBLEHOME == section::FLAG_TUMBLEHOME);
const _: () = assert!(SSMLP_SECTION_FLAG_ASYMPTOTE == section::FLAG_ASYMPTOTE);
const _: () = assert!(SSMLP_SECTION_FLAG_NO_DRAFT == section::FLAG_NO_DRAFT);
const _: () = assert!(SSMLP_SECTION_FLAG_POOR_CONVERGENCE == section::FLAG_POOR_CONVERGENCE);
const _: () = assert!(SSMLP_SECTION_FLAG_MIN_GAP == section::FLAG_MIN_GAP);

impl From<SsmlpEnvironment> for Environment {
    fn from(e: SsmlpEnvironment) -> Self {
        Environment {
            water_density_kg_m3: e.water_density_kg_m3,
            gravity_m_s2: e.gravity_m_s2,
            water_depth_m: e.water_depth_m,
        }
    }
}

impl From<Environment> for SsmlpEnvironment {
    fn from(e: Environment) -> Self {
        SsmlpEnvironment {
            water_density_kg_m3: e.water_density_kg_m3,
            gravity_m_s2: e.gravity_m_s2,
            water_depth_m: e.water_depth_m,
        }
    }
}

impl From<SsmlpSectionShape> for SectionShape {
    fn from(s: SsmlpSectionShape) -> Self {
        SectionShape {
            beam_m: s.beam_m,
            draft_m: s.draft_m,
            area_m2: s.area_m2,
        }
    }
}

impl From<&SectionCoefficients> for SsmlpSectionCoefficients {
    fn from(c: &SectionCoefficients) -> Self {
        SsmlpSectionCoefficients {
            reserved: 0,
            a22: c.a22,
            b22: c.b22,
            a24: c.a24,
            b24: c.b24,
            a44: c.a44,
            b44: c.b44,
            a33: c.a33,
            b33: c.b33,
            sigma_used: c.sigma_used,
            flags: c.flags,
            energy_residual: c.energy_residual,
        }
    }
}

impl From<&SsmlpSectionCoefficients> for SectionCoefficients {
    fn from(c: &SsmlpSectionCoefficients) -> Self {
        SectionCoefficients {
            a22: c.a22,
            b22: c.b22,
            a24: c.a24,
            b24: c.b24,
            a44: c.a44,
            b44: c.b44,
            a33: c.a33,
            b33: c.b33,
            sigma_used: c.sigma_used,
            flags: c.flags,
            energy_residual: c.energy_residual,
            ..SectionCoefficients::default()
        }
    }
}

/// Fill `*out` with sea water (1025 kg/m³), standard gravity and deep water.
///
/// Pointers: `out` and `diag` must be NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_environment_default(
    out: *mut SsmlpEnvironment,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(out), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    // SAFETY: non-NULL and writable per the contract.
    unsafe { out.write(Environment::default().into()) };
    diag.succeed()
}

/// Added mass and damping of one section at `omega_rad_s` (> 0), deep water, by Lewis form
/// and Ursell–Tasai multipoles. `n_multipoles` 0 takes `SSMLP_DEFAULT_MULTIPOLES`; at most
/// `SSMLP_MAX_MULTIPOLES`. A section with no draft gives zeros and
/// `SSMLP_SECTION_FLAG_NO_DRAFT`; above the solver's range the infinite-frequency limit is
/// returned with `SSMLP_SECTION_FLAG_ASYMPTOTE`. Optional output (may be NULL): the
/// built-in checks of the solve.
///
/// Pointers: each pointer must be NULL or valid for one read (inputs) or write (outputs).
#[no_mangle]
pub unsafe extern "C" fn ssmlp_section_coefficients(
    env: *const SsmlpEnvironment,
    shape: *const SsmlpSectionShape,
    omega_rad_s: f64,
    n_multipoles: usize,
    out: *mut SsmlpSectionCoefficients,
    out_checks: *mut SsmlpSectionChecks,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(env, shape, omega_rad_s, n_multipoles, out, out_checks, diag);
    let args = [
        arg!(env),
        arg!(shape),
        arg!(out),
        arg!(out_checks),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: the inputs are NULL or readable per the contract.
    let (e, s) = match unsafe { (ptr::read(env), ptr::read(shape)) } {
        (Some(e), Some(s)) if !out.is_null() => (e, s),
        (None, _) => return diag.null(at::env),
        (_, None) => return diag.null(at::shape),
        _ => return diag.null(at::out),
    };
    let arg_of = |f: Field| match f {
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => at::env,
        Field::Frequency => at::omega_rad_s,
        Field::MultipoleCount => at::n_multipoles,
        _ => at::shape,
    };
    // A count beyond u32 is beyond SSMLP_MAX_MULTIPOLES: the core refuses the saturated value.
    let n = u32::try_from(n_multipoles).unwrap_or(u32::MAX);
    match section::section_coefficients(&e.into(), &s.into(), omega_rad_s, n) {
        Ok(c) => {
            let checks = SsmlpSectionChecks {
                reserved: 0,
                residual_heave: c.residual_heave,
                residual_sway: c.residual_sway,
                residual_roll: c.residual_roll,
                reciprocity_residual: c.reciprocity_residual,
                wave_ratio_heave: c.wave_ratio_heave,
                wave_ratio_sway: c.wave_ratio_sway,
                wave_ratio_roll: c.wave_ratio_roll,
                xi: c.xi,
                multipoles: c.multipoles,
            };
            // SAFETY: `out` non-NULL and writable; optional outputs NULL or writable.
            unsafe {
                out.write((&c).into());
                ptr::write_opt(out_checks, checks);
            }
            diag.succeed()
        }
        Err(err) => diag.fail(err, arg_of),
    }
}

/// Roll coefficients of `*input` moved to a point on the centre line `z_m` metres above the
/// waterline (hydrodynamics.md §2.4, ship signs): `a24' = a24 + z a22`, `a44' = a44 + 2 z a24 + z² a22`, and the
/// same for damping. `out` may equal `input`.
///
/// Pointers: `input` must be NULL or valid for one read, `out` and `diag` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_section_transfer_roll(
    input: *const SsmlpSectionCoefficients,
    z_m: f64,
    out: *mut SsmlpSectionCoefficients,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(input, z_m, out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(input), arg!(out), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: `input` is NULL or readable.
    let Some(c) = (unsafe { ptr::read(input) }) else {
        return diag.null(at::input);
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let arg_of = |f: Field| match f {
        Field::TransferPoint => at::z_m,
        _ => at::input,
    };
    match section::transfer_roll(&(&c).into(), z_m) {
        Ok(t) => {
            let mut r = SsmlpSectionCoefficients::from(&t);
            r.flags = c.flags;
            // SAFETY: non-NULL and writable; `c` was copied out before this write.
            unsafe { out.write(r) };
            diag.succeed()
        }
        Err(e) => diag.fail(e, arg_of),
    }
}

/// The hull's stations as the C caller passes them: positions and shapes, struct of arrays.
struct CStations<'a> {
    x: &'a [f64],
    shapes: &'a [SsmlpSectionShape],
}

impl ssmlp_core::surge::Stations for CStations<'_> {
    fn len(&self) -> usize {
        self.x.len().min(self.shapes.len())
    }
    fn station(&self, i: usize) -> ssmlp_core::surge::Station {
        match (self.x.get(i), self.shapes.get(i)) {
            (Some(x), Some(s)) => ssmlp_core::surge::Station {
                x_m: *x,
                shape: (*s).into(),
            },
            _ => ssmlp_core::surge::Station {
                x_m: f64::NAN,
                shape: SectionShape {
                    beam_m: 0.0,
                    draft_m: 0.0,
                    area_m2: 0.0,
                },
            },
        }
    }
}

/// Read the station arrays; `None` for NULL with a non-zero count.
///
/// Pointers: non-NULL pointers must be valid for `n` reads.
unsafe fn stations<'a>(
    x_m: *const f64,
    shapes: *const SsmlpSectionShape,
    n: usize,
) -> Option<CStations<'a>> {
    // SAFETY: forwarded contract.
    let (x, s) = unsafe { (ptr::slice(x_m, n)?, ptr::slice(shapes, n)?) };
    Some(CStations { x, shapes: s })
}

/// Söding's surge added mass `2.7 ρ ∇^{5/3} / L²` (hydrodynamics.md §3), kg.
///
/// Pointers: `out_kg` and `diag` must be NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_surge_added_mass(
    water_density_kg_m3: f64,
    volume_m3: f64,
    length_m: f64,
    out_kg: *mut f64,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(water_density_kg_m3, volume_m3, length_m, out_kg, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(out_kg), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if out_kg.is_null() {
        return diag.null(at::out_kg);
    }
    let arg_of = |f: Field| match f {
        Field::WaterDensity => at::water_density_kg_m3,
        Field::Volume => at::volume_m3,
        _ => at::length_m,
    };
    match ssmlp_core::surge::soding_added_mass(water_density_kg_m3, volume_m3, length_m) {
        Ok(a) => {
            // SAFETY: non-NULL, writable.
            unsafe { out_kg.write(a) };
            diag.succeed()
        }
        Err(e) => diag.fail(e, arg_of),
    }
}

/// The stations of a surge call, or the status that refuses them.
///
/// Pointers: as `stations`.
unsafe fn surge_stations<'a>(
    diag: Diag,
    x_m: *const f64,
    shapes: *const SsmlpSectionShape,
    n_stations: usize,
    at: [u32; 3],
) -> Result<CStations<'a>, SsmlpStatus> {
    let [at_x, at_shapes, at_n] = at;
    ptr::counts(
        diag,
        &[ptr::count::<SsmlpSectionShape>(
            n_stations,
            2..=crate::statics::SSMLP_MAX_STATIONS,
            at_n,
        )],
    )?;
    // SAFETY: forwarded contract.
    unsafe { stations(x_m, shapes, n_stations) }
        .ok_or_else(|| diag.null(if x_m.is_null() { at_x } else { at_shapes }))
}

/// The Froude–Krylov surge exciting force per unit wave amplitude (N/m, complex, phase
/// relative to the crest at x = 0) at heading `heading_rad` (µ: 0 following, π head seas),
/// from `n_stations` stations at `x_m[i]` (strictly increasing) with sections `shapes[i]`.
///
/// Pointers: `env` NULL or readable; `x_m`, `shapes` NULL or valid for `n_stations` reads; `out` NULL
/// or writable; `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_surge_excitation(
    env: *const SsmlpEnvironment,
    x_m: *const f64,
    shapes: *const SsmlpSectionShape,
    n_stations: usize,
    omega_rad_s: f64,
    heading_rad: f64,
    out: *mut crate::types::SsmlpComplex,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        env,
        x_m,
        shapes,
        n_stations,
        omega_rad_s,
        heading_rad,
        out,
        diag
    );
    let args = [arg!(env), arg!(x_m), arg!(shapes), arg!(out), arg!(diag)];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contracts.
    let Some(e) = (unsafe { ptr::read(env) }) else {
        return diag.null(at::env);
    };
    let positions = [at::x_m, at::shapes, at::n_stations];
    // SAFETY: forwarded contract.
    let st = match unsafe { surge_stations(diag, x_m, shapes, n_stations, positions) } {
        Ok(st) => st,
        Err(s) => return s,
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let arg_of = |f: Field| match f {
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => at::env,
        Field::StationPosition => at::x_m,
        Field::Frequency => at::omega_rad_s,
        Field::Heading => at::heading_rad,
        _ => at::shapes,
    };
    if let Err(e) = ssmlp_core::error::finite(Field::Heading, heading_rad) {
        return diag.fail_at(e, at::heading_rad);
    }
    match ssmlp_core::surge::surge_exciting_force(&e.into(), &st, omega_rad_s, heading_rad) {
        Ok(x) => {
            // SAFETY: non-NULL, writable.
            unsafe { out.write(x.into()) };
            diag.succeed()
        }
        Err(err) => diag.fail(err, arg_of),
    }
}

/// Surge radiation damping by the Haskind relation on the Froude–Krylov surge force
/// (hydrodynamics.md §3), kg/s, from the same station arrays as `ssmlp_surge_excitation`.
///
/// Pointers: as `ssmlp_surge_excitation`.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_surge_damping(
    env: *const SsmlpEnvironment,
    x_m: *const f64,
    shapes: *const SsmlpSectionShape,
    n_stations: usize,
    omega_rad_s: f64,
    out_kg_s: *mut f64,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(env, x_m, shapes, n_stations, omega_rad_s, out_kg_s, diag);
    let args = [
        arg!(env),
        arg!(x_m),
        arg!(shapes),
        arg!(out_kg_s),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contracts.
    let Some(e) = (unsafe { ptr::read(env) }) else {
        return diag.null(at::env);
    };
    let positions = [at::x_m, at::shapes, at::n_stations];
    // SAFETY: forwarded contract.
    let st = match unsafe { surge_stations(diag, x_m, shapes, n_stations, positions) } {
        Ok(st) => st,
        Err(s) => return s,
    };
    if out_kg_s.is_null() {
        return diag.null(at::out_kg_s);
    }
    let arg_of = |f: Field| match f {
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => at::env,
        Field::StationPosition => at::x_m,
        Field::Frequency => at::omega_rad_s,
        _ => at::shapes,
    };
    match ssmlp_core::surge::haskind_surge_damping(&e.into(), &st, omega_rad_s) {
        Ok(b) => {
            // SAFETY: non-NULL, writable.
            unsafe { out_kg_s.write(b) };
            diag.succeed()
        }
        Err(err) => diag.fail(err, arg_of),
    }
}

/// Words of the opaque part of `SsmlpSectionWorkspace`.
pub const SSMLP_SECTION_WORKSPACE_WORDS: usize = 387024;
const _: () =
    assert!(SSMLP_SECTION_WORKSPACE_WORDS * 8 >= core::mem::size_of::<CloseFitWorkspace>());
#[cfg(target_pointer_width = "64")]
const _: () =
    assert!(SSMLP_SECTION_WORKSPACE_WORDS * 8 == core::mem::size_of::<CloseFitWorkspace>());
const _: () = assert!(core::mem::align_of::<CloseFitWorkspace>() <= 8);

/// Tag of an initialised section workspace ("SSMLPCF1").
const SECTION_WORKSPACE_TAG: u64 = 0x5353_4d4c_5043_4631;

// SAFETY: `body` is `opaque`, 8-aligned, at least the size of a `CloseFitWorkspace` whose
// alignment is ≤ 8 (asserted above), after the tag. That workspace is plain numbers, `bool`s
// and fieldless enums whose first variant is 0, so all-zero bytes are a valid value: an empty
// workspace (nothing prepared).
unsafe impl crate::workspace::Tagged for SsmlpSectionWorkspace {
    type Inner = CloseFitWorkspace;
    const TAG: u64 = SECTION_WORKSPACE_TAG;
    unsafe fn tag(ws: *mut Self) -> *mut u64 {
        // SAFETY: a place of `*ws`, not read.
        unsafe { core::ptr::addr_of_mut!((*ws).tag) }
    }
    unsafe fn body(ws: *mut Self) -> *mut CloseFitWorkspace {
        // SAFETY: a place of `*ws`, not read.
        unsafe { core::ptr::addr_of_mut!((*ws).opaque).cast() }
    }
}

/// Caller-owned memory of the close-fit section solver (`SSMLP_SECTION_WORKSPACE_WORDS` words: give it static or heap
/// storage, never the stack). Initialise once with `ssmlp_section_workspace_init`; one per
/// thread; it keeps the last section's frequency-independent work, so solving one section at
/// many frequencies in a row costs one preparation.
#[repr(C)]
pub struct SsmlpSectionWorkspace {
    /// Set by `ssmlp_section_workspace_init`.
    pub tag: u64,
    /// Opaque.
    pub opaque: [u64; SSMLP_SECTION_WORKSPACE_WORDS],
}

/// A section by its own offsets: `n_points` half-breadths `y_m[i]` at heights `z_m[i]` above
/// the keel (keel first, heights non-decreasing, up to `SSMLP_MAX_OFFSETS`), cut at the
/// draft `draft_m` (points above it are ignored; the half-breadth on the waterline is
/// interpolated).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpSectionOffsets {
    /// Draft, m above the keel.
    pub draft_m: f64,
    /// Points used.
    pub n_points: usize,
    /// Half-breadths, m.
    pub y_m: [f64; crate::statics::SSMLP_MAX_OFFSETS],
    /// Heights above the keel, m.
    pub z_m: [f64; crate::statics::SSMLP_MAX_OFFSETS],
}

/// Initialise a caller-owned section workspace. `abi_major` = `SSMLP_ABI_VERSION_MAJOR` and
/// `size` = `sizeof(SsmlpSectionWorkspace)` as compiled; a mismatch is
/// `SSMLP_STATUS_VERSION_MISMATCH`.
///
/// Pointers: `ws` NULL or valid for writes of `size` bytes, 8-byte aligned; `diag` NULL or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_section_workspace_init(
    abi_major: u32,
    size: usize,
    ws: *mut SsmlpSectionWorkspace,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(abi_major, size, ws, diag);
    // SAFETY: the contract of this function is `init`'s.
    unsafe { crate::workspace::init(abi_major, size, ws, diag, init_at!()) }
}

/// Added mass and damping of one section given by its own offsets, at `omega_rad_s` (> 0),
/// by the close-fit hybrid boundary-element method in water of depth `env->water_depth_m`
/// (0 = deep; otherwise more than the draft): sway, heave and roll about the waterline point
/// and the sway–roll coupling, per unit length (see docs/finite-depth.md). `out->flags` is 0;
/// `out->sigma_used` is the section's area coefficient; `out->energy_residual` the largest
/// relative difference between the damping from the pressure and from the radiated waves.
/// A section with B/T below 0.1 or a height that goes down again is refused.
///
/// Pointers: `env`, `half` NULL or readable; `ws` NULL or an initialised section workspace
/// not used concurrently; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_section_close_fit(
    env: *const SsmlpEnvironment,
    half: *const SsmlpSectionOffsets,
    omega_rad_s: f64,
    ws: *mut SsmlpSectionWorkspace,
    out: *mut SsmlpSectionCoefficients,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(env, half, omega_rad_s, ws, out, diag);
    let args = [arg!(env), arg!(half), arg!(ws), arg!(out), arg!(diag)];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: the inputs are NULL or readable per the contract.
    let (e, o) = match unsafe { (ptr::read(env), ptr::read(half)) } {
        (Some(e), Some(o)) => (e, o),
        _ => return diag.null(null!(env, half).unwrap_or(0)),
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    // SAFETY: NULL or an initialised workspace, exclusive, per the contract.
    let w = match unsafe { crate::workspace::get(ws) } {
        Ok(w) => w,
        Err(SsmlpStatus::NullArgument) => return diag.null(at::ws),
        Err(s) => return diag.refuse(s, at::ws, f64::NAN),
    };
    let env: Environment = e.into();
    if let Err(err) = env.validate() {
        return diag.fail_at(err, at::env);
    }
    if let Err(err) = ssmlp_core::error::positive(Field::Frequency, omega_rad_s) {
        return diag.fail_at(err, at::omega_rad_s);
    }
    let n = o.n_points;
    if !(2..=crate::statics::SSMLP_MAX_OFFSETS).contains(&n) {
        return diag.refuse(SsmlpStatus::InvalidCount, at::half, n as f64);
    }
    let (mut y, mut z) = ([0.0; close_fit::MAX_POINTS], [0.0; close_fit::MAX_POINTS]);
    let (hy, hz) = (o.y_m.get(..n).unwrap_or(&[]), o.z_m.get(..n).unwrap_or(&[]));
    let r = close_fit::cut_at_draft(hy, hz, o.draft_m, &mut y, &mut z).and_then(|m| {
        let (Some(ys), Some(zs)) = (y.get(..m), z.get(..m)) else {
            return Err(ssmlp_core::Error::invalid(Field::Count, m as f64));
        };
        let offsets = close_fit::Offsets { y: ys, z: zs };
        w.prepare(
            &offsets,
            env.water_depth_m,
            close_fit::Resolution::default(),
        )?;
        let area = close_fit::half_area(&offsets) * 2.0;
        let beam = 2.0 * ys.last().copied().unwrap_or(0.0);
        w.solve(&env, omega_rad_s)
            .map(|c| (c, area, beam, o.draft_m))
    });
    let arg_of = |f: Field| match f {
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => at::env,
        Field::Frequency => at::omega_rad_s,
        _ => at::half,
    };
    match r {
        Ok((c, area, beam, draft)) => {
            let mut core = SectionCoefficients::from(&c);
            core.sigma_used = area / (beam * draft);
            let coefficients = SsmlpSectionCoefficients::from(&core);
            // SAFETY: `out` non-NULL and writable.
            unsafe { out.write(coefficients) };
            diag.succeed()
        }
        Err(err) => diag.fail(err, arg_of),
    }
}

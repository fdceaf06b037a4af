//! Section hydrodynamics through the C ABI (spec hydro.md §1–3, §6; issue "Section
//! hydrodynamics").

use crate::ptr;
use crate::status::{fail, null_arg, succeed, SsmlpStatus};
use crate::types::SsmlpDiagnostics;
use ssmlp_core::environment::Environment;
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

/// The built-in checks of one solve (hydro.md §2.5), for callers who want them.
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
const _: () = assert!(SSMLP_SECTION_FLAG_SIGMA_CLIPPED == section::FLAG_SIGMA_CLIPPED);
const _: () = assert!(SSMLP_SECTION_FLAG_CONCAVE_BOTTOM == section::FLAG_CONCAVE_BOTTOM);
const _: () = assert!(SSMLP_SECTION_FLAG_TUMBLEHOME == section::FLAG_TUMBLEHOME);
const _: () = assert!(SSMLP_SECTION_FLAG_ASYMPTOTE == section::FLAG_ASYMPTOTE);
const _: () = assert!(SSMLP_SECTION_FLAG_NO_DRAFT == section::FLAG_NO_DRAFT);
const _: () = assert!(SSMLP_SECTION_FLAG_POOR_CONVERGENCE == section::FLAG_POOR_CONVERGENCE);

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
/// # Safety
/// `out` must be NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_environment_default(out: *mut SsmlpEnvironment) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe { ptr::aligned(core::ptr::null_mut(), &[ptr::arg(out, 1)]) } {
        return s;
    }
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    // SAFETY: non-NULL and writable per the contract.
    unsafe { out.write(Environment::default().into()) };
    SsmlpStatus::Ok
}

/// Added mass and damping of one section at `omega_rad_s` (> 0), deep water, by Lewis form
/// and Ursell–Tasai multipoles. `n_multipoles` 0 takes `SSMLP_DEFAULT_MULTIPOLES`; at most
/// `SSMLP_MAX_MULTIPOLES`. A section with no draft gives zeros and
/// `SSMLP_SECTION_FLAG_NO_DRAFT`; above the solver's range the infinite-frequency limit is
/// returned with `SSMLP_SECTION_FLAG_ASYMPTOTE`.
///
/// # Safety
/// Each pointer must be NULL or valid for one read (inputs) or write (`out`).
#[no_mangle]
pub unsafe extern "C" fn ssmlp_section_coefficients(
    env: *const SsmlpEnvironment,
    shape: *const SsmlpSectionShape,
    omega_rad_s: f64,
    n_multipoles: u32,
    out: *mut SsmlpSectionCoefficients,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[ptr::arg(env, 1), ptr::arg(shape, 2), ptr::arg(out, 5)],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract; optional outputs NULL.
    unsafe {
        ssmlp_section_coefficients_ex(
            env,
            shape,
            omega_rad_s,
            n_multipoles,
            out,
            core::ptr::null_mut(),
            core::ptr::null_mut(),
        )
    }
}

/// As [`ssmlp_section_coefficients`], with optional outputs (each may be NULL): the
/// built-in checks of the solve and diagnostics.
///
/// # Safety
/// Each pointer must be NULL or valid for one read (inputs) or write (outputs).
#[no_mangle]
pub unsafe extern "C" fn ssmlp_section_coefficients_ex(
    env: *const SsmlpEnvironment,
    shape: *const SsmlpSectionShape,
    omega_rad_s: f64,
    n_multipoles: u32,
    out: *mut SsmlpSectionCoefficients,
    out_checks: *mut SsmlpSectionChecks,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(env, 1),
                ptr::arg(shape, 2),
                ptr::arg(out, 5),
                ptr::arg(out_checks, 6),
                ptr::arg(diag, 7),
            ],
        )
    } {
        return s;
    }
    // SAFETY: the inputs are NULL or readable per the contract.
    let (e, s) = match unsafe { (ptr::read(env), ptr::read(shape)) } {
        (Some(e), Some(s)) if !out.is_null() => (e, s),
        // SAFETY: `diag` is NULL or writable.
        (None, _) => return unsafe { null_arg(1, diag) },
        // SAFETY: as above.
        (_, None) => return unsafe { null_arg(2, diag) },
        // SAFETY: as above.
        _ => return unsafe { null_arg(5, diag) },
    };
    let arg_of = |f: Field| match f {
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => 1,
        Field::SectionBeam | Field::SectionDraft | Field::SectionArea => 2,
        Field::Frequency => 3,
        Field::MultipoleCount => 4,
        _ => 0,
    };
    match section::section_coefficients(&e.into(), &s.into(), omega_rad_s, n_multipoles) {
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
                succeed(diag)
            }
        }
        // SAFETY: `diag` is NULL or writable.
        Err(err) => unsafe { fail(err, arg_of, diag) },
    }
}

/// Roll coefficients of `*input` moved to a point on the centre line `z_m` metres above the
/// waterline (hydro.md §2.4, ship signs): `a24' = a24 + z a22`, `a44' = a44 + 2 z a24 + z² a22`, and the
/// same for damping. `out` may equal `input`.
///
/// # Safety
/// `input` must be NULL or valid for one read, `out` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_section_transfer_roll(
    input: *const SsmlpSectionCoefficients,
    z_m: f64,
    out: *mut SsmlpSectionCoefficients,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[ptr::arg(input, 1), ptr::arg(out, 3)],
        )
    } {
        return s;
    }
    // SAFETY: `input` is NULL or readable.
    let Some(c) = (unsafe { ptr::read(input) }) else {
        return SsmlpStatus::NullArgument;
    };
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    match section::transfer_roll(&(&c).into(), z_m) {
        Ok(t) => {
            let mut r = SsmlpSectionCoefficients::from(&t);
            r.flags = c.flags;
            // SAFETY: non-NULL and writable; `c` was copied out before this write.
            unsafe { out.write(r) };
            SsmlpStatus::Ok
        }
        Err(e) => crate::status::status_of(e),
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
/// # Safety
/// Non-NULL pointers must be valid for `n` reads.
unsafe fn stations<'a>(
    x_m: *const f64,
    shapes: *const SsmlpSectionShape,
    n: usize,
) -> Option<CStations<'a>> {
    // SAFETY: forwarded contract.
    let (x, s) = unsafe { (ptr::slice(x_m, n)?, ptr::slice(shapes, n)?) };
    Some(CStations { x, shapes: s })
}

/// Söding's surge added mass `2.7 ρ ∇^{5/3} / L²` (hydro.md §3), kg.
///
/// # Safety
/// `out_kg` must be NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_surge_added_mass(
    water_density_kg_m3: f64,
    volume_m3: f64,
    length_m: f64,
    out_kg: *mut f64,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe { ptr::aligned(core::ptr::null_mut(), &[ptr::arg(out_kg, 4)]) } {
        return s;
    }
    if out_kg.is_null() {
        return SsmlpStatus::NullArgument;
    }
    match ssmlp_core::surge::soding_added_mass(water_density_kg_m3, volume_m3, length_m) {
        Ok(a) => {
            // SAFETY: non-NULL, writable.
            unsafe { out_kg.write(a) };
            SsmlpStatus::Ok
        }
        Err(ssmlp_core::Error::Invalid { field, .. }) => SsmlpStatus::for_field(field),
        Err(_) => SsmlpStatus::InvalidArgument,
    }
}

/// The Froude–Krylov surge exciting force per unit wave amplitude (N/m, complex, phase
/// relative to the crest at x = 0) at heading `heading_rad` (µ: 0 following, π head seas),
/// from `n_stations` stations at `x_m[i]` (strictly increasing) with sections `shapes[i]`.
///
/// # Safety
/// `env` NULL or readable; `x_m`, `shapes` NULL or valid for `n_stations` reads; `out` NULL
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
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(env, 1),
                ptr::arg(x_m, 2),
                ptr::arg(shapes, 3),
                ptr::arg(out, 7),
                ptr::arg(diag, 8),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            diag,
            &[ptr::count::<SsmlpSectionShape>(
                n_stations,
                2..=crate::statics::SSMLP_MAX_STATIONS,
                4,
            )],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contracts.
    let Some(e) = (unsafe { ptr::read(env) }) else {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(1, diag) };
    };
    // SAFETY: forwarded contracts.
    let Some(st) = (unsafe { stations(x_m, shapes, n_stations) }) else {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(if x_m.is_null() { 2 } else { 3 }, diag) };
    };
    if out.is_null() {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(7, diag) };
    }
    let arg_of = |f: Field| match f {
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => 1,
        Field::StationPosition => 2,
        Field::SectionBeam | Field::SectionDraft | Field::SectionArea => 3,
        Field::Frequency => 5,
        _ => 0,
    };
    match ssmlp_core::surge::surge_exciting_force(&e.into(), &st, omega_rad_s, heading_rad) {
        Ok(x) => {
            // SAFETY: non-NULL, writable; `diag` NULL or writable.
            unsafe {
                out.write(x.into());
                succeed(diag)
            }
        }
        // SAFETY: `diag` NULL or writable.
        Err(err) => unsafe { fail(err, arg_of, diag) },
    }
}

/// Surge radiation damping by the Haskind relation on the Froude–Krylov surge force
/// (hydro.md §3), kg/s, from the same station arrays as [`ssmlp_surge_excitation`].
///
/// # Safety
/// As [`ssmlp_surge_excitation`].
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
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(env, 1),
                ptr::arg(x_m, 2),
                ptr::arg(shapes, 3),
                ptr::arg(out_kg_s, 6),
                ptr::arg(diag, 7),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            diag,
            &[ptr::count::<SsmlpSectionShape>(
                n_stations,
                2..=crate::statics::SSMLP_MAX_STATIONS,
                4,
            )],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contracts.
    let Some(e) = (unsafe { ptr::read(env) }) else {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(1, diag) };
    };
    // SAFETY: forwarded contracts.
    let Some(st) = (unsafe { stations(x_m, shapes, n_stations) }) else {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(if x_m.is_null() { 2 } else { 3 }, diag) };
    };
    if out_kg_s.is_null() {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(6, diag) };
    }
    let arg_of = |f: Field| match f {
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => 1,
        Field::StationPosition => 2,
        Field::SectionBeam | Field::SectionDraft | Field::SectionArea => 3,
        Field::Frequency => 5,
        _ => 0,
    };
    match ssmlp_core::surge::haskind_surge_damping(&e.into(), &st, omega_rad_s) {
        Ok(b) => {
            // SAFETY: non-NULL, writable; `diag` NULL or writable.
            unsafe {
                out_kg_s.write(b);
                succeed(diag)
            }
        }
        // SAFETY: `diag` NULL or writable.
        Err(err) => unsafe { fail(err, arg_of, diag) },
    }
}

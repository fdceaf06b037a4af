//! Soil impedance through the C ABI (soil.md).

use crate::ptr;
use crate::status::SsmlpStatus;
use crate::types::{SsmlpDiagnostics, SsmlpMat6};
use ssmlp_core::conventions::Vec3;
use ssmlp_core::soil::{self, foundation, ContactPatch, Soil, SoilKind};
use ssmlp_core::Field;

/// A homogeneous elastic half-space (SI). `hysteretic_damping` is β_s, 0 for the paper's
/// elastic soil.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpSoil {
    /// Shear modulus G, Pa.
    pub shear_modulus_pa: f64,
    /// Poisson ratio ν, −1 < ν < 0.5.
    pub poisson_ratio: f64,
    /// Density ρ, kg/m³ (Vs = sqrt(G/ρ)).
    pub density_kg_m3: f64,
    /// Hysteretic damping ratio β_s, 0 ≤ β_s < 1.
    pub hysteretic_damping: f64,
}

/// A rectangular contact patch of the hull with the ground.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpContactPatch {
    /// Contact length along the ship (x), m.
    pub length_m: f64,
    /// Contact breadth across the ship (y), m.
    pub breadth_m: f64,
    /// Depth of embedment E, m.
    pub embedment_m: f64,
    /// Centre of the contact base relative to the reference point, ship axes (x fwd), m.
    pub x_m: f64,
    /// Centre of the contact base relative to the reference point (y to port), m.
    pub y_m: f64,
    /// Centre of the contact base relative to the reference point (z up), m.
    pub z_m: f64,
}

/// Preset code: clay of the paper's Table 1.
pub const SSMLP_SOIL_CLAY: i32 = 0;
/// Preset code: sand.
pub const SSMLP_SOIL_SAND: i32 = 1;
/// Preset code: soft rock.
pub const SSMLP_SOIL_SOFT_ROCK: i32 = 2;
/// Preset code: hard rock.
pub const SSMLP_SOIL_HARD_ROCK: i32 = 3;

const _: () = assert!(SSMLP_SOIL_CLAY == SoilKind::Clay as i32);
const _: () = assert!(SSMLP_SOIL_SAND == SoilKind::Sand as i32);
const _: () = assert!(SSMLP_SOIL_SOFT_ROCK == SoilKind::SoftRock as i32);
const _: () = assert!(SSMLP_SOIL_HARD_ROCK == SoilKind::HardRock as i32);

/// Validity flag: embedment ratio E/B above the fitted range (2).
pub const SSMLP_SOIL_FLAG_EMBEDMENT: u32 = 1;
/// Validity flag: aspect ratio L/B above the range of the data behind the fits (4).
pub const SSMLP_SOIL_FLAG_ASPECT: u32 = 2;
/// Validity flag: dimensionless frequency a0 above the tabulated range (2).
pub const SSMLP_SOIL_FLAG_FREQUENCY: u32 = 4;
/// Information: ψ = Vp/Vs capped at 2.5 (nearly incompressible soils: clay, sand).
pub const SSMLP_SOIL_FLAG_PSI_CAPPED: u32 = 8;

const _: () = assert!(SSMLP_SOIL_FLAG_EMBEDMENT == foundation::FLAG_EMBEDMENT_EXTRAPOLATED);
const _: () = assert!(SSMLP_SOIL_FLAG_ASPECT == foundation::FLAG_ASPECT_EXTRAPOLATED);
const _: () = assert!(SSMLP_SOIL_FLAG_FREQUENCY == foundation::FLAG_FREQUENCY_EXTRAPOLATED);
const _: () = assert!(SSMLP_SOIL_FLAG_PSI_CAPPED == foundation::FLAG_PSI_CAPPED);

impl From<SsmlpSoil> for Soil {
    fn from(s: SsmlpSoil) -> Self {
        Soil {
            shear_modulus_pa: s.shear_modulus_pa,
            poisson_ratio: s.poisson_ratio,
            density_kg_m3: s.density_kg_m3,
            hysteretic_damping: s.hysteretic_damping,
        }
    }
}

impl From<Soil> for SsmlpSoil {
    fn from(s: Soil) -> Self {
        SsmlpSoil {
            shear_modulus_pa: s.shear_modulus_pa,
            poisson_ratio: s.poisson_ratio,
            density_kg_m3: s.density_kg_m3,
            hysteretic_damping: s.hysteretic_damping,
        }
    }
}

impl From<SsmlpContactPatch> for ContactPatch {
    fn from(p: SsmlpContactPatch) -> Self {
        ContactPatch {
            length_m: p.length_m,
            breadth_m: p.breadth_m,
            embedment_m: p.embedment_m,
            position: Vec3::new(p.x_m, p.y_m, p.z_m),
        }
    }
}

/// Fill `*out` with the Table 1 soil `soil_kind` (`SSMLP_SOIL_*`) in SI: G, ν and Vs as
/// tabulated, ρ = G/Vs² (within 0.12 % of the table's ρ).
///
/// Pointers: `out` and `diag` must be NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_soil_preset(
    soil_kind: i32,
    out: *mut SsmlpSoil,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(soil_kind, out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(out), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    match SoilKind::from_code(soil_kind) {
        Ok(kind) => {
            // SAFETY: non-NULL, valid for one write per the contract.
            unsafe { out.write(Soil::preset(kind).into()) };
            diag.succeed()
        }
        Err(e) => diag.fail_at(e, at::soil_kind),
    }
}

/// The 6×6 complex soil impedance of `patch` on `soil` at `omega_rad_s` (≥ 0; 0 is static),
/// about the reference point the patch position is measured from (full Tᵀ K T transfer).
/// Optional outputs (each may be NULL): the impedance at the centre of the contact base
/// (ship axes) and the validity flags (`SSMLP_SOIL_FLAG_*`; extrapolations are flagged, not
/// refused).
///
/// Pointers: each pointer must be NULL or valid for one read (inputs) or write (outputs); `out` and
/// `out_at_base` must not overlap.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_soil_impedance(
    soil: *const SsmlpSoil,
    patch: *const SsmlpContactPatch,
    omega_rad_s: f64,
    out: *mut SsmlpMat6,
    out_at_base: *mut SsmlpMat6,
    out_flags: *mut u32,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(soil, patch, omega_rad_s, out, out_at_base, out_flags, diag);
    let args = [
        arg!(soil),
        arg!(patch),
        arg!(out),
        arg!(out_at_base),
        arg!(out_flags),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: the caller guarantees `soil` and `patch` are NULL or readable.
    let (s, p) = match unsafe { (ptr::read(soil), ptr::read(patch)) } {
        (Some(s), Some(p)) if !out.is_null() => (s, p),
        (None, _) => return diag.null(at::soil),
        (_, None) => return diag.null(at::patch),
        _ => return diag.null(at::out),
    };
    let arg_of = |f: Field| match f {
        Field::Frequency => at::omega_rad_s,
        Field::PatchLength | Field::PatchBreadth | Field::PatchEmbedment | Field::PatchPosition => {
            at::patch
        }
        _ => at::soil,
    };
    match soil::impedance(&s.into(), &p.into(), omega_rad_s) {
        Ok(k) => {
            // SAFETY: `out` is non-NULL and writable; the optional outputs are NULL or writable.
            unsafe {
                out.write(SsmlpMat6::from(&k.about_reference));
                ptr::write_opt(out_at_base, SsmlpMat6::from(&k.at_base));
                ptr::write_opt(out_flags, k.flags);
            }
            diag.succeed()
        }
        Err(e) => diag.fail(e, arg_of),
    }
}

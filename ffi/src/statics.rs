//! The grounded ship at rest through the C ABI (spec statics.md; issue "The grounded ship
//! at rest"): hull, hydrostatics, loading, the four grounding scenarios, still-water loads,
//! rule and Paik–Pedersen moments, tide, lightering, stability aground, freeing force.

use crate::ptr;
use crate::section::SsmlpEnvironment;
use crate::status::{fail, first_invalid, null_arg, status_of, succeed, SsmlpStatus};
use crate::types::SsmlpDiagnostics;
use ssmlp_core::hull::{Hull, Hydrostatics, MAX_OFFSETS, MAX_STATIONS};
use ssmlp_core::loading::Loading;
use ssmlp_core::statics::grounding::{self, Equilibrium, Grounding, Observation, Scenario};
use ssmlp_core::statics::{loads, salvage, Distribution};
use ssmlp_core::units::nm_to_long_ton_ft;
use ssmlp_core::{rules, Field};

/// Capacity: stations per hull.
pub const SSMLP_MAX_STATIONS: usize = 64;
/// Capacity: offset points per station.
pub const SSMLP_MAX_OFFSETS: usize = 32;
const _: () = assert!(SSMLP_MAX_STATIONS == MAX_STATIONS && SSMLP_MAX_OFFSETS == MAX_OFFSETS);

/// Scenario: one pinnacle at `x1_m`, contact length `contact_length_m`.
pub const SSMLP_GROUNDING_PINNACLE: i32 = 0;
/// Scenario: two pinnacles at `x1_m` < `x2_m`.
pub const SSMLP_GROUNDING_TWO_PINNACLES: i32 = 1;
/// Scenario: a shelf from `x1_m` to `x2_m`.
pub const SSMLP_GROUNDING_SHELF: i32 = 2;
/// Scenario: a shelf from `x1_m` to `x2_m` penetrated by `embedment_m`.
pub const SSMLP_GROUNDING_PENETRABLE: i32 = 3;
/// Observation: drafts at the perpendiculars (lost buoyancy).
pub const SSMLP_OBSERVED_DRAFTS: i32 = 0;
/// Observation: water depths at the contact points.
pub const SSMLP_OBSERVED_DEPTHS: i32 = 1;

/// A hull: stations with offsets (half-breadth `y_m` against height `z_m` above the baseline),
/// perpendiculars and depth, SI. Plain data; fill it or use `ssmlp_hull_box` /
/// `ssmlp_hull_from_arrays`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpHull {
    /// Stations used (2 ..= SSMLP_MAX_STATIONS).
    pub n_stations: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// Offset points used at each station (2 ..= SSMLP_MAX_OFFSETS).
    pub n_points: [u32; SSMLP_MAX_STATIONS],
    /// Station positions, m, strictly increasing.
    pub x_m: [f64; SSMLP_MAX_STATIONS],
    /// Heights above the baseline, m, strictly increasing per station.
    pub z_m: [[f64; SSMLP_MAX_OFFSETS]; SSMLP_MAX_STATIONS],
    /// Half-breadths, m.
    pub y_m: [[f64; SSMLP_MAX_OFFSETS]; SSMLP_MAX_STATIONS],
    /// Aft perpendicular, m.
    pub x_ap_m: f64,
    /// Forward perpendicular, m.
    pub x_fp_m: f64,
    /// Depth, m.
    pub depth_m: f64,
}

/// Hydrostatic particulars at a straight waterline (SI, plus TPI and MT1 in the salvor's
/// units as their names say).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpHydrostatics {
    /// Draft at the aft perpendicular, m.
    pub draft_aft_m: f64,
    /// Draft at the forward perpendicular, m.
    pub draft_fwd_m: f64,
    /// Displaced volume, m³.
    pub volume_m3: f64,
    /// Displacement (mass), kg.
    pub displacement_kg: f64,
    /// LCB, m.
    pub lcb_m: f64,
    /// VCB above the baseline, m.
    pub vcb_m: f64,
    /// Waterplane area, m².
    pub waterplane_area_m2: f64,
    /// LCF, m.
    pub lcf_m: f64,
    /// Transverse waterplane inertia, m⁴.
    pub i_t_m4: f64,
    /// Longitudinal waterplane inertia about the LCF, m⁴.
    pub i_l_m4: f64,
    /// KM transverse, m.
    pub km_t_m: f64,
    /// KM longitudinal, m.
    pub km_l_m: f64,
    /// Tons per inch, LT/in.
    pub tpi_lt_per_in: f64,
    /// Moment to trim one inch from BM_L, LT·ft/in.
    pub mt1_lt_ft_per_in: f64,
}

/// Mass along the hull per interval between stations, KG and radii of gyration.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpLoading {
    /// Mass per unit length in interval i (stations i to i+1), kg/m.
    pub mass_per_length_kg_m: [f64; SSMLP_MAX_STATIONS],
    /// KG above the baseline, m.
    pub kg_m: f64,
    /// Radius of gyration in roll, m.
    pub gyradius_roll_m: f64,
    /// Radius of gyration in pitch, m.
    pub gyradius_pitch_m: f64,
    /// Radius of gyration in yaw, m.
    pub gyradius_yaw_m: f64,
}

/// A grounding: scenario, observation, contact geometry.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpGrounding {
    /// `SSMLP_GROUNDING_*`.
    pub scenario: i32,
    /// `SSMLP_OBSERVED_*`.
    pub observation: i32,
    /// Pinnacle position, or the aft pinnacle / aft end of the shelf, m.
    pub x1_m: f64,
    /// Forward pinnacle / forward end of the shelf, m (unused for one pinnacle).
    pub x2_m: f64,
    /// Contact length along the ship of a pinnacle, m.
    pub contact_length_m: f64,
    /// Contact breadth for the soil patch, m (0: the hull's bottom breadth).
    pub contact_breadth_m: f64,
    /// Embedment of a penetrable shelf, m.
    pub embedment_m: f64,
    /// Observed draft at the aft perpendicular, m (drafts).
    pub draft_aft_m: f64,
    /// Observed draft at the forward perpendicular, m (drafts).
    pub draft_fwd_m: f64,
    /// Water depth at the first contact point, m (depths).
    pub depth1_m: f64,
    /// Water depth at the second contact point, m (depths).
    pub depth2_m: f64,
}

/// The grounded equilibrium.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpEquilibrium {
    /// Hydrostatics at the grounded waterline.
    pub hydro: SsmlpHydrostatics,
    /// Weight, N.
    pub weight_n: f64,
    /// LCG, m.
    pub lcg_m: f64,
    /// Ground reaction, N.
    pub reaction_n: f64,
    /// Centre of the reaction, m.
    pub reaction_x_m: f64,
    /// Point loads of the distribution: positions, m.
    pub point_x_m: [f64; 2],
    /// Point loads of the distribution: forces, N (two pinnacles: the lever rule).
    pub point_n: [f64; 2],
    /// Line load of the distribution: from, to (m), and values there (N/m).
    pub line_x0_m: f64,
    /// End of the line load, m.
    pub line_x1_m: f64,
    /// Line load at its start, N/m.
    pub line_q0_n_m: f64,
    /// Line load at its end, N/m.
    pub line_q1_n_m: f64,
    /// Contact patch for the soil model: length along the ship, m.
    pub patch_length_m: f64,
    /// Contact breadth, m.
    pub patch_breadth_m: f64,
    /// Embedment, m.
    pub patch_embedment_m: f64,
    /// Patch base centre, x, m.
    pub patch_x_m: f64,
    /// Patch base height above the baseline, m.
    pub patch_z_m: f64,
    /// Newton iterations (0 when the waterline was given).
    pub iterations: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// Final moment residual relative to W·Lpp.
    pub residual: f64,
}

/// IACS UR S11 / ABS rule bending moments, N·m (hogging positive).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpRuleBending {
    /// Wave coefficient C1.
    pub c1: f64,
    /// Wave hogging moment, N·m.
    pub wave_hog_nm: f64,
    /// Wave sagging moment, N·m.
    pub wave_sag_nm: f64,
    /// Design still-water hogging moment, N·m.
    pub still_water_hog_nm: f64,
    /// Design still-water sagging moment, N·m.
    pub still_water_sag_nm: f64,
    /// Wave hogging moment, LT·ft.
    pub wave_hog_lt_ft: f64,
    /// Wave sagging moment, LT·ft.
    pub wave_sag_lt_ft: f64,
    /// Design still-water hogging moment, LT·ft.
    pub still_water_hog_lt_ft: f64,
    /// Design still-water sagging moment, LT·ft.
    pub still_water_sag_lt_ft: f64,
    /// `SSMLP_RULE_FLAG_LENGTH_OUT_OF_RANGE` when L is outside 90–500 m.
    pub flags: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
}

/// Flag: rule length outside 90–500 m (C1 extrapolated).
pub const SSMLP_RULE_FLAG_LENGTH_OUT_OF_RANGE: u32 = 1;
const _: () = assert!(SSMLP_RULE_FLAG_LENGTH_OUT_OF_RANGE == rules::FLAG_LENGTH_OUT_OF_RANGE);

/// Stability aground.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpStabilityAground {
    /// Virtual KG, m.
    pub kg_virtual_m: f64,
    /// Virtual GM (R as weight removed at the keel), m.
    pub gm_virtual_m: f64,
    /// Virtual GM (loss of KM), m.
    pub gm_virtual_km_m: f64,
    /// Righting moment per radian, N·m.
    pub righting_per_rad_nm: f64,
}

/// Freeing force.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpFreeingForce {
    /// Friction coefficient used.
    pub mu: f64,
    /// Friction part, N.
    pub friction_n: f64,
    /// Slope part, N.
    pub slope_n: f64,
    /// Adhesion part s_u·A, N.
    pub adhesion_n: f64,
    /// Total, N.
    pub total_n: f64,
    /// Total, long tons force.
    pub total_lt: f64,
    /// Total, short tons force.
    pub total_short_tons: f64,
    /// Total, kN.
    pub total_kn: f64,
}

/// Bottom: soft mud or clay.
pub const SSMLP_BOTTOM_MUD_CLAY: i32 = 0;
/// Bottom: sand.
pub const SSMLP_BOTTOM_SAND: i32 = 1;
/// Bottom: gravel.
pub const SSMLP_BOTTOM_GRAVEL: i32 = 2;
/// Bottom: coral (soft rock).
pub const SSMLP_BOTTOM_CORAL: i32 = 3;
/// Bottom: rock.
pub const SSMLP_BOTTOM_ROCK: i32 = 4;
const _: () = assert!(
    SSMLP_BOTTOM_ROCK == salvage::Bottom::Rock as i32
        && SSMLP_BOTTOM_SAND == salvage::Bottom::Sand as i32
);

// SsmlpHull and the core's Hull are the same #[repr(C)] layout (checked here field by
// field), so C hulls are used in place: a 33 kB copy per call would double the stack.
const _: () = {
    use core::mem::{align_of, offset_of, size_of};
    assert!(size_of::<SsmlpHull>() == size_of::<Hull>());
    assert!(align_of::<SsmlpHull>() == align_of::<Hull>());
    assert!(offset_of!(SsmlpHull, n_stations) == offset_of!(Hull, n_stations));
    assert!(offset_of!(SsmlpHull, n_points) == offset_of!(Hull, n_points));
    assert!(offset_of!(SsmlpHull, x_m) == offset_of!(Hull, x));
    assert!(offset_of!(SsmlpHull, z_m) == offset_of!(Hull, z));
    assert!(offset_of!(SsmlpHull, y_m) == offset_of!(Hull, y));
    assert!(offset_of!(SsmlpHull, x_ap_m) == offset_of!(Hull, x_ap));
    assert!(offset_of!(SsmlpHull, x_fp_m) == offset_of!(Hull, x_fp));
    assert!(offset_of!(SsmlpHull, depth_m) == offset_of!(Hull, depth));
};

/// The core view of a C hull, without copying.
pub(crate) fn core_hull(h: &SsmlpHull) -> &Hull {
    // SAFETY: identical #[repr(C)] layouts (asserted above) of plain u32/f64 fields, every
    // bit pattern valid; the lifetime is the borrow of `h`.
    unsafe { &*(h as *const SsmlpHull).cast::<Hull>() }
}

/// Write a core hull to a C hull pointer.
///
/// # Safety
/// `out` must be non-NULL and valid for one write of an `SsmlpHull`.
unsafe fn write_hull(out: *mut SsmlpHull, h: &Hull) {
    // SAFETY: identical layouts (asserted above); `out` valid per the contract.
    unsafe { out.cast::<Hull>().write(*h) }
}

impl From<&Hydrostatics> for SsmlpHydrostatics {
    fn from(h: &Hydrostatics) -> Self {
        SsmlpHydrostatics {
            draft_aft_m: h.draft_aft,
            draft_fwd_m: h.draft_fwd,
            volume_m3: h.volume,
            displacement_kg: h.displacement,
            lcb_m: h.lcb,
            vcb_m: h.vcb,
            waterplane_area_m2: h.waterplane_area,
            lcf_m: h.lcf,
            i_t_m4: h.i_t,
            i_l_m4: h.i_l,
            km_t_m: h.km_t,
            km_l_m: h.km_l,
            tpi_lt_per_in: h.tpi_lt_per_in,
            mt1_lt_ft_per_in: h.mt1_lt_ft_per_in,
        }
    }
}

impl From<&SsmlpHydrostatics> for Hydrostatics {
    fn from(h: &SsmlpHydrostatics) -> Self {
        Hydrostatics {
            draft_aft: h.draft_aft_m,
            draft_fwd: h.draft_fwd_m,
            volume: h.volume_m3,
            displacement: h.displacement_kg,
            lcb: h.lcb_m,
            vcb: h.vcb_m,
            waterplane_area: h.waterplane_area_m2,
            lcf: h.lcf_m,
            i_t: h.i_t_m4,
            i_l: h.i_l_m4,
            km_t: h.km_t_m,
            km_l: h.km_l_m,
            tpi_lt_per_in: h.tpi_lt_per_in,
            mt1_lt_ft_per_in: h.mt1_lt_ft_per_in,
            lpp: 0.0,
        }
    }
}

impl From<&SsmlpLoading> for Loading {
    fn from(l: &SsmlpLoading) -> Loading {
        Loading {
            mass_per_length: l.mass_per_length_kg_m,
            kg: l.kg_m,
            gyradius: [l.gyradius_roll_m, l.gyradius_pitch_m, l.gyradius_yaw_m],
        }
    }
}

impl From<&Loading> for SsmlpLoading {
    fn from(l: &Loading) -> SsmlpLoading {
        SsmlpLoading {
            mass_per_length_kg_m: l.mass_per_length,
            kg_m: l.kg,
            gyradius_roll_m: l.gyradius[0],
            gyradius_pitch_m: l.gyradius[1],
            gyradius_yaw_m: l.gyradius[2],
        }
    }
}

impl TryFrom<&SsmlpGrounding> for Grounding {
    type Error = ssmlp_core::Error;
    fn try_from(g: &SsmlpGrounding) -> ssmlp_core::Result<Grounding> {
        let scenario = match g.scenario {
            SSMLP_GROUNDING_PINNACLE => Scenario::Pinnacle {
                x: g.x1_m,
                length: g.contact_length_m,
            },
            SSMLP_GROUNDING_TWO_PINNACLES => Scenario::TwoPinnacles {
                x1: g.x1_m,
                x2: g.x2_m,
            },
            SSMLP_GROUNDING_SHELF => Scenario::Shelf {
                x_start: g.x1_m,
                x_end: g.x2_m,
            },
            SSMLP_GROUNDING_PENETRABLE => Scenario::PenetrableShelf {
                x_start: g.x1_m,
                x_end: g.x2_m,
                embedment: g.embedment_m,
            },
            s => return Err(ssmlp_core::Error::invalid(Field::Scenario, f64::from(s))),
        };
        let observation = match g.observation {
            SSMLP_OBSERVED_DRAFTS => Observation::Drafts {
                aft: g.draft_aft_m,
                fwd: g.draft_fwd_m,
            },
            SSMLP_OBSERVED_DEPTHS => Observation::Depths {
                first: g.depth1_m,
                second: g.depth2_m,
            },
            o => return Err(ssmlp_core::Error::invalid(Field::Scenario, f64::from(o))),
        };
        Ok(Grounding {
            scenario,
            observation,
            contact_breadth: g.contact_breadth_m,
        })
    }
}

impl From<&Equilibrium> for SsmlpEquilibrium {
    fn from(e: &Equilibrium) -> Self {
        let d = &e.distribution;
        SsmlpEquilibrium {
            reserved: 0,
            hydro: (&e.hydro).into(),
            weight_n: e.weight,
            lcg_m: e.lcg,
            reaction_n: e.reaction,
            reaction_x_m: e.reaction_x,
            point_x_m: [d.points[0].0, d.points[1].0],
            point_n: [d.points[0].1, d.points[1].1],
            line_x0_m: d.line.0,
            line_x1_m: d.line.1,
            line_q0_n_m: d.line.2,
            line_q1_n_m: d.line.3,
            patch_length_m: e.patch_length,
            patch_breadth_m: e.patch_breadth,
            patch_embedment_m: e.patch_embedment,
            patch_x_m: e.patch_x,
            patch_z_m: e.patch_z,
            iterations: e.iterations,
            residual: e.residual,
        }
    }
}

pub(crate) fn equilibrium_from(e: &SsmlpEquilibrium, hull: &Hull) -> Equilibrium {
    let mut hydro: Hydrostatics = (&e.hydro).into();
    hydro.lpp = hull.lpp();
    Equilibrium {
        hydro,
        weight: e.weight_n,
        lcg: e.lcg_m,
        reaction: e.reaction_n,
        reaction_x: e.reaction_x_m,
        distribution: Distribution {
            points: [
                (e.point_x_m[0], e.point_n[0]),
                (e.point_x_m[1], e.point_n[1]),
            ],
            line: (e.line_x0_m, e.line_x1_m, e.line_q0_n_m, e.line_q1_n_m),
        },
        patch_length: e.patch_length_m,
        patch_breadth: e.patch_breadth_m,
        patch_embedment: e.patch_embedment_m,
        patch_x: e.patch_x_m,
        patch_z: e.patch_z_m,
        iterations: e.iterations,
        residual: e.residual,
    }
}

/// Which argument holds a field, for the statics functions taking (hull, loading, env,
/// grounding, …).
fn statics_arg(f: Field) -> u32 {
    match f {
        Field::StationPosition
        | Field::OffsetHeight
        | Field::HalfBreadth
        | Field::Perpendiculars
        | Field::Length
        | Field::Count => 1,
        Field::Mass | Field::CentreOfGravity => 2,
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => 3,
        _ => 4,
    }
}

/// Write `v` or report the error.
///
/// # Safety
/// `out` must be non-NULL and writable; `diag` NULL or writable.
unsafe fn finish<T, U>(
    r: ssmlp_core::Result<T>,
    conv: impl FnOnce(&T) -> U,
    out: *mut U,
    diag: *mut SsmlpDiagnostics,
    arg_of: fn(Field) -> u32,
) -> SsmlpStatus {
    match r {
        Ok(v) => {
            // SAFETY: forwarded contract.
            unsafe {
                out.write(conv(&v));
                succeed(diag)
            }
        }
        // SAFETY: forwarded contract.
        Err(e) => unsafe { fail(e, arg_of, diag) },
    }
}

/// A box barge of length × breadth × depth with `n_stations` equally spaced stations from
/// −L/2 (AP) to +L/2 (FP), datum midships.
///
/// # Safety
/// `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_hull_box(
    length_m: f64,
    breadth_m: f64,
    depth_m: f64,
    n_stations: u32,
    out: *mut SsmlpHull,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe { ptr::aligned(core::ptr::null_mut(), &[ptr::arg(out, 5)]) } {
        return s;
    }
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    // SAFETY: non-NULL, writable.
    // Check the arguments on a scratch-free path first (outputs only on success), then fill
    // the caller's hull in place: no 33 kB temporary.
    if let Err(e) = Hull::box_barge_check(length_m, breadth_m, depth_m, n_stations as usize) {
        // SAFETY: no diagnostics.
        return unsafe { fail(e, |_| 1, core::ptr::null_mut()) };
    }
    // SAFETY: `out` valid for one SsmlpHull; zero bytes are a valid Hull (u32/f64 fields),
    // and the layouts are identical (asserted above).
    let h = unsafe {
        core::ptr::write_bytes(out, 0, 1);
        &mut *out.cast::<Hull>()
    };
    match h.fill_box(length_m, breadth_m, depth_m, n_stations as usize) {
        Ok(()) => SsmlpStatus::Ok,
        // SAFETY: no diagnostics.
        Err(e) => unsafe { fail(e, |_| 1, core::ptr::null_mut()) },
    }
}

/// A parametric ship form (the core's `Hull::fill_ship_form`): waterline `B/2 (1 − |ξ|^n)`
/// with `C_w = n/(n+1)`, sectional area coefficient falling from `midship_coefficient` to
/// the ends so the block coefficient is `block_coefficient`, wall-sided above `draft_m`;
/// `n_stations` equally spaced from −L/2 to +L/2. For cases without offsets (the paper's
/// Series 60 tanker).
///
/// # Safety
/// `out` must be NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn ssmlp_hull_ship_form(
    length_m: f64,
    breadth_m: f64,
    depth_m: f64,
    draft_m: f64,
    block_coefficient: f64,
    waterplane_coefficient: f64,
    midship_coefficient: f64,
    n_stations: u32,
    out: *mut SsmlpHull,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe { ptr::aligned(core::ptr::null_mut(), &[ptr::arg(out, 9)]) } {
        return s;
    }
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    // Check the arguments first (outputs only on success), then fill in place: no 33 kB
    // temporary.
    if let Err(e) = Hull::ship_form_check(
        length_m,
        breadth_m,
        depth_m,
        draft_m,
        block_coefficient,
        waterplane_coefficient,
        midship_coefficient,
        n_stations as usize,
    ) {
        // SAFETY: no diagnostics.
        return unsafe { fail(e, |_| 1, core::ptr::null_mut()) };
    }
    // SAFETY: `out` valid for one SsmlpHull; zero bytes are a valid Hull (u32/f64 fields),
    // and the layouts are identical (asserted above).
    let h = unsafe {
        core::ptr::write_bytes(out, 0, 1);
        &mut *out.cast::<Hull>()
    };
    match h.fill_ship_form(
        length_m,
        breadth_m,
        depth_m,
        draft_m,
        block_coefficient,
        waterplane_coefficient,
        midship_coefficient,
        n_stations as usize,
    ) {
        Ok(()) => SsmlpStatus::Ok,
        Err(e) => {
            *h = Hull::EMPTY;
            // SAFETY: no diagnostics.
            unsafe { fail(e, |_| 1, core::ptr::null_mut()) }
        }
    }
}

/// A hull from plain arrays: `n_stations` positions `x_m`; station i has `n_points[i]`
/// offsets, stored consecutively in `z_m` and `y_m` (station 0's first). Validates.
///
/// # Safety
/// Arrays NULL or valid for the stated reads; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_hull_from_arrays(
    x_m: *const f64,
    n_points: *const u32,
    n_stations: usize,
    z_m: *const f64,
    y_m: *const f64,
    x_ap_m: f64,
    x_fp_m: f64,
    depth_m: f64,
    out: *mut SsmlpHull,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(x_m, 1),
                ptr::arg(n_points, 2),
                ptr::arg(z_m, 4),
                ptr::arg(y_m, 5),
                ptr::arg(out, 9),
                ptr::arg(diag, 10),
            ],
        )
    } {
        return s;
    }
    let n_ok = [ptr::count::<f64>(n_stations, 0..=usize::MAX, 3)];
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe { ptr::counts(diag, &n_ok) } {
        return s;
    }
    if n_stations > MAX_STATIONS {
        // SAFETY: `diag` NULL or writable.
        return unsafe {
            fail(
                ssmlp_core::Error::invalid(Field::Count, n_stations as f64),
                |_| 3,
                diag,
            )
        };
    }
    // SAFETY: forwarded contract.
    let (Some(x), Some(np)) = (unsafe { ptr::slice(x_m, n_stations) }, unsafe {
        ptr::slice(n_points, n_stations)
    }) else {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(if x_m.is_null() { 1 } else { 2 }, diag) };
    };
    let mut counts = [0usize; MAX_STATIONS];
    for (c, n) in counts.iter_mut().zip(np) {
        *c = (*n as usize).min(MAX_OFFSETS + 1);
    }
    let total: usize = counts.iter().take(n_stations).sum();
    // SAFETY: forwarded contract.
    let (Some(z), Some(y)) = (unsafe { ptr::slice(z_m, total) }, unsafe {
        ptr::slice(y_m, total)
    }) else {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(if z_m.is_null() { 4 } else { 5 }, diag) };
    };
    if out.is_null() {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(9, diag) };
    }
    let r = Hull::from_arrays(
        x,
        counts.get(..n_stations).unwrap_or(&[]),
        z,
        y,
        x_ap_m,
        x_fp_m,
        depth_m,
    );
    let arg = |f: Field| match f {
        Field::StationPosition => 1,
        Field::Count => 2,
        Field::OffsetHeight => 4,
        Field::HalfBreadth => 5,
        _ => 6,
    };
    // SAFETY: `out` non-NULL; `diag` NULL or writable.
    unsafe {
        match r {
            Ok(h) => {
                write_hull(out, &h);
                succeed(diag)
            }
            Err(e) => fail(e, arg, diag),
        }
    }
}

/// Hydrostatics at drafts `draft_aft_m`, `draft_fwd_m` at the perpendiculars.
///
/// # Safety
/// Inputs NULL or readable; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_hydrostatics(
    hull: *const SsmlpHull,
    env: *const SsmlpEnvironment,
    draft_aft_m: f64,
    draft_fwd_m: f64,
    out: *mut SsmlpHydrostatics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[ptr::arg(hull, 1), ptr::arg(env, 2), ptr::arg(out, 5)],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let (Some(h), Some(e)) = (unsafe { hull.as_ref() }, unsafe { ptr::read(env) }) else {
        return SsmlpStatus::NullArgument;
    };
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    // SAFETY: `out` non-NULL.
    unsafe {
        finish(
            hull.hydrostatics(&e.into(), draft_aft_m, draft_fwd_m),
            |x| x.into(),
            out,
            core::ptr::null_mut(),
            statics_arg,
        )
    }
}

/// A loading whose weight equals the free-floating displacement at the drafts, spread
/// uniformly (`uniform` ≠ 0) or with the buoyancy; KG and radii of gyration as given.
///
/// # Safety
/// Inputs NULL or readable; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_loading_displacement(
    hull: *const SsmlpHull,
    env: *const SsmlpEnvironment,
    draft_aft_m: f64,
    draft_fwd_m: f64,
    uniform: i32,
    kg_m: f64,
    gyradius_m: *const f64,
    out: *mut SsmlpLoading,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[
                ptr::arg(hull, 1),
                ptr::arg(env, 2),
                ptr::arg(gyradius_m, 7),
                ptr::arg(out, 8),
            ],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let (Some(h), Some(e), Some(g)) = (
        unsafe { hull.as_ref() },
        unsafe { ptr::read(env) },
        unsafe { ptr::slice(gyradius_m, 3) },
    ) else {
        return SsmlpStatus::NullArgument;
    };
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    let r = Loading::displacement_at(
        hull,
        &e.into(),
        draft_aft_m,
        draft_fwd_m,
        uniform != 0,
        kg_m,
        [g[0], g[1], g[2]],
    );
    // SAFETY: `out` non-NULL.
    unsafe { finish(r, |l| l.into(), out, core::ptr::null_mut(), statics_arg) }
}

/// `mass_kg` spread uniformly from the first to the last station, KG and radii as given
/// (`gyradius_m[3]`: roll, pitch, yaw).
///
/// # Safety
/// Inputs NULL or readable; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_loading_uniform(
    hull: *const SsmlpHull,
    mass_kg: f64,
    kg_m: f64,
    gyradius_m: *const f64,
    out: *mut SsmlpLoading,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[ptr::arg(hull, 1), ptr::arg(gyradius_m, 4), ptr::arg(out, 5)],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let (Some(h), Some(g)) = (unsafe { hull.as_ref() }, unsafe {
        ptr::slice(gyradius_m, 3)
    }) else {
        return SsmlpStatus::NullArgument;
    };
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    // SAFETY: `out` non-NULL.
    unsafe {
        finish(
            Loading::uniform(hull, mass_kg, kg_m, [g[0], g[1], g[2]]),
            |l| l.into(),
            out,
            core::ptr::null_mut(),
            statics_arg,
        )
    }
}

/// `*out` = `*input` with `mass_kg` (negative removes) spread over [x_start_m, x_end_m];
/// `out` may equal `input`.
///
/// # Safety
/// Inputs NULL or readable; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_loading_add_item(
    hull: *const SsmlpHull,
    input: *const SsmlpLoading,
    mass_kg: f64,
    x_start_m: f64,
    x_end_m: f64,
    out: *mut SsmlpLoading,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[ptr::arg(hull, 1), ptr::arg(input, 2), ptr::arg(out, 6)],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let (Some(h), Some(l)) = (unsafe { hull.as_ref() }, unsafe { input.as_ref() }) else {
        return SsmlpStatus::NullArgument;
    };
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    let mut loading: Loading = l.into();
    let r = loading
        .add_item(hull, mass_kg, x_start_m, x_end_m)
        .map(|_| loading);
    // SAFETY: `out` non-NULL; the input was copied before this write.
    unsafe { finish(r, |l| l.into(), out, core::ptr::null_mut(), statics_arg) }
}

/// The grounded equilibrium: ground reaction, its centre and distribution, the grounded
/// waterline and the contact patch. `SSMLP_STATUS_REACTION_OUTSIDE_CONTACT` when the
/// observations put the centre of reaction outside the contact; `SSMLP_STATUS_NOT_AGROUND`
/// when the reaction would be negative.
///
/// # Safety
/// Inputs NULL or readable; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_ground_equilibrium(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    grounding: *const SsmlpGrounding,
    out: *mut SsmlpEquilibrium,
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
                ptr::arg(grounding, 4),
                ptr::arg(out, 5),
                ptr::arg(diag, 6),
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
            grounding.as_ref(),
        )
    };
    let (Some(h), Some(l), Some(e), Some(g)) = parts else {
        let arg = if hull.is_null() {
            1
        } else if loading.is_null() {
            2
        } else if env.is_null() {
            3
        } else {
            4
        };
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(arg, diag) };
    };
    if out.is_null() {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(5, diag) };
    }
    let hull = core_hull(h);
    let r =
        Grounding::try_from(g).and_then(|g| grounding::equilibrium(hull, &l.into(), &e.into(), &g));
    // SAFETY: `out` non-NULL; `diag` NULL or writable.
    unsafe { finish(r, |q| q.into(), out, diag, statics_arg) }
}

/// The lost-buoyancy reaction at observed drafts, before any contact check: `R = W − ρg∇` (N)
/// and its centre by moment balance (m; NaN when R = 0). R may come out negative (afloat).
///
/// # Safety
/// Inputs NULL or readable; outputs NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_lost_buoyancy(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    draft_aft_m: f64,
    draft_fwd_m: f64,
    reaction_n: *mut f64,
    centre_x_m: *mut f64,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[
                ptr::arg(hull, 1),
                ptr::arg(loading, 2),
                ptr::arg(env, 3),
                ptr::arg(reaction_n, 6),
                ptr::arg(centre_x_m, 7),
            ],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe { (hull.as_ref(), loading.as_ref(), ptr::read(env)) };
    let (Some(h), Some(l), Some(e)) = parts else {
        return SsmlpStatus::NullArgument;
    };
    if reaction_n.is_null() || centre_x_m.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    match grounding::lost_buoyancy(hull, &l.into(), &e.into(), draft_aft_m, draft_fwd_m) {
        Ok((r, x, _)) => {
            // SAFETY: non-NULL, writable.
            unsafe {
                reaction_n.write(r);
                centre_x_m.write(x);
            }
            SsmlpStatus::Ok
        }
        // SAFETY: no diagnostics.
        Err(err) => unsafe { fail(err, statics_arg, core::ptr::null_mut()) },
    }
}

/// Still-water shear (N) and bending moment (N·m, hogging positive) at every station of the
/// grounded ship. `capacity` entries in each output; `*out_len` = stations (also on
/// `SSMLP_STATUS_BUFFER_TOO_SMALL`). Optional `closure` (may be NULL) receives the shear and
/// moment left at the bow relative to W and W·Lpp.
///
/// # Safety
/// Inputs NULL or readable; outputs NULL or valid for `capacity` writes; `out_len`,
/// `closure` (2 doubles) NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_still_water_loads(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    equilibrium: *const SsmlpEquilibrium,
    shear_n: *mut f64,
    moment_nm: *mut f64,
    capacity: usize,
    out_len: *mut usize,
    closure: *mut f64,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[
                ptr::arg(hull, 1),
                ptr::arg(loading, 2),
                ptr::arg(env, 3),
                ptr::arg(equilibrium, 4),
                ptr::arg(shear_n, 5),
                ptr::arg(moment_nm, 6),
                ptr::arg(out_len, 8),
                ptr::arg(closure, 9),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            core::ptr::null_mut(),
            &[ptr::count::<f64>(capacity, 0..=usize::MAX, 7)],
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
        )
    };
    let (Some(h), Some(l), Some(e), Some(q)) = parts else {
        return SsmlpStatus::NullArgument;
    };
    if out_len.is_null() || shear_n.is_null() || moment_nm.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    let n = hull.stations().len();
    // SAFETY: `out_len` non-NULL.
    unsafe { out_len.write(n) };
    if capacity < n {
        return SsmlpStatus::BufferTooSmall;
    }
    match loads::still_water_loads(hull, &l.into(), &e.into(), &equilibrium_from(q, hull)) {
        Ok(sl) => {
            for (i, (v, m)) in sl.shear.iter().zip(sl.moment.iter()).take(n).enumerate() {
                // SAFETY: i < n ≤ capacity.
                unsafe {
                    shear_n.add(i).write(*v);
                    moment_nm.add(i).write(*m);
                }
            }
            if !closure.is_null() {
                // SAFETY: `closure` valid for two writes.
                unsafe {
                    closure.write(sl.closure_shear);
                    closure.add(1).write(sl.closure_moment);
                }
            }
            SsmlpStatus::Ok
        }
        // SAFETY: no diagnostics here.
        Err(err) => unsafe { fail(err, statics_arg, core::ptr::null_mut()) },
    }
}

/// IACS UR S11 / ABS rule bending moments for length, breadth (m) and block coefficient.
///
/// # Safety
/// `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_rule_bending(
    length_m: f64,
    breadth_m: f64,
    block_coefficient: f64,
    out: *mut SsmlpRuleBending,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe { ptr::aligned(core::ptr::null_mut(), &[ptr::arg(out, 4)]) } {
        return s;
    }
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let conv = |r: &rules::RuleBending| SsmlpRuleBending {
        reserved: 0,
        c1: r.c1,
        wave_hog_nm: r.wave_hog,
        wave_sag_nm: r.wave_sag,
        still_water_hog_nm: r.still_water_hog,
        still_water_sag_nm: r.still_water_sag,
        wave_hog_lt_ft: nm_to_long_ton_ft(r.wave_hog),
        wave_sag_lt_ft: nm_to_long_ton_ft(r.wave_sag),
        still_water_hog_lt_ft: nm_to_long_ton_ft(r.still_water_hog),
        still_water_sag_lt_ft: nm_to_long_ton_ft(r.still_water_sag),
        flags: r.flags,
    };
    // SAFETY: `out` non-NULL.
    unsafe {
        finish(
            rules::rule_bending(length_m, breadth_m, block_coefficient),
            conv,
            out,
            core::ptr::null_mut(),
            |_| 1,
        )
    }
}

/// Paik & Pedersen's static grounding moment at every station (N·m) for a vertical
/// displacement `z_m` of the point `x_g_m`, hull at drafts (t_a, t_f); `stiffness_n_m` and
/// `reaction_n` may be NULL.
///
/// # Safety
/// Inputs NULL or readable; `moment_nm` NULL or valid for `capacity` writes; the rest NULL or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_paik_pedersen(
    hull: *const SsmlpHull,
    env: *const SsmlpEnvironment,
    draft_aft_m: f64,
    draft_fwd_m: f64,
    x_g_m: f64,
    z_m: f64,
    moment_nm: *mut f64,
    capacity: usize,
    out_len: *mut usize,
    reaction_n: *mut f64,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[
                ptr::arg(hull, 1),
                ptr::arg(env, 2),
                ptr::arg(moment_nm, 7),
                ptr::arg(out_len, 9),
                ptr::arg(reaction_n, 10),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            core::ptr::null_mut(),
            &[ptr::count::<f64>(capacity, 0..=usize::MAX, 8)],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let (Some(h), Some(e)) = (unsafe { hull.as_ref() }, unsafe { ptr::read(env) }) else {
        return SsmlpStatus::NullArgument;
    };
    if out_len.is_null() || moment_nm.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    let n = hull.stations().len();
    // SAFETY: non-NULL.
    unsafe { out_len.write(n) };
    if capacity < n {
        return SsmlpStatus::BufferTooSmall;
    }
    match rules::paik_pedersen(hull, &e.into(), draft_aft_m, draft_fwd_m, x_g_m, z_m) {
        Ok((_, r, sl)) => {
            for (i, m) in sl.moment.iter().take(n).enumerate() {
                // SAFETY: i < n ≤ capacity.
                unsafe { moment_nm.add(i).write(*m) };
            }
            // SAFETY: optional output.
            unsafe { ptr::write_opt(reaction_n, r) };
            SsmlpStatus::Ok
        }
        // SAFETY: no diagnostics.
        Err(err) => unsafe { fail(err, statics_arg, core::ptr::null_mut()) },
    }
}

/// The ground reaction (N) after each water-level change `rise_m[i]` (rise positive) from the
/// grounded state, contact held; levels at or above the refloat rise give 0. Optional
/// `refloat_rise_m` (may be NULL) receives the rise at which the ship floats free.
///
/// # Safety
/// Inputs NULL or readable (`rise_m` for `n` reads); `reaction_n` NULL or valid for `n`
/// writes; `refloat_rise_m`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_tide_reaction(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    grounding: *const SsmlpGrounding,
    rise_m: *const f64,
    n: usize,
    reaction_n: *mut f64,
    refloat_rise_m: *mut f64,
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
                ptr::arg(grounding, 4),
                ptr::arg(rise_m, 5),
                ptr::arg(reaction_n, 7),
                ptr::arg(refloat_rise_m, 8),
                ptr::arg(diag, 9),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe { ptr::counts(diag, &[ptr::count::<f64>(n, 0..=usize::MAX, 6)]) } {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe {
        (
            hull.as_ref(),
            loading.as_ref(),
            ptr::read(env),
            grounding.as_ref(),
            ptr::slice(rise_m, n),
        )
    };
    let (Some(h), Some(l), Some(e), Some(g), Some(rises)) = parts else {
        let arg = [
            hull.is_null(),
            loading.is_null(),
            env.is_null(),
            grounding.is_null(),
        ]
        .iter()
        .position(|n| *n)
        .map_or(5, |i| i as u32 + 1);
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(arg, diag) };
    };
    if n > 0 && reaction_n.is_null() {
        // SAFETY: `diag` NULL or writable.
        return unsafe { null_arg(7, diag) };
    }
    let hull = core_hull(h);
    let (loading, env): (Loading, ssmlp_core::environment::Environment) = (l.into(), e.into());
    let grounding = Grounding::try_from(g);
    let rises_ok = rises.iter().enumerate().try_for_each(|(i, &r)| {
        ssmlp_core::error::finite(Field::Draft, r)
            .map(drop)
            .map_err(|e| e.at_index(i))
    });
    if let Some((k, err)) = first_invalid([
        (1, hull.validate()),
        (2, loading.validate(hull)),
        (3, env.validate()),
        (4, grounding.map(drop)),
        (5, rises_ok),
    ]) {
        // SAFETY: `diag` NULL or writable.
        return unsafe { fail(err, |_| k, diag) };
    }
    let Ok(g) = grounding else {
        return SsmlpStatus::InvalidScenario;
    };
    // What fails from here is the grounding's geometry or observations: argument 4.
    let refloat = match salvage::refloat_rise(hull, &loading, &env, &g) {
        Ok(r) => r,
        // SAFETY: `diag` NULL or writable.
        Err(err) => return unsafe { fail(err, |_| 4, diag) },
    };
    // Compute everything before writing (outputs only on success).
    let mut values = [0.0; 256];
    if n > values.len() {
        // SAFETY: `diag` NULL or writable.
        return unsafe {
            fail(
                ssmlp_core::Error::invalid(Field::Count, n as f64),
                |_| 6,
                diag,
            )
        };
    }
    for (v, &h) in values.iter_mut().zip(rises) {
        *v = if h >= refloat {
            0.0
        } else {
            match salvage::tide_equilibrium(hull, &loading, &env, &g, h) {
                Ok(eq) => eq.reaction,
                Err(ssmlp_core::Error::NotAground { .. }) => 0.0,
                // SAFETY: `diag` NULL or writable.
                Err(err) => return unsafe { fail(err, |_| 4, diag) },
            }
        };
    }
    for (i, v) in values.iter().take(n).enumerate() {
        // SAFETY: i < n, `reaction_n` valid for n writes.
        unsafe { reaction_n.add(i).write(*v) };
    }
    // SAFETY: optional outputs.
    unsafe {
        ptr::write_opt(refloat_rise_m, refloat);
        succeed(diag)
    }
}

/// Change of the ground reaction (N, positive = grows) when `mass_kg` is removed at `x_m`,
/// contact held, from the equilibrium on the contact; `neutral_x_m` (may be NULL) receives
/// the neutral loading point of a single contact (exact hydrostatics, x_F − I_L/(A_w d)).
/// `SSMLP_STATUS_NO_NEUTRAL_POINT` when the contact is at the centre of flotation: there is
/// none (removing weight anywhere changes R by the weight); `*delta_reaction_n` is written,
/// `*neutral_x_m` is not.
///
/// # Safety
/// Inputs NULL or readable; outputs NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_lightering_change(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    grounding: *const SsmlpGrounding,
    mass_kg: f64,
    x_m: f64,
    delta_reaction_n: *mut f64,
    neutral_x_m: *mut f64,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[
                ptr::arg(hull, 1),
                ptr::arg(loading, 2),
                ptr::arg(env, 3),
                ptr::arg(grounding, 4),
                ptr::arg(delta_reaction_n, 7),
                ptr::arg(neutral_x_m, 8),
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
            grounding.as_ref(),
        )
    };
    let (Some(h), Some(l), Some(e), Some(g)) = parts else {
        return SsmlpStatus::NullArgument;
    };
    if delta_reaction_n.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    let (loading, env): (Loading, _) = (l.into(), e.into());
    let r = Grounding::try_from(g).and_then(|g| {
        let d = salvage::lightering_change(hull, &loading, &env, &g, mass_kg, x_m)?;
        let eq = salvage::contact_equilibrium(hull, &loading, &env, &g)?;
        Ok((d, salvage::neutral_loading_point(&eq, eq.reaction_x)))
    });
    match r {
        Ok((d, Some(xn))) => {
            // SAFETY: non-NULL / optional outputs.
            unsafe {
                delta_reaction_n.write(d);
                ptr::write_opt(neutral_x_m, xn);
            }
            SsmlpStatus::Ok
        }
        Ok((d, None)) => {
            // SAFETY: non-NULL.
            unsafe { delta_reaction_n.write(d) };
            SsmlpStatus::NoNeutralPoint
        }
        // SAFETY: no diagnostics.
        Err(err) => unsafe { fail(err, statics_arg, core::ptr::null_mut()) },
    }
}

/// Stability aground of an equilibrium for a KG (m).
///
/// # Safety
/// `equilibrium` NULL or readable; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_stability_aground(
    equilibrium: *const SsmlpEquilibrium,
    kg_m: f64,
    out: *mut SsmlpStabilityAground,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[ptr::arg(equilibrium, 1), ptr::arg(out, 3)],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let Some(q) = (unsafe { equilibrium.as_ref() }) else {
        return SsmlpStatus::NullArgument;
    };
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    if !(kg_m.is_finite() && kg_m > 0.0) {
        return SsmlpStatus::InvalidCentreOfGravity;
    }
    let s = match salvage::stability_aground(&equilibrium_from(q, &Hull::EMPTY), kg_m) {
        Ok(s) => s,
        Err(e) => return status_of(e),
    };
    // SAFETY: non-NULL.
    unsafe {
        out.write(SsmlpStabilityAground {
            kg_virtual_m: s.kg_virtual,
            gm_virtual_m: s.gm_virtual,
            gm_virtual_km_m: s.gm_virtual_km,
            righting_per_rad_nm: s.righting_per_rad,
        })
    };
    SsmlpStatus::Ok
}

/// Freeing force μR + R sin β + s_u A for a reaction (N) on a bottom (`SSMLP_BOTTOM_*`); `mu`
/// ≤ 0 takes the bottom's typical value (overridable defaults, statics.md §2.7); a NaN or
/// infinite `mu` is refused. Each input has its own status: `reaction_n` ground reaction,
/// `bottom` bottom kind, `mu` friction, `slope_rad` bottom slope,
/// `undrained_shear_strength_pa` shear strength, `contact_area_m2` contact area.
///
/// # Safety
/// `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_freeing_force(
    reaction_n: f64,
    bottom: i32,
    mu: f64,
    slope_rad: f64,
    undrained_shear_strength_pa: f64,
    contact_area_m2: f64,
    out: *mut SsmlpFreeingForce,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe { ptr::aligned(core::ptr::null_mut(), &[ptr::arg(out, 7)]) } {
        return s;
    }
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let r = salvage::Bottom::from_code(bottom).and_then(|b| {
        salvage::freeing_force(
            reaction_n,
            b,
            mu,
            slope_rad,
            undrained_shear_strength_pa,
            contact_area_m2,
        )
    });
    let conv = |f: &salvage::FreeingForce| SsmlpFreeingForce {
        mu: f.mu,
        friction_n: f.friction,
        slope_n: f.slope,
        adhesion_n: f.adhesion,
        total_n: f.total,
        total_lt: f.total_lt,
        total_short_tons: f.total_short_tons,
        total_kn: f.total_kn,
    };
    // SAFETY: `out` non-NULL.
    unsafe { finish(r, conv, out, core::ptr::null_mut(), |_| 0) }
}

/// Station `station` of the hull cut at a waterline `waterline_m` above the baseline: beam,
/// draft (to the lowest offset) and immersed area, the section the hydrodynamics take; zeros
/// when it is out of the water. `station` < n_stations.
///
/// # Safety
/// `hull` NULL or readable; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_hull_section(
    hull: *const SsmlpHull,
    station: u32,
    waterline_m: f64,
    out: *mut crate::section::SsmlpSectionShape,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[ptr::arg(hull, 1), ptr::arg(out, 4)],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let Some(h) = (unsafe { hull.as_ref() }) else {
        return SsmlpStatus::NullArgument;
    };
    if out.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    if let Err(e) = hull.validate() {
        // SAFETY: no diagnostics.
        return unsafe { fail(e, |_| 1, core::ptr::null_mut()) };
    }
    if station as usize >= hull.stations().len() {
        return SsmlpStatus::InvalidCount;
    }
    if !waterline_m.is_finite() {
        return SsmlpStatus::InvalidDraftValue;
    }
    let c = hull.section(station as usize, waterline_m);
    if !(c.beam.is_finite() && c.draft.is_finite() && c.area.is_finite()) {
        // A waterline so far from the hull that the area overflows.
        return SsmlpStatus::InvalidDraftValue;
    }
    // SAFETY: non-NULL, writable.
    unsafe {
        out.write(crate::section::SsmlpSectionShape {
            beam_m: c.beam,
            draft_m: c.draft,
            area_m2: c.area,
        })
    };
    SsmlpStatus::Ok
}

/// The free-floating waterline of the loaded hull (no contact): drafts at the
/// perpendiculars such that the displacement equals the mass and LCB = LCG (Newton).
///
/// # Safety
/// Inputs NULL or readable; outputs NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_free_floating(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    draft_aft_m: *mut f64,
    draft_fwd_m: *mut f64,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[
                ptr::arg(hull, 1),
                ptr::arg(loading, 2),
                ptr::arg(env, 3),
                ptr::arg(draft_aft_m, 4),
                ptr::arg(draft_fwd_m, 5),
            ],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract.
    let parts = unsafe { (hull.as_ref(), loading.as_ref(), ptr::read(env)) };
    let (Some(h), Some(l), Some(e)) = parts else {
        return SsmlpStatus::NullArgument;
    };
    if draft_aft_m.is_null() || draft_fwd_m.is_null() {
        return SsmlpStatus::NullArgument;
    }
    let hull = core_hull(h);
    let loading: Loading = l.into();
    let env: ssmlp_core::environment::Environment = e.into();
    let r = hull
        .validate()
        .and_then(|_| env.validate())
        .and_then(|_| loading.validate(hull))
        .and_then(|_| {
            grounding::free_floating(
                hull,
                &env,
                loading.total_mass(hull) * env.gravity_m_s2,
                loading.lcg(hull),
            )
        });
    match r {
        Ok((ta, tf, _)) => {
            // SAFETY: non-NULL, writable.
            unsafe {
                draft_aft_m.write(ta);
                draft_fwd_m.write(tf);
            }
            SsmlpStatus::Ok
        }
        // SAFETY: no diagnostics.
        Err(err) => unsafe { fail(err, statics_arg, core::ptr::null_mut()) },
    }
}

//! The hull through the C ABI: offsets, the built-in forms, hydrostatics at any drafts, a
//! station's section, the free-floating drafts (statics.md §1).

use super::*;

/// Capacity: stations per hull.
pub const SSMLP_MAX_STATIONS: usize = 64;
/// Capacity: offset points per station.
pub const SSMLP_MAX_OFFSETS: usize = 32;
const _: () = assert!(SSMLP_MAX_STATIONS == MAX_STATIONS && SSMLP_MAX_OFFSETS == MAX_OFFSETS);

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
/// Pointers: `out` must be non-NULL and valid for one write of an `SsmlpHull`.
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

/// A box barge of length × breadth × depth with `n_stations` equally spaced stations from
/// −L/2 (AP) to +L/2 (FP), datum midships.
///
/// Pointers: `out` and `diag` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_hull_box(
    length_m: f64,
    breadth_m: f64,
    depth_m: f64,
    n_stations: usize,
    out: *mut SsmlpHull,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(length_m, breadth_m, depth_m, n_stations, out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(out), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    // Check the arguments on a scratch-free path first (outputs only on success), then fill
    // the caller's hull in place: no 33 kB temporary.
    if let Some((k, e)) = first_invalid([
        own(at::length_m, positive(Field::Length, length_m)),
        own(at::breadth_m, positive(Field::SectionBeam, breadth_m)),
        own(at::depth_m, positive(Field::Length, depth_m)),
        own(
            at::n_stations,
            Hull::box_barge_check(length_m, breadth_m, depth_m, n_stations),
        ),
    ]) {
        return diag.fail_at(e, k);
    }
    // SAFETY: `out` valid for one SsmlpHull; zero bytes are a valid Hull (u32/f64 fields),
    // and the layouts are identical (asserted above).
    let h = unsafe {
        core::ptr::write_bytes(out, 0, 1);
        &mut *out.cast::<Hull>()
    };
    match h.fill_box(length_m, breadth_m, depth_m, n_stations) {
        Ok(()) => diag.succeed(),
        Err(e) => {
            *h = Hull::EMPTY;
            diag.fail_at(e, at::n_stations)
        }
    }
}

/// A parametric ship form (the core's `Hull::fill_ship_form`): waterline `B/2 (1 − |ξ|^n)`
/// with `C_w = n/(n+1)`, sectional area coefficient falling from `midship_coefficient` to
/// the ends so the block coefficient is `block_coefficient`, wall-sided above `draft_m`;
/// `n_stations` equally spaced from −L/2 to +L/2. For cases without offsets (the paper's
/// Series 60 tanker).
///
/// Pointers: `out` and `diag` must be NULL or writable.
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
    n_stations: usize,
    out: *mut SsmlpHull,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        length_m,
        breadth_m,
        depth_m,
        draft_m,
        block_coefficient,
        waterplane_coefficient,
        midship_coefficient,
        n_stations,
        out,
        diag
    );
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(out), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    // Each scalar on its own first, then the form as a whole; outputs only on success, and
    // filled in place: no 33 kB temporary.
    let coefficient = |v: f64| {
        if v.is_finite() && v > 0.0 && v <= 1.0 {
            Ok(())
        } else {
            Err(Error::invalid(Field::SectionArea, v))
        }
    };
    if let Some((k, e)) = first_invalid([
        own(at::length_m, positive(Field::Length, length_m)),
        own(at::breadth_m, positive(Field::SectionBeam, breadth_m)),
        own(at::depth_m, positive(Field::Length, depth_m)),
        own(at::draft_m, positive(Field::SectionDraft, draft_m)),
        own(at::block_coefficient, coefficient(block_coefficient)),
        own(
            at::waterplane_coefficient,
            coefficient(waterplane_coefficient),
        ),
        own(at::midship_coefficient, coefficient(midship_coefficient)),
    ]) {
        return diag.fail_at(e, k);
    }
    if let Err(e) = Hull::ship_form_check(
        length_m,
        breadth_m,
        depth_m,
        draft_m,
        block_coefficient,
        waterplane_coefficient,
        midship_coefficient,
        n_stations,
    ) {
        let k = match e {
            Error::Invalid {
                field: Field::Count,
                ..
            } => at::n_stations,
            Error::Invalid {
                field: Field::SectionDraft,
                ..
            } => at::draft_m,
            _ => at::block_coefficient,
        };
        return diag.fail_at(e, k);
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
        n_stations,
    ) {
        Ok(()) => diag.succeed(),
        Err(e) => {
            *h = Hull::EMPTY;
            diag.fail_at(e, at::block_coefficient)
        }
    }
}

/// A hull from plain arrays: `n_stations` positions `x_m`; station i has `n_points[i]`
/// offsets, stored consecutively in `z_m` and `y_m` (station 0's first). Validates.
///
/// Pointers: arrays NULL or valid for the stated reads; `out`, `diag` NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn ssmlp_hull_from_arrays(
    x_m: *const f64,
    n_points: *const usize,
    n_stations: usize,
    z_m: *const f64,
    y_m: *const f64,
    x_ap_m: f64,
    x_fp_m: f64,
    depth_m: f64,
    out: *mut SsmlpHull,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(x_m, n_points, n_stations, z_m, y_m, x_ap_m, x_fp_m, depth_m, out, diag);
    let args = [
        arg!(x_m),
        arg!(n_points),
        arg!(z_m),
        arg!(y_m),
        arg!(out),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(diag, &[count!(f64, n_stations, 0..=MAX_STATIONS)]) {
        return s;
    }
    // SAFETY: forwarded contract.
    let (Some(x), Some(np)) = (unsafe { ptr::slice(x_m, n_stations) }, unsafe {
        ptr::slice(n_points, n_stations)
    }) else {
        return diag.null(if x_m.is_null() { at::x_m } else { at::n_points });
    };
    let mut counts = [0usize; MAX_STATIONS];
    for (c, n) in counts.iter_mut().zip(np) {
        *c = (*n).min(MAX_OFFSETS + 1);
    }
    let total: usize = counts.iter().take(n_stations).sum();
    // SAFETY: forwarded contract.
    let (Some(z), Some(y)) = (unsafe { ptr::slice(z_m, total) }, unsafe {
        ptr::slice(y_m, total)
    }) else {
        return diag.null(if z_m.is_null() { at::z_m } else { at::y_m });
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    if let Some((k, e)) = first_invalid([
        own(at::x_ap_m, finite(Field::Perpendiculars, x_ap_m)),
        own(at::x_fp_m, finite(Field::Perpendiculars, x_fp_m)),
        own(at::depth_m, positive(Field::Length, depth_m)),
    ]) {
        return diag.fail_at(e, k);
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
    let arg_of = |f: Field| match f {
        Field::StationPosition => at::x_m,
        Field::Count => at::n_points,
        Field::OffsetHeight => at::z_m,
        Field::HalfBreadth => at::y_m,
        Field::Perpendiculars => at::x_ap_m,
        _ => at::depth_m,
    };
    match r {
        Ok(h) => {
            // SAFETY: `out` non-NULL and writable.
            unsafe { write_hull(out, &h) };
            diag.succeed()
        }
        Err(e) => diag.fail(e, arg_of),
    }
}

/// Hydrostatics at drafts `draft_aft_m`, `draft_fwd_m` at the perpendiculars.
///
/// Pointers: inputs NULL or readable; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_hydrostatics(
    hull: *const SsmlpHull,
    env: *const SsmlpEnvironment,
    draft_aft_m: f64,
    draft_fwd_m: f64,
    out: *mut SsmlpHydrostatics,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, env, draft_aft_m, draft_fwd_m, out, diag);
    let args = [arg!(hull), arg!(env), arg!(out), arg!(diag)];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let (Some(h), Some(e)) = (unsafe { hull.as_ref() }, unsafe { ptr::read(env) }) else {
        return diag.null(if hull.is_null() { at::hull } else { at::env });
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let hull = core_hull(h);
    let env: Environment = e.into();
    if let Some((k, e)) = first_invalid([
        (at::hull, hull.validate()),
        (at::env, env.validate()),
        own(at::draft_aft_m, finite(Field::Draft, draft_aft_m)),
        own(at::draft_fwd_m, finite(Field::Draft, draft_fwd_m)),
    ]) {
        return diag.fail_at(e, k);
    }
    // SAFETY: `out` non-NULL.
    unsafe {
        finish(
            hull.hydrostatics(&env, draft_aft_m, draft_fwd_m),
            |x| x.into(),
            out,
            diag,
            |_| at::draft_aft_m,
        )
    }
}

/// Station `station` of the hull cut at a waterline `waterline_m` above the baseline: beam,
/// draft (to the lowest offset) and immersed area, the section the hydrodynamics take; zeros
/// when it is out of the water. `station` < n_stations.
///
/// Pointers: `hull` NULL or readable; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_hull_section(
    hull: *const SsmlpHull,
    station: usize,
    waterline_m: f64,
    out: *mut crate::section::SsmlpSectionShape,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, station, waterline_m, out, diag);
    let args = [arg!(hull), arg!(out), arg!(diag)];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let Some(h) = (unsafe { hull.as_ref() }) else {
        return diag.null(at::hull);
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let hull = core_hull(h);
    if let Err(e) = hull.validate() {
        return diag.fail_at(e, at::hull);
    }
    if station >= hull.stations().len() {
        return diag.refuse(SsmlpStatus::InvalidCount, at::station, station as f64);
    }
    let c = hull.section(station, waterline_m);
    if !(waterline_m.is_finite() && c.beam.is_finite() && c.draft.is_finite() && c.area.is_finite())
    {
        // A waterline so far from the hull that the area overflows.
        return diag.refuse(SsmlpStatus::InvalidHullDraft, at::waterline_m, waterline_m);
    }
    // SAFETY: non-NULL, writable.
    unsafe {
        out.write(crate::section::SsmlpSectionShape {
            beam_m: c.beam,
            draft_m: c.draft,
            area_m2: c.area,
        })
    };
    diag.succeed()
}

/// The free-floating waterline of the loaded hull (no contact): drafts at the
/// perpendiculars such that the displacement equals the mass and LCB = LCG (Newton).
///
/// Pointers: inputs NULL or readable; outputs NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_free_floating(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    draft_aft_m: *mut f64,
    draft_fwd_m: *mut f64,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, loading, env, draft_aft_m, draft_fwd_m, diag);
    let args = [
        arg!(hull),
        arg!(loading),
        arg!(env),
        arg!(draft_aft_m),
        arg!(draft_fwd_m),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let parts = unsafe { (hull.as_ref(), loading.as_ref(), ptr::read(env)) };
    let (Some(h), Some(l), Some(e)) = parts else {
        return diag.null(null!(hull, loading, env).unwrap_or(0));
    };
    if let Some(k) = null!(draft_aft_m, draft_fwd_m) {
        return diag.null(k);
    }
    let hull = core_hull(h);
    let loading: Loading = l.into();
    let env: Environment = e.into();
    if let Some((k, e)) = first_invalid([
        (at::hull, hull.validate()),
        (at::loading, loading.validate(hull)),
        (at::env, env.validate()),
    ]) {
        return diag.fail_at(e, k);
    }
    let r = core_grounding::free_floating(
        hull,
        &env,
        loading.total_mass(hull) * env.gravity_m_s2,
        loading.lcg(hull),
    );
    match r {
        Ok((ta, tf, _)) => {
            // SAFETY: non-NULL, writable.
            unsafe {
                draft_aft_m.write(ta);
                draft_fwd_m.write(tf);
            }
            diag.succeed()
        }
        Err(err) => diag.fail_at(err, at::loading),
    }
}

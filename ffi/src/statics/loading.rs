//! The loading through the C ABI: weight along the length, items, KG and radii of gyration.

use super::*;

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

/// The radii of gyration `gyradius_m[3]` (roll, pitch, yaw), each finite and positive.
fn gyradii(g: &[f64]) -> ssmlp_core::Result<[f64; 3]> {
    let mut r = [0.0; 3];
    for (i, (r, &v)) in r.iter_mut().zip(g).enumerate() {
        *r = positive(Field::Length, v).map_err(|e| e.at_index(i))?;
    }
    Ok(r)
}

/// A loading whose weight equals the free-floating displacement at the drafts, spread
/// uniformly (`uniform` ≠ 0) or with the buoyancy; KG and radii of gyration as given.
///
/// Pointers: inputs NULL or readable (`gyradius_m` for 3 reads); `out`, `diag` NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn ssmlp_loading_displacement(
    hull: *const SsmlpHull,
    env: *const SsmlpEnvironment,
    draft_aft_m: f64,
    draft_fwd_m: f64,
    uniform: i32,
    kg_m: f64,
    gyradius_m: *const f64,
    out: *mut SsmlpLoading,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        hull,
        env,
        draft_aft_m,
        draft_fwd_m,
        uniform,
        kg_m,
        gyradius_m,
        out,
        diag
    );
    let args = [
        arg!(hull),
        arg!(env),
        arg!(gyradius_m),
        arg!(out),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let (Some(h), Some(e), Some(g)) = (
        unsafe { hull.as_ref() },
        unsafe { ptr::read(env) },
        unsafe { ptr::slice(gyradius_m, 3) },
    ) else {
        return diag.null(null!(hull, env, gyradius_m).unwrap_or(0));
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let hull = core_hull(h);
    let env: Environment = e.into();
    let g = gyradii(g);
    if let Some((k, e)) = first_invalid([
        (at::hull, hull.validate()),
        (at::env, env.validate()),
        own(at::draft_aft_m, finite(Field::Draft, draft_aft_m)),
        own(at::draft_fwd_m, finite(Field::Draft, draft_fwd_m)),
        own(at::kg_m, finite(Field::CentreOfGravity, kg_m)),
        own(at::gyradius_m, g),
    ]) {
        return diag.fail_at(e, k);
    }
    let r = g.and_then(|g| {
        Loading::displacement_at(hull, &env, draft_aft_m, draft_fwd_m, uniform != 0, kg_m, g)
    });
    // SAFETY: `out` non-NULL.
    unsafe { finish(r, |l| l.into(), out, diag, |_| at::draft_aft_m) }
}

/// `mass_kg` spread uniformly from the first to the last station, KG and radii as given
/// (`gyradius_m[3]`: roll, pitch, yaw).
///
/// Pointers: inputs NULL or readable (`gyradius_m` for 3 reads); `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_loading_uniform(
    hull: *const SsmlpHull,
    mass_kg: f64,
    kg_m: f64,
    gyradius_m: *const f64,
    out: *mut SsmlpLoading,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, mass_kg, kg_m, gyradius_m, out, diag);
    let args = [arg!(hull), arg!(gyradius_m), arg!(out), arg!(diag)];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let (Some(h), Some(g)) = (unsafe { hull.as_ref() }, unsafe {
        ptr::slice(gyradius_m, 3)
    }) else {
        return diag.null(null!(hull, gyradius_m).unwrap_or(0));
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let hull = core_hull(h);
    let g = gyradii(g);
    if let Some((k, e)) = first_invalid([
        (at::hull, hull.validate()),
        own(at::mass_kg, positive(Field::Mass, mass_kg)),
        own(at::kg_m, finite(Field::CentreOfGravity, kg_m)),
        own(at::gyradius_m, g),
    ]) {
        return diag.fail_at(e, k);
    }
    let r = g.and_then(|g| Loading::uniform(hull, mass_kg, kg_m, g));
    // SAFETY: `out` non-NULL.
    unsafe { finish(r, |l| l.into(), out, diag, |_| at::mass_kg) }
}

/// `*out` = `*input` with `mass_kg` (negative removes) spread over [x_start_m, x_end_m];
/// `out` may equal `input`.
///
/// Pointers: inputs NULL or readable; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_loading_add_item(
    hull: *const SsmlpHull,
    input: *const SsmlpLoading,
    mass_kg: f64,
    x_start_m: f64,
    x_end_m: f64,
    out: *mut SsmlpLoading,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, input, mass_kg, x_start_m, x_end_m, out, diag);
    let args = [arg!(hull), arg!(input), arg!(out), arg!(diag)];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let (Some(h), Some(l)) = (unsafe { hull.as_ref() }, unsafe { input.as_ref() }) else {
        return diag.null(null!(hull, input).unwrap_or(0));
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let hull = core_hull(h);
    let mut loading: Loading = l.into();
    if let Some((k, e)) = first_invalid([
        (at::hull, hull.validate()),
        (at::input, loading.validate(hull)),
        own(at::mass_kg, finite(Field::Mass, mass_kg)),
        own(at::x_start_m, finite(Field::StationPosition, x_start_m)),
        own(at::x_end_m, finite(Field::StationPosition, x_end_m)),
    ]) {
        return diag.fail_at(e, k);
    }
    let r = loading
        .add_item(hull, mass_kg, x_start_m, x_end_m)
        .map(|_| loading);
    let arg_of = |f: Field| match f {
        Field::StationPosition | Field::ContactPosition => at::x_start_m,
        _ => at::mass_kg,
    };
    // SAFETY: `out` non-NULL; the input was copied before this write.
    unsafe { finish(r, |l| l.into(), out, diag, arg_of) }
}

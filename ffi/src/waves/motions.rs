//! The motion solve through the C ABI: the 6×6 equation of motion with the soil, per
//! frequency and heading, and the motion of any point (hydrodynamics.md §4).

use super::*;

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

/// Responses (motions at R, contact forces) for every case of the grid from `hydro` (from
/// `ssmlp_wave_hydrodynamics` on the same hull, drafts, R and grid): `out[i_omega *
/// n_headings + i_heading]`. Only the grid's frequencies and its count of headings are read
/// (the headings are in `hydro`'s exciting forces). The condition's soils, embedments and
/// reactions may differ from those the hydrodynamics were computed with (reuse across soils).
/// Filled in place; on failure the output holds zeros.
///
/// Pointers: `hull`, `cond`, `grid` NULL or readable, the grid's arrays valid for their counts;
/// `hydro` NULL or valid for `n_omegas·n_headings` reads; `out` NULL or valid for `capacity`
/// writes and overlapping no input; `out_len`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_responses(
    hull: *const SsmlpHull,
    cond: *const SsmlpCondition,
    grid: *const SsmlpWaveGrid,
    hydro: *const SsmlpHydrodynamics,
    out: *mut SsmlpResponse,
    capacity: usize,
    out_len: *mut usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, cond, grid, hydro, out, capacity, out_len, diag);
    let args = [
        arg!(hull),
        arg!(cond),
        arg!(grid),
        arg!(hydro),
        arg!(out),
        arg!(out_len),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(diag, &[count!(SsmlpResponse, capacity, 0..=usize::MAX)]) {
        return s;
    }
    // The grid's counts are checked before any NULL is reported, as every count.
    // SAFETY: forwarded contract.
    let g = match unsafe { grid_arg(grid, at::grid, diag) } {
        Ok(g) => g,
        Err(st) => return st,
    };
    // SAFETY: forwarded contract.
    let (Some(h), Some(c), Some(g)) = (unsafe { (hull.as_ref(), cond.as_ref(), g) }) else {
        return diag.null(null!(hull, cond, grid).unwrap_or(0));
    };
    // SAFETY: forwarded contract; `SsmlpHydrodynamics` has the layout of `Hydrodynamics`.
    let Some(hy) = (unsafe { ptr::slice(hydro.cast::<Hydrodynamics>(), g.cases) }) else {
        return diag.null(at::hydro);
    };
    let (om, n_headings) = (g.omegas, g.headings.len());
    let at_out = [at::out, at::capacity, at::out_len];
    // SAFETY: forwarded contract; `SsmlpResponse` has the layout of `Response`.
    let out = match unsafe {
        bulk_output(
            out.cast::<Response>(),
            capacity,
            out_len,
            g.cases,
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
        Field::Frequency => at::grid,
        Field::MatrixEntry | Field::RightHandSide => at::hydro,
        f => condition_field(f, at::hull, at::cond),
    };
    let r = condition(hull, c, &mut buf).and_then(|cond| {
        // The condition first, so that its errors keep their own index (a matrix entry, a
        // contact), not a case's.
        dynamics::validate(&cond)?;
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
pub(crate) fn response_check(r: &Response) -> ssmlp_core::Result<()> {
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

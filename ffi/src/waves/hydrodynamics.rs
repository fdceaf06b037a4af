//! Strip integrals through the C ABI: added mass, damping and exciting forces over a
//! frequency × heading grid, and the per-station record the loads and the time domain reuse
//! (hydrodynamics.md §4–5).

use super::*;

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

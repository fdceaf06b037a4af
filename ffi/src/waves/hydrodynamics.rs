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
/// recorded sweep keeps them for the sectional loads (`SsmlpWaveRecord`).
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

/// What a sweep keeps per station for the sectional loads: `strips[i_station · n_omegas +
/// i_omega]` and `forces[(i_station · n_omegas + i_omega) · n_headings + i_heading]`, lengths
/// from `ssmlp_wave_record_lengths`. `ssmlp_wave_hydrodynamics` fills the buffers when handed a
/// record (`n_strips`, `n_forces` are then their capacities); `ssmlp_wave_loads` reads them
/// in place of solving the sections again (the counts are then the lengths, exactly).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct SsmlpWaveRecord {
    /// The strip records.
    pub strips: *mut SsmlpStripRecord,
    /// Number of strip records.
    pub n_strips: usize,
    /// The station forces.
    pub forces: *mut SsmlpStationForce,
    /// Number of station forces.
    pub n_forces: usize,
}

const _: () = assert!(core::mem::size_of::<SsmlpWaveRecord>() == 4 * core::mem::size_of::<usize>());

/// The places of a record's members in the argument that holds it, from `base`: strips,
/// n_strips, forces, n_forces.
pub(crate) fn record_members(base: u32) -> [u32; 4] {
    use core::mem::offset_of;
    [
        base + member(offset_of!(SsmlpWaveRecord, strips)),
        base + member(offset_of!(SsmlpWaveRecord, n_strips)),
        base + member(offset_of!(SsmlpWaveRecord, forces)),
        base + member(offset_of!(SsmlpWaveRecord, n_forces)),
    ]
}

/// The lengths of the buffers of an `SsmlpWaveRecord` for a hull of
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

/// Hydrodynamics of the condition for every case of the grid:
/// `out[i_omega * n_headings + i_heading]`, `capacity` entries; `*out_len` = the number
/// needed (also on `SSMLP_STATUS_BUFFER_TOO_SMALL`). Each section is prepared once for the
/// whole grid: pass every frequency in one call. With a `record`, also keeps per station what
/// the sectional loads need, so that `ssmlp_wave_loads` computes them without solving any
/// section again (the loads then cost a few per cent of the sweep instead of a second sweep).
/// Filled in place; on failure every output holds zeros.
///
/// Pointers: `hull`, `cond`, `grid` NULL or readable, the grid's arrays valid for their counts;
/// `ws` NULL or an initialised workspace not used concurrently; `out` NULL or valid for
/// `capacity` writes and overlapping no input; `out_len`, `diag` NULL or writable; `record`
/// NULL (no record) or readable, its buffers valid for their capacities of writes and
/// overlapping no input or output.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_hydrodynamics(
    hull: *const SsmlpHull,
    cond: *const SsmlpCondition,
    grid: *const SsmlpWaveGrid,
    ws: *mut SsmlpWaveWorkspace,
    out: *mut SsmlpHydrodynamics,
    capacity: usize,
    out_len: *mut usize,
    record: *const SsmlpWaveRecord,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, cond, grid, ws, out, capacity, out_len, record, diag);
    let args = [
        arg!(hull),
        arg!(cond),
        arg!(grid),
        arg!(ws),
        arg!(out),
        arg!(out_len),
        arg!(record),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(
        diag,
        &[count!(SsmlpHydrodynamics, capacity, 0..=usize::MAX)],
    ) {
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
    // SAFETY: forwarded contract.
    let ws = match unsafe { workspace(ws) } {
        Ok(w) => w,
        Err(st) => return diag.refuse(st, at::ws, f64::NAN),
    };
    // SAFETY: forwarded contract; `SsmlpHydrodynamics` has the layout of `Hydrodynamics`.
    let out = match unsafe {
        bulk_output(
            out.cast::<Hydrodynamics>(),
            capacity,
            out_len,
            g.cases,
            [at::out, at::capacity, at::out_len],
            diag,
        )
    } {
        Ok(o) => o,
        Err(st) => return st,
    };
    let hull = core_hull(h);
    if let Err(e) = hull.validate() {
        out.fill(Hydrodynamics::ZERO);
        return diag.fail_at(e, at::hull);
    }
    let (ls, lf) = SweepRecord::lengths(hull.stations().len(), g.omegas.len(), g.headings.len());
    // SAFETY: forwarded contract.
    let rec = match unsafe { record.as_ref() } {
        None => None,
        // SAFETY: forwarded contract.
        Some(r) => match unsafe { record_output(r, ls, lf, at::record, diag) } {
            Ok(p) => Some(p),
            Err(st) => {
                out.fill(Hydrodynamics::ZERO);
                return st;
            }
        },
    };
    let mut buf = [PLACEHOLDER; MAX_CONTACTS];
    let arg = |f: Field| match f {
        Field::Frequency | Field::Heading => at::grid,
        f => condition_field(f, at::hull, at::cond),
    };
    let (om, mu) = (g.omegas, g.headings);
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

/// The buffers of record `r` (held by the argument at `at`) as the core's types, `ls` strip
/// records and `lf` station forces long.
///
/// Pointers: `r`'s buffers NULL or valid for their capacities of writes, overlapping nothing.
unsafe fn record_output<'a>(
    r: &SsmlpWaveRecord,
    ls: usize,
    lf: usize,
    at: u32,
    diag: Diag,
) -> Result<(&'a mut [StripRecord], &'a mut [[C64; 4]]), SsmlpStatus> {
    let [strips, n_strips, forces, n_forces] = record_members(0);
    // SAFETY: forwarded contract; `SsmlpStripRecord` and `SsmlpStationForce` have the
    // layouts of `StripRecord` and `[C64; 4]`.
    unsafe {
        let st = member_output(
            r.strips.cast::<StripRecord>(),
            r.n_strips,
            ls,
            at,
            [strips, n_strips],
            diag,
        )?;
        let fo = member_output(
            r.forces.cast::<[C64; 4]>(),
            r.n_forces,
            lf,
            at,
            [forces, n_forces],
            diag,
        )?;
        Ok((st, fo))
    }
}

//! Sectional loads in waves through the C ABI: shear and bending moment at every station
//! from the motions, the strips and the contacts (hydrodynamics.md §8, wave-loads.md).

use super::*;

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

/// Stations of `SsmlpSectionalLoads` (= `SSMLP_MAX_STATIONS`).
pub const SSMLP_MAX_STATIONS_LOADS: usize = 64;
const _: () = assert!(SSMLP_MAX_STATIONS_LOADS == MAX_STATIONS);

/// A sweep as the sectional loads take it: its grid, the hydrodynamics and responses of
/// every case of the grid (`n_omegas · n_headings` each, from `ssmlp_wave_hydrodynamics` and
/// `ssmlp_wave_responses` on the same hull, drafts and R), and its record: with
/// `record.strips` NULL the sections are prepared and solved again in a workspace; with the
/// record of the same sweep, nothing is solved and no workspace is needed.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct SsmlpWaveSweep {
    /// The frequencies and headings.
    pub grid: SsmlpWaveGrid,
    /// Hydrodynamics of every case.
    pub hydro: *const SsmlpHydrodynamics,
    /// Responses of every case.
    pub responses: *const SsmlpResponse,
    /// The sweep's record (`strips` NULL: none).
    pub record: SsmlpWaveRecord,
}

const _: () = assert!(core::mem::size_of::<SsmlpWaveSweep>() == 10 * core::mem::size_of::<usize>());

/// A sweep's arrays, checked.
struct Sweep<'a> {
    grid: Grid<'a>,
    hydro: &'a [Hydrodynamics],
    responses: &'a [Response],
    /// The record's strips and forces, when there is one.
    record: Option<(&'a [StripRecord], &'a [[C64; 4]])>,
}

/// The arrays of sweep `s`, held by the argument at `at`, and the places of its record's
/// members.
///
/// Pointers: `s`'s arrays NULL or valid for reads of their counts.
unsafe fn read_sweep<'a>(
    s: &SsmlpWaveSweep,
    at: u32,
    diag: Diag,
) -> Result<Sweep<'a>, SsmlpStatus> {
    use core::mem::offset_of;
    let place = |offset: usize| member(offset);
    // SAFETY: forwarded contract.
    let grid = unsafe { read_grid(&s.grid, at, place(offset_of!(SsmlpWaveSweep, grid)), diag)? };
    let n = grid.cases;
    let at_hydro = place(offset_of!(SsmlpWaveSweep, hydro));
    let at_responses = place(offset_of!(SsmlpWaveSweep, responses));
    // SAFETY: forwarded contract; `SsmlpHydrodynamics` and `SsmlpResponse` have the layouts
    // of `Hydrodynamics` and `Response` (asserted in the module); the count fits (the grid).
    let (hydro, responses) = unsafe {
        (
            member_slice(s.hydro.cast::<Hydrodynamics>(), n, at, [at_hydro; 2], diag)?,
            member_slice(
                s.responses.cast::<Response>(),
                n,
                at,
                [at_responses; 2],
                diag,
            )?,
        )
    };
    let r = &s.record;
    let [strips, n_strips, forces, n_forces] =
        record_members(place(offset_of!(SsmlpWaveSweep, record)));
    let record = if r.strips.is_null() && r.forces.is_null() {
        None
    } else {
        // SAFETY: forwarded contract; `SsmlpStripRecord` and `SsmlpStationForce` have the
        // layouts of `StripRecord` and `[C64; 4]`.
        unsafe {
            Some((
                member_slice(
                    r.strips.cast_const().cast::<StripRecord>(),
                    r.n_strips,
                    at,
                    [strips, n_strips],
                    diag,
                )?,
                member_slice(
                    r.forces.cast_const().cast::<[C64; 4]>(),
                    r.n_forces,
                    at,
                    [forces, n_forces],
                    diag,
                )?,
            ))
        }
    };
    Ok(Sweep {
        grid,
        hydro,
        responses,
        record,
    })
}

/// Sectional loads for every case of a sweep, moments about the axis `axis_z_m` above the
/// baseline: `out[i_omega * n_headings + i_heading]`. Without the sweep's record, each
/// section is prepared once for the grid and solved again in `ws`; with it, nothing is solved
/// (`ws` may be NULL) and the record's counts must be its lengths from
/// `ssmlp_wave_record_lengths`. Filled in place; on failure the output holds zeros.
///
/// Pointers: `hull`, `loading`, `cond`, `sweep` NULL or readable, the sweep's arrays valid for
/// their counts; `ws` NULL or an initialised workspace not used concurrently; `out` NULL or
/// valid for `capacity` writes and overlapping no input; `out_len`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_loads(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    cond: *const SsmlpCondition,
    sweep: *const SsmlpWaveSweep,
    axis_z_m: f64,
    ws: *mut SsmlpWaveWorkspace,
    out: *mut SsmlpSectionalLoads,
    capacity: usize,
    out_len: *mut usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, loading, cond, sweep, axis_z_m, ws, out, capacity, out_len, diag);
    let args = [
        arg!(hull),
        arg!(loading),
        arg!(cond),
        arg!(sweep),
        arg!(ws),
        arg!(out),
        arg!(out_len),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(
        diag,
        &[count!(SsmlpSectionalLoads, capacity, 0..=usize::MAX)],
    ) {
        return s;
    }
    // The sweep's counts are checked before any NULL is reported, as every count.
    // SAFETY: forwarded contract.
    let sw = match unsafe { sweep.as_ref().map(|s| read_sweep(s, at::sweep, diag)) } {
        Some(Ok(s)) => Some(s),
        Some(Err(st)) => return st,
        None => None,
    };
    // SAFETY: forwarded contract.
    let parts = unsafe { (hull.as_ref(), loading.as_ref(), cond.as_ref(), sw) };
    let (Some(h), Some(l), Some(c), Some(sw)) = parts else {
        return diag.null(null!(hull, loading, cond, sweep).unwrap_or(0));
    };
    // Where the strips come from: the record, values checked, or the workspace.
    let engine = match sw.record {
        Some((st, fo)) => {
            let strips_ok = st
                .iter()
                .enumerate()
                .try_for_each(|(i, s)| s.validate().map_err(|e| e.at_index(i)));
            let values = fo.iter().flatten().flat_map(|z| [z.re, z.im]);
            let forces_ok =
                ssmlp_core::error::all_finite(values, Field::SectionCoefficient, f64::NAN);
            if let Err(e) = strips_ok.and(forces_ok) {
                return diag.fail_at(e, at::sweep);
            }
            Engine::Record(st, fo)
        }
        // SAFETY: forwarded contract.
        None => match unsafe { workspace(ws) } {
            Ok(w) => Engine::Solve(w),
            Err(st) => return diag.refuse(st, at::ws, f64::NAN),
        },
    };
    // SAFETY: forwarded contract; `SsmlpSectionalLoads` has the layout of `SectionalLoads`.
    let out = match unsafe {
        bulk_output(
            out.cast::<SectionalLoads>(),
            capacity,
            out_len,
            sw.grid.cases,
            [at::out, at::capacity, at::out_len],
            diag,
        )
    } {
        Ok(o) => o,
        Err(status) => return status,
    };
    let at = LoadsAt {
        hull: at::hull,
        loading: at::loading,
        cond: at::cond,
        sweep: at::sweep,
        axis_z_m: at::axis_z_m,
    };
    loads_into(h, l, c, &sw, axis_z_m, engine, out, at, diag)
}

/// The positions of `ssmlp_wave_loads`' inputs, for the checks after the pointers'.
struct LoadsAt {
    hull: u32,
    loading: u32,
    cond: u32,
    sweep: u32,
    axis_z_m: u32,
}

/// Where the sectional loads' strips come from, checked.
enum Engine<'a> {
    /// Prepare and solve every section again in the workspace.
    Solve(&'a mut WaveScratch),
    /// A recorded sweep's strips and forces.
    Record(&'a [StripRecord], &'a [[C64; 4]]),
}

/// The engine of `ssmlp_wave_loads`, after the pointers' checks.
#[allow(clippy::too_many_arguments)]
fn loads_into(
    h: &SsmlpHull,
    l: &SsmlpLoading,
    c: &SsmlpCondition,
    sw: &Sweep,
    axis_z_m: f64,
    engine: Engine,
    out: &mut [SectionalLoads],
    at: LoadsAt,
    diag: Diag,
) -> SsmlpStatus {
    let (om, mu, hy, rs) = (sw.grid.omegas, sw.grid.headings, sw.hydro, sw.responses);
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
        (at.sweep, hydro_ok),
        (at.sweep, responses_ok),
        (
            at.axis_z_m,
            ssmlp_core::error::finite(Field::LoadAxis, axis_z_m).map(drop),
        ),
    ]) {
        out.fill(SectionalLoads::ZERO);
        return diag.fail_at(err, k);
    }
    let r = match engine {
        Engine::Solve(ws) => condition(hull, c, &mut buf).and_then(|cond| {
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
        }),
        Engine::Record(st, fo) => {
            // The record's lengths are checked first: a record of another grid is the
            // record's error.
            let (ls, lf) = SweepRecord::lengths(hull.stations().len(), om.len(), mu.len());
            let at_record = member(core::mem::offset_of!(SsmlpWaveSweep, record));
            let [_, at_n_strips, _, at_n_forces] = record_members(at_record);
            if st.len() != ls {
                return fail_count(out, diag, at.sweep, at_n_strips, st.len());
            }
            if fo.len() != lf {
                return fail_count(out, diag, at.sweep, at_n_forces, fo.len());
            }
            condition(hull, c, &mut buf).and_then(|cond| {
                wave_loads::sectional_loads_recorded(
                    &cond, &loading, om, mu, hy, rs, st, fo, axis_z_m, out,
                )
            })
        }
    };
    let arg = |f: Field| match f {
        Field::Mass | Field::CentreOfGravity => at.loading,
        Field::Frequency | Field::Heading | Field::Count => at.sweep,
        Field::ReferencePoint => at.cond,
        Field::LoadAxis => at.axis_z_m,
        f => condition_field(f, at.hull, at.cond),
    };
    match r {
        Ok(()) => diag.succeed(),
        Err(e) => {
            out.fill(SectionalLoads::ZERO);
            diag.fail(e, arg)
        }
    }
}

/// A record whose count `n` (member `place` of the argument at `at`) is not the length the
/// sweep needs: `INVALID_COUNT`, the output zeroed.
fn fail_count(
    out: &mut [SectionalLoads],
    diag: Diag,
    at: u32,
    place: u32,
    n: usize,
) -> SsmlpStatus {
    out.fill(SectionalLoads::ZERO);
    diag.refuse_member(SsmlpStatus::InvalidCount, at, place, n as f64)
}

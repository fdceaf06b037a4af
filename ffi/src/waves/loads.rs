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

/// The positions of the arguments the two loads entry points share (the same names in
/// both).
struct LoadsAt {
    hull: u32,
    loading: u32,
    cond: u32,
    omegas_rad_s: u32,
    n_omegas: u32,
    headings_rad: u32,
    n_headings: u32,
    hydro: u32,
    responses: u32,
    axis_z_m: u32,
    out: [u32; 3],
}

/// The `LoadsAt` of the calling entry point, from its `at` module.
macro_rules! loads_at {
    () => {
        LoadsAt {
            hull: at::hull,
            loading: at::loading,
            cond: at::cond,
            omegas_rad_s: at::omegas_rad_s,
            n_omegas: at::n_omegas,
            headings_rad: at::headings_rad,
            n_headings: at::n_headings,
            hydro: at::hydro,
            responses: at::responses,
            axis_z_m: at::axis_z_m,
            out: [at::out, at::capacity, at::out_len],
        }
    };
}

/// Sectional loads for every entry of a sweep (hydrodynamics and responses of the same grid),
/// moments about the axis `axis_z_m` above the baseline: `out[i_omega * n_headings +
/// i_heading]`. Each section is prepared once for the grid. Filled in place; on failure the
/// output holds zeros.
///
/// Pointers: `hull`, `loading`, `cond` NULL or readable; arrays NULL or valid for their counts
/// (`hydro`, `responses`: `n_omegas·n_headings`); `ws` an initialised workspace not used
/// concurrently; `out` NULL or valid for `capacity` writes and overlapping no input;
/// `out_len`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_loads(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    cond: *const SsmlpCondition,
    omegas_rad_s: *const f64,
    n_omegas: usize,
    headings_rad: *const f64,
    n_headings: usize,
    hydro: *const SsmlpHydrodynamics,
    responses: *const SsmlpResponse,
    axis_z_m: f64,
    ws: *mut SsmlpWaveWorkspace,
    out: *mut SsmlpSectionalLoads,
    capacity: usize,
    out_len: *mut usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        hull,
        loading,
        cond,
        omegas_rad_s,
        n_omegas,
        headings_rad,
        n_headings,
        hydro,
        responses,
        axis_z_m,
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
                arg!(loading),
                arg!(cond),
                arg!(omegas_rad_s),
                arg!(headings_rad),
                arg!(hydro),
                arg!(responses),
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
            count!(SsmlpSectionalLoads, capacity, 0..=usize::MAX),
        ],
    ) {
        return s;
    }
    // SAFETY: forwarded contract.
    unsafe {
        loads_into(
            hull,
            loading,
            cond,
            omegas_rad_s,
            n_omegas,
            headings_rad,
            n_headings,
            hydro,
            responses,
            axis_z_m,
            LoadSource::Solve(ws, at::ws),
            out,
            capacity,
            out_len,
            loads_at!(),
            diag,
        )
    }
}

/// `ssmlp_wave_loads` from the record of `ssmlp_wave_hydro_recorded` on the same
/// hull, drafts, R and grid: no section is prepared or solved (no workspace needed).
/// `strips` and `forces` hold exactly the lengths of `ssmlp_wave_record_lengths`. Filled in
/// place; on failure the output holds zeros.
///
/// Pointers: `hull`, `loading`, `cond` NULL or readable; arrays NULL or valid for their counts
/// (`hydro`, `responses`: `n_omegas·n_headings`; `strips`: `n_strips`; `forces`:
/// `n_forces`); `out` NULL or valid for `capacity` writes and overlapping no input;
/// `out_len`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_wave_loads_recorded(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    cond: *const SsmlpCondition,
    omegas_rad_s: *const f64,
    n_omegas: usize,
    headings_rad: *const f64,
    n_headings: usize,
    hydro: *const SsmlpHydrodynamics,
    responses: *const SsmlpResponse,
    strips: *const SsmlpStripRecord,
    n_strips: usize,
    forces: *const SsmlpStationForce,
    n_forces: usize,
    axis_z_m: f64,
    out: *mut SsmlpSectionalLoads,
    capacity: usize,
    out_len: *mut usize,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        hull,
        loading,
        cond,
        omegas_rad_s,
        n_omegas,
        headings_rad,
        n_headings,
        hydro,
        responses,
        strips,
        n_strips,
        forces,
        n_forces,
        axis_z_m,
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
                arg!(loading),
                arg!(cond),
                arg!(omegas_rad_s),
                arg!(headings_rad),
                arg!(hydro),
                arg!(responses),
                arg!(strips),
                arg!(forces),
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
            count!(SsmlpStripRecord, n_strips, 0..=usize::MAX),
            count!(SsmlpStationForce, n_forces, 0..=usize::MAX),
            count!(SsmlpSectionalLoads, capacity, 0..=usize::MAX),
        ],
    ) {
        return s;
    }
    let source = LoadSource::Record {
        strips,
        n_strips,
        forces,
        n_forces,
        at: [at::strips, at::n_strips, at::forces, at::n_forces],
    };
    // SAFETY: forwarded contract.
    unsafe {
        loads_into(
            hull,
            loading,
            cond,
            omegas_rad_s,
            n_omegas,
            headings_rad,
            n_headings,
            hydro,
            responses,
            axis_z_m,
            source,
            out,
            capacity,
            out_len,
            loads_at!(),
            diag,
        )
    }
}

/// Where the sectional loads' strips come from, with the positions of the arguments that
/// hold it: solved again in the workspace, or a record.
enum LoadSource {
    /// Prepare and solve every section again in the workspace.
    Solve(*mut SsmlpWaveWorkspace, u32),
    /// A recorded sweep's strips and forces.
    Record {
        strips: *const SsmlpStripRecord,
        n_strips: usize,
        forces: *const SsmlpStationForce,
        n_forces: usize,
        at: [u32; 4],
    },
}

/// The checked form of a `LoadSource`.
enum Engine<'a> {
    Solve(&'a mut WaveScratch),
    /// The record's strips and forces, and the positions of their lengths.
    Record(&'a [StripRecord], &'a [[C64; 4]], [u32; 2]),
}

/// The engine of `ssmlp_wave_loads` and `ssmlp_wave_loads_recorded`, which share their
/// first nine arguments and `axis_z_m`; the argument positions reported for the outputs and
/// for `source` are each entry point's own.
///
/// Pointers: as `ssmlp_wave_loads` for the shared arguments; `source` as its entry point says.
#[allow(clippy::too_many_arguments)]
unsafe fn loads_into(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    cond: *const SsmlpCondition,
    omegas_rad_s: *const f64,
    n_omegas: usize,
    headings_rad: *const f64,
    n_headings: usize,
    hydro: *const SsmlpHydrodynamics,
    responses: *const SsmlpResponse,
    axis_z_m: f64,
    source: LoadSource,
    out: *mut SsmlpSectionalLoads,
    capacity: usize,
    out_len: *mut usize,
    at: LoadsAt,
    diag: Diag,
) -> SsmlpStatus {
    let needed = n_omegas.checked_mul(n_headings);
    let Some(needed) = needed.filter(|&n| ptr::fits::<SsmlpHydrodynamics>(n)) else {
        return diag.refuse(SsmlpStatus::InvalidCount, at.n_headings, n_headings as f64);
    };
    // SAFETY: forwarded contract; layouts asserted above.
    let parts = unsafe {
        (
            hull.as_ref(),
            loading.as_ref(),
            cond.as_ref(),
            ptr::slice(omegas_rad_s, n_omegas),
            ptr::slice(headings_rad, n_headings),
            ptr::slice(hydro.cast::<Hydrodynamics>(), needed),
            ptr::slice(responses.cast::<Response>(), needed),
        )
    };
    let (Some(h), Some(l), Some(c), Some(om), Some(mu), Some(hy), Some(rs)) = parts else {
        let k = ptr::first_null(&[
            (hull.is_null(), at.hull),
            (loading.is_null(), at.loading),
            (cond.is_null(), at.cond),
            (omegas_rad_s.is_null(), at.omegas_rad_s),
            (headings_rad.is_null(), at.headings_rad),
            (hydro.is_null(), at.hydro),
        ]);
        return diag.null(k.unwrap_or(at.responses));
    };
    // Where the strips come from, checked (a record's slices are present or NULL).
    let engine = match source {
        // SAFETY: forwarded contract.
        LoadSource::Solve(ws, at_ws) => match unsafe { workspace(ws) } {
            Ok(w) => Engine::Solve(w),
            Err(st) => return diag.refuse(st, at_ws, f64::NAN),
        },
        LoadSource::Record {
            strips,
            n_strips,
            forces,
            n_forces,
            at: [at_strips, at_n_strips, at_forces, at_n_forces],
        } => {
            // SAFETY: forwarded contract; layouts asserted above.
            let r = unsafe {
                (
                    ptr::slice(strips.cast::<StripRecord>(), n_strips),
                    ptr::slice(forces.cast::<[C64; 4]>(), n_forces),
                )
            };
            let forces_ok = |fo: &[[C64; 4]]| {
                let values = fo.iter().flatten().flat_map(|z| [z.re, z.im]);
                ssmlp_core::error::all_finite(values, Field::SectionCoefficient, f64::NAN)
            };
            match r {
                (Some(st), Some(fo)) => {
                    let strips_ok = st
                        .iter()
                        .enumerate()
                        .try_for_each(|(i, s)| s.validate().map_err(|e| e.at_index(i)));
                    if let Some((k, e)) =
                        first_invalid([(at_strips, strips_ok), (at_forces, forces_ok(fo))])
                    {
                        return diag.fail_at(e, k);
                    }
                    Engine::Record(st, fo, [at_n_strips, at_n_forces])
                }
                (None, _) => return diag.null(at_strips),
                (_, None) => return diag.null(at_forces),
            }
        }
    };
    // SAFETY: forwarded contract; `SsmlpSectionalLoads` has the layout of `SectionalLoads`.
    let out = match unsafe {
        bulk_output(
            out.cast::<SectionalLoads>(),
            capacity,
            out_len,
            needed,
            at.out,
            diag,
        )
    } {
        Ok(o) => o,
        Err(status) => return status,
    };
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
        (at.hydro, hydro_ok),
        (at.responses, responses_ok),
        (
            at.axis_z_m,
            ssmlp_core::error::finite(Field::LoadAxis, axis_z_m).map(drop),
        ),
    ]) {
        out.fill(SectionalLoads::ZERO);
        return diag.fail_at(err, k);
    }
    let r = match engine {
        Engine::Solve(ws) => condition(hull, c, &mut buf)
            .and_then(|cond| {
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
            })
            .map_err(|e| (e, None)),
        Engine::Record(st, fo, [at_n_strips, at_n_forces]) => {
            // The record's lengths are checked first: a record of another grid is the
            // record's error.
            let (ls, lf) = SweepRecord::lengths(hull.stations().len(), n_omegas, n_headings);
            if st.len() != ls {
                Err((
                    Error::invalid(Field::Count, st.len() as f64),
                    Some(at_n_strips),
                ))
            } else if fo.len() != lf {
                Err((
                    Error::invalid(Field::Count, fo.len() as f64),
                    Some(at_n_forces),
                ))
            } else {
                condition(hull, c, &mut buf)
                    .and_then(|cond| {
                        wave_loads::sectional_loads_recorded(
                            &cond, &loading, om, mu, hy, rs, st, fo, axis_z_m, out,
                        )
                    })
                    .map_err(|e| (e, None))
            }
        }
    };
    let arg = |f: Field| match f {
        Field::Mass | Field::CentreOfGravity => at.loading,
        Field::Frequency => at.omegas_rad_s,
        Field::Heading => at.headings_rad,
        Field::Count => at.n_omegas,
        Field::ReferencePoint => at.cond,
        Field::LoadAxis => at.axis_z_m,
        f => condition_field(f, at.hull, at.cond),
    };
    match r {
        Ok(()) => diag.succeed(),
        Err((e, k)) => {
            out.fill(SectionalLoads::ZERO);
            match k {
                Some(k) => diag.fail_at(e, k),
                None => diag.fail(e, arg),
            }
        }
    }
}

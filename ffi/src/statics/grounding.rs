//! Grounding through the C ABI: the four scenarios, the equilibrium from drafts or depths,
//! lost buoyancy and the still-water loads (statics.md §2).

use super::*;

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

/// The (hull, loading, env, grounding) arguments read and each checked on its own, in
/// order; the error names the position of the first that fails.
pub(crate) struct Grounded<'a> {
    /// The hull.
    pub(crate) hull: &'a Hull,
    /// The loading.
    pub(crate) loading: Loading,
    /// The water.
    pub(crate) env: Environment,
    /// The scenario and what was observed.
    pub(crate) grounding: Grounding,
}

/// Read and check the grounded-ship arguments at positions `at`.
///
/// Pointers: each pointer NULL or readable.
pub(crate) unsafe fn grounded<'a>(
    diag: Diag,
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    grounding: *const SsmlpGrounding,
    at: StaticsAt,
) -> Result<Grounded<'a>, SsmlpStatus> {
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
        let k = ptr::first_null(&[
            (hull.is_null(), at.hull),
            (loading.is_null(), at.loading),
            (env.is_null(), at.env),
            (grounding.is_null(), at.rest),
        ]);
        return Err(diag.null(k.unwrap_or(0)));
    };
    let hull = core_hull(h);
    let (loading, env): (Loading, Environment) = (l.into(), e.into());
    let g = Grounding::try_from(g);
    if let Some((k, e)) = first_invalid([
        (at.hull, hull.validate()),
        (at.loading, loading.validate(hull)),
        (at.env, env.validate()),
        (at.rest, g.map(drop)),
    ]) {
        return Err(diag.fail_at(e, k));
    }
    match g {
        Ok(grounding) => Ok(Grounded {
            hull,
            loading,
            env,
            grounding,
        }),
        Err(e) => Err(diag.fail_at(e, at.rest)),
    }
}

/// The grounded equilibrium: ground reaction, its centre and distribution, the grounded
/// waterline and the contact patch. `SSMLP_STATUS_REACTION_OUTSIDE_CONTACT` when the
/// observations put the centre of reaction outside the contact; `SSMLP_STATUS_NOT_AGROUND`
/// when the reaction would be negative.
///
/// Pointers: inputs NULL or readable; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_ground_equilibrium(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    grounding: *const SsmlpGrounding,
    out: *mut SsmlpEquilibrium,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, loading, env, grounding, out, diag);
    let args = [
        arg!(hull),
        arg!(loading),
        arg!(env),
        arg!(grounding),
        arg!(out),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    let at = statics_at!();
    // SAFETY: forwarded contract.
    let g = match unsafe { grounded(diag, hull, loading, env, grounding, at) } {
        Ok(g) => g,
        Err(s) => return s,
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let r = core_grounding::equilibrium(g.hull, &g.loading, &g.env, &g.grounding);
    // SAFETY: `out` non-NULL.
    unsafe { finish(r, |q| q.into(), out, diag, |f| at.of(f)) }
}

/// The lost-buoyancy reaction at observed drafts, before any contact check: `R = W − ρg∇` (N)
/// and its centre by moment balance (m; NaN when R = 0). R may come out negative (afloat).
///
/// Pointers: inputs NULL or readable; outputs NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn ssmlp_lost_buoyancy(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    draft_aft_m: f64,
    draft_fwd_m: f64,
    reaction_n: *mut f64,
    centre_x_m: *mut f64,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        hull,
        loading,
        env,
        draft_aft_m,
        draft_fwd_m,
        reaction_n,
        centre_x_m,
        diag
    );
    let args = [
        arg!(hull),
        arg!(loading),
        arg!(env),
        arg!(reaction_n),
        arg!(centre_x_m),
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
    if let Some(k) = null!(reaction_n, centre_x_m) {
        return diag.null(k);
    }
    let hull = core_hull(h);
    let (loading, env): (Loading, Environment) = (l.into(), e.into());
    if let Some((k, e)) = first_invalid([
        (at::hull, hull.validate()),
        (at::loading, loading.validate(hull)),
        (at::env, env.validate()),
        own(at::draft_aft_m, finite(Field::Draft, draft_aft_m)),
        own(at::draft_fwd_m, finite(Field::Draft, draft_fwd_m)),
    ]) {
        return diag.fail_at(e, k);
    }
    match core_grounding::lost_buoyancy(hull, &loading, &env, draft_aft_m, draft_fwd_m) {
        Ok((r, x, _)) => {
            // SAFETY: non-NULL, writable.
            unsafe {
                reaction_n.write(r);
                centre_x_m.write(x);
            }
            diag.succeed()
        }
        // What fails here is the combination (a weight or a volume that overflows).
        Err(err) => diag.fail_at(err, at::loading),
    }
}

/// Still-water shear (N) and bending moment (N·m, hogging positive) at every station of the
/// grounded ship. `capacity` entries in each output; `*out_len` = stations (also on
/// `SSMLP_STATUS_BUFFER_TOO_SMALL`). Optional `closure` (may be NULL) receives the shear and
/// moment left at the bow relative to W and W·Lpp.
///
/// Pointers: inputs NULL or readable; outputs NULL or valid for `capacity` writes; `out_len`,
/// `closure` (2 doubles), `diag` NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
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
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        hull,
        loading,
        env,
        equilibrium,
        shear_n,
        moment_nm,
        capacity,
        out_len,
        closure,
        diag
    );
    let args = [
        arg!(hull),
        arg!(loading),
        arg!(env),
        arg!(equilibrium),
        arg!(shear_n),
        arg!(moment_nm),
        arg!(out_len),
        arg!(closure),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(diag, &[count!(f64, capacity, 0..=usize::MAX)]) {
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
        return diag.null(null!(hull, loading, env, equilibrium).unwrap_or(0));
    };
    if let Some(k) = null!(shear_n, moment_nm, out_len) {
        return diag.null(k);
    }
    let hull = core_hull(h);
    let (loading, env): (Loading, Environment) = (l.into(), e.into());
    let eq = equilibrium_from(q, hull);
    if let Some((k, e)) = first_invalid([
        (at::hull, hull.validate()),
        (at::loading, loading.validate(hull)),
        (at::env, env.validate()),
        (at::equilibrium, eq.validate()),
    ]) {
        return diag.fail_at(e, k);
    }
    let n = hull.stations().len();
    // SAFETY: `out_len` non-NULL.
    unsafe { out_len.write(n) };
    if capacity < n {
        return diag.refuse(SsmlpStatus::BufferTooSmall, at::capacity, n as f64);
    }
    match loads::still_water_loads(hull, &loading, &env, &eq) {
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
            diag.succeed()
        }
        Err(err) => diag.fail_at(err, at::equilibrium),
    }
}

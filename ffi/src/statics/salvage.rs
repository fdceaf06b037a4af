//! Salvage through the C ABI: the reaction over the tide, lightering, stability aground and
//! the freeing force (statics.md §2.3–2.7).

use super::*;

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
    SSMLP_BOTTOM_ROCK == core_salvage::Bottom::Rock as i32
        && SSMLP_BOTTOM_SAND == core_salvage::Bottom::Sand as i32
);

/// The most water-level changes one `ssmlp_tide_reaction` call takes.
pub const SSMLP_MAX_TIDE_LEVELS: usize = 256;

/// The ground reaction (N) after each water-level change `rise_m[i]` (rise positive) from the
/// grounded state, contact held; levels at or above the refloat rise give 0. Optional
/// `refloat_rise_m` (may be NULL) receives the rise at which the ship floats free. At most
/// `SSMLP_MAX_TIDE_LEVELS` levels.
///
/// Pointers: inputs NULL or readable (`rise_m` for `n` reads); `reaction_n` NULL or valid for `n`
/// writes; `refloat_rise_m`, `diag` NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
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
    positions!(
        hull,
        loading,
        env,
        grounding,
        rise_m,
        n,
        reaction_n,
        refloat_rise_m,
        diag
    );
    let args = [
        arg!(hull),
        arg!(loading),
        arg!(env),
        arg!(grounding),
        arg!(rise_m),
        arg!(reaction_n),
        arg!(refloat_rise_m),
        arg!(diag),
    ];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if let Err(s) = ptr::counts(diag, &[count!(f64, n, 0..=SSMLP_MAX_TIDE_LEVELS)]) {
        return s;
    }
    let at = statics_at!();
    // SAFETY: forwarded contract.
    let g = match unsafe { grounded(diag, hull, loading, env, grounding, at) } {
        Ok(g) => g,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let Some(rises) = (unsafe { ptr::slice(rise_m, n) }) else {
        return diag.null(at::rise_m);
    };
    if n > 0 && reaction_n.is_null() {
        return diag.null(at::reaction_n);
    }
    let rises_ok = rises
        .iter()
        .enumerate()
        .try_for_each(|(i, &r)| finite(Field::Draft, r).map(drop).map_err(|e| e.at_index(i)));
    if let Err(e) = rises_ok {
        return diag.fail_at(e, at::rise_m);
    }
    // What fails from here is the grounding's geometry or observations.
    let refloat = match core_salvage::refloat_rise(g.hull, &g.loading, &g.env, &g.grounding) {
        Ok(r) => r,
        Err(err) => return diag.fail_at(err, at::grounding),
    };
    // Compute everything before writing (outputs only on success).
    let mut values = [0.0; SSMLP_MAX_TIDE_LEVELS];
    for (v, &h) in values.iter_mut().zip(rises) {
        *v = if h >= refloat {
            0.0
        } else {
            match core_salvage::tide_equilibrium(g.hull, &g.loading, &g.env, &g.grounding, h) {
                Ok(eq) => eq.reaction,
                Err(ssmlp_core::Error::NotAground { .. }) => 0.0,
                Err(err) => return diag.fail_at(err, at::grounding),
            }
        };
    }
    for (i, v) in values.iter().take(n).enumerate() {
        // SAFETY: i < n, `reaction_n` valid for n writes.
        unsafe { reaction_n.add(i).write(*v) };
    }
    // SAFETY: optional output.
    unsafe { ptr::write_opt(refloat_rise_m, refloat) };
    diag.succeed()
}

/// Change of the ground reaction (N, positive = grows) when `mass_kg` is removed at `x_m`,
/// contact held, from the equilibrium on the contact; `neutral_x_m` (may be NULL) receives
/// the neutral loading point of a single contact (exact hydrostatics, x_F − I_L/(A_w d)).
/// `SSMLP_STATUS_NO_NEUTRAL_POINT` when the contact is at the centre of flotation: there is
/// none (removing weight anywhere changes R by the weight); `*delta_reaction_n` is written,
/// `*neutral_x_m` is not.
///
/// Pointers: inputs NULL or readable; outputs NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn ssmlp_lightering_change(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    grounding: *const SsmlpGrounding,
    mass_kg: f64,
    x_m: f64,
    delta_reaction_n: *mut f64,
    neutral_x_m: *mut f64,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        hull,
        loading,
        env,
        grounding,
        mass_kg,
        x_m,
        delta_reaction_n,
        neutral_x_m,
        diag
    );
    let args = [
        arg!(hull),
        arg!(loading),
        arg!(env),
        arg!(grounding),
        arg!(delta_reaction_n),
        arg!(neutral_x_m),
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
    if delta_reaction_n.is_null() {
        return diag.null(at::delta_reaction_n);
    }
    if let Some((k, e)) = first_invalid([
        own(at::mass_kg, finite(Field::Mass, mass_kg)),
        own(at::x_m, finite(Field::StationPosition, x_m)),
    ]) {
        return diag.fail_at(e, k);
    }
    let r = core_salvage::contact_equilibrium(g.hull, &g.loading, &g.env, &g.grounding).and_then(
        |eq| {
            let d = core_salvage::lightering_change(
                g.hull,
                &g.loading,
                &g.env,
                &g.grounding,
                mass_kg,
                x_m,
            )?;
            Ok((d, core_salvage::neutral_loading_point(&eq, eq.reaction_x)))
        },
    );
    let arg_of = |f: Field| match f {
        Field::Mass => at::mass_kg,
        Field::StationPosition => at::x_m,
        _ => at::grounding,
    };
    match r {
        Ok((d, Some(xn))) => {
            // SAFETY: non-NULL / optional outputs.
            unsafe {
                delta_reaction_n.write(d);
                ptr::write_opt(neutral_x_m, xn);
            }
            diag.succeed()
        }
        Ok((d, None)) => {
            // SAFETY: non-NULL.
            unsafe { delta_reaction_n.write(d) };
            diag.refuse(SsmlpStatus::NoNeutralPoint, 0, f64::NAN)
        }
        Err(err) => diag.fail(err, arg_of),
    }
}

/// Stability aground of an equilibrium for a KG (m).
///
/// Pointers: `equilibrium` NULL or readable; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_stability_aground(
    equilibrium: *const SsmlpEquilibrium,
    kg_m: f64,
    out: *mut SsmlpStabilityAground,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(equilibrium, kg_m, out, diag);
    let args = [arg!(equilibrium), arg!(out), arg!(diag)];
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &args) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let Some(q) = (unsafe { equilibrium.as_ref() }) else {
        return diag.null(at::equilibrium);
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let eq = equilibrium_from(q, &Hull::EMPTY);
    if let Some((k, e)) = first_invalid([
        (at::equilibrium, eq.validate()),
        own(at::kg_m, positive(Field::CentreOfGravity, kg_m)),
    ]) {
        return diag.fail_at(e, k);
    }
    let s = match core_salvage::stability_aground(&eq, kg_m) {
        Ok(s) => s,
        Err(e) => return diag.fail_at(e, at::equilibrium),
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
    diag.succeed()
}

/// Freeing force μR + R sin β + s_u A for a reaction (N) on a bottom (`SSMLP_BOTTOM_*`); `mu`
/// ≤ 0 takes the bottom's typical value (overridable defaults, statics.md §2.7); a NaN or
/// infinite `mu` is refused. Each input has its own status: `reaction_n` ground reaction,
/// `bottom` bottom kind, `mu` friction, `slope_rad` bottom slope,
/// `undrained_shear_strength_pa` shear strength, `contact_area_m2` contact area.
///
/// Pointers: `out`, `diag` NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn ssmlp_freeing_force(
    reaction_n: f64,
    bottom: i32,
    mu: f64,
    slope_rad: f64,
    undrained_shear_strength_pa: f64,
    contact_area_m2: f64,
    out: *mut SsmlpFreeingForce,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        reaction_n,
        bottom,
        mu,
        slope_rad,
        undrained_shear_strength_pa,
        contact_area_m2,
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
    let r = core_salvage::Bottom::from_code(bottom).and_then(|b| {
        core_salvage::freeing_force(
            reaction_n,
            b,
            mu,
            slope_rad,
            undrained_shear_strength_pa,
            contact_area_m2,
        )
    });
    let conv = |f: &core_salvage::FreeingForce| SsmlpFreeingForce {
        mu: f.mu,
        friction_n: f.friction,
        slope_n: f.slope,
        adhesion_n: f.adhesion,
        total_n: f.total,
        total_lt: f.total_lt,
        total_short_tons: f.total_short_tons,
        total_kn: f.total_kn,
    };
    let arg_of = |f: Field| match f {
        Field::GroundReaction => at::reaction_n,
        Field::BottomKind => at::bottom,
        Field::Friction => at::mu,
        Field::BottomSlope => at::slope_rad,
        Field::ShearStrength => at::undrained_shear_strength_pa,
        _ => at::contact_area_m2,
    };
    // SAFETY: `out` non-NULL.
    unsafe { finish(r, conv, out, diag, arg_of) }
}

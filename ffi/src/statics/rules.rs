//! Rule hull-girder loads through the C ABI: IACS UR S11 / ABS wave moments and Paik &
//! Pedersen's grounding moment (statics.md §3–4).

use super::*;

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
const _: () = assert!(SSMLP_RULE_FLAG_LENGTH_OUT_OF_RANGE == core_rules::FLAG_LENGTH_OUT_OF_RANGE);

/// IACS UR S11 / ABS rule bending moments for length, breadth (m) and block coefficient.
///
/// Pointers: `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_rule_bending(
    length_m: f64,
    breadth_m: f64,
    block_coefficient: f64,
    out: *mut SsmlpRuleBending,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(length_m, breadth_m, block_coefficient, out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe { ptr::enter(diag, &[arg!(out), arg!(diag)]) } {
        Ok(d) => d,
        Err(s) => return s,
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let conv = |r: &core_rules::RuleBending| SsmlpRuleBending {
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
    if let Some((k, e)) = first_invalid([
        own(at::length_m, positive(Field::Length, length_m)),
        own(at::breadth_m, positive(Field::SectionBeam, breadth_m)),
        own(
            at::block_coefficient,
            positive(Field::SectionArea, block_coefficient),
        ),
    ]) {
        return diag.fail_at(e, k);
    }
    let arg_of = |f: Field| match f {
        Field::Length => at::length_m,
        Field::SectionBeam => at::breadth_m,
        _ => at::block_coefficient,
    };
    let r = core_rules::rule_bending(length_m, breadth_m, block_coefficient);
    // SAFETY: `out` non-NULL.
    unsafe { finish(r, conv, out, diag, arg_of) }
}

/// Paik & Pedersen's static grounding moment at every station (N·m) for a vertical
/// displacement `z_m` of the point `x_g_m`, hull at drafts (t_a, t_f); `reaction_n` may be
/// NULL.
///
/// Pointers: inputs NULL or readable; `moment_nm` NULL or valid for `capacity` writes; the rest NULL or
/// writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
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
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(
        hull,
        env,
        draft_aft_m,
        draft_fwd_m,
        x_g_m,
        z_m,
        moment_nm,
        capacity,
        out_len,
        reaction_n,
        diag
    );
    let args = [
        arg!(hull),
        arg!(env),
        arg!(moment_nm),
        arg!(out_len),
        arg!(reaction_n),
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
    let (Some(h), Some(e)) = (unsafe { hull.as_ref() }, unsafe { ptr::read(env) }) else {
        return diag.null(null!(hull, env).unwrap_or(0));
    };
    if let Some(k) = null!(moment_nm, out_len) {
        return diag.null(k);
    }
    let hull = core_hull(h);
    let env: Environment = e.into();
    if let Some((k, e)) = first_invalid([
        (at::hull, hull.validate()),
        (at::env, env.validate()),
        own(at::draft_aft_m, finite(Field::Draft, draft_aft_m)),
        own(at::draft_fwd_m, finite(Field::Draft, draft_fwd_m)),
        own(at::x_g_m, finite(Field::ContactPosition, x_g_m)),
        own(at::z_m, finite(Field::ContactDepth, z_m)),
    ]) {
        return diag.fail_at(e, k);
    }
    let n = hull.stations().len();
    // SAFETY: non-NULL.
    unsafe { out_len.write(n) };
    if capacity < n {
        return diag.refuse(SsmlpStatus::BufferTooSmall, at::capacity, n as f64);
    }
    let arg_of = |f: Field| match f {
        Field::ContactPosition => at::x_g_m,
        Field::ContactDepth => at::z_m,
        _ => at::draft_aft_m,
    };
    match core_rules::paik_pedersen(hull, &env, draft_aft_m, draft_fwd_m, x_g_m, z_m) {
        Ok((_, r, sl)) => {
            for (i, m) in sl.moment.iter().take(n).enumerate() {
                // SAFETY: i < n ≤ capacity.
                unsafe { moment_nm.add(i).write(*m) };
            }
            // SAFETY: optional output.
            unsafe { ptr::write_opt(reaction_n, r) };
            diag.succeed()
        }
        Err(err) => diag.fail(err, arg_of),
    }
}

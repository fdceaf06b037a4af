//! The frequency × heading grid every wave entry point takes, and the checks of the arrays
//! that structs hand in (a grid's, a record's, a sweep's).
//!
//! A struct argument that holds arrays is checked member by member: a member pointer that is
//! misaligned for its type, NULL with a count, or a count too large for any array is refused
//! naming the argument that holds the struct and, as the diagnostics' `index`, the member's
//! place in the struct (members of a nested struct counted in order). Every such member is one
//! pointer or one `size_t`, so a member's place is its offset in words
//! (`member`), never a number typed by hand.

use super::*;

/// The frequencies and headings of a sweep. The strips, the motions and the loads take the
/// same grid, and lay their results out `[i_omega * n_headings + i_heading]`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct SsmlpWaveGrid {
    /// Wave frequencies, rad/s, each finite and > 0 (`n_omegas` of them).
    pub omegas_rad_s: *const f64,
    /// Number of frequencies.
    pub n_omegas: usize,
    /// Wave headings, rad (π: head seas), each finite (`n_headings` of them).
    pub headings_rad: *const f64,
    /// Number of headings.
    pub n_headings: usize,
}

/// The place of the member at byte `offset` of a struct made of pointers and `size_t`s: its
/// offset in words.
pub(crate) const fn member(offset: usize) -> u32 {
    (offset / core::mem::size_of::<usize>()) as u32
}

const _: () = assert!(core::mem::size_of::<SsmlpWaveGrid>() == 4 * core::mem::size_of::<usize>());

/// A grid's arrays, checked, and the number of its cases (`n_omegas · n_headings`).
pub(crate) struct Grid<'a> {
    /// The frequencies.
    pub omegas: &'a [f64],
    /// The headings.
    pub headings: &'a [f64],
    /// Cases: frequencies times headings.
    pub cases: usize,
}

/// The arrays of grid `g`, held by the argument at position `at`, its members counted from
/// `base` in that argument (0 when the argument is the grid itself).
///
/// Pointers: `g`'s members NULL or valid for reads of their counts.
pub(crate) unsafe fn read_grid<'a>(
    g: &SsmlpWaveGrid,
    at: u32,
    base: u32,
    diag: Diag,
) -> Result<Grid<'a>, SsmlpStatus> {
    use core::mem::offset_of;
    let m = |offset: usize| base + member(offset);
    // SAFETY: forwarded contract.
    let omegas = unsafe {
        member_slice(
            g.omegas_rad_s,
            g.n_omegas,
            at,
            [
                m(offset_of!(SsmlpWaveGrid, omegas_rad_s)),
                m(offset_of!(SsmlpWaveGrid, n_omegas)),
            ],
            diag,
        )?
    };
    // SAFETY: forwarded contract.
    let headings = unsafe {
        member_slice(
            g.headings_rad,
            g.n_headings,
            at,
            [
                m(offset_of!(SsmlpWaveGrid, headings_rad)),
                m(offset_of!(SsmlpWaveGrid, n_headings)),
            ],
            diag,
        )?
    };
    let cases = g.n_omegas.checked_mul(g.n_headings);
    let Some(cases) = cases.filter(|&n| ptr::fits::<SsmlpHydrodynamics>(n)) else {
        let at_n = m(offset_of!(SsmlpWaveGrid, n_headings));
        return Err(diag.refuse_member(SsmlpStatus::InvalidCount, at, at_n, g.n_headings as f64));
    };
    Ok(Grid {
        omegas,
        headings,
        cases,
    })
}

/// The grid argument `grid` at position `at`, its arrays checked ([`read_grid`]); `None`
/// when it is NULL. Called before the entry point reports any NULL, since counts are
/// checked first.
///
/// Pointers: `grid` NULL or readable, its arrays NULL or valid for their counts.
pub(crate) unsafe fn grid_arg<'a>(
    grid: *const SsmlpWaveGrid,
    at: u32,
    diag: Diag,
) -> Result<Option<Grid<'a>>, SsmlpStatus> {
    // SAFETY: forwarded contract.
    match unsafe { grid.as_ref() } {
        None => Ok(None),
        // SAFETY: forwarded contract.
        Some(g) => unsafe { read_grid(g, at, 0, diag) }.map(Some),
    }
}

/// Refuse a member pointer `p` misaligned for `T` (`MISALIGNED_ARGUMENT`, its address) or
/// a count `n` of `T` that no array can have (`INVALID_COUNT`); `members` = the places of
/// the pointer and of its count.
fn member_check<T>(
    p: *const T,
    n: usize,
    at: u32,
    members: [u32; 2],
    diag: Diag,
) -> Result<(), SsmlpStatus> {
    let [at_p, at_n] = members;
    if ptr::misaligned(p as usize, core::mem::align_of::<T>()) {
        return Err(diag.refuse_member(
            SsmlpStatus::MisalignedArgument,
            at,
            at_p,
            p as usize as f64,
        ));
    }
    if !ptr::fits::<T>(n) {
        return Err(diag.refuse_member(SsmlpStatus::InvalidCount, at, at_n, n as f64));
    }
    Ok(())
}

/// The array member `p` of `n` items: `(NULL, 0)` is empty; misaligned, oversized or NULL
/// with a count refused (see [`member_check`]).
///
/// Pointers: `p` NULL or valid for reads of `n` `T`s for `'a`.
pub(crate) unsafe fn member_slice<'a, T>(
    p: *const T,
    n: usize,
    at: u32,
    members: [u32; 2],
    diag: Diag,
) -> Result<&'a [T], SsmlpStatus> {
    member_check(p, n, at, members, diag)?;
    // SAFETY: aligned, a count that fits, valid per the contract.
    unsafe { ptr::slice(p, n) }
        .ok_or_else(|| diag.refuse_member(SsmlpStatus::NullArgument, at, members[0], f64::NAN))
}

/// The output array member `p` of `capacity` items, of which the call writes `needed`:
/// checked as [`member_slice`], NULL refused, and a capacity below `needed` refused as
/// `BUFFER_TOO_SMALL` with the length needed.
///
/// Pointers: `p` NULL or valid for `capacity` writes of `T` for `'a`, overlapping no input.
pub(crate) unsafe fn member_output<'a, T>(
    p: *mut T,
    capacity: usize,
    needed: usize,
    at: u32,
    members: [u32; 2],
    diag: Diag,
) -> Result<&'a mut [T], SsmlpStatus> {
    member_check(p, capacity, at, members, diag)?;
    if p.is_null() {
        return Err(diag.refuse_member(SsmlpStatus::NullArgument, at, members[0], f64::NAN));
    }
    if capacity < needed {
        return Err(diag.refuse_member(SsmlpStatus::BufferTooSmall, at, members[1], needed as f64));
    }
    // SAFETY: aligned, non-NULL, valid for `needed` ≤ `capacity` writes (the contract).
    Ok(unsafe { core::slice::from_raw_parts_mut(p, needed) })
}

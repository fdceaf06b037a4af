//! The hand-written 6×6 complex LU through the C ABI.

use crate::ptr;
use crate::status::{fail, null_arg, succeed, SsmlpStatus};
use crate::types::{SsmlpComplex, SsmlpDiagnostics, SsmlpMat6};
use ssmlp_core::linalg::{check_rhs, Lu6, Mat6, Vec6, C64};
use ssmlp_core::Field;

/// Solve `a x = b` for one right-hand side `b[6]` into `x[6]` (LU with partial pivoting).
/// `SSMLP_STATUS_SINGULAR` when a pivot falls below 6ε times the largest entry.
///
/// # Safety
/// `a` must be NULL or valid for one read, `b` for six reads and `x` for six writes; `x`
/// may alias `b`.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_lu6_solve(
    a: *const SsmlpMat6,
    b: *const SsmlpComplex,
    x: *mut SsmlpComplex,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            core::ptr::null_mut(),
            &[ptr::arg(a, 1), ptr::arg(b, 2), ptr::arg(x, 3)],
        )
    } {
        return s;
    }
    // SAFETY: forwarded contract; one right-hand side, optional outputs NULL.
    unsafe { ssmlp_lu6_solve_many(a, b, 1, x, core::ptr::null_mut(), core::ptr::null_mut()) }
}

/// Solve `a x_k = b_k` for `n_rhs` right-hand sides stored one after another (`b[6*k + i]`),
/// factoring once. Optional outputs (may be NULL): the reciprocal condition number in the
/// 1-norm, and diagnostics (singular: `index` = pivot column; bad entry: its index).
///
/// # Safety
/// `a` must be NULL or valid for one read; `b` for `6*n_rhs` reads; `x` for `6*n_rhs`
/// writes (it may alias `b` exactly); `rcond` and `diag` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_lu6_solve_many(
    a: *const SsmlpMat6,
    b: *const SsmlpComplex,
    n_rhs: usize,
    x: *mut SsmlpComplex,
    rcond: *mut f64,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    // SAFETY: addresses are only compared; `diag` is written only when aligned.
    if let Err(s) = unsafe {
        ptr::aligned(
            diag,
            &[
                ptr::arg(a, 1),
                ptr::arg(b, 2),
                ptr::arg(x, 4),
                ptr::arg(rcond, 5),
                ptr::arg(diag, 6),
            ],
        )
    } {
        return s;
    }
    // SAFETY: `diag` NULL or writable.
    if let Err(s) = unsafe {
        ptr::counts(
            diag,
            &[ptr::count::<[SsmlpComplex; 6]>(n_rhs, 0..=usize::MAX, 3)],
        )
    } {
        return s;
    }
    // SAFETY: `a` is NULL or readable per the contract.
    let Some(a) = (unsafe { ptr::read(a) }) else {
        // SAFETY: `diag` is NULL or writable.
        return unsafe { null_arg(1, diag) };
    };
    let Some(n) = n_rhs.checked_mul(6) else {
        // SAFETY: `diag` is NULL or writable.
        return unsafe {
            fail(
                ssmlp_core::Error::invalid(Field::RightHandSide, n_rhs as f64),
                |_| 3,
                diag,
            )
        };
    };
    if n > 0 && (b.is_null() || x.is_null()) {
        // SAFETY: `diag` is NULL or writable.
        return unsafe { null_arg(if b.is_null() { 2 } else { 4 }, diag) };
    }
    let arg_of = |f: Field| if f == Field::MatrixEntry { 1 } else { 2 };
    let mat: Mat6 = (&a).into();
    let lu = match Lu6::factor(&mat) {
        Ok(lu) => lu,
        // SAFETY: `diag` is NULL or writable.
        Err(e) => return unsafe { fail(e, arg_of, diag) },
    };
    // Check every right-hand side before writing anything (outputs only on success).
    for k in 0..n_rhs {
        // SAFETY: k < n_rhs and `b` is valid for 6*n_rhs reads.
        let rhs = unsafe { read_vec6(b, k) };
        if let Err(e) = check_rhs(&rhs) {
            let e = match e {
                ssmlp_core::Error::Invalid {
                    field,
                    index,
                    value,
                } => ssmlp_core::Error::Invalid {
                    field,
                    index: (6 * k) as u32 + index,
                    value,
                },
                other => other,
            };
            // SAFETY: `diag` is NULL or writable.
            return unsafe { fail(e, arg_of, diag) };
        }
    }
    // Solve everything first (x may alias b), refusing any overflowed solution, then write.
    for k in 0..n_rhs {
        // SAFETY: k < n_rhs and `b` is valid for 6*n_rhs reads.
        let sol = lu.solve(&unsafe { read_vec6(b, k) });
        if let Err(e) = ssmlp_core::linalg::check_solution(&sol) {
            // SAFETY: `diag` is NULL or writable.
            return unsafe { fail(e, arg_of, diag) };
        }
    }
    for k in 0..n_rhs {
        // SAFETY: k < n_rhs and `b` is valid for 6*n_rhs reads.
        let sol = lu.solve(&unsafe { read_vec6(b, k) });
        for (i, v) in sol.iter().enumerate() {
            // SAFETY: `x` is valid for 6*n_rhs writes; b[6k..6k+6] was read before this write.
            unsafe { x.add(6 * k + i).write((*v).into()) };
        }
    }
    // SAFETY: optional outputs, NULL or writable.
    unsafe {
        ptr::write_opt(rcond, lu.rcond());
        succeed(diag)
    }
}

/// Right-hand side `k` of the `b` array.
///
/// # Safety
/// `b` must be valid for `6 * (k + 1)` reads.
unsafe fn read_vec6(b: *const SsmlpComplex, k: usize) -> Vec6 {
    core::array::from_fn(|i| {
        // SAFETY: per this function's contract.
        let v = unsafe { b.add(6 * k + i).read() };
        C64::new(v.re, v.im)
    })
}

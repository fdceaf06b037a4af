//! The hand-written 6×6 complex LU through the C ABI.

use crate::ptr;
use crate::status::SsmlpStatus;
use crate::types::{SsmlpComplex, SsmlpDiagnostics, SsmlpMat6};
use ssmlp_core::linalg::{check_rhs, Lu6, Mat6, Vec6, C64};
use ssmlp_core::Field;

/// Solve `a x_k = b_k` for `n_rhs` right-hand sides stored one after another (`b[6*k + i]`),
/// factoring once (LU with partial pivoting). `SSMLP_STATUS_SINGULAR` when a pivot falls
/// below 6ε times the largest entry (`diag.index` = the pivot column). Optional output (may
/// be NULL): the reciprocal condition number in the 1-norm.
///
/// Pointers: `a` must be NULL or valid for one read; `b` for `6*n_rhs` reads; `x` for `6*n_rhs`
/// writes (it may alias `b` exactly); `rcond` and `diag` NULL or valid for one write.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_lu6_solve(
    a: *const SsmlpMat6,
    b: *const SsmlpComplex,
    n_rhs: usize,
    x: *mut SsmlpComplex,
    rcond: *mut f64,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(a, b, n_rhs, x, rcond, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag =
        match unsafe { ptr::enter(diag, &[arg!(a), arg!(b), arg!(x), arg!(rcond), arg!(diag)]) } {
            Ok(d) => d,
            Err(s) => return s,
        };
    if let Err(s) = ptr::counts(diag, &[count!([SsmlpComplex; 6], n_rhs, 0..=usize::MAX)]) {
        return s;
    }
    // SAFETY: `a` is NULL or readable per the contract.
    let Some(a) = (unsafe { ptr::read(a) }) else {
        return diag.null(at::a);
    };
    if n_rhs > 0 && (b.is_null() || x.is_null()) {
        return diag.null(if b.is_null() { at::b } else { at::x });
    }
    let arg_of = |f: Field| {
        if f == Field::MatrixEntry {
            at::a
        } else {
            at::b
        }
    };
    let mat: Mat6 = (&a).into();
    let lu = match Lu6::factor(&mat) {
        Ok(lu) => lu,
        Err(e) => return diag.fail(e, arg_of),
    };
    // Check every right-hand side before writing anything (outputs only on success).
    for k in 0..n_rhs {
        // SAFETY: k < n_rhs and `b` is valid for 6*n_rhs reads.
        let rhs = unsafe { read_vec6(b, k) };
        if let Err(e) = check_rhs(&rhs) {
            return diag.fail(e.at_index_offset(6 * k as u32), arg_of);
        }
    }
    // Solve everything first (x may alias b), refusing any overflowed solution, then write.
    for k in 0..n_rhs {
        // SAFETY: k < n_rhs and `b` is valid for 6*n_rhs reads.
        let sol = lu.solve(&unsafe { read_vec6(b, k) });
        if let Err(e) = ssmlp_core::linalg::check_solution(&sol) {
            return diag.fail(e, arg_of);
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
    // SAFETY: optional output, NULL or writable.
    unsafe { ptr::write_opt(rcond, lu.rcond()) };
    diag.succeed()
}

/// Right-hand side `k` of the `b` array.
///
/// Pointers: `b` must be valid for `6 * (k + 1)` reads.
unsafe fn read_vec6(b: *const SsmlpComplex, k: usize) -> Vec6 {
    core::array::from_fn(|i| {
        // SAFETY: per this function's contract.
        let v = unsafe { b.add(6 * k + i).read() };
        C64::new(v.re, v.im)
    })
}

//! Hand-written 6×6 complex linear algebra: LU with partial pivoting and a scaled
//! singularity threshold, solves for one or more right-hand sides, and the reciprocal
//! condition number (design card; conventions.md §1 "dynamics").
//!
//! The equations of motion are `[−ω²(M + A) + iωB + C + K_soil(ω)] x = F`, a dense,
//! complex symmetric (not Hermitian) 6×6 system per frequency. Six unknowns make the
//! exact inverse as cheap as an estimator, so [`Lu6::rcond`] is the exact 1-norm value.

use crate::error::{Error, Field, Result};
use num_complex::Complex;

pub mod cmath;
pub mod dense;
pub(crate) mod packed;

/// Complex double, layout-compatible with C99 `double _Complex` (`[f64; 2]`).
pub type C64 = Complex<f64>;
/// A complex 6-vector (one entry per DOF).
pub type Vec6 = [C64; 6];
/// A complex 6×6 matrix, row-major: `m[j][k]` is force j per unit displacement k.
pub type Mat6 = [[C64; 6]; 6];
/// A real 3×3 matrix, row-major.
pub type Mat3 = [[f64; 3]; 3];

/// Complex zero.
pub const C0: C64 = Complex::new(0.0, 0.0);
/// The zero 6×6 matrix.
pub const MAT6_ZERO: Mat6 = [[C0; 6]; 6];
/// The zero 6-vector.
pub const VEC6_ZERO: Vec6 = [C0; 6];

/// Relative pivot size below which the matrix is treated as singular: a few units of
/// round-off of an n = 6 elimination (Golub & Van Loan §3.3 growth-free bound n·ε).
pub const SINGULAR_THRESHOLD: f64 = 6.0 * f64::EPSILON;

/// Identity matrix.
pub fn mat6_identity() -> Mat6 {
    let mut m = MAT6_ZERO;
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = C64::new(1.0, 0.0);
    }
    m
}

/// `a · x`.
pub fn mat6_mul_vec(a: &Mat6, x: &Vec6) -> Vec6 {
    let mut y = VEC6_ZERO;
    for (yi, row) in y.iter_mut().zip(a.iter()) {
        *yi = row.iter().zip(x.iter()).map(|(aij, xj)| aij * xj).sum();
    }
    y
}

/// `a · b`.
pub fn mat6_mul(a: &Mat6, b: &Mat6) -> Mat6 {
    let mut c = MAT6_ZERO;
    for i in 0..6 {
        for k in 0..6 {
            let aik = a[i][k];
            for j in 0..6 {
                c[i][j] += aik * b[k][j];
            }
        }
    }
    c
}

/// Transpose (not conjugate).
pub fn mat6_transpose(a: &Mat6) -> Mat6 {
    let mut t = MAT6_ZERO;
    for (i, row) in a.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            t[j][i] = *v;
        }
    }
    t
}

/// Largest entry modulus.
pub fn mat6_max_abs(a: &Mat6) -> f64 {
    a.iter()
        .flat_map(|r| r.iter())
        .fold(0.0, |m, v| f64::max(m, cmath::abs(*v)))
}

/// Induced 1-norm (maximum absolute column sum).
pub fn mat6_norm1(a: &Mat6) -> f64 {
    (0..6)
        .map(|j| a.iter().map(|row| cmath::abs(row[j])).sum::<f64>())
        .fold(0.0, f64::max)
}

/// LU factors of a 6×6 complex matrix, `P A = L U`, unit lower L stored below the diagonal.
#[derive(Debug, Clone, Copy)]
pub struct Lu6 {
    lu: Mat6,
    /// `perm[i]` is the row of A that ended up in row i.
    perm: [u8; 6],
    norm1: f64,
}

impl Lu6 {
    /// Factor `a` with partial pivoting (largest modulus in the column).
    ///
    /// Errors: a non-finite entry ([`Field::MatrixEntry`], index `row*6+col`), or
    /// [`Error::Singular`] naming the pivot column when the best pivot is below
    /// [`SINGULAR_THRESHOLD`] times the largest entry of `a`.
    pub fn factor(a: &Mat6) -> Result<Lu6> {
        for (i, row) in a.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                if !(v.re.is_finite() && v.im.is_finite()) {
                    let value = if v.re.is_finite() { v.im } else { v.re };
                    return Err(Error::Invalid {
                        field: Field::MatrixEntry,
                        index: (i * 6 + j) as u32,
                        value,
                    });
                }
            }
        }
        let scale = mat6_max_abs(a);
        let mut lu = *a;
        let mut perm = [0u8, 1, 2, 3, 4, 5];
        for k in 0..6 {
            // Pivot: largest |a_ik| for i >= k.
            let mut p = k;
            let mut best = lu[k][k].norm_sqr();
            for (i, row) in lu.iter().enumerate().skip(k + 1) {
                let v = row[k].norm_sqr();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            let relative_pivot = if scale > 0.0 {
                libm::sqrt(best) / scale
            } else {
                0.0
            };
            if relative_pivot <= SINGULAR_THRESHOLD {
                return Err(Error::Singular {
                    column: k as u32,
                    relative_pivot,
                });
            }
            if p != k {
                // p < 6 always; `min` lets the compiler see it (no panic path survives).
                let p = p.min(5);
                lu.swap(p, k);
                perm.swap(p, k);
            }
            // Robust reciprocal of the pivot (num-complex `finv`, no overflow in |z|²).
            let inv = cmath::inv(lu[k][k]);
            let pivot_row = lu[k];
            for row in lu.iter_mut().skip(k + 1) {
                let l = row[k] * inv;
                row[k] = l;
                for j in k + 1..6 {
                    row[j] -= l * pivot_row[j];
                }
            }
        }
        Ok(Lu6 {
            lu,
            perm,
            norm1: mat6_norm1(a),
        })
    }

    /// Row permutation: `permutation()[i]` is the original row now in position i.
    pub fn permutation(&self) -> [u8; 6] {
        self.perm
    }

    /// Solve `A x = b`.
    pub fn solve(&self, b: &Vec6) -> Vec6 {
        let mut x = VEC6_ZERO;
        for (xi, &p) in x.iter_mut().zip(self.perm.iter()) {
            // `perm` holds 0..6 by construction; `get` keeps the path panic-free.
            *xi = b.get(usize::from(p)).copied().unwrap_or(C0);
        }
        // Forward: L y = P b.
        for i in 1..6 {
            let mut s = x[i];
            for j in 0..i {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s;
        }
        // Backward: U x = y.
        for i in (0..6).rev() {
            let mut s = x[i];
            for j in i + 1..6 {
                s -= self.lu[i][j] * x[j];
            }
            x[i] = s.fdiv(self.lu[i][i]);
        }
        x
    }

    /// Solve `A x = b` in place for each right-hand side in `rhs`.
    pub fn solve_many(&self, rhs: &mut [Vec6]) {
        for b in rhs.iter_mut() {
            *b = self.solve(b);
        }
    }

    /// The inverse, column by column.
    pub fn inverse(&self) -> Mat6 {
        let mut inv = MAT6_ZERO;
        for j in 0..6 {
            let mut e = VEC6_ZERO;
            e[j] = C64::new(1.0, 0.0);
            let col = self.solve(&e);
            for (row, v) in inv.iter_mut().zip(col.iter()) {
                row[j] = *v;
            }
        }
        inv
    }

    /// Reciprocal condition number in the 1-norm, `1 / (‖A‖₁ ‖A⁻¹‖₁)`, in (0, 1].
    pub fn rcond(&self) -> f64 {
        let inv_norm = mat6_norm1(&self.inverse());
        if self.norm1 == 0.0 || inv_norm == 0.0 {
            0.0
        } else {
            1.0 / (self.norm1 * inv_norm)
        }
    }
}

/// Solve `A x = b` once (factor and solve); checks `b` is finite.
pub fn solve6(a: &Mat6, b: &Vec6) -> Result<Vec6> {
    check_rhs(b)?;
    let x = Lu6::factor(a)?.solve(b);
    check_solution(&x)?;
    Ok(x)
}

/// Refuse a solution that overflowed (finite but extreme systems), naming the entry.
pub fn check_solution(x: &Vec6) -> Result<()> {
    for (i, v) in x.iter().enumerate() {
        if !(v.re.is_finite() && v.im.is_finite()) {
            return Err(Error::OutOfRange {
                field: Field::RightHandSide,
                value: i as f64,
            });
        }
    }
    Ok(())
}

/// Reject a non-finite right-hand side, naming the entry.
pub fn check_rhs(b: &Vec6) -> Result<()> {
    for (i, v) in b.iter().enumerate() {
        if !(v.re.is_finite() && v.im.is_finite()) {
            let value = if v.re.is_finite() { v.im } else { v.re };
            return Err(Error::Invalid {
                field: Field::RightHandSide,
                index: i as u32,
                value,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;

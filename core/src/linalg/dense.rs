//! A dense LU with partial pivoting, real or complex, for an n × n system stored row-major in
//! a slice the caller owns (the close-fit section solver's matrices): factor once, solve for
//! several right-hand sides. No allocation.

use super::{C64, SINGULAR_THRESHOLD};
use crate::error::{Error, Result};
use core::ops::{Div, Mul, MulAssign, Sub, SubAssign};

/// An entry of a dense matrix: f64 or C64.
pub trait Entry:
    Copy
    + PartialEq
    + Mul<Output = Self>
    + Div<Output = Self>
    + Sub<Output = Self>
    + SubAssign
    + MulAssign
    + core::iter::Sum
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// The pivot measure: |x|, or |re| + |im| for a complex number (as LINPACK's `cgefa`:
    /// no square roots).
    fn abs1(self) -> f64;
}

impl Entry for f64 {
    const ZERO: f64 = 0.0;
    const ONE: f64 = 1.0;
    fn abs1(self) -> f64 {
        self.abs()
    }
}

impl Entry for C64 {
    const ZERO: C64 = C64::new(0.0, 0.0);
    const ONE: C64 = C64::new(1.0, 0.0);
    fn abs1(self) -> f64 {
        self.re.abs() + self.im.abs()
    }
}

/// Factor the n × n matrix `a` (row-major, `a[i * n + j]`) in place into L U with row
/// pivots `piv` (length ≥ n). `Error::Singular` when a pivot falls below
/// [`SINGULAR_THRESHOLD`] times the largest entry. Written without panicking indexing:
/// every access is checked and a short buffer is an error.
pub fn lu_factor<T: Entry>(a: &mut [T], n: usize, piv: &mut [usize]) -> Result<()> {
    let short = Error::invalid(crate::error::Field::Count, n as f64);
    let size = n.checked_mul(n).ok_or(short)?;
    let (Some(a), Some(piv)) = (a.get_mut(..size), piv.get_mut(..n)) else {
        return Err(short);
    };
    if n == 0 {
        return Ok(());
    }
    let scale = a.iter().fold(0.0f64, |m, z| m.max(z.abs1()));
    for (k, pk) in piv.iter_mut().enumerate() {
        // The pivot: the largest |entry| of column k on or below the diagonal.
        let (mut p, mut best) = (k, 0.0);
        for (i, row) in a.chunks_exact(n).enumerate().skip(k) {
            let v = row.get(k).map_or(0.0, |z| z.abs1());
            if v > best {
                (p, best) = (i, v);
            }
        }
        // NaN entries compare false: they are refused as a zero pivot would be.
        if best.partial_cmp(&(SINGULAR_THRESHOLD * scale)) != Some(core::cmp::Ordering::Greater) {
            return Err(Error::Singular {
                column: k as u32,
                relative_pivot: if scale > 0.0 { best / scale } else { 0.0 },
            });
        }
        *pk = p;
        // Rows k and p, then the rows below k against row k.
        let (upper, lower) = a.split_at_mut_checked((k + 1) * n).ok_or(short)?;
        let row_k = upper.get_mut(k * n..).ok_or(short)?;
        if p != k {
            let row_p = lower.get_mut((p - k - 1) * n..(p - k) * n).ok_or(short)?;
            row_k.swap_with_slice(row_p);
        }
        let pivot = *row_k.get(k).ok_or(short)?;
        let inv = T::ONE / pivot;
        let tail_k = row_k.get(k + 1..).ok_or(short)?;
        for row in lower.chunks_exact_mut(n) {
            let Some((head, tail)) = row.split_at_mut_checked(k + 1) else {
                return Err(short);
            };
            let Some(l) = head.get_mut(k) else {
                return Err(short);
            };
            *l *= inv;
            let l = *l;
            if l != T::ZERO {
                for (x, u) in tail.iter_mut().zip(tail_k) {
                    *x -= l * *u;
                }
            }
        }
    }
    Ok(())
}

/// Solve with the factors of [`lu_factor`]: `b` (length ≥ n) is overwritten by x. Nothing is
/// done for buffers shorter than n (which [`lu_factor`] has already refused).
pub fn lu_solve<T: Entry>(a: &[T], n: usize, piv: &[usize], b: &mut [T]) {
    let Some(size) = n.checked_mul(n) else { return };
    let (Some(a), Some(piv), Some(b)) = (a.get(..size), piv.get(..n), b.get_mut(..n)) else {
        return;
    };
    if n == 0 {
        return;
    }
    for (k, &p) in piv.iter().enumerate() {
        if p < n {
            b.swap(k.min(n - 1), p);
        }
    }
    // Forward: L y = P b (unit diagonal).
    for (i, row) in a.chunks_exact(n).enumerate() {
        let Some((done, rest)) = b.split_at_mut_checked(i) else {
            return;
        };
        let Some(bi) = rest.first_mut() else { return };
        let s: T = row.iter().zip(done.iter()).map(|(l, x)| *l * *x).sum();
        *bi -= s;
    }
    // Back: U x = y.
    for (i, row) in a.chunks_exact(n).enumerate().rev() {
        let Some((head, tail)) = b.split_at_mut_checked(i + 1) else {
            return;
        };
        let (Some(bi), Some(u_row)) = (head.last_mut(), row.get(i + 1..)) else {
            return;
        };
        let s: T = u_row.iter().zip(tail.iter()).map(|(u, x)| *u * *x).sum();
        let d = row.get(i).copied().unwrap_or(T::ONE);
        *bi = (*bi - s) / d;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_known_system_and_refuses_a_singular_one() {
        let n = 7;
        let mut a = [C64::new(0.0, 0.0); 49];
        let mut x_true = [C64::new(0.0, 0.0); 7];
        for i in 0..n {
            x_true[i] = C64::new(i as f64 - 2.0, 0.5 * i as f64);
            for j in 0..n {
                // A non-symmetric, non-diagonally-dominant matrix that needs pivoting.
                let v = ((i * 7 + j * 3) % 11) as f64 - 5.0;
                a[i * n + j] = C64::new(v, 0.3 * (i as f64 - j as f64));
            }
        }
        let mut b = [C64::new(0.0, 0.0); 7];
        for i in 0..n {
            b[i] = (0..n).map(|j| a[i * n + j] * x_true[j]).sum();
        }
        let mut piv = [0usize; 7];
        lu_factor(&mut a, n, &mut piv).unwrap();
        lu_solve(&a, n, &piv, &mut b);
        for i in 0..n {
            assert!(
                (b[i] - x_true[i]).norm() < 1e-12,
                "{i}: {} vs {}",
                b[i],
                x_true[i]
            );
        }
        let mut s = [C64::new(1.0, 0.0); 4];
        assert!(matches!(
            lu_factor(&mut s, 2, &mut piv),
            Err(Error::Singular { column: 1, .. })
        ));
    }
}

//! A dense complex LU with partial pivoting for an n × n system stored row-major in a slice
//! the caller owns (the close-fit section solver's matrices): factor once, solve for several
//! right-hand sides. No allocation.

use super::{C64, SINGULAR_THRESHOLD};
use crate::error::{Error, Result};

/// |z|₁ = |re| + |im|, the pivot measure (as LINPACK's `cgefa`): no square roots.
fn abs1(z: C64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// Factor the n × n matrix `a` (row-major, `a[i * n + j]`) in place into L U with row
/// pivots `piv` (length ≥ n). `Error::Singular` when a pivot falls below
/// [`SINGULAR_THRESHOLD`] times the largest entry.
pub fn lu_factor(a: &mut [C64], n: usize, piv: &mut [usize]) -> Result<()> {
    let (Some(a), Some(piv)) = (a.get_mut(..n * n), piv.get_mut(..n)) else {
        return Err(Error::invalid(crate::error::Field::Count, n as f64));
    };
    let scale = a.iter().fold(0.0f64, |m, z| m.max(abs1(*z)));
    for k in 0..n {
        let (mut p, mut best) = (k, 0.0);
        for i in k..n {
            let v = abs1(a[i * n + k]);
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
        piv[k] = p;
        if p != k {
            for j in 0..n {
                a.swap(k * n + j, p * n + j);
            }
        }
        let inv = C64::new(1.0, 0.0) / a[k * n + k];
        for i in k + 1..n {
            let l = a[i * n + k] * inv;
            a[i * n + k] = l;
            if l != C64::new(0.0, 0.0) {
                let (upper, lower) = a.split_at_mut(i * n);
                let row_k = &upper[k * n + k + 1..k * n + n];
                for (x, u) in lower[k + 1..n].iter_mut().zip(row_k) {
                    *x -= l * u;
                }
            }
        }
    }
    Ok(())
}

/// Solve with the factors of [`lu_factor`]: `b` (length ≥ n) is overwritten by x.
pub fn lu_solve(a: &[C64], n: usize, piv: &[usize], b: &mut [C64]) {
    let (Some(a), Some(piv), Some(b)) = (a.get(..n * n), piv.get(..n), b.get_mut(..n)) else {
        return;
    };
    for k in 0..n {
        let p = piv[k].min(n - 1);
        b.swap(k, p);
    }
    for i in 0..n {
        let mut s = b[i];
        for (l, x) in a[i * n..i * n + i].iter().zip(b[..i].iter()) {
            s -= l * x;
        }
        b[i] = s;
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for (u, x) in a[i * n + i + 1..i * n + n].iter().zip(b[i + 1..].iter()) {
            s -= u * x;
        }
        b[i] = s / a[i * n + i];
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

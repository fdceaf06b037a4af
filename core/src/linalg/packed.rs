//! Symmetric positive definite matrices in packed storage and their Cholesky factor: the
//! least-squares normal (Gram) matrices of the multipole method (hydrodynamics.md §2.3).
//! Fixed capacity, no allocation, no panic path: every access is a checked slice.

/// Dot product with four partial sums (independent chains, so the multiply-adds overlap).
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0; 4];
    let mut ca = a.chunks_exact(4);
    let mut cb = b.chunks_exact(4);
    for (x, y) in (&mut ca).zip(&mut cb) {
        acc[0] += x[0] * y[0];
        acc[1] += x[1] * y[1];
        acc[2] += x[2] * y[2];
        acc[3] += x[3] * y[3];
    }
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// A symmetric positive definite matrix of at most `COLS` columns in packed column-major
/// lower storage (column j holds rows j..n contiguously, `P = COLS (COLS + 1) / 2` numbers),
/// factored in place by a left-looking Cholesky whose inner loops are contiguous
/// multiply-adds. All-zero bytes are a valid empty matrix.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PackedSpd<const COLS: usize, const P: usize> {
    /// Columns in use.
    pub(crate) n: usize,
    /// The packed lower triangle, column by column.
    pub(crate) a: [f64; P],
}

impl<const COLS: usize, const P: usize> PackedSpd<COLS, P> {
    /// The packed size fits the capacity (checked where the type is named).
    const FITS: () = assert!(P == COLS * (COLS + 1) / 2);

    /// An empty matrix.
    pub(crate) const EMPTY: Self = {
        let () = Self::FITS;
        PackedSpd { n: 0, a: [0.0; P] }
    };

    #[inline]
    pub(crate) fn start(&self, j: usize) -> usize {
        j * self.n - j * j.saturating_sub(1) / 2
    }

    /// L Lᵀ = A in place. Err(column) when a pivot is not positive.
    pub(crate) fn factor(&mut self) -> core::result::Result<(), usize> {
        let n = self.n;
        for j in 0..n {
            let sj = self.start(j);
            let Some((done, rest)) = self.a.split_at_mut_checked(sj) else {
                return Err(j);
            };
            let Some(col_j) = rest.get_mut(..n - j) else {
                return Err(j);
            };
            // col_j −= Σ_k L_jk col_k, four previous columns per sweep over col_j.
            let col_of = |k: usize| {
                let sk = k * n - k * k.saturating_sub(1) / 2;
                done.get(sk + (j - k)..sk + (n - k))
            };
            let mut k = 0;
            while k + 4 <= j {
                let (Some(c0), Some(c1), Some(c2), Some(c3)) =
                    (col_of(k), col_of(k + 1), col_of(k + 2), col_of(k + 3))
                else {
                    return Err(j);
                };
                let (l0, l1, l2, l3) = (c0[0], c1[0], c2[0], c3[0]);
                for ((((x, a), b), c), d) in col_j.iter_mut().zip(c0).zip(c1).zip(c2).zip(c3) {
                    *x -= (l0 * a + l1 * b) + (l2 * c + l3 * d);
                }
                k += 4;
            }
            while k < j {
                let Some(c0) = col_of(k) else {
                    return Err(j);
                };
                let l0 = c0[0];
                for (x, a) in col_j.iter_mut().zip(c0) {
                    *x -= l0 * a;
                }
                k += 1;
            }
            let d = col_j[0];
            if d.is_nan() || d <= 0.0 {
                return Err(j);
            }
            let d = libm::sqrt(d);
            col_j[0] = d;
            let inv = 1.0 / d;
            for x in col_j.iter_mut().skip(1) {
                *x *= inv;
            }
        }
        Ok(())
    }

    /// Solve L Lᵀ x = b for the first `count` (≤ 4) right-hand sides together, so that each
    /// entry of L is loaded once for all of them.
    pub(crate) fn solve_many(&self, bs: &mut [[f64; COLS]; 4], count: usize) {
        let n = self.n.min(COLS);
        let count = count.min(4);
        let [b0, b1, b2, b3] = bs;
        for j in 0..n {
            let s = self.start(j);
            let Some(col) = self.a.get(s..s + (n - j)) else {
                return;
            };
            let inv = 1.0 / col[0];
            for b in [&mut *b0, &mut *b1, &mut *b2, &mut *b3]
                .into_iter()
                .take(count)
            {
                b[j] *= inv;
            }
            let (y0, y1, y2, y3) = (b0[j], b1[j], b2[j], b3[j]);
            let rows = b0[j + 1..n]
                .iter_mut()
                .zip(b1[j + 1..n].iter_mut())
                .zip(b2[j + 1..n].iter_mut())
                .zip(b3[j + 1..n].iter_mut())
                .zip(&col[1..]);
            for ((((x0, x1), x2), x3), l) in rows {
                *x0 -= y0 * l;
                *x1 -= y1 * l;
                *x2 -= y2 * l;
                *x3 -= y3 * l;
            }
        }
        for j in (0..n).rev() {
            let s = self.start(j);
            let Some(col) = self.a.get(s..s + (n - j)) else {
                return;
            };
            let mut acc = [0.0; 4];
            let rows = b0[j + 1..n]
                .iter()
                .zip(&b1[j + 1..n])
                .zip(&b2[j + 1..n])
                .zip(&b3[j + 1..n])
                .zip(&col[1..]);
            for ((((x0, x1), x2), x3), l) in rows {
                acc[0] += l * x0;
                acc[1] += l * x1;
                acc[2] += l * x2;
                acc[3] += l * x3;
            }
            let inv = 1.0 / col[0];
            for (b, a) in [&mut *b0, &mut *b1, &mut *b2, &mut *b3]
                .into_iter()
                .zip(acc)
                .take(count)
            {
                b[j] = (b[j] - a) * inv;
            }
        }
    }

    /// Solve L Lᵀ x = b in place (after [`PackedSpd::factor`]).
    pub(crate) fn solve(&self, b: &mut [f64]) {
        let n = self.n.min(b.len());
        for j in 0..n {
            let s = self.start(j);
            let Some(col) = self.a.get(s..s + (self.n - j)) else {
                return;
            };
            b[j] /= col[0];
            let bj = b[j];
            for (x, l) in b[j + 1..n].iter_mut().zip(&col[1..]) {
                *x -= bj * l;
            }
        }
        for j in (0..n).rev() {
            let s = self.start(j);
            let Some(col) = self.a.get(s..s + (self.n - j)) else {
                return;
            };
            b[j] = (b[j] - dot(&col[1..], &b[j + 1..n])) / col[0];
        }
    }
}

use super::*;
use crate::testutil::Rng;

fn residual(a: &Mat6, x: &Vec6, b: &Vec6) -> f64 {
    let ax = mat6_mul_vec(a, x);
    let r = ax
        .iter()
        .zip(b.iter())
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max);
    let xn = x.iter().map(|v| v.norm()).fold(0.0, f64::max);
    r / (mat6_norm1(a) * xn)
}

fn random_matrix(rng: &mut Rng) -> Mat6 {
    let mut a = MAT6_ZERO;
    for row in a.iter_mut() {
        for v in row.iter_mut() {
            *v = rng.complex();
        }
    }
    a
}

fn random_vec(rng: &mut Rng) -> Vec6 {
    let mut v = VEC6_ZERO;
    for x in v.iter_mut() {
        *x = rng.complex();
    }
    v
}

/// A Householder reflector I − 2 v vᴴ / (vᴴ v): unitary.
fn householder(rng: &mut Rng) -> Mat6 {
    let v = random_vec(rng);
    let vv: f64 = v.iter().map(|x| x.norm_sqr()).sum();
    let mut h = mat6_identity();
    for i in 0..6 {
        for j in 0..6 {
            h[i][j] -= v[i] * v[j].conj() * (2.0 / vv);
        }
    }
    h
}

/// A = U Σ Vᴴ with known singular values: κ₂ = max σ / min σ exactly.
fn with_singular_values(rng: &mut Rng, sigma: &[f64; 6]) -> Mat6 {
    let u = mat6_mul(&householder(rng), &householder(rng));
    let v = mat6_mul(&householder(rng), &householder(rng));
    let mut us = u;
    for row in us.iter_mut() {
        for (j, x) in row.iter_mut().enumerate() {
            *x *= sigma[j];
        }
    }
    let mut vh = MAT6_ZERO;
    for i in 0..6 {
        for j in 0..6 {
            vh[i][j] = v[j][i].conj();
        }
    }
    mat6_mul(&us, &vh)
}

#[test]
fn random_well_conditioned_systems_have_tiny_residuals() {
    let mut rng = Rng::new(1);
    for _ in 0..2000 {
        let a = random_matrix(&mut rng);
        let b = random_vec(&mut rng);
        match solve6(&a, &b) {
            Ok(x) => assert!(residual(&a, &x, &b) <= 1e-12, "residual too large"),
            Err(e) => panic!("random matrix reported {e:?}"),
        }
    }
}

#[test]
fn multiple_right_hand_sides_match_single_solves() {
    let mut rng = Rng::new(2);
    let a = random_matrix(&mut rng);
    let lu = Lu6::factor(&a).unwrap();
    let mut many = [
        random_vec(&mut rng),
        random_vec(&mut rng),
        random_vec(&mut rng),
    ];
    let singles = many.map(|b| lu.solve(&b));
    let originals = many;
    lu.solve_many(&mut many);
    for ((x, s), b) in many.iter().zip(singles.iter()).zip(originals.iter()) {
        assert_eq!(x, s);
        assert!(residual(&a, x, b) <= 1e-12);
    }
}

#[test]
fn condition_estimate_within_ten_times_of_the_true_value() {
    // κ₁ lies within a factor n = 6 of κ₂ (Golub & Van Loan (2.3.11)); κ₂ is known by
    // construction, so 1/rcond must lie in [κ₂/10, 10 κ₂].
    let mut rng = Rng::new(3);
    for decades in [0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0] {
        let smin = libm::pow(10.0, -decades);
        let sigma = [1.0, 0.7, 0.3, 0.1, 0.05, smin.min(0.05)];
        let kappa2 = 1.0 / sigma[5];
        let a = with_singular_values(&mut rng, &sigma);
        let lu = Lu6::factor(&a).unwrap();
        let kappa1 = 1.0 / lu.rcond();
        assert!(
            kappa1 >= kappa2 / 10.0 && kappa1 <= kappa2 * 10.0,
            "κ₂ = {kappa2:e}, estimate {kappa1:e}"
        );
        // Forward error bounded by κ·ε (with a generous constant).
        let x_true = random_vec(&mut rng);
        let b = mat6_mul_vec(&a, &x_true);
        let x = lu.solve(&b);
        let err = x
            .iter()
            .zip(x_true.iter())
            .map(|(p, q)| (p - q).norm())
            .fold(0.0, f64::max);
        assert!(err <= 1e3 * kappa2 * f64::EPSILON, "error {err:e}");
    }
}

#[test]
fn exactly_singular_matrices_name_the_pivot_column() {
    assert!(matches!(
        Lu6::factor(&MAT6_ZERO),
        Err(Error::Singular { column: 0, .. })
    ));
    // Integer entries: the last row is the sum of the first two, exactly.
    let mut a = MAT6_ZERO;
    let vals = [
        [4.0, 1.0, 2.0, 0.0, 1.0, 3.0],
        [1.0, 5.0, 0.0, 2.0, 1.0, 1.0],
        [2.0, 0.0, 6.0, 1.0, 0.0, 2.0],
        [0.0, 2.0, 1.0, 7.0, 1.0, 0.0],
        [1.0, 1.0, 0.0, 1.0, 8.0, 1.0],
        [5.0, 6.0, 2.0, 2.0, 2.0, 4.0],
    ];
    for i in 0..6 {
        for j in 0..6 {
            a[i][j] = C64::new(vals[i][j], 0.0);
        }
    }
    match Lu6::factor(&a) {
        Err(Error::Singular {
            column,
            relative_pivot,
        }) => {
            assert_eq!(column, 5);
            assert!(relative_pivot <= SINGULAR_THRESHOLD);
        }
        other => panic!("expected singular, got {other:?}"),
    }
    // A zero column 2 is caught at column 2.
    let mut z = mat6_identity();
    for row in z.iter_mut() {
        row[2] = C0;
    }
    assert!(matches!(
        Lu6::factor(&z),
        Err(Error::Singular { column: 2, .. })
    ));
}

#[test]
fn nearly_singular_matrices_solve_and_report_a_small_rcond() {
    let mut rng = Rng::new(4);
    let sigma = [1.0, 1.0, 1.0, 1.0, 1.0, 1e-9];
    let a = with_singular_values(&mut rng, &sigma);
    let lu = Lu6::factor(&a).unwrap();
    let r = lu.rcond();
    assert!(r < 1e-8 && r > 1e-11, "rcond {r:e}");
}

#[test]
fn pivoting_picks_the_largest_entry() {
    // A tiny leading entry: without pivoting the elimination loses everything.
    let mut a = mat6_identity();
    a[0][0] = C64::new(1e-20, 0.0);
    a[0][1] = C64::new(1.0, 0.0);
    a[1][0] = C64::new(1.0, 0.0);
    a[1][1] = C64::new(1.0, 0.0);
    let lu = Lu6::factor(&a).unwrap();
    assert_eq!(lu.permutation()[0], 1);
    let b = [
        C64::new(1.0, 0.0),
        C64::new(2.0, 0.0),
        C0,
        C0,
        C0,
        C64::new(3.0, -1.0),
    ];
    let x = lu.solve(&b);
    // Exact: x1 ≈ 1, x0 ≈ 1 (to 1e-20).
    assert!((x[0] - C64::new(1.0, 0.0)).norm() < 1e-15);
    assert!((x[1] - C64::new(1.0, 0.0)).norm() < 1e-15);
    assert_eq!(x[5], C64::new(3.0, -1.0));

    // A permuted diagonal: the permutation found is the one that was applied.
    let order = [3usize, 5, 0, 4, 1, 2];
    let mut p = MAT6_ZERO;
    for (i, &j) in order.iter().enumerate() {
        p[i][j] = C64::new((i + 2) as f64, 0.5);
    }
    let lu = Lu6::factor(&p).unwrap();
    for (k, &row) in lu.permutation().iter().enumerate() {
        assert_eq!(order[row as usize], k, "column {k} pivots on row {row}");
    }
}

#[test]
fn complex_symmetric_dynamic_systems() {
    // −ω²(M + A) + iωB + C with symmetric real M, A, B, C, as dynamics produces:
    // the inverse (the receptance) must be symmetric too (reciprocity).
    let mut rng = Rng::new(5);
    for _ in 0..200 {
        let mut sym = [[[0.0f64; 6]; 6]; 4];
        for s in sym.iter_mut() {
            for i in 0..6 {
                for j in i..6 {
                    let v = rng.uniform() - 0.5;
                    s[i][j] = v;
                    s[j][i] = v;
                }
                s[i][i] += 3.0;
            }
        }
        let omega = 0.1 + 3.0 * rng.uniform();
        let mut z = MAT6_ZERO;
        for i in 0..6 {
            for j in 0..6 {
                z[i][j] = C64::new(
                    -omega * omega * (sym[0][i][j] + sym[1][i][j]) + sym[3][i][j] * 10.0,
                    omega * sym[2][i][j],
                );
            }
        }
        let lu = Lu6::factor(&z).unwrap();
        let inv = lu.inverse();
        let scale = mat6_max_abs(&inv);
        for i in 0..6 {
            for j in 0..6 {
                assert!((inv[i][j] - inv[j][i]).norm() <= 1e-12 * scale / lu.rcond().max(1e-3));
            }
        }
        let b = random_vec(&mut rng);
        assert!(residual(&z, &lu.solve(&b), &b) <= 1e-12);
    }
}

#[test]
fn non_finite_input_is_named() {
    let mut a = mat6_identity();
    a[2][4] = C64::new(0.0, f64::NAN);
    match Lu6::factor(&a) {
        Err(Error::Invalid {
            field,
            index,
            value,
        }) => {
            assert_eq!(field, Field::MatrixEntry);
            assert_eq!(index, 2 * 6 + 4);
            assert!(value.is_nan());
        }
        other => panic!("{other:?}"),
    }
    let mut b = VEC6_ZERO;
    b[3] = C64::new(f64::INFINITY, 0.0);
    assert!(matches!(
        solve6(&mat6_identity(), &b),
        Err(Error::Invalid {
            field: Field::RightHandSide,
            index: 3,
            ..
        })
    ));
}

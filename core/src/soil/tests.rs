//! Soil impedance against `docs/reference/soil.md` and soil.md §11, plus identities.
//!
//! Tolerances: the reference values are printed to 4–6 significant figures by an independent
//! implementation of the same formulas, so each comparison is "equal at the printed
//! precision": |ours − printed| ≤ half a unit of the last printed digit (plus 1e-12 slack).

use super::foundation::{self, dynamic_coefficients, embedment_factors, surface_static, Shape};
use super::*;
use crate::conventions::Vec3;
use crate::kinematics::impedance_about;
use crate::linalg::{Mat6, C64};
use crate::units::{ft_to_m, FOOT_M, KIP_N};

/// |a − b| ≤ half a unit in the last printed place of `b`, given its printed decimals.
fn at_printed(a: f64, b: f64, decimals: i32) {
    let half = 0.5 * libm::pow(10.0, -f64::from(decimals)) + 1e-12;
    assert!((a - b).abs() <= half, "{a} vs printed {b} ({decimals} dp)");
}

/// Relative agreement at `sig` significant figures of the printed value.
fn at_sig(a: f64, b: f64, sig: i32) {
    let e = libm::floor(libm::log10(b.abs()));
    let half = 0.5 * libm::pow(10.0, e - f64::from(sig - 1));
    assert!(
        (a - b).abs() <= half * (1.0 + 1e-9),
        "{a:e} vs printed {b:e} ({sig} sf)"
    );
}

#[test]
fn reference_a_surface_static_stiffness() {
    // reference/soil.md (a): L/B, nu, X, Y, Z, RX, RY, T
    let rows: [(f64, f64, [f64; 6]); 6] = [
        (1.0, 0.25, [5.2571, 5.2571, 6.2667, 5.3333, 5.3333, 8.3100]),
        (
            2.0,
            0.25,
            [7.4688, 7.9259, 9.0847, 9.6000, 26.6094, 27.2827],
        ),
        (
            5.9,
            0.25,
            [13.6890, 15.9290, 17.7806, 26.2400, 352.4814, 332.8937],
        ),
        (1.0, 0.45, [5.9355, 5.9355, 8.5455, 7.2727, 7.2727, 8.3100]),
        (
            2.0,
            0.45,
            [8.4325, 8.9486, 12.3883, 13.0909, 36.2856, 27.2827],
        ),
        (
            5.9,
            0.45,
            [15.4553, 17.9843, 24.2463, 35.7818, 480.6564, 332.8937],
        ),
    ];
    for (lam, nu, want) in rows {
        let got = surface_static(lam, nu);
        for m in 0..6 {
            at_printed(got[m], want[m], 4);
        }
    }
}

#[test]
fn square_check_values_of_the_spec() {
    // soil.md §3.1: square, ν = 1/3: K_X = K_Y = 5.52, K_Z = 7.05, K_RX = K_RY = 6.00, K_T = 8.31.
    let k = surface_static(1.0, 1.0 / 3.0);
    for (g, w) in k.iter().zip([5.52, 5.52, 7.05, 6.00, 6.00, 8.31]) {
        at_printed(*g, w, 2);
    }
}

#[test]
fn reference_b_embedment_factors() {
    // reference/soil.md (b): L/B, E/B, X=Y, Z, RX, RY, T
    let rows: [(f64, f64, [f64; 5]); 9] = [
        (1.0, 0.5, [1.5743, 1.2872, 1.7963, 1.7963, 2.4040]),
        (1.0, 1.0, [2.0000, 1.5000, 3.1852, 3.1852, 3.6200]),
        (1.0, 2.0, [2.7411, 1.8706, 7.7407, 7.7407, 5.8891]),
        (2.0, 0.5, [1.4461, 1.2154, 1.6702, 1.5245, 2.0503]),
        (2.0, 1.0, [1.7767, 1.3750, 2.6809, 2.0979, 2.9600]),
        (2.0, 2.0, [2.3523, 1.6529, 5.7234, 3.3914, 4.6575]),
        (5.9, 0.5, [1.3011, 1.1679, 1.5640, 1.5003, 1.8165]),
        (5.9, 1.0, [1.5242, 1.2924, 2.2560, 2.0013, 2.5237]),
        (5.9, 2.0, [1.9127, 1.5091, 4.0240, 3.0053, 3.8434]),
    ];
    for (lam, dlt, w) in rows {
        let e = embedment_factors(Shape { lam, dlt });
        at_printed(e[0], w[0], 4);
        at_printed(e[1], w[0], 4);
        at_printed(e[2], w[1], 4);
        at_printed(e[3], w[2], 4);
        at_printed(e[4], w[3], 4);
        at_printed(e[5], w[4], 4);
    }
}

fn coefficients(lam: f64, nu: f64, a0: f64) -> ([f64; 6], [f64; 6]) {
    let shape = Shape { lam, dlt: 0.0 };
    let k0 = surface_static(lam, nu);
    dynamic_coefficients(shape, foundation::psi(nu), a0, &k0)
}

#[test]
fn reference_c_dynamic_coefficients() {
    // reference/soil.md (c): columns k_X c_X k_Y c_Y k_Z c_Z | k_RX c_RX k_RY c_RY k_T c_T
    let square: [(f64, [f64; 12]); 5] = [
        (
            0.0,
            [
                1.0, 0.72464, 1.0, 0.72464, 1.0, 1.13475, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0,
            ],
        ),
        (
            0.5,
            [
                1.0, 0.72464, 1.0, 0.72464, 0.98537, 1.13475, 0.93889, 0.05420, 0.93889, 0.05420,
                0.92143, 0.04862,
            ],
        ),
        (
            1.0,
            [
                1.0, 0.72464, 1.0, 0.72464, 0.94545, 1.13475, 0.81667, 0.15873, 0.81667, 0.15873,
                0.81667, 0.13371,
            ],
        ),
        (
            1.5,
            [
                1.0, 0.72464, 1.0, 0.72464, 0.88980, 1.13475, 0.70882, 0.24691, 0.70882, 0.24691,
                0.75656, 0.19781,
            ],
        ),
        (
            2.0,
            [
                1.0, 0.72464, 1.0, 0.72464, 0.82857, 1.13475, 0.63333, 0.30651, 0.63333, 0.30651,
                0.72500, 0.23770,
            ],
        ),
    ];
    let two: [(f64, [f64; 12]); 5] = [
        (
            0.0,
            [
                1.0, 1.07113, 1.0, 1.00935, 1.0, 1.52524, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0,
            ],
        ),
        (
            0.5,
            [
                1.0, 1.07113, 1.0, 1.00935, 0.95455, 1.52524, 0.94615, 0.05012, 0.86585, 0.19190,
                0.91192, 0.20363,
            ],
        ),
        (
            1.0,
            [
                1.0, 1.07113, 1.0, 1.00935, 0.85714, 1.52524, 0.83284, 0.15274, 0.69014, 0.41964,
                0.81268, 0.36201,
            ],
        ),
        (
            1.5,
            [
                1.0, 1.07113, 1.0, 1.00935, 0.76316, 1.52524, 0.72609, 0.24603, 0.59091, 0.53785,
                0.76328, 0.42292,
            ],
        ),
        (
            2.0,
            [
                1.0, 1.07113, 1.0, 1.00935, 0.69231, 1.52524, 0.64724, 0.31293, 0.53927, 0.59667,
                0.73922, 0.44939,
            ],
        ),
    ];
    for (lam, nu, table) in [(1.0, 1.0 / 3.0, square), (2.0, 0.25, two)] {
        for (a0, w) in table {
            let (k, c) = coefficients(lam, nu, a0);
            for m in 0..6 {
                at_printed(k[m], w[2 * m], 5);
                at_printed(c[m], w[2 * m + 1], 5);
            }
        }
    }
}

#[test]
fn square_nist_style_damping_ratios() {
    // soil.md §11: β = a0 c / (2k) at a0 = 1: Z 0.6001, R 0.0972, T 0.0819, X 0.3623.
    let (k, c) = coefficients(1.0, 1.0 / 3.0, 1.0);
    let beta = |m: usize| c[m] / (2.0 * k[m]);
    at_printed(beta(foundation::Z), 0.6001, 4);
    at_printed(beta(foundation::RX), 0.0972, 4);
    at_printed(beta(foundation::RY), 0.0972, 4);
    at_printed(beta(foundation::T), 0.0819, 4);
    at_printed(beta(foundation::X), 0.3623, 4);
}

fn barge_patch(embedment_ft: f64, position: Vec3) -> ContactPatch {
    ContactPatch {
        length_m: ft_to_m(10.0),
        breadth_m: ft_to_m(59.06),
        embedment_m: ft_to_m(embedment_ft),
        position,
    }
}

const KIP_PER_FT: f64 = KIP_N / FOOT_M;
const KIP_FT: f64 = KIP_N * FOOT_M;

#[test]
fn barge_in_clay_static_matches_soil_md_11() {
    let soil = Soil::preset(SoilKind::Clay);
    let (k, f) = impedance_at_base(&soil, &barge_patch(1.0, Vec3::default()), 0.0).unwrap();
    at_sig(k[0][0].re / KIP_PER_FT, 1.6804e5, 5);
    at_sig(k[1][1].re / KIP_PER_FT, 1.4440e5, 5);
    at_sig(k[2][2].re / KIP_PER_FT, 2.2740e5, 5);
    at_sig(k[3][3].re / KIP_FT, 1.2537e8, 5);
    at_sig(k[4][4].re / KIP_FT, 9.3982e6, 5);
    at_sig(k[5][5].re / KIP_FT, 8.9498e7, 5);
    at_sig(k[0][4].re / KIP_N, 5.6015e4, 5);
    at_sig(k[1][3].re / KIP_N, -4.8134e4, 5);
    // The same in SI. That line of soil.md §11 is truncated, not rounded (1.2537e8 kip·ft/rad
    // is 1.69979e11 N·m/rad, printed 1.6997e11), so it is compared within one unit of its
    // last printed digit.
    let within_unit = |a: f64, b: f64| {
        let unit = libm::pow(10.0, libm::floor(libm::log10(b.abs())) - 4.0);
        assert!((a - b).abs() <= unit, "{a:e} vs printed {b:e}");
    };
    within_unit(k[2][2].re, 3.3185e9);
    within_unit(k[3][3].re, 1.6997e11);
    within_unit(k[4][4].re, 1.2742e10);
    within_unit(k[0][4].re, 2.4917e8);
    // Dashpots C11 = 2290, C22 = 1918, C33 = 4082 kip·s/ft (surge is the foundation Y).
    let kip_s_ft = KIP_N / FOOT_M;
    at_sig(f.dashpot[foundation::Y] / kip_s_ft, 2290.0, 4);
    at_sig(f.dashpot[foundation::X] / kip_s_ft, 1918.0, 4);
    at_sig(f.dashpot[foundation::Z] / kip_s_ft, 4082.0, 4);
    // Extrapolated aspect ratio (L/B = 5.9) and capped ψ are flagged, not errors.
    assert_ne!(f.flags & foundation::FLAG_ASPECT_EXTRAPOLATED, 0);
    assert_ne!(f.flags & foundation::FLAG_PSI_CAPPED, 0);
    assert_eq!(f.flags & foundation::FLAG_EMBEDMENT_EXTRAPOLATED, 0);
}

#[test]
fn barge_in_clay_heave_at_one_rad_per_second() {
    // soil.md §11: K33(ω = 1) = 2.2739e5 + 4.0818e3 i kip/ft.
    let soil = Soil::preset(SoilKind::Clay);
    let (k, _) = impedance_at_base(&soil, &barge_patch(1.0, Vec3::default()), 1.0).unwrap();
    at_sig(k[2][2].re / KIP_PER_FT, 2.2739e5, 5);
    at_sig(k[2][2].im / KIP_PER_FT, 4.0818e3, 5);
}

#[test]
fn barge_pitch_at_the_centre_of_gravity() {
    // soil.md §6: K55 at the COG / K55 at the base = 169.8 (KG = 3 ft) and 171.4 (KG = 10 ft);
    // about 1.60e9 kip·ft/rad for KG = 6.58 ft.
    let soil = Soil::preset(SoilKind::Clay);
    for (kg_ft, ratio) in [(3.0, 169.8), (10.0, 171.4)] {
        let p = barge_patch(1.0, Vec3::new(ft_to_m(83.5), 0.0, -ft_to_m(kg_ft)));
        let k = impedance(&soil, &p, 0.0).unwrap();
        at_printed(k.about_reference[4][4].re / k.at_base[4][4].re, ratio, 1);
    }
    let p = barge_patch(1.0, Vec3::new(ft_to_m(83.5), 0.0, -ft_to_m(6.58)));
    let k = impedance(&soil, &p, 0.0).unwrap();
    at_sig(k.about_reference[4][4].re / KIP_FT, 1.60e9, 3);
}

fn re_part(m: &Mat6) -> [[f64; 6]; 6] {
    core::array::from_fn(|i| core::array::from_fn(|j| m[i][j].re))
}

/// Cholesky succeeds ⇔ symmetric positive definite.
fn is_positive_definite(a: &[[f64; 6]; 6]) -> bool {
    let mut l = [[0.0f64; 6]; 6];
    for i in 0..6 {
        for j in 0..=i {
            let s: f64 = a[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
            if i == j {
                if s <= 0.0 {
                    return false;
                }
                l[i][i] = libm::sqrt(s);
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    true
}

#[test]
fn transferred_static_matrix_is_symmetric_positive_definite() {
    for kind in SoilKind::ALL {
        for e_ft in [0.0, 1.0, 3.0, 6.0] {
            for pos in [
                Vec3::new(ft_to_m(83.5), 0.0, -ft_to_m(6.58)),
                Vec3::new(-30.0, 2.0, -4.0),
                Vec3::default(),
            ] {
                let k = impedance(&Soil::preset(kind), &barge_patch(e_ft, pos), 0.0).unwrap();
                let re = re_part(&k.about_reference);
                for i in 0..6 {
                    for j in 0..6 {
                        let tol = 1e-12 * (re[i][i].abs() * re[j][j].abs()).sqrt();
                        assert!((re[i][j] - re[j][i]).abs() <= tol);
                    }
                }
                // Scale to unit diagonal before Cholesky (the entries span 10 decades).
                let d: [f64; 6] = core::array::from_fn(|i| 1.0 / libm::sqrt(re[i][i]));
                let scaled =
                    core::array::from_fn(|i| core::array::from_fn(|j| re[i][j] * d[i] * d[j]));
                assert!(is_positive_definite(&scaled), "{kind:?} E = {e_ft} ft");
            }
        }
    }
}

#[test]
fn transfer_contains_the_paper_eq24_terms_and_the_second_order_ones() {
    // soil.md §6 component list, with y ≠ 0 to exercise every term.
    let soil = Soil::preset(SoilKind::Sand);
    let r = Vec3::new(20.0, 1.5, -3.0);
    let k = impedance(&soil, &barge_patch(2.0, r), 0.7).unwrap();
    let (a, c) = (k.at_base, k.about_reference);
    let (x, y, z) = (r.x, r.y, r.z);
    let c15 = a[0][4];
    let c24 = a[1][3];
    let checks: [(C64, C64); 12] = [
        (c[3][1], c24 - a[1][1] * z),
        (c[4][0], c15 + a[0][0] * z),
        (c[3][2], a[2][2] * y),
        (c[4][2], -a[2][2] * x),
        (c[5][0], -a[0][0] * y),
        (c[5][1], a[1][1] * x),
        (
            c[3][3],
            a[3][3] + a[1][1] * (z * z) + a[2][2] * (y * y) - c24 * (2.0 * z),
        ),
        (
            c[4][4],
            a[4][4] + a[0][0] * (z * z) + a[2][2] * (x * x) + c15 * (2.0 * z),
        ),
        (c[5][5], a[5][5] + a[1][1] * (x * x) + a[0][0] * (y * y)),
        (c[3][4], -a[2][2] * (x * y)),
        (c[3][5], -a[1][1] * (x * z) + c24 * x),
        (c[4][5], -a[0][0] * (y * z) - c15 * y),
    ];
    for (got, want) in checks {
        assert!(
            (got - want).norm() <= 1e-9 * want.norm().max(1.0),
            "{got} vs {want}"
        );
    }
    for i in 0..6 {
        for j in 0..6 {
            assert!((c[i][j] - c[j][i]).norm() <= 1e-9 * c[i][i].norm().max(c[j][j].norm()));
        }
    }
}

#[test]
fn coupling_is_the_stiffness_at_a_third_and_the_wall_radiation_at_half_the_embedment() {
    // In ship axes, for both mappings (soil.md §5): Re K15 = +(E/3) Re K11 and
    // Re K24 = −(E/3) Re K22 (NIST's coupling of the stiffness); the damping coupling is
    // the side walls' share of the horizontal dashpot at its centroid E/2 (docs/soil.md
    // "Side-wall coupling"). The share is the δ term of the Pais & Kausel bracket,
    // written out here from λ, δ and ψ: 4δ(ψ + λ) of 4[λ + δ(ψ + λ)] for X, and
    // 4δ(1 + ψλ) of 4[λ + δ(1 + ψλ)] for Y.
    let soil = Soil::preset(SoilKind::SoftRock);
    let psi = foundation::psi(soil.poisson_ratio);
    for (lx, ly) in [(10.0, 18.0), (18.0, 10.0)] {
        let e = 2.5;
        let p = ContactPatch {
            length_m: lx,
            breadth_m: ly,
            embedment_m: e,
            position: Vec3::default(),
        };
        let (k, _) = impedance_at_base(&soil, &p, 1.3).unwrap();
        let (long, short) = (f64::max(lx, ly), f64::min(lx, ly));
        let (lam, dlt) = (long / short, e / (0.5 * short));
        let wall_x = dlt * (psi + lam) / (lam + dlt * (psi + lam));
        let wall_y = dlt * (1.0 + psi * lam) / (lam + dlt * (1.0 + psi * lam));
        // Surge is along the foundation's X when the patch is longer than wide.
        let (surge_wall, sway_wall) = if lx >= ly {
            (wall_x, wall_y)
        } else {
            (wall_y, wall_x)
        };
        let tol = |z: C64| 1e-12 * z.norm();
        assert!((k[0][4].re - k[0][0].re * (e / 3.0)).abs() <= tol(k[0][0]));
        assert!((k[1][3].re + k[1][1].re * (e / 3.0)).abs() <= tol(k[1][1]));
        assert!((k[0][4].im - k[0][0].im * surge_wall * (e / 2.0)).abs() <= tol(k[0][0]));
        assert!((k[1][3].im + k[1][1].im * sway_wall * (e / 2.0)).abs() <= tol(k[1][1]));
        // The stiffness part is a horizontal spring at height E/3 above the base, moved to
        // the base: its first-order coupling term (kinematics::impedance_about).
        let mut spring = [[C64::new(0.0, 0.0); 6]; 6];
        spring[0][0] = C64::new(k[0][0].re, 0.0);
        spring[1][1] = C64::new(k[1][1].re, 0.0);
        let moved = impedance_about(&spring, Vec3::new(0.0, 0.0, e / 3.0));
        assert!((moved[0][4].re - k[0][4].re).abs() <= 1e-12 * k[0][4].norm());
        assert!((moved[1][3].re - k[1][3].re).abs() <= 1e-12 * k[1][3].norm());
    }
}

#[test]
fn axis_swap_maps_modes_as_soil_md_5() {
    // Case B: surge ← K_Y, sway ← K_X, roll ← K_RY, pitch ← K_RX, heave, yaw unchanged.
    let soil = Soil::preset(SoilKind::Clay);
    let (k, f) = impedance_at_base(&soil, &barge_patch(1.0, Vec3::default()), 0.5).unwrap();
    let map = [
        (0, foundation::Y),
        (1, foundation::X),
        (2, foundation::Z),
        (3, foundation::RY),
        (4, foundation::RX),
        (5, foundation::T),
    ];
    for (ship, fnd) in map {
        assert_eq!(k[ship][ship], f.diagonal[fnd]);
    }
    // Rotating the patch by 90° (swapping length and breadth) swaps the ship modes.
    let rotated = ContactPatch {
        length_m: ft_to_m(59.06),
        breadth_m: ft_to_m(10.0),
        ..barge_patch(1.0, Vec3::default())
    };
    let (kr, _) = impedance_at_base(&soil, &rotated, 0.5).unwrap();
    for (i, j) in [(0, 1), (1, 0), (3, 4), (4, 3), (2, 2), (5, 5)] {
        assert!((kr[i][i] - k[j][j]).norm() <= 1e-12 * k[j][j].norm());
    }
}

#[test]
fn square_patch_is_symmetric() {
    // L = B: X ≡ Y and RX ≡ RY for static, k and c, at E/B = 0, 0.7 and 2 (soil.md §11).
    for dlt in [0.0, 0.7, 2.0] {
        let shape = Shape { lam: 1.0, dlt };
        let k0 = surface_static(1.0, 0.3);
        let eta = embedment_factors(shape);
        let kb: [f64; 6] = core::array::from_fn(|m| k0[m] * eta[m]);
        assert!((kb[0] - kb[1]).abs() <= 1e-12 * kb[0]);
        assert!((kb[3] - kb[4]).abs() <= 1e-12 * kb[3]);
        for a0 in [0.0, 0.3, 1.0, 2.0] {
            let (k, c) = dynamic_coefficients(shape, foundation::psi(0.3), a0, &kb);
            assert!((k[0] - k[1]).abs() <= 1e-12 && (c[0] - c[1]).abs() <= 1e-12 * c[0]);
            assert!((k[3] - k[4]).abs() <= 1e-12);
            assert!((c[3] - c[4]).abs() <= 1e-12 * c[3].max(1e-30));
        }
    }
}

/// Plane-wave radiation sum ∫ (ψ u_n² + u_t²) dA over base and walls for a unit rigid motion
/// of mode `m` about the base centre, divided by B² (translations) or B⁴ (rotations):
/// the N brackets of soil.md §3.4 (first principles, by 3-point Gauss quadrature per face,
/// exact for these quadratic integrands).
fn plane_wave_bracket(lam: f64, dlt: f64, psi: f64, m: usize) -> f64 {
    let (l, b, e) = (lam, 1.0, dlt);
    let gx = [-libm::sqrt(0.6), 0.0, libm::sqrt(0.6)];
    let gw = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];
    let motion = |p: [f64; 3]| -> [f64; 3] {
        match m {
            0 => [1.0, 0.0, 0.0],
            1 => [0.0, 1.0, 0.0],
            2 => [0.0, 0.0, 1.0],
            3 => [0.0, -p[2], p[1]], // θ = e_x: θ × p
            4 => [p[2], 0.0, -p[0]], // θ = e_y
            _ => [-p[1], p[0], 0.0], // θ = e_z
        }
    };
    // A face: fixed coordinate `axis` at `at`, spanning the other two over [lo, hi].
    let face = |axis: usize, at: f64, lo: [f64; 2], hi: [f64; 2]| -> f64 {
        let mut s = 0.0;
        for (u, wu) in gx.iter().zip(gw.iter()) {
            for (v, wv) in gx.iter().zip(gw.iter()) {
                let cu = 0.5 * (lo[0] + hi[0]) + 0.5 * (hi[0] - lo[0]) * u;
                let cv = 0.5 * (lo[1] + hi[1]) + 0.5 * (hi[1] - lo[1]) * v;
                let mut p = [0.0; 3];
                p[axis] = at;
                let others: [usize; 2] = match axis {
                    0 => [1, 2],
                    1 => [0, 2],
                    _ => [0, 1],
                };
                p[others[0]] = cu;
                p[others[1]] = cv;
                let w = motion(p);
                let un = w[axis];
                let ut2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2] - un * un;
                let jac = 0.25 * (hi[0] - lo[0]) * (hi[1] - lo[1]);
                s += wu * wv * jac * (psi * un * un + ut2);
            }
        }
        s
    };
    let mut total = face(2, 0.0, [-l, -b], [l, b]);
    if e > 0.0 {
        for side in [-1.0, 1.0] {
            total += face(0, side * l, [-b, 0.0], [b, e]);
            total += face(1, side * b, [-l, 0.0], [l, e]);
        }
    }
    total / if m < 3 { b * b } else { b * b * b * b }
}

#[test]
fn high_frequency_dashpots_equal_the_plane_wave_sums() {
    // c(a0 → ∞) = N/Kb with N the plane-wave integral (soil.md §3.4); rocking c(0) = D/Kb.
    for (lam, dlt) in [(1.0, 0.0), (1.0, 0.7), (2.0, 1.0), (5.9, 0.2), (3.0, 2.0)] {
        let shape = Shape { lam, dlt };
        let psi = 1.9;
        let kb = [1.0; 6];
        let (_, c_inf) = dynamic_coefficients(shape, psi, 1e7, &kb);
        for m in 0..6 {
            let n = plane_wave_bracket(lam, dlt, psi, m);
            assert!(
                (c_inf[m] - n).abs() <= 1e-9 * n.max(1.0),
                "mode {m}: {} vs {n}",
                c_inf[m]
            );
        }
        let (_, c0) = dynamic_coefficients(shape, psi, 0.0, &kb);
        let d3 = dlt * dlt * dlt;
        assert!((c0[foundation::RX] - 4.0 / 3.0 * (psi * lam + 1.0) * d3).abs() < 1e-12);
        assert!((c0[foundation::RY] - 4.0 / 3.0 * (lam + psi) * d3).abs() < 1e-12);
        assert!(c0[foundation::T].abs() < 1e-15);
    }
}

#[test]
fn quasi_static_in_the_wave_band() {
    // soil.md §8: barge in clay, ω ≤ 2 rad/s: a0 ≤ 0.016 and k(a0) = 1 within 3e-4.
    let soil = Soil::preset(SoilKind::Clay);
    let (_, f) = impedance_at_base(&soil, &barge_patch(1.0, Vec3::default()), 2.0).unwrap();
    assert!(f.a0 <= 0.0161, "a0 = {}", f.a0);
    let (k0, _) = impedance_at_base(&soil, &barge_patch(1.0, Vec3::default()), 0.0).unwrap();
    for m in 0..6 {
        let (_, fw) = impedance_at_base(&soil, &barge_patch(1.0, Vec3::default()), 2.0).unwrap();
        let ratio = fw.diagonal[m].re / fw.static_stiffness[m];
        assert!((ratio - 1.0).abs() <= 3e-4);
        assert!(k0[m][m].im == 0.0);
    }
}

#[test]
fn table1_is_consistent() {
    // soil.md §7: G = ρVs² within 0.12 % for every soil; ψ used 2.5, 2.5, 2.08, 1.73.
    for (kind, psi_used) in [
        (SoilKind::Sand, 2.500),
        (SoilKind::Clay, 2.500),
        (SoilKind::SoftRock, 2.082),
        (SoilKind::HardRock, 1.732),
    ] {
        let s = Soil::preset(kind);
        let vs = kind.table1_shear_wave_velocity_m_s();
        let rho_table = Soil::table1_density_kg_m3(kind);
        let rel = s.shear_modulus_pa / (rho_table * vs * vs) - 1.0;
        assert!(rel.abs() <= 0.0012 + 1e-6, "{kind:?}: {rel}");
        // The preset keeps the table's G and Vs exactly; its ρ is within 0.12 % of the table's.
        assert!((s.shear_wave_velocity_m_s() / vs - 1.0).abs() <= 1e-14);
        assert!((s.density_kg_m3 / rho_table - 1.0).abs() <= 0.0012 + 1e-6);
        at_printed(foundation::psi(s.poisson_ratio), psi_used, 3);
    }
    let clay = Soil::preset(SoilKind::Clay);
    at_sig(clay.shear_modulus_pa, 7.5651e7, 5);
    at_sig(Soil::table1_density_kg_m3(SoilKind::Clay), 2082.1, 5);
    at_sig(clay.shear_wave_velocity_m_s(), 190.50, 5);
}

#[test]
fn hysteretic_damping_adds_two_beta_k() {
    let mut soil = Soil::preset(SoilKind::Sand);
    let p = barge_patch(1.0, Vec3::default());
    let (k0, _) = impedance_at_base(&soil, &p, 0.8).unwrap();
    soil.hysteretic_damping = 0.05;
    let (k1, _) = impedance_at_base(&soil, &p, 0.8).unwrap();
    for m in 0..6 {
        let added = k1[m][m].im - k0[m][m].im;
        assert!((added - 0.1 * k0[m][m].re).abs() <= 1e-9 * k0[m][m].re);
    }
}

#[test]
fn bad_input_names_the_field() {
    let good = Soil::preset(SoilKind::Clay);
    let p = barge_patch(1.0, Vec3::default());
    let field_of = |r: crate::Result<SoilImpedance>| match r {
        Err(crate::Error::Invalid { field, .. }) => Some(field),
        _ => None,
    };
    for (nu, ok) in [
        (0.5, false),
        (-1.0, false),
        (0.499, true),
        (f64::NAN, false),
        (-0.2, true),
    ] {
        let s = Soil {
            poisson_ratio: nu,
            ..good
        };
        assert_eq!(
            field_of(impedance(&s, &p, 1.0)),
            if ok {
                None
            } else {
                Some(Field::SoilPoissonRatio)
            }
        );
    }
    for g in [0.0, -1.0, f64::INFINITY, f64::NAN] {
        let s = Soil {
            shear_modulus_pa: g,
            ..good
        };
        assert_eq!(
            field_of(impedance(&s, &p, 1.0)),
            Some(Field::SoilShearModulus)
        );
        let s = Soil {
            density_kg_m3: g,
            ..good
        };
        assert_eq!(field_of(impedance(&s, &p, 1.0)), Some(Field::SoilDensity));
    }
    let s = Soil {
        hysteretic_damping: -0.1,
        ..good
    };
    assert_eq!(
        field_of(impedance(&s, &p, 1.0)),
        Some(Field::SoilHystereticDamping)
    );
    for v in [0.0, -2.0, f64::NAN] {
        let q = ContactPatch { length_m: v, ..p };
        assert_eq!(
            field_of(impedance(&good, &q, 1.0)),
            Some(Field::PatchLength)
        );
        let q = ContactPatch { breadth_m: v, ..p };
        assert_eq!(
            field_of(impedance(&good, &q, 1.0)),
            Some(Field::PatchBreadth)
        );
    }
    let q = ContactPatch {
        embedment_m: -0.1,
        ..p
    };
    assert_eq!(
        field_of(impedance(&good, &q, 1.0)),
        Some(Field::PatchEmbedment)
    );
    let q = ContactPatch {
        position: Vec3::new(0.0, f64::NAN, 0.0),
        ..p
    };
    assert_eq!(
        field_of(impedance(&good, &q, 1.0)),
        Some(Field::PatchPosition)
    );
    for w in [-0.1, f64::NAN, f64::INFINITY] {
        assert_eq!(field_of(impedance(&good, &p, w)), Some(Field::Frequency));
    }
    // The foundation routine itself rejects L < B.
    assert!(matches!(
        foundation::impedance(&good, 1.0, 2.0, 0.0, 1.0),
        Err(crate::Error::Invalid {
            field: Field::PatchLength,
            ..
        })
    ));
    // Deep embedment is flagged, not refused.
    let deep = ContactPatch {
        embedment_m: ft_to_m(11.0),
        ..p
    };
    let k = impedance(&good, &deep, 1.0).unwrap();
    assert_ne!(k.flags & foundation::FLAG_EMBEDMENT_EXTRAPOLATED, 0);
}

/// The smallest pivot of the Cholesky factorisation of a symmetric real 6×6 matrix,
/// relative to its largest diagonal entry (negative: not positive semidefinite). A leading
/// minor that fails is reported as its (negative) pivot.
fn smallest_cholesky_pivot(m: &[[f64; 6]; 6]) -> f64 {
    let scale = (0..6).map(|i| m[i][i].abs()).fold(0.0, f64::max);
    let mut l = [[0.0f64; 6]; 6];
    let mut worst = f64::INFINITY;
    for j in 0..6 {
        let d = m[j][j] - (0..j).map(|k| l[j][k] * l[j][k]).sum::<f64>();
        worst = worst.min(d / scale);
        if d <= 0.0 {
            return worst;
        }
        l[j][j] = libm::sqrt(d);
        for i in j + 1..6 {
            let s = m[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
            l[i][j] = s / l[j][j];
        }
    }
    worst
}

#[test]
fn soil_damping_is_passive_for_every_soil_embedment_and_frequency() {
    // The soil takes energy, never gives it: the power ½ ω vᵀ Im(K) v is ≥ 0 for every
    // velocity, so Im K (radiation and hysteretic damping together) must be positive
    // semidefinite, about the base and about any reference point (Tᵀ Im K T keeps that).
    // Every preset, two user soils, hysteretic damping 0 and 5 %, E/B 0 … 2 (B the
    // half-width), L/B 1 … 4 in both orientations, ω 0.02 … 6 rad/s. Tolerance −1e-12 of the
    // largest diagonal entry: round-off of the factorisation.
    let mut soils = [
        Soil::preset(SoilKind::Clay),
        Soil::preset(SoilKind::Sand),
        Soil::preset(SoilKind::SoftRock),
        Soil::preset(SoilKind::HardRock),
        Soil {
            shear_modulus_pa: 2e10,
            poisson_ratio: 0.2,
            density_kg_m3: 2700.0,
            hysteretic_damping: 0.0,
        },
        Soil {
            shear_modulus_pa: 5e6,
            poisson_ratio: 0.49,
            density_kg_m3: 1600.0,
            hysteretic_damping: 0.0,
        },
    ];
    let mut worst = (f64::INFINITY, 0usize, 0.0, 0.0, 0.0);
    for beta in [0.0, 0.05] {
        for (si, s) in soils.iter_mut().enumerate() {
            s.hysteretic_damping = beta;
            for (lx, ly) in [(6.0, 6.0), (3.0, 12.0), (24.0, 6.0), (18.0, 9.0)] {
                let half_width = 0.5 * f64::min(lx, ly);
                for e_over_b in [0.0, 0.05, 0.2, 0.5, 1.0, 1.5, 2.0] {
                    let p = ContactPatch {
                        length_m: lx,
                        breadth_m: ly,
                        embedment_m: e_over_b * half_width,
                        position: Vec3::new(-35.0, 4.0, -3.0),
                    };
                    for omega in [0.02, 0.1, 0.3, 0.6, 1.0, 1.5, 2.5, 4.0, 6.0] {
                        let k = impedance(s, &p, omega).unwrap();
                        for m in [&k.at_base, &k.about_reference] {
                            let d: [[f64; 6]; 6] =
                                core::array::from_fn(|i| core::array::from_fn(|j| m[i][j].im));
                            let pivot = smallest_cholesky_pivot(&d);
                            if pivot < worst.0 {
                                worst = (pivot, si, e_over_b, omega, beta);
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(worst.0 >= -1e-12, "(pivot, soil, E/B, ω, β) = {worst:?}");
}

//! Section hydrodynamics against `docs/reference/hydro.md` (an independent
//! implementation of the same Ursell–Tasai method, cross-checked there against a panel
//! method) and against identities that cannot be tuned: energy balance, reciprocity, Lewis
//! limits, the low-frequency damping limit, scaling, b ≥ 0.

use super::super::coefficients::{default_multipoles, XI_MAX};
use super::super::*;
use super::*;
use crate::environment::Environment;

const PI: f64 = core::f64::consts::PI;

fn env() -> Environment {
    Environment::default()
}

fn semicircle(r: f64) -> SectionShape {
    SectionShape {
        beam_m: 2.0 * r,
        draft_m: r,
        area_m2: 0.5 * PI * r * r,
    }
}

fn omega_at(xi: f64, beam: f64) -> f64 {
    libm::sqrt(2.0 * env().gravity_m_s2 * xi / beam)
}

/// Non-dimensional (a33, b33, a22, b22) of the reference tables.
fn nondim(shape: &SectionShape, c: &SectionCoefficients) -> [f64; 4] {
    let ra = env().water_density_kg_m3 * shape.area_m2;
    let s = libm::sqrt(shape.beam_m / (2.0 * env().gravity_m_s2));
    [c.a33 / ra, c.b33 / ra * s, c.a22 / ra, c.b22 / ra * s]
}

fn at_printed(a: f64, b: f64, decimals: i32) -> bool {
    (a - b).abs() <= 0.5 * libm::pow(10.0, -f64::from(decimals)) + 1e-12
}

#[test]
fn semicircle_convergence_table_is_reproduced() {
    // reference/hydro.md "Convergence with the number of multipoles N": same method, same
    // nodes, so equal at the printed 5 decimals (and the residuals at 2 figures).
    let rows: [(f64, u32, [f64; 4], f64, f64); 24] = [
        (
            0.5,
            4,
            [0.64783, 0.57749, 0.99537, 0.59986],
            -6.8e-3,
            -2.7e-3,
        ),
        (
            0.5,
            8,
            [0.64552, 0.57483, 0.99392, 0.60128],
            -1.9e-3,
            -8.2e-4,
        ),
        (
            0.5,
            12,
            [0.64504, 0.57428, 0.99359, 0.60161],
            -8.7e-4,
            -3.9e-4,
        ),
        (
            0.5,
            20,
            [0.64478, 0.57398, 0.99340, 0.60179],
            -3.2e-4,
            -1.5e-4,
        ),
        (
            0.5,
            30,
            [0.64470, 0.57389, 0.99334, 0.60186],
            -1.5e-4,
            -6.9e-5,
        ),
        (
            0.5,
            40,
            [0.64467, 0.57386, 0.99332, 0.60188],
            -8.3e-5,
            -3.9e-5,
        ),
        (
            0.5,
            60,
            [0.64465, 0.57383, 0.99330, 0.60190],
            -3.7e-5,
            -1.8e-5,
        ),
        (
            0.5,
            60,
            [0.64465, 0.57383, 0.99330, 0.60190],
            -3.7e-5,
            -1.8e-5,
        ),
        (
            1.0,
            4,
            [0.60686, 0.40195, 0.38828, 0.74846],
            -1.1e-2,
            -6.7e-3,
        ),
        (
            1.0,
            8,
            [0.60551, 0.39786, 0.38376, 0.74755],
            -2.8e-3,
            -2.0e-3,
        ),
        (
            1.0,
            12,
            [0.60522, 0.39704, 0.38272, 0.74737],
            -1.3e-3,
            -9.5e-4,
        ),
        (
            1.0,
            20,
            [0.60507, 0.39660, 0.38214, 0.74727],
            -4.8e-4,
            -3.6e-4,
        ),
        (
            1.0,
            30,
            [0.60502, 0.39646, 0.38195, 0.74724],
            -2.2e-4,
            -1.7e-4,
        ),
        (
            1.0,
            40,
            [0.60500, 0.39641, 0.38187, 0.74722],
            -1.2e-4,
            -9.5e-5,
        ),
        (
            1.0,
            60,
            [0.60499, 0.39637, 0.38182, 0.74721],
            -5.5e-5,
            -4.3e-5,
        ),
        (
            1.0,
            60,
            [0.60499, 0.39637, 0.38182, 0.74721],
            -5.5e-5,
            -4.3e-5,
        ),
        (
            2.0,
            4,
            [0.72598, 0.17798, 0.19367, 0.55384],
            -2.1e-2,
            -1.9e-2,
        ),
        (
            2.0,
            8,
            [0.72647, 0.17272, 0.19016, 0.54644],
            -5.5e-3,
            -5.6e-3,
        ),
        (
            2.0,
            12,
            [0.72654, 0.17166, 0.18932, 0.54482],
            -2.5e-3,
            -2.6e-3,
        ),
        (
            2.0,
            20,
            [0.72657, 0.17110, 0.18884, 0.54392],
            -9.1e-4,
            -1.0e-3,
        ),
        (
            2.0,
            30,
            [0.72658, 0.17093, 0.18868, 0.54362],
            -4.1e-4,
            -4.6e-4,
        ),
        (
            2.0,
            40,
            [0.72658, 0.17086, 0.18862, 0.54351],
            -2.3e-4,
            -2.6e-4,
        ),
        (
            2.0,
            60,
            [0.72658, 0.17082, 0.18858, 0.54343],
            -1.0e-4,
            -1.2e-4,
        ),
        (
            2.0,
            60,
            [0.72658, 0.17082, 0.18858, 0.54343],
            -1.0e-4,
            -1.2e-4,
        ),
    ];
    let shape = semicircle(1.0);
    for (xi, n, want, res_h, res_s) in rows {
        let c = section_coefficients(&env(), &shape, omega_at(xi, 2.0), n).unwrap();
        let got = nondim(&shape, &c);
        for q in 0..4 {
            assert!(
                at_printed(got[q], want[q], 5),
                "ξ {xi} N {n} col {q}: {} vs {}",
                got[q],
                want[q]
            );
        }
        let two_figures = |a: f64, b: f64| (a - b).abs() <= 0.051 * b.abs();
        assert!(
            two_figures(c.residual_heave, res_h),
            "ξ {xi} N {n}: res_h {:e}",
            c.residual_heave
        );
        assert!(
            two_figures(c.residual_sway, res_s),
            "ξ {xi} N {n}: res_s {:e}",
            c.residual_sway
        );
    }
}

#[test]
fn semicircle_table_with_the_default_multipoles() {
    // reference/hydro.md semicircle (N = 60 there, ~1e-4 truncation): 1e-3 relative on added
    // mass, 3e-3 on damping (the reference's own recommendation), with N = 0 (default).
    let rows: [(f64, [f64; 6]); 20] = [
        (0.10, [1.4095, 0.5487, 0.1651, 1.1568, 0.0202, 0.0317]),
        (0.20, [0.9875, 0.6150, 0.2940, 1.2822, 0.1119, 0.1254]),
        (0.30, [0.8000, 0.6211, 0.4004, 1.2911, 0.2749, 0.2664]),
        (0.40, [0.7003, 0.6031, 0.4896, 1.1742, 0.4564, 0.4259]),
        (0.50, [0.6446, 0.5738, 0.5645, 0.9933, 0.6019, 0.5782]),
        (0.60, [0.6144, 0.5392, 0.6274, 0.8116, 0.6939, 0.7118]),
        (0.70, [0.6000, 0.5026, 0.6800, 0.6586, 0.7413, 0.8258]),
        (0.80, [0.5957, 0.4659, 0.7237, 0.5394, 0.7589, 0.9236]),
        (0.90, [0.5981, 0.4303, 0.7597, 0.4493, 0.7583, 1.0085]),
        (1.00, [0.6050, 0.3964, 0.7891, 0.3818, 0.7472, 1.0834]),
        (1.10, [0.6147, 0.3645, 0.8128, 0.3312, 0.7303, 1.1504]),
        (1.20, [0.6262, 0.3349, 0.8316, 0.2930, 0.7103, 1.2111]),
        (1.30, [0.6387, 0.3075, 0.8461, 0.2642, 0.6888, 1.2664]),
        (1.40, [0.6517, 0.2823, 0.8571, 0.2423, 0.6668, 1.3172]),
        (1.50, [0.6649, 0.2592, 0.8649, 0.2257, 0.6448, 1.3642]),
        (1.60, [0.6780, 0.2381, 0.8701, 0.2132, 0.6232, 1.4077]),
        (1.70, [0.6908, 0.2189, 0.8730, 0.2038, 0.6022, 1.4481]),
        (1.80, [0.7032, 0.2013, 0.8740, 0.1969, 0.5819, 1.4858]),
        (1.90, [0.7151, 0.1854, 0.8733, 0.1920, 0.5623, 1.5210]),
        (2.00, [0.7266, 0.1708, 0.8712, 0.1886, 0.5434, 1.5539]),
    ];
    let shape = semicircle(3.0);
    for (xi, w) in rows {
        let c = section_coefficients(&env(), &shape, omega_at(xi, 6.0), 0).unwrap();
        let g = nondim(&shape, &c);
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        assert!(rel(g[0], w[0]) <= 1e-3, "ξ {xi} a33 {} vs {}", g[0], w[0]);
        assert!(rel(g[2], w[3]) <= 1e-3, "ξ {xi} a22 {} vs {}", g[2], w[3]);
        assert!(rel(g[1], w[1]) <= 3e-3, "ξ {xi} b33 {} vs {}", g[1], w[1]);
        assert!(rel(g[3], w[4]) <= 3e-3, "ξ {xi} b22 {} vs {}", g[3], w[4]);
        assert!(rel(c.wave_ratio_heave, w[2]) <= 3e-3, "ξ {xi} Ah");
        assert!(rel(c.wave_ratio_sway, w[5]) <= 3e-3, "ξ {xi} As");
        // Roll about O of a semicircle is exactly zero (normals through O).
        let scale = env().water_density_kg_m3 * shape.area_m2 * 36.0;
        assert!(c.a44.abs() <= 1e-12 * scale && c.b44.abs() <= 1e-12 * scale);
        assert!(c.a24.abs() <= 1e-12 * scale && c.b24.abs() <= 1e-12 * scale);
        assert_eq!(c.flags & FLAG_POOR_CONVERGENCE, 0);
    }
}

#[test]
fn lewis_b_over_t_2_sigma_0_9_rows() {
    // reference/hydro.md, B/T = 2, σ = 0.9 (N = 60): a33 b33 Ah a22 b22 As, then in the 2-D
    // frame a24 b24 a24 a44 b44 Ar (a24 = A24/(ρAB), a44 = A44/(ρAB²), b with sqrt(B/2g)),
    // res_h res_s res_r recip.
    let rows: [(f64, [f64; 15]); 3] = [
        (
            0.10,
            [
                1.2621, 0.4646, 0.1626, 1.2250, 0.0248, 0.0376, -0.07514, -0.00140, 0.00993,
                0.00008, 0.0042, -9.5e-06, -4.8e-06, -3.4e-04, -3.1e-04,
            ],
        ),
        (
            0.40,
            [
                0.6814, 0.4577, 0.4565, 1.1891, 0.5763, 0.5123, -0.07647, -0.03570, 0.01024,
                0.00221, 0.0635, -1.4e-05, -2.2e-05, -3.5e-04, -3.1e-04,
            ],
        ),
        (
            1.00,
            [
                0.6866, 0.2263, 0.6382, 0.2466, 0.7957, 1.1968, -0.01504, -0.05492, 0.00625,
                0.00379, 0.1652, -2.6e-05, -7.0e-05, -4.0e-04, -2.7e-04,
            ],
        ),
    ];
    let shape = SectionShape {
        beam_m: 2.0,
        draft_m: 1.0,
        area_m2: 1.8,
    };
    let (b, a) = (2.0, 1.8);
    let rho = env().water_density_kg_m3;
    let s = libm::sqrt(b / (2.0 * env().gravity_m_s2));
    for (xi, w) in rows {
        let c = section_coefficients(&env(), &shape, omega_at(xi, b), 60).unwrap();
        let g = nondim(&shape, &c);
        assert!(
            at_printed(g[0], w[0], 4) && at_printed(g[1], w[1], 4),
            "ξ {xi} heave {g:?}"
        );
        assert!(
            at_printed(g[2], w[3], 4) && at_printed(g[3], w[4], 4),
            "ξ {xi} sway {g:?}"
        );
        assert!(at_printed(c.wave_ratio_heave, w[2], 4) && at_printed(c.wave_ratio_sway, w[5], 4));
        // 2-D frame: a24(2-D) = −a24(ship).
        assert!(
            at_printed(-c.a24 / (rho * a * b), w[6], 5),
            "ξ {xi} a24 {}",
            -c.a24 / (rho * a * b)
        );
        assert!(
            at_printed(-c.b24 / (rho * a * b) * s, w[7], 5),
            "ξ {xi} b24"
        );
        assert!(at_printed(c.a44 / (rho * a * b * b), w[8], 5), "ξ {xi} a44");
        assert!(
            at_printed(c.b44 / (rho * a * b * b) * s, w[9], 5),
            "ξ {xi} b44"
        );
        assert!(
            at_printed(c.wave_ratio_roll / (0.5 * b), w[10], 4),
            "ξ {xi} Ar"
        );
        let two = |x: f64, y: f64| (x - y).abs() <= 0.051 * y.abs();
        assert!(
            two(c.residual_heave, w[11]) && two(c.residual_sway, w[12]),
            "ξ {xi} residuals"
        );
        assert!(
            two(c.residual_roll, w[13]),
            "ξ {xi} res_r {:e}",
            c.residual_roll
        );
        assert!(
            two(c.reciprocity_residual, w[14]),
            "ξ {xi} recip {:e}",
            c.reciprocity_residual
        );
    }
}

#[test]
fn lewis_limits_are_approached() {
    // hydrodynamics.md §1.4: a33(ω → ∞) and a22(ω → 0) of the Lewis map, ≤ 1 % at ξ = 60 and 0.002.
    for shape in [
        semicircle(1.0),
        SectionShape {
            beam_m: 2.0,
            draft_m: 1.0,
            area_m2: 1.8,
        },
        SectionShape {
            beam_m: 18.0,
            draft_m: 2.737,
            area_m2: 18.0 * 2.737,
        },
    ] {
        let lewis = LewisForm::fit(&shape).unwrap();
        let rho = env().water_density_kg_m3;
        let mut solver = SectionSolver::EMPTY;
        solver.prepare(&lewis, 60);
        let k_hi = 2.0 * 60.0 / shape.beam_m;
        let hi = solver.solve(k_hi, None).unwrap();
        let a33_inf = lewis.heave_added_mass_infinite();
        assert!(
            (-hi.i33.re / a33_inf - 1.0).abs() <= 0.01,
            "a33 at ξ = 60: {}",
            -hi.i33.re / a33_inf
        );
        let lo = solver.solve(2.0 * 0.002 / shape.beam_m, None).unwrap();
        let a22_0 = lewis.sway_added_mass_zero();
        assert!((-lo.i22.re / a22_0 - 1.0).abs() <= 0.01, "a22 at ξ = 0.002");
        // The K → ∞ problem itself reproduces the closed form to round-off.
        let inf = solver.infinite_frequency();
        assert!(
            (-inf.i33.re / a33_inf - 1.0).abs() <= 1e-10,
            "a33(∞) {}",
            -inf.i33.re / a33_inf
        );
        let _ = rho;
    }
}

#[test]
fn low_frequency_heave_damping_tends_to_rho_b2_omega() {
    // hydrodynamics.md §6.3: at ξ = 0.001, b33/(ρB²ω) = 0.990 for the semicircle and the barge.
    for shape in [
        semicircle(1.0),
        SectionShape {
            beam_m: 18.0,
            draft_m: 2.737,
            area_m2: 18.0 * 2.737,
        },
    ] {
        let omega = omega_at(0.001, shape.beam_m);
        let c = section_coefficients(&env(), &shape, omega, 30).unwrap();
        let ratio = c.b33 / (env().water_density_kg_m3 * shape.beam_m * shape.beam_m * omega);
        // Printed as 0.990 (3 figures): within one unit of the last digit.
        assert!((ratio - 0.990).abs() <= 1e-3, "b33/(ρB²ω) = {ratio}");
        // And the limit itself: at ξ = 1e-6 the ratio is 1 to the energy residual (~1e-4).
        let omega = omega_at(1e-6, shape.beam_m);
        let c = section_coefficients(&env(), &shape, omega, 30).unwrap();
        let ratio = c.b33 / (env().water_density_kg_m3 * shape.beam_m * shape.beam_m * omega);
        assert!((ratio - 1.0).abs() <= 2e-4, "ξ = 1e-6: {ratio}");
    }
}

#[test]
fn coefficients_scale_with_beam_at_fixed_xi() {
    // hydrodynamics.md §2.5 item 5: a ∝ B², b ∝ B² sqrt(g/B) (roll: extra B² ).
    let base = SectionShape {
        beam_m: 2.0,
        draft_m: 1.0,
        area_m2: 1.8,
    };
    for scale in [0.25, 3.0, 17.0] {
        let big = SectionShape {
            beam_m: base.beam_m * scale,
            draft_m: base.draft_m * scale,
            area_m2: base.area_m2 * scale * scale,
        };
        for xi in [0.2, 1.0, 3.0] {
            let c0 = section_coefficients(&env(), &base, omega_at(xi, base.beam_m), 20).unwrap();
            let c1 = section_coefficients(&env(), &big, omega_at(xi, big.beam_m), 20).unwrap();
            let s2 = scale * scale;
            let sb = s2 / libm::sqrt(scale);
            let close = |x: f64, y: f64| (x - y).abs() <= 1e-10 * y.abs().max(1e-300);
            assert!(close(c1.a33, c0.a33 * s2) && close(c1.a22, c0.a22 * s2));
            assert!(close(c1.b33, c0.b33 * sb) && close(c1.b22, c0.b22 * sb));
            assert!(close(c1.a24, c0.a24 * s2 * scale) && close(c1.a44, c0.a44 * s2 * s2));
            assert!(close(c1.b44, c0.b44 * sb * s2));
        }
    }
}

#[test]
fn damping_is_never_negative_and_energy_balances() {
    // b ≥ 0 over shapes (deep to flat, thin to full) and frequencies; the energy identity to
    // 1e-3 with the default 30 multipoles for ξ ≤ 2 on ship-like sections (B/T ≥ 2; deep
    // sections and high ξ converge more slowly, hydrodynamics.md §2.6) and with 60 for ξ ≤ 3; the
    // flag set exactly when it fails.
    for (bt, sigma) in [
        (0.5, 0.75),
        (1.0, 0.6),
        (2.0, 0.9),
        (4.0, 0.98),
        (6.577, 1.0),
        (10.0, 0.85),
    ] {
        let shape = SectionShape {
            beam_m: bt,
            draft_m: 1.0,
            area_m2: sigma * bt,
        };
        for xi in [0.01, 0.1, 0.5, 1.0, 2.0, 3.0, 4.0, 8.0, 15.0, 24.0] {
            let c = section_coefficients(&env(), &shape, omega_at(xi, bt), 0).unwrap();
            let tiny = 1e-9 * env().water_density_kg_m3 * shape.area_m2 * libm::sqrt(bt);
            assert!(
                c.b33 >= -tiny && c.b22 >= -tiny && c.b44 >= -tiny * bt * bt,
                "B/T {bt} ξ {xi}: {c:?}"
            );
            // b22 b44 ≥ b24² (positive semi-definite). The radiated wave makes this 2×2 block
            // rank one (b_jk = ρω Re c0_j c0_k*), so the determinant is zero up to the
            // truncation that the energy residual measures.
            let det = c.b22 * c.b44 - c.b24 * c.b24;
            let tol = 5.0 * c.energy_residual.max(1e-6) * c.b22 * c.b44.abs() + tiny * tiny;
            assert!(det >= -tol, "B/T {bt} ξ {xi}: det {det:e}, tol {tol:e}");
            if bt >= 2.0 && xi <= 2.0 {
                assert!(
                    c.energy_residual <= 1e-3,
                    "B/T {bt} ξ {xi}: residual {:e}",
                    c.energy_residual
                );
                assert!(
                    c.reciprocity_residual.abs() <= 2e-3,
                    "B/T {bt} ξ {xi}: recip {:e}",
                    c.reciprocity_residual
                );
            }
            let flagged = c.flags & FLAG_POOR_CONVERGENCE != 0;
            assert_eq!(flagged, c.energy_residual > 1e-3);
            if bt >= 1.0 && xi <= 3.0 {
                let c60 = section_coefficients(&env(), &shape, omega_at(xi, bt), 60).unwrap();
                assert!(
                    c60.energy_residual <= 1e-3,
                    "N = 60, B/T {bt} ξ {xi}: {:e}",
                    c60.energy_residual
                );
            }
            assert!(c.a33 > 0.0 && c.a22 > 0.0);
        }
    }
}

#[test]
fn deep_section_rolled_about_the_waterline_has_positive_ship_a24() {
    // hydrodynamics.md §6.8: the keel moves to port for positive roll, so a24(ship) > 0.
    let shape = SectionShape {
        beam_m: 1.0,
        draft_m: 1.0,
        area_m2: 0.8,
    };
    let c = section_coefficients(&env(), &shape, omega_at(0.5, 1.0), 0).unwrap();
    assert!(c.a24 > 0.0, "a24 = {}", c.a24);
}

#[test]
fn fast_path_equals_one_shot() {
    let shape = SectionShape {
        beam_m: 18.0,
        draft_m: 2.737,
        area_m2: 18.0 * 2.737,
    };
    let mut solver = SectionSolver::EMPTY;
    solver.prepare_shape(&shape, 30, 3.0).unwrap();
    for omega in [0.2, 0.7, 1.3, 2.0] {
        let a = section_coefficients(&env(), &shape, omega, 30).unwrap();
        let b = solver.coefficients(&env(), omega, None).unwrap();
        for (x, y) in [
            (a.a33, b.a33),
            (a.b33, b.b33),
            (a.a22, b.a22),
            (a.b22, b.b22),
            (a.a24, b.a24),
            (a.b24, b.b24),
            (a.a44, b.a44),
            (a.b44, b.b44),
        ] {
            assert!(
                (x - y).abs() <= 1e-9 * (x.abs() + y.abs()).max(1e-6),
                "{x} vs {y}"
            );
        }
    }
}

#[test]
fn above_the_solver_range_the_asymptote_is_used() {
    let shape = SectionShape {
        beam_m: 18.0,
        draft_m: 2.737,
        area_m2: 18.0 * 2.737,
    };
    let omega = omega_at(XI_MAX * 1.5, 18.0);
    let c = section_coefficients(&env(), &shape, omega, 0).unwrap();
    assert_ne!(c.flags & FLAG_ASYMPTOTE, 0);
    assert_eq!((c.b33, c.b22, c.b44), (0.0, 0.0, 0.0));
    let lewis = LewisForm::fit(&shape).unwrap();
    let want = env().water_density_kg_m3 * lewis.heave_added_mass_infinite();
    assert!((c.a33 / want - 1.0).abs() <= 1e-9);
    // Just below the switch, the solved a33 is within 3 % of the limit (no large jump).
    let below = section_coefficients(&env(), &shape, omega_at(XI_MAX * 0.999, 18.0), 0).unwrap();
    assert!(
        (below.a33 / want - 1.0).abs() <= 0.03,
        "a33 below the switch {}",
        below.a33 / want
    );
    assert_eq!(default_multipoles(XI_MAX), 30);
}

#[test]
fn dry_sections_give_zero() {
    for shape in [
        SectionShape {
            beam_m: 0.0,
            draft_m: 0.0,
            area_m2: 0.0,
        },
        SectionShape {
            beam_m: 10.0,
            draft_m: 0.0,
            area_m2: 0.0,
        },
        SectionShape {
            beam_m: 10.0,
            draft_m: 1e-6,
            area_m2: 1e-5,
        },
    ] {
        let c = section_coefficients(&env(), &shape, 1.0, 0).unwrap();
        assert_ne!(c.flags & FLAG_NO_DRAFT, 0);
        assert_eq!((c.a33, c.b33, c.a22, c.a44), (0.0, 0.0, 0.0, 0.0));
    }
}

#[test]
fn bad_input_has_distinct_errors() {
    use crate::{Error, Field};
    let good = SectionShape {
        beam_m: 2.0,
        draft_m: 1.0,
        area_m2: 1.8,
    };
    let field = |r: crate::Result<SectionCoefficients>| match r {
        Err(Error::Invalid { field, .. }) => Some(field),
        Err(Error::Unsupported { field, .. }) => Some(field),
        _ => None,
    };
    let e = env();
    for v in [-1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(
            field(section_coefficients(
                &e,
                &SectionShape { beam_m: v, ..good },
                1.0,
                0
            )),
            Some(Field::SectionBeam)
        );
        assert_eq!(
            field(section_coefficients(
                &e,
                &SectionShape { draft_m: v, ..good },
                1.0,
                0
            )),
            Some(Field::SectionDraft)
        );
        assert_eq!(
            field(section_coefficients(
                &e,
                &SectionShape { area_m2: v, ..good },
                1.0,
                0
            )),
            Some(Field::SectionArea)
        );
        assert_eq!(
            field(section_coefficients(&e, &good, v, 0)),
            Some(Field::Frequency)
        );
    }
    assert_eq!(
        field(section_coefficients(&e, &good, 0.0, 0)),
        Some(Field::Frequency)
    );
    assert_eq!(
        field(section_coefficients(&e, &good, 1.0, 61)),
        Some(Field::MultipoleCount)
    );
    let shallow = Environment {
        water_depth_m: 20.0,
        ..e
    };
    assert_eq!(
        field(section_coefficients(&shallow, &good, 1.0, 0)),
        Some(Field::WaterDepth)
    );
    let bad_rho = Environment {
        water_density_kg_m3: 0.0,
        ..e
    };
    assert_eq!(
        field(section_coefficients(&bad_rho, &good, 1.0, 0)),
        Some(Field::WaterDensity)
    );
    let bad_g = Environment {
        gravity_m_s2: -9.8,
        ..e
    };
    assert_eq!(
        field(section_coefficients(&bad_g, &good, 1.0, 0)),
        Some(Field::Gravity)
    );
}

#[test]
fn roll_transfer_moves_the_axis() {
    // For a semicircle, roll about O is zero, so about a point z above O it is pure sway
    // of O (O lies z below P, so a roll φ about P sways O by +zφ): a44(P) = z² a22,
    // a24(P) = +z a22; and there and back is the identity.
    let shape = semicircle(2.0);
    let c = section_coefficients(&env(), &shape, omega_at(0.7, 4.0), 0).unwrap();
    let z = 1.3;
    let t = transfer_roll(&c, z).unwrap();
    assert!((t.a44 - z * z * c.a22).abs() <= 1e-9 * t.a44);
    assert!((t.a24 - z * c.a22).abs() <= 1e-9 * t.a24.abs());
    assert!((t.b44 - z * z * c.b22).abs() <= 1e-9 * t.b44);
    let back = transfer_roll(&t, -z).unwrap();
    assert!(
        (back.a44 - c.a44).abs() <= 1e-9 * t.a44 && (back.a24 - c.a24).abs() <= 1e-9 * t.a24.abs()
    );
    assert!(transfer_roll(&c, f64::NAN).is_err());
}

#[test]
fn roll_transfer_agrees_with_rigid_body_kinematics() {
    // Independent of §2.4: the sway–roll block about O moved to P = O + z·e_z by the 6×6
    // rigid-body transfer Tᵀ A T (kinematics.rs, O at r = (0, 0, −z) from P).
    use crate::conventions::Vec3;
    use crate::kinematics::impedance_about;
    use crate::linalg::{C64, MAT6_ZERO};
    let shape = SectionShape {
        beam_m: 12.0,
        draft_m: 4.0,
        area_m2: 0.9 * 48.0,
    };
    let c = section_coefficients(&env(), &shape, 0.9, 0).unwrap();
    let mut a = MAT6_ZERO;
    a[1][1] = C64::new(c.a22, c.b22);
    a[1][3] = C64::new(c.a24, c.b24);
    a[3][1] = a[1][3];
    a[3][3] = C64::new(c.a44, c.b44);
    let z = 2.7;
    let moved = impedance_about(
        &a,
        Vec3 {
            x: 0.0,
            y: 0.0,
            z: -z,
        },
    );
    let t = transfer_roll(&c, z).unwrap();
    let scale = c.a44.abs() + z * z * c.a22;
    assert!((moved[1][3].re - t.a24).abs() <= 1e-12 * scale);
    assert!((moved[3][3].re - t.a44).abs() <= 1e-12 * scale);
    assert!((moved[3][3].im - t.b44).abs() <= 1e-12 * scale);
    assert!((moved[1][3].im - t.b24).abs() <= 1e-12 * scale);
}

#[test]
fn potentials_are_returned_on_request() {
    let shape = SectionShape {
        beam_m: 2.0,
        draft_m: 1.0,
        area_m2: 1.8,
    };
    let mut solver = SectionSolver::EMPTY;
    solver.prepare_shape(&shape, 20, 2.0).unwrap();
    let mut pot = Potentials::EMPTY;
    let c = solver
        .coefficients(&env(), omega_at(0.8, 2.0), Some(&mut pot))
        .unwrap();
    assert_eq!(pot.len, SectionSolver::node_count(20));
    // The heave force integral rebuilt from the returned potentials equals the coefficient.
    let lewis = *solver.lewis();
    let mut i33 = C64::new(0.0, 0.0);
    for q in 0..pot.len {
        let (dx, _) = lewis.tangent(pot.theta[q]);
        i33 += pot.heave[q] * (2.0 * pot.weight[q] * dx);
    }
    let a33 = -env().water_density_kg_m3 * i33.re;
    assert!((a33 - c.a33).abs() <= 1e-10 * c.a33);
}

#[test]
fn quadrature_oversampling_does_not_change_the_answer() {
    // The least squares are discretised at Gauss nodes; the answer must not depend on how
    // many (hydrodynamics.md §2.3 suggests 4N): default nodes vs 4N, over shapes and frequencies.
    let mut worst = 0.0f64;
    for (bt, sigma) in [
        (0.5, 0.75),
        (1.0, 0.6),
        (2.0, 0.9),
        (6.577, 1.0),
        (10.0, 0.85),
        (2.0, 0.3),
    ] {
        let shape = SectionShape {
            beam_m: bt,
            draft_m: 1.0,
            area_m2: sigma * bt,
        };
        let lewis = LewisForm::fit(&shape).unwrap();
        // 4N nodes fit the capacity (2·60 + 16) up to N = 34; above, the capacity.
        for n in [10usize, 20, 30, 34, 45, 60] {
            let mut a = SectionSolver::EMPTY;
            let mut b = SectionSolver::EMPTY;
            a.prepare(&lewis, n);
            b.prepare_with_nodes(&lewis, n, 4 * n);
            for xi in [0.01, 0.05, 0.5, 1.0, 2.0, 5.0, 12.0, 20.0] {
                let k = 2.0 * xi / bt;
                let (ra, rb) = (a.solve(k, None).unwrap(), b.solve(k, None).unwrap());
                for (x, y) in [
                    (ra.i33, rb.i33),
                    (ra.i22, rb.i22),
                    (ra.i44, rb.i44),
                    (ra.i24, rb.i24),
                ] {
                    let scale = y.norm().max(1e-3 * rb.i22.norm());
                    worst = worst.max((x - y).norm() / scale);
                }
            }
        }
    }
    // Measured 2.4e-9 (N = 30 on 58 nodes), 6e-10 or less elsewhere; 1e-8 leaves room for other shapes without hiding a real dependence.
    assert!(worst <= 1e-8, "largest relative change {worst:e}");
}

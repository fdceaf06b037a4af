//! The close-fit solver against the exact rectangle in finite depth
//! (docs/reference/finite-depth-rectangle.md) and against the
//! identities that cannot be tuned.

use super::*;
extern crate alloc;
extern crate std;
use alloc::boxed::Box;

/// The reference rectangle: B = 2 m, T = 1 m as offsets (keel flat to the bilge corner, wall
/// side to the waterline).
const RECT_Y: [f64; 3] = [0.0, 1.0, 1.0];
const RECT_Z: [f64; 3] = [0.0, 0.0, 1.0];

fn env() -> Environment {
    Environment {
        water_density_kg_m3: 1025.0,
        gravity_m_s2: 9.80665,
        water_depth_m: 0.0,
    }
}

fn workspace() -> Box<CloseFitWorkspace> {
    // About 2 MB: an unoptimised build may put the constant on the stack before boxing it,
    // so build it on a thread with room for that.
    std::thread::Builder::new()
        .stack_size(32 << 20)
        .spawn(|| Box::new(CloseFitWorkspace::EMPTY))
        .unwrap()
        .join()
        .unwrap()
}

fn rectangle(ws: &mut CloseFitWorkspace, h: f64, body: usize) {
    let o = Offsets {
        y: &RECT_Y,
        z: &RECT_Z,
    };
    ws.prepare(&o, h, Resolution { body }).unwrap();
}

/// (h/T, ω, a22, b22, a33, b33, a44, b44, a24, |F3|) of the reference table.
const REFERENCE: [[f64; 10]; 20] = [
    [
        1.1, 0.9903, 1496.0, 5790.0, 9550.0, 5786.0, 799.4, 234.7, 367.6, 1.901e4,
    ],
    [
        1.1, 1.566, 563.0, 5873.0, 9608.0, 5281.0, 761.2, 243.7, 178.8, 1.742e4,
    ],
    [
        1.1, 2.214, 235.4, 5663.0, 9713.0, 4442.0, 746.4, 244.6, 108.8, 1.488e4,
    ],
    [
        1.1, 3.132, 84.26, 5025.0, 9961.0, 2858.0, 736.2, 235.1, 68.27, 1.038e4,
    ],
    [
        1.1, 3.835, 74.49, 4264.0, 1.023e4, 1579.0, 731.4, 213.5, 55.83, 6803.0,
    ],
    [
        1.2, 0.9903, 2403.0, 5060.0, 5405.0, 5516.0, 600.8, 234.1, 610.6, 1.892e4,
    ],
    [
        1.2, 1.566, 985.3, 5588.0, 5466.0, 4996.0, 535.3, 265.8, 305.5, 1.72e4,
    ],
    [
        1.2, 2.214, 422.5, 5557.0, 5580.0, 4134.0, 507.3, 276.8, 179.6, 1.448e4,
    ],
    [
        1.2, 3.132, 137.1, 4983.0, 5849.0, 2525.0, 488.4, 271.4, 105.1, 9730.0,
    ],
    [
        1.2, 3.835, 86.88, 4207.0, 6140.0, 1288.0, 480.1, 245.2, 81.11, 6093.0,
    ],
    [
        2.0, 0.9903, 3329.0, 1803.0, 1707.0, 4190.0, 551.2, 111.3, 979.4, 1.836e4,
    ],
    [
        2.0, 1.566, 2382.0, 3710.0, 1774.0, 3652.0, 497.9, 243.0, 753.6, 1.587e4,
    ],
    [
        2.0, 2.214, 1283.0, 5276.0, 1915.0, 2746.0, 426.5, 379.4, 472.6, 1.211e4,
    ],
    [
        2.0, 3.132, 319.8, 5263.0, 2277.0, 1206.0, 344.1, 432.4, 189.5, 6453.0,
    ],
    [
        2.0, 3.835, 121.5, 4229.0, 2600.0, 405.8, 316.3, 359.2, 112.0, 3268.0,
    ],
    [
        4.0, 0.9903, 2970.0, 608.0, 1488.0, 2988.0, 540.8, 40.22, 923.6, 1.752e4,
    ],
    [
        4.0, 1.566, 3031.0, 2320.0, 1505.0, 2609.0, 555.0, 167.3, 958.0, 1.404e4,
    ],
    [
        4.0, 2.214, 1867.0, 5736.0, 1594.0, 1870.0, 473.5, 463.6, 648.8, 9556.0,
    ],
    [
        4.0, 3.132, 303.3, 5525.0, 1921.0, 689.9, 330.1, 491.8, 174.3, 4671.0,
    ],
    [
        4.0, 3.835, 117.5, 4252.0, 2160.0, 225.3, 305.4, 374.4, 104.7, 2407.0,
    ],
];

#[test]
fn influence_rows_close_round_the_boundary() {
    let mut ws = workspace();
    rectangle(&mut ws, 1.2, 32);
    let n = ws.mesh.n;
    for i in 0..n {
        let s: f64 = ws.dn_ln_r[i * n..i * n + n].iter().sum();
        assert!((s - PI).abs() < 1e-9, "row {i}: {s}");
    }
}

#[test]
fn rectangle_in_finite_depth_matches_the_exact_solution() {
    let mut ws = workspace();
    let e = env();
    let mut worst = [0.0f64; 8];
    for row in REFERENCE {
        rectangle(&mut ws, row[0], 96);
        let c = ws.solve(&e, row[1]).unwrap();
        let got = [
            c.a22,
            c.b22,
            c.a33,
            c.b33,
            c.a44,
            c.b44,
            c.a24,
            c.exciting[1].norm(),
        ];
        for (k, (g, r)) in got.iter().zip(&row[2..]).enumerate() {
            // Relative to the larger of the pair's added mass and damping, so that a small
            // damping near its zero is not over-weighted.
            let scale = match k {
                0 | 1 => row[2].abs().max(row[3].abs()),
                2 | 3 => row[4].abs().max(row[5].abs()),
                4 | 5 => row[6].abs().max(row[7].abs()),
                _ => r.abs(),
            };
            worst[k] = worst[k].max((g - r).abs() / scale);
        }
        std::eprintln!(
            "h/T {} ω {}: a22 {:.4} b22 {:.4} a33 {:.4} b33 {:.4} a44 {:.4} b44 {:.4} a24 {:.4} F3 {:.4} (panels {})",
            row[0], row[1], c.a22 / row[2], c.b22 / row[3], c.a33 / row[4], c.b33 / row[5],
            c.a44 / row[6], c.b44 / row[7], c.a24 / row[8], c.exciting[1].norm() / row[9], c.panels
        );
    }
    std::eprintln!("worst relative errors: {worst:?}");
    // The panels' discretisation error (the convergence test shows it falling as panels
    // are added): at this resolution added mass and damping are within 0.6 % of the exact
    // solution relative to the larger of the pair, a24 within 1.5 % and |F3| within 1 %
    // (the worst points are the small forces and couplings of the shortest waves).
    let tol = [0.006, 0.006, 0.006, 0.006, 0.006, 0.006, 0.015, 0.01];
    for (w, t) in worst.iter().zip(tol) {
        assert!(*w < t, "{worst:?}");
    }
}

#[test]
fn identities_hold() {
    let mut ws = workspace();
    let e = env();
    for h in [1.1, 1.2, 2.0, 4.0] {
        rectangle(&mut ws, h, 96);
        for omega in [0.5, 1.0, 2.0, 3.5] {
            let c = ws.solve(&e, omega).unwrap();
            std::eprintln!(
                "h {h} ω {omega}: ff/p b22 {:.5} b33 {:.5} b44 {:.5} a42/a24 {:.5} b42/b24 {:.5} b24²/(b22 b44) {:.5} haskind/direct {:.5} {:.5} {:.5}",
                c.far_field_damping[0] / c.b22, c.far_field_damping[1] / c.b33, c.far_field_damping[2] / c.b44,
                c.a42 / c.a24, c.b42 / c.b24, c.b24 * c.b24 / (c.b22 * c.b44),
                (c.exciting_haskind[0] - c.exciting[0]).norm() / c.exciting[0].norm(),
                (c.exciting_haskind[1] - c.exciting[1]).norm() / c.exciting[1].norm(),
                (c.exciting_haskind[2] - c.exciting[2]).norm() / c.exciting[2].norm(),
            );
            // Each pair below is two discretisations of one exact quantity: they agree to
            // the panels' discretisation error, which the convergence test shows is below
            // 1 % at this resolution (and falls as panels are added).
            let rel = |a: f64, b: f64| (a - b).abs() / a.abs().max(b.abs()).max(1e-30);
            let tol = 1e-2;
            // Damping from the far field equals damping from the pressure.
            assert!(
                rel(c.b33, c.far_field_damping[1]) < tol,
                "h {h} ω {omega}: {c:?}"
            );
            assert!(
                rel(c.b22, c.far_field_damping[0]) < tol,
                "h {h} ω {omega}: {c:?}"
            );
            assert!(
                rel(c.b44, c.far_field_damping[2]) < tol,
                "h {h} ω {omega}: {c:?}"
            );
            // Reciprocity, and one propagating mode: b24² = b22 b44.
            let coupling = libm::sqrt(c.a22.abs() * c.a44.abs());
            assert!((c.a24 - c.a42).abs() < tol * coupling, "{c:?}");
            assert!(rel(c.b24, c.b42) < tol, "{c:?}");
            assert!(rel(c.b24 * c.b24, c.b22 * c.b44) < tol, "{c:?}");
            // Haskind equals the diffraction solution.
            for m in 0..3 {
                let (d, hk) = (c.exciting[m], c.exciting_haskind[m]);
                assert!((d - hk).norm() < tol * d.norm(), "mode {m}: {d} {hk}");
            }
        }
    }
}

/// The error against the exact solution at h/T = 1.1 and 2, ω = 2.214 rad/s, for each
/// resolution: (a33, a44, b44) relative errors.
fn errors_at(ws: &mut CloseFitWorkspace, body: usize) -> [f64; 6] {
    let e = env();
    let mut out = [0.0; 6];
    for (k, (h, r)) in [(1.1, REFERENCE[2]), (2.0, REFERENCE[12])]
        .into_iter()
        .enumerate()
    {
        rectangle(ws, h, body);
        let c = ws.solve(&e, 2.214).unwrap();
        out[3 * k] = (c.a33 / r[4] - 1.0).abs();
        out[3 * k + 1] = (c.a44 / r[6] - 1.0).abs();
        out[3 * k + 2] = (c.b44 / r[7] - 1.0).abs();
    }
    out
}

#[test]
fn the_error_falls_as_panels_are_added() {
    let mut ws = workspace();
    let mut last = [f64::INFINITY; 6];
    for body in [16, 32, 64] {
        let e = errors_at(&mut ws, body);
        std::eprintln!(
            "body panels {body} ({} in all): errors {e:?}",
            ws.panel_count()
        );
        let worst = e.iter().fold(0.0f64, |m, v| m.max(*v));
        let before = last.iter().fold(0.0f64, |m, v| m.max(*v));
        assert!(worst < 0.8 * before, "{e:?} after {last:?}");
        last = e;
    }
}

#[test]
fn long_waves_in_shallow_water_reach_their_limits() {
    // ω → 0 in depth h: b33 → 2ρb²√(g/h) and |F3| → 2ρgb (b the half-beam).
    let mut ws = workspace();
    let e = env();
    let (rho, g) = (e.water_density_kg_m3, e.gravity_m_s2);
    let h = 2.0;
    rectangle(&mut ws, h, 64);
    let mut last = f64::INFINITY;
    for omega in [0.2, 0.1, 0.05] {
        let c = ws.solve(&e, omega).unwrap();
        let rb = c.b33 / (2.0 * rho * libm::sqrt(g / h));
        let rf = c.exciting[1].norm() / (2.0 * rho * g);
        std::eprintln!("ω {omega}: b33 ratio {rb:.4}, |F3| ratio {rf:.4}");
        let off = (rb - 1.0).abs().max((rf - 1.0).abs());
        assert!(off < last, "ω {omega}: {rb} {rf}");
        last = off;
    }
    // At ω = 0.05 rad/s (kh = 0.011) both are within 1 %.
    assert!(last < 0.01, "{last}");
}

#[test]
fn a_thin_keel_gap_is_the_squeeze_film() {
    // A barge-like box, B/T = 6.6, at ω = 0.5 rad/s: a33 / (2ρb³/(3d)) tends to 1 slowly as
    // the gap d closes; the exact solution gives 1.22 at d/T = 0.4 and 1.08 at d/T = 0.05.
    let mut ws = workspace();
    let e = env();
    let (b, t) = (9.0, 9.0 / 3.3);
    let y = [0.0, b, b];
    let z = [0.0, 0.0, t];
    for (gap, want) in [(0.4, 1.22), (0.05, 1.08)] {
        let d = gap * t;
        ws.prepare(&Offsets { y: &y, z: &z }, t + d, Resolution { body: 64 })
            .unwrap();
        let c = ws.solve(&e, 0.5).unwrap();
        let ratio = c.a33 / (2.0 * e.water_density_kg_m3 * b * b * b / (3.0 * d));
        std::eprintln!("d/T {gap}: a33 ratio {ratio:.4} ({} panels)", c.panels);
        // The reference's two printed digits, and the panels' 1–2 %.
        assert!((ratio / want - 1.0).abs() < 0.03, "d/T {gap}: {ratio}");
    }
}

#[test]
fn refuses_what_it_cannot_solve() {
    let mut ws = workspace();
    let bad = |y: &[f64], z: &[f64], h: f64, ws: &mut CloseFitWorkspace| {
        ws.prepare(&Offsets { y, z }, h, Resolution::default())
    };
    // A plate (B/T < 0.1), a re-entrant contour, a depth at or above the draft, NaN.
    assert!(bad(&[0.0, 0.04, 0.04], &[0.0, 0.0, 1.0], 2.0, &mut ws).is_err());
    assert!(bad(&[0.0, 1.0, 1.0, 1.0], &[0.0, 0.5, 0.3, 1.0], 2.0, &mut ws).is_err());
    assert!(bad(&RECT_Y, &RECT_Z, 1.0, &mut ws).is_err());
    assert!(bad(&[0.0, f64::NAN, 1.0], &RECT_Z, 2.0, &mut ws).is_err());
    // A keel wider than the waterline that folds back on itself within half a millimetre
    // (found by the fuzzer: the panels gave negative damping).
    let (mut y, mut z) = ([0.0; MAX_POINTS], [0.0; MAX_POINTS]);
    let m = cut_at_draft(
        &[19.9997, 4.9416],
        &[0.0, 0.000_476_8],
        0.1832,
        &mut y,
        &mut z,
    )
    .unwrap();
    assert!(bad(&y[..m], &z[..m], 0.0, &mut ws).is_err());
    // Solving before any section is prepared.
    assert!(ws.solve(&env(), 1.0).is_err());
}

/// docs/finite-depth-convergence.md is this table, regenerated and compared here (set
/// `SSMLP_BLESS=1` to rewrite it): the rectangle's coefficients at ω = 2.214 rad/s
/// (ξ = 0.5) against the panels on its half contour, and their ratio to the exact solution.
#[test]
fn convergence_table_in_the_docs_is_current() {
    use core::fmt::Write as _;
    let mut ws = workspace();
    let e = env();
    let mut t = alloc::string::String::from(
        "# Close-fit convergence: the rectangle B = 2 m, T = 1 m at ω = 2.214 rad/s\n\n\
         Generated by `convergence_table_in_the_docs_is_current` in\n\
         `core/src/section/close_fit/tests.rs` (regenerate with `SSMLP_BLESS=1`); the ratios\n\
         are to the exact solution of `docs/reference/finite-depth-rectangle.md`.\n\n\
         | h/T | body panels | all panels | a22 | b22 | a33 | b33 | a44 | b44 | a24 |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (h, r) in [
        (1.1, REFERENCE[2]),
        (1.2, REFERENCE[7]),
        (2.0, REFERENCE[12]),
        (4.0, REFERENCE[17]),
    ] {
        for body in [16, 32, 64, 96] {
            rectangle(&mut ws, h, body);
            let c = ws.solve(&e, 2.214).unwrap();
            let body_panels = ws
                .mesh
                .panels()
                .iter()
                .filter(|p| p.part == Part::Body)
                .count();
            let ratios = [
                c.a22 / r[2],
                c.b22 / r[3],
                c.a33 / r[4],
                c.b33 / r[5],
                c.a44 / r[6],
                c.b44 / r[7],
                c.a24 / r[8],
            ];
            let _ = write!(t, "| {h} | {body_panels} | {} |", c.panels);
            for v in ratios {
                let _ = write!(t, " {v:.4} |");
            }
            t.push('\n');
        }
    }
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../docs/finite-depth-convergence.md");
    if std::env::var_os("SSMLP_BLESS").is_some() {
        std::fs::write(&path, &t).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == t,
        "docs/finite-depth-convergence.md is stale: rerun with SSMLP_BLESS=1"
    );
}

/// The deep rows of the reference table: (ω, a22, b22, a33, b33, a44, b44, a24, |F3|).
const DEEP: [[f64; 9]; 5] = [
    [
        0.9903, 2963.0, 216.2, 2584.0, 2560.0, 541.9, 14.56, 925.1, 1.596e4,
    ],
    [
        1.566, 3404.0, 2200.0, 1816.0, 2541.0, 583.6, 162.2, 1061.0, 1.265e4,
    ],
    [
        2.214, 1839.0, 6064.0, 1645.0, 1781.0, 469.6, 495.1, 638.3, 8905.0,
    ],
    [
        3.132, 296.0, 5518.0, 1878.0, 640.1, 328.5, 490.8, 170.8, 4489.0,
    ],
    [
        3.835, 117.2, 4251.0, 2075.0, 208.8, 305.0, 374.0, 104.3, 2316.0,
    ],
];

/// The largest relative error of (a22, b22, a33, b33, a44, b44) against `want`, each pair
/// relative to the larger of its added mass and damping (a damping near its zero is not
/// over-weighted), and of a24 relative to √(a22 a44).
fn worst_pair_error(c: &CloseFitCoefficients, want: [f64; 7]) -> f64 {
    let got = [c.a22, c.b22, c.a33, c.b33, c.a44, c.b44];
    let mut worst = 0.0f64;
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        let pair = (want[2 * (k / 2)].abs()).max(want[2 * (k / 2) + 1].abs());
        worst = worst.max((g - w).abs() / pair);
    }
    let coupling = libm::sqrt(want[0].abs() * want[4].abs());
    worst.max((c.a24 - want[6]).abs() / coupling)
}

#[test]
fn rectangle_in_deep_water_matches_the_exact_solution() {
    let mut ws = workspace();
    let e = env();
    rectangle(&mut ws, 0.0, 64);
    let mut worst = 0.0f64;
    for row in DEEP {
        let c = ws.solve(&e, row[0]).unwrap();
        let want = [row[1], row[2], row[3], row[4], row[5], row[6], row[7]];
        worst = worst.max(worst_pair_error(&c, want));
        // |F3| and the identities.
        assert!(
            (c.exciting[1].norm() / row[8] - 1.0).abs() < 0.01,
            "ω {}: {c:?}",
            row[0]
        );
        for m in 0..3 {
            let (d, hk) = (c.exciting[m], c.exciting_haskind[m]);
            assert!(
                (d - hk).norm() < 0.03 * d.norm(),
                "ω {} mode {m}: {d} {hk}",
                row[0]
            );
        }
        let pair = c.a33.abs().max(c.b33);
        assert!(
            (c.far_field_damping[1] - c.b33).abs() < 0.01 * pair,
            "{c:?}"
        );
    }
    std::eprintln!("deep rectangle: worst pair error {worst:.4}");
    // The panels' discretisation error at this resolution, as in finite depth.
    assert!(worst < 0.006, "{worst}");
}

#[test]
fn semicircle_matches_the_multipole_reference() {
    // The semicircle of radius 1 of docs/reference/hydro.md, a = A/(ρA), b = B/(ρA)·√(R/g),
    // ξ = ω²R/g; the contour is 32 offsets on the circle (the polygon's area is 0.2 % short of
    // the circle's, the tolerance below allows for it and for the panels).
    let (y, z) = semicircle_offsets();
    let mut ws = workspace();
    let e = env();
    ws.prepare(&Offsets { y: &y, z: &z }, 0.0, Resolution { body: 64 })
        .unwrap();
    let area = 0.5 * PI;
    let rho_a = e.water_density_kg_m3 * area;
    let sq = libm::sqrt(1.0 / e.gravity_m_s2);
    // ξ, a33, b33, a22, b22.
    for (xi, a33, b33, a22, b22) in [
        (0.2, 0.9875, 0.6150, 1.2822, 0.1119),
        (0.5, 0.6446, 0.5738, 0.9933, 0.6019),
        (1.0, 0.6050, 0.3964, 0.3818, 0.7472),
        (1.5, 0.6649, 0.2592, 0.2257, 0.6448),
    ] {
        let omega = libm::sqrt(xi * e.gravity_m_s2);
        let c = ws.solve(&e, omega).unwrap();
        let got = [
            c.a33 / rho_a,
            c.b33 / rho_a * sq,
            c.a22 / rho_a,
            c.b22 / rho_a * sq,
        ];
        std::eprintln!("semicircle ξ {xi}: {got:?}");
        for (g, w) in got.iter().zip([a33, b33, a22, b22]) {
            assert!(
                (g - w).abs() < 0.005 * a33.max(a22).max(b33).max(b22),
                "ξ {xi}: {got:?}"
            );
        }
        // Roll about the centre of a circle is exactly zero.
        assert!(c.a44.abs() < 0.01 * c.a22, "ξ {xi}: a44 {}", c.a44);
    }
}

/// The semicircle of radius 1 as [`MAX_POINTS`] offsets equally spaced in angle, keel to
/// waterline.
fn semicircle_offsets() -> ([f64; MAX_POINTS], [f64; MAX_POINTS]) {
    let n = MAX_POINTS;
    let (mut y, mut z) = ([0.0; MAX_POINTS], [0.0; MAX_POINTS]);
    for i in 0..n {
        let t = 0.5 * PI * i as f64 / (n - 1) as f64;
        y[i] = libm::sin(t);
        z[i] = 1.0 - libm::cos(t);
    }
    (y, z)
}

/// The Lewis form of `shape` traced by [`MAX_POINTS`] offsets, keel to waterline.
fn lewis_offsets(shape: &crate::section::SectionShape) -> ([f64; MAX_POINTS], [f64; MAX_POINTS]) {
    let form = crate::section::lewis::LewisForm::fit(shape).unwrap();
    let (mut y, mut z) = ([0.0; MAX_POINTS], [0.0; MAX_POINTS]);
    for i in 0..MAX_POINTS {
        let (x2, y2) = form.point(0.5 * PI * i as f64 / (MAX_POINTS - 1) as f64);
        y[i] = x2;
        z[i] = (shape.draft_m - y2).max(0.0);
    }
    z[0] = 0.0;
    z[MAX_POINTS - 1] = shape.draft_m;
    (y, z)
}

#[test]
fn a_lewis_form_solved_close_fit_agrees_with_the_multipoles() {
    // The Lewis form of B 10 m, T 4 m, σ 0.9 traced by 32 offsets, against the core's
    // Ursell–Tasai multipole solution of the same form.
    let shape = crate::section::SectionShape {
        beam_m: 10.0,
        draft_m: 4.0,
        area_m2: 36.0,
    };
    let (y, z) = lewis_offsets(&shape);
    let mut ws = workspace();
    let e = env();
    ws.prepare(&Offsets { y: &y, z: &z }, 0.0, Resolution { body: 64 })
        .unwrap();
    for omega in [0.4, 0.8, 1.2, 1.8] {
        let c = ws.solve(&e, omega).unwrap();
        let m = crate::section::section_coefficients(&e, &shape, omega, 0).unwrap();
        let want = [m.a22, m.b22, m.a33, m.b33, m.a44, m.b44, m.a24];
        let err = worst_pair_error(&c, want);
        std::eprintln!("Lewis ω {omega}: worst pair error {err:.4}");
        // The panels' error and the polygon of 32 offsets against the smooth form.
        assert!(err < 0.006, "ω {omega}: close-fit {c:?} multipoles {m:?}");
    }
}

#[test]
fn deep_finite_depth_is_deep_water() {
    // h = 20 b against deep water, within 1 %, once the depth is more than half a wavelength
    // (kh > π; the depth's effect then decays like 1/h²).
    let mut ws = workspace();
    let e = env();
    let mut deep = [CloseFitCoefficients::default(); 3];
    let omegas = [1.6, 2.2, 3.0];
    rectangle(&mut ws, 0.0, 64);
    for (d, &w) in deep.iter_mut().zip(&omegas) {
        *d = ws.solve(&e, w).unwrap();
    }
    rectangle(&mut ws, 20.0, 64);
    for (d, &w) in deep.iter().zip(&omegas) {
        let c = ws.solve(&e, w).unwrap();
        let want = [d.a22, d.b22, d.a33, d.b33, d.a44, d.b44, d.a24];
        let err = worst_pair_error(&c, want);
        std::eprintln!("h = 20 b, ω {w}: worst pair difference from deep {err:.4}");
        assert!(err < 0.01, "ω {w}: {c:?} deep {d:?}");
    }
}

#[test]
fn oblique_excitation_is_the_beam_sea_haskind_force_at_ninety_degrees() {
    // At sin µ = 1 the oblique form is the solve's own Haskind force (the same integrals):
    // to round-off; and within the panels' error of the direct diffraction force. In finite
    // and in deep water.
    let mut ws = workspace();
    let e = env();
    for h in [0.0, 1.2, 3.0] {
        rectangle(&mut ws, h, 48);
        for omega in [0.5, 1.0, 2.0] {
            let c = ws.solve(&e, omega).unwrap();
            let f = ws.exciting_at_sine(&e, 1.0);
            let got = [f.f2, f.f3, f.f4];
            for (j, (g, w)) in got.iter().zip(&c.exciting_haskind).enumerate() {
                assert!(
                    (g - w).norm() <= 1e-12 * w.norm().max(1.0),
                    "h {h} ω {omega} mode {j}: {g} vs {w}"
                );
            }
            for (j, (g, w)) in got.iter().zip(&c.exciting).enumerate().take(2) {
                assert!(
                    (g - w).norm() <= 0.01 * w.norm(),
                    "h {h} ω {omega} mode {j}: {g} vs direct {w}"
                );
            }
        }
    }
}

#[test]
fn oblique_excitation_of_a_lewis_form_agrees_with_the_multipoles() {
    // The Lewis form traced by offsets, deep water: the close-fit sectional forces at four
    // headings against the multipole path's (hydrodynamics.md §5.1–5.2), within 1 % of the force's
    // scale ρgB (the panels and the 32-point polygon).
    let shape = crate::section::SectionShape {
        beam_m: 10.0,
        draft_m: 4.0,
        area_m2: 36.0,
    };
    let (y, z) = lewis_offsets(&shape);
    let mut ws = workspace();
    let e = env();
    ws.prepare(&Offsets { y: &y, z: &z }, 0.0, Resolution { body: 64 })
        .unwrap();
    let mut solver = crate::section::SectionSolver::EMPTY;
    solver.prepare_shape(&shape, 40, 10.0).unwrap();
    let mut pot = crate::section::Potentials::EMPTY;
    let scale = e.water_density_kg_m3 * e.gravity_m_s2 * shape.beam_m;
    for omega in [0.4, 0.8, 1.4] {
        ws.solve(&e, omega).unwrap();
        solver.coefficients(&e, omega, Some(&mut pot)).unwrap();
        for s in [0.0, 0.5, 0.866, 1.0] {
            let f = ws.exciting_at_sine(&e, s);
            let (fk, fd) = crate::section::exciting_force_at_sine(&pot, &e, omega, s);
            let m = fk + fd;
            let err = [
                (f.f2 - m.f2).norm(),
                (f.f3 - m.f3).norm(),
                (f.f4 - m.f4).norm() / shape.draft_m,
            ]
            .into_iter()
            .fold(0.0, f64::max)
                / scale;
            std::eprintln!("Lewis ω {omega} sin µ {s}: worst force difference {err:.5} ρgB");
            assert!(err < 0.01, "ω {omega} s {s}: {f:?} vs {m:?}");
        }
    }
}

#[test]
fn pressure_integral_of_the_rectangle_is_its_closed_form() {
    // ∫∫ Z₀ cos(qy) dA over B × T: 2 sin(qb)/q · ∫₋T⁰ Z₀ dz (b the half-beam), in deep water
    // and in depth 1.5 T; the midpoint rule on the wall's panels is second order.
    let mut ws = workspace();
    let e = env();
    for h in [0.0, 1.5] {
        rectangle(&mut ws, h, 64);
        let omega = 1.3;
        ws.solve(&e, omega).unwrap();
        let v = crate::depth::Vertical::new(omega * omega / e.gravity_m_s2, h).unwrap();
        for q in [0.0, 0.4, 1.5] {
            let across = if q == 0.0 { 1.0 } else { libm::sin(q) / q };
            let want = 2.0 * across * v.integral_to_surface(1.0);
            let got = ws.pressure_integral(q);
            assert!(
                (got / want - 1.0).abs() < 1e-3,
                "h {h} q {q}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn infinite_frequency_heave_is_the_lewis_limit() {
    // reference/hydro.md: A33(∞)/(ρA) = 1 for the semicircle (the half of a circle's
    // added mass ρπR², its image flow odd about the surface) and 1.03287 for the Lewis form
    // B/T = 2, σ = 0.9 (Landweber & de Macagno's closed form). The 32-offset polygon of the
    // circle is 0.2 % short of its area, so 0.5 % covers it and the panels.
    let e = env();
    let mut ws = workspace();
    let (y, z) = semicircle_offsets();
    ws.prepare(&Offsets { y: &y, z: &z }, 0.0, Resolution { body: 64 })
        .unwrap();
    let c = ws.solve_infinite_frequency(&e).unwrap();
    let semicircle = c.a33 / (e.water_density_kg_m3 * 0.5 * PI);
    let shape = crate::section::SectionShape {
        beam_m: 2.0,
        draft_m: 1.0,
        area_m2: 0.9 * 2.0,
    };
    let (y, z) = lewis_offsets(&shape);
    ws.prepare(&Offsets { y: &y, z: &z }, 0.0, Resolution { body: 64 })
        .unwrap();
    let c = ws.solve_infinite_frequency(&e).unwrap();
    let lewis = c.a33 / (e.water_density_kg_m3 * shape.area_m2);
    std::eprintln!("a33(∞)/ρA: semicircle {semicircle:.5} (1), Lewis {lewis:.5} (1.03287)");
    assert!((semicircle - 1.0).abs() < 5e-3, "{semicircle}");
    assert!((lewis - 1.03287).abs() < 5e-3, "{lewis}");
    assert!((c.a24 - c.a42).abs() < 1e-3 * c.a22, "{c:?}");
}

#[test]
fn high_frequencies_approach_the_infinite_frequency() {
    // The rectangle in deep water and in h/T = 1.2, 3: as ξ grows the added masses tend to
    // their infinite-frequency values, the difference like 1/K (halving as ξ doubles; at
    // ξ = 40 within 6 %), and a depth of 20 b at the infinite frequency is deep water.
    let e = env();
    let mut ws = workspace();
    let mut deep = InfiniteFrequency::default();
    for h in [0.0, 1.2, 3.0, 20.0] {
        rectangle(&mut ws, h, 64);
        let inf = ws.solve_infinite_frequency(&e).unwrap();
        if h == 0.0 {
            deep = inf;
        }
        let mut last = f64::INFINITY;
        for xi in [5.0, 10.0, 20.0, 40.0] {
            let omega = libm::sqrt(xi * e.gravity_m_s2);
            let c = ws.solve(&e, omega).unwrap();
            let d = [
                (c.a22 - inf.a22) / inf.a22,
                (c.a33 - inf.a33) / inf.a33,
                (c.a44 - inf.a44) / inf.a44,
            ];
            let worst = d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            std::eprintln!("h {h} ξ {xi}: (a − a∞)/a∞ {d:.4?}");
            assert!(worst < 0.6 * last + 1e-3, "h {h} ξ {xi}: {d:?}");
            last = worst;
        }
        assert!(last < 0.06, "h {h}: {last}");
        assert!((inf.a24 - inf.a42).abs() < 1e-3 * inf.a22.abs(), "{inf:?}");
        if h == 20.0 {
            for (a, b) in [
                (inf.a22, deep.a22),
                (inf.a33, deep.a33),
                (inf.a44, deep.a44),
            ] {
                assert!((a - b).abs() < 0.01 * b, "h = 20 b: {inf:?} deep {deep:?}");
            }
        }
    }
}

//! Sectional wave exciting forces at zero speed, any heading (hydrodynamics.md §5.1–5.2), per
//! unit length and unit wave amplitude, ship axes, at the section's own x (the strip theory
//! multiplies by `e^{−ikx cos µ}`).
//!
//! - Froude–Krylov: `f_j^FK = −∮ p0 n_j dl`, `p0 = ρg e^{kz} e^{−iky sin µ}`;
//! - diffraction (STF, 2-D Haskind form): `f_j^D = ρω² ∫_C ψ_j e^{kz} e^{−iky sin µ}
//!   (n_z − i n_y sin µ) dl`, with the radiation potentials per unit velocity of the ship
//!   modes: `ψ2 = φ^(2)`, `ψ3 = −φ^(3)`, `ψ4 = −φ^(4)` (2-D heave is down, 2-D roll reversed).
//!
//! On the right half contour (θ from keel to waterline) y = x₂, z = −y₂, n_y dl = −y₂' dθ,
//! n_z dl = −x₂' dθ, n_4 dl = −(x₂x₂' + y₂y₂') dθ; the left half mirrors y, n_y and n_4, and
//! the potentials by symmetry (heave even; sway and roll odd).

use super::multipole::{Potentials, MAX_NODES};
use crate::environment::Environment;
use crate::linalg::C64;

/// Sway force, heave force and roll moment (about the waterline point) per unit length and
/// unit wave amplitude: N/m/m and N·m/m/m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SectionalForce {
    /// Sway (y) force.
    pub f2: C64,
    /// Heave (z) force.
    pub f3: C64,
    /// Roll moment about x through the waterline point.
    pub f4: C64,
}

impl core::ops::Add for SectionalForce {
    type Output = SectionalForce;
    fn add(self, o: SectionalForce) -> SectionalForce {
        SectionalForce {
            f2: self.f2 + o.f2,
            f3: self.f3 + o.f3,
            f4: self.f4 + o.f4,
        }
    }
}

/// Froude–Krylov and diffraction forces at `omega_rad_s` and heading `mu_rad` on the section
/// whose radiation potentials at that frequency are `pot` (from
/// [`super::SectionSolver::coefficients`], which also records the contour nodes the FK
/// part integrates over).
/// Returns (Froude–Krylov, diffraction).
pub fn exciting_force(
    pot: &Potentials,
    env: &Environment,
    omega_rad_s: f64,
    mu_rad: f64,
) -> (SectionalForce, SectionalForce) {
    exciting_force_at_sine(pot, env, omega_rad_s, libm::sin(mu_rad))
}

/// [`exciting_force`] for the heading whose sine is `sin_mu`: the sectional forces depend on
/// the heading only through the transverse wavenumber k sin µ.
pub fn exciting_force_at_sine(
    pot: &Potentials,
    env: &Environment,
    omega_rad_s: f64,
    sin_mu: f64,
) -> (SectionalForce, SectionalForce) {
    let k = env.deep_water_wave_number(omega_rad_s);
    let s = sin_mu;
    // On the right half (y = x₂) the incident factor is R = e^{−k y₂} e^{−ik x₂ s}; on the
    // left half (y = −x₂) its conjugate. So p_R + p_L = 2 Re R, p_R − p_L = 2i Im R, and
    // the diffraction kernels (n_z − i s n_y) of the two halves are conjugates too: each
    // force is a real sum over the right half times a constant (hydrodynamics.md §5.1–5.2).
    let (mut fk3, mut fk2, mut fk4) = (0.0, 0.0, 0.0);
    let zero = C64::new(0.0, 0.0);
    let (mut d3, mut d2, mut d4) = (zero, zero, zero);
    let n = pot.len.min(MAX_NODES);
    // The transverse phases −k x₂ s of all nodes in one vectorised pass (none at all in head
    // and following seas, s = 0).
    let (mut sin, mut cos) = ([0.0; MAX_NODES], [1.0; MAX_NODES]);
    if s != 0.0 {
        let mut phase = [0.0; MAX_NODES];
        for (p, &x) in phase.iter_mut().zip(pot.x.iter()).take(n) {
            *p = -k * x * s;
        }
        crate::special::trig::sincos_into(&phase[..n], &mut sin, &mut cos);
    }
    for q in 0..n {
        let w = pot.weight[q];
        let (x, y, dx, dy) = (pot.x[q], pot.y[q], pot.dx[q], pot.dy[q]);
        let decay = pot.decay[q];
        let (rc, rs) = (decay * cos[q], decay * sin[q]);
        let n4 = x * dx + y * dy;
        // Froude–Krylov: f3 = ∫ (p_R + p_L) x₂', f2 = ∫ (p_R − p_L) y₂', f4 = ∫ (p_R − p_L) N4.
        fk3 += rc * dx * w;
        fk2 += rs * dy * w;
        fk4 += rs * n4 * w;
        // Diffraction kernel on the right half: R (−x₂' + i s y₂').
        let kern_re = -rc * dx - s * rs * dy;
        let kern_im = s * rc * dy - rs * dx;
        d3 += pot.heave[q] * (kern_re * w);
        d2 += pot.sway[q] * (kern_im * w);
        d4 += pot.roll[q] * (kern_im * w);
    }
    let rho_g2 = 2.0 * env.water_density_kg_m3 * env.gravity_m_s2;
    let rho_w2 = 2.0 * env.water_density_kg_m3 * omega_rad_s * omega_rad_s;
    let i = C64::new(0.0, 1.0);
    let fk = SectionalForce {
        f2: C64::new(0.0, rho_g2 * fk2),
        f3: C64::new(rho_g2 * fk3, 0.0),
        f4: C64::new(0.0, rho_g2 * fk4),
    };
    // Ship-mode potentials ψ3 = −φ3, ψ2 = φ2, ψ4 = −φ4 (module note).
    let df = SectionalForce {
        f2: i * d2 * rho_w2,
        f3: -d3 * rho_w2,
        f4: -(i * d4) * rho_w2,
    };
    (fk, df)
}

#[cfg(test)]
mod tests {
    use super::super::{LewisForm, SectionShape, SectionSolver};
    use super::*;
    use core::f64::consts::{FRAC_PI_2, PI};

    fn beam_sea(
        shape: &SectionShape,
        xi: f64,
    ) -> (SectionalForce, super::super::SectionCoefficients) {
        let env = Environment::default();
        let omega = libm::sqrt(2.0 * env.gravity_m_s2 * xi / shape.beam_m);
        let mut solver = SectionSolver::EMPTY;
        solver.prepare_shape(shape, 60, 2.0).unwrap();
        let mut pot = Potentials::EMPTY;
        let c = solver.coefficients(&env, omega, Some(&mut pot)).unwrap();
        let (fk, df) = exciting_force(&pot, &env, omega, FRAC_PI_2);
        (fk + df, c)
    }

    #[test]
    fn semicircle_beam_sea_forces_match_the_reference() {
        // reference/hydro.md: |f3|/(ρgBζa) and |f2|/(ρgBζa) at ξ = 0.05, 0.2, 0.5, 1, 2, which
        // "equal the 2-D Haskind values to ≤ 2e-4"; compared at 4 decimals (the print).
        let shape = SectionShape {
            beam_m: 2.0,
            draft_m: 1.0,
            area_m2: 0.5 * PI,
        };
        let rho_g_b =
            Environment::default().water_density_kg_m3 * Environment::default().gravity_m_s2 * 2.0;
        let f3 = [0.8896, 0.7349, 0.5645, 0.3945, 0.2178];
        let f2 = [0.0789, 0.3134, 0.5782, 0.5417, 0.3884];
        for (q, xi) in [0.05, 0.2, 0.5, 1.0, 2.0].into_iter().enumerate() {
            let (f, _) = beam_sea(&shape, xi);
            assert!(
                (f.f3.norm() / rho_g_b - f3[q]).abs() <= 5e-5 + 2e-4 * f3[q],
                "ξ {xi} f3 {}",
                f.f3.norm() / rho_g_b
            );
            assert!(
                (f.f2.norm() / rho_g_b - f2[q]).abs() <= 5e-5 + 2e-4 * f2[q],
                "ξ {xi} f2 {}",
                f.f2.norm() / rho_g_b
            );
        }
    }

    #[test]
    fn haskind_relation_holds_for_lewis_sections() {
        // 2-D Haskind (hydrodynamics.md §5.2): |f_j| = sqrt(ρ g² b_jj / ω), j = 2, 3, for any symmetric
        // section in beam seas; within the energy residual of the damping.
        let env = Environment::default();
        for shape in [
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
            SectionShape {
                beam_m: 1.0,
                draft_m: 1.0,
                area_m2: 0.7,
            },
        ] {
            for xi in [0.05, 0.3, 1.0, 2.0] {
                let (f, c) = beam_sea(&shape, xi);
                let omega = libm::sqrt(2.0 * env.gravity_m_s2 * xi / shape.beam_m);
                let g = env.gravity_m_s2;
                let h3 = libm::sqrt(env.water_density_kg_m3 * g * g * c.b33 / omega);
                let h2 = libm::sqrt(env.water_density_kg_m3 * g * g * c.b22 / omega);
                let tol = 1e-3 + c.energy_residual;
                assert!(
                    (f.f3.norm() / h3 - 1.0).abs() <= tol,
                    "B/T {} ξ {xi}: f3 {} vs {h3}",
                    shape.beam_m / shape.draft_m,
                    f.f3.norm()
                );
                assert!(
                    (f.f2.norm() / h2 - 1.0).abs() <= tol,
                    "B/T {} ξ {xi}: f2 {} vs {h2}",
                    shape.beam_m / shape.draft_m,
                    f.f2.norm()
                );
            }
        }
    }

    #[test]
    fn long_waves_give_the_hydrostatic_heave_force() {
        // ω → 0: f3 → ρ g B (hydrodynamics.md §5.2 check), any heading.
        let env = Environment::default();
        let shape = SectionShape {
            beam_m: 18.0,
            draft_m: 2.737,
            area_m2: 18.0 * 2.737,
        };
        let lewis = LewisForm::fit(&shape).unwrap();
        let mut solver = SectionSolver::EMPTY;
        solver.prepare(&lewis, 30);
        let mut pot = Potentials::EMPTY;
        let omega = 0.02;
        solver.coefficients(&env, omega, Some(&mut pot)).unwrap();
        for mu in [0.0, 0.7, FRAC_PI_2, PI] {
            let (fk, df) = exciting_force(&pot, &env, omega, mu);
            let f = fk + df;
            let want = env.water_density_kg_m3 * env.gravity_m_s2 * 18.0;
            assert!(
                (f.f3.norm() / want - 1.0).abs() < 2e-3,
                "µ {mu}: {}",
                f.f3.norm() / want
            );
            // Head and following seas: no sway force or roll moment on a symmetric section.
            if libm::sin(mu).abs() < 1e-12 {
                assert!(f.f2.norm() < 1e-9 * want && f.f4.norm() < 1e-9 * want * 18.0);
            }
        }
    }
}

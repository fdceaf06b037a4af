//! Sectional added mass and damping per unit length in ship axes (hydrodynamics.md §0, §2.4–2.6),
//! with the built-in checks of §2.5 reported as residuals.
//!
//! Ship axes: y to port (= x₂), z up (= −y₂); ship roll is opposite to the 2-D roll sense,
//! so `a24(ship) = −a24(2-D)`, `b24(ship) = −b24(2-D)`; a22, a33, a44 are unchanged. Roll is
//! about the waterline point O on the centre line.

use super::lewis::{LewisForm, SectionShape};
use super::multipole::{solve_once, Potentials, Radiation2d, SectionSolver, MAX_MULTIPOLES};
use super::{FLAG_ASYMPTOTE, FLAG_NO_DRAFT, FLAG_POOR_CONVERGENCE};
use crate::environment::Environment;
use crate::error::{Error, Field, Result};

/// Above this ν = K·max(B/2, T) (ξ for sections no deeper than half their beam) the
/// infinite-frequency limit is used (b = 0): the multipole series needs ever more terms there
/// and the damping is negligible (hydrodynamics.md §6.2).
pub const XI_MAX: f64 = 25.0;

/// The solver-range parameter ν = K·max(B/2, T) = ξ·max(1, 2T/B).
pub fn range_parameter(xi: f64, beam: f64, draft: f64) -> f64 {
    xi * f64::max(1.0, 2.0 * draft / beam)
}

/// Energy residual above which `FLAG_POOR_CONVERGENCE` is set (hydrodynamics.md §2.6).
pub const ENERGY_RESIDUAL_LIMIT: f64 = 1e-3;

/// Default number of multipoles (hydrodynamics.md §2.6). Measured here: with 30, added mass is within
/// 1e-3 of the 60-term value over the whole solver range (ξ ≤ 25) for sections from B/T = 0.5
/// to 10, and the energy residual is below 1e-3 for ξ ≤ 3 on ship-like sections; damping at
/// high ξ converges more slowly (the residual, reported, grows to ~5e-3 at ξ = 12 for the
/// barge), so pass a larger N (up to [`MAX_MULTIPOLES`]) where high-frequency damping matters.
pub fn default_multipoles(_xi: f64) -> usize {
    DEFAULT_MULTIPOLES
}

/// See [`default_multipoles`].
pub const DEFAULT_MULTIPOLES: usize = 30;

/// 2-D added mass and damping of one section at one frequency, per unit length, SI.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SectionCoefficients {
    /// Sway added mass, kg/m.
    pub a22: f64,
    /// Sway damping, kg/(m·s).
    pub b22: f64,
    /// Sway–roll added mass (ship axes, roll about O), kg.
    pub a24: f64,
    /// Sway–roll damping, kg/s.
    pub b24: f64,
    /// Roll added moment of inertia about O, kg·m.
    pub a44: f64,
    /// Roll damping about O, kg·m/s.
    pub b44: f64,
    /// Heave added mass, kg/m.
    pub a33: f64,
    /// Heave damping, kg/(m·s).
    pub b33: f64,
    /// Area coefficient actually fitted.
    pub sigma_used: f64,
    /// `section::FLAG_*`.
    pub flags: u32,
    /// Largest |energy residual| b/(ρω|c0|²) − 1 of heave and sway, and of roll weighted by
    /// its share of the sway–roll radiated energy (a sway of B/2 per radian as the scale).
    pub energy_residual: f64,
    /// Heave energy residual.
    pub residual_heave: f64,
    /// Sway energy residual.
    pub residual_sway: f64,
    /// Roll energy residual.
    pub residual_roll: f64,
    /// Reciprocity residual (a24 − a42)/max(|a24|, |a42|) in the 2-D frame.
    pub reciprocity_residual: f64,
    /// Radiated-wave amplitude per unit heave amplitude, K|c0| (Ursell's Ā).
    pub wave_ratio_heave: f64,
    /// Radiated-wave amplitude per unit sway amplitude.
    pub wave_ratio_sway: f64,
    /// Radiated-wave amplitude per unit roll amplitude (rad).
    pub wave_ratio_roll: f64,
    /// Non-dimensional frequency ξ = ω²B/(2g).
    pub xi: f64,
    /// Multipoles used per problem (0 when dry or asymptotic).
    pub multipoles: u32,
}

/// Energy residual `Im I / |c0|² − 1` (hydrodynamics.md §2.5 item 1), 0 when both are negligible
/// next to `scale` (a mode that radiates nothing, e.g. roll of a semicircle about O).
fn energy_residual(im_i: f64, c0: num_complex::Complex<f64>, scale: f64) -> f64 {
    let c2 = c0.norm_sqr();
    if c2 <= 1e-12 * scale && im_i.abs() <= 1e-12 * scale {
        0.0
    } else {
        im_i / c2 - 1.0
    }
}

/// Turn the 2-D integrals into ship-axis coefficients (a = −ρ Re I, b = ρω Im I).
fn finish(
    lewis: &LewisForm,
    env: &Environment,
    omega: f64,
    r: &Radiation2d,
    flags: u32,
    n: usize,
) -> SectionCoefficients {
    let rho = env.water_density_kg_m3;
    let k = env.deep_water_wave_number(omega);
    let half = 0.5 * lewis.beam;
    let (s2, s4) = (half * half, half * half * half * half);
    let a = |i: num_complex::Complex<f64>| -rho * i.re;
    let b = |i: num_complex::Complex<f64>| rho * omega * i.im;
    let res_h = energy_residual(r.i33.im, r.c0_heave, s2);
    let res_s = energy_residual(r.i22.im, r.c0_sway, s2);
    let res_r = energy_residual(r.i44.im, r.c0_roll, s4);
    let recip_scale = f64::max(r.i24.re.abs(), r.i42.re.abs());
    // (a24 − a42)/max(|a24|, |a42|) with a = −ρ Re I (2-D frame, as the reference tables).
    let recip = if recip_scale > 1e-12 * s2 * half {
        (r.i42.re - r.i24.re) / recip_scale
    } else {
        0.0
    };
    // Roll about O radiates little (nothing for a semicircle), so its relative residual is
    // weighted by its share of the antisymmetric problem's radiated energy, taking a sway of
    // B/2 per radian as the scale: w = |c0r|² / (|c0r|² + (B/2)² |c0s|²).
    let (r2, s2w) = (r.c0_roll.norm_sqr(), s2 * r.c0_sway.norm_sqr());
    let roll_weight = if r2 + s2w > 0.0 { r2 / (r2 + s2w) } else { 0.0 };
    let worst = res_h.abs().max(res_s.abs()).max(roll_weight * res_r.abs());
    let mut flags = flags | lewis.flags;
    if worst > ENERGY_RESIDUAL_LIMIT {
        flags |= FLAG_POOR_CONVERGENCE;
    }
    // Ship axes: a24(ship) = −a24(2-D) = +ρ Re I; the mean of I24 and I42 (reciprocal pair).
    let i24 = (r.i24 + r.i42) * 0.5;
    SectionCoefficients {
        a22: a(r.i22),
        b22: b(r.i22),
        a24: -a(i24),
        b24: -b(i24),
        a44: a(r.i44),
        b44: b(r.i44),
        a33: a(r.i33),
        b33: b(r.i33),
        sigma_used: lewis.sigma_used,
        flags,
        energy_residual: worst,
        residual_heave: res_h,
        residual_sway: res_s,
        residual_roll: res_r,
        reciprocity_residual: recip,
        wave_ratio_heave: k * crate::linalg::cmath::abs(r.c0_heave),
        wave_ratio_sway: k * crate::linalg::cmath::abs(r.c0_sway),
        wave_ratio_roll: k * crate::linalg::cmath::abs(r.c0_roll),
        xi: omega * omega * lewis.beam / (2.0 * env.gravity_m_s2),
        multipoles: n as u32,
    }
}

fn check_inputs(env: &Environment, shape: &SectionShape, omega: f64) -> Result<()> {
    env.validate()?;
    if !env.is_deep() {
        return Err(Error::Unsupported {
            field: Field::WaterDepth,
            value: env.water_depth_m,
        });
    }
    shape.validate()?;
    if !(omega.is_finite() && omega > 0.0) {
        return Err(Error::invalid(Field::Frequency, omega));
    }
    Ok(())
}

fn dry(omega: f64, beam: f64, env: &Environment) -> SectionCoefficients {
    SectionCoefficients {
        flags: FLAG_NO_DRAFT,
        xi: omega * omega * beam / (2.0 * env.gravity_m_s2),
        ..SectionCoefficients::default()
    }
}

/// Added mass and damping of one section at one frequency, deep water (one-shot; for many
/// frequencies of one section, [`SectionSolver`] reuses the frequency-independent work).
/// `n_multipoles` 0 takes [`default_multipoles`]; above ξ = [`XI_MAX`] the infinite-frequency
/// limit is returned with `FLAG_ASYMPTOTE`.
pub fn section_coefficients(
    env: &Environment,
    shape: &SectionShape,
    omega_rad_s: f64,
    n_multipoles: u32,
) -> Result<SectionCoefficients> {
    check_inputs(env, shape, omega_rad_s)?;
    let n = checked_multipoles(n_multipoles)?;
    if shape.is_dry() {
        return Ok(dry(omega_rad_s, shape.beam_m, env));
    }
    let lewis = LewisForm::fit(shape)?;
    let xi = omega_rad_s * omega_rad_s * lewis.beam / (2.0 * env.gravity_m_s2);
    let n = if n == 0 { default_multipoles(xi) } else { n };
    if range_parameter(xi, lewis.beam, lewis.draft) > XI_MAX {
        let r = solve_once(&lewis, n, None)?;
        return checked_resolved(
            finish(&lewis, env, omega_rad_s, &r, FLAG_ASYMPTOTE, n),
            omega_rad_s,
        );
    }
    let k = env.deep_water_wave_number(omega_rad_s);
    let r = solve_once(&lewis, n, Some(k))?;
    checked_resolved(finish(&lewis, env, omega_rad_s, &r, 0, n), omega_rad_s)
}

/// Energy residual beyond which the multipoles have not solved the section at all (a thin
/// section far outside the Lewis forms' range: B 0.40 m, T 6.25 m at 0.5 rad/s gives a
/// negative sway added mass and a residual of 1.3): refused, not flagged.
pub const UNRESOLVED_RESIDUAL: f64 = 0.1;

/// [`checked`], and refuse an unresolved result: the one-shot call of a single section.
/// (The wave stage still takes such a station flagged `FLAG_POOR_CONVERGENCE`: the thin end
/// stations of a ship form reach it, and the close-fit sections replace them there.)
fn checked_resolved(c: SectionCoefficients, omega: f64) -> Result<SectionCoefficients> {
    if c.energy_residual > UNRESOLVED_RESIDUAL {
        return Err(Error::SectionUnresolved {
            residual: c.energy_residual,
        });
    }
    checked(c, omega)
}

/// Refuse a non-finite result (extreme but finite inputs) instead of passing it on.
fn checked(c: SectionCoefficients, omega: f64) -> Result<SectionCoefficients> {
    crate::error::all_finite(
        [
            c.a22,
            c.b22,
            c.a24,
            c.b24,
            c.a44,
            c.b44,
            c.a33,
            c.b33,
            c.energy_residual,
        ],
        Field::Frequency,
        omega,
    )?;
    Ok(c)
}

fn checked_multipoles(n: u32) -> Result<usize> {
    if n as usize > MAX_MULTIPOLES {
        Err(Error::invalid(Field::MultipoleCount, f64::from(n)))
    } else {
        Ok(n as usize)
    }
}

impl SectionSolver {
    /// Prepare for `shape` with `n_multipoles` (0: the default for ξ up to `xi_max`, the
    /// largest ξ the caller will ask for). A dry section prepares nothing and yields zeros.
    pub fn prepare_shape(
        &mut self,
        shape: &SectionShape,
        n_multipoles: u32,
        xi_max: f64,
    ) -> Result<()> {
        shape.validate()?;
        let n = checked_multipoles(n_multipoles)?;
        if shape.is_dry() {
            self.prepare_dry(shape);
            return Ok(());
        }
        let lewis = LewisForm::fit(shape)?;
        let n = if n == 0 {
            default_multipoles(xi_max.min(XI_MAX))
        } else {
            n
        };
        self.prepare(&lewis, n);
        Ok(())
    }

    /// Coefficients at `omega_rad_s` for the prepared section (see [`section_coefficients`]);
    /// optionally the radiation potentials at the nodes (left unfilled when dry or asymptotic,
    /// `len` = 0).
    pub fn coefficients(
        &mut self,
        env: &Environment,
        omega_rad_s: f64,
        potentials: Option<&mut Potentials>,
    ) -> Result<SectionCoefficients> {
        let lewis = *self.lewis();
        check_inputs(
            env,
            &SectionShape {
                beam_m: lewis.beam,
                draft_m: lewis.draft,
                area_m2: 0.0,
            },
            omega_rad_s,
        )?;
        if self.is_dry() {
            if let Some(p) = potentials {
                p.len = 0;
            }
            return Ok(dry(omega_rad_s, lewis.beam, env));
        }
        let xi = omega_rad_s * omega_rad_s * lewis.beam / (2.0 * env.gravity_m_s2);
        if range_parameter(xi, lewis.beam, lewis.draft) > XI_MAX {
            if let Some(p) = potentials {
                p.len = 0;
            }
            let r = self.infinite_frequency();
            return Ok(finish(
                &lewis,
                env,
                omega_rad_s,
                &r,
                FLAG_ASYMPTOTE,
                self.multipoles(),
            ));
        }
        let k = env.deep_water_wave_number(omega_rad_s);
        let r = self.solve(k, potentials)?;
        checked(
            finish(&lewis, env, omega_rad_s, &r, 0, self.multipoles()),
            omega_rad_s,
        )
    }
}

/// Roll coefficients about another point on the centre line, `z_point` metres above the
/// waterline (ship axes, z up): hydrodynamics.md §2.4 with y_G = −z_point in the 2-D frame and
/// a24(ship) = −a24(2-D), so in ship signs `a24(P) = a24(O) + z a22`,
/// `a44(P) = a44(O) + 2 z a24(O) + z² a22` (same for b): a roll φ about P is a roll φ about O
/// plus a sway z·φ of O (O lies z below P).
pub fn transfer_roll(c: &SectionCoefficients, z_point: f64) -> Result<SectionCoefficients> {
    let given = [
        c.a22,
        c.b22,
        c.a24,
        c.b24,
        c.a44,
        c.b44,
        c.a33,
        c.b33,
        c.sigma_used,
        c.energy_residual,
        c.residual_heave,
        c.residual_sway,
        c.residual_roll,
        c.reciprocity_residual,
        c.wave_ratio_heave,
        c.wave_ratio_sway,
        c.wave_ratio_roll,
        c.xi,
    ];
    for (i, v) in given.into_iter().enumerate() {
        if !v.is_finite() {
            return Err(Error::Invalid {
                field: Field::SectionCoefficient,
                index: i as u32,
                value: v,
            });
        }
    }
    if !z_point.is_finite() {
        return Err(Error::invalid(Field::TransferPoint, z_point));
    }
    let z = z_point;
    let mut out = *c;
    out.a24 = c.a24 + z * c.a22;
    out.b24 = c.b24 + z * c.b22;
    out.a44 = c.a44 + 2.0 * z * c.a24 + z * z * c.a22;
    out.b44 = c.b44 + 2.0 * z * c.b24 + z * z * c.b22;
    // A point so far away that the moments overflow is refused, not passed on as inf.
    crate::error::all_finite(
        [out.a24, out.b24, out.a44, out.b44],
        Field::TransferPoint,
        z,
    )?;
    Ok(out)
}

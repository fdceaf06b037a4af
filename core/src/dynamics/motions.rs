//! The motion solve: the 6×6 complex equation of motion with the soil, for every heading of
//! a frequency, and the responses (hydrodynamics.md §4).

use super::*;

/// Motions and contact forces at one frequency and heading, per unit wave amplitude.
/// `repr(C)`: the C ABI passes arrays of it in place.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// Complex motion amplitudes at R (m/m, rad/m), modes 1–6.
    pub motion: Vec6,
    /// Dynamic force and moment of each contact on the ship, about the centre of its base,
    /// ship axes (N/m, N·m/m): `−Kd x_patch`.
    pub contact_force: [Vec6; MAX_CONTACTS],
    /// Number of contacts filled.
    pub n_contacts: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// Reciprocal condition number of the 6×6 system (1-norm).
    pub rcond: f64,
}

impl Response {
    /// The motion of the point at hull coordinates (x, y, z above baseline) of `cond`.
    pub fn motion_at(&self, cond: &Condition, x_m: f64, y_m: f64, z_m: f64) -> Vec6 {
        point_motion(&self.motion, relative_to_r(cond, x_m, y_m, z_m))
    }
}

/// Soil impedance of each contact about R at `omega_rad_s`, and each about its own base.
fn soil_impedances(cond: &Condition, omega_rad_s: f64) -> Result<(Mat6, [Mat6; MAX_CONTACTS])> {
    let mut total = MAT6_ZERO;
    let mut each = [MAT6_ZERO; MAX_CONTACTS];
    for (c, e) in cond.contacts.iter().zip(each.iter_mut()) {
        let mut patch = c.patch;
        patch.position = relative_to_r(cond, patch.position.x, patch.position.y, patch.position.z);
        let imp = impedance(&c.soil, &patch, omega_rad_s)?;
        *e = imp.at_base;
        let about_r = impedance_about(&imp.at_base, patch.position);
        for (t, k) in total.iter_mut().flatten().zip(about_r.iter().flatten()) {
            *t += *k;
        }
    }
    Ok((total, each))
}

/// Motion RAOs at R and the contact forces at `omega_rad_s` and `heading_rad` (hydrodynamics.md §4:
/// `[−ω²(M + A) + iωB + C + Kd] x = F`, solved by the 6×6 complex LU).
pub fn solve_motions(
    cond: &Condition,
    omega_rad_s: f64,
    heading_rad: f64,
    ws: &mut Workspace,
) -> Result<Response> {
    let h = hydrodynamics(cond, omega_rad_s, heading_rad, ws)?;
    solve_with(cond, omega_rad_s, &h)
}

/// The motion solve at `omega_rad_s` with hydrodynamics already computed for it (by
/// [`hydrodynamics`] or [`hydrodynamics_sweep`]): the soils, embedments and static reactions
/// of `cond` may differ from those the hydrodynamics were computed with, as long as the hull,
/// drafts, reference point and frequency are the same (reuse across soils).
pub fn solve_with(cond: &Condition, omega_rad_s: f64, h: &Hydrodynamics) -> Result<Response> {
    MotionSystem::new(cond, omega_rad_s, h)?.response(cond, &h.exciting)
}

/// [`solve_with`] for the headings of one frequency: `hydro` holds their hydrodynamics, which
/// share the added mass and damping (they do not depend on the heading, hydrodynamics.md §4), so the
/// 6×6 system, the soil impedances and the LU factors are made once and solved for each
/// heading's exciting force; the results are those of [`solve_with`] per heading, bit for
/// bit. Hydrodynamics whose matrices differ from the first's are solved on their own.
/// `out` must be as long as `hydro`.
pub fn solve_headings(
    cond: &Condition,
    omega_rad_s: f64,
    hydro: &[Hydrodynamics],
    out: &mut [Response],
) -> Result<()> {
    if out.len() != hydro.len() {
        return Err(Error::invalid(Field::Count, out.len() as f64));
    }
    let Some(first) = hydro.first() else {
        return Ok(());
    };
    let system = MotionSystem::new(cond, omega_rad_s, first)?;
    for (h, o) in hydro.iter().zip(out.iter_mut()) {
        *o = if h.added_mass == first.added_mass && h.damping == first.damping {
            system.response(cond, &h.exciting)?
        } else {
            solve_with(cond, omega_rad_s, h)?
        };
    }
    Ok(())
}

/// The factored motion system of one frequency: `[−ω²(M + A) + iω(B + B_e + B_v) + C + C_e +
/// Kd]` (hydrodynamics.md §4, §4.1) with its LU factors, and each contact's impedance for the
/// contact forces.
struct MotionSystem {
    lu: Lu6,
    rcond: f64,
    each: [Mat6; MAX_CONTACTS],
}

impl MotionSystem {
    fn new(cond: &Condition, omega_rad_s: f64, h: &Hydrodynamics) -> Result<MotionSystem> {
        let c = restoring(cond)?; // validates `cond`
        positive(Field::Frequency, omega_rad_s)?;
        let m = mass_matrix(cond);
        let (kd, each) = soil_impedances(cond, omega_rad_s)?;
        let w2 = omega_rad_s * omega_rad_s;
        let mut z = MAT6_ZERO;
        for i in 0..6 {
            for j in 0..6 {
                z[i][j] = C64::new(
                    -w2 * (m[i][j] + h.added_mass[i][j]) + c[i][j],
                    omega_rad_s * h.damping[i][j],
                ) + kd[i][j];
            }
        }
        // The terms from outside the model (none: the system is untouched, bit for bit).
        let extra = &cond.extra;
        if !extra.is_none() {
            for i in 0..6 {
                for j in 0..6 {
                    z[i][j] += C64::new(extra.stiffness[i][j], omega_rad_s * extra.damping[i][j]);
                }
            }
        }
        if cond.roll_damping_fraction > 0.0 {
            z[3][3] += C64::new(0.0, omega_rad_s * roll_damping(cond, &m, &c, h, &kd)?);
        }
        let lu = Lu6::factor(&z)?;
        let rcond = lu.rcond();
        Ok(MotionSystem { lu, rcond, each })
    }

    /// Motions and contact forces for the exciting force `f`.
    fn response(&self, cond: &Condition, f: &Vec6) -> Result<Response> {
        let x = self.lu.solve(f);
        check_solution(&x)?;
        let mut out = Response {
            motion: x,
            contact_force: [VEC6_ZERO; MAX_CONTACTS],
            n_contacts: cond.contacts.len() as u32,
            reserved: 0,
            rcond: self.rcond,
        };
        for ((cf, k), c) in out
            .contact_force
            .iter_mut()
            .zip(self.each.iter())
            .zip(cond.contacts)
        {
            let p = c.patch.position;
            let xp = point_motion(&x, relative_to_r(cond, p.x, p.y, p.z));
            let kx = mat6_mul_vec(k, &xp);
            for (o, v) in cf.iter_mut().zip(kx.iter()) {
                *o = -*v;
            }
        }
        Ok(out)
    }
}

/// The viscous roll damping `B_v = 2ζ √((M44 + A44) K44)` about R (hydrodynamics.md §4.1):
/// ζ the condition's fraction of critical, K44 = C44 + C_e44 + Re Kd44 the roll stiffness at
/// this frequency; 0 when ζ = 0. A ship with no roll inertia or stiffness has no critical
/// damping to take a fraction of: refused.
fn roll_damping(
    cond: &Condition,
    m: &[[f64; 6]; 6],
    c: &[[f64; 6]; 6],
    h: &Hydrodynamics,
    kd: &Mat6,
) -> Result<f64> {
    let zeta = cond.roll_damping_fraction;
    if zeta == 0.0 {
        return Ok(0.0);
    }
    let stiffness = c[3][3] + cond.extra.stiffness[3][3] + kd[3][3].re;
    let inertia = m[3][3] + h.added_mass[3][3];
    if !(stiffness > 0.0 && inertia > 0.0) {
        return Err(Error::invalid(Field::RollDamping, stiffness));
    }
    Ok(2.0 * zeta * libm::sqrt(inertia * stiffness))
}

/// The impedance of the terms that act at R at `omega_rad_s` (hydrodynamics.md §4.1),
/// `C_e + iω(B_e + B_v)`, with the hydrodynamics `h` of that frequency (B_v depends on A44);
/// `None` for a condition without such terms ([`Condition::has_terms_at_r`]).
pub fn extra_impedance(
    cond: &Condition,
    omega_rad_s: f64,
    h: &Hydrodynamics,
) -> Result<Option<Mat6>> {
    if !cond.has_terms_at_r() {
        return Ok(None);
    }
    let b_v = if cond.roll_damping_fraction == 0.0 {
        0.0
    } else {
        let (kd, _) = soil_impedances(cond, omega_rad_s)?;
        roll_damping(cond, &mass_matrix(cond), &restoring(cond)?, h, &kd)?
    };
    let mut z = MAT6_ZERO;
    for (j, row) in z.iter_mut().enumerate() {
        for (k, zjk) in row.iter_mut().enumerate() {
            let b = cond.extra.damping[j][k] + if (j, k) == (3, 3) { b_v } else { 0.0 };
            *zjk = C64::new(cond.extra.stiffness[j][k], omega_rad_s * b);
        }
    }
    Ok(Some(z))
}

/// The load on the ship at R of the terms that act there for the motion `x`, given their
/// impedance `z` ([`extra_impedance`]): `−z x`. The sectional loads add it to the part of the
/// ship that holds R.
pub fn load_at_r(z: &Mat6, x: &Vec6) -> Vec6 {
    let mut f = VEC6_ZERO;
    for (fj, row) in f.iter_mut().zip(z.iter()) {
        for (zjk, xk) in row.iter().zip(x.iter()) {
            *fj -= *zjk * *xk;
        }
    }
    f
}

/// [`load_at_r`] at `omega_rad_s` with the hydrodynamics `h` the motion `x` was solved with;
/// zero for a condition without terms at R.
pub fn extra_load(cond: &Condition, omega_rad_s: f64, h: &Hydrodynamics, x: &Vec6) -> Result<Vec6> {
    Ok(extra_impedance(cond, omega_rad_s, h)?.map_or(VEC6_ZERO, |z| load_at_r(&z, x)))
}

//! Sectional loads in waves (spec hydro.md §8): vertical and horizontal shear and bending
//! moment and torsion at every station, per unit wave amplitude, with the closure residual at
//! the forward end.
//!
//! The ship is cut at each station; the load at the cut is the first-order resultant of every
//! external and d'Alembert load on the part aft of it, taken about the point of the cut on a
//! horizontal axis at `axis_z_m` above the baseline:
//!
//! - per station (trapezoidal weights, the rule of the global integrals, so closure is exact):
//!   wave excitation (FK + diffraction, surge FK at the section's centroid height), radiation
//!   `−(−ω²a + iωb)` on the section's own motion, the waterplane restoring `−ρg b w` and
//!   `−ρg b³/12 ξ4`, and the surge added mass, damping and diffraction distributed along the
//!   hull in proportion to the sectional area at the height z̄ where the global matrices put
//!   them (A15 = A11 z̄);
//! - the mass of the loading (constant per interval, two Gauss points per interval: exact
//!   for the linear motion): inertia `ω² m u` of its points at KG, and the roll inertia
//!   `ω² m k_roll² ξ4`;
//! - each contact's dynamic force and moment (`Response::contact_force`) spread uniformly
//!   over its length, as the static reaction is (hydro.md §8);
//! - the lever changes of the static vertical forces (buoyancy at the centroid, weight at KG,
//!   static reactions at the contact base) under the rotation, relative to the cut: the
//!   terms that make C44, C55 and C46 (hydro.md §4) and that give, e.g., torsion = yaw ×
//!   still-water moment.
//!
//! Signs: vertical shear = upward force on the aft part, vertical moment hogging positive
//! (`∫ (x − x0) q dx`, the still-water convention of `statics::loads`, so totals add),
//! horizontal shear = port-ward force on the aft part, horizontal moment = the z-moment and
//! torsion the x-moment of the aft part's loads about the cut.
//!
//! Closure: at the forward end the whole ship is aft of the cut, and the sum is the residual
//! of the equations of motion. It is exact to round-off when the rigid body used for the
//! motions is the loading's ([`crate::dynamics::RigidBody::from_loading`], with pitch and yaw
//! radii from [`crate::loading::Loading::longitudinal_gyradius`]); otherwise it measures the
//! inconsistency between the two and is reported, not hidden.

use crate::conventions::Vec3;
use crate::dynamics::{
    max_beam, reference_z, relative_to_r, station, station_coefficients, station_excitation,
    trapezoid_weight, validate, Condition, Hydrodynamics, Response, Workspace,
};
use crate::error::{all_finite, finite, Error, Field, Result};
use crate::hull::MAX_STATIONS;
use crate::kinematics::point_motion;
use crate::linalg::{Vec6, C64};
use crate::loading::Loading;
use crate::surge::{soding_added_mass, PressureRule};

/// Sectional loads at every station for one frequency and heading, per unit wave amplitude
/// (N/m and N·m/m), complex amplitudes (e^{iωt}). `repr(C)`: the C ABI passes arrays of
/// it in place.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionalLoads {
    /// Stations filled.
    pub n: u32,
    /// Vertical shear force (upward on the aft part).
    pub vertical_shear: [C64; MAX_STATIONS],
    /// Vertical bending moment (hogging positive).
    pub vertical_moment: [C64; MAX_STATIONS],
    /// Horizontal shear force (to port on the aft part).
    pub horizontal_shear: [C64; MAX_STATIONS],
    /// Horizontal bending moment (z-moment of the aft part about the cut).
    pub horizontal_moment: [C64; MAX_STATIONS],
    /// Torsion (x-moment of the aft part about the cut).
    pub torsion: [C64; MAX_STATIONS],
    /// Closure residual at the forward end, relative: |V_end| / (ρ g A_wp) for the shears and
    /// |M_end| / (ρ g A_wp L) for the moments, in the order vertical shear, vertical moment,
    /// horizontal shear, horizontal moment, torsion.
    pub closure: [f64; 5],
}

impl SectionalLoads {
    /// All zero.
    pub const ZERO: SectionalLoads = SectionalLoads {
        n: 0,
        vertical_shear: [C64::new(0.0, 0.0); MAX_STATIONS],
        vertical_moment: [C64::new(0.0, 0.0); MAX_STATIONS],
        horizontal_shear: [C64::new(0.0, 0.0); MAX_STATIONS],
        horizontal_moment: [C64::new(0.0, 0.0); MAX_STATIONS],
        torsion: [C64::new(0.0, 0.0); MAX_STATIONS],
        closure: [0.0; 5],
    };

    /// The largest closure residual.
    pub fn worst_closure(&self) -> f64 {
        self.closure.iter().copied().fold(0.0, f64::max)
    }
}

type V3 = [C64; 3];
const V3_ZERO: V3 = [C64::new(0.0, 0.0); 3];

fn cross_rc(r: Vec3, f: &V3) -> V3 {
    [
        f[2] * r.y - f[1] * r.z,
        f[0] * r.z - f[2] * r.x,
        f[1] * r.x - f[0] * r.y,
    ]
}

/// Running resultant of the loads added so far: force, moment about R, and the static
/// vertical force whose lever changes were included.
#[derive(Debug, Clone, Copy)]
struct Resultant {
    force: V3,
    moment: V3,
    static_fz: f64,
}

impl Resultant {
    const ZERO: Resultant = Resultant {
        force: V3_ZERO,
        moment: V3_ZERO,
        static_fz: 0.0,
    };

    /// Add the load `f` (force, moment about r) acting at `r` (relative to R), and a static
    /// vertical force `fs` at `r` whose lever changes under the rotation `theta`:
    /// `ΔM = (θ × r) × (0, 0, fs)`.
    fn add(&mut self, r: Vec3, f: &Vec6, fs: f64, theta: &V3) {
        let force = [f[0], f[1], f[2]];
        let arm = cross_rc(r, &force); // r × F
        for k in 0..3 {
            self.force[k] += force[k];
            self.moment[k] += f[k + 3] + arm[k];
        }
        let d = rotate(theta, r);
        self.moment[0] += d[1] * fs;
        self.moment[1] -= d[0] * fs;
        self.static_fz += fs;
    }

    /// The internal loads at the cut point `c` (relative to R): (V_z, M_vert, V_y, M_horiz,
    /// torsion).
    fn at_cut(&self, c: Vec3, theta: &V3) -> [C64; 5] {
        let arm = cross_rc(c, &self.force);
        let d = rotate(theta, c);
        let mx = self.moment[0] - arm[0] - d[1] * self.static_fz;
        let my = self.moment[1] - arm[1] + d[0] * self.static_fz;
        let mz = self.moment[2] - arm[2];
        [self.force[2], -my, self.force[1], mz, mx]
    }
}

/// θ × r for a small rotation θ (complex) and a real point r.
fn rotate(theta: &V3, r: Vec3) -> V3 {
    [
        theta[1] * r.z - theta[2] * r.y,
        theta[2] * r.x - theta[0] * r.z,
        theta[0] * r.y - theta[1] * r.x,
    ]
}

fn rotation(x: &Vec6) -> V3 {
    [x[3], x[4], x[5]]
}

/// [`sectional_loads_sweep`] for one frequency and heading.
#[allow(clippy::too_many_arguments)]
pub fn sectional_loads(
    cond: &Condition,
    loading: &Loading,
    omega_rad_s: f64,
    heading_rad: f64,
    hydro: &Hydrodynamics,
    response: &Response,
    axis_z_m: f64,
    ws: &mut Workspace,
) -> Result<SectionalLoads> {
    let mut out = [SectionalLoads::ZERO];
    sectional_loads_sweep(
        cond,
        loading,
        &[omega_rad_s],
        &[heading_rad],
        core::slice::from_ref(hydro),
        core::slice::from_ref(response),
        axis_z_m,
        ws,
        &mut out,
    )?;
    let [l] = out;
    Ok(l)
}

/// Sectional loads for every frequency and heading of a sweep, into
/// `out[i_omega * headings.len() + i_heading]`, from the hydrodynamics and responses of the
/// same grid (`hydro`, `responses` in the same order, e.g. from
/// [`crate::dynamics::hydrodynamics_sweep`] and [`crate::dynamics::solve_with`]). Each
/// section is prepared once. `axis_z_m`: height above the baseline of the axis the moments
/// are taken about (e.g. the waterline, or the neutral axis).
#[allow(clippy::too_many_arguments)]
pub fn sectional_loads_sweep(
    cond: &Condition,
    loading: &Loading,
    omegas: &[f64],
    headings: &[f64],
    hydro: &[Hydrodynamics],
    responses: &[Response],
    axis_z_m: f64,
    ws: &mut Workspace,
    out: &mut [SectionalLoads],
) -> Result<()> {
    validate(cond)?;
    loading.validate(cond.hull)?;
    finite(Field::ReferencePoint, axis_z_m)?;
    let nh = headings.len();
    let n_cases = omegas.len().checked_mul(nh);
    for len in [out.len(), hydro.len(), responses.len()] {
        if n_cases != Some(len) {
            return Err(Error::invalid(Field::Count, len as f64));
        }
    }
    for (i, &w) in omegas.iter().enumerate() {
        crate::error::positive(Field::Frequency, w).map_err(|e| e.at_index(i))?;
    }
    for (i, &mu) in headings.iter().enumerate() {
        finite(Field::Heading, mu).map_err(|e| e.at_index(i))?;
    }
    let env = &cond.env;
    let hull = cond.hull;
    let xs = hull.stations();
    let n = xs.len();
    let rho = env.water_density_kg_m3;
    let g = env.gravity_m_s2;
    let rho_g = rho * g;
    let z_r = reference_z(cond);
    let axis = axis_z_m - z_r;

    // Whole-hull quantities: volume, its centroid height z̄, waterplane area (the closure
    // scale), Söding's A11 (the surge added mass the assembly used).
    let (mut volume, mut volume_z, mut waterplane) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (_, _, cut) = station(cond, i);
        let w = trapezoid_weight(hull, i);
        volume += w * cut.area;
        volume_z += w * cut.area * (cut.z_centroid - z_r);
        waterplane += w * cut.beam;
    }
    let z_bar = if volume > 0.0 { volume_z / volume } else { 0.0 };
    let a11 = soding_added_mass(rho, volume, hull.lpp())?;
    let a11_over_mass = if volume > 0.0 {
        a11 / (rho * volume)
    } else {
        0.0
    };

    for o in out.iter_mut() {
        *o = SectionalLoads::ZERO;
        o.n = n as u32;
    }
    // The resultants live in a fixed array per chunk of cases to stay allocation-free.
    const CHUNK: usize = 64;
    let xi_max = {
        let omega_max = omegas.iter().copied().fold(0.0, f64::max);
        omega_max * omega_max * max_beam(cond) / (2.0 * g)
    };
    let rule = PressureRule::new();
    let n_total = out.len();
    let mut start = 0;
    while start < n_total {
        let end = usize::min(start + CHUNK, n_total);
        let mut res = [Resultant::ZERO; CHUNK];
        for i in 0..n {
            let (x, zw, cut) = station(cond, i);
            let x_hull = xs.get(i).copied().unwrap_or(0.0);
            let (w_left, w_right) = half_weights(xs, i);
            let has_section = cut.area > 0.0 && cut.beam > 0.0;
            if has_section {
                ws.solver
                    .prepare_shape(&cut.shape(), cond.multipoles, xi_max)
                    .map_err(|e| e.at_index(i))?;
            }
            let z_c = cut.z_centroid - z_r;
            let mut last_omega = None;
            let mut coeffs = crate::section::SectionCoefficients::default();
            for (case, r) in (start..end).zip(res.iter_mut()) {
                let (io, ih) = (case / nh.max(1), case % nh.max(1));
                let (Some(&omega), Some(&mu), Some(h), Some(resp)) = (
                    omegas.get(io),
                    headings.get(ih),
                    hydro.get(case),
                    responses.get(case),
                ) else {
                    continue;
                };
                let theta = rotation(&resp.motion);
                let mut per_length = [VEC_ZERO; 3];
                if has_section {
                    if last_omega != Some(io) {
                        coeffs =
                            station_coefficients(ws, env, omega, zw).map_err(|e| e.at_index(i))?;
                        last_omega = Some(io);
                    }
                    let s = station_excitation(ws, env, &rule, omega, mu, x, zw);
                    per_length = station_loads(
                        &StationInput {
                            coeffs: &coeffs,
                            force: s,
                            omega,
                            rho_g,
                            beam: cut.beam,
                            area_share: if volume > 0.0 { cut.area / volume } else { 0.0 },
                            z_bar,
                            a11,
                            a11_over_mass,
                        },
                        h,
                        &resp.motion,
                        x,
                    );
                }
                let points = [
                    Vec3 { x, y: 0.0, z: 0.0 },
                    Vec3 { x, y: 0.0, z: z_c },
                    Vec3 {
                        x,
                        y: 0.0,
                        z: z_bar,
                    },
                ];
                let fs = rho_g * cut.area;
                // Left half of this station (interval i − 1), then the mass of interval
                // i − 1, then the cut at this station, then the right half.
                for (p, f) in points.iter().zip(per_length.iter()) {
                    r.add(*p, &scale(f, w_left), 0.0, &theta);
                }
                r.add(points[1], &VEC_ZERO, fs * w_left, &theta);
                if i > 0 {
                    add_interval_mass(r, cond, loading, i - 1, omega, &resp.motion, &theta);
                }
                let c = Vec3 {
                    x: x_hull - cond.reference_x_m,
                    y: 0.0,
                    z: axis,
                };
                let mut at = *r;
                add_contacts(&mut at, cond, resp, x_hull, &theta);
                let l = at.at_cut(c, &theta);
                if let Some(o) = out.get_mut(case) {
                    for (a, v) in [
                        &mut o.vertical_shear,
                        &mut o.vertical_moment,
                        &mut o.horizontal_shear,
                        &mut o.horizontal_moment,
                        &mut o.torsion,
                    ]
                    .into_iter()
                    .zip(l)
                    {
                        if let Some(a) = a.get_mut(i) {
                            *a = v;
                        }
                    }
                }
                for (p, f) in points.iter().zip(per_length.iter()) {
                    r.add(*p, &scale(f, w_right), 0.0, &theta);
                }
                r.add(points[1], &VEC_ZERO, fs * w_right, &theta);
            }
        }
        start = end;
    }
    let force_scale = rho_g * waterplane;
    let moment_scale = force_scale * hull.lpp();
    for o in out.iter_mut() {
        let last = n.saturating_sub(1).min(MAX_STATIONS - 1);
        let ends = [
            (o.vertical_shear[last], force_scale),
            (o.vertical_moment[last], moment_scale),
            (o.horizontal_shear[last], force_scale),
            (o.horizontal_moment[last], moment_scale),
            (o.torsion[last], moment_scale),
        ];
        for (c, (v, s)) in o.closure.iter_mut().zip(ends) {
            *c = if s > 0.0 { v.norm() / s } else { v.norm() };
        }
        all_finite(
            [
                &o.vertical_shear,
                &o.vertical_moment,
                &o.horizontal_shear,
                &o.horizontal_moment,
                &o.torsion,
            ]
            .into_iter()
            .flat_map(|a| a.iter().take(n))
            .flat_map(|z| [z.re, z.im]),
            Field::Frequency,
            omegas.first().copied().unwrap_or(0.0),
        )?;
    }
    Ok(())
}

const VEC_ZERO: Vec6 = [C64::new(0.0, 0.0); 6];

fn scale(f: &Vec6, w: f64) -> Vec6 {
    f.map(|z| z * w)
}

/// The halves of station i's trapezoidal weight in the intervals aft and forward of it.
fn half_weights(xs: &[f64], i: usize) -> (f64, f64) {
    let at = |j: usize| xs.get(j).copied();
    let half = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) => 0.5 * (b - a),
        _ => 0.0,
    };
    (
        half(i.checked_sub(1).and_then(at), at(i)),
        half(at(i), at(i + 1)),
    )
}

/// What [`station_loads`] needs of one station.
struct StationInput<'a> {
    coeffs: &'a crate::section::SectionCoefficients,
    force: crate::dynamics::StationForce,
    omega: f64,
    rho_g: f64,
    beam: f64,
    /// A(x)/∇: this station's share of the surge terms.
    area_share: f64,
    z_bar: f64,
    a11: f64,
    a11_over_mass: f64,
}

/// Loads per unit length of one station, as three loads: at the station point level with R
/// (sway, heave, roll), at its centroid (surge FK) and at z̄ (surge radiation and
/// diffraction). hydro.md §8 `q(x)`, extended to all modes as the assembly of §4 has them.
fn station_loads(s: &StationInput, h: &Hydrodynamics, motion: &Vec6, x: f64) -> [Vec6; 3] {
    let c = s.coeffs;
    let w = s.omega;
    let imp = |a: f64, b: f64| C64::new(-w * w * a, w * b); // −ω²a + iωb
    let local = point_motion(motion, Vec3 { x, y: 0.0, z: 0.0 });
    let (v, hv, r) = (local[1], local[2], local[3]);
    let mut at_station = VEC_ZERO;
    at_station[1] = s.force.sway - imp(c.a22, c.b22) * v - imp(c.a24, c.b24) * r;
    at_station[2] = s.force.heave - imp(c.a33, c.b33) * hv - hv * (s.rho_g * s.beam);
    at_station[3] = s.force.roll
        - imp(c.a24, c.b24) * v
        - imp(c.a44, c.b44) * r
        - r * (s.rho_g * s.beam * s.beam * s.beam / 12.0);
    let mut at_centroid = VEC_ZERO;
    at_centroid[0] = s.force.surge;
    // Surge radiation and diffraction (hydro.md §3 fallback, §5.3), spread by area at z̄:
    // the diffraction is F1 − F1_FK = F1 · a/(1 + a), a = A11/(ρ∇).
    let u = motion[0] + motion[4] * s.z_bar;
    let diffraction = h.exciting[0] * (s.a11_over_mass / (1.0 + s.a11_over_mass));
    let radiation = imp(s.a11, h.damping[0][0]) * u;
    let mut at_zbar = VEC_ZERO;
    at_zbar[0] = (diffraction - radiation) * s.area_share;
    [at_station, at_centroid, at_zbar]
}

/// Inertia and weight of the loading's interval `j` (two Gauss points, exact for a constant
/// mass and a linear motion; hydro.md §8 `−m(x)(−ω²) w(x)`).
fn add_interval_mass(
    r: &mut Resultant,
    cond: &Condition,
    loading: &Loading,
    j: usize,
    omega: f64,
    motion: &Vec6,
    theta: &V3,
) {
    let xs = cond.hull.stations();
    let (Some(&x0), Some(&x1), Some(&m)) =
        (xs.get(j), xs.get(j + 1), loading.mass_per_length.get(j))
    else {
        return;
    };
    let h = x1 - x0;
    let mid = 0.5 * (x0 + x1);
    let off = 0.5 * h / libm::sqrt(3.0);
    let w2 = omega * omega;
    let k_roll = loading.gyradius[0];
    for xg in [mid - off, mid + off] {
        let p = relative_to_r(cond, xg, 0.0, loading.kg);
        let mass = m * 0.5 * h;
        let u = point_motion(motion, p);
        let mut f = VEC_ZERO;
        for k in 0..3 {
            f[k] = u[k] * (w2 * mass);
        }
        f[3] = motion[3] * (w2 * mass * k_roll * k_roll);
        r.add(p, &f, -cond.env.gravity_m_s2 * mass, theta);
    }
}

/// The part of each contact aft of the cut at `x_cut` (hull x): its dynamic force and moment
/// and its static reaction, spread uniformly over the contact length.
fn add_contacts(r: &mut Resultant, cond: &Condition, resp: &Response, x_cut: f64, theta: &V3) {
    for (c, f) in cond.contacts.iter().zip(resp.contact_force.iter()) {
        let len = c.patch.length_m;
        let lo = c.patch.position.x - 0.5 * len;
        let share = if len > 0.0 {
            ((x_cut - lo) / len).clamp(0.0, 1.0)
        } else if x_cut >= c.patch.position.x {
            1.0
        } else {
            0.0
        };
        if share <= 0.0 {
            continue;
        }
        let p = relative_to_r(
            cond,
            lo + 0.5 * share * len,
            c.patch.position.y,
            c.patch.position.z,
        );
        r.add(p, &scale(f, share), c.static_reaction_n * share, theta);
    }
}

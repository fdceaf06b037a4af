//! Sectional loads in waves (hydrodynamics.md §8): vertical and horizontal shear and bending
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
//!   over its length, as the static reaction is (hydrodynamics.md §8);
//! - the load of the terms that act at R ([`crate::dynamics::extra_load`]: the condition's
//!   extra damping and stiffness and the viscous roll damping), on the part that holds R;
//! - the lever changes of the static vertical forces (buoyancy at the centroid, weight at KG,
//!   static reactions at the contact base) under the rotation, relative to the cut: the
//!   terms that make C44, C55 and C46 (hydrodynamics.md §4) and that give, e.g., torsion = yaw ×
//!   still-water moment.
//!
//! Signs: vertical shear = upward force on the aft part, vertical moment hogging positive
//! (`∫ (x − x0) q dx`, the still-water convention of `statics::loads`, so totals add),
//! horizontal shear = port-ward force on the aft part, horizontal moment = the z-moment and
//! torsion the x-moment of the aft part's loads about the cut.
//!
//! Axes: the loads are given in ship axes, which turn with the ship (the still-water load,
//! turned by the rotation, is taken out: `Resultant::at_cut`); the closure is taken in
//! earth axes, where the equations of motion are written.
//!
//! Closure: at the forward end the whole ship is aft of the cut, and the sum is the residual
//! of the equations of motion. It is exact to round-off when the rigid body used for the
//! motions is the loading's ([`crate::dynamics::RigidBody::from_loading`], with pitch and yaw
//! radii from [`crate::loading::Loading::longitudinal_gyradius`]); otherwise it measures the
//! inconsistency between the two and is reported, not hidden.

use crate::conventions::Vec3;
use crate::dynamics::{
    extra_impedance, hull_integrals, load_at_r, reference_z, relative_to_r, station, validate,
    xi_max, Condition, Hydrodynamics, Response, StripRecord, SweepRecord, Workspace,
};
use crate::error::{all_finite, finite, Error, Field, Result};
use crate::hull::MAX_STATIONS;
use crate::kinematics::point_motion;
use crate::linalg::{Vec6, C64};
use crate::loading::Loading;
use crate::section::transfer_roll;
use crate::strips::{StationForce, Strip};
use crate::surge::PressureRule;

/// Sectional loads at every station for one frequency and heading, per unit wave amplitude
/// (N/m and N·m/m), complex amplitudes (e^{iωt}). `repr(C)`: the C ABI passes arrays of
/// it in place.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionalLoads {
    /// Stations filled.
    pub n: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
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
    /// Closure residual at the forward end (the earth-axis loads there: the residual of the
    /// equations of motion), relative: |V_end| / (ρ g A_wp) for the shears and
    /// |M_end| / (ρ g A_wp L) for the moments, in the order vertical shear, vertical moment,
    /// horizontal shear, horizontal moment, torsion.
    pub closure: [f64; 5],
}

impl SectionalLoads {
    /// All zero.
    pub const ZERO: SectionalLoads = SectionalLoads {
        n: 0,
        reserved: 0,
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
/// vertical forces whose lever changes were included (their sum and their first moments
/// in x and y about R, for the turn into ship axes at the cut).
#[derive(Debug, Clone, Copy)]
struct Resultant {
    force: V3,
    moment: V3,
    static_fz: f64,
    static_fz_x: f64,
    static_fz_y: f64,
}

impl Resultant {
    const ZERO: Resultant = Resultant {
        force: V3_ZERO,
        moment: V3_ZERO,
        static_fz: 0.0,
        static_fz_x: 0.0,
        static_fz_y: 0.0,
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
        self.static_fz_x += fs * r.x;
        self.static_fz_y += fs * r.y;
    }

    /// The internal loads at the cut point `c` (relative to R) in ship axes and in earth
    /// axes: (V_z, M_vert, V_y, M_horiz, torsion) each.
    ///
    /// The sums give the first-order load in earth axes about the displaced cut. The ship's
    /// axes are turned by θ, so a vector's ship-axis components are `v − θ × v` to first
    /// order; only the zeroth-order (still-water) load `F0 = (0, 0, ΣFs)`,
    /// `M0 = Σ (r − c) × (0, 0, Fs)` contributes, giving `−θ × F0` and `−θ × M0`
    /// (docs/wave-loads.md, "Ship axes"): e.g. the horizontal moment gains roll × the still-water
    /// moment and the yaw × still-water-moment part of the earth-axis torsion cancels.
    fn at_cut(&self, c: Vec3, theta: &V3) -> ([C64; 5], [C64; 5]) {
        let arm = cross_rc(c, &self.force);
        let d = rotate(theta, c);
        let earth_m = [
            self.moment[0] - arm[0] - d[1] * self.static_fz,
            self.moment[1] - arm[1] + d[0] * self.static_fz,
            self.moment[2] - arm[2],
        ];
        let earth = [
            self.force[2],
            -earth_m[1],
            self.force[1],
            earth_m[2],
            earth_m[0],
        ];
        let (mut f, mut m) = (self.force, earth_m);
        let f0 = Vec3 {
            x: 0.0,
            y: 0.0,
            z: self.static_fz,
        };
        let m0 = Vec3 {
            x: self.static_fz_y - c.y * self.static_fz,
            y: -(self.static_fz_x - c.x * self.static_fz),
            z: 0.0,
        };
        let (tf, tm) = (rotate(theta, f0), rotate(theta, m0));
        for k in 0..3 {
            f[k] -= tf[k];
            m[k] -= tm[k];
        }
        ([f[2], -m[1], f[1], m[2], m[0]], earth)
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
/// are taken about (e.g. the waterline, or the neutral axis). When the sweep was recorded,
/// [`sectional_loads_recorded`] gives the same loads without solving the sections again.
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
    let ctx = Setup::new(
        cond, loading, omegas, headings, hydro, responses, axis_z_m, out,
    )?;
    let (env, nh) = (&cond.env, headings.len());
    let xi_max = xi_max(cond, omegas);
    let rule = PressureRule::new();
    // Each station's section is prepared once per chunk of cases.
    ctx.in_chunks(cond, out.len(), |st, cases, res| {
        let i = st.i;
        let mut strip = if st.has_section {
            Some(Strip::prepare(cond, ws, i, xi_max, &rule).map_err(|e| e.at_index(i))?)
        } else {
            None
        };
        let mut last_omega = None;
        let mut cache = None;
        let mut coeffs = crate::section::SectionCoefficients::default();
        for (case, r) in cases.zip(res.iter_mut()) {
            let (io, ih) = (case / nh.max(1), case % nh.max(1));
            let (Some(&omega), Some(&mu)) = (omegas.get(io), headings.get(ih)) else {
                continue;
            };
            let force = match strip.as_mut() {
                Some(sp) => {
                    if last_omega != Some(io) {
                        let raw = sp.coefficients(ws, omega).map_err(|e| e.at_index(i))?;
                        coeffs = transfer_roll(&raw, -st.zw).map_err(|e| e.at_index(i))?;
                        last_omega = Some(io);
                        cache = Some(sp.cache(omega));
                    }
                    cache
                        .as_mut()
                        .map(|c| c.force(ws, sp, env, omega, mu, st.x, st.zw))
                }
                None => None,
            };
            let strip = force.map(|f| (coeffs, f));
            ctx.step(cond, loading, st, case, omega, strip, r, out);
        }
        Ok(())
    })?;
    ctx.finish(out, omegas)
}

/// [`sectional_loads_sweep`] from a recorded sweep (the `strips` and `forces` of the
/// [`SweepRecord`] that [`crate::dynamics::hydrodynamics_sweep_recorded`] filled on the same
/// condition and grid): no
/// section is prepared or solved again, so the loads cost a small fraction of the sweep.
/// Same loads to round-off.
#[allow(clippy::too_many_arguments)]
pub fn sectional_loads_recorded(
    cond: &Condition,
    loading: &Loading,
    omegas: &[f64],
    headings: &[f64],
    hydro: &[Hydrodynamics],
    responses: &[Response],
    strips: &[StripRecord],
    forces: &[[C64; 4]],
    axis_z_m: f64,
    out: &mut [SectionalLoads],
) -> Result<()> {
    let ctx = Setup::new(
        cond, loading, omegas, headings, hydro, responses, axis_z_m, out,
    )?;
    let (nh, nw, n) = (headings.len(), omegas.len(), ctx.n);
    let (ls, lf) = SweepRecord::lengths(n, nw, nh);
    if strips.len() != ls {
        return Err(Error::invalid(Field::Count, strips.len() as f64));
    }
    if forces.len() != lf {
        return Err(Error::invalid(Field::Count, forces.len() as f64));
    }
    // Each station's view (its section cut) is made once per chunk of cases.
    ctx.in_chunks(cond, out.len(), |st, cases, res| {
        for (case, r) in cases.zip(res.iter_mut()) {
            let (io, ih) = (case / nh.max(1), case % nh.max(1));
            let Some(&omega) = omegas.get(io) else {
                continue;
            };
            let slot = st.i * nw + io;
            let strip = match (st.has_section, strips.get(slot), forces.get(slot * nh + ih)) {
                (true, Some(c), Some(f)) => Some((
                    c.coefficients(),
                    StationForce {
                        surge: f[0],
                        sway: f[1],
                        heave: f[2],
                        roll: f[3],
                    },
                )),
                _ => None,
            };
            ctx.step(cond, loading, st, case, omega, strip, r, out);
        }
        Ok(())
    })?;
    ctx.finish(out, omegas)
}

/// Cases per chunk of the loads loops ([`Setup::in_chunks`]).
const CASE_CHUNK: usize = 64;

/// One station of the condition as the loads see it.
struct StationView {
    i: usize,
    x: f64,
    zw: f64,
    x_hull: f64,
    cut: crate::hull::SectionCut,
    has_section: bool,
    w_left: f64,
    w_right: f64,
}

/// What every case of a loads computation shares: checked inputs and whole-hull
/// quantities (volume, its centroid height z̄, waterplane area for the closure scale,
/// Söding's A11 as the assembly used it).
struct Setup<'a> {
    n: usize,
    rho_g: f64,
    z_r: f64,
    axis: f64,
    volume: f64,
    z_bar: f64,
    waterplane: f64,
    lpp: f64,
    a11: f64,
    a11_over_mass: f64,
    hydro: &'a [Hydrodynamics],
    responses: &'a [Response],
    omegas: &'a [f64],
    /// Headings per frequency.
    nh: usize,
    /// The station whose cut is the first with R aft of it: the terms that act at R join the
    /// resultant there (the last station when R is forward of every station).
    station_of_r: usize,
}

impl<'a> Setup<'a> {
    #[allow(clippy::too_many_arguments)]
    fn new(
        cond: &Condition,
        loading: &Loading,
        omegas: &'a [f64],
        headings: &[f64],
        hydro: &'a [Hydrodynamics],
        responses: &'a [Response],
        axis_z_m: f64,
        out: &mut [SectionalLoads],
    ) -> Result<Setup<'a>> {
        validate(cond)?;
        loading.validate(cond.hull)?;
        finite(Field::LoadAxis, axis_z_m)?;
        let n_cases = omegas.len().checked_mul(headings.len());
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
        let n = hull.stations().len();
        let rho = env.water_density_kg_m3;
        let rho_g = rho * env.gravity_m_s2;
        let z_r = reference_z(cond);
        let hi = hull_integrals(cond);
        let (volume, waterplane, z_bar) = (hi.volume, hi.waterplane, hi.z_bar());
        let a11 = crate::dynamics::surge_added_mass(cond, volume)?;
        let a11_over_mass = if volume > 0.0 {
            a11 / (rho * volume)
        } else {
            0.0
        };
        for o in out.iter_mut() {
            *o = SectionalLoads::ZERO;
            o.n = n as u32;
        }
        Ok(Setup {
            n,
            rho_g,
            z_r,
            axis: axis_z_m - z_r,
            volume,
            z_bar,
            waterplane,
            lpp: hull.lpp(),
            a11,
            a11_over_mass,
            hydro,
            responses,
            omegas,
            nh: headings.len(),
            station_of_r: hull
                .stations()
                .iter()
                .position(|&x| x >= cond.reference_x_m)
                .unwrap_or(n.saturating_sub(1)),
        })
    }

    /// The `n_cases` cases in chunks of [`CASE_CHUNK`], stations outermost within a chunk:
    /// `visit(station, cases, resultants)` for each station of each chunk. The chunk's
    /// resultants live in a fixed array (no allocation), and what a station costs once (its
    /// section cut, a prepared section) is paid once per chunk, not once per case; each
    /// case still sums its stations in order.
    fn in_chunks(
        &self,
        cond: &Condition,
        n_cases: usize,
        mut visit: impl FnMut(
            &StationView,
            core::ops::Range<usize>,
            &mut [Resultant; CASE_CHUNK],
        ) -> Result<()>,
    ) -> Result<()> {
        for start in (0..n_cases).step_by(CASE_CHUNK) {
            let end = usize::min(start + CASE_CHUNK, n_cases);
            let mut res = [Resultant::ZERO; CASE_CHUNK];
            for i in 0..self.n {
                if i == self.station_of_r {
                    self.add_extra_loads(cond, start..end, &mut res)?;
                }
                visit(&self.station(cond, i), start..end, &mut res)?;
            }
        }
        Ok(())
    }

    /// The load of the terms that act at R ([`extra_load`]) of each case of `cases`, added
    /// to its resultant at R.
    fn add_extra_loads(
        &self,
        cond: &Condition,
        cases: core::ops::Range<usize>,
        res: &mut [Resultant; CASE_CHUNK],
    ) -> Result<()> {
        if !cond.has_terms_at_r() {
            return Ok(());
        }
        let at_r = Vec3 {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        };
        // The impedance once per frequency: the headings of one frequency share it (and
        // the roll added inertia it depends on).
        let mut last: Option<(usize, u64, Option<crate::linalg::Mat6>)> = None;
        for (case, r) in cases.zip(res.iter_mut()) {
            let io = case / self.nh.max(1);
            let (Some(&w), Some(h), Some(resp)) = (
                self.omegas.get(io),
                self.hydro.get(case),
                self.responses.get(case),
            ) else {
                continue;
            };
            let a44 = h.added_mass[3][3].to_bits();
            let z = match last {
                Some((i, a, z)) if i == io && a == a44 => z,
                _ => extra_impedance(cond, w, h)?,
            };
            last = Some((io, a44, z));
            if let Some(z) = z {
                r.add(
                    at_r,
                    &load_at_r(&z, &resp.motion),
                    0.0,
                    &rotation(&resp.motion),
                );
            }
        }
        Ok(())
    }

    fn station(&self, cond: &Condition, i: usize) -> StationView {
        let xs = cond.hull.stations();
        let (x, zw, cut) = station(cond, i);
        let (w_left, w_right) = half_weights(xs, i);
        StationView {
            i,
            x,
            zw,
            x_hull: xs.get(i).copied().unwrap_or(0.0),
            cut,
            has_section: cut.area > 0.0 && cut.beam > 0.0,
            w_left,
            w_right,
        }
    }

    /// Station `st` of case `case`: its left half (interval i − 1), the mass of interval
    /// i − 1, the cut at the station into `out[case]`, then its right half. `strip`: the
    /// station's coefficients and wave force at this case (None: no section).
    #[allow(clippy::too_many_arguments)]
    fn step(
        &self,
        cond: &Condition,
        loading: &Loading,
        st: &StationView,
        case: usize,
        omega: f64,
        strip: Option<(crate::section::SectionCoefficients, StationForce)>,
        r: &mut Resultant,
        out: &mut [SectionalLoads],
    ) {
        let (Some(h), Some(resp)) = (self.hydro.get(case), self.responses.get(case)) else {
            return;
        };
        let theta = rotation(&resp.motion);
        let z_c = st.cut.z_centroid - self.z_r;
        let per_length = match strip {
            Some((coeffs, force)) => station_loads(
                &StationInput {
                    coeffs: &coeffs,
                    force,
                    omega,
                    rho_g: self.rho_g,
                    beam: st.cut.beam,
                    area_share: if self.volume > 0.0 {
                        st.cut.area / self.volume
                    } else {
                        0.0
                    },
                    z_bar: self.z_bar,
                    a11: self.a11,
                    a11_over_mass: self.a11_over_mass,
                },
                h,
                &resp.motion,
                st.x,
            ),
            None => [VEC_ZERO; 3],
        };
        let x = st.x;
        let points = [
            Vec3 { x, y: 0.0, z: 0.0 },
            Vec3 { x, y: 0.0, z: z_c },
            Vec3 {
                x,
                y: 0.0,
                z: self.z_bar,
            },
        ];
        let fs = self.rho_g * st.cut.area;
        for (p, f) in points.iter().zip(per_length.iter()) {
            r.add(*p, &scale(f, st.w_left), 0.0, &theta);
        }
        r.add(points[1], &VEC_ZERO, fs * st.w_left, &theta);
        if st.i > 0 {
            add_interval_mass(r, cond, loading, st.i - 1, omega, &resp.motion, &theta);
        }
        let c = Vec3 {
            x: st.x_hull - cond.reference_x_m,
            y: 0.0,
            z: self.axis,
        };
        let mut at = *r;
        add_contacts(&mut at, cond, resp, st.x_hull, &theta);
        let (l, earth) = at.at_cut(c, &theta);
        if let Some(o) = out.get_mut(case) {
            if st.i + 1 == self.n {
                o.closure = self.closure(earth);
            }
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
                if let Some(a) = a.get_mut(st.i) {
                    *a = v;
                }
            }
        }
        for (p, f) in points.iter().zip(per_length.iter()) {
            r.add(*p, &scale(f, st.w_right), 0.0, &theta);
        }
        r.add(points[1], &VEC_ZERO, fs * st.w_right, &theta);
    }

    /// The relative closure residuals of the earth-axis loads at the forward end: the
    /// residual of the equations of motion, which the matrices write in earth axes.
    fn closure(&self, earth: [C64; 5]) -> [f64; 5] {
        let force_scale = self.rho_g * self.waterplane;
        let moment_scale = force_scale * self.lpp;
        let scales = [
            force_scale,
            moment_scale,
            force_scale,
            moment_scale,
            moment_scale,
        ];
        let mut c = [0.0; 5];
        for ((c, v), s) in c.iter_mut().zip(earth).zip(scales) {
            let a = crate::linalg::cmath::abs(v);
            *c = if s > 0.0 { a / s } else { a };
        }
        c
    }

    /// The finiteness check of every case.
    fn finish(&self, out: &mut [SectionalLoads], omegas: &[f64]) -> Result<()> {
        let n = self.n;
        for o in out.iter_mut() {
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
                .flat_map(|z| [z.re, z.im])
                .chain(o.closure),
                Field::WaterDensity,
                omegas.first().copied().unwrap_or(0.0),
            )?;
        }
        Ok(())
    }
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
    force: crate::strips::StationForce,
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
/// diffraction). hydrodynamics.md §8 `q(x)`, extended to all modes as the assembly of §4 has them.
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
    // Surge radiation and diffraction (hydrodynamics.md §3 fallback, §5.3), spread by area at z̄:
    // the diffraction is F1 − F1_FK = F1 · a/(1 + a), a = A11/(ρ∇).
    let u = motion[0] + motion[4] * s.z_bar;
    let diffraction = h.exciting[0] * (s.a11_over_mass / (1.0 + s.a11_over_mass));
    let radiation = imp(s.a11, h.damping[0][0]) * u;
    let mut at_zbar = VEC_ZERO;
    at_zbar[0] = (diffraction - radiation) * s.area_share;
    [at_station, at_centroid, at_zbar]
}

/// Inertia and weight of the loading's interval `j` (two Gauss points, exact for a constant
/// mass and a linear motion; hydrodynamics.md §8 `−m(x)(−ω²) w(x)`).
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

/// The part of each contact aft of the cut at `x_cut` (hull x): its dynamic force and moment,
/// spread uniformly over the contact length, and its static reaction as the contact
/// distributes it ([`crate::dynamics::Contact::static_distribution`], the still-water rule).
fn add_contacts(r: &mut Resultant, cond: &Condition, resp: &Response, x_cut: f64, theta: &V3) {
    for (c, f) in cond.contacts.iter().zip(resp.contact_force.iter()) {
        let len = c.patch.length_m;
        let (lo, _) = c.span();
        let share = if len > 0.0 {
            ((x_cut - lo) / len).clamp(0.0, 1.0)
        } else if x_cut >= c.patch.position.x {
            1.0
        } else {
            0.0
        };
        let at = |x: f64| relative_to_r(cond, x, c.patch.position.y, c.patch.position.z);
        if share > 0.0 {
            r.add(at(lo + 0.5 * share * len), &scale(f, share), 0.0, theta);
        }
        let (fs, ms) = c.static_distribution().aft_of(x_cut);
        if fs > 0.0 {
            r.add(at(ms / fs), &VEC_ZERO, fs, theta);
        }
    }
}

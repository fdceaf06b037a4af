//! Stepping Cummins' equation (docs/time-domain.md §7):
//! (M + A∞) ẍ + ∫₀ᵗ K(t − τ) ẋ(τ) dτ + D ẋ + C x = F_wave(t) + F_contact(x, ẋ), by the
//! average-acceleration Newmark scheme (β = ¼, γ = ½: unconditionally stable, no numerical
//! damping), the memory by its exact state update for a velocity linear over the step (the
//! part that depends on the new velocity taken implicitly), the unilateral contact by
//! Newton's method on its piecewise-linear law (converged when the set of closed springs no
//! longer changes). Plain arithmetic and libm: the same record on every platform.

use super::contact::{base_horizontal, generalised, ContactRow, MAX_SPRINGS};
use super::memory::MAX_POLES;
use super::model::{Model, MAX_CUTS};
use super::sea::MAX_COMPONENTS;
use crate::dynamics::MAX_CONTACTS;
use crate::error::{positive, Error, Field, Result};
use crate::linalg::dense::{lu_factor, lu_solve};
use crate::linalg::C64;

/// Newton iterations of one step before the step is reported as not converged.
pub const MAX_ITERATIONS: usize = 40;
/// Wave evaluations between exact re-evaluations of the components' phasors (in between,
/// each turns by its rotation over one evaluation interval).
const PHASOR_REFRESH: u64 = 256;
/// Evaluations of the wave sums per period of the sea's shortest wave, at least: between
/// evaluations the sums are interpolated by Catmull–Rom cubics (docs/time-domain.md §4; at
/// sixteen per period the cubic is within 10⁻⁴ of a sinusoid).
pub const WAVE_EVALUATIONS_PER_PERIOD: f64 = 16.0;
/// Wave channels: the six forces at R, the elevation, each cut's shear and moment.
const WAVE_CHANNELS: usize = 7 + 2 * MAX_CUTS;

/// How the contact behaves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactLaw {
    /// Springs may open (lift-off). False: every spring is linear and pulls as it pushes
    /// (the frequency domain's contact).
    pub lift_off: bool,
}

/// One instant of a record.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time, s.
    pub time_s: f64,
    /// Wave elevation at R, m.
    pub elevation_m: f64,
    /// Motions at R (m, rad).
    pub motion: [f64; 6],
    /// Each contact's total vertical force on the ship (static plus dynamic), N.
    pub contact_force_n: [f64; MAX_CONTACTS],
    /// Each contact's horizontal force on the ship, magnitude, N.
    pub contact_horizontal_n: [f64; MAX_CONTACTS],
    /// Each contact's open springs.
    pub open_springs: [u32; MAX_CONTACTS],
    /// Each cut's dynamic vertical shear (N) and bending moment (N·m).
    pub cut_loads: [[f64; 2]; MAX_CUTS],
}

/// What one contact did over a record.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactEvents {
    /// Lift-offs: times a closed patch had a spring open.
    pub lift_offs: u32,
    /// Total time with a spring open, s.
    pub open_time_s: f64,
    /// The longest such interval, s.
    pub longest_open_s: f64,
    /// Time with every spring open (the patch clear of the ground), s.
    pub clear_time_s: f64,
    /// Impacts: a spring closing again.
    pub impacts: u32,
    /// The largest force of one spring during an impact (from its closing until its force,
    /// having risen above its preload, falls back to it), N.
    pub peak_impact_force_n: f64,
    /// The largest impulse above the preload, ∫ (f − p) dt, of one spring over an impact,
    /// N·s.
    pub peak_impact_impulse_n_s: f64,
    /// The largest total vertical force of the patch, N.
    pub peak_force_n: f64,
    /// The smallest total vertical force of the patch, N.
    pub least_force_n: f64,
}

impl ContactEvents {
    /// Nothing counted.
    pub const ZERO: ContactEvents = ContactEvents {
        lift_offs: 0,
        open_time_s: 0.0,
        longest_open_s: 0.0,
        clear_time_s: 0.0,
        impacts: 0,
        peak_impact_force_n: 0.0,
        peak_impact_impulse_n_s: 0.0,
        peak_force_n: 0.0,
        least_force_n: 0.0,
    };
}

impl Sample {
    /// All zero.
    pub const ZERO: Sample = Sample {
        time_s: 0.0,
        elevation_m: 0.0,
        motion: [0.0; 6],
        contact_force_n: [0.0; MAX_CONTACTS],
        contact_horizontal_n: [0.0; MAX_CONTACTS],
        open_springs: [0; MAX_CONTACTS],
        cut_loads: [[0.0; 2]; MAX_CUTS],
    };
}

/// Running statistics of one channel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Running {
    /// Samples.
    pub n: u64,
    /// Σ x.
    pub sum: f64,
    /// Σ x².
    pub sum_sq: f64,
    /// Largest.
    pub max: f64,
    /// Smallest.
    pub min: f64,
}

impl Running {
    /// All zero (the value of zeroed memory; [`Running::EMPTY`] is the one to start from).
    pub const ZERO: Running = Running {
        n: 0,
        sum: 0.0,
        sum_sq: 0.0,
        max: 0.0,
        min: 0.0,
    };

    /// Nothing yet.
    pub const EMPTY: Running = Running {
        n: 0,
        sum: 0.0,
        sum_sq: 0.0,
        max: f64::NEG_INFINITY,
        min: f64::INFINITY,
    };

    fn add(&mut self, x: f64) {
        self.n += 1;
        self.sum += x;
        self.sum_sq += x * x;
        self.max = self.max.max(x);
        self.min = self.min.min(x);
    }

    /// The mean.
    pub fn mean(&self) -> f64 {
        if self.n == 0 {
            0.0
        } else {
            self.sum / self.n as f64
        }
    }

    /// The standard deviation about the mean.
    pub fn std_dev(&self) -> f64 {
        if self.n == 0 {
            return 0.0;
        }
        let m = self.mean();
        libm::sqrt((self.sum_sq / self.n as f64 - m * m).max(0.0))
    }
}

/// The running statistics of a record (after the ramp).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordStatistics {
    /// Elevation.
    pub elevation: Running,
    /// Motions.
    pub motion: [Running; 6],
    /// Contact vertical forces.
    pub contact_force: [Running; MAX_CONTACTS],
    /// Cut loads.
    pub cut_loads: [[Running; 2]; MAX_CUTS],
    /// Contact events (over the whole record after the ramp).
    pub events: [ContactEvents; MAX_CONTACTS],
    /// Steps whose Newton iteration did not converge within [`MAX_ITERATIONS`].
    pub unconverged_steps: u64,
    /// The most Newton iterations a step took.
    pub most_iterations: u32,
}

/// Steps between the states the running statistics take (every step's state costs about
/// as much again as the step; the statistics of a record sampled this often are those of
/// every step within their sampling error, docs/time-domain.md §7).
pub const STATISTICS_EVERY: u64 = 4;

/// The state of a simulation: time, motions, memory states, wave phasors and contacts.
pub struct Simulation {
    step_s: f64,
    ramp_s: f64,
    law: ContactLaw,
    /// Σ_k Re(c_ijk φ₂_k): the memory's dependence on the new velocity.
    memory_gain: [[f64; 6]; 6],
    steps: u64,
    x: [f64; 6],
    v: [f64; 6],
    a: [f64; 6],
    /// The memory states z_k of each velocity, real and imaginary parts apart (the step's
    /// loops run over fixed-length rows).
    z: Planes,
    /// The memory's residues, the decays e^{sh}, φ₁ − φ₂ and φ₂, in the same layout.
    residue: [[Planes1; 6]; 6],
    decay: Planes1,
    lead: Planes1,
    phi2: Planes1,
    forcing: Forcing,
    slip: [[f64; 2]; MAX_CONTACTS],
    closed: [[bool; MAX_SPRINGS]; MAX_CONTACTS],
    impact: [[Impact; MAX_SPRINGS]; MAX_CONTACTS],
    /// Each contact: whether a spring is open, and since when (s).
    open: [bool; MAX_CONTACTS],
    open_since: [f64; MAX_CONTACTS],
    /// The damping forces at the last step, and the work they have done.
    last_damping_force: [f64; 6],
    dissipated: f64,
    /// Whether the dissipated work is tracked (costs a few per cent of a step).
    pub track_energy: bool,
    /// The factored Newton matrix and the contact state it belongs to.
    factored: Factored,
    /// The statistics so far.
    pub stats: RecordStatistics,
    /// The state the statistics last took (at a step that is a multiple of
    /// [`STATISTICS_EVERY`], after the ramp).
    last_statistics: Sample,
    has_statistics: bool,
}

/// The LU factors of a step's Newton matrix, kept while the closed springs stay the same.
#[derive(Debug, Clone, Copy)]
struct Factored {
    valid: bool,
    closed: [[bool; MAX_SPRINGS]; MAX_CONTACTS],
    lu: [f64; 36],
    pivots: [usize; 6],
}

impl Simulation {
    /// A simulation of `model` from rest at the static equilibrium, with the step `step_s`,
    /// the waves ramped up over `ramp_s` (statistics start after it), and the contact law.
    pub fn new(model: &Model, step_s: f64, ramp_s: f64, law: ContactLaw) -> Result<Simulation> {
        let mut sim = Simulation::EMPTY;
        sim.reset(model, step_s, ramp_s, law)?;
        Ok(sim)
    }

    /// Nothing to simulate yet: every number 0 and every flag false, the value all-zero
    /// bytes hold (a caller-owned simulation can be zeroed, then [`Simulation::reset`]).
    pub const EMPTY: Simulation = Simulation {
        step_s: 0.0,
        ramp_s: 0.0,
        law: ContactLaw { lift_off: false },
        memory_gain: [[0.0; 6]; 6],
        steps: 0,
        x: [0.0; 6],
        v: [0.0; 6],
        a: [0.0; 6],
        z: Planes::ZERO,
        residue: [[Planes1::ZERO; 6]; 6],
        decay: Planes1::ZERO,
        lead: Planes1::ZERO,
        phi2: Planes1::ZERO,
        forcing: Forcing::ZERO,
        slip: [[0.0; 2]; MAX_CONTACTS],
        closed: [[false; MAX_SPRINGS]; MAX_CONTACTS],
        impact: [[Impact::ZERO; MAX_SPRINGS]; MAX_CONTACTS],
        open: [false; MAX_CONTACTS],
        open_since: [0.0; MAX_CONTACTS],
        factored: Factored {
            valid: false,
            closed: [[false; MAX_SPRINGS]; MAX_CONTACTS],
            lu: [0.0; 36],
            pivots: [0; 6],
        },
        last_damping_force: [0.0; 6],
        dissipated: 0.0,
        track_energy: false,
        last_statistics: Sample::ZERO,
        has_statistics: false,
        stats: RecordStatistics {
            elevation: Running::ZERO,
            motion: [Running::ZERO; 6],
            contact_force: [Running::ZERO; MAX_CONTACTS],
            cut_loads: [[Running::ZERO; 2]; MAX_CUTS],
            events: [ContactEvents::ZERO; MAX_CONTACTS],
            unconverged_steps: 0,
            most_iterations: 0,
        },
    };

    /// Start again: `self` becomes [`Simulation::new`] of the same arguments, written in
    /// place (no simulation-sized value is built on the stack: the C ABI's callers may have
    /// small stacks). On an error `self` is left as it was.
    pub fn reset(
        &mut self,
        model: &Model,
        step_s: f64,
        ramp_s: f64,
        law: ContactLaw,
    ) -> Result<()> {
        positive(Field::Duration, step_s)?;
        crate::error::non_negative(Field::Duration, ramp_s)?;
        let factors = model.step_factors(step_s);
        let n = model.poles.n;
        for (i, row) in self.memory_gain.iter_mut().enumerate() {
            for (j, g) in row.iter_mut().enumerate() {
                *g = model.memory[i][j]
                    .iter()
                    .zip(&factors.phi2)
                    .take(n)
                    .map(|(c, p)| (c * p).re)
                    .sum();
            }
        }
        (self.step_s, self.ramp_s, self.law) = (step_s, ramp_s, law);
        self.steps = 0;
        (self.x, self.v, self.a) = ([0.0; 6], [0.0; 6], [0.0; 6]);
        self.z = Planes::ZERO;
        for (row, memory) in self.residue.iter_mut().zip(&model.memory) {
            for (r, c) in row.iter_mut().zip(memory) {
                r.set(c, n);
            }
        }
        self.decay.set(&factors.decay, n);
        let lead: [C64; MAX_POLES] = core::array::from_fn(|k| factors.phi1[k] - factors.phi2[k]);
        self.lead.set(&lead, n);
        self.phi2.set(&factors.phi2, n);
        self.forcing.reset(model, step_s);
        self.slip = [[0.0; 2]; MAX_CONTACTS];
        self.closed = [[true; MAX_SPRINGS]; MAX_CONTACTS];
        self.impact = [[Impact::ZERO; MAX_SPRINGS]; MAX_CONTACTS];
        (self.open, self.open_since) = ([false; MAX_CONTACTS], [0.0; MAX_CONTACTS]);
        self.factored.valid = false;
        (self.last_damping_force, self.dissipated) = ([0.0; 6], 0.0);
        self.track_energy = false;
        self.has_statistics = false;
        let st = &mut self.stats;
        st.elevation = Running::EMPTY;
        st.motion = [Running::EMPTY; 6];
        st.contact_force = [Running::EMPTY; MAX_CONTACTS];
        st.cut_loads = [[Running::EMPTY; 2]; MAX_CUTS];
        st.events = [ContactEvents {
            least_force_n: f64::INFINITY,
            ..ContactEvents::ZERO
        }; MAX_CONTACTS];
        (st.unconverged_steps, st.most_iterations) = (0, 0);
        Ok(())
    }

    /// The steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The time reached, s.
    pub fn time_s(&self) -> f64 {
        self.steps as f64 * self.step_s
    }

    /// The step, s.
    pub fn step_s(&self) -> f64 {
        self.step_s
    }

    /// The motions at R now.
    pub fn motion(&self) -> [f64; 6] {
        self.x
    }

    /// The velocities at R now.
    pub fn velocity(&self) -> [f64; 6] {
        self.v
    }

    /// Start from the motion `x` and velocity `v` at R instead of rest (a free-decay test,
    /// a restart); the acceleration follows from the equation of motion at t = 0 with no
    /// memory yet.
    pub fn set_state(&mut self, model: &Model, x: [f64; 6], v: [f64; 6]) -> Result<()> {
        let cs = self.contact_forces(model, &x, &v, None);
        let mut rhs = [0.0; 6];
        let mut m = [0.0; 36];
        for i in 0..6 {
            rhs[i] = cs.force[i];
            for j in 0..6 {
                rhs[i] -= model.damping[i][j] * v[j] + model.stiffness[i][j] * x[j];
                m[6 * i + j] = model.mass[i][j];
            }
        }
        let mut piv = [0usize; 6];
        lu_factor(&mut m, 6, &mut piv)?;
        lu_solve(&m, 6, &piv, &mut rhs);
        (self.x, self.v, self.a) = (x, v, rhs);
        self.last_damping_force = self.damping_force(model, &v);
        Ok(())
    }

    /// The mechanical energy about the static state: ½ vᵀ(M + A∞)v + ½ xᵀ(C + K_rows)x with
    /// every spring linear (the energy a linear contact stores), J.
    pub fn energy(&self, model: &Model) -> f64 {
        let k = model.row_stiffness();
        let mut e = 0.0;
        for i in 0..6 {
            for j in 0..6 {
                e += 0.5 * self.v[i] * model.mass[i][j] * self.v[j];
                e += 0.5 * self.x[i] * (model.stiffness[i][j] + k[i][j]) * self.x[j];
            }
        }
        e
    }

    /// The work done so far by the damping forces (viscous, radiation memory, contact
    /// dashpots), J: the energy the record lost through damping.
    pub fn dissipated(&self) -> f64 {
        self.dissipated
    }

    /// The damping forces on the ship now: the viscous and memory forces and the contact
    /// dashpots' part of the contact forces (about R).
    fn damping_force(&self, model: &Model, v: &[f64; 6]) -> [f64; 6] {
        let mut f = [0.0; 6];
        for i in 0..6 {
            for j in 0..6 {
                f[i] += model.damping[i][j] * v[j];
                if model.memory_used[i][j] {
                    f[i] += self.residue[i][j].dot(&self.z, j);
                }
            }
        }
        // The closed springs' dashpots (all of them, with a linear contact).
        let (_, d) = self.contact_tangent(model, &self.x, v);
        for i in 0..6 {
            for j in 0..6 {
                f[i] += d[i][j] * v[j];
            }
        }
        f
    }

    /// The contact's tangent stiffness and damping about R at the motion (`x`, `v`).
    fn contact_tangent(
        &self,
        model: &Model,
        x: &[f64; 6],
        v: &[f64; 6],
    ) -> ([[f64; 6]; 6], [[f64; 6]; 6]) {
        let mut k = [[0.0; 6]; 6];
        let mut d = [[0.0; 6]; 6];
        self.contact_forces(model, x, v, Some((&mut k, &mut d)));
        (k, d)
    }

    /// The wave ramp at time t: ½(1 − cos πt/T) up to T, then 1.
    fn ramp(&self, t: f64) -> f64 {
        if self.ramp_s > 0.0 && t < self.ramp_s {
            0.5 * (1.0 - libm::cos(core::f64::consts::PI * t / self.ramp_s))
        } else {
            1.0
        }
    }

    /// The wave elevation at R now.
    pub fn elevation(&mut self, model: &Model) -> f64 {
        let r = self.ramp(self.time_s());
        r * self.forcing.at(model, self.steps)[6]
    }

    /// The contact forces on the ship about R for the motion (`x`, `v`) with the slips
    /// `slip`, and their tangent stiffness and damping (about R) — the dynamic part only
    /// (the preloads balance the static state). Also each contact's dynamic force and
    /// moment at its base and total vertical force.
    fn contact_forces(
        &self,
        model: &Model,
        x: &[f64; 6],
        v: &[f64; 6],
        tangent: Option<Tangent>,
    ) -> ContactState {
        let mut out = ContactState::default();
        let mut tan = tangent;
        for (c, row) in model.contacts.iter().enumerate().take(model.n_contacts) {
            let mut at_base = [0.0; 6];
            let mut total = 0.0;
            for (i, s) in row.springs.iter().enumerate() {
                let trial = s.trial_force(x, v);
                let closed = trial > 0.0 || !self.law.lift_off;
                let f = if closed { trial } else { 0.0 };
                if let Some(cl) = out.closed.get_mut(c).and_then(|r| r.get_mut(i)) {
                    *cl = closed;
                }
                if let Some(sf) = out.spring.get_mut(c).and_then(|r| r.get_mut(i)) {
                    *sf = f;
                }
                total += f;
                let df = f - s.preload;
                let g = generalised(row.base, [0.0; 3], df, (s.x_m, s.y_m));
                for (o, gi) in out.force.iter_mut().zip(g) {
                    *o += gi;
                }
                let (dx, dy) = (s.x_m - row.base.x, s.y_m - row.base.y);
                at_base[2] += df;
                at_base[3] += dy * df;
                at_base[4] -= dx * df;
                if closed {
                    if let Some((k, d)) = tan.as_mut() {
                        let gv = [(2, 1.0), (3, s.y_m), (4, -s.x_m)];
                        for &(a, ga) in &gv {
                            for &(b, gb) in &gv {
                                k[a][b] += s.stiffness * ga * gb;
                                d[a][b] += s.dashpot * ga * gb;
                            }
                        }
                    }
                }
            }
            let h = self.horizontal(row, c, x, v, total);
            let g = generalised(row.base, h.force, 0.0, (0.0, 0.0));
            for (o, gi) in out.force.iter_mut().zip(g) {
                *o += gi;
            }
            at_base[0] = h.force[0];
            at_base[1] = h.force[1];
            at_base[5] = h.force[2];
            if let Some((k, d)) = tan.as_mut() {
                add_horizontal_tangent(row, &h, k, d);
            }
            out.at_base[c] = at_base;
            out.total[c] = total;
            out.slip[c] = h.slip;
            out.sliding[c] = h.sliding;
        }
        out
    }

    /// Which springs are closed at the motion (`x`, `v`).
    fn closed_set(
        &self,
        model: &Model,
        x: &[f64; 6],
        v: &[f64; 6],
    ) -> [[bool; MAX_SPRINGS]; MAX_CONTACTS] {
        let mut out = [[false; MAX_SPRINGS]; MAX_CONTACTS];
        for (o, row) in out.iter_mut().zip(&model.contacts).take(model.n_contacts) {
            for (c, s) in o.iter_mut().zip(&row.springs) {
                let trial = s.trial_force(x, v);
                *c = trial > 0.0 || !self.law.lift_off;
            }
        }
        out
    }

    /// The horizontal force of contact `c` (sticking, or sliding at μN).
    fn horizontal(
        &self,
        row: &ContactRow,
        c: usize,
        x: &[f64; 6],
        v: &[f64; 6],
        normal: f64,
    ) -> Horizontal {
        let u = base_horizontal(row.base, x);
        let ud = base_horizontal(row.base, v);
        let slip = self.slip.get(c).copied().unwrap_or([0.0; 2]);
        let [kx, ky, kt] = row.horizontal_stiffness;
        let [cx, cy, ct] = row.horizontal_dashpot;
        let fx = -kx * (u[0] - slip[0]) - cx * ud[0];
        let fy = -ky * (u[1] - slip[1]) - cy * ud[1];
        let mz = -kt * u[2] - ct * ud[2];
        let mut h = Horizontal {
            force: [fx, fy, mz],
            sliding: false,
            slip,
        };
        if row.friction > 0.0 {
            let limit = row.friction * normal.max(0.0);
            let mag = libm::hypot(fx, fy);
            if mag > limit {
                // Sliding: the force at the friction limit along the trial force; the slip
                // moves so that the spring carries it.
                let s = if mag > 0.0 { limit / mag } else { 0.0 };
                h.force[0] = fx * s;
                h.force[1] = fy * s;
                h.sliding = true;
                if kx > 0.0 {
                    h.slip[0] = u[0] + (h.force[0] + cx * ud[0]) / kx;
                }
                if ky > 0.0 {
                    h.slip[1] = u[1] + (h.force[1] + cy * ud[1]) / ky;
                }
            }
        }
        h
    }

    /// Advance one step. Returns the Newton iterations it took.
    pub fn step(&mut self, model: &Model) -> Result<u32> {
        let h = self.step_s;
        self.steps += 1;
        let t = self.time_s();
        let r = self.ramp(t);
        let waves = self.forcing.at(model, self.steps);
        let f_wave: [f64; 6] = core::array::from_fn(|i| r * waves[i]);
        // The memory's known part at the new time.
        let mut mu_known = [0.0; 6];
        let v_old = self.v;
        let (d, p) = (&self.decay, &self.lead);
        for j in 0..6 {
            let (zr, zi) = (&mut self.z.re[j], &mut self.z.im[j]);
            for k in 0..MAX_POLES {
                let (a, b) = (zr[k], zi[k]);
                zr[k] = d.re[k] * a - d.im[k] * b + p.re[k] * v_old[j];
                zi[k] = d.re[k] * b + d.im[k] * a + p.im[k] * v_old[j];
            }
        }
        for (i, m) in mu_known.iter_mut().enumerate() {
            for j in 0..6 {
                if model.memory_used[i][j] {
                    *m += self.residue[i][j].dot(&self.z, j);
                }
            }
        }
        let x_pred: [f64; 6] =
            core::array::from_fn(|i| self.x[i] + h * self.v[i] + 0.25 * h * h * self.a[i]);
        let v_pred: [f64; 6] = core::array::from_fn(|i| self.v[i] + 0.5 * h * self.a[i]);
        let mut a = self.a;
        let mut iterations = 0;
        let mut converged = false;
        let at = |a: &[f64; 6]| -> ([f64; 6], [f64; 6]) {
            (
                core::array::from_fn(|i| x_pred[i] + 0.25 * h * h * a[i]),
                core::array::from_fn(|i| v_pred[i] + 0.5 * h * a[i]),
            )
        };
        while iterations < MAX_ITERATIONS {
            iterations += 1;
            let (x, v) = at(&a);
            let cs = self.contact_forces(model, &x, &v, None);
            let mut res = [0.0; 6];
            let mut size = 0.0f64;
            for i in 0..6 {
                let mut r_i = mu_known[i] - f_wave[i] - cs.force[i];
                size = size.max(mu_known[i].abs() + f_wave[i].abs() + cs.force[i].abs());
                for j in 0..6 {
                    let d = model.damping[i][j] + self.memory_gain[i][j];
                    let terms = [
                        model.mass[i][j] * a[j],
                        d * v[j],
                        model.stiffness[i][j] * x[j],
                    ];
                    size = size.max(terms.iter().map(|t| t.abs()).sum());
                    r_i += terms[0] + terms[1] + terms[2];
                }
                res[i] = -r_i;
            }
            if res.iter().all(|r| r.abs() <= 1e-10 * size) {
                converged = true;
                break;
            }
            let sliding = cs.any_sliding(model);
            // The Jacobian depends only on the set of closed springs (and sliding): its
            // factors are kept while that set stays the same.
            let f = &self.factored;
            if f.valid && !sliding && f.closed == cs.closed {
                lu_solve(&f.lu, 6, &f.pivots, &mut res);
            } else {
                let (kt, dt) = self.contact_tangent(model, &x, &v);
                let mut jac = [0.0; 36];
                for i in 0..6 {
                    for j in 0..6 {
                        let d = model.damping[i][j] + self.memory_gain[i][j];
                        jac[6 * i + j] = model.mass[i][j]
                            + 0.5 * h * (d + dt[i][j])
                            + 0.25 * h * h * (model.stiffness[i][j] + kt[i][j]);
                    }
                }
                let mut piv = [0usize; 6];
                lu_factor(&mut jac, 6, &mut piv)?;
                lu_solve(&jac, 6, &piv, &mut res);
                self.factored = Factored {
                    valid: !sliding,
                    closed: cs.closed,
                    lu: jac,
                    pivots: piv,
                };
            }
            for (ai, d) in a.iter_mut().zip(res) {
                *ai += d;
            }
            // The law is linear while the set of closed springs holds: if the new state has
            // the set the step was solved with, the solution is exact.
            let (x, v) = at(&a);
            if !sliding && self.closed_set(model, &x, &v) == cs.closed {
                converged = true;
                break;
            }
        }
        if !converged {
            self.stats.unconverged_steps += 1;
        }
        self.stats.most_iterations = self.stats.most_iterations.max(iterations as u32);
        let x_new: [f64; 6] = core::array::from_fn(|i| x_pred[i] + 0.25 * h * h * a[i]);
        let v_new: [f64; 6] = core::array::from_fn(|i| v_pred[i] + 0.5 * h * a[i]);
        for j in 0..6 {
            for k in 0..MAX_POLES {
                self.z.re[j][k] += self.phi2.re[k] * v_new[j];
                self.z.im[j][k] += self.phi2.im[k] * v_new[j];
            }
        }
        if !(x_new.iter().chain(&v_new).chain(&a).all(|v| v.is_finite())) {
            return Err(Error::invalid(Field::Motion, t));
        }
        let dx: [f64; 6] = core::array::from_fn(|i| x_new[i] - self.x[i]);
        (self.x, self.v, self.a) = (x_new, v_new, a);
        let cs = self.contact_forces(model, &x_new, &v_new, None);
        if self.track_energy {
            let fd = self.damping_force(model, &v_new);
            self.dissipated += (0..6)
                .map(|i| dx[i] * 0.5 * (fd[i] + self.last_damping_force[i]))
                .sum::<f64>();
            self.last_damping_force = fd;
        }
        self.slip = cs.slip;
        self.record_events(model, &cs, t);
        if t > self.ramp_s && self.steps % STATISTICS_EVERY == 0 {
            self.record(model);
        }
        Ok(iterations as u32)
    }

    /// Lift-offs and impacts of the step just taken.
    fn record_events(&mut self, model: &Model, cs: &ContactState, t: f64) {
        let counting = t > self.ramp_s;
        let h = self.step_s;
        for c in 0..model.n_contacts.min(MAX_CONTACTS) {
            let row = &model.contacts[c];
            let ev = &mut self.stats.events[c];
            let was_all_closed = self.closed[c].iter().all(|&b| b);
            let now_all_closed = cs.closed[c].iter().all(|&b| b);
            let now_all_open = cs.closed[c].iter().all(|&b| !b);
            if counting {
                ev.peak_force_n = ev.peak_force_n.max(cs.total[c]);
                ev.least_force_n = ev.least_force_n.min(cs.total[c]);
                if was_all_closed && !now_all_closed {
                    ev.lift_offs += 1;
                    (self.open[c], self.open_since[c]) = (true, t);
                }
                if !now_all_closed {
                    ev.open_time_s += h;
                }
                if now_all_open {
                    ev.clear_time_s += h;
                }
                if now_all_closed && self.open[c] {
                    self.open[c] = false;
                    ev.longest_open_s = ev.longest_open_s.max(t - self.open_since[c]);
                }
            }
            for (i, s) in row.springs.iter().enumerate() {
                let closed = cs.closed[c][i];
                let f = cs.spring[c][i];
                let imp = &mut self.impact[c][i];
                if closed && !self.closed[c][i] && counting {
                    ev.impacts += 1;
                    *imp = Impact {
                        active: true,
                        ..Impact::default()
                    };
                }
                if imp.active {
                    // The impact lasts until the spring's force, having risen above its
                    // preload, falls back to it (or the spring opens again).
                    let excess = f - s.preload;
                    if closed && (excess > 0.0 || !imp.risen) {
                        imp.risen |= excess > 0.0;
                        imp.peak = imp.peak.max(f);
                        imp.impulse += excess.max(0.0) * h;
                        ev.peak_impact_force_n = ev.peak_impact_force_n.max(imp.peak);
                        ev.peak_impact_impulse_n_s = ev.peak_impact_impulse_n_s.max(imp.impulse);
                    } else {
                        imp.active = false;
                    }
                }
                self.closed[c][i] = closed;
            }
        }
    }

    /// The state now, for a record (the statistics take their own, every
    /// [`STATISTICS_EVERY`] steps after the ramp).
    pub fn sample(&mut self, model: &Model) -> Sample {
        self.state(model)
    }

    /// The state the running statistics last took, if any (a caller that follows more than
    /// the statistics, e.g. crossings of a level, reads it after the steps that are
    /// multiples of [`STATISTICS_EVERY`]).
    pub fn last_statistics(&self) -> Option<&Sample> {
        self.has_statistics.then_some(&self.last_statistics)
    }

    /// Add the state now to the running statistics.
    fn record(&mut self, model: &Model) {
        let s = self.state(model);
        let st = &mut self.stats;
        st.elevation.add(s.elevation_m);
        for (r, x) in st.motion.iter_mut().zip(s.motion) {
            r.add(x);
        }
        for (r, f) in st
            .contact_force
            .iter_mut()
            .zip(s.contact_force_n)
            .take(model.n_contacts)
        {
            r.add(f);
        }
        for (r, l) in st.cut_loads.iter_mut().zip(s.cut_loads).take(model.n_cuts) {
            r[0].add(l[0]);
            r[1].add(l[1]);
        }
        (self.last_statistics, self.has_statistics) = (s, true);
    }

    /// The state now: time, elevation, motions, contact forces and the cuts' loads.
    fn state(&mut self, model: &Model) -> Sample {
        let t = self.time_s();
        let cs = self.contact_forces(model, &self.x, &self.v, None);
        let mut s = Sample {
            time_s: t,
            elevation_m: self.elevation(model),
            motion: self.x,
            ..Sample::default()
        };
        for c in 0..model.n_contacts.min(MAX_CONTACTS) {
            s.contact_force_n[c] = cs.total[c];
            s.contact_horizontal_n[c] = libm::hypot(cs.at_base[c][0], cs.at_base[c][1]);
            s.open_springs[c] = cs.closed[c].iter().filter(|&&b| !b).count() as u32;
        }
        let r = self.ramp(t);
        let waves = self.forcing.at(model, self.steps);
        for (ci, (q_out, cut)) in s
            .cut_loads
            .iter_mut()
            .zip(&model.cuts)
            .enumerate()
            .take(model.n_cuts)
        {
            for (q, o) in q_out.iter_mut().enumerate() {
                let mut l = r * waves.get(7 + 2 * ci + q).copied().unwrap_or(0.0);
                for j in 0..6 {
                    l += cut.stiffness[q][j] * self.x[j] + cut.inertia[q][j] * self.a[j];
                    l += cut.damping[q][j] * self.v[j];
                    l += Planes1::of(&cut.memory[q][j], model.poles.n).dot(&self.z, j);
                }
                for (c, f) in cs.at_base.iter().enumerate().take(model.n_contacts) {
                    for (d, fd) in f.iter().enumerate() {
                        l += cut.contact[q][c][d] * fd;
                    }
                }
                *o = l;
            }
        }
        s
    }
}

/// Per velocity, the memory's states: real and imaginary parts of z_k in fixed-length rows
/// (poles beyond the model's are zero and stay zero).
#[derive(Debug, Clone, Copy)]
struct Planes {
    re: [[f64; MAX_POLES]; 6],
    im: [[f64; MAX_POLES]; 6],
}

impl Planes {
    const ZERO: Planes = Planes {
        re: [[0.0; MAX_POLES]; 6],
        im: [[0.0; MAX_POLES]; 6],
    };
}

/// One complex number per pole, real and imaginary parts apart (zero beyond `n`).
#[derive(Debug, Clone, Copy)]
struct Planes1 {
    re: [f64; MAX_POLES],
    im: [f64; MAX_POLES],
}

impl Planes1 {
    const ZERO: Planes1 = Planes1 {
        re: [0.0; MAX_POLES],
        im: [0.0; MAX_POLES],
    };

    fn of(c: &[C64; MAX_POLES], n: usize) -> Planes1 {
        let mut p = Planes1::ZERO;
        p.set(c, n);
        p
    }

    /// The first `n` of `c`, zeros beyond.
    fn set(&mut self, c: &[C64; MAX_POLES], n: usize) {
        *self = Planes1::ZERO;
        for (k, v) in c.iter().enumerate().take(n) {
            self.re[k] = v.re;
            self.im[k] = v.im;
        }
    }

    /// Σ_k Re(c_k z_k) with the states of velocity `j`.
    fn dot(&self, z: &Planes, j: usize) -> f64 {
        let (zr, zi) = (&z.re[j % 6], &z.im[j % 6]);
        let mut s = 0.0;
        for k in 0..MAX_POLES {
            s += self.re[k] * zr[k] - self.im[k] * zi[k];
        }
        s
    }
}

/// The contact's tangent stiffness and damping about R, being summed.
type Tangent<'t> = (&'t mut [[f64; 6]; 6], &'t mut [[f64; 6]; 6]);

/// One spring's impact in progress.
#[derive(Debug, Clone, Copy, Default)]
struct Impact {
    active: bool,
    risen: bool,
    peak: f64,
    impulse: f64,
}

impl Impact {
    const ZERO: Impact = Impact {
        active: false,
        risen: false,
        peak: 0.0,
        impulse: 0.0,
    };
}

/// The contacts at one motion.
#[derive(Debug, Clone, Copy, Default)]
struct ContactState {
    force: [f64; 6],
    at_base: [[f64; 6]; MAX_CONTACTS],
    total: [f64; MAX_CONTACTS],
    closed: [[bool; MAX_SPRINGS]; MAX_CONTACTS],
    spring: [[f64; MAX_SPRINGS]; MAX_CONTACTS],
    slip: [[f64; 2]; MAX_CONTACTS],
    sliding: [bool; MAX_CONTACTS],
}

impl ContactState {
    fn any_sliding(&self, model: &Model) -> bool {
        self.sliding.iter().take(model.n_contacts).any(|&s| s)
    }
}

/// One contact's horizontal force at its base.
struct Horizontal {
    force: [f64; 3],
    sliding: bool,
    slip: [f64; 2],
}

/// The horizontal springs' tangent about R (sticking: their stiffness and dashpots; sliding:
/// the dashpots' part only, the force held at the limit).
fn add_horizontal_tangent(
    row: &ContactRow,
    h: &Horizontal,
    k: &mut [[f64; 6]; 6],
    d: &mut [[f64; 6]; 6],
) {
    let b = row.base;
    // Rows of the base's horizontal motion in the motion at R: u, v, yaw.
    let t = [
        [1.0, 0.0, 0.0, 0.0, b.z, -b.y],
        [0.0, 1.0, 0.0, -b.z, 0.0, b.x],
        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
    ];
    // The generalised force of a unit base force in each direction.
    let g = [
        generalised(b, [1.0, 0.0, 0.0], 0.0, (0.0, 0.0)),
        generalised(b, [0.0, 1.0, 0.0], 0.0, (0.0, 0.0)),
        generalised(b, [0.0, 0.0, 1.0], 0.0, (0.0, 0.0)),
    ];
    for m in 0..3 {
        let sliding = h.sliding && m < 2;
        let (ks, cs) = (
            if sliding {
                0.0
            } else {
                row.horizontal_stiffness[m]
            },
            if sliding {
                0.0
            } else {
                row.horizontal_dashpot[m]
            },
        );
        for i in 0..6 {
            for j in 0..6 {
                k[i][j] += ks * g[m][i] * t[m][j];
                d[i][j] += cs * g[m][i] * t[m][j];
            }
        }
    }
}

/// The wave sums, evaluated every `substeps` steps ([`WAVE_EVALUATIONS_PER_PERIOD`]) and
/// interpolated between.
struct Forcing {
    /// The components' phasors e^{iω_n T} at the newest evaluation time T.
    phasor: [C64; MAX_COMPONENTS],
    /// Their turn over one evaluation interval.
    turn: [C64; MAX_COMPONENTS],
    /// The evaluation interval, s, and in steps.
    interval: f64,
    substeps: u64,
    /// The newest evaluation's index k (time (k − 1) H: the ring starts one interval
    /// before t = 0).
    newest: u64,
    /// The sums at evaluations newest − 3 … newest.
    ring: [[f64; WAVE_CHANNELS]; 4],
}

impl Forcing {
    const ZERO: Forcing = Forcing {
        phasor: [C64::new(0.0, 0.0); MAX_COMPONENTS],
        turn: [C64::new(0.0, 0.0); MAX_COMPONENTS],
        interval: 0.0,
        substeps: 0,
        newest: 0,
        ring: [[0.0; WAVE_CHANNELS]; 4],
    };

    /// The sums of `model`'s sea for steps of `step_s` from t = 0, written in place.
    fn reset(&mut self, model: &Model, step_s: f64) {
        let top = model.sea.top_frequency();
        let per_wave = if top > 0.0 {
            2.0 * core::f64::consts::PI / top / WAVE_EVALUATIONS_PER_PERIOD / step_s
        } else {
            1.0
        };
        let substeps = if per_wave >= 1.0 { per_wave as u64 } else { 1 };
        let interval = step_s * substeps as f64;
        let f = self;
        f.phasor = [C64::new(1.0, 0.0); MAX_COMPONENTS];
        f.turn = [C64::new(1.0, 0.0); MAX_COMPONENTS];
        (f.interval, f.substeps, f.newest) = (interval, substeps, 0);
        f.ring = [[0.0; WAVE_CHANNELS]; 4];
        for (t, w) in f.turn.iter_mut().zip(&model.sea.omega).take(model.sea.n) {
            *t = C64::new(libm::cos(w * interval), libm::sin(w * interval));
        }
        // Evaluations at t = −H, 0, H, 2H (indices 0 … 3).
        for k in 0..4 {
            f.newest = k;
            f.set_phasors(model);
            f.push(model);
        }
    }

    fn set_phasors(&mut self, model: &Model) {
        let t = (self.newest as f64 - 1.0) * self.interval;
        for (p, w) in self
            .phasor
            .iter_mut()
            .zip(&model.sea.omega)
            .take(model.sea.n)
        {
            *p = C64::new(libm::cos(w * t), libm::sin(w * t));
        }
    }

    /// Evaluate the sums at the newest time into the ring.
    fn push(&mut self, model: &Model) {
        let mut v = [0.0; WAVE_CHANNELS];
        let n = model.sea.n;
        for (i, p) in self.phasor.iter().enumerate().take(n) {
            let re = |c: C64| c.re * p.re - c.im * p.im;
            let x = &model.excitation[i % MAX_COMPONENTS];
            for (o, c) in v.iter_mut().zip(x) {
                *o += re(*c);
            }
            v[6] += re(model.elevation[i % MAX_COMPONENTS]);
        }
        for (ci, cut) in model.cuts.iter().enumerate().take(model.n_cuts) {
            for q in 0..2 {
                if let Some(o) = v.get_mut(7 + 2 * ci + q) {
                    *o = self
                        .phasor
                        .iter()
                        .zip(&cut.wave[q])
                        .take(n)
                        .map(|(p, c)| c.re * p.re - c.im * p.im)
                        .sum();
                }
            }
        }
        self.ring.rotate_left(1);
        self.ring[3] = v;
    }

    /// The sums at step `n` (steps never go back).
    fn at(&mut self, model: &Model, n: u64) -> [f64; WAVE_CHANNELS] {
        let per = self.substeps.max(1);
        let k = n / per;
        // Step n lies in [k H, (k + 1) H]: evaluations k − 1 … k + 2 are indices k … k + 3.
        while self.newest < k + 3 {
            self.newest += 1;
            if self.newest % PHASOR_REFRESH == 0 {
                self.set_phasors(model);
            } else {
                for (p, t) in self.phasor.iter_mut().zip(&self.turn).take(model.sea.n) {
                    *p *= *t;
                }
            }
            self.push(model);
        }
        let u = (n % per) as f64 / per as f64;
        let [p0, p1, p2, p3] = &self.ring;
        core::array::from_fn(|c| {
            let (a, b, cc, d) = (p0[c], p1[c], p2[c], p3[c]);
            // Catmull–Rom between b (u = 0) and cc (u = 1).
            0.5 * (2.0 * b
                + (cc - a) * u
                + (2.0 * a - 5.0 * b + 4.0 * cc - d) * u * u
                + (3.0 * b - a - 3.0 * cc + d) * u * u * u)
        })
    }
}

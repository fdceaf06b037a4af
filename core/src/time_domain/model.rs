//! Building the time-domain model of a condition from its frequency-domain hydrodynamics
//! (docs/time-domain.md §2–6): the infinite-frequency added mass, the memory fitted to the
//! damping on the kernel grid, the contact rows, the sea's exciting forces, the sectional
//! load operators of the cuts, and the linear prediction of the same sea with the same
//! contact (the frequency domain the simulation must reproduce where it is linear).

use super::contact::ContactRow;
use super::memory::{
    kernel, transform, FitWorkspace, KernelGrid, Poles, StepFactors, MAX_KERNEL_FREQUENCIES,
    MAX_POLES,
};
use super::sea::{Sea, MAX_COMPONENTS};
use crate::dynamics::{
    hydrodynamics_sweep_recorded, infinite_frequency_added_mass, mass_matrix, restoring, Condition,
    Hydrodynamics, Response, StripRecord, SweepRecord, Workspace, MAX_CONTACTS,
};
use crate::error::{finite, positive, Error, Field, Result};
use crate::hull::MAX_STATIONS;
use crate::kinematics::{impedance_about, point_motion};
use crate::linalg::{Lu6, Mat6, Vec6, C64, MAT6_ZERO, VEC6_ZERO};
use crate::loading::Loading;
use crate::wave_loads::{sectional_loads_recorded, SectionalLoads};
use core::f64::consts::PI;

/// Capacity: the stations whose vertical shear and bending moment are followed.
pub const MAX_CUTS: usize = 8;
/// Most frequencies of one building sweep: a whole grid or a whole sea, so each section is
/// prepared once per sweep.
const MAX_SWEPT: usize = if MAX_KERNEL_FREQUENCIES > MAX_COMPONENTS {
    MAX_KERNEL_FREQUENCIES
} else {
    MAX_COMPONENTS
};
/// Load cases per frequency of the operator sweeps: six unit motions, then a unit force in
/// each of the six directions of each contact.
const CASES: usize = 6 + 6 * MAX_CONTACTS;
/// Frequencies of the passivity check, 10⁻³ … 10³ rad/s (geometric).
const PASSIVITY_CHECKS: usize = 1200;
/// Steps per shortest natural period of the default step.
pub const STEPS_PER_CONTACT_PERIOD: f64 = 20.0;
/// Steps per shortest wave period of the default step.
pub const STEPS_PER_WAVE: f64 = 40.0;
/// The largest coupling damping, relative to √(B_ii B_jj), that counts as none.
pub const NEGLIGIBLE_COUPLING: f64 = 1e-9;
/// The lowest pole's frequency relative to the grid's top.
pub const POLE_LOWEST_OF_GRID: f64 = 0.04;
/// Memory channels: the 6×6 damping, then per cut the shear's and the moment's six columns.
pub const CHANNELS: usize = 36 + 12 * MAX_CUTS;

/// What the simulation of one condition is built from.
#[derive(Debug, Clone, Copy)]
pub struct Setup<'a> {
    /// The condition (its contacts become rows of springs).
    pub cond: &'a Condition<'a>,
    /// The loading whose mass the sectional loads carry.
    pub loading: &'a Loading,
    /// Wave heading, rad (hydrodynamics.md §0: π = head seas).
    pub heading_rad: f64,
    /// The sea (irregular or one regular wave).
    pub sea: &'a Sea,
    /// The stations (indices into the hull) whose vertical shear and moment are followed.
    pub cuts: &'a [usize],
    /// Height above the baseline of the axis the moments are taken about, m.
    pub axis_z_m: f64,
    /// The kernel grid: the damping is computed on it up to its highest frequency.
    pub grid: KernelGrid,
    /// Poles of the memory model (2 … [`MAX_POLES`]).
    pub poles: usize,
    /// Coulomb friction coefficient of every contact base (0: no sliding).
    pub friction: f64,
    /// The design frequency the contact dashpots are taken at, rad/s (0: the sea's
    /// energy-weighted mean frequency).
    pub omega_design: f64,
}

/// The linear operator of one cut: vertical shear (0) and bending moment (1) as
/// L_C x + L_M∞ ẍ + memory + wave + Σ L_c f_contact (docs/time-domain.md §6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cut {
    /// Hull station index.
    pub station: usize,
    /// Its x in the hull datum, m.
    pub x_m: f64,
    /// Per motion mode, the load per unit displacement (restoring and static levers).
    pub stiffness: [[f64; 6]; 2],
    /// Per motion mode, the load per unit acceleration at the infinite frequency.
    pub inertia: [[f64; 6]; 2],
    /// Per motion mode, the load per unit velocity of the condition's extra damping, which
    /// acts at R (hydrodynamics.md §4.1).
    pub damping: [[f64; 6]; 2],
    /// Per contact and direction of its dynamic force at the base, the load per unit force.
    pub contact: [[[f64; 6]; MAX_CONTACTS]; 2],
    /// Memory residues per mode.
    pub memory: [[[C64; MAX_POLES]; 6]; 2],
    /// The sea's wave load of each component (a_n e^{iε_n} times the load per unit
    /// amplitude with the ship held still).
    pub wave: [[C64; MAX_COMPONENTS]; 2],
    /// The linear prediction per component (the load's complex amplitude).
    pub linear: [[C64; MAX_COMPONENTS]; 2],
}

impl Cut {
    const ZERO: Cut = Cut {
        station: 0,
        x_m: 0.0,
        stiffness: [[0.0; 6]; 2],
        inertia: [[0.0; 6]; 2],
        damping: [[0.0; 6]; 2],
        contact: [[[0.0; 6]; MAX_CONTACTS]; 2],
        memory: [[[C64::new(0.0, 0.0); MAX_POLES]; 6]; 2],
        wave: [[C64::new(0.0, 0.0); MAX_COMPONENTS]; 2],
        linear: [[C64::new(0.0, 0.0); MAX_COMPONENTS]; 2],
    };
}

/// How well the memory reproduces the frequency domain.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FitReport {
    /// The worst RMS error of the fitted damping on the grid relative to its peak, over the
    /// channels of modes 2–6 whose peak is at least 10⁻³ of √(peak_ii peak_jj).
    pub kernel_error: f64,
    /// Ogilvie's rebuild of A(ω) from the fitted K(t) and A∞ against the computed A(ω), over
    /// the band (the sea's, or up to 3/4 of the grid's top): the worst |ΔA_ij| relative to
    /// √(max|A_ii| max|A_jj|), modes 2–6 (surge has no causal pair: see `surge_added_mass`).
    pub added_mass_error: f64,
    /// The same for B(ω).
    pub damping_error: f64,
    /// The mode pair (i, j) of the worst added-mass error.
    pub worst_added_mass: (usize, usize),
    /// The mode pair of the worst damping error.
    pub worst_damping: (usize, usize),
    /// B(ω_N)/max B over the grid on each diagonal: how much damping is left at the top
    /// of the grid, beyond which the model's own decay (like ω⁻²) stands for it.
    pub tail: [f64; 6],
    /// K_ii(0) of the fitted model on each diagonal.
    pub kernel_at_zero: [f64; 6],
    /// The dashpot added on each diagonal so that the fitted damping is nowhere negative
    /// (N·s/m, N·m·s): the largest negative B_ii of the model from 10⁻³ to 10³ rad/s.
    pub passivity_dashpot: [f64; 6],
    /// Surge: Söding's constant A11 and the Haskind B11(ω) are not a causal pair (a constant
    /// added mass has no damping), so surge keeps Söding's A11 and takes B11 at the design
    /// frequency as a dashpot, N·s/m (docs/time-domain.md §3).
    pub surge_dashpot: f64,
}

/// The time-domain model of one condition in one sea. Caller-owned (about 280 kB): build it
/// with [`Model::build`].
pub struct Model {
    /// M + A∞ about R.
    pub mass: [[f64; 6]; 6],
    /// The infinite-frequency added mass A∞.
    pub added_mass_infinite: [[f64; 6]; 6],
    /// Hydrostatic and gravity restoring C about R (hydrodynamics.md §4).
    pub stiffness: [[f64; 6]; 6],
    /// Constant viscous damping (roll: ζ of critical with A44∞ and the rows' roll stiffness).
    pub damping: [[f64; 6]; 6],
    /// The memory's poles.
    pub poles: Poles,
    /// The 6×6 memory residues.
    pub memory: [[[C64; MAX_POLES]; 6]; 6],
    /// The memory pairs the model keeps: a pair whose damping never exceeds
    /// [`NEGLIGIBLE_COUPLING`] of √(B_ii B_jj) over the grid (the round-off of a coupling
    /// that symmetry makes zero) is left out.
    pub memory_used: [[bool; 6]; 6],
    /// The contact rows.
    pub contacts: [ContactRow; MAX_CONTACTS],
    /// Contact rows used.
    pub n_contacts: usize,
    /// The sea.
    pub sea: Sea,
    /// Per component, its complex amplitude at R: a_n e^{iε_n}.
    pub elevation: [C64; MAX_COMPONENTS],
    /// Per component, its exciting force at R: X(ω_n) a_n e^{iε_n}.
    pub excitation: [Vec6; MAX_COMPONENTS],
    /// Per component, the linear prediction of the motions at R (complex amplitudes).
    pub linear_motion: [Vec6; MAX_COMPONENTS],
    /// Per component and contact, the linear prediction of the contact's dynamic force and
    /// moment at its base.
    pub linear_contact: [[Vec6; MAX_CONTACTS]; MAX_COMPONENTS],
    /// The cuts.
    pub cuts: [Cut; MAX_CUTS],
    /// Cuts used.
    pub n_cuts: usize,
    /// The fit's figures.
    pub fit: FitReport,
    /// The shortest natural period of the restrained modes, s (the stiffest contact sets
    /// it), from the diagonal of M + A∞ and C + the rows' stiffness.
    pub shortest_period_s: f64,
}

/// The linear prediction of lift-off of one contact.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LiftOffPrediction {
    /// The spring whose dynamic force is largest against its preload.
    pub spring: usize,
    /// Its RMS dynamic force over its preload (a regular wave: amplitude/√2 over preload).
    pub rms_over_preload: f64,
    /// Rice's expected number of openings of that spring over the duration (the patch
    /// lifts off at least as often).
    pub expected_lift_offs: f64,
    /// The patch's dynamic vertical force, RMS over the static reaction.
    pub patch_rms_over_reaction: f64,
    /// Rice's expected number of times the patch's dynamic force falls below −R (the whole
    /// reaction lost: the ship would be clear of the ground if the contact were linear).
    pub patch_expected: f64,
}

/// The model's building scratch. Caller-owned (about 3 MB).
pub struct BuildWorkspace {
    record: Record,
    ops: Operators,
    infinite: [StripRecord; MAX_STATIONS],
    channels: [[f64; MAX_KERNEL_FREQUENCIES]; CHANNELS],
    added: [[[f64; 6]; 6]; MAX_KERNEL_FREQUENCIES],
    fit: FitWorkspace,
    /// One component's sectional wave forces per station (kept off the stack).
    wave: [[C64; 4]; MAX_STATIONS],
}

/// A recorded sweep of up to [`MAX_SWEPT`] frequencies, station-major.
struct Record {
    strips: [StripRecord; MAX_STATIONS * MAX_SWEPT],
    forces: [[C64; 4]; MAX_STATIONS * MAX_SWEPT],
    hydro: [Hydrodynamics; MAX_SWEPT],
}

/// The unit load cases of up to two frequencies.
struct Operators {
    strips: [StripRecord; MAX_STATIONS * 2],
    forces: [[C64; 4]; MAX_STATIONS * 2 * (CASES + 1)],
    hydro: [Hydrodynamics; 2 * (CASES + 1)],
    responses: [Response; 2 * (CASES + 1)],
    loads: [SectionalLoads; 2 * (CASES + 1)],
}

impl Model {
    /// Build the model of `setup` (docs/time-domain.md): `ws` the wave stage's workspace,
    /// `scratch` the building scratch. Every input is checked, naming the field.
    pub fn build(
        &mut self,
        setup: &Setup,
        ws: &mut Workspace,
        scratch: &mut BuildWorkspace,
    ) -> Result<()> {
        let cond = setup.cond;
        validate(setup)?;
        let n_st = cond.hull.stations().len();
        // Infinite frequency: A∞ and the per-station sections for the load operators.
        let infinite = scratch
            .infinite
            .get_mut(..n_st)
            .ok_or(Error::invalid(Field::Count, n_st as f64))?;
        let a_inf = infinite_frequency_added_mass(cond, ws, infinite)?;
        let m = mass_matrix(cond);
        let c = restoring(cond)?;
        self.added_mass_infinite = a_inf;
        for i in 0..6 {
            for j in 0..6 {
                self.mass[i][j] = m[i][j] + a_inf[i][j];
            }
        }
        self.stiffness = c;
        let extra = &cond.extra;
        if !extra.is_none() {
            for i in 0..6 {
                for j in 0..6 {
                    self.stiffness[i][j] += extra.stiffness[i][j];
                }
            }
        }
        let omega_design = design_frequency(setup);
        self.n_contacts = cond.contacts.len().min(MAX_CONTACTS);
        for (row, contact) in self.contacts.iter_mut().zip(cond.contacts) {
            *row = ContactRow::new(
                cond,
                contact,
                omega_design,
                check_band(setup),
                setup.friction,
            )?;
        }
        self.damping = extra.damping;
        let zeta = cond.roll_damping_fraction;
        if zeta > 0.0 {
            let k44 = self.stiffness[3][3] + self.row_stiffness()[3][3];
            let inertia = self.mass[3][3];
            if !(k44 > 0.0 && inertia > 0.0) {
                return Err(Error::invalid(Field::RollDamping, k44));
            }
            self.damping[3][3] += 2.0 * zeta * libm::sqrt(inertia * k44);
        }
        self.shortest_period_s = self.shortest_period();
        self.n_cuts = setup.cuts.len();
        for (cut, &station) in self.cuts.iter_mut().zip(setup.cuts) {
            *cut = Cut::ZERO;
            cut.station = station;
            cut.x_m = cond.hull.stations().get(station).copied().unwrap_or(0.0);
        }
        self.static_operators(setup, scratch)?;
        self.kernel_channels(setup, ws, scratch)?;
        self.fit_memory(setup, scratch)?;
        self.sea = *setup.sea;
        self.components(setup, ws, scratch)
    }

    /// The linear prediction's standard deviation of a channel whose complex amplitude in
    /// component n is `amplitude(n)`: √(Σ|c_n|²/2) (each component a harmonic of its own
    /// frequency; a regular wave: amplitude/√2).
    pub fn linear_std_dev(&self, amplitude: impl Fn(usize) -> C64) -> f64 {
        let n = self.sea.n.min(MAX_COMPONENTS);
        let s: f64 = (0..n).map(|i| amplitude(i).norm_sqr()).sum();
        libm::sqrt(0.5 * s)
    }

    /// The rows' linear stiffness about R (every spring closed).
    pub fn row_stiffness(&self) -> [[f64; 6]; 6] {
        let k = self.row_impedance(0.0);
        core::array::from_fn(|i| core::array::from_fn(|j| k[i][j].re))
    }

    /// The rows' linear impedance about R at ω.
    pub fn row_impedance(&self, omega: f64) -> Mat6 {
        let mut total = MAT6_ZERO;
        for row in self.contacts.iter().take(self.n_contacts) {
            let k = impedance_about(&row.linear_impedance_at_base(omega), row.base);
            for (t, v) in total.iter_mut().flatten().zip(k.iter().flatten()) {
                *t += *v;
            }
        }
        total
    }

    /// The shortest natural period of the diagonal modes restrained by C and the rows.
    fn shortest_period(&self) -> f64 {
        let k = self.row_stiffness();
        let mut shortest = f64::INFINITY;
        for i in 0..6 {
            let stiff = self.stiffness[i][i] + k[i][i];
            if stiff > 0.0 && self.mass[i][i] > 0.0 {
                shortest = shortest.min(2.0 * PI * libm::sqrt(self.mass[i][i] / stiff));
            }
        }
        shortest
    }

    /// The cut operators that do not depend on the frequency: L_C and L_M∞ from the loads of
    /// unit motions on the infinite-frequency sections at ω = 1 and 2 rad/s
    /// (L(ω) = −ω² L_M∞ + L_C), and the contact operator from unit contact forces.
    fn static_operators(&mut self, setup: &Setup, s: &mut BuildWorkspace) -> Result<()> {
        if self.n_cuts == 0 {
            return Ok(());
        }
        let cond = setup.cond;
        let n_st = cond.hull.stations().len();
        let omegas = [1.0, 2.0];
        let mut hydro = Hydrodynamics::ZERO;
        hydro.added_mass = self.added_mass_infinite;
        for i in 0..n_st {
            for io in 0..omegas.len() {
                if let (Some(dst), Some(src)) = (
                    s.ops.strips.get_mut(i * omegas.len() + io),
                    s.infinite.get(i),
                ) {
                    *dst = *src;
                }
            }
        }
        // With the extra damping: its load at R is the only imaginary part here (real unit
        // motions, infinite-frequency sections without damping), iω times the load per unit
        // velocity.
        let with_damping = loads_condition(cond, true);
        let loads = unit_loads(setup, &with_damping, &omegas, &hydro, None, &mut s.ops)?;
        for cut in self.cuts.iter_mut().take(self.n_cuts) {
            for q in 0..2 {
                for j in 0..6 {
                    let l1 = load_of(loads, CASES, 0, j, q, cut.station);
                    let l2 = load_of(loads, CASES, 1, j, q, cut.station).re;
                    let lm = (l1.re - l2) / 3.0;
                    cut.inertia[q][j] = lm;
                    cut.stiffness[q][j] = l1.re + lm;
                    cut.damping[q][j] = l1.im / omegas[0];
                }
                for (ci, row) in cut.contact[q].iter_mut().enumerate() {
                    for (d, v) in row.iter_mut().enumerate() {
                        *v = load_of(loads, CASES, 0, 6 + 6 * ci + d, q, cut.station).re;
                    }
                }
            }
        }
        Ok(())
    }

    /// Sweep the kernel grid: the 6×6 damping and added mass, and the cuts' damping
    /// columns Im L(ω)/ω from the loads of unit motions.
    fn kernel_channels(
        &mut self,
        setup: &Setup,
        ws: &mut Workspace,
        s: &mut BuildWorkspace,
    ) -> Result<()> {
        let grid = setup.grid;
        let n = grid.n.min(MAX_SWEPT);
        let mut omegas = [0.0; MAX_SWEPT];
        for (k, w) in omegas.iter_mut().enumerate().take(n) {
            *w = grid.omega(k);
        }
        let omegas = omegas.get(..n).unwrap_or(&[]);
        sweep(setup, omegas, ws, &mut s.record)?;
        for (k, &w) in omegas.iter().enumerate() {
            let h = s
                .record
                .hydro
                .get(k)
                .copied()
                .unwrap_or(Hydrodynamics::ZERO);
            for i in 0..6 {
                for j in 0..6 {
                    if let Some(v) = s.channels.get_mut(6 * i + j).and_then(|c| c.get_mut(k)) {
                        *v = h.damping[i][j];
                    }
                    if let Some(a) = s.added.get_mut(k) {
                        a[i][j] = h.added_mass[i][j];
                    }
                }
            }
            if self.n_cuts == 0 {
                continue;
            }
            s.ops
                .take_strips(&s.record, omegas.len(), k, n_stations(setup));
            // The memory's channels: without the constant extra damping, which the cuts carry
            // on their own (`Cut::damping`).
            let quiet = loads_condition(setup.cond, false);
            let loads = unit_loads(setup, &quiet, &[w], &h, None, &mut s.ops)?;
            for (ci, cut) in self.cuts.iter().enumerate().take(self.n_cuts) {
                for q in 0..2 {
                    for j in 0..6 {
                        let l = load_of(loads, CASES, 0, j, q, cut.station);
                        let ch = 36 + 12 * ci + 6 * q + j;
                        if let Some(v) = s.channels.get_mut(ch).and_then(|c| c.get_mut(k)) {
                            *v = l.im / w;
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// Fit every channel with the same poles and check the 6×6 fit by Ogilvie's relations.
    fn fit_memory(&mut self, setup: &Setup, s: &mut BuildWorkspace) -> Result<()> {
        let grid = setup.grid;
        let lo = (POLE_LOWEST_OF_GRID * grid.omega_max()).max(grid.step_rad_s);
        self.poles = Poles::spread(lo, grid.omega_max(), setup.poles)?;
        s.fit.prepare(&grid, &self.poles)?;
        // (validated: the grid fits the channels)
        let n = grid.n.min(MAX_KERNEL_FREQUENCIES);
        let mut fit = FitReport::default();
        let mut peaks = [[0.0f64; 6]; 6];
        for i in 0..6 {
            for j in 0..6 {
                let ch = s.channels.get(6 * i + j).map_or(&[][..], |c| &c[..n]);
                peaks[i][j] = ch.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            }
        }
        for i in 0..6 {
            for j in 0..6 {
                let ch = s.channels.get(6 * i + j).map_or(&[][..], |c| &c[..n]);
                let used =
                    peaks[i][j] > NEGLIGIBLE_COUPLING * libm::sqrt(peaks[i][i] * peaks[j][j]);
                self.memory_used[i][j] = used;
                let err = s.fit.fit(&self.poles, ch, &mut self.memory[i][j]);
                if !used {
                    self.memory[i][j] = [C64::new(0.0, 0.0); MAX_POLES];
                }
                if i > 0 && j > 0 && peaks[i][j] >= 1e-3 * libm::sqrt(peaks[i][i] * peaks[j][j]) {
                    fit.kernel_error = fit.kernel_error.max(err);
                }
            }
            let d = s.channels.get(7 * i).map_or(&[][..], |c| &c[..n]);
            fit.tail[i] = if peaks[i][i] > 0.0 {
                d.last().copied().unwrap_or(0.0).abs() / peaks[i][i]
            } else {
                0.0
            };
            fit.kernel_at_zero[i] = kernel(&self.poles, &self.memory[i][i], 0.0);
        }
        for (ci, cut) in self.cuts.iter_mut().enumerate().take(self.n_cuts) {
            for q in 0..2 {
                for j in 0..6 {
                    let ch = 36 + 12 * ci + 6 * q + j;
                    let r = s.channels.get(ch).map_or(&[][..], |c| &c[..n]);
                    s.fit.fit(&self.poles, r, &mut cut.memory[q][j]);
                }
            }
        }
        self.surge_dashpot(setup, s, &mut fit);
        self.passivity(&mut fit);
        self.ogilvie(setup, s, &mut fit);
        self.fit = fit;
        Ok(())
    }

    /// A fitted memory may dip below zero damping where it has nothing to fit (beyond the
    /// grid, near ω = 0): a dashpot of the largest dip on each diagonal keeps the model from
    /// creating energy (docs/time-domain.md §3).
    fn passivity(&mut self, fit: &mut FitReport) {
        for i in 0..6 {
            let mut least = 0.0f64;
            for k in 0..PASSIVITY_CHECKS {
                let w = 1e-3 * libm::pow(1e6, k as f64 / (PASSIVITY_CHECKS - 1) as f64);
                least = least.min(transform(&self.poles, &self.memory[i][i], w).re);
            }
            fit.passivity_dashpot[i] = -least;
            self.damping[i][i] += -least;
        }
    }

    /// Surge as a constant added mass and dashpot: Söding's A11 (hydrodynamics.md §3) and the
    /// Haskind B11 at the design frequency (see [`FitReport::surge_dashpot`]).
    fn surge_dashpot(&mut self, setup: &Setup, s: &BuildWorkspace, fit: &mut FitReport) {
        let grid = setup.grid;
        let w_d = design_frequency(setup);
        // B11 on the grid, linear between its frequencies.
        let b = s
            .channels
            .first()
            .map_or(&[][..], |c| &c[..grid.n.min(c.len())]);
        let x = w_d / grid.step_rad_s - 1.0;
        let i = (x.max(0.0) as usize).min(b.len().saturating_sub(2));
        let t = (x - i as f64).clamp(0.0, 1.0);
        let b11 = match (b.get(i), b.get(i + 1)) {
            (Some(lo), Some(hi)) => lo + t * (hi - lo),
            (Some(lo), None) => *lo,
            _ => 0.0,
        };
        self.memory[0][0] = [C64::new(0.0, 0.0); MAX_POLES];
        self.memory_used[0][0] = false;
        self.damping[0][0] += b11.max(0.0);
        fit.surge_dashpot = b11.max(0.0);
    }

    /// Ogilvie's relations on the fitted 6×6 memory against the computed A(ω), B(ω).
    fn ogilvie(&self, setup: &Setup, s: &BuildWorkspace, fit: &mut FitReport) {
        let grid = setup.grid;
        let (band_lo, band_hi) = check_band(setup);
        let mut scale_a = [0.0f64; 6];
        let mut scale_b = [0.0f64; 6];
        for k in 0..grid.n {
            let w = grid.omega(k);
            if w < band_lo || w > band_hi {
                continue;
            }
            for i in 0..6 {
                let a = s.added.get(k).map_or(0.0, |a| a[i][i]);
                let b = s
                    .channels
                    .get(7 * i)
                    .and_then(|c| c.get(k))
                    .copied()
                    .unwrap_or(0.0);
                scale_a[i] = scale_a[i].max(a.abs());
                scale_b[i] = scale_b[i].max(b.abs());
            }
        }
        for k in 0..grid.n {
            let w = grid.omega(k);
            if w < band_lo || w > band_hi {
                continue;
            }
            for i in 1..6 {
                for j in 1..6 {
                    let kh = transform(&self.poles, &self.memory[i][j], w);
                    let a_fit = self.added_mass_infinite[i][j] + kh.im / w;
                    let a = s.added.get(k).map_or(0.0, |a| a[i][j]);
                    let b = s
                        .channels
                        .get(6 * i + j)
                        .and_then(|c| c.get(k))
                        .copied()
                        .unwrap_or(0.0);
                    let sa = libm::sqrt(scale_a[i] * scale_a[j]);
                    let sb = libm::sqrt(scale_b[i] * scale_b[j]);
                    if sa > 0.0 {
                        let e = (a_fit - a).abs() / sa;
                        if e > fit.added_mass_error {
                            fit.added_mass_error = e;
                            fit.worst_added_mass = (i, j);
                        }
                    }
                    if sb > 0.0 {
                        let e = (kh.re - b).abs() / sb;
                        if e > fit.damping_error {
                            fit.damping_error = e;
                            fit.worst_damping = (i, j);
                        }
                    }
                }
            }
        }
    }

    /// The sea's components: the exciting force and the cuts' wave loads at each, and the
    /// linear prediction with the rows' impedance.
    fn components(
        &mut self,
        setup: &Setup,
        ws: &mut Workspace,
        s: &mut BuildWorkspace,
    ) -> Result<()> {
        let sea = self.sea;
        let omegas = sea.omega.get(..sea.n).unwrap_or(&[]);
        sweep(setup, omegas, ws, &mut s.record)?;
        let n_st = n_stations(setup);
        for (k, &w) in omegas.iter().enumerate() {
            let n = k % MAX_COMPONENTS;
            let h = s
                .record
                .hydro
                .get(k)
                .copied()
                .unwrap_or(Hydrodynamics::ZERO);
            let (a, e) = (sea.amplitude[n], sea.phase[n]);
            let amp = C64::new(a * libm::cos(e), a * libm::sin(e));
            let x = self.linear_solve(w, &h)?;
            let f_c = self.linear_contact_forces(w, &x);
            self.elevation[n] = amp;
            self.excitation[n] = core::array::from_fn(|i| h.exciting[i] * amp);
            self.linear_motion[n] = core::array::from_fn(|i| x[i] * amp);
            self.linear_contact[n] =
                core::array::from_fn(|c| core::array::from_fn(|d| f_c[c][d] * amp));
            if self.n_cuts == 0 {
                continue;
            }
            s.ops.take_strips(&s.record, omegas.len(), k, n_st);
            for (i, f) in s.wave.iter_mut().enumerate().take(n_st) {
                *f = s
                    .record
                    .forces
                    .get(i * omegas.len() + k)
                    .copied()
                    .unwrap_or_default();
            }
            let with_damping = loads_condition(setup.cond, true);
            let loads = unit_loads(setup, &with_damping, &[w], &h, Some(&s.wave), &mut s.ops)?;
            let cases = CASES + 1;
            for cut in self.cuts.iter_mut().take(self.n_cuts) {
                for q in 0..2 {
                    let wave = load_of(loads, cases, 0, CASES, q, cut.station);
                    let mut lin = wave;
                    for (j, xj) in x.iter().enumerate() {
                        lin += load_of(loads, cases, 0, j, q, cut.station) * *xj;
                    }
                    for (c, f) in f_c.iter().enumerate().take(self.n_contacts) {
                        for (d, fd) in f.iter().enumerate() {
                            lin += *fd * cut.contact[q][c][d];
                        }
                    }
                    cut.wave[q][n] = wave * amp;
                    cut.linear[q][n] = lin * amp;
                }
            }
        }
        Ok(())
    }

    /// The linear motion per unit amplitude at ω: [−ω²(M + A) + iω(B + D) + C + K_rows] x = X
    /// (hydrodynamics.md §4 with the rows for the soil).
    fn linear_solve(&self, w: f64, h: &Hydrodynamics) -> Result<Vec6> {
        let m = {
            let mut m = self.mass;
            for i in 0..6 {
                for j in 0..6 {
                    m[i][j] += h.added_mass[i][j] - self.added_mass_infinite[i][j];
                }
            }
            m
        };
        let k = self.row_impedance(w);
        let mut z = MAT6_ZERO;
        for i in 0..6 {
            for j in 0..6 {
                z[i][j] = C64::new(
                    -w * w * m[i][j] + self.stiffness[i][j],
                    w * (h.damping[i][j] + self.damping[i][j]),
                ) + k[i][j];
            }
        }
        let x = Lu6::factor(&z)?.solve(&h.exciting);
        crate::linalg::check_solution(&x)?;
        Ok(x)
    }

    /// Each row's dynamic force and moment at its base for the linear motion `x` at ω.
    fn linear_contact_forces(&self, w: f64, x: &Vec6) -> [Vec6; MAX_CONTACTS] {
        let mut out = [VEC6_ZERO; MAX_CONTACTS];
        for (o, row) in out
            .iter_mut()
            .zip(self.contacts.iter())
            .take(self.n_contacts)
        {
            let xb = point_motion(x, row.base);
            let k = row.linear_impedance_at_base(w);
            for (i, v) in o.iter_mut().enumerate() {
                *v = -(0..6).map(|j| k[i][j] * xb[j]).sum::<C64>();
            }
        }
        out
    }

    /// The default time step (docs/time-domain.md §7): a twentieth of the shortest natural
    /// period of the restrained modes (the stiffest contact), and at most a fortieth of the
    /// sea's shortest period.
    pub fn default_step_s(&self) -> f64 {
        let top = self.sea.top_frequency();
        let wave = if top > 0.0 {
            2.0 * PI / top / STEPS_PER_WAVE
        } else {
            f64::INFINITY
        };
        (self.shortest_period_s / STEPS_PER_CONTACT_PERIOD).min(wave)
    }

    /// The linear prediction of the dynamic force of spring `i` of contact `c` in component
    /// `n` of the sea (complex amplitude, N, compression positive):
    /// −(k + iωc) × the spring point's upward motion.
    pub fn spring_force(&self, c: usize, i: usize, n: usize) -> C64 {
        let (Some(row), Some(x)) = (self.contacts.get(c), self.linear_motion.get(n)) else {
            return C64::new(0.0, 0.0);
        };
        let Some(s) = row.springs.get(i) else {
            return C64::new(0.0, 0.0);
        };
        let w = self.sea.omega.get(n).copied().unwrap_or(0.0);
        let lift = x[2] + x[3] * s.y_m - x[4] * s.x_m;
        -lift * C64::new(s.stiffness, w * s.dashpot)
    }

    /// The linear prediction of lift-off for contact `c` over `duration_s` (docs/time-domain.md
    /// §5): per spring, the RMS σ and mean up-crossing rate ν₀ = σ'/(2πσ) of its dynamic
    /// force; the spring most likely to open (the largest σ/p); and Rice's expected number of
    /// times its dynamic force falls below −p (its preload), T ν₀ exp(−p²/2σ²).
    pub fn lift_off_prediction(&self, c: usize, duration_s: f64) -> LiftOffPrediction {
        let mut out = LiftOffPrediction::default();
        let Some(row) = self.contacts.get(c) else {
            return out;
        };
        // The whole patch: its dynamic vertical force against the static reaction.
        let (mut m0, mut m2) = (0.0, 0.0);
        for n in 0..self.sea.n.min(MAX_COMPONENTS) {
            let e = 0.5 * self.linear_contact[n][c % MAX_CONTACTS][2].norm_sqr();
            m0 += e;
            m2 += e * self.sea.omega[n] * self.sea.omega[n];
        }
        if m0 > 0.0 && row.static_reaction_n > 0.0 {
            let ratio = libm::sqrt(m0) / row.static_reaction_n;
            let rate = libm::sqrt(m2 / m0) / (2.0 * PI);
            out.patch_rms_over_reaction = ratio;
            out.patch_expected = duration_s * rate * libm::exp(-0.5 / (ratio * ratio));
        }
        for (i, s) in row.springs.iter().enumerate() {
            let (mut m0, mut m2) = (0.0, 0.0);
            for n in 0..self.sea.n.min(MAX_COMPONENTS) {
                let f = self.spring_force(c, i, n);
                let w = self.sea.omega[n];
                m0 += 0.5 * f.norm_sqr();
                m2 += 0.5 * f.norm_sqr() * w * w;
            }
            if m0 <= 0.0 || m0.is_nan() {
                continue;
            }
            let sigma = libm::sqrt(m0);
            let ratio = sigma / s.preload.max(f64::MIN_POSITIVE);
            let rate = libm::sqrt(m2 / m0) / (2.0 * PI);
            if ratio > out.rms_over_preload {
                out.rms_over_preload = ratio;
                out.spring = i;
                out.expected_lift_offs = duration_s * rate * libm::exp(-0.5 / (ratio * ratio));
            }
        }
        out
    }

    /// The step factors of the memory for the step `h`.
    pub fn step_factors(&self, h: f64) -> StepFactors {
        StepFactors::new(&self.poles, h)
    }
}

impl Operators {
    /// The strips of frequency `k` of a record of `nw` frequencies, for a one-frequency
    /// operator sweep.
    fn take_strips(&mut self, record: &Record, nw: usize, k: usize, n_st: usize) {
        for (i, dst) in self.strips.iter_mut().enumerate().take(n_st) {
            *dst = record.strips.get(i * nw + k).copied().unwrap_or_default();
        }
    }
}

fn n_stations(setup: &Setup) -> usize {
    setup.cond.hull.stations().len()
}

/// Every input of a setup.
fn validate(setup: &Setup) -> Result<()> {
    crate::dynamics::validate(setup.cond)?;
    setup.loading.validate(setup.cond.hull)?;
    finite(Field::Heading, setup.heading_rad)?;
    finite(Field::LoadAxis, setup.axis_z_m)?;
    crate::error::non_negative(Field::Friction, setup.friction)?;
    crate::error::non_negative(Field::Frequency, setup.omega_design)?;
    if setup.cuts.len() > MAX_CUTS {
        return Err(Error::invalid(Field::Count, setup.cuts.len() as f64));
    }
    let n = setup.cond.hull.stations().len();
    for (i, &c) in setup.cuts.iter().enumerate() {
        if c >= n {
            return Err(Error::invalid(Field::StationPosition, c as f64).at_index(i));
        }
    }
    if setup.cond.contacts.len() > MAX_CONTACTS {
        return Err(Error::invalid(
            Field::Count,
            setup.cond.contacts.len() as f64,
        ));
    }
    let sea = setup.sea;
    if sea.n == 0 || sea.n > MAX_COMPONENTS {
        return Err(Error::invalid(Field::Count, sea.n as f64));
    }
    for i in 0..sea.n {
        positive(Field::Frequency, sea.omega[i % MAX_COMPONENTS]).map_err(|e| e.at_index(i))?;
        finite(Field::WaveHeight, sea.amplitude[i % MAX_COMPONENTS]).map_err(|e| e.at_index(i))?;
        finite(Field::WaveHeight, sea.phase[i % MAX_COMPONENTS]).map_err(|e| e.at_index(i))?;
    }
    positive(Field::Frequency, setup.grid.step_rad_s)?;
    if setup.grid.n > MAX_KERNEL_FREQUENCIES || setup.grid.n < 2 {
        return Err(Error::invalid(Field::Count, setup.grid.n as f64));
    }
    Ok(())
}

/// The design frequency of the setup: its own, or the sea's mean.
fn design_frequency(setup: &Setup) -> f64 {
    if setup.omega_design > 0.0 {
        setup.omega_design
    } else {
        mean_frequency(setup.sea)
    }
}

/// The sea's energy-weighted mean frequency Σ a² ω / Σ a².
pub fn mean_frequency(sea: &Sea) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..sea.n.min(MAX_COMPONENTS) {
        let e = sea.amplitude[i] * sea.amplitude[i];
        num += e * sea.omega[i];
        den += e;
    }
    if den > 0.0 {
        num / den
    } else {
        sea.omega[0]
    }
}

/// The band Ogilvie's check is taken over: the sea's band within the grid; a regular wave
/// of frequency ω: an octave either side of it, ω/2 … 2ω, within 3/4 of the grid's top
/// (docs/time-domain.md §3: where deep water's 2-D added mass grows without bound as
/// ω → 0, no fit of finite order follows it, and no wave of the record excites it).
fn check_band(setup: &Setup) -> (f64, f64) {
    let grid = setup.grid;
    let (lo, hi) = setup.sea.band;
    if hi > lo {
        (lo.max(grid.step_rad_s), hi.min(grid.omega_max()))
    } else {
        let top = 0.75 * grid.omega_max();
        (
            (0.5 * lo).max(grid.step_rad_s).min(top),
            (2.0 * hi).min(top),
        )
    }
}

/// The recorded sweep of `omegas` at the setup's heading into `r` (station-major:
/// `[i * omegas.len() + k]`).
fn sweep(setup: &Setup, omegas: &[f64], ws: &mut Workspace, r: &mut Record) -> Result<()> {
    let n_st = n_stations(setup);
    let (ls, lf) = SweepRecord::lengths(n_st, omegas.len(), 1);
    let short = Error::invalid(Field::Count, ls as f64);
    let mut record = SweepRecord {
        strips: r.strips.get_mut(..ls).ok_or(short)?,
        forces: r.forces.get_mut(..lf).ok_or(short)?,
    };
    let hydro = r.hydro.get_mut(..omegas.len()).ok_or(short)?;
    hydrodynamics_sweep_recorded(
        setup.cond,
        omegas,
        &[setup.heading_rad],
        ws,
        hydro,
        &mut record,
    )
}

/// The sectional loads of the [`CASES`] unit cases at each of `omegas` (at most two) on the
/// strips in `ops.strips` (station-major) with the hydrodynamics `hydro`: case j < 6 a unit
/// motion j, case 6 + 6c + d a unit force d of contact c at its base. With `wave`, one more
/// case (index [`CASES`]) holds the ship still in the waves: the per-station wave forces
/// `wave` and the exciting force of `hydro` (one frequency).
fn unit_loads<'s>(
    setup: &Setup,
    cond: &Condition,
    omegas: &[f64],
    hydro: &Hydrodynamics,
    wave: Option<&[[C64; 4]; MAX_STATIONS]>,
    ops: &'s mut Operators,
) -> Result<&'s [SectionalLoads]> {
    let n_st = n_stations(setup);
    let cases = CASES + usize::from(wave.is_some());
    let headings = [setup.heading_rad; CASES + 1];
    let headings = headings.get(..cases).unwrap_or(&[]);
    let n = omegas.len() * cases;
    let short = Error::invalid(Field::Count, n as f64);
    let (ls, lf) = SweepRecord::lengths(n_st, omegas.len(), cases);
    for io in 0..omegas.len() {
        for c in 0..cases {
            let case = io * cases + c;
            let mut h = *hydro;
            if c != CASES {
                h.exciting = VEC6_ZERO;
            }
            *ops.hydro.get_mut(case).ok_or(short)? = h;
            let mut r = Response {
                motion: VEC6_ZERO,
                contact_force: [VEC6_ZERO; MAX_CONTACTS],
                n_contacts: cond.contacts.len() as u32,
                reserved: 0,
                rcond: 1.0,
            };
            if c < 6 {
                r.motion[c] = C64::new(1.0, 0.0);
            } else if c < CASES {
                let (ci, d) = ((c - 6) / 6, (c - 6) % 6);
                if let Some(f) = r.contact_force.get_mut(ci) {
                    f[d] = C64::new(1.0, 0.0);
                }
            }
            *ops.responses.get_mut(case).ok_or(short)? = r;
        }
    }
    // Forces: [(i * n_omegas + io) * cases + c], zero but the wave case's.
    let forces = ops.forces.get_mut(..lf).ok_or(short)?;
    forces.fill([C64::new(0.0, 0.0); 4]);
    if let Some(w) = wave {
        for (i, f) in w.iter().enumerate().take(n_st) {
            if let Some(slot) = forces.get_mut(i * cases + CASES) {
                *slot = *f;
            }
        }
    }
    let out = ops.loads.get_mut(..n).ok_or(short)?;
    sectional_loads_recorded(
        cond,
        setup.loading,
        omegas,
        headings,
        ops.hydro.get(..n).ok_or(short)?,
        ops.responses.get(..n).ok_or(short)?,
        ops.strips.get(..ls).ok_or(short)?,
        ops.forces.get(..lf).ok_or(short)?,
        setup.axis_z_m,
        out,
    )?;
    Ok(ops.loads.get(..n).unwrap_or(&[]))
}

/// The condition the cut operators' unit loads are computed on: the time domain's own, its
/// extra damping kept or not, and without the viscous roll damping (the model carries its
/// own, `Model::damping`; a roll moment at R loads no vertical cut).
fn loads_condition<'c>(cond: &Condition<'c>, with_damping: bool) -> Condition<'c> {
    let mut c = *cond;
    c.roll_damping_fraction = 0.0;
    if !with_damping {
        c.extra.damping = [[0.0; 6]; 6];
    }
    c
}

/// Quantity `q` (0 vertical shear, 1 vertical moment) at `station` of case `case` at the
/// frequency `io` of a [`unit_loads`] result of `cases` cases per frequency.
fn load_of(
    loads: &[SectionalLoads],
    cases: usize,
    io: usize,
    case: usize,
    q: usize,
    station: usize,
) -> C64 {
    let Some(l) = loads.get(io * cases + case) else {
        return C64::new(0.0, 0.0);
    };
    let v = if q == 0 {
        &l.vertical_shear
    } else {
        &l.vertical_moment
    };
    v.get(station).copied().unwrap_or_default()
}

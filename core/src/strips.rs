//! The strips of a condition: each station's 2-D section in its own water (hydrodynamics.md §4,
//! docs/finite-depth.md §5). Which method solves it (close-fit on the station's own offsets,
//! or the paper's Lewis form with multipoles), the depth under it (the water depth, or over
//! a shelf the shelf's top, with the smallest keel gap the solver is given), its
//! coefficients at a frequency and its sectional wave forces at any heading.
//!
//! A run of consecutive stations with the same section and the same depth is prepared once
//! (`Strip::prepare`); the strip integrals ([`crate::dynamics`]) and the sectional loads
//! ([`crate::wave_loads`]) share this code, so both see the same coefficients and forces.

use crate::depth::Vertical;
use crate::dynamics::{station, Condition};
use crate::environment::Environment;
use crate::error::{Error, Field, Result};
use crate::linalg::C64;
use crate::section::close_fit::{self, CloseFitWorkspace, Offsets, Resolution};
use crate::section::excitation::{exciting_force_at_sine, SectionalForce};
use crate::section::multipole::{Potentials, SectionSolver};
use crate::section::{SectionCoefficients, FLAG_MIN_GAP};
use crate::surge::{PressureNodes, PressureRule, PRESSURE_NODES};

/// How the wave stage solves its 2-D sections.
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SectionMethod {
    /// The close-fit hybrid method on each station's own offsets, in the station's depth
    /// (docs/finite-depth.md §2): the default.
    #[default]
    CloseFit = 0,
    /// The paper's Lewis forms with the Ursell–Tasai multipoles (hydrodynamics.md §1–2): deep water
    /// only.
    Lewis = 1,
}

/// The sea bed under the ship beyond the water depth of the environment: a shelf the keel
/// rests on over part of the length, and the smallest keel gap a section is solved with.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Seabed {
    /// Aft end of a shelf the keel rests on (hull datum), m; over `shelf_aft_x_m` ..
    /// `shelf_fwd_x_m` the depth is the depth to the shelf's top, which is the keel (a
    /// shelf) or above it (a penetrable shelf). Equal ends: no shelf.
    pub shelf_aft_x_m: f64,
    /// Forward end of the shelf, m.
    pub shelf_fwd_x_m: f64,
    /// The smallest keel gap, m (0: 5 % of the station's draft, [`DEFAULT_MIN_GAP`]). A
    /// station with less water under its keel is solved with this gap and flagged.
    pub min_gap_m: f64,
}

/// The default smallest keel gap, relative to the station's draft.
pub const DEFAULT_MIN_GAP: f64 = 0.05;

impl Seabed {
    /// Deep water or a flat bottom everywhere at the environment's depth; the default gap.
    pub const NONE: Seabed = Seabed {
        shelf_aft_x_m: 0.0,
        shelf_fwd_x_m: 0.0,
        min_gap_m: 0.0,
    };

    /// Every field finite, the shelf's ends in order, the gap ≥ 0.
    pub fn validate(&self) -> Result<()> {
        crate::error::finite(Field::ContactPosition, self.shelf_aft_x_m)?;
        crate::error::finite(Field::ContactPosition, self.shelf_fwd_x_m)?;
        if self.shelf_fwd_x_m < self.shelf_aft_x_m {
            return Err(Error::invalid(Field::ContactPosition, self.shelf_fwd_x_m));
        }
        crate::error::non_negative(Field::MinGap, self.min_gap_m)?;
        Ok(())
    }

    /// True when the station at `x_m` is over the shelf.
    pub fn over_shelf(&self, x_m: f64) -> bool {
        self.shelf_fwd_x_m > self.shelf_aft_x_m
            && x_m >= self.shelf_aft_x_m
            && x_m <= self.shelf_fwd_x_m
    }
}

/// The water under one station.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StationDepth {
    /// The depth the section is solved in, m (0: deep water).
    pub depth_m: f64,
    /// The keel gap there, m (infinite in deep water).
    pub gap_m: f64,
    /// The water under the keel was less than the smallest gap, which was used instead.
    pub at_min_gap: bool,
    /// The station is over the shelf.
    pub over_shelf: bool,
}

/// The depth under station `i` of `cond` (docs/finite-depth.md §5): the environment's water
/// depth, or over the shelf the keel's own depth (no water under it); raised to the keel's
/// depth plus the smallest gap where it is less. Deep water stays deep (depth 0) off the
/// shelf. A station out of the water has no depth (0).
pub fn station_depth(cond: &Condition, i: usize) -> StationDepth {
    let (x_rel, _, cut) = station(cond, i);
    let x = x_rel + cond.reference_x_m;
    let draft = cut.draft;
    let over_shelf = cond.seabed.over_shelf(x);
    let ambient = cond.env.water_depth_m;
    let given = if over_shelf { draft } else { ambient };
    if given == 0.0 || draft <= 0.0 {
        return StationDepth {
            depth_m: 0.0,
            gap_m: f64::INFINITY,
            at_min_gap: false,
            over_shelf,
        };
    }
    let min_gap = if cond.seabed.min_gap_m > 0.0 {
        cond.seabed.min_gap_m
    } else {
        DEFAULT_MIN_GAP * draft
    };
    let gap = given - draft;
    if gap < min_gap {
        StationDepth {
            depth_m: draft + min_gap,
            gap_m: min_gap,
            at_min_gap: true,
            over_shelf,
        }
    } else {
        StationDepth {
            depth_m: given,
            gap_m: gap,
            at_min_gap: false,
            over_shelf,
        }
    }
}

/// The Lewis-form solver's scratch: the multipole solver and its potentials (about 450 kB).
pub struct LewisWorkspace {
    pub(crate) solver: SectionSolver,
    pub(crate) potentials: Potentials,
}

impl LewisWorkspace {
    /// An empty workspace.
    pub const EMPTY: LewisWorkspace = LewisWorkspace {
        solver: SectionSolver::EMPTY,
        potentials: Potentials::EMPTY,
    };
}

/// The wave stage's caller-owned scratch: the Lewis solver's, and the close-fit solver's
/// (about 2.3 MB) when the condition uses close-fit sections. Keep them in static or heap
/// memory, one per thread.
pub struct Workspace<'w> {
    pub(crate) lewis: &'w mut LewisWorkspace,
    pub(crate) close_fit: Option<&'w mut CloseFitWorkspace>,
}

impl<'w> Workspace<'w> {
    /// For Lewis sections only (a condition with close-fit sections is refused).
    pub fn lewis(lewis: &'w mut LewisWorkspace) -> Workspace<'w> {
        Workspace {
            lewis,
            close_fit: None,
        }
    }

    /// For either method.
    pub fn new(lewis: &'w mut LewisWorkspace, close_fit: &'w mut CloseFitWorkspace) -> Self {
        Workspace {
            lewis,
            close_fit: Some(close_fit),
        }
    }
}

/// Panels on the half contour of a close-fit station, and the finer cut tried when a section
/// does not resolve at that (docs/finite-depth.md §4).
const CLOSE_FIT_RESOLUTIONS: [usize; 2] = [48, 96];

/// One prepared run of stations: the method, the water it is solved in and, for Lewis
/// sections, the surge pressure nodes of the form.
pub(crate) struct Strip {
    method: SectionMethod,
    /// The environment with the station's depth.
    env: Environment,
    /// The station's offsets cut at its waterline (close-fit), for a finer re-cut.
    offsets: (
        [f64; close_fit::MAX_POINTS],
        [f64; close_fit::MAX_POINTS],
        usize,
    ),
    resolution: usize,
    nodes: Option<PressureNodes>,
    /// Flags every frequency's coefficients carry (the smallest gap).
    flags: u32,
}

impl Strip {
    /// Prepare station `i` of `cond` for the frequency loop (`xi_max`: the Lewis solver's
    /// range for the sweep).
    pub fn prepare(
        cond: &Condition,
        ws: &mut Workspace,
        i: usize,
        xi_max: f64,
        rule: &PressureRule,
    ) -> Result<Strip> {
        let (_, _, cut) = station(cond, i);
        // The Lewis method is deep water only (refused otherwise): no seabed.
        let depth = match cond.sections {
            SectionMethod::CloseFit => station_depth(cond, i),
            SectionMethod::Lewis => StationDepth::default(),
        };
        let env = Environment {
            water_depth_m: depth.depth_m,
            ..cond.env
        };
        let flags = if depth.at_min_gap { FLAG_MIN_GAP } else { 0 };
        let mut strip = Strip {
            method: cond.sections,
            env,
            offsets: (
                [0.0; close_fit::MAX_POINTS],
                [0.0; close_fit::MAX_POINTS],
                0,
            ),
            resolution: CLOSE_FIT_RESOLUTIONS[0],
            nodes: None,
            flags,
        };
        match cond.sections {
            SectionMethod::Lewis => {
                ws.lewis
                    .solver
                    .prepare_shape(&cut.shape(), cond.multipoles, xi_max)?;
                strip.nodes = Some(PressureNodes::new(rule, ws.lewis.solver.lewis()));
            }
            SectionMethod::CloseFit => {
                let cf = ws
                    .close_fit
                    .as_deref_mut()
                    .ok_or(Error::invalid(Field::SectionMethod, 0.0))?;
                let hull = cond.hull;
                let k = hull.n_points.get(i).copied().unwrap_or(0) as usize;
                let (hy, hz) = match (hull.y.get(i), hull.z.get(i)) {
                    (Some(y), Some(z)) => (y.get(..k).unwrap_or(&[]), z.get(..k).unwrap_or(&[])),
                    _ => (&[][..], &[][..]),
                };
                let keel = hz.first().copied().unwrap_or(0.0);
                let mut above = [0.0; close_fit::MAX_POINTS];
                for (a, z) in above.iter_mut().zip(hz) {
                    *a = z - keel;
                }
                let above = above.get(..hz.len()).unwrap_or(&[]);
                let (y, z, n) = &mut strip.offsets;
                *n = close_fit::cut_at_draft(hy, above, cut.draft, y, z)?;
                strip.prepare_close_fit(cf)?;
            }
        }
        Ok(strip)
    }

    fn prepare_close_fit(&self, cf: &mut CloseFitWorkspace) -> Result<()> {
        let (y, z, n) = &self.offsets;
        let o = Offsets {
            y: y.get(..*n).unwrap_or(&[]),
            z: z.get(..*n).unwrap_or(&[]),
        };
        cf.prepare(
            &o,
            self.env.water_depth_m,
            Resolution {
                body: self.resolution,
            },
        )
    }

    /// The section's coefficients at `omega_rad_s`, roll about its waterline point; leaves
    /// the radiation potentials in `ws` for [`Strip::force`]. A close-fit section that does
    /// not resolve is cut finer once; if it still does not, its error is returned.
    pub fn coefficients(
        &mut self,
        ws: &mut Workspace,
        omega_rad_s: f64,
    ) -> Result<SectionCoefficients> {
        let mut c = match self.method {
            SectionMethod::Lewis => {
                let l = &mut *ws.lewis;
                l.solver
                    .coefficients(&self.env, omega_rad_s, Some(&mut l.potentials))?
            }
            SectionMethod::CloseFit => {
                let cf = ws
                    .close_fit
                    .as_deref_mut()
                    .ok_or(Error::invalid(Field::SectionMethod, 0.0))?;
                let solved = match cf.solve(&self.env, omega_rad_s) {
                    Err(Error::SectionUnresolved { .. })
                        if self.resolution < CLOSE_FIT_RESOLUTIONS[1] =>
                    {
                        self.resolution = CLOSE_FIT_RESOLUTIONS[1];
                        self.prepare_close_fit(cf)?;
                        cf.solve(&self.env, omega_rad_s)?
                    }
                    r => r?,
                };
                SectionCoefficients::from(&solved)
            }
        };
        c.flags |= self.flags;
        Ok(c)
    }

    /// The section's added masses at the infinite frequency (damping zero), roll about its
    /// waterline point: the close-fit solve with φ = 0 on the free surface
    /// (docs/time-domain.md §2), on the station's offsets, or for the Lewis method on its
    /// Lewis form traced by [`close_fit::MAX_POINTS`] offsets (in deep water, the Lewis
    /// method's only water). Needs the close-fit workspace either way.
    pub fn infinite_frequency(&mut self, ws: &mut Workspace) -> Result<SectionCoefficients> {
        if self.method == SectionMethod::Lewis {
            let form = *ws.lewis.solver.lewis();
            let (y, z, n) = &mut self.offsets;
            let draft = form.point(0.0).1;
            trace_lewis(&form, y, z);
            for zi in z.iter_mut() {
                *zi = (draft - *zi).max(0.0);
            }
            z[0] = 0.0;
            z[close_fit::MAX_POINTS - 1] = draft;
            *n = close_fit::MAX_POINTS;
        }
        let cf = ws.close_fit.as_deref_mut().ok_or(Error::invalid(
            Field::SectionMethod,
            self.method as u32 as f64,
        ))?;
        if self.method == SectionMethod::Lewis {
            self.prepare_close_fit(cf)?;
        }
        let a = cf.solve_infinite_frequency(&self.env)?;
        Ok(SectionCoefficients {
            a22: a.a22,
            a24: a.a24,
            a44: a.a44,
            a33: a.a33,
            flags: self.flags,
            ..Default::default()
        })
    }

    /// The sectional Froude–Krylov plus diffraction force at the heading whose (rounded)
    /// sine is `sin_mu`, at the frequency of the last [`Strip::coefficients`], and the
    /// section's surge pressure integral `∫∫ Z₀ cos(k y sin µ) dA` (hydrodynamics.md §5.1–5.3), both
    /// in the station's depth.
    fn sectional(
        &self,
        ws: &Workspace,
        omega_rad_s: f64,
        weights: &[f64; PRESSURE_NODES],
        sin_mu: f64,
    ) -> (SectionalForce, f64) {
        match (self.method, ws.close_fit.as_deref()) {
            (SectionMethod::CloseFit, Some(cf)) => {
                let k = wave_number_in(&self.env, omega_rad_s);
                (
                    cf.exciting_at_sine(&self.env, sin_mu),
                    cf.pressure_integral(k * sin_mu),
                )
            }
            (SectionMethod::CloseFit, None) => Default::default(),
            (SectionMethod::Lewis, _) => {
                let l = &ws.lewis;
                let f = if l.potentials.len > 0 {
                    let (fk, fd) =
                        exciting_force_at_sine(&l.potentials, &self.env, omega_rad_s, sin_mu);
                    fk + fd
                } else {
                    SectionalForce::default()
                };
                let k = self.env.deep_water_wave_number(omega_rad_s);
                let p = self
                    .nodes
                    .as_ref()
                    .map_or(0.0, |n| n.integral(weights, k * sin_mu));
                (f, p)
            }
        }
    }

    /// The station's wave number at `omega_rad_s` (its depth's; 0 if that fails, which a
    /// solved section rules out).
    pub fn wave_number(&self, omega_rad_s: f64) -> f64 {
        wave_number_in(&self.env, omega_rad_s)
    }

    /// An empty per-frequency cache of the sectional forces, after
    /// [`Strip::coefficients`] at `omega_rad_s`.
    pub fn cache(&self, omega_rad_s: f64) -> ExcitationCache {
        let k = self.env.deep_water_wave_number(omega_rad_s);
        let weights = self
            .nodes
            .as_ref()
            .map_or([0.0; PRESSURE_NODES], |n| n.weights(k));
        ExcitationCache {
            n: 0,
            key: [0; ExcitationCache::SLOTS],
            force: [(SectionalForce::default(), 0.0); ExcitationCache::SLOTS],
            pressure: weights,
        }
    }
}

/// The Lewis form's half contour, keel to waterline, as [`close_fit::MAX_POINTS`] points
/// equally spaced along its arc (found on a fine grid of the map's angle): `y` the
/// half-breadths, `z` the map's depths below the waterline.
fn trace_lewis(
    form: &crate::section::lewis::LewisForm,
    y: &mut [f64; close_fit::MAX_POINTS],
    z: &mut [f64; close_fit::MAX_POINTS],
) {
    const FINE: usize = 512;
    let at = |k: usize| form.point(0.5 * core::f64::consts::PI * k as f64 / FINE as f64);
    let mut total = 0.0;
    let mut prev = at(0);
    for k in 1..=FINE {
        let p = at(k);
        total += libm::hypot(p.0 - prev.0, p.1 - prev.1);
        prev = p;
    }
    let last = (close_fit::MAX_POINTS - 1) as f64;
    let (mut k, mut run, mut prev) = (0, 0.0, at(0));
    for (i, (yi, zi)) in y.iter_mut().zip(z.iter_mut()).enumerate() {
        let target = total * i as f64 / last;
        while k < FINE && run < target {
            k += 1;
            let p = at(k);
            run += libm::hypot(p.0 - prev.0, p.1 - prev.1);
            prev = p;
        }
        (*yi, *zi) = at(k);
    }
}

/// The wave number of `env`'s depth at `omega` (deep: ω²/g); 0 if the dispersion relation
/// has no root (a non-positive frequency, refused before this).
fn wave_number_in(env: &Environment, omega: f64) -> f64 {
    Vertical::in_water(env, omega).map_or(0.0, |v| v.k())
}

/// Wave force per unit length and unit wave amplitude on one station, with its phase
/// `e^{−ikx cos µ}` (x from R, k the environment's): surge Froude–Krylov acting at the
/// section's centroid height, sway and heave FK + diffraction, roll moment about the point
/// level with R.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct StationForce {
    pub surge: C64,
    pub sway: C64,
    pub heave: C64,
    pub roll: C64,
}

/// The heading-independent part of one station's wave force at one frequency: the
/// sectional forces and the surge pressure integral depend on the heading only through
/// sin µ (the transverse wavenumber), so headings µ and π − µ share them. Kept per station
/// and frequency for up to [`ExcitationCache::SLOTS`] distinct sin µ.
pub(crate) struct ExcitationCache {
    n: usize,
    key: [u64; ExcitationCache::SLOTS],
    force: [(SectionalForce, f64); ExcitationCache::SLOTS],
    /// The surge pressure weights of a Lewis station at this frequency.
    pressure: [f64; PRESSURE_NODES],
}

impl ExcitationCache {
    /// Distinct sin µ remembered (7 headings 0–180° have 4).
    pub const SLOTS: usize = 8;

    /// [`StationForce`] at heading `mu_rad` of the strip whose coefficients were just
    /// computed (hydrodynamics.md §5.1–5.3), at `x` from R with its waterline `zw` above R. The
    /// phase along the hull uses the environment's wave number: the wave arrives from the
    /// open water (docs/finite-depth.md §5).
    #[allow(clippy::too_many_arguments)]
    pub fn force(
        &mut self,
        ws: &Workspace,
        strip: &Strip,
        env: &Environment,
        omega_rad_s: f64,
        mu_rad: f64,
        x: f64,
        zw: f64,
    ) -> StationForce {
        let sin_mu = transverse_sine(mu_rad);
        let key = sin_mu.to_bits();
        let hit = self
            .key
            .iter()
            .zip(self.force.iter())
            .take(self.n)
            .find(|(k, _)| **k == key)
            .map(|(_, f)| *f);
        let (sectional, pressure) = match hit {
            Some(f) => f,
            None => {
                let f = strip.sectional(ws, omega_rad_s, &self.pressure, sin_mu);
                if let (Some(k), Some(v)) = (self.key.get_mut(self.n), self.force.get_mut(self.n)) {
                    *k = key;
                    *v = f;
                    self.n += 1;
                }
                f
            }
        };
        let rho_g = env.water_density_kg_m3 * env.gravity_m_s2;
        let cos_mu = libm::cos(mu_rad);
        let phase =
            crate::linalg::cmath::polar(1.0, -wave_number_in(env, omega_rad_s) * cos_mu * x);
        // The surge force is the x-gradient of the station's own wave's pressure.
        let kc = strip.wave_number(omega_rad_s) * cos_mu;
        let s = sectional;
        // Sectional surge FK force (hydrodynamics.md §5.3), acting at the section's centroid height:
        // its moment z_c f1 completes the pitch moment (without it the ω → 0 pitch RAO is off
        // by ∇z_B/I_L, the end-face pressures that C55's ∇z_B term stands for). Roll moment
        // moved to the level of R (M_P = M_O + z_P f2 with z_P = −zw).
        StationForce {
            surge: C64::new(0.0, kc * rho_g * pressure) * phase,
            sway: s.f2 * phase,
            heave: s.f3 * phase,
            roll: (s.f4 - s.f2 * zw) * phase,
        }
    }
}

/// sin µ rounded to a multiple of 2⁻⁴⁰. The sectional forces depend on the heading only
/// through sin µ (hydrodynamics.md §5.1), so headings µ and π − µ share one computation; in floating
/// point their sines can differ in the last bit (sin 120° ≠ sin 60°), and sin 180° is
/// 1.2e−16, not 0. Rounded, they are equal, and head and following seas carry exactly no
/// transverse phase. The change in k sin µ, below 1e−12 of k, is far inside the method's
/// accuracy.
pub(crate) fn transverse_sine(mu_rad: f64) -> f64 {
    const SCALE: f64 = (1u64 << 40) as f64;
    libm::round(libm::sin(mu_rad) * SCALE) / SCALE
}

//! The wave pipeline on a grid: hydrodynamics once per condition and grid, motions
//! and contact forces reused across soils, sectional loads, and the bending-moment
//! statistics against a design value (hydrodynamics.md §8–10).

use ssmlp_core::dynamics::{
    hydrodynamics_sweep_recorded, solve_headings, Condition, Hydrodynamics, MAX_CONTACTS,
};
use ssmlp_core::dynamics::{LewisWorkspace, Response, StripRecord, SweepRecord, Workspace};
use ssmlp_core::linalg::C64;
use ssmlp_core::loading::Loading;
use ssmlp_core::section::close_fit::CloseFitWorkspace;
use ssmlp_core::spectra::{
    hs_at_design, response_moments_tabulated, statistics, Spectrum, Statistic,
};
use ssmlp_core::wave_loads::{sectional_loads_recorded, SectionalLoads};
use ssmlp_core::Result;

/// A frequency × heading grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Frequencies, rad/s, increasing.
    pub omegas: Vec<f64>,
    /// Headings, rad (direction the waves travel from the bow; 0 following, 180° head).
    pub headings: Vec<f64>,
}

impl Grid {
    /// `n` frequencies from `lo` in steps of `step`, headings in degrees.
    pub fn new(lo: f64, step: f64, n: usize, headings_deg: &[f64]) -> Grid {
        Grid {
            omegas: (0..n).map(|i| lo + step * i as f64).collect(),
            headings: headings_deg.iter().map(|d| d.to_radians()).collect(),
        }
    }

    /// Index of (frequency, heading) in the flat results.
    pub fn index(&self, i_omega: usize, i_heading: usize) -> usize {
        i_omega * self.headings.len() + i_heading
    }

    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.omegas.len() * self.headings.len()
    }

    /// True when the grid is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Hydrodynamics of a condition on a grid, with the per-station record the sectional loads
/// reuse. Dereferences to the per-case hydrodynamics (`[i_omega * n_headings + i_heading]`).
#[derive(Debug, Clone)]
pub struct Hydro {
    /// Per frequency and heading.
    pub cases: Vec<Hydrodynamics>,
    strips: Vec<StripRecord>,
    forces: Vec<[C64; 4]>,
}

impl core::ops::Deref for Hydro {
    type Target = [Hydrodynamics];
    fn deref(&self) -> &[Hydrodynamics] {
        &self.cases
    }
}

/// The 2-D validity flags a sweep counts (`ssmlp_core::section::FLAG_*`, bits 0 to 6).
pub const SECTION_FLAGS: usize = 7;

/// How many section-frequencies of a sweep carry each 2-D validity flag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionFlags {
    /// Section-frequencies solved (wet stations × frequencies).
    pub solved: usize,
    /// Per flag bit b (`ssmlp_core::section::FLAG_*` = 1 << b): how many carry it.
    pub count: [usize; SECTION_FLAGS],
    /// Per flag bit: the lowest frequency at which it appears, rad/s (∞: never).
    pub from_omega: [f64; SECTION_FLAGS],
    /// Per flag bit: the stations (0-based, bit i for station i) where it appears.
    pub stations: [u64; SECTION_FLAGS],
}

impl Hydro {
    /// The 2-D validity flags the sweep recorded (hydrodynamics.md §2–3: σ clipped, concave
    /// bottom, tumblehome, infinite-frequency asymptote, no draft, poor convergence;
    /// docs/finite-depth.md §5: the smallest keel gap).
    pub fn section_flags(&self, grid: &Grid) -> SectionFlags {
        let n_omegas = grid.omegas.len().max(1);
        let mut f = SectionFlags {
            solved: 0,
            count: [0; SECTION_FLAGS],
            from_omega: [f64::INFINITY; SECTION_FLAGS],
            stations: [0; SECTION_FLAGS],
        };
        for (slot, st) in self.strips.iter().enumerate() {
            if st.a33 == 0.0 && st.flags == 0 {
                continue; // a dry station: not solved
            }
            f.solved += 1;
            let omega = grid.omegas.get(slot % n_omegas).copied().unwrap_or(0.0);
            for b in 0..SECTION_FLAGS {
                if st.flags & (1 << b) != 0 {
                    f.count[b] += 1;
                    f.from_omega[b] = f.from_omega[b].min(omega);
                    // The record is station-major; at most 64 stations.
                    f.stations[b] |= 1u64.checked_shl((slot / n_omegas) as u32).unwrap_or(0);
                }
            }
        }
        f
    }
}

/// Hydrodynamics of a condition on a grid (the expensive part, reused across soils).
pub fn hydrodynamics(cond: &Condition, grid: &Grid) -> Result<Hydro> {
    let mut scratch = WaveScratch::new();
    let mut ws = scratch.view();
    let (ls, lf) = SweepRecord::lengths(
        cond.hull.stations().len(),
        grid.omegas.len(),
        grid.headings.len(),
    );
    let mut h = Hydro {
        cases: vec![Hydrodynamics::ZERO; grid.len()],
        strips: vec![StripRecord::default(); ls],
        forces: vec![[C64::new(0.0, 0.0); 4]; lf],
    };
    let mut record = SweepRecord {
        strips: &mut h.strips,
        forces: &mut h.forces,
    };
    hydrodynamics_sweep_recorded(
        cond,
        &grid.omegas,
        &grid.headings,
        &mut ws,
        &mut h.cases,
        &mut record,
    )?;
    Ok(h)
}

/// The infinite-frequency added mass of `cond` about R, kg, kg·m, kg·m² (the strip sum of
/// each section's ω → ∞ solution, with the surge term; docs/time-domain.md §2).
pub fn added_mass_infinite(cond: &Condition) -> Result<[[f64; 6]; 6]> {
    let mut scratch = WaveScratch::new();
    let mut ws = scratch.view();
    let mut strips = vec![StripRecord::default(); cond.hull.stations().len()];
    ssmlp_core::dynamics::infinite_frequency_added_mass(cond, &mut ws, &mut strips)
}

/// The zero-frequency added mass of `cond` about R where the limit exists: in water of finite
/// depth h (in deep water the 2-D heave and sway added masses grow like ln(1/ω) as ω → 0).
/// Evaluated at ω = 10⁻³ √(g/h), where kh ≈ 10⁻³, and checked against ω = 2·10⁻³ √(g/h): every
/// entry within [`ZERO_FREQUENCY_TOLERANCE`] of its row and column's diagonal scale, else
/// `None` (the limit is not reached).
pub fn added_mass_zero(cond: &Condition) -> Result<Option<[[f64; 6]; 6]>> {
    let h = cond.env.water_depth_m;
    if h <= 0.0 {
        return Ok(None);
    }
    let w = 1e-3 * (cond.env.gravity_m_s2 / h).sqrt();
    let grid = Grid {
        omegas: vec![w, 2.0 * w],
        headings: vec![0.0],
    };
    let hydro = hydrodynamics(cond, &grid)?;
    let (a, b) = (&hydro.cases[0].added_mass, &hydro.cases[1].added_mass);
    let scale = |i: usize, j: usize| (a[i][i].abs() * a[j][j].abs()).sqrt();
    let converged = (0..6).all(|i| {
        (0..6).all(|j| (a[i][j] - b[i][j]).abs() <= ZERO_FREQUENCY_TOLERANCE * scale(i, j))
    });
    Ok(converged.then_some(*a))
}

/// The relative change between ω and 2ω below which the added mass has reached its ω → 0
/// limit ([`added_mass_zero`]).
pub const ZERO_FREQUENCY_TOLERANCE: f64 = 5e-3;

/// Motions and contact forces for `cond` with hydrodynamics `hydro` of the same grid.
pub fn responses(cond: &Condition, grid: &Grid, hydro: &[Hydrodynamics]) -> Result<Vec<Response>> {
    let nh = grid.headings.len().max(1);
    let mut out = vec![
        Response {
            reserved: 0,
            motion: [C64::new(0.0, 0.0); 6],
            contact_force: [[C64::new(0.0, 0.0); 6]; MAX_CONTACTS],
            n_contacts: 0,
            rcond: 0.0,
        };
        hydro.len()
    ];
    // One factored system per frequency for all its headings (same results as solve_with).
    for ((chunk, o), &omega) in hydro
        .chunks(nh)
        .zip(out.chunks_mut(nh))
        .zip(grid.omegas.iter())
    {
        solve_headings(cond, omega, chunk, o)?;
    }
    Ok(out)
}

/// Sectional loads on the grid, moments about the axis `axis_z_m` above the baseline, from
/// the recorded sweep (no section solved twice).
pub fn loads(
    cond: &Condition,
    loading: &Loading,
    grid: &Grid,
    hydro: &Hydro,
    resp: &[Response],
    axis_z_m: f64,
) -> Result<Vec<SectionalLoads>> {
    let mut out = vec![SectionalLoads::ZERO; grid.len()];
    sectional_loads_recorded(
        cond,
        loading,
        &grid.omegas,
        &grid.headings,
        &hydro.cases,
        resp,
        &hydro.strips,
        &hydro.forces,
        axis_z_m,
        &mut out,
    )?;
    Ok(out)
}

/// The vertical load a check follows along the ship.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VerticalLoad {
    /// The vertical shear force, N.
    Shear,
    /// The vertical bending moment, N·m.
    Moment,
}

/// The vertical bending-moment RAO |M̂| (N·m per m of wave amplitude) at `station` for one
/// heading, over the grid's frequencies.
pub fn moment_rao(
    grid: &Grid,
    loads: &[SectionalLoads],
    i_heading: usize,
    station: usize,
) -> Vec<f64> {
    vertical_rao(grid, loads, i_heading, station, VerticalLoad::Moment)
}

/// The RAO of the vertical `load` (N or N·m per m of wave amplitude) at `station` for one
/// heading, over the grid's frequencies.
pub fn vertical_rao(
    grid: &Grid,
    loads: &[SectionalLoads],
    i_heading: usize,
    station: usize,
    load: VerticalLoad,
) -> Vec<f64> {
    (0..grid.omegas.len())
        .map(|io| {
            let l = &loads[grid.index(io, i_heading)];
            let m = match load {
                VerticalLoad::Shear => l.vertical_shear[station],
                VerticalLoad::Moment => l.vertical_moment[station],
            };
            // |m| as √(re² + im²): moments of ~1e12 N·m square far inside f64's range, and
            // the root is several times cheaper than hypot's overflow-safe scaling.
            (m.re * m.re + m.im * m.im).sqrt()
        })
        .collect()
}

/// A vertical load in one sea state along the ship: at every station the wave statistic and
/// the total on each side (still water ± wave).
#[derive(Debug, Clone, PartialEq)]
pub struct MomentInSea {
    /// Wave amplitude of the statistic at each station, N·m (N for the shear).
    pub wave: Vec<f64>,
    /// Still water + wave (hogging extreme), N·m.
    pub hog: Vec<f64>,
    /// Still water − wave (sagging extreme), N·m.
    pub sag: Vec<f64>,
    /// Station of the largest |total| and that total (signed), N·m.
    pub max_station: usize,
    /// The largest |total|, signed.
    pub max_total: f64,
}

/// The spectrum's density on the grid's frequencies, m²·s (validated as `response_moments`
/// validates it).
fn sea_density(grid: &Grid, spectrum: &Spectrum, gravity: f64) -> Result<Vec<f64>> {
    spectrum.validate()?;
    if !(gravity.is_finite() && gravity > 0.0) {
        return Err(ssmlp_core::Error::invalid(
            ssmlp_core::Field::Gravity,
            gravity,
        ));
    }
    Ok(grid
        .omegas
        .iter()
        .map(|&w| spectrum.density(w, gravity))
        .collect())
}

/// [`MomentInSea`] for heading `i_heading`, sea `spectrum`, statistic `which` over
/// `duration_s`, still-water moments `still` (N·m per station).
#[allow(clippy::too_many_arguments)]
pub fn moment_in_sea(
    grid: &Grid,
    loads: &[SectionalLoads],
    i_heading: usize,
    still: &[f64],
    spectrum: &Spectrum,
    gravity: f64,
    duration_s: f64,
    which: Statistic,
) -> Result<MomentInSea> {
    let sea = SeaStatistic {
        spectrum,
        gravity,
        duration_s,
        which,
    };
    load_in_sea(grid, loads, i_heading, still, &sea, VerticalLoad::Moment)
}

/// A sea state and the statistic of a check in it.
#[derive(Debug, Clone, Copy)]
pub struct SeaStatistic<'a> {
    /// The sea's spectrum.
    pub spectrum: &'a Spectrum<'a>,
    /// Gravity, m/s².
    pub gravity: f64,
    /// The storm's duration, s.
    pub duration_s: f64,
    /// The statistic.
    pub which: Statistic,
}

/// The vertical `load` along the ship for heading `i_heading` in `sea` (still-water values
/// `still` per station, N or N·m), as [`moment_in_sea`] gives the moment.
pub fn load_in_sea(
    grid: &Grid,
    loads: &[SectionalLoads],
    i_heading: usize,
    still: &[f64],
    sea: &SeaStatistic,
    load: VerticalLoad,
) -> Result<MomentInSea> {
    let (spectrum, gravity, duration_s, which) =
        (sea.spectrum, sea.gravity, sea.duration_s, sea.which);
    let n = still.len();
    let mut out = MomentInSea {
        wave: vec![0.0; n],
        hog: vec![0.0; n],
        sag: vec![0.0; n],
        max_station: 0,
        max_total: 0.0,
    };
    // The sea's spectrum on the grid, once for every station (response_statistics would
    // evaluate it per station).
    let density = sea_density(grid, spectrum, gravity)?;
    for k in 0..n {
        let rao = vertical_rao(grid, loads, i_heading, k, load);
        let m = response_moments_tabulated(&grid.omegas, &rao, &density)?;
        let a = statistics(m, duration_s)?.amplitude(which);
        out.wave[k] = a;
        out.hog[k] = still[k] + a;
        out.sag[k] = still[k] - a;
        for t in [out.hog[k], out.sag[k]] {
            if t.abs() > out.max_total.abs() {
                out.max_total = t;
                out.max_station = k;
            }
        }
    }
    Ok(out)
}

/// The smallest significant wave height at which the total at any station reaches
/// `design` (N·m, signed: sagging negative), for the sea family of `spectrum` scaled in Hs,
/// searched up to `hs_max_m`: the station and Hs, or `None`.
#[allow(clippy::too_many_arguments)]
pub fn design_crossing(
    grid: &Grid,
    loads: &[SectionalLoads],
    i_heading: usize,
    still: &[f64],
    spectrum: &Spectrum,
    gravity: f64,
    duration_s: f64,
    which: Statistic,
    design: f64,
    hs_max_m: f64,
) -> Result<Option<(usize, f64)>> {
    let mut best: Option<(usize, f64)> = None;
    for (k, &sw) in still.iter().enumerate() {
        let rao = moment_rao(grid, loads, i_heading, k);
        if let Some(hs) = hs_at_design(
            &grid.omegas,
            &rao,
            spectrum,
            gravity,
            duration_s,
            which,
            sw,
            design,
            hs_max_m,
        )? {
            if best.is_none_or(|(_, b)| hs < b) {
                best = Some((k, hs));
            }
        }
    }
    Ok(best)
}

/// Heave amplitude at the centre of gravity over the grid's frequencies for one heading.
pub fn heave_at_cog(
    cond: &Condition,
    grid: &Grid,
    resp: &[Response],
    i_heading: usize,
) -> Vec<f64> {
    let b = cond.body;
    (0..grid.omegas.len())
        .map(|io| {
            resp[grid.index(io, i_heading)].motion_at(cond, b.cog_x_m, 0.0, b.cog_z_m)[2].norm()
        })
        .collect()
}

/// Lowest frequency of a resonance search, rad/s: below it a grounded ship follows the long
/// wave about its contact (quasi-static), which is not a resonance.
pub const RESONANCE_FROM_RAD_S: f64 = 0.5;

/// First grid index a resonance search looks at (ω ≥ [`RESONANCE_FROM_RAD_S`]).
pub fn resonance_start(grid: &Grid) -> usize {
    grid.omegas
        .iter()
        .take_while(|&&w| w < RESONANCE_FROM_RAD_S)
        .count()
}

/// Index of the resonance of `rao` on the grid: its largest value from
/// [`resonance_start`] on (that start itself when the curve only falls there: no resonance).
pub fn resonance(grid: &Grid, rao: &[f64]) -> usize {
    let skip = resonance_start(grid);
    skip + argmax(rao.get(skip..).unwrap_or(&[]))
}

/// Index of the largest value.
pub fn argmax(v: &[f64]) -> usize {
    v.iter()
        .enumerate()
        .fold((0, f64::MIN), |a, (i, &x)| if x > a.1 { (i, x) } else { a })
        .0
}

/// An empty close-fit section workspace on the heap, built in place: about 2.2 MB, too much
/// for a thread's stack, which `Box::new(CloseFitWorkspace::EMPTY)` may use in an unoptimised
/// build.
pub fn close_fit_workspace() -> Box<CloseFitWorkspace> {
    let mut b = Box::<CloseFitWorkspace>::new_uninit();
    // SAFETY: the workspace is plain numbers, `bool`s and fieldless enums whose first variant
    // is 0 (the C ABI's `ssmlp_section_workspace_init` relies on the same), so all-zero bytes
    // are a valid value: nothing prepared, nothing solved.
    unsafe {
        b.as_mut_ptr().write_bytes(0, 1);
        b.assume_init()
    }
}

/// An empty time-domain model on the heap, built in place (about 1 MB).
pub fn time_domain_model() -> Box<ssmlp_core::time_domain::model::Model> {
    let mut b = Box::<ssmlp_core::time_domain::model::Model>::new_uninit();
    // SAFETY: the model is plain numbers, `usize`s, `bool`s and arrays of them (no
    // references, no enums), so all-zero bytes are a valid value: an empty model.
    unsafe {
        b.as_mut_ptr().write_bytes(0, 1);
        b.assume_init()
    }
}

/// An empty time-domain building scratch on the heap, built in place (about 1.5 MB).
pub fn time_domain_scratch() -> Box<ssmlp_core::time_domain::model::BuildWorkspace> {
    let mut b = Box::<ssmlp_core::time_domain::model::BuildWorkspace>::new_uninit();
    // SAFETY: the scratch is plain numbers, `u32`/`usize` counts and arrays of them, so
    // all-zero bytes are a valid value.
    unsafe {
        b.as_mut_ptr().write_bytes(0, 1);
        b.assume_init()
    }
}

/// The wave stage's scratch on the heap, for both section methods.
pub struct WaveScratch {
    lewis: Box<LewisWorkspace>,
    close_fit: Box<CloseFitWorkspace>,
}

impl WaveScratch {
    /// Empty workspaces.
    pub fn new() -> WaveScratch {
        WaveScratch {
            lewis: Box::new(LewisWorkspace::EMPTY),
            close_fit: close_fit_workspace(),
        }
    }

    /// The core's view of them.
    pub fn view(&mut self) -> Workspace<'_> {
        Workspace::new(&mut self.lewis, &mut self.close_fit)
    }
}

impl Default for WaveScratch {
    fn default() -> Self {
        WaveScratch::new()
    }
}

//! One case from statics to statistics: everything the report, the tables,
//! the plots and the exports show, computed once, in SI, by the same core calls the C ABI
//! makes. Nothing here writes a file: a case that fails anywhere produces no output at all.

use crate::case::{Case, Reference};
use crate::paper::Grounded;
use crate::pipeline::{self, Grid, Hydro};
use ssmlp_core::dynamics::{Condition, Contact, Response, Seabed, SectionMethod};
use ssmlp_core::rules::{paik_pedersen, rule_bending, RuleBending};
use ssmlp_core::section::{FLAG_ASYMPTOTE, FLAG_POOR_CONVERGENCE};
use ssmlp_core::soil::{self, foundation};
use ssmlp_core::spectra::{hs_at_design, response_statistics, Statistic, Statistics};
use ssmlp_core::statics::distribution::Distribution;
use ssmlp_core::statics::grounding::{free_floating, loading_afloat, Equilibrium};
use ssmlp_core::statics::salvage::{
    contact_equilibrium, freeing_force, lightened, neutral_loading_point, refloat_rise,
    stability_aground, tide_equilibrium, FreeingForce, Removal, StabilityAground,
};
use ssmlp_core::statics::{equilibrium, still_water_loads, Grounding, Scenario, StillWaterLoads};
use ssmlp_core::strips::{station_depth, StationDepth};
use ssmlp_core::wave_loads::SectionalLoads;
use ssmlp_core::Error;

/// A failure of the analysis: the stage and the core's error.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisError {
    /// Which stage (`"equilibrium"`, `"hydrodynamics"`…).
    pub stage: &'static str,
    /// The core's error.
    pub error: Error,
}

impl std::fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: {}",
            self.stage,
            crate::case::describe_core_error(&self.error)
        )
    }
}

impl std::error::Error for AnalysisError {}

/// Tag a core result with its stage.
pub trait Stage<T> {
    /// The result with the stage named.
    fn at(self, stage: &'static str) -> Result<T, AnalysisError>;
}

impl<T> Stage<T> for ssmlp_core::Result<T> {
    fn at(self, stage: &'static str) -> Result<T, AnalysisError> {
        self.map_err(|error| AnalysisError { stage, error })
    }
}

/// One row of the tide table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TideRow {
    /// Water level relative to the observed state, m.
    pub level_m: f64,
    /// The equilibrium there (None: afloat).
    pub eq: Option<Equilibrium>,
    /// Largest still-water moment there, N·m (signed).
    pub max_moment: f64,
    /// The force to pull her free there (None: afloat).
    pub freeing: Option<FreeingForce>,
    /// Her stability aground there (None: afloat, or nothing floats: R ≥ W).
    pub stability: Option<StabilityAground>,
}

/// A lightering what-if's result: one option, or several taken off together.
#[derive(Debug, Clone, PartialEq)]
pub struct LightenRow {
    /// Name (the options' names joined by " + ").
    pub name: String,
    /// The options it takes off (indices into the case's `[[salvage.lighten]]`).
    pub options: Vec<usize>,
    /// Mass removed, kg.
    pub mass_kg: f64,
    /// Where (the centre of the masses removed), m.
    pub x_m: f64,
    /// Change of the reaction, N (negative: it falls).
    pub change_n: f64,
    /// True when the removal floats her (the change is then −R).
    pub refloats: bool,
    /// The rise of the water from the observed state that floats her after it, m (≤ 0:
    /// she floats without one).
    pub refloat_rise_m: f64,
}

/// Up to this many lightering options, the report gives every combination; beyond, each
/// option alone and all of them together (2⁶ − 1 = 63 rows at most).
pub const MAX_COMBINED_OPTIONS: usize = 6;

/// Statistics of one sea state at one heading.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaResult {
    /// Index into the case's seas.
    pub sea: usize,
    /// Heading index.
    pub heading: usize,
    /// The bending moment along the ship.
    pub moment: pipeline::MomentInSea,
    /// The vertical shear along the ship (still water ± the statistic), N.
    pub shear: pipeline::MomentInSea,
    /// The worst station of the moment and of the shear against their allowables.
    pub checks: [Option<crate::strength::Utilisation>; 2],
    /// Significant wave moment at every station, N·m.
    pub moment_significant: Vec<f64>,
    /// Heave, roll, pitch at G: statistics.
    pub motions: [Statistics; 3],
    /// Vertical dynamic ground force of each contact: statistics.
    pub ground: Vec<Statistics>,
}

/// Largest value of a motion RAO over the frequencies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// The amplitude.
    pub value: f64,
    /// Its frequency, rad/s.
    pub omega: f64,
}

/// Everything one case gives.
pub struct Results {
    /// The statics: equilibrium (grounded, or free floating with R = 0), still water, rule
    /// moments, salvage figures.
    pub statics: Statics,
    /// True when aground.
    pub grounded: bool,
    /// The design values the totals are compared with: sagging (negative), hogging.
    pub design: (f64, f64),
    /// The contacts (soil patches).
    pub contacts: Vec<Contact>,
    /// Soil impedance validity flags per contact (at the highest frequency).
    pub soil_flags: Vec<u32>,
    /// Static soil stiffness at each contact's base (6×6 diagonal), N/m, N·m/rad.
    pub soil_static: Vec<[f64; 6]>,
    /// Reference point: x, height of R above the baseline.
    pub reference: (f64, f64),
    /// Moment axis height above the baseline, m.
    pub axis_m: f64,
    /// The grid.
    pub grid: Grid,
    /// Hydrodynamics.
    pub hydro: Hydro,
    /// Motions and contact forces.
    pub resp: Vec<Response>,
    /// Sectional-load RAOs.
    pub loads: Vec<SectionalLoads>,
    /// Motion RAOs at G per grid point (complex, modes 1–6).
    pub at_cog: Vec<ssmlp_core::linalg::Vec6>,
    /// RAO peaks at G per heading and mode.
    pub peaks: Vec<[Peak; 6]>,
    /// Per sea and heading.
    pub seas: Vec<SeaResult>,
    /// BM vs Hs: per heading, per Hs of the table: (max total, station).
    pub bm_vs_hs: Vec<Vec<(f64, usize)>>,
    /// Design crossing per heading: (station, Hs m) or None.
    pub crossing: Vec<Option<(usize, f64)>>,
    /// Per heading and contact, the Hs of the first sea's family at which the dynamic
    /// ground force's statistic reaches the contact's static reaction (the linear
    /// prediction of lift-off), m, or None up to the design's largest Hs.
    pub lift_off_hs: Vec<Vec<Option<f64>>>,
    /// Per heading and contact, the dynamic vertical ground force's statistic at each Hs of
    /// the BM-versus-Hs table (the first sea's family), N.
    pub ground_vs_hs: Vec<Vec<Vec<f64>>>,
    /// The infinite-frequency added mass about R (computed for the WAMIT export).
    pub added_mass_infinite: Option<[[f64; 6]; 6]>,
    /// The zero-frequency added mass about R, where the limit exists (finite depth; for the
    /// WAMIT export).
    pub added_mass_zero: Option<[[f64; 6]; 6]>,
    /// The hydrostatic and gravity restoring about R, with the static ground reaction's
    /// terms (for the WAMIT export).
    pub restoring: [[f64; 6]; 6],
    /// The allowable moment and shear at each station.
    pub allowables: crate::strength::Allowables,
    /// Per heading, the Hs of the first sea's family at which the moment, then the shear,
    /// first reaches its allowable somewhere: (station, Hs m) or None.
    pub strength_hs: Vec<[Option<(usize, f64)>; 2]>,
    /// The 2-D validity flags of the section hydrodynamics.
    pub section_flags: pipeline::SectionFlags,
    /// The water under each station as the wave stage solved it (docs/finite-depth.md §5).
    pub station_depths: Vec<StationDepth>,
    /// Worst closure residual of the sectional loads.
    pub worst_closure: f64,
    /// Smallest reciprocal condition number of the motion solves.
    pub min_rcond: f64,
    /// Warnings, as data (`Display` gives the words).
    pub warnings: Vec<Warning>,
}

/// What each 2-D section flag (`ssmlp_core::section::FLAG_*`, bit by bit) means for the
/// results, in the report's words.
pub const SECTION_FLAG_TEXT: [&str; pipeline::SECTION_FLAGS] = [
    "had σ outside the Lewis range, clipped (the Lewis area differs from the section's)",
    "have a concave Lewis bottom",
    "have Lewis tumblehome",
    "are above the solver's ξ range and use the infinite-frequency limit (no damping)",
    "have no draft (out of the water)",
    "converge poorly (energy residual above 1e-3: less accurate 2-D coefficients)",
    "have less water under the keel than the smallest keel gap and are solved with that gap",
];

/// The equilibrium of a free-floating ship in the grounded format (R = 0 at G).
pub fn floating_equilibrium(case: &Case) -> Result<Equilibrium, AnalysisError> {
    let s = &case.ship;
    let (w, xg) = (
        s.loading.total_mass(&s.hull) * s.env.gravity_m_s2,
        s.loading.lcg(&s.hull),
    );
    let (ta, tf, iterations) = loading_afloat(&s.hull, &s.loading, &s.env).at("free floating")?;
    let hydro = s.hull.hydrostatics(&s.env, ta, tf).at("hydrostatics")?;
    Ok(Equilibrium {
        hydro,
        weight: w,
        lcg: xg,
        reaction: 0.0,
        reaction_x: xg,
        distribution: Distribution::point(xg, 0.0),
        patch_length: 0.0,
        patch_breadth: 0.0,
        patch_embedment: 0.0,
        patch_x: xg,
        patch_z: 0.0,
        iterations,
        residual: 0.0,
    })
}

/// True when `case` is aground at `eq`: it has a grounding and a positive reaction there (a
/// tide level that floats her is afloat, whatever the case file says).
pub fn is_aground(case: &Case, eq: &Equilibrium) -> bool {
    case.grounding.is_some() && eq.reaction > 0.0
}

/// The wave condition of `case` at equilibrium `eq` with soil `soil` and embedment `e`
/// (no contact when afloat there).
pub fn grounded_parts(case: &Case, eq: Equilibrium, soil: soil::Soil, e: f64) -> Grounded {
    if !is_aground(case, &eq) {
        let c = Contact {
            soil,
            patch: soil::ContactPatch {
                length_m: 1.0,
                breadth_m: 1.0,
                embedment_m: 0.0,
                position: ssmlp_core::conventions::Vec3::new(0.0, 0.0, 0.0),
            },
            static_reaction_n: 0.0,
            static_reaction_x_m: 0.0,
        };
        return Grounded {
            eq,
            contacts: [c, c],
            n: 0,
        };
    }
    case.ship.grounded(eq, soil, e)
}

/// The condition for `g`, with the case's reference point, roll damping and extra terms.
pub fn condition<'a>(case: &'a Case, g: &'a Grounded) -> Result<Condition<'a>, AnalysisError> {
    let mut c = case.ship.condition(g).at("condition")?;
    c.roll_damping_fraction = case.waves.roll_damping_fraction;
    c.extra = case.waves.extra;
    c.sections = case.waves.sections;
    c.seabed = seabed(case);
    if case.waves.reference == Reference::CentreOfGravity {
        c.reference_x_m = c.body.cog_x_m;
        let wl = case
            .ship
            .hull
            .waterline_at(c.body.cog_x_m, c.draft_aft_m, c.draft_fwd_m);
        c.reference_height_m = c.body.cog_z_m - wl;
    }
    Ok(c)
}

/// The sea bed the wave stage sees (docs/finite-depth.md §5): a shelf grounding's contact is
/// the shelf the keel rests on; a pinnacle is a point and changes no depth.
pub fn seabed(case: &Case) -> Seabed {
    let (shelf_aft_x_m, shelf_fwd_x_m) = match case.grounding.map(|g| g.scenario) {
        Some(s @ (Scenario::Shelf { .. } | Scenario::PenetrableShelf { .. })) => s.contact(),
        _ => (0.0, 0.0),
    };
    Seabed {
        shelf_aft_x_m,
        shelf_fwd_x_m,
        min_gap_m: case.waves.min_gap_m,
    }
}

/// The design values (sagging negative, hogging positive) of the case's rule.
pub fn design_values(case: &Case, rule: &RuleBending) -> (f64, f64) {
    if case.design.includes_still_water {
        (rule.total_sag(), rule.total_hog())
    } else {
        (rule.wave_sag, rule.wave_hog)
    }
}

/// Which state the analysis stands on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Basis {
    /// Afloat: the free-floating equilibrium.
    Afloat,
    /// The observation itself holds the contact (two points, a shelf, water depths).
    Observed,
    /// The observation re-solved on the contact (one pinnacle seen through drafts: the
    /// drafts' own reaction centre is not on the pinnacle).
    ResolvedOnContact,
}

/// Statics only: equilibrium, still water, rule, salvage figures, tide table (`ssmlp tide`).
pub struct Statics {
    /// The equilibrium every stage uses: on the contact ([`Basis`]).
    pub eq: Equilibrium,
    /// The state the observations give as they are (the same as `eq` unless re-solved).
    pub observed: Equilibrium,
    /// How `eq` was obtained.
    pub basis: Basis,
    /// Still-water loads.
    pub still: StillWaterLoads,
    /// Rule moments.
    pub rule: RuleBending,
    /// Paik–Pedersen (k, R, largest moment).
    pub paik_pedersen: Option<(f64, f64, f64)>,
    /// Freeing force.
    pub freeing: Option<FreeingForce>,
    /// Refloat rise, m.
    pub refloat_m: Option<f64>,
    /// Neutral loading point, m.
    pub neutral_point_m: Option<f64>,
    /// Tide table.
    pub tide: Vec<TideRow>,
    /// Lightering.
    pub lighten: Vec<LightenRow>,
}

/// The statics of a case.
pub fn statics(case: &Case) -> Result<Statics, AnalysisError> {
    let s = &case.ship;
    let (observed, eq, basis) = match &case.grounding {
        Some(g) => {
            let observed = equilibrium(&s.hull, &s.loading, &s.env, g).at("equilibrium")?;
            let eq = contact_equilibrium(&s.hull, &s.loading, &s.env, g).at("equilibrium")?;
            // The same state to round-off (1e-9 of W and of L): the observation held the contact.
            let same = (eq.reaction - observed.reaction).abs() <= 1e-9 * eq.weight
                && (eq.reaction_x - observed.reaction_x).abs() <= 1e-9 * s.hull.lpp();
            let basis = if same {
                Basis::Observed
            } else {
                Basis::ResolvedOnContact
            };
            (observed, eq, basis)
        }
        None => {
            let eq = floating_equilibrium(case)?;
            (eq, eq, Basis::Afloat)
        }
    };
    let still = still_water_loads(&s.hull, &s.loading, &s.env, &eq).at("still water")?;
    let cb = rule_block_coefficient(case)?;
    let rule = rule_bending(s.hull.lpp(), 2.0 * max_half_breadth(case), cb).at("rule")?;
    let mut out = Statics {
        eq,
        observed,
        basis,
        still,
        rule,
        paik_pedersen: None,
        freeing: None,
        refloat_m: None,
        neutral_point_m: None,
        tide: Vec::new(),
        lighten: Vec::new(),
    };
    let Some(g) = &case.grounding else {
        return Ok(out);
    };
    // Paik–Pedersen (statics.md §3): the point reaction at x_R for the keel's displacement
    // there from the free-floating state.
    let (fa, ff, _) = free_floating(&s.hull, &s.env, eq.weight, eq.lcg).at("free floating")?;
    let z = s.hull.waterline_at(eq.reaction_x, fa, ff)
        - s.hull
            .waterline_at(eq.reaction_x, eq.hydro.draft_aft, eq.hydro.draft_fwd);
    if let Ok((k, r, m)) = paik_pedersen(&s.hull, &s.env, fa, ff, eq.reaction_x, z) {
        out.paik_pedersen = Some((k, r, m.max_moment()));
    }
    let sv = &case.salvage;
    out.freeing = Some(freeing(case, &eq)?);
    out.refloat_m = refloat_rise(&s.hull, &s.loading, &s.env, g).ok();
    if let Scenario::Pinnacle { x, .. } = g.scenario {
        out.neutral_point_m = neutral_loading_point(&eq, x);
    }
    for &h in &sv.tides_m {
        out.tide.push(tide_row(case, g, h)?);
    }
    for options in lightering_plans(sv.lighten.len()) {
        out.lighten.push(lighten_row(case, g, options)?);
    }
    Ok(out)
}

/// The freeing force (μR + slope + adhesion over the patch) of the state `eq`.
fn freeing(case: &Case, eq: &Equilibrium) -> Result<FreeingForce, AnalysisError> {
    let sv = &case.salvage;
    freeing_force(
        eq.reaction,
        sv.bottom,
        // 0 asks the core for the bottom's typical value.
        sv.friction.unwrap_or(0.0),
        sv.slope_rad,
        sv.adhesion_pa,
        eq.patch_length * eq.patch_breadth,
    )
    .at("freeing force")
}

/// The tide table's row at level `h`, m.
fn tide_row(case: &Case, g: &Grounding, h: f64) -> Result<TideRow, AnalysisError> {
    let s = &case.ship;
    let afloat = |max_moment| TideRow {
        level_m: h,
        eq: None,
        max_moment,
        freeing: None,
        stability: None,
    };
    match tide_equilibrium(&s.hull, &s.loading, &s.env, g, h) {
        Ok(e) if e.reaction > 0.0 => {
            let sl = still_water_loads(&s.hull, &s.loading, &s.env, &e).at("tide")?;
            Ok(TideRow {
                level_m: h,
                eq: Some(e),
                max_moment: sl.max_moment(),
                freeing: Some(freeing(case, &e)?),
                // R ≥ W: nothing floats, no waterplane to be stable on.
                stability: stability_aground(&e, s.loading.kg).ok(),
            })
        }
        Ok(_) | Err(Error::NotAground { .. }) => Ok(afloat(0.0)),
        Err(Error::ReactionOutsideContact { .. }) => Ok(afloat(f64::NAN)),
        Err(e) => Err(AnalysisError {
            stage: "tide",
            error: e,
        }),
    }
}

/// The sets of lightering options the report tries: each alone, then every combination of
/// two or more (up to [`MAX_COMBINED_OPTIONS`] options; beyond, all of them together).
pub fn lightering_plans(n: usize) -> Vec<Vec<usize>> {
    let mut plans: Vec<Vec<usize>> = (0..n).map(|i| vec![i]).collect();
    if n <= MAX_COMBINED_OPTIONS {
        let mut combined: Vec<Vec<usize>> = (1u32..1 << n)
            .filter(|m| m.count_ones() >= 2)
            .map(|m| (0..n).filter(|&i| m & (1 << i) != 0).collect())
            .collect();
        combined.sort_by_key(|c| c.len());
        plans.extend(combined);
    } else {
        plans.push((0..n).collect());
    }
    plans
}

/// The reaction and refloat level after taking off the lightering `options` together.
fn lighten_row(
    case: &Case,
    g: &Grounding,
    options: Vec<usize>,
) -> Result<LightenRow, AnalysisError> {
    let s = &case.ship;
    let picked: Vec<&crate::case::Lighten> = options
        .iter()
        .filter_map(|&i| case.salvage.lighten.get(i))
        .collect();
    let removals: Vec<Removal> = picked
        .iter()
        .map(|l| Removal {
            mass: l.mass_kg,
            x: l.x_m,
        })
        .collect();
    let mass_kg: f64 = removals.iter().map(|r| r.mass).sum();
    let x_m = if mass_kg != 0.0 {
        removals.iter().map(|r| r.mass * r.x).sum::<f64>() / mass_kg
    } else {
        0.0
    };
    let out = lightened(&s.hull, &s.loading, &s.env, g, &removals).at("lightering")?;
    Ok(LightenRow {
        name: picked
            .iter()
            .map(|l| l.name.as_str())
            .collect::<Vec<_>>()
            .join(" + "),
        options,
        mass_kg,
        x_m,
        change_n: out.change,
        refloats: out.refloats,
        refloat_rise_m: out.refloat_rise,
    })
}

/// The stations a warning names, as data: their indices and positions (SI), and the units
/// they are written in.
#[derive(Debug, Clone, PartialEq)]
pub struct Stations {
    /// Hull station indices, from 0.
    pub indices: Vec<usize>,
    /// Their x in the hull's datum, m.
    pub x_m: Vec<f64>,
    /// The case's units, which the text speaks.
    pub units: crate::unit_system::UnitSystem,
}

impl Stations {
    /// The stations of `mask` (bit i: station i) of the case's hull.
    pub fn of(case: &Case, mask: u64) -> Stations {
        let xs = case.ship.hull.stations();
        let indices: Vec<usize> = (0..64).filter(|i| mask & (1u64 << i) != 0).collect();
        let x_m = indices
            .iter()
            .map(|&i| xs.get(i).copied().unwrap_or(0.0))
            .collect();
        Stations {
            indices,
            x_m,
            units: case.units,
        }
    }
}

/// "stations 3, 4 (x 12.000, 16.000 ft)", numbered from 1; more than eight give the first
/// and the last ("stations 1 … 41").
impl std::fmt::Display for Stations {
    fn fmt(&self, o: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let u = self.units;
        let n = self.indices.len();
        let show: Vec<usize> = if n > 8 {
            vec![0, n - 1]
        } else {
            (0..n).collect()
        };
        let sep = if n > 8 { " … " } else { ", " };
        let numbers: Vec<String> = show
            .iter()
            .map(|&k| (self.indices[k] + 1).to_string())
            .collect();
        let positions: Vec<String> = show
            .iter()
            .map(|&k| format!("{:.3}", u.len(self.x_m[k])))
            .collect();
        write!(
            o,
            "station{} {} (x {} {})",
            if n == 1 { "" } else { "s" },
            numbers.join(sep),
            positions.join(sep),
            u.length()
        )
    }
}

/// The soil model's validity flags in words.
pub const SOIL_FLAG_TEXT: [(u32, &str); 4] = [
    (
        foundation::FLAG_EMBEDMENT_EXTRAPOLATED,
        "embedment ratio beyond the fitted range (extrapolated)",
    ),
    (
        foundation::FLAG_ASPECT_EXTRAPOLATED,
        "patch aspect ratio beyond the fitted range (extrapolated)",
    ),
    (
        foundation::FLAG_FREQUENCY_EXTRAPOLATED,
        "dimensionless frequency a0 beyond the fitted range (extrapolated)",
    ),
    (
        foundation::FLAG_PSI_CAPPED,
        "ψ = Vp/Vs capped at 2.5 (ν near 0.5)",
    ),
];

/// The words of the soil flags set in `flags`.
pub fn soil_flag_words(flags: u32) -> Vec<&'static str> {
    SOIL_FLAG_TEXT
        .iter()
        .filter(|(bit, _)| flags & bit != 0)
        .map(|(_, text)| *text)
        .collect()
}

/// Largest half-breadth of the hull, m.
pub fn max_half_breadth(case: &Case) -> f64 {
    let h = &case.ship.hull;
    (0..h.stations().len())
        .map(|i| h.half_breadth(i, h.depth))
        .fold(0.0, f64::max)
}

/// Run the whole case.
pub fn run(case: &Case) -> Result<Results, AnalysisError> {
    let st = statics(case)?;
    let s = &case.ship;
    let g = grounded_parts(case, st.eq, case.soil.soil, case.soil.embedment_m);
    let cond = condition(case, &g)?;
    let station_depths: Vec<StationDepth> = (0..s.hull.stations().len())
        .map(|i| match case.waves.sections {
            SectionMethod::CloseFit => station_depth(&cond, i),
            SectionMethod::Lewis => StationDepth::default(),
        })
        .collect();
    let grid = case.waves.grid.clone();
    let hydro = pipeline::hydrodynamics(&cond, &grid).at("hydrodynamics")?;
    let (added_mass_infinite, added_mass_zero) = if case.export.wamit {
        (
            Some(pipeline::added_mass_infinite(&cond).at("infinite-frequency added mass")?),
            pipeline::added_mass_zero(&cond).at("zero-frequency added mass")?,
        )
    } else {
        (None, None)
    };
    let restoring = ssmlp_core::dynamics::restoring(&cond).at("restoring")?;
    let resp = pipeline::responses(&cond, &grid, &hydro).at("motions")?;
    let r_z = s
        .hull
        .waterline_at(cond.reference_x_m, cond.draft_aft_m, cond.draft_fwd_m)
        + cond.reference_height_m;
    let axis_m = case.waves.moment_axis_m.unwrap_or(s.hull.waterline_at(
        cond.reference_x_m,
        cond.draft_aft_m,
        cond.draft_fwd_m,
    ));
    let loads = pipeline::loads(&cond, &s.loading, &grid, &hydro, &resp, axis_m).at("loads")?;
    let b = cond.body;
    let at_cog: Vec<_> = resp
        .iter()
        .map(|r| r.motion_at(&cond, b.cog_x_m, 0.0, b.cog_z_m))
        .collect();
    let peaks = peaks(&grid, &at_cog);
    let n = st.still.n;
    let still: Vec<f64> = st.still.moment[..n].to_vec();
    let still_shear: Vec<f64> = st.still.shear[..n].to_vec();
    let design = design_values(case, &st.rule);
    let allowables = crate::strength::allowables(case, &st.rule, design).at("allowables")?;
    let contacts = g.contacts[..g.n].to_vec();
    let wave = WaveStage {
        case,
        grid: &grid,
        loads: &loads,
        resp: &resp,
        at_cog: &at_cog,
        contacts: &contacts,
        still: &still,
        still_shear: &still_shear,
        allowables: &allowables,
        design,
    };
    let seas = wave.sea_results()?;
    let HsTables {
        bm_vs_hs,
        crossing,
        lift_off_hs,
        strength_hs,
        ground_vs_hs,
    } = wave.hs_tables()?;
    let top = grid.omegas.last().copied().unwrap_or(0.0);
    let mut soil_flags = Vec::new();
    let mut soil_static = Vec::new();
    for c in &contacts {
        let hi = soil::impedance_at_base(&c.soil, &c.patch, top).at("soil")?;
        let lo = soil::impedance_at_base(&c.soil, &c.patch, 0.0).at("soil")?;
        soil_flags.push(hi.1.flags | lo.1.flags);
        soil_static.push(core::array::from_fn(|i| lo.0[i][i].re));
    }
    let worst_closure = loads
        .iter()
        .map(SectionalLoads::worst_closure)
        .fold(0.0, f64::max);
    let min_rcond = resp.iter().map(|r| r.rcond).fold(f64::INFINITY, f64::min);
    let section_flags = hydro.section_flags(&grid);
    let warnings = warnings(
        case,
        &st,
        &Validity {
            section_flags: &section_flags,
            soil_flags: &soil_flags,
            worst_closure,
            min_rcond,
            seas: &seas,
            contacts: &contacts,
        },
    );
    Ok(Results {
        grounded: case.grounding.is_some(),
        design,
        contacts,
        soil_flags,
        soil_static,
        reference: (cond.reference_x_m, r_z),
        axis_m,
        grid,
        hydro,
        resp,
        loads,
        at_cog,
        peaks,
        seas,
        bm_vs_hs,
        lift_off_hs,
        ground_vs_hs,
        added_mass_infinite,
        added_mass_zero,
        restoring,
        allowables,
        strength_hs,
        crossing,
        section_flags,
        station_depths,
        worst_closure,
        min_rcond,
        warnings,
        statics: st,
    })
}

/// The motion RAOs' peaks at G per heading and mode: the largest |RAO| over the grid and
/// its frequency.
fn peaks(grid: &Grid, at_cog: &[ssmlp_core::linalg::Vec6]) -> Vec<[Peak; 6]> {
    (0..grid.headings.len())
        .map(|ih| {
            core::array::from_fn(|m| {
                (0..grid.omegas.len()).fold(
                    Peak {
                        value: 0.0,
                        omega: 0.0,
                    },
                    |p, io| {
                        let v = at_cog[grid.index(io, ih)][m].norm();
                        if v > p.value {
                            Peak {
                                value: v,
                                omega: grid.omegas[io],
                            }
                        } else {
                            p
                        }
                    },
                )
            })
        })
        .collect()
}

/// What the statistics of the wave stage are taken from: the case, the grid, the sectional
/// loads, responses and motions at G, the contacts, the still-water shear and moment, the
/// allowables and the design moments.
struct WaveStage<'a> {
    case: &'a Case,
    grid: &'a Grid,
    loads: &'a [SectionalLoads],
    resp: &'a [Response],
    at_cog: &'a [ssmlp_core::linalg::Vec6],
    contacts: &'a [Contact],
    still: &'a [f64],
    still_shear: &'a [f64],
    allowables: &'a crate::strength::Allowables,
    design: (f64, f64),
}

/// The tables over the first sea's Hs, per heading (see [`Results`]).
struct HsTables {
    bm_vs_hs: Vec<Vec<(f64, usize)>>,
    crossing: Vec<Option<(usize, f64)>>,
    lift_off_hs: Vec<Vec<Option<f64>>>,
    strength_hs: Vec<[Option<(usize, f64)>; 2]>,
    ground_vs_hs: Vec<Vec<Vec<f64>>>,
}

impl WaveStage<'_> {
    /// The bending moment along the ship in one sea at one heading (hydrodynamics.md §9).
    fn in_sea(
        &self,
        ih: usize,
        spec: &ssmlp_core::spectra::Spectrum,
        which: Statistic,
    ) -> Result<pipeline::MomentInSea, Error> {
        pipeline::moment_in_sea(
            self.grid,
            self.loads,
            ih,
            self.still,
            spec,
            self.case.ship.env.gravity_m_s2,
            self.case.waves.duration_s,
            which,
        )
    }

    /// Every sea at every heading: moment and shear against the allowables, the significant
    /// moment, the motions at G and each contact's ground force.
    fn sea_results(&self) -> Result<Vec<SeaResult>, AnalysisError> {
        let (case, grid, loads, resp, at_cog) =
            (self.case, self.grid, self.loads, self.resp, self.at_cog);
        let (still_shear, allowables) = (self.still_shear, self.allowables);
        let gacc = case.ship.env.gravity_m_s2;
        let nh = grid.headings.len();
        let in_sea = |ih: usize, spec: &ssmlp_core::spectra::Spectrum, which: Statistic| {
            self.in_sea(ih, spec, which)
        };
        let mut seas = Vec::new();
        for (is, sea) in case.seas.iter().enumerate() {
            let spec = sea.spectrum();
            let statistic = pipeline::SeaStatistic {
                spectrum: &spec,
                gravity: gacc,
                duration_s: case.waves.duration_s,
                which: case.waves.statistic,
            };
            for ih in 0..nh {
                let moment = in_sea(ih, &spec, case.waves.statistic).at("statistics")?;
                let shear = pipeline::load_in_sea(
                    grid,
                    loads,
                    ih,
                    still_shear,
                    &statistic,
                    pipeline::VerticalLoad::Shear,
                )
                .at("statistics")?;
                let checks = [
                    crate::strength::worst(&moment, allowables, pipeline::VerticalLoad::Moment),
                    crate::strength::worst(&shear, allowables, pipeline::VerticalLoad::Shear),
                ];
                let moment_significant = in_sea(ih, &spec, Statistic::Significant)
                    .at("statistics")?
                    .wave;
                let stat = |rao: Vec<f64>| {
                    response_statistics(&grid.omegas, &rao, &spec, gacc, case.waves.duration_s)
                        .at("statistics")
                };
                let mode = |m: usize| -> Vec<f64> {
                    (0..grid.omegas.len())
                        .map(|io| at_cog[grid.index(io, ih)][m].norm())
                        .collect()
                };
                let motions = [stat(mode(2))?, stat(mode(3))?, stat(mode(4))?];
                let mut ground = Vec::new();
                for c in 0..self.contacts.len() {
                    let rao = (0..grid.omegas.len())
                        .map(|io| resp[grid.index(io, ih)].contact_force[c][2].norm())
                        .collect();
                    ground.push(stat(rao)?);
                }
                seas.push(SeaResult {
                    sea: is,
                    heading: ih,
                    moment,
                    shear,
                    checks,
                    moment_significant,
                    motions,
                    ground,
                });
            }
        }
        Ok(seas)
    }

    /// Over the first sea's Hs, per heading: the largest total moment, the design crossing,
    /// the Hs that reaches each allowable, each contact's ground force and its lift-off Hs.
    fn hs_tables(&self) -> Result<HsTables, AnalysisError> {
        let (case, grid, loads, resp) = (self.case, self.grid, self.loads, self.resp);
        let (still, still_shear, allowables, design) =
            (self.still, self.still_shear, self.allowables, self.design);
        let gacc = case.ship.env.gravity_m_s2;
        let nh = grid.headings.len();
        let in_sea = |ih: usize, spec: &ssmlp_core::spectra::Spectrum, which: Statistic| {
            self.in_sea(ih, spec, which)
        };
        let mut bm_vs_hs = Vec::new();
        let mut crossing = Vec::new();
        let mut lift_off_hs = Vec::new();
        let mut strength_hs = Vec::new();
        let mut ground_vs_hs = Vec::new();
        if let Some(sea) = case.seas.first() {
            let base = sea.spectrum();
            let statistic = pipeline::SeaStatistic {
                spectrum: &base,
                gravity: gacc,
                duration_s: case.waves.duration_s,
                which: case.waves.statistic,
            };
            for ih in 0..nh {
                let reached = |load, still: &[f64]| {
                    crate::strength::hs_reached(
                        grid,
                        loads,
                        ih,
                        still,
                        allowables,
                        load,
                        &base,
                        &statistic,
                        case.design.hs_max_m,
                    )
                    .at("allowable Hs")
                };
                strength_hs.push([
                    reached(pipeline::VerticalLoad::Moment, still)?,
                    reached(pipeline::VerticalLoad::Shear, still_shear)?,
                ]);
                let mut row = Vec::new();
                for &hs in &case.design.hs_table_m {
                    let spec = base.with_hs(hs).at("BM vs Hs")?;
                    let m = in_sea(ih, &spec, case.waves.statistic).at("BM vs Hs")?;
                    row.push((m.max_total, m.max_station));
                }
                bm_vs_hs.push(row);
                let mut best: Option<(usize, f64)> = None;
                for d in [design.0, design.1] {
                    let c = pipeline::design_crossing(
                        grid,
                        loads,
                        ih,
                        still,
                        &base,
                        gacc,
                        case.waves.duration_s,
                        case.waves.statistic,
                        d,
                        case.design.hs_max_m,
                    )
                    .at("design crossing")?;
                    if let Some((k, hs)) = c {
                        if best.is_none_or(|(_, b)| hs < b) {
                            best = Some((k, hs));
                        }
                    }
                }
                crossing.push(best);
                let mut per_contact = Vec::new();
                let mut force_by_hs = Vec::new();
                for (c, contact) in self.contacts.iter().enumerate() {
                    let rao: Vec<f64> = (0..grid.omegas.len())
                        .map(|io| resp[grid.index(io, ih)].contact_force[c][2].norm())
                        .collect();
                    let mut by_hs = Vec::new();
                    for &hs in &case.design.hs_table_m {
                        let spec = base.with_hs(hs).at("ground force vs Hs")?;
                        let st = response_statistics(
                            &grid.omegas,
                            &rao,
                            &spec,
                            gacc,
                            case.waves.duration_s,
                        )
                        .at("ground force vs Hs")?;
                        by_hs.push(st.amplitude(case.waves.statistic));
                    }
                    force_by_hs.push(by_hs);
                    // A contact that carries nothing opens in any sea.
                    let hs = if contact.static_reaction_n > 0.0 {
                        hs_at_design(
                            &grid.omegas,
                            &rao,
                            &base,
                            gacc,
                            case.waves.duration_s,
                            case.waves.statistic,
                            0.0,
                            contact.static_reaction_n,
                            case.design.hs_max_m,
                        )
                        .at("lift-off Hs")?
                    } else {
                        Some(0.0)
                    };
                    per_contact.push(hs);
                }
                lift_off_hs.push(per_contact);
                ground_vs_hs.push(force_by_hs);
            }
        }
        Ok(HsTables {
            bm_vs_hs,
            crossing,
            lift_off_hs,
            strength_hs,
            ground_vs_hs,
        })
    }
}

/// The figures the warnings are drawn from, besides the case and the statics.
struct Validity<'a> {
    section_flags: &'a pipeline::SectionFlags,
    soil_flags: &'a [u32],
    worst_closure: f64,
    min_rcond: f64,
    seas: &'a [SeaResult],
    contacts: &'a [Contact],
}

/// A warning of a finished analysis: what a person must know to trust the numbers, as
/// data; the report and `results.json` render it in words (`Display`).
#[derive(Debug, Clone, PartialEq)]
pub enum Warning {
    /// A plausibility warning of the case file, with its file, line and field.
    Case(crate::case::CaseError),
    /// A section flag that depends on the frequency (the asymptote, poor convergence):
    /// `count` of `solved` section-frequencies, from `from_omega` rad/s, at the stations `at`.
    SectionsByFrequency {
        /// What the flag says, in words.
        what: &'static str,
        /// Section-frequencies flagged.
        count: usize,
        /// Section-frequencies solved.
        solved: usize,
        /// The lowest flagged frequency, rad/s.
        from_omega: f64,
        /// The stations.
        at: Stations,
    },
    /// A section flag of the shape: `count` of `stations` stations, at `at`.
    SectionsByShape {
        /// What the flag says, in words.
        what: &'static str,
        /// Stations flagged.
        count: usize,
        /// Stations solved.
        stations: usize,
        /// The stations.
        at: Stations,
    },
    /// The hull is outside the rule's 90–500 m: its C1 is extrapolated.
    RuleLength {
        /// L, m.
        lpp_m: f64,
        /// The extrapolated C1.
        c1: f64,
    },
    /// A soil validity flag of a contact (1-based).
    Soil {
        /// The contact, from 1.
        contact: usize,
        /// The flag in words.
        what: &'static str,
    },
    /// The sectional loads do not close at the bow.
    Closure {
        /// The worst relative residual.
        residual: f64,
    },
    /// The motion system is nearly singular somewhere on the grid.
    NearlySingular {
        /// The smallest reciprocal condition number.
        rcond: f64,
    },
    /// Free floating without viscous roll damping.
    NoRollDamping,
    /// The linear ground force would pull in these seas and headings (sea name, degrees).
    LiftOff(Vec<(String, f64)>),
    /// The equilibrium's moment residual after its iterations.
    Equilibrium {
        /// The residual, relative to W·L.
        residual: f64,
        /// Newton iterations.
        iterations: u32,
    },
    /// No refloat level was found.
    NoRefloat,
}

impl std::fmt::Display for Warning {
    fn fmt(&self, o: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Warning::Case(w) => write!(o, "case: {w}"),
            Warning::SectionsByFrequency {
                what,
                count,
                solved,
                from_omega,
                at,
            } => write!(
                o,
                "section hydrodynamics: {count} of {solved} section-frequencies {what}, from ω = {from_omega:.2} rad/s, {at}"
            ),
            Warning::SectionsByShape {
                what,
                count,
                stations,
                at,
            } => write!(
                o,
                "section hydrodynamics: {count} of {stations} stations {what}: {at}"
            ),
            Warning::RuleLength { lpp_m, c1 } => write!(
                o,
                "rule: L = {lpp_m:.1} m is outside the 90–500 m of the IACS/ABS C1 formula; C1 = {c1:.3} is extrapolated"
            ),
            Warning::Soil { contact, what } => write!(o, "soil, contact {contact}: {what}"),
            Warning::Closure { residual } => write!(
                o,
                "sectional loads: the shear or moment does not close at the bow (residual {residual:.2e}): the rigid body disagrees with the loading"
            ),
            Warning::NearlySingular { rcond } => write!(
                o,
                "motions: the 6×6 system is nearly singular somewhere on the grid (rcond {rcond:.1e})"
            ),
            Warning::NoRollDamping => write!(
                o,
                "free floating without viscous roll damping: the roll peak is potential-flow only (set waves.roll_damping_fraction)"
            ),
            Warning::LiftOff(cases) => {
                let cases: Vec<String> = cases
                    .iter()
                    .map(|(sea, deg)| format!("\"{sea}\" at {deg:.0}°"))
                    .collect();
                write!(
                    o,
                    "ground contact: the most probable maximum dynamic ground force exceeds the static reaction (the hull would lift off, outside the linear model) in {}",
                    cases.join(", ")
                )
            }
            Warning::Equilibrium {
                residual,
                iterations,
            } => write!(
                o,
                "equilibrium: moment residual {residual:.1e} of W·L after {iterations} iterations"
            ),
            Warning::NoRefloat => write!(o, "refloat level: not found"),
        }
    }
}

/// The warnings of a finished analysis: the case's own, then every flag and residual a
/// person must know of to trust the numbers.
fn warnings(case: &Case, st: &Statics, v: &Validity) -> Vec<Warning> {
    let (section_flags, soil_flags, seas, contacts) =
        (v.section_flags, v.soil_flags, v.seas, v.contacts);
    let grid = &case.waves.grid;
    let mut warnings: Vec<Warning> = case.warnings.iter().cloned().map(Warning::Case).collect();
    let n_omegas = grid.omegas.len().max(1);
    for (b, what) in SECTION_FLAG_TEXT.iter().enumerate() {
        let n = section_flags.count[b];
        if n == 0 {
            continue;
        }
        // σ, concavity, tumblehome and draft belong to the shape: count stations; the
        // asymptote and the convergence depend on the frequency.
        let by_frequency = (1 << b) & (FLAG_ASYMPTOTE | FLAG_POOR_CONVERGENCE) != 0;
        let at = Stations::of(case, section_flags.stations[b]);
        warnings.push(if by_frequency {
            Warning::SectionsByFrequency {
                what,
                count: n,
                solved: section_flags.solved,
                from_omega: section_flags.from_omega[b],
                at,
            }
        } else {
            Warning::SectionsByShape {
                what,
                count: n.div_ceil(n_omegas),
                stations: section_flags.solved / n_omegas,
                at,
            }
        });
    }
    if st.rule.flags & ssmlp_core::rules::FLAG_LENGTH_OUT_OF_RANGE != 0 {
        warnings.push(Warning::RuleLength {
            lpp_m: case.ship.hull.lpp(),
            c1: st.rule.c1,
        });
    }
    for (i, &f) in soil_flags.iter().enumerate() {
        for what in soil_flag_words(f) {
            warnings.push(Warning::Soil {
                contact: i + 1,
                what,
            });
        }
    }
    if v.worst_closure > 1e-6 {
        warnings.push(Warning::Closure {
            residual: v.worst_closure,
        });
    }
    if v.min_rcond < 1e-10 {
        warnings.push(Warning::NearlySingular { rcond: v.min_rcond });
    }
    if contacts.is_empty() && case.grounding.is_none() && case.waves.roll_damping_fraction == 0.0 {
        warnings.push(Warning::NoRollDamping);
    }
    let lifts: Vec<(String, f64)> = seas
        .iter()
        .filter(|sr| {
            sr.ground
                .iter()
                .zip(contacts)
                .any(|(st, c)| st.most_probable_maximum > c.static_reaction_n)
        })
        .map(|sr| {
            (
                case.seas[sr.sea].name.clone(),
                grid.headings[sr.heading].to_degrees(),
            )
        })
        .collect();
    if !lifts.is_empty() {
        warnings.push(Warning::LiftOff(lifts));
    }
    if st.eq.residual > 1e-9 {
        warnings.push(Warning::Equilibrium {
            residual: st.eq.residual,
            iterations: st.eq.iterations,
        });
    }
    if case.grounding.is_some() && st.refloat_m.is_none() {
        warnings.push(Warning::NoRefloat);
    }
    warnings
}

/// The block coefficient of the rule moments (statics.md §4): the case's
/// `design.block_coefficient`, or the hull's own at the drafts the statics start from (the
/// observed drafts, else the loading's free-floating drafts): ∇/(L B T), B the midship beam
/// at the deeper draft and T the mean draft.
pub fn rule_block_coefficient(case: &Case) -> Result<f64, AnalysisError> {
    if let Some(cb) = case.design.block_coefficient {
        return Ok(cb);
    }
    let ship = &case.ship;
    let (aft, fwd) = starting_drafts(case);
    let hydro = ship.hull.hydrostatics(&ship.env, aft, fwd).at("hull")?;
    let deeper = hydro.draft_aft.max(hydro.draft_fwd);
    let b = 2.0
        * ship
            .hull
            .half_breadth(ship.hull.stations().len() / 2, deeper);
    let t = 0.5 * (hydro.draft_aft + hydro.draft_fwd);
    Ok((hydro.volume / (ship.hull.lpp() * b * t)).clamp(0.0, 1.0))
}

/// The drafts the statics start from: the observed ones, else the loading's free-floating
/// drafts (half the depth if there are none).
fn starting_drafts(case: &Case) -> (f64, f64) {
    if let Some(Grounding {
        observation: ssmlp_core::statics::Observation::Drafts { aft, fwd },
        ..
    }) = case.grounding
    {
        return (aft, fwd);
    }
    let ship = &case.ship;
    loading_afloat(&ship.hull, &ship.loading, &ship.env)
        .map(|(a, f, _)| (a, f))
        .unwrap_or((0.5 * ship.hull.depth, 0.5 * ship.hull.depth))
}

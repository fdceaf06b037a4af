//! Case files: a TOML description of one stranded ship — hull, loading,
//! water, grounding and its observations, soil and embedment, frequencies, headings, sea
//! states, salvage what-ifs, sweep axes, exports — in the units its `[units]` block names.
//!
//! Reading is two steps. [`RawCase`] is what serde reads, every value carrying its place in
//! the file (`toml::Spanned`). [`Case::from_str`] then checks every field and converts to SI;
//! each error names the file, the line and the field, and says what is allowed
//! ([`CaseError`]). The field-by-field reference is `cases/README.md`.

use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use crate::paper::Ship;
use crate::pipeline::Grid;
use crate::unit_system::UnitSystem;
use ssmlp_core::dynamics::{ExtraTerms, SectionMethod};
use ssmlp_core::environment::Environment;
use ssmlp_core::hull::{Hull, MAX_OFFSETS, MAX_STATIONS};
use ssmlp_core::loading::Loading;
use ssmlp_core::soil::{Soil, SoilKind};
use ssmlp_core::spectra::{Spectrum, Statistic, THREE_HOURS_S};
use ssmlp_core::statics::salvage::Bottom;
use ssmlp_core::statics::{Grounding, Observation, Scenario};

type S<T> = Spanned<T>;
type Num = Option<S<f64>>;

/// A problem with a case file: where it is and what is allowed.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseError {
    /// The file.
    pub file: String,
    /// Line, 1-based (0: the file as a whole).
    pub line: usize,
    /// The field, as a dotted path (`hull.length`).
    pub field: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl std::fmt::Display for CaseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line > 0 {
            write!(
                f,
                "{}:{}: {}: {}",
                self.file, self.line, self.field, self.message
            )
        } else {
            write!(f, "{}: {}: {}", self.file, self.field, self.message)
        }
    }
}

impl std::error::Error for CaseError {}

// ---------------------------------------------------------------------------------------
// What serde reads.

/// The file as read, before any check.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCase {
    title: Option<S<String>>,
    units: S<RawUnits>,
    environment: Option<S<RawEnvironment>>,
    hull: S<RawHull>,
    loading: S<RawLoading>,
    grounding: Option<S<RawGrounding>>,
    soil: Option<S<RawSoil>>,
    waves: Option<S<RawWaves>>,
    #[serde(default)]
    sea: Vec<S<RawSea>>,
    design: Option<S<RawDesign>>,
    salvage: Option<S<RawSalvage>>,
    sweep: Option<S<RawSweep>>,
    export: Option<S<RawExport>>,
    simulation: Option<S<RawSimulation>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawUnits {
    system: S<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEnvironment {
    water_density: Num,
    gravity: Num,
    water_depth: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHull {
    #[serde(rename = "type")]
    kind: S<String>,
    length: Num,
    breadth: Num,
    depth: Num,
    stations: Option<S<i64>>,
    draft: Num,
    block_coefficient: Num,
    waterplane_coefficient: Num,
    midship_coefficient: Num,
    x_ap: Num,
    x_fp: Num,
    offsets_csv: Option<S<String>>,
    station: Option<Vec<S<RawStation>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStation {
    x: S<f64>,
    z: S<Vec<f64>>,
    y: S<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLoading {
    weight: S<String>,
    distribution: Option<S<String>>,
    draft_aft: Num,
    draft_fwd: Num,
    mass: Num,
    kg: S<f64>,
    roll_gyradius: S<f64>,
    pitch_gyradius: Num,
    yaw_gyradius: Num,
    item: Option<Vec<S<RawItem>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawItem {
    name: Option<S<String>>,
    mass: S<f64>,
    x_start: S<f64>,
    x_end: S<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGrounding {
    scenario: S<String>,
    x: Num,
    length: Num,
    x1: Num,
    x2: Num,
    x_start: Num,
    x_end: Num,
    embedment: Num,
    contact_breadth: Num,
    observed: S<RawObserved>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObserved {
    draft_aft: Num,
    draft_fwd: Num,
    draft_aft_x: Num,
    draft_fwd_x: Num,
    depth_first: Num,
    depth_second: Num,
    rise: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSoil {
    preset: Option<S<String>>,
    shear_modulus: Num,
    poisson_ratio: Num,
    density: Num,
    hysteretic_damping: Num,
    embedment: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWaves {
    omega_from: S<f64>,
    omega_step: S<f64>,
    omega_count: S<i64>,
    headings: S<Vec<f64>>,
    reference: Option<S<String>>,
    roll_damping_fraction: Num,
    moment_axis: Num,
    duration_hours: Num,
    statistic: Option<S<String>>,
    sections: Option<S<String>>,
    min_gap: Num,
    extra_damping_si: Option<S<Vec<Vec<f64>>>>,
    extra_stiffness_si: Option<S<Vec<Vec<f64>>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSea {
    name: Option<S<String>>,
    spectrum: S<String>,
    hs: Num,
    tp: Num,
    tz: Num,
    t1: Num,
    gamma: Num,
    wind_speed: Num,
    table: Option<S<Vec<[f64; 2]>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDesign {
    compare: Option<S<String>>,
    block_coefficient: Num,
    hs_max: Num,
    hs_table: Option<S<Vec<f64>>>,
    allowable: Option<Vec<S<RawAllowable>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAllowable {
    x: S<f64>,
    moment_hog: S<f64>,
    moment_sag: S<f64>,
    shear: S<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSalvage {
    bottom: Option<S<String>>,
    friction: Num,
    slope_deg: Num,
    adhesion: Num,
    bollard_pull: Num,
    tide_from: Num,
    tide_to: Num,
    tide_step: Num,
    lighten: Option<Vec<S<RawLighten>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLighten {
    name: Option<S<String>>,
    mass: S<f64>,
    x: S<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSweep {
    soils: Option<S<Vec<String>>>,
    embedments: Option<S<Vec<f64>>>,
    headings: Option<S<Vec<f64>>>,
    seas: Option<S<Vec<String>>>,
    tides: Option<S<Vec<f64>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSimulation {
    cuts: Option<S<Vec<f64>>>,
    components: Option<S<i64>>,
    friction: Num,
    lift_off: Option<S<bool>>,
    seed: Option<S<i64>>,
    ramp: Num,
    hours: Num,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawExport {
    wamit: Option<S<bool>>,
    ulen: Num,
}

// ---------------------------------------------------------------------------------------
// What the program runs on (SI).

/// Where the motions' reference point R goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reference {
    /// On the grounded waterline above the centre of ground reaction (the paper's choice;
    /// free floating: above the centre of gravity).
    Reaction,
    /// At the centre of gravity.
    CentreOfGravity,
}

/// A sea state of the case.
#[derive(Debug, Clone, PartialEq)]
pub struct Sea {
    /// Its name in reports.
    pub name: String,
    /// The family and its parameters.
    pub kind: SeaKind,
}

/// The spectrum families a case can name (owned, unlike the core's borrowed table).
#[derive(Debug, Clone, PartialEq)]
pub enum SeaKind {
    /// A parametric spectrum of the core.
    Parametric(Spectrum<'static>),
    /// A tabulated one: ω rad/s, density m²·s/rad.
    Table(Vec<f64>, Vec<f64>),
}

impl Sea {
    /// The core's spectrum.
    pub fn spectrum(&self) -> Spectrum<'_> {
        match &self.kind {
            SeaKind::Parametric(s) => *s,
            SeaKind::Table(w, d) => Spectrum::Tabulated {
                omega: w,
                density: d,
            },
        }
    }

    /// Its significant wave height, m (by its parameters, or 4√m0 of the table).
    pub fn hs_m(&self, gravity: f64) -> f64 {
        self.spectrum().significant_height(gravity)
    }
}

/// A lightering what-if: remove `mass_kg` at `x_m`.
#[derive(Debug, Clone, PartialEq)]
pub struct Lighten {
    /// Its name.
    pub name: String,
    /// Mass removed, kg.
    pub mass_kg: f64,
    /// Where, m (hull datum).
    pub x_m: f64,
}

/// Salvage inputs: bottom for the freeing force, tide table, lightering.
#[derive(Debug, Clone, PartialEq)]
pub struct Salvage {
    /// The bottom type.
    pub bottom: Bottom,
    /// Friction coefficient; `None`: the bottom's typical value.
    pub friction: Option<f64>,
    /// Slope to pull up, rad.
    pub slope_rad: f64,
    /// Clay adhesion s_u, Pa.
    pub adhesion_pa: f64,
    /// The pull the salvors can apply (tugs and beach gear together), N, if the case says.
    pub bollard_pull_n: Option<f64>,
    /// Tide levels relative to the observed state, m.
    pub tides_m: Vec<f64>,
    /// Lightering what-ifs.
    pub lighten: Vec<Lighten>,
}

/// One read-out point of the permissible seagoing loads (still water + wave), magnitudes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AllowableRow {
    /// Position, m (hull datum).
    pub x_m: f64,
    /// Permissible hogging moment, N·m.
    pub moment_hog_nm: f64,
    /// Permissible sagging moment (a magnitude), N·m.
    pub moment_sag_nm: f64,
    /// Permissible shear force (a magnitude, either sign), N.
    pub shear_n: f64,
}

/// The sweep axes (each defaults to the case's single value).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepAxes {
    /// Soils with their names.
    pub soils: Vec<(String, Soil)>,
    /// Embedments, m.
    pub embedments_m: Vec<f64>,
    /// Headings, rad.
    pub headings_rad: Vec<f64>,
    /// Indices into [`Case::seas`].
    pub seas: Vec<usize>,
    /// Tide levels, m.
    pub tides_m: Vec<f64>,
}

/// A checked case, in SI.
#[derive(Debug, Clone)]
pub struct Case {
    /// The file it came from.
    pub file: PathBuf,
    /// Every file it was read from: the case file first, then what it names (offsets).
    pub sources: Vec<crate::input::Source>,
    /// Title.
    pub title: String,
    /// The units of its inputs and of every output.
    pub units: UnitSystem,
    /// Hull, loading, water.
    pub ship: Ship,
    /// Hull description for the report.
    pub hull_description: String,
    /// The loading's items, as the case names them (for the report).
    pub items: Vec<Item>,
    /// The grounding (None: free floating).
    pub grounding: Option<Grounding>,
    /// The observation as written, for the report.
    pub observation_text: String,
    /// The line of `[grounding.observed]` (0: none), where [`Case::check`] reports.
    pub observed_line: usize,
    /// `[soil]`: the soil under the contacts and the embedment.
    pub soil: SoilChoice,
    /// `[waves]`: the grid and how the wave stage runs.
    pub waves: Waves,
    /// Sea states.
    pub seas: Vec<Sea>,
    /// `[design]`: what the totals are compared with.
    pub design: Design,
    /// Salvage inputs.
    pub salvage: Salvage,
    /// Sweep axes.
    pub sweep: SweepAxes,
    /// `[export]`: the WAMIT files.
    pub export: Export,
    /// The time-domain simulation's settings (`ssmlp simulate`).
    pub simulation: Simulation,
    /// What is possible but unusual in the case (a unit mistake, most often), at its line.
    pub warnings: Vec<CaseWarning>,
}

/// The `[soil]` table: the soil under the contacts, as the report names it, and the
/// embedment.
#[derive(Debug, Clone, PartialEq)]
pub struct SoilChoice {
    /// The soil's name for the report (a preset's, or "custom", or the default's reason).
    pub name: String,
    /// The soil.
    pub soil: Soil,
    /// Depth of the soil patch (embedment E), m.
    pub embedment_m: f64,
}

/// The `[waves]` table: the frequency × heading grid and how the wave stage runs.
#[derive(Debug, Clone)]
pub struct Waves {
    /// Frequencies and headings.
    pub grid: Grid,
    /// Reference point.
    pub reference: Reference,
    /// Viscous roll damping, fraction of critical.
    pub roll_damping_fraction: f64,
    /// How the wave stage solves its sections.
    pub sections: SectionMethod,
    /// The smallest keel gap, m (0: 5 % of each station's draft).
    pub min_gap_m: f64,
    /// Damping and stiffness from outside the model, about R, SI.
    pub extra: ExtraTerms,
    /// Height of the bending-moment axis above the baseline, m (None: the waterline at R).
    pub moment_axis_m: Option<f64>,
    /// Storm duration, s.
    pub duration_s: f64,
    /// The statistic the totals and the design check use.
    pub statistic: Statistic,
}

/// The `[design]` table: the design values the totals are compared with.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// Block coefficient for the rule moments (None: the hull's own, which the analysis
    /// computes, `analysis::rule_block_coefficient`).
    pub block_coefficient: Option<f64>,
    /// The design value the totals are compared with: the rule's wave plus design
    /// still-water moment (true), or its wave moment alone (false, the paper's barge).
    pub includes_still_water: bool,
    /// Upper end of the design-crossing search, m.
    pub hs_max_m: f64,
    /// Hs values of the BM-versus-Hs table, m.
    pub hs_table_m: Vec<f64>,
    /// The permissible seagoing loads along the length (`[[design.allowable]]`, in increasing
    /// x; empty: the rule's values distributed as the rule distributes them).
    pub allowables: Vec<AllowableRow>,
}

/// The `[export]` table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Export {
    /// Write the WAMIT files.
    pub wamit: bool,
    /// WAMIT's ULEN, m.
    pub ulen_m: f64,
}

/// The `[simulation]` table: what `ssmlp simulate` runs (docs/time-domain.md).
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// The stations (hull indices) whose vertical shear and bending moment are followed:
    /// those nearest the case's `cuts` (default: the station nearest midships).
    pub cuts: Vec<usize>,
    /// Components of the irregular sea.
    pub components: usize,
    /// Coulomb friction coefficient of the contact bases (0: no sliding).
    pub friction: f64,
    /// Springs may lift off (false: the contact stays linear, as in the frequency domain).
    pub lift_off: bool,
    /// The sea's seed.
    pub seed: u64,
    /// The waves' ramp, s (statistics start after it).
    pub ramp_s: f64,
    /// The record's length after the ramp, s.
    pub duration_s: f64,
}

/// The default number of sea components of a simulation.
pub const DEFAULT_COMPONENTS: usize = 200;
/// The default ramp of a simulation, s.
pub const DEFAULT_RAMP_S: f64 = 120.0;

/// A warning about a case: the same file, line and field as an error, but the case runs.
pub type CaseWarning = CaseError;

/// The built-in case: the paper's box barge (`cases/barge.toml`, compiled in).
pub const BUILT_IN_BARGE: &str = include_str!("../cases/barge.toml");

// ---------------------------------------------------------------------------------------
// Checking.

/// The checks a number can be put to.
#[derive(Clone, Copy)]
enum Rule {
    Finite,
    Positive,
    NonNegative,
    /// lo ≤ v < hi.
    Within(f64, f64),
}

impl Rule {
    fn holds(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Rule::Finite => true,
                Rule::Positive => v > 0.0,
                Rule::NonNegative => v >= 0.0,
                Rule::Within(lo, hi) => v >= lo && v < hi,
            }
    }

    fn says(self) -> String {
        match self {
            Rule::Finite => "a finite number".into(),
            Rule::Positive => "a number > 0".into(),
            Rule::NonNegative => "a number ≥ 0".into(),
            Rule::Within(lo, hi) => format!("a number from {lo} up to (not including) {hi}"),
        }
    }
}

/// The physically possible range of a case field, SI (cases/README.md, "Files and ranges"): a
/// finite number outside it is a typing or unit mistake (1e308 m, a density in kg/m³ given
/// where t/m³ is read), refused at `check` time with the range in the case's units.
struct Plausible {
    what: &'static str,
    lo: f64,
    hi: f64,
    /// The case unit of the quantity: how the message prints the range.
    unit: Quantity,
    hint: &'static str,
}

#[derive(Clone, Copy)]
enum Quantity {
    Length,
    Mass,
    Density,
    Acceleration,
    Stress,
    Force,
    /// Printed as given (rad/s, s, h, m/s, a ratio).
    AsGiven(&'static str),
}

/// Largest length anywhere in a case, m: ten kilometres (a hull, a depth, a position).
const MAX_LENGTH_M: f64 = 1.0e4;

impl Plausible {
    const fn new(what: &'static str, lo: f64, hi: f64, unit: Quantity) -> Plausible {
        Plausible {
            what,
            lo,
            hi,
            unit,
            hint: "",
        }
    }

    /// The range of `field` (its last dotted name, list index dropped), if it has one.
    fn of(field: &str) -> Option<Plausible> {
        use Quantity::*;
        let name = field.rsplit('.').next().unwrap_or(field);
        let name = name.split('[').next().unwrap_or(name);
        let length = |what| Plausible::new(what, -MAX_LENGTH_M, MAX_LENGTH_M, Length);
        let size = |what| Plausible::new(what, 0.0, MAX_LENGTH_M, Length);
        Some(match name {
            "x" | "x_ap" | "x_fp" | "x_start" | "x_end" | "x1" | "x2" => length("position"),
            "tide_from" | "tide_to" | "tides" | "rise" => length("water level"),
            "length" | "breadth" | "depth" | "draft" | "draft_aft" | "draft_fwd" | "kg"
            | "roll_gyradius" | "pitch_gyradius" | "yaw_gyradius" | "contact_breadth"
            | "depth_first" | "depth_second" | "water_depth" | "moment_axis" | "tide_step"
            | "min_gap" => size("length"),
            "embedment" | "embedments" => Plausible::new("embedment", 0.0, 100.0, Length),
            "hs" | "hs_max" => Plausible::new("significant wave height", 0.0, 40.0, Length),
            "ulen" => Plausible::new("WAMIT length scale", 1e-3, MAX_LENGTH_M, Length),
            "mass" => Plausible::new("mass", -1e10, 1e10, Mass),
            "water_density" => Plausible {
                hint: " (sea or fresh water)",
                ..Plausible::new("water density", 900.0, 1100.0, Density)
            },
            "density" => Plausible::new("soil density", 1000.0, 4000.0, Density),
            "gravity" => Plausible {
                hint: " (on Earth)",
                ..Plausible::new("gravity", 9.7, 9.9, Acceleration)
            },
            "shear_modulus" => Plausible::new("soil shear modulus", 1e4, 1e12, Stress),
            "adhesion" => Plausible::new("adhesion", 0.0, 1e8, Stress),
            // The largest salvage tugs pull about 3.5 MN (350 t); several together more.
            "bollard_pull" => Plausible::new("bollard pull", 0.0, 2e7, Force),
            "duration_hours" => Plausible::new("storm duration", 0.0, 168.0, AsGiven("h")),
            "omega_from" | "omega_step" => {
                Plausible::new("wave frequency", 0.0, 20.0, AsGiven("rad/s"))
            }
            "tp" | "tz" | "t1" | "period" => Plausible::new("wave period", 0.0, 60.0, AsGiven("s")),
            "wind_speed" => Plausible::new("wind speed", 0.0, 100.0, AsGiven("m/s")),
            "friction" => Plausible::new("friction coefficient", 0.0, 2.0, AsGiven("")),
            _ => return None,
        })
    }

    /// The range in the case's units (`scale`: case unit → SI) and the unit's name.
    fn in_units(&self, units: UnitSystem, scale: f64) -> (f64, f64, &'static str) {
        let unit = match self.unit {
            Quantity::Length => units.length(),
            Quantity::Mass => units.mass(),
            Quantity::Density => units.density(),
            Quantity::Acceleration => units.acceleration(),
            Quantity::Stress => units.stress(),
            Quantity::Force => units.force(),
            Quantity::AsGiven(u) => u,
        };
        let round = |v: f64| {
            let r = v / scale;
            if r != 0.0 {
                let p = 10f64.powi(4 - r.abs().log10().ceil() as i32);
                (r * p).round() / p
            } else {
                r
            }
        };
        (round(self.lo), round(self.hi), unit)
    }
}

struct Ctx<'a> {
    file: &'a str,
    src: &'a str,
    dir: PathBuf,
    units: UnitSystem,
    /// The files read besides the case file (an offsets CSV), in order.
    read: std::cell::RefCell<Vec<crate::input::Source>>,
}

impl Ctx<'_> {
    fn line(&self, span: &Range<usize>) -> usize {
        let end = span.start.min(self.src.len());
        self.src.get(..end).map_or(0, |s| s.matches('\n').count()) + 1
    }

    fn err(&self, span: &Range<usize>, field: &str, message: impl Into<String>) -> CaseError {
        CaseError {
            file: self.file.into(),
            line: self.line(span),
            field: field.into(),
            message: message.into(),
        }
    }

    /// A required number (`parent` spans the table it belongs to), checked and scaled.
    fn need(
        &self,
        parent: &Range<usize>,
        v: &Num,
        field: &str,
        rule: Rule,
        scale: f64,
    ) -> Result<f64, CaseError> {
        match v {
            Some(s) => self.check(s, field, rule, scale),
            None => Err(self.err(parent, field, format!("missing: give {} here", rule.says()))),
        }
    }

    /// An optional number, checked and scaled.
    fn opt(&self, v: &Num, field: &str, rule: Rule, scale: f64) -> Result<Option<f64>, CaseError> {
        v.as_ref()
            .map(|s| self.check(s, field, rule, scale))
            .transpose()
    }

    fn check(&self, s: &S<f64>, field: &str, rule: Rule, scale: f64) -> Result<f64, CaseError> {
        let v = *s.get_ref();
        if !rule.holds(v) {
            return Err(self.err(
                &s.span(),
                field,
                format!("{} is not allowed: give {}", short(v), rule.says()),
            ));
        }
        let si = v * scale;
        if let Some(p) = Plausible::of(field) {
            if !(si >= p.lo && si <= p.hi) {
                let (lo, hi, unit) = p.in_units(self.units, scale);
                return Err(self.err(
                    &s.span(),
                    field,
                    format!(
                        "{} is outside what a {} can be here: give {lo} … {hi} {unit}{}",
                        short(v),
                        p.what,
                        p.hint
                    ),
                ));
            }
        }
        Ok(si)
    }

    /// A name from a list.
    fn choice<'s>(
        &self,
        s: &'s S<String>,
        field: &str,
        allowed: &[&str],
    ) -> Result<&'s str, CaseError> {
        let v = s.get_ref().as_str();
        if allowed.contains(&v) {
            Ok(v)
        } else {
            Err(self.err(
                &s.span(),
                field,
                format!("\"{v}\" is not one of: {}", quoted(allowed)),
            ))
        }
    }

    /// A core error raised while building from the table at `span`.
    fn core(&self, span: &Range<usize>, field: &str, e: ssmlp_core::Error) -> CaseError {
        self.err(span, field, describe_in(&e, self.units))
    }
}

/// The rows (x, z, y) of an offsets CSV in the case's length unit, columns found by the
/// header's names `x`, `y` and `z` in any order (cases/README.md, `[hull]`). Errors
/// name the CSV's own file and line and quote at most the offending cell, shortened.
fn offsets_rows(
    text: &str,
    p: &Path,
    units: UnitSystem,
) -> Result<Vec<(f64, f64, f64)>, CaseError> {
    let file = p.display().to_string();
    let err = |line: usize, field: &str, message: String| CaseError {
        file: file.clone(),
        line,
        field: field.into(),
        message,
    };
    let mut rdr = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header = rdr
        .headers()
        .map_err(|e| err(1, "hull.offsets_csv", format!("not a CSV table: {e}")))?
        .clone();
    let column = |name: &str| header.iter().position(|h| h.eq_ignore_ascii_case(name));
    let (Some(cx), Some(cy), Some(cz)) = (column("x"), column("y"), column("z")) else {
        return Err(err(
            header.position().map_or(1, |q| q.line() as usize),
            "hull.offsets_csv",
            "the first row must name the columns x, y and z (any order)".into(),
        ));
    };
    let mut rows = Vec::new();
    for (row, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|e| err(row + 2, "hull.offsets_csv", format!("{e}")))?;
        let line = rec.position().map_or(row + 2, |q| q.line() as usize);
        let get = |i: usize, name: &str| -> Result<f64, CaseError> {
            let cell = rec.get(i).unwrap_or("");
            cell.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && v.abs() <= MAX_LENGTH_M / units.length_m())
                .ok_or_else(|| {
                    err(
                        line,
                        &format!("hull.offsets_csv column {name}"),
                        format!(
                            "\"{}\" is not a length in {} (a number of at most {} in size)",
                            shortened(cell),
                            units.length(),
                            MAX_LENGTH_M / units.length_m()
                        ),
                    )
                })
        };
        rows.push((get(cx, "x")?, get(cz, "z")?, get(cy, "y")?));
    }
    Ok(rows)
}

/// A number as a message shows it: plain, or in exponent form when very large or small.
fn short(v: f64) -> String {
    if v != 0.0 && !(1e-4..1e7).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// At most 24 characters of a cell, for messages.
fn shortened(cell: &str) -> String {
    let mut out: String = cell.chars().take(24).collect();
    if cell.chars().count() > 24 {
        out.push('…');
    }
    out
}

/// Where a field was given, if it was.
fn at<T>(v: &Option<S<T>>) -> Option<Range<usize>> {
    v.as_ref().map(|s| s.span())
}

/// Refuse fields that `kind` does not use (a `tp` on a one-parameter sea would otherwise be
/// silently ignored): each given field must be in `used`.
fn reject_unused(
    cx: &Ctx,
    table: &str,
    kind: &str,
    given: &[(&str, Option<Range<usize>>)],
    used: &[&str],
) -> Result<(), CaseError> {
    for (name, span) in given {
        if let Some(sp) = span {
            if !used.contains(name) {
                return Err(cx.err(
                    sp,
                    &format!("{table}.{name}"),
                    format!("not used by {kind}: remove it (it uses {})", quoted(used)),
                ));
            }
        }
    }
    Ok(())
}

fn quoted(v: &[&str]) -> String {
    v.iter()
        .map(|s| format!("\"{s}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A core error in words (values in SI, as the core holds them).
pub fn describe_core_error(e: &ssmlp_core::Error) -> String {
    describe_in(e, UnitSystem::Si)
}

/// A core error in words, positions and forces in `u`'s units.
pub fn describe_in(e: &ssmlp_core::Error, u: UnitSystem) -> String {
    use ssmlp_core::Error as E;
    match *e {
        E::Invalid {
            field,
            index,
            value,
        } => format!(
            "the model refused {} = {value} (SI) at index {index}",
            field.name()
        ),
        E::Singular { column, .. } => {
            format!("the equations of motion are singular (column {column}): is the ship restrained?")
        }
        E::NoConvergence { index } => format!("a solution did not converge (at {index})"),
        E::SectionUnresolved { residual } => format!(
            "a section the solver cannot resolve (too thin or folded: energy residual {residual:.2})"
        ),
        E::ReactionOutsideContact { x, start, end } => format!(
            "the centre of ground reaction falls at x = {:.3} {l}, outside the contact {:.3}…{:.3} {l}: the observations do not fit this scenario",
            u.len(x),
            u.len(start),
            u.len(end),
            l = u.length()
        ),
        E::NotAground { reaction } => format!(
            "not aground: these observations give a ground reaction of {:.2} {} (≤ 0)",
            u.force_of(reaction),
            u.force()
        ),
        E::OutOfRange { field, value } => {
            format!("{} = {value} (SI) makes the result overflow", field.name())
        }
        E::Unsupported { field, value } => {
            format!("{} = {value} (SI) is not supported", field.name())
        }
    }
}

/// Most conditions a sweep may have.
pub const MAX_SWEEP: usize = 100_000;

/// The soils a case may name.
pub const SOIL_NAMES: [&str; 4] = ["clay", "sand", "soft-rock", "hard-rock"];

/// The preset of a soil name.
pub fn soil_preset(name: &str) -> Option<Soil> {
    let kind = match name {
        "clay" => SoilKind::Clay,
        "sand" => SoilKind::Sand,
        "soft-rock" => SoilKind::SoftRock,
        "hard-rock" => SoilKind::HardRock,
        _ => return None,
    };
    Some(Soil::preset(kind))
}

impl Case {
    /// Read and check the case file at `path`.
    pub fn load(path: &Path) -> Result<Case, CaseError> {
        let file = path.display().to_string();
        let src = crate::input::read_bounded(path).map_err(|message| CaseError {
            file: file.clone(),
            line: 0,
            field: "(file)".into(),
            message,
        })?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Case::from_str(&src, &file, &dir)
    }

    /// What reading cannot check: that the statics stand, i.e. the grounded equilibrium
    /// solves for the observation (aground, the reaction's centre within the contact). An
    /// error is the case file's, at its `[grounding.observed]` table; every command runs it
    /// before anything else.
    pub fn check(&self) -> Result<(), CaseError> {
        let Some(g) = &self.grounding else {
            return Ok(());
        };
        let s = &self.ship;
        ssmlp_core::statics::equilibrium(&s.hull, &s.loading, &s.env, g)
            .map(drop)
            .map_err(|e| CaseError {
                file: self.file.display().to_string(),
                line: self.observed_line,
                field: "grounding.observed".into(),
                message: describe_in(&e, self.units),
            })
    }

    /// The built-in paper barge.
    pub fn built_in() -> Result<Case, CaseError> {
        Case::from_str(
            BUILT_IN_BARGE,
            "cases/barge.toml (built in)",
            Path::new("cases"),
        )
    }

    /// Check the text `src` of a case file called `file`; relative paths inside it (an
    /// offsets CSV) are taken from `dir`.
    pub fn from_str(src: &str, file: &str, dir: &Path) -> Result<Case, CaseError> {
        let raw: RawCase = toml::from_str(src).map_err(|e| {
            let line = e.span().map_or(0, |s| {
                src.get(..s.start).map_or(0, |p| p.matches('\n').count()) + 1
            });
            CaseError {
                file: file.into(),
                line,
                field: e
                    .span()
                    .map(|s| field_at(src, s.start))
                    .filter(|f| !f.is_empty())
                    .unwrap_or_else(|| "(file)".into()),
                message: with_suggestion(&e.message().trim().replace('\n', " ")),
            }
        })?;
        let units_name = raw.units.get_ref().system.clone();
        let probe = Ctx {
            file,
            src,
            dir: dir.to_path_buf(),
            units: UnitSystem::Si,
            read: Default::default(),
        };
        let units = UnitSystem::from_name(units_name.get_ref()).ok_or_else(|| {
            probe.err(
                &units_name.span(),
                "units.system",
                format!("\"{}\" is not {}", units_name.get_ref(), UnitSystem::NAMES),
            )
        })?;
        let cx = Ctx { units, ..probe };
        build(&cx, &raw)
    }
}

/// Levenshtein distance between two short names.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diag = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let up = row[j + 1];
            row[j + 1] = (up + 1).min(row[j] + 1).min(diag + usize::from(ca != cb));
            diag = up;
        }
    }
    row[b.len()]
}

/// A parser message about an unknown field (`unknown field `x`, expected one of `a`, `b``)
/// with "did you mean" the nearest expected name when one is close (a typing slip: at most
/// a third of its letters off).
fn with_suggestion(message: &str) -> String {
    let Some(rest) = message.strip_prefix("unknown field `") else {
        return message.to_string();
    };
    let Some((unknown, expected)) = rest.split_once('`') else {
        return message.to_string();
    };
    let best = expected
        .split('`')
        .skip(1)
        .step_by(2)
        .map(|name| (edit_distance(unknown, name), name))
        .min();
    match best {
        Some((d, name)) if d > 0 && 3 * d <= name.chars().count().max(3) => {
            format!("{message}; did you mean `{name}`?")
        }
        _ => message.to_string(),
    }
}

/// The dotted field at byte `offset` of a TOML text: the table header above it and the key
/// of its line (for errors the parser reports by position).
fn field_at(src: &str, offset: usize) -> String {
    let head = src.get(..offset.min(src.len())).unwrap_or("");
    let line_start = head.rfind('\n').map_or(0, |i| i + 1);
    let line = src[line_start..].lines().next().unwrap_or("").trim();
    if line.starts_with('[') {
        let name = line.split('#').next().unwrap_or("").trim();
        return name.trim_matches(|c| c == '[' || c == ']').to_string();
    }
    let table = head[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .map(|l| {
            let header = l.split('#').next().unwrap_or("").trim();
            header.trim_matches(|c| c == '[' || c == ']').to_string()
        });
    let key = line
        .split('=')
        .next()
        .map(|k| k.trim().to_string())
        .filter(|k| !k.is_empty() && !k.starts_with('#'));
    match (table, key) {
        (Some(t), Some(k)) => format!("{t}.{k}"),
        (None, Some(k)) => k,
        (Some(t), None) => t,
        (None, None) => "(file)".to_string(),
    }
}

fn build(cx: &Ctx, raw: &RawCase) -> Result<Case, CaseError> {
    let u = cx.units;
    let (lm, km, pa, rho_u) = (u.length_m(), u.mass_kg(), u.stress_pa(), u.density_kg_m3());
    let env = environment(cx, raw)?;
    let (hull, hull_description) = hull(cx, &raw.hull)?;
    let (loading, items) = loading(cx, &raw.loading, &hull, &env)?;
    let ship = Ship { hull, loading, env };

    let (grounding, observation_text, observed_line) = match &raw.grounding {
        None => (None, "none: free floating".to_string(), 0),
        Some(g) => {
            let (gr, text, line) = grounding(cx, g, &ship)?;
            (Some(gr), text, line)
        }
    };

    // Soil and embedment.
    let (soil, embedment_m) = match (&raw.soil, &grounding) {
        // No [soil] table aground: clay, said so wherever the soil is printed.
        (None, Some(_)) => (
            (
                "clay (the default: the case has no [soil] table)".to_string(),
                Soil::preset(SoilKind::Clay),
            ),
            0.0,
        ),
        // Afloat there is no contact: the soil is a placeholder no result depends on.
        (None, None) => (("none (afloat)".to_string(), Soil::preset(SoilKind::Clay)), 0.0),
        (Some(s), Some(_)) => soil(cx, s, pa, rho_u, lm)?,
        (Some(s), None) => {
            return Err(cx.err(
                &s.span(),
                "soil",
                "a free-floating case (no [grounding]) has no contact: remove [soil], or add the [grounding]",
            ))
        }
    };

    // Waves.
    let (grid, reference, zeta, axis, duration_s, statistic) = waves(cx, raw)?;
    let (sections, min_gap_m) = sections(cx, raw, &ship.env)?;
    let extra = extra_terms(cx, raw)?;
    let warnings = plausibility(cx, raw, &ship, &grounding);
    let seas = seas(cx, &raw.sea, lm)?;

    // Design.
    let allowables = allowables(cx, raw)?;
    let (rule_cb, hs_max_m, hs_table_m, with_sw) = match &raw.design {
        None => (None, 20.0, (1..=8).map(|h| h as f64 * lm).collect(), true),
        Some(d) => {
            let dd = d.get_ref();
            let cb = cx.opt(
                &dd.block_coefficient,
                "design.block_coefficient",
                Rule::Within(0.0, 1.0001),
                1.0,
            )?;
            let hmax = cx
                .opt(&dd.hs_max, "design.hs_max", Rule::Positive, lm)?
                .unwrap_or(20.0);
            let table = match &dd.hs_table {
                None => (1..=8).map(|h| h as f64 * lm).collect(),
                Some(t) => {
                    if t.get_ref().is_empty()
                        || t.get_ref().iter().any(|v| !(v.is_finite() && *v > 0.0))
                    {
                        return Err(cx.err(
                            &t.span(),
                            "design.hs_table",
                            "give a list of wave heights > 0",
                        ));
                    }
                    t.get_ref().iter().map(|v| v * lm).collect()
                }
            };
            let with_sw = match &dd.compare {
                None => true,
                Some(c) => cx.choice(c, "design.compare", &["total", "wave"])? == "total",
            };
            (cb, hmax, table, with_sw)
        }
    };

    if let (Some(sv), None) = (&raw.salvage, &grounding) {
        return Err(cx.err(
            &sv.span(),
            "salvage",
            "a free-floating case (no [grounding]) has no contact to free or tide to refloat on: remove [salvage]",
        ));
    }
    let salvage = salvage(cx, raw, lm, km, pa)?;
    let sweep = sweep_axes(cx, raw, &soil, embedment_m, &grid, &seas, lm)?;
    let simulation = simulation(cx, raw, &ship, lm, duration_s)?;
    let (wamit, ulen_m) = match &raw.export {
        None => (true, 1.0),
        Some(e) => (
            e.get_ref().wamit.as_ref().is_none_or(|w| *w.get_ref()),
            cx.opt(&e.get_ref().ulen, "export.ulen", Rule::Positive, lm)?
                .unwrap_or(1.0),
        ),
    };
    let mut sources = vec![crate::input::Source::of(cx.file, cx.src)];
    sources.extend(cx.read.take());
    Ok(Case {
        file: PathBuf::from(cx.file),
        sources,
        title: raw
            .title
            .as_ref()
            .map_or_else(|| cx.file.to_string(), |t| t.get_ref().clone()),
        units: u,
        ship,
        hull_description,
        items,
        grounding,
        observation_text,
        observed_line,
        soil: SoilChoice {
            name: soil.0,
            soil: soil.1,
            embedment_m,
        },
        waves: Waves {
            grid,
            reference,
            roll_damping_fraction: zeta,
            sections,
            min_gap_m,
            extra,
            moment_axis_m: axis,
            duration_s,
            statistic,
        },
        seas,
        design: Design {
            block_coefficient: rule_cb,
            includes_still_water: with_sw,
            hs_max_m,
            hs_table_m,
            allowables,
        },
        salvage,
        sweep,
        export: Export { wamit, ulen_m },
        simulation,
        warnings,
    })
}

/// The `[simulation]` table, checked (defaults where it is silent).
fn simulation(
    cx: &Ctx,
    raw: &RawCase,
    ship: &Ship,
    lm: f64,
    storm_s: f64,
) -> Result<Simulation, CaseError> {
    let xs = ship.hull.stations();
    let nearest = |x: f64| -> usize {
        (0..xs.len())
            .min_by(|&a, &b| (xs[a] - x).abs().total_cmp(&(xs[b] - x).abs()))
            .unwrap_or(0)
    };
    let midships = 0.5 * (ship.hull.x_ap + ship.hull.x_fp);
    let mut sim = Simulation {
        cuts: vec![nearest(midships)],
        components: DEFAULT_COMPONENTS,
        friction: 0.0,
        lift_off: true,
        seed: 1,
        ramp_s: DEFAULT_RAMP_S,
        duration_s: storm_s,
    };
    let Some(t) = &raw.simulation else {
        return Ok(sim);
    };
    let t = t.get_ref();
    if let Some(c) = &t.cuts {
        let (lo, hi) = (ship.hull.x_ap, ship.hull.x_fp);
        let max = ssmlp_core::time_domain::model::MAX_CUTS;
        let ok = !c.get_ref().is_empty()
            && c.get_ref().len() <= max
            && c.get_ref()
                .iter()
                .all(|x| x.is_finite() && x * lm >= lo && x * lm <= hi);
        if !ok {
            return Err(cx.err(
                &c.span(),
                "simulation.cuts",
                format!(
                    "give 1 to {max} positions along the ship, between the perpendiculars ({} … {} {})",
                    short(cx.units.len(lo)),
                    short(cx.units.len(hi)),
                    cx.units.length()
                ),
            ));
        }
        sim.cuts = c.get_ref().iter().map(|x| nearest(x * lm)).collect();
    }
    if let Some(n) = &t.components {
        let max = ssmlp_core::time_domain::sea::MAX_COMPONENTS as i64;
        if !(1..=max).contains(n.get_ref()) {
            return Err(cx.err(
                &n.span(),
                "simulation.components",
                format!(
                    "{} is not allowed: give a whole number from 1 to {max}",
                    n.get_ref()
                ),
            ));
        }
        sim.components = *n.get_ref() as usize;
    }
    if let Some(f) = cx.opt(&t.friction, "simulation.friction", Rule::NonNegative, 1.0)? {
        sim.friction = f;
    }
    if let Some(l) = &t.lift_off {
        sim.lift_off = *l.get_ref();
    }
    if let Some(sd) = &t.seed {
        if *sd.get_ref() < 0 {
            return Err(cx.err(&sd.span(), "simulation.seed", "give a whole number ≥ 0"));
        }
        sim.seed = *sd.get_ref() as u64;
    }
    if let Some(r) = cx.opt(&t.ramp, "simulation.ramp", Rule::NonNegative, 1.0)? {
        sim.ramp_s = r;
    }
    if let Some(h) = cx.opt(&t.hours, "simulation.hours", Rule::Positive, 3600.0)? {
        sim.duration_s = h;
    }
    Ok(sim)
}

/// Values that are possible but unusual, each a likely unit mistake (feet typed as metres, a
/// KG from the keel of another ship): the case runs, and `check`, `run` and the report say so.
fn plausibility(
    cx: &Ctx,
    raw: &RawCase,
    ship: &Ship,
    grounding: &Option<Grounding>,
) -> Vec<CaseWarning> {
    let u = cx.units;
    let l = u.length();
    let mut out = Vec::new();
    let kg = ship.loading.kg;
    let deck = ship.hull.depth;
    let kg_span = raw.loading.get_ref().kg.span();
    if kg > deck {
        out.push(cx.err(
            &kg_span,
            "loading.kg",
            format!(
                "{:.3} {l} is above the deck ({:.3} {l}): is it measured from the keel, in {l}?",
                u.len(kg),
                u.len(deck)
            ),
        ));
    }
    // GM afloat at the loading's own free-floating drafts: negative, she would capsize.
    let w = ship.loading.total_mass(&ship.hull) * ship.env.gravity_m_s2;
    let afloat = ssmlp_core::statics::grounding::free_floating(
        &ship.hull,
        &ship.env,
        w,
        ship.loading.lcg(&ship.hull),
    )
    .and_then(|(a, f, _)| ship.hull.hydrostatics(&ship.env, a, f));
    if let Ok(h) = &afloat {
        let gm = h.km_t - kg;
        if gm < 0.0 {
            out.push(cx.err(
                &kg_span,
                "loading.kg",
                format!(
                    "GM afloat is {:.3} {l} (KM {:.3} {l} at drafts {:.3}/{:.3} {l}): she would be unstable afloat; is KG right?",
                    u.len(gm),
                    u.len(h.km_t),
                    u.len(h.draft_aft),
                    u.len(h.draft_fwd)
                ),
            ));
        }
    }
    // A water depth less than a draft the case gives.
    let depth = ship.env.water_depth_m;
    if depth > 0.0 {
        // Afloat, her free-floating drafts; aground, the drafts observed (a grounded ship
        // floats less deep than she would afloat, so those are the ones to compare).
        let drafts: Vec<f64> = match grounding {
            None => afloat
                .iter()
                .flat_map(|h| [h.draft_aft, h.draft_fwd])
                .collect(),
            Some(Grounding {
                observation: Observation::Drafts { aft, fwd },
                ..
            }) => vec![*aft, *fwd],
            // The keel's depth at the contact: no deeper than the sea bed around it.
            Some(Grounding {
                observation: Observation::Depths { first, second },
                scenario,
                ..
            }) => match scenario {
                Scenario::Pinnacle { .. } => vec![*first],
                _ => vec![*first, *second],
            },
        };
        let deepest = drafts.iter().copied().fold(0.0, f64::max);
        if deepest > depth {
            let span = raw
                .environment
                .as_ref()
                .and_then(|e| e.get_ref().water_depth.as_ref().map(|d| d.span()))
                .unwrap_or_default();
            out.push(cx.err(
                &span,
                "environment.water_depth",
                format!(
                    "{:.3} {l} is less than the keel's depth {:.3} {l} the case gives (a depth in another unit?); the sections there are solved with the smallest keel gap",
                    u.len(depth),
                    u.len(deepest)
                ),
            ));
        }
    }
    out
}

/// Drafts for the block coefficient: the observed drafts if given, else the loading's
/// free-floating ones, else the hull's mid-depth.
fn environment(cx: &Ctx, raw: &RawCase) -> Result<Environment, CaseError> {
    let mut env = Environment::default();
    if let Some(e) = &raw.environment {
        let u = cx.units;
        let r = e.get_ref();
        if let Some(v) = cx.opt(
            &r.water_density,
            "environment.water_density",
            Rule::Positive,
            u.density_kg_m3(),
        )? {
            env.water_density_kg_m3 = v;
        }
        if let Some(v) = cx.opt(
            &r.gravity,
            "environment.gravity",
            Rule::Positive,
            u.acceleration_m_s2(),
        )? {
            env.gravity_m_s2 = v;
        }
        if let Some(v) = cx.opt(
            &r.water_depth,
            "environment.water_depth",
            Rule::NonNegative,
            u.length_m(),
        )? {
            env.water_depth_m = v;
        }
        env.validate()
            .map_err(|er| cx.core(&e.span(), "environment", er))?;
    }
    Ok(env)
}

const HULL_TYPES: [&str; 3] = ["box", "ship-form", "stations"];

fn hull(cx: &Ctx, h: &S<RawHull>) -> Result<(Box<Hull>, String), CaseError> {
    let lm = cx.units.length_m();
    let r = h.get_ref();
    let sp = h.span();
    let kind = cx.choice(&r.kind, "hull.type", &HULL_TYPES)?;
    let given = [
        ("length", at(&r.length)),
        ("breadth", at(&r.breadth)),
        ("depth", at(&r.depth)),
        ("stations", at(&r.stations)),
        ("draft", at(&r.draft)),
        ("block_coefficient", at(&r.block_coefficient)),
        ("waterplane_coefficient", at(&r.waterplane_coefficient)),
        ("midship_coefficient", at(&r.midship_coefficient)),
        ("x_ap", at(&r.x_ap)),
        ("x_fp", at(&r.x_fp)),
        ("offsets_csv", at(&r.offsets_csv)),
        (
            "station",
            r.station.as_ref().and_then(|v| v.first()).map(|s| s.span()),
        ),
    ];
    let used: &[&str] = match kind {
        "box" => &["length", "breadth", "depth", "stations"],
        "ship-form" => &[
            "length",
            "breadth",
            "depth",
            "stations",
            "draft",
            "block_coefficient",
            "waterplane_coefficient",
            "midship_coefficient",
        ],
        _ => &["x_ap", "x_fp", "depth", "offsets_csv", "station"],
    };
    reject_unused(cx, "hull", &format!("type = \"{kind}\""), &given, used)?;
    let count = |field: &str| -> Result<usize, CaseError> {
        match &r.stations {
            None => Err(cx.err(
                &sp,
                field,
                format!("missing: give a whole number of stations, 2…{MAX_STATIONS}"),
            )),
            Some(s) => {
                let n = *s.get_ref();
                if (2..=MAX_STATIONS as i64).contains(&n) {
                    Ok(n as usize)
                } else {
                    Err(cx.err(
                        &s.span(),
                        field,
                        format!("{n} is not allowed: give 2…{MAX_STATIONS}"),
                    ))
                }
            }
        }
    };
    let lu = cx.units.length();
    match kind {
        "box" => {
            let l = cx.need(&sp, &r.length, "hull.length", Rule::Positive, lm)?;
            let b = cx.need(&sp, &r.breadth, "hull.breadth", Rule::Positive, lm)?;
            let d = cx.need(&sp, &r.depth, "hull.depth", Rule::Positive, lm)?;
            let n = count("hull.stations")?;
            let hull = Hull::box_barge(l, b, d, n).map_err(|e| cx.core(&sp, "hull", e))?;
            let text = format!(
                "box barge L {:.3} {lu} × B {:.3} {lu} × D {:.3} {lu}, {n} stations, x from AP {:.3} to FP {:.3} {lu} (0 midships)",
                cx.units.len(l), cx.units.len(b), cx.units.len(d), cx.units.len(hull.x_ap), cx.units.len(hull.x_fp)
            );
            Ok((Box::new(hull), text))
        }
        "ship-form" => {
            let l = cx.need(&sp, &r.length, "hull.length", Rule::Positive, lm)?;
            let b = cx.need(&sp, &r.breadth, "hull.breadth", Rule::Positive, lm)?;
            let d = cx.need(&sp, &r.depth, "hull.depth", Rule::Positive, lm)?;
            let t = cx.need(&sp, &r.draft, "hull.draft", Rule::Positive, lm)?;
            let cb = cx.need(
                &sp,
                &r.block_coefficient,
                "hull.block_coefficient",
                Rule::Within(0.3, 1.0),
                1.0,
            )?;
            let cw = cx.need(
                &sp,
                &r.waterplane_coefficient,
                "hull.waterplane_coefficient",
                Rule::Within(0.3, 1.0),
                1.0,
            )?;
            let cm = cx.need(
                &sp,
                &r.midship_coefficient,
                "hull.midship_coefficient",
                Rule::Within(0.3, 1.0),
                1.0,
            )?;
            let n = count("hull.stations")?;
            let mut hull = Box::new(Hull::EMPTY);
            hull.fill_ship_form(l, b, d, t, cb, cw, cm, n).map_err(|e| {
                cx.err(&sp, "hull", format!(
                    "{}: this wall-sided form needs C_m·C_w ≥ C_b and end sections of at least 0.3 (see cases/README.md)",
                    describe_core_error(&e)
                ))
            })?;
            let text = format!(
                "parametric ship form L {:.3} {lu} × B {:.3} {lu} × D {:.3} {lu}, design draft {:.3} {lu}, C_b {cb}, C_w {cw}, C_m {cm}, {n} stations (0 midships)",
                cx.units.len(l), cx.units.len(b), cx.units.len(d), cx.units.len(t)
            );
            Ok((hull, text))
        }
        _ => stations_hull(cx, h),
    }
}

fn stations_hull(cx: &Ctx, h: &S<RawHull>) -> Result<(Box<Hull>, String), CaseError> {
    let lm = cx.units.length_m();
    let r = h.get_ref();
    let sp = h.span();
    let x_ap = cx.need(&sp, &r.x_ap, "hull.x_ap", Rule::Finite, lm)?;
    let x_fp = cx.need(&sp, &r.x_fp, "hull.x_fp", Rule::Finite, lm)?;
    let depth = cx.need(&sp, &r.depth, "hull.depth", Rule::Positive, lm)?;
    let mut xs = Vec::new();
    let mut np = Vec::new();
    let mut zs = Vec::new();
    let mut ys = Vec::new();
    let source;
    match (&r.offsets_csv, &r.station) {
        (Some(_), Some(_)) | (None, None) => {
            return Err(cx.err(
                &sp,
                "hull",
                "a \"stations\" hull needs either offsets_csv or [[hull.station]] tables, not both",
            ));
        }
        (Some(path), None) => {
            let p = cx.dir.join(path.get_ref());
            source = format!("offsets from {}", path.get_ref());
            let text = crate::input::read_bounded(&p).map_err(|m| {
                cx.err(
                    &path.span(),
                    "hull.offsets_csv",
                    format!("{}: {m}", p.display()),
                )
            })?;
            cx.read
                .borrow_mut()
                .push(crate::input::Source::of(path.get_ref(), &text));
            for (x, z, y) in offsets_rows(&text, &p, cx.units)? {
                let (x, z, y) = (x * lm, z * lm, y * lm);
                if xs.last() != Some(&x) {
                    xs.push(x);
                    np.push(0usize);
                }
                if let Some(n) = np.last_mut() {
                    *n += 1;
                }
                zs.push(z);
                ys.push(y);
            }
        }
        (None, Some(stations)) => {
            source = "offsets inline".into();
            for (i, st) in stations.iter().enumerate() {
                let s = st.get_ref();
                let field = format!("hull.station[{i}]");
                let x = cx.check(&s.x, &format!("{field}.x"), Rule::Finite, lm)?;
                if s.z.get_ref().len() != s.y.get_ref().len() {
                    return Err(cx.err(
                        &st.span(),
                        &field,
                        format!(
                            "z has {} values and y has {}: give one half-breadth per height",
                            s.z.get_ref().len(),
                            s.y.get_ref().len()
                        ),
                    ));
                }
                xs.push(x);
                np.push(s.z.get_ref().len());
                zs.extend(s.z.get_ref().iter().map(|v| v * lm));
                ys.extend(s.y.get_ref().iter().map(|v| v * lm));
            }
        }
    }
    if let Some((i, n)) = np
        .iter()
        .enumerate()
        .find(|(_, n)| !(2..=MAX_OFFSETS).contains(*n))
    {
        return Err(cx.err(
            &sp,
            "hull",
            format!("station {i} has {n} offset points: give 2…{MAX_OFFSETS}"),
        ));
    }
    let hull = Hull::from_arrays(&xs, &np, &zs, &ys, x_ap, x_fp, depth).map_err(|e| {
        let what = match e {
            ssmlp_core::Error::Invalid { index, .. } => format!(
                "station {index}: {} (stations in increasing x, heights increasing from the keel, half-breadths ≥ 0, 2…{MAX_STATIONS} stations)",
                describe_core_error(&e)
            ),
            _ => describe_core_error(&e),
        };
        cx.err(&sp, "hull", what)
    })?;
    let lu = cx.units.length();
    let text = format!(
        "{} stations, {source}, AP {:.3} {lu}, FP {:.3} {lu}, depth {:.3} {lu}",
        xs.len(),
        cx.units.len(x_ap),
        cx.units.len(x_fp),
        cx.units.len(depth)
    );
    Ok((Box::new(hull), text))
}

/// A loading item of the case: a mass spread evenly from `x_start_m` to `x_end_m`.
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    /// Its name (or "item i").
    pub name: String,
    /// Its mass, kg.
    pub mass_kg: f64,
    /// Where it starts, m from the hull datum.
    pub x_start_m: f64,
    /// Where it ends, m.
    pub x_end_m: f64,
}

type Items = Vec<Item>;

fn loading(
    cx: &Ctx,
    l: &S<RawLoading>,
    hull: &Hull,
    env: &Environment,
) -> Result<(Loading, Items), CaseError> {
    let (lm, km) = (cx.units.length_m(), cx.units.mass_kg());
    let r = l.get_ref();
    let sp = l.span();
    let kg = cx.check(&r.kg, "loading.kg", Rule::Positive, lm)?;
    let roll = cx.check(
        &r.roll_gyradius,
        "loading.roll_gyradius",
        Rule::Positive,
        lm,
    )?;
    let weight = cx.choice(
        &r.weight,
        "loading.weight",
        &["displacement", "mass", "items"],
    )?;
    let used: &[&str] = match weight {
        "displacement" => &["distribution", "draft_aft", "draft_fwd"],
        "mass" => &["mass"],
        _ => &[],
    };
    reject_unused(
        cx,
        "loading",
        &format!("weight = \"{weight}\""),
        &[
            ("distribution", at(&r.distribution)),
            ("draft_aft", at(&r.draft_aft)),
            ("draft_fwd", at(&r.draft_fwd)),
            ("mass", at(&r.mass)),
        ],
        used,
    )?;
    let mut loading = match weight {
        "displacement" => {
            let ta = cx.need(&sp, &r.draft_aft, "loading.draft_aft", Rule::Positive, lm)?;
            let tf = cx.need(&sp, &r.draft_fwd, "loading.draft_fwd", Rule::Positive, lm)?;
            let uniform = match &r.distribution {
                None => true,
                Some(d) => {
                    cx.choice(d, "loading.distribution", &["uniform", "buoyancy"])? == "uniform"
                }
            };
            Loading::displacement_at(hull, env, ta, tf, uniform, kg, [roll, 1.0, 1.0])
                .map_err(|e| cx.core(&sp, "loading", e))?
        }
        "mass" => {
            let m = cx.need(&sp, &r.mass, "loading.mass", Rule::Positive, km)?;
            Loading::uniform(hull, m, kg, [roll, 1.0, 1.0])
                .map_err(|e| cx.core(&sp, "loading", e))?
        }
        _ => Loading::empty(kg, [roll, 1.0, 1.0]),
    };
    let mut items = Vec::new();
    for (i, it) in r.item.iter().flatten().enumerate() {
        let s = it.get_ref();
        let field = format!("loading.item[{i}]");
        let m = cx.check(&s.mass, &format!("{field}.mass"), Rule::Finite, km)?;
        let a = cx.check(&s.x_start, &format!("{field}.x_start"), Rule::Finite, lm)?;
        let b = cx.check(&s.x_end, &format!("{field}.x_end"), Rule::Finite, lm)?;
        loading.add_item(hull, m, a, b).map_err(|_| {
            cx.err(&it.span(), &field, format!(
                "x_start {} … x_end {} {} must run forward and lie within the stations {:.3} … {:.3}",
                s.x_start.get_ref(), s.x_end.get_ref(), cx.units.length(),
                cx.units.len(hull.stations().first().copied().unwrap_or(0.0)),
                cx.units.len(hull.stations().last().copied().unwrap_or(0.0))
            ))
        })?;
        let name = s
            .name
            .as_ref()
            .map_or_else(|| format!("item {i}"), |n| n.get_ref().clone());
        items.push(Item {
            name,
            mass_kg: m,
            x_start_m: a,
            x_end_m: b,
        });
    }
    if let Some((i, w)) = loading
        .mass_per_length
        .iter()
        .enumerate()
        .find(|(_, w)| **w < 0.0)
    {
        return Err(cx.err(
            &sp,
            "loading",
            format!(
                "the items leave interval {i} with negative mass ({w:.1} kg/m): remove less there"
            ),
        ));
    }
    let total = loading.total_mass(hull);
    if total.is_nan() || total <= 0.0 {
        return Err(cx.err(
            &sp,
            "loading",
            "the ship has no mass: give weight = \"displacement\" or \"mass\", or items",
        ));
    }
    let k = loading.longitudinal_gyradius(hull);
    let pitch = cx
        .opt(
            &r.pitch_gyradius,
            "loading.pitch_gyradius",
            Rule::Positive,
            lm,
        )?
        .unwrap_or(k);
    let yaw = cx
        .opt(&r.yaw_gyradius, "loading.yaw_gyradius", Rule::Positive, lm)?
        .unwrap_or(pitch);
    loading.gyradius = [roll, pitch, yaw];
    loading
        .validate(hull)
        .map_err(|e| cx.core(&sp, "loading", e))?;
    Ok((loading, items))
}

const SCENARIOS: [&str; 4] = ["pinnacle", "two-pinnacles", "shelf", "penetrable-shelf"];

/// The `[grounding]` table: the grounding, its observation in words, and the line of its
/// `[grounding.observed]` table (where [`Case::check`] names a statics that does not stand).
fn grounding(
    cx: &Ctx,
    g: &S<RawGrounding>,
    ship: &Ship,
) -> Result<(Grounding, String, usize), CaseError> {
    let lm = cx.units.length_m();
    let r = g.get_ref();
    let sp = g.span();
    let name = cx.choice(&r.scenario, "grounding.scenario", &SCENARIOS)?;
    let used: &[&str] = match name {
        "pinnacle" => &["x", "length"],
        "two-pinnacles" => &["x1", "x2"],
        "shelf" => &["x_start", "x_end"],
        _ => &["x_start", "x_end", "embedment"],
    };
    reject_unused(
        cx,
        "grounding",
        &format!("scenario = \"{name}\""),
        &[
            ("x", at(&r.x)),
            ("length", at(&r.length)),
            ("x1", at(&r.x1)),
            ("x2", at(&r.x2)),
            ("x_start", at(&r.x_start)),
            ("x_end", at(&r.x_end)),
            ("embedment", at(&r.embedment)),
        ],
        used,
    )?;
    let scenario = scenario(cx, name, r, &sp, ship)?;
    let breadth = cx
        .opt(
            &r.contact_breadth,
            "grounding.contact_breadth",
            Rule::NonNegative,
            lm,
        )?
        .unwrap_or(0.0);
    let o = r.observed.get_ref();
    let osp = r.observed.span();
    let given = [
        o.draft_aft.is_some() || o.draft_fwd.is_some(),
        o.depth_first.is_some() || o.depth_second.is_some(),
        o.rise.is_some(),
    ];
    if given.iter().filter(|g| **g).count() != 1 {
        return Err(cx.err(&osp, "grounding.observed", "give exactly one of: draft_aft and draft_fwd (observed drafts); depth_first (and depth_second) (water depths at the contact); rise (keel raised above its free-floating height at the contact)"));
    }
    if !given[0] && (o.draft_aft_x.is_some() || o.draft_fwd_x.is_some()) {
        return Err(cx.err(
            &osp,
            "grounding.observed.draft_aft_x",
            "draft-mark positions go with observed drafts (draft_aft and draft_fwd)",
        ));
    }
    let (observation, text) = if given[0] {
        observed_drafts(cx, o, &osp, ship)?
    } else if given[1] {
        observed_depths(cx, o, &osp, &scenario)?
    } else {
        observed_rise(cx, o, &osp, &scenario, ship)?
    };
    let g = Grounding {
        scenario,
        observation,
        contact_breadth: breadth,
    };
    Ok((g, text, cx.line(&osp)))
}

/// The `[grounding]` scenario `name` and its contact, which must run forward within the
/// stations.
fn scenario(
    cx: &Ctx,
    name: &str,
    r: &RawGrounding,
    sp: &Range<usize>,
    ship: &Ship,
) -> Result<Scenario, CaseError> {
    let lm = cx.units.length_m();
    let scenario = match name {
        "pinnacle" => Scenario::Pinnacle {
            x: cx.need(sp, &r.x, "grounding.x", Rule::Finite, lm)?,
            length: cx.need(sp, &r.length, "grounding.length", Rule::Positive, lm)?,
        },
        "two-pinnacles" => Scenario::TwoPinnacles {
            x1: cx.need(sp, &r.x1, "grounding.x1", Rule::Finite, lm)?,
            x2: cx.need(sp, &r.x2, "grounding.x2", Rule::Finite, lm)?,
        },
        "shelf" => Scenario::Shelf {
            x_start: cx.need(sp, &r.x_start, "grounding.x_start", Rule::Finite, lm)?,
            x_end: cx.need(sp, &r.x_end, "grounding.x_end", Rule::Finite, lm)?,
        },
        _ => Scenario::PenetrableShelf {
            x_start: cx.need(sp, &r.x_start, "grounding.x_start", Rule::Finite, lm)?,
            x_end: cx.need(sp, &r.x_end, "grounding.x_end", Rule::Finite, lm)?,
            embedment: cx.need(
                sp,
                &r.embedment,
                "grounding.embedment",
                Rule::NonNegative,
                lm,
            )?,
        },
    };
    let (a, b) = scenario.contact();
    let xs = ship.hull.stations();
    let (lo, hi) = (
        xs.first().copied().unwrap_or(0.0),
        xs.last().copied().unwrap_or(0.0),
    );
    if !(b >= a && a >= lo && b <= hi) {
        return Err(cx.err(sp, "grounding", format!(
            "the contact {:.3} … {:.3} {} must run forward and lie within the stations {:.3} … {:.3}",
            cx.units.len(a), cx.units.len(b), cx.units.length(), cx.units.len(lo), cx.units.len(hi)
        )));
    }
    Ok(scenario)
}

/// `[grounding.observed]` drafts, at the perpendiculars or at marks (carried to the
/// perpendiculars along a straight keel).
fn observed_drafts(
    cx: &Ctx,
    o: &RawObserved,
    osp: &Range<usize>,
    ship: &Ship,
) -> Result<(Observation, String), CaseError> {
    let (lm, lu) = (cx.units.length_m(), cx.units.length());
    let xs = ship.hull.stations();
    let (lo, hi) = (
        xs.first().copied().unwrap_or(0.0),
        xs.last().copied().unwrap_or(0.0),
    );
    let aft = cx.need(
        osp,
        &o.draft_aft,
        "grounding.observed.draft_aft",
        Rule::Positive,
        lm,
    )?;
    let fwd = cx.need(
        osp,
        &o.draft_fwd,
        "grounding.observed.draft_fwd",
        Rule::Positive,
        lm,
    )?;
    let (x_ap, x_fp) = (lo, hi);
    let marks = (
        cx.opt(
            &o.draft_aft_x,
            "grounding.observed.draft_aft_x",
            Rule::Finite,
            lm,
        )?,
        cx.opt(
            &o.draft_fwd_x,
            "grounding.observed.draft_fwd_x",
            Rule::Finite,
            lm,
        )?,
    );
    let at = |x: f64| format!("{:.3} {lu}", cx.units.len(x));
    Ok(match marks {
        (None, None) => (
            Observation::Drafts { aft, fwd },
            format!(
                "drafts aft {} fwd {}, read at the perpendiculars (x {} and {})",
                at(aft),
                at(fwd),
                at(x_ap),
                at(x_fp)
            ),
        ),
        (Some(xa), Some(xf)) if xf > xa => {
            // A straight keel between the marks, carried to the perpendiculars.
            let slope = (fwd - aft) / (xf - xa);
            let (ta, tf) = (aft + slope * (x_ap - xa), aft + slope * (x_fp - xa));
            if !(ta > 0.0 && tf > 0.0) {
                return Err(cx.err(
                    osp,
                    "grounding.observed",
                    format!(
                        "the marks' drafts carried to the perpendiculars give aft {} fwd {}: give drafts and marks that keep the keel below the water",
                        at(ta),
                        at(tf)
                    ),
                ));
            }
            (
                Observation::Drafts { aft: ta, fwd: tf },
                format!(
                    "drafts {} at the aft mark (x {}) and {} at the forward mark (x {}), at the perpendiculars aft {} fwd {}",
                    at(aft),
                    at(xa),
                    at(fwd),
                    at(xf),
                    at(ta),
                    at(tf)
                ),
            )
        }
        _ => {
            return Err(cx.err(
                osp,
                "grounding.observed.draft_fwd_x",
                "give both draft_aft_x and draft_fwd_x (the draft marks' positions, the aft one first) or neither (drafts at the perpendiculars)",
            ))
        }
    })
}

/// `[grounding.observed]` water depths at the contact points.
fn observed_depths(
    cx: &Ctx,
    o: &RawObserved,
    osp: &Range<usize>,
    scenario: &Scenario,
) -> Result<(Observation, String), CaseError> {
    let (lm, lu) = (cx.units.length_m(), cx.units.length());
    let first = cx.need(
        osp,
        &o.depth_first,
        "grounding.observed.depth_first",
        Rule::Positive,
        lm,
    )?;
    let second = match scenario {
        Scenario::Pinnacle { .. } => cx
            .opt(
                &o.depth_second,
                "grounding.observed.depth_second",
                Rule::Positive,
                lm,
            )?
            .unwrap_or(0.0),
        _ => cx.need(
            osp,
            &o.depth_second,
            "grounding.observed.depth_second",
            Rule::Positive,
            lm,
        )?,
    };
    Ok((
        Observation::Depths { first, second },
        format!(
            "water depths {:.3} {lu} and {:.3} {lu} at the contact points",
            cx.units.len(first),
            cx.units.len(second)
        ),
    ))
}

/// `[grounding.observed]` keel rise above the free-floating height at the contact.
fn observed_rise(
    cx: &Ctx,
    o: &RawObserved,
    osp: &Range<usize>,
    scenario: &Scenario,
    ship: &Ship,
) -> Result<(Observation, String), CaseError> {
    let (lm, lu) = (cx.units.length_m(), cx.units.length());
    let rise = cx.need(osp, &o.rise, "grounding.observed.rise", Rule::Finite, lm)?;
    let observation =
        Observation::from_keel_rise(&ship.hull, &ship.loading, &ship.env, scenario, rise)
            .map_err(|e| cx.core(osp, "grounding.observed.rise", e))?;
    let text = format!(
        "keel raised {:.3} {lu} above its free-floating height at the contact",
        cx.units.len(rise)
    );
    Ok((observation, text))
}

fn soil(
    cx: &Ctx,
    s: &S<RawSoil>,
    pa: f64,
    rho: f64,
    lm: f64,
) -> Result<((String, Soil), f64), CaseError> {
    let r = s.get_ref();
    let sp = s.span();
    let e = cx
        .opt(&r.embedment, "soil.embedment", Rule::NonNegative, lm)?
        .unwrap_or(0.0);
    let custom = r.shear_modulus.is_some() || r.poisson_ratio.is_some() || r.density.is_some();
    let named = match (&r.preset, custom) {
        (Some(p), false) => {
            let name = cx.choice(p, "soil.preset", &SOIL_NAMES)?;
            let mut soil = soil_preset(name).unwrap_or(Soil::preset(SoilKind::Clay));
            if let Some(v) = cx.opt(
                &r.hysteretic_damping,
                "soil.hysteretic_damping",
                Rule::Within(0.0, 1.0),
                1.0,
            )? {
                soil.hysteretic_damping = v;
            }
            (name.to_string(), soil)
        }
        (None, true) => {
            let soil = Soil {
                shear_modulus_pa: cx.need(
                    &sp,
                    &r.shear_modulus,
                    "soil.shear_modulus",
                    Rule::Positive,
                    pa,
                )?,
                poisson_ratio: cx.need(
                    &sp,
                    &r.poisson_ratio,
                    "soil.poisson_ratio",
                    Rule::Within(-0.999, 0.5),
                    1.0,
                )?,
                density_kg_m3: cx.need(&sp, &r.density, "soil.density", Rule::Positive, rho)?,
                hysteretic_damping: cx
                    .opt(
                        &r.hysteretic_damping,
                        "soil.hysteretic_damping",
                        Rule::Within(0.0, 1.0),
                        1.0,
                    )?
                    .unwrap_or(0.0),
            };
            soil.validate().map_err(|er| cx.core(&sp, "soil", er))?;
            ("custom".into(), soil)
        }
        _ => {
            return Err(cx.err(
                &sp,
                "soil",
                format!(
                    "give either preset ({}) or shear_modulus, poisson_ratio and density",
                    quoted(&SOIL_NAMES)
                ),
            ))
        }
    };
    Ok((named, e))
}

type WavesOut = (Grid, Reference, f64, Option<f64>, f64, Statistic);

/// `[waves] sections` and `min_gap`: close-fit (the default) or the paper's Lewis forms,
/// which are deep water only.
fn sections(cx: &Ctx, raw: &RawCase, env: &Environment) -> Result<(SectionMethod, f64), CaseError> {
    let Some(w) = &raw.waves else {
        return Ok((SectionMethod::CloseFit, 0.0));
    };
    let r = w.get_ref();
    let method = match &r.sections {
        None => SectionMethod::CloseFit,
        Some(s) => match cx.choice(s, "waves.sections", &["close-fit", "lewis"])? {
            "lewis" => {
                if !env.is_deep() {
                    return Err(cx.err(
                        &s.span(),
                        "waves.sections",
                        "\"lewis\" is the paper's deep-water method (Lewis forms and multipoles have no sea bed): with environment.water_depth give \"close-fit\", or drop the depth for the paper's deep-water results",
                    ));
                }
                SectionMethod::Lewis
            }
            _ => SectionMethod::CloseFit,
        },
    };
    let lm = cx.units.length_m();
    let gap = cx
        .opt(&r.min_gap, "waves.min_gap", Rule::Positive, lm)?
        .unwrap_or(0.0);
    Ok((method, gap))
}

/// `waves.extra_damping_si` and `waves.extra_stiffness_si`: 6 rows of 6 finite numbers each,
/// SI about R whatever the case's units (hydrodynamics.md §4.1); absent: none.
fn extra_terms(cx: &Ctx, raw: &RawCase) -> Result<ExtraTerms, CaseError> {
    let mut extra = ExtraTerms::NONE;
    let Some(w) = &raw.waves else {
        return Ok(extra);
    };
    let r = w.get_ref();
    for (given, field, out) in [
        (
            &r.extra_damping_si,
            "waves.extra_damping_si",
            &mut extra.damping,
        ),
        (
            &r.extra_stiffness_si,
            "waves.extra_stiffness_si",
            &mut extra.stiffness,
        ),
    ] {
        let Some(m) = given else {
            continue;
        };
        let rows = m.get_ref();
        let square = rows.len() == 6 && rows.iter().all(|row| row.len() == 6);
        if !square || rows.iter().flatten().any(|v| !v.is_finite()) {
            return Err(cx.err(
                &m.span(),
                field,
                "give 6 rows of 6 finite numbers, SI about the reference point R: row j is the load in mode j (surge, sway, heave, roll, pitch, yaw) per unit motion (stiffness) or velocity (damping) in each mode",
            ));
        }
        for (o, row) in out.iter_mut().zip(rows) {
            for (v, &x) in o.iter_mut().zip(row) {
                *v = x;
            }
        }
    }
    Ok(extra)
}

fn waves(cx: &Ctx, raw: &RawCase) -> Result<WavesOut, CaseError> {
    let lm = cx.units.length_m();
    let Some(w) = &raw.waves else {
        return Ok((
            Grid::new(0.1, 0.02, 196, &[0.0, 30.0, 60.0, 90.0]),
            Reference::Reaction,
            0.0,
            None,
            THREE_HOURS_S,
            Statistic::MostProbableMaximum,
        ));
    };
    let r = w.get_ref();
    let from = cx.check(&r.omega_from, "waves.omega_from", Rule::Positive, 1.0)?;
    let step = cx.check(&r.omega_step, "waves.omega_step", Rule::Positive, 1.0)?;
    let n = *r.omega_count.get_ref();
    if !(2..=2000).contains(&n) {
        return Err(cx.err(
            &r.omega_count.span(),
            "waves.omega_count",
            format!("{n} is not allowed: give 2…2000 frequencies"),
        ));
    }
    let top = from + step * (n - 1) as f64;
    if top > 25.0 {
        return Err(cx.err(
            &r.omega_count.span(),
            "waves.omega_count",
            format!("the grid reaches {top:.2} rad/s: keep it below 25 rad/s"),
        ));
    }
    let hd = r.headings.get_ref();
    if hd.is_empty()
        || hd.len() > 36
        || hd
            .iter()
            .any(|h| !(h.is_finite() && (-360.0..=360.0).contains(h)))
    {
        return Err(cx.err(&r.headings.span(), "waves.headings", "give 1…36 headings in degrees, −360…360 (0 following, 90 travelling to port, 180 head)"));
    }
    let reference = match &r.reference {
        None => Reference::Reaction,
        Some(s) => match cx.choice(s, "waves.reference", &["reaction", "cog"])? {
            "cog" => Reference::CentreOfGravity,
            _ => Reference::Reaction,
        },
    };
    let zeta = cx
        .opt(
            &r.roll_damping_fraction,
            "waves.roll_damping_fraction",
            Rule::Within(0.0, 1.0),
            1.0,
        )?
        .unwrap_or(0.0);
    let axis = cx.opt(&r.moment_axis, "waves.moment_axis", Rule::NonNegative, lm)?;
    let hours = cx
        .opt(
            &r.duration_hours,
            "waves.duration_hours",
            Rule::Positive,
            1.0,
        )?
        .unwrap_or(3.0);
    let statistic = match &r.statistic {
        None => Statistic::MostProbableMaximum,
        Some(s) => match cx.choice(
            s,
            "waves.statistic",
            &["most-probable-maximum", "expected-maximum", "significant"],
        )? {
            "expected-maximum" => Statistic::ExpectedMaximum,
            "significant" => Statistic::Significant,
            _ => Statistic::MostProbableMaximum,
        },
    };
    Ok((
        Grid::new(from, step, n as usize, hd),
        reference,
        zeta,
        axis,
        hours * 3600.0,
        statistic,
    ))
}

const SPECTRA: [&str; 7] = [
    "one-parameter",
    "bretschneider",
    "bretschneider-tz",
    "ittc",
    "pierson-moskowitz",
    "jonswap",
    "table",
];

fn seas(cx: &Ctx, seas: &[S<RawSea>], lm: f64) -> Result<Vec<Sea>, CaseError> {
    let mut out = Vec::new();
    for (i, s) in seas.iter().enumerate() {
        let r = s.get_ref();
        let sp = s.span();
        let f = |name: &str| format!("sea[{i}].{name}");
        let hs = || cx.need(&sp, &r.hs, &f("hs"), Rule::Positive, lm);
        let t = |v: &Num, name: &str| cx.need(&sp, v, &f(name), Rule::Positive, 1.0);
        let family = cx.choice(&r.spectrum, &f("spectrum"), &SPECTRA)?;
        let used: &[&str] = match family {
            "one-parameter" => &["hs"],
            "bretschneider" => &["hs", "tp"],
            "bretschneider-tz" => &["hs", "tz"],
            "ittc" => &["hs", "t1"],
            "pierson-moskowitz" => &["wind_speed"],
            "jonswap" => &["hs", "tp", "gamma"],
            _ => &["table"],
        };
        reject_unused(
            cx,
            &format!("sea[{i}]"),
            &format!("spectrum = \"{family}\""),
            &[
                ("hs", at(&r.hs)),
                ("tp", at(&r.tp)),
                ("tz", at(&r.tz)),
                ("t1", at(&r.t1)),
                ("gamma", at(&r.gamma)),
                ("wind_speed", at(&r.wind_speed)),
                ("table", at(&r.table)),
            ],
            used,
        )?;
        let kind = match family {
            "one-parameter" => SeaKind::Parametric(Spectrum::OneParameter { hs_m: hs()? }),
            "bretschneider" => SeaKind::Parametric(Spectrum::Bretschneider {
                hs_m: hs()?,
                tp_s: t(&r.tp, "tp")?,
            }),
            "bretschneider-tz" => SeaKind::Parametric(Spectrum::BretschneiderTz {
                hs_m: hs()?,
                tz_s: t(&r.tz, "tz")?,
            }),
            "ittc" => SeaKind::Parametric(Spectrum::Ittc {
                hs_m: hs()?,
                t1_s: t(&r.t1, "t1")?,
            }),
            "pierson-moskowitz" => SeaKind::Parametric(Spectrum::PiersonMoskowitz {
                wind_speed_m_s: cx.need(
                    &sp,
                    &r.wind_speed,
                    &f("wind_speed"),
                    Rule::Positive,
                    1.0,
                )?,
            }),
            "jonswap" => SeaKind::Parametric(Spectrum::Jonswap {
                hs_m: hs()?,
                tp_s: t(&r.tp, "tp")?,
                gamma: cx
                    .opt(&r.gamma, &f("gamma"), Rule::Within(1.0, 20.0001), 1.0)?
                    .unwrap_or(3.3),
            }),
            _ => {
                let Some(tab) = &r.table else {
                    return Err(cx.err(
                        &sp,
                        &f("table"),
                        "missing: give [[ω rad/s, S(ω) length²·s/rad], …] with ω increasing",
                    ));
                };
                let (w, d): (Vec<f64>, Vec<f64>) =
                    tab.get_ref().iter().map(|p| (p[0], p[1] * lm * lm)).unzip();
                SeaKind::Table(w, d)
            }
        };
        let sea = Sea {
            name: r
                .name
                .as_ref()
                .map_or_else(|| format!("sea {i}"), |n| n.get_ref().clone()),
            kind,
        };
        sea.spectrum()
            .validate()
            .map_err(|e| cx.core(&sp, &format!("sea[{i}]"), e))?;
        out.push(sea);
    }
    Ok(out)
}

/// The `[[design.allowable]]` rows, checked: magnitudes > 0 in the case's units, positions in
/// increasing order.
fn allowables(cx: &Ctx, raw: &RawCase) -> Result<Vec<AllowableRow>, CaseError> {
    let Some(rows) = raw
        .design
        .as_ref()
        .and_then(|d| d.get_ref().allowable.as_ref())
    else {
        return Ok(Vec::new());
    };
    let (lm, fm, mm) = (
        cx.units.length_m(),
        cx.units.force_n(),
        cx.units.moment_nm(),
    );
    let mut out: Vec<AllowableRow> = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let q = row.get_ref();
        let at = |name: &str| format!("design.allowable[{i}].{name}");
        let r = AllowableRow {
            x_m: cx.check(&q.x, &at("x"), Rule::Finite, lm)?,
            moment_hog_nm: cx.check(&q.moment_hog, &at("moment_hog"), Rule::Positive, mm)?,
            moment_sag_nm: cx.check(&q.moment_sag, &at("moment_sag"), Rule::Positive, mm)?,
            shear_n: cx.check(&q.shear, &at("shear"), Rule::Positive, fm)?,
        };
        if out.last().is_some_and(|p| r.x_m <= p.x_m) {
            return Err(cx.err(
                &q.x.span(),
                &at("x"),
                "give the read-out points in increasing x",
            ));
        }
        out.push(r);
    }
    Ok(out)
}

const BOTTOMS: [&str; 5] = ["mud-clay", "sand", "gravel", "coral", "rock"];

fn salvage(cx: &Ctx, raw: &RawCase, lm: f64, km: f64, pa: f64) -> Result<Salvage, CaseError> {
    let force_n = cx.units.force_n();
    let mut s = Salvage {
        bottom: Bottom::Sand,
        friction: None,
        slope_rad: 0.0,
        adhesion_pa: 0.0,
        bollard_pull_n: None,
        tides_m: Vec::new(),
        lighten: Vec::new(),
    };
    let Some(v) = &raw.salvage else {
        s.tides_m = (-4..=4).map(|i| 0.25 * i as f64 * lm).collect();
        return Ok(s);
    };
    let r = v.get_ref();
    if let Some(b) = &r.bottom {
        s.bottom = match cx.choice(b, "salvage.bottom", &BOTTOMS)? {
            "mud-clay" => Bottom::MudClay,
            "gravel" => Bottom::Gravel,
            "coral" => Bottom::Coral,
            "rock" => Bottom::Rock,
            _ => Bottom::Sand,
        };
    }
    if let Some(mu) = cx.opt(&r.friction, "salvage.friction", Rule::Positive, 1.0)? {
        s.friction = Some(mu);
    }
    s.slope_rad = cx
        .opt(
            &r.slope_deg,
            "salvage.slope_deg",
            Rule::Within(-45.0, 45.0),
            1.0,
        )?
        .unwrap_or(0.0)
        .to_radians();
    s.adhesion_pa = cx
        .opt(&r.adhesion, "salvage.adhesion", Rule::NonNegative, pa)?
        .unwrap_or(0.0);
    s.bollard_pull_n = cx.opt(
        &r.bollard_pull,
        "salvage.bollard_pull",
        Rule::Positive,
        force_n,
    )?;
    let lo = cx
        .opt(&r.tide_from, "salvage.tide_from", Rule::Finite, lm)?
        .unwrap_or(-lm);
    let hi = cx
        .opt(&r.tide_to, "salvage.tide_to", Rule::Finite, lm)?
        .unwrap_or(lm);
    let step = cx
        .opt(&r.tide_step, "salvage.tide_step", Rule::Positive, lm)?
        .unwrap_or(0.25 * lm);
    if hi < lo || (hi - lo) / step > 1000.0 {
        return Err(cx.err(
            &v.span(),
            "salvage.tide_to",
            "give tide_from ≤ tide_to with at most 1000 steps",
        ));
    }
    let n = ((hi - lo) / step + 1e-9).floor() as usize;
    s.tides_m = (0..=n).map(|i| lo + step * i as f64).collect();
    for (i, l) in r.lighten.iter().flatten().enumerate() {
        let q = l.get_ref();
        s.lighten.push(Lighten {
            name: q
                .name
                .as_ref()
                .map_or_else(|| format!("lighten {i}"), |n| n.get_ref().clone()),
            mass_kg: cx.check(
                &q.mass,
                &format!("salvage.lighten[{i}].mass"),
                Rule::Finite,
                km,
            )?,
            x_m: cx.check(&q.x, &format!("salvage.lighten[{i}].x"), Rule::Finite, lm)?,
        });
    }
    Ok(s)
}

#[allow(clippy::too_many_arguments)]
fn sweep_axes(
    cx: &Ctx,
    raw: &RawCase,
    soil: &(String, Soil),
    embedment_m: f64,
    grid: &Grid,
    seas: &[Sea],
    lm: f64,
) -> Result<SweepAxes, CaseError> {
    let mut a = SweepAxes {
        soils: vec![soil.clone()],
        embedments_m: vec![embedment_m],
        headings_rad: grid.headings.clone(),
        seas: (0..seas.len()).collect(),
        tides_m: vec![0.0],
    };
    let Some(s) = &raw.sweep else { return Ok(a) };
    let r = s.get_ref();
    if raw.grounding.is_none() {
        for (name, span) in [("soils", at(&r.soils)), ("embedments", at(&r.embedments))] {
            if let Some(sp) = span {
                return Err(cx.err(
                    &sp,
                    &format!("sweep.{name}"),
                    "a free-floating case (no [grounding]) has no contact to sweep: remove it",
                ));
            }
        }
    }
    if let Some(v) = &r.soils {
        a.soils.clear();
        for name in v.get_ref() {
            let Some(soil) = soil_preset(name) else {
                return Err(cx.err(
                    &v.span(),
                    "sweep.soils",
                    format!("\"{name}\" is not one of: {}", quoted(&SOIL_NAMES)),
                ));
            };
            a.soils.push((name.clone(), soil));
        }
    }
    let list = |v: &Option<S<Vec<f64>>>,
                field: &str,
                rule: Rule,
                scale: f64|
     -> Result<Option<Vec<f64>>, CaseError> {
        let Some(v) = v else { return Ok(None) };
        if v.get_ref().is_empty() || v.get_ref().len() > 200 {
            return Err(cx.err(
                &v.span(),
                field,
                format!("give 1…200 values, each {}", rule.says()),
            ));
        }
        if let Some(bad) = v.get_ref().iter().find(|x| !rule.holds(**x)) {
            return Err(cx.err(
                &v.span(),
                field,
                format!("{bad} is not allowed: give {}", rule.says()),
            ));
        }
        Ok(Some(v.get_ref().iter().map(|x| x * scale).collect()))
    };
    if let Some(e) = list(&r.embedments, "sweep.embedments", Rule::NonNegative, lm)? {
        a.embedments_m = e;
    }
    if let Some(h) = list(
        &r.headings,
        "sweep.headings",
        Rule::Within(-360.0, 360.0001),
        1.0,
    )? {
        a.headings_rad = h.iter().map(|d| d.to_radians()).collect();
    }
    if let Some(t) = list(&r.tides, "sweep.tides", Rule::Finite, lm)? {
        a.tides_m = t;
    }
    if let Some(v) = &r.seas {
        a.seas.clear();
        for name in v.get_ref() {
            let Some(i) = seas.iter().position(|s| &s.name == name) else {
                return Err(cx.err(
                    &v.span(),
                    "sweep.seas",
                    format!(
                        "\"{name}\" is not the name of a [[sea]]; the seas are: {}",
                        seas.iter()
                            .map(|s| format!("\"{}\"", s.name))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                ));
            };
            a.seas.push(i);
        }
    }
    if a.soils.is_empty() {
        return Err(cx.err(&s.span(), "sweep.soils", "give at least one soil"));
    }
    let n = a.soils.len()
        * a.embedments_m.len()
        * a.headings_rad.len()
        * a.seas.len().max(1)
        * a.tides_m.len();
    if n > MAX_SWEEP {
        return Err(cx.err(&s.span(), "sweep", format!("{n} conditions: give at most {MAX_SWEEP} (soils × embedments × headings × seas × tides)")));
    }
    Ok(a)
}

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

// The tables, in the order of a case file.
mod design;
mod grounding;
mod plausible;
mod ship;
mod waves;

use design::*;
use grounding::*;
use plausible::*;
pub use ship::Item;
use ship::*;
use waves::*;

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
    /// Where in the case file [`Case::check`] reports.
    pub lines: SourceLines,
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

/// The lines of the case file that [`Case::check`] names (0: not in the file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SourceLines {
    /// `[grounding.observed]`.
    pub observed: usize,
    /// `loading.kg`.
    pub kg: usize,
    /// `environment.water_depth`.
    pub water_depth: usize,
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
pub const BUILT_IN_BARGE: &str = include_str!("../../cases/barge.toml");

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

    /// What reading cannot check, the statics: the grounded equilibrium must solve for the
    /// observation (aground, the reaction's centre within the contact), else an error at the
    /// case's `[grounding.observed]` table; and the unusual values only the statics show
    /// join the warnings (a negative GM afloat, water shallower than a draft). Every command
    /// runs it before anything else.
    pub fn check(&mut self) -> Result<(), CaseError> {
        if let Some(g) = &self.grounding {
            let s = &self.ship;
            ssmlp_core::statics::equilibrium(&s.hull, &s.loading, &s.env, g).map_err(|e| {
                CaseError {
                    file: self.file.display().to_string(),
                    line: self.lines.observed,
                    field: "grounding.observed".into(),
                    message: describe_in(&e, self.units),
                }
            })?;
        }
        let more = statics_warnings(self);
        self.warnings.extend(more);
        Ok(())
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
    let warnings = plausibility(cx, raw, &ship);
    let lines = SourceLines {
        observed: observed_line,
        kg: cx.line(&raw.loading.get_ref().kg.span()),
        water_depth: raw
            .environment
            .as_ref()
            .and_then(|e| e.get_ref().water_depth.as_ref())
            .map_or(0, |d| cx.line(&d.span())),
    };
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
        lines,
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

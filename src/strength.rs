//! Will she break in this sea? The still-water plus wave vertical bending moment and shear
//! force at every station against what the hull may carry there (statics.md §4.1): the
//! permissible seagoing loads of the case's `[[design.allowable]]` table, interpolated along
//! the length, or the rule's values distributed as IACS UR S11 distributes them. For each sea
//! and heading the worst station of each load; for each heading the Hs of the first sea's
//! family at which some station first reaches its allowable.

use crate::case::{AllowableRow, Case};
use crate::pipeline::{self, Grid, MomentInSea, SeaStatistic, VerticalLoad};
use ssmlp_core::rules::{
    wave_moment_distribution, wave_shear, wave_shear_distribution, RuleBending,
};
use ssmlp_core::spectra::{hs_at_design, Spectrum};
use ssmlp_core::wave_loads::SectionalLoads;
use ssmlp_core::Result;

/// Where the allowables come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AllowableSource {
    /// The case's `[[design.allowable]]` read-out points.
    Table,
    /// The rule's moments (as `[design] compare` chooses) and wave shear, distributed.
    Rule,
}

/// The allowables at each station, magnitudes (0: no check at that station).
#[derive(Debug, Clone, PartialEq)]
pub struct Allowables {
    /// Where they come from.
    pub source: AllowableSource,
    /// Hogging moment, N·m.
    pub moment_hog: Vec<f64>,
    /// Sagging moment, N·m.
    pub moment_sag: Vec<f64>,
    /// Shear force of either sign, N.
    pub shear: Vec<f64>,
}

impl Allowables {
    /// The allowables on the two sides of `load` at station `k`: (positive side, negative
    /// side) magnitudes.
    pub fn sides(&self, load: VerticalLoad, k: usize) -> (f64, f64) {
        let at = |v: &[f64]| v.get(k).copied().unwrap_or(0.0);
        match load {
            VerticalLoad::Moment => (at(&self.moment_hog), at(&self.moment_sag)),
            VerticalLoad::Shear => (at(&self.shear), at(&self.shear)),
        }
    }
}

/// The allowables of `case` at its stations: its table, or the rule (`design` = the rule's
/// (sagging, hogging) moments as the case compares them).
pub fn allowables(case: &Case, rule: &RuleBending, design: (f64, f64)) -> Result<Allowables> {
    let hull = &case.ship.hull;
    let xs = hull.stations();
    if !case.design.allowables.is_empty() {
        let at = |f: fn(&AllowableRow) -> f64| -> Vec<f64> {
            xs.iter()
                .map(|&x| interpolate(&case.design.allowables, x, f))
                .collect()
        };
        return Ok(Allowables {
            source: AllowableSource::Table,
            moment_hog: at(|r| r.moment_hog_nm),
            moment_sag: at(|r| r.moment_sag_nm),
            shear: at(|r| r.shear_n),
        });
    }
    let (x_ap, l) = (xs.first().copied().unwrap_or(0.0), hull.lpp());
    let b = 2.0 * crate::analysis::max_half_breadth(case);
    let q = wave_shear(l, b, rule.cb)?;
    let xi = |x: f64| (x - x_ap) / l;
    Ok(Allowables {
        source: AllowableSource::Rule,
        moment_hog: xs
            .iter()
            .map(|&x| design.1.abs() * wave_moment_distribution(xi(x)))
            .collect(),
        moment_sag: xs
            .iter()
            .map(|&x| design.0.abs() * wave_moment_distribution(xi(x)))
            .collect(),
        // The rule gives F1 for positive and F2 for negative shear; either sign is held to
        // the smaller of the two at each station (statics.md §4.1).
        shear: xs
            .iter()
            .map(|&x| {
                let (f1, f2) = wave_shear_distribution(xi(x), rule.cb);
                q * f1.min(f2)
            })
            .collect(),
    })
}

/// `f` of the rows, linear in x between read-out points and the end rows' values beyond.
fn interpolate(rows: &[AllowableRow], x: f64, f: fn(&AllowableRow) -> f64) -> f64 {
    let (Some(first), Some(last)) = (rows.first(), rows.last()) else {
        return 0.0;
    };
    if x <= first.x_m {
        return f(first);
    }
    if x >= last.x_m {
        return f(last);
    }
    for w in rows.windows(2) {
        if let [a, b] = w {
            if x >= a.x_m && x <= b.x_m {
                let t = (x - a.x_m) / (b.x_m - a.x_m);
                return f(a) + t * (f(b) - f(a));
            }
        }
    }
    f(last)
}

/// The worst station of one load: its total (signed), the allowable on that side, and their
/// ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Utilisation {
    /// The station.
    pub station: usize,
    /// Still water ± wave, signed (hogging or positive shear > 0), N·m or N.
    pub total: f64,
    /// The allowable on that side (a magnitude).
    pub allowable: f64,
    /// |total| / allowable.
    pub ratio: f64,
}

/// The worst station of `load` in `in_sea` against `allow` (stations with no allowable are
/// not checked).
pub fn worst(in_sea: &MomentInSea, allow: &Allowables, load: VerticalLoad) -> Option<Utilisation> {
    let mut best: Option<Utilisation> = None;
    for (k, (&hi, &lo)) in in_sea.hog.iter().zip(&in_sea.sag).enumerate() {
        let (pos, neg) = allow.sides(load, k);
        for total in [hi, lo] {
            // Each extreme against the allowable of its own side (hogging or positive shear
            // above zero, sagging or negative below).
            let a = if total >= 0.0 { pos } else { neg };
            if a <= 0.0 {
                continue;
            }
            let ratio = total.abs() / a;
            if best.is_none_or(|b| ratio > b.ratio) {
                best = Some(Utilisation {
                    station: k,
                    total,
                    allowable: a,
                    ratio,
                });
            }
        }
    }
    best
}

/// The Hs of the family of `base` at which `load` first reaches its allowable at some
/// station for heading `i_heading`, and that station; `None` below `hs_max_m`.
#[allow(clippy::too_many_arguments)]
pub fn hs_reached(
    grid: &Grid,
    loads: &[SectionalLoads],
    i_heading: usize,
    still: &[f64],
    allow: &Allowables,
    load: VerticalLoad,
    base: &Spectrum,
    sea: &SeaStatistic,
    hs_max_m: f64,
) -> Result<Option<(usize, f64)>> {
    let mut best: Option<(usize, f64)> = None;
    for (k, &sw) in still.iter().enumerate() {
        let (pos, neg) = allow.sides(load, k);
        let rao = pipeline::vertical_rao(grid, loads, i_heading, k, load);
        for design in [pos, -neg] {
            if design == 0.0 {
                continue;
            }
            let hs = hs_at_design(
                &grid.omegas,
                &rao,
                base,
                sea.gravity,
                sea.duration_s,
                sea.which,
                sw,
                design,
                hs_max_m,
            )?;
            if let Some(hs) = hs {
                if best.is_none_or(|(_, b)| hs < b) {
                    best = Some((k, hs));
                }
            }
        }
    }
    Ok(best)
}

/// The extremes of still water ± wave at each station over every sea and heading.
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope {
    /// Largest (hogging) total moment, N·m.
    pub moment_hi: Vec<f64>,
    /// Smallest (sagging) total moment, N·m.
    pub moment_lo: Vec<f64>,
    /// Largest total shear, N.
    pub shear_hi: Vec<f64>,
    /// Smallest total shear, N.
    pub shear_lo: Vec<f64>,
}

/// The envelope of `seas` (their moment and shear along the ship) over `n` stations; the
/// still-water values `still_moment`, `still_shear` where no sea is given.
pub fn envelope(
    seas: &[crate::analysis::SeaResult],
    still_moment: &[f64],
    still_shear: &[f64],
) -> Envelope {
    let mut e = Envelope {
        moment_hi: still_moment.to_vec(),
        moment_lo: still_moment.to_vec(),
        shear_hi: still_shear.to_vec(),
        shear_lo: still_shear.to_vec(),
    };
    for sr in seas {
        for (hi, lo, s) in [
            (&mut e.moment_hi, &mut e.moment_lo, &sr.moment),
            (&mut e.shear_hi, &mut e.shear_lo, &sr.shear),
        ] {
            for (k, (h, l)) in hi.iter_mut().zip(lo.iter_mut()).enumerate() {
                *h = h.max(s.hog.get(k).copied().unwrap_or(*h));
                *l = l.min(s.sag.get(k).copied().unwrap_or(*l));
            }
        }
    }
    e
}

/// `strength.csv`: at each station the still-water moment and shear, the envelope of still
/// water ± wave over every sea and heading, and the allowables, in the case's units.
pub fn table(
    case: &Case,
    r: &crate::analysis::Results,
) -> std::result::Result<(String, Vec<u8>), csv::Error> {
    let u = case.units;
    let (l, f, mo) = (u.length(), u.force(), u.moment());
    let n = r.statics.still.n;
    let still_m = &r.statics.still.moment[..n];
    let still_q = &r.statics.still.shear[..n];
    let e = envelope(&r.seas, still_m, still_q);
    let a = &r.allowables;
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        format!("x {l}"),
        format!("still-water moment {mo}"),
        format!("largest total moment {mo}"),
        format!("smallest total moment {mo}"),
        format!("allowable hogging {mo}"),
        format!("allowable sagging {mo}"),
        format!("still-water shear {f}"),
        format!("largest total shear {f}"),
        format!("smallest total shear {f}"),
        format!("allowable shear {f}"),
    ])?;
    for k in 0..n {
        let m = |v: f64| format!("{:.6e}", u.moment_of(v));
        let q = |v: f64| format!("{:.6e}", u.force_of(v));
        let at = |v: &[f64]| v.get(k).copied().unwrap_or(0.0);
        w.write_record([
            format!("{:.4}", u.len(case.ship.hull.x[k])),
            m(still_m[k]),
            m(e.moment_hi[k]),
            m(e.moment_lo[k]),
            m(at(&a.moment_hog)),
            m(-at(&a.moment_sag)),
            q(still_q[k]),
            q(e.shear_hi[k]),
            q(e.shear_lo[k]),
            q(at(&a.shear)),
        ])?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| csv::Error::from(e.into_error()))?;
    Ok(("strength.csv".into(), bytes))
}

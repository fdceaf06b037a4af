//! Values that are possible but unusual (a unit mistake, most often): warnings at their lines.

use super::*;

/// The physically possible range of a case field, SI (cases/README.md, "Files and ranges"): a
/// finite number outside it is a typing or unit mistake (1e308 m, a density in kg/m³ given
/// where t/m³ is read), refused at `check` time with the range in the case's units.
pub(super) struct Plausible {
    pub(super) what: &'static str,
    pub(super) lo: f64,
    pub(super) hi: f64,
    /// The case unit of the quantity: how the message prints the range.
    pub(super) unit: Quantity,
    pub(super) hint: &'static str,
}

#[derive(Clone, Copy)]
pub(super) enum Quantity {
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
pub(super) const MAX_LENGTH_M: f64 = 1.0e4;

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
    pub(super) fn of(field: &str) -> Option<Plausible> {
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
    pub(super) fn in_units(&self, units: UnitSystem, scale: f64) -> (f64, f64, &'static str) {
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

/// Values that are possible but unusual, each a likely unit mistake (feet typed as metres, a
/// KG from the keel of another ship): the case runs, and `check`, `run` and the report say so.
pub(super) fn plausibility(cx: &Ctx, raw: &RawCase, ship: &Ship) -> Vec<CaseWarning> {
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
    out
}

/// The unusual values only the statics show, which [`Case::check`] adds to the reader's: a
/// negative GM at the loading's free-floating drafts (she would capsize afloat), and a water
/// depth less than a draft the case gives.
pub(super) fn statics_warnings(case: &Case) -> Vec<CaseWarning> {
    let (u, ship, lines) = (case.units, &case.ship, &case.lines);
    let l = u.length();
    let warn = |line: usize, field: &str, message: String| CaseError {
        file: case.file.display().to_string(),
        line,
        field: field.into(),
        message,
    };
    let mut out = Vec::new();
    let kg = ship.loading.kg;
    let afloat =
        ssmlp_core::statics::grounding::loading_afloat(&ship.hull, &ship.loading, &ship.env)
            .and_then(|(a, f, _)| ship.hull.hydrostatics(&ship.env, a, f));
    if let Ok(h) = &afloat {
        let gm = h.km_t - kg;
        if gm < 0.0 {
            out.push(warn(
                lines.kg,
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
    let depth = ship.env.water_depth_m;
    if depth > 0.0 {
        // Afloat, her free-floating drafts; aground, the drafts observed (a grounded ship
        // floats less deep than she would afloat, so those are the ones to compare).
        let drafts: Vec<f64> = match &case.grounding {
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
            out.push(warn(
                lines.water_depth,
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

//! The salvor's answers in one place: the figures `report.txt` leads with and `results.json`
//! carries, built once from the results in the case's units (a conversion at the edge; the
//! JSON names its units). Can we pull her off, and when? Will she break in this sea? Will
//! she lift off or pound?

use crate::analysis::Results;
use crate::case::Case;
use crate::report::statistic_name;
use serde::Serialize;
use ssmlp_core::statics::salvage::stability_aground;

/// Everything the summary says.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// `ssmlp <version>`.
    pub program: String,
    /// The case's title and file.
    pub case: String,
    /// The case file as given.
    pub file: String,
    /// When the run was made (UTC; `SOURCE_DATE_EPOCH` fixes it).
    pub date: String,
    /// Every file the case was read from, with its size and SHA-256.
    pub sources: Vec<crate::input::Source>,
    /// The units of every figure below.
    pub units: Units,
    /// True when she is aground.
    pub grounded: bool,
    /// The statistic of the wave figures and its duration, h.
    pub statistic: String,
    /// The storm duration, h.
    pub duration_h: f64,
    /// Pulling her off.
    pub pull_off: PullOff,
    /// Her stability aground.
    pub stability: Stability,
    /// What the allowables along the length are.
    pub allowables: String,
    /// Per sea and heading, the moment and shear along the length against the allowables.
    pub strength: Vec<Strength>,
    /// Per heading, the Hs of the first sea's family at which an allowable is reached.
    pub strength_hs: Vec<StrengthHs>,
    /// Per sea, heading and contact, the dynamic ground force against the reaction.
    pub lift_off: Vec<LiftOff>,
    /// Per heading and contact, the Hs of the first sea's family at which she lifts off.
    pub lift_off_hs: Vec<HeadingHs>,
    /// The warnings, in words.
    pub warnings: Vec<String>,
}

/// The unit names of the figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Units {
    /// Lengths and levels.
    pub length: String,
    /// Masses.
    pub mass: String,
    /// Forces.
    pub force: String,
    /// Moments.
    pub moment: String,
}

/// Can we pull her off, and when?
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PullOff {
    /// The ground reaction now.
    pub reaction: f64,
    /// Its centre along the ship.
    pub reaction_x: f64,
    /// The force to free her (μR + slope + adhesion), if the case gives a soil to pull on.
    pub freeing_force: Option<f64>,
    /// The rise of the water that refloats her.
    pub refloat_rise: Option<f64>,
    /// The pull the salvors can apply, if the case gives it.
    pub bollard_pull: Option<f64>,
    /// The same in the pull unit (short tons or tonnes-force).
    pub bollard_pull_in_pull_unit: Option<f64>,
    /// The pull against the freeing force, in words.
    pub pull_verdict: Option<String>,
    /// The lowest tide level from which the pull frees her, if it does within the table.
    pub pull_frees_from_level: Option<f64>,
    /// The figures at each level of the tide table.
    pub tide: Vec<TideLevel>,
    /// Each lightering option, then their combinations: the reaction and the refloat
    /// level after it.
    pub lightering: Vec<Lightering>,
}

/// Is she stable aground?
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stability {
    /// Virtual GM at the observed state (KM_T − W·KG/(W − R)).
    pub gm_virtual: Option<f64>,
    /// Virtual KG there.
    pub kg_virtual: Option<f64>,
    /// The least virtual GM over the tide table, and its level.
    pub least_gm_virtual: Option<f64>,
    /// The level of the least GM.
    pub least_at_level: Option<f64>,
    /// True when the virtual GM is negative anywhere in the table.
    pub negative_somewhere: bool,
}

/// One level of the tide table (None: she floats there, or the reaction left the contact).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TideLevel {
    /// The level relative to the observed state.
    pub level: f64,
    /// The reaction there.
    pub reaction: Option<f64>,
    /// Its centre along the ship.
    pub reaction_x: Option<f64>,
    /// The freeing force there.
    pub freeing_force: Option<f64>,
    /// True when the case's bollard pull is at least the freeing force there (or she floats).
    pub pull_frees: Option<bool>,
    /// Virtual GM there.
    pub gm_virtual: Option<f64>,
    /// Virtual KG there.
    pub kg_virtual: Option<f64>,
}

/// One lightering option, or several taken off together.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Lightering {
    /// Its name (names joined by " + ").
    pub name: String,
    /// The options, 1-based as in the case file's `[[salvage.lighten]]`.
    pub options: Vec<usize>,
    /// The mass taken off.
    pub mass: f64,
    /// The reaction after it.
    pub reaction_after: f64,
    /// True when it floats her.
    pub refloats: bool,
    /// The rise of the water from the observed state that floats her after it (≤ 0: none).
    pub refloat_rise: f64,
}

/// Still water plus wave against the allowables along the length, in one sea at one heading.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Strength {
    /// The sea's name.
    pub sea: String,
    /// The heading, degrees.
    pub heading_deg: f64,
    /// The worst station of the vertical bending moment.
    pub moment: Option<Check>,
    /// The worst station of the vertical shear force.
    pub shear: Option<Check>,
}

/// One load's worst station.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// Still water ± the wave statistic, signed (hogging / positive shear > 0).
    pub total: f64,
    /// The allowable there, on that side (a magnitude).
    pub allowable: f64,
    /// Where, along the ship.
    pub at_x: f64,
    /// |total| / allowable.
    pub fraction_of_allowable: f64,
}

/// Per heading, the Hs of the first sea's family at which each load first reaches its
/// allowable somewhere along the length.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StrengthHs {
    /// The heading, degrees.
    pub heading_deg: f64,
    /// The Hs for the bending moment (None: not up to the design's largest Hs).
    pub moment_hs: Option<f64>,
    /// Where.
    pub moment_at_x: Option<f64>,
    /// The Hs for the shear force.
    pub shear_hs: Option<f64>,
    /// Where.
    pub shear_at_x: Option<f64>,
}

/// An Hs found per heading (and contact).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HeadingHs {
    /// The heading, degrees.
    pub heading_deg: f64,
    /// The contact (1-based), for lift-off.
    pub contact: Option<usize>,
    /// The Hs, or None up to the design's largest Hs.
    pub hs: Option<f64>,
}

/// The dynamic ground force of one contact in one sea at one heading.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LiftOff {
    /// The sea's name.
    pub sea: String,
    /// The heading, degrees.
    pub heading_deg: f64,
    /// The contact, 1-based.
    pub contact: usize,
    /// Its static reaction.
    pub static_reaction: f64,
    /// The dynamic force's statistic.
    pub dynamic_force: f64,
    /// True when the dynamic force reaches the reaction: the contact opens and the linear
    /// answer no longer holds (`ssmlp simulate` follows it).
    pub lifts_off: bool,
}

impl Summary {
    /// The summary of `r` for `case`, in the case's units.
    pub fn of(case: &Case, r: &Results) -> Summary {
        let u = case.units;
        let st = &r.statics;
        let heading = |ih: usize| r.grid.headings.get(ih).copied().unwrap_or(0.0).to_degrees();
        let sea_name = |is: usize| case.seas.get(is).map_or(String::new(), |s| s.name.clone());
        let reaction = st.eq.reaction;
        let pull = case.salvage.bollard_pull_n;
        let tide: Vec<TideLevel> = st
            .tide
            .iter()
            .map(|t| {
                let free = t.freeing.as_ref().map(|ff| ff.total);
                TideLevel {
                    level: u.len(t.level_m),
                    reaction: t.eq.as_ref().map(|q| u.force_of(q.reaction)),
                    reaction_x: t.eq.as_ref().map(|q| u.len(q.reaction_x)),
                    freeing_force: free.map(|x| u.force_of(x)),
                    pull_frees: pull.map(|p| free.is_none_or(|x| p >= x)),
                    gm_virtual: t.stability.as_ref().map(|s| u.len(s.gm_virtual)),
                    kg_virtual: t.stability.as_ref().map(|s| u.len(s.kg_virtual)),
                }
            })
            .collect();
        let pull_off = PullOff {
            reaction: u.force_of(reaction),
            reaction_x: u.len(st.eq.reaction_x),
            freeing_force: st.freeing.as_ref().map(|f| u.force_of(f.total)),
            refloat_rise: st.refloat_m.map(|x| u.len(x)),
            bollard_pull: pull.map(|p| u.force_of(p)),
            bollard_pull_in_pull_unit: pull.map(|p| u.pull_of(p)),
            pull_verdict: pull
                .filter(|_| r.grounded)
                .map(|p| crate::report::pull_text(case, st, p)),
            pull_frees_from_level: pull
                .and_then(|p| crate::report::first_freeing_level(st, p))
                .map(|t| u.len(t.level_m)),
            tide,
            lightering: st
                .lighten
                .iter()
                .map(|l| Lightering {
                    name: l.name.clone(),
                    options: l.options.iter().map(|i| i + 1).collect(),
                    mass: u.mass_of(l.mass_kg),
                    reaction_after: u.force_of((reaction + l.change_n).max(0.0)),
                    refloats: l.refloats,
                    refloat_rise: u.len(l.refloat_rise_m),
                })
                .collect(),
        };
        let now = stability_aground(&st.eq, case.ship.loading.kg).ok();
        let least = st
            .tide
            .iter()
            .filter_map(|t| t.stability.map(|s| (t.level_m, s.gm_virtual)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let stability = Stability {
            gm_virtual: now.map(|s| u.len(s.gm_virtual)),
            kg_virtual: now.map(|s| u.len(s.kg_virtual)),
            least_gm_virtual: least.map(|x| u.len(x.1)),
            least_at_level: least.map(|x| u.len(x.0)),
            negative_somewhere: now.is_some_and(|s| s.gm_virtual < 0.0)
                || least.is_some_and(|x| x.1 < 0.0),
        };
        let x_of = |k: usize| u.len(case.ship.hull.x.get(k).copied().unwrap_or(0.0));
        let strength = r
            .seas
            .iter()
            .map(|sr| {
                let check = |c: &Option<crate::strength::Utilisation>, moment: bool| {
                    c.map(|c| {
                        let of = |v: f64| {
                            if moment {
                                u.moment_of(v)
                            } else {
                                u.force_of(v)
                            }
                        };
                        Check {
                            total: of(c.total),
                            allowable: of(c.allowable),
                            at_x: x_of(c.station),
                            fraction_of_allowable: c.ratio,
                        }
                    })
                };
                Strength {
                    sea: sea_name(sr.sea),
                    heading_deg: heading(sr.heading),
                    moment: check(&sr.checks[0], true),
                    shear: check(&sr.checks[1], false),
                }
            })
            .collect();
        let strength_hs = r
            .strength_hs
            .iter()
            .enumerate()
            .map(|(ih, [m, q])| StrengthHs {
                heading_deg: heading(ih),
                moment_hs: m.map(|(_, hs)| u.len(hs)),
                moment_at_x: m.map(|(k, _)| x_of(k)),
                shear_hs: q.map(|(_, hs)| u.len(hs)),
                shear_at_x: q.map(|(k, _)| x_of(k)),
            })
            .collect();
        let allowables = match r.allowables.source {
            crate::strength::AllowableSource::Table => format!(
                "the case's permissible seagoing moments and shear ({} read-out points, linear between)",
                case.design.allowables.len()
            ),
            crate::strength::AllowableSource::Rule => format!(
                "the rule's (IACS UR S11) {} and wave shear, distributed along the length as the rule distributes them (0 at the ends)",
                if case.design.includes_still_water {
                    "wave + design still-water moments"
                } else {
                    "wave moments"
                }
            ),
        };
        let mut lift_off = Vec::new();
        for sr in &r.seas {
            for (c, g) in sr.ground.iter().enumerate() {
                let r0 = r.contacts.get(c).map_or(0.0, |k| k.static_reaction_n);
                let dynamic = g.amplitude(case.waves.statistic);
                lift_off.push(LiftOff {
                    sea: sea_name(sr.sea),
                    heading_deg: heading(sr.heading),
                    contact: c + 1,
                    static_reaction: u.force_of(r0),
                    dynamic_force: u.force_of(dynamic),
                    lifts_off: dynamic >= r0,
                });
            }
        }
        let mut lift_off_hs = Vec::new();
        for (ih, per) in r.lift_off_hs.iter().enumerate() {
            for (c, hs) in per.iter().enumerate() {
                lift_off_hs.push(HeadingHs {
                    heading_deg: heading(ih),
                    contact: Some(c + 1),
                    hs: hs.map(|h| u.len(h)),
                });
            }
        }
        Summary {
            program: format!("ssmlp {}", env!("CARGO_PKG_VERSION")),
            case: case.title.clone(),
            file: case.file.display().to_string(),
            date: crate::record::run_date(),
            sources: case.sources.clone(),
            units: Units {
                length: u.length().to_string(),
                mass: u.mass().to_string(),
                force: u.force().to_string(),
                moment: u.moment().to_string(),
            },
            grounded: r.grounded,
            statistic: statistic_name(case.waves.statistic).to_string(),
            duration_h: case.waves.duration_s / 3600.0,
            pull_off,
            stability,
            allowables,
            strength,
            strength_hs,
            lift_off,
            lift_off_hs,
            warnings: r.warnings.iter().map(ToString::to_string).collect(),
        }
    }

    /// `results.json`.
    pub fn json(&self) -> Result<String, serde_json::Error> {
        serde_json::to_string_pretty(self)
    }

    /// The summary block `report.txt` leads with.
    pub fn text(&self) -> String {
        let (l, f, mo) = (&self.units.length, &self.units.force, &self.units.moment);
        let mut o = String::new();
        let mut line = |s: String| {
            o.push_str(&s);
            o.push('\n');
        };
        line("SUMMARY: THE SALVOR'S QUESTIONS".to_string());
        line("-".repeat(78));
        let p = &self.pull_off;
        if !self.grounded {
            line("pull off?       she is afloat: no ground reaction".to_string());
        } else {
            line(format!(
                "pull off?       ground reaction {:.2} {f} at x {:.3} {l}{}",
                p.reaction,
                p.reaction_x,
                p.freeing_force
                    .map_or(String::new(), |ff| format!("; freeing force {ff:.2} {f}"))
            ));
            line(match p.refloat_rise {
                Some(x) => format!("when?           she floats when the water rises {x:.3} {l}"),
                None => "when?           no refloat level found".to_string(),
            });
            if let Some(v) = &p.pull_verdict {
                line(format!("pull            {v}"));
            }
            for lt in &p.lightering {
                line(format!(
                    "lightering      take off {:.2} {} ({}): R {:.2} {f}, {}",
                    lt.mass,
                    self.units.mass,
                    lt.name,
                    lt.reaction_after,
                    if lt.refloats {
                        "she floats".to_string()
                    } else {
                        format!("she floats when the water rises {:.3} {l}", lt.refloat_rise)
                    }
                ));
            }
            if !p.tide.is_empty() {
                line(format!(
                    "tide            {:>9} {:>10} {:>9} {:>10} {:>8}{}",
                    format!("level {l}"),
                    format!("R {f}"),
                    format!("x_R {l}"),
                    format!("free {f}"),
                    format!("GM_v {l}"),
                    if p.bollard_pull.is_some() {
                        "  pull"
                    } else {
                        ""
                    }
                ));
                for t in &p.tide {
                    let cells = match (t.reaction, t.reaction_x) {
                        (Some(r), Some(x)) => format!(
                            "{r:>10.2} {x:>9.3} {:>10.2} {:>8}",
                            t.freeing_force.unwrap_or(0.0),
                            t.gm_virtual.map_or("-".into(), |g| format!("{g:.3}"))
                        ),
                        _ => format!("{:>10}", "afloat"),
                    };
                    let pull = match t.pull_frees {
                        Some(true) if t.reaction.is_some() => "  frees",
                        Some(false) => "  short",
                        _ => "",
                    };
                    line(format!("                {:>9.3} {cells}{pull}", t.level));
                }
            }
            let s = &self.stability;
            line(match (s.gm_virtual, s.kg_virtual) {
                (Some(gm), Some(kg)) => format!(
                    "stable?         {}: virtual GM {gm:.3} {l} (virtual KG {kg:.3} {l}) now{}",
                    if s.negative_somewhere { "NO" } else { "yes" },
                    match (s.least_gm_virtual, s.least_at_level) {
                        (Some(g), Some(at)) =>
                            format!("; least {g:.3} {l} at the level {at:+.3} {l}"),
                        _ => String::new(),
                    }
                ),
                _ => "stable?         not defined: the ground carries all her weight".to_string(),
            });
        }
        line(format!("allowables      {}", self.allowables));
        for (name, unit, pick) in [
            (
                "moment",
                mo,
                (|s: &Strength| s.moment.clone()) as fn(&Strength) -> Option<Check>,
            ),
            ("shear", f, |s: &Strength| s.shear.clone()),
        ] {
            let worst = self
                .strength
                .iter()
                .filter_map(|s| pick(s).map(|c| (s, c)))
                .max_by(|a, b| {
                    a.1.fraction_of_allowable
                        .total_cmp(&b.1.fraction_of_allowable)
                });
            line(match worst {
                Some((s, c)) => format!(
                    "break? {name:<8} {} {}: worst {} ({:.1} h) {:.1} {unit} = {:.0} % of the allowable {:.1} {unit} at x {:.3} {l}, sea \"{}\" at {:.0}°",
                    if c.fraction_of_allowable >= 1.0 { "YES" } else { "no " },
                    if c.total >= 0.0 { if name == "moment" { "hogging" } else { "positive" } } else if name == "moment" { "sagging" } else { "negative" },
                    self.statistic,
                    self.duration_h,
                    c.total,
                    100.0 * c.fraction_of_allowable,
                    c.allowable,
                    c.at_x,
                    s.sea,
                    s.heading_deg
                ),
                None => format!("break? {name:<8} no sea given, or no allowable"),
            });
        }
        if !self.strength_hs.is_empty() {
            let cell = |hs: Option<f64>, x: Option<f64>, heading: f64| match (hs, x) {
                (Some(hs), Some(x)) if hs <= 0.0 => {
                    format!("{heading:.0}° in still water already (x {x:.1} {l})")
                }
                (Some(hs), Some(x)) => format!("{heading:.0}° {hs:.2} {l} (x {x:.1} {l})"),
                _ => format!("{heading:.0}° not reached"),
            };
            let m: Vec<String> = self
                .strength_hs
                .iter()
                .map(|h| cell(h.moment_hs, h.moment_at_x, h.heading_deg))
                .collect();
            let q: Vec<String> = self
                .strength_hs
                .iter()
                .map(|h| cell(h.shear_hs, h.shear_at_x, h.heading_deg))
                .collect();
            line(format!("allowable at Hs moment: {}", m.join(", ")));
            line(format!("                shear: {}", q.join(", ")));
        }
        let lifting: Vec<&LiftOff> = self.lift_off.iter().filter(|x| x.lifts_off).collect();
        if self.grounded {
            line(if lifting.is_empty() {
                format!(
                    "lift off?       no: the dynamic ground force stays below the reaction in every sea ({} cases)",
                    self.lift_off.len()
                )
            } else {
                format!(
                    "lift off?       YES in {} of {} sea × heading × contact cases: the linear answer does not hold there; run `ssmlp simulate`",
                    lifting.len(),
                    self.lift_off.len()
                )
            });
            if !self.lift_off_hs.is_empty() {
                let cells: Vec<String> = self
                    .lift_off_hs
                    .iter()
                    .map(|h| {
                        let c = h.contact.unwrap_or(1);
                        match h.hs {
                            Some(hs) => format!("{:.0}° contact {c} {hs:.2} {l}", h.heading_deg),
                            None => format!("{:.0}° contact {c} not reached", h.heading_deg),
                        }
                    })
                    .collect();
                line(format!("lifts off       at Hs {}", cells.join(", ")));
            }
        }
        line(format!("warnings        {}", self.warnings.len()));
        o
    }
}

//! How she lies: `[grounding]` (the scenario and one observation) and `[soil]`.

use super::*;

pub(super) const SCENARIOS: [&str; 4] = ["pinnacle", "two-pinnacles", "shelf", "penetrable-shelf"];

/// The `[grounding]` table: the grounding, its observation in words, and the line of its
/// `[grounding.observed]` table (where [`Case::check`] names a statics that does not stand).
pub(super) fn grounding(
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
pub(super) fn scenario(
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
pub(super) fn observed_drafts(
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
pub(super) fn observed_depths(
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
pub(super) fn observed_rise(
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

pub(super) fn soil(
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

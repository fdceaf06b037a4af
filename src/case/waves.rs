//! The wave stage: `[waves]` (the grid, the sections, the reference point, terms from outside the model) and `[[sea]]`.

use super::*;

pub(super) type WavesOut = (Grid, Reference, f64, Option<f64>, f64, Statistic);

/// `[waves] sections` and `min_gap`: close-fit (the default) or the paper's Lewis forms,
/// which are deep water only.
pub(super) fn sections(
    cx: &Ctx,
    raw: &RawCase,
    env: &Environment,
) -> Result<(SectionMethod, f64), CaseError> {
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
pub(super) fn extra_terms(cx: &Ctx, raw: &RawCase) -> Result<ExtraTerms, CaseError> {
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

pub(super) fn waves(cx: &Ctx, raw: &RawCase) -> Result<WavesOut, CaseError> {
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

pub(super) const SPECTRA: [&str; 7] = [
    "one-parameter",
    "bretschneider",
    "bretschneider-tz",
    "ittc",
    "pierson-moskowitz",
    "jonswap",
    "table",
];

pub(super) fn seas(cx: &Ctx, seas: &[S<RawSea>], lm: f64) -> Result<Vec<Sea>, CaseError> {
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

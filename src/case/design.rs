//! What she is judged against and what is tried: `[design]` allowables, `[salvage]`, `[sweep]` and `[simulation]`.

use super::*;

/// The `[simulation]` table, checked (defaults where it is silent).
pub(super) fn simulation(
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

/// The `[[design.allowable]]` rows, checked: magnitudes > 0 in the case's units, positions in
/// increasing order.
pub(super) fn allowables(cx: &Ctx, raw: &RawCase) -> Result<Vec<AllowableRow>, CaseError> {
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

pub(super) const BOTTOMS: [&str; 5] = ["mud-clay", "sand", "gravel", "coral", "rock"];

pub(super) fn salvage(
    cx: &Ctx,
    raw: &RawCase,
    lm: f64,
    km: f64,
    pa: f64,
) -> Result<Salvage, CaseError> {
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
pub(super) fn sweep_axes(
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

//! The ship: `[environment]`, `[hull]` (a box, a ship form, offsets inline or from a CSV) and `[loading]`.

use super::*;

/// The rows (x, z, y) of an offsets CSV in the case's length unit, columns found by the
/// header's names `x`, `y` and `z` in any order (cases/README.md, `[hull]`). Errors
/// name the CSV's own file and line and quote at most the offending cell, shortened.
pub(super) fn offsets_rows(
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
pub(super) fn short(v: f64) -> String {
    if v != 0.0 && !(1e-4..1e7).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// At most 24 characters of a cell, for messages.
pub(super) fn shortened(cell: &str) -> String {
    let mut out: String = cell.chars().take(24).collect();
    if cell.chars().count() > 24 {
        out.push('…');
    }
    out
}

/// Drafts for the block coefficient: the observed drafts if given, else the loading's
/// free-floating ones, else the hull's mid-depth.
pub(super) fn environment(cx: &Ctx, raw: &RawCase) -> Result<Environment, CaseError> {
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

pub(super) const HULL_TYPES: [&str; 3] = ["box", "ship-form", "stations"];

pub(super) fn hull(cx: &Ctx, h: &S<RawHull>) -> Result<(Box<Hull>, String), CaseError> {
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

pub(super) fn stations_hull(cx: &Ctx, h: &S<RawHull>) -> Result<(Box<Hull>, String), CaseError> {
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

pub(super) type Items = Vec<Item>;

pub(super) fn loading(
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

//! `ssmlp sweep`: soils × embedments × headings × sea states × tides, in
//! parallel (rayon), one CSV row per condition and a summary plot. The hydrodynamics are
//! computed once per tide level (the drafts change with the tide) and reused for every soil,
//! embedment, heading and sea: the paper's 364-condition barge study is the
//! example case.

use plotters::prelude::*;
use rayon::prelude::*;

use crate::analysis::{self, AnalysisError, Stage};
use crate::case::Case;
use crate::pipeline::{self, Grid};
use crate::plots::{legend, span, swatch, COLOURS, DESIGN, SIZE};
use ssmlp_core::spectra::response_statistics;
use ssmlp_core::statics::salvage::tide_equilibrium;
use ssmlp_core::statics::still_water_loads;
use ssmlp_core::Error;

/// One condition's result.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Tide level, m.
    pub tide_m: f64,
    /// Soil name.
    pub soil: String,
    /// Embedment, m.
    pub embedment_m: f64,
    /// Heading, rad.
    pub heading_rad: f64,
    /// Sea index.
    pub sea: usize,
    /// True when aground at this tide.
    pub aground: bool,
    /// Ground reaction, N.
    pub reaction_n: f64,
    /// Its centre, m.
    pub reaction_x_m: f64,
    /// Heave RAO peak at G (ω ≥ 0.5 rad/s), m/m, and its frequency.
    pub heave_peak: (f64, f64),
    /// Largest total bending moment (signed), N·m, and its station x, m.
    pub bm_total: (f64, f64),
    /// The wave statistic there, N·m.
    pub bm_wave: f64,
    /// Total over the design value on its side.
    pub design_ratio: f64,
    /// Statistic of the vertical dynamic ground force, first contact, N.
    pub ground_force: f64,
    /// True when some contact's dynamic force reaches its static reaction: it lifts off.
    pub lifts_off: bool,
}

/// Number of conditions of a case's sweep.
pub fn count(case: &Case) -> usize {
    let a = &case.sweep;
    a.tides_m.len() * a.soils.len() * a.embedments_m.len() * a.headings_rad.len() * a.seas.len()
}

/// Run the sweep; `tick` is called once per (tide, soil, embedment) group done.
pub fn run(case: &Case, tick: &(dyn Fn() + Sync)) -> Result<Vec<Row>, AnalysisError> {
    let a = &case.sweep;
    let grid = Grid {
        omegas: case.waves.grid.omegas.clone(),
        headings: a.headings_rad.clone(),
    };
    let base = analysis::statics(case)?;
    let design = analysis::design_values(case, &base.rule);
    let s = &case.ship;
    // Per tide: the equilibrium (afloat levels float free) and the hydrodynamics.
    let per_tide: Vec<_> = a
        .tides_m
        .par_iter()
        .map(|&h| {
            let eq = match &case.grounding {
                None => base.eq,
                Some(_) if h == 0.0 => base.eq,
                Some(g) => match tide_equilibrium(&s.hull, &s.loading, &s.env, g, h) {
                    Ok(e) if e.reaction > 0.0 => e,
                    Ok(_) | Err(Error::NotAground { .. }) => analysis::floating_equilibrium(case)?,
                    Err(e) => {
                        return Err(AnalysisError {
                            stage: "tide",
                            error: e,
                        })
                    }
                },
            };
            let aground = analysis::is_aground(case, &eq);
            let soil0 = a.soils.first().map_or(case.soil.soil, |x| x.1);
            let g = analysis::grounded_parts(case, eq, soil0, case.soil.embedment_m);
            let cond = analysis::condition(case, &g)?;
            let hydro = pipeline::hydrodynamics(&cond, &grid).at("hydrodynamics")?;
            let still = still_water_loads(&s.hull, &s.loading, &s.env, &eq).at("still water")?;
            Ok((h, eq, aground, hydro, still.moment[..still.n].to_vec()))
        })
        .collect::<Result<_, AnalysisError>>()?;
    let mut groups = Vec::new();
    for t in 0..per_tide.len() {
        for si in 0..a.soils.len() {
            for &e in &a.embedments_m {
                groups.push((t, si, e));
            }
        }
    }
    let gacc = s.env.gravity_m_s2;
    let rows: Vec<Vec<Row>> = groups
        .par_iter()
        .map(|&(t, si, e)| {
            let (h, eq, aground, hydro, still) = &per_tide[t];
            let (name, soil) = &a.soils[si];
            let g = analysis::grounded_parts(case, *eq, *soil, e);
            let cond = analysis::condition(case, &g)?;
            let resp = pipeline::responses(&cond, &grid, hydro).at("motions")?;
            let axis = case.waves.moment_axis_m.unwrap_or(s.hull.waterline_at(
                cond.reference_x_m,
                cond.draft_aft_m,
                cond.draft_fwd_m,
            ));
            let loads =
                pipeline::loads(&cond, &s.loading, &grid, hydro, &resp, axis).at("loads")?;
            let mut out = Vec::new();
            for ih in 0..grid.headings.len() {
                let heave = pipeline::heave_at_cog(&cond, &grid, &resp, ih);
                let k = pipeline::resonance(&grid, &heave);
                for &is in &a.seas {
                    let spec = case.seas[is].spectrum();
                    let m = pipeline::moment_in_sea(
                        &grid,
                        &loads,
                        ih,
                        still,
                        &spec,
                        gacc,
                        case.waves.duration_s,
                        case.waves.statistic,
                    )
                    .at("statistics")?;
                    // Each contact's dynamic vertical force against its static reaction:
                    // beyond it the contact opens (the linear answer no longer holds).
                    let mut forces = Vec::with_capacity(g.n);
                    for c in 0..g.n {
                        let rao: Vec<f64> = (0..grid.omegas.len())
                            .map(|io| resp[grid.index(io, ih)].contact_force[c][2].norm())
                            .collect();
                        forces.push(
                            response_statistics(
                                &grid.omegas,
                                &rao,
                                &spec,
                                gacc,
                                case.waves.duration_s,
                            )
                            .at("statistics")?
                            .amplitude(case.waves.statistic),
                        );
                    }
                    let gf = forces.first().copied().unwrap_or(0.0);
                    let lifts_off = forces
                        .iter()
                        .zip(&g.contacts[..g.n])
                        .any(|(f, c)| *f >= c.static_reaction_n);
                    let d = if m.max_total < 0.0 {
                        design.0
                    } else {
                        design.1
                    };
                    out.push(Row {
                        tide_m: *h,
                        soil: name.clone(),
                        embedment_m: if *aground { e } else { 0.0 },
                        heading_rad: grid.headings[ih],
                        sea: is,
                        aground: *aground,
                        reaction_n: if *aground { eq.reaction } else { 0.0 },
                        reaction_x_m: eq.reaction_x,
                        heave_peak: (heave.get(k).copied().unwrap_or(0.0), grid.omegas[k]),
                        bm_total: (m.max_total, s.hull.x[m.max_station]),
                        bm_wave: m.wave[m.max_station],
                        design_ratio: m.max_total / d,
                        ground_force: gf,
                        lifts_off,
                    });
                }
            }
            tick();
            Ok(out)
        })
        .collect::<Result<_, AnalysisError>>()?;
    Ok(rows.into_iter().flatten().collect())
}

/// Number of (tide, soil, embedment) groups: the progress bar's length.
pub fn groups(case: &Case) -> usize {
    let a = &case.sweep;
    a.tides_m.len() * a.soils.len() * a.embedments_m.len()
}

/// One CSV row per condition.
pub fn csv(case: &Case, rows: &[Row]) -> Result<Vec<u8>, csv::Error> {
    let u = case.units;
    let (l, f, mo) = (u.length(), u.force(), u.moment());
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        format!("tide {l}"),
        "soil".into(),
        format!("embedment {l}"),
        "heading deg".into(),
        "sea".into(),
        "state".into(),
        format!("R {f}"),
        format!("x_R {l}"),
        format!("heave peak at G {l}/{l}"),
        "heave peak omega rad/s".into(),
        format!("largest total BM {mo}"),
        format!("at x {l}"),
        format!("wave BM there {mo}"),
        "total / design".into(),
        format!("ground force {f}"),
        "lifts off".into(),
    ])?;
    for r in rows {
        w.write_record([
            format!("{:.4}", u.len(r.tide_m)),
            r.soil.clone(),
            format!("{:.4}", u.len(r.embedment_m)),
            format!("{:.1}", r.heading_rad.to_degrees()),
            case.seas[r.sea].name.clone(),
            if r.aground { "aground" } else { "afloat" }.into(),
            format!("{:.6e}", u.force_of(r.reaction_n)),
            format!("{:.4}", u.len(r.reaction_x_m)),
            format!("{:.6e}", r.heave_peak.0),
            format!("{:.3}", r.heave_peak.1),
            format!("{:.6e}", u.moment_of(r.bm_total.0)),
            format!("{:.4}", u.len(r.bm_total.1)),
            format!("{:.6e}", u.moment_of(r.bm_wave)),
            format!("{:.5}", r.design_ratio),
            format!("{:.6e}", u.force_of(r.ground_force)),
            if r.lifts_off { "yes" } else { "no" }.into(),
        ])?;
    }
    w.into_inner().map_err(|e| csv::Error::from(e.into_error()))
}

/// Most panels of the summary plot (a sweep of more headings × seas × tides shows the first).
pub const MAX_PANELS: usize = 24;

/// The summary plot: total bending moment over the design value against embedment, one line
/// per soil, in one panel per heading for every sea and tide of the sweep; the conditions
/// that lift off are ringed.
pub fn summary_plot(case: &Case, rows: &[Row]) -> Result<String, String> {
    let u = case.units;
    let a = &case.sweep;
    if a.tides_m.is_empty() || a.seas.is_empty() || a.headings_rad.is_empty() {
        return Err("sweep: nothing to plot".into());
    }
    let mut panels_of: Vec<(f64, usize, f64)> = Vec::new();
    for &t in &a.tides_m {
        for &sea in &a.seas {
            for &hd in &a.headings_rad {
                panels_of.push((t, sea, hd));
            }
        }
    }
    let all = panels_of.len();
    panels_of.truncate(MAX_PANELS);
    let cols = a.headings_rad.len().clamp(1, 4);
    let nrows = panels_of.len().div_ceil(cols);
    let (e0, e1) = span(a.embedments_m.iter().map(|e| u.len(*e)));
    let (_, hi) = span(rows.iter().map(|r| r.design_ratio.abs()).chain([1.0]));
    let err = |e: &dyn std::fmt::Debug| format!("plot: {e:?}");
    let height = SIZE.1.max(40 + 300 * nrows as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (SIZE.0 + 240, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let root = root
            .titled(
                &format!(
                    "Largest total BM / design against embedment, per soil{}; ringed: lifts off",
                    if all > MAX_PANELS {
                        format!(" (the first {MAX_PANELS} of {all} panels)")
                    } else {
                        String::new()
                    }
                ),
                ("sans-serif", 18),
            )
            .map_err(|e| err(&e))?;
        let panels = root.split_evenly((nrows, cols));
        for (k, (p, &(t, sea, hd))) in panels.iter().zip(&panels_of).enumerate() {
            let mut chart = ChartBuilder::on(p)
                .caption(
                    format!(
                        "{:.0}°, \"{}\", tide {:+.2} {}",
                        hd.to_degrees(),
                        case.seas[sea].name,
                        u.len(t),
                        u.length()
                    ),
                    ("sans-serif", 14),
                )
                .margin(6)
                .x_label_area_size(30)
                .y_label_area_size(45)
                .build_cartesian_2d(e0..e1, 0.0..hi)
                .map_err(|e| err(&e))?;
            chart
                .configure_mesh()
                .x_desc(format!("embedment {}", u.length()))
                .y_desc("|total| / design")
                .draw()
                .map_err(|e| err(&e))?;
            chart
                .draw_series(DashedLineSeries::new(
                    [(e0, 1.0), (e1, 1.0)],
                    6,
                    4,
                    DESIGN.stroke_width(2),
                ))
                .map_err(|e| err(&e))?;
            let here = |r: &&Row| r.tide_m == t && r.sea == sea && r.heading_rad == hd;
            // Afloat at this tide: no soil, no embedment; the free-floating ratio across.
            if let Some(f) = rows.iter().filter(here).find(|r| !r.aground) {
                let y = f.design_ratio.abs();
                chart
                    .draw_series(DashedLineSeries::new(
                        [(e0, y), (e1, y)],
                        2,
                        3,
                        BLACK.stroke_width(2),
                    ))
                    .map_err(|e| err(&e))?;
                chart
                    .draw_series([Text::new(
                        format!("afloat at this tide: {y:.2}"),
                        (e0 + 0.05 * (e1 - e0), y + 0.05 * hi),
                        ("sans-serif", 13),
                    )])
                    .map_err(|e| err(&e))?;
                continue;
            }
            for (si, (name, _)) in a.soils.iter().enumerate() {
                let c = COLOURS[si % COLOURS.len()];
                let mine: Vec<&Row> = rows
                    .iter()
                    .filter(here)
                    .filter(|r| &r.soil == name)
                    .collect();
                let pts: Vec<(f64, f64)> = mine
                    .iter()
                    .map(|r| (u.len(r.embedment_m), r.design_ratio.abs()))
                    .collect();
                let s = chart
                    .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                    .map_err(|e| err(&e))?;
                if k == 0 {
                    s.label(name.clone()).legend(swatch(c));
                }
                chart
                    .draw_series(mine.iter().filter(|r| r.lifts_off).map(|r| {
                        Circle::new(
                            (u.len(r.embedment_m), r.design_ratio.abs()),
                            5,
                            c.stroke_width(1),
                        )
                    }))
                    .map_err(|e| err(&e))?;
            }
            if k == 0 {
                legend(&mut chart, SeriesLabelPosition::LowerRight)?;
            }
        }
        root.present().map_err(|e| err(&e))?;
    }
    Ok(svg)
}

//! SVG plots of a run, drawn with plotters, in the case's units: the ship as she lies, the
//! motion RAOs, the bending-moment distribution (still water, significant, maximum, design),
//! the strength envelopes along the length, the bending moment against Hs with the design
//! line, the ground force's RAOs and its statistic against Hs, and R and the freeing force
//! against the tide.

use plotters::prelude::*;

mod ground;
mod hull;
mod strength;
pub use ground::{ground_raos, ground_vs_hs};
pub use hull::{hull, WATER};
pub use strength::strength;

use crate::analysis::Results;
use crate::case::Case;
use crate::report::statistic_name;

/// One SVG: its name and its text.
pub type Plot = (String, String);

/// A plotting failure, in words.
pub type PlotError = String;

/// Size of every plot, px.
pub const SIZE: (u32, u32) = (960, 640);

/// Line colours, one per heading or soil (colour-blind-safe Okabe–Ito order).
pub const COLOURS: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(86, 180, 233),
    RGBColor(230, 159, 0),
    RGBColor(0, 0, 0),
];

/// The design line's colour (also looked for by the PNG test).
pub const DESIGN: RGBColor = RGBColor(220, 0, 0);

pub(crate) fn err<E: std::fmt::Debug>(e: E) -> PlotError {
    format!("plot: {e:?}")
}

/// A legend's sample of a 2 px line in colour `c`.
pub fn swatch(c: RGBColor) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
}

/// Draw the legend of `chart` at `pos`, on a pale box.
pub fn legend<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    pos: SeriesLabelPosition,
) -> Result<(), PlotError>
where
    DB: DrawingBackend + 'a,
    CT: plotters::coord::CoordTranslate,
{
    chart
        .configure_series_labels()
        .position(pos)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(err)
}

/// The contact patches' extents along the ship, in the case's length unit (a pinnacle of no
/// length gets a band of 1 % of L, so it shows).
pub fn contact_bands(case: &Case, r: &Results) -> Vec<(f64, f64)> {
    let u = case.units;
    let w = 0.005 * case.ship.hull.lpp();
    r.contacts
        .iter()
        .map(|c| {
            let (a, b) = c.span();
            let (a, b) = if b - a < 2.0 * w {
                (a - w, b + w)
            } else {
                (a, b)
            };
            (u.len(a), u.len(b))
        })
        .collect()
}

/// The colour of the soil under a contact (also looked for by the PNG test).
pub const CONTACT: RGBColor = RGBColor(150, 110, 60);
/// The contact bands' shade behind curves: the soil's colour, pale (looked for by the PNG
/// test).
pub const CONTACT_SHADE: RGBColor = RGBColor(245, 205, 150);

/// Shade the contact bands of `chart` over `lo..hi` and label them once.
pub fn draw_contacts<'a, DB>(
    chart: &mut ChartContext<
        'a,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    bands: &[(f64, f64)],
    lo: f64,
    hi: f64,
) -> Result<(), PlotError>
where
    DB: DrawingBackend + 'a,
{
    for (i, &(a, b)) in bands.iter().enumerate() {
        let s = chart
            .draw_series([Rectangle::new([(a, lo), (b, hi)], CONTACT_SHADE.filled())])
            .map_err(err)?;
        if i == 0 {
            s.label("contact").legend(|(x, y)| {
                Rectangle::new([(x, y - 5), (x + 18, y + 5)], CONTACT_SHADE.filled())
            });
        }
    }
    Ok(())
}

/// The one chart of a single-panel plot on `root`: `caption` above it, the plots' margins
/// and label areas, the axes' ranges and descriptions, and the mesh drawn.
pub fn single_chart<'a, DB: DrawingBackend + 'a>(
    root: &'a DrawingArea<DB, plotters::coord::Shift>,
    caption: impl AsRef<str>,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    x_desc: impl Into<String>,
    y_desc: impl Into<String>,
) -> Result<
    ChartContext<
        'a,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    PlotError,
> {
    let mut chart = ChartBuilder::on(root)
        .caption(caption, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(90)
        .build_cartesian_2d(x, y)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()
        .map_err(err)?;
    Ok(chart)
}

/// A padded range around values.
pub fn span(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = 0.05 * (hi - lo).max(1e-9 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// Every plot of a run.
pub fn plots(case: &Case, r: &Results) -> Result<Vec<Plot>, PlotError> {
    let mut v = vec![
        hull(case, r)?,
        raos(case, r)?,
        bm_distribution(case, r)?,
        strength(case, r)?,
    ];
    if !r.contacts.is_empty() {
        v.push(ground_raos(case, r)?);
        if !r.ground_vs_hs.is_empty() {
            v.push(ground_vs_hs(case, r)?);
        }
    }
    if !r.bm_vs_hs.is_empty() {
        v.push(bm_vs_hs(case, r)?);
    }
    if !r.statics.tide.is_empty() {
        v.push(("r_vs_tide.svg".into(), r_vs_tide(case, &r.statics)?));
    }
    Ok(v)
}

/// Heave, roll and pitch RAOs at G against frequency, one line per heading (with sway and
/// yaw when she is on one pinnacle).
pub fn raos(case: &Case, r: &Results) -> Result<Plot, PlotError> {
    let u = case.units;
    let l = u.length();
    // On one pinnacle she can swing about it: sway and yaw are free and shown too.
    let pinnacle = matches!(
        case.grounding.as_ref().map(|g| g.scenario),
        Some(ssmlp_core::statics::Scenario::Pinnacle { .. })
    );
    let modes: &[(usize, &str)] = if pinnacle {
        &[
            (1, "sway"),
            (2, "heave"),
            (3, "roll"),
            (4, "pitch"),
            (5, "yaw"),
        ]
    } else {
        &[(2, "heave"), (3, "roll"), (4, "pitch")]
    };
    // Five panels get half as much height again.
    let size = (SIZE.0, SIZE.1 * modes.len() as u32 / 3);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root
            .titled(
                &format!("Motion RAOs at G — {}", case.title),
                ("sans-serif", 18),
            )
            .map_err(err)?;
        let panels = root.split_evenly((modes.len(), 1));
        let w0 = r.grid.omegas.first().copied().unwrap_or(0.0);
        let w1 = r.grid.omegas.last().copied().unwrap_or(1.0);
        for (p, &(mode, name)) in panels.iter().zip(modes) {
            let unit = if mode < 3 {
                format!("{l}/{l}")
            } else {
                format!("deg/{l}")
            };
            let val = |io: usize, ih: usize| {
                let a = r.at_cog[r.grid.index(io, ih)][mode].norm();
                if mode < 3 {
                    a
                } else {
                    u.per_length(a).to_degrees()
                }
            };
            let nh = r.grid.headings.len();
            let (_, hi) = span(
                (0..r.grid.omegas.len())
                    .flat_map(|io| (0..nh).map(move |ih| (io, ih)))
                    .map(|(io, ih)| val(io, ih)),
            );
            let mut chart = ChartBuilder::on(p)
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(60)
                .build_cartesian_2d(w0..w1, 0.0..hi.max(1e-9))
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_desc("ω rad/s")
                .y_desc(format!("{name} {unit}"))
                .draw()
                .map_err(err)?;
            for ih in 0..nh {
                let c = COLOURS[ih % COLOURS.len()];
                chart
                    .draw_series(LineSeries::new(
                        (0..r.grid.omegas.len()).map(|io| (r.grid.omegas[io], val(io, ih))),
                        c.stroke_width(2),
                    ))
                    .map_err(err)?
                    .label(format!("{:.0}°", r.grid.headings[ih].to_degrees()))
                    .legend(swatch(c));
            }
            legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        }
        root.present().map_err(err)?;
    }
    Ok(("raos.svg".into(), svg))
}

/// The sea-and-heading result with the largest |total| of the first sea.
pub fn worst_case(r: &Results) -> Option<&crate::analysis::SeaResult> {
    r.seas.iter().filter(|s| s.sea == 0).max_by(|a, b| {
        a.moment
            .max_total
            .abs()
            .total_cmp(&b.moment.max_total.abs())
    })
}

/// The bending moment along the ship: still water, still water ± significant and ±
/// maximum of the worst heading of the first sea, and the design values.
pub fn bm_distribution(case: &Case, r: &Results) -> Result<Plot, PlotError> {
    let u = case.units;
    let (l, mo) = (u.length(), u.moment());
    let n = r.statics.still.n;
    let x: Vec<f64> = case.ship.hull.x[..n].iter().map(|v| u.len(*v)).collect();
    let still: Vec<f64> = r.statics.still.moment[..n]
        .iter()
        .map(|v| u.moment_of(*v))
        .collect();
    let worst = worst_case(r);
    let mut curves: Vec<(String, Vec<f64>, RGBColor)> =
        vec![("still water".into(), still.clone(), BLACK)];
    let mut title = format!("Bending moment (hogging +) — {}", case.title);
    if let Some(w) = worst {
        let hd = r.grid.headings[w.heading].to_degrees();
        title = format!(
            "Bending moment (hogging +), \"{}\" at {hd:.0}°",
            case.seas[w.sea].name
        );
        let sig: Vec<f64> = w
            .moment_significant
            .iter()
            .map(|v| u.moment_of(*v))
            .collect();
        let max: Vec<f64> = w.moment.wave.iter().map(|v| u.moment_of(*v)).collect();
        curves.push((
            "still ± significant".into(),
            still.iter().zip(&sig).map(|(s, a)| s + a).collect(),
            COLOURS[0],
        ));
        curves.push((
            String::new(),
            still.iter().zip(&sig).map(|(s, a)| s - a).collect(),
            COLOURS[0],
        ));
        curves.push((
            format!("still ± {}", statistic_name(case.waves.statistic)),
            still.iter().zip(&max).map(|(s, a)| s + a).collect(),
            COLOURS[1],
        ));
        curves.push((
            String::new(),
            still.iter().zip(&max).map(|(s, a)| s - a).collect(),
            COLOURS[1],
        ));
    }
    let (dsag, dhog) = (u.moment_of(r.design.0), u.moment_of(r.design.1));
    let (lo, hi) = span(
        curves
            .iter()
            .flat_map(|c| c.1.iter().copied())
            .chain([dsag, dhog]),
    );
    // Room below everything for the legend, so it covers no curve and no design line.
    let lo = lo - 0.45 * (hi - lo);
    let (x0, x1) = (
        x.first().copied().unwrap_or(0.0),
        x.last().copied().unwrap_or(1.0),
    );
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = single_chart(
            &root,
            title,
            x0..x1,
            lo..hi,
            format!("x {l} from the hull datum (AP at {x0:.1}, FP at {x1:.1})"),
            format!("bending moment {mo}"),
        )?;
        draw_contacts(&mut chart, &contact_bands(case, r), lo, hi)?;
        for (name, v, c) in &curves {
            let c = *c;
            let s = chart
                .draw_series(LineSeries::new(
                    x.iter().copied().zip(v.iter().copied()),
                    c.stroke_width(2),
                ))
                .map_err(err)?;
            if !name.is_empty() {
                s.label(name.clone()).legend(swatch(c));
            }
        }
        for (d, name) in [(dsag, "design sagging"), (dhog, "design hogging")] {
            chart
                .draw_series(DashedLineSeries::new(
                    [(x0, d), (x1, d)],
                    8,
                    5,
                    DESIGN.stroke_width(2),
                ))
                .map_err(err)?
                .label(format!("{name} (midship) {d:.0} {mo}"))
                .legend(swatch(DESIGN));
        }
        legend(&mut chart, SeriesLabelPosition::LowerLeft)?;
        root.present().map_err(err)?;
    }
    Ok(("bm_distribution.svg".into(), svg))
}

/// Largest total bending moment against Hs, one line per heading, with the design line.
pub fn bm_vs_hs(case: &Case, r: &Results) -> Result<Plot, PlotError> {
    let u = case.units;
    let (l, mo) = (u.length(), u.moment());
    let hs: Vec<f64> = case.design.hs_table_m.iter().map(|v| u.len(*v)).collect();
    let (dsag, dhog) = (u.moment_of(r.design.0), u.moment_of(r.design.1));
    let all = r.bm_vs_hs.iter().flatten().map(|(t, _)| u.moment_of(*t));
    let sagging = r
        .bm_vs_hs
        .iter()
        .flatten()
        .filter(|(t, _)| *t < 0.0)
        .count()
        * 2
        >= r.bm_vs_hs.iter().flatten().count();
    let design = if sagging { dsag } else { dhog };
    let (lo, hi) = span(all.chain([design, 0.0]));
    let (h0, h1) = (0.0, hs.last().copied().unwrap_or(1.0) * 1.02);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = single_chart(
            &root,
            format!(
                "Largest total bending moment against Hs ({}, {})",
                case.seas.first().map_or("", |s| s.name.as_str()),
                statistic_name(case.waves.statistic)
            ),
            h0..h1,
            lo..hi,
            format!("significant wave height Hs {l}"),
            format!("still water + wave {mo}"),
        )?;
        for (ih, row) in r.bm_vs_hs.iter().enumerate() {
            let c = COLOURS[ih % COLOURS.len()];
            chart
                .draw_series(LineSeries::new(
                    hs.iter()
                        .copied()
                        .zip(row.iter().map(|(t, _)| u.moment_of(*t))),
                    c.stroke_width(2),
                ))
                .map_err(err)?
                .label(format!("{:.0}°", r.grid.headings[ih].to_degrees()))
                .legend(swatch(c));
            chart
                .draw_series(
                    hs.iter()
                        .copied()
                        .zip(row.iter().map(|(t, _)| u.moment_of(*t)))
                        .map(|p| Circle::new(p, 3, c.filled())),
                )
                .map_err(err)?;
        }
        chart
            .draw_series(DashedLineSeries::new(
                [(h0, design), (h1, design)],
                8,
                5,
                DESIGN.stroke_width(2),
            ))
            .map_err(err)?
            .label(format!("design {design:.0} {mo}"))
            .legend(swatch(DESIGN));
        legend(
            &mut chart,
            if sagging {
                SeriesLabelPosition::UpperRight
            } else {
                SeriesLabelPosition::LowerRight
            },
        )?;
        root.present().map_err(err)?;
    }
    Ok(("bm_vs_hs.svg".into(), svg))
}

/// The ground reaction and the freeing force against the tide level, both reaching zero at
/// the refloat level; the case's bollard pull as a level line; and the refloat level after
/// each lightering option (and all of them together) as a vertical line.
pub fn r_vs_tide(case: &Case, st: &crate::analysis::Statics) -> Result<String, PlotError> {
    let u = case.units;
    let (l, f) = (u.length(), u.force());
    let refloat = st.refloat_m.map(|h| u.len(h));
    // Levels where the reaction is on the contact, then the refloat level at zero.
    let mut reaction: Vec<(f64, f64)> = Vec::new();
    let mut freeing: Vec<(f64, f64)> = Vec::new();
    for t in st.tide.iter().filter(|t| !t.max_moment.is_nan()) {
        let x = u.len(t.level_m);
        if t.eq.is_none() && refloat.is_some_and(|h| x > h) {
            continue;
        }
        reaction.push((x, u.force_of(t.eq.map_or(0.0, |q| q.reaction))));
        freeing.push((x, u.force_of(t.freeing.map_or(0.0, |ff| ff.total))));
    }
    if let Some(h) = refloat {
        for v in [&mut reaction, &mut freeing] {
            v.push((h, 0.0));
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
    }
    let afloat: Vec<(f64, f64)> = st
        .tide
        .iter()
        .filter(|t| t.eq.is_none() && !t.max_moment.is_nan())
        .map(|t| (u.len(t.level_m), 0.0))
        .filter(|p| refloat.is_none_or(|h| p.0 >= h))
        .collect();
    let pull = case.salvage.bollard_pull_n.map(|p| u.force_of(p));
    let options: Vec<(String, f64)> = st
        .lighten
        .iter()
        .filter(|lr| lr.options.len() == 1 || lr.options.len() == case.salvage.lighten.len())
        .map(|lr| (lr.name.clone(), u.len(lr.refloat_rise_m)))
        .collect();
    let (x0, x1) = span(
        st.tide
            .iter()
            .map(|t| u.len(t.level_m))
            .chain(refloat)
            .chain(options.iter().map(|o| o.1)),
    );
    let (_, hi) = span(
        reaction
            .iter()
            .chain(&freeing)
            .map(|p| p.1)
            .chain(pull)
            .chain([0.0]),
    );
    // Headroom for the legend above the curves: one line per series.
    let lines = 2 + usize::from(refloat.is_some()) + usize::from(pull.is_some()) + options.len();
    let hi = hi.max(1e-9) * (1.0 + 0.06 * lines as f64);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = single_chart(
            &root,
            "Ground reaction and freeing force against the tide",
            x0..x1,
            0.0..hi,
            format!("water level above the observed state {l}"),
            format!("force {f}"),
        )?;
        // The refloat line under the curves, so they show where they reach zero.
        if let Some(h) = refloat.filter(|h| (x0..=x1).contains(h)) {
            chart
                .draw_series(DashedLineSeries::new(
                    [(h, 0.0), (h, hi)],
                    8,
                    5,
                    COLOURS[2].stroke_width(2),
                ))
                .map_err(err)?
                .label(format!("refloat: {h:+.2} {l}"))
                .legend(swatch(COLOURS[2]));
        }
        for (pts, c, name) in [
            (&reaction, COLOURS[0], "ground reaction R"),
            (&freeing, COLOURS[1], "freeing force"),
        ] {
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
                .map_err(err)?
                .label(name)
                .legend(swatch(c));
            chart
                .draw_series(pts.iter().map(|p| Circle::new(*p, 3, c.filled())))
                .map_err(err)?;
        }
        chart
            .draw_series(
                afloat
                    .iter()
                    .map(|p| Circle::new(*p, 3, COLOURS[0].filled())),
            )
            .map_err(err)?;
        if let Some(p) = pull {
            chart
                .draw_series(DashedLineSeries::new(
                    [(x0, p), (x1, p)],
                    8,
                    5,
                    COLOURS[3].stroke_width(2),
                ))
                .map_err(err)?
                .label(format!("bollard pull {p:.0} {f}"))
                .legend(swatch(COLOURS[3]));
        }
        for (i, (name, h)) in options.iter().enumerate() {
            let c = COLOURS[4 + i % 3];
            chart
                .draw_series(DashedLineSeries::new(
                    [(*h, 0.0), (*h, 0.5 * hi)],
                    3,
                    4,
                    c.stroke_width(2),
                ))
                .map_err(err)?
                .label(format!("refloat after {name}: {h:+.2} {l}"))
                .legend(swatch(c));
        }
        legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

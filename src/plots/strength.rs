//! `strength.svg`: the vertical bending moment and shear force along the length, still water
//! and the envelope of still water ± wave over every sea and heading, against the allowables
//! at each station (statics.md §4.1), with the contacts shaded.

use plotters::prelude::*;

use super::{contact_bands, draw_contacts, err, legend, span, swatch, Plot, PlotError};
use super::{COLOURS, DESIGN, SIZE};
use crate::analysis::Results;
use crate::case::Case;

/// The strength plot of a run.
pub fn strength(case: &Case, r: &Results) -> Result<Plot, PlotError> {
    let u = case.units;
    let l = u.length();
    let n = r.statics.still.n;
    let x: Vec<f64> = case.ship.hull.x[..n].iter().map(|v| u.len(*v)).collect();
    let (still_m, still_q) = (&r.statics.still.moment[..n], &r.statics.still.shear[..n]);
    let e = crate::strength::envelope(&r.seas, still_m, still_q);
    let a = &r.allowables;
    let bands = contact_bands(case, r);
    let (x0, x1) = (
        x.first().copied().unwrap_or(0.0),
        x.last().copied().unwrap_or(1.0),
    );
    let to_m = |v: &[f64]| -> Vec<f64> { v.iter().map(|v| u.moment_of(*v)).collect() };
    let to_q = |v: &[f64]| -> Vec<f64> { v.iter().map(|v| u.force_of(*v)).collect() };
    let neg = |v: Vec<f64>| -> Vec<f64> { v.into_iter().map(|v| -v).collect() };
    let panels = [
        (
            format!("vertical bending moment {} (hogging +)", u.moment()),
            to_m(still_m),
            to_m(&e.moment_hi),
            to_m(&e.moment_lo),
            to_m(&a.moment_hog),
            neg(to_m(&a.moment_sag)),
        ),
        (
            format!("vertical shear force {}", u.force()),
            to_q(still_q),
            to_q(&e.shear_hi),
            to_q(&e.shear_lo),
            to_q(&a.shear),
            neg(to_q(&a.shear)),
        ),
    ];
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root
            .titled(
                &format!(
                    "Strength along the length: still water ± wave ({}) against the allowables",
                    crate::report::statistic_name(case.waves.statistic)
                ),
                ("sans-serif", 18),
            )
            .map_err(err)?;
        for (area, (name, still, hi, lo, allow_hi, allow_lo)) in
            root.split_evenly((2, 1)).iter().zip(&panels)
        {
            let (ylo, yhi) = span(
                still
                    .iter()
                    .chain(hi)
                    .chain(lo)
                    .chain(allow_hi)
                    .chain(allow_lo)
                    .copied(),
            );
            // Room below for the legend.
            let ylo = ylo - 0.35 * (yhi - ylo);
            let mut chart = ChartBuilder::on(area)
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(80)
                .build_cartesian_2d(x0..x1, ylo..yhi)
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_desc(format!(
                    "x {l} from the hull datum (AP at {x0:.1}, FP at {x1:.1})"
                ))
                .y_desc(name.as_str())
                .draw()
                .map_err(err)?;
            draw_contacts(&mut chart, &bands, ylo, yhi)?;
            let line = |v: &[f64]| x.iter().copied().zip(v.iter().copied()).collect::<Vec<_>>();
            chart
                .draw_series(LineSeries::new(line(still), BLACK.stroke_width(2)))
                .map_err(err)?
                .label("still water")
                .legend(swatch(BLACK));
            for (i, v) in [hi, lo].into_iter().enumerate() {
                let s = chart
                    .draw_series(LineSeries::new(line(v), COLOURS[1].stroke_width(2)))
                    .map_err(err)?;
                if i == 0 {
                    s.label("envelope of still water ± wave")
                        .legend(swatch(COLOURS[1]));
                }
            }
            for (i, v) in [allow_hi, allow_lo].into_iter().enumerate() {
                let s = chart
                    .draw_series(DashedLineSeries::new(line(v), 8, 5, DESIGN.stroke_width(2)))
                    .map_err(err)?;
                if i == 0 {
                    s.label(match a.source {
                        crate::strength::AllowableSource::Table => "allowable (the case's table)",
                        crate::strength::AllowableSource::Rule => "allowable (UR S11, distributed)",
                    })
                    .legend(swatch(DESIGN));
                }
            }
            legend(&mut chart, SeriesLabelPosition::LowerLeft)?;
        }
        root.present().map_err(err)?;
    }
    Ok(("strength.svg".into(), svg))
}

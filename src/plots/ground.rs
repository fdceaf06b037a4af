//! The ground contact's plots: `ground_raos.svg`, the dynamic ground force per unit wave
//! amplitude of each contact against frequency (horizontal forces and the vertical one), and
//! `ground_vs_hs.svg`, the vertical force's statistic against Hs with each contact's static
//! reaction, the level at which the contact opens and the linear answer stops holding.

use plotters::prelude::*;

use super::{err, legend, single_chart, span, swatch, Plot, PlotError};
use super::{COLOURS, DESIGN, SIZE};
use crate::analysis::Results;
use crate::case::Case;
use crate::report::statistic_name;

/// The dash pattern of contact `c` (solid for the first): (dash, gap) px.
fn dashes(c: usize) -> (u32, u32) {
    if c == 0 {
        (1000, 0)
    } else {
        (6, 4)
    }
}

/// A series' legend: the heading, and the contact when there are several.
fn label(r: &Results, ih: usize, c: usize, n_contacts: usize) -> String {
    let hd = r.grid.headings.get(ih).copied().unwrap_or(0.0).to_degrees();
    if n_contacts > 1 {
        format!("{hd:.0}°, contact {}", c + 1)
    } else {
        format!("{hd:.0}°")
    }
}

/// Fx, Fy, Fz of every contact against ω, one colour per heading.
pub fn ground_raos(case: &Case, r: &Results) -> Result<Plot, PlotError> {
    let u = case.units;
    let (l, f) = (u.length(), u.force());
    let nh = r.grid.headings.len();
    let nc = r.contacts.len();
    let (w0, w1) = (
        r.grid.omegas.first().copied().unwrap_or(0.0),
        r.grid.omegas.last().copied().unwrap_or(1.0),
    );
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root
            .titled(
                &format!(
                    "Dynamic ground force per unit wave amplitude — {}",
                    case.title
                ),
                ("sans-serif", 18),
            )
            .map_err(err)?;
        for (area, (d, name)) in root.split_evenly((3, 1)).iter().zip([
            (0, "Fx (along)"),
            (1, "Fy (across)"),
            (2, "Fz (vertical)"),
        ]) {
            let val = |io: usize, ih: usize, c: usize| {
                let resp = &r.resp[r.grid.index(io, ih)];
                resp.contact_force
                    .get(c)
                    .map_or(0.0, |v| u.force_of(v[d].norm()) * u.length_m())
            };
            let (_, hi) = span(
                (0..r.grid.omegas.len())
                    .flat_map(|io| (0..nh).flat_map(move |ih| (0..nc).map(move |c| (io, ih, c))))
                    .map(|(io, ih, c)| val(io, ih, c)),
            );
            let mut chart = ChartBuilder::on(area)
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(70)
                .build_cartesian_2d(w0..w1, 0.0..hi.max(1e-9))
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_desc("ω rad/s")
                .y_desc(format!("{name} {f}/{l}"))
                .draw()
                .map_err(err)?;
            for ih in 0..nh {
                let col = COLOURS[ih % COLOURS.len()];
                for c in 0..nc {
                    let pts: Vec<(f64, f64)> = (0..r.grid.omegas.len())
                        .map(|io| (r.grid.omegas[io], val(io, ih, c)))
                        .collect();
                    let (dash, gap) = dashes(c);
                    let s = chart
                        .draw_series(DashedLineSeries::new(pts, dash, gap, col.stroke_width(2)))
                        .map_err(err)?;
                    s.label(label(r, ih, c, nc)).legend(swatch(col));
                }
            }
            legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        }
        root.present().map_err(err)?;
    }
    Ok(("ground_raos.svg".into(), svg))
}

/// The vertical ground force's statistic of each contact against Hs (the first sea's family),
/// one colour per heading, with each contact's static reaction as its lift-off line.
pub fn ground_vs_hs(case: &Case, r: &Results) -> Result<Plot, PlotError> {
    let u = case.units;
    let (l, f) = (u.length(), u.force());
    let hs: Vec<f64> = case.design.hs_table_m.iter().map(|v| u.len(*v)).collect();
    let reactions: Vec<f64> = r
        .contacts
        .iter()
        .map(|c| u.force_of(c.static_reaction_n))
        .collect();
    let (_, hi) = span(
        r.ground_vs_hs
            .iter()
            .flatten()
            .flatten()
            .map(|v| u.force_of(*v))
            .chain(reactions.iter().copied())
            .chain([0.0]),
    );
    let (h0, h1) = (0.0, hs.last().copied().unwrap_or(1.0) * 1.02);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = single_chart(
            &root,
            format!(
                "Dynamic ground force against Hs ({}, {}): the contact opens above its reaction",
                case.seas.first().map_or("", |s| s.name.as_str()),
                statistic_name(case.waves.statistic)
            ),
            h0..h1,
            0.0..hi.max(1e-9),
            format!("significant wave height Hs {l}"),
            format!("dynamic vertical ground force {f}"),
        )?;
        for (ih, per_contact) in r.ground_vs_hs.iter().enumerate() {
            let col = COLOURS[ih % COLOURS.len()];
            for (c, by_hs) in per_contact.iter().enumerate() {
                let pts: Vec<(f64, f64)> = hs
                    .iter()
                    .copied()
                    .zip(by_hs.iter().map(|v| u.force_of(*v)))
                    .collect();
                let (dash, gap) = dashes(c);
                let s = chart
                    .draw_series(DashedLineSeries::new(
                        pts.clone(),
                        dash,
                        gap,
                        col.stroke_width(2),
                    ))
                    .map_err(err)?;
                s.label(label(r, ih, c, per_contact.len()))
                    .legend(swatch(col));
                chart
                    .draw_series(pts.iter().map(|p| Circle::new(*p, 3, col.filled())))
                    .map_err(err)?;
            }
        }
        for (c, &r0) in reactions.iter().enumerate() {
            chart
                .draw_series(DashedLineSeries::new(
                    [(h0, r0), (h1, r0)],
                    8,
                    5,
                    DESIGN.stroke_width(2),
                ))
                .map_err(err)?
                .label(format!(
                    "lift-off: static reaction of contact {} {r0:.0} {f}",
                    c + 1
                ))
                .legend(swatch(DESIGN));
        }
        legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        root.present().map_err(err)?;
    }
    Ok(("ground_vs_hs.svg".into(), svg))
}

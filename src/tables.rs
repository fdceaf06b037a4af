//! The CSV tables of a run, in the case's units, one header row naming each
//! column with its unit: motion RAOs, sectional-load RAOs, ground-reaction RAOs, still-water
//! loads, BM against Hs, R against the tide. Phases in degrees, e^{+iωt}, relative to the
//! wave crest at R.

use crate::analysis::Results;
use crate::case::Case;
use ssmlp_core::linalg::C64;

/// One CSV file: its name and its bytes.
pub type Table = (String, Vec<u8>);

fn writer() -> csv::Writer<Vec<u8>> {
    csv::Writer::from_writer(Vec::new())
}

fn finish(name: &str, w: csv::Writer<Vec<u8>>) -> Result<Table, csv::Error> {
    let bytes = w
        .into_inner()
        .map_err(|e| csv::Error::from(e.into_error()))?;
    Ok((name.to_string(), bytes))
}

fn f(v: f64) -> String {
    format!("{v:.6e}")
}

/// One cell of a large table.
#[derive(Clone, Copy)]
enum Cell<'a> {
    /// A figure, `{:.6e}`.
    Sci(f64),
    /// A figure with this many decimals.
    Fixed(f64, usize),
    /// The phase of a complex amplitude, degrees to 0.001.
    Phase(C64),
    /// A count.
    Count(usize),
    /// Words.
    Text(&'a str),
}

/// A large table being written: each cell is formatted into one reused buffer and handed
/// to the CSV writer, so a million figures cost a million formattings and no allocation.
struct Rows {
    w: csv::Writer<Vec<u8>>,
    cell: String,
}

impl Rows {
    fn new(head: &[String]) -> Result<Rows, csv::Error> {
        let mut w = writer();
        w.write_record(head)?;
        Ok(Rows {
            w,
            cell: String::with_capacity(32),
        })
    }

    fn cell(&mut self, c: Cell) -> Result<(), csv::Error> {
        use std::fmt::Write;
        self.cell.clear();
        // Writing to a String cannot fail.
        let _ = match c {
            Cell::Sci(v) => write!(self.cell, "{v:.6e}"),
            Cell::Fixed(v, d) => write!(self.cell, "{v:.d$}"),
            Cell::Phase(z) => write!(self.cell, "{:.3}", z.arg().to_degrees()),
            Cell::Count(n) => write!(self.cell, "{n}"),
            Cell::Text(t) => write!(self.cell, "{t}"),
        };
        self.w.write_field(&self.cell)
    }

    fn cells(&mut self, cs: &[Cell]) -> Result<(), csv::Error> {
        cs.iter().try_for_each(|&c| self.cell(c))
    }

    fn end_row(&mut self) -> Result<(), csv::Error> {
        self.w.write_record(None::<&[u8]>)
    }

    fn finish(self, name: &str) -> Result<Table, csv::Error> {
        finish(name, self.w)
    }
}

/// Every table of a run.
pub fn tables(case: &Case, r: &Results) -> Result<Vec<Table>, csv::Error> {
    Ok(vec![
        motion_raos(case, r)?,
        load_raos(case, r)?,
        ground_raos(case, r)?,
        still_water(case, r)?,
        bm_vs_hs(case, r)?,
        tide(case, r)?,
        crate::strength::table(case, r)?,
    ])
}

/// Motion RAOs at the centre of gravity and at R.
pub fn motion_raos(case: &Case, r: &Results) -> Result<Table, csv::Error> {
    let u = case.units;
    let l = u.length();
    let mut head = vec![
        "omega rad/s".to_string(),
        "heading deg".into(),
        "point".into(),
    ];
    for (k, n) in ["surge", "sway", "heave", "roll", "pitch", "yaw"]
        .iter()
        .enumerate()
    {
        let unit = if k < 3 {
            format!("{l}/{l}")
        } else {
            format!("rad/{l}")
        };
        head.push(format!("{n} amplitude {unit}"));
        head.push(format!("{n} phase deg"));
    }
    let mut w = Rows::new(&head)?;
    for (io, &om) in r.grid.omegas.iter().enumerate() {
        for (ih, hd) in r.grid.headings.iter().enumerate() {
            let i = r.grid.index(io, ih);
            for (point, x) in [("G", &r.at_cog[i]), ("R", &r.resp[i].motion)] {
                w.cells(&[
                    Cell::Fixed(om, 4),
                    Cell::Fixed(hd.to_degrees(), 1),
                    Cell::Text(point),
                ])?;
                for (k, z) in x.iter().enumerate() {
                    let a = if k < 3 {
                        z.norm()
                    } else {
                        u.per_length(z.norm())
                    };
                    w.cells(&[Cell::Sci(a), Cell::Phase(*z)])?;
                }
                w.end_row()?;
            }
        }
    }
    w.finish("motion_raos.csv")
}

/// Sectional-load RAOs at every station.
pub fn load_raos(case: &Case, r: &Results) -> Result<Table, csv::Error> {
    let u = case.units;
    let (l, fu, mo) = (u.length(), u.force(), u.moment());
    let mut head = vec![
        "omega rad/s".to_string(),
        "heading deg".into(),
        format!("x {l}"),
    ];
    for (n, unit) in [
        ("vertical shear", fu),
        ("vertical moment", mo),
        ("horizontal shear", fu),
        ("horizontal moment", mo),
        ("torsion", mo),
    ] {
        head.push(format!("{n} amplitude {unit}/{l}"));
        head.push(format!("{n} phase deg"));
    }
    let mut w = Rows::new(&head)?;
    let n = case.ship.hull.stations().len();
    let force = |z: C64| u.force_of(z.norm()) * u.length_m();
    let moment = |z: C64| u.moment_of(z.norm()) * u.length_m();
    for (io, &om) in r.grid.omegas.iter().enumerate() {
        for (ih, hd) in r.grid.headings.iter().enumerate() {
            let s = &r.loads[r.grid.index(io, ih)];
            for k in 0..n {
                w.cells(&[
                    Cell::Fixed(om, 4),
                    Cell::Fixed(hd.to_degrees(), 1),
                    Cell::Fixed(u.len(case.ship.hull.x[k]), 4),
                ])?;
                for (z, is_force) in [
                    (s.vertical_shear[k], true),
                    (s.vertical_moment[k], false),
                    (s.horizontal_shear[k], true),
                    (s.horizontal_moment[k], false),
                    (s.torsion[k], false),
                ] {
                    let a = if is_force { force(z) } else { moment(z) };
                    w.cells(&[Cell::Sci(a), Cell::Phase(z)])?;
                }
                w.end_row()?;
            }
        }
    }
    w.finish("load_raos.csv")
}

/// Ground-reaction RAOs: the dynamic force and moment of each contact on the ship, about the
/// centre of its base.
pub fn ground_raos(case: &Case, r: &Results) -> Result<Table, csv::Error> {
    let u = case.units;
    let (l, fu, mo) = (u.length(), u.force(), u.moment());
    let mut head = vec![
        "omega rad/s".to_string(),
        "heading deg".into(),
        "contact".into(),
    ];
    for (k, n) in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"].iter().enumerate() {
        let unit = if k < 3 { fu } else { mo };
        head.push(format!("{n} amplitude {unit}/{l}"));
        head.push(format!("{n} phase deg"));
    }
    let mut w = Rows::new(&head)?;
    for (io, &om) in r.grid.omegas.iter().enumerate() {
        for (ih, hd) in r.grid.headings.iter().enumerate() {
            let resp = &r.resp[r.grid.index(io, ih)];
            for c in 0..resp.n_contacts as usize {
                w.cells(&[
                    Cell::Fixed(om, 4),
                    Cell::Fixed(hd.to_degrees(), 1),
                    Cell::Count(c + 1),
                ])?;
                for (k, z) in resp.contact_force.get(c).into_iter().flatten().enumerate() {
                    let a = if k < 3 {
                        u.force_of(z.norm())
                    } else {
                        u.moment_of(z.norm())
                    } * u.length_m();
                    w.cells(&[Cell::Sci(a), Cell::Phase(*z)])?;
                }
                w.end_row()?;
            }
        }
    }
    w.finish("ground_raos.csv")
}

/// Still-water shear and moment, the reaction's line load, and the significant and design
/// envelope of the first sea.
pub fn still_water(case: &Case, r: &Results) -> Result<Table, csv::Error> {
    let u = case.units;
    let (l, fu, mo) = (u.length(), u.force(), u.moment());
    let mut w = writer();
    w.write_record([
        format!("x {l}"),
        format!("shear {fu}"),
        format!("moment {mo}"),
        format!("ground load {fu}/{l}"),
    ])?;
    for i in 0..r.statics.still.n {
        let x = case.ship.hull.x[i];
        w.write_record([
            format!("{:.4}", u.len(x)),
            f(u.force_of(r.statics.still.shear[i])),
            f(u.moment_of(r.statics.still.moment[i])),
            f(u.force_of(r.statics.eq.distribution.q_at(x) * u.length_m())),
        ])?;
    }
    finish("still_water.csv", w)
}

/// Largest total bending moment against Hs for every heading, with the design values.
pub fn bm_vs_hs(case: &Case, r: &Results) -> Result<Table, csv::Error> {
    let u = case.units;
    let (l, mo) = (u.length(), u.moment());
    let mut w = writer();
    w.write_record([
        format!("Hs {l}"),
        "heading deg".into(),
        format!("largest total {mo}"),
        format!("at x {l}"),
        format!("design sagging {mo}"),
        format!("design hogging {mo}"),
    ])?;
    for (ih, row) in r.bm_vs_hs.iter().enumerate() {
        for (j, (t, k)) in row.iter().enumerate() {
            w.write_record([
                format!("{:.4}", u.len(case.design.hs_table_m[j])),
                format!("{:.1}", r.grid.headings[ih].to_degrees()),
                f(u.moment_of(*t)),
                format!("{:.4}", u.len(case.ship.hull.x[*k])),
                f(u.moment_of(r.design.0)),
                f(u.moment_of(r.design.1)),
            ])?;
        }
    }
    finish("bm_vs_hs.csv", w)
}

/// R, its centre and the largest still-water moment over the tide table.
pub fn tide(case: &Case, r: &Results) -> Result<Table, csv::Error> {
    tide_table(case, &r.statics.tide)
}

/// The tide table as CSV.
pub fn tide_table(case: &Case, rows: &[crate::analysis::TideRow]) -> Result<Table, csv::Error> {
    let u = case.units;
    let (l, fu, mo) = (u.length(), u.force(), u.moment());
    let mut w = writer();
    w.write_record([
        format!("tide {l}"),
        format!("R {fu}"),
        format!("x_R {l}"),
        format!("draft aft {l}"),
        format!("draft fwd {l}"),
        format!("largest still-water moment {mo}"),
        format!("freeing force {fu}"),
        format!("virtual KG {l}"),
        format!("virtual GM {l}"),
        "state".into(),
    ])?;
    for t in rows {
        let stability = |get: fn(&ssmlp_core::statics::salvage::StabilityAground) -> f64| {
            t.stability
                .as_ref()
                .map_or(String::new(), |s| format!("{:.4}", u.len(get(s))))
        };
        match &t.eq {
            Some(q) => w.write_record([
                format!("{:.4}", u.len(t.level_m)),
                f(u.force_of(q.reaction)),
                format!("{:.4}", u.len(q.reaction_x)),
                format!("{:.4}", u.len(q.hydro.draft_aft)),
                format!("{:.4}", u.len(q.hydro.draft_fwd)),
                f(u.moment_of(t.max_moment)),
                t.freeing
                    .as_ref()
                    .map_or(String::new(), |ff| f(u.force_of(ff.total))),
                stability(|s| s.kg_virtual),
                stability(|s| s.gm_virtual),
                "aground".into(),
            ])?,
            None => w.write_record([
                format!("{:.4}", u.len(t.level_m)),
                f(0.0),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
                f(0.0),
                String::new(),
                String::new(),
                if t.max_moment.is_nan() {
                    "centre off the contact"
                } else {
                    "afloat"
                }
                .into(),
            ])?,
        }
    }
    finish("r_vs_tide.csv", w)
}

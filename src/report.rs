//! The plain-text report of one case: inputs echoed with their units,
//! equilibrium, ground reaction and its distribution, still-water shear and bending, rule
//! values, salvage figures, the RAO summary, significant and maximum values per sea state,
//! bending moment against Hs with the design crossing, and every validity flag and warning.
//! All values in the case's units.

use std::fmt::Write;

use crate::analysis::Results;
use crate::case::{Case, Reference, SeaKind};
use ssmlp_core::spectra::{Spectrum, Statistic};
use ssmlp_core::statics::{Observation, Scenario};

const MODES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// The statistic's name in reports.
pub fn statistic_name(s: Statistic) -> &'static str {
    match s {
        Statistic::Significant => "significant amplitude",
        Statistic::MostProbableMaximum => "most probable maximum",
        Statistic::ExpectedMaximum => "expected maximum",
    }
}

/// A sea's parameters in words.
pub fn sea_text(case: &Case, i: usize) -> String {
    let u = case.units;
    let sea = &case.seas[i];
    let l = u.length();
    let g = case.ship.env.gravity_m_s2;
    match &sea.kind {
        SeaKind::Table(w, _) => format!(
            "tabulated, {} points {:.2}–{:.2} rad/s, Hs {:.3} {l}",
            w.len(),
            w.first().copied().unwrap_or(0.0),
            w.last().copied().unwrap_or(0.0),
            u.len(sea.hs_m(g))
        ),
        SeaKind::Parametric(s) => match *s {
            Spectrum::OneParameter { hs_m } => {
                format!("ITTC one-parameter, Hs {:.3} {l}", u.len(hs_m))
            }
            Spectrum::Bretschneider { hs_m, tp_s } => {
                format!("Bretschneider, Hs {:.3} {l}, Tp {tp_s:.2} s", u.len(hs_m))
            }
            Spectrum::BretschneiderTz { hs_m, tz_s } => {
                format!("Bretschneider, Hs {:.3} {l}, Tz {tz_s:.2} s", u.len(hs_m))
            }
            Spectrum::Ittc { hs_m, t1_s } => {
                format!(
                    "ITTC two-parameter, Hs {:.3} {l}, T1 {t1_s:.2} s",
                    u.len(hs_m)
                )
            }
            Spectrum::PiersonMoskowitz { wind_speed_m_s } => format!(
                "Pierson–Moskowitz, U19.5 {wind_speed_m_s:.2} m/s (Hs {:.3} {l})",
                u.len(sea.hs_m(g))
            ),
            Spectrum::Jonswap { hs_m, tp_s, gamma } => format!(
                "JONSWAP, Hs {:.3} {l}, Tp {tp_s:.2} s, γ {gamma:.2}",
                u.len(hs_m)
            ),
            Spectrum::Tabulated { .. } => "tabulated".into(),
        },
    }
}

/// The report as text.
pub fn report(case: &Case, r: &Results) -> String {
    report_with(case, r, &crate::summary::Summary::of(case, r))
}

/// The report as text, leading with `summary` (the figures `results.json` carries).
pub fn report_with(case: &Case, r: &Results, summary: &crate::summary::Summary) -> String {
    let mut o = String::new();
    // Writing to a String cannot fail.
    let _ = write_report(&mut o, case, r, summary);
    o
}

fn write_report(
    o: &mut String,
    case: &Case,
    r: &Results,
    summary: &crate::summary::Summary,
) -> std::fmt::Result {
    write_head(o, case, summary)?;
    write_inputs(o, case, r)?;
    write_equilibrium(o, case, r)?;
    write_ground_reaction(o, case, r)?;
    write_still_water(o, case, r)?;
    write_rule_values(o, case, r)?;
    write_salvage(o, case, r)?;
    write_raos(o, case, r)?;
    write_sea_states(o, case, r)?;
    write_bm_vs_hs(o, case, r)?;
    write_strength(o, case, r)?;
    write_validity(o, case, r)?;
    Ok(())
}

/// The rule under each section's title.
const RULE_LINE: &str =
    "------------------------------------------------------------------------------";

/// The header: program, case, date, the files read, units and axes; then the summary of
/// the salvor's questions (the same figures as `results.json`).
fn write_head(o: &mut String, case: &Case, summary: &crate::summary::Summary) -> std::fmt::Result {
    let u = case.units;
    let l = u.length();
    let m = u.mass();
    let f = u.force();
    let mo = u.moment();
    writeln!(o, "ssmlp {} report", env!("CARGO_PKG_VERSION"))?;
    writeln!(o, "case:  {}", case.title)?;
    writeln!(o, "file:  {}", case.file.display())?;
    writeln!(o, "date:  {}", summary.date)?;
    for src in &summary.sources {
        writeln!(
            o,
            "read:  {} ({} bytes, SHA-256 {})",
            src.file, src.bytes, src.sha256
        )?;
    }
    writeln!(
        o,
        "units: {} (lengths {l}, masses {m}, forces {f}, moments {mo}); SI inside",
        u.name()
    )?;
    writeln!(o, "axes:  x forward from the hull datum, y to port, z up from the baseline; headings 0° following, 90° travelling to port, 180° head")?;
    // The decisions first: the same figures as results.json.
    write!(o, "\n{}", summary.text())?;
    Ok(())
}

/// Section 1: the inputs echoed in the case's units.
fn write_inputs(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    let u = case.units;
    let l = u.length();
    let m = u.mass();
    let f = u.force();
    let s = &case.ship;
    let g = s.env.gravity_m_s2;
    let h = &case.ship.hull;
    writeln!(o, "\n1. INPUTS\n{RULE_LINE}")?;
    writeln!(o, "hull            {}", case.hull_description)?;
    writeln!(
        o,
        "water           density {:.6} {} ({:.1} kg/m³), gravity {:.4} {}, {}",
        s.env.water_density_kg_m3 / u.density_kg_m3(),
        u.density(),
        s.env.water_density_kg_m3,
        g / u.acceleration_m_s2(),
        u.acceleration(),
        if s.env.is_deep() {
            "deep".to_string()
        } else {
            format!("depth {:.3} {l}", u.len(s.env.water_depth_m))
        }
    )?;
    let mass = s.loading.total_mass(h);
    writeln!(
        o,
        "loading         weight {:.2} {m} ({:.2} {f}), LCG {:.3} {l}, KG {:.3} {l}",
        u.mass_of(mass),
        u.force_of(mass * g),
        u.len(s.loading.lcg(h)),
        u.len(s.loading.kg)
    )?;
    writeln!(
        o,
        "                radii of gyration: roll {:.3}, pitch {:.3}, yaw {:.3} {l}",
        u.len(s.loading.gyradius[0]),
        u.len(s.loading.gyradius[1]),
        u.len(s.loading.gyradius[2])
    )?;
    for it in &case.items {
        writeln!(
            o,
            "                item \"{}\": {:.2} {m} from {:.3} to {:.3} {l}",
            it.name,
            u.mass_of(it.mass_kg),
            u.len(it.x_start_m),
            u.len(it.x_end_m)
        )?;
    }
    match &case.grounding {
        None => writeln!(o, "grounding       none: free floating")?,
        Some(gr) => {
            let sc = match gr.scenario {
                Scenario::Pinnacle { x, length } => format!(
                    "one pinnacle at x {:.3} {l}, contact length {:.3} {l}",
                    u.len(x),
                    u.len(length)
                ),
                Scenario::TwoPinnacles { x1, x2 } => format!(
                    "two pinnacles at x {:.3} and {:.3} {l}",
                    u.len(x1),
                    u.len(x2)
                ),
                Scenario::Shelf { x_start, x_end } => format!(
                    "shelf from x {:.3} to {:.3} {l}",
                    u.len(x_start),
                    u.len(x_end)
                ),
                Scenario::PenetrableShelf {
                    x_start,
                    x_end,
                    embedment,
                } => format!(
                    "penetrable shelf from x {:.3} to {:.3} {l}, hull embedded {:.3} {l}",
                    u.len(x_start),
                    u.len(x_end),
                    u.len(embedment)
                ),
            };
            writeln!(o, "grounding       {sc}")?;
            let b = if gr.contact_breadth > 0.0 {
                format!("{:.3} {l}", u.len(gr.contact_breadth))
            } else {
                "from the hull".into()
            };
            writeln!(o, "                contact breadth {b}")?;
            writeln!(o, "                observed: {}", case.observation_text)?;
            if let Observation::Depths { first, second } = gr.observation {
                writeln!(
                    o,
                    "                (water depths used: {:.3} {l}, {:.3} {l})",
                    u.len(first),
                    u.len(second)
                )?;
            }
        }
    }
    let soil = &case.soil.soil;
    writeln!(
        o,
        "soil            {}: G {:.4e} {}, ν {:.3}, ρ {:.5} {}, Vs {:.1} {l}/s, hysteretic damping {:.3}; embedment {:.3} {l}",
        case.soil.name,
        soil.shear_modulus_pa / u.stress_pa(),
        u.stress(),
        soil.poisson_ratio,
        soil.density_kg_m3 / u.density_kg_m3(),
        u.density(),
        u.len(soil.shear_wave_velocity_m_s()),
        soil.hysteretic_damping,
        u.len(case.soil.embedment_m)
    )?;
    let gr = &case.waves.grid;
    writeln!(
        o,
        "waves           {} frequencies {:.3}–{:.3} rad/s; headings {} deg",
        gr.omegas.len(),
        gr.omegas.first().copied().unwrap_or(0.0),
        gr.omegas.last().copied().unwrap_or(0.0),
        gr.headings
            .iter()
            .map(|h| format!("{:.0}", h.to_degrees()))
            .collect::<Vec<_>>()
            .join(", ")
    )?;
    writeln!(
        o,
        "                reference point R: {} (x {:.3} {l}, {:.3} {l} above the baseline); moment axis {:.3} {l} above the baseline",
        match case.waves.reference {
            Reference::Reaction => "on the waterline above the centre of ground reaction",
            Reference::CentreOfGravity => "at the centre of gravity",
        },
        u.len(r.reference.0),
        u.len(r.reference.1),
        u.len(r.axis_m)
    )?;
    writeln!(
        o,
        "                viscous roll damping {:.3} of critical; storm {:.2} h; statistic: {}",
        case.waves.roll_damping_fraction,
        case.waves.duration_s / 3600.0,
        statistic_name(case.waves.statistic)
    )?;
    write_extra_terms(o, case)?;
    for i in 0..case.seas.len() {
        writeln!(
            o,
            "sea {i}           \"{}\": {}",
            case.seas[i].name,
            sea_text(case, i)
        )?;
    }
    Ok(())
}

/// Section 2: the equilibrium: drafts, displacement, hydrostatics, the solution.
fn write_equilibrium(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    let u = case.units;
    let l = u.length();
    let m = u.mass();
    let f = u.force();
    writeln!(o, "\n2. EQUILIBRIUM\n{RULE_LINE}")?;
    let e = &r.statics.eq;
    writeln!(o, "basis           {}", basis_text(case, &r.statics))?;
    writeln!(
        o,
        "drafts          aft {:.3} {l}, fwd {:.3} {l} (trim {:.3} {l} by the {})",
        u.len(e.hydro.draft_aft),
        u.len(e.hydro.draft_fwd),
        u.len((e.hydro.draft_aft - e.hydro.draft_fwd).abs()),
        if e.hydro.draft_aft >= e.hydro.draft_fwd {
            "stern"
        } else {
            "head"
        }
    )?;
    writeln!(
        o,
        "displacement    {:.2} {m} at LCB {:.3} {l}; weight {:.2} {f} at LCG {:.3} {l}",
        u.mass_of(e.hydro.displacement),
        u.len(e.hydro.lcb),
        u.force_of(e.weight),
        u.len(e.lcg)
    )?;
    writeln!(
        o,
        "hydrostatics    waterplane {:.1} {l}², LCF {:.3} {l}, KM_T {:.3} {l}, KM_L {:.2} {l}, {}",
        e.hydro.waterplane_area / (u.length_m() * u.length_m()),
        u.len(e.hydro.lcf),
        u.len(e.hydro.km_t),
        u.len(e.hydro.km_l),
        u.immersion_text(&e.hydro)
    )?;
    if r.grounded {
        writeln!(
            o,
            "solution        {} Newton iterations, moment residual {:.1e} of W·L",
            e.iterations, e.residual
        )?;
    }
    Ok(())
}

/// Section 3: the ground reaction, its distribution and each contact's soil.
fn write_ground_reaction(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    let u = case.units;
    let l = u.length();
    let f = u.force();
    let mo = u.moment();
    let e = &r.statics.eq;
    writeln!(o, "\n3. GROUND REACTION\n{RULE_LINE}")?;
    if !r.grounded {
        writeln!(o, "none: the ship floats free")?;
    } else {
        writeln!(
            o,
            "ground reaction R = {:.2} {f} ({:.1} % of the weight), centre x_R = {:.3} {l}",
            u.force_of(e.reaction),
            100.0 * e.reaction / e.weight,
            u.len(e.reaction_x)
        )?;
        let d = &e.distribution;
        for (x, p) in d.points {
            if p != 0.0 {
                writeln!(
                    o,
                    "distribution    point load {:.2} {f} at x {:.3} {l}",
                    u.force_of(p),
                    u.len(x)
                )?;
            }
        }
        let (x0, x1, q0, q1) = d.line;
        if x1 > x0 {
            writeln!(
                o,
                "distribution    line load from x {:.3} {l} ({:.3} {f}/{l}) to x {:.3} {l} ({:.3} {f}/{l})",
                u.len(x0),
                u.force_of(q0 * u.length_m()),
                u.len(x1),
                u.force_of(q1 * u.length_m())
            )?;
        }
        for (i, c) in r.contacts.iter().enumerate() {
            let k = &r.soil_static[i];
            writeln!(
                o,
                "contact {}       patch {:.3} × {:.3} {l} at x {:.3} {l}, base {:.3} {l} above the baseline, embedment {:.3} {l}; carries {:.2} {f}",
                i + 1,
                u.len(c.patch.length_m),
                u.len(c.patch.breadth_m),
                u.len(c.patch.position.x),
                u.len(c.patch.position.z),
                u.len(c.patch.embedment_m),
                u.force_of(c.static_reaction_n)
            )?;
            writeln!(
                o,
                "                static soil stiffness at its base: Kx {:.4e}, Ky {:.4e}, Kz {:.4e} {f}/{l}; Krx {:.4e}, Kry {:.4e}, Krz {:.4e} {mo}/rad",
                u.force_of(k[0] * u.length_m()),
                u.force_of(k[1] * u.length_m()),
                u.force_of(k[2] * u.length_m()),
                u.moment_of(k[3]),
                u.moment_of(k[4]),
                u.moment_of(k[5])
            )?;
        }
    }
    Ok(())
}

/// Section 4: still-water shear and bending at every station.
fn write_still_water(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    let u = case.units;
    let l = u.length();
    let f = u.force();
    let mo = u.moment();
    let h = &case.ship.hull;
    writeln!(
        o,
        "\n4. STILL-WATER SHEAR AND BENDING (hogging positive)\n{RULE_LINE}"
    )?;
    writeln!(
        o,
        "{:>10} {:>14} {:>16}",
        format!("x {l}"),
        format!("shear {f}"),
        format!("moment {mo}")
    )?;
    let sw = &r.statics.still;
    for i in 0..sw.n {
        writeln!(
            o,
            "{:>10.3} {:>14.2} {:>16.1}",
            u.len(h.x[i]),
            u.force_of(sw.shear[i]),
            u.moment_of(sw.moment[i])
        )?;
    }
    writeln!(
        o,
        "largest moment {:.1} {mo} at x {:.3} {l}; closure at the bow: shear {:.1e} of W, moment {:.1e} of W·L",
        u.moment_of(sw.max_moment()),
        u.len(h.x[sw.max_index]),
        sw.closure_shear,
        sw.closure_moment
    )?;
    Ok(())
}

/// Section 5: the rule values amidships and Paik–Pedersen's grounding moment.
fn write_rule_values(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    let u = case.units;
    let l = u.length();
    let f = u.force();
    let mo = u.moment();
    writeln!(
        o,
        "\n5. RULE VALUES (IACS UR S11 / ABS, amidships)\n{RULE_LINE}"
    )?;
    let ru = &r.statics.rule;
    writeln!(o, "C1 {:.3}, Cb {:.3}", ru.c1, ru.cb)?;
    writeln!(
        o,
        "wave moment        hogging {:>12.1}  sagging {:>12.1} {mo}",
        u.moment_of(ru.wave_hog),
        u.moment_of(ru.wave_sag)
    )?;
    writeln!(
        o,
        "still-water design hogging {:>12.1}  sagging {:>12.1} {mo}",
        u.moment_of(ru.still_water_hog),
        u.moment_of(ru.still_water_sag)
    )?;
    writeln!(
        o,
        "design values used hogging {:>12.1}  sagging {:>12.1} {mo} ({}), compared with still water ± wave",
        u.moment_of(r.design.1),
        u.moment_of(r.design.0),
        if case.design.includes_still_water {
            "wave + still-water design"
        } else {
            "wave moment alone"
        }
    )?;
    if let Some((k, rr, mm)) = r.statics.paik_pedersen {
        writeln!(
            o,
            "Paik–Pedersen static formula: stiffness {:.4e} {f}/{l}, reaction {:.2} {f}, largest moment {:.1} {mo}",
            u.force_of(k * u.length_m()),
            u.force_of(rr),
            u.moment_of(mm)
        )?;
    }
    Ok(())
}

/// Section 6: salvage.
fn write_salvage(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    writeln!(o, "\n6. SALVAGE\n{RULE_LINE}")?;
    if r.grounded {
        o.push_str(&salvage_text(case, &r.statics));
    } else {
        writeln!(o, "afloat          no ground reaction, nothing to free")?;
    }
    Ok(())
}

/// Section 7: the sections' method and depths, and the motion RAOs' peaks per heading.
fn write_raos(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    let u = case.units;
    let l = u.length();
    writeln!(o, "\n7. MOTION RAOs AT THE CENTRE OF GRAVITY (peaks over the grid; per unit wave amplitude)\n{RULE_LINE}")?;
    write_sections(o, case, r)?;
    writeln!(
        o,
        "{:>8}  {}",
        "heading",
        MODES
            .iter()
            .enumerate()
            .map(|(k, n)| format!(
                "{:>21}",
                format!(
                    "{n} {}",
                    if k < 3 {
                        format!("{l}/{l}")
                    } else {
                        format!("deg/{l}")
                    }
                )
            ))
            .collect::<String>()
    )?;
    for (ih, p) in r.peaks.iter().enumerate() {
        let cells: String = p
            .iter()
            .enumerate()
            .map(|(k, q)| {
                let v = if k < 3 {
                    q.value
                } else {
                    u.per_length(q.value).to_degrees()
                };
                format!("{:>21}", format!("{v:.4} @{:.2}", q.omega))
            })
            .collect();
        writeln!(o, "{:>7.0}°  {cells}", r.grid.headings[ih].to_degrees())?;
    }
    writeln!(o, "(@ frequency of the peak, rad/s)")?;
    Ok(())
}

/// Section 8: significant and maximum values per sea and heading.
fn write_sea_states(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    let u = case.units;
    let l = u.length();
    let f = u.force();
    let mo = u.moment();
    let h = &case.ship.hull;
    let sw = &r.statics.still;
    writeln!(
        o,
        "\n8. SEA STATES: significant and maximum values ({}, {:.2} h)\n{RULE_LINE}",
        statistic_name(case.waves.statistic),
        case.waves.duration_s / 3600.0
    )?;
    for sr in &r.seas {
        let hd = r.grid.headings[sr.heading].to_degrees();
        writeln!(o, "sea \"{}\", heading {hd:.0}°:", case.seas[sr.sea].name)?;
        for (k, name) in ["heave", "roll", "pitch"].iter().enumerate() {
            let st = &sr.motions[k];
            let (a, b, unit) = if k == 0 {
                (
                    u.len(st.significant_amplitude),
                    u.len(st.most_probable_maximum),
                    l.to_string(),
                )
            } else {
                (
                    st.significant_amplitude.to_degrees(),
                    st.most_probable_maximum.to_degrees(),
                    "deg".to_string(),
                )
            };
            writeln!(
                o,
                "  {name:<6} at G      significant amplitude {a:>10.4} {unit}, most probable maximum {b:>10.4} {unit}, Tz {:.2} s",
                st.zero_crossing_period_s
            )?;
        }
        for (c, st) in sr.ground.iter().enumerate() {
            let r0 = r.contacts[c].static_reaction_n;
            writeln!(
                o,
                "  ground force, contact {}: significant {:.2} {f}, most probable maximum {:.2} {f}; with the static {:.2} {f}: {:.2} … {:.2} {f}{}",
                c + 1,
                u.force_of(st.significant_amplitude),
                u.force_of(st.most_probable_maximum),
                u.force_of(r0),
                u.force_of(r0 - st.most_probable_maximum),
                u.force_of(r0 + st.most_probable_maximum),
                if st.most_probable_maximum > r0 { " (lifts off: the linear model no longer holds)" } else { "" }
            )?;
        }
        let mm = &sr.moment;
        let k = mm.max_station;
        writeln!(
            o,
            "  bending moment: largest total {:.1} {mo} at x {:.3} {l} (still water {:.1}, wave {} {:.1}, significant {:.1}); design {:.1}: {:.0} %",
            u.moment_of(mm.max_total),
            u.len(h.x[k]),
            u.moment_of(sw.moment[k]),
            statistic_name(case.waves.statistic),
            u.moment_of(mm.wave[k]),
            u.moment_of(sr.moment_significant[k]),
            u.moment_of(if mm.max_total < 0.0 { r.design.0 } else { r.design.1 }),
            100.0 * mm.max_total / if mm.max_total < 0.0 { r.design.0 } else { r.design.1 }
        )?;
    }
    if case.seas.is_empty() {
        writeln!(o, "no [[sea]] given")?;
    }
    Ok(())
}

/// Section 9: the largest total bending moment against Hs, and where the design is reached.
fn write_bm_vs_hs(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    let u = case.units;
    let l = u.length();
    let mo = u.moment();
    let h = &case.ship.hull;
    writeln!(
        o,
        "\n9. BENDING MOMENT AGAINST Hs ({} family, {})\n{RULE_LINE}",
        case.seas.first().map_or("no sea", |s| s.name.as_str()),
        statistic_name(case.waves.statistic)
    )?;
    writeln!(
        o,
        "(the paper's comparison: the largest total anywhere against the midship design values; section 10 checks every station against its own allowable)"
    )?;
    if !r.bm_vs_hs.is_empty() {
        let head: String = r
            .grid
            .headings
            .iter()
            .map(|hh| {
                format!(
                    "{:>26}",
                    format!("{:.0}°: total {mo} at x {l}", hh.to_degrees())
                )
            })
            .collect();
        writeln!(o, "{:>8}{head}", format!("Hs {l}"))?;
        for (j, hs) in case.design.hs_table_m.iter().enumerate() {
            let cells: String = r
                .bm_vs_hs
                .iter()
                .map(|row| {
                    let (t, k) = row[j];
                    format!(
                        "{:>26}",
                        format!("{:.1} at {:.2}", u.moment_of(t), u.len(h.x[k]))
                    )
                })
                .collect();
            writeln!(o, "{:>8.2}{cells}", u.len(*hs))?;
        }
        for (ih, c) in r.crossing.iter().enumerate() {
            let hd = r.grid.headings[ih].to_degrees();
            match c {
                Some((k, hs)) => writeln!(
                    o,
                    "design reached at heading {hd:.0}°: Hs = {:.3} {l} (x {:.3} {l})",
                    u.len(*hs),
                    u.len(h.x[*k])
                )?,
                None => writeln!(
                    o,
                    "design reached at heading {hd:.0}°: not below Hs {:.2} {l}",
                    u.len(case.design.hs_max_m)
                )?,
            }
        }
    }
    Ok(())
}

/// Section 11: validity flags and warnings.
fn write_validity(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    writeln!(o, "\n11. VALIDITY FLAGS AND WARNINGS\n{RULE_LINE}")?;
    writeln!(
        o,
        "sectional loads: worst closure residual at the bow {:.2e} (relative)",
        r.worst_closure
    )?;
    writeln!(
        o,
        "motions: smallest reciprocal condition number {:.2e}",
        r.min_rcond
    )?;
    let soil: Vec<String> = r
        .soil_flags
        .iter()
        .enumerate()
        .map(|(i, &f)| {
            let words = crate::analysis::soil_flag_words(f);
            format!(
                "contact {}: {}",
                i + 1,
                if words.is_empty() {
                    "within the fitted ranges".to_string()
                } else {
                    words.join("; ")
                }
            )
        })
        .collect();
    writeln!(
        o,
        "soil model: {}",
        if soil.is_empty() {
            "no contact".to_string()
        } else {
            soil.join("; ")
        }
    )?;
    writeln!(
        o,
        "rule: {}",
        if r.statics.rule.flags & ssmlp_core::rules::FLAG_LENGTH_OUT_OF_RANGE != 0 {
            "L outside the 90–500 m of the C1 formula, C1 extrapolated"
        } else {
            "L within the C1 formula's 90–500 m"
        }
    )?;
    let sf = &r.section_flags;
    writeln!(
        o,
        "section flags ({} section-frequencies solved): σ clipped {}, concave bottom {}, tumblehome {}, asymptote {}, no draft {}, poor convergence {}, smallest keel gap {}",
        sf.solved, sf.count[0], sf.count[1], sf.count[2], sf.count[3], sf.count[4], sf.count[5], sf.count[6]
    )?;
    if r.warnings.is_empty() {
        writeln!(o, "warnings: none")?;
    }
    for w in &r.warnings {
        writeln!(o, "warning: {w}")?;
    }
    let method = match case.waves.sections {
        ssmlp_core::dynamics::SectionMethod::CloseFit => "close-fit sections on the hull's offsets",
        ssmlp_core::dynamics::SectionMethod::Lewis => "Lewis forms",
    };
    writeln!(o, "linear theory: strip theory ({method}), linear soil springs and dashpots; results do not hold where the ground force would pull (lift-off) or the motions are large")?;
    Ok(())
}

/// The wave stage's sections: their method and, for close-fit sections, the depth and the
/// keel gap each station was solved with (docs/finite-depth.md §5).
/// Section 10: still water ± wave along the length against the allowables (statics.md §4.1).
fn write_strength(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    let u = case.units;
    let (l, f, mo) = (u.length(), u.force(), u.moment());
    let n = r.statics.still.n;
    let (still_m, still_q) = (&r.statics.still.moment[..n], &r.statics.still.shear[..n]);
    let e = crate::strength::envelope(&r.seas, still_m, still_q);
    let a = &r.allowables;
    writeln!(
        o,
        "\n10. STRENGTH ALONG THE LENGTH (still water ± {}, every sea and heading)\n{}",
        statistic_name(case.waves.statistic),
        "-".repeat(78)
    )?;
    writeln!(
        o,
        "allowables: {}",
        match a.source {
            crate::strength::AllowableSource::Table => "the case's [[design.allowable]] read-out points, linear between, the end values beyond",
            crate::strength::AllowableSource::Rule => "the rule's moments and wave shear (IACS UR S11) distributed as the rule distributes them; either shear sign against the smaller of its two factors",
        }
    )?;
    writeln!(
        o,
        "{:>10} {:>12} {:>12} {:>12} {:>10} {:>10} {:>10} {:>10}",
        format!("x {l}"),
        format!("M min {mo}"),
        format!("M max {mo}"),
        format!("M allow {mo}"),
        format!("Q min {f}"),
        format!("Q max {f}"),
        format!("Q allow {f}"),
        "worst %"
    )?;
    for k in 0..n {
        let at = |v: &[f64]| v.get(k).copied().unwrap_or(0.0);
        let ratio = |hi: f64, lo: f64, pos: f64, neg: f64| {
            let side = |t: f64, allow: f64| if allow > 0.0 { t.abs() / allow } else { 0.0 };
            side(hi.max(0.0), pos).max(side(lo.min(0.0), neg))
        };
        let worst = ratio(
            e.moment_hi[k],
            e.moment_lo[k],
            at(&a.moment_hog),
            at(&a.moment_sag),
        )
        .max(ratio(
            e.shear_hi[k],
            e.shear_lo[k],
            at(&a.shear),
            at(&a.shear),
        ));
        writeln!(
            o,
            "{:>10.3} {:>12.1} {:>12.1} {:>12} {:>10.1} {:>10.1} {:>10.1} {:>10}",
            u.len(case.ship.hull.x[k]),
            u.moment_of(e.moment_lo[k]),
            u.moment_of(e.moment_hi[k]),
            format!(
                "-{:.0}/+{:.0}",
                u.moment_of(at(&a.moment_sag)),
                u.moment_of(at(&a.moment_hog))
            ),
            u.force_of(e.shear_lo[k]),
            u.force_of(e.shear_hi[k]),
            u.force_of(at(&a.shear)),
            if at(&a.moment_hog) > 0.0 || at(&a.shear) > 0.0 {
                format!("{:.0}", 100.0 * worst)
            } else {
                "-".into()
            }
        )?;
    }
    for (ih, [m, q]) in r.strength_hs.iter().enumerate() {
        let hd = r.grid.headings[ih].to_degrees();
        let say = |c: &Option<(usize, f64)>| match c {
            Some((k, hs)) if *hs <= 0.0 => {
                format!(
                    "in still water already (x {:.3} {l})",
                    u.len(case.ship.hull.x[*k])
                )
            }
            Some((k, hs)) => format!(
                "Hs {:.3} {l} (x {:.3} {l})",
                u.len(*hs),
                u.len(case.ship.hull.x[*k])
            ),
            None => format!("not below Hs {:.2} {l}", u.len(case.design.hs_max_m)),
        };
        writeln!(
            o,
            "allowable reached at heading {hd:.0}°: moment {}, shear {}",
            say(m),
            say(q)
        )?;
    }
    Ok(())
}

fn write_sections(o: &mut String, case: &Case, r: &Results) -> std::fmt::Result {
    use ssmlp_core::dynamics::SectionMethod;
    let u = case.units;
    let l = u.length();
    let env = &case.ship.env;
    let water = if env.is_deep() {
        "deep water".to_string()
    } else {
        format!("water depth {:.3} {l}", u.len(env.water_depth_m))
    };
    match case.waves.sections {
        SectionMethod::Lewis => {
            return writeln!(o, "sections: Lewis forms (the paper's method), {water}\n");
        }
        SectionMethod::CloseFit => {}
    }
    let gap = if case.waves.min_gap_m > 0.0 {
        format!("{:.3} {l}", u.len(case.waves.min_gap_m))
    } else {
        format!(
            "{:.0} % of each station's draft (the default)",
            100.0 * ssmlp_core::strips::DEFAULT_MIN_GAP
        )
    };
    writeln!(
        o,
        "sections: close-fit on the hull's offsets, {water}; smallest keel gap {gap}"
    )?;
    writeln!(
        o,
        "{:>10} {:>12} {:>12}  water under the keel",
        format!("x {l}"),
        format!("depth {l}"),
        format!("gap {l}"),
    )?;
    let h = &case.ship.hull;
    for (x, d) in h.stations().iter().zip(&r.station_depths) {
        let what = match (d.over_shelf, d.at_min_gap, d.depth_m == 0.0) {
            (_, _, true) if env.is_deep() && !d.over_shelf => "deep",
            (_, _, true) => "out of the water",
            (true, true, _) => "on the shelf: the smallest gap",
            (false, true, _) => "less than the smallest gap: that gap",
            (true, false, _) => "over the shelf",
            (false, false, _) => "",
        };
        let (depth, gap) = if d.depth_m == 0.0 {
            ("-".to_string(), "-".to_string())
        } else {
            (
                format!("{:.3}", u.len(d.depth_m)),
                format!("{:.3}", u.len(d.gap_m)),
            )
        };
        writeln!(o, "{:>10.3} {depth:>12} {gap:>12}  {what}", u.len(*x))?;
    }
    writeln!(o)
}

/// Which equilibrium every section of a report stands on, in words, with the observed
/// state's own figures when the two differ.
fn basis_text(case: &Case, st: &crate::analysis::Statics) -> String {
    use crate::analysis::Basis;
    let u = case.units;
    let (l, f) = (u.length(), u.force());
    match st.basis {
        Basis::Afloat => "afloat: the free-floating equilibrium".to_string(),
        Basis::Observed => {
            "as observed (the observations hold the contact); every section, the tide table, \
             lightering and the sweep use it"
                .to_string()
        }
        Basis::ResolvedOnContact => {
            let ob = &st.observed;
            let e = &st.eq;
            let mut t = format!(
                "re-solved on the contact: the keel height at the pinnacle held and the trim \
                 re-solved, because the observed drafts alone put R {:.2} {f} at x {:.3} {l} \
                 (drafts aft {:.3} fwd {:.3} {l}), off the pinnacle; every section, the tide \
                 table, lightering and the sweep use the re-solved state: R {:.2} {f} at the \
                 pinnacle with drafts aft {:.3} fwd {:.3} {l} at the perpendiculars",
                u.force_of(ob.reaction),
                u.len(ob.reaction_x),
                u.len(ob.hydro.draft_aft),
                u.len(ob.hydro.draft_fwd),
                u.force_of(e.reaction),
                u.len(e.hydro.draft_aft),
                u.len(e.hydro.draft_fwd),
            );
            // The same state, said directly: the keel's rise at the pinnacle above its
            // free-floating height, or the depth of water over the pinnacle.
            if let (Some(g), Ok((fa, ff, _))) = (
                &case.grounding,
                ssmlp_core::statics::grounding::free_floating(
                    &case.ship.hull,
                    &case.ship.env,
                    e.weight,
                    e.lcg,
                ),
            ) {
                if let ssmlp_core::statics::Scenario::Pinnacle { x, .. } = g.scenario {
                    let h = &case.ship.hull;
                    let grounded = h.waterline_at(x, e.hydro.draft_aft, e.hydro.draft_fwd);
                    let rise = h.waterline_at(x, fa, ff) - grounded;
                    t.push_str(&format!(
                        "; to give it as observed, write rise = {:.3} or depth_first = {:.3} ({l}) in [grounding.observed]",
                        u.len(rise),
                        u.len(grounded)
                    ));
                }
            }
            t
        }
    }
}

/// The text of `ssmlp tide`: reaction over the tide table, refloat level, lightering.
pub fn tide_report(case: &Case, st: &crate::analysis::Statics) -> String {
    let u = case.units;
    let (l, f, mo) = (u.length(), u.force(), u.moment());
    let mut o = String::new();
    let e = &st.eq;
    let _ = writeln!(
        o,
        "ssmlp {} tide table: {}",
        env!("CARGO_PKG_VERSION"),
        case.title
    );
    let _ = writeln!(o, "basis: {}", basis_text(case, st));
    let _ = writeln!(
        o,
        "at tide 0: R {:.2} {f} at x {:.3} {l}, drafts aft {:.3} fwd {:.3} {l}, largest still-water moment {:.1} {mo}",
        u.force_of(e.reaction),
        u.len(e.reaction_x),
        u.len(e.hydro.draft_aft),
        u.len(e.hydro.draft_fwd),
        u.moment_of(st.still.max_moment())
    );
    o.push_str(&salvage_text(case, st));
    o
}

/// The salvage figures of a grounded ship (statics.md §2.3–2.7), in the case's units: the
/// freeing force against the available pull, the refloat level, the neutral loading point,
/// the tide table (reaction, freeing force, stability aground, still-water moment at each
/// level) and the lightering options alone and combined.
pub fn salvage_text(case: &Case, st: &crate::analysis::Statics) -> String {
    let u = case.units;
    let (l, m, f, mo) = (u.length(), u.mass(), u.force(), u.moment());
    let sv = &case.salvage;
    let e = &st.eq;
    let mut o = String::new();
    if let Some(ff) = &st.freeing {
        let _ = writeln!(
            o,
            "freeing force   {} (μ {:.2} × R {:.2} {f}, slope {:.2} {f}, adhesion {:.2} {f}){}",
            u.force_and_pull(ff.total),
            ff.mu,
            u.force_of(e.reaction),
            u.force_of(ff.slope),
            u.force_of(ff.adhesion),
            if sv.friction.is_none() {
                "; μ is the bottom's typical value: verify it"
            } else {
                "; μ as the case gives it"
            }
        );
    }
    if let Some(pull) = sv.bollard_pull_n {
        let _ = writeln!(o, "pull            {}", pull_text(case, st, pull));
    }
    let _ = match st.refloat_m {
        Some(x) => writeln!(
            o,
            "refloat         the water must rise {:.3} {l} from the observed state",
            u.len(x)
        ),
        None => writeln!(o, "refloat         not found"),
    };
    if let Some(x) = st.neutral_point_m {
        let _ = writeln!(
            o,
            "neutral point   removing weight at x {:.3} {l} leaves R unchanged",
            u.len(x)
        );
    }
    if !st.tide.is_empty() {
        let _ = writeln!(
            o,
            "tide table      {:>9} {:>10} {:>9} {:>8} {:>8} {:>10} {:>8} {:>8} {:>12}{}",
            format!("level {l}"),
            format!("R {f}"),
            format!("x_R {l}"),
            format!("T_a {l}"),
            format!("T_f {l}"),
            format!("free {f}"),
            format!("KG_v {l}"),
            format!("GM_v {l}"),
            format!("max BM {mo}"),
            if sv.bollard_pull_n.is_some() {
                "  pull"
            } else {
                ""
            }
        );
        for t in &st.tide {
            let _ = writeln!(o, "                {}", tide_cells(case, t));
        }
        let _ = writeln!(
            o,
            "                (free: the freeing force; KG_v, GM_v: virtual KG = W·KG/(W − R) and GM = KM_T − KG_v aground)"
        );
    }
    if !st.lighten.is_empty() {
        let _ = writeln!(
            o,
            "lightering      {:>10} {:>9} {:>10} {:>11}  option(s)",
            format!("mass {m}"),
            format!("x {l}"),
            format!("R {f}"),
            format!("refloat {l}")
        );
        for lr in &st.lighten {
            let _ = writeln!(
                o,
                "                {:>10.2} {:>9.3} {:>10.2} {:>11}  {}",
                u.mass_of(lr.mass_kg),
                u.len(lr.x_m),
                u.force_of((e.reaction + lr.change_n).max(0.0)),
                if lr.refloats {
                    "afloat".to_string()
                } else {
                    format!("{:+.3}", u.len(lr.refloat_rise_m))
                },
                lr.name
            );
        }
        let _ = writeln!(
            o,
            "                (refloat: the rise of the water from the observed state that floats her after it)"
        );
    }
    o
}

/// One tide-table row's cells.
fn tide_cells(case: &Case, t: &crate::analysis::TideRow) -> String {
    let u = case.units;
    let level = format!("{:>9.3}", u.len(t.level_m));
    let Some(q) = &t.eq else {
        let state = if t.max_moment.is_nan() {
            "off contact"
        } else {
            "afloat"
        };
        return format!("{level} {state:>10}");
    };
    let (kg_v, gm_v) = match &t.stability {
        Some(s) => (
            format!("{:.3}", u.len(s.kg_virtual)),
            format!("{:.3}", u.len(s.gm_virtual)),
        ),
        None => ("-".into(), "-".into()),
    };
    let free = t.freeing.as_ref().map_or(0.0, |ff| ff.total);
    let pull = match case.salvage.bollard_pull_n {
        Some(p) if p >= free => "  frees",
        Some(_) => "  short",
        None => "",
    };
    format!(
        "{level} {:>10.2} {:>9.3} {:>8.3} {:>8.3} {:>10.2} {kg_v:>8} {gm_v:>8} {:>12.1}{pull}",
        u.force_of(q.reaction),
        u.len(q.reaction_x),
        u.len(q.hydro.draft_aft),
        u.len(q.hydro.draft_fwd),
        u.force_of(free),
        u.moment_of(t.max_moment)
    )
}

/// The pull against the freeing force: enough now, enough from a tide level up, or never in
/// the table.
pub fn pull_text(case: &Case, st: &crate::analysis::Statics, pull_n: f64) -> String {
    let u = case.units;
    let l = u.length();
    let now = st.freeing.as_ref().map_or(0.0, |ff| ff.total);
    let head = format!("bollard pull {}", u.force_and_pull(pull_n));
    if pull_n >= now {
        return format!(
            "{head}: frees her now (freeing force {}), {} to spare",
            u.force_and_pull(now),
            u.force_and_pull(pull_n - now)
        );
    }
    match first_freeing_level(st, pull_n) {
        Some(t) if t.eq.is_none() => format!(
            "{head}: short by {} now and wherever she is aground in the tide table; she floats from {:+.3} {l}",
            u.force_and_pull(now - pull_n),
            u.len(t.level_m)
        ),
        Some(t) => format!(
            "{head}: short by {} now; frees her from the tide level {:+.3} {l} up (freeing force there {})",
            u.force_and_pull(now - pull_n),
            u.len(t.level_m),
            u.force_and_pull(t.freeing.as_ref().map_or(0.0, |ff| ff.total))
        ),
        None => format!(
            "{head}: short by {} now and at every level of the tide table",
            u.force_and_pull(now - pull_n)
        ),
    }
}

/// The lowest level of the tide table from which the pull frees her: the freeing force is at
/// most the pull there and at every level above (or she floats there).
pub fn first_freeing_level(
    st: &crate::analysis::Statics,
    pull_n: f64,
) -> Option<&crate::analysis::TideRow> {
    let frees = |t: &crate::analysis::TideRow| match (&t.eq, &t.freeing) {
        (Some(_), Some(ff)) => ff.total <= pull_n,
        (None, _) => !t.max_moment.is_nan(),
        (Some(_), None) => false,
    };
    let k = st.tide.iter().rposition(|t| !frees(t)).map_or(0, |i| i + 1);
    st.tide.get(k)
}

/// The condition's extra damping and stiffness at R, entry by entry (SI, 1-based modes), or
/// nothing when there are none.
fn write_extra_terms(o: &mut String, case: &Case) -> std::fmt::Result {
    for (name, m, unit) in [
        (
            "damping",
            &case.waves.extra.damping,
            "N·s/m, N·s or N·m·s per unit velocity",
        ),
        (
            "stiffness",
            &case.waves.extra.stiffness,
            "N/m, N or N·m per unit motion",
        ),
    ] {
        let entries: Vec<String> = m
            .iter()
            .enumerate()
            .flat_map(|(j, row)| row.iter().enumerate().map(move |(k, &v)| (j, k, v)))
            .filter(|&(_, _, v)| v != 0.0)
            .map(|(j, k, v)| format!("{}{} = {v:.4e}", j + 1, k + 1))
            .collect();
        if !entries.is_empty() {
            writeln!(
                o,
                "                extra {name} at R (SI, {unit}): {}",
                entries.join(", ")
            )?;
        }
    }
    Ok(())
}

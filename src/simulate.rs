//! `ssmlp simulate`: the case's grounded ship in one irregular sea in the time domain
//! (docs/time-domain.md), beside the linear prediction of the same sea and contact. The
//! record, its statistics and the step-halving check are computed here; the text, the CSV
//! and the plots in the case's units by [`report`], [`record_csv`] and [`files`].

use crate::analysis::{self, AnalysisError, Stage};
use crate::case::Case;
use crate::pipeline;
use ssmlp_core::dynamics::MAX_CONTACTS;
use ssmlp_core::spectra::{statistics, Moments, Statistics};
use ssmlp_core::time_domain::memory::{KernelGrid, DEFAULT_POLES};
use ssmlp_core::time_domain::model::{LiftOffPrediction, Model, Setup, MAX_CUTS};
use ssmlp_core::time_domain::sea::Sea;
use ssmlp_core::time_domain::simulation::{
    ContactLaw, RecordStatistics, Sample, Simulation, STATISTICS_EVERY,
};

/// The interval of the written record, s (the statistics use every fourth step).
pub const RECORD_INTERVAL_S: f64 = 0.2;
/// The length of the step-halving check, s after the ramp.
pub const HALVING_S: f64 = 600.0;
/// The plots' window, s, centred on the largest contact force.
pub const PLOT_WINDOW_S: f64 = 600.0;

/// What to simulate, beyond the case's `[simulation]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// The sea (index into the case's seas).
    pub sea: usize,
    /// The heading, rad.
    pub heading_rad: f64,
    /// The record after the ramp, s.
    pub duration_s: f64,
    /// The seed.
    pub seed: u64,
    /// Springs may lift off.
    pub lift_off: bool,
}

/// One channel's figures beside the linear prediction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Channel {
    /// The time domain's standard deviation.
    pub rms: f64,
    /// Its largest |value − mean|.
    pub max: f64,
    /// Its mean.
    pub mean: f64,
    /// The linear prediction's statistics over the duration.
    pub linear: Statistics,
    /// Up-crossings of the linear most probable maximum (about the mean).
    pub over_mpm: u32,
    /// Up-crossings of the linear significant amplitude 2σ.
    pub over_significant: u32,
}

/// A time-domain run.
pub struct Run {
    /// What was asked.
    pub request: Request,
    /// The model (fit, rows, linear prediction).
    pub model: Box<Model>,
    /// The step, s.
    pub step_s: f64,
    /// The record at [`RECORD_INTERVAL_S`].
    pub record: Vec<Sample>,
    /// The statistics of the whole record.
    pub stats: RecordStatistics,
    /// Motions 1–6 at R.
    pub motions: [Channel; 6],
    /// Each contact's vertical force.
    pub contact: Vec<Channel>,
    /// Each cut's vertical shear and bending moment.
    pub cuts: Vec<[Channel; 2]>,
    /// The linear prediction of lift-off per contact.
    pub lift_off_prediction: Vec<LiftOffPrediction>,
    /// The step-halving check: the relative change of the RMS of heave, roll, pitch and each
    /// contact force over [`HALVING_S`], and of the peak contact force.
    pub halving: Vec<(String, f64)>,
    /// The cuts' still-water shear and moment, N, N·m.
    pub still_water: Vec<[f64; 2]>,
    /// Seconds the run took (model, record, check).
    pub seconds: [f64; 3],
}

/// Build the model of `case` for `req`.
pub fn model(case: &Case, req: &Request) -> Result<(Box<Model>, analysis::Statics), AnalysisError> {
    let st = analysis::statics(case)?;
    let g = analysis::grounded_parts(case, st.eq, case.soil.soil, case.soil.embedment_m);
    let cond = analysis::condition(case, &g)?;
    let spec_sea = case.seas.get(req.sea).ok_or(AnalysisError {
        stage: "simulation",
        error: ssmlp_core::Error::invalid(ssmlp_core::Field::SpectrumKind, req.sea as f64),
    })?;
    let spectrum = spec_sea.spectrum();
    let g_acc = case.ship.env.gravity_m_s2;
    let sea = Sea::new(&spectrum, g_acc, case.simulation.components, req.seed).at("sea")?;
    let axis_m = case
        .waves
        .moment_axis_m
        .unwrap_or(case.ship.hull.waterline_at(
            cond.reference_x_m,
            cond.draft_aft_m,
            cond.draft_fwd_m,
        ));
    let setup = Setup {
        cond: &cond,
        loading: &case.ship.loading,
        heading_rad: req.heading_rad,
        sea: &sea,
        cuts: &case.simulation.cuts,
        axis_z_m: axis_m,
        grid: KernelGrid::for_sea(&sea).at("kernel grid")?,
        poles: DEFAULT_POLES,
        friction: case.simulation.friction,
        omega_design: 0.0,
    };
    let mut m = pipeline::time_domain_model();
    let mut scratch = pipeline::time_domain_scratch();
    let mut ws = pipeline::WaveScratch::new();
    m.build(&setup, &mut ws.view(), &mut scratch)
        .at("time-domain model")?;
    Ok((m, st))
}

/// Simulate `m` with step `h` over the ramp and `duration_s`, sampling for the record every
/// `record_every` steps (0: none), with the crossings counted on the states the statistics
/// take (every [`STATISTICS_EVERY`] steps); `progress` is told the fraction done now and then.
#[allow(clippy::too_many_arguments)]
fn simulate(
    m: &Model,
    h: f64,
    ramp_s: f64,
    duration_s: f64,
    law: ContactLaw,
    record_every: usize,
    mut crossings: Option<&mut Crossings>,
    progress: &dyn Fn(f64),
) -> Result<(Vec<Sample>, RecordStatistics), AnalysisError> {
    let mut sim = Simulation::new(m, h, ramp_s, law).at("simulation")?;
    let n = ((ramp_s + duration_s) / h).ceil() as usize;
    let mut record = Vec::with_capacity(n.checked_div(record_every).map_or(0, |r| r + 1));
    for i in 0..n {
        sim.step(m).at("simulation")?;
        if record_every > 0 && i % record_every == 0 {
            record.push(sim.sample(m));
        }
        // The crossings of the linear levels from the states the statistics take.
        if sim.steps() % STATISTICS_EVERY == 0 {
            if let (Some(c), Some(s)) = (crossings.as_deref_mut(), sim.last_statistics()) {
                if s.time_s > ramp_s {
                    c.add(s);
                }
            }
        }
        if i % 20_000 == 0 {
            progress(i as f64 / n as f64);
        }
    }
    Ok((record, sim.stats))
}

/// Run `req` on `case`.
pub fn run(case: &Case, req: &Request, progress: &dyn Fn(f64)) -> Result<Run, AnalysisError> {
    let t0 = std::time::Instant::now();
    let (m, st) = model(case, req)?;
    let t1 = std::time::Instant::now();
    let h = m.default_step_s();
    let law = ContactLaw {
        lift_off: req.lift_off,
    };
    let every = ((RECORD_INTERVAL_S / h).round() as usize).max(1);
    let ramp = case.simulation.ramp_s;
    let d = req.duration_s;
    // The linear prediction of every channel first: its levels are counted as the record runs.
    let mut linear = Vec::with_capacity(CHANNELS);
    for j in 0..6 {
        linear.push(linear_statistics(&m, &|n| m.linear_motion[n][j], d)?);
    }
    for c in 0..MAX_CONTACTS {
        linear.push(linear_statistics(&m, &|n| m.linear_contact[n][c][2], d)?);
    }
    for cut in &m.cuts {
        for q in 0..2 {
            linear.push(linear_statistics(&m, &|n| cut.linear[q][n], d)?);
        }
    }
    let means: Vec<f64> = (0..CHANNELS)
        .map(|k| match k.checked_sub(6) {
            Some(c) if c < m.n_contacts => m.contacts[c].static_reaction_n,
            _ => 0.0,
        })
        .collect();
    let levels = linear
        .iter()
        .zip(&means)
        .map(|(l, mean)| {
            [
                mean + l.most_probable_maximum,
                mean + l.significant_amplitude,
            ]
        })
        .collect();
    let mut crossings = Crossings::new(levels);
    let (record, stats) = simulate(&m, h, ramp, d, law, every, Some(&mut crossings), progress)?;
    let t2 = std::time::Instant::now();
    // The check: the first minutes again at h and h/2.
    let check = HALVING_S.min(d);
    let (_, a) = simulate(&m, h, ramp, check, law, 0, None, &|_| {})?;
    let (_, b) = simulate(&m, 0.5 * h, ramp, check, law, 0, None, &|_| {})?;
    let rel = |x: f64, y: f64| if y != 0.0 { (x / y - 1.0).abs() } else { 0.0 };
    let mut halving = vec![
        (
            "heave RMS".to_string(),
            rel(a.motion[2].std_dev(), b.motion[2].std_dev()),
        ),
        (
            "roll RMS".to_string(),
            rel(a.motion[3].std_dev(), b.motion[3].std_dev()),
        ),
        (
            "pitch RMS".to_string(),
            rel(a.motion[4].std_dev(), b.motion[4].std_dev()),
        ),
    ];
    for c in 0..m.n_contacts {
        halving.push((
            format!("contact {} force RMS", c + 1),
            rel(a.contact_force[c].std_dev(), b.contact_force[c].std_dev()),
        ));
        halving.push((
            format!("contact {} peak force", c + 1),
            rel(a.events[c].peak_force_n, b.events[c].peak_force_n),
        ));
    }
    let t3 = std::time::Instant::now();
    let channel = |r: &ssmlp_core::time_domain::simulation::Running, k: usize| -> Channel {
        let max = (r.max - r.mean()).abs().max((r.min - r.mean()).abs());
        let [over_mpm, over_significant] = crossings.count(k);
        Channel {
            rms: r.std_dev(),
            max: if r.n > 0 { max } else { 0.0 },
            mean: r.mean(),
            linear: linear.get(k).copied().unwrap_or_default(),
            over_mpm,
            over_significant,
        }
    };
    let motions = core::array::from_fn(|j| channel(&stats.motion[j], j));
    let contact = (0..m.n_contacts)
        .map(|c| channel(&stats.contact_force[c], 6 + c))
        .collect();
    let mut cuts = Vec::new();
    let mut still_water = Vec::new();
    for (ci, cut) in m.cuts.iter().enumerate().take(m.n_cuts) {
        let k = 6 + MAX_CONTACTS + 2 * ci;
        cuts.push([
            channel(&stats.cut_loads[ci][0], k),
            channel(&stats.cut_loads[ci][1], k + 1),
        ]);
        let i = cut.station;
        still_water.push([
            st.still.shear.get(i).copied().unwrap_or(0.0),
            st.still.moment.get(i).copied().unwrap_or(0.0),
        ]);
    }
    let lift_off_prediction = (0..m.n_contacts)
        .map(|c| m.lift_off_prediction(c, d))
        .collect();
    Ok(Run {
        request: req.clone(),
        step_s: h,
        record,
        stats,
        motions,
        contact,
        cuts,
        lift_off_prediction,
        halving,
        still_water,
        model: m,
        seconds: [
            (t1 - t0).as_secs_f64(),
            (t2 - t1).as_secs_f64(),
            (t3 - t2).as_secs_f64(),
        ],
    })
}

/// The linear prediction's short-term statistics of a channel whose complex amplitude in
/// component n is `linear(n)` (hydrodynamics.md §9: m0, m2, m4 of the components).
fn linear_statistics(
    m: &Model,
    linear: &dyn Fn(usize) -> num_complex::Complex64,
    duration_s: f64,
) -> Result<Statistics, AnalysisError> {
    let (mut m0, mut m2, mut m4) = (0.0, 0.0, 0.0);
    for n in 0..m.sea.n {
        let e = 0.5 * linear(n).norm_sqr();
        let w2 = m.sea.omega[n] * m.sea.omega[n];
        m0 += e;
        m2 += e * w2;
        m4 += e * w2 * w2;
    }
    if m0 > 0.0 {
        statistics(Moments { m0, m2, m4 }, duration_s).at("statistics")
    } else {
        Ok(Statistics::default())
    }
}

/// Up-crossings of the linear prediction's levels, counted as the record runs: per channel
/// (motions, contact forces, cut loads) its linear mean (0, or the static reaction) plus the
/// most probable maximum, and plus the significant amplitude.
struct Crossings {
    levels: Vec<[f64; 2]>,
    previous: Vec<Option<f64>>,
    counts: Vec<[u32; 2]>,
}

/// Channels the crossings follow.
const CHANNELS: usize = 6 + MAX_CONTACTS + 2 * MAX_CUTS;

impl Crossings {
    fn new(levels: Vec<[f64; 2]>) -> Crossings {
        Crossings {
            previous: vec![None; levels.len()],
            counts: vec![[0; 2]; levels.len()],
            levels,
        }
    }

    fn values(s: &Sample) -> [f64; CHANNELS] {
        let mut v = [0.0; CHANNELS];
        v[..6].copy_from_slice(&s.motion);
        v[6..6 + MAX_CONTACTS].copy_from_slice(&s.contact_force_n);
        for (i, c) in s.cut_loads.iter().enumerate() {
            v[6 + MAX_CONTACTS + 2 * i] = c[0];
            v[7 + MAX_CONTACTS + 2 * i] = c[1];
        }
        v
    }

    fn add(&mut self, s: &Sample) {
        for (k, x) in Self::values(s).into_iter().enumerate() {
            let (Some(prev), Some(levels), Some(counts)) = (
                self.previous.get_mut(k),
                self.levels.get(k),
                self.counts.get_mut(k),
            ) else {
                continue;
            };
            if let Some(p) = *prev {
                for (c, l) in counts.iter_mut().zip(levels) {
                    if p <= *l && x > *l {
                        *c += 1;
                    }
                }
            }
            *prev = Some(x);
        }
    }

    fn count(&self, k: usize) -> [u32; 2] {
        self.counts.get(k).copied().unwrap_or([0; 2])
    }
}

// ---------------------------------------------------------------------------------------
// What a simulation writes, in the case's units.

/// The names of a simulation's files.
pub const FILES: [&str; 5] = [
    "simulation.txt",
    "timeseries.csv",
    "sim_motions.svg",
    "sim_contact.svg",
    "sim_moment.svg",
];

/// Every file of a simulation.
pub fn files(case: &Case, r: &Run) -> Result<Vec<(String, Vec<u8>)>, String> {
    let [txt, csv_name, motions, contact, moment] = FILES;
    Ok(vec![
        (txt.into(), report(case, r).into_bytes()),
        (
            csv_name.into(),
            record_csv(case, r).map_err(|e| e.to_string())?,
        ),
        (motions.into(), plot_motions(case, r)?.into_bytes()),
        (contact.into(), plot_contact(case, r)?.into_bytes()),
        (moment.into(), plot_moment(case, r)?.into_bytes()),
    ])
}

fn g(v: f64) -> String {
    if v == 0.0 || (1e-3..1e6).contains(&v.abs()) {
        format!("{v:.4}")
    } else {
        format!("{v:.4e}")
    }
}

/// The text of a simulation: what was run, how well the model holds, the statistics beside
/// the linear prediction, the lift-offs and impacts.
pub fn report(case: &Case, r: &Run) -> String {
    let mut s = String::new();
    report_run(&mut s, case, r);
    report_model(&mut s, case, r);
    report_statistics(&mut s, case, r);
    report_lift_off(&mut s, case, r);
    s
}

/// THE RUN: the sea, the record, the contact law, the time taken.
fn report_run(s: &mut String, case: &Case, r: &Run) {
    use std::fmt::Write;
    let m = &r.model;
    let sea = case
        .seas
        .get(r.request.sea)
        .map_or("?", |s| s.name.as_str());
    let _ = writeln!(s, "ssmlp simulate — {}", case.title);
    let _ = writeln!(s, "\nTHE RUN");
    let _ = writeln!(
        s,
        "  sea \"{sea}\" from {:.0}° (90 beam, 180 head), {} components (seed {}), band {:.3} … {:.3} rad/s",
        r.request.heading_rad.to_degrees(),
        m.sea.n,
        r.request.seed,
        m.sea.band.0,
        m.sea.band.1
    );
    let _ = writeln!(
        s,
        "  record {:.2} h after a ramp of {:.0} s; step {:.4} s (1/{:.0} of the shortest restrained period {:.3} s)",
        r.request.duration_s / 3600.0,
        case.simulation.ramp_s,
        r.step_s,
        m.shortest_period_s / r.step_s,
        m.shortest_period_s
    );
    let _ = writeln!(
        s,
        "  contact: {}; friction {}",
        if r.request.lift_off {
            "springs may lift off"
        } else {
            "linear (springs never lift off, as in the frequency domain)"
        },
        if case.simulation.friction > 0.0 {
            format!("μ = {}", case.simulation.friction)
        } else {
            "none (the horizontal springs never slide)".into()
        }
    );
    let _ = writeln!(
        s,
        "  took {:.2} s to build the model, {:.2} s to simulate, {:.2} s to check the step",
        r.seconds[0], r.seconds[1], r.seconds[2]
    );
}

/// THE MODEL: the memory's fit, surge, the contact rows, the step halving.
fn report_model(s: &mut String, case: &Case, r: &Run) {
    use std::fmt::Write;
    let u = case.units;
    let (l, f) = (u.length(), u.force());
    let m = &r.model;
    let fit = &m.fit;
    let _ = writeln!(s, "\nTHE MODEL (docs/time-domain.md)");
    let _ = writeln!(
        s,
        "  memory: {} poles; Ogilvie over the band: added mass within {:.2} %, damping within {:.2} % (modes 2–6)",
        m.poles.n,
        100.0 * fit.added_mass_error,
        100.0 * fit.damping_error
    );
    let _ = writeln!(
        s,
        "  surge: Söding's added mass and the Haskind damping at the design frequency as a dashpot ({} {f}·s/{l})",
        g(u.force_of(fit.surge_dashpot) / u.len(1.0))
    );
    let _ = writeln!(
        s,
        "  damping left at the grid's top, per mode: {}",
        fit.tail
            .iter()
            .map(|v| format!("{:.1} %", 100.0 * v))
            .collect::<Vec<_>>()
            .join(", ")
    );
    for (c, row) in m.contacts.iter().enumerate().take(m.n_contacts) {
        let _ = writeln!(
            s,
            "  contact {}: 2 rows of {} springs, preload {} {f} in all; the rows against Pais & Kausel over the band: heave {:.1} %, roll {:.1} %, pitch {:.1} %",
            c + 1,
            ssmlp_core::time_domain::contact::SPRINGS_ALONG,
            g(u.force_of(row.static_reaction_n)),
            100.0 * row.mismatch[2],
            100.0 * row.mismatch[3],
            100.0 * row.mismatch[4]
        );
    }
    let _ = writeln!(
        s,
        "  step halving over the first {:.0} s (relative change):",
        HALVING_S.min(r.request.duration_s)
    );
    for (what, v) in &r.halving {
        let _ = writeln!(s, "    {what}: {:.2} %", 100.0 * v);
    }
    if r.stats.unconverged_steps > 0 {
        let _ = writeln!(
            s,
            "  WARNING: {} steps did not converge in {} Newton iterations",
            r.stats.unconverged_steps,
            ssmlp_core::time_domain::simulation::MAX_ITERATIONS
        );
    }
}

/// STATISTICS beside the linear prediction, channel by channel.
fn report_statistics(s: &mut String, case: &Case, r: &Run) {
    use std::fmt::Write;
    let u = case.units;
    let (l, f, mo) = (u.length(), u.force(), u.moment());
    let m = &r.model;
    let _ = writeln!(
        s,
        "\nSTATISTICS beside the linear prediction (same sea, same contact, no lift-off)"
    );
    let _ = writeln!(
        s,
        "  {:<28} {:>12} {:>12} {:>12} {:>12} {:>8} {:>8}",
        "", "RMS", "linear RMS", "max", "linear MPM", ">MPM", ">2σ"
    );
    let row = |s: &mut String, name: String, c: &Channel, scale: f64| {
        let _ = writeln!(
            s,
            "  {:<28} {:>12} {:>12} {:>12} {:>12} {:>8} {:>8}",
            name,
            g(c.rms * scale),
            g(c.linear.rms * scale),
            g(c.max * scale),
            g(c.linear.most_probable_maximum * scale),
            c.over_mpm,
            c.over_significant
        );
    };
    let names = ["surge", "sway", "heave", "roll", "pitch", "yaw"];
    for (j, c) in r.motions.iter().enumerate() {
        let (unit, scale) = if j < 3 {
            (l, u.len(1.0))
        } else {
            ("deg", 1.0f64.to_degrees())
        };
        row(s, format!("{} at R ({unit})", names[j]), c, scale);
    }
    for (k, c) in r.contact.iter().enumerate() {
        row(
            s,
            format!("contact {} force ({f})", k + 1),
            c,
            u.force_of(1.0),
        );
    }
    for (k, c) in r.cuts.iter().enumerate() {
        let x = m.cuts[k].x_m;
        row(
            s,
            format!("shear at x {} ({f})", g(u.len(x))),
            &c[0],
            u.force_of(1.0),
        );
        row(
            s,
            format!("moment at x {} ({mo})", g(u.len(x))),
            &c[1],
            u.moment_of(1.0),
        );
    }
}

/// LIFT-OFF AND POUNDING, per contact, and the bending moments at the cuts.
fn report_lift_off(s: &mut String, case: &Case, r: &Run) {
    use std::fmt::Write;
    let u = case.units;
    let (l, f, mo) = (u.length(), u.force(), u.moment());
    let m = &r.model;
    let _ = writeln!(s, "\nLIFT-OFF AND POUNDING");
    for (c, ev) in r.stats.events.iter().enumerate().take(m.n_contacts) {
        let p = r.lift_off_prediction.get(c).copied().unwrap_or_default();
        let _ = writeln!(
            s,
            "  contact {}: {} lift-offs (linear prediction: the most loaded spring opens {:.1} times, Rice); a spring open for {:.1} s in all, longest {:.2} s; clear of the ground {:.1} s",
            c + 1,
            ev.lift_offs,
            p.expected_lift_offs,
            ev.open_time_s,
            ev.longest_open_s,
            ev.clear_time_s
        );
        let _ = writeln!(
            s,
            "    {} impacts; the largest spring force in an impact {} {f}, impulse {} {f}·s; patch force {} … {} {f} (static {})",
            ev.impacts,
            g(u.force_of(ev.peak_impact_force_n)),
            g(u.force_of(ev.peak_impact_impulse_n_s)),
            g(u.force_of(ev.least_force_n.min(ev.peak_force_n))),
            g(u.force_of(ev.peak_force_n)),
            g(u.force_of(m.contacts[c].static_reaction_n))
        );
        let _ = writeln!(
            s,
            "    linear prediction: the most loaded spring's dynamic force RMS is {:.2} × its preload; the patch's is {:.2} × the static reaction, which it loses {:.1} times (Rice)",
            p.rms_over_preload, p.patch_rms_over_reaction, p.patch_expected
        );
    }
    for (k, c) in r.cuts.iter().enumerate() {
        let sw = r.still_water.get(k).copied().unwrap_or([0.0; 2]);
        let (hog, sag) = (sw[1] + c[1].mean + c[1].max, sw[1] + c[1].mean - c[1].max);
        let _ = writeln!(
            s,
            "  bending moment at x {} {l}: still water {} {mo}; with the record's largest wave moment {} … {} {mo} (linear MPM ± {})",
            g(u.len(m.cuts[k].x_m)),
            g(u.moment_of(sw[1])),
            g(u.moment_of(sag)),
            g(u.moment_of(hog)),
            g(u.moment_of(c[1].linear.most_probable_maximum))
        );
    }
}

/// The record as CSV: one header row with units, then one row per sample.
pub fn record_csv(case: &Case, r: &Run) -> Result<Vec<u8>, csv::Error> {
    let u = case.units;
    let (l, f, mo) = (u.length(), u.force(), u.moment());
    let m = &r.model;
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut head = vec![
        "time s".to_string(),
        format!("elevation {l}"),
        format!("surge {l}"),
        format!("sway {l}"),
        format!("heave {l}"),
        "roll deg".into(),
        "pitch deg".into(),
        "yaw deg".into(),
    ];
    for c in 0..m.n_contacts {
        head.push(format!("contact {} force {f}", c + 1));
        head.push(format!("contact {} open springs", c + 1));
    }
    for cut in m.cuts.iter().take(m.n_cuts) {
        head.push(format!("shear at {:.3} {l} {f}", u.len(cut.x_m)));
        head.push(format!("moment at {:.3} {l} {mo}", u.len(cut.x_m)));
    }
    w.write_record(&head)?;
    for s in &r.record {
        let mut row = vec![
            format!("{:.3}", s.time_s),
            format!("{:.6e}", u.len(s.elevation_m)),
        ];
        for (j, x) in s.motion.iter().enumerate() {
            row.push(if j < 3 {
                format!("{:.6e}", u.len(*x))
            } else {
                format!("{:.6e}", x.to_degrees())
            });
        }
        for c in 0..m.n_contacts {
            row.push(format!("{:.6e}", u.force_of(s.contact_force_n[c])));
            row.push(s.open_springs[c].to_string());
        }
        for q in s.cut_loads.iter().take(m.n_cuts) {
            row.push(format!("{:.6e}", u.force_of(q[0])));
            row.push(format!("{:.6e}", u.moment_of(q[1])));
        }
        w.write_record(&row)?;
    }
    w.into_inner().map_err(|e| csv::Error::from(e.into_error()))
}

/// The record's window the plots show: [`PLOT_WINDOW_S`] centred on the largest contact
/// force (or the first window after the ramp, free floating).
fn window(r: &Run) -> &[Sample] {
    let rec = &r.record;
    let peak = (0..rec.len())
        .max_by(|&a, &b| rec[a].contact_force_n[0].total_cmp(&rec[b].contact_force_n[0]))
        .unwrap_or(0);
    let half = (0.5 * PLOT_WINDOW_S / RECORD_INTERVAL_S) as usize;
    let lo = peak.saturating_sub(half);
    let hi = (lo + 2 * half).min(rec.len());
    &rec[lo.min(hi)..hi]
}

fn time_plot(
    title: &str,
    y_desc: &str,
    series: &[(String, Vec<(f64, f64)>)],
    shade: &[(f64, f64)],
) -> Result<String, String> {
    use crate::plots::{legend, span, swatch, COLOURS, SIZE};
    use plotters::prelude::*;
    let err = |e: &dyn std::fmt::Debug| format!("plot: {e:?}");
    let (x0, x1) = span(series.iter().flat_map(|s| s.1.iter().map(|p| p.0)));
    let (y0, y1) = span(series.iter().flat_map(|s| s.1.iter().map(|p| p.1)));
    let (y0, y1) = if y1 > y0 {
        (y0, y1)
    } else {
        (y0 - 1.0, y0 + 1.0)
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(90)
            .build_cartesian_2d(x0..x1.max(x0 + 1.0), y0..y1)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc("time s")
            .y_desc(y_desc)
            .draw()
            .map_err(|e| err(&e))?;
        if !shade.is_empty() {
            chart
                .draw_series(shade.iter().map(|&(a, b)| {
                    Rectangle::new([(a, y0), (b, y1)], RGBColor(255, 200, 200).filled())
                }))
                .map_err(|e| err(&e))?
                .label("a spring open (lift-off)")
                .legend(swatch(RGBColor(255, 150, 150)));
        }
        for (i, (name, pts)) in series.iter().enumerate() {
            let c = COLOURS[i % COLOURS.len()];
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(1)))
                .map_err(|e| err(&e))?
                .label(name.clone())
                .legend(swatch(c));
        }
        legend(&mut chart, SeriesLabelPosition::UpperRight).map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    Ok(svg)
}

fn plot_motions(case: &Case, r: &Run) -> Result<String, String> {
    let w = window(r);
    let l = case.units.length();
    let series = vec![
        (
            format!("heave {l}"),
            w.iter()
                .map(|s| (s.time_s, case.units.len(s.motion[2])))
                .collect(),
        ),
        (
            "roll deg".into(),
            w.iter()
                .map(|s| (s.time_s, s.motion[3].to_degrees()))
                .collect(),
        ),
        (
            "pitch deg".into(),
            w.iter()
                .map(|s| (s.time_s, s.motion[4].to_degrees()))
                .collect(),
        ),
    ];
    time_plot(
        &format!("Motions at R — {}", case.title),
        &format!("{l} or deg"),
        &series,
        &[],
    )
}

/// The intervals of `w` with a spring of contact `c` open.
fn open_intervals(w: &[Sample], c: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut start = None;
    for s in w {
        match (s.open_springs[c] > 0, start) {
            (true, None) => start = Some(s.time_s),
            (false, Some(t0)) => {
                out.push((t0, s.time_s));
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(t0), Some(last)) = (start, w.last()) {
        out.push((t0, last.time_s));
    }
    out
}

fn plot_contact(case: &Case, r: &Run) -> Result<String, String> {
    let w = window(r);
    let f = case.units.force();
    let mut series = Vec::new();
    let mut shade = Vec::new();
    for c in 0..r.model.n_contacts {
        series.push((
            format!("contact {} force {f}", c + 1),
            w.iter()
                .map(|s| (s.time_s, case.units.force_of(s.contact_force_n[c])))
                .collect(),
        ));
        shade.extend(open_intervals(w, c));
    }
    time_plot(
        &format!("Ground contact force, lift-off shaded — {}", case.title),
        &format!("vertical force on the ship {f}"),
        &series,
        &shade,
    )
}

fn plot_moment(case: &Case, r: &Run) -> Result<String, String> {
    let w = window(r);
    let (l, mo) = (case.units.length(), case.units.moment());
    let series = r
        .model
        .cuts
        .iter()
        .enumerate()
        .take(r.model.n_cuts)
        .map(|(k, cut)| {
            let sw = r.still_water.get(k).map_or(0.0, |v| v[1]);
            (
                format!(
                    "moment at x {:.1} {l} (with still water)",
                    case.units.len(cut.x_m)
                ),
                w.iter()
                    .map(|s| (s.time_s, case.units.moment_of(sw + s.cut_loads[k][1])))
                    .collect(),
            )
        })
        .collect::<Vec<_>>();
    time_plot(
        &format!("Vertical bending moment — {}", case.title),
        &format!("bending moment {mo} (hogging +)"),
        &series,
        &[],
    )
}

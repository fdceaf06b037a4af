//! The command-line program: exit codes, the error messages of broken cases,
//! the report's numbers against the library's for the same case (computed here by the
//! independent `paper` and `pipeline` path, not by the CLI's own analysis), the WAMIT exports
//! re-read and compared, offsets from CSV and inline against the box, units at the edges, the
//! sweep and tide commands.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use ssmlp::case::Case;
use ssmlp::paper;
use ssmlp::pipeline::{self, Grid};
use ssmlp::wamit;
use ssmlp_core::soil::{Soil, SoilKind};
use ssmlp_core::spectra::{Spectrum, Statistic, THREE_HOURS_S};
use ssmlp_core::units::{ft_to_m, m_to_ft, n_to_long_tons, FOOT_M, LONG_TON_FORCE_N};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ssmlp-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn ssmlp(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ssmlp"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap()
}

/// SHA-256 of the file at `path`, hex, by coreutils' `sha256sum` (an oracle independent of
/// the program's own hashing).
fn sha256_of(path: &Path) -> String {
    let out = Command::new("sha256sum").arg(path).output().unwrap();
    assert!(out.status.success(), "sha256sum {}", path.display());
    text(&out.stdout)
        .split_whitespace()
        .next()
        .unwrap()
        .to_string()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn barge_toml() -> String {
    std::fs::read_to_string(root().join("cases/barge.toml")).unwrap()
}

/// The barge case on a coarser grid (0.1–4.0 rad/s in 0.1): what the broken-case and export
/// tests need, at a fortieth of the work.
fn coarse_barge() -> String {
    barge_toml()
        .replace("omega_step = 0.02", "omega_step = 0.1")
        .replace("omega_count = 196", "omega_count = 40")
}

/// A number following `key` in `s`.
fn number_after(s: &str, key: &str) -> f64 {
    let i = s
        .find(key)
        .unwrap_or_else(|| panic!("\"{key}\" not in:\n{s}"));
    let rest = &s[i + key.len()..];
    let t: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e'))
        .collect();
    t.parse()
        .unwrap_or_else(|_| panic!("no number after \"{key}\": {rest:.40}"))
}

#[test]
fn built_in_run_reports_the_library_values() {
    // `ssmlp` with no command is the README's main job (`cargo run --release`).
    let dir = scratch("builtin");
    let out = ssmlp(&[], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let report = text(&out.stdout);
    let files = dir.join("ssmlp-out/barge");
    for f in [
        "report.txt",
        "motion_raos.csv",
        "load_raos.csv",
        "ground_raos.csv",
        "still_water.csv",
        "bm_vs_hs.csv",
        "r_vs_tide.csv",
        "strength.csv",
        "hull.svg",
        "raos.svg",
        "bm_distribution.svg",
        "strength.svg",
        "bm_vs_hs.svg",
        "ground_raos.svg",
        "ground_vs_hs.svg",
        "r_vs_tide.svg",
        "ssmlp.1",
        "ssmlp.hst",
        "ssmlp_soil.csv",
        "ssmlp.3",
        "ssmlp.4",
        "wamit_conventions.txt",
    ] {
        assert!(files.join(f).is_file(), "{f} missing");
    }
    assert_eq!(
        std::fs::read_to_string(files.join("report.txt")).unwrap(),
        report
    );

    // The library on the same case, by the paper module's own path (Table 2 row 3, clay,
    // 1 ft, stern seas, one-parameter sea, 3 h most probable maximum).
    let ship = paper::barge().unwrap();
    let eq = paper::barge_equilibrium(&ship, 3).unwrap();
    // Printed to 0.01 LT; the case's water density is given to 7 digits (1e-6 of W ≈ 0.003 LT).
    let r_lt = number_after(&report, "ground reaction R =");
    assert!(
        (r_lt - n_to_long_tons(eq.reaction)).abs() < 0.01,
        "{r_lt} vs {}",
        n_to_long_tons(eq.reaction)
    );
    let x_r = number_after(&report, "centre x_R =");
    assert!((x_r - m_to_ft(eq.reaction_x)).abs() < 2e-3);

    let g = ship.grounded(eq, Soil::preset(SoilKind::Clay), ft_to_m(1.0));
    // The built-in case's sections: close-fit (the default), the bow's stations on the shelf.
    let cond = ssmlp_core::dynamics::Condition {
        sections: ssmlp_core::dynamics::SectionMethod::CloseFit,
        seabed: ssmlp_core::dynamics::Seabed {
            shelf_aft_x_m: ft_to_m(78.575),
            shelf_fwd_x_m: ft_to_m(88.575),
            min_gap_m: 0.0,
        },
        ..ship.condition(&g).unwrap()
    };
    let grid = Grid::new(0.1, 0.02, 196, &[0.0]);
    let hydro = pipeline::hydrodynamics(&cond, &grid).unwrap();
    let resp = pipeline::responses(&cond, &grid, &hydro).unwrap();
    let loads = pipeline::loads(&cond, &ship.loading, &grid, &hydro, &resp, ft_to_m(8.98)).unwrap();
    let sw =
        ssmlp_core::statics::still_water_loads(&ship.hull, &ship.loading, &ship.env, &eq).unwrap();
    let still = sw.moment[..sw.n].to_vec();
    let design = ssmlp_core::rules::rule_bending(ft_to_m(177.15), ft_to_m(59.06), 1.0)
        .unwrap()
        .wave_sag;
    let (_, hs) = pipeline::design_crossing(
        &grid,
        &loads,
        0,
        &still,
        &Spectrum::OneParameter { hs_m: 1.0 },
        ship.env.gravity_m_s2,
        THREE_HOURS_S,
        Statistic::MostProbableMaximum,
        design,
        20.0,
    )
    .unwrap()
    .unwrap();
    // Printed to 0.001 ft; the bisection stops at 1e-6 relative.
    let hs_ft = number_after(&report, "design reached at heading 0°: Hs =");
    assert!(
        (hs_ft - m_to_ft(hs)).abs() < 2e-3,
        "{hs_ft} vs {}",
        m_to_ft(hs)
    );
    // The paper: 4–5 ft (its Lewis forms); ours with close-fit sections (docs/verification.md §1).
    assert!((4.0..6.0).contains(&hs_ft));

    // The 5 ft sea at 0°: the largest total bending moment and its station.
    let m = pipeline::moment_in_sea(
        &grid,
        &loads,
        0,
        &still,
        &Spectrum::OneParameter { hs_m: ft_to_m(5.0) },
        ship.env.gravity_m_s2,
        THREE_HOURS_S,
        Statistic::MostProbableMaximum,
    )
    .unwrap();
    let block = &report[report
        .find("sea \"one-parameter Hs 5 ft\", heading 0°")
        .unwrap()..];
    let total = number_after(block, "largest total");
    let lt_ft = m.max_total / (LONG_TON_FORCE_N * FOOT_M);
    assert!((total - lt_ft).abs() < 0.1, "{total} vs {lt_ft}");
    // The rule value is echoed in LT·ft.
    assert!(report.contains("sagging     -22270.4 LT·ft"));
    // Still-water loads close at the bow (an identity, printed).
    assert!(report.contains("closure at the bow"));

    // Every 2-D validity flag is counted: close-fit sections carry no Lewis flag, and the
    // stations on the shelf (the core's own depth rule, station by station) are solved at the
    // smallest keel gap at every frequency.
    let h = &ship.hull;
    let wet = (0..h.stations().len())
        .filter(|&i| {
            let zw = h.waterline_at(h.x[i], eq.hydro.draft_aft, eq.hydro.draft_fwd);
            h.section(i, zw).area > 0.0
        })
        .count();
    let on_gap = (0..h.stations().len())
        .filter(|&i| ssmlp_core::strips::station_depth(&cond, i).at_min_gap)
        .count();
    assert_eq!(on_gap, 3, "the stations within the 10 ft shelf");
    let line = report
        .lines()
        .find(|l| l.starts_with("section flags"))
        .unwrap();
    let n = grid.omegas.len();
    assert_eq!(
        number_after(line, "section flags (") as usize,
        wet * n,
        "{line}"
    );
    assert_eq!(number_after(line, "poor convergence") as usize, 0, "{line}");
    assert_eq!(
        number_after(line, "smallest keel gap") as usize,
        on_gap * n,
        "{line}"
    );
    assert!(report.contains("on the shelf: the smallest gap"));
}

#[test]
fn broken_cases_name_file_line_and_field_and_write_nothing() {
    let dir = scratch("broken");
    let good = coarse_barge();
    let cases: Vec<(&str, String, &str, usize, &str)> = vec![
        // (name, text, field, line (0: any), part of the message)
        ("empty", String::new(), "(file)", 1, "missing field `units`"),
        (
            "syntax",
            good.replace("length = 177.15", "length = 177.15.0"),
            "hull.length",
            17,
            "invalid float",
        ),
        (
            "unknown",
            good.replace("length = 177.15", "lenght = 177.15"),
            "hull.lenght",
            17,
            "unknown field `lenght`, expected one of `type`, `length`",
        ),
        (
            "missing",
            good.replace("kg = 6.58 ", "# kg = 6.58 "),
            "loading",
            0,
            "missing field `kg`",
        ),
        (
            "negative",
            good.replace("length = 177.15", "length = -177.15"),
            "hull.length",
            17,
            "give a number > 0",
        ),
        (
            "units",
            good.replace("system = \"us\"", "system = \"imperial\""),
            "units.system",
            8,
            "\"us\"",
        ),
        (
            "soil",
            good.replace("preset = \"clay\"", "preset = \"mud\""),
            "soil.preset",
            0,
            "\"soft-rock\"",
        ),
        (
            "spectrum",
            good.replace(
                "spectrum = \"bretschneider\"",
                "spectrum = \"brettschneider\"",
            ),
            "sea[1].spectrum",
            0,
            "\"jonswap\"",
        ),
        (
            "missing tp",
            good.replace("tp = 6.0 ", "# tp = 6.0"),
            "sea[1].tp",
            0,
            "missing",
        ),
        (
            "observed twice",
            good.replace("draft_fwd = 5.70 ", "draft_fwd = 5.70\nrise = 1.0"),
            "grounding.observed",
            0,
            "exactly one of",
        ),
        (
            "off contact",
            good.replace("draft_fwd = 5.70", "draft_fwd = 4.00"),
            "grounding.observed",
            0,
            "outside the contact",
        ),
        (
            "not aground",
            good.replace("draft_aft = 10.60", "draft_aft = 9.50")
                .replace("draft_fwd = 5.70", "draft_fwd = 9.50"),
            "grounding.observed",
            0,
            "not aground",
        ),
        (
            "one frequency",
            good.replace("omega_count = 40", "omega_count = 1"),
            "waves.omega_count",
            0,
            "2…2000",
        ),
        (
            "hull type",
            good.replace("type = \"box\"", "type = \"boat\""),
            "hull.type",
            0,
            "\"ship-form\"",
        ),
        (
            "too many stations",
            good.replace("stations = 41", "stations = 4100"),
            "hull.stations",
            0,
            "2…",
        ),
        (
            "item outside",
            good.replace(
                "# pitch_gyradius",
                "[[loading.item]]\nmass = 10\nx_start = 80\nx_end = 95\n# pitch",
            ),
            "loading.item[0]",
            0,
            "within the stations",
        ),
        (
            "lewis in finite depth",
            good.replace("water_depth = 0 ", "water_depth = 30 ")
                .replace("[waves]\n", "[waves]\nsections = \"lewis\"\n"),
            "waves.sections",
            0,
            "deep-water method",
        ),
        (
            "sweep soil",
            good.replace("soils = [\"clay\", \"sand\"", "soils = [\"clay\", \"peat\""),
            "sweep.soils",
            0,
            "\"peat\"",
        ),
        (
            "csv missing",
            good.replace(
                "type = \"box\"",
                "type = \"stations\"\noffsets_csv = \"nowhere.csv\"\nx_ap = -88.575\nx_fp = 88.575",
            )
            .replace("length = 177.15", "# length")
            .replace("breadth = 59.06 ", "# breadth")
            .replace("stations = 41", "# stations"),
            "hull.offsets_csv",
            0,
            "cannot read",
        ),
        (
            "unused by the hull",
            good.replace("type = \"box\"", "type = \"box\"\ndraft = 2.0"),
            "hull.draft",
            0,
            "not used by type = \"box\"",
        ),
        (
            "unused by the sea",
            good.replace(
                "spectrum = \"one-parameter\"",
                "spectrum = \"one-parameter\"\ntp = 8.0",
            ),
            "sea[0].tp",
            0,
            "not used by spectrum = \"one-parameter\"",
        ),
        (
            "unused by the scenario",
            good.replace("scenario = \"shelf\" ", "scenario = \"shelf\"\nx1 = 3.0 "),
            "grounding.x1",
            0,
            "not used by scenario = \"shelf\"",
        ),
    ];
    for (name, toml, field, line, says) in cases {
        assert_ne!(toml, good, "{name}: the edit did not apply");
        let p = dir.join("case.toml");
        std::fs::write(&p, &toml).unwrap();
        let out = ssmlp(&["check", "case.toml"], &dir);
        assert_eq!(out.status.code(), Some(1), "{name}: {}", text(&out.stderr));
        let err = text(&out.stderr);
        let want = if line > 0 {
            format!("case.toml:{line}: {field}: ")
        } else {
            format!(": {field}: ")
        };
        assert!(err.contains(&want), "{name}: \"{want}\" not in: {err}");
        if line == 0 {
            assert!(
                err.starts_with("error: case.toml:"),
                "{name}: no line: {err}"
            );
        }
        assert!(err.contains(says), "{name}: \"{says}\" not in: {err}");
        // `run` refuses the same case and writes nothing at all.
        let out = ssmlp(&["run", "case.toml", "--out", "out"], &dir);
        assert_eq!(out.status.code(), Some(1), "{name}");
        assert!(
            !dir.join("out").exists(),
            "{name}: a partial report was written"
        );
    }
    // A good case checks, and a missing file is an error naming it.
    std::fs::write(dir.join("case.toml"), &good).unwrap();
    let out = ssmlp(&["check", "case.toml"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("ok"));
    let out = ssmlp(&["check", "absent.toml"], &dir);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("absent.toml"));
    // Bad command lines are clap's exit code 2.
    assert_eq!(ssmlp(&["frobnicate"], &dir).status.code(), Some(2));
    assert_eq!(ssmlp(&["check"], &dir).status.code(), Some(2));
}

#[test]
fn wamit_exports_read_back_to_the_library_values() {
    let dir = scratch("wamit");
    // ULEN 10 m so that every power of L in the nondimensionalisation is exercised.
    let toml = coarse_barge().replace("ulen = 3.28084", &format!("ulen = {}", 10.0 / FOOT_M));
    std::fs::write(dir.join("case.toml"), &toml).unwrap();
    let out = ssmlp(&["run", "case.toml", "--out", "out", "-q"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let case = Case::load(&dir.join("case.toml")).unwrap();
    let r = ssmlp::analysis::run(&case).unwrap();
    let (rho, g, l) = (
        case.ship.env.water_density_kg_m3,
        case.ship.env.gravity_m_s2,
        10.0,
    );
    assert!((case.export.ulen_m - l).abs() < 1e-9);
    let read = |f: &str| std::fs::read_to_string(dir.join("out").join(f)).unwrap();
    let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 2e-6 * scale.max(1e-300);

    // .1: Ā = A/(ρ L^k), B̄ = B/(ρ L^k ω), k = 3, 4, 5.
    let all = wamit::read_added_mass_damping(&read("ssmlp.1")).unwrap();
    // The infinite-frequency rows first (PER = 0, the added mass alone): A∞, which the
    // computed A(ω) approaches at the grid's top, 4 rad/s (within 25 %: the tail of ω⁻²).
    let a_inf = r.added_mass_infinite.expect("computed for the export");
    // Deep water: no zero-frequency rows (the 2-D added mass grows without bound as ω → 0).
    assert!(r.added_mass_zero.is_none() && all.iter().all(|q| q.period >= 0.0));
    let inf: Vec<_> = all.iter().take_while(|q| q.period == 0.0).collect();
    assert!(!inf.is_empty());
    for rec in &inf {
        let (i, j) = (rec.i - 1, rec.j - 1);
        let s = rho * l.powi(3 + i32::from(i >= 3) + i32::from(j >= 3));
        assert!(
            close(rec.added_mass * s, a_inf[i][j], a_inf[i][j].abs()),
            "{rec:?}"
        );
    }
    let nw = r.grid.omegas.len();
    let top = r.hydro[(nw - 1) * r.grid.headings.len()].added_mass[2][2];
    assert!(
        top / a_inf[2][2] > 0.8 && top / a_inf[2][2] < 1.25,
        "{top} vs {}",
        a_inf[2][2]
    );
    let m: Vec<_> = all.iter().filter(|q| q.period > 0.0).copied().collect();
    assert_eq!(m.len() + inf.len(), all.len(), "the limits come first");
    assert!(!m.is_empty());
    let nh = r.grid.headings.len();
    // .hst: C̄ = C/(ρ g L^k), k = 2, 3, 4; C33 is ρ g A_w of the waterline aground.
    let hst = wamit::read_hydrostatics(&read("ssmlp.hst")).unwrap();
    for rec in &hst {
        let (i, j) = (rec.i - 1, rec.j - 1);
        let s = rho * g * l.powi(2 + i32::from(i >= 3) + i32::from(j >= 3));
        assert!(
            close(rec.value * s, r.restoring[i][j], r.restoring[i][j].abs()),
            "{rec:?}"
        );
    }
    let c33 = hst.iter().find(|q| q.i == 3 && q.j == 3).unwrap().value * rho * g * l * l;
    let aw = r.statics.eq.hydro.waterplane_area;
    assert!(
        (c33 / (rho * g * aw) - 1.0).abs() < 1e-6,
        "C33 {c33} vs ρ g A_w"
    );
    // The soil file: at the lowest frequency, 0.1 rad/s, the heave impedance is the static
    // stiffness the report prints (within 1 %: a0 is tiny in the wave band).
    let soil = read("ssmlp_soil.csv");
    let k33: f64 = soil
        .lines()
        .skip(1)
        .find(|l| l.starts_with("1,0.100000,3,3,"))
        .unwrap()
        .split(',')
        .nth(4)
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        (k33 / r.soil_static[0][2] - 1.0).abs() < 0.01,
        "{k33} vs {}",
        r.soil_static[0][2]
    );
    assert!(soil
        .lines()
        .next()
        .unwrap()
        .starts_with("contact,omega rad/s,i,j,"));
    for rec in &m {
        let io = r
            .grid
            .omegas
            .iter()
            .position(|w| (2.0 * std::f64::consts::PI / w - rec.period).abs() < 1e-5 * rec.period)
            .unwrap();
        let w = r.grid.omegas[io];
        let h = &r.hydro[io * nh];
        let (i, j) = (rec.i - 1, rec.j - 1);
        let k = 3 + i32::from(i >= 3) + i32::from(j >= 3);
        let s = rho * l.powi(k);
        let amax = (0..6).map(|q| h.added_mass[q][q].abs()).fold(0.0, f64::max) / s;
        assert!(
            close(
                rec.added_mass * s,
                h.added_mass[i][j],
                h.added_mass[i][j].abs()
            ),
            "{rec:?}"
        );
        assert!(
            close(rec.damping * s * w, h.damping[i][j], h.damping[i][j].abs()),
            "{rec:?}"
        );
        assert!(amax > 0.0);
    }
    // Heave added mass of the barge is of the order of its displacement: Ā33 L³ ρ vs ρ∇.
    // At ω = 1 rad/s (the 2-D heave added mass grows without bound as ω → 0).
    let two_pi = 2.0 * std::f64::consts::PI;
    let a33 = m
        .iter()
        .find(|q| q.i == 3 && q.j == 3 && (q.period - two_pi).abs() < 1e-4)
        .unwrap()
        .added_mass;
    let vol = r.statics.eq.hydro.volume;
    // The bow's stations rest on the shelf and are solved at the smallest keel gap
    // d = 0.05 T, whose squeeze film adds about 2ρb³/(3d) per metre over the shelf's 10 ft
    // (docs/finite-depth.md §4): allowed on top of the open-water bound.
    let b = 0.5 * case.ship.hull.max_breadth();
    let d = 0.05 * r.statics.eq.hydro.draft_fwd;
    let squeeze = 2.0 * b.powi(3) / (3.0 * d) * ssmlp_core::units::ft_to_m(10.0);
    let a = a33 * l.powi(3);
    assert!(
        a > 0.2 * vol && a < 5.0 * vol + 2.0 * squeeze,
        "{a} vs {vol}, {squeeze}"
    );

    // .3 and .4: values, modulus and phase agree with the library and with each other.
    for (file, is_force) in [("ssmlp.3", true), ("ssmlp.4", false)] {
        let recs = wamit::read_complex(&read(file)).unwrap();
        assert_eq!(recs.len(), r.grid.len() * 6, "{file}");
        for (n, rec) in recs.iter().enumerate() {
            let (idx, mode) = (n / 6, rec.mode - 1);
            let (io, ih) = (idx / nh, idx % nh);
            assert!((rec.beta_deg - r.grid.headings[ih].to_degrees()).abs() < 1e-3);
            assert!(
                (rec.period - 2.0 * std::f64::consts::PI / r.grid.omegas[io]).abs()
                    < 1e-5 * rec.period
            );
            let (z, scale) = if is_force {
                (
                    r.hydro[idx].exciting[mode],
                    rho * g * l.powi(if mode < 3 { 2 } else { 3 }),
                )
            } else {
                (
                    r.resp[idx].motion[mode],
                    if mode < 3 { 1.0 } else { 1.0 / l },
                )
            };
            let back = rec.value * scale;
            assert!(
                (back - z).norm() <= 2e-6 * z.norm().max(1e-300) + 1e-300,
                "{file} {rec:?} vs {z}"
            );
            assert!((rec.modulus - rec.value.norm()).abs() <= 1e-6 * rec.modulus.max(1e-30));
            if rec.modulus > 1e-8 {
                let dphi = (rec.phase_deg - rec.value.arg().to_degrees() + 540.0) % 360.0 - 180.0;
                assert!(dphi.abs() < 1e-3, "{file} {rec:?}");
            }
        }
    }
    assert!(read("wamit_conventions.txt").contains("ULEN = 10"));
}

/// The box barge's offsets written out as stations, in a CSV and inline.
#[test]
fn offsets_from_csv_and_inline_equal_the_box() {
    let dir = scratch("offsets");
    let boxed = Case::from_str(&coarse_barge(), "box.toml", &dir).unwrap();
    let h = &boxed.ship.hull;
    let mut csv = String::from("# x ft, z ft, y ft (half-breadth)\nx,z,y\n");
    let mut inline = String::new();
    for i in 0..h.n_stations as usize {
        let np = h.n_points[i] as usize;
        let ft = |v: f64| format!("{:.17}", v / FOOT_M);
        inline.push_str(&format!(
            "[[hull.station]]\nx = {}\nz = [{}]\ny = [{}]\n",
            ft(h.x[i]),
            (0..np)
                .map(|j| ft(h.z[i][j]))
                .collect::<Vec<_>>()
                .join(", "),
            (0..np)
                .map(|j| ft(h.y[i][j]))
                .collect::<Vec<_>>()
                .join(", ")
        ));
        for j in 0..np {
            csv.push_str(&format!(
                "{},{},{}\n",
                ft(h.x[i]),
                ft(h.z[i][j]),
                ft(h.y[i][j])
            ));
        }
    }
    std::fs::write(dir.join("offsets.csv"), &csv).unwrap();
    let base = coarse_barge();
    let (a, b) = (
        base.find("[hull]\n").unwrap() + 7,
        base.find("\n[loading]").unwrap(),
    );
    let hull_block = &base[a..b];
    assert!(hull_block.contains("type = \"box\""));
    let stations = "type = \"stations\"\nx_ap = -88.575\nx_fp = 88.575\ndepth = 13.153\n";
    let from_csv = base.replacen(
        hull_block,
        &format!("{stations}offsets_csv = \"offsets.csv\"\n"),
        1,
    );
    // Inline stations are tables after [hull]; they go at the end of the [hull] block.
    let with_inline = base
        .replacen(hull_block, stations, 1)
        .replace("\n[loading]", &format!("\n{inline}\n[loading]"));
    for (name, toml) in [("csv", from_csv), ("inline", with_inline)] {
        let c = Case::from_str(&toml, name, &dir).unwrap_or_else(|e| panic!("{name}: {e}"));
        let g = &c.ship.hull;
        assert_eq!(g.n_stations, h.n_stations, "{name}");
        for i in 0..h.n_stations as usize {
            assert!((g.x[i] - h.x[i]).abs() < 1e-12, "{name}");
            for j in 0..h.n_points[i] as usize {
                assert!(
                    (g.z[i][j] - h.z[i][j]).abs() < 1e-12 && (g.y[i][j] - h.y[i][j]).abs() < 1e-12
                );
            }
        }
        // The record names every file read: the case, then the CSV with its own hash.
        let read: Vec<&str> = c.sources.iter().map(|s| s.file.as_str()).collect();
        let want = if name == "csv" {
            vec![name, "offsets.csv"]
        } else {
            vec![name]
        };
        assert_eq!(read, want);
        assert_eq!(c.sources[0].bytes, toml.len());
        if let Some(s) = c.sources.get(1) {
            assert_eq!(s.sha256, sha256_of(&dir.join("offsets.csv")));
        }
        let a = ssmlp::analysis::statics(&boxed).unwrap();
        let b = ssmlp::analysis::statics(&c).unwrap();
        assert!(
            (a.eq.reaction - b.eq.reaction).abs() < 1e-6 * a.eq.reaction,
            "{name}"
        );
    }
    // A CSV row that is not a number names the CSV file, its line and the column.
    std::fs::write(
        dir.join("offsets.csv"),
        csv.replace(",0.00000000000000000,", ",nought,"),
    )
    .unwrap();
    let toml = base.replacen(
        hull_block,
        &format!("{stations}offsets_csv = \"offsets.csv\"\n"),
        1,
    );
    let e = Case::from_str(&toml, "case.toml", &dir).unwrap_err();
    assert!(
        e.file.ends_with("offsets.csv") && e.line > 2 && e.field.contains("column z"),
        "{e}"
    );
}

/// The same barge in SI gives the same physics: units are conversions at the edge.
#[test]
fn si_units_give_the_us_results() {
    let us = Case::from_str(&coarse_barge(), "us.toml", root()).unwrap();
    let f = FOOT_M;
    let lt = ssmlp_core::units::LONG_TON_MASS_KG / 1000.0;
    let mut si = coarse_barge().replace("system = \"us\"", "system = \"si\"");
    for key in [
        "length",
        "breadth",
        "depth",
        "draft_aft",
        "draft_fwd",
        "kg",
        "roll_gyradius",
        "x_start",
        "x_end",
        "contact_breadth",
        "embedment",
        "moment_axis",
        "hs",
        "hs_max",
        "x",
        "ulen",
        "tide_from",
        "tide_to",
        "tide_step",
    ] {
        si = si
            .lines()
            .map(|line| {
                let t = line.trim_start();
                match t.strip_prefix(&format!("{key} = ")) {
                    Some(rest) => {
                        let v: String = rest.chars().take_while(|c| !c.is_whitespace()).collect();
                        match v.parse::<f64>() {
                            Ok(n) => line.replacen(&v, &format!("{}", n * f), 1),
                            Err(_) => line.to_string(),
                        }
                    }
                    None => line.to_string(),
                }
            })
            .collect::<Vec<_>>()
            .join("\n");
    }
    si = si
        .replace("water_density = 0.02856633", "water_density = 1.025")
        .replace("gravity = 32.1740486", "gravity = 9.80665")
        .replace("mass = 50.0 ", &format!("mass = {} ", 50.0 * lt))
        .replace("mass = 50.0\n", &format!("mass = {}\n", 50.0 * lt))
        .replace(
            "hs_table = [1, 2, 3, 4, 5, 6, 7]",
            &format!(
                "hs_table = [{}]",
                (1..=7)
                    .map(|i| format!("{}", i as f64 * f))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        );
    let si = Case::from_str(&si, "si.toml", root()).unwrap();
    let a = ssmlp::analysis::statics(&us).unwrap();
    let b = ssmlp::analysis::statics(&si).unwrap();
    // The US density is given to 7 digits: 1e-6 relative of W.
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs().max(1e-30);
    assert!(
        rel(a.eq.reaction, b.eq.reaction) < 2e-5,
        "{} {}",
        a.eq.reaction,
        b.eq.reaction
    );
    assert!(rel(a.still.max_moment(), b.still.max_moment()) < 2e-5);
    assert!(rel(a.lighten[0].change_n, b.lighten[0].change_n) < 2e-5);
    assert_eq!(us.waves.grid, si.waves.grid);
    // The report prints the same reaction in each system's unit.
    let ra = ssmlp::analysis::run(&us).unwrap();
    let rb = ssmlp::analysis::run(&si).unwrap();
    let ta = ssmlp::report::report(&us, &ra);
    let tb = ssmlp::report::report(&si, &rb);
    let r_lt = number_after(&ta, "ground reaction R =");
    let r_kn = number_after(&tb, "ground reaction R =");
    assert!(
        (r_lt * LONG_TON_FORCE_N / 1e3 - r_kn).abs() < 0.2,
        "{r_lt} LT vs {r_kn} kN"
    );
    assert!(tb.contains("MN·m") && ta.contains("LT·ft"));
}

#[test]
fn tanker_sweep_and_tide() {
    let dir = scratch("tanker");
    let toml = std::fs::read_to_string(root().join("cases/tanker.toml"))
        .unwrap()
        .replace("omega_step = 0.02", "omega_step = 0.1")
        .replace("omega_count = 146", "omega_count = 30")
        // 1 m is exactly the refloat rise of this pinnacle: 1.5 m is clearly afloat.
        .replace("tides = [0, 1.0]", "tides = [0, 1.5]");
    std::fs::write(dir.join("tanker.toml"), &toml).unwrap();
    let out = ssmlp(&["sweep", "tanker.toml", "--out", "out"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let case = Case::load(&dir.join("tanker.toml")).unwrap();
    let n = ssmlp::sweep::count(&case);
    assert_eq!(n, 2 * 4 * 2 * 2);
    let csv = std::fs::read_to_string(dir.join("out/sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), n + 1);
    // The summary plot has a panel for every heading at every tide (2 × 2), says where she
    // floats (tide +1.5 m), and rings the conditions the sweep's lift-off column flags.
    let plot = std::fs::read_to_string(dir.join("out/sweep_summary.svg")).unwrap();
    for (heading, tide) in [(0, "+0.00"), (90, "+0.00"), (0, "+1.50"), (90, "+1.50")] {
        let plain = format!("{heading}°, \"one-parameter Hs 3 m\", tide {tide} m");
        let escaped = plain.replace('"', "&quot;");
        assert!(plot.contains(&escaped) || plot.contains(&plain), "{plain}");
    }
    assert!(plot.contains("afloat at this tide"));
    let lifting = csv.lines().skip(1).filter(|l| l.ends_with(",yes")).count();
    assert!(lifting > 0 && csv.lines().next().unwrap().ends_with(",lifts off"));
    assert_eq!(
        plot.matches("<circle").count(),
        lifting,
        "one ring per lifting condition"
    );
    // The sweep row of the case's own condition (tide 0, clay, 1 m, 0°) equals `run`'s.
    let r = ssmlp::analysis::run(&case).unwrap();
    // On one pinnacle the RAO plot adds sway and yaw, each panel as tall as before.
    let (_, raos) = ssmlp::plots::raos(&case, &r).unwrap();
    assert!(
        raos.contains("sway m/m") && raos.contains("yaw deg/m"),
        "no sway or yaw panel"
    );
    assert!(raos.contains(&format!("height=\"{}\"", ssmlp::plots::SIZE.1 * 5 / 3)));
    let run_total = r
        .seas
        .iter()
        .find(|s| s.sea == 0 && s.heading == 0)
        .unwrap()
        .moment
        .max_total
        / 1e6;
    let row = csv
        .lines()
        .find(|l| l.starts_with("0.0000,clay,1.0000,0.0,"))
        .unwrap();
    let cells: Vec<&str> = row.split(',').collect();
    let sweep_total: f64 = cells[10].parse().unwrap();
    assert!(
        (sweep_total - run_total).abs() <= 1e-6 * run_total.abs(),
        "{sweep_total} vs {run_total}"
    );
    // Afloat at +1 m: the rise of 1 m is exactly the refloat level of a pinnacle.
    assert!(csv
        .lines()
        .any(|l| l.starts_with("1.5000,") && l.contains(",afloat,")));

    let out = ssmlp(&["tide", "tanker.toml", "--out", "tide"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let t = text(&out.stdout);
    // The paper's tanker: R 11 449 kN at 1 m (ours 11 138 kN, the parametric hull, within 3 %).
    let r0 = number_after(&t, "at tide 0: R");
    assert!((r0 - r.statics.eq.reaction / 1e3).abs() < 0.01);
    assert!((r0 / 11449.0 - 1.0).abs() < 0.03);
    assert!((number_after(&t, "the water must rise") - 1.0).abs() < 1e-3);
    // 2000 t off the forepeak is more than the reaction: that option floats her.
    assert!(
        t.lines()
            .any(|l| l.contains("2000 t from the forepeak tanks") && l.contains(" afloat ")),
        "{t}"
    );
    let tcsv = std::fs::read_to_string(dir.join("tide/r_vs_tide.csv")).unwrap();
    assert_eq!(tcsv.lines().count(), case.salvage.tides_m.len() + 1);
    // A pinnacle holds the keel there: R falls linearly with the tide, by the same step.
    let rs: Vec<f64> = tcsv
        .lines()
        .skip(1)
        .filter(|l| l.contains("aground"))
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    let d: Vec<f64> = rs.windows(2).map(|w| w[0] - w[1]).collect();
    assert!(
        d.len() >= 4 && d.iter().all(|x| (x - d[0]).abs() < 0.02),
        "{d:?}"
    );
}

/// Strength along the length (statics.md §4.1). With the rule's distribution, the allowable
/// at each station is the midship design value times UR S11's factor (0 at the ends, 1 from
/// 0.4 L to 0.65 L), so no station's allowable exceeds the midship value and the Hs at which
/// one is reached is at most the paper's midship crossing. With a table holding the midship
/// design values at both ends, every station carries exactly those values, and the Hs at
/// which the moment reaches them is the paper's crossing.
#[test]
fn allowables_along_the_length_meet_the_midship_check_where_they_are_the_same() {
    let case = Case::from_str(&coarse_barge(), "a.toml", root()).unwrap();
    let r = ssmlp::analysis::run(&case).unwrap();
    let (sag, hog) = r.design;
    let h = &case.ship.hull;
    let (x_ap, l) = (h.x[0], h.lpp());
    for (k, &x) in h.stations().iter().enumerate() {
        let xi = (x - x_ap) / l;
        let f = if xi <= 0.4 {
            xi / 0.4
        } else if xi <= 0.65 {
            1.0
        } else {
            (1.0 - xi) / 0.35
        };
        let (pos, neg) = r.allowables.sides(ssmlp::pipeline::VerticalLoad::Moment, k);
        assert!(
            (pos - hog.abs() * f).abs() <= 1e-9 * hog.abs(),
            "station {k}"
        );
        assert!(
            (neg - sag.abs() * f).abs() <= 1e-9 * sag.abs(),
            "station {k}"
        );
    }
    for (ih, (along, midship)) in r.strength_hs.iter().zip(&r.crossing).enumerate() {
        let (Some((_, a)), Some((_, m))) = (along[0], midship) else {
            panic!("heading {ih}: {along:?} {midship:?}");
        };
        assert!(
            a <= *m,
            "heading {ih}: {a} m along the length, {m} m midship"
        );
    }
    // The midship values as a table: both checks are one.
    let u = ssmlp_core::units::LONG_TON_FOOT_NM;
    let q = 1.0e6 / ssmlp_core::units::LONG_TON_FORCE_N;
    let table = format!(
        "[[design.allowable]]\nx = -88.575\nmoment_hog = {h}\nmoment_sag = {s}\nshear = {q}\n\
         [[design.allowable]]\nx = 88.575\nmoment_hog = {h}\nmoment_sag = {s}\nshear = {q}\n\n[salvage]",
        h = hog.abs() / u,
        s = sag.abs() / u,
    );
    let with_table = coarse_barge().replacen("[salvage]", &table, 1);
    let t = Case::from_str(&with_table, "t.toml", root()).unwrap();
    assert_eq!(t.design.allowables.len(), 2);
    let rt = ssmlp::analysis::run(&t).unwrap();
    assert_eq!(
        rt.allowables.source,
        ssmlp::strength::AllowableSource::Table
    );
    for (ih, (along, midship)) in rt.strength_hs.iter().zip(&rt.crossing).enumerate() {
        let (Some((ka, a)), Some((km, m))) = (along[0], midship) else {
            panic!("heading {ih}: {along:?} {midship:?}");
        };
        // 1e-6: the bisection's tolerance (the two sides are searched in another order).
        assert!(
            ka == *km && (a - m).abs() <= 1e-6 * m,
            "heading {ih}: {a} vs {m}"
        );
    }
    // The worst station of each sea is its largest total over its allowable, and the report
    // and strength.csv carry the table: 1 MN of shear everywhere.
    for sr in &rt.seas {
        let c = sr.checks[0].unwrap();
        assert!((c.ratio - c.total.abs() / c.allowable).abs() < 1e-12);
        let worst_total = sr.moment.max_total;
        let side = if worst_total < 0.0 {
            sag.abs()
        } else {
            hog.abs()
        };
        assert!((c.ratio - worst_total.abs() / side).abs() < 1e-9, "{c:?}");
        assert!((sr.checks[1].unwrap().allowable - 1.0e6).abs() < 1e-3);
    }
    let (name, csv) = ssmlp::strength::table(&t, &rt).unwrap();
    assert_eq!(name, "strength.csv");
    let csv = String::from_utf8(csv).unwrap();
    assert_eq!(csv.lines().count(), h.stations().len() + 1);
    let last: Vec<f64> = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|c| c.parse().unwrap())
        .collect();
    assert!((last[9] - q).abs() < 1e-3 * q, "{last:?}");
    // A table out of order names the row.
    let bad = with_table.replacen("x = 88.575\nmoment_hog", "x = -90.0\nmoment_hog", 1);
    let e = Case::from_str(&bad, "bad.toml", root()).unwrap_err();
    assert_eq!(e.field, "design.allowable[1].x", "{e}");
}

/// In water of finite depth the added mass has a limit as ω → 0, and `ssmlp.1` carries it
/// (PER = −1): the tanker in 14 m of water (h/T ≈ 1.35). The limit the program writes is the
/// added mass at a still lower frequency, ω = 2·10⁻⁴ √(g/h), to 0.5 % of the diagonal scale.
#[test]
fn finite_depth_exports_the_zero_frequency_limit() {
    let toml = std::fs::read_to_string(root().join("cases/tanker.toml"))
        .unwrap()
        .replace("omega_step = 0.02", "omega_step = 0.25")
        .replace("omega_count = 146", "omega_count = 8")
        .replacen("[hull]", "[environment]\nwater_depth = 14.0\n\n[hull]", 1);
    let case = Case::from_str(&toml, "deep.toml", root()).unwrap();
    let r = ssmlp::analysis::run(&case).unwrap();
    let zero = r.added_mass_zero.expect("the limit exists in finite depth");
    let g =
        ssmlp::analysis::grounded_parts(&case, r.statics.eq, case.soil.soil, case.soil.embedment_m);
    let cond = ssmlp::analysis::condition(&case, &g).unwrap();
    let w = 2e-4 * (case.ship.env.gravity_m_s2 / 14.0).sqrt();
    let grid = ssmlp::pipeline::Grid {
        omegas: vec![w],
        headings: vec![0.0],
    };
    let low = ssmlp::pipeline::hydrodynamics(&cond, &grid).unwrap();
    let a = &low.cases[0].added_mass;
    for i in 0..6 {
        for j in 0..6 {
            let scale = (a[i][i].abs() * a[j][j].abs()).sqrt();
            assert!(
                (zero[i][j] - a[i][j]).abs() <= 5e-3 * scale,
                "{i}{j}: {} vs {}",
                zero[i][j],
                a[i][j]
            );
        }
    }
    let sc = wamit::Scales {
        rho: case.ship.env.water_density_kg_m3,
        g: case.ship.env.gravity_m_s2,
        ulen: 1.0,
    };
    let text = wamit::added_mass_damping(&r.grid, &r.hydro, [Some(&zero), None], &sc);
    let recs = wamit::read_added_mass_damping(&text).unwrap();
    let a33 = recs
        .iter()
        .find(|q| q.period == -1.0 && q.i == 3 && q.j == 3)
        .unwrap();
    assert!((a33.added_mass * sc.rho - zero[2][2]).abs() < 1e-6 * zero[2][2]);
    assert!(
        recs.iter().take_while(|q| q.period < 0.0).count() > 0,
        "the limits come first"
    );
    // The report's inputs say the water is 14 m deep, not deep (and the deep case says deep);
    // its warnings are the analysis's, each rendered on its own line.
    let report = ssmlp::report::report(&case, &r);
    assert!(!r.warnings.is_empty());
    for w in &r.warnings {
        assert!(report.contains(&format!("\nwarning: {w}\n")), "{w:?}");
    }
    let water = report.lines().find(|l| l.starts_with("water ")).unwrap();
    assert!(water.ends_with(", depth 14.000 m"), "{water}");
    let deep = Case::from_str(
        &toml.replace("water_depth = 14.0", "water_depth = 0"),
        "deep.toml",
        root(),
    )
    .unwrap();
    let rd = ssmlp::analysis::run(&deep).unwrap();
    let report = ssmlp::report::report(&deep, &rd);
    let water = report.lines().find(|l| l.starts_with("water ")).unwrap();
    assert!(water.ends_with(", deep"), "{water}");
}

/// Drafts read at marks away from the perpendiculars (docs: cases/README.md): carried along
/// a straight keel to the perpendiculars, they are the same observation. The barge's 10.60 /
/// 5.70 ft at the perpendiculars (x −88.575 and +88.575 ft) read at marks at −80 and +70 ft.
#[test]
fn drafts_at_marks_are_the_drafts_at_the_perpendiculars() {
    let base = coarse_barge();
    let at = |x: f64| 10.60 + (5.70 - 10.60) * (x + 88.575) / 177.15;
    let marks = base.replace(
        "draft_aft = 10.60             # ft, observed aground (Table 2 row 3)\ndraft_fwd = 5.70",
        &format!(
            "draft_aft = {}\ndraft_fwd = {}\ndraft_aft_x = -80.0\ndraft_fwd_x = 70.0",
            at(-80.0),
            at(70.0)
        ),
    );
    assert_ne!(marks, base, "the observation was not replaced");
    let a = ssmlp::analysis::statics(&Case::from_str(&base, "a.toml", root()).unwrap()).unwrap();
    let c = Case::from_str(&marks, "m.toml", root()).unwrap();
    assert!(
        c.observation_text
            .contains("at the aft mark (x -80.000 ft)"),
        "{}",
        c.observation_text
    );
    let b = ssmlp::analysis::statics(&c).unwrap();
    assert!((a.eq.reaction - b.eq.reaction).abs() < 1e-9 * a.eq.reaction);
    // One mark alone is refused by name.
    let one = marks.replace("\ndraft_fwd_x = 70.0", "");
    assert_ne!(one, marks);
    let Err(e) = Case::from_str(&one, "one.toml", root()) else {
        panic!("one mark alone was taken");
    };
    assert_eq!(e.field, "grounding.observed.draft_fwd_x", "{e}");
}

/// The physics do not depend on where R is: `reference = "cog"` gives the same motions of G,
/// the same ground forces and the same sectional loads as the default R above the reaction.
#[test]
fn reference_point_does_not_change_the_results() {
    let a = Case::from_str(&coarse_barge(), "a.toml", root()).unwrap();
    let b = Case::from_str(
        &coarse_barge().replace("reference = \"reaction\"", "reference = \"cog\""),
        "b.toml",
        root(),
    )
    .unwrap();
    let ra = ssmlp::analysis::run(&a).unwrap();
    let rb = ssmlp::analysis::run(&b).unwrap();
    assert!(
        (ra.reference.0 - rb.reference.0).abs() > 10.0,
        "R did not move"
    );
    // The wave's phase is referred to R: moving R from x_a to x_b multiplies every complex
    // amplitude by e^{−ik(x_a − x_b)cos μ} and leaves every amplitude as it was.
    let g = a.ship.env.gravity_m_s2;
    let shift = |i: usize| {
        let (io, ih) = (
            i / a.waves.grid.headings.len(),
            i % a.waves.grid.headings.len(),
        );
        let k = a.waves.grid.omegas[io].powi(2) / g;
        num_complex::Complex64::from_polar(
            1.0,
            -k * (ra.reference.0 - rb.reference.0) * a.waves.grid.headings[ih].cos(),
        )
    };
    let scale = ra
        .at_cog
        .iter()
        .flat_map(|v| v.iter())
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    for (i, (x, y)) in ra.at_cog.iter().zip(&rb.at_cog).enumerate() {
        for k in 0..6 {
            assert!(
                (x[k] * shift(i) - y[k]).norm() < 1e-7 * scale,
                "{i} {k}: {} vs {}",
                x[k],
                y[k]
            );
        }
    }
    let fz = |r: &ssmlp::analysis::Results| {
        r.resp
            .iter()
            .map(|q| q.contact_force[0][2])
            .collect::<Vec<_>>()
    };
    let fmax = fz(&ra).iter().map(|z| z.norm()).fold(0.0, f64::max);
    for (i, (x, y)) in fz(&ra).iter().zip(fz(&rb)).enumerate() {
        assert!((x * shift(i) - y).norm() < 1e-7 * fmax);
    }
    let mmax = ra
        .loads
        .iter()
        .flat_map(|l| l.vertical_moment.iter())
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    for (i, (x, y)) in ra.loads.iter().zip(&rb.loads).enumerate() {
        for k in 0..x.n as usize {
            assert!((x.vertical_moment[k] * shift(i) - y.vertical_moment[k]).norm() < 1e-7 * mmax);
        }
    }
    // The design crossing the report prints is the same.
    assert_eq!(ra.crossing.len(), rb.crossing.len());
    for (x, y) in ra.crossing.iter().zip(&rb.crossing) {
        let (x, y) = (x.unwrap(), y.unwrap());
        assert_eq!(x.0, y.0);
        assert!((x.1 - y.1).abs() < 1e-5 * x.1);
    }
}

/// No `[grounding]`: free floating, same code path; in long beam waves the barge heaves with
/// the water (heave RAO → 1) and the report says there is no contact.
#[test]
fn free_floating_case() {
    let dir = scratch("floating");
    let base = coarse_barge();
    // Drop [grounding], [soil] and [salvage]: afloat there is no contact and nothing to free.
    let cut = |t: &str, from: &str, to: &str| {
        let (a, b) = (t.find(from).unwrap(), t.find(to).unwrap());
        format!("{}{}", &t[..a], &t[b..])
    };
    let toml = cut(
        &cut(&base, "[grounding]", "[waves]"),
        "[salvage]",
        "[sweep]",
    )
    .replace("omega_from = 0.1 ", "omega_from = 0.05 ");
    // No contact, so nothing to sweep over soils and embedments either.
    let toml: String = toml
        .lines()
        .filter(|l| !l.starts_with("soils =") && !l.starts_with("embedments ="))
        .map(|l| format!("{l}\n"))
        .collect();
    // Each of those tables or axes in a free-floating case is refused, naming it.
    for (edit, field) in [
        (
            toml.replace("[waves]", "[soil]\npreset = \"sand\"\n\n[waves]"),
            "soil",
        ),
        (
            toml.replace("[sweep]", "[salvage]\nbottom = \"rock\"\n\n[sweep]"),
            "salvage",
        ),
        (
            toml.replace("[sweep]", "[sweep]\nsoils = [\"clay\"]"),
            "sweep.soils",
        ),
    ] {
        let e = Case::from_str(&edit, "free.toml", &dir).unwrap_err();
        assert!(e.field == field && e.message.contains("no contact"), "{e}");
    }
    std::fs::write(dir.join("free.toml"), &toml).unwrap();
    let out = ssmlp(&["run", "free.toml", "--out", "out", "-q"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let report = std::fs::read_to_string(dir.join("out/report.txt")).unwrap();
    assert!(report.contains("grounding       none: free floating"));
    assert!(report.contains("none: the ship floats free"));
    let case = Case::load(&dir.join("free.toml")).unwrap();
    let r = ssmlp::analysis::run(&case).unwrap();
    assert!(r.contacts.is_empty() && r.statics.eq.reaction == 0.0);
    let ih = case
        .waves
        .grid
        .headings
        .iter()
        .position(|h| (h.to_degrees() - 90.0).abs() < 1e-9)
        .unwrap();
    // At ω = 0.05 rad/s the wave is 25 km long on a 54 m barge: heave RAO 1 within 1 %.
    let heave = r.at_cog[case.waves.grid.index(0, ih)][2].norm();
    assert!((heave - 1.0).abs() < 0.01, "{heave}");
    // A free barge in still water carries its own weight: still-water moment ≈ 0.
    assert!(r.statics.still.max_moment().abs() < 1e-6 * r.statics.eq.weight * case.ship.hull.lpp());
    // Its sweep has one condition per heading and sea, none per soil or embedment.
    let out = ssmlp(&["sweep", "free.toml", "--out", "sw"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let csv = std::fs::read_to_string(dir.join("sw/sweep.csv")).unwrap();
    assert_eq!(
        csv.lines().count(),
        1 + case.sweep.headings_rad.len() * case.sweep.seas.len()
    );
    assert!(csv
        .lines()
        .skip(1)
        .all(|l| l.contains(",none (afloat),") && l.contains(",afloat,")));
    // `tide` needs a grounding: refused with exit code 1.
    let out = ssmlp(&["tide", "free.toml", "--out", "t"], &dir);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("no [grounding]"));
}

/// Two pinnacles, loading by items: the lever rule splits R between the two contacts, and
/// the report gives each contact its share and its own dynamic force.
#[test]
fn two_pinnacles_with_items() {
    let base = coarse_barge();
    let (a, b) = (
        base.find("[loading]").unwrap(),
        base.find("[soil]").unwrap(),
    );
    let middle = r#"[loading]
weight = "items"
kg = 6.58
roll_gyradius = 20.671
[[loading.item]]
name = "hull and cargo"
mass = 2686.0
x_start = -88.575
x_end = 88.575
[[loading.item]]
name = "deck cargo forward"
mass = 150.0
x_start = 40.0
x_end = 80.0

[grounding]
scenario = "two-pinnacles"
x1 = -60.0
x2 = 70.0
contact_breadth = 20.0
[grounding.observed]
depth_first = 9.0
depth_second = 9.0

"#;
    let toml = format!("{}{}{}", &base[..a], middle, &base[b..]);
    let case = Case::from_str(&toml, "two.toml", root()).unwrap_or_else(|e| panic!("{e}"));
    let r = ssmlp::analysis::run(&case).unwrap();
    assert_eq!(r.contacts.len(), 2);
    let shares: f64 = r.contacts.iter().map(|c| c.static_reaction_n).sum();
    assert!((shares - r.statics.eq.reaction).abs() < 1e-9 * r.statics.eq.reaction);
    // Lever rule: R1 (x2 − x1) = R (x2 − x_R).
    let (x1, x2) = (ft_to_m(-60.0), ft_to_m(70.0));
    let r1 = r.contacts[0].static_reaction_n;
    assert!(
        (r1 * (x2 - x1) - r.statics.eq.reaction * (x2 - r.statics.eq.reaction_x)).abs()
            < 1e-6 * r.statics.eq.reaction * (x2 - x1)
    );
    let report = ssmlp::report::report(&case, &r);
    assert!(report.contains("two pinnacles at x -60.000 and 70.000 ft"));
    assert!(report.contains("contact 2") && report.contains("ground force, contact 2"));
    assert!(report.contains("item \"deck cargo forward\": 150.00 LT"));
    assert!(ssmlp::tables::ground_raos(&case, &r).unwrap().1.len() > 1000);
}

/// One pinnacle seen through drafts: the drafts alone put the reaction's centre off the
/// pinnacle (a point contact cannot hold that state), so the analysis re-solves on the
/// contact and every section uses that one state: the report's R is the tide table's row at
/// tide 0, a lightering over the pinnacle changes R by exactly the weight removed (the
/// moment balance about the pinnacle is untouched), and the sweep's tide-0 rows carry the
/// same R. The report says which state it used and what the drafts alone gave.
#[test]
fn one_pinnacle_from_drafts_uses_one_equilibrium_everywhere() {
    let dir = scratch("pinnacle-drafts");
    // The on-contact drafts of the tanker at 1 m rise are aft 10.971 m, fwd 9.275 m; 3 cm
    // more by the head moves the drafts' own centre of reaction off the pinnacle.
    let toml = std::fs::read_to_string(root().join("cases/tanker.toml"))
        .unwrap()
        .replace("omega_step = 0.02", "omega_step = 0.25")
        .replace("omega_count = 146", "omega_count = 12")
        .replace(
            "rise = 1.0                     # m: keel at the contact raised 1 m above its free-floating height",
            "draft_aft = 10.96\ndraft_fwd = 9.30",
        )
        .replace(
            "name = \"500 t from the forepeak tanks\"\nmass = 500.0                   # t\nx = 80.0",
            "name = \"300 t over the pinnacle\"\nmass = 300.0\nx = 85.725",
        )
        .replace("embedments = [0, 1, 2, 3]", "embedments = [1]")
        .replace("tides = [0, 1.0]", "tides = [0, 0.25]");
    std::fs::write(dir.join("case.toml"), &toml).unwrap();
    let out = ssmlp(&["run", "case.toml", "--out", "out"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let report = std::fs::read_to_string(dir.join("out/report.txt")).unwrap();
    assert!(
        report.contains("basis           re-solved on the contact"),
        "{report}"
    );
    let observed_r = number_after(&report, "because the observed drafts alone put R");
    let r = number_after(&report, "ground reaction R =");
    assert!(
        (observed_r - r).abs() > 1.0,
        "{observed_r} vs {r}: not a test"
    );
    // The report says how to give the re-solved state directly: as the keel's rise at the
    // pinnacle or as the depth over it. Either, run again, gives the same reaction.
    for key in ["rise = ", "depth_first = "] {
        let v = number_after(
            &report,
            &format!("write {key}").replace("write depth", "or depth"),
        );
        let again = toml.replace("draft_aft = 10.96\ndraft_fwd = 9.30", &format!("{key}{v}"));
        let c = Case::from_str(&again, "again.toml", &dir).unwrap();
        let st = ssmlp::analysis::statics(&c).unwrap();
        // The 3 decimals printed: 1 mm of rise is ρ g/(1/A_w + d²/I_L) × 1 mm ≈ 11 kN.
        assert!(
            (st.eq.reaction / 1e3 - r).abs() < 20.0,
            "{key}{v}: R {} kN against {r} kN",
            st.eq.reaction / 1e3
        );
    }
    // The tide table's row at 0 is the report's R.
    let tide_r = report
        .lines()
        .skip_while(|l| !l.starts_with("tide table"))
        .find(|l| l.trim_start().starts_with("0.000 "))
        .and_then(|l| l.split_whitespace().nth(1))
        .map(|c| c.parse::<f64>().unwrap())
        .unwrap_or_else(|| panic!("no tide-0 row in\n{report}"));
    assert!((tide_r - r).abs() <= 0.01, "tide 0 {tide_r} vs report {r}");
    // 300 t over the pinnacle: R changes by exactly −300 t × g.
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/results.json")).unwrap())
            .unwrap();
    let light = &json["pull_off"]["lightering"][0];
    assert_eq!(light["name"], "300 t over the pinnacle");
    let change =
        light["reaction_after"].as_f64().unwrap() - json["pull_off"]["reaction"].as_f64().unwrap();
    let expected = -300.0 * 9.80665;
    assert!((change - expected).abs() <= 0.01, "{change} vs {expected}");
    // The sweep's tide-0 rows carry the same R.
    let out = ssmlp(&["sweep", "case.toml", "--out", "sweep"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let csv = std::fs::read_to_string(dir.join("sweep/sweep.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = header
        .iter()
        .position(|h| h.starts_with("R "))
        .unwrap_or_else(|| panic!("no reaction column in {header:?}"));
    for row in csv.lines().skip(1).filter(|l| l.starts_with("0.0000,")) {
        let v: f64 = row.split(',').nth(col).unwrap().parse().unwrap();
        assert!((v - r).abs() <= 0.01, "sweep {v} vs report {r}");
    }
}

/// Extreme finite values are typing or unit mistakes: `check` refuses each with exit 1, the
/// file, the line, the right field and the range in the case's units (feet here), before
/// any computation. The WAMIT length scale cannot be tiny either (it divides the exported
/// values: a tiny one overflows them).
#[test]
fn extreme_values_are_refused_at_check_with_file_line_field_and_units() {
    let dir = scratch("extreme");
    let good = coarse_barge();
    for (what, from, to, field) in [
        ("depth", "depth = 13.153", "depth = 1e308", "hull.depth"),
        (
            "breadth",
            "breadth = 59.06",
            "breadth = 1e308",
            "hull.breadth",
        ),
        ("KG", "kg = 6.58 ", "kg = 1e308 ", "loading.kg"),
        (
            "embedment",
            "embedment = 1.0 ",
            "embedment = 1e308 ",
            "soil.embedment",
        ),
        ("Hs", "hs = 5.0 ", "hs = 1e308 ", "sea[0].hs"),
        (
            "duration",
            "duration_hours = 3.0",
            "duration_hours = 1e308",
            "waves.duration_hours",
        ),
        (
            "lightering x",
            "x = 80.0 ",
            "x = 1e308 ",
            "salvage.lighten[0].x",
        ),
        (
            "gravity",
            "gravity = 32.1740486",
            "gravity = 1e308",
            "environment.gravity",
        ),
        (
            "metres for feet",
            "gravity = 32.1740486",
            "gravity = 9.80665",
            "environment.gravity",
        ),
        ("ulen", "ulen = 3.28084", "ulen = 1e-300", "export.ulen"),
    ] {
        assert!(good.contains(from), "{what}: {from}");
        // The line the value is on, counted in the text (not from the parser's spans).
        let line = good[..good.find(from).unwrap()].matches('\n').count() + 1;
        let name = format!("{}.toml", what.replace(' ', "_"));
        std::fs::write(dir.join(&name), good.replacen(from, to, 1)).unwrap();
        let out = ssmlp(&["check", &name], &dir);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{what}: {err}");
        assert!(
            err.contains(&format!("{name}:{line}: {field}:")),
            "{what}: {err}"
        );
        assert!(
            err.contains("ft") || err.contains("h") || what == "ulen",
            "{what}: {err}"
        );
        assert!(err.len() < 300, "{what}: a 300-digit number? {err}");
    }
}

/// A case file or offsets CSV that is a device, a FIFO or huge is refused at once, naming
/// the file; an offsets CSV that is not one (here a password file) is refused without
/// echoing more than a short cell of it.
#[test]
fn inputs_are_bounded_regular_files() {
    let dir = scratch("inputs");
    for p in ["/dev/zero", "/dev/null"] {
        let out = ssmlp(&["check", p], &dir);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{p}: {err}");
        assert!(
            err.contains(p) && err.contains("not a regular file"),
            "{err}"
        );
    }
    let fifo = dir.join("case.fifo");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let out = ssmlp(&["check", fifo.to_str().unwrap()], &dir);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("not a regular file"));
    let big = dir.join("big.toml");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(ssmlp::input::MAX_INPUT_BYTES + 1).unwrap();
    let out = ssmlp(&["check", "big.toml"], &dir);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("big.toml") && text(&out.stderr).contains("MiB limit"));
    // Offsets from a file that is not an offsets table.
    let shadow = "root:$6$abcdefghijklmnopqrstuvwxyz0123456789:19000:0:99999:7:::\n\
                  daemon:*:19000:0:99999:7:::\n";
    std::fs::write(dir.join("secret.csv"), shadow).unwrap();
    let base = coarse_barge();
    let (a, b) = (
        base.find("[hull]\n").unwrap() + 7,
        base.find("\n[loading]").unwrap(),
    );
    for csv in ["secret.csv", "/dev/zero"] {
        let case = base.replacen(
            &base[a..b],
            &format!(
                "type = \"stations\"\nx_ap = -88.575\nx_fp = 88.575\ndepth = 13.153\noffsets_csv = \"{csv}\"\n"
            ),
            1,
        );
        std::fs::write(dir.join("c.toml"), case).unwrap();
        let out = ssmlp(&["check", "c.toml"], &dir);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{csv}: {err}");
        assert!(
            !err.contains("abcdefghijklmnopqrstuvwxyz") && !err.contains("daemon"),
            "{err}"
        );
    }
    // A header row naming x, y, z in any order is read by name.
    std::fs::write(
        dir.join("bad-cell.csv"),
        "y,x,z\n9.0,-88.575,0\n9.0,-88.575,abcdefghijklmnopqrstuvwxyz0123456789\n",
    )
    .unwrap();
    let case = base.replacen(
        &base[a..b],
        "type = \"stations\"\nx_ap = -88.575\nx_fp = 88.575\ndepth = 13.153\noffsets_csv = \"bad-cell.csv\"\n",
        1,
    );
    std::fs::write(dir.join("c.toml"), case).unwrap();
    let out = ssmlp(&["check", "c.toml"], &dir);
    let err = text(&out.stderr);
    assert!(
        err.contains("bad-cell.csv:3: hull.offsets_csv column z"),
        "{err}"
    );
    assert!(
        err.contains("abcdefghijklmnopqrstuvwx…") && !err.contains("0123456789"),
        "{err}"
    );
}

/// An output folder is put in place whole: every file listed with its size and SHA-256 in
/// the manifest (and by name in the report), a re-run leaves no stale file, another run's
/// folder is replaced only with --force, and a symbolic link or a folder of somebody else's
/// files is refused without touching what it holds.
#[test]
fn output_folders_are_whole_listed_and_never_follow_links() {
    use sha2::{Digest, Sha256};
    let dir = scratch("outputs");
    std::fs::write(dir.join("c.toml"), coarse_barge()).unwrap();
    let out = ssmlp(&["run", "c.toml", "--out", "out", "-q"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let manifest = std::fs::read_to_string(dir.join("out/MANIFEST.txt")).unwrap();
    let mut listed = 0;
    for line in manifest.lines().filter(|l| !l.starts_with('#')) {
        let parts: Vec<&str> = line.split_whitespace().collect();
        let bytes = std::fs::read(dir.join("out").join(parts[2])).unwrap();
        let hash: String = Sha256::digest(&bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        assert_eq!(
            (parts[0], parts[1]),
            (hash.as_str(), bytes.len().to_string().as_str())
        );
        listed += 1;
    }
    let on_disk = std::fs::read_dir(dir.join("out")).unwrap().count();
    assert_eq!(listed + 1, on_disk, "every file but the manifest is listed");
    let report = std::fs::read_to_string(dir.join("out/report.txt")).unwrap();
    assert!(report.contains("FILES OF THIS RUN") && report.contains("motion_raos.csv"));
    // A re-run replaces the folder: a stale file from before is gone.
    std::fs::write(dir.join("out/ssmlp.9"), "stale").unwrap();
    let out = ssmlp(&["run", "c.toml", "--out", "out", "-q"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(!dir.join("out/ssmlp.9").exists());
    assert!(
        manifest.contains(&format!(
            "# run: ssmlp run {:?}",
            std::fs::canonicalize(dir.join("c.toml"))
                .unwrap()
                .to_string_lossy()
        )),
        "{manifest}"
    );
    // Another run's folder (another case file, or another command on the same case) is
    // refused without --force and left as it was; --force replaces it.
    std::fs::create_dir_all(dir.join("other")).unwrap();
    std::fs::write(dir.join("other/c.toml"), coarse_barge()).unwrap();
    let before = std::fs::read(dir.join("out/MANIFEST.txt")).unwrap();
    for args in [
        &["run", "other/c.toml", "--out", "out", "-q"][..],
        &["tide", "c.toml", "--out", "out", "-q"][..],
    ] {
        let out = ssmlp(args, &dir);
        assert_eq!(
            out.status.code(),
            Some(4),
            "{args:?}: {}",
            text(&out.stderr)
        );
        let err = text(&out.stderr);
        assert!(
            err.contains("holds the output of `ssmlp run") && err.contains("--force"),
            "{err}"
        );
        assert_eq!(std::fs::read(dir.join("out/MANIFEST.txt")).unwrap(), before);
    }
    let out = ssmlp(&["tide", "c.toml", "--out", "out", "--force", "-q"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(dir.join("out/tide.txt").exists() && !dir.join("out/report.txt").exists());
    // Somebody else's folder, and a link, are refused (exit 4), --force or not, and left as
    // they were.
    std::fs::create_dir_all(dir.join("theirs")).unwrap();
    std::fs::write(dir.join("theirs/notes.txt"), "mine").unwrap();
    for force in [&[][..], &["--force"][..]] {
        let args = [&["run", "c.toml", "--out", "theirs", "-q"][..], force].concat();
        let out = ssmlp(&args, &dir);
        assert_eq!(out.status.code(), Some(4), "{}", text(&out.stderr));
        assert!(text(&out.stderr).contains("not an ssmlp run's"));
    }
    assert_eq!(
        std::fs::read_to_string(dir.join("theirs/notes.txt")).unwrap(),
        "mine"
    );
    std::os::unix::fs::symlink(dir.join("theirs"), dir.join("link")).unwrap();
    let out = ssmlp(&["run", "c.toml", "--out", "link", "-q"], &dir);
    assert_eq!(out.status.code(), Some(4));
    assert!(text(&out.stderr).contains("symbolic link"));
    assert_eq!(std::fs::read_dir(dir.join("theirs")).unwrap().count(), 1);
    // No temporary folder is left beside the outputs.
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with('.'))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn help_gives_examples_exit_codes_and_the_built_in_case_and_every_command_is_quiet_with_q() {
    let dir = scratch("help_and_quiet");
    let help = text(&ssmlp(&["--help"], &dir).stdout);
    assert!(
        help.contains("With no command, `ssmlp` runs the built-in case"),
        "{help}"
    );
    assert!(
        help.contains("Examples:") && help.contains("ssmlp run cases/barge.toml"),
        "{help}"
    );
    for code in [
        "0  done",
        "1  the case is invalid",
        "2  bad command line",
        "3  the analysis",
        "4  the output",
    ] {
        assert!(help.contains(code), "{code} missing from {help}");
    }
    assert!(
        !help.contains("issue"),
        "internal references in --help: {help}"
    );
    // The example the help gives exists.
    assert!(root().join("cases/barge.toml").is_file());
    // -q everywhere: nothing on stdout or stderr, and the work still done.
    std::fs::write(dir.join("case.toml"), barge_toml()).unwrap();
    for args in [
        vec!["-q"],
        vec!["run", "case.toml", "--out", "r", "-q"],
        vec!["check", "case.toml", "-q"],
        vec!["tide", "case.toml", "--out", "t", "-q"],
        vec!["paper", "-q"],
    ] {
        let out = ssmlp(&args, &dir);
        assert!(out.status.success(), "{args:?}: {}", text(&out.stderr));
        assert!(
            out.stdout.is_empty() && out.stderr.is_empty(),
            "{args:?} printed {} / {}",
            text(&out.stdout),
            text(&out.stderr)
        );
    }
    assert!(dir.join("r/report.txt").is_file() && dir.join("t/tide.txt").is_file());
}

#[test]
fn a_misspelt_field_is_named_in_its_table_with_a_did_you_mean() {
    // The table header carries a comment; the error names the dotted field, not the comment,
    // and suggests the field the typing slip was meant to be.
    let dir = scratch("did_you_mean");
    let case = barge_toml().replacen("[environment]", "[environment]   # the water", 1);
    let case = case.replacen("water_density", "water_densty", 1);
    assert!(
        case.contains("water_densty"),
        "the test case has no water_density to misspell"
    );
    std::fs::write(dir.join("case.toml"), case).unwrap();
    let out = ssmlp(&["check", "case.toml"], &dir);
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(
        err.contains(": environment.water_densty: unknown field"),
        "{err}"
    );
    assert!(err.contains("did you mean `water_density`?"), "{err}");
    // A name far from every field gets no guess.
    let far = barge_toml().replacen("water_density", "colour_of_the_sea", 1);
    std::fs::write(dir.join("far.toml"), far).unwrap();
    let err = text(&ssmlp(&["check", "far.toml"], &dir).stderr);
    assert!(
        err.contains("unknown field") && !err.contains("did you mean"),
        "{err}"
    );
}

#[test]
fn an_aground_case_without_a_soil_table_says_it_took_clay() {
    // Without [soil] the contact stands on clay: the report says so instead of letting the
    // default pass for a choice.
    let dir = scratch("default_soil");
    let case = barge_toml();
    let start = case
        .find("[soil]")
        .expect("the barge case has a [soil] table");
    let end = case[start + 1..]
        .find("\n[")
        .map_or(case.len(), |i| start + 1 + i);
    let without = format!("{}{}", &case[..start], &case[end..]);
    std::fs::write(dir.join("case.toml"), without).unwrap();
    let out = ssmlp(&["run", "case.toml", "--out", "out", "-q"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let report = std::fs::read_to_string(dir.join("out/report.txt")).unwrap();
    assert!(
        report.contains("clay (the default: the case has no [soil] table)"),
        "{report}"
    );
}

/// Plausibility: a KG above the deck, the negative GM it gives, and a water depth below the
/// keel's depth are warned about at their own lines (the case still checks and runs), and the
/// run's report carries them.
#[test]
fn unusual_values_are_warned_about_at_their_lines() {
    let dir = scratch("plausible");
    let tanker = std::fs::read_to_string(root().join("cases/tanker.toml")).unwrap();
    let case = tanker
        .replace("kg = 9.144 ", "kg = 19.0 ")
        .replace("[hull]", "[environment]\nwater_depth = 9\n\n[hull]");
    std::fs::write(dir.join("case.toml"), &case).unwrap();
    let line_of = |key: &str| case.lines().position(|l| l.starts_with(key)).unwrap() + 1;
    let out = ssmlp(&["check", "case.toml"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    let kg = format!("case.toml:{}: loading.kg:", line_of("kg ="));
    let depth = format!(
        "case.toml:{}: environment.water_depth:",
        line_of("water_depth")
    );
    assert!(
        err.contains(&format!(
            "warning: {kg} 19.000 m is above the deck (15.240 m)"
        )),
        "{err}"
    );
    assert!(
        err.contains(&format!("warning: {kg} GM afloat is -")),
        "{err}"
    );
    assert!(
        err.contains(&format!(
            "warning: {depth} 9.000 m is less than the keel's depth"
        )),
        "{err}"
    );
    // The good case has none.
    std::fs::write(dir.join("good.toml"), &tanker).unwrap();
    let good = ssmlp(&["check", "good.toml"], &dir);
    assert!(good.status.success() && !text(&good.stderr).contains("warning"));
}

#[test]
fn simulate_writes_the_record_its_statistics_and_plots() {
    // The barge on 11 stations, a short record: the files, the report's sections, a CSV
    // row per 0.2 s with units in its header, lift-offs counted, none with --no-lift-off,
    // and a sea the case does not have refused with the names it has.
    let dir = scratch("simulate");
    let toml = barge_toml().replace("stations = 41 ", "stations = 11 ")
        + "\n[simulation]\ncomponents = 48\nhours = 0.05\nramp = 30\ncuts = [0, 40]\nseed = 9\n";
    std::fs::write(dir.join("case.toml"), &toml).unwrap();
    let out = ssmlp(
        &[
            "simulate",
            "case.toml",
            "--heading",
            "90",
            "--out",
            "out",
            "-q",
        ],
        &dir,
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    for f in ssmlp::simulate::FILES {
        assert!(dir.join("out").join(f).exists(), "{f} missing");
    }
    let report = std::fs::read_to_string(dir.join("out/simulation.txt")).unwrap();
    for part in [
        "THE RUN",
        "THE MODEL",
        "Ogilvie",
        "STATISTICS",
        "LIFT-OFF AND POUNDING",
        "step halving",
    ] {
        assert!(report.contains(part), "{part} not in:\n{report}");
    }
    let csv = std::fs::read_to_string(dir.join("out/timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let head = lines.next().unwrap();
    assert!(head.starts_with("time s,elevation ft,surge ft"), "{head}");
    assert!(
        head.contains("contact 1 force LT") && head.contains("moment at 35.430"),
        "{head}"
    );
    let rows = lines.count() as f64;
    let want = (0.05 * 3600.0 + 30.0) / 0.2;
    assert!(
        (rows / want - 1.0).abs() < 0.02,
        "{rows} rows, want about {want}"
    );
    let pounding = &report[report.find("LIFT-OFF AND POUNDING").unwrap()..];
    let lift_offs = number_after(pounding, "contact 1:");
    eprintln!("{lift_offs} lift-offs in {} s", 0.05 * 3600.0);
    // Hs 5 ft from the beam lifts the barge's bow off its shelf (the linear report says so).
    assert!(lift_offs > 0.0, "{report}");
    let out = ssmlp(
        &[
            "simulate",
            "case.toml",
            "--heading",
            "90",
            "--no-lift-off",
            "--out",
            "linear",
            "-q",
        ],
        &dir,
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let linear = std::fs::read_to_string(dir.join("linear/simulation.txt")).unwrap();
    assert!(linear.contains("contact 1: 0 lift-offs"), "{linear}");
    let out = ssmlp(&["simulate", "case.toml", "--sea", "calm"], &dir);
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(
        err.contains("no sea named \"calm\"") && err.contains("\"one-parameter Hs 5 ft\""),
        "{err}"
    );
    let bad = toml.replace("components = 48", "components = 0");
    std::fs::write(dir.join("bad.toml"), bad).unwrap();
    let out = ssmlp(&["check", "bad.toml"], &dir);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("simulation.components"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn the_report_leads_with_the_decisions_and_results_json_carries_them() {
    // The barge with only its Bretschneider sea (Tp fixed: every response is proportional
    // to Hs). results.json carries the summary the report leads with; its figures agree with
    // the report's own sections, and the lift-off Hs found by the search is the one linear
    // scaling gives from the sea's own dynamic ground force: Hs · R / F.
    let dir = scratch("summary");
    let full = coarse_barge();
    let start = full.find("[[sea]]\nname = \"one-parameter").unwrap();
    let end = start + 1 + full[start + 1..].find("[[sea]]").unwrap();
    let case = format!("{}{}", &full[..start], &full[end..]).replace(
        "seas = [\"one-parameter Hs 5 ft\"]",
        "seas = [\"Bretschneider Hs 5 ft Tp 6 s\"]",
    );
    assert!(
        !case.contains("spectrum = \"one-parameter\""),
        "the sea was removed"
    );
    std::fs::write(dir.join("case.toml"), case).unwrap();
    // SOURCE_DATE_EPOCH fixes the run's date (reproducible outputs).
    let out = Command::new(env!("CARGO_BIN_EXE_ssmlp"))
        .args(["run", "case.toml", "--out", "out", "-q"])
        .current_dir(&dir)
        .env("SOURCE_DATE_EPOCH", "1798070400")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let report = std::fs::read_to_string(dir.join("out/report.txt")).unwrap();
    let bytes = std::fs::read(dir.join("case.toml")).unwrap();
    assert!(
        report.contains("date:  2026-12-24 00:00:00 UTC\n"),
        "{report:.600}"
    );
    assert!(
        report.contains(&format!(
            "read:  case.toml ({} bytes, SHA-256 {})\n",
            bytes.len(),
            sha256_of(&dir.join("case.toml"))
        )),
        "{report:.800}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/results.json")).unwrap())
            .unwrap();
    assert!(
        report.find("SUMMARY: THE SALVOR'S QUESTIONS") < report.find("1. INPUTS"),
        "the summary comes first"
    );
    assert_eq!(json["units"]["force"], "LT");
    assert_eq!(json["date"], "2026-12-24 00:00:00 UTC");
    assert_eq!(
        json["sources"][0]["sha256"],
        sha256_of(&dir.join("case.toml")).as_str()
    );
    let reaction = json["pull_off"]["reaction"].as_f64().unwrap();
    assert!((reaction - number_after(&report, "ground reaction R =")).abs() < 0.01);
    let rise = json["pull_off"]["refloat_rise"].as_f64().unwrap();
    assert!((rise - number_after(&report, "the water must rise")).abs() < 1e-3);
    let lift = json["lift_off"].as_array().unwrap();
    let by_hs = json["lift_off_hs"].as_array().unwrap();
    assert_eq!(
        lift.len(),
        by_hs.len(),
        "one sea: one entry per heading and contact"
    );
    let hs_max = 60.0; // ft, [design] hs_max of the barge case
    for (l, h) in lift.iter().zip(by_hs) {
        assert_eq!(l["heading_deg"], h["heading_deg"]);
        let (r0, f) = (
            l["static_reaction"].as_f64().unwrap(),
            l["dynamic_force"].as_f64().unwrap(),
        );
        let want = 5.0 * r0 / f;
        match h["hs"].as_f64() {
            Some(hs) => assert!((hs / want - 1.0).abs() < 1e-3, "{hs} vs {want}: {h}"),
            None => assert!(want > hs_max, "{want}: {h}"),
        }
        assert_eq!(l["lifts_off"].as_bool().unwrap(), f >= r0);
    }
    assert_eq!(
        json["warnings"].as_array().unwrap().len() as f64,
        number_after(&report, "warnings        ")
    );
    // Strength along the length: each sea's worst station is its total over its allowable.
    for st in json["strength"].as_array().unwrap() {
        for load in ["moment", "shear"] {
            let c = &st[load];
            let (t, a) = (
                c["total"].as_f64().unwrap(),
                c["allowable"].as_f64().unwrap(),
            );
            let ratio = c["fraction_of_allowable"].as_f64().unwrap();
            assert!((ratio - t.abs() / a).abs() < 1e-9 * ratio, "{st}");
        }
    }
    assert!(
        report.contains("break? moment   YES") && report.contains("10. STRENGTH ALONG THE LENGTH")
    );
    // Flags in words, with the stations they concern: the three stations over the shelf
    // (78.575 … 88.575 ft) are solved at the smallest keel gap.
    assert!(
        report.contains("solved with that gap: stations 39, 40, 41 (x 79.718, 84.146, 88.575 ft)"),
        "{report}"
    );
    assert!(!report.contains("0b"), "a flag printed as a bit mask");
    salvage_answers_hold_their_identities(&json, &report);
}

/// The barge's salvage answers (statics.md §2.3–2.7): at every tide level the freeing force
/// is μR on sand (μ 0.4, no slope, no adhesion) and the virtual KG is W·KG/(W − R); the
/// bollard pull frees her from the first level where μR ≤ pull and at every level above; the
/// two lightering options are tried alone and together, the pair taking off both masses.
fn salvage_answers_hold_their_identities(json: &serde_json::Value, report: &str) {
    let p = &json["pull_off"];
    let (w, kg, mu, pull) = (2683.89, 6.58, 0.4, 80.0); // LT, ft, sand, LT: the barge case
    assert!((p["bollard_pull"].as_f64().unwrap() - pull).abs() < 1e-9);
    let tide = p["tide"].as_array().unwrap();
    assert_eq!(tide.len(), 19, "-1 … +3.5 ft in 0.25 ft");
    let mut first_free = None;
    for t in tide {
        let level = t["level"].as_f64().unwrap();
        let Some(r) = t["reaction"].as_f64() else {
            assert!(
                level > 3.0,
                "afloat at {level} ft: the refloat rise is 3.28 ft"
            );
            first_free.get_or_insert(level);
            continue;
        };
        let free = t["freeing_force"].as_f64().unwrap();
        assert!((free - mu * r).abs() < 1e-9 * r, "{t}");
        // W in LT to 0.01 LT: 2 ppm of W·KG/(W − R).
        let kg_v = t["kg_virtual"].as_f64().unwrap();
        assert!((kg_v - w * kg / (w - r)).abs() < 1e-4, "{t}");
        let frees = t["pull_frees"].as_bool().unwrap();
        assert_eq!(frees, free <= pull, "{t}");
        if frees {
            first_free.get_or_insert(level);
        } else {
            assert!(
                first_free.is_none(),
                "the pull frees her below {level} ft but not there"
            );
        }
    }
    assert_eq!(p["pull_frees_from_level"].as_f64(), first_free);
    assert!(report.contains("pull            bollard pull 80.00 LT = 89.6 short tons: short by"));
    let light = p["lightering"].as_array().unwrap();
    assert_eq!(light.len(), 3, "two options alone and together");
    let mass = |i: usize| light[i]["mass"].as_f64().unwrap();
    assert_eq!(light[2]["options"], serde_json::json!([1, 2]));
    assert!((mass(2) - mass(0) - mass(1)).abs() < 1e-9);
    for l in light {
        let rise = l["refloat_rise"].as_f64().unwrap();
        assert!(
            l["refloats"].as_bool().unwrap() || rise > 0.0,
            "a grounded option needs a rise: {l}"
        );
    }
    // Lightering forward (the fore peak, near the contact) lowers the refloat level; aft
    // (the after hold) raises it.
    let rise0 = p["refloat_rise"].as_f64().unwrap();
    assert!(light[0]["refloat_rise"].as_f64().unwrap() < rise0);
    assert!(light[1]["refloat_rise"].as_f64().unwrap() > rise0);
    let st = &json["stability"];
    assert!(
        st["gm_virtual"].as_f64().unwrap() > 0.0 && !st["negative_somewhere"].as_bool().unwrap()
    );
}

/// `ssmlp paper` prints both of the paper's cases to the end (exit 0, no error) and its
/// figures are the library's: the tanker's reaction for a 1 m and a 2 m rise as
/// `ssmlp::paper` computes them, and the freeing force on sand μR with the typical μ.
#[test]
fn paper_prints_both_cases_with_the_library_values() {
    let dir = scratch("paper");
    let out = ssmlp(&["paper"], &dir);
    let stdout = text(&out.stdout);
    assert!(
        out.status.success() && out.stderr.is_empty(),
        "{}\n{stdout}",
        text(&out.stderr)
    );
    for part in [
        "paper box barge, bow on a shelf",
        "freeing force on sand",
        "refloat: the water must rise",
        "stern seas (0°), clay, 1 ft",
        "one-parameter: design reached at Hs",
        "tanker, 1 m rise at the contact",
        "tanker following seas",
    ] {
        assert!(stdout.contains(part), "no {part:?} in\n{stdout}");
    }
    let tanker = ssmlp::paper::tanker().unwrap();
    for rise in [1.0, 2.0] {
        let eq = ssmlp::paper::tanker_equilibrium(&tanker, rise).unwrap();
        let key = format!("tanker, {rise:.0} m rise at the contact: R =");
        let printed = number_after(&stdout, &key);
        assert!(
            (printed - eq.reaction / 1e3).abs() <= 0.5,
            "{key} {printed} kN vs {} kN",
            eq.reaction / 1e3
        );
    }
    let barge = ssmlp::paper::barge().unwrap();
    let eq = ssmlp::paper::barge_equilibrium(&barge, 3).unwrap();
    let mu = ssmlp_core::statics::salvage::Bottom::Sand.typical_friction();
    let printed = number_after(&stdout, "override it), row 3:");
    assert!(
        (printed - n_to_long_tons(mu * eq.reaction)).abs() <= 0.5,
        "freeing force on sand {printed} LT vs μR {}",
        n_to_long_tons(mu * eq.reaction)
    );
}

#[test]
fn extra_terms_reach_the_motions_and_the_report() {
    // `waves.extra_stiffness_si` and `waves.extra_damping_si` (hydrodynamics.md §4.1): read
    // as given (SI about R whatever the case's units), echoed in the report entry by entry,
    // and in the condition the motions are solved with; a matrix that is not 6 × 6 finite
    // numbers is refused at its line.
    let dir = scratch("extra_terms");
    let base = coarse_barge();
    let row = |j: usize, v: f64| {
        let r: Vec<String> = (0..6)
            .map(|k| {
                if k == j {
                    format!("{v:e}")
                } else {
                    "0.0".into()
                }
            })
            .collect();
        format!("[{}]", r.join(", "))
    };
    let matrix = |v: [f64; 6]| {
        let rows: Vec<String> = (0..6).map(|j| row(j, v[j])).collect();
        format!("[{}]", rows.join(", "))
    };
    let with = base.replace(
        "[waves]",
        &format!(
            "[waves]\nextra_stiffness_si = {}\nextra_damping_si = {}",
            matrix([0.0, 0.0, 2.0e6, 0.0, 0.0, 0.0]),
            matrix([0.0, 0.0, 0.0, 5.0e7, 0.0, 0.0])
        ),
    );
    let case = Case::from_str(&with, "extra.toml", &dir).unwrap();
    assert_eq!(case.waves.extra.stiffness[2][2], 2.0e6);
    assert_eq!(case.waves.extra.damping[3][3], 5.0e7);
    let plain = Case::from_str(&base, "plain.toml", &dir).unwrap();
    let (a, b) = (
        ssmlp::analysis::run(&case).unwrap(),
        ssmlp::analysis::run(&plain).unwrap(),
    );
    let differs = a
        .at_cog
        .iter()
        .zip(&b.at_cog)
        .any(|(x, y)| (x[2] - y[2]).norm() > 1e-3 * y[2].norm().max(1e-9));
    assert!(differs, "the heave spring changed no heave");
    std::fs::write(dir.join("extra.toml"), &with).unwrap();
    let out = ssmlp(&["run", "extra.toml", "--out", "out", "-q"], &dir);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let report = std::fs::read_to_string(dir.join("out/report.txt")).unwrap();
    assert!(
        report.contains("extra stiffness at R (SI, N/m, N or N·m per unit motion): 33 = 2.0000e6"),
        "{report}"
    );
    assert!(report
        .contains("extra damping at R (SI, N·s/m, N·s or N·m·s per unit velocity): 44 = 5.0000e7"));
    let bad = base.replace("[waves]", "[waves]\nextra_damping_si = [[1.0, 2.0]]");
    let e = Case::from_str(&bad, "bad.toml", &dir).unwrap_err();
    assert_eq!(e.field, "waves.extra_damping_si", "{e}");
    assert!(e.message.contains("6 rows of 6"), "{e}");
    assert!(e.line > 1);
}

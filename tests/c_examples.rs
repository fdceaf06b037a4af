//! The C examples, compiled with cc against `include/ssmlp.h` and the static library, run
//! plain, sanitized and under valgrind, and their printed numbers checked against the
//! references (c-abi.md §2 item 7).

mod common;
use common::*;

/// `c-examples/soil_impedance.c`: the paper barge's clay impedance (10 ft × 59.06 ft, E = 1 ft)
/// against soil.md §11, printed to 7 significant figures by the example and compared at
/// the reference's printed precision.
#[test]
fn soil_impedance_example_matches_the_reference() {
    let out = run_c_example_checked("soil_impedance.c");
    let lines: Vec<_> = out.lines().map(fields).collect();
    let term = |point: &str, omega: &str, t: &str| {
        lines
            .iter()
            .find(|m| {
                m.get("point").map(String::as_str) == Some(point)
                    && m.get("omega_rad_s").map(String::as_str) == Some(omega)
                    && m.get("term").map(String::as_str) == Some(t)
            })
            .unwrap_or_else(|| panic!("no line for {point} {omega} {t}"))
            .clone()
    };
    // soil.md §11, base centre, static (kip, ft, rad).
    for (t, want) in [
        ("K11", 1.6804e5),
        ("K22", 1.4440e5),
        ("K33", 2.2740e5),
        ("K44", 1.2537e8),
        ("K55", 9.3982e6),
        ("K66", 8.9498e7),
        ("K15", 5.6015e4),
        ("K24", -4.8134e4),
    ] {
        let m = term("base", "0.00", t);
        assert!(at_sig(num(&m, "re"), want, 5), "{t}: {m:?}");
        assert_eq!(num(&m, "im"), 0.0);
    }
    // Dashpots appear as Im K = ω C at ω = 1: C11 = 2290, C22 = 1918, C33 = 4082 kip·s/ft;
    // K33(ω = 1) = 2.2739e5 + 4.0818e3 i kip/ft.
    assert!(at_sig(num(&term("base", "1.00", "K11"), "im"), 2290.0, 4));
    assert!(at_sig(num(&term("base", "1.00", "K22"), "im"), 1918.0, 4));
    assert!(at_sig(num(&term("base", "1.00", "K33"), "im"), 4082.0, 4));
    assert!(at_sig(num(&term("base", "1.00", "K33"), "re"), 2.2739e5, 5));
    assert!(at_sig(num(&term("base", "1.00", "K33"), "im"), 4.0818e3, 5));
    // At the centre of gravity (soil.md §6, KG = 6.58 ft): K55 = 1.60e9 kip·ft/rad,
    // K46 = 7.5e7 kip·ft/rad, K35 = −x K33.
    assert!(at_sig(num(&term("cog", "0.00", "K55"), "re"), 1.60e9, 3));
    assert!(at_sig(num(&term("cog", "0.00", "K46"), "re"), 7.5e7, 2));
    let k33 = num(&term("base", "0.00", "K33"), "re");
    let k35 = num(&term("cog", "0.00", "K35"), "re");
    assert!((k35 + 83.5 * k33).abs() <= 1e-6 * k35.abs());
    // The paper-unit and SI columns are the same numbers (conversion at the edge only).
    for m in lines.iter().filter(|m| m.contains_key("term")) {
        let factor = match m["unit"].as_str() {
            "kip/ft" => 4448.2216152605 / 0.3048,
            "kip/rad" => 4448.2216152605,
            "kip*ft/rad" => 4448.2216152605 * 0.3048,
            u => panic!("unit {u}"),
        };
        let (re, si) = (num(m, "re"), num(m, "si_re"));
        assert!(
            (re * factor - si).abs() <= 1e-6 * si.abs().max(1.0),
            "{m:?}"
        );
    }
    let flags = lines.iter().find(|m| m.contains_key("flags")).unwrap();
    assert_eq!(flags["aspect_extrapolated"], "1");
    assert_eq!(flags["psi_capped"], "1");
    let plain = lines
        .iter()
        .find(|m| m.contains_key("plain_status"))
        .unwrap();
    assert_eq!(plain["plain_status"], "0");
    assert_eq!(plain["plain_equals_ex"], "1");
    let bad = lines
        .iter()
        .find(|m| m.contains_key("bad_input"))
        .expect("bad input line");
    assert_eq!(bad["status"], "-11");
    assert_eq!(bad["arg_index"], "1");
    assert!(bad["message"].contains("soil.poisson_ratio"));
    let version = lines
        .iter()
        .find(|m| m.contains_key("ssmlp_abi_version"))
        .unwrap();
    assert_eq!(version["ssmlp_abi_version"], version["header"]);
}

/// `c-examples/section_coefficients.c`: the barge midsection over 0.2–4 rad/s. The C values
/// equal the core's (printed to 10 figures, compared at 1e-9), the physics holds (b ≥ 0,
/// a33 approaching the Lewis limit 3.0053 ρA of hydrodynamics.md §7.2 from below at high ξ, concave
/// bottom flagged), and bad input gets its own status.
#[test]
fn section_coefficients_example_matches_the_core() {
    use ssmlp_core::environment::Environment;
    use ssmlp_core::section::{
        section_coefficients, transfer_roll, SectionShape, FLAG_CONCAVE_BOTTOM,
    };
    let out = run_c_example_checked("section_coefficients.c");
    let lines: Vec<_> = out.lines().map(fields).collect();
    let env = Environment::default();
    let (b, t) = (59.06 * 0.3048, 8.98 * 0.3048);
    let shape = SectionShape {
        beam_m: b,
        draft_m: t,
        area_m2: b * t,
    };
    let rows: Vec<_> = lines
        .iter()
        .filter(|m| m.contains_key("omega_rad_s"))
        .collect();
    assert_eq!(rows.len(), 20);
    let rel = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1e-300);
    let rho_a = env.water_density_kg_m3 * b * t;
    let mut last_a33 = 0.0;
    for m in &rows {
        let omega = num(m, "omega_rad_s");
        let c = section_coefficients(&env, &shape, omega, 0).unwrap();
        for (key, want) in [
            ("a33", c.a33),
            ("b33", c.b33),
            ("a22", c.a22),
            ("b22", c.b22),
            ("a24", c.a24),
            ("b24", c.b24),
            ("a44", c.a44),
            ("b44", c.b44),
            ("xi", c.xi),
        ] {
            assert!(
                rel(num(m, key), want),
                "ω {omega} {key}: C {} vs core {want}",
                num(m, key)
            );
        }
        assert_eq!(num(m, "flags") as u32, c.flags);
        assert!(c.flags & FLAG_CONCAVE_BOTTOM != 0);
        assert!(num(m, "b33") >= 0.0 && num(m, "b22") >= 0.0 && num(m, "b44") >= 0.0);
        if omega >= 1.6 {
            // Past the minimum of a33, it rises towards the Lewis limit from below.
            let a33 = num(m, "a33") / rho_a;
            assert!(
                a33 > last_a33 && a33 < 3.0053,
                "ω {omega}: a33/(ρA) = {a33}"
            );
            last_a33 = a33;
        }
        assert_eq!(num(m, "multipoles") as usize, 30);
    }
    assert!(last_a33 > 0.9 * 3.0053);
    let tr = lines.iter().find(|m| m.contains_key("transfer")).unwrap();
    assert_eq!(tr["status"], "0");
    let c = section_coefficients(&env, &shape, 1.0, 0).unwrap();
    let g = transfer_roll(&c, num(tr, "z_m")).unwrap();
    assert!(rel(num(tr, "a44"), g.a44) && rel(num(tr, "a24"), g.a24));
    let dry = lines.iter().find(|m| m.contains_key("dry")).unwrap();
    assert_eq!(dry["status"], "0");
    assert_eq!(num(dry, "flags") as u32, ssmlp_core::section::FLAG_NO_DRAFT);
    let bad = lines.iter().find(|m| m.contains_key("bad")).unwrap();
    assert_eq!(
        num(bad, "status") as i32,
        ssmlp_ffi::SsmlpStatus::InvalidSectionDraft as i32
    );
    assert_eq!(bad["arg_index"], "2");
    assert!(bad["message"].contains("shape.draft_m"));
}

/// `c-examples/barge_aground.c`: the paper's barge on the 10 ft bow shelf for the Table 2
/// drafts. The lost buoyancy gives R within 3 % of 32 / 162 / 247 LT (statics.md §5.1, the
/// tolerance it gives); row 1's printed drafts put the centre of its small reaction beyond the
/// shelf, which the paper's rule refuses (statics.md §5.1 finds row 1 inconsistent too),
/// and the rule value −22216 LT·ft comes with the out-of-range flag. The loads close,
/// and the maximum moment matches the box closed form of Paik & Pedersen for a point load at
/// the computed centre (statics.md §3, within 3 %: the shelf spreads the load).
#[test]
fn barge_aground_example_reproduces_table2() {
    let out = run_c_example_checked("barge_aground.c");
    let lines: Vec<_> = out.lines().map(fields).collect();
    let row = |n: &str, key: &str| {
        lines
            .iter()
            .find(|m| m.get("row").map(String::as_str) == Some(n) && m.contains_key(key))
            .unwrap_or_else(|| panic!("no row {n} with {key}"))
            .clone()
    };
    assert_eq!(
        row("1", "status")["status"],
        "SSMLP_STATUS_REACTION_OUTSIDE_CONTACT"
    );
    let l = 177.15;
    for (n, want) in [("2", 162.0), ("3", 247.0)] {
        let r = row(n, "status");
        assert_eq!(r["status"], "SSMLP_STATUS_OK");
        let reaction = num(&r, "reaction_lt");
        assert!(
            (reaction / want - 1.0).abs() <= 0.03,
            "row {n}: {reaction} LT"
        );
        let x = num(&r, "centre_ft");
        assert!(
            (78.575..=88.575).contains(&x),
            "row {n}: centre {x} ft off the shelf"
        );
        let m = row(n, "midships_bm_lt_ft");
        assert!(num(&m, "closure_shear").abs() < 1e-9 && num(&m, "closure_moment").abs() < 1e-9);
        // Box closed form, point load at a = (x + L/2)/L: M(ξ)/(RL) = ξ²/2 + (a − ½)(2ξ³ − 3ξ²) − (ξ − a)⁺.
        let a = (x + 0.5 * l) / l;
        let pp = |xi: f64| {
            xi * xi / 2.0 + (a - 0.5) * (2.0 * xi.powi(3) - 3.0 * xi * xi) - (xi - a).max(0.0)
        };
        let max_pp = (0..=4000)
            .map(|i| pp(i as f64 / 4000.0))
            .fold(0.0f64, |m, v| if v.abs() > m.abs() { v } else { m });
        let max_bm = num(&m, "max_bm_lt_ft");
        assert!(
            (max_bm / (max_pp * reaction * l) - 1.0).abs() < 0.03,
            "row {n}: {max_bm} vs {}",
            max_pp * reaction * l
        );
        let mid = num(&m, "midships_bm_lt_ft");
        assert!(
            (mid / (pp(0.5) * reaction * l) - 1.0).abs() < 0.03,
            "row {n}: midships {mid}"
        );
        assert!(max_bm < 0.0, "grounded at the bow: sagging");
    }
}

/// `tests/c/bits.c` prints exact results (%a) for the ARM comparison of `.ci/arm.sh`; here it
/// must run cleanly and agree with the core's own values, bit for bit.
#[test]
fn bits_example_prints_the_core_values_exactly() {
    let out = run_c_example_checked("bits.c");
    let soil = ssmlp_core::soil::Soil::preset(ssmlp_core::soil::SoilKind::Clay);
    let ft = 0.3048;
    let patch = ssmlp_core::soil::ContactPatch {
        length_m: 10.0 * ft,
        breadth_m: 59.06 * ft,
        embedment_m: 1.0 * ft,
        position: ssmlp_core::conventions::Vec3::new(83.5 * ft, 0.0, -6.58 * ft),
    };
    let k = ssmlp_core::soil::impedance(&soil, &patch, 1.0)
        .unwrap()
        .about_reference;
    let line = out.lines().find(|l| l.starts_with("k33 ")).unwrap();
    let parse = |s: &str| -> f64 {
        // C99 hex float, e.g. 0x1.8bf2cp+31
        let s = s.trim();
        let (neg, s) = s.strip_prefix('-').map_or((false, s), |r| (true, r));
        let s = s.strip_prefix("0x").unwrap();
        let (mant, exp) = s.split_once('p').unwrap();
        let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
        let mut m = u64::from_str_radix(int, 16).unwrap() as f64;
        for (i, c) in frac.chars().enumerate() {
            m += c.to_digit(16).unwrap() as f64 / 16f64.powi(i as i32 + 1);
        }
        let v = m * 2f64.powi(exp.parse().unwrap());
        if neg {
            -v
        } else {
            v
        }
    };
    let parts: Vec<_> = line.split_whitespace().collect();
    assert_eq!(parse(parts[1]).to_bits(), k[2][2].re.to_bits());
    assert_eq!(parse(parts[2]).to_bits(), k[2][2].im.to_bits());
}

#[test]
fn section_close_fit_example_matches_the_core_in_deep_and_shallow_water() {
    use ssmlp_core::section::close_fit::{CloseFitWorkspace, Offsets, Resolution};
    let (b, t) = (18.0015, 2.7371);
    // About 2 MB: built on a thread with room for an unoptimised copy on its stack.
    let mut ws = std::thread::Builder::new()
        .stack_size(32 << 20)
        .spawn(|| Box::new(CloseFitWorkspace::EMPTY))
        .unwrap()
        .join()
        .unwrap();
    let mut env = ssmlp_core::environment::Environment::default();
    for depth in [None, Some(1.2 * t)] {
        let out = match depth {
            None => run_c_example_checked("section_close_fit.c"),
            Some(h) => {
                common::run_c_example_checked_with("section_close_fit.c", &[&format!("{h}")])
            }
        };
        let lines: Vec<_> = out.lines().map(fields).collect();
        assert_eq!(lines.len(), 29, "{out}");
        env.water_depth_m = depth.unwrap_or(0.0);
        let y = [0.0, 0.5 * b, 0.5 * b];
        let z = [0.0, 0.0, t];
        ws.prepare(
            &Offsets { y: &y, z: &z },
            env.water_depth_m,
            Resolution::default(),
        )
        .unwrap();
        for m in &lines {
            let omega = num(m, "omega");
            let c = ws.solve(&env, omega).unwrap();
            // The C ABI's values are the core's (printed to 7 digits).
            for (k, v) in [
                ("a22", c.a22),
                ("b22", c.b22),
                ("a33", c.a33),
                ("b33", c.b33),
                ("a44", c.a44),
                ("b44", c.b44),
                ("a24", c.a24),
                ("b24", c.b24),
            ] {
                assert!(
                    at_sig(num(m, k), v, 7),
                    "depth {depth:?} ω {omega} {k}: {} vs {v}",
                    num(m, k)
                );
            }
        }
    }
}

/// `c-examples/barge_simulation.c`: the paper barge on its bow shelf in the time domain
/// through the C ABI (docs/time-domain.md). In one regular beam wave with the linear contact,
/// the heave and midship moment RMS over 20 periods after the ramp are the frequency
/// domain's within 1 % (the RMS of a whole number of periods of a steady harmonic; the ramp's
/// transient decays through the soil damping in the first 30 s). In the irregular Hs 5 ft
/// beam sea the linear prediction says the patch's dynamic force is a large part of the
/// reaction (RMS over R ≥ 0.3): with lift-off allowed the contact opens and recloses
/// (lift-offs and impacts, its least force stays ≥ 0: a spring cannot pull), while the
/// linear contact never opens and pulls where the reaction is lost.
#[test]
fn barge_simulation_example_runs_the_time_domain() {
    let out = run_c_example_checked("barge_simulation.c");
    let line = |key: &str| {
        out.lines()
            .map(fields)
            .filter(|m| m.contains_key(key))
            .collect::<Vec<_>>()
    };
    let fit = &line("fit")[0];
    assert!(num(fit, "added_mass_error") < 0.03, "{fit:?}");
    assert!(num(fit, "damping_error") < 0.02, "{fit:?}");
    let reg = &line("regular")[0];
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(
        rel(num(reg, "heave_rms_m"), num(reg, "linear_heave_rms_m")) < 0.01,
        "{reg:?}"
    );
    assert!(
        rel(num(reg, "moment_rms_nm"), num(reg, "linear_moment_rms_nm")) < 0.01,
        "{reg:?}"
    );
    assert_eq!(num(reg, "unconverged"), 0.0);
    let p = &line("prediction")[0];
    assert!(num(p, "contact_rms_over_reaction") >= 0.3, "{p:?}");
    let runs = line("irregular");
    let (lifting, linear) = (&runs[0], &runs[1]);
    assert_eq!(lifting["lift_off"], "1");
    assert!(num(lifting, "lift_offs") >= 1.0, "{lifting:?}");
    assert!(
        num(lifting, "impacts") >= num(lifting, "lift_offs"),
        "{lifting:?}"
    );
    assert!(num(lifting, "least_force_n") >= 0.0, "{lifting:?}");
    assert_eq!(num(linear, "lift_offs"), 0.0, "{linear:?}");
    assert!(
        num(linear, "least_force_n") < 0.0,
        "the linear contact pulls: {linear:?}"
    );
    assert_eq!(lifting["steps"], linear["steps"]);
}

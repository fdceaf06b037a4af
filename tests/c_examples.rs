//! The C examples, compiled with cc against `include/ssmlp.h` and the static library, run
//! plain, sanitized and under valgrind, and their printed numbers checked against the
//! references (abi.md §2 item 7).

mod common;
use common::*;

/// `c-examples/soil_impedance.c`: the paper barge's clay impedance (10 ft × 59.06 ft, E = 1 ft)
/// against spec soil.md §11, printed to 7 significant figures by the example and compared at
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

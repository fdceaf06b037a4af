//! Fortran callers: `c-examples/fortran/ssmlp.f90` (ISO_C_BINDING interfaces to the whole C
//! ABI) and a program running the paper's barge, built with `gfortran -std=f2008 -Wall -Werror`
//! (c-abi.md §2 item 7); and the module's constants checked one by one against the header.

mod common;
use common::*;
use std::collections::BTreeMap;
use std::process::Command;

fn header_constants() -> BTreeMap<String, f64> {
    let h = std::fs::read_to_string(root().join("include/ssmlp.h")).unwrap();
    let mut map = BTreeMap::new();
    for line in h.lines() {
        let t = line.trim();
        if let Some(rest) = t.strip_prefix("#define SSMLP_") {
            let mut it = rest.split_whitespace();
            if let (Some(name), Some(v)) = (it.next(), it.next()) {
                if let Ok(v) = v.parse::<f64>() {
                    map.insert(format!("SSMLP_{name}"), v);
                }
            }
        } else if t.starts_with("SSMLP_STATUS_") && t.contains(" = ") {
            let (name, v) = t.trim_end_matches(',').split_once(" = ").unwrap();
            map.insert(name.to_string(), v.parse().unwrap());
        }
    }
    map
}

#[test]
fn fortran_constants_equal_the_header() {
    let f = std::fs::read_to_string(root().join("c-examples/fortran/ssmlp.f90")).unwrap();
    let mut fortran = BTreeMap::new();
    for line in f.lines() {
        if let Some((_, rest)) = line.split_once(", parameter :: ") {
            let (name, v) = rest.split_once(" = ").unwrap();
            let v = v.trim().trim_end_matches("_c_double");
            fortran.insert(name.trim().to_string(), v.parse::<f64>().unwrap());
        }
    }
    let header = header_constants();
    assert!(header.len() > 50);
    for (name, v) in &header {
        let f = fortran
            .get(name)
            .unwrap_or_else(|| panic!("{name} missing from ssmlp.f90"));
        assert_eq!(f, v, "{name}");
    }
}

#[test]
fn fortran_program_runs_the_barge() {
    let dir = out_dir().join("fortran");
    std::fs::create_dir_all(&dir).unwrap();
    let exe = dir.join("barge");
    let fc = std::env::var("FC").unwrap_or_else(|_| "gfortran".into());
    if !common::have_tool(&fc, "the Fortran example") {
        return;
    }
    let o = Command::new(fc)
        .args(["-std=f2008", "-Wall", "-Werror", "-J"])
        .arg(&dir)
        .arg(root().join("c-examples/fortran/ssmlp.f90"))
        .arg(root().join("c-examples/fortran/barge.f90"))
        .arg(staticlib())
        .arg("-o")
        .arg(&exe)
        .output()
        .expect("run gfortran (apt-get install gfortran)");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = run(&mut Command::new(&exe)).replace("= ", "=");
    let lines: Vec<_> = out.lines().map(fields).collect();
    let get = |k: &str| {
        lines
            .iter()
            .find(|m| m.contains_key(k))
            .unwrap_or_else(|| panic!("no {k}"))[k]
            .clone()
    };
    let n = |k: &str| get(k).parse::<f64>().unwrap();
    // Row 3 of Table 2: 248.1 LT (paper 247, 3 %), centre on the shelf.
    assert!((n("reaction_lt") / 247.0 - 1.0).abs() < 0.03);
    assert!((78.575..=88.575).contains(&n("centre_ft")));
    assert_eq!(get("stations"), "41");
    // soil.md §11 at ω = 1: K33 = 2.2739e5 + 4.0818e3 i kip/ft; K15 = +5.6015e4 kip/rad, read
    // through the transposed Fortran view m(5, 1).
    assert!(at_sig(n("k33_kip_ft"), 2.2739e5, 5) && at_sig(n("k33_im"), 4.0818e3, 5));
    assert!(at_sig(n("k15_kip"), 5.6015e4, 5));
    // The same section coefficients as the core.
    let env = ssmlp_core::environment::Environment::default();
    let (b, t) = (59.06 * 0.3048, 8.98 * 0.3048);
    let shape = ssmlp_core::section::SectionShape {
        beam_m: b,
        draft_m: t,
        area_m2: b * t,
    };
    let c = ssmlp_core::section::section_coefficients(&env, &shape, 1.0, 0).unwrap();
    assert!((n("a33") / c.a33 - 1.0).abs() < 1e-9 && (n("b33") / c.b33 - 1.0).abs() < 1e-9);
    assert_eq!(n("flags") as u32, c.flags);
    assert!((n("wave_sag_lt_ft") / -22216.0 - 1.0).abs() < 5e-3);
    assert_eq!(get("rule_flags"), "1");
    assert_eq!(get("bad_status"), "-41");
    assert_eq!(get("name"), "SSMLP_STATUS_INVALID_CONTACT_POSITION");
    assert_eq!(get("arg_index"), "4");
    // The wave stage through the Fortran interfaces equals the core on the same case.
    let waves: Vec<_> = lines.iter().filter(|m| m.contains_key("wave")).collect();
    assert_eq!(waves.len(), 3);
    let want = core_barge_waves(&[0.5, 1.0, 1.5]);
    for (m, (heave, bm)) in waves.iter().zip(want) {
        let (h, b) = (num(m, "heave"), num(m, "bm_mid_nm"));
        assert!((h / heave - 1.0).abs() < 1e-7, "{h} vs {heave}");
        assert!((b / bm - 1.0).abs() < 1e-7, "{b} vs {bm}");
    }
    // The recorded path (ssmlp_wave_hydrodynamics and ssmlp_wave_loads with a record) prints the
    // same midships moments as the re-solving one, to the printed digits.
    let recorded: Vec<_> = lines
        .iter()
        .filter(|m| m.contains_key("recorded"))
        .collect();
    assert_eq!(recorded.len(), 3);
    for (r, w) in recorded.iter().zip(&waves) {
        assert_eq!(r.get("bm_mid_nm"), w.get("bm_mid_nm"), "{r:?} vs {w:?}");
    }
}

/// Heave at R and |vertical moment| at midships of the Fortran program's grounded barge
/// (Table 2 row 3, clay, stern seas), computed by the core directly.
fn core_barge_waves(omegas: &[f64]) -> Vec<(f64, f64)> {
    use ssmlp_core::dynamics::{hydrodynamics_sweep, solve_with, Condition, Contact};
    use ssmlp_core::dynamics::{Hydrodynamics, RigidBody};
    use ssmlp_core::statics::{equilibrium, Grounding, Observation, Scenario};
    use ssmlp_core::units::ft_to_m;
    let env = ssmlp_core::environment::Environment::default();
    let (l, b) = (ft_to_m(177.15), ft_to_m(59.06));
    let hull = ssmlp_core::hull::Hull::box_barge(l, b, ft_to_m(13.153), 41).unwrap();
    let t = ft_to_m(8.98);
    let loading = ssmlp_core::loading::Loading::displacement_at(
        &hull,
        &env,
        t,
        t,
        true,
        ft_to_m(6.58),
        [0.35 * b, 0.25 * l, 0.25 * l],
    )
    .unwrap();
    let g = Grounding {
        scenario: Scenario::Shelf {
            x_start: ft_to_m(78.575),
            x_end: ft_to_m(88.575),
        },
        observation: Observation::Drafts {
            aft: ft_to_m(10.60),
            fwd: ft_to_m(5.70),
        },
        contact_breadth: ft_to_m(59.055),
    };
    let eq = equilibrium(&hull, &loading, &env, &g).unwrap();
    let (contacts, n) = Contact::from_equilibrium(
        &eq,
        ssmlp_core::soil::Soil::preset(ssmlp_core::soil::SoilKind::Clay),
    );
    let cond = Condition {
        env,
        hull: &hull,
        draft_aft_m: eq.hydro.draft_aft,
        draft_fwd_m: eq.hydro.draft_fwd,
        body: RigidBody::from_loading(&hull, &loading).unwrap(),
        contacts: &contacts[..n],
        reference_x_m: eq.reaction_x,
        reference_height_m: 0.0,
        multipoles: 0,
        roll_damping_fraction: 0.0,
        extra: ssmlp_core::dynamics::ExtraTerms::NONE,
        sections: ssmlp_core::dynamics::SectionMethod::Lewis,
        seabed: ssmlp_core::dynamics::Seabed::NONE,
    };
    let mut scratch = ssmlp::pipeline::WaveScratch::new();
    let mut ws = scratch.view();
    let mut h = vec![Hydrodynamics::ZERO; omegas.len()];
    hydrodynamics_sweep(&cond, omegas, &[0.0], &mut ws, &mut h).unwrap();
    omegas
        .iter()
        .zip(&h)
        .map(|(&w, h)| {
            let r = solve_with(&cond, w, h).unwrap();
            let loads =
                ssmlp_core::wave_loads::sectional_loads(&cond, &loading, w, 0.0, h, &r, t, &mut ws)
                    .unwrap();
            (r.motion[2].norm(), loads.vertical_moment[20].norm())
        })
        .collect()
}

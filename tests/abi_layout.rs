//! Sizes, offsets and versions agree between Rust, the C compiler and Cargo.toml
//! (c-abi.md §1 "Types" and "Versioning").

mod common;
use common::*;
use ssmlp_ffi::*;
use std::mem::{offset_of, size_of};

#[test]
fn c_and_rust_agree_on_layout() {
    let out = run_c_example_checked("abi_layout.c");
    let lines: Vec<_> = out.lines().map(fields).collect();
    let size = |t: &str| {
        let m = lines
            .iter()
            .find(|m| m.get("type").map(String::as_str) == Some(t) && m.contains_key("size"))
            .unwrap_or_else(|| panic!("no size of {t}"));
        num(m, "size") as usize
    };
    let offset = |t: &str, f: &str| {
        let m = lines
            .iter()
            .find(|m| {
                m.get("type").map(String::as_str) == Some(t)
                    && m.get("field").map(String::as_str) == Some(f)
            })
            .unwrap_or_else(|| panic!("no offset of {t}.{f}"));
        num(m, "offset") as usize
    };
    assert_eq!(size("SsmlpComplex"), size_of::<SsmlpComplex>());
    assert_eq!(size("SsmlpMat6"), size_of::<SsmlpMat6>());
    assert_eq!(size("SsmlpMat6"), 576);
    assert_eq!(size("SsmlpSoil"), size_of::<SsmlpSoil>());
    assert_eq!(size("SsmlpContactPatch"), size_of::<SsmlpContactPatch>());
    assert_eq!(size("SsmlpDiagnostics"), size_of::<SsmlpDiagnostics>());
    assert_eq!(offset("SsmlpComplex", "im"), offset_of!(SsmlpComplex, im));
    assert_eq!(
        offset("SsmlpSoil", "poisson_ratio"),
        offset_of!(SsmlpSoil, poisson_ratio)
    );
    assert_eq!(
        offset("SsmlpSoil", "density_kg_m3"),
        offset_of!(SsmlpSoil, density_kg_m3)
    );
    assert_eq!(
        offset("SsmlpSoil", "hysteretic_damping"),
        offset_of!(SsmlpSoil, hysteretic_damping)
    );
    assert_eq!(
        offset("SsmlpContactPatch", "embedment_m"),
        offset_of!(SsmlpContactPatch, embedment_m)
    );
    assert_eq!(
        offset("SsmlpContactPatch", "z_m"),
        offset_of!(SsmlpContactPatch, z_m)
    );
    assert_eq!(
        offset("SsmlpDiagnostics", "arg_index"),
        offset_of!(SsmlpDiagnostics, arg_index)
    );
    assert_eq!(
        offset("SsmlpDiagnostics", "index"),
        offset_of!(SsmlpDiagnostics, index)
    );
    assert_eq!(
        offset("SsmlpDiagnostics", "value"),
        offset_of!(SsmlpDiagnostics, value)
    );
    let status = lines
        .iter()
        .find(|m| m.contains_key("sizeof_status"))
        .unwrap();
    assert_eq!(num(status, "sizeof_status") as usize, size_of::<i32>());
    assert_eq!(num(status, "abi_version") as u32, ssmlp_abi_version());

    // The C-side solve of a system with a known answer, and the singular and NULL paths.
    let lu = lines.iter().find(|m| m.contains_key("lu6")).unwrap();
    assert_eq!(lu["status"], "0");
    assert!(num(lu, "max_error_sq") < 1e-26);
    let sing = lines.iter().find(|m| m.contains_key("singular")).unwrap();
    assert_eq!(num(sing, "status") as i32, SsmlpStatus::Singular as i32);
    assert_eq!(sing["pivot_column"], "5");
    assert_eq!(sing["untouched"], "1");
    let null = lines.iter().find(|m| m.contains_key("null")).unwrap();
    assert_eq!(num(null, "status") as i32, SsmlpStatus::NullArgument as i32);
    assert_eq!(null["unknown"], "unknown status");
}

#[test]
fn versions_agree_with_cargo_toml_and_the_header() {
    let version = env!("CARGO_PKG_VERSION");
    let mut parts = version.split('.').map(|p| p.parse::<u32>().unwrap());
    let (major, minor) = (parts.next().unwrap(), parts.next().unwrap());
    assert_eq!(SSMLP_ABI_VERSION_MAJOR, major);
    assert_eq!(SSMLP_ABI_VERSION_MINOR, minor);
    assert_eq!(ssmlp_abi_version(), (major << 16) | minor);
    let header = std::fs::read_to_string(root().join("include/ssmlp.h")).unwrap();
    let define = |name: &str| -> u32 {
        let line = header
            .lines()
            .find(|l| l.starts_with(&format!("#define {name} ")))
            .unwrap_or_else(|| panic!("no #define {name}"));
        line.split_whitespace().nth(2).unwrap().parse().unwrap()
    };
    assert_eq!(define("SSMLP_ABI_VERSION_MAJOR"), major);
    assert_eq!(define("SSMLP_ABI_VERSION_MINOR"), minor);
}

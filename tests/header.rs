//! The checked-in header `include/ssmlp.h` is exactly what cbindgen (pinned) generates from
//! `ffi/` (c-abi.md §2 item 7, rustls-ffi's `ensure-header-updated`). Set `SSMLP_BLESS=1` to
//! rewrite it.

// The status-name test calls the C function with valid codes only.
#![allow(clippy::undocumented_unsafe_blocks)]

use std::path::Path;

#[test]
fn header_is_up_to_date() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let ffi = root.join("ffi");
    let config = cbindgen::Config::from_file(ffi.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut generated = Vec::new();
    cbindgen::Builder::new()
        .with_crate(&ffi)
        .with_config(config)
        .generate()
        .expect("cbindgen generates the header")
        .write(&mut generated);
    let path = root.join("include").join("ssmlp.h");
    if std::env::var_os("SSMLP_BLESS").is_some() {
        std::fs::write(&path, &generated).expect("write include/ssmlp.h");
    }
    let checked_in = std::fs::read(&path).unwrap_or_default();
    assert!(
        checked_in == generated,
        "include/ssmlp.h is stale: run `SSMLP_BLESS=1 cargo test --test header` and commit it"
    );
}

#[test]
fn exported_names_fit_fortran_identifiers() {
    // c-abi.md §1: exported names within 31 characters (Fortran 90/95 limit).
    let header = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("include")
            .join("ssmlp.h"),
    )
    .expect("header");
    for word in header.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')) {
        if word.starts_with("ssmlp_") || word.starts_with("Ssmlp") {
            assert!(word.len() <= 31, "{word} is {} characters", word.len());
        }
    }
}

#[test]
fn status_names_match_the_header() {
    // ssmlp_status_name is written by hand: every name must be the header's for that value.
    let header = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("include")
            .join("ssmlp.h"),
    )
    .expect("header");
    for s in ssmlp_ffi::SsmlpStatus::all() {
        let name = unsafe { std::ffi::CStr::from_ptr(ssmlp_ffi::ssmlp_status_name(*s as i32)) }
            .to_str()
            .unwrap()
            .to_owned();
        let line = format!("{name} = {},", *s as i32);
        assert!(header.contains(&line), "header lacks `{line}`");
    }
}

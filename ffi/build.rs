//! Generates the status table from the one list of statuses, the `SsmlpStatus` enum in
//! `src/status.rs`: every variant's doc comment is its message and its name is the
//! variant's in SCREAMING_SNAKE_CASE after `SSMLP_STATUS_` (the header's, by cbindgen's
//! rule). Writes `$OUT_DIR/status_table.rs`: `ALL`, `SsmlpStatus::message` and
//! `SsmlpStatus::name`.

// A build script runs on the host at build time, with std: a malformed status list must stop
// the build with its reason, which is what `expect` does.
#![allow(clippy::expect_used, clippy::std_instead_of_core)]

use std::fmt::Write as _;

fn screaming(ident: &str) -> String {
    let mut out = String::new();
    for (i, c) in ident.chars().enumerate() {
        if c.is_uppercase() && i > 0 {
            out.push('_');
        }
        out.push(c.to_ascii_uppercase());
    }
    out
}

fn main() {
    println!("cargo:rerun-if-changed=src/status.rs");
    let src = std::fs::read_to_string("src/status.rs").expect("src/status.rs");
    let start = src
        .find("pub enum SsmlpStatus {")
        .expect("the SsmlpStatus enum");
    let body = &src[start..];
    let body = &body[..body.find("\n}\n").expect("the enum's end")];
    let mut variants: Vec<(String, String)> = Vec::new();
    let mut doc = String::new();
    for line in body.lines().skip(1) {
        let line = line.trim();
        if let Some(d) = line.strip_prefix("///") {
            if !doc.is_empty() {
                doc.push(' ');
            }
            doc.push_str(d.trim());
        } else if let Some((ident, _)) = line.split_once(" = ") {
            assert!(
                !doc.is_empty(),
                "status {ident} has no doc comment (its message)"
            );
            variants.push((ident.to_string(), std::mem::take(&mut doc)));
        }
    }
    assert!(
        variants.len() > 10,
        "only {} statuses parsed",
        variants.len()
    );
    let mut out = String::new();
    let _ = writeln!(out, "/// Every status, in declaration order.");
    let _ = writeln!(out, "const ALL: [SsmlpStatus; {}] = [", variants.len());
    for (ident, _) in &variants {
        let _ = writeln!(out, "    SsmlpStatus::{ident},");
    }
    let _ = writeln!(out, "];\n\nimpl SsmlpStatus {{");
    let _ = writeln!(
        out,
        "    /// A static, NUL-terminated description: the variant's documentation.\n    pub const fn message(self) -> &'static core::ffi::CStr {{\n        match self {{"
    );
    for (ident, doc) in &variants {
        let _ = writeln!(out, "            SsmlpStatus::{ident} => c{doc:?},");
    }
    let _ = writeln!(out, "        }}\n    }}\n");
    let _ = writeln!(
        out,
        "    /// The C name of the status (`SSMLP_STATUS_…`), as in the header.\n    pub const fn name(self) -> &'static core::ffi::CStr {{\n        match self {{"
    );
    for (ident, _) in &variants {
        let _ = writeln!(
            out,
            "            SsmlpStatus::{ident} => c\"SSMLP_STATUS_{}\",",
            screaming(ident)
        );
    }
    let _ = writeln!(out, "        }}\n    }}\n}}");
    let dir = std::env::var("OUT_DIR").expect("OUT_DIR");
    std::fs::write(format!("{dir}/status_table.rs"), out).expect("write status_table.rs");
}

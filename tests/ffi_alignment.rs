//! Misaligned pointers are refused, never dereferenced: every status-returning entry point
//! of the header, called with one pointer argument one byte off its type's alignment (the
//! other pointers NULL, the numbers 0), returns `SSMLP_STATUS_MISALIGNED_ARGUMENT` and names
//! that argument's 1-based position and address in the diagnostics (where the function
//! takes them; a misaligned `diag` itself is not written). The C program is
//! generated from the checked-in header's prototypes, so an entry point added later is
//! covered without editing this test.

mod common;

use std::fmt::Write as _;
use std::process::Command;

/// A prototype of the header: name and parameters (type text, name).
struct Prototype {
    name: String,
    params: Vec<(String, String)>,
}

fn prototypes(header: &str) -> Vec<Prototype> {
    // One argument per line in the header: join each prototype onto one line first.
    let mut joined = String::new();
    for line in header.lines() {
        if joined.ends_with(',') {
            joined.push(' ');
            joined.push_str(line.trim_start());
        } else {
            joined.push('\n');
            joined.push_str(line);
        }
    }
    joined
        .lines()
        .filter_map(|l| l.strip_prefix("SsmlpStatus "))
        .filter_map(|l| {
            let (name, rest) = l.split_once('(')?;
            let inside = rest.strip_suffix(");")?;
            let params = inside
                .split(',')
                .map(str::trim)
                .filter(|p| !p.is_empty() && *p != "void")
                .map(|p| {
                    let at = p
                        .rfind(|c: char| !(c.is_alphanumeric() || c == '_'))
                        .unwrap();
                    (p[..=at].trim().to_string(), p[at + 1..].to_string())
                })
                .collect();
            Some(Prototype {
                name: name.to_string(),
                params,
            })
        })
        .collect()
}

#[test]
fn every_entry_point_refuses_a_misaligned_pointer() {
    let header = std::fs::read_to_string(common::root().join("include/ssmlp.h")).unwrap();
    let protos = prototypes(&header);
    assert!(
        protos.len() >= 40,
        "only {} prototypes parsed",
        protos.len()
    );
    let mut c = String::from(
        "#include <stdio.h>\n#include <stdint.h>\n#include <string.h>\n#include \"ssmlp.h\"\n\
         static _Alignas(16) unsigned char buf[64];\nint main(void) {\n  int bad = 0, n = 0;\n\
         const uintptr_t off = (uintptr_t)(buf + 1);\n",
    );
    let mut cases = 0;
    for p in &protos {
        for (k, (ty, name)) in p.params.iter().enumerate() {
            if !ty.ends_with('*') {
                continue;
            }
            cases += 1;
            let args: Vec<String> = p
                .params
                .iter()
                .enumerate()
                .map(|(j, (t, n))| {
                    if j == k {
                        format!("({t})(void *)off")
                    } else if n == "diag" {
                        "&d".to_string()
                    } else if t.ends_with('*') {
                        "NULL".to_string()
                    } else {
                        format!("({t}){{0}}")
                    }
                })
                .collect();
            let position = k + 1;
            let has_diag = p.params.iter().any(|(_, n)| n == "diag");
            let expect_diag = if name == "diag" || !has_diag {
                "1".to_string()
            } else {
                format!("d.arg_index == {position}u && d.value == (double)off")
            };
            let _ = writeln!(
                c,
                "  {{ SsmlpDiagnostics d; memset(&d, 0, sizeof d); n++;\n    \
                 SsmlpStatus s = {f}({a});\n    \
                 if (s != SSMLP_STATUS_MISALIGNED_ARGUMENT || !({expect_diag})) {{ bad++;\n      \
                 printf(\"{f} arg {position} ({name}): status %d, arg_index %u\\n\", (int)s, d.arg_index); }} }}",
                f = p.name,
                a = args.join(", "),
            );
        }
    }
    c.push_str("  printf(\"checked=%d refused-wrongly=%d\\n\", n, bad);\n  return bad != 0;\n}\n");
    let dir = common::out_dir();
    let src = dir.join("misaligned.c");
    std::fs::write(&src, &c).unwrap();
    let exe = dir.join("misaligned");
    let out = Command::new(common::cc())
        .args(["-std=c11", "-Wall", "-Werror", "-O1", "-I"])
        .arg(common::root().join("include"))
        .arg(&src)
        .arg(common::staticlib())
        .args(["-lm", "-o"])
        .arg(&exe)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "compiling the generated harness failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = common::run(&mut Command::new(&exe));
    eprintln!("{stdout}");
    assert!(stdout.contains(&format!("checked={cases} refused-wrongly=0")));
    assert!(cases > 100, "only {cases} pointer arguments");
}

//! The Fortran module `c-examples/fortran/ssmlp.f90` is written by hand; this checks it
//! against the header so it cannot drift: every struct of the header has a `bind(c)` type
//! with the same components in the same order, the same size and the same offsets (a
//! generated C program prints `sizeof`/`offsetof`, a generated Fortran program `c_sizeof`
//! and `c_loc` differences, and both must print the same), and every function of the
//! header has an interface with the same number of arguments.

mod common;

use common::{have_tool, out_dir, root, run, staticlib};
use std::fmt::Write as _;
use std::process::Command;

/// The header's structs: (C name, field names in order).
fn c_structs(header: &str) -> Vec<(String, Vec<String>)> {
    let mut out = Vec::new();
    let mut rest = header;
    while let Some(i) = rest.find("typedef struct ") {
        let after = &rest[i + "typedef struct ".len()..];
        let name: String = after.chars().take_while(|c| c.is_alphanumeric()).collect();
        let body_start = after.find('{').unwrap();
        let body_end = after.find("\n} ").unwrap();
        let mut fields = Vec::new();
        for line in after[body_start + 1..body_end].lines() {
            let l = line.trim();
            if l.is_empty() || l.starts_with("/*") || l.starts_with('*') || !l.ends_with(';') {
                continue;
            }
            let decl = l.trim_end_matches(';');
            let decl = decl.split('[').next().unwrap();
            let field = decl
                .split_whitespace()
                .last()
                .unwrap()
                .trim_start_matches('*');
            fields.push(field.to_string());
        }
        out.push((name, fields));
        rest = &after[body_end..];
    }
    out
}

/// SsmlpFooBar → ssmlp_foo_bar_t.
fn fortran_name(c: &str) -> String {
    let mut s = String::new();
    for (i, ch) in c.chars().enumerate() {
        if ch.is_uppercase() && i > 0 {
            s.push('_');
        }
        s.push(ch.to_ascii_lowercase());
    }
    s + "_t"
}

/// The module's bind(c) types: (name, component names in order).
fn fortran_types(module: &str) -> Vec<(String, Vec<String>)> {
    let mut out = Vec::new();
    let mut current: Option<(String, Vec<String>)> = None;
    for line in module.lines() {
        let l = line.split('!').next().unwrap().trim();
        if let Some(name) = l.strip_prefix("type, bind(c) :: ") {
            current = Some((name.trim().to_string(), Vec::new()));
        } else if l == "end type" {
            if let Some(t) = current.take() {
                out.push(t);
            }
        } else if let (Some((_, comps)), Some((_, names))) = (current.as_mut(), l.split_once("::"))
        {
            // `real(c_double) :: a, b(3), c(2, 4)`: split at the commas outside parentheses.
            let mut depth = 0;
            let mut name = String::new();
            for ch in names.chars().chain([',']) {
                match ch {
                    '(' => depth += 1,
                    ')' => depth -= 1,
                    ',' if depth == 0 => {
                        let n = name.split('(').next().unwrap().trim().to_string();
                        if !n.is_empty() {
                            comps.push(n);
                        }
                        name.clear();
                        continue;
                    }
                    _ => {}
                }
                name.push(ch);
            }
        }
    }
    out
}

#[test]
fn fortran_types_have_the_header_layouts() {
    let header = std::fs::read_to_string(root().join("include/ssmlp.h")).unwrap();
    let module = std::fs::read_to_string(root().join("c-examples/fortran/ssmlp.f90")).unwrap();
    let structs = c_structs(&header);
    assert!(structs.len() >= 25, "only {} structs parsed", structs.len());
    let types = fortran_types(&module);
    let mut problems = Vec::new();
    let mut c = String::from(
        "#include <stdio.h>\n#include <stddef.h>\n#include \"ssmlp.h\"\nint main(void) {\n",
    );
    let mut f = String::from(
        "program layout\n  use ssmlp\n  use, intrinsic :: iso_c_binding\n  implicit none\n",
    );
    let mut prints = String::new();
    for (cname, fields) in &structs {
        if cname == "SsmlpComplex" {
            // Fortran's own complex(c_double_complex), by the standard C's double _Complex.
            continue;
        }
        let fname = fortran_name(cname);
        let Some((_, comps)) = types.iter().find(|(n, _)| *n == fname) else {
            problems.push(format!("{cname}: no type {fname} in the module"));
            continue;
        };
        if comps != fields {
            problems.push(format!("{fname}: components {comps:?}, header {fields:?}"));
            continue;
        }
        let _ = writeln!(c, "  printf(\"{fname} %zu\\n\", sizeof({cname}));");
        let var = format!("v_{}", fname.trim_end_matches("_t"));
        let _ = writeln!(f, "  type({fname}), target, save :: {var}");
        let _ = writeln!(
            prints,
            "  write (*, '(a, 1x, i0)') '{fname}', c_sizeof({var})"
        );
        for field in fields {
            let _ = writeln!(
                c,
                "  printf(\"{fname}%%{field} %zu\\n\", offsetof({cname}, {field}));"
            );
            let _ = writeln!(
                prints,
                "  write (*, '(a, 1x, i0)') '{fname}%{field}', \
                 transfer(c_loc({var}%{field}), 0_c_intptr_t) - transfer(c_loc({var}), 0_c_intptr_t)"
            );
        }
    }
    assert!(problems.is_empty(), "{problems:#?}");
    c.push_str("  return 0;\n}\n");
    f.push_str(&prints);
    f.push_str("end program layout\n");

    // Every function of the header has an interface with its number of arguments.
    let mut joined = String::new();
    for line in header.lines() {
        joined.push_str(line.trim());
        joined.push(if line.trim_end().ends_with(',') {
            ' '
        } else {
            '\n'
        });
    }
    for line in joined.lines() {
        let Some((head, rest)) = line.split_once('(') else {
            continue;
        };
        let Some(name) = head.split_whitespace().last() else {
            continue;
        };
        if !name.starts_with("ssmlp_") || !line.ends_with(");") {
            continue;
        }
        let inside = rest.trim_end_matches(");");
        let n_c = if inside.trim() == "void" {
            0
        } else {
            inside.split(',').count()
        };
        let marker = format!("function {name}(");
        let Some(at) = module.find(&marker) else {
            problems.push(format!("{name}: no interface"));
            continue;
        };
        let args = &module[at + marker.len()..];
        let args = &args[..args.find(')').unwrap()];
        let n_f = args
            .split(',')
            .filter(|a| !a.trim().trim_matches('&').trim().is_empty())
            .count();
        if n_f != n_c {
            problems.push(format!("{name}: {n_f} arguments in Fortran, {n_c} in C"));
        }
    }
    assert!(problems.is_empty(), "{problems:#?}");

    if !have_tool("gfortran", "the layout of the Fortran module's types") {
        return;
    }
    let dir = out_dir().join("fortran-layout");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("layout.c"), &c).unwrap();
    std::fs::write(dir.join("layout.f90"), &f).unwrap();
    let c_exe = dir.join("layout-c");
    let o = Command::new(common::cc())
        .args(["-std=c99", "-Wall", "-Werror", "-I"])
        .arg(root().join("include"))
        .arg(dir.join("layout.c"))
        .arg("-o")
        .arg(&c_exe)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let f_exe = dir.join("layout-f");
    let o = Command::new("gfortran")
        .args(["-std=f2008", "-Wall", "-ffree-line-length-none", "-J"])
        .arg(&dir)
        .arg(root().join("c-examples/fortran/ssmlp.f90"))
        .arg(dir.join("layout.f90"))
        .arg(staticlib())
        .arg("-o")
        .arg(&f_exe)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let from_c = run(&mut Command::new(&c_exe));
    let from_f = run(&mut Command::new(&f_exe));
    let lines = from_c.lines().count();
    for (a, b) in from_c.lines().zip(from_f.lines()) {
        assert_eq!(a, b, "C and Fortran layouts differ");
    }
    assert_eq!(lines, from_f.lines().count());
    eprintln!(
        "{} structs, {lines} sizes and offsets identical in C and Fortran",
        structs.len()
    );
}

//! Argument positions cannot drift from the signatures. Every status-returning entry point
//! of `ffi/src` names its parameters once, in order, with `positions!(…)`: the diagnostics
//! then name a parameter as `at::<name>`, and the alignment and count checks are built from
//! the same names (`arg!(p)`, `count!(T, n, …)`). This test checks that each list is its
//! function's signature, that every pointer parameter is in the alignment check, and that
//! no position is typed as a number.

/// An exported function: its name, its parameters in order (name, type), and its body.
type Function = (String, Vec<(String, String)>, String);

/// Each exported function of a source file that returns a status.
fn functions(src: &str) -> Vec<Function> {
    let mut out = Vec::new();
    let mut rest = src;
    while let Some(i) = rest.find("extern \"C\" fn ") {
        let after = &rest[i + "extern \"C\" fn ".len()..];
        let name: String = after
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        let open = after.find('(').unwrap();
        let close = after.find(')').unwrap();
        let params = after[open + 1..close]
            .split(',')
            .filter_map(|p| p.split_once(':'))
            .map(|(n, t)| (n.trim().to_string(), t.trim().to_string()))
            .collect();
        let body_end = after.find("\n}\n").unwrap_or(after.len());
        if after[close..]
            .trim_start_matches(')')
            .trim_start()
            .starts_with("-> SsmlpStatus")
        {
            out.push((name, params, after[close..body_end].to_string()));
        }
        rest = &after[body_end..];
    }
    out
}

/// The identifiers inside the first `marker(…)` of `body` (None if absent).
fn list_after(body: &str, marker: &str) -> Option<Vec<String>> {
    let start = body.find(marker)? + marker.len();
    let end = start + body[start..].find(')')?;
    Some(
        body[start..end]
            .split(',')
            .map(|p| p.trim().to_string())
            .filter(|p| !p.is_empty())
            .collect(),
    )
}

/// Every `arg!(name)` of `body`.
fn aligned_names(body: &str) -> Vec<String> {
    body.split("arg!(")
        .skip(1)
        .filter_map(|p| p.split_once(')').map(|(n, _)| n.trim().to_string()))
        .collect()
}

/// Every `.rs` file under `dir`, folders included, in a stable order.
fn sources(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            out.extend(sources(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    out
}

#[test]
fn positions_are_the_signatures() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ffi/src");
    let mut functions_checked = 0;
    let mut problems = Vec::new();
    for path in sources(&dir) {
        let src = std::fs::read_to_string(&path).unwrap();
        for (name, params, body) in functions(&src) {
            functions_checked += 1;
            let names: Vec<String> = params.iter().map(|(n, _)| n.clone()).collect();
            match list_after(&body, "positions!(") {
                Some(list) if list == names => {}
                Some(list) => problems.push(format!("{name}: positions!{list:?} ≠ {names:?}")),
                None => problems.push(format!("{name}: no positions!")),
            }
            if params.last().map(|(n, _)| n.as_str()) != Some("diag") {
                problems.push(format!("{name}: the last parameter is not `diag`"));
            }
            let mut aligned = aligned_names(&body);
            if body.contains("init_at!()") {
                // A workspace init: `workspace::init` checks `ws` and `diag` at the positions
                // `init_at!` takes from `at`.
                aligned.extend(["ws".to_string(), "diag".to_string()]);
            }
            for (p, t) in &params {
                if t.starts_with('*') && !aligned.contains(p) {
                    problems.push(format!("{name}: pointer `{p}` not in the alignment check"));
                }
            }
            for forbidden in ["ptr::arg(", "ptr::count::<", ".null(1", ".null(2", "|_| 1"] {
                if body.contains(forbidden) {
                    problems.push(format!("{name}: `{forbidden}` types a position by hand"));
                }
            }
        }
    }
    assert!(problems.is_empty(), "{problems:#?}");
    assert!(
        functions_checked >= 40,
        "only {functions_checked} functions"
    );
}

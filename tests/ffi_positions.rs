//! Argument positions cannot drift from the signatures: in every exported function of
//! `ffi/src`, each `ptr::arg(name, N)` (the alignment check) and `ptr::count::<T>(name, …, N)`
//! (the count check) gives N = the 1-based position of `name` in that function's
//! parameter list, and every pointer parameter is in the alignment check.

/// An exported function: its name, its parameters in order (name, type), and its body.
type Function = (String, Vec<(String, String)>, String);

/// Each exported function of a source file.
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
        out.push((name, params, after[close..body_end].to_string()));
        rest = &after[body_end..];
    }
    out
}

/// The `(name, N)` pairs of every `marker(name, …, N)` call in `body`.
fn calls(body: &str, marker: &str) -> Vec<(String, u32)> {
    let mut found = Vec::new();
    for piece in body.split(marker).skip(1) {
        let Some(end) = piece.find(')') else { continue };
        let inner = &piece[..end];
        // `ptr::count::<T>(…)`: the arguments start after the type's `(`.
        let inner = match (inner.find('('), inner.find(',')) {
            (Some(o), Some(c)) if o < c => &inner[o + 1..],
            (Some(o), None) => &inner[o + 1..],
            _ => inner,
        };
        let parts: Vec<&str> = inner.split(',').map(str::trim).collect();
        if let (Some(name), Some(Ok(n))) = (parts.first(), parts.last().map(|p| p.parse::<u32>())) {
            found.push((name.to_string(), n));
        }
    }
    found
}

#[test]
fn argument_positions_match_the_signatures() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ffi/src");
    let mut checked = 0;
    let mut unchecked = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let src = std::fs::read_to_string(entry.unwrap().path()).unwrap();
        for (name, params, body) in functions(&src) {
            let position = |p: &str| {
                params
                    .iter()
                    .position(|(q, _)| q == p)
                    .map(|i| i as u32 + 1)
            };
            for marker in ["ptr::arg(", "ptr::count::<"] {
                for (arg, n) in calls(&body, marker) {
                    assert_eq!(position(&arg), Some(n), "{name}: {marker}{arg}, {n})");
                    checked += 1;
                }
            }
            if !body.contains("ptr::aligned(") {
                continue;
            }
            let listed: Vec<String> = calls(&body, "ptr::arg(")
                .into_iter()
                .map(|(a, _)| a)
                .collect();
            for (p, t) in &params {
                if t.starts_with('*') && !listed.contains(p) {
                    unchecked.push(format!("{name}: {p}"));
                }
            }
        }
    }
    assert!(
        unchecked.is_empty(),
        "pointers not in the alignment check: {unchecked:?}"
    );
    assert!(checked > 200, "only {checked} positions checked");
}

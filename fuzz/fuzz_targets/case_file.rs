//! Case files: any text is either a checked case or a `CaseError` naming a line and
//! a field, never a panic; a checked case's statics either run or fail with a core error.
//! Seed with `cases/*.toml` (`mkdir -p corpus/case_file && cp ../cases/*.toml corpus/case_file`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match ssmlp::case::Case::from_str(&text, "fuzz.toml", std::path::Path::new("/nonexistent")) {
        Ok(case) => {
            // The cheap half of a run: equilibrium, still water, rule, salvage, tide table.
            if let Ok(st) = ssmlp::analysis::statics(&case) {
                assert!(st.eq.reaction.is_finite() && st.still.max_moment().is_finite());
            }
            let _ = ssmlp::sweep::count(&case);
        }
        Err(e) => {
            assert!(!e.field.is_empty() && !e.message.is_empty());
        }
    }
});

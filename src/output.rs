//! The files of a run, assembled in memory and then written (issue 6 item 1): the case is
//! fully computed and every file rendered before the output directory is touched, so bad
//! input or a failed analysis never leaves a partial report.

use std::path::Path;

use crate::analysis::Results;
use crate::case::Case;
use crate::wamit::{self, Scales};

/// The report's file name.
pub const REPORT: &str = "report.txt";

/// Every file of `ssmlp run`: name and bytes.
pub fn run_files(case: &Case, r: &Results) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut files = vec![(
        REPORT.to_string(),
        crate::report::report(case, r).into_bytes(),
    )];
    files.extend(crate::tables::tables(case, r).map_err(|e| format!("tables: {e}"))?);
    files.extend(
        crate::plots::plots(case, r)?
            .into_iter()
            .map(|(n, s)| (n, s.into_bytes())),
    );
    if case.wamit {
        let sc = Scales {
            rho: case.ship.env.water_density_kg_m3,
            g: case.ship.env.gravity_m_s2,
            ulen: case.ulen_m,
        };
        files.push((
            "ssmlp.1".into(),
            wamit::added_mass_damping(&r.grid, &r.hydro, &sc).into_bytes(),
        ));
        files.push((
            "ssmlp.3".into(),
            wamit::exciting_forces(&r.grid, &r.hydro, &sc).into_bytes(),
        ));
        files.push((
            "ssmlp.4".into(),
            wamit::motions(&r.grid, &r.resp, &sc).into_bytes(),
        ));
        files.push((
            "wamit_conventions.txt".into(),
            wamit::conventions(&sc, r.reference, &case.title).into_bytes(),
        ));
    }
    Ok(files)
}

/// Write `files` into `dir` (created if needed).
pub fn write_all(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    for (name, bytes) in files {
        let p = dir.join(name);
        std::fs::write(&p, bytes).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    Ok(())
}

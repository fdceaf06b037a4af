//! The files of a run, assembled in memory and then written: the case is fully computed and
//! every file rendered before the output folder is touched, so bad input or a failed
//! analysis never leaves a partial report, and the folder is then put in place whole
//! ([`write_all`]).

use std::path::Path;

use crate::analysis::Results;
use crate::case::Case;
use crate::wamit::{self, Scales};

/// The report's file name.
pub const REPORT: &str = "report.txt";
/// The summary's machine-readable file name.
pub const RESULTS_JSON: &str = "results.json";

/// Every file of `ssmlp run`: name and bytes.
pub fn run_files(case: &Case, r: &Results) -> Result<Vec<(String, Vec<u8>)>, String> {
    let summary = crate::summary::Summary::of(case, r);
    let json = summary.json().map_err(|e| format!("{RESULTS_JSON}: {e}"))?;
    let mut files = vec![
        (
            REPORT.to_string(),
            crate::report::report_with(case, r, &summary).into_bytes(),
        ),
        (RESULTS_JSON.to_string(), json.into_bytes()),
    ];
    files.extend(crate::tables::tables(case, r).map_err(|e| format!("tables: {e}"))?);
    files.extend(
        crate::plots::plots(case, r)?
            .into_iter()
            .map(|(n, s)| (n, s.into_bytes())),
    );
    if case.export.wamit {
        let sc = Scales {
            rho: case.ship.env.water_density_kg_m3,
            g: case.ship.env.gravity_m_s2,
            ulen: case.export.ulen_m,
        };
        files.push((
            "ssmlp.1".into(),
            wamit::added_mass_damping(
                &r.grid,
                &r.hydro,
                [r.added_mass_zero.as_ref(), r.added_mass_infinite.as_ref()],
                &sc,
            )
            .into_bytes(),
        ));
        files.push((
            "ssmlp.hst".into(),
            wamit::hydrostatics(&r.restoring, &sc).into_bytes(),
        ));
        if !r.contacts.is_empty() {
            files.push((
                "ssmlp_soil.csv".into(),
                crate::analysis::Stage::at(
                    wamit::soil_impedance(&r.grid, &r.contacts),
                    "soil impedance",
                )
                .map_err(|e| format!("ssmlp_soil.csv: {e}"))?
                .into_bytes(),
            ));
        }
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
    let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
    let list = format!(
        "\nFILES OF THIS RUN\n{}\n{MANIFEST} gives the size and SHA-256 of each; a file not \
         listed there is not this run's.\n",
        names.join(", ")
    );
    if let Some((_, report)) = files.first_mut() {
        report.extend_from_slice(list.as_bytes());
    }
    Ok(files)
}

/// The manifest of an output folder: written last, it lists every file of the run with its
/// size and SHA-256, so a folder without it (or whose files disagree with it) is not a
/// complete run.
pub const MANIFEST: &str = "MANIFEST.txt";

/// Which run wrote an output folder: the subcommand and the case file it read (its
/// canonical path, or the built-in case). The manifest records it, so a later run can tell
/// its own folder from another run's.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RunId {
    line: String,
}

impl RunId {
    /// The run of `command` (`run`, `sweep`, `tide`, `simulate`) on `case` (None: the
    /// built-in case). A case file that cannot be resolved keeps the path as given.
    pub fn new(command: &str, case: Option<&Path>) -> Self {
        let case = match case {
            None => "built-in case".to_string(),
            Some(p) => {
                let p = std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
                format!("{:?}", p.to_string_lossy())
            }
        };
        RunId {
            line: format!("{RUN_LINE}ssmlp {command} {case}"),
        }
    }

    /// What the manifest says of the run, as a person reads it.
    fn what(line: &str) -> &str {
        line.strip_prefix(RUN_LINE).unwrap_or(line)
    }
}

/// The manifest's line that names the run.
const RUN_LINE: &str = "# run: ";

/// Write `files` as the folder `dir`, whole or not at all (docs/outputs.md):
///
/// - everything is written into a new sibling folder first, the manifest last, each file
///   synced, and that folder is then renamed to `dir`: a run killed or out of disk leaves
///   the previous folder (or none), never a complete-looking mix;
/// - an existing `dir` is replaced when it is empty or holds the output of the same run
///   (`run`: same subcommand, same case file), so a re-run leaves no stale file behind;
///   another run's output folder is replaced only with `force`; a folder of files that are
///   not an ssmlp run's, a symbolic link or a file are refused, `force` or not, so nobody
///   else's files are ever deleted;
/// - nothing inside the new folder existed before, so no symbolic link is ever followed.
pub fn write_all(
    dir: &Path,
    files: &[(String, Vec<u8>)],
    run: &RunId,
    force: bool,
) -> Result<(), String> {
    for (name, _) in files {
        let plain = !name.is_empty()
            && !name.contains(['/', '\\'])
            && name != "."
            && name != ".."
            && name != MANIFEST;
        if !plain {
            return Err(format!("internal: bad output file name {name:?}"));
        }
    }
    let replace = existing(dir, run, force)?;
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent)
        .map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
    let tmp = sibling(dir, &parent, "new");
    std::fs::create_dir(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let built = fill(&tmp, files, run);
    let swapped = built.and_then(|()| swap(dir, &tmp, &parent, replace));
    if swapped.is_err() {
        let _ = std::fs::remove_dir_all(&tmp);
    }
    swapped
}

/// Whether `dir` exists and may be replaced by `run`; refuses what must not be.
fn existing(dir: &Path, run: &RunId, force: bool) -> Result<bool, String> {
    let meta = match std::fs::symlink_metadata(dir) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(false),
        Err(e) => return Err(format!("cannot look at {}: {e}", dir.display())),
    };
    if meta.file_type().is_symlink() {
        return Err(format!(
            "{} is a symbolic link: give --out a real folder",
            dir.display()
        ));
    }
    if !meta.is_dir() {
        return Err(format!("{} exists and is not a folder", dir.display()));
    }
    let empty = std::fs::read_dir(dir)
        .map_err(|e| format!("cannot read {}: {e}", dir.display()))?
        .next()
        .is_none();
    if empty {
        return Ok(true);
    }
    let manifest = dir.join(MANIFEST);
    if !manifest.is_file() {
        return Err(format!(
            "{} holds files that are not an ssmlp run's (no {MANIFEST}): give another --out, \
             or empty it (--force replaces only an ssmlp run's folder)",
            dir.display()
        ));
    }
    let text = std::fs::read_to_string(&manifest)
        .map_err(|e| format!("cannot read {}: {e}", manifest.display()))?;
    let theirs = text.lines().find(|l| l.starts_with(RUN_LINE));
    if theirs == Some(run.line.as_str()) || force {
        return Ok(true);
    }
    let whose = theirs.map_or_else(
        || "an ssmlp run that did not record its command and case".to_string(),
        |l| format!("`{}`", RunId::what(l)),
    );
    Err(format!(
        "{} holds the output of {whose} (its {MANIFEST}), not of `{}`: give another --out, \
         or --force to replace it",
        dir.display(),
        RunId::what(&run.line)
    ))
}

/// A fresh name beside `dir` for its `what` (new or old) copy.
fn sibling(dir: &Path, parent: &Path, what: &str) -> std::path::PathBuf {
    let stem = dir
        .file_name()
        .map_or("out".into(), |s| s.to_string_lossy().into_owned());
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.subsec_nanos());
    parent.join(format!(".{stem}.{what}-{}-{nanos}", std::process::id()))
}

/// Write every file into the new folder `tmp`, then the manifest; each synced to disk.
fn fill(tmp: &Path, files: &[(String, Vec<u8>)], run: &RunId) -> Result<(), String> {
    use std::io::Write;
    let put = |name: &str, bytes: &[u8]| -> Result<(), String> {
        let p = tmp.join(name);
        let mut f = std::fs::File::create_new(&p)
            .map_err(|e| format!("cannot write {}: {e}", p.display()))?;
        f.write_all(bytes)
            .and_then(|()| f.sync_all())
            .map_err(|e| format!("cannot write {}: {e}", p.display()))
    };
    let mut manifest = format!(
        "# ssmlp {} output: every file of this run, its size in bytes and its SHA-256\n",
        env!("CARGO_PKG_VERSION")
    );
    manifest.push_str(&run.line);
    manifest.push('\n');
    for (name, bytes) in files {
        put(name, bytes)?;
        let hash = crate::input::sha256_hex(bytes);
        manifest.push_str(&format!("{hash}  {:>10}  {name}\n", bytes.len()));
    }
    put(MANIFEST, manifest.as_bytes())
}

/// Put `tmp` in the place of `dir`; the old folder, if any, is moved aside first and removed
/// after (put back if the new one cannot take its place).
fn swap(dir: &Path, tmp: &Path, parent: &Path, replace: bool) -> Result<(), String> {
    let moved =
        |e: std::io::Error| format!("cannot move {} to {}: {e}", tmp.display(), dir.display());
    if !replace {
        return std::fs::rename(tmp, dir).map_err(moved);
    }
    let old = sibling(dir, parent, "old");
    std::fs::rename(dir, &old).map_err(|e| format!("cannot replace {}: {e}", dir.display()))?;
    if let Err(e) = std::fs::rename(tmp, dir) {
        let _ = std::fs::rename(&old, dir);
        return Err(moved(e));
    }
    let _ = std::fs::remove_dir_all(&old);
    Ok(())
}

//! `ssmlp`: the command-line program (issue 6). `ssmlp run CASE.toml` writes a report, CSV
//! tables, SVG plots and WAMIT files; with no case (and with no command at all: `cargo run
//! --release`) it runs the built-in paper box barge. `ssmlp check` validates a case, `ssmlp
//! sweep` runs soils × embedments × headings × seas × tides in parallel, `ssmlp tide` gives
//! the reaction over a tide table with the refloat level and lightering what-ifs, and `ssmlp
//! paper` prints the paper's two cases in its units.
//!
//! Exit codes: 0 done; 1 the case is invalid (nothing written); 2 bad command line (clap);
//! 3 the analysis failed (nothing written); 4 the output could not be written.

mod paper_print;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};

use ssmlp::analysis;
use ssmlp::case::Case;
use ssmlp::output;

#[derive(Parser)]
#[command(
    name = "ssmlp",
    version,
    about = "Stranded Ship Motion and Loads Program: motions and loads of a ship aground in waves"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Run a case: report, CSV tables, SVG plots, WAMIT exports (no case: the built-in paper barge).
    Run {
        /// The case file (TOML); leave out for the built-in paper box barge.
        case: Option<PathBuf>,
        /// Output folder (default: ssmlp-out/<case name>), replaced whole; refused if it
        /// holds files that are not an ssmlp run's.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Do not print the report to the terminal.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Check a case file without running it.
    Check {
        /// The case file (TOML).
        case: PathBuf,
    },
    /// Sweep soils × embedments × headings × seas × tides ([sweep] of the case), in parallel.
    Sweep {
        /// The case file (TOML); leave out for the built-in paper box barge.
        case: Option<PathBuf>,
        /// Output folder (default: ssmlp-out/<case name>-sweep), replaced whole; refused if
        /// it holds files that are not an ssmlp run's.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// The ground reaction over the tide table, the refloat level and lightering what-ifs.
    Tide {
        /// The case file (TOML); leave out for the built-in paper box barge.
        case: Option<PathBuf>,
        /// Output folder (default: ssmlp-out/<case name>-tide), replaced whole; refused if
        /// it holds files that are not an ssmlp run's.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Print the paper's two cases in its units (the statics, soil and wave tables of issues 2–5).
    Paper,
}

fn load(case: &Option<PathBuf>) -> Result<Case, ExitCode> {
    let c = match case {
        Some(p) => Case::load(p),
        None => Case::built_in(),
    };
    c.map_err(|e| {
        eprintln!("error: {e}");
        ExitCode::from(1)
    })
}

/// The output folder: `--out`, or `ssmlp-out/<case name><suffix>` (each subcommand its own
/// folder, since a folder is replaced whole by the next run that writes it).
fn out_dir(out: &Option<PathBuf>, case: &Option<PathBuf>, suffix: &str) -> PathBuf {
    out.clone().unwrap_or_else(|| {
        let stem = case
            .as_ref()
            .and_then(|p| p.file_stem())
            .map_or("barge".into(), |s| s.to_string_lossy().into_owned());
        Path::new("ssmlp-out").join(format!("{stem}{suffix}"))
    })
}

fn write(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<(), ExitCode> {
    output::write_all(dir, files).map_err(|e| {
        eprintln!("error: {e}");
        ExitCode::from(4)
    })
}

fn failed(e: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(3)
}

fn run(case_path: Option<PathBuf>, out: Option<PathBuf>, quiet: bool) -> Result<(), ExitCode> {
    let case = load(&case_path)?;
    let results = analysis::run(&case).map_err(failed)?;
    let files = output::run_files(&case, &results).map_err(failed)?;
    let dir = out_dir(&out, &case_path, "");
    write(&dir, &files)?;
    if !quiet {
        if let Some((_, report)) = files.iter().find(|(n, _)| n == output::REPORT) {
            print!("{}", String::from_utf8_lossy(report));
        }
    }
    eprintln!("wrote {} files to {}", files.len(), dir.display());
    Ok(())
}

fn check(path: PathBuf) -> Result<(), ExitCode> {
    let case = load(&Some(path.clone()))?;
    println!(
        "{}: ok — \"{}\"; {}; {}; {} frequencies × {} headings, {} seas; sweep of {} conditions",
        path.display(),
        case.title,
        case.hull_description,
        if case.grounding.is_some() {
            "aground"
        } else {
            "free floating"
        },
        case.grid.omegas.len(),
        case.grid.headings.len(),
        case.seas.len(),
        ssmlp::sweep::count(&case)
    );
    Ok(())
}

fn sweep(case_path: Option<PathBuf>, out: Option<PathBuf>) -> Result<(), ExitCode> {
    let case = load(&case_path)?;
    if case.seas.is_empty() {
        eprintln!(
            "error: {}: sweep: give at least one [[sea]]",
            case.file.display()
        );
        return Err(ExitCode::from(1));
    }
    let n = ssmlp::sweep::count(&case);
    let bar = ProgressBar::new(ssmlp::sweep::groups(&case) as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} soil × embedment × tide groups ({eta} left)",
        )
        .map_or_else(
            |_| ProgressStyle::default_bar(),
            |s| s.progress_chars("=> "),
        ),
    );
    let t = std::time::Instant::now();
    let rows = ssmlp::sweep::run(&case, &|| bar.inc(1)).map_err(failed)?;
    bar.finish_and_clear();
    let csv = ssmlp::sweep::csv(&case, &rows).map_err(failed)?;
    let svg = ssmlp::sweep::summary_plot(&case, &rows).map_err(failed)?;
    let dir = out_dir(&out, &case_path, "-sweep");
    write(
        &dir,
        &[
            ("sweep.csv".into(), csv),
            ("sweep_summary.svg".into(), svg.into_bytes()),
        ],
    )?;
    let worst = rows
        .iter()
        .max_by(|a, b| a.design_ratio.abs().total_cmp(&b.design_ratio.abs()));
    println!(
        "{n} conditions in {:.2} s on {} threads; wrote sweep.csv and sweep_summary.svg to {}",
        t.elapsed().as_secs_f64(),
        rayon::current_num_threads(),
        dir.display()
    );
    if let Some(w) = worst {
        let u = case.units;
        let at = if w.aground {
            format!(
                "{} at embedment {:.2} {}",
                w.soil,
                u.len(w.embedment_m),
                u.length()
            )
        } else {
            "afloat".to_string()
        };
        println!(
            "worst: {at}, heading {:.0}°, tide {:.2} {}: total BM {:.1} {} = {:.0} % of design",
            w.heading_rad.to_degrees(),
            u.len(w.tide_m),
            u.length(),
            u.moment_of(w.bm_total.0),
            u.moment(),
            100.0 * w.design_ratio
        );
    }
    Ok(())
}

fn tide(case_path: Option<PathBuf>, out: Option<PathBuf>) -> Result<(), ExitCode> {
    let case = load(&case_path)?;
    if case.grounding.is_none() {
        eprintln!(
            "error: {}: tide: the case has no [grounding]",
            case.file.display()
        );
        return Err(ExitCode::from(1));
    }
    let st = analysis::statics(&case).map_err(failed)?;
    let text = ssmlp::report::tide_report(&case, &st);
    let csv = ssmlp::tables::tide_table(&case, &st.tide).map_err(failed)?;
    let svg = ssmlp::plots::r_vs_tide(&case, &st.tide, st.refloat_m).map_err(failed)?;
    let dir = out_dir(&out, &case_path, "-tide");
    write(
        &dir,
        &[
            ("tide.txt".into(), text.clone().into_bytes()),
            csv,
            ("r_vs_tide.svg".into(), svg.into_bytes()),
        ],
    )?;
    print!("{text}");
    eprintln!(
        "wrote tide.txt, r_vs_tide.csv and r_vs_tide.svg to {}",
        dir.display()
    );
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let r = match cli.command {
        None => run(None, None, false),
        Some(Command::Run { case, out, quiet }) => run(case, out, quiet),
        Some(Command::Check { case }) => check(case),
        Some(Command::Sweep { case, out }) => sweep(case, out),
        Some(Command::Tide { case, out }) => tide(case, out),
        Some(Command::Paper) => {
            paper_print::paper_printout();
            Ok(())
        }
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(c) => c,
    }
}

//! `ssmlp`: the command-line program. `ssmlp run CASE.toml` writes a report, CSV
//! tables, SVG plots and WAMIT files; with no case (and with no command at all: `cargo run
//! --release`) it runs the built-in paper box barge. `ssmlp check` validates a case, `ssmlp
//! sweep` runs soils × embedments × headings × seas × tides in parallel, `ssmlp tide` gives
//! the reaction over a tide table with the refloat level and lightering what-ifs, `ssmlp
//! simulate` runs one sea in the time domain with a contact that can lift off, and `ssmlp
//! paper` prints the paper's two cases in its units.
//!
//! Exit codes: [`EXIT_CODES`] (printed by `--help`).

mod paper_print;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};

use ssmlp::analysis;
use ssmlp::case::Case;
use ssmlp::output;

/// The exit codes, in the order `--help` lists them.
const EXIT_CODES: [(u8, &str); 5] = [
    (0, "done"),
    (1, "the case is invalid (nothing written)"),
    (2, "bad command line"),
    (3, "the analysis failed (nothing written)"),
    (4, "the output could not be written"),
];
const EXIT_INVALID_CASE: u8 = EXIT_CODES[1].0;
const EXIT_ANALYSIS: u8 = EXIT_CODES[3].0;
const EXIT_OUTPUT: u8 = EXIT_CODES[4].0;

/// Examples shown by `--help`.
const EXAMPLES: &str = "Examples:
  ssmlp                         run the built-in case (the paper's box barge aground)
  ssmlp run cases/barge.toml    run a case: report, tables, plots in ssmlp-out/barge
  ssmlp check my-ship.toml      check a case file, write nothing
  ssmlp tide my-ship.toml -q    tide table, refloat level and lightering, quietly
  ssmlp sweep my-ship.toml      soils x embedments x headings x seas x tides
  ssmlp simulate cases/barge.toml --heading 90 --hours 3
                                time domain: lift-off and pounding in the first sea";

#[derive(Parser)]
#[command(
    name = "ssmlp",
    version,
    about = "Stranded Ship Motion and Loads Program: motions and loads of a ship aground in waves",
    long_about = "Stranded Ship Motion and Loads Program: motions and loads of a ship aground in \
                  waves. With no command, `ssmlp` runs the built-in case (the paper's box barge \
                  aground on a shelf) as `ssmlp run` does."
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Print only errors: no report on the terminal, no progress, no summary lines.
    #[arg(long, short, global = true)]
    quiet: bool,
}

/// `--help`'s text after the options: the examples and the exit codes.
fn after_help() -> String {
    let mut s = String::from(EXAMPLES);
    s.push_str("\n\nExit codes:");
    for (code, what) in EXIT_CODES {
        s.push_str(&format!("\n  {code}  {what}"));
    }
    s
}

/// Where a command writes its folder, and whether it may replace another run's.
#[derive(clap::Args, Default)]
struct OutArgs {
    /// Output folder (default: ssmlp-out/<case name>, with -sweep, -tide or -simulate for
    /// those commands). It is replaced whole when it is empty or holds this same command's
    /// output for this same case file; a folder of files that are not an ssmlp run's is
    /// always refused.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Replace the folder even when it holds another ssmlp run's output (another case, or
    /// another command).
    #[arg(long)]
    force: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Run a case: report, CSV tables, SVG plots, WAMIT exports (no case: the built-in paper barge).
    Run {
        /// The case file (TOML); leave out for the built-in paper box barge.
        case: Option<PathBuf>,
        #[command(flatten)]
        out: OutArgs,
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
        #[command(flatten)]
        out: OutArgs,
    },
    /// The ground reaction over the tide table, the refloat level and lightering what-ifs.
    Tide {
        /// The case file (TOML); leave out for the built-in paper box barge.
        case: Option<PathBuf>,
        #[command(flatten)]
        out: OutArgs,
    },
    /// The time domain: one sea from one heading, with a contact that can lift off and pound.
    Simulate {
        /// The case file (TOML); leave out for the built-in paper box barge.
        case: Option<PathBuf>,
        #[command(flatten)]
        args: SimulateArgs,
        #[command(flatten)]
        out: OutArgs,
    },
    /// Print the paper's two cases in its units: the statics, soil and wave tables.
    Paper,
}

fn load(case: &Option<PathBuf>) -> Result<Case, ExitCode> {
    let c = match case {
        Some(p) => Case::load(p),
        None => Case::built_in(),
    }
    .and_then(|mut c| c.check().map(|()| c));
    let c = c.map_err(|e| {
        eprintln!("error: {e}");
        ExitCode::from(EXIT_INVALID_CASE)
    })?;
    // Warnings are not progress: `-q` keeps them.
    for w in &c.warnings {
        eprintln!("warning: {w}");
    }
    Ok(c)
}

/// The output folder: `--out`, or `ssmlp-out/<case name>` with `-<command>` after it for
/// every command but `run` (each its own folder, since a folder is replaced whole by the
/// next run that writes it).
fn out_dir(out: &OutArgs, case: &Option<PathBuf>, command: &str) -> PathBuf {
    out.out.clone().unwrap_or_else(|| {
        let stem = case
            .as_ref()
            .and_then(|p| p.file_stem())
            .map_or("barge".into(), |s| s.to_string_lossy().into_owned());
        let suffix = if command == "run" {
            String::new()
        } else {
            format!("-{command}")
        };
        Path::new("ssmlp-out").join(format!("{stem}{suffix}"))
    })
}

/// Write the files of `command`'s run on `case` to its folder (docs/outputs.md); the folder.
fn write(
    out: &OutArgs,
    case: &Option<PathBuf>,
    command: &str,
    files: &[(String, Vec<u8>)],
) -> Result<PathBuf, ExitCode> {
    let dir = out_dir(out, case, command);
    let run = output::RunId::new(command, case.as_deref());
    output::write_all(&dir, files, &run, out.force).map_err(|e| {
        eprintln!("error: {e}");
        ExitCode::from(EXIT_OUTPUT)
    })?;
    Ok(dir)
}

fn failed(e: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(EXIT_ANALYSIS)
}

fn run(case_path: Option<PathBuf>, out: OutArgs, quiet: bool) -> Result<(), ExitCode> {
    let case = load(&case_path)?;
    let results = analysis::run(&case).map_err(failed)?;
    let files = output::run_files(&case, &results).map_err(failed)?;
    let dir = write(&out, &case_path, "run", &files)?;
    if !quiet {
        if let Some((_, report)) = files.iter().find(|(n, _)| n == output::REPORT) {
            print!("{}", String::from_utf8_lossy(report));
        }
    }
    if !quiet {
        eprintln!("wrote {} files to {}", files.len(), dir.display());
    }
    Ok(())
}

fn check(path: PathBuf, quiet: bool) -> Result<(), ExitCode> {
    let case = load(&Some(path.clone()))?;
    if quiet {
        return Ok(());
    }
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
        case.waves.grid.omegas.len(),
        case.waves.grid.headings.len(),
        case.seas.len(),
        ssmlp::sweep::count(&case)
    );
    Ok(())
}

fn sweep(case_path: Option<PathBuf>, out: OutArgs, quiet: bool) -> Result<(), ExitCode> {
    let case = load(&case_path)?;
    if case.seas.is_empty() {
        eprintln!(
            "error: {}: sweep: give at least one [[sea]]",
            case.file.display()
        );
        return Err(ExitCode::from(EXIT_INVALID_CASE));
    }
    let n = ssmlp::sweep::count(&case);
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(ssmlp::sweep::groups(&case) as u64)
    };
    // No time left is shown until a group has finished: before that it would be a guess.
    let style = |template: &str| {
        ProgressStyle::with_template(template).map_or_else(
            |_| ProgressStyle::default_bar(),
            |s| s.progress_chars("=> "),
        )
    };
    bar.set_style(style(
        "{elapsed_precise} [{bar:40}] {pos}/{len} soil × embedment × tide groups (estimating)",
    ));
    let timed = std::sync::Once::new();
    let t = std::time::Instant::now();
    let rows = ssmlp::sweep::run(&case, &|| {
        bar.inc(1);
        timed.call_once(|| {
            bar.set_style(style(
                "{elapsed_precise} [{bar:40}] {pos}/{len} soil × embedment × tide groups ({eta} left)",
            ))
        });
    })
    .map_err(failed)?;
    bar.finish_and_clear();
    let csv = ssmlp::sweep::csv(&case, &rows).map_err(failed)?;
    let svg = ssmlp::sweep::summary_plot(&case, &rows).map_err(failed)?;
    let dir = write(
        &out,
        &case_path,
        "sweep",
        &[
            ("sweep.csv".into(), csv),
            ("sweep_summary.svg".into(), svg.into_bytes()),
        ],
    )?;
    if quiet {
        return Ok(());
    }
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

fn tide(case_path: Option<PathBuf>, out: OutArgs, quiet: bool) -> Result<(), ExitCode> {
    let case = load(&case_path)?;
    if case.grounding.is_none() {
        eprintln!(
            "error: {}: tide: the case has no [grounding]",
            case.file.display()
        );
        return Err(ExitCode::from(EXIT_INVALID_CASE));
    }
    let st = analysis::statics(&case).map_err(failed)?;
    let text = ssmlp::report::tide_report(&case, &st);
    let csv = ssmlp::tables::tide_table(&case, &st.tide).map_err(failed)?;
    let svg = ssmlp::plots::r_vs_tide(&case, &st).map_err(failed)?;
    let dir = write(
        &out,
        &case_path,
        "tide",
        &[
            ("tide.txt".into(), text.clone().into_bytes()),
            csv,
            ("r_vs_tide.svg".into(), svg.into_bytes()),
        ],
    )?;
    if !quiet {
        print!("{text}");
        eprintln!(
            "wrote tide.txt, r_vs_tide.csv and r_vs_tide.svg to {}",
            dir.display()
        );
    }
    Ok(())
}

/// `ssmlp simulate`'s options.
#[derive(clap::Args)]
struct SimulateArgs {
    /// The sea, by its name in the case (default: the first [[sea]]).
    #[arg(long)]
    sea: Option<String>,
    /// Heading, degrees (90 beam, 180 head; default: the case's first heading).
    #[arg(long)]
    heading: Option<f64>,
    /// Length of the record after the ramp, hours (default: [simulation] hours, or the
    /// case's storm duration).
    #[arg(long)]
    hours: Option<f64>,
    /// The sea's seed (default: [simulation] seed, or 1).
    #[arg(long)]
    seed: Option<u64>,
    /// Keep every spring closed: the linear contact of the frequency domain.
    #[arg(long)]
    no_lift_off: bool,
}

fn simulate(
    case_path: Option<PathBuf>,
    args: SimulateArgs,
    out: OutArgs,
    quiet: bool,
) -> Result<(), ExitCode> {
    let case = load(&case_path)?;
    let invalid = |what: String| {
        eprintln!("error: {}: simulate: {what}", case.file.display());
        ExitCode::from(EXIT_INVALID_CASE)
    };
    let sea = match &args.sea {
        None if case.seas.is_empty() => return Err(invalid("give at least one [[sea]]".into())),
        None => 0,
        Some(name) => case
            .seas
            .iter()
            .position(|s| &s.name == name)
            .ok_or_else(|| {
                let names: Vec<_> = case
                    .seas
                    .iter()
                    .map(|s| format!("\"{}\"", s.name))
                    .collect();
                invalid(format!(
                    "no sea named \"{name}\": the case has {}",
                    names.join(", ")
                ))
            })?,
    };
    let heading_rad = match args.heading {
        Some(h) if h.is_finite() => h.to_radians(),
        Some(h) => return Err(invalid(format!("--heading {h}: give degrees"))),
        None => case.waves.grid.headings.first().copied().unwrap_or(0.0),
    };
    let duration_s = match args.hours {
        Some(h) if h.is_finite() && h > 0.0 && h <= 1000.0 => h * 3600.0,
        Some(h) => {
            return Err(invalid(format!(
                "--hours {h}: give a number of hours > 0, at most 1000"
            )))
        }
        None => case.simulation.duration_s,
    };
    let req = ssmlp::simulate::Request {
        sea,
        heading_rad,
        duration_s,
        seed: args.seed.unwrap_or(case.simulation.seed),
        lift_off: case.simulation.lift_off && !args.no_lift_off,
    };
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(1000)
    };
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] simulating ({eta} left)")
            .map_or_else(
                |_| ProgressStyle::default_bar(),
                |s| s.progress_chars("=> "),
            ),
    );
    let run = ssmlp::simulate::run(&case, &req, &|f| bar.set_position((1000.0 * f) as u64))
        .map_err(failed)?;
    bar.finish_and_clear();
    let files = ssmlp::simulate::files(&case, &run).map_err(failed)?;
    let dir = write(&out, &case_path, "simulate", &files)?;
    if !quiet {
        if let Some((_, text)) = files.iter().find(|(n, _)| n == ssmlp::simulate::FILES[0]) {
            print!("{}", String::from_utf8_lossy(text));
        }
        eprintln!("wrote {} files to {}", files.len(), dir.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let matches = Cli::command().after_help(after_help()).get_matches();
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(c) => c,
        Err(e) => e.exit(),
    };
    let quiet = cli.quiet;
    let r = match cli.command {
        None => run(None, OutArgs::default(), quiet),
        Some(Command::Run { case, out }) => run(case, out, quiet),
        Some(Command::Check { case }) => check(case, quiet),
        Some(Command::Sweep { case, out }) => sweep(case, out, quiet),
        Some(Command::Tide { case, out }) => tide(case, out, quiet),
        Some(Command::Simulate { case, args, out }) => simulate(case, args, out, quiet),
        Some(Command::Paper) => {
            if !quiet {
                paper_print::paper_printout();
            }
            Ok(())
        }
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(c) => c,
    }
}

//! The project's main result: the paper's three path-following strategies through the two
//! FMUs (dist/CiscreaAuv.fmu, dist/SmrcController.fmu) and the co-simulation master
//! (shared/design/smrc.md, "The result that the project must reproduce").
//!
//! ```text
//! cargo run --release --example paper_comparison -- [--path benchmark] [--e-max 0.25]
//!     [--speed-nominal 1.0] [--step 0.01] [--dist dist] [--out examples/output]
//! ```
//! Prints the table, writes one CSV per run (the bisection's runs in `bisection/`) and the
//! figures (SVG) into the output folder.

mod comparison;
mod plots;

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use comparison::{Case, Comparison, Fmus, Strategy};

/// Points on the reference path for the figure, per metre of path.
const REFERENCE_POINTS_PER_M: f64 = 20.0;

struct Args {
    case: Case,
    dist: PathBuf,
    out: PathBuf,
}

fn parse_args() -> Result<Args, String> {
    let mut case = Case::new(
        smrc_control::path::BENCHMARK.name,
        smrc_control::params::DEFAULT_E_MAX_M,
    );
    let mut dist = comparison::dist_dir();
    let mut out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/output");
    let mut args = std::env::args().skip(1);
    let number = |name: &str, value: Option<String>| -> Result<f64, String> {
        let value = value.ok_or_else(|| format!("{name} needs a value"))?;
        value
            .parse()
            .map_err(|_| format!("{name}: \"{value}\" is not a number"))
    };
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--path" => case.path = args.next().ok_or("--path needs a value")?,
            "--e-max" => case.e_max_m = number("--e-max", args.next())?,
            "--speed-nominal" => case.speed_nominal_m_s = number("--speed-nominal", args.next())?,
            "--step" => case.step_s = Some(number("--step", args.next())?),
            "--dist" => dist = args.next().ok_or("--dist needs a value")?.into(),
            "--out" => out = args.next().ok_or("--out needs a value")?.into(),
            "-h" | "--help" => {
                return Err("usage: paper_comparison [--path NAME|INLINE] [--e-max M] \
                            [--speed-nominal M_S] [--step S] [--dist DIR] [--out DIR]"
                    .to_string());
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok(Args { case, dist, out })
}

/// The reference path as (east, north) points.
fn reference_points(path: &str) -> Result<Vec<(f64, f64)>, String> {
    let path = smrc_control::path::load_path(path, None).map_err(|e| e.to_string())?;
    let count = (path.length_m() * REFERENCE_POINTS_PER_M).ceil().max(2.0) as usize;
    Ok((0..=count)
        .map(|i| {
            let sample = path.sample(path.length_m() * i as f64 / count as f64);
            (sample.position_m.y, sample.position_m.x)
        })
        .collect())
}

fn write_csvs(comparison: &Comparison, out: &std::path::Path) -> Result<usize, String> {
    let bisection_dir = out.join("bisection");
    std::fs::create_dir_all(&bisection_dir).map_err(|e| e.to_string())?;
    let mut count = 0;
    for run in &comparison.runs {
        let file = out.join(format!("{}.csv", run.strategy.stem()));
        run.result.write_csv(&file).map_err(|e| e.to_string())?;
        count += 1;
    }
    for (k, (speed, _, result)) in comparison.bisection.iter().enumerate() {
        let file = bisection_dir.join(format!("run{:02}_fixed_{speed:.4}_m_s.csv", k + 1));
        result.write_csv(&file).map_err(|e| e.to_string())?;
        count += 1;
    }
    Ok(count)
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("paper_comparison: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), String> {
    let args = parse_args()?;
    let started = Instant::now();
    let fmus = Fmus::load(&args.dist)?;
    println!(
        "Strategy (1): bisection on the fixed speed in [{}, {}] m/s, to {} m/s:",
        comparison::BISECTION_LOWER_M_S,
        args.case.speed_nominal_m_s,
        comparison::BISECTION_TOLERANCE_M_S
    );
    let comparison = comparison::compare(&fmus, &args.case, |line| println!("{line}"))?;
    println!();
    print!("{}", comparison::table(&comparison));
    std::fs::create_dir_all(&args.out).map_err(|e| e.to_string())?;
    let csvs = write_csvs(&comparison, &args.out)?;
    let reference = reference_points(&args.case.path)?;
    let figures = plots::all(&comparison, &reference, &args.out).map_err(|e| e.to_string())?;
    println!(
        "\nwrote {csvs} CSV files and {} figures to {} ({:.1} s)",
        figures.len(),
        args.out.display(),
        started.elapsed().as_secs_f64()
    );
    for figure in figures {
        println!("  {figure}");
    }
    let smrc = comparison.run_of(Strategy::Smrc);
    if smrc.metrics.max_tracking_error_m > args.case.e_max_m {
        println!(
            "note: SMRC's max error exceeds e_max by {:.1} % (chattering overshoot, smrc.md)",
            100.0 * (smrc.metrics.max_tracking_error_m / args.case.e_max_m - 1.0)
        );
    }
    Ok(())
}

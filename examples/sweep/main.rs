//! Monte-Carlo sweeps of the closed loop through the FMUs (docs/sweeps.md): N missions of the
//! benchmark on plants drawn around the nominal Ciscrea, each flown by the paper's three
//! strategies (fixed-safe at the nominal plant's bisected speed, fixed-fast at speed_nominal,
//! SMRC), through `dist/SmrcController.fmu` and `dist/CiscreaAuv.fmu` with the cosim-master
//! library, in parallel.
//!
//! ```text
//! cargo run --release --example sweep -- --config sweeps/default.toml --missions 1000 \
//!     --out sweep-out/ [--jobs N] [--shard K/N] [--seed S] [--dist DIR] [--no-progress]
//! cargo run --release --example sweep -- merge --out sweep-out/merged A.csv B.csv ...
//! ```
//! Writes `missions.csv` (one row per mission and strategy), `summary.md`, and the histograms
//! `completion_time.svg` and `max_error.svg` into the output folder.

mod config;
mod engine;
mod plots;
mod rows;
mod runner;
mod summary;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use config::Config;
use engine::{Plan, Shard};
use rows::Row;
use runner::{Fmus, Mission};

const USAGE: &str = "usage: sweep [run] --config FILE --missions N --out DIR [--jobs N] \
    [--shard K/N] [--seed S] [--dist DIR] [--no-progress]\n       sweep merge --out DIR \
    SHARD.csv...";
/// The CSV of every mission and strategy, in the output folder.
pub const MISSIONS_CSV: &str = "missions.csv";
pub const SUMMARY_MD: &str = "summary.md";

struct RunArgs {
    config: PathBuf,
    missions: u64,
    out: PathBuf,
    jobs: usize,
    shard: Shard,
    seed: Option<u64>,
    dist: PathBuf,
    progress: bool,
}

fn dist_dir() -> PathBuf {
    std::env::var_os("COSIM_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("dist"))
}

fn value<T: std::str::FromStr>(name: &str, value: Option<String>) -> Result<T, String> {
    let text = value.ok_or_else(|| format!("{name} needs a value"))?;
    text.parse()
        .map_err(|_| format!("{name}: {text:?} is not a valid value"))
}

fn parse_run(args: impl Iterator<Item = String>) -> Result<RunArgs, String> {
    let mut args = args;
    let mut config = None;
    let mut missions = None;
    let mut out = None;
    let mut run = RunArgs {
        config: PathBuf::new(),
        missions: 0,
        out: PathBuf::new(),
        jobs: std::thread::available_parallelism().map_or(1, |n| n.get()),
        shard: Shard::ALL,
        seed: None,
        dist: dist_dir(),
        progress: true,
    };
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--config" => config = Some(value::<PathBuf>("--config", args.next())?),
            "--missions" => missions = Some(value::<u64>("--missions", args.next())?),
            "--out" => out = Some(value::<PathBuf>("--out", args.next())?),
            "--jobs" => run.jobs = value::<usize>("--jobs", args.next())?.max(1),
            "--shard" => run.shard = Shard::parse(&value::<String>("--shard", args.next())?)?,
            "--seed" => run.seed = Some(value("--seed", args.next())?),
            "--dist" => run.dist = value("--dist", args.next())?,
            "--no-progress" => run.progress = false,
            "-h" | "--help" => return Err(USAGE.to_string()),
            other => return Err(format!("unknown argument {other}\n{USAGE}")),
        }
    }
    run.config = config.ok_or(format!("--config is required\n{USAGE}"))?;
    run.missions = missions.ok_or(format!("--missions is required\n{USAGE}"))?;
    run.out = out.ok_or(format!("--out is required\n{USAGE}"))?;
    Ok(run)
}

/// `missions.csv`, `summary.md` and the histograms; returns the summary table.
fn write_outputs(rows: &[Row], out: &Path) -> Result<String, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    rows::write_csv(&out.join(MISSIONS_CSV), rows)?;
    let e_max = rows.first().map_or(f64::NAN, |r| r.e_max_m);
    let missions = rows
        .iter()
        .map(|r| r.params.index)
        .collect::<std::collections::BTreeSet<_>>();
    let table = summary::table(&summary::summarize(rows), e_max);
    let text = format!(
        "# Sweep summary\n\n{} missions, three strategies each (rows in {MISSIONS_CSV}).\n\n{table}",
        missions.len()
    );
    std::fs::write(out.join(SUMMARY_MD), &text).map_err(|e| e.to_string())?;
    if !rows.is_empty() {
        plots::histograms(rows, e_max, out).map_err(|e| format!("histograms: {e}"))?;
    }
    Ok(table)
}

fn run(args: RunArgs) -> Result<(), String> {
    let mut config = Config::load(&args.config)?;
    if let Some(seed) = args.seed {
        config.seed = seed;
    }
    let started = Instant::now();
    let fmus = Fmus::load(&args.dist)?;
    let mission = Mission::of(&config)?;
    let speeds = engine::speeds(&fmus, &config, &mission)?;
    let bisected = started.elapsed().as_secs_f64();
    println!(
        "path {} ({:.2} m), e_max {} m; fixed-safe speed {:.4} m/s (nominal plant), \
         speed_nominal {} m/s; shard {}/{}, {} jobs",
        mission.path,
        mission.length_m,
        mission.e_max_m,
        speeds.fixed_safe_m_s,
        speeds.nominal_m_s,
        args.shard.k,
        args.shard.n,
        args.jobs
    );
    let plan = Plan {
        config,
        missions: args.missions,
        shard: args.shard,
        jobs: args.jobs,
        progress: args.progress,
    };
    let flying = Instant::now();
    let rows = engine::run(&fmus, &plan, &speeds)?;
    let flown = flying.elapsed().as_secs_f64();
    let table = write_outputs(&rows, &args.out)?;
    print!("{table}");
    println!(
        "{} missions x 3 strategies in {flown:.2} s ({:.1} ms per mission and worker), after \
         {bisected:.2} s of set-up and bisection; {:.2} s in all; wrote {}",
        rows.len() / 3,
        1e3 * flown * args.jobs as f64 / (rows.len() / 3).max(1) as f64,
        started.elapsed().as_secs_f64(),
        args.out.display()
    );
    Ok(())
}

fn merge(args: impl Iterator<Item = String>) -> Result<(), String> {
    let mut out = None;
    let mut inputs = Vec::new();
    let mut args = args;
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--out" => out = Some(value::<PathBuf>("--out", args.next())?),
            "-h" | "--help" => return Err(USAGE.to_string()),
            other => inputs.push(PathBuf::from(other)),
        }
    }
    let out = out.ok_or(format!("--out is required\n{USAGE}"))?;
    if inputs.is_empty() {
        return Err(format!("merge needs shard CSV files\n{USAGE}"));
    }
    let parts = inputs
        .iter()
        .map(|p| rows::read_csv(p))
        .collect::<Result<Vec<_>, _>>()?;
    let rows = engine::merge(parts)?;
    let table = write_outputs(&rows, &out)?;
    print!("{table}");
    println!(
        "merged {} files, {} rows, into {}",
        inputs.len(),
        rows.len(),
        out.display()
    );
    Ok(())
}

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1).peekable();
    let result = match args.peek().map(String::as_str) {
        Some("merge") => merge(args.skip(1)),
        Some("run") => parse_run(args.skip(1)).and_then(run),
        _ => parse_run(args).and_then(run),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("sweep: {message}");
            ExitCode::FAILURE
        }
    }
}

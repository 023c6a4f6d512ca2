//! SMRC on constant curvature (docs/smrc.md, "Constant curvature"): the family's circle of
//! radius 2 m at e_max 0.1 m, nominal plant. Prints T1b (the best fixed speed that keeps the
//! bound, by bisection) against T3, and SMRC's reference speed lambda_dot over the lap, one
//! line per second (mean, min and max of the samples, the share of samples with the
//! switching on, the largest error), and writes every sample to a CSV.
//!
//! `cargo run --release --example circle -- [--radius 2] [--e-max 0.1] [--out FILE]`
//! (needs dist/: scripts/dist).

use std::error::Error;
use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Parser;
use cosim_master::VariablePath;
use cosim_master::conformance::CONTROLLER;
use mission::bisection::{Bisection, bisect_fixed_speed};
use mission::evaluation::Settings;
use mission::family::circle_path;
use mission::flight::controller;
use mission::{Fmus, LoopOptions, Mission, MissionLoop, Strategy};

/// The recorded columns of the SMRC run besides time.
const COLUMNS: [&str; 4] =
    ["lambda_dot", controller::TRACKING_ERROR, controller::SMRC_ACTIVE, "lambda"];

#[derive(Parser)]
#[command(name = "circle")]
struct Args {
    /// The circle's radius, m.
    #[arg(long, value_name = "M", default_value_t = 2.0)]
    radius: f64,
    /// The tracking error bound e_max, m.
    #[arg(long, value_name = "M", default_value_t = 0.1)]
    e_max: f64,
    /// The CSV of the SMRC run's samples.
    #[arg(long, value_name = "FILE",
          default_value_os_t = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/output/circle_smrc.csv"))]
    out: PathBuf,
    #[arg(long, default_value_os_t = mission::flight::dist_dir())]
    dist: PathBuf,
}

fn main() -> Result<(), Box<dyn Error>> {
    let args = Args::parse();
    let settings = Settings::default();
    let fmus = Fmus::load(&args.dist)?;
    let path = circle_path(args.radius, 1.0);
    let mission = Mission::new(&path, args.e_max, settings.time_limit)?;
    let length_m = mission.length_m;
    let record = COLUMNS.iter().map(|name| VariablePath::new(CONTROLLER, name)).collect();
    let options = LoopOptions { step_s: Some(settings.step_s), record, ..LoopOptions::default() };
    let mut flights = MissionLoop::new(&fmus, mission, &options)?;
    let search = Bisection {
        lower_m_s: settings.bisection_lower_m_s,
        upper_m_s: settings.speed_nominal_m_s,
        tolerance_m_s: settings.bisection_tolerance_m_s,
        criterion: Strategy::FixedSafe.fixed_speed_criterion(args.e_max).expect("fixed"),
    };
    let best = bisect_fixed_speed(&search, |v| flights.fly(Strategy::FixedSafe, v))
        .map_err(mission::MissionError::from)?;
    let (smrc, run) = flights.fly_recorded(Strategy::Smrc, settings.speed_nominal_m_s)?;
    let t1b = best.metrics.completion_time_s.ok_or("(1b) did not complete")?;
    let t3 = smrc.completion_time_s.ok_or("SMRC did not complete")?;
    println!(
        "circle of radius {} m (L = {length_m:.2} m), e_max {} m, nominal plant",
        args.radius, args.e_max
    );
    println!(
        "(1b) fixed {:.3} m/s: T1b {t1b:.1} s, max error {:.4} m",
        best.speed_m_s, best.metrics.max_tracking_error_m
    );
    println!(
        "(3) SMRC: T3 {t3:.1} s, max error {:.4} m, switching on {:.1} s; T3/T1b {:.3}; mean speed L/T3 {:.3} m/s",
        smrc.max_tracking_error_m,
        smrc.smrc_active_time_s,
        t3 / t1b,
        length_m / t3
    );
    let column = |name: &str| {
        run.column_index(&format!("{CONTROLLER}.{name}")).ok_or(format!("column {name}"))
    };
    let [speed, error, active, lambda] = COLUMNS.map(column);
    let (speed, error, active, lambda) = (speed?, error?, active?, lambda?);
    let mut csv = String::from("time,lambda,lambda_dot,tracking_error,smrc_active\n");
    let mut second: Vec<(f64, f64, bool)> = Vec::new();
    let mut current_second = 0;
    println!("\n  t (s) | lambda_dot mean  min    max  (m/s) | switching on | max error (m)");
    let flush = |s: usize, samples: &mut Vec<(f64, f64, bool)>| {
        if samples.is_empty() {
            return;
        }
        let n = samples.len() as f64;
        let mean = samples.iter().map(|x| x.0).sum::<f64>() / n;
        let min = samples.iter().map(|x| x.0).fold(f64::INFINITY, f64::min);
        let max = samples.iter().map(|x| x.0).fold(f64::NEG_INFINITY, f64::max);
        let on = samples.iter().filter(|x| x.2).count() as f64 / n;
        let err = samples.iter().map(|x| x.1).fold(0.0, f64::max);
        println!(
            "  {s:5} | {mean:15.3} {min:6.3} {max:6.3}       | {:11.0} % | {err:.4}",
            100.0 * on
        );
        samples.clear();
    };
    for i in 1..run.rows() {
        let row = run.row(i);
        let t = row[0];
        if t > t3 {
            break;
        }
        writeln!(csv, "{t},{},{},{},{}", row[lambda], row[speed], row[error], row[active])?;
        let s = t.floor() as usize;
        if s != current_second {
            flush(current_second, &mut second);
            current_second = s;
        }
        second.push((row[speed], row[error], row[active] != 0.0));
    }
    flush(current_second, &mut second);
    if let Some(dir) = args.out.parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(&args.out, csv)?;
    println!("samples: {}", args.out.display());
    Ok(())
}

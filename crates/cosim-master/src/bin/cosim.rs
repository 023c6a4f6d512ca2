//! `cosim`: run a plant and a controller FMU in closed loop, or check that a controller FMU
//! can drive the CiscreaAuv plant. See docs/master.md.

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use cosim_master::conformance::{self, CONTROLLER, PLANT};
use cosim_master::{
    CoSimulation, Connection, Fmu, Order, RealTime, Recording, StopCondition, StopReason,
    VariablePath,
};

/// The exit code of a run stopped by SIGINT (Ctrl-C), SIGTERM or SIGHUP: 128 + 2, the code
/// a shell reports for a process killed by SIGINT, so that scripts see an interruption.
const EXIT_INTERRUPTED: u8 = 130;

const USAGE: &str = "\
usage:
  cosim run --plant PLANT.fmu --controller CONTROLLER.fmu [--fmu NAME=FILE.fmu ...]
            [--param INSTANCE.VAR=VALUE ...] [--connect 'A.OUT -> B.IN' ...]
            [--step SECONDS] [--stop SECONDS] [--until INSTANCE.BOOLEAN] [--jacobi]
            [--record INSTANCE.VAR,...] [--out results.csv]
            [--realtime] [--speed-factor FACTOR] [--log-overruns]
  cosim check --controller CONTROLLER.fmu [--plant PLANT.fmu]
  cosim info FILE.fmu

run:   instances `controller` then `plant` (then any --fmu, in order), same-named outputs and
       inputs connected, Gauss-Seidel in that order unless --jacobi; records every output.
       --realtime paces the steps to the wall clock (--speed-factor 2: twice as fast as
       real time; it implies --realtime) and reports the overruns (--log-overruns: each
       one as it happens). Ctrl-C (SIGINT) or SIGTERM stops the run after the current step,
       writes what it has and exits with code 130 (a second signal exits at once).
check: the conformance check of a controller against the CiscreaAuv contract; exit code 0
       if it CONFORMS, 1 if not.";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let outcome = match args.first().map(String::as_str) {
        Some("run") => run(&args[1..]),
        Some("check") => check(&args[1..]),
        Some("info") => info(&args[1..]),
        Some("-h" | "--help" | "help") => {
            println!("{USAGE}");
            Ok(ExitCode::SUCCESS)
        }
        _ => Err(format!("expected a command\n{USAGE}")),
    };
    match outcome {
        Ok(code) => code,
        Err(message) => {
            eprintln!("cosim: {message}");
            ExitCode::from(2)
        }
    }
}

/// `--name value` options, repeatable; positionals apart.
struct Options {
    pairs: Vec<(String, String)>,
    flags: Vec<String>,
    positionals: Vec<String>,
}

impl Options {
    fn parse(args: &[String], flags: &[&str], valued: &[&str]) -> Result<Options, String> {
        let mut options = Options {
            pairs: Vec::new(),
            flags: Vec::new(),
            positionals: Vec::new(),
        };
        let mut iter = args.iter();
        while let Some(arg) = iter.next() {
            if let Some(name) = arg.strip_prefix("--") {
                let (name, inline) = match name.split_once('=') {
                    Some((n, v)) => (n, Some(v.to_string())),
                    None => (name, None),
                };
                if flags.contains(&name) {
                    options.flags.push(name.to_string());
                } else if valued.contains(&name) {
                    let value = match inline {
                        Some(v) => v,
                        None => iter
                            .next()
                            .cloned()
                            .ok_or_else(|| format!("--{name} needs a value"))?,
                    };
                    options.pairs.push((name.to_string(), value));
                } else {
                    return Err(format!("unknown option --{name}\n{USAGE}"));
                }
            } else {
                options.positionals.push(arg.clone());
            }
        }
        Ok(options)
    }

    fn all(&self, name: &str) -> impl Iterator<Item = &str> {
        self.pairs
            .iter()
            .filter(move |(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    fn one(&self, name: &str) -> Option<&str> {
        self.all(name).last()
    }

    fn seconds(&self, name: &str) -> Result<Option<f64>, String> {
        self.one(name)
            .map(|v| {
                v.parse::<f64>()
                    .map_err(|_| format!("--{name}: \"{v}\" is not a number of seconds"))
            })
            .transpose()
    }

    fn has(&self, flag: &str) -> bool {
        self.flags.iter().any(|f| f == flag)
    }
}

fn load(path: &str) -> Result<Fmu, String> {
    Fmu::load(path).map_err(|e| e.to_string())
}

fn run(args: &[String]) -> Result<ExitCode, String> {
    let o = Options::parse(
        args,
        &["jacobi", "realtime", "log-overruns"],
        &[
            "plant",
            "controller",
            "fmu",
            "param",
            "connect",
            "step",
            "stop",
            "until",
            "record",
            "out",
            "speed-factor",
        ],
    )?;
    // First, so that a signal while the FMUs load also ends the run cleanly (at t_start).
    let interrupted = interrupt_flag()?;
    let mut sim = CoSimulation::new();
    let controller = o.one("controller").ok_or("run needs --controller")?;
    let plant = o.one("plant").ok_or("run needs --plant")?;
    let add = |sim: &mut CoSimulation, name: &str, path: &str| -> Result<(), String> {
        sim.add(name, load(path)?).map_err(|e| e.to_string())?;
        Ok(())
    };
    add(&mut sim, CONTROLLER, controller)?;
    add(&mut sim, PLANT, plant)?;
    for extra in o.all("fmu") {
        let (name, path) = extra
            .split_once('=')
            .ok_or_else(|| format!("--fmu {extra}: expected NAME=FILE.fmu"))?;
        add(&mut sim, name, path)?;
    }
    sim.connect_by_name();
    for connection in o.all("connect") {
        sim.connect(Connection::parse(connection).map_err(|e| e.to_string())?);
    }
    for assignment in o.all("param") {
        sim.set_assignment(assignment).map_err(|e| e.to_string())?;
    }
    if let Some(step) = o.seconds("step")? {
        sim.step_size(step);
    }
    if let Some(stop) = o.seconds("stop")? {
        sim.stop_time(stop);
    }
    if let Some(until) = o.one("until") {
        sim.until(StopCondition(
            VariablePath::parse(until).map_err(|e| e.to_string())?,
        ));
    }
    if let Some(list) = o.one("record") {
        let paths = list
            .split(',')
            .map(VariablePath::parse)
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| e.to_string())?;
        sim.record(Recording::Selected(paths));
    }
    if o.has("jacobi") {
        sim.order(Order::Jacobi);
    }
    let speed_factor = o
        .one("speed-factor")
        .map(|v| {
            v.parse::<f64>()
                .map_err(|_| format!("--speed-factor: \"{v}\" is not a number"))
        })
        .transpose()?;
    let realtime = (o.has("realtime") || speed_factor.is_some()).then(|| RealTime {
        speed_factor: speed_factor.unwrap_or(1.0),
        log_overruns: o.has("log-overruns"),
    });
    sim.realtime(realtime);
    sim.cancel_flag(interrupted);
    if let Some(realtime) = realtime {
        realtime
            .check()
            .map_err(|e| format!("--speed-factor: {e}"))?;
        eprintln!(
            "cosim: real time x{} to t = {} s; Ctrl-C stops the run and writes what it has",
            realtime.speed_factor,
            sim.effective_stop()
        );
    }
    let started = Instant::now();
    let result = sim.run().map_err(|e| e.to_string())?;
    let elapsed = started.elapsed();
    let why = match &result.stop_reason {
        StopReason::StopTime => "stop time".to_string(),
        StopReason::Condition(c) => format!("{c} became true"),
        StopReason::Terminated(i) => format!("{i} asked to terminate"),
        StopReason::Interrupted => "interrupted".to_string(),
    };
    println!(
        "{} steps of {} s to t = {} s ({why}), {:.3} s wall time",
        result.rows() - 1,
        sim.effective_step(),
        result.final_time(),
        elapsed.as_secs_f64()
    );
    if let Some(report) = &result.realtime {
        println!("{report}");
    }
    if let Some(out) = o.one("out") {
        let out = PathBuf::from(out);
        result.write_csv(&out).map_err(|e| e.to_string())?;
        println!(
            "wrote {} ({} columns, {} rows)",
            out.display(),
            result.columns().len(),
            result.rows()
        );
    }
    if result.stop_reason == StopReason::Interrupted {
        println!("interrupted at t = {} s", result.final_time());
        return Ok(ExitCode::from(EXIT_INTERRUPTED));
    }
    Ok(ExitCode::SUCCESS)
}

/// A flag that SIGINT, SIGTERM and SIGHUP set (the `ctrlc` crate's `termination` feature);
/// the run loop checks it before each step. A second signal exits at once, for an FMU that
/// hangs in a step (whatever the run had is then lost).
fn interrupt_flag() -> Result<Arc<AtomicBool>, String> {
    let flag = Arc::new(AtomicBool::new(false));
    let seen = Arc::clone(&flag);
    ctrlc::set_handler(move || {
        if seen.swap(true, Ordering::AcqRel) {
            std::process::exit(i32::from(EXIT_INTERRUPTED));
        }
    })
    .map_err(|e| format!("cannot install the Ctrl-C handler: {e}"))?;
    Ok(flag)
}

fn check(args: &[String]) -> Result<ExitCode, String> {
    let o = Options::parse(args, &[], &["controller", "plant"])?;
    let controller = o.one("controller").ok_or("check needs --controller")?;
    let report = conformance::check(controller.as_ref(), o.one("plant").map(AsRef::as_ref));
    println!("{report}");
    Ok(if report.conforms() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

fn info(args: &[String]) -> Result<ExitCode, String> {
    let o = Options::parse(args, &[], &[])?;
    let [path] = o.positionals.as_slice() else {
        return Err(format!("info needs one FMU\n{USAGE}"));
    };
    use std::io::Write;
    let fmu = load(path)?;
    let md = fmu.description();
    let mut out = std::io::stdout().lock();
    // A closed pipe (`cosim info X | head`) ends the listing quietly.
    let _ = writeln!(
        out,
        "{} (FMI {}, modelIdentifier {}, guid {})",
        md.model_name, md.fmi_version, md.co_simulation.model_identifier, md.guid
    );
    for v in &md.variables {
        let _ = writeln!(
            out,
            "  {:<24} {:<8} {:<20} {:<11} vr {:<4} {}",
            v.name,
            v.base_type.name(),
            format!("{:?}", v.causality),
            format!("{:?}", v.variability),
            v.value_reference,
            v.unit.as_deref().unwrap_or("")
        );
    }
    Ok(ExitCode::SUCCESS)
}

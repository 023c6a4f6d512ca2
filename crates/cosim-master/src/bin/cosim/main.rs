//! `cosim`: run a plant and a controller FMU in closed loop, check that a controller FMU can
//! drive the CiscreaAuv plant, or show what an FMU declares. See docs/master.md.

mod interrupts;
mod output;
mod show;
mod timing;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use clap::{Args, CommandFactory, FromArgMatches, Parser, Subcommand};
use cosim_master::archive::{ArchiveLimits, DEFAULT_MAX_ENTRIES, DEFAULT_MAX_UNPACKED_BYTES};
use cosim_master::conformance::{self, CONTROLLER, CheckOptions, PLANT};
use cosim_master::cosim::{
    CsvStream, DEFAULT_MAX_STEPS, DEFAULT_STEP_S, DEFAULT_STOP_S, parse_assignment,
};
use cosim_master::host::{self, HostRequest, HostState, PACED_TIMER_SLACK, Refusal};
use cosim_master::{
    CoSimError, CoSimulation, Connection, Fmu, LoadError, LoadOptions, Observer, Order, RealTime,
    Recording, Row, RunLimits, StepTiming, StopCondition, StopReason, VariablePath,
};

use interrupts::Interrupts;
use timing::{TimingCsv, TimingPaths};

/// The exit code of a run stopped by SIGINT (Ctrl-C), SIGTERM or SIGHUP: 128 + 2, the code
/// a shell reports for a process killed by SIGINT, so that scripts see an interruption.
const EXIT_INTERRUPTED: u8 = 130;
/// The exit code of a usage error or a failed run (clap's for usage errors too).
const EXIT_FAILED: u8 = 2;

/// An FMI Co-Simulation master (FMI 2.0 and 3.0 FMUs): closed loops of FMUs, the conformance
/// check of a controller against the CiscreaAuv contract, and what an FMU declares.
#[derive(Parser)]
#[command(name = "cosim", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Runs the closed loop: instances `controller` then `plant` (then any --fmu, in
    /// order), same-named outputs and inputs connected, Gauss-Seidel in that order unless
    /// --jacobi; records every output unless --record, streaming the rows to --out. The last
    /// step ends at the stop time exactly. Ctrl-C (SIGINT), SIGTERM or SIGHUP stops the run
    /// after the current step, keeps what it has and exits with code 130 (a second signal
    /// exits at once, after removing the unpacked FMUs and flushing --out). Exit code 2: a
    /// usage error or a failed run (the rows computed until then stay in --out).
    Run(Box<RunArgs>),
    /// The conformance check of a controller against the CiscreaAuv contract: exit code 0
    /// if it CONFORMS, 1 if not, 2 if it could not be made, 130 if interrupted.
    Check(CheckArgs),
    /// Shows what an FMU declares (identity, capabilities, DefaultExperiment, every variable
    /// with its start, range, unit and description), read from modelDescription.xml without
    /// unpacking the archive or running any of its code unless --load.
    Info(InfoArgs),
}

/// Bounds on what an FMU archive may unpack to (it is treated as hostile).
#[derive(Args, Clone, Copy)]
struct LimitArgs {
    /// The most bytes one FMU may unpack to (suffixes K, M, G: powers of 1024)
    /// [default: 1G].
    #[arg(long, value_name = "BYTES", value_parser = byte_size, global = true)]
    max_unpacked_size: Option<u64>,
    /// The most entries one FMU archive may have [default: 10000].
    #[arg(long, value_name = "N", global = true)]
    max_entries: Option<usize>,
}

impl LimitArgs {
    fn limits(&self) -> ArchiveLimits {
        ArchiveLimits {
            max_unpacked_bytes: self.max_unpacked_size.unwrap_or(DEFAULT_MAX_UNPACKED_BYTES),
            max_entries: self.max_entries.unwrap_or(DEFAULT_MAX_ENTRIES),
        }
    }
}

#[derive(Args)]
struct RunArgs {
    /// The plant FMU, instance `plant`.
    #[arg(long, value_name = "PLANT.fmu")]
    plant: PathBuf,
    /// The controller FMU, instance `controller` (stepped first).
    #[arg(long, value_name = "CONTROLLER.fmu")]
    controller: PathBuf,
    /// A further instance NAME of FILE.fmu, stepped after the plant (repeatable).
    #[arg(long = "fmu", value_name = "NAME=FILE.fmu", value_parser = extra_fmu)]
    fmus: Vec<(String, PathBuf)>,
    /// A parameter or start value, read as the variable's type (repeatable).
    #[arg(long = "param", value_name = "INSTANCE.VAR=VALUE", value_parser = assignment)]
    params: Vec<(VariablePath, String)>,
    /// An explicit connection; the input it feeds is not also connected by name
    /// (repeatable).
    #[arg(long = "connect", value_name = "A.OUT -> B.IN", value_parser = connection)]
    connections: Vec<Connection>,
    /// The communication step, s. Help on the default is set in `main`.
    #[arg(long, value_name = "SECONDS")]
    step: Option<f64>,
    /// The stop time, s. Help on the default is set in `main`.
    #[arg(long, value_name = "SECONDS")]
    stop: Option<f64>,
    /// Steps this instance every SECONDS, a whole multiple of --step, instead of every step
    /// (repeatable): for a sampled controller at its sample period, e.g.
    /// controller=0.1; the run's values are then the same with fewer calls (docs/master.md,
    /// "Member steps").
    #[arg(long = "member-step", value_name = "INSTANCE=SECONDS", value_parser = member_step)]
    member_steps: Vec<(String, f64)>,
    /// The most steps the run may take. Help on the default is set in `main`.
    #[arg(long, value_name = "N")]
    max_steps: Option<u64>,
    /// Ends the run after the first step at which this Boolean variable is true.
    #[arg(long, value_name = "INSTANCE.BOOLEAN", value_parser = variable_path)]
    until: Option<VariablePath>,
    /// Jacobi: every instance steps from the outputs at the start of the step.
    #[arg(long)]
    jacobi: bool,
    /// Records these variables (comma-separated) instead of every output.
    #[arg(long, value_name = "INSTANCE.VAR,...", value_delimiter = ',', value_parser = variable_path)]
    record: Vec<VariablePath>,
    /// Writes the recorded rows to this CSV file as the run goes (checked before the FMUs
    /// load; it may not be one of the FMUs).
    #[arg(long, value_name = "results.csv")]
    out: Option<PathBuf>,
    /// Paces the steps to the wall clock and reports their timing (lateness, busy time,
    /// overruns); with --out X.csv also writes X.timing.csv (one row per step) and
    /// X.timing.json (the report and the host settings).
    #[arg(long)]
    realtime: bool,
    /// Simulated seconds per wall-clock second, finite and > 0 (2: twice as fast as real
    /// time); implies --realtime [default with --realtime: 1].
    #[arg(long, value_name = "FACTOR")]
    speed_factor: Option<f64>,
    /// Prints one line on stderr per overrun, as it happens.
    #[arg(long)]
    log_overruns: bool,
    /// Runs the stepping thread under SCHED_FIFO at this priority (Linux: 1 to 99; needs
    /// CAP_SYS_NICE or an rtprio limit); only with --realtime.
    #[arg(long, value_name = "N")]
    rt_priority: Option<i32>,
    /// Locks the process's memory (mlockall: current and future pages; needs CAP_IPC_LOCK or
    /// a large enough memlock limit).
    #[arg(long)]
    mlock: bool,
    /// Pins the stepping thread to these CPUs, e.g. 1 or 0,2-3 (among those the process may
    /// use).
    #[arg(long = "cpu", value_name = "LIST", value_parser = cpu_list)]
    cpus: Option<CpuList>,
    /// Makes a host setting that is refused (--rt-priority, --mlock, --cpu) an error: exit
    /// code 2 before the run, nothing written [default: a warning, and the run goes on].
    #[arg(long)]
    require_rt: bool,
    #[command(flatten)]
    limits: LimitArgs,
}

#[derive(Args)]
struct CheckArgs {
    /// The controller FMU to check.
    #[arg(long, value_name = "CONTROLLER.fmu")]
    controller: PathBuf,
    /// The plant: its units are the expected ones, and a closed loop with it is run
    /// [default: no plant; the contract's units, no closed loop].
    #[arg(long, value_name = "PLANT.fmu")]
    plant: Option<PathBuf>,
    /// A connection as `cosim run` takes it, e.g. 'plant.x -> controller.pos_x': the
    /// contract's variable is then checked under the controller's own name (repeatable).
    #[arg(long = "connect", value_name = "A.OUT -> B.IN", value_parser = connection)]
    connections: Vec<Connection>,
    /// The closed loop's communication step, s [default: the smallest DefaultExperiment
    /// stepSize of the two FMUs].
    #[arg(long, value_name = "SECONDS")]
    step: Option<f64>,
    #[command(flatten)]
    limits: LimitArgs,
}

#[derive(Args)]
struct InfoArgs {
    /// The FMU to show.
    #[arg(value_name = "FILE.fmu")]
    fmu: PathBuf,
    /// Also unpack the FMU and load its binary (this runs the binary's initializers): shows
    /// fmi2GetVersion and fmi2GetTypesPlatform, and that every function resolves.
    #[arg(long)]
    load: bool,
    #[command(flatten)]
    limits: LimitArgs,
}

fn variable_path(text: &str) -> Result<VariablePath, String> {
    VariablePath::parse(text).map_err(|e| e.to_string())
}

fn assignment(text: &str) -> Result<(VariablePath, String), String> {
    parse_assignment(text).map_err(|e| e.to_string())
}

fn member_step(text: &str) -> Result<(String, f64), String> {
    let (name, seconds) = text
        .split_once('=')
        .ok_or_else(|| format!("\"{text}\" is not of the form instance=seconds"))?;
    let step: f64 = seconds
        .trim()
        .parse()
        .map_err(|_| format!("\"{seconds}\" in \"{text}\" is not a number of seconds"))?;
    Ok((name.trim().to_string(), step))
}

fn connection(text: &str) -> Result<Connection, String> {
    Connection::parse(text).map_err(|e| e.to_string())
}

/// The CPUs of `--cpu` (a type of its own: clap would take a `Vec` for a repeated option).
#[derive(Clone, Debug)]
struct CpuList(Vec<usize>);

fn cpu_list(text: &str) -> Result<CpuList, String> {
    host::parse_cpu_list(text).map(CpuList).map_err(|e| e.to_string())
}

fn extra_fmu(text: &str) -> Result<(String, PathBuf), String> {
    let (name, path) =
        text.split_once('=').ok_or_else(|| format!("{text}: expected NAME=FILE.fmu"))?;
    Ok((name.to_string(), PathBuf::from(path)))
}

/// A byte count, e.g. `1048576`, `512M`, `2G` (K, M, G: powers of 1024).
fn byte_size(text: &str) -> Result<u64, String> {
    let text = text.trim();
    let (digits, scale) = match text.char_indices().last() {
        Some((at, 'K' | 'k')) => (&text[..at], 1u64 << 10),
        Some((at, 'M' | 'm')) => (&text[..at], 1u64 << 20),
        Some((at, 'G' | 'g')) => (&text[..at], 1u64 << 30),
        _ => (text, 1),
    };
    digits
        .parse::<u64>()
        .ok()
        .and_then(|n| n.checked_mul(scale))
        .ok_or_else(|| format!("{text:?} is not a byte count (e.g. 1048576, 512M, 2G)"))
}

/// The command line, with the help of the defaults that live in the library.
fn command_line() -> Cli {
    let command = Cli::command().mut_subcommand("run", |run| {
        run.mut_arg("step", |arg| {
            arg.help(format!(
                "The communication step, s [default: the smallest DefaultExperiment stepSize \
                 of the FMUs, else {DEFAULT_STEP_S}]"
            ))
        })
        .mut_arg("stop", |arg| {
            arg.help(format!(
                "The stop time, s [default: the controller's DefaultExperiment stopTime, \
                 else {DEFAULT_STOP_S}]"
            ))
        })
        .mut_arg("max_steps", |arg| {
            arg.help(format!("The most steps the run may take [default: {DEFAULT_MAX_STEPS}]"))
        })
    });
    let matches = command.get_matches();
    Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit())
}

/// How a subcommand failed.
enum Failure {
    /// A message, exit code 2.
    Message(String),
    /// Stopped by a signal, exit code 130 (with a line on stderr).
    Interrupted(String),
}

impl From<String> for Failure {
    fn from(message: String) -> Self {
        Failure::Message(message)
    }
}

impl From<LoadError> for Failure {
    fn from(error: LoadError) -> Self {
        match error {
            LoadError::Interrupted { path } => {
                Failure::Interrupted(format!("interrupted while unpacking {}", path.display()))
            }
            other => Failure::Message(other.to_string()),
        }
    }
}

fn main() -> ExitCode {
    // First, so that a signal at any time (unpacking, loading, running) ends cleanly.
    let interrupts = match Interrupts::install() {
        Ok(interrupts) => interrupts,
        Err(message) => {
            eprintln!("cosim: {message}");
            return ExitCode::from(EXIT_FAILED);
        }
    };
    let outcome = match command_line().command {
        Command::Run(args) => run(*args, &interrupts),
        Command::Check(args) => check(args, &interrupts),
        Command::Info(args) => info(args, &interrupts),
    };
    match outcome {
        Ok(code) => code,
        Err(Failure::Message(message)) => {
            eprintln!("cosim: {message}");
            ExitCode::from(EXIT_FAILED)
        }
        Err(Failure::Interrupted(message)) => {
            eprintln!("cosim: {message}");
            ExitCode::from(EXIT_INTERRUPTED)
        }
    }
}

fn load_options(limits: &LimitArgs, interrupts: &Interrupts) -> LoadOptions {
    LoadOptions { limits: limits.limits(), cancel: Some(interrupts.flag()) }
}

/// Warnings about a set-up that runs but is likely not what was meant.
fn warn_about(sim: &CoSimulation, args: &RunArgs) -> Result<(), String> {
    for (name, path) in [(CONTROLLER, &args.controller), (PLANT, &args.plant)] {
        if sim.fmu(name).is_some_and(|f| f.description().co_simulation().needs_execution_tool) {
            eprintln!(
                "cosim: warning: {name} ({}) declares needsExecutionTool=\"true\": it runs only \
                 where its tool is installed (and licensed); cosim cannot provide it",
                path.display()
            );
        }
    }
    if sim.resolved_connections().map_err(|e| e.to_string())?.is_empty() {
        let same = if output::same_file(&args.plant, &args.controller) {
            format!(" ({} is both the plant and the controller)", args.plant.display())
        } else {
            String::new()
        };
        eprintln!(
            "cosim: warning: no connection between the instances{same}: no output has a \
             same-named input and no --connect was given, so each FMU runs on its own, open loop"
        );
    }
    Ok(())
}

/// The host settings of `args`, checked: a request that can never be met is an error
/// before anything is loaded.
fn host_request(args: &RunArgs, paced: bool) -> Result<HostRequest, String> {
    if args.rt_priority.is_some() && !paced {
        return Err("--rt-priority needs --realtime (or --speed-factor): a free-running \
                    loop under SCHED_FIFO would take its CPU whole"
            .to_string());
    }
    let request = HostRequest {
        rt_priority: args.rt_priority,
        lock_memory: args.mlock,
        cpus: args.cpus.clone().map(|c| c.0),
        timer_slack_ns: paced.then(|| PACED_TIMER_SLACK.as_nanos() as u64),
    };
    request.check().map_err(|e| {
        let option = match e {
            host::BadRequest::Priority { .. } => "--rt-priority",
            host::BadRequest::Cpu { .. } | host::BadRequest::NoCpu => "--cpu",
            _ => "the host settings",
        };
        format!("{option}: {e}")
    })?;
    Ok(request)
}

/// Applies the host settings to this thread (the one that steps). Without --require-rt a
/// refusal is a warning; with it, an error before anything is written.
fn apply_host(request: &HostRequest, require_rt: bool) -> Result<Vec<Refusal>, String> {
    let refusals = request.apply();
    if refusals.is_empty() {
        return Ok(refusals);
    }
    if require_rt {
        for refusal in &refusals {
            eprintln!("cosim: {refusal}");
        }
        return Err(format!(
            "--require-rt: {} host setting{} refused; nothing run",
            refusals.len(),
            if refusals.len() == 1 { "" } else { "s" }
        ));
    }
    for refusal in &refusals {
        eprintln!(
            "cosim: warning: {refusal}; the run goes on without it (--require-rt makes this an \
             error)"
        );
    }
    Ok(refusals)
}

/// What a run shows: progress, the rows to --out, each step's timing to the timing CSV.
struct RunObserver {
    progress: output::Progress,
    stream: Option<Arc<Mutex<CsvStream>>>,
    timing: Option<Arc<Mutex<TimingCsv>>>,
    /// The first write that failed: the file and the error.
    write_error: Option<(PathBuf, std::io::Error)>,
    /// Set on a write error, so that the run stops before the next step.
    stop: Arc<AtomicBool>,
    /// The time of the last row, s: the end of the step whose timing comes next.
    last_time_s: f64,
}

impl RunObserver {
    fn failed(&mut self, path: &Path, error: std::io::Error) {
        self.write_error = Some((path.to_path_buf(), error));
        // Stop the run before the next step: its rows could not be kept.
        self.stop.store(true, Ordering::Release);
    }
}

impl Observer for RunObserver {
    fn row(&mut self, row: &Row<'_>) {
        self.progress.row(row.time_s);
        self.last_time_s = row.time_s;
        if let Some(stream) = &self.stream
            && self.write_error.is_none()
        {
            let mut stream = stream.lock().unwrap_or_else(|e| e.into_inner());
            if let Err(error) = stream.write_row(row.time_s, row.values) {
                let path = stream.path().to_path_buf();
                drop(stream);
                self.failed(&path, error);
            }
        }
    }

    fn timing(&mut self, timing: &StepTiming) {
        if let Some(csv) = &self.timing
            && self.write_error.is_none()
        {
            let mut csv = csv.lock().unwrap_or_else(|e| e.into_inner());
            if let Err(error) = csv.write(timing, self.last_time_s) {
                let path = csv.path().to_path_buf();
                drop(csv);
                self.failed(&path, error);
            }
        }
    }
}

fn run(args: RunArgs, interrupts: &Interrupts) -> Result<ExitCode, Failure> {
    let inputs: Vec<&Path> = [args.controller.as_path(), args.plant.as_path()]
        .into_iter()
        .chain(args.fmus.iter().map(|(_, p)| p.as_path()))
        .collect();
    let paced = args.realtime || args.speed_factor.is_some();
    let timing_paths = match &args.out {
        Some(out) => {
            output::check(out, &inputs)?;
            if paced {
                let paths = TimingPaths::beside(out);
                for path in [&paths.csv, &paths.json] {
                    output::check(path, &inputs)
                        .map_err(|e| format!("{e} (the timing file beside --out)"))?;
                    if output::same_file(path, out) {
                        return Err(format!(
                            "--out {}: the timing file {} is the same file",
                            out.display(),
                            path.display()
                        )
                        .into());
                    }
                }
                Some(paths)
            } else {
                None
            }
        }
        None => None,
    };
    let request = host_request(&args, paced)?;
    let options = load_options(&args.limits, interrupts);
    let mut sim = CoSimulation::new();
    let members = [(CONTROLLER, &args.controller), (PLANT, &args.plant)];
    let extra = args.fmus.iter().map(|(name, path)| (name.as_str(), path));
    for (name, path) in members.into_iter().chain(extra) {
        let fmu = Fmu::load_with(path, &options)?;
        sim.add(name, fmu).map_err(|e| e.to_string())?;
    }
    sim.connect_by_name();
    for connection in args.connections.iter().cloned() {
        sim.connect(connection);
    }
    for (path, value) in &args.params {
        sim.set(path.clone(), value);
    }
    if let Some(step) = args.step {
        sim.step_size(step);
    }
    if let Some(stop) = args.stop {
        sim.stop_time(stop);
    }
    for (name, step_s) in &args.member_steps {
        sim.member_step(name, *step_s);
    }
    if let Some(until) = args.until.clone() {
        sim.until(StopCondition(until));
    }
    if !args.record.is_empty() {
        sim.record(Recording::Selected(args.record.clone()));
    }
    if args.jacobi {
        sim.order(Order::Jacobi);
    }
    sim.limits(RunLimits {
        max_steps: args.max_steps.unwrap_or(DEFAULT_MAX_STEPS),
        ..RunLimits::default()
    });
    let realtime = paced.then(|| RealTime {
        speed_factor: args.speed_factor.unwrap_or(RealTime::default().speed_factor),
        log_overruns: args.log_overruns,
    });
    if let Some(realtime) = realtime {
        realtime.check().map_err(|e| format!("--speed-factor: {e}"))?;
    }
    sim.realtime(realtime);
    sim.cancel_flag(interrupts.flag());
    warn_about(&sim, &args)?;
    let mut session = sim.session().map_err(|e| e.to_string())?;
    let (start, stop) = (0.0, session.stop_time());
    // Every check that needs no FMU call, before the first one: the step plan and limits.
    session.plan(start, stop).map_err(|e| e.to_string())?;
    // Last before the files and the run: the loading is done at the normal priority, and
    // memory locked now covers the FMUs' code and everything allocated from here on.
    let refusals = apply_host(&request, args.require_rt)?;
    let stream = match &args.out {
        Some(out) => {
            let mut columns = vec![cosim_master::cosim::TIME_COLUMN.to_string()];
            columns.extend(session.columns().iter().cloned());
            let stream = CsvStream::create(out, &columns).map_err(|e| e.to_string())?;
            Some(Arc::new(Mutex::new(stream)))
        }
        None => None,
    };
    let timing_csv = match &timing_paths {
        Some(paths) => {
            let csv = TimingCsv::create(&paths.csv)
                .map_err(|e| format!("cannot write {}: {e}", paths.csv.display()))?;
            Some(Arc::new(Mutex::new(csv)))
        }
        None => None,
    };
    let mut flushed: Vec<interrupts::Shared> = Vec::new();
    if let Some(stream) = &stream {
        flushed.push(stream.clone());
    }
    if let Some(csv) = &timing_csv {
        flushed.push(csv.clone());
    }
    interrupts.flush_on_exit(flushed);
    if let Some(realtime) = realtime {
        eprintln!(
            "cosim: real time x{} to t = {stop} s; Ctrl-C stops the run and keeps what it has",
            realtime.speed_factor
        );
    }
    let started = Instant::now();
    let mut observer = RunObserver {
        progress: output::Progress::new(start, stop),
        stream: stream.clone(),
        timing: timing_csv.clone(),
        write_error: None,
        stop: interrupts.flag(),
        last_time_s: start,
    };
    let outcome = session.run_observed(&mut observer);
    observer.progress.finish();
    let elapsed = started.elapsed();
    let kept = finish_stream(stream.as_ref());
    let timing_kept = timing_csv.as_ref().map(|csv| {
        let mut csv = csv.lock().unwrap_or_else(|e| e.into_inner());
        (csv.path().to_path_buf(), csv.rows(), csv.flush())
    });
    let timing_note = match &timing_kept {
        Some((path, rows, Ok(()))) => format!("; {} holds {rows} steps", path.display()),
        Some((path, _, Err(e))) => format!("; {} could not be completed: {e}", path.display()),
        None => String::new(),
    };
    if let Some((path, error)) = observer.write_error {
        return Err(format!("cannot write {}: {error}; {kept}{timing_note}", path.display()).into());
    }
    let summary = match outcome {
        Ok(summary) => summary,
        Err(error) => return Err(format!("{}{timing_note}", failed_run(&error, &kept)).into()),
    };
    if let Some(Err(error)) = &kept.flushed {
        return Err(format!("{}: {error}", kept.path.display()).into());
    }
    if let Some((path, _, Err(error))) = &timing_kept {
        return Err(format!("{}: {error}", path.display()).into());
    }
    let why = match &summary.stop_reason {
        StopReason::StopTime => "stop time".to_string(),
        StopReason::Condition(c) => format!("{c} became true"),
        StopReason::Terminated(i) => format!("{i} asked to terminate"),
        StopReason::Interrupted => "interrupted".to_string(),
    };
    println!(
        "{} steps of {} s to t = {} s ({why}), {:.3} s wall time",
        summary.rows - 1,
        session.step_size(),
        summary.final_time_s,
        elapsed.as_secs_f64()
    );
    for (name, step_s) in session.slower_members() {
        println!(
            "{name} stepped every {step_s} s (its member step or sample period; docs/master.md, \
             \"Member steps\")"
        );
    }
    if let Some(report) = &summary.realtime {
        println!("{report}");
    }
    let host = HostState::read();
    if paced || !request.is_empty() {
        println!("{host}");
    }
    if stream.is_some() {
        println!("wrote {} ({} columns, {} rows)", kept.path.display(), kept.columns, kept.rows);
    }
    if let (Some(paths), Some(report), Some((_, rows, _))) =
        (&timing_paths, &summary.realtime, &timing_kept)
    {
        let facts = timing::RunFacts {
            step_s: session.step_size(),
            stop_reason: &why,
            request: &request,
            require_rt: args.require_rt,
            refusals: &refusals,
            host: &host,
        };
        timing::write_json(&paths.json, report, &facts)
            .map_err(|e| format!("cannot write {}: {e}", paths.json.display()))?;
        println!("wrote {} ({rows} steps) and {}", paths.csv.display(), paths.json.display());
    }
    if summary.stop_reason == StopReason::Interrupted {
        println!("interrupted at t = {} s", summary.final_time_s);
        return Ok(ExitCode::from(EXIT_INTERRUPTED));
    }
    Ok(ExitCode::SUCCESS)
}

/// What the results file holds after the run.
struct Kept {
    path: PathBuf,
    columns: usize,
    rows: u64,
    last_time_s: Option<f64>,
    /// `None` without --out.
    flushed: Option<std::io::Result<()>>,
}

impl std::fmt::Display for Kept {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match (&self.flushed, self.last_time_s) {
            (None, _) => f.write_str("no --out file, nothing kept"),
            (Some(Err(e)), _) => write!(f, "{} could not be completed: {e}", self.path.display()),
            (Some(Ok(())), Some(t)) => {
                write!(f, "{} holds the {} rows up to t = {t} s", self.path.display(), self.rows)
            }
            (Some(Ok(())), None) => write!(f, "{} holds no row", self.path.display()),
        }
    }
}

fn finish_stream(stream: Option<&Arc<Mutex<CsvStream>>>) -> Kept {
    let Some(stream) = stream else {
        return Kept {
            path: PathBuf::new(),
            columns: 0,
            rows: 0,
            last_time_s: None,
            flushed: None,
        };
    };
    let mut stream = stream.lock().unwrap_or_else(|e| e.into_inner());
    let flushed = stream.flush();
    Kept {
        path: stream.path().to_path_buf(),
        columns: stream.columns(),
        rows: stream.rows(),
        last_time_s: stream.last_time(),
        flushed: Some(flushed),
    }
}

/// The message of a run that failed after its set-up: the error, then what was kept.
fn failed_run(error: &CoSimError, kept: &Kept) -> String {
    format!("{error}\n    the run failed; {kept}")
}

fn check(args: CheckArgs, interrupts: &Interrupts) -> Result<ExitCode, Failure> {
    let options = CheckOptions {
        load: load_options(&args.limits, interrupts),
        connections: args.connections,
        step_s: args.step,
        cancel: Some(interrupts.flag()),
    };
    let report = conformance::check_with(&args.controller, args.plant.as_deref(), &options);
    if let Some(stage) = &report.interrupted {
        return Err(Failure::Interrupted(format!("check interrupted ({stage}): no verdict")));
    }
    println!("{report}");
    Ok(if report.conforms() { ExitCode::SUCCESS } else { ExitCode::FAILURE })
}

fn info(args: InfoArgs, interrupts: &Interrupts) -> Result<ExitCode, Failure> {
    let options = load_options(&args.limits, interrupts);
    let loaded = if args.load { Some(Fmu::load_with(&args.fmu, &options)?) } else { None };
    let description = match &loaded {
        Some(fmu) => fmu.description().clone(),
        None => cosim_master::read_description(&args.fmu, &options.limits)?,
    };
    let binary = loaded.as_ref().map(Fmu::version_and_platform);
    show::print(&description, binary);
    Ok(ExitCode::SUCCESS)
}

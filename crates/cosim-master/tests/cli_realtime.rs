//! `cosim run --realtime` on the lag FMU: the timing files beside `--out` (X.timing.csv, one
//! row per step, and X.timing.json), checked against each other by computations of the test's
//! own (nearest-rank percentiles of the CSV's columns, the count of negative slacks); the host
//! settings observed from outside the process while it runs (/proc/<pid>/task/*/stat and
//! status), not from what cosim says; refusals forced by running without the capabilities and
//! limits that allow them; bad values refused before anything is loaded. Nothing here asserts
//! how precise the timing is: this machine is shared and noisy.

mod common;

use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The relative precision of the reported percentiles (docs/master.md: 128 buckets per
/// octave), and the resolution of the CSV's microseconds.
const PRECISION: f64 = 1.0 / 128.0;
const CSV_RESOLUTION_US: f64 = 0.001;
/// The exit codes of docs/master.md.
const EXIT_FAILED: i32 = 2;
const EXIT_INTERRUPTED: i32 = 130;
/// The priority the tests ask for.
const PRIORITY: &str = "20";
/// Linux's SCHED_FIFO range (sched(7)), when `chrt -m` cannot say.
const FIFO_RANGE: (i32, i32) = (1, 99);
/// If a child is still running this long after it should have ended, the test fails.
const GIVE_UP_AFTER: Duration = Duration::from_secs(30);

fn cosim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cosim"))
}

/// `cosim run` of the lag as controller and plant, at `step` to `stop`, paced, into `out`.
fn run_args(step: &str, stop: &str, out: &Path) -> Vec<String> {
    let lag = common::lag_fmu();
    let lag = lag.to_str().unwrap();
    let mut args = common::lag_loop_args(lag);
    args.extend([
        "--step",
        step,
        "--stop",
        stop,
        "--realtime",
        "--record",
        "controller.y,plant.y",
        "--out",
        out.to_str().unwrap(),
    ]);
    args.into_iter().map(String::from).collect()
}

fn text(output: &Output) -> (i32, String, String) {
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// A fresh output path in the work dir, and its two timing files (none of them exists).
fn outputs(name: &str) -> (PathBuf, PathBuf, PathBuf) {
    let dir = common::work_dir();
    let out = dir.join(format!("{name}.csv"));
    let csv = dir.join(format!("{name}.timing.csv"));
    let json = dir.join(format!("{name}.timing.json"));
    for path in [&out, &csv, &json] {
        let _ = std::fs::remove_file(path);
    }
    (out, csv, json)
}

/// One row of the timing CSV.
#[derive(Debug)]
struct TimingRow {
    step: u64,
    time_s: f64,
    lateness_us: f64,
    busy_us: f64,
    slack_us: f64,
}

fn read_timing_csv(path: &Path) -> Vec<TimingRow> {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.ends_with('\n'), "the last row is not complete");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("step,time_s,lateness_us,busy_us,slack_us"));
    lines
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            assert_eq!(f.len(), 5, "{line}");
            TimingRow {
                step: f[0].parse().unwrap(),
                time_s: f[1].parse().unwrap(),
                lateness_us: f[2].parse().unwrap(),
                busy_us: f[3].parse().unwrap(),
                slack_us: f[4].parse().unwrap(),
            }
        })
        .collect()
}

fn read_json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The sample of rank ceil(p n) (at least 1) of the sorted values: nearest rank, by its
/// definition.
fn nearest_rank(sorted: &[f64], fraction: f64) -> f64 {
    let rank = ((fraction * sorted.len() as f64).ceil() as usize).max(1);
    sorted[rank - 1]
}

/// The JSON's percentiles of one column against the column itself.
fn check_percentiles(name: &str, json: &serde_json::Value, column: &[f64]) {
    let mut sorted = column.to_vec();
    sorted.sort_by(f64::total_cmp);
    let get = |key: &str| json[key].as_f64().unwrap_or_else(|| panic!("{name}.{key}: {json}"));
    for (key, fraction) in [("p50", 0.5), ("p99", 0.99)] {
        let exact = nearest_rank(&sorted, fraction);
        let reported = get(key);
        assert!(
            reported >= exact - CSV_RESOLUTION_US
                && reported <= exact * (1.0 + PRECISION) + CSV_RESOLUTION_US,
            "{name} {key}: reported {reported} µs, nearest rank of the CSV {exact} µs"
        );
    }
    let max = *sorted.last().unwrap();
    assert!((get("max") - max).abs() <= CSV_RESOLUTION_US, "{name} max {} vs {max}", get("max"));
    let mean = column.iter().sum::<f64>() / column.len() as f64;
    assert!(
        (get("mean") - mean).abs() <= CSV_RESOLUTION_US,
        "{name} mean {} vs {mean}",
        get("mean")
    );
}

/// The timing CSV and the JSON agree: one row per step in order, the row's time (the last
/// one at most `stop_s`), the percentiles, the overruns and the worst of them.
fn check_timing_files(
    csv: &Path,
    json: &Path,
    step_s: f64,
    stop_s: f64,
    steps: u64,
) -> serde_json::Value {
    let rows = read_timing_csv(csv);
    let report = read_json(json);
    assert_eq!(rows.len() as u64, steps, "one row per step");
    assert_eq!(report["steps"].as_u64(), Some(steps), "{report}");
    assert_eq!(report["step_s"].as_f64(), Some(step_s));
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row.step, k as u64);
        // The time of the step's row of results: the end of the step.
        let end_s = ((k + 1) as f64 * step_s).min(stop_s);
        assert!((row.time_s - end_s).abs() < 1e-9, "{row:?}");
        assert!(row.lateness_us >= 0.0 && row.busy_us >= 0.0, "{row:?}");
    }
    let column = |f: fn(&TimingRow) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    check_percentiles("lateness_us", &report["lateness_us"], &column(|r| r.lateness_us));
    check_percentiles("busy_us", &report["busy_us"], &column(|r| r.busy_us));
    let overruns = rows.iter().filter(|r| r.slack_us < 0.0).count() as u64;
    assert_eq!(report["overruns"].as_u64(), Some(overruns), "{report}");
    match rows.iter().min_by(|a, b| a.slack_us.total_cmp(&b.slack_us)) {
        Some(worst) if worst.slack_us < 0.0 => {
            assert_eq!(report["worst_overrun"]["step"].as_u64(), Some(worst.step));
            let late = report["worst_overrun"]["late_us"].as_f64().unwrap();
            assert!((late + worst.slack_us).abs() <= CSV_RESOLUTION_US, "{late} vs {worst:?}");
        }
        _ => assert!(report["worst_overrun"].is_null(), "{report}"),
    }
    assert_eq!(report["percentile_relative_precision"].as_f64(), Some(PRECISION));
    report
}

#[test]
fn the_timing_files_hold_every_step_and_the_report_agrees_with_them() {
    let (out, csv, json) = outputs("realtime-files");
    // 1 kHz for 0.3 s, then a last step shortened to end at 0.3005 s: 301 steps.
    let output = cosim().args(run_args("0.001", "0.3005", &out)).output().unwrap();
    let (code, stdout, stderr) = text(&output);
    assert_eq!(code, 0, "{stdout}{stderr}");
    let report = check_timing_files(&csv, &json, 0.001, 0.3005, 301);
    assert_eq!(report["stop_reason"].as_str(), Some("stop time"));
    let rows = read_timing_csv(&csv);
    assert!((rows.last().unwrap().time_s - 0.3005).abs() < 1e-12, "the last step ends at stop");
    // The last deadline is the stop time: the paced wall time cannot be shorter.
    assert!(report["wall_time_s"].as_f64().unwrap() >= 0.3005 - 1e-9, "{report}");
    // The printed report is the JSON's, to its two decimals.
    let lateness = &report["lateness_us"];
    let line = format!(
        "step lateness (start − scheduled): p50 {:.2} µs, p99 {:.2} µs, max {:.2} µs",
        lateness["p50"].as_f64().unwrap(),
        lateness["p99"].as_f64().unwrap(),
        lateness["max"].as_f64().unwrap()
    );
    assert!(stdout.contains(&line), "no {line:?} in\n{stdout}");
    assert!(stdout.contains("step busy time: p50 "), "{stdout}");
    assert!(
        stdout.contains(&format!("wrote {} (301 steps) and {}", csv.display(), json.display())),
        "{stdout}"
    );
    // The host line, and the JSON's host: the normal policy, the timer slack asked for.
    assert!(stdout.lines().any(|l| l.starts_with("host: ")), "{stdout}");
    assert_eq!(report["requested"]["timer_slack_ns"].as_u64(), Some(1));
    assert_eq!(report["requested"]["rt_priority"], serde_json::Value::Null);
    assert!(report["host"]["policy"].is_string(), "{report}");
}

#[test]
fn without_out_or_without_realtime_there_are_no_timing_files() {
    // Paced without --out: the report is printed, nothing written.
    let lag = common::lag_fmu();
    let lag = lag.to_str().unwrap();
    let output = cosim()
        .args(["run", "--plant", lag, "--controller", lag, "--step", "0.01", "--stop", "0.05"])
        .arg("--realtime")
        .output()
        .unwrap();
    let (code, stdout, stderr) = text(&output);
    assert_eq!(code, 0, "{stdout}{stderr}");
    assert!(stdout.contains("real time x1: 5 steps in "), "{stdout}");
    assert!(!stdout.contains("timing"), "{stdout}");
    // Free-running with --out: the results only.
    let (out, csv, json) = outputs("free-run");
    let mut args = run_args("0.01", "0.05", &out);
    args.retain(|a| a != "--realtime");
    let output = cosim().args(&args).output().unwrap();
    let (code, stdout, stderr) = text(&output);
    assert_eq!(code, 0, "{stdout}{stderr}");
    assert!(out.exists() && !csv.exists() && !json.exists(), "{stdout}");
    assert!(!stdout.contains("host: "), "{stdout}");
}

/// The CPUs this process may run on, as /proc says (`Cpus_allowed_list`).
fn allowed_cpus(status: &str) -> Vec<usize> {
    let list = status
        .lines()
        .find_map(|l| l.strip_prefix("Cpus_allowed_list:"))
        .unwrap_or_else(|| panic!("no Cpus_allowed_list in {status}"))
        .trim();
    let mut cpus = Vec::new();
    for part in list.split(',') {
        match part.split_once('-') {
            Some((a, b)) => cpus.extend(a.parse::<usize>().unwrap()..=b.parse().unwrap()),
            None => cpus.push(part.parse().unwrap()),
        }
    }
    cpus
}

fn status_field<'a>(status: &'a str, field: &str) -> &'a str {
    status
        .lines()
        .find_map(|l| l.strip_prefix(field)?.strip_prefix(':'))
        .unwrap_or_else(|| panic!("no {field} in {status}"))
        .trim()
}

/// (rt_priority, policy) of a task: fields 40 and 41 of /proc/<pid>/task/<tid>/stat
/// (proc(5)), counted after the parenthesized name, which may hold spaces.
fn scheduling(stat: &str) -> (u32, u32) {
    let after_name = &stat[stat.rfind(')').unwrap() + 2..];
    let fields: Vec<&str> = after_name.split_whitespace().collect();
    // The first field after the name is field 3.
    (fields[40 - 3].parse().unwrap(), fields[41 - 3].parse().unwrap())
}

/// Whether this host lets this test's processes use SCHED_FIFO, asked of chrt(1), not of
/// cosim; the reason if not.
fn fifo_allowed() -> Result<(), String> {
    match Command::new("chrt").args(["-f", PRIORITY, "true"]).output() {
        Ok(output) if output.status.success() => Ok(()),
        Ok(output) => Err(format!(
            "chrt -f {PRIORITY} true fails here: {}",
            String::from_utf8_lossy(&output.stderr).trim()
        )),
        Err(e) => Err(format!("chrt (util-linux) cannot run: {e}")),
    }
}

fn wait_for(child: &mut std::process::Child, what: &str) -> i32 {
    let since = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status.code().unwrap_or(-1);
        }
        if since.elapsed() > GIVE_UP_AFTER {
            child.kill().unwrap();
            panic!("cosim did not end within {GIVE_UP_AFTER:?} of {what}");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

#[test]
fn rt_priority_mlock_and_cpu_are_in_effect_for_the_stepping_thread_while_it_runs() {
    if let Err(reason) = fifo_allowed() {
        println!("skipped: {reason}");
        return;
    }
    let own = std::fs::read_to_string("/proc/self/status").unwrap();
    let cpu = *allowed_cpus(&own).last().unwrap();
    let (out, csv, json) = outputs("realtime-host");
    let mut args = run_args("0.001", "1000", &out);
    args.extend(
        ["--rt-priority", PRIORITY, "--mlock", "--cpu", &cpu.to_string()].map(String::from),
    );
    let mut child =
        cosim().args(&args).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    let pid = child.id();
    // The banner comes after the settings are applied, before the first step.
    let mut stderr = BufReader::new(child.stderr.take().unwrap());
    let mut banner = String::new();
    stderr.read_line(&mut banner).unwrap();
    assert!(banner.contains("real time x1"), "first line: {banner}");
    std::thread::sleep(Duration::from_millis(300));
    let mut fifo = Vec::new();
    let mut others = Vec::new();
    for task in std::fs::read_dir(format!("/proc/{pid}/task")).unwrap() {
        let task = task.unwrap().path();
        let stat = std::fs::read_to_string(task.join("stat")).unwrap();
        let status = std::fs::read_to_string(task.join("status")).unwrap();
        match scheduling(&stat) {
            // SCHED_FIFO is policy 1 (sched(7)).
            (priority, 1) => fifo.push((priority, allowed_cpus(&status))),
            (priority, policy) => others.push((priority, policy)),
        }
    }
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap();
    let locked_kib: u64 =
        status_field(&status, "VmLck").trim_end_matches("kB").trim().parse().unwrap();
    // Stop it (SIGINT), as Ctrl-C would: the timing files are completed.
    let kill = Command::new("kill").args(["-INT", &pid.to_string()]).status().unwrap();
    assert!(kill.success());
    let code = wait_for(&mut child, "SIGINT");
    let mut stdout = String::new();
    child.stdout.take().unwrap().read_to_string(&mut stdout).unwrap();
    let mut rest = String::new();
    stderr.read_to_string(&mut rest).unwrap();

    assert_eq!(fifo, vec![(20, vec![cpu])], "one SCHED_FIFO thread at 20 on CPU {cpu}");
    assert!(!others.is_empty(), "the signal handler's thread");
    assert!(others.iter().all(|&(priority, policy)| priority == 0 && policy == 0), "{others:?}");
    assert!(locked_kib > 0, "VmLck {locked_kib} kB");
    assert_eq!(code, EXIT_INTERRUPTED, "{stdout}{rest}");
    assert!(!rest.contains("warning"), "{rest}");
    assert!(
        stdout.contains("host: SCHED_FIFO priority 20, ")
            && stdout.contains(&format!(", CPUs {cpu}, ")),
        "{stdout}"
    );
    // Interrupted: the files hold the steps done, the JSON says so.
    let results = std::fs::read_to_string(&out).unwrap();
    let steps = results.lines().count() as u64 - 2; // the header and the row at t = 0
    let report = check_timing_files(&csv, &json, 0.001, f64::INFINITY, steps);
    assert_eq!(report["stop_reason"].as_str(), Some("interrupted"));
    assert_eq!(report["host"]["policy"].as_str(), Some("SCHED_FIFO"));
    assert_eq!(report["host"]["priority"].as_i64(), Some(20));
    assert_eq!(report["host"]["cpus"], serde_json::json!([cpu]));
    assert!(report["host"]["locked_kib"].as_u64().unwrap() > 0);
    assert_eq!(report["requested"]["lock_memory"].as_bool(), Some(true));
    assert_eq!(report["requested"]["refused"], serde_json::json!([]));
}

/// A command that runs `cosim` without the capabilities and limits that allow SCHED_FIFO and
/// memory locking: setpriv drops CAP_SYS_NICE and CAP_IPC_LOCK from the bounding set (root
/// only; others have neither), prlimit sets RLIMIT_RTPRIO to 0 and RLIMIT_MEMLOCK to 64 KiB.
/// The reason when a tool is missing.
fn unprivileged() -> Result<Command, String> {
    for tool in ["setpriv", "prlimit"] {
        if Command::new(tool).arg("--version").output().is_err() {
            return Err(format!("{tool} (util-linux) is not installed"));
        }
    }
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    let root = status_field(&status, "Uid").split_whitespace().nth(1) == Some("0");
    let mut command = if root {
        let mut c = Command::new("setpriv");
        c.args(["--inh-caps=-all", "--bounding-set=-sys_nice,-ipc_lock", "prlimit"]);
        c
    } else {
        Command::new("prlimit")
    };
    command.args(["--memlock=65536:65536", "--rtprio=0", "--"]).arg(env!("CARGO_BIN_EXE_cosim"));
    Ok(command)
}

#[test]
fn a_refused_setting_is_a_warning_with_advice_and_the_run_goes_on() {
    let mut command = match unprivileged() {
        Ok(command) => command,
        Err(reason) => {
            println!("skipped: {reason}");
            return;
        }
    };
    let (out, csv, json) = outputs("realtime-refused");
    let mut args = run_args("0.01", "0.1", &out);
    args.extend(["--rt-priority", PRIORITY, "--mlock"].map(String::from));
    let (code, stdout, stderr) = text(&command.args(&args).output().unwrap());
    assert_eq!(code, 0, "{stdout}{stderr}");
    for expected in [
        "cosim: warning: SCHED_FIFO priority 20 refused: EPERM",
        "CAP_SYS_NICE",
        "ulimit -r",
        "cosim: warning: locking memory (mlockall) refused: ENOMEM",
        "RLIMIT_MEMLOCK",
        "ulimit -l",
        "the run goes on without it",
    ] {
        assert!(stderr.contains(expected), "no {expected:?} in\n{stderr}");
    }
    assert!(stdout.contains("host: SCHED_OTHER, 0 KiB locked in memory"), "{stdout}");
    let report = check_timing_files(&csv, &json, 0.01, 0.1, 10);
    let refused = report["requested"]["refused"].as_array().unwrap();
    assert_eq!(refused.len(), 2, "{report}");
    assert_eq!(refused[0]["request"].as_str(), Some("SCHED_FIFO priority 20"));
    assert_eq!(report["host"]["policy"].as_str(), Some("SCHED_OTHER"));
}

#[test]
fn require_rt_under_a_refusal_runs_nothing_and_writes_nothing() {
    let mut command = match unprivileged() {
        Ok(command) => command,
        Err(reason) => {
            println!("skipped: {reason}");
            return;
        }
    };
    let (out, csv, json) = outputs("realtime-required");
    let mut args = run_args("0.01", "0.1", &out);
    args.extend(["--rt-priority", PRIORITY, "--require-rt"].map(String::from));
    let (code, stdout, stderr) = text(&command.args(&args).output().unwrap());
    assert_eq!(code, EXIT_FAILED, "{stdout}{stderr}");
    assert!(stderr.contains("cosim: SCHED_FIFO priority 20 refused: EPERM"), "{stderr}");
    assert!(stderr.contains("--require-rt: 1 host setting refused; nothing run"), "{stderr}");
    assert!(!stderr.contains("real time x1"), "the run did not start: {stderr}");
    assert!(stdout.is_empty(), "{stdout}");
    for path in [&out, &csv, &json] {
        assert!(!path.exists(), "{} was written", path.display());
    }
}

/// The SCHED_FIFO range as chrt(1) reports it ("SCHED_FIFO min/max priority : 1/99").
fn fifo_range() -> (i32, i32) {
    let Ok(output) = Command::new("chrt").arg("-m").output() else {
        return FIFO_RANGE;
    };
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .find_map(|l| {
            let (min, max) =
                l.strip_prefix("SCHED_FIFO")?.rsplit(':').next()?.trim().split_once('/')?;
            Some((min.parse().ok()?, max.parse().ok()?))
        })
        .unwrap_or(FIFO_RANGE)
}

#[test]
fn bad_host_values_are_refused_before_anything_is_loaded() {
    // The FMUs do not exist: a message about them would mean the values were checked late.
    let missing = common::work_dir().join("no-such.fmu");
    let missing = missing.to_str().unwrap();
    let base = ["run", "--plant", missing, "--controller", missing, "--realtime"];
    let (min, max) = fifo_range();
    let own = std::fs::read_to_string("/proc/self/status").unwrap();
    let allowed = allowed_cpus(&own);
    let outside = (0..1024).find(|c| !allowed.contains(c)).unwrap();
    let outside_text = outside.to_string();
    let too_high = (max + 1).to_string();
    let too_low = (min - 1).to_string();
    let cases: Vec<(Vec<&str>, String)> = vec![
        (
            vec!["--rt-priority", "200"],
            format!("--rt-priority: SCHED_FIFO priority 200 is outside the range {min} to {max}"),
        ),
        (
            vec!["--rt-priority", &too_high],
            format!("priority {too_high} is outside the range {min} to {max}"),
        ),
        (
            vec!["--rt-priority", &too_low],
            format!("priority {too_low} is outside the range {min} to {max}"),
        ),
        (vec!["--cpu", "1-0"], "the range 1-0 goes down".to_string()),
        (vec!["--cpu", "x"], "\"x\" is not a CPU number".to_string()),
        (
            vec!["--cpu", &outside_text],
            format!("--cpu: CPU {outside} is not one this process may run on"),
        ),
    ];
    for (extra, expected) in cases {
        let output = cosim().args(base).args(&extra).output().unwrap();
        let (code, stdout, stderr) = text(&output);
        assert_eq!(code, EXIT_FAILED, "{extra:?}: {stdout}{stderr}");
        assert!(stderr.contains(&expected), "{extra:?}: no {expected:?} in {stderr}");
        assert!(!stderr.contains("no-such.fmu"), "{extra:?}: {stderr}");
    }
    // A real-time priority for a run that is not paced.
    let output = cosim()
        .args(["run", "--plant", missing, "--controller", missing, "--rt-priority", PRIORITY])
        .output()
        .unwrap();
    let (code, _, stderr) = text(&output);
    assert_eq!(code, EXIT_FAILED);
    assert!(stderr.contains("--rt-priority needs --realtime"), "{stderr}");
}

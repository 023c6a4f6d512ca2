//! `cosim run --realtime` stopped by a signal: the exit code 130, the line naming the time of
//! the interruption, a CSV that ends with a complete row at that time, and the timing files
//! beside it completed for the steps done. Each test runs a child for about a second of wall
//! time; nothing is asserted on timing precision.

mod common;

use std::io::{BufRead, BufReader, Read};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The exit code documented in docs/master.md for a run stopped by a signal.
const EXIT_INTERRUPTED: i32 = 130;
const STEP_S: f64 = 0.01;
/// Long enough that only the signal can end the run.
const STOP_S: &str = "1000";
/// How long the child runs in real time before the signal.
const RUN_FOR: Duration = Duration::from_millis(600);
/// If the child is still running this long after the signal, the test fails.
const GIVE_UP_AFTER: Duration = Duration::from_secs(20);

fn start(out: &std::path::Path) -> Child {
    let lag = common::lag_fmu();
    let lag = lag.to_str().unwrap();
    Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(common::lag_loop_args(lag))
        .args([
            "--step",
            &STEP_S.to_string(),
            "--stop",
            STOP_S,
            "--realtime",
            "--record",
            "controller.y,plant.y",
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Sends `signal` once the child says it runs in real time (its handler is installed then),
/// and returns (exit code, stdout, wall time from the spawn to the exit).
fn interrupt(signal: &str, out: &std::path::Path) -> (i32, String, Duration) {
    let spawned = Instant::now();
    let mut child = start(out);
    let mut stderr = BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    stderr.read_line(&mut line).unwrap();
    assert!(line.contains("real time x1"), "unexpected first line: {line}");
    std::thread::sleep(RUN_FOR);
    let status = Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap();
    assert!(status.success());
    let signalled = Instant::now();
    let code = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status.code();
        }
        if signalled.elapsed() > GIVE_UP_AFTER {
            child.kill().unwrap();
            panic!("cosim did not stop within {GIVE_UP_AFTER:?} of {signal}");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let wall = spawned.elapsed();
    let mut stdout = String::new();
    child.stdout.take().unwrap().read_to_string(&mut stdout).unwrap();
    (code.unwrap_or(-1), stdout, wall)
}

/// The timing files beside `out` hold one row per step done and a report that says the run
/// was interrupted.
fn check_timing(out: &std::path::Path, steps: usize) {
    let csv = std::fs::read_to_string(out.with_extension("timing.csv")).unwrap();
    assert!(csv.ends_with('\n'), "the last timing row is not complete");
    assert_eq!(csv.lines().count(), 1 + steps, "a header and one row per step");
    let json = std::fs::read_to_string(out.with_extension("timing.json")).unwrap();
    let report: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(report["stop_reason"].as_str(), Some("interrupted"), "{report}");
    assert_eq!(report["steps"].as_u64(), Some(steps as u64), "{report}");
}

/// Checks the CSV: a header, then complete rows at t = 0, h, 2h, ... up to `final_time`;
/// the number of steps.
fn check_csv(out: &std::path::Path, final_time: f64) -> usize {
    let text = std::fs::read_to_string(out).unwrap();
    assert!(text.ends_with('\n'), "the last row is not complete");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time,controller.y,plant.y"));
    let rows: Vec<Vec<f64>> = lines
        .map(|line| {
            let fields: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
            assert_eq!(fields.len(), 3, "row {line:?}");
            fields
        })
        .collect();
    for (k, row) in rows.iter().enumerate() {
        assert!((row[0] - k as f64 * STEP_S).abs() < 1e-9, "row {k}: {row:?}");
        // controller.y = 1 - exp(-t / 1 s) (the fixture's T): a real trajectory, not zeros.
        let expected = 1.0 - (-row[0]).exp();
        assert!((row[1] - expected).abs() < 1e-12, "row {k}: {row:?}");
    }
    assert_eq!(rows.last().unwrap()[0], final_time);
    rows.len() - 1
}

fn interrupted_time(stdout: &str) -> f64 {
    let line = stdout
        .lines()
        .find_map(|l| l.strip_prefix("interrupted at t = "))
        .unwrap_or_else(|| panic!("no interruption line in {stdout}"));
    line.strip_suffix(" s").unwrap().parse().unwrap()
}

fn check(signal: &str, file: &str) {
    let out = common::work_dir().join(file);
    let _ = std::fs::remove_file(&out);
    let (code, stdout, wall) = interrupt(signal, &out);
    assert_eq!(code, EXIT_INTERRUPTED, "{stdout}");
    let time = interrupted_time(&stdout);
    // At 1x the simulated time can not run ahead of the wall time (plus the step under way).
    assert!(time > 0.0 && time <= wall.as_secs_f64() + STEP_S, "{time} s after {wall:?}");
    assert!(stdout.contains("(interrupted)"), "{stdout}");
    let steps = check_csv(&out, time);
    check_timing(&out, steps);
}

#[test]
fn sigint_stops_a_realtime_run_with_130_and_a_complete_csv() {
    check("-INT", "interrupt-int.csv");
}

#[test]
fn sigterm_does_the_same() {
    check("-TERM", "interrupt-term.csv");
}

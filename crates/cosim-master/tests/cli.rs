//! The `cosim` binary: exit codes and messages, with the hand-written C lag FMU.

mod common;

use std::process::Command;

fn cosim(args: &[&str]) -> (i32, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_cosim")).args(args).output().unwrap();
    let text = String::from_utf8_lossy(&output.stdout).into_owned()
        + &String::from_utf8_lossy(&output.stderr);
    (output.status.code().unwrap_or(-1), text)
}

#[test]
fn check_exits_1_with_the_verdict_and_reasons() {
    let lag = common::lag_fmu();
    let (code, text) = cosim(&["check", "--controller", lag.to_str().unwrap()]);
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("Verdict: DOES NOT CONFORM"), "{text}");
    assert!(text.contains("- input x: missing"), "{text}");
}

#[test]
fn run_connects_sets_parameters_and_writes_csv() {
    let lag = common::lag_fmu();
    let lag = lag.to_str().unwrap();
    let out = common::work_dir().join("cli-run.csv");
    let mut args = common::lag_loop_args(lag);
    args.extend([
        "--param",
        "controller.T=0.5",
        "--step",
        "0.1",
        "--stop",
        "1",
        "--record",
        "controller.y,plant.y",
        "--out",
        out.to_str().unwrap(),
    ]);
    let (code, text) = cosim(&args);
    assert_eq!(code, 0, "{text}");
    assert!(text.contains("10 steps of 0.1 s to t = 1 s (stop time)"), "{text}");
    let csv = std::fs::read_to_string(&out).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("time,controller.y,plant.y"));
    let last: Vec<f64> =
        csv.lines().last().unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    assert!((last[1] - (1.0 - (-1.0f64 / 0.5).exp())).abs() < 1e-14);
}

#[test]
fn bad_arguments_exit_2_with_a_message() {
    let (code, text) = cosim(&["run", "--plant", "x.fmu"]);
    assert_eq!(code, 2);
    assert!(
        text.contains("the following required arguments were not provided")
            && text.contains("--controller <CONTROLLER.fmu>"),
        "{text}"
    );
    let (code, text) = cosim(&["run", "--controller", "nothere.fmu", "--plant", "x.fmu"]);
    assert_eq!(code, 2);
    assert!(text.contains("cannot read FMU archive nothere.fmu"), "{text}");
}

#[test]
fn every_subcommand_has_help_with_its_defaults_and_there_is_a_version() {
    let (code, text) = cosim(&["run", "--help"]);
    assert_eq!(code, 0, "{text}");
    for needle in [
        "--plant <PLANT.fmu>",
        "--speed-factor <FACTOR>",
        &format!("else {}]", cosim_master::cosim::DEFAULT_STEP_S),
        &format!("else {}]", cosim_master::cosim::DEFAULT_STOP_S),
    ] {
        assert!(text.contains(needle), "run --help lacks {needle:?}:\n{text}");
    }
    let (code, text) = cosim(&["check", "--help"]);
    assert_eq!(code, 0, "{text}");
    assert!(text.contains("[default: no plant"), "{text}");
    let (code, text) = cosim(&["info", "--help"]);
    assert_eq!(code, 0, "{text}");
    assert!(text.contains("<FILE.fmu>"), "{text}");
    let (code, text) = cosim(&["--version"]);
    assert_eq!(code, 0, "{text}");
    assert_eq!(text.trim(), format!("cosim {}", env!("CARGO_PKG_VERSION")));
}

/// The rows of a CSV written by `cosim run`: (header, rows of numbers).
fn read_csv(path: &std::path::Path) -> (String, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.ends_with('\n'), "the last row is not complete");
    let mut lines = text.lines();
    let header = lines.next().unwrap().to_string();
    let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    (header, rows)
}

/// `controller.u = 1` through the lag, recorded: controller.y = 1 - exp(-t / 1 s) exactly
/// (the fixture steps the lag exactly, whatever the step size).
fn lag_run(extra: &[&str], out: &std::path::Path) -> (i32, String) {
    let lag = common::lag_fmu();
    let lag = lag.to_str().unwrap();
    let mut args = common::lag_loop_args(lag);
    args.extend(["--record", "controller.y,plant.y", "--out", out.to_str().unwrap()]);
    args.extend_from_slice(extra);
    cosim(&args)
}

#[test]
fn the_last_step_is_shortened_to_end_at_the_stop_time_exactly() {
    for (step, stop, times) in [
        ("0.3", "1", vec![0.0, 0.3, 0.6, 0.9, 1.0]),
        ("0.01", "10.005", (0..=1000).map(|k| k as f64 * 0.01).chain([10.005]).collect()),
    ] {
        let out = common::work_dir().join(format!("cli-stop-{stop}.csv"));
        let (code, text) = lag_run(&["--step", step, "--stop", stop], &out);
        assert_eq!(code, 0, "{text}");
        let (_, rows) = read_csv(&out);
        assert_eq!(rows.len(), times.len(), "{text}");
        for (row, t) in rows.iter().zip(&times) {
            assert!((row[0] - t).abs() < 1e-9, "{row:?} at {t}");
            assert!((row[1] - (1.0 - (-row[0]).exp())).abs() < 1e-12, "{row:?}");
        }
        let last = rows.last().unwrap();
        assert_eq!(last[0], stop.parse::<f64>().unwrap(), "the CSV ends at the stop time exactly");
    }
}

#[test]
fn a_stop_time_off_the_steps_is_refused_for_a_fixed_step_fmu() {
    let xml = common::lag_xml_with(
        "canHandleVariableCommunicationStepSize=\"true\"",
        "canHandleVariableCommunicationStepSize=\"false\"",
    );
    let fixed = common::lag_fmu_with("cli-fixed-step.fmu", &xml, "lag");
    let fixed = fixed.to_str().unwrap();
    let (code, text) = cosim(&[
        "run",
        "--plant",
        fixed,
        "--controller",
        fixed,
        "--connect",
        "controller.y -> plant.u",
        "--step",
        "0.1",
        "--stop",
        "1.05",
    ]);
    assert_eq!(code, 2, "{text}");
    assert!(
        text.contains("canHandleVariableCommunicationStepSize=\"false\"")
            && text.contains("give a stop time of 1 s or 1.1 s"),
        "{text}"
    );
}

#[test]
fn a_run_whose_plant_fails_at_5_s_keeps_the_rows_up_to_5_s() {
    let out = common::work_dir().join("cli-fails-at-5.csv");
    let (code, text) =
        lag_run(&["--step", "0.01", "--stop", "10", "--param", "plant.fail_time=5"], &out);
    assert_eq!(code, 2, "{text}");
    let lag = common::lag_fmu();
    for part in [
        format!(
            "at t = 5 s (the step to 5.01 s), FMU {}: plant: fmi2DoStep returned fmi2Error",
            lag.display()
        ),
        "failing as asked at t = 5 s".to_string(),
        format!("{} holds the 501 rows up to t = 5 s", out.display()),
    ] {
        assert!(text.contains(&part), "{part}:\n{text}");
    }
    let (_, rows) = read_csv(&out);
    assert_eq!(rows.len(), 501);
    assert_eq!(rows.last().unwrap()[0], 5.0);
    assert!((rows.last().unwrap()[1] - (1.0 - (-5.0f64).exp())).abs() < 1e-12);
}

#[test]
fn the_output_is_checked_before_the_fmus_load_and_is_never_an_input() {
    let lag = common::lag_fmu();
    let lag_text = lag.to_str().unwrap();
    let before = std::fs::read(&lag).unwrap();
    let dir = common::work_dir();
    let missing = dir.join("no-such-folder").join("out.csv");
    for (out, message) in [
        (
            lag_text.to_string(),
            format!("--out {lag_text}: is the FMU {lag_text}: an input is never overwritten"),
        ),
        (dir.to_str().unwrap().to_string(), "is a folder".to_string()),
        (missing.to_str().unwrap().to_string(), "no-such-folder does not exist".to_string()),
    ] {
        let (code, text) = cosim(&[
            "run",
            "--plant",
            lag_text,
            "--controller",
            lag_text,
            "--out",
            &out,
            "--stop",
            "1",
        ]);
        assert_eq!(code, 2, "{text}");
        assert!(text.contains(&message), "{message}:\n{text}");
        assert!(!text.contains("steps of"), "no step was taken: {text}");
    }
    assert_eq!(std::fs::read(&lag).unwrap(), before, "the FMU is untouched");
    // A full disk fails on the header, before the first step.
    let (code, text) = lag_run(&["--stop", "1"], std::path::Path::new("/dev/full"));
    assert_eq!(code, 2, "{text}");
    assert!(text.contains("cannot write /dev/full") && !text.contains("steps of"), "{text}");
}

#[test]
fn a_run_without_connections_is_warned_about() {
    let lag = common::lag_fmu();
    let lag = lag.to_str().unwrap();
    let (code, text) = cosim(&["run", "--plant", lag, "--controller", lag, "--stop", "0.2"]);
    assert_eq!(code, 0, "{text}");
    assert!(
        text.contains("warning: no connection between the instances")
            && text.contains("is both the plant and the controller"),
        "{text}"
    );
}

#[test]
fn absurd_numbers_on_the_command_line_are_messages_not_panics() {
    let lag = common::lag_fmu();
    let lag = lag.to_str().unwrap();
    let base = ["run", "--plant", lag, "--controller", lag, "--connect", "controller.y -> plant.u"];
    for (extra, message) in [
        (&["--stop", "1e300"][..], "is 1.000e301 steps, more than the limit of 1000000000"),
        (&["--step", "1e-300"], "is 2.000e300 steps, more than the limit of 1000000000"),
        (&["--stop", "1e6", "--max-steps", "1000"], "more than the limit of 1000 (RunLimits"),
        (&["--speed-factor", "1e-300"], "longer than any wall-clock duration"),
        (&["--speed-factor", "0"], "the real-time speed factor must be finite and > 0"),
        (&["--stop", "NaN"], "the stop time NaN s is not finite and after the start time 0 s"),
        (&["--step", "inf"], "the communication step must be finite and > 0 s, got inf"),
        (&["--max-unpacked-size", "lots"], "\"lots\" is not a byte count"),
    ] {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        let (code, text) = cosim(&args);
        assert_eq!(code, 2, "{extra:?}: {text}");
        assert!(text.contains(message), "{extra:?}: {message}\n{text}");
        assert!(!text.contains("panicked"), "{extra:?}: {text}");
    }
}

#[test]
fn info_shows_what_a_user_of_the_fmu_needs() {
    let lag = common::lag_fmu();
    let (code, text) = cosim(&["info", lag.to_str().unwrap()]);
    assert_eq!(code, 0, "{text}");
    for part in [
        "Lag (FMI 2.0, modelIdentifier lag, guid {6c61672d-0000-5000-8000-000000000001})",
        "DefaultExperiment: startTime 0 s, stopTime 2 s, stepSize 0.1 s, tolerance -",
        "canGetAndSetFMUstate                     yes",
        "canBeInstantiatedOnlyOncePerProcess      no",
        "binary: not loaded (--load loads it)",
        "11 variables:",
    ] {
        assert!(text.contains(part), "{part}:\n{text}");
    }
    // T: a fixed parameter with its unit and start value 1; label: a String parameter.
    let t = text.lines().find(|l| l.trim_start().starts_with("T ")).unwrap();
    let fields: Vec<&str> = t.split_whitespace().collect();
    assert_eq!(fields, ["T", "Real", "parameter", "fixed", "2", "1", "s"], "{t}");
    assert!(text.lines().any(|l| l.contains("label") && l.contains("\"lag\"")), "{text}");
}

//! Signals at every stage of every subcommand: SIGINT and SIGTERM, once and twice, while an
//! FMU unpacks (`info --load`, `check`, `run`) and in the middle of a run. Afterwards the
//! child's TMPDIR is empty, the exit code is 130, and a run's rows so far are on disk as
//! whole rows. (`check` in the middle of its closed loop: tests/master_signals.rs of the
//! root package, which has a controller that can drive a plant.)

mod common;

use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// The exit code documented in docs/master.md for a command stopped by a signal.
const EXIT_INTERRUPTED: i32 = 130;
/// The entry that makes unpacking last: 512 MiB, stored (a few hundred ms to copy).
const BIG_ENTRY_BYTES: usize = 512 << 20;
/// Between the two signals of a pair.
const SECOND_SIGNAL_AFTER: Duration = Duration::from_millis(20);
/// How long the stuck plant step of the second-signal test would last.
const STUCK_STEP: Duration = Duration::from_secs(60);
/// If a child is still running this long after the signal, the test fails.
const GIVE_UP_AFTER: Duration = Duration::from_secs(30);

/// The lag FMU with a big stored resource: unpacking it takes long enough to be interrupted.
fn big_fmu() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let path = common::work_dir().join("signals-big.fmu");
        let file = std::fs::File::create(&path).unwrap();
        let mut zip = zip::ZipWriter::new(std::io::BufWriter::new(file));
        let stored = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored);
        use std::io::Write;
        zip.start_file("modelDescription.xml", stored).unwrap();
        zip.write_all(common::LAG_XML.as_bytes()).unwrap();
        zip.start_file("binaries/linux64/lag.so", stored).unwrap();
        zip.write_all(&std::fs::read(common::lag_library()).unwrap()).unwrap();
        zip.start_file("resources/big.bin", stored).unwrap();
        let chunk = vec![0u8; 1 << 20];
        for _ in 0..BIG_ENTRY_BYTES / chunk.len() {
            zip.write_all(&chunk).unwrap();
        }
        zip.finish().unwrap();
        path
    })
}

struct Running {
    child: Child,
    tmp: PathBuf,
    case: String,
}

fn spawn(case: &str, args: &[&str]) -> Running {
    let tmp = common::work_dir().join("signals").join(case);
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(args)
        .env("TMPDIR", &tmp)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    Running { child, tmp, case: case.to_string() }
}

impl Running {
    /// Waits until the child has made its first temporary folder (it is unpacking).
    fn wait_for_unpacking(&mut self) {
        let since = Instant::now();
        loop {
            if std::fs::read_dir(&self.tmp).unwrap().next().is_some() {
                return;
            }
            assert!(
                self.child.try_wait().unwrap().is_none(),
                "{}: exited before unpacking",
                self.case
            );
            assert!(since.elapsed() < GIVE_UP_AFTER, "{}: never unpacked", self.case);
            std::thread::sleep(Duration::from_millis(1));
        }
    }

    /// Sends `signal` (e.g. "-INT"); with `twice`, again after [`SECOND_SIGNAL_AFTER`] if the
    /// child is still there.
    fn signal(&mut self, signal: &str, twice: bool) {
        let send =
            |pid: u32| Command::new("kill").args([signal, &pid.to_string()]).status().unwrap();
        assert!(send(self.child.id()).success(), "{}: kill failed", self.case);
        if twice {
            std::thread::sleep(SECOND_SIGNAL_AFTER);
            if self.child.try_wait().unwrap().is_none() {
                let _ = send(self.child.id());
            }
        }
    }

    /// Waits for the exit; (code, stdout, stderr). Asserts that TMPDIR is empty.
    fn finish(mut self) -> (i32, String, String) {
        let since = Instant::now();
        let status = loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                break status;
            }
            if since.elapsed() > GIVE_UP_AFTER {
                self.child.kill().unwrap();
                panic!("{}: did not stop within {GIVE_UP_AFTER:?}", self.case);
            }
            std::thread::sleep(Duration::from_millis(5));
        };
        let mut stdout = String::new();
        let mut stderr = String::new();
        self.child.stdout.take().unwrap().read_to_string(&mut stdout).unwrap();
        self.child.stderr.take().unwrap().read_to_string(&mut stderr).unwrap();
        let left: Vec<_> =
            std::fs::read_dir(&self.tmp).unwrap().map(|e| e.unwrap().path()).collect();
        assert!(left.is_empty(), "{}: left in TMPDIR: {left:?}\n{stderr}", self.case);
        (status.code().unwrap_or(-1), stdout, stderr)
    }
}

const SIGNALS: [&str; 2] = ["-INT", "-TERM"];

#[test]
fn a_signal_while_unpacking_stops_every_subcommand_and_leaves_nothing() {
    let big = big_fmu().to_str().unwrap();
    let lag = common::lag_fmu();
    let lag = lag.to_str().unwrap();
    let commands: [(&str, Vec<&str>); 3] = [
        ("info", vec!["info", "--load", big]),
        ("check", vec!["check", "--controller", big, "--plant", lag]),
        (
            "run",
            vec![
                "run",
                "--plant",
                big,
                "--controller",
                lag,
                "--connect",
                "controller.y -> plant.u",
            ],
        ),
    ];
    for (name, args) in &commands {
        for signal in SIGNALS {
            for twice in [false, true] {
                let case =
                    format!("unpack-{name}{signal}-{}", if twice { "twice" } else { "once" });
                let mut running = spawn(&case, args);
                running.wait_for_unpacking();
                running.signal(signal, twice);
                let (code, _, stderr) = running.finish();
                assert_eq!(code, EXIT_INTERRUPTED, "{case}: {stderr}");
                let said = stderr.contains("interrupted while unpacking")
                    || stderr.contains("second signal: exiting now");
                assert!(said, "{case}: {stderr}");
                if !twice {
                    assert!(stderr.contains("interrupted while unpacking"), "{case}: {stderr}");
                }
            }
        }
    }
}

/// Checks the CSV: a header, then complete rows at t = 0, h, 2h, ...; returns the last time.
fn check_rows(out: &Path, step_s: f64) -> f64 {
    let text = std::fs::read_to_string(out).unwrap();
    assert!(text.ends_with('\n'), "the last row is not complete");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time,controller.y,plant.y"));
    let mut last = 0.0;
    for (k, line) in lines.enumerate() {
        let row: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        assert_eq!(row.len(), 3, "row {line:?}");
        assert!((row[0] - k as f64 * step_s).abs() < 1e-9, "row {k}: {row:?}");
        // controller.y = 1 - exp(-t / 1 s): a real trajectory, not zeros.
        assert!((row[1] - (1.0 - (-row[0]).exp())).abs() < 1e-12, "row {k}: {row:?}");
        last = row[0];
    }
    last
}

/// A run mid-way, paced: the lag as controller and plant (the plant's step from t = 0.5 s
/// sleeping 60 s in the twice case, so that a second signal finds it inside an FMU call).
/// Both the results and the timing CSV keep whole rows up to the last step done; the timing
/// JSON is written when the run ends (once), not by the second signal.
#[test]
fn a_signal_mid_run_keeps_the_rows_so_far_and_leaves_nothing() {
    let lag = common::lag_fmu();
    let lag = lag.to_str().unwrap();
    let step = 0.01;
    for signal in SIGNALS {
        for twice in [false, true] {
            let case = format!("run{signal}-{}", if twice { "twice" } else { "once" });
            let out = common::work_dir().join(format!("signals-{case}.csv"));
            let out_text = out.to_str().unwrap().to_string();
            let mut args = common::lag_loop_args(lag);
            args.extend([
                "--step",
                "0.01",
                "--stop",
                "1000",
                "--record",
                "controller.y,plant.y",
                "--out",
                &out_text,
            ]);
            // Twice: the plant's step from t = 0.5 s sleeps 60 s, so both signals arrive
            // inside that fmi2DoStep and the second must end the process there, at once.
            // Once: the loop stops itself.
            args.push("--realtime");
            if twice {
                args.extend(["--param", "plant.sleep_from=0.5", "--param", "plant.step_sleep=60"]);
            }
            let timing_csv = out.with_extension("timing.csv");
            let timing_json = out.with_extension("timing.json");
            let _ = std::fs::remove_file(&timing_json);
            let mut running = spawn(&case, &args);
            let mut stderr = BufReader::new(running.child.stderr.take().unwrap());
            let mut line = String::new();
            stderr.read_line(&mut line).unwrap();
            assert!(line.contains("real time x1"), "{case}: first line {line}");
            std::thread::sleep(Duration::from_millis(700));
            running.signal(signal, twice);
            running.child.stderr = None;
            let mut rest = String::new();
            stderr.read_to_string(&mut rest).unwrap();
            let signalled = Instant::now();
            let (code, stdout, _) = finish_without_stderr(running);
            assert_eq!(code, EXIT_INTERRUPTED, "{case}: {stdout}{rest}");
            let last = check_rows(&out, step);
            assert!(last > 0.0, "{case}: rows after t = 0 were kept");
            let timing = std::fs::read_to_string(&timing_csv).unwrap();
            assert!(timing.ends_with('\n'), "{case}: the last timing row is not complete");
            let steps = (last / step).round() as usize;
            assert_eq!(timing.lines().count(), 1 + steps, "{case}: a timing row per step");
            assert_eq!(timing_json.exists(), !twice, "{case}: the JSON only if the run ended");
            if twice {
                assert!(rest.contains("second signal: exiting now"), "{case}: {rest}");
                // The rows up to the stuck step, flushed by the second signal's handler.
                assert!((last - 0.5).abs() < 1e-9, "{case}: last row at {last} s");
                assert!(signalled.elapsed() < STUCK_STEP / 2, "{case}: did not exit at once");
            } else {
                assert!(
                    stdout.contains(&format!("interrupted at t = {last} s")),
                    "{case}: {stdout}"
                );
            }
        }
    }
}

fn finish_without_stderr(mut running: Running) -> (i32, String, String) {
    running.child.stderr = Some(empty_stderr());
    running.finish()
}

/// A stand-in stderr pipe (already read by the test).
fn empty_stderr() -> std::process::ChildStderr {
    Command::new("true").stderr(Stdio::piped()).spawn().unwrap().stderr.take().unwrap()
}

//! The timing files of a paced `cosim run --out X.csv`, beside it: `X.timing.csv`, one row
//! per step (streamed as the run goes, like the results), and `X.timing.json`, the report,
//! the host settings asked for and those in effect (written when the run ends).

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use cosim_master::cosim::FLUSH_INTERVAL;
use cosim_master::host::{HostRequest, HostState, Refusal};
use cosim_master::pacing::histogram::RELATIVE_PRECISION;
use cosim_master::pacing::micros;
use cosim_master::{PacingReport, Percentiles, StepTiming};
use serde::Serialize;

/// The header of the timing CSV.
pub const COLUMNS: &str = "step,time_s,lateness_us,busy_us,slack_us";

/// Bytes buffered before a write to the file (whole rows).
const BUFFER_BYTES: usize = 1 << 16;

/// The two files beside the results file.
#[derive(Clone, Debug)]
pub struct TimingPaths {
    pub csv: PathBuf,
    pub json: PathBuf,
}

impl TimingPaths {
    /// `X.csv` gives `X.timing.csv` and `X.timing.json`; a name without the `.csv` extension
    /// keeps it whole: `results` gives `results.timing.csv`.
    pub fn beside(out: &Path) -> TimingPaths {
        let is_csv = out.extension().is_some_and(|e| e.eq_ignore_ascii_case("csv"));
        let stem = if is_csv { out.with_extension("") } else { out.to_path_buf() };
        let with = |suffix: &str| {
            let mut name = stem.clone().into_os_string();
            name.push(suffix);
            PathBuf::from(name)
        };
        TimingPaths { csv: with(".timing.csv"), json: with(".timing.json") }
    }
}

/// Microseconds with three decimals, exact for whole nanoseconds: `-12.345`.
fn micros_text(ns: i128) -> String {
    let sign = if ns < 0 { "-" } else { "" };
    let abs = ns.unsigned_abs();
    format!("{sign}{}.{:03}", abs / 1000, abs % 1000)
}

fn nanos(duration: Duration) -> i128 {
    duration.as_nanos() as i128
}

/// The timing CSV being written, one whole line per step, flushed at least every
/// [`FLUSH_INTERVAL`].
pub struct TimingCsv {
    path: PathBuf,
    out: BufWriter<File>,
    line: String,
    rows: u64,
    last_flush: Instant,
}

impl TimingCsv {
    /// Creates (or truncates) `path` and writes the header, flushed.
    pub fn create(path: &Path) -> io::Result<TimingCsv> {
        let mut out = BufWriter::with_capacity(BUFFER_BYTES, File::create(path)?);
        writeln!(out, "{COLUMNS}")?;
        out.flush()?;
        Ok(TimingCsv {
            path: path.to_path_buf(),
            out,
            line: String::new(),
            rows: 0,
            last_flush: Instant::now(),
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Rows written (the header not counted).
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// One row: the step, the time its row of results has (the end of the step, s), its
    /// lateness, busy time and slack in µs.
    pub fn write(&mut self, timing: &StepTiming, time_s: f64) -> io::Result<()> {
        use std::fmt::Write as _;
        self.line.clear();
        let _ = writeln!(
            self.line,
            "{},{time_s:?},{},{},{}",
            timing.step,
            micros_text(nanos(timing.lateness)),
            micros_text(nanos(timing.busy)),
            micros_text(i128::from(timing.slack_ns))
        );
        self.out.write_all(self.line.as_bytes())?;
        self.rows += 1;
        if self.last_flush.elapsed() >= FLUSH_INTERVAL {
            self.flush()?;
        }
        Ok(())
    }

    pub fn flush(&mut self) -> io::Result<()> {
        self.out.flush()?;
        self.last_flush = Instant::now();
        Ok(())
    }
}

/// Percentiles in µs.
#[derive(Serialize)]
struct PercentilesUs {
    p50: f64,
    p99: f64,
    max: f64,
    mean: f64,
}

impl From<&Percentiles> for PercentilesUs {
    fn from(p: &Percentiles) -> Self {
        PercentilesUs {
            p50: micros(p.p50),
            p99: micros(p.p99),
            max: micros(p.max),
            mean: micros(p.mean),
        }
    }
}

#[derive(Serialize)]
struct WorstOverrun {
    step: u64,
    late_us: f64,
}

/// What the host was asked for, and what it refused.
#[derive(Serialize)]
struct Requested<'a> {
    #[serde(flatten)]
    request: &'a HostRequest,
    require_rt: bool,
    refused: &'a [Refusal],
}

#[derive(Serialize)]
struct TimingJson<'a> {
    speed_factor: f64,
    step_s: f64,
    /// Why the run ended: "stop time", "interrupted", ...
    stop_reason: &'a str,
    steps: u64,
    wall_time_s: f64,
    overruns: u64,
    worst_overrun: Option<WorstOverrun>,
    lateness_us: PercentilesUs,
    busy_us: PercentilesUs,
    /// p50 and p99 exceed the exact nearest-rank values by at most this fraction.
    percentile_relative_precision: f64,
    requested: Requested<'a>,
    host: &'a HostState,
}

/// What goes into the JSON beside the pacer's report.
pub struct RunFacts<'a> {
    pub step_s: f64,
    pub stop_reason: &'a str,
    pub request: &'a HostRequest,
    pub require_rt: bool,
    pub refusals: &'a [Refusal],
    pub host: &'a HostState,
}

/// Writes the JSON report (pretty-printed, with a final newline).
pub fn write_json(path: &Path, report: &PacingReport, facts: &RunFacts<'_>) -> io::Result<()> {
    let json = TimingJson {
        speed_factor: report.speed_factor,
        step_s: facts.step_s,
        stop_reason: facts.stop_reason,
        steps: report.steps,
        wall_time_s: report.wall_time.as_secs_f64(),
        overruns: report.overruns,
        worst_overrun: report
            .worst
            .map(|w| WorstOverrun { step: w.step, late_us: micros(w.lateness) }),
        lateness_us: (&report.lateness).into(),
        busy_us: (&report.busy).into(),
        percentile_relative_precision: RELATIVE_PRECISION,
        requested: Requested {
            request: facts.request,
            require_rt: facts.require_rt,
            refused: facts.refusals,
        },
        host: facts.host,
    };
    let mut text = serde_json::to_string_pretty(&json).map_err(io::Error::other)?;
    text.push('\n');
    std::fs::write(path, text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_files_go_beside_the_results() {
        let paths = TimingPaths::beside(Path::new("/tmp/rt100.csv"));
        assert_eq!(paths.csv, Path::new("/tmp/rt100.timing.csv"));
        assert_eq!(paths.json, Path::new("/tmp/rt100.timing.json"));
        let paths = TimingPaths::beside(Path::new("out/results"));
        assert_eq!(paths.csv, Path::new("out/results.timing.csv"));
        let paths = TimingPaths::beside(Path::new("a.b.CSV"));
        assert_eq!(paths.json, Path::new("a.b.timing.json"));
    }

    #[test]
    fn microseconds_are_exact_to_the_nanosecond() {
        assert_eq!(micros_text(0), "0.000");
        assert_eq!(micros_text(1), "0.001");
        assert_eq!(micros_text(-1), "-0.001");
        assert_eq!(micros_text(12_345_678), "12345.678");
        assert_eq!(micros_text(-1_000_000), "-1000.000");
    }
}

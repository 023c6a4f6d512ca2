//! Real-time pacing of the step loop, for hardware-in-the-loop benches, and its timing.
//!
//! Communication point t_k = t_start + k h is given the wall-clock instant
//! T_k = T_0 + k h / speed_factor, where T_0 is the instant the first step starts; the last
//! point, the stop time, gets T_0 + (t_stop − t_start) / speed_factor even when the last step
//! is shortened to end there ([`Pacer::set_end`]). Step k (from t_k to t_{k+1}) is
//! **scheduled** to start at T_k and has T_{k+1} as its **deadline**; after computing it the
//! loop waits until T_{k+1}. Deadlines are absolute (computed from k, never accumulated), so
//! neither sleeping too long nor an overrun makes the run drift: after a transient overrun the
//! loop catches up with the wall clock.
//!
//! Each step's timing ([`StepTiming`]): its **lateness**, actual start − scheduled start (how
//! late the wait before it woke up, or how far an earlier overrun pushed it); its **busy**
//! time, from its start to the end of its work (the FMUs' steps and the recording of its
//! row); its **slack**, deadline − end of work, negative for an **overrun**. An overrun is
//! counted, its lateness (end − deadline) kept if it is the worst, and the next step starts
//! at once. Lateness and busy time go into fixed-memory histograms ([`histogram`]) whose
//! percentiles the [`PacingReport`] gives.
//!
//! Waiting sleeps until a margin before the deadline, in slices of at most [`CANCEL_POLL`]
//! so that a cancellation is seen quickly, then spins for the rest (the sleep of the operating
//! system may overshoot by tens of microseconds; the spin does not). The margin is
//! min([`SPIN_MARGIN`], [`SPIN_FRACTION`] × period).
//!
//! The clock is a [`Clock`]: [`WallClock`] in real runs, a fake one in tests, so that the
//! pacer's sleeps and its accounting can be checked without waiting.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

pub mod histogram;

pub use histogram::{Histogram, Percentiles};

/// The longest part of a wait that is spun rather than slept, so that a deadline is met to
/// within microseconds: Linux's nanosleep overshoots by the timer slack (50 µs by default,
/// prctl(2) PR_SET_TIMERSLACK; `cosim` sets 1 ns) plus the scheduling latency, well under
/// 1 ms on an idle core.
pub const SPIN_MARGIN: Duration = Duration::from_millis(1);

/// The largest share of a period that is spun: the margin is min([`SPIN_MARGIN`],
/// [`SPIN_FRACTION`] × period). At 1 kHz a full 1 ms margin would spin the whole period; a
/// thread that never sleeps under SCHED_FIFO uses up the kernel's real-time budget
/// (`/proc/sys/kernel/sched_rt_runtime_us`, 950 ms of each 1 s by default) and is stopped for
/// the rest of the second: 50 ms stalls.
pub const SPIN_FRACTION: f64 = 0.25;

/// The longest single sleep, so that a cancellation (Ctrl-C) is seen within this time even
/// when a step lasts seconds: 50 ms is below the ~100 ms a person perceives as immediate.
pub const CANCEL_POLL: Duration = Duration::from_millis(50);

/// A monotonic clock that can also sleep.
pub trait Clock {
    /// The time elapsed since a fixed origin of this clock (monotonic).
    fn now(&mut self) -> Duration;
    /// Sleeps for about `duration` (the operating system may sleep longer).
    fn sleep(&mut self, duration: Duration);
    /// Called in each turn of the final busy wait.
    fn spin(&mut self) {
        std::hint::spin_loop();
    }
}

impl<C: Clock + ?Sized> Clock for &mut C {
    fn now(&mut self) -> Duration {
        (**self).now()
    }

    fn sleep(&mut self, duration: Duration) {
        (**self).sleep(duration);
    }

    fn spin(&mut self) {
        (**self).spin();
    }
}

/// The operating system's monotonic clock ([`Instant`]) and [`std::thread::sleep`].
#[derive(Clone, Copy, Debug)]
pub struct WallClock {
    origin: Instant,
}

impl WallClock {
    pub fn new() -> Self {
        WallClock { origin: Instant::now() }
    }
}

impl Default for WallClock {
    fn default() -> Self {
        Self::new()
    }
}

impl Clock for WallClock {
    fn now(&mut self) -> Duration {
        self.origin.elapsed()
    }

    fn sleep(&mut self, duration: Duration) {
        std::thread::sleep(duration);
    }
}

/// How a run is paced: `speed_factor` simulated seconds per wall-clock second (1 = real
/// time, 2 = twice as fast as real time, 0.5 = half as fast).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RealTime {
    pub speed_factor: f64,
    /// Print one line on stderr per overrun, as it happens.
    pub log_overruns: bool,
}

impl RealTime {
    /// Real time (speed factor 1), overruns not logged as they happen.
    pub const fn new() -> Self {
        RealTime { speed_factor: 1.0, log_overruns: false }
    }

    /// The speed factor must be finite and > 0.
    pub fn check(&self) -> Result<(), PacingError> {
        if self.speed_factor.is_finite() && self.speed_factor > 0.0 {
            Ok(())
        } else {
            Err(PacingError::SpeedFactor(self.speed_factor))
        }
    }
}

impl Default for RealTime {
    fn default() -> Self {
        Self::new()
    }
}

/// One step that ended after its deadline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Overrun {
    /// The index k of the step (from t_k to t_{k+1}).
    pub step: u64,
    /// How long after its deadline the step's computation ended.
    pub lateness: Duration,
}

/// The timing of one paced step (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StepTiming {
    /// The index k of the step (from t_k to t_{k+1}).
    pub step: u64,
    /// Actual start − scheduled start T_k (never negative: a step does not start early).
    pub lateness: Duration,
    /// From the start of the step to the end of its work.
    pub busy: Duration,
    /// Deadline − end of its work, ns; negative: an overrun by that much.
    pub slack_ns: i64,
}

impl StepTiming {
    pub fn is_overrun(&self) -> bool {
        self.slack_ns < 0
    }
}

/// What the pacer saw during a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PacingReport {
    pub speed_factor: f64,
    /// Steps paced (completed).
    pub steps: u64,
    /// Steps that ended after their deadline.
    pub overruns: u64,
    /// The latest of them, if any.
    pub worst: Option<Overrun>,
    /// Wall time from the start of the first step to the end of the last wait.
    pub wall_time: Duration,
    /// The steps' lateness (start − scheduled start).
    pub lateness: Percentiles,
    /// The steps' busy time.
    pub busy: Percentiles,
}

impl PacingReport {
    fn empty(speed_factor: f64) -> Self {
        PacingReport {
            speed_factor,
            steps: 0,
            overruns: 0,
            worst: None,
            wall_time: Duration::ZERO,
            lateness: Percentiles::default(),
            busy: Percentiles::default(),
        }
    }
}

/// A duration in µs: the one conversion that the printed report and the timing files
/// (`cosim run --realtime`) share, so that the text shows the files' values to its two
/// decimals. (`as_secs_f64() * 1e6` can differ from it in the last bit, which is enough to
/// round 1.255 µs the other way.)
pub fn micros(duration: Duration) -> f64 {
    duration.as_nanos() as f64 / 1e3
}

impl std::fmt::Display for PacingReport {
    /// Three lines: the run and its overruns, the lateness, the busy time.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "real time x{}: {} steps in {:.3} s wall time, {} overruns",
            self.speed_factor,
            self.steps,
            self.wall_time.as_secs_f64(),
            self.overruns
        )?;
        if let Some(worst) = self.worst {
            write!(
                f,
                " (worst {:.3} ms late, step {})",
                worst.lateness.as_secs_f64() * 1e3,
                worst.step
            )?;
        }
        let line = |f: &mut std::fmt::Formatter<'_>, label: &str, p: &Percentiles| {
            write!(
                f,
                "\n{label}: p50 {:.2} µs, p99 {:.2} µs, max {:.2} µs, mean {:.2} µs",
                micros(p.p50),
                micros(p.p99),
                micros(p.max),
                micros(p.mean)
            )
        };
        line(f, "step lateness (start − scheduled)", &self.lateness)?;
        line(f, "step busy time", &self.busy)
    }
}

/// Why a pacer could not be made.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum PacingError {
    #[error("the real-time speed factor must be finite and > 0, got {0}")]
    SpeedFactor(f64),
    #[error("the communication step must be finite and > 0 s, got {0}")]
    Step(f64),
    #[error(
        "a step of {step_s} s at speed factor {speed_factor} lasts longer than any wall-clock \
         duration this machine can wait"
    )]
    Period { step_s: f64, speed_factor: f64 },
}

/// How a wait ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wait {
    /// The deadline was reached (or had passed).
    Reached,
    /// The cancellation flag was set during the wait.
    Cancelled,
}

/// Paces a step loop to a [`Clock`]; see the module doc. Per step k:
/// [`Pacer::step_started`], the work, [`Pacer::finish_step`], [`Pacer::wait_for_next`].
#[derive(Debug)]
pub struct Pacer<C: Clock> {
    clock: C,
    /// The wall-clock length of one step, s: h / speed_factor.
    period_s: f64,
    speed_factor: f64,
    /// min(SPIN_MARGIN, SPIN_FRACTION × period).
    spin_margin: Duration,
    /// T_0, on the clock's scale.
    origin: Duration,
    /// (n, T_n − T_0): the last point and its instant, when set by [`Pacer::set_end`].
    end: Option<(u64, Duration)>,
    /// The step under way and the instant it started.
    started: Option<(u64, Duration)>,
    lateness: Histogram,
    busy: Histogram,
    report: PacingReport,
}

impl<C: Clock> Pacer<C> {
    /// A pacer for steps of `step_s` simulated seconds; T_0 is now.
    pub fn new(mut clock: C, step_s: f64, speed_factor: f64) -> Result<Self, PacingError> {
        RealTime { speed_factor, log_overruns: false }.check()?;
        if !(step_s.is_finite() && step_s > 0.0) {
            return Err(PacingError::Step(step_s));
        }
        let period_s = step_s / speed_factor;
        let Ok(period) = Duration::try_from_secs_f64(period_s) else {
            return Err(PacingError::Period { step_s, speed_factor });
        };
        let spin_margin = SPIN_MARGIN.min(period.mul_f64(SPIN_FRACTION));
        let origin = clock.now();
        Ok(Pacer {
            clock,
            period_s,
            speed_factor,
            spin_margin,
            origin,
            end: None,
            started: None,
            lateness: Histogram::new(),
            busy: Histogram::new(),
            report: PacingReport::empty(speed_factor),
        })
    }

    /// The run has `steps` steps over `span_s` simulated seconds (stop − start): the
    /// deadline of the last step is T_0 + span_s / speed_factor, also when the last step is
    /// shorter than h. Ignored if that instant cannot be represented.
    pub fn set_end(&mut self, steps: u64, span_s: f64) {
        self.end = Duration::try_from_secs_f64(span_s / self.speed_factor)
            .ok()
            .filter(|_| steps > 0)
            .map(|end| (steps, end));
    }

    /// The part of each wait that is spun.
    pub fn spin_margin(&self) -> Duration {
        self.spin_margin
    }

    /// Makes now the instant T_0 (call it just before the first step) and forgets the
    /// timing so far.
    pub fn restart(&mut self) {
        self.origin = self.clock.now();
        self.started = None;
        self.lateness.clear();
        self.busy.clear();
        self.report = PacingReport::empty(self.speed_factor);
    }

    /// T_k, on the clock's scale: T_0 + k h / speed_factor, computed from k (the last point
    /// as [`Pacer::set_end`] says).
    pub fn deadline(&self, point: u64) -> Duration {
        let offset = match self.end {
            Some((last, end)) if point >= last => Ok(end),
            _ => Duration::try_from_secs_f64(point as f64 * self.period_s),
        };
        self.origin.saturating_add(offset.unwrap_or(Duration::MAX))
    }

    /// Step `step` (from t_k to t_{k+1}) starts now.
    pub fn step_started(&mut self, step: u64) {
        let now = self.clock.now();
        self.started = Some((step, now));
    }

    /// Step `step` has done its work: its timing, counted in the report (an overrun if its
    /// deadline T_{k+1} has passed). Without [`Pacer::step_started`] for this step it counts
    /// as started at its scheduled instant T_k (or now, if that is earlier).
    pub fn finish_step(&mut self, step: u64) -> StepTiming {
        let end = self.clock.now();
        let scheduled = self.deadline(step);
        let start = match self.started.take() {
            Some((k, start)) if k == step => start,
            _ => scheduled.min(end),
        };
        let deadline = self.deadline(step + 1);
        let slack_ns = deadline.as_nanos() as i128 - end.as_nanos() as i128;
        let timing = StepTiming {
            step,
            lateness: start.saturating_sub(scheduled),
            busy: end.saturating_sub(start),
            slack_ns: slack_ns.clamp(i128::from(i64::MIN), i128::from(i64::MAX)) as i64,
        };
        self.lateness.record(timing.lateness);
        self.busy.record(timing.busy);
        self.report.steps = self.report.steps.max(step + 1);
        if timing.is_overrun() {
            let overrun = Overrun { step, lateness: end - deadline };
            self.report.overruns += 1;
            if self.report.worst.is_none_or(|w| overrun.lateness > w.lateness) {
                self.report.worst = Some(overrun);
            }
        }
        self.report.wall_time = end.saturating_sub(self.origin);
        timing
    }

    /// Waits until the deadline T_{k+1} of step `step` (at once if it has passed); the wait
    /// ends early if `cancel` becomes true.
    pub fn wait_for_next(&mut self, step: u64, cancel: Option<&AtomicBool>) -> Wait {
        self.wait_until(self.deadline(step + 1), cancel)
    }

    /// Sleeps (in slices of at most [`CANCEL_POLL`]) until the spin margin before
    /// `deadline`, then spins until it.
    pub fn wait_until(&mut self, deadline: Duration, cancel: Option<&AtomicBool>) -> Wait {
        let cancelled = || cancel.is_some_and(|c| c.load(Ordering::Acquire));
        loop {
            if cancelled() {
                self.note_wall_time();
                return Wait::Cancelled;
            }
            let remaining = deadline.saturating_sub(self.clock.now());
            if remaining <= self.spin_margin {
                break;
            }
            self.clock.sleep((remaining - self.spin_margin).min(CANCEL_POLL));
        }
        while self.clock.now() < deadline {
            self.clock.spin();
        }
        self.note_wall_time();
        Wait::Reached
    }

    fn note_wall_time(&mut self) {
        self.report.wall_time = self.clock.now().saturating_sub(self.origin);
    }

    /// The report so far, with the percentiles of the steps finished.
    pub fn report(&self) -> PacingReport {
        PacingReport {
            lateness: self.lateness.percentiles(),
            busy: self.busy.percentiles(),
            ..self.report
        }
    }

    pub fn clock(&self) -> &C {
        &self.clock
    }

    pub fn clock_mut(&mut self) -> &mut C {
        &mut self.clock
    }
}

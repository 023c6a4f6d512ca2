//! The strategies' metrics and the search for the best safe fixed speed, independent of how
//! the loop is run (the pure-Rust [`crate::sim`] loop, or the FMUs through a co-simulation
//! master): the caller feeds samples and gets [`Metrics`]; [`bisect_fixed_speed`] takes a
//! closure `speed -> Metrics` (`shared/design/smrc.md`, "The result that the project must
//! reproduce").

use serde::{Deserialize, Serialize};

/// A command at or beyond this magnitude is at its limit (saturated), 1.
pub const SATURATION_LEVEL: f64 = 1.0 - 1e-9;

/// One controller sample as the metrics see it (all available from the controller FMU's
/// outputs, or any conforming controller's `thruster_cmd` plus the plant's pose).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleRecord<'a> {
    /// t_k, s.
    pub time_s: f64,
    /// How long this sample's commands are held (the time to the next sample), s.
    pub hold_s: f64,
    /// ||p_d(lambda_k) - p_k||, m.
    pub tracking_error_m: f64,
    /// The commands computed at t_k, 1.
    pub thruster_cmd: &'a [f64],
    /// w_k != 0.
    pub smrc_active: bool,
    /// The controller's `path_complete` at t_k.
    pub path_complete: bool,
}

/// What a run achieved.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Completion time: the first sample time at which `path_complete` is true (the reference
    /// reached the end of the path and the vehicle is within e_max of it), s; `None` if the
    /// run ended first.
    pub completion_time_s: Option<f64>,
    /// The largest tracking error over the samples up to completion (or the end), m.
    pub max_tracking_error_m: f64,
    /// Time during which some thruster command was at its limit, s.
    pub saturation_time_s: f64,
    /// Time during which SMRC's w was non-zero, s.
    pub smrc_active_time_s: f64,
    /// Samples recorded.
    pub samples: u64,
}

impl Metrics {
    /// Completed, and the error never exceeded `e_max_m`.
    pub fn keeps_bound(&self, e_max_m: f64) -> bool {
        self.completion_time_s.is_some() && self.max_tracking_error_m <= e_max_m
    }
}

/// Accumulates [`Metrics`] sample by sample; ignores samples after completion.
#[derive(Clone, Debug, Default)]
pub struct MetricsRecorder {
    metrics: Option<Metrics>,
}

impl MetricsRecorder {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn record(&mut self, sample: &SampleRecord<'_>) {
        let m = self.metrics.get_or_insert(Metrics {
            completion_time_s: None,
            max_tracking_error_m: 0.0,
            saturation_time_s: 0.0,
            smrc_active_time_s: 0.0,
            samples: 0,
        });
        if m.completion_time_s.is_some() {
            return;
        }
        m.samples += 1;
        m.max_tracking_error_m = m.max_tracking_error_m.max(sample.tracking_error_m);
        if sample.path_complete {
            m.completion_time_s = Some(sample.time_s);
            return;
        }
        if sample
            .thruster_cmd
            .iter()
            .any(|u| u.abs() >= SATURATION_LEVEL)
        {
            m.saturation_time_s += sample.hold_s;
        }
        if sample.smrc_active {
            m.smrc_active_time_s += sample.hold_s;
        }
    }

    pub fn is_complete(&self) -> bool {
        self.metrics.is_some_and(|m| m.completion_time_s.is_some())
    }

    /// The metrics so far (all zero and not completed when nothing was recorded).
    pub fn finish(&self) -> Metrics {
        self.metrics.unwrap_or(Metrics {
            completion_time_s: None,
            max_tracking_error_m: 0.0,
            saturation_time_s: 0.0,
            smrc_active_time_s: 0.0,
            samples: 0,
        })
    }
}

/// The search interval and tolerance of [`bisect_fixed_speed`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bisection {
    /// A speed expected to keep the bound, m/s.
    pub lower_m_s: f64,
    /// A speed expected to break it, m/s.
    pub upper_m_s: f64,
    /// Stop when the bracket is this narrow, m/s.
    pub tolerance_m_s: f64,
    /// The bound, m.
    pub e_max_m: f64,
}

/// The result of the search: strategy (1) of the paper.
#[derive(Clone, Debug, PartialEq)]
pub struct BisectionResult {
    /// The largest speed found that completes with max error <= e_max, m/s.
    pub speed_m_s: f64,
    pub metrics: Metrics,
    /// Every run, in order: (speed, metrics).
    pub runs: Vec<(f64, Metrics)>,
}

/// Why the search could not start.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BisectionError<E> {
    #[error("even the lower speed {speed_m_s} m/s breaks the bound (max error {max_error_m} m)")]
    LowerBreaksBound { speed_m_s: f64, max_error_m: f64 },
    #[error("run failed: {0}")]
    Run(E),
}

/// The largest fixed speed whose run completes with max tracking error <= e_max, by
/// bisection (assumes the error grows with the speed, which holds for a stable tracking
/// loop on a fixed path). If `upper` already keeps the bound it is the answer.
pub fn bisect_fixed_speed<E>(
    search: &Bisection,
    mut run: impl FnMut(f64) -> Result<Metrics, E>,
) -> Result<BisectionResult, BisectionError<E>> {
    let mut runs = Vec::new();
    let mut evaluate = |speed: f64, runs: &mut Vec<(f64, Metrics)>| {
        let metrics = run(speed).map_err(BisectionError::Run)?;
        runs.push((speed, metrics));
        Ok::<Metrics, BisectionError<E>>(metrics)
    };
    let upper = evaluate(search.upper_m_s, &mut runs)?;
    if upper.keeps_bound(search.e_max_m) {
        return Ok(BisectionResult {
            speed_m_s: search.upper_m_s,
            metrics: upper,
            runs,
        });
    }
    let lower = evaluate(search.lower_m_s, &mut runs)?;
    if !lower.keeps_bound(search.e_max_m) {
        return Err(BisectionError::LowerBreaksBound {
            speed_m_s: search.lower_m_s,
            max_error_m: lower.max_tracking_error_m,
        });
    }
    let (mut good, mut good_metrics, mut bad) = (search.lower_m_s, lower, search.upper_m_s);
    while bad - good > search.tolerance_m_s {
        let middle = 0.5 * (good + bad);
        let metrics = evaluate(middle, &mut runs)?;
        if metrics.keeps_bound(search.e_max_m) {
            (good, good_metrics) = (middle, metrics);
        } else {
            bad = middle;
        }
    }
    Ok(BisectionResult {
        speed_m_s: good,
        metrics: good_metrics,
        runs,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fake(speed: f64) -> Result<Metrics, ()> {
        // An error growing linearly with speed: 0.5 m per m/s; bound 0.25 m -> 0.5 m/s.
        Ok(Metrics {
            completion_time_s: Some(10.0 / speed),
            max_tracking_error_m: 0.5 * speed,
            saturation_time_s: 0.0,
            smrc_active_time_s: 0.0,
            samples: 1,
        })
    }

    #[test]
    fn bisection_finds_the_threshold_within_tolerance() {
        let search = Bisection {
            lower_m_s: 0.05,
            upper_m_s: 2.0,
            tolerance_m_s: 1e-3,
            e_max_m: 0.25,
        };
        let result = bisect_fixed_speed(&search, fake).unwrap();
        assert!(result.speed_m_s <= 0.5 && result.speed_m_s > 0.5 - 1e-3);
        assert!(result.metrics.keeps_bound(0.25));
    }

    #[test]
    fn bisection_reports_a_lower_bound_that_fails() {
        let search = Bisection {
            lower_m_s: 0.6,
            upper_m_s: 2.0,
            tolerance_m_s: 1e-3,
            e_max_m: 0.25,
        };
        assert!(matches!(
            bisect_fixed_speed(&search, fake),
            Err(BisectionError::LowerBreaksBound { .. })
        ));
    }

    #[test]
    fn recorder_stops_at_completion_and_times_saturation() {
        let mut r = MetricsRecorder::new();
        let sat = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let free = [0.5; 6];
        let rows = [
            (0.0, 0.1, &sat, false),
            (0.1, 0.2, &free, false),
            (0.2, 0.15, &sat, true),
            (0.3, 9.0, &sat, false),
        ];
        for (k, (error, hold, cmd, done)) in rows.into_iter().enumerate() {
            r.record(&SampleRecord {
                time_s: 0.1 * k as f64,
                hold_s: 0.1,
                tracking_error_m: error + hold,
                thruster_cmd: cmd,
                smrc_active: false,
                path_complete: done,
            });
        }
        let m = r.finish();
        assert_eq!(m.completion_time_s, Some(0.2));
        assert!((m.max_tracking_error_m - 0.35).abs() < 1e-12);
        assert!((m.saturation_time_s - 0.1).abs() < 1e-12);
        assert_eq!(m.samples, 3);
    }
}

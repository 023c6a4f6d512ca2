//! The paper's three strategies (shared/design/smrc.md, "The result that the project must
//! reproduce") run through the FMUs and the co-simulation master:
//! (1) the largest fixed speed that keeps the error bound, by bisection
//!     (`smrc_control::mission::bisect_fixed_speed`), (2) a fixed speed_nominal, (3) SMRC at
//!     speed_nominal. Shared by `examples/paper_comparison` and `tests/master_paper.rs`.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use cosim_master::{
    CoSimError, CoSimulation, Fmu, LogOptions, LogStatus, Recording, SimulationResult,
    StopCondition, VariablePath,
};
use smrc_control::mission::{
    Bisection, BisectionError, Metrics, MetricsRecorder, SampleRecord, bisect_fixed_speed,
};

/// The slowest speed the bisection tries, m/s: far below smrc.md's 0.29 m/s for the square.
pub const BISECTION_LOWER_M_S: f64 = 0.05;
/// The bisection stops when the bracket is this narrow, m/s.
pub const BISECTION_TOLERANCE_M_S: f64 = 0.005;
/// A run may take this many times the reference's own time L / speed, plus
/// [`STOP_MARGIN_S`], before it is cut (a run that does not complete fails the bound).
pub const STOP_FACTOR: f64 = 2.0;
pub const STOP_MARGIN_S: f64 = 30.0;

/// What one comparison is about.
#[derive(Clone, Debug)]
pub struct Case {
    /// The controller's `path` parameter: a named path or the inline grammar.
    pub path: String,
    /// The tracking error bound, m.
    pub e_max_m: f64,
    /// The speed of strategies (2) and (3), m/s.
    pub speed_nominal_m_s: f64,
    /// Communication step, s; `None`: the FMUs' DefaultExperiment.
    pub step_s: Option<f64>,
}

impl Case {
    pub fn new(path: &str, e_max_m: f64) -> Self {
        Case {
            path: path.to_string(),
            e_max_m,
            speed_nominal_m_s: smrc_control::params::DEFAULT_SPEED_NOMINAL_M_S,
            step_s: None,
        }
    }
}

/// The three strategies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strategy {
    FixedSafe,
    FixedNominal,
    Smrc,
}

impl Strategy {
    pub const ALL: [Strategy; 3] = [Strategy::FixedSafe, Strategy::FixedNominal, Strategy::Smrc];

    pub fn label(self) -> &'static str {
        match self {
            Strategy::FixedSafe => "(1) fixed, keeps the bound",
            Strategy::FixedNominal => "(2) fixed, speed_nominal",
            Strategy::Smrc => "(3) SMRC, speed_nominal",
        }
    }

    /// File-name stem of the run's CSV.
    pub fn stem(self) -> &'static str {
        match self {
            Strategy::FixedSafe => "strategy1_fixed_safe",
            Strategy::FixedNominal => "strategy2_fixed_nominal",
            Strategy::Smrc => "strategy3_smrc",
        }
    }
}

/// One closed-loop run and what it achieved.
#[derive(Clone, Debug)]
pub struct StrategyRun {
    pub strategy: Strategy,
    pub speed_m_s: f64,
    pub metrics: Metrics,
    pub result: SimulationResult,
}

/// The three runs, plus the bisection's.
#[derive(Clone, Debug)]
pub struct Comparison {
    pub case: Case,
    pub path_length_m: f64,
    pub runs: Vec<StrategyRun>,
    /// Every run of the bisection: (speed, metrics, result).
    pub bisection: Vec<(f64, Metrics, SimulationResult)>,
}

impl Comparison {
    pub fn run_of(&self, strategy: Strategy) -> &StrategyRun {
        self.runs.iter().find(|r| r.strategy == strategy).unwrap()
    }

    /// Completion time of a strategy, s (infinite if it did not complete).
    pub fn completion_s(&self, strategy: Strategy) -> f64 {
        self.run_of(strategy)
            .metrics
            .completion_time_s
            .unwrap_or(f64::INFINITY)
    }
}

/// The recorded variables (instance `controller` is SmrcController, `plant` CiscreaAuv).
pub fn recorded() -> Vec<VariablePath> {
    let mut names: Vec<String> = [
        "plant.x",
        "plant.y",
        "plant.z",
        "plant.psi",
        "controller.x_ref",
        "controller.y_ref",
        "controller.lambda",
        "controller.lambda_dot",
        "controller.tracking_error",
        "controller.smrc_active",
        "controller.path_complete",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    names.extend((1..=6).map(|i| format!("controller.thruster_cmd[{i}]")));
    names.extend((1..=6).map(|i| format!("plant.thrust[{i}]")));
    names
        .iter()
        .map(|n| VariablePath::parse(n).unwrap())
        .collect()
}

/// Where the FMUs are: `dist/` of the workspace unless `COSIM_DIST` says otherwise.
pub fn dist_dir() -> PathBuf {
    std::env::var_os("COSIM_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("dist"))
}

/// The two FMUs, loaded once.
pub struct Fmus {
    pub plant: Fmu,
    pub controller: Fmu,
}

impl Fmus {
    pub fn load(dist: &Path) -> Result<Fmus, String> {
        let load = |name: &str| {
            let path = dist.join(format!("{name}.fmu"));
            if !path.is_file() {
                return Err(format!(
                    "{} is missing: build the FMUs first (scripts/dist)",
                    path.display()
                ));
            }
            Fmu::load(&path).map_err(|e| e.to_string())
        };
        Ok(Fmus {
            plant: load("CiscreaAuv")?,
            controller: load("SmrcController")?,
        })
    }
}

/// One closed loop: controller then plant (Gauss-Seidel), until `controller.path_complete`.
pub fn run_once(
    fmus: &Fmus,
    case: &Case,
    path_length_m: f64,
    speed_m_s: f64,
    smrc: bool,
) -> Result<(Metrics, SimulationResult), CoSimError> {
    let mut sim = CoSimulation::new();
    sim.add("controller", fmus.controller.clone())?;
    sim.add("plant", fmus.plant.clone())?;
    sim.connect_by_name()
        .set_assignment(&format!("controller.path={}", case.path))?
        .set_assignment(&format!("controller.e_max={}", case.e_max_m))?
        .set_assignment(&format!("controller.speed_nominal={speed_m_s}"))?
        .set_assignment(&format!("controller.smrc_enabled={smrc}"))?
        .until(StopCondition(VariablePath::parse(
            "controller.path_complete",
        )?))
        .stop_time(STOP_FACTOR * path_length_m / speed_m_s + STOP_MARGIN_S)
        .record(Recording::Selected(recorded()))
        .log_options(LogOptions {
            echo_from: Some(LogStatus::Error),
            debug_logging: false,
        });
    if let Some(step) = case.step_s {
        sim.step_size(step);
    }
    let result = sim.run()?;
    Ok((metrics(&result, sim.effective_step()), result))
}

/// The mission metrics of a run. Row k (time t_k) holds the controller's outputs after its
/// step from t_{k-1}: the sample computed at t_{k-1}, whose commands act on [t_{k-1}, t_k).
pub fn metrics(result: &SimulationResult, step_s: f64) -> Metrics {
    let column = |name: &str| {
        result
            .column_index(name)
            .unwrap_or_else(|| panic!("column {name} is recorded"))
    };
    let error = column("controller.tracking_error");
    let active = column("controller.smrc_active");
    let complete = column("controller.path_complete");
    let commands: Vec<usize> = (1..=6)
        .map(|i| column(&format!("controller.thruster_cmd[{i}]")))
        .collect();
    let mut recorder = MetricsRecorder::new();
    let mut cmd = [0.0; 6];
    for k in 1..result.rows() {
        let row = result.row(k);
        for (c, &index) in cmd.iter_mut().zip(&commands) {
            *c = row[index];
        }
        recorder.record(&SampleRecord {
            time_s: row[0] - step_s,
            hold_s: step_s,
            tracking_error_m: row[error],
            thruster_cmd: &cmd,
            smrc_active: row[active] != 0.0,
            path_complete: row[complete] != 0.0,
        });
    }
    recorder.finish()
}

/// The path's length, m, from the controller crate's own parser (named paths or inline).
pub fn path_length_m(path: &str) -> Result<f64, String> {
    smrc_control::path::load_path(path, None)
        .map(|p| p.length_m())
        .map_err(|e| format!("path {path}: {e}"))
}

/// Runs the three strategies; `progress` gets one line per run.
pub fn compare(
    fmus: &Fmus,
    case: &Case,
    mut progress: impl FnMut(&str),
) -> Result<Comparison, String> {
    let length = path_length_m(&case.path)?;
    let mut bisection_runs = Vec::new();
    let search = Bisection {
        lower_m_s: BISECTION_LOWER_M_S,
        upper_m_s: case.speed_nominal_m_s,
        tolerance_m_s: BISECTION_TOLERANCE_M_S,
        e_max_m: case.e_max_m,
    };
    let found = bisect_fixed_speed(&search, |speed| {
        let (metrics, result) = run_once(fmus, case, length, speed, false)?;
        progress(&format!(
            "  bisection step {:>2}: fixed {speed:.4} m/s -> max error {:.3} m, {} ({})",
            bisection_runs.len() + 1,
            metrics.max_tracking_error_m,
            match metrics.completion_time_s {
                Some(t) => format!("completes in {t:.1} s"),
                None => "does not complete".to_string(),
            },
            if metrics.keeps_bound(case.e_max_m) {
                "keeps the bound"
            } else {
                "breaks the bound"
            }
        ));
        bisection_runs.push((speed, metrics, result));
        Ok::<_, CoSimError>(metrics)
    })
    .map_err(|e| match e {
        BisectionError::Run(e) => e.to_string(),
        other => other.to_string(),
    })?;
    let safe = bisection_runs
        .iter()
        .rev()
        .find(|(s, _, _)| *s == found.speed_m_s)
        .map(|(_, m, r)| (*m, r.clone()))
        .expect("the bisection's answer is one of its runs");
    let mut runs = vec![StrategyRun {
        strategy: Strategy::FixedSafe,
        speed_m_s: found.speed_m_s,
        metrics: safe.0,
        result: safe.1,
    }];
    for (strategy, smrc) in [(Strategy::FixedNominal, false), (Strategy::Smrc, true)] {
        let (metrics, result) = run_once(fmus, case, length, case.speed_nominal_m_s, smrc)
            .map_err(|e| e.to_string())?;
        progress(&format!(
            "  {}: max error {:.3} m",
            strategy.label(),
            metrics.max_tracking_error_m
        ));
        runs.push(StrategyRun {
            strategy,
            speed_m_s: case.speed_nominal_m_s,
            metrics,
            result,
        });
    }
    Ok(Comparison {
        case: case.clone(),
        path_length_m: length,
        runs,
        bisection: bisection_runs,
    })
}

/// The result table, one line per strategy.
pub fn table(comparison: &Comparison) -> String {
    let mut out = format!(
        "path {} ({:.1} m), e_max = {} m, speed_nominal = {} m/s\n",
        comparison.case.path,
        comparison.path_length_m,
        comparison.case.e_max_m,
        comparison.case.speed_nominal_m_s
    );
    out.push_str(&format!(
        "{:<28} {:>12} {:>16} {:>17} {:>19}\n",
        "strategy", "speed (m/s)", "completion (s)", "max error (m)", "at saturation (s)"
    ));
    for run in &comparison.runs {
        let m = &run.metrics;
        out.push_str(&format!(
            "{:<28} {:>12.4} {:>16} {:>17.3} {:>19.2}\n",
            run.strategy.label(),
            run.speed_m_s,
            m.completion_time_s
                .map_or("not completed".to_string(), |t| format!("{t:.2}")),
            m.max_tracking_error_m,
            m.saturation_time_s
        ));
    }
    let (t1, t3) = (
        comparison.completion_s(Strategy::FixedSafe),
        comparison.completion_s(Strategy::Smrc),
    );
    out.push_str(&format!(
        "SMRC completes in {:.1} % of strategy (1)'s time ({:.1} % faster)\n",
        100.0 * t3 / t1,
        100.0 * (1.0 - t3 / t1)
    ));
    out
}

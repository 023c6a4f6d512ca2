//! One mission flown through the two FMUs: the controller (`SmrcController`, instance
//! `controller`) and the plant (`CiscreaAuv`, instance `plant`), connected by name, stepped
//! by the master's Gauss-Seidel loop with the controller first (its command computed from
//! the pose at t_k acts on [t_k, t_k + h)), until the controller's `path_complete` or the
//! time limit.
//!
//! A [`MissionLoop`] makes the instances once ([`cosim_master::Session`]) and flies the
//! mission any number of times: each flight resets the instances (fmi2Reset) and sets the
//! mission's parameters again, with the strategy's speed, and whatever the caller set on
//! the session (e.g. the plant parameters of a sweep).

use std::path::{Path, PathBuf};

use ciscrea_contract::{THRUSTER_CMD, THRUSTER_COUNT};
use cosim_master::conformance::{CONTROLLER, PLANT};
use cosim_master::{
    CoSimError, CoSimulation, Fmu, LoadError, LogOptions, LogStatus, Recording, Row, Session,
    SimulationResult, StopCondition, StopReason, VariablePath, VariableRef,
};
use smrc_control::path::{PathError, load_path};

use crate::bisection::{BisectionError, Criterion};
use crate::metrics::{Metrics, MetricsRecorder, SampleRecord};
use crate::strategy::Strategy;

/// The controller FMU in a dist folder (its modelIdentifier, SmrcController).
pub const CONTROLLER_FMU: &str = "SmrcController.fmu";
/// The plant FMU in a dist folder (its modelIdentifier, CiscreaAuv).
pub const PLANT_FMU: &str = "CiscreaAuv.fmu";
/// The environment variable that names another dist folder.
pub const DIST_ENV: &str = "COSIM_DIST";

/// The controller's variables a mission sets and reads (names of SmrcController's
/// modelDescription.xml; the thruster commands are the contract's).
pub mod controller {
    /// Parameter: the path, a named one or the inline grammar (docs/smrc.md, "Paths").
    pub const PATH: &str = "path";
    /// Parameter: the tracking error bound e_max, m.
    pub const E_MAX: &str = "e_max";
    /// Parameter: the reference's speed, m/s (the fixed speed when SMRC is off).
    pub const SPEED_NOMINAL: &str = "speed_nominal";
    /// Parameter: SMRC on (strategy 3) or off (a fixed speed).
    pub const SMRC_ENABLED: &str = "smrc_enabled";
    /// Output: ||p_d(lambda) - p|| at the sample, m.
    pub const TRACKING_ERROR: &str = "tracking_error";
    /// Output: SMRC's switching term w is non-zero.
    pub const SMRC_ACTIVE: &str = "smrc_active";
    /// Output: the reference is at the path's end and the vehicle within e_max of it.
    pub const PATH_COMPLETE: &str = "path_complete";
}

/// The plant's parameters of the start pose, in [`StartPose::values`] order (CiscreaAuv's
/// modelDescription.xml): north, east, down, yaw.
pub const PLANT_START_POSE: [&str; 4] = ["x0", "y0", "z0", "psi0"];

/// Why a mission could not be flown.
#[derive(Debug, thiserror::Error)]
pub enum MissionError {
    #[error("{} is missing: build the FMUs first (scripts/dist)", path.display())]
    MissingFmu { path: PathBuf },
    #[error(transparent)]
    Load(#[from] LoadError),
    #[error("path {path:?}: {source}")]
    Path {
        path: String,
        #[source]
        source: PathError,
    },
    #[error(transparent)]
    CoSim(#[from] CoSimError),
    #[error("{instance} asked to terminate at t = {time_s} s, before the mission ended")]
    Terminated { instance: String, time_s: f64 },
    #[error(
        "no fixed speed meets {criterion:?}: even the lower speed {speed_m_s} m/s errs by {max_error_m} m, saturated {saturation_time_s} s"
    )]
    NoSafeSpeed { speed_m_s: f64, criterion: Criterion, max_error_m: f64, saturation_time_s: f64 },
}

impl From<BisectionError<MissionError>> for MissionError {
    /// A failed flight as itself; a bisection that could not start as [`MissionError::NoSafeSpeed`].
    fn from(error: BisectionError<MissionError>) -> Self {
        match error {
            BisectionError::Run(error) => error,
            BisectionError::LowerFails { speed_m_s, criterion, max_error_m, saturation_time_s } => {
                MissionError::NoSafeSpeed { speed_m_s, criterion, max_error_m, saturation_time_s }
            }
        }
    }
}

/// The folder `scripts/dist` builds the FMUs into: `dist/` of the workspace.
pub fn workspace_dist() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    // crates/mission -> the workspace root.
    manifest.ancestors().nth(2).unwrap_or(manifest).join("dist")
}

/// Where the FMUs are: `$COSIM_DIST`, else [`workspace_dist`].
pub fn dist_dir() -> PathBuf {
    std::env::var_os(DIST_ENV).map(PathBuf::from).unwrap_or_else(workspace_dist)
}

/// The two FMUs, loaded (unpacked) once for any number of loops.
#[derive(Clone, Debug)]
pub struct Fmus {
    pub controller: Fmu,
    pub plant: Fmu,
}

impl Fmus {
    /// [`CONTROLLER_FMU`] and [`PLANT_FMU`] from `dist`.
    pub fn load(dist: &Path) -> Result<Fmus, MissionError> {
        let load = |file: &str| {
            let path = dist.join(file);
            if !path.is_file() {
                return Err(MissionError::MissingFmu { path });
            }
            Ok(Fmu::load(&path)?)
        };
        Ok(Fmus { controller: load(CONTROLLER_FMU)?, plant: load(PLANT_FMU)? })
    }
}

/// Where the vehicle starts, at rest: the path's start, heading along it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StartPose {
    pub north_m: f64,
    pub east_m: f64,
    pub down_m: f64,
    pub heading_rad: f64,
}

impl StartPose {
    /// In [`PLANT_START_POSE`] order.
    pub fn values(&self) -> [f64; 4] {
        [self.north_m, self.east_m, self.down_m, self.heading_rad]
    }
}

/// How long a run may take before it is cut (and counts as not completed).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeLimit {
    /// A multiple of the reference's own time L / speed, 1.
    pub factor: f64,
    /// Added to it, s.
    pub margin_s: f64,
}

impl TimeLimit {
    /// factor L / speed + margin, s.
    pub fn seconds(&self, length_m: f64, speed_m_s: f64) -> f64 {
        self.factor * length_m / speed_m_s + self.margin_s
    }
}

/// What every flight of a loop shares: the path, the bound, the start, the time limit.
#[derive(Clone, Debug, PartialEq)]
pub struct Mission {
    /// The controller's `path` parameter.
    pub path: String,
    /// The path's length L, m.
    pub length_m: f64,
    pub start: StartPose,
    /// The tracking error bound e_max, m.
    pub e_max_m: f64,
    pub time_limit: TimeLimit,
}

impl Mission {
    /// The mission on `path` (read with the controller crate's own parser, as the FMU does).
    pub fn new(path: &str, e_max_m: f64, time_limit: TimeLimit) -> Result<Mission, MissionError> {
        let parsed = load_path(path, None)
            .map_err(|source| MissionError::Path { path: path.to_string(), source })?;
        let start = parsed.sample(0.0);
        Ok(Mission {
            path: path.to_string(),
            length_m: parsed.length_m(),
            start: StartPose {
                north_m: start.position_m.x,
                east_m: start.position_m.y,
                down_m: start.position_m.z,
                heading_rad: start.heading_rad,
            },
            e_max_m,
            time_limit,
        })
    }

    /// The stop time of a flight at `speed_m_s` with communication step `step_s`, s: the
    /// samples are at t_k = k h for k = 0 ..= ceil(limit / h), the last one at or past the
    /// limit.
    pub fn stop_time_s(&self, speed_m_s: f64, step_s: f64) -> f64 {
        let last_sample = (self.time_limit.seconds(self.length_m, speed_m_s) / step_s).ceil();
        (last_sample + 1.0) * step_s
    }
}

/// How a [`MissionLoop`] runs.
#[derive(Clone, Debug, PartialEq)]
pub struct LoopOptions {
    /// The communication step, s; `None`: the smallest DefaultExperiment stepSize of the FMUs.
    pub step_s: Option<f64>,
    /// The recorded columns (`instance.variable`), in order; the columns the metrics need
    /// are appended when missing.
    pub record: Vec<VariablePath>,
    pub log: LogOptions,
    /// A flight ends at the controller's `path_complete` (true), or flies on to its stop
    /// time (false: to see what the vehicle does after completion; the metrics still end
    /// at completion).
    pub stop_at_completion: bool,
}

impl Default for LoopOptions {
    /// The FMUs' step, only the metrics' columns, errors echoed on stderr.
    fn default() -> Self {
        LoopOptions {
            step_s: None,
            record: Vec::new(),
            log: LogOptions { echo_from: Some(LogStatus::Error), debug_logging: false },
            stop_at_completion: true,
        }
    }
}

/// Where the metrics' values are in a row.
#[derive(Clone, Copy, Debug)]
struct MetricColumns {
    tracking_error: usize,
    smrc_active: usize,
    path_complete: usize,
    thruster_cmd: [usize; THRUSTER_COUNT],
}

impl MetricColumns {
    fn paths() -> Vec<VariablePath> {
        let flags =
            [controller::TRACKING_ERROR, controller::SMRC_ACTIVE, controller::PATH_COMPLETE];
        let commands = (0..THRUSTER_COUNT).map(|i| THRUSTER_CMD.name(i).to_string());
        flags
            .into_iter()
            .map(str::to_string)
            .chain(commands)
            .map(|name| VariablePath::new(CONTROLLER, &name))
            .collect()
    }

    fn find(session: &Session) -> MetricColumns {
        let index = |name: &str| {
            session
                .column_index(&format!("{CONTROLLER}.{name}"))
                .expect("the metrics' columns are recorded")
        };
        MetricColumns {
            tracking_error: index(controller::TRACKING_ERROR),
            smrc_active: index(controller::SMRC_ACTIVE),
            path_complete: index(controller::PATH_COMPLETE),
            thruster_cmd: std::array::from_fn(|i| index(&THRUSTER_CMD.name(i).to_string())),
        }
    }

    /// Row k + 1 holds the controller's outputs after its step from t_k: the sample computed
    /// at t_k, whose commands act on [t_k, t_k + h). The first row (initialization) is no
    /// step's and is not a sample.
    fn record(&self, recorder: &mut MetricsRecorder, row: &Row<'_>) {
        let Some(step) = row.step else {
            return;
        };
        let values = row.values;
        let thruster_cmd: [f64; THRUSTER_COUNT] = self.thruster_cmd.map(|i| values[i]);
        recorder.record(&SampleRecord {
            time_s: step.start_s,
            hold_s: step.size_s,
            tracking_error_m: values[self.tracking_error],
            thruster_cmd: &thruster_cmd,
            smrc_active: values[self.smrc_active] != 0.0,
            path_complete: values[self.path_complete] != 0.0,
        });
    }
}

/// A mission's closed loop, instantiated once and flown any number of times.
pub struct MissionLoop {
    session: Session,
    mission: Mission,
    speed_nominal: VariableRef,
    smrc_enabled: VariableRef,
    e_max: VariableRef,
    columns: MetricColumns,
}

impl std::fmt::Debug for MissionLoop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MissionLoop")
            .field("mission", &self.mission)
            .field("session", &self.session)
            .finish_non_exhaustive()
    }
}

fn at(instance: &str, variable: &str) -> VariablePath {
    VariablePath::new(instance, variable)
}

impl MissionLoop {
    /// Instantiates the two FMUs and sets the mission's path, bound and start pose.
    pub fn new(
        fmus: &Fmus,
        mission: Mission,
        options: &LoopOptions,
    ) -> Result<MissionLoop, MissionError> {
        let mut record = options.record.clone();
        for path in MetricColumns::paths() {
            if !record.contains(&path) {
                record.push(path);
            }
        }
        let mut sim = CoSimulation::new();
        sim.add(CONTROLLER, fmus.controller.clone())?
            .add(PLANT, fmus.plant.clone())?
            .connect_by_name()
            .record(Recording::Selected(record))
            .log_options(options.log);
        if options.stop_at_completion {
            sim.until(StopCondition(at(CONTROLLER, controller::PATH_COMPLETE)));
        }
        if let Some(step) = options.step_s {
            sim.step_size(step);
        }
        let mut session = sim.session()?;
        let path = session.variable(&at(CONTROLLER, controller::PATH))?;
        session.set(path, mission.path.as_str())?;
        let e_max = session.variable(&at(CONTROLLER, controller::E_MAX))?;
        session.set(e_max, mission.e_max_m)?;
        for (name, value) in PLANT_START_POSE.iter().zip(mission.start.values()) {
            let variable = session.variable(&at(PLANT, name))?;
            session.set(variable, value)?;
        }
        Ok(MissionLoop {
            speed_nominal: session.variable(&at(CONTROLLER, controller::SPEED_NOMINAL))?,
            smrc_enabled: session.variable(&at(CONTROLLER, controller::SMRC_ENABLED))?,
            e_max,
            columns: MetricColumns::find(&session),
            session,
            mission,
        })
    }

    pub fn mission(&self) -> &Mission {
        &self.mission
    }

    /// The bound e_max of the following flights, m.
    pub fn set_e_max(&mut self, e_max_m: f64) -> Result<(), MissionError> {
        self.session.set(self.e_max, e_max_m)?;
        self.mission.e_max_m = e_max_m;
        Ok(())
    }

    /// Sets a controller parameter (e.g. a gain of a tuning grid) for the following flights.
    pub fn set_controller(&mut self, name: &str, value: f64) -> Result<(), MissionError> {
        let variable = self.session.variable(&at(CONTROLLER, name))?;
        self.session.set(variable, value)?;
        Ok(())
    }

    /// The time limit of the following flights.
    pub fn set_time_limit(&mut self, limit: TimeLimit) {
        self.mission.time_limit = limit;
    }

    /// The session, to set more variables for the following flights (e.g. the plant's
    /// parameters) or to read its step and columns.
    pub fn session_mut(&mut self) -> &mut Session {
        &mut self.session
    }

    pub fn session(&self) -> &Session {
        &self.session
    }

    fn prepare(&mut self, strategy: Strategy, speed_m_s: f64) -> Result<(), MissionError> {
        self.session.set(self.speed_nominal, speed_m_s)?;
        self.session.set(self.smrc_enabled, strategy.smrc_enabled())?;
        let stop = self.mission.stop_time_s(speed_m_s, self.session.step_size());
        self.session.set_stop_time(stop);
        Ok(())
    }

    /// One flight of `strategy` at `speed_m_s` (the fixed speed, or SMRC's speed_nominal).
    pub fn fly(&mut self, strategy: Strategy, speed_m_s: f64) -> Result<Metrics, MissionError> {
        self.prepare(strategy, speed_m_s)?;
        let columns = self.columns;
        let mut recorder = MetricsRecorder::new();
        let summary =
            self.session.run_observed(&mut |row: &Row<'_>| columns.record(&mut recorder, row))?;
        ended(&summary.stop_reason, summary.final_time_s)?;
        Ok(recorder.finish())
    }

    /// [`MissionLoop::fly`], with every recorded row kept.
    pub fn fly_recorded(
        &mut self,
        strategy: Strategy,
        speed_m_s: f64,
    ) -> Result<(Metrics, SimulationResult), MissionError> {
        self.prepare(strategy, speed_m_s)?;
        let columns = self.columns;
        let mut recorder = MetricsRecorder::new();
        let result =
            self.session.run_recorded(&mut |row: &Row<'_>| columns.record(&mut recorder, row))?;
        ended(&result.stop_reason, result.final_time())?;
        Ok((recorder.finish(), result))
    }
}

/// A flight ends at `path_complete` or its stop time; an FMU that asks to stop earlier
/// (neither of ours does) leaves the mission unfinished for a reason of its own.
fn ended(reason: &StopReason, time_s: f64) -> Result<(), MissionError> {
    match reason {
        StopReason::Terminated(instance) => {
            Err(MissionError::Terminated { instance: instance.clone(), time_s })
        }
        StopReason::StopTime | StopReason::Condition(_) | StopReason::Interrupted => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_last_sample_is_the_first_at_or_past_the_limit() {
        let mission =
            Mission::new("square", 0.25, TimeLimit { factor: 2.0, margin_s: 30.0 }).unwrap();
        // The square is four 4 m sides: L = 16 m; at 1 m/s the limit is 2 * 16 + 30 = 62 s.
        assert_eq!(mission.length_m, 16.0);
        assert_eq!(mission.time_limit.seconds(mission.length_m, 1.0), 62.0);
        // Samples at 0, 0.5, ..., 62 s: the run's last step ends half a step later.
        assert_eq!(mission.stop_time_s(1.0, 0.5), 62.5);
        // 62 / 0.4 = 155: the last sample is k = 155, at 62 s.
        assert!((mission.stop_time_s(1.0, 0.4) - 156.0 * 0.4).abs() < 1e-12);
        // 10 / 3 is not whole: the last sample is k = 4, at 12 s, past the limit.
        let short =
            Mission::new("square", 0.25, TimeLimit { factor: 0.0, margin_s: 10.0 }).unwrap();
        assert!((short.stop_time_s(1.0, 3.0) - 15.0).abs() < 1e-12);
        // The square starts at the origin heading north (heading held at 0).
        assert_eq!(mission.start.values(), [0.0; 4]);
    }

    #[test]
    fn an_unreadable_path_is_refused_with_its_text() {
        let error = Mission::new("0 0 0; 4 y 0", 0.25, TimeLimit { factor: 2.0, margin_s: 30.0 })
            .unwrap_err();
        assert!(error.to_string().starts_with("path \"0 0 0; 4 y 0\": "), "{error}");
    }
}

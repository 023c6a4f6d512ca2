//! Co-simulation of several FMU instances at a fixed communication step.
//!
//! # The algorithm (see docs/master.md)
//!
//! 1. Every member is instantiated (FMI 2.0 spec 2.1.5) under its member name; parameters
//!    and start values given with [`CoSimulation::set`] (and [`Session::set`]) are set
//!    (state *instantiated*).
//! 2. fmi2SetupExperiment(start, stop) and fmi2EnterInitializationMode for every instance.
//! 3. Instances leave initialization in the **reverse** of the step order: before an
//!    instance calls fmi2ExitInitializationMode, its connected inputs are set from the
//!    outputs of the instances that have already left (their initial outputs). With the
//!    default order (controller, plant) the plant leaves first, and the controller starts
//!    from the plant's initial pose.
//! 4. At each communication point t_k = t_start + k h (never accumulated):
//!    - Gauss-Seidel (default): instances in step order; each first gets its inputs from
//!      the sources' latest outputs, then does fmi2DoStep(t_k, h), then its outputs are read.
//!      With (controller, plant): the controller steps from the plant's outputs at t_k; its
//!      new command is set on the plant, which then integrates over [t_k, t_k + h) with it.
//!      So the command computed from the state at t_k acts on [t_k, t_k + h).
//!    - Jacobi: every instance gets its inputs from the outputs at t_k, all step, then all
//!      outputs are read.
//!
//!    A member given its own step n h ([`CoSimulation::member_step`]) takes part only at
//!    every n-th communication point, with fmi2DoStep(t_k, n h), and holds its outputs in
//!    between. An instance's outputs are read after its step when a recorded column or the
//!    stop condition needs them, or when an instance fed by it gets its inputs before the
//!    instance's next step (always for a member with its own step).
//! 5. A row is recorded at t_start and after each macro step; the run stops at the first
//!    communication point at or past the stop time, or where the stop condition (a Boolean
//!    variable) is true after a step, or when an instance reports fmi2Terminated.
//! 6. fmi2Terminate for every instance; instances are freed when dropped.
//!
//! A [`Session`] ([`CoSimulation::session`]) does 1 once and 2 to 6 for every run; each run
//! after the first begins with fmi2Reset of every instance, so that it computes what fresh
//! instances would.
//!
//! With [`CoSimulation::realtime`], each step is paced to the wall clock by a
//! [`crate::pacing::Pacer`] (see [`crate::pacing`]): after step k the loop waits until
//! T_0 + (k + 1) h / speed_factor and counts the steps that end after that deadline. With
//! [`CoSimulation::cancel_flag`], the loop checks the flag before each step (and during each
//! wait) and, when it is set, ends the run as in 6 with [`StopReason::Interrupted`] and the
//! rows up to the last completed step.

mod observer;
mod path;
mod result;
mod session;
mod stream;
mod values;

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use fmi_schema::Causality;

pub use observer::{Observer, Row, RunSummary, StepInfo};
pub use path::{Connection, VariablePath, parse_assignment};
pub use result::{SimulationResult, StopReason, TIME_COLUMN};
pub use session::{Session, StepPlan, VariableRef};
pub use stream::{CsvStream, FLUSH_INTERVAL};

use crate::error::CoSimError;
use crate::loader::Fmu;
use crate::logging::LogOptions;
use crate::pacing::{Clock, RealTime, WallClock};

/// How instances are stepped in one communication step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Order {
    /// One after the other in step order, each from the latest outputs of the others.
    #[default]
    GaussSeidel,
    /// All from the outputs at the start of the step.
    Jacobi,
}

/// What to record.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Recording {
    /// Every Real, Integer and Boolean output of every instance, in member and declaration
    /// order.
    #[default]
    AllOutputs,
    /// These variables (of any causality), in this order.
    Selected(Vec<VariablePath>),
}

/// A Boolean variable that ends the run when it is true after a step.
#[derive(Clone, Debug, PartialEq)]
pub struct StopCondition(pub VariablePath);

/// Default communication step, s, when neither the user nor an FMU's DefaultExperiment
/// gives one (the controller FMUs of this project sample at 0.01 s or slower).
pub const DEFAULT_STEP_S: f64 = 0.01;
/// Default stop time, s, when neither the user nor an FMU's DefaultExperiment gives one.
pub const DEFAULT_STOP_S: f64 = 10.0;

/// The most steps a run may take by default: 10^9 (a 24 h run at 10 ms takes 8.64e6; 10^9
/// steps of our two FMUs take about an hour). More needs [`CoSimulation::limits`].
pub const DEFAULT_MAX_STEPS: u64 = 1_000_000_000;
/// The most bytes of rows a run that keeps them ([`Session::run`]) may hold by default:
/// 1 GiB (a 24 h run of our two FMUs at 10 ms would hold 2.6 GB).
pub const DEFAULT_MAX_KEPT_BYTES: u64 = 1 << 30;

/// The bounds a run is checked against before its first step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunLimits {
    pub max_steps: u64,
    /// Rows times columns times 8 bytes, for the runs that keep their rows.
    pub max_kept_bytes: u64,
}

impl Default for RunLimits {
    fn default() -> Self {
        RunLimits { max_steps: DEFAULT_MAX_STEPS, max_kept_bytes: DEFAULT_MAX_KEPT_BYTES }
    }
}

/// A co-simulation set-up. [`CoSimulation::run`] runs it once with fresh instances;
/// [`CoSimulation::session`] makes the instances once for any number of runs.
#[derive(Clone, Debug)]
pub struct CoSimulation {
    members: Vec<(String, Fmu)>,
    connections: Vec<Connection>,
    connect_by_name: bool,
    assignments: Vec<(VariablePath, String)>,
    step_order: Option<Vec<String>>,
    order: Order,
    start_time: f64,
    stop_time: Option<f64>,
    step_size: Option<f64>,
    /// Members stepped every n-th communication step ([`CoSimulation::member_step`]).
    member_steps: Vec<(String, f64)>,
    until: Option<StopCondition>,
    recording: Recording,
    log_options: LogOptions,
    realtime: Option<RealTime>,
    cancel: Option<Arc<AtomicBool>>,
    limits: RunLimits,
}

impl Default for CoSimulation {
    fn default() -> Self {
        Self::new()
    }
}

impl CoSimulation {
    pub fn new() -> Self {
        CoSimulation {
            members: Vec::new(),
            connections: Vec::new(),
            connect_by_name: false,
            assignments: Vec::new(),
            step_order: None,
            order: Order::GaussSeidel,
            start_time: 0.0,
            stop_time: None,
            step_size: None,
            member_steps: Vec::new(),
            until: None,
            recording: Recording::AllOutputs,
            log_options: LogOptions::default(),
            realtime: None,
            cancel: None,
            limits: RunLimits::default(),
        }
    }

    /// Adds an instance of `fmu` named `name`. The step order is the order of adding unless
    /// [`CoSimulation::step_order`] says otherwise.
    pub fn add(&mut self, name: &str, fmu: Fmu) -> Result<&mut Self, CoSimError> {
        if name.is_empty() || name.contains('.') {
            return Err(CoSimError::BadVariablePath(name.to_string()));
        }
        if self.members.iter().any(|(n, _)| n == name) {
            return Err(CoSimError::DuplicateInstance(name.to_string()));
        }
        self.members.push((name.to_string(), fmu));
        Ok(self)
    }

    /// The FMU of a member.
    pub fn fmu(&self, name: &str) -> Option<&Fmu> {
        self.members.iter().find(|(n, _)| n == name).map(|(_, f)| f)
    }

    /// Connects every output of each instance to the same-named input of every other
    /// instance, except the inputs an explicit connection feeds (those keep it).
    pub fn connect_by_name(&mut self) -> &mut Self {
        self.connect_by_name = true;
        self
    }

    /// An explicit connection, e.g. `Connection::parse("plant.x -> controller.x")`.
    pub fn connect(&mut self, connection: Connection) -> &mut Self {
        self.connections.push(connection);
        self
    }

    /// Sets a parameter or start value before initialization; `value` is read as the
    /// variable's type (Real, Integer, Boolean `true`/`false`/`1`/`0`, String as is).
    pub fn set(&mut self, path: VariablePath, value: &str) -> &mut Self {
        self.assignments.retain(|(p, _)| *p != path);
        self.assignments.push((path, value.to_string()));
        self
    }

    /// [`CoSimulation::set`] from `instance.variable=value`.
    pub fn set_assignment(&mut self, text: &str) -> Result<&mut Self, CoSimError> {
        let (path, value) = parse_assignment(text)?;
        Ok(self.set(path, &value))
    }

    /// The step order, every member named once.
    pub fn step_order(&mut self, names: &[&str]) -> &mut Self {
        self.step_order = Some(names.iter().map(|s| s.to_string()).collect());
        self
    }

    pub fn order(&mut self, order: Order) -> &mut Self {
        self.order = order;
        self
    }

    pub fn start_time(&mut self, start_s: f64) -> &mut Self {
        self.start_time = start_s;
        self
    }

    /// Stop time, s; default: the first member's DefaultExperiment stopTime, else
    /// [`DEFAULT_STOP_S`].
    pub fn stop_time(&mut self, stop_s: f64) -> &mut Self {
        self.stop_time = Some(stop_s);
        self
    }

    /// Communication step, s; default: the smallest DefaultExperiment stepSize of the
    /// members, else [`DEFAULT_STEP_S`].
    pub fn step_size(&mut self, step_s: f64) -> &mut Self {
        self.step_size = Some(step_s);
        self
    }

    /// Steps member `name` by `step_s`, a whole multiple n of the communication step h,
    /// instead of by h (a multi-rate loop, as libcosim's per-simulator step sizes): the
    /// member gets its inputs and does fmi2DoStep(t_k, n h) at every n-th communication point
    /// only (k = 0, n, 2n, ...; the last of its steps ends at the stop time), and the others
    /// see its outputs of its last step in between. For a member that reads its inputs and
    /// changes its outputs only at multiples of `step_s` (a sampled controller at its sample
    /// period, as SmrcController at `sample_period`) every value of the run is the same to the
    /// bit as when it steps every h, in both orders; for any other member it is not: its
    /// inputs are seen every n h only (docs/master.md, "Member steps"). Checked when the
    /// session is made ([`CoSimError::BadMemberStep`]).
    pub fn member_step(&mut self, name: &str, step_s: f64) -> &mut Self {
        self.member_steps.retain(|(n, _)| n != name);
        self.member_steps.push((name.to_string(), step_s));
        self
    }

    pub fn until(&mut self, condition: StopCondition) -> &mut Self {
        self.until = Some(condition);
        self
    }

    pub fn record(&mut self, recording: Recording) -> &mut Self {
        self.recording = recording;
        self
    }

    pub fn log_options(&mut self, options: LogOptions) -> &mut Self {
        self.log_options = options;
        self
    }

    /// Paces the step loop to the wall clock (see [`crate::pacing`]); `None` (the default)
    /// runs as fast as possible.
    pub fn realtime(&mut self, realtime: Option<RealTime>) -> &mut Self {
        self.realtime = realtime;
        self
    }

    /// A flag that, once true, ends the run cleanly before the next step (or during a
    /// real-time wait) with [`StopReason::Interrupted`]: instances are terminated and the
    /// result holds the rows up to the last completed step. A signal handler sets it.
    pub fn cancel_flag(&mut self, flag: Arc<AtomicBool>) -> &mut Self {
        self.cancel = Some(flag);
        self
    }

    /// The bounds every run is checked against (default [`RunLimits::default`]).
    pub fn limits(&mut self, limits: RunLimits) -> &mut Self {
        self.limits = limits;
        self
    }

    /// Where [`CoSimulation::effective_step`] comes from, for messages.
    pub fn step_origin(&self) -> String {
        if self.step_size.is_some() {
            return "given".to_string();
        }
        let step = self.effective_step();
        self.members
            .iter()
            .find(|(_, f)| f.description().default_experiment().step_size == Some(step))
            .map(|(name, _)| format!("the DefaultExperiment stepSize of {name}"))
            .unwrap_or_else(|| "the default".to_string())
    }

    /// The communication step this set-up will use, s.
    pub fn effective_step(&self) -> f64 {
        self.step_size.unwrap_or_else(|| {
            self.members
                .iter()
                .filter_map(|(_, f)| f.description().default_experiment().step_size)
                .fold(None, |m: Option<f64>, s| Some(m.map_or(s, |m| m.min(s))))
                .unwrap_or(DEFAULT_STEP_S)
        })
    }

    /// The stop time this set-up will use, s.
    pub fn effective_stop(&self) -> f64 {
        self.stop_time.unwrap_or_else(|| {
            self.members
                .iter()
                .find_map(|(_, f)| f.description().default_experiment().stop_time)
                .unwrap_or(DEFAULT_STOP_S)
        })
    }

    /// The connections a run will make: explicit ones, then by name for the inputs that no
    /// explicit connection feeds.
    pub fn resolved_connections(&self) -> Result<Vec<Connection>, CoSimError> {
        let mut all = self.connections.clone();
        if self.connect_by_name {
            for (from_name, from_fmu) in &self.members {
                for output in from_fmu.description().with_causality(Causality::Output) {
                    for (to_name, to_fmu) in &self.members {
                        if to_name == from_name {
                            continue;
                        }
                        let Some(input) = to_fmu.description().variable(output.name()) else {
                            continue;
                        };
                        if input.causality() != Causality::Input {
                            continue;
                        }
                        let connection = Connection {
                            from: VariablePath::new(from_name, output.name()),
                            to: VariablePath::new(to_name, input.name()),
                        };
                        // An input fed by an explicit connection keeps that one source.
                        if !all.iter().any(|c| c.to == connection.to) {
                            all.push(connection);
                        }
                    }
                }
            }
        }
        Ok(all)
    }

    /// Instantiates every member and resolves connections, recorded columns, the stop
    /// condition and the assignments once: the [`Session`] then runs any number of times,
    /// resetting its instances between runs.
    pub fn session(&self) -> Result<Session, CoSimError> {
        Session::new(self)
    }

    /// One run with fresh instances (paced by the [`WallClock`] if
    /// [`CoSimulation::realtime`] is set).
    pub fn run(&self) -> Result<SimulationResult, CoSimError> {
        self.run_with_clock(WallClock::new())
    }

    /// [`CoSimulation::run`] with real-time pacing (if set) by another clock.
    pub fn run_with_clock<C: Clock>(&self, clock: C) -> Result<SimulationResult, CoSimError> {
        self.session()?.run_with_clock(clock)
    }
}

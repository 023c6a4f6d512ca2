//! Co-simulation of several FMU instances at a fixed communication step.
//!
//! # The algorithm (see docs/master.md)
//!
//! 1. Every member is instantiated (FMI 2.0 spec 2.1.5) under its member name; parameters
//!    and start values given with [`CoSimulation::set`] are set (state *instantiated*).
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
//! 5. A row is recorded at t_start and after each macro step; the run stops at the first
//!    communication point at or past the stop time, or where the stop condition (a Boolean
//!    variable) is true after a step, or when an instance reports fmi2Terminated.
//! 6. fmi2Terminate for every instance; instances are freed when dropped.
//!
//! With [`CoSimulation::realtime`], each step is paced to the wall clock by a
//! [`Pacer`] (see [`crate::pacing`]): after step k the loop waits until
//! T_0 + (k + 1) h / speed_factor and counts the steps that end after that deadline. With
//! [`CoSimulation::cancel_flag`], the loop checks the flag before each step (and during each
//! wait) and, when it is set, ends the run as in 6 with [`StopReason::Interrupted`] and the
//! rows up to the last completed step.

mod path;
mod result;
mod values;

use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

pub use path::{Connection, VariablePath, parse_assignment};
pub use result::{SimulationResult, StopReason, TIME_COLUMN};

use crate::error::{CoSimError, FmuError};
use crate::loader::{Fmu, Instance, StepStatus};
use crate::logging::LogOptions;
use crate::model_description::{BaseType, Causality, ScalarVariable};
use crate::pacing::{Clock, Pacer, RealTime, WallClock};
use values::Values;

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

/// A co-simulation set-up; [`CoSimulation::run`] runs it (any number of times, each with
/// fresh instances).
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
    until: Option<StopCondition>,
    recording: Recording,
    log_options: LogOptions,
    realtime: Option<RealTime>,
    cancel: Option<Arc<AtomicBool>>,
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
            until: None,
            recording: Recording::AllOutputs,
            log_options: LogOptions::default(),
            realtime: None,
            cancel: None,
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
    /// instance (in addition to explicit connections).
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

    /// The communication step this set-up will use, s.
    pub fn effective_step(&self) -> f64 {
        self.step_size.unwrap_or_else(|| {
            self.members
                .iter()
                .filter_map(|(_, f)| f.description().default_experiment.step_size)
                .fold(None, |m: Option<f64>, s| Some(m.map_or(s, |m| m.min(s))))
                .unwrap_or(DEFAULT_STEP_S)
        })
    }

    /// The stop time this set-up will use, s.
    pub fn effective_stop(&self) -> f64 {
        self.stop_time.unwrap_or_else(|| {
            self.members
                .iter()
                .find_map(|(_, f)| f.description().default_experiment.stop_time)
                .unwrap_or(DEFAULT_STOP_S)
        })
    }

    /// The connections a run will make: explicit ones, then by name.
    pub fn resolved_connections(&self) -> Result<Vec<Connection>, CoSimError> {
        let mut all = self.connections.clone();
        if self.connect_by_name {
            for (from_name, from_fmu) in &self.members {
                for output in from_fmu.description().with_causality(Causality::Output) {
                    for (to_name, to_fmu) in &self.members {
                        if to_name == from_name {
                            continue;
                        }
                        let Some(input) = to_fmu.description().variable(&output.name) else {
                            continue;
                        };
                        if input.causality != Causality::Input {
                            continue;
                        }
                        let connection = Connection {
                            from: VariablePath::new(from_name, &output.name),
                            to: VariablePath::new(to_name, &input.name),
                        };
                        if !all.contains(&connection) {
                            all.push(connection);
                        }
                    }
                }
            }
        }
        Ok(all)
    }

    /// Runs the co-simulation with fresh instances (paced by the [`WallClock`] if
    /// [`CoSimulation::realtime`] is set).
    pub fn run(&self) -> Result<SimulationResult, CoSimError> {
        self.run_with_clock(WallClock::new())
    }

    /// [`CoSimulation::run`] with real-time pacing (if set) by another clock.
    pub fn run_with_clock<C: Clock>(&self, clock: C) -> Result<SimulationResult, CoSimError> {
        let pacer = match self.realtime {
            Some(realtime) => Some(Pacer::new(
                clock,
                self.effective_step(),
                realtime.speed_factor,
            )?),
            None => None,
        };
        let mut run = Run::prepare(self)?;
        run.initialize(self)?;
        run.simulate(self, pacer)
    }
}

/// A variable resolved to an instance index and its declaration.
struct Resolved<'a> {
    member: usize,
    variable: &'a ScalarVariable,
}

/// One input fed by one output: the slot in the target's input buffer and the slot in the
/// source's observed buffer.
#[derive(Clone, Copy)]
struct Link {
    base_type: BaseType,
    to_index: usize,
    from_member: usize,
    from_index: usize,
}

/// A recorded column: (member, type, index in the member's observed buffer).
#[derive(Clone, Copy)]
struct Column {
    member: usize,
    base_type: BaseType,
    index: usize,
}

/// The state of one run: instances, resolved buffers and links.
struct Run {
    instances: Vec<Instance>,
    /// Indices of members in step order.
    order: Vec<usize>,
    /// What is read from each instance after each step.
    observed: Vec<Values>,
    /// The connected inputs of each instance, and where each gets its value.
    inputs: Vec<Values>,
    links: Vec<Vec<Link>>,
    columns: Vec<Column>,
    column_names: Vec<String>,
    until: Option<(usize, usize, String)>,
}

impl Run {
    fn resolve<'a>(sim: &'a CoSimulation, path: &VariablePath) -> Result<Resolved<'a>, CoSimError> {
        let member = sim
            .members
            .iter()
            .position(|(n, _)| *n == path.instance)
            .ok_or_else(|| CoSimError::UnknownInstance(path.instance.clone()))?;
        let variable = sim.members[member]
            .1
            .description()
            .variable(&path.variable)
            .ok_or_else(|| FmuError::UnknownVariable {
                instance: path.instance.clone(),
                name: path.variable.clone(),
            })?;
        Ok(Resolved { member, variable })
    }

    fn prepare(sim: &CoSimulation) -> Result<Run, CoSimError> {
        let count = sim.members.len();
        let order = match &sim.step_order {
            None => (0..count).collect::<Vec<_>>(),
            Some(names) => {
                let order = names
                    .iter()
                    .map(|n| {
                        sim.members
                            .iter()
                            .position(|(m, _)| m == n)
                            .ok_or_else(|| CoSimError::UnknownInstance(n.clone()))
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                let mut sorted = order.clone();
                sorted.sort_unstable();
                sorted.dedup();
                if sorted.len() != count || order.len() != count {
                    return Err(CoSimError::BadOrder);
                }
                order
            }
        };
        let mut observed = vec![Values::default(); count];
        let mut inputs = vec![Values::default(); count];
        let mut links = vec![Vec::new(); count];
        let mut fed: HashMap<VariablePath, ()> = HashMap::new();
        for connection in sim.resolved_connections()? {
            let from = Self::resolve(sim, &connection.from)?;
            let to = Self::resolve(sim, &connection.to)?;
            let refuse = |reason: String| CoSimError::Connection {
                from: connection.from.to_string(),
                to: connection.to.to_string(),
                reason,
            };
            if from.variable.causality != Causality::Output {
                return Err(refuse(format!(
                    "the source is not an output (causality {:?})",
                    from.variable.causality
                )));
            }
            if to.variable.causality != Causality::Input {
                return Err(refuse(format!(
                    "the target is not an input (causality {:?})",
                    to.variable.causality
                )));
            }
            if from.variable.base_type != to.variable.base_type {
                return Err(refuse(format!(
                    "types differ ({} -> {})",
                    from.variable.base_type.name(),
                    to.variable.base_type.name()
                )));
            }
            if from.variable.base_type == BaseType::String {
                return Err(refuse("String connections are not supported".to_string()));
            }
            if let (Some(a), Some(b)) = (&from.variable.unit, &to.variable.unit)
                && a != b
            {
                return Err(refuse(format!("units differ ({a} -> {b})")));
            }
            if fed.insert(connection.to.clone(), ()).is_some() {
                return Err(CoSimError::DoubleSource(connection.to.to_string()));
            }
            let base_type = from.variable.base_type;
            let from_index = observed[from.member].slot(base_type, from.variable.value_reference);
            let to_index = inputs[to.member].slot(base_type, to.variable.value_reference);
            links[to.member].push(Link {
                base_type,
                to_index,
                from_member: from.member,
                from_index,
            });
        }
        let recorded: Vec<VariablePath> = match &sim.recording {
            Recording::Selected(paths) => paths.clone(),
            Recording::AllOutputs => sim
                .members
                .iter()
                .flat_map(|(name, fmu)| {
                    fmu.description()
                        .with_causality(Causality::Output)
                        .filter(|v| v.base_type != BaseType::String)
                        .map(|v| VariablePath::new(name, &v.name))
                        .collect::<Vec<_>>()
                })
                .collect(),
        };
        let mut columns = Vec::with_capacity(recorded.len());
        let mut column_names = Vec::with_capacity(recorded.len());
        for path in &recorded {
            let r = Self::resolve(sim, path)?;
            if r.variable.base_type == BaseType::String {
                return Err(FmuError::WrongType {
                    instance: path.instance.clone(),
                    name: path.variable.clone(),
                    expected: "Real, Integer or Boolean (to record)",
                    actual: "String",
                }
                .into());
            }
            let index = observed[r.member].slot(r.variable.base_type, r.variable.value_reference);
            columns.push(Column {
                member: r.member,
                base_type: r.variable.base_type,
                index,
            });
            column_names.push(path.to_string());
        }
        let until = match &sim.until {
            None => None,
            Some(StopCondition(path)) => {
                let r = Self::resolve(sim, path)?;
                if r.variable.base_type != BaseType::Boolean {
                    return Err(CoSimError::BadStopCondition(path.to_string()));
                }
                let index = observed[r.member].slot(BaseType::Boolean, r.variable.value_reference);
                Some((r.member, index, path.to_string()))
            }
        };
        let mut instances = Vec::with_capacity(count);
        for (name, fmu) in &sim.members {
            instances.push(fmu.instantiate(name, sim.log_options)?);
        }
        Ok(Run {
            instances,
            order,
            observed,
            inputs,
            links,
            columns,
            column_names,
            until,
        })
    }

    /// Steps 1 to 3 of the module doc.
    fn initialize(&mut self, sim: &CoSimulation) -> Result<(), CoSimError> {
        for (path, value) in &sim.assignments {
            let r = Self::resolve(sim, path)?;
            set_from_text(&mut self.instances[r.member], r.variable, value)?;
        }
        let stop = sim.effective_stop();
        if stop.partial_cmp(&sim.start_time) != Some(std::cmp::Ordering::Greater) {
            return Err(CoSimError::BadStopTime {
                start: sim.start_time,
                stop,
            });
        }
        for instance in &mut self.instances {
            instance.setup_experiment(None, sim.start_time, Some(stop))?;
            instance.enter_initialization_mode()?;
        }
        let mut exited = vec![false; self.instances.len()];
        for position in (0..self.order.len()).rev() {
            let member = self.order[position];
            self.set_inputs(member, Some(&exited))?;
            self.instances[member].exit_initialization_mode()?;
            self.observed[member].get(&mut self.instances[member])?;
            exited[member] = true;
        }
        Ok(())
    }

    /// Sets the connected inputs of `member` from the observed outputs; with `only_from`,
    /// only the links whose source is marked (initialization).
    fn set_inputs(&mut self, member: usize, only_from: Option<&[bool]>) -> Result<(), FmuError> {
        if self.links[member].is_empty() {
            return Ok(());
        }
        for link in &self.links[member] {
            if only_from.is_some_and(|marked| !marked[link.from_member]) {
                continue;
            }
            let (inputs, observed) = (&mut self.inputs[member], &self.observed[link.from_member]);
            inputs.copy_from(link.base_type, link.to_index, observed, link.from_index);
        }
        match only_from {
            // In initialization, set only what is known (the rest keeps its start value).
            Some(marked) => {
                for link in &self.links[member] {
                    if !marked[link.from_member] {
                        continue;
                    }
                    let inputs = &self.inputs[member];
                    let instance = &mut self.instances[member];
                    match link.base_type {
                        BaseType::Real => instance.set_real(
                            &inputs.real_vrs[link.to_index..=link.to_index],
                            &inputs.real[link.to_index..=link.to_index],
                        )?,
                        BaseType::Integer => instance.set_integer(
                            &inputs.integer_vrs[link.to_index..=link.to_index],
                            &inputs.integer[link.to_index..=link.to_index],
                        )?,
                        BaseType::Boolean => instance.set_boolean(
                            &inputs.boolean_vrs[link.to_index..=link.to_index],
                            &inputs.boolean[link.to_index..=link.to_index],
                        )?,
                        BaseType::String => {}
                    }
                }
                Ok(())
            }
            None => self.inputs[member].set(&mut self.instances[member]),
        }
    }

    fn record(&self, result: &mut SimulationResult, time: f64) {
        result.push_row(
            time,
            self.columns
                .iter()
                .map(|c| self.observed[c.member].as_f64(c.base_type, c.index)),
        );
    }

    /// Steps 4 to 6 of the module doc.
    fn simulate<C: Clock>(
        &mut self,
        sim: &CoSimulation,
        mut pacer: Option<Pacer<C>>,
    ) -> Result<SimulationResult, CoSimError> {
        let step = sim.effective_step();
        if !(step.is_finite() && step > 0.0) {
            return Err(CoSimError::BadStep(step));
        }
        let stop = sim.effective_stop();
        let span = stop - sim.start_time;
        // Steps until t_k >= stop; the tolerance keeps stop = n h from taking one step more.
        let relative_tolerance = 1e-9;
        let steps = ((span / step) * (1.0 - relative_tolerance)).ceil().max(1.0) as u64;
        let mut result = SimulationResult::new(
            self.column_names.clone(),
            usize::try_from(steps).unwrap_or(0).saturating_add(1),
        );
        self.record(&mut result, sim.start_time);
        let cancel = sim.cancel.as_deref();
        let cancelled = || cancel.is_some_and(|c| c.load(Ordering::Acquire));
        if let Some(pacer) = &mut pacer {
            pacer.restart();
        }
        for k in 0..steps {
            if cancelled() {
                result.stop_reason = StopReason::Interrupted;
                break;
            }
            let time = sim.start_time + k as f64 * step;
            let mut terminated_by = None;
            match sim.order {
                Order::GaussSeidel => {
                    for position in 0..self.order.len() {
                        let member = self.order[position];
                        self.set_inputs(member, None)?;
                        if self.step_member(member, time, step)? {
                            terminated_by.get_or_insert(member);
                        }
                        self.observed[member].get(&mut self.instances[member])?;
                    }
                }
                Order::Jacobi => {
                    for position in 0..self.order.len() {
                        self.set_inputs(self.order[position], None)?;
                    }
                    for position in 0..self.order.len() {
                        let member = self.order[position];
                        if self.step_member(member, time, step)? {
                            terminated_by.get_or_insert(member);
                        }
                    }
                    for position in 0..self.order.len() {
                        let member = self.order[position];
                        self.observed[member].get(&mut self.instances[member])?;
                    }
                }
            }
            let next = sim.start_time + (k + 1) as f64 * step;
            self.record(&mut result, next);
            if let Some(pacer) = &mut pacer {
                // A cancelled wait ends early; the check before the next step (if any) stops
                // the run, after the stop condition and fmi2Terminated had their say.
                let (overrun, _wait) = pacer.step_done(k, cancel);
                if let Some(overrun) = overrun
                    && sim.realtime.is_some_and(|r| r.log_overruns)
                {
                    eprintln!(
                        "realtime: overrun: step {k} (to t = {next:.6} s) ended {:.3} ms after its deadline",
                        overrun.lateness.as_secs_f64() * 1e3
                    );
                }
            }
            if let Some(member) = terminated_by {
                result.stop_reason =
                    StopReason::Terminated(self.instances[member].name().to_string());
                break;
            }
            if let Some((member, index, name)) = &self.until
                && self.observed[*member].boolean[*index]
            {
                result.stop_reason = StopReason::Condition(name.clone());
                break;
            }
        }
        result.realtime = pacer.map(|p| p.report());
        for instance in &mut self.instances {
            instance.terminate()?;
        }
        Ok(result)
    }

    /// One fmi2DoStep; true if the instance asked to terminate. A discarded step is an error.
    fn step_member(&mut self, member: usize, time: f64, step: f64) -> Result<bool, FmuError> {
        let instance = &mut self.instances[member];
        match instance.do_step(time, step, true)? {
            StepStatus::Completed => Ok(false),
            StepStatus::Terminated => Ok(true),
            StepStatus::Discarded => Err(FmuError::Status {
                instance: instance.name().to_string(),
                function: "fmi2DoStep",
                status: crate::error::FailureStatus::Discard,
                log: crate::error::LogExcerpt(instance.take_log()),
            }),
        }
    }
}

/// Sets one variable from its text form, read as the variable's type.
pub fn set_from_text(
    instance: &mut Instance,
    variable: &ScalarVariable,
    text: &str,
) -> Result<(), FmuError> {
    let bad = |expected: &'static str| FmuError::BadValue {
        instance: instance.name().to_string(),
        name: variable.name.clone(),
        value: text.to_string(),
        expected,
    };
    let vr = [variable.value_reference];
    match variable.base_type {
        BaseType::Real => {
            let value: f64 = text.trim().parse().map_err(|_| bad("Real"))?;
            instance.set_real(&vr, &[value])
        }
        BaseType::Integer => {
            let value: i32 = text.trim().parse().map_err(|_| bad("Integer"))?;
            instance.set_integer(&vr, &[value])
        }
        BaseType::Boolean => {
            let value = match text.trim() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad("Boolean (true, false, 1, 0)")),
            };
            instance.set_boolean(&vr, &[value])
        }
        BaseType::String => instance.set_string(&vr, &[text]),
    }
}

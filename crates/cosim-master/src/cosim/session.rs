//! A [`Session`]: the instances of a [`CoSimulation`], made once and run any number of times.
//! Connections, recorded columns and the stop condition are resolved to value references
//! when the session is made; each run after the first starts with fmi2Reset (FMI 2.0 spec
//! 2.1.6: back to the state right after fmi2Instantiate) and sets the assignments again, so
//! that run n of a session computes what a fresh set of instances would.

use std::collections::HashSet;
use std::sync::atomic::Ordering;

use fmi_schema::{BaseType, Causality};

use super::observer::{Observer, Row, RunSummary, StepInfo};
use super::result::{SimulationResult, StopReason};
use super::values::{Copies, Sent, Values};
use super::{CoSimulation, Order, Recording, StopCondition, VariablePath};
use crate::description::Variable;
use crate::error::{CoSimError, FailureStatus, FmuError, LogExcerpt};
use crate::loader::{Fmu, Instance, StepStatus};
use crate::pacing::{Clock, Pacer, WallClock};
use crate::value::Value;

/// The relative tolerance on the number of steps: stop = n h takes n steps, not n + 1, when
/// (stop - start) / h comes out a rounding error above n.
const STEP_COUNT_TOLERANCE: f64 = 1e-9;

/// Rows a kept result reserves room for at first (it grows beyond as needed): 2^16 rows,
/// 655 s at 10 ms, a few MB for our two FMUs' columns.
const PREALLOCATED_ROWS: usize = 1 << 16;

/// The steps of a run ([`Session::plan`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepPlan {
    /// n, the number of steps.
    pub steps: u64,
    /// h, s: every step but the last.
    pub step_s: f64,
    /// The last step, s: h, or shorter so that the run ends at the stop time exactly.
    pub last_s: f64,
}

impl StepPlan {
    /// The last step is a whole h (within [`STEP_COUNT_TOLERANCE`]).
    fn last_is_full(&self) -> bool {
        ((self.last_s - self.step_s) / self.step_s).abs() <= STEP_COUNT_TOLERANCE
    }

    /// A member stepped every `n` steps makes only steps of n h: the run is a whole number
    /// of them.
    fn whole_in_steps_of(&self, n: u64) -> bool {
        self.steps.is_multiple_of(n) && self.last_is_full()
    }
}

/// n if `step_s` is a whole multiple n >= 1 of `base_s` (within [`STEP_COUNT_TOLERANCE`],
/// n at most `u32::MAX`): a member step of n communication steps.
fn whole_multiple(step_s: f64, base_s: f64) -> Option<u64> {
    let n = (step_s / base_s).round();
    let whole = step_s.is_finite()
        && n >= 1.0
        && n <= f64::from(u32::MAX)
        && ((step_s - n * base_s) / step_s).abs() <= STEP_COUNT_TOLERANCE;
    whole.then_some(n as u64)
}

/// `fmu` takes steps of any size (`canHandleVariableCommunicationStepSize`).
fn variable_step(fmu: &Fmu) -> bool {
    fmu.description().co_simulation().can_handle_variable_communication_step_size
}

/// A variable of a session's instance, resolved once: set it with [`Session::set`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct VariableRef {
    member: usize,
    base_type: BaseType,
    value_reference: u32,
}

impl VariableRef {
    pub fn base_type(&self) -> BaseType {
        self.base_type
    }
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

/// The Boolean that ends a run: member, index in its observed Booleans, its path.
struct Until {
    member: usize,
    index: usize,
    path: String,
}

/// The observer of a run that may also keep its rows: rows to both, timings to the
/// observer.
struct Keeping<'a> {
    result: &'a mut Option<SimulationResult>,
    observer: &'a mut dyn Observer,
}

impl Observer for Keeping<'_> {
    fn row(&mut self, row: &Row<'_>) {
        if let Some(result) = self.result {
            result.push_row(row.time_s, row.values);
        }
        self.observer.row(row);
    }

    fn timing(&mut self, timing: &crate::pacing::StepTiming) {
        self.observer.timing(timing);
    }
}

/// The instances of a co-simulation and everything resolved about them.
pub struct Session {
    sim: CoSimulation,
    instances: Vec<Instance>,
    /// Indices of members in step order.
    order: Vec<usize>,
    /// What is read from each instance after its steps.
    observed: Vec<Values>,
    /// Each member steps at every `every[m]`-th communication point in the current run: its
    /// [`CoSimulation::member_step`], else its sample period if it declares one
    /// ([`Session::sampled`]), else 1.
    every: Vec<u64>,
    /// The member steps given with [`CoSimulation::member_step`], as counts of steps.
    given_every: Vec<Option<u64>>,
    /// The value reference of the sample period parameter of each member that declares
    /// itself sampled (`fmi2::Sampling`) and has no member step given.
    sampled: Vec<Option<u32>>,
    /// Each member's outputs are read after each of its steps: recorded, or the stop
    /// condition's (and, see [`Session::read_outputs`], a member with its own step).
    read_always: Vec<bool>,
    /// The members each member feeds, and whether they get their inputs in the same macro
    /// step after it (Gauss-Seidel, later in the step order) rather than in the next one.
    consumers: Vec<Vec<(usize, bool)>>,
    /// The connected inputs of each instance, and where each gets its value.
    inputs: Vec<Values>,
    links: Vec<Vec<Link>>,
    /// The same links as runs of slice copies, for the steps.
    copies: Vec<Copies>,
    /// The inputs each instance holds from the current run's steps ([`Sent`]).
    sent: Vec<Sent>,
    /// The members whose outputs feed each member, each once.
    sources: Vec<Vec<usize>>,
    /// How many times each member's outputs were read in this run's steps.
    reads: Vec<u64>,
    /// The sum of `reads` over each member's sources when its inputs were last set in this
    /// run (`None` before): equal to the sum now, no source has new values since.
    fed_at: Vec<Option<u64>>,
    columns: Vec<Column>,
    column_names: Vec<String>,
    until: Option<Until>,
    /// Set in every run before initialization, in this order.
    assignments: Vec<(VariableRef, Value)>,
    stop_s: f64,
    step_s: f64,
    /// No run yet: the instances are as fmi2Instantiate left them.
    fresh: bool,
    /// The values of the row being made.
    row: Vec<f64>,
}

impl std::fmt::Debug for Session {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Session")
            .field("instances", &self.instances)
            .field("columns", &self.column_names)
            .finish_non_exhaustive()
    }
}

fn resolve<'a>(
    sim: &'a CoSimulation,
    path: &VariablePath,
) -> Result<(usize, Variable<'a>), CoSimError> {
    let member = sim
        .members
        .iter()
        .position(|(n, _)| *n == path.instance)
        .ok_or_else(|| CoSimError::UnknownInstance(path.instance.clone()))?;
    let variable =
        sim.members[member].1.description().variable(&path.variable).ok_or_else(|| {
            FmuError::UnknownVariable {
                instance: path.instance.clone(),
                name: path.variable.clone(),
            }
        })?;
    Ok((member, variable))
}

fn step_order(sim: &CoSimulation) -> Result<Vec<usize>, CoSimError> {
    let count = sim.members.len();
    let Some(names) = &sim.step_order else {
        return Ok((0..count).collect());
    };
    let order = names
        .iter()
        .map(|n| {
            sim.members
                .iter()
                .position(|(m, _)| m == n)
                .ok_or_else(|| CoSimError::UnknownInstance(n.clone()))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let distinct: HashSet<usize> = order.iter().copied().collect();
    if distinct.len() != count || order.len() != count {
        return Err(CoSimError::BadOrder);
    }
    Ok(order)
}

/// The number of communication steps of each member's given step, n for a member step of
/// n h ([`CoSimulation::member_step`]); `None` where none is given.
fn member_every(sim: &CoSimulation, step_s: f64) -> Result<Vec<Option<u64>>, CoSimError> {
    let mut every = vec![None; sim.members.len()];
    for (name, member_s) in &sim.member_steps {
        let member = sim
            .members
            .iter()
            .position(|(n, _)| n == name)
            .ok_or_else(|| CoSimError::UnknownInstance(name.clone()))?;
        let n = whole_multiple(*member_s, step_s).ok_or_else(|| CoSimError::BadMemberStep {
            instance: name.clone(),
            step_s: *member_s,
            base_s: step_s,
        })?;
        every[member] = Some(n);
    }
    Ok(every)
}

impl Session {
    /// Resolves the set-up of `sim` and instantiates every member (see
    /// [`CoSimulation::session`]).
    pub(super) fn new(sim: &CoSimulation) -> Result<Session, CoSimError> {
        let step_s = sim.effective_step();
        if !(step_s.is_finite() && step_s > 0.0) {
            return Err(CoSimError::BadStep(step_s));
        }
        let count = sim.members.len();
        let order = step_order(sim)?;
        let mut observed = vec![Values::default(); count];
        let mut inputs = vec![Values::default(); count];
        let mut links = vec![Vec::new(); count];
        let mut fed = HashSet::new();
        for connection in sim.resolved_connections()? {
            let (from_member, from) = resolve(sim, &connection.from)?;
            let (to_member, to) = resolve(sim, &connection.to)?;
            let refuse = |reason: String| CoSimError::Connection {
                from: connection.from.to_string(),
                to: connection.to.to_string(),
                reason,
            };
            if from.causality() != Causality::Output {
                return Err(refuse(format!(
                    "the source is not an output (causality {:?})",
                    from.causality()
                )));
            }
            if to.causality() != Causality::Input {
                return Err(refuse(format!(
                    "the target is not an input (causality {:?})",
                    to.causality()
                )));
            }
            if from.base_type != to.base_type {
                return Err(refuse(format!(
                    "types differ ({} -> {})",
                    from.base_type, to.base_type
                )));
            }
            if from.base_type == BaseType::String {
                return Err(refuse("String connections are not supported".to_string()));
            }
            if let (Some(a), Some(b)) = (from.unit, to.unit)
                && a != b
            {
                return Err(refuse(format!("units differ ({a} -> {b})")));
            }
            if !fed.insert(connection.to.clone()) {
                return Err(CoSimError::DoubleSource(connection.to.to_string()));
            }
            let base_type = from.base_type;
            let from_index = observed[from_member].slot(base_type, from.value_reference());
            let to_index = inputs[to_member].slot(base_type, to.value_reference());
            links[to_member].push(Link { base_type, to_index, from_member, from_index });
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
                        .map(|v| VariablePath::new(name, v.name()))
                        .collect::<Vec<_>>()
                })
                .collect(),
        };
        let mut columns = Vec::with_capacity(recorded.len());
        let mut column_names = Vec::with_capacity(recorded.len());
        for path in &recorded {
            let (member, variable) = resolve(sim, path)?;
            if variable.base_type == BaseType::String {
                return Err(FmuError::WrongType {
                    instance: path.instance.clone(),
                    name: path.variable.clone(),
                    expected: "Real, Integer or Boolean (to record)",
                    actual: BaseType::String.name(),
                }
                .into());
            }
            let index = observed[member].slot(variable.base_type, variable.value_reference());
            columns.push(Column { member, base_type: variable.base_type, index });
            column_names.push(path.to_string());
        }
        let until = match &sim.until {
            None => None,
            Some(StopCondition(path)) => {
                let (member, variable) = resolve(sim, path)?;
                if variable.base_type != BaseType::Boolean {
                    return Err(CoSimError::BadStopCondition(path.to_string()));
                }
                let index = observed[member].slot(BaseType::Boolean, variable.value_reference());
                Some(Until { member, index, path: path.to_string() })
            }
        };
        let mut assignments = Vec::with_capacity(sim.assignments.len());
        for (path, text) in &sim.assignments {
            let (member, variable) = resolve(sim, path)?;
            let value = Value::parse(variable.base_type, text).map_err(|e| FmuError::BadValue {
                instance: path.instance.clone(),
                name: path.variable.clone(),
                value: e.text,
                expected: e.expected,
            })?;
            let variable = VariableRef {
                member,
                base_type: variable.base_type,
                value_reference: variable.value_reference(),
            };
            assignments.push((variable, value));
        }
        let given_every = member_every(sim, step_s)?;
        let every: Vec<u64> = given_every.iter().map(|n| n.unwrap_or(1)).collect();
        let sampled = sim
            .members
            .iter()
            .zip(&given_every)
            .map(|((_, fmu), given)| {
                let name = fmu.description().xml().sampling_period_variable()?;
                let variable = fmu.description().variable(name)?;
                let real_parameter = variable.base_type == BaseType::Real
                    && variable.causality() == Causality::Parameter;
                (given.is_none() && real_parameter).then(|| variable.value_reference())
            })
            .collect();
        let mut read_always = vec![false; count];
        for column in &columns {
            read_always[column.member] = true;
        }
        if let Some(until) = &until {
            read_always[until.member] = true;
        }
        let mut position = vec![0; count];
        for (p, &member) in order.iter().enumerate() {
            position[member] = p;
        }
        let mut consumers = vec![Vec::new(); count];
        let mut sources = vec![Vec::new(); count];
        for (to_member, links) in links.iter().enumerate() {
            let from: &mut Vec<usize> = &mut sources[to_member];
            from.extend(links.iter().map(|l| l.from_member));
            from.sort_unstable();
            from.dedup();
            for &from_member in from.iter() {
                let same_step =
                    sim.order == Order::GaussSeidel && position[to_member] > position[from_member];
                consumers[from_member].push((to_member, same_step));
            }
        }
        let copies = links
            .iter()
            .map(|links: &Vec<Link>| {
                Copies::new(
                    links.iter().map(|l| (l.base_type, l.to_index, l.from_member, l.from_index)),
                )
            })
            .collect();
        let mut instances = Vec::with_capacity(count);
        for (name, fmu) in &sim.members {
            instances.push(fmu.instantiate(name, sim.log_options)?);
        }
        Ok(Session {
            sim: sim.clone(),
            instances,
            order,
            observed,
            every,
            given_every,
            sampled,
            read_always,
            consumers,
            inputs,
            links,
            copies,
            sent: vec![Sent::default(); count],
            sources,
            reads: vec![0; count],
            fed_at: vec![None; count],
            row: vec![0.0; columns.len()],
            columns,
            column_names,
            until,
            assignments,
            stop_s: sim.effective_stop(),
            step_s,
            fresh: true,
        })
    }

    /// The variable at `path` (`instance.variable`), for [`Session::set`].
    pub fn variable(&self, path: &VariablePath) -> Result<VariableRef, CoSimError> {
        let (member, variable) = resolve(&self.sim, path)?;
        Ok(VariableRef {
            member,
            base_type: variable.base_type,
            value_reference: variable.value_reference(),
        })
    }

    /// Sets `variable` to `value` before the initialization of every following run,
    /// replacing an earlier value of the same variable (from [`CoSimulation::set`] or this
    /// method). The value must be of the variable's type.
    pub fn set(
        &mut self,
        variable: VariableRef,
        value: impl Into<Value>,
    ) -> Result<(), CoSimError> {
        let value = value.into();
        if value.base_type() != variable.base_type {
            let name = self
                .sim
                .members
                .get(variable.member)
                .and_then(|(_, fmu)| {
                    fmu.description()
                        .variables()
                        .find(|v| {
                            v.base_type == variable.base_type
                                && v.value_reference() == variable.value_reference
                        })
                        .map(|v| v.name().to_string())
                })
                .unwrap_or_default();
            return Err(FmuError::WrongType {
                instance: self.instances[variable.member].name().to_string(),
                name,
                expected: value.base_type().name(),
                actual: variable.base_type.name(),
            }
            .into());
        }
        self.assignments.retain(|(v, _)| *v != variable);
        self.assignments.push((variable, value));
        Ok(())
    }

    /// The stop time of the following runs, s (at first the set-up's).
    pub fn set_stop_time(&mut self, stop_s: f64) {
        self.stop_s = stop_s;
    }

    pub fn stop_time(&self) -> f64 {
        self.stop_s
    }

    /// The communication step, s.
    pub fn step_size(&self) -> f64 {
        self.step_s
    }

    /// The recorded columns, `instance.variable`, in the order of [`Row::values`].
    pub fn columns(&self) -> &[String] {
        &self.column_names
    }

    /// The index in [`Row::values`] of the recorded column `instance.variable`.
    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.column_names.iter().position(|c| c == name)
    }

    /// One run, paced by the wall clock if the set-up is real time; every row is kept.
    pub fn run(&mut self) -> Result<SimulationResult, CoSimError> {
        self.run_with_clock(WallClock::new())
    }

    /// [`Session::run`] with real-time pacing (if set) by another clock.
    pub fn run_with_clock<C: Clock>(&mut self, clock: C) -> Result<SimulationResult, CoSimError> {
        self.drive(clock, &mut |_: &Row<'_>| {}, true).map(|(_, result)| result.expect("kept"))
    }

    /// One run whose rows go to `observer` and are also kept.
    pub fn run_recorded(
        &mut self,
        observer: &mut dyn Observer,
    ) -> Result<SimulationResult, CoSimError> {
        self.drive(WallClock::new(), observer, true).map(|(_, result)| result.expect("kept"))
    }

    /// One run whose rows go to `observer` only.
    pub fn run_observed(&mut self, observer: &mut dyn Observer) -> Result<RunSummary, CoSimError> {
        self.drive(WallClock::new(), observer, false).map(|(summary, _)| summary)
    }

    /// [`Session::run_observed`] with real-time pacing (if set) by another clock.
    pub fn run_observed_with_clock<C: Clock>(
        &mut self,
        clock: C,
        observer: &mut dyn Observer,
    ) -> Result<RunSummary, CoSimError> {
        self.drive(clock, observer, false).map(|(summary, _)| summary)
    }

    fn drive<C: Clock>(
        &mut self,
        clock: C,
        observer: &mut dyn Observer,
        keep: bool,
    ) -> Result<(RunSummary, Option<SimulationResult>), CoSimError> {
        let start = self.sim.start_time;
        let plan = self.plan(start, self.stop_s)?;
        let width = self.column_names.len() + 1;
        if keep {
            let rows = plan.steps.saturating_add(1);
            let bytes = (rows as u128) * (width as u128) * (std::mem::size_of::<f64>() as u128);
            if bytes > u128::from(self.sim.limits.max_kept_bytes) {
                return Err(CoSimError::TooManyKeptRows {
                    rows,
                    columns: width,
                    limit_bytes: self.sim.limits.max_kept_bytes,
                });
            }
        }
        let pacer = match self.sim.realtime {
            Some(realtime) => {
                let mut pacer = Pacer::new(clock, self.step_s, realtime.speed_factor)?;
                pacer.set_end(plan.steps, self.stop_s - start);
                Some(pacer)
            }
            None => None,
        };
        let mut result = keep.then(|| {
            let rows = usize::try_from(plan.steps.saturating_add(1)).unwrap_or(usize::MAX);
            SimulationResult::new(&self.column_names, rows.min(PREALLOCATED_ROWS))
        });
        if !self.fresh {
            for instance in &mut self.instances {
                instance.reset()?;
            }
        }
        self.fresh = false;
        self.initialize(start, self.stop_s)?;
        self.resolve_sampling(&plan)?;
        let mut keeping = Keeping { result: &mut result, observer };
        let mut summary = self.simulate(start, plan, pacer, &mut keeping)?;
        if let Some(result) = &mut result {
            result.stop_reason = summary.stop_reason.clone();
            result.realtime = summary.realtime.take();
        }
        Ok((summary, result))
    }

    /// The steps of a run from `start` to `stop`: n = ceil((stop - start) / h) (within
    /// [`STEP_COUNT_TOLERANCE`]), the last one shortened to end at `stop` exactly. Refused:
    /// a stop time not after the start, more steps than the limit, and a shortened last step
    /// for an FMU that cannot handle a variable communication step size.
    pub fn plan(&self, start: f64, stop: f64) -> Result<StepPlan, CoSimError> {
        if !(stop.is_finite() && stop.partial_cmp(&start) == Some(std::cmp::Ordering::Greater)) {
            return Err(CoSimError::BadStopTime { start, stop });
        }
        let h = self.step_s;
        let steps = ((stop - start) / h * (1.0 - STEP_COUNT_TOLERANCE)).ceil().max(1.0);
        let limit = self.sim.limits.max_steps;
        // NaN (an infinite span over an infinite step) is refused as well.
        if steps.is_nan() || steps > limit as f64 {
            return Err(CoSimError::TooManySteps {
                steps,
                limit,
                step_s: h,
                step_origin: self.sim.step_origin(),
                duration_s: stop - start,
            });
        }
        let steps = steps as u64;
        let last_start = start + (steps - 1) as f64 * h;
        let plan = StepPlan { steps, step_s: h, last_s: stop - last_start };
        if !plan.last_is_full()
            && let Some((name, _)) = self.sim.members.iter().find(|(_, fmu)| !variable_step(fmu))
        {
            return Err(CoSimError::FixedStepOnly {
                instance: name.clone(),
                step_s: h,
                start_s: start,
                stop_s: stop,
                shorter_s: last_start,
                longer_s: last_start + h,
            });
        }
        for (member, n) in self.given_every.iter().enumerate() {
            let Some(n) = *n else { continue };
            let (name, fmu) = &self.sim.members[member];
            if n > 1 && !plan.whole_in_steps_of(n) && !variable_step(fmu) {
                let member_s = n as f64 * h;
                let last_start = start + (steps.div_ceil(n) - 1) as f64 * member_s;
                return Err(CoSimError::FixedStepOnly {
                    instance: name.clone(),
                    step_s: member_s,
                    start_s: start,
                    stop_s: stop,
                    shorter_s: last_start,
                    longer_s: last_start + member_s,
                });
            }
        }
        Ok(plan)
    }

    /// The assignments, fmi2SetupExperiment, fmi2EnterInitializationMode, then
    /// fmi2ExitInitializationMode in the reverse of the step order (steps 1 to 3 of the
    /// module doc of [`crate::cosim`]).
    fn initialize(&mut self, start: f64, stop: f64) -> Result<(), CoSimError> {
        for (variable, value) in &self.assignments {
            let instance = &mut self.instances[variable.member];
            let vr = [variable.value_reference];
            match value {
                Value::Real(v) => instance.set_real(&vr, &[*v])?,
                Value::Integer(v) => instance.set_integer(&vr, &[*v])?,
                Value::Boolean(v) => instance.set_boolean(&vr, &[*v])?,
                Value::String(v) => instance.set_string(&vr, &[v.as_str()])?,
            }
        }
        for instance in &mut self.instances {
            instance.setup_experiment(None, start, Some(stop))?;
            instance.enter_initialization_mode()?;
        }
        let mut exited = vec![false; self.instances.len()];
        for position in (0..self.order.len()).rev() {
            let member = self.order[position];
            self.set_initial_inputs(member, &exited)?;
            self.instances[member].exit_initialization_mode()?;
            self.observed[member].get(&mut self.instances[member])?;
            exited[member] = true;
        }
        Ok(())
    }

    /// The steps of this run's sampled members (`fmi2::Sampling`, no member step given):
    /// their sample period T, read from the instance after initialization, if it is a whole
    /// multiple n >= 2 of the communication step h (within [`STEP_COUNT_TOLERANCE`]) and the
    /// FMU can take the plan's last step of n h or less; else every step, as any other member.
    fn resolve_sampling(&mut self, plan: &StepPlan) -> Result<(), FmuError> {
        for member in 0..self.instances.len() {
            let Some(vr) = self.sampled[member] else { continue };
            let mut period = [0.0];
            self.instances[member].get_real(&[vr], &mut period)?;
            let fmu = &self.sim.members[member].1;
            self.every[member] = whole_multiple(period[0], plan.step_s)
                .filter(|&n| n >= 2 && (plan.whole_in_steps_of(n) || variable_step(fmu)))
                .unwrap_or(1);
        }
        Ok(())
    }

    /// The communication steps of each member's step in the last run (1: every step), in the
    /// order members were added: its [`CoSimulation::member_step`], or its sample period if
    /// it declares itself sampled (docs/master.md, "Member steps").
    pub fn member_every(&self) -> &[u64] {
        &self.every
    }

    /// The members stepped less often than every communication step in the last run: name
    /// and step, s.
    pub fn slower_members(&self) -> Vec<(&str, f64)> {
        self.instances
            .iter()
            .zip(&self.every)
            .filter(|(_, n)| **n > 1)
            .map(|(instance, &n)| (instance.name(), n as f64 * self.step_s))
            .collect()
    }

    /// In initialization: sets the connected inputs of `member` whose source has left it
    /// (`exited`); the others keep their start values.
    fn set_initial_inputs(&mut self, member: usize, exited: &[bool]) -> Result<(), FmuError> {
        for link in &self.links[member] {
            if !exited[link.from_member] {
                continue;
            }
            let (inputs, observed) = (&mut self.inputs[member], &self.observed[link.from_member]);
            inputs.copy_from(link.base_type, link.to_index, observed, link.from_index);
            let (inputs, instance) = (&self.inputs[member], &mut self.instances[member]);
            let at = link.to_index..=link.to_index;
            match link.base_type {
                BaseType::Real => {
                    instance.set_real(&inputs.real_vrs[at.clone()], &inputs.real[at])?
                }
                BaseType::Integer => {
                    instance.set_integer(&inputs.integer_vrs[at.clone()], &inputs.integer[at])?
                }
                BaseType::Boolean => {
                    instance.set_boolean(&inputs.boolean_vrs[at.clone()], &inputs.boolean[at])?
                }
                BaseType::String => {}
            }
        }
        Ok(())
    }

    /// Between steps: sets every connected input of `member` from its source's latest output
    /// (the values that changed since the last fmi2Set*, [`Sent`]). Nothing to do when no
    /// source's outputs were read since and the instance holds what it was sent (a source
    /// that did not step, or whose outputs nobody needed).
    fn set_inputs(&mut self, member: usize) -> Result<(), FmuError> {
        if self.links[member].is_empty() {
            return Ok(());
        }
        let reads: u64 = self.sources[member].iter().map(|&s| self.reads[s]).sum();
        if self.fed_at[member] == Some(reads) && self.sent[member].known(&self.inputs[member]) {
            return Ok(());
        }
        self.copies[member].apply(&mut self.inputs[member], &self.observed);
        self.inputs[member].set_changed(&mut self.instances[member], &mut self.sent[member])?;
        self.fed_at[member] = Some(reads);
        Ok(())
    }

    /// The values of the recorded columns, into the row buffer.
    fn fill_row(&mut self) {
        for (value, c) in self.row.iter_mut().zip(&self.columns) {
            *value = self.observed[c.member].as_f64(c.base_type, c.index);
        }
    }

    /// Steps 4 to 6 of the module doc of [`crate::cosim`]. An FMU error in a step names the
    /// step's time and the FMU's file; the rows before it have reached the observer.
    fn simulate<C: Clock>(
        &mut self,
        start: f64,
        plan: StepPlan,
        mut pacer: Option<Pacer<C>>,
        observer: &mut dyn Observer,
    ) -> Result<RunSummary, CoSimError> {
        // Initialization set the inputs its own way (and fmi2Reset before it).
        for sent in &mut self.sent {
            sent.forget();
        }
        self.fed_at.fill(None);
        self.fill_row();
        observer.row(&Row { time_s: start, step: None, values: &self.row });
        let mut summary = RunSummary {
            stop_reason: StopReason::StopTime,
            rows: 1,
            final_time_s: start,
            realtime: None,
        };
        let cancel = self.sim.cancel.clone();
        let cancelled = || cancel.as_deref().is_some_and(|c| c.load(Ordering::Acquire));
        if let Some(pacer) = &mut pacer {
            pacer.restart();
        }
        for k in 0..plan.steps {
            if cancelled() {
                summary.stop_reason = StopReason::Interrupted;
                break;
            }
            if let Some(pacer) = &mut pacer {
                pacer.step_started(k);
            }
            let time = start + k as f64 * plan.step_s;
            let last = k + 1 == plan.steps;
            let (size, next) = if last {
                (plan.last_s, self.stop_s)
            } else {
                (plan.step_s, start + (k + 1) as f64 * plan.step_s)
            };
            let terminated_by =
                self.macro_step(k, &plan, time, size).map_err(|e| self.at_time(time, next, e))?;
            self.fill_row();
            observer.row(&Row {
                time_s: next,
                step: Some(StepInfo { index: k, start_s: time, size_s: size }),
                values: &self.row,
            });
            summary.rows += 1;
            summary.final_time_s = next;
            if let Some(pacer) = &mut pacer {
                let timing = pacer.finish_step(k);
                observer.timing(&timing);
                if timing.is_overrun() && self.sim.realtime.is_some_and(|r| r.log_overruns) {
                    eprintln!(
                        "realtime: overrun: step {k} (to t = {next:.6} s) ended {:.3} ms after its deadline",
                        timing.slack_ns.unsigned_abs() as f64 * 1e-6
                    );
                }
                // A cancelled wait ends early; the check before the next step (if any) stops
                // the run, after the stop condition and fmi2Terminated had their say.
                let _wait = pacer.wait_for_next(k, cancel.as_deref());
            }
            if let Some(member) = terminated_by {
                summary.stop_reason =
                    StopReason::Terminated(self.instances[member].name().to_string());
                break;
            }
            if let Some(until) = &self.until
                && self.observed[until.member].boolean[until.index]
            {
                summary.stop_reason = StopReason::Condition(until.path.clone());
                break;
            }
        }
        summary.realtime = pacer.map(|p| p.report());
        let end = summary.final_time_s;
        for member in 0..self.instances.len() {
            self.instances[member].terminate().map_err(|e| self.at_time(end, end, e.into()))?;
        }
        Ok(summary)
    }

    /// `error` of the step from `time` to `next`, with the failing instance's FMU file.
    fn at_time(&self, time: f64, next: f64, error: CoSimError) -> CoSimError {
        let instance = match &error {
            CoSimError::Fmu(e) => e.instance(),
            _ => None,
        };
        let fmu = instance.and_then(|name| self.sim.fmu(name)).map(|f| f.path().to_path_buf());
        CoSimError::AtTime { time_s: time, next_s: next, fmu, source: Box::new(error) }
    }

    /// Macro step `k` of `plan`, from `time`, of length `size`: every member due at it steps
    /// ([`Session::due`]); the first member (in step order) that asked to terminate, if any.
    fn macro_step(
        &mut self,
        k: u64,
        plan: &StepPlan,
        time: f64,
        size: f64,
    ) -> Result<Option<usize>, CoSimError> {
        let mut terminated_by = None;
        match self.sim.order {
            Order::GaussSeidel => {
                for position in 0..self.order.len() {
                    let member = self.order[position];
                    if !self.due(member, k) {
                        continue;
                    }
                    self.set_inputs(member)?;
                    let step = self.member_size(member, k, plan, time, size);
                    if self.step_member(member, time, step)? {
                        terminated_by.get_or_insert(member);
                    }
                    self.read_outputs(member, k)?;
                }
            }
            Order::Jacobi => {
                for position in 0..self.order.len() {
                    let member = self.order[position];
                    if self.due(member, k) {
                        self.set_inputs(member)?;
                    }
                }
                for position in 0..self.order.len() {
                    let member = self.order[position];
                    if !self.due(member, k) {
                        continue;
                    }
                    let step = self.member_size(member, k, plan, time, size);
                    if self.step_member(member, time, step)? {
                        terminated_by.get_or_insert(member);
                    }
                }
                for position in 0..self.order.len() {
                    let member = self.order[position];
                    if self.due(member, k) {
                        self.read_outputs(member, k)?;
                    }
                }
            }
        }
        Ok(terminated_by)
    }

    /// Whether `member` steps at macro step `k`: every step, or every n-th with its own step.
    fn due(&self, member: usize, k: u64) -> bool {
        let n = self.every[member];
        n == 1 || k.is_multiple_of(n)
    }

    /// The step `member` makes at macro step `k` (where it is due): the macro step's `size`,
    /// or n macro steps with its own step n h, the last of its steps ending at the stop time.
    fn member_size(&self, member: usize, k: u64, plan: &StepPlan, time: f64, size: f64) -> f64 {
        let n = self.every[member];
        if n == 1 {
            size
        } else if k + n >= plan.steps {
            self.stop_s - time
        } else {
            n as f64 * plan.step_s
        }
    }

    /// Reads `member`'s outputs after its step at macro step `k` if anything uses them before
    /// its next step: a recorded column or the stop condition ([`Session::read_always`]), or
    /// an instance it feeds that gets its inputs before then (always, for a member with its
    /// own step: its next step is n steps away). Unread outputs keep their buffer's values,
    /// which nothing reads.
    fn read_outputs(&mut self, member: usize, k: u64) -> Result<(), FmuError> {
        let wanted = self.read_always[member]
            || self.every[member] > 1
            || self.consumers[member].iter().any(|&(consumer, same_step)| {
                self.due(consumer, if same_step { k } else { k + 1 })
            });
        if wanted {
            self.observed[member].get(&mut self.instances[member])?;
            self.reads[member] += 1;
        }
        Ok(())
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
                status: FailureStatus::Discard,
                log: LogExcerpt(instance.take_log()),
            }),
        }
    }
}

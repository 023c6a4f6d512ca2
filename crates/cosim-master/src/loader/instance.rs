//! A safe FMI 2.0 Co-Simulation instance (spec 2.1.6 to 2.1.8, 4.2): every call returns a
//! `Result` whose error names the instance, the function, the status and what the FMU logged.
//! Value calls take slices and allocate nothing.
//!
//! The same instance drives an FMI 3.0 Co-Simulation FMU through its
//! scalar view (`crate::description`): value references are the view's, each call is
//! translated to one fmi3 call over the FMU's value references, an array's values all
//! passed at once (fmi3Set of an array sets every element: elements the caller did not give
//! keep the value this instance last set, else their start value). The FMI 3.0 calls
//! allocate their buffers.

use std::collections::HashMap;
use std::ffi::CString;
use std::os::raw::c_void;
use std::ptr::NonNull;
use std::sync::{Arc, Mutex, MutexGuard};

use super::logger::{Fmi3LogEnvironment, LogEnvironment, callbacks, fmi3_log_sink};
use super::{Api, Loaded};
use crate::description::Description;
use crate::description::Fmi3Element;
use crate::error::{FailureStatus, FmuError, LogExcerpt};
use crate::logging::{LogCollector, LogMessage, LogOptions};

/// How fmi2DoStep ended, when it did not fail.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepStatus {
    /// fmi2OK or fmi2Warning: the instance is at the new communication point.
    Completed,
    /// fmi2Discard with fmi2Terminated true (spec 4.2.3): the FMU asks to stop here.
    Terminated,
    /// fmi2Discard otherwise: the step was not (fully) done.
    Discarded,
}

/// A saved FMU state (fmi2GetFMUstate, spec 2.1.8); free it with
/// [`Instance::free_fmu_state`] (spec 2.1.5: the FMU frees what is left in
/// fmi2FreeInstance, as this project's FMUs do).
#[derive(Debug)]
pub struct FmuState {
    pointer: fmi2::fmi2FMUstate,
}

/// One instance of an FMU. Frees itself (fmi2FreeInstance) on drop.
pub struct Instance {
    fmu: Arc<Loaded>,
    component: NonNull<c_void>,
    name: String,
    /// fmi2Fatal was returned: no more calls, not even fmi2FreeInstance (spec 2.1.3).
    fatal: bool,
    /// The last call checked by [`Instance::check`] returned fmi2Warning (fmi3Warning).
    warned: bool,
    /// Scratch for Boolean values (fmi2Boolean is a C int): grows once, then reused.
    booleans: Vec<fmi2::fmi2Boolean>,
    /// Held while the instance lives, for an FMU that allows one instance per process.
    _once: Option<OnceClaim>,
    // The FMU may log until fmi2FreeInstance: these live as long as the instance, boxed
    // so that their addresses do not move.
    _callbacks: Box<fmi2::fmi2CallbackFunctions>,
    _environment: Box<LogEnvironment>,
    log: Arc<LogCollector>,
    /// FMI 3.0 only: the logger's environment, the experiment given to
    /// [`Instance::setup_experiment`] (fmi3EnterInitializationMode takes it), and the values
    /// last set per scalar of the view (to fill an array's elements not given in a set).
    fmi3: Fmi3State,
}

/// The FMI 3.0 side of an instance (empty for FMI 2.0).
#[derive(Default)]
struct Fmi3State {
    _environment: Option<Box<Fmi3LogEnvironment>>,
    experiment: (Option<f64>, f64, Option<f64>),
    last_float64: HashMap<u32, f64>,
    last_int32: HashMap<u32, i32>,
    last_boolean: HashMap<u32, bool>,
}

/// How the view's value references of one call map to an fmi3 call: the FMU's value
/// references (each once), and per view reference its position among the values.
struct Plan {
    vrs: Vec<u32>,
    /// Per FMU value reference: where its values start and the view vr of its element 0.
    starts: Vec<(usize, u32)>,
    slots: Vec<usize>,
    total: usize,
}

impl Plan {
    fn new(elements: impl Iterator<Item = Option<(u32, Fmi3Element)>>) -> Option<Plan> {
        let mut plan = Plan { vrs: Vec::new(), starts: Vec::new(), slots: Vec::new(), total: 0 };
        for element in elements {
            let (view_vr, e) = element?;
            let position = match plan.vrs.iter().position(|&vr| vr == e.value_reference) {
                Some(position) => position,
                None => {
                    plan.vrs.push(e.value_reference);
                    plan.starts.push((plan.total, view_vr - e.index as u32));
                    plan.total += e.count;
                    plan.vrs.len() - 1
                }
            };
            plan.slots.push(plan.starts[position].0 + e.index);
        }
        Some(plan)
    }

    /// The values of every element, those given in `values` (per view reference) and the
    /// others from `fill` (by view reference); `Err(view vr)` of one that has neither.
    fn layout<T: Copy>(
        &self,
        values: &[T],
        fill: impl Fn(u32) -> Option<T>,
    ) -> Result<Vec<T>, u32> {
        let mut all: Vec<Option<T>> = vec![None; self.total];
        for (&slot, &value) in self.slots.iter().zip(values) {
            all[slot] = Some(value);
        }
        let mut out = Vec::with_capacity(self.total);
        let mut start = 0;
        for (slot, value) in all.into_iter().enumerate() {
            while start + 1 < self.starts.len() && self.starts[start + 1].0 <= slot {
                start += 1;
            }
            let (offset, first) = self.starts[start];
            let view_vr = first + (slot - offset) as u32;
            out.push(value.or_else(|| fill(view_vr)).ok_or(view_vr)?);
        }
        Ok(out)
    }
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("model", &self.fmu.description.model_name())
            .finish_non_exhaustive()
    }
}

fn failure(status: fmi2::fmi2Status) -> Option<FailureStatus> {
    match status {
        fmi2::fmi2OK | fmi2::fmi2Warning => None,
        fmi2::fmi2Discard => Some(FailureStatus::Discard),
        fmi2::fmi2Error => Some(FailureStatus::Error),
        fmi2::fmi2Fatal => Some(FailureStatus::Fatal),
        fmi2::fmi2Pending => Some(FailureStatus::Pending),
        other => Some(FailureStatus::Unknown(other)),
    }
}

/// The GUIDs of the live instances of FMUs that declare canBeInstantiatedOnlyOncePerProcess.
static ONCE_PER_PROCESS: Mutex<Vec<String>> = Mutex::new(Vec::new());

fn once_per_process() -> MutexGuard<'static, Vec<String>> {
    ONCE_PER_PROCESS.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// The claim of an FMU that can be instantiated only once per process: at most one live
/// instance of its GUID at a time; released when the instance is freed.
struct OnceClaim(String);

impl OnceClaim {
    fn take(description: &Description, instance: &str) -> Result<Option<OnceClaim>, FmuError> {
        if !description.co_simulation().can_be_instantiated_only_once_per_process {
            return Ok(None);
        }
        let guid = description.guid().to_string();
        let mut live = once_per_process();
        if live.contains(&guid) {
            return Err(FmuError::OncePerProcess {
                instance: instance.to_string(),
                model: description.model_name().to_string(),
            });
        }
        live.push(guid.clone());
        Ok(Some(OnceClaim(guid)))
    }
}

impl Drop for OnceClaim {
    fn drop(&mut self) {
        once_per_process().retain(|guid| *guid != self.0);
    }
}

impl Instance {
    pub(super) fn new(
        fmu: Arc<Loaded>,
        name: &str,
        options: LogOptions,
    ) -> Result<Instance, FmuError> {
        let once = OnceClaim::take(&fmu.description, name)?;
        let log = Arc::new(LogCollector::new(options));
        let environment = Box::new(LogEnvironment::new(&log));
        let callbacks = Box::new(callbacks(&environment));
        let c_name =
            CString::new(name).map_err(|_| FmuError::NulInString { instance: name.to_string() })?;
        let nul = |_| FmuError::NulInString { instance: name.to_string() };
        let guid = CString::new(fmu.description.guid()).map_err(nul)?;
        let resources = CString::new(fmu.resource_uri.as_str()).map_err(nul)?;
        let mut fmi3 = Fmi3State::default();
        let component = match &fmu.functions {
            // SAFETY: every pointer is valid for the call; `callbacks` and what it points to
            // live in boxes owned by the instance until after fmi2FreeInstance.
            Api::Fmi2(f) => unsafe {
                (f.instantiate)(
                    c_name.as_ptr(),
                    fmi2::fmi2CoSimulation,
                    guid.as_ptr(),
                    resources.as_ptr(),
                    &*callbacks,
                    fmi2::fmi2False as fmi2::fmi2Boolean,
                    options.debug_logging as fmi2::fmi2Boolean,
                )
            },
            Api::Fmi3(f) => {
                let environment = Box::new(Fmi3LogEnvironment::new(&log, name));
                let pointer = &*environment as *const Fmi3LogEnvironment as *mut c_void;
                fmi3._environment = Some(environment);
                // SAFETY: as above; the environment lives in a box owned by the instance
                // until after fmi3FreeInstance. Event mode and early return are not used.
                unsafe {
                    (f.instantiate)(
                        c_name.as_ptr(),
                        guid.as_ptr(),
                        resources.as_ptr(),
                        false,
                        options.debug_logging,
                        false,
                        false,
                        std::ptr::null(),
                        0,
                        pointer,
                        Some(fmi3_log_sink),
                        None,
                    )
                }
            }
        };
        let Some(component) = NonNull::new(component) else {
            return Err(FmuError::Instantiate {
                instance: name.to_string(),
                log: LogExcerpt(log.take()),
            });
        };
        Ok(Instance {
            fmu,
            component,
            name: name.to_string(),
            fatal: false,
            warned: false,
            booleans: Vec::new(),
            _once: once,
            _callbacks: callbacks,
            _environment: environment,
            log,
            fmi3,
        })
    }

    /// `fmi2` or `fmi3` of a function's name, for the error messages.
    fn named(&self, fmi2: &'static str, fmi3: &'static str) -> &'static str {
        match self.fmu.functions {
            Api::Fmi2(_) => fmi2,
            Api::Fmi3(_) => fmi3,
        }
    }

    /// The plan of an fmi3 value call over the view's `vrs`; an error for a reference that
    /// the view does not have.
    fn plan(&self, function: &'static str, vrs: &[u32]) -> Result<Plan, FmuError> {
        let description = &self.fmu.description;
        Plan::new(vrs.iter().map(|&vr| Some((vr, description.fmi3_element(vr)?)))).ok_or_else(
            || FmuError::UnknownValueReference { instance: self.name.clone(), function },
        )
    }

    /// The error of a set that leaves an array element without a value.
    fn unset_element(&self, view_vr: u32) -> FmuError {
        let name = self
            .fmu
            .description
            .variables()
            .nth(view_vr as usize)
            .map_or_else(String::new, |v| v.name().to_string());
        FmuError::UnsetArrayElement { instance: self.name.clone(), name }
    }

    /// The start value of the view's scalar `view_vr`, if declared.
    fn start_of(&self, view_vr: u32) -> Option<crate::value::Value> {
        self.fmu.description.variables().nth(view_vr as usize)?.start()
    }

    /// The instance name given to fmi2Instantiate.
    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn description(&self) -> &Description {
        &self.fmu.description
    }

    /// Whether the last call that reached the FMU returned fmi2Warning (fmi3Warning): an
    /// `Ok` of a value or step call is fmi2OK or that.
    pub fn warned(&self) -> bool {
        self.warned
    }

    /// Removes and returns what the FMU logged since the last call (or error).
    pub fn take_log(&self) -> Vec<LogMessage> {
        self.log.take()
    }

    /// A copy of what the FMU logged and is kept.
    pub fn log(&self) -> Vec<LogMessage> {
        self.log.snapshot()
    }

    fn check(&mut self, function: &'static str, status: fmi2::fmi2Status) -> Result<(), FmuError> {
        self.warned = status == fmi2::fmi2Warning;
        match failure(status) {
            None => Ok(()),
            Some(status) => {
                if status == FailureStatus::Fatal {
                    self.fatal = true;
                }
                Err(self.status_error(function, status))
            }
        }
    }

    fn status_error(&self, function: &'static str, status: FailureStatus) -> FmuError {
        FmuError::Status {
            instance: self.name.clone(),
            function,
            status,
            log: LogExcerpt(self.log.take()),
        }
    }

    fn lengths(&self, function: &'static str, a: usize, b: usize) -> Result<(), FmuError> {
        if a == b {
            Ok(())
        } else {
            Err(FmuError::LengthMismatch { instance: self.name.clone(), function })
        }
    }

    fn alive(&self, function: &'static str) -> Result<(), FmuError> {
        if self.fatal { Err(self.status_error(function, FailureStatus::Fatal)) } else { Ok(()) }
    }

    fn c(&self) -> fmi2::fmi2Component {
        self.component.as_ptr()
    }

    /// fmi2SetupExperiment (spec 2.1.6).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), FmuError> {
        self.alive("fmi2SetupExperiment")?;
        let Api::Fmi2(f) = &self.fmu.functions else {
            // FMI 3.0 has no fmi3SetupExperiment: fmi3EnterInitializationMode takes these.
            self.fmi3.experiment = (tolerance, start_time, stop_time);
            return Ok(());
        };
        // SAFETY: a live component; plain values.
        let status = unsafe {
            (f.setup_experiment)(
                self.c(),
                tolerance.is_some() as fmi2::fmi2Boolean,
                tolerance.unwrap_or(0.0),
                start_time,
                stop_time.is_some() as fmi2::fmi2Boolean,
                stop_time.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", status)
    }

    /// fmi2EnterInitializationMode (spec 2.1.6).
    pub fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        let function = self.named("fmi2EnterInitializationMode", "fmi3EnterInitializationMode");
        self.alive(function)?;
        let (tolerance, start_time, stop_time) = self.fmi3.experiment;
        // SAFETY: a live component; plain values.
        let status = unsafe {
            match &self.fmu.functions {
                Api::Fmi2(f) => (f.enter_initialization_mode)(self.c()),
                Api::Fmi3(f) => (f.enter_initialization_mode)(
                    self.c(),
                    tolerance.is_some(),
                    tolerance.unwrap_or(0.0),
                    start_time,
                    stop_time.is_some(),
                    stop_time.unwrap_or(0.0),
                ),
            }
        };
        self.check(function, status)
    }

    /// fmi2ExitInitializationMode (spec 2.1.6).
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        let function = self.named("fmi2ExitInitializationMode", "fmi3ExitInitializationMode");
        self.alive(function)?;
        // SAFETY: a live component.
        let status = unsafe {
            match &self.fmu.functions {
                Api::Fmi2(f) => (f.exit_initialization_mode)(self.c()),
                Api::Fmi3(f) => (f.exit_initialization_mode)(self.c()),
            }
        };
        self.check(function, status)
    }

    /// fmi2Terminate (spec 2.1.6).
    pub fn terminate(&mut self) -> Result<(), FmuError> {
        let function = self.named("fmi2Terminate", "fmi3Terminate");
        self.alive(function)?;
        // SAFETY: a live component.
        let status = unsafe {
            match &self.fmu.functions {
                Api::Fmi2(f) => (f.terminate)(self.c()),
                Api::Fmi3(f) => (f.terminate)(self.c()),
            }
        };
        self.check(function, status)
    }

    /// fmi2Reset (spec 2.1.6): back to the state right after instantiation.
    pub fn reset(&mut self) -> Result<(), FmuError> {
        let function = self.named("fmi2Reset", "fmi3Reset");
        self.alive(function)?;
        // SAFETY: a live component.
        let status = unsafe {
            match &self.fmu.functions {
                Api::Fmi2(f) => (f.reset)(self.c()),
                Api::Fmi3(f) => (f.reset)(self.c()),
            }
        };
        // Back to the start values: what was set before no longer fills an array's elements.
        self.fmi3.last_float64.clear();
        self.fmi3.last_int32.clear();
        self.fmi3.last_boolean.clear();
        self.check(function, status)
    }

    /// An fmi3Get call over the view's `vrs`: one call, each FMU variable once.
    fn get3<T: Copy + Default>(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &mut [T],
        call: impl FnOnce(fmi3::fmi3Instance, &[u32], &mut [T]) -> fmi3::fmi3Status,
    ) -> Result<(), FmuError> {
        let plan = self.plan(function, vrs)?;
        let mut all = vec![T::default(); plan.total];
        let status = call(self.c(), &plan.vrs, &mut all);
        self.check(function, status)?;
        for (value, &slot) in values.iter_mut().zip(&plan.slots) {
            *value = all[slot];
        }
        Ok(())
    }

    /// An fmi3Set call over the view's `vrs`: elements of an array not in `vrs` get `fill`'s
    /// value (the last one set, else the start value).
    fn set3<T: Copy>(
        &mut self,
        function: &'static str,
        vrs: &[u32],
        values: &[T],
        fill: impl Fn(&Self, u32) -> Option<T>,
        call: impl FnOnce(fmi3::fmi3Instance, &[u32], &[T]) -> fmi3::fmi3Status,
    ) -> Result<(), FmuError> {
        let plan = self.plan(function, vrs)?;
        let all = plan.layout(values, |vr| fill(self, vr)).map_err(|vr| self.unset_element(vr))?;
        let status = call(self.c(), &plan.vrs, &all);
        self.check(function, status)
    }

    /// fmi2GetReal (spec 2.1.7): `values[i]` is the variable `vrs[i]`; fmi3GetFloat64.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmuError> {
        let function = self.named("fmi2GetReal", "fmi3GetFloat64");
        self.alive(function)?;
        self.lengths(function, vrs.len(), values.len())?;
        let f = match &self.fmu.functions {
            Api::Fmi2(f) => f.get_real,
            Api::Fmi3(f) => {
                let get = f.get_float64;
                // SAFETY: a live instance; each buffer holds the length passed with it.
                return self.get3(function, vrs, values, |c, vrs, all| unsafe {
                    get(c, vrs.as_ptr(), vrs.len(), all.as_mut_ptr(), all.len())
                });
            }
        };
        // SAFETY: both slices hold `vrs.len()` elements.
        let status = unsafe { f(self.c(), vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check(function, status)
    }

    /// fmi2SetReal (spec 2.1.7); fmi3SetFloat64.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        let function = self.named("fmi2SetReal", "fmi3SetFloat64");
        self.alive(function)?;
        self.lengths(function, vrs.len(), values.len())?;
        let f = match &self.fmu.functions {
            Api::Fmi2(f) => f.set_real,
            Api::Fmi3(f) => {
                let set = f.set_float64;
                let fill = |me: &Self, vr| {
                    me.fmi3.last_float64.get(&vr).copied().or_else(|| match me.start_of(vr) {
                        Some(crate::value::Value::Real(x)) => Some(x),
                        _ => None,
                    })
                };
                // SAFETY: a live instance; each buffer holds the length passed with it.
                self.set3(function, vrs, values, fill, |c, vrs, all| unsafe {
                    set(c, vrs.as_ptr(), vrs.len(), all.as_ptr(), all.len())
                })?;
                self.fmi3.last_float64.extend(vrs.iter().copied().zip(values.iter().copied()));
                return Ok(());
            }
        };
        // SAFETY: both slices hold `vrs.len()` elements.
        let status = unsafe { f(self.c(), vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(function, status)
    }

    /// fmi2GetInteger (spec 2.1.7); fmi3GetInt32.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), FmuError> {
        let function = self.named("fmi2GetInteger", "fmi3GetInt32");
        self.alive(function)?;
        self.lengths(function, vrs.len(), values.len())?;
        let f = match &self.fmu.functions {
            Api::Fmi2(f) => f.get_integer,
            Api::Fmi3(f) => {
                let get = f.get_int32;
                // SAFETY: a live instance; each buffer holds the length passed with it.
                return self.get3(function, vrs, values, |c, vrs, all| unsafe {
                    get(c, vrs.as_ptr(), vrs.len(), all.as_mut_ptr(), all.len())
                });
            }
        };
        // SAFETY: both slices hold `vrs.len()` elements.
        let status = unsafe { f(self.c(), vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check(function, status)
    }

    /// fmi2SetInteger (spec 2.1.7); fmi3SetInt32.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        let function = self.named("fmi2SetInteger", "fmi3SetInt32");
        self.alive(function)?;
        self.lengths(function, vrs.len(), values.len())?;
        let f = match &self.fmu.functions {
            Api::Fmi2(f) => f.set_integer,
            Api::Fmi3(f) => {
                let set = f.set_int32;
                let fill = |me: &Self, vr| {
                    me.fmi3.last_int32.get(&vr).copied().or_else(|| match me.start_of(vr) {
                        Some(crate::value::Value::Integer(x)) => Some(x),
                        _ => None,
                    })
                };
                // SAFETY: a live instance; each buffer holds the length passed with it.
                self.set3(function, vrs, values, fill, |c, vrs, all| unsafe {
                    set(c, vrs.as_ptr(), vrs.len(), all.as_ptr(), all.len())
                })?;
                self.fmi3.last_int32.extend(vrs.iter().copied().zip(values.iter().copied()));
                return Ok(());
            }
        };
        // SAFETY: both slices hold `vrs.len()` elements.
        let status = unsafe { f(self.c(), vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(function, status)
    }

    /// fmi2GetBoolean (spec 2.1.7); any non-zero fmi2Boolean is true. fmi3GetBoolean.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), FmuError> {
        let function = self.named("fmi2GetBoolean", "fmi3GetBoolean");
        self.alive(function)?;
        self.lengths(function, vrs.len(), values.len())?;
        let f = match &self.fmu.functions {
            Api::Fmi2(f) => f.get_boolean,
            Api::Fmi3(f) => {
                let get = f.get_boolean;
                // SAFETY: a live instance; each buffer holds the length passed with it.
                return self.get3(function, vrs, values, |c, vrs, all| unsafe {
                    get(c, vrs.as_ptr(), vrs.len(), all.as_mut_ptr(), all.len())
                });
            }
        };
        self.booleans.resize(vrs.len(), 0);
        // SAFETY: both buffers hold `vrs.len()` elements.
        let status = unsafe { f(self.c(), vrs.as_ptr(), vrs.len(), self.booleans.as_mut_ptr()) };
        self.check(function, status)?;
        for (value, raw) in values.iter_mut().zip(&self.booleans) {
            *value = *raw != fmi2::fmi2False as fmi2::fmi2Boolean;
        }
        Ok(())
    }

    /// fmi2SetBoolean (spec 2.1.7); fmi3SetBoolean.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> {
        let function = self.named("fmi2SetBoolean", "fmi3SetBoolean");
        self.alive(function)?;
        self.lengths(function, vrs.len(), values.len())?;
        let f = match &self.fmu.functions {
            Api::Fmi2(f) => f.set_boolean,
            Api::Fmi3(f) => {
                let set = f.set_boolean;
                let fill = |me: &Self, vr| {
                    me.fmi3.last_boolean.get(&vr).copied().or_else(|| match me.start_of(vr) {
                        Some(crate::value::Value::Boolean(x)) => Some(x),
                        _ => None,
                    })
                };
                // SAFETY: a live instance; each buffer holds the length passed with it.
                self.set3(function, vrs, values, fill, |c, vrs, all| unsafe {
                    set(c, vrs.as_ptr(), vrs.len(), all.as_ptr(), all.len())
                })?;
                self.fmi3.last_boolean.extend(vrs.iter().copied().zip(values.iter().copied()));
                return Ok(());
            }
        };
        self.booleans.clear();
        self.booleans.extend(values.iter().map(|&v| v as fmi2::fmi2Boolean));
        // SAFETY: both buffers hold `vrs.len()` elements.
        let status = unsafe { f(self.c(), vrs.as_ptr(), vrs.len(), self.booleans.as_ptr()) };
        self.check(function, status)
    }

    /// fmi2GetString (spec 2.1.7): the strings are copied (the FMU's pointers are valid only
    /// until its next call). fmi3GetString.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, FmuError> {
        let function = self.named("fmi2GetString", "fmi3GetString");
        self.alive(function)?;
        let mut pointers: Vec<fmi2::fmi2String> = vec![std::ptr::null(); vrs.len()];
        match &self.fmu.functions {
            Api::Fmi2(f) => {
                let get = f.get_string;
                // SAFETY: both buffers hold `vrs.len()` elements.
                let status =
                    unsafe { get(self.c(), vrs.as_ptr(), vrs.len(), pointers.as_mut_ptr()) };
                self.check(function, status)?;
            }
            Api::Fmi3(f) => {
                let get = f.get_string;
                // SAFETY: a live instance; each buffer holds the length passed with it.
                self.get3(function, vrs, &mut pointers, |c, vrs, all| unsafe {
                    get(c, vrs.as_ptr(), vrs.len(), all.as_mut_ptr(), all.len())
                })?;
            }
        }
        // SAFETY: the FMU returned NUL-terminated strings (or NULL), valid until its next call.
        Ok(pointers.iter().map(|&p| unsafe { super::c_text(p) }).collect())
    }

    /// fmi2SetString (spec 2.1.7); fmi3SetString (an array's other elements: start values).
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), FmuError> {
        let function = self.named("fmi2SetString", "fmi3SetString");
        self.alive(function)?;
        self.lengths(function, vrs.len(), values.len())?;
        let owned = values
            .iter()
            .map(|v| CString::new(*v))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| FmuError::NulInString { instance: self.name.clone() })?;
        let pointers: Vec<fmi2::fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
        match &self.fmu.functions {
            Api::Fmi2(f) => {
                let set = f.set_string;
                // SAFETY: both buffers hold `vrs.len()` elements; the strings outlive the call.
                let status = unsafe { set(self.c(), vrs.as_ptr(), vrs.len(), pointers.as_ptr()) };
                self.check(function, status)
            }
            Api::Fmi3(f) => {
                let set = f.set_string;
                let starts: Vec<Option<CString>> = (0..self.fmu.description.variables().count())
                    .map(|vr| match self.start_of(vr as u32) {
                        Some(crate::value::Value::String(s)) => CString::new(s).ok(),
                        _ => None,
                    })
                    .collect();
                let fill =
                    |_: &Self, vr: u32| starts.get(vr as usize)?.as_ref().map(|s| s.as_ptr());
                // SAFETY: a live instance; each buffer holds the length passed with it; the
                // strings outlive the call.
                self.set3(function, vrs, &pointers, fill, |c, vrs, all| unsafe {
                    set(c, vrs.as_ptr(), vrs.len(), all.as_ptr(), all.len())
                })
            }
        }
    }

    /// fmi2DoStep (spec 4.2.2) from `current_time` over `step_size`; fmi3DoStep, without
    /// event mode and early return (both refused at instantiation):
    /// terminateSimulation true is [`StepStatus::Terminated`], an early return or fmi3Discard
    /// [`StepStatus::Discarded`].
    pub fn do_step(
        &mut self,
        current_time: f64,
        step_size: f64,
        no_set_fmu_state_prior: bool,
    ) -> Result<StepStatus, FmuError> {
        let function = self.named("fmi2DoStep", "fmi3DoStep");
        self.alive(function)?;
        let f = match &self.fmu.functions {
            Api::Fmi2(f) => f.do_step,
            Api::Fmi3(f) => {
                let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
                // SAFETY: a live instance; plain values and valid out pointers.
                let status = unsafe {
                    (f.do_step)(
                        self.c(),
                        current_time,
                        step_size,
                        no_set_fmu_state_prior,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                };
                if matches!(status, fmi3::fmi3OK | fmi3::fmi3Warning | fmi3::fmi3Discard) {
                    if terminate {
                        return Ok(StepStatus::Terminated);
                    }
                    if status == fmi3::fmi3Discard || early {
                        return Ok(StepStatus::Discarded);
                    }
                }
                self.check(function, status)?;
                return Ok(StepStatus::Completed);
            }
        };
        // SAFETY: a live component; plain values.
        let status = unsafe {
            f(self.c(), current_time, step_size, no_set_fmu_state_prior as fmi2::fmi2Boolean)
        };
        if status == fmi2::fmi2Discard {
            return Ok(if self.terminated()? {
                StepStatus::Terminated
            } else {
                StepStatus::Discarded
            });
        }
        self.check(function, status)?;
        Ok(StepStatus::Completed)
    }

    /// fmi2GetBooleanStatus(fmi2Terminated) (spec 4.2.3); false if the FMU lacks it.
    fn terminated(&mut self) -> Result<bool, FmuError> {
        let Some(get) = self.fmi2().and_then(|f| f.get_boolean_status) else {
            return Ok(false);
        };
        let mut value: fmi2::fmi2Boolean = 0;
        // SAFETY: a live component and a valid out pointer.
        let status = unsafe { get(self.c(), fmi2::fmi2Terminated, &mut value) };
        self.check("fmi2GetBooleanStatus", status)?;
        Ok(value != 0)
    }

    /// The FMI 2.0 functions; `None` for an FMI 3.0 FMU.
    fn fmi2(&self) -> Option<&super::functions::Functions> {
        match &self.fmu.functions {
            Api::Fmi2(f) => Some(f),
            Api::Fmi3(_) => None,
        }
    }
    fn unsupported(&self, capability: &'static str) -> FmuError {
        FmuError::Unsupported { instance: self.name.clone(), capability }
    }

    /// fmi2GetFMUstate (spec 2.1.8): a new saved state, or `into` overwritten.
    pub fn get_fmu_state(&mut self, into: Option<FmuState>) -> Result<FmuState, FmuError> {
        self.alive("fmi2GetFMUstate")?;
        let (true, Some(get)) = (
            self.fmu.description.co_simulation().can_get_and_set_fmu_state,
            self.fmi2().and_then(|f| f.get_fmu_state),
        ) else {
            return Err(self.unsupported("canGetAndSetFMUstate"));
        };
        let mut pointer = into.map_or(std::ptr::null_mut(), |s| s.pointer);
        // SAFETY: a live component; `pointer` is NULL or a state of this instance.
        let status = unsafe { get(self.c(), &mut pointer) };
        self.check("fmi2GetFMUstate", status)?;
        Ok(FmuState { pointer })
    }

    /// fmi2SetFMUstate (spec 2.1.8).
    pub fn set_fmu_state(&mut self, state: &FmuState) -> Result<(), FmuError> {
        self.alive("fmi2SetFMUstate")?;
        let (true, Some(set)) = (
            self.fmu.description.co_simulation().can_get_and_set_fmu_state,
            self.fmi2().and_then(|f| f.set_fmu_state),
        ) else {
            return Err(self.unsupported("canGetAndSetFMUstate"));
        };
        // SAFETY: a live component and a state it made.
        let status = unsafe { set(self.c(), state.pointer) };
        self.check("fmi2SetFMUstate", status)
    }

    /// fmi2FreeFMUstate (spec 2.1.8).
    pub fn free_fmu_state(&mut self, state: FmuState) -> Result<(), FmuError> {
        self.alive("fmi2FreeFMUstate")?;
        let Some(free) = self.fmi2().and_then(|f| f.free_fmu_state) else {
            return Err(self.unsupported("canGetAndSetFMUstate"));
        };
        let mut pointer = state.pointer;
        // SAFETY: a live component and a state it made.
        let status = unsafe { free(self.c(), &mut pointer) };
        self.check("fmi2FreeFMUstate", status)
    }

    /// fmi2SerializedFMUstateSize and fmi2SerializeFMUstate (spec 2.1.8).
    pub fn serialize_fmu_state(&mut self, state: &FmuState) -> Result<Vec<u8>, FmuError> {
        self.alive("fmi2SerializeFMUstate")?;
        let (true, Some(size_of), Some(serialize)) = (
            self.fmu.description.co_simulation().can_serialize_fmu_state,
            self.fmi2().and_then(|f| f.serialized_fmu_state_size),
            self.fmi2().and_then(|f| f.serialize_fmu_state),
        ) else {
            return Err(self.unsupported("canSerializeFMUstate"));
        };
        let mut size = 0usize;
        // SAFETY: a live component, a state it made, a valid out pointer.
        let status = unsafe { size_of(self.c(), state.pointer, &mut size) };
        self.check("fmi2SerializedFMUstateSize", status)?;
        let mut bytes = vec![0u8; size];
        // SAFETY: `bytes` holds `size` bytes.
        let status = unsafe {
            serialize(self.c(), state.pointer, bytes.as_mut_ptr() as *mut fmi2::fmi2Byte, size)
        };
        self.check("fmi2SerializeFMUstate", status)?;
        Ok(bytes)
    }

    /// fmi2DeSerializeFMUstate (spec 2.1.8): a new state from serialized bytes.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, FmuError> {
        self.alive("fmi2DeSerializeFMUstate")?;
        let (true, Some(deserialize)) = (
            self.fmu.description.co_simulation().can_serialize_fmu_state,
            self.fmi2().and_then(|f| f.deserialize_fmu_state),
        ) else {
            return Err(self.unsupported("canSerializeFMUstate"));
        };
        let mut pointer: fmi2::fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: `bytes` holds `bytes.len()` bytes; a valid out pointer.
        let status = unsafe {
            deserialize(
                self.c(),
                bytes.as_ptr() as *const fmi2::fmi2Byte,
                bytes.len(),
                &mut pointer,
            )
        };
        self.check("fmi2DeSerializeFMUstate", status)?;
        Ok(FmuState { pointer })
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if !self.fatal {
            // SAFETY: a live component, freed once; the callbacks outlive the call.
            unsafe {
                match &self.fmu.functions {
                    Api::Fmi2(f) => (f.free_instance)(self.c()),
                    Api::Fmi3(f) => (f.free_instance)(self.c()),
                }
            };
        }
    }
}

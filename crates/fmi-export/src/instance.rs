//! One FMU instance: the model, the layer's own state, the logger; and the calls that move
//! it through the state machine (spec 2.1.6 to 2.1.8 and 4.2.2 to 4.2.3), in safe Rust.

use std::ffi::CString;
use std::path::Path;

use fmi2::{fmi2Discard, fmi2Error, fmi2Fatal, fmi2OK, fmi2Status, fmi2Warning};
use fmu_model::{
    Experiment, FmuModel, InstantiationContext, ModelError, Severity, StepRequest, StepWork,
};
use serde::{Deserialize, Serialize};

use crate::clock::Clock;
use crate::fmu_state::SavedState;
use crate::fsm::{Interface, State};
use crate::logging::{LOG_CALLS, LOG_EVENTS, Logger, ModelLog};
use crate::saved_states::SavedStates;
use crate::table::ModelTable;
use crate::values::{RealBatch, RealReads};

/// The experiment of fmi2SetupExperiment (or the default when it was not called: start at
/// 0 s, no stop time, no tolerance).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExperimentRecord {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

impl ExperimentRecord {
    pub const DEFAULT: ExperimentRecord =
        ExperimentRecord { start_time: 0.0, stop_time: None, tolerance: None };

    fn to_experiment(self) -> Experiment {
        Experiment {
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
        }
    }
}

/// Everything of the layer that an FMU state must restore besides the model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LayerState {
    pub state: State,
    pub clock: Clock,
    pub experiment: ExperimentRecord,
    /// The model asked to terminate (fmi2GetBooleanStatus(fmi2Terminated)).
    pub terminate_requested: bool,
}

impl LayerState {
    pub fn new() -> Self {
        LayerState {
            state: State::Instantiated,
            clock: Clock::new(ExperimentRecord::DEFAULT.start_time),
            experiment: ExperimentRecord::DEFAULT,
            terminate_requested: false,
        }
    }
}

impl Default for LayerState {
    fn default() -> Self {
        Self::new()
    }
}

/// Why fmi2DoStep refuses a step of `step_size` s from `time` s whose [`StepWork`] is
/// beyond the model's limit: names the step, the unit of work and its size, the limit and
/// what to do.
pub fn step_work_refusal(time: f64, step_size: f64, work: &StepWork) -> String {
    format!(
        "fmi2DoStep: a communication step of {} s from {} s needs {:e} {} of {} s ({}), more \
         than the {} this FMU computes in one call: its longest step is {} s. Take shorter \
         steps; nothing was computed and the instance is still in stepComplete",
        readable(step_size),
        readable(time),
        work.units,
        work.unit_name,
        readable(work.unit_s),
        work.unit_parameter,
        work.max_units,
        readable(work.max_step_size_s())
    )
}

/// A number for a message: plain decimals in the everyday range, exponent form outside it
/// (so that 1e300 s is not printed with 301 digits, nor 5e-324 with 324).
fn readable(x: f64) -> String {
    const PLAIN_MIN: f64 = 1e-4;
    const PLAIN_MAX: f64 = 1e15;
    if x == 0.0 || !x.is_finite() || (PLAIN_MIN..PLAIN_MAX).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// An instance of model `M`.
pub struct Instance<M: FmuModel> {
    /// The instance's own table of the model's variables and GUID, built at fmi2Instantiate.
    pub table: ModelTable<M>,
    pub log: Logger,
    pub context: InstantiationContext,
    pub model: M,
    pub layer: LayerState,
    /// The strings of the last fmi2GetString, valid until the next one.
    pub strings: Vec<CString>,
    /// The last fmi2SetReal batch whose references passed their checks: the next one with
    /// the same references in the same state only has its values checked.
    pub real_batch: RealBatch<M>,
    /// How the last fmi2GetReal batch is read ([`RealReads`]).
    pub real_reads: RealReads<M>,
    /// Previous values (with the entries' positions) of a fmi2SetReal batch whose model may
    /// refuse an entry, to set them back if it does.
    pub undo_real: Vec<(usize, f64)>,
    /// The FMU states this instance handed out and the importer has not freed.
    pub saved_states: SavedStates<M>,
    /// For an instance made by fmi3InstantiateCoSimulation or fmi3InstantiateModelExchange:
    /// its FMI 3.0 variables
    /// ([`crate::fmi3_api`]); `None` for FMI 2.0.
    pub fmi3: Option<crate::fmi3_api::Fmi3Map>,
    /// What fmi2Instantiate's fmuType made this instance: Co-Simulation or Model Exchange
    /// (only for a model with continuous states, [`crate::model_exchange`]).
    pub interface: Interface,
    /// The model's state, inputs or parameters changed since its last
    /// [`FmuModel::update_outputs`]: the next read of a variable or of the FMU state runs it
    /// first ([`Instance::refresh_outputs`]). Steps between two reads compute no outputs.
    pub outputs_stale: bool,
}

/// What fmi2Instantiate passes, checked for NULL and UTF-8 already.
pub struct InstantiateRequest<'a> {
    pub instance_name: &'a str,
    /// fmuType: `None` for a value that is neither fmi2ModelExchange nor fmi2CoSimulation.
    pub fmu_type: Option<Interface>,
    pub guid: Option<&'a str>,
    pub resource_location: Option<&'a str>,
}

/// The resource folder of a location, or why there is none.
fn resource_dir(location: Option<&str>) -> Result<std::path::PathBuf, String> {
    let location = location.ok_or_else(|| "the resource location is NULL".to_string())?;
    let path = fmi_schema::uri::folder(location).map_err(|e| e.to_string())?;
    if Path::new(&path).is_dir() {
        Ok(path)
    } else {
        Err(format!(
            "resource location {location:?} is not a folder ({} does not exist)",
            path.display()
        ))
    }
}

impl<M: FmuModel> Instance<M> {
    /// fmi2Instantiate (spec 2.1.5) after the pointer checks: refuses ModelExchange for a
    /// model without continuous states, a GUID other than that of `table` (the table just
    /// built for this instance), and a missing resource folder when the model needs one.
    pub fn instantiate(
        table: ModelTable<M>,
        log: Logger,
        request: &InstantiateRequest<'_>,
    ) -> Option<Box<Self>> {
        // The function the importer called, for messages (FMI 3.0 has one per interface).
        let caller = match (log.is_fmi3(), request.fmu_type) {
            (true, Some(Interface::ModelExchange)) => "fmi3InstantiateModelExchange",
            (true, _) => "fmi3InstantiateCoSimulation",
            (false, _) => "fmi2Instantiate",
        };
        let fail = |message: String| -> Option<Box<Self>> {
            log.error(&format!("{caller}: {message}"));
            None
        };
        let Some(interface) = request.fmu_type else {
            return fail(
                "fmuType is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)".to_string(),
            );
        };
        if interface == Interface::ModelExchange && table.state_count() == 0 {
            return fail(format!(
                "{} is a Co-Simulation FMU only (it declares no continuous states); fmuType \
                 fmi2ModelExchange is not supported",
                table.info.model_identifier
            ));
        }
        match request.guid {
            Some(guid) if guid == table.guid => {}
            Some(guid) => {
                return fail(format!(
                    "GUID {guid:?} is not this FMU's GUID {:?} (modelDescription.xml and \
                     binary do not belong together)",
                    table.guid
                ));
            }
            None => return fail("fmuGUID is NULL".to_string()),
        }
        let resource_dir = resource_dir(request.resource_location);
        if let (Err(reason), true) = (&resource_dir, table.info.needs_resources) {
            return fail(format!(
                "{} reads files from its resources folder, but: {reason}",
                table.info.model_identifier
            ));
        }
        let context =
            InstantiationContext { instance_name: request.instance_name.to_string(), resource_dir };
        let model = match M::instantiate(&context) {
            Ok(model) => model,
            Err(e) => return fail(format!("the model refused: {}", e.message)),
        };
        log.info_with(LOG_EVENTS, || {
            format!(
                "{caller}: {} instance {:?} created",
                table.info.model_identifier, request.instance_name
            )
        });
        Some(Box::new(Instance {
            table,
            log,
            context,
            model,
            layer: LayerState::new(),
            strings: Vec::new(),
            real_batch: RealBatch::default(),
            real_reads: RealReads::default(),
            undo_real: Vec::new(),
            saved_states: SavedStates::default(),
            fmi3: None,
            interface,
            outputs_stale: true,
        }))
    }

    /// The model's state, inputs or parameters changed: its outputs are brought up to date
    /// before the next read ([`Instance::refresh_outputs`]).
    #[inline]
    pub fn outputs_changed(&mut self) {
        self.outputs_stale = true;
    }

    /// Before a read of variables or of the FMU state: [`FmuModel::update_outputs`], once
    /// per change.
    #[inline]
    pub fn refresh_outputs(&mut self) {
        if self.outputs_stale {
            self.model.update_outputs();
            self.outputs_stale = false;
        }
    }

    /// The instance's state for fmi2GetFMUstate and its serialization, outputs up to date
    /// (the same state gives the same bytes whatever was read before).
    pub fn snapshot(&mut self) -> SavedState<M> {
        self.refresh_outputs();
        SavedState { model: self.model.clone(), layer: self.layer }
    }

    /// fmi2SetFMUstate and fmi2DeSerializeFMUstate: the instance continues from `state`.
    pub fn restore(&mut self, state: SavedState<M>) {
        (self.model, self.layer) = (state.model, state.layer);
        self.outputs_changed();
    }

    /// An error of the model: logged, and the instance moves to the error or fatal state.
    pub fn model_failed(&mut self, function: &str, error: &ModelError) -> fmi2Status {
        let message = format!("{function}: {}", error.message);
        match error.severity {
            Severity::Error => {
                self.layer.state = State::Error;
                self.log.error(&message);
                fmi2Error
            }
            Severity::Fatal => {
                self.layer.state = State::Fatal;
                self.log.fatal(&message);
                fmi2Fatal
            }
        }
    }

    /// An argument error: logged, the state does not change.
    pub fn refuse(&self, message: &str) -> fmi2Status {
        self.log.error(message);
        fmi2Error
    }

    /// fmi2SetupExperiment (spec 2.1.6).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || {
            format!(
                "fmi2SetupExperiment(tolerance={tolerance:?}, startTime={start_time}, \
                 stopTime={stop_time:?})"
            )
        });
        if !start_time.is_finite() {
            return self
                .refuse(&format!("fmi2SetupExperiment: startTime {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() {
                return self.refuse(&format!("fmi2SetupExperiment: stopTime {stop} is not finite"));
            }
            if stop < start_time {
                return self.refuse(&format!(
                    "fmi2SetupExperiment: stopTime {stop} is before startTime {start_time}"
                ));
            }
        }
        if let Some(tol) = tolerance.filter(|&tol| !(tol.is_finite() && tol > 0.0)) {
            return self
                .refuse(&format!("fmi2SetupExperiment: tolerance {tol} is not a positive number"));
        }
        self.layer.experiment = ExperimentRecord { start_time, stop_time, tolerance };
        self.layer.clock = Clock::new(start_time);
        fmi2OK
    }

    /// fmi2EnterInitializationMode (spec 2.1.6).
    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || "fmi2EnterInitializationMode()".to_string());
        let experiment = self.layer.experiment.to_experiment();
        let mut log = ModelLog::new(&self.log);
        match self.model.enter_initialization(&experiment, &mut log) {
            Ok(()) => {
                self.layer.clock = Clock::new(experiment.start_time);
                self.layer.state = State::InitializationMode;
                fmi2OK
            }
            Err(e) => self.model_failed("fmi2EnterInitializationMode", &e),
        }
    }

    /// fmi2ExitInitializationMode (spec 2.1.6): the model checks its parameters and computes
    /// its initial outputs.
    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || "fmi2ExitInitializationMode()".to_string());
        let mut log = ModelLog::new(&self.log);
        match self.model.exit_initialization(&self.context, &mut log) {
            Ok(()) => {
                self.outputs_changed();
                self.layer.state = match self.interface {
                    Interface::CoSimulation => State::StepComplete,
                    Interface::ModelExchange => State::EventMode,
                };
                self.log.info_with(LOG_EVENTS, || {
                    format!("initialized at t = {} s", self.layer.experiment.start_time)
                });
                fmi2OK
            }
            Err(e) => self.model_failed("fmi2ExitInitializationMode", &e),
        }
    }

    /// fmi2Terminate (spec 2.1.6).
    pub fn terminate(&mut self) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || "fmi2Terminate()".to_string());
        self.layer.state = State::Terminated;
        fmi2OK
    }

    /// fmi2Reset (spec 2.1.6): back to the state right after fmi2Instantiate.
    pub fn reset(&mut self) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || "fmi2Reset()".to_string());
        match self.model.reset(&self.context) {
            Ok(()) => {
                self.outputs_changed();
                self.layer = LayerState::new();
                fmi2OK
            }
            Err(e) => self.model_failed("fmi2Reset", &e),
        }
    }

    /// fmi2DoStep (spec 4.2.2). Bad arguments (a step that is not positive and finite, a
    /// communication point that is not the FMU's time, a step past the stop time, a step
    /// costlier than the model's [`FmuModel::step_work`] allows) are refused with fmi2Error before the
    /// model runs and change nothing: the instance stays in stepComplete. An error of the
    /// model itself moves to the error state.
    pub fn do_step(&mut self, current_communication_point: f64, step_size: f64) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || {
            format!(
                "fmi2DoStep(currentCommunicationPoint={current_communication_point}, \
                 communicationStepSize={step_size})"
            )
        });
        let clock = self.layer.clock;
        if !(step_size.is_finite() && step_size > 0.0) {
            return self.refuse(&format!(
                "fmi2DoStep: communicationStepSize {step_size} s is not a positive finite \
                 number"
            ));
        }
        if !current_communication_point.is_finite() {
            return self.refuse(&format!(
                "fmi2DoStep: currentCommunicationPoint {current_communication_point} s is not \
                 finite"
            ));
        }
        if !clock.matches(current_communication_point, step_size) {
            return self.refuse(&format!(
                "fmi2DoStep: currentCommunicationPoint {current_communication_point} s is not \
                 the FMU's time {} s (difference {:e} s, tolerance {:e} s for a step of {} s \
                 after {} steps)",
                clock.time(),
                current_communication_point - clock.time(),
                clock.tolerance(current_communication_point, step_size),
                step_size,
                clock.steps()
            ));
        }
        let time = clock.time();
        if let Some(stop) = self.layer.experiment.stop_time {
            let end = time + step_size;
            // The tolerance is not negative: a step ending at or before the stop time passes
            // without it.
            if end > stop && end - stop > clock.tolerance(stop, step_size) {
                return self.refuse(&format!(
                    "fmi2DoStep: a step of {step_size} s from {time} s ends at {end} s, past the \
                     stop time {stop} s given to fmi2SetupExperiment"
                ));
            }
        }
        let request = StepRequest { time, step_size, step_index: clock.steps() };
        if let Some(work) = self.model.step_work(&request)
            && !work.allowed()
        {
            return self.refuse(&step_work_refusal(time, step_size, &work));
        }
        let mut log = ModelLog::new(&self.log);
        match self.model.do_step(&request, &mut log) {
            Ok(outcome) => {
                self.outputs_changed();
                self.layer.clock.advance(step_size);
                if outcome.terminate {
                    self.layer.terminate_requested = true;
                    self.layer.state = State::StepFailed;
                    self.log.discard(&format!(
                        "fmi2DoStep: the model asks to terminate the simulation at t = {} s \
                         (fmi2GetBooleanStatus(fmi2Terminated) is now true)",
                        self.layer.clock.time()
                    ));
                    fmi2Discard
                } else if outcome.warning {
                    fmi2Warning
                } else {
                    fmi2OK
                }
            }
            Err(e) => self.model_failed("fmi2DoStep", &e),
        }
    }
}

#[cfg(test)]
mod tests {
    use std::path::PathBuf;

    use fmi2::{fmi2Discard, fmi2Error, fmi2OK};
    use fmu_model::{Declarations, Interface, Log, ModelInfo, ModelResult, StepOutcome};

    use super::*;
    use crate::logging::Categories;

    /// A model that reads its resources folder and counts steps; it asks to terminate at
    /// step `TERMINATE_AT`.
    #[derive(Clone, Debug, Serialize, Deserialize)]
    struct Files {
        dir: Option<PathBuf>,
        steps: u64,
        requests: Vec<(f64, f64, u64)>,
    }

    const TERMINATE_AT: u64 = 5;

    /// The test model's unit of work: 0.25 s, at most 8 units, so steps up to exactly 2 s.
    const UNIT_S: f64 = 0.25;
    const MAX_UNITS: u64 = 8;

    impl Interface for Files {
        fn info() -> ModelInfo {
            let mut info = crate::table::test_info(&[]);
            info.needs_resources = true;
            info
        }
        fn declare(d: &mut Declarations<Self>) {
            d.real("y", |m| m.steps as f64).output();
        }
    }

    impl FmuModel for Files {
        fn instantiate(context: &InstantiationContext) -> ModelResult<Self> {
            Ok(Files { dir: context.resource_dir.clone().ok(), steps: 0, requests: Vec::new() })
        }
        fn step_work(&self, request: &StepRequest) -> Option<StepWork> {
            Some(StepWork {
                units: (request.step_size / UNIT_S).ceil(),
                max_units: MAX_UNITS,
                unit_s: UNIT_S,
                unit_name: "test units",
                unit_parameter: "unit",
            })
        }
        fn do_step(&mut self, r: &StepRequest, _log: &mut dyn Log) -> ModelResult<StepOutcome> {
            self.steps += 1;
            self.requests.push((r.time, r.step_size, r.step_index));
            Ok(StepOutcome { warning: false, terminate: self.steps == TERMINATE_AT })
        }
    }

    fn logger(table: &ModelTable<Files>) -> Logger {
        Logger::new(None, std::ptr::null_mut(), "t", Categories::new(&table.info), false)
    }

    fn instantiate(location: Option<&str>) -> Option<Box<Instance<Files>>> {
        let table = ModelTable::<Files>::of().unwrap();
        let log = logger(&table);
        let guid = table.guid.clone();
        let request = InstantiateRequest {
            instance_name: "t",
            fmu_type: Some(crate::fsm::Interface::CoSimulation),
            guid: Some(&guid),
            resource_location: location,
        };
        Instance::instantiate(table, log, &request)
    }

    fn temp_dir(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("fmi-export-test-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn a_model_that_needs_resources_needs_a_folder() {
        assert!(instantiate(None).is_none());
        assert!(instantiate(Some("http://example.org/r")).is_none());
        assert!(instantiate(Some("file:///no/such/folder/anywhere")).is_none());
        let dir = temp_dir("with space");
        let uri = format!("file://{}", dir.display()).replace(' ', "%20");
        let inst = instantiate(Some(&uri)).expect("folder exists");
        assert_eq!(inst.model.dir.as_deref(), Some(dir.as_path()));
        let short = format!("file:{}", dir.display()).replace(' ', "%20");
        assert!(instantiate(Some(&short)).is_some());
        std::fs::remove_dir(&dir).unwrap();
    }

    #[test]
    fn wrong_guid_and_model_exchange_are_refused() {
        let guid = ModelTable::<Files>::of().unwrap().guid;
        let dir = temp_dir("guid");
        let uri = format!("file://{}", dir.display());
        use crate::fsm::Interface::{CoSimulation, ModelExchange};
        let (cs, me) = (Some(CoSimulation), Some(ModelExchange));
        for (fmu_type, guid) in [(cs, "{other}"), (me, guid.as_str()), (None, guid.as_str())] {
            let table = ModelTable::<Files>::of().unwrap();
            let log = logger(&table);
            let request = InstantiateRequest {
                instance_name: "t",
                fmu_type,
                guid: Some(guid),
                resource_location: Some(&uri),
            };
            assert!(Instance::<Files>::instantiate(table, log, &request).is_none());
        }
        std::fs::remove_dir(&dir).unwrap();
    }

    #[test]
    fn a_step_beyond_the_model_limit_is_refused_before_the_model_runs() {
        let dir = temp_dir("limit");
        let mut inst = instantiate(Some(&format!("file://{}", dir.display()))).unwrap();
        assert_eq!(inst.enter_initialization_mode(), fmi2OK); // no stop time
        assert_eq!(inst.exit_initialization_mode(), fmi2OK);
        // 8 units of 0.25 s: 2 s is the longest step; the next double above it is refused,
        // and so are the importer's careless 1e9 s and 1e300 s.
        let above = f64::from_bits(2.0_f64.to_bits() + 1);
        for h in [above, 1e9, 1e300] {
            assert_eq!(inst.do_step(0.0, h), fmi2Error, "step of {h} s");
            assert_eq!(inst.layer.state, State::StepComplete, "a refusal, not an error");
            assert_eq!(inst.layer.clock.time(), 0.0);
            assert_eq!(inst.layer.clock.steps(), 0);
        }
        assert!(inst.model.requests.is_empty(), "refused steps reach no model");
        // Still usable: the longest step, then a short one.
        assert_eq!(inst.do_step(0.0, 2.0), fmi2OK);
        assert_eq!(inst.do_step(2.0, 0.1), fmi2OK);
        assert_eq!(inst.model.requests, vec![(0.0, 2.0, 0), (2.0, 0.1, 1)]);
        std::fs::remove_dir(&dir).unwrap();
    }

    #[test]
    fn the_step_work_refusal_names_step_unit_and_limit() {
        let work = |step_size: f64| StepWork {
            units: step_size / UNIT_S,
            max_units: MAX_UNITS,
            unit_s: UNIT_S,
            unit_name: "test units",
            unit_parameter: "unit",
        };
        let message = step_work_refusal(0.0, 1e9, &work(1e9));
        for part in [
            "1000000000 s",
            "4e9 test units of 0.25 s (unit)",
            "more than the 8 ",
            "longest step is 2 s",
            "stepComplete",
        ] {
            assert!(message.contains(part), "{part:?} not in {message:?}");
        }
        let message = step_work_refusal(0.0, 1e300, &work(1e300));
        assert!(message.contains("step of 1e300 s"), "{message}");
    }

    #[test]
    fn step_arguments_are_checked_and_the_model_gets_the_fmu_time() {
        let dir = temp_dir("steps");
        let mut inst = instantiate(Some(&format!("file://{}", dir.display()))).unwrap();
        assert_eq!(inst.setup_experiment(None, 2.0, Some(3.0)), fmi2OK);
        assert_eq!(inst.enter_initialization_mode(), fmi2OK);
        assert_eq!(inst.exit_initialization_mode(), fmi2OK);
        let h = 0.25;
        assert_eq!(inst.do_step(2.0, 0.0), fmi2Error);
        assert_eq!(inst.do_step(2.0 + h / 2.0, h), fmi2Error);
        assert_eq!(inst.do_step(2.0, 1.5), fmi2Error); // past stop time 3 s
        assert_eq!(inst.layer.state, State::StepComplete);
        assert!(inst.model.requests.is_empty(), "refused steps reach no model");
        // The importer's time within tolerance: the model sees the FMU's own time.
        assert_eq!(inst.do_step(2.0 + 1e-9 * h, h), fmi2OK);
        assert_eq!(inst.model.requests[0], (2.0, h, 0));
        for i in 1..4 {
            assert_eq!(inst.do_step(2.0 + f64::from(i) * h, h), fmi2OK);
        }
        assert_eq!(inst.model.requests[3], (2.75, h, 3));
        // At the stop time now: one more step would end at 3.25 s, past it.
        assert_eq!(inst.do_step(3.0, h), fmi2Error);
        assert_eq!(inst.layer.clock.time(), 3.0);
        std::fs::remove_dir(&dir).unwrap();
    }

    #[test]
    fn terminate_request_is_discard_and_step_failed() {
        let dir = temp_dir("terminate");
        let mut inst = instantiate(Some(&format!("file://{}", dir.display()))).unwrap();
        assert_eq!(inst.enter_initialization_mode(), fmi2OK);
        assert_eq!(inst.exit_initialization_mode(), fmi2OK);
        for i in 0..TERMINATE_AT - 1 {
            assert_eq!(inst.do_step(i as f64 * 0.1, 0.1), fmi2OK);
        }
        assert_eq!(inst.do_step(0.4, 0.1), fmi2Discard);
        assert_eq!(inst.layer.state, State::StepFailed);
        assert!(inst.layer.terminate_requested);
        assert!((inst.layer.clock.time() - 0.5).abs() < 1e-15);
        std::fs::remove_dir(&dir).unwrap();
    }
}

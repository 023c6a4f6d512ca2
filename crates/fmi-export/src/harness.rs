//! A model driven through the export layer from Rust, without the C ABI: the same state
//! machine, value checks and logging as an importer gets, addressed by variable name. For the
//! tests of a model crate (`docs/exporter.md`, "Testing a model").
//!
//! Every call is checked against the state table first ([`crate::fsm::allowed`]), as the
//! shims check it: a call in the wrong state is fmi2Error with the shims' message, and the
//! instance is not touched.

use std::path::Path;

use fmi2::{fmi2Error, fmi2OK, fmi2Status};
use fmu_model::{FmuModel, ValueReference};

use crate::fmu_state;
use crate::fsm::{self, Function, State};
use crate::instance::{Instance, InstantiateRequest};
use crate::logging::{Categories, Logger, Record, Recorder};
use crate::table::ModelTable;
use crate::values;

/// Why the harness has no instance: the layer refused fmi2Instantiate, or the declaration.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("fmi2Instantiate refused: {0}")]
pub struct Refused(pub String);

/// One instance of `M`, with every message it logged.
pub struct Harness<M: FmuModel> {
    instance: Box<Instance<M>>,
    records: Recorder,
}

impl<M: FmuModel> Harness<M> {
    /// fmi2Instantiate of a Co-Simulation instance with the model's own GUID and no
    /// resources folder.
    pub fn new() -> Result<Self, Refused> {
        Self::instantiate(None)
    }

    /// The same with `resources` as the FMU's resources folder.
    pub fn with_resources(resources: &Path) -> Result<Self, Refused> {
        Self::instantiate(Some(fmi_schema::uri::file_uri(resources)))
    }

    /// The same with any `fmuResourceLocation` an importer might pass (NULL, another
    /// scheme, a missing folder), for the tests of what the model says about it.
    pub fn with_resource_location(location: Option<&str>) -> Result<Self, Refused> {
        Self::instantiate(location.map(str::to_string))
    }

    fn instantiate(resource_location: Option<String>) -> Result<Self, Refused> {
        let table = ModelTable::<M>::of().map_err(Refused)?;
        let records = Recorder::default();
        let categories = Categories::new(&table.info);
        let log = Logger::new(None, std::ptr::null_mut(), "harness", categories, true)
            .recording(records.clone());
        let guid = table.guid.clone();
        let request = InstantiateRequest {
            instance_name: "harness",
            fmu_type: Some(crate::fsm::Interface::CoSimulation),
            guid: Some(&guid),
            resource_location: resource_location.as_deref(),
        };
        match Instance::instantiate(table, log, &request) {
            Some(instance) => Ok(Harness { instance, records }),
            None => Err(Refused(Self::last(&records))),
        }
    }

    fn last(records: &Recorder) -> String {
        let records = records.lock().map(|r| r.clone()).unwrap_or_default();
        records.last().map_or_else(|| "(no message)".into(), |r| r.message.clone())
    }

    /// The value reference of a declared variable; panics on a name that is not declared
    /// (a bug of the test).
    pub fn vr(&self, name: &str) -> ValueReference {
        self.instance
            .table
            .entries
            .iter()
            .find(|e| e.name() == name)
            .unwrap_or_else(|| panic!("no variable {name:?}"))
            .variable
            .value_reference
    }

    /// The layer's instance (for FMU states and the state machine).
    pub fn instance(&mut self) -> &mut Instance<M> {
        &mut self.instance
    }

    pub fn model(&self) -> &M {
        &self.instance.model
    }

    /// Every message logged so far.
    pub fn records(&self) -> Vec<Record> {
        self.records.lock().map(|r| r.clone()).unwrap_or_default()
    }

    /// The last message logged, for the message of a failed call.
    pub fn last_message(&self) -> String {
        Self::last(&self.records)
    }

    /// Runs `body` if `function` may be called in the instance's state, as the shims do;
    /// otherwise fmi2Error with the shims' message.
    fn call(
        &mut self,
        function: Function,
        body: impl FnOnce(&mut Instance<M>) -> fmi2Status,
    ) -> fmi2Status {
        let state = self.instance.layer.state;
        if !fsm::allowed(function, state) {
            self.instance.log.error(&fsm::wrong_state_message(function, state));
            return fmi2Error;
        }
        body(&mut self.instance)
    }

    pub fn set_real(&mut self, name: &str, value: f64) -> fmi2Status {
        let vr = self.vr(name);
        self.call(Function::SetReal, |i| values::set_real(i, &[vr], &[value]))
    }

    pub fn set_integer(&mut self, name: &str, value: i32) -> fmi2Status {
        let vr = self.vr(name);
        self.call(Function::SetInteger, |i| values::set_integer(i, &[vr], &[value]))
    }

    pub fn set_boolean(&mut self, name: &str, value: bool) -> fmi2Status {
        let vr = self.vr(name);
        self.call(Function::SetBoolean, |i| values::set_boolean(i, &[vr], &[value.into()]))
    }

    pub fn set_string(&mut self, name: &str, value: &str) -> fmi2Status {
        let vr = self.vr(name);
        self.call(Function::SetString, |i| {
            values::set_string(i, &[vr], &[values::StringArg::Text(value)])
        })
    }

    /// A Real variable's value; panics when the layer refuses (with its message).
    pub fn real(&mut self, name: &str) -> f64 {
        let mut value = [0.0];
        let vr = self.vr(name);
        let status = self.get_reals(&[vr], &mut value);
        assert_eq!(status, fmi2OK, "fmi2GetReal({name}): {}", self.last_message());
        value[0]
    }

    pub fn integer(&mut self, name: &str) -> i32 {
        let mut value = [0];
        let vr = self.vr(name);
        let status = self.call(Function::GetInteger, |i| values::get_integer(i, &[vr], &mut value));
        assert_eq!(status, fmi2OK, "fmi2GetInteger({name}): {}", self.last_message());
        value[0]
    }

    pub fn boolean(&mut self, name: &str) -> bool {
        let mut value = [0];
        let vr = self.vr(name);
        let status = self.get_booleans(&[vr], &mut value);
        assert_eq!(status, fmi2OK, "fmi2GetBoolean({name}): {}", self.last_message());
        value[0] != 0
    }

    /// fmi2GetReal by value reference, as an importer calls it (for references the model
    /// may not have).
    pub fn get_reals(&mut self, vrs: &[ValueReference], out: &mut [f64]) -> fmi2Status {
        self.call(Function::GetReal, |i| values::get_real(i, vrs, out))
    }

    /// fmi2SetReal by value reference.
    pub fn set_reals(&mut self, vrs: &[ValueReference], reals: &[f64]) -> fmi2Status {
        self.call(Function::SetReal, |i| values::set_real(i, vrs, reals))
    }

    /// fmi2GetBoolean by value reference.
    pub fn get_booleans(
        &mut self,
        vrs: &[ValueReference],
        out: &mut [fmi2::fmi2Boolean],
    ) -> fmi2Status {
        self.call(Function::GetBoolean, |i| values::get_boolean(i, vrs, out))
    }

    /// fmi2SetupExperiment(start, stop), fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self, start_s: f64, stop_s: Option<f64>) -> fmi2Status {
        let status =
            self.call(Function::SetupExperiment, |i| i.setup_experiment(None, start_s, stop_s));
        if status != fmi2OK {
            return status;
        }
        self.call(Function::EnterInitializationMode, |i| i.enter_initialization_mode())
    }

    pub fn exit_initialization(&mut self) -> fmi2Status {
        self.call(Function::ExitInitializationMode, |i| i.exit_initialization_mode())
    }

    /// fmi2Reset: back to the state right after fmi2Instantiate.
    pub fn reset(&mut self) -> fmi2Status {
        self.call(Function::Reset, |i| i.reset())
    }

    /// Both, from `start_s` with no stop time; panics on a refusal.
    pub fn initialize(&mut self, start_s: f64) {
        let status = self.enter_initialization(start_s, None);
        assert_eq!(status, fmi2OK, "{}", self.last_message());
        let status = self.exit_initialization();
        assert_eq!(status, fmi2OK, "{}", self.last_message());
    }

    pub fn do_step(&mut self, time_s: f64, step_s: f64) -> fmi2Status {
        self.call(Function::DoStep, |i| i.do_step(time_s, step_s))
    }

    /// fmi2GetFMUstate then fmi2SerializeFMUstate: the bytes an importer would keep.
    pub fn serialize_state(&mut self) -> Vec<u8> {
        let state = self.instance.snapshot();
        fmu_state::serialize(&self.instance.table.guid, &state)
            .expect("the model's state serializes")
    }

    /// fmi2DeSerializeFMUstate then fmi2SetFMUstate: the instance continues from `bytes`.
    pub fn restore_state(&mut self, bytes: &[u8]) -> fmi2Status {
        let inst = &mut self.instance;
        match fmu_state::deserialize::<M>(bytes, &inst.table.guid) {
            Ok(state) => {
                inst.restore(state);
                fmi2OK
            }
            Err(e) => inst.refuse(&format!("fmi2DeSerializeFMUstate: {e}")),
        }
    }

    /// A step the layer must refuse as an argument error: fmi2Error, the instance still in
    /// stepComplete, its whole state (the layer's clock included) unchanged. The refusal's
    /// message.
    pub fn assert_step_refused(&mut self, time_s: f64, step_s: f64) -> String {
        let before = self.serialize_state();
        assert_eq!(self.do_step(time_s, step_s), fmi2Error, "a step of {step_s:e} s is refused");
        assert_eq!(self.instance.layer.state, State::StepComplete, "a refusal, not an error");
        assert!(
            self.serialize_state() == before,
            "a refused step of {step_s:e} s changed the state"
        );
        self.last_message()
    }

    /// [`Harness::assert_step_refused`], and the refusal's message has each of `parts`.
    pub fn assert_step_refused_naming(&mut self, time_s: f64, step_s: f64, parts: &[String]) {
        let message = self.assert_step_refused(time_s, step_s);
        for part in parts {
            assert!(message.contains(part), "{part:?} not in {message:?}");
        }
    }

    /// Steps beyond the model's step work refused at once and without a trace: each step of
    /// `too_long` from `time_s` is refused (see [`Harness::assert_step_refused`]) in well under a
    /// second, and the step of `step_s` from `time_s` that follows ends in the same state, bit
    /// for bit, as in `twin`, an instance brought to `time_s` the same way but never refused.
    pub fn assert_refusals_leave_no_trace(
        &mut self,
        twin: &mut Harness<M>,
        time_s: f64,
        step_s: f64,
        too_long: &[f64],
    ) {
        for &size in too_long {
            let started = std::time::Instant::now();
            self.assert_step_refused(time_s, size);
            let elapsed = started.elapsed().as_secs_f64();
            assert!(elapsed < 1.0, "the refusal of {size:e} s took {elapsed} s");
        }
        assert_eq!(self.do_step(time_s, step_s), fmi2OK, "{}", self.last_message());
        assert_eq!(twin.do_step(time_s, step_s), fmi2OK, "{}", twin.last_message());
        assert!(self.serialize_state() == twin.serialize_state(), "the refusals left a trace");
    }

    /// What the model says a step of `step_s` from the FMU's time would cost.
    pub fn step_work(&self, step_s: f64) -> Option<fmu_model::StepWork> {
        let clock = self.instance.layer.clock;
        let request = fmu_model::StepRequest {
            time: clock.time(),
            step_size: step_s,
            step_index: clock.steps(),
        };
        self.instance.model.step_work(&request)
    }
}

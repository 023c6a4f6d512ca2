//! What a model implements to become an FMU: its interface ([`Interface`]: identity and
//! variables) and its behaviour ([`FmuModel`]: instantiation, initialization, steps), and
//! what the export layer hands it.

use std::path::PathBuf;

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::declare::Declarations;
use crate::info::ModelInfo;

/// How bad a model's refusal is, as an FMI status.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// fmi2Error: the call failed. A value call (fmi2Set*) acts as if it had not been made
    /// and the instance stays usable; any other call moves the instance to the FMI error
    /// state, from which fmi2Reset, fmi2SetFMUstate or fmi2FreeInstance lead on.
    Error,
    /// fmi2Fatal: the instance can not be used any more.
    Fatal,
}

/// A model's refusal: a status and the message that reaches the importer's logger.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct ModelError {
    pub severity: Severity,
    pub message: String,
}

impl ModelError {
    pub fn error(message: impl Into<String>) -> Self {
        ModelError { severity: Severity::Error, message: message.into() }
    }

    pub fn fatal(message: impl Into<String>) -> Self {
        ModelError { severity: Severity::Fatal, message: message.into() }
    }
}

pub type ModelResult<T> = Result<T, ModelError>;

/// Where a model's messages go: the importer's logger callback, filtered by the log
/// categories the importer enabled. Categories are those of [`ModelInfo::log_categories`] or
/// the standard ones the export layer declares ([`STANDARD_LOG_CATEGORIES`]).
pub trait Log {
    /// An fmi2OK message (progress, events), category chosen by the model.
    fn info(&mut self, category: &str, message: &str);
    /// An fmi2Warning message: the call still returns its own status unless the model says
    /// otherwise with [`StepOutcome::warning`].
    fn warning(&mut self, category: &str, message: &str);
    /// Whether messages of this category would be delivered: check before formatting.
    fn enabled(&self, category: &str) -> bool;
}

/// The experiment as set up by fmi2SetupExperiment (spec 2.1.6).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

/// What fmi2Instantiate tells the model.
#[derive(Clone, Debug, PartialEq)]
pub struct InstantiationContext {
    pub instance_name: String,
    /// The FMU's `resources/` folder when the importer passed a `file://` URI of a folder
    /// that exists; otherwise why there is none (NULL, another scheme, a missing folder), so
    /// that a model that needs a file can say so.
    pub resource_dir: Result<PathBuf, String>,
}

/// What fmi2DoStep asks for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepRequest {
    /// The communication point the step starts at, s (the FMU's own time, within tolerance of
    /// the importer's `currentCommunicationPoint`).
    pub time: f64,
    /// The communication step size, s (> 0).
    pub step_size: f64,
    /// The index of this step since initialization (0 for the first step).
    pub step_index: u64,
}

/// What a successful do_step reports.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepOutcome {
    /// Return fmi2Warning instead of fmi2OK (the model logged why).
    pub warning: bool,
    /// The model asks the importer to stop (fmi2Terminated status).
    pub terminate: bool,
}

impl StepOutcome {
    pub const OK: StepOutcome = StepOutcome { warning: false, terminate: false };
}

/// The work a communication step would cost a model whose work grows with the step size
/// ([`FmuModel::step_work`]): `units` units of work (internal integration steps, sample
/// instants) of `unit_s` seconds each, where at most `max_units` are allowed in one call. The
/// export layer refuses a step that needs more, before the model sees it (fmi2Error, the
/// instance stays in stepComplete), so that an importer's careless step (1e9 s with no stop
/// time) cannot hang the host: it must take shorter steps instead.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepWork {
    /// Units the step needs, counted exactly as the model's step will (a float: a careless
    /// step may need more than any integer holds).
    pub units: f64,
    /// Units allowed in one call.
    pub max_units: u64,
    /// Simulated time per unit, s.
    pub unit_s: f64,
    /// What a unit is, plural, for the refusal message, e.g. `"internal RK4 sub-steps"`.
    pub unit_name: &'static str,
    /// The parameter that sets `unit_s`, for the refusal message, e.g. `"internal_step"`.
    pub unit_parameter: &'static str,
}

impl StepWork {
    /// Whether the step is within the limit.
    pub fn allowed(&self) -> bool {
        self.units <= self.max_units as f64
    }

    /// The longest communication step of this much work per unit, s.
    pub fn max_step_size_s(&self) -> f64 {
        self.max_units as f64 * self.unit_s
    }
}

/// What a model declares (made by `#[derive(FmuInterface)]`, or written by hand for
/// variables that are not plain fields): its identity and its variables.
pub trait Interface: Sized + 'static {
    /// Identity, DefaultExperiment, log categories, documentation, resources. Called at every
    /// fmi2Instantiate: keep it cheap.
    fn info() -> ModelInfo;

    /// Every variable, with how to get and set it (see [`Declarations`]). Called at every
    /// fmi2Instantiate: keep it cheap.
    fn declare(declarations: &mut Declarations<Self>);

    /// The instance with every declared variable at its start value, when the declaration
    /// says them all (the derive does); `None` otherwise, and [`FmuModel::instantiate`] must
    /// be written.
    fn at_start() -> Option<Self> {
        None
    }
}

/// A Rust model that the export layer turns into an FMI 2.0 Co-Simulation FMU.
///
/// The export layer does the FMI bookkeeping before calling any of these: the state machine,
/// pointer checks, value references and types, what may be set in which state, NaN and
/// infinity, min/max (refused or, for saturating variables, clamped), the time and step size
/// of fmi2DoStep, panics, FMU states. A model only does its own physics and says no, with a
/// [`ModelError`], to what only it can judge.
///
/// `Clone` is fmi2GetFMUstate; `Serialize`/`Deserialize` is fmi2SerializeFMUstate. Both must
/// capture everything that determines future outputs, so that a restored instance continues
/// bit for bit.
pub trait FmuModel: Interface + Send + Clone + Serialize + DeserializeOwned {
    /// A fresh instance with every variable at its start value. The default is
    /// [`Interface::at_start`].
    fn instantiate(_context: &InstantiationContext) -> ModelResult<Self> {
        Self::at_start().ok_or_else(|| {
            ModelError::fatal(
                "the model declares no start state (Interface::at_start): it must implement \
                 FmuModel::instantiate",
            )
        })
    }

    /// fmi2Reset: back to the state right after instantiation.
    fn reset(&mut self, context: &InstantiationContext) -> ModelResult<()> {
        *self = Self::instantiate(context)?;
        Ok(())
    }

    /// Brings the output fields up to date with the state, inputs and parameters. The layer
    /// calls it before the first read of a variable (fmi2Get*, fmi3Get*) or of the FMU state
    /// after a change (instantiation, reset, an accepted fmi2Set* call, the end of
    /// initialization, a step, new continuous states, a restored FMU state), so that outputs
    /// are computed once per change, not once per read, and not at all for steps nobody
    /// reads. It must depend on the state, inputs and parameters only, and the model's other
    /// methods must not rely on the fields it writes.
    fn update_outputs(&mut self) {}

    /// fmi2EnterInitializationMode.
    fn enter_initialization(
        &mut self,
        _experiment: &Experiment,
        _log: &mut dyn Log,
    ) -> ModelResult<()> {
        Ok(())
    }

    /// fmi2ExitInitializationMode: check the parameters, compute the initial outputs.
    /// `context` is the instance's own (its resources folder, if any): a restored FMU state
    /// carries no paths of the instance that made it.
    fn exit_initialization(
        &mut self,
        _context: &InstantiationContext,
        _log: &mut dyn Log,
    ) -> ModelResult<()> {
        Ok(())
    }

    /// What a step of `step_size_s` would cost, if that grows with the step size (see
    /// [`StepWork`]); `None` (the default) for a model whose step costs the same whatever its
    /// size. Called by the layer before every [`FmuModel::do_step`]: keep it cheap.
    fn step_work(&self, _request: &StepRequest) -> Option<StepWork> {
        None
    }

    /// fmi2DoStep from `request.time` to `request.time + request.step_size`. On an error the
    /// model leaves its state as it was before the call (compute, check, then commit), so that
    /// outputs never turn non-finite; the layer moves the instance to the FMI error state,
    /// from which fmi2Reset or fmi2SetFMUstate bring it back.
    fn do_step(&mut self, request: &StepRequest, log: &mut dyn Log) -> ModelResult<StepOutcome>;

    // Model Exchange (docs/model-exchange.md). A model is Model Exchange as well as
    // Co-Simulation when its declaration has continuous states
    // ([`Declarations::continuous_states`]); the layer then calls these three with slices of
    // exactly that many elements, in the declared order. The defaults are for a model with
    // none, which the layer never calls them for.

    /// fmi2GetContinuousStates: the state vector x.
    fn continuous_states(&self, _x: &mut [f64]) {}

    /// fmi2SetContinuousStates: the integrator's x (finite, checked by the layer). The model
    /// keeps it as given (no projection: the integrator's x and the model's stay the same).
    fn set_continuous_states(&mut self, _x: &[f64]) {}

    /// fmi2GetDerivatives: dx/dt at the present state, inputs and parameters.
    fn derivatives(&self, _dx: &mut [f64]) {}
}

/// The log categories the export layer itself uses, declared in every modelDescription.xml
/// before the model's own (name, description).
pub const STANDARD_LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Progress and events of the model (initialization, sample instants)"),
    ("logStatusWarning", "Why a call returned fmi2Warning (clamped inputs, slow sampling)"),
    ("logStatusError", "Why a call returned fmi2Error (bad arguments or values, wrong state)"),
    ("logStatusFatal", "Why a call returned fmi2Fatal (a bug in the model: a caught panic)"),
    ("logCalls", "Every FMI call with its arguments"),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_work_is_allowed_up_to_the_maximum() {
        let work = |units| StepWork {
            units,
            max_units: 8,
            unit_s: 0.25,
            unit_name: "sub-steps",
            unit_parameter: "h",
        };
        // 8 units of 0.25 s: exactly 2 s (both factors are exact in binary).
        assert_eq!(work(8.0).max_step_size_s(), 2.0);
        assert!(work(8.0).allowed());
        assert!(!work(9.0).allowed());
        assert!(!work(f64::INFINITY).allowed());
        assert!(!work(1e300).allowed());
    }
}

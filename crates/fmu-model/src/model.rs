//! The trait a model implements to become an FMU, and what the export layer hands it.

use std::path::PathBuf;

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::variable::{ValueReference, Variable};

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
        ModelError {
            severity: Severity::Error,
            message: message.into(),
        }
    }

    pub fn fatal(message: impl Into<String>) -> Self {
        ModelError {
            severity: Severity::Fatal,
            message: message.into(),
        }
    }

    /// The export layer only passes declared value references of the right type, so a model
    /// that meets another one has a bug of its own: say which.
    pub fn unknown_value_reference(type_name: &str, vr: ValueReference) -> Self {
        ModelError::error(format!(
            "model has no {type_name} variable with value reference {vr}"
        ))
    }
}

pub type ModelResult<T> = Result<T, ModelError>;

/// Where a model's messages go: the importer's logger callback, filtered by the log
/// categories the importer enabled. Categories are those of [`ModelInfo::log_categories`] or
/// the standard ones the export layer declares (`logStatusWarning`, ...).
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
    /// The FMU's `resources/` folder when the importer passed a `file://` URI that exists;
    /// `None` otherwise (NULL, another scheme, or no resources folder).
    pub resource_dir: Option<PathBuf>,
}

/// What fmi2DoStep asks for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepRequest {
    /// The communication point the step starts at, s (the FMU's own time, within tolerance of
    /// the importer's `currentCommunicationPoint`).
    pub time: f64,
    /// The communication step size, s (> 0).
    pub step_size: f64,
    /// The index of this step since initialization (0 for the first step): lets a sampled
    /// model find its sample instants without accumulating floats.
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
    pub const OK: StepOutcome = StepOutcome {
        warning: false,
        terminate: false,
    };
}

/// The most work a model does in one fmi2DoStep: one unit of work (an internal integration
/// step, a sample instant) per `unit_s` seconds of simulated time, at most `max_units` of them
/// per call. The export layer refuses a longer communication step before the model sees it
/// (fmi2Error, the instance stays in stepComplete), so that an importer's careless step
/// (1e9 s with no stop time) cannot hang the host: it must take shorter steps instead.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepLimit {
    /// Simulated time per unit of work, s (> 0).
    pub unit_s: f64,
    /// Units of work allowed in one call.
    pub max_units: u64,
    /// What a unit is, plural, for the refusal message, e.g. `"internal RK4 sub-steps"`.
    pub unit_name: &'static str,
    /// The parameter that sets `unit_s`, for the refusal message, e.g. `"internal_step"`.
    pub unit_parameter: &'static str,
}

impl StepLimit {
    /// The longest communication step accepted, s: `max_units * unit_s`.
    pub fn max_step_size_s(&self) -> f64 {
        self.max_units as f64 * self.unit_s
    }

    /// Whether a communication step of `step_size_s` is within the limit.
    pub fn allows(&self, step_size_s: f64) -> bool {
        step_size_s <= self.max_step_size_s()
    }
}

/// The model's description for modelDescription.xml and the FMU's documentation.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    /// `modelName` and the name shown by tools, e.g. `"CiscreaAuv"`.
    pub model_name: &'static str,
    /// `modelIdentifier`: the name of the shared library and of the .fmu.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub copyright: &'static str,
    pub license: &'static str,
    /// DefaultExperiment.
    pub default_experiment: DefaultExperiment,
    /// LogCategories of the model's own (name, description); the export layer adds the
    /// standard ones.
    pub log_categories: &'static [(&'static str, &'static str)],
    /// Whether the model reads files from `resources/` (fmi2Instantiate then requires a
    /// `file://` resource location).
    pub needs_resources: bool,
    /// Files shipped in the FMU's `resources/` folder: (relative path, contents).
    pub resources: Vec<(String, Vec<u8>)>,
    /// The FMU's `documentation/index.md` body: equations, notes (the exporter appends the
    /// variable table).
    pub documentation: &'static str,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: Option<f64>,
    pub step_size: f64,
}

/// A Rust model that the export layer turns into an FMI 2.0 Co-Simulation FMU.
///
/// The export layer does the FMI bookkeeping before calling any of these: the state machine,
/// pointer checks, that a value reference is declared with the right type and may be set in
/// the current state, NaN and infinity, min/max (refused or, for saturating variables,
/// clamped), the time and step size of fmi2DoStep. A model only does its own physics and
/// says no, with a [`ModelError`], to what only it can judge.
///
/// `Clone` is fmi2GetFMUstate; `Serialize`/`Deserialize` is fmi2SerializeFMUstate. Both must
/// capture everything that determines future outputs, so that a restored instance continues
/// bit for bit.
pub trait FmuModel: Sized + Send + Clone + Serialize + DeserializeOwned + 'static {
    fn info() -> ModelInfo;

    /// Every variable, value references unique. The layer calls this (and [`FmuModel::info`])
    /// at every fmi2Instantiate and keeps the result in the instance: keep both cheap.
    fn variables() -> Vec<Variable>;

    /// A fresh instance with every variable at its start value.
    fn instantiate(context: &InstantiationContext) -> ModelResult<Self>;

    /// fmi2Reset: back to the state right after instantiation.
    fn reset(&mut self, context: &InstantiationContext) -> ModelResult<()> {
        *self = Self::instantiate(context)?;
        Ok(())
    }

    fn get_real(&self, vr: ValueReference) -> ModelResult<f64>;
    fn set_real(&mut self, vr: ValueReference, value: f64) -> ModelResult<()>;

    fn get_integer(&self, vr: ValueReference) -> ModelResult<i32> {
        Err(ModelError::unknown_value_reference("Integer", vr))
    }
    fn set_integer(&mut self, vr: ValueReference, _value: i32) -> ModelResult<()> {
        Err(ModelError::unknown_value_reference("Integer", vr))
    }
    fn get_boolean(&self, vr: ValueReference) -> ModelResult<bool> {
        Err(ModelError::unknown_value_reference("Boolean", vr))
    }
    fn set_boolean(&mut self, vr: ValueReference, _value: bool) -> ModelResult<()> {
        Err(ModelError::unknown_value_reference("Boolean", vr))
    }
    fn get_string(&self, vr: ValueReference) -> ModelResult<String> {
        Err(ModelError::unknown_value_reference("String", vr))
    }
    fn set_string(&mut self, vr: ValueReference, _value: &str) -> ModelResult<()> {
        Err(ModelError::unknown_value_reference("String", vr))
    }

    /// fmi2EnterInitializationMode.
    fn enter_initialization(
        &mut self,
        _experiment: &Experiment,
        _log: &mut dyn Log,
    ) -> ModelResult<()> {
        Ok(())
    }

    /// fmi2ExitInitializationMode: check the parameters, compute the initial outputs.
    fn exit_initialization(&mut self, log: &mut dyn Log) -> ModelResult<()>;

    /// The bound on the work of one fmi2DoStep, if the work grows with the step size (see
    /// [`StepLimit`]); `None` (the default) for a model whose step costs the same whatever its
    /// size. Called by the layer before every [`FmuModel::do_step`]: keep it cheap and
    /// allocation-free.
    fn step_limit(&self) -> Option<StepLimit> {
        None
    }

    /// fmi2DoStep from `request.time` to `request.time + request.step_size`. On an error the
    /// model leaves its state as it was before the call (compute, check, then commit), so that
    /// outputs never turn non-finite; the layer moves the instance to the FMI error state,
    /// from which fmi2Reset or fmi2SetFMUstate bring it back.
    fn do_step(&mut self, request: &StepRequest, log: &mut dyn Log) -> ModelResult<StepOutcome>;
}

/// The log categories the export layer itself uses, declared in every modelDescription.xml
/// before the model's own (name, description).
pub const STANDARD_LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "Progress and events of the model (initialization, sample instants)",
    ),
    (
        "logStatusWarning",
        "Why a call returned fmi2Warning (clamped inputs, slow sampling)",
    ),
    (
        "logStatusError",
        "Why a call returned fmi2Error (bad arguments or values, wrong state)",
    ),
    (
        "logStatusFatal",
        "Why a call returned fmi2Fatal (a bug in the model: a caught panic)",
    ),
    ("logCalls", "Every FMI call with its arguments"),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_limit_is_units_times_unit_size() {
        let limit = StepLimit {
            unit_s: 0.25,
            max_units: 8,
            unit_name: "sub-steps",
            unit_parameter: "h",
        };
        // 8 units of 0.25 s: exactly 2 s (both factors are exact in binary).
        assert_eq!(limit.max_step_size_s(), 2.0);
        assert!(limit.allows(2.0));
        assert!(limit.allows(1e-9));
        assert!(!limit.allows(2.0 + 4.0 * f64::EPSILON));
        assert!(!limit.allows(1e300));
    }
}

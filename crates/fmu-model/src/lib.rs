//! What a Rust model declares and implements to become an FMI 2.0 Co-Simulation FMU.
//!
//! Pure Rust, no FFI: the model side of the project's FMI layer. A model implements
//! [`FmuModel`] (its variables, get/set by value reference, initialization, do_step; the
//! state snapshot through `Clone` and serde); `fmi-export` turns it into the `fmi2*` C
//! functions and `fmu-exporter` into modelDescription.xml and a `.fmu`.
#![deny(unsafe_code)]

pub mod guid;
pub mod model;
pub mod rules;
pub mod units;
pub mod variable;

pub use guid::interface_guid;
pub use model::{
    DefaultExperiment, Experiment, FmuModel, InstantiationContext, Log, ModelError, ModelInfo,
    ModelResult, STANDARD_LOG_CATEGORIES, Severity, StepLimit, StepOutcome, StepRequest,
};
pub use variable::{
    Causality, Initial, RealAttributes, ValueReference, Variability, Variable, VariableType,
};

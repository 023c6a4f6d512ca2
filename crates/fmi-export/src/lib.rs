//! The FMI 2.0 Co-Simulation export layer: turns a safe [`fmu_model::FmuModel`] into the
//! `fmi2*` C functions of an FMU's shared library.
//!
//! An FMU crate (`crate-type = ["cdylib", "rlib"]`, built with `panic = "unwind"`, the
//! default) says
//!
//! ```ignore
//! #![deny(unsafe_code)]
//! fmi_export::export_fmu!(MyModel);
//! ```
//!
//! and gets the 34 functions of the common and Co-Simulation API (spec 2.1 and 4.2), no
//! Model Exchange function. The layer does the FMI bookkeeping so that models don't:
//!
//! - [`fsm`]: the state machine of spec 4.2.4 as one table, checked at every entry;
//! - [`shims`]: pointer checks, `catch_unwind` (a panic is fmi2Fatal, never an abort);
//! - [`values`]: value references, types, causality per state, NaN, ranges, clamping;
//! - [`clock`]: the drift-free FMU time and the tolerance on `currentCommunicationPoint`;
//! - [`fmu_state`]: FMU states and their serialized form;
//! - [`saved_states`]: the FMU states an instance handed out (freed with it);
//! - [`table`]: the variables by value reference, what may be set when, the GUID;
//! - [`logging`]: the logger callback and the log categories;
//! - [`resource_uri`]: the `file:` URI of the resources folder;
//! - [`status`]: fmi2Get*Status and the functions the capability flags rule out.
//!
//! Only [`shims`], [`ffi`], [`saved_states`] and the logger call in [`logging`] use `unsafe`; every other
//! module is safe Rust. The layer keeps no process-wide state at all: each instance builds and
//! owns its variable table, GUID and log categories ([`table`], [`logging`]) in
//! fmi2Instantiate, and fmi2FreeInstance releases them, FMU states the importer did not free
//! included, so nothing outlives the instances when an importer dlcloses the library.
//!
//! The capability flags this layer implements, for the modelDescription.xml writer:
//! [`CAPABILITIES`].
#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]

pub mod clock;
mod export_macro;
#[allow(unsafe_code)]
pub mod ffi;
pub mod fmu_state;
pub mod fsm;
pub mod instance;
#[allow(unsafe_code)]
pub mod logging;
pub mod resource_uri;
#[allow(unsafe_code)]
pub mod saved_states;
#[allow(unsafe_code)]
pub mod shims;
pub mod status;
pub mod table;
pub mod values;

pub use export_macro::EXPORTED_FUNCTIONS;
/// The bindings, re-exported for `export_fmu!`.
pub use fmi2;

/// The `<CoSimulation>` attributes of modelDescription.xml (spec 4.3.1) that this layer's
/// behaviour implies; the exporter writes these.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// What this layer does: see [`Capabilities`].
pub const CAPABILITIES: Capabilities = Capabilities {
    needs_execution_tool: false,
    can_handle_variable_communication_step_size: true,
    can_interpolate_inputs: false,
    max_output_derivative_order: 0,
    can_run_asynchronuously: false,
    can_be_instantiated_only_once_per_process: false,
    can_not_use_memory_management_functions: true,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: false,
};

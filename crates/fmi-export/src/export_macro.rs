//! `export_fmu!`: the exported C functions of an FMU crate.

/// Exports the FMI 2.0 Co-Simulation API (the common functions of spec 2.1 and the
/// Co-Simulation functions of 4.2; no Model Exchange function) for a model type:
///
/// ```ignore
/// fmi_export::export_fmu!(FirstOrder);
/// ```
///
/// Expands to a module `__fmi2_exports` (with `#[allow(unsafe_code)]`, so that the FMU crate
/// itself can `#![deny(unsafe_code)]`) of `#[unsafe(no_mangle)] pub unsafe extern "C" fn
/// fmi2Xxx`, each forwarding to [`crate::shims`], and checks at compile time that each has
/// exactly the type `fmi2XxxTYPE` of our header `include/fmi2.h`. Invoke it once per crate
/// (the symbols are global), at the crate root.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        #[doc(hidden)]
        type __FmiExportModel = $model;

        /// The FMI 2.0 Co-Simulation functions of this FMU, made by `fmi_export::export_fmu!`.
        /// See `fmi_export::shims` for what each does and for the safety contract (the FMI
        /// caller's obligations).
        #[doc(hidden)]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub mod __fmi2_exports {
            use super::__FmiExportModel as M;
            use ::std::os::raw::c_char;
            use $crate::fmi2 as f;
            use $crate::shims as s;

            $crate::__fmi2_export! {
                fmi2GetTypesPlatform: f::fmi2GetTypesPlatformTYPE;
                () -> *const c_char => s::get_types_platform()
            }
            $crate::__fmi2_export! {
                fmi2GetVersion: f::fmi2GetVersionTYPE;
                () -> *const c_char => s::get_version()
            }
            $crate::__fmi2_export! {
                fmi2SetDebugLogging: f::fmi2SetDebugLoggingTYPE;
                (c: f::fmi2Component, logging_on: f::fmi2Boolean, n: usize,
                 categories: *const f::fmi2String) -> f::fmi2Status
                => s::set_debug_logging::<M>(c, logging_on, n, categories)
            }
            $crate::__fmi2_export! {
                fmi2Instantiate: f::fmi2InstantiateTYPE;
                (instance_name: f::fmi2String, fmu_type: f::fmi2Type, guid: f::fmi2String,
                 resource_location: f::fmi2String,
                 functions: *const f::fmi2CallbackFunctions, visible: f::fmi2Boolean,
                 logging_on: f::fmi2Boolean) -> f::fmi2Component
                => s::instantiate::<M>(instance_name, fmu_type, guid, resource_location,
                                       functions, visible, logging_on)
            }
            $crate::__fmi2_export! {
                fmi2FreeInstance: f::fmi2FreeInstanceTYPE;
                (c: f::fmi2Component) -> () => s::free_instance::<M>(c)
            }
            $crate::__fmi2_export! {
                fmi2SetupExperiment: f::fmi2SetupExperimentTYPE;
                (c: f::fmi2Component, tolerance_defined: f::fmi2Boolean, tolerance: f::fmi2Real,
                 start_time: f::fmi2Real, stop_time_defined: f::fmi2Boolean,
                 stop_time: f::fmi2Real) -> f::fmi2Status
                => s::setup_experiment::<M>(c, tolerance_defined, tolerance, start_time,
                                            stop_time_defined, stop_time)
            }
            $crate::__fmi2_export! {
                fmi2EnterInitializationMode: f::fmi2EnterInitializationModeTYPE;
                (c: f::fmi2Component) -> f::fmi2Status => s::enter_initialization_mode::<M>(c)
            }
            $crate::__fmi2_export! {
                fmi2ExitInitializationMode: f::fmi2ExitInitializationModeTYPE;
                (c: f::fmi2Component) -> f::fmi2Status => s::exit_initialization_mode::<M>(c)
            }
            $crate::__fmi2_export! {
                fmi2Terminate: f::fmi2TerminateTYPE;
                (c: f::fmi2Component) -> f::fmi2Status => s::terminate::<M>(c)
            }
            $crate::__fmi2_export! {
                fmi2Reset: f::fmi2ResetTYPE;
                (c: f::fmi2Component) -> f::fmi2Status => s::reset::<M>(c)
            }
            $crate::__fmi2_export! {
                fmi2GetReal: f::fmi2GetRealTYPE;
                (c: f::fmi2Component, vr: *const f::fmi2ValueReference, nvr: usize,
                 value: *mut f::fmi2Real) -> f::fmi2Status
                => s::get_real::<M>(c, vr, nvr, value)
            }
            $crate::__fmi2_export! {
                fmi2GetInteger: f::fmi2GetIntegerTYPE;
                (c: f::fmi2Component, vr: *const f::fmi2ValueReference, nvr: usize,
                 value: *mut f::fmi2Integer) -> f::fmi2Status
                => s::get_integer::<M>(c, vr, nvr, value)
            }
            $crate::__fmi2_export! {
                fmi2GetBoolean: f::fmi2GetBooleanTYPE;
                (c: f::fmi2Component, vr: *const f::fmi2ValueReference, nvr: usize,
                 value: *mut f::fmi2Boolean) -> f::fmi2Status
                => s::get_boolean::<M>(c, vr, nvr, value)
            }
            $crate::__fmi2_export! {
                fmi2GetString: f::fmi2GetStringTYPE;
                (c: f::fmi2Component, vr: *const f::fmi2ValueReference, nvr: usize,
                 value: *mut f::fmi2String) -> f::fmi2Status
                => s::get_string::<M>(c, vr, nvr, value)
            }
            $crate::__fmi2_export! {
                fmi2SetReal: f::fmi2SetRealTYPE;
                (c: f::fmi2Component, vr: *const f::fmi2ValueReference, nvr: usize,
                 value: *const f::fmi2Real) -> f::fmi2Status
                => s::set_real::<M>(c, vr, nvr, value)
            }
            $crate::__fmi2_export! {
                fmi2SetInteger: f::fmi2SetIntegerTYPE;
                (c: f::fmi2Component, vr: *const f::fmi2ValueReference, nvr: usize,
                 value: *const f::fmi2Integer) -> f::fmi2Status
                => s::set_integer::<M>(c, vr, nvr, value)
            }
            $crate::__fmi2_export! {
                fmi2SetBoolean: f::fmi2SetBooleanTYPE;
                (c: f::fmi2Component, vr: *const f::fmi2ValueReference, nvr: usize,
                 value: *const f::fmi2Boolean) -> f::fmi2Status
                => s::set_boolean::<M>(c, vr, nvr, value)
            }
            $crate::__fmi2_export! {
                fmi2SetString: f::fmi2SetStringTYPE;
                (c: f::fmi2Component, vr: *const f::fmi2ValueReference, nvr: usize,
                 value: *const f::fmi2String) -> f::fmi2Status
                => s::set_string::<M>(c, vr, nvr, value)
            }
            $crate::__fmi2_export! {
                fmi2GetFMUstate: f::fmi2GetFMUstateTYPE;
                (c: f::fmi2Component, state: *mut f::fmi2FMUstate) -> f::fmi2Status
                => s::get_fmu_state::<M>(c, state)
            }
            $crate::__fmi2_export! {
                fmi2SetFMUstate: f::fmi2SetFMUstateTYPE;
                (c: f::fmi2Component, state: f::fmi2FMUstate) -> f::fmi2Status
                => s::set_fmu_state::<M>(c, state)
            }
            $crate::__fmi2_export! {
                fmi2FreeFMUstate: f::fmi2FreeFMUstateTYPE;
                (c: f::fmi2Component, state: *mut f::fmi2FMUstate) -> f::fmi2Status
                => s::free_fmu_state::<M>(c, state)
            }
            $crate::__fmi2_export! {
                fmi2SerializedFMUstateSize: f::fmi2SerializedFMUstateSizeTYPE;
                (c: f::fmi2Component, state: f::fmi2FMUstate, size: *mut usize) -> f::fmi2Status
                => s::serialized_fmu_state_size::<M>(c, state, size)
            }
            $crate::__fmi2_export! {
                fmi2SerializeFMUstate: f::fmi2SerializeFMUstateTYPE;
                (c: f::fmi2Component, state: f::fmi2FMUstate, bytes: *mut f::fmi2Byte,
                 size: usize) -> f::fmi2Status
                => s::serialize_fmu_state::<M>(c, state, bytes, size)
            }
            $crate::__fmi2_export! {
                fmi2DeSerializeFMUstate: f::fmi2DeSerializeFMUstateTYPE;
                (c: f::fmi2Component, bytes: *const f::fmi2Byte, size: usize,
                 state: *mut f::fmi2FMUstate) -> f::fmi2Status
                => s::de_serialize_fmu_state::<M>(c, bytes, size, state)
            }
            $crate::__fmi2_export! {
                fmi2GetDirectionalDerivative: f::fmi2GetDirectionalDerivativeTYPE;
                (c: f::fmi2Component, unknown: *const f::fmi2ValueReference, n_unknown: usize,
                 known: *const f::fmi2ValueReference, n_known: usize,
                 dv_known: *const f::fmi2Real, dv_unknown: *mut f::fmi2Real) -> f::fmi2Status
                => s::get_directional_derivative::<M>(c, unknown, n_unknown, known, n_known,
                                                      dv_known, dv_unknown)
            }
            $crate::__fmi2_export! {
                fmi2SetRealInputDerivatives: f::fmi2SetRealInputDerivativesTYPE;
                (c: f::fmi2Component, vr: *const f::fmi2ValueReference, nvr: usize,
                 order: *const f::fmi2Integer, value: *const f::fmi2Real) -> f::fmi2Status
                => s::set_real_input_derivatives::<M>(c, vr, nvr, order, value)
            }
            $crate::__fmi2_export! {
                fmi2GetRealOutputDerivatives: f::fmi2GetRealOutputDerivativesTYPE;
                (c: f::fmi2Component, vr: *const f::fmi2ValueReference, nvr: usize,
                 order: *const f::fmi2Integer, value: *mut f::fmi2Real) -> f::fmi2Status
                => s::get_real_output_derivatives::<M>(c, vr, nvr, order, value)
            }
            $crate::__fmi2_export! {
                fmi2DoStep: f::fmi2DoStepTYPE;
                (c: f::fmi2Component, current_communication_point: f::fmi2Real,
                 communication_step_size: f::fmi2Real,
                 no_set_fmu_state_prior_to_current_point: f::fmi2Boolean) -> f::fmi2Status
                => s::do_step::<M>(c, current_communication_point, communication_step_size,
                                   no_set_fmu_state_prior_to_current_point)
            }
            $crate::__fmi2_export! {
                fmi2CancelStep: f::fmi2CancelStepTYPE;
                (c: f::fmi2Component) -> f::fmi2Status => s::cancel_step::<M>(c)
            }
            $crate::__fmi2_export! {
                fmi2GetStatus: f::fmi2GetStatusTYPE;
                (c: f::fmi2Component, kind: f::fmi2StatusKind, value: *mut f::fmi2Status)
                    -> f::fmi2Status
                => s::get_status::<M>(c, kind, value)
            }
            $crate::__fmi2_export! {
                fmi2GetRealStatus: f::fmi2GetRealStatusTYPE;
                (c: f::fmi2Component, kind: f::fmi2StatusKind, value: *mut f::fmi2Real)
                    -> f::fmi2Status
                => s::get_real_status::<M>(c, kind, value)
            }
            $crate::__fmi2_export! {
                fmi2GetIntegerStatus: f::fmi2GetIntegerStatusTYPE;
                (c: f::fmi2Component, kind: f::fmi2StatusKind, value: *mut f::fmi2Integer)
                    -> f::fmi2Status
                => s::get_integer_status::<M>(c, kind, value)
            }
            $crate::__fmi2_export! {
                fmi2GetBooleanStatus: f::fmi2GetBooleanStatusTYPE;
                (c: f::fmi2Component, kind: f::fmi2StatusKind, value: *mut f::fmi2Boolean)
                    -> f::fmi2Status
                => s::get_boolean_status::<M>(c, kind, value)
            }
            $crate::__fmi2_export! {
                fmi2GetStringStatus: f::fmi2GetStringStatusTYPE;
                (c: f::fmi2Component, kind: f::fmi2StatusKind, value: *mut f::fmi2String)
                    -> f::fmi2Status
                => s::get_string_status::<M>(c, kind, value)
            }
        }
    };
}

/// One exported function and its compile-time type check (used by [`export_fmu!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_export {
    ($name:ident : $type:ty; ($($arg:ident : $arg_ty:ty),* $(,)?) -> $ret:ty => $($body:tt)+) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($arg: $arg_ty),*) -> $ret {
            // SAFETY: the FMI caller's obligations are those of the shim (fmi_export::shims).
            #[allow(unused_unsafe)]
            unsafe { $($body)+ }
        }
        const _: $type = Some($name);
    };
}

/// The names of the exported functions, for tools that check a built library.
pub const EXPORTED_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

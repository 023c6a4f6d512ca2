//! `export_fmu!`: the exported C functions of an FMU crate, from one table.
//!
//! [`__fmi2_functions!`] is the table: every function of the FMI 2.0 API (the common
//! functions of spec 2.1, the Model Exchange functions of 3.2 and the Co-Simulation functions
//! of 4.2) once, with its arguments and its body. `export_fmu!` emits it as
//! `extern "C"` functions, each checked at compile time to have exactly the type
//! `fmi2XxxTYPE` of our header `include/fmi2.h`; [`crate::EXPORTED_FUNCTIONS`] is the list of
//! its names, emitted from the same table.

/// Exports the FMI 2.0 API (Co-Simulation, and Model Exchange for a model with continuous
/// states) for a model type:
///
/// ```ignore
/// fmi_export::export_fmu!(FirstOrder);
/// ```
///
/// Expands to a module `__fmi2_exports` (with `#[allow(unsafe_code)]`, so that the FMU crate
/// itself can `#![deny(unsafe_code)]`) of `#[unsafe(no_mangle)] pub unsafe extern "C" fn
/// fmi2Xxx`. Invoke it once per crate (the symbols are global), at the crate root. Built with
/// `--cfg fmu_describe` (as the packager does, to read the declaration), the library also
/// exports `fmu_model::describe::INTERFACE_SYMBOL`; shipped binaries are built without it.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        #[doc(hidden)]
        type __FmiExportModel = $model;

        /// The FMI 2.0 Co-Simulation functions of this FMU, made by `fmi_export::export_fmu!`.
        /// See `fmi_export::shims` for the safety contract (the FMI caller's obligations).
        #[doc(hidden)]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc, unexpected_cfgs)]
        pub mod __fmi2_exports {
            use super::__FmiExportModel as M;
            use ::std::os::raw::c_char;
            use $crate::fmi2 as f;
            use $crate::fsm::Function as F;
            use $crate::shims as s;
            use $crate::{status, values as v};

            $crate::__fmi2_functions!(__fmi2_emit_exports);

            /// The FMI 3.0 functions of the same model (`fmi_export::fmi3_api`).
            pub mod __fmi3_exports {
                use super::M;
                use ::std::os::raw::c_char;
                use $crate::fmi3_api::shims as t;
                use $crate::fmi3_bindings as f3;
                use $crate::fmu_model_base_type as B;
                use $crate::fsm::Function as F;
                use $crate::shims as s;

                use $crate::fmi3_api::model_exchange as me;

                $crate::__fmi3_functions!(__fmi3_emit_exports);
            }

            /// The model's declaration as JSON, for the packager (describe builds only).
            #[cfg(fmu_describe)]
            #[unsafe(no_mangle)]
            pub extern "C" fn fmu_export_interface_json() -> *const c_char {
                $crate::describe::interface_json::<M>()
            }
        }
    };
}

/// One exported function per table row, each with its compile-time type check.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_emit_exports {
    ($($name:ident : $type:ident ($($arg:ident : $arg_ty:ty),*) -> $ret:ty => $body:expr;)*) => {
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name($($arg: $arg_ty),*) -> $ret {
                // SAFETY: the FMI caller's obligations are those of the shims
                // (fmi_export::shims).
                #[allow(unused_unsafe)]
                unsafe { $body }
            }
            const _: f::$type = Some($name);
        )*
    };
}

/// The names of the table's functions.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_emit_names {
    ($($name:ident : $type:ident ($($arg:ident : $arg_ty:ty),*) -> $ret:ty => $body:expr;)*) => {
        [$(stringify!($name)),*]
    };
}

/// The table: `name: type (arguments) -> result => body;`. Bodies are written in the scope
/// of `export_fmu!`'s module: `M` the model, `f` the bindings, `s` the shims, `F` the
/// functions of the state table, `v` the value calls, `status` the status calls.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_functions {
    ($emit:ident) => { $crate::$emit! {
        fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE () -> *const c_char
            => s::get_types_platform();
        fmi2GetVersion: fmi2GetVersionTYPE () -> *const c_char
            => s::get_version();
        fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE (c: f::fmi2Component,
            logging_on: f::fmi2Boolean, n: usize, categories: *const f::fmi2String)
            -> f::fmi2Status
            => s::set_debug_logging::<M>(c, logging_on, n, categories);
        fmi2Instantiate: fmi2InstantiateTYPE (instance_name: f::fmi2String,
            fmu_type: f::fmi2Type, guid: f::fmi2String, resource_location: f::fmi2String,
            functions: *const f::fmi2CallbackFunctions, visible: f::fmi2Boolean,
            logging_on: f::fmi2Boolean) -> f::fmi2Component
            => s::instantiate::<M>(instance_name, fmu_type, guid, resource_location, functions,
                                   visible, logging_on);
        fmi2FreeInstance: fmi2FreeInstanceTYPE (c: f::fmi2Component) -> ()
            => s::free_instance::<M>(c);
        fmi2SetupExperiment: fmi2SetupExperimentTYPE (c: f::fmi2Component,
            tolerance_defined: f::fmi2Boolean, tolerance: f::fmi2Real, start_time: f::fmi2Real,
            stop_time_defined: f::fmi2Boolean, stop_time: f::fmi2Real) -> f::fmi2Status
            => s::call::<M>(c, F::SetupExperiment, |i| i.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start_time,
                (stop_time_defined != 0).then_some(stop_time)));
        fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE (c: f::fmi2Component)
            -> f::fmi2Status
            => s::call::<M>(c, F::EnterInitializationMode, |i| i.enter_initialization_mode());
        fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE (c: f::fmi2Component)
            -> f::fmi2Status
            => s::call::<M>(c, F::ExitInitializationMode, |i| i.exit_initialization_mode());
        fmi2Terminate: fmi2TerminateTYPE (c: f::fmi2Component) -> f::fmi2Status
            => s::call::<M>(c, F::Terminate, |i| i.terminate());
        fmi2Reset: fmi2ResetTYPE (c: f::fmi2Component) -> f::fmi2Status
            => s::call::<M>(c, F::Reset, |i| i.reset());
        fmi2GetReal: fmi2GetRealTYPE (c: f::fmi2Component, vr: *const f::fmi2ValueReference,
            nvr: usize, value: *mut f::fmi2Real) -> f::fmi2Status
            => s::get_values::<M, _>(c, F::GetReal, vr, nvr, value, v::get_real);
        fmi2GetInteger: fmi2GetIntegerTYPE (c: f::fmi2Component,
            vr: *const f::fmi2ValueReference, nvr: usize, value: *mut f::fmi2Integer)
            -> f::fmi2Status
            => s::get_values::<M, _>(c, F::GetInteger, vr, nvr, value, v::get_integer);
        fmi2GetBoolean: fmi2GetBooleanTYPE (c: f::fmi2Component,
            vr: *const f::fmi2ValueReference, nvr: usize, value: *mut f::fmi2Boolean)
            -> f::fmi2Status
            => s::get_values::<M, _>(c, F::GetBoolean, vr, nvr, value, v::get_boolean);
        fmi2GetString: fmi2GetStringTYPE (c: f::fmi2Component,
            vr: *const f::fmi2ValueReference, nvr: usize, value: *mut f::fmi2String)
            -> f::fmi2Status
            => s::get_values::<M, _>(c, F::GetString, vr, nvr, value, v::get_string);
        fmi2SetReal: fmi2SetRealTYPE (c: f::fmi2Component, vr: *const f::fmi2ValueReference,
            nvr: usize, value: *const f::fmi2Real) -> f::fmi2Status
            => s::set_values::<M, _>(c, F::SetReal, vr, nvr, value, v::set_real);
        fmi2SetInteger: fmi2SetIntegerTYPE (c: f::fmi2Component,
            vr: *const f::fmi2ValueReference, nvr: usize, value: *const f::fmi2Integer)
            -> f::fmi2Status
            => s::set_values::<M, _>(c, F::SetInteger, vr, nvr, value, v::set_integer);
        fmi2SetBoolean: fmi2SetBooleanTYPE (c: f::fmi2Component,
            vr: *const f::fmi2ValueReference, nvr: usize, value: *const f::fmi2Boolean)
            -> f::fmi2Status
            => s::set_values::<M, _>(c, F::SetBoolean, vr, nvr, value, v::set_boolean);
        fmi2SetString: fmi2SetStringTYPE (c: f::fmi2Component,
            vr: *const f::fmi2ValueReference, nvr: usize, value: *const f::fmi2String)
            -> f::fmi2Status
            => s::set_values::<M, _>(c, F::SetString, vr, nvr, value,
                |i, vrs, texts| s::set_strings(i, vrs, texts));
        fmi2GetFMUstate: fmi2GetFMUstateTYPE (c: f::fmi2Component,
            state: *mut f::fmi2FMUstate) -> f::fmi2Status
            => s::get_fmu_state::<M>(c, state);
        fmi2SetFMUstate: fmi2SetFMUstateTYPE (c: f::fmi2Component, state: f::fmi2FMUstate)
            -> f::fmi2Status
            => s::set_fmu_state::<M>(c, state);
        fmi2FreeFMUstate: fmi2FreeFMUstateTYPE (c: f::fmi2Component,
            state: *mut f::fmi2FMUstate) -> f::fmi2Status
            => s::free_fmu_state::<M>(c, state);
        fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE (c: f::fmi2Component,
            state: f::fmi2FMUstate, size: *mut usize) -> f::fmi2Status
            => s::serialized_fmu_state_size::<M>(c, state, size);
        fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE (c: f::fmi2Component,
            state: f::fmi2FMUstate, bytes: *mut f::fmi2Byte, size: usize) -> f::fmi2Status
            => s::serialize_fmu_state::<M>(c, state, bytes, size);
        fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE (c: f::fmi2Component,
            bytes: *const f::fmi2Byte, size: usize, state: *mut f::fmi2FMUstate)
            -> f::fmi2Status
            => s::de_serialize_fmu_state::<M>(c, bytes, size, state);
        fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE (c: f::fmi2Component,
            _unknown: *const f::fmi2ValueReference, _n_unknown: usize,
            _known: *const f::fmi2ValueReference, _n_known: usize,
            _dv_known: *const f::fmi2Real, _dv_unknown: *mut f::fmi2Real) -> f::fmi2Status
            => s::call::<M>(c, F::GetDirectionalDerivative,
                |i| status::get_directional_derivative(i));
        fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE (c: f::fmi2Component,
            _vr: *const f::fmi2ValueReference, _nvr: usize, _order: *const f::fmi2Integer,
            _value: *const f::fmi2Real) -> f::fmi2Status
            => s::call::<M>(c, F::SetRealInputDerivatives,
                |i| status::set_real_input_derivatives(i));
        fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE (c: f::fmi2Component,
            _vr: *const f::fmi2ValueReference, _nvr: usize, _order: *const f::fmi2Integer,
            _value: *mut f::fmi2Real) -> f::fmi2Status
            => s::call::<M>(c, F::GetRealOutputDerivatives,
                |i| status::get_real_output_derivatives(i));
        fmi2DoStep: fmi2DoStepTYPE (c: f::fmi2Component, current_communication_point: f::fmi2Real,
            communication_step_size: f::fmi2Real,
            _no_set_fmu_state_prior_to_current_point: f::fmi2Boolean) -> f::fmi2Status
            => s::call::<M>(c, F::DoStep,
                |i| i.do_step(current_communication_point, communication_step_size));
        fmi2EnterEventMode: fmi2EnterEventModeTYPE (c: f::fmi2Component) -> f::fmi2Status
            => s::call::<M>(c, F::EnterEventMode, |i| i.enter_event_mode());
        fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE (c: f::fmi2Component,
            event_info: *mut f::fmi2EventInfo) -> f::fmi2Status
            => s::status_out::<M, _>(c, F::NewDiscreteStates, event_info,
                |i, info| i.new_discrete_states(info));
        fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE (c: f::fmi2Component)
            -> f::fmi2Status
            => s::call::<M>(c, F::EnterContinuousTimeMode, |i| i.enter_continuous_time_mode());
        fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE (c: f::fmi2Component,
            _no_set_fmu_state_prior_to_current_point: f::fmi2Boolean,
            enter_event_mode: *mut f::fmi2Boolean, terminate_simulation: *mut f::fmi2Boolean)
            -> f::fmi2Status
            => s::completed_integrator_step::<M>(c, enter_event_mode, terminate_simulation);
        fmi2SetTime: fmi2SetTimeTYPE (c: f::fmi2Component, time: f::fmi2Real) -> f::fmi2Status
            => s::call::<M>(c, F::SetTime, |i| i.set_time(time));
        fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE (c: f::fmi2Component,
            x: *const f::fmi2Real, nx: usize) -> f::fmi2Status
            => s::vector_in::<M>(c, F::SetContinuousStates, "x[]", x, nx,
                |i, x| i.set_continuous_states(x));
        fmi2GetDerivatives: fmi2GetDerivativesTYPE (c: f::fmi2Component,
            derivatives: *mut f::fmi2Real, nx: usize) -> f::fmi2Status
            => s::vector_out::<M>(c, F::GetDerivatives, "derivatives[]", derivatives, nx,
                |i, dx| i.get_derivatives(dx));
        fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE (c: f::fmi2Component,
            indicators: *mut f::fmi2Real, ni: usize) -> f::fmi2Status
            => s::vector_out::<M>(c, F::GetEventIndicators, "eventIndicators[]", indicators, ni,
                |i, z| i.get_event_indicators(z));
        fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE (c: f::fmi2Component,
            x: *mut f::fmi2Real, nx: usize) -> f::fmi2Status
            => s::vector_out::<M>(c, F::GetContinuousStates, "x[]", x, nx,
                |i, x| i.get_continuous_states(x));
        fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE
            (c: f::fmi2Component, x_nominal: *mut f::fmi2Real, nx: usize) -> f::fmi2Status
            => s::vector_out::<M>(c, F::GetNominalsOfContinuousStates, "x_nominal[]",
                x_nominal, nx, |i, n| i.get_nominals(n));
        fmi2CancelStep: fmi2CancelStepTYPE (c: f::fmi2Component) -> f::fmi2Status
            => s::call::<M>(c, F::CancelStep, |i| status::cancel_step(i));
        fmi2GetStatus: fmi2GetStatusTYPE (c: f::fmi2Component, kind: f::fmi2StatusKind,
            value: *mut f::fmi2Status) -> f::fmi2Status
            => s::status_out::<M, _>(c, F::GetStatus, value, |i, _| status::get_status(i, kind));
        fmi2GetRealStatus: fmi2GetRealStatusTYPE (c: f::fmi2Component, kind: f::fmi2StatusKind,
            value: *mut f::fmi2Real) -> f::fmi2Status
            => s::status_out::<M, _>(c, F::GetRealStatus, value,
                |i, value| status::get_real_status(i, kind, value));
        fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE (c: f::fmi2Component,
            kind: f::fmi2StatusKind, value: *mut f::fmi2Integer) -> f::fmi2Status
            => s::status_out::<M, _>(c, F::GetIntegerStatus, value,
                |i, _| status::get_integer_status(i, kind));
        fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE (c: f::fmi2Component,
            kind: f::fmi2StatusKind, value: *mut f::fmi2Boolean) -> f::fmi2Status
            => s::status_out::<M, _>(c, F::GetBooleanStatus, value,
                |i, value| status::get_boolean_status(i, kind, value));
        fmi2GetStringStatus: fmi2GetStringStatusTYPE (c: f::fmi2Component,
            kind: f::fmi2StatusKind, value: *mut f::fmi2String) -> f::fmi2Status
            => s::status_out::<M, _>(c, F::GetStringStatus, value,
                |i, _| status::get_string_status(i, kind));
    } };
}

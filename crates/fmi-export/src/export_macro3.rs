//! The FMI 3.0 half of `export_fmu!`: every common function of FMI 3.0 (spec 2.2) and every
//! Co-Simulation function (spec 4.2) once, in one table ([`__fmi3_functions!`]), emitted as
//! `extern "C"` functions each checked at compile time against the type `fmi3XxxTYPE` of our
//! header `include/fmi3.h`, and the Model Exchange functions (spec 3.2, `me`: the FMI 3.0
//! Model Exchange shims, `fmi_export::fmi3_api::model_exchange`) for a model with continuous
//! states. The Scheduled Execution functions are exported too, since importers (fmpy) load
//! every function of the API, but refuse. Bodies are written in the
//! scope of `export_fmu!`'s module `__fmi3_exports`: `M` the model, `f3` the bindings, `t`
//! the FMI 3.0 shims (`fmi_export::fmi3_api::shims`), `s` the FMI 2.0 shims, `F` the rows of the
//! state table (`fmi_export::fsm::Function`), `B` the base types.

/// One exported function per table row, each with its compile-time type check.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_emit_exports {
    ($($name:ident : $type:ident ($($arg:ident : $arg_ty:ty),*) -> $ret:ty => $body:expr;)*) => {
        $(
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name($($arg: $arg_ty),*) -> $ret {
                // SAFETY: the FMI caller's obligations are those of the shims
                // (fmi_export::fmi3_api::shims, fmi_export::shims).
                #[allow(unused_unsafe)]
                unsafe { $body }
            }
            const _: f3::$type = Some($name);
        )*
    };
}

/// The names of the table's functions.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_emit_names {
    ($($name:ident : $type:ident ($($arg:ident : $arg_ty:ty),*) -> $ret:ty => $body:expr;)*) => {
        [$(stringify!($name)),*]
    };
}

/// A getter of a type no variable of ours has (fmi3GetFloat32, ...).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_no_type {
    ($i:ident, $row:ident, $name:literal, $nvr:ident) => {
        t::no_variables_of_type::<M>($i, F::$row, $name, $nvr)
    };
}

/// The table: `name: type (arguments) -> result => body;`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_functions {
    ($emit:ident) => { $crate::$emit! {
        fmi3GetVersion: fmi3GetVersionTYPE () -> *const c_char => t::get_version();
        fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE (i: f3::fmi3Instance,
            logging_on: f3::fmi3Boolean, n: usize, categories: *const f3::fmi3String)
            -> f3::fmi3Status
            => s::set_debug_logging::<M>(i, logging_on.into(), n, categories);
        fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE (
            instance_name: f3::fmi3String, token: f3::fmi3String, resource_path: f3::fmi3String,
            visible: f3::fmi3Boolean, logging_on: f3::fmi3Boolean,
            event_mode_used: f3::fmi3Boolean, early_return_allowed: f3::fmi3Boolean,
            required: *const f3::fmi3ValueReference, n_required: usize,
            environment: f3::fmi3InstanceEnvironment, log_message: f3::fmi3LogMessageCallback,
            intermediate_update: f3::fmi3IntermediateUpdateCallback) -> f3::fmi3Instance
            => t::instantiate_co_simulation::<M>(instance_name, token, resource_path, visible,
                logging_on, event_mode_used, early_return_allowed, required, n_required,
                environment, log_message, intermediate_update);
        fmi3FreeInstance: fmi3FreeInstanceTYPE (i: f3::fmi3Instance) -> ()
            => s::free_instance::<M>(i);
        fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE (i: f3::fmi3Instance,
            tolerance_defined: f3::fmi3Boolean, tolerance: f3::fmi3Float64,
            start_time: f3::fmi3Float64, stop_time_defined: f3::fmi3Boolean,
            stop_time: f3::fmi3Float64) -> f3::fmi3Status
            => t::enter_initialization_mode::<M>(i, tolerance_defined, tolerance, start_time,
                stop_time_defined, stop_time);
        fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE (i: f3::fmi3Instance)
            -> f3::fmi3Status
            => t::call3::<M>(i, F::ExitInitializationMode, |inst, _| inst.exit_initialization_mode());
        fmi3EnterEventMode: fmi3EnterEventModeTYPE (i: f3::fmi3Instance) -> f3::fmi3Status
            => me::enter_event_mode::<M>(i);
        fmi3Terminate: fmi3TerminateTYPE (i: f3::fmi3Instance) -> f3::fmi3Status
            => t::call3::<M>(i, F::Terminate, |inst, _| inst.terminate());
        fmi3Reset: fmi3ResetTYPE (i: f3::fmi3Instance) -> f3::fmi3Status
            => t::call3::<M>(i, F::Reset, |inst, _| inst.reset());

        fmi3GetFloat32: fmi3GetFloat32TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *mut f3::fmi3Float32,
            _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, GetReal, "fmi3GetFloat32", nvr);
        fmi3GetFloat64: fmi3GetFloat64TYPE (i: f3::fmi3Instance,
            vr: *const f3::fmi3ValueReference, nvr: usize, v: *mut f3::fmi3Float64, n: usize)
            -> f3::fmi3Status
            => t::get_values::<M, _>(i, F::GetReal, B::Real, vr, nvr, v, n, t::get_float64);
        fmi3GetInt8: fmi3GetInt8TYPE (i: f3::fmi3Instance, _vr: *const f3::fmi3ValueReference,
            nvr: usize, _v: *mut f3::fmi3Int8, _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, GetInteger, "fmi3GetInt8", nvr);
        fmi3GetUInt8: fmi3GetUInt8TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *mut f3::fmi3UInt8, _n: usize)
            -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, GetInteger, "fmi3GetUInt8", nvr);
        fmi3GetInt16: fmi3GetInt16TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *mut f3::fmi3Int16, _n: usize)
            -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, GetInteger, "fmi3GetInt16", nvr);
        fmi3GetUInt16: fmi3GetUInt16TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *mut f3::fmi3UInt16, _n: usize)
            -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, GetInteger, "fmi3GetUInt16", nvr);
        fmi3GetInt32: fmi3GetInt32TYPE (i: f3::fmi3Instance, vr: *const f3::fmi3ValueReference,
            nvr: usize, v: *mut f3::fmi3Int32, n: usize) -> f3::fmi3Status
            => t::get_values::<M, _>(i, F::GetInteger, B::Integer, vr, nvr, v, n, t::get_int32);
        fmi3GetUInt32: fmi3GetUInt32TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *mut f3::fmi3UInt32, _n: usize)
            -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, GetInteger, "fmi3GetUInt32", nvr);
        fmi3GetInt64: fmi3GetInt64TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *mut f3::fmi3Int64, _n: usize)
            -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, GetInteger, "fmi3GetInt64", nvr);
        fmi3GetUInt64: fmi3GetUInt64TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *mut f3::fmi3UInt64, _n: usize)
            -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, GetInteger, "fmi3GetUInt64", nvr);
        fmi3GetBoolean: fmi3GetBooleanTYPE (i: f3::fmi3Instance,
            vr: *const f3::fmi3ValueReference, nvr: usize, v: *mut f3::fmi3Boolean, n: usize)
            -> f3::fmi3Status
            => t::get_values::<M, _>(i, F::GetBoolean, B::Boolean, vr, nvr, v, n, t::get_boolean);
        fmi3GetString: fmi3GetStringTYPE (i: f3::fmi3Instance,
            vr: *const f3::fmi3ValueReference, nvr: usize, v: *mut f3::fmi3String, n: usize)
            -> f3::fmi3Status
            => t::get_values::<M, _>(i, F::GetString, B::String, vr, nvr, v, n, t::get_string);
        fmi3GetBinary: fmi3GetBinaryTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _sizes: *mut usize,
            _v: *mut f3::fmi3Binary, _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, GetString, "fmi3GetBinary", nvr);
        fmi3GetClock: fmi3GetClockTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *mut f3::fmi3Clock)
            -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, GetBoolean, "fmi3GetClock", nvr);

        fmi3SetFloat32: fmi3SetFloat32TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *const f3::fmi3Float32,
            _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, SetReal, "fmi3SetFloat32", nvr);
        fmi3SetFloat64: fmi3SetFloat64TYPE (i: f3::fmi3Instance,
            vr: *const f3::fmi3ValueReference, nvr: usize, v: *const f3::fmi3Float64, n: usize)
            -> f3::fmi3Status
            => t::set_values::<M, _>(i, F::SetReal, B::Real, vr, nvr, v, n, t::set_float64);
        fmi3SetInt8: fmi3SetInt8TYPE (i: f3::fmi3Instance, _vr: *const f3::fmi3ValueReference,
            nvr: usize, _v: *const f3::fmi3Int8, _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, SetInteger, "fmi3SetInt8", nvr);
        fmi3SetUInt8: fmi3SetUInt8TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *const f3::fmi3UInt8,
            _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, SetInteger, "fmi3SetUInt8", nvr);
        fmi3SetInt16: fmi3SetInt16TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *const f3::fmi3Int16,
            _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, SetInteger, "fmi3SetInt16", nvr);
        fmi3SetUInt16: fmi3SetUInt16TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *const f3::fmi3UInt16,
            _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, SetInteger, "fmi3SetUInt16", nvr);
        fmi3SetInt32: fmi3SetInt32TYPE (i: f3::fmi3Instance, vr: *const f3::fmi3ValueReference,
            nvr: usize, v: *const f3::fmi3Int32, n: usize) -> f3::fmi3Status
            => t::set_values::<M, _>(i, F::SetInteger, B::Integer, vr, nvr, v, n, t::set_int32);
        fmi3SetUInt32: fmi3SetUInt32TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *const f3::fmi3UInt32,
            _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, SetInteger, "fmi3SetUInt32", nvr);
        fmi3SetInt64: fmi3SetInt64TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *const f3::fmi3Int64,
            _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, SetInteger, "fmi3SetInt64", nvr);
        fmi3SetUInt64: fmi3SetUInt64TYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *const f3::fmi3UInt64,
            _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, SetInteger, "fmi3SetUInt64", nvr);
        fmi3SetBoolean: fmi3SetBooleanTYPE (i: f3::fmi3Instance,
            vr: *const f3::fmi3ValueReference, nvr: usize, v: *const f3::fmi3Boolean, n: usize)
            -> f3::fmi3Status
            => t::set_values::<M, _>(i, F::SetBoolean, B::Boolean, vr, nvr, v, n, t::set_boolean);
        fmi3SetString: fmi3SetStringTYPE (i: f3::fmi3Instance,
            vr: *const f3::fmi3ValueReference, nvr: usize, v: *const f3::fmi3String, n: usize)
            -> f3::fmi3Status
            => t::set_values::<M, _>(i, F::SetString, B::String, vr, nvr, v, n,
                |inst, map, v| unsafe { t::set_string(inst, map, v) });
        fmi3SetBinary: fmi3SetBinaryTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _sizes: *const usize,
            _v: *const f3::fmi3Binary, _n: usize) -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, SetString, "fmi3SetBinary", nvr);
        fmi3SetClock: fmi3SetClockTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, nvr: usize, _v: *const f3::fmi3Clock)
            -> f3::fmi3Status
            => $crate::__fmi3_no_type!(i, SetBoolean, "fmi3SetClock", nvr);

        fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE (
            i: f3::fmi3Instance, _vr: f3::fmi3ValueReference, _n: *mut usize) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3GetNumberOfVariableDependencies",
                "the dependencies are those of modelDescription.xml \
                 (providesPerElementDependencies=\"false\")");
        fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE (i: f3::fmi3Instance,
            _dependent: f3::fmi3ValueReference, _e: *mut usize,
            _independents: *mut f3::fmi3ValueReference, _ei: *mut usize,
            _kinds: *mut f3::fmi3DependencyKind, _n: usize) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3GetVariableDependencies",
                "the dependencies are those of modelDescription.xml \
                 (providesPerElementDependencies=\"false\")");

        fmi3GetFMUState: fmi3GetFMUStateTYPE (i: f3::fmi3Instance, state: *mut f3::fmi3FMUState)
            -> f3::fmi3Status
            => s::get_fmu_state::<M>(i, state);
        fmi3SetFMUState: fmi3SetFMUStateTYPE (i: f3::fmi3Instance, state: f3::fmi3FMUState)
            -> f3::fmi3Status
            => s::set_fmu_state::<M>(i, state);
        fmi3FreeFMUState: fmi3FreeFMUStateTYPE (i: f3::fmi3Instance,
            state: *mut f3::fmi3FMUState) -> f3::fmi3Status
            => s::free_fmu_state::<M>(i, state);
        fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE (i: f3::fmi3Instance,
            state: f3::fmi3FMUState, size: *mut usize) -> f3::fmi3Status
            => s::serialized_fmu_state_size::<M>(i, state, size);
        fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE (i: f3::fmi3Instance,
            state: f3::fmi3FMUState, bytes: *mut f3::fmi3Byte, size: usize) -> f3::fmi3Status
            => s::serialize_fmu_state::<M>(i, state, bytes.cast(), size);
        fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE (i: f3::fmi3Instance,
            bytes: *const f3::fmi3Byte, size: usize, state: *mut f3::fmi3FMUState)
            -> f3::fmi3Status
            => s::de_serialize_fmu_state::<M>(i, bytes.cast(), size, state);

        fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE (i: f3::fmi3Instance,
            _u: *const f3::fmi3ValueReference, _nu: usize, _k: *const f3::fmi3ValueReference,
            _nk: usize, _seed: *const f3::fmi3Float64, _ns: usize,
            _sensitivity: *mut f3::fmi3Float64, _nsens: usize) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3GetDirectionalDerivative",
                "this FMU provides no directional derivatives (providesDirectionalDerivatives=\"false\")");
        fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE (i: f3::fmi3Instance,
            _u: *const f3::fmi3ValueReference, _nu: usize, _k: *const f3::fmi3ValueReference,
            _nk: usize, _seed: *const f3::fmi3Float64, _ns: usize,
            _sensitivity: *mut f3::fmi3Float64, _nsens: usize) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3GetAdjointDerivative",
                "this FMU provides no adjoint derivatives (providesAdjointDerivatives=\"false\")");
        fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE (i: f3::fmi3Instance)
            -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3EnterConfigurationMode",
                "this FMU has no structural parameters");
        fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE (i: f3::fmi3Instance)
            -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3ExitConfigurationMode",
                "this FMU has no structural parameters");
        fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, _n: usize, _intervals: *mut f3::fmi3Float64,
            _q: *mut f3::fmi3IntervalQualifier) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3GetIntervalDecimal", "this FMU has no clocks");
        fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, _n: usize, _c: *mut f3::fmi3UInt64,
            _r: *mut f3::fmi3UInt64, _q: *mut f3::fmi3IntervalQualifier) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3GetIntervalFraction", "this FMU has no clocks");
        fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, _n: usize, _shifts: *mut f3::fmi3Float64)
            -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3GetShiftDecimal", "this FMU has no clocks");
        fmi3GetShiftFraction: fmi3GetShiftFractionTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, _n: usize, _c: *mut f3::fmi3UInt64,
            _r: *mut f3::fmi3UInt64) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3GetShiftFraction", "this FMU has no clocks");
        fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, _n: usize, _intervals: *const f3::fmi3Float64)
            -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3SetIntervalDecimal", "this FMU has no clocks");
        fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, _n: usize, _c: *const f3::fmi3UInt64,
            _r: *const f3::fmi3UInt64) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3SetIntervalFraction", "this FMU has no clocks");
        fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, _n: usize, _shifts: *const f3::fmi3Float64)
            -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3SetShiftDecimal", "this FMU has no clocks");
        fmi3SetShiftFraction: fmi3SetShiftFractionTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, _n: usize, _c: *const f3::fmi3UInt64,
            _r: *const f3::fmi3UInt64) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3SetShiftFraction", "this FMU has no clocks");
        fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE (i: f3::fmi3Instance)
            -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3EvaluateDiscreteStates",
                "this FMU has no event mode (providesEvaluateDiscreteStates=\"false\")");
        fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE (i: f3::fmi3Instance,
            need: *mut f3::fmi3Boolean, terminate: *mut f3::fmi3Boolean,
            nominals: *mut f3::fmi3Boolean, values: *mut f3::fmi3Boolean,
            next_defined: *mut f3::fmi3Boolean, next: *mut f3::fmi3Float64) -> f3::fmi3Status
            => me::update_discrete_states::<M>(i, need, terminate, nominals, values,
                next_defined, next);

        fmi3EnterStepMode: fmi3EnterStepModeTYPE (i: f3::fmi3Instance) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3EnterStepMode",
                "this FMU has no event mode (hasEventMode=\"false\"): it is in step mode after \
                 fmi3ExitInitializationMode");
        fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE (i: f3::fmi3Instance,
            _vr: *const f3::fmi3ValueReference, _nvr: usize, _orders: *const f3::fmi3Int32,
            _v: *mut f3::fmi3Float64, _n: usize) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3GetOutputDerivatives",
                "this FMU provides no output derivatives (maxOutputDerivativeOrder=\"0\")");
        fmi3DoStep: fmi3DoStepTYPE (i: f3::fmi3Instance, current_communication_point: f3::fmi3Float64,
            communication_step_size: f3::fmi3Float64,
            _no_set_fmu_state_prior_to_current_point: f3::fmi3Boolean,
            event_handling_needed: *mut f3::fmi3Boolean, terminate_simulation: *mut f3::fmi3Boolean,
            early_return: *mut f3::fmi3Boolean, last_successful_time: *mut f3::fmi3Float64)
            -> f3::fmi3Status
            => t::do_step::<M>(i, current_communication_point, communication_step_size,
                event_handling_needed, terminate_simulation, early_return, last_successful_time);
        fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE (
            instance_name: f3::fmi3String, token: f3::fmi3String, resource_path: f3::fmi3String,
            visible: f3::fmi3Boolean, logging_on: f3::fmi3Boolean,
            environment: f3::fmi3InstanceEnvironment, log_message: f3::fmi3LogMessageCallback)
            -> f3::fmi3Instance
            => t::instantiate_model_exchange::<M>(instance_name, token, resource_path, visible,
                logging_on, environment, log_message);
        fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE (
            instance_name: f3::fmi3String, _token: f3::fmi3String, _resource_path: f3::fmi3String,
            _visible: f3::fmi3Boolean, _logging_on: f3::fmi3Boolean,
            environment: f3::fmi3InstanceEnvironment, log_message: f3::fmi3LogMessageCallback,
            _clock_update: f3::fmi3ClockUpdateCallback,
            _lock: f3::fmi3LockPreemptionCallback, _unlock: f3::fmi3UnlockPreemptionCallback)
            -> f3::fmi3Instance
            => t::instantiate_refused("fmi3InstantiateScheduledExecution", instance_name,
                log_message, environment);
        fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE (i: f3::fmi3Instance)
            -> f3::fmi3Status
            => me::enter_continuous_time_mode::<M>(i);
        fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE (i: f3::fmi3Instance,
            _no_set: f3::fmi3Boolean, enter: *mut f3::fmi3Boolean, term: *mut f3::fmi3Boolean)
            -> f3::fmi3Status
            => me::completed_integrator_step::<M>(i, enter, term);
        fmi3SetTime: fmi3SetTimeTYPE (i: f3::fmi3Instance, time: f3::fmi3Float64)
            -> f3::fmi3Status
            => me::set_time::<M>(i, time);
        fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE (i: f3::fmi3Instance,
            x: *const f3::fmi3Float64, n: usize) -> f3::fmi3Status
            => me::set_continuous_states::<M>(i, x, n);
        fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE (
            i: f3::fmi3Instance, dx: *mut f3::fmi3Float64, n: usize) -> f3::fmi3Status
            => me::vector_out::<M>(i, F::GetDerivatives, "fmi3GetContinuousStateDerivatives",
                "derivatives[]", dx, n, |inst, dx| inst.get_derivatives(dx));
        fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE (i: f3::fmi3Instance,
            z: *mut f3::fmi3Float64, n: usize) -> f3::fmi3Status
            => me::vector_out::<M>(i, F::GetEventIndicators, "fmi3GetEventIndicators",
                "eventIndicators[]", z, n, |inst, z| inst.get_event_indicators(z));
        fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE (i: f3::fmi3Instance,
            x: *mut f3::fmi3Float64, n: usize) -> f3::fmi3Status
            => me::vector_out::<M>(i, F::GetContinuousStates, "fmi3GetContinuousStates",
                "continuousStates[]", x, n, |inst, x| inst.get_continuous_states(x));
        fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE (
            i: f3::fmi3Instance, x: *mut f3::fmi3Float64, n: usize) -> f3::fmi3Status
            => me::vector_out::<M>(i, F::GetNominalsOfContinuousStates,
                "fmi3GetNominalsOfContinuousStates", "nominals[]", x, n,
                |inst, x| inst.get_nominals(x));
        fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE (
            i: f3::fmi3Instance, n: *mut usize) -> f3::fmi3Status
            => me::get_number::<M>(i, F::GetNumberOfEventIndicators, n);
        fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE (
            i: f3::fmi3Instance, n: *mut usize) -> f3::fmi3Status
            => me::get_number::<M>(i, F::GetNumberOfContinuousStates, n);
        fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE (i: f3::fmi3Instance,
            _clock: f3::fmi3ValueReference, _time: f3::fmi3Float64) -> f3::fmi3Status
            => t::unsupported::<M>(i, F::Reset, "fmi3ActivateModelPartition",
                "this FMU offers no Scheduled Execution");
    } };
}

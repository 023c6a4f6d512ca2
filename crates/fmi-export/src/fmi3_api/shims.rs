//! The generic bodies of the exported `fmi3*` functions (see [`crate::fmi3_api`]): they run on
//! the FMI 2.0 instance through [`crate::shims::call`] (NULL check, the state table,
//! `catch_unwind`), with FMI 3.0's arguments turned into the FMI 2.0 layer's.
//!
//! # Safety (of every `unsafe fn` here)
//! The arguments are those of the FMI 3.0 function of the same name, with the C caller's
//! obligations of the standard: `instance` is NULL or an instance returned by
//! [`instantiate_co_simulation`] of the same model type and not yet freed; array pointers
//! point to as many elements as their length says; strings are NUL-terminated. Calls on one
//! instance are not concurrent.

use std::ffi::{c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use fmi2::{fmi2OK, fmi2Status};
use fmi3::{
    fmi3Boolean, fmi3Float64, fmi3Instance, fmi3InstanceEnvironment, fmi3LogMessageCallback,
    fmi3Status, fmi3String, fmi3ValueReference,
};
use fmu_model::{BaseType, FmuModel};

use super::Fmi3Map;
use crate::ffi;
use crate::fsm::{Function, Interface, State};
use crate::instance::{Instance, InstantiateRequest};
use crate::logging::{Categories, Logger};
use crate::shims::call;
use crate::table::ModelTable;
use crate::values;

/// FMI 3.0's statuses are FMI 2.0's first five (spec 2.2.3).
fn status(s: fmi2Status) -> fmi3Status {
    s
}

/// `fmi3GetVersion`: `"3.0"`.
pub fn get_version() -> *const c_char {
    fmi3::fmi3Version.as_ptr().cast()
}

/// Runs `body` on the FMI 3.0 instance behind `instance` (its FMI 2.0 instance and its map)
/// if `row`'s function is allowed in its state.
///
/// # Safety
/// See the module documentation.
pub unsafe fn call3<M: FmuModel>(
    instance: fmi3Instance,
    row: Function,
    body: impl FnOnce(&mut Instance<M>, &mut Fmi3Map) -> fmi2Status,
) -> fmi3Status {
    // SAFETY: the caller's promise; an fmi3 instance is an FMI 2.0 `Instance<M>` whose map
    // is set (instantiate_co_simulation).
    status(unsafe {
        call::<M>(instance, row, |inst| {
            let Some(mut map) = inst.fmi3.take() else {
                return inst.refuse("an FMI 2.0 instance was passed to an fmi3 function");
            };
            let result = body(inst, &mut map);
            inst.fmi3 = Some(map);
            result
        })
    })
}

/// `fmi3InstantiateCoSimulation` (spec 4.2.1): NULL on any refusal, with the reason logged.
/// Event mode, early return and intermediate variables are refused (`hasEventMode`,
/// `providesIntermediateUpdate` and `mightReturnEarlyFromDoStep` are false).
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: FmuModel>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3::fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let request = Request3 {
        interface: Interface::CoSimulation,
        instance_name,
        instantiation_token,
        resource_path,
        logging_on,
        instance_environment,
        log_message,
    };
    // SAFETY: the caller's promise.
    unsafe {
        instantiate3::<M>(&request, |instance| {
            if event_mode_used {
                instance.log.error(
                    "fmi3InstantiateCoSimulation: eventModeUsed is true, but this FMU has no \
                     event mode (hasEventMode=\"false\")",
                );
                return false;
            }
            if n_required_intermediate_variables > 0 {
                // They name what the importer would access in intermediate update mode,
                // which this FMU never enters: nothing to refuse (docs/fmi-layer.md, FMI 3.0).
                instance.log.warning(&format!(
                    "fmi3InstantiateCoSimulation: {n_required_intermediate_variables} \
                     requiredIntermediateVariables ignored: this FMU provides no intermediate \
                     update (providesIntermediateUpdate=\"false\") and never calls \
                     intermediateUpdate"
                ));
            }
            true
        })
    }
}

/// `fmi3InstantiateModelExchange` (spec 3.2.1): an instance of fmuType Model Exchange, for a
/// model with continuous states; NULL with the reason logged otherwise (the FMI 2.0 check:
/// a model without states is Co-Simulation only).
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_model_exchange<M: FmuModel>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let request = Request3 {
        interface: Interface::ModelExchange,
        instance_name,
        instantiation_token,
        resource_path,
        logging_on,
        instance_environment,
        log_message,
    };
    // SAFETY: the caller's promise.
    unsafe { instantiate3::<M>(&request, |_| true) }
}

/// The arguments that FMI 3.0's instantiation functions share.
struct Request3 {
    interface: Interface,
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
}

/// An FMI 3.0 instance of `request.interface`: the FMI 2.0 instantiation with the FMI 3.0
/// map, then `accept` (the interface's own checks); NULL, with the reason logged, on any
/// refusal or panic.
///
/// # Safety
/// The strings of `request` are NULL or NUL-terminated.
unsafe fn instantiate3<M: FmuModel>(
    request: &Request3,
    accept: impl FnOnce(&mut Instance<M>) -> bool,
) -> fmi3Instance {
    let function = match request.interface {
        Interface::CoSimulation => "fmi3InstantiateCoSimulation",
        Interface::ModelExchange => "fmi3InstantiateModelExchange",
    };
    // SAFETY: NULL or NUL-terminated strings (the caller's promise).
    let text = |s| unsafe { ffi::c_str(s) }.map(|t| t.to_string_lossy().into_owned());
    let name = text(request.instance_name);
    let token = text(request.instantiation_token);
    let path = text(request.resource_path);
    let (log_message, environment, logging_on) =
        (request.log_message, request.instance_environment, request.logging_on);
    let bare = |name: &str| {
        Logger::new_fmi3(log_message, environment, name, Categories::none(), logging_on)
    };
    let built = catch_unwind(AssertUnwindSafe(|| {
        let Some(name) = name.as_deref() else {
            bare("").error(&format!("{function}: instanceName is NULL"));
            return None;
        };
        let table = match ModelTable::<M>::of() {
            Ok(table) => table,
            Err(message) => {
                bare(name).error(&format!(
                    "{function}: the model's variable declarations are invalid: {message}"
                ));
                return None;
            }
        };
        let log = Logger::new_fmi3(
            log_message,
            environment,
            name,
            Categories::new(&table.info),
            logging_on,
        );
        // FMI 3.0 passes the resources folder as a path; the FMI 2.0 code reads a file URI.
        let location = path.as_deref().map(|p| fmi_schema::uri::file_uri(std::path::Path::new(p)));
        let request = InstantiateRequest {
            instance_name: name,
            fmu_type: Some(request.interface),
            guid: token.as_deref(),
            resource_location: location.as_deref(),
        };
        let mut instance = Instance::<M>::instantiate(table, log, &request)?;
        if !accept(&mut instance) {
            return None;
        }
        instance.fmi3 = Some(Fmi3Map::of(&instance));
        Some(instance)
    }));
    match built {
        Ok(Some(instance)) => Box::into_raw(instance).cast::<c_void>(),
        _ => std::ptr::null_mut(),
    }
}

/// `fmi3InstantiateScheduledExecution`: this FMU does not offer it; NULL with the reason
/// logged.
///
/// # Safety
/// `instance_name` is NULL or NUL-terminated.
pub unsafe fn instantiate_refused(
    function: &str,
    instance_name: fmi3String,
    log_message: fmi3LogMessageCallback,
    instance_environment: fmi3InstanceEnvironment,
) -> fmi3Instance {
    // SAFETY: the caller's promise.
    let name = unsafe { ffi::c_str(instance_name) }.map(|n| n.to_string_lossy().into_owned());
    let name = name.as_deref().unwrap_or("");
    Logger::new_fmi3(log_message, instance_environment, name, Categories::none(), true).error(
        &format!(
            "{function}: this FMU implements FMI 3.0 Co-Simulation and, with continuous \
             states, Model Exchange only (no Scheduled Execution)"
        ),
    );
    std::ptr::null_mut()
}

/// `fmi3EnterInitializationMode` (spec 2.2.6): FMI 2.0's fmi2SetupExperiment and
/// fmi2EnterInitializationMode in one call (the row of fmi2SetupExperiment: instantiated).
///
/// # Safety
/// See the module documentation.
pub unsafe fn enter_initialization_mode<M: FmuModel>(
    instance: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    unsafe {
        call3::<M>(instance, Function::SetupExperiment, |inst, _| {
            let set = inst.setup_experiment(
                tolerance_defined.then_some(tolerance),
                start_time,
                stop_time_defined.then_some(stop_time),
            );
            if set != fmi2OK { set } else { inst.enter_initialization_mode() }
        })
    }
}

/// The ways of reading an FMI 3.0 getter's values from the FMI 2.0 layer.
#[allow(clippy::too_many_arguments)]
fn get_checked<M: FmuModel, T: Copy>(
    inst: &mut Instance<M>,
    map: &mut Fmi3Map,
    function: &str,
    base_type: BaseType,
    vrs: &[fmi3ValueReference],
    out: &mut [T],
    time_value: impl Fn(f64) -> Option<T>,
    get: impl Fn(&mut Instance<M>, &[fmi3ValueReference], &mut [T]) -> fmi2Status,
) -> fmi2Status {
    let has_time = match map.expand(function, base_type, vrs, out.len()) {
        Ok(time) => time,
        Err(message) => return inst.refuse(&message),
    };
    if !has_time {
        return get(inst, &map.scratch_vrs, out);
    }
    // Time among them: variable by variable.
    let mut at = 0;
    for &vr in vrs {
        let entry = &map.entries[&vr];
        if entry.is_time {
            match time_value(inst.layer.clock.time()) {
                Some(t) => out[at] = t,
                None => return inst.refuse(&format!("{function}: time is a Float64")),
            }
            at += 1;
        } else {
            let n = entry.elements.len();
            let s = get(inst, &entry.elements, &mut out[at..at + n]);
            if s != fmi2OK {
                return s;
            }
            at += n;
        }
    }
    fmi2OK
}

/// fmi3Get{Float64,Int32,Boolean,String}.
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_values<M: FmuModel, T: Copy + Default>(
    instance: fmi3Instance,
    row: Function,
    base_type: BaseType,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    n_values: usize,
    get: impl Fn(&mut Instance<M>, &mut Fmi3Map, &[fmi3ValueReference], &mut [T]) -> fmi2Status,
) -> fmi3Status {
    unsafe {
        call3::<M>(instance, row, |inst, map| {
            let name = function_name(row, base_type);
            let vrs = match ffi::slice(vr, nvr) {
                Ok(s) => s,
                Err(e) => {
                    return inst
                        .refuse(&format!("{name}: {}", e.describe("valueReferences[]", nvr)));
                }
            };
            let out = match ffi::slice_mut(value, n_values) {
                Ok(s) => s,
                Err(e) => {
                    return inst.refuse(&format!("{name}: {}", e.describe("values[]", n_values)));
                }
            };
            get(inst, map, vrs, out)
        })
    }
}

/// fmi3Set{Float64,Int32,Boolean,String}.
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn set_values<M: FmuModel, T: Copy>(
    instance: fmi3Instance,
    row: Function,
    base_type: BaseType,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const T,
    n_values: usize,
    set: impl Fn(&mut Instance<M>, &mut Fmi3Map, &[T]) -> fmi2Status,
) -> fmi3Status {
    unsafe {
        call3::<M>(instance, row, |inst, map| {
            let name = function_name(row, base_type);
            let vrs = match ffi::slice(vr, nvr) {
                Ok(s) => s,
                Err(e) => {
                    return inst
                        .refuse(&format!("{name}: {}", e.describe("valueReferences[]", nvr)));
                }
            };
            let values = match ffi::slice(value, n_values) {
                Ok(s) => s,
                Err(e) => {
                    return inst.refuse(&format!("{name}: {}", e.describe("values[]", n_values)));
                }
            };
            match map.expand(name, base_type, vrs, n_values) {
                Ok(false) => set(inst, map, values),
                Ok(true) => inst
                    .refuse(&format!("{name}: time is the independent variable; it is never set")),
                Err(message) => inst.refuse(&message),
            }
        })
    }
}

fn function_name(row: Function, base_type: BaseType) -> &'static str {
    let get = matches!(
        row,
        Function::GetReal | Function::GetInteger | Function::GetBoolean | Function::GetString
    );
    match (get, base_type) {
        (true, BaseType::Real) => "fmi3GetFloat64",
        (true, BaseType::Integer) => "fmi3GetInt32",
        (true, BaseType::Boolean) => "fmi3GetBoolean",
        (true, BaseType::String) => "fmi3GetString",
        (false, BaseType::Real) => "fmi3SetFloat64",
        (false, BaseType::Integer) => "fmi3SetInt32",
        (false, BaseType::Boolean) => "fmi3SetBoolean",
        (false, BaseType::String) => "fmi3SetString",
    }
}

pub fn get_float64<M: FmuModel>(
    inst: &mut Instance<M>,
    map: &mut Fmi3Map,
    vrs: &[fmi3ValueReference],
    out: &mut [f64],
) -> fmi2Status {
    get_checked(inst, map, "fmi3GetFloat64", BaseType::Real, vrs, out, Some, values::get_real)
}

pub fn get_int32<M: FmuModel>(
    inst: &mut Instance<M>,
    map: &mut Fmi3Map,
    vrs: &[fmi3ValueReference],
    out: &mut [i32],
) -> fmi2Status {
    get_checked(
        inst,
        map,
        "fmi3GetInt32",
        BaseType::Integer,
        vrs,
        out,
        |_| None,
        values::get_integer,
    )
}

pub fn get_boolean<M: FmuModel>(
    inst: &mut Instance<M>,
    map: &mut Fmi3Map,
    vrs: &[fmi3ValueReference],
    out: &mut [bool],
) -> fmi2Status {
    let mut buffer = std::mem::take(&mut map.scratch_booleans);
    buffer.clear();
    buffer.resize(out.len(), 0);
    let s = get_checked(
        inst,
        map,
        "fmi3GetBoolean",
        BaseType::Boolean,
        vrs,
        &mut buffer,
        |_| None,
        values::get_boolean,
    );
    if s == fmi2OK {
        for (o, b) in out.iter_mut().zip(&buffer) {
            *o = *b != 0;
        }
    }
    map.scratch_booleans = buffer;
    s
}

pub fn get_string<M: FmuModel>(
    inst: &mut Instance<M>,
    map: &mut Fmi3Map,
    vrs: &[fmi3ValueReference],
    out: &mut [fmi3String],
) -> fmi2Status {
    get_checked(
        inst,
        map,
        "fmi3GetString",
        BaseType::String,
        vrs,
        out,
        |_| None,
        values::get_string,
    )
}

pub fn set_float64<M: FmuModel>(
    inst: &mut Instance<M>,
    map: &mut Fmi3Map,
    v: &[f64],
) -> fmi2Status {
    values::set_real(inst, &map.scratch_vrs, v)
}

pub fn set_int32<M: FmuModel>(inst: &mut Instance<M>, map: &mut Fmi3Map, v: &[i32]) -> fmi2Status {
    values::set_integer(inst, &map.scratch_vrs, v)
}

pub fn set_boolean<M: FmuModel>(
    inst: &mut Instance<M>,
    map: &mut Fmi3Map,
    v: &[bool],
) -> fmi2Status {
    map.scratch_booleans.clear();
    map.scratch_booleans.extend(v.iter().map(|&b| fmi2::fmi2Boolean::from(b)));
    values::set_boolean(inst, &map.scratch_vrs, &map.scratch_booleans)
}

/// # Safety
/// Each string pointer is NULL or NUL-terminated.
pub unsafe fn set_string<M: FmuModel>(
    inst: &mut Instance<M>,
    map: &mut Fmi3Map,
    v: &[fmi3String],
) -> fmi2Status {
    unsafe { crate::shims::set_strings(inst, &map.scratch_vrs, v) }
}

/// A getter or setter of a type no variable of this FMU has: fine for no value references,
/// fmi3Error otherwise.
///
/// # Safety
/// See the module documentation.
pub unsafe fn no_variables_of_type<M: FmuModel>(
    instance: fmi3Instance,
    row: Function,
    function: &'static str,
    nvr: usize,
) -> fmi3Status {
    unsafe {
        call3::<M>(instance, row, |inst, _| {
            if nvr == 0 {
                fmi2OK
            } else {
                inst.refuse(&format!("{function}: this FMU has no variables of this type"))
            }
        })
    }
}

/// A function for what this FMU does not offer: fmi3Error with the reason (in the states of
/// `row`; elsewhere the state machine's message).
///
/// # Safety
/// See the module documentation.
pub unsafe fn unsupported<M: FmuModel>(
    instance: fmi3Instance,
    row: Function,
    function: &'static str,
    reason: &'static str,
) -> fmi3Status {
    unsafe { call3::<M>(instance, row, |inst, _| inst.refuse(&format!("{function}: {reason}"))) }
}

/// `fmi3DoStep` (spec 4.2.3): FMI 2.0's fmi2DoStep; never an event or an early return. A
/// model that asks to terminate gives fmi3OK with `terminateSimulation` (FMI 2.0's
/// fmi2Discard); the instance is then in the state where only fmi3Terminate, getters and FMU
/// states remain.
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: FmuModel>(
    instance: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    unsafe {
        call3::<M>(instance, Function::DoStep, |inst, _| {
            let outs = (
                ffi::out(event_handling_needed),
                ffi::out(terminate_simulation),
                ffi::out(early_return),
                ffi::out(last_successful_time),
            );
            let (Ok(event), Ok(terminate), Ok(early), Ok(last)) = outs else {
                return inst.refuse(
                    "fmi3DoStep: eventHandlingNeeded, terminateSimulation, earlyReturn and \
                     lastSuccessfulTime must be valid pointers",
                );
            };
            let s = inst.do_step(current_communication_point, communication_step_size);
            *event = false;
            *early = false;
            *last = inst.layer.clock.time();
            *terminate = inst.layer.state == State::StepFailed;
            if *terminate && s == fmi2::fmi2Discard { fmi2OK } else { s }
        })
    }
}

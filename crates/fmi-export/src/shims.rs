//! The generic bodies of the exported `fmi2*` functions: `export_fmu!` makes one
//! `extern "C"` function per FMI function that calls the one here of the same name.
//!
//! Each shim: refuses a NULL instance (fmi2Error, nothing to log to), checks the state table
//! ([`crate::fsm::allowed`]), turns pointer arguments into references and slices (NULL,
//! alignment, length), and runs the safe code inside `catch_unwind`: a panic becomes
//! fmi2Fatal, the instance moves to the fatal state and the panic message goes to the logger;
//! the host process never aborts.
//!
//! # Safety (of every `unsafe fn` here)
//! The arguments are those of the FMI 2.0 function of the same name, with the C caller's
//! obligations of the standard: `c` is NULL or an instance returned by [`instantiate`] of the
//! same model type and not yet freed; array pointers point to as many elements as their
//! length says; strings are NUL-terminated; FMU states come from this FMU. Calls on one
//! instance are not concurrent (spec 2.1.4: an instance is not thread-safe).

use std::any::Any;
use std::ffi::{c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use fmi2::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2CoSimulation, fmi2Component, fmi2Error,
    fmi2FMUstate, fmi2Fatal, fmi2ModelExchange, fmi2OK, fmi2Status, fmi2String, fmi2Type,
    fmi2ValueReference,
};
use fmu_model::FmuModel;

use crate::ffi::{self, PointerError};
use crate::fmu_state::{self, SavedState};
use crate::fsm::{self, Function, State};
use crate::instance::{Instance, InstantiateRequest};
use crate::logging::{Categories, LOG_CALLS, LOG_EVENTS, Logger};
use crate::saved_states::SavedStates;
use crate::table::ModelTable;
use crate::values;

/// The text of a panic payload.
fn panic_message(payload: &(dyn Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "(a panic without a message)"
    }
}

/// Runs `body` on the instance behind `c` if `function` is allowed in its state; a panic
/// becomes fmi2Fatal.
///
/// # Safety
/// See the module documentation.
#[inline]
pub unsafe fn call<M: FmuModel>(
    c: fmi2Component,
    function: Function,
    body: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    // SAFETY: a non-NULL `c` is an instance of `M` from `instantiate` (caller's promise),
    // used by one thread at a time.
    let inst = unsafe { &mut *c.cast::<Instance<M>>() };
    let state = inst.layer.state;
    if !(fsm::belongs(function, inst.interface) && fsm::allowed(function, state)) {
        return refuse_call(inst, function);
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(status) => status,
        Err(payload) => panicked(inst, function, payload.as_ref()),
    }
}

/// After a panic in `function`: the fatal state, the message to the logger, fmi2Fatal.
#[cold]
#[inline(never)]
fn panicked<M: FmuModel>(
    inst: &mut Instance<M>,
    function: Function,
    payload: &(dyn Any + Send),
) -> fmi2Status {
    inst.layer.state = State::Fatal;
    inst.log.fatal(&format!(
        "{}: the model panicked: {} (the instance is now unusable; other instances are not \
         affected)",
        function.name(),
        panic_message(payload)
    ));
    fmi2Fatal
}

/// The refusal of a call of another interface or in a wrong state, with its message.
#[cold]
#[inline(never)]
fn refuse_call<M: FmuModel>(inst: &Instance<M>, function: Function) -> fmi2Status {
    let message = fsm::interface_refusal(function, inst.interface)
        .unwrap_or_else(|| fsm::wrong_state_message(function, inst.layer.state));
    inst.log.error(&message);
    fmi2Error
}

/// The message for a bad pointer argument, as fmi2Error.
fn bad_pointer<M: FmuModel>(
    inst: &Instance<M>,
    function: Function,
    argument: &str,
    len: usize,
    error: PointerError,
) -> fmi2Status {
    inst.refuse(&format!("{}: {}", function.name(), error.describe(argument, len)))
}

/// `fmi2GetTypesPlatform`: `"default"` (spec 2.1.4).
pub fn get_types_platform() -> *const c_char {
    fmi2::fmi2TypesPlatform.as_ptr().cast()
}

/// `fmi2GetVersion`: `"2.0"` (spec 2.1.4).
pub fn get_version() -> *const c_char {
    fmi2::fmi2Version.as_ptr().cast()
}

/// `fmi2SetDebugLogging` (spec 2.1.5).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let function = Function::SetDebugLogging;
    unsafe {
        call::<M>(c, function, |inst| {
            let pointers = match ffi::slice(categories, n_categories) {
                Ok(p) => p,
                Err(e) => return bad_pointer(inst, function, "categories[]", n_categories, e),
            };
            let mut names = Vec::with_capacity(pointers.len());
            for (i, &p) in pointers.iter().enumerate() {
                match ffi::c_str(p).map(|s| s.to_str()) {
                    Some(Ok(name)) => names.push(name),
                    Some(Err(_)) => {
                        return inst
                            .refuse(&format!("fmi2SetDebugLogging: categories[{i}] is not UTF-8"));
                    }
                    None => {
                        return inst
                            .refuse(&format!("fmi2SetDebugLogging: categories[{i}] is NULL"));
                    }
                }
            }
            match inst.log.set_debug_logging(logging_on != 0, &names) {
                Ok(()) => fmi2OK,
                Err(message) => inst.refuse(&format!("fmi2SetDebugLogging: {message}")),
            }
        })
    }
}

/// A logger for messages before there is a model table (no categories known).
fn bare_logger(
    functions: Option<&fmi2CallbackFunctions>,
    instance_name: &str,
    logging_on: bool,
) -> Logger {
    Logger::new(
        functions.and_then(|f| f.logger),
        functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment),
        instance_name,
        Categories::none(),
        logging_on,
    )
}

/// `fmi2Instantiate` (spec 2.1.5): NULL on any refusal, with the reason logged. NULL
/// `functions` or a NULL logger are accepted (messages then go nowhere); the memory callbacks
/// are never used (`canNotUseMemoryManagementFunctions="true"`). The instance builds its own
/// [`ModelTable`] (variables, GUID) and log categories here and owns them: the layer keeps no
/// process-wide state but each model type's GUID text in a fixed-size static (no heap), so
/// fmi2FreeInstance releases everything an instance allocated.
///
/// # Safety
/// See the module documentation.
pub unsafe fn instantiate<M: FmuModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: pointer arguments as the FMI caller promises (module documentation).
    let functions = if functions.is_null() || !functions.is_aligned() {
        None
    } else {
        Some(unsafe { &*functions })
    };
    let name_c = unsafe { ffi::c_str(instance_name) };
    let name = name_c.map(|n| n.to_string_lossy().into_owned());
    let guid = unsafe { ffi::c_str(fmu_guid) }.map(|g| g.to_string_lossy().into_owned());
    let location =
        unsafe { ffi::c_str(fmu_resource_location) }.map(|l| l.to_string_lossy().into_owned());
    let logging_on = logging_on != 0;

    let built = catch_unwind(AssertUnwindSafe(|| {
        let Some(name) = name.as_deref() else {
            bare_logger(functions, "", logging_on).error("fmi2Instantiate: instanceName is NULL");
            return None;
        };
        let table = match ModelTable::<M>::of() {
            Ok(table) => table,
            Err(message) => {
                bare_logger(functions, name, logging_on).error(&format!(
                    "fmi2Instantiate: the model's variable declarations are invalid: {message}"
                ));
                return None;
            }
        };
        let log = Logger::new(
            functions.and_then(|f| f.logger),
            functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment),
            name,
            Categories::new(&table.info),
            logging_on,
        );
        let request = InstantiateRequest {
            instance_name: name,
            fmu_type: if fmu_type == fmi2CoSimulation {
                Some(fsm::Interface::CoSimulation)
            } else if fmu_type == fmi2ModelExchange {
                Some(fsm::Interface::ModelExchange)
            } else {
                None
            },
            guid: guid.as_deref(),
            resource_location: location.as_deref(),
        };
        Instance::<M>::instantiate(table, log, &request)
    }));
    match built {
        Ok(Some(instance)) => Box::into_raw(instance).cast::<c_void>(),
        Ok(None) => std::ptr::null_mut(),
        Err(payload) => {
            bare_logger(functions, name.as_deref().unwrap_or(""), logging_on).fatal(&format!(
                "fmi2Instantiate: the model panicked: {}",
                panic_message(payload.as_ref())
            ));
            std::ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance` (spec 2.1.5). NULL is ignored.
///
/// # Safety
/// See the module documentation; `c` is not used afterwards.
pub unsafe fn free_instance<M: FmuModel>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    {
        // SAFETY: as in `call`.
        let inst = unsafe { &*c.cast::<Instance<M>>() };
        let state = inst.layer.state;
        if !fsm::allowed(Function::FreeInstance, state) {
            inst.log.error(&fsm::wrong_state_message(Function::FreeInstance, state));
            return;
        }
        inst.log.info(LOG_CALLS, "fmi2FreeInstance()");
    }
    // SAFETY: `c` came from `Box::into_raw` in `instantiate` and is freed once.
    let instance = unsafe { Box::from_raw(c.cast::<Instance<M>>()) };
    if catch_unwind(AssertUnwindSafe(move || drop(instance))).is_err() {
        // A panicking destructor of the model: what is left leaks; nothing to report to.
    }
}

/// fmi2Get*: the pointers as slices, then `get`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_values<M: FmuModel, T>(
    c: fmi2Component,
    function: Function,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: impl FnOnce(&mut Instance<M>, &[fmi2ValueReference], &mut [T]) -> fmi2Status,
) -> fmi2Status {
    unsafe {
        call::<M>(c, function, |inst| {
            let vrs = match ffi::slice(vr, nvr) {
                Ok(s) => s,
                Err(e) => return bad_pointer(inst, function, "vr[]", nvr, e),
            };
            let out = match ffi::slice_mut(value, nvr) {
                Ok(s) => s,
                Err(e) => return bad_pointer(inst, function, "value[]", nvr, e),
            };
            get(inst, vrs, out)
        })
    }
}

/// fmi2Set*: the pointers as slices, then `set`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_values<M: FmuModel, T>(
    c: fmi2Component,
    function: Function,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    set: impl FnOnce(&mut Instance<M>, &[fmi2ValueReference], &[T]) -> fmi2Status,
) -> fmi2Status {
    unsafe {
        call::<M>(c, function, |inst| {
            let vrs = match ffi::slice(vr, nvr) {
                Ok(s) => s,
                Err(e) => return bad_pointer(inst, function, "vr[]", nvr, e),
            };
            let values = match ffi::slice(value, nvr) {
                Ok(s) => s,
                Err(e) => return bad_pointer(inst, function, "value[]", nvr, e),
            };
            set(inst, vrs, values)
        })
    }
}

/// fmi2SetString: the C strings read (NULL and non-UTF-8 kept as such for the message).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_strings<M: FmuModel>(
    inst: &mut Instance<M>,
    vrs: &[fmi2ValueReference],
    pointers: &[fmi2String],
) -> fmi2Status {
    let args: Vec<values::StringArg<'_>> = pointers
        .iter()
        // SAFETY: each pointer is NULL or a NUL-terminated string (the caller's promise).
        .map(|&p| match unsafe { ffi::c_str(p) } {
            None => values::StringArg::Null,
            Some(s) => match s.to_str() {
                Ok(text) => values::StringArg::Text(text),
                Err(_) => values::StringArg::NotUtf8,
            },
        })
        .collect();
    values::set_string(inst, vrs, &args)
}

/// The FMU state behind `state`, if it is one this instance made and has not freed.
fn saved_state<M: FmuModel>(
    states: &mut SavedStates<M>,
    state: fmi2FMUstate,
) -> Result<&mut SavedState<M>, String> {
    if state.is_null() {
        return Err("the FMU state is NULL".to_string());
    }
    states.get(state).ok_or_else(|| {
        "the FMU state was not made by this instance (fmi2GetFMUstate or \
         fmi2DeSerializeFMUstate), or was freed already"
            .to_string()
    })
}

/// `fmi2GetFMUstate` (spec 2.1.8): a new state if `*FMUstate` is NULL, else the given one
/// overwritten.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state<M: FmuModel>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    let function = Function::GetFMUstate;
    unsafe {
        call::<M>(c, function, |inst| {
            let slot = match ffi::out(fmu_state) {
                Ok(slot) => slot,
                Err(e) => return bad_pointer(inst, function, "FMUstate", 1, e),
            };
            let state = inst.snapshot();
            if slot.is_null() {
                *slot = inst.saved_states.add(state);
            } else {
                match saved_state(&mut inst.saved_states, *slot) {
                    Ok(saved) => *saved = state,
                    Err(message) => return inst.refuse(&format!("fmi2GetFMUstate: {message}")),
                }
            }
            fmi2OK
        })
    }
}

/// `fmi2SetFMUstate` (spec 2.1.8): the instance continues from the state, its FSM state
/// included (so it leaves the error state).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi2Component, fmu_state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        call::<M>(c, Function::SetFMUstate, |inst| {
            match saved_state(&mut inst.saved_states, fmu_state) {
                Ok(saved) if !saved.layer.state.belongs_to(inst.interface) => {
                    let message = format!(
                        "fmi2SetFMUstate: the state is in {}, a state of the other interface \
                         than this instance's {}; nothing was restored",
                        saved.layer.state.name(),
                        inst.interface.name()
                    );
                    inst.refuse(&message)
                }
                Ok(saved) => {
                    let state = saved.clone();
                    inst.restore(state);
                    inst.log.info_with(LOG_EVENTS, || {
                        format!(
                            "fmi2SetFMUstate: restored the state at t = {} s ({})",
                            inst.layer.clock.time(),
                            inst.layer.state.name()
                        )
                    });
                    fmi2OK
                }
                Err(message) => inst.refuse(&format!("fmi2SetFMUstate: {message}")),
            }
        })
    }
}

/// `fmi2FreeFMUstate` (spec 2.1.8): `*FMUstate == NULL` is a no-op; the pointer is set to
/// NULL.
///
/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state<M: FmuModel>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    let function = Function::FreeFMUstate;
    unsafe {
        call::<M>(c, function, |inst| {
            let slot = match ffi::out(fmu_state) {
                Ok(slot) => slot,
                Err(e) => return bad_pointer(inst, function, "FMUstate", 1, e),
            };
            if slot.is_null() {
                return fmi2OK;
            }
            if inst.saved_states.free(*slot) {
                *slot = std::ptr::null_mut();
                fmi2OK
            } else {
                let message = saved_state(&mut inst.saved_states, *slot).err().unwrap_or_default();
                inst.refuse(&format!("fmi2FreeFMUstate: {message}"))
            }
        })
    }
}

/// `fmi2SerializedFMUstateSize` (spec 2.1.8).
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let function = Function::SerializedFMUstateSize;
    unsafe {
        call::<M>(c, function, |inst| {
            let size = match ffi::out(size) {
                Ok(size) => size,
                Err(e) => return bad_pointer(inst, function, "size", 1, e),
            };
            let payload = saved_state(&mut inst.saved_states, fmu_state).and_then(|saved| {
                fmu_state::encode_payload(&saved.layer, &saved.model).map_err(|e| e.to_string())
            });
            match payload {
                Ok(payload) => {
                    *size = fmu_state::framed_len(&inst.table.guid, payload.len());
                    fmi2OK
                }
                Err(message) => inst.refuse(&format!("fmi2SerializedFMUstateSize: {message}")),
            }
        })
    }
}

/// `fmi2SerializeFMUstate` (spec 2.1.8): a buffer smaller than
/// fmi2SerializedFMUstateSize said is refused.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let function = Function::SerializeFMUstate;
    unsafe {
        call::<M>(c, function, |inst| {
            let out = match ffi::slice_mut(serialized_state.cast::<u8>(), size) {
                Ok(out) => out,
                Err(e) => return bad_pointer(inst, function, "serializedState[]", size, e),
            };
            let framed = saved_state(&mut inst.saved_states, fmu_state).and_then(|saved| {
                let payload = fmu_state::encode_payload(&saved.layer, &saved.model);
                payload
                    .and_then(|payload| fmu_state::frame_into(&inst.table.guid, &payload, out))
                    .map_err(|e| e.to_string())
            });
            match framed {
                Ok(()) => fmi2OK,
                Err(message) => inst.refuse(&format!("fmi2SerializeFMUstate: {message}")),
            }
        })
    }
}

/// `fmi2DeSerializeFMUstate` (spec 2.1.8): a new state if `*FMUstate` is NULL, else the given
/// one overwritten.
///
/// # Safety
/// See the module documentation.
pub unsafe fn de_serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    let function = Function::DeSerializeFMUstate;
    unsafe {
        call::<M>(c, function, |inst| {
            let bytes = match ffi::slice(serialized_state.cast::<u8>(), size) {
                Ok(bytes) => bytes,
                Err(e) => return bad_pointer(inst, function, "serializedState[]", size, e),
            };
            let slot = match ffi::out(fmu_state) {
                Ok(slot) => slot,
                Err(e) => return bad_pointer(inst, function, "FMUstate", 1, e),
            };
            let state = match fmu_state::deserialize::<M>(bytes, &inst.table.guid) {
                Ok(state) => state,
                Err(message) => return inst.refuse(&format!("fmi2DeSerializeFMUstate: {message}")),
            };
            if slot.is_null() {
                *slot = inst.saved_states.add(state);
            } else {
                match saved_state(&mut inst.saved_states, *slot) {
                    Ok(saved) => *saved = state,
                    Err(message) => {
                        return inst.refuse(&format!("fmi2DeSerializeFMUstate: {message}"));
                    }
                }
            }
            fmi2OK
        })
    }
}

/// A Model Exchange vector argument (`x[]`, `derivatives[]`, ... of `n` elements) as a
/// slice, then `body`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn vector_in<M: FmuModel>(
    c: fmi2Component,
    function: Function,
    argument: &str,
    values: *const f64,
    n: usize,
    body: impl FnOnce(&mut Instance<M>, &[f64]) -> fmi2Status,
) -> fmi2Status {
    unsafe {
        call::<M>(c, function, |inst| match ffi::slice(values, n) {
            Ok(values) => body(inst, values),
            Err(e) => bad_pointer(inst, function, argument, n, e),
        })
    }
}

/// [`vector_in`] for an array the FMU writes.
///
/// # Safety
/// See the module documentation.
pub unsafe fn vector_out<M: FmuModel>(
    c: fmi2Component,
    function: Function,
    argument: &str,
    values: *mut f64,
    n: usize,
    body: impl FnOnce(&mut Instance<M>, &mut [f64]) -> fmi2Status,
) -> fmi2Status {
    unsafe {
        call::<M>(c, function, |inst| match ffi::slice_mut(values, n) {
            Ok(values) => body(inst, values),
            Err(e) => bad_pointer(inst, function, argument, n, e),
        })
    }
}

/// fmi2CompletedIntegratorStep: both output flags checked (NULL, alignment).
///
/// # Safety
/// See the module documentation.
pub unsafe fn completed_integrator_step<M: FmuModel>(
    c: fmi2Component,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    let function = Function::CompletedIntegratorStep;
    unsafe {
        call::<M>(c, function, |inst| {
            let event = match ffi::out(enter_event_mode) {
                Ok(event) => event,
                Err(e) => return bad_pointer(inst, function, "enterEventMode", 1, e),
            };
            match ffi::out(terminate_simulation) {
                Ok(terminate) => inst.completed_integrator_step(event, terminate),
                Err(e) => bad_pointer(inst, function, "terminateSimulation", 1, e),
            }
        })
    }
}

/// fmi2Get*Status: the `value` pointer checked (NULL, alignment), then `body`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn status_out<M: FmuModel, T>(
    c: fmi2Component,
    function: Function,
    value: *mut T,
    body: impl FnOnce(&mut Instance<M>, &mut T) -> fmi2Status,
) -> fmi2Status {
    unsafe {
        call::<M>(c, function, |inst| match ffi::out(value) {
            Ok(value) => body(inst, value),
            Err(e) => bad_pointer(inst, function, "value", 1, e),
        })
    }
}

//! The FMI 3.0 Model Exchange functions (spec 3.2) of an instance made by
//! fmi3InstantiateModelExchange: the FMI 2.0 Model Exchange code ([`crate::model_exchange`])
//! behind FMI 3.0's arguments, each checked in the row of the one table ([`crate::fsm`]) of
//! the FMI 2.0 function that does the same (fmi3UpdateDiscreteStates: fmi2NewDiscreteStates,
//! fmi3GetContinuousStateDerivatives: fmi2GetDerivatives, ...; the two counts, FMI 3.0's only,
//! have rows of their own). For what this layer offers (no event indicators, no clocks, no
//! discrete states) FMI 3.0's Model Exchange state machine has the same cells as FMI 2.0's.
//!
//! fmi3EnterEventMode and fmi3UpdateDiscreteStates are Co-Simulation functions too (with
//! event mode): in a Co-Simulation instance they keep their refusal "no event mode"
//! (`hasEventMode="false"`); the other functions here are refused there as Model Exchange
//! functions by the table's interface check.
//!
//! # Safety (of every `unsafe fn` here)
//! As for [`super::shims`]: `instance` is NULL or an instance of the same model type made by
//! an fmi3Instantiate* function and not yet freed; arrays have as many elements as their
//! length says; calls on one instance are not concurrent.

use fmi2::{fmi2Boolean, fmi2False, fmi2OK, fmi2Status};
use fmi3::{fmi3Boolean, fmi3Float64, fmi3Instance, fmi3Status};
use fmu_model::FmuModel;

use super::shims::{call3, unsupported};
use crate::ffi;
use crate::fsm::{Function, Interface};
use crate::instance::Instance;
use crate::model_exchange::NOTHING_TO_UPDATE;

/// Why a Co-Simulation instance refuses event mode.
const NO_EVENT_MODE: &str = "this FMU has no event mode in Co-Simulation (hasEventMode=\"false\")";

/// The interface of a non-NULL instance.
///
/// # Safety
/// See the module documentation.
unsafe fn interface_of<M: FmuModel>(instance: fmi3Instance) -> Option<Interface> {
    // SAFETY: the caller's promise: NULL or a live `Instance<M>`, not used concurrently.
    (!instance.is_null()).then(|| unsafe { (*instance.cast::<Instance<M>>()).interface })
}

/// `fmi3EnterEventMode` (spec 3.2.2): FMI 2.0's fmi2EnterEventMode.
///
/// # Safety
/// See the module documentation.
pub unsafe fn enter_event_mode<M: FmuModel>(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        if interface_of::<M>(instance) == Some(Interface::CoSimulation) {
            return unsupported::<M>(
                instance,
                Function::Reset,
                "fmi3EnterEventMode",
                NO_EVENT_MODE,
            );
        }
        call3::<M>(instance, Function::EnterEventMode, |inst, _| inst.enter_event_mode())
    }
}

/// `fmi3UpdateDiscreteStates` (spec 3.2.3): FMI 2.0's fmi2NewDiscreteStates, its event info
/// spread over FMI 3.0's six out-arguments (all checked before any is written).
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn update_discrete_states<M: FmuModel>(
    instance: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    let function = "fmi3UpdateDiscreteStates";
    unsafe {
        if interface_of::<M>(instance) == Some(Interface::CoSimulation) {
            return unsupported::<M>(instance, Function::Reset, function, NO_EVENT_MODE);
        }
        call3::<M>(instance, Function::NewDiscreteStates, |inst, _| {
            let outs = (
                ffi::out(discrete_states_need_update),
                ffi::out(terminate_simulation),
                ffi::out(nominals_changed),
                ffi::out(values_changed),
                ffi::out(next_event_time_defined),
                ffi::out(next_event_time),
            );
            let (Ok(need), Ok(terminate), Ok(nominals), Ok(values), Ok(defined), Ok(next)) = outs
            else {
                return inst.refuse(&format!(
                    "{function}: discreteStatesNeedUpdate, terminateSimulation, \
                     nominalsOfContinuousStatesChanged, valuesOfContinuousStatesChanged, \
                     nextEventTimeDefined and nextEventTime must be valid pointers"
                ));
            };
            let mut info = NOTHING_TO_UPDATE;
            let s = inst.new_discrete_states(&mut info);
            if s == fmi2OK {
                *need = info.newDiscreteStatesNeeded != 0;
                *terminate = info.terminateSimulation != 0;
                *nominals = info.nominalsOfContinuousStatesChanged != 0;
                *values = info.valuesOfContinuousStatesChanged != 0;
                *defined = info.nextEventTimeDefined != 0;
                *next = info.nextEventTime;
            }
            s
        })
    }
}

/// `fmi3EnterContinuousTimeMode` (spec 3.2.3).
///
/// # Safety
/// See the module documentation.
pub unsafe fn enter_continuous_time_mode<M: FmuModel>(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        call3::<M>(instance, Function::EnterContinuousTimeMode, |inst, _| {
            inst.enter_continuous_time_mode()
        })
    }
}

/// `fmi3CompletedIntegratorStep` (spec 3.2.3): never an event, never termination.
///
/// # Safety
/// See the module documentation.
pub unsafe fn completed_integrator_step<M: FmuModel>(
    instance: fmi3Instance,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    unsafe {
        call3::<M>(instance, Function::CompletedIntegratorStep, |inst, _| {
            let (Ok(event), Ok(terminate)) =
                (ffi::out(enter_event_mode), ffi::out(terminate_simulation))
            else {
                return inst.refuse(
                    "fmi3CompletedIntegratorStep: enterEventMode and terminateSimulation must be \
                     valid pointers",
                );
            };
            let (mut e, mut t) = (fmi2False as fmi2Boolean, fmi2False as fmi2Boolean);
            let s = inst.completed_integrator_step(&mut e, &mut t);
            (*event, *terminate) = (e != 0, t != 0);
            s
        })
    }
}

/// `fmi3SetTime` (spec 3.2.3).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_time<M: FmuModel>(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    unsafe { call3::<M>(instance, Function::SetTime, |inst, _| inst.set_time(time)) }
}

/// `fmi3SetContinuousStates` (spec 3.2.3).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_continuous_states<M: FmuModel>(
    instance: fmi3Instance,
    x: *const fmi3Float64,
    n: usize,
) -> fmi3Status {
    unsafe {
        call3::<M>(instance, Function::SetContinuousStates, |inst, _| match ffi::slice(x, n) {
            Ok(x) => inst.set_continuous_states(x),
            Err(e) => inst.refuse(&format!(
                "fmi3SetContinuousStates: {}",
                e.describe("continuousStates[]", n)
            )),
        })
    }
}

/// The vector getters: `row`'s function writes `n` values to `values` through `body`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn vector_out<M: FmuModel>(
    instance: fmi3Instance,
    row: Function,
    function: &'static str,
    argument: &'static str,
    values: *mut fmi3Float64,
    n: usize,
    body: impl FnOnce(&mut Instance<M>, &mut [f64]) -> fmi2Status,
) -> fmi3Status {
    unsafe {
        call3::<M>(instance, row, |inst, _| match ffi::slice_mut(values, n) {
            Ok(values) => body(inst, values),
            Err(e) => inst.refuse(&format!("{function}: {}", e.describe(argument, n))),
        })
    }
}

/// `fmi3GetNumberOfContinuousStates` and `fmi3GetNumberOfEventIndicators` (spec 3.2.4):
/// the state vector's length, and 0 (no event indicators, docs/model-exchange.md).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_number<M: FmuModel>(
    instance: fmi3Instance,
    row: Function,
    n: *mut usize,
) -> fmi3Status {
    unsafe {
        call3::<M>(instance, row, |inst, _| match ffi::out(n) {
            Ok(n) => {
                *n = match row {
                    Function::GetNumberOfContinuousStates => inst.table.state_count(),
                    _ => 0,
                };
                fmi2OK
            }
            Err(e) => inst.refuse(&format!("{}: {}", row.name(), e.describe("number", 1))),
        })
    }
}

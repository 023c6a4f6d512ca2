//! The FMI 2.0 state machines as one table: Co-Simulation (spec section 4.2.4, "State
//! Machine of Calling Sequence from Master to Slave") and Model Exchange (section 3.2.3,
//! "State Machine of Calling Sequence"), whose states instantiated, initializationMode,
//! terminated, error and fatal are the same, with Model Exchange's eventMode and
//! continuousTimeMode beside Co-Simulation's step states. A function of one interface only
//! (fmi2DoStep, fmi2GetDerivatives, ...) is refused in an instance of the other
//! ([`interface_refusal`]) before the table is read.
//!
//! Every instance is in one [`State`]; every `fmi2*` function that takes an instance is an
//! [`Function`]; [`allowed`] says whether the function may be called in the state. Each
//! entry point checks it first and answers fmi2Error, with a message naming the call and the
//! state, when it may not. The state "start and end" of the spec is not an instance state
//! (there is no instance yet, or no more): fmi2Instantiate, fmi2GetTypesPlatform and
//! fmi2GetVersion take no instance and are not in the table.
//!
//! FMI 3.0 uses the same table ([`crate::fmi3_api`]): each `fmi3*` function in the row of the
//! FMI 2.0 function that does the same; fmi3GetNumberOfContinuousStates and
//! fmi3GetNumberOfEventIndicators, which FMI 2.0 lacks, have rows of their own.
//!
//! Two deliberate readings of the spec are written down here, where they take effect:
//! - fmi2FreeInstance is accepted in the fatal state too. The spec's table leaves it out
//!   (fmi2Fatal means "no further call"), but it returns nothing, so refusing it could only
//!   leak the instance; and this layer keeps no state shared between instances that a
//!   caught panic could have corrupted.
//! - stepInProgress and stepCanceled are never entered: fmi2DoStep always runs synchronously
//!   (`canRunAsynchronuously="false"`), so it never returns fmi2Pending. They are in the table
//!   anyway, as the spec has them.

use serde::{Deserialize, Serialize};

/// The state of an instance (spec 4.2.4; "slaveInitialized" is split into its sub-states).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset: parameters and start values may be set.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// An asynchronous fmi2DoStep is running (never entered by this layer).
    StepInProgress,
    /// fmi2DoStep returned fmi2Discard: the model asked to terminate.
    StepFailed,
    /// fmi2CancelStep stopped an asynchronous step (never entered by this layer).
    StepCanceled,
    /// After fmi2Terminate.
    Terminated,
    /// A call returned fmi2Error from the model's side: only fmi2Reset, fmi2SetFMUstate,
    /// fmi2FreeInstance (and getters, for debugging) remain.
    Error,
    /// A call returned fmi2Fatal (a model's fatal error or a caught panic).
    Fatal,
    /// Model Exchange: after fmi2ExitInitializationMode or fmi2EnterEventMode (spec 3.2.3).
    /// Declared after the others so that the serialized form of the older states is kept.
    EventMode,
    /// Model Exchange: after fmi2EnterContinuousTimeMode, where the integrator runs.
    ContinuousTimeMode,
}

/// The two interfaces an instance can be made for (fmi2Instantiate's `fmuType`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

impl Interface {
    pub fn name(self) -> &'static str {
        match self {
            Interface::CoSimulation => "fmi2CoSimulation",
            Interface::ModelExchange => "fmi2ModelExchange",
        }
    }
}

impl State {
    /// Every state, in the table's column order.
    pub const ALL: [State; 11] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
        State::EventMode,
        State::ContinuousTimeMode,
    ];

    /// Whether an instance of `interface` can be in this state.
    pub fn belongs_to(self, interface: Interface) -> bool {
        match self {
            State::StepComplete
            | State::StepInProgress
            | State::StepFailed
            | State::StepCanceled => interface == Interface::CoSimulation,
            State::EventMode | State::ContinuousTimeMode => interface == Interface::ModelExchange,
            _ => true,
        }
    }

    /// The spec's name of the state, for messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
            State::EventMode => "eventMode",
            State::ContinuousTimeMode => "continuousTimeMode",
        }
    }
}

/// The `fmi2*` functions that take an instance (the rows of the table).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetEventIndicators,
    GetContinuousStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
    /// FMI 3.0 only (spec 3.2.4): FMI 2.0 has the counts in modelDescription.xml alone.
    GetNumberOfContinuousStates,
    GetNumberOfEventIndicators,
}

impl Function {
    /// Every function, in the table's row order.
    pub const ALL: [Function; 43] = [
        Function::SetDebugLogging,
        Function::FreeInstance,
        Function::SetupExperiment,
        Function::EnterInitializationMode,
        Function::ExitInitializationMode,
        Function::Terminate,
        Function::Reset,
        Function::GetReal,
        Function::GetInteger,
        Function::GetBoolean,
        Function::GetString,
        Function::SetReal,
        Function::SetInteger,
        Function::SetBoolean,
        Function::SetString,
        Function::GetFMUstate,
        Function::SetFMUstate,
        Function::FreeFMUstate,
        Function::SerializedFMUstateSize,
        Function::SerializeFMUstate,
        Function::DeSerializeFMUstate,
        Function::GetDirectionalDerivative,
        Function::SetRealInputDerivatives,
        Function::GetRealOutputDerivatives,
        Function::DoStep,
        Function::CancelStep,
        Function::GetStatus,
        Function::GetRealStatus,
        Function::GetIntegerStatus,
        Function::GetBooleanStatus,
        Function::GetStringStatus,
        Function::EnterEventMode,
        Function::NewDiscreteStates,
        Function::EnterContinuousTimeMode,
        Function::CompletedIntegratorStep,
        Function::SetTime,
        Function::SetContinuousStates,
        Function::GetEventIndicators,
        Function::GetContinuousStates,
        Function::GetDerivatives,
        Function::GetNominalsOfContinuousStates,
        Function::GetNumberOfContinuousStates,
        Function::GetNumberOfEventIndicators,
    ];

    /// The interface this function belongs to, if only one (spec 3.2 Model Exchange,
    /// 4.2 Co-Simulation); `None` for the common functions of spec 2.1.
    pub fn interface(self) -> Option<Interface> {
        use Function::*;
        match self {
            SetRealInputDerivatives
            | GetRealOutputDerivatives
            | DoStep
            | CancelStep
            | GetStatus
            | GetRealStatus
            | GetIntegerStatus
            | GetBooleanStatus
            | GetStringStatus => Some(Interface::CoSimulation),
            EnterEventMode
            | NewDiscreteStates
            | EnterContinuousTimeMode
            | CompletedIntegratorStep
            | SetTime
            | SetContinuousStates
            | GetEventIndicators
            | GetContinuousStates
            | GetDerivatives
            | GetNominalsOfContinuousStates
            | GetNumberOfContinuousStates
            | GetNumberOfEventIndicators => Some(Interface::ModelExchange),
            _ => None,
        }
    }

    /// The C name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Function::SetDebugLogging => "fmi2SetDebugLogging",
            Function::FreeInstance => "fmi2FreeInstance",
            Function::SetupExperiment => "fmi2SetupExperiment",
            Function::EnterInitializationMode => "fmi2EnterInitializationMode",
            Function::ExitInitializationMode => "fmi2ExitInitializationMode",
            Function::Terminate => "fmi2Terminate",
            Function::Reset => "fmi2Reset",
            Function::GetReal => "fmi2GetReal",
            Function::GetInteger => "fmi2GetInteger",
            Function::GetBoolean => "fmi2GetBoolean",
            Function::GetString => "fmi2GetString",
            Function::SetReal => "fmi2SetReal",
            Function::SetInteger => "fmi2SetInteger",
            Function::SetBoolean => "fmi2SetBoolean",
            Function::SetString => "fmi2SetString",
            Function::GetFMUstate => "fmi2GetFMUstate",
            Function::SetFMUstate => "fmi2SetFMUstate",
            Function::FreeFMUstate => "fmi2FreeFMUstate",
            Function::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Function::SerializeFMUstate => "fmi2SerializeFMUstate",
            Function::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Function::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Function::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Function::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Function::DoStep => "fmi2DoStep",
            Function::CancelStep => "fmi2CancelStep",
            Function::GetStatus => "fmi2GetStatus",
            Function::GetRealStatus => "fmi2GetRealStatus",
            Function::GetIntegerStatus => "fmi2GetIntegerStatus",
            Function::GetBooleanStatus => "fmi2GetBooleanStatus",
            Function::GetStringStatus => "fmi2GetStringStatus",
            Function::EnterEventMode => "fmi2EnterEventMode",
            Function::NewDiscreteStates => "fmi2NewDiscreteStates",
            Function::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Function::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Function::SetTime => "fmi2SetTime",
            Function::SetContinuousStates => "fmi2SetContinuousStates",
            Function::GetEventIndicators => "fmi2GetEventIndicators",
            Function::GetContinuousStates => "fmi2GetContinuousStates",
            Function::GetDerivatives => "fmi2GetDerivatives",
            Function::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
            Function::GetNumberOfContinuousStates => "fmi3GetNumberOfContinuousStates",
            Function::GetNumberOfEventIndicators => "fmi3GetNumberOfEventIndicators",
        }
    }
}

/// One row of the table: whether the function may be called in each state, in the column
/// order of [`State::ALL`].
type Row = [bool; 11];

const Y: bool = true;
const N: bool = false;

/// The table, row by row as in the spec's table of section 4.2.4. Where the spec restricts a
/// call to some variables (its footnotes on fmi2Get*/fmi2Set*), the row says whether the call
/// is possible at all; [`crate::values`] applies the per-variable rule.
const fn row(function: Function) -> Row {
    use Function::*;
    #[rustfmt::skip]
    let row = match function {
        // Co-Simulation (4.2.4) in columns Inst..Fatal, Model Exchange (3.2.3) in Inst, Init,
        // Term, Err, Fatal and its own Evnt, Cont. A function of one interface only is
        // refused in the other's instances before this table is read (interface_refusal).
        //                                   Inst Init Cmpl Prog Fail Canc Term Err  Fatal Evnt Cont
        SetDebugLogging                   => [Y,   Y,   Y,   Y,   Y,   Y,   Y,   Y,   N,    Y,   Y],
        FreeInstance                      => [Y,   Y,   Y,   N,   Y,   Y,   Y,   Y,   Y,    Y,   Y],
        SetupExperiment                   => [Y,   N,   N,   N,   N,   N,   N,   N,   N,    N,   N],
        EnterInitializationMode           => [Y,   N,   N,   N,   N,   N,   N,   N,   N,    N,   N],
        ExitInitializationMode            => [N,   Y,   N,   N,   N,   N,   N,   N,   N,    N,   N],
        Terminate                         => [N,   N,   Y,   N,   Y,   N,   N,   N,   N,    Y,   Y],
        Reset                             => [Y,   Y,   Y,   N,   Y,   Y,   Y,   Y,   N,    Y,   Y],
        GetReal | GetInteger | GetBoolean
        | GetString                       => [N,   Y,   Y,   N,   Y,   Y,   Y,   Y,   N,    Y,   Y],
        SetReal                           => [Y,   Y,   Y,   N,   N,   N,   N,   N,   N,    Y,   Y],
        SetInteger | SetBoolean
        | SetString                       => [Y,   Y,   Y,   N,   N,   N,   N,   N,   N,    Y,   N],
        GetFMUstate                       => [Y,   Y,   Y,   N,   Y,   Y,   Y,   Y,   N,    Y,   Y],
        SetFMUstate | FreeFMUstate
        | SerializedFMUstateSize
        | SerializeFMUstate
        | DeSerializeFMUstate             => [Y,   Y,   Y,   N,   Y,   Y,   Y,   Y,   N,    Y,   Y],
        GetDirectionalDerivative          => [N,   Y,   Y,   N,   Y,   Y,   Y,   Y,   N,    Y,   Y],
        SetRealInputDerivatives           => [Y,   Y,   Y,   N,   N,   N,   N,   N,   N,    N,   N],
        GetRealOutputDerivatives          => [N,   N,   Y,   N,   Y,   Y,   Y,   Y,   N,    N,   N],
        DoStep                            => [N,   N,   Y,   N,   N,   N,   N,   N,   N,    N,   N],
        CancelStep                        => [N,   N,   N,   Y,   N,   N,   N,   N,   N,    N,   N],
        GetStatus | GetRealStatus | GetIntegerStatus
        | GetBooleanStatus
        | GetStringStatus                 => [N,   N,   Y,   Y,   Y,   N,   Y,   N,   N,    N,   N],
        EnterEventMode                    => [N,   N,   N,   N,   N,   N,   N,   N,   N,    Y,   Y],
        NewDiscreteStates                 => [N,   N,   N,   N,   N,   N,   N,   N,   N,    Y,   N],
        EnterContinuousTimeMode           => [N,   N,   N,   N,   N,   N,   N,   N,   N,    Y,   N],
        CompletedIntegratorStep           => [N,   N,   N,   N,   N,   N,   N,   N,   N,    N,   Y],
        SetTime                           => [N,   N,   N,   N,   N,   N,   N,   N,   N,    Y,   Y],
        SetContinuousStates               => [N,   N,   N,   N,   N,   N,   N,   N,   N,    N,   Y],
        GetEventIndicators | GetContinuousStates
        | GetDerivatives                  => [N,   Y,   N,   N,   N,   N,   Y,   Y,   N,    Y,   Y],
        GetNominalsOfContinuousStates     => [Y,   N,   N,   N,   N,   N,   Y,   Y,   N,    Y,   Y],
        // FMI 3.0 only (spec 3.2.4, its table of section 3.2): wherever the instance exists
        // and is not fatal.
        GetNumberOfContinuousStates
        | GetNumberOfEventIndicators      => [Y,   Y,   N,   N,   N,   N,   Y,   Y,   N,    Y,   Y],
    };
    row
}

const fn column(state: State) -> usize {
    match state {
        State::Instantiated => 0,
        State::InitializationMode => 1,
        State::StepComplete => 2,
        State::StepInProgress => 3,
        State::StepFailed => 4,
        State::StepCanceled => 5,
        State::Terminated => 6,
        State::Error => 7,
        State::Fatal => 8,
        State::EventMode => 9,
        State::ContinuousTimeMode => 10,
    }
}

/// Whether `function` may be called on an instance in `state` (spec 4.2.4). Inlined: with
/// the function known at the call site the row is a constant and the check one lookup.
#[inline]
pub const fn allowed(function: Function, state: State) -> bool {
    row(function)[column(state)]
}

/// The states in which `function` may be called, for messages.
pub fn allowed_states(function: Function) -> impl Iterator<Item = State> {
    State::ALL.into_iter().filter(move |&state| allowed(function, state))
}

/// Whether `function` belongs to `interface` (or to both). Inlined, as [`allowed`].
#[inline]
pub fn belongs(function: Function, interface: Interface) -> bool {
    match function.interface() {
        Some(own) => own == interface,
        None => true,
    }
}

/// Why `function` can not be called on an instance of `interface` at all, or `None` when it
/// belongs to that interface (or to both).
#[cold]
pub fn interface_refusal(function: Function, interface: Interface) -> Option<String> {
    if belongs(function, interface) {
        return None;
    }
    let own = function.interface()?;
    let kind = match own {
        Interface::CoSimulation => "Co-Simulation",
        Interface::ModelExchange => "Model Exchange",
    };
    Some(format!(
        "{} is a {kind} function, but this instance was made with fmuType {}",
        function.name(),
        interface.name()
    ))
}

/// The message for a call in the wrong state.
pub fn wrong_state_message(function: Function, state: State) -> String {
    let section = if state.belongs_to(Interface::CoSimulation) { "4.2.4" } else { "3.2.3" };
    let section = match function.interface() {
        Some(Interface::ModelExchange) => "3.2.3",
        Some(Interface::CoSimulation) => "4.2.4",
        None => section,
    };
    let allowed: Vec<&str> = allowed_states(function).map(State::name).collect();
    format!(
        "{} is not allowed in state {} (FMI 2.0 section {section}); allowed in: {}",
        function.name(),
        state.name(),
        allowed.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn states_of(function: Function) -> Vec<State> {
        allowed_states(function).collect()
    }

    #[test]
    fn do_step_only_in_step_complete() {
        assert_eq!(states_of(Function::DoStep), vec![State::StepComplete]);
    }

    #[test]
    fn error_state_allows_recovery_and_debug_reads_only() {
        // Spec 2.1.3 (fmi2Error): restore a state with fmi2SetFMUstate, or fmi2Reset, or
        // fmi2FreeInstance; getters for debugging.
        for f in [
            Function::Reset,
            Function::FreeInstance,
            Function::SetFMUstate,
            Function::GetFMUstate,
            Function::DeSerializeFMUstate,
            Function::GetReal,
            Function::GetString,
            Function::SetDebugLogging,
        ] {
            assert!(allowed(f, State::Error), "{f:?} must be allowed in error");
        }
        for f in [
            Function::DoStep,
            Function::Terminate,
            Function::SetReal,
            Function::SetString,
            Function::SetupExperiment,
            Function::EnterInitializationMode,
            Function::ExitInitializationMode,
            Function::GetStatus,
        ] {
            assert!(!allowed(f, State::Error), "{f:?} must be refused in error");
        }
    }

    #[test]
    fn fatal_state_allows_only_free_instance() {
        for f in Function::ALL {
            assert_eq!(allowed(f, State::Fatal), f == Function::FreeInstance, "{f:?} in fatal");
        }
    }

    #[test]
    fn setters_refused_after_termination_and_failure() {
        for state in [State::StepFailed, State::Terminated, State::Error, State::Fatal] {
            assert!(!allowed(Function::SetReal, state));
            assert!(!allowed(Function::SetInteger, state));
        }
    }

    #[test]
    fn getters_refused_before_initialization_mode() {
        assert!(!allowed(Function::GetReal, State::Instantiated));
        assert!(allowed(Function::GetReal, State::InitializationMode));
    }

    #[test]
    fn setup_and_initialization_sequence() {
        assert_eq!(states_of(Function::SetupExperiment), vec![State::Instantiated]);
        assert_eq!(states_of(Function::EnterInitializationMode), vec![State::Instantiated]);
        assert_eq!(states_of(Function::ExitInitializationMode), vec![State::InitializationMode]);
        assert_eq!(
            states_of(Function::Terminate),
            vec![
                State::StepComplete,
                State::StepFailed,
                State::EventMode,
                State::ContinuousTimeMode
            ]
        );
    }

    #[test]
    fn cancel_step_only_while_a_step_runs() {
        assert_eq!(states_of(Function::CancelStep), vec![State::StepInProgress]);
    }

    #[test]
    fn every_function_has_a_unique_name_and_a_state() {
        let mut names: Vec<&str> = Function::ALL.iter().map(|f| f.name()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), Function::ALL.len());
        for f in Function::ALL {
            assert!(!states_of(f).is_empty(), "{f:?} is never allowed");
        }
    }

    #[test]
    fn model_exchange_modes_follow_section_3_2_3() {
        use Function::*;
        assert_eq!(states_of(SetContinuousStates), vec![State::ContinuousTimeMode]);
        assert_eq!(states_of(CompletedIntegratorStep), vec![State::ContinuousTimeMode]);
        assert_eq!(states_of(NewDiscreteStates), vec![State::EventMode]);
        assert_eq!(states_of(EnterContinuousTimeMode), vec![State::EventMode]);
        assert_eq!(states_of(SetTime), vec![State::EventMode, State::ContinuousTimeMode]);
        // Discrete variables only in event mode, continuous inputs in both modes.
        assert!(allowed(SetReal, State::ContinuousTimeMode));
        assert!(!allowed(SetInteger, State::ContinuousTimeMode));
        assert!(allowed(SetInteger, State::EventMode));
        for f in [GetDerivatives, GetContinuousStates, GetEventIndicators] {
            assert!(!allowed(f, State::Instantiated), "{f:?} before initialization");
            assert!(allowed(f, State::InitializationMode), "{f:?} in initialization");
        }
        assert!(allowed(GetNominalsOfContinuousStates, State::Instantiated));
    }

    #[test]
    fn the_fmi3_counts_exist_wherever_the_instance_is_usable() {
        for f in [Function::GetNumberOfContinuousStates, Function::GetNumberOfEventIndicators] {
            assert_eq!(f.interface(), Some(Interface::ModelExchange));
            for state in State::ALL.into_iter().filter(|s| s.belongs_to(Interface::ModelExchange)) {
                assert_eq!(allowed(f, state), state != State::Fatal, "{f:?} in {state:?}");
            }
        }
    }

    #[test]
    fn functions_of_one_interface_are_refused_in_the_other() {
        let me = Interface::ModelExchange;
        let cs = Interface::CoSimulation;
        assert!(interface_refusal(Function::DoStep, me).unwrap().contains("Co-Simulation"));
        assert!(interface_refusal(Function::DoStep, cs).is_none());
        let refusal = interface_refusal(Function::GetDerivatives, cs).unwrap();
        assert!(refusal.contains("Model Exchange") && refusal.contains("fmi2CoSimulation"));
        for f in [Function::GetReal, Function::Reset, Function::GetFMUstate] {
            assert!(interface_refusal(f, me).is_none() && interface_refusal(f, cs).is_none());
        }
        // No state of one interface's own is a state of the other.
        for state in State::ALL {
            assert!(state.belongs_to(me) || state.belongs_to(cs));
        }
        assert!(!State::StepComplete.belongs_to(me) && !State::EventMode.belongs_to(cs));
    }

    #[test]
    fn message_names_call_and_state() {
        let message = wrong_state_message(Function::DoStep, State::Instantiated);
        assert!(message.contains("fmi2DoStep"));
        assert!(message.contains("instantiated"));
        assert!(message.contains("stepComplete"));
    }
}

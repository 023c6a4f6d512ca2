//! The FMI 2.0 Model Exchange calls (spec 3.2) of an instance made with fmuType
//! fmi2ModelExchange, in safe Rust: time, the continuous states and their derivatives, the
//! nominals, and the mode changes of the state machine of section 3.2.3 (the table is
//! [`crate::fsm`]'s, checked before any of these runs).
//!
//! What this layer's Model Exchange models are (docs/model-exchange.md): continuous states
//! without event indicators (`numberOfEventIndicators="0"`), no time events, no discrete
//! states; inputs change only where the importer sets them, between integrator steps or in
//! event mode. So fmi2NewDiscreteStates has nothing to update and fmi2CompletedIntegratorStep
//! never asks for an event.

use fmi2::{fmi2Boolean, fmi2Error, fmi2EventInfo, fmi2False, fmi2OK, fmi2Status};
use fmu_model::FmuModel;

use crate::clock::Clock;
use crate::fsm::{Function, State};
use crate::instance::Instance;
use crate::logging::LOG_CALLS;

/// What every event iteration of this layer's models reports: every flag false, no next
/// event time.
pub(crate) const NOTHING_TO_UPDATE: fmi2EventInfo = fmi2EventInfo {
    newDiscreteStatesNeeded: fmi2False as fmi2Boolean,
    terminateSimulation: fmi2False as fmi2Boolean,
    nominalsOfContinuousStatesChanged: fmi2False as fmi2Boolean,
    valuesOfContinuousStatesChanged: fmi2False as fmi2Boolean,
    nextEventTimeDefined: fmi2False as fmi2Boolean,
    nextEventTime: 0.0,
};

impl<M: FmuModel> Instance<M> {
    /// A vector argument of `function` whose length `n` is not the number of states
    /// (`expected`): fmi2Error naming both, the state unchanged.
    fn check_length(&self, function: Function, what: &str, n: usize, expected: usize) -> bool {
        if n == expected {
            return true;
        }
        self.refuse(&format!(
            "{}: {what} has {n} elements, but this FMU has {expected} (modelDescription.xml)",
            function.name()
        ));
        false
    }

    /// fmi2SetTime (spec 3.2.1): the independent variable, for the next evaluations.
    pub fn set_time(&mut self, time: f64) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || format!("fmi2SetTime(time={time})"));
        if !time.is_finite() {
            return self.refuse(&format!("fmi2SetTime: time {time} is not finite"));
        }
        self.layer.clock = Clock::new(time);
        fmi2OK
    }

    /// fmi2EnterEventMode (spec 3.2.2).
    pub fn enter_event_mode(&mut self) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || "fmi2EnterEventMode()".to_string());
        self.layer.state = State::EventMode;
        fmi2OK
    }

    /// fmi2NewDiscreteStates (spec 3.2.2): no discrete states, no time events, nothing that
    /// changes the continuous states at an event: [`NOTHING_TO_UPDATE`].
    pub fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || "fmi2NewDiscreteStates()".to_string());
        *info = NOTHING_TO_UPDATE;
        fmi2OK
    }

    /// fmi2EnterContinuousTimeMode (spec 3.2.2).
    pub fn enter_continuous_time_mode(&mut self) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || "fmi2EnterContinuousTimeMode()".to_string());
        self.layer.state = State::ContinuousTimeMode;
        fmi2OK
    }

    /// fmi2CompletedIntegratorStep (spec 3.2.2): no event indicators and no step events, so
    /// neither an event nor termination is asked for (`completedIntegratorStepNotNeeded`).
    pub fn completed_integrator_step(
        &mut self,
        enter_event_mode: &mut fmi2Boolean,
        terminate_simulation: &mut fmi2Boolean,
    ) -> fmi2Status {
        self.log.info_with(LOG_CALLS, || "fmi2CompletedIntegratorStep()".to_string());
        *enter_event_mode = fmi2False as fmi2Boolean;
        *terminate_simulation = fmi2False as fmi2Boolean;
        fmi2OK
    }

    /// fmi2SetContinuousStates (spec 3.2.2): the whole vector, checked for its length and
    /// for finite values before the model sees it; then the outputs follow.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> fmi2Status {
        let function = Function::SetContinuousStates;
        if !self.check_length(function, "x[]", x.len(), self.table.state_count()) {
            return fmi2Error;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return self.refuse(&format!(
                "fmi2SetContinuousStates: x[{i}] = {} ({}) is not finite; nothing was set",
                x[i],
                self.state_name(i)
            ));
        }
        self.model.set_continuous_states(x);
        self.outputs_changed();
        fmi2OK
    }

    /// fmi2GetContinuousStates (spec 3.2.2).
    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> fmi2Status {
        let function = Function::GetContinuousStates;
        if !self.check_length(function, "x[]", x.len(), self.table.state_count()) {
            return fmi2Error;
        }
        self.model.continuous_states(x);
        fmi2OK
    }

    /// fmi2GetDerivatives (spec 3.2.2): the model's derivatives; a non-finite one (inputs or
    /// parameters beyond any physical range) is fmi2Error naming it, so that the integrator
    /// stops instead of propagating NaN.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> fmi2Status {
        let function = Function::GetDerivatives;
        if !self.check_length(function, "derivatives[]", dx.len(), self.table.state_count()) {
            return fmi2Error;
        }
        self.model.derivatives(dx);
        if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
            return self.refuse(&format!(
                "fmi2GetDerivatives: the derivative of {} is {}: inputs or parameters out of \
                 any physical range",
                self.state_name(i),
                dx[i]
            ));
        }
        fmi2OK
    }

    /// fmi2GetEventIndicators (spec 3.2.2): there are none, so only `ni = 0` is right.
    pub fn get_event_indicators(&mut self, indicators: &mut [f64]) -> fmi2Status {
        let function = Function::GetEventIndicators;
        if !self.check_length(function, "eventIndicators[]", indicators.len(), 0) {
            return fmi2Error;
        }
        fmi2OK
    }

    /// fmi2GetNominalsOfContinuousStates (spec 3.2.2): the declared nominals.
    pub fn get_nominals(&mut self, nominals: &mut [f64]) -> fmi2Status {
        let function = Function::GetNominalsOfContinuousStates;
        if !self.check_length(function, "x_nominal[]", nominals.len(), self.table.nominals.len()) {
            return fmi2Error;
        }
        nominals.copy_from_slice(&self.table.nominals);
        fmi2OK
    }

    /// The name of continuous state `i`, for messages.
    fn state_name(&self, i: usize) -> String {
        let states = fmu_model::continuous_states(
            &self.table.entries.iter().map(|e| e.variable.clone()).collect::<Vec<_>>(),
        );
        states
            .get(i)
            .map_or_else(|| format!("state {i}"), |&(s, _)| self.table.entries[s].name().into())
    }
}

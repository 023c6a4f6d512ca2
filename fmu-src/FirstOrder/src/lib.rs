//! FirstOrder: a first-order lag as an FMI 2.0 Co-Simulation FMU, the test model of the
//! export layer (`fmi-export`).
//!
//! `y' = (k (u + u_sat) - y) / tau`, integrated exactly over each communication step with the
//! inputs held (zero-order hold), so that tests can compare `y` with the analytic solution.
//! Besides the lag it has one variable of every kind the layer handles: a tunable parameter,
//! a saturating input, an Integer output, a Boolean test hook that panics, a String parameter.
#![deny(unsafe_code)]

use fmu_model::{
    DefaultExperiment, FmuModel, InstantiationContext, Log, ModelError, ModelInfo, ModelResult,
    StepOutcome, StepRequest, ValueReference, Variable,
};
use serde::{Deserialize, Serialize};

/// The value references.
pub mod vr {
    use fmu_model::ValueReference;

    pub const U: ValueReference = 0;
    pub const K: ValueReference = 1;
    pub const TAU: ValueReference = 2;
    pub const GAIN_OUT: ValueReference = 3;
    pub const Y: ValueReference = 4;
    pub const U_SAT: ValueReference = 5;
    pub const STEPS: ValueReference = 6;
    pub const TRIGGER_PANIC: ValueReference = 7;
    pub const LABEL: ValueReference = 8;
    pub const Y_OUT: ValueReference = 9;
    pub const LOG_EVERY: ValueReference = 10;
}

/// Start values and ranges: a unit lag (k = 1, tau = 1 s) from rest, the simplest case with
/// a known solution `y = 1 - exp(-t)` for a unit step of `u`.
pub mod parameters {
    /// Input `u` at start.
    pub const U_START: f64 = 0.0;
    /// Static gain k at start.
    pub const K_START: f64 = 1.0;
    /// Time constant tau at start, s.
    pub const TAU_START_S: f64 = 1.0;
    /// The smallest time constant, s. FMI's `min` is inclusive and tau must be > 0: 1 ns is
    /// far below any lag this model is used for, and exp(-h / tau) is still exact there.
    pub const TAU_MIN_S: f64 = 1e-9;
    /// Output gain at start.
    pub const GAIN_OUT_START: f64 = 1.0;
    /// Range of the saturating input `u_sat` (clamped with a warning outside).
    pub const U_SAT_MIN: f64 = -1.0;
    pub const U_SAT_MAX: f64 = 1.0;
    /// `logStep` writes every n-th step: start and range of n.
    pub const LOG_EVERY_START: i32 = 1;
    pub const LOG_EVERY_MIN: i32 = 1;
    pub const LOG_EVERY_MAX: i32 = 1_000_000;
    /// The label at start.
    pub const LABEL_START: &str = "FirstOrder";
    /// DefaultExperiment: 0 to 10 s (ten time constants) in steps of 10 ms.
    pub const STOP_TIME_S: f64 = 10.0;
    pub const STEP_SIZE_S: f64 = 0.01;
}

/// The model's own log category: one line per step.
pub const LOG_STEP: &str = "logStep";

const DOCUMENTATION: &str = r#"# FirstOrder

A first-order lag, the test model of the project's FMI export layer.

## Equations

    y' = (k * (u + u_sat) - y) / tau,     y(t0) = 0
    y_out = gain_out * y
    steps = number of completed communication steps

Each communication step [t, t + h] holds the inputs (zero-order hold) and integrates exactly:

    y(t + h) = y(t) + (k * (u + u_sat) - y(t)) * (1 - exp(-h / tau))

so that for a constant input from rest y(t) = k * (u + u_sat) * (1 - exp(-(t - t0) / tau)).

## Variables

- `u`: input, start 0.
- `u_sat`: input in [-1, 1], start 0; values outside are clamped with fmi2Warning (saturating).
- `k`: fixed parameter, start 1.
- `tau`: fixed parameter, s, start 1, min 1e-9 (must be > 0).
- `gain_out`: tunable parameter, start 1 (may be set between steps).
- `y`: output, the lag's state (no direct feedthrough).
- `y_out`: output, gain_out * y.
- `steps`: Integer output, steps completed since initialization.
- `trigger_panic`: Boolean input, start false. Test hook: when true at fmi2DoStep the model
  panics on purpose, to show that a panic becomes fmi2Fatal and never aborts the importer.
- `label`: String parameter, start "FirstOrder"; not used by the equations.
- `log_every`: Integer tunable parameter in [1, 1000000], start 1: the log category
  `logStep` writes one line every `log_every` steps.
"#;

/// The state of a FirstOrder instance: its inputs, parameters and the lag's state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FirstOrder {
    u: f64,
    u_sat: f64,
    k: f64,
    tau_s: f64,
    gain_out: f64,
    y: f64,
    steps: i32,
    trigger_panic: bool,
    label: String,
    log_every: i32,
}

impl FirstOrder {
    fn new() -> Self {
        use parameters::*;
        FirstOrder {
            u: U_START,
            u_sat: 0.0,
            k: K_START,
            tau_s: TAU_START_S,
            gain_out: GAIN_OUT_START,
            y: 0.0,
            steps: 0,
            trigger_panic: false,
            label: LABEL_START.to_string(),
            log_every: LOG_EVERY_START,
        }
    }
}

impl FmuModel for FirstOrder {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "FirstOrder",
            model_identifier: "FirstOrder",
            description: "First-order lag y' = (k (u + u_sat) - y) / tau, exact per step; the \
                          test model of the FMI export layer",
            author: "The Ciscrea FMU developers",
            version: env!("CARGO_PKG_VERSION"),
            copyright: "The Ciscrea FMU developers",
            license: "MIT OR Apache-2.0",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: parameters::STOP_TIME_S,
                tolerance: None,
                step_size: parameters::STEP_SIZE_S,
            },
            log_categories: &[(LOG_STEP, "Each step: time, input and output")],
            needs_resources: false,
            resources: Vec::new(),
            documentation: DOCUMENTATION,
        }
    }

    fn variables() -> Vec<Variable> {
        use parameters::*;
        vec![
            Variable::real(vr::U, "u", "Input of the lag")
                .input()
                .start(U_START),
            Variable::real(vr::K, "k", "Static gain")
                .parameter()
                .unit("1")
                .start(K_START),
            Variable::real(vr::TAU, "tau", "Time constant (> 0)")
                .parameter()
                .quantity("Time")
                .unit("s")
                .min(TAU_MIN_S)
                .start(TAU_START_S),
            Variable::real(
                vr::GAIN_OUT,
                "gain_out",
                "Gain of y_out (tunable between steps)",
            )
            .tunable_parameter()
            .start(GAIN_OUT_START),
            Variable::real(vr::Y, "y", "Output of the lag (its state)").output(),
            Variable::real(
                vr::U_SAT,
                "u_sat",
                "Second input, saturating: values outside [-1, 1] are clamped with a warning",
            )
            .input()
            .min(U_SAT_MIN)
            .max(U_SAT_MAX)
            .saturating()
            .start(0.0),
            Variable::integer(vr::STEPS, "steps", "Communication steps completed").output(),
            Variable::boolean(
                vr::TRIGGER_PANIC,
                "trigger_panic",
                "Test hook: the model panics at fmi2DoStep while this is true",
            )
            .input()
            .start_boolean(false),
            Variable::string(
                vr::LABEL,
                "label",
                "A free text (not used by the equations)",
            )
            .parameter()
            .start_string(LABEL_START),
            Variable::real(vr::Y_OUT, "y_out", "gain_out * y").output(),
            Variable::integer(
                vr::LOG_EVERY,
                "log_every",
                "logStep writes one line every log_every steps",
            )
            .tunable_parameter()
            .integer_range(LOG_EVERY_MIN, LOG_EVERY_MAX)
            .start_integer(LOG_EVERY_START),
        ]
    }

    fn instantiate(_context: &InstantiationContext) -> ModelResult<Self> {
        Ok(FirstOrder::new())
    }

    fn get_real(&self, vr: ValueReference) -> ModelResult<f64> {
        Ok(match vr {
            vr::U => self.u,
            vr::K => self.k,
            vr::TAU => self.tau_s,
            vr::GAIN_OUT => self.gain_out,
            vr::Y => self.y,
            vr::U_SAT => self.u_sat,
            vr::Y_OUT => self.gain_out * self.y,
            _ => return Err(ModelError::unknown_value_reference("Real", vr)),
        })
    }

    fn set_real(&mut self, vr: ValueReference, value: f64) -> ModelResult<()> {
        match vr {
            vr::U => self.u = value,
            vr::K => self.k = value,
            vr::TAU => self.tau_s = value,
            vr::GAIN_OUT => self.gain_out = value,
            vr::U_SAT => self.u_sat = value,
            _ => return Err(ModelError::unknown_value_reference("Real", vr)),
        }
        Ok(())
    }

    fn get_integer(&self, vr: ValueReference) -> ModelResult<i32> {
        match vr {
            vr::STEPS => Ok(self.steps),
            vr::LOG_EVERY => Ok(self.log_every),
            _ => Err(ModelError::unknown_value_reference("Integer", vr)),
        }
    }

    fn set_integer(&mut self, vr: ValueReference, value: i32) -> ModelResult<()> {
        match vr {
            vr::LOG_EVERY => self.log_every = value,
            _ => return Err(ModelError::unknown_value_reference("Integer", vr)),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: ValueReference) -> ModelResult<bool> {
        match vr {
            vr::TRIGGER_PANIC => Ok(self.trigger_panic),
            _ => Err(ModelError::unknown_value_reference("Boolean", vr)),
        }
    }

    fn set_boolean(&mut self, vr: ValueReference, value: bool) -> ModelResult<()> {
        match vr {
            vr::TRIGGER_PANIC => self.trigger_panic = value,
            _ => return Err(ModelError::unknown_value_reference("Boolean", vr)),
        }
        Ok(())
    }

    fn get_string(&self, vr: ValueReference) -> ModelResult<String> {
        match vr {
            vr::LABEL => Ok(self.label.clone()),
            _ => Err(ModelError::unknown_value_reference("String", vr)),
        }
    }

    fn set_string(&mut self, vr: ValueReference, value: &str) -> ModelResult<()> {
        match vr {
            vr::LABEL => self.label = value.to_string(),
            _ => return Err(ModelError::unknown_value_reference("String", vr)),
        }
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
        // The layer has checked that k and tau are finite and tau >= TAU_MIN_S.
        if self.tau_s <= 0.0 {
            return Err(ModelError::error(format!(
                "tau = {} s must be positive",
                self.tau_s
            )));
        }
        Ok(())
    }

    fn do_step(&mut self, request: &StepRequest, log: &mut dyn Log) -> ModelResult<StepOutcome> {
        if self.trigger_panic {
            panic!(
                "trigger_panic is true at t = {} s: FirstOrder panics on purpose (test hook)",
                request.time
            );
        }
        let target = self.k * (self.u + self.u_sat);
        // exp_m1 keeps 1 - exp(-h / tau) accurate for h << tau.
        let decay = (-request.step_size / self.tau_s).exp_m1();
        let y_next = self.y - (target - self.y) * decay;
        if !y_next.is_finite() {
            return Err(ModelError::error(format!(
                "y would become {y_next} at t = {} s",
                request.time + request.step_size
            )));
        }
        self.y = y_next;
        self.steps = self.steps.saturating_add(1);
        let every = u64::try_from(self.log_every.max(1)).unwrap_or(1);
        if request.step_index.checked_rem(every) == Some(0) && log.enabled(LOG_STEP) {
            log.info(
                LOG_STEP,
                &format!(
                    "step {} from t = {} s: u = {}, u_sat = {}, y = {}",
                    request.step_index, request.time, self.u, self.u_sat, self.y
                ),
            );
        }
        Ok(StepOutcome::OK)
    }
}

fmi_export::export_fmu!(FirstOrder);

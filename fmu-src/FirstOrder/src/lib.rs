//! FirstOrder: a first-order lag, the export layer's test model (see `documentation.md`).
#![deny(unsafe_code)]
use fmu_model::{FmuInterface, FmuModel, Log, ModelError, ModelResult, StepOutcome, StepRequest};
#[rustfmt::skip] // a table: one variable a line
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize, FmuInterface)]
#[fmu(documentation = "documentation.md", stop_time = 10.0, step_size = 0.01, log_category(name = "logStep", description = "Each step: time, input and output"), continuous_states = lag_state())]
pub struct FirstOrder {
    #[fmu(input, start = 0.0, description = "Input of the lag")] u: f64,
    #[fmu(parameter, unit = "1", start = 1.0, description = "Static gain")] k: f64,
    #[fmu(parameter, quantity = "Time", unit = "s", min = 1e-9, start = 1.0, description = "Time constant (> 0)")] tau: f64,
    #[fmu(tunable, start = 1.0, description = "Gain of y_out (tunable between steps)")] gain_out: f64,
    #[fmu(output, description = "Output of the lag (its state)")] y: f64,
    #[fmu(input, min = -1.0, max = 1.0, saturating, start = 0.0, description = "Second input, saturating: values outside [-1, 1] are clamped with a warning")] u_sat: f64,
    #[fmu(output, description = "Communication steps completed")] steps: i32,
    #[fmu(input, start = false, description = "Test hook: the model panics at fmi2DoStep and fmi2SetContinuousStates while this is true")] trigger_panic: bool,
    #[fmu(parameter, start = "FirstOrder", description = "A free text (not used by the equations)")] label: String,
    #[fmu(output, description = "gain_out * y")] y_out: f64,
    #[fmu(tunable, min = 1, max = 1_000_000, start = 1, description = "logStep writes one line every log_every steps")] log_every: i32,
}

/// Model Exchange's one state, the lag's output (y = x): der(x) = (k (u + u_sat) - x) / tau.
fn lag_state() -> [fmu_model::ContinuousState; 1] {
    let depends_on = ["x", "u", "u_sat"].map(String::from).to_vec();
    [("x", "1", "1/s", 1.0, "State of the lag (equal to y)", depends_on).into()]
}

impl FmuModel for FirstOrder {
    fn update_outputs(&mut self) {
        self.y_out = self.gain_out * self.y;
    }

    fn do_step(&mut self, r: &StepRequest, log: &mut dyn Log) -> ModelResult<StepOutcome> {
        let (t, end) = (r.time, r.time + r.step_size);
        if self.trigger_panic {
            panic!("trigger_panic: panics on purpose at t = {t} s");
        }
        // Exact over the step with the inputs held (exp_m1: 1 - exp(-h / tau) stays accurate).
        let decay = (-r.step_size / self.tau).exp_m1();
        let y = self.y - (self.k * (self.u + self.u_sat) - self.y) * decay;
        if !y.is_finite() {
            let message = format!("y would become {y} at t = {end} s");
            return Err(ModelError::error(message));
        }
        (self.y, self.steps) = (y, self.steps.saturating_add(1));
        if r.step_index.is_multiple_of(self.log_every as u64) && log.enabled("logStep") {
            let (i, u, u_sat) = (r.step_index, self.u, self.u_sat);
            let line = format!("step {i} from t = {t} s: u = {u}, u_sat = {u_sat}, y = {y}");
            log.info("logStep", &line);
        }
        Ok(StepOutcome::OK)
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x[0] = self.y;
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        assert!(!self.trigger_panic, "trigger_panic: panics on purpose at x = {}", x[0]);
        self.y = x[0];
    }

    fn derivatives(&self, dx: &mut [f64]) {
        dx[0] = (self.k * (self.u + self.u_sat) - self.y) / self.tau;
    }
}

fmi_export::export_fmu!(FirstOrder);

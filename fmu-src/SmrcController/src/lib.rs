//! The SMRC path-following controller as an FMI 2.0 Co-Simulation FMU (model identifier
//! `SmrcController`): `smrc_control::Controller` behind the variable contract of
//! `shared/design/fmu-interface.md`, sampled at its own period. All FMI plumbing is in
//! `fmi-export`; this crate maps value references and decides when to sample.
//!
//! Sampling (see `docs/smrc.md`, "The FMU"): sample instants are t_k = t_start + k T_s,
//! computed as a product (no accumulated sum). At fmi2DoStep(t, h), every instant in
//! [t, t + h) is computed from the inputs set for t; the outputs are held until the next
//! instant. At most [`MAX_SAMPLES_PER_STEP`] instants are computed in one step: a longer step
//! is refused (fmi2Error, nothing changed). The outputs have no direct feedthrough: the master
//! reads, after the controller's step, the command to apply to the plant over the same
//! interval.
#![deny(unsafe_code)]

pub mod variables;

use std::path::PathBuf;

use fmu_model::{
    DefaultExperiment, Experiment, FmuModel, InstantiationContext, Log, ModelError, ModelInfo,
    ModelResult, StepLimit, StepOutcome, StepRequest, ValueReference, Variable,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use smrc_control::path::{BENCHMARK, load_path, named};
use smrc_control::{Controller, ControllerOutput, ControllerParams, Measurement};

use variables::*;

/// The FMU's documentation (`documentation/index.md`).
pub const DOCUMENTATION: &str = include_str!("../documentation.md");

/// Instants within this fraction of T_s of a step's end belong to the next step (absorbs the
/// rounding of t = k h in the master), 1.
const INSTANT_TOLERANCE: f64 = 1e-6;

/// Most sample instants one fmi2DoStep computes. Every instant updates lambda and the
/// reference filter, so none can be skipped: a longer step is refused instead (by the layer,
/// through [`FmuModel::step_limit`], before anything is computed). Chosen (assumed) so that no
/// legitimate use meets it: 10^6 samples are 10^5 s of simulated time at the default 0.1 s
/// sample period, and about 0.2 s of CPU time in a release build (`docs/smrc.md`, "The FMU").
pub const MAX_SAMPLES_PER_STEP: u64 = 1_000_000;

/// The sample file shipped in `resources/`, so that `path = "file:paths/benchmark.txt"`
/// works out of the box.
pub const SAMPLE_PATH_FILE: &str = "paths/benchmark.txt";

/// The controller FMU.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SmrcController {
    params: ControllerParams,
    path_text: String,
    resource_dir: Option<PathBuf>,
    measured: Measurement,
    /// Built at exit_initialization.
    controller: Option<Controller>,
    /// The outputs of the last sample, held.
    output: Option<ControllerOutput>,
    path_length_m: f64,
    start_time_s: f64,
    /// Index k of the next sample instant.
    next_sample: u64,
    warned_sampling: bool,
}

impl SmrcController {
    fn real_parameter(vr: ValueReference) -> Option<RealAccess> {
        REAL_PARAMETERS
            .iter()
            .chain([&DEAD_ZONE_PARAMETER])
            .find(|p| p.0 == vr)
            .map(|p| p.4)
    }

    fn input_mut(&mut self, index: usize) -> &mut f64 {
        let m = &mut self.measured;
        match index {
            0..3 => &mut m.position_m[index],
            3..6 => &mut m.attitude_rad[index - 3],
            6..9 => &mut m.linear_velocity_m_s[index - 6],
            _ => &mut m.angular_velocity_rad_s[index - 9],
        }
    }

    fn input(&self, index: usize) -> f64 {
        let m = &self.measured;
        match index {
            0..3 => m.position_m[index],
            3..6 => m.attitude_rad[index - 3],
            6..9 => m.linear_velocity_m_s[index - 6],
            _ => m.angular_velocity_rad_s[index - 9],
        }
    }

    /// The held outputs, or those of a controller at rest before initialization.
    fn held(&self) -> ControllerOutput {
        self.output.unwrap_or(ControllerOutput {
            thruster_cmd: [0.0; 6],
            lambda_m: 0.0,
            lambda_dot_m_s: 0.0,
            reference_m: Vector3::zeros(),
            heading_ref_rad: 0.0,
            tracking_error_m: 0.0,
            sigma_m: 0.0,
            smrc_active: false,
            path_complete: false,
            saturated: false,
        })
    }
}

impl FmuModel for SmrcController {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "SmrcController",
            model_identifier: "SmrcController",
            description: "SMRC path-following controller for the Ciscrea AUV: PD tracking in \
                the body frame, thrust allocation, sliding mode reference conditioning of the \
                path speed; sampled at sample_period",
            author: "The Ciscrea FMU developers",
            version: env!("CARGO_PKG_VERSION"),
            copyright: "The Ciscrea FMU developers",
            license: "MIT OR Apache-2.0",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 60.0,
                tolerance: None,
                step_size: smrc_control::params::DEFAULT_SAMPLE_PERIOD_S,
            },
            log_categories: &[],
            needs_resources: false,
            resources: vec![(
                SAMPLE_PATH_FILE.to_string(),
                named::as_file(&BENCHMARK).into_bytes(),
            )],
            documentation: DOCUMENTATION,
        }
    }

    fn variables() -> Vec<Variable> {
        variables::variables()
    }

    fn instantiate(context: &InstantiationContext) -> ModelResult<Self> {
        Ok(SmrcController {
            params: ControllerParams::default(),
            path_text: BENCHMARK.name.to_string(),
            resource_dir: context.resource_dir.clone(),
            measured: Measurement::default(),
            controller: None,
            output: None,
            path_length_m: 0.0,
            start_time_s: 0.0,
            next_sample: 0,
            warned_sampling: false,
        })
    }

    fn get_real(&self, vr: ValueReference) -> ModelResult<f64> {
        let out = self.held();
        Ok(match vr {
            FIRST_INPUT..FIRST_COMMAND if (vr as usize) < INPUTS.len() => self.input(vr as usize),
            FIRST_COMMAND..LAMBDA => out.thruster_cmd[(vr - FIRST_COMMAND) as usize],
            LAMBDA => out.lambda_m,
            LAMBDA_DOT => out.lambda_dot_m_s,
            X_REF => out.reference_m.x,
            Y_REF => out.reference_m.y,
            Z_REF => out.reference_m.z,
            PSI_REF => out.heading_ref_rad,
            TRACKING_ERROR => out.tracking_error_m,
            SIGMA => out.sigma_m,
            PATH_LENGTH => self.path_length_m,
            _ => {
                let access = Self::real_parameter(vr)
                    .ok_or_else(|| ModelError::unknown_value_reference("Real", vr))?;
                let mut params = self.params;
                *access(&mut params)
            }
        })
    }

    fn set_real(&mut self, vr: ValueReference, value: f64) -> ModelResult<()> {
        if (vr as usize) < INPUTS.len() {
            *self.input_mut(vr as usize) = value;
            return Ok(());
        }
        let access = Self::real_parameter(vr)
            .ok_or_else(|| ModelError::unknown_value_reference("Real", vr))?;
        *access(&mut self.params) = value;
        Ok(())
    }

    fn get_boolean(&self, vr: ValueReference) -> ModelResult<bool> {
        let out = self.held();
        match vr {
            SMRC_ACTIVE => Ok(out.smrc_active),
            PATH_COMPLETE => Ok(out.path_complete),
            THRUST_SATURATED => Ok(out.saturated),
            SMRC_ENABLED => Ok(self.params.smrc.enabled),
            THRUST_MARGIN_ENABLED => Ok(self.params.smrc.thrust_margin_enabled),
            _ => Err(ModelError::unknown_value_reference("Boolean", vr)),
        }
    }

    fn set_boolean(&mut self, vr: ValueReference, value: bool) -> ModelResult<()> {
        match vr {
            SMRC_ENABLED => self.params.smrc.enabled = value,
            THRUST_MARGIN_ENABLED => self.params.smrc.thrust_margin_enabled = value,
            _ => return Err(ModelError::unknown_value_reference("Boolean", vr)),
        }
        Ok(())
    }

    fn get_string(&self, vr: ValueReference) -> ModelResult<String> {
        match vr {
            PATH => Ok(self.path_text.clone()),
            _ => Err(ModelError::unknown_value_reference("String", vr)),
        }
    }

    fn set_string(&mut self, vr: ValueReference, value: &str) -> ModelResult<()> {
        match vr {
            PATH => self.path_text = value.to_string(),
            _ => return Err(ModelError::unknown_value_reference("String", vr)),
        }
        Ok(())
    }

    fn enter_initialization(
        &mut self,
        experiment: &Experiment,
        _log: &mut dyn Log,
    ) -> ModelResult<()> {
        self.start_time_s = experiment.start_time;
        Ok(())
    }

    /// Checks the parameters and the path (a refusal says which parameter and what is
    /// wrong), builds the controller, and computes the initial outputs: sample 0 evaluated
    /// from the initial inputs, without advancing the path (sample 0 is computed again, from
    /// the inputs at the start time, by the first fmi2DoStep).
    fn exit_initialization(&mut self, log: &mut dyn Log) -> ModelResult<()> {
        let path = load_path(&self.path_text, self.resource_dir.as_deref()).map_err(|e| {
            ModelError::error(format!("parameter path = \"{}\": {e}", self.path_text))
        })?;
        let controller =
            Controller::new(self.params, path).map_err(|e| ModelError::error(e.to_string()))?;
        self.path_length_m = controller.path().length_m();
        let smrc = &self.params.smrc;
        if smrc.enabled && smrc.switch_amplitude_m_s < smrc.speed_nominal_m_s {
            // smrc.md, step 2: with W < speed_nominal the switching can slow the reference
            // but never stop it, so the bound may be lost on a tight curve.
            log.warning(
                "logStatusWarning",
                &format!(
                    "switch_amplitude = {} m/s is below speed_nominal = {} m/s: SMRC can not \
                     stop the reference (W >= speed_nominal is needed to hold the bound)",
                    smrc.switch_amplitude_m_s, smrc.speed_nominal_m_s
                ),
            );
        }
        if log.enabled("logEvents") {
            log.info(
                "logEvents",
                &format!(
                    "path \"{}\": {} waypoints, length {:.3} m; sample period {} s, SMRC {}",
                    self.path_text,
                    controller.path().waypoints_m().len(),
                    self.path_length_m,
                    self.params.sample_period_s,
                    if self.params.smrc.enabled {
                        "on"
                    } else {
                        "off"
                    }
                ),
            );
        }
        self.output = Some(controller.evaluate(&self.measured));
        self.controller = Some(controller);
        self.next_sample = 0;
        Ok(())
    }

    /// At most [`MAX_SAMPLES_PER_STEP`] sample instants per fmi2DoStep: the layer refuses a
    /// step longer than that many sample periods before [`FmuModel::do_step`] runs.
    fn step_limit(&self) -> Option<StepLimit> {
        Some(StepLimit {
            unit_s: self.params.sample_period_s,
            max_units: MAX_SAMPLES_PER_STEP,
            unit_name: "sample instants",
            unit_parameter: "sample_period",
        })
    }

    fn do_step(&mut self, request: &StepRequest, log: &mut dyn Log) -> ModelResult<StepOutcome> {
        let controller = self
            .controller
            .as_mut()
            .ok_or_else(|| ModelError::fatal("do_step before exit_initialization"))?;
        let period = self.params.sample_period_s;
        let step_end = request.time + request.step_size - self.start_time_s;
        let instant = |k: u64| k as f64 * period;
        // The instants k with k T_s < step_end - tolerance, less those already computed. The
        // layer's step limit keeps this within MAX_SAMPLES_PER_STEP (+ 1 for an instant on
        // the step's start within the tolerance); checked here too, before any work, so that
        // the model is bounded on its own (a direct caller of do_step).
        let pending = (step_end / period - INSTANT_TOLERANCE).ceil() - self.next_sample as f64;
        if pending > (MAX_SAMPLES_PER_STEP + 1) as f64 {
            return Err(ModelError::error(format!(
                "a communication step of {} s at t = {} s needs {pending:e} sample instants of \
                 {period} s (sample_period), more than the {MAX_SAMPLES_PER_STEP} one step may \
                 compute; nothing was computed",
                request.step_size, request.time
            )));
        }
        let mut outcome = StepOutcome::OK;
        let mut computed = 0u32;
        while instant(self.next_sample) < step_end - INSTANT_TOLERANCE * period {
            self.output = Some(controller.step(&self.measured));
            self.next_sample += 1;
            computed += 1;
        }
        // A step of more than one sample, or instants that are not communication points:
        // the loop runs on older measurements than designed. Say so once.
        let step_start = request.time - self.start_time_s;
        let misaligned = computed > 0
            && (instant(self.next_sample - u64::from(computed)) - step_start).abs()
                > INSTANT_TOLERANCE * period;
        if (computed > 1 || misaligned) && !self.warned_sampling {
            self.warned_sampling = true;
            outcome.warning = true;
            log.warning(
                "logStatusWarning",
                &format!(
                    "communication step {} s at t = {} s does not match sample_period {} s \
                     (it should divide it): samples are computed from the inputs at the step's \
                     start, so the control loop runs slower than designed (reported once)",
                    request.step_size, request.time, period
                ),
            );
        }
        Ok(outcome)
    }
}

fmi_export::export_fmu!(SmrcController);

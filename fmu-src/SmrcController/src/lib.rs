//! The SMRC path-following controller as an FMU: `smrc_control::Controller` behind the
//! signals of `ciscrea_contract`, sampled at its own period, its outputs held between samples
//! (no direct feedthrough; docs/smrc.md, "The FMU", and `documentation.md`).
#![deny(unsafe_code)]

use ciscrea_contract::{POSE, THRUSTER_CMD};
use fmu_model::{
    Declarations, Experiment, FmuModel, InstantiationContext, Interface, Log, ModelError,
    ModelInfo, ModelResult, Resource, StepOutcome, StepRequest, StepWork,
};
use serde::{Deserialize, Serialize};
use smrc_control::path::{BENCHMARK, load_path_in, named};
use smrc_control::sampling::{SampleClock, off_design_message};
use smrc_control::{Controller, ControllerOutput, ControllerParams, Measurement};

/// Most sample instants one fmi2DoStep computes (none can be skipped: a longer step is refused
/// through [`FmuModel::step_work`]). Assumed so that no legitimate use meets it: 10^5 s at the
/// default 0.1 s sample period, about 0.2 s of CPU time in release (docs/smrc.md, "The FMU").
pub const MAX_SAMPLES_PER_STEP: u64 = 1_000_000;

/// The sample file shipped in `resources/`: `path = "file:paths/benchmark.txt"` works as is.
pub const SAMPLE_PATH_FILE: &str = "paths/benchmark.txt";

/// Where a parameter lives in the controller's parameters, and an output in its outputs.
/// T_s's parameter, which the modelDescription's vendor annotation names: the controller
/// reads its inputs and changes its outputs only at its samples (docs/master.md, "Member
/// steps").
const SAMPLE_PERIOD_PARAMETER: &str = "sample_period";

type Field<T> = fn(&mut ControllerParams) -> &mut T;
type Output<T> = fn(&ControllerOutput) -> T;

/// The Real parameters, at the value references the FMU has always had: (value reference,
/// name, unit, meaning, where it lives).
#[rustfmt::skip]
const REAL_PARAMETERS: [(u32, &str, &str, &str, Field<f64>); 16] = [
    (201, "speed_nominal", "m/s", "speed_nominal: the path speed where no constraint is active", |p| &mut p.smrc.speed_nominal_m_s),
    (202, "e_max", "m", "e_max: bound of the position tracking error", |p| &mut p.smrc.e_max_m),
    (204, "filter_bandwidth", "1/s", "gamma: bandwidth of the first-order filter on lambda_dot", |p| &mut p.smrc.filter_bandwidth_per_s),
    (205, "switch_amplitude", "m/s", "W: amplitude of the switching signal w", |p| &mut p.smrc.switch_amplitude_m_s),
    (206, "sigma_lead_time", "s", "k_sigma: lead time in sigma_e = e_max - ||e|| - k_sigma d||e||/dt", |p| &mut p.smrc.sigma_lead_time_s),
    (207, SAMPLE_PERIOD_PARAMETER, "s", "T_s: the controller's sample period (the vehicle's 10 Hz loop)", |p| &mut p.sample_period_s),
    (208, "kp_horizontal", "N/m", "PD position gain, surge and sway", |p| &mut p.gains.kp_horizontal_n_per_m),
    (209, "kd_horizontal", "N.s/m", "PD velocity gain, surge and sway", |p| &mut p.gains.kd_horizontal_n_s_per_m),
    (210, "kp_vertical", "N/m", "PD position gain, heave", |p| &mut p.gains.kp_vertical_n_per_m),
    (211, "kd_vertical", "N.s/m", "PD velocity gain, heave", |p| &mut p.gains.kd_vertical_n_s_per_m),
    (212, "kp_yaw", "N.m/rad", "PD heading gain", |p| &mut p.gains.kp_yaw_n_m_per_rad),
    (213, "kd_yaw", "N.m.s/rad", "PD heading-rate gain", |p| &mut p.gains.kd_yaw_n_m_s_per_rad),
    (215, "thrust_margin", "1", "u_margin: sigma_u = u_margin - max_i |u_i| (used when thrust_margin_enabled)", |p| &mut p.smrc.thrust_margin),
    (217, "preview_error_fraction", "1", "k_e: the curvature preview's share of e_max for the PD's acceleration lag; the rest, (1 - k_e) e_max, is the overshoot allowed past the path's end (0: off)", |p| &mut p.preview.error_fraction),
    (218, "preview_thrust_fraction", "1", "k_u: the share of the layout's horizontal force at full thrust the curvature preview plans its braking with (> 0)", |p| &mut p.preview.thrust_fraction),
    (216, "dead_zone_compensation", "1", "Width of the plant dead zone the allocation compensates (0: off)", |p| &mut p.dead_zone_compensation),
];

/// The Boolean parameters: (value reference, name, meaning, where it lives).
#[rustfmt::skip]
const SWITCHES: [(u32, &str, &str, Field<bool>); 2] = [
    (203, "smrc_enabled", "SMRC on; off gives the fixed-speed baseline (w = 0)", |p| &mut p.smrc.enabled),
    (214, "thrust_margin_enabled", "Include sigma_u (thrust margin) in sigma", |p| &mut p.smrc.thrust_margin_enabled),
];

/// The Real outputs besides the commands: (name, unit, meaning, value).
#[rustfmt::skip]
const REAL_OUTPUTS: [(&str, &str, &str, Output<f64>); 8] = [
    ("lambda", "m", "Path parameter lambda (arc length reached by the reference)", |o| o.lambda_m),
    ("lambda_dot", "m/s", "Reference speed after conditioning", |o| o.lambda_dot_m_s),
    ("x_ref", "m", "Reference north position p_d(lambda)", |o| o.reference_m.x),
    ("y_ref", "m", "Reference east position p_d(lambda)", |o| o.reference_m.y),
    ("z_ref", "m", "Reference depth p_d(lambda)", |o| o.reference_m.z),
    ("psi_ref", "rad", "Reference heading psi_d(lambda)", |o| o.heading_ref_rad),
    ("tracking_error", "m", "||p_d(lambda) - p|| at the last sample", |o| o.tracking_error_m),
    ("sigma", "m", "The active constraint function sigma (>= 0: constraints hold)", |o| o.sigma_m),
];

/// The Boolean outputs: (name, meaning, value).
#[rustfmt::skip]
const FLAG_OUTPUTS: [(&str, &str, Output<bool>); 3] = [
    ("smrc_active", "True while the switching signal w is non-zero", |o| o.smrc_active),
    ("path_complete", "The reference reached the end and the vehicle is within e_max of it (latched)", |o| o.path_complete),
    ("thrust_saturated", "Some thruster's demand exceeded full thrust at the last sample", |o| o.saturated),
];

const PATH_DESCRIPTION: &str = "The path: a name (benchmark, square, zigzag, lawnmower, dive), inline \
    waypoints 'x y z; x y z; radius=0.3', or file:<name> in resources/ (grammar in the documentation)";

/// The controller FMU.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SmrcController {
    params: ControllerParams,
    path_text: String,
    /// The measured pose, in the contract's order.
    pose: [f64; 12],
    /// Built at exit_initialization.
    controller: Option<Controller>,
    /// The outputs of the last sample, held (a controller at rest before initialization).
    output: ControllerOutput,
    path_length_m: f64,
    start_time_s: f64,
    clock: SampleClock,
    warned_sampling: bool,
}

impl Interface for SmrcController {
    fn info() -> ModelInfo {
        let mut info = ModelInfo::from_package("SmrcController", fmu_model::package!())
            .documented(include_str!("../documentation.md"))
            .experiment(60.0, smrc_control::params::DEFAULT_SAMPLE_PERIOD_S)
            .sampled_by(SAMPLE_PERIOD_PARAMETER);
        let contents = named::as_file(&BENCHMARK).into_bytes();
        info.resources = vec![Resource { path: SAMPLE_PATH_FILE.into(), contents }];
        info
    }

    /// Inputs from 0, outputs from 100, parameters from 200 (the numbering of the first
    /// release, kept so that set-ups written against it still work).
    fn declare(d: &mut Declarations<Self>) {
        for (i, s) in POSE.iter().enumerate() {
            d.real_element(s.name, |m| &m.pose, i)
                .set_element(|m| &mut m.pose)
                .input()
                .physical(s.unit, s.quantity, s.display_unit)
                .start(0.0)
                .describe(s.meaning);
        }
        d.next_value_reference(100);
        let (low, high) = THRUSTER_CMD.range.expect("commands are bounded");
        for i in 0..ciscrea_contract::THRUSTER_COUNT {
            let what =
                format!("Command of thruster {}, fraction of full thrust, in [-1, 1]", i + 1);
            d.real_element(THRUSTER_CMD.name(i).to_string(), |m| &m.output.thruster_cmd, i)
                .output()
                .unit(THRUSTER_CMD.unit)
                .range(low, high)
                .describe(what);
        }
        for (name, unit, meaning, value) in REAL_OUTPUTS {
            d.real(name, move |m| value(&m.output)).output().unit_displayed(unit).describe(meaning);
        }
        d.real("path_length", |m| m.path_length_m)
            .vr(117)
            .output()
            .unit("m")
            .describe("Length L of the path");
        d.next_value_reference(114);
        for (name, meaning, value) in FLAG_OUTPUTS {
            d.boolean(name, move |m| value(&m.output)).output().describe(meaning);
        }
        let defaults = ControllerParams::default();
        d.string("path", |m| m.path_text.clone())
            .set(|m, v| m.path_text = v)
            .vr(200)
            .parameter()
            .start(BENCHMARK.name.to_string())
            .describe(PATH_DESCRIPTION);
        for (vr, name, meaning, field) in SWITCHES {
            d.boolean(name, move |m| *field(&mut m.params.clone()))
                .set(move |m, v| *field(&mut m.params) = v)
                .vr(vr)
                .parameter()
                .start(*field(&mut defaults.clone()))
                .describe(meaning);
        }
        for (vr, name, unit, meaning, field) in REAL_PARAMETERS {
            let mut start = defaults;
            d.real(name, move |m| *field(&mut m.params.clone()))
                .set(move |m, v| *field(&mut m.params) = v)
                .vr(vr)
                .parameter()
                .unit(unit)
                .start(*field(&mut start))
                .describe(meaning);
        }
    }
}

impl FmuModel for SmrcController {
    fn instantiate(_context: &InstantiationContext) -> ModelResult<Self> {
        Ok(SmrcController {
            params: ControllerParams::default(),
            path_text: BENCHMARK.name.to_string(),
            pose: [0.0; 12],
            controller: None,
            output: ControllerOutput::default(),
            path_length_m: 0.0,
            start_time_s: 0.0,
            clock: SampleClock::new(0.0, smrc_control::params::DEFAULT_SAMPLE_PERIOD_S),
            warned_sampling: false,
        })
    }

    fn enter_initialization(&mut self, run: &Experiment, _: &mut dyn Log) -> ModelResult<()> {
        self.start_time_s = run.start_time;
        Ok(())
    }

    /// Checks the parameters and the path (a refusal says which parameter and what is
    /// wrong), builds the controller, and computes the initial outputs: sample 0 evaluated
    /// from the initial inputs, without advancing the path (sample 0 is computed again, from
    /// the inputs at the start time, by the first fmi2DoStep).
    fn exit_initialization(
        &mut self,
        context: &InstantiationContext,
        log: &mut dyn Log,
    ) -> ModelResult<()> {
        let resources = context.resource_dir.as_deref().map_err(String::as_str);
        let path = load_path_in(&self.path_text, resources).map_err(|e| {
            ModelError::error(format!("parameter path = \"{}\": {e}", self.path_text))
        })?;
        let controller =
            Controller::new(self.params, path).map_err(|e| ModelError::error(e.to_string()))?;
        self.path_length_m = controller.path().length_m();
        if let Some(message) = self.params.smrc.stop_warning() {
            log.warning("logStatusWarning", &message);
        }
        if log.enabled("logEvents") {
            log.info(
                "logEvents",
                &format!("path \"{}\": {}", self.path_text, controller.summary()),
            );
        }
        self.output = controller.evaluate(&Measurement::from_pose(&self.pose));
        self.refuse_non_finite(self.start_time_s)?;
        self.controller = Some(controller);
        self.clock = SampleClock::new(self.start_time_s, self.params.sample_period_s);
        Ok(())
    }

    /// The sample instants the step computes, at most [`MAX_SAMPLES_PER_STEP`].
    fn step_work(&self, request: &StepRequest) -> Option<StepWork> {
        Some(StepWork {
            units: self.clock.pending(request.time, request.step_size),
            max_units: MAX_SAMPLES_PER_STEP,
            unit_s: self.params.sample_period_s,
            unit_name: "sample instants",
            unit_parameter: SAMPLE_PERIOD_PARAMETER,
        })
    }

    /// The sample instants in [t, t + h), each from the inputs set for t: under FMI's
    /// held inputs (no interpolation) they are the inputs at every instant of the step, so
    /// the outputs at t + h are exactly the designed sampled controller's, whatever the
    /// step: fmi2OK. A step that does not divide `sample_period` makes the importer's loop
    /// differ from the designed one (measurements only at communication points, commands seen
    /// only there): said once, with a warning message, and the step still returns fmi2OK
    /// (OMSimulator stops on a step's fmi2Warning). A non-finite output is refused.
    fn do_step(&mut self, request: &StepRequest, log: &mut dyn Log) -> ModelResult<StepOutcome> {
        let Some(controller) = self.controller.as_mut() else {
            return Err(ModelError::fatal("do_step before exit_initialization"));
        };
        let (t, h) = (request.time, request.step_size);
        let samples = self.clock.advance(t, h);
        if samples.count > 0 {
            let measured = Measurement::from_pose(&self.pose);
            for _ in 0..samples.count {
                self.output = controller.step(&measured);
            }
            // The outputs change only at a sample (and were checked when they last did).
            self.refuse_non_finite(t)?;
        }
        if samples.off_design() && !std::mem::replace(&mut self.warned_sampling, true) {
            let message = off_design_message(h, t, self.params.sample_period_s);
            log.warning("logStatusWarning", &message);
        }
        Ok(StepOutcome::OK)
    }
}

impl SmrcController {
    /// fmi2Error if an output is not finite (a pose so far away that the controller's
    /// arithmetic overflows): never a NaN command with fmi2OK, which the plant would report
    /// as its own fault.
    fn refuse_non_finite(&self, time_s: f64) -> ModelResult<()> {
        // The values first, without formatting; only a refusal names the output.
        let output = &self.output;
        let bad = (output.thruster_cmd.iter().enumerate().find(|(_, v)| !v.is_finite()))
            .map(|(i, &v)| (THRUSTER_CMD.name(i).to_string(), v))
            .or_else(|| {
                let outputs = REAL_OUTPUTS.iter().map(|(name, _, _, value)| (*name, value(output)));
                let length = std::iter::once(("path_length", self.path_length_m));
                let (name, v) = outputs.chain(length).find(|(_, v)| !v.is_finite())?;
                Some((name.to_string(), v))
            });
        let Some((name, value)) = bad else { return Ok(()) };
        let [x, y, z, ..] = self.pose;
        Err(ModelError::error(format!(
            "output {name} would be {value} at t = {time_s} s: the measured pose (x = {x:e}, \
             y = {y:e}, z = {z:e} m) or the path is too large for the controller's arithmetic"
        )))
    }
}

fmi_export::export_fmu!(SmrcController);

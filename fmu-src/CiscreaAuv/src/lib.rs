//! The Ciscrea AUV plant as an FMU: `ciscrea_physics::Vehicle` behind the signals of
//! `ciscrea_contract`, every parameter of the physics registry an FMU parameter (the FMU's
//! documentation is `documentation.md`).
#![deny(unsafe_code)]

use ciscrea_contract::{CURRENT, POSE, THRUST, THRUSTER_CMD, THRUSTERS};
use ciscrea_physics::params::{DEFAULT_INTERNAL_STEP_S, MAX_SUB_STEPS_PER_STEP};
use ciscrea_physics::{PARAMS, ParamSpec, ParamValue, Vehicle, VehicleParams, state_vector};
use fmu_model::{
    Declarations, FmuModel, InstantiationContext, Interface, Log, ModelError, ModelInfo,
    ModelResult, StepOutcome, StepRequest, StepWork,
};
use serde::{Deserialize, Serialize};

/// Value references: the commands from 1, then on in declaration order; parameters from 100.
const FIRST_VALUE_REFERENCE: u32 = 1;
const FIRST_PARAMETER: u32 = 100;

/// Parts of the descriptions: the commands outside their range, what the thrusts include.
const SATURATING: &str = "saturating: values outside [-1, 1] are clamped with a warning";
const DELIVERED: &str = "after saturation, dead zone and lag";

/// The plant FMU: the parameters as set, the vehicle they define, the pose of its state (the
/// thrusts are read from the vehicle: a few operations each, and may not be read at all).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CiscreaAuv {
    params: VehicleParams,
    /// Built from `params` whenever they are valid; its inputs survive a rebuild.
    vehicle: Vehicle,
    /// Why the present `params` are refused, reported at fmi2ExitInitializationMode.
    params_error: Option<String>,
    /// eta then nu of the state (`Vehicle::pose`), brought up to date by `update_outputs`
    /// before a read (a step that is not read converts no quaternion).
    pose: [f64; 12],
}

impl CiscreaAuv {
    /// The vehicle of new parameters, same inputs (invalid ones wait for initialization's end).
    fn rebuild(&mut self) {
        match self.vehicle.reparametrized(self.params.clone()) {
            Ok(vehicle) => (self.vehicle, self.params_error) = (vehicle, None),
            Err(error) => self.params_error = Some(error.to_string()),
        }
    }
}

/// A parameter of the physics registry: its range, unit and default, its description
/// followed by its provenance; setting it rebuilds the vehicle.
fn declare_parameter(d: &mut Declarations<CiscreaAuv>, spec: &'static ParamSpec) {
    let defaults = VehicleParams::default();
    let (tag, basis) = (spec.provenance.tag(), spec.provenance.basis());
    let description = format!("{} [{tag}: {basis}]", spec.description);
    match spec.value {
        ParamValue::Real { min, max, get, set } => {
            d.real(spec.name, move |m| get(&m.params))
                .set(move |m, x| (set(&mut m.params, x), m.rebuild()).1)
                .parameter()
                .unit_displayed(spec.unit)
                .range(min, max)
                .start(get(&defaults))
                .describe(description);
        }
        ParamValue::Switch { get, set } => {
            d.boolean(spec.name, move |m| get(&m.params))
                .set(move |m, x| (set(&mut m.params, x), m.rebuild()).1)
                .parameter()
                .start(get(&defaults))
                .describe(description);
        }
    }
}

impl Interface for CiscreaAuv {
    fn info() -> ModelInfo {
        // The step the default internal step was chosen for (docs/plant.md, convergence study).
        ModelInfo::from_package("CiscreaAuv", fmu_model::package!())
            .documented(include_str!("../documentation.md"))
            .experiment(60.0, DEFAULT_INTERNAL_STEP_S)
    }

    fn declare(d: &mut Declarations<Self>) {
        d.next_value_reference(FIRST_VALUE_REFERENCE);
        let (low, high) = THRUSTER_CMD.range.expect("commands are bounded");
        for (i, place) in THRUSTERS.iter().enumerate() {
            let what = format!("Command of thruster {} ({place}), fraction of full thrust", i + 1);
            d.real_element(THRUSTER_CMD.name(i).to_string(), |m| m.vehicle.commands(), i)
                .set_element(|m| m.vehicle.commands_mut())
                .input()
                .physical(THRUSTER_CMD.unit, THRUSTER_CMD.quantity, None)
                .start(0.0)
                .range(low, high)
                .saturating()
                .describe(format!("{what}; {SATURATING}"));
        }
        for (i, s) in CURRENT.iter().enumerate() {
            d.real(s.name, move |m| m.vehicle.current_ned()[i])
                .set(move |m, v| m.vehicle.set_current_ned_axis(i, v))
                .input()
                .physical(s.unit, s.quantity, s.display_unit)
                .start(0.0)
                .describe(s.meaning);
        }
        for (i, s) in POSE.iter().enumerate() {
            d.real_element(s.name, |m| &m.pose, i)
                .output()
                .physical(s.unit, s.quantity, s.display_unit)
                .describe(s.meaning);
        }
        for (i, place) in THRUSTERS.iter().enumerate() {
            let (n, command) = (i + 1, THRUSTER_CMD.name(i).to_string());
            // Without lag (thruster_time_constant = 0) the thrust follows the command at once.
            d.real(THRUST.name(i).to_string(), move |m| m.vehicle.thrust_of(i))
                .output()
                .physical(THRUST.unit, THRUST.quantity, None)
                .depends_on([command])
                .describe(format!("Thrust delivered by thruster {n} ({place}), {DELIVERED}"));
        }
        d.next_value_reference(FIRST_PARAMETER);
        for spec in PARAMS {
            declare_parameter(d, spec);
        }
        let (command, current) = (|i| THRUSTER_CMD.name(i).to_string(), CURRENT.map(|s| s.name));
        d.continuous_states(state_vector::parts(&VehicleParams::default(), command, current));
    }
}

impl FmuModel for CiscreaAuv {
    fn instantiate(_context: &InstantiationContext) -> ModelResult<Self> {
        let params = VehicleParams::default();
        let vehicle = Vehicle::new(params.clone())
            .map_err(|e| ModelError::fatal(format!("default parameters refused: {e}")))?;
        let pose = vehicle.pose();
        Ok(Self { params, vehicle, params_error: None, pose })
    }

    fn update_outputs(&mut self) {
        self.pose = self.vehicle.pose();
    }

    fn exit_initialization(
        &mut self,
        _: &InstantiationContext,
        log: &mut dyn Log,
    ) -> ModelResult<()> {
        if let Some(error) = &self.params_error {
            return Err(ModelError::error(format!("invalid parameters: {error}")));
        }
        if log.enabled("logEvents") {
            log.info("logEvents", &format!("CiscreaAuv initialized: {}", self.params.summary()));
        }
        Ok(())
    }

    /// The vehicle's count of RK4 sub-steps, at most 10^6 (docs/plant.md, "Integration").
    fn step_work(&self, request: &StepRequest) -> Option<StepWork> {
        Some(StepWork {
            units: self.vehicle.sub_step_count(request.step_size),
            max_units: MAX_SUB_STEPS_PER_STEP,
            unit_s: self.vehicle.params().internal_step_s,
            unit_name: "internal RK4 sub-steps",
            unit_parameter: "internal_step",
        })
    }

    fn do_step(&mut self, request: &StepRequest, _log: &mut dyn Log) -> ModelResult<StepOutcome> {
        self.vehicle.step(request.step_size).map_err(|e| ModelError::error(e.to_string()))?;
        Ok(StepOutcome::OK)
    }

    fn continuous_states(&self, x: &mut [f64]) {
        self.vehicle.write_state_vector(x);
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.vehicle.read_state_vector(x);
    }

    fn derivatives(&self, dx: &mut [f64]) {
        self.vehicle.write_state_derivative(dx);
    }
}

fmi_export::export_fmu!(CiscreaAuv);

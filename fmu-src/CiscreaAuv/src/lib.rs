//! The Ciscrea AUV plant as an FMI 2.0 Co-Simulation FMU (model identifier `CiscreaAuv`):
//! `ciscrea_physics::Vehicle` behind the variable contract of
//! `shared/design/fmu-interface.md`. All FMI plumbing is in `fmi-export`; this crate only maps
//! value references to the vehicle.
#![deny(unsafe_code)]

pub mod variables;

use ciscrea_physics::params::{MAX_SUB_STEPS_PER_STEP, PARAMS, ParamKind};
use ciscrea_physics::{Vehicle, VehicleParams};
use fmu_model::{
    DefaultExperiment, FmuModel, InstantiationContext, Log, ModelError, ModelInfo, ModelResult,
    StepLimit, StepOutcome, StepRequest, ValueReference, Variable,
};
use serde::{Deserialize, Serialize};

use variables::{Slot, slot};

/// The FMU's documentation (`documentation/index.md`): equations, layout, sign decisions.
/// The exporter appends the variable table (with each parameter's provenance).
pub const DOCUMENTATION: &str = include_str!("../documentation.md");

/// The plant FMU: the parameters as the importer set them and the vehicle they define.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CiscreaAuv {
    params: VehicleParams,
    /// Built from `params` whenever they are valid; its inputs survive a rebuild.
    vehicle: Vehicle,
    /// Why the present `params` are refused, reported at fmi2ExitInitializationMode.
    params_error: Option<String>,
}

impl CiscreaAuv {
    /// The vehicle as the FMU steps it.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// After a parameter changes: the vehicle of the new parameters (new initial state),
    /// with the inputs already set. Invalid parameters keep the last valid vehicle until
    /// initialization ends, so that parameters may be set in any order.
    fn rebuild(&mut self) {
        match Vehicle::new(self.params.clone()) {
            Ok(mut vehicle) => {
                vehicle.set_commands(*self.vehicle.commands());
                vehicle.set_current_ned(*self.vehicle.current_ned());
                self.vehicle = vehicle;
                self.params_error = None;
            }
            Err(error) => self.params_error = Some(error.to_string()),
        }
    }

    fn output(&self, index: usize) -> f64 {
        if index < 6 {
            self.vehicle.eta()[index]
        } else {
            self.vehicle.nu()[index - 6]
        }
    }
}

impl FmuModel for CiscreaAuv {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "CiscreaAuv",
            model_identifier: "CiscreaAuv",
            description: "Ciscrea AUV: 6-DOF Fossen model (paper eqs. 1-7) with thruster \
                saturation, dead zone and lag and an ocean current; internal RK4",
            author: "The Ciscrea FMU developers",
            version: env!("CARGO_PKG_VERSION"),
            copyright: "The Ciscrea FMU developers",
            license: "MIT OR Apache-2.0",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 60.0,
                tolerance: None,
                // The communication step the default internal step was chosen for
                // (docs/plant.md, convergence study).
                step_size: ciscrea_physics::params::DEFAULT_INTERNAL_STEP_S,
            },
            log_categories: &[],
            needs_resources: false,
            resources: Vec::new(),
            documentation: DOCUMENTATION,
        }
    }

    fn variables() -> Vec<Variable> {
        variables::variables()
    }

    fn instantiate(_context: &InstantiationContext) -> ModelResult<Self> {
        let params = VehicleParams::default();
        let vehicle = Vehicle::new(params.clone())
            .map_err(|e| ModelError::fatal(format!("default parameters refused: {e}")))?;
        Ok(Self {
            params,
            vehicle,
            params_error: None,
        })
    }

    fn get_real(&self, vr: ValueReference) -> ModelResult<f64> {
        match slot(vr) {
            Some(Slot::Command(i)) => Ok(self.vehicle.commands()[i]),
            Some(Slot::Current(i)) => Ok(self.vehicle.current_ned()[i]),
            Some(Slot::Pose(i)) => Ok(self.output(i)),
            Some(Slot::Thrust(i)) => Ok(self.vehicle.thrust_of(i)),
            Some(Slot::Parameter(i)) if PARAMS[i].kind == ParamKind::Real => {
                Ok((PARAMS[i].get)(&self.params))
            }
            _ => Err(ModelError::unknown_value_reference("Real", vr)),
        }
    }

    fn set_real(&mut self, vr: ValueReference, value: f64) -> ModelResult<()> {
        match slot(vr) {
            Some(Slot::Command(i)) => self.vehicle.set_command(i, value),
            Some(Slot::Current(i)) => {
                let mut current = *self.vehicle.current_ned();
                current[i] = value;
                self.vehicle.set_current_ned(current);
            }
            Some(Slot::Parameter(i)) if PARAMS[i].kind == ParamKind::Real => {
                (PARAMS[i].set)(&mut self.params, value);
                self.rebuild();
            }
            _ => return Err(ModelError::unknown_value_reference("Real", vr)),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: ValueReference) -> ModelResult<bool> {
        match slot(vr) {
            Some(Slot::Parameter(i)) if PARAMS[i].kind == ParamKind::Boolean => {
                Ok((PARAMS[i].get)(&self.params) != 0.0)
            }
            _ => Err(ModelError::unknown_value_reference("Boolean", vr)),
        }
    }

    fn set_boolean(&mut self, vr: ValueReference, value: bool) -> ModelResult<()> {
        match slot(vr) {
            Some(Slot::Parameter(i)) if PARAMS[i].kind == ParamKind::Boolean => {
                (PARAMS[i].set)(&mut self.params, if value { 1.0 } else { 0.0 });
                self.rebuild();
                Ok(())
            }
            _ => Err(ModelError::unknown_value_reference("Boolean", vr)),
        }
    }

    fn exit_initialization(&mut self, log: &mut dyn Log) -> ModelResult<()> {
        if let Some(error) = &self.params_error {
            return Err(ModelError::error(format!("invalid parameters: {error}")));
        }
        if log.enabled("logEvents") {
            log.info(
                "logEvents",
                &format!(
                    "CiscreaAuv initialized: internal step {} s, dead zone {}, thruster lag \
                     {} s, Coriolis {}",
                    self.params.internal_step_s,
                    self.params.dead_zone,
                    self.params.thruster_time_constant_s,
                    if self.params.coriolis_enabled {
                        "on"
                    } else {
                        "off"
                    }
                ),
            );
        }
        Ok(())
    }

    /// At most `MAX_SUB_STEPS_PER_STEP` (10^6) internal RK4 sub-steps per fmi2DoStep: 10^4 s
    /// at the default internal step of 0.01 s (`docs/plant.md`, "Integration"). The layer
    /// refuses a longer step before the vehicle sees it.
    fn step_limit(&self) -> Option<StepLimit> {
        Some(StepLimit {
            unit_s: self.vehicle.params().internal_step_s,
            max_units: MAX_SUB_STEPS_PER_STEP,
            unit_name: "internal RK4 sub-steps",
            unit_parameter: "internal_step",
        })
    }

    fn do_step(&mut self, request: &StepRequest, _log: &mut dyn Log) -> ModelResult<StepOutcome> {
        self.vehicle
            .step(request.step_size)
            .map_err(|e| ModelError::error(e.to_string()))?;
        Ok(StepOutcome::OK)
    }
}

fmi_export::export_fmu!(CiscreaAuv);

//! A tiny model for the exporter's tests: a tank whose level follows an inflow input.
#![allow(dead_code)]

pub mod xml;

use fmu_model::{
    DefaultExperiment, FmuModel, InstantiationContext, Log, ModelError, ModelInfo, ModelResult,
    StepOutcome, StepRequest, ValueReference, Variable,
};
use serde::{Deserialize, Serialize};

pub const VR_INFLOW: ValueReference = 0;
pub const VR_LEVEL: ValueReference = 1;
pub const VR_AREA: ValueReference = 2;
pub const VR_HEADING: ValueReference = 3;
pub const VR_OUTFLOW: ValueReference = 4;

pub fn info() -> ModelInfo {
    ModelInfo {
        model_name: "Tank",
        model_identifier: "Tank",
        description: "A tank filled by an inflow",
        author: "exporter tests",
        version: "1.0",
        copyright: "",
        license: "MIT",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: None,
            step_size: 0.1,
        },
        log_categories: &[("logTank", "What the tank does")],
        needs_resources: false,
        resources: Vec::new(),
        documentation: "The level obeys `A dh/dt = q`.",
    }
}

pub fn variables() -> Vec<Variable> {
    vec![
        Variable::real(VR_INFLOW, "inflow", "Volume flow in")
            .input()
            .unit("m/s")
            .start(0.0)
            .min(-1.0)
            .max(1.0),
        Variable::real(VR_LEVEL, "level", "Water level")
            .output()
            .quantity("Length")
            .unit("m"),
        Variable::real(VR_AREA, "area", "Cross-section")
            .parameter()
            .unit("1")
            .start(2.0)
            .min(0.1),
        Variable::real(VR_HEADING, "heading", "A direction, shown in degrees")
            .parameter()
            .quantity("Angle")
            .unit("rad")
            .display_unit("deg")
            .start(0.5),
        Variable::real(VR_OUTFLOW, "outflow", "Same as the inflow")
            .output()
            .unit("m/s")
            .depends_on(&[VR_INFLOW]),
    ]
}

#[derive(Clone, Serialize, Deserialize)]
pub struct Tank {
    inflow: f64,
    level: f64,
    area: f64,
    heading: f64,
}

impl FmuModel for Tank {
    fn info() -> ModelInfo {
        info()
    }

    fn variables() -> Vec<Variable> {
        variables()
    }

    fn instantiate(_context: &InstantiationContext) -> ModelResult<Self> {
        Ok(Tank {
            inflow: 0.0,
            level: 0.0,
            area: 2.0,
            heading: 0.5,
        })
    }

    fn get_real(&self, vr: ValueReference) -> ModelResult<f64> {
        match vr {
            VR_INFLOW | VR_OUTFLOW => Ok(self.inflow),
            VR_LEVEL => Ok(self.level),
            VR_AREA => Ok(self.area),
            VR_HEADING => Ok(self.heading),
            _ => Err(ModelError::unknown_value_reference("Real", vr)),
        }
    }

    fn set_real(&mut self, vr: ValueReference, value: f64) -> ModelResult<()> {
        match vr {
            VR_INFLOW => self.inflow = value,
            VR_AREA => self.area = value,
            VR_HEADING => self.heading = value,
            _ => return Err(ModelError::unknown_value_reference("Real", vr)),
        }
        Ok(())
    }

    fn exit_initialization(&mut self, _log: &mut dyn Log) -> ModelResult<()> {
        Ok(())
    }

    fn do_step(&mut self, request: &StepRequest, _log: &mut dyn Log) -> ModelResult<StepOutcome> {
        self.level += request.step_size * self.inflow / self.area;
        Ok(StepOutcome::OK)
    }
}

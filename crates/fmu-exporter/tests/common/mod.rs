//! A tiny model for the exporter's tests: a tank whose level follows an inflow input,
//! declared with `fmu_model::Declarations` as a model crate declares it.
#![allow(dead_code)]

pub mod xml;

use fmu_model::{
    Declarations, Declared, DefaultExperiment, Interface, ModelInfo, ValueReference, Variable,
};

pub const VR_INFLOW: ValueReference = 0;
pub const VR_LEVEL: ValueReference = 1;
pub const VR_AREA: ValueReference = 2;
pub const VR_HEADING: ValueReference = 3;
pub const VR_OUTFLOW: ValueReference = 4;

/// The Tank's state: its variables are these fields (and `outflow`, which is `inflow`).
pub struct Tank {
    inflow: f64,
    level: f64,
    area: f64,
    heading: f64,
}

pub fn info() -> ModelInfo {
    ModelInfo {
        model_name: "Tank".into(),
        model_identifier: "Tank".into(),
        description: "A tank filled by an inflow".into(),
        author: "exporter tests".into(),
        version: "1.0".into(),
        copyright: "".into(),
        license: "MIT".into(),
        repository: "".into(),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: None,
            step_size: 0.1,
        },
        log_categories: vec![("logTank".into(), "What the tank does".into())],
        needs_resources: false,
        resources: Vec::new(),
        documentation: "The level obeys `A dh/dt = q`.".into(),
        sample_period_parameter: None,
    }
}

impl Interface for Tank {
    fn info() -> ModelInfo {
        info()
    }

    fn declare(d: &mut Declarations<Self>) {
        d.real("inflow", |m| m.inflow)
            .set(|m, v| m.inflow = v)
            .input()
            .unit("m/s")
            .start(0.0)
            .range(-1.0, 1.0)
            .describe("Volume flow in");
        d.real("level", |m| m.level).output().quantity("Length").unit("m").describe("Water level");
        d.real("area", |m| m.area)
            .set(|m, v| m.area = v)
            .parameter()
            .unit("1")
            .start(2.0)
            .min(0.1)
            .describe("Cross-section");
        d.real("heading", |m| m.heading)
            .set(|m, v| m.heading = v)
            .parameter()
            .quantity("Angle")
            .unit("rad")
            .display_unit("deg")
            .start(0.5)
            .describe("A direction, shown in degrees");
        d.real("outflow", |m| m.inflow)
            .output()
            .unit("m/s")
            .depends_on(["inflow"])
            .describe("Same as the inflow");
    }
}

/// The Tank's variables, as its declaration gives them.
pub fn variables() -> Vec<Variable> {
    Declared::<Tank>::of().expect("the Tank declaration is consistent").variables
}

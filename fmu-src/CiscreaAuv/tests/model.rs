//! The FMU model natively, through the `FmuModel` trait (no FFI): the variable contract of
//! `fmu-interface.md`, get/set by value reference, parameters and error handling.

use ciscrea_auv_fmu::CiscreaAuv;
use ciscrea_auv_fmu::variables::{
    FIRST_COMMAND, FIRST_CURRENT, FIRST_PARAMETER, FIRST_POSE, FIRST_THRUST,
};
use ciscrea_physics::PARAMS;
use fmu_model::units::unit;
use fmu_model::{
    Causality, FmuModel, InstantiationContext, Log, StepRequest, ValueReference, Variable,
    VariableType,
};

struct NullLog;

impl Log for NullLog {
    fn info(&mut self, _category: &str, _message: &str) {}
    fn warning(&mut self, _category: &str, _message: &str) {}
    fn enabled(&self, _category: &str) -> bool {
        true
    }
}

fn context() -> InstantiationContext {
    InstantiationContext {
        instance_name: "test".into(),
        resource_dir: None,
    }
}

fn variable(name: &str) -> Variable {
    CiscreaAuv::variables()
        .into_iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

fn vr(name: &str) -> ValueReference {
    variable(name).value_reference
}

fn step(model: &mut CiscreaAuv, index: u64, size: f64) -> fmu_model::ModelResult<()> {
    model
        .do_step(
            &StepRequest {
                time: index as f64 * size,
                step_size: size,
                step_index: index,
            },
            &mut NullLog,
        )
        .map(|_| ())
}

#[test]
fn the_contract_variables_exist_with_their_causality_and_unit() {
    let inputs = (1..=6)
        .map(|i| format!("thruster_cmd[{i}]"))
        .chain(["current_north", "current_east", "current_down"].map(String::from));
    for name in inputs {
        assert_eq!(variable(&name).causality, Causality::Input, "{name}");
    }
    let outputs = [
        ("x", "m"),
        ("y", "m"),
        ("z", "m"),
        ("phi", "rad"),
        ("theta", "rad"),
        ("psi", "rad"),
        ("u", "m/s"),
        ("v", "m/s"),
        ("w", "m/s"),
        ("p", "rad/s"),
        ("q", "rad/s"),
        ("r", "rad/s"),
    ];
    for (name, expected_unit) in outputs {
        let v = variable(name);
        assert_eq!(v.causality, Causality::Output);
        assert_eq!(
            v.dependencies,
            Some(vec![]),
            "{name} has no direct feedthrough"
        );
        match v.kind {
            VariableType::Real(a) => assert_eq!(a.unit, Some(expected_unit)),
            _ => panic!("{name} is not Real"),
        }
    }
    for i in 1..=6 {
        let thrust = variable(&format!("thrust[{i}]"));
        assert_eq!(
            thrust.dependencies,
            Some(vec![vr(&format!("thruster_cmd[{i}]"))])
        );
        match variable(&format!("thruster_cmd[{i}]")).kind {
            VariableType::Real(a) => {
                assert_eq!((a.min, a.max, a.saturating), (Some(-1.0), Some(1.0), true));
            }
            _ => panic!("not Real"),
        }
    }
    for name in [
        "x0",
        "y0",
        "z0",
        "phi0",
        "theta0",
        "psi0",
        "coriolis_enabled",
    ] {
        assert_eq!(variable(name).causality, Causality::Parameter, "{name}");
    }
}

#[test]
fn value_references_and_names_are_unique_and_units_known() {
    let variables = CiscreaAuv::variables();
    let mut refs: Vec<_> = variables.iter().map(|v| v.value_reference).collect();
    refs.sort();
    refs.dedup();
    assert_eq!(refs.len(), variables.len());
    let mut names: Vec<_> = variables.iter().map(|v| v.name.clone()).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), variables.len());
    assert_eq!(variables.len(), 6 + 3 + 12 + 6 + PARAMS.len());
    for v in &variables {
        if let VariableType::Real(a) = &v.kind {
            let u = a.unit.unwrap_or_else(|| panic!("{} has no unit", v.name));
            assert!(
                unit(u).is_some(),
                "unit {u} of {} not in the catalog",
                v.name
            );
        }
        if v.causality == Causality::Parameter {
            assert!(
                ["[paper: ", "[derived: ", "[assumed: "]
                    .iter()
                    .any(|tag| v.description.contains(tag)),
                "{} lacks its provenance",
                v.name
            );
        }
    }
}

#[test]
fn the_value_reference_ranges_are_those_documented() {
    assert_eq!(vr("thruster_cmd[1]"), FIRST_COMMAND);
    assert_eq!(vr("current_north"), FIRST_CURRENT);
    assert_eq!(vr("x"), FIRST_POSE);
    assert_eq!(vr("r"), FIRST_POSE + 11);
    assert_eq!(vr("thrust[6]"), FIRST_THRUST + 5);
    assert_eq!(vr(PARAMS[0].name), FIRST_PARAMETER);
}

#[test]
fn parameters_set_the_initial_state_and_the_physics() {
    let mut model = CiscreaAuv::instantiate(&context()).unwrap();
    model.set_real(vr("x0"), 5.0).unwrap();
    model.set_real(vr("psi0"), 0.5).unwrap();
    model.set_real(vr("thruster_time_constant"), 0.0).unwrap();
    model.set_real(vr("dead_zone"), 0.0).unwrap();
    model.set_real(vr("thruster_cmd[1]"), 0.5).unwrap();
    model.set_boolean(vr("coriolis_enabled"), true).unwrap();
    model.exit_initialization(&mut NullLog).unwrap();
    assert_eq!(model.get_real(vr("x")).unwrap(), 5.0);
    assert!((model.get_real(vr("psi")).unwrap() - 0.5).abs() < 1e-15);
    assert!(model.get_boolean(vr("coriolis_enabled")).unwrap());
    // No lag: thrust[1] follows the command set before the parameters were changed.
    assert!((model.get_real(vr("thrust[1]")).unwrap() - 0.5 * 14.71).abs() < 1e-12);
    assert_eq!(model.get_real(vr("thrust[2]")).unwrap(), 0.0);
}

#[test]
fn full_surge_reaches_table_1_speed_through_the_trait() {
    let mut model = CiscreaAuv::instantiate(&context()).unwrap();
    model.exit_initialization(&mut NullLog).unwrap();
    for i in 1..=4 {
        model
            .set_real(vr(&format!("thruster_cmd[{i}]")), 1.0)
            .unwrap();
    }
    for k in 0..600 {
        step(&mut model, k, 0.1).unwrap();
    }
    let u = model.get_real(vr("u")).unwrap();
    assert!((u - 1.029).abs() < 0.05 * 1.029, "u = {u}");
    assert!((model.get_real(vr("thrust[1]")).unwrap() - 14.71).abs() < 1e-9);
}

#[test]
fn invalid_parameters_fail_initialization_with_the_name() {
    let mut model = CiscreaAuv::instantiate(&context()).unwrap();
    model.set_real(vr("dead_zone"), 0.99).unwrap();
    model.set_real(vr("mass"), 0.0).unwrap();
    let error = model.exit_initialization(&mut NullLog).unwrap_err();
    assert!(error.message.contains("mass"), "{}", error.message);
    // Fixing the value makes the parameters valid again.
    model.set_real(vr("mass"), 20.0).unwrap();
    assert!(model.exit_initialization(&mut NullLog).is_ok());
}

#[test]
fn a_diverging_step_is_an_error_and_the_outputs_stay_finite() {
    let mut model = CiscreaAuv::instantiate(&context()).unwrap();
    model.exit_initialization(&mut NullLog).unwrap();
    model.set_real(vr("thruster_cmd[5]"), 1.0).unwrap();
    step(&mut model, 0, 0.5).unwrap();
    let z = model.get_real(vr("z")).unwrap();
    model.set_real(vr("current_north"), 1e300).unwrap();
    let error = step(&mut model, 1, 0.5).unwrap_err();
    assert!(error.message.contains("non-finite"), "{}", error.message);
    assert_eq!(model.get_real(vr("z")).unwrap(), z);
}

#[test]
fn unknown_value_references_are_refused() {
    let mut model = CiscreaAuv::instantiate(&context()).unwrap();
    assert!(model.get_real(0).is_err());
    assert!(model.get_real(99).is_err());
    assert!(
        model.set_real(vr("x"), 1.0).is_err(),
        "outputs are not settable"
    );
    assert!(model.get_real(vr("coriolis_enabled")).is_err(), "a Boolean");
    assert!(model.get_boolean(vr("mass")).is_err(), "a Real");
    assert!(
        model
            .get_real(FIRST_PARAMETER + PARAMS.len() as u32)
            .is_err()
    );
}

#[test]
fn a_serialized_instance_continues_bit_for_bit() {
    let mut model = CiscreaAuv::instantiate(&context()).unwrap();
    model.set_real(vr("bg_z"), 0.02).unwrap();
    model.exit_initialization(&mut NullLog).unwrap();
    model.set_real(vr("thruster_cmd[2]"), 0.7).unwrap();
    model.set_real(vr("current_east"), 0.3).unwrap();
    step(&mut model, 0, 1.0).unwrap();
    // fmi2SerializeFMUstate / fmi2GetFMUstate: bytes and a clone.
    let bytes = bincode::serialize(&model).unwrap();
    let snapshot = model.clone();
    step(&mut model, 1, 1.0).unwrap();
    for mut restored in [
        bincode::deserialize::<CiscreaAuv>(&bytes).unwrap(),
        snapshot,
    ] {
        step(&mut restored, 1, 1.0).unwrap();
        assert_eq!(model.vehicle(), restored.vehicle());
    }
}

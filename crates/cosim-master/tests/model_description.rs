//! modelDescription.xml parsing against hand-written files (FMI 2.0 spec 2.2).

use cosim_master::{
    BaseType, Causality, ModelDescription, ModelDescriptionError, StartValue, Variability,
};

const CONTROLLER_LIKE: &str = include_str!("fixtures/controller_like.xml");

#[test]
fn reads_identity_capabilities_and_default_experiment() {
    let md = ModelDescription::parse(CONTROLLER_LIKE).unwrap();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "Tester");
    assert_eq!(md.guid, "{01234567-89ab-5cde-8f01-23456789abcd}");
    assert_eq!(md.co_simulation.model_identifier, "tester");
    assert!(md.co_simulation.can_handle_variable_communication_step_size);
    assert!(md.co_simulation.can_get_and_set_fmu_state);
    assert!(!md.co_simulation.can_serialize_fmu_state);
    assert!(
        !md.co_simulation.needs_execution_tool,
        "absent flag is false"
    );
    assert_eq!(md.default_experiment.stop_time, Some(120.0));
    assert_eq!(md.default_experiment.step_size, Some(0.01));
    assert_eq!(md.default_experiment.tolerance, None);
    assert_eq!(md.variables.len(), 8);
}

#[test]
fn reads_variables_with_types_units_and_defaults() {
    let md = ModelDescription::parse(CONTROLLER_LIKE).unwrap();
    let x = md.variable("x").unwrap();
    assert_eq!(
        (x.value_reference, x.causality, x.variability, x.base_type),
        (1, Causality::Input, Variability::Continuous, BaseType::Real)
    );
    assert_eq!(x.unit.as_deref(), Some("m"));
    assert_eq!(x.description.as_deref(), Some("north position"));
    let psi = md.variable("psi").unwrap();
    assert_eq!(
        psi.unit.as_deref(),
        Some("rad"),
        "unit from the declaredType"
    );
    assert_eq!(psi.start, Some(StartValue::Real(0.5)));
    let count = md.variable("count").unwrap();
    assert_eq!(count.base_type, BaseType::Integer);
    assert_eq!(count.variability, Variability::Fixed);
    assert_eq!(count.start, Some(StartValue::Integer(7)));
    let done = md.variable("done").unwrap();
    assert_eq!(
        (done.base_type, done.start.clone()),
        (BaseType::Boolean, None)
    );
    let path = md.variable("path").unwrap();
    assert_eq!(path.start, Some(StartValue::String("square:4".into())));
    let mode = md.variable("mode").unwrap();
    assert_eq!(
        mode.base_type,
        BaseType::Integer,
        "Enumerations are Integers"
    );
    let internal = md.variable("internal").unwrap();
    assert_eq!(
        (internal.causality, internal.variability),
        (Causality::Local, Variability::Continuous),
        "the standard's defaults"
    );
    let outputs: Vec<_> = md
        .with_causality(Causality::Output)
        .map(|v| v.name.as_str())
        .collect();
    assert_eq!(outputs, ["thruster_cmd[1]", "done"]);
}

#[test]
fn refuses_other_versions_model_exchange_and_duplicates() {
    let fmi1 = CONTROLLER_LIKE.replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"");
    assert!(matches!(
        ModelDescription::parse(&fmi1),
        Err(ModelDescriptionError::Version(v)) if v == "1.0"
    ));
    let me = CONTROLLER_LIKE.replace("<CoSimulation", "<ModelExchange");
    assert!(matches!(
        ModelDescription::parse(&me),
        Err(ModelDescriptionError::NotCoSimulation)
    ));
    let twice = CONTROLLER_LIKE.replace("name=\"psi\"", "name=\"x\"");
    assert!(matches!(
        ModelDescription::parse(&twice),
        Err(ModelDescriptionError::DuplicateName(n)) if n == "x"
    ));
    let untyped = CONTROLLER_LIKE.replace("<Real/>", "");
    assert!(matches!(
        ModelDescription::parse(&untyped),
        Err(ModelDescriptionError::NoType { name }) if name == "internal"
    ));
    assert!(matches!(
        ModelDescription::parse("<notAnFmu/>"),
        Err(ModelDescriptionError::Xml(_))
    ));
}

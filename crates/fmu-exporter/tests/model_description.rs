//! What the exporter writes for the tiny Tank model of `common`, checked against the FMI 2.0
//! standard's rules (the expected values are read off the spec, not off the code).

mod common;

use common::xml::{at, elements};
use fmu_exporter::describe::model_description;

const ROOT: &str = "fmiModelDescription";

fn tank_xml() -> String {
    fmu_exporter::model_description_xml::<common::Tank>().expect("the Tank declaration is valid")
}

#[test]
fn root_attributes_and_co_simulation_flags() {
    let xml = tank_xml();
    let all = elements(&xml);
    let root = &all[0];
    assert_eq!(root.path, ROOT);
    assert_eq!(root.get("fmiVersion"), Some("2.0"));
    assert_eq!(root.get("modelName"), Some("Tank"));
    assert_eq!(root.get("variableNamingConvention"), Some("structured"));
    assert_eq!(root.get("numberOfEventIndicators"), Some("0"));
    assert!(root.get("generationTool").is_some());
    assert_eq!(
        root.get("generationDateAndTime"),
        None,
        "no date: output is deterministic"
    );
    assert_eq!(
        root.get("guid"),
        Some(fmu_model::interface_guid(&common::info(), &common::variables()).as_str())
    );

    let cs = at(&all, &format!("{ROOT}/CoSimulation"));
    assert_eq!(cs.len(), 1);
    let expected = [
        ("modelIdentifier", "Tank"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", "false"),
    ];
    for (name, value) in expected {
        assert_eq!(cs[0].get(name), Some(value), "{name}");
    }
}

#[test]
fn elements_come_in_the_schema_order() {
    let xml = tank_xml();
    let children: Vec<String> = elements(&xml)
        .iter()
        .filter(|e| e.path.matches('/').count() == 1)
        .map(|e| {
            e.path
                .trim_start_matches("fmiModelDescription/")
                .to_string()
        })
        .collect();
    assert_eq!(
        children,
        [
            "CoSimulation",
            "UnitDefinitions",
            "TypeDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ]
    );
}

#[test]
fn units_used_are_defined_with_si_exponents() {
    let xml = tank_xml();
    let all = elements(&xml);
    let units: Vec<_> = at(&all, &format!("{ROOT}/UnitDefinitions/Unit"))
        .iter()
        .map(|u| u.get("name").unwrap().to_string())
        .collect();
    // The units the Tank's variables name, each once (catalog order).
    assert_eq!(units, ["1", "m", "m/s", "rad"]);
    let bases = at(&all, &format!("{ROOT}/UnitDefinitions/Unit/BaseUnit"));
    // m/s = m^1 s^-1.
    assert_eq!(bases[2].get("m"), Some("1"));
    assert_eq!(bases[2].get("s"), Some("-1"));
    assert_eq!(bases[2].get("kg"), None);
    let display = at(&all, &format!("{ROOT}/UnitDefinitions/Unit/DisplayUnit"));
    assert_eq!(display.len(), 1);
    assert_eq!(display[0].get("name"), Some("deg"));
    let factor: f64 = display[0].get("factor").unwrap().parse().unwrap();
    assert!((factor - 180.0 / std::f64::consts::PI).abs() < 1e-12);
}

#[test]
fn quantities_become_simple_types() {
    let xml = tank_xml();
    let all = elements(&xml);
    let types = at(&all, &format!("{ROOT}/TypeDefinitions/SimpleType"));
    let names: Vec<_> = types.iter().map(|t| t.get("name").unwrap()).collect();
    assert_eq!(names, ["Angle", "Length"]);
    let reals = at(&all, &format!("{ROOT}/TypeDefinitions/SimpleType/Real"));
    assert_eq!(reals[0].get("unit"), Some("rad"));
    assert_eq!(reals[0].get("displayUnit"), Some("deg"));
    let variables = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable/Real"));
    assert_eq!(variables[1].get("declaredType"), Some("Length"));
    assert_eq!(variables[3].get("declaredType"), Some("Angle"));
    assert_eq!(
        variables[0].get("declaredType"),
        None,
        "inflow declares no quantity"
    );
}

#[test]
fn log_categories_standard_first() {
    let xml = tank_xml();
    let all = elements(&xml);
    let names: Vec<_> = at(&all, &format!("{ROOT}/LogCategories/Category"))
        .iter()
        .map(|c| c.get("name").unwrap().to_string())
        .collect();
    let mut expected: Vec<_> = fmu_model::STANDARD_LOG_CATEGORIES
        .iter()
        .map(|(n, _)| n.to_string())
        .collect();
    expected.push("logTank".into());
    assert_eq!(names, expected);
}

#[test]
fn variables_carry_their_attributes() {
    let xml = tank_xml();
    let all = elements(&xml);
    let vars = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable"));
    assert_eq!(vars.len(), 5);
    let inflow = vars[0];
    assert_eq!(inflow.get("causality"), Some("input"));
    assert_eq!(inflow.get("variability"), Some("continuous"));
    assert_eq!(
        inflow.get("initial"),
        None,
        "inputs have no initial in FMI 2.0"
    );
    let area = vars[2];
    assert_eq!(area.get("causality"), Some("parameter"));
    assert_eq!(area.get("initial"), Some("exact"));
    let reals = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable/Real"));
    assert_eq!(reals[0].get("unit"), Some("m/s"));
    assert_eq!(reals[0].get("min").map(str::parse::<f64>), Some(Ok(-1.0)));
    assert_eq!(reals[0].get("max").map(str::parse::<f64>), Some(Ok(1.0)));
    assert_eq!(reals[2].get("start").map(str::parse::<f64>), Some(Ok(2.0)));
    assert_eq!(
        reals[1].get("start"),
        None,
        "a calculated output has no start"
    );
    let experiment = at(&all, &format!("{ROOT}/DefaultExperiment"));
    assert_eq!(
        experiment[0].get("stopTime").map(str::parse::<f64>),
        Some(Ok(10.0))
    );
    assert_eq!(
        experiment[0].get("stepSize").map(str::parse::<f64>),
        Some(Ok(0.1))
    );
    assert_eq!(experiment[0].get("tolerance"), None);
}

/// Spec 2.2.8: Outputs lists every output by 1-based index; `dependencies` are the indices of
/// the inputs, empty for no direct feedthrough. InitialUnknowns: the outputs with initial
/// calculated (both here), in index order.
#[test]
fn model_structure_by_index() {
    let xml = tank_xml();
    let all = elements(&xml);
    let outputs = at(&all, &format!("{ROOT}/ModelStructure/Outputs/Unknown"));
    let listed: Vec<_> = outputs
        .iter()
        .map(|u| (u.get("index").unwrap(), u.get("dependencies")))
        .collect();
    // level is variable 2 (no feedthrough), outflow variable 5 (depends on inflow, variable 1).
    assert_eq!(listed, [("2", Some("")), ("5", Some("1"))]);
    let initial: Vec<_> = at(
        &all,
        &format!("{ROOT}/ModelStructure/InitialUnknowns/Unknown"),
    )
    .iter()
    .map(|u| u.get("index").unwrap())
    .collect();
    assert_eq!(initial, ["2", "5"]);
    for unknown in outputs {
        assert_eq!(unknown.get("dependenciesKind"), None);
    }
}

#[test]
fn unknown_dependencies_leave_the_attribute_out() {
    let mut variables = common::variables();
    variables[4].dependencies = None;
    let xml = model_description(&common::info(), &variables).unwrap();
    let all = elements(&xml);
    let outputs = at(&all, &format!("{ROOT}/ModelStructure/Outputs/Unknown"));
    assert_eq!(outputs[1].get("index"), Some("5"));
    assert_eq!(outputs[1].get("dependencies"), None);
}

/// An output with initial="exact" is known at initialization: not an InitialUnknown; a
/// calculated parameter always is one.
#[test]
fn initial_unknowns_follow_spec_2_2_8() {
    let mut variables = common::variables();
    variables[1].initial = Some(fmu_model::Initial::Exact);
    if let fmu_model::VariableType::Real(a) = &mut variables[1].kind {
        a.start = Some(0.0);
    }
    let mut gain = fmu_model::Variable::real(9, "gain", "A derived constant").parameter();
    gain.causality = fmu_model::Causality::CalculatedParameter;
    gain.initial = None;
    variables.push(gain);
    let xml = model_description(&common::info(), &variables).unwrap();
    let all = elements(&xml);
    let initial: Vec<_> = at(
        &all,
        &format!("{ROOT}/ModelStructure/InitialUnknowns/Unknown"),
    )
    .iter()
    .map(|u| u.get("index").unwrap())
    .collect();
    assert_eq!(initial, ["5", "6"]);
}

#[test]
fn text_is_escaped() {
    let mut variables = common::variables();
    variables[0].description = "q < 1 & \"quoted\"".into();
    let xml = model_description(&common::info(), &variables).unwrap();
    let all = elements(&xml);
    let vars = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable"));
    assert_eq!(vars[0].get("description"), Some("q < 1 & \"quoted\""));
}

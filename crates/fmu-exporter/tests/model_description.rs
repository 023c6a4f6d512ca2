//! What the exporter writes for the tiny Tank model of `common`, checked against the FMI 2.0
//! standard's rules (the expected values are read off the spec and the Tank's declaration,
//! not off the code).

mod common;

use common::xml::{at, elements};
use fmi_schema::fmi2;
use fmu_exporter::ExportError;
use fmu_exporter::describe::{build, model_description};
use fmu_model::{
    Causality, Declarations, Initial, Interface, ModelInfo, RealAttributes, Variability, Variable,
    VariableType,
};

const ROOT: &str = "fmiModelDescription";

fn tank_xml() -> String {
    fmu_exporter::model_description_xml::<common::Tank>().expect("the Tank declaration is valid")
}

#[test]
fn the_file_is_utf8_xml_with_the_root_attributes() {
    let xml = tank_xml();
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"), "{xml}");
    assert!(xml.ends_with('\n'));
    let all = elements(&xml);
    let root = &all[0];
    assert_eq!(root.path, ROOT);
    assert_eq!(root.get("fmiVersion"), Some("2.0"));
    assert_eq!(root.get("modelName"), Some("Tank"));
    assert_eq!(root.get("description"), Some("A tank filled by an inflow"));
    assert_eq!(root.get("author"), Some("exporter tests"));
    assert_eq!(root.get("version"), Some("1.0"));
    assert_eq!(root.get("license"), Some("MIT"));
    assert_eq!(root.get("copyright"), None, "an empty text leaves the attribute out");
    assert_eq!(root.get("variableNamingConvention"), Some("structured"));
    assert_eq!(root.get("numberOfEventIndicators"), Some("0"));
    assert!(root.get("generationTool").is_some_and(|t| t.starts_with("fmu-exporter ")));
    assert_eq!(root.get("generationDateAndTime"), None, "no date: output is deterministic");
    assert_eq!(
        root.get("guid"),
        Some(fmu_model::interface_guid(&common::info(), &common::variables()).as_str()),
        "the GUID the export layer checks at fmi2Instantiate"
    );
}

#[test]
fn co_simulation_flags_are_those_the_layer_implements() {
    let xml = tank_xml();
    let all = elements(&xml);
    let cs = at(&all, &format!("{ROOT}/CoSimulation"));
    assert_eq!(cs.len(), 1);
    assert!(at(&all, &format!("{ROOT}/ModelExchange")).is_empty());
    let expected = [
        ("modelIdentifier", "Tank"),
        ("needsExecutionTool", "false"),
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
        .map(|e| e.path.trim_start_matches("fmiModelDescription/").to_string())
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
    assert_eq!(bases.len(), 4, "every unit has its BaseUnit");
    let exponents = |i: usize| -> Vec<(&str, &str)> {
        bases[i]
            .attributes
            .iter()
            .filter(|(_, v)| v != "0")
            .map(|(n, v)| (n.as_str(), v.as_str()))
            .filter(|(n, _)| *n != "factor" && *n != "offset")
            .collect()
    };
    assert_eq!(exponents(0), [], "1 is dimensionless");
    assert_eq!(exponents(1), [("m", "1")]);
    assert_eq!(exponents(2), [("m", "1"), ("s", "-1")], "m/s = m s^-1");
    assert_eq!(exponents(3), [("rad", "1")]);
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
    assert_eq!(reals[0].get("quantity"), Some("Angle"));
    assert_eq!(reals[0].get("unit"), Some("rad"));
    assert_eq!(reals[0].get("displayUnit"), Some("deg"));
    assert_eq!(reals[1].get("unit"), Some("m"));
    let variables = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable/Real"));
    assert_eq!(variables[1].get("declaredType"), Some("Length"));
    assert_eq!(variables[3].get("declaredType"), Some("Angle"));
    assert_eq!(variables[0].get("declaredType"), None, "inflow declares no quantity");
    // The importer's reading (spec 2.2.3): a variable of a SimpleType has its unit.
    let description = fmi2::parse(&xml).unwrap();
    let level = description.variable("level").unwrap();
    let effective = description.effective_real(level).unwrap();
    assert_eq!(effective.unit.as_deref(), Some("m"));
    assert_eq!(effective.quantity.as_deref(), Some("Length"));
    let heading = description.variable("heading").unwrap();
    let effective = description.effective_real(heading).unwrap();
    assert_eq!(effective.display_unit.as_deref(), Some("deg"));
}

#[test]
fn one_quantity_in_two_units_gives_two_simple_types() {
    let mut variables = common::variables();
    let mut depth = Variable::new("depth".into(), 9, VariableType::Real(RealAttributes::default()));
    depth.causality = Causality::Output;
    depth.initial = Some(Initial::Calculated);
    if let VariableType::Real(a) = &mut depth.kind {
        a.quantity = Some("Length".into());
        a.unit = Some("1".into());
    }
    variables.push(depth);
    let xml = model_description(&common::info(), &variables).unwrap();
    let all = elements(&xml);
    let names: Vec<_> = at(&all, &format!("{ROOT}/TypeDefinitions/SimpleType"))
        .iter()
        .map(|t| t.get("name").unwrap().to_string())
        .collect();
    assert_eq!(names, ["Angle", "Length.1", "Length.m"]);
}

#[test]
fn log_categories_standard_first() {
    let xml = tank_xml();
    let all = elements(&xml);
    let categories = at(&all, &format!("{ROOT}/LogCategories/Category"));
    let names: Vec<_> = categories.iter().map(|c| c.get("name").unwrap().to_string()).collect();
    let mut expected: Vec<_> =
        fmu_model::STANDARD_LOG_CATEGORIES.iter().map(|(n, _)| n.to_string()).collect();
    expected.push("logTank".into());
    assert_eq!(names, expected);
    assert_eq!(categories.last().unwrap().get("description"), Some("What the tank does"));
}

#[test]
fn variables_carry_their_attributes() {
    let xml = tank_xml();
    let all = elements(&xml);
    let vars = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable"));
    assert_eq!(vars.len(), 5);
    let names: Vec<_> = vars.iter().map(|v| v.get("name").unwrap()).collect();
    assert_eq!(names, ["inflow", "level", "area", "heading", "outflow"]);
    let vrs: Vec<_> = vars.iter().map(|v| v.get("valueReference").unwrap()).collect();
    assert_eq!(vrs, ["0", "1", "2", "3", "4"], "declaration order from 0");
    let inflow = vars[0];
    assert_eq!(inflow.get("description"), Some("Volume flow in"));
    assert_eq!(inflow.get("causality"), Some("input"));
    assert_eq!(inflow.get("variability"), Some("continuous"));
    assert_eq!(inflow.get("initial"), None, "inputs have no initial in FMI 2.0");
    let level = vars[1];
    assert_eq!(level.get("causality"), Some("output"));
    assert_eq!(level.get("initial"), Some("calculated"));
    let area = vars[2];
    assert_eq!(area.get("causality"), Some("parameter"));
    assert_eq!(area.get("variability"), Some("fixed"));
    assert_eq!(area.get("initial"), Some("exact"));
    let reals = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable/Real"));
    assert_eq!(reals[0].get("unit"), Some("m/s"));
    assert_eq!(reals[0].get("min").map(str::parse::<f64>), Some(Ok(-1.0)));
    assert_eq!(reals[0].get("max").map(str::parse::<f64>), Some(Ok(1.0)));
    assert_eq!(reals[0].get("start").map(str::parse::<f64>), Some(Ok(0.0)));
    assert_eq!(reals[2].get("start").map(str::parse::<f64>), Some(Ok(2.0)));
    assert_eq!(reals[2].get("min").map(str::parse::<f64>), Some(Ok(0.1)));
    assert_eq!(reals[2].get("max"), None, "no upper bound");
    assert_eq!(reals[1].get("start"), None, "a calculated output has no start");
    let experiment = at(&all, &format!("{ROOT}/DefaultExperiment"));
    assert_eq!(experiment[0].get("startTime").map(str::parse::<f64>), Some(Ok(0.0)));
    assert_eq!(experiment[0].get("stopTime").map(str::parse::<f64>), Some(Ok(10.0)));
    assert_eq!(experiment[0].get("stepSize").map(str::parse::<f64>), Some(Ok(0.1)));
    assert_eq!(experiment[0].get("tolerance"), None);
}

#[test]
fn other_types_are_written_with_their_attributes() {
    let mut variables = common::variables();
    let mut count = Variable::new(
        "count".into(),
        10,
        VariableType::Integer { start: Some(3), min: Some(0), max: Some(9) },
    );
    count.causality = Causality::Parameter;
    count.variability = Variability::Tunable;
    count.initial = Some(Initial::Exact);
    let mut on = Variable::new("on".into(), 11, VariableType::Boolean { start: Some(true) });
    on.causality = Causality::Input;
    let mut label =
        Variable::new("label".into(), 12, VariableType::String { start: Some("a <b> & c".into()) });
    label.causality = Causality::Parameter;
    label.variability = Variability::Fixed;
    variables.extend([count, on, label]);
    let xml = model_description(&common::info(), &variables).unwrap();
    let all = elements(&xml);
    let vars = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable"));
    assert_eq!(vars[5].get("variability"), Some("tunable"));
    assert_eq!(vars[6].get("variability"), Some("discrete"), "a Boolean input");
    let integer = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable/Integer"));
    assert_eq!(
        [integer[0].get("start"), integer[0].get("min"), integer[0].get("max")],
        [Some("3"), Some("0"), Some("9")]
    );
    let boolean = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable/Boolean"));
    assert_eq!(boolean[0].get("start"), Some("true"));
    let string = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable/String"));
    assert_eq!(string[0].get("start"), Some("a <b> & c"));
}

/// Spec 2.2.8: Outputs lists every output by 1-based index; `dependencies` are the indices of
/// the inputs, empty for no direct feedthrough. InitialUnknowns: the outputs with initial
/// calculated (both here), in index order.
#[test]
fn model_structure_by_index() {
    let xml = tank_xml();
    let all = elements(&xml);
    let outputs = at(&all, &format!("{ROOT}/ModelStructure/Outputs/Unknown"));
    let listed: Vec<_> =
        outputs.iter().map(|u| (u.get("index").unwrap(), u.get("dependencies"))).collect();
    // level is variable 2 (no feedthrough), outflow variable 5 (depends on inflow, variable 1).
    assert_eq!(listed, [("2", Some("")), ("5", Some("1"))]);
    let initial: Vec<_> = at(&all, &format!("{ROOT}/ModelStructure/InitialUnknowns/Unknown"))
        .iter()
        .map(|u| u.get("index").unwrap())
        .collect();
    assert_eq!(initial, ["2", "5"]);
    for unknown in outputs {
        assert_eq!(unknown.get("dependenciesKind"), None);
    }
    assert!(at(&all, &format!("{ROOT}/ModelStructure/Derivatives")).is_empty());
}

#[test]
fn dependencies_are_indices_not_value_references() {
    // Value references that differ from the indices: the dependency is written as the index
    // of the input in ModelVariables, sorted.
    let mut variables = common::variables();
    for (i, v) in variables.iter_mut().enumerate() {
        v.value_reference = 100 + 10 * i as u32;
    }
    let mut second = Variable::new(
        "inflow2".into(),
        7,
        VariableType::Real(RealAttributes { start: Some(0.0), ..RealAttributes::default() }),
    );
    second.causality = Causality::Input;
    variables.insert(0, second);
    // outflow (now variable 6) depends on inflow (variable 2, vr 100) and inflow2 (variable
    // 1, vr 7), listed in reverse.
    variables[5].dependencies = Some(vec![100, 7]);
    let xml = model_description(&common::info(), &variables).unwrap();
    let all = elements(&xml);
    let outputs = at(&all, &format!("{ROOT}/ModelStructure/Outputs/Unknown"));
    assert_eq!(outputs[1].get("index"), Some("6"));
    assert_eq!(outputs[1].get("dependencies"), Some("1 2"));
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
    variables[1].initial = Some(Initial::Exact);
    if let VariableType::Real(a) = &mut variables[1].kind {
        a.start = Some(0.0);
    }
    let mut gain = Variable::new("gain".into(), 9, VariableType::Real(RealAttributes::default()));
    gain.description = "A derived constant".into();
    gain.causality = Causality::CalculatedParameter;
    gain.variability = Variability::Fixed;
    variables.push(gain);
    let xml = model_description(&common::info(), &variables).unwrap();
    let all = elements(&xml);
    let initial: Vec<_> = at(&all, &format!("{ROOT}/ModelStructure/InitialUnknowns/Unknown"))
        .iter()
        .map(|u| u.get("index").unwrap())
        .collect();
    assert_eq!(initial, ["5", "6"]);
}

#[test]
fn text_is_escaped() {
    let mut variables = common::variables();
    variables[0].description = "q < 1 & \"quoted\" 'too' > 0".into();
    let xml = model_description(&common::info(), &variables).unwrap();
    assert!(!xml.contains("q < 1"), "a raw < in an attribute");
    let all = elements(&xml);
    let vars = at(&all, &format!("{ROOT}/ModelVariables/ScalarVariable"));
    assert_eq!(vars[0].get("description"), Some("q < 1 & \"quoted\" 'too' > 0"));
}

#[test]
fn the_importer_reads_back_what_was_built() {
    let xml = tank_xml();
    let built = build(&common::info(), &common::variables()).unwrap();
    assert_eq!(fmi2::parse(&xml).expect("reads as FMI 2.0"), built);
}

/// A model whose declaration `Declarations::finish` refuses.
struct Broken;

impl Interface for Broken {
    fn info() -> ModelInfo {
        let mut info = common::info();
        info.model_name = "Broken".into();
        info.model_identifier = "Broken".into();
        info
    }

    fn declare(d: &mut Declarations<Self>) {
        d.real("u", |_| 0.0).input().start(0.0); // an input nobody can set
    }
}

#[test]
fn a_declaration_the_layer_can_not_use_is_refused() {
    let error = fmu_exporter::model_description_xml::<Broken>().unwrap_err();
    assert!(
        matches!(&error, ExportError::Declaration(m) if m.contains("\"u\"") && m.contains("without a setter")),
        "{error}"
    );
}

#[test]
fn a_sampled_model_names_its_period_in_the_masters_annotation() {
    assert!(
        at(&elements(&tank_xml()), &format!("{ROOT}/VendorAnnotations")).is_empty(),
        "no annotation for a model that does not say it is sampled"
    );
    let mut info = common::info();
    info.sample_period_parameter = Some("area".into());
    let xml = model_description(&info, &common::variables()).unwrap();
    let all = elements(&xml);
    let tools = at(&all, &format!("{ROOT}/VendorAnnotations/Tool"));
    assert_eq!(tools.len(), 1);
    assert_eq!(tools[0].get("name"), Some(fmi2::MASTER_TOOL));
    let sampling = at(&all, &format!("{ROOT}/VendorAnnotations/Tool/Sampling"));
    assert_eq!(sampling.len(), 1);
    assert_eq!(sampling[0].get("periodVariable"), Some("area"));
    // The schema's sequence: DefaultExperiment, VendorAnnotations, ModelVariables.
    let position = |path: &str| all.iter().position(|e| e.path == format!("{ROOT}/{path}"));
    assert!(position("DefaultExperiment") < position("VendorAnnotations"));
    assert!(position("VendorAnnotations") < position("ModelVariables"));
    assert_eq!(fmi2::parse(&xml).unwrap().sampling_period_variable(), Some("area"));
    // Not a Real parameter: an output, a name the model does not declare.
    for name in ["level", "nothing"] {
        info.sample_period_parameter = Some(name.into());
        let error = build(&info, &common::variables()).unwrap_err();
        assert!(
            matches!(&error, ExportError::Declaration(m) if m.contains(&format!("\"{name}\""))),
            "{error}"
        );
    }
}

/// `#[fmu(sampled_by = "...")]` of the derive, for a model whose period is a field.
#[derive(fmu_model::FmuInterface)]
#[fmu(step_size = 0.01, sampled_by = "period")]
#[allow(dead_code)]
struct Sampled {
    #[fmu(parameter, unit = "s", min = 1e-3, start = 0.1, description = "Sample period")]
    period: f64,
    #[fmu(output, description = "The sampled output")]
    y: f64,
}

#[test]
fn the_derive_declares_a_sampled_model() {
    assert_eq!(Sampled::info().sample_period_parameter.as_deref(), Some("period"));
    let xml = fmu_exporter::model_description_xml::<Sampled>().expect("a valid declaration");
    let description = fmi2::parse(&xml).unwrap();
    assert_eq!(description.sampling_period_variable(), Some("period"));
}

//! The FMI 3.0 modelDescription.xml (spec 2.4) of a model, from the same declaration as the
//! FMI 2.0 one (`describe`): checked by the same `validate`, with the same units, type
//! definitions, log categories and default experiment, and the variables seen through
//! `fmu_model::fmi3_view` (arrays with their dimension, the independent variable `time`).
//! The instantiation token is the FMI 2.0 GUID (`fmu_model::interface_guid`): both name the
//! one declaration.

use fmi_schema::fmi3::{self, ModelDescription};
use fmu_model::fmi3_view::{Fmi3Kind, Fmi3Variable, fmi3_variables};
use fmu_model::{
    Causality, ModelInfo, RealAttributes, STANDARD_LOG_CATEGORIES, ValueReference, Variability,
    Variable, VariableType, interface_guid,
};

use crate::describe::{
    GENERATION_TOOL, SimpleTypes, is_calculated, is_initial_unknown, non_empty, type_key,
    unit_definitions,
};
use crate::error::ExportError;
use crate::validate::validate;

/// The FMI 3.0 modelDescription.xml for a declaration, or why the standard forbids it.
pub fn model_description(info: &ModelInfo, variables: &[Variable]) -> Result<String, ExportError> {
    let description = build(info, variables)?;
    fmi3::to_xml(&description).map_err(|e| ExportError::Xml(e.to_string()))
}

/// The checked declaration as the FMI 3.0 schema's types.
pub fn build(info: &ModelInfo, variables: &[Variable]) -> Result<ModelDescription, ExportError> {
    validate(info, variables)?;
    let view = fmi3_variables(variables);
    let types = SimpleTypes::new(variables);
    // The units of the declaration and `s` of time, in the catalog's order.
    let mut with_time = variables.to_vec();
    with_time.push(time_as_declared(&view));
    let units = unit_definitions(&with_time)?;
    let experiment = &info.default_experiment;
    let own_categories =
        info.log_categories.iter().map(|(name, description)| (name.as_ref(), description.as_ref()));
    Ok(ModelDescription {
        fmi_version: fmi3::FMI_VERSION.to_string(),
        model_name: info.model_name.to_string(),
        instantiation_token: interface_guid(info, variables),
        description: non_empty(&info.description),
        author: non_empty(&info.author),
        version: non_empty(&info.version),
        copyright: non_empty(&info.copyright),
        license: non_empty(&info.license),
        generation_tool: Some(GENERATION_TOOL.to_string()),
        variable_naming_convention: fmi_schema::fmi2::NamingConvention::Structured,
        model_exchange: (!fmu_model::continuous_states(variables).is_empty()).then(|| {
            fmi3::ModelExchange {
                model_identifier: info.model_identifier.to_string(),
                ..fmu_model::capabilities::MODEL_EXCHANGE_FMI3
            }
        }),
        co_simulation: Some(fmi3::CoSimulation {
            model_identifier: info.model_identifier.to_string(),
            ..fmu_model::capabilities::CO_SIMULATION_FMI3
        }),
        unit_definitions: units.map(|u| fmi3::UnitDefinitions {
            units: u
                .units
                .into_iter()
                .map(|unit| fmi3::Unit {
                    name: unit.name,
                    base_unit: unit.base_unit,
                    display_units: unit
                        .display_units
                        .into_iter()
                        .map(|d| fmi3::DisplayUnit {
                            name: d.name,
                            factor: d.factor,
                            offset: d.offset,
                        })
                        .collect(),
                })
                .collect(),
        }),
        type_definitions: types.definitions().map(|t| fmi3::TypeDefinitions {
            float64_types: t
                .simple_types
                .into_iter()
                .map(|simple| {
                    let real = simple.real.unwrap_or_default();
                    fmi3::Float64Type {
                        name: simple.name,
                        description: simple.description,
                        quantity: real.quantity,
                        unit: real.unit,
                        display_unit: real.display_unit,
                    }
                })
                .collect(),
        }),
        log_categories: Some(fmi3::LogCategories {
            categories: STANDARD_LOG_CATEGORIES
                .iter()
                .copied()
                .chain(own_categories)
                .map(|(name, description)| fmi_schema::fmi2::Category {
                    name: name.to_string(),
                    description: Some(description.to_string()),
                })
                .collect(),
        }),
        default_experiment: Some(fmi_schema::fmi2::DefaultExperiment {
            start_time: Some(experiment.start_time),
            stop_time: Some(experiment.stop_time),
            tolerance: experiment.tolerance,
            step_size: Some(experiment.step_size),
        }),
        model_variables: fmi3::ModelVariables {
            variables: view.iter().map(|v| variable(v, &view, variables, &types)).collect(),
        },
        model_structure: model_structure(&view, variables),
        annotations: info.sample_period_parameter.as_deref().map(fmi3::Annotations::sampled_by),
    })
}

/// `time` as a declared variable, for the unit catalog.
fn time_as_declared(view: &[Fmi3Variable]) -> Variable {
    let time = view.iter().find(|v| v.kind == Fmi3Kind::Time).expect("the view has time");
    let mut variable = Variable::new(
        time.name.clone(),
        time.value_reference,
        VariableType::Real(RealAttributes { unit: Some("s".into()), ..RealAttributes::default() }),
    );
    variable.causality = Causality::Independent;
    variable
}

/// The FMI 3.0 value reference that carries a declared scalar (its array's, or its own).
fn owner(view: &[Fmi3Variable], variables: &[Variable], vr: ValueReference) -> Option<u32> {
    let position = variables.iter().position(|v| v.value_reference == vr)?;
    view.iter().find(|v| v.elements().contains(&position)).map(|v| v.value_reference)
}

/// One description for an array: the elements' own when they agree, else each after its
/// index.
fn description(elements: &[&Variable]) -> Option<String> {
    let first = &elements[0].description;
    if elements.iter().all(|e| &e.description == first) {
        return non_empty(first);
    }
    let parts: Vec<String> = elements
        .iter()
        .enumerate()
        .map(|(i, e)| format!("[{}] {}", i + 1, e.description))
        .collect();
    Some(parts.join("; "))
}

fn variable(
    v: &Fmi3Variable,
    view: &[Fmi3Variable],
    variables: &[Variable],
    types: &SimpleTypes,
) -> fmi3::Variable {
    if v.kind == Fmi3Kind::Time {
        return fmi3::Variable::Float64(fmi3::Float64 {
            name: v.name.clone(),
            value_reference: v.value_reference,
            description: Some("Simulation time".to_string()),
            causality: Causality::Independent,
            variability: Some(Variability::Continuous),
            unit: Some("s".to_string()),
            ..fmi3::Float64::default()
        });
    }
    let elements: Vec<&Variable> = v.elements().iter().map(|&i| &variables[i]).collect();
    let first = elements[0];
    let dimensions = match v.kind {
        Fmi3Kind::Array(_) => {
            vec![fmi3::Dimension { start: Some(elements.len() as u64), value_reference: None }]
        }
        _ => Vec::new(),
    };
    let (name, value_reference) = (v.name.clone(), v.value_reference);
    let (causality, variability, initial) =
        (first.causality, Some(first.variability), first.initial);
    let description = description(&elements);
    match &first.kind {
        VariableType::Real(a) => {
            let declared = type_key(&first.kind).and_then(|key| types.names.get(&key));
            let own = |x: &Option<fmu_model::Text>| match declared {
                Some(_) => None,
                None => x.as_deref().map(str::to_string),
            };
            let starts: Option<Vec<f64>> = elements
                .iter()
                .map(|e| match &e.kind {
                    VariableType::Real(a) => a.start,
                    _ => None,
                })
                .collect();
            fmi3::Variable::Float64(fmi3::Float64 {
                name,
                value_reference,
                description,
                causality,
                variability,
                initial,
                declared_type: declared.cloned(),
                quantity: own(&a.quantity),
                unit: own(&a.unit),
                display_unit: own(&a.display_unit),
                min: a.min,
                max: a.max,
                nominal: a.nominal,
                start: starts,
                // A state's derivative names the state by its FMI 3.0 value reference.
                derivative: first.derivative_of.and_then(|vr| owner(view, variables, vr)),
                dimensions,
            })
        }
        VariableType::Integer { min, max, .. } => {
            let starts: Option<Vec<i32>> = elements
                .iter()
                .map(|e| match &e.kind {
                    VariableType::Integer { start, .. } => *start,
                    _ => None,
                })
                .collect();
            fmi3::Variable::Int32(fmi3::Int32 {
                name,
                value_reference,
                description,
                causality,
                variability,
                initial,
                min: *min,
                max: *max,
                start: starts,
                dimensions,
            })
        }
        VariableType::Boolean { .. } => {
            let starts: Option<Vec<bool>> = elements
                .iter()
                .map(|e| match &e.kind {
                    VariableType::Boolean { start } => *start,
                    _ => None,
                })
                .collect();
            fmi3::Variable::Boolean(fmi3::Boolean {
                name,
                value_reference,
                description,
                causality,
                variability,
                initial,
                start: starts,
                dimensions,
            })
        }
        VariableType::String { .. } => {
            let starts: Vec<fmi3::StringStart> = elements
                .iter()
                .filter_map(|e| match &e.kind {
                    VariableType::String { start } => start.clone(),
                    _ => None,
                })
                .map(|value| fmi3::StringStart { value })
                .collect();
            fmi3::Variable::String(fmi3::StringVariable {
                name,
                value_reference,
                description,
                causality,
                variability,
                initial,
                dimensions,
                start: starts,
            })
        }
    }
}

/// Spec 2.4.8, by value reference: every output in the order of ModelVariables, with the
/// FMI 3.0 variables of the inputs it depends on (for an array, those of any element) and,
/// for a Model Exchange model, every continuous state (as for FMI 2.0, `describe`); each
/// state derivative (`ContinuousStateDerivative`, in the order of the state vector) with
/// the FMI 3.0 variables of the states and inputs it is declared to depend on (an input
/// array as a whole); the initial unknowns as for FMI 2.0: outputs with initial
/// approx or calculated, calculated parameters, and the states and derivatives with initial
/// approx or calculated.
fn model_structure(view: &[Fmi3Variable], variables: &[Variable]) -> fmi3::ModelStructure {
    let mut structure = fmi3::ModelStructure::default();
    let states = fmu_model::continuous_states(variables);
    let state_vrs: Vec<u32> = states
        .iter()
        .filter_map(|&(state, _)| owner(view, variables, variables[state].value_reference))
        .collect();
    let in_state_vector =
        |i: usize| states.iter().any(|&(state, derivative)| i == state || i == derivative);
    for v in view {
        let Some(&position) = v.elements().first() else { continue };
        let first = &variables[position];
        if first.causality == Causality::Output {
            // The union of the elements' (all Some or all None, fmi3_view groups no others).
            let dependencies = first.dependencies.as_ref().map(|_| {
                let mut owners: Vec<u32> = v
                    .elements()
                    .iter()
                    .flat_map(|&e| variables[e].dependencies.iter().flatten())
                    .filter_map(|&vr| owner(view, variables, vr))
                    .chain(state_vrs.iter().copied())
                    .collect();
                owners.sort_unstable();
                owners.dedup();
                owners
            });
            structure
                .outputs
                .push(fmi3::Unknown { value_reference: v.value_reference, dependencies });
        }
        if is_initial_unknown(first) || (in_state_vector(position) && is_calculated(first)) {
            structure
                .initial_unknowns
                .push(fmi3::Unknown { value_reference: v.value_reference, dependencies: None });
        }
    }
    structure.continuous_state_derivatives = states
        .iter()
        .filter_map(|&(_, derivative)| {
            let value_reference = owner(view, variables, variables[derivative].value_reference)?;
            let dependencies = variables[derivative].dependencies.as_ref().map(|vrs| {
                let mut owners: Vec<u32> =
                    vrs.iter().filter_map(|&vr| owner(view, variables, vr)).collect();
                owners.sort_unstable();
                owners.dedup();
                owners
            });
            Some(fmi3::Unknown { value_reference, dependencies })
        })
        .collect();
    structure
}

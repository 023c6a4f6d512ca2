//! modelDescription.xml from a model's declaration (spec 2.2): the declaration is checked,
//! turned into the `fmi_schema::fmi2` types (the ones the importer reads with), and written
//! by quick-xml.
//!
//! The output depends on nothing but the declaration (no date, no host), so two generations
//! give the same bytes and the committed copy under `modelDescription/` can be checked.

use std::collections::BTreeMap;

use fmi_schema::fmi2::{self, ModelDescription};
use fmi_schema::rules::effective_initial;
use fmu_model::units::{self, BaseUnit};
use fmu_model::{
    Causality, Initial, ModelInfo, STANDARD_LOG_CATEGORIES, Variable, VariableType, interface_guid,
};

use crate::error::ExportError;
use crate::validate::validate;

/// The `generationTool` attribute.
pub const GENERATION_TOOL: &str = concat!("fmu-exporter ", env!("CARGO_PKG_VERSION"));

/// modelDescription.xml for a declaration, or why the standard forbids it.
pub fn model_description(info: &ModelInfo, variables: &[Variable]) -> Result<String, ExportError> {
    let description = build(info, variables)?;
    fmi2::to_xml(&description).map_err(|e| ExportError::Xml(e.to_string()))
}

pub(crate) fn non_empty(text: &str) -> Option<String> {
    (!text.is_empty()).then(|| text.to_string())
}

/// The checked declaration as the schema's types.
pub fn build(info: &ModelInfo, variables: &[Variable]) -> Result<ModelDescription, ExportError> {
    validate(info, variables)?;
    let types = SimpleTypes::new(variables);
    let experiment = &info.default_experiment;
    let own_categories =
        info.log_categories.iter().map(|(name, description)| (name.as_ref(), description.as_ref()));
    Ok(ModelDescription {
        fmi_version: fmi2::FMI_VERSION.to_string(),
        model_name: info.model_name.to_string(),
        guid: interface_guid(info, variables),
        description: non_empty(&info.description),
        author: non_empty(&info.author),
        version: non_empty(&info.version),
        copyright: non_empty(&info.copyright),
        license: non_empty(&info.license),
        generation_tool: Some(GENERATION_TOOL.to_string()),
        generation_date_and_time: None,
        variable_naming_convention: fmi2::NamingConvention::Structured,
        number_of_event_indicators: Some(0),
        model_exchange: (!fmu_model::continuous_states(variables).is_empty()).then(|| {
            fmi2::ModelExchange {
                model_identifier: info.model_identifier.to_string(),
                ..fmu_model::capabilities::MODEL_EXCHANGE
            }
        }),
        co_simulation: Some(fmi2::CoSimulation {
            model_identifier: info.model_identifier.to_string(),
            ..fmu_model::capabilities::CO_SIMULATION
        }),
        unit_definitions: unit_definitions(variables)?,
        type_definitions: types.definitions(),
        log_categories: Some(fmi2::LogCategories {
            categories: STANDARD_LOG_CATEGORIES
                .iter()
                .copied()
                .chain(own_categories)
                .map(|(name, description)| fmi2::Category {
                    name: name.to_string(),
                    description: Some(description.to_string()),
                })
                .collect(),
        }),
        default_experiment: Some(fmi2::DefaultExperiment {
            start_time: Some(experiment.start_time),
            stop_time: Some(experiment.stop_time),
            tolerance: experiment.tolerance,
            step_size: Some(experiment.step_size),
        }),
        vendor_annotations: info
            .sample_period_parameter
            .as_deref()
            .map(fmi2::VendorAnnotations::sampled_by),
        model_variables: fmi2::ModelVariables {
            variables: variables.iter().map(|v| scalar_variable(v, variables, &types)).collect(),
        },
        model_structure: model_structure(variables),
    })
}

/// Every unit the Real variables name, in the order of `fmu_model::units::UNITS`, with its
/// base-unit exponents and display units (spec 2.2.2).
pub(crate) fn unit_definitions(
    variables: &[Variable],
) -> Result<Option<fmi2::UnitDefinitions>, ExportError> {
    let mut used = Vec::new();
    for variable in variables {
        if let VariableType::Real(attributes) = &variable.kind
            && let Some(name) = &attributes.unit
        {
            let unit = units::unit(name).ok_or_else(|| ExportError::UnknownUnit {
                variable: variable.name.clone(),
                unit: name.to_string(),
            })?;
            used.push(unit.name);
        }
    }
    let units: Vec<_> = units::all()
        .filter(|unit| used.contains(&unit.name))
        .map(|unit| fmi2::Unit {
            name: unit.name.to_string(),
            base_unit: Some(base_unit(&unit.base)),
            display_units: unit
                .display_units
                .iter()
                .map(|d| fmi2::DisplayUnit {
                    name: d.name.to_string(),
                    factor: d.factor,
                    offset: d.offset,
                })
                .collect(),
        })
        .collect();
    Ok((!units.is_empty()).then_some(fmi2::UnitDefinitions { units }))
}

fn base_unit(base: &BaseUnit) -> fmi2::BaseUnit {
    fmi2::BaseUnit {
        kg: base.kg,
        m: base.m,
        s: base.s,
        a: base.a,
        k: base.k,
        mol: base.mol,
        cd: base.cd,
        rad: base.rad,
        ..fmi2::BaseUnit::default()
    }
}

/// The (quantity, unit, displayUnit) of a Real that declares a quantity.
pub(crate) type TypeKey<'a> = (&'a str, Option<&'a str>, Option<&'a str>);

/// One SimpleType per distinct [`TypeKey`] (spec 2.2.3), named after the quantity, or after
/// quantity, unit and display unit where one quantity comes in several units.
pub(crate) struct SimpleTypes<'a> {
    pub(crate) names: BTreeMap<TypeKey<'a>, String>,
}

pub(crate) fn type_key(kind: &VariableType) -> Option<TypeKey<'_>> {
    match kind {
        VariableType::Real(a) => {
            a.quantity.as_deref().map(|q| (q, a.unit.as_deref(), a.display_unit.as_deref()))
        }
        _ => None,
    }
}

impl<'a> SimpleTypes<'a> {
    pub(crate) fn new(variables: &'a [Variable]) -> Self {
        let keys: Vec<TypeKey<'a>> = variables.iter().filter_map(|v| type_key(&v.kind)).collect();
        let mut names = BTreeMap::new();
        for &key in &keys {
            let (quantity, unit, display) = key;
            let shared = keys.iter().any(|other| other.0 == quantity && *other != key);
            let name = if shared {
                let mut name = format!("{quantity}.{}", unit.unwrap_or("none"));
                if let Some(display) = display {
                    name.push('.');
                    name.push_str(display);
                }
                name
            } else {
                quantity.to_string()
            };
            names.insert(key, name);
        }
        SimpleTypes { names }
    }

    pub(crate) fn definitions(&self) -> Option<fmi2::TypeDefinitions> {
        let mut simple_types: Vec<_> = self
            .names
            .iter()
            .map(|(&(quantity, unit, display), name)| fmi2::SimpleType {
                name: name.clone(),
                real: Some(fmi2::Real {
                    quantity: Some(quantity.to_string()),
                    unit: unit.map(str::to_string),
                    display_unit: display.map(str::to_string),
                    ..fmi2::Real::default()
                }),
                ..fmi2::SimpleType::default()
            })
            .collect();
        simple_types.sort_by(|a, b| a.name.cmp(&b.name));
        (!simple_types.is_empty()).then_some(fmi2::TypeDefinitions { simple_types })
    }
}

fn scalar_variable(
    variable: &Variable,
    variables: &[Variable],
    types: &SimpleTypes,
) -> fmi2::ScalarVariable {
    let index_of = |vr| variables.iter().position(|v| v.value_reference == vr);
    let mut scalar = fmi2::ScalarVariable {
        name: variable.name.clone(),
        value_reference: variable.value_reference,
        description: non_empty(&variable.description),
        causality: variable.causality,
        variability: variable.variability,
        initial: variable.initial,
        ..fmi2::ScalarVariable::default()
    };
    match &variable.kind {
        VariableType::Real(a) => {
            let declared = type_key(&variable.kind).and_then(|key| types.names.get(&key));
            // A variable of a SimpleType inherits its quantity and units (spec 2.2.3).
            let own = |x: &Option<fmu_model::Text>| match declared {
                Some(_) => None,
                None => x.as_deref().map(str::to_string),
            };
            scalar.real = Some(fmi2::Real {
                declared_type: declared.cloned(),
                quantity: own(&a.quantity),
                unit: own(&a.unit),
                display_unit: own(&a.display_unit),
                min: a.min,
                max: a.max,
                nominal: a.nominal,
                start: a.start,
                derivative: variable
                    .derivative_of
                    .and_then(index_of)
                    .and_then(|i| u32::try_from(i + 1).ok()),
                ..fmi2::Real::default()
            });
        }
        VariableType::Integer { start, min, max } => {
            scalar.integer = Some(fmi2::Integer {
                min: *min,
                max: *max,
                start: *start,
                ..fmi2::Integer::default()
            });
        }
        VariableType::Boolean { start } => {
            scalar.boolean = Some(fmi2::Boolean { start: *start, ..fmi2::Boolean::default() });
        }
        VariableType::String { start } => {
            scalar.string =
                Some(fmi2::StringType { start: start.clone(), ..fmi2::StringType::default() });
        }
    }
    scalar
}

/// Spec 2.2.8. Outputs: every output, with the 1-based indices of the inputs it depends on
/// and, for a Model Exchange model, of every continuous state (the Knowns of an output in
/// Model Exchange are the inputs and the states; the declaration says which inputs, and an
/// output that depends on none still follows the state: all of them are listed, which is
/// never wrong). Derivatives (Model Exchange): each state derivative with the states and
/// inputs its declaration says it depends on (`ContinuousState::dependencies`; without them
/// on every Known, the attribute left out). InitialUnknowns: outputs with initial approx or
/// calculated, calculated parameters, and for Model Exchange the states and derivatives
/// with initial approx or calculated (spec 2.2.8, InitialUnknowns), in index order,
/// depending on every Known.
fn model_structure(variables: &[Variable]) -> fmi2::ModelStructure {
    let index_of = |vr| variables.iter().position(|v| v.value_reference == vr).map(|i| i + 1);
    let states = fmu_model::continuous_states(variables);
    let state_indices: Vec<usize> = states.iter().map(|&(state, _)| state + 1).collect();
    let outputs: Vec<_> = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| fmi2::Unknown {
            index: i + 1,
            dependencies: v.dependencies.as_ref().map(|vrs| {
                let mut indices: Vec<usize> = vrs.iter().filter_map(|&vr| index_of(vr)).collect();
                indices.extend(&state_indices);
                indices.sort_unstable();
                indices
            }),
            dependencies_kind: None,
        })
        .collect();
    let derivatives: Vec<_> = states
        .iter()
        .map(|&(_, derivative)| fmi2::Unknown {
            index: derivative + 1,
            dependencies: variables[derivative].dependencies.as_ref().map(|vrs| {
                let mut indices: Vec<usize> = vrs.iter().filter_map(|&vr| index_of(vr)).collect();
                indices.sort_unstable();
                indices
            }),
            dependencies_kind: None,
        })
        .collect();
    let in_state_vector =
        |i: usize| states.iter().any(|&(state, derivative)| i == state || i == derivative);
    let initial_unknowns: Vec<_> = variables
        .iter()
        .enumerate()
        .filter(|&(i, v)| is_initial_unknown(v) || (in_state_vector(i) && is_calculated(v)))
        .map(|(i, _)| fmi2::Unknown { index: i + 1, ..fmi2::Unknown::default() })
        .collect();
    let list = |unknowns: Vec<fmi2::Unknown>| {
        (!unknowns.is_empty()).then_some(fmi2::UnknownList { unknowns })
    };
    fmi2::ModelStructure {
        outputs: list(outputs),
        derivatives: list(derivatives),
        initial_unknowns: list(initial_unknowns),
    }
}

/// initial approx or calculated (explicitly or by default).
pub(crate) fn is_calculated(variable: &Variable) -> bool {
    let initial = effective_initial(variable.causality, variable.variability, variable.initial);
    matches!(initial, Some(Initial::Approx | Initial::Calculated))
}

pub(crate) fn is_initial_unknown(variable: &Variable) -> bool {
    let initial = effective_initial(variable.causality, variable.variability, variable.initial);
    match variable.causality {
        Causality::Output => matches!(initial, Some(Initial::Approx | Initial::Calculated)),
        Causality::CalculatedParameter => true,
        _ => false,
    }
}

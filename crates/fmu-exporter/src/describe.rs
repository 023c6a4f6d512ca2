//! modelDescription.xml from a model's declaration (spec 2.2): the declaration is checked,
//! turned into the [`crate::schema`] structs, and serialized by quick-xml.
//!
//! The output depends on nothing but the declaration (no date, no host), so two generations
//! give the same bytes and the committed copy under `modelDescription/` can be checked.

use std::collections::BTreeMap;

use fmu_model::units::{self, BaseUnit};
use fmu_model::{
    Causality, Initial, ModelInfo, STANDARD_LOG_CATEGORIES, Variable, VariableType, interface_guid,
};
use serde::Serialize;

use crate::error::ExportError;
use crate::rules::{causality_name, effective_initial, initial_name, variability_name};
use crate::schema;
use crate::validate::validate;

/// The `generationTool` attribute.
pub const GENERATION_TOOL: &str = concat!("fmu-exporter ", env!("CARGO_PKG_VERSION"));

/// modelDescription.xml for a declaration, or why the standard forbids it.
pub fn model_description(info: &ModelInfo, variables: &[Variable]) -> Result<String, ExportError> {
    let description = build(info, variables)?;
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let mut serializer = quick_xml::se::Serializer::new(&mut xml);
    serializer.indent(' ', 2);
    description
        .serialize(serializer)
        .map_err(|e| ExportError::Xml(e.to_string()))?;
    xml.push('\n');
    Ok(xml)
}

/// A real number as an `xs:double`: the shortest text that reads back to the same `f64`.
pub fn real(x: f64) -> String {
    format!("{x:?}")
}

fn non_empty(text: &str) -> Option<String> {
    (!text.is_empty()).then(|| text.to_string())
}

/// The checked declaration as the schema's structs.
pub fn build(
    info: &ModelInfo,
    variables: &[Variable],
) -> Result<schema::ModelDescription, ExportError> {
    validate(info, variables)?;
    let types = SimpleTypes::new(variables);
    let experiment = &info.default_experiment;
    Ok(schema::ModelDescription {
        fmi_version: "2.0",
        model_name: info.model_name.to_string(),
        guid: interface_guid(info, variables),
        description: non_empty(info.description),
        author: non_empty(info.author),
        version: non_empty(info.version),
        copyright: non_empty(info.copyright),
        license: non_empty(info.license),
        generation_tool: GENERATION_TOOL.to_string(),
        variable_naming_convention: "structured",
        number_of_event_indicators: 0,
        co_simulation: co_simulation(info),
        unit_definitions: unit_definitions(variables)?,
        type_definitions: types.definitions(),
        log_categories: schema::LogCategories {
            categories: STANDARD_LOG_CATEGORIES
                .iter()
                .chain(info.log_categories)
                .map(|(name, description)| schema::Category {
                    name: name.to_string(),
                    description: description.to_string(),
                })
                .collect(),
        },
        default_experiment: schema::DefaultExperiment {
            start_time: real(experiment.start_time),
            stop_time: real(experiment.stop_time),
            tolerance: experiment.tolerance.map(real),
            step_size: real(experiment.step_size),
        },
        model_variables: schema::ModelVariables {
            variables: variables
                .iter()
                .map(|v| scalar_variable(v, &types))
                .collect(),
        },
        model_structure: model_structure(variables),
    })
}

/// The capabilities that `fmi-export` implements (spec 4.3.1), from the one place that
/// states them, `fmi_export::CAPABILITIES`.
fn co_simulation(info: &ModelInfo) -> schema::CoSimulation {
    let c = fmi_export::CAPABILITIES;
    schema::CoSimulation {
        model_identifier: info.model_identifier.to_string(),
        needs_execution_tool: c.needs_execution_tool,
        can_handle_variable_communication_step_size: c.can_handle_variable_communication_step_size,
        can_interpolate_inputs: c.can_interpolate_inputs,
        max_output_derivative_order: c.max_output_derivative_order,
        can_run_asynchronuously: c.can_run_asynchronuously,
        can_be_instantiated_only_once_per_process: c.can_be_instantiated_only_once_per_process,
        can_not_use_memory_management_functions: c.can_not_use_memory_management_functions,
        can_get_and_set_fmu_state: c.can_get_and_set_fmu_state,
        can_serialize_fmu_state: c.can_serialize_fmu_state,
        provides_directional_derivative: c.provides_directional_derivative,
    }
}

/// Every unit the Real variables name, in the order of `fmu_model::units::UNITS`, with its
/// base-unit exponents and display units (spec 2.2.2).
fn unit_definitions(
    variables: &[Variable],
) -> Result<Option<schema::UnitDefinitions>, ExportError> {
    let mut used = Vec::new();
    for variable in variables {
        if let VariableType::Real(attributes) = &variable.kind
            && let Some(name) = attributes.unit
        {
            let unit = units::unit(name).ok_or_else(|| ExportError::UnknownUnit {
                variable: variable.name.clone(),
                unit: name.to_string(),
            })?;
            used.push(unit.name);
        }
    }
    let units: Vec<_> = units::UNITS
        .iter()
        .filter(|unit| used.contains(&unit.name))
        .map(|unit| schema::Unit {
            name: unit.name.to_string(),
            base_unit: base_unit(&unit.base),
            display_units: unit
                .display_units
                .iter()
                .map(|d| schema::DisplayUnit {
                    name: d.name.to_string(),
                    factor: real(d.factor),
                    offset: real(d.offset),
                })
                .collect(),
        })
        .collect();
    Ok((!units.is_empty()).then_some(schema::UnitDefinitions { units }))
}

fn base_unit(base: &BaseUnit) -> schema::BaseUnit {
    schema::BaseUnit {
        kg: base.kg,
        m: base.m,
        s: base.s,
        a: base.a,
        k: base.k,
        mol: base.mol,
        cd: base.cd,
        rad: base.rad,
    }
}

/// The (quantity, unit, displayUnit) of a Real that declares a quantity.
type TypeKey = (&'static str, Option<&'static str>, Option<&'static str>);

/// One SimpleType per distinct [`TypeKey`] (spec 2.2.3), named after the quantity, or after
/// quantity, unit and display unit where one quantity comes in several units.
struct SimpleTypes {
    names: BTreeMap<TypeKey, String>,
}

impl SimpleTypes {
    fn new(variables: &[Variable]) -> Self {
        let keys: Vec<TypeKey> = variables
            .iter()
            .filter_map(|v| match &v.kind {
                VariableType::Real(a) => a.quantity.map(|q| (q, a.unit, a.display_unit)),
                _ => None,
            })
            .collect();
        let mut names = BTreeMap::new();
        for &key in &keys {
            let (quantity, unit, display) = key;
            let shared = keys
                .iter()
                .any(|other| other.0 == quantity && *other != key);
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

    fn name(&self, key: &TypeKey) -> Option<&String> {
        self.names.get(key)
    }

    fn definitions(&self) -> Option<schema::TypeDefinitions> {
        let mut simple_types: Vec<_> = self
            .names
            .iter()
            .map(|(&(quantity, unit, display), name)| schema::SimpleType {
                name: name.clone(),
                real: schema::RealType {
                    quantity: quantity.to_string(),
                    unit: unit.map(str::to_string),
                    display_unit: display.map(str::to_string),
                },
            })
            .collect();
        simple_types.sort_by(|a, b| a.name.cmp(&b.name));
        (!simple_types.is_empty()).then_some(schema::TypeDefinitions { simple_types })
    }
}

fn scalar_variable(variable: &Variable, types: &SimpleTypes) -> schema::ScalarVariable {
    schema::ScalarVariable {
        name: variable.name.clone(),
        value_reference: variable.value_reference,
        description: non_empty(&variable.description),
        causality: causality_name(variable.causality),
        variability: variability_name(variable.variability),
        initial: variable.initial.map(initial_name),
        kind: typed_attributes(&variable.kind, types),
    }
}

fn typed_attributes(kind: &VariableType, types: &SimpleTypes) -> schema::TypedAttributes {
    match kind {
        VariableType::Real(a) => {
            let declared = a
                .quantity
                .and_then(|q| types.name(&(q, a.unit, a.display_unit)));
            // A variable of a SimpleType inherits its quantity and units (spec 2.2.3).
            let own = |x: Option<&str>| {
                if declared.is_some() {
                    None
                } else {
                    x.map(str::to_string)
                }
            };
            schema::TypedAttributes::Real(schema::Real {
                declared_type: declared.cloned(),
                quantity: own(a.quantity),
                unit: own(a.unit),
                display_unit: own(a.display_unit),
                min: a.min.map(real),
                max: a.max.map(real),
                nominal: a.nominal.map(real),
                start: a.start.map(real),
            })
        }
        VariableType::Integer { start, min, max } => {
            schema::TypedAttributes::Integer(schema::Integer {
                min: *min,
                max: *max,
                start: *start,
            })
        }
        VariableType::Boolean { start } => {
            schema::TypedAttributes::Boolean(schema::Boolean { start: *start })
        }
        VariableType::String { start } => schema::TypedAttributes::String(schema::StringStart {
            start: start.clone(),
        }),
    }
}

/// Spec 2.2.8. Outputs: every output, with the 1-based indices of the inputs it depends on.
/// InitialUnknowns: outputs with initial approx or calculated, and calculated parameters (this
/// exporter declares no continuous states), in index order, depending on every Known.
fn model_structure(variables: &[Variable]) -> schema::ModelStructure {
    let index_of = |vr| {
        variables
            .iter()
            .position(|v| v.value_reference == vr)
            .map(|i| i + 1)
    };
    let outputs: Vec<_> = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| schema::Unknown {
            index: i + 1,
            dependencies: v.dependencies.as_ref().map(|vrs| {
                let mut indices: Vec<usize> = vrs.iter().filter_map(|&vr| index_of(vr)).collect();
                indices.sort_unstable();
                indices
                    .iter()
                    .map(usize::to_string)
                    .collect::<Vec<_>>()
                    .join(" ")
            }),
        })
        .collect();
    let initial_unknowns: Vec<_> = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| is_initial_unknown(v))
        .map(|(i, _)| schema::Unknown {
            index: i + 1,
            dependencies: None,
        })
        .collect();
    let list = |unknowns: Vec<schema::Unknown>| {
        (!unknowns.is_empty()).then_some(schema::UnknownList { unknowns })
    };
    schema::ModelStructure {
        outputs: list(outputs),
        initial_unknowns: list(initial_unknowns),
    }
}

fn is_initial_unknown(variable: &Variable) -> bool {
    let initial = effective_initial(variable.causality, variable.variability, variable.initial);
    match variable.causality {
        Causality::Output => matches!(initial, Some(Initial::Approx | Initial::Calculated)),
        Causality::CalculatedParameter => true,
        _ => false,
    }
}

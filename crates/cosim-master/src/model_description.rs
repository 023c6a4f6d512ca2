//! modelDescription.xml (FMI 2.0 spec 2.2): what the master needs of it, parsed with
//! quick-xml's serde support into the raw `xml` structs, then checked and turned into
//! [`ModelDescription`].

use std::collections::HashMap;

use serde::Deserialize;

use crate::error::ModelDescriptionError;

/// Spec 2.2.7, attribute `causality` (default `local`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    #[default]
    Local,
    Independent,
}

/// Spec 2.2.7, attribute `variability` (default `continuous`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    #[default]
    Continuous,
}

/// The four FMI 2.0 base types; Enumeration variables are accessed as Integer (spec 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

impl BaseType {
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
}

/// A variable's start value, of its type.
#[derive(Clone, Debug, PartialEq)]
pub enum StartValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One ScalarVariable (spec 2.2.7).
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    /// Unique among the variables of the same base type (not across types).
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    pub base_type: BaseType,
    /// The Real unit: the variable's own `unit`, else its declaredType's (spec 2.2.3).
    pub unit: Option<String>,
    pub start: Option<StartValue>,
}

/// The `<CoSimulation>` element (spec 4.3.1).
#[derive(Clone, Debug, PartialEq)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub can_be_instantiated_only_once_per_process: bool,
}

/// `<DefaultExperiment>` (spec 2.2.5): every attribute optional.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// What the master knows of an FMU from its modelDescription.xml.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub co_simulation: CoSimulation,
    pub default_experiment: DefaultExperiment,
    pub variables: Vec<ScalarVariable>,
    by_name: HashMap<String, usize>,
}

impl ModelDescription {
    /// Parses and checks the text of a modelDescription.xml.
    pub fn parse(text: &str) -> Result<Self, ModelDescriptionError> {
        let raw: xml::FmiModelDescription = quick_xml::de::from_str(text)?;
        if raw.fmi_version.trim() != "2.0" {
            return Err(ModelDescriptionError::Version(raw.fmi_version));
        }
        let cs = raw
            .co_simulation
            .ok_or(ModelDescriptionError::NotCoSimulation)?;
        let declared_units: HashMap<&str, &str> = raw
            .type_definitions
            .iter()
            .flat_map(|t| t.simple_types.iter())
            .filter_map(|t| {
                let unit = t.real.as_ref()?.unit.as_deref()?;
                Some((t.name.as_str(), unit))
            })
            .collect();
        let mut variables = Vec::new();
        let mut by_name = HashMap::new();
        for v in raw.model_variables.variables {
            let variable = v.into_variable(&declared_units)?;
            if by_name
                .insert(variable.name.clone(), variables.len())
                .is_some()
            {
                return Err(ModelDescriptionError::DuplicateName(variable.name));
            }
            variables.push(variable);
        }
        let de = raw.default_experiment.unwrap_or_default();
        Ok(ModelDescription {
            fmi_version: raw.fmi_version,
            model_name: raw.model_name,
            guid: raw.guid,
            co_simulation: CoSimulation {
                model_identifier: cs.model_identifier,
                needs_execution_tool: cs.needs_execution_tool,
                can_handle_variable_communication_step_size: cs
                    .can_handle_variable_communication_step_size,
                can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state,
                can_serialize_fmu_state: cs.can_serialize_fmu_state,
                can_be_instantiated_only_once_per_process: cs
                    .can_be_instantiated_only_once_per_process,
            },
            default_experiment: DefaultExperiment {
                start_time: de.start_time,
                stop_time: de.stop_time,
                tolerance: de.tolerance,
                step_size: de.step_size,
            },
            variables,
            by_name,
        })
    }

    /// The variable of this name, if declared.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }

    /// The variables of this causality, in declaration order.
    pub fn with_causality(&self, causality: Causality) -> impl Iterator<Item = &ScalarVariable> {
        self.variables
            .iter()
            .filter(move |v| v.causality == causality)
    }
}

/// The raw XML, as quick-xml's serde mapping reads it (`@` marks attributes). Unknown
/// elements and attributes are ignored.
mod xml {
    use std::collections::HashMap;

    use serde::Deserialize;

    use super::{BaseType, Causality, ScalarVariable, StartValue, Variability};
    use crate::error::ModelDescriptionError;

    #[derive(Deserialize)]
    pub struct FmiModelDescription {
        #[serde(rename = "@fmiVersion")]
        pub fmi_version: String,
        #[serde(rename = "@modelName")]
        pub model_name: String,
        #[serde(rename = "@guid")]
        pub guid: String,
        #[serde(rename = "CoSimulation")]
        pub co_simulation: Option<CoSimulationXml>,
        #[serde(rename = "TypeDefinitions")]
        pub type_definitions: Option<TypeDefinitions>,
        #[serde(rename = "DefaultExperiment")]
        pub default_experiment: Option<DefaultExperimentXml>,
        #[serde(rename = "ModelVariables", default)]
        pub model_variables: ModelVariables,
    }

    #[derive(Deserialize)]
    pub struct CoSimulationXml {
        #[serde(rename = "@modelIdentifier")]
        pub model_identifier: String,
        #[serde(rename = "@needsExecutionTool", default)]
        pub needs_execution_tool: bool,
        #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
        pub can_handle_variable_communication_step_size: bool,
        #[serde(rename = "@canGetAndSetFMUstate", default)]
        pub can_get_and_set_fmu_state: bool,
        #[serde(rename = "@canSerializeFMUstate", default)]
        pub can_serialize_fmu_state: bool,
        #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
        pub can_be_instantiated_only_once_per_process: bool,
    }

    #[derive(Deserialize)]
    pub struct TypeDefinitions {
        #[serde(rename = "SimpleType", default)]
        pub simple_types: Vec<SimpleType>,
    }

    #[derive(Deserialize)]
    pub struct SimpleType {
        #[serde(rename = "@name")]
        pub name: String,
        #[serde(rename = "Real")]
        pub real: Option<RealXml>,
    }

    #[derive(Default, Deserialize)]
    pub struct DefaultExperimentXml {
        #[serde(rename = "@startTime")]
        pub start_time: Option<f64>,
        #[serde(rename = "@stopTime")]
        pub stop_time: Option<f64>,
        #[serde(rename = "@tolerance")]
        pub tolerance: Option<f64>,
        #[serde(rename = "@stepSize")]
        pub step_size: Option<f64>,
    }

    #[derive(Default, Deserialize)]
    pub struct ModelVariables {
        #[serde(rename = "ScalarVariable", default)]
        pub variables: Vec<ScalarVariableXml>,
    }

    #[derive(Deserialize)]
    pub struct ScalarVariableXml {
        #[serde(rename = "@name")]
        pub name: String,
        #[serde(rename = "@valueReference")]
        pub value_reference: u32,
        #[serde(rename = "@description")]
        pub description: Option<String>,
        #[serde(rename = "@causality", default)]
        pub causality: Causality,
        #[serde(rename = "@variability", default)]
        pub variability: Variability,
        #[serde(rename = "Real")]
        pub real: Option<RealXml>,
        #[serde(rename = "Integer")]
        pub integer: Option<IntegerXml>,
        #[serde(rename = "Boolean")]
        pub boolean: Option<BooleanXml>,
        #[serde(rename = "String")]
        pub string: Option<StringXml>,
        #[serde(rename = "Enumeration")]
        pub enumeration: Option<IntegerXml>,
    }

    #[derive(Deserialize)]
    pub struct RealXml {
        #[serde(rename = "@declaredType")]
        pub declared_type: Option<String>,
        #[serde(rename = "@unit")]
        pub unit: Option<String>,
        #[serde(rename = "@start")]
        pub start: Option<f64>,
    }

    #[derive(Deserialize)]
    pub struct IntegerXml {
        #[serde(rename = "@start")]
        pub start: Option<i32>,
    }

    #[derive(Deserialize)]
    pub struct BooleanXml {
        #[serde(rename = "@start")]
        pub start: Option<bool>,
    }

    #[derive(Deserialize)]
    pub struct StringXml {
        #[serde(rename = "@start")]
        pub start: Option<String>,
    }

    impl ScalarVariableXml {
        pub fn into_variable(
            self,
            declared_units: &HashMap<&str, &str>,
        ) -> Result<ScalarVariable, ModelDescriptionError> {
            let (base_type, unit, start) = if let Some(real) = self.real {
                let unit = real.unit.or_else(|| {
                    let declared = real.declared_type.as_deref()?;
                    declared_units.get(declared).map(|u| u.to_string())
                });
                (BaseType::Real, unit, real.start.map(StartValue::Real))
            } else if let Some(integer) = self.integer.or(self.enumeration) {
                (
                    BaseType::Integer,
                    None,
                    integer.start.map(StartValue::Integer),
                )
            } else if let Some(boolean) = self.boolean {
                (
                    BaseType::Boolean,
                    None,
                    boolean.start.map(StartValue::Boolean),
                )
            } else if let Some(string) = self.string {
                (BaseType::String, None, string.start.map(StartValue::String))
            } else {
                return Err(ModelDescriptionError::NoType { name: self.name });
            };
            Ok(ScalarVariable {
                name: self.name,
                value_reference: self.value_reference,
                description: self.description,
                causality: self.causality,
                variability: self.variability,
                base_type,
                unit,
                start,
            })
        }
    }
}

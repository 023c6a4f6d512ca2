//! `modelDescription.xml` of FMI 3.0 (spec 2.4, schema `fmi3ModelDescription.xsd`) as serde
//! types: the exporter writes the FMI 3.0 description of a model with [`to_xml`], the
//! importer reads one with [`parse`]. Only what this project writes or reads is modelled:
//! the Float64, Int32, Boolean and String variables (the types of our models), arrays of
//! them (`<Dimension start="n"/>`), units, type definitions, log categories, the default
//! experiment, Model Exchange and Co-Simulation, and ModelStructure. Anything else (the other
//! types, clocks, terminals, Scheduled Execution, annotations) is skipped when reading where
//! serde can skip it, and refused where it is a variable.
//!
//! The conventions are [`crate::fmi2`]'s: fields named `@x` are attributes, optional ones are
//! `Option`s, numbers are written as their shortest round-trip text.

use serde::{Deserialize, Serialize};

use crate::fmi2::{BaseUnit, Category, DefaultExperiment, NamingConvention};
use crate::variable::{Causality, Initial, Variability};
use crate::xs;

/// The `fmiVersion` this module writes (and reads: any `3.0` release, e.g. `3.0.1`).
pub const FMI_VERSION: &str = "3.0";

/// Why a modelDescription.xml could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    #[error("not a valid FMI 3.0 modelDescription.xml (or one with types this reader lacks): {0}")]
    Xml(#[from] quick_xml::DeError),
    #[error("fmiVersion is {0:?}, not 3.0")]
    Version(String),
}

/// Reads the text of an FMI 3.0 modelDescription.xml.
pub fn parse(text: &str) -> Result<ModelDescription, ReadError> {
    let description: ModelDescription = quick_xml::de::from_str(text)?;
    let version = description.fmi_version.as_str();
    if !(version == FMI_VERSION || version.starts_with("3.0.")) {
        return Err(ReadError::Version(description.fmi_version));
    }
    Ok(description)
}

/// The XML text of a description, as [`crate::fmi2::to_xml`] writes FMI 2.0's.
pub fn to_xml(description: &ModelDescription) -> Result<String, crate::fmi2::WriteError> {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let mut serializer = quick_xml::se::Serializer::new(&mut xml);
    serializer.indent(' ', 2);
    description.serialize(serializer).map_err(crate::fmi2::WriteError::from)?;
    xml.push('\n');
    Ok(xml)
}

/// The root element, `fmiModelDescription` (spec 2.4.1).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// FMI 2.0's `guid`: handed to fmi3Instantiate*, which refuses another one.
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
    #[serde(rename = "@author")]
    pub author: Option<String>,
    #[serde(rename = "@version")]
    pub version: Option<String>,
    #[serde(rename = "@copyright")]
    pub copyright: Option<String>,
    #[serde(rename = "@license")]
    pub license: Option<String>,
    #[serde(rename = "@generationTool")]
    pub generation_tool: Option<String>,
    #[serde(rename = "@variableNamingConvention", default)]
    pub variable_naming_convention: NamingConvention,
    #[serde(rename = "ModelExchange")]
    pub model_exchange: Option<ModelExchange>,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: Option<CoSimulation>,
    #[serde(rename = "UnitDefinitions")]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions")]
    pub type_definitions: Option<TypeDefinitions>,
    #[serde(rename = "LogCategories")]
    pub log_categories: Option<LogCategories>,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables", default)]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure,
    #[serde(rename = "Annotations")]
    pub annotations: Option<Annotations>,
}

/// `<Annotations>` of the root (spec 2.4.1, `fmi3Annotation.xsd`, after ModelStructure): data
/// of particular tools, one `<Annotation type=...>` each.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Annotations {
    #[serde(rename = "Annotation", default)]
    pub annotations: Vec<Annotation>,
}

/// `<Annotation type=...>` of [`Annotations`]: of its content only what this workspace's
/// master reads (FMI 2.0's [`crate::fmi2::MASTER_TOOL`], the same `<Sampling>`) is modelled;
/// other tools' elements are skipped.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Annotation {
    #[serde(rename = "@type")]
    pub tool: String,
    #[serde(rename = "Sampling")]
    pub sampling: Option<crate::fmi2::Sampling>,
}

impl Annotations {
    /// The master's annotation of an FMU sampled with the period `period_variable` holds
    /// (as FMI 2.0's [`crate::fmi2::VendorAnnotations::sampled_by`]).
    pub fn sampled_by(period_variable: &str) -> Annotations {
        Annotations {
            annotations: vec![Annotation {
                tool: crate::fmi2::MASTER_TOOL.to_string(),
                sampling: Some(crate::fmi2::Sampling {
                    period_variable: period_variable.to_string(),
                }),
            }],
        }
    }
}

impl ModelDescription {
    /// The name of the Real parameter that holds the sample period of an FMU that declares
    /// itself sampled (as FMI 2.0's [`crate::fmi2::ModelDescription::sampling_period_variable`]).
    pub fn sampling_period_variable(&self) -> Option<&str> {
        let annotations = &self.annotations.as_ref()?.annotations;
        crate::fmi2::Sampling::of_master(
            annotations.iter().map(|a| (a.tool.as_str(), a.sampling.as_ref())),
        )
    }
}

/// `<ModelExchange>` (spec 3.4).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool", default)]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives", default)]
    pub provides_directional_derivatives: bool,
    #[serde(rename = "@needsCompletedIntegratorStep", default)]
    pub needs_completed_integrator_step: bool,
}

/// `<CoSimulation>` (spec 4.4): the model identifier and the capability flags; every flag
/// defaults to false (0) when missing, and is written always.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool", default)]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives", default)]
    pub provides_directional_derivatives: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate", default)]
    pub provides_intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep", default)]
    pub might_return_early_from_do_step: bool,
    #[serde(rename = "@hasEventMode", default)]
    pub has_event_mode: bool,
}

/// `<UnitDefinitions>` (spec 2.4.3).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit")]
    pub base_unit: Option<BaseUnit>,
    #[serde(rename = "DisplayUnit", default)]
    pub display_units: Vec<DisplayUnit>,
}

/// `value_in_display_unit = factor * value_in_unit + offset` (`inverse` is not used here).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@factor", default = "one", with = "xs::double")]
    pub factor: f64,
    #[serde(rename = "@offset", default, with = "xs::double")]
    pub offset: f64,
}

fn one() -> f64 {
    1.0
}

/// `<TypeDefinitions>` (spec 2.4.4): the Float64 types this project declares.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeDefinitions {
    #[serde(rename = "Float64Type", default)]
    pub float64_types: Vec<Float64Type>,
}

#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Float64Type {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
    #[serde(rename = "@quantity")]
    pub quantity: Option<String>,
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    pub display_unit: Option<String>,
}

/// `<LogCategories>` (spec 2.4.5), the same elements as FMI 2.0's.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

/// `<ModelVariables>` (spec 2.4.7): the variables in order, each its own element.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "$value", default)]
    pub variables: Vec<Variable>,
}

/// One variable, named by its type element.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Variable {
    Float64(Float64),
    Int32(Int32),
    Boolean(Boolean),
    String(StringVariable),
}

/// `<Dimension>`: a fixed size (`start`) or a structural parameter's reference.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Dimension {
    #[serde(rename = "@start")]
    pub start: Option<u64>,
    #[serde(rename = "@valueReference")]
    pub value_reference: Option<u32>,
}

/// The attributes every variable has (spec 2.4.7.1), as a value for code that does not care
/// about the type.
#[derive(Clone, Debug, PartialEq)]
pub struct Common<'a> {
    pub name: &'a str,
    pub value_reference: u32,
    pub description: Option<&'a str>,
    pub causality: Causality,
    pub variability: Option<Variability>,
    pub initial: Option<Initial>,
}

/// A variable element: the attributes every variable has (spec 2.4.7.1), written first,
/// then the type's own; then the children: `<Dimension>`, and the type's own. (Written out per type: quick-xml does
/// not read typed attributes through `serde(flatten)`.)
macro_rules! variable_element {
    ($(#[$meta:meta])* $name:ident { $($(#[$field_meta:meta])* pub $field:ident: $type:ty,)* }
     $({ $($(#[$element_meta:meta])* pub $element:ident: $element_type:ty,)* })?) => {
        $(#[$meta])*
        #[serde_with::skip_serializing_none]
        #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
        pub struct $name {
            #[serde(rename = "@name")]
            pub name: String,
            #[serde(rename = "@valueReference")]
            pub value_reference: u32,
            #[serde(rename = "@description")]
            pub description: Option<String>,
            #[serde(rename = "@causality", default)]
            pub causality: Causality,
            #[serde(rename = "@variability")]
            pub variability: Option<Variability>,
            #[serde(rename = "@initial")]
            pub initial: Option<Initial>,
            $($(#[$field_meta])* pub $field: $type,)*
            #[serde(rename = "Dimension", default, skip_serializing_if = "Vec::is_empty")]
            pub dimensions: Vec<Dimension>,
            $($($(#[$element_meta])* pub $element: $element_type,)*)?
        }

        impl $name {
            /// The number of elements: the product of the fixed dimensions (1 for a scalar);
            /// `None` when a dimension is a structural parameter's.
            pub fn element_count_fixed(&self) -> Option<u64> {
                self.dimensions.iter().try_fold(1u64, |n, d| n.checked_mul(d.start?))
            }

            pub fn common(&self) -> Common<'_> {
                Common {
                    name: &self.name,
                    value_reference: self.value_reference,
                    description: self.description.as_deref(),
                    causality: self.causality,
                    variability: self.variability,
                    initial: self.initial,
                }
            }
        }
    };
}

variable_element!(Float64 {
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
    #[serde(rename = "@quantity")]
    pub quantity: Option<String>,
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    pub display_unit: Option<String>,
    #[serde(rename = "@min", default, with = "xs::double::option")]
    pub min: Option<f64>,
    #[serde(rename = "@max", default, with = "xs::double::option")]
    pub max: Option<f64>,
    #[serde(rename = "@nominal", default, with = "xs::double::option")]
    pub nominal: Option<f64>,
    /// One value per element (one for a scalar).
    #[serde(rename = "@start", default, with = "xs::double_list")]
    pub start: Option<Vec<f64>>,
    /// The value reference of the state this variable is the derivative of.
    #[serde(rename = "@derivative")]
    pub derivative: Option<u32>,
});

variable_element!(Int32 {
    #[serde(rename = "@min")]
    pub min: Option<i32>,
    #[serde(rename = "@max")]
    pub max: Option<i32>,
    #[serde(rename = "@start", default, with = "xs::list")]
    pub start: Option<Vec<i32>>,
});

variable_element!(Boolean {
    #[serde(rename = "@start", default, with = "xs::list")]
    pub start: Option<Vec<bool>>,
});

variable_element!(
    /// A String variable: its start values are child elements (`<Start value="..."/>`).
    StringVariable {} {
        #[serde(rename = "Start", default, skip_serializing_if = "Vec::is_empty")]
        pub start: Vec<StringStart>,
    }
);

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct StringStart {
    #[serde(rename = "@value")]
    pub value: String,
}

impl Variable {
    pub fn common(&self) -> Common<'_> {
        match self {
            Variable::Float64(v) => v.common(),
            Variable::Int32(v) => v.common(),
            Variable::Boolean(v) => v.common(),
            Variable::String(v) => v.common(),
        }
    }

    pub fn dimensions(&self) -> &[Dimension] {
        match self {
            Variable::Float64(v) => &v.dimensions,
            Variable::Int32(v) => &v.dimensions,
            Variable::Boolean(v) => &v.dimensions,
            Variable::String(v) => &v.dimensions,
        }
    }

    /// The number of elements: the product of the fixed dimensions (1 for a scalar); `None`
    /// when a dimension is a structural parameter's (not supported by this reader).
    pub fn element_count(&self) -> Option<u64> {
        match self {
            Variable::Float64(v) => v.element_count_fixed(),
            Variable::Int32(v) => v.element_count_fixed(),
            Variable::Boolean(v) => v.element_count_fixed(),
            Variable::String(v) => v.element_count_fixed(),
        }
    }
}

/// `<ModelStructure>` (spec 2.4.8): unknowns by value reference.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Output", default)]
    pub outputs: Vec<Unknown>,
    #[serde(rename = "ContinuousStateDerivative", default)]
    pub continuous_state_derivatives: Vec<Unknown>,
    #[serde(rename = "InitialUnknown", default)]
    pub initial_unknowns: Vec<Unknown>,
    #[serde(rename = "EventIndicator", default)]
    pub event_indicators: Vec<Unknown>,
}

/// An unknown and, when known, the value references it depends on (`None`: on every known;
/// `Some(vec![])`: on none).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@dependencies", default, with = "xs::list")]
    pub dependencies: Option<Vec<u32>>,
}

impl ModelDescription {
    /// The variable of this name, if declared.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.model_variables.variables.iter().find(|v| v.common().name == name)
    }
}

/// Only the root's `fmiVersion`: what an importer reads first to choose between
/// [`crate::fmi2::parse`] and [`parse`].
#[derive(Deserialize)]
#[serde(rename = "fmiModelDescription")]
struct VersionOnly {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
}

/// The `fmiVersion` attribute of a modelDescription.xml of any version (e.g. "2.0", "3.0"),
/// the rest of the document unread; `None` if the text is not such a document.
pub fn fmi_version(text: &str) -> Option<String> {
    quick_xml::de::from_str::<VersionOnly>(text).ok().map(|root| root.fmi_version)
}

#[cfg(test)]
mod version_tests {
    #[test]
    fn the_version_is_read_whatever_the_rest() {
        let text = r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="3.0.1" modelName="M">
            <Unknown a="b"/><ModelVariables><Float64 name="x" valueReference="1"/></ModelVariables>
            </fmiModelDescription>"#;
        assert_eq!(super::fmi_version(text).as_deref(), Some("3.0.1"));
        assert_eq!(super::fmi_version("<other/>"), None);
    }
}

//! `modelDescription.xml` of FMI 2.0 (spec 2.2, schema `fmi2ModelDescription.xsd`) as serde
//! types: the exporter builds a [`ModelDescription`] and writes it with [`to_xml`], the
//! importer reads any FMU's with [`parse`]. One set of types, so the two cannot drift.
//!
//! Fields named `@x` are attributes, the others child elements, in the order the schema's
//! `xs:sequence` requires. Optional attributes are `Option`s (left out when `None`);
//! attributes with a default in the schema read as that default when missing. Elements and
//! attributes this crate does not model (source files, the content of other tools' vendor
//! annotations) are skipped when reading. Real numbers are written as their shortest round-trip text.

use serde::{Deserialize, Serialize};

use crate::variable::{BaseType, Causality, Initial, Variability};
use crate::xs;

/// The `fmiVersion` this module reads and writes.
pub const FMI_VERSION: &str = "2.0";

/// Why a modelDescription.xml could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    #[error("not a valid FMI 2.0 modelDescription.xml: {0}")]
    Xml(#[from] quick_xml::DeError),
    #[error("fmiVersion is {0:?}, not \"2.0\"")]
    Version(String),
    #[error(
        "ScalarVariable {name:?} has no type element (Real, Integer, Boolean, String or Enumeration)"
    )]
    NoType { name: String },
    #[error("ScalarVariable {name:?} has {count} type elements; the schema allows one")]
    SeveralTypes { name: String, count: usize },
}

/// Why a ModelDescription could not be written.
#[derive(Debug, thiserror::Error)]
#[error("modelDescription.xml could not be written: {0}")]
pub struct WriteError(#[from] quick_xml::SeError);

/// Reads the text of a modelDescription.xml. The version must be exactly `"2.0"` (the
/// schema's fixed value; no surrounding spaces), and every ScalarVariable must have exactly
/// one type element.
pub fn parse(text: &str) -> Result<ModelDescription, ReadError> {
    let description: ModelDescription = quick_xml::de::from_str(text)?;
    if description.fmi_version != FMI_VERSION {
        return Err(ReadError::Version(description.fmi_version));
    }
    for variable in &description.model_variables.variables {
        let count = variable.type_count();
        if count == 0 {
            return Err(ReadError::NoType { name: variable.name.clone() });
        }
        if count > 1 {
            return Err(ReadError::SeveralTypes { name: variable.name.clone(), count });
        }
    }
    Ok(description)
}

/// The XML text of a description: a declaration line, the document indented by two
/// spaces, a final newline. Depends on nothing but `description`, so the same description
/// gives the same bytes.
pub fn to_xml(description: &ModelDescription) -> Result<String, WriteError> {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let mut serializer = quick_xml::se::Serializer::new(&mut xml);
    serializer.indent(' ', 2);
    description.serialize(serializer)?;
    xml.push('\n');
    Ok(xml)
}

/// The root element, `fmiModelDescription` (spec 2.2.1).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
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
    #[serde(rename = "@generationDateAndTime")]
    pub generation_date_and_time: Option<String>,
    #[serde(rename = "@variableNamingConvention", default)]
    pub variable_naming_convention: NamingConvention,
    #[serde(rename = "@numberOfEventIndicators")]
    pub number_of_event_indicators: Option<u32>,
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
    #[serde(rename = "VendorAnnotations")]
    pub vendor_annotations: Option<VendorAnnotations>,
    #[serde(rename = "ModelVariables", default)]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure,
}

/// Attribute `variableNamingConvention` (default `flat`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum NamingConvention {
    #[default]
    Flat,
    Structured,
}

/// `<CoSimulation>`: the model identifier and the capability flags (spec 4.3.1). Every flag
/// defaults to false (0) when missing. Flags are written always.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool", default)]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs", default)]
    pub can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
    /// Spelled as in the standard.
    #[serde(rename = "@canRunAsynchronuously", default)]
    pub can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions", default)]
    pub can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative", default)]
    pub provides_directional_derivative: bool,
}

/// `<ModelExchange>` (spec 3.3.1): read so that an importer can tell what an FMU offers.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool", default)]
    pub needs_execution_tool: bool,
    #[serde(rename = "@completedIntegratorStepNotNeeded", default)]
    pub completed_integrator_step_not_needed: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions", default)]
    pub can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative", default)]
    pub provides_directional_derivative: bool,
}

/// `<UnitDefinitions>` (spec 2.2.2).
#[serde_with::skip_serializing_none]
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

/// Exponents of the SI base units (and rad, which FMI 2.0 lists with them); zero exponents
/// are left out (their default). `factor` and `offset` are not written when 1 and 0.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BaseUnit {
    #[serde(rename = "@kg", default, skip_serializing_if = "is_zero")]
    pub kg: i32,
    #[serde(rename = "@m", default, skip_serializing_if = "is_zero")]
    pub m: i32,
    #[serde(rename = "@s", default, skip_serializing_if = "is_zero")]
    pub s: i32,
    #[serde(rename = "@A", default, skip_serializing_if = "is_zero")]
    pub a: i32,
    #[serde(rename = "@K", default, skip_serializing_if = "is_zero")]
    pub k: i32,
    #[serde(rename = "@mol", default, skip_serializing_if = "is_zero")]
    pub mol: i32,
    #[serde(rename = "@cd", default, skip_serializing_if = "is_zero")]
    pub cd: i32,
    #[serde(rename = "@rad", default, skip_serializing_if = "is_zero")]
    pub rad: i32,
    #[serde(
        rename = "@factor",
        default = "one",
        skip_serializing_if = "is_one",
        with = "xs::double"
    )]
    pub factor: f64,
    #[serde(rename = "@offset", default, skip_serializing_if = "is_zero_f64", with = "xs::double")]
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        BaseUnit { kg: 0, m: 0, s: 0, a: 0, k: 0, mol: 0, cd: 0, rad: 0, factor: 1.0, offset: 0.0 }
    }
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

fn is_zero_f64(x: &f64) -> bool {
    *x == 0.0
}

fn is_one(x: &f64) -> bool {
    *x == 1.0
}

fn one() -> f64 {
    1.0
}

/// `value_in_display_unit = factor * value_in_unit + offset`; written with both attributes.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@factor", default = "one", with = "xs::double")]
    pub factor: f64,
    #[serde(rename = "@offset", default, with = "xs::double")]
    pub offset: f64,
}

/// `<TypeDefinitions>` (spec 2.2.3).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub simple_types: Vec<SimpleType>,
}

/// A SimpleType: a name and one type element, whose attributes its variables inherit.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
    #[serde(rename = "Real")]
    pub real: Option<Real>,
    #[serde(rename = "Integer")]
    pub integer: Option<Integer>,
    #[serde(rename = "Boolean")]
    pub boolean: Option<Boolean>,
    #[serde(rename = "String")]
    pub string: Option<StringType>,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<Integer>,
}

/// `<LogCategories>` (spec 2.2.4).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
}

/// `<DefaultExperiment>` (spec 2.2.5): every attribute optional.
#[serde_with::skip_serializing_none]
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime", default, with = "xs::double::option")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime", default, with = "xs::double::option")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@tolerance", default, with = "xs::double::option")]
    pub tolerance: Option<f64>,
    #[serde(rename = "@stepSize", default, with = "xs::double::option")]
    pub step_size: Option<f64>,
}

/// `<VendorAnnotations>` (spec 2.2.6): data of particular tools, one `<Tool>` each.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct VendorAnnotations {
    #[serde(rename = "Tool", default)]
    pub tools: Vec<Tool>,
}

/// The name of the `<Tool>` whose annotations this workspace's master reads
/// ([`Tool::sampling`]).
pub const MASTER_TOOL: &str = "cosim-master";

/// `<Tool name=...>` of [`VendorAnnotations`]. Of its content only what this workspace's
/// master reads ([`MASTER_TOOL`]) is modelled; other tools' elements are skipped.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Tool {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Sampling")]
    pub sampling: Option<Sampling>,
}

/// `<Sampling periodVariable=...>`: the FMU is sampled. It reads its inputs and changes its
/// outputs only at t_start + k T (k = 0, 1, ...), T the value of the named Real parameter
/// (s), so that one step from a sample instant to the next computes what any steps in
/// between would. A master may then step it every T (docs/master.md, "Member steps").
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Sampling {
    #[serde(rename = "@periodVariable")]
    pub period_variable: String,
}

impl Sampling {
    /// The period variable of the [`MASTER_TOOL`]'s sampling among tool annotations given as
    /// (tool name, its sampling): FMI 2.0's `<Tool>` and FMI 3.0's `<Annotation>` alike.
    pub(crate) fn of_master<'a>(
        annotations: impl IntoIterator<Item = (&'a str, Option<&'a Sampling>)>,
    ) -> Option<&'a str> {
        let (_, sampling) = annotations.into_iter().find(|(tool, _)| *tool == MASTER_TOOL)?;
        Some(sampling?.period_variable.as_str())
    }
}

impl VendorAnnotations {
    /// The [`MASTER_TOOL`]'s annotation of an FMU sampled with the period `period_variable`
    /// holds.
    pub fn sampled_by(period_variable: &str) -> VendorAnnotations {
        VendorAnnotations {
            tools: vec![Tool {
                name: MASTER_TOOL.to_string(),
                sampling: Some(Sampling { period_variable: period_variable.to_string() }),
            }],
        }
    }
}

impl ModelDescription {
    /// The name of the Real parameter that holds the sample period of an FMU that declares
    /// itself sampled ([`Sampling`], in the [`MASTER_TOOL`]'s annotation).
    pub fn sampling_period_variable(&self) -> Option<&str> {
        let tools = &self.vendor_annotations.as_ref()?.tools;
        Sampling::of_master(tools.iter().map(|t| (t.name.as_str(), t.sampling.as_ref())))
    }
}

/// `<ModelVariables>` (spec 2.2.7): a variable's 1-based position is its index.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// One ScalarVariable: its attributes and exactly one type element (checked by [`parse`]).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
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
    #[serde(rename = "@initial")]
    pub initial: Option<Initial>,
    #[serde(rename = "@canHandleMultipleSetPerTimeInstant")]
    pub can_handle_multiple_set_per_time_instant: Option<bool>,
    #[serde(rename = "Real")]
    pub real: Option<Real>,
    #[serde(rename = "Integer")]
    pub integer: Option<Integer>,
    #[serde(rename = "Boolean")]
    pub boolean: Option<Boolean>,
    #[serde(rename = "String")]
    pub string: Option<StringType>,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<Integer>,
}

/// The attributes of a Real variable or SimpleType (spec 2.2.7, element `Real`).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Real {
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
    #[serde(rename = "@quantity")]
    pub quantity: Option<String>,
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    pub display_unit: Option<String>,
    #[serde(rename = "@relativeQuantity")]
    pub relative_quantity: Option<bool>,
    #[serde(rename = "@min", default, with = "xs::double::option")]
    pub min: Option<f64>,
    #[serde(rename = "@max", default, with = "xs::double::option")]
    pub max: Option<f64>,
    #[serde(rename = "@nominal", default, with = "xs::double::option")]
    pub nominal: Option<f64>,
    #[serde(rename = "@unbounded")]
    pub unbounded: Option<bool>,
    #[serde(rename = "@start", default, with = "xs::double::option")]
    pub start: Option<f64>,
    /// The 1-based index of the variable this one is the derivative of (Model Exchange).
    #[serde(rename = "@derivative")]
    pub derivative: Option<u32>,
    #[serde(rename = "@reinit")]
    pub reinit: Option<bool>,
}

#[serde_with::skip_serializing_none]
/// The attributes of an Integer, or of an Enumeration (an Integer at the C API) with its
/// items.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Integer {
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
    #[serde(rename = "@quantity")]
    pub quantity: Option<String>,
    #[serde(rename = "@min")]
    pub min: Option<i32>,
    #[serde(rename = "@max")]
    pub max: Option<i32>,
    #[serde(rename = "@start")]
    pub start: Option<i32>,
    /// The items of an Enumeration (spec 2.2.3); none for an Integer.
    #[serde(rename = "Item", default, skip_serializing_if = "Vec::is_empty")]
    pub items: Vec<EnumerationItem>,
}

#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Boolean {
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
    #[serde(rename = "@start")]
    pub start: Option<bool>,
}

#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct StringType {
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
    #[serde(rename = "@start")]
    pub start: Option<String>,
}

#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct EnumerationItem {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i32,
    #[serde(rename = "@description")]
    pub description: Option<String>,
}

/// `<ModelStructure>` (spec 2.2.8).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Outputs")]
    pub outputs: Option<UnknownList>,
    #[serde(rename = "Derivatives")]
    pub derivatives: Option<UnknownList>,
    #[serde(rename = "InitialUnknowns")]
    pub initial_unknowns: Option<UnknownList>,
}

#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct UnknownList {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

/// An Unknown: its 1-based ScalarVariable index and, when known, the indices it depends on
/// (`None`: on every Known; `Some(vec![])`: on none).
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@index")]
    pub index: usize,
    #[serde(rename = "@dependencies", default, with = "xs::index_list")]
    pub dependencies: Option<Vec<usize>>,
    #[serde(rename = "@dependenciesKind")]
    pub dependencies_kind: Option<String>,
}

impl ScalarVariable {
    fn type_count(&self) -> usize {
        usize::from(self.real.is_some())
            + usize::from(self.integer.is_some())
            + usize::from(self.boolean.is_some())
            + usize::from(self.string.is_some())
            + usize::from(self.enumeration.is_some())
    }

    /// The base type at the C API (an Enumeration is an Integer); `None` for a variable
    /// without a type element (refused by [`parse`]).
    pub fn base_type(&self) -> Option<BaseType> {
        if self.real.is_some() {
            Some(BaseType::Real)
        } else if self.integer.is_some() || self.enumeration.is_some() {
            Some(BaseType::Integer)
        } else if self.boolean.is_some() {
            Some(BaseType::Boolean)
        } else if self.string.is_some() {
            Some(BaseType::String)
        } else {
            None
        }
    }

    /// The type element's `declaredType`, if any.
    pub fn declared_type(&self) -> Option<&str> {
        self.real
            .as_ref()
            .and_then(|r| r.declared_type.as_deref())
            .or_else(|| self.integer.as_ref()?.declared_type.as_deref())
            .or_else(|| self.boolean.as_ref()?.declared_type.as_deref())
            .or_else(|| self.string.as_ref()?.declared_type.as_deref())
            .or_else(|| self.enumeration.as_ref()?.declared_type.as_deref())
    }
}

impl ModelDescription {
    /// The variable of this name, if declared (a linear search; importers index once).
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables.variables.iter().find(|v| v.name == name)
    }

    /// The SimpleType of this name, if declared.
    pub fn simple_type(&self, name: &str) -> Option<&SimpleType> {
        self.type_definitions.as_ref()?.simple_types.iter().find(|t| t.name == name)
    }

    /// The attributes of a Real variable in effect (spec 2.2.3): its own, and for those it
    /// leaves out, its declaredType's (quantity, unit, displayUnit, min, max, nominal).
    pub fn effective_real(&self, variable: &ScalarVariable) -> Option<Real> {
        let own = variable.real.as_ref()?;
        let declared =
            own.declared_type.as_deref().and_then(|name| self.simple_type(name)?.real.as_ref());
        let mut real = own.clone();
        if let Some(declared) = declared {
            real.quantity = real.quantity.or_else(|| declared.quantity.clone());
            real.unit = real.unit.or_else(|| declared.unit.clone());
            real.display_unit = real.display_unit.or_else(|| declared.display_unit.clone());
            real.relative_quantity = real.relative_quantity.or(declared.relative_quantity);
            real.min = real.min.or(declared.min);
            real.max = real.max.or(declared.max);
            real.nominal = real.nominal.or(declared.nominal);
            real.unbounded = real.unbounded.or(declared.unbounded);
        }
        Some(real)
    }
}

/// A real number as modelDescription.xml writes it (`xs:double`, shortest round-trip text).
pub fn real_text(x: f64) -> String {
    xs::double::text(x)
}

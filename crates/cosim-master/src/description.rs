//! What the master looks up in an FMU's modelDescription.xml: the document itself is
//! `fmi_schema`'s ([`fmi2::ModelDescription`], read with [`fmi2::parse`]); this module adds
//! the index an importer needs on top of it: variables by name, each with its base type and
//! its unit in effect (the variable's own, else its declaredType's, spec 2.2.3), and the
//! `<CoSimulation>` element that a Co-Simulation master requires.
//!
//! An FMI 3.0 description ([`fmi3::ModelDescription`], read with [`fmi3::parse`] when
//! `fmiVersion` is 3.0) is indexed through the same FMI 2.0 types: its *scalar view*. Each
//! Float64, Int32, Boolean and String variable becomes a ScalarVariable of the FMI 2.0 base
//! type (Real, Integer, Boolean, String); an array of n elements becomes n scalars named
//! `name[1]`..`name[n]` (`name[i,j]` for more dimensions, row-major as FMI 3.0 serializes
//! arrays), as FMI 2.0 names the elements of an array (structured naming, spec
//! 2.2.9), so that connections by name work across versions. A scalar of the view has, as
//! its value reference, its position in the view; [`Variable::fmi3`] says where it lives in
//! the FMU: the FMI 3.0 value reference and the element index (docs/master.md, "FMI 3.0").

use std::collections::HashMap;

use fmi_schema::{BaseType, Causality, Variability};
use fmi_schema::{fmi2, fmi3};

use crate::error::ModelDescriptionError;
use crate::value::Value;

/// fmi2UndefinedValueReference (fmi2FunctionTypes.h, spec 2.2.7): no variable has it.
pub const UNDEFINED_VALUE_REFERENCE: u32 = u32::MAX;

/// The UTF-8 byte-order mark, allowed before the XML declaration.
const UTF8_BOM: &[u8] = b"\xef\xbb\xbf";

/// A C identifier: a letter or `_`, then letters, digits and `_` (ASCII; spec 2.2.1 makes
/// the modelIdentifier the prefix of C function names and the binary's file name).
pub fn is_c_identifier(text: &str) -> bool {
    let mut chars = text.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The most array elements an FMI 3.0 description may declare in all, a limit of this
/// master (not of the standard) against a `<Dimension start>` that would exhaust memory; the
/// FMUs of this project declare fewer than 100.
pub const MAX_FMI3_ELEMENTS: u64 = 1 << 20;

/// Where a scalar of an FMI 3.0 FMU's scalar view lives in the FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fmi3Element {
    /// The FMI 3.0 variable's value reference (one for all its elements).
    pub value_reference: u32,
    /// The element's position among the variable's values (0-based, row-major).
    pub index: usize,
    /// How many values the variable has (1 for a scalar).
    pub count: usize,
}

/// A parsed modelDescription.xml of a Co-Simulation FMU, indexed by variable name.
#[derive(Clone, Debug, PartialEq)]
pub struct Description {
    /// FMI 2.0's document, or the scalar view of an FMI 3.0 one (`fmi_version` "3.0...").
    xml: fmi2::ModelDescription,
    by_name: HashMap<String, usize>,
    /// Per variable, in declaration order: the base type and the unit in effect.
    resolved: Vec<(BaseType, Option<String>)>,
    /// For an FMI 3.0 FMU: its document and, per scalar of the view, its element.
    fmi3: Option<(Box<fmi3::ModelDescription>, Vec<Fmi3Element>)>,
}

/// One variable of a [`Description`]: its declaration and what the index resolved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable<'a> {
    pub declaration: &'a fmi2::ScalarVariable,
    pub base_type: BaseType,
    /// The Real unit in effect; `None` for other types and for Reals without one.
    pub unit: Option<&'a str>,
    /// For an FMI 3.0 FMU: the variable and element this scalar of the view is.
    pub fmi3: Option<Fmi3Element>,
}

impl Description {
    /// Reads the bytes of a modelDescription.xml: UTF-8 (a byte-order mark is skipped), then
    /// [`Description::parse`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, ModelDescriptionError> {
        let bytes = bytes.strip_prefix(UTF8_BOM).unwrap_or(bytes);
        let text = std::str::from_utf8(bytes)
            .map_err(|e| ModelDescriptionError::NotUtf8(e.valid_up_to()))?;
        Self::parse(text)
    }

    /// Parses and indexes the text of a modelDescription.xml; refuses an FMU without
    /// `<CoSimulation>`, a modelIdentifier that is not a C identifier (it names the binary
    /// the master loads: `../x` or `/lib/x` would load a library from outside the archive),
    /// two variables of the same name (spec 2.2.7: names are unique) and the value
    /// reference fmi2UndefinedValueReference.
    ///
    /// An FMI 3.0 document (`fmiVersion` 3.0) is read with [`fmi3::parse`] and indexed as its
    /// scalar view (module documentation), with the same checks.
    pub fn parse(text: &str) -> Result<Self, ModelDescriptionError> {
        let is_fmi3 = fmi3::fmi_version(text).is_some_and(|version| version.starts_with("3."));
        let (xml, fmi3) = if is_fmi3 {
            let document = fmi3::parse(text)?;
            let (view, elements) = scalar_view(&document)?;
            (view, Some((Box::new(document), elements)))
        } else {
            (fmi2::parse(text)?, None)
        };
        let Some(co_simulation) = &xml.co_simulation else {
            return Err(ModelDescriptionError::NotCoSimulation);
        };
        if !is_c_identifier(&co_simulation.model_identifier) {
            let identifier = co_simulation.model_identifier.clone();
            return Err(ModelDescriptionError::BadModelIdentifier(identifier));
        }
        let variables = &xml.model_variables.variables;
        let mut by_name = HashMap::with_capacity(variables.len());
        let mut resolved = Vec::with_capacity(variables.len());
        for (index, variable) in variables.iter().enumerate() {
            if by_name.insert(variable.name.clone(), index).is_some() {
                return Err(ModelDescriptionError::DuplicateName(variable.name.clone()));
            }
            if variable.value_reference == UNDEFINED_VALUE_REFERENCE {
                return Err(ModelDescriptionError::UndefinedValueReference(variable.name.clone()));
            }
            let base_type = variable
                .base_type()
                .expect("fmi2::parse refuses a variable without exactly one type element");
            let unit = xml.effective_real(variable).and_then(|real| real.unit);
            resolved.push((base_type, unit));
        }
        Ok(Description { xml, by_name, resolved, fmi3 })
    }

    /// The FMI 3.0 document, for an FMI 3.0 FMU ([`Description::xml`] is then its view).
    pub fn fmi3(&self) -> Option<&fmi3::ModelDescription> {
        self.fmi3.as_ref().map(|(document, _)| &**document)
    }

    /// 2 or 3: the FMI version whose functions the binary exports.
    pub fn fmi_major_version(&self) -> u32 {
        if self.fmi3.is_some() { 3 } else { 2 }
    }

    /// The element of the view's value reference `vr`, for an FMI 3.0 FMU.
    pub(crate) fn fmi3_element(&self, vr: u32) -> Option<Fmi3Element> {
        self.fmi3.as_ref()?.1.get(vr as usize).copied()
    }

    /// The whole document, as `fmi_schema` reads it.
    pub fn xml(&self) -> &fmi2::ModelDescription {
        &self.xml
    }

    pub fn model_name(&self) -> &str {
        &self.xml.model_name
    }

    pub fn guid(&self) -> &str {
        &self.xml.guid
    }

    /// The `<CoSimulation>` element (present: [`Description::parse`] checks it).
    pub fn co_simulation(&self) -> &fmi2::CoSimulation {
        self.xml
            .co_simulation
            .as_ref()
            .expect("Description::parse refuses an FMU without <CoSimulation>")
    }

    /// `<DefaultExperiment>`, every attribute `None` when the element is missing.
    pub fn default_experiment(&self) -> fmi2::DefaultExperiment {
        self.xml.default_experiment.unwrap_or_default()
    }

    fn at(&self, index: usize) -> Variable<'_> {
        let (base_type, unit) = &self.resolved[index];
        Variable {
            declaration: &self.xml.model_variables.variables[index],
            base_type: *base_type,
            unit: unit.as_deref(),
            fmi3: self.fmi3.as_ref().map(|(_, elements)| elements[index]),
        }
    }

    /// The variable of this name, if declared.
    pub fn variable(&self, name: &str) -> Option<Variable<'_>> {
        self.by_name.get(name).map(|&index| self.at(index))
    }

    /// Every variable, in declaration order.
    pub fn variables(&self) -> impl Iterator<Item = Variable<'_>> {
        (0..self.resolved.len()).map(|index| self.at(index))
    }

    /// The variables of this causality, in declaration order.
    pub fn with_causality(&self, causality: Causality) -> impl Iterator<Item = Variable<'_>> {
        self.variables().filter(move |v| v.declaration.causality == causality)
    }
}

impl<'a> Variable<'a> {
    pub fn name(&self) -> &'a str {
        &self.declaration.name
    }

    /// Unique among the variables of the same base type (not across types, spec 2.2.7).
    pub fn value_reference(&self) -> u32 {
        self.declaration.value_reference
    }

    pub fn causality(&self) -> Causality {
        self.declaration.causality
    }

    pub fn variability(&self) -> Variability {
        self.declaration.variability
    }

    /// The declared start value, of the variable's type (an Enumeration's as an Integer).
    pub fn start(&self) -> Option<Value> {
        let v = self.declaration;
        match self.base_type {
            BaseType::Real => v.real.as_ref()?.start.map(Value::Real),
            BaseType::Integer => v
                .integer
                .as_ref()
                .and_then(|i| i.start)
                .or_else(|| v.enumeration.as_ref()?.start)
                .map(Value::Integer),
            BaseType::Boolean => v.boolean.as_ref()?.start.map(Value::Boolean),
            BaseType::String => v.string.as_ref()?.start.clone().map(Value::String),
        }
    }
}

/// The names of the elements of an array of these dimensions, row-major: `name[1]`.. for one
/// dimension, `name[i,j]`.. for more (FMI 2.0 spec 2.2.9's structured names).
fn element_names(name: &str, dimensions: &[u64], count: usize) -> Vec<String> {
    if dimensions.is_empty() {
        return vec![name.to_string()];
    }
    (0..count)
        .map(|flat| {
            let mut rest = flat as u64;
            let mut indices = vec![0u64; dimensions.len()];
            for (slot, size) in indices.iter_mut().zip(dimensions).rev() {
                *slot = rest % size + 1;
                rest /= size;
            }
            let indices: Vec<String> = indices.iter().map(u64::to_string).collect();
            format!("{name}[{}]", indices.join(","))
        })
        .collect()
}

/// The description of element `index` of `count`: an array's description of the form
/// `[1] a; [2] b; ...` (how `fmu-exporter` joins the descriptions of the FMI 2.0 scalars it
/// made the array of) gives each element its own part; any other, the whole text.
fn element_description(description: Option<&str>, index: usize, count: usize) -> Option<String> {
    let text = description?;
    if count > 1 {
        let parts: Vec<&str> = text.split("; [").collect();
        if parts.len() == count {
            let part = if index == 0 { parts[0] } else { parts[index] };
            let part = part.strip_prefix('[').unwrap_or(part);
            if let Some(own) = part.strip_prefix(&format!("{}] ", index + 1)) {
                return Some(own.to_string());
            }
        }
    }
    Some(text.to_string())
}

/// The start value of element `index` of a variable of `count` elements, if declared; an
/// array's start lists every element, anything else is refused.
fn element_start<T: Clone>(
    name: &str,
    start: Option<&[T]>,
    index: usize,
    count: usize,
) -> Result<Option<T>, ModelDescriptionError> {
    match start {
        None => Ok(None),
        Some(values) if values.len() == count => Ok(Some(values[index].clone())),
        Some(values) => Err(ModelDescriptionError::StartCount {
            name: name.to_string(),
            values: values.len(),
            elements: count,
        }),
    }
}

/// The FMI 2.0 scalar view of an FMI 3.0 description (module documentation) and, per scalar,
/// its element. Refuses a dimension that a structural parameter sets (not supported), more
/// than [`MAX_FMI3_ELEMENTS`] elements in all, and start lists of the wrong length.
fn scalar_view(
    document: &fmi3::ModelDescription,
) -> Result<(fmi2::ModelDescription, Vec<Fmi3Element>), ModelDescriptionError> {
    let float64_unit = |declared: &Option<String>| {
        let types = document.type_definitions.as_ref()?;
        let name = declared.as_ref()?;
        types.float64_types.iter().find(|t| &t.name == name)?.unit.clone()
    };
    let mut variables = Vec::new();
    let mut elements = Vec::new();
    let mut total: u64 = 0;
    for variable in &document.model_variables.variables {
        let common = variable.common();
        let count = variable
            .element_count()
            .ok_or_else(|| ModelDescriptionError::StructuralDimension(common.name.to_string()))?;
        total = total.saturating_add(count);
        if total > MAX_FMI3_ELEMENTS {
            return Err(ModelDescriptionError::TooManyElements(MAX_FMI3_ELEMENTS));
        }
        let count = count as usize;
        let dimensions: Vec<u64> =
            variable.dimensions().iter().map(|d| d.start.unwrap_or(0)).collect();
        let base_type = match variable {
            fmi3::Variable::Float64(_) => BaseType::Real,
            fmi3::Variable::Int32(_) => BaseType::Integer,
            fmi3::Variable::Boolean(_) => BaseType::Boolean,
            fmi3::Variable::String(_) => BaseType::String,
        };
        for (index, name) in element_names(common.name, &dimensions, count).into_iter().enumerate()
        {
            let mut scalar = fmi2::ScalarVariable {
                name,
                value_reference: elements.len() as u32,
                description: element_description(common.description, index, count),
                causality: common.causality,
                variability: common.variability.unwrap_or(base_type.natural_variability()),
                initial: common.initial,
                ..Default::default()
            };
            match variable {
                fmi3::Variable::Float64(v) => {
                    scalar.real = Some(fmi2::Real {
                        quantity: v.quantity.clone(),
                        unit: v.unit.clone().or_else(|| float64_unit(&v.declared_type)),
                        display_unit: v.display_unit.clone(),
                        min: v.min,
                        max: v.max,
                        nominal: v.nominal,
                        start: element_start(common.name, v.start.as_deref(), index, count)?,
                        ..Default::default()
                    })
                }
                fmi3::Variable::Int32(v) => {
                    scalar.integer = Some(fmi2::Integer {
                        min: v.min,
                        max: v.max,
                        start: element_start(common.name, v.start.as_deref(), index, count)?,
                        ..Default::default()
                    })
                }
                fmi3::Variable::Boolean(v) => {
                    scalar.boolean = Some(fmi2::Boolean {
                        start: element_start(common.name, v.start.as_deref(), index, count)?,
                        ..Default::default()
                    })
                }
                fmi3::Variable::String(v) => {
                    let starts: Vec<String> = v.start.iter().map(|s| s.value.clone()).collect();
                    let start = (!starts.is_empty()).then_some(starts.as_slice());
                    scalar.string = Some(fmi2::StringType {
                        start: element_start(common.name, start, index, count)?,
                        ..Default::default()
                    })
                }
            }
            variables.push(scalar);
            elements.push(Fmi3Element { value_reference: common.value_reference, index, count });
        }
    }
    let co_simulation = document.co_simulation.as_ref().map(|cs| fmi2::CoSimulation {
        model_identifier: cs.model_identifier.clone(),
        needs_execution_tool: cs.needs_execution_tool,
        can_handle_variable_communication_step_size: cs.can_handle_variable_communication_step_size,
        max_output_derivative_order: cs.max_output_derivative_order,
        can_be_instantiated_only_once_per_process: cs.can_be_instantiated_only_once_per_process,
        // The FMU state functions of FMI 3.0 are not called by this master (docs/master.md).
        can_get_and_set_fmu_state: false,
        can_serialize_fmu_state: false,
        ..Default::default()
    });
    let unit_definitions = document.unit_definitions.as_ref().map(|units| fmi2::UnitDefinitions {
        units: units
            .units
            .iter()
            .map(|unit| fmi2::Unit {
                name: unit.name.clone(),
                base_unit: unit.base_unit.clone(),
                display_units: unit
                    .display_units
                    .iter()
                    .map(|d| fmi2::DisplayUnit {
                        name: d.name.clone(),
                        factor: d.factor,
                        offset: d.offset,
                    })
                    .collect(),
            })
            .collect(),
    });
    let view = fmi2::ModelDescription {
        fmi_version: document.fmi_version.clone(),
        model_name: document.model_name.clone(),
        guid: document.instantiation_token.clone(),
        description: document.description.clone(),
        author: document.author.clone(),
        version: document.version.clone(),
        copyright: document.copyright.clone(),
        license: document.license.clone(),
        generation_tool: document.generation_tool.clone(),
        variable_naming_convention: document.variable_naming_convention,
        co_simulation,
        unit_definitions,
        log_categories: document
            .log_categories
            .as_ref()
            .map(|c| fmi2::LogCategories { categories: c.categories.clone() }),
        default_experiment: document.default_experiment,
        vendor_annotations: document
            .sampling_period_variable()
            .map(fmi2::VendorAnnotations::sampled_by),
        model_variables: fmi2::ModelVariables { variables },
        ..Default::default()
    };
    Ok((view, elements))
}

//! Refuses a model declaration that the FMI 2.0 standard forbids, before anything is written.
//!
//! Every check names the rule it enforces; the first violation found is returned.

use std::collections::{HashMap, HashSet};

use fmi_schema::naming::{check_structured_name, is_c_identifier};
use fmi_schema::rules::{allowed_initials, effective_initial, start_forbidden, start_required};
use fmu_model::units;
use fmu_model::{Causality, ModelInfo, STANDARD_LOG_CATEGORIES, Variable, VariableType};

use crate::error::ExportError;

/// Checks the model's identity, experiment and log categories, then every variable, then the
/// dependencies between variables.
pub fn validate(info: &ModelInfo, variables: &[Variable]) -> Result<(), ExportError> {
    validate_info(info)?;
    let mut names = HashSet::new();
    let mut value_references = HashMap::new();
    for variable in variables {
        if !names.insert(variable.name.as_str()) {
            return Err(ExportError::declaration(format!(
                "variable name \"{}\" is used twice (spec 2.2.7: names are unique)",
                variable.name
            )));
        }
        if let Some(other) = value_references.insert(variable.value_reference, &variable.name) {
            return Err(ExportError::declaration(format!(
                "variables \"{other}\" and \"{}\" share value reference {} (this exporter \
                 declares no aliases)",
                variable.name, variable.value_reference
            )));
        }
        validate_variable(variable)?;
    }
    validate_sampling(info, variables)?;
    validate_dependencies(variables)
}

/// A sampled model's period is a Real parameter of its own.
fn validate_sampling(info: &ModelInfo, variables: &[Variable]) -> Result<(), ExportError> {
    let Some(name) = &info.sample_period_parameter else { return Ok(()) };
    let parameter = variables.iter().find(|v| v.name == name.as_ref());
    match parameter {
        Some(v)
            if v.causality == Causality::Parameter && matches!(v.kind, VariableType::Real(_)) =>
        {
            Ok(())
        }
        _ => Err(ExportError::declaration(format!(
            "the sample period parameter \"{name}\" is not a Real parameter of the model"
        ))),
    }
}

fn validate_info(info: &ModelInfo) -> Result<(), ExportError> {
    if info.model_name.is_empty() {
        return Err(ExportError::declaration("modelName is empty"));
    }
    let id = &info.model_identifier;
    if !is_c_identifier(id) {
        return Err(ExportError::declaration(format!(
            "modelIdentifier \"{id}\" is not a C identifier (spec 4.3.1: it names the shared \
             library and prefixes the function names)"
        )));
    }
    let experiment = &info.default_experiment;
    let finite = [experiment.start_time, experiment.stop_time, experiment.step_size]
        .iter()
        .chain(experiment.tolerance.iter())
        .all(|x| x.is_finite());
    if !finite
        || experiment.stop_time <= experiment.start_time
        || experiment.step_size <= 0.0
        || experiment.tolerance.is_some_and(|t| t <= 0.0)
    {
        return Err(ExportError::declaration(format!(
            "DefaultExperiment {experiment:?}: needs finite values, stopTime > startTime, \
             stepSize > 0 and tolerance > 0"
        )));
    }
    let mut categories = HashSet::new();
    let own = info.log_categories.iter().map(|(name, _)| name.as_ref());
    for name in STANDARD_LOG_CATEGORIES.iter().map(|&(name, _)| name).chain(own) {
        if name.is_empty() || !categories.insert(name) {
            return Err(ExportError::declaration(format!(
                "log category \"{name}\" is empty or declared twice (the standard ones are \
                 fmu_model::STANDARD_LOG_CATEGORIES)"
            )));
        }
    }
    Ok(())
}

fn validate_variable(variable: &Variable) -> Result<(), ExportError> {
    let name = &variable.name;
    let refuse =
        |message: String| Err(ExportError::declaration(format!("variable {name}: {message}")));

    if let Err(reason) = check_structured_name(name) {
        return refuse(format!("not a structured name (spec 2.2.9): {reason}"));
    }
    if variable.description.chars().any(|c| c.is_control()) {
        return refuse("the description has control characters".into());
    }

    // Spec 2.2.7: only Real variables may be continuous.
    let is_real = matches!(variable.kind, VariableType::Real(_));
    if !is_real && variable.variability == fmu_model::Variability::Continuous {
        return refuse(format!(
            "a {} variable can not be continuous (spec 2.2.7)",
            variable.kind.name()
        ));
    }

    let (causality, variability) = (variable.causality, variable.variability);
    let Some(allowed) = allowed_initials(causality, variability) else {
        return refuse(format!(
            "causality=\"{}\" with variability=\"{}\" is not allowed (spec 2.2.7 table)",
            causality.name(),
            variability.name()
        ));
    };
    if let Some(initial) = variable.initial
        && !allowed.contains(&initial)
    {
        return refuse(format!(
            "initial=\"{}\" is not allowed with causality=\"{}\" and variability=\"{}\" \
                 (spec 2.2.7 table; allowed: {:?})",
            initial.name(),
            causality.name(),
            variability.name(),
            allowed.iter().map(|&i| i.name()).collect::<Vec<_>>()
        ));
    }
    let initial = effective_initial(causality, variability, variable.initial);
    let has_start = has_start(&variable.kind);
    if start_required(causality, initial) && !has_start {
        return refuse(format!(
            "needs a start value (spec 2.2.7: causality=\"{}\"{})",
            causality.name(),
            initial.map_or(String::new(), |i| format!(", initial=\"{}\"", i.name()))
        ));
    }
    if start_forbidden(causality, initial) && has_start {
        return refuse(
            "has a start value but initial=\"calculated\" or causality=\"independent\" \
             (spec 2.2.7)"
                .into(),
        );
    }
    let derivative = variable.derivative_of.is_some();
    if variable.dependencies.is_some() && causality != Causality::Output && !derivative {
        return refuse(
            "declares dependencies but is not an output or a state derivative \
             (ModelStructure/Outputs and Derivatives, spec 2.2.8)"
                .into(),
        );
    }
    validate_kind(variable)
        .map_err(|message| ExportError::declaration(format!("variable {name}: {message}")))?;
    match &variable.kind {
        VariableType::Real(attributes) => {
            validate_units(name, attributes.unit.as_deref(), attributes.display_unit.as_deref())
        }
        _ => Ok(()),
    }
}

fn has_start(kind: &VariableType) -> bool {
    match kind {
        VariableType::Real(attributes) => attributes.start.is_some(),
        VariableType::Integer { start, .. } => start.is_some(),
        VariableType::Boolean { start } => start.is_some(),
        VariableType::String { start } => start.is_some(),
    }
}

/// Ranges, finiteness and units of the type-specific attributes.
fn validate_kind(variable: &Variable) -> Result<(), String> {
    match &variable.kind {
        VariableType::Real(attributes) => {
            let values = [
                ("start", attributes.start),
                ("min", attributes.min),
                ("max", attributes.max),
                ("nominal", attributes.nominal),
            ];
            for (what, value) in values {
                if let Some(x) = value
                    && !x.is_finite()
                {
                    return Err(format!("{what} = {x} is not finite"));
                }
            }
            check_range(attributes.start, attributes.min, attributes.max)?;
            if attributes.nominal.is_some_and(|n| n <= 0.0) {
                return Err("nominal must be > 0".into());
            }
            if attributes.saturating && (attributes.min.is_none() || attributes.max.is_none()) {
                return Err("saturating needs both min and max".into());
            }
            Ok(())
        }
        VariableType::Integer { start, min, max } => check_range(*start, *min, *max),
        VariableType::Boolean { .. } => Ok(()),
        VariableType::String { start } => match start {
            Some(text) if text.chars().any(|c| c.is_control() && c != '\n' && c != '\t') => {
                Err("the String start value has control characters".into())
            }
            _ => Ok(()),
        },
    }
}

/// Spec 2.2.7 (Real, Integer): min <= max, and a start value in [min, max].
fn check_range<T: PartialOrd + std::fmt::Display + Copy>(
    start: Option<T>,
    min: Option<T>,
    max: Option<T>,
) -> Result<(), String> {
    if let (Some(lo), Some(hi)) = (min, max)
        && lo > hi
    {
        return Err(format!("min = {lo} > max = {hi}"));
    }
    if let Some(s) = start
        && (min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi))
    {
        let show = |x: Option<T>| x.map_or("-".to_string(), |x| x.to_string());
        return Err(format!("start = {s} is outside [min, max] = [{}, {}]", show(min), show(max)));
    }
    Ok(())
}

/// The unit must be in the catalog (it becomes a UnitDefinitions entry, spec 2.2.2), and the
/// display unit one of that unit's display units.
fn validate_units(
    variable: &str,
    unit: Option<&str>,
    display_unit: Option<&str>,
) -> Result<(), ExportError> {
    let refuse =
        |message: String| Err(ExportError::declaration(format!("variable {variable}: {message}")));
    match (unit, display_unit) {
        (None, None) => Ok(()),
        (None, Some(display)) => {
            refuse(format!("displayUnit \"{display}\" without a unit (spec 2.2.2)"))
        }
        (Some(unit), display) => {
            let Some(entry) = units::unit(unit) else {
                return Err(ExportError::UnknownUnit {
                    variable: variable.to_string(),
                    unit: unit.to_string(),
                });
            };
            match display {
                Some(display) if !entry.display_units.iter().any(|d| d.name == display) => {
                    refuse(format!(
                        "displayUnit \"{display}\" is not a display unit of \"{unit}\" in \
                         fmu_model::units::UNITS"
                    ))
                }
                _ => Ok(()),
            }
        }
    }
}

/// ModelStructure (spec 2.2.8): an output's dependencies name inputs, a state derivative's
/// inputs and continuous states, once each.
fn validate_dependencies(variables: &[Variable]) -> Result<(), ExportError> {
    let by_reference: HashMap<_, _> = variables.iter().map(|v| (v.value_reference, v)).collect();
    let states: HashSet<_> = variables.iter().filter_map(|v| v.derivative_of).collect();
    for variable in variables {
        let Some(dependencies) = &variable.dependencies else {
            continue;
        };
        let mut seen = HashSet::new();
        for vr in dependencies {
            if !seen.insert(vr) {
                return Err(ExportError::declaration(format!(
                    "variable {}: dependency on value reference {vr} is listed twice",
                    variable.name
                )));
            }
            match by_reference.get(vr) {
                Some(known) if known.causality == Causality::Input => {}
                Some(_) if variable.derivative_of.is_some() && states.contains(vr) => {}
                Some(other) => {
                    return Err(ExportError::declaration(format!(
                        "variable {}: depends on {}, which is not an input (spec 2.2.8: an \
                         output's dependencies are inputs)",
                        variable.name, other.name
                    )));
                }
                None => {
                    return Err(ExportError::declaration(format!(
                        "variable {}: depends on value reference {vr}, which no variable has",
                        variable.name
                    )));
                }
            }
        }
    }
    Ok(())
}

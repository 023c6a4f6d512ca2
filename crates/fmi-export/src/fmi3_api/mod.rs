//! The FMI 3.0 Co-Simulation interface of the same layer: `export_fmu!` also exports the
//! `fmi3*` functions (common functions of FMI 3.0 spec 2.2 and Co-Simulation functions of
//! 4.2, table [`crate::__fmi3_functions!`]), so one library serves both versions and the FMI
//! 2.0 and FMI 3.0 archives carry the same binary.
//!
//! An FMI 3.0 instance is an FMI 2.0 [`Instance`] (same state, values, FMU states, logging)
//! with [`Fmi3Map`]: the model's variables seen through `fmu_model::fmi3_view`, the view the
//! FMI 3.0 modelDescription.xml is written from. Every `fmi3*` function checks its state
//! against the one table of [`crate::fsm`] in the row of the FMI 2.0 function that does the
//! same thing (fmi3GetFloat64: fmi2GetReal; fmi3EnterInitializationMode: fmi2SetupExperiment,
//! whose row is the instantiated state only; fmi3DoStep: fmi2DoStep; ...): for what this layer
//! supports, FMI 3.0's Co-Simulation state machine (spec 4.2, without event mode, clocks,
//! configuration mode or intermediate update) has the same cells, with FMI 2.0's
//! stepComplete called step mode. The functions of what the layer does not offer
//! (`hasEventMode="false"`, no clocks, no structural parameters, no derivatives) answer
//! fmi3Error with a message saying so.
//!
//! Messages come from the FMI 2.0 code and are worded for FMI 3.0 on their way out
//! ([`wording`]): FMI 2.0 function names become their FMI 3.0 counterparts.

#[allow(unsafe_code)]
pub mod model_exchange;
#[allow(unsafe_code)]
pub mod shims;

use std::borrow::Cow;
use std::collections::HashMap;

use fmu_model::BaseType;
use fmu_model::fmi3_view::{Fmi3Kind, fmi3_variables};
use fmu_model::{FmuModel, ValueReference};

use crate::instance::Instance;

/// One FMI 3.0 variable: its type at the API and the FMI 2.0 value references of its
/// elements (none for time).
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub base_type: BaseType,
    pub elements: Vec<ValueReference>,
    pub is_time: bool,
}

/// The FMI 3.0 variables of an instance by value reference, and scratch buffers that make
/// the success paths allocation-free after their first use.
#[derive(Debug, Default)]
pub struct Fmi3Map {
    pub entries: HashMap<ValueReference, Entry>,
    /// The FMI 2.0 value references of one call's elements.
    pub scratch_vrs: Vec<ValueReference>,
    /// Booleans as FMI 2.0 integers.
    pub scratch_booleans: Vec<fmi2::fmi2Boolean>,
}

impl Fmi3Map {
    /// The map of a model's declaration.
    pub fn of<M: FmuModel>(inst: &Instance<M>) -> Fmi3Map {
        let variables: Vec<fmu_model::Variable> =
            inst.table.entries.iter().map(|e| e.variable.clone()).collect();
        let variables = &variables;
        let entries = fmi3_variables(variables)
            .into_iter()
            .map(|v| {
                let entry = match &v.kind {
                    Fmi3Kind::Time => {
                        Entry { base_type: BaseType::Real, elements: Vec::new(), is_time: true }
                    }
                    kind => {
                        let elements: Vec<usize> = match kind {
                            Fmi3Kind::Scalar(i) => vec![*i],
                            Fmi3Kind::Array(e) => e.clone(),
                            Fmi3Kind::Time => unreachable!(),
                        };
                        Entry {
                            base_type: variables[elements[0]].base_type(),
                            elements: elements
                                .iter()
                                .map(|&i| variables[i].value_reference)
                                .collect(),
                            is_time: false,
                        }
                    }
                };
                (v.value_reference, entry)
            })
            .collect();
        Fmi3Map { entries, ..Fmi3Map::default() }
    }

    /// Expands `vrs` into `scratch_vrs` (the FMI 2.0 value references of their elements),
    /// checking each is a variable of `base_type` and that the elements are `n_values`.
    /// `Ok(true)` when time is among them (then `scratch_vrs` holds the others only).
    pub fn expand(
        &mut self,
        function: &str,
        base_type: BaseType,
        vrs: &[ValueReference],
        n_values: usize,
    ) -> Result<bool, String> {
        self.scratch_vrs.clear();
        let mut count = 0usize;
        let mut time = false;
        for &vr in vrs {
            let entry = self.entries.get(&vr).ok_or_else(|| {
                format!("{function}: value reference {vr} is no variable of this FMU")
            })?;
            if entry.base_type != base_type {
                return Err(format!(
                    "{function}: value reference {vr} is a {} variable, not {}",
                    fmi3_type_name(entry.base_type),
                    fmi3_type_name(base_type)
                ));
            }
            if entry.is_time {
                time = true;
                count += 1;
            } else {
                count += entry.elements.len();
                self.scratch_vrs.extend_from_slice(&entry.elements);
            }
        }
        if count != n_values {
            return Err(format!(
                "{function}: nValues is {n_values}, but the {} value references have {count} \
                 elements",
                vrs.len()
            ));
        }
        Ok(time)
    }
}

/// The FMI 3.0 name of a base type.
pub fn fmi3_type_name(base_type: BaseType) -> &'static str {
    match base_type {
        BaseType::Real => "Float64",
        BaseType::Integer => "Int32",
        BaseType::Boolean => "Boolean",
        BaseType::String => "String",
    }
}

/// FMI 2.0 words of the layer's messages and their FMI 3.0 counterparts, longest first
/// where one is the start of another.
const WORDING: [(&str, &str); 30] = [
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetInteger", "fmi3GetInt32"),
    ("fmi2SetInteger", "fmi3SetInt32"),
    ("fmi2GetBoolean", "fmi3GetBoolean"),
    ("fmi2SetBoolean", "fmi3SetBoolean"),
    ("fmi2GetString", "fmi3GetString"),
    ("fmi2SetString", "fmi3SetString"),
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
    ("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
    ("fmi2Instantiate", "fmi3InstantiateCoSimulation"),
    ("fmi2FreeInstance", "fmi3FreeInstance"),
    ("fmi2SetDebugLogging", "fmi3SetDebugLogging"),
    ("fmi2Terminate", "fmi3Terminate"),
    ("fmi2Reset", "fmi3Reset"),
    ("fmi2DoStep", "fmi3DoStep"),
    ("fmi2GetFMUstate", "fmi3GetFMUState"),
    ("fmi2SetFMUstate", "fmi3SetFMUState"),
    ("fmi2FreeFMUstate", "fmi3FreeFMUState"),
    ("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"),
    ("fmi2SerializeFMUstate", "fmi3SerializeFMUState"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("fmi2GetDirectionalDerivative", "fmi3GetDirectionalDerivative"),
    ("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"),
    ("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
    ("FMI 2.0 section 4.2.4", "FMI 3.0 section 4.2, the layer's table in docs/fmi-layer.md"),
    ("FMI 2.0 section 3.2.3", "FMI 3.0 section 3.2, the layer's table in docs/fmi-layer.md"),
    ("stepComplete", "stepMode"),
    ("fmi2", "fmi3"),
];

/// A message of the FMI 2.0 code worded for FMI 3.0 (function names, the step-mode state).
pub fn wording(message: &str) -> Cow<'_, str> {
    if !message.contains("fmi2") && !message.contains("stepComplete") && !message.contains("2.0") {
        return Cow::Borrowed(message);
    }
    let mut text = message.to_string();
    for (old, new) in WORDING {
        if text.contains(old) {
            text = text.replace(old, new);
        }
    }
    Cow::Owned(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_fmi3_functions() {
        assert_eq!(
            wording("fmi2SetReal: x is NaN; fmi2DoStep is not allowed in state stepComplete"),
            "fmi3SetFloat64: x is NaN; fmi3DoStep is not allowed in state stepMode"
        );
        assert_eq!(wording("fmi2DeSerializeFMUstate: bad"), "fmi3DeserializeFMUState: bad");
        assert!(matches!(wording("nothing to change"), Cow::Borrowed(_)));
    }
}

//! What the layer knows of a model: the variables indexed by value reference, what may be set
//! when (spec 4.2.4, footnotes of the state table), and the GUID.
//!
//! Each instance builds its own table in fmi2Instantiate ([`ModelTable::of`]) and owns it: the
//! layer keeps no process-wide data at all, so nothing is left behind when an importer
//! dlcloses the library, and two instances share nothing. Building one is cheap (tens of
//! microseconds for a hundred variables, most of it the GUID's hash), and it is done once per
//! instance, never on the value or step paths.

use fmu_model::{
    Causality, FmuModel, Initial, ModelInfo, ValueReference, Variability, Variable, VariableType,
};

use crate::fsm::State;

/// The largest value reference the dense index accepts (4 Mi entries of 4 bytes).
const MAX_VALUE_REFERENCE: ValueReference = 1 << 22;

/// No variable at this value reference.
const NO_VARIABLE: u32 = u32::MAX;

/// The type of a variable, without its attributes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

/// The three states in which variables may be set (spec 4.2.4: fmi2Set* rows).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetPhase {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
}

impl SetPhase {
    /// The phase of a state in which fmi2Set* is allowed at all.
    pub fn of(state: State) -> Option<SetPhase> {
        match state {
            State::Instantiated => Some(SetPhase::Instantiated),
            State::InitializationMode => Some(SetPhase::InitializationMode),
            State::StepComplete => Some(SetPhase::StepComplete),
            _ => None,
        }
    }
}

/// One variable with what the value calls check, precomputed.
#[derive(Clone, Debug)]
pub struct Entry {
    pub variable: Variable,
    pub kind: Kind,
    /// Why the variable may not be set in each [`SetPhase`] (`None`: it may).
    pub refusal: [Option<&'static str>; 3],
    /// Real range, inclusive (infinite where not declared).
    pub real_min: f64,
    pub real_max: f64,
    /// Real: clamp to [min, max] with a warning instead of refusing.
    pub saturating: bool,
    /// Integer range, inclusive.
    pub integer_min: i32,
    pub integer_max: i32,
}

/// Why `variable` may not be set in `phase`, or `None` (spec 4.2.4, footnotes 1, 3 and 6 of
/// the state table).
fn refusal(variable: &Variable, phase: SetPhase) -> Option<&'static str> {
    match variable.causality {
        Causality::Output => return Some("it is an output, computed by the FMU"),
        Causality::CalculatedParameter => {
            return Some("it is a calculated parameter, computed by the FMU");
        }
        Causality::Independent => return Some("it is the independent variable"),
        _ => {}
    }
    if variable.variability == Variability::Constant {
        return Some("it is a constant");
    }
    let input = variable.causality == Causality::Input;
    let initial = fmu_model::rules::effective_initial(
        variable.causality,
        variable.variability,
        variable.initial,
    );
    match phase {
        // Footnote 1: initial exact or approx (inputs have a start value).
        SetPhase::Instantiated => {
            if input || matches!(initial, Some(Initial::Exact | Initial::Approx)) {
                None
            } else {
                Some("it is calculated by the FMU (initial=\"calculated\")")
            }
        }
        // Footnote 3: initial exact, or an input.
        SetPhase::InitializationMode => {
            if input || initial == Some(Initial::Exact) {
                None
            } else {
                Some("it is not initial=\"exact\" and not an input")
            }
        }
        // Footnote 6: inputs and tunable parameters.
        SetPhase::StepComplete => match (variable.causality, variable.variability) {
            (Causality::Input, _) => None,
            (Causality::Parameter, Variability::Tunable) => None,
            (Causality::Parameter, _) => Some(
                "it is a fixed parameter: it can be set only before fmi2ExitInitializationMode \
                 (inputs and tunable parameters can be set between steps)",
            ),
            _ => Some("only inputs and tunable parameters can be set between steps"),
        },
    }
}

impl Entry {
    fn new(variable: Variable) -> Self {
        let kind = match &variable.kind {
            VariableType::Real(_) => Kind::Real,
            VariableType::Integer { .. } => Kind::Integer,
            VariableType::Boolean { .. } => Kind::Boolean,
            VariableType::String { .. } => Kind::String,
        };
        let (real_min, real_max, saturating) = match &variable.kind {
            VariableType::Real(a) => (
                a.min.unwrap_or(f64::NEG_INFINITY),
                a.max.unwrap_or(f64::INFINITY),
                a.saturating,
            ),
            _ => (f64::NEG_INFINITY, f64::INFINITY, false),
        };
        let (integer_min, integer_max) = match &variable.kind {
            VariableType::Integer { min, max, .. } => {
                (min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX))
            }
            _ => (i32::MIN, i32::MAX),
        };
        let refusal = [
            refusal(&variable, SetPhase::Instantiated),
            refusal(&variable, SetPhase::InitializationMode),
            refusal(&variable, SetPhase::StepComplete),
        ];
        Entry {
            variable,
            kind,
            refusal,
            real_min,
            real_max,
            saturating,
            integer_min,
            integer_max,
        }
    }

    pub fn name(&self) -> &str {
        &self.variable.name
    }
}

/// The layer's view of a model.
#[derive(Debug)]
pub struct ModelTable {
    pub info: ModelInfo,
    pub guid: String,
    pub entries: Vec<Entry>,
    /// Position in `entries` by value reference ([`NO_VARIABLE`] for none).
    index: Vec<u32>,
}

impl ModelTable {
    /// The table of model type `M`, from `M::info()` and `M::variables()`.
    pub fn of<M: FmuModel>() -> Result<ModelTable, String> {
        ModelTable::build(M::info(), M::variables())
    }

    /// Builds the table of a model's declaration; refuses duplicate or huge value
    /// references.
    pub fn build(info: ModelInfo, variables: Vec<Variable>) -> Result<ModelTable, String> {
        let guid = fmu_model::interface_guid(&info, &variables);
        let max_vr = variables.iter().map(|v| v.value_reference).max();
        if let Some(max_vr) = max_vr.filter(|&m| m > MAX_VALUE_REFERENCE) {
            return Err(format!(
                "value reference {max_vr} is above {MAX_VALUE_REFERENCE}, the largest this \
                 layer indexes"
            ));
        }
        let mut index = vec![NO_VARIABLE; max_vr.map_or(0, |m| m as usize + 1)];
        for (position, variable) in variables.iter().enumerate() {
            let slot = &mut index[variable.value_reference as usize];
            if *slot != NO_VARIABLE {
                return Err(format!(
                    "value reference {} is declared twice ({} and {})",
                    variable.value_reference, variables[*slot as usize].name, variable.name
                ));
            }
            *slot = u32::try_from(position).map_err(|_| "too many variables".to_string())?;
        }
        let entries = variables.into_iter().map(Entry::new).collect();
        Ok(ModelTable {
            info,
            guid,
            entries,
            index,
        })
    }

    /// The variable at value reference `vr`.
    #[inline]
    pub fn entry(&self, vr: ValueReference) -> Option<&Entry> {
        let position = *self.index.get(vr as usize)?;
        self.entries.get(position as usize)
    }
}

/// A minimal model description for the unit tests of this crate, with the given own log
/// categories.
#[cfg(test)]
pub(crate) fn test_info(log_categories: &'static [(&'static str, &'static str)]) -> ModelInfo {
    ModelInfo {
        model_name: "T",
        model_identifier: "T",
        description: "",
        author: "",
        version: "",
        copyright: "",
        license: "",
        default_experiment: fmu_model::DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            tolerance: None,
            step_size: 0.1,
        },
        log_categories,
        needs_resources: false,
        resources: Vec::new(),
        documentation: "",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info() -> ModelInfo {
        test_info(&[("logModel", "the model's own")])
    }

    fn variables() -> Vec<Variable> {
        vec![
            Variable::real(0, "u", "").input().start(0.0),
            Variable::real(1, "k", "").parameter().start(1.0),
            Variable::real(2, "g", "").tunable_parameter().start(1.0),
            Variable::real(7, "y", "").output(),
            Variable::integer(3, "n", "").output(),
        ]
    }

    #[test]
    fn index_by_value_reference() {
        let table = ModelTable::build(info(), variables()).unwrap();
        assert_eq!(table.entry(7).unwrap().name(), "y");
        assert_eq!(table.entry(3).unwrap().kind, Kind::Integer);
        assert!(table.entry(5).is_none());
        assert!(table.entry(1000).is_none());
    }

    #[test]
    fn duplicate_value_reference_is_refused() {
        let mut vars = variables();
        vars.push(Variable::real(7, "z", "").output());
        let err = ModelTable::build(info(), vars).unwrap_err();
        assert!(err.contains("declared twice"), "{err}");
    }

    #[test]
    fn settable_per_phase() {
        let table = ModelTable::build(info(), variables()).unwrap();
        let refused = |vr, phase: SetPhase| table.entry(vr).unwrap().refusal[phase as usize];
        for phase in [
            SetPhase::Instantiated,
            SetPhase::InitializationMode,
            SetPhase::StepComplete,
        ] {
            assert!(refused(0, phase).is_none(), "input u in {phase:?}");
            assert!(refused(2, phase).is_none(), "tunable g in {phase:?}");
            assert!(refused(7, phase).is_some(), "output y in {phase:?}");
        }
        assert!(refused(1, SetPhase::Instantiated).is_none());
        assert!(refused(1, SetPhase::InitializationMode).is_none());
        assert!(
            refused(1, SetPhase::StepComplete)
                .unwrap()
                .contains("fixed")
        );
    }
}

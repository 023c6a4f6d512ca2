//! The FMI 2.0 table of causality, variability and initial (spec 2.2.7, ScalarVariable),
//! encoded once: the exporter's checks and writer and the export layer's set rules all read
//! it from here.

use crate::variable::{Causality, Initial, Variability};

/// The `initial` values the standard allows for a combination of causality and variability,
/// the default first (spec 2.2.7, the table under attribute `initial`).
///
/// `None`: the combination itself is not allowed (the table's cases a to f).
/// `Some(&[])`: allowed, but `initial` must not be given (inputs, the independent variable).
pub fn allowed_initials(
    causality: Causality,
    variability: Variability,
) -> Option<&'static [Initial]> {
    use Causality as C;
    use Initial::{Approx, Calculated, Exact};
    use Variability as V;
    match (causality, variability) {
        // (1), (2): a parameter is set by the importer, so its start is its value.
        (C::Parameter, V::Fixed | V::Tunable) => Some(&[Exact]),
        // (3), (4)
        (C::CalculatedParameter, V::Fixed | V::Tunable) => Some(&[Calculated, Approx]),
        // (5), (6): inputs carry a start value but no `initial`.
        (C::Input, V::Discrete | V::Continuous) => Some(&[]),
        // (7), (10)
        (C::Output | C::Local, V::Constant) => Some(&[Exact]),
        // (11), (12)
        (C::Local, V::Fixed | V::Tunable) => Some(&[Calculated, Approx]),
        // (8), (9), (13), (14)
        (C::Output | C::Local, V::Discrete | V::Continuous) => Some(&[Calculated, Exact, Approx]),
        // (15)
        (C::Independent, V::Continuous) => Some(&[]),
        // (a) to (f): parameters that vary, inputs or outputs that are fixed, a constant
        // input or parameter, an independent variable that is not continuous.
        _ => None,
    }
}

/// The `initial` in effect: the declared one, or the table's default.
pub fn effective_initial(
    causality: Causality,
    variability: Variability,
    declared: Option<Initial>,
) -> Option<Initial> {
    declared.or_else(|| {
        allowed_initials(causality, variability).and_then(|allowed| allowed.first().copied())
    })
}

/// Whether a start value is required (spec 2.2.7, attribute `start`: "If initial = exact or
/// approx, or causality = input, a start value must be provided").
pub fn start_required(causality: Causality, initial: Option<Initial>) -> bool {
    causality == Causality::Input || matches!(initial, Some(Initial::Exact | Initial::Approx))
}

/// Whether a start value is forbidden (spec 2.2.7: "If initial = calculated, or causality =
/// independent, it is not allowed to provide a start value").
pub fn start_forbidden(causality: Causality, initial: Option<Initial>) -> bool {
    causality == Causality::Independent || initial == Some(Initial::Calculated)
}

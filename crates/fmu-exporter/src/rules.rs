//! The names of causality, variability and initial in modelDescription.xml; the table of
//! their allowed combinations is `fmu_model::rules` (one copy, shared with the export layer).

pub use fmu_model::rules::{allowed_initials, effective_initial, start_forbidden, start_required};
use fmu_model::{Causality, Initial, Variability};

/// The attribute value of a causality in modelDescription.xml.
pub fn causality_name(causality: Causality) -> &'static str {
    match causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub fn variability_name(variability: Variability) -> &'static str {
    match variability {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub fn initial_name(initial: Initial) -> &'static str {
    match initial {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CAUSALITIES: [Causality; 6] = [
        Causality::Parameter,
        Causality::CalculatedParameter,
        Causality::Input,
        Causality::Output,
        Causality::Local,
        Causality::Independent,
    ];
    const VARIABILITIES: [Variability; 5] = [
        Variability::Constant,
        Variability::Fixed,
        Variability::Tunable,
        Variability::Discrete,
        Variability::Continuous,
    ];

    /// The spec's table has 15 allowed cells of 30.
    #[test]
    fn fifteen_combinations_are_allowed() {
        let allowed = CAUSALITIES
            .iter()
            .flat_map(|&c| VARIABILITIES.iter().map(move |&v| (c, v)))
            .filter(|&(c, v)| allowed_initials(c, v).is_some())
            .count();
        assert_eq!(allowed, 15);
    }

    #[test]
    fn forbidden_cells_of_the_table() {
        assert!(allowed_initials(Causality::Parameter, Variability::Continuous).is_none());
        assert!(allowed_initials(Causality::Input, Variability::Fixed).is_none());
        assert!(allowed_initials(Causality::Output, Variability::Tunable).is_none());
        assert!(allowed_initials(Causality::Input, Variability::Constant).is_none());
        assert!(allowed_initials(Causality::Independent, Variability::Discrete).is_none());
    }

    #[test]
    fn defaults_follow_the_table() {
        let default = |c, v| effective_initial(c, v, None);
        assert_eq!(
            default(Causality::Parameter, Variability::Fixed),
            Some(Initial::Exact)
        );
        assert_eq!(
            default(Causality::Output, Variability::Continuous),
            Some(Initial::Calculated)
        );
        assert_eq!(
            default(Causality::Local, Variability::Constant),
            Some(Initial::Exact)
        );
        assert_eq!(default(Causality::Input, Variability::Continuous), None);
    }
}

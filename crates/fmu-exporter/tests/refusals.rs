//! Declarations the FMI 2.0 standard forbids are refused with an error, each for its own
//! reason (spec 2.2.7 and 2.2.8).

mod common;

use fmu_exporter::ExportError;
use fmu_exporter::describe::model_description;
use fmu_model::{Causality, Initial, Variability, Variable, VariableType};

/// The error for the Tank's variables after `change`; the unchanged Tank is valid.
fn refusal(change: impl FnOnce(&mut Vec<Variable>)) -> ExportError {
    assert!(model_description(&common::info(), &common::variables()).is_ok());
    let mut variables = common::variables();
    change(&mut variables);
    model_description(&common::info(), &variables).expect_err("must be refused")
}

fn refused_for(change: impl FnOnce(&mut Vec<Variable>), expected: &str) {
    let message = refusal(change).to_string();
    assert!(
        message.contains(expected),
        "expected a refusal mentioning {expected:?}, got {message:?}"
    );
}

fn real(variable: &mut Variable) -> &mut fmu_model::RealAttributes {
    match &mut variable.kind {
        VariableType::Real(a) => a,
        _ => panic!("not a Real"),
    }
}

#[test]
fn duplicate_names() {
    refused_for(|v| v[1].name = "inflow".into(), "used twice");
}

#[test]
fn duplicate_value_references() {
    refused_for(
        |v| v[1].value_reference = v[0].value_reference,
        "share value reference",
    );
}

#[test]
fn causality_variability_pairs_outside_the_table() {
    // A parameter can not be continuous, an input not fixed, an output not tunable.
    refused_for(
        |v| v[2].variability = Variability::Continuous,
        "not allowed",
    );
    refused_for(|v| v[0].variability = Variability::Fixed, "not allowed");
    refused_for(|v| v[1].variability = Variability::Tunable, "not allowed");
    refused_for(
        |v| {
            v[0].causality = Causality::Independent;
            v[0].variability = Variability::Discrete;
        },
        "not allowed",
    );
}

#[test]
fn initial_values_outside_the_table() {
    // A parameter's initial can only be exact; an input has none.
    refused_for(
        |v| v[2].initial = Some(Initial::Calculated),
        "initial=\"calculated\"",
    );
    refused_for(|v| v[0].initial = Some(Initial::Exact), "initial=\"exact\"");
}

#[test]
fn only_real_is_continuous() {
    refused_for(
        |v| {
            v.push(
                Variable::integer(7, "count", "")
                    .output()
                    .variability(Variability::Continuous),
            )
        },
        "can not be continuous",
    );
}

#[test]
fn parameters_and_inputs_need_a_start() {
    refused_for(|v| real(&mut v[2]).start = None, "needs a start value");
    refused_for(|v| real(&mut v[0]).start = None, "needs a start value");
}

#[test]
fn calculated_variables_have_no_start() {
    refused_for(|v| real(&mut v[1]).start = Some(1.0), "has a start value");
}

#[test]
fn ranges() {
    refused_for(
        |v| {
            real(&mut v[0]).min = Some(2.0);
            real(&mut v[0]).max = Some(1.0);
        },
        "min = 2 > max = 1",
    );
    refused_for(|v| real(&mut v[0]).start = Some(1.5), "outside [min, max]");
    refused_for(|v| real(&mut v[2]).start = Some(0.05), "outside [min, max]");
    refused_for(
        |v| {
            v.push(
                Variable::integer(7, "n", "")
                    .parameter()
                    .start_integer(5)
                    .integer_range(0, 3),
            )
        },
        "outside [min, max]",
    );
    refused_for(|v| real(&mut v[0]).start = Some(f64::NAN), "not finite");
}

#[test]
fn units_must_be_in_the_catalog() {
    let error = refusal(|v| real(&mut v[0]).unit = Some("furlong/fortnight"));
    assert!(
        matches!(&error, ExportError::UnknownUnit { variable, unit }
            if variable == "inflow" && unit == "furlong/fortnight"),
        "{error:?}"
    );
    refused_for(
        |v| real(&mut v[0]).display_unit = Some("deg"),
        "not a display unit",
    );
}

#[test]
fn dependencies_must_be_inputs() {
    // outflow depending on the parameter area, on a missing variable, on inflow twice.
    refused_for(
        |v| v[4].dependencies = Some(vec![common::VR_AREA]),
        "not an input",
    );
    refused_for(
        |v| v[4].dependencies = Some(vec![99]),
        "which no variable has",
    );
    refused_for(
        |v| v[4].dependencies = Some(vec![common::VR_INFLOW, common::VR_INFLOW]),
        "listed twice",
    );
    refused_for(
        |v| v[2].dependencies = Some(vec![common::VR_INFLOW]),
        "is not an output",
    );
}

#[test]
fn names_follow_the_structured_convention() {
    refused_for(|v| v[0].name = "in flow".into(), "structured name");
    refused_for(|v| v[0].name = "cmd[]".into(), "structured name");
}

#[test]
fn model_info() {
    let variables = common::variables();
    let mut info = common::info();
    info.model_identifier = "Tank-1";
    assert!(model_description(&info, &variables).is_err());
    let mut info = common::info();
    info.default_experiment.step_size = 0.0;
    assert!(model_description(&info, &variables).is_err());
    let mut info = common::info();
    info.log_categories = &[("logEvents", "clashes with a standard category")];
    assert!(model_description(&info, &variables).is_err());
}

//! The wrong-model check through the FMUs in dist/ (docs/smrc.md, "Robustness"): on plants
//! the controller does not know, SMRC keeps the bound on the benchmark, while the fixed
//! speed chosen on the nominal plant, which kept it there, breaks it on some of them.
//! Needs dist/ (scripts/dist builds it).

use mission::evaluation::Settings;
use mission::robustness::{check, table};
use mission::{Fmus, robustness};

/// SMRC's max error may exceed e_max by the evaluation family's tolerance
/// (`mission::summary::targets::ERROR_RATIO`).
const ERROR_RATIO: f64 = mission::summary::targets::ERROR_RATIO;

#[test]
fn smrc_keeps_the_bound_where_a_nominally_chosen_fixed_speed_breaks_it() {
    let fmus = Fmus::load(&mission::flight::dist_dir()).unwrap_or_else(|e| panic!("{e}"));
    let e_max = smrc_control::params::DEFAULT_E_MAX_M;
    let result = check(&fmus, "benchmark", e_max, &Settings::default()).unwrap();
    let table = table(&result);
    println!("{table}");
    assert_eq!(result.rows.len(), robustness::wrong_models().len());
    let nominal = &result.rows[0];
    assert_eq!(nominal.model.name, "nominal");
    assert!(nominal.fixed.keeps_bound(e_max), "(1b) keeps the bound where it was chosen\n{table}");
    for row in &result.rows {
        assert!(
            row.smrc.completion_time_s.is_some(),
            "SMRC completes: {}\n{table}",
            row.model.name
        );
        assert!(
            row.smrc.max_tracking_error_m <= ERROR_RATIO * e_max,
            "SMRC keeps the bound within {ERROR_RATIO} e_max: {}\n{table}",
            row.model.name
        );
    }
    // More drag or less thrust leaves the vehicle behind a reference that does not wait, and
    // a current pushes it off: at the nominally chosen speed, (1b) had no margin left.
    let broken = result.rows.iter().filter(|r| !r.fixed.keeps_bound(e_max)).count();
    assert!(
        broken >= 2,
        "a nominally chosen fixed speed breaks the bound on wrong plants\n{table}"
    );
}

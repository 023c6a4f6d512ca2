//! The evaluation family's targets (docs/smrc.md, "Evaluation: the generated family"),
//! through the FMUs in dist/ and the co-simulation master: the 45 scenarios of the
//! evaluation seed at the six bounds, under the four strategies. Every case: SMRC keeps
//! its error within 1.05 e_max and completes within 1.05 T1b; on the random polylines the
//! median T3/T1 is at most 0.75 and the median T3/T1b at most 0.85; a looser bound never
//! makes SMRC more than 2 % slower. The limits are the targets of `mission::summary::targets`,
//! fixed before the controller was tuned. Not met yet, and excepted by name: T3 <= 1.05 T1b
//! on two cases (`KNOWN_SLOWER_THAN_T1B`). Needs dist/ (scripts/dist builds it); about
//! a minute on 2 cores in release (`cargo test --release --test master_evaluation`).

use mission::evaluation::{CaseResult, Settings, evaluate};
use mission::family::{self, Shape};
use mission::summary::{MONOTONICITY_SLACK, summarize, t3_over, targets};
use mission::{Fmus, Strategy};

/// The evaluation family's seed (docs/smrc.md, "Evaluation"; the training seed, 20250101,
/// is the tuning's).
const EVALUATION_SEED: u64 = 20_261_222;
/// Worker threads: the CI machine's two cores.
const JOBS: usize = 2;
/// The cases (scenario, e_max in m) where T3 <= 1.05 T1b is NOT met yet, stated in
/// docs/smrc.md ("Evaluation: the generated family"): the dive at the two loosest bounds,
/// on a weak plant (11.9 N thrusters, top surge speed 0.93 m/s) where the fixed speed runs
/// its reference at 0.95-0.99 m/s with the thrusters clipping for up to 10 s and SMRC keeps
/// the demands within full thrust. Every other case is held to the target.
const KNOWN_SLOWER_THAN_T1B: [(u64, f64); 2] = [(44, 0.3), (44, 0.4)];

fn line(c: &CaseResult) -> String {
    format!(
        "scenario {} ({}) e_max {} m: err/e_max {:.3}, T3 {:.1} s, T1b {:.1} s, T3/T1b {:.3}",
        c.scenario,
        c.shape.name(),
        c.e_max_m,
        c.max_error_m(Strategy::Smrc) / c.e_max_m,
        c.time_s(Strategy::Smrc),
        c.time_s(Strategy::FixedSafe),
        t3_over(c, Strategy::FixedSafe)
    )
}

#[test]
fn smrc_meets_the_targets_on_the_evaluation_family() {
    let fmus = Fmus::load(&mission::flight::dist_dir()).unwrap_or_else(|e| panic!("{e}"));
    let scenarios = family::family(EVALUATION_SEED);
    let cases = evaluate(&fmus, &scenarios, &Settings::default(), JOBS, &|_| {}).unwrap();
    assert_eq!(cases.len(), scenarios.len() * family::E_MAX_M.len());
    let s = summarize(&cases);
    assert_eq!(s.incomplete, 0, "every strategy completes every case");

    let too_far: Vec<String> = cases
        .iter()
        .filter(|c| c.max_error_m(Strategy::Smrc) > targets::ERROR_RATIO * c.e_max_m)
        .map(line)
        .collect();
    assert!(
        too_far.is_empty(),
        "SMRC error > {} e_max:\n{}",
        targets::ERROR_RATIO,
        too_far.join("\n")
    );

    let too_slow: Vec<String> = cases
        .iter()
        .filter(|c| !KNOWN_SLOWER_THAN_T1B.contains(&(c.scenario, c.e_max_m)))
        .filter(|c| {
            let ratio = t3_over(c, Strategy::FixedSafe);
            ratio.is_nan() || ratio > targets::T3_OVER_T1B
        })
        .map(line)
        .collect();
    assert!(too_slow.is_empty(), "T3 > {} T1b:\n{}", targets::T3_OVER_T1B, too_slow.join("\n"));
    // The exceptions are the cases that miss the target now, no more: one that meets it
    // leaves the list.
    let listed_but_met: Vec<String> = cases
        .iter()
        .filter(|c| KNOWN_SLOWER_THAN_T1B.contains(&(c.scenario, c.e_max_m)))
        .filter(|c| t3_over(c, Strategy::FixedSafe) <= targets::T3_OVER_T1B)
        .map(line)
        .collect();
    assert!(listed_but_met.is_empty(), "listed as slower, now met:\n{}", listed_but_met.join("\n"));

    let polylines = cases.iter().filter(|c| c.shape == Shape::Polyline).count();
    assert!(polylines > 0, "the family has random polylines");
    assert!(
        s.median_t3_over_t1_polylines <= targets::MEDIAN_T3_OVER_T1,
        "median T3/T1 on the polylines {:.3}",
        s.median_t3_over_t1_polylines
    );
    assert!(
        s.median_t3_over_t1b_polylines <= targets::MEDIAN_T3_OVER_T1B,
        "median T3/T1b on the polylines {:.3}",
        s.median_t3_over_t1b_polylines
    );
    assert_eq!(
        s.monotonicity_violations, 0,
        "a looser bound more than {MONOTONICITY_SLACK} x slower; worst {:?}",
        s.worst_monotonicity
    );
}

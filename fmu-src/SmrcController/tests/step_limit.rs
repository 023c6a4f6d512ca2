//! The bound on the work of one fmi2DoStep (`docs/smrc.md`, "The FMU"): at most
//! `MAX_SAMPLES_PER_STEP` sample instants, declared to the export layer through
//! `FmuModel::step_limit` and checked by the model itself before any work.

use fmu_model::{Experiment, FmuModel, InstantiationContext, Log, StepRequest};
use smrc_controller_fmu::variables::*;
use smrc_controller_fmu::{MAX_SAMPLES_PER_STEP, SmrcController};

struct NullLog;

impl Log for NullLog {
    fn info(&mut self, _category: &str, _message: &str) {}
    fn warning(&mut self, _category: &str, _message: &str) {}
    fn enabled(&self, _category: &str) -> bool {
        false
    }
}

/// The controller on the benchmark path with sample period `period_s`, initialized at 0 s.
fn initialized(period_s: f64) -> SmrcController {
    let mut m = SmrcController::instantiate(&InstantiationContext {
        instance_name: "limit".into(),
        resource_dir: None,
    })
    .unwrap();
    m.set_real(SAMPLE_PERIOD, period_s).unwrap();
    let experiment = Experiment {
        start_time: 0.0,
        stop_time: None,
        tolerance: None,
    };
    m.enter_initialization(&experiment, &mut NullLog).unwrap();
    m.exit_initialization(&mut NullLog).unwrap();
    m
}

fn step(m: &mut SmrcController, time: f64, size: f64) -> fmu_model::ModelResult<()> {
    let request = StepRequest {
        time,
        step_size: size,
        step_index: 0,
    };
    m.do_step(&request, &mut NullLog).map(|_| ())
}

/// The outputs an importer reads.
fn outputs(m: &SmrcController) -> Vec<f64> {
    (FIRST_COMMAND..LAMBDA)
        .chain([LAMBDA, LAMBDA_DOT, X_REF, Y_REF, Z_REF, SIGMA])
        .map(|vr| m.get_real(vr).unwrap())
        .collect()
}

#[test]
fn the_limit_is_the_maximum_samples_times_the_sample_period() {
    for period_s in [0.1, 0.05, 1.0] {
        let m = initialized(period_s);
        let limit = m
            .step_limit()
            .expect("the controller declares a step limit");
        assert_eq!(limit.unit_s, period_s);
        assert_eq!(limit.max_units, MAX_SAMPLES_PER_STEP);
        assert_eq!(limit.unit_parameter, "sample_period");
        // 10^6 samples: 10^5 s at 0.1 s.
        let expected = 1e6 * period_s;
        assert!((limit.max_step_size_s() - expected).abs() <= 1e-9 * expected);
        assert!(!limit.allows(1e9) && !limit.allows(1e300));
    }
}

#[test]
fn a_huge_step_is_refused_at_once_and_changes_nothing() {
    let mut m = initialized(0.1);
    step(&mut m, 0.0, 0.1).unwrap();
    let before = outputs(&m);
    for size in [1e9, 1e300] {
        let started = std::time::Instant::now();
        let error = step(&mut m, 0.1, size).unwrap_err();
        // 1e10 samples would take hours; a refusal takes microseconds.
        assert!(started.elapsed().as_secs_f64() < 1.0);
        assert!(error.message.contains("sample_period"), "{}", error.message);
        assert!(error.message.contains("1000000"), "{}", error.message);
        assert_eq!(
            outputs(&m),
            before,
            "a refused step of {size} s changed the outputs"
        );
    }
    // Still usable, and the next step continues at the right instant: the step from 0.1 s
    // computes sample 1 (lambda moves on), as it would have without the refusals.
    let mut reference = initialized(0.1);
    step(&mut reference, 0.0, 0.1).unwrap();
    step(&mut reference, 0.1, 0.1).unwrap();
    step(&mut m, 0.1, 0.1).unwrap();
    assert_eq!(outputs(&m), outputs(&reference));
    assert_ne!(outputs(&m), before);
}

#[test]
fn a_long_step_within_the_limit_computes_every_instant() {
    // 1000 samples in one step give the same lambda as 1000 steps of one sample each (the
    // inputs are constant): no instant is skipped.
    let samples = 1000;
    let mut long = initialized(0.1);
    step(&mut long, 0.0, samples as f64 * 0.1).unwrap();
    let mut short = initialized(0.1);
    for k in 0..samples {
        step(&mut short, k as f64 * 0.1, 0.1).unwrap();
    }
    let lambda = |m: &SmrcController| m.get_real(LAMBDA).unwrap();
    assert!(lambda(&short) > 0.0, "the path parameter moved");
    assert_eq!(lambda(&long), lambda(&short));
}

//! The bound on the work of one fmi2DoStep (`docs/plant.md`, "Integration"): at most
//! `MAX_SUB_STEPS_PER_STEP` internal RK4 sub-steps, declared to the export layer through
//! `FmuModel::step_limit` and checked by the vehicle itself before any work.

use ciscrea_auv_fmu::CiscreaAuv;
use ciscrea_auv_fmu::variables::{FIRST_COMMAND, FIRST_PARAMETER, FIRST_POSE};
use ciscrea_physics::PARAMS;
use ciscrea_physics::params::MAX_SUB_STEPS_PER_STEP;
use fmu_model::{FmuModel, InstantiationContext, Log, StepRequest, ValueReference};

struct NullLog;

impl Log for NullLog {
    fn info(&mut self, _category: &str, _message: &str) {}
    fn warning(&mut self, _category: &str, _message: &str) {}
    fn enabled(&self, _category: &str) -> bool {
        false
    }
}

fn internal_step_vr() -> ValueReference {
    let index = PARAMS
        .iter()
        .position(|p| p.name == "internal_step")
        .expect("internal_step is a parameter");
    FIRST_PARAMETER + index as ValueReference
}

/// A plant with internal step `internal_step_s`, initialized, thrusters commanded.
fn initialized(internal_step_s: f64) -> CiscreaAuv {
    let mut m = CiscreaAuv::instantiate(&InstantiationContext {
        instance_name: "limit".into(),
        resource_dir: None,
    })
    .unwrap();
    m.set_real(internal_step_vr(), internal_step_s).unwrap();
    for i in 0..6 {
        m.set_real(FIRST_COMMAND + i, 0.6).unwrap();
    }
    m.exit_initialization(&mut NullLog).unwrap();
    m
}

fn step(m: &mut CiscreaAuv, time: f64, size: f64) -> fmu_model::ModelResult<()> {
    let request = StepRequest {
        time,
        step_size: size,
        step_index: 0,
    };
    m.do_step(&request, &mut NullLog).map(|_| ())
}

/// The pose outputs eta and nu.
fn outputs(m: &CiscreaAuv) -> Vec<f64> {
    (FIRST_POSE..FIRST_POSE + 12)
        .map(|vr| m.get_real(vr).unwrap())
        .collect()
}

#[test]
fn the_limit_is_the_maximum_sub_steps_times_the_internal_step() {
    for internal_step_s in [0.01, 0.001, 0.05] {
        let m = initialized(internal_step_s);
        let limit = m.step_limit().expect("the plant declares a step limit");
        assert_eq!(limit.unit_s, internal_step_s);
        assert_eq!(limit.max_units, MAX_SUB_STEPS_PER_STEP);
        assert_eq!(limit.unit_parameter, "internal_step");
        // 10^6 sub-steps: 10^4 s at the default 0.01 s.
        let expected = 1e6 * internal_step_s;
        assert!((limit.max_step_size_s() - expected).abs() <= 1e-9 * expected);
        assert!(!limit.allows(1e9) && !limit.allows(1e300));
        // What the layer lets through, the vehicle accepts (its own check is not stricter).
        assert!(limit.allows(m.vehicle().max_step_s()));
    }
}

#[test]
fn a_huge_step_is_refused_at_once_and_changes_nothing() {
    let mut m = initialized(0.01);
    step(&mut m, 0.0, 0.1).unwrap();
    let before = outputs(&m);
    for size in [1e9, 1e300] {
        let started = std::time::Instant::now();
        let error = step(&mut m, 0.1, size).unwrap_err();
        // 1e11 sub-steps would take hours; a refusal takes microseconds.
        assert!(started.elapsed().as_secs_f64() < 1.0);
        assert!(error.message.contains("internal_step"), "{}", error.message);
        assert!(error.message.contains("1000000"), "{}", error.message);
        assert_eq!(
            outputs(&m),
            before,
            "a refused step of {size} s changed the outputs"
        );
    }
    // Still usable: the next step continues from the same state as an unrefused twin.
    let mut reference = initialized(0.01);
    step(&mut reference, 0.0, 0.1).unwrap();
    step(&mut reference, 0.1, 0.1).unwrap();
    step(&mut m, 0.1, 0.1).unwrap();
    assert_eq!(outputs(&m), outputs(&reference));
    assert_ne!(outputs(&m), before);
}

//! The result the project must reproduce (`shared/design/smrc.md`), in the pure-Rust closed
//! loop: this crate's controller and the physics crate's vehicle at its default parameters
//! (thruster lag 0.1 s, dead zone 0.05), sampled at 10 Hz with the commands held.

use ciscrea_physics::VehicleParams;
use smrc_control::ControllerParams;
use smrc_control::mission::{Bisection, Metrics, bisect_fixed_speed};
use smrc_control::path::load_path;
use smrc_control::sim::{run_fixed_speed, run_mission};

/// SMRC runs are given this long, s.
const SMRC_TIME_LIMIT_S: f64 = 300.0;

struct Strategies {
    t1: f64,
    fixed_fast: Metrics,
    smrc: Metrics,
}

fn strategies(path_name: &str, e_max_m: f64) -> Strategies {
    let path = load_path(path_name, None).unwrap();
    let vehicle = VehicleParams::default();
    let mut params = ControllerParams::default();
    params.smrc.e_max_m = e_max_m;
    let speed_nominal = params.smrc.speed_nominal_m_s;
    let search = Bisection {
        lower_m_s: 0.1,
        upper_m_s: speed_nominal,
        tolerance_m_s: 0.005,
        e_max_m,
    };
    let best = bisect_fixed_speed(&search, |v| {
        run_fixed_speed(
            &params,
            &path,
            &vehicle,
            v,
            2.0 * path.length_m() / v + 60.0,
        )
    })
    .unwrap();
    assert!(best.metrics.max_tracking_error_m <= e_max_m);
    let fixed_fast =
        run_fixed_speed(&params, &path, &vehicle, speed_nominal, SMRC_TIME_LIMIT_S).unwrap();
    let smrc = run_mission(&params, &path, &vehicle, SMRC_TIME_LIMIT_S, false)
        .unwrap()
        .metrics;
    Strategies {
        t1: best.metrics.completion_time_s.unwrap(),
        fixed_fast,
        smrc,
    }
}

fn check_result(path_name: &str, e_max_m: f64) {
    let s = strategies(path_name, e_max_m);
    let t2 = s
        .fixed_fast
        .completion_time_s
        .expect("fixed fast completes");
    let t3 = s.smrc.completion_time_s.expect("SMRC completes");
    let context = format!(
        "{path_name}, e_max {e_max_m}: T1 {:.1} s, T2 {t2:.1} s (max error {:.3} m), T3 {t3:.1} s (max error {:.3} m)",
        s.t1, s.fixed_fast.max_tracking_error_m, s.smrc.max_tracking_error_m
    );
    assert!(t3 <= 0.85 * s.t1, "SMRC not 15 % faster: {context}");
    assert!(
        s.smrc.max_tracking_error_m <= 1.1 * e_max_m,
        "SMRC broke the bound: {context}"
    );
    assert!(
        s.fixed_fast.max_tracking_error_m > e_max_m,
        "fast fixed speed kept the bound: {context}"
    );
    assert!(
        t3 >= t2,
        "SMRC faster than the unconstrained fixed speed: {context}"
    );
}

#[test]
fn benchmark_smrc_beats_best_fixed_speed_at_quarter_metre() {
    check_result("benchmark", 0.25);
}

#[test]
fn benchmark_smrc_beats_best_fixed_speed_at_tighter_bound() {
    check_result("benchmark", 0.15);
}

#[test]
fn lawnmower_smrc_beats_best_fixed_speed() {
    check_result("lawnmower", 0.25);
}

#[test]
fn below_its_threshold_smrc_is_the_fixed_speed_run() {
    // At 0.3 m/s the benchmark's error stays far below 0.25 m (the best safe fixed speed is
    // about 0.5 m/s), so sigma never turns negative: SMRC must change nothing, sample for sample.
    let path = load_path("benchmark", None).unwrap();
    let vehicle = VehicleParams::default();
    let mut smrc = ControllerParams::default();
    smrc.smrc.speed_nominal_m_s = 0.3;
    let mut fixed = smrc;
    fixed.smrc.enabled = false;
    let a = run_mission(&smrc, &path, &vehicle, SMRC_TIME_LIMIT_S, true).unwrap();
    let b = run_mission(&fixed, &path, &vehicle, SMRC_TIME_LIMIT_S, true).unwrap();
    assert!(a.metrics.completion_time_s.is_some());
    assert!(
        a.trace
            .iter()
            .all(|p| !p.output.smrc_active && p.output.sigma_m > 0.0)
    );
    assert_eq!(a.trace, b.trace);
    assert_eq!(a.metrics, b.metrics);
}

#[test]
fn overshoot_of_the_bound_shrinks_with_the_sample_period() {
    // The square's sharp corners make the error jump faster than the conditioning loop can
    // react in one sample: the overshoot is the visible part of the chattering.
    let path = load_path("square", None).unwrap();
    let vehicle = VehicleParams::default();
    let overshoot = |period_s: f64| {
        let params = ControllerParams {
            sample_period_s: period_s,
            ..Default::default()
        };
        let m = run_mission(&params, &path, &vehicle, SMRC_TIME_LIMIT_S, false)
            .unwrap()
            .metrics;
        assert!(m.completion_time_s.is_some());
        (m.max_tracking_error_m - params.smrc.e_max_m).max(0.0)
    };
    let (slow, medium, fast) = (overshoot(0.1), overshoot(0.05), overshoot(0.02));
    assert!(slow > 0.0, "no overshoot to shrink");
    assert!(medium < slow && fast < medium, "{slow} {medium} {fast}");
}

#[test]
fn smrc_keeps_the_reference_moving_and_ends_at_the_path_end() {
    let path = load_path("benchmark", None).unwrap();
    let run = run_mission(
        &ControllerParams::default(),
        &path,
        &VehicleParams::default(),
        SMRC_TIME_LIMIT_S,
        true,
    )
    .unwrap();
    let last = run.trace.last().unwrap();
    assert!(last.output.path_complete);
    assert_eq!(last.output.lambda_m, path.length_m());
    assert!((last.position_m - path.end_m()).norm() <= 0.25);
    // lambda never decreases, lambda_dot never negative nor above speed_nominal.
    for pair in run.trace.windows(2) {
        assert!(pair[1].output.lambda_m >= pair[0].output.lambda_m);
        assert!((0.0..=1.0).contains(&pair[1].output.lambda_dot_m_s));
    }
    // Commands stay in [-1, 1].
    assert!(
        run.trace
            .iter()
            .all(|p| p.output.thruster_cmd.iter().all(|u| u.abs() <= 1.0))
    );
}

//! The controller's behaviour in the closed loop of the two FMUs of dist/ (SmrcController,
//! CiscreaAuv), flown through the `mission` crate: below its threshold SMRC is the fixed
//! speed run sample for sample; the overshoot of the bound shrinks with the sample period;
//! the reference only moves forward and ends at the path's end. Needs dist/ (scripts/dist).

use ciscrea_contract::{POSE, THRUSTER_CMD, THRUSTER_COUNT};
use cosim_master::conformance::{CONTROLLER, PLANT};
use cosim_master::{SimulationResult, VariablePath};
use mission::flight::controller;
use mission::{Fmus, LoopOptions, Mission, MissionLoop, Strategy, TimeLimit};
use smrc_control::params::{DEFAULT_E_MAX_M, DEFAULT_SPEED_NOMINAL_M_S};

/// Every run may take twice the reference's time plus half a minute: none needs it.
const TIME_LIMIT: TimeLimit = TimeLimit { factor: 2.0, margin_s: 30.0 };
/// A fixed speed far below the benchmark's safe one (0.536 m/s at e_max = 0.25 m, the
/// paper table of README.md), m/s.
const SLOW_M_S: f64 = 0.3;
/// The controller outputs these tests read besides the metrics' (SmrcController's names).
const LAMBDA: &str = "lambda";
const LAMBDA_DOT: &str = "lambda_dot";
const SIGMA: &str = "sigma";
const SAMPLE_PERIOD: &str = "sample_period";
/// k_e of the curvature preview (docs/smrc.md, "Where ours differs"); 0 turns it off.
const PREVIEW: &str = "preview_error_fraction";
/// SMRC's max error may exceed e_max by this factor (the evaluation family's target,
/// docs/smrc.md "Evaluation").
const ERROR_FACTOR: f64 = 1.05;

/// Turns the curvature preview off for the following flights: the tests of the switching
/// alone.
fn without_preview(flights: &mut MissionLoop) {
    let preview = flights.session().variable(&controller_path(PREVIEW)).unwrap();
    flights.session_mut().set(preview, 0.0).unwrap();
}

fn controller_path(name: &str) -> VariablePath {
    VariablePath::new(CONTROLLER, name)
}

fn column(result: &SimulationResult, instance: &str, name: &str) -> Vec<f64> {
    let path = VariablePath::new(instance, name).to_string();
    result.column(&path).unwrap_or_else(|| panic!("{path} is recorded"))
}

/// A loop on `path` recording the pose, lambda, lambda_dot and sigma too.
fn flights(path: &str) -> MissionLoop {
    flights_within(path, DEFAULT_E_MAX_M)
}

/// [`flights`] with the bound `e_max_m`.
fn flights_within(path: &str, e_max_m: f64) -> MissionLoop {
    let fmus = Fmus::load(&mission::flight::dist_dir()).unwrap_or_else(|e| panic!("{e}"));
    let mission = Mission::new(path, e_max_m, TIME_LIMIT).unwrap();
    let mut record: Vec<VariablePath> =
        POSE.iter().map(|s| VariablePath::new(PLANT, s.name)).collect();
    record.extend([LAMBDA, LAMBDA_DOT, SIGMA].map(controller_path));
    let options = LoopOptions { record, ..LoopOptions::default() };
    MissionLoop::new(&fmus, mission, &options).unwrap()
}

#[test]
fn a_reused_loop_flies_exactly_like_fresh_instances_flight_after_flight() {
    // One pair of instances for every flight (fmi2Reset between them), against a new pair
    // per flight: the recorded rows must be equal bit for bit, whatever came before.
    let flights_in_order = [
        (Strategy::Smrc, DEFAULT_SPEED_NOMINAL_M_S),
        (Strategy::FixedSafe, 0.5),
        (Strategy::FixedFast, DEFAULT_SPEED_NOMINAL_M_S),
        (Strategy::Smrc, 0.8),
    ];
    let mut reused = flights("benchmark");
    for (n, (strategy, speed)) in flights_in_order.into_iter().enumerate() {
        let (metrics, result) = reused.fly_recorded(strategy, speed).unwrap();
        let (fresh_metrics, fresh) = flights("benchmark").fly_recorded(strategy, speed).unwrap();
        assert!(metrics.completion_time_s.is_some(), "flight {n}");
        assert_eq!(result, fresh, "flight {n}: {strategy:?} at {speed} m/s");
        assert_eq!(metrics, fresh_metrics, "flight {n}");
    }
}

#[test]
fn below_its_threshold_smrc_is_the_fixed_speed_run() {
    // Slow enough that the tracking error stays far from e_max: sigma never turns negative,
    // so the switching never starts and SMRC must change nothing, sample for sample. (The
    // preview, a feed-forward, would still brake the reference before the path's end.)
    let mut flights = flights("benchmark");
    without_preview(&mut flights);
    let (smrc_metrics, smrc) = flights.fly_recorded(Strategy::Smrc, SLOW_M_S).unwrap();
    let (fixed_metrics, fixed) = flights.fly_recorded(Strategy::FixedSafe, SLOW_M_S).unwrap();
    assert!(smrc_metrics.completion_time_s.is_some());
    assert!(column(&smrc, CONTROLLER, SIGMA).iter().all(|s| *s > 0.0));
    assert!(column(&smrc, CONTROLLER, controller::SMRC_ACTIVE).iter().all(|a| *a == 0.0));
    assert_eq!(smrc, fixed);
    assert_eq!(smrc_metrics, fixed_metrics);
}

#[test]
fn overshoot_of_the_bound_shrinks_with_the_sample_period() {
    // The square's sharp corners make the error jump faster than the conditioning loop can
    // react in one sample: the overshoot is the visible part of the chattering, and a faster
    // controller sees the jump sooner. Without the preview, which stops the reference at
    // each sharp corner (smrc_keeps_the_bound_on_sharp_corners_with_the_preview).
    let mut flights = flights("square");
    without_preview(&mut flights);
    let period = flights.session().variable(&controller_path(SAMPLE_PERIOD)).unwrap();
    let mut overshoot = |period_s: f64| {
        flights.session_mut().set(period, period_s).unwrap();
        let m = flights.fly(Strategy::Smrc, DEFAULT_SPEED_NOMINAL_M_S).unwrap();
        assert!(m.completion_time_s.is_some(), "T_s = {period_s} s");
        (m.max_tracking_error_m - DEFAULT_E_MAX_M).max(0.0)
    };
    let (slow, medium, fast) = (overshoot(0.1), overshoot(0.05), overshoot(0.02));
    assert!(slow > 0.0, "no overshoot to shrink");
    assert!(medium < slow && fast < medium, "{slow} {medium} {fast}");
}

#[test]
fn smrc_keeps_the_bound_on_sharp_corners_with_the_preview() {
    // The preview's speed limit is 0 at a sharp corner's vertex: the reference stops there
    // and the error cannot jump, where the switching alone overshot by 74 % (docs/smrc.md).
    let m = flights("square").fly(Strategy::Smrc, DEFAULT_SPEED_NOMINAL_M_S).unwrap();
    assert!(m.completion_time_s.is_some());
    assert!(m.max_tracking_error_m <= ERROR_FACTOR * DEFAULT_E_MAX_M, "{m:?}");
}

#[test]
fn smrc_keeps_the_reference_moving_and_ends_at_the_path_end() {
    let mut flights = flights("benchmark");
    let (metrics, result) =
        flights.fly_recorded(Strategy::Smrc, DEFAULT_SPEED_NOMINAL_M_S).unwrap();
    assert!(metrics.completion_time_s.is_some());
    let complete = column(&result, CONTROLLER, controller::PATH_COMPLETE);
    assert_eq!(complete.last(), Some(&1.0), "the run stops at path_complete");
    // The geometry of the path, from the controller library's own parser.
    let path = smrc_control::path::load_path("benchmark", None).unwrap();
    let lambda = column(&result, CONTROLLER, LAMBDA);
    assert_eq!(lambda.last(), Some(&path.length_m()));
    // The last row's outputs are the sample taken at the row before: the vehicle is within
    // e_max of the end there.
    let at_sample = result.rows() - 2;
    let position: Vec<f64> =
        POSE[..3].iter().map(|s| column(&result, PLANT, s.name)[at_sample]).collect();
    let end = path.end_m();
    let distance = ((position[0] - end.x).powi(2)
        + (position[1] - end.y).powi(2)
        + (position[2] - end.z).powi(2))
    .sqrt();
    assert!(distance <= DEFAULT_E_MAX_M, "{distance} m from the end");
    // lambda never decreases; lambda_dot is never negative nor above speed_nominal.
    assert!(lambda.windows(2).all(|pair| pair[1] >= pair[0]));
    let lambda_dot = column(&result, CONTROLLER, LAMBDA_DOT);
    assert!(lambda_dot.iter().all(|v| (0.0..=DEFAULT_SPEED_NOMINAL_M_S).contains(v)));
    // Commands stay in the contract's range.
    let (low, high) = THRUSTER_CMD.range.unwrap();
    for i in 0..THRUSTER_COUNT {
        let commands = column(&result, CONTROLLER, &THRUSTER_CMD.name(i).to_string());
        assert!(commands.iter().all(|u| (low..=high).contains(u)));
    }
}

#[test]
fn the_preview_takes_the_dive_turns_at_the_speed_its_thrust_share_plans_for() {
    // The dive's two turns (radius 0.5 m, 26.6 degrees, in the vertical plane) at e_max =
    // 0.4 m on the nominal plant: the error bound is far, so in each turn the reference
    // slows to the preview's limit sqrt(a r) with a = k_u F_h / m_eff (docs/smrc.md, "Where
    // ours differs"), and it reaches the path's end at v_end = sqrt(2 a delta), delta =
    // (1 - k_e) e_max, braking at a on the way there. F_h = 4 T_max cos 45 deg, the
    // layout's surge force at full thrust (docs/plant.md); m_eff = m + the added sway mass.
    // k_u through the FMU parameter, k_e its default.
    let e_max_m = 0.4;
    let (radius_m, turn_rad) = (0.5, 1.5f64.atan2(3.0));
    let tangent_m = radius_m * (turn_rad / 2.0).tan();
    let arc_m = radius_m * turn_rad;
    let first = 4.0 - tangent_m;
    let second = first + arc_m + 3.0f64.hypot(1.5) - 2.0 * tangent_m;
    let vehicle = ciscrea_physics::VehicleParams::default();
    let surge_force_n = 4.0 * vehicle.thrust_max_n * std::f64::consts::FRAC_PI_4.cos();
    let effective_mass_kg = vehicle.mass_kg + vehicle.added_mass[0].max(vehicle.added_mass[1]);
    let overshoot_m = (1.0 - smrc_control::params::tuned::PREVIEW_ERROR_FRACTION) * e_max_m;
    let mut flights = flights_within("dive", e_max_m);
    let k_u = flights.session().variable(&controller_path("preview_thrust_fraction")).unwrap();
    let mut completion_s = Vec::new();
    for thrust_share in [0.25, 0.5] {
        flights.session_mut().set(k_u, thrust_share).unwrap();
        let (metrics, result) =
            flights.fly_recorded(Strategy::Smrc, DEFAULT_SPEED_NOMINAL_M_S).unwrap();
        let a_m_s2 = thrust_share * surge_force_n / effective_mass_kg;
        let limit_m_s = (a_m_s2 * radius_m).sqrt();
        let (lambda, lambda_dot) =
            (column(&result, CONTROLLER, LAMBDA), column(&result, CONTROLLER, LAMBDA_DOT));
        for start in [first, second] {
            let slowest = lambda
                .iter()
                .zip(&lambda_dot)
                .filter(|(l, _)| (start..=start + arc_m).contains(*l))
                .map(|(_, v)| *v)
                .fold(f64::INFINITY, f64::min);
            assert!(
                (slowest - limit_m_s).abs() < 1e-3,
                "k_u {thrust_share}, turn at {start:.3} m: slowest {slowest} m/s, limit {limit_m_s} m/s"
            );
        }
        // The last sample before the end: lambda_dot is the braking profile's value at the
        // previous sample's lambda, sqrt(v_end^2 + 2 a (L - lambda)), not 0.
        let length_m = *lambda.last().unwrap();
        let samples: Vec<(f64, f64)> =
            lambda.iter().copied().zip(lambda_dot.iter().copied()).collect();
        let last = samples.iter().rposition(|(l, _)| *l < length_m).unwrap();
        let previous = samples[..last].iter().rposition(|s| *s != samples[last]).unwrap();
        let end_speed_sq = 2.0 * a_m_s2 * overshoot_m;
        let profile_m_s = (end_speed_sq + 2.0 * a_m_s2 * (length_m - samples[previous].0)).sqrt();
        let arrival_m_s = samples[last].1;
        assert!(
            (arrival_m_s - profile_m_s).abs() < 1e-3 && arrival_m_s >= end_speed_sq.sqrt(),
            "k_u {thrust_share}: arrives at {arrival_m_s} m/s, profile {profile_m_s} m/s, v_end {} m/s",
            end_speed_sq.sqrt()
        );
        assert!(metrics.max_tracking_error_m <= e_max_m, "{metrics:?}");
        completion_s.push(metrics.completion_time_s.expect("the dive completes"));
    }
    assert!(
        completion_s[0] > completion_s[1],
        "planning with less thrust is slower: {completion_s:?}"
    );
}

#[test]
fn past_the_end_the_vehicle_stops_within_the_bound() {
    // The preview lets the reference reach the end at v_end (above), so the vehicle runs on
    // past it as it stops. Flown beyond completion (no stop condition) to the flight's time
    // limit, twice the reference's time plus 30 s: the error after completion stays within
    // e_max, on the dive and the benchmark, at the tightest and loosest bounds of the
    // evaluation family.
    for (path, e_max_m) in [("dive", 0.1), ("dive", 0.4), ("benchmark", 0.1), ("benchmark", 0.4)] {
        let fmus = Fmus::load(&mission::flight::dist_dir()).unwrap_or_else(|e| panic!("{e}"));
        let mission = Mission::new(path, e_max_m, TIME_LIMIT).unwrap();
        let options = LoopOptions { stop_at_completion: false, ..LoopOptions::default() };
        let mut flights = MissionLoop::new(&fmus, mission, &options).unwrap();
        let (_, result) = flights.fly_recorded(Strategy::Smrc, DEFAULT_SPEED_NOMINAL_M_S).unwrap();
        let complete = column(&result, CONTROLLER, controller::PATH_COMPLETE);
        let error = column(&result, CONTROLLER, controller::TRACKING_ERROR);
        let done = complete.iter().position(|c| *c != 0.0).expect("the path completes");
        let after = error[done..].iter().copied().fold(0.0, f64::max);
        assert!(after <= e_max_m, "{path} at e_max {e_max_m} m: {after} m after completion");
        assert!(error.len() - done > 1000, "{path}: flown on after completion");
    }
}

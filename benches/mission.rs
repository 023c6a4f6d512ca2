//! The benchmark mission (`docs/performance.md`): the two FMUs of `dist/` (SmrcController,
//! CiscreaAuv) on the benchmark path with SMRC on, run by the Rust co-simulation master
//! (`cosim_master::CoSimulation`, Gauss-Seidel, its default communication step: the smallest
//! DefaultExperiment step, 0.01 s) for [`SIMULATED_S`] of simulated time (the path completes
//! at about 39 s; the vehicle then holds the end point). As in every run of the master, the
//! controller, which declares itself sampled, is stepped at its sample period T_s
//! (docs/master.md, "Member steps"): the same values to the bit as stepping it every 10 ms
//! (`main` checks it), without the nine calls in ten that change nothing.
//!
//! - `mission_master`: simulated time / wall time, the real-time factor.
//! - `mission_master_vs_native`: the same mission's wall time against the same controller
//!   and vehicle stepped natively in Rust (target: at most [`MASTER_VS_NATIVE_TARGET`]) (`smrc_control::Controller`,
//!   `ciscrea_physics::Vehicle`, no FMI; [`native_mission`], kept here as the baseline
//!   only): the cost of the FMUs and the master.
//!
//! - `mission_master_vs_native_single_rate` (information, no target): the same with the
//!   controller stepped every 10 ms too (`member_step` of 10 ms), as a master that does not
//!   read the controller's sampling annotation does.
//! - `mission_master_vs_native_at_ts` and `mission_master_vs_native_same_grid` (information,
//!   no target): where `mission_master_vs_native` comes from. The first runs the master at the
//!   controller's sample period T_s, so that it exchanges values as often as the native loop
//!   (1,000 times); the second compares the master at its default step with a native loop
//!   that also exchanges at that step ([`native_mission_on_grid`]: the vehicle stepped and its
//!   pose read every 10 ms, the controller sampled every T_s). Each pair computes the same
//!   numbers: `main` checks that the two maximum tracking errors are the same to the bit
//!   before timing them.
//!
//! Run with `cargo bench --bench mission` (or `scripts/bench`). With `--profile` it runs
//! one mission of each kind, untimed, in [`profile_master`] and [`profile_native`], for
//! `valgrind --tool=callgrind` (docs/performance.md, "Profiling the FMUs"): instruction counts
//! are repeatable where wall time is not.

mod harness;

use std::hint::black_box;

use ciscrea_physics::{Vehicle, VehicleParams};
use cosim_master::{
    CoSimulation, LogOptions, LogStatus, Recording, SimulationResult, VariablePath,
};
use harness::{Figure, Target, interleaved};
use nalgebra::Vector3;
use smrc_control::path::{BENCHMARK, load_path};
use smrc_control::{Controller, ControllerParams, Measurement};

/// Simulated time of the mission, s ("about 100 s" in the issue).
pub const SIMULATED_S: f64 = 100.0;
/// Rounds of the interleaved comparison (each a whole mission of each kind).
const MISSION_ROUNDS: usize = 15;
/// The real-time factor's target.
const REAL_TIME_TARGET: f64 = 5000.0;
/// The target of the mission through the FMUs and the master against the same controller and
/// vehicle stepped natively (issue 14: "within 1.5x of native, on the same run").
const MASTER_VS_NATIVE_TARGET: f64 = 1.5;

/// The benchmark mission through the master at `step_s` (default: its default step), the
/// controller stepped at every communication step if `every_step` (else at its samples, the
/// master's default for a sampled FMU).
fn master_setup(step_s: Option<f64>, every_step: bool) -> CoSimulation {
    let mut sim = CoSimulation::new();
    sim.add("controller", harness::load_fmu("SmrcController")).unwrap();
    sim.add("plant", harness::load_fmu("CiscreaAuv")).unwrap();
    sim.connect_by_name()
        .set_assignment(&format!("controller.path={}", BENCHMARK.name))
        .unwrap()
        .set_assignment("controller.smrc_enabled=true")
        .unwrap()
        .stop_time(SIMULATED_S)
        .record(Recording::Selected(vec![
            VariablePath::parse("controller.tracking_error").unwrap(),
        ]))
        .log_options(LogOptions { echo_from: Some(LogStatus::Error), debug_logging: false });
    if let Some(step_s) = step_s {
        sim.step_size(step_s);
    }
    if every_step {
        let step_s = sim.effective_step();
        sim.member_step("controller", step_s);
    }
    sim
}

/// The largest recorded `controller.tracking_error` of a mission through the master.
fn max_error(result: &SimulationResult) -> f64 {
    let column = result.column("controller.tracking_error").expect("recorded");
    column.into_iter().fold(0.0, f64::max)
}

/// The measurement the plant FMU's outputs give (the controller FMU's 12 inputs), read
/// natively from the vehicle.
fn measure(vehicle: &Vehicle) -> Measurement {
    let (eta, nu) = (vehicle.eta(), vehicle.nu());
    Measurement {
        position_m: Vector3::new(eta[0], eta[1], eta[2]),
        attitude_rad: Vector3::new(eta[3], eta[4], eta[5]),
        linear_velocity_m_s: Vector3::new(nu[0], nu[1], nu[2]),
        angular_velocity_rad_s: Vector3::new(nu[3], nu[4], nu[5]),
    }
}

/// The benchmark's baseline, and the workspace's only closed loop without FMI: the same
/// mission with the controller and vehicle stepped natively at T_s with the commands held
/// (the plant integrates T_s in internal steps of 0.01 s, as the FMU does over ten steps of
/// 0.01 s). Every other closed loop goes through the FMUs (the `mission` crate).
fn native_mission() -> f64 {
    native_mission_on_grid(ControllerParams::default().sample_period_s)
}

/// The same mission natively on a communication grid of `step_s` (a divisor of T_s): the
/// vehicle stepped `step_s` at a time and its pose read after every step, as the master
/// reads the plant's outputs; the controller sampled at every T_s (the controller FMU
/// computes only at its samples and holds its outputs in between). At `step_s` = T_s it is
/// [`native_mission`].
fn native_mission_on_grid(step_s: f64) -> f64 {
    let params = ControllerParams::default();
    let path = load_path(BENCHMARK.name, None).unwrap();
    let mut controller = Controller::new(params, path).unwrap();
    let mut vehicle = Vehicle::new(VehicleParams::default()).unwrap();
    let per_sample = (params.sample_period_s / step_s).round() as u64;
    let steps = (SIMULATED_S / step_s).round() as u64;
    let mut measurement = measure(&vehicle);
    let mut max_error: f64 = 0.0;
    for k in 0..steps {
        if k % per_sample == 0 {
            let output = controller.step(&measurement);
            max_error = max_error.max(output.tracking_error_m);
            vehicle.set_commands(output.thruster_cmd);
        }
        vehicle.step(step_s).unwrap();
        measurement = black_box(measure(&vehicle));
    }
    max_error
}

/// One mission through the FMUs and the master (the subject), for the profile.
#[inline(never)]
fn profile_master(sim: &CoSimulation) {
    black_box(sim.run().unwrap());
}

/// One native mission (the baseline), for the profile.
#[inline(never)]
fn profile_native() {
    black_box(native_mission());
}

fn main() {
    let sim = master_setup(None, false);
    let mut session = sim.session().expect("the FMUs instantiate");
    let result = session.run().expect("the mission runs");
    let per_sample = (ControllerParams::default().sample_period_s / sim.effective_step()).round();
    assert_eq!(
        session.member_every(),
        [per_sample as u64, 1],
        "the controller is stepped at its samples, the plant at every step"
    );
    let last_time = result.row(result.rows() - 1)[0];
    assert!(
        (last_time - SIMULATED_S).abs() < 1e-6,
        "the mission simulates {SIMULATED_S} s (ended at {last_time} s)"
    );
    if std::env::args().any(|a| a == "--profile") {
        profile_master(&sim);
        profile_native();
        return;
    }
    let comparison = interleaved(
        MISSION_ROUNDS,
        || {
            black_box(sim.run().unwrap());
        },
        || {
            black_box(native_mission());
        },
    );
    let wall_s = comparison.subject_ns * 1e-9;
    Figure {
        key: "mission_master",
        subject: format!(
            "benchmark mission, both FMUs, Rust master, step {} s (the controller every {} s), \
             {SIMULATED_S} s simulated",
            sim.effective_step(),
            ControllerParams::default().sample_period_s
        ),
        subject_value: wall_s * 1e3,
        subject_unit: "ms wall",
        baseline: "real time".to_string(),
        baseline_value: SIMULATED_S * 1e3,
        baseline_unit: "ms simulated",
        figure: SIMULATED_S / wall_s,
        figure_unit: "x real time",
        target: Target::AtLeast(REAL_TIME_TARGET),
    }
    .report();
    let master_vs_native = comparison.ratio;
    Figure {
        key: "mission_master_vs_native",
        subject: "the same mission through the FMUs and the master".to_string(),
        subject_value: wall_s * 1e3,
        subject_unit: "ms",
        baseline: "controller and vehicle stepped natively in Rust".to_string(),
        baseline_value: comparison.baseline_ns * 1e-6,
        baseline_unit: "ms",
        figure: comparison.ratio,
        figure_unit: "x",
        target: Target::AtMost(MASTER_VS_NATIVE_TARGET),
    }
    .report();
    single_rate(&result);
    decomposition(&sim, &result, master_vs_native);
}

/// `mission_master_vs_native_single_rate`: the mission with the controller stepped at every
/// communication step, checked to compute the same maximum error to the bit first.
fn single_rate(result: &SimulationResult) {
    let single = master_setup(None, true);
    let (every_step, at_ts) = (max_error(&single.run().unwrap()), max_error(result));
    assert_eq!(
        every_step.to_bits(),
        at_ts.to_bits(),
        "the controller stepped every {} s computes what it does stepped every T_s ({every_step} \
         m against {at_ts} m)",
        single.effective_step()
    );
    info_figure(
        "mission_master_vs_native_single_rate",
        format!(
            "the mission through the FMUs and the master, the controller stepped every {} s too",
            single.effective_step()
        ),
        "the native mission (as in mission_master_vs_native)".to_string(),
        || {
            black_box(single.run().unwrap());
        },
        || {
            black_box(native_mission());
        },
    );
}

/// The two information figures of the module doc: the same computation on both sides of
/// each, checked to the bit first.
fn decomposition(sim: &CoSimulation, result: &SimulationResult, master_vs_native: f64) {
    let sample_period_s = ControllerParams::default().sample_period_s;
    let at_ts = master_setup(Some(sample_period_s), false);
    let step_s = sim.effective_step();
    let (master_ts, native) = (max_error(&at_ts.run().unwrap()), native_mission());
    assert_eq!(
        master_ts.to_bits(),
        native.to_bits(),
        "the master at T_s computes the native mission ({master_ts} m against {native} m)"
    );
    let (master, grid) = (max_error(result), native_mission_on_grid(step_s));
    assert_eq!(
        master.to_bits(),
        grid.to_bits(),
        "the master at {step_s} s computes the native mission on that grid ({master} m \
         against {grid} m)"
    );
    info_figure(
        "mission_master_vs_native_at_ts",
        format!("the mission through the FMUs and the master at step T_s = {sample_period_s} s"),
        "the native mission (as in mission_master_vs_native)".to_string(),
        || {
            black_box(at_ts.run().unwrap());
        },
        || {
            black_box(native_mission());
        },
    );
    let grid_comparison = info_figure(
        "mission_master_vs_native_same_grid",
        format!("the mission through the FMUs and the master at step {step_s} s"),
        format!(
            "the native mission exchanging every {step_s} s (vehicle stepped and read every {step_s} s)"
        ),
        || {
            black_box(sim.run().unwrap());
        },
        || {
            black_box(native_mission_on_grid(step_s));
        },
    );
    println!(
        "mission_master_vs_native {master_vs_native:.3} x = (master at {step_s} s / native on \
         that grid) {:.3} x * (native on that grid / native at T_s) about {:.3} x",
        grid_comparison.ratio,
        master_vs_native / grid_comparison.ratio
    );
}

/// `subject` against `baseline`, whole missions interleaved, reported as an information
/// figure in ms; the comparison is returned.
fn info_figure(
    key: &'static str,
    subject: String,
    baseline: String,
    run_subject: impl FnMut(),
    run_baseline: impl FnMut(),
) -> harness::Comparison {
    let comparison = interleaved(MISSION_ROUNDS, run_subject, run_baseline);
    Figure {
        key,
        subject,
        subject_value: comparison.subject_ns * 1e-6,
        subject_unit: "ms",
        baseline,
        baseline_value: comparison.baseline_ns * 1e-6,
        baseline_unit: "ms",
        figure: comparison.ratio,
        figure_unit: "x",
        target: Target::None,
    }
    .report();
    comparison
}

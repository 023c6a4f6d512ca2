//! A pure-Rust closed loop: this crate's controller and the physics crate's [`Vehicle`],
//! sampled at T_s with the commands held between samples (zero-order hold), as the FMUs run
//! under the co-simulation master (controller first, then plant, over the same interval).
//! Used by the closed-loop tests and the tuning example.

use ciscrea_physics::{StepError, Vehicle, VehicleParams};
use nalgebra::{Vector3, Vector6};

use crate::controller::{Controller, ControllerError, ControllerOutput};
use crate::mission::{Metrics, MetricsRecorder, SampleRecord};
use crate::params::ControllerParams;
use crate::path::Path;
use crate::tracking::Measurement;

/// Why a run failed.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error(transparent)]
    Controller(#[from] ControllerError),
    #[error("vehicle parameters: {0}")]
    Vehicle(String),
    #[error("vehicle step at t = {time_s} s: {error}")]
    Step { time_s: f64, error: StepError },
}

/// One sample of a recorded run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TracePoint {
    pub time_s: f64,
    pub position_m: Vector3<f64>,
    pub output: ControllerOutput,
}

/// What a run gives.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    pub metrics: Metrics,
    /// Every sample, if asked for.
    pub trace: Vec<TracePoint>,
}

/// The measurement the plant's outputs give (the 12 inputs of the controller FMU).
pub fn measure(vehicle: &Vehicle) -> Measurement {
    let eta = vehicle.eta();
    let nu = vehicle.nu();
    Measurement {
        position_m: Vector3::new(eta[0], eta[1], eta[2]),
        attitude_rad: Vector3::new(eta[3], eta[4], eta[5]),
        linear_velocity_m_s: Vector3::new(nu[0], nu[1], nu[2]),
        angular_velocity_rad_s: Vector3::new(nu[3], nu[4], nu[5]),
    }
}

/// Runs the mission until `path_complete` or `time_limit_s`. The vehicle starts at rest on the
/// path's start, heading along psi_d(0) (its `initial_eta` is overridden).
pub fn run_mission(
    params: &ControllerParams,
    path: &Path,
    vehicle_params: &VehicleParams,
    time_limit_s: f64,
    record_trace: bool,
) -> Result<Run, SimError> {
    let mut controller = Controller::new(*params, path.clone())?;
    let start = path.sample(0.0);
    let mut plant_params = vehicle_params.clone();
    plant_params.initial_eta = Vector6::new(
        start.position_m.x,
        start.position_m.y,
        start.position_m.z,
        0.0,
        0.0,
        start.heading_rad,
    );
    plant_params.initial_nu = Vector6::zeros();
    let mut vehicle = Vehicle::new(plant_params).map_err(|e| SimError::Vehicle(e.to_string()))?;
    let period = params.sample_period_s;
    let mut recorder = MetricsRecorder::new();
    let mut trace = Vec::new();
    let mut k: u64 = 0;
    loop {
        let time_s = k as f64 * period;
        if time_s > time_limit_s {
            break;
        }
        let measured = measure(&vehicle);
        let output = controller.step(&measured);
        recorder.record(&SampleRecord {
            time_s,
            hold_s: period,
            tracking_error_m: output.tracking_error_m,
            thruster_cmd: &output.thruster_cmd,
            smrc_active: output.smrc_active,
            path_complete: output.path_complete,
        });
        if record_trace {
            trace.push(TracePoint {
                time_s,
                position_m: measured.position_m,
                output,
            });
        }
        if recorder.is_complete() {
            break;
        }
        vehicle.set_commands(output.thruster_cmd);
        vehicle
            .step(period)
            .map_err(|error| SimError::Step { time_s, error })?;
        k += 1;
    }
    Ok(Run {
        metrics: recorder.finish(),
        trace,
    })
}

/// The same mission at a fixed speed (SMRC off): strategies (1) and (2).
pub fn run_fixed_speed(
    params: &ControllerParams,
    path: &Path,
    vehicle_params: &VehicleParams,
    speed_m_s: f64,
    time_limit_s: f64,
) -> Result<Metrics, SimError> {
    let mut fixed = *params;
    fixed.smrc.enabled = false;
    fixed.smrc.speed_nominal_m_s = speed_m_s;
    Ok(run_mission(&fixed, path, vehicle_params, time_limit_s, false)?.metrics)
}

//! The sampled SMRC path-following controller: at each sample k, from the measurement and
//! the state (lambda_k, lambda_dot_k), the reference at lambda_k, the PD wrench, the thruster
//! commands, sigma_k and w_k; then the state for the next sample (docs/smrc.md, "The
//! controller, sample by sample").

use ciscrea_physics::THRUSTER_COUNT;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::allocation::{Allocator, RankDeficient};
use crate::params::{ControllerParams, ParamError};
use crate::path::Path;
use crate::preview::speed_limit_m_s;
use crate::smrc::{ConstraintInputs, SmrcState, thrust_speed_change_m_s};
use crate::tracking::{Measurement, Reference, pd_wrench};

/// Below this error norm, m, d||e||/dt is taken as ||d e/dt|| (the norm's one-sided rate at 0).
const ERROR_NORM_FLOOR_M: f64 = 1e-9;

/// Why a controller can not be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ControllerError {
    #[error(transparent)]
    Param(#[from] ParamError),
    #[error(transparent)]
    Layout(#[from] RankDeficient),
}

/// What one sample computes; held by the caller until the next sample. The default is a
/// controller at rest: zero commands, lambda 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ControllerOutput {
    /// Thruster commands in [-1, 1], thruster 1 first.
    pub thruster_cmd: [f64; THRUSTER_COUNT],
    /// lambda_k, m.
    pub lambda_m: f64,
    /// lambda_dot_k, m/s.
    pub lambda_dot_m_s: f64,
    /// p_d(lambda_k), m.
    pub reference_m: Vector3<f64>,
    /// psi_d(lambda_k), rad.
    pub heading_ref_rad: f64,
    /// ||p_d(lambda_k) - p_k||, m.
    pub tracking_error_m: f64,
    /// sigma_k, m.
    pub sigma_m: f64,
    /// w_k != 0.
    pub smrc_active: bool,
    /// Latched: true from the first sample with lambda_k = L and ||e_k|| <= e_max on.
    pub path_complete: bool,
    /// Some thruster's demand exceeded full thrust (the command was clamped).
    pub saturated: bool,
}

/// The controller: parameters, path, allocation and the conditioning loop's state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    params: ControllerParams,
    path: Path,
    allocator: Allocator,
    state: SmrcState,
    complete: bool,
    /// The curvature preview's acceleration a, m/s^2 (`crate::preview`).
    preview_acceleration_m_s2: f64,
    /// The curvature preview's overshoot past the path's end delta, m (`crate::preview`).
    preview_overshoot_m: f64,
}

impl Controller {
    /// A controller at the start of its path: lambda = 0 and lambda_dot = 0 (the reference
    /// starts from rest, as the vehicle does, and the filter brings it to speed_nominal with
    /// time constant 1/gamma; fixed-speed and SMRC runs start alike).
    pub fn new(params: ControllerParams, path: Path) -> Result<Self, ControllerError> {
        params.validate()?;
        let allocator =
            Allocator::new(&params.layout, params.thrust_max_n, params.dead_zone_compensation)?;
        let b = params.layout.allocation_matrix();
        let largest = |row: usize| (0..THRUSTER_COUNT).map(|i| b[(row, i)].abs()).sum::<f64>();
        let horizontal_force_n = params.thrust_max_n * largest(0).min(largest(1));
        let preview_acceleration_m_s2 = params.preview.acceleration_m_s2(
            params.gains.kp_horizontal_n_per_m,
            params.smrc.e_max_m,
            horizontal_force_n,
        );
        let preview_overshoot_m = params.preview.overshoot_m(params.smrc.e_max_m);
        Ok(Controller {
            params,
            path,
            allocator,
            state: SmrcState::default(),
            complete: false,
            preview_acceleration_m_s2,
            preview_overshoot_m,
        })
    }

    pub fn params(&self) -> &ControllerParams {
        &self.params
    }

    /// One line for the log: the path's waypoints and length, the sample period, SMRC on or
    /// off.
    pub fn summary(&self) -> String {
        let (waypoints, length) = (self.path.waypoints_m().len(), self.path.length_m());
        let (period, on) =
            (self.params.sample_period_s, if self.params.smrc.enabled { "on" } else { "off" });
        format!("{waypoints} waypoints, length {length:.3} m; sample period {period} s, SMRC {on}")
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn state(&self) -> SmrcState {
        self.state
    }

    /// The outputs sample k would give, without advancing: for the initial outputs.
    pub fn evaluate(&self, measured: &Measurement) -> ControllerOutput {
        self.compute(measured).0
    }

    /// Sample k: outputs from the measurement at t_k, and the state advanced to k + 1.
    pub fn step(&mut self, measured: &Measurement) -> ControllerOutput {
        let (output, w) = self.compute(measured);
        let length = self.path.length_m();
        let limit = if self.params.smrc.enabled && self.params.preview.enabled() {
            speed_limit_m_s(
                &self.path,
                self.state.lambda_m,
                self.preview_acceleration_m_s2,
                self.preview_overshoot_m,
            )
        } else {
            f64::INFINITY
        };
        let period = self.params.sample_period_s;
        self.state = self.params.smrc.advance(&self.state, w, period, length, limit);
        self.complete = output.path_complete;
        output
    }

    /// The outputs and w of the current sample.
    fn compute(&self, measured: &Measurement) -> (ControllerOutput, f64) {
        let smrc = &self.params.smrc;
        let lambda = self.state.lambda_m;
        let lambda_dot = self.state.lambda_dot_m_s;
        let sample = self.path.sample(lambda);
        let reference = Reference {
            position_m: sample.position_m,
            velocity_m_s: sample.tangent * lambda_dot,
            heading_rad: sample.heading_rad,
            heading_rate_rad_s: sample.heading_rate_rad_per_m * lambda_dot,
        };
        let gains = &self.params.gains;
        let demand = self.allocator.demand(&pd_wrench(gains, &reference, measured));
        let allocation = self.allocator.commands_for(&demand);
        // The demands are affine in lambda_dot (velocity and yaw-rate feed-forward): their
        // rate b_i is the difference at lambda_dot + 1 m/s.
        let faster = Reference {
            velocity_m_s: sample.tangent * (lambda_dot + 1.0),
            heading_rate_rad_s: sample.heading_rate_rad_per_m * (lambda_dot + 1.0),
            ..reference
        };
        let demand_faster = self.allocator.demand(&pd_wrench(gains, &faster, measured));
        let per_speed: [f64; THRUSTER_COUNT] =
            std::array::from_fn(|i| demand_faster[i] - demand[i]);

        // d||e||/dt from the velocities: e_dot = p_d' lambda_dot - R nu_1, and
        // d||e||/dt = e . e_dot / ||e|| (no differencing lag, no noise amplification by 1/T_s).
        let error = sample.position_m - measured.position_m;
        let error_rate = reference.velocity_m_s - measured.ned_velocity_m_s();
        let error_norm = error.norm();
        let (error_norm_rate, error_along_tangent) = if error_norm > ERROR_NORM_FLOOR_M {
            (error.dot(&error_rate) / error_norm, error.dot(&sample.tangent) / error_norm)
        } else {
            (error_rate.norm(), 0.0)
        };
        let inputs = ConstraintInputs {
            error_norm_m: error_norm,
            error_norm_rate_m_s: error_norm_rate,
            peak_command: allocation.peak_demand,
            error_along_tangent,
            thrust_speed_change_m_s: thrust_speed_change_m_s(
                &demand,
                &per_speed,
                smrc.thrust_margin,
                lambda_dot,
            ),
        };
        let sigma = smrc.sigma(&inputs);
        let w = smrc.conditioning(&inputs, lambda_dot, self.params.sample_period_s);
        let at_end = lambda >= self.path.length_m();
        let output = ControllerOutput {
            thruster_cmd: allocation.commands,
            lambda_m: lambda,
            lambda_dot_m_s: lambda_dot,
            reference_m: sample.position_m,
            heading_ref_rad: sample.heading_rad,
            tracking_error_m: error_norm,
            sigma_m: sigma,
            smrc_active: w != 0.0,
            path_complete: self.complete || (at_end && error_norm <= smrc.e_max_m),
            saturated: allocation.saturated(),
        };
        (output, w)
    }
}

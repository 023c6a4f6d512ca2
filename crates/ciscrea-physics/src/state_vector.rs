//! The plant's state as one vector x of [`STATE_COUNT`] reals and its time derivative, for an
//! integrator outside the plant (the FMU's Model Exchange interface; docs/model-exchange.md):
//!
//! ```text
//! x = [x, y, z,  q_w, q_x, q_y, q_z,  u, v, w, p, q, r,  T_1 .. T_6]
//!      position   attitude quaternion  nu (body velocity) delivered thrust (the lag's state)
//! ```
//!
//! The derivative is [`crate::dynamics::Plant::derivative`] (what the internal RK4 integrates)
//! with one term added to the quaternion's rate, k (1 - |q|^2) q:
//! `q_dot = 1/2 q (x) [0, omega] + k (1 - |q|^2) q`, k = [`QUATERNION_NORMALIZATION_GAIN_PER_S`]. The internal RK4 keeps q
//! unit by renormalizing after each step; an outside integrator cannot be told to, and the
//! term pulls |q| back to 1 instead (it is zero on the unit sphere, so the trajectory of a
//! unit q is that of the physics). The saturation and dead zone act on the commands, which
//! are inputs constant between the importer's calls, so x_dot is smooth in x: no event
//! indicators are needed.

use nalgebra::{Quaternion, Vector3, Vector6};

use crate::dynamics::PlantInputs;
use crate::params::{QUATERNION_NORMALIZATION_GAIN_PER_S, VehicleParams};
use crate::state::{State, StateDerivative};
use crate::thrusters::THRUSTER_COUNT;

/// Length of the state vector: position 3, quaternion 4, nu 6, thrusts 6.
pub const STATE_COUNT: usize = 3 + 4 + 6 + THRUSTER_COUNT;

/// One element of the state vector, described for an importer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateComponent {
    /// The state variable's name (`state.<...>`).
    pub name: &'static str,
    /// Unit of the element and of its time derivative.
    pub unit: &'static str,
    pub derivative_unit: &'static str,
    /// Order of magnitude, for an integrator's absolute tolerance.
    pub nominal: f64,
    pub description: &'static str,
}

/// Nominal of a position, m; of a quaternion element (unit length), 1; of a linear speed,
/// m/s (the top speeds are 0.5 to 1 m/s, paper Table 1); of an angular rate, rad/s.
const POSITION_NOMINAL_M: f64 = 1.0;
const QUATERNION_NOMINAL: f64 = 1.0;
const SPEED_NOMINAL_M_S: f64 = 1.0;
const RATE_NOMINAL_RAD_S: f64 = 1.0;

/// The elements of the state vector in order; a thrust's nominal is the maximum thrust of
/// `params`.
pub fn components(params: &VehicleParams) -> [StateComponent; STATE_COUNT] {
    let c = |name, unit, derivative_unit, nominal, description| StateComponent {
        name,
        unit,
        derivative_unit,
        nominal,
        description,
    };
    let (p, q, v, w) =
        (POSITION_NOMINAL_M, QUATERNION_NOMINAL, SPEED_NOMINAL_M_S, RATE_NOMINAL_RAD_S);
    let thrust = |name, description| c(name, "N", "N/s", params.thrust_max_n, description);
    [
        c("state.x", "m", "m/s", p, "Position north (NED), m"),
        c("state.y", "m", "m/s", p, "Position east (NED), m"),
        c("state.z", "m", "m/s", p, "Position down (NED), m"),
        c("state.q_w", "1", "1/s", q, "Attitude quaternion body -> NED, scalar part"),
        c("state.q_x", "1", "1/s", q, "Attitude quaternion body -> NED, x of the vector part"),
        c("state.q_y", "1", "1/s", q, "Attitude quaternion body -> NED, y of the vector part"),
        c("state.q_z", "1", "1/s", q, "Attitude quaternion body -> NED, z of the vector part"),
        c("state.u", "m/s", "m/s2", v, "Surge velocity (body), m/s"),
        c("state.v", "m/s", "m/s2", v, "Sway velocity (body), m/s"),
        c("state.w", "m/s", "m/s2", v, "Heave velocity (body), m/s"),
        c("state.p", "rad/s", "rad/s2", w, "Roll rate (body), rad/s"),
        c("state.q", "rad/s", "rad/s2", w, "Pitch rate (body), rad/s"),
        c("state.r", "rad/s", "rad/s2", w, "Yaw rate (body), rad/s"),
        thrust("state.thrust_1", "Delivered thrust of thruster 1 (the lag's state), N"),
        thrust("state.thrust_2", "Delivered thrust of thruster 2 (the lag's state), N"),
        thrust("state.thrust_3", "Delivered thrust of thruster 3 (the lag's state), N"),
        thrust("state.thrust_4", "Delivered thrust of thruster 4 (the lag's state), N"),
        thrust("state.thrust_5", "Delivered thrust of thruster 5 (the lag's state), N"),
        thrust("state.thrust_6", "Delivered thrust of thruster 6 (the lag's state), N"),
    ]
}

/// What the time derivative of one element of x depends on (besides parameters).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dependency {
    /// Element `i` of x.
    State(usize),
    /// The command of thruster `i` (0-based).
    Command(usize),
    /// Axis `i` (north, east, down) of the ocean current in NED.
    Current(usize),
}

/// Positions in x of the position, the quaternion, the linear and angular velocities and
/// the thrusts.
const POSITION: std::ops::Range<usize> = 0..3;
const QUATERNION: std::ops::Range<usize> = 3..7;
const LINEAR_VELOCITY: std::ops::Range<usize> = 7..10;
const ANGULAR_VELOCITY: std::ops::Range<usize> = 10..13;
const THRUST: std::ops::Range<usize> = 13..STATE_COUNT;

/// The direct dependencies of the derivative of element `i` of x, read off the equations of
/// [`crate::dynamics::Plant::derivative`] and [`derivative`]:
/// - position rate `R(q) v`: the quaternion and the linear velocity (not the current: the
///   position moves with the absolute velocity);
/// - quaternion rate `1/2 q (x) [0, omega] + k (1 - |q|^2) q`: the quaternion and the angular
///   velocity;
/// - `nu_dot = M^-1 (tau_pro(T) - C(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r - g(q) - ...)`, with
///   `nu_r = nu - R(q)^T v_c`: the quaternion, nu, the thrusts and the current (M^-1 couples
///   the axes, so every element of nu_dot is given all of them);
/// - thrust rate `(T_target(u_j) - T_j) / tau`: thruster j's own thrust and command.
///
/// The position itself enters no derivative (no depth-dependent term).
pub fn derivative_dependencies(i: usize) -> Vec<Dependency> {
    let states = |ranges: &[std::ops::Range<usize>]| -> Vec<Dependency> {
        ranges.iter().cloned().flatten().map(Dependency::State).collect()
    };
    if POSITION.contains(&i) {
        states(&[QUATERNION, LINEAR_VELOCITY])
    } else if QUATERNION.contains(&i) {
        states(&[QUATERNION, ANGULAR_VELOCITY])
    } else if LINEAR_VELOCITY.contains(&i) || ANGULAR_VELOCITY.contains(&i) {
        let mut d = states(&[QUATERNION, LINEAR_VELOCITY, ANGULAR_VELOCITY, THRUST]);
        d.extend((0..3).map(Dependency::Current));
        d
    } else {
        let j = i - THRUST.start;
        vec![Dependency::State(i), Dependency::Command(j)]
    }
}

/// [`components`] as (name, unit, derivative's unit, nominal, description, the names its
/// derivative depends on: [`derivative_dependencies`] with the inputs named by `command`
/// and `current`), the form the FMU's declaration takes.
pub fn parts<'a>(
    params: &VehicleParams,
    command: impl Fn(usize) -> String + 'a,
    current: [&'a str; 3],
) -> impl Iterator<Item = (&'static str, &'static str, &'static str, f64, &'static str, Vec<String>)> + 'a
{
    let components = components(params);
    let names = components.map(|c| c.name);
    components.into_iter().enumerate().map(move |(i, c)| {
        let dependencies = derivative_dependencies(i)
            .into_iter()
            .map(|d| match d {
                Dependency::State(k) => names[k].to_string(),
                Dependency::Command(j) => command(j),
                Dependency::Current(a) => current[a].to_string(),
            })
            .collect();
        (c.name, c.unit, c.derivative_unit, c.nominal, c.description, dependencies)
    })
}

impl State {
    /// The state as the vector x.
    pub fn to_vector(&self) -> [f64; STATE_COUNT] {
        let q = &self.attitude;
        let mut x = [0.0; STATE_COUNT];
        x[..3].copy_from_slice(self.position_m.as_slice());
        x[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
        x[7..13].copy_from_slice(self.nu.as_slice());
        x[13..].copy_from_slice(self.thrust_n.as_slice());
        x
    }

    /// The state of a vector x, as given (the quaternion is not normalized).
    pub fn from_vector(x: &[f64; STATE_COUNT]) -> State {
        State {
            position_m: Vector3::from_column_slice(&x[..3]),
            attitude: Quaternion::new(x[3], x[4], x[5], x[6]),
            nu: Vector6::from_column_slice(&x[7..13]),
            thrust_n: Vector6::from_column_slice(&x[13..]),
        }
    }
}

impl StateDerivative {
    /// The derivative as the vector x_dot, in the order of [`State::to_vector`].
    pub fn to_vector(&self) -> [f64; STATE_COUNT] {
        let q = &self.attitude_rate;
        let mut dx = [0.0; STATE_COUNT];
        dx[..3].copy_from_slice(self.position_rate.as_slice());
        dx[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
        dx[7..13].copy_from_slice(self.nu_dot.as_slice());
        dx[13..].copy_from_slice(self.thrust_rate.as_slice());
        dx
    }
}

/// x_dot for an outside integrator: the physics' derivative with the quaternion's
/// normalization term k (1 - |q|^2) q (module documentation).
pub fn derivative(
    plant: &crate::dynamics::Plant,
    x: &State,
    inputs: &PlantInputs,
) -> [f64; STATE_COUNT] {
    let mut rate = plant.derivative(x, inputs);
    let q = x.attitude;
    rate.attitude_rate += q * (QUATERNION_NORMALIZATION_GAIN_PER_S * (1.0 - q.norm_squared()));
    rate.to_vector()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Vehicle;

    /// A vehicle moving in every sense: commands on all thrusters (one saturated, one in the
    /// dead zone), a current, a turned attitude, a velocity, thrusts not at their targets.
    fn moving_vehicle() -> Vehicle {
        let mut vehicle = Vehicle::new(VehicleParams::default()).expect("default parameters");
        vehicle.set_commands([1.3, -0.6, 0.02, 0.4, 0.8, -0.3]);
        vehicle.set_current_ned(Vector3::new(0.2, -0.15, 0.05));
        let mut x = [0.0; STATE_COUNT];
        vehicle.write_state_vector(&mut x);
        let attitude = crate::kinematics::quaternion_from_euler(0.1, -0.2, 0.7);
        x[3..7].copy_from_slice(&[attitude.w, attitude.i, attitude.j, attitude.k]);
        x[7..13].copy_from_slice(&[0.4, -0.1, 0.05, 0.2, -0.1, 0.3]);
        x[13..].copy_from_slice(&[3.0, -2.0, 1.0, 0.5, 6.0, -4.0]);
        vehicle.read_state_vector(&x);
        vehicle
    }

    /// Every derivative that moves when one state is perturbed is among the declared
    /// dependencies on that state (the declaration may over-state, never miss). The FMU's
    /// inputs are checked the same way from outside (tests/python/test_fmi3_model_exchange.py).
    #[test]
    fn a_perturbed_state_moves_only_declared_derivatives() {
        let vehicle = moving_vehicle();
        let mut dx0 = [0.0; STATE_COUNT];
        vehicle.write_state_derivative(&mut dx0);
        let x0 = vehicle.state().to_vector();
        for k in 0..STATE_COUNT {
            let mut x = x0;
            x[k] += 1e-3 * x[k].abs().max(1.0);
            let mut perturbed = vehicle.clone();
            perturbed.read_state_vector(&x);
            let mut dx = [0.0; STATE_COUNT];
            perturbed.write_state_derivative(&mut dx);
            for i in 0..STATE_COUNT {
                if dx[i] != dx0[i] {
                    assert!(
                        derivative_dependencies(i).contains(&Dependency::State(k)),
                        "the derivative of element {i} moves with element {k}, undeclared"
                    );
                }
            }
        }
        // No derivative depends on the position.
        for i in 0..STATE_COUNT {
            assert!((0..3).all(|k| !derivative_dependencies(i).contains(&Dependency::State(k))));
        }
    }

    #[test]
    fn the_vector_round_trips_the_state() {
        let vehicle = moving_vehicle();
        let x = vehicle.state().to_vector();
        assert_eq!(State::from_vector(&x), *vehicle.state());
        let mut written = [f64::NAN; STATE_COUNT];
        vehicle.write_state_vector(&mut written);
        assert_eq!(written, x);
    }

    /// The derivative an outside integrator gets is the slope of the plant's own step: the
    /// forward difference of `Vehicle::step` over h (one RK4 step of h, then the quaternion
    /// renormalized) differs from x_dot by O(h) (h/2 |x''|, a few 1e-6 here) plus the
    /// rounding of the difference (1e-16 / h).
    #[test]
    fn the_derivative_is_the_slope_of_the_co_simulation_step() {
        let vehicle = moving_vehicle();
        let mut dx = [0.0; STATE_COUNT];
        vehicle.write_state_derivative(&mut dx);
        let h = 1e-6;
        let mut stepped = vehicle.clone();
        stepped.step(h).expect("a short step");
        let (x0, x1) = (vehicle.state().to_vector(), stepped.state().to_vector());
        for i in 0..STATE_COUNT {
            let slope = (x1[i] - x0[i]) / h;
            let scale = dx[i].abs().max(1.0);
            assert!(
                (slope - dx[i]).abs() < 1e-4 * scale,
                "element {i}: slope {slope}, derivative {}",
                dx[i]
            );
        }
        // Not trivially: every block moves.
        assert!(dx[..3].iter().any(|d| d.abs() > 0.1), "position rate {:?}", &dx[..3]);
        assert!(dx[3..7].iter().any(|d| d.abs() > 0.01), "quaternion rate");
        assert!(dx[7..13].iter().all(|d| d.abs() > 1e-3), "acceleration {:?}", &dx[7..13]);
        assert!(dx[13..].iter().all(|d| d.abs() > 1.0), "thrust rate {:?}", &dx[13..]);
    }

    /// With the lag's time constant 0, the thrust is the command's target at once, as in the
    /// step, and the thrust states stand still.
    #[test]
    fn without_lag_the_thrust_is_the_target() {
        let params = VehicleParams { thruster_time_constant_s: 0.0, ..VehicleParams::default() };
        let mut vehicle = moving_vehicle().reparametrized(params).expect("valid");
        vehicle.read_state_vector(&moving_vehicle().state().to_vector());
        let mut dx = [0.0; STATE_COUNT];
        vehicle.write_state_derivative(&mut dx);
        assert!(dx[13..].iter().all(|&d| d == 0.0));
        let h = 1e-6;
        let mut stepped = vehicle.clone();
        stepped.step(h).expect("a short step");
        let slope_u = (stepped.state().nu[0] - vehicle.state().nu[0]) / h;
        assert!((slope_u - dx[7]).abs() < 1e-4 * dx[7].abs().max(1.0), "{slope_u} {}", dx[7]);
    }

    /// The normalization term: d|q|^2/dt = 2 q . q_dot = 2 k (1 - |q|^2) |q|^2 (the rotation
    /// part 1/2 q (x) [0, omega] is orthogonal to q), and nothing is added on the unit sphere.
    #[test]
    fn the_quaternion_is_pulled_back_to_unit_length() {
        let mut vehicle = moving_vehicle();
        let mut x = vehicle.state().to_vector();
        let unit_rate = {
            let mut dx = [0.0; STATE_COUNT];
            vehicle.write_state_derivative(&mut dx);
            dx
        };
        let rotation_only = vehicle.plant().derivative(
            vehicle.state(),
            &PlantInputs {
                target_thrust_n: vehicle.target_thrust_n(),
                current_ned: *vehicle.current_ned(),
            },
        );
        let q_rate = rotation_only.attitude_rate;
        let expected = [q_rate.w, q_rate.i, q_rate.j, q_rate.k];
        for i in 0..4 {
            assert!((unit_rate[3 + i] - expected[i]).abs() < 1e-15, "unit q: no extra term");
        }
        let stretch = 1.01;
        for q in &mut x[3..7] {
            *q *= stretch;
        }
        vehicle.read_state_vector(&x);
        let mut dx = [0.0; STATE_COUNT];
        vehicle.write_state_derivative(&mut dx);
        let norm_squared: f64 = x[3..7].iter().map(|q| q * q).sum();
        let rate: f64 = 2.0 * (0..4).map(|i| x[3 + i] * dx[3 + i]).sum::<f64>();
        let expected =
            2.0 * QUATERNION_NORMALIZATION_GAIN_PER_S * (1.0 - norm_squared) * norm_squared;
        assert!(expected < 0.0, "a long q shrinks");
        assert!((rate - expected).abs() < 1e-12, "{rate} vs {expected}");
        // The outputs use the normalized q: the same angles as the unit one.
        let stretched_angles = vehicle.euler_rad();
        vehicle.read_state_vector(&moving_vehicle().state().to_vector());
        assert!((stretched_angles - vehicle.euler_rad()).norm() < 1e-14);
    }
}

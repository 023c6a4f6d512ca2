//! The plant as the FMU uses it: parameters, state, inputs and a step that integrates one
//! communication step with internal RK4 sub-steps.

use nalgebra::{Vector3, Vector6};
use serde::{Deserialize, Serialize};

use crate::dynamics::{Plant, PlantInputs};
use crate::integrator::{SubSteps, rk4_step, sub_steps};
use crate::kinematics::{euler_from_quaternion, quaternion_from_euler};
use crate::params::{MAX_SUB_STEPS_PER_STEP, ParamError, VehicleParams};
use crate::state::State;
use crate::state_vector;

/// |q|^2 - 1 up to which a quaternion counts as unit for the Euler outputs: many times the
/// rounding of a normalized quaternion (a few 1e-16), far below any integrator's tolerance
/// (an error of 1e-12 in |q|^2 is one of 1e-12 rad at most in the angles).
const UNIT_QUATERNION_TOLERANCE: f64 = 1e-12;
use crate::thrusters::{THRUSTER_COUNT, target_thrust_n};

/// Why a step failed. The vehicle keeps the state it had before the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepError {
    /// The step size is not a positive finite number, s.
    InvalidStepSize(f64),
    /// The step needs more than [`MAX_SUB_STEPS_PER_STEP`] internal steps; nothing was
    /// computed.
    TooManySubSteps { step_s: f64, internal_step_s: f64 },
    /// The integration produced a non-finite state (an input or parameter out of any
    /// physical range, or an unstable internal step).
    NonFiniteState { step_s: f64 },
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::InvalidStepSize(h) => write!(f, "step size {h} s is not positive"),
            StepError::TooManySubSteps { step_s, internal_step_s } => write!(
                f,
                "a step of {step_s} s needs {:e} internal RK4 sub-steps of {internal_step_s} s \
                 (internal_step), more than the {MAX_SUB_STEPS_PER_STEP} one step may take \
                 (at most {} s per step); the state before the step is kept",
                step_s / internal_step_s,
                max_step_s(*internal_step_s)
            ),
            StepError::NonFiniteState { step_s } => write!(
                f,
                "the vehicle's state turned non-finite during a step of {step_s} s \
                 (inputs or parameters out of range, or internal_step too large); \
                 the state before the step is kept"
            ),
        }
    }
}

impl std::error::Error for StepError {}

/// The longest step [`Vehicle::step`] takes with internal steps of `internal_step_s`, s:
/// [`MAX_SUB_STEPS_PER_STEP`] of them.
pub fn max_step_s(internal_step_s: f64) -> f64 {
    MAX_SUB_STEPS_PER_STEP as f64 * internal_step_s
}

/// The Ciscrea plant: the equations, the state, and the inputs (thruster commands, current).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    plant: Plant,
    state: State,
    /// Thruster commands as set, before saturation, fraction of full thrust.
    commands: [f64; THRUSTER_COUNT],
    /// Ocean current v_c in NED, m/s.
    current_ned: Vector3<f64>,
}

impl Vehicle {
    /// A vehicle at the parameters' initial pose and velocity, thrust zero, commands zero, no
    /// current.
    pub fn new(params: VehicleParams) -> Result<Self, ParamError> {
        let eta0 = params.initial_eta;
        let state = State {
            position_m: Vector3::new(eta0[0], eta0[1], eta0[2]),
            attitude: quaternion_from_euler(eta0[3], eta0[4], eta0[5]),
            nu: params.initial_nu,
            thrust_n: Vector6::zeros(),
        };
        Ok(Self {
            plant: Plant::new(params)?,
            state,
            commands: [0.0; THRUSTER_COUNT],
            current_ned: Vector3::zeros(),
        })
    }

    /// The vehicle of other parameters (so in their initial state), with this one's inputs:
    /// commands and current.
    pub fn reparametrized(&self, params: VehicleParams) -> Result<Self, ParamError> {
        let mut vehicle = Vehicle::new(params)?;
        vehicle.commands = self.commands;
        vehicle.current_ned = self.current_ned;
        Ok(vehicle)
    }

    pub fn params(&self) -> &VehicleParams {
        self.plant.params()
    }

    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    /// Command of thruster `index` (0-based), fraction of full thrust; saturated to [-1, 1]
    /// when used.
    pub fn set_command(&mut self, index: usize, command: f64) {
        self.commands[index] = command;
    }

    pub fn set_commands(&mut self, commands: [f64; THRUSTER_COUNT]) {
        self.commands = commands;
    }

    pub fn commands(&self) -> &[f64; THRUSTER_COUNT] {
        &self.commands
    }

    /// The commands to write in place ([`Vehicle::set_command`] for all at once).
    pub fn commands_mut(&mut self) -> &mut [f64; THRUSTER_COUNT] {
        &mut self.commands
    }

    /// Ocean current in NED, m/s (constant until set again).
    pub fn set_current_ned(&mut self, current_ned: Vector3<f64>) {
        self.current_ned = current_ned;
    }

    /// One component of the current: 0 north, 1 east, 2 down, m/s.
    pub fn set_current_ned_axis(&mut self, axis: usize, current_m_s: f64) {
        self.current_ned[axis] = current_m_s;
    }

    pub fn current_ned(&self) -> &Vector3<f64> {
        &self.current_ned
    }

    /// Position [x, y, z] in NED, m.
    pub fn position_m(&self) -> Vector3<f64> {
        self.state.position_m
    }

    /// Euler angles [phi, theta, psi], rad (phi, psi in (-pi, pi], theta in [-pi/2, pi/2]).
    pub fn euler_rad(&self) -> Vector3<f64> {
        let q = self.state.attitude;
        // The internal RK4 leaves q unit to rounding: converted as it is, bit for bit. A q
        // set by an outside integrator (Model Exchange) is normalized first.
        if (q.norm_squared() - 1.0).abs() <= UNIT_QUATERNION_TOLERANCE {
            euler_from_quaternion(&q)
        } else {
            euler_from_quaternion(&q.normalize())
        }
    }

    /// eta = [x, y, z, phi, theta, psi] (eq. 1).
    pub fn eta(&self) -> Vector6<f64> {
        let p = self.position_m();
        let angles = self.euler_rad();
        Vector6::new(p.x, p.y, p.z, angles.x, angles.y, angles.z)
    }

    /// nu = [u, v, w, p, q, r] (eq. 1).
    pub fn nu(&self) -> Vector6<f64> {
        self.state.nu
    }

    /// Steady thrust the current commands ask for (after saturation and dead zone), N.
    pub fn target_thrust_n(&self) -> Vector6<f64> {
        let params = self.params();
        Vector6::from_fn(|i, _| {
            target_thrust_n(self.commands[i], params.thrust_max_n, params.dead_zone)
        })
    }

    /// Thrust delivered by thruster `index` (0-based), N: the lag's state, or, without lag
    /// (time constant 0), the target of the present command.
    pub fn thrust_of(&self, index: usize) -> f64 {
        let params = self.params();
        if params.thruster_time_constant_s > 0.0 {
            self.state.thrust_n[index]
        } else {
            target_thrust_n(self.commands[index], params.thrust_max_n, params.dead_zone)
        }
    }

    /// Thrust delivered by each thruster, N.
    pub fn thrust_n(&self) -> Vector6<f64> {
        Vector6::from_fn(|i, _| self.thrust_of(i))
    }

    /// The pose outputs: eta (position, zyx Euler angles) then nu (eq. 1).
    pub fn pose(&self) -> [f64; 12] {
        let (eta, nu) = (self.eta(), self.nu());
        std::array::from_fn(|i| if i < 6 { eta[i] } else { nu[i - 6] })
    }

    /// The state vector x ([`crate::state_vector`]) into `x` (its first [`state_vector::STATE_COUNT`]
    /// elements; the FMU layer passes exactly that many).
    pub fn write_state_vector(&self, x: &mut [f64]) {
        x.iter_mut().zip(self.state.to_vector()).for_each(|(out, value)| *out = value);
    }

    /// Sets the state from a vector x as an outside integrator gives it (the quaternion as
    /// given: [`Vehicle::euler_rad`] normalizes it for the outputs). Elements beyond
    /// [`state_vector::STATE_COUNT`] are ignored, missing ones keep their value.
    pub fn read_state_vector(&mut self, x: &[f64]) {
        let mut vector = self.state.to_vector();
        vector.iter_mut().zip(x).for_each(|(slot, &value)| *slot = value);
        self.state = State::from_vector(&vector);
    }

    /// x_dot at the present state and inputs ([`state_vector::derivative`]) into `dx`, as
    /// [`Vehicle::write_state_vector`]. Without lag (time constant 0) the thrust is the
    /// command's target, as in [`Vehicle::step`], and the thrust states stay still.
    pub fn write_state_derivative(&self, dx: &mut [f64]) {
        let inputs =
            PlantInputs { target_thrust_n: self.target_thrust_n(), current_ned: self.current_ned };
        let mut x = self.state;
        if self.params().thruster_time_constant_s <= 0.0 {
            x.thrust_n = inputs.target_thrust_n;
        }
        let rate = state_vector::derivative(&self.plant, &x, &inputs);
        dx.iter_mut().zip(rate).for_each(|(out, value)| *out = value);
    }

    /// Kinetic energy 1/2 nu^T (M_RB + M_A) nu, J.
    pub fn kinetic_energy_j(&self) -> f64 {
        0.5 * self.state.nu.dot(&(self.plant.mass_matrix() * self.state.nu))
    }

    /// The longest step [`Vehicle::step`] accepts, s: [`MAX_SUB_STEPS_PER_STEP`] internal
    /// steps.
    pub fn max_step_s(&self) -> f64 {
        max_step_s(self.params().internal_step_s)
    }

    /// How many internal RK4 sub-steps a step of `step_s` takes ([`SubSteps::count`]); a
    /// step of more than [`MAX_SUB_STEPS_PER_STEP`] is refused.
    pub fn sub_step_count(&self, step_s: f64) -> f64 {
        SubSteps::count(step_s, self.params().internal_step_s)
    }

    /// Advances by `step_s` with the commands and current held constant: whole internal
    /// steps of `internal_step_s`, then a shorter one for the remainder. Computes into a
    /// copy and commits only a finite state. A step longer than [`Vehicle::max_step_s`]
    /// (more than [`MAX_SUB_STEPS_PER_STEP`] sub-steps) is refused before any work.
    ///
    /// A step of exactly one internal step (what an importer stepping at the FMU's default
    /// step asks for) is that one RK4 step, without the split: the same arithmetic as
    /// [`sub_steps`] gives for it (one whole step, no remainder).
    pub fn step(&mut self, step_s: f64) -> Result<(), StepError> {
        if !(step_s > 0.0 && step_s.is_finite()) {
            return Err(StepError::InvalidStepSize(step_s));
        }
        let internal_step_s = self.params().internal_step_s;
        let split = if step_s == internal_step_s {
            SubSteps { whole: 1, remainder_s: 0.0 }
        } else {
            if self.sub_step_count(step_s) > MAX_SUB_STEPS_PER_STEP as f64 {
                return Err(StepError::TooManySubSteps { step_s, internal_step_s });
            }
            sub_steps(step_s, internal_step_s)
        };
        let inputs =
            PlantInputs { target_thrust_n: self.target_thrust_n(), current_ned: self.current_ned };
        // Without lag the thrust is the target from the start of the step.
        let unlagged = if self.params().thruster_time_constant_s <= 0.0 {
            Some(State { thrust_n: inputs.target_thrust_n, ..self.state })
        } else {
            None
        };
        let start = unlagged.as_ref().unwrap_or(&self.state);
        let f = |s: &State| self.plant.derivative(s, &inputs);
        let x = if split.whole == 1 && split.remainder_s == 0.0 {
            // One internal step (the FMU's default step): straight from the state, no copies.
            rk4_step(f, start, internal_step_s)
        } else {
            let mut x = *start;
            for _ in 0..split.whole {
                x = rk4_step(f, &x, internal_step_s);
            }
            if split.remainder_s > 0.0 {
                x = rk4_step(f, &x, split.remainder_s);
            }
            x
        };
        if !x.is_finite() {
            return Err(StepError::NonFiniteState { step_s });
        }
        self.state = x;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vehicle() -> Vehicle {
        let mut vehicle = Vehicle::new(VehicleParams::default()).expect("default parameters");
        vehicle.set_commands([0.5, -0.3, 0.2, 0.1, 0.8, -0.6]);
        vehicle
    }

    #[test]
    fn a_step_of_more_than_the_maximum_sub_steps_is_refused_and_changes_nothing() {
        let mut vehicle = vehicle();
        let before = vehicle.clone();
        let dt = vehicle.params().internal_step_s;
        // 10^6 sub-steps of 0.01 s: 10^4 s.
        assert!((vehicle.max_step_s() - MAX_SUB_STEPS_PER_STEP as f64 * dt).abs() < 1e-9);
        for step_s in [1e9, 1e300, 2.0 * vehicle.max_step_s()] {
            let error = vehicle.step(step_s).unwrap_err();
            assert_eq!(error, StepError::TooManySubSteps { step_s, internal_step_s: dt });
            assert_eq!(vehicle, before, "a refused step of {step_s} s changed the state");
        }
        let message = StepError::TooManySubSteps { step_s: 1e9, internal_step_s: dt }.to_string();
        for part in ["1000000000 s", "1e11 internal RK4 sub-steps of 0.01 s", "1000000"] {
            assert!(message.contains(part), "{part:?} not in {message:?}");
        }
        // Still usable after the refusals.
        vehicle.step(0.1).unwrap();
        assert_ne!(vehicle.state(), before.state());
    }

    #[test]
    fn the_limit_itself_and_its_floating_point_neighbours_are_accepted() {
        // Without running 10^6 sub-steps: the check alone, at internal steps whose product
        // with 10^6 is not exact in binary.
        let limit = MAX_SUB_STEPS_PER_STEP as f64;
        for dt in [0.01, 0.003, 1e-6, 1.0] {
            let max = max_step_s(dt);
            assert_eq!(SubSteps::count(max, dt), limit, "dt = {dt}");
            assert_eq!(SubSteps::count(f64::from_bits(max.to_bits() + 1), dt), limit);
            assert_eq!(SubSteps::count(dt, dt), 1.0);
            assert!(SubSteps::count(max * (1.0 + 1e-6), dt) > limit, "dt = {dt}");
        }
    }
}

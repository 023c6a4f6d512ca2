//! Thrust allocation: the desired surge, sway, heave force and yaw moment onto the six
//! thrusters, with the physics crate's allocation matrix B of eq. 7 (tau = B * thrust_N).
//!
//! Only the controlled rows (X, Y, Z, N) of B are used: B_c is 4 x 6 and the minimum-norm
//! solution is thrust = B_c^+ tau_d with the right pseudo-inverse B_c^T (B_c B_c^T)^-1. It
//! needs no roll or pitch moment from the Ciscrea layout (the two vertical thrusters share
//! the heave force equally, so their roll moments cancel). Commands are thrust / thrust_max,
//! then saturated to [-1, 1] thruster by thruster (the motor drivers' limit).

use ciscrea_physics::{THRUSTER_COUNT, ThrusterLayout};
use nalgebra::{Matrix4, SMatrix, Vector4};
use serde::{Deserialize, Serialize};

use crate::tracking::Wrench;

/// Rows of tau = [X, Y, Z, K, M, N] that the controller commands (surge, sway, heave, yaw).
const CONTROLLED_ROWS: [usize; 4] = [0, 1, 2, 5];
/// Below this reciprocal condition of B_c B_c^T the layout can not produce all four axes.
const RANK_TOLERANCE: f64 = 1e-9;
/// |u| below this is "no command": the dead-zone compensation leaves it at 0, 1.
const ZERO_COMMAND: f64 = 1e-9;

/// The layout can not produce one of the controlled axes.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("the thruster layout can not produce surge, sway, heave and yaw independently")]
pub struct RankDeficient;

/// B_c^+ scaled to commands, and the dead-zone compensation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Allocator {
    /// Commands per unit of [X, Y, Z, N]: B_c^+ / thrust_max, 6 x 4.
    command_per_wrench: SMatrix<f64, THRUSTER_COUNT, 4>,
    dead_zone_compensation: f64,
}

/// The allocated commands.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// Commands sent to the thrusters, in [-1, 1].
    pub commands: [f64; THRUSTER_COUNT],
    /// max_i |u_i| before saturation (and before dead-zone compensation), 1: above 1 the
    /// demand was not met.
    pub peak_demand: f64,
}

impl Allocation {
    pub fn saturated(&self) -> bool {
        self.peak_demand > 1.0
    }
}

impl Allocator {
    /// `dead_zone_compensation` d_c in [0, 1): a command u != 0 is sent as
    /// sign(u) (d_c + (1 - d_c) |u|), the inverse of the plant's dead zone of the same width
    /// (the plant's thrust T_max sign(c) (|c| - d) / (1 - d) above d, docs/plant.md); 0 turns it off.
    pub fn new(
        layout: &ThrusterLayout,
        thrust_max_n: f64,
        dead_zone_compensation: f64,
    ) -> Result<Self, RankDeficient> {
        let b = layout.allocation_matrix();
        let b_c = SMatrix::<f64, 4, THRUSTER_COUNT>::from_fn(|r, c| b[(CONTROLLED_ROWS[r], c)]);
        let gram: Matrix4<f64> = b_c * b_c.transpose();
        let inverse = gram.try_inverse().ok_or(RankDeficient)?;
        let rcond = 1.0 / (gram.norm() * inverse.norm());
        if rcond.is_nan() || rcond <= RANK_TOLERANCE {
            return Err(RankDeficient);
        }
        Ok(Allocator {
            command_per_wrench: b_c.transpose() * inverse / thrust_max_n,
            dead_zone_compensation,
        })
    }

    /// The demands u = B_c^+ tau_d / thrust_max before saturation and dead-zone
    /// compensation, thruster 1 first, 1 (linear in the wrench).
    pub fn demand(&self, wrench: &Wrench) -> [f64; THRUSTER_COUNT] {
        let tau = Vector4::new(wrench.surge_n, wrench.sway_n, wrench.heave_n, wrench.yaw_n_m);
        (self.command_per_wrench * tau).into()
    }

    pub fn allocate(&self, wrench: &Wrench) -> Allocation {
        self.commands_for(&self.demand(wrench))
    }

    /// The commands sent for the demands `demand` (of [`Allocator::demand`]): saturated to
    /// [-1, 1], then the dead-zone compensation.
    pub fn commands_for(&self, demand: &[f64; THRUSTER_COUNT]) -> Allocation {
        let demand = nalgebra::SVector::<f64, THRUSTER_COUNT>::from(*demand);
        let peak_demand = demand.amax();
        let d = self.dead_zone_compensation;
        let commands = std::array::from_fn(|i| {
            let u = demand[i].clamp(-1.0, 1.0);
            if u.abs() <= ZERO_COMMAND { 0.0 } else { u.signum() * (d + (1.0 - d) * u.abs()) }
        });
        Allocation { commands, peak_demand }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ciscrea_physics::VehicleParams;
    use nalgebra::Vector6;

    fn allocator() -> (Allocator, f64) {
        let params = VehicleParams::default();
        let allocator = Allocator::new(&params.thrusters, params.thrust_max_n, 0.0).unwrap();
        (allocator, params.thrust_max_n)
    }

    /// The wrench the plant would feel from the commands (through the full 6 x 6 B).
    fn realized(commands: &[f64; 6], thrust_max: f64) -> Vector6<f64> {
        let b = ThrusterLayout::ciscrea().allocation_matrix();
        b * Vector6::from_iterator(commands.iter().map(|u| u * thrust_max))
    }

    #[test]
    fn unsaturated_demand_is_realized_exactly_without_roll_or_pitch() {
        let (allocator, thrust_max) = allocator();
        let wrench = Wrench { surge_n: 10.0, sway_n: -6.0, heave_n: 8.0, yaw_n_m: 1.5 };
        let a = allocator.allocate(&wrench);
        assert!(!a.saturated());
        let tau = realized(&a.commands, thrust_max);
        let expected = [10.0, -6.0, 8.0, 0.0, 0.0, 1.5];
        for (k, e) in expected.iter().enumerate() {
            assert!((tau[k] - e).abs() < 1e-9, "axis {k}: {} vs {e}", tau[k]);
        }
    }

    #[test]
    fn pure_axes_match_the_design_note_patterns() {
        // The layout (docs/plant.md): all four horizontal at +1 give pure surge (4 x 14.71 x 0.707 =
        // 41.6 N); (-1, +1, +1, -1) pure sway; (-1, +1, -1, +1) pure yaw; 5 and 6 heave.
        let (allocator, thrust_max) = allocator();
        let full_surge = 4.0 * thrust_max * std::f64::consts::FRAC_1_SQRT_2;
        let a = allocator.allocate(&Wrench { surge_n: full_surge, ..Default::default() });
        for u in &a.commands[..4] {
            assert!((u - 1.0).abs() < 1e-9);
        }
        assert!(a.commands[4].abs() < 1e-12 && a.commands[5].abs() < 1e-12);
        let sway = allocator.allocate(&Wrench { sway_n: 1.0, ..Default::default() });
        let signs = [-1.0, 1.0, 1.0, -1.0];
        for (u, s) in sway.commands[..4].iter().zip(signs) {
            assert!(u.signum() == s && (u.abs() - sway.commands[1].abs()).abs() < 1e-12);
        }
        let yaw = allocator.allocate(&Wrench { yaw_n_m: 1.0, ..Default::default() });
        let signs = [-1.0, 1.0, -1.0, 1.0];
        for (u, s) in yaw.commands[..4].iter().zip(signs) {
            assert!(u.signum() == s && (u.abs() - yaw.commands[1].abs()).abs() < 1e-12);
        }
        let heave = allocator.allocate(&Wrench { heave_n: 2.0 * thrust_max, ..Default::default() });
        assert!((heave.commands[4] - 1.0).abs() < 1e-9 && (heave.commands[5] - 1.0).abs() < 1e-9);
    }

    #[test]
    fn saturation_clamps_and_reports_the_peak() {
        let (allocator, thrust_max) = allocator();
        let a = allocator.allocate(&Wrench { heave_n: 3.0 * thrust_max, ..Default::default() });
        assert!((a.peak_demand - 1.5).abs() < 1e-9);
        assert!(a.saturated());
        assert_eq!(a.commands[4], 1.0);
        assert_eq!(a.commands[5], 1.0);
    }

    #[test]
    fn dead_zone_compensation_inverts_the_plant_dead_zone() {
        let params = VehicleParams::default();
        let d = 0.05;
        let allocator = Allocator::new(&params.thrusters, params.thrust_max_n, d).unwrap();
        let wanted = 0.3;
        let a = allocator.allocate(&Wrench {
            heave_n: 2.0 * params.thrust_max_n * wanted,
            ..Default::default()
        });
        let c = a.commands[4];
        // The plant's dead zone (docs/plant.md, "Thrusters"): delivered fraction (|c| - d) / (1 - d).
        assert!(((c - d) / (1.0 - d) - wanted).abs() < 1e-9);
        let none = allocator.allocate(&Wrench::default());
        assert_eq!(none.commands, [0.0; 6]);
    }
}

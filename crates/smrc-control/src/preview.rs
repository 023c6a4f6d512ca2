//! The curvature preview of SMRC (docs/smrc.md, "Where ours differs"): the speed the
//! reference may have at lambda so that it can still brake, at an acceleration the PD and
//! the thrusters can follow, to the speed each coming turn allows.
//!
//! A PD tracking a reference that accelerates at a (no acceleration feed-forward) lags by
//! about m_eff a / Kp in steady state (m_eff the rigid-body plus added mass), and on an arc of
//! radius r at speed v the reference's acceleration is v^2 / r. Keeping that lag a fraction
//! k_e of e_max bounds a by a_e = k_e Kp e_max / m_eff; the thrusters bound it by
//! a_u = k_u F_h / m_eff, F_h the smaller of the largest surge and sway forces of the
//! layout at full thrust and k_u the share of it the preview plans with (the rest goes to
//! the drag, the current, the yaw and the PD's corrections). With a = min(a_e, a_u), a turn
//! of radius r allows sqrt(a r), a sharp corner 0, and at a distance d before it the
//! reference may have sqrt(a r + 2 a d) (the speed from which braking at a reaches sqrt(a r)
//! at the turn). The end of the path allows v_end = sqrt(2 a delta) ([`end_speed_m_s`]):
//! from there the vehicle, braking at a, stops within delta = (1 - k_e) e_max of the end,
//! the rest of the bound that the lag leaves.

use ciscrea_physics::VehicleParams;
use serde::{Deserialize, Serialize};

use crate::path::Path;

/// The preview's parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PreviewParams {
    /// k_e: the fraction of e_max the PD's acceleration lag may take, 1; 0 turns the
    /// preview off (it acts only with SMRC on).
    pub error_fraction: f64,
    /// k_u: the share of the layout's horizontal force the preview plans with, 1.
    pub thrust_fraction: f64,
    /// m_eff: the mass the PD accelerates, kg.
    pub mass_kg: f64,
}

impl PreviewParams {
    pub fn enabled(&self) -> bool {
        self.error_fraction > 0.0
    }

    /// m_eff of a vehicle: its mass plus the larger of its surge and sway added masses.
    pub fn effective_mass_kg(vehicle: &VehicleParams) -> f64 {
        vehicle.mass_kg + vehicle.added_mass[0].max(vehicle.added_mass[1])
    }

    /// delta = (1 - k_e) e_max, m: how far past the end the vehicle may run when the
    /// reference stops there, the share of the bound the acceleration lag leaves.
    pub fn overshoot_m(&self, e_max_m: f64) -> f64 {
        (1.0 - self.error_fraction).max(0.0) * e_max_m
    }

    /// a = min(k_e Kp e_max, k_u F_h) / m_eff, m/s^2.
    pub fn acceleration_m_s2(&self, kp_n_per_m: f64, e_max_m: f64, horizontal_force_n: f64) -> f64 {
        let by_error = self.error_fraction * kp_n_per_m * e_max_m;
        let by_thrust = self.thrust_fraction * horizontal_force_n;
        by_error.min(by_thrust) / self.mass_kg
    }
}

/// The speed the reference may have at `lambda_m`, m/s: the smallest over the turns not yet
/// left behind of sqrt(a r + 2 a d), d the distance to the turn's start (0 inside it), and
/// of sqrt(v_end^2 + 2 a d_end) for the end, d_end = L - lambda, v_end = sqrt(2 a delta).
pub fn speed_limit_m_s(
    path: &Path,
    lambda_m: f64,
    acceleration_m_s2: f64,
    overshoot_m: f64,
) -> f64 {
    let a = acceleration_m_s2;
    let allowed = |speed_sq: f64, start_m: f64| {
        let distance = (start_m - lambda_m).max(0.0);
        (speed_sq + 2.0 * a * distance).sqrt()
    };
    let end_speed = end_speed_m_s(a, overshoot_m);
    path.turns()
        .filter(|turn| turn.end_lambda_m >= lambda_m)
        .map(|turn| allowed(a * turn.radius_m, turn.start_lambda_m))
        .fold(allowed(end_speed * end_speed, path.length_m()), f64::min)
}

/// v_end = sqrt(2 a delta), m/s: the speed the reference may reach the end with. A vehicle
/// at v_end that brakes at a stops in v_end^2 / (2 a) = delta.
pub fn end_speed_m_s(acceleration_m_s2: f64, overshoot_m: f64) -> f64 {
    (2.0 * acceleration_m_s2 * overshoot_m).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::path::load_path;

    #[test]
    fn braking_profile_before_a_corner_and_the_end() {
        // A 10 m leg, a 90-degree corner of radius 1 m (tangent length 1 m: the arc starts at
        // lambda = 9 m and is pi/2 m long), a 10 m leg. a = 0.5 m/s^2, no overshoot allowed
        // (the reference stops at the end).
        let path = load_path("0 0 0; 10 0 0; 10 10 0; radius=1", None).unwrap();
        let a = 0.5;
        let arc_end = 9.0 + std::f64::consts::FRAC_PI_2;
        // In the arc: sqrt(a r).
        assert!((speed_limit_m_s(&path, 9.5, a, 0.0) - 0.5f64.sqrt()).abs() < 1e-12);
        // 4 m before it: sqrt(a r + 2 a 4) = sqrt(4.5).
        assert!((speed_limit_m_s(&path, 5.0, a, 0.0) - 4.5f64.sqrt()).abs() < 1e-12);
        // Past the arc, 1 m before the end: sqrt(2 a 1) = 1.
        let end = path.length_m();
        assert!((end - (arc_end + 9.0)).abs() < 1e-9);
        assert!((speed_limit_m_s(&path, end - 1.0, a, 0.0) - 1.0).abs() < 1e-9);
        assert_eq!(speed_limit_m_s(&path, end, a, 0.0), 0.0);
    }

    #[test]
    fn a_sharp_corner_stops_the_reference_at_its_vertex() {
        let path = load_path("0 0 0; 4 0 0; 4 4 0", None).unwrap();
        assert_eq!(speed_limit_m_s(&path, 4.0, 1.0, 0.0), 0.0);
        assert!((speed_limit_m_s(&path, 2.0, 1.0, 0.0) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn the_reference_reaches_the_end_at_the_speed_the_overshoot_allows() {
        // A 5 m leg, a = 0.5 m/s^2, delta = 0.1 m: v_end = sqrt(2 a delta) = sqrt(0.1) at the
        // end, sqrt(0.1 + 2 a 2) 2 m before it; k_e = 0.6 of e_max = 0.25 m leaves 0.1 m.
        let path = load_path("0 0 0; 5 0 0", None).unwrap();
        let p = PreviewParams { error_fraction: 0.6, thrust_fraction: 0.5, mass_kg: 25.0 };
        let delta = p.overshoot_m(0.25);
        assert!((delta - 0.1).abs() < 1e-12);
        let (a, end) = (0.5, path.length_m());
        assert!((speed_limit_m_s(&path, end, a, delta) - 0.1f64.sqrt()).abs() < 1e-12);
        assert!((speed_limit_m_s(&path, end - 2.0, a, delta) - 2.1f64.sqrt()).abs() < 1e-12);
    }

    /// The stopping distance behind v_end, computed independently: a point mass at v_end
    /// braking at a, integrated in small steps, runs delta before it stops.
    #[test]
    fn a_vehicle_at_the_end_speed_stops_within_the_overshoot() {
        let (a, delta, dt) = (0.7, 0.12, 1e-6);
        let (mut speed, mut run) = (end_speed_m_s(a, delta), 0.0);
        while speed > 0.0 {
            let next = (speed - a * dt).max(0.0);
            run += 0.5 * (speed + next) * dt;
            speed = next;
        }
        assert!((run - delta).abs() < 1e-6, "{run}");
    }

    #[test]
    fn the_smaller_of_the_error_and_thrust_limits() {
        let p = PreviewParams { error_fraction: 0.5, thrust_fraction: 0.9, mass_kg: 25.0 };
        // 0.5 * 200 * 0.25 = 25 N against 0.9 * 50 = 45 N: 1 m/s^2.
        assert!((p.acceleration_m_s2(200.0, 0.25, 50.0) - 1.0).abs() < 1e-12);
        // 0.5 * 200 * 1 = 100 N against 45 N: 1.8 m/s^2.
        assert!((p.acceleration_m_s2(200.0, 1.0, 50.0) - 1.8).abs() < 1e-12);
    }
}

//! Sliding mode reference conditioning of the path speed (docs/smrc.md, "The controller,
//! sample by sample"): constraint functions sigma_i, the discontinuous signal w, the
//! first-order filter on lambda_dot discretized exactly over the sample period, and the
//! advance of lambda.

use serde::{Deserialize, Serialize};

/// The SMRC parameters. With `enabled` false, w is always 0: the fixed-speed baseline.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SmrcParams {
    pub enabled: bool,
    /// speed_nominal: the speed the reference runs at where no constraint is active, m/s.
    pub speed_nominal_m_s: f64,
    /// e_max: the bound on the position tracking error, m.
    pub e_max_m: f64,
    /// gamma: the filter's bandwidth, 1/s.
    pub filter_bandwidth_per_s: f64,
    /// W: the amplitude of w, m/s.
    pub switch_amplitude_m_s: f64,
    /// k_sigma: the lead time of sigma_e, s.
    pub sigma_lead_time_s: f64,
    /// Whether sigma_u (thrust margin) takes part in sigma.
    pub thrust_margin_enabled: bool,
    /// u_margin: the command level, fraction of full thrust, that sigma_u keeps below, 1.
    pub thrust_margin: f64,
}

/// What the constraint functions are evaluated from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstraintInputs {
    /// ||e|| = ||p_d(lambda) - p||, m.
    pub error_norm_m: f64,
    /// d||e||/dt, m/s.
    pub error_norm_rate_m_s: f64,
    /// max_i |u_i| of the allocation before saturation, 1.
    pub peak_command: f64,
    /// c = e . p_d'(lambda) / ||e||: how much of d||e||/dt the reference's own speed makes,
    /// d(d||e||/dt)/d(lambda_dot) (1 when the vehicle lags straight behind the reference), 1.
    pub error_along_tangent: f64,
    /// The largest change of lambda_dot, m/s, after which every demand u_i + b_i dlambda_dot
    /// is within u_margin ([`thrust_speed_change_m_s`]); None when no change is.
    pub thrust_speed_change_m_s: Option<f64>,
}

/// The largest change x of lambda_dot, m/s, that holds every thruster's demand within what
/// the reference's speed can do for it: |u_i + b_i x| <= max(u_margin, m_i), u_i the demands,
/// b_i = du_i / d lambda_dot (the PD's velocity and yaw-rate feed-forward, the demand being
/// affine in lambda_dot), x >= -lambda_dot (the reference does not go backwards), and m_i the
/// least |u_i + b_i x| over those x. A demand that no speed brings within u_margin (one that
/// the speed does not move, b_i = 0, as a vertical thruster under a level reference; one
/// that even a stop leaves beyond it) is held at the least it can reach instead: braking
/// that does not relieve a thruster is not asked for it. Infinite when no demand depends on
/// lambda_dot; None when the thrusters' bounds conflict (no x holds all of them).
pub fn thrust_speed_change_m_s(
    demand: &[f64],
    per_speed: &[f64],
    margin: f64,
    lambda_dot_m_s: f64,
) -> Option<f64> {
    let slowest = -lambda_dot_m_s;
    let (mut lo, mut hi) = (slowest, f64::INFINITY);
    for (&u, &b) in demand.iter().zip(per_speed) {
        if b == 0.0 {
            continue;
        }
        // |u + b x| is smallest at x = -u / b or, when that is below the stop, at the stop.
        if -u / b < slowest && (u + b * slowest).abs() > margin {
            hi = hi.min(slowest);
            continue;
        }
        let (a, c) = ((-margin - u) / b, (margin - u) / b);
        lo = lo.max(a.min(c));
        hi = hi.min(a.max(c));
    }
    (lo <= hi).then_some(hi)
}

/// The path parameter and its speed: the conditioning loop's state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SmrcState {
    /// lambda, m.
    pub lambda_m: f64,
    /// lambda_dot, m/s.
    pub lambda_dot_m_s: f64,
}

impl SmrcParams {
    /// Whether the switching can stop the reference when a constraint demands: W >=
    /// speed_nominal. With a smaller W it can slow lambda_dot but never bring it to 0, so a
    /// tight curve may break the bound.
    pub fn can_stop_reference(&self) -> bool {
        !self.enabled || self.switch_amplitude_m_s >= self.speed_nominal_m_s
    }

    /// The warning to give when the switching cannot stop the reference (see
    /// [`Self::can_stop_reference`]), or None.
    pub fn stop_warning(&self) -> Option<String> {
        let (w, speed) = (self.switch_amplitude_m_s, self.speed_nominal_m_s);
        (!self.can_stop_reference()).then(|| {
            format!(
                "switch_amplitude = {w} m/s is below speed_nominal = {speed} m/s: SMRC can not \
                stop the reference (W >= speed_nominal holds the bound)"
            )
        })
    }

    /// sigma_e = e_max - ||e|| - k_sigma d||e||/dt, m.
    pub fn sigma_error(&self, inputs: &ConstraintInputs) -> f64 {
        self.e_max_m - inputs.error_norm_m - self.sigma_lead_time_s * inputs.error_norm_rate_m_s
    }

    /// sigma = min(sigma_e, sigma_u) over the enabled constraints, with
    /// sigma_u = u_margin - max_i |u_i| (a fraction of full thrust, scaled to metres by
    /// e_max so that both compare: sigma_u e_max). Its sign is what matters; the scaling
    /// keeps the output in one unit.
    pub fn sigma(&self, inputs: &ConstraintInputs) -> f64 {
        let sigma_e = self.sigma_error(inputs);
        if self.thrust_margin_enabled {
            let sigma_u = (self.thrust_margin - inputs.peak_command) * self.e_max_m;
            sigma_e.min(sigma_u)
        } else {
            sigma_e
        }
    }

    /// w = 0 while sigma >= 0, -W when sigma < 0; always 0 with SMRC off, m/s.
    pub fn switching(&self, sigma: f64) -> f64 {
        if self.enabled && sigma < 0.0 { -self.switch_amplitude_m_s } else { 0.0 }
    }

    /// w of the sample (docs/smrc.md, "Where ours differs": the equivalent control of the
    /// sample). The switching bounded by the equivalent control: w = clamp(w_eq, -W, 0),
    /// w_eq the w whose exact filter step brings lambda_dot to the speed lambda_dot* at which
    /// the parts of the constraints that the reference's own speed moves at once are at their
    /// limits (Utkin's discrete-time sliding mode: the discontinuous action limited to what one
    /// sample needs). sigma_e depends on lambda_dot through the lead term,
    /// d sigma_e / d lambda_dot = -k_sigma c, so sigma_e = 0 at lambda_dot_k + sigma_e /
    /// (k_sigma c); the demands through the PD's velocity feed-forward, u_i + b_i dlambda_dot
    /// ([`thrust_speed_change_m_s`]: a demand that no speed brings within u_margin is held
    /// at the least it can reach). lambda_dot* is the smaller. Where a constraint's direct
    /// part can not be used (c <= 0 or k_sigma = 0: the vehicle ahead of, or beside, its
    /// reference; thrusters whose bounds no one speed meets), that constraint switches
    /// plainly: -W while it is violated. Always 0 with SMRC off.
    pub fn conditioning(
        &self,
        inputs: &ConstraintInputs,
        lambda_dot_m_s: f64,
        sample_period_s: f64,
    ) -> f64 {
        if !self.enabled {
            return 0.0;
        }
        let mut speed = f64::INFINITY;
        let mut plain_violation = false;
        let sigma_e = self.sigma_error(inputs);
        let gain = self.sigma_lead_time_s * inputs.error_along_tangent;
        if gain > 0.0 {
            speed = speed.min(lambda_dot_m_s + sigma_e / gain);
        } else {
            plain_violation |= sigma_e < 0.0;
        }
        if self.thrust_margin_enabled {
            match inputs.thrust_speed_change_m_s {
                Some(change) => speed = speed.min(lambda_dot_m_s + change),
                None => plain_violation |= inputs.peak_command > self.thrust_margin,
            }
        }
        if plain_violation {
            return -self.switch_amplitude_m_s;
        }
        let decay = libm::exp(-self.filter_bandwidth_per_s * sample_period_s);
        let w_eq = (speed - lambda_dot_m_s * decay) / (1.0 - decay) - self.speed_nominal_m_s;
        w_eq.clamp(-self.switch_amplitude_m_s, 0.0)
    }

    /// One sample of steps 3 and 4: with target = speed_nominal + w, the exact solution of
    /// d(lambda_dot)/dt = gamma (target - lambda_dot) over T_s,
    /// lambda_dot_{k+1} = target + (lambda_dot_k - target) e^{-gamma T_s}, clamped to
    /// [0, speed_limit] (the curvature preview's limit, `crate::preview`; infinite without);
    /// then lambda_{k+1} = min(L, lambda_k + T_s lambda_dot_{k+1}). At the end of the path the
    /// reference stops: lambda_dot is set to 0 once lambda reaches L.
    pub fn advance(
        &self,
        state: &SmrcState,
        w: f64,
        sample_period_s: f64,
        length_m: f64,
        speed_limit_m_s: f64,
    ) -> SmrcState {
        let target = self.speed_nominal_m_s + w;
        let decay = libm::exp(-self.filter_bandwidth_per_s * sample_period_s);
        let lambda_dot =
            (target + (state.lambda_dot_m_s - target) * decay).min(speed_limit_m_s).max(0.0);
        let lambda = (state.lambda_m + sample_period_s * lambda_dot).min(length_m);
        SmrcState {
            lambda_m: lambda,
            lambda_dot_m_s: if lambda >= length_m { 0.0 } else { lambda_dot },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> SmrcParams {
        SmrcParams {
            enabled: true,
            speed_nominal_m_s: 1.0,
            e_max_m: 0.25,
            filter_bandwidth_per_s: 2.0,
            switch_amplitude_m_s: 2.0,
            sigma_lead_time_s: 0.5,
            thrust_margin_enabled: false,
            thrust_margin: 0.9,
        }
    }

    #[test]
    fn filter_matches_the_continuous_solution_for_any_sample_split() {
        // One sample of 0.4 s equals four of 0.1 s (exact discretization: no step-size bias),
        // and both equal 1 - e^{-gamma t} from rest (lambda_dot(0) = 0).
        let p = params();
        let start = SmrcState::default();
        let one = p.advance(&start, 0.0, 0.4, 100.0, f64::INFINITY);
        let mut four = start;
        for _ in 0..4 {
            four = p.advance(&four, 0.0, 0.1, 100.0, f64::INFINITY);
        }
        let exact = 1.0 - (-2.0f64 * 0.4).exp();
        assert!((one.lambda_dot_m_s - exact).abs() < 1e-15);
        assert!((four.lambda_dot_m_s - exact).abs() < 1e-12);
    }

    #[test]
    fn braking_never_goes_below_zero_speed() {
        let p = params();
        let s = SmrcState { lambda_m: 1.0, lambda_dot_m_s: 0.1 };
        // target = 1 - 2 = -1: the filter would cross zero within one sample of 0.1 s.
        let next = p.advance(&s, p.switching(-0.01), 0.1, 100.0, f64::INFINITY);
        assert_eq!(next.lambda_dot_m_s, 0.0);
        assert_eq!(next.lambda_m, 1.0);
    }

    #[test]
    fn switching_signal_follows_the_sign_of_sigma() {
        let mut p = params();
        assert_eq!(p.switching(0.0), 0.0);
        assert_eq!(p.switching(1e-6), 0.0);
        assert_eq!(p.switching(-1e-6), -2.0);
        p.enabled = false;
        assert_eq!(p.switching(-1.0), 0.0);
    }

    #[test]
    fn sigma_is_the_smallest_enabled_constraint() {
        let mut p = params();
        let inputs = ConstraintInputs {
            error_norm_m: 0.1,
            error_norm_rate_m_s: 0.1,
            peak_command: 0.95,
            error_along_tangent: 1.0,
            thrust_speed_change_m_s: None,
        };
        // 0.25 - 0.1 - 0.5 * 0.1 = 0.1
        assert!((p.sigma(&inputs) - 0.1).abs() < 1e-15);
        p.thrust_margin_enabled = true;
        // (0.9 - 0.95) * 0.25 = -0.0125
        assert!((p.sigma(&inputs) + 0.0125).abs() < 1e-15);
    }

    #[test]
    fn lambda_stops_at_the_end() {
        let p = params();
        let s = SmrcState { lambda_m: 9.95, lambda_dot_m_s: 1.0 };
        let next = p.advance(&s, 0.0, 0.1, 10.0, f64::INFINITY);
        assert_eq!(next.lambda_m, 10.0);
        assert_eq!(next.lambda_dot_m_s, 0.0);
    }

    #[test]
    fn the_speed_limit_caps_lambda_dot() {
        let p = params();
        let s = SmrcState { lambda_m: 1.0, lambda_dot_m_s: 1.0 };
        let next = p.advance(&s, 0.0, 0.1, 10.0, 0.25);
        assert_eq!(next.lambda_dot_m_s, 0.25);
        assert!((next.lambda_m - 1.025).abs() < 1e-15);
    }

    #[test]
    fn the_equivalent_control_brings_sigma_e_to_zero_in_one_sample() {
        // e_max 0.25, k_sigma 0.5, c = 1, ||e|| = 0.2, rate 0.2: sigma_e = 0.25 - 0.2 - 0.1 =
        // -0.05. lambda_dot* = 0.8 - 0.05 / 0.5 = 0.7; with d = e^{-0.2} the target speed is
        // (0.7 - 0.8 d) / (1 - d) and w_eq = that - 1.
        let p = params();
        let inputs = ConstraintInputs {
            error_norm_m: 0.2,
            error_norm_rate_m_s: 0.2,
            peak_command: 0.5,
            error_along_tangent: 1.0,
            thrust_speed_change_m_s: Some(f64::INFINITY),
        };
        let d = (-0.2f64).exp();
        let w_eq = (0.7 - 0.8 * d) / (1.0 - d) - 1.0;
        assert!(w_eq > -2.0 && w_eq < 0.0);
        let w = p.conditioning(&inputs, 0.8, 0.1);
        assert!((w - w_eq).abs() < 1e-12);
        let next = p.advance(&SmrcState { lambda_m: 0.0, lambda_dot_m_s: 0.8 }, w, 0.1, 10.0, 9.0);
        assert!((next.lambda_dot_m_s - 0.7).abs() < 1e-12);
        // A far larger violation: the full -W; a large margin: 0.
        let far = ConstraintInputs { error_norm_m: 1.0, ..inputs };
        assert_eq!(p.conditioning(&far, 0.8, 0.1), -2.0);
        let near = ConstraintInputs { error_norm_m: 0.0, error_norm_rate_m_s: 0.0, ..inputs };
        assert_eq!(p.conditioning(&near, 0.8, 0.1), 0.0);
    }

    #[test]
    fn conflicting_thrust_bounds_and_a_vehicle_ahead_get_the_plain_switching() {
        let mut p = params();
        let inputs = ConstraintInputs {
            error_norm_m: 0.2,
            error_norm_rate_m_s: 0.2,
            peak_command: 0.5,
            error_along_tangent: -0.5,
            thrust_speed_change_m_s: Some(f64::INFINITY),
        };
        // c < 0: sigma_e = -0.05 < 0 gives -W.
        assert_eq!(p.conditioning(&inputs, 0.8, 0.1), -2.0);
        // The thrust margin violated, the thrusters' bounds in conflict, the error well
        // inside: -W.
        p.thrust_margin_enabled = true;
        let saturated = ConstraintInputs {
            error_norm_m: 0.0,
            error_norm_rate_m_s: 0.0,
            peak_command: 0.95,
            error_along_tangent: 1.0,
            thrust_speed_change_m_s: None,
        };
        assert_eq!(p.conditioning(&saturated, 0.8, 0.1), -2.0);
        p.enabled = false;
        assert_eq!(p.conditioning(&saturated, 0.8, 0.1), 0.0);
    }

    #[test]
    fn the_thrust_speed_change_keeps_every_demand_within_the_margin() {
        // u = [0.5, 1.2, -0.9], b = [1, 2, -1] per m/s, margin 1, lambda_dot 0.8 (x >= -0.8):
        // thruster 2 needs x in [-1.1, -0.1], thruster 1 x in [-1.5, 0.5], thruster 3
        // |-0.9 - x| <= 1: x in [-1.9, 0.1]. The largest: -0.1.
        let x = thrust_speed_change_m_s(&[0.5, 1.2, -0.9], &[1.0, 2.0, -1.0], 1.0, 0.8).unwrap();
        assert!((x + 0.1).abs() < 1e-12);
        // Nothing depends on the speed, all within the margin: any change.
        assert_eq!(thrust_speed_change_m_s(&[0.3], &[0.0], 1.0, 0.8), Some(f64::INFINITY));
    }

    #[test]
    fn a_demand_the_speed_can_not_relieve_asks_for_no_braking() {
        // Thruster 1 beyond the margin and not moved by the speed (a vertical thruster under
        // a level reference): only thruster 2 counts, |0 + x| <= 1.
        assert_eq!(thrust_speed_change_m_s(&[1.2, 0.0], &[0.0, 1.0], 1.0, 0.8), Some(1.0));
        // Only a faster reference brings -1.2 + x within 1 (x in [0.2, 2.2]): no braking.
        assert_eq!(thrust_speed_change_m_s(&[-1.2], &[1.0], 1.0, 0.8), Some(2.2));
        // 1.5 + 0.5 x: even a stop (x = -0.8) leaves 1.1, the least it can reach: the stop.
        assert_eq!(thrust_speed_change_m_s(&[1.5], &[0.5], 1.0, 0.8), Some(-0.8));
        // Thruster 1 needs x <= -0.2, thruster 2 x >= 0.2: the bounds conflict.
        assert_eq!(thrust_speed_change_m_s(&[1.2, -1.2], &[1.0, 1.0], 1.0, 2.0), None);
    }

    #[test]
    fn the_thrust_part_limits_the_speed_in_one_sample() {
        let mut p = params();
        p.thrust_margin_enabled = true;
        let inputs = ConstraintInputs {
            error_norm_m: 0.0,
            error_norm_rate_m_s: 0.0,
            peak_command: 1.2,
            error_along_tangent: 1.0,
            thrust_speed_change_m_s: Some(-0.1),
        };
        let w = p.conditioning(&inputs, 0.8, 0.1);
        let next = p.advance(&SmrcState { lambda_m: 0.0, lambda_dot_m_s: 0.8 }, w, 0.1, 10.0, 9.0);
        assert!((next.lambda_dot_m_s - 0.7).abs() < 1e-12);
    }
}

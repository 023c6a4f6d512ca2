//! The controller's parameters and their defaults, each with its provenance. The tuned
//! values come from the sweep documented in `docs/smrc.md` ("Tuning"), run by
//! `cargo run --release --example tune` (through the FMUs, `examples/tune.rs`).

use ciscrea_physics::{ThrusterLayout, VehicleParams};
use serde::{Deserialize, Serialize};

use crate::preview::PreviewParams;
use crate::smrc::SmrcParams;
use crate::tracking::TrackingGains;

/// Everything the controller needs besides the path.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerParams {
    /// T_s: the controller's sample period, s. Default 0.1 s: the vehicle's 10 Hz onboard
    /// loop (docs/plant.md, "Thrusters").
    pub sample_period_s: f64,
    pub gains: TrackingGains,
    pub smrc: SmrcParams,
    /// The curvature preview (with SMRC on). Default: on, k_e tuned, m_eff the plant's.
    pub preview: PreviewParams,
    /// Width of the plant dead zone the allocation compensates, fraction of full command;
    /// 0 turns the compensation off. Default: the plant's default dead zone.
    pub dead_zone_compensation: f64,
    /// Full thrust of one thruster, N: the allocation's normalization. Default: the plant's.
    pub thrust_max_n: f64,
    /// The thruster poses the allocation uses. Default: the plant's (one definition, in
    /// `ciscrea_physics::thrusters`).
    pub layout: ThrusterLayout,
}

/// T_s, s: the Ciscrea's 10 Hz loop.
pub const DEFAULT_SAMPLE_PERIOD_S: f64 = 0.1;
/// The shortest T_s accepted, s: a 10 kHz loop, far faster than any vehicle's onboard
/// controller. Shorter periods are refused at initialization, where they are set, rather
/// than by every step that would then need an absurd number of samples.
pub const MIN_SAMPLE_PERIOD_S: f64 = 1e-4;
/// e_max, m: the bound of the paper comparison (docs/smrc.md, "The result").
pub const DEFAULT_E_MAX_M: f64 = 0.25;
/// speed_nominal, m/s: about the vehicle's top surge speed (1.029 m/s, paper Table 1).
pub const DEFAULT_SPEED_NOMINAL_M_S: f64 = 1.0;

/// The largest u_margin accepted, 1: a demand of twice full thrust. Above 1 the conditioning
/// tolerates a demand the thrusters clip (a short saturation the PD rides through, as the
/// fixed speeds do) and acts only on a larger one; beyond 2 sigma_u would hardly ever act.
pub const MAX_THRUST_MARGIN: f64 = 2.0;

/// The tuned defaults (see `docs/smrc.md`, "Tuning": the sweep on the benchmark path).
pub mod tuned {
    /// Horizontal PD: chosen by the sweep (grid Kp 60-480 N/m, Kd 60-120 N s/m). Stiffer
    /// than the first rough gains (60, 60): the PD's steady lag D(v)/Kp on straight lines
    /// must stay well below e_max, or the bound is set by the straights and not the curves.
    pub const KP_HORIZONTAL_N_PER_M: f64 = 240.0;
    pub const KD_HORIZONTAL_N_S_PER_M: f64 = 120.0;
    /// Depth PD: the horizontal design (not swept: the benchmark is level).
    pub const KP_VERTICAL_N_PER_M: f64 = 240.0;
    pub const KD_VERTICAL_N_S_PER_M: f64 = 120.0;
    /// Yaw PD: Izz + added = 0.72 kg m^2, natural frequency 2.4 rad/s, damping ratio ~1.2.
    pub const KP_YAW_N_M_PER_RAD: f64 = 4.0;
    pub const KD_YAW_N_M_S_PER_RAD: f64 = 2.0;
    /// gamma, 1/s (sweep grid 0.5, 1, 2, 4).
    pub const FILTER_BANDWIDTH_PER_S: f64 = 1.0;
    /// W, m/s (sweep grid 1, 2, 4).
    pub const SWITCH_AMPLITUDE_M_S: f64 = 2.0;
    /// k_sigma, s (sweep grid 0.1, 0.25, 0.5, 1).
    pub const SIGMA_LEAD_TIME_S: f64 = 0.5;
    /// k_e of the curvature preview: the fraction of e_max the PD's acceleration lag may
    /// take, 1. Chosen on the training family (seed 20250101) with the equivalent-control
    /// switching, grid {0.5, 0.6} (docs/smrc.md, "Tuning", second round).
    pub const PREVIEW_ERROR_FRACTION: f64 = 0.6;
    /// k_u of the curvature preview: the share of the layout's horizontal force it plans
    /// with (docs/smrc.md, "Tuning"), 1.
    pub const PREVIEW_THRUST_FRACTION: f64 = 0.5;
    /// u_margin of sigma_u (on by default: the paper's SMRC conditions the reference on
    /// the error bound and on the actuators' saturation), 1. Full thrust: the admissible
    /// values are those that keep the demands within the thrusters' limit, as the paper's
    /// constraint does; among them (grid {1} x k_e {0.5, 0.6} of the training family, seed
    /// 20250101) the criterion chose 1 (docs/smrc.md, "Tuning", second round). Values
    /// above 1 (up to [`super::MAX_THRUST_MARGIN`]) tolerate clipped demands.
    pub const THRUST_MARGIN: f64 = 1.0;
}

impl Default for ControllerParams {
    fn default() -> Self {
        let vehicle = VehicleParams::default();
        ControllerParams {
            sample_period_s: DEFAULT_SAMPLE_PERIOD_S,
            gains: TrackingGains {
                kp_horizontal_n_per_m: tuned::KP_HORIZONTAL_N_PER_M,
                kd_horizontal_n_s_per_m: tuned::KD_HORIZONTAL_N_S_PER_M,
                kp_vertical_n_per_m: tuned::KP_VERTICAL_N_PER_M,
                kd_vertical_n_s_per_m: tuned::KD_VERTICAL_N_S_PER_M,
                kp_yaw_n_m_per_rad: tuned::KP_YAW_N_M_PER_RAD,
                kd_yaw_n_m_s_per_rad: tuned::KD_YAW_N_M_S_PER_RAD,
            },
            smrc: SmrcParams {
                enabled: true,
                speed_nominal_m_s: DEFAULT_SPEED_NOMINAL_M_S,
                e_max_m: DEFAULT_E_MAX_M,
                filter_bandwidth_per_s: tuned::FILTER_BANDWIDTH_PER_S,
                switch_amplitude_m_s: tuned::SWITCH_AMPLITUDE_M_S,
                sigma_lead_time_s: tuned::SIGMA_LEAD_TIME_S,
                thrust_margin_enabled: true,
                thrust_margin: tuned::THRUST_MARGIN,
            },
            preview: PreviewParams {
                error_fraction: tuned::PREVIEW_ERROR_FRACTION,
                thrust_fraction: tuned::PREVIEW_THRUST_FRACTION,
                mass_kg: PreviewParams::effective_mass_kg(&vehicle),
            },
            dead_zone_compensation: vehicle.dead_zone,
            thrust_max_n: vehicle.thrust_max_n,
            layout: vehicle.thrusters,
        }
    }
}

/// A parameter out of its range: which, its value, and the range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("parameter {name} = {value} is out of range: it must be {range}")]
pub struct ParamError {
    pub name: &'static str,
    pub value: f64,
    pub range: &'static str,
}

impl ControllerParams {
    /// Checks every number; the names are the FMU's parameter names.
    pub fn validate(&self) -> Result<(), ParamError> {
        let positive = "finite and > 0";
        let non_negative = "finite and >= 0";
        let g = &self.gains;
        let s = &self.smrc;
        let checks: [(&'static str, f64, bool, &'static str); 14] = [
            (
                "sample_period",
                self.sample_period_s,
                self.sample_period_s >= MIN_SAMPLE_PERIOD_S,
                "finite and >= 1e-4 s (MIN_SAMPLE_PERIOD_S, a 10 kHz loop)",
            ),
            ("e_max", s.e_max_m, s.e_max_m > 0.0, positive),
            ("speed_nominal", s.speed_nominal_m_s, s.speed_nominal_m_s >= 0.0, non_negative),
            (
                "filter_bandwidth",
                s.filter_bandwidth_per_s,
                s.filter_bandwidth_per_s > 0.0,
                positive,
            ),
            (
                "switch_amplitude",
                s.switch_amplitude_m_s,
                s.switch_amplitude_m_s >= 0.0,
                non_negative,
            ),
            ("sigma_lead_time", s.sigma_lead_time_s, s.sigma_lead_time_s >= 0.0, non_negative),
            (
                "thrust_margin",
                s.thrust_margin,
                s.thrust_margin > 0.0 && s.thrust_margin <= MAX_THRUST_MARGIN,
                "in (0, 2] (MAX_THRUST_MARGIN)",
            ),
            (
                "kp_horizontal",
                g.kp_horizontal_n_per_m,
                g.kp_horizontal_n_per_m >= 0.0,
                non_negative,
            ),
            (
                "kd_horizontal",
                g.kd_horizontal_n_s_per_m,
                g.kd_horizontal_n_s_per_m >= 0.0,
                non_negative,
            ),
            ("kp_vertical", g.kp_vertical_n_per_m, g.kp_vertical_n_per_m >= 0.0, non_negative),
            ("kd_vertical", g.kd_vertical_n_s_per_m, g.kd_vertical_n_s_per_m >= 0.0, non_negative),
            ("kp_yaw", g.kp_yaw_n_m_per_rad, g.kp_yaw_n_m_per_rad >= 0.0, non_negative),
            ("kd_yaw", g.kd_yaw_n_m_s_per_rad, g.kd_yaw_n_m_s_per_rad >= 0.0, non_negative),
            (
                "dead_zone_compensation",
                self.dead_zone_compensation,
                (0.0..1.0).contains(&self.dead_zone_compensation),
                "in [0, 1)",
            ),
        ];
        for (name, value, ok, range) in checks {
            if !(value.is_finite() && ok) {
                return Err(ParamError { name, value, range });
            }
        }
        let preview = &self.preview;
        if !(preview.error_fraction.is_finite() && preview.error_fraction >= 0.0) {
            let (name, value) = ("preview_error_fraction", preview.error_fraction);
            return Err(ParamError { name, value, range: non_negative });
        }
        if !(preview.thrust_fraction.is_finite() && preview.thrust_fraction > 0.0) {
            let (name, value) = ("preview_thrust_fraction", preview.thrust_fraction);
            return Err(ParamError { name, value, range: positive });
        }
        if !(preview.mass_kg.is_finite() && preview.mass_kg > 0.0) {
            return Err(ParamError {
                name: "preview_mass",
                value: preview.mass_kg,
                range: positive,
            });
        }
        if !(self.thrust_max_n.is_finite() && self.thrust_max_n > 0.0) {
            return Err(ParamError {
                name: "thrust_max",
                value: self.thrust_max_n,
                range: positive,
            });
        }
        Ok(())
    }
}

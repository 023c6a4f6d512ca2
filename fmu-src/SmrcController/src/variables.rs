//! The controller FMU's variables (`shared/design/fmu-interface.md`, "Controller") and their
//! value references: inputs 0-11, outputs from 100, parameters from 200.

use fmu_model::{ValueReference, Variable};
use smrc_control::ControllerParams;
use smrc_control::path::BENCHMARK;

/// The 12 inputs, in the plant's output order: (name, unit, quantity, display unit, meaning).
pub const INPUTS: [(&str, &str, &str, Option<&str>, &str); 12] = [
    ("x", "m", "Length", None, "Measured north position, NED"),
    ("y", "m", "Length", None, "Measured east position, NED"),
    ("z", "m", "Length", None, "Measured depth (down), NED"),
    ("phi", "rad", "Angle", Some("deg"), "Measured roll"),
    ("theta", "rad", "Angle", Some("deg"), "Measured pitch"),
    ("psi", "rad", "Angle", Some("deg"), "Measured yaw (heading)"),
    (
        "u",
        "m/s",
        "Velocity",
        None,
        "Measured surge velocity, body frame",
    ),
    (
        "v",
        "m/s",
        "Velocity",
        None,
        "Measured sway velocity, body frame",
    ),
    (
        "w",
        "m/s",
        "Velocity",
        None,
        "Measured heave velocity, body frame",
    ),
    (
        "p",
        "rad/s",
        "AngularVelocity",
        Some("deg/s"),
        "Measured roll rate, body frame",
    ),
    (
        "q",
        "rad/s",
        "AngularVelocity",
        Some("deg/s"),
        "Measured pitch rate, body frame",
    ),
    (
        "r",
        "rad/s",
        "AngularVelocity",
        Some("deg/s"),
        "Measured yaw rate, body frame",
    ),
];

pub const FIRST_INPUT: ValueReference = 0;
pub const FIRST_COMMAND: ValueReference = 100;
pub const LAMBDA: ValueReference = 106;
pub const LAMBDA_DOT: ValueReference = 107;
pub const X_REF: ValueReference = 108;
pub const Y_REF: ValueReference = 109;
pub const Z_REF: ValueReference = 110;
pub const PSI_REF: ValueReference = 111;
pub const TRACKING_ERROR: ValueReference = 112;
pub const SIGMA: ValueReference = 113;
pub const SMRC_ACTIVE: ValueReference = 114;
pub const PATH_COMPLETE: ValueReference = 115;
pub const THRUST_SATURATED: ValueReference = 116;
pub const PATH_LENGTH: ValueReference = 117;

pub const PATH: ValueReference = 200;
pub const SPEED_NOMINAL: ValueReference = 201;
pub const E_MAX: ValueReference = 202;
pub const SMRC_ENABLED: ValueReference = 203;
pub const FILTER_BANDWIDTH: ValueReference = 204;
pub const SWITCH_AMPLITUDE: ValueReference = 205;
pub const SIGMA_LEAD_TIME: ValueReference = 206;
pub const SAMPLE_PERIOD: ValueReference = 207;
pub const KP_HORIZONTAL: ValueReference = 208;
pub const KD_HORIZONTAL: ValueReference = 209;
pub const KP_VERTICAL: ValueReference = 210;
pub const KD_VERTICAL: ValueReference = 211;
pub const KP_YAW: ValueReference = 212;
pub const KD_YAW: ValueReference = 213;
pub const THRUST_MARGIN_ENABLED: ValueReference = 214;
pub const THRUST_MARGIN: ValueReference = 215;
pub const DEAD_ZONE_COMPENSATION: ValueReference = 216;

/// The Real parameters: (value reference, name, unit, meaning, accessor).
pub type RealAccess = fn(&mut ControllerParams) -> &mut f64;
pub const REAL_PARAMETERS: [(ValueReference, &str, &str, &str, RealAccess); 13] = [
    (
        SPEED_NOMINAL,
        "speed_nominal",
        "m/s",
        "speed_nominal: the path speed where no constraint is active",
        |p| &mut p.smrc.speed_nominal_m_s,
    ),
    (
        E_MAX,
        "e_max",
        "m",
        "e_max: bound of the position tracking error",
        |p| &mut p.smrc.e_max_m,
    ),
    (
        FILTER_BANDWIDTH,
        "filter_bandwidth",
        "1/s",
        "gamma: bandwidth of the first-order filter on lambda_dot",
        |p| &mut p.smrc.filter_bandwidth_per_s,
    ),
    (
        SWITCH_AMPLITUDE,
        "switch_amplitude",
        "m/s",
        "W: amplitude of the switching signal w",
        |p| &mut p.smrc.switch_amplitude_m_s,
    ),
    (
        SIGMA_LEAD_TIME,
        "sigma_lead_time",
        "s",
        "k_sigma: lead time in sigma_e = e_max - ||e|| - k_sigma d||e||/dt",
        |p| &mut p.smrc.sigma_lead_time_s,
    ),
    (
        SAMPLE_PERIOD,
        "sample_period",
        "s",
        "T_s: the controller's sample period (the vehicle's 10 Hz loop)",
        |p| &mut p.sample_period_s,
    ),
    (
        KP_HORIZONTAL,
        "kp_horizontal",
        "N/m",
        "PD position gain, surge and sway",
        |p| &mut p.gains.kp_horizontal_n_per_m,
    ),
    (
        KD_HORIZONTAL,
        "kd_horizontal",
        "N.s/m",
        "PD velocity gain, surge and sway",
        |p| &mut p.gains.kd_horizontal_n_s_per_m,
    ),
    (
        KP_VERTICAL,
        "kp_vertical",
        "N/m",
        "PD position gain, heave",
        |p| &mut p.gains.kp_vertical_n_per_m,
    ),
    (
        KD_VERTICAL,
        "kd_vertical",
        "N.s/m",
        "PD velocity gain, heave",
        |p| &mut p.gains.kd_vertical_n_s_per_m,
    ),
    (KP_YAW, "kp_yaw", "N.m/rad", "PD heading gain", |p| {
        &mut p.gains.kp_yaw_n_m_per_rad
    }),
    (KD_YAW, "kd_yaw", "N.m.s/rad", "PD heading-rate gain", |p| {
        &mut p.gains.kd_yaw_n_m_s_per_rad
    }),
    (
        THRUST_MARGIN,
        "thrust_margin",
        "1",
        "u_margin: sigma_u = u_margin - max_i |u_i| (used when thrust_margin_enabled)",
        |p| &mut p.smrc.thrust_margin,
    ),
];

/// The dead-zone compensation parameter (separate: its name says the plant's unit).
pub const DEAD_ZONE_PARAMETER: (ValueReference, &str, &str, &str, RealAccess) = (
    DEAD_ZONE_COMPENSATION,
    "dead_zone_compensation",
    "1",
    "Width of the plant dead zone the allocation compensates (0: off)",
    |p| &mut p.dead_zone_compensation,
);

const REAL_OUTPUTS: [(ValueReference, &str, &str, Option<&str>, &str); 9] = [
    (
        LAMBDA,
        "lambda",
        "m",
        None,
        "Path parameter lambda (arc length reached by the reference)",
    ),
    (
        LAMBDA_DOT,
        "lambda_dot",
        "m/s",
        None,
        "Reference speed after conditioning",
    ),
    (
        X_REF,
        "x_ref",
        "m",
        None,
        "Reference north position p_d(lambda)",
    ),
    (
        Y_REF,
        "y_ref",
        "m",
        None,
        "Reference east position p_d(lambda)",
    ),
    (Z_REF, "z_ref", "m", None, "Reference depth p_d(lambda)"),
    (
        PSI_REF,
        "psi_ref",
        "rad",
        Some("deg"),
        "Reference heading psi_d(lambda)",
    ),
    (
        TRACKING_ERROR,
        "tracking_error",
        "m",
        None,
        "||p_d(lambda) - p|| at the last sample",
    ),
    (
        SIGMA,
        "sigma",
        "m",
        None,
        "The active constraint function sigma (>= 0: constraints hold)",
    ),
    (
        PATH_LENGTH,
        "path_length",
        "m",
        None,
        "Length L of the path",
    ),
];

/// Every variable of the FMU. Outputs have no direct feedthrough: they are held between
/// sample instants and computed at a sample from the inputs at the step's start.
pub fn variables() -> Vec<Variable> {
    let defaults = ControllerParams::default();
    let mut v = Vec::new();
    for (i, (name, unit, quantity, display, meaning)) in INPUTS.iter().enumerate() {
        let mut var = Variable::real(FIRST_INPUT + i as ValueReference, name, meaning)
            .input()
            .unit(unit)
            .quantity(quantity)
            .start(0.0);
        if let Some(d) = display {
            var = var.display_unit(d);
        }
        v.push(var);
    }
    for i in 0..6 {
        v.push(
            Variable::real(
                FIRST_COMMAND + i as ValueReference,
                &format!("thruster_cmd[{}]", i + 1),
                &format!(
                    "Command of thruster {}, fraction of full thrust, in [-1, 1]",
                    i + 1
                ),
            )
            .output()
            .unit("1")
            .min(-1.0)
            .max(1.0),
        );
    }
    for (vr, name, unit, display, meaning) in REAL_OUTPUTS {
        let mut var = Variable::real(vr, name, meaning).output().unit(unit);
        if let Some(d) = display {
            var = var.display_unit(d);
        }
        v.push(var);
    }
    for (vr, name, meaning) in [
        (
            SMRC_ACTIVE,
            "smrc_active",
            "True while the switching signal w is non-zero",
        ),
        (
            PATH_COMPLETE,
            "path_complete",
            "The reference reached the end and the vehicle is within e_max of it (latched)",
        ),
        (
            THRUST_SATURATED,
            "thrust_saturated",
            "Some thruster's demand exceeded full thrust at the last sample",
        ),
    ] {
        v.push(Variable::boolean(vr, name, meaning).output());
    }
    v.push(
        Variable::string(
            PATH,
            "path",
            "The path: a name (benchmark, square, zigzag, lawnmower, dive), inline waypoints 'x y z; x y z; radius=0.3', or file:<name> in resources/ (grammar in the documentation)",
        )
        .parameter()
        .start_string(BENCHMARK.name),
    );
    for (vr, name, meaning, start) in [
        (
            SMRC_ENABLED,
            "smrc_enabled",
            "SMRC on; off gives the fixed-speed baseline (w = 0)",
            defaults.smrc.enabled,
        ),
        (
            THRUST_MARGIN_ENABLED,
            "thrust_margin_enabled",
            "Include sigma_u (thrust margin) in sigma",
            defaults.smrc.thrust_margin_enabled,
        ),
    ] {
        v.push(
            Variable::boolean(vr, name, meaning)
                .parameter()
                .start_boolean(start),
        );
    }
    let mut params = defaults;
    for (vr, name, unit, meaning, access) in REAL_PARAMETERS.iter().chain([&DEAD_ZONE_PARAMETER]) {
        let start = *access(&mut params);
        v.push(
            Variable::real(*vr, name, meaning)
                .parameter()
                .unit(unit)
                .start(start),
        );
    }
    v
}
